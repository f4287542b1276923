"""Orbital elements (dynbody.orbital_elements, state_from_elements, elements_from_state,
Kepler's equation) against an independent oracle: ``dynbody.verify._orbit_oracle``, a plain
Python implementation of Vallado's textbook formulas (4th ed., Algorithms 2, 4, 9 and 10)
and of JEOD's element sets that shares no code with the engine.

Random orbits (seeded numpy RNG, ≥ 200 per family): elliptical, near-circular
(e in 1e-9..1e-6), near-equatorial (i < 1e-6 and π − i < 1e-6), retrograde, hyperbolic
(e in 1.1..5, ν inside the asymptotes). Run with ``-s`` to see the worst errors measured.
"""

import math

import dynbody
import numpy as np
import pytest
from dynbody.verify import _orbit_oracle as oracle

MU = 3.986004418e14  # Earth GM, m^3/s^2 (WGS-84 / EGM96)
R_EARTH = 6378137.0  # WGS-84 equatorial radius, m: the altitudes' reference
EPS = np.finfo(float).eps
N_ORBITS = 200

ELLIPTIC_SETS = [1, 2, 3, 4, 5, 6, 10, 11]
OPEN_SETS = [1, 2, 3, 6, 10]  # 4, 5 and 11 are elliptic only
FAMILIES = ["elliptical", "near_circular", "near_equatorial", "retrograde", "hyperbolic"]
NON_SINGULAR = ["elliptical", "retrograde", "hyperbolic"]


def wrap(angle):
    """An angle difference reduced to (−π, π]."""
    return math.remainder(angle, 2.0 * math.pi)


def orbits(family, n=N_ORBITS):
    """``n`` random orbits of ``family`` as dicts a, e, i, raan, w, nu (m, rad); seeded per
    family. Periapsis radius 6.6e6..2e7 m; a = r_p/(1 − e) (negative for a hyperbola)."""
    rng = np.random.default_rng(20260601 + FAMILIES.index(family))
    out = []
    for _ in range(n):
        rp = rng.uniform(6.6e6, 2.0e7)
        raan, w = rng.uniform(0.0, 2.0 * math.pi, size=2)
        nu = rng.uniform(0.0, 2.0 * math.pi)
        if family == "elliptical":
            e, i = rng.uniform(0.01, 0.9), rng.uniform(0.05, math.pi / 2 - 0.05)
        elif family == "retrograde":
            e, i = rng.uniform(0.01, 0.9), rng.uniform(math.pi / 2 + 0.05, math.pi - 0.05)
        elif family == "near_circular":
            e, i = 10.0 ** rng.uniform(-9.0, -6.0), rng.uniform(0.05, math.pi - 0.05)
        elif family == "near_equatorial":
            e, tilt = rng.uniform(0.01, 0.9), 10.0 ** rng.uniform(-9.0, -6.0)
            i = tilt if rng.uniform() < 0.5 else math.pi - tilt
        else:  # hyperbolic: ν within 90 % of the asymptote angle acos(−1/e)
            e, i = rng.uniform(1.1, 5.0), rng.uniform(0.05, math.pi - 0.05)
            nu = rng.uniform(-0.9, 0.9) * math.acos(-1.0 / e)
        out.append({"a": rp / (1.0 - e), "e": e, "i": i, "raan": raan, "w": w, "nu": nu})
    return out


def set_values(number, o):
    """The inputs of element set ``number`` for orbit ``o``, keyed by the engine's names,
    derived here with the oracle's formulas."""
    a, e, i, raan, w, nu = o["a"], o["e"], o["i"], o["raan"], o["w"], o["nu"]
    p = a * (1.0 - e) * (1.0 + e)
    m = oracle.mean_from_true(nu, e)
    t = m / oracle.mean_motion(MU, a)
    radius = p / (1.0 + e * math.cos(nu))
    rdot = math.sqrt(MU / p) * e * math.sin(nu)
    hp, ha = a * (1.0 - e) - R_EARTH, a * (1.0 + e) - R_EARTH
    angles = {"inclination": i, "raan": raan, "arg_periapsis": w}
    table = {
        1: {"semi_major_axis": a, "eccentricity": e, **angles, "time_since_periapsis": t},
        2: {"semi_major_axis": a, "eccentricity": e, **angles, "mean_anomaly": m},
        3: {"semi_latus_rectum": p, "eccentricity": e, **angles, "true_anomaly": nu},
        4: {**angles, "periapsis_altitude": hp, "apoapsis_altitude": ha, "true_anomaly": nu},
        5: {**angles, "periapsis_altitude": hp, "apoapsis_altitude": ha, "time_since_periapsis": t},
        6: {
            "semi_major_axis": a,
            "inclination": i,
            "raan": raan,
            "arg_latitude": w + nu,
            "radius": radius,
            "radial_velocity": rdot,
        },
        10: {"semi_major_axis": a, "eccentricity": e, **angles, "true_anomaly": nu},
        11: {"apoapsis_altitude": ha, "periapsis_altitude": hp, **angles, "true_anomaly": nu},
    }
    values = table[number]
    fields = dynbody.element_set_fields(number)
    assert sorted(values) == sorted(fields)
    return {k: values[k] for k in fields}


def sets_of(family):
    return OPEN_SETS if family == "hyperbolic" else ELLIPTIC_SETS


def state_error(engine, expected):
    """max(|Δr|/|r|, |Δv|/|v|) of two (position, velocity) pairs."""
    (r1, v1), (r2, v2) = engine, expected
    r2, v2 = np.asarray(r2), np.asarray(v2)
    return max(np.linalg.norm(r1 - r2) / np.linalg.norm(r2), np.linalg.norm(v1 - v2) / np.linalg.norm(v2))


# --- engine state_from_elements vs oracle state_from_set ------------------------------------

# 1e-12 of |r| and |v|: engine and oracle evaluate the same closed forms from the same inputs
# (perifocal components, the R3 R1 R3 rotation, Kepler's equation solved to round-off), each
# result a chain of O(30) roundings of O(1)-conditioned terms, i.e. a few 1e-15. Kepler's
# equation then amplifies the round-off of M (≈ ε·max(|M|, 2π)) by dν/dM = (1 + e cos ν)² /
# |1 − e²|^{3/2} ≤ 44 (e = 0.9 at periapsis; 46 at e = 1.1), and set 1 / 5 add the rounding of
# M = n·t: ≤ 50·2π·ε·few ≈ 1e-13. 1e-12 keeps a factor ≥ 10 over that bound.
STATE_TOLERANCE = 1e-12


@pytest.mark.parametrize("family", FAMILIES)
def test_state_from_elements_matches_the_oracle(family):
    worst = {}
    for o in orbits(family):
        for number in sets_of(family):
            values = set_values(number, o)
            engine = dynbody.state_from_elements(number, values, MU, planet_radius=R_EARTH)
            expected = oracle.state_from_set(number, list(values.values()), MU, R_EARTH)
            error = state_error(engine, expected)
            worst[number] = max(worst.get(number, 0.0), error)
            assert error <= STATE_TOLERANCE, (family, number, o, error)
    print(f"\nstate_from_elements vs oracle, {family}: " + ", ".join(f"set {k} {v:.1e}" for k, v in worst.items()))


# --- engine orbital_elements vs oracle rv_to_coe (non-singular orbits) -----------------------

# a, e to 1e-10 relative: the oracle's a = −μ/(2 E) loses |μ/r| / |E| = 2|a|/r ≤ 2/|1 − e| ≤
# 20 digits-of-ε to the cancellation in the energy E = v²/2 − μ/r (e = 0.9 at periapsis, e =
# 1.1), and e = |e_vec| is ≈ ε/e relative (e ≥ 0.01): ≤ 2e-14, so 1e-10 is loose by design.
ELEMENT_RELATIVE = 1e-10
# Angles to 1e-9 rad: the oracle's acos(c) has an error δc/|sin θ|, with δc ≈ a few ε
# relative for i, ≈ ε/sin i for Ω (the node vector is |h| sin i long, i ≥ 0.05 here) and
# ≈ ε/e for ω and ν (the eccentricity vector, e ≥ 0.01): ≤ 1e-13/|sin θ|. With |sin θ| ≥
# MIN_SIN the bound is ≤ 1e-9 (the engine's atan2 forms are far better conditioned and
# contribute nothing at this level); the rare sample angle closer to 0 or π than that is
# beyond the oracle's acos and is not compared (counted: at most 2 % of a family).
ANGLE_TOLERANCE = 1e-9
MIN_SIN = 1e-4


def oracle_can_resolve(angle):
    return abs(math.sin(angle)) >= MIN_SIN


def check_skipped(skipped, compared):
    assert skipped <= 0.02 * (skipped + compared), (skipped, compared)


def oracle_state(o):
    p = o["a"] * (1.0 - o["e"]) * (1.0 + o["e"])
    return oracle.coe_to_rv(MU, p, o["e"], o["i"], o["raan"], o["w"], o["nu"])


@pytest.mark.parametrize("family", NON_SINGULAR)
def test_orbital_elements_match_the_oracle(family):
    names = ["inclination", "raan", "arg_periapsis", "true_anomaly"]
    oracle_names = ["i", "raan", "arg_periapsis", "true_anomaly"]
    worst = dict.fromkeys(["semi_major_axis", "eccentricity", "semi_latus_rectum", *names], 0.0)
    skipped = compared = 0
    for o in orbits(family):
        r, v = oracle_state(o)
        engine = dynbody.orbital_elements(MU, r, v)
        expected = oracle.rv_to_coe_full(MU, r, v)
        assert not engine["circular"] and not engine["equatorial"]
        assert engine["conic"] == ("hyperbolic" if family == "hyperbolic" else "elliptic")
        for name, key in [("semi_major_axis", "a"), ("eccentricity", "e"), ("semi_latus_rectum", "p")]:
            error = abs(engine[name] - expected[key]) / abs(expected[key])
            worst[name] = max(worst[name], error)
            assert error <= ELEMENT_RELATIVE, (name, o, error)
        for name, key, true in zip(names, oracle_names, ("i", "raan", "w", "nu")):
            if not oracle_can_resolve(o[true]):
                skipped += 1
                continue
            compared += 1
            error = abs(wrap(engine[name] - expected[key]))
            worst[name] = max(worst[name], error)
            assert error <= ANGLE_TOLERANCE, (name, o, error)
        # The reported state quantities are those of the state itself.
        assert np.allclose(engine["angular_momentum"], np.cross(r, v), rtol=1e-15, atol=0.0)
        assert engine["radius"] == pytest.approx(np.linalg.norm(r), rel=1e-15)
    check_skipped(skipped, compared)
    print(
        f"\norbital_elements vs oracle, {family}: "
        + ", ".join(f"{k} {v:.1e}" for k, v in worst.items())
        + f" ({skipped} of {skipped + compared} angles within {MIN_SIN} of 0 or pi in sine not compared)"
    )


def test_singular_combinations_match_the_oracle():
    """Where ω (near-circular) or Ω (near-equatorial) is ill-conditioned, the combinations
    that stay defined agree with the oracle's special angles: the argument of latitude u of
    a near-circular orbit, the longitude of periapsis of a near-equatorial one (Ω + ω
    prograde; Ω − ω retrograde, where the engine measures ω in the direction of motion and
    the oracle about +z). Tolerance ANGLE_TOLERANCE for the same acos conditioning (the
    sample angles within MIN_SIN in sine of 0 and π are left out); e of a near-circular orbit
    to 1e-14 absolute: the eccentricity vector ((v² − μ/r) r − (r·v) v)/μ is a difference of
    terms of size ≈ 1, which both sides round to a few ε (measured ≤ 2e-15)."""
    worst = {"u": 0.0, "e": 0.0, "longitude_of_periapsis": 0.0, "nu": 0.0}
    skipped = compared = 0

    def check(name, found, expected, true, o):
        nonlocal skipped, compared
        if not oracle_can_resolve(true):
            skipped += 1
            return
        compared += 1
        error = abs(wrap(found - expected))
        worst[name] = max(worst[name], error)
        assert error <= ANGLE_TOLERANCE, (name, o, error)

    for o in orbits("near_circular"):
        r, v = oracle_state(o)
        engine = dynbody.orbital_elements(MU, r, v)
        expected = oracle.rv_to_coe_full(MU, r, v)
        assert not engine["circular"]  # e ≥ 1e-9 > the engine's 1e-11 threshold
        check("u", engine["arg_latitude"], expected["arg_latitude"], o["w"] + o["nu"], o)
        worst["e"] = max(worst["e"], abs(engine["eccentricity"] - expected["e"]))
        assert abs(engine["eccentricity"] - expected["e"]) <= 1e-14, o
    for o in orbits("near_equatorial"):
        prograde = o["i"] < math.pi / 2
        r, v = oracle_state(o)
        engine = dynbody.orbital_elements(MU, r, v)
        expected = oracle.rv_to_coe_full(MU, r, v)
        assert not engine["equatorial"]  # |i| ≥ 1e-9 > 1e-11
        if prograde:
            found, true = engine["raan"] + engine["arg_periapsis"], o["raan"] + o["w"]
        else:
            found, true = engine["raan"] - engine["arg_periapsis"], o["raan"] - o["w"]
        check("longitude_of_periapsis", found, expected["longitude_of_periapsis"], true, o)
        check("nu", engine["true_anomaly"], expected["true_anomaly"], o["nu"], o)
    check_skipped(skipped, compared)
    print(
        "\nsingular combinations vs oracle: "
        + ", ".join(f"{k} {v:.1e}" for k, v in worst.items())
        + f" ({skipped} of {skipped + compared} angles not compared)"
    )


# --- round trips elements → state → elements through the engine ------------------------------

# 1e-10 relative (rad for angles, of |r| for lengths and altitudes, of |v| for speeds, of the
# period — 1/n for a hyperbola — for times, of max(1, |M|) for M): a state carries a relative
# round-off of a few ε, and the elements inherit it times their condition number with
# respect to the state, O(1/(1 − e)) ≤ 10 for a, e and the angles of these orbits, O(dM/dν) ≤
# 8 for M and t (e = 0.9 at apoapsis): ≤ 1e-13. Where an element is ill-conditioned its
# well-conditioned combination is compared instead (ω + ν, ω + M, ω + n·t for near-circular
# orbits, whose ω is uncertain by ε/e ≤ 2e-7 rad; Ω ± ω for near-equatorial ones, whose Ω is
# uncertain by ε/i ≤ 2e-7 rad), and e resp. i absolutely (NEAR_ZERO_ABSOLUTE).
ROUND_TRIP = 1e-10
# e of near-circular and i of near-equatorial orbits, absolutely: e from the eccentricity
# vector and i from the angular momentum carry an absolute round-off of a few ε (1e-15) —
# their relative error ε/e is not a property of the conversion.
NEAR_ZERO_ABSOLUTE = 1e-14

ANGLES = {"inclination", "raan", "arg_periapsis", "true_anomaly", "mean_anomaly", "arg_latitude"}


def round_trip_errors(family, number, values, back, o):
    """({quantity: relative error}, {quantity: absolute error}) of a round trip: the relative
    errors divided by their scales (compared with ROUND_TRIP), the absolute ones of e and i
    near 0 (compared with NEAR_ZERO_ABSOLUTE)."""
    a, e = o["a"], o["e"]
    p = a * (1.0 - e) * (1.0 + e)
    radius = p / (1.0 + e * math.cos(o["nu"]))
    speed = math.sqrt(MU * (2.0 / radius - 1.0 / a))
    n = oracle.mean_motion(MU, a)
    near_circular = family == "near_circular"
    near_equatorial = family == "near_equatorial"
    retrograde = o["i"] > math.pi / 2
    errors, absolute = {}, {}
    for key, value in values.items():
        found = back[key]
        if key == "eccentricity" and near_circular:
            absolute[key] = abs(found - value)
        elif key == "inclination" and near_equatorial:
            absolute[key] = abs(wrap(found - value))
        elif key in (
            "raan",
            "arg_periapsis",
            "true_anomaly",
            "mean_anomaly",
            "time_since_periapsis",
            "arg_latitude",
        ) and (near_circular or near_equatorial):
            continue  # compared as combinations below
        elif key == "mean_anomaly" and family == "hyperbolic":
            errors[key] = abs(found - value) / max(1.0, abs(value))  # signed, not an angle mod 2π
        elif key in ANGLES:
            errors[key] = abs(wrap(found - value))
        elif key == "time_since_periapsis":
            if family == "hyperbolic":
                errors[key] = abs(found - value) / max(abs(value), 1.0 / n)
            else:
                errors[key] = abs(wrap((found - value) * n)) / (2.0 * math.pi)
        elif key == "radial_velocity":
            errors[key] = abs(found - value) / speed
        elif key in ("periapsis_altitude", "apoapsis_altitude"):
            errors[key] = abs(found - value) / (R_EARTH + value)
        else:  # semi_major_axis, semi_latus_rectum, radius
            errors[key] = abs(found - value) / abs(value)
    if near_circular or near_equatorial:
        # The in-plane phase: ω + (ν | M | n·t), or u for set 6.
        def phase(d):
            if "arg_latitude" in d:
                return d["arg_latitude"]
            if "true_anomaly" in d:
                return d["arg_periapsis"] + d["true_anomaly"]
            if "mean_anomaly" in d:
                return d["arg_periapsis"] + d["mean_anomaly"]
            return d["arg_periapsis"] + n * d["time_since_periapsis"]

        if near_circular:
            errors["omega + anomaly"] = abs(wrap(phase(back) - phase(values)))
            if "raan" in values:
                errors["raan"] = abs(wrap(back["raan"] - values["raan"]))
        else:
            sign = -1.0 if retrograde else 1.0
            # Prograde: the orientation depends on Ω + ω; retrograde (i ≈ π) on ω − Ω.
            errors["raan ± phase"] = abs(
                wrap((sign * back["raan"] + phase(back)) - (sign * values["raan"] + phase(values)))
            )
            if "true_anomaly" in values:
                errors["true_anomaly"] = abs(wrap(back["true_anomaly"] - values["true_anomaly"]))
            if "mean_anomaly" in values:
                errors["mean_anomaly"] = abs(wrap(back["mean_anomaly"] - values["mean_anomaly"]))
            if "time_since_periapsis" in values:
                errors["time_since_periapsis"] = abs(
                    wrap((back["time_since_periapsis"] - values["time_since_periapsis"]) * n)
                ) / (2 * math.pi)
    return errors, absolute


@pytest.mark.parametrize("family", FAMILIES)
def test_round_trips_through_the_engine(family):
    worst = {}
    for o in orbits(family):
        for number in sets_of(family):
            values = set_values(number, o)
            r, v = dynbody.state_from_elements(number, values, MU, R_EARTH)
            back = dynbody.elements_from_state(number, MU, r, v, R_EARTH)
            assert list(back) == list(values)
            relative, absolute = round_trip_errors(family, number, values, back, o)
            for quantity, error in relative.items():
                key = f"set {number} {quantity}"
                worst[key] = max(worst.get(key, 0.0), error)
                assert error <= ROUND_TRIP, (family, number, quantity, error, o)
            for quantity, error in absolute.items():
                key = f"set {number} {quantity} (absolute)"
                worst[key] = max(worst.get(key, 0.0), error)
                assert error <= NEAR_ZERO_ABSOLUTE, (family, number, quantity, error, o)
    by_quantity = {}
    for key, error in worst.items():
        quantity = key.split(" ", 2)[2]
        by_quantity[quantity] = max(by_quantity.get(quantity, 0.0), error)
    print(
        f"\nround trips, {family} (relative to the documented scales; absolute where marked): "
        + ", ".join(f"{k} {v:.1e}" for k, v in by_quantity.items())
    )


def test_singular_conventions():
    """Exactly circular / equatorial orbits: the flags and the documented conventions
    (ω = 0 and ν = u; Ω = 0 and ω = the longitude of periapsis). 1e-13 rad: a handful of
    roundings of angles below 2π (ε·2π ≈ 1.4e-15 each)."""
    r, v = oracle.coe_to_rv(MU, 7.0e6, 0.0, 1.0, 1.0, 2.0, 0.5)
    e = dynbody.orbital_elements(MU, r, v)
    assert e["circular"] and not e["equatorial"] and e["arg_periapsis"] == 0.0
    assert abs(wrap(e["true_anomaly"] - 2.5)) < 1e-13 and abs(wrap(e["arg_latitude"] - 2.5)) < 1e-13
    r, v = oracle.coe_to_rv(MU, 7.0e6, 0.3, 0.0, 1.0, 2.0, 0.5)
    e = dynbody.orbital_elements(MU, r, v)
    assert e["equatorial"] and not e["circular"] and e["raan"] == 0.0
    assert abs(wrap(e["arg_periapsis"] - 3.0)) < 1e-13
    # and the set functions keep the conventions: set 3 of that state reproduces it.
    back = dynbody.elements_from_state(3, MU, r, v)
    assert back["raan"] == 0.0
    r2, v2 = dynbody.state_from_elements(3, back, MU)
    assert state_error((r2, v2), (r, v)) < 1e-13


# --- Kepler's equation -------------------------------------------------------------------------


def test_kepler_equation_matches_the_oracle():
    """true_from_mean / mean_from_true against the oracle's Newton solutions: 1e-12 rad —
    both solve to round-off (≈ ε·max(|M|, 2π)), amplified by dν/dM ≤ 46 for these e."""
    rng = np.random.default_rng(7)
    for _ in range(N_ORBITS):
        e = rng.uniform(0.0, 0.9)
        m = rng.uniform(0.0, 2.0 * math.pi)
        nu = dynbody.true_from_mean(m, e)
        assert abs(wrap(nu - oracle.true_from_mean(m, e))) < 1e-12
        assert abs(wrap(dynbody.mean_from_true(nu, e) - m)) < 1e-12
        e = rng.uniform(1.1, 5.0)
        nu = rng.uniform(-0.9, 0.9) * math.acos(-1.0 / e)
        m = oracle.mean_from_true(nu, e)
        assert abs(dynbody.mean_from_true(nu, e) - m) < 1e-12 * max(1.0, abs(m))
        assert abs(dynbody.true_from_mean(m, e) - nu) < 1e-12


# --- Vallado Example 2-5 -------------------------------------------------------------------


def test_vallado_example_2_5():
    """Vallado 4th ed. Example 2-5 (RV2COE): r = [6524.834, 6862.875, 6448.296] km,
    v = [4.901327, 5.533756, −1.976341] km/s, μ = 398600.4418 km³/s² → p = 11067.790 km,
    a = 36127.343 km, e = 0.83285, i = 87.870°, Ω = 227.89°, ω = 53.38°, ν = 92.335°.
    Tolerances, the printed digits: one unit in the last printed digit for e and the angles
    (the book truncates some: Ω is 227.898°, printed 227.89°), and 1e-6 relative for p and a,
    which the book carries through about 7 significant figures of intermediate results (p
    comes out 7.5e-7 relative off). Both the engine and the oracle."""
    r = np.array([6524.834, 6862.875, 6448.296]) * 1e3
    v = np.array([4.901327, 5.533756, -1.976341]) * 1e3
    mu = 398600.4418e9
    engine = dynbody.orbital_elements(mu, r, v)
    expected = oracle.rv_to_coe_full(mu, r, v)
    book = [
        ("semi_latus_rectum", "p", 11067.790e3, 1e-6 * 11067.790e3, 1.0),
        ("semi_major_axis", "a", 36127.343e3, 1e-6 * 36127.343e3, 1.0),
        ("eccentricity", "e", 0.83285, 1e-5, 1.0),
        ("inclination", "i", 87.870, 0.001, 180.0 / math.pi),
        ("raan", "raan", 227.89, 0.01, 180.0 / math.pi),
        ("arg_periapsis", "arg_periapsis", 53.38, 0.01, 180.0 / math.pi),
        ("true_anomaly", "true_anomaly", 92.335, 0.001, 180.0 / math.pi),
    ]
    for name, key, printed, tolerance, unit in book:
        assert abs(engine[name] * unit - printed) <= tolerance, (name, engine[name] * unit)
        assert abs(expected[key] * unit - printed) <= tolerance, (key, expected[key] * unit)
    assert engine["conic"] == "elliptic" and not engine["circular"] and not engine["equatorial"]


# --- errors ----------------------------------------------------------------------------------


def test_errors_are_typed():
    values = set_values(2, orbits("elliptical", 1)[0])
    with pytest.raises(dynbody.InvalidValueError, match="must be one of 1, 2, 3, 4, 5, 6, 10, 11 \\(got 7\\)"):
        dynbody.state_from_elements(7, values, MU)
    with pytest.raises(dynbody.InvalidValueError, match="got 300"):
        dynbody.elements_from_state(300, MU, [7e6, 0, 0], [0, 7.5e3, 0])
    with pytest.raises(TypeError, match="element set number"):
        dynbody.state_from_elements(2.0, values, MU)
    missing = {k: x for k, x in values.items() if k != "mean_anomaly"}
    with pytest.raises(dynbody.InvalidValueError) as info:
        dynbody.state_from_elements(2, missing, MU)
    text = str(info.value)
    assert "missing key 'mean_anomaly'" in text
    assert "semi_major_axis, eccentricity, inclination, raan, arg_periapsis, mean_anomaly" in text
    with pytest.raises(dynbody.InvalidValueError, match="unknown key 'true_anomaly'"):
        dynbody.state_from_elements(2, {**values, "true_anomaly": 0.1}, MU)
    with pytest.raises(dynbody.InvalidValueError, match="eccentricity is invalid: must be >= 0"):
        dynbody.state_from_elements(2, {**values, "eccentricity": -0.1}, MU)
    with pytest.raises(dynbody.NonFiniteError, match="raan"):
        dynbody.state_from_elements(2, {**values, "raan": float("nan")}, MU)
    with pytest.raises(TypeError, match="'raan' must be a number"):
        dynbody.state_from_elements(2, {**values, "raan": "1.0"}, MU)
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.orbital_elements(MU, [float("nan"), 0, 0], [0, 7.5e3, 0])
    with pytest.raises(dynbody.InvalidValueError, match="rectilinear"):
        dynbody.orbital_elements(MU, [7e6, 0, 0], [1e3, 0, 0])
    with pytest.raises(dynbody.InvalidValueError, match="gravitational parameter"):
        dynbody.orbital_elements(-1.0, [7e6, 0, 0], [0, 7.5e3, 0])
    with pytest.raises(dynbody.InvalidValueError, match="shape"):
        dynbody.orbital_elements(MU, [7e6, 0], [0, 7.5e3, 0])
    # An open orbit in an elliptic-only set; a hyperbolic ν beyond the asymptotes.
    r, v = oracle.coe_to_rv(MU, 2e7, 2.0, 0.5, 0.0, 0.0, 0.3)
    with pytest.raises(dynbody.InvalidValueError, match="elliptic"):
        dynbody.elements_from_state(4, MU, r, v)
    with pytest.raises(dynbody.InvalidValueError, match="asymptotes"):
        dynbody.state_from_elements(
            3,
            {
                "semi_latus_rectum": 2e7,
                "eccentricity": 2.0,
                "inclination": 0.5,
                "raan": 0.0,
                "arg_periapsis": 0.0,
                "true_anomaly": 2.2,
            },
            MU,
        )
    with pytest.raises(dynbody.InvalidValueError, match="e < 0|>= 0"):
        dynbody.mean_from_true(0.3, -0.5)
