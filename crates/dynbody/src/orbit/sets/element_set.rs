//! [`ElementSet`], one of JEOD's element sets with its six values: the values in the set's
//! order and back, and which set a value belongs to.

use serde::{Deserialize, Serialize};

use super::ElementSetKind;

/// One of JEOD's orbital element sets with its six values ([module doc](super)). Lengths in m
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

    /// The six values in the set's order ([module doc](super); names in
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
}
