"""Earth and Moon orientation against IAU SOFA (pyerfa), with the real IERS EOP file.

The EOP values are read and interpolated here independently of the engine: the Bulletin A
columns of ``finals2000A.all`` (ReadMe.finals2000A: MJD 8–15, x_p 19–27″, y_p 38–46″,
UT1−UTC 59–68 s, LOD 80–86 ms, dX 98–106 mas, dY 117–125 mas), interpolated linearly in MJD
(UTC), UT1 − UTC through the continuous UT1 − TAI with TAI − UTC from ``erfa.dat``; UTC from
TT with ``erfa.tttai``/``erfa.taiutc``. Those inputs go to ERFA:

    T = c2tcio(c2ixys(X + dX, Y + dY, s), era00(UT1), pom00(x_p, y_p, sp00(TT)))

with (X, Y, s) = ``xys06a(TT)`` — the building blocks of ``erfa.c2t06a``, which itself has no
dX, dY (the engine applies them, as the IERS Conventions 2010 §5.5.4 prescribe). UT1 is
passed as the two-part date (tt1, tt2 + (UT1 − TT)/86400), as the engine forms it.

Tolerance 1e-12 (elements of T, dimensionless = rad). The engine evaluates the same SOFA
algorithms (sofars is a line-by-line port of SOFA) on the same inputs; what separates the two
is floating-point rounding: the ERA's day count ~1e4 days rounds to ~1e-15 rad, the
IAU 2000A nutation series (1,300+ terms) sums to a few 1e-16 rad, and the EOP inputs,
interpolated here and there in a different order, agree to ~1e-17 rad (polar motion) and
~1e-16 s (UT1, i.e. 1e-20 rad). The measured difference is 1.1e-16; 1e-12 rad is 6 µm at the
Earth's surface, far below the model's own accuracy (0.1 mas = 5e-10 rad), so it only
accepts rounding. Angles (ERA, GMST) are compared to 1e-14 rad: a few ulps of a 6 rad angle.
"""

import math

import dynbody
import erfa  # the independent reference (pyerfa, requirements-dev.txt)
import numpy as np
import pytest
from dynbody import EphemerisError

MATRIX_TOLERANCE = 1e-12  # see the module docstring
ANGLE_TOLERANCE = 1e-14  # rad
ARCSEC = math.pi / (180 * 3600)
MJD0 = 2400000.5
TT_MINUS_TAI = 32.184


@pytest.fixture(scope="module")
def table(finals):
    return dynbody.EopTable(finals)


def tai_minus_utc(mjd_utc):
    """TAI − UTC (s) at 0h UTC of the day of ``mjd_utc`` (ERFA's leap-second table)."""
    year, month, day, _ = erfa.jd2cal(MJD0, math.floor(mjd_utc))
    return float(erfa.dat(year, month, day, 0.0))


def read_finals(path):
    """The Bulletin A rows of a finals2000A file until the first without polar motion or
    UT1 − UTC: (mjd, x_p rad, y_p rad, UT1 − TAI s, LOD s | None, dX rad | None, dY rad | None)."""
    rows = []
    for line in path.read_text(encoding="ascii").splitlines():
        if not line.strip():
            continue

        def field(first, last):
            text = line[first - 1 : last].strip()
            return float(text) if text else None

        mjd, x, y, dut1 = field(8, 15), field(19, 27), field(38, 46), field(59, 68)
        if x is None or y is None or dut1 is None:
            break
        lod, dx, dy = field(80, 86), field(98, 106), field(117, 125)
        rows.append(
            (
                mjd,
                x * ARCSEC,
                y * ARCSEC,
                dut1 - tai_minus_utc(mjd),
                None if lod is None else lod * 1e-3,
                None if dx is None else dx * 1e-3 * ARCSEC,
                None if dy is None else dy * 1e-3 * ARCSEC,
            )
        )
    return rows


@pytest.fixture(scope="module")
def rows(finals):
    return read_finals(finals)


def interpolate(rows, mjd_utc):
    """Linear interpolation between the two rows around ``mjd_utc``; a blank optional value
    takes its neighbour's (0 when both are blank), as IERS tables are used."""
    mjds = [r[0] for r in rows]
    i = int(np.searchsorted(mjds, mjd_utc, side="right"))
    i = min(max(i, 1), len(rows) - 1)
    a, b = rows[i - 1], rows[i]
    f = (mjd_utc - a[0]) / (b[0] - a[0])

    def lerp(u, v):
        if u is None and v is None:
            return 0.0
        if u is None or v is None:
            return u if v is None else v
        return u + f * (v - u)

    return {
        "x_pole": lerp(a[1], b[1]),
        "y_pole": lerp(a[2], b[2]),
        "ut1_minus_tai": lerp(a[3], b[3]),
        "length_of_day_excess": lerp(a[4], b[4]),
        "dx": lerp(a[5], b[5]),
        "dy": lerp(a[6], b[6]),
    }


def utc_mjd_of_tt(tt1, tt2):
    tai1, tai2 = erfa.tttai(tt1, tt2)
    utc1, utc2 = erfa.taiutc(tai1, tai2)
    return (utc1 - MJD0) + utc2


def random_tt_dates(rows, count, seed):
    """``count`` TT two-part dates (JD of 0h, day fraction) uniform between 1980-01-01 and the
    table's last day (the 2030 of the issue is past the end of the file's predictions)."""
    first = max(44239.0, rows[0][0] + 1)  # 1980-01-01
    last = min(62502.0, rows[-1][0] - 2)  # 2030-01-01
    rng = np.random.default_rng(seed)
    out = []
    for mjd in rng.uniform(first, last, count):
        day = math.floor(mjd)
        out.append((MJD0 + day, float(mjd - day)))
    return out


def erfa_c2t(tt1, tt2, eop):
    """T_ICRF→ITRF from ERFA's building blocks with the celestial-pole offsets."""
    ut1_minus_tt = eop["ut1_minus_tai"] - TT_MINUS_TAI
    x, y, s = erfa.xys06a(tt1, tt2)
    rc2i = erfa.c2ixys(x + eop["dx"], y + eop["dy"], s)
    era = erfa.era00(tt1, tt2 + ut1_minus_tt / 86400.0)
    rpom = erfa.pom00(eop["x_pole"], eop["y_pole"], erfa.sp00(tt1, tt2))
    return erfa.c2tcio(rc2i, era, rpom), rpom, ut1_minus_tt


def test_table_reading(table, rows, finals):
    assert table.name == str(finals)
    assert len(table) == len(rows)
    assert table.span_mjd == (rows[0][0], rows[-1][0])
    rng = np.random.default_rng(7)
    for mjd in rng.uniform(44239.0, rows[-1][0] - 1, 25):
        got = table.at_mjd_utc(float(mjd))
        want = interpolate(rows, mjd)
        assert set(got) == {"x_pole", "y_pole", "ut1_minus_utc", "length_of_day_excess", "dx", "dy"}
        for key in ["x_pole", "y_pole", "dx", "dy"]:
            assert abs(got[key] - want[key]) <= 1e-18, key  # rad; values ≲ 3e-6 rad
        assert abs(got["length_of_day_excess"] - want["length_of_day_excess"]) <= 1e-15  # s
        # UT1 − UTC = (UT1 − TAI) + (TAI − UTC), the leap seconds of hifitime vs ERFA
        assert abs(got["ut1_minus_utc"] - (want["ut1_minus_tai"] + tai_minus_utc(mjd))) <= 1e-14
    with pytest.raises(EphemerisError, match="outside"):
        table.at_mjd_utc(rows[-1][0] + 10)
    with pytest.raises(dynbody.NonFiniteError):
        table.at_mjd_utc(float("nan"))


def test_icrf_to_itrf_matches_erfa_with_eop(table, rows):
    eo = dynbody.EarthOrientation("iau2006", table)
    assert eo.model == "iau2006" and eo.eop is not None
    worst = worst_c2t06a = 0.0
    for tt1, tt2 in random_tt_dates(rows, 10, seed=2006):
        eop = interpolate(rows, utc_mjd_of_tt(tt1, tt2))
        expected, rpom, ut1_minus_tt = erfa_c2t(tt1, tt2, eop)
        slow = eo.slow_terms(tt1, tt2)
        assert abs(slow["ut1_minus_tt"] - ut1_minus_tt) <= 1e-12  # s (≈1e-16 s of rounding)
        t, omega = eo.matrix(tt1, tt2)
        assert t.shape == (3, 3) and omega.shape == (3,)
        diff = np.max(np.abs(t - expected))
        assert diff <= MATRIX_TOLERANCE, (tt1, tt2, diff)
        worst = max(worst, diff)
        # erfa.c2t06a (no dX, dY) differs by the pole offsets, |dX, dY| ≲ 1 mas
        plain = erfa.c2t06a(tt1, tt2, tt1, tt2 + ut1_minus_tt / 86400.0, eop["x_pole"], eop["y_pole"])
        offset = math.hypot(eop["dx"], eop["dy"])
        assert np.max(np.abs(t - plain)) <= 1.01 * offset + MATRIX_TOLERANCE
        worst_c2t06a = max(worst_c2t06a, np.max(np.abs(t - plain)))
        # ω = W (0, 0, ω_E (1 − LOD/86400)), ITRF axes
        rate = 7.292115146706979e-5 * (1.0 - eop["length_of_day_excess"] / 86400.0)
        np.testing.assert_allclose(omega, rpom[:, 2] * rate, rtol=0, atol=1e-19)
        # T is a proper rotation
        np.testing.assert_allclose(t @ t.T, np.eye(3), rtol=0, atol=1e-15)
    print(f"ICRF->ITRF vs ERFA building blocks: max |dT| = {worst:.3g}; vs c2t06a (no dX,dY): {worst_c2t06a:.3g}")


def test_icrf_to_itrf_without_eop_is_c2t06a_at_utc():
    """Without EOP: UT1 = UTC, no polar motion, no dX, dY — exactly erfa.c2t06a's inputs."""
    eo = dynbody.EarthOrientation()
    for tt1, tt2 in [(2451545.0, 0.0), (2455197.5, 0.3125), (2460310.5, 0.7)]:
        tai1, tai2 = erfa.tttai(tt1, tt2)
        utc1, utc2 = erfa.taiutc(tai1, tai2)
        ut1_minus_tt = ((utc1 - tt1) + (utc2 - tt2)) * 86400.0
        expected = erfa.c2t06a(tt1, tt2, tt1, tt2 + ut1_minus_tt / 86400.0, 0.0, 0.0)
        t, omega = eo.matrix(tt1, tt2)
        assert np.max(np.abs(t - expected)) <= MATRIX_TOLERANCE
        np.testing.assert_array_equal(omega, [0.0, 0.0, 7.292115146706979e-5])


def test_rotation_angle_only(table, rows):
    eo = dynbody.EarthOrientation("rotation_angle_only", table)
    for tt1, tt2 in random_tt_dates(rows, 5, seed=1):
        eop = interpolate(rows, utc_mjd_of_tt(tt1, tt2))
        era = erfa.era00(tt1, tt2 + (eop["ut1_minus_tai"] - TT_MINUS_TAI) / 86400.0)
        t, omega = eo.matrix(tt1, tt2)
        assert np.max(np.abs(t - erfa.rz(era, np.eye(3)))) <= MATRIX_TOLERANCE
        assert omega[0] == omega[1] == 0.0


def test_outside_the_table_and_bad_arguments(table):
    eo = dynbody.EarthOrientation("iau2006", table)
    last = table.span_mjd[1]
    with pytest.raises(EphemerisError, match="outside"):
        eo.matrix(MJD0 + last + 30, 0.0)
    with pytest.raises(dynbody.NonFiniteError):
        eo.matrix(float("nan"), 0.0)
    with pytest.raises(dynbody.InvalidValueError, match="iau1980"):
        dynbody.EarthOrientation("iau1980")
    with pytest.raises(dynbody.DataFileError, match="no_such_finals"):
        dynbody.EarthOrientation("iau2006", "no_such_finals.all")


def test_earth_rotation_angle_and_gmst():
    rng = np.random.default_rng(5)
    for day, fraction in zip(rng.integers(-7300, 11000, 20), rng.uniform(0, 1, 20)):
        ut1 = (2451544.5 + float(day), float(fraction))
        tt = (ut1[0], ut1[1] + 69.0 / 86400.0)
        era = dynbody.earth_rotation_angle(*ut1)
        assert 0.0 <= era < 2 * math.pi
        assert abs(era - erfa.era00(*ut1)) <= ANGLE_TOLERANCE
        gmst = dynbody.gmst_2006(*ut1, *tt)
        assert 0.0 <= gmst < 2 * math.pi
        assert abs(gmst - erfa.gmst06(*ut1, *tt)) <= ANGLE_TOLERANCE
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.earth_rotation_angle(float("inf"), 0.0)


def test_moon_iau_transform_is_a_rotation():
    rng = np.random.default_rng(11)
    for day in rng.uniform(-36525, 36525, 10):
        t, omega = dynbody.moon_iau_transform(2451545.0, float(day))
        # orthonormal and proper: a product of three rotations, each exact to rounding
        np.testing.assert_allclose(t @ t.T, np.eye(3), rtol=0, atol=1e-15)
        assert abs(np.linalg.det(t) - 1.0) <= 1e-15
        # ω: the Moon turns once per sidereal month (27.32 d) about its pole
        assert abs(np.linalg.norm(omega) - 2 * math.pi / (27.321661 * 86400)) < 1e-2 * np.linalg.norm(omega)
        # ω is the rate of T: dT/dt = −[ω×] T, by a centred difference with h = 60 s. Its
        # truncation is h²|ω|³/6 ≈ 1e-14; its rounding is that of T, set by the prime-meridian
        # angle W ≈ 2π·|d|/27.3 rad (a few ulps of W, ~1e-12 at a century), divided by h. The
        # bound (twice the sum, ~1e-7 |ω|) still catches a missing libration-argument rate
        # (the largest, of E1, is 2.5e-4 |ω|).
        h = 60.0
        t_plus, _ = dynbody.moon_iau_transform(2451545.0, float(day) + h / 86400.0)
        t_minus, _ = dynbody.moon_iau_transform(2451545.0, float(day) - h / 86400.0)
        rate = (t_plus - t_minus) / (2 * h)
        wx = np.array([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        w = np.linalg.norm(omega)
        prime_meridian = 2 * math.pi * (1 + abs(day) / 27.32)
        bound = 2 * (h**2 * w**3 / 6 + 4 * np.spacing(prime_meridian) / h)
        assert np.max(np.abs(rate + wx @ t)) <= bound
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.moon_iau_transform(float("nan"), 0.0)


def erfa_c2t_iau76_80(tt1, tt2, eop, polar_motion=True, pole_offsets=True, equinoxes="iau1994"):
    """T_J2000→ITRF of the IAU 1976/1980 equinox-based model from ERFA's building blocks:
    ``W(x_p, y_p, s'=0) · R3(GAST) · N(Δψ + dψ, Δε + dε) · P76`` with GAST = gmst82(UT1) +
    eqeq94(TT) + dψ cos ε_A and the table's pole offsets converted as dψ = dX / sin ε_A,
    dε = dY (IERS Conventions 2010 §5.5.4, first order). ``equinoxes="iau1982"``: the
    equation of the equinoxes is the classical (Δψ + dψ) cos(ε_A + Δε + dε), JEOD's form."""
    ut1_minus_tt = eop["ut1_minus_tai"] - TT_MINUS_TAI
    eps = erfa.obl80(tt1, tt2)
    dpsi80, deps80 = erfa.nut80(tt1, tt2)
    dpsi, deps = (eop["dx"] / math.sin(eps), eop["dy"]) if pole_offsets else (0.0, 0.0)
    npb = erfa.numat(eps, dpsi80 + dpsi, deps80 + deps) @ erfa.pmat76(tt1, tt2)
    if equinoxes == "iau1994":
        equation = erfa.eqeq94(tt1, tt2) + dpsi * math.cos(eps)
    else:
        equation = (dpsi80 + dpsi) * math.cos(eps + deps80 + deps)
    gast = erfa.gmst82(tt1, tt2 + ut1_minus_tt / 86400.0) + equation
    xp, yp = (eop["x_pole"], eop["y_pole"]) if polar_motion else (0.0, 0.0)
    rpom = erfa.pom00(xp, yp, 0.0)
    return erfa.c2teqx(npb, gast, rpom), rpom


def test_iau76_80_matches_erfa_with_each_eop_part(table, rows):
    """JEOD's default RNP (issue 15, item 4): the IAU 1976/1980 model agrees with ERFA's
    building blocks to 1e-12 rad (the module docstring's rounding budget: the same SOFA
    algorithms on the same inputs) with polar motion and pole offsets each on and off; the
    angular velocity is W (0, 0, dGMST82/dt (1 − LOD/86400))."""
    worst = 0.0
    for polar_motion in (True, False):
        for pole_offsets in (True, False):
            eo = dynbody.EarthOrientation("iau76_80", table, polar_motion=polar_motion, pole_offsets=pole_offsets)
            assert (eo.model, eo.polar_motion, eo.pole_offsets) == ("iau76_80", polar_motion, pole_offsets)
            for tt1, tt2 in random_tt_dates(rows, 6, seed=1980):
                eop = interpolate(rows, utc_mjd_of_tt(tt1, tt2))
                expected, rpom = erfa_c2t_iau76_80(tt1, tt2, eop, polar_motion, pole_offsets)
                t, omega = eo.matrix(tt1, tt2)
                diff = float(np.max(np.abs(t - expected)))
                assert diff <= MATRIX_TOLERANCE, (polar_motion, pole_offsets, tt1, tt2, diff)
                worst = max(worst, diff)
                # GMST 1982 rate (rad/s of UT1) at this epoch from a central difference of
                # erfa.gmst82 over ±600 s: the polynomial's curvature makes the difference
                # exact to ~1e-22 rad/s; the rounding of two ~6 rad values over 1200 s is
                # ~1e-18 rad/s, so 1e-17 rad/s (1.4e-13 relative) accepts only rounding.
                ut1 = tt2 + (eop["ut1_minus_tai"] - TT_MINUS_TAI) / 86400.0
                d = erfa.gmst82(tt1, ut1 + 600.0 / 86400.0) - erfa.gmst82(tt1, ut1 - 600.0 / 86400.0)
                rate = (d % (2 * math.pi)) / 1200.0 * (1.0 - eop["length_of_day_excess"] / 86400.0)
                np.testing.assert_allclose(omega, rpom[:, 2] * rate, rtol=0, atol=1e-17)
    print(f"IAU 76/80 vs ERFA building blocks: max |dT| = {worst:.3g}")
    # JEOD's equation of the equinoxes (no complementary terms, true obliquity): the same
    # tolerance; it differs from IAU 1994 by up to 0.00264″ + 0.000063″ ≈ 1.3e-8 rad.
    eo = dynbody.EarthOrientation("iau76_80", table, equation_of_equinoxes="iau1982")
    assert eo.equation_of_equinoxes == "iau1982"
    iau1994 = dynbody.EarthOrientation("iau76_80", table)
    for tt1, tt2 in random_tt_dates(rows, 6, seed=1982):
        eop = interpolate(rows, utc_mjd_of_tt(tt1, tt2))
        expected, _ = erfa_c2t_iau76_80(tt1, tt2, eop, equinoxes="iau1982")
        t, _ = eo.matrix(tt1, tt2)
        assert np.max(np.abs(t - expected)) <= MATRIX_TOLERANCE
        gap = float(np.max(np.abs(t - iau1994.matrix(tt1, tt2)[0])))
        assert 1e-11 < gap < 1.4e-8, gap
    with pytest.raises(dynbody.UnknownNameError):
        dynbody.EarthOrientation("iau76_80", equation_of_equinoxes="iau2000")


def test_iau76_80_without_eop_and_its_size_against_iau2006():
    """Without EOP (UT1 = UTC, no polar motion, no offsets) the model is ERFA's
    ``c2teqx(pnm80, gmst82 + eqeq94, I)``; it differs from IAU 2006/2000A by the known
    deficiencies of the 1976/1980 precession–nutation: between 1e-8 and 5e-7 rad after a
    few years from J2000 (issue 15 measured 1.2e-7 rad without polar motion and offsets),
    so the two models are really different and the test could tell them apart."""
    new, old = dynbody.EarthOrientation("iau2006"), dynbody.EarthOrientation("iau76_80")
    for tt1, tt2 in [(2451545.0, 0.0), (2455197.5, 0.3125), (2460310.5, 0.7)]:
        tai1, tai2 = erfa.tttai(tt1, tt2)
        utc1, utc2 = erfa.taiutc(tai1, tai2)
        ut1_minus_tt = ((utc1 - tt1) + (utc2 - tt2)) * 86400.0
        eop = {"ut1_minus_tai": ut1_minus_tt + TT_MINUS_TAI, "x_pole": 0.0, "y_pole": 0.0, "dx": 0.0, "dy": 0.0}
        expected, _ = erfa_c2t_iau76_80(tt1, tt2, eop)
        t, _ = old.matrix(tt1, tt2)
        assert np.max(np.abs(t - expected)) <= MATRIX_TOLERANCE
        gap = float(np.max(np.abs(t - new.matrix(tt1, tt2)[0])))
        assert 1e-9 < gap < 5e-7, gap


def test_iau76_80_is_selectable_per_planet_in_a_world(table):
    """The model is chosen per planet: the Earth.pfix frame of a World with ``rotation =
    "iau76_80"`` is the model's matrix at the World's epoch (TT)."""
    world = dynbody.World()
    world.set_epoch("2020-06-01T00:00:00 TT")
    world.set_environment(planets=[{"name": "Earth", "rotation": "iau76_80", "eop": table, "polar_motion": False}])
    t = world.relative_state("Earth.pfix", "Earth.inertial").matrix
    expected, _ = dynbody.EarthOrientation("iau76_80", table, polar_motion=False).matrix(2459001.5, 0.0)
    assert np.max(np.abs(t - expected)) <= 1e-15  # the same function on the same date
    with pytest.raises(dynbody.InvalidValueError, match="iau76_80"):
        world.set_environment(planets=[{"name": "Earth", "rotation": "iau1976"}])
