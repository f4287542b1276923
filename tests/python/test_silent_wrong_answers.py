"""Answers that were wrong without an error , each checked
against what the physics or JEOD's semantics says, with a test that failed before the fix."""

import math
import subprocess
import sys

import dynbody
import numpy as np
import pytest


def free_body_world(**options):
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body(
        "b",
        integration_frame="inertial",
        mass=10.0,
        center_of_mass=[0, 0, 0],
        principal_moments=[1.0, 2.0, 3.0],
        **options,
    )
    w.set_state(
        "b",
        "b.composite_body",
        ["position", "velocity", "attitude", "rate"],
        position=[0, 0, 0],
        velocity=[1.0, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0.5],
    )
    w.propagate_full_state("b")
    return w


def test_item1_dynamics_flags_hold_the_disabled_state():
    """JEOD's DynBody skips the integration of a disabled part and holds it: with both
    flags off the body stays where it is and does not turn; loads still collect."""
    w = free_body_world(translational_dynamics=False, rotational_dynamics=False)
    w.add_force("b", "push", [3.0, 0, 0], category="effector")
    w.run(1.0, 0.1)
    s = w.state("b.composite_body")
    assert s.position.tolist() == [0.0, 0.0, 0.0]
    assert s.velocity.tolist() == [1.0, 0.0, 0.0]
    assert s.quaternion.tolist() == [1.0, 0.0, 0.0, 0.0]
    assert s.ang_vel.tolist() == [0.0, 0.0, 0.5]
    assert w.collected_loads("b").effector.force.tolist() == [3.0, 0.0, 0.0]


def test_item1_each_flag_holds_only_its_part():
    """Translational off: position and velocity held, the rotation integrated (a spin about
    a principal axis at 0.5 rad/s for 1 s turns it by 0.5 rad: RK4 of a constant rate about
    a fixed axis is exact to round-off, 1e-15). Rotational off: the reverse (straight line at
    1 m/s: x = 1 m exactly, as RK4 integrates a constant velocity exactly)."""
    w = free_body_world(translational_dynamics=False)
    w.run(1.0, 0.1)
    s = w.state("b.composite_body")
    assert s.position.tolist() == [0.0, 0.0, 0.0] and s.velocity.tolist() == [1.0, 0.0, 0.0]
    expected = dynbody.left_quaternion_from_axis_angle([0, 0, 1], 0.5)
    np.testing.assert_allclose(s.quaternion, expected, atol=1e-15)
    w = free_body_world(rotational_dynamics=False)
    w.run(1.0, 0.1)
    s = w.state("b.composite_body")
    np.testing.assert_allclose(s.position, [1.0, 0.0, 0.0], atol=1e-15)
    assert s.quaternion.tolist() == [1.0, 0.0, 0.0, 0.0] and s.ang_vel.tolist() == [0.0, 0.0, 0.5]


def two_bodies():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    for name, x in [("station", 0.0), ("tank", 5.0)]:
        w.add_body(
            name,
            integration_frame="inertial",
            mass=100.0,
            center_of_mass=[0, 0, 0],
            principal_moments=[10.0, 20.0, 30.0],
        )
        w.set_state(
            name,
            f"{name}.composite_body",
            ["position", "velocity", "attitude", "rate"],
            position=[x, 0, 0],
            velocity=[0, 0, 0],
            quaternion=[1, 0, 0, 0],
            ang_vel=[0, 0, 0],
        )
        w.propagate_full_state(name)
    return w


def test_item2_user_states_keep_integrating_while_docked():
    """A child's user states are integrated with its root while it is attached (JEOD moves
    the integrable objects to the root), in lockstep, and again on their own after the
    detach. dx/dt = 1 and dy/dt = -0.2 y: RK4 is exact for x (x = t to round-off, 1e-13 over
    300 steps of 0.01 s) and accurate to (0.2 h)^4 per step for y (≈ 1e-12 overall)."""
    w = two_bodies()
    w.set_user_states("tank", [0.0, 1.0], lambda t, r, v, q, omega, y: [1.0, -0.2 * y[1]])
    w.run(1.0, 0.01)
    w.attach("tank", "station", position=[5.0, 0.0, 0.0])
    w.run(1.0, 0.01)
    assert w.user_states("tank")[0] == pytest.approx(2.0, abs=1e-13)
    w.detach("tank")
    w.run(1.0, 0.01)
    x, y = w.user_states("tank")
    assert x == pytest.approx(3.0, abs=1e-13)
    assert y == pytest.approx(math.exp(-0.6), abs=1e-12)
    # User states may also be given to a body that is attached already.
    w.attach("tank", "station", position=[5.0, 0.0, 0.0])
    w.set_user_states("tank", [0.0], lambda t, r, v, q, omega, y: [2.0])
    w.set_user_states("station", [1.0], lambda t, r, v, q, omega, y: [-1.0])
    w.run(0.5, 0.01)
    assert w.user_states("tank") == [pytest.approx(1.0, abs=1e-13)]
    assert w.user_states("station") == [pytest.approx(0.5, abs=1e-13)]


SWITCH = """
[simulation]
epoch = "2020-01-01T00:00:00 TDB"
duration = 600.0
step = 10.0
surface_check = false

[environment]

[[environment.planets]]
name = "Earth"
rotation = "none"

[[environment.planets]]
name = "Moon"
rotation = "none"
position = [1.0e6, 0.0, 0.0]

[[bodies]]
name = "probe"
integration_frame = "Earth.inertial"
mass = 100.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [10.0, 20.0, 30.0]

[[states]]
body = "probe"
frame = "composite_body"
position = [-1.0e5, 0.0, 0.0]
velocity = [1000.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]

[recording]
interval = 100.0
variables = ["probe.composite_body.position", "probe.composite_body@Earth.inertial.position"]
"""


def test_item4_recorded_state_follows_the_integration_frame_after_a_switch(tmp_path):
    """Rule: ``<frame>.<item>`` is relative to the frame's parent at each sample (a body
    frame's current integration frame), as World.state says; the recording names the frame
    and when it changed. The probe flies at 1 km/s from x = -1e5 m (Earth-centred) and
    switches to the Moon (at x = 1e6 m) after the step ending at 500 s."""
    sim = dynbody.Simulation.from_toml(SWITCH, "switch.toml")
    sim.add_frame_switch("probe", "Moon.inertial", 6.05e5)
    sim.run()
    rec = sim.recording
    x = rec.variable("probe.composite_body.position")[:, 0]
    x_earth = rec.variable("probe.composite_body@Earth.inertial.position")[:, 0]
    times = rec.times
    # RK4 integrates the straight line exactly to round-off (1e-9 m at 1e6 m).
    np.testing.assert_allclose(x_earth, -1e5 + 1000.0 * times, atol=1e-9)
    np.testing.assert_allclose(x, np.where(times < 500.0, x_earth, x_earth - 1.0e6), atol=1e-9)
    assert rec.reference_frames == {
        "probe.composite_body.position": [(0.0, "Earth.inertial"), (500.0, "Moon.inertial")],
        "probe.composite_body@Earth.inertial.position": [(0.0, "Earth.inertial")],
    }
    # The Parquet file carries the same metadata.
    import json

    import pyarrow.parquet as pq
    from dynbody.output import write

    path = write(rec, tmp_path / "switch.parquet", "parquet")
    meta = pq.read_schema(path).metadata[b"dynbody.reference_frames"]
    assert json.loads(meta)["probe.composite_body.position"] == [[0.0, "Earth.inertial"], [500.0, "Moon.inertial"]]


LUNAR_TYPO = """
[simulation]
epoch = "2020-01-01T00:00:00 TDB"
duration = 20000.0
step = 10.0

[environment]

[[environment.planets]]
name = "Moon"
rotation = "none"

[[bodies]]
name = "lander"
integration_frame = "Moon.inertial"
mass = 1000.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [100.0, 200.0, 300.0]
gravity = [{ source = "Moon" }]

[[states]]
body = "lander"
frame = "composite_body"
position = [1837.4, 0.0, 0.0]       # a periapsis of 1837.4 km typed in km: 1837.4 m
velocity = [0.0, 1.65, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]

[recording]
interval = 10.0
variables = ["lander.composite_body.position"]
"""


def test_item6_flying_through_a_planet_stops_the_run():
    """A lander whose velocity was typed too small (165 m/s for 1633 m/s) falls from 100 km
    and crosses the Moon's surface; the run stops after the step that went below, with a
    typed error naming the body, the planet, the altitude and the time, and keeps the
    samples; ``surface_check = false`` flies through (as before)."""
    text = LUNAR_TYPO.replace("[1837.4, 0.0, 0.0]", "[1837.4e3, 0.0, 0.0]").replace(
        "[0.0, 1.65, 0.0]", "[0.0, 165.0, 0.0]"
    )
    sim = dynbody.Simulation.from_toml(text, "lunar.toml")
    with pytest.raises(dynbody.SurfaceImpactError) as raised:
        sim.run()
    message = str(raised.value)
    assert "'lander'" in message and "Moon" in message and f"t = {sim.time:g} s" in message
    # The crossing happened within the last step: the depth is at most the fall in 10 s
    # (below ~1.8 km/s × 10 s at impact).
    r = np.linalg.norm(sim.world.state("lander.composite_body").position)
    assert 1737.4e3 - 18e3 < r < 1737.4e3
    assert f"{1737.4e3 - r:.3f} m below" in message
    assert 0 < sim.time < 20000.0 and not sim.finished
    assert sim.recording.times[-1] == sim.time
    # The recording shows the fall: above the surface at every sample but the last.
    radii = np.linalg.norm(sim.recording.variable("lander.composite_body.position"), axis=1)
    assert (radii[:-1] > 1737.4e3).all() and radii[-1] < 1737.4e3
    sim = dynbody.Simulation.from_toml(text.replace("step = 10.0", "step = 10.0\nsurface_check = false"), "x")
    assert sim.surface_check is False
    sim.run_until(sim.time + 3000.0)
    assert sim.time == 3000.0


def test_item6_a_body_that_starts_inside_a_planet_does_not_run():
    """Inside at the start (the radius typed in km): the error comes before the first step."""
    sim = dynbody.Simulation.from_toml(LUNAR_TYPO, "lunar.toml")
    with pytest.raises(dynbody.SurfaceImpactError, match=r"'lander' is 1735562\.600 m below .* Moon at t = 0 s"):
        sim.run()
    assert sim.steps_taken == 0 and sim.recording.times.tolist() == [0.0]


def test_item6_a_body_in_orbit_is_not_stopped():
    """The same lander on a real 100 km lunar orbit runs to the end."""
    text = LUNAR_TYPO.replace("[1837.4, 0.0, 0.0]", "[1837.4e3, 0.0, 0.0]").replace(
        "[0.0, 1.65, 0.0]", "[0.0, 1633.0, 0.0]"
    )
    sim = dynbody.Simulation.from_toml(text.replace("duration = 20000.0", "duration = 7200.0"), "orbit.toml")
    sim.run()
    assert sim.finished


def test_item9_a_failed_run_keeps_its_recording(tmp_path):
    """`dynbody run` of a run that stops at t = 10 s writes the samples it recorded and says
    the file is partial and where the run stopped (exit 2)."""
    scenario = tmp_path / "lunar.toml"
    falling = LUNAR_TYPO.replace("[1837.4, 0.0, 0.0]", "[1837.4e3, 0.0, 0.0]").replace(
        "[0.0, 1.65, 0.0]", "[0.0, 165.0, 0.0]"
    )
    scenario.write_text(falling + 'file = "lunar.csv"\n')
    done = subprocess.run(
        [sys.executable, "-m", "dynbody", "run", str(scenario), "--no-progress"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2, done
    assert "the run stopped at t = " in done.stderr
    assert "the partial recording (" in done.stderr and "was written to" in done.stderr
    rows = (tmp_path / "lunar.csv").read_text().splitlines()
    assert rows[0].startswith("time,") and len(rows) > 10
    # From Python the samples stay reachable after the error.
    sim = dynbody.load_scenario(scenario)
    with pytest.raises(dynbody.SurfaceImpactError):
        sim.run()
    assert len(sim.recording) == len(rows) - 1 and sim.recording.times[-1] == sim.time


def test_item10_divergence_names_the_body_and_the_time():
    """A state that becomes non-finite inside a step (a rate of 1e200 rad/s about two axes:
    the gyroscopic term ω × Iω overflows) names the body and the step's start, and changes
    nothing."""
    w = free_body_world()
    w.run(0.5, 0.1)
    w.set_state("b", "b.composite_body", ["rate"], ang_vel=[1e200, 1e200, 0.0])
    w.propagate_state("b")
    before = w.state("b.composite_body").position.tolist(), w.time
    with pytest.raises(dynbody.NonFiniteError, match=r"body 'b', step from t = 0\.5 s: .*NaN or infinity"):
        w.step(0.1)
    assert (w.state("b.composite_body").position.tolist(), w.time) == before


def test_item10_a_closed_output_pipe_is_not_an_error(tmp_path, monkeypatch, capsys):
    """`dynbody run … | head -c1`: the reader closing the pipe early ends the command quietly
    with exit 0 (it printed `[Errno 32] Broken pipe` and exited 2: the `except
    BrokenPipeError` came after an `except OSError` that caught it first). The closed pipe is
    a stdout whose writes raise BrokenPipeError, as they do after the reader exits."""
    import io

    from dynbody import cli
    from dynbody.examples import example_path

    class ClosedPipe(io.TextIOBase):
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

        def fileno(self):
            raise io.UnsupportedOperation("no file descriptor")

    monkeypatch.setattr(sys, "stdout", ClosedPipe())
    code = cli.main(["run", str(example_path("tumbling_tug")), "--out", str(tmp_path), "--no-progress"])
    assert code == 0
    assert "Broken pipe" not in capsys.readouterr().err


def test_a_step_whose_propagation_would_overflow_is_refused():
    """The integrated state stays finite but a body frame 1e6 m from it would overflow: the
    step is refused before anything is committed (found by the stateful tests: a run once
    left a structure frame at [5.4e307, inf, inf])."""
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body(
        "far", integration_frame="inertial", mass=1.0, center_of_mass=[0.0, 0.0, 0.0], principal_moments=[1, 1, 1]
    )
    w.add_mass_point("far", "tip", position=[1.0e6, 0.0, 0.0])
    w.register_vehicle_point("far", "tip")
    w.set_state(
        "far",
        "far.composite_body",
        "all",
        position=[1.79e308, 0.0, 0.0],
        velocity=[0.0, 0.0, 0.0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0.0, 0.0, 0.0],
    )
    w.propagate_full_state("far")
    before = w.relative_state("far.composite_body", "inertial").position.copy()
    with pytest.raises(dynbody.InvalidValueError, match="would overflow"):
        w.step(0.1)
    assert np.array_equal(w.relative_state("far.composite_body", "inertial").position, before)
    assert w.time == 0.0
