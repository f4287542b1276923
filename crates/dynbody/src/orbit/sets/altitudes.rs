//! The apsis-altitude sets (4, 5 and 11): the periapsis and apoapsis radii from altitudes
//! above the planet's equatorial radius, validated, and the semi-major axis and eccentricity
//! they give.

use crate::error::{Error, Result};
use crate::orbit::invalid;

/// Periapsis and apoapsis radii (m) from the altitudes above `planet_radius`, validated.
pub(super) fn radii_from_altitudes(
    context: &str,
    planet_radius: f64,
    periapsis_altitude: f64,
    apoapsis_altitude: f64,
) -> Result<(f64, f64)> {
    let periapsis_radius = planet_radius + periapsis_altitude;
    let apoapsis_radius = planet_radius + apoapsis_altitude;
    if periapsis_radius.is_nan() || periapsis_radius <= 0.0 {
        return Err(invalid(
            format!("{context} periapsis_altitude"),
            format!(
                "must put the periapsis above the planet's centre: planet radius + periapsis_altitude = {periapsis_radius} m must be > 0"
            ),
        ));
    }
    if apoapsis_altitude < periapsis_altitude {
        return Err(invalid(
            format!("{context} apoapsis_altitude"),
            format!(
                "must not be below periapsis_altitude ({apoapsis_altitude} m < {periapsis_altitude} m): the apoapsis is the farthest point"
            ),
        ));
    }
    Error::check_finite(
        || format!("{context} apsis radii (overflow)"),
        &[periapsis_radius, apoapsis_radius],
    )?;
    Ok((periapsis_radius, apoapsis_radius))
}

/// `a = (r_a + r_p)/2` and `e = (r_a − r_p)/(r_a + r_p)` from validated altitudes.
pub(super) fn axis_and_eccentricity(
    context: &str,
    planet_radius: f64,
    periapsis_altitude: f64,
    apoapsis_altitude: f64,
) -> Result<(f64, f64)> {
    let (periapsis_radius, apoapsis_radius) =
        radii_from_altitudes(context, planet_radius, periapsis_altitude, apoapsis_altitude)?;
    let sum = apoapsis_radius + periapsis_radius;
    Ok((0.5 * sum, (apoapsis_radius - periapsis_radius) / sum))
}
