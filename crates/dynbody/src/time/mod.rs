//! Epochs, time scales and the simulation clock.
//!
//! # Design
//!
//! An instant is a hifitime [`Epoch`] holding an exact integer count of TAI nanoseconds
//! (every epoch dynbody makes is in TAI, or in TT for the clock, which differs from TAI by an
//! exact constant). hifitime is kept for that: exact integer arithmetic, ordering, hashing and
//! serde, used across the engine. Its *scale conversions* are not used for the scales it gets
//! wrong against IAU SOFA / ERFA (hifitime 4.3: TCB and TCG off by tens of seconds, TDB by its
//! 1.658 ms closed form, UTC before 1972 taken as TAI, `23:59:60` folded into `23:59:59`, JD/MJD
//! only in some scales and through one `f64`). [`scales`] does them instead: UTC from ERFA's
//! ΔAT table (`sofars::ts::dat`, with the 1960–1972 drift formulas and the leap seconds), TT,
//! TCG, TDB (ERFA's `dtdb` series) and TCB by the IAU 2000/2006 definitions, UT1 from an
//! [`EopTable`]. A reading of a scale is a [`ScaleTime`] (the day and the
//! time of day in integer nanoseconds plus a sub-nanosecond fraction), so that a conversion
//! rounds once, to the instant's nanosecond: every pair of scales agrees with ERFA to 1 ns over
//! 1960–2100 (tests/python/test_time_scales.py, against pyerfa).
//!
//! The environment's step does not use these conversions for the ephemeris argument: it takes
//! TDB = TT + 1.658 ms·sin(g + 0.0167 sin g) (the SPICE/hifitime closed form, fast; see
//! `env::environment::EnvironmentTime`), which differs from ERFA's TDB by up to 59 µs over
//! 1960–2100 (rms 20 µs; the conventions page, *Time*). Direct ephemeris queries with an
//! [`Epoch`] (Python's `Ephemeris.state`) use the epoch's ERFA TDB, so TDB text is evaluated
//! exactly where it says.
//!
//! Simulation time is a [`SimClock`]: a start epoch plus an elapsed [`Duration`] accumulated by
//! exact integer addition, so that ten steps of 0.1 s are exactly 1 s and a run of 10⁸ steps
//! has no round-off drift.

mod clock;
pub(crate) mod eop;
mod parse;
pub mod scales;

pub use clock::{duration_from_seconds, SimClock, MAX_DURATION_SECONDS};
pub use hifitime::{Duration, Epoch, TimeScale};
pub use scales::{
    epoch_from_julian_date, epoch_from_reading, epoch_from_tai_ns, format_epoch, julian_date, reading,
    tai_ns, Scale, ScaleTime,
};

use crate::error::{Error, Result};
pub use eop::{EopTable, EopValues};

/// Parses an epoch (see [`parse_epoch_with_eop`] for every form); `UT1` needs an EOP table and
/// is rejected here.
pub fn parse_epoch(text: &str) -> Result<Epoch> {
    Ok(parse::parse(text, None)?.0)
}

/// How a UTC reading before 1972-01-01 becomes an instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UtcBefore1972 {
    /// The official UTC (ERFA's `dat`): from 1961 to 1971 TAI − UTC follows the drift
    /// formulas of the time (1.42 s in 1961 to 9.89 s at the end of 1971); before 1960 there is
    /// no UTC. The default.
    #[default]
    Erfa,
    /// JEOD's table: TAI − UTC = 10 s for every date before 1972 (its Apollo runs rely on
    /// it). On 1968-12-21 (Apollo 8) the two differ by 2.97 s (ERFA: 7.03 s).
    Jeod,
}

crate::error::named_choices!(UtcBefore1972, "UTC before 1972", {
    Erfa => "erfa",
    Jeod => "jeod",
});

/// Parses an epoch (as [`parse_epoch_with_eop`]) reading UTC before 1972 as `utc` says.
pub fn parse_epoch_with_utc(text: &str, eop: Option<&EopTable>, utc: UtcBefore1972) -> Result<Epoch> {
    Ok(parse::parse_with(text, eop, utc)?.0)
}

/// Parses an epoch and tells the scale it was written in (for display in that scale).
pub fn parse_epoch_and_scale(text: &str, eop: Option<&EopTable>) -> Result<(Epoch, Scale)> {
    parse::parse(text, eop)
}

/// Parses an epoch, with an EOP table for `UT1` epochs. The single parser of epoch text
/// (scenarios, `World.set_epoch`, Python's `Epoch` all come here).
///
/// Accepted forms (leading and trailing blanks ignored; letters in any case):
///
/// - **Calendar date** `YYYY-MM-DD`, optionally followed by `T` (or one space) and a time
///   `HH:MM` or `HH:MM:SS` or `HH:MM:SS.fraction` (any number of digits, `.` or `,`; rounded
///   to the nanosecond), optionally followed by a zone or a scale:
///   `2024-01-01T00:00:00 UTC`, `2024-01-01 12:30 tdb`, `2024-01-01` (0h).
/// - **Day of the year** `YYYY-DDD` in place of `YYYY-MM-DD` (`2024-123T06:00:00 TT`).
/// - **Zone**: `Z` (UTC) or a UTC offset `±HH:MM` / `±HHMM` / `±HH` right after the time
///   (`2024-01-01T01:00:00+01:00` is `2024-01-01T00:00:00 UTC`); only with UTC.
/// - **Scale**: a space and one of UTC, TAI, TT, TDB, TCB, TCG, UT1, ET, GPST (or GPS), GST,
///   BDT, QZSST (or QZSS). No scale and no zone: UTC.
/// - **Numbers** `JD x S`, `MJD x S`, `SEC x S` with a decimal number `x` (sign, point and
///   exponent allowed; parsed exactly, never through one `f64`) and a scale `S` (required):
///   the Julian date, the modified Julian date (JD − 2400000.5), and the seconds past J2000
///   of the scale, defined as `JD (2451545.0 + x/86400) S` (for the uniform scales, the time
///   elapsed on that scale since 2000-01-01T12:00:00 read on it). For UTC a JD or MJD is
///   ERFA's quasi-JD (the day fraction is the UTC time of day over that day's length, 86 401 s
///   on a day with a leap second), and SEC counts 86 400 s per day like POSIX time.
///
/// Rules (each rejection is an [`Error::Time`] naming the text and the rule):
///
/// - the supported span: instants from 1600-01-01T00:00:00 TAI to the end of 2200 (TAI);
/// - UTC begins on 1960-01-01T00:00:00 UTC; earlier UTC is rejected;
/// - seconds are below 60, except `23:59:60.x` UTC on a day that ends with a leap second
///   (and the pre-1972 days that ended with a step: their last minute lasts 60 s plus the
///   step, so 1961-07-31 ended at 23:59:59.95);
/// - a real month, day, hour, minute; the day of the year in 1–365 (366);
/// - UT1 needs `eop` and an instant inside its span ([`Error::Ephemeris`] outside it);
/// - unknown scales, malformed numbers, a zone with a scale other than UTC.
pub fn parse_epoch_with_eop(text: &str, eop: Option<&EopTable>) -> Result<Epoch> {
    Ok(parse::parse(text, eop)?.0)
}

/// Parses a time-scale name (see [`Scale::from_name`]: UTC, TAI, TT, TDB, TCB, TCG, UT1, ET,
/// GPST/GPS, GST, BDT, QZSST/QZSS; case-insensitive).
///
/// Errors: [`Error::UnknownName`] naming the name.
pub fn parse_time_scale(name: &str) -> Result<Scale> {
    Scale::from_name(name).ok_or_else(|| Error::UnknownName {
        kind: "time scale",
        name: name.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tai(text: &str) -> i128 {
        tai_ns(&parse_epoch(text).unwrap_or_else(|e| panic!("{text}: {e}")))
    }

    fn iso(text: &str, scale: Scale) -> String {
        format_epoch(&parse_epoch(text).unwrap(), scale, None).unwrap()
    }

    fn rejected(text: &str) -> String {
        match parse_epoch(text) {
            Err(error @ Error::Time { .. }) => {
                let message = error.to_string();
                assert!(
                    message.contains(text.trim()),
                    "'{message}' does not name '{text}'"
                );
                message
            }
            other => panic!("{text}: {other:?}"),
        }
    }

    /// TAI − UTC has been 37 s since 2017-01-01 (IERS Bulletin C); TT − TAI = 32.184 s by
    /// definition; TDB − TT is periodic with amplitude ~1.7 ms (Fairhead & Bretagnon).
    #[test]
    fn time_scales_differ_by_the_defined_offsets() {
        assert_eq!(
            iso("2026-12-12T05:00:00 UTC", Scale::Tai),
            "2026-12-12T05:00:37 TAI"
        );
        assert_eq!(
            iso("2026-12-12T05:00:00 UTC", Scale::Tt),
            "2026-12-12T05:01:09.184000000 TT"
        );
        let tdb_minus_tt = (tai("2026-12-12T05:00:00 TT") - tai("2026-12-12T05:00:00 TDB")) as f64 * 1e-9;
        assert!(
            tdb_minus_tt.abs() < 1.7e-3 && tdb_minus_tt != 0.0,
            "TDB-TT = {tdb_minus_tt}"
        );
        // The same instant written in another scale parses to the same epoch.
        assert_eq!(tai("2026-12-12T05:00:37 TAI"), tai("2026-12-12T05:00:00 UTC"));
        // J2000 TT is 11:59:27.816 TAI (exact).
        assert_eq!(tai("2000-01-01T12:00:00 TT"), -32_184_000_000);
    }

    /// The defects, each with the rule that now holds.
    #[test]
    fn leap_second_is_representable_and_printed() {
        let leap = tai("2016-12-31T23:59:60 UTC");
        assert_eq!(leap, tai("2017-01-01T00:00:36 TAI"));
        assert_eq!(leap - tai("2016-12-31T23:59:59 UTC"), 1_000_000_000);
        assert_eq!(tai("2017-01-01T00:00:00 UTC") - leap, 1_000_000_000);
        assert_eq!(
            iso("2016-12-31T23:59:60.5 UTC", Scale::Utc),
            "2016-12-31T23:59:60.500000000 UTC"
        );
        // The leap second through a zone offset: 00:59:60+01:00 is 23:59:60Z.
        assert_eq!(tai("2017-01-01T00:59:60+01:00"), leap);
        assert!(rejected("2024-01-01T23:59:60 UTC").contains("has none"));
        assert!(rejected("2016-12-31T23:59:61 UTC").contains("past the end"));
        assert!(rejected("2016-12-31T23:58:60 UTC").contains("not below 60"));
        assert!(rejected("2016-12-31T23:59:60 TAI").contains("only UTC has leap seconds"));
        // 1961-07-31 ended at 23:59:59.95 (TAI − UTC stepped by −0.05 s).
        assert!(rejected("1961-07-31T23:59:59.97 UTC").contains("did not exist"));
        // From 23:59:59.8 to the next 0h: 0.2 UTC s of rate 1 + 0.001296/86400 (3 ns more),
        // less the 0.05 s step.
        assert_eq!(
            tai("1961-08-01T00:00:00 UTC") - tai("1961-07-31T23:59:59.8 UTC"),
            150_000_003
        );
    }

    #[test]
    fn every_documented_form_parses() {
        let reference = tai("2024-05-02T06:00:00 TT");
        for text in [
            "2024-05-02T06:00:00 TT",
            "2024-05-02T06:00:00 tt",
            "  2024-05-02t06:00:00.000   Tt ",
            "2024-05-02 06:00 TT",
            "2024-123T06:00:00 TT",
            "2024-123 06:00:00,0 TT",
            "JD 2460432.75 TT",
            "jd 2460432.75 tt",
            "MJD 60432.25 TT",
            "JD 2.46043275e6 TT",
            "SEC 767901600 TT",
        ] {
            assert_eq!(tai(text), reference, "{text}");
        }
        let utc = tai("2024-05-02T00:00:00 UTC");
        for text in [
            "2024-05-02",
            "2024-05-02T00:00:00Z",
            "2024-05-02T00:00:00z",
            "2024-05-02T02:00:00+02:00",
            "2024-05-01T19:30:00-0430",
            "2024-05-02T01:00+01",
            "2024-05-02T00:00:00Z UTC",
            "MJD 60432 UTC",
            "JD 2460432.5 utc",
        ] {
            assert_eq!(tai(text), utc, "{text}");
        }
        for scale in [
            "TAI", "TDB", "TCB", "TCG", "ET", "GPST", "GPS", "GST", "BDT", "QZSST", "QZSS",
        ] {
            let iso_form = tai(&format!("2024-05-02T06:00:00 {scale}"));
            assert_eq!(tai(&format!("JD 2460432.75 {scale}")), iso_form, "{scale}");
            assert_eq!(tai(&format!("MJD 60432.25 {scale}")), iso_form, "{scale}");
            assert_eq!(tai(&format!("SEC 767901600 {scale}")), iso_form, "{scale}");
        }
        // GNSS scales: nominal offsets from TAI (a GPST label is 19 s later in TAI).
        assert_eq!(
            tai("2024-05-02T06:00:00 GPST") - tai("2024-05-02T06:00:00 TAI"),
            19_000_000_000
        );
        assert_eq!(
            tai("2024-05-02T06:00:00 BDT") - tai("2024-05-02T06:00:00 TAI"),
            33_000_000_000
        );
    }

    /// The old `JD … TDB` went through hifitime's f64 days (1.6 ms off the ISO path) and
    /// `SEC … TDB` through one f64 (2.5e-8 s); both are exact decimal parses now.
    #[test]
    fn numeric_forms_keep_every_digit() {
        let text = "SEC 757382469.123456789 TDB";
        let epoch = parse_epoch(text).unwrap();
        let r = reading(&epoch, Scale::Tdb, None).unwrap();
        // 757382469.123456789 s past J2000 = 8766 days + 69.123456789 s, from 12:00.
        assert_eq!(r.mjd, 51_544 + 8_766);
        // The reading is the rounded instant plus TDB − TT: 43269.123456789 s to ±0.5 ns.
        let ns = r.nanoseconds as f64 + r.fraction - 43_269_123_456_789.0;
        assert!(ns.abs() <= 0.5, "{ns} ns");
        assert_eq!(
            format_epoch(&epoch, Scale::Tdb, None).unwrap(),
            "2024-01-01T12:01:09.123456789 TDB"
        );
        assert_eq!(tai("JD 2451545.0 TDB"), tai("2000-01-01T12:00:00 TDB"));
        assert_eq!(
            tai("JD 2460310.500000001157407 TDB"),
            tai("2024-01-01T00:00:00.0001 TDB")
        );
        assert_eq!(
            tai("SEC -0.000000001 TT"),
            tai("2000-01-01T11:59:59.999999999 TT")
        );
    }

    proptest::proptest! {
        /// Any text gives an epoch or a typed error, never a panic (the parser slices bytes).
        #[test]
        fn parsing_any_text_gives_an_epoch_or_a_time_error(
            text in "[0-9A-Za-z :.,+\\-éT]{0,32}|[0-9]{4}-[0-9]{2,3}[T ][0-9:.]{0,14}[ Zz+\\-]{0,2}[0-9:A-Za-z]{0,5}"
        ) {
            let result = parse_epoch(&text);
            proptest::prop_assert!(matches!(result, Ok(_) | Err(Error::Time { .. })), "{text}: {result:?}");
        }
    }

    #[test]
    fn what_cannot_be_represented_is_rejected() {
        assert!(rejected("1959-12-31T23:59:59 UTC").contains("UTC began on 1960-01-01"));
        assert!(rejected("1599-12-31T23:59:59 TAI").contains("supported span"));
        assert!(rejected("2201-01-01T00:01:00 TT").contains("supported span"));
        assert!(rejected("JD 1e19 TT").contains("supported span"));
        assert!(rejected("SEC 1e15 TDB").contains("supported span"));
        assert!(rejected("2024-01-01T00:00:00 GMT").contains("unknown time scale 'GMT'"));
        assert!(rejected("2024-01-01T00:00:00 UT1").contains("UT1 needs Earth-orientation"));
        assert!(rejected("2024-02-30T00:00:00 TT").contains("has 29 days"));
        assert!(rejected("2023-366T00:00:00 TT").contains("1 to 365"));
        assert!(rejected("2024-01-01T24:00:00 TT").contains("not a time of day"));
        assert!(rejected("2024-01-01T00:00:00+01:00 TT").contains("UTC offset"));
        assert!(rejected("JD 2451545.0").contains("<time scale>"));
        assert!(rejected("JD 2451545.0x TT").contains("not a decimal number"));
        assert!(rejected("yesterday at noon").contains("expected e.g."));
        assert!(rejected("").contains("empty"));
        assert!(rejected("2024-01-01T00:00+aé1").contains("not ASCII"));
        assert!(matches!(
            parse_time_scale("GMT"),
            Err(Error::UnknownName {
                kind: "time scale",
                ..
            })
        ));
        assert_eq!(parse_time_scale("tdb").unwrap(), Scale::Tdb);
        assert_eq!(parse_time_scale(" Ut1 ").unwrap(), Scale::Ut1);
    }
}
