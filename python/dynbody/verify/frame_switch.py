"""Spec Test DynBody_4 (frame switch): JEOD's SIM_frame_switch, a 100 s stretch of an
Apollo 8-like translunar coast near the Moon's sphere of influence (scenario
``scenarios/vv/frame_switch.toml``).

Two identical vehicles start from the same state relative to the Earth–Moon barycentre and
are integrated in Earth.inertial under Sun, Earth and Moon point masses (DE421), RK4 at
0.5 s; ``switches`` moves its integration frame to Moon.inertial when it comes within
66,100 km of the Moon. The initial state is the spec's state at the switch moved back 45.5 s
along its velocity, and the epoch (1968-12-23T19:38:32.2179 TDB) is chosen so that the
crossing falls between 45.0 and 45.5 s, where JEOD's switch happens.

The switch keeps the state relative to the common parent of the two frames, the
barycentre (spec §3.4.4). Metrics:

- ``switch_time``: |t_switch − 45.5 s| = 0 (JEOD: 45.5 s);
- ``position_difference_at_switch`` ≤ 1e-6 m and ``velocity_difference_at_switch`` ≤ 1e-11
  m/s between the two vehicles' barycentric states right after the switch: "numerical
  precision" — the state is carried through two relative states of ~3.3e8 m vectors, whose
  spacing is 6e-8 m (velocity ~1e3 m/s: 1.1e-13 m/s), so a few tens of ulps at most (JEOD:
  exact position, 5.7e-14 m/s);
- ``position_difference_at_end`` ≤ 1e-4 m (the issue's limit; JEOD: 1.1e-5 m) and
  ``velocity_difference_at_end`` ≤ 1e-6 m/s (JEOD: 2.4e-7 m/s) at 100 s: the two runs now
  integrate different equations (differences of planet accelerations taken in different
  frames), so they part by truncation and by the gap between DE421's Earth–Moon motion and
  the point-mass pull the frames' origins are given;
- ``velocity_change_vs_jeod``: the change of the barycentric velocity from the switch to the
  end against JEOD's published numbers (spec Test DynBody_4: 0.934601239 → 0.934431436,
  −0.199088249 → −0.199064620, −0.297865412 → −0.297866911 km/s), ≤ 3e-6 m/s: JEOD prints
  1e-9 km/s, so each difference carries ±1e-6 m/s of rounding per component; the vehicles
  here fly 3–8 m from JEOD's (the back-propagated start ignores gravity) and the epoch may
  differ by seconds, which moves the 54.5 s velocity change by < 1e-8 m/s. This checks the
  physics (the Sun–Earth–Moon accelerations over the last 54.5 s) against JEOD's own run.
"""

from __future__ import annotations

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "frame_switch"
DESCRIPTION = (
    "spec Test DynBody_4: Earth- to Moon-centred integration frame switch 66,100 km from the Moon; "
    "switched and unswitched runs agree relative to the Earth-Moon barycentre"
)
SCENARIO = "frame_switch.toml"
SWITCH_TIME = 45.5
JEOD_VELOCITY_AT_SWITCH = np.array([0.934601239, -0.199088249, -0.297865412]) * 1e3  # m/s
JEOD_VELOCITY_AT_END = np.array([0.934431436, -0.199064620, -0.297866911]) * 1e3  # m/s


def run() -> CaseResult:
    """Runs the scenario and compares the two vehicles."""
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    sim.run()
    rec = sim.recording
    times = np.asarray(rec.times)
    fired = sim.frame_switches[0].fired_at
    switch_time = float("inf") if fired is None else float(fired)
    reference = "EMBary.inertial"
    r_stays = rec.variable(f"stays.composite_body@{reference}.position")
    v_stays = rec.variable(f"stays.composite_body@{reference}.velocity")
    r_switches = rec.variable(f"switches.composite_body@{reference}.position")
    v_switches = rec.variable(f"switches.composite_body@{reference}.velocity")
    k = int(np.argmin(np.abs(times - SWITCH_TIME)))
    dr = np.linalg.norm(r_stays - r_switches, axis=1)
    dv = np.linalg.norm(v_stays - v_switches, axis=1)
    change = v_switches[-1] - v_switches[k]
    jeod_change = JEOD_VELOCITY_AT_END - JEOD_VELOCITY_AT_SWITCH
    return CaseResult(
        NAME,
        [
            Metric.at_most("switch_time", abs(switch_time - SWITCH_TIME), 0.0),
            Metric.at_most("position_difference_at_switch", dr[k], 1e-6),
            Metric.at_most("velocity_difference_at_switch", dv[k], 1e-11),
            Metric.at_most("position_difference_at_end", dr[-1], 1e-4),
            Metric.at_most("velocity_difference_at_end", dv[-1], 1e-6),
            Metric.at_most("velocity_change_vs_jeod", float(np.max(np.abs(change - jeod_change))), 3e-6),
        ],
    )
