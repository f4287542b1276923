//! Epochs, time scales and the simulation clock.
//!
//! Absolute time is a hifitime [`Epoch`] (an exact integer count of nanoseconds in a stated
//! time scale, with the UTC leap-second table built in). Ephemerides are queried in ET/TDB
//! seconds past J2000 ([`Epoch::to_et_seconds`]). Simulation time is a [`SimClock`]: a start
//! epoch plus an elapsed [`Duration`] accumulated by exact integer addition, so that ten
//! steps of 0.1 s are exactly 1 s and a run of 10⁸ steps has no round-off drift.

mod clock;

pub use clock::{duration_from_seconds, SimClock};
pub use hifitime::{Duration, Epoch, TimeScale};

use crate::error::{Error, Result};

/// Parses an epoch: ISO 8601 / Gregorian with an optional time-scale suffix
/// (`"2026-12-12T05:00:00 UTC"`, `"2000-01-01T12:00:00 TDB"`, `"...Z"`; UTC when absent), or
/// hifitime's `"JD …"`, `"MJD …"`, `"SEC …"` forms with a scale.
pub fn parse_epoch(text: &str) -> Result<Epoch> {
    let trimmed = text.trim();
    let parsed = Epoch::from_gregorian_str(trimmed).or_else(|_| trimmed.parse::<Epoch>());
    parsed.map_err(|e| Error::Time {
        what: format!("epoch '{text}'"),
        reason: e.to_string(),
    })
}

/// Parses a time-scale name: UTC, TAI, TT, TDB, ET (JPL's ET = TDB to hifitime's model),
/// GPST, GST, BDT, QZSST (case-insensitive).
pub fn parse_time_scale(name: &str) -> Result<TimeScale> {
    let upper = name.trim().to_ascii_uppercase();
    let scale = match upper.as_str() {
        "UTC" => TimeScale::UTC,
        "TAI" => TimeScale::TAI,
        "TT" => TimeScale::TT,
        "TDB" => TimeScale::TDB,
        "ET" => TimeScale::ET,
        "GPST" | "GPS" => TimeScale::GPST,
        "GST" => TimeScale::GST,
        "BDT" => TimeScale::BDT,
        "QZSST" => TimeScale::QZSST,
        _ => {
            return Err(Error::UnknownName {
                kind: "time scale",
                name: name.into(),
            })
        }
    };
    Ok(scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// TAI − UTC has been 37 s since 2017-01-01 (IERS Bulletin C); TT − TAI = 32.184 s by
    /// definition; TDB − TT is periodic with amplitude ~1.7 ms (Fairhead & Bretagnon).
    #[test]
    fn time_scales_differ_by_the_defined_offsets() {
        let utc = parse_epoch("2026-12-12T05:00:00 UTC").unwrap();
        // Exact (integer nanosecond) comparisons through the Gregorian representation.
        assert_eq!(utc.to_gregorian_str(TimeScale::TAI), "2026-12-12T05:00:37 TAI");
        assert_eq!(
            utc.to_gregorian_str(TimeScale::TT),
            "2026-12-12T05:01:09.184000000 TT"
        );
        let seconds_field = |scale| -> f64 {
            let text = utc.to_gregorian_str(scale);
            text[17..text.len() - 4].parse().unwrap()
        };
        let tdb_minus_tt = seconds_field(TimeScale::TDB) - seconds_field(TimeScale::TT);
        assert!(
            tdb_minus_tt.abs() < 2e-3 && tdb_minus_tt != 0.0,
            "TDB-TT = {tdb_minus_tt}"
        );
        // The same instant written in another scale parses to the same epoch.
        let as_tai = parse_epoch("2026-12-12T05:00:37 TAI").unwrap();
        assert_eq!(as_tai, utc);
        // J2000 is 2000-01-01T12:00:00 TT; in ET seconds (SPICE) it is within 1 ms of zero.
        let j2000 = parse_epoch("2000-01-01T12:00:00 TT").unwrap();
        assert!(j2000.to_et_seconds().abs() < 1e-3);
    }

    #[test]
    fn bad_epoch_and_scale_names_are_errors() {
        let err = parse_epoch("yesterday at noon").unwrap_err();
        assert!(matches!(err, Error::Time { ref what, .. } if what.contains("yesterday")));
        assert!(matches!(
            parse_time_scale("GMT"),
            Err(Error::UnknownName {
                kind: "time scale",
                ..
            })
        ));
        assert_eq!(parse_time_scale("tdb").unwrap(), TimeScale::TDB);
    }
}
