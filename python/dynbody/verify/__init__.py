"""Verification cases: runs of the engine whose results are checked against physics that is
known independently of the code (conservation laws, closed-form solutions).

Each case is a module of this package (``torque_free.py``, ...) exposing

- ``NAME``: the case name (the module name), used on the command line;
- ``DESCRIPTION``: one line saying what is checked;
- ``run() -> CaseResult``: runs the case and returns its metrics.

A :class:`Metric` is one checked number: its ``value``, the ``limit`` it must not exceed
and whether it ``passed``; a :class:`CaseResult` passes when every metric does. Cases find
their scenario files with :func:`scenario_file`, in the directory of the verification
scenarios (shipped in the package, ``dynbody/scenarios/vv``; see :func:`scenarios_dir`).

``dynbody verify [CASE ...] [--json] [--list] [--scenarios DIR]`` runs them (:mod:`dynbody.cli`).
"""

from __future__ import annotations

import importlib
import math
import os
import pkgutil
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

from ..examples import verification_scenarios_dir

__all__ = [
    "Metric",
    "CaseResult",
    "VerifyError",
    "case_names",
    "load_case",
    "run_case",
    "scenarios_dir",
    "scenario_file",
    "set_scenarios_dir",
    "run_cases",
    "SCENARIOS_ENV",
]

#: Environment variable naming the verification scenario directory (overridden by
#: ``--scenarios`` / :func:`set_scenarios_dir`).
SCENARIOS_ENV = "DYNBODY_SCENARIOS"

_override: Path | None = None


def _finite_or_none(x: float | None) -> float | None:
    return x if x is not None and math.isfinite(x) else None


class VerifyError(Exception):
    """A verification run cannot start: unknown case, no scenario directory, a case module
    without ``NAME`` / ``DESCRIPTION`` / ``run``."""


@dataclass(frozen=True)
class Metric:
    """One checked number: ``passed`` is ``value <= limit`` (both finite) unless the case
    says otherwise."""

    name: str
    value: float | None
    limit: float | None
    passed: bool

    @classmethod
    def at_most(cls, name: str, value: float, limit: float) -> Metric:
        """A metric that passes when ``value`` is finite and ``value <= limit`` (NaN fails)."""
        value, limit = float(value), float(limit)
        return cls(name, value, limit, bool(value <= limit))

    def to_json(self) -> dict:
        """The JSON object of the metric; a NaN or infinite number becomes null (strict JSON)."""
        return {
            "name": self.name,
            "value": _finite_or_none(self.value),
            "limit": _finite_or_none(self.limit),
            "pass": self.passed,
        }


@dataclass(frozen=True)
class CaseResult:
    """The metrics of one case; it passes when every metric passes (and there is one)."""

    name: str
    metrics: list[Metric] = field(default_factory=list)
    #: Set when the case could not complete (the exception's message); the case then fails,
    #: with the one metric ``completed`` (value and limit None).
    error: str | None = None

    @property
    def passed(self) -> bool:
        return self.error is None and bool(self.metrics) and all(m.passed for m in self.metrics)

    def to_json(self) -> dict:
        return {
            "name": self.name,
            "pass": self.passed,
            "metrics": [m.to_json() for m in self.metrics],
        }


def case_names() -> list[str]:
    """The names of the cases of this package (its public modules; helpers start with
    ``_``), sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_") and not m.ispkg)


def load_case(name: str) -> ModuleType:
    """The module of the case ``name``; VerifyError if there is none or it lacks ``NAME``,
    ``DESCRIPTION`` or ``run``."""
    names = case_names()
    if name not in names:
        raise VerifyError(f"unknown verification case {name!r} (cases: {', '.join(names) or 'none'})")
    module = importlib.import_module(f"{__name__}.{name}")
    missing = [a for a in ("NAME", "DESCRIPTION", "run") if not hasattr(module, a)]
    if missing:
        raise VerifyError(f"verification case module {module.__name__} lacks {', '.join(missing)}")
    return module


def run_case(name: str) -> CaseResult:
    """Runs the case ``name``. An exception inside the case (an engine error, a scenario that
    does not build) makes a failed result carrying the message; VerifyError (unknown case,
    no scenario directory) propagates."""
    module = load_case(name)
    try:
        result = module.run()
    except VerifyError:
        raise
    except Exception as err:  # noqa: BLE001 - a crashing case is a failed case
        return _failed(name, f"{type(err).__name__}: {err}")
    if not isinstance(result, CaseResult):
        return _failed(name, f"run() returned {type(result).__name__}, not a CaseResult")
    return result


def _failed(name: str, error: str) -> CaseResult:
    return CaseResult(name, [Metric("completed", None, None, False)], error=error)


def set_scenarios_dir(directory: str | os.PathLike | None) -> None:
    """Uses ``directory`` for the verification scenarios (None: search again). Either the
    directory of the case files or a ``scenarios`` directory holding ``vv/``."""
    global _override
    _override = None if directory is None else Path(directory)


def _as_vv(directory: Path) -> Path | None:
    if (directory / "vv").is_dir():
        return directory / "vv"
    if directory.is_dir():
        return directory
    return None


def scenarios_dir() -> Path:
    """The directory of the verification scenarios, the first of: the directory given to
    :func:`set_scenarios_dir` (``--scenarios``); ``$DYNBODY_SCENARIOS``; the scenarios
    shipped in the package (``dynbody/scenarios/vv``). VerifyError if a given directory does
    not exist."""
    for given, origin in [(_override, "--scenarios"), (os.environ.get(SCENARIOS_ENV), SCENARIOS_ENV)]:
        if given:
            found = _as_vv(Path(given))
            if found is None:
                raise VerifyError(f"{origin}: {given} is not a directory")
            return found
    shipped = verification_scenarios_dir()
    if not shipped.is_dir():  # a broken installation
        raise VerifyError(f"the shipped verification scenarios are missing ({shipped}); reinstall dynbody")
    return shipped


def scenario_file(name: str) -> Path:
    """The verification scenario file ``name`` (e.g. ``"torque_free.toml"``); VerifyError if
    it does not exist."""
    directory = scenarios_dir()
    path = directory / name
    if not path.is_file():
        raise VerifyError(f"verification scenario {path} does not exist")
    return path


def run_cases(names: Iterable[str] | None = None) -> list[CaseResult]:
    """Runs the cases ``names`` (all when None or empty), in the order given."""
    chosen = list(names or []) or case_names()
    for n in chosen:  # every name checked before anything runs
        load_case(n)
    return [run_case(n) for n in chosen]
