//! The rotation models of the Earth: IAU 2006/2000A precession–nutation (the CIP and CIO
//! locator, with the IERS celestial-pole offsets), polar motion and the TIO locator, the
//! Earth rotation angle and GMST, and [`EarthOrientation`], which assembles them into the
//! ICRF → ITRF rotation and its angular velocity ([`EarthRotationModel`] chooses the full
//! model or the rotation angle alone).

use serde::{Deserialize, Serialize};

use super::{tai_minus_utc_at_mjd_tt, SECONDS_PER_DAY};
use crate::error::{Error, Result};
use crate::math::{Matrix3, Vector3};
use crate::time::{EopTable, EopValues};

/// Julian date of MJD 0.
const MJD_ZERO_JULIAN_DATE: f64 = 2_400_000.5;
/// TT − TAI, seconds (exact by definition).
const TT_MINUS_TAI: f64 = 32.184;

/// Nominal rate of the Earth rotation angle, rad per second of UT1:
/// 2π × 1.00273781191135448 / 86400 (IERS Conventions 2010 eq. 5.15).
pub const EARTH_ROTATION_RATE: f64 = 7.292_115_146_706_979e-5;

/// Which Earth-rotation model [`EarthOrientation`] evaluates (see the [`earth_orientation`](super)
/// module documentation for their accuracy).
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
mod tests;
