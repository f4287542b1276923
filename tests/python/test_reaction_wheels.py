"""Reaction wheels (``World.add_reaction_wheel``): wheel momenta integrated with the state,
entering Euler's equation of the body they sit on.

Oracles: the total angular momentum of body and wheels, ``H_I = T_IBᵀ (I ω + Σ J Ω â)``
(I the body's given inertia, which includes the rotors; Ω the wheels' speeds relative to
the body), is conserved with no external torque whatever the wheels' torques (to RK4's
round-off: 1e-12 relative over 2000 steps); a wheel's spin momentum grows as ``∫ τ dt``
(exactly, for a constant command: ḣ = τ); the speed and torque limits hold.
"""

import math

import dynbody
import numpy as np
import pytest

MOMENTS = np.array([10.0, 12.0, 15.0])
AXES = {"x": [1.0, 0.0, 0.0], "y": [0.0, 1.0, 0.0], "skew": [0.0, 0.6, 0.8]}
J = 0.05


def make_world():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body("sc", integration_frame="inertial", mass=100.0, center_of_mass=[0, 0, 0], principal_moments=MOMENTS)
    w.set_state(
        "sc",
        "sc.structure",
        "all",
        position=[0, 0, 0],
        velocity=[0, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0.02, -0.01, 0.03],
    )
    w.propagate_full_state("sc")
    for k, (name, axis) in enumerate(AXES.items()):
        w.add_reaction_wheel("sc", name, axis=axis, spin_inertia=J, max_torque=0.1, max_speed=600.0, speed=10.0 * k)
    return w


def total_momentum(w):
    s = w.relative_state("sc.composite_body", "inertial")
    h = MOMENTS * s.ang_vel
    for name, axis in AXES.items():
        _, speed = w.wheel_state("sc", name)
        h = h + J * speed * np.asarray(axis)
    return s.matrix.T @ h


def test_total_angular_momentum_is_conserved_under_wheel_torques():
    w = make_world()
    h0 = total_momentum(w)
    w.set_wheel_torque("sc", "x", 0.05)
    w.set_wheel_torque("sc", "skew", -0.02)
    w.run(10.0, 0.01)
    w.set_wheel_torque("sc", "y", 0.08)
    w.set_wheel_torque("sc", "x", -0.03)
    w.run(10.0, 0.01)
    h1 = total_momentum(w)
    assert np.linalg.norm(h1 - h0) / np.linalg.norm(h0) < 1e-12
    # The wheels did turn the body: its rate changed by far more than round-off.
    s = w.relative_state("sc.composite_body", "inertial")
    assert np.linalg.norm(s.ang_vel - [0.02, -0.01, 0.03]) > 1e-2


def test_spin_momentum_integrates_the_torque_and_the_limits_hold():
    w = make_world()
    h0, _ = w.wheel_state("sc", "y")
    w.set_wheel_torque("sc", "y", 0.5)  # clamped to max_torque = 0.1 N·m
    w.run(5.0, 0.01)
    h1, _ = w.wheel_state("sc", "y")
    assert abs((h1 - h0) - 0.1 * 5.0) < 1e-12
    # Spin up against the speed limit: J Ω stops growing at 600 rad/s (to one step's ḣ h).
    w2 = make_world()
    w2.set_wheel_torque("sc", "x", 0.1)
    w2.run(400.0, 0.1)
    _, speed = w2.wheel_state("sc", "x")
    assert 600.0 <= speed < 600.0 + 0.1 * 0.1 / J + 1.0
    assert math.isfinite(speed)


@pytest.mark.parametrize(
    ("kwargs", "text"),
    [
        ({"axis": [1.0, 1.0, 0.0], "spin_inertia": J}, "unit vector"),
        ({"axis": [1.0, 0.0, 0.0], "spin_inertia": 0.0}, "spin inertia must be finite and > 0"),
        ({"axis": [1.0, 0.0, 0.0], "spin_inertia": J, "max_torque": -1.0}, "max_torque must be > 0"),
    ],
)
def test_bad_wheels_are_refused(kwargs, text):
    w = make_world()
    with pytest.raises(dynbody.InvalidValueError, match=text):
        w.add_reaction_wheel("sc", "bad", **kwargs)
    assert w.wheels("sc") == list(AXES)
    with pytest.raises(dynbody.DuplicateNameError):
        w.add_reaction_wheel("sc", "x", axis=[1, 0, 0], spin_inertia=J)
    with pytest.raises(dynbody.UnknownNameError):
        w.set_wheel_torque("sc", "z", 0.1)


def test_wheel_speeds_are_recordable_and_events_command_torques(tmp_path):
    """The verification scenario with a recording of the wheels: the recorded speeds and
    momenta are those ``wheel_state`` gives, and the 20 s event's command took effect (the y
    wheel's momentum grows at the clamped 0.1 N·m from then on)."""
    from dynbody.examples import verification_scenarios_dir

    text = (verification_scenarios_dir() / "reaction_wheels.toml").read_text()
    text += '\n[recording]\ninterval = 1.0\nvariables = ["sc.composite_body.wheel_speeds", "sc.composite_body.wheel_momenta"]\n'
    path = tmp_path / "wheels.toml"
    path.write_text(text)
    sim = dynbody.load_scenario(path)
    sim.run()
    rec = sim.recording
    for k, name in enumerate(AXES):
        momentum, speed = sim.world.wheel_state("sc", name)
        assert rec.column(f"sc.composite_body.wheel_speeds[{k}]")[-1] == speed
        assert rec.column(f"sc.composite_body.wheel_momenta[{k}]")[-1] == momentum
    h = rec.column("sc.composite_body.wheel_momenta[1]")
    times = list(rec.times)
    i20, i30 = times.index(20.0), times.index(30.0)
    assert abs((h[i30] - h[i20]) - 0.1 * 10.0) < 1e-12
    assert abs(h[i20] - h[0]) < 1e-12  # no command on y before 20 s
    # Without wheels the variable is refused, at its line.
    head = text.split("[[reaction_wheels]]")[0]
    head += '\n[recording]\ninterval = 1.0\nvariables = ["sc.composite_body.wheel_speeds"]\n'
    with pytest.raises(dynbody.ScenarioError, match="no reaction wheels"):
        dynbody.Simulation.from_toml(head, "x.toml")
