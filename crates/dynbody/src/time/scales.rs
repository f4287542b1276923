//! Time scales and the conversions between them, consistent with IAU SOFA / ERFA.
//!
//! An instant is a hifitime [`Epoch`] in TAI: an exact integer count of nanoseconds of TAI.
//! The reading of every other scale at that instant is computed here (hifitime's own
//! conversions are not used for UTC before 1972, TDB, TCB or TCG: see the module documentation
//! of [`crate::time`] for why). A reading is a [`ScaleTime`]: the calendar day of the scale
//! (its MJD) and the time of day in integer nanoseconds plus a sub-nanosecond fraction, so
//! that no conversion rounds more than once (to the nanosecond of the instant).
//!
//! The rules, for an instant `T` (TAI) — all constants from the IAU resolutions named:
//!
//! - **TT** = TAI + 32.184 s (exact; IAU 1991 Resolution A4).
//! - **TDB** = TT + Δ(TDB), Δ = `sofars::ts::dtdb` at the geocentre (Fairhead & Bretagnon 1990,
//!   the series ERFA's `dtdb` evaluates; ≤ 1.7 ms), with the TDB argument found by one
//!   fixed-point step from TT (`Δ` changes by < 3.3·10⁻¹⁰ s per s, so the step leaves
//!   < 10⁻¹⁸ s); from a TDB reading, TT = TDB − Δ(TDB) directly.
//! - **TCB**: TDB = TCB − L_B (TCB − T₀) + TDB₀ (IAU 2006 Resolution B3) with
//!   L_B = 1.550519768·10⁻⁸, TDB₀ = −6.55·10⁻⁵ s, T₀ = 1977-01-01T00:00:32.184 (JD
//!   2443144.5003725) read on TCB; inverted exactly: TCB = T₀ + (TDB − TDB₀ − T₀)/(1 − L_B).
//! - **TCG**: TT = TCG − L_G (TCG − T₀) (IAU 2000 Resolution B1.9) with
//!   L_G = 6.969290134·10⁻¹⁰ and the same T₀ read on TCG.
//! - **UTC** = TAI − ΔAT with ΔAT = TAI − UTC from `sofars::ts::dat` (ERFA's table):
//!   integer seconds with leap seconds from 1972; from 1960-01-01 to 1971-12-31 the official
//!   drift formulas, ΔAT = a + (MJD − MJD₀)·r with r = 0.0011232 to 0.002592 s per day, and
//!   the steps between them. A UTC day lasts 86 400 s plus the step at its end (86 401 s on a
//!   day with a leap second, whose last second is 23:59:60). Within a pre-1972 day ΔAT grows
//!   with the UTC time of day `s` as `ΔAT₀ + r·s/86400 s`, as ERFA's `utctai` evaluates it.
//!   UTC does not exist before 1960-01-01; after the last table entry ΔAT stays at its last
//!   value (37 s; leap seconds cannot be predicted).
//! - **UT1** = TAI + (UT1 − TAI), interpolated linearly from an [`EopTable`] at the instant's
//!   UTC quasi-MJD (the elapsed fraction of the UTC day, so linear in time between the daily
//!   rows and continuous through a leap second); only inside the table's span; no table: an
//!   error.
//! - **ET** (NAIF SPICE's ephemeris time, its `deltet` model): ET = TT + K sin E,
//!   E = M + e_B sin M, M = M₀ + M₁·ET (seconds past J2000) with the leap-seconds kernel's
//!   K = 1.657·10⁻³ s, e_B = 1.671·10⁻², M₀ = 6.239996, M₁ = 1.99096871·10⁻⁷ rad/s. Within
//!   38 µs of ERFA's TDB over 1960–2100; kept for comparison with SPICE (not ERFA's TDB).
//! - **GPST**, **QZSST**, **GST** = TAI − 19 s; **BDT** = TAI − 33 s (their nominal offsets).
//!
//! Julian dates are two-part, `(jd1, jd2)`: `jd1` the JD of the 0h that starts the day of the
//! scale (an integer + 0.5, exact in `f64`), `jd2` the fraction of that day in [0, 1). For UTC
//! this is ERFA's quasi-JD: the fraction is the UTC time of day divided by the length of that
//! UTC day (86 401 s on a day that ends with a leap second), so that 23:59:60 has a JD.

use hifitime::{Duration, Epoch, TimeScale};

use super::EopTable;
use crate::error::{Error, Result};

/// Nanoseconds per second.
pub(crate) const NS_PER_SECOND: i128 = 1_000_000_000;
/// Nanoseconds per day of 86 400 s.
pub(crate) const NS_PER_DAY: i128 = 86_400 * NS_PER_SECOND;
/// MJD of the day that J2000 (2000-01-01T12:00:00, MJD 51544.5) falls on.
pub(crate) const MJD_OF_J2000_DAY: i64 = 51_544;
/// J2000 is at 12:00 of its day, ns.
const J2000_NS_OF_DAY: i128 = 43_200 * NS_PER_SECOND;
/// JD of MJD 0 (1858-11-17T00:00).
pub(crate) const MJD_ZERO_JD: f64 = 2_400_000.5;
/// hifitime's TAI origin (1900-01-01T00:00:00 TAI) to J2000 TAI: 36 524.5 days, ns.
const HIFITIME_TAI_ORIGIN_TO_J2000_NS: i128 = 3_155_716_800 * NS_PER_SECOND;
/// TT − TAI, ns (exact by definition).
const TT_MINUS_TAI_NS: i128 = 32_184_000_000;
/// TAI − GPST (also QZSST and GST), ns: GPS time was set to UTC on 1980-01-06, when
/// TAI − UTC was 19 s.
const TAI_MINUS_GPST_NS: i128 = 19 * NS_PER_SECOND;
/// TAI − BDT, ns: BeiDou time was set to UTC on 2006-01-01, when TAI − UTC was 33 s.
const TAI_MINUS_BDT_NS: i128 = 33 * NS_PER_SECOND;

/// L_G = 1 − d(TT)/d(TCG) (IAU 2000 Resolution B1.9), dimensionless.
pub const L_G: f64 = 6.969_290_134e-10;
/// L_B = 1 − d(TDB)/d(TCB) (IAU 2006 Resolution B3), dimensionless.
pub const L_B: f64 = 1.550_519_768e-8;
/// TDB₀ (IAU 2006 Resolution B3), s.
pub const TDB0_SECONDS: f64 = -6.55e-5;
/// T₀ = 1977-01-01T00:00:32.184 (the TT reading of 1977-01-01T00:00:00 TAI, where TCG and TCB
/// are defined to read the same), as ns past J2000 (2000-01-01T12:00:00) on the same scale.
const T0_NS: i128 = (43_144 - MJD_OF_J2000_DAY as i128) * NS_PER_DAY + TT_MINUS_TAI_NS - J2000_NS_OF_DAY;

/// SPICE leap-seconds kernel (naif0012.tls) `DELTET/K`, s.
const SPICE_K: f64 = 1.657e-3;
/// SPICE `DELTET/EB` (eccentricity of the heliocentric orbit of the EMB).
const SPICE_EB: f64 = 1.671e-2;
/// SPICE `DELTET/M` (mean anomaly at J2000, rad; rate, rad/s).
const SPICE_M: [f64; 2] = [6.239_996, 1.990_968_71e-7];

/// First calendar year of the supported span (all scales; UTC from 1960-01-01, UT1 where the
/// EOP table has data). The span follows Fairhead & Bretagnon's TDB − TT series, which they
/// give as valid over a few thousand years around J2000 at the 1 ns level (A&A 229, 240,
/// 1990); it is checked against ERFA over 1960–2100 (tests/python/test_time_scales.py).
pub const FIRST_YEAR: i32 = 1600;
/// Last calendar year of the supported span (through 2200-12-31T23:59:59.999999999 TAI).
pub const LAST_YEAR: i32 = 2200;

/// A time scale that epochs can be read in or written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scale {
    /// Coordinated Universal Time (with leap seconds; from 1960).
    Utc,
    /// International Atomic Time.
    Tai,
    /// Terrestrial Time, TAI + 32.184 s.
    Tt,
    /// Barycentric Dynamical Time (IAU 2006 B3), ERFA's series for TDB − TT.
    Tdb,
    /// Barycentric Coordinate Time.
    Tcb,
    /// Geocentric Coordinate Time.
    Tcg,
    /// Universal Time UT1 (needs an EOP table).
    Ut1,
    /// NAIF SPICE's ephemeris time (its closed-form approximation of TDB).
    Et,
    /// GPS time, TAI − 19 s.
    Gpst,
    /// Galileo system time, TAI − 19 s.
    Gst,
    /// BeiDou time, TAI − 33 s.
    Bdt,
    /// QZSS time, TAI − 19 s.
    Qzsst,
}

impl Scale {
    /// Every scale, in the order of the documentation.
    pub const ALL: [Scale; 12] = [
        Scale::Utc,
        Scale::Tai,
        Scale::Tt,
        Scale::Tdb,
        Scale::Tcb,
        Scale::Tcg,
        Scale::Ut1,
        Scale::Et,
        Scale::Gpst,
        Scale::Gst,
        Scale::Bdt,
        Scale::Qzsst,
    ];

    /// The scale's name as written in epochs (`"UTC"`, `"TDB"`, …).
    pub fn name(self) -> &'static str {
        match self {
            Scale::Utc => "UTC",
            Scale::Tai => "TAI",
            Scale::Tt => "TT",
            Scale::Tdb => "TDB",
            Scale::Tcb => "TCB",
            Scale::Tcg => "TCG",
            Scale::Ut1 => "UT1",
            Scale::Et => "ET",
            Scale::Gpst => "GPST",
            Scale::Gst => "GST",
            Scale::Bdt => "BDT",
            Scale::Qzsst => "QZSST",
        }
    }

    /// The scale of a name, case-insensitive; also `GPS` (GPST), `QZSS` (QZSST).
    pub fn from_name(name: &str) -> Option<Scale> {
        let upper = name.trim().to_ascii_uppercase();
        let scale = match upper.as_str() {
            "GPS" => Scale::Gpst,
            "QZSS" => Scale::Qzsst,
            other => *Scale::ALL.iter().find(|s| s.name() == other)?,
        };
        Some(scale)
    }

    /// The names, comma-separated (for messages).
    pub fn names() -> String {
        Scale::ALL.map(Scale::name).join(", ")
    }

    /// Whether the scale has days of other than 86 400 s (UTC's leap seconds and steps).
    fn has_irregular_days(self) -> bool {
        self == Scale::Utc
    }
}

impl std::fmt::Display for Scale {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

// ---------------------------------------------------------------------------------------------
// Calendar
// ---------------------------------------------------------------------------------------------

/// MJD of a proleptic Gregorian calendar date (year, month 1–12, day 1–31; not validated).
///
/// Counts days with March as the first month of the year, so that the leap day is the last
/// day of the counting year: a year of that count has 365 days plus one every 4th year, less
/// one every 100th, plus one every 400th.
pub(crate) const fn mjd_from_civil(year: i32, month: u32, day: u32) -> i64 {
    // Year and month counted from March; January and February belong to the year before.
    let (y, m) = if month <= 2 {
        (year as i64 - 1, month as i64 + 9)
    } else {
        (year as i64, month as i64 - 3)
    };
    // Days before the month in the March-based year (153 days per 5 months: 31 30 31 30 31).
    let day_of_year = (153 * m + 2) / 5 + day as i64 - 1;
    let days_before_year = 365 * y + y.div_euclid(4) - y.div_euclid(100) + y.div_euclid(400);
    // 678 881 = days from 0000-03-01 (day 0 of this count) to 1858-11-17 (MJD 0).
    days_before_year + day_of_year - 678_881
}

/// Whether `year` is a Gregorian leap year.
pub(crate) const fn is_leap_year(year: i32) -> bool {
    (year % 4 == 0 && year % 100 != 0) || year % 400 == 0
}

/// Days in a month of a year (month 1–12).
pub(crate) const fn days_in_month(year: i32, month: u32) -> u32 {
    match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if is_leap_year(year) => 29,
        _ => 28,
    }
}

/// The proleptic Gregorian date (year, month, day) of an MJD (the inverse of
/// [`mjd_from_civil`]).
pub(crate) fn civil_from_mjd(mjd: i64) -> (i32, u32, u32) {
    let days = mjd + 678_881; // days since 0000-03-01
                              // 400-year cycles of 146 097 days, then centuries, 4-year groups and years within.
    let cycle = days.div_euclid(146_097);
    let day_of_cycle = days.rem_euclid(146_097);
    let year_of_cycle =
        (day_of_cycle - day_of_cycle / 1_460 + day_of_cycle / 36_524 - day_of_cycle / 146_096) / 365;
    let day_of_year = day_of_cycle - (365 * year_of_cycle + year_of_cycle / 4 - year_of_cycle / 100);
    let m = (5 * day_of_year + 2) / 153; // 0 = March
    let day = day_of_year - (153 * m + 2) / 5 + 1;
    let month = if m < 10 { m + 3 } else { m - 9 };
    let year = cycle * 400 + year_of_cycle + i64::from(month <= 2);
    (year as i32, month as u32, day as u32)
}

/// MJD of 1 January of the first supported year.
const SPAN_FIRST_MJD: i64 = mjd_from_civil(FIRST_YEAR, 1, 1);
/// MJD of 1 January of the year after the last supported year.
const SPAN_END_MJD: i64 = mjd_from_civil(LAST_YEAR + 1, 1, 1);
/// MJD of 1960-01-01, when UTC began.
const UTC_FIRST_MJD: i64 = mjd_from_civil(1960, 1, 1);

// ---------------------------------------------------------------------------------------------
// Readings
// ---------------------------------------------------------------------------------------------

/// A reading of a time scale: the day (MJD of its 0h in that scale) and the time of day.
///
/// `nanoseconds + fraction` nanoseconds past 0h, `fraction` in [0, 1) (the part below the
/// instant's nanosecond resolution that a conversion produced; formatting rounds it). For UTC
/// the time of day can reach the length of that day (86 401 s on a leap-second day).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaleTime {
    /// The scale read.
    pub scale: Scale,
    /// MJD of the day (of 0h of the day in `scale`).
    pub mjd: i64,
    /// Whole nanoseconds since 0h of the day.
    pub nanoseconds: i128,
    /// Sub-nanosecond part, ns, in [0, 1).
    pub fraction: f64,
}

/// `whole + fraction` ns (any fraction) normalized so that the fraction is in [0, 1).
fn normalize(whole: i128, fraction: f64) -> (i128, f64) {
    let carry = fraction.floor();
    let rest = fraction - carry;
    // `rest` can round up to 1.0 when `fraction` is a tiny negative number.
    if rest >= 1.0 {
        (whole + carry as i128 + 1, 0.0)
    } else {
        (whole + carry as i128, rest)
    }
}

/// The nearest integer of `whole + fraction` (fraction in [0, 1); halves round up).
fn round_ns(whole: i128, fraction: f64) -> i128 {
    whole + i128::from(fraction >= 0.5)
}

impl ScaleTime {
    /// A reading of a uniform scale (every scale but UTC) from nanoseconds past J2000
    /// (2000-01-01T12:00:00 on that scale) plus a fraction of a nanosecond.
    fn from_ns_since_j2000(scale: Scale, whole: i128, fraction: f64) -> Self {
        let (whole, fraction) = normalize(whole, fraction);
        let since_j2000_day = whole + J2000_NS_OF_DAY;
        ScaleTime {
            scale,
            mjd: MJD_OF_J2000_DAY + since_j2000_day.div_euclid(NS_PER_DAY) as i64,
            nanoseconds: since_j2000_day.rem_euclid(NS_PER_DAY),
            fraction,
        }
    }

    /// Nanoseconds past J2000 (12:00 of MJD 51544) counting 86 400 s per day: for a uniform
    /// scale, the time elapsed on that scale since its J2000 reading.
    fn ns_since_j2000(&self) -> (i128, f64) {
        (
            i128::from(self.mjd - MJD_OF_J2000_DAY) * NS_PER_DAY + self.nanoseconds - J2000_NS_OF_DAY,
            self.fraction,
        )
    }

    /// Seconds past J2000 of the scale (2000-01-01T12:00:00 read on it), rounded once to the
    /// `f64` nearest the exact value. For UTC, days of 86 400 s (POSIX-like).
    pub fn seconds_since_j2000(&self) -> f64 {
        let (whole, fraction) = self.ns_since_j2000();
        let seconds = whole.div_euclid(NS_PER_SECOND);
        let rest = whole.rem_euclid(NS_PER_SECOND) as f64 + fraction;
        seconds as f64 + rest * 1e-9
    }

    /// Seconds past J2000 of the scale rounded to the nanosecond, as `(whole, fraction)`:
    /// `whole` integer-valued, `fraction` in [0, 1) s (both exact: integers below 2⁵³ and a
    /// nanosecond count over 10⁹). For ephemeris arguments that must not lose precision.
    pub fn seconds_since_j2000_split(&self) -> (f64, f64) {
        let (whole, fraction) = self.ns_since_j2000();
        let ns = round_ns(whole, fraction);
        (
            ns.div_euclid(NS_PER_SECOND) as f64,
            ns.rem_euclid(NS_PER_SECOND) as f64 * 1e-9,
        )
    }

    /// The two-part Julian date `(jd1, jd2)`: `jd1` = JD of the day's 0h (exact), `jd2` = the
    /// elapsed fraction of the day (for UTC, of that day's length: ERFA's quasi-JD).
    pub fn julian_date(&self) -> Result<(f64, f64)> {
        let length = day_length_ns(self.scale, self.mjd)?;
        let fraction = (self.nanoseconds as f64 + self.fraction) / length as f64;
        Ok((MJD_ZERO_JD + self.mjd as f64, fraction))
    }

    /// ISO 8601 text with the scale appended, the time rounded to the nanosecond, e.g.
    /// `"2016-12-31T23:59:60.500000000 UTC"`, `"2026-12-12T00:00:37 TAI"` (the nanoseconds
    /// are shown, nine digits, when they are not zero).
    pub fn iso(&self) -> Result<String> {
        let mut mjd = self.mjd;
        let mut ns = round_ns(self.nanoseconds, self.fraction);
        if ns >= day_length_ns(self.scale, mjd)? {
            mjd += 1;
            ns = 0;
        }
        let (year, month, day) = civil_from_mjd(mjd);
        // The seconds of the last minute run past 59 on a day longer than 86 400 s.
        let minute_of_day = (ns / (60 * NS_PER_SECOND)).min(1_439);
        let ns_of_minute = ns - minute_of_day * 60 * NS_PER_SECOND;
        let (hour, minute) = (minute_of_day / 60, minute_of_day % 60);
        let (second, nanos) = (ns_of_minute / NS_PER_SECOND, ns_of_minute % NS_PER_SECOND);
        let mut text = format!("{year:04}-{month:02}-{day:02}T{hour:02}:{minute:02}:{second:02}");
        if nanos != 0 {
            text.push_str(&format!(".{nanos:09}"));
        }
        text.push(' ');
        text.push_str(self.scale.name());
        Ok(text)
    }
}

// ---------------------------------------------------------------------------------------------
// UTC: TAI − UTC from ERFA's table
// ---------------------------------------------------------------------------------------------

/// TAI − UTC over one UTC day, in ns: `dat0` at its 0h, the drift `rate` per 86 400 s of UTC
/// (0 from 1972), and the day's length (86 400 s plus the step at its end).
#[derive(Debug, Clone, Copy)]
struct UtcDay {
    dat0: i128,
    rate: i128,
    length: i128,
}

/// TAI − UTC (ns, exact: the table's values are multiples of 100 ns) at a fraction of the UTC
/// day `mjd` from `sofars::ts::dat`; `None` before 1960 or outside the supported span.
fn dat_ns(mjd: i64, day_fraction: f64) -> Option<i128> {
    if !(UTC_FIRST_MJD..=SPAN_END_MJD).contains(&mjd) {
        return None;
    }
    let (year, month, day) = civil_from_mjd(mjd);
    let seconds = sofars::ts::dat(year, month as i32, day as i32, day_fraction).ok()?;
    // The table's values have at most 7 decimals (units of 100 ns) and are below 40 s, so
    // the f64 is within 1e-14 s of them and the rounding recovers them exactly.
    Some((seconds * 1e9).round() as i128)
}

impl UtcDay {
    /// The day `mjd` of UTC; `None` before 1960-01-01 or outside the supported span.
    fn of(mjd: i64) -> Option<Self> {
        let dat0 = dat_ns(mjd, 0.0)?;
        let rate = 2 * (dat_ns(mjd, 0.5)? - dat0);
        let next = dat_ns(mjd + 1, 0.0)?;
        // The step at the end of the day: the change of TAI − UTC not due to the drift.
        let step = next - (dat0 + rate);
        Some(UtcDay {
            dat0,
            rate,
            length: NS_PER_DAY + step,
        })
    }

    /// TAI − UTC (ns, whole + fraction) at `ns` of this UTC day: `dat0 + rate·ns/86400 s`.
    fn tai_minus_utc(&self, ns: i128, fraction: f64) -> (i128, f64) {
        let drift = self.rate * ns;
        let whole = drift.div_euclid(NS_PER_DAY);
        let rest = drift.rem_euclid(NS_PER_DAY) as f64 / NS_PER_DAY as f64
            + self.rate as f64 * fraction / NS_PER_DAY as f64;
        normalize(self.dat0 + whole, rest)
    }
}

/// The length (ns) of day `mjd` of `scale`: 86 400 s, or that UTC day's length.
fn day_length_ns(scale: Scale, mjd: i64) -> Result<i128> {
    if scale.has_irregular_days() {
        UtcDay::of(mjd)
            .map(|day| day.length)
            .ok_or_else(|| utc_undefined(mjd))
    } else {
        Ok(NS_PER_DAY)
    }
}

/// The error for a UTC day that does not exist (before 1960) or is outside the span.
fn utc_undefined(mjd: i64) -> Error {
    let (year, month, day) = civil_from_mjd(mjd);
    Error::Time {
        what: format!("UTC on {year:04}-{month:02}-{day:02}"),
        reason: if mjd < UTC_FIRST_MJD {
            "UTC began on 1960-01-01; earlier instants have no UTC (write them in TAI, TT or TDB)".into()
        } else {
            format!("outside the supported span, years {FIRST_YEAR} to {LAST_YEAR}")
        },
    }
}

/// TAI − UTC (s) at a UTC instant given as an MJD (days of 86 400 s), from ERFA's table with
/// the pre-1972 drift; 0 before 1960-01-01 or outside the supported span (for EOP tables,
/// which start in 1962 at the earliest).
pub(crate) fn tai_minus_utc_at_mjd_utc(mjd_utc: f64) -> f64 {
    if !mjd_utc.is_finite() {
        return 0.0;
    }
    let day = mjd_utc.floor();
    let fraction = (mjd_utc - day).clamp(0.0, 1.0);
    let day = day as i64;
    UtcDay::of(day).map_or(0.0, |utc_day| {
        let ns = (fraction * NS_PER_DAY as f64) as i128;
        let (whole, rest) = utc_day.tai_minus_utc(ns, 0.0);
        (whole as f64 + rest) * 1e-9
    })
}

/// TAI − UTC (s) at a TT instant given as an MJD: the value in force at that instant's UTC;
/// 0 before 1960-01-01 or outside the supported span.
pub(crate) fn tai_minus_utc_at_mjd_tt(mjd_tt: f64) -> f64 {
    if !mjd_tt.is_finite() || !(SPAN_FIRST_MJD as f64..SPAN_END_MJD as f64).contains(&mjd_tt) {
        return 0.0;
    }
    let whole_days = mjd_tt.floor();
    let ns_of_day = ((mjd_tt - whole_days) * NS_PER_DAY as f64).round() as i128;
    let tt_since_j2000 =
        (whole_days as i128 - i128::from(MJD_OF_J2000_DAY)) * NS_PER_DAY + ns_of_day - J2000_NS_OF_DAY;
    let tai = tt_since_j2000 - TT_MINUS_TAI_NS;
    match utc_from_tai(tai) {
        Ok(utc) => UtcDay::of(utc.mjd).map_or(0.0, |day| {
            let (whole, rest) = day.tai_minus_utc(utc.nanoseconds, utc.fraction);
            (whole as f64 + rest) * 1e-9
        }),
        Err(_) => 0.0,
    }
}

/// UTC reading of the TAI instant `tai` (ns past J2000 TAI).
///
/// ERFA's mapping of a pre-1972 day with both a drift and a step at its end does not quite
/// meet the next day: the end of the day (time of day = its length) maps to the next day's
/// start plus step × rate/86400 s (≤ 3.2 ns: 0.107758 s × 3·10⁻⁸ on 1971-12-31). An instant
/// in such an overlap is read on the next day (so that the next day's labels round-trip);
/// ERFA's `taiutc`, an iteration, lands on either day there. In such a gap (a negative step,
/// ≤ 0.75 ns) the instant is read as the next day's 0h.
fn utc_from_tai(tai: i128) -> Result<ScaleTime> {
    // TAI counted from MJD 0, 0h (as days of 86 400 s).
    let tai_mjd0 = tai + i128::from(MJD_OF_J2000_DAY) * NS_PER_DAY + J2000_NS_OF_DAY;
    let tai_day = tai_mjd0.div_euclid(NS_PER_DAY) as i64;
    // 0 < TAI − UTC < 1 day: the UTC day is the TAI day or the one before.
    for mjd in [tai_day, tai_day - 1] {
        let Some(day) = UtcDay::of(mjd) else {
            continue;
        };
        let start = i128::from(mjd) * NS_PER_DAY + day.dat0;
        if tai_mjd0 < start {
            continue;
        }
        // TAI = start + s (1 + rate/86400 s): s = (TAI − start) · 86400 s / (86400 s + rate).
        let numerator = (tai_mjd0 - start) * NS_PER_DAY;
        let denominator = NS_PER_DAY + day.rate;
        let ns = numerator.div_euclid(denominator);
        if ns >= day.length {
            // The gap after a negative step: the next day has started.
            return Ok(ScaleTime {
                scale: Scale::Utc,
                mjd: mjd + 1,
                nanoseconds: 0,
                fraction: 0.0,
            });
        }
        return Ok(ScaleTime {
            scale: Scale::Utc,
            mjd,
            nanoseconds: ns,
            fraction: numerator.rem_euclid(denominator) as f64 / denominator as f64,
        });
    }
    Err(utc_undefined(tai_day))
}

/// The TAI instant (ns past J2000 TAI, whole + fraction) of a UTC reading; its time of day
/// must be within the day.
fn tai_from_utc(utc: &ScaleTime) -> Result<(i128, f64)> {
    let day = UtcDay::of(utc.mjd).ok_or_else(|| utc_undefined(utc.mjd))?;
    if utc.nanoseconds >= day.length || utc.nanoseconds < 0 {
        return Err(Error::Time {
            what: format!("UTC time of day {} ns on MJD {}", utc.nanoseconds, utc.mjd),
            reason: format!("that UTC day lasts {} ns", day.length),
        });
    }
    let (offset, fraction) = day.tai_minus_utc(utc.nanoseconds, utc.fraction);
    let tai_mjd0 = i128::from(utc.mjd) * NS_PER_DAY + utc.nanoseconds + offset;
    Ok(normalize(
        tai_mjd0 - i128::from(MJD_OF_J2000_DAY) * NS_PER_DAY - J2000_NS_OF_DAY,
        utc.fraction + fraction,
    ))
}

// ---------------------------------------------------------------------------------------------
// The uniform scales
// ---------------------------------------------------------------------------------------------

/// TDB − TT (s) at TDB `seconds` past J2000: Fairhead & Bretagnon's series at the geocentre
/// (`sofars::ts::dtdb` with u = v = 0, where the UT and longitude arguments have no effect).
fn tdb_minus_tt(tdb_seconds: f64) -> f64 {
    sofars::ts::dtdb(2_451_545.0, tdb_seconds / 86_400.0, 0.0, 0.0, 0.0, 0.0)
}

/// ET − TT (s) at ET `seconds` past J2000 (SPICE's `deltet` periodic term).
fn et_minus_tt(et_seconds: f64) -> f64 {
    let mean_anomaly = SPICE_M[0] + SPICE_M[1] * et_seconds;
    let eccentric_anomaly = mean_anomaly + SPICE_EB * mean_anomaly.sin();
    SPICE_K * eccentric_anomaly.sin()
}

/// `ns` as seconds (f64), for the arguments of the series (their precision needs are ms).
fn seconds(ns: i128) -> f64 {
    ns as f64 * 1e-9
}

/// The reading of uniform `scale` at TAI instant `tai` (ns past J2000 TAI): ns past J2000 of
/// the scale, whole + fraction.
fn uniform_from_tai(scale: Scale, tai: i128) -> (i128, f64) {
    let tt = tai + TT_MINUS_TAI_NS;
    let tt_seconds = seconds(tt);
    match scale {
        Scale::Tai => (tai, 0.0),
        Scale::Tt => (tt, 0.0),
        Scale::Tdb => (tt, tdb_offset_from_tt(tt_seconds) * 1e9),
        Scale::Tcb => {
            let tdb_minus_tt = tdb_offset_from_tt(tt_seconds);
            // TCB − TDB = (TDB − TDB₀ − T₀)·L_B/(1 − L_B) − TDB₀.
            let tdb_minus_t0 = seconds(tt - T0_NS) + tdb_minus_tt;
            let tcb_minus_tdb = (tdb_minus_t0 - TDB0_SECONDS) * (L_B / (1.0 - L_B)) - TDB0_SECONDS;
            (tt, (tdb_minus_tt + tcb_minus_tdb) * 1e9)
        }
        Scale::Tcg => {
            // TCG − TT = (TT − T₀)·L_G/(1 − L_G).
            (tt, seconds(tt - T0_NS) * (L_G / (1.0 - L_G)) * 1e9)
        }
        Scale::Et => {
            let first = et_minus_tt(tt_seconds);
            let second = et_minus_tt(tt_seconds + first);
            (tt, et_minus_tt(tt_seconds + second) * 1e9)
        }
        Scale::Gpst | Scale::Gst | Scale::Qzsst => (tai - TAI_MINUS_GPST_NS, 0.0),
        Scale::Bdt => (tai - TAI_MINUS_BDT_NS, 0.0),
        // Not uniform-from-TAI: handled by the callers.
        Scale::Utc | Scale::Ut1 => (tai, 0.0),
    }
}

/// TDB − TT (s) at TT `tt_seconds` past J2000: the series evaluated at TDB, found by one
/// fixed-point step (the series' rate is < 3.3e-10, so the residual is < 1e-18 s).
fn tdb_offset_from_tt(tt_seconds: f64) -> f64 {
    tdb_minus_tt(tt_seconds + tdb_minus_tt(tt_seconds))
}

/// The TAI instant (ns past J2000 TAI, whole + fraction) of a reading of uniform `scale`
/// given as ns past J2000 of that scale.
fn tai_from_uniform(scale: Scale, whole: i128, fraction: f64) -> (i128, f64) {
    let reading_seconds = seconds(whole) + fraction * 1e-9;
    // Each arm: TT as (whole ns, fraction ns).
    let (tt, tt_fraction) = match scale {
        Scale::Tai => return (whole, fraction),
        Scale::Gpst | Scale::Gst | Scale::Qzsst => return (whole + TAI_MINUS_GPST_NS, fraction),
        Scale::Bdt => return (whole + TAI_MINUS_BDT_NS, fraction),
        Scale::Tt | Scale::Utc | Scale::Ut1 => (whole, fraction),
        Scale::Tdb => (whole, fraction - tdb_minus_tt(reading_seconds) * 1e9),
        Scale::Tcb => {
            // TDB = TCB − L_B (TCB − T₀) + TDB₀.
            let tcb_minus_t0 = seconds(whole - T0_NS) + fraction * 1e-9;
            let tdb_minus_tcb = -L_B * tcb_minus_t0 + TDB0_SECONDS;
            let tdb_seconds = reading_seconds + tdb_minus_tcb;
            (
                whole,
                fraction + (tdb_minus_tcb - tdb_minus_tt(tdb_seconds)) * 1e9,
            )
        }
        Scale::Tcg => {
            // TT = TCG − L_G (TCG − T₀).
            let tcg_minus_t0 = seconds(whole - T0_NS) + fraction * 1e-9;
            (whole, fraction - L_G * tcg_minus_t0 * 1e9)
        }
        Scale::Et => (whole, fraction - et_minus_tt(reading_seconds) * 1e9),
    };
    normalize(tt - TT_MINUS_TAI_NS, tt_fraction)
}

// ---------------------------------------------------------------------------------------------
// Instants
// ---------------------------------------------------------------------------------------------

/// The TAI instant of an epoch: ns past J2000 TAI (2000-01-01T12:00:00 TAI).
///
/// Exact for epochs in TAI or TT (all that dynbody creates: [`epoch_from_tai_ns`], the
/// clock's TT); epochs that hifitime made in another scale are converted by hifitime.
pub fn tai_ns(epoch: &Epoch) -> i128 {
    epoch.to_time_scale(TimeScale::TAI).duration.total_nanoseconds() - HIFITIME_TAI_ORIGIN_TO_J2000_NS
}

/// The epoch (a hifitime [`Epoch`] in TAI) `tai` ns past J2000 TAI.
pub fn epoch_from_tai_ns(tai: i128) -> Epoch {
    Epoch::from_tai_duration(Duration::from_total_nanoseconds(
        tai + HIFITIME_TAI_ORIGIN_TO_J2000_NS,
    ))
}

/// TAI ns past J2000 of 0h TAI of MJD `mjd`.
const fn tai_ns_of_mjd(mjd: i64) -> i128 {
    (mjd as i128 - MJD_OF_J2000_DAY as i128) * NS_PER_DAY - J2000_NS_OF_DAY
}

/// First instant of the supported span: 1600-01-01T00:00:00 TAI, ns past J2000 TAI.
const SPAN_START_TAI: i128 = tai_ns_of_mjd(SPAN_FIRST_MJD);
/// End (exclusive) of the supported span: 2201-01-01T00:00:00 TAI, ns past J2000 TAI.
const SPAN_END_TAI: i128 = tai_ns_of_mjd(SPAN_END_MJD);

/// Checks that a TAI instant is in the supported span; `what` names it in the error.
fn check_span(tai: i128, what: &dyn Fn() -> String) -> Result<()> {
    if (SPAN_START_TAI..SPAN_END_TAI).contains(&tai) {
        Ok(())
    } else {
        Err(Error::Time {
            what: what(),
            reason: format!(
                "outside the supported span, {FIRST_YEAR}-01-01T00:00:00 to \
                 {LAST_YEAR}-12-31T23:59:59.999999999 TAI"
            ),
        })
    }
}

/// Whether a TAI instant (ns past J2000 TAI) is inside the supported span.
pub fn in_span(tai: i128) -> bool {
    (SPAN_START_TAI..SPAN_END_TAI).contains(&tai)
}

/// The error for UT1 without an EOP table.
fn ut1_needs_eop(what: String) -> Error {
    Error::Time {
        what,
        reason: "UT1 needs Earth-orientation parameters (UT1 - UTC from an EopTable, e.g. \
                 IERS finals2000A.all); give the table"
            .into(),
    }
}

/// The UTC MJD of a TAI instant, ERFA's quasi-MJD: the day plus the elapsed fraction of that
/// UTC day's length (86 401 s on a leap-second day). Between two daily rows of an EOP table it
/// is proportional to the time elapsed since the first, so interpolating in it is linear in
/// time and continuous through a leap second.
fn mjd_utc_of(tai: i128) -> Result<f64> {
    let utc = utc_from_tai(tai)?;
    let length = day_length_ns(Scale::Utc, utc.mjd)?;
    Ok(utc.mjd as f64 + (utc.nanoseconds as f64 + utc.fraction) / length as f64)
}

/// UT1 − TAI (ns, as f64) at a TAI instant, from the table.
fn ut1_minus_tai_ns(tai: i128, eop: &EopTable) -> Result<f64> {
    Ok(eop.ut1_minus_tai_at_mjd_utc(mjd_utc_of(tai)?)? * 1e9)
}

/// The reading of `scale` at `epoch`. `eop` is needed for UT1 only.
///
/// Errors ([`Error::Time`]): the epoch outside the supported span; UTC (or UT1) before
/// 1960-01-01; UT1 without `eop`; UT1 outside the table's span ([`Error::Ephemeris`]).
pub fn reading(epoch: &Epoch, scale: Scale, eop: Option<&EopTable>) -> Result<ScaleTime> {
    let tai = tai_ns(epoch);
    let what = || format!("epoch {} read in {scale}", format_tai(tai));
    check_span(tai, &what)?;
    match scale {
        Scale::Utc => utc_from_tai(tai),
        Scale::Ut1 => {
            let table = eop.ok_or_else(|| ut1_needs_eop(what()))?;
            let offset = ut1_minus_tai_ns(tai, table)?;
            Ok(ScaleTime::from_ns_since_j2000(Scale::Ut1, tai, offset))
        }
        uniform => {
            let (whole, fraction) = uniform_from_tai(uniform, tai);
            Ok(ScaleTime::from_ns_since_j2000(uniform, whole, fraction))
        }
    }
}

/// The epoch of a reading, rounded to the nanosecond. The reading's time of day must be
/// within its day (`nanoseconds` below 86 400 s, or below that UTC day's length).
///
/// Errors ([`Error::Time`], naming the reading): outside the supported span; UTC before
/// 1960-01-01 or a time of day past the end of that UTC day; UT1 without `eop` or outside
/// its span.
pub fn epoch_from_reading(reading: &ScaleTime, eop: Option<&EopTable>) -> Result<Epoch> {
    let label = || {
        let (year, month, day) = civil_from_mjd(reading.mjd);
        format!(
            "{year:04}-{month:02}-{day:02} + {} ns {}",
            reading.nanoseconds, reading.scale
        )
    };
    // Guards the arithmetic below against absurd days before the span check of the result
    // (every scale reads within a few minutes of TAI inside the span).
    if !(SPAN_FIRST_MJD - 2..=SPAN_END_MJD + 2).contains(&reading.mjd) {
        check_span(tai_ns_of_mjd(reading.mjd), &label)?;
    }
    let (whole, fraction) = match reading.scale {
        Scale::Utc => tai_from_utc(reading)?,
        Scale::Ut1 => {
            let table = eop.ok_or_else(|| ut1_needs_eop(label()))?;
            let (ut1, ut1_fraction) = reading.ns_since_j2000();
            // TAI = UT1 − (UT1 − TAI)(TAI): UT1 − TAI changes by < 1e-7 s per s, so each
            // step shrinks the error by 1e-7; three steps from TAI ≈ UT1 + 37 s leave < 1e-20 s.
            let mut tai = ut1 + 37 * NS_PER_SECOND;
            let mut tai_fraction = 0.0;
            for _ in 0..3 {
                let probe = round_ns(tai, tai_fraction).clamp(SPAN_START_TAI, SPAN_END_TAI - 1);
                let offset = ut1_minus_tai_ns(probe, table)?;
                (tai, tai_fraction) = normalize(ut1, ut1_fraction - offset);
            }
            (tai, tai_fraction)
        }
        uniform => {
            if reading.nanoseconds >= NS_PER_DAY || reading.nanoseconds < 0 {
                return Err(Error::Time {
                    what: label(),
                    reason: format!("a day of {uniform} has 86400 s"),
                });
            }
            let (whole, fraction) = reading.ns_since_j2000();
            tai_from_uniform(uniform, whole, fraction)
        }
    };
    let tai = round_ns(whole, fraction);
    check_span(tai, &label)?;
    Ok(epoch_from_tai_ns(tai))
}

/// `tai` as ISO text in TAI (for messages; no span check).
fn format_tai(tai: i128) -> String {
    ScaleTime::from_ns_since_j2000(Scale::Tai, tai, 0.0)
        .iso()
        .unwrap_or_else(|_| format!("{tai} ns past J2000 TAI"))
}

/// ISO text of `epoch` in `scale` (see [`ScaleTime::iso`]); `eop` for UT1.
pub fn format_epoch(epoch: &Epoch, scale: Scale, eop: Option<&EopTable>) -> Result<String> {
    reading(epoch, scale, eop)?.iso()
}

/// The two-part Julian date of `epoch` in `scale` (see [`ScaleTime::julian_date`]).
pub fn julian_date(epoch: &Epoch, scale: Scale, eop: Option<&EopTable>) -> Result<(f64, f64)> {
    reading(epoch, scale, eop)?.julian_date()
}

/// The epoch at two-part Julian date `jd1 + jd2` of `scale` (any split; for UTC, ERFA's
/// quasi-JD), rounded to the nanosecond. Each part is split exactly into whole days and a
/// fraction, so the sum loses nothing beyond the `f64` resolution of the fractions (~1e-11 s
/// for fractions below one day).
///
/// Errors: [`Error::NonFinite`] for NaN or infinite parts; [`Error::Time`] as
/// [`epoch_from_reading`].
pub fn epoch_from_julian_date(jd1: f64, jd2: f64, scale: Scale, eop: Option<&EopTable>) -> Result<Epoch> {
    Error::check_finite(|| format!("Julian date ({jd1}, {jd2}) {scale}"), &[jd1, jd2])?;
    let what = || format!("Julian date ({jd1}, {jd2}) {scale}");
    // |jd| below 2^52 so that floor and the subtraction are exact; the span is far inside.
    let limit = 4.0e15;
    if jd1.abs() > limit || jd2.abs() > limit {
        return Err(Error::Time {
            what: what(),
            reason: format!("outside the supported span, years {FIRST_YEAR} to {LAST_YEAR}"),
        });
    }
    let (whole1, whole2) = (jd1.floor(), jd2.floor());
    // MJD = JD − 2400000.5 = (whole1 + whole2 − 2400000) + (rest1 + rest2 − 0.5).
    let rest = (jd1 - whole1) + (jd2 - whole2) - 0.5;
    let carry = rest.floor();
    let mjd = whole1 as i64 + whole2 as i64 - 2_400_000 + carry as i64;
    let day_fraction = rest - carry;
    if !(SPAN_FIRST_MJD - 2..=SPAN_END_MJD + 2).contains(&mjd) {
        return Err(Error::Time {
            what: what(),
            reason: format!("outside the supported span, years {FIRST_YEAR} to {LAST_YEAR}"),
        });
    }
    let length = day_length_ns(scale, mjd)?;
    let ns = day_fraction * length as f64;
    let (nanoseconds, fraction) = normalize(0, ns);
    let reading = ScaleTime {
        scale,
        mjd,
        nanoseconds: nanoseconds.min(length - 1),
        fraction,
    };
    epoch_from_reading(&reading, eop)
}

/// The reading of a uniform scale, or of UTC, at a day and a time of day given exactly as a
/// fraction of the day `numerator / 10^20` (for the JD, MJD and SEC text forms).
pub(crate) fn reading_from_day_fraction(scale: Scale, mjd: i64, numerator: i128) -> Result<ScaleTime> {
    const DENOMINATOR: i128 = 100_000_000_000_000_000_000; // 10^20
    let length = day_length_ns(scale, mjd)?;
    // numerator < 10^20 and length < 8.7e13: the product fits in an i128 (< 1.7e38).
    let scaled = numerator * length;
    Ok(ScaleTime {
        scale,
        mjd,
        nanoseconds: scaled / DENOMINATOR,
        fraction: (scaled % DENOMINATOR) as f64 / DENOMINATOR as f64,
    })
}

/// Length (ns) of the UTC day `mjd` (86 400 s ± the step at its end); an error before 1960
/// or outside the span.
pub(crate) fn utc_day_length(mjd: i64) -> Result<i128> {
    day_length_ns(Scale::Utc, mjd)
}

/// MJD bounds of the supported span (first day, the day after the last).
pub(crate) const SPAN_MJD: (i64, i64) = (SPAN_FIRST_MJD, SPAN_END_MJD);

#[cfg(test)]
mod tests {
    use super::*;

    fn tai_of(text: &str) -> i128 {
        tai_ns(&crate::time::parse_epoch(text).unwrap())
    }

    #[test]
    fn calendar_round_trips_and_matches_known_mjds() {
        // MJD 0 = 1858-11-17, J2000's day = MJD 51544, 1960-01-01 = MJD 36934 (JD 2436934.5).
        assert_eq!(mjd_from_civil(1858, 11, 17), 0);
        assert_eq!(mjd_from_civil(2000, 1, 1), 51_544);
        assert_eq!(mjd_from_civil(1960, 1, 1), 36_934);
        assert_eq!(
            mjd_from_civil(1600, 3, 1) - mjd_from_civil(1600, 2, 28),
            2,
            "1600 is a leap year"
        );
        assert_eq!(
            mjd_from_civil(1900, 3, 1) - mjd_from_civil(1900, 2, 28),
            1,
            "1900 is not"
        );
        for mjd in (SPAN_FIRST_MJD - 400..SPAN_END_MJD + 400).step_by(7) {
            let (y, m, d) = civil_from_mjd(mjd);
            assert!(d >= 1 && d <= days_in_month(y, m), "{mjd}: {y}-{m}-{d}");
            assert_eq!(mjd_from_civil(y, m, d), mjd);
        }
    }

    /// ERFA references, made with pyerfa 2.0.1.5 (ERFA C):
    /// `erfa.dat(1968, 12, 21, 0.0)` = 7.02549 (the 1968-02-01 expression
    /// 4.2131700 + (MJD − 39126) × 0.002592 at MJD 40211);
    /// `erfa.dat(1962, 6, 1, 0.25)` = 2.015742 (1.8458580 + (37816.25 − 37665) × 0.0011232).
    #[test]
    fn tai_minus_utc_follows_the_drift_formulas_before_1972() {
        let day = UtcDay::of(mjd_from_civil(1968, 12, 21)).unwrap();
        assert_eq!(day.dat0, 7_025_490_000);
        assert_eq!(day.rate, 2_592_000, "0.002592 s per day");
        assert_eq!(day.length, NS_PER_DAY);
        let (whole, rest) = UtcDay::of(mjd_from_civil(1962, 6, 1))
            .unwrap()
            .tai_minus_utc(NS_PER_DAY / 4, 0.0);
        assert_eq!((whole, rest), (2_015_742_000, 0.0));
        // 1961-07-31 ends 0.05 s early (TAI − UTC steps from 1.697570 to 1.647570 s)…
        assert_eq!(
            UtcDay::of(mjd_from_civil(1961, 7, 31)).unwrap().length,
            NS_PER_DAY - 50_000_000
        );
        // …and 2016-12-31 lasts 86 401 s.
        assert_eq!(
            UtcDay::of(mjd_from_civil(2016, 12, 31)).unwrap().length,
            NS_PER_DAY + NS_PER_SECOND
        );
        assert!(UtcDay::of(mjd_from_civil(1959, 12, 31)).is_none());
    }

    /// The issue's 1968 case: UTC 1968-12-21T00:00:00 is TAI 00:00:07.02549 (the old code,
    /// taking TAI − UTC = 0 before 1972, put them at the same instant).
    #[test]
    fn utc_in_1968_is_seven_seconds_behind_tai() {
        let tai = tai_of("1968-12-21T00:00:00 UTC");
        assert_eq!(tai, tai_of("1968-12-21T00:00:07.02549 TAI"));
        let text = format_epoch(&epoch_from_tai_ns(tai), Scale::Utc, None).unwrap();
        assert_eq!(text, "1968-12-21T00:00:00 UTC");
    }

    /// The other scales against ERFA at one epoch each (pyerfa 2.0.1.5):
    /// ```text
    /// import erfa
    /// tai = (2460310.5, 37.0 / 86400)                       # 2024-01-01T00:00:00 UTC
    /// tt = erfa.taitt(*tai)
    /// dtr = erfa.dtdb(*tt, 0.0, 0.0, 0.0, 0.0)
    /// tdb = erfa.tttdb(*tt, dtr); tcb = erfa.tdbtcb(*tdb); tcg = erfa.tttcg(*tt)
    /// [x[1] * 86400 for x in (tdb, tcb, tcg)]               # seconds of the day
    /// t = erfa.tcbtdb(2460310.5, 0.0)                       # 2024-01-01T00:00:00 TCB
    /// (erfa.tdbtt(*t, erfa.dtdb(*t, 0, 0, 0, 0))[1] - 0.0) * 86400 - 86400
    /// t = erfa.tcgtt(2460310.5, 0.0)                        # 2024-01-01T00:00:00 TCG
    /// ```
    /// gives TDB 69.18388078674502, TCB 92.18036331659013, TCG 70.21764499607046 s after
    /// 2024-01-01T00:00:00, and the TCB label 2024-01-01T00:00:00 at TT −22.99636185683846 s
    /// from the TT label (the issue: hifitime put it 9.0 s after), the TCG label at TT
    /// −1.0336449471337448 s.
    #[test]
    fn tdb_tcb_tcg_match_erfa_at_2024() {
        let epoch = crate::time::parse_epoch("2024-01-01T00:00:00 UTC").unwrap();
        let seconds_of_day = |scale| {
            let r = reading(&epoch, scale, None).unwrap();
            assert_eq!(r.mjd, mjd_from_civil(2024, 1, 1));
            (r.nanoseconds as f64 + r.fraction) * 1e-9
        };
        // ERFA's values to 1e-11 s; tolerance 1 ns (the requirement), far above the f64 resolution
        // of the references (1e-12 s at 100 s) and ERFA's own (1e-11 s).
        for (scale, erfa) in [
            (Scale::Tt, 69.184),
            (Scale::Tdb, 69.183_880_786_745_02),
            (Scale::Tcb, 92.180_363_316_590_13),
            (Scale::Tcg, 70.217_644_996_070_46),
        ] {
            let error = seconds_of_day(scale) - erfa;
            assert!(error.abs() < 1e-9, "{scale}: {error:e} s");
        }
        let tt_label = tai_of("2024-01-01T00:00:00 TT");
        for (text, erfa) in [
            ("2024-01-01T00:00:00 TCB", -22.996_361_856_838_46),
            ("2024-01-01T00:00:00 TCG", -1.033_644_947_133_744_8),
        ] {
            let error = (tai_of(text) - tt_label) as f64 * 1e-9 - erfa;
            // The instant is rounded to the nanosecond: 0.5 ns, plus ERFA's 1e-11 s.
            assert!(error.abs() < 1e-9, "{text}: {error:e} s");
        }
    }

    /// 1971-12-31 ended with a +0.107758 s step under a drift of 0.002592 s/day: ERFA's formula
    /// maps its end to 3.2 ns after 1972-01-01T00:00:00 UTC (TAI 00:00:10); that 0h and the
    /// instants just after it read on 1972-01-01, so its labels round-trip.
    #[test]
    fn utc_overlap_after_a_pre_1972_step_reads_on_the_next_day() {
        let new_day = tai_of("1972-01-01T00:00:00 UTC");
        assert_eq!(new_day, tai_of("1972-01-01T00:00:10 TAI"));
        for after in [0, 1, 3] {
            let utc = utc_from_tai(new_day + after).unwrap();
            assert_eq!((utc.mjd, utc.nanoseconds), (mjd_from_civil(1972, 1, 1), after));
        }
        let day = UtcDay::of(mjd_from_civil(1971, 12, 31)).unwrap();
        assert_eq!(day.length, NS_PER_DAY + 107_758_000);
        // The end of 1971-12-31 by ERFA's formula: 3.2 ns into the overlap.
        let (offset, fraction) = day.tai_minus_utc(day.length, 0.0);
        let end = i128::from(mjd_from_civil(1971, 12, 31)) * NS_PER_DAY + day.length + offset;
        let start = i128::from(mjd_from_civil(1972, 1, 1)) * NS_PER_DAY + 10 * NS_PER_SECOND;
        let overlap = (end - start) as f64 + fraction;
        assert!((overlap - 0.107_758 * 3e-8 * 1e9).abs() < 1e-3, "{overlap} ns");
    }

    #[test]
    fn readings_round_trip_to_the_nanosecond() {
        for k in 0..200_i128 {
            let tai = SPAN_START_TAI + k * (SPAN_END_TAI - SPAN_START_TAI - 1) / 199;
            let epoch = epoch_from_tai_ns(tai);
            for scale in Scale::ALL {
                let Ok(r) = reading(&epoch, scale, None) else {
                    assert!(
                        scale == Scale::Ut1
                            || (scale == Scale::Utc && tai < tai_of("1960-01-01T00:00:10 TAI")),
                        "{scale} at {tai}"
                    );
                    continue;
                };
                let back = epoch_from_reading(&r, None).unwrap();
                assert_eq!(tai_ns(&back), tai, "{scale}");
                let (jd1, jd2) = r.julian_date().unwrap();
                let from_jd = tai_ns(&epoch_from_julian_date(jd1, jd2, scale, None).unwrap());
                // jd2 < 1 carries 1.1e-16 day = 1e-11 s of resolution: exact after rounding
                // to the nanosecond except within 1e-11 s of a half nanosecond.
                assert!((from_jd - tai).abs() <= 1, "{scale}: {from_jd} vs {tai}");
            }
        }
    }

    #[test]
    fn out_of_span_is_an_error() {
        let early = epoch_from_tai_ns(SPAN_START_TAI - 1);
        assert!(matches!(
            reading(&early, Scale::Tt, None),
            Err(Error::Time { .. })
        ));
        let late = epoch_from_tai_ns(SPAN_END_TAI);
        assert!(matches!(
            format_epoch(&late, Scale::Tdb, None),
            Err(Error::Time { .. })
        ));
        let before_utc = epoch_from_tai_ns(tai_of("1959-06-01T00:00:00 TAI"));
        let error = format_epoch(&before_utc, Scale::Utc, None).unwrap_err();
        assert!(error.to_string().contains("UTC began on 1960-01-01"), "{error}");
        assert!(matches!(
            epoch_from_julian_date(f64::NAN, 0.0, Scale::Tt, None),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            epoch_from_julian_date(1e300, 0.0, Scale::Tt, None),
            Err(Error::Time { .. })
        ));
        let ut1 = reading(&epoch_from_tai_ns(0), Scale::Ut1, None).unwrap_err();
        assert!(
            ut1.to_string().contains("UT1 needs Earth-orientation parameters"),
            "{ut1}"
        );
    }
}
