"""World time steps from Python: stepping and runs, the clock, integration methods, gravity,
loads (forces, torques, wrenches, categories, collection over a two-body tree) and the
frames' accelerations after a step — each against a hand computation.

Tolerances. The uniform-acceleration runs are integrated exactly by every Runge–Kutta
method of order ≥ 2 (the solution is a quadratic in t), so x = ½at² holds to round-off:
≈ 1e-16 relative per step, a few 1e-14 after 100 steps; the required 1e-9 leaves a large
margin while catching any wrong factor (a ½ missing is O(1)). The collected loads are at
most a rotation, a cross product and a few sums of O(1..10) numbers: each within a few ulps
(1e-15 absolute) of the hand sums, compared at 1e-12 absolute. The accelerations after one
step are the same formulas evaluated at the committed state: 1e-12 absolute on O(1..10)
m/s².
"""

import math

import dynbody
import numpy as np
import pytest
from dynbody import (
    DuplicateNameError,
    IncompleteStateError,
    InvalidValueError,
    NonFiniteError,
    TimeError,
    UnknownNameError,
)

INTEGRATORS = [
    "euler",
    "symplectic_euler",
    "rk2_heun",
    "rk2_midpoint",
    "rk4",
    "rkf45",
    "rkf78",
    "abm4",
    "velocity_verlet",
    "beeman",
]


def free_body(mass=50.0, moments=(10.0, 20.0, 30.0), position=(0, 0, 0), velocity=(0, 0, 0), ang_vel=(0, 0, 0)):
    """A world with one body at rest (or at the given state) in the inertial frame 'space',
    with a vehicle point 'craft.cg' at its centre of mass."""
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    w.add_body("craft", integration_frame="space", mass=mass, center_of_mass=[0, 0, 0], principal_moments=list(moments))
    w.add_mass_point("craft", "cg", position=[0, 0, 0])
    w.register_vehicle_point("craft", "cg")
    w.set_state(
        "craft",
        "craft.composite_body",
        "all",
        position=position,
        velocity=velocity,
        quaternion=[1, 0, 0, 0],
        ang_vel=ang_vel,
    )
    w.propagate_state("craft")
    return w


def rel(actual, expected):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    return np.max(np.abs(actual - expected)) / np.max(np.abs(expected))


# --- stepping and the clock ---------------------------------------------------------------


def test_constant_force_gives_half_a_t_squared():
    w = free_body(mass=50.0)
    force = np.array([3.0, -2.0, 1.0])
    w.add_force("craft", "thruster", force)
    a = force / 50.0
    assert w.run(10.0, 0.1) == 100
    assert w.time == 10.0 and w.time_nanoseconds == 10_000_000_000
    s = w.state("craft.composite_body")
    assert rel(s.position, 0.5 * a * 10.0**2) < 1e-9
    assert rel(s.velocity, a * 10.0) < 1e-9
    np.testing.assert_array_equal(s.ang_vel, [0, 0, 0])
    np.testing.assert_array_equal(s.quaternion, [1, 0, 0, 0])


@pytest.mark.parametrize("integrator", ["rk2_heun", "rk4", "rkf78", "abm4", "velocity_verlet", "beeman"])
def test_uniform_gravity_plus_force_is_exact_for_second_order_methods(integrator):
    w = free_body(mass=4.0, velocity=(1.0, 0.0, 0.0))
    w.set_integrator(integrator)
    w.set_gravity("uniform", acceleration=[0.0, 0.0, -9.81])
    w.add_force("craft", "push", [0.0, 2.0, 0.0])
    w.run(3.0, 0.05)
    a = np.array([0.0, 0.5, -9.81])
    t = 3.0
    s = w.state("craft.composite_body")
    assert rel(s.position, np.array([1.0, 0, 0]) * t + 0.5 * a * t * t) < 1e-9
    assert rel(s.velocity, np.array([1.0, 0, 0]) + a * t) < 1e-9


def test_run_shortens_the_last_step_and_ends_exactly():
    w = free_body()
    assert w.run(1.05, 0.1) == 11
    assert w.time_nanoseconds == 1_050_000_000
    assert w.run(0.0, 0.1) == 0
    w.step(0.25)
    assert w.time_nanoseconds == 1_300_000_000


def test_clock_is_exact_over_many_steps():
    w = free_body()
    assert w.run(100.0, 0.01) == 10_000
    assert w.time == 100.0 and w.time_nanoseconds == 100 * 10**9


def test_epoch_and_now():
    w = free_body()
    assert w.epoch == dynbody.Epoch("2000-01-01T12:00:00 TT")
    w.set_epoch("2026-12-12T00:00:00 UTC")
    assert w.epoch == dynbody.Epoch("2026-12-12T00:00:00 UTC") and w.time == 0.0
    w.run(90.0, 1.0)
    assert w.now() == dynbody.Epoch("2026-12-12T00:01:30 UTC")
    w.set_epoch(dynbody.Epoch("2030-01-01T00:00:00 TAI"))
    assert w.time == 0.0 and w.now() == dynbody.Epoch("2030-01-01T00:00:00 TAI")
    with pytest.raises(TimeError):
        w.set_epoch("not an epoch")
    with pytest.raises(TypeError):
        w.set_epoch(12.0)


def test_integrator_names():
    w = dynbody.World()
    assert w.integrator == "rk4"
    for name in INTEGRATORS:
        w.set_integrator(name)
        assert w.integrator == name
    with pytest.raises(UnknownNameError, match="unknown integrator 'RK5'.*rk2_heun.*beeman"):
        w.set_integrator("RK5")
    assert w.integrator == "beeman"
    w.reset_integrators()


def test_step_errors_change_nothing():
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    w.add_body("half", integration_frame="space", mass=1.0, center_of_mass=[0, 0, 0], inertia=np.eye(3))
    w.set_attitude("half", "half.composite_body", quaternion=[1, 0, 0, 0])
    w.propagate_state("half")
    with pytest.raises(IncompleteStateError, match="half"):
        w.step(0.1)
    assert w.time == 0.0
    w = free_body()
    for bad, error in [(math.nan, NonFiniteError), (0.0, TimeError), (-1.0, TimeError), (1e11, TimeError)]:
        with pytest.raises(error):
            w.step(bad)
        with pytest.raises(error):
            w.run(1.0, bad)
    with pytest.raises(TimeError):
        w.run(-1.0, 0.1)
    assert w.time == 0.0


def test_gravity_arguments():
    w = free_body(position=(7.0e6, 0.0, 0.0))
    w.set_gravity("none")
    w.set_gravity()
    for kwargs in [
        dict(kind="uniform"),
        dict(kind="uniform", mu=1.0),
        dict(kind="point_mass"),
        dict(kind="point_mass", acceleration=[0, 0, 1]),
        dict(kind="none", mu=1.0),
        dict(kind="sun"),
        dict(kind="uniform", acceleration=[0, 1]),
    ]:
        with pytest.raises(InvalidValueError):
            w.set_gravity(**kwargs)
    with pytest.raises(NonFiniteError):
        w.set_gravity("point_mass", mu=math.inf)
    mu = 3.986004418e14
    w.set_gravity("point_mass", mu=mu)
    w.step(1.0)
    r = w.state("craft.composite_body").position
    d = w.frame_derivatives("craft.cg")  # a vehicle point at the centre of mass
    assert rel(d.acceleration, -mu * r / np.linalg.norm(r) ** 3) < 1e-12
    np.testing.assert_allclose(d.non_gravitational_acceleration, 0.0, atol=1e-12)


# --- loads ------------------------------------------------------------------------------


def test_load_management():
    w = free_body()
    w.add_force("craft", "f", [1, 2, 3])
    w.add_torque("craft", "t", [0, 0, 1], category="environmental")
    w.add_wrench("craft", "jet", force=[1, 0, 0], point=[0, 1, 0], category="non_transmitted")
    loads = w.loads("craft")
    assert [(l.name, l.category, l.kind, l.active) for l in loads] == [
        ("f", "effector", "force", True),
        ("t", "environmental", "torque", True),
        ("jet", "non_transmitted", "wrench", True),
    ]
    np.testing.assert_array_equal(loads[0].force, [1, 2, 3])
    assert loads[0].torque is None and loads[0].point is None  # a force has neither
    assert repr(loads[0]) == 'Load("f", category="effector", force=[1.0, 2.0, 3.0], active=True)'
    np.testing.assert_array_equal(loads[2].torque, [0, 0, 0])
    np.testing.assert_array_equal(loads[2].point, [0, 1, 0])

    w.set_force("craft", "f", [4, 5, 6])
    w.set_torque("craft", "t", [0, 1, 0])
    w.set_wrench("craft", "jet", torque=[0, 0, 2])
    w.set_wrench("craft", "jet", force=[0, 3, 0], point=[1, 0, 0])
    w.set_load_active("craft", "t", False)
    loads = w.loads("craft")
    np.testing.assert_array_equal(loads[0].force, [4, 5, 6])
    np.testing.assert_array_equal(loads[1].torque, [0, 1, 0])
    assert loads[1].active is False
    np.testing.assert_array_equal(loads[2].force, [0, 3, 0])
    np.testing.assert_array_equal(loads[2].torque, [0, 0, 2])
    np.testing.assert_array_equal(loads[2].point, [1, 0, 0])


def test_load_errors_change_nothing():
    w = free_body()
    w.add_force("craft", "f", [1, 2, 3])
    w.add_torque("craft", "t", [0, 0, 1])
    before = w.loads("craft")
    with pytest.raises(DuplicateNameError, match="craft.f"):
        w.add_torque("craft", "f", [0, 0, 1])
    with pytest.raises(UnknownNameError, match="unknown load category 'thrust'.*non_transmitted"):
        w.add_force("craft", "g", [0, 0, 1], category="thrust")
    with pytest.raises(UnknownNameError, match="body"):
        w.add_force("nobody", "g", [0, 0, 1])
    with pytest.raises(InvalidValueError):
        w.add_force("craft", " padded ", [0, 0, 1])
    with pytest.raises(InvalidValueError, match="shape"):
        w.add_force("craft", "g", [0, 1])
    with pytest.raises(NonFiniteError, match="craft.g"):
        w.add_force("craft", "g", [0, math.nan, 1])
    with pytest.raises(InvalidValueError, match="it is a torque"):
        w.set_force("craft", "t", [1, 0, 0])
    with pytest.raises(InvalidValueError, match="it is a force"):
        w.set_wrench("craft", "f", force=[1, 0, 0])
    with pytest.raises(UnknownNameError, match="craft.nothing"):
        w.set_load_active("craft", "nothing", False)
    with pytest.raises(NonFiniteError):
        w.set_force("craft", "f", [math.inf, 0, 0])
    after = w.loads("craft")
    assert len(after) == len(before) == 2
    for a, b in zip(after, before):
        assert a == b  # frozen Load results compare field by field, arrays exactly


def two_body_tree():
    """bus (100 kg) with arm (20 kg) attached at an explicit pose turned 90° about z, loads of
    every kind and category on both."""
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    w.add_body("bus", integration_frame="space", mass=100.0, center_of_mass=[0.5, 0, 0], principal_moments=[10, 20, 30])
    w.add_body("arm", integration_frame="space", mass=20.0, center_of_mass=[0.2, 0.1, 0], principal_moments=[1, 2, 2])
    q = dynbody.left_quaternion_from_axis_angle([0, 0, 1], math.pi / 2)
    w.attach_at_initialization("arm", "bus", position=[2.0, 0.0, 0.5], quaternion=q)
    w.add_force("bus", "main", [1.0, 2.0, 3.0])
    w.add_torque("bus", "solar", [0.1, 0.0, 0.0], category="environmental")
    w.add_wrench(
        "bus", "drag", force=[0, 0, 5.0], point=[1.0, 1.0, 0.0], torque=[0, 0.2, 0], category="non_transmitted"
    )
    w.add_force("arm", "rcs", [0.0, 1.0, 0.0])
    w.add_wrench("arm", "plume", force=[1.0, 0, 0], point=[0.5, 0, 0], torque=[0, 0, 0.3], category="environmental")
    w.add_torque("arm", "gg", [5.0, 5.0, 5.0], category="non_transmitted")
    return w, dynbody.matrix_from_left_quaternion(q), np.array([2.0, 0.0, 0.5])


def test_collected_loads_of_a_two_body_tree_against_hand_sums():
    w, t_pc, p = two_body_tree()
    c_arm = np.array([0.2, 0.1, 0.0])  # arm alone: its composite CoM is its core CoM
    np.testing.assert_array_equal(w.composite("arm").center_of_mass, c_arm)
    r_arm = p + t_pc.T @ c_arm  # arm's CoM in bus structure
    com = (100.0 * np.array([0.5, 0, 0]) + 20.0 * r_arm) / 120.0
    np.testing.assert_allclose(w.composite("bus").center_of_mass, com, atol=1e-14)

    arm = w.collected_loads("arm")
    plume_torque = np.array([0, 0, 0.3]) + np.cross(np.array([0.5, 0, 0]) - c_arm, [1.0, 0, 0])
    expected_arm = {
        "effector": ([0, 1.0, 0], [0, 0, 0]),
        "environmental": ([1.0, 0, 0], plume_torque),
        "non_transmitted": ([0, 0, 0], [5.0, 5.0, 5.0]),
    }
    for category, (f, tq) in expected_arm.items():
        np.testing.assert_allclose(arm.category(category).force, f, atol=1e-12, err_msg=category)
        np.testing.assert_allclose(arm.category(category).torque, tq, atol=1e-12, err_msg=category)

    bus = w.collected_loads("bus")
    moved = lambda f: t_pc.T @ np.asarray(f, float)  # noqa: E731 - arm axes to bus axes
    arm_rcs, arm_plume = moved([0, 1.0, 0]), moved([1.0, 0, 0])
    expected_bus = {
        "effector": (np.array([1.0, 2.0, 3.0]) + arm_rcs, np.cross(r_arm - com, arm_rcs)),
        "environmental": (arm_plume, np.array([0.1, 0, 0]) + moved(plume_torque) + np.cross(r_arm - com, arm_plume)),
        # The arm's non-transmitted torque stays with the arm.
        "non_transmitted": ([0, 0, 5.0], np.array([0, 0.2, 0]) + np.cross(np.array([1.0, 1.0, 0]) - com, [0, 0, 5.0])),
    }
    for category, (f, tq) in expected_bus.items():
        np.testing.assert_allclose(bus.category(category).force, f, atol=1e-12, err_msg=category)
        np.testing.assert_allclose(bus.category(category).torque, tq, atol=1e-12, err_msg=category)
    np.testing.assert_allclose(bus.total_force, sum(np.asarray(v[0], float) for v in expected_bus.values()), atol=1e-12)
    np.testing.assert_allclose(
        bus.total_torque, sum(np.asarray(v[1], float) for v in expected_bus.values()), atol=1e-12
    )
    assert bus.effector == bus.category("effector") and repr(bus).startswith("CollectedLoads(total_force=[")


def test_inactive_loads_are_not_collected():
    w, t_pc, _ = two_body_tree()
    w.set_load_active("bus", "main", False)
    w.set_load_active("arm", "rcs", False)
    bus = w.collected_loads("bus")
    np.testing.assert_allclose(bus.effector.force, 0.0, atol=1e-15)
    np.testing.assert_allclose(bus.effector.torque, 0.0, atol=1e-15)
    w.set_load_active("arm", "rcs", True)
    np.testing.assert_allclose(w.collected_loads("bus").effector.force, t_pc.T @ [0, 1.0, 0], atol=1e-15)


# --- accelerations after a step -----------------------------------------------------------


def test_frame_derivatives_after_a_step():
    """At vehicle points (the frames the engine computes them for, spec §3.4.17): one at the
    centre of mass and one 1 m off it, on a body pushed by a force and spun up by a torque
    about a principal axis (so ω stays along it and ω̇ = τ/I_z exactly)."""
    g = np.array([0.0, 0.0, -9.81])
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    w.add_body("probe", integration_frame="space", mass=10.0, center_of_mass=[0.5, 0, 0], principal_moments=[2, 3, 4])
    for name, position in [("cg", [0.5, 0, 0]), ("tip", [1.5, 0, 0])]:
        w.add_mass_point("probe", name, position=position)
        w.register_vehicle_point("probe", name)
    w.set_state(
        "probe",
        "probe.composite_body",
        "all",
        position=[0, 0, 0],
        velocity=[0, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0],
    )
    w.propagate_state("probe")
    w.set_gravity("uniform", acceleration=g)
    w.add_force("probe", "push", [2.0, 0, 0])
    w.add_torque("probe", "spin", [0, 0, 0.4])
    assert w.frame_derivatives("probe.cg") is None  # no step yet
    assert w.frame_derivatives("space") is None  # not a body frame
    with pytest.raises(UnknownNameError):
        w.frame_derivatives("nowhere")

    w.step(0.1)
    s = w.state("probe.composite_body")
    alpha = np.array([0, 0, 0.1])
    np.testing.assert_allclose(s.ang_vel, alpha * 0.1, atol=1e-15)
    t_ib = s.matrix
    a_cm = t_ib.T @ np.array([2.0, 0, 0]) / 10.0 + g  # the force turns with the body
    d = w.frame_derivatives("probe.cg")
    assert isinstance(d, dynbody.FrameDerivatives) and repr(d).startswith("FrameDerivatives(acceleration=[")
    np.testing.assert_allclose(d.acceleration, a_cm, atol=1e-12)
    np.testing.assert_allclose(d.non_gravitational_acceleration, a_cm - g, atol=1e-12)
    np.testing.assert_allclose(d.angular_acceleration, alpha, atol=1e-12)

    r = np.array([1.0, 0, 0])  # tip relative to the CoM, body axes
    omega = s.ang_vel
    a_tip = a_cm + t_ib.T @ (np.cross(alpha, r) + np.cross(omega, np.cross(omega, r)))
    tip = w.frame_derivatives("probe.tip")
    np.testing.assert_allclose(tip.acceleration, a_tip, atol=1e-12)
    np.testing.assert_allclose(tip.non_gravitational_acceleration, a_tip - g, atol=1e-12)
    np.testing.assert_allclose(tip.angular_acceleration, alpha, atol=1e-12)


def test_world_documents_the_new_api():
    for name in [
        "step",
        "run",
        "set_epoch",
        "set_integrator",
        "reset_integrators",
        "set_gravity",
        "add_force",
        "add_torque",
        "add_wrench",
        "set_force",
        "set_torque",
        "set_wrench",
        "set_load_active",
        "loads",
        "collected_loads",
        "frame_derivatives",
        "now",
    ]:
        assert len(getattr(dynbody.World, name).__doc__ or "") > 40, name
    assert "structural frame" in dynbody.World.add_force.__doc__
    assert "Time steps" in dynbody.World.__doc__


def test_user_states_integrate_with_the_body_and_exceptions_surface():
    """A user ODE in lockstep (spec §3.1): y0' = -0.1 y0 (exact 2 e^{-0.1 t}) and y1' = |ω|
    (the accumulated rotation angle of a body spinning at 0.3 rad/s about a principal axis:
    0.3 t). RK4 at 0.01 s over 10 s: errors at round-off level (1e-12 is generous)."""
    import math

    import dynbody
    import numpy as np

    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body(
        "b", integration_frame="inertial", mass=10.0, center_of_mass=[0, 0, 0], principal_moments=[1.0, 2.0, 3.0]
    )
    w.set_state(
        "b",
        "b.composite_body",
        ["position", "velocity", "attitude", "rate"],
        position=[0, 0, 0],
        velocity=[0, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0.3],
    )
    w.propagate_full_state("b")
    w.set_user_states("b", [2.0, 0.0], lambda t, r, v, q, omega, y: [-0.1 * y[0], float(np.linalg.norm(omega))])
    w.run(10.0, 0.01)
    y = w.user_states("b")
    assert abs(y[0] - 2.0 * math.exp(-1.0)) < 1e-12
    assert abs(y[1] - 3.0) < 1e-12

    def broken(t, r, v, q, omega, y):
        raise ZeroDivisionError("bad model")

    w.set_user_states("b", [1.0], broken)
    before = w.state("b.structure").position.copy(), w.time
    with pytest.raises(ZeroDivisionError, match="bad model"):
        w.step(0.01)
    assert w.time == before[1] and (w.state("b.structure").position == before[0]).all()
    assert w.user_states("b") == [1.0]
    w.set_user_states("b", [1.0], lambda *args: [1.0, 2.0])
    with pytest.raises(dynbody.InvalidValueError, match="has 2 values"):
        w.step(0.01)
