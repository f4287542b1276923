"""An independent integration of a point-mass orbit with cannonball drag in the
exponential atmosphere, in plain Python floats, sharing no code with the engine: the oracle
of the verification case ``drag_decay``.

Physics (each written here from its reference): two-body gravity ``−μ r/|r|³``; drag
``−½ ρ (C_D A/m) |v_rel| v_rel`` with the air co-rotating with the Earth about the z axis of
the inertial frame at the rate ω (``v_rel = v − ω ẑ × r``, Vallado eq. 8-28); ρ from
Vallado's Table 8-4 (*Fundamentals of Astrodynamics and Applications*, 4th ed.) at the height
above the WGS-84 ellipsoid, which depends only on the distance from the axis and on z
(Bowring's method, iterated to 1e-9 m). Integration: the classical fourth-order Runge–Kutta
method at a fixed step.

Units: m, m/s, s.
"""

from __future__ import annotations

import math

# Vallado Table 8-4: base altitude (km), density at the base (kg/m³), scale height (km).
VALLADO_TABLE_8_4 = (
    (0.0, 1.225, 7.249),
    (25.0, 3.899e-2, 6.349),
    (30.0, 1.774e-2, 6.682),
    (40.0, 3.972e-3, 7.554),
    (50.0, 1.057e-3, 8.382),
    (60.0, 3.206e-4, 7.714),
    (70.0, 8.770e-5, 6.549),
    (80.0, 1.905e-5, 5.799),
    (90.0, 3.396e-6, 5.382),
    (100.0, 5.297e-7, 5.877),
    (110.0, 9.661e-8, 7.263),
    (120.0, 2.438e-8, 9.473),
    (130.0, 8.484e-9, 12.636),
    (140.0, 3.845e-9, 16.149),
    (150.0, 2.070e-9, 22.523),
    (180.0, 5.464e-10, 29.740),
    (200.0, 2.789e-10, 37.105),
    (250.0, 7.248e-11, 45.546),
    (300.0, 2.418e-11, 53.628),
    (350.0, 9.518e-12, 53.298),
    (400.0, 3.725e-12, 58.515),
    (450.0, 1.585e-12, 60.828),
    (500.0, 6.967e-13, 63.822),
    (600.0, 1.454e-13, 71.835),
    (700.0, 3.614e-14, 88.667),
    (800.0, 1.170e-14, 124.64),
    (900.0, 5.245e-15, 181.05),
    (1000.0, 3.019e-15, 268.00),
)

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563


def density(height):
    """Vallado's exponential atmosphere at ``height`` m above the ellipsoid."""
    h_km = height / 1000.0
    base, rho0, scale = VALLADO_TABLE_8_4[0]
    for row in VALLADO_TABLE_8_4:
        if row[0] <= h_km:
            base, rho0, scale = row
    return rho0 * math.exp(-(h_km - base) / scale)


def height_above_wgs84(x, y, z):
    """Geodetic height (m) by Bowring's iteration on the reduced latitude."""
    a, f = WGS84_A, WGS84_F
    b = a * (1.0 - f)
    e2 = f * (2.0 - f)
    ep2 = e2 / (1.0 - e2)
    p = math.hypot(x, y)
    beta = math.atan2(z, (1.0 - f) * p)
    lat = 0.0
    for _ in range(10):
        lat_new = math.atan2(z + ep2 * b * math.sin(beta) ** 3, p - e2 * a * math.cos(beta) ** 3)
        beta_new = math.atan((1.0 - f) * math.tan(lat_new))
        done = abs(lat_new - lat) < 1e-15
        lat, beta = lat_new, beta_new
        if done:
            break
    n = a / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
    if abs(lat) < math.radians(80.0):
        return p / math.cos(lat) - n
    return z / math.sin(lat) - n * (1.0 - e2)


def derivative(state, mu, ballistic, omega):
    """(ṙ, v̇) for ``state`` = (x, y, z, vx, vy, vz); ``ballistic`` = C_D A / m (m²/kg)."""
    x, y, z, vx, vy, vz = state
    r2 = x * x + y * y + z * z
    r3 = r2 * math.sqrt(r2)
    wx, wy = vx + omega * y, vy - omega * x  # v − ω ẑ × r
    speed = math.sqrt(wx * wx + wy * wy + vz * vz)
    k = -0.5 * density(height_above_wgs84(x, y, z)) * ballistic * speed
    return (
        vx,
        vy,
        vz,
        -mu * x / r3 + k * wx,
        -mu * y / r3 + k * wy,
        -mu * z / r3 + k * vz,
    )


def propagate(state, mu, ballistic, omega, duration, step):
    """The state after ``duration`` s by RK4 with ``step`` s (duration a multiple of it)."""
    n = round(duration / step)
    s = tuple(state)
    h = step
    for _ in range(n):
        k1 = derivative(s, mu, ballistic, omega)
        k2 = derivative(tuple(a + 0.5 * h * b for a, b in zip(s, k1)), mu, ballistic, omega)
        k3 = derivative(tuple(a + 0.5 * h * b for a, b in zip(s, k2)), mu, ballistic, omega)
        k4 = derivative(tuple(a + h * b for a, b in zip(s, k3)), mu, ballistic, omega)
        s = tuple(a + h / 6.0 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4))
    return s


def semi_major_axis(state, mu):
    x, y, z, vx, vy, vz = state
    r = math.sqrt(x * x + y * y + z * z)
    v2 = vx * vx + vy * vy + vz * vz
    return 1.0 / (2.0 / r - v2 / mu)
