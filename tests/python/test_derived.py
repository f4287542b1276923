"""Derived states: geodetic coordinates (dynbody.geodetic_from_position,
position_from_geodetic), NED frames (ned_transform, ned_frame_state, ned_of_point) and LVLH
frames (lvlh_frame_state), against independent formulas written here."""

import math

import dynbody
import numpy as np
import pytest
from dynbody.verify import _orbit_oracle as oracle

A = 6378137.0  # WGS-84 equatorial radius, m (NGA.STND.0036 Table 3.1)
F = 1.0 / 298.257223563  # WGS-84 flattening
B = A * (1.0 - F)
E2 = F * (2.0 - F)
MU = 3.986004418e14  # Earth GM, m^3/s^2
EPS = np.finfo(float).eps


def heikkinen(position, a=A, f=F):
    """Geodetic (lat, lon, h) of a planet-fixed position by Heikkinen's closed form (M.
    Heikkinen, 1982; as given by J. Zhu, IEEE Trans. AES 30(3), 1994) — an exact solution by
    radicals, independent of the engine's Newton iteration. Valid outside the evolute."""
    x, y, z = position
    b = a * (1.0 - f)
    e2 = f * (2.0 - f)
    ep2 = (a * a - b * b) / (b * b)
    p = math.hypot(x, y)
    big_f = 54.0 * b * b * z * z
    g = p * p + (1.0 - e2) * z * z - e2 * (a * a - b * b)
    c = e2 * e2 * big_f * p * p / g**3
    s = (1.0 + c + math.sqrt(c * c + 2.0 * c)) ** (1.0 / 3.0)
    k = s + 1.0 + 1.0 / s
    big_p = big_f / (3.0 * k * k * g * g)
    q = math.sqrt(1.0 + 2.0 * e2 * e2 * big_p)
    r0 = -big_p * e2 * p / (1.0 + q) + math.sqrt(
        0.5 * a * a * (1.0 + 1.0 / q) - big_p * (1.0 - e2) * z * z / (q * (1.0 + q)) - 0.5 * big_p * p * p
    )
    u = math.hypot(p - e2 * r0, z)
    v = math.sqrt((p - e2 * r0) ** 2 + (1.0 - e2) * z * z)
    z0 = b * b * z / (a * v)
    return math.atan2(z + ep2 * z0, p), math.atan2(y, x), u * (1.0 - b * b / (a * v))


def forward(lat, lon, h, a=A, f=F):
    """The textbook forward map (x, y, z) of geodetic coordinates."""
    e2 = f * (2.0 - f)
    n = a / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
    return np.array(
        [
            (n + h) * math.cos(lat) * math.cos(lon),
            (n + h) * math.cos(lat) * math.sin(lon),
            (n * (1.0 - e2) + h) * math.sin(lat),
        ]
    )


def random_sites(n=300, seed=11):
    rng = np.random.default_rng(seed)
    lat = rng.uniform(-math.pi / 2, math.pi / 2, n)
    lon = rng.uniform(-math.pi, math.pi, n)
    alt = np.concatenate([rng.uniform(-5e3, 1e4, n // 2), rng.uniform(1e4, 1e7, n - n // 2)])
    return list(zip(lat, lon, alt))


# --- geodetic coordinates --------------------------------------------------------------------


def test_geodetic_round_trips_and_an_independent_inverse():
    """geodetic → position → geodetic, and the inverse against Heikkinen's closed form.

    - forward map vs the textbook formula: 4 ulp of max(|r|, a) per component (both evaluate
      N, (N + h) cos φ, … in a slightly different order: a few roundings of ≈ 1e7 m, one ulp
      being 1.9e-9 m at 1.6e7 m);
    - latitude to 2e-15 rad and altitude to 2e-8 m against the input: the inverse is solved to
      round-off (engine doc: a few ulp of max(|r|, a)), and the forward map itself rounds the
      position by a few ulp — 4 ulp of 1.6e7 m is 7.5e-9 m, i.e. 5e-16 rad of latitude at
      |r| ≥ 6.35e6 m; longitude likewise, divided by cos φ (the horizontal distance), so it
      is compared where cos φ ≥ 0.01;
    - against Heikkinen to 1e-14 rad and 1e-8 m: his h = U (1 − b²/(aV)) cancels to ε·U ≈
      1.4e-9 m per rounding of U ≈ 6.4e6 m, and the cube root and square roots add a few more.
    """
    worst = {"forward": 0.0, "lat": 0.0, "lon": 0.0, "alt": 0.0, "heikkinen_lat": 0.0, "heikkinen_alt": 0.0}
    for lat, lon, alt in random_sites():
        r = dynbody.position_from_geodetic(lat, lon, alt)
        ulp = np.spacing(max(np.linalg.norm(r), A))
        error = float(np.max(np.abs(r - forward(lat, lon, alt))))
        worst["forward"] = max(worst["forward"], error / ulp)
        assert error <= 4 * ulp
        back = dynbody.geodetic_from_position(r)
        worst["lat"] = max(worst["lat"], abs(back[0] - lat))
        worst["alt"] = max(worst["alt"], abs(back[2] - alt))
        assert abs(back[0] - lat) <= 2e-15
        assert abs(back[2] - alt) <= 2e-8
        if math.cos(lat) >= 0.01:
            worst["lon"] = max(worst["lon"], abs(back[1] - lon) * math.cos(lat))
            assert abs(back[1] - lon) * math.cos(lat) <= 2e-15
        h_lat, h_lon, h_alt = heikkinen(r)
        worst["heikkinen_lat"] = max(worst["heikkinen_lat"], abs(back[0] - h_lat))
        worst["heikkinen_alt"] = max(worst["heikkinen_alt"], abs(back[2] - h_alt))
        assert abs(back[0] - h_lat) <= 1e-14 and abs(back[2] - h_alt) <= 1e-8
        assert abs(math.remainder(back[1] - h_lon, 2 * math.pi)) <= 1e-15 or math.cos(lat) < 0.01
    print("\ngeodetic: " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()) + " (forward in ulp; rad, m)")


def test_published_wgs84_points():
    """GeographicLib's CartConvert manual (C. F. F. Karney, man/CartConvert.pod, EXAMPLES),
    WGS-84: ``33.3 44.4 6000`` ⇒ ``3816209.60 3737108.55 3485109.57`` m, printed to 0.01 m
    (hence 0.005 m; the inverse's latitude and longitude to 0.005 m / 6.4e6 m ≈ 7.8e-10 rad
    ≈ 4.5e-8°, 1e-7° here); ``-r 30000 30000 0`` (a point inside the evolute) ⇒
    ``6.483 45 -6335709.73``: latitude printed to 0.001° (0.0005°), altitude to 0.01 m."""
    r = dynbody.position_from_geodetic(math.radians(33.3), math.radians(44.4), 6000.0, shape="wgs84")
    expected = np.array([3816209.60, 3737108.55, 3485109.57])
    assert np.max(np.abs(r - expected)) <= 0.005
    lat, lon, alt = dynbody.geodetic_from_position(expected)
    assert abs(math.degrees(lat) - 33.3) < 1e-7 and abs(math.degrees(lon) - 44.4) < 1e-7
    assert abs(alt - 6000.0) < 0.005
    lat, lon, alt = dynbody.geodetic_from_position([30000.0, 30000.0, 0.0])
    assert abs(math.degrees(lat) - 6.483) <= 0.0005
    assert abs(math.degrees(lon) - 45.0) <= 1e-12
    assert abs(alt + 6335709.73) <= 0.005
    # The equator point at longitude 0 and the north pole are exact.
    assert np.array_equal(dynbody.position_from_geodetic(0.0, 0.0, 0.0), [A, 0.0, 0.0])
    assert dynbody.geodetic_from_position([0.0, 0.0, B]) == (math.pi / 2, 0.0, 0.0)


def test_shape_forms():
    """A sphere (a number) gives geocentric latitude and |r| − R (to a few ulp: one atan2,
    one hypot and a subtraction); a dict ellipsoid with the WGS-84 numbers is exactly
    "wgs84"; a dict with zero flattening is the sphere."""
    r = np.array([3.0e6, -4.0e6, 5.0e6])
    lat, lon, alt = dynbody.geodetic_from_position(r, shape=6371e3)
    assert abs(lat - math.atan2(5.0e6, 5.0e6)) <= 2 * EPS
    assert abs(lon - math.atan2(-4.0e6, 3.0e6)) <= 2 * EPS
    assert abs(alt - (np.linalg.norm(r) - 6371e3)) <= 4 * np.spacing(np.linalg.norm(r))
    assert dynbody.geodetic_from_position(
        r, shape={"equatorial_radius": A, "flattening": F}
    ) == dynbody.geodetic_from_position(r)
    assert dynbody.geodetic_from_position(
        r, shape={"equatorial_radius": 6371e3, "flattening": 0.0}
    ) == dynbody.geodetic_from_position(r, shape=6371e3)
    assert np.array_equal(
        dynbody.position_from_geodetic(0.1, 0.2, 3.0, shape=np.float64(6371e3)),
        dynbody.position_from_geodetic(0.1, 0.2, 3.0, shape=6371e3),
    )


def test_geodetic_errors():
    with pytest.raises(dynbody.InvalidValueError, match="not a planet shape"):
        dynbody.geodetic_from_position([7e6, 0, 0], shape="mars")
    with pytest.raises(dynbody.InvalidValueError, match="radius"):
        dynbody.geodetic_from_position([7e6, 0, 0], shape=-1.0)
    with pytest.raises(dynbody.InvalidValueError, match="flattening"):
        dynbody.position_from_geodetic(0.0, 0.0, 0.0, shape={"equatorial_radius": A, "flattening": 1.0})
    with pytest.raises(dynbody.InvalidValueError, match="unknown key 'radius'"):
        dynbody.position_from_geodetic(0.0, 0.0, 0.0, shape={"radius": A})
    with pytest.raises(dynbody.InvalidValueError, match="needs both"):
        dynbody.position_from_geodetic(0.0, 0.0, 0.0, shape={"equatorial_radius": A})
    with pytest.raises(TypeError, match="shape"):
        dynbody.position_from_geodetic(0.0, 0.0, 0.0, shape=[A, F])
    with pytest.raises(dynbody.InvalidValueError, match=r"\[-pi/2, pi/2\]"):
        dynbody.position_from_geodetic(2.0, 0.0, 0.0)
    with pytest.raises(dynbody.InvalidValueError, match="planet centre"):
        dynbody.geodetic_from_position([0.0, 0.0, 0.0])
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.geodetic_from_position([math.nan, 0.0, 0.0])
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.ned_transform(math.inf, 0.0)
    with pytest.raises(dynbody.InvalidValueError, match="shape"):
        dynbody.geodetic_from_position([1.0, 2.0])


# --- NED -------------------------------------------------------------------------------------


def test_ned_matrix_is_orthonormal_and_follows_the_ellipsoid():
    """T_pfix_NED: orthonormal and proper to 4ε (nine products of sines and cosines, each
    rounded once or twice); its rows are the directions of ∂r/∂φ (north), ∂r/∂λ (east) and
    −∂r/∂h (down, the ellipsoid normal), from central differences of position_from_geodetic:
    step 1e-6 rad in the angles (truncation O(step²) ≈ 1e-12, round-off ≈ ulp(r)/(step·r) ≈
    2e-10) and 1 m in h (the map is linear in h: round-off ulp(r)/1 m ≈ 1e-9 relative) —
    1e-8 on the unit vectors."""
    worst_orthonormal, worst_fd = 0.0, 0.0
    for lat, lon, alt in random_sites(200, seed=5):
        lat = max(-1.5, min(1.5, lat))  # central differences stay inside [−π/2, π/2]
        t = dynbody.ned_transform(lat, lon)
        worst_orthonormal = max(worst_orthonormal, float(np.max(np.abs(t @ t.T - np.eye(3)))))
        assert np.max(np.abs(t @ t.T - np.eye(3))) <= 4 * EPS
        assert abs(np.linalg.det(t) - 1.0) <= 4 * EPS
        d = 1e-6
        north = dynbody.position_from_geodetic(lat + d, lon, alt) - dynbody.position_from_geodetic(lat - d, lon, alt)
        east = dynbody.position_from_geodetic(lat, lon + d, alt) - dynbody.position_from_geodetic(lat, lon - d, alt)
        up = dynbody.position_from_geodetic(lat, lon, alt + 1.0) - dynbody.position_from_geodetic(lat, lon, alt - 1.0)
        for row, direction in [(t[0], north), (t[1], east), (t[2], -up)]:
            error = float(np.max(np.abs(row - direction / np.linalg.norm(direction))))
            worst_fd = max(worst_fd, error)
            assert error <= 1e-8
    print(f"\nNED: orthonormality {worst_orthonormal:.1e}, rows vs finite differences {worst_fd:.1e}")


def test_ned_frame_states():
    lat, lon, alt = 0.4974, -1.4067, 400e3
    s = dynbody.ned_frame_state(lat, lon, alt)
    assert isinstance(s, dynbody.FrameState)
    assert np.array_equal(s.position, dynbody.position_from_geodetic(lat, lon, alt))
    assert np.array_equal(s.velocity, np.zeros(3)) and np.array_equal(s.ang_vel, np.zeros(3))
    # The quaternion is converted from the matrix: equal to round-off (4ε per element).
    assert np.max(np.abs(s.matrix - dynbody.ned_transform(lat, lon))) <= 4 * EPS
    # On a sphere, down is −r̂ (geocentric latitude).
    s = dynbody.ned_frame_state(lat, lon, alt, shape=6371e3)
    r = s.position
    assert np.max(np.abs(s.matrix[2] + r / np.linalg.norm(r))) <= 4 * EPS
    # ned_of_point: origin at the point, axes at its geodetic sub-point.
    point = np.array([1.2e6, -5.9e6, 3.4e6])
    s = dynbody.ned_of_point(point)
    p_lat, p_lon, _ = dynbody.geodetic_from_position(point)
    assert np.array_equal(s.position, point)
    assert np.max(np.abs(s.matrix - dynbody.ned_transform(p_lat, p_lon))) <= 4 * EPS


# --- LVLH ------------------------------------------------------------------------------------


def test_lvlh_axes_and_rate():
    """JEOD's LVLH axes — ẑ = −r̂, ŷ = −ĥ, x̂ = ŷ × ẑ (along v on a circular orbit) — to 4ε
    (a normalization and a cross product), and the rate (0, −|h|/r², 0) to 8ε relative: each
    component of r × v rounds by ≈ ε|r||v| = ε|h|/cos γ (flight-path angle γ, cos γ ≥ 0.6 for
    e ≤ 0.8), then a norm, r·r and a division add a rounding each — engine and test order
    them differently. On circular orbits |h|/r² is the mean motion √(μ/r³) (8ε: the oracle's
    COE2RV rounds the speed √(μ/p) and the rotation)."""
    rng = np.random.default_rng(3)
    for k in range(200):
        circular = k % 2 == 0
        e = 0.0 if circular else rng.uniform(0.01, 0.8)
        p = rng.uniform(6.7e6, 4.2e7)
        r, v = map(np.array, oracle.coe_to_rv(MU, p, e, rng.uniform(0.01, 3.1), *rng.uniform(0, 2 * np.pi, 3)))
        s = dynbody.lvlh_frame_state(r, v)
        t = s.matrix
        h = np.cross(r, v)
        assert np.max(np.abs(t[2] + r / np.linalg.norm(r))) <= 4 * EPS
        assert np.max(np.abs(t[1] + h / np.linalg.norm(h))) <= 4 * EPS
        assert np.max(np.abs(t[0] - np.cross(t[1], t[2]))) <= 4 * EPS
        rate = np.linalg.norm(h) / np.dot(r, r)
        assert s.ang_vel[0] == 0.0 and s.ang_vel[2] == 0.0
        assert abs(s.ang_vel[1] + rate) <= 8 * EPS * rate
        assert np.array_equal(s.position, r) and np.array_equal(s.velocity, v)
        if circular:
            assert np.max(np.abs(t[0] - v / np.linalg.norm(v))) <= 4 * EPS
            assert abs(rate - math.sqrt(MU / np.linalg.norm(r) ** 3)) <= 8 * EPS * rate


def test_lvlh_rate_is_the_derivative_of_the_attitude():
    """ω from central differences of T_inertial_LVLH along a Keplerian orbit, [ω]× = −Ṫ Tᵀ
    (ω in LVLH axes): steps of δν = 1e-5 rad (dt = δν r²/|h|) leave a truncation error
    O(δν²) ≈ 1e-10 and a round-off ≈ ε/δν ≈ 2e-11 relative to |ω|: 1e-8 of |ω|. With an
    out-of-plane acceleration a the third component is −r (a·ĥ)/|h| (the exact formula,
    evaluated in another order: ĥ, a·ĥ and two divisions; a·ĥ, a sum of three products that
    may cancel, carries an absolute round-off of a few ε|a|, hence 16ε·r|a|/|h|)."""
    rng = np.random.default_rng(9)
    for _ in range(50):
        p, e, i = rng.uniform(6.7e6, 3e7), rng.uniform(0.0, 0.7), rng.uniform(0.1, 3.0)
        raan, w, nu = rng.uniform(0, 2 * np.pi, 3)
        state = lambda anomaly: tuple(map(np.array, oracle.coe_to_rv(MU, p, e, i, raan, w, anomaly)))  # noqa: E731
        r, v = state(nu)
        h = np.linalg.norm(np.cross(r, v))
        d = 1e-5
        dt = 2.0 * d * np.dot(r, r) / h
        t_plus = dynbody.lvlh_frame_state(*state(nu + d)).matrix
        t_minus = dynbody.lvlh_frame_state(*state(nu - d)).matrix
        s = dynbody.lvlh_frame_state(r, v)
        skew = -((t_plus - t_minus) / dt) @ s.matrix.T
        omega = np.array([skew[2, 1], skew[0, 2], skew[1, 0]])
        assert np.linalg.norm(omega - s.ang_vel) <= 1e-8 * np.linalg.norm(s.ang_vel)
        a = rng.normal(size=3)
        s = dynbody.lvlh_frame_state(r, v, acceleration=a)
        h_vec = np.cross(r, v)
        expected = -np.linalg.norm(r) * np.dot(a, h_vec / h) / h
        assert abs(s.ang_vel[2] - expected) <= 16 * EPS * np.linalg.norm(r) * np.linalg.norm(a) / h
        assert abs(s.ang_vel[1] + h / np.dot(r, r)) <= 8 * EPS * h / np.dot(r, r)


def test_lvlh_errors():
    with pytest.raises(dynbody.InvalidValueError, match="r x v"):
        dynbody.lvlh_frame_state([7e6, 0, 0], [1e3, 0, 0])
    with pytest.raises(dynbody.InvalidValueError, match="non-zero"):
        dynbody.lvlh_frame_state([0, 0, 0], [0, 7e3, 0])
    with pytest.raises(dynbody.NonFiniteError):
        dynbody.lvlh_frame_state([7e6, 0, 0], [0, 7e3, 0], acceleration=[math.nan, 0, 0])
    with pytest.raises(dynbody.InvalidValueError, match="acceleration"):
        dynbody.lvlh_frame_state([7e6, 0, 0], [0, 7e3, 0], acceleration=[0, 0])
