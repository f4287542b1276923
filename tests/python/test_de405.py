"""DE405 (issue 15, item 7): ``dynbody data de405`` writes the ``de405`` package's jplephem
1.x arrays as an SPK file; checked three ways on the same data:

1. the SPK file read by jplephem (2.x, NAIF's SPK format) against the arrays evaluated here
   with numpy's Chebyshev series (``numpy.polynomial.chebyshev.chebval``, jplephem 1.x's
   layout: sets spanning [jalpha, jomega] evenly, τ = 2·(t − t₀)/Δ − 1) — so the
   conversion (segments, times, scaling of the Moon into Earth and Moon relative to the
   Earth–Moon barycentre) is right;
2. the engine's own reader (``dynbody.Ephemeris``) against jplephem on the file;
3. a scenario that runs with it.

Tolerances. Both sides of 1 evaluate the same ≤ 14-coefficient series of positions up to
6e9 km (Pluto) in a different order: rounding ~N·ε·|r| = 14 × 1.1e-16 × 6e12 m ≈ 1e-2 m at
worst; limit 1e-6 relative to the distance (a wrong time or scale is off by ≥ 1e-3 relative).
The Earth and Moon relative to the EMB are scaled coefficients (one more rounding): the same
bound. In 2, the engine and jplephem agree as in test_ephemeris.py: 1 mm.
"""

import math

import dynbody
import dynbody.cli
import jplephem.spk as jplephem_spk
import numpy as np
import pytest
from dynbody import de405 as de405_module

de405_package = pytest.importorskip("de405")

J2000 = 2451545.0


@pytest.fixture(scope="module")
def spk(tmp_path_factory):
    path = tmp_path_factory.mktemp("de405") / "de405.bsp"
    assert dynbody.cli.main(["data", "de405", "--output", str(path)]) == 0
    return path


def array_position(directory, name, jd):
    """Position (km) of the jplephem 1.x array ``name`` at TDB Julian date ``jd``, evaluated
    here with numpy."""
    constants = de405_module.constants(directory)
    sets = np.load(directory / f"jpl-{name}.npy")
    span = (constants["jomega"] - constants["jalpha"]) / len(sets)
    index, offset = divmod(jd - constants["jalpha"], span)
    tau = 2.0 * offset / span - 1.0
    return np.array([np.polynomial.chebyshev.chebval(tau, sets[int(index), k]) for k in range(3)])


def dates():
    rng = np.random.default_rng(405)
    # 1600–2200 (DE405's span), away from the very ends.
    return [float(jd) for jd in rng.uniform(2305500.0, 2524900.0, 12)] + [2440211.5 + 0.3]  # 1968-12-21


def test_the_spk_file_holds_the_arrays(spk):
    directory = de405_module.package_directory()
    emrat = de405_module.constants(directory)["EMRAT"]
    kernel = jplephem_spk.SPK.open(str(spk))
    try:
        pairs = {(s.center, s.target) for s in kernel.segments}
        assert {(0, 10), (0, 3), (3, 301), (3, 399), (0, 4), (4, 499), (1, 199), (2, 299)} <= pairs
        for jd in dates():
            for name, (body, center) in de405_module.SEGMENTS.items():
                expected = array_position(directory, name, jd)
                got = kernel[center, body].compute(jd)
                assert np.linalg.norm(got - expected) <= 1e-6 * np.linalg.norm(expected), (name, jd)
            moon = array_position(directory, "moon", jd)  # geocentric
            earth = kernel[3, 399].compute(jd)
            moon_emb = kernel[3, 301].compute(jd)
            np.testing.assert_allclose(moon_emb - earth, moon, rtol=0, atol=1e-6 * np.linalg.norm(moon))
            np.testing.assert_allclose(earth, -moon / (1.0 + emrat), rtol=0, atol=1e-9 * np.linalg.norm(moon))
            assert np.array_equal(kernel[4, 499].compute(jd), np.zeros(3))
    finally:
        kernel.close()


def test_the_engine_reads_it_as_jplephem_does(spk):
    ephemeris = dynbody.Ephemeris(spk)
    kernel = jplephem_spk.SPK.open(str(spk))
    try:
        for jd in dates():
            seconds = round((jd - J2000) * 86400.0)
            days, rest = divmod(seconds, 86400.0)
            for center, target in [(0, 10), (0, 3), (3, 399), (3, 301), (0, 5)]:
                r, _ = ephemeris.state(target, center, float(seconds))
                expected = kernel[center, target].compute(J2000 + days, rest / 86400.0) * 1e3
                assert np.linalg.norm(r - expected) <= 1e-3, (center, target, jd)
    finally:
        kernel.close()
    with pytest.raises(RuntimeError, match="exists"):
        de405_module.write_spk(spk)


def test_a_scenario_runs_on_de405(spk, tmp_path):
    """The Apollo-era epoch of JEOD's runs is inside DE405 (1600–2200) as in DE421; the Moon's
    geocentric distance from the scenario's frames equals the arrays' to the 1e-6 bound."""
    path = tmp_path / "s.toml"
    path.write_text(
        f"""
[simulation]
epoch = "1968-12-21T12:51:00 TDB"
duration = 1.0
step = 1.0

[environment]
ephemeris = "{spk}"
[[environment.planets]]
name = "Earth"
[[environment.planets]]
name = "Moon"
[[environment.planets]]
name = "Sun"
"""
    )
    sim = dynbody.load_scenario(path)
    r = sim.world.relative_state("Moon.inertial", "Earth.inertial").position
    jd = 2440212.0 + (12 * 60 + 51) / 1440.0 - 0.5
    expected = array_position(de405_module.package_directory(), "moon", jd) * 1e3
    assert math.isclose(np.linalg.norm(r), np.linalg.norm(expected), rel_tol=1e-6)
