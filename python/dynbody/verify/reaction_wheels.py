"""Reaction wheels (scenario ``scenarios/vv/reaction_wheels.toml``): a tumbling body with
three wheels (on x, on y, and on the skew axis (0, 0.6, 0.8)), J = 0.05 kg·m² each, torque
commands changing at 20 s and 40 s (one above the 0.1 N·m limit), no external torque, RK4 at
0.01 s for 60 s.

Oracle: with no external torque the total angular momentum of body and wheels in the
inertial frame, ``H_I = T_IBᵀ (I ω + Σ J Ω_k â_k)`` (I the body's given inertia, which
includes the rotors; Ω_k the wheels' speeds relative to the body), is constant; each wheel's
spin momentum ``h = J (Ω + â·ω)`` changes by exactly the time integral of its (clamped)
torque command.

Metrics:

- ``angular_momentum_drift``: max over 1 s samples of ``|H_I(t) − H_I(0)| / |H_I(0)|`` ≤
  1e-11 (measured 1.5e-12: RK4's truncation, 2.0e-11 at 0.02 s and 16 times less per
  halving, down to the round-off floor of ~2e-12 at 0.005 s. Leaving out the wheels'
  reaction on the body gives ~0.3; their gyroscopic term ω × Σ h â, ~1e-3);
- ``wheel_momentum_error``: max over the wheels of |Δh − ∫ τ dt| at the end ≤ 1e-11 N·m·s
  (measured 1.1e-12: 6000 roundings of ~4 N·m·s, ≤ 4.4e-16 each, bound 2.7e-12; the clamp
  applied: the y wheel's 0.5 N·m command acts as 0.1 N·m);
- ``body_rate_change``: the body's rate changed by more than 1e-2 rad/s (the wheels act).
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "reaction_wheels"
DESCRIPTION = (
    "tumbling body with three reaction wheels under changing (and clamped) torque commands: "
    "total angular momentum of body and wheels, wheel momenta against the integrated torques"
)

SCENARIO = "reaction_wheels.toml"
MOMENTS = np.array([10.0, 12.0, 15.0])
J = 0.05
AXES = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0]), "skew": np.array([0.0, 0.6, 0.8])}
# Expected change of h over the run: ∫ τ dt with the commands of the scenario (clamped to 0.1).
EXPECTED_DH = {"x": 0.05 * 40.0 - 0.03 * 20.0, "y": 0.1 * 40.0, "skew": -0.02 * 60.0}
DRIFT_LIMIT = 1e-11
WHEEL_LIMIT = 1e-11
MINIMUM_RATE_CHANGE = 1e-2


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world = sim.world

    def total():
        s = world.relative_state("sc.composite_body", "inertial")
        h = MOMENTS * s.ang_vel
        for name, axis in AXES.items():
            h = h + J * world.wheel_state("sc", name)[1] * axis
        return s.matrix.T @ h, s.ang_vel

    h0, omega0 = total()
    start = {name: world.wheel_state("sc", name)[0] for name in AXES}
    drift = 0.0
    for k in range(60):
        sim.run_until(float(k + 1))
        h, omega = total()
        drift = max(drift, float(np.linalg.norm(h - h0) / np.linalg.norm(h0)))
    wheel_error = max(abs(world.wheel_state("sc", n)[0] - start[n] - EXPECTED_DH[n]) for n in AXES)
    change = float(np.linalg.norm(omega - omega0))
    metrics = [
        Metric.at_most("angular_momentum_drift", drift, DRIFT_LIMIT),
        Metric.at_most("wheel_momentum_error", wheel_error, WHEEL_LIMIT),
        Metric("body_rate_change", change, MINIMUM_RATE_CHANGE, bool(change > MINIMUM_RATE_CHANGE)),
    ]
    return CaseResult(NAME, metrics)
