"""An independent implementation of the textbook orbital-element formulas (Vallado,
*Fundamentals of Astrodynamics and Applications*, 4th ed.: Algorithm 2 KepEqtnE, Algorithm 4
KepEqtnH, Algorithm 9 RV2COE, Algorithm 10 COE2RV) and of JEOD's element sets 1–6, 10 and
11, in plain Python floats. It shares no code with the engine: the verification case
``state_init`` and the tests use it as the oracle for the engine's conversions.

Units: m, m/s, rad, s; ``mu`` in m³/s².
"""

from __future__ import annotations

import math

TWO_PI = 2.0 * math.pi


def _rotate(v, raan, inclination, arg_periapsis):
    """R3(−Ω) R1(−i) R3(−ω) v: perifocal to the reference axes."""
    co, so = math.cos(raan), math.sin(raan)
    ci, si = math.cos(inclination), math.sin(inclination)
    cw, sw = math.cos(arg_periapsis), math.sin(arg_periapsis)
    m = [
        [co * cw - so * sw * ci, -co * sw - so * cw * ci, so * si],
        [so * cw + co * sw * ci, -so * sw + co * cw * ci, -co * si],
        [sw * si, cw * si, ci],
    ]
    return [sum(m[r][c] * v[c] for c in range(3)) for r in range(3)]


def coe_to_rv(mu, p, e, inclination, raan, arg_periapsis, true_anomaly):
    """Position and velocity from the semi-latus rectum form (COE2RV)."""
    c, s = math.cos(true_anomaly), math.sin(true_anomaly)
    radius = p / (1.0 + e * c)
    r_pf = [radius * c, radius * s, 0.0]
    k = math.sqrt(mu / p)
    v_pf = [-k * s, k * (e + c), 0.0]
    return _rotate(r_pf, raan, inclination, arg_periapsis), _rotate(v_pf, raan, inclination, arg_periapsis)


def eccentric_from_mean(mean_anomaly, e):
    """Kepler's equation M = E − e sin E by Newton from Vallado's starting value."""
    m = math.remainder(mean_anomaly, TWO_PI)
    big_e = m + e if (m > 0 or m < -math.pi) else m - e
    if e > 0.8:
        big_e = math.pi if m > 0 else -math.pi
    for _ in range(100):
        step = (big_e - e * math.sin(big_e) - m) / (1.0 - e * math.cos(big_e))
        big_e -= step
        if abs(step) < 1e-15:
            break
    return big_e


def hyperbolic_from_mean(mean_anomaly, e):
    """M = e sinh H − H by Newton."""
    h = (
        mean_anomaly / (e - 1.0)
        if abs(mean_anomaly) < 1.0
        else math.copysign(math.log(2.0 * abs(mean_anomaly) / e + 1.8), mean_anomaly)
    )
    for _ in range(200):
        step = (e * math.sinh(h) - h - mean_anomaly) / (e * math.cosh(h) - 1.0)
        h -= step
        if abs(step) < 1e-15 * max(1.0, abs(h)):
            break
    return h


def true_from_mean(mean_anomaly, e):
    """True anomaly from the mean anomaly (elliptic or hyperbolic)."""
    if e < 1.0:
        big_e = eccentric_from_mean(mean_anomaly, e)
        return 2.0 * math.atan2(math.sqrt(1.0 + e) * math.sin(big_e / 2.0), math.sqrt(1.0 - e) * math.cos(big_e / 2.0))
    h = hyperbolic_from_mean(mean_anomaly, e)
    return 2.0 * math.atan(math.sqrt((e + 1.0) / (e - 1.0)) * math.tanh(h / 2.0))


def mean_motion(mu, a):
    return math.sqrt(mu / abs(a) ** 3)


def state_from_set(number, values, mu, planet_radius):
    """(position, velocity) of JEOD element set ``number`` with ``values`` (the set's six
    inputs in its order; angles in rad)."""
    if number == 1:
        a, e, i, raan, w, t = values
        nu = true_from_mean(mean_motion(mu, a) * t, e)
        return coe_to_rv(mu, a * (1.0 - e * e), e, i, raan, w, nu)
    if number == 2:
        a, e, i, raan, w, m = values
        return coe_to_rv(mu, a * (1.0 - e * e), e, i, raan, w, true_from_mean(m, e))
    if number == 3:
        p, e, i, raan, w, nu = values
        return coe_to_rv(mu, p, e, i, raan, w, nu)
    if number in (4, 5):
        i, raan, hp, ha, w, last = values
        rp, ra = planet_radius + hp, planet_radius + ha
        a, e = 0.5 * (rp + ra), (ra - rp) / (ra + rp)
        nu = last if number == 4 else true_from_mean(mean_motion(mu, a) * last, e)
        return coe_to_rv(mu, a * (1.0 - e * e), e, i, raan, w, nu)
    if number == 6:
        a, i, raan, u, r, rdot = values
        v2 = mu * (2.0 / r - 1.0 / a)
        vt = math.sqrt(v2 - rdot * rdot)
        h = r * vt
        p = h * h / mu
        ec, es = p / r - 1.0, rdot * h / mu
        e = math.hypot(ec, es)
        nu = math.atan2(es, ec)
        return coe_to_rv(mu, p, e, i, raan, u - nu, nu)
    if number == 10:
        a, e, i, nu, raan, w = values
        return coe_to_rv(mu, a * (1.0 - e * e), e, i, raan, w, nu)
    if number == 11:
        ha, hp, i, nu, raan, w = values
        rp, ra = planet_radius + hp, planet_radius + ha
        e = (ra - rp) / (ra + rp)
        return coe_to_rv(mu, 2.0 * ra * rp / (ra + rp), e, i, raan, w, nu)
    raise ValueError(f"no element set {number}")


def rv_to_coe(mu, r, v):
    """RV2COE: (a, e, i, Ω, ω, ν) of a non-singular orbit (Vallado Algorithm 9)."""

    def dot(x, y):
        return sum(p * q for p, q in zip(x, y))

    def cross(x, y):
        return [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]

    rn, vn = math.sqrt(dot(r, r)), math.sqrt(dot(v, v))
    h = cross(r, v)
    hn = math.sqrt(dot(h, h))
    n = [-h[1], h[0], 0.0]
    nn = math.sqrt(dot(n, n))
    e_vec = [((vn * vn - mu / rn) * r[k] - dot(r, v) * v[k]) / mu for k in range(3)]
    e = math.sqrt(dot(e_vec, e_vec))
    energy = vn * vn / 2.0 - mu / rn
    a = -mu / (2.0 * energy)
    i = math.acos(h[2] / hn)
    raan = math.acos(max(-1.0, min(1.0, n[0] / nn)))
    if n[1] < 0:
        raan = TWO_PI - raan
    w = math.acos(max(-1.0, min(1.0, dot(n, e_vec) / (nn * e))))
    if e_vec[2] < 0:
        w = TWO_PI - w
    nu = math.acos(max(-1.0, min(1.0, dot(e_vec, r) / (e * rn))))
    if dot(r, v) < 0:
        nu = TWO_PI - nu
    return a, e, i, raan, w, nu


def mean_from_true(true_anomaly, e):
    """Mean anomaly from the true anomaly (Vallado Algorithm 5, ν2Anomaly, then Kepler's
    equation): elliptic M = E − e sin E with tan(E/2) = √((1 − e)/(1 + e)) tan(ν/2), in
    [0, 2π); hyperbolic M = e sinh H − H with tanh(H/2) = √((e − 1)/(e + 1)) tan(ν/2), signed."""
    if e < 1.0:
        big_e = 2.0 * math.atan2(
            math.sqrt(1.0 - e) * math.sin(true_anomaly / 2.0), math.sqrt(1.0 + e) * math.cos(true_anomaly / 2.0)
        )
        return (big_e - e * math.sin(big_e)) % TWO_PI
    h = 2.0 * math.atanh(math.sqrt((e - 1.0) / (e + 1.0)) * math.tan(true_anomaly / 2.0))
    return e * math.sinh(h) - h


def rv_to_coe_full(mu, r, v):
    """RV2COE with the special angles of Vallado's Algorithm 9 (4th ed., p. 113–114), as a
    dict: ``a``, ``e``, ``p``, ``i``, ``raan``, ``arg_periapsis``, ``true_anomaly`` (the
    classical set, by acos with quadrant checks; meaningful only for a non-singular orbit), and
    the angles that stay defined in the singular cases:

    - ``arg_latitude`` u = acos(n̂·r̂) (r_z < 0: 2π − u), from the ascending node to the
      position — defined for a (near-)circular inclined orbit;
    - ``longitude_of_periapsis`` ω̃ = acos(e_x/|e|) (e_y < 0: 2π − ω̃), from the x axis to
      the periapsis — defined for a (near-)equatorial eccentric orbit; measured about +z
      (counterclockwise seen from +z), whatever the direction of motion;
    - ``true_longitude`` λ = acos(r_x/|r|) (r_y < 0: 2π − λ), from the x axis to the
      position, about +z — defined for a (near-)circular equatorial orbit.

    The acos forms lose precision as ε/sin θ near θ = 0 and π (the reason the engine uses
    atan2); callers keep their angles away from those points."""

    def dot(x, y):
        return sum(p * q for p, q in zip(x, y))

    def cross(x, y):
        return [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]

    def angle(c, flip):
        theta = math.acos(max(-1.0, min(1.0, c)))
        return TWO_PI - theta if flip else theta

    a, e, i, raan, w, nu = rv_to_coe(mu, r, v)
    rn = math.sqrt(dot(r, r))
    h = cross(r, v)
    n = [-h[1], h[0], 0.0]
    nn = math.sqrt(dot(n, n))
    vn2 = dot(v, v)
    e_vec = [((vn2 - mu / rn) * r[k] - dot(r, v) * v[k]) / mu for k in range(3)]
    return {
        "a": a,
        "e": e,
        "p": dot(h, h) / mu,
        "i": i,
        "raan": raan,
        "arg_periapsis": w,
        "true_anomaly": nu,
        "arg_latitude": angle(dot(n, r) / (nn * rn), r[2] < 0.0),
        "longitude_of_periapsis": angle(e_vec[0] / e, e_vec[1] < 0.0),
        "true_longitude": angle(r[0] / rn, r[1] < 0.0),
    }
