//! The conversions of an [`ElementSet`] to and from a Cartesian state: the checks every set
//! shares, then the computation path of each set (the module doc of `sets`) through the
//! perifocal frame, and from a state through [`OrbitalElements`].

use super::altitudes::{axis_and_eccentricity, radii_from_altitudes};
use super::periapsis_time::true_anomaly_after;
use super::vis_viva::set6_shape;
use super::{check_planet_radius, ElementSet, ElementSetKind};
use crate::error::Result;
use crate::math::Vector3;
use crate::orbit::elements::{check_semi_major_axis, state_from_p, state_from_semi_major_axis, Conic};
use crate::orbit::kepler::true_from_mean_unchecked;
use crate::orbit::{check_finite, check_gravitational_parameter, invalid, OrbitalElements};

impl ElementSet {
    /// The state these elements describe: position (m) and velocity (m/s) of the body
    /// relative to the planet's centre, in the frame the angles are measured in, under the
    /// gravitational parameter `mu` (m³/s²); `planet_radius` (m, the equatorial radius R) is
    /// what the altitudes of sets 4, 5 and 11 are measured from (it must be finite and ≥ 0 for
    /// every set). Computation paths in the [module doc](super).
    ///
    /// # Errors
    /// `NonFinite` naming the set and value for NaN or infinite inputs; `InvalidValue` naming
    /// the set, the value and the rule for: `mu ≤ 0`, `planet_radius < 0`, `e < 0`, `e = 1` in
    /// a set that needs a (1, 2, 10), `a ≤ 0` with `e < 1`, `a ≥ 0` with `e > 1`, `i` outside
    /// `[0, π]`, `p ≤ 0` (set 3), a periapsis radius `R + periapsis_altitude ≤ 0`, an apoapsis
    /// altitude below the periapsis altitude (4, 5, 11), `a = 0`, `radius ≤ 0` or a negative
    /// tangential speed² `μ(2/r − 1/a) − ṙ²` (set 6), or a true anomaly on or beyond the
    /// asymptotes of a hyperbola.
    pub fn to_state(&self, mu: f64, planet_radius: f64) -> Result<(Vector3, Vector3)> {
        let context = self.context();
        check_gravitational_parameter(&context, mu)?;
        check_planet_radius(&context, planet_radius)?;
        let kind = self.kind();
        for (name, value) in kind.field_names().iter().zip(self.values()) {
            check_finite(|| format!("{context} {name}"), value)?;
        }
        match *self {
            ElementSet::Set1 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                time_since_periapsis,
            } => {
                let true_anomaly =
                    true_anomaly_after(&context, mu, semi_major_axis, eccentricity, time_since_periapsis)?;
                state_from_semi_major_axis(
                    &context,
                    mu,
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                )
            }
            ElementSet::Set2 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                mean_anomaly,
            } => {
                check_semi_major_axis(&context, semi_major_axis, eccentricity)?;
                let true_anomaly = true_from_mean_unchecked(mean_anomaly, eccentricity)?;
                state_from_semi_major_axis(
                    &context,
                    mu,
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                )
            }
            ElementSet::Set3 {
                semi_latus_rectum,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            } => state_from_p(
                &context,
                mu,
                semi_latus_rectum,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            ),
            ElementSet::Set4 {
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                true_anomaly,
            } => {
                let (semi_major_axis, eccentricity) =
                    axis_and_eccentricity(&context, planet_radius, periapsis_altitude, apoapsis_altitude)?;
                state_from_semi_major_axis(
                    &context,
                    mu,
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                )
            }
            ElementSet::Set5 {
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                time_since_periapsis,
            } => {
                let (semi_major_axis, eccentricity) =
                    axis_and_eccentricity(&context, planet_radius, periapsis_altitude, apoapsis_altitude)?;
                let true_anomaly =
                    true_anomaly_after(&context, mu, semi_major_axis, eccentricity, time_since_periapsis)?;
                state_from_semi_major_axis(
                    &context,
                    mu,
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                )
            }
            ElementSet::Set6 {
                semi_major_axis,
                inclination,
                raan,
                arg_latitude,
                radius,
                radial_velocity,
            } => {
                let (semi_latus_rectum, eccentricity, true_anomaly) =
                    set6_shape(&context, mu, semi_major_axis, radius, radial_velocity)?;
                state_from_p(
                    &context,
                    mu,
                    semi_latus_rectum,
                    eccentricity,
                    inclination,
                    raan,
                    arg_latitude - true_anomaly,
                    true_anomaly,
                )
            }
            ElementSet::Set10 {
                semi_major_axis,
                eccentricity,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            } => state_from_semi_major_axis(
                &context,
                mu,
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            ),
            ElementSet::Set11 {
                apoapsis_altitude,
                periapsis_altitude,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            } => {
                let (periapsis_radius, apoapsis_radius) =
                    radii_from_altitudes(&context, planet_radius, periapsis_altitude, apoapsis_altitude)?;
                let sum = apoapsis_radius + periapsis_radius;
                let semi_latus_rectum = 2.0 * apoapsis_radius * periapsis_radius / sum;
                let eccentricity = (apoapsis_radius - periapsis_radius) / sum;
                state_from_p(
                    &context,
                    mu,
                    semi_latus_rectum,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    true_anomaly,
                )
            }
        }
    }

    /// The set of kind `kind` describing the state `position` (m), `velocity` (m/s) of the body
    /// relative to the planet's centre (any frame's axes) under `mu` (m³/s²), with altitudes
    /// above `planet_radius` (m). The values are those of
    /// [`OrbitalElements::from_state`] (ranges and singular-case conventions there).
    ///
    /// # Errors
    /// Those of [`OrbitalElements::from_state`]; `InvalidValue` for a `planet_radius` that is
    /// negative, for a parabolic state in a set that needs a (1, 2, 6, 10), and for an open
    /// (parabolic or hyperbolic) state in an elliptic-only set (4, 5, 11).
    pub fn from_state(
        kind: ElementSetKind,
        mu: f64,
        planet_radius: f64,
        position: Vector3,
        velocity: Vector3,
    ) -> Result<ElementSet> {
        let context = format!("orbital element set {}", kind.number());
        check_planet_radius(&context, planet_radius)?;
        let elements = OrbitalElements::from_state(mu, position, velocity)?;
        let needs = match kind {
            ElementSetKind::Set4 | ElementSetKind::Set5 | ElementSetKind::Set11 => {
                (elements.conic != Conic::Elliptic).then_some("an elliptic orbit (e < 1)")
            }
            ElementSetKind::Set1 | ElementSetKind::Set2 | ElementSetKind::Set6 | ElementSetKind::Set10 => {
                (elements.conic == Conic::Parabolic).then_some("a finite semi-major axis (not a parabola)")
            }
            ElementSetKind::Set3 => None,
        };
        if let Some(needs) = needs {
            return Err(invalid(
                format!("{context} from a state"),
                format!(
                    "needs {needs}; the state's orbit is {:?} with e = {}",
                    elements.conic, elements.eccentricity
                ),
            ));
        }
        let OrbitalElements {
            semi_major_axis,
            eccentricity,
            inclination,
            raan,
            arg_periapsis,
            true_anomaly,
            ..
        } = elements;
        Ok(match kind {
            ElementSetKind::Set1 => ElementSet::Set1 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                time_since_periapsis: elements.time_since_periapsis,
            },
            ElementSetKind::Set2 => ElementSet::Set2 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                mean_anomaly: elements.mean_anomaly,
            },
            ElementSetKind::Set3 => ElementSet::Set3 {
                semi_latus_rectum: elements.semi_latus_rectum,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            },
            ElementSetKind::Set4 => ElementSet::Set4 {
                inclination,
                raan,
                periapsis_altitude: elements.periapsis_radius - planet_radius,
                apoapsis_altitude: elements.apoapsis_radius - planet_radius,
                arg_periapsis,
                true_anomaly,
            },
            ElementSetKind::Set5 => ElementSet::Set5 {
                inclination,
                raan,
                periapsis_altitude: elements.periapsis_radius - planet_radius,
                apoapsis_altitude: elements.apoapsis_radius - planet_radius,
                arg_periapsis,
                time_since_periapsis: elements.time_since_periapsis,
            },
            ElementSetKind::Set6 => ElementSet::Set6 {
                semi_major_axis,
                inclination,
                raan,
                arg_latitude: elements.arg_latitude,
                radius: elements.radius,
                radial_velocity: elements.radial_velocity,
            },
            ElementSetKind::Set10 => ElementSet::Set10 {
                semi_major_axis,
                eccentricity,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            },
            ElementSetKind::Set11 => ElementSet::Set11 {
                apoapsis_altitude: elements.apoapsis_radius - planet_radius,
                periapsis_altitude: elements.periapsis_radius - planet_radius,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            },
        })
    }

    fn context(&self) -> String {
        format!("orbital element set {}", self.number())
    }
}
