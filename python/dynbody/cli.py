"""The ``dynbody`` command line.

Subcommands:

- ``run SCENARIO [--out DIR] [--format parquet|csv] [--output FILE] [--no-progress]
  [--quiet]``: runs a scenario file, or a shipped example by name (``dynbody run docking``),
  with a progress bar, writes its recording (Parquet by default, CSV with ``--format csv``
  or an ``--output`` ending in ``.csv``) named after the scenario's ``[recording] file``
  (or the scenario) in ``--out`` (default: the scenario's directory; the current directory
  for a shipped example), and prints a summary: steps, simulated time, wall time, and the
  last recorded sample of every variable. ``--quiet`` prints nothing but errors. The
  writer is checked before the run starts, so no run ends with its results lost.
- ``examples``: lists the shipped example scenarios; ``examples copy NAME [DIR]
  [--force]`` copies one into DIR (default: the current directory) to edit and run.
- ``demo [--output DIR] [--no-plots] [--tug]``: the main demonstration, a visiting vehicle
  docking to a station and undocking, with a conservation report per event and plots
  (:mod:`dynbody.docking_demo`); ``--tug``: a docked tug and payload spun up and stopped by
  thruster burns, checked against the analytic answer (:mod:`dynbody.flight_demo`).
- ``frames-demo [--epoch TEXT]``: the reference-frame demonstration (:mod:`dynbody.demo`).
- ``docs [PAGE] [--path]``: lists the documentation pages shipped with the package (the
  sources of the Sphinx site: installation, tutorial, scenarios, conventions, api,
  verification), or prints one as Markdown.
- ``verify [CASE ...] [--json] [--list] [--scenarios DIR]``: runs verification cases
  (:mod:`dynbody.verify`; all when none is named) and prints a table ``case, metric,
  value, limit, PASS/FAIL``, or with ``--json`` exactly ``{"cases": [{"name", "pass",
  "metrics": [{"name", "value", "limit", "pass"}]}]}``. ``--list`` lists the cases.
  ``--scenarios DIR``: the verification scenario directory (default: the scenarios shipped
  in the package, or ``$DYNBODY_SCENARIOS``).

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
from collections.abc import Sequence
from pathlib import Path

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
    run.add_argument(
        "scenario",
        metavar="SCENARIO",
        help="the scenario file, or the name of a shipped example (see `dynbody examples`)",
    )
    run.add_argument(
        "--out",
        metavar="DIR",
        help="directory for the recording (default: the scenario's directory); the file is "
        "named after the scenario's [recording] file, or the scenario, with the format's extension",
    )
    run.add_argument(
        "--format",
        choices=("parquet", "csv"),
        help="recording format (default: the suffix of --output or of the scenario's [recording] file, else parquet)",
    )
    run.add_argument(
        "--output", "-o", metavar="FILE", help="write the recording to exactly this file (overrides --out)"
    )
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--quiet", "-q", action="store_true", help="print nothing but errors")

    examples = sub.add_parser("examples", help="list the shipped example scenarios, or copy one out to edit")
    examples_sub = examples.add_subparsers(dest="examples_command", metavar="ACTION")
    copy = examples_sub.add_parser("copy", help="copy an example scenario into a directory")
    copy.add_argument("name", metavar="NAME", help="the example's name (see `dynbody examples`)")
    copy.add_argument("directory", metavar="DIR", nargs="?", default=".", help="target directory (default: .)")
    copy.add_argument("--force", action="store_true", help="overwrite an existing file")

    docs = sub.add_parser("docs", help="list the documentation pages shipped with the package, or print one")
    docs.add_argument("page", metavar="PAGE", nargs="?", help="the page to print (e.g. scenarios, conventions)")
    docs.add_argument("--path", action="store_true", help="print the page's file path (or the pages' directory)")

    data = sub.add_parser("data", help="prepare data files (DE405 from the de405 package as an SPK file)")
    data_sub = data.add_subparsers(dest="data_command", metavar="DATASET", required=True)
    de405 = data_sub.add_parser(
        "de405", help="write JPL DE405 (the ephemeris of JEOD's runs) as an SPK file (needs dynbody[de405])"
    )
    de405.add_argument(
        "--output", "-o", metavar="FILE", default="de405.bsp", help="the SPK file to write (default: de405.bsp)"
    )

    verify = sub.add_parser("verify", help="run verification cases (exit code 1 if one fails)")
    verify.add_argument("cases", nargs="*", metavar="CASE", help="cases to run (default: all)")
    verify.add_argument("--json", action="store_true", help="print the results as JSON")
    verify.add_argument("--list", action="store_true", help="list the cases and exit")
    verify.add_argument(
        "--scenarios",
        metavar="DIR",
        help="directory of the verification scenarios (default: the scenarios shipped in the package)",
    )
    return parser


def _fmt(x: float) -> str:
    return f"{x:.9g}"


def _scenario_file(text: str) -> tuple[Path, bool]:
    """The scenario file named on the command line and whether it is a shipped example
    (a name that is not a file, e.g. ``docking``)."""
    path = Path(text)
    if path.exists() or path.suffix == ".toml" and path.parent != Path("."):
        return path, False
    from .examples import ExampleError, example_path

    try:
        return example_path(text), True
    except ExampleError:
        return path, False  # load_scenario reports the missing file


def _run(args: argparse.Namespace) -> int:
    from ._core import load_scenario
    from .output import check_writer, write

    scenario, shipped = _scenario_file(args.scenario)
    sim = load_scenario(scenario)
    named = Path(args.output) if args.output is not None else Path(sim.recording_file or "")
    fmt = args.format or ("csv" if named.suffix == ".csv" else "parquet")
    if args.output is not None:
        output: Path | None = Path(args.output)
    elif sim.interval is None:
        output = None
    else:
        stem = Path(sim.recording_file).stem if sim.recording_file else scenario.stem
        default_directory = Path.cwd() if shipped else scenario.parent
        directory = Path(args.out) if args.out is not None else default_directory
        output = directory / (stem + "." + fmt)
    if output is not None:
        check_writer(output, fmt)  # before the run: a missing writer must not lose a run's results
    start = time.perf_counter()
    try:
        _run_with_progress(sim, show=not (args.quiet or args.no_progress))
    except DynbodyError as err:
        # A failed run keeps what it recorded: write it, and say so.
        rec = sim.recording
        where = f"the run stopped at t = {_fmt(sim.time)} s after {sim.steps_taken} steps"
        if output is not None and len(rec):
            write(rec, output, fmt)
            kept = f"the partial recording ({len(rec)} samples to t = {_fmt(rec.times[-1])} s) was written to {output}"
        else:
            kept = "nothing was recorded"
        raise type(err)(f"{err} ({where}; {kept})") from err
    wall = time.perf_counter() - start
    rec = sim.recording
    if output is not None:
        write(rec, output, fmt)
    if args.quiet:
        return 0
    world = sim.world
    print(
        f"{args.scenario if shipped else scenario}: {sim.steps_taken} steps of {_fmt(sim.step)} s ({world.integrator}), "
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


def _examples(args: argparse.Namespace) -> int:
    from .examples import copy_example, examples

    if args.examples_command == "copy":
        target = copy_example(args.name, args.directory, overwrite=args.force)
        print(f"{target}  (run it with: dynbody run {target})")
        return 0
    listed = examples()
    width = max(len(e.name) for e in listed)
    for e in listed:
        print(f"{e.name:<{width}}  {e.description}")
    print("copy one to edit it: dynbody examples copy NAME [DIR]; run one as it is: dynbody run NAME")
    return 0


def _docs(args: argparse.Namespace) -> int:
    from .examples import DOCS_ROOT, doc_page, doc_pages

    if args.page is None:
        if args.path:
            print(DOCS_ROOT)
            return 0
        pages = doc_pages()
        width = max(len(name) for name, _ in pages)
        for name, title in pages:
            print(f"{name:<{width}}  {title}")
        print("print one: dynbody docs PAGE (Markdown); in a clone, `make docs` builds the HTML site")
        return 0
    path = doc_page(args.page)
    print(path if args.path else path.read_text(encoding="utf-8"), end="" if not args.path else "\n")
    return 0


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
    from .examples import ExampleError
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
        if args.command == "examples":
            return _examples(args)
        if args.command == "docs":
            return _docs(args)
        if args.command == "data":
            from . import de405

            path = de405.write_spk(args.output)
            print(f"wrote {path} (JPL DE405, 1600-2200 TDB; name it as `ephemeris` in [environment])")
            return 0
        print(f"dynbody: error: unknown command {args.command!r}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. `head`: a closed reader is no error
        _silence_stdout()
        return 0
    except (DynbodyError, VerifyError, ExampleError, OSError, RuntimeError) as err:  # e.g. a file cannot be written
        print(f"dynbody: error: {err}", file=sys.stderr)
        return 2


def _silence_stdout() -> None:
    """Points stdout at /dev/null so that the interpreter's final flush of a closed pipe
    raises nothing more."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    sys.exit(main())
