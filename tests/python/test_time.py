"""Epochs, time scales and the exact simulation clock.

Tolerances: ``tai_seconds``/``tt_seconds`` are ~4e9 s past J1900, where adjacent float64
values are 4.8e-7 s apart, so differences of two of them are good to ~1e-6 s; the ISO
strings and the nanosecond counts are exact and are compared exactly.
"""

import math

import dynbody
import pytest
from dynbody import Epoch, SimClock

FLOAT_SECONDS_TOL = 2e-6  # a few float64 spacings at 4e9 s


def test_utc_to_tai_offset_in_2026_is_37_s():
    e = Epoch("2026-12-12T00:00:00 UTC")
    assert e.iso("TAI") == "2026-12-12T00:00:37 TAI"
    assert e.iso() == e.iso("UTC") == "2026-12-12T00:00:00 UTC"
    same_reading_in_tai = Epoch("2026-12-12T00:00:00 TAI")
    assert e.tai_seconds() - same_reading_in_tai.tai_seconds() == pytest.approx(37.0, abs=FLOAT_SECONDS_TOL)


def test_leap_second_at_the_end_of_2016():
    assert Epoch("2016-12-31T23:59:59 UTC").iso("TAI") == "2017-01-01T00:00:35 TAI"  # 36 s
    assert Epoch("2017-01-01T00:00:00 UTC").iso("TAI") == "2017-01-01T00:00:37 TAI"  # 37 s
    # Two UTC seconds apart on the clock face, three SI seconds apart (23:59:60 was inserted).
    gap = Epoch("2017-01-01T00:00:01 UTC").tai_seconds() - Epoch("2016-12-31T23:59:59 UTC").tai_seconds()
    assert gap == pytest.approx(3.0, abs=FLOAT_SECONDS_TOL)


def test_tt_minus_tai_is_32_184_s():
    e = Epoch("2026-12-12T00:00:00 UTC")
    assert e.iso("TT") == "2026-12-12T00:01:09.184000000 TT"  # 37 s + 32.184 s
    assert e.tt_seconds() - e.tai_seconds() == pytest.approx(32.184, abs=FLOAT_SECONDS_TOL)


def test_tdb_and_et_at_j2000():
    j2000 = Epoch("2000-01-01T12:00:00 TDB")
    # ET/TDB seconds past J2000 are ~0 here: their magnitudes are small, so 1e-6 s is loose.
    assert j2000.tdb_seconds() == pytest.approx(0.0, abs=1e-6)
    # hifitime's ET model differs from its TDB model by < 1 ms (ET 0 is J2000 TDB per SPICE).
    assert j2000.et_seconds() == pytest.approx(0.0, abs=1e-3)
    # TDB - TT is a periodic term below 2 ms: compare the seconds fields of the ISO strings
    # ("2026-12-12T00:01:09.18... TT"), exact to the nanosecond.
    e = Epoch("2026-12-12T00:00:00 UTC")
    tt_s, tdb_s = float(e.iso("TT")[17:-3]), float(e.iso("TDB")[17:-4])
    assert tt_s == 9.184
    assert 0 < abs(tdb_s - tt_s) < 2e-3


def test_epoch_equality_is_the_same_instant_in_any_scale():
    a = Epoch("2026-12-12T00:00:00 UTC")
    b = Epoch("2026-12-12T00:00:37 TAI")
    c = Epoch("2026-12-12T00:00:01 UTC")
    assert a == b and hash(a) == hash(b)
    assert a != c and a < c and c > b
    assert (a == "2026-12-12T00:00:00 UTC") is False  # not an Epoch: not equal
    assert repr(a) == "Epoch('2026-12-12T00:00:00 UTC')"
    assert len({a, b, c}) == 2


def test_sim_clock_accumulates_exactly():
    start = Epoch("2026-12-12T00:00:00 UTC")
    clock = SimClock(start)
    float_sum = 0.0
    for _ in range(10_000):
        clock.advance(0.1)
        float_sum += 0.1
    assert clock.elapsed_nanoseconds == 1_000_000_000_000
    assert isinstance(clock.elapsed_nanoseconds, int)
    assert clock.elapsed_seconds == 1000.0
    assert float_sum != 1000.0  # why the clock counts integers
    assert clock.now() == Epoch("2026-12-12T00:16:40 UTC")
    assert clock.start == start
    assert "1000000000000 ns" in repr(clock)


def test_sim_clock_rounds_steps_to_the_nanosecond():
    clock = SimClock(Epoch("2026-01-01T00:00:00 TAI"))
    clock.advance(1.4e-9)  # rounds to 1 ns
    clock.advance(2.6e-9)  # rounds to 3 ns
    assert clock.elapsed_nanoseconds == 4
    clock.advance(math.pi)
    assert clock.elapsed_nanoseconds == 4 + 3_141_592_654


def test_epoch_parse_forms():
    assert Epoch("2026-12-12T00:00:00Z") == Epoch("2026-12-12T00:00:00 UTC")
    assert Epoch("2026-12-12T00:00:00") == Epoch("2026-12-12T00:00:00 UTC")  # UTC when absent
    assert isinstance(dynbody.Epoch("2026-12-12T00:00:00 TDB").et_seconds(), float)
