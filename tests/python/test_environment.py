"""A World's environment from Python: planets in fixed mode and from DE421, per-body gravity
controls, the apparent gravity in a planet's and in the Earth–Moon barycentre's frame against
a sum computed here from jplephem positions, distance-triggered frame switches, the data path,
and the errors (each leaving the World as it was).

Tolerances. The point-mass check compares −μ r/|r|³ with the engine's −r·(μ/(|r|²|r|)): the
same three roundings in another order, 4 ε relative. The DE421 checks use 1e-12 relative of
|a| (the issue's): the engine and this file sum the same point-mass terms (≈ 8 m/s² from the
Earth, 6e-3 from the Sun, 3e-5 from the Moon, minus the origin's pull), with positions that
agree to 3e-5 m (test_ephemeris.py), which moves a term by 2·3e-5 m/d relative — ≲ 1e-16 of
|a| for the Moon at 3.8e8 m — and with sums that round to ~1e-16 of |a|.
"""

import math
import os

import dynbody
import jplephem.spk as jplephem_spk  # the independent reader (requirements-dev.txt)
import numpy as np
import pytest
from conftest import package_data_file
from dynbody import (
    DataFileError,
    DuplicateNameError,
    EphemerisError,
    InvalidValueError,
    TopologyError,
    UnknownNameError,
)

EPS = np.finfo(float).eps
EPOCH = "2020-06-01T00:00:00 TDB"
SECONDS_PER_DAY = 86400.0


def add_craft(world, frame, position, velocity=(0.0, 0.0, 0.0), name="craft"):
    world.add_body(
        name, integration_frame=frame, mass=500.0, center_of_mass=[0, 0, 0], principal_moments=[100.0, 200.0, 250.0]
    )
    world.set_state(
        name,
        f"{name}.composite_body",
        "all",
        position=position,
        velocity=velocity,
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0],
    )
    world.propagate_state(name)


def point_mass(mu, d):
    """Acceleration at d (relative to the mass) of a point mass mu."""
    return -mu * d / np.linalg.norm(d) ** 3


def world_snapshot(world):
    """What a failed call must not change."""
    return (
        world.planet_names(),
        world.frame_names(),
        world.bodies(),
        {b: world.gravity_controls(b) for b in world.bodies()},
        {b: world.gravity_gradient_torque(b) for b in world.bodies()},
        world.orientation_update_interval,
    )


def raises_unchanged(world, error, match, call):
    before = world_snapshot(world)
    with pytest.raises(error, match=match) as info:
        call()
    assert world_snapshot(world) == before
    return info.value


# --- fixed mode ---------------------------------------------------------------------------


def test_fixed_earth_point_mass():
    w = dynbody.World()
    assert w.planet_names() == [] and w.orientation_update_interval is None
    w.set_environment([{"name": "Earth", "rotation": "none"}])
    assert w.planet_names() == ["Earth"]
    assert w.planet_frames("Earth") == ("Earth.inertial", None)
    assert w.frame_parent("Earth.inertial") == "SSB.inertial"
    mu = w.planet_mu("Earth")
    assert mu == 398600.436233e9  # DE421's GM of the Earth, the default for the name
    assert w.planet_gravity_field("Earth") is None
    r = np.array([6.9e6, -1.2e6, 0.4e6])
    add_craft(w, "Earth.inertial", r)
    # no control: no environment gravity
    a, g = w.gravity_at_center_of_mass("craft")
    assert not a.any() and not g.any()
    w.set_gravity_control("craft", "Earth", spherical=True, gradient=True)
    (control,) = w.gravity_controls("craft")
    assert (control.source, control.active, control.spherical, control.degree, control.order, control.gradient) == (
        "Earth",
        True,
        True,
        None,
        None,
        True,
    )
    assert repr(control) == (
        'GravityControl(source="Earth", active=True, spherical=True, degree=None, order=None, gradient=True)'
    )
    a, g = w.gravity_at_center_of_mass("craft")
    expected = point_mass(mu, r)
    assert np.max(np.abs(a - expected)) <= 4 * EPS * np.linalg.norm(expected)
    u = r / np.linalg.norm(r)
    expected_g = mu / np.linalg.norm(r) ** 3 * (3 * np.outer(u, u) - np.eye(3))
    assert np.max(np.abs(g - expected_g)) <= 8 * EPS * np.max(np.abs(expected_g))
    # switched off: nothing acts
    w.set_gravity_control("craft", "Earth", active=False)
    assert not w.gravity_at_center_of_mass("craft")[0].any()


def test_fixed_planets_with_field_and_positions():
    """Two planets at fixed positions; the body's frame is the Earth's: the Moon's pull on
    the body minus its pull on the Earth (the Earth does not pull itself)."""
    w = dynbody.World()
    moon_at = np.array([3.8e8, 1.0e7, -2.0e7])
    w.set_environment(
        [
            {"name": "Earth", "gravity_field": "earth_egm2008_36x36", "rotation": "rotation_angle_only"},
            {"name": "Moon", "position": moon_at, "rotation": "none", "mu": 4.9e12},
        ]
    )
    assert w.planet_frames("Earth") == ("Earth.inertial", "Earth.pfix")
    field = w.planet_gravity_field("Earth")
    assert field.name == "earth_egm2008_36x36"
    assert w.planet_mu("Earth") == field.mu  # the field's GM when none is given
    assert w.planet_mu("Moon") == 4.9e12
    np.testing.assert_array_equal(w.relative_state("Moon.inertial", "Earth.inertial").position, moon_at)
    r = np.array([7.0e6, 0.0, 1.0e6])
    add_craft(w, "Earth.inertial", r)
    w.set_gravity_controls("craft", [{"source": "Earth", "spherical": True}, {"source": "Moon"}])
    a, g = w.gravity_at_center_of_mass("craft")
    expected = point_mass(w.planet_mu("Earth"), r) + point_mass(4.9e12, r - moon_at) - point_mass(4.9e12, -moon_at)
    assert np.max(np.abs(a - expected)) <= 1e-15 * np.linalg.norm(expected)
    assert not g.any()  # no control asked for its gradient
    # the harmonics (in Earth.pfix): the field evaluated in the fixed frame, turned back
    w.set_gravity_controls(
        "craft", [{"source": "Earth", "degree": 8, "order": 8, "gradient": True}], gradient_torque=True
    )
    assert w.gravity_gradient_torque("craft")
    a, g = w.gravity_at_center_of_mass("craft")
    t = w.relative_state("Earth.pfix", "Earth.inertial").matrix  # T_inertial_pfix
    sample = field.evaluate(t @ r, degree=8, order=8, gradient=True)
    np.testing.assert_allclose(a, t.T @ sample["acceleration"], rtol=0, atol=1e-14 * np.linalg.norm(a))
    np.testing.assert_allclose(g, t.T @ sample["gradient"] @ t, rtol=0, atol=1e-14 * np.max(np.abs(g)))


# --- DE421 ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def kernel(de421):
    k = jplephem_spk.SPK.open(str(de421))
    yield k
    k.close()


def world_tdb_seconds(text):
    """TDB seconds past J2000 at epoch ``text`` as the World's step computes them
    (env/environment.rs): TT + 1.658 ms·sin(g + 0.0167 sin g), g = 357.528° + 1.9909100181e-7
    rad/s · t, by two fixed-point steps. Not ``Epoch.tdb_seconds()`` (ERFA's series), which
    differs from it by up to 60 µs (the conventions page): 2 m of the Earth's motion."""
    jd1, jd2 = dynbody.Epoch(text).jd("TT")
    tt = ((jd1 - 2451545.0) + jd2) * SECONDS_PER_DAY

    def periodic(t):
        g = math.radians(357.528) + 1.990910018065731e-7 * t
        return 1.658e-3 * math.sin(g + 1.67e-2 * math.sin(g))

    return tt + periodic(tt + periodic(tt))


def jpl_position(kernel, center, target, seconds):
    days, rest = divmod(seconds, SECONDS_PER_DAY)
    return kernel[center, target].compute(2451545.0 + days, rest / SECONDS_PER_DAY) * 1e3


@pytest.fixture
def solar_world(de421):
    w = dynbody.World()
    w.set_epoch(EPOCH)
    w.set_environment(
        [{"name": "Sun"}, {"name": "Earth", "rotation": "none"}, {"name": "Moon", "rotation": "none"}],
        ephemeris=dynbody.Ephemeris(de421),
    )
    return w


def test_de421_frames(solar_world, kernel):
    w = solar_world
    assert w.planet_names() == ["Sun", "Earth", "Moon"]
    assert w.frame_parent("Earth.inertial") == w.frame_parent("Moon.inertial") == "EMBary.inertial"
    assert w.frame_parent("Sun.inertial") == w.frame_parent("EMBary.inertial") == "SSB.inertial"
    assert w.planet_frames("EMBary") == ("EMBary.inertial", None)
    assert w.planet_frames("Sun") == ("Sun.inertial", None)
    seconds = world_tdb_seconds(EPOCH)
    emb = jpl_position(kernel, 0, 3, seconds)
    earth = jpl_position(kernel, 3, 399, seconds)
    np.testing.assert_allclose(w.state("EMBary.inertial").position, emb, rtol=0, atol=1e-3)
    np.testing.assert_allclose(w.state("Earth.inertial").position, earth, rtol=0, atol=1e-3)
    for name in ["Sun", "Earth", "Moon"]:
        assert w.planet_mu(name) == {"Sun": 132712440040.944e9, "Earth": 398600.436233e9, "Moon": 4902.800076e9}[name]


def test_apparent_gravity_in_earth_and_barycentre_frames(solar_world, kernel):
    w = solar_world
    seconds = world_tdb_seconds(EPOCH)
    emb = jpl_position(kernel, 0, 3, seconds)
    positions = {
        "Sun": jpl_position(kernel, 0, 10, seconds),
        "Earth": emb + jpl_position(kernel, 3, 399, seconds),
        "Moon": emb + jpl_position(kernel, 3, 301, seconds),
    }
    mu = {name: w.planet_mu(name) for name in positions}
    r = np.array([7.0e6, 1.0e6, -2.0e6])  # m, from the Earth's centre, ICRF axes
    add_craft(w, "Earth.inertial", r, velocity=[0.0, 7.5e3, 0.0])
    w.set_gravity_controls("craft", [{"source": s, "spherical": True} for s in ["Sun", "Earth", "Moon"]])

    # Earth.inertial: Σ_s a_s(r) − Σ_{s≠Earth} a_s(Earth)
    origin = positions["Earth"]
    pull = sum(point_mass(mu[s], (origin - positions[s]) + r) for s in ["Sun", "Moon"]) + point_mass(mu["Earth"], r)
    frame = sum(point_mass(mu[s], origin - positions[s]) for s in ["Sun", "Moon"])
    expected = pull - frame
    a, _ = w.gravity_at_center_of_mass("craft")
    assert np.linalg.norm(a - expected) <= 1e-12 * np.linalg.norm(expected), np.linalg.norm(a - expected)
    print(f"Earth.inertial apparent gravity: rel diff {np.linalg.norm(a - expected) / np.linalg.norm(expected):.3g}")

    # EMBary.inertial: the subtracted term is the μ-weighted mean of the Earth's and the
    # Moon's accelerations by the other sources (their mutual terms cancel)
    w.switch_integration_frame("craft", "EMBary.inertial")
    assert w.integration_frame("craft") == "EMBary.inertial"
    r_emb = w.relative_state("craft.composite_body", "EMBary.inertial").position
    np.testing.assert_allclose(r_emb, positions["Earth"] - emb + r, rtol=0, atol=1e-3)
    pull = sum(point_mass(mu[s], (emb - positions[s]) + r_emb) for s in positions)
    earth_pulled = point_mass(mu["Sun"], positions["Earth"] - positions["Sun"]) + point_mass(
        mu["Moon"], positions["Earth"] - positions["Moon"]
    )
    moon_pulled = point_mass(mu["Sun"], positions["Moon"] - positions["Sun"]) + point_mass(
        mu["Earth"], positions["Moon"] - positions["Earth"]
    )
    weight = mu["Earth"] / (mu["Earth"] + mu["Moon"])
    expected_emb = pull - (weight * earth_pulled + (1 - weight) * moon_pulled)
    a_emb, _ = w.gravity_at_center_of_mass("craft")
    assert np.linalg.norm(a_emb - expected_emb) <= 1e-12 * np.linalg.norm(expected_emb)
    print(
        f"EMBary.inertial apparent gravity: rel diff {np.linalg.norm(a_emb - expected_emb) / np.linalg.norm(expected_emb):.3g}"
    )
    # the barycentre's own acceleration is the Sun's pull on it to ~1e-7 (the Earth–Moon terms
    # cancel): what separates the two frames is the Sun's pull on the Earth vs on the EMB
    barycentre_pull = weight * earth_pulled + (1 - weight) * moon_pulled
    sun_on_emb = point_mass(mu["Sun"], emb - positions["Sun"])
    assert np.linalg.norm(barycentre_pull - sun_on_emb) < 1e-6 * np.linalg.norm(sun_on_emb)


def test_planet_missing_from_the_ephemeris(de421):
    w = dynbody.World()
    w.set_epoch(EPOCH)
    raises_unchanged(w, EphemerisError, "599", lambda: w.set_environment([{"name": "Jupiter"}], ephemeris=de421))
    raises_unchanged(
        w, EphemerisError, "Vulcan", lambda: w.set_environment([{"name": "Vulcan", "mu": 1e10}], ephemeris=de421)
    )
    w.set_epoch("1850-01-01T00:00:00 TDB")
    raises_unchanged(w, EphemerisError, "covers", lambda: w.set_environment([{"name": "Earth"}], ephemeris=de421))
    raises_unchanged(
        w, DataFileError, "missing.bsp", lambda: w.set_environment([{"name": "Earth"}], ephemeris="missing.bsp")
    )


# --- frame switches -----------------------------------------------------------------------

SWITCH_SCENARIO = """
[simulation]
epoch = "2020-01-01T00:00:00 TDB"
duration = 600.0
step = 10.0
# A toy geometry with the probe inside both "planets": no surface check.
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
"""


def test_frame_switch_fires_on_approach():
    """No gravity acts (no controls): the probe flies at 1 km/s from 1.1e6 m to the fixed
    'Moon'; within 6.05e5 m happens at t = 495 s, so the trigger fires after the step ending
    at 500 s (distance 6e5 m). It then integrates in Moon.inertial."""
    sim = dynbody.Simulation.from_toml(SWITCH_SCENARIO, "switch.toml")
    assert sim.frame_switches == []
    sim.add_frame_switch("probe", "Moon.inertial", 6.05e5)
    sim.add_frame_switch("probe", "Earth.inertial", 1.0e9, reference="Moon.inertial", when="departure")
    listed = sim.frame_switches
    first = listed[0]
    assert (first.body, first.frame, first.reference, first.distance, first.when, first.fired_at) == (
        "probe",
        "Moon.inertial",
        "Moon.inertial",
        6.05e5,
        "approach",
        None,
    )
    assert repr(first) == (
        'FrameSwitch(body="probe", frame="Moon.inertial", reference="Moon.inertial", distance=605000.0, '
        'when="approach", fired_at=None)'
    )
    assert listed[1].when == "departure" and listed[1].reference == "Moon.inertial"
    sim.run_until(490.0)
    assert sim.frame_switches[0].fired_at is None
    assert sim.world.integration_frame("probe") == "Earth.inertial"
    sim.run()
    fired = sim.frame_switches
    assert fired[0].fired_at == 500.0
    assert fired[1].fired_at is None  # never beyond 1e9 m
    w = sim.world
    assert w.integration_frame("probe") == "Moon.inertial"
    # 1000 m/s × 600 s from −1.1e6 m relative to the Moon (RK4 is exact for straight lines)
    np.testing.assert_allclose(w.state("probe.composite_body").position, [-5.0e5, 0.0, 0.0], rtol=0, atol=1e-6)
    sim.clear_frame_switches()
    assert sim.frame_switches == []


def test_frame_switch_errors():
    sim = dynbody.Simulation.from_toml(SWITCH_SCENARIO, "switch.toml")
    with pytest.raises(UnknownNameError, match="Mars.inertial"):
        sim.add_frame_switch("probe", "Mars.inertial", 1e6)
    with pytest.raises(UnknownNameError, match="rover"):
        sim.add_frame_switch("rover", "Moon.inertial", 1e6)
    with pytest.raises(TopologyError, match="not inertial"):
        sim.add_frame_switch("probe", "probe.structure", 1e6)
    with pytest.raises(InvalidValueError, match="must be > 0"):
        sim.add_frame_switch("probe", "Moon.inertial", 0.0)
    with pytest.raises(dynbody.NonFiniteError):
        sim.add_frame_switch("probe", "Moon.inertial", float("nan"))
    with pytest.raises(InvalidValueError, match="sideways"):
        sim.add_frame_switch("probe", "Moon.inertial", 1e6, when="sideways")
    with pytest.raises(UnknownNameError, match="Venus"):
        sim.add_frame_switch("probe", "Moon.inertial", 1e6, reference="Venus.inertial")
    assert sim.frame_switches == []


# --- errors -------------------------------------------------------------------------------


@pytest.fixture
def earth_world():
    w = dynbody.World()
    w.set_environment([{"name": "Earth", "gravity_field": dynbody.GravityField.builtin("earth_egm2008_36x36")}])
    add_craft(w, "Earth.inertial", [7.0e6, 0.0, 0.0])
    w.set_gravity_control("craft", "Earth", degree=4)
    return w


def test_gravity_control_errors(earth_world):
    w = earth_world
    raises_unchanged(w, UnknownNameError, "Vulcan", lambda: w.set_gravity_control("craft", "Vulcan"))
    e = raises_unchanged(
        w, InvalidValueError, "earth_egm2008_36x36", lambda: w.set_gravity_control("craft", "Earth", degree=40)
    )
    assert "40" in str(e) and "36" in str(e)
    raises_unchanged(w, InvalidValueError, "order", lambda: w.set_gravity_control("craft", "Earth", degree=4, order=5))
    raises_unchanged(w, InvalidValueError, "gradient", lambda: w.set_gravity_gradient_torque("craft", True))
    raises_unchanged(
        w,
        InvalidValueError,
        "once",
        lambda: w.set_gravity_controls("craft", [{"source": "Earth"}, {"source": "Earth"}]),
    )
    raises_unchanged(
        w, InvalidValueError, "`degre`", lambda: w.set_gravity_controls("craft", [{"source": "Earth", "degre": 2}])
    )
    raises_unchanged(w, InvalidValueError, "source", lambda: w.set_gravity_controls("craft", [{"degree": 2}]))
    raises_unchanged(
        w,
        InvalidValueError,
        "gradient",
        lambda: w.set_gravity_controls("craft", [{"source": "Earth"}], gradient_torque=True),
    )
    raises_unchanged(w, UnknownNameError, "nobody", lambda: w.set_gravity_control("nobody", "Earth"))
    raises_unchanged(w, InvalidValueError, "≥ 0", lambda: w.set_gravity_control("craft", "Earth", degree=-1))
    raises_unchanged(
        w, TypeError, "bool", lambda: w.set_gravity_controls("craft", [{"source": "Earth", "active": "yes"}])
    )
    raises_unchanged(w, InvalidValueError, "≥ 0", lambda: w.set_orientation_update_interval(-1.0))
    raises_unchanged(w, TypeError, "int", lambda: w.set_gravity_control("craft", "Earth", degree=4.0))
    assert w.gravity_controls("craft")[0].degree == 4
    w.set_gravity_control("craft", "Earth", degree=np.int64(6))  # numpy integers are integers
    assert w.gravity_controls("craft")[0].degree == 6
    # a valid change takes effect; gradient torque once a control has gradient=True
    w.set_gravity_controls(
        "craft", [{"source": "Earth", "degree": 2, "order": 0, "gradient": True}], gradient_torque=True
    )
    assert w.gravity_gradient_torque("craft")
    w.set_gravity_gradient_torque("craft", False)
    assert not w.gravity_gradient_torque("craft")
    w.set_orientation_update_interval(0.0)
    assert w.orientation_update_interval == 0.0


def test_no_environment():
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    add_craft(w, "space", [7e6, 0, 0])
    raises_unchanged(w, InvalidValueError, "environment", lambda: w.set_gravity_control("craft", "Earth"))
    raises_unchanged(w, UnknownNameError, "Earth", lambda: w.planet_mu("Earth"))
    raises_unchanged(w, InvalidValueError, "environment", lambda: w.set_orientation_update_interval(10.0))
    assert w.gravity_controls("craft") == [] and not w.gravity_gradient_torque("craft")


def test_set_environment_errors_change_nothing(de421):
    w = dynbody.World()
    raises_unchanged(w, InvalidValueError, "'gravity'", lambda: w.set_environment([{"name": "Earth", "gravity": 1}]))
    raises_unchanged(w, InvalidValueError, "name", lambda: w.set_environment([{"mu": 1e14}]))
    raises_unchanged(
        w, InvalidValueError, "'spinning'", lambda: w.set_environment([{"name": "Earth", "rotation": "spinning"}])
    )
    raises_unchanged(w, InvalidValueError, "mu", lambda: w.set_environment([{"name": "Vulcan"}]))
    raises_unchanged(w, InvalidValueError, "mu", lambda: w.set_environment([{"name": "Earth", "mu": -1.0}]))
    raises_unchanged(w, DuplicateNameError, "Earth", lambda: w.set_environment([{"name": "Earth"}, {"name": "Earth"}]))
    raises_unchanged(
        w,
        InvalidValueError,
        "position",
        lambda: w.set_environment([{"name": "Earth", "position": [1, 2, 3]}], ephemeris=de421),
    )
    raises_unchanged(
        w,
        InvalidValueError,
        "eop",
        lambda: w.set_environment([{"name": "Moon", "rotation": "iau_moon", "eop": "finals2000A.all"}]),
    )
    raises_unchanged(
        w,
        dynbody.DataFileError,
        "nope_field",
        lambda: w.set_environment([{"name": "Earth", "gravity_field": "nope_field.txt"}]),
    )
    raises_unchanged(w, TypeError, "list", lambda: w.set_environment({"name": "Earth"}))
    raises_unchanged(w, TypeError, "dict", lambda: w.set_environment(["Earth"]))
    raises_unchanged(w, TypeError, "number", lambda: w.set_environment([{"name": "Earth", "mu": "big"}]))
    # a frame name taken by the user
    w.add_frame("Earth.inertial", inertial=True)
    raises_unchanged(w, DuplicateNameError, "Earth.inertial", lambda: w.set_environment([{"name": "Earth"}]))
    # installed once
    w2 = dynbody.World()
    w2.set_environment([{"name": "Earth", "eop": "finals2000A.all"}])
    assert w2.planet_frames("Earth") == ("Earth.inertial", "Earth.pfix")
    raises_unchanged(w2, InvalidValueError, "already", lambda: w2.set_environment([{"name": "Moon"}]))
    assert w2.planet_names() == ["Earth"]


def test_earth_orientation_in_the_environment():
    """Earth.pfix is set from the same EarthOrientation the module exposes (EOP given as a
    table object here): its attitude is T_ICRF_ITRF at the clock's TT."""
    table = dynbody.EopTable("finals2000A.all")
    w = dynbody.World()
    w.set_epoch("2019-07-04T12:00:00 TT")
    w.set_environment([{"name": "Earth", "rotation": "iau2006", "eop": table}])
    t_frame = w.relative_state("Earth.pfix", "Earth.inertial").matrix
    jd_days = (
        dynbody.Epoch("2019-07-04T12:00:00 TT").tt_seconds() - dynbody.Epoch("2000-01-01T12:00:00 TT").tt_seconds()
    )
    # The engine splits the TT date as (2451545 + whole days, day fraction), SOFA's
    # recommended split; (2451545, days) would lose ~1e-7 s (1e-11 rad of rotation).
    whole_days, day_fraction = divmod(jd_days / 86400.0, 1.0)
    t_model, omega = dynbody.EarthOrientation("iau2006", table).matrix(2451545.0 + whole_days, day_fraction)
    # through a quaternion and back: 1e-15
    np.testing.assert_allclose(t_frame, t_model, rtol=0, atol=1e-14)
    np.testing.assert_allclose(w.state("Earth.pfix").ang_vel, omega, rtol=1e-14, atol=0)


# --- the data path ------------------------------------------------------------------------


def test_data_path(monkeypatch, tmp_path):
    skyfield = package_data_file("skyfield_data", "de421.bsp").parent
    paths = dynbody.data_path()
    assert str(skyfield) in paths
    assert len(paths) == len({os.path.normcase(os.path.abspath(p)) for p in paths})
    # the user's entries stay first; extending again adds nothing twice
    monkeypatch.setenv("DYNBODY_DATA_PATH", os.pathsep.join([str(tmp_path), str(skyfield)]))
    dynbody._extend_data_path()
    again = dynbody.data_path()
    assert again[:2] == [str(tmp_path), str(skyfield)]
    assert again.count(str(skyfield)) == 1
    dynbody._extend_data_path()
    assert dynbody.data_path() == again
    # a file in a user directory is found by name (first directory first)
    (tmp_path / "my_field.txt").write_text(
        "# mu = 1.0e14 m^3/s^2\n# reference radius = 6.0e6 m\n2 0 0 0\n2 1 0 0\n2 2 0 0\n"
    )
    assert dynbody.GravityField.load("my_field.txt").mu == 1.0e14
