//! The radius and radial-velocity set (6): the orbit's shape from the semi-major axis, the
//! radius and the radial velocity, by vis-viva.

use crate::error::Result;
use crate::orbit::invalid;

/// Set 6's orbit shape from vis-viva: `(p, e, ν)` for the semi-major axis `a`, radius `r` and
/// radial velocity `ṙ` ([module doc](super)).
pub(super) fn set6_shape(
    context: &str,
    mu: f64,
    semi_major_axis: f64,
    radius: f64,
    radial_velocity: f64,
) -> Result<(f64, f64, f64)> {
    if semi_major_axis == 0.0 {
        return Err(invalid(
            format!("{context} a"),
            "must not be zero (> 0 m elliptic, < 0 m hyperbolic)",
        ));
    }
    if radius <= 0.0 {
        return Err(invalid(
            format!("{context} radius"),
            format!("must be > 0 m (got {radius} m)"),
        ));
    }
    let speed_squared = mu * (2.0 / radius - 1.0 / semi_major_axis);
    let tangential_squared = speed_squared - radial_velocity * radial_velocity;
    if tangential_squared.is_nan() || tangential_squared <= 0.0 {
        return Err(invalid(
            format!("{context} radial_velocity"),
            format!(
                "leaves a negative or zero tangential speed squared: v^2 - rdot^2 = mu (2/r - 1/a) - rdot^2 = {speed_squared:e} - {:e} = {tangential_squared:e} m^2/s^2 must be > 0 (a = {semi_major_axis} m, r = {radius} m)",
                radial_velocity * radial_velocity
            ),
        ));
    }
    let angular_momentum = radius * tangential_squared.sqrt();
    let semi_latus_rectum = angular_momentum * angular_momentum / mu;
    let e_cos_nu = semi_latus_rectum / radius - 1.0;
    let e_sin_nu = radial_velocity * angular_momentum / mu;
    Ok((
        semi_latus_rectum,
        e_cos_nu.hypot(e_sin_nu),
        e_sin_nu.atan2(e_cos_nu),
    ))
}
