//! Keplerian orbital elements, both directions: the full derived set of JEOD's
//! `OrbitalElements` from a Cartesian state, the state from elements, Kepler's equation and
//! the anomaly conversions, and JEOD's numbered element sets.
//!
//! Units are SI throughout: lengths in m, speeds in m/s, angles in rad, times in s, the
//! gravitational parameter μ in m³/s². The Cartesian state is the position and velocity of the
//! body relative to the planet's centre, in the axes of whatever reference frame the caller
//! chose (planet-centred inertial or planet-fixed: this module only sees vectors). The
//! element angles are measured in the same axes: the inclination from the frame's z axis,
//! the right ascension of the ascending node from its x axis in its x–y plane.
//!
//! - [`OrbitalElements`] ([`elements`]): every derived quantity from a state (Vallado,
//!   *Fundamentals of Astrodynamics and Applications*, 4th ed., Algorithm 9, RV2COE), with the
//!   singular cases (circular, equatorial, both) resolved as documented there, never NaN;
//!   [`to_state`] and [`to_state_from_p`] go back through the perifocal frame (Algorithm 10,
//!   COE2RV).
//! - [`kepler`]: Kepler's equation, elliptic `M = E − e sin E`, hyperbolic
//!   `M = e sinh H − H` and parabolic (Barker) `M = D + D³/3`, and the conversions between
//!   true, eccentric (hyperbolic, parabolic) and mean anomalies.
//! - [`ElementSet`] ([`sets`]): JEOD's element sets 1–6, 10 and 11, validated, to and from a
//!   state.
//!
//! Every function validates its inputs before computing and returns
//! [`Error::NonFinite`] for NaN or infinite inputs and
//! [`Error::InvalidValue`] naming the input and the broken rule
//! otherwise.

pub mod elements;
pub mod kepler;
pub mod sets;
#[cfg(test)]
mod testing;

pub use elements::{to_state, to_state_from_p, Conic, OrbitalElements};
pub use sets::{ElementSet, ElementSetKind};

use std::f64::consts::{PI, TAU};

use crate::error::{Error, Result};

/// `angle` reduced to `[0, 2π)` rad (an input of exactly `2π` after reduction gives 0).
pub(crate) fn wrap_two_pi(angle: f64) -> f64 {
    let reduced = angle.rem_euclid(TAU);
    if reduced >= TAU {
        0.0
    } else {
        reduced
    }
}

/// `angle` reduced to `(−π, π]` rad; an angle already in that range is returned unchanged
/// (so small negative angles keep their full relative precision).
pub(crate) fn wrap_pi(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    let reduced = angle - TAU * (angle / TAU).round();
    if reduced <= -PI {
        reduced + TAU
    } else if reduced > PI {
        reduced - TAU
    } else {
        reduced
    }
}

/// `Err(NonFinite)` naming `what` unless `value` is finite.
pub(crate) fn check_finite(what: impl FnOnce() -> String, value: f64) -> Result<()> {
    Error::check_finite(what, &[value])
}

/// The gravitational parameter must be finite and strictly positive.
pub(crate) fn check_gravitational_parameter(context: &str, mu: f64) -> Result<()> {
    check_finite(|| format!("{context} gravitational parameter"), mu)?;
    if mu > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidValue {
            what: format!("{context} gravitational parameter"),
            rule: format!("must be > 0 m^3/s^2 (got {mu:e})"),
        })
    }
}

/// The inclination must be finite and in `[0, π]` rad.
pub(crate) fn check_inclination(context: &str, inclination: f64) -> Result<()> {
    check_finite(|| format!("{context} inclination"), inclination)?;
    if (0.0..=PI).contains(&inclination) {
        Ok(())
    } else {
        Err(Error::InvalidValue {
            what: format!("{context} inclination"),
            rule: format!("must be in [0, pi] rad (got {inclination})"),
        })
    }
}

/// An `InvalidValue` error for `what` breaking `rule`.
pub(crate) fn invalid(what: impl Into<String>, rule: impl Into<String>) -> Error {
    Error::InvalidValue {
        what: what.into(),
        rule: rule.into(),
    }
}
