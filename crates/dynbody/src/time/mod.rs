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
    parsed.map_err(|e| Error::Time { what: format!("epoch '{text}'"), reason: e.to_string() })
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
        _ => return Err(Error::UnknownName { kind: "time scale", name: name.into() }),
    };
    Ok(scale)
}
