"""What JEOD logs, recordable (issue 15, item 15): composite and core mass properties, the
collected loads of each category, and the derivatives of any body frame at the current
state — also of a root without ``compute_point_derivatives`` and right after an event.

Oracles: a 1 kg + 2 kg pair docked at 2 s under a constant 0.3 N effector force on the
child (empty space, no rotation): masses 1, 2 then a composite of 3 kg, the force
transmitted to the root (spec eq. 3.10), accelerations F/m (analytic, exact in binary
here: 0.3/1 and 0.3/3 round once), loads set by the events.
"""

import textwrap

import dynbody
import numpy as np
import pytest

SCENARIO = """\
[simulation]
duration = 4.0
step = 0.5

[[frames]]
name = "inertial"
inertial = true

[[bodies]]
name = "child"
integration_frame = "inertial"
mass = 1.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]
  [[bodies.points]]
  name = "port"
  position = [1.0, 0.0, 0.0]

[[bodies]]
name = "root"
integration_frame = "inertial"
mass = 2.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [2.0, 2.0, 2.0]
  [[bodies.points]]
  name = "dock"
  position = [-1.0, 0.0, 0.0]
  orientation = {{ euler_sequence = "yaw_pitch_roll", euler_angles_deg = [180.0, 0.0, 0.0] }}

[[states]]
body = "child"
frame = "composite_body"
position = [-2.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.0]

[[states]]
body = "root"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.0]

[[loads]]
body = "child"
name = "push"
category = "effector"
force = [0.3, 0.0, 0.0]

[[events]]
time = 2.0
attach = {{ child = "child", parent = "root", child_point = "port", parent_point = "dock" }}

[recording]
interval = 0.5
variables = [{variables}]
"""

VARIABLES = [
    "root.composite_body.mass",
    "root.core_body.mass",
    "root.composite_body.center_of_mass",
    "root.composite_body.inertia",
    "root.composite_body.effector_force",
    "root.composite_body.total_force",
    "root.composite_body.environmental_torque",
    "child.composite_body.effector_force",
    "root.composite_body.acceleration",
    "child.composite_body.acceleration",
]


def load(tmp_path, variables=VARIABLES):
    path = tmp_path / "logs.toml"
    path.write_text(textwrap.dedent(SCENARIO.format(variables=", ".join(f'"{v}"' for v in variables))))
    return dynbody.load_scenario(path)


def column(sim, name):
    return np.asarray(sim.recording.column(name))


def test_mass_loads_and_derivatives_are_recorded(tmp_path):
    sim = load(tmp_path)
    sim.run()
    t = np.asarray(sim.recording.times)
    before, after = t < 2.0, t >= 2.0
    assert np.array_equal(column(sim, "root.composite_body.mass[0]"), np.where(before, 2.0, 3.0))
    assert np.array_equal(column(sim, "root.core_body.mass[0]"), np.full(len(t), 2.0))
    # The composite CoM after docking: child CoM at −2 m in the root's structure.
    com = column(sim, "root.composite_body.center_of_mass[0]")
    np.testing.assert_allclose(com[after], -2.0 / 3.0, rtol=0, atol=1e-15)
    assert np.array_equal(com[before], np.zeros(before.sum()))
    # Inertia (9 columns, row-major): before docking the root's own diag(2, 2, 2); after,
    # the parallel-axis theorem adds m_i d_i² about y and z (d = 4/3 m and 2/3 m).
    izz = column(sim, "root.composite_body.inertia[8]")
    expected = 2.0 + 1.0 + 1.0 * (4.0 / 3.0) ** 2 + 2.0 * (2.0 / 3.0) ** 2
    np.testing.assert_allclose(izz[after], expected, rtol=1e-15)
    assert np.array_equal(izz[before], np.full(before.sum(), 2.0))
    # The child's force is its own effector load; after docking it is transmitted to the
    # root (eq. 3.10), in the root's structure axes: the mated points put the child's x
    # axis along the root's (it keeps pushing +x).
    child = column(sim, "child.composite_body.effector_force[0]")
    assert np.array_equal(child, np.full(len(t), 0.3))
    root = column(sim, "root.composite_body.effector_force[0]")
    assert np.array_equal(root[before], np.zeros(before.sum()))
    np.testing.assert_allclose(root[after], 0.3, rtol=0, atol=1e-15)
    assert np.array_equal(column(sim, "root.composite_body.total_force[0]"), root)
    assert np.array_equal(column(sim, "root.composite_body.environmental_torque[2]"), np.zeros(len(t)))
    # Accelerations at every sample, including t = 0 and the event time: F/m.
    a_child = column(sim, "child.composite_body.acceleration[0]")
    a_root = column(sim, "root.composite_body.acceleration[0]")
    np.testing.assert_allclose(a_child[before], 0.3, rtol=0, atol=1e-16)
    assert np.array_equal(a_root[before], np.zeros(before.sum()))
    np.testing.assert_allclose(a_root[after], 0.1, rtol=0, atol=1e-16)
    np.testing.assert_allclose(a_child[after], a_root[after], rtol=0, atol=1e-16)


def test_derivatives_at_the_current_state_from_python(tmp_path):
    sim = load(tmp_path, ["root.composite_body.mass"])
    world = sim.world
    assert world.frame_derivatives("child.composite_body") is None  # nothing computed yet
    world.update_derivatives()
    np.testing.assert_allclose(world.frame_derivatives("child.composite_body").acceleration, [0.3, 0, 0], atol=1e-16)
    sim.run_until(2.0)  # the docking applies at 2 s
    world.update_derivatives()
    a = world.frame_derivatives("root.composite_body").acceleration
    np.testing.assert_allclose(a, [0.1, 0.0, 0.0], rtol=0, atol=1e-16)


def test_bad_variables_are_located_errors(tmp_path):
    for variable, message in [
        ("root.structure.mass", "composite_body"),
        ("root.core_body.effector_force", "composite_body"),
        ("inertial.acceleration", "body frames"),
    ]:
        with pytest.raises(dynbody.ScenarioError, match=message):
            load(tmp_path, [variable])
