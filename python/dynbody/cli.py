"""The ``dynbody`` command line.

Subcommands:

- ``demo [--epoch TEXT]``: the reference-frame demonstration (:mod:`dynbody.demo`).

Exit codes: 0 success; 1 the demo's self-check failed; 2 invalid input (a command-line
error, or any :class:`~dynbody.DynbodyError`, reported as one line on stderr without a
traceback).
"""

from __future__ import annotations

import argparse
import sys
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
    demo = sub.add_parser("demo", help="reference-frame demonstration with a self-check")
    from .demo import DEFAULT_EPOCH

    demo.add_argument(
        "--epoch",
        default=DEFAULT_EPOCH,
        help=f"epoch of the scenario, e.g. '2026-12-12T00:00:00 UTC' (default: {DEFAULT_EPOCH!r})",
    )
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit code."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:  # --help, --version, usage errors: argparse has printed
        return int(exit_.code) if isinstance(exit_.code, int) else 2
    try:
        if args.command == "demo":
            from . import demo

            return 0 if demo.run(args.epoch) else 1
        print(f"dynbody: error: unknown command {args.command!r}", file=sys.stderr)
        return 2
    except DynbodyError as err:
        print(f"dynbody: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. `head`
        return 0


if __name__ == "__main__":
    sys.exit(main())
