#!/usr/bin/env python3
"""Writes the verification scenarios whose inputs are formulas (JEOD's own runs,
../shared/vv/*.md) with the numbers computed here, so the TOML holds exact values.

    python3 tools/generate_vv.py        # rewrites scenarios/vv/force_torque.toml and state_init.toml

The checks are in python/dynbody/verify/; they derive the expected values themselves.
"""

import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def force_torque_constants():
    """The constants of vv/force_torque.md (spec Test DynBody_3)."""
    r1, rho1, lam, r2, rho2 = 5.0, 36.8, 41.0 / 23.0, 1.0, 1000.0
    m1 = 4.0 / 3.0 * math.pi * rho1 * lam * r1**3
    ixx1 = 0.2 * m1 * (1.0 + lam) * r1**2
    izz1 = 0.4 * m1 * lam * r1**2
    m2 = 4.0 / 3.0 * math.pi * rho2 * r2**3
    i2 = 0.4 * m2 * r2**2
    mass_c = m1 + m2
    zpos_2 = m1 / mass_c * (r1 + r2)
    izz_c = izz1 + i2
    f_c = mass_c * 1.0
    t_c = zpos_2 * f_c
    t_90 = izz_c * (0.5 * math.pi / 100.0)
    return dict(
        m1=m1,
        ixx1=ixx1,
        izz1=izz1,
        m2=m2,
        i2=i2,
        mass_c=mass_c,
        zpos_2=zpos_2,
        izz_c=izz_c,
        f_c=f_c,
        t_c=t_c,
        t_90=t_90,
    )


def vec(v):
    return "[" + ", ".join(repr(float(x)) for x in v) + "]"


def force_torque_toml():
    k = force_torque_constants()
    F, T, T90, m2 = k["f_c"], k["t_c"], k["t_90"], k["m2"]
    port = "{ matrix = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] }"
    axes = '{ euler_sequence = "yaw_pitch_roll", euler_angles_deg = [180.0, 0.0, 0.0] }'
    out = [
        "# Spec Test DynBody_3 (force/torque), JEOD's SIM_force_torque: inputs from",
        "# ../shared/vv/force_torque.md, numbers computed by tools/generate_vv.py (do not edit).",
        f"# F_c = {F!r} N, T_c = {T!r} N m, T_90 = {T90!r} N m.",
        "",
        "[simulation]",
        "duration = 80.0",
        "step = 0.01",
        'integrator = "rk4"',
        "# JEOD's conventions (docs/conventions.md): events on the step grid, planets held over a",
        "# step, attitude on the rotation group.",
        'conventions = "jeod"',
        'gravity = { kind = "none" }',
        "",
        "[[frames]]",
        'name = "central_point.inertial"',
        "inertial = true",
    ]
    bodies = [
        ("body1", k["m1"], [0.0, 0.0, 5.0], [k["ixx1"], k["ixx1"], k["izz1"]], [0.0, 0.0, 10.0]),
        ("body2", k["m2"], [0.0, 0.0, 1.0], [k["i2"]] * 3, [0.0, 0.0, 2.0]),
    ]
    for name, mass, com, moments, port_pos in bodies:
        out += [
            "",
            "[[bodies]]",
            f'name = "{name}"',
            'integration_frame = "central_point.inertial"',
            f"mass = {mass!r}",
            f"center_of_mass = {vec(com)}",
            f"principal_moments = {vec(moments)}",
            f"body_axes = {axes}",
            "  [[bodies.points]]",
            '  name = "port"',
            f"  position = {vec(port_pos)}",
            f"  orientation = {port}",
            "  vehicle_point = false",
        ]
    out += [
        "",
        "[[attachments]]",
        'child = "body2"',
        'parent = "body1"',
        'child_point = "port"',
        'parent_point = "port"',
        "",
        "[[states]]",
        'body = "body1"',
        'frame = "composite_body"',
        "position = [0.0, 0.0, 0.0]",
        "velocity = [0.0, 0.0, 0.0]",
        "",
        "[[states]]",
        'body = "body1"',
        'frame = "structure"',
        'attitude = { euler_sequence = "pitch_yaw_roll", euler_angles_deg = [180.0, 0.0, 0.0] }',
        "ang_vel = [0.0, 0.0, 0.0]",
    ]
    loads = [("body2", "effector", "force", 1), ("body2", "effector", "torque", 1)]
    loads += [("body2", "environmental", kind, n) for kind in ("force", "torque") for n in (1, 2)]
    loads += [("body2", "non_transmitted", kind, n) for kind in ("force", "torque") for n in (1, 2, 3)]
    loads += [("body1", "non_transmitted", "force", 1), ("body1", "non_transmitted", "torque", 1)]
    for body, category, kind, n in loads:
        out += [
            "",
            "[[loads]]",
            f'body = "{body}"',
            f'name = "{category}_{kind}_{n}"',
            f'category = "{category}"',
            f"{kind} = [0.0, 0.0, 0.0]",
        ]

    def ev(t, body, name, kind, value):
        return [
            "",
            "[[events]]",
            f"time = {float(t)!r}",
            f'set_load = {{ body = "{body}", name = "{name}", {kind} = {vec(value)} }}',
        ]

    def z(s):
        return [0.0, 0.0, s]

    e = []
    e += ev(1, "body2", "effector_force_1", "force", z(F))
    e += ev(2, "body2", "environmental_force_1", "force", z(F))
    e += ev(3, "body2", "environmental_force_2", "force", z(F))
    e += ev(4, "body2", "non_transmitted_force_1", "force", z(-F))
    e += ev(5, "body2", "non_transmitted_force_2", "force", z(-F))
    e += ev(6, "body2", "non_transmitted_force_3", "force", z(-F))
    e += ["", "[[events]]", "time = 7.0", 'detach = { child = "body2" }']
    e += ev(7, "body2", "effector_force_1", "force", z(0.0))
    e += ev(7, "body2", "non_transmitted_force_1", "force", z(-68.5 * m2))
    e += ev(8, "body2", "environmental_force_1", "force", z(0.0))
    e += ev(8, "body2", "environmental_force_2", "force", z(0.0))
    e += ev(8, "body2", "non_transmitted_force_1", "force", z(68.5 * m2))
    e += ev(8, "body2", "non_transmitted_force_2", "force", z(0.0))
    e += ev(8, "body2", "non_transmitted_force_3", "force", z(0.0))
    e += [
        "",
        "[[events]]",
        "time = 9.0",
        'attach = { child = "body2", parent = "body1", child_point = "port", parent_point = "port" }',
    ]
    e += ev(9, "body2", "non_transmitted_force_1", "force", z(0.0))
    e += ev(9, "body1", "non_transmitted_force_1", "force", z(3 * F))
    for t, s in [(19, 0.0), (21, -3 * F), (25, -2 * F), (26, -F), (27, 0.0)]:
        e += ev(t, "body1", "non_transmitted_force_1", "force", z(s))
    e += ev(30, "body2", "environmental_force_1", "force", [F, 0.0, 0.0])
    e += ev(30, "body1", "non_transmitted_torque_1", "torque", [0.0, T, 0.0])
    e += ev(30, "body2", "non_transmitted_torque_1", "torque", [0.0, T, 0.0])
    e += ev(32, "body2", "environmental_force_1", "force", [0.0, 0.0, 0.0])
    e += ev(32, "body1", "non_transmitted_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(32, "body2", "non_transmitted_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(32, "body2", "environmental_torque_1", "torque", [0.0, 0.0, T90])
    e += ev(42, "body2", "environmental_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(42, "body2", "effector_torque_1", "torque", [0.0, 0.0, -T90])
    e += ev(52, "body2", "effector_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(52, "body2", "environmental_force_1", "force", [0.0, F, 0.0])
    e += ev(52, "body1", "non_transmitted_torque_1", "torque", [T, 0.0, 0.0])
    e += ev(56, "body2", "environmental_force_1", "force", [0.0, 0.0, 0.0])
    e += ev(56, "body1", "non_transmitted_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(56, "body2", "environmental_torque_1", "torque", [T90, 0.0, 0.0])
    e += ev(66, "body2", "environmental_torque_1", "torque", [-T90, 0.0, 0.0])
    e += ev(76, "body2", "environmental_torque_1", "torque", [0.0, 0.0, 0.0])
    e += ev(76, "body1", "non_transmitted_force_1", "force", z(-F))
    e += ev(78, "body1", "non_transmitted_force_1", "force", z(0.0))
    out += e
    out += [
        "",
        "[recording]",
        "interval = 1.0",
        'variables = ["body1.composite_body.position", "body1.composite_body.velocity", "body1.composite_body.quaternion", "body1.composite_body.ang_vel", "body1.core_body.velocity", "body2.core_body.velocity"]',
    ]
    return "\n".join(out) + "\n"


# --- state_init (spec Test DynBody_1; ../shared/vv/state_init.md) ---------------------------

TARGET = "target"
CHASER_MASS = 8000.0


# (chaser, [initializer, ...]); each initializer: dict of TOML fields (without body).
# Listed before the target's own initializers on purpose: the staged passes must resolve
# dependencies on the target whatever the order.
def state_init_cases():
    def yaw_pitch_roll(a, b, c):
        return {"euler_sequence": "yaw_pitch_roll", "euler_angles_deg": [a, b, c]}

    def roll_pitch_yaw(a, b, c):
        return {"euler_sequence": "roll_pitch_yaw", "euler_angles_deg": [a, b, c]}

    quaternion = {"quaternion": [0.8, 0.1, -0.4, 0.4358898943540674]}
    matrix = {"matrix": [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]}
    lvlh = {"vehicle": TARGET, "planet": "Earth"}
    cape = {"planet": "Earth", "latitude_deg": 28.5, "longitude_deg": -80.6, "altitude": 400e3}
    inertial_rotation = {"reference": "Earth.inertial", "attitude": quaternion, "ang_vel": [1e-3, -2e-3, 5e-4]}
    cases = [
        (
            "c01_inertial_split",
            [
                {
                    "name": "c01_translational",
                    "frame": "composite_body",
                    "reference": "Earth.inertial",
                    "position": [-2.1e6, 6.2e6, 1.1e6],
                    "velocity": [-6.1e3, -2.3e3, 3.4e3],
                },
                {
                    "name": "c01_rotational",
                    "frame": "composite_body",
                    "reference": "Earth.inertial",
                    "attitude": yaw_pitch_roll(30.0, -10.0, 5.0),
                    "ang_vel": [0.01, 0.002, -0.003],
                },
            ],
        ),
        (
            "c02_inertial_structure",
            [
                {
                    "frame": "structure",
                    "reference": "Earth.inertial",
                    "position": [6.5e6, 1.2e6, -1.5e6],
                    "velocity": [-1.2e3, 7.4e3, 1.0e2],
                    "attitude": roll_pitch_yaw(-20.0, 45.0, 170.0),
                    "ang_vel": [0.0, 0.001, 0.0],
                }
            ],
        ),
        (
            "c03_inertial_point",
            [
                {
                    "frame": "probe",
                    "reference": "Earth.inertial",
                    "position": [0.0, -6.9e6, 5.0e5],
                    "velocity": [7.5e3, 0.0, 1.0e3],
                    "attitude": quaternion,
                    "ang_vel": [-0.004, 0.0, 0.02],
                }
            ],
        ),
        (
            "c04_pfix_composite",
            [
                {
                    "frame": "composite_body",
                    "reference": "Earth.pfix",
                    "position": [5.0e6, -4.0e6, 2.5e6],
                    "velocity": [3.0e3, 4.0e3, -5.0e3],
                    "attitude": matrix,
                    "ang_vel": [0.0, 0.0, -7.2921159e-5],
                }
            ],
        ),
        (
            "c05_pfix_structure_split",
            [
                {
                    "name": "c05_translational",
                    "frame": "structure",
                    "reference": "Earth.pfix",
                    "position": [1.0e6, 6.6e6, 1.0e6],
                    "velocity": [-7.0e3, 1.0e3, 2.0e3],
                },
                {
                    "name": "c05_rotational",
                    "frame": "structure",
                    "reference": "Earth.pfix",
                    "attitude": yaw_pitch_roll(-60.0, 20.0, 0.0),
                    "ang_vel": [0.003, 0.003, 0.003],
                },
            ],
        ),
        (
            "c06_target_composite",
            [
                {
                    "frame": "composite_body",
                    "reference": "target.composite_body",
                    "position": [-150.0, 20.0, 5.0],
                    "velocity": [0.1, -0.05, 0.02],
                    "attitude": yaw_pitch_roll(5.0, 0.0, -3.0),
                    "ang_vel": [0.0, 0.0, 0.001],
                }
            ],
        ),
        (
            "c07_target_structure",
            [
                {
                    "frame": "structure",
                    "reference": "target.structure",
                    "position": [0.0, -80.0, 30.0],
                    "velocity": [0.0, 0.2, 0.0],
                    "attitude": quaternion,
                    "ang_vel": [0.002, 0.0, 0.0],
                }
            ],
        ),
        (
            "c08_point_to_point",
            [
                {
                    "frame": "probe",
                    "reference": "target.dock",
                    "position": [0.0, 0.0, 10.0],
                    "velocity": [0.0, 0.0, -0.05],
                    "attitude": {"matrix": [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]},
                    "ang_vel": [0.0, 0.0, 0.0],
                }
            ],
        ),
        (
            "c09_lvlh_split",
            [
                {
                    "name": "c09_translational",
                    "frame": "composite_body",
                    "lvlh": lvlh,
                    "position": [-500.0, 0.0, 20.0],
                    "velocity": [0.0, 0.0, 0.1],
                },
                {
                    "name": "c09_rotational",
                    "frame": "composite_body",
                    "lvlh": lvlh,
                    "attitude": yaw_pitch_roll(0.0, 0.0, 0.0),
                    "ang_vel": [0.0, 0.0, 0.0],
                },
            ],
        ),
        (
            "c10_lvlh_full",
            [
                {
                    "frame": "structure",
                    "lvlh": lvlh,
                    "position": [300.0, 10.0, -40.0],
                    "velocity": [-0.2, 0.01, 0.03],
                    "attitude": yaw_pitch_roll(180.0, 10.0, 0.0),
                    "ang_vel": [0.0, -0.0011, 0.0],
                }
            ],
        ),
        (
            "c11_lvlh_point",
            [
                {
                    "frame": "probe",
                    "lvlh": lvlh,
                    "position": [-30.0, 0.0, 0.0],
                    "velocity": [0.05, 0.0, 0.0],
                    "attitude": quaternion,
                    "ang_vel": [0.0, 0.0, 0.0],
                }
            ],
        ),
        (
            "c12_ned_ellipsoid",
            [
                {
                    "frame": "composite_body",
                    "ned": dict(cape, shape="wgs84"),
                    "position": [100.0, 200.0, -50.0],
                    "velocity": [7.0e3, 1.0e3, 0.0],
                    "attitude": yaw_pitch_roll(90.0, 5.0, 0.0),
                    "ang_vel": [0.0, 0.0, 1e-3],
                }
            ],
        ),
        (
            "c13_ned_spherical_split",
            [
                {
                    "name": "c13_translational",
                    "frame": "structure",
                    "ned": dict(cape, shape="spherical"),
                    "position": [0.0, 0.0, -1.0e3],
                    "velocity": [-2.0e3, 6.5e3, 10.0],
                },
                {
                    "name": "c13_rotational",
                    "frame": "structure",
                    "ned": dict(cape, shape="spherical"),
                    "attitude": roll_pitch_yaw(0.0, 90.0, 0.0),
                    "ang_vel": [0.0, 0.0, 0.0],
                },
            ],
        ),
    ]
    element_cases = [
        (
            "c14_elements_set1",
            "Earth.inertial",
            {
                "set": 1,
                "semi_major_axis": 6.9e6,
                "eccentricity": 0.01,
                "inclination_deg": 51.6,
                "raan_deg": 120.0,
                "arg_periapsis_deg": 40.0,
                "time_since_periapsis": 1200.0,
            },
        ),
        (
            "c15_elements_set2",
            "Earth.inertial",
            {
                "set": 2,
                "semi_major_axis": 7.2e6,
                "eccentricity": 0.05,
                "inclination_deg": 98.2,
                "raan_deg": 300.0,
                "arg_periapsis_deg": 270.0,
                "mean_anomaly_deg": 33.0,
            },
        ),
        (
            "c16_elements_set3",
            "Earth.inertial",
            {
                "set": 3,
                "semi_latus_rectum": 1.1e7,
                "eccentricity": 0.7,
                "inclination_deg": 28.5,
                "raan_deg": 10.0,
                "arg_periapsis_deg": 180.0,
                "true_anomaly_deg": 100.0,
            },
        ),
        (
            "c17_elements_set4",
            "Earth.inertial",
            {
                "set": 4,
                "inclination_deg": 63.4,
                "raan_deg": 200.0,
                "periapsis_altitude": 500e3,
                "apoapsis_altitude": 39.0e6,
                "arg_periapsis_deg": 270.0,
                "true_anomaly_deg": 15.0,
            },
        ),
        (
            "c18_elements_set5",
            "Earth.inertial",
            {
                "set": 5,
                "inclination_deg": 0.05,
                "raan_deg": 75.0,
                "periapsis_altitude": 35.7e6,
                "apoapsis_altitude": 35.8e6,
                "arg_periapsis_deg": 10.0,
                "time_since_periapsis": 3600.0,
            },
        ),
        (
            "c19_elements_set6",
            "Earth.inertial",
            {
                "set": 6,
                "semi_major_axis": 6.8e6,
                "inclination_deg": 51.6,
                "raan_deg": 45.0,
                "arg_latitude_deg": 60.0,
                "radius": 6.79e6,
                "radial_velocity": 15.0,
            },
        ),
        (
            "c20_elements_set10",
            "Earth.inertial",
            {
                "set": 10,
                "semi_major_axis": 2.66e7,
                "eccentricity": 0.74,
                "inclination_deg": 63.4,
                "true_anomaly_deg": 200.0,
                "raan_deg": 90.0,
                "arg_periapsis_deg": 270.0,
            },
        ),
        (
            "c21_elements_set11",
            "Earth.inertial",
            {
                "set": 11,
                "apoapsis_altitude": 39.0e6,
                "periapsis_altitude": 500e3,
                "inclination_deg": 63.4,
                "true_anomaly_deg": 15.0,
                "raan_deg": 200.0,
                "arg_periapsis_deg": 270.0,
            },
        ),
        (
            "c22_elements_pfix",
            "Earth.pfix",
            {
                "set": 2,
                "semi_major_axis": 6.9e6,
                "eccentricity": 0.001,
                "inclination_deg": 45.0,
                "raan_deg": 0.0,
                "arg_periapsis_deg": 0.0,
                "mean_anomaly_deg": 90.0,
            },
        ),
        (
            "c23_elements_hyperbolic",
            "Earth.inertial",
            {
                "set": 3,
                "semi_latus_rectum": 1.5e7,
                "eccentricity": 1.3,
                "inclination_deg": 150.0,
                "raan_deg": 60.0,
                "arg_periapsis_deg": 30.0,
                "true_anomaly_deg": -40.0,
            },
        ),
        (
            "c24_elements_retrograde_set1",
            "Earth.inertial",
            {
                "set": 1,
                "semi_major_axis": -2.0e7,
                "eccentricity": 1.5,
                "inclination_deg": 120.0,
                "raan_deg": 15.0,
                "arg_periapsis_deg": 100.0,
                "time_since_periapsis": -1800.0,
            },
        ),
    ]
    for name, reference, elements in element_cases:
        cases.append(
            (
                name,
                [
                    {
                        "name": f"{name}_elements",
                        "frame": "composite_body",
                        "reference": reference,
                        "elements": elements,
                    },
                    dict(inertial_rotation, name=f"{name}_rotational", frame="composite_body"),
                ],
            )
        )
    # A chain: relative to a chaser that is itself relative to the target.
    cases.append(
        (
            "c25_chained",
            [
                {
                    "frame": "composite_body",
                    "reference": "c06_target_composite.composite_body",
                    "position": [0.0, 25.0, 0.0],
                    "velocity": [0.0, 0.0, 0.01],
                    "attitude": yaw_pitch_roll(0.0, 0.0, 90.0),
                    "ang_vel": [0.0, 0.0, 0.0],
                }
            ],
        )
    )
    return cases


def target_initializers():
    return [
        {
            "name": "target_rotational",
            "frame": "composite_body",
            "lvlh": None,
            "reference": "Earth.inertial",
            "attitude": {"euler_sequence": "yaw_pitch_roll", "euler_angles_deg": [10.0, 2.0, -1.0]},
            "ang_vel": [0.0, -1.1e-3, 0.0],
        },
        {
            "name": "target_elements",
            "frame": "composite_body",
            "reference": "Earth.inertial",
            "elements": {
                "set": 2,
                "semi_major_axis": 6.778137e6,
                "eccentricity": 5e-4,
                "inclination_deg": 51.64,
                "raan_deg": 45.0,
                "arg_periapsis_deg": 30.0,
                "mean_anomaly_deg": 10.0,
            },
        },
    ]


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items() if x is not None) + " }"
    raise TypeError(v)


def state_init_toml():
    out = [
        "# Verification case `state_init` (spec Test DynBody_1; run: dynbody verify state_init).",
        "# Written by tools/generate_vv.py from its case list; do not edit by hand.",
        "#",
        "# A station-like target in low Earth orbit (orbital elements set 2, attitude relative",
        "# to Earth.inertial) and 25 chasers, each initialized in one class of",
        "# ../shared/vv/state_init.md: translational / rotational / full states of a",
        "# composite_body, structure or vehicle point relative to Earth.inertial, Earth.pfix,",
        "# the target's frames and points, the target's LVLH frame, the NED frame of a site on a",
        "# WGS-84 or spherical Earth, another chaser; and orbital element sets 1-6, 10, 11",
        "# (elliptic, near-equatorial, hyperbolic, retrograde; Earth.inertial and Earth.pfix).",
        "# The chasers are listed first: the staged passes resolve their dependencies on the",
        "# target and on each other whatever the order. `dynbody verify state_init` rebuilds",
        "# every given state from the initialized World with its own formulas and compares.",
        "",
        "[simulation]",
        'epoch = "2026-06-01T00:00:00 UTC"',
        "duration = 1.0",
        "step = 1.0",
        "# JEOD's conventions (docs/conventions.md): events on the step grid, planets held over a",
        "# step, attitude on the rotation group.",
        'conventions = "jeod"',
        "",
        "[environment]",
        "",
        "[[environment.planets]]",
        'name = "Earth"',
        'rotation = "iau2006"',
        "",
        "[[bodies]]",
        f'name = "{TARGET}"',
        'integration_frame = "Earth.inertial"',
        "mass = 420000.0",
        "center_of_mass = [1.2, -0.3, 0.5]",
        "principal_moments = [1.1e8, 1.3e8, 2.0e8]",
        'body_axes = { euler_sequence = "yaw_pitch_roll", euler_angles_deg = [10.0, 0.0, 0.0] }',
        "",
        "[[bodies.points]]",
        'name = "dock"',
        "position = [15.0, 0.0, 0.0]",
        "orientation = { matrix = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]] }",
    ]
    cases = state_init_cases()
    for name, _ in cases:
        out += [
            "",
            "[[bodies]]",
            f'name = "{name}"',
            'integration_frame = "Earth.inertial"',
            f"mass = {CHASER_MASS!r}",
            "center_of_mass = [0.5, 0.1, -0.2]",
            "principal_moments = [2.0e4, 3.0e4, 3.5e4]",
            "",
            "[[bodies.points]]",
            'name = "probe"',
            "position = [3.0, 0.0, 0.5]",
            'orientation = { euler_sequence = "roll_pitch_yaw", euler_angles_deg = [0.0, 90.0, 0.0] }',
        ]
    for name, inits in cases:
        for k, init in enumerate(inits):
            init = dict(init)
            label = init.pop("name", name if len(inits) == 1 else f"{name}_{k}")
            out += ["", "[[initializers]]", f'name = "{label}"', f'body = "{name}"']
            out += [f"{key} = {toml_value(value)}" for key, value in init.items() if value is not None]
    for init in target_initializers():
        init = dict(init)
        label = init.pop("name")
        out += ["", "[[initializers]]", f'name = "{label}"', f'body = "{TARGET}"']
        out += [f"{key} = {toml_value(value)}" for key, value in init.items() if value is not None]
    return "\n".join(out) + "\n"


def main():
    for name, text in [("force_torque.toml", force_torque_toml()), ("state_init.toml", state_init_toml())]:
        path = ROOT / "scenarios" / "vv" / name
        path.write_text(text, encoding="utf-8")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
