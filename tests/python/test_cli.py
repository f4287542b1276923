"""The command line: ``python -m dynbody demo`` / ``frames-demo`` and its error handling."""

import subprocess
import sys

import dynbody
from dynbody import cli


def run(*args):
    return subprocess.run([sys.executable, "-m", "dynbody", *args], capture_output=True, text=True, timeout=120)


def test_docking_demo_reports_conservation_and_writes_plots(tmp_path):
    result = run("demo", "--output", str(tmp_path))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.rstrip().endswith("PASS"), out
    assert "docking at 695 s" in out and "undocking at 1500 s" in out
    # The angular momentum about the system CoM is the reduced mass times v·d, analytically:
    # μ = 8000·100000/108000 kg, v = 0.05 m/s, d = 5 m.
    mu = 8000.0 * 100000.0 / 108000.0
    assert f"|L| = {mu * 0.05 * 5.0:.6e}" in out
    for name in ("docking_approach.png", "composite_attitude.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, name


def test_flight_demo_passes_its_checks_and_writes_plots(tmp_path):
    result = run("demo", "--tug", "--output", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.rstrip().endswith("PASS"), result.stdout
    # Two non-empty PNG files.
    for name in ("body_rates.png", "attitude_and_imu.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, name
    assert "analytic" in result.stdout


def test_demo_runs_and_its_self_check_passes():
    result = run("frames-demo")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) <= 40
    check = [line for line in lines if "relative error" in line]
    assert len(check) == 1 and check[0].rstrip().endswith("PASS"), lines[-3:]
    assert any("self-check" in line for line in lines)
    # The epoch in four scales, with the 37 s leap-second offset and TT = TAI + 32.184 s.
    assert "2026-12-12T00:00:37 TAI" in result.stdout
    assert "2026-12-12T00:01:09.184000000 TT" in result.stdout
    # Euler angles back from the quaternion are the ones the station was given.
    assert "[+30.000000000, -10.000000000, +5.000000000] deg" in result.stdout
    assert result.stderr == ""


def test_demo_at_another_epoch():
    result = run("frames-demo", "--epoch", "2030-03-20T12:00:00 TDB")
    assert result.returncode == 0, result.stderr
    assert "PASS" in result.stdout


def test_engine_error_is_one_line_and_exit_code_2():
    result = run("frames-demo", "--epoch", "garbage")
    assert result.returncode == 2
    assert result.stderr.startswith("dynbody: error: time: epoch 'garbage'")
    assert "Traceback" not in result.stderr and len(result.stderr.splitlines()) == 1


def test_main_returns_exit_codes(capsys):
    assert cli.main([]) == 2  # a subcommand is required
    assert cli.main(["--version"]) == 0
    assert dynbody.__version__ in capsys.readouterr().out
    assert cli.main(["frobnicate"]) == 2
