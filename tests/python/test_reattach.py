"""JEOD's BodyReattach (issue 15, item 12): ``reattach = { child, parent, ... }`` moves an
attached child to a new place on its parent, keeping it attached, with linear momentum and
the angular momentum about the new composite CoM conserved (spec eqs. 3.1–3.6, the same
bookkeeping as an in-flight attachment). Oracle: the momenta summed here over the bodies'
core frames and core mass properties before and after (as the verification cases do).
Tolerance 1e-12 relative (the conservation laws hold to round-off)."""

import textwrap

import dynbody
import numpy as np
import pytest

SCENARIO = """\
[simulation]
duration = 6.0
step = 0.5

[[frames]]
name = "inertial"
inertial = true

[[bodies]]
name = "arm"
integration_frame = "inertial"
mass = 1.0
center_of_mass = [0.5, 0.0, 0.0]
principal_moments = [1.0, 2.0, 2.5]

[[bodies]]
name = "hub"
integration_frame = "inertial"
mass = 5.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [5.0, 6.0, 7.0]

[[states]]
body = "hub"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.1, 0.2, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.01, 0.02, 0.05]

[[states]]
body = "arm"
frame = "composite_body"
position = [3.0, 0.0, 0.0]
velocity = [0.1, 0.3, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.05]

[[events]]
time = 1.0
attach = {{ child = "arm", parent = "hub", position = [2.5, 0.0, 0.0], orientation = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }} }}

[[events]]
time = 3.0
reattach = {{ child = "arm", parent = "{parent}", position = [0.0, 2.0, 0.5], orientation = {{ euler_sequence = "yaw_pitch_roll", euler_angles_deg = [90.0, 0.0, 0.0] }} }}
"""


def momenta(world, bodies, about, v_about):
    linear = np.zeros(3)
    angular = np.zeros(3)
    for b in bodies:
        s = world.relative_state(f"{b}.core_body", "inertial")
        core = world.core(b)
        linear += core.mass * s.velocity
        angular += core.mass * np.cross(s.position - about, s.velocity - v_about) + s.matrix.T @ (
            core.inertia @ s.ang_vel
        )
    return linear, angular


def test_reattach_moves_the_child_and_conserves_momentum(tmp_path):
    path = tmp_path / "reattach.toml"
    path.write_text(textwrap.dedent(SCENARIO.format(parent="hub")))
    sim = dynbody.load_scenario(path)
    world = sim.world
    sim.run_until(2.5)
    world.step(0.5)  # at 3 s, before the event
    composite = world.relative_state("hub.composite_body", "inertial")
    sim.run_until(3.0)  # the reattachment
    after = world.relative_state("hub.composite_body", "inertial")
    assert world.parent_body("arm") == "hub"
    # The arm's structure is where the event puts it in the hub's structure.
    rel = world.relative_state("arm.structure", "hub.structure")
    np.testing.assert_allclose(rel.position, [0.0, 2.0, 0.5], rtol=0, atol=1e-12)
    expected = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # yaw 90°
    np.testing.assert_allclose(rel.matrix, expected, rtol=0, atol=1e-15)
    assert np.linalg.norm(after.position - composite.position) > 0.1  # the composite CoM moved


def test_reattach_momentum(tmp_path):
    path = tmp_path / "reattach.toml"
    path.write_text(textwrap.dedent(SCENARIO.format(parent="hub")))
    sim = dynbody.load_scenario(path)
    world = sim.world
    sim.run_until(2.5)
    world.step(0.5)
    bodies = ("arm", "hub")
    before = {b: world.relative_state(f"{b}.core_body", "inertial") for b in bodies}
    sim.run_until(3.0)
    after_com = world.relative_state("hub.composite_body", "inertial")
    about, v_about = after_com.position, after_com.velocity
    linear_after, angular_after = momenta(world, bodies, about, v_about)
    linear_before = sum(world.core(b).mass * before[b].velocity for b in bodies)
    angular_before = sum(
        world.core(b).mass * np.cross(before[b].position - about, before[b].velocity - v_about)
        + before[b].matrix.T @ (world.core(b).inertia @ before[b].ang_vel)
        for b in bodies
    )
    assert np.linalg.norm(linear_after - linear_before) <= 1e-12 * np.linalg.norm(linear_before)
    assert np.linalg.norm(angular_after - angular_before) <= 1e-12 * np.linalg.norm(angular_before)


def test_reattach_to_another_parent_is_refused(tmp_path):
    path = tmp_path / "reattach.toml"
    path.write_text(
        textwrap.dedent(
            SCENARIO.format(parent="arm").replace('child = "arm", parent = "arm"', 'child = "hub", parent = "arm"')
        )
    )
    sim = dynbody.load_scenario(path)
    with pytest.raises(dynbody.DynbodyError, match="must be attached directly"):
        sim.run()
    assert sim.world.parent_body("arm") == "hub"  # nothing changed by the refused event
