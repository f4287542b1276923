"""`Ephemeris` (the engine's own JPL SPK reader) against jplephem on the real DE421 file, and
its errors.

Times. Both readers get the same TDB instant: whole TDB seconds past J2000 ``s`` (an integer,
exact in a float). The engine takes ``s`` as is; jplephem takes the two-part Julian date
(2451545 + ⌊s/86400⌋, (s mod 86400)/86400) and forms ``(jd1 − 2451545)·86400 + jd2·86400``:
the first product is an exact integer, the second is within 1.5e-11 s of the integer rest, so
the sum rounds back to exactly ``s`` (its ulp is 5e-7 s). No time conversion separates them.

Tolerances. The position tolerance, 1 mm, is the issue's. Both readers evaluate the same
Chebyshev polynomials (DE421 has at most 13 coefficients per component) at the same
τ ∈ [−1, 1], in a different order (Clenshaw recurrence here, an explicit T_n table in
jplephem), so they differ by rounding only: about N·ε·|r| = 13 × 1.1e-16 × 2.5e11 m ≈ 4e-4 m
at worst (a barycentric Mars); measured: 3e-5 m. Velocities: jplephem differentiates the
series analytically too (T'_n recurrence, ×2/INTLEN, km/day) and the engine evaluates the
derivative recurrence (÷ RADIUS, km/s); the derivative terms carry factors up to n² ≤ 169, so
the rounding is ≲ N²·ε·|v| = 169 × 1.1e-16 × 3e4 m/s ≈ 6e-10 m/s: the bound 1e-9 m/s
(measured: 1e-11 m/s).
"""

import shutil

import dynbody
import jplephem.spk as jplephem_spk  # the independent reader (requirements-dev.txt)
import numpy as np
import pytest
from dynbody import DataFileError, EphemerisError, UnknownNameError

SECONDS_PER_DAY = 86400.0
J2000_JD = 2451545.0
POSITION_TOLERANCE = 1e-3  # m (the issue's)
VELOCITY_TOLERANCE = 1e-9  # m/s (rounding of the differentiated series, see above)

# (center, target) NAIF pairs, each a segment of DE421.
PAIRS = [(0, 10), (3, 399), (3, 301), (0, 3), (0, 4), (4, 499)]


@pytest.fixture(scope="module")
def ephemeris(de421):
    return dynbody.Ephemeris(de421)


@pytest.fixture(scope="module")
def reference(de421):
    kernel = jplephem_spk.SPK.open(str(de421))
    yield kernel
    kernel.close()


def epochs():
    """20 whole TDB seconds past J2000 spread over 1900–2050 (fixed seed), plus both ends."""
    start = dynbody.Epoch("1900-01-01T00:00:00 TDB").tdb_seconds()
    end = dynbody.Epoch("2050-01-01T00:00:00 TDB").tdb_seconds()
    rng = np.random.default_rng(20240421)
    inner = np.round(rng.uniform(start, end, 18))
    return [start, *sorted(float(s) for s in inner), end]


def jplephem_state(kernel, center, target, seconds):
    """Position (m) and velocity (m/s) of the segment (center, target) at TDB ``seconds``."""
    days, rest = divmod(seconds, SECONDS_PER_DAY)
    position, velocity = kernel[center, target].compute_and_differentiate(J2000_JD + days, rest / SECONDS_PER_DAY)
    return position * 1e3, velocity * 1e3 / SECONDS_PER_DAY  # km, km/day → m, m/s


def test_metadata(ephemeris, de421):
    assert ephemeris.name == str(de421)
    assert ephemeris.bodies == [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 199, 299, 301, 399, 499]
    segments = ephemeris.segments
    assert len(segments) == 15
    pairs = {(s["center"], s["target"]) for s in segments}
    assert set(PAIRS) <= pairs
    for s in segments:
        assert set(s) == {"target", "center", "frame", "data_type", "start", "end"}
        assert s["frame"] == 1 and s["data_type"] == 2
    start, end = ephemeris.coverage("Moon")
    assert start == min(s["start"] for s in segments) and end == max(s["end"] for s in segments)
    # 1899-07-29 .. 2053-10-09 (jplephem's listing of the file)
    assert (
        dynbody.Epoch("1899-07-29T00:00:00 TDB").tdb_seconds()
        <= start
        < dynbody.Epoch("1899-07-30T00:00:00 TDB").tdb_seconds()
    )
    assert ephemeris.coverage(0) == (-np.inf, np.inf)
    assert "15 segments" in repr(ephemeris)


def test_naif_names():
    assert dynbody.naif_id("Earth") == 399
    assert dynbody.naif_id("moon") == 301
    assert dynbody.naif_id("EMBary") == dynbody.naif_id("Earth-Moon barycentre") == 3
    assert dynbody.naif_id("ssb") == 0
    assert dynbody.naif_name(3) == "Earth-Moon barycenter"
    assert dynbody.naif_name(10) == "Sun"
    for name in ["Sun", "Mars", "Mars barycenter", "Pluto", "Moon"]:
        assert dynbody.naif_id(dynbody.naif_name(dynbody.naif_id(name))) == dynbody.naif_id(name)
    with pytest.raises(UnknownNameError, match="Vulcan"):
        dynbody.naif_id("Vulcan")
    with pytest.raises(UnknownNameError, match="12345"):
        dynbody.naif_name(12345)


def test_states_match_jplephem(ephemeris, reference):
    worst_position = worst_velocity = 0.0
    for center, target in PAIRS:
        for seconds in epochs():
            position, velocity = ephemeris.state(target, center, seconds)
            assert position.shape == (3,) and velocity.shape == (3,)
            ref_position, ref_velocity = jplephem_state(reference, center, target, seconds)
            dp = np.max(np.abs(position - ref_position))
            dv = np.max(np.abs(velocity - ref_velocity))
            assert dp <= POSITION_TOLERANCE, (center, target, seconds, dp)
            assert dv <= VELOCITY_TOLERANCE, (center, target, seconds, dv)
            worst_position, worst_velocity = max(worst_position, dp), max(worst_velocity, dv)
    print(f"DE421 vs jplephem: max |Δr| = {worst_position:.3g} m, max |Δv| = {worst_velocity:.3g} m/s")


def test_chained_states(ephemeris, reference):
    """Pairs that are not one segment: the Moon relative to the Earth goes through their
    common node (EMB), the Earth relative to the Sun through the barycentre; each is the
    corresponding sum of segments (tolerance: twice the per-segment one)."""
    for seconds in epochs()[::4]:
        moon, moon_v = ephemeris.state("Moon", "Earth", seconds)
        m, mv = jplephem_state(reference, 3, 301, seconds)
        e, ev = jplephem_state(reference, 3, 399, seconds)
        assert np.max(np.abs(moon - (m - e))) <= 2 * POSITION_TOLERANCE
        assert np.max(np.abs(moon_v - (mv - ev))) <= 2 * VELOCITY_TOLERANCE
        earth, _ = ephemeris.state(399, 10, seconds)
        b, _ = jplephem_state(reference, 0, 3, seconds)
        s, _ = jplephem_state(reference, 0, 10, seconds)
        assert np.max(np.abs(earth - (b + e - s))) <= 3 * POSITION_TOLERANCE
        # reversing the pair negates the state exactly
        back, back_v = ephemeris.state("Earth", "Moon", seconds)
        np.testing.assert_array_equal(back, -moon)
        np.testing.assert_array_equal(back_v, -moon_v)


def test_epoch_forms_agree(ephemeris):
    """An Epoch, its text and its TDB seconds give the same state (whole seconds: all exact)."""
    epoch = dynbody.Epoch("2021-03-04T05:06:07 TDB")
    seconds = epoch.tdb_seconds()
    assert seconds == round(seconds)
    a = ephemeris.state("Mars", "SSB", epoch)
    b = ephemeris.state(499, 0, seconds)
    c = ephemeris.state("mars", "solar system barycenter", "2021-03-04T05:06:07 TDB")
    d = ephemeris.state(np.int64(499), np.int32(0), np.float64(seconds))  # numpy scalars
    for x, y, z, w in zip(a, b, c, d):
        np.testing.assert_array_equal(x, y)
        np.testing.assert_array_equal(x, z)
        np.testing.assert_array_equal(x, w)
    # a UTC epoch is converted to TDB: TDB − UTC = 37 s + 32.184 s + (TDB − TT), the last
    # periodic and below 1.7 ms, so the states are within 2 ms of motion of each other
    utc = ephemeris.state("Mars", "SSB", dynbody.Epoch("2021-03-04T05:06:07 UTC"))
    later = ephemeris.state("Mars", "SSB", seconds + 69.184)
    assert np.max(np.abs(utc[0] - later[0])) < 2e-3 * np.linalg.norm(a[1])


def test_epoch_outside_the_span(ephemeris):
    start, end = ephemeris.coverage("Earth")
    with pytest.raises(EphemerisError, match="covers") as info:
        ephemeris.state("Earth", "EMB", end + 86400.0)
    assert "Earth" in str(info.value) and isinstance(info.value, ValueError)
    with pytest.raises(EphemerisError):
        ephemeris.state(10, 0, dynbody.Epoch("1850-01-01T00:00:00 TDB"))
    with pytest.raises(dynbody.NonFiniteError):
        ephemeris.state(10, 0, float("nan"))


def test_unknown_bodies(ephemeris):
    with pytest.raises(EphemerisError, match="599") as info:
        ephemeris.state(599, 0, 0.0)  # Jupiter itself: DE421 has only its barycentre
    assert "499" in str(info.value)  # the message lists the file's bodies
    with pytest.raises(EphemerisError, match="Vulcan"):
        ephemeris.state("Vulcan", "SSB", 0.0)
    with pytest.raises(EphemerisError):
        ephemeris.coverage(599)
    with pytest.raises(TypeError):
        ephemeris.state(3.5, 0, 0.0)
    with pytest.raises(TypeError):
        ephemeris.state(399, 0, [0.0])
    with pytest.raises(TypeError):
        ephemeris.state(True, 0, 0.0)


def test_missing_file(tmp_path):
    missing = tmp_path / "nowhere.bsp"
    with pytest.raises(DataFileError, match="nowhere.bsp") as info:
        dynbody.Ephemeris(missing)
    assert isinstance(info.value, OSError) and "not found" in str(info.value)


def test_corrupt_files(tmp_path, de421):
    truncated = tmp_path / "truncated.bsp"
    truncated.write_bytes(de421.read_bytes()[:200_000])  # the segment data end long after
    with pytest.raises(DataFileError, match="truncated.bsp"):
        dynbody.Ephemeris(truncated)
    short = tmp_path / "short.bsp"
    short.write_bytes(de421.read_bytes()[:500])  # not even the file record
    with pytest.raises(DataFileError, match="short.bsp"):
        dynbody.Ephemeris(short)
    text = tmp_path / "text.bsp"
    text.write_text("this is not a DAF file\n" * 100)
    with pytest.raises(DataFileError, match="text.bsp"):
        dynbody.Ephemeris(text)
    # an intact copy loads (the failures above are the content's, not the directory's)
    copy = tmp_path / "copy.bsp"
    shutil.copyfile(de421, copy)
    assert dynbody.Ephemeris(copy).bodies == dynbody.Ephemeris(de421).bodies


def test_found_on_the_data_path(de421):
    """A bare file name is looked up in DYNBODY_DATA_PATH, which the package filled with
    skyfield-data's directory at import."""
    assert str(de421.parent) in dynbody.data_path()
    assert dynbody.Ephemeris("de421.bsp").name == str(de421)
