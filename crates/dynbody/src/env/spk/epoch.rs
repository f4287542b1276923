//! [`TdbSeconds`], the epoch of the SPK queries: TDB seconds past J2000 split into an
//! integer-valued part and a fraction, and the calendar date of an epoch for messages.

/// An epoch in TDB seconds past J2000 (2000-01-01T12:00:00 TDB), split into an integer-valued
/// `whole` and a `fraction` so that evaluation keeps sub-nanosecond precision for centuries.
///
/// The epoch is `whole + fraction` seconds. The constructors normalize it so that `whole` is
/// integer-valued and `|fraction| < 1` (the two may have opposite signs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TdbSeconds {
    /// Integer-valued TDB seconds past J2000.
    pub whole: f64,
    /// The rest, in seconds, with `|fraction| < 1`.
    pub fraction: f64,
}

impl TdbSeconds {
    /// The epoch `seconds` TDB seconds past J2000 (split into whole and fraction exactly).
    pub fn new(seconds: f64) -> Self {
        Self::from_parts(seconds, 0.0)
    }

    /// The epoch `whole + fraction` TDB seconds past J2000, normalized so that `whole` is
    /// integer-valued and `|fraction| < 1`. The integer parts move without rounding; only
    /// the two fractional parts are added (error below 1.2e-16 s when both are below 1 s).
    pub fn from_parts(whole: f64, fraction: f64) -> Self {
        let whole_integer = whole.trunc();
        // `x − trunc(x)` is exact in binary floating point.
        let fraction = fraction + (whole - whole_integer);
        let carry = fraction.trunc();
        Self {
            whole: whole_integer + carry,
            fraction: fraction - carry,
        }
    }

    /// The epoch of a hifitime [`hifitime::Epoch`], exactly: its TDB duration since J2000 in
    /// integer nanoseconds, split into whole seconds and a fraction.
    pub fn from_epoch(epoch: &hifitime::Epoch) -> Self {
        const NANOSECONDS_PER_SECOND: i128 = 1_000_000_000;
        let nanoseconds = epoch.to_tdb_duration().total_nanoseconds();
        let seconds = nanoseconds / NANOSECONDS_PER_SECOND;
        let remainder = nanoseconds % NANOSECONDS_PER_SECOND;
        // `seconds` is below 2^53 for any epoch hifitime represents (±32768 centuries is
        // ~1e14 s), so the conversion is exact; `remainder` has |remainder| < 1e9.
        Self::from_parts(seconds as f64, remainder as f64 / 1e9)
    }

    /// This epoch plus `dt` seconds; the integer part of `dt` is added to `whole` exactly.
    pub fn plus_seconds(self, dt: f64) -> Self {
        let dt_whole = dt.trunc();
        Self::from_parts(self.whole + dt_whole, self.fraction + (dt - dt_whole))
    }

    /// TDB seconds past J2000 as one `f64` (rounded to the double nearest `whole + fraction`).
    pub fn to_seconds(self) -> f64 {
        self.whole + self.fraction
    }

    /// `self − reference` in seconds, subtracting the integer parts first so that no
    /// precision is lost when `reference` is close to `self`.
    pub(super) fn seconds_after(self, reference: f64) -> f64 {
        (self.whole - reference) + self.fraction
    }

    pub(super) fn is_finite(self) -> bool {
        self.whole.is_finite() && self.fraction.is_finite()
    }
}

/// `seconds` (TDB past J2000) as a calendar date, for messages.
pub(super) fn calendar_date(seconds: f64) -> String {
    // Limited to ±3000 years so that the conversion cannot saturate.
    if seconds.is_finite() && seconds.abs() < 1e11 {
        format!("{}", hifitime::Epoch::from_tdb_seconds(seconds))
    } else {
        "no calendar date".to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hifitime::{Duration, Epoch, TimeScale};

    #[test]
    fn tdb_seconds_split_and_normalize() {
        let t = TdbSeconds::new(1.75e9 + 0.125);
        assert_eq!((t.whole, t.fraction), (1.75e9, 0.125));
        assert_eq!(t.to_seconds(), 1.75e9 + 0.125);
        let t = TdbSeconds::from_parts(10.5, 0.75);
        assert_eq!((t.whole, t.fraction), (11.0, 0.25));
        let t = TdbSeconds::from_parts(-3.25, 0.5);
        assert_eq!((t.whole, t.fraction), (-3.0, 0.25));
        let t = TdbSeconds::from_parts(7.0, -2.5);
        assert_eq!((t.whole, t.fraction), (5.0, -0.5));
        // Adding a nanosecond at 1e9 s keeps it: the integer part of dt goes to `whole`.
        let t = TdbSeconds::new(1.0e9).plus_seconds(86_400.000_000_001);
        assert_eq!(t.whole, 1.0e9 + 86_400.0);
        // dt itself is stored with a spacing of 1.5e-11 s near 86400 s, hence 2e-11 s.
        assert!((t.fraction - 1e-9).abs() < 2e-11, "{}", t.fraction);
        let t = TdbSeconds::from_parts(100.0, 0.75).plus_seconds(-0.5);
        assert_eq!((t.whole, t.fraction), (100.0, 0.25));
    }

    #[test]
    fn tdb_seconds_from_hifitime_epochs_are_exact() {
        let j2000 = Epoch::from_gregorian(2000, 1, 1, 12, 0, 0, 0, TimeScale::TDB);
        assert_eq!(TdbSeconds::from_epoch(&j2000), TdbSeconds::from_parts(0.0, 0.0));
        let later = Epoch::from_tdb_duration(Duration::from_total_nanoseconds(1_234_567_890_123_456_789));
        let t = TdbSeconds::from_epoch(&later);
        assert_eq!(t.whole, 1_234_567_890.0);
        // 0.123456789 s as the nearest double of the integer nanoseconds / 1e9.
        assert_eq!(t.fraction, 123_456_789.0 / 1e9);
        let earlier = Epoch::from_tdb_duration(Duration::from_total_nanoseconds(-1_500_000_000));
        assert_eq!(
            TdbSeconds::from_epoch(&earlier),
            TdbSeconds::from_parts(-1.0, -0.5)
        );
        // The same instant given in another time scale gives the same TDB seconds.
        let tt = j2000.to_time_scale(TimeScale::TT);
        let t = TdbSeconds::from_epoch(&tt);
        // hifitime's TDB ↔ TT conversion is iterated to below a nanosecond: 1e-9 s.
        assert!(t.to_seconds().abs() < 1e-9, "{t:?}");
    }
}
