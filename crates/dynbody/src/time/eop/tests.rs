//! Unit tests of the EOP table: sample lines copied from finals2000A.all (values, units,
//! interpolation, the leap second, predictions), corrupt input, and the real file.

use super::*;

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

pub(crate) fn sample_table() -> EopTable {
    match EopTable::parse(SAMPLE_LINES, "sample") {
        Ok(table) => table,
        Err(error) => panic!("sample lines do not parse: {error}"),
    }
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
