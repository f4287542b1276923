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
]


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
    return status


if __name__ == "__main__":
    sys.exit(main())
