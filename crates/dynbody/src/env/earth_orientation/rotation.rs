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
    /// The equinox-based IAU 1976 precession (Lieske et al. 1977) and IAU 1980 nutation
    /// (Wahr 1981) with Greenwich apparent sidereal time (GMST 1982 at UT1 plus the
    /// equation of the equinoxes, IAU 1994) and polar motion: JEOD's default RNP
    /// (`v_ITRF = W · R3(GAST) · N · P · v_J2000`, as `sofars::pnp::pnm80`,
    /// `sofars::erst::gst94` and `sofars::pnp::pom00` with `s' = 0`). The celestial pole
    /// offsets of the table, given relative to IAU 2000A as dX, dY, enter as nutation
    /// corrections `dψ = dX / sin ε_A`, `dε = dY` (IERS Conventions 2010 §5.5.4, first
    /// order in the offsets).
    Iau1976,
}

crate::error::named_choices!(EarthRotationModel, "Earth rotation model", {
    Iau2006 => "iau2006",
    Iau1976 => "iau76_80",
    RotationAngleOnly => "rotation_angle_only",
});

/// The equation of the equinoxes of the IAU 1976/1980 model (GAST − GMST).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum EquationOfEquinoxes {
    /// IAU 1994 (`sofars::erst::eqeq94`): `Δψ cos ε_A` with the mean obliquity, plus the
    /// complementary terms `0.00264″ sin Ω + 0.000063″ sin 2Ω` (IERS Conventions 1996).
    #[default]
    Iau1994,
    /// The classical form JEOD evaluates: `Δψ cos ε` with the true obliquity
    /// `ε = ε_A + Δε`, without the complementary terms (they reach 1.3e-8 rad, 8 cm at the
    /// ISS's radius).
    Iau1982,
}

crate::error::named_choices!(EquationOfEquinoxes, "equation of the equinoxes", {
    Iau1994 => "iau1994",
    Iau1982 => "iau1982",
});

/// Which parts of the EOP table the Earth's orientation uses (both by default; without a
/// table neither has an effect).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct EopUse {
    /// Polar motion `x_p, y_p` (the matrix `W`); off: `W = I`.
    pub polar_motion: bool,
    /// The celestial pole offsets `dX, dY`; off: the model's pole.
    pub pole_offsets: bool,
}

impl Default for EopUse {
    fn default() -> Self {
        EopUse {
            polar_motion: true,
            pole_offsets: true,
        }
    }
}

/// The Earth's orientation model: the rotation model and, optionally, the IERS EOP table.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EarthOrientation {
    /// The rotation model.
    model: EarthRotationModel,
    /// Daily Earth-orientation parameters; `None`: UT1 = UTC, no polar motion, no dX/dY.
    eop: Option<EopTable>,
    /// Which parts of the table are used.
    #[serde(default)]
    eop_use: EopUse,
    /// The IAU 1976/1980 model's equation of the equinoxes.
    #[serde(default)]
    equinoxes: EquationOfEquinoxes,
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
    /// [`EARTH_ROTATION_RATE`] × (1 − LOD/86400) (IAU 1976/1980: the rate of GMST 1982 at
    /// this epoch instead of the ERA rate).
    pub rotation_rate: f64,
    /// IAU 1976/1980 only: the equation of the equinoxes (IAU 1994, with the table's `dψ`
    /// when pole offsets are used), rad, added to GMST 1982; 0 for the CIO-based models.
    pub equation_of_equinoxes: f64,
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
        equation_of_equinoxes: 0.0,
    }
}

/// Coefficients of GMST 1982 (Aoki et al. 1982; `sofars::erst::gmst82`) in seconds of time
/// per Julian century of UT1 from J2000: `B·T + C·T² + D·T³`.
const GMST82_B: f64 = 8_640_184.812_866;
const GMST82_C: f64 = 0.093_104;
const GMST82_D: f64 = -6.2e-6;
/// Seconds per Julian century.
const SECONDS_PER_CENTURY: f64 = 36_525.0 * SECONDS_PER_DAY;

/// The IAU 1976/1980 slow terms at TT (two-part Julian date): `N · P` (`sofars::pnp::pnm80`
/// form, with the nutation corrected by the pole offsets), polar motion `W` (`s' = 0`), the
/// equation of the equinoxes (IAU 1994: `Δψ cos ε_A` plus the complementary terms of
/// `sofars::erst::eqeq94`, with `Δψ` corrected likewise; or the classical `Δψ cos ε`, see
/// [`EquationOfEquinoxes`]), and the rate of GMST 1982.
fn iau1976_slow_terms(
    tt_jd1: f64,
    tt_jd2: f64,
    ut1_minus_tt: f64,
    eop: &EopValues,
    equinoxes: EquationOfEquinoxes,
) -> EarthSlowTerms {
    let precession = sofars::pnp::pmat76(tt_jd1, tt_jd2);
    let (dpsi, deps) = sofars::pnp::nut80(tt_jd1, tt_jd2);
    let mean_obliquity = sofars::pnp::obl80(tt_jd1, tt_jd2);
    let (dpsi_offset, deps_offset) = (eop.dx / mean_obliquity.sin(), eop.dy);
    let nutation = sofars::pnp::numat(mean_obliquity, dpsi + dpsi_offset, deps + deps_offset);
    let equation_of_equinoxes = match equinoxes {
        EquationOfEquinoxes::Iau1994 => {
            sofars::erst::eqeq94(tt_jd1, tt_jd2) + dpsi_offset * mean_obliquity.cos()
        }
        EquationOfEquinoxes::Iau1982 => (dpsi + dpsi_offset) * (mean_obliquity + deps + deps_offset).cos(),
    };
    let polar_motion = sofars::pnp::pom00(eop.x_pole, eop.y_pole, 0.0);
    // d GMST82 / d UT1 (rad/s) at this epoch: 2π/86400 · (1 + (B + 2CT + 3DT²)/(s per century)).
    let t = ((tt_jd1 - 2_451_545.0) + tt_jd2 + ut1_minus_tt / SECONDS_PER_DAY) / 36_525.0;
    let gmst_rate = std::f64::consts::TAU / SECONDS_PER_DAY
        * (1.0 + (GMST82_B + t * (2.0 * GMST82_C + 3.0 * GMST82_D * t)) / SECONDS_PER_CENTURY);
    EarthSlowTerms {
        celestial_to_intermediate: matrix_from_sofa(&nutation) * matrix_from_sofa(&precession),
        polar_motion: matrix_from_sofa(&polar_motion),
        ut1_minus_tt,
        rotation_rate: gmst_rate * (1.0 - eop.length_of_day_excess / SECONDS_PER_DAY),
        equation_of_equinoxes,
    }
}

/// Rotation rate (rad/s of TT) for an excess length of day (s).
fn rotation_rate(length_of_day_excess: f64) -> f64 {
    EARTH_ROTATION_RATE * (1.0 - length_of_day_excess / SECONDS_PER_DAY)
}

impl EarthOrientation {
    /// A model; `eop: None` takes UT1 = UTC and no polar motion or pole offsets.
    pub fn new(model: EarthRotationModel, eop: Option<EopTable>) -> Self {
        Self::with_eop_use(model, eop, EopUse::default())
    }

    /// A model that uses only the parts of the table `eop_use` names.
    pub fn with_eop_use(model: EarthRotationModel, eop: Option<EopTable>, eop_use: EopUse) -> Self {
        EarthOrientation {
            model,
            eop,
            eop_use,
            equinoxes: EquationOfEquinoxes::default(),
        }
    }

    /// The same model with the IAU 1976/1980 equation of the equinoxes `equinoxes` (no
    /// effect on the other models).
    pub fn with_equation_of_equinoxes(mut self, equinoxes: EquationOfEquinoxes) -> Self {
        self.equinoxes = equinoxes;
        self
    }

    /// The IAU 1976/1980 model's equation of the equinoxes.
    pub fn equation_of_equinoxes(&self) -> EquationOfEquinoxes {
        self.equinoxes
    }

    /// Which parts of the EOP table are used.
    pub fn eop_use(&self) -> EopUse {
        self.eop_use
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
        let (mut values, ut1_minus_tt) = match &self.eop {
            Some(table) => {
                let mjd_utc = mjd_tt - (TT_MINUS_TAI + tai_minus_utc) / SECONDS_PER_DAY;
                let (values, ut1_minus_tai) = table.interpolate(mjd_utc)?;
                (values, ut1_minus_tai - TT_MINUS_TAI)
            }
            None => (EopValues::ZERO, -(TT_MINUS_TAI + tai_minus_utc)),
        };
        if !self.eop_use.polar_motion {
            (values.x_pole, values.y_pole) = (0.0, 0.0);
        }
        if !self.eop_use.pole_offsets {
            (values.dx, values.dy) = (0.0, 0.0);
        }
        Ok(match self.model {
            EarthRotationModel::Iau2006 => iau2006_slow_terms(tt_jd1, tt_jd2, ut1_minus_tt, &values),
            EarthRotationModel::Iau1976 => {
                iau1976_slow_terms(tt_jd1, tt_jd2, ut1_minus_tt, &values, self.equinoxes)
            }
            EarthRotationModel::RotationAngleOnly => EarthSlowTerms {
                celestial_to_intermediate: Matrix3::identity(),
                polar_motion: Matrix3::identity(),
                ut1_minus_tt,
                rotation_rate: rotation_rate(values.length_of_day_excess),
                equation_of_equinoxes: 0.0,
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
        let ut1_jd2 = tt_jd2 + slow.ut1_minus_tt / SECONDS_PER_DAY;
        let angle = match self.model {
            // GAST = GMST 1982 (UT1) + the equation of the equinoxes.
            EarthRotationModel::Iau1976 => sofars::erst::gmst82(tt_jd1, ut1_jd2) + slow.equation_of_equinoxes,
            _ => earth_rotation_angle(tt_jd1, ut1_jd2),
        };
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
