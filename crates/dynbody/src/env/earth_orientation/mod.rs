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
//!
//! # Source files
//!
//! - `eop`: the IERS table reader ([`EopTable`]): finals2000A parsing, the checks of each
//!   line, and the interpolation of the daily values.
//! - `rotation`: the rotation models ([`EarthRotationModel`], [`EarthOrientation`]): the
//!   precession–nutation and polar-motion matrices, the Earth rotation angle and GMST, and the
//!   assembled ICRF → ITRF rotation with its angular velocity.

mod rotation;

pub use crate::time::{EopTable, EopValues};
pub use rotation::{
    earth_rotation_angle, gmst_2006, EarthOrientation, EarthRotationModel, EarthSlowTerms, EopUse,
    EquationOfEquinoxes, EARTH_ROTATION_RATE,
};

/// Seconds per day.
const SECONDS_PER_DAY: f64 = 86_400.0;

/// TAI − UTC (s) at a UTC instant given as MJD: ERFA's table (`sofars::ts::dat`, through
/// [`crate::time::scales`]); 0 before 1960, when UTC did not exist.
#[cfg(test)]
fn tai_minus_utc_at_mjd_utc(mjd_utc: f64) -> f64 {
    crate::time::scales::tai_minus_utc_at_mjd_utc(mjd_utc)
}

/// TAI − UTC (s) at a TT instant given as MJD: the value in force at that instant's UTC.
fn tai_minus_utc_at_mjd_tt(mjd_tt: f64) -> f64 {
    crate::time::scales::tai_minus_utc_at_mjd_tt(mjd_tt)
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
