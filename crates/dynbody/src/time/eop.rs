//! The IERS Earth-orientation table: [`EopTable`] reads IERS `finals2000A.all` / `.data` /
//! `.daily` (Bulletin A columns, format of `ReadMe.finals2000A`), checks every line, and
//! interpolates the daily values linearly in MJD (UTC). UT1 − UTC jumps by 1 s at leap
//! seconds, so UT1 − TAI (continuous) is interpolated and TAI − UTC (ERFA's leap-second
//! table) added back at the query instant.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::scales::tai_minus_utc_at_mjd_utc;

/// Radians per arcsecond.
const RADIANS_PER_ARCSECOND: f64 = std::f64::consts::PI / (180.0 * 3600.0);
/// Radians per milliarcsecond.
const RADIANS_PER_MILLIARCSECOND: f64 = RADIANS_PER_ARCSECOND / 1000.0;
use crate::data_file;
use crate::data_file::number as shown;
use crate::error::{Error, Result};

/// Largest change of UT1 − TAI accepted between consecutive rows, seconds, plus
/// [`MAX_UT1_DRIFT_PER_DAY`] per day between them. Natural changes are a few ms a day; a leap
/// second missing from (or added to) ERFA's table shows up as a 1 s step.
const MAX_UT1_STEP: f64 = 0.5;
/// Allowed natural drift of UT1 − TAI per day between rows, seconds (|LOD excess| < 5 ms).
const MAX_UT1_DRIFT_PER_DAY: f64 = 0.01;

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
    pub(crate) const ZERO: EopValues = EopValues {
        x_pole: 0.0,
        y_pole: 0.0,
        ut1_minus_utc: 0.0,
        length_of_day_excess: 0.0,
        dx: 0.0,
        dy: 0.0,
    };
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
        let bytes = data_file::read(path)?;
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
    pub(crate) fn interpolate(&self, mjd_utc: f64) -> Result<(EopValues, f64)> {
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

#[cfg(test)]
pub(crate) mod tests;
