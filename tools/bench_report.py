#!/usr/bin/env python3
"""Prints the benchmark ratios of the last `cargo bench` run (engine time / baseline time).

Reads criterion's estimates from target/criterion. Both figures of a ratio come from the same
run, so the ratio is meaningful on a noisy machine where absolute times are not.
"""

import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent / "target" / "criterion"
RATIOS = [
    # (group, engine benchmark, baseline benchmark)
    ("relative_state_5_levels", "engine_leaf_to_root", "baseline_leaf_to_root"),
    ("relative_state_5_levels", "engine_leaf_to_cousin_leaf", "baseline_leaf_to_cousin_leaf"),
    ("mass_composite_100_nodes", "engine_leaf_mass_change_ternary", "baseline_direct_sum_all_nodes"),
    ("mass_composite_100_nodes", "engine_leaf_mass_change_chain", "baseline_direct_sum_all_nodes"),
    ("integrator_rk4_step", "engine_rk4_step", "baseline_rk4_step"),
    ("world_step", "engine_one_body_rk4", "baseline_rk4_rigid_body"),
    ("world_step", "engine_chain_10_bodies_rk4", "baseline_rk4_rigid_body"),
    ("gravity_field", "engine_egm2008_8x8", "baseline_classical_8x8"),
    ("gravity_field", "engine_egm2008_8x8_with_gradient", "baseline_classical_8x8"),
    ("gravity_field", "engine_egm2008_36x36", "baseline_classical_36x36"),
    ("gravity_field", "engine_egm2008_36x36_with_gradient", "baseline_classical_36x36"),
    ("leo_body_step", "engine_egm2008_8x8_sun_moon_rk4", "baseline_hand_written_rk4_same_physics"),
    ("leo_body_step", "engine_8x8_sun_moon_drag_srp_rk4", "baseline_hand_written_drag_srp"),
]


def python_load_function_cost(steps=20000, rounds=7):
    """The cost of one Python load-function call per stage: a free body stepped by RK4 with
    and without a trivial ``add_load_function`` model (four calls a step), alternated in
    the same run; the median difference per call, and the ratio of the two runs."""
    import time

    import dynbody

    def world(with_function):
        w = dynbody.World()
        w.add_frame("inertial", inertial=True)
        w.add_body("b", integration_frame="inertial", mass=1.0, center_of_mass=[0, 0, 0], principal_moments=[1, 2, 3])
        w.set_state(
            "b",
            "b.structure",
            "all",
            position=[1, 0, 0],
            velocity=[0, 1, 0],
            quaternion=[1, 0, 0, 0],
            ang_vel=[0, 0, 0.1],
        )
        w.propagate_full_state("b")
        if with_function:
            w.add_load_function("b", "f", lambda t, r, v, m, w: ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        return w

    plain, costly = [], []
    for _ in range(rounds):
        for with_function, out in ((False, plain), (True, costly)):
            w = world(with_function)
            start = time.perf_counter()
            w.run(steps * 0.01, 0.01)
            out.append(time.perf_counter() - start)
    plain.sort()
    costly.sort()
    a, b = plain[rounds // 2], costly[rounds // 2]
    return (b - a) / (4 * steps) * 1e9, b / a


def median_ns(group, bench):
    path = ROOT / group / bench / "new" / "estimates.json"
    return json.loads(path.read_text())["median"]["point_estimate"]


def main():
    status = 0
    print(f"{'group':28} {'engine':34} {'engine ns':>10} {'baseline ns':>12} {'ratio':>7}")
    for group, engine, baseline in RATIOS:
        try:
            e, b = median_ns(group, engine), median_ns(group, baseline)
        except (OSError, KeyError, ValueError) as err:
            print(f"{group}/{engine}: no estimate ({err}); run `cargo bench` first")
            status = 1
            continue
        print(f"{group:28} {engine:34} {e:10.1f} {b:12.1f} {e / b:7.2f}")
    per_call, ratio = python_load_function_cost()
    print(
        f"python load function: {per_call:.0f} ns per call (4 a step); an RK4 step with one costs {ratio:.1f}× one without"
    )
    return status


if __name__ == "__main__":
    sys.exit(main())
