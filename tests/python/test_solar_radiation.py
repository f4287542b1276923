"""Solar radiation pressure (``World.add_solar_radiation``, ``[[solar_radiation]]``) with
conical shadows, evaluated at every integrator stage.

Oracles, written here with numpy from Montenbruck & Gill, *Satellite Orbits* §3.4: the
pressure ``P = 1361 W/m² / c · (AU/d)²``; a cannonball's ``F = −ν P C_R A ŝ``; a plate's
``F = −ν P A cos θ [(1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d/3) n̂]`` for ``cos θ = n̂·ŝ > 0``, its
torque ``(p − c) × F``; the conical shadow fraction ν from the apparent radii of the Sun and
the Earth and their separation. The engine's accelerations at ω = 0 give the force and
torque back (``m a_ng = F``, ``I α = τ``).

Tolerances: forces of ~1e-5 N from the same terms in another order: 1e-12 relative; the
shadow fraction, a difference of areas of ~1e-5 rad² computed in another order: 1e-9.
"""

import math

import dynbody
import numpy as np
import pytest

AU = 149_597_870_700.0
C = 299_792_458.0
FLUX = 1361.0
SUN_RADIUS = 6.957e8
EARTH_RADIUS = 6378137.0
MASS = 200.0
MOMENTS = np.array([50.0, 60.0, 70.0])
COM = np.array([0.2, 0.0, -0.1])
SUN = np.array([AU, 0.0, 0.0])
PLATES = [
    {"area": 4.0, "normal": [1.0, 0.0, 0.0], "specular": 0.3, "diffuse": 0.1, "center_of_pressure": [0.0, 2.0, 0.0]},
    {"area": 1.0, "normal": [0.6, 0.8, 0.0], "specular": 0.0, "diffuse": 0.5, "center_of_pressure": [1.0, 0.0, 0.5]},
    {"area": 2.0, "normal": [-1.0, 0.0, 0.0], "specular": 0.5, "diffuse": 0.2, "center_of_pressure": [0.0, 0.0, 0.0]},
]


def make_world(position, **radiation):
    w = dynbody.World()
    w.set_environment([{"name": "Sun", "position": SUN.tolist()}, {"name": "Earth", "position": [0.0, 0.0, 0.0]}])
    w.add_body("sat", integration_frame="Earth.inertial", mass=MASS, center_of_mass=COM, principal_moments=MOMENTS)
    w.set_state(
        "sat",
        "sat.structure",
        "all",
        position=position,
        velocity=[0, 7.5e3, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0],
    )
    w.propagate_full_state("sat")
    w.add_solar_radiation(body="sat", name="srp", **radiation)
    w.update_derivatives()
    return w, w.frame_derivatives("sat.composite_body")


def shadow(point):
    """M&G §3.4.2, written here: the fraction of the Sun's disc seen from ``point``."""
    s, rb = SUN - point, -point
    a = math.asin(SUN_RADIUS / np.linalg.norm(s))
    b = math.asin(EARTH_RADIUS / np.linalg.norm(rb))
    c = math.acos(np.dot(rb, s) / (np.linalg.norm(rb) * np.linalg.norm(s)))
    if c >= a + b:
        return 1.0
    if c <= b - a:
        return 0.0
    x = (c * c + a * a - b * b) / (2 * c)
    y = math.sqrt(a * a - x * x)
    area = a * a * math.acos(x / a) + b * b * math.acos((c - x) / b) - c * y
    return 1.0 - area / (math.pi * a * a)


def pressure(point):
    return FLUX / C * (AU / np.linalg.norm(SUN - point)) ** 2


R_SUNLIT = np.array([-2.0e6, 6.5e6, 1.0e6])


def test_a_cannonball_in_full_sun():
    w, d = make_world(R_SUNLIT, area=3.0, coefficient=1.5)
    s_hat = (SUN - R_SUNLIT) / np.linalg.norm(SUN - R_SUNLIT)
    expected = -pressure(R_SUNLIT) * 1.5 * 3.0 * s_hat / MASS
    assert shadow(R_SUNLIT) == 1.0
    np.testing.assert_allclose(d.non_gravitational_acceleration, expected, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(d.angular_acceleration, np.zeros(3))


def test_plates_give_the_force_and_the_torque_r_cross_f():
    w, d = make_world(R_SUNLIT, plates=PLATES)
    s_hat = (SUN - R_SUNLIT) / np.linalg.norm(SUN - R_SUNLIT)
    p = pressure(R_SUNLIT)
    force, torque = np.zeros(3), np.zeros(3)
    lit = 0
    for plate in PLATES:
        n = np.array(plate["normal"])
        cosine = np.dot(n, s_hat)
        if cosine > 0:
            lit += 1
            f = (
                -p
                * plate["area"]
                * cosine
                * ((1 - plate["specular"]) * s_hat + 2 * (plate["specular"] * cosine + plate["diffuse"] / 3) * n)
            )
            force += f
            torque += np.cross(np.array(plate["center_of_pressure"]) - COM, f)
    assert lit == 2  # the −x plate faces away from the Sun
    np.testing.assert_allclose(
        MASS * d.non_gravitational_acceleration, force, rtol=0, atol=1e-12 * np.linalg.norm(force)
    )
    np.testing.assert_allclose(MOMENTS * d.angular_acceleration, torque, rtol=0, atol=1e-12 * np.linalg.norm(torque))
    c = w.collected_loads("sat")
    np.testing.assert_allclose(c.environmental.force, force, rtol=0, atol=1e-12 * np.linalg.norm(force))


@pytest.mark.parametrize("y", [6.34e6, 6.36e6, 6.39e6, 6.42e6])
def test_umbra_and_penumbra_behind_the_earth(y):
    """Behind the Earth (x = −7000 km), sideways across the shadow's edge: the acceleration is
    the full-sun one times the conical shadow fraction computed here."""
    r = np.array([-7.0e6, y, 0.0])
    w, d = make_world(r, area=3.0, coefficient=1.5)
    s_hat = (SUN - r) / np.linalg.norm(SUN - r)
    nu = shadow(r)
    full = -pressure(r) * 1.5 * 3.0 * s_hat / MASS
    np.testing.assert_allclose(d.non_gravitational_acceleration, nu * full, rtol=0, atol=1e-9 * np.linalg.norm(full))


def test_the_grid_crosses_the_penumbra():
    """The parametrized points span umbra, penumbra and full light (so the test above sees
    each regime)."""
    values = [shadow(np.array([-7.0e6, y, 0.0])) for y in [6.34e6, 6.36e6, 6.39e6, 6.42e6]]
    assert values[0] == 0.0 and 0.0 < values[1] < values[2] < 1.0 and values[3] == 1.0


@pytest.mark.parametrize(
    ("radiation", "error", "text"),
    [
        ({"area": 0.0, "coefficient": 1.5}, dynbody.InvalidValueError, "area must be finite and > 0"),
        ({"area": 1.0, "coefficient": 2.5}, dynbody.InvalidValueError, "between 0 and 2"),
        (
            {"plates": [{**PLATES[0], "specular": 0.8, "diffuse": 0.3}]},
            dynbody.InvalidValueError,
            "specular \\+ diffuse ≤ 1",
        ),
        ({"plates": [{**PLATES[0], "normal": [0.0, 0.0, 0.0]}]}, dynbody.InvalidValueError, "unit vector"),
        ({"area": 1.0, "coefficient": 1.0, "occulters": ["Moon"]}, dynbody.UnknownNameError, "Moon"),
        ({"area": 1.0, "coefficient": 1.0, "occulters": ["Sun"]}, dynbody.InvalidValueError, "cannot shadow itself"),
        ({"area": 1.0}, dynbody.InvalidValueError, "give area and coefficient"),
    ],
)
def test_bad_parameters_are_refused(radiation, error, text):
    w, _ = make_world(R_SUNLIT, area=1.0, coefficient=1.0)
    with pytest.raises(error, match=text):
        w.add_solar_radiation(body="sat", name="second", **radiation)
    assert w.load_models("sat") == ["srp"]


def test_the_sun_must_be_installed():
    w = dynbody.World()
    w.set_environment([{"name": "Earth"}])
    w.add_body(
        "sat", integration_frame="Earth.inertial", mass=1.0, center_of_mass=[0, 0, 0], principal_moments=[1, 1, 1]
    )
    with pytest.raises(dynbody.UnknownNameError, match="Sun"):
        w.add_solar_radiation(body="sat", name="srp", area=1.0, coefficient=1.0)
