"""The ``dynbody`` command line.

Subcommands:

- ``run SCENARIO [--out DIR] [--format parquet|csv] [--output FILE]``: runs a scenario
  with a progress bar and writes its recording (Parquet by default).
- ``demo [--output DIR] [--no-plots] [--tug]``: the main demonstration, a visiting vehicle
  docking to a station and undocking, with a conservation report per event and plots
  (:mod:`dynbody.docking_demo`); ``--tug``: a docked tug and payload spun up and stopped by
  thruster burns, checked against the analytic answer (:mod:`dynbody.flight_demo`).
- ``frames-demo [--epoch TEXT]``: the reference-frame demonstration (:mod:`dynbody.demo`).
- ``run SCENARIO.toml [--output CSV] [--quiet]``: runs a TOML scenario
  (``docs/scenarios.md``), writes its recording as CSV to ``--output`` or to the scenario's
  ``[recording] file`` (relative to the scenario file's directory), and prints a summary:
  steps, simulated time, wall time, and the last recorded sample of every variable.
  ``--quiet`` prints nothing but errors.
- ``verify [CASE ...] [--json] [--list] [--scenarios DIR]``: runs verification cases
  (:mod:`dynbody.verify`; all when none is named) and prints a table ``case, metric,
  value, limit, PASS/FAIL``, or with ``--json`` exactly ``{"cases": [{"name", "pass",
  "metrics": [{"name", "value", "limit", "pass"}]}]}``. ``--list`` lists the cases.
  ``--scenarios DIR``: the verification scenario directory (default: ``scenarios/vv``
  found above the package, or ``$DYNBODY_SCENARIOS``).

Exit codes: 0 success; 1 the demo's self-check failed, or a verification case failed; 2
invalid input (a command-line error, an unknown case, a scenario that cannot be read or
built, or any other :class:`~dynbody.DynbodyError`, reported as one line on stderr without
a traceback; a CSV that cannot be written).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Sequence

from . import __version__
from .errors import DynbodyError


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dynbody",
        description="Spacecraft rigid-body dynamics (JEOD's Dynamic Body Model) in Rust.",
    )
    parser.add_argument("--version", action="version", version=f"dynbody {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    flight = sub.add_parser("demo", help="a dynamics scenario with analytic checks and plots")
    flight.add_argument("--output", default="demo_output", help="directory for the plots (default: demo_output)")
    flight.add_argument("--no-plots", action="store_true", help="skip the plots (no matplotlib needed)")
    flight.add_argument("--tug", action="store_true", help="the tug-and-payload spin demo instead of the docking")
    demo = sub.add_parser("frames-demo", help="reference-frame demonstration with a self-check")
    from .demo import DEFAULT_EPOCH

    demo.add_argument(
        "--epoch",
        default=DEFAULT_EPOCH,
        help=f"epoch of the scenario, e.g. '2026-12-12T00:00:00 UTC' (default: {DEFAULT_EPOCH!r})",
    )

    run = sub.add_parser("run", help="run a TOML scenario and write its recording (Parquet or CSV)")
    run.add_argument("scenario", metavar="SCENARIO.toml", help="the scenario file")
    run.add_argument(
        "--out",
        metavar="DIR",
        help="directory for the recording (default: the scenario's directory); the file is "
        "named after the scenario's [recording] file, or the scenario, with the format's extension",
    )
    run.add_argument("--format", choices=("parquet", "csv"), default="parquet", help="recording format (default: parquet)")
    run.add_argument("--output", "-o", metavar="FILE", help="write the recording to exactly this file (overrides --out)")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--quiet", "-q", action="store_true", help="print nothing but errors")

    verify = sub.add_parser("verify", help="run verification cases (exit code 1 if one fails)")
    verify.add_argument("cases", nargs="*", metavar="CASE", help="cases to run (default: all)")
    verify.add_argument("--json", action="store_true", help="print the results as JSON")
    verify.add_argument("--list", action="store_true", help="list the cases and exit")
    verify.add_argument(
        "--scenarios",
        metavar="DIR",
        help="directory of the verification scenarios (default: scenarios/vv of the source tree)",
    )
    return parser


def _fmt(x: float) -> str:
    return f"{x:.9g}"


def _run(args: argparse.Namespace) -> int:
    from ._core import load_scenario
    from .output import write

    scenario = Path(args.scenario)
    sim = load_scenario(scenario)
    start = time.perf_counter()
    _run_with_progress(sim, show=not (args.quiet or args.no_progress))
    wall = time.perf_counter() - start
    rec = sim.recording
    suffix = "." + args.format
    if args.output is not None:
        output: Path | None = Path(args.output)
    elif sim.interval is None:
        output = None
    else:
        stem = Path(sim.recording_file).stem if sim.recording_file else scenario.stem
        directory = Path(args.out) if args.out is not None else scenario.parent
        output = directory / (stem + suffix)
    if output is not None:
        write(rec, output, "csv" if output.suffix == ".csv" else args.format)
    if args.quiet:
        return 0
    world = sim.world
    print(
        f"{scenario}: {sim.steps_taken} steps of {_fmt(sim.step)} s ({world.integrator}), "
        f"{_fmt(sim.time)} s simulated in {wall:.3f} s wall time"
    )
    if output is not None:
        print(f"recording: {len(rec)} samples of {len(rec.variables)} variables -> {output}")
    if len(rec):
        t = rec.times[-1]
        print(f"final recorded states (t = {_fmt(t)} s):")
        width = max(len(v) for v in rec.variables)
        for v in rec.variables:
            values = ", ".join(f"{x:+.9e}" for x in rec.variable(v)[-1])
            print(f"  {v:<{width}}  [{values}]")
    return 0


def _run_with_progress(sim, show: bool, chunks: int = 100) -> None:
    """Runs ``sim`` to its end in ``chunks`` pieces with a tqdm bar on stderr (shown only
    on a terminal; tqdm disables itself otherwise)."""
    if not show:
        sim.run()
        return
    from tqdm import tqdm

    total = sim.duration
    with tqdm(total=total, unit="s", desc="simulated", disable=None, leave=False) as bar:
        done = 0.0
        for k in range(1, chunks + 1):
            sim.run_until(total * k / chunks)
            bar.update(sim.time - done)
            done = sim.time
    sim.run()  # reaches the exact end whatever the chunk rounding


def _verify(args: argparse.Namespace) -> int:
    from . import verify

    if args.scenarios is not None:
        verify.set_scenarios_dir(args.scenarios)
    if args.list:
        for name in args.cases or verify.case_names():
            print(f"{name}: {verify.load_case(name).DESCRIPTION}")
        return 0
    results = verify.run_cases(args.cases)
    for r in results:
        if r.error is not None:
            print(f"dynbody: verify: case {r.name} did not complete: {r.error}", file=sys.stderr)
    if args.json:
        print(json.dumps({"cases": [r.to_json() for r in results]}))
    else:
        _print_table(results)
    return 0 if all(r.passed for r in results) else 1


def _number(x: float | None) -> str:
    if x is None:
        return "-"
    return f"{x:.3e}" if math.isfinite(x) else str(x)


def _print_table(results) -> None:
    rows = [("case", "metric", "value", "limit", "result")]
    for r in results:
        for m in r.metrics:
            rows.append((r.name, m.name, _number(m.value), _number(m.limit), "PASS" if m.passed else "FAIL"))
    widths = [max(len(row[k]) for row in rows) for k in range(5)]
    for row in rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
    failed = [r.name for r in results if not r.passed]
    summary = f"{len(results) - len(failed)} of {len(results)} cases passed"
    print(summary + (f"; failed: {', '.join(failed)}" if failed else ""))


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit code."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:  # --help, --version, usage errors: argparse has printed
        return int(exit_.code) if isinstance(exit_.code, int) else 2
    from .verify import VerifyError

    try:
        if args.command == "demo":
            if args.tug:
                from . import flight_demo

                return 0 if flight_demo.run(args.output, plots=not args.no_plots) else 1
            from . import docking_demo

            return 0 if docking_demo.run(args.output, plots=not args.no_plots) else 1
        if args.command == "frames-demo":
            from . import demo

            return 0 if demo.run(args.epoch) else 1
        if args.command == "run":
            return _run(args)
        if args.command == "verify":
            return _verify(args)
        print(f"dynbody: error: unknown command {args.command!r}", file=sys.stderr)
        return 2
    except (DynbodyError, VerifyError, OSError, RuntimeError) as err:
        print(f"dynbody: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. `head`
        return 0
    except OSError as err:  # e.g. the CSV cannot be written
        print(f"dynbody: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
