"""Spec Test DynBody_2 (attach/detach), the "simple" run of JEOD's SIM_verif_attach_detach
(scenario ``scenarios/vv/attach_detach_simple.toml``, inputs from ``vv/attach_detach.md``).

Three vehicles in empty space. Expected values are derived here:

- 10 s, veh1 docks to veh2 (node12 ↔ node21; the points coincide and veh2's yaw is 0):
  veh1's structure is aligned with veh2's and its CoM sits at (−5, 0, 0) in veh2's
  structure, so the composite has mass 3 kg and its CoM at (5/3, 0, 0); linear momentum
  and the angular momentum about the new composite CoM (both computed here from each
  vehicle's core frame and core mass properties, before and after the event) are conserved.
- 20 s, veh1 undocks: no core state changes; momentum conserved.
- 30 s, veh1's rate set to (0, 1, 0) rad/s on its composite body: every frame of veh1 has it
  (node12's axes are veh1's body axes).
- 35 s, veh1 held where it is (JEOD attaches it kinematically to its own node13, whose
  effect is that veh1 is no longer integrated; here it is held to the inertial frame at its
  current pose): from then on veh1 stands still, veh2 flies on untouched (its velocity
  unchanged, its position moving linearly: no loads act), both composites keep their mass
  properties.
- 40 s, veh1 released and held again to the inertial frame where it is: veh1 stays static,
  veh2 still flies on.
- 50 s, veh1 released, then held by node12 at the inertial origin: node12 is at the origin
  at rest.

Limits: 1e-12 relative for the conservation laws, 1e-12 m, m/s, rad/s for
held and static states (they are set from the frames, not integrated), 1e-11 m for veh2's
integrated free flight (the round-off of ≤ 1,400 steps at ≤ 32 m).
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "attach_detach_simple"
DESCRIPTION = "spec Test DynBody_2 (simple): dock, undock, state override, kinematic holds"
SCENARIO = "attach_detach_simple.toml"
FRAME = "central_point.inertial"
VEHICLES = ("veh1", "veh2")


def momenta(world, bodies, about=None, v_about=None):
    """(linear momentum, angular momentum about ``about`` moving at ``v_about``, CoM, CoM
    velocity) of ``bodies``, summed over their core frames and core mass properties."""
    parts = []
    for b in bodies:
        s = world.relative_state(f"{b}.core_body", FRAME)
        core = world.core(b)
        parts.append((core.mass, s.position, s.velocity, s.matrix.T @ (core.inertia @ s.ang_vel)))
    m = sum(p[0] for p in parts)
    com = sum(p[0] * p[1] for p in parts) / m
    v_com = sum(p[0] * p[2] for p in parts) / m
    about = com if about is None else about
    v_about = v_com if v_about is None else v_about
    linear = sum(p[0] * p[2] for p in parts)
    angular = sum(p[0] * np.cross(p[1] - about, p[2] - v_about) + p[3] for p in parts)
    return linear, angular, com, v_com


def relative_change(after, before):
    return float(np.linalg.norm(np.asarray(after) - np.asarray(before)) / max(np.linalg.norm(before), 1e-300))


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world = sim.world
    step = sim.step
    metrics: list[Metric] = []

    def event_at(t):
        """Runs to just before the events at ``t``; returns a function that applies them."""
        sim.run_until(t - step)
        world.step(step)  # reaches t without applying the events due then
        return lambda: sim.run_until(t)

    # 10 s: docking.
    apply = event_at(10.0)
    p_before, _, _, _ = momenta(world, VEHICLES)
    pre_states = {b: world.relative_state(f"{b}.core_body", FRAME) for b in VEHICLES}
    apply()
    metrics.append(
        Metric(
            "docked_veh1_to_veh2",
            1.0 if world.parent_body("veh1") == "veh2" else 0.0,
            1.0,
            world.parent_body("veh1") == "veh2",
        )
    )
    comp = world.composite("veh2")
    metrics.append(Metric.at_most("composite_mass_error", abs(comp.mass - 3.0), 1e-15))
    metrics.append(
        Metric.at_most(
            "composite_center_of_mass_error", float(np.max(np.abs(comp.center_of_mass - [5.0 / 3.0, 0, 0]))), 1e-12
        )
    )
    p_after, l_after, com_after, v_after = momenta(world, VEHICLES)
    # The pre-docking angular momentum about the post-docking CoM (moving with it).
    parts = [(world.core(b).mass, pre_states[b], world.core(b).inertia) for b in VEHICLES]
    l_before = sum(
        m * np.cross(s.position - com_after, s.velocity - v_after) + s.matrix.T @ (i @ s.ang_vel) for m, s, i in parts
    )
    metrics.append(Metric.at_most("dock_linear_momentum_change", relative_change(p_after, p_before), 1e-12))
    metrics.append(Metric.at_most("dock_angular_momentum_change", relative_change(l_after, l_before), 1e-12))

    # 20 s: undocking.
    apply = event_at(20.0)
    p_before, l_before, _, _ = momenta(world, VEHICLES)
    cores_before = {b: world.relative_state(f"{b}.core_body", FRAME) for b in VEHICLES}
    apply()
    metrics.append(
        Metric("undocked", 1.0 if world.parent_body("veh1") is None else 0.0, 1.0, world.parent_body("veh1") is None)
    )
    p_after, l_after, _, _ = momenta(world, VEHICLES)
    metrics.append(Metric.at_most("undock_linear_momentum_change", relative_change(p_after, p_before), 1e-12))
    metrics.append(Metric.at_most("undock_angular_momentum_change", relative_change(l_after, l_before), 1e-12))
    worst = 0.0
    for b, s in cores_before.items():
        a = world.relative_state(f"{b}.core_body", FRAME)
        for x, y in [(a.position, s.position), (a.velocity, s.velocity), (a.matrix, s.matrix), (a.ang_vel, s.ang_vel)]:
            worst = max(worst, float(np.max(np.abs(x - y))))
    metrics.append(Metric.at_most("undock_core_state_change", worst, 1e-12))

    # 30 s: rate override, propagated to every frame of veh1.
    sim.run_until(30.0)
    worst = max(
        float(np.max(np.abs(world.state(f).ang_vel - [0.0, 1.0, 0.0])))
        for f in ("veh1.composite_body", "veh1.core_body", "veh1.structure", "veh1.node12")
    )
    metrics.append(Metric.at_most("rate_override_in_every_frame", worst, 1e-15))

    # 35–40 s: veh1 held in place, veh2 flies on.
    sim.run_until(35.0)
    v1_frames = ("veh1.composite_body", "veh1.core_body", "veh1.node12")
    held_at = {f: world.relative_state(f, FRAME) for f in v1_frames}
    veh2_35 = world.relative_state("veh2.composite_body", FRAME)
    masses = (world.composite("veh1").mass, world.composite("veh2").mass)

    def veh1_static():
        worst = 0.0
        for f, s in held_at.items():
            a = world.relative_state(f, FRAME)
            worst = max(
                worst,
                float(np.max(np.abs(a.position - s.position))),
                float(np.max(np.abs(a.matrix - s.matrix))),
                float(np.max(np.abs(a.velocity))),
                float(np.max(np.abs(a.ang_vel))),
            )
        return worst

    def veh2_undisturbed(t):
        a = world.relative_state("veh2.composite_body", FRAME)
        return max(
            float(np.max(np.abs(a.velocity - veh2_35.velocity))),
            float(np.max(np.abs(a.position - (veh2_35.position + (t - 35.0) * veh2_35.velocity)))),
        )

    # veh2's position is integrated (RK4, exact for constant velocity): each of the up to
    # 1,400 steps rounds a position of ≤ 32 m (ulp 7.1e-15 m), ≤ 1e-11 m in all.
    sim.run_until(39.0)
    metrics.append(Metric.at_most("veh1_held_in_place", veh1_static(), 1e-12))
    metrics.append(Metric.at_most("veh2_flies_on_undisturbed", veh2_undisturbed(39.0), 1e-11))
    metrics.append(
        Metric.at_most(
            "mass_properties_unchanged",
            max(abs(world.composite("veh1").mass - masses[0]), abs(world.composite("veh2").mass - masses[1])),
            0.0,
        )
    )

    # 40–50 s: veh1 held again where it is; veh2 still flies on.
    sim.run_until(49.0)
    metrics.append(Metric.at_most("veh1_static_while_held_to_inertial", veh1_static(), 1e-12))
    metrics.append(Metric.at_most("veh2_still_undisturbed", veh2_undisturbed(49.0), 1e-11))

    # 50–60 s: node12 held at the origin.
    sim.run()
    node = world.relative_state("veh1.node12", FRAME)
    metrics.append(
        Metric.at_most(
            "node12_at_origin_at_rest",
            max(float(np.max(np.abs(node.position))), float(np.max(np.abs(node.velocity)))),
            1e-12,
        )
    )
    return CaseResult(NAME, metrics)
