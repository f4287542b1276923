"""Spec Test DynBody_3 (force/torque), JEOD's SIM_force_torque (scenario
``scenarios/vv/force_torque.toml``, written by ``tools/generate_vv.py`` from the inputs in
``vv/force_torque.md``).

An oblate spheroid (body1) and a sphere (body2), mated port to port into a spherical
composite of mass m_c, in empty space; loads in every category switch on and off on a
schedule; body2 detaches at 7 s and re-attaches at 9 s. Every expected value is derived
here from the schedule (accelerations are piecewise constant, so RK4 is exact up to
round-off): with F_c = m_c·1 m/s², body1's structural axes turned 180° about y from the
inertial axes and body2's turned 180° about y from body1's (so body2's axes are the
inertial ones while attached and unturned):

- z phase: 1, 2, 3 m/s² from t = 1, 2, 3 s (effector, then environmental forces of body2,
  transmitted), still 3 m/s² from 4 to 7 s (body2's non-transmitted forces are dropped):
  v(3) = 3 m/s, z(7) = 38.5 m, v(7) = 15 m/s;
- 7–9 s: body1 coasts at 15 m/s; body2 decelerates at 68.5 m/s² then accelerates back, at
  rest relative to body1 at 9 s; re-attaching must not change body1's core state;
- 9–27 s: body1's non-transmitted force (−3, then +3, +2, +1 m/s² along inertial z)
  brings the composite back: z(19) = 68.5 m, z(27) = 0, v(27) = 0;
- 30–32 s: body2's force F_c along x at its CoM (torque −T_c about the composite CoM)
  and body1's non-transmitted torque +T_c: pure translation, x(32) = 2 m;
- 32–52 s: a 90° yaw (T_90 = I_c·π/200 for 10 s, then −T_90); 52–56 s: −1 m/s² along x;
  56–76 s: a 90° roll; 76–78 s: +1 m/s²: x(52) = 42 m, v(56) = −2 m/s, x(78) = 0.

Metrics: the absolute errors of those values (limit 1e-9: the schedule's accelerations are
piecewise constant, so the integration itself is exact; what is left is round-off and
the attitude integration of the turns), the turn angles (1e-9 rad), the per-category load
sums at 5.5 s and 31 s (1e-9 relative), the composite's final distance from the origin and
speed (1e-9 m, 1e-9 m/s; JEOD reaches 1.7e-12 m).
"""

from __future__ import annotations

import math

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "force_torque"
DESCRIPTION = (
    "spec Test DynBody_3: loads in every category, transmission, detach/re-attach, turns, back at rest at the origin"
)
SCENARIO = "force_torque.toml"
LIMIT = 1e-9


def constants():
    r1, rho1, lam, r2, rho2 = 5.0, 36.8, 41.0 / 23.0, 1.0, 1000.0
    m1 = 4.0 / 3.0 * math.pi * rho1 * lam * r1**3
    m2 = 4.0 / 3.0 * math.pi * rho2 * r2**3
    izz_c = 0.4 * m1 * lam * r1**2 + 0.4 * m2 * r2**2
    mass_c = m1 + m2
    zpos_2 = m1 / mass_c * (r1 + r2)
    return dict(m1=m1, m2=m2, mass_c=mass_c, f_c=mass_c, t_c=zpos_2 * mass_c, izz_c=izz_c)


def angle_between(q1, q2) -> float:
    """Rotation angle (rad) between two attitudes given as left quaternions (sign-free)."""
    d = abs(float(np.dot(q1, q2))) / (np.linalg.norm(q1) * np.linalg.norm(q2))
    return 2.0 * math.acos(min(1.0, d))


def run() -> CaseResult:
    import dynbody

    k = constants()
    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    metrics: list[Metric] = []

    def close(name, value, expected, limit=LIMIT):
        metrics.append(Metric.at_most(name, float(np.max(np.abs(np.asarray(value) - np.asarray(expected)))), limit))

    def loads_close(name, body, category, force, torque):
        sums = sim.world.collected_loads(body).category(category)
        scale = k["f_c"] + k["t_c"]
        err = max(np.max(np.abs(sums.force - force)), np.max(np.abs(sums.torque - torque))) / scale
        metrics.append(Metric.at_most(name, float(err), LIMIT))

    F, T = k["f_c"], k["t_c"]
    # Mid z phase: body2's loads in body2 axes; body1 receives them in its axes (x and z flipped).
    sim.run_until(5.5)
    loads_close("loads_5.5s_body2_effector", "body2", "effector", [0, 0, F], [0, 0, 0])
    loads_close("loads_5.5s_body2_non_transmitted", "body2", "non_transmitted", [0, 0, -2 * F], [0, 0, 0])
    loads_close("loads_5.5s_body1_effector", "body1", "effector", [0, 0, -F], [0, 0, 0])
    loads_close("loads_5.5s_body1_environmental", "body1", "environmental", [0, 0, -2 * F], [0, 0, 0])
    loads_close("loads_5.5s_body1_non_transmitted", "body1", "non_transmitted", [0, 0, 0], [0, 0, 0])
    # Mid x phase: body2's force at its CoM, z_pos2 above the composite CoM (body1 axes).
    sim.run_until(31.0)
    loads_close("loads_31s_body1_environmental", "body1", "environmental", [-F, 0, 0], [0, -T, 0])
    loads_close("loads_31s_body1_non_transmitted", "body1", "non_transmitted", [0, 0, 0], [0, T, 0])
    sim.run()

    rec = sim.recording
    at = {t: i for i, t in enumerate(rec.times)}
    p = rec.variable("body1.composite_body.position")
    v = rec.variable("body1.composite_body.velocity")
    q = rec.variable("body1.composite_body.quaternion")
    w = rec.variable("body1.composite_body.ang_vel")
    v1 = rec.variable("body1.core_body.velocity")
    v2 = rec.variable("body2.core_body.velocity")
    close("z_phase_velocity_3s", v[at[3.0]], [0, 0, 3])
    close("z_phase_position_6s", p[at[6.0]], [0, 0, 2.5 + 3 * 3 + 0.5 * 3 * 9])
    close("body1_velocity_after_detach_7s", v1[at[7.0]], [0, 0, 15])
    close("body2_velocity_8s", v2[at[8.0]], [0, 0, 15 - 68.5])
    close("body1_core_velocity_unchanged_by_reattach_9s", v1[at[9.0]], [0, 0, 15])
    close("composite_after_reattach_9s", np.concatenate([p[at[9.0]], v[at[9.0]]]), [0, 0, 68.5, 0, 0, 15])
    close("composite_position_19s", p[at[19.0]], [0, 0, 68.5])
    close("back_at_origin_27s", np.concatenate([p[at[27.0]], v[at[27.0]]]), [0] * 6)
    close("x_excursion_32s", p[at[32.0]], [2, 0, 0])
    close("yaw_rate_42s", np.linalg.norm(w[at[42.0]]), 0.05 * math.pi)
    metrics.append(
        Metric.at_most("yaw_angle_32_to_52s", abs(angle_between(q[at[32.0]], q[at[52.0]]) - math.pi / 2), LIMIT)
    )
    close("x_excursion_52s", p[at[52.0]], [42, 0, 0])
    close("velocity_56s", v[at[56.0]], [-2, 0, 0])
    metrics.append(
        Metric.at_most("roll_angle_56_to_76s", abs(angle_between(q[at[56.0]], q[at[76.0]]) - math.pi / 2), LIMIT)
    )
    metrics.append(Metric.at_most("final_distance_from_origin", float(np.linalg.norm(p[-1])), LIMIT))
    metrics.append(Metric.at_most("final_speed", float(np.linalg.norm(v[-1])), LIMIT))
    metrics.append(Metric.at_most("final_rate", float(np.linalg.norm(w[-1])), LIMIT))
    return CaseResult(NAME, metrics)
