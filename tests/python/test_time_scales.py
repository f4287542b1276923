"""dynbody's time scales against ERFA (pyerfa, the C library; independent of
the Rust `sofars` port that dynbody calls) over 1960–2100, every parse form, the leap second,
and the rejections; item 10: short messages for durations that cannot be represented.

Tolerance: 1 ns for every pair of scales (the requirement). Its budget: dynbody rounds an instant to
the nanosecond once (≤ 0.5 ns); ERFA's two-part Julian dates with a day fraction below 1
resolve 1.1e-16 day = 1e-11 s per step of a chain; TDB − TT evaluated at TT instead of TDB
(ERFA's tttdb with dtdb(TT), dynbody's fixed point) differs by < 1e-12 s. Everything else is
exact arithmetic, so 1 ns has a margin of 2.
"""

import math
import warnings

import dynbody
import erfa
import numpy as np
import pytest
from dynbody import EopTable, Epoch, TimeError, UnknownNameError

NS = 1e-9
TOLERANCE = 1.0 * NS  # s; see the module docstring
DAY = 86400.0
SCALES = ["UTC", "TAI", "TT", "TDB", "TCB", "TCG"]


@pytest.fixture(autouse=True)
def _quiet_erfa():
    # ERFA warns "dubious year" for UTC more than 5 years after its table's release: the
    # sweep goes to 2100 on purpose (TAI − UTC then stays at its last value, as in dynbody).
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", erfa.ErfaWarning)
        yield


# --- ERFA's chains between the scales (vectorized over arrays of two-part JDs) -----------


def _dtdb(jd1, jd2):
    # TDB − TT at the geocentre (u = v = 0: the UT and longitude arguments have no effect).
    return erfa.dtdb(jd1, jd2, 0.0, 0.0, 0.0, 0.0)


TO_TAI = {
    "UTC": erfa.utctai,
    "TAI": lambda a, b: (a, b),
    "TT": erfa.tttai,
    "TDB": lambda a, b: erfa.tttai(*erfa.tdbtt(a, b, _dtdb(a, b))),
    "TCB": lambda a, b: TO_TAI["TDB"](*erfa.tcbtdb(a, b)),
    "TCG": lambda a, b: erfa.tttai(*erfa.tcgtt(a, b)),
}


def _tt_to_tdb(a, b):
    return erfa.tttdb(a, b, _dtdb(a, b))


FROM_TAI = {
    "UTC": erfa.taiutc,
    "TAI": lambda a, b: (a, b),
    "TT": erfa.taitt,
    "TDB": lambda a, b: _tt_to_tdb(*erfa.taitt(a, b)),
    "TCB": lambda a, b: erfa.tdbtcb(*_tt_to_tdb(*erfa.taitt(a, b))),
    "TCG": lambda a, b: erfa.tttcg(*erfa.taitt(a, b)),
}


def seconds_between(a, b):
    """(a − b) in seconds for two-part JDs (arrays), subtracting like parts first."""
    return ((np.asarray(a[0]) - np.asarray(b[0])) + (np.asarray(a[1]) - np.asarray(b[1]))) * DAY


# --- the epochs of the sweep ----------------------------------------------------------------


def _table_changes():
    """The UTC days on which ERFA's TAI − UTC changes formula (the 1961–1972 rate changes and
    steps, the leap seconds): found by scanning erfa.dat day by day from 1960 to 2020."""
    start = 2436934.5  # 1960-01-01
    changes = []
    previous = None
    for k in range(int(2458850.5 - start)):
        iy, im, iday, _ = erfa.jd2cal(start + k, 0.0)
        dat0 = erfa.dat(iy, im, iday, 0.0)
        rate = 2.0 * (erfa.dat(iy, im, iday, 0.5) - dat0)
        if previous is not None and (abs(dat0 - previous[0] - previous[1]) > 1e-9 or abs(rate - previous[1]) > 1e-12):
            changes.append(start + k)
        previous = (dat0, rate)
    return changes


CHANGES = _table_changes()


def sweep_tai():
    """TAI two-part JDs (jd1 = 0h, jd2 = whole nanoseconds / 86400e9): a seeded random time of
    day every ~12 days over 1960-01-02 to 2100-12-31 (4250 epochs), plus around every change
    of TAI − UTC: 2 s, 1 s, 0.5 s and 1 ns before the end of the UTC day, 0h and 0h + 1 ns of
    the next day, and on days longer than 86 400 s 23:59:60 and the middle of the extra time
    (23:59:60.5 on a leap-second day)."""
    rng = np.random.default_rng(13_5)
    jd_start, jd_end = 2436934.5, 2488433.5  # 1960-01-01, 2100-12-31
    days = np.linspace(jd_start + 1.0, jd_end, 4250).round() - 0.5
    ns = rng.integers(0, 86_400 * 10**9, size=days.size)
    tai = [(d, n / 86_400e9) for d, n in zip(days, ns.tolist())]
    for change in CHANGES:
        before = change - 1.0
        iy, im, iday, _ = erfa.jd2cal(before, 0.0)
        length = (
            DAY
            + (erfa.dat(*erfa.jd2cal(change, 0.0)[:3], 0.0) - erfa.dat(iy, im, iday, 0.0))
            - 2.0 * (erfa.dat(iy, im, iday, 0.5) - erfa.dat(iy, im, iday, 0.0))
        )
        marks = [length - 2.0, length - 1.0, length - 0.5, length - NS]
        if length > DAY:  # a leap second, or a pre-1972 positive step: 23:59:60 and within it
            marks += [DAY, (DAY + length) / 2.0]
        utc = [(before, s / length) for s in marks] + [(change, 0.0), (change, NS / DAY)]
        for u in utc:
            a, b = erfa.utctai(*u)
            # to whole nanoseconds of TAI on the day of jd1 = x.5
            d = math.floor(a + b - 0.5) + 0.5
            n = round(((a - d) + b) * 86_400e9)
            tai.append((d, n / 86_400e9))
    return np.array([t[0] for t in tai]), np.array([t[1] for t in tai])


TAI = sweep_tai()
EPOCHS = [Epoch.from_jd(a, b, "TAI") for a, b in zip(*TAI)]


def test_sweep_is_large_and_covers_every_table_change():
    # ERFA's table: 14 pre-1972 expressions (13 changes after the first) and 28 leap seconds.
    assert len(CHANGES) == 13 + 28
    assert len(EPOCHS) > 4000
    assert EPOCHS[0].iso("UTC").startswith("1960-") and EPOCHS[4249].iso("TT").startswith("2100-")
    assert "1961-08-01T00:00:00 UTC" in {e.iso("UTC") for e in EPOCHS}


def _in_utc_overlap(tai):
    """Whether TAI two-part JDs fall in the ≤ 3.2 ns after 0h UTC of a day that follows a
    pre-1972 step with a drift, where ERFA's UTC → TAI formula is double-valued (the end of the
    earlier day maps past the start of the next by step × rate / 86400 s): ERFA's taiutc, an
    iteration, returns either day there; dynbody reads the next day."""
    flags = np.zeros(np.shape(tai[0]), dtype=bool)
    for change in CHANGES:
        if change > 2441317.5:  # 1972-01-01: the last such day
            break
        start = erfa.utctai(change, 0.0)
        after = seconds_between(tai, start)
        # from 1 ns before (the sweep's instants are ERFA's rounded to the nanosecond)
        flags |= (after > -1.0 * NS) & (after < 3.3 * NS)
    return flags


def test_item5_time_scales_agree_with_erfa_1960_2100():
    """Every scale read from the same instants as ERFA reads them, and every ordered pair
    (X, Y): ERFA's X date converted by dynbody to Y against ERFA's chain X → Y. UTC outputs are
    also mapped back by ERFA's utctai, which must give the instant (to 1 ns) everywhere; their
    labels match ERFA's taiutc to 1 ns except in the documented ≤ 3.2 ns overlaps after the
    pre-1972 steps, where ERFA's own inverse is double-valued (checked there to 3.3 ns)."""
    worst = {}
    overlap = _in_utc_overlap(TAI)
    assert 1 <= overlap.sum() <= 40
    erfa_dates = {s: FROM_TAI[s](*TAI) for s in SCALES}
    for source in SCALES:
        from_source = [Epoch.from_jd(a, b, source) for a, b in zip(*erfa_dates[source])]
        source_tai = TO_TAI[source](*erfa_dates[source])
        for target in SCALES:
            if target == source:
                continue
            ours = np.array([e.jd(target) for e in from_source]).T
            theirs = FROM_TAI[target](*source_tai)
            error = np.abs(seconds_between(ours, theirs))
            if target == "UTC":
                assert np.max(error[overlap]) <= 3.3 * NS, (source, np.max(error[overlap]))
                back = np.abs(seconds_between(erfa.utctai(*ours), source_tai))
                worst[(source, "UTC (by utctai)")] = np.max(back)
                error = error[~overlap]
            worst[(source, target)] = np.max(error)
    report = ", ".join(f"{a}->{b} {v / NS:.3f} ns" for (a, b), v in sorted(worst.items()))
    print("max |dynbody - ERFA|:", report)
    bad = {pair: v for pair, v in worst.items() if not v <= TOLERANCE}
    assert not bad, report


def test_ut1_agrees_with_erfa_given_the_tables_ut1_minus_utc(finals):
    """UT1 from finals2000A.all: ERFA's utcut1/ut1utc given the table's interpolated UT1 − UTC
    at the epoch's UTC quasi-MJD (the MJD of ``jd("UTC")``; dynbody interpolates UT1 − TAI in
    the same argument, which is linear in time between the daily rows, through leap seconds
    too)."""
    table = EopTable(finals)
    first, last = table.span_mjd
    # Left out: the last 10 ns of a UTC day, where ERFA's utcut1 takes TAI − UTC of the day that
    # jd2cal finds from the quasi-JD, which rounds to the next day (off by a leap second).
    epochs = [e for e in EPOCHS if first <= _mjd_utc(e) <= last and e.jd("UTC")[1] < 1.0 - 1e-13]
    assert len(epochs) > 1000 and any(":60" in e.iso("UTC") for e in epochs)
    worst_forward = worst_back = 0.0
    for e in epochs:
        utc = e.jd("UTC")
        dut1 = table.at_mjd_utc(_mjd_utc(e))["ut1_minus_utc"]
        ut1 = e.jd("UT1", eop=table)
        worst_forward = max(worst_forward, abs(seconds_between(ut1, erfa.utcut1(*utc, dut1))))
        back = Epoch.from_jd(*ut1, "UT1", eop=table).jd("UTC")
        worst_back = max(worst_back, abs(seconds_between(back, erfa.ut1utc(*ut1, dut1))))
    print(f"max |dynbody - ERFA| UTC->UT1 {worst_forward / NS:.3f} ns, UT1->UTC {worst_back / NS:.3f} ns")
    assert worst_forward <= TOLERANCE and worst_back <= TOLERANCE
    # ISO text in UT1, parsed back with the table.
    e = Epoch("2024-05-10T06:00:00 UTC")
    text = e.iso("UT1", eop=table)
    assert text.endswith(" UT1") and Epoch(text, eop=table) == e


def _mjd_utc(epoch):
    """The UTC quasi-MJD of an epoch (ERFA's: the fraction is of that UTC day's length)."""
    jd1, jd2 = epoch.jd("UTC")
    return (jd1 - 2400000.5) + jd2


def test_ut1_needs_a_table_and_its_span(finals):
    with pytest.raises(TimeError, match="UT1 needs Earth-orientation parameters"):
        Epoch("2024-01-01T00:00:00 UTC").iso("UT1")
    with pytest.raises(TimeError, match="UT1 needs Earth-orientation parameters"):
        Epoch("2024-01-01T00:00:00 UT1")
    table = EopTable(finals)
    with pytest.raises(dynbody.EphemerisError, match="outside the table"):
        Epoch("1965-01-01T00:00:00 UTC").jd("UT1", eop=table)


# --- the reported defects, each of which the old code failed ---------------------------


def _erfa_tt_seconds_of_label(scale, label_jd):
    """ERFA: TT − (the label read as TT), seconds, for a label in TCB or TCG."""
    tt = (
        erfa.tdbtt(*erfa.tcbtdb(*label_jd), _dtdb(*erfa.tcbtdb(*label_jd))) if scale == "TCB" else erfa.tcgtt(*label_jd)
    )
    return seconds_between(tt, label_jd)


@pytest.mark.parametrize("scale", ["TCB", "TCG"])
def test_item5_tcb_and_tcg_labels_are_where_erfa_puts_them(scale):
    # 2024-01-01T00:00:00 TCB is 23.0 s before the same TT label (hifitime put it 9.0 s after).
    label = Epoch(f"2024-01-01T00:00:00 {scale}")
    ours = (label.tai_seconds() - Epoch("2024-01-01T00:00:00 TT").tai_seconds()) + 0.0
    theirs = _erfa_tt_seconds_of_label(scale, (2460310.5, 0.0))
    # tai_seconds are floats of 3.9e9 s (spacing 4.8e-7 s): the comparison is to 1e-6 s here;
    # the nanosecond agreement is in the sweep and in jd() below.
    assert ours == pytest.approx(theirs, abs=1e-6)
    assert seconds_between(label.jd("TT"), (2460310.5, 0.0)) == pytest.approx(theirs, abs=TOLERANCE)
    assert label.iso(scale) == f"2024-01-01T00:00:00 {scale}"
    if scale == "TCB":
        assert -23.1 < theirs < -22.9


def test_item5_jd_and_mjd_forms_in_every_scale_match_the_iso_form():
    for scale in ["UTC", "TAI", "TT", "TDB", "TCB", "TCG", "ET", "GPST"]:
        iso = Epoch(f"2024-05-02T06:00:00 {scale}")
        for text in [f"JD 2460432.75 {scale}", f"MJD 60432.25 {scale}", f"jd 2460432.75 {scale.lower()}"]:
            assert Epoch(text) == iso, text
        # SEC x S is JD (2451545 + x/86400) S
        assert Epoch(f"SEC 767901600 {scale}") == iso
    # the old JD … TDB differed from the ISO path by 1.6 ms
    assert Epoch("JD 2451545.0 TDB") == Epoch("2000-01-01T12:00:00 TDB")


def test_item5_sec_tdb_keeps_every_digit():
    # the old SEC … TDB went through one float: 2.5e-8 s off at 7.6e8 s
    e = Epoch("SEC 757382469.123456789 TDB")
    assert e.iso("TDB") == "2024-01-01T12:01:09.123456789 TDB"
    assert e.scale == "TDB" and repr(e) == "Epoch('2024-01-01T12:01:09.123456789 TDB')"
    jd1, jd2 = e.jd("TDB")
    # jd() is the reading of the instant, which is the label rounded to the nanosecond: within
    # 0.5 ns of it (plus 1e-11 s of the float day fraction)
    assert jd1 == 2460310.5 and jd2 * DAY == pytest.approx(43269.123456789, abs=0.51 * NS)


def test_item5_lower_case_scales_and_day_of_year_dates():
    assert Epoch("2024-05-02T06:00:00 tdb") == Epoch("2024-05-02T06:00:00 TDB")
    assert Epoch("2024-123T06:00:00 TT") == Epoch("2024-05-02T06:00:00 TT")
    assert Epoch("2023-365T23:59:59 utc") == Epoch("2023-12-31T23:59:59 UTC")
    assert Epoch("2024-366T00:00:00 tai") == Epoch("2024-12-31T00:00:00 TAI")


def test_item5_leap_second_is_kept_and_printed():
    leap = Epoch("2016-12-31T23:59:60 UTC")
    assert leap.iso("UTC") == "2016-12-31T23:59:60 UTC"
    assert leap != Epoch("2016-12-31T23:59:59 UTC")
    assert leap.iso("TAI") == "2017-01-01T00:00:36 TAI"
    assert Epoch("2016-12-31T23:59:60.25 UTC").iso() == "2016-12-31T23:59:60.250000000 UTC"
    # its quasi-JD is ERFA's (a day of 86 401 s)
    jd1, jd2 = Epoch("2016-12-31T23:59:60.5 UTC").jd("UTC")
    assert jd1 == 2457753.5 and jd2 == pytest.approx(86400.5 / 86401.0, abs=1e-15)
    back = erfa.d2dtf("UTC", 3, jd1, jd2)
    assert tuple(back[3]) == (23, 59, 60, 500)
    for text in ["2024-01-01T23:59:60 UTC", "2016-12-31T23:59:60 TT", "2016-12-31T12:00:60 UTC"]:
        with pytest.raises(TimeError) as info:
            Epoch(text)
        assert text in str(info.value)


@pytest.mark.parametrize(
    ("utc", "iy", "im", "iday"),
    [("1968-12-21T00:00:00", 1968, 12, 21), ("1962-06-01T06:00:00", 1962, 6, 1), ("1960-01-01T00:00:00", 1960, 1, 1)],
)
def test_item5_utc_before_1972_follows_the_drift_formula(utc, iy, im, iday):
    e = Epoch(f"{utc} UTC")
    fraction = (int(utc[11:13]) * 3600 + int(utc[14:16]) * 60) / DAY
    offset = erfa.dat(iy, im, iday, fraction)  # 7.02549 s on 1968-12-21
    tai = Epoch(f"{utc} TAI")
    ours = seconds_between(e.jd("TAI"), tai.jd("TAI"))
    assert ours == pytest.approx(offset, abs=TOLERANCE)
    if iy == 1968:
        assert ours == pytest.approx(7.02549, abs=TOLERANCE)


def test_utc_before_1960_and_outside_the_span_is_rejected():
    for text, rule in [
        ("1959-12-31T23:59:59 UTC", "UTC began on 1960-01-01"),
        ("1599-12-31T00:00:00 TT", "supported span"),
        ("2201-06-01T00:00:00 TDB", "supported span"),
        ("JD 1e12 TT", "supported span"),
        ("2024-01-01T00:00:00 GMT", "unknown time scale 'GMT'"),
        ("2024-13-01T00:00:00 TT", "month 13"),
        ("2024-01-01T00:00:00+01:00 TDB", "UTC offset"),
        ("MJD 60000", "<time scale>"),
        ("SEC 12,5 TDB", "not a decimal number"),
    ]:
        with pytest.raises(TimeError) as info:
            Epoch(text)
        assert text in str(info.value) and rule in str(info.value), str(info.value)
    # 1959 in TAI is fine, it just has no UTC
    old = Epoch("1959-06-01T00:00:00 TAI")
    with pytest.raises(TimeError, match="UTC began on 1960-01-01"):
        old.iso("UTC")
    assert old.iso("TDB").startswith("1959-06-01T00:00:32.18")
    with pytest.raises(UnknownNameError):
        old.iso("GMT")
    with pytest.raises(dynbody.NonFiniteError):
        Epoch.from_jd(math.nan, 0.0, "TT")


def test_every_documented_iso_form():
    utc = Epoch("2024-05-02T00:00:00 UTC")
    for text in [
        "2024-05-02T00:00:00Z",
        "2024-05-02T00:00:00.000000000z",
        "2024-05-02",
        "2024-05-02 00:00",
        "2024-05-02T02:00:00+02:00",
        "2024-05-01T20:00:00-0400",
        "2024-05-02T00:00:00",
        "2024-123",
        "  2024-05-02T00:00:00   UTC ",
    ]:
        assert Epoch(text) == utc, text
        assert Epoch(text).scale == "UTC"
    assert Epoch("2024-05-02T00:00:00,5 TT") == Epoch("2024-05-02T00:00:00.5 TT")
    # sub-nanosecond digits are rounded once, to the nearest nanosecond
    assert Epoch("2024-05-02T00:00:00.0000000016 TAI").iso("TAI") == "2024-05-02T00:00:00.000000002 TAI"
    for scale, alias in [("GPST", "GPS"), ("QZSST", "QZSS")]:
        assert Epoch(f"2024-05-02T00:00:00 {alias}") == Epoch(f"2024-05-02T00:00:00 {scale}")


def test_iso_and_jd_in_every_scale_round_trip():
    e = Epoch("2031-07-04T16:20:00.123456789 UTC")
    for scale in ["UTC", "TAI", "TT", "TDB", "TCB", "TCG", "ET", "GPST", "GST", "BDT", "QZSST"]:
        text = e.iso(scale)
        assert text.endswith(f" {scale}") and Epoch(text) == e, text
        assert Epoch.from_jd(*e.jd(scale), scale) == e
        assert Epoch(text).scale == scale


def test_tdb_seconds_are_erfas():
    e = Epoch("2024-01-01T00:00:00 UTC")
    tt = erfa.taitt(2460310.5, 37.0 / DAY)
    tdb = _tt_to_tdb(*tt)
    expected = seconds_between(tdb, (2451545.0, 0.0))
    # a float of 7.6e8 s: spacing 1.2e-7 s
    assert e.tdb_seconds() == pytest.approx(float(expected), abs=2e-7)
    assert Epoch("2000-01-01T12:00:00 TDB").tdb_seconds() == 0.0
    # SPICE's ET is its own model: within 38 µs of ERFA's TDB (conventions page)
    assert abs(e.et_seconds() - e.tdb_seconds()) < 38e-6


def test_environment_tdb_model_is_within_the_documented_distance_of_erfa():
    """The World's step evaluates ephemerides at TT + 1.658 ms·sin(g + 0.0167 sin g) (the
    SPICE/hifitime closed form, env/environment.rs); docs/conventions.md states that it is
    within 60 µs of ERFA's TDB over 1960–2100 (59.2 µs at most, rms 20 µs, sampled every
    1.2 hours here as for the figure)."""
    days = np.arange(0.0, 2488434.5 - 2436934.5, 0.05)  # 1960-01-01 to 2101-01-01
    tt = (2436934.5 - 2451545.0 + days) * DAY

    def periodic(t):
        g = np.radians(357.528) + 1.990910018065731e-7 * t
        return 1.658e-3 * np.sin(g + 1.67e-2 * np.sin(g))

    difference = periodic(tt + periodic(tt)) - _dtdb(np.full_like(days, 2436934.5), days)
    assert 55e-6 < np.max(np.abs(difference)) < 60e-6
    assert np.sqrt(np.mean(difference**2)) == pytest.approx(20e-6, abs=1e-6)


# --- item 10 ------------------------------------------------------------------------------


def test_item10_unrepresentable_step_has_a_short_message():
    w = dynbody.World()
    with pytest.raises(TimeError) as info:
        w.step(1e300)
    message = str(info.value)
    assert "1e300 s" in message and "longest accepted duration (±2e10 s" in message
    assert len(message) < 200, message
    with pytest.raises(TimeError, match="1e-300 s is not at least one nanosecond"):
        w.step(1e-300)
    clock = dynbody.SimClock(Epoch("2026-01-01T00:00:00 UTC"))
    with pytest.raises(TimeError, match="-1e300 s"):
        clock.advance(-1e300)
    assert clock.elapsed_nanoseconds == 0
