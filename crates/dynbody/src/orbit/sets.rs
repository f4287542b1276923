//! JEOD's numbered orbital element sets: six numbers each, in JEOD's order, that fix an orbit
//! and the body's place on it.
//!
//! | set | values, in order | orbits |
//! |---|---|---|
//! | 1 | a, e, i, Ω, ω, time since periapsis | elliptic, hyperbolic |
//! | 2 | a, e, i, Ω, ω, mean anomaly M | elliptic, hyperbolic |
//! | 3 | p, e, i, Ω, ω, true anomaly ν | any, including parabolic |
//! | 4 | i, Ω, periapsis altitude, apoapsis altitude, ω, ν | elliptic |
//! | 5 | i, Ω, periapsis altitude, apoapsis altitude, ω, time since periapsis | elliptic |
//! | 6 | a, i, Ω, argument of latitude u, radius r, radial velocity ṙ | elliptic, hyperbolic |
//! | 10 | a, e, i, ν, Ω, ω | elliptic, hyperbolic |
//! | 11 | apoapsis altitude, periapsis altitude, i, ν, Ω, ω | elliptic |
//!
//! Angles in rad, lengths in m, times in s, ṙ in m/s; altitudes are above the planet's
//! equatorial radius R (radius = R + altitude). The angles and the state are in the axes of
//! one frame (see the [module doc](super)); ranges and singular-case conventions of the
//! values produced by [`ElementSet::from_state`] are those of
//! [`OrbitalElements`].
//!
//! Computation paths: 1 and 2 solve Kepler's equation (`M = n t` for set 1) and continue as
//! 10; 10 goes through the perifocal frame with `p = a(1 − e²)`; 3 directly with p; 4 turns the
//! altitudes into `a = (r_a + r_p)/2`, `e = (r_a − r_p)/(r_a + r_p)` and continues as 10, 5
//! likewise as 1; 11 turns them into `p = 2 r_a r_p/(r_a + r_p)` and the same e and continues
//! as 3, so that 4 and 11 check each other; 6 uses vis-viva, `v² = μ(2/r − 1/a)`, the
//! tangential speed `v_t = √(v² − ṙ²)`, `h = r v_t`, `p = h²/μ`, `e cos ν = p/r − 1`,
//! `e sin ν = ṙ h/μ`, `ω = u − ν`, and continues as 3.

use serde::{Deserialize, Serialize};

use super::elements::{check_semi_major_axis, state_from_p, state_from_semi_major_axis, Conic};
use super::kepler::true_from_mean_unchecked;
use super::{check_finite, check_gravitational_parameter, invalid, OrbitalElements};
use crate::error::{Error, Result};
use crate::math::Vector3;

/// Which of JEOD's element sets (see the module doc for the values of each).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ElementSetKind {
    /// a, e, i, Ω, ω, time since periapsis.
    Set1,
    /// a, e, i, Ω, ω, mean anomaly.
    Set2,
    /// p, e, i, Ω, ω, true anomaly.
    Set3,
    /// i, Ω, periapsis altitude, apoapsis altitude, ω, true anomaly.
    Set4,
    /// i, Ω, periapsis altitude, apoapsis altitude, ω, time since periapsis.
    Set5,
    /// a, i, Ω, argument of latitude, radius, radial velocity.
    Set6,
    /// a, e, i, true anomaly, Ω, ω.
    Set10,
    /// Apoapsis altitude, periapsis altitude, i, true anomaly, Ω, ω.
    Set11,
}

impl ElementSetKind {
    /// The eight sets, in JEOD's numbering order.
    pub const ALL: [ElementSetKind; 8] = [
        ElementSetKind::Set1,
        ElementSetKind::Set2,
        ElementSetKind::Set3,
        ElementSetKind::Set4,
        ElementSetKind::Set5,
        ElementSetKind::Set6,
        ElementSetKind::Set10,
        ElementSetKind::Set11,
    ];

    /// JEOD's number of the set (1–6, 10, 11).
    pub fn number(self) -> u8 {
        match self {
            ElementSetKind::Set1 => 1,
            ElementSetKind::Set2 => 2,
            ElementSetKind::Set3 => 3,
            ElementSetKind::Set4 => 4,
            ElementSetKind::Set5 => 5,
            ElementSetKind::Set6 => 6,
            ElementSetKind::Set10 => 10,
            ElementSetKind::Set11 => 11,
        }
    }

    /// The set with JEOD's number `number`.
    ///
    /// # Errors
    /// `InvalidValue` listing the valid numbers (1, 2, 3, 4, 5, 6, 10, 11) for any other.
    pub fn from_number(number: u8) -> Result<ElementSetKind> {
        ElementSetKind::ALL
            .iter()
            .copied()
            .find(|kind| kind.number() == number)
            .ok_or_else(|| {
                invalid(
                    "orbital element set number",
                    format!("must be one of 1, 2, 3, 4, 5, 6, 10, 11 (got {number})"),
                )
            })
    }

    /// The names of the six values, in order (the field names of [`ElementSet`]).
    pub fn field_names(self) -> [&'static str; 6] {
        match self {
            ElementSetKind::Set1 => [
                "semi_major_axis",
                "eccentricity",
                "inclination",
                "raan",
                "arg_periapsis",
                "time_since_periapsis",
            ],
            ElementSetKind::Set2 => [
                "semi_major_axis",
                "eccentricity",
                "inclination",
                "raan",
                "arg_periapsis",
                "mean_anomaly",
            ],
            ElementSetKind::Set3 => [
                "semi_latus_rectum",
                "eccentricity",
                "inclination",
                "raan",
                "arg_periapsis",
                "true_anomaly",
            ],
            ElementSetKind::Set4 => [
                "inclination",
                "raan",
                "periapsis_altitude",
                "apoapsis_altitude",
                "arg_periapsis",
                "true_anomaly",
            ],
            ElementSetKind::Set5 => [
                "inclination",
                "raan",
                "periapsis_altitude",
                "apoapsis_altitude",
                "arg_periapsis",
                "time_since_periapsis",
            ],
            ElementSetKind::Set6 => [
                "semi_major_axis",
                "inclination",
                "raan",
                "arg_latitude",
                "radius",
                "radial_velocity",
            ],
            ElementSetKind::Set10 => [
                "semi_major_axis",
                "eccentricity",
                "inclination",
                "true_anomaly",
                "raan",
                "arg_periapsis",
            ],
            ElementSetKind::Set11 => [
                "apoapsis_altitude",
                "periapsis_altitude",
                "inclination",
                "true_anomaly",
                "raan",
                "arg_periapsis",
            ],
        }
    }
}

/// One of JEOD's orbital element sets with its six values (module doc). Lengths in m
/// (altitudes above the planet's equatorial radius), angles in rad, times in s, speeds in
/// m/s; the angles are measured in the axes of the frame of the state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ElementSet {
    /// Set 1: elliptic or hyperbolic orbit with the time since periapsis.
    Set1 {
        /// Semi-major axis (m): > 0 for e < 1, < 0 for e > 1.
        semi_major_axis: f64,
        /// Eccentricity (≥ 0, ≠ 1).
        eccentricity: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
        /// Time since periapsis passage (s); negative before periapsis on a hyperbola.
        time_since_periapsis: f64,
    },
    /// Set 2: elliptic or hyperbolic orbit with the mean anomaly.
    Set2 {
        /// Semi-major axis (m): > 0 for e < 1, < 0 for e > 1.
        semi_major_axis: f64,
        /// Eccentricity (≥ 0, ≠ 1).
        eccentricity: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
        /// Mean anomaly (rad); signed on a hyperbola.
        mean_anomaly: f64,
    },
    /// Set 3: any conic (including the parabola) by its semi-latus rectum.
    Set3 {
        /// Semi-latus rectum (m, > 0).
        semi_latus_rectum: f64,
        /// Eccentricity (≥ 0).
        eccentricity: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
        /// True anomaly (rad); inside the asymptotes for e ≥ 1.
        true_anomaly: f64,
    },
    /// Set 4: elliptic orbit by its periapsis and apoapsis altitudes, with the true anomaly.
    Set4 {
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Periapsis altitude above the planet's equatorial radius (m).
        periapsis_altitude: f64,
        /// Apoapsis altitude above the planet's equatorial radius (m, ≥ the periapsis altitude).
        apoapsis_altitude: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
        /// True anomaly (rad).
        true_anomaly: f64,
    },
    /// Set 5: elliptic orbit by its periapsis and apoapsis altitudes, with the time since
    /// periapsis.
    Set5 {
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Periapsis altitude above the planet's equatorial radius (m).
        periapsis_altitude: f64,
        /// Apoapsis altitude above the planet's equatorial radius (m, ≥ the periapsis altitude).
        apoapsis_altitude: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
        /// Time since periapsis passage (s).
        time_since_periapsis: f64,
    },
    /// Set 6: elliptic or hyperbolic orbit by its semi-major axis, with the argument of
    /// latitude, the radius and the radial velocity.
    Set6 {
        /// Semi-major axis (m): > 0 elliptic, < 0 hyperbolic.
        semi_major_axis: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of latitude u = ω + ν (rad).
        arg_latitude: f64,
        /// Distance from the planet's centre (m, > 0).
        radius: f64,
        /// Radial velocity ṙ (m/s), positive moving away from the planet.
        radial_velocity: f64,
    },
    /// Set 10: elliptic or hyperbolic orbit, classical elements in JEOD's set-10 order.
    Set10 {
        /// Semi-major axis (m): > 0 for e < 1, < 0 for e > 1.
        semi_major_axis: f64,
        /// Eccentricity (≥ 0, ≠ 1).
        eccentricity: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// True anomaly (rad); inside the asymptotes for e > 1.
        true_anomaly: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
    },
    /// Set 11: elliptic orbit by its apoapsis and periapsis altitudes (set 4's values in
    /// another order, computed through p).
    Set11 {
        /// Apoapsis altitude above the planet's equatorial radius (m, ≥ the periapsis altitude).
        apoapsis_altitude: f64,
        /// Periapsis altitude above the planet's equatorial radius (m).
        periapsis_altitude: f64,
        /// Inclination (rad, `[0, π]`).
        inclination: f64,
        /// True anomaly (rad).
        true_anomaly: f64,
        /// Right ascension of the ascending node (rad).
        raan: f64,
        /// Argument of periapsis (rad).
        arg_periapsis: f64,
    },
}

impl ElementSet {
    /// Which set this is.
    pub fn kind(&self) -> ElementSetKind {
        match self {
            ElementSet::Set1 { .. } => ElementSetKind::Set1,
            ElementSet::Set2 { .. } => ElementSetKind::Set2,
            ElementSet::Set3 { .. } => ElementSetKind::Set3,
            ElementSet::Set4 { .. } => ElementSetKind::Set4,
            ElementSet::Set5 { .. } => ElementSetKind::Set5,
            ElementSet::Set6 { .. } => ElementSetKind::Set6,
            ElementSet::Set10 { .. } => ElementSetKind::Set10,
            ElementSet::Set11 { .. } => ElementSetKind::Set11,
        }
    }

    /// JEOD's number of the set (1–6, 10, 11).
    pub fn number(&self) -> u8 {
        self.kind().number()
    }

    /// The six values in the set's order (module doc; names in
    /// [`ElementSetKind::field_names`]).
    pub fn values(&self) -> [f64; 6] {
        match *self {
            ElementSet::Set1 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                time_since_periapsis,
            } => [
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                time_since_periapsis,
            ],
            ElementSet::Set2 {
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                mean_anomaly,
            } => [
                semi_major_axis,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                mean_anomaly,
            ],
            ElementSet::Set3 {
                semi_latus_rectum,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            } => [
                semi_latus_rectum,
                eccentricity,
                inclination,
                raan,
                arg_periapsis,
                true_anomaly,
            ],
            ElementSet::Set4 {
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                true_anomaly,
            } => [
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                true_anomaly,
            ],
            ElementSet::Set5 {
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                time_since_periapsis,
            } => [
                inclination,
                raan,
                periapsis_altitude,
                apoapsis_altitude,
                arg_periapsis,
                time_since_periapsis,
            ],
            ElementSet::Set6 {
                semi_major_axis,
                inclination,
                raan,
                arg_latitude,
                radius,
                radial_velocity,
            } => [
                semi_major_axis,
                inclination,
                raan,
                arg_latitude,
                radius,
                radial_velocity,
            ],
            ElementSet::Set10 {
                semi_major_axis,
                eccentricity,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            } => [
                semi_major_axis,
                eccentricity,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            ],
            ElementSet::Set11 {
                apoapsis_altitude,
                periapsis_altitude,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            } => [
                apoapsis_altitude,
                periapsis_altitude,
                inclination,
                true_anomaly,
                raan,
                arg_periapsis,
            ],
        }
    }

    /// The set of kind `kind` with the six `values` in its order (the inverse of
    /// [`ElementSet::values`]). Values are checked only when used ([`ElementSet::to_state`]).
    pub fn from_values(kind: ElementSetKind, values: [f64; 6]) -> ElementSet {
        let [v0, v1, v2, v3, v4, v5] = values;
        match kind {
            ElementSetKind::Set1 => ElementSet::Set1 {
                semi_major_axis: v0,
                eccentricity: v1,
                inclination: v2,
                raan: v3,
                arg_periapsis: v4,
                time_since_periapsis: v5,
            },
            ElementSetKind::Set2 => ElementSet::Set2 {
                semi_major_axis: v0,
                eccentricity: v1,
                inclination: v2,
                raan: v3,
                arg_periapsis: v4,
                mean_anomaly: v5,
            },
            ElementSetKind::Set3 => ElementSet::Set3 {
                semi_latus_rectum: v0,
                eccentricity: v1,
                inclination: v2,
                raan: v3,
                arg_periapsis: v4,
                true_anomaly: v5,
            },
            ElementSetKind::Set4 => ElementSet::Set4 {
                inclination: v0,
                raan: v1,
                periapsis_altitude: v2,
                apoapsis_altitude: v3,
                arg_periapsis: v4,
                true_anomaly: v5,
            },
            ElementSetKind::Set5 => ElementSet::Set5 {
                inclination: v0,
                raan: v1,
                periapsis_altitude: v2,
                apoapsis_altitude: v3,
                arg_periapsis: v4,
                time_since_periapsis: v5,
            },
            ElementSetKind::Set6 => ElementSet::Set6 {
                semi_major_axis: v0,
                inclination: v1,
                raan: v2,
                arg_latitude: v3,
                radius: v4,
                radial_velocity: v5,
            },
            ElementSetKind::Set10 => ElementSet::Set10 {
                semi_major_axis: v0,
                eccentricity: v1,
                inclination: v2,
                true_anomaly: v3,
                raan: v4,
                arg_periapsis: v5,
            },
            ElementSetKind::Set11 => ElementSet::Set11 {
                apoapsis_altitude: v0,
                periapsis_altitude: v1,
                inclination: v2,
                true_anomaly: v3,
                raan: v4,
                arg_periapsis: v5,
            },
        }
    }

    /// The state these elements describe: position (m) and velocity (m/s) of the body
    /// relative to the planet's centre, in the frame the angles are measured in, under the
    /// gravitational parameter `mu` (m³/s²); `planet_radius` (m, the equatorial radius R) is
    /// what the altitudes of sets 4, 5 and 11 are measured from (it must be finite and ≥ 0 for
    /// every set). Computation paths in the module doc.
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

fn check_planet_radius(context: &str, planet_radius: f64) -> Result<()> {
    check_finite(|| format!("{context} planet radius"), planet_radius)?;
    if planet_radius >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} planet radius"),
            format!("must be >= 0 m (got {planet_radius} m)"),
        ))
    }
}

/// The true anomaly (rad) a time `time_since_periapsis` (s) after periapsis: `M = n t` with
/// `n = √(μ/|a|³)`, then Kepler's equation (elliptic or hyperbolic after validating a and e).
fn true_anomaly_after(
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

/// Periapsis and apoapsis radii (m) from the altitudes above `planet_radius`, validated.
fn radii_from_altitudes(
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
fn axis_and_eccentricity(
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

/// Set 6's orbit shape from vis-viva: `(p, e, ν)` for the semi-major axis `a`, radius `r` and
/// radial velocity `ṙ` (module doc).
fn set6_shape(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orbit::kepler::mean_from_true;
    use crate::orbit::testing::{
        angle_error, relative_error, run_orbits, Family, Orbit, Worst, EARTH_MU, EARTH_RADIUS,
    };
    use crate::orbit::to_state;
    use std::f64::consts::PI;

    fn mean_motion_of(orbit: &Orbit) -> f64 {
        let a = orbit.semi_major_axis.abs();
        (orbit.mu / (a * a * a)).sqrt()
    }

    /// The set of kind `kind` built directly from the orbit's classical elements (not through
    /// a state).
    fn set_of(kind: ElementSetKind, orbit: &Orbit) -> ElementSet {
        let (a, e) = (orbit.semi_major_axis, orbit.eccentricity);
        let p = orbit.semi_latus_rectum();
        let mean = mean_from_true(orbit.true_anomaly, e).unwrap();
        let time = mean / mean_motion_of(orbit);
        let (periapsis, apoapsis) = (
            a * (1.0 - e) - orbit.planet_radius,
            a * (1.0 + e) - orbit.planet_radius,
        );
        let radius = p / (1.0 + e * orbit.true_anomaly.cos());
        let radial_velocity = (orbit.mu / p).sqrt() * e * orbit.true_anomaly.sin();
        let values = match kind {
            ElementSetKind::Set1 => [a, e, orbit.inclination, orbit.raan, orbit.arg_periapsis, time],
            ElementSetKind::Set2 => [a, e, orbit.inclination, orbit.raan, orbit.arg_periapsis, mean],
            ElementSetKind::Set3 => [
                p,
                e,
                orbit.inclination,
                orbit.raan,
                orbit.arg_periapsis,
                orbit.true_anomaly,
            ],
            ElementSetKind::Set4 => [
                orbit.inclination,
                orbit.raan,
                periapsis,
                apoapsis,
                orbit.arg_periapsis,
                orbit.true_anomaly,
            ],
            ElementSetKind::Set5 => [
                orbit.inclination,
                orbit.raan,
                periapsis,
                apoapsis,
                orbit.arg_periapsis,
                time,
            ],
            ElementSetKind::Set6 => [
                a,
                orbit.inclination,
                orbit.raan,
                orbit.arg_periapsis + orbit.true_anomaly,
                radius,
                radial_velocity,
            ],
            ElementSetKind::Set10 => [
                a,
                e,
                orbit.inclination,
                orbit.true_anomaly,
                orbit.raan,
                orbit.arg_periapsis,
            ],
            ElementSetKind::Set11 => [
                apoapsis,
                periapsis,
                orbit.inclination,
                orbit.true_anomaly,
                orbit.raan,
                orbit.arg_periapsis,
            ],
        };
        ElementSet::from_values(kind, values)
    }

    fn allowed(kind: ElementSetKind, family: Family) -> bool {
        family != Family::Hyperbolic
            || !matches!(
                kind,
                ElementSetKind::Set4 | ElementSetKind::Set5 | ElementSetKind::Set11
            )
    }

    /// The value named `name` of `set`.
    fn value(set: &ElementSet, name: &str) -> Option<f64> {
        let names = set.kind().field_names();
        names.iter().position(|n| *n == name).map(|k| set.values()[k])
    }

    /// Compare `got` with `expected` value by value, with the tolerances of the round-trip
    /// test (its doc).
    fn compare(orbit: &Orbit, got: &ElementSet, expected: &ElementSet, speed: f64, worst: &Worst) {
        let kind = expected.kind();
        let label = |what: &str| format!("set {} {what}", kind.number());
        for name in ["semi_major_axis", "semi_latus_rectum", "radius"] {
            if let (Some(x), Some(y)) = (value(got, name), value(expected, name)) {
                worst.assert_within(&label(name), relative_error(x, y), 1e-10, orbit);
            }
        }
        for name in ["periapsis_altitude", "apoapsis_altitude"] {
            if let (Some(x), Some(y)) = (value(got, name), value(expected, name)) {
                worst.assert_within(
                    &label(name),
                    (x - y).abs() / (y + orbit.planet_radius),
                    1e-10,
                    orbit,
                );
            }
        }
        if let (Some(x), Some(y)) = (value(got, "eccentricity"), value(expected, "eccentricity")) {
            if orbit.family.circular() {
                worst.assert_within(&label("eccentricity (absolute)"), (x - y).abs(), 1e-13, orbit);
            } else {
                worst.assert_within(&label("eccentricity"), relative_error(x, y), 1e-10, orbit);
            }
        }
        if let (Some(x), Some(y)) = (value(got, "radial_velocity"), value(expected, "radial_velocity")) {
            worst.assert_within(
                &label("radial_velocity / speed"),
                (x - y).abs() / speed,
                1e-10,
                orbit,
            );
        }
        let inclination =
            (value(got, "inclination").unwrap() - value(expected, "inclination").unwrap()).abs();
        worst.assert_within(&label("inclination"), inclination, 1e-10, orbit);

        // The angles: the phase is ν, M or n·t (rad); set 6 has u = ω + ν instead of ω and ν.
        let mean_motion = mean_motion_of(orbit);
        let phase = |set: &ElementSet| {
            value(set, "true_anomaly")
                .or_else(|| value(set, "mean_anomaly"))
                .or_else(|| value(set, "time_since_periapsis").map(|t| t * mean_motion))
        };
        let raan = (value(got, "raan").unwrap(), value(expected, "raan").unwrap());
        let sign = if orbit.prograde() { 1.0 } else { -1.0 };
        let (in_plane_got, in_plane_expected, phase_scale) = match (phase(got), phase(expected)) {
            (Some(phase_got), Some(phase_expected)) => {
                let (w_got, w_expected) = (
                    value(got, "arg_periapsis").unwrap(),
                    value(expected, "arg_periapsis").unwrap(),
                );
                let scale = phase_expected.abs().max(1.0);
                if !orbit.family.circular() {
                    worst.assert_within(
                        &label("phase / max(1, |phase|)"),
                        angle_error(phase_got, phase_expected) / scale,
                        1e-10,
                        orbit,
                    );
                    if !orbit.family.equatorial() {
                        worst.assert_within(
                            &label("arg_periapsis"),
                            angle_error(w_got, w_expected),
                            1e-10,
                            orbit,
                        );
                    }
                    (w_got, w_expected, 1.0)
                } else {
                    (w_got + phase_got, w_expected + phase_expected, scale)
                }
            }
            _ => (
                value(got, "arg_latitude").unwrap(),
                value(expected, "arg_latitude").unwrap(),
                1.0,
            ),
        };
        if orbit.family.equatorial() {
            let longitude = angle_error(raan.0 + sign * in_plane_got, raan.1 + sign * in_plane_expected);
            worst.assert_within(
                &label("raan +- in-plane angle"),
                longitude / phase_scale,
                1e-10,
                orbit,
            );
        } else {
            worst.assert_within(&label("raan"), angle_error(raan.0, raan.1), 1e-10, orbit);
            worst.assert_within(
                &label("in-plane angle"),
                angle_error(in_plane_got, in_plane_expected) / phase_scale,
                1e-10,
                orbit,
            );
        }
    }

    /// For every set and every regime it allows: set (built from the classical elements) →
    /// state equals the classical elements' state; state → set gives back the set; and
    /// set → state → set → state gives back the state. Tolerances as the elements round
    /// trip (elements.rs): 1e-10 relative on lengths (altitudes relative to their apsis
    /// radius, which carries the absolute error; ṙ relative to the speed), e relative 1e-10
    /// or absolute 1e-13 when near-circular, 1e-10 rad on the defined angles (the phase — ν,
    /// M or n·t — relative to max(1, |phase|), as hyperbolic M and n·t grow without bound),
    /// the defined combinations in the singular regimes, and 1e-10 of |r| and |v|.
    #[test]
    fn round_trips_for_every_set_and_regime() {
        for family in Family::ALL {
            let worst = Worst::default();
            run_orbits(family, 400, |orbit| {
                let (position, velocity) = to_state(
                    orbit.mu,
                    orbit.semi_major_axis,
                    orbit.eccentricity,
                    orbit.inclination,
                    orbit.raan,
                    orbit.arg_periapsis,
                    orbit.true_anomaly,
                )
                .unwrap();
                let speed = velocity.norm();
                for kind in ElementSetKind::ALL.into_iter().filter(|k| allowed(*k, family)) {
                    let expected = set_of(kind, orbit);
                    let (r, v) = expected.to_state(orbit.mu, orbit.planet_radius).unwrap();
                    let label = |what: &str| format!("set {} {what}", kind.number());
                    worst.assert_within(
                        &label("state from set |dr|/|r|"),
                        (r - position).norm() / position.norm(),
                        1e-10,
                        orbit,
                    );
                    worst.assert_within(
                        &label("state from set |dv|/|v|"),
                        (v - velocity).norm() / speed,
                        1e-10,
                        orbit,
                    );
                    let got = ElementSet::from_state(kind, orbit.mu, orbit.planet_radius, r, v).unwrap();
                    assert_eq!(got.kind(), kind);
                    compare(orbit, &got, &expected, speed, &worst);
                    let (r_back, v_back) = got.to_state(orbit.mu, orbit.planet_radius).unwrap();
                    worst.assert_within(
                        &label("state round trip |dr|/|r|"),
                        (r_back - r).norm() / r.norm(),
                        1e-10,
                        orbit,
                    );
                    worst.assert_within(
                        &label("state round trip |dv|/|v|"),
                        (v_back - v).norm() / v.norm(),
                        1e-10,
                        orbit,
                    );
                }
            });
            worst.report(&format!("{family:?} sets"));
        }
    }

    /// Sets 4 and 11 take the same values in different orders and compute by different paths
    /// (a, e and set 10; p, e and set 3): the same state to 1e-12 of |r| and |v|. Both paths
    /// form p to a few ε (`a(1 − e)(1 + e)` against `2 r_a r_p/(r_a + r_p)`) and then share the
    /// perifocal computation, so they differ at the 1e-15 level; 1e-12 leaves a wide margin.
    #[test]
    fn sets_4_and_11_agree() {
        for family in [
            Family::Elliptic,
            Family::NearCircular,
            Family::NearEquatorial,
            Family::Retrograde,
        ] {
            let worst = Worst::default();
            run_orbits(family, 500, |orbit| {
                let set4 = set_of(ElementSetKind::Set4, orbit);
                let ElementSet::Set4 {
                    inclination,
                    raan,
                    periapsis_altitude,
                    apoapsis_altitude,
                    arg_periapsis,
                    true_anomaly,
                } = set4
                else {
                    unreachable!()
                };
                let set11 = ElementSet::Set11 {
                    apoapsis_altitude,
                    periapsis_altitude,
                    inclination,
                    true_anomaly,
                    raan,
                    arg_periapsis,
                };
                let (r4, v4) = set4.to_state(orbit.mu, orbit.planet_radius).unwrap();
                let (r11, v11) = set11.to_state(orbit.mu, orbit.planet_radius).unwrap();
                worst.assert_within("|dr|/|r|", (r4 - r11).norm() / r4.norm(), 1e-12, orbit);
                worst.assert_within("|dv|/|v|", (v4 - v11).norm() / v4.norm(), 1e-12, orbit);
            });
            worst.report(&format!("{family:?} set 4 vs 11"));
        }
    }

    /// Set 1 with a time t and set 2 with M = n·t (n = √(μ/|a|³)) describe the same place,
    /// and so do sets 5 and 4 with ν from that M: 1e-12 of |r| and |v| (the same arithmetic
    /// after M; Kepler's equation is solved once for the set-4 ν, so ν carries its 1e-15-level
    /// round-off, amplified by dν/dM ≤ 44 for e ≤ 0.9).
    #[test]
    fn time_and_mean_anomaly_sets_agree() {
        for family in [Family::Elliptic, Family::Retrograde, Family::Hyperbolic] {
            let worst = Worst::default();
            run_orbits(family, 500, |orbit| {
                let set1 = set_of(ElementSetKind::Set1, orbit);
                let ElementSet::Set1 {
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    time_since_periapsis,
                } = set1
                else {
                    unreachable!()
                };
                let mean_anomaly = mean_motion_of(orbit) * time_since_periapsis;
                let set2 = ElementSet::Set2 {
                    semi_major_axis,
                    eccentricity,
                    inclination,
                    raan,
                    arg_periapsis,
                    mean_anomaly,
                };
                let (r1, v1) = set1.to_state(orbit.mu, orbit.planet_radius).unwrap();
                let (r2, v2) = set2.to_state(orbit.mu, orbit.planet_radius).unwrap();
                worst.assert_within("set 1 vs 2 |dr|/|r|", (r1 - r2).norm() / r1.norm(), 1e-12, orbit);
                worst.assert_within("set 1 vs 2 |dv|/|v|", (v1 - v2).norm() / v1.norm(), 1e-12, orbit);
                if family != Family::Hyperbolic {
                    let set5 = set_of(ElementSetKind::Set5, orbit);
                    let set4 = set_of(ElementSetKind::Set4, orbit);
                    let (r5, v5) = set5.to_state(orbit.mu, orbit.planet_radius).unwrap();
                    let (r4, v4) = set4.to_state(orbit.mu, orbit.planet_radius).unwrap();
                    worst.assert_within("set 5 vs 4 |dr|/|r|", (r5 - r4).norm() / r4.norm(), 1e-12, orbit);
                    worst.assert_within("set 5 vs 4 |dv|/|v|", (v5 - v4).norm() / v4.norm(), 1e-12, orbit);
                }
            });
            worst.report(&format!("{family:?} time sets"));
        }
    }

    /// Set 6 through vis-viva and the perifocal frame equals the state built directly from its
    /// values: r = r (cos u n̂ + sin u m̂), v = ṙ r̂ + v_t θ̂ with n̂ the node, m̂ 90° ahead,
    /// θ̂ = ĥ × r̂ and v_t = √(μ(2/r − 1/a) − ṙ²). Tolerance 1e-12 of |r| and |v|: both are a
    /// few roundings of the same quantities (the vis-viva path passes through p, e, ν and
    /// ω = u − ν, each to a few ε), exact in exact arithmetic even for e → 0.
    #[test]
    fn set_6_matches_the_direct_construction() {
        for family in Family::ALL {
            let worst = Worst::default();
            run_orbits(family, 400, |orbit| {
                let set = set_of(ElementSetKind::Set6, orbit);
                let ElementSet::Set6 {
                    semi_major_axis,
                    inclination,
                    raan,
                    arg_latitude,
                    radius,
                    radial_velocity,
                } = set
                else {
                    unreachable!()
                };
                let (position, velocity) = set.to_state(orbit.mu, orbit.planet_radius).unwrap();
                let node = Vector3::new(raan.cos(), raan.sin(), 0.0);
                let ahead = Vector3::new(
                    -inclination.cos() * raan.sin(),
                    inclination.cos() * raan.cos(),
                    inclination.sin(),
                );
                let radial = arg_latitude.cos() * node + arg_latitude.sin() * ahead;
                let transverse = -arg_latitude.sin() * node + arg_latitude.cos() * ahead;
                let tangential = (orbit.mu * (2.0 / radius - 1.0 / semi_major_axis)
                    - radial_velocity * radial_velocity)
                    .sqrt();
                let direct_position = radius * radial;
                let direct_velocity = radial_velocity * radial + tangential * transverse;
                worst.assert_within(
                    "|dr|/|r|",
                    (position - direct_position).norm() / radius,
                    1e-12,
                    orbit,
                );
                worst.assert_within(
                    "|dv|/|v|",
                    (velocity - direct_velocity).norm() / direct_velocity.norm(),
                    1e-12,
                    orbit,
                );
            });
            worst.report(&format!("{family:?} set 6 direct"));
        }
    }

    #[test]
    fn kinds_numbers_and_values() {
        for kind in ElementSetKind::ALL {
            assert_eq!(ElementSetKind::from_number(kind.number()).unwrap(), kind);
            let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
            let set = ElementSet::from_values(kind, values);
            assert_eq!(
                (set.kind(), set.number(), set.values()),
                (kind, kind.number(), values)
            );
        }
        let numbers: Vec<u8> = ElementSetKind::ALL.iter().map(|k| k.number()).collect();
        assert_eq!(numbers, [1, 2, 3, 4, 5, 6, 10, 11]);
        for number in [0, 7, 8, 9, 12, 255] {
            match ElementSetKind::from_number(number) {
                Err(Error::InvalidValue { what, rule }) => {
                    assert!(
                        what.contains("set number") && rule.contains("1, 2, 3, 4, 5, 6, 10, 11"),
                        "{rule}"
                    )
                }
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn serde_round_trip() {
        #[derive(Debug, PartialEq, Serialize, Deserialize)]
        struct Holder {
            kind: ElementSetKind,
            set: ElementSet,
        }
        for kind in ElementSetKind::ALL {
            let holder = Holder {
                kind,
                set: ElementSet::from_values(kind, [7e6, 0.1, 0.5, 1.0, 2.0, 3.0]),
            };
            let text = toml::to_string(&holder).unwrap();
            let back: Holder = toml::from_str(&text).unwrap();
            assert_eq!(back, holder);
        }
    }

    /// Each validation rule gives a typed error naming the set and the broken rule.
    #[test]
    fn invalid_inputs_are_typed_errors() {
        let (mu, planet) = (EARTH_MU, EARTH_RADIUS);
        let expect = |set: ElementSet, field: &str, rule_part: &str| match set.to_state(mu, planet) {
            Err(Error::InvalidValue { what, rule }) => {
                let prefix = format!("orbital element set {}", set.number());
                assert!(what.starts_with(&prefix), "'{what}' does not name {prefix}");
                assert!(what.contains(field), "'{what}' does not name {field}");
                assert!(rule.contains(rule_part), "'{rule}' lacks '{rule_part}'");
            }
            other => panic!("{set:?}: expected InvalidValue, got {other:?}"),
        };
        let set = ElementSet::from_values;
        use ElementSetKind::*;
        // e < 0.
        expect(set(Set1, [7e6, -0.1, 0.5, 0.0, 0.0, 0.0]), "eccentricity", ">= 0");
        expect(set(Set3, [7e6, -0.1, 0.5, 0.0, 0.0, 0.0]), "eccentricity", ">= 0");
        // a ≤ 0 with e < 1; a > 0 with e > 1.
        expect(
            set(Set10, [-7e6, 0.1, 0.5, 0.0, 0.0, 0.0]),
            "semi-major axis",
            "> 0 m for an elliptic orbit",
        );
        expect(
            set(Set1, [0.0, 0.1, 0.5, 0.0, 0.0, 0.0]),
            "semi-major axis",
            "> 0 m for an elliptic orbit",
        );
        expect(
            set(Set2, [7e6, 1.5, 0.5, 0.0, 0.0, 0.0]),
            "semi-major axis",
            "< 0 m for a hyperbolic orbit",
        );
        // e = 1 in a set needing a.
        for kind in [Set1, Set2, Set10] {
            expect(
                set(kind, [7e6, 1.0, 0.5, 0.0, 0.0, 0.0]),
                "eccentricity",
                "parabola",
            );
        }
        // Apoapsis below periapsis.
        expect(
            set(Set4, [0.5, 0.0, 4e5, 3e5, 0.0, 0.0]),
            "apoapsis_altitude",
            "must not be below periapsis_altitude",
        );
        expect(
            set(Set5, [0.5, 0.0, 4e5, 3e5, 0.0, 0.0]),
            "apoapsis_altitude",
            "must not be below periapsis_altitude",
        );
        expect(
            set(Set11, [3e5, 4e5, 0.5, 0.0, 0.0, 0.0]),
            "apoapsis_altitude",
            "must not be below periapsis_altitude",
        );
        // Periapsis inside the planet's centre.
        expect(
            set(Set4, [0.5, 0.0, -planet - 1.0, 3e5, 0.0, 0.0]),
            "periapsis_altitude",
            "must be > 0",
        );
        // i outside [0, π].
        expect(
            set(Set4, [-0.1, 0.0, 3e5, 4e5, 0.0, 0.0]),
            "inclination",
            "[0, pi]",
        );
        expect(
            set(Set6, [7e6, 3.5, 0.0, 0.0, 7e6, 0.0]),
            "inclination",
            "[0, pi]",
        );
        expect(
            set(Set11, [4e5, 3e5, PI + 1e-9, 0.0, 0.0, 0.0]),
            "inclination",
            "[0, pi]",
        );
        // p ≤ 0.
        expect(
            set(Set3, [0.0, 0.1, 0.5, 0.0, 0.0, 0.0]),
            "semi-latus rectum",
            "> 0 m",
        );
        // Set 6: a = 0, r ≤ 0, negative tangential speed² (ṙ too large, or r > 2a).
        expect(
            set(Set6, [0.0, 0.5, 0.0, 0.0, 7e6, 0.0]),
            "set 6 a",
            "must not be zero",
        );
        expect(set(Set6, [7e6, 0.5, 0.0, 0.0, -1.0, 0.0]), "radius", "> 0 m");
        expect(
            set(Set6, [7e6, 0.5, 0.0, 0.0, 7e6, 1e4]),
            "radial_velocity",
            "tangential speed squared",
        );
        expect(
            set(Set6, [7e6, 0.5, 0.0, 0.0, 1.5e7, 0.0]),
            "radial_velocity",
            "tangential speed squared",
        );
        // True anomaly beyond the asymptotes.
        expect(
            set(Set10, [-7e6, 2.0, 0.5, 2.5, 0.0, 0.0]),
            "true anomaly",
            "asymptotes",
        );
        expect(
            set(Set3, [7e6, 1.0, 0.5, 0.0, 0.0, PI]),
            "true anomaly",
            "parabola",
        );
        // μ and the planet radius.
        match set(Set10, [7e6, 0.1, 0.5, 0.0, 0.0, 0.0]).to_state(-1.0, planet) {
            Err(Error::InvalidValue { what, .. }) => assert!(what.contains("set 10 gravitational parameter")),
            other => panic!("{other:?}"),
        }
        match set(Set4, [0.5, 0.0, 3e5, 4e5, 0.0, 0.0]).to_state(mu, -1.0) {
            Err(Error::InvalidValue { what, .. }) => assert!(what.contains("set 4 planet radius")),
            other => panic!("{other:?}"),
        }
        // Any NaN or infinity is NonFinite naming the set and the value.
        for kind in ElementSetKind::ALL {
            for k in 0..6 {
                let mut values = [7e6, 0.1, 0.5, 0.2, 7e6, 0.1];
                values[k] = if k % 2 == 0 { f64::NAN } else { f64::INFINITY };
                match ElementSet::from_values(kind, values).to_state(mu, planet) {
                    Err(Error::NonFinite { what }) => {
                        assert!(
                            what.contains(&format!("set {}", kind.number()))
                                && what.contains(kind.field_names()[k]),
                            "{what}"
                        )
                    }
                    other => panic!("{kind:?} value {k}: {other:?}"),
                }
            }
        }
        // From a state: conic restrictions and the planet radius.
        let (r, v) = to_state(mu, -7e6, 2.0, 0.5, 0.0, 0.0, 0.3).unwrap();
        for kind in [Set4, Set5, Set11] {
            match ElementSet::from_state(kind, mu, planet, r, v) {
                Err(Error::InvalidValue { what, rule }) => {
                    assert!(
                        what.contains(&format!("set {}", kind.number())) && rule.contains("elliptic"),
                        "{rule}"
                    )
                }
                other => panic!("{other:?}"),
            }
        }
        let (r, v) = crate::orbit::to_state_from_p(mu, 1e7, 1.0, 0.5, 0.0, 0.0, 0.3).unwrap();
        for kind in [Set1, Set2, Set6, Set10] {
            assert!(matches!(
                ElementSet::from_state(kind, mu, planet, r, v),
                Err(Error::InvalidValue { .. })
            ));
        }
        let parabola = ElementSet::from_state(Set3, mu, planet, r, v).unwrap();
        let (r_back, v_back) = parabola.to_state(mu, planet).unwrap();
        // 1e-12: a few roundings of a parabolic state, no amplification.
        assert!((r_back - r).norm() < 1e-12 * r.norm() && (v_back - v).norm() < 1e-12 * v.norm());
        assert!(matches!(
            ElementSet::from_state(Set3, mu, f64::NAN, r, v),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            ElementSet::from_state(Set3, mu, planet, r * f64::NAN, v),
            Err(Error::NonFinite { .. })
        ));
    }
}
