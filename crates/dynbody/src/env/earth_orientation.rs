//! The Earth's orientation: the rotation from the ICRF (GCRS axes) to the ITRF, and the IERS
//! Earth-orientation parameters (EOP) it needs.
//!
//! # Model
//!
//! [`EarthRotationModel::Iau2006`] is the CIO-based transformation of the IERS Conventions 2010
//! (chapter 5), with IAU 2006 precession and IAU 2000A nutation, evaluated with `sofars` (a Rust
//! port of IAU SOFA):
//!
//! ```text
//! v_ITRF = W(x_p, y_p, s') · R3(ERA) · C(X + dX, Y + dY, s) · v_ICRF
//! ```
//!
//! - `C` (celestial to intermediate) from the CIP coordinates `X, Y` and the CIO locator `s`
//!   of IAU 2006/2000A (`sofars::pnp::xys06a`), plus the IERS celestial-pole offsets `dX, dY`
//!   when an EOP table is given (`sofars::pnp::c2ixys`);
//! - `ERA`, the Earth rotation angle at UT1 (IERS Conventions 2010 eq. 5.15,
//!   `sofars::erst::era00`);
//! - `W`, polar motion from the pole coordinates `x_p, y_p` and the TIO locator
//!   `s' ≈ −47 µas · t` (`sofars::pnp::pom00`, `sofars::pnp::sp00`),
//!
//! composed as in `sofars::pnp::c2tcio`.
//!
//! # Accuracy
//!
//! - With an EOP table (IERS Bulletin A, [`EopTable`]): the IAU 2006/2000A model plus the
//!   observed `dX, dY` follows the true celestial pole to about 0.1 mas (≈ 3 mm at the Earth's
//!   surface). Linear interpolation of the daily values and the sub-daily ocean-tide and
//!   libration terms that are not modelled (IERS Conventions 2010 §5.5.1–5.5.3: below 1 mas in
//!   the pole, below 0.1 ms in UT1) add at most a few centimetres at the surface.
//!   Predicted rows (flag `P`) are only as good as the prediction (UT1 a few ms after weeks).
//! - Without EOP: UT1 is taken as UTC (the IERS keeps |UT1 − UTC| < 0.9 s, so up to 0.9 s of
//!   rotation: 0.9 s × 465 m/s ≈ 420 m at the equator), there is no polar motion (|x_p|, |y_p|
//!   ≲ 0.5″, ≈ 10–15 m at the surface) and no `dX, dY` (≲ 1 mas, a few cm).
//! - [`EarthRotationModel::RotationAngleOnly`]: a rotation by ERA about the ICRF z axis only
//!   (`v_ITRF = R3(ERA) · v_ICRF`; UT1 from the table when one is given, no polar motion). The
//!   frame's pole is then the ICRF pole, not the CIP: it is off by the accumulated precession
//!   and nutation, `√(X² + Y²)` ≈ 2004″ per century from J2000 (≈ 0.056° per decade, 20″ a
//!   year) plus up to ≈ 20″ of nutation — ≈ 6 km at the surface after ten years. (In this
//!   CIO-based form the missing precession does not add a rotation about the pole: the CIO
//!   does not move along the equator, apart from the tiny `s`.)
//!
//! # Slow terms
//!
//! Precession–nutation, polar motion and UT1 − TT change slowly, so [`EarthOrientation::slow_terms`]
//! evaluates them once per time step ([`EarthSlowTerms`]; the nutation series make this the
//! expensive part) and [`EarthOrientation::transform`] recomputes only the Earth rotation angle
//! at each derivative evaluation. Holding the slow terms for Δt costs about
//! Δt × 1.5·10⁻¹¹ rad/s (the CIP moves on the sky by less than 100″ a year: 20″ a year of
//! precession plus the rates of the nutation terms), i.e. < 10⁻⁹ rad ≈ 6 mm at the surface for
//! Δt = 60 s, plus the drift of UT1 − TT (LOD/86400 ≈ 10⁻⁸ s/s: < 1 µs, 0.3 mm, over 60 s).
//!
//! The angular velocity of the ITRF relative to the ICRF, in ITRF axes, is
//! `ω = W · (0, 0, ω_E (1 − LOD/86400))` with `ω_E` = 7.292115146706979·10⁻⁵ rad/s (the ERA rate
//! per UT1 second). The rate of the precession–nutation matrix (≲ 10⁻¹¹ rad/s, 10⁻⁷ of ω) and of
//! polar motion (~10⁻¹³ rad/s) are neglected.
//!
//! # EOP table
//!
//! [`EopTable`] reads IERS `finals2000A.all` / `.data` / `.daily` (Bulletin A columns, format of
//! `ReadMe.finals2000A`) and interpolates linearly in MJD (UTC). UT1 − UTC jumps by 1 s at leap
//! seconds, so UT1 − TAI (continuous) is interpolated and TAI − UTC (ERFA's leap-second
//! table) added back at the query instant.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::data_file::number as shown;
use crate::error::{Error, Result};
use crate::math::{Matrix3, Vector3};

/// Radians per arcsecond.
const RADIANS_PER_ARCSECOND: f64 = std::f64::consts::PI / (180.0 * 3600.0);
/// Radians per milliarcsecond.
const RADIANS_PER_MILLIARCSECOND: f64 = RADIANS_PER_ARCSECOND / 1000.0;
/// Julian date of MJD 0.
const MJD_ZERO_JULIAN_DATE: f64 = 2_400_000.5;
/// TT − TAI, seconds (exact by definition).
const TT_MINUS_TAI: f64 = 32.184;
/// Seconds per day.
const SECONDS_PER_DAY: f64 = 86_400.0;
/// Largest change of UT1 − TAI accepted between consecutive rows, seconds, plus
/// [`MAX_UT1_DRIFT_PER_DAY`] per day between them. Natural changes are a few ms a day; a leap
/// second missing from (or added to) ERFA's table shows up as a 1 s step.
const MAX_UT1_STEP: f64 = 0.5;
/// Allowed natural drift of UT1 − TAI per day between rows, seconds (|LOD excess| < 5 ms).
const MAX_UT1_DRIFT_PER_DAY: f64 = 0.01;

/// Nominal rate of the Earth rotation angle, rad per second of UT1:
/// 2π × 1.00273781191135448 / 86400 (IERS Conventions 2010 eq. 5.15).
pub const EARTH_ROTATION_RATE: f64 = 7.292_115_146_706_979e-5;

/// One day of an EOP table (units already converted).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct EopRow {
    /// MJD (UTC) of 0h UTC of the day.
    mjd_utc: f64,
    /// Pole x coordinate, rad.
    x_pole: f64,
    /// Pole y coordinate, rad.
    y_pole: f64,
    /// UT1 − UTC, s.
    ut1_minus_utc: f64,
    /// TAI − UTC at 0h UTC of the day, s (ERFA's table, `sofars::ts::dat`).
    tai_minus_utc: f64,
    /// Excess length of day, s (blank in the file: `None`).
    length_of_day_excess: Option<f64>,
    /// Celestial-pole offset dX, rad (blank: `None`).
    dx: Option<f64>,
    /// Celestial-pole offset dY, rad (blank: `None`).
    dy: Option<f64>,
}

/// Daily IERS Earth-orientation parameters (Bulletin A columns of `finals2000A.all`).
///
/// Rows are strictly increasing in MJD (UTC); the table ends at the first row without polar
/// motion or UT1 − UTC (the file's far-future lines). Query with [`EopTable::at_mjd_utc`].
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EopTable {
    /// Where the table came from (the path for [`EopTable::load`]).
    name: String,
    /// The days, increasing MJD.
    rows: Vec<EopRow>,
}

/// Earth-orientation parameters at one instant, interpolated from an [`EopTable`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EopValues {
    /// Pole x coordinate (CIP in the ITRS, along the 0° meridian), rad.
    pub x_pole: f64,
    /// Pole y coordinate (CIP in the ITRS, along the 90° W meridian), rad.
    pub y_pole: f64,
    /// UT1 − UTC, s.
    pub ut1_minus_utc: f64,
    /// Excess of the length of day over 86400 s, s (0 where the table has no LOD).
    pub length_of_day_excess: f64,
    /// Celestial-pole offset dX w.r.t. IAU 2006/2000A, rad (0 where the table has none).
    pub dx: f64,
    /// Celestial-pole offset dY w.r.t. IAU 2006/2000A, rad (0 where the table has none).
    pub dy: f64,
}

impl EopValues {
    /// All parameters zero (UT1 = UTC, no polar motion, no pole offsets).
    const ZERO: EopValues = EopValues {
        x_pole: 0.0,
        y_pole: 0.0,
        ut1_minus_utc: 0.0,
        length_of_day_excess: 0.0,
        dx: 0.0,
        dy: 0.0,
    };
}

/// TAI − UTC (s) at a UTC instant given as MJD: ERFA's table (`sofars::ts::dat`, through
/// [`crate::time::scales`]); 0 before 1960, when UTC did not exist.
fn tai_minus_utc_at_mjd_utc(mjd_utc: f64) -> f64 {
    crate::time::scales::tai_minus_utc_at_mjd_utc(mjd_utc)
}

/// TAI − UTC (s) at a TT instant given as MJD: the value in force at that instant's UTC.
fn tai_minus_utc_at_mjd_tt(mjd_tt: f64) -> f64 {
    crate::time::scales::tai_minus_utc_at_mjd_tt(mjd_tt)
}

/// An MJD (UTC) as a calendar date for messages (`"2024-05-10T00:00:00 UTC"`), or the number
/// when it is outside the supported span.
fn mjd_utc_text(mjd_utc: f64) -> String {
    crate::time::parse_epoch(&format!("MJD {mjd_utc} UTC"))
        .and_then(|epoch| crate::time::format_epoch(&epoch, crate::time::Scale::Utc, None))
        .unwrap_or_else(|_| format!("MJD {mjd_utc}"))
}

/// The text of 1-based, inclusive columns `first..=last` of an ASCII line, trimmed; empty when
/// the line is shorter (trailing blanks are often stripped).
fn columns(line: &str, first: usize, last: usize) -> &str {
    let end = last.min(line.len());
    let start = first - 1;
    if start >= end {
        ""
    } else {
        line.get(start..end).unwrap_or("").trim()
    }
}

/// Linear interpolation `a + f (b − a)`.
fn lerp(a: f64, b: f64, fraction: f64) -> f64 {
    a + fraction * (b - a)
}

/// Interpolation of a parameter that may be blank: both present → linear; one present → that
/// one; none → 0.
fn lerp_optional(a: Option<f64>, b: Option<f64>, fraction: f64) -> f64 {
    match (a, b) {
        (Some(a), Some(b)) => lerp(a, b, fraction),
        (Some(v), None) | (None, Some(v)) => v,
        (None, None) => 0.0,
    }
}

/// MJD of 1960-01-01, when UTC began: the earliest day an EOP row may have.
const MIN_MJD: f64 = 36_934.0;
/// MJD of 2100-01-01: the latest day an EOP row may have (the IERS predicts one year ahead).
const MAX_MJD: f64 = 88_069.0;
/// Largest |x_p|, |y_p| accepted, arcsec. The pole has stayed within 0.6″ of the ITRF pole
/// since 1962 (finals2000A.all: |x_p| ≤ 0.33″, |y_p| ≤ 0.60″); a larger value is a damaged
/// column.
const MAX_POLE_ARCSECONDS: f64 = 2.0;
/// Largest |LOD| accepted, ms (finals2000A.all: |LOD| ≤ 4.1 ms since 1973).
const MAX_LOD_MILLISECONDS: f64 = 10.0;
/// Largest |dX|, |dY| accepted, mas (finals2000A.all: ≤ 9 mas since 1973).
const MAX_POLE_OFFSET_MILLIARCSECONDS: f64 = 100.0;

/// A column field of a finals2000A line: its label, 1-based inclusive columns, and the
/// largest magnitude accepted (`f64::INFINITY`: any).
struct Field {
    label: &'static str,
    first: usize,
    last: usize,
    limit: f64,
    unit: &'static str,
}

const MJD_FIELD: Field = Field {
    label: "MJD",
    first: 8,
    last: 15,
    limit: f64::INFINITY,
    unit: "",
};
const X_POLE_FIELD: Field = Field {
    label: "x_p",
    first: 19,
    last: 27,
    limit: MAX_POLE_ARCSECONDS,
    unit: "arcsec",
};
const Y_POLE_FIELD: Field = Field {
    label: "y_p",
    first: 38,
    last: 46,
    limit: MAX_POLE_ARCSECONDS,
    unit: "arcsec",
};
const UT1_FIELD: Field = Field {
    label: "UT1-UTC",
    first: 59,
    last: 68,
    limit: f64::INFINITY,
    unit: "s",
};
const LOD_FIELD: Field = Field {
    label: "LOD",
    first: 80,
    last: 86,
    limit: MAX_LOD_MILLISECONDS,
    unit: "ms",
};
const DX_FIELD: Field = Field {
    label: "dX",
    first: 98,
    last: 106,
    limit: MAX_POLE_OFFSET_MILLIARCSECONDS,
    unit: "mas",
};
const DY_FIELD: Field = Field {
    label: "dY",
    first: 117,
    last: 125,
    limit: MAX_POLE_OFFSET_MILLIARCSECONDS,
    unit: "mas",
};

impl EopTable {
    /// Reads an IERS `finals2000A` file (`.all`, `.data` or `.daily`).
    ///
    /// Errors: [`Error::DataFile`] naming the path when the file is missing (the message
    /// names the package that ships finals2000A.all) or unreadable, or when its content is
    /// corrupt (see [`EopTable::parse`]).
    pub fn load(path: &Path) -> Result<Self> {
        let bytes = super::data_file::read(path)?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    /// Parses the text of a `finals2000A` file; `name` names it in errors and in
    /// [`EopTable::name`]. See [`EopTable::from_bytes`].
    pub fn parse(text: &str, name: &str) -> Result<Self> {
        Self::from_bytes(text.as_bytes(), name)
    }

    /// Parses the bytes of a `finals2000A` file; `name` names it in errors and in
    /// [`EopTable::name`].
    ///
    /// Per line (columns of `ReadMe.finals2000A`): MJD (8–15), Bulletin A x_p (19–27, arcsec),
    /// y_p (38–46, arcsec), UT1 − UTC (59–68, s), LOD (80–86, ms, may be blank), dX (98–106,
    /// mas, may be blank), dY (117–125, mas, may be blank). Lines end with LF or CR LF;
    /// blank lines are skipped; the first line with blank polar motion or UT1 − UTC ends the
    /// table.
    ///
    /// Errors ([`Error::DataFile`], `path` = `name`, naming the line and the rule): a line
    /// that is not ASCII (the column of the first other byte named); a malformed or
    /// non-finite number (columns named); a line that ends inside a field (truncated); an MJD
    /// outside 1960–2100 (MJD 36934 to 88069), MJDs not strictly increasing;
    /// |UT1 − UTC| ≥ 1 s; |x_p|, |y_p| above 2″, |LOD| above 10 ms or |dX|, |dY| above 100 mas
    /// (several times the largest observed values: a damaged column); a step of UT1 − TAI
    /// between rows that is not explained by ERFA's leap seconds (`crate::time::scales`) (> 0.5 s); fewer than
    /// two rows.
    ///
    /// Memory: one row (88 bytes) per line of at least 59 characters, reserved exactly, so at
    /// most 1.5 × the file's size.
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<Self> {
        let corrupt = |reason: String| Error::DataFile {
            path: name.to_string(),
            reason,
        };
        let lines = || {
            bytes
                .split(|&b| b == b'\n')
                .map(|line| line.strip_suffix(b"\r").unwrap_or(line))
        };
        // Rows need the UT1 − UTC columns, so only lines reaching column 59 can be rows.
        let candidates = lines().filter(|line| line.len() >= UT1_FIELD.first).count();
        let mut rows: Vec<EopRow> = Vec::new();
        rows.try_reserve_exact(candidates)
            .map_err(|error| corrupt(format!("cannot hold {candidates} rows ({error})")))?;
        for (index, raw) in lines().enumerate() {
            let line_number = index + 1;
            if let Some(column) = raw.iter().position(|b| !b.is_ascii()) {
                return Err(corrupt(format!(
                    "line {line_number}: byte 0x{:02x} at column {} is not ASCII text (not an IERS \
                     finals2000A file?)",
                    raw.get(column).copied().unwrap_or(0),
                    column + 1
                )));
            }
            let Ok(line) = std::str::from_utf8(raw) else {
                return Err(corrupt(format!("line {line_number} is not text")));
            };
            if line.trim().is_empty() {
                continue;
            }
            let number = |field: &Field| -> Result<Option<f64>> {
                let text = columns(line, field.first, field.last);
                if text.is_empty() {
                    return Ok(None);
                }
                let (first, last, label) = (field.first, field.last, field.label);
                let length = line.len();
                if (first..last).contains(&length) {
                    return Err(corrupt(format!(
                        "line {line_number} ends at column {length}, inside the {label} field \
                         (columns {first}-{last}): the line is truncated"
                    )));
                }
                match text.parse::<f64>() {
                    Ok(value) if value.is_finite() && value.abs() <= field.limit => Ok(Some(value)),
                    Ok(value) if value.is_finite() => Err(corrupt(format!(
                        "line {line_number}: {label} (columns {first}-{last}) = {} {}: |{label}| \
                         must not exceed {} {} (a damaged column?)",
                        shown(value),
                        field.unit,
                        field.limit,
                        field.unit
                    ))),
                    _ => Err(corrupt(format!(
                        "line {line_number}: {label} (columns {first}-{last}) '{text}' is not a finite number"
                    ))),
                }
            };
            let Some(mjd_utc) = number(&MJD_FIELD)? else {
                return Err(corrupt(format!(
                    "line {line_number}: MJD (columns 8-15) is blank"
                )));
            };
            if !(MIN_MJD..=MAX_MJD).contains(&mjd_utc) {
                return Err(corrupt(format!(
                    "line {line_number}: MJD {} is outside MJD {MIN_MJD} to {MAX_MJD} (1960 to 2100)",
                    shown(mjd_utc)
                )));
            }
            let x_pole = number(&X_POLE_FIELD)?;
            let y_pole = number(&Y_POLE_FIELD)?;
            let ut1_minus_utc = number(&UT1_FIELD)?;
            let (Some(x_pole), Some(y_pole), Some(ut1_minus_utc)) = (x_pole, y_pole, ut1_minus_utc) else {
                break;
            };
            if ut1_minus_utc.abs() >= 1.0 {
                return Err(corrupt(format!(
                    "line {line_number}: UT1-UTC = {} s, but |UT1-UTC| stays below 0.9 s",
                    shown(ut1_minus_utc)
                )));
            }
            let length_of_day_excess = number(&LOD_FIELD)?.map(|ms| ms * 1e-3);
            let dx = number(&DX_FIELD)?.map(|mas| mas * RADIANS_PER_MILLIARCSECOND);
            let dy = number(&DY_FIELD)?.map(|mas| mas * RADIANS_PER_MILLIARCSECOND);
            let tai_minus_utc = tai_minus_utc_at_mjd_utc(mjd_utc);
            if let Some(previous) = rows.last() {
                if mjd_utc <= previous.mjd_utc {
                    return Err(corrupt(format!(
                        "line {line_number}: MJD {mjd_utc} does not follow MJD {} (MJDs must increase)",
                        previous.mjd_utc
                    )));
                }
                let step =
                    (ut1_minus_utc - tai_minus_utc) - (previous.ut1_minus_utc - previous.tai_minus_utc);
                let allowed = MAX_UT1_STEP + MAX_UT1_DRIFT_PER_DAY * (mjd_utc - previous.mjd_utc);
                if step.abs() > allowed {
                    return Err(corrupt(format!(
                        "line {line_number}: UT1-UTC goes from {} s (MJD {}) to {ut1_minus_utc} s \
                         (MJD {mjd_utc}) while TAI-UTC (ERFA leap seconds) goes from {} s to \
                         {tai_minus_utc} s: a leap second is missing from the table or the file",
                        previous.ut1_minus_utc, previous.mjd_utc, previous.tai_minus_utc
                    )));
                }
            }
            rows.push(EopRow {
                mjd_utc,
                x_pole: x_pole * RADIANS_PER_ARCSECOND,
                y_pole: y_pole * RADIANS_PER_ARCSECOND,
                ut1_minus_utc,
                tai_minus_utc,
                length_of_day_excess,
                dx,
                dy,
            });
        }
        if rows.len() < 2 {
            return Err(corrupt(format!(
                "{} parsable row(s) with polar motion and UT1-UTC; at least two are needed \
                 (not an IERS finals2000A file?)",
                rows.len()
            )));
        }
        Ok(EopTable {
            name: name.to_string(),
            rows,
        })
    }

    /// The name given to [`EopTable::parse`] (the path for [`EopTable::load`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of daily rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether the table has no rows (never true for a parsed table).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// First and last MJD (UTC) of the table; queries are answered in between, inclusive.
    pub fn span_mjd(&self) -> (f64, f64) {
        match (self.rows.first(), self.rows.last()) {
            (Some(first), Some(last)) => (first.mjd_utc, last.mjd_utc),
            _ => (f64::NAN, f64::NAN),
        }
    }

    /// The parameters at a UTC instant given as MJD, interpolated linearly between the two
    /// neighbouring days (UT1 − UTC through UT1 − TAI, so no spurious value appears across a
    /// leap second).
    ///
    /// Errors: [`Error::NonFinite`] for a NaN or infinite date; [`Error::Ephemeris`] naming the
    /// table, the date and the span when the date is outside the table.
    pub fn at_mjd_utc(&self, mjd_utc: f64) -> Result<EopValues> {
        let (values, _) = self.interpolate(mjd_utc)?;
        Ok(values)
    }

    /// UT1 − TAI (s) at a UTC instant given as MJD, interpolated linearly (continuous across
    /// leap seconds). Errors as [`EopTable::at_mjd_utc`].
    pub fn ut1_minus_tai_at_mjd_utc(&self, mjd_utc: f64) -> Result<f64> {
        Ok(self.interpolate(mjd_utc)?.1)
    }

    /// [`EopTable::at_mjd_utc`] plus the interpolated UT1 − TAI (s).
    fn interpolate(&self, mjd_utc: f64) -> Result<(EopValues, f64)> {
        if !mjd_utc.is_finite() {
            return Err(Error::NonFinite {
                what: format!("Earth-orientation query date (MJD UTC) for '{}'", self.name),
            });
        }
        let (first, last) = self.span_mjd();
        let outside = || Error::Ephemeris {
            what: format!(
                "Earth orientation parameters from '{}' at MJD {} UTC ({})",
                self.name,
                shown(mjd_utc),
                mjd_utc_text(mjd_utc)
            ),
            reason: format!(
                "the date is outside the table's span MJD {first} to {last} UTC ({} to {})",
                mjd_utc_text(first),
                mjd_utc_text(last)
            ),
        };
        // NaN span (a deserialized, empty table) also fails here.
        if !(first..=last).contains(&mjd_utc) || self.rows.len() < 2 {
            return Err(outside());
        }
        let upper = self
            .rows
            .partition_point(|row| row.mjd_utc <= mjd_utc)
            .clamp(1, self.rows.len() - 1);
        let (Some(before), Some(after)) = (self.rows.get(upper - 1), self.rows.get(upper)) else {
            return Err(outside());
        };
        let fraction = (mjd_utc - before.mjd_utc) / (after.mjd_utc - before.mjd_utc);
        let ut1_minus_tai = lerp(
            before.ut1_minus_utc - before.tai_minus_utc,
            after.ut1_minus_utc - after.tai_minus_utc,
            fraction,
        );
        let values = EopValues {
            x_pole: lerp(before.x_pole, after.x_pole, fraction),
            y_pole: lerp(before.y_pole, after.y_pole, fraction),
            ut1_minus_utc: ut1_minus_tai + tai_minus_utc_at_mjd_utc(mjd_utc),
            length_of_day_excess: lerp_optional(
                before.length_of_day_excess,
                after.length_of_day_excess,
                fraction,
            ),
            dx: lerp_optional(before.dx, after.dx, fraction),
            dy: lerp_optional(before.dy, after.dy, fraction),
        };
        Ok((values, ut1_minus_tai))
    }
}

/// Which Earth-rotation model [`EarthOrientation`] evaluates (see the module documentation for
/// their accuracy).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum EarthRotationModel {
    /// IAU 2006/2000A, CIO based, with polar motion and (given an EOP table) dX, dY and UT1.
    #[default]
    Iau2006,
    /// A rotation by the Earth rotation angle about the ICRF z axis only: no precession,
    /// nutation or polar motion (UT1 from the EOP table when one is given).
    RotationAngleOnly,
}

/// The Earth's orientation model: the rotation model and, optionally, the IERS EOP table.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EarthOrientation {
    /// The rotation model.
    model: EarthRotationModel,
    /// Daily Earth-orientation parameters; `None`: UT1 = UTC, no polar motion, no dX/dY.
    eop: Option<EopTable>,
}

/// Slowly varying terms of the Earth's orientation at one epoch, computed by
/// [`EarthOrientation::slow_terms`] and used by [`EarthOrientation::transform`] at nearby
/// epochs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthSlowTerms {
    /// Celestial-to-intermediate matrix `C` (v_CIRS = C · v_ICRF; identity for
    /// [`EarthRotationModel::RotationAngleOnly`]).
    pub celestial_to_intermediate: Matrix3,
    /// Polar-motion matrix `W` (v_ITRF = W · v_TIRS; identity without EOP and for
    /// [`EarthRotationModel::RotationAngleOnly`]).
    pub polar_motion: Matrix3,
    /// UT1 − TT, s.
    pub ut1_minus_tt: f64,
    /// Rotation rate of the Earth about the CIP, rad/s of TT:
    /// [`EARTH_ROTATION_RATE`] × (1 − LOD/86400).
    pub rotation_rate: f64,
}

/// A row-major SOFA matrix as a [`Matrix3`].
fn matrix_from_sofa(rows: &[[f64; 3]; 3]) -> Matrix3 {
    Matrix3::new(
        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2], rows[2][0], rows[2][1],
        rows[2][2],
    )
}

/// The IAU 2006/2000A slow terms at TT (two-part Julian date) for the given EOP values and
/// UT1 − TT (s).
fn iau2006_slow_terms(tt_jd1: f64, tt_jd2: f64, ut1_minus_tt: f64, eop: &EopValues) -> EarthSlowTerms {
    let (cip_x, cip_y, cio_locator) = sofars::pnp::xys06a(tt_jd1, tt_jd2);
    let celestial_to_intermediate = sofars::pnp::c2ixys(cip_x + eop.dx, cip_y + eop.dy, cio_locator);
    let tio_locator = sofars::pnp::sp00(tt_jd1, tt_jd2);
    let polar_motion = sofars::pnp::pom00(eop.x_pole, eop.y_pole, tio_locator);
    EarthSlowTerms {
        celestial_to_intermediate: matrix_from_sofa(&celestial_to_intermediate),
        polar_motion: matrix_from_sofa(&polar_motion),
        ut1_minus_tt,
        rotation_rate: rotation_rate(eop.length_of_day_excess),
    }
}

/// Rotation rate (rad/s of TT) for an excess length of day (s).
fn rotation_rate(length_of_day_excess: f64) -> f64 {
    EARTH_ROTATION_RATE * (1.0 - length_of_day_excess / SECONDS_PER_DAY)
}

impl EarthOrientation {
    /// A model; `eop: None` takes UT1 = UTC and no polar motion or pole offsets.
    pub fn new(model: EarthRotationModel, eop: Option<EopTable>) -> Self {
        EarthOrientation { model, eop }
    }

    /// The rotation model.
    pub fn model(&self) -> EarthRotationModel {
        self.model
    }

    /// The EOP table, if any.
    pub fn eop(&self) -> Option<&EopTable> {
        self.eop.as_ref()
    }

    /// Slow terms at TT two-part Julian date (`tt_jd1 + tt_jd2`, any split; e.g. JD of 0h and
    /// the day fraction).
    ///
    /// UTC (for the table and for UT1 = UTC without one) is TT − 32.184 s − (TAI − UTC), with
    /// TAI − UTC from ERFA's table (`sofars::ts::dat`). With a table, UT1 − TT = (UT1 − TAI,
    /// interpolated) − 32.184 s.
    ///
    /// Errors: [`Error::NonFinite`] for a NaN or infinite date; [`Error::Ephemeris`] when the
    /// epoch is outside the EOP table's span.
    pub fn slow_terms(&self, tt_jd1: f64, tt_jd2: f64) -> Result<EarthSlowTerms> {
        Error::check_finite(
            || "Earth orientation epoch (TT two-part Julian date)".to_string(),
            &[tt_jd1, tt_jd2],
        )?;
        let mjd_tt = (tt_jd1 - MJD_ZERO_JULIAN_DATE) + tt_jd2;
        let tai_minus_utc = tai_minus_utc_at_mjd_tt(mjd_tt);
        let (values, ut1_minus_tt) = match &self.eop {
            Some(table) => {
                let mjd_utc = mjd_tt - (TT_MINUS_TAI + tai_minus_utc) / SECONDS_PER_DAY;
                let (values, ut1_minus_tai) = table.interpolate(mjd_utc)?;
                (values, ut1_minus_tai - TT_MINUS_TAI)
            }
            None => (EopValues::ZERO, -(TT_MINUS_TAI + tai_minus_utc)),
        };
        Ok(match self.model {
            EarthRotationModel::Iau2006 => iau2006_slow_terms(tt_jd1, tt_jd2, ut1_minus_tt, &values),
            EarthRotationModel::RotationAngleOnly => EarthSlowTerms {
                celestial_to_intermediate: Matrix3::identity(),
                polar_motion: Matrix3::identity(),
                ut1_minus_tt,
                rotation_rate: rotation_rate(values.length_of_day_excess),
            },
        })
    }

    /// Left transformation `T` (v_ITRF = T · v_ICRF) and the angular velocity of the ITRF
    /// relative to the ICRF (rad/s, ITRF axes) at TT (`tt_jd1 + tt_jd2`), given slow terms
    /// computed at a nearby epoch.
    ///
    /// UT1 = TT + `slow.ut1_minus_tt`, passed to the Earth rotation angle as the two-part date
    /// (`tt_jd1`, `tt_jd2 + ut1_minus_tt/86400`); `T = W · R3(ERA) · C` and
    /// `ω = W · (0, 0, rotation_rate)`. No allocation; non-finite input gives non-finite
    /// output.
    pub fn transform(&self, slow: &EarthSlowTerms, tt_jd1: f64, tt_jd2: f64) -> (Matrix3, Vector3) {
        let angle = earth_rotation_angle(tt_jd1, tt_jd2 + slow.ut1_minus_tt / SECONDS_PER_DAY);
        let (sine, cosine) = angle.sin_cos();
        let rotation = Matrix3::new(cosine, sine, 0.0, -sine, cosine, 0.0, 0.0, 0.0, 1.0);
        let transform = slow.polar_motion * rotation * slow.celestial_to_intermediate;
        let angular_velocity = slow.polar_motion.column(2) * slow.rotation_rate;
        (transform, angular_velocity)
    }
}

/// Earth rotation angle (rad, in [0, 2π)) at UT1 two-part Julian date (any split; the most
/// precise is the JD of 0h plus the day fraction): IERS Conventions 2010 eq. 5.15,
/// `ERA = 2π (0.7790572732640 + 1.00273781191135448 (JD_UT1 − 2451545.0))`.
pub fn earth_rotation_angle(ut1_jd1: f64, ut1_jd2: f64) -> f64 {
    let angle = sofars::erst::era00(ut1_jd1, ut1_jd2);
    if angle >= std::f64::consts::TAU {
        angle - std::f64::consts::TAU
    } else {
        angle
    }
}

/// Greenwich mean sidereal time, IAU 2006 (rad, in [0, 2π)): ERA at UT1 plus the IAU 2006
/// polynomial in TT (Capitaine et al. 2005); both dates two-part Julian dates.
pub fn gmst_2006(ut1_jd1: f64, ut1_jd2: f64, tt_jd1: f64, tt_jd2: f64) -> f64 {
    sofars::erst::gmst06(ut1_jd1, ut1_jd2, tt_jd1, tt_jd2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One ERFA reference case: inputs and ERFA's outputs (tools/make_orientation_fixture.py).
    struct ErfaCase {
        tt_jd1: f64,
        tt_jd2: f64,
        ut1_minus_tt: f64,
        x_pole: f64,
        y_pole: f64,
        dx: f64,
        dy: f64,
        length_of_day_excess: f64,
        era: f64,
        gmst: f64,
        /// `erfa.c2t06a` (no dX, dY).
        c2t: [[f64; 3]; 3],
        /// `xys06a` + dX, dY, `c2ixys`, `era00`, `pom00(sp00)`, `c2tcio`.
        c2t_offsets: [[f64; 3]; 3],
    }

    /// ERFA references (tools/make_orientation_fixture.py, pyerfa 2.0.1.5).
    const ERFA_CASES: [ErfaCase; 7] = [
        ErfaCase {
            tt_jd1: 2444313.5,
            tt_jd2: 0.25,
            ut1_minus_tt: -50.719708399999995,
            x_pole: 1.958938159891191e-07,
            y_pole: 8.659596527874198e-07,
            dx: -3.22885911618951e-09,
            dy: -1.915014040382667e-09,
            length_of_day_excess: 0.0027904,
            era: 4.590911436600784,
            gmst: 4.586484847462268,
            c2t: [
                [-0.12117868374381173, -0.9926306722622885, -0.00027402597345250893],
                [0.9926288148076412, -0.12117898721671254, 0.0019206953713199017],
                [-0.001939747327578389, -3.92587402852967e-05, 0.9999981179177572],
            ],
            c2t_offsets: [
                [-0.12117868374114549, -0.9926306722619813, -0.00027402826562395046],
                [0.9926288148016569, -0.12117898721860927, 0.00192069834432513],
                [
                    -0.0019397505564375107,
                    -3.9260655299338854e-05,
                    0.9999981179114188,
                ],
            ],
        },
        ErfaCase {
            tt_jd1: 2448854.5,
            tt_jd2: 0.5097222222222222,
            ut1_minus_tt: -58.81521,
            x_pole: -2.3639515090900975e-07,
            y_pole: 2.351734204326137e-06,
            dx: -8.62968352374974e-10,
            dy: -1.2314267500182215e-09,
            length_of_day_excess: 0.0016839,
            era: 2.660360200070592,
            gmst: 2.658713512554508,
            c2t: [
                [-0.8864249169649644, 0.4628720151663677, -0.0006034562800116994],
                [-0.4628719055825249, -0.886425122368885, -0.000318521128690008],
                [-0.0006823533235634526, -3.02210678587007e-06, 0.9999997671923773],
            ],
            c2t_offsets: [
                [-0.8864249169646374, 0.4628720151667394, -0.0006034564749755459],
                [-0.46287190558187863, -0.8864251223686865, -0.00031852261970151424],
                [
                    -0.0006823541865318034,
                    -3.0233382126192815e-06,
                    0.9999997671917846,
                ],
            ],
        },
        ErfaCase {
            tt_jd1: 2451544.5,
            tt_jd2: 0.5,
            ut1_minus_tt: -63.8285221,
            x_pole: 2.0992917205724017e-07,
            y_pole: 1.8319509123981703e-06,
            dx: -6.544984694978736e-10,
            dy: -9.890199094634534e-10,
            length_of_day_excess: 0.0009333000000000001,
            era: 4.890306763495783,
            gmst: 4.890306833822855,
            c2t: [
                [0.1769806211258012, -0.9842143360243746, -2.2583731795854217e-05],
                [0.9842143359613637, 0.17698062043422969, 2.9645355681775335e-05],
                [
                    -2.5180501193594415e-05,
                    -2.7473886055042088e-05,
                    0.999999999305564,
                ],
            ],
            c2t_offsets: [
                [0.17698062112581994, -0.9842143360243515, -2.258458936988258e-05],
                [0.9842143359613436, 0.17698062043420443, 2.9646174885909787e-05],
                [-2.5181155692063955e-05, -2.74748750749516e-05, 0.9999999993055204],
            ],
        },
        ErfaCase {
            tt_jd1: 2454647.5,
            tt_jd2: 0.75,
            ut1_minus_tt: -65.6283796,
            x_pole: 1.0120631037265896e-06,
            y_pole: 2.4233799701205043e-06,
            dx: 1.1829453819072678e-09,
            dy: -2.1962059754261984e-09,
            length_of_day_excess: 0.0004919,
            era: 3.2949678448681254,
            gmst: 3.2968677532290904,
            c2t: [
                [-0.9882607072822832, -0.15277455626410857, 0.0008422590016769],
                [0.15277452512050893, -0.9882610657905984, -0.00010157082848844703],
                [0.000847889216920639, 2.829726020842216e-05, 0.9999996401415056],
            ],
            c2t_offsets: [
                [-0.9882607072814317, -0.15277455626502184, 0.0008422598352113392],
                [0.15277452511945225, -0.9882610657905201, -0.00010157317963727027],
                [0.0008478903998660173, 2.8295064002447828e-05, 0.9999996401405649],
            ],
        },
        ErfaCase {
            tt_jd1: 2457754.5,
            tt_jd2: 0.0208333333333333,
            ut1_minus_tt: -68.5927179,
            x_pole: 3.902944058404209e-07,
            y_pole: 1.2757629611556886e-06,
            dx: 5.8177641733144324e-11,
            dy: -8.144869842640206e-10,
            length_of_day_excess: 0.0010342,
            era: 1.882408622326139,
            gmst: 1.8862103156466734,
            c2t: [
                [-0.30659319950690583, 0.9518404856225858, 0.0005476731498653944],
                [-0.9518392337265751, -0.30659368494555606, 0.0015445032571928608],
                [0.0016380338595350888, -4.7762596028899915e-05, 0.9999986572810032],
            ],
            c2t_offsets: [
                [-0.30659319950624, 0.9518404856223438, 0.0005476739429639869],
                [-0.9518392337266897, -0.3065936849461799, 0.00154450306285216],
                [0.0016380339177127301, -4.776341051588488e-05, 0.999998657280869],
            ],
        },
        ErfaCase {
            tt_jd1: 2460440.5,
            tt_jd2: 0.125,
            ut1_minus_tt: -69.2053943,
            x_pole: 6.313728569089487e-08,
            y_pole: 2.029856705163894e-06,
            dx: 1.3817189911621775e-09,
            dy: -3.3936957677667524e-10,
            length_of_day_excess: -0.0003411,
            era: 4.761411497308735,
            gmst: 4.766857811201283,
            c2t: [
                [0.04900283506134304, -0.9987986362443021, -7.995294354916218e-05],
                [0.9987958552515712, 0.04900288731564069, -0.0023572371567006727],
                [0.002358323182500321, 3.5654634958206254e-05, 0.9999972185163887],
            ],
            c2t_offsets: [
                [0.04900283506080873, -0.9987986362442958, -7.995335021931026e-05],
                [0.998795855248335, 0.04900288731601682, -0.0023572385201296054],
                [0.002358324564219306, 3.565429558863024e-05, 0.9999972185131422],
            ],
        },
        ErfaCase {
            tt_jd1: 2462650.5,
            tt_jd2: 0.0,
            ut1_minus_tt: -69.434,
            x_pole: 5.817764173314431e-07,
            y_pole: 1.696847883883376e-06,
            dx: 9.696273622190722e-10,
            dy: -4.848136811095361e-10,
            length_of_day_excess: 0.0008,
            era: 4.291551409484661,
            gmst: 4.298350817907975,
            c2t: [
                [-0.40852333249815065, -0.9127470882050034, 0.0011999074519139768],
                [0.9127429915744417, -0.4085250940753166, -0.002734747244677841],
                [0.0029863248892311855, -2.2000940663498107e-05, 0.9999955406798645],
            ],
            c2t_offsets: [
                [-0.4085233324976379, -0.9127470882052938, 0.0011999074055188443],
                [0.9127429915714987, -0.4085250940746415, -0.002734748327760944],
                [0.0029863258588585435, -2.2001425477177912e-05, 0.9999955406769583],
            ],
        },
    ];
    /// ERFA GCRS -> ITRS with the EOP of finals2000A.all for MJD 60440.0, at 0h UTC of that
    /// day: TT = 2460440.5 + 0.0008007407407407408.
    const ERFA_TABLE_TT: (f64, f64) = (2460440.5, 0.0008007407407407408);
    const ERFA_TABLE_C2T: [[f64; 3]; 3] = [
        [-0.6694575752328603, -0.7428485596821682, 0.0016038520716177465],
        [0.7428465493097527, -0.6694594955693034, -0.001728574756113249],
        [0.0023577832667146807, 3.4208512168232855e-05, 0.9999972198400578],
    ];
    /// Vallado Example 3-5 epoch: UT1 2448854.5 + 0.5097222222222222, TT 2448854.5 + 0.5104029538194444.
    const VALLADO_TT_JD2: f64 = 0.5104029538194444;
    /// ERFA gmst06 and gmst82 there (deg).
    const VALLADO_GMST06_ERFA_DEG: f64 = 152.57879754007934;
    const VALLADO_GMST82_ERFA_DEG: f64 = 152.57878785165767;
    /// Rows of finals2000A.all (astropy-iers-data 0.2026.12.14) around 2024-05-10, committed
    /// so that the comparison with ERFA through the table does not depend on the installed
    /// release (Bulletin A values of past dates are revised now and then).
    const SAMPLE_2024_LINES: &str = "\
24 5 9 60439.00 I  0.012613 0.000019  0.417407 0.000025  I-0.0216175 0.0000093 -0.0766 0.0069  I     0.296    0.308    -0.088    0.145  0.012646  0.417387 -0.0216091     0.277    -0.038  
24 510 60440.00 I  0.013023 0.000020  0.418688 0.000025  I-0.0213943 0.0000103 -0.3411 0.0071  I     0.285    0.308    -0.070    0.145  0.012979  0.418733 -0.0213867     0.269     0.035  
24 511 60441.00 I  0.013599 0.000007  0.420283 0.000024  I-0.0209972 0.0000108 -0.4198 0.0067  I     0.275    0.322    -0.055    0.027  0.013640  0.420261 -0.0209932     0.260     0.054  
";

    /// Rows of finals2000A.all around the 2016-12-31 leap second, as in the file (187 columns,
    /// with the Bulletin B columns), and prediction rows as some copies have them (trailing
    /// blanks stripped, LOD and dX/dY blank), then the far-future lines that end the table.
    const SAMPLE_LINES: &str = "\
161230 57752.00 I  0.082883 0.000052  0.263539 0.000038  I-0.4069180 0.0000079  0.8286 0.0056  I     0.022    0.119    -0.155    0.024  0.082924  0.263518 -0.4069106    -0.023    -0.038  
161231 57753.00 I  0.081400 0.000052  0.263094 0.000039  I-0.4077601 0.0000078  0.8842 0.0055  I     0.025    0.119    -0.169    0.024  0.081318  0.262990 -0.4077600    -0.021    -0.048  
17 1 1 57754.00 I  0.080504 0.000028  0.263145 0.000028  I 0.5912821 0.0000077  1.0342 0.0050  I     0.012    0.119    -0.168    0.018  0.080450  0.263074  0.5912975    -0.019    -0.057  
17 1 2 57755.00 I  0.080285 0.000029  0.263605 0.000032  I 0.5901752 0.0000063  1.1730 0.0048  I    -0.001    0.040    -0.156    0.033  0.080275  0.263595  0.5902149    -0.027    -0.065  
";
    const SAMPLE_PREDICTIONS: &str = "\
27 125 61430.00 P  0.071956 0.007348  0.388390 0.009472  P-0.1364771 0.0078428                 P     0.422    0.128    -0.050    0.160
27 126 61431.00 P  0.071901 0.007400  0.389621 0.009556  P-0.1380478 0.0079197
27 127 61432.00 P  0.071867 0.007451  0.390854 0.009640  P-0.1395588 0.0079964
271113 61722.00
271114 61723.00
";

    /// Rotation angle (rad) of `a · bᵀ`: atan2 of sin θ (from the skew part, precise for
    /// small angles, where acos of the trace loses everything below ~1e-8 rad) and cos θ.
    fn angle_between(a: &Matrix3, b: &Matrix3) -> f64 {
        let relative = a * b.transpose();
        let skew = relative - relative.transpose();
        let sine = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]).norm() / 2.0;
        sine.atan2((relative.trace() - 1.0) / 2.0)
    }

    /// Largest element of |a − b|.
    fn max_difference(a: &Matrix3, b: &[[f64; 3]; 3]) -> f64 {
        (a - matrix_from_sofa(b)).abs().max()
    }

    fn sample_table() -> EopTable {
        match EopTable::parse(SAMPLE_LINES, "sample") {
            Ok(table) => table,
            Err(error) => panic!("sample lines do not parse: {error}"),
        }
    }

    fn slow_terms_of(case: &ErfaCase, with_offsets: bool) -> EarthSlowTerms {
        let (dx, dy) = if with_offsets {
            (case.dx, case.dy)
        } else {
            (0.0, 0.0)
        };
        let values = EopValues {
            x_pole: case.x_pole,
            y_pole: case.y_pole,
            ut1_minus_utc: 0.0,
            length_of_day_excess: case.length_of_day_excess,
            dx,
            dy,
        };
        iau2006_slow_terms(case.tt_jd1, case.tt_jd2, case.ut1_minus_tt, &values)
    }

    /// The path of the real finals2000A.all from `DYNBODY_FINALS2000A`; a missing variable or
    /// file fails the test (`make test` sets it; a skip would hide the checks).
    fn finals_path() -> std::path::PathBuf {
        let Some(path) = std::env::var_os("DYNBODY_FINALS2000A") else {
            panic!(
                "DYNBODY_FINALS2000A is not set: point it at finals2000A.all of the PyPI package \
                 astropy-iers-data (pip install astropy-iers-data; `make test` sets it)"
            )
        };
        let path = std::path::PathBuf::from(path);
        assert!(
            path.is_file(),
            "DYNBODY_FINALS2000A = {} is not a file (it comes from the PyPI package astropy-iers-data)",
            path.display()
        );
        path
    }

    /// One Bulletin A row of a finals2000A file, read here by its fixed columns (IERS
    /// readme.finals2000A), independently of `EopTable::parse`: MJD, x_p and y_p (arcsec),
    /// UT1 − UTC (s), LOD (ms), dX and dY (mas); `None` for a blank field.
    type FinalsRow = (f64, f64, f64, f64, Option<f64>, Option<f64>, Option<f64>);

    /// The rows of `text` up to the first without polar motion or UT1 − UTC.
    fn independent_finals_rows(text: &str) -> Vec<FinalsRow> {
        let field = |line: &str, first: usize, last: usize| -> Option<f64> {
            let text = line.get(first - 1..last.min(line.len()))?.trim();
            if text.is_empty() {
                None
            } else {
                Some(
                    text.parse()
                        .unwrap_or_else(|_| panic!("bad field {text:?} in {line:?}")),
                )
            }
        };
        let mut rows = Vec::new();
        for line in text.lines().filter(|line| !line.trim().is_empty()) {
            let (Some(mjd), Some(x), Some(y), Some(dut)) = (
                field(line, 8, 15),
                field(line, 19, 27),
                field(line, 38, 46),
                field(line, 59, 68),
            ) else {
                break;
            };
            rows.push((
                mjd,
                x,
                y,
                dut,
                field(line, 80, 86),
                field(line, 98, 106),
                field(line, 117, 125),
            ));
        }
        rows
    }

    /// ERA at J2000.0 UT1 is 2π × 0.7790572732640 (IERS Conventions 2010 eq. 5.15 at
    /// t = 0). Both sides are the same expression in f64 (a few ulp of 4.9 rad ≈ 1e-15), so
    /// 1e-12 only guards against a wrong constant or date handling.
    #[test]
    fn era_at_j2000_is_the_iers_constant() {
        let expected = std::f64::consts::TAU * 0.779_057_273_264_0;
        assert!((earth_rotation_angle(2_451_545.0, 0.0) - expected).abs() < 1e-12);
        assert!((earth_rotation_angle(0.0, 2_451_545.0) - expected).abs() < 1e-12);
        // One UT1 day later the angle has advanced by 2π × 0.00273781191135448 (mod 2π).
        let advanced =
            (expected + std::f64::consts::TAU * 0.002_737_811_911_354_48).rem_euclid(std::f64::consts::TAU);
        assert!((earth_rotation_angle(2_451_545.0, 1.0) - advanced).abs() < 1e-12);
    }

    /// Vallado, Fundamentals of Astrodynamics and Applications, Example 3-5: 1992-08-20
    /// 12:14:00 UT1 → GMST = 152.578787886°. That value is the IAU 1982 GMST (Aoki et al.);
    /// ours is the IAU 2006 GMST (ERA based). ERFA puts the two models 0.0349″ apart on this
    /// date (gmst06 − gmst82 = 9.69e-6°, VALLADO_GMST06_ERFA_DEG − VALLADO_GMST82_ERFA_DEG),
    /// so the published value is checked to 0.05″ = 1.4e-5° (model difference plus margin;
    /// Vallado's 9 decimals and the TT − UT1 used for the TT argument, ≈ 1e-4″ per minute,
    /// are far below). ERFA's gmst82 itself reproduces the published value to 3.4e-8°
    /// (0.12 mas), which confirms the epoch; our IAU 2006 value matches ERFA's gmst06 to
    /// 1e-12 rad (same formula in f64).
    #[test]
    fn gmst_matches_vallado_example_3_5() {
        let (ut1_jd1, ut1_jd2) = (2_448_854.5, 12.0 / 24.0 + 14.0 / 1440.0);
        let gmst = gmst_2006(ut1_jd1, ut1_jd2, ut1_jd1, VALLADO_TT_JD2).to_degrees();
        let published_iau_1982 = 152.578_787_886;
        let model_difference = 0.05 / 3600.0;
        assert!(
            (gmst - published_iau_1982).abs() < model_difference,
            "GMST {gmst}° vs published {published_iau_1982}°"
        );
        assert!((VALLADO_GMST82_ERFA_DEG - published_iau_1982).abs() < 1e-7);
        assert!((gmst - VALLADO_GMST06_ERFA_DEG).to_radians().abs() < 1e-12);
    }

    /// ERA and GMST against ERFA (`era00`, `gmst06`) at seven epochs 1980–2030, to 1e-12 rad:
    /// the same formulas in f64; the rounding of ERA is ≈ 30 cycles × 1e-16 ≈ 2e-14 rad.
    #[test]
    fn era_and_gmst_match_erfa() {
        for case in &ERFA_CASES {
            let ut1_jd2 = case.tt_jd2 + case.ut1_minus_tt / SECONDS_PER_DAY;
            let era = earth_rotation_angle(case.tt_jd1, ut1_jd2);
            assert!(
                (era - case.era).abs() < 1e-12,
                "ERA at {}: {era} vs {}",
                case.tt_jd1,
                case.era
            );
            let gmst = gmst_2006(case.tt_jd1, ut1_jd2, case.tt_jd1, case.tt_jd2);
            assert!((gmst - case.gmst).abs() < 1e-12, "GMST at {}", case.tt_jd1);
            assert!((0.0..std::f64::consts::TAU).contains(&era));
        }
    }

    /// The full ICRF → ITRF matrix against ERFA (C, independent of the `sofars` port) at seven
    /// epochs 1980–2030: `c2t06a` without dX, dY and the SOFA cookbook composition with them.
    /// Tolerance 1e-12 per element: both evaluate the same series in f64, whose rounding
    /// (≈ 1e-15 in the nutation sums, ≈ 2e-14 rad in ERA) is far below; a wrong term, sign or
    /// argument would show at the 1e-10 level or above (1 µas = 4.8e-12 rad; the smallest
    /// dX here is 0.012 mas = 6e-11 rad).
    #[test]
    fn full_matrix_matches_erfa() {
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
        for case in &ERFA_CASES {
            for with_offsets in [false, true] {
                let slow = slow_terms_of(case, with_offsets);
                let (transform, _) = orientation.transform(&slow, case.tt_jd1, case.tt_jd2);
                let expected = if with_offsets {
                    &case.c2t_offsets
                } else {
                    &case.c2t
                };
                let difference = max_difference(&transform, expected);
                assert!(
                    difference < 1e-12,
                    "TT {} + {} (offsets {with_offsets}): max difference {difference:e}",
                    case.tt_jd1,
                    case.tt_jd2
                );
            }
            // The offsets matter at their own size (a check that they are applied at all).
            let with = orientation
                .transform(&slow_terms_of(case, true), case.tt_jd1, case.tt_jd2)
                .0;
            let without = orientation
                .transform(&slow_terms_of(case, false), case.tt_jd1, case.tt_jd2)
                .0;
            let offset = case.dx.hypot(case.dy);
            assert!((angle_between(&with, &without) - offset).abs() < 0.01 * offset + 1e-13);
        }
    }

    /// The angular velocity: with the slow terms held, T(t) turns exactly about W·z at the
    /// ERA rate, so the centred difference (h = 1 s: truncation ω³h²/6 ≈ 7e-14 rad/s,
    /// rounding ≈ 2e-14 rad / 2 s) matches ω up to the LOD factor ω_E·|LOD|/86400 (the ERA
    /// of `transform` advances at the nominal rate; ≈ 2.4e-12 rad/s for LOD = 2.8 ms).
    /// With the slow terms recomputed at each time, the difference is the neglected
    /// precession–nutation rate, < 1.5e-11 rad/s (module documentation), plus that LOD term.
    #[test]
    fn angular_velocity_matches_finite_differences() {
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
        let step = 1.0;
        let step_days = step / SECONDS_PER_DAY;
        for case in &ERFA_CASES {
            let slow = slow_terms_of(case, true);
            let (transform, angular_velocity) = orientation.transform(&slow, case.tt_jd1, case.tt_jd2);
            let lod_term = EARTH_ROTATION_RATE * case.length_of_day_excess.abs() / SECONDS_PER_DAY;
            // Held slow terms.
            let later = orientation
                .transform(&slow, case.tt_jd1, case.tt_jd2 + step_days)
                .0;
            let earlier = orientation
                .transform(&slow, case.tt_jd1, case.tt_jd2 - step_days)
                .0;
            let skew = -(later - earlier) / (2.0 * step) * transform.transpose();
            let measured = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
            let error = (measured - angular_velocity).norm();
            assert!(
                error < lod_term + 1e-13,
                "held slow terms at {}: {error:e}",
                case.tt_jd1
            );
            // Recomputed slow terms (same EOP values at the three epochs).
            let full = |jd2: f64| {
                let slow = iau2006_slow_terms(
                    case.tt_jd1,
                    jd2,
                    case.ut1_minus_tt,
                    &EopValues {
                        x_pole: case.x_pole,
                        y_pole: case.y_pole,
                        ut1_minus_utc: 0.0,
                        length_of_day_excess: case.length_of_day_excess,
                        dx: case.dx,
                        dy: case.dy,
                    },
                );
                orientation.transform(&slow, case.tt_jd1, jd2).0
            };
            let skew = -(full(case.tt_jd2 + step_days) - full(case.tt_jd2 - step_days)) / (2.0 * step)
                * transform.transpose();
            let measured = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
            let error = (measured - angular_velocity).norm();
            assert!(
                error < lod_term + 1.5e-11,
                "recomputed slow terms at {}: {error:e}",
                case.tt_jd1
            );
            assert!((angular_velocity.norm() - EARTH_ROTATION_RATE).abs() <= lod_term * 1.0001);
        }
    }

    /// Slow terms computed at t0 and used at t0 + 60 s vs. recomputed at t0 + 60 s: the CIP
    /// moves < 100″/yr = 1.5e-11 rad/s on the sky (20″/yr precession plus nutation rates), so
    /// the angle stays below 60 s × 1.5e-11 rad/s = 9e-10 rad (without EOP UT1 − TT is
    /// constant, so there is no UT1 drift term).
    #[test]
    fn slow_terms_held_for_a_minute() {
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
        let minute = 60.0 / SECONDS_PER_DAY;
        for case in &ERFA_CASES {
            let Ok(held) = orientation.slow_terms(case.tt_jd1, case.tt_jd2) else {
                panic!("slow terms at {}", case.tt_jd1)
            };
            let Ok(fresh) = orientation.slow_terms(case.tt_jd1, case.tt_jd2 + minute) else {
                panic!("slow terms at {} + 60 s", case.tt_jd1)
            };
            let approximate = orientation.transform(&held, case.tt_jd1, case.tt_jd2 + minute).0;
            let exact = orientation.transform(&fresh, case.tt_jd1, case.tt_jd2 + minute).0;
            let angle = angle_between(&approximate, &exact);
            assert!(angle < 9e-10, "at {}: {angle:e} rad", case.tt_jd1);
        }
    }

    /// Without EOP: UT1 = UTC (UT1 − TT = −(32.184 s + TAI − UTC)), no polar motion, nominal
    /// rate. 2017-01-01 00:30 TT follows the 37th second of TAI − UTC by 30 min.
    #[test]
    fn without_eop_ut1_is_utc() {
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, None);
        let Ok(slow) = orientation.slow_terms(2_457_754.5, 0.020_833_333_333_333_3) else {
            panic!("slow terms")
        };
        assert!((slow.ut1_minus_tt - (-69.184)).abs() < 1e-9);
        // Only the TIO locator s' = −47 µas × 0.17 century ≈ −3.9e-11 rad remains in W.
        let tio_locator = sofars::pnp::sp00(2_457_754.5, 0.020_833_333_333_333_3);
        assert!((tio_locator + 47e-6 * RADIANS_PER_ARCSECOND * 0.17).abs() < 1e-12);
        let expected = Matrix3::new(1.0, tio_locator, 0.0, -tio_locator, 1.0, 0.0, 0.0, 0.0, 1.0);
        assert!((slow.polar_motion - expected).abs().max() < 1e-20);
        assert_eq!(slow.rotation_rate, EARTH_ROTATION_RATE);
        // 1980-03-15: TAI − UTC = 19 s.
        let Ok(slow) = orientation.slow_terms(2_444_313.5, 0.25) else {
            panic!("slow terms 1980")
        };
        assert!((slow.ut1_minus_tt - (-51.184)).abs() < 1e-9);
        assert!(matches!(
            orientation.slow_terms(f64::NAN, 0.0),
            Err(Error::NonFinite { .. })
        ));
        assert_eq!(orientation.model(), EarthRotationModel::Iau2006);
        assert!(orientation.eop().is_none());
    }

    /// RotationAngleOnly is R3(ERA) alone; its pole is the ICRF pole, off the CIP by
    /// √(X² + Y²). At 2020-01-01 (T = 0.2 century) X ≈ 2004.19″ T − 0.43″ T² ≈ 400.8″ and
    /// Y ≈ −22.4″ T² ≈ −0.9″, plus nutation (|ΔX| ≤ 17.2″ sin ε ≈ 6.9″, |ΔY| ≤ 9.2″) and the
    /// frame bias (0.02″): the angle between the two models lies in 400.8″ ± 12″.
    #[test]
    fn rotation_angle_only_misses_the_precession() {
        let simple = EarthOrientation::new(EarthRotationModel::RotationAngleOnly, None);
        let full = EarthOrientation::new(EarthRotationModel::Iau2006, None);
        let (tt_jd1, tt_jd2) = (2_458_849.5, 0.0);
        let (Ok(simple_slow), Ok(full_slow)) =
            (simple.slow_terms(tt_jd1, tt_jd2), full.slow_terms(tt_jd1, tt_jd2))
        else {
            panic!("slow terms")
        };
        let (simple_transform, simple_rate) = simple.transform(&simple_slow, tt_jd1, tt_jd2);
        let (full_transform, _) = full.transform(&full_slow, tt_jd1, tt_jd2);
        let angle_arcsec = angle_between(&simple_transform, &full_transform) / RADIANS_PER_ARCSECOND;
        assert!((angle_arcsec - 400.8).abs() < 12.0, "{angle_arcsec}″");
        // It is exactly a z rotation by ERA, with ω along z.
        let era = earth_rotation_angle(tt_jd1, tt_jd2 + simple_slow.ut1_minus_tt / SECONDS_PER_DAY);
        assert!((simple_transform[(0, 0)] - era.cos()).abs() < 1e-15);
        assert!((simple_transform[(0, 1)] - era.sin()).abs() < 1e-15);
        assert_eq!(simple_transform[(2, 2)], 1.0);
        assert_eq!(simple_rate, Vector3::new(0.0, 0.0, EARTH_ROTATION_RATE));
    }

    /// ERFA's TAI − UTC on both sides of the 2016-12-31 leap second (36 s, then 37 s from
    /// 2017-01-01 0h UTC).
    #[test]
    fn leap_seconds_from_erfa_table() {
        assert_eq!(tai_minus_utc_at_mjd_utc(57_753.0), 36.0);
        assert_eq!(tai_minus_utc_at_mjd_utc(57_753.999_99), 36.0);
        assert_eq!(tai_minus_utc_at_mjd_utc(57_754.0), 37.0);
        assert_eq!(tai_minus_utc_at_mjd_tt(57_754.0 + 70.0 / SECONDS_PER_DAY), 37.0);
        assert_eq!(tai_minus_utc_at_mjd_tt(57_754.0), 36.0);
    }

    /// Hard-coded lines copied from finals2000A.all: values, units, interpolation midway
    /// between two days, and the leap second. Row values are compared to 1e-15 relative
    /// (one decimal conversion and one unit factor); midway values are means of two rows.
    #[test]
    fn parses_sample_lines() {
        let table = sample_table();
        assert_eq!(table.len(), 4);
        assert!(!table.is_empty());
        assert_eq!(table.name(), "sample");
        assert_eq!(table.span_mjd(), (57_752.0, 57_755.0));
        let Ok(row) = table.at_mjd_utc(57_754.0) else {
            panic!("row 57754")
        };
        assert!((row.x_pole - 0.080_504 * RADIANS_PER_ARCSECOND).abs() < 1e-15 * row.x_pole.abs());
        assert!((row.y_pole - 0.263_145 * RADIANS_PER_ARCSECOND).abs() < 1e-15 * row.y_pole.abs());
        assert!((row.ut1_minus_utc - 0.591_282_1).abs() < 1e-14);
        assert!((row.length_of_day_excess - 1.0342e-3).abs() < 1e-18);
        assert!((row.dx - 0.012 * RADIANS_PER_MILLIARCSECOND).abs() < 1e-24);
        assert!((row.dy - (-0.168) * RADIANS_PER_MILLIARCSECOND).abs() < 1e-23);
        // Midway between 2017-01-01 and 2017-01-02 (no leap second): the means.
        let Ok(midway) = table.at_mjd_utc(57_754.5) else {
            panic!("57754.5")
        };
        assert!((midway.ut1_minus_utc - (0.591_282_1 + 0.590_175_2) / 2.0).abs() < 1e-14);
        assert!((midway.x_pole - (0.080_504 + 0.080_285) / 2.0 * RADIANS_PER_ARCSECOND).abs() < 1e-20);
        assert!((midway.length_of_day_excess - (1.0342e-3 + 1.1730e-3) / 2.0).abs() < 1e-18);
        // Across the leap second, UT1 − UTC is interpolated through UT1 − TAI: at noon of
        // 2016-12-31 it is the mean of −0.4077601 and 0.5912821 − 1, not of −0.4077601 and
        // 0.5912821 (+0.09 s, the spurious value a naive interpolation gives).
        let Ok(leap_day) = table.at_mjd_utc(57_753.5) else {
            panic!("57753.5")
        };
        let expected = (-0.407_760_1 + (0.591_282_1 - 1.0)) / 2.0;
        assert!(
            (leap_day.ut1_minus_utc - expected).abs() < 1e-12,
            "{}",
            leap_day.ut1_minus_utc
        );
        // Just before and at 0h UTC of 2017-01-01: continuous up to the leap second itself.
        let Ok(before) = table.at_mjd_utc(57_754.0 - 1e-6) else {
            panic!("before")
        };
        assert!((before.ut1_minus_utc - (0.591_282_1 - 1.0)).abs() < 1e-5);
        // Predictions: trailing blanks stripped, blank LOD / dX / dY, far-future lines end it.
        let Ok(predictions) = EopTable::parse(SAMPLE_PREDICTIONS, "predictions") else {
            panic!("prediction lines")
        };
        assert_eq!(predictions.span_mjd(), (61_430.0, 61_432.0));
        let Ok(one_sided) = predictions.at_mjd_utc(61_430.5) else {
            panic!("61430.5")
        };
        assert!((one_sided.dx - 0.422 * RADIANS_PER_MILLIARCSECOND).abs() < 1e-24);
        assert_eq!(one_sided.length_of_day_excess, 0.0);
        let Ok(blank) = predictions.at_mjd_utc(61_431.5) else {
            panic!("61431.5")
        };
        assert_eq!((blank.dx, blank.dy, blank.length_of_day_excess), (0.0, 0.0, 0.0));
    }

    /// Corrupt input, missing files and dates outside the span are errors naming the file,
    /// the date and the span.
    #[test]
    fn errors() {
        let missing = EopTable::load(Path::new("/nonexistent/finals2000A.all"));
        assert!(
            matches!(&missing, Err(Error::DataFile { path, reason })
                if path.contains("nonexistent") && reason.contains("not found")),
            "{missing:?}"
        );
        for garbage in ["hello world\n", "", "\n\n", "<html><body>Not found</body></html>"] {
            assert!(
                matches!(EopTable::parse(garbage, "junk"), Err(Error::DataFile { .. })),
                "{garbage:?}"
            );
        }
        // Malformed number in the pole column.
        let malformed = SAMPLE_LINES.replacen("0.082883", "0.08x883", 1);
        let error = EopTable::parse(&malformed, "bad");
        assert!(
            matches!(&error, Err(Error::DataFile { reason, .. }) if reason.contains("line 1")),
            "{error:?}"
        );
        // MJDs out of order.
        let mut lines: Vec<&str> = SAMPLE_LINES.lines().collect();
        lines.swap(1, 2);
        assert!(matches!(
            EopTable::parse(&lines.join("\n"), "order"),
            Err(Error::DataFile { reason, .. }) if reason.contains("increase")
        ));
        // A UT1 − UTC without the 1 s step at the leap second (the leap-second table has one there).
        let no_leap = SAMPLE_LINES.replacen("I 0.5912821", "I-0.4087000", 1);
        assert!(matches!(
            EopTable::parse(&no_leap, "leap"),
            Err(Error::DataFile { reason, .. }) if reason.contains("leap second")
        ));
        // Outside the span.
        let table = sample_table();
        let outside = table.at_mjd_utc(57_760.0);
        assert!(
            matches!(&outside, Err(Error::Ephemeris { what, reason })
                if what.contains("sample") && what.contains("57760")
                    && reason.contains("57752") && reason.contains("57755")),
            "{outside:?}"
        );
        assert!(matches!(table.at_mjd_utc(f64::NAN), Err(Error::NonFinite { .. })));
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, Some(table));
        assert!(matches!(
            orientation.slow_terms(2_451_545.0, 0.0),
            Err(Error::Ephemeris { .. })
        ));
        // Inside: 2016-12-31 12:00 UTC.
        assert!(orientation
            .slow_terms(2_457_753.5, 0.5 + 69.184 / SECONDS_PER_DAY)
            .is_ok());
    }

    /// The real finals2000A.all (path in `DYNBODY_FINALS2000A`), whatever its release: the
    /// span and every 50th row (and the last) against the file's own columns read
    /// independently here, and UT1 − UTC across the 2016-12-31 leap second interpolated in
    /// UT1 − TAI (from those columns and the leap second). Nothing here depends on the span
    /// or the values of one release.
    #[test]
    fn reads_the_real_finals2000a_file() {
        let path = finals_path();
        let table = match EopTable::load(&path) {
            Ok(table) => table,
            Err(error) => panic!("{error}"),
        };
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(error) => panic!("{}: {error}", path.display()),
        };
        let rows = independent_finals_rows(&text);
        assert!(rows.len() > 18_000, "{} rows in {}", rows.len(), path.display());
        let (first, last) = (rows[0].0, rows[rows.len() - 1].0);
        assert_eq!(table.span_mjd(), (first, last));
        let checked = rows.iter().step_by(50).chain(rows.last());
        for &(mjd, x, y, ut1_minus_utc, lod, dx, dy) in checked {
            let Ok(values) = table.at_mjd_utc(mjd) else {
                panic!("row {mjd}")
            };
            // The reader and this parse turn the same decimal text into the same doubles,
            // then scale by the same constants: only the scaling's rounding remains.
            assert!(
                (values.x_pole - x * RADIANS_PER_ARCSECOND).abs() < 1e-20,
                "x_p at {mjd}"
            );
            assert!(
                (values.y_pole - y * RADIANS_PER_ARCSECOND).abs() < 1e-20,
                "y_p at {mjd}"
            );
            // UT1 − UTC goes through UT1 − TAI and back (two additions of ≤ 37 s: 1e-14 s).
            assert!(
                (values.ut1_minus_utc - ut1_minus_utc).abs() < 1e-13,
                "UT1-UTC at {mjd}"
            );
            let lod = lod.unwrap_or(0.0) * 1e-3;
            assert!((values.length_of_day_excess - lod).abs() < 1e-18, "LOD {mjd}");
            let dx = dx.unwrap_or(0.0) * RADIANS_PER_MILLIARCSECOND;
            let dy = dy.unwrap_or(0.0) * RADIANS_PER_MILLIARCSECOND;
            assert!((values.dx - dx).abs() < 1e-24, "dX {mjd}");
            assert!((values.dy - dy).abs() < 1e-24, "dY {mjd}");
        }
        // 2016-12-31 12:00 UTC: UT1 − TAI is interpolated linearly between the two days, with
        // TAI − UTC = 36 s on 2016-12-31 and 37 s from 2017-01-01.
        let dut = |mjd: f64| match rows.iter().find(|row| row.0 == mjd) {
            Some(row) => row.3,
            None => panic!("no row for MJD {mjd}"),
        };
        let expected = 0.5 * ((dut(57_753.0) - 36.0) + (dut(57_754.0) - 37.0)) + 36.0;
        let Ok(leap_day) = table.at_mjd_utc(57_753.5) else {
            panic!("57753.5")
        };
        assert!((leap_day.ut1_minus_utc - expected).abs() < 1e-12);
    }

    /// The full matrix through a table (the committed rows around 2024-05-10) against ERFA at
    /// 0h UTC of 2024-05-10, where the interpolated EOP are that row's values, to 1e-12 as in
    /// `full_matrix_matches_erfa`; and the slow terms held over a minute.
    #[test]
    fn matrix_through_the_table_matches_erfa() {
        let table = match EopTable::parse(SAMPLE_2024_LINES, "sample 2024") {
            Ok(table) => table,
            Err(error) => panic!("{error}"),
        };
        let orientation = EarthOrientation::new(EarthRotationModel::Iau2006, Some(table));
        let (tt_jd1, tt_jd2) = ERFA_TABLE_TT;
        let Ok(slow) = orientation.slow_terms(tt_jd1, tt_jd2) else {
            panic!("slow terms")
        };
        let (transform, _) = orientation.transform(&slow, tt_jd1, tt_jd2);
        let difference = max_difference(&transform, &ERFA_TABLE_C2T);
        assert!(difference < 1e-12, "through the table: {difference:e}");
        // Held slow terms over a minute with the real UT1 drift: 9e-10 rad (precession–
        // nutation) + 60 s × ω_E × |LOD|/86400 (< 1e-10 rad for |LOD| < 2 ms).
        let minute = 60.0 / SECONDS_PER_DAY;
        let Ok(fresh) = orientation.slow_terms(tt_jd1, tt_jd2 + minute) else {
            panic!("fresh")
        };
        let held = orientation.transform(&slow, tt_jd1, tt_jd2 + minute).0;
        let exact = orientation.transform(&fresh, tt_jd1, tt_jd2 + minute).0;
        assert!(angle_between(&held, &exact) < 1e-9);
    }
}
