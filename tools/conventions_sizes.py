"""Measures the size of each difference between dynbody's default conventions and JEOD's
(``[simulation] conventions = "jeod"``) on the ISS's orbit, for the table in
``docs/conventions.md`` ("Default and JEOD conventions"). Run: ``.venv/bin/python
tools/conventions_sizes.py`` (needs the built package and its data packages).
"""

from __future__ import annotations

import math

import dynbody
import erfa
import numpy as np

ISS_RADIUS = 6_778_137.0  # m (a 400 km orbit)
ISS_ELEMENTS = {
    "semi_major_axis": ISS_RADIUS,
    "eccentricity": 0.0005,
    "inclination": math.radians(51.64),
    "raan": math.radians(45.0),
    "arg_periapsis": math.radians(30.0),
    "mean_anomaly": math.radians(10.0),
}
EPOCH_JD = (2461192.5, 0.0)  # 2026-06-01 TT


def angle(a, b):
    d = a @ b.T
    return float(np.linalg.norm([d[2, 1] - d[1, 2], d[0, 2] - d[2, 0], d[1, 0] - d[0, 1]]) / 2.0)


def earth_orientation():
    eop = dynbody.EopTable("finals2000A.all")
    rows = {}
    full_new = dynbody.EarthOrientation("iau2006", eop).matrix(*EPOCH_JD)[0]
    full_old = dynbody.EarthOrientation("iau76_80", eop, equation_of_equinoxes="iau1982").matrix(*EPOCH_JD)[0]
    rows["IAU 2006/2000A vs IAU 1976/1980 (with EOP)"] = angle(full_new, full_old)
    bare_new = dynbody.EarthOrientation("iau2006", eop, polar_motion=False, pole_offsets=False).matrix(*EPOCH_JD)[0]
    bare_old = dynbody.EarthOrientation(
        "iau76_80", eop, polar_motion=False, pole_offsets=False, equation_of_equinoxes="iau1982"
    ).matrix(*EPOCH_JD)[0]
    rows["the same without polar motion and pole offsets"] = angle(bare_new, bare_old)
    eq94 = dynbody.EarthOrientation("iau76_80", eop).matrix(*EPOCH_JD)[0]
    rows["equation of the equinoxes IAU 1994 vs 1982"] = angle(eq94, full_old)
    return rows


def elements_velocity():
    mu = 3.986004418e14
    r, _ = dynbody.state_from_elements(2, ISS_ELEMENTS, mu)
    omega = np.array([0.0, 0.0, 7.292115146706979e-5])
    return float(np.linalg.norm(np.cross(omega, r)))


def utc_before_1972():
    official = erfa.dat(1968, 12, 21, 0.5)
    seconds = 10.0 - official
    return seconds, seconds * 7.292115146706979e-5 * ISS_RADIUS


def attitude_lag():
    """RK4 on the quaternion components at ω = 1 rad/s, h = 0.01 s for 100 s, against the exact
    rotation; the Lie-group RK4 is exact to round-off."""
    out = {}
    for mode in ("components", "lie_group"):
        w = dynbody.World()
        w.add_frame("inertial", inertial=True)
        w.add_body(
            "spinner", integration_frame="inertial", mass=1.0, center_of_mass=[0, 0, 0], principal_moments=[1, 1, 1]
        )
        w.set_position("spinner", "spinner.composite_body", [0.0, 0.0, 0.0])
        w.set_velocity("spinner", "spinner.composite_body", [0.0, 0.0, 0.0])
        w.set_attitude("spinner", "spinner.composite_body", quaternion=[1.0, 0.0, 0.0, 0.0])
        w.set_attitude_rate("spinner", "spinner.composite_body", [0.0, 0.0, 1.0])
        w.attitude_integration = mode
        w.run(100.0, 0.01)
        t = w.relative_state("spinner.composite_body", "inertial").matrix
        c, s = math.cos(100.0), math.sin(100.0)
        exact = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
        out[mode] = angle(t, exact)
    return out


SCENARIO = """
[simulation]
epoch = "2026-06-01T00:00:00 TT"
duration = 5400.0
step = 60.0
ephemeris_update = "{update}"

[environment]
ephemeris = "de421.bsp"
[[environment.planets]]
name = "Earth"
[[environment.planets]]
name = "Moon"
[[environment.planets]]
name = "Sun"

[[bodies]]
name = "iss"
integration_frame = "Earth.inertial"
mass = 4.2e5
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0e8, 1.2e8, 1.6e8]
gravity = [{{ source = "Earth" }}, {{ source = "Moon" }}, {{ source = "Sun" }}]

[[initializers]]
body = "iss"
reference = "Earth.inertial"
elements = {{ set = 2, semi_major_axis = 6778137.0, eccentricity = 0.0005, inclination_deg = 51.64, raan_deg = 45.0, arg_periapsis_deg = 30.0, mean_anomaly_deg = 10.0 }}

[[initializers]]
body = "iss"
reference = "Earth.inertial"
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.0]
"""


def ephemeris_update(tmp):
    """Position difference (m) after one ISS orbit (5400 s, RK4 at 60 s) with the Sun and
    the Moon at every stage or held over each step."""
    ends = {}
    for update in ("per_stage", "per_step"):
        path = tmp / f"{update}.toml"
        path.write_text(SCENARIO.format(update=update))
        sim = dynbody.load_scenario(path)
        sim.run()
        ends[update] = sim.world.relative_state("iss.composite_body", "Earth.inertial").position
    return float(np.linalg.norm(ends["per_stage"] - ends["per_step"]))


def main():
    import pathlib
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        print(f"ephemeris per_stage vs per_step, one ISS orbit at 60 s: {ephemeris_update(pathlib.Path(tmp)):.3e} m")
    for name, value in earth_orientation().items():
        print(f"{name}: {value:.3e} rad = {value * ISS_RADIUS:.3g} m at the ISS's radius")
    print(f"elements in Earth.pfix, inertial vs relative velocity: |ω × r| = {elements_velocity():.1f} m/s")
    seconds, metres = utc_before_1972()
    print(f"UTC 1968-12-21: JEOD 10 s vs ERFA: {seconds:.3f} s = {metres:.0f} m of Earth rotation at the ISS")
    lag = attitude_lag()
    print(
        f"attitude after 100 s at 1 rad/s, h = 0.01 s: components {lag['components']:.3e} rad, "
        f"lie_group {lag['lie_group']:.3e} rad"
    )


if __name__ == "__main__":
    main()
