//! The simulation clock: exact integer time accumulation.

use hifitime::{Duration, Epoch};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Simulation time: a start epoch and the exact elapsed duration since it.
///
/// The elapsed time is a hifitime [`Duration`] (integer centuries + nanoseconds), advanced by
/// integer addition only, so it never drifts the way a sum of `f64` steps does. It counts SI
/// seconds of Terrestrial Time (TT): the start epoch is converted to TT whatever scale it was
/// given in, so a day of simulation is 86 400 TT seconds (TT − TAI is constant; TT − TDB
/// varies by ~1.7 ms over a year, so counting in TDB would not be SI seconds on the geoid).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimClock {
    start: Epoch,
    elapsed: Duration,
}

impl SimClock {
    /// A clock at `start` with nothing elapsed.
    pub fn new(start: Epoch) -> Self {
        Self {
            start: start.to_time_scale(hifitime::TimeScale::TT),
            elapsed: Duration::ZERO,
        }
    }

    /// The epoch the run started at (in TT).
    pub fn start(&self) -> Epoch {
        self.start
    }

    /// Time since the start (exact).
    pub fn elapsed(&self) -> Duration {
        self.elapsed
    }

    /// Time since the start in seconds (for equations; rounded once from the exact value).
    pub fn elapsed_seconds(&self) -> f64 {
        self.elapsed.to_seconds()
    }

    /// The current epoch, `start + elapsed` (exact, in TT; convert with `to_time_scale`).
    pub fn now(&self) -> Epoch {
        self.start + self.elapsed
    }

    /// Advances by `step`, which must be positive and must not take the clock past the end of
    /// the supported span of epochs (the end of 2200; see [`crate::time::scales`]).
    ///
    /// Errors: [`Error::Time`] naming the step; the clock is then unchanged.
    pub fn advance(&mut self, step: Duration) -> Result<()> {
        self.check_advance(step)?;
        self.elapsed += step;
        Ok(())
    }

    /// Advances by a step that [`Self::check_advance`] accepted (the step's commit, which
    /// cannot fail).
    pub(crate) fn advance_checked(&mut self, step: Duration) {
        self.elapsed += step;
    }

    /// The error [`Self::advance`] would return for `step` (not positive, or past the end of
    /// the supported span of epochs), without advancing: callers that change other state
    /// with the clock check first.
    pub fn check_advance(&self, step: Duration) -> Result<()> {
        if step <= Duration::ZERO {
            return Err(Error::Time {
                what: format!("clock step {step}"),
                reason: "a step must be positive".into(),
            });
        }
        let now = super::scales::tai_ns(&self.now());
        let after = now.saturating_add(step.total_nanoseconds());
        if !super::scales::in_span(after) && super::scales::in_span(now) {
            return Err(Error::Time {
                what: format!("clock step of {} s", format_seconds(step.to_seconds())),
                reason: format!(
                    "it would take the clock past the end of the supported span of epochs ({})",
                    super::scales::LAST_YEAR
                ),
            });
        }
        Ok(())
    }
}

/// The longest step or duration accepted, s: 2·10¹⁰ s (634 years) covers the supported span
/// of epochs (1600–2200, 1.9·10¹⁰ s); a longer one cannot keep the clock inside it.
pub const MAX_DURATION_SECONDS: f64 = 2e10;

/// `seconds` as short text: plain decimal between 10⁻³ and 10⁹ (`0.1`, `86400`), scientific
/// otherwise (`1e300`, `2.5e-10`), so a message never spells out hundreds of digits.
pub(crate) fn format_seconds(seconds: f64) -> String {
    let magnitude = seconds.abs();
    if magnitude == 0.0 || (1e-3..1e9).contains(&magnitude) {
        format!("{seconds}")
    } else {
        format!("{seconds:e}")
    }
}

/// Converts a step or duration in seconds to an exact [`Duration`], rounded to the nearest
/// nanosecond (hifitime's resolution).
///
/// Errors: [`Error::NonFinite`] for NaN or infinity; [`Error::Time`] naming `what` and the
/// value (in short form) for values that round to zero or below (not at least 1 ns) and for
/// magnitudes beyond [`MAX_DURATION_SECONDS`].
pub fn duration_from_seconds(seconds: f64, what: &str) -> Result<Duration> {
    if !seconds.is_finite() {
        return Err(Error::NonFinite { what: what.into() });
    }
    if seconds.abs() > MAX_DURATION_SECONDS {
        return Err(Error::Time {
            what: what.into(),
            reason: format!(
                "{} s is longer than the longest accepted duration (±{MAX_DURATION_SECONDS:.0e} s, \
                 which spans the supported epochs {}-{})",
                format_seconds(seconds),
                super::scales::FIRST_YEAR,
                super::scales::LAST_YEAR
            ),
        });
    }
    let nanoseconds = (seconds * 1e9).round() as i128;
    if nanoseconds <= 0 {
        return Err(Error::Time {
            what: what.into(),
            reason: format!("{} s is not at least one nanosecond", format_seconds(seconds)),
        });
    }
    Ok(Duration::from_total_nanoseconds(nanoseconds))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 10⁷ steps of 0.1 s are exactly 10⁶ s; the f64 sum of the same steps is not.
    #[test]
    fn clock_accumulates_exactly() {
        let start = Epoch::from_gregorian_utc_hms(2026, 12, 12, 0, 0, 0);
        let mut clock = SimClock::new(start);
        let step = duration_from_seconds(0.1, "step").unwrap();
        let mut float_sum = 0.0_f64;
        for _ in 0..10_000_000 {
            clock.advance(step).unwrap();
            float_sum += 0.1;
        }
        assert_eq!(clock.elapsed().total_nanoseconds(), 1_000_000_000_000_000);
        assert_eq!(clock.elapsed_seconds(), 1e6);
        assert_ne!(
            float_sum, 1e6,
            "the f64 sum drifts, which is why the clock is integer"
        );
        assert_eq!(
            clock.now(),
            start + Duration::from_total_nanoseconds(1_000_000_000_000_000)
        );
        // The clock counts TT seconds whatever scale the start was given in: a start in TDB
        // still advances by SI (TT) seconds, and `now` is the same instant either way.
        let tdb_start = start.to_time_scale(hifitime::TimeScale::TDB);
        let mut tdb_clock = SimClock::new(tdb_start);
        tdb_clock
            .advance(Duration::from_total_nanoseconds(5_400_000_000_000))
            .unwrap();
        let mut utc_clock = SimClock::new(start);
        utc_clock
            .advance(Duration::from_total_nanoseconds(5_400_000_000_000))
            .unwrap();
        let gap = (tdb_clock.now() - utc_clock.now()).total_nanoseconds().abs();
        assert!(gap <= 1, "clocks started at the same instant differ by {gap} ns");
    }

    #[test]
    fn bad_steps_are_rejected() {
        assert!(matches!(
            duration_from_seconds(f64::NAN, "step"),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            duration_from_seconds(0.0, "step"),
            Err(Error::Time { .. })
        ));
        assert!(matches!(
            duration_from_seconds(-1.0, "step"),
            Err(Error::Time { .. })
        ));
        assert!(matches!(
            duration_from_seconds(1e-10, "step"),
            Err(Error::Time { .. })
        ));
        let mut clock = SimClock::new(Epoch::from_tai_seconds(0.0));
        assert!(clock.advance(Duration::ZERO).is_err());
        assert_eq!(clock.elapsed(), Duration::ZERO, "a rejected step changes nothing");
    }

    /// `World.step(1e300)` used to print a 300-digit number.
    #[test]
    fn unrepresentable_durations_have_short_messages() {
        for (seconds, shown) in [(1e300, "1e300 s"), (-1e300, "-1e300 s"), (2.5e10, "2.5e10 s")] {
            let message = duration_from_seconds(seconds, "step").unwrap_err().to_string();
            assert!(message.contains(shown), "{message}");
            assert!(
                message.contains("longest accepted duration (±2e10 s"),
                "{message}"
            );
            assert!(message.len() < 160, "{message}");
        }
        let message = duration_from_seconds(1e-300, "step").unwrap_err().to_string();
        assert!(
            message.contains("1e-300 s is not at least one nanosecond"),
            "{message}"
        );
        assert_eq!(format_seconds(0.1), "0.1");
        assert_eq!(format_seconds(86_400.0), "86400");
        assert!(duration_from_seconds(MAX_DURATION_SECONDS, "step").is_ok());
        // The clock stops at the end of the supported span (2200).
        let mut clock = SimClock::new(crate::time::parse_epoch("2200-12-31T12:00:00 TT").unwrap());
        let day = Duration::from_total_nanoseconds(86_400_000_000_000);
        let error = clock.advance(day).unwrap_err().to_string();
        assert!(error.contains("past the end of the supported span"), "{error}");
        assert_eq!(clock.elapsed(), Duration::ZERO);
        clock.advance(day / 4).unwrap();
    }
}
