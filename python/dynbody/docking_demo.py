"""The main demonstration (``make demo`` / ``dynbody demo``): a visiting vehicle docks to a
station and later undocks (the shipped example ``docking``: ``dynbody examples copy docking``).

It prints a conservation report for each event — the total linear momentum and the angular
momentum about the system's centre of mass just before and just after, summed here over
each vehicle's core frame and core mass properties (independently of the engine's
composite bookkeeping) — and, at undocking, how much each vehicle's core state moved.
It writes plots of the relative approach and of the composite attitude to ``demo_output/``.
"""

from __future__ import annotations

import pathlib
import time

import numpy as np

from . import _core
from .examples import example_path

FRAME = "space.inertial"
VEHICLES = ("station", "visitor")
DOCK, UNDOCK = 695.0, 1500.0


def momenta(world, about=None, v_about=None):
    """(linear momentum kg·m/s, angular momentum kg·m²/s about ``about`` — default the
    system CoM — moving at ``v_about``) of the two vehicles, in the inertial frame."""
    parts = []
    for b in VEHICLES:
        s = world.relative_state(f"{b}.core_body", FRAME)
        core = world.core(b)
        parts.append((core.mass, s.position, s.velocity, s.matrix.T @ (core.inertia @ s.ang_vel)))
    m = sum(p[0] for p in parts)
    com = sum(p[0] * p[1] for p in parts) / m if about is None else about
    vcom = sum(p[0] * p[2] for p in parts) / m if v_about is None else v_about
    linear = sum(p[0] * p[2] for p in parts)
    angular = sum(p[0] * np.cross(p[1] - com, p[2] - vcom) + p[3] for p in parts)
    return linear, angular, com, vcom


def _change(after, before):
    return float(np.linalg.norm(after - before) / max(np.linalg.norm(before), 1e-300))


def _report_event(sim, t, label):
    """Runs to just before ``t``, measures, applies the events at ``t``, measures again."""
    world = sim.world
    sim.run_until(t - sim.step)
    world.step(sim.step)
    p0, _, _, _ = momenta(world)
    cores = {b: world.relative_state(f"{b}.core_body", FRAME) for b in VEHICLES}
    sim.run_until(t)
    p1, l1, com, vcom = momenta(world)
    # Before, about the same (post-event) system CoM: the CoM does not jump (no snap here).
    world_before_l = sum(
        world.core(b).mass * np.cross(s.position - com, s.velocity - vcom)
        + s.matrix.T @ (world.core(b).inertia @ s.ang_vel)
        for b, s in cores.items()
    )
    dp, dl = _change(p1, p0), _change(l1, world_before_l)
    moved = max(
        float(np.max(np.abs(world.relative_state(f"{b}.core_body", FRAME).velocity - s.velocity)))
        for b, s in cores.items()
    )
    print(
        f"  {label} at {t:.0f} s: |p| = {np.linalg.norm(p0):.6e} kg·m/s, |L| = {np.linalg.norm(world_before_l):.6e} kg·m²/s"
    )
    print(f"    change in linear momentum {dp:.1e}, in angular momentum about the system CoM {dl:.1e} (relative)")
    if label == "undocking":
        print(f"    largest change of a core velocity at undocking: {moved:.1e} m/s")
    return dp, dl, moved


def _plots(out: pathlib.Path, times, rel_pos, rel_vel, quaternions, rates) -> list[pathlib.Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    written = []
    distance = np.linalg.norm(rel_pos, axis=1)
    closing = -np.einsum("ij,ij->i", rel_pos, rel_vel) / np.maximum(distance, 1e-9)
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.5), sharex=True)
    axes[0].plot(times, distance)
    axes[0].set_ylabel("port-to-dock distance [m]")
    axes[0].set_yscale("symlog", linthresh=1.0)
    axes[0].set_title("relative approach of the visitor's dock to the station's port")
    axes[1].plot(times, closing)
    axes[1].set_ylabel("closing speed [m/s]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.axvspan(100, 190, alpha=0.12, color="tab:orange", label="braking burn")
        ax.axvline(DOCK, color="tab:green", ls="--", label="docked")
        ax.axvline(UNDOCK, color="tab:red", ls="--", label="undocked")
    axes[1].legend(loc="best", fontsize=8)
    fig.tight_layout()
    path = out / "docking_approach.png"
    fig.savefig(path, dpi=120)
    written.append(path)
    plt.close(fig)

    # Yaw of the station's composite body (rotation about z only here) from its left quaternion.
    yaw = np.degrees(np.unwrap(-2.0 * np.arctan2(quaternions[:, 3], quaternions[:, 0])))
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.0), sharex=True)
    axes[0].plot(times, yaw)
    axes[0].set_ylabel("composite yaw [deg]")
    axes[0].set_title("station (composite body) attitude: the off-centre docking sets it turning")
    axes[1].plot(times, rates[:, 2] * 1e3)
    axes[1].set_ylabel("yaw rate [mrad/s]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.axvline(DOCK, color="tab:green", ls="--")
        ax.axvline(UNDOCK, color="tab:red", ls="--")
    fig.tight_layout()
    path = out / "composite_attitude.png"
    fig.savefig(path, dpi=120)
    written.append(path)
    plt.close(fig)
    return written


def run(output: str | pathlib.Path = "demo_output", plots: bool = True) -> bool:
    """Runs the demo; returns True when every conservation check passes (1e-12 relative)."""
    scenario = _find()
    sim = _core.load_scenario(str(scenario))
    print(f"dynbody docking demo — {scenario}")
    start = time.perf_counter()
    dock = _report_event(sim, DOCK, "docking")
    print(
        f"    composite: {sim.world.composite('station').mass:.0f} kg, yaw rate after docking "
        f"{sim.world.state('station.composite_body').ang_vel[2]:+.6e} rad/s"
    )
    undock = _report_event(sim, UNDOCK, "undocking")
    sim.run()
    wall = time.perf_counter() - start
    rec = sim.recording
    rel = rec.variable("visitor.dock@station.port.position")
    steps = round(rec.times[-1] / sim.step)
    print(f"  {steps} RK4 steps of {sim.step:g} s ({rec.times[-1]:.0f} s simulated) in {wall * 1e3:.0f} ms wall time")
    print(f"  final separation {np.linalg.norm(rel[-1]):.3f} m")
    ok = dock[0] < 1e-12 and dock[1] < 1e-12 and undock[0] < 1e-12 and undock[1] < 1e-12 and undock[2] < 1e-12
    if plots:
        written = _plots(
            pathlib.Path(output),
            rec.times,
            rel,
            rec.variable("visitor.dock@station.port.velocity"),
            rec.variable("station.composite_body.quaternion"),
            rec.variable("station.composite_body.ang_vel"),
        )
        for path in written:
            print(f"  wrote {path}")
    print(
        f"  checks (momentum conserved to 1e-12 at both events, no core velocity change at undocking): {'PASS' if ok else 'FAIL'}"
    )
    return ok


def _find() -> pathlib.Path:
    return example_path("docking")
