"""Aerodynamic drag models (``World.add_drag``, ``[[drag]]``): forces and torques evaluated
at every integrator stage in an atmosphere co-rotating with the Earth.

Oracles, written here with numpy: the flow ``v_rel = v − ω × r`` from the Earth's
rotation (Earth.pfix's rate), the density of Vallado's Table 8-4 at the WGS-84 height
(:func:`dynbody.verify._drag_oracle.density` and ``height_above_wgs84``, plain Python, no
engine code), ``F = −½ ρ C_D A cos θ |v_rel| v_rel`` for each plate facing the flow and the
torque ``Σ (p_k − c) × F_k`` about the CoM c; the engine's accelerations at ω = 0 give the
force and torque back (``m a_ng = F``, ``I α = τ``, the body axes those of the structure).

Tolerances: the forces are ~1e-4 N from terms computed in a different order; the density
exponent of ~6 with rounding 1e-16 relative: 1e-12 relative to the force's size.
"""

import dynbody
import numpy as np
import pytest
from dynbody.verify._drag_oracle import density, height_above_wgs84

MASS = 500.0
MOMENTS = np.array([100.0, 150.0, 200.0])
COM = np.array([0.1, -0.2, 0.05])
PLATES = [
    {"area": 2.0, "normal": [1.0, 0.0, 0.0], "drag_coefficient": 2.2, "center_of_pressure": [0.5, 1.5, 0.0]},
    {"area": 1.0, "normal": [0.0, 0.6, 0.8], "drag_coefficient": 2.0, "center_of_pressure": [-0.3, 0.0, 1.0]},
    {"area": 3.0, "normal": [-1.0, 0.0, 0.0], "drag_coefficient": 2.2, "center_of_pressure": [0.0, 0.0, -2.0]},
]
R = np.array([5.0e6, 3.0e6, 3.2e6])  # about 350 km above the ellipsoid
V = np.array([-4.0e3, 5.5e3, 1.5e3])


def make_world(**drag):
    w = dynbody.World()
    w.set_environment([{"name": "Earth"}])
    w.add_body("sat", integration_frame="Earth.inertial", mass=MASS, center_of_mass=COM, principal_moments=MOMENTS)
    w.set_state("sat", "sat.structure", "all", position=R, velocity=V, quaternion=[1, 0, 0, 0], ang_vel=[0, 0, 0])
    w.propagate_full_state("sat")
    w.add_drag(body="sat", name="drag", **drag)
    return w


def oracle(w, plates):
    s = w.relative_state("sat.structure", "Earth.inertial")
    pfix = w.relative_state("Earth.pfix", "Earth.inertial")
    omega = pfix.matrix.T @ pfix.ang_vel
    v_rel = s.velocity - np.cross(omega, s.position)
    r_fixed = pfix.matrix @ s.position
    rho = density(height_above_wgs84(*r_fixed))
    flow = s.matrix @ (v_rel / np.linalg.norm(v_rel))
    q = 0.5 * rho * np.dot(v_rel, v_rel)
    force, torque = np.zeros(3), np.zeros(3)
    for p in plates:
        cosine = np.dot(p["normal"], flow)
        if cosine > 0:
            f = -q * p["drag_coefficient"] * p["area"] * cosine * flow
            force += f
            torque += np.cross(np.array(p["center_of_pressure"]) - COM, f)
    return force, torque, s


def test_plates_give_the_force_and_the_torque_r_cross_f():
    w = make_world(plates=PLATES)
    w.update_derivatives()
    d = w.frame_derivatives("sat.composite_body")
    force, torque, s = oracle(w, PLATES)
    # The flow's x component is negative here: plate 0 (normal +x) faces away from it and is
    # left out, plate 2 (normal −x) meets it.
    assert np.dot(PLATES[0]["normal"], s.matrix @ s.velocity) < 0 < np.dot(PLATES[2]["normal"], s.matrix @ s.velocity)
    scale = np.linalg.norm(force)
    assert scale > 1e-5
    np.testing.assert_allclose(MASS * (s.matrix @ d.non_gravitational_acceleration), force, rtol=0, atol=1e-12 * scale)
    tau_scale = np.linalg.norm(torque)
    np.testing.assert_allclose(MOMENTS * d.angular_acceleration, torque, rtol=0, atol=1e-12 * tau_scale)
    assert tau_scale > 1e-5
    # The collected loads (what `<body>.composite_body.environmental_force` records) hold the
    # model's force and torque in its category.
    c = w.collected_loads("sat")
    np.testing.assert_allclose(c.environmental.force, force, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(c.environmental.torque, torque, rtol=0, atol=1e-12 * tau_scale)
    np.testing.assert_array_equal(c.effector.force, np.zeros(3))
    np.testing.assert_allclose(c.total_force, force, rtol=0, atol=1e-12 * scale)


def test_a_cannonball_pulls_through_the_com_against_the_relative_flow():
    w = make_world(area=4.0, drag_coefficient=2.2)
    w.update_derivatives()
    d = w.frame_derivatives("sat.composite_body")
    s = w.relative_state("sat.structure", "Earth.inertial")
    pfix = w.relative_state("Earth.pfix", "Earth.inertial")
    v_rel = s.velocity - np.cross(pfix.matrix.T @ pfix.ang_vel, s.position)
    rho = density(height_above_wgs84(*(pfix.matrix @ s.position)))
    expected = -0.5 * rho * 2.2 * 4.0 * np.linalg.norm(v_rel) * v_rel / MASS
    np.testing.assert_allclose(d.non_gravitational_acceleration, expected, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(d.angular_acceleration, np.zeros(3))
    # Switched off, it pulls no more.
    w.set_load_model_active("sat", "drag", False)
    w.update_derivatives()
    np.testing.assert_array_equal(w.frame_derivatives("sat.composite_body").non_gravitational_acceleration, np.zeros(3))


@pytest.mark.parametrize(
    ("drag", "error", "text"),
    [
        ({"area": -1.0, "drag_coefficient": 2.2}, dynbody.InvalidValueError, "area must be finite and > 0"),
        ({"area": 1.0, "drag_coefficient": -2.2}, dynbody.InvalidValueError, "drag coefficient must be finite"),
        ({"area": 1.0}, dynbody.InvalidValueError, "give area and drag_coefficient"),
        (
            {"plates": [{**PLATES[0], "normal": [1.0, 1.0, 0.0]}]},
            dynbody.InvalidValueError,
            r"plates\[0\] normal must be a unit vector",
        ),
        ({"plates": []}, dynbody.InvalidValueError, "1 to 16"),
        ({"area": 1.0, "drag_coefficient": 2.2, "planet": "Mars"}, dynbody.UnknownNameError, "Mars"),
        ({"area": 1.0, "drag_coefficient": 2.2, "atmosphere": "msis"}, dynbody.UnknownNameError, "msis"),
        ({"area": 1.0, "drag_coefficient": 2.2, "colour": "red"}, dynbody.InvalidValueError, "unknown field"),
    ],
)
def test_bad_parameters_are_refused_and_nothing_changes(drag, error, text):
    w = make_world(area=1.0, drag_coefficient=2.0)
    with pytest.raises(error, match=text):
        w.add_drag(body="sat", name="second", **drag)
    assert w.load_models("sat") == ["drag"]
    with pytest.raises(dynbody.DuplicateNameError):
        w.add_drag(body="sat", name="drag", area=1.0, drag_coefficient=2.0)


def test_drag_needs_an_environment():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body("sat", integration_frame="inertial", mass=1.0, center_of_mass=[0, 0, 0], principal_moments=[1, 1, 1])
    with pytest.raises(dynbody.InvalidValueError, match="needs an environment"):
        w.add_drag(body="sat", name="drag", area=1.0, drag_coefficient=2.0)
