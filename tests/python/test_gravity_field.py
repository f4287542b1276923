"""`GravityField` (fully normalized spherical harmonics) against an independent evaluation in
high precision, the J2 formula, and finite differences of itself.

The oracle. Everything is built here from definitions, in exact or 50-digit arithmetic
(mpmath): the Legendre polynomial P_n by Rodrigues' formula, its m-th derivative Q_nm with
exact rational coefficients, P̄_nm(t) = N_nm (1 − t²)^(m/2) Q_nm(t) with
N_nm = √((2 − δ_m0)(2n + 1)(n − m)!/(n + m)!) (geodesy normalization, no Condon–Shortley
phase), and

    U = μ/r Σ_n (R/r)^n Σ_m P̄_nm(sin φ) (C̄_nm cos mλ + S̄_nm sin mλ)

with the coefficients read from the field (``coefficient(n, m)``). The acceleration is the
analytic gradient in spherical coordinates (∂U/∂r, ∂U/∂φ via Q'_nm, ∂U/∂λ), itself checked
against ``mpmath.diff`` of U at one point. None of it shares code or algorithm with the
engine (Cunningham's recursion on solid harmonics with derivative operators).

Tolerances. 1e-13 relative of |a| and |U| is the issue's. What the engine loses is double
rounding in its recursion (≲ n·ε relative in each harmonic term, the harmonic part being
≲ 1e-3 of the total), about 1e-16 of |a|; measured below 1e-15.
"""

import math
from fractions import Fraction
from functools import cache
from math import comb, factorial

import dynbody
import mpmath  # the high-precision oracle (requirements-dev.txt)
import numpy as np
import pytest
from dynbody import InvalidValueError, NonFiniteError, UnknownNameError

RELATIVE_TOLERANCE = 1e-13  # the issue's
EPS = np.finfo(float).eps
DIGITS = 50


@cache
def legendre(n):
    """Exact coefficients (index = power of t) of P_n(t) = 1/(2^n n!) dⁿ/dtⁿ (t² − 1)ⁿ."""
    coefficients = [Fraction(0)] * (2 * n + 1)
    for k in range(n + 1):
        coefficients[2 * k] = Fraction(comb(n, k) * (-1) ** (n - k))
    for _ in range(n):
        coefficients = derivative(coefficients)
    return tuple(c / (2**n * factorial(n)) for c in coefficients)


def derivative(coefficients):
    return [c * p for p, c in enumerate(coefficients)][1:] or [Fraction(0)]


@cache
def oracle_terms(n, m, digits):
    """(N_nm · Q_nm, N_nm · Q'_nm) as mpf coefficient lists, Q_nm = d^m P_n/dt^m."""
    with mpmath.workdps(digits):
        q = list(legendre(n))
        for _ in range(m):
            q = derivative(q)
        dq = derivative(q)
        norm = mpmath.sqrt(mpmath.mpf((2 - (m == 0)) * (2 * n + 1) * factorial(n - m)) / factorial(n + m))
        to_mp = lambda cs: [norm * mpmath.mpf(c.numerator) / c.denominator for c in cs]
        return to_mp(q), to_mp(dq)


def horner(coefficients, t):
    value = mpmath.mpf(0)
    for c in reversed(coefficients):
        value = value * t + c
    return value


def oracle(field, r, degree, order, digits=DIGITS):
    """(U, a) at r (floats or mpf) truncated at (degree, order), in ``digits`` digits; a in
    Cartesian body-fixed axes."""
    with mpmath.workdps(digits):
        x, y, z = (mpmath.mpf(v) for v in r)
        mu, radius = mpmath.mpf(field.mu), mpmath.mpf(field.radius)
        rho = mpmath.sqrt(x * x + y * y)
        rn = mpmath.sqrt(rho * rho + z * z)
        t, c = z / rn, rho / rn  # sin φ, cos φ
        lam = mpmath.atan2(y, x)
        u = du_dr = du_dphi = du_dlam = mpmath.mpf(0)
        for n in range(degree + 1):
            scale = (radius / rn) ** n
            s_u = s_phi = s_lam = mpmath.mpf(0)
            for m in range(min(n, order) + 1):
                cnm, snm = field.coefficient(n, m)
                if cnm == 0 and snm == 0:
                    continue
                q, dq = oracle_terms(n, m, digits)
                qv, dqv = horner(q, t), horner(dq, t)
                cos_m, sin_m = mpmath.cos(m * lam), mpmath.sin(m * lam)
                harmonic = mpmath.mpf(cnm) * cos_m + mpmath.mpf(snm) * sin_m
                p = c**m * qv
                s_u += p * harmonic
                # d/dφ [cos^m φ Q(sin φ)] = −m cos^(m−1) φ sin φ Q + cos^(m+1) φ Q'
                dp = (-m * c ** (m - 1) * t * qv if m else 0) + c ** (m + 1) * dqv
                s_phi += dp * harmonic
                # (1/cos φ) ∂/∂λ, with cos^m φ / cos φ = cos^(m−1) φ
                if m:
                    s_lam += c ** (m - 1) * qv * m * (-mpmath.mpf(cnm) * sin_m + mpmath.mpf(snm) * cos_m)
            u += scale * s_u
            du_dr += -(n + 1) * scale * s_u
            du_dphi += scale * s_phi
            du_dlam += scale * s_lam
        u *= mu / rn
        du_dr *= mu / rn**2  # ∂U/∂r
        g_phi = du_dphi * mu / rn**2  # (1/r) ∂U/∂φ
        g_lam = du_dlam * mu / rn**2  # (1/(r cos φ)) ∂U/∂λ
        cl, sl = mpmath.cos(lam), mpmath.sin(lam)
        radial = (c * cl, c * sl, t)
        north = (-t * cl, -t * sl, c)
        east = (-sl, cl, mpmath.mpf(0))
        a = [du_dr * radial[i] + g_phi * north[i] + g_lam * east[i] for i in range(3)]
        return u, a


@pytest.fixture(scope="module")
def egm():
    return dynbody.GravityField.builtin("earth_egm2008_36x36")


def random_points(count, seed):
    rng = np.random.default_rng(seed)
    directions = rng.normal(size=(count, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    return directions * rng.uniform(6.5e6, 4.2e7, count)[:, None]


def test_properties(egm):
    assert egm.name == "earth_egm2008_36x36"
    assert egm.max_degree == 36
    assert egm.mu == 3.986004415e14 and egm.radius == 6378136.3
    assert egm.coefficient(0, 0) == (1.0, 0.0)
    c20, s20 = egm.coefficient(2, 0)
    assert -4.85e-4 < c20 < -4.84e-4 and s20 == 0.0
    assert set(dynbody.GravityField.BUILTIN) == {"earth_egm2008_36x36", "earth_jgm3_36x36", "moon_grgm1200a_36x36"}
    moon = dynbody.GravityField.builtin("moon_grgm1200a_36x36")
    assert moon.max_degree == 36 and 4.9e12 < moon.mu < 4.91e12
    with pytest.raises(InvalidValueError, match="earth_egm2008_36x36"):
        egm.coefficient(37, 0)
    with pytest.raises(InvalidValueError):
        egm.coefficient(3, 4)
    with pytest.raises(UnknownNameError, match="earth_egm2008_36x36"):  # the message lists them
        dynbody.GravityField.builtin("egm96")


def test_oracle_is_self_consistent(egm):
    """The oracle's analytic gradient equals mpmath's numerical derivative of its potential,
    and 50 digits agree with 80 (so the cancellation in the high-degree polynomials is
    harmless)."""
    r = random_points(1, seed=3)[0]
    u50, a50 = oracle(egm, r, 8, 8)
    with mpmath.workdps(DIGITS):
        x, y, z = (mpmath.mpf(float(v)) for v in r)

        def potential(xx, yy, zz):
            return oracle(egm, (xx, yy, zz), 8, 8)[0]

        # central differences with h = 1e-10 m: truncation h²|∂³U|/6 ~ 1e-40, rounding of
        # U (~6e7, 50 digits) over h ~ 1e-32: both far below the 1e-25 asked for
        h = mpmath.mpf("1e-10")
        numeric = [
            mpmath.diff(lambda v: potential(v, y, z), x, h=h),
            mpmath.diff(lambda v: potential(x, v, z), y, h=h),
            mpmath.diff(lambda v: potential(x, y, v), z, h=h),
        ]
        for analytic, diff in zip(a50, numeric):
            assert abs(analytic - diff) < mpmath.mpf(10) ** -25 * abs(mpmath.mpf(9.8))
    u80, a80 = oracle(egm, r, 36, 36, digits=80)
    u50, a50 = oracle(egm, r, 36, 36)
    assert abs(u80 - u50) < mpmath.mpf(10) ** -40 * abs(u80)
    for p, q in zip(a80, a50):
        assert abs(p - q) < mpmath.mpf(10) ** -40 * 10


@pytest.mark.parametrize("degree, order", [(8, 8), (36, 36), (8, 4), (20, 0)])
def test_matches_the_high_precision_oracle(egm, degree, order):
    worst_a = worst_u = 0.0
    for r in random_points(10, seed=2008):
        sample = egm.evaluate(r, degree=degree, order=order)
        assert sample["gradient"] is None
        u, a = oracle(egm, r, degree, order)
        a = np.array([float(v) for v in a])
        u = float(u)
        da = np.linalg.norm(sample["acceleration"] - a) / np.linalg.norm(a)
        du = abs(sample["potential"] - u) / abs(u)
        assert da <= RELATIVE_TOLERANCE, (r, da)
        assert du <= RELATIVE_TOLERANCE, (r, du)
        worst_a, worst_u = max(worst_a, da), max(worst_u, du)
    print(f"EGM2008 {degree}x{order} vs mpmath: max rel |Δa| = {worst_a:.3g}, max rel |ΔU| = {worst_u:.3g}")


def test_defaults_are_the_full_field(egm):
    r = random_points(1, seed=9)[0]
    full = egm.evaluate(r)
    same = egm.evaluate(r, degree=36, order=36)
    np.testing.assert_array_equal(full["acceleration"], same["acceleration"])
    assert full["potential"] == same["potential"]
    by_degree = egm.evaluate(r, degree=12)
    np.testing.assert_array_equal(by_degree["acceleration"], egm.evaluate(r, 12, 12)["acceleration"])


def test_gradient_is_the_derivative_of_the_acceleration(egm):
    """Centred differences of the engine's own acceleration, G_ij ≈ (a_i(r + h e_j) −
    a_i(r − h e_j))/2h, with h = 1e-5 |r|. Their error is the truncation h²/6·|∂³a| plus the
    rounding of the two accelerations (≲ 4ε|a| each) over 2h: |∂³a| = |∂⁴U| ≤ 24 μ/r⁵ for the
    point mass (4!·P_4 ≤ 24 of the 1/r expansion) and the harmonics add < 2 % (J2: 1e-3 ×
    360/24), so the bound is 2 × (h²/6 · 1.1 · 24 μ/r⁵ + 4ε|a|/h): 1e-15 absolute at 6500 km
    (|G| ≈ 3e-6 1/s², i.e. 5e-10 relative)."""
    for r in random_points(6, seed=77):
        sample = egm.evaluate(r, gradient=True)
        g = sample["gradient"]
        assert g.shape == (3, 3)
        rn = np.linalg.norm(r)
        h = 1e-5 * rn
        fd = np.empty((3, 3))
        for j in range(3):
            step = np.zeros(3)
            step[j] = h
            fd[:, j] = (egm.evaluate(r + step)["acceleration"] - egm.evaluate(r - step)["acceleration"]) / (2 * h)
        a = np.linalg.norm(sample["acceleration"])
        bound = 2 * (h**2 / 6 * 1.1 * 24 * egm.mu / rn**5 + 4 * EPS * a / h)
        assert np.max(np.abs(g - fd)) <= bound, (r, np.max(np.abs(g - fd)), bound)
        # symmetric (a Hessian) to 1e-15 relative, and traceless (Laplace: ∇²U = 0 outside)
        assert np.max(np.abs(g - g.T)) <= 1e-15 * np.max(np.abs(g))
        assert abs(np.trace(g)) <= 1e-14 * np.max(np.abs(g))
        # the gradient does not change the acceleration or potential
        plain = egm.evaluate(r)
        np.testing.assert_array_equal(plain["acceleration"], sample["acceleration"])


def test_degree_2_order_0_is_the_j2_formula(egm):
    """Degree 2, order 0 is the central term plus J2 = −√5 C̄20:
    a = −μ r/r³ + (3/2) J2 μ R²/r⁵ (x(5z²/r² − 1), y(5z²/r² − 1), z(5z²/r² − 3)),
    U = μ/r − J2 μ R²/(2r³) (3z²/r² − 1). Both are a handful of double operations, as is the
    engine's degree-2 recursion: 1e-15 relative (≈ 9 ulps)."""
    mu, radius = egm.mu, egm.radius
    j2 = -math.sqrt(5.0) * egm.coefficient(2, 0)[0]
    for r in random_points(10, seed=2):
        x, y, z = r
        rn = np.linalg.norm(r)
        k = 5 * z * z / rn**2
        a = -mu * r / rn**3 + 1.5 * j2 * mu * radius**2 / rn**5 * np.array([x * (k - 1), y * (k - 1), z * (k - 3)])
        u = mu / rn - j2 * mu * radius**2 / (2 * rn**3) * (3 * z * z / rn**2 - 1)
        sample = egm.evaluate(r, degree=2, order=0)
        assert np.linalg.norm(sample["acceleration"] - a) <= 1e-15 * np.linalg.norm(a)
        assert abs(sample["potential"] - u) <= 1e-15 * abs(u)


def test_truncation_changes_with_degree_and_order(egm):
    r = random_points(1, seed=5)[0]
    results = {
        (n, m): egm.evaluate(r, degree=n, order=m) for n, m in [(8, 8), (9, 8), (8, 7), (9, 9), (2, 2), (2, 0), (0, 0)]
    }
    accelerations = {key: tuple(v["acceleration"]) for key, v in results.items()}
    potentials = {key: v["potential"] for key, v in results.items()}
    assert len(set(accelerations.values())) == len(accelerations)
    assert len(set(potentials.values())) == len(potentials)
    # degree 0 is the point mass, exactly
    np.testing.assert_array_equal(results[(0, 0)]["acceleration"], -egm.mu / np.linalg.norm(r) ** 3 * r)


def test_errors_name_the_field(egm):
    r = [7.0e6, 1.0e6, -2.0e6]
    with pytest.raises(InvalidValueError, match="earth_egm2008_36x36") as info:
        egm.evaluate(r, degree=37)
    assert "degree" in str(info.value) and "36" in str(info.value)
    with pytest.raises(InvalidValueError, match="order"):
        egm.evaluate(r, degree=8, order=9)
    with pytest.raises(InvalidValueError, match="origin"):
        egm.evaluate([0.0, 0.0, 0.0])
    with pytest.raises(NonFiniteError):
        egm.evaluate([math.nan, 0.0, 7e6])
    with pytest.raises(InvalidValueError, match="shape"):
        egm.evaluate([7e6, 0.0])
    with pytest.raises(OverflowError):
        egm.evaluate(r, degree=-1)


def test_other_constructors(tmp_path, egm):
    point = dynbody.GravityField.point_mass(3.986004418e14, 6.378137e6)
    assert point.max_degree == 0 and point.name == "point mass"
    r = np.array([7e6, 0.0, 0.0])
    np.testing.assert_array_equal(point.evaluate(r)["acceleration"], [-3.986004418e14 / 7e6**2, 0.0, 0.0])
    with pytest.raises(InvalidValueError):
        dynbody.GravityField.point_mass(-1.0, 6e6)
    table = "# mu = 4.0e14 m^3/s^2\n# reference radius = 6.4e6 m\n2 0 -4.8e-4 0\n2 1 0 0\n2 2 1e-6 -1e-6\n"
    small = dynbody.GravityField.from_table(table, "small")
    assert (small.name, small.max_degree, small.mu, small.radius) == ("small", 2, 4.0e14, 6.4e6)
    assert small.coefficient(2, 2) == (1e-6, -1e-6)
    path = tmp_path / "small_field.txt"
    path.write_text(table)
    loaded = dynbody.GravityField.load(path)
    assert loaded.name == "small_field" and loaded.coefficient(2, 0) == (-4.8e-4, 0.0)
    with pytest.raises(InvalidValueError, match="line 3"):
        dynbody.GravityField.from_table(table.replace("2 0 -4.8e-4 0", "2 0 oops 0"), "bad")
    with pytest.raises(dynbody.DataFileError, match="nowhere.txt"):
        dynbody.GravityField.load(tmp_path / "nowhere.txt")
    (tmp_path / "broken.txt").write_text(table.replace("2 0 -4.8e-4 0", "2 0 oops 0"))
    with pytest.raises(dynbody.DataFileError, match="line 3"):
        dynbody.GravityField.load(tmp_path / "broken.txt")
    assert "earth_egm2008_36x36" in repr(egm)
