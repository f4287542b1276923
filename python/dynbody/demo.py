"""The reference-frame demonstration run by ``python -m dynbody demo`` (``make demo``).

It builds a small JEOD-like frame tree and prints real relative states computed by the
engine::

    SSB (inertial root)
    └── Earth.inertial (inertial; ~1 AU from the SSB, moving ~29.78 km/s)
        ├── Earth.pfix (turning about z at 7.2921159e-5 rad/s; attitude = Earth rotation angle)
        │   └── site.houston (fixed on the ground, east-north-up axes)
        └── station.structure (400 km circular orbit, yaw_pitch_roll attitude, small body rate)
            └── station.antenna (offset ~10 m, rotated 30 deg, slewing)

and ends with a self-check: the antenna's state relative to the SSB, composed *by hand*
(numpy, the textbook formulas) from two engine states through an intermediate frame, must
agree with the engine's direct answer to ~1e-12 (relative). The demo returns False, and the
command exits with 1, if it does not.

Simplifications, stated so the numbers are read for what they are: spherical Earth of
equatorial radius, Earth.pfix = rotation by the Earth rotation angle only (no precession,
nutation or polar motion; UT1 taken as UTC), heliocentric position and velocity of round
values. The frame algebra itself is exact.
"""

from __future__ import annotations

import math

import numpy as np

from . import (
    Epoch,
    FrameTree,
    SimClock,
    euler_from_matrix,
    left_quaternion_from_axis_angle,
    matrix_from_euler,
    matrix_from_left_quaternion,
)

DEFAULT_EPOCH = "2026-12-12T00:00:00 UTC"

AU = 1.495978707e11  # m
EARTH_ORBITAL_SPEED = 29_780.0  # m/s
EARTH_RATE = 7.2921159e-5  # rad/s, JEOD's Earth rotation rate
EARTH_RADIUS = 6_378_137.0  # m, WGS-84 equatorial (used as a sphere here)
EARTH_MU = 3.986004418e14  # m^3/s^2
ALTITUDE = 400e3  # m
INCLINATION = math.radians(51.64)
ARG_OF_LATITUDE = math.radians(40.0)
STATION_YPR_DEG = (30.0, -10.0, 5.0)  # yaw, pitch, roll
STATION_RATE = (1.0e-4, -1.13e-3, 2.0e-4)  # rad/s, body axes
ANTENNA_OFFSET = (10.0, 0.0, -1.5)  # m, station structure axes
SITE_LAT, SITE_LON = math.radians(29.5593), math.radians(-95.0900)  # Houston

#: Relative agreement required of the self-check (f64 round-off through ~6 compositions
#: is ~1e-15; 1e-12 leaves three orders of margin and still catches any wrong term).
SELF_CHECK_TOLERANCE = 1e-12


def _leap_seconds(epoch: Epoch) -> float:
    """TAI − UTC (s) at ``epoch``: the same clock reading taken as UTC and as TAI."""
    text = epoch.iso("UTC").removesuffix(" UTC")
    return Epoch(text + " UTC").tai_seconds() - Epoch(text + " TAI").tai_seconds()


def earth_rotation_angle(epoch: Epoch) -> float:
    """IERS 2000 Earth rotation angle (rad, in [0, 2π)) with UT1 taken as UTC."""
    j2000 = Epoch("2000-01-01T12:00:00 UTC")
    utc_seconds = (epoch.tai_seconds() - j2000.tai_seconds()) - (_leap_seconds(epoch) - _leap_seconds(j2000))
    days = utc_seconds / 86_400.0
    turns = 0.7790572732640 + 1.00273781191135448 * days
    return 2.0 * math.pi * (turns % 1.0)


def build_tree(epoch: Epoch) -> FrameTree:
    """The demo's frame tree at ``epoch``."""
    tree = FrameTree()
    tree.add_frame("SSB", inertial=True)
    tree.add_frame("Earth.inertial", "SSB", inertial=True)
    tree.set_state("Earth.inertial", position=[AU, 0.0, 0.0], velocity=[0.0, EARTH_ORBITAL_SPEED, 0.0])

    tree.add_frame("Earth.pfix", "Earth.inertial")
    tree.set_state(
        "Earth.pfix",
        quaternion=left_quaternion_from_axis_angle([0.0, 0.0, 1.0], earth_rotation_angle(epoch)),
        ang_vel=[0.0, 0.0, EARTH_RATE],
    )

    # A ground site with east-north-up axes: the rows of T_pfix_site are its axes in pfix.
    tree.add_frame("site.houston", "Earth.pfix")
    cl, sl, co, so = math.cos(SITE_LAT), math.sin(SITE_LAT), math.cos(SITE_LON), math.sin(SITE_LON)
    up = np.array([cl * co, cl * so, sl])
    east = np.array([-so, co, 0.0])
    north = np.cross(up, east)
    tree.set_state("site.houston", position=EARTH_RADIUS * up, matrix=np.array([east, north, up]))

    # A circular orbit: position and velocity in Earth.inertial axes.
    radius = EARTH_RADIUS + ALTITUDE
    speed = math.sqrt(EARTH_MU / radius)
    cu, su, ci, si = (
        math.cos(ARG_OF_LATITUDE),
        math.sin(ARG_OF_LATITUDE),
        math.cos(INCLINATION),
        math.sin(INCLINATION),
    )
    tree.add_frame("station.structure", "Earth.inertial")
    tree.set_state(
        "station.structure",
        position=radius * np.array([cu, su * ci, su * si]),
        velocity=speed * np.array([-su, cu * ci, cu * si]),
        matrix=matrix_from_euler("yaw_pitch_roll", np.radians(STATION_YPR_DEG)),
        ang_vel=STATION_RATE,
    )

    tree.add_frame("station.antenna", "station.structure")
    tree.set_state(
        "station.antenna",
        position=ANTENNA_OFFSET,
        quaternion=left_quaternion_from_axis_angle([0.0, 1.0, 0.0], math.radians(30.0)),
        ang_vel=[0.0, 0.0, 0.01],
    )
    return tree


def compose(b_in_a, c_in_b):
    """C relative to A from B relative to A and C relative to B, written out by hand:
    r_AC = r_AB + T_ABᵀ r_BC, v_AC = v_AB + T_ABᵀ (v_BC + ω_AB × r_BC), T_AC = T_BC T_AB,
    ω_AC = T_BC ω_AB + ω_BC. States are (position, velocity, matrix, ang_vel) tuples."""
    r_ab, v_ab, t_ab, w_ab = b_in_a
    r_bc, v_bc, t_bc, w_bc = c_in_b
    return (
        r_ab + t_ab.T @ r_bc,
        v_ab + t_ab.T @ (v_bc + np.cross(w_ab, r_bc)),
        t_bc @ t_ab,
        t_bc @ w_ab + w_bc,
    )


def _tuple(state):
    return (state.position, state.velocity, state.matrix, state.ang_vel)


def _v(x, fmt="{:+.6e}") -> str:
    return "[" + ", ".join(fmt.format(c) for c in x) + "]"


def run(epoch_text: str = DEFAULT_EPOCH) -> bool:
    """Prints the demonstration; returns whether the self-check passed."""
    epoch = Epoch(epoch_text)
    tree = build_tree(epoch)
    p = print

    p(f"dynbody reference-frame demo — epoch {epoch.iso('UTC')}")
    p(f"  = {epoch.iso('TAI')} = {epoch.iso('TT')} = {epoch.iso('TDB')}")
    p(
        f"  ET = {epoch.et_seconds():.6f} s past J2000; Earth rotation angle "
        f"{math.degrees(earth_rotation_angle(epoch)):.6f} deg (UT1 = UTC)"
    )
    p(f"frame tree ({len(tree)} frames):")
    for name in tree.names():
        depth, parent = 0, tree.parent(name)
        while parent is not None:
            depth, parent = depth + 1, tree.parent(parent)
        p(f"  {'  ' * depth}{name}{'  (inertial)' if tree.is_inertial(name) else ''}")

    s = tree.relative_state("station.antenna", "Earth.pfix")
    p("station.antenna relative to Earth.pfix (pfix axes):")
    p(f"  r = {_v(s.position)} m   altitude {np.linalg.norm(s.position) - EARTH_RADIUS:.3f} m")
    p(f"  v = {_v(s.velocity)} m/s |v| = {np.linalg.norm(s.velocity):.6f} m/s")

    s = tree.relative_state("station.antenna", "site.houston")
    r = s.position
    elevation = math.degrees(math.asin(r[2] / np.linalg.norm(r)))
    azimuth = math.degrees(math.atan2(r[0], r[1])) % 360.0
    p("station.antenna relative to site.houston (east-north-up axes):")
    p(f"  r = {_v(r)} m   range {np.linalg.norm(r):.3f} m")
    p(
        f"  azimuth {azimuth:.6f} deg, elevation {elevation:+.6f} deg; range rate "
        f"{np.dot(r, s.velocity) / np.linalg.norm(r):+.6f} m/s"
    )

    s = tree.relative_state("station.antenna", "SSB")
    p("station.antenna relative to SSB (SSB axes):")
    p(f"  r = {_v(s.position)} m")
    p(f"  v = {_v(s.velocity)} m/s |v| = {np.linalg.norm(s.velocity):.6f} m/s")

    # The omega x r transport: velocity seen in Earth.inertial vs seen in the rotating Earth.pfix.
    s_i = tree.relative_state("station.antenna", "Earth.inertial")
    s_p = tree.relative_state("station.antenna", "Earth.pfix")
    pfix = tree.state("Earth.pfix")
    w_i = pfix.matrix.T @ pfix.ang_vel  # Earth's rate in Earth.inertial axes
    transport = np.cross(w_i, s_i.position)
    rebuilt = pfix.matrix.T @ s_p.velocity + transport
    p("omega x r transport (Earth.inertial axes), v_I = T_IPᵀ v_P + ω_E × r_I:")
    p(f"  v_I = {_v(s_i.velocity)} m/s |v_I| = {np.linalg.norm(s_i.velocity):.6f} m/s")
    p(f"  ω_E × r_I = {_v(transport)} m/s |.| = {np.linalg.norm(transport):.6f} m/s")
    p(f"  |T_IPᵀ v_P + ω_E × r_I − v_I| = {np.linalg.norm(rebuilt - s_i.velocity):.3e} m/s")
    s_a = tree.relative_state("station.antenna", "station.structure")
    s_ai = tree.relative_state("station.antenna", "Earth.inertial")
    s_si = tree.relative_state("station.structure", "Earth.inertial")
    p(
        f"  body-rate lever arm: |v_antenna − v_structure| = "
        f"{np.linalg.norm(s_ai.velocity - s_si.velocity):.6f} m/s (offset {np.linalg.norm(s_a.position):.3f} m)"
    )

    q = tree.state("station.structure").quaternion
    ypr = np.degrees(euler_from_matrix("yaw_pitch_roll", matrix_from_left_quaternion(q)))
    p(f"station.structure left quaternion (scalar first, unitless) {_v(q, '{:+.10f}')}")
    p(f"  yaw_pitch_roll back from it: {_v(ypr, '{:+.9f}')} deg (set: {list(STATION_YPR_DEG)} deg)")
    ypr = np.degrees(euler_from_matrix("yaw_pitch_roll", tree.relative_state("station.antenna", "Earth.pfix").matrix))
    p(f"station.antenna attitude in Earth.pfix, yaw_pitch_roll: {_v(ypr, '{:+.6f}')} deg")

    clock = SimClock(epoch)
    for _ in range(54_000):
        clock.advance(0.1)
    p(f"SimClock: 54000 steps of 0.1 s = {clock.elapsed_nanoseconds} ns exactly; now {clock.now().iso('UTC')}")

    # Self-check: SSB->antenna composed by hand through site.houston (a frame on another branch,
    # so the engine's direct answer goes through a different path) vs the engine's direct answer.
    direct = _tuple(tree.relative_state("station.antenna", "SSB"))
    by_hand = compose(
        _tuple(tree.relative_state("site.houston", "SSB")),
        _tuple(tree.relative_state("station.antenna", "site.houston")),
    )
    errors = [
        np.linalg.norm(by_hand[0] - direct[0]) / np.linalg.norm(direct[0]),
        np.linalg.norm(by_hand[1] - direct[1]) / np.linalg.norm(direct[1]),
        np.abs(by_hand[2] - direct[2]).max(),
        np.linalg.norm(by_hand[3] - direct[3]) / np.linalg.norm(direct[3]),
    ]
    ok = max(errors) < SELF_CHECK_TOLERANCE
    p("self-check: compose(SSB->site.houston, site.houston->station.antenna) vs SSB->station.antenna:")
    p(
        f"  relative error r {errors[0]:.1e}, v {errors[1]:.1e}, T {errors[2]:.1e}, ω {errors[3]:.1e} "
        f"(limit {SELF_CHECK_TOLERANCE:.0e}): {'PASS' if ok else 'FAIL'}"
    )
    return ok
