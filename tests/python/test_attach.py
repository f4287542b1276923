"""Attaching and detaching DynBodies in flight from Python (spec §3.3.1): momentum conserved
at attach (computed here from each body's core frame and core mass properties), core states
unchanged at detach, the errors."""

import dynbody
import numpy as np
import pytest


def world():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    for name, mass, com in [("station", 4000.0, [0.5, 0.0, 0.0]), ("visitor", 800.0, [-0.3, 0.1, 0.0])]:
        w.add_body(
            name,
            integration_frame="inertial",
            mass=mass,
            center_of_mass=com,
            principal_moments=[mass * 2.0, mass * 3.0, mass * 3.5],
        )
    w.add_mass_point("station", "port", position=[5.0, 0.0, 0.0])
    w.add_mass_point("visitor", "dock", position=[-1.0, 0.0, 0.0])
    q = dynbody.left_quaternion_from_axis_angle([0.0, 0.0, 1.0], np.pi)
    w.set_state(
        "station",
        "station.composite_body",
        ["position", "velocity", "attitude", "rate"],
        position=[0, 0, 0],
        velocity=[1.0, 0.0, 0.0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0.01],
    )
    # The visitor arrives facing the port (turned 180° about z), closing at 0.05 m/s.
    w.set_state(
        "visitor",
        "visitor.composite_body",
        ["position", "velocity", "attitude", "rate"],
        position=[6.3, 0.0, 0.0],
        velocity=[0.95, 0.06, 0.0],
        quaternion=q,
        ang_vel=[0.0, 0.002, 0.0],
    )
    w.propagate_full_state("station")
    w.propagate_full_state("visitor")
    return w


def momenta(w, about, v_about):
    p = np.zeros(3)
    l = np.zeros(3)
    for body in ("station", "visitor"):
        s = w.relative_state(f"{body}.core_body", "inertial")
        core = w.core(body)
        p += core.mass * s.velocity
        l += core.mass * np.cross(s.position - about, s.velocity - v_about) + s.matrix.T @ (core.inertia @ s.ang_vel)
    return p, l


def system_com(w):
    m = sum(w.core(b).mass for b in ("station", "visitor"))
    r = sum(w.core(b).mass * w.relative_state(f"{b}.core_body", "inertial").position for b in ("station", "visitor"))
    v = sum(w.core(b).mass * w.relative_state(f"{b}.core_body", "inertial").velocity for b in ("station", "visitor"))
    return r / m, v / m


def test_docking_conserves_momentum_and_undocking_keeps_core_states():
    w = world()
    p0, _ = momenta(w, np.zeros(3), np.zeros(3))
    # The momentum about the post-docking CoM: dock a copy to learn where that is.
    probe = world()
    probe.attach("visitor", "station", child_point="dock", parent_point="port")
    r_plus, v_plus = system_com(probe)
    _, l0 = momenta(w, r_plus, v_plus)
    w.attach("visitor", "station", child_point="dock", parent_point="port")
    assert w.parent_body("visitor") == "station"
    p1, l1 = momenta(w, r_plus, v_plus)
    # Sums of a few terms of size ~5e3 kg·m/s and ~1e3 kg·m²/s: 1e-12 relative is ~1e4 ulps of margin.
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-12 * np.linalg.norm(p0))
    np.testing.assert_allclose(l1, l0, rtol=0, atol=1e-12 * np.linalg.norm(l0))
    before = {b: w.relative_state(f"{b}.core_body", "inertial") for b in ("station", "visitor")}
    w.detach("visitor", "station")
    assert w.parent_body("visitor") is None
    assert w.integration_frame("visitor") == "inertial"
    for b, s in before.items():
        after = w.relative_state(f"{b}.core_body", "inertial")
        np.testing.assert_allclose(after.position, s.position, atol=1e-12)
        np.testing.assert_allclose(after.velocity, s.velocity, atol=1e-13)
        np.testing.assert_allclose(after.ang_vel, s.ang_vel, atol=1e-15)


def test_attach_and_detach_errors_change_nothing():
    w = world()
    w.add_body("cargo", integration_frame="inertial", mass=10.0, center_of_mass=[0, 0, 0], principal_moments=[1, 1, 1])
    snapshot = [w.state(f).position.tolist() for f in w.frame_names()]
    with pytest.raises(dynbody.InvalidValueError, match="full states"):
        w.attach("cargo", "station", position=[0, 0, 0])
    with pytest.raises(dynbody.TopologyError, match="not attached"):
        w.detach("visitor")
    with pytest.raises(dynbody.UnknownNameError):
        w.attach("visitor", "station", child_point="nose", parent_point="port")
    with pytest.raises(dynbody.InvalidValueError, match="give either"):
        w.attach("visitor", "station", child_point="dock")
    assert [w.state(f).position.tolist() for f in w.frame_names()] == snapshot


def test_a_payload_mass_body_appears_on_a_flying_body_without_moving_its_structure():
    w = world()
    before = w.relative_state("station.structure", "inertial")
    w.add_mass_body("tank", mass=200.0, center_of_mass=[0.0, 0.0, 0.5], principal_moments=[20.0, 20.0, 10.0])
    w.add_mass_body_point("tank", "flange", position=[0.0, 0.0, 0.0])
    w.attach_mass_body("tank", "station", child_point="flange", parent_point="port")
    after = w.relative_state("station.structure", "inertial")
    np.testing.assert_allclose(after.position, before.position, atol=1e-12)
    np.testing.assert_allclose(after.velocity, before.velocity, atol=1e-12)
    assert w.composite("station").mass == 4200.0
    # The composite CoM moved towards the tank at the port (5, 0, 0.5): (4000·0.5 + 200·5)/4200 in x.
    np.testing.assert_allclose(
        w.composite("station").center_of_mass, [(4000 * 0.5 + 200 * 5.0) / 4200, 0.0, 200 * 0.5 / 4200], atol=1e-12
    )
    with pytest.raises(dynbody.InvalidValueError, match="DynBody's mass"):
        w.attach_mass_body("visitor", "station", position=[0, 0, 0])
    with pytest.raises(dynbody.TopologyError):
        w.remove_mass_body("tank")
    w.detach_mass_body("tank")
    w.remove_mass_body("tank")
    assert w.composite("station").mass == 4000.0
