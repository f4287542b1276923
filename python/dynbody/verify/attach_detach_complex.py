"""Spec Test DynBody_2 (attach/detach), the "complex" run of JEOD's SIM_verif_attach_detach
(scenario ``scenarios/vv/attach_detach_complex.toml``, inputs from ``vv/attach_detach.md``;
veh3 spins at 1 rad/s).

Events: 10 s veh1 docks to veh2; 32.777 s veh1 (already veh2's child) attaches to veh3 —
applied, as JEOD applies timed actions, at the first step boundary at or after that time
(32.78 s; the scenario uses ``conventions = "jeod"``, i.e. ``event_timing = "step_grid"``) —
so its root veh2 attaches and the tree becomes veh1 → veh2 → veh3; 50 s veh1 detaches from
veh2; 55 s veh1 docks to veh2 again; 60 s veh1 detaches "specifically from veh3", i.e. the
branch under veh3 that carries it (veh2, with veh1) detaches.

At every event, checked here from each vehicle's core frame and core mass properties: the
connectivity, the composite masses, the total linear momentum of the three vehicles, and
the angular momentum of the joining (or separating) trees about their composite CoM — for
an attachment, the pre-attachment angular momentum taken about the post-attachment CoM
moving with it (spec eqs. 3.3–3.6) — to 1e-12 relative; at a detachment, no core state
changes (1e-12).
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file
from .attach_detach_simple import FRAME, relative_change

NAME = "attach_detach_complex"
DESCRIPTION = "spec Test DynBody_2 (complex): chained attachment through the root, re-docking, detaching a branch"
SCENARIO = "attach_detach_complex.toml"
ALL = ("veh1", "veh2", "veh3")


def states(world, bodies):
    return {b: world.relative_state(f"{b}.core_body", FRAME) for b in bodies}


def momenta(world, st, bodies, about, v_about):
    linear = sum(world.core(b).mass * st[b].velocity for b in bodies)
    angular = sum(
        world.core(b).mass * np.cross(st[b].position - about, st[b].velocity - v_about)
        + st[b].matrix.T @ (world.core(b).inertia @ st[b].ang_vel)
        for b in bodies
    )
    return linear, angular


def com(world, st, bodies):
    m = sum(world.core(b).mass for b in bodies)
    return sum(world.core(b).mass * st[b].position for b in bodies) / m, sum(
        world.core(b).mass * st[b].velocity for b in bodies
    ) / m


def tree(world, body):
    root = world.root_body(body)
    return tuple(b for b in ALL if world.root_body(b) == root)


def axis_rotation(axis, angle):
    """The transformation matrix of a frame turned by ``angle`` (rad) about ``axis`` (a unit
    vector in its own axes): ``cos·I + (1 − cos)·n nᵀ − sin·[n×]``."""
    n = np.asarray(axis, dtype=float)
    cross = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    return np.cos(angle) * np.eye(3) + (1.0 - np.cos(angle)) * np.outer(n, n) - np.sin(angle) * cross


def attitude_angle(a, b):
    """The angle (rad) between two transformation matrices, from the skew part of
    ``a·bᵀ`` (well conditioned for small angles)."""
    d = a @ b.T
    return float(np.linalg.norm([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]]) / 2.0)


def free_flight(world, start, t0, t, bodies, label):
    """Metrics of torque- and force-free bodies with spherical inertia (so ω stays constant)
    against the exact motion from their states ``start`` at ``t0``: position r₀ + v₀(t − t₀)
    (m), attitude turned by |ω|(t − t₀) about ω (rad), ω unchanged (rad/s). Limits: 1e-11 m
    (the round-off of ≤ 2,000 RK4 steps at ≤ 50 m, ulp 7.1e-15 m each), 1e-13 rad and
    1e-13 rad/s (the Lie-group RK4 turns a constant rate exactly; what remains is the
    round-off of the quaternion products, ~1e-16 rad per step; classical RK4 on the
    quaternion components lags by 5.2e-12 rad/s at 1 rad/s, h = 0.01 s, and fails)."""
    metrics = []
    for b in bodies:
        s0, s = start[b], world.relative_state(f"{b}.composite_body", FRAME)
        w = s0.ang_vel
        rate = float(np.linalg.norm(w))
        turn = axis_rotation(w / rate, rate * (t - t0)) if rate > 0.0 else np.eye(3)
        position = float(np.max(np.abs(s.position - (s0.position + (t - t0) * s0.velocity))))
        metrics.append(Metric.at_most(f"{label}_{b}_free_flight_position", position, 1e-11))
        metrics.append(
            Metric.at_most(f"{label}_{b}_free_flight_attitude", attitude_angle(s.matrix, turn @ s0.matrix), 1e-13)
        )
        metrics.append(Metric.at_most(f"{label}_{b}_free_flight_rate", float(np.max(np.abs(s.ang_vel - w))), 1e-13))
    return metrics


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world, step = sim.world, sim.step
    metrics: list[Metric] = []
    events = [
        (10.0, "attach", ("veh1", "veh2"), {"veh1": "veh2", "veh2": None, "veh3": None}, {"veh2": 3.0}),
        (32.78, "attach", ("veh1", "veh3"), {"veh1": "veh2", "veh2": "veh3", "veh3": None}, {"veh3": 6.0}),
        (50.0, "detach", ("veh1", "veh2"), {"veh1": None, "veh2": "veh3", "veh3": None}, {"veh3": 5.0, "veh1": 1.0}),
        (55.0, "attach", ("veh1", "veh2"), {"veh1": "veh2", "veh2": "veh3", "veh3": None}, {"veh3": 6.0}),
        (60.0, "detach", ("veh1", "veh3"), {"veh1": "veh2", "veh2": None, "veh3": None}, {"veh2": 3.0, "veh3": 3.0}),
    ]
    # 0–9 s: every vehicle flies free (veh2 turns at 0.2 rad/s, veh3 at 1 rad/s).
    start = {b: world.relative_state(f"{b}.composite_body", FRAME) for b in ALL}
    sim.run_until(9.0)
    metrics += free_flight(world, start, 0.0, 9.0, ALL, "0_9s")
    for t, kind, (child, other), parents, masses in events:
        sim.run_until(t - step)
        world.step(step)
        involved = tuple(sorted(set(tree(world, child)) | set(tree(world, other))))
        before = states(world, ALL)
        p_all_before = sum(world.core(b).mass * before[b].velocity for b in ALL)
        sim.run_until(t)
        after = states(world, ALL)
        label = f"{t:g}s_{kind}_{child}_{other}"
        ok = all(world.parent_body(b) == parents[b] for b in ALL)
        metrics.append(Metric(f"{label}_connectivity", 1.0 if ok else 0.0, 1.0, ok))
        mass_error = max(abs(world.composite(b).mass - m) for b, m in masses.items())
        metrics.append(Metric.at_most(f"{label}_composite_mass_error", mass_error, 1e-15))
        p_all_after = sum(world.core(b).mass * after[b].velocity for b in ALL)
        metrics.append(
            Metric.at_most(f"{label}_linear_momentum_change", relative_change(p_all_after, p_all_before), 1e-12)
        )
        if kind == "attach":
            about, v_about = com(world, after, involved)
            _, l_before = momenta(world, before, involved, about, v_about)
            _, l_after = momenta(world, after, involved, about, v_about)
            metrics.append(
                Metric.at_most(f"{label}_angular_momentum_change", relative_change(l_after, l_before), 1e-12)
            )
        else:
            moved = max(
                max(
                    float(np.max(np.abs(after[b].position - before[b].position))),
                    float(np.max(np.abs(after[b].velocity - before[b].velocity))),
                    float(np.max(np.abs(after[b].ang_vel - before[b].ang_vel))),
                )
                for b in ALL
            )
            metrics.append(Metric.at_most(f"{label}_core_state_change", moved, 1e-12))
    # 60–65 s: veh3 flies free again at its rate after the last detachment.
    start = {"veh3": world.relative_state("veh3.composite_body", FRAME)}
    sim.run()
    metrics += free_flight(world, start, 60.0, 65.0, ("veh3",), "60_65s")
    return CaseResult(NAME, metrics)
