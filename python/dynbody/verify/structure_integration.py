"""Spec Test DynBody_5 (structure integration): JEOD's SIM_dyncomp_structure (scenario
``scenarios/vv/structure_integration.toml``).

Two identical elongated bodies (principal moments 4000, 40000, 41000 kg·m², body axes turned
from the structure, centre of mass 2.1 m from the structural origin) fly the same 400 km,
51.6° orbit for 8 hours from the same composite-body state, one integrated at its composite
centre of mass (JEOD's DynBody), one at its structural origin (StructureIntegratedDynBody,
spec §3.4.15: a_struct = a_cm − ω̇ × c − ω × (ω × c)). Gravity: EGM2008 degree and order 8
in the rotating Earth frame with its gradient, Sun and Moon point masses (DE421); the
gravity-gradient torque couples attitude and orbit. RK4 at 1 s.

Metrics:

- ``position_difference`` ≤ 1e-3 m: the largest distance between the two composite centres
  of mass over the run (the spec's "on the order of millimeters at most"; JEOD: < 100 µm);
- ``attitude_difference`` ≤ 1e-9 rad: the largest angle between the two composite-body
  attitudes. Both rotational equations are the same (the torque about the CoM); the
  attitudes differ only through the torque's dependence on the (µm-level) position
  difference and round-off, a gravity-gradient torque sensitivity of ~3μ/r⁴·ΔI·δr/I ≈ 1e-16
  rad/s² per µm, so 1e-9 rad over 8 h is a wide bound that still catches a wrong transport
  of the attitude or rate between the structure and the body frame.
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "structure_integration"
DESCRIPTION = (
    "spec Test DynBody_5: composite- vs structure-integrated body, 8 h LEO, EGM2008 8x8 + Sun + Moon, "
    "gravity-gradient torque: positions agree < 1 mm"
)
SCENARIO = "structure_integration.toml"


def rotation_angle_between(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    """Angle (rad) of the rotation between quaternions ``qa`` and ``qb`` (n, 4) [s, x, y, z]:
    2·atan2(|v|, |s|) of conj(qa) ⊗ qb — accurate near zero, where 2·acos(qa·qb) is not
    (acos loses half the digits: 1 ulp of the dot product is already 3e-8 rad)."""
    sa, va = qa[:, 0], qa[:, 1:]
    sb, vb = qb[:, 0], qb[:, 1:]
    s = sa * sb + np.einsum("ni,ni->n", va, vb)
    v = sa[:, None] * vb - sb[:, None] * va - np.cross(va, vb)
    return 2.0 * np.arctan2(np.linalg.norm(v, axis=1), np.abs(s))


def run() -> CaseResult:
    """Runs the scenario and compares the two bodies."""
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    sim.run()
    rec = sim.recording
    a = rec.variable("composite.composite_body.position")
    b = rec.variable("structure.composite_body.position")
    qa = rec.variable("composite.composite_body.quaternion")
    qb = rec.variable("structure.composite_body.quaternion")
    angle = rotation_angle_between(qa, qb)
    return CaseResult(
        NAME,
        [
            Metric.at_most("position_difference", float(np.max(np.linalg.norm(a - b, axis=1))), 1e-3),
            Metric.at_most("attitude_difference", float(np.max(angle)), 1e-9),
        ],
    )
