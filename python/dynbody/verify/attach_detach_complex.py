"""Spec Test DynBody_2 (attach/detach), the "complex" run of JEOD's SIM_verif_attach_detach
(scenario ``scenarios/vv/attach_detach_complex.toml``, inputs from ``vv/attach_detach.md``;
veh3 spins at 1 rad/s).

Events: 10 s veh1 docks to veh2; 32.777 s veh1 (already veh2's child) attaches to veh3,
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


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world, step = sim.world, sim.step
    metrics: list[Metric] = []
    events = [
        (10.0, "attach", ("veh1", "veh2"), {"veh1": "veh2", "veh2": None, "veh3": None}, {"veh2": 3.0}),
        (32.777, "attach", ("veh1", "veh3"), {"veh1": "veh2", "veh2": "veh3", "veh3": None}, {"veh3": 6.0}),
        (50.0, "detach", ("veh1", "veh2"), {"veh1": None, "veh2": "veh3", "veh3": None}, {"veh3": 5.0, "veh1": 1.0}),
        (55.0, "attach", ("veh1", "veh2"), {"veh1": "veh2", "veh2": "veh3", "veh3": None}, {"veh3": 6.0}),
        (60.0, "detach", ("veh1", "veh3"), {"veh1": "veh2", "veh2": None, "veh3": None}, {"veh2": 3.0, "veh3": 3.0}),
    ]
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
    sim.run()
    return CaseResult(NAME, metrics)
