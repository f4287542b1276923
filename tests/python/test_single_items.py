"""Single-item state initialization relative to any reference (issue 15, item 11; JEOD's
``set_items``): an initializer gives any non-empty subset of position, velocity, attitude
and rate; the other items keep the subject's state. JEOD's semantics
(``DynBodyInit::apply_user_inputs``): the subject's current state relative to the
reference, the given items laid over it, the result composed back into the integration
frame, and only the given items set. A velocity given alone needs the subject's position
(the reference's rotation carries ω × r) and a rate given alone its attitude, so such an
initializer waits in the staged passes until another one has set them.

Oracle: the composition formulas of docs/conventions.md written here with numpy from the
reference's state relative to Earth.inertial (``r = r_R + T_IRᵀ r_SR``,
``v = v_R + T_IRᵀ (v_SR + ω_R × r_SR)``, ``T_IS = T_RS T_IR``, ``ω_S = ω_SR + T_RS ω_R``).

Tolerances: positions of ~7e6 m (one ulp 9.3e-10 m) through a few roundings: 1e-8 m;
velocities of ~8e3 m/s (ulp 9.1e-13 m/s) including ω × r ≈ 500 m/s: 1e-11 m/s; attitudes
products of two or three rotations (a few ε per element): 1e-15; rates of ~1e-3 rad/s (ulp
2e-19): 1e-17 rad/s.
"""

import textwrap

import dynbody
import numpy as np
import pytest
from dynbody import ActionError, InvalidValueError
from test_actions import make_world  # Earth, and 'target' and 'chaser' in Earth.inertial

R_INERTIAL = np.array([6.778e6, 1.0e5, -2.0e5])
V_INERTIAL = np.array([-100.0, 7.0e3, 3.5e3])
P_FIXED = np.array([4.0e6, -3.0e6, 4.5e6])
V_FIXED = np.array([10.0, -20.0, 30.0])
QUATERNION = dynbody.left_quaternion_from_axis_angle([0.3, -0.4, 0.866], 0.7)
RATE = np.array([1.0e-3, -2.0e-3, 5.0e-4])
IDENTITY = {"quaternion": [1.0, 0.0, 0.0, 0.0]}


def init(name, body="chaser", **entry):
    return {"name": name, "initialize": {"body": body, **entry}}


TARGET_TRANSLATION = init(
    "target_translation",
    body="target",
    reference="Earth.inertial",
    position=R_INERTIAL.tolist(),
    velocity=V_INERTIAL.tolist(),
)
TARGET_ROTATION = init(
    "target_rotation",
    body="target",
    reference="Earth.inertial",
    attitude={"euler_sequence": "yaw_pitch_roll", "euler_angles_deg": [10.0, -20.0, 5.0]},
    ang_vel=[0.0, -0.0011, 0.0002],
)


def fixed_frame(w):
    """Earth.pfix relative to Earth.inertial: T_IF and ω_F (pfix axes)."""
    s = w.relative_state("Earth.pfix", "Earth.inertial")
    return s.matrix, s.ang_vel


def test_position_only_in_a_rotating_frame_keeps_the_velocity():
    """The position relative to Earth.pfix, the velocity relative to Earth.inertial, by two
    initializers in either order: the position is rotated into the inertial axes and the
    velocity is exactly the one given (the position-only initializer does not touch it)."""
    results = []
    for order in [1, -1]:
        w = make_world()
        actions = [
            init("where", reference="Earth.pfix", position=P_FIXED.tolist()),
            init("how_fast", reference="Earth.inertial", velocity=V_INERTIAL.tolist()),
            init("pointing", reference="Earth.inertial", attitude=IDENTITY, ang_vel=[0.0, 0.0, 0.0]),
        ][::order]
        w.apply_actions(actions)
        t_if, _ = fixed_frame(w)
        s = w.relative_state("chaser.composite_body", "Earth.inertial")
        np.testing.assert_allclose(s.position, t_if.T @ P_FIXED, rtol=0, atol=1e-8)
        assert np.array_equal(s.velocity, V_INERTIAL)
        results.append((s.position.tolist(), s.velocity.tolist()))
    assert results[0] == results[1]


def test_velocity_alone_waits_for_the_position_and_carries_omega_cross_r():
    """A velocity relative to Earth.pfix given alone is listed first; it waits one pass for
    the position (set relative to Earth.inertial) and then means v_I = T_IFᵀ (v + ω × r_F)."""
    w = make_world()
    report = w.apply_actions(
        [
            init("how_fast", reference="Earth.pfix", velocity=V_FIXED.tolist()),
            init("where", reference="Earth.inertial", position=R_INERTIAL.tolist()),
        ]
    )
    assert report.applied == ["where", "how_fast"]
    assert report.passes == 2
    t_if, omega = fixed_frame(w)
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    assert np.array_equal(s.position, R_INERTIAL)
    r_fixed = t_if @ R_INERTIAL
    expected = t_if.T @ (V_FIXED + np.cross(omega, r_fixed))
    np.testing.assert_allclose(s.velocity, expected, rtol=0, atol=1e-11)
    # The ω × r term is there (≈ 500 m/s), so the test would see it missing.
    assert np.linalg.norm(np.cross(omega, r_fixed)) > 400.0
    assert w.initialized_items("chaser.composite_body") == ["position", "velocity"]


def lvlh_of(w, vehicle):
    """JEOD's LVLH frame of ``vehicle`` (z = −r̂, y = −ĥ): T_I_lvlh, its rate (LVLH axes)."""
    t = w.relative_state(f"{vehicle}.composite_body", "Earth.inertial")
    h = np.cross(t.position, t.velocity)
    z = -t.position / np.linalg.norm(t.position)
    y = -h / np.linalg.norm(h)
    frame = np.vstack([np.cross(y, z), y, z])
    return frame, np.array([0.0, -np.linalg.norm(h) / np.dot(t.position, t.position), 0.0])


def test_attitude_relative_to_another_vehicle_and_rate_relative_to_its_lvlh_frame():
    """Attitude only relative to the target's structure frame, rate only relative to the
    target's LVLH frame (listed first: it waits for the attitude), the translation relative
    to Earth.inertial."""
    w = make_world()
    w.apply_actions(
        [
            init("spin", lvlh={"vehicle": "target", "planet": "Earth"}, ang_vel=RATE.tolist()),
            init("aligned", reference="target.structure", attitude={"quaternion": QUATERNION}),
            TARGET_ROTATION,
            TARGET_TRANSLATION,
            init(
                "chaser_translation",
                reference="Earth.inertial",
                position=(R_INERTIAL + [100.0, 0.0, 0.0]).tolist(),
                velocity=V_INERTIAL.tolist(),
            ),
        ]
    )
    structure = w.relative_state("target.structure", "Earth.inertial")
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    m_given = dynbody.matrix_from_left_quaternion(QUATERNION)
    np.testing.assert_allclose(s.matrix, m_given @ structure.matrix, rtol=0, atol=1e-15)
    frame, lvlh_rate = lvlh_of(w, "target")
    t_lvlh_chaser = s.matrix @ frame.T
    # ω_S = ω_SR + T_RS ω_R: the rate relative to the LVLH frame is the one given.
    np.testing.assert_allclose(s.ang_vel - t_lvlh_chaser @ lvlh_rate, RATE, rtol=0, atol=1e-17)
    # ... and differs from the inertial rate by the LVLH frame's own (≈ 1.1e-3 rad/s).
    assert np.linalg.norm(s.ang_vel - RATE) > 1e-3


def test_a_body_frame_reference_needs_only_what_the_given_items_read():
    """A position relative to the target's structure needs the target's position and
    attitude, not its velocity or rate: it applies while the target has no velocity. A
    velocity relative to it needs all four, and waits for them in vain: an ActionError names
    the missing items, and nothing changes."""
    w = make_world()
    w.apply_actions(
        [
            init("target_where", body="target", reference="Earth.inertial", position=R_INERTIAL.tolist()),
            init("target_pointing", body="target", reference="Earth.inertial", attitude={"quaternion": QUATERNION}),
            init("near", reference="target.structure", position=[10.0, -5.0, 2.0]),
        ]
    )
    assert w.initialized_items("target.composite_body") == ["position", "attitude"]
    structure = w.relative_state("target.structure", "Earth.inertial")
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    expected = structure.position + structure.matrix.T @ np.array([10.0, -5.0, 2.0])
    np.testing.assert_allclose(s.position, expected, rtol=0, atol=1e-8)
    before = (w.state("chaser.composite_body").velocity.tolist(), w.initialized_items("chaser.composite_body"))
    with pytest.raises(ActionError, match=r"'closing' waits for velocity, rate of 'target.structure'"):
        w.apply_actions([init("closing", reference="target.structure", velocity=[0.1, 0.0, 0.0])])
    assert (w.state("chaser.composite_body").velocity.tolist(), w.initialized_items("chaser.composite_body")) == before


def test_a_velocity_nobody_gives_a_position_for_is_an_error():
    w = make_world()
    with pytest.raises(ActionError, match=r"'how_fast' waits for position of 'chaser.composite_body'"):
        w.apply_actions([init("how_fast", reference="Earth.pfix", velocity=V_FIXED.tolist())])
    assert w.initialized_items("chaser.composite_body") == []
    # World.initialize checks the same readiness.
    with pytest.raises(ActionError, match="waits for position of 'chaser.composite_body'"):
        w.initialize({"body": "chaser", "reference": "Earth.pfix", "velocity": V_FIXED.tolist()})


def test_curvilinear_values_need_the_position():
    w = make_world()
    w.apply_actions([TARGET_TRANSLATION, TARGET_ROTATION])
    w.initialize({"body": "chaser", "reference": "Earth.inertial", "position": R_INERTIAL.tolist()})
    with pytest.raises(InvalidValueError, match="curvilinear LVLH coordinates need the position"):
        w.initialize(
            {
                "body": "chaser",
                "lvlh": {"vehicle": "target", "planet": "Earth", "curvilinear": True},
                "velocity": [0.1, 0, 0],
            }
        )


SCENARIO = """\
[simulation]
epoch = "2026-06-01T00:00:00 TT"
duration = 20.0
step = 1.0

[environment]
[[environment.planets]]
name = "Earth"

[[bodies]]
name = "chaser"
integration_frame = "Earth.inertial"
mass = 100.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [10.0, 20.0, 25.0]

[[initializers]]
body = "chaser"
reference = "Earth.inertial"
position = {position}
velocity = {velocity}
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.01]

[[events]]
time = 10.0
initialize = {{ body = "chaser", reference = "Earth.pfix", velocity = [0.0, 0.0, 0.0] }}
"""


def test_an_event_sets_the_velocity_alone_mid_run(tmp_path):
    """An ``initialize`` event with the velocity alone relative to Earth.pfix (come to rest
    over the ground, no gravity): the position and the rotation carry on unchanged, the
    velocity becomes ω × r of the Earth's rotation, and the body then co-rotates."""
    path = tmp_path / "rest.toml"
    path.write_text(textwrap.dedent(SCENARIO).format(position=R_INERTIAL.tolist(), velocity=[10.0, 20.0, 0.0]))
    sim = dynbody.load_scenario(path)
    sim.run_until(9.0)
    w = sim.world
    # No gravity: straight-line motion, so the position at 10 s is known exactly.
    sim.run_until(10.0)
    s = w.relative_state("chaser.composite_body", "Earth.inertial")
    np.testing.assert_allclose(s.position, R_INERTIAL + 10.0 * np.array([10.0, 20.0, 0.0]), rtol=0, atol=1e-8)
    t_if, omega = fixed_frame(w)
    np.testing.assert_allclose(s.velocity, t_if.T @ np.cross(omega, t_if @ s.position), rtol=0, atol=1e-11)
    relative = w.relative_state("chaser.composite_body", "Earth.pfix")
    np.testing.assert_allclose(relative.velocity, np.zeros(3), rtol=0, atol=1e-11)
    # The rotation was not touched: 10 s at 0.01 rad/s about z.
    expected_q = dynbody.left_quaternion_from_axis_angle([0.0, 0.0, 1.0], 0.1)
    np.testing.assert_allclose(s.quaternion, expected_q, rtol=0, atol=1e-15)
