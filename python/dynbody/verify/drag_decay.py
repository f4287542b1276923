"""Drag decay: a day of a 300 km LEO with cannonball drag in Vallado's exponential atmosphere
co-rotating with the Earth (scenario ``scenarios/vv/drag_decay.toml``), against an
independent integration of the same physics (:mod:`._drag_oracle`: plain Python, classical
RK4 at 10 s and 5 s, Richardson-extrapolated to zero step).

The scenario: 100 kg, A = 1 m², C_D = 2.2 (C_D A/m = 0.022 m²/kg), a = 6678.137 km,
e = 0.001, i = 51.6°, point-mass gravity μ = 3.986004418e14 m³/s², the Earth rotating about
the ICRF z axis (``rotation_angle_only``, so the oracle's ω ẑ × r is exact), the engine's
RKF7(8) at 30 s. The semi-major axis falls by about 2.0 km.

Metrics:

- ``semi_major_axis_decay_error``: |Δa_engine − Δa_oracle| / |Δa_oracle| ≤ 1e-6. Measured
  5e-8 (the extrapolated oracle's own error is of that order: its 5 s and 10 s runs differ
  by 3.7e-6 relative, and RK4's error falls 16-fold per halving). A density off by one
  table row or a missing co-rotation (≈ 7 % less relative speed² at 51.6°) is 1e-2 or more.
- ``final_position_difference``: ≤ 0.1 m after the day (measured 1.1e-2 m; the oracle's
  5 s run alone is 4e-2 m off; a drag coefficient off by 1e-6 relative moves it by 0.5 m).
- ``semi_major_axis_decay``: the decay itself must exceed 1 km (the drag acts at all).
"""

from __future__ import annotations

import math

import numpy as np

from . import CaseResult, Metric, scenario_file
from ._drag_oracle import propagate, semi_major_axis

NAME = "drag_decay"
DESCRIPTION = (
    "300 km LEO for a day with cannonball drag in the co-rotating exponential atmosphere: "
    "semi-major-axis decay and final position against an independent RK4 integration"
)

SCENARIO = "drag_decay.toml"
MU = 3.986004418e14
BALLISTIC = 2.2 * 1.0 / 100.0
DURATION = 86400.0
DECAY_LIMIT = 1e-6
POSITION_LIMIT = 0.1
MINIMUM_DECAY = 1000.0


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world = sim.world
    start = world.relative_state("sat.composite_body", "Earth.inertial")
    omega = float(world.relative_state("Earth.pfix", "Earth.inertial").ang_vel[2])
    sim.run()
    end = world.relative_state("sat.composite_body", "Earth.inertial")

    initial = tuple(start.position.tolist()) + tuple(start.velocity.tolist())
    coarse = np.array(propagate(initial, MU, BALLISTIC, omega, DURATION, 10.0))
    fine = np.array(propagate(initial, MU, BALLISTIC, omega, DURATION, 5.0))
    oracle = fine + (fine - coarse) / 15.0  # Richardson: RK4's error ∝ h⁴
    a0 = semi_major_axis(initial, MU)
    decay_oracle = semi_major_axis(tuple(oracle), MU) - a0
    engine = tuple(end.position.tolist()) + tuple(end.velocity.tolist())
    decay_engine = semi_major_axis(engine, MU) - a0
    metrics = [
        Metric.at_most(
            "semi_major_axis_decay_error", abs(decay_engine - decay_oracle) / abs(decay_oracle), DECAY_LIMIT
        ),
        Metric.at_most("final_position_difference", float(np.linalg.norm(end.position - oracle[:3])), POSITION_LIMIT),
        Metric(
            "semi_major_axis_decay",
            -decay_engine,
            MINIMUM_DECAY,
            bool(math.isfinite(decay_engine) and -decay_engine > MINIMUM_DECAY),
        ),
    ]
    return CaseResult(NAME, metrics)
