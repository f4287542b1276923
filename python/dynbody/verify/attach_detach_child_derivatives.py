"""Spec Test DynBody_2 (attach/detach), the "child derivatives" run of JEOD's
SIM_verif_attach_detach (scenario ``scenarios/vv/attach_detach_child_derivatives.toml``,
inputs from ``vv/attach_detach.md``): point derivatives computed for child bodies.

veh1 docks to veh2 at 1 s and the pair to veh3 at 2 s (veh1 → veh2 → veh3); effector
forces and torques switch on and off on each vehicle; the pair leaves veh3 at 15 s (the
schedule's "detach veh1 from veh3"). Its "detach again" at 45 s is a no-op in JEOD (veh1 is
no longer attached to veh3), so veh1 stays veh2's child to the end and the composite masses
stay 1, 3, 3 kg (checked exactly after 45 s).

At the middle of every load window, every child body's core-body derivatives — acceleration
and non-gravitational acceleration (inertial axes) and angular acceleration (its own axes) —
are compared with the rigid-body values at its CoM computed here, independently, from its
root's collected loads, composite mass and inertia and state: a = F/M (empty space, so the
non-gravitational acceleration is the same), ω̇ = I⁻¹(τ − ω × Iω) in the root's body axes,
a_child = a + ω̇ × r + ω × (ω × r) with r the child's CoM relative to the root's composite
CoM (spec eqs. 3.28–3.31). Limit: 1e-12 relative to the root's acceleration scale.
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file
from .attach_detach_simple import FRAME

NAME = "attach_detach_child_derivatives"
DESCRIPTION = "spec Test DynBody_2 (child derivatives): child-body accelerations equal the rigid-body values"
SCENARIO = "attach_detach_child_derivatives.toml"
ALL = ("veh1", "veh2", "veh3")
SAMPLES = (4.0, 8.0, 12.0, 18.0, 22.0, 26.0, 34.0, 38.0, 42.0, 48.0, 52.0, 56.0)


def rigid_body_values(world, child):
    """(acceleration, angular acceleration in the child's core axes) of ``child``'s CoM."""
    root = world.root_body(child)
    comp = world.composite(root)
    s = world.relative_state(f"{root}.composite_body", FRAME)  # T: inertial → root body axes
    loads = world.collected_loads(root)
    t_sb = comp.t_struct_body
    force_body = t_sb @ loads.total_force
    torque_body = t_sb @ loads.total_torque
    omega = s.ang_vel
    alpha = np.linalg.solve(comp.inertia, torque_body - np.cross(omega, comp.inertia @ omega))
    c = world.relative_state(f"{child}.core_body", f"{root}.composite_body")
    r = c.position  # the child's CoM relative to the composite CoM, root body axes
    a_body = force_body / comp.mass + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))
    return s.matrix.T @ a_body, c.matrix @ alpha


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world = sim.world
    metrics: list[Metric] = []
    for t in SAMPLES:
        sim.run_until(t)
        for child in ALL:
            if world.parent_body(child) is None:
                continue
            d = world.frame_derivatives(f"{child}.core_body")
            if d is None:
                metrics.append(Metric(f"{t:g}s_{child}_derivatives_computed", 0.0, 1.0, False))
                continue
            a, alpha = rigid_body_values(world, child)
            scale = max(np.linalg.norm(a), 1e-9)
            ascale = max(np.linalg.norm(alpha), 1e-12)
            metrics.append(
                Metric.at_most(f"{t:g}s_{child}_acceleration", float(np.linalg.norm(d.acceleration - a) / scale), 1e-12)
            )
            metrics.append(
                Metric.at_most(
                    f"{t:g}s_{child}_non_grav_acceleration",
                    float(np.linalg.norm(d.non_gravitational_acceleration - a) / scale),
                    1e-12,
                )
            )
            metrics.append(
                Metric.at_most(
                    f"{t:g}s_{child}_angular_acceleration",
                    float(np.linalg.norm(d.angular_acceleration - alpha) / ascale),
                    1e-12,
                )
            )
    # After 45 s (no event then): veh1 still veh2's child, composite masses 1, 3, 3 kg.
    kept = world.parent_body("veh1") == "veh2" and world.parent_body("veh2") is None
    metrics.append(Metric("after_45s_veh1_still_on_veh2", 1.0 if kept else 0.0, 1.0, kept))
    masses = [world.composite(b).mass for b in ALL]
    metrics.append(
        Metric.at_most(
            "after_45s_composite_masses_1_3_3", max(abs(m - e) for m, e in zip(masses, (1.0, 3.0, 3.0))), 0.0
        )
    )
    sim.run()
    return CaseResult(NAME, metrics)
