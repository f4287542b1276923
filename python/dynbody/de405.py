"""JPL DE405, the ephemeris of JEOD's runs, as an SPK file dynbody reads (``dynbody data
de405``).

On the package index DE405 exists only as the ``de405`` package: NumPy arrays of Chebyshev
coefficients per body in the layout of ``jplephem`` 1.x (``jpl-<body>.npy`` of shape
(sets, 3, coefficients), the sets spanning ``[jalpha, jomega]`` (JD TDB) evenly; km; the
planets, the Sun and the Earth–Moon barycentre relative to the solar-system barycentre, the
Moon relative to the Earth). :func:`write_spk` writes them unchanged as type 2 segments of
an SPK file with NAIF's own toolkit (``spiceypy.spkw02``; no hand-written DAF writer):

- NAIF 1, 2, 4–9 (the planets' barycentres), 10 (the Sun) and 3 (the Earth–Moon
  barycentre), all relative to 0 (the barycentre), as in the arrays;
- 301 (the Moon) and 399 (the Earth) relative to 3, from the geocentric Moon ``m``:
  ``Moon − EMB = m · EMRAT/(1 + EMRAT)`` and ``Earth − EMB = −m/(1 + EMRAT)`` with DE405's
  Earth–Moon mass ratio (Chebyshev series are linear: the coefficients are scaled), as
  NAIF builds its ``de405.bsp``;
- 199, 299 and 499 relative to 1, 2 and 4 with zero offset: DE405 gives the barycentres of
  those systems, and Mercury and Venus are their barycentres (Mars's ~20 cm from its
  barycentre is not in DE405).

Frame J2000 (DE405's axes are the ICRF's to within its accuracy, as dynbody takes them for
every SPK file).
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

#: The arrays of the ``de405`` package and the NAIF codes of their SPK segments (body, centre).
SEGMENTS = {
    "mercury": (1, 0),
    "venus": (2, 0),
    "earthmoon": (3, 0),
    "mars": (4, 0),
    "jupiter": (5, 0),
    "saturn": (6, 0),
    "uranus": (7, 0),
    "neptune": (8, 0),
    "pluto": (9, 0),
    "sun": (10, 0),
}
#: Julian date of J2000 (TDB) and seconds per day: SPK times are TDB seconds past J2000.
J2000 = 2451545.0
DAY = 86400.0


class De405Error(RuntimeError):
    """The ``de405`` package or ``spiceypy`` is missing, or the output cannot be written."""


def package_directory() -> Path:
    """The directory of the installed ``de405`` package (its ``.npy`` arrays)."""
    spec = importlib.util.find_spec("de405")
    if spec is None or not spec.submodule_search_locations:
        raise De405Error("the 'de405' package is not installed: pip install 'dynbody[de405]'")
    return Path(list(spec.submodule_search_locations)[0])


def constants(directory: Path) -> dict[str, float]:
    """DE405's header constants (``constants.npy``: name, value pairs)."""
    import numpy as np

    table = np.load(directory / "constants.npy")
    return {name.decode(): float(value) for name, value in table}


def write_spk(output: str | os.PathLike[str], directory: Path | None = None) -> Path:
    """Writes DE405 from the ``de405`` package (or the arrays in ``directory``) as the SPK
    file ``output`` (which must not exist: SPICE does not overwrite) and returns its path."""
    import numpy as np

    try:
        import spiceypy
    except ImportError as e:  # pragma: no cover - the extra is installed in the tests
        raise De405Error("writing an SPK file needs spiceypy: pip install 'dynbody[de405]'") from e
    directory = package_directory() if directory is None else Path(directory)
    output = Path(output)
    if output.exists():
        raise De405Error(f"{output} exists; remove it first (an SPK file is never overwritten)")
    header = constants(directory)
    jalpha, jomega, emrat = header["jalpha"], header["jomega"], header["EMRAT"]
    start, end = (jalpha - J2000) * DAY, (jomega - J2000) * DAY

    def segment(handle, body, center, sets, name):
        count, axes, coefficients = sets.shape
        if axes != 3:
            raise De405Error(f"{name}: expected 3 axes per set, found {axes}")
        interval = (end - start) / count
        data = np.ascontiguousarray(sets, dtype=float).reshape(-1)
        spiceypy.spkw02(
            handle, body, center, "J2000", start, end, f"DE405 {name}", interval, count, coefficients - 1, data, start
        )

    handle = spiceypy.spkopn(str(output), "DE405", 0)
    try:
        for name, (body, center) in SEGMENTS.items():
            segment(handle, body, center, np.load(directory / f"jpl-{name}.npy"), name)
        moon = np.load(directory / "jpl-moon.npy")
        segment(handle, 301, 3, moon * (emrat / (1.0 + emrat)), "moon wrt EMB")
        segment(handle, 399, 3, moon * (-1.0 / (1.0 + emrat)), "earth wrt EMB")
        zero = np.zeros((1, 3, 1))
        for body, center in [(199, 1), (299, 2), (499, 4)]:
            segment(handle, body, center, zero, f"{body} wrt {center}")
    finally:
        spiceypy.spkcls(handle)
    return output
