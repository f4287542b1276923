"""The documentation's tutorial (docs/tutorial.md) is real: its TOML blocks, one after the
other, are the scenario docs/tutorial_docking.toml, which is the shipped docking example;
that scenario runs and docks as the tutorial says; and its Python blocks run as written."""

import pathlib
import re
import shutil
import tomllib

import dynbody
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
TUTORIAL = DOCS / "tutorial.md"
TUTORIAL_SCENARIO = DOCS / "tutorial_docking.toml"
# The shipped example the tutorial rebuilds (package data: dynbody/scenarios/examples).
SHIPPED_EXAMPLE = pathlib.Path(dynbody.__file__).resolve().parent / "scenarios" / "examples" / "docking.toml"

FRAME = "space.inertial"
VEHICLES = ("station", "visitor")
DOCK, UNDOCK = 695.0, 1500.0


def fenced_blocks(language: str) -> list[str]:
    """The bodies of the ```<language> fenced blocks of the tutorial, in order."""
    text = TUTORIAL.read_text(encoding="utf-8")
    return re.findall(rf"^```{language}\n(.*?)^```", text, re.S | re.M)


def test_every_toml_block_of_the_tutorial_is_valid_toml_on_its_own():
    blocks = fenced_blocks("toml")
    assert len(blocks) >= 8  # simulation, frames, two bodies, states, loads, events, recording
    for k, block in enumerate(blocks):
        try:
            tomllib.loads(block)
        except tomllib.TOMLDecodeError as err:  # pragma: no cover - the message is the point
            pytest.fail(f"toml block {k} of {TUTORIAL.name} is not valid TOML: {err}\n{block}")


def test_tutorial_toml_blocks_assemble_into_the_tutorial_scenario():
    assembled = tomllib.loads("\n".join(fenced_blocks("toml")))
    assert assembled == tomllib.loads(TUTORIAL_SCENARIO.read_text(encoding="utf-8"))
    # The blocks cover every table of the scenario the tutorial describes.
    assert set(assembled) == {"simulation", "frames", "bodies", "states", "loads", "events", "recording"}
    assert [b["name"] for b in assembled["bodies"]] == ["station", "visitor"]


def test_tutorial_scenario_is_the_shipped_docking_example():
    assert SHIPPED_EXAMPLE.is_file(), SHIPPED_EXAMPLE
    shipped = tomllib.loads(SHIPPED_EXAMPLE.read_text(encoding="utf-8"))
    assert tomllib.loads(TUTORIAL_SCENARIO.read_text(encoding="utf-8")) == shipped


def momenta(world):
    """Total linear momentum (kg·m/s) and angular momentum about the system's centre of mass
    (kg·m²/s) of the two vehicles, in the inertial frame, summed over each vehicle's core
    frame and core mass properties — independently of the engine's composite bookkeeping."""
    parts = []
    for body in VEHICLES:
        s = world.relative_state(f"{body}.core_body", FRAME)
        core = world.core(body)
        spin = s.matrix.T @ (core.inertia @ s.ang_vel)  # I ω in body axes, turned to inertial
        parts.append((core.mass, s.position, s.velocity, spin))
    m = sum(p[0] for p in parts)
    com = sum(p[0] * p[1] for p in parts) / m
    vcom = sum(p[0] * p[2] for p in parts) / m
    linear = sum(p[0] * p[2] for p in parts)
    angular = sum(p[0] * np.cross(p[1] - com, p[2] - vcom) + p[3] for p in parts)
    return linear, angular


def relative_change(after, before):
    return float(np.linalg.norm(after - before) / np.linalg.norm(before))


def test_tutorial_scenario_docks_with_momentum_conserved_and_undocks():
    sim = dynbody.load_scenario(TUTORIAL_SCENARIO)
    world = sim.world
    assert sim.step == 0.1 and sim.duration == 2000.0

    # One step before the docking: free, closing at the braked speed 0.5 − 0.005·90 =
    # 0.05 m/s, so the dock is 0.05 m/s · 0.1 s = 5 mm from the port, straight ahead.
    sim.run_until(DOCK - sim.step)
    assert world.parent_body("visitor") is None
    gap = world.relative_state("visitor.dock", "station.port")
    np.testing.assert_allclose(gap.position, [0.005, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(gap.velocity, [-0.05, 0.0, 0.0], atol=1e-12)
    p_before, l_before = momenta(world)

    # The attach event at 695 s. Between the two measurements no load acts, so any change
    # of the momenta comes from the attachment alone.
    sim.run_until(DOCK)
    assert world.parent_body("visitor") == "station"
    assert world.composite("station").mass == 108000.0
    np.testing.assert_allclose(world.relative_state("visitor.dock", "station.port").position, 0.0, atol=1e-9)
    p_after, l_after = momenta(world)
    # |p| = 400 kg·m/s, |L| ≈ 1852 kg·m²/s. The attachment recomputes the velocities from
    # mass-weighted sums of a few terms, so the exact conservation law holds to round-off,
    # ~1e-16 relative; 1e-12 leaves four orders of margin, while any modelling error (a
    # missed term, a lever arm of the wrong point) would show at 1e-4 or more.
    assert relative_change(p_after, p_before) < 1e-12
    assert relative_change(l_after, l_before) < 1e-12

    # The spin rate the tutorial announces, from the scenario's numbers alone: the
    # visitor's CoM is 3 m behind the mated port at (20, 5) m, i.e. at (23, 5) m, moving
    # at −0.05 m/s along x; the station is at rest at the origin. ω_z = L_z / I_zz about
    # the composite CoM (planar motion: the z component decouples exactly).
    m_s, m_v = 100000.0, 8000.0
    m = m_s + m_v
    r_v, v_v = np.array([23.0, 5.0]), np.array([-0.05, 0.0])
    com, vcom = m_v * r_v / m, m_v * v_v / m
    d_s, d_v = -com, r_v - com

    def cross_z(a, b):  # z component of the cross product of two vectors in the xy plane
        return a[0] * b[1] - a[1] * b[0]

    l_z = m_v * cross_z(d_v, v_v - vcom) + m_s * cross_z(d_s, -vcom)
    i_zz = 4.0e7 + 20000.0 + m_s * d_s @ d_s + m_v * d_v @ d_v
    rate = world.state("station.composite_body").ang_vel
    # The 0.05 m/s is the result of 900 RK4 steps of constant acceleration (exact in exact
    # arithmetic; round-off ~1e-13 relative); 1e-9 is far above that and far below the
    # 4.5e-4 that forgetting the visitor's own inertia would give.
    np.testing.assert_allclose(rate[:2], 0.0, atol=1e-18)
    np.testing.assert_allclose(rate[2], l_z / i_zz, rtol=1e-9)
    assert 4.19e-5 < rate[2] < 4.20e-5  # the "about 4.2e-5 rad/s" of the tutorial

    sim.run_until(UNDOCK - sim.step)
    assert world.parent_body("visitor") == "station"
    sim.run_until(UNDOCK)
    assert world.parent_body("visitor") is None
    sim.run()
    assert sim.finished
    rec = sim.recording
    assert len(rec) == 2001 and rec.times[-1] == 2000.0
    rel = rec.variable("visitor.dock@station.port.position")
    distance = np.linalg.norm(rel, axis=1)
    # Docked (ports together) from 695 s to 1500 s, apart before and after.
    docked = rec.times[distance < 1e-9]
    assert docked[0] == DOCK and docked[-1] == UNDOCK
    # The push: 80 N for 60 s on 8000 kg is 0.6 m/s, on top of the slow turn of both.
    assert 280.0 < distance[-1] < 284.0
    speed = np.linalg.norm(rec.variable("visitor.dock@station.port.velocity")[-1])
    assert abs(speed - 0.6) < 0.01


def test_tutorial_python_blocks_run(tmp_path, monkeypatch, capsys):
    blocks = fenced_blocks("python")
    assert len(blocks) >= 2
    shutil.copy(TUTORIAL_SCENARIO, tmp_path / "docking.toml")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile("\n".join(blocks), str(TUTORIAL), "exec"), namespace)
    # What the comments of the blocks claim.
    assert namespace["docked_at"] == DOCK
    assert namespace["rate"][0] == 0.0 and 4.19e-5 < namespace["rate"][-1] < 4.20e-5
    printed = capsys.readouterr().out.split("\n")
    assert printed[:2] == ["2001 2000.0", "695.0"]
    assert "station" in printed and "108000.0" in printed


def test_tutorial_undocking_changes_no_core_state():
    """Detaching leaves every core state as it was (the tutorial: "Detaching changes no core
    state"); the jets fired at the same time act only from the next step on."""
    sim = dynbody.load_scenario(TUTORIAL_SCENARIO)
    world = sim.world
    sim.run_until(UNDOCK - sim.step)
    world.step(sim.step)  # to 1500 s, before the events of 1500 s are applied (as the demo does)
    assert world.time == UNDOCK and world.parent_body("visitor") == "station"
    before = {b: world.relative_state(f"{b}.core_body", FRAME) for b in VEHICLES}
    p_before, l_before = momenta(world)
    sim.run_until(UNDOCK)  # applies the detach and the jets' new forces
    assert world.parent_body("visitor") is None
    for body, s in before.items():
        after = world.relative_state(f"{body}.core_body", FRAME)
        # Exactly unchanged: the detach copies the core states, it computes nothing.
        np.testing.assert_array_equal(after.position, s.position)
        np.testing.assert_array_equal(after.velocity, s.velocity)
        np.testing.assert_array_equal(after.matrix, s.matrix)
        np.testing.assert_array_equal(after.ang_vel, s.ang_vel)
    p_after, l_after = momenta(world)
    np.testing.assert_array_equal(p_after, p_before)
    np.testing.assert_array_equal(l_after, l_before)
    # Both vehicles go on turning at the docked rate.
    for body in VEHICLES:
        assert 4.19e-5 < world.relative_state(f"{body}.core_body", FRAME).ang_vel[2] < 4.20e-5
