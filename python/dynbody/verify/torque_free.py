"""Torque-free rigid body: conservation of the inertial angular momentum and of the
rotational energy (scenario ``scenarios/vv/torque_free.toml``).

A body with principal moments I = diag(100, 200, 300) kg·m², ω₀ = [0.1, 0.02, −0.05] rad/s
in body axes, no load and no gravity, integrated by RK4 with a 0.01 s step for 10⁴ s
(10⁶ steps; |ω| stays within 0.102–0.114 rad/s: about 170 turns); rate and attitude recorded every 10 s
(1001 samples). With no torque, Euler's equations keep

- the angular momentum in the inertial frame, L_I = Tᵀ I ω, where T = T_inertial_body is
  the transformation matrix of the recorded left quaternion (its Hamilton rotation matrix,
  computed here from the four numbers, independently of the engine);
- the rotational energy E = ½ ωᵀ I ω.

Metrics (each the worst over the samples):

- ``angular_momentum_drift``: max ‖L_I(t) − L_I(0)‖ / ‖L_I(0)‖ ≤ 1e-10;
- ``energy_drift``: max |E(t) − E(0)| / E(0) ≤ 1e-10;
- ``quaternion_norm_error``: max |‖q(t)‖ − 1| ≤ 1e-12 (the engine renormalizes after each
  step; a few ulps are expected).

Measured on this scenario (engine at d84a94a): angular momentum 2.0e-13 (1.1e-12 before
that commit's integrator rework), energy 1.3e-13, quaternion norm 2.2e-16. RKF7(8) gives
2.7e-13 and 1.9e-13, so RK4 is at the round-off floor here (≈ 1e-16 per step over 10⁶
steps); the 1e-10 limits leave a margin of about 500. They catch a wrong equation of
motion or attitude convention (the recorded attitude transposed — the conjugate
quaternion — gives a momentum drift of 2.0) and a method below fourth order
(second-order methods: 5e-7 and 1.2e-8; Euler: 0.09 and 0.16).
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "torque_free"
DESCRIPTION = (
    "torque-free body, I = diag(100, 200, 300), RK4 0.01 s for 1e4 s: inertial angular momentum, "
    "rotational energy, quaternion norm"
)

SCENARIO = "torque_free.toml"
BODY_FRAME = "rigid.composite_body"
PRINCIPAL_MOMENTS = (100.0, 200.0, 300.0)

MOMENTUM_LIMIT = 1e-10
ENERGY_LIMIT = 1e-10
QUATERNION_NORM_LIMIT = 1e-12


def transformation_matrices(q: np.ndarray) -> np.ndarray:
    """T_parent_this of left quaternions ``q`` (n, 4) [s, x, y, z]: their Hamilton rotation
    matrices, shape (n, 3, 3) (``v_this = T @ v_parent``)."""
    s, x, y, z = (q[:, k] for k in range(4))
    t = np.empty((len(q), 3, 3))
    t[:, 0, 0] = 1 - 2 * (y * y + z * z)
    t[:, 0, 1] = 2 * (x * y - s * z)
    t[:, 0, 2] = 2 * (x * z + s * y)
    t[:, 1, 0] = 2 * (x * y + s * z)
    t[:, 1, 1] = 1 - 2 * (x * x + z * z)
    t[:, 1, 2] = 2 * (y * z - s * x)
    t[:, 2, 0] = 2 * (x * z - s * y)
    t[:, 2, 1] = 2 * (y * z + s * x)
    t[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return t


def metrics_of(omega: np.ndarray, q: np.ndarray, moments=PRINCIPAL_MOMENTS) -> dict[str, float]:
    """The three invariant errors of recorded rates ``omega`` (n, 3, body axes) and left
    quaternions ``q`` (n, 4) of a body with principal ``moments`` (body axes)."""
    inertia = np.diag(moments)
    body_momentum = omega @ inertia  # I symmetric: rows are (I ω)ᵀ
    momentum = np.einsum("nji,nj->ni", transformation_matrices(q), body_momentum)  # Tᵀ I ω
    energy = 0.5 * np.einsum("ni,ni->n", omega, body_momentum)
    return {
        "angular_momentum_drift": float(
            np.max(np.linalg.norm(momentum - momentum[0], axis=1)) / np.linalg.norm(momentum[0])
        ),
        "energy_drift": float(np.max(np.abs(energy - energy[0])) / energy[0]),
        "quaternion_norm_error": float(np.max(np.abs(np.linalg.norm(q, axis=1) - 1.0))),
    }


def run() -> CaseResult:
    """Runs the scenario and checks the invariants."""
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    sim.run()
    rec = sim.recording
    found = metrics_of(rec.variable(f"{BODY_FRAME}.ang_vel"), rec.variable(f"{BODY_FRAME}.quaternion"))
    limits = {
        "angular_momentum_drift": MOMENTUM_LIMIT,
        "energy_drift": ENERGY_LIMIT,
        "quaternion_norm_error": QUATERNION_NORM_LIMIT,
    }
    return CaseResult(NAME, [Metric.at_most(name, found[name], limits[name]) for name in limits])
