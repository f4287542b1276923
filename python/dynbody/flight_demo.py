"""The main demonstration (``make demo`` / ``dynbody demo``): a tug with a payload docked at
its nose, in empty space, spun up by an off-axis jet and stopped by the opposite burn.

It runs the shipped example ``tumbling_tug`` through the engine, checks the result
against the analytic answer (a torque about a principal axis changes only that rate:
ω_z = −F·d·Δt / I_zz), prints a short report and writes plots to ``demo_output/``.
"""

from __future__ import annotations

import pathlib
import time

import numpy as np

from . import _core
from .examples import example_path


def find_scenario() -> pathlib.Path:
    """The shipped example scenario ``tumbling_tug``."""
    return example_path("tumbling_tug")


def _plots(out: pathlib.Path, times, rates, accel, quaternions) -> list[pathlib.Path]:
    """Writes the plots (PNG, matplotlib's Agg backend); returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    written = []
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for k, label in enumerate("xyz"):
        ax.plot(times, rates[:, k], label=f"ω_{label}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("angular velocity [rad/s]")
    ax.set_title("tug + payload: body rates (composite body axes)")
    ax.axvspan(5, 15, alpha=0.1, color="tab:red", label="+x jet")
    ax.axvspan(40, 50, alpha=0.1, color="tab:blue", label="−x jet")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    path = out / "body_rates.png"
    fig.savefig(path, dpi=120)
    written.append(path)
    plt.close(fig)

    # Yaw of the composite body from its left quaternion (rotation about z only here).
    yaw = -2.0 * np.arctan2(quaternions[:, 3], quaternions[:, 0])
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    axes[0].plot(times, np.degrees(np.unwrap(yaw)))
    axes[0].set_ylabel("yaw [deg]")
    axes[0].set_title("attitude and IMU (non-gravitational acceleration, integration-frame axes)")
    for k, label in enumerate("xyz"):
        axes[1].plot(times, accel[:, k], label=label)
    axes[1].set_ylabel("IMU accel [m/s²]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(loc="best", fontsize=8)
    fig.tight_layout()
    path = out / "attitude_and_imu.png"
    fig.savefig(path, dpi=120)
    written.append(path)
    plt.close(fig)
    return written


def run(output: str | pathlib.Path = "demo_output", plots: bool = True) -> bool:
    """Runs the demo; returns True when every check passes."""
    scenario = find_scenario()
    sim = _core.load_scenario(str(scenario))
    start = time.perf_counter()
    sim.run()
    wall = time.perf_counter() - start
    rec = sim.recording
    times = rec.times
    rates = rec.variable("tug.composite_body.ang_vel")
    quaternions = rec.variable("tug.composite_body.quaternion")
    accel = rec.variable("tug.imu.non_grav_acceleration")
    izz = sim.world.composite("tug").inertia[2, 2]
    expected = -(20.0 * 1.0 * 10.0) / izz  # F·d·Δt / I_zz, rad/s
    mid = int(np.searchsorted(times, 30.0))
    error_mid = abs(rates[mid, 2] - expected)
    error_end = float(np.max(np.abs(rates[-1])))
    steps = round(times[-1] / 0.01)
    print(f"dynbody flight demo — {scenario}")
    print(f"  {steps} RK4 steps of 0.01 s ({times[-1]:.0f} s simulated) in {wall * 1e3:.1f} ms wall time")
    print(f"  composite: mass {sim.world.composite('tug').mass:.1f} kg, I_zz {izz:.3f} kg·m²")
    print(f"  spin after the first burn: ω_z = {rates[mid, 2]:+.12f} rad/s (analytic {expected:+.12f})")
    print(f"  spin after the second burn: |ω| = {error_end:.2e} rad/s")
    ok = error_mid < 1e-12 * abs(expected) and error_end < 1e-12
    if plots:
        for path in _plots(pathlib.Path(output), times, rates, accel, quaternions):
            print(f"  wrote {path}")
    print(f"  checks (ω_z to 1e-12 relative, final spin below 1e-12 rad/s): {'PASS' if ok else 'FAIL'}")
    return ok
