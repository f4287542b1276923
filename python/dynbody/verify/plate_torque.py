"""Drag torque of off-centre plates (scenario ``scenarios/vv/plate_torque.toml``): a tumbling
box of four flat drag plates in a 250 km LEO. At every sample (10 s apart, 61 samples) the
collected environmental force and torque of the box (structural frame, the torque about the
composite CoM c) are compared with the plate forces rebuilt here from the recorded state of
the structural frame, and with their moments ``Σ (p_k − c) × F_k``.

The oracle (plain Python and numpy, no engine code): the flow ``v_rel = v − ω_E ẑ' × r``
with the Earth-fixed frame's rate and axes queried from the World at each sample (Earth.pfix),
Vallado's density at the WGS-84 height (``_drag_oracle``), and ``F_k = −½ ρ C_D A_k cos θ_k
|v_rel|² v̂`` for each plate facing the flow (``cos θ_k = n̂_k · v̂ > 0``, v̂ in the structural
axes of the state).

Metrics (worst over the samples, relative to the sample's magnitude):
``force_error`` ≤ 1e-12 and ``torque_error`` ≤ 1e-12 (measured 7.3e-14 each: the heights
above the ellipsoid by two methods differ by ~1e-8 m, 2e-13 of the density's scale height; a torque taken about the structural origin instead of the CoM is 1e-1, a
plate sign error 1 or more); ``plates_seen``: every plate faces the flow at some sample and
turns away at another (the tumble exercises the switching), value = the number of plates
that did both, which must be 4.
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file
from ._drag_oracle import density, height_above_wgs84

NAME = "plate_torque"
DESCRIPTION = (
    "tumbling box of four off-centre drag plates in a 250 km LEO: collected force and torque "
    "about the CoM against the plate forces and (r − c) × F rebuilt from the recorded state"
)

SCENARIO = "plate_torque.toml"
CENTER_OF_MASS = np.array([0.1, -0.05, 0.2])
PLATES = [
    (2.0, (1.0, 0.0, 0.0), 2.2, (1.0, 0.3, 0.0)),
    (2.0, (-1.0, 0.0, 0.0), 2.2, (-1.0, 0.0, -0.4)),
    (1.5, (0.0, 0.6, 0.8), 2.0, (0.0, 0.8, 0.5)),
    (3.0, (0.0, 0.0, -1.0), 2.4, (0.5, -0.5, -1.0)),
]
LIMIT = 1e-12


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    world = sim.world
    faced = [set() for _ in PLATES]
    worst_force = worst_torque = 0.0

    def check():
        nonlocal worst_force, worst_torque
        s = world.relative_state("box.structure", "Earth.inertial")
        pfix = world.relative_state("Earth.pfix", "Earth.inertial")
        t = s.matrix
        omega = pfix.matrix.T @ pfix.ang_vel
        v_rel = s.velocity - np.cross(omega, s.position)
        rho = density(height_above_wgs84(*(pfix.matrix @ s.position)))
        speed = np.linalg.norm(v_rel)
        flow = t @ (v_rel / speed)
        q = 0.5 * rho * speed * speed
        force, torque = np.zeros(3), np.zeros(3)
        for k, (area, normal, cd, cp) in enumerate(PLATES):
            cosine = float(np.dot(normal, flow))
            faced[k].add(cosine > 0)
            if cosine > 0:
                f = -q * cd * area * cosine * flow
                force += f
                torque += np.cross(np.array(cp) - CENTER_OF_MASS, f)
        c = world.collected_loads("box")
        worst_force = max(worst_force, float(np.linalg.norm(c.environmental.force - force) / np.linalg.norm(force)))
        worst_torque = max(
            worst_torque, float(np.linalg.norm(c.environmental.torque - torque) / np.linalg.norm(torque))
        )

    check()
    for k in range(60):
        sim.run_until(10.0 * (k + 1))
        check()
    both = sum(1 for f in faced if f == {True, False})
    metrics = [
        Metric.at_most("force_error", worst_force, LIMIT),
        Metric.at_most("torque_error", worst_torque, LIMIT),
        Metric("plates_seen", float(both), 4.0, both == 4),
    ]
    return CaseResult(NAME, metrics)
