"""``dynbody verify``: the verification cases (dynbody.verify), their JSON and table output,
exit codes, and how the scenario directory is found."""

import json
import pathlib
import subprocess
import sys

import dynbody
import numpy as np
import pytest
from dynbody import cli, examples, verify
from dynbody.verify import torque_free

REPO = pathlib.Path(__file__).resolve().parents[2]
METRICS = ["angular_momentum_drift", "energy_drift", "quaternion_norm_error"]


def run(*args, cwd=None, env=None):
    return subprocess.run(
        [sys.executable, "-m", "dynbody", *args], capture_output=True, text=True, timeout=300, cwd=cwd, env=env
    )


@pytest.fixture(autouse=True)
def _fresh_scenarios_dir():
    verify.set_scenarios_dir(None)
    yield
    verify.set_scenarios_dir(None)


def test_verify_json_parses_and_passes(tmp_path):
    result = run("verify", "--json", cwd=tmp_path)  # found from the package, not the cwd
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert set(doc) == {"cases"}
    assert [c["name"] for c in doc["cases"]] == verify.case_names()
    assert all(c["pass"] is True for c in doc["cases"])
    [case] = [c for c in doc["cases"] if c["name"] == "torque_free"]
    assert set(case) == {"name", "pass", "metrics"}
    assert case["name"] == "torque_free" and case["pass"] is True
    assert [m["name"] for m in case["metrics"]] == METRICS
    for m in case["metrics"]:
        assert set(m) == {"name", "value", "limit", "pass"}
        assert m["pass"] is True and 0 <= m["value"] <= m["limit"]
    limits = {m["name"]: m["limit"] for m in case["metrics"]}
    assert limits == {"angular_momentum_drift": 1e-10, "energy_drift": 1e-10, "quaternion_norm_error": 1e-12}


def test_verify_fails_with_exit_code_1_when_a_limit_is_not_met(monkeypatch, capsys):
    monkeypatch.setattr(torque_free, "ENERGY_LIMIT", 1e-20)
    assert cli.main(["verify", "torque_free", "--json"]) == 1
    [case] = json.loads(capsys.readouterr().out)["cases"]
    assert case["pass"] is False
    assert {m["name"]: m["pass"] for m in case["metrics"]} == {
        "angular_momentum_drift": True,
        "energy_drift": False,
        "quaternion_norm_error": True,
    }
    # The table says the same.
    assert cli.main(["verify", "torque_free"]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[0].split() == ["case", "metric", "value", "limit", "result"]
    energy = next(line for line in out if "energy_drift" in line).split()
    assert energy[0] == "torque_free" and energy[-1] == "FAIL" and energy[3] == "1.000e-20"
    assert out[-1] == "0 of 1 cases passed; failed: torque_free"


def test_a_case_that_crashes_fails(monkeypatch, capsys):
    def boom():
        raise dynbody.InvalidValueError("state of body 'rigid' is not finite")

    monkeypatch.setattr(torque_free, "run", boom)
    assert cli.main(["verify", "torque_free", "--json"]) == 1
    captured = capsys.readouterr()
    [case] = json.loads(captured.out)["cases"]
    assert case == {
        "name": "torque_free",
        "pass": False,
        "metrics": [{"name": "completed", "value": None, "limit": None, "pass": False}],
    }
    assert "did not complete: InvalidValueError: state of body 'rigid' is not finite" in captured.err


def test_list_and_unknown_cases(capsys):
    assert cli.main(["verify", "--list"]) == 0
    out = capsys.readouterr().out
    assert "\ntorque_free: torque-free body" in "\n" + out
    assert "\nforce_torque: spec Test DynBody_3" in "\n" + out
    assert cli.main(["verify", "no_such_case"]) == 2
    assert (
        "unknown verification case 'no_such_case' (cases: attach_detach_child_derivatives, attach_detach_complex, attach_detach_simple, drag_decay, force_torque, frame_switch, plate_torque, reaction_wheels, srp_eclipse, state_init, structure_integration, torque_free)"
        in capsys.readouterr().err
    )
    assert verify.case_names() == [
        "attach_detach_child_derivatives",
        "attach_detach_complex",
        "attach_detach_simple",
        "drag_decay",
        "force_torque",
        "frame_switch",
        "plate_torque",
        "reaction_wheels",
        "srp_eclipse",
        "state_init",
        "structure_integration",
        "torque_free",
    ]


def test_scenarios_dir_is_found_and_can_be_given(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv(verify.SCENARIOS_ENV, raising=False)
    # The default: the scenarios shipped in the package (the repository's scenarios/ links there).
    assert verify.scenarios_dir() == examples.verification_scenarios_dir()
    assert verify.scenarios_dir().resolve() == (REPO / "scenarios" / "vv").resolve()
    # --scenarios: the directory of the case files, or the scenarios directory above it.
    for given in [REPO / "scenarios", REPO / "scenarios" / "vv"]:
        verify.set_scenarios_dir(given)
        assert verify.scenario_file("torque_free.toml") == REPO / "scenarios" / "vv" / "torque_free.toml"
    verify.set_scenarios_dir(None)
    monkeypatch.setenv(verify.SCENARIOS_ENV, str(tmp_path))
    assert verify.scenarios_dir() == tmp_path
    # A directory without the case's scenario: a setup error (exit 2), not a failed case.
    assert cli.main(["verify", "torque_free", "--scenarios", str(tmp_path)]) == 2
    assert "torque_free.toml does not exist" in capsys.readouterr().err
    assert cli.main(["verify", "--scenarios", str(tmp_path / "missing")]) == 2
    assert "is not a directory" in capsys.readouterr().err


def test_transformation_matrices_match_the_engine():
    rng = np.random.default_rng(7)
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    mine = torque_free.transformation_matrices(q)
    for qk, tk in zip(q, mine):
        np.testing.assert_allclose(tk, dynbody.matrix_from_left_quaternion(qk), atol=2e-15)


def test_metrics_of_a_rigid_rotation_about_a_principal_axis():
    """Spin about z at 0.1 rad/s: ω constant in body axes, the attitude turning about z;
    L_I = [0, 0, 300·0.1] and E = ½·300·0.01 exactly, up to the cos/sin round-off."""
    t = np.linspace(0, 100, 11)
    omega = np.tile([0, 0, 0.1], (len(t), 1))
    half = 0.05 * t  # a frame turned by +θ about z has Q = [cos θ/2, −sin θ/2·z]
    q = np.stack([np.cos(half), 0 * t, 0 * t, -np.sin(half)], axis=1)
    found = torque_free.metrics_of(omega, q)
    assert found["angular_momentum_drift"] < 1e-15 and found["energy_drift"] == 0
    assert found["quaternion_norm_error"] < 1e-15
    # A transposed attitude does not conserve L_I when the momentum is off the spin axis.
    omega_off = np.tile([0.1, 0, 0], (len(t), 1))
    assert torque_free.metrics_of(omega_off, q)["angular_momentum_drift"] > 0.1


def test_metric_and_case_result():
    ok = verify.Metric.at_most("x", 1e-12, 1e-10)
    assert ok.passed and ok.to_json() == {"name": "x", "value": 1e-12, "limit": 1e-10, "pass": True}
    nan = verify.Metric.at_most("y", float("nan"), 1.0)
    assert not nan.passed and nan.to_json()["value"] is None  # strict JSON
    assert verify.CaseResult("c", [ok]).passed
    assert not verify.CaseResult("c", [ok, nan]).passed
    assert not verify.CaseResult("c", []).passed  # a case that checks nothing does not pass
