#!/usr/bin/env python3
"""Writes the verification scenarios whose inputs are formulas (JEOD's own runs,
../shared/vv/*.md) with the numbers computed here, so the TOML holds exact values.

    python3 tools/generate_vv.py        # rewrites scenarios/vv/force_torque.toml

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
    return dict(m1=m1, ixx1=ixx1, izz1=izz1, m2=m2, i2=i2, mass_c=mass_c, zpos_2=zpos_2, izz_c=izz_c, f_c=f_c, t_c=t_c, t_90=t_90)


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
        out += ["", "[[loads]]", f'body = "{body}"', f'name = "{category}_{kind}_{n}"', f'category = "{category}"', f"{kind} = [0.0, 0.0, 0.0]"]

    def ev(t, body, name, kind, value):
        return ["", "[[events]]", f"time = {float(t)!r}", f'set_load = {{ body = "{body}", name = "{name}", {kind} = {vec(value)} }}']

    z = lambda s: [0.0, 0.0, s]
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
    e += ["", "[[events]]", "time = 9.0", 'attach = { child = "body2", parent = "body1", child_point = "port", parent_point = "port" }']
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


def main():
    path = ROOT / "scenarios" / "vv" / "force_torque.toml"
    path.write_text(force_torque_toml(), encoding="utf-8")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
