"""Spec Test DynBody_1 (state initialization): JEOD's state-initialization runs, with the
vehicles and numbers of ``scenarios/vv/state_init.toml`` (written by
``tools/generate_vv.py``) and the limits of ``vv/state_init.md``.

A station-like target is initialized by orbital elements (set 2) and an attitude relative
to Earth.inertial; 25 chasers are initialized in every class: translational, rotational and
full states of a composite_body, structure or vehicle point relative to Earth.inertial,
Earth.pfix (a rotating frame: ω × r; elements relative to it are, as in JEOD, an inertial
orbit expressed in its axes), the target's frames and docking point, the target's
LVLH frame, the NED frame of a site on a WGS-84 and on a spherical Earth, another chaser;
and orbital element sets 1–6, 10 and 11 (elliptic, near-equatorial, hyperbolic,
retrograde) relative to Earth.inertial and Earth.pfix. The chasers come first in the file:
the engine's staged passes must resolve the dependencies whatever the order.

After loading, every initializer is *rebuilt* here from the World's states with formulas
of this module (numpy; the LVLH and NED frames and the element sets computed
independently — ``_orbit_oracle`` for the elements) and compared with its input:

- position ≤ 1 mm and velocity ≤ 0.01 mm/s per component (JEOD: 1e-5 m and 1e-7 m/s for
  elements, 1e-9 m for Cartesian inputs);
- attitude ≤ 1e-12 deg (the angle of the rotation between the input and the rebuilt
  attitude) and rate ≤ 1e-14 deg/s per component.

Each metric is named ``<initializer>.<quantity>``.
"""

from __future__ import annotations

import math
import tomllib

import numpy as np

from . import CaseResult, Metric, scenario_file
from ._orbit_oracle import state_from_set
from .torque_free import transformation_matrices

NAME = "state_init"
DESCRIPTION = (
    "spec Test DynBody_1: 42 initializers (frames, points, rotating frames, LVLH, NED, element sets "
    "1-6/10/11) rebuilt from the initialized states"
)
SCENARIO = "state_init.toml"

POSITION_LIMIT = 1e-3  # m per component
VELOCITY_LIMIT = 1e-5  # m/s per component
ATTITUDE_LIMIT = 1e-12  # deg
RATE_LIMIT = 1e-14  # deg/s per component

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
EARTH_RADIUS = 6378137.0  # the equatorial radius altitudes are measured from (WGS-84 a)

SET_FIELDS = {
    1: ["semi_major_axis", "eccentricity", "inclination_deg", "raan_deg", "arg_periapsis_deg", "time_since_periapsis"],
    2: ["semi_major_axis", "eccentricity", "inclination_deg", "raan_deg", "arg_periapsis_deg", "mean_anomaly_deg"],
    3: ["semi_latus_rectum", "eccentricity", "inclination_deg", "raan_deg", "arg_periapsis_deg", "true_anomaly_deg"],
    4: [
        "inclination_deg",
        "raan_deg",
        "periapsis_altitude",
        "apoapsis_altitude",
        "arg_periapsis_deg",
        "true_anomaly_deg",
    ],
    5: [
        "inclination_deg",
        "raan_deg",
        "periapsis_altitude",
        "apoapsis_altitude",
        "arg_periapsis_deg",
        "time_since_periapsis",
    ],
    6: ["semi_major_axis", "inclination_deg", "raan_deg", "arg_latitude_deg", "radius", "radial_velocity"],
    10: ["semi_major_axis", "eccentricity", "inclination_deg", "true_anomaly_deg", "raan_deg", "arg_periapsis_deg"],
    11: [
        "apoapsis_altitude",
        "periapsis_altitude",
        "inclination_deg",
        "true_anomaly_deg",
        "raan_deg",
        "arg_periapsis_deg",
    ],
}

AXES = {"roll": 0, "pitch": 1, "yaw": 2}


def axis_matrix(axis: int, angle: float) -> np.ndarray:
    """The transformation matrix of a rotation by ``angle`` about ``axis`` (0 x, 1 y, 2 z)."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    t = np.eye(3)
    t[i, i], t[i, j], t[j, i], t[j, j] = c, s, -s, c
    return t


def attitude_matrix(spec: dict) -> np.ndarray:
    """T_reference_subject of a scenario attitude."""
    if "quaternion" in spec:
        q = np.array(spec["quaternion"], dtype=float)
        return transformation_matrices(q[None, :] / np.linalg.norm(q))[0]
    if "matrix" in spec:
        return np.array(spec["matrix"], dtype=float)
    names = spec["euler_sequence"].split("_")
    t = np.eye(3)
    for name, angle in zip(names, spec["euler_angles_deg"]):
        t = axis_matrix(AXES[name], math.radians(angle)) @ t
    return t


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (rad) of the rotation a·bᵀ, accurate near zero (from the skew part)."""
    d = a @ b.T
    skew = np.array([d[1, 2] - d[2, 1], d[2, 0] - d[0, 2], d[0, 1] - d[1, 0]]) / 2.0
    return math.atan2(np.linalg.norm(skew), (np.trace(d) - 1.0) / 2.0)


def relative_to(subject_state, frame_position, frame_velocity, frame_matrix, frame_rate):
    """The subject's state relative to a frame F, both given relative to a common parent P:
    F by (r, v, T_PF, ω_F in F axes), the subject as a FrameState relative to P."""
    r = frame_matrix @ (subject_state.position - frame_position)
    v = frame_matrix @ (subject_state.velocity - frame_velocity) - np.cross(frame_rate, r)
    t = subject_state.matrix @ frame_matrix.T
    w = subject_state.ang_vel - t @ frame_rate
    return r, v, t, w


def lvlh_of(world, vehicle: str, planet_frame: str):
    """JEOD's LVLH frame of ``vehicle`` relative to ``planet_frame``: z to the centre, y along
    −h, x = y × z; rate |h|/r² about −y."""
    s = world.relative_state(f"{vehicle}.composite_body", planet_frame)
    r, v = s.position, s.velocity
    h = np.cross(r, v)
    z = -r / np.linalg.norm(r)
    y = -h / np.linalg.norm(h)
    x = np.cross(y, z)
    rate = np.array([0.0, -np.linalg.norm(h) / np.dot(r, r), 0.0])
    return r, v, np.vstack([x, y, z]), rate


def ned_site(ned: dict):
    """Position (Earth.pfix) and T_pfix_NED of a site."""
    lat, lon, alt = math.radians(ned["latitude_deg"]), math.radians(ned["longitude_deg"]), ned["altitude"]
    if ned.get("shape", "wgs84") == "spherical":
        r = (EARTH_RADIUS + alt) * np.array(
            [math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)]
        )
    else:
        e2 = WGS84_F * (2.0 - WGS84_F)
        n = WGS84_A / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
        r = np.array(
            [
                (n + alt) * math.cos(lat) * math.cos(lon),
                (n + alt) * math.cos(lat) * math.sin(lon),
                (n * (1.0 - e2) + alt) * math.sin(lat),
            ]
        )
    t = np.array(
        [
            [-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)],
            [-math.sin(lon), math.cos(lon), 0.0],
            [-math.cos(lat) * math.cos(lon), -math.cos(lat) * math.sin(lon), -math.sin(lat)],
        ]
    )
    return r, t


def element_values(elements: dict) -> list[float]:
    """The six inputs of an element set in the set's order, angles in rad."""
    out = []
    for name in SET_FIELDS[elements["set"]]:
        value = float(elements[name])
        out.append(math.radians(value) if name.endswith("_deg") else value)
    return out


def rebuild(world, init: dict, mu: float):
    """(expected, found) pairs of the initializer: a dict quantity → (input, rebuilt)."""
    subject = f"{init['body']}.{init.get('frame', 'composite_body')}"
    if "lvlh" in init:
        frame = lvlh_of(world, init["lvlh"]["vehicle"], "Earth.inertial")
        r, v, t, w = relative_to(world.relative_state(subject, "Earth.inertial"), *frame)
    elif "ned" in init:
        site, t_pn = ned_site(init["ned"])
        r, v, t, w = relative_to(world.relative_state(subject, "Earth.pfix"), site, np.zeros(3), t_pn, np.zeros(3))
    else:
        s = world.relative_state(subject, init["reference"])
        r, v, t, w = s.position, s.velocity, s.matrix, s.ang_vel
    pairs = {}
    if "elements" in init:
        e = init["elements"]
        radius = e.get("planet_radius", EARTH_RADIUS)
        position, velocity = state_from_set(e["set"], element_values(e), mu, radius)
        if init.get("reference") == "Earth.pfix" and e.get("velocity", "inertial") == "inertial":
            # JEOD's meaning (issue 15, item 5): an inertial orbit expressed in the
            # planet-fixed axes at the epoch, no ω × r: the inertial state is (Tᵀ r, Tᵀ v),
            # T = T_inertial_pfix; compare in the fixed axes without the rotation term.
            pfix = world.relative_state("Earth.pfix", "Earth.inertial")
            s = world.relative_state(subject, "Earth.inertial")
            r, v = pfix.matrix @ s.position, pfix.matrix @ s.velocity
        pairs["position"] = (np.array(position), r)
        pairs["velocity"] = (np.array(velocity), v)
    if "position" in init:
        pairs["position"] = (np.array(init["position"], dtype=float), r)
        pairs["velocity"] = (np.array(init["velocity"], dtype=float), v)
    if "attitude" in init:
        pairs["attitude"] = (attitude_matrix(init["attitude"]), t)
        pairs["ang_vel"] = (np.array(init["ang_vel"], dtype=float), w)
    return pairs


def run() -> CaseResult:
    """Loads the scenario (which applies the initializers) and rebuilds every input."""
    import dynbody

    path = scenario_file(SCENARIO)
    with open(path, "rb") as f:
        spec = tomllib.load(f)
    sim = dynbody.load_scenario(path)
    world = sim.world
    mu = world.planet_mu("Earth")
    metrics = []
    for init in spec["initializers"]:
        name = init["name"]
        for quantity, (expected, found) in rebuild(world, init, mu).items():
            if quantity == "position":
                metrics.append(
                    Metric.at_most(f"{name}.position", float(np.max(np.abs(found - expected))), POSITION_LIMIT)
                )
            elif quantity == "velocity":
                metrics.append(
                    Metric.at_most(f"{name}.velocity", float(np.max(np.abs(found - expected))), VELOCITY_LIMIT)
                )
            elif quantity == "attitude":
                metrics.append(
                    Metric.at_most(f"{name}.attitude", math.degrees(rotation_angle(found, expected)), ATTITUDE_LIMIT)
                )
            else:
                metrics.append(
                    Metric.at_most(f"{name}.ang_vel", float(np.degrees(np.max(np.abs(found - expected)))), RATE_LIMIT)
                )
    return CaseResult(NAME, metrics)
