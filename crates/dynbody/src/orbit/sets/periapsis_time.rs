//! The time-since-periapsis sets (1 and 5): the true anomaly a given time after periapsis,
//! through the mean motion and Kepler's equation.

use crate::error::Result;
use crate::orbit::check_finite;
use crate::orbit::elements::check_semi_major_axis;
use crate::orbit::kepler::true_from_mean_unchecked;

/// The true anomaly (rad) a time `time_since_periapsis` (s) after periapsis: `M = n t` with
/// `n = √(μ/|a|³)`, then Kepler's equation (elliptic or hyperbolic after validating a and e).
pub(super) fn true_anomaly_after(
    context: &str,
    mu: f64,
    semi_major_axis: f64,
    eccentricity: f64,
    time_since_periapsis: f64,
) -> Result<f64> {
    check_semi_major_axis(context, semi_major_axis, eccentricity)?;
    let magnitude = semi_major_axis.abs();
    let mean_motion = (mu / (magnitude * magnitude * magnitude)).sqrt();
    let mean_anomaly = mean_motion * time_since_periapsis;
    check_finite(|| format!("{context} mean anomaly n t (overflow)"), mean_anomaly)?;
    true_from_mean_unchecked(mean_anomaly, eccentricity)
}
