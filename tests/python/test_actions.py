"""Body actions (World.apply_actions, World.initialize): JEOD's staged initialization — mass
properties, attachments, then state initializations in passes until every reference has the
state it needs — and its errors (ActionError for a cycle or a state nobody sets)."""

import math

import dynbody
import dynbody.verify
import numpy as np
import pytest
from dynbody import ActionError, DuplicateNameError, InvalidValueError

# The dicts are spelled as the entries of a scenario file (docs/scenarios.md): an action is
# {"initialize": <an [[initializers]] entry>}, {"attach": ...} or {"set_mass": ...}.
ELEMENTS = {
    "set": 2,
    "semi_major_axis": 6778137.0,
    "eccentricity": 0.0005,
    "inclination_deg": 51.64,
    "raan_deg": 45.0,
    "arg_periapsis_deg": 30.0,
    "mean_anomaly_deg": 10.0,
}
# The same set in radians, as dynbody.state_from_elements takes it.
ELEMENTS_RAD = {
    "semi_major_axis": 6778137.0,
    "eccentricity": 0.0005,
    "inclination": math.radians(51.64),
    "raan": math.radians(45.0),
    "arg_periapsis": math.radians(30.0),
    "mean_anomaly": math.radians(10.0),
}
TARGET_ORBIT = {
    "name": "target_orbit",
    "initialize": {"body": "target", "reference": "Earth.inertial", "elements": ELEMENTS},
}
TARGET_ATTITUDE = {
    "name": "target_attitude",
    "initialize": {
        "body": "target",
        "reference": "Earth.inertial",
        "attitude": {"euler_sequence": "yaw_pitch_roll", "euler_angles_deg": np.degrees([0.1, 0.2, -0.05])},
        "ang_vel": [0.0, -0.0011, 0.0],
    },
}
LVLH = {"vehicle": "target", "planet": "Earth"}
CHASER_QUATERNION = dynbody.left_quaternion_from_axis_angle([0.0, 0.0, 1.0], 0.3)
CHASER_STATE = {
    "body": "chaser",
    "frame": "composite_body",
    "lvlh": LVLH,
    "position": [-150.0, 2.0, 10.0],
    "velocity": [0.05, 0.0, -0.01],
    "attitude": {"quaternion": CHASER_QUATERNION},
    "ang_vel": [0.0, 0.001, 0.0],
}
CHASER = {"name": "chaser_lvlh", "initialize": CHASER_STATE}


def make_world():
    w = dynbody.World()
    w.set_environment([{"name": "Earth"}])
    for body in ["target", "chaser"]:
        w.add_body(
            body,
            integration_frame="Earth.inertial",
            mass=1000.0,
            center_of_mass=[0.2, 0.0, 0.1],
            principal_moments=[1.0e3, 2.0e3, 2.5e3],
        )
    return w


def snapshot(w):
    """Every frame's local state and every body frame's initialized items, exactly."""
    out = {}
    for name in w.frame_names():
        s = w.state(name)
        out[name] = tuple(tuple(a.ravel().tolist()) for a in (s.position, s.velocity, s.quaternion, s.ang_vel))
    for body in w.bodies():
        for frame in w.body_frames(body):
            out[frame + " items"] = tuple(w.initialized_items(frame))
        out[body + " parent"] = w.parent_body(body)
        c = w.core(body)
        out[body + " mass"] = (c.mass, tuple(c.center_of_mass.tolist()))
    return out


def lvlh_relative(w, subject, vehicle):
    """The state of ``subject`` relative to ``vehicle``'s LVLH frame, computed here: JEOD's
    axes (z = −r̂, y = −ĥ, x = y × z; rate (0, −|h|/r², 0)) from the vehicle's composite body
    relative to Earth.inertial, and the relative-state formulas of docs/conventions.md."""
    t = w.relative_state(f"{vehicle}.composite_body", "Earth.inertial")
    r, v = t.position, t.velocity
    h = np.cross(r, v)
    z = -r / np.linalg.norm(r)
    y = -h / np.linalg.norm(h)
    frame = np.vstack([np.cross(y, z), y, z])
    rate = np.array([0.0, -np.linalg.norm(h) / np.dot(r, r), 0.0])
    s = w.relative_state(subject, "Earth.inertial")
    position = frame @ (s.position - r)
    velocity = frame @ (s.velocity - v) - np.cross(rate, position)
    matrix = s.matrix @ frame.T
    ang_vel = s.ang_vel - matrix @ rate
    return position, velocity, matrix, ang_vel


def check_chaser(w, state=CHASER_STATE):
    """The chaser's rebuilt LVLH state equals the input. Tolerances: positions are
    differences of ≈ 6.8e6 m vectors (one ulp 9.3e-10 m) through a few roundings each way: 1e-8
    m; velocities differences of ≈ 7.7e3 m/s (ulp 9.1e-13 m/s) plus ω × r of 1e-3 rad/s ×
    150 m: 1e-10 m/s; the attitude a product of two rotations (4ε per element: 1e-15); the
    rate differences of ≈ 1e-3 rad/s (ulp 2e-19): 1e-17 rad/s."""
    position, velocity, matrix, ang_vel = lvlh_relative(w, "chaser.composite_body", "target")
    expected = dynbody.matrix_from_left_quaternion(state["attitude"]["quaternion"])
    assert np.max(np.abs(position - state["position"])) <= 1e-8
    assert np.max(np.abs(velocity - state["velocity"])) <= 1e-10
    assert np.max(np.abs(matrix - expected)) <= 1e-15
    assert np.max(np.abs(ang_vel - state["ang_vel"])) <= 1e-17


def test_order_does_not_matter():
    w1, w2 = make_world(), make_world()
    report1 = w1.apply_actions([CHASER, TARGET_ORBIT, TARGET_ATTITUDE])
    report2 = w2.apply_actions([TARGET_ORBIT, TARGET_ATTITUDE, CHASER])
    assert (report1.applied, report1.passes) == (["target_orbit", "target_attitude", "chaser_lvlh"], 2)
    assert (report2.applied, report2.passes) == (["target_orbit", "target_attitude", "chaser_lvlh"], 1)
    assert repr(report2) == 'ActionReport(applied=["target_orbit", "target_attitude", "chaser_lvlh"], passes=1)'
    assert snapshot(w1) == snapshot(w2)  # identical states, bit for bit
    check_chaser(w1)
    for body in ["target", "chaser"]:
        assert w1.propagate_state(body) == ["position", "velocity", "attitude", "rate"]
    # The target is where its elements put it: the engine's own conversion (the reference is
    # the integration frame, so the composition is with the identity). The degrees of the
    # action and the radians here are both converted by f64 to_radians / math.radians (the
    # same correctly rounded product): exact.
    r, v = dynbody.state_from_elements(2, ELEMENTS_RAD, w1.planet_mu("Earth"))
    s = w1.relative_state("target.composite_body", "Earth.inertial")
    assert np.array_equal(s.position, r) and np.array_equal(s.velocity, v)


def test_mass_and_attach_actions_come_first():
    w = make_world()
    w.add_body(
        "pod",
        integration_frame="Earth.inertial",
        mass=50.0,
        center_of_mass=[0.0, 0.0, 0.0],
        principal_moments=[5.0, 5.0, 5.0],
    )
    report = w.apply_actions(
        [
            CHASER,
            {"name": "pod_on_chaser", "attach": {"child": "pod", "parent": "chaser", "position": [0.0, 0.0, 2.0]}},
            TARGET_ORBIT,
            {
                "name": "chaser_mass",
                "set_mass": {
                    "body": "chaser",
                    "mass": 1500.0,
                    "center_of_mass": [0.1, 0.0, 0.0],
                    "inertia": np.diag([1.5e3, 2.5e3, 3.0e3]),
                },
            },
            TARGET_ATTITUDE,
        ]
    )
    assert report.applied == ["chaser_mass", "pod_on_chaser", "target_orbit", "target_attitude", "chaser_lvlh"]
    assert w.parent_body("pod") == "chaser"
    assert w.core("chaser").mass == 1500.0
    assert w.composite("chaser").mass == 1550.0
    check_chaser(w)
    # The pod rides along: its structure is 2 m along the chaser's structural z.
    assert w.initialized_items("pod.structure") == ["position", "velocity", "attitude", "rate"]


def test_cycle_raises_action_error_and_changes_nothing():
    w = make_world()
    before = snapshot(w)
    a = {
        "name": "chaser_from_target",
        "initialize": {"body": "chaser", "lvlh": LVLH, "position": [-100.0, 0.0, 0.0], "velocity": [0.0, 0.0, 0.0]},
    }
    b = {
        "name": "target_from_chaser",
        "initialize": {
            "body": "target",
            "reference": "chaser.composite_body",
            "position": [100.0, 0.0, 0.0],
            "velocity": [0.0, 0.0, 0.0],
            "attitude": {"matrix": np.eye(3)},
            "ang_vel": [0.0, 0.0, 0.0],
        },
    }
    for actions in ([a, b], [b, a]):
        with pytest.raises(ActionError, match="cycle") as info:
            w.apply_actions(actions + [TARGET_ATTITUDE])
        assert "'chaser_from_target'" in str(info.value) and "'target_from_chaser'" in str(info.value)
        assert isinstance(info.value, dynbody.DynbodyError) and not isinstance(info.value, ValueError)
        assert snapshot(w) == before  # not even target_attitude, which was ready, was kept


def test_waiting_for_a_state_nobody_sets():
    w = make_world()
    before = snapshot(w)
    with pytest.raises(ActionError) as info:
        w.apply_actions([TARGET_ATTITUDE, CHASER])
    text = str(info.value)
    assert "'chaser_lvlh' waits for position, velocity of 'target.composite_body'" in text
    assert "which no action sets" in text
    assert snapshot(w) == before
    # initialize() checks the same readiness.
    with pytest.raises(ActionError, match="waits for position, velocity of 'target.composite_body'"):
        w.initialize(CHASER_STATE)
    assert snapshot(w) == before


def test_initialize_during_a_run():
    """A state override between steps, relative to the moving target's LVLH frame: after it
    the rebuilt LVLH state is the input (check_chaser), and the run continues."""
    w = make_world()
    w.apply_actions([TARGET_ORBIT, TARGET_ATTITUDE, CHASER])
    for body in ["target", "chaser"]:
        w.set_gravity_control(body, "Earth")
    w.run(60.0, 10.0)
    moved = lvlh_relative(w, "chaser.composite_body", "target")[0]
    assert np.linalg.norm(moved - CHASER_STATE["position"]) > 1.0  # the run moved it
    override = {**CHASER_STATE, "position": [-40.0, 0.0, 0.0], "velocity": [0.0, 0.0, 0.0]}
    w.initialize(override)
    assert w.time == 60.0
    check_chaser(w, override)
    w.step(10.0)
    # Translational only: the attitude keeps its value.
    attitude_before = w.state("chaser.composite_body").quaternion
    w.initialize(
        {"body": "chaser", "reference": "Earth.inertial", "position": [7.0e6, 0.0, 0.0], "velocity": [0.0, 7.5e3, 0.0]}
    )
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    assert np.array_equal(s.position, [7.0e6, 0.0, 0.0]) and np.array_equal(s.velocity, [0.0, 7.5e3, 0.0])
    assert np.array_equal(w.state("chaser.composite_body").quaternion, attitude_before)


def test_ned_and_element_references():
    """A NED site reference (spherical Earth given as a radius) and element sets 4 and 3 with
    an explicit planet_radius, each rebuilt here: the NED site by position_from_geodetic and
    ned_transform, the elements by state_from_elements (same engine conversion; the
    reference Earth.inertial is the integration frame: exact)."""
    w = make_world()
    site = {
        "planet": "Earth",
        "latitude_deg": math.degrees(0.5),
        "longitude_deg": math.degrees(-1.4),
        "altitude": 400e3,
        "shape": 6371e3,
    }
    # The site in radians again, as dynbody.position_from_geodetic takes it.
    latitude, longitude = math.radians(site["latitude_deg"]), math.radians(site["longitude_deg"])
    w.apply_actions(
        [
            {
                "name": "target_ned",
                "initialize": {
                    "body": "target",
                    "ned": site,
                    "position": [10.0, 20.0, -5.0],
                    "velocity": [0.0, 0.0, 0.0],
                },
            },
            {
                "name": "chaser_set4",
                "initialize": {
                    "body": "chaser",
                    "reference": "Earth.inertial",
                    "elements": {
                        "set": 4,
                        "planet_radius": 6.0e6,
                        "inclination_deg": math.degrees(0.5),
                        "raan_deg": math.degrees(1.0),
                        "periapsis_altitude": 800e3,
                        "apoapsis_altitude": 2000e3,
                        "arg_periapsis_deg": math.degrees(2.0),
                        "true_anomaly_deg": math.degrees(0.3),
                    },
                },
            },
        ]
    )
    pfix = w.relative_state("target.composite_body", "Earth.pfix")
    expected = dynbody.position_from_geodetic(latitude, longitude, 400e3, shape=6371e3) + dynbody.ned_transform(
        latitude, longitude
    ).T @ np.array([10.0, 20.0, -5.0])
    # Differences of 6.8e6 m vectors through the Earth's rotation and back: 1e-8 m (ulp 9.3e-10 m).
    assert np.max(np.abs(pfix.position - expected)) <= 1e-8
    r, v = dynbody.state_from_elements(
        4,
        {
            "inclination": math.radians(math.degrees(0.5)),
            "raan": math.radians(math.degrees(1.0)),
            "periapsis_altitude": 800e3,
            "apoapsis_altitude": 2000e3,
            "arg_periapsis": math.radians(math.degrees(2.0)),
            "true_anomaly": math.radians(math.degrees(0.3)),
        },
        w.planet_mu("Earth"),
        planet_radius=6.0e6,
    )
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    assert np.array_equal(s.position, r) and np.array_equal(s.velocity, v)


def test_malformed_actions_are_rejected_before_anything_changes():
    """The dicts are read by the scenario's own serde types: an unknown or missing key is
    named with its path, as in a scenario file."""
    w = make_world()
    before = snapshot(w)
    bad = [
        ([{**TARGET_ORBIT, "colour": "red"}], InvalidValueError, r"actions\[0\]\.colour .*unknown field `colour`"),
        ([{"name": "x", "initialize": {**CHASER_STATE, "speed": 1.0}}], InvalidValueError, "unknown field `speed`"),
        (
            [{"name": "x", "initialize": {**CHASER_STATE, "lvlh": {**LVLH, "axes": "jeod"}}}],
            InvalidValueError,
            r"initialize\.lvlh\.axes .*unknown field `axes`",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {
                        "body": "target",
                        "reference": "Earth.inertial",
                        "elements": {**ELEMENTS, "true_anomaly_deg": 0.1},
                    },
                }
            ],
            InvalidValueError,
            "true_anomaly_deg",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {
                        "body": "target",
                        "reference": "Earth.inertial",
                        "elements": {k: x for k, x in ELEMENTS.items() if k != "raan_deg"},
                    },
                }
            ],
            InvalidValueError,
            "raan_deg",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {"body": "target", "reference": "Earth.inertial", "elements": {**ELEMENTS, "set": 7}},
                }
            ],
            InvalidValueError,
            "7",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {"body": "target", "reference": "Earth.inertial"},
                }
            ],
            InvalidValueError,
            "give any of position, velocity, attitude, ang_vel",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {
                        "body": "target",
                        "reference": "Earth.inertial",
                        "elements": ELEMENTS,
                        "attitude": {"quaternion": [1, 0, 0, 0]},
                    },
                }
            ],
            InvalidValueError,
            "elements give the position and velocity",
        ),
        (
            [
                {
                    "name": "x",
                    "initialize": {**CHASER_STATE, "attitude": {"quaternion": [1, 0, 0, 0], "matrix": np.eye(3)}},
                }
            ],
            InvalidValueError,
            "exactly one of quaternion",
        ),
        ([{"name": "x"}], InvalidValueError, "exactly one of initialize, attach, set_mass"),
        ([{"name": "x", "initialize": CHASER_STATE, "set_mass": {}}], InvalidValueError, "set_mass"),
        ([TARGET_ORBIT, {**TARGET_ATTITUDE, "name": "target_orbit"}], DuplicateNameError, "target_orbit"),
        (
            [{"name": "x", "initialize": {**CHASER_STATE, "attitude": {"quaternion": [1.0, 0.1, 0.0, 0.0]}}}],
            dynbody.InvalidQuaternionError,
            "quaternion",
        ),
        # An error inside an action keeps its class; the message names the action.
        (
            [{"name": "x", "initialize": {**CHASER_STATE, "position": [math.nan, 0.0, 0.0]}}, TARGET_ORBIT],
            dynbody.NonFiniteError,
            "body action 'x'",
        ),
        (
            [{"name": "ghost", "initialize": {**CHASER_STATE, "body": "nobody"}}],
            dynbody.UnknownNameError,
            "body action 'ghost'",
        ),
        ([{"name": "x", "attach": {"child": "chaser", "parent": "target"}}], InvalidValueError, "child_point"),
        (
            [{"name": "x", "set_mass": {"body": "chaser", "mass": 1.0, "center_of_mass": [0, 0, 0]}}],
            InvalidValueError,
            "exactly one of inertia",
        ),
        # Types are those of a scenario file: a bool is only a bool, three numbers are three.
        ([{"name": "x", "initialize": {**CHASER_STATE, "position": [1.0, 2.0]}}], InvalidValueError, "length 2"),
        ([{"name": "x", "initialize": {**CHASER_STATE, "position": "far"}}], TypeError, "invalid type"),
    ]
    for actions, error, text in bad:
        with pytest.raises(error, match=text):
            w.apply_actions(actions)
        assert snapshot(w) == before, actions
    with pytest.raises(TypeError, match="list of action dicts"):
        w.apply_actions(TARGET_ORBIT)
    with pytest.raises(TypeError, match="invalid type"):
        w.initialize({**CHASER_STATE, "body": 3})
    with pytest.raises(InvalidValueError, match="exactly one of reference, lvlh, ned"):
        w.initialize({k: x for k, x in CHASER_STATE.items() if k != "lvlh"})
    assert snapshot(w) == before


def test_state_init_scenario():
    """scenarios/vv/state_init.toml: 26 bodies, 42 initializers, chasers listed before the
    target they depend on; it loads, and the verification case rebuilds every initializer
    within its limits."""
    sim = dynbody.load_scenario(dynbody.verify.scenario_file("state_init.toml"))
    assert len(sim.world.bodies()) == 26
    result = dynbody.verify.run_case("state_init")
    assert result.passed, [m for m in result.metrics if not m.passed]


def test_scenario_triggers_report_when_they_fired():
    """A `[[triggers]]` docking fires once, and `Simulation.triggers` says when."""
    text = """
[simulation]
duration = 40.0
step = 0.5
[[frames]]
name = "space"
inertial = true
[[bodies]]
name = "target"
integration_frame = "space"
mass = 1000.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [100.0, 120.0, 140.0]
[[bodies.points]]
name = "dock"
position = [1.0, 0.0, 0.0]
[[bodies]]
name = "chaser"
integration_frame = "space"
mass = 100.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [10.0, 12.0, 14.0]
[[bodies.points]]
name = "probe"
position = [-1.0, 0.0, 0.0]
orientation = { matrix = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]] }
[[states]]
body = "target"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]
[[states]]
body = "chaser"
frame = "composite_body"
position = [4.0, 0.0, 0.0]
velocity = [-0.1, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]
[[triggers]]
name = "dock"
when = { frame = "chaser.probe", reference = "target.dock", below = 0.5 }
then = { attach = { child = "chaser", parent = "target", child_point = "probe", parent_point = "dock" } }
"""
    sim = dynbody.Simulation.from_toml(text, "triggers.toml")
    [before] = sim.triggers
    assert before.name == "dock" and before.when == "below" and before.fired_at is None
    assert before.frame == "chaser.probe" and before.reference == "target.dock" and before.distance == 0.5
    sim.run()
    [after] = sim.triggers
    # Closing at 0.1 m/s from 2 m between the ports: inside 0.5 m after 15 s, on the 0.5 s grid.
    assert 15.0 < after.fired_at <= 16.0
    assert sim.world.parent_body("chaser") == "target"


def test_elements_in_a_planet_fixed_frame_mean_an_inertial_orbit_by_default():
    """Issue 15, item 5: elements relative to Earth.pfix are, as in JEOD's orbit
    initializer, an inertial orbit expressed in the fixed axes at the epoch — the inertial
    state is (Tᵀ r, Tᵀ v), T = T_inertial_pfix, without ω × r (``velocity = "inertial"``,
    the default); ``velocity = "relative"`` makes (r, v) the state relative to the rotating
    frame. (r, v) come from state_from_elements (the engine's conversion, checked against
    the independent oracle in test_orbit.py). The two meanings differ by exactly |ω × r|
    (about 440 m/s here). Tolerances: rotating 6.8e6 m and 7.7e3 m/s vectors through two
    matrix products rounds to ~1e-9 m and ~1e-12 m/s; limits 1e-8 m and 1e-11 m/s."""
    r, v = dynbody.state_from_elements(2, ELEMENTS_RAD, make_world().planet_mu("Earth"))
    found = {}
    for meaning in ("inertial", "relative", None):
        w = make_world()
        elements = ELEMENTS if meaning is None else {**ELEMENTS, "velocity": meaning}
        w.apply_actions(
            [{"name": "orbit", "initialize": {"body": "target", "reference": "Earth.pfix", "elements": elements}}]
        )
        pfix = w.relative_state("Earth.pfix", "Earth.inertial")
        inertial = w.relative_state("target.composite_body", "Earth.inertial")
        relative = w.relative_state("target.composite_body", "Earth.pfix")
        np.testing.assert_allclose(inertial.position, pfix.matrix.T @ r, rtol=0, atol=1e-8)
        if meaning == "relative":
            np.testing.assert_allclose(relative.velocity, v, rtol=0, atol=1e-11)
        else:
            np.testing.assert_allclose(inertial.velocity, pfix.matrix.T @ v, rtol=0, atol=1e-11)
        found[meaning] = inertial.velocity
        omega_cross_r = np.linalg.norm(np.cross(pfix.ang_vel, r))
    assert np.array_equal(found[None], found["inertial"])
    gap = np.linalg.norm(found["inertial"] - found["relative"])
    assert abs(gap - omega_cross_r) <= 1e-9 and gap > 400.0, gap
    w = make_world()
    with pytest.raises(dynbody.UnknownNameError, match="elements velocity"):
        w.apply_actions(
            [
                {
                    "name": "orbit",
                    "initialize": {
                        "body": "target",
                        "reference": "Earth.pfix",
                        "elements": {**ELEMENTS, "velocity": "rotating"},
                    },
                }
            ]
        )


def lvlh_axes(r, v):
    """JEOD's LVLH axes (rows of T_inertial_lvlh) and rate (LVLH axes), computed here with
    numpy: ẑ = −r̂, ŷ = −ĥ, x̂ = ŷ × ẑ; ω = (0, −|h|/r², 0)."""
    h = np.cross(r, v)
    z = -r / np.linalg.norm(r)
    y = -h / np.linalg.norm(h)
    return np.array([np.cross(y, z), y, z]), np.array([0.0, -np.linalg.norm(h) / np.dot(r, r), 0.0])


def test_a_body_flies_relative_to_its_own_lvlh_frame():
    """Issue 15, item 9: the attitude and rate of a body relative to its *own* LVLH frame
    ("fly LVLH-aligned", JEOD's DynBodyInitLvlhRotState without a reference body). The
    rotational initializer comes first in the list: it waits for the translational one.
    Checked against the LVLH axes and rate computed here from the body's inertial state,
    for the identity (aligned) and for a turned attitude with a rate on top. Tolerance:
    products of unit vectors built two ways, a few ulp: 1e-14; rates of 1.1e-3 rad/s:
    1e-17 rad/s."""
    turn = dynbody.left_quaternion_from_axis_angle([0.0, 1.0, 0.0], 0.4)
    for quaternion, rate in [([1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), (turn, [0.0, 0.0, 2e-3])]:
        w = make_world()
        w.apply_actions(
            [
                {
                    "name": "fly_lvlh",
                    "initialize": {
                        "body": "target",
                        "lvlh": {"vehicle": "target", "planet": "Earth"},
                        "attitude": {"quaternion": quaternion},
                        "ang_vel": rate,
                    },
                },
                TARGET_ORBIT,
            ]
        )
        s = w.relative_state("target.composite_body", "Earth.inertial")
        axes, lvlh_rate = lvlh_axes(s.position, s.velocity)
        relative = dynbody.matrix_from_left_quaternion(quaternion)
        np.testing.assert_allclose(s.matrix, relative @ axes, rtol=0, atol=1e-14)
        np.testing.assert_allclose(s.ang_vel, np.asarray(rate) + relative @ lvlh_rate, rtol=0, atol=1e-17)
    # Setting the position relative to one's own LVLH frame stays an error.
    w = make_world()
    with pytest.raises(dynbody.InvalidValueError, match="own LVLH"):
        w.apply_actions(
            [
                TARGET_ORBIT,
                {
                    "name": "bad",
                    "initialize": {
                        "body": "target",
                        "lvlh": {"vehicle": "target", "planet": "Earth"},
                        "position": [0.0, 0.0, 0.0],
                        "velocity": [0.0, 0.0, 0.0],
                    },
                },
            ]
        )


def test_a_ned_frame_that_moves_with_a_vehicle():
    """Issue 15, item 10: ``ned = { planet, vehicle }`` is the NED frame of a vehicle (origin
    at its composite CoM, axes north, east, down at its geodetic sub-point, at rest in the
    planet-fixed frame), as a reference for another body and for the vehicle's own attitude
    ("fly NED-aligned"). Oracle: the NED axes rebuilt here from the vehicle's planet-fixed
    position with dynbody's geodetic conversion (checked against an independent
    implementation in test_frames.py) and ned_transform. Tolerances as in the test above."""
    w = make_world()
    w.apply_actions(
        [
            {
                "name": "target_ned_attitude",
                "initialize": {
                    "body": "target",
                    "ned": {"planet": "Earth", "vehicle": "target"},
                    "attitude": {"quaternion": [1.0, 0.0, 0.0, 0.0]},
                    "ang_vel": [0.0, 0.0, 0.0],
                },
            },
            {
                "name": "chaser_in_target_ned",
                "initialize": {
                    "body": "chaser",
                    "ned": {"planet": "Earth", "vehicle": "target"},
                    "position": [100.0, -20.0, 5.0],
                    "velocity": [0.0, 0.0, 0.0],
                },
            },
            TARGET_ORBIT,
        ]
    )
    target = w.relative_state("target.composite_body", "Earth.pfix")
    geodetic = dynbody.geodetic_from_position(target.position)
    t_pn = dynbody.ned_transform(geodetic[0], geodetic[1])  # T_pfix_NED
    np.testing.assert_allclose(target.matrix, t_pn, rtol=0, atol=1e-14)  # aligned
    np.testing.assert_allclose(target.ang_vel, 0.0, rtol=0, atol=1e-18)  # at rest in the NED frame
    chaser = w.relative_state("chaser.composite_body", "Earth.pfix")
    np.testing.assert_allclose(chaser.position, target.position + t_pn.T @ [100.0, -20.0, 5.0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(chaser.velocity, 0.0, rtol=0, atol=1e-11)  # at rest in pfix
    w = make_world()
    with pytest.raises(dynbody.InvalidValueError, match="site"):
        w.apply_actions(
            [
                {
                    "name": "both",
                    "initialize": {
                        "body": "chaser",
                        "ned": {"planet": "Earth", "vehicle": "target", "latitude_deg": 1.0},
                        "position": [0.0, 0.0, 0.0],
                        "velocity": [0.0, 0.0, 0.0],
                    },
                }
            ]
        )


def test_an_lvlh_frame_built_on_a_vehicle_point():
    """Issue 15, item 10: ``lvlh = { vehicle, planet, point }`` puts the LVLH origin at a
    vehicle point (JEOD's LVLH frame built on a vehicle point): its axes and rate follow the
    point's own inertial position and velocity. Oracle: ``lvlh_axes`` above from the
    point's state; tolerances as there (positions 1e-8 m)."""
    w = make_world()
    w.add_mass_point("target", "dock", position=[0.0, 0.0, 10.0])
    w.register_vehicle_point("target", "dock")
    w.apply_actions(
        [
            TARGET_ORBIT,
            TARGET_ATTITUDE,
            {
                "name": "chaser_at_dock",
                "initialize": {
                    "body": "chaser",
                    "lvlh": {"vehicle": "target", "planet": "Earth", "point": "dock"},
                    "position": [-30.0, 1.0, 2.0],
                    "velocity": [0.1, 0.0, 0.0],
                },
            },
        ]
    )
    dock = w.relative_state("target.dock", "Earth.inertial")
    axes, rate = lvlh_axes(dock.position, dock.velocity)
    chaser = w.relative_state("chaser.composite_body", "Earth.inertial")
    r = np.array([-30.0, 1.0, 2.0])
    np.testing.assert_allclose(chaser.position, dock.position + axes.T @ r, rtol=0, atol=1e-8)
    v = axes.T @ (np.array([0.1, 0.0, 0.0]) + np.cross(rate, r))
    np.testing.assert_allclose(chaser.velocity, dock.velocity + v, rtol=0, atol=1e-11)
    # Not the composite CoM's LVLH: the dock is 10 m off it.
    comp = w.relative_state("target.composite_body", "Earth.inertial")
    assert np.linalg.norm(dock.position - comp.position) > 9.0
