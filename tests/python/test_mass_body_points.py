"""Points of attached pure mass bodies as vehicle points (issue 15, item 12; DynBody_8.1:
"register local reference frames associated with mass points as object frames of
interest"): ``World.register_vehicle_point(body, point, mass_body=...)`` makes the mass
point of a payload that hangs on the body a body frame ``<body>.<payload>.<point>`` with a
state and derivatives, like the body's own vehicle points.

Oracles: (1) the rigid-offset formulas written here with numpy (``r = r_S + T_ISᵀ p``,
``v = v_S + T_ISᵀ (ω × p)``, ``T_IP = T_SP T_IS``, ``ω_P = T_SP ω``) from the poses composed
here (payload structure in the station's, then the point in the payload's); (2) a mass point
of the station itself at the pose composed here, registered the old way, whose state and
accelerations the new frame must equal.

Tolerances: positions of ~10 m and velocities of ~1 m/s through a few rotations: 1e-13 m,
1e-14 m/s (ulp 1.8e-15 m); attitude products of three rotations: 1e-15; the
same-pose comparison (2) is the same arithmetic on a pose composed in two orders: 1e-13
(a few ulp of the 10 m offsets), 1e-12 for accelerations of ~1e-2 m/s² summed from terms of
different size.
"""

import dynbody
import numpy as np
import pytest

PAYLOAD_AT = np.array([3.0, -1.0, 0.5])
PAYLOAD_TURN = dynbody.left_quaternion_from_axis_angle([0.0, 0.0, 1.0], 0.6)
PORT_AT = np.array([1.2, 0.4, -0.3])
PORT_TURN = dynbody.left_quaternion_from_axis_angle([1.0, 1.0, 0.0], -0.4)
R = np.array([12.0, -3.5, 7.25])
V = np.array([0.3, 1.2, -0.4])
Q = dynbody.left_quaternion_from_axis_angle([1.0, -2.0, 0.5], 0.8)
W = np.array([0.05, -0.12, 0.3])


def make_world():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body(
        "station",
        integration_frame="inertial",
        mass=4000.0,
        center_of_mass=[0.5, 0.0, 0.0],
        principal_moments=[4000.0, 5000.0, 6000.0],
    )
    w.set_state("station", "station.structure", "all", position=R, velocity=V, quaternion=Q, ang_vel=W)
    w.propagate_full_state("station")
    w.add_mass_body("payload", mass=200.0, center_of_mass=[0.0, 0.0, 0.5], principal_moments=[20.0, 20.0, 10.0])
    w.add_mass_body_point("payload", "port", position=PORT_AT, quaternion=PORT_TURN)
    w.attach_mass_body("payload", "station", position=PAYLOAD_AT, quaternion=PAYLOAD_TURN)
    return w


def port_pose_in_station():
    """The port's pose in the station's structure, composed here: position and T_S_port."""
    t_sp = dynbody.matrix_from_left_quaternion(PAYLOAD_TURN)  # T_station_payload
    t_pq = dynbody.matrix_from_left_quaternion(PORT_TURN)  # T_payload_port
    return PAYLOAD_AT + t_sp.T @ PORT_AT, t_pq @ t_sp


def test_a_payload_point_is_a_vehicle_point_with_the_rigid_offset_state():
    w = make_world()
    assert w.register_vehicle_point("station", "port", mass_body="payload") == "station.payload.port"
    assert w.initialized_items("station.payload.port") == ["position", "velocity", "attitude", "rate"]
    offset, t_s_port = port_pose_in_station()
    s = w.relative_state("station.structure", "inertial")
    got = w.relative_state("station.payload.port", "inertial")
    np.testing.assert_allclose(got.position, s.position + s.matrix.T @ offset, rtol=0, atol=1e-13)
    np.testing.assert_allclose(got.velocity, s.velocity + s.matrix.T @ np.cross(s.ang_vel, offset), rtol=0, atol=1e-14)
    np.testing.assert_allclose(got.matrix, t_s_port @ s.matrix, rtol=0, atol=1e-15)
    np.testing.assert_allclose(got.ang_vel, t_s_port @ s.ang_vel, rtol=0, atol=1e-15)
    # The station's composite moved by the payload's mass; the structure did not.
    np.testing.assert_allclose(s.position, R, rtol=0, atol=1e-13)


def test_it_flies_and_has_the_derivatives_of_a_station_point_at_the_same_place():
    w = make_world()
    w.register_vehicle_point("station", "port", mass_body="payload")
    offset, t_s_port = port_pose_in_station()
    w.add_mass_point("station", "same_place", position=offset, matrix=t_s_port)
    w.register_vehicle_point("station", "same_place")
    w.add_load(body="station", name="push", category="effector", force=[10.0, -5.0, 2.0], point=[0.0, 2.0, 0.0])
    for _ in range(20):
        w.step(0.5)
        a = w.relative_state("station.payload.port", "inertial")
        b = w.relative_state("station.same_place", "inertial")
        np.testing.assert_allclose(a.position, b.position, rtol=0, atol=1e-13)
        np.testing.assert_allclose(a.velocity, b.velocity, rtol=0, atol=1e-13)
        np.testing.assert_allclose(a.matrix, b.matrix, rtol=0, atol=1e-15)
        np.testing.assert_allclose(a.ang_vel, b.ang_vel, rtol=0, atol=1e-15)
        da = w.frame_derivatives("station.payload.port")
        db = w.frame_derivatives("station.same_place")
        assert da is not None and db is not None
        np.testing.assert_allclose(da.acceleration, db.acceleration, rtol=0, atol=1e-12)
        np.testing.assert_allclose(
            da.non_gravitational_acceleration, db.non_gravitational_acceleration, rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(da.angular_acceleration, db.angular_acceleration, rtol=0, atol=1e-15)
    # The point is not at the CoM of a spinning, pushed body: its acceleration is not the CoM's.
    dc = w.frame_derivatives("station.payload.port")
    w.update_derivatives()
    com = w.frame_derivatives("station.composite_body")
    assert np.linalg.norm(dc.acceleration - com.acceleration) > 1e-3


def test_a_payload_with_a_vehicle_point_stays_until_the_point_is_removed():
    w = make_world()
    w.register_vehicle_point("station", "port", mass_body="payload")
    mass = w.composite("station").mass
    with pytest.raises(
        dynbody.TopologyError, match="vehicle point 'station.payload.port' stands for one of its points"
    ):
        w.detach_mass_body("payload")
    assert w.composite("station").mass == mass
    with pytest.raises(dynbody.DuplicateNameError, match="station.payload.port"):
        w.register_vehicle_point("station", "port", mass_body="payload")
    with pytest.raises(dynbody.TopologyError, match="not a vehicle point"):
        w.remove_vehicle_point("station.structure")
    w.remove_vehicle_point("station.payload.port")
    assert "station.payload.port" not in w.frame_names()
    assert "station.payload.port" not in w.body_frames("station")
    w.detach_mass_body("payload")
    assert w.composite("station").mass == 4000.0
    # Removing one vehicle point keeps the others working (their indices move down).
    w.add_mass_point("station", "a", position=[1.0, 0.0, 0.0])
    w.add_mass_point("station", "b", position=[0.0, 1.0, 0.0])
    w.register_vehicle_point("station", "a")
    w.register_vehicle_point("station", "b")
    w.remove_vehicle_point("station.a")
    w.step(0.5)
    s = w.relative_state("station.structure", "inertial")
    b = w.relative_state("station.b", "inertial")
    np.testing.assert_allclose(b.position, s.position + s.matrix.T @ [0.0, 1.0, 0.0], rtol=0, atol=1e-13)


def test_only_a_payload_on_the_body_itself_can_give_it_a_vehicle_point():
    w = make_world()
    w.add_mass_body("loose", mass=1.0, center_of_mass=[0.0, 0.0, 0.0], principal_moments=[1.0, 1.0, 1.0])
    w.add_mass_body_point("loose", "p", position=[0.0, 0.0, 0.0])
    with pytest.raises(dynbody.InvalidValueError, match="must hang on the body's own mass"):
        w.register_vehicle_point("station", "p", mass_body="loose")
    with pytest.raises(dynbody.UnknownNameError, match="no mass point 'nope'"):
        w.register_vehicle_point("station", "nope", mass_body="payload")
    with pytest.raises(dynbody.InvalidValueError, match="DynBody's mass"):
        w.register_vehicle_point("station", "port", mass_body="station")
    # A payload on a visitor docked to the station is the visitor's: register it there.
    w.add_body(
        "visitor",
        integration_frame="inertial",
        mass=100.0,
        center_of_mass=[0.0, 0.0, 0.0],
        principal_moments=[10.0, 12.0, 14.0],
    )
    w.set_state("visitor", "visitor.structure", "all", position=R + 10.0, velocity=V, quaternion=Q, ang_vel=W)
    w.propagate_full_state("visitor")
    w.attach("visitor", "station", position=[0.0, 0.0, 10.0])
    w.attach_mass_body("loose", "visitor", position=[0.0, 0.0, 1.0])
    with pytest.raises(dynbody.InvalidValueError, match="register the point on the DynBody it hangs on"):
        w.register_vehicle_point("station", "p", mass_body="loose")
    assert w.register_vehicle_point("visitor", "p", mass_body="loose") == "visitor.loose.p"
    assert "station.loose.p" not in w.frame_names()
