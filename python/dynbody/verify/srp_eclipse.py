"""Solar radiation pressure through an eclipse (scenario ``scenarios/vv/srp_eclipse.toml``):
a circular equatorial 7000 km orbit about an Earth at rest, the Sun fixed 1 AU away in the
orbit's plane, a cannonball (A/m = 1e-3 m²/kg, C_R = 1.5), RK4 at 0.1 s, the
non-gravitational acceleration recorded every 0.1 s for one orbit.

The oracle is written here in plain Python (Montenbruck & Gill, *Satellite Orbits*, §3.4):
the pressure ``P = Φ/c (AU/d)²`` (Φ = 1361 W/m²), the conical shadow fraction ν of the Sun's
disc (radius 6.957e8 m) seen past the Earth's (6378137 m), and the circular orbit
``r(t) = R (cos n t, sin n t, 0)``, on which the times where ν = ½ on entering and leaving
the shadow are found by bisection. (The radiation moves the orbit by about 0.1 m in an orbit,
1.5e-5 s of timing.)

Metrics:

- ``sunlit_acceleration_error``: max over the samples in full light of
  ``|a − (−P C_R A/m ŝ)| / |a|`` at the recorded position ≤ 1e-12 (measured 4.9e-16);
- ``shadow_fraction_error``: max over all samples of |ν_engine − ν_oracle| at the recorded
  position, ν_engine = |a| / (P C_R A/m) ≤ 1e-9 (measured 7.8e-16; a cylindrical shadow, or
  the Sun's radius off by 1 %, gives 1e-2 or more);
- ``entry_time_error``, ``exit_time_error``: the engine's crossings of ν = ½ (interpolated
  linearly between the 0.1 s samples) against the oracle's on the circular orbit ≤ 1e-4 s
  (measured 2.2e-6 s and 2.8e-6 s: the penumbra takes 9 s to cross, so ν is nearly linear
  over 0.1 s; the radiation's own 0.1 m displacement of the orbit is 1.5e-5 s at most).
"""

from __future__ import annotations

import math

import numpy as np

from . import CaseResult, Metric, scenario_file

NAME = "srp_eclipse"
DESCRIPTION = (
    "cannonball SRP on a circular LEO through the Earth's conical shadow: the sunlit "
    "acceleration, the shadow fraction, and the penumbra crossing times against M&G geometry"
)

SCENARIO = "srp_eclipse.toml"
AU = 149_597_870_700.0
FLUX = 1361.0
C = 299_792_458.0
SUN_RADIUS = 6.957e8
EARTH_RADIUS = 6378137.0
MU = 3.986004418e14
RADIUS = 7.0e6
AREA_OVER_MASS = 1.0e-3
COEFFICIENT = 1.5
SUN = (AU, 0.0, 0.0)

ACCELERATION_LIMIT = 1e-12
FRACTION_LIMIT = 1e-9
TIME_LIMIT = 1e-4


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def shadow_fraction(point):
    """The fraction of the Sun's disc seen from ``point`` past the Earth at the origin."""
    s = _sub(SUN, point)
    rb = (-point[0], -point[1], -point[2])
    ds, db = _norm(s), _norm(rb)
    a = math.asin(SUN_RADIUS / ds)
    b = math.asin(EARTH_RADIUS / db)
    c = math.acos(max(-1.0, min(1.0, (rb[0] * s[0] + rb[1] * s[1] + rb[2] * s[2]) / (ds * db))))
    if c >= a + b:
        return 1.0
    if c <= b - a:
        return 0.0
    x = (c * c + a * a - b * b) / (2.0 * c)
    y = math.sqrt(max(0.0, a * a - x * x))
    overlap = a * a * math.acos(x / a) + b * b * math.acos((c - x) / b) - c * y
    return 1.0 - overlap / (math.pi * a * a)


def full_acceleration(point):
    """|a| in full light, m/s²."""
    d = _norm(_sub(SUN, point))
    return FLUX / C * (AU / d) ** 2 * COEFFICIENT * AREA_OVER_MASS


def orbit_fraction(t):
    n = math.sqrt(MU / RADIUS**3)
    return shadow_fraction((RADIUS * math.cos(n * t), RADIUS * math.sin(n * t), 0.0))


def crossing(lo, hi, rising):
    """The time in [lo, hi] where ν on the circular orbit crosses ½, by bisection."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        above = orbit_fraction(mid) > 0.5
        if above == rising:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def interpolated_crossing(times, fractions, rising):
    for k in range(len(times) - 1):
        f0, f1 = fractions[k], fractions[k + 1]
        if (f0 < 0.5 <= f1) if rising else (f0 > 0.5 >= f1):
            return times[k] + (0.5 - f0) / (f1 - f0) * (times[k + 1] - times[k])
    return math.nan


def run() -> CaseResult:
    import dynbody

    sim = dynbody.load_scenario(scenario_file(SCENARIO))
    sim.run()
    rec = sim.recording
    times = np.asarray(rec.times)
    r = np.column_stack([rec.column(f"sat.composite_body.position[{k}]") for k in range(3)])
    a = np.column_stack([rec.column(f"sat.composite_body.non_grav_acceleration[{k}]") for k in range(3)])
    worst_sunlit, worst_fraction = 0.0, 0.0
    fractions = []
    for point, acc in zip(r, a):
        p = tuple(float(x) for x in point)
        nu_oracle = shadow_fraction(p)
        full = full_acceleration(p)
        nu_engine = float(np.linalg.norm(acc)) / full
        fractions.append(nu_engine)
        worst_fraction = max(worst_fraction, abs(nu_engine - nu_oracle))
        if nu_oracle == 1.0:
            s = np.subtract(SUN, point)
            expected = -full * s / np.linalg.norm(s)
            worst_sunlit = max(worst_sunlit, float(np.linalg.norm(acc - expected) / np.linalg.norm(expected)))
    period = 2.0 * math.pi * math.sqrt(RADIUS**3 / MU)
    entry_oracle = crossing(0.3 * period, 0.5 * period, rising=False)
    exit_oracle = crossing(0.5 * period, 0.7 * period, rising=True)
    entry = interpolated_crossing(times, fractions, rising=False)
    leave = interpolated_crossing(times, fractions, rising=True)
    metrics = [
        Metric.at_most("sunlit_acceleration_error", worst_sunlit, ACCELERATION_LIMIT),
        Metric.at_most("shadow_fraction_error", worst_fraction, FRACTION_LIMIT),
        Metric.at_most("entry_time_error", abs(entry - entry_oracle), TIME_LIMIT),
        Metric.at_most("exit_time_error", abs(leave - exit_oracle), TIME_LIMIT),
    ]
    return CaseResult(NAME, metrics)
