"""Inputs JEOD accepts (issue 15, item 14): principal moments that break the triangle
inequality (``allow_nonphysical_inertia``) and detach events of bodies that are not attached
(``on_invalid_event = "warn"``)."""

import textwrap

import dynbody
import numpy as np
import pytest

SLUG_FT2 = 1.3558179483314004  # kg·m² per slug·ft² (14.593903 kg × 0.3048² m²)
APOLLO_MOMENTS = [1e5 * SLUG_FT2, 2e5 * SLUG_FT2, 4e5 * SLUG_FT2]  # JEOD's Apollo example


def world_with(**kwargs):
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body("csm", integration_frame="inertial", mass=1.0e4, center_of_mass=[0.0, 0.0, 0.0], **kwargs)
    return w


def test_nonphysical_principal_moments_are_refused_unless_allowed():
    with pytest.raises(dynbody.InvalidInertiaError, match="triangle"):
        world_with(principal_moments=APOLLO_MOMENTS)
    w = world_with(principal_moments=APOLLO_MOMENTS, allow_nonphysical_inertia=True, compute_point_derivatives=True)
    np.testing.assert_array_equal(w.composite("csm").inertia, np.diag(APOLLO_MOMENTS))
    # The equations of motion still hold: ω̇ = I⁻¹(−ω × Iω) (Euler's equations, spec eq.
    # 3.19 without torque), computed here; the engine's derivative at the state agrees to
    # a few ulp of |ω̇| ~ 1e-3 rad/s² (tolerance 1e-17 rad/s²).
    w.set_position("csm", "csm.composite_body", [0.0, 0.0, 0.0])
    w.set_velocity("csm", "csm.composite_body", [0.0, 0.0, 0.0])
    w.set_attitude("csm", "csm.composite_body", quaternion=[1.0, 0.0, 0.0, 0.0])
    omega = np.array([0.01, 0.02, -0.03])
    w.set_attitude_rate("csm", "csm.composite_body", omega)
    w.run(0.1, 0.1)
    s = w.relative_state("csm.composite_body", "inertial")
    inertia = np.diag(APOLLO_MOMENTS)
    expected = np.linalg.solve(inertia, -np.cross(s.ang_vel, inertia @ s.ang_vel))
    got = w.frame_derivatives("csm.composite_body").angular_acceleration
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-17)
    # Still positive definite: a non-positive moment is refused even when allowed.
    with pytest.raises(dynbody.InvalidInertiaError, match="positive"):
        world_with(principal_moments=[1.0, 2.0, -4.0], allow_nonphysical_inertia=True)


def test_the_scenario_key_and_set_mass(tmp_path):
    body = """\
        [simulation]
        duration = 1.0
        step = 0.5

        [[frames]]
        name = "inertial"
        inertial = true

        [[bodies]]
        name = "csm"
        integration_frame = "inertial"
        mass = 1.0e4
        center_of_mass = [0.0, 0.0, 0.0]
        principal_moments = {moments}
        {allow}
        """
    path = tmp_path / "a.toml"
    path.write_text(textwrap.dedent(body.format(moments=APOLLO_MOMENTS, allow="")))
    with pytest.raises(dynbody.ScenarioError, match="a.toml:[0-9]+:.*triangle"):
        dynbody.load_scenario(path)
    path.write_text(textwrap.dedent(body.format(moments=APOLLO_MOMENTS, allow="allow_nonphysical_inertia = true")))
    sim = dynbody.load_scenario(path)
    np.testing.assert_array_equal(sim.world.composite("csm").inertia, np.diag(APOLLO_MOMENTS))


SCENARIO = """\
[simulation]
duration = 4.0
step = 0.5
{on_invalid}

[[frames]]
name = "inertial"
inertial = true

[[bodies]]
name = "a"
integration_frame = "inertial"
mass = 1.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]

[[bodies]]
name = "b"
integration_frame = "inertial"
mass = 1.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]

[[states]]
body = "a"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [1.0, 0.0, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.1, 0.0]

[[states]]
body = "b"
frame = "composite_body"
position = [5.0, 0.0, 0.0]
velocity = [0.0, 1.0, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.0]

{events}
"""

NO_OPS = """\
[[events]]
time = 1.0
detach = { child = "a" }

[[events]]
time = 2.0
detach = { child = "a", parent = "b" }

[[events]]
time = 3.0
detach_from_frame = { body = "b" }
"""


def test_detach_events_of_bodies_not_attached_warn_or_stop(tmp_path):
    """``on_invalid_event = "warn"``: each no-op event is a warning naming it, and the run is
    bit-identical to one without those events (nothing changed); the default stops the run
    at the first one with the engine's error."""
    path = tmp_path / "e.toml"
    path.write_text(SCENARIO.format(on_invalid="", events=""))
    reference = dynbody.load_scenario(path)
    reference.run()
    path.write_text(SCENARIO.format(on_invalid='on_invalid_event = "warn"', events=NO_OPS))
    sim = dynbody.load_scenario(path)
    assert sim.on_invalid_event == "warn"
    sim.run()
    assert len(sim.warnings) == 3, sim.warnings
    assert "t = 1 s" in sim.warnings[0] and "'a' is not attached to a parent" in sim.warnings[0]
    assert "'a' is not attached to 'b'" in sim.warnings[1]
    assert "'b' is not attached to a frame" in sim.warnings[2]
    for body in ("a", "b"):
        x = sim.world.relative_state(f"{body}.composite_body", "inertial")
        y = reference.world.relative_state(f"{body}.composite_body", "inertial")
        assert np.array_equal(x.position, y.position) and np.array_equal(x.matrix, y.matrix)
    path.write_text(SCENARIO.format(on_invalid="", events=NO_OPS))
    strict = dynbody.load_scenario(path)
    assert strict.on_invalid_event == "error"
    with pytest.raises(dynbody.DynbodyError, match="not attached"):
        strict.run()
    assert strict.warnings == []
    with pytest.raises(dynbody.UnknownNameError):
        strict.on_invalid_event = "ignore"
