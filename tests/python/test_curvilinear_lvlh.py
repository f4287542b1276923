"""JEOD's circular curvilinear LVLH coordinates (issue 15, item 13), as an initializer and
as a recorded derived state.

Oracle: JEOD's definitions (``LvlhRelativeDerivedState``, circular curvilinear) written here
with numpy: for the reference radius R = |r| of the LVLH origin, a curvilinear position
(x′, y′, z′) is the rectilinear ``(ρ sin θ, y′, R − ρ cos θ)`` with θ = x′/R, ρ = R − z′;
the velocity is turned by θ about ŷ. The LVLH frame is rebuilt here from the target's
inertial state (ẑ = −r̂, ŷ = −ĥ). A point on the reference circle 1 km ahead along the arc
is then exactly R from the planet's centre.

Tolerances: positions of ~7e6 m through a few rotations: 1e-8 m (ulp 9e-10 m); velocities of
~8e3 m/s: 1e-11 m/s.
"""

import textwrap

import dynbody
import numpy as np

CHASER = {"position": [1000.0, 20.0, -50.0], "velocity": [0.3, -0.01, 0.02]}


def scenario(tmp_path):
    path = tmp_path / "curvilinear.toml"
    path.write_text(
        textwrap.dedent(
            f"""\
            [simulation]
            epoch = "2026-06-01T00:00:00 TT"
            duration = 10.0
            step = 1.0

            [environment]
            [[environment.planets]]
            name = "Earth"

            [[bodies]]
            name = "target"
            integration_frame = "Earth.inertial"
            mass = 1000.0
            center_of_mass = [0.0, 0.0, 0.0]
            principal_moments = [1.0e3, 2.0e3, 2.5e3]

            [[bodies]]
            name = "chaser"
            integration_frame = "Earth.inertial"
            mass = 100.0
            center_of_mass = [0.0, 0.0, 0.0]
            principal_moments = [10.0, 20.0, 25.0]

            [[initializers]]
            body = "chaser"
            lvlh = {{ vehicle = "target", planet = "Earth", curvilinear = true }}
            position = {CHASER["position"]}
            velocity = {CHASER["velocity"]}
            attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
            ang_vel = [0.0, 0.0, 0.0]

            [[initializers]]
            body = "target"
            reference = "Earth.inertial"
            elements = {{ set = 2, semi_major_axis = 6778137.0, eccentricity = 0.0005, inclination_deg = 51.64, raan_deg = 45.0, arg_periapsis_deg = 30.0, mean_anomaly_deg = 10.0 }}

            [[initializers]]
            body = "target"
            reference = "Earth.inertial"
            attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
            ang_vel = [0.0, 0.0, 0.0]

            [recording]
            interval = 1.0
            variables = ["chaser.composite_body@target.lvlh_curvilinear_position", "chaser.composite_body@target.lvlh_curvilinear_velocity", "chaser.composite_body@target.lvlh_position"]
            """
        )
    )
    return dynbody.load_scenario(path)


def lvlh_of(world):
    s = world.relative_state("target.composite_body", "Earth.inertial")
    h = np.cross(s.position, s.velocity)
    z = -s.position / np.linalg.norm(s.position)
    y = -h / np.linalg.norm(h)
    t = np.array([np.cross(y, z), y, z])
    omega = np.array([0.0, -np.linalg.norm(h) / np.dot(s.position, s.position), 0.0])
    return s, t, omega


def rectilinear(radius, position, velocity):
    theta = position[0] / radius
    rho = radius - position[2]
    r = np.array([rho * np.sin(theta), position[1], radius - rho * np.cos(theta)])
    c, s = np.cos(theta), np.sin(theta)
    turn = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])  # rows: the local axes
    return r, turn.T @ np.asarray(velocity)


def test_curvilinear_initializer_and_recording(tmp_path):
    sim = scenario(tmp_path)
    world = sim.world
    target, t_il, omega = lvlh_of(world)
    radius = np.linalg.norm(target.position)
    r_lvlh, v_lvlh = rectilinear(radius, CHASER["position"], CHASER["velocity"])
    chaser = world.relative_state("chaser.composite_body", "Earth.inertial")
    # The chaser's state relative to the LVLH frame, rebuilt here.
    r = t_il @ (chaser.position - target.position)
    v = t_il @ (chaser.velocity - target.velocity) - np.cross(omega, r)
    np.testing.assert_allclose(r, r_lvlh, rtol=0, atol=1e-8)
    np.testing.assert_allclose(v, v_lvlh, rtol=0, atol=1e-11)
    # 1000 m of arc ahead, 50 m above the reference circle (z′ = −50 m), 20 m cross-track:
    # the chaser is √((R + 50)² + 20²) from the Earth's centre, wherever along the arc.
    assert abs(np.linalg.norm(chaser.position) - np.hypot(radius + 50.0, 20.0)) <= 1e-8
    # The recorded derived state at t = 0 gives the inputs back; the rectilinear one agrees.
    sim.run()
    rec = sim.recording
    got_position = [rec.column(f"chaser.composite_body@target.lvlh_curvilinear_position[{k}]")[0] for k in range(3)]
    got_velocity = [rec.column(f"chaser.composite_body@target.lvlh_curvilinear_velocity[{k}]")[0] for k in range(3)]
    np.testing.assert_allclose(got_position, CHASER["position"], rtol=0, atol=1e-8)
    np.testing.assert_allclose(got_velocity, CHASER["velocity"], rtol=0, atol=1e-11)
    got_rect = [rec.column(f"chaser.composite_body@target.lvlh_position[{k}]")[0] for k in range(3)]
    np.testing.assert_allclose(got_rect, r_lvlh, rtol=0, atol=1e-8)
