//! [`ElementSetKind`], the catalogue of JEOD's element sets: which sets there are, their
//! numbers, and the names of their six values.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::orbit::invalid;

/// Which of JEOD's element sets (see the [module doc](super) for the values of each).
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

    /// The names of the six values, in order (the field names of [`ElementSet`](super::ElementSet)).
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
