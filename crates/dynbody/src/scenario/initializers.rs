//! Building `[[initializers]]` (body actions) and the `initialize` / `set_mass` events.

use super::build::{invalid, located};
use super::locate::Locator;
use super::schema::*;
use crate::actions::{ActionKind, BodyAction, Reference, StateInit, StateValues};
use crate::derived::{Geodetic, PlanetShape};
use crate::error::Result;
use crate::mass::MassProperties;
use crate::math::{InertiaTensor, LeftQuaternion, Matrix3, Vector3};
use crate::orbit::ElementSet;

/// The body actions of the `[[initializers]]` table.
pub(super) fn initializer_actions(
    specs: &[InitializerSpec],
    source: &str,
    attitude: &dyn Fn(&str, &str, &AttitudeSpec) -> Result<LeftQuaternion>,
    locator: &Locator<'_>,
) -> Result<Vec<BodyAction>> {
    let mut actions = Vec::with_capacity(specs.len());
    for (i, spec) in specs.iter().enumerate() {
        let name = spec.name.clone().unwrap_or_else(|| format!("initializers[{i}]"));
        let at = format!("initializers[{i}] '{}'", crate::error::escape_controls(&name));
        let init = state_init(spec, source, &at, attitude)
            .map_err(|e| locator.locate(e, &format!("initializers[{i}]")))?;
        actions.push(BodyAction {
            name,
            kind: ActionKind::State(init),
        });
    }
    Ok(actions)
}

/// One state initialization.
pub(super) fn state_init(
    spec: &InitializerSpec,
    source: &str,
    at: &str,
    attitude: &dyn Fn(&str, &str, &AttitudeSpec) -> Result<LeftQuaternion>,
) -> Result<StateInit> {
    let reference = match (&spec.reference, &spec.lvlh, &spec.ned) {
        (Some(frame), None, None) => Reference::Frame(frame.clone()),
        (None, Some(l), None) => Reference::Lvlh {
            vehicle: l.vehicle.clone(),
            planet: l.planet.clone(),
        },
        (None, None, Some(n)) => Reference::Ned {
            planet: n.planet.clone(),
            site: Geodetic {
                latitude: n.latitude_deg.to_radians(),
                longitude: n.longitude_deg.to_radians(),
                altitude: n.altitude,
            },
            shape: match &n.shape {
                None => None,
                Some(ShapeSpec::Named(s)) if s == "wgs84" => Some(PlanetShape::wgs84()),
                Some(ShapeSpec::Named(s)) if s == "spherical" => Some(PlanetShape::Spherical {
                    radius: spherical_radius(&n.planet).ok_or_else(|| {
                        invalid(source, at, &format!("no known radius for planet '{}': give shape = {{ equatorial_radius, flattening = 0.0 }}", n.planet))
                    })?,
                }),
                Some(ShapeSpec::Named(other)) => {
                    return Err(invalid(
                        source,
                        at,
                        &format!("shape must be \"wgs84\", \"spherical\" or {{ equatorial_radius, flattening }}, not \"{other}\""),
                    ))
                }
                Some(ShapeSpec::Ellipsoid {
                    equatorial_radius,
                    flattening,
                }) => Some(located(source, at, PlanetShape::ellipsoid(*equatorial_radius, *flattening))?),
            },
        },
        _ => return Err(invalid(source, at, "give exactly one of reference, lvlh, ned")),
    };
    let v3 = Vector3::from;
    let values = match (spec.position, spec.velocity, &spec.attitude, spec.ang_vel, &spec.elements) {
        (Some(p), Some(v), None, None, None) => StateValues::Translational {
            position: v3(p),
            velocity: v3(v),
        },
        (None, None, Some(a), Some(w), None) => StateValues::Rotational {
            attitude: attitude(source, at, a)?,
            rate: v3(w),
        },
        (Some(p), Some(v), Some(a), Some(w), None) => StateValues::Full {
            position: v3(p),
            velocity: v3(v),
            attitude: attitude(source, at, a)?,
            rate: v3(w),
        },
        (None, None, None, None, Some(e)) => {
            if !matches!(reference, Reference::Frame(_)) {
                return Err(invalid(
                    source,
                    at,
                    "orbital elements are relative to a planet's inertial or planet-fixed frame: give reference, not lvlh or ned",
                ));
            }
            StateValues::Elements {
                set: element_set(e, source, at)?,
                planet_radius: e.planet_radius,
            }
        }
        _ => {
            return Err(invalid(
                source,
                at,
                "give position and velocity (translational), attitude and ang_vel (rotational), all four (full), or elements",
            ))
        }
    };
    Ok(StateInit {
        body: spec.body.clone(),
        subject: spec.frame.clone().unwrap_or_else(|| "composite_body".into()),
        reference,
        values,
    })
}

/// The equatorial radius of a named planet for a spherical shape.
fn spherical_radius(planet: &str) -> Option<f64> {
    crate::env::default_radius(planet)
}

/// The element set of an `elements` table: exactly the fields of its set.
pub(super) fn element_set(e: &ElementsSpec, source: &str, at: &str) -> Result<ElementSet> {
    let at = format!("{at} elements (set {})", e.set);
    let fields: [(&str, Option<f64>); 14] = [
        ("semi_major_axis", e.semi_major_axis),
        ("eccentricity", e.eccentricity),
        ("inclination_deg", e.inclination_deg),
        ("raan_deg", e.raan_deg),
        ("arg_periapsis_deg", e.arg_periapsis_deg),
        ("time_since_periapsis", e.time_since_periapsis),
        ("mean_anomaly_deg", e.mean_anomaly_deg),
        ("semi_latus_rectum", e.semi_latus_rectum),
        ("true_anomaly_deg", e.true_anomaly_deg),
        ("periapsis_altitude", e.periapsis_altitude),
        ("apoapsis_altitude", e.apoapsis_altitude),
        ("arg_latitude_deg", e.arg_latitude_deg),
        ("radius", e.radius),
        ("radial_velocity", e.radial_velocity),
    ];
    let wanted: &[&str] = match e.set {
        1 => &[
            "semi_major_axis",
            "eccentricity",
            "inclination_deg",
            "raan_deg",
            "arg_periapsis_deg",
            "time_since_periapsis",
        ],
        2 => &[
            "semi_major_axis",
            "eccentricity",
            "inclination_deg",
            "raan_deg",
            "arg_periapsis_deg",
            "mean_anomaly_deg",
        ],
        3 => &[
            "semi_latus_rectum",
            "eccentricity",
            "inclination_deg",
            "raan_deg",
            "arg_periapsis_deg",
            "true_anomaly_deg",
        ],
        4 => &[
            "inclination_deg",
            "raan_deg",
            "periapsis_altitude",
            "apoapsis_altitude",
            "arg_periapsis_deg",
            "true_anomaly_deg",
        ],
        5 => &[
            "inclination_deg",
            "raan_deg",
            "periapsis_altitude",
            "apoapsis_altitude",
            "arg_periapsis_deg",
            "time_since_periapsis",
        ],
        6 => &[
            "semi_major_axis",
            "inclination_deg",
            "raan_deg",
            "arg_latitude_deg",
            "radius",
            "radial_velocity",
        ],
        10 => &[
            "semi_major_axis",
            "eccentricity",
            "inclination_deg",
            "true_anomaly_deg",
            "raan_deg",
            "arg_periapsis_deg",
        ],
        11 => &[
            "apoapsis_altitude",
            "periapsis_altitude",
            "inclination_deg",
            "true_anomaly_deg",
            "raan_deg",
            "arg_periapsis_deg",
        ],
        other => {
            return Err(invalid(
                source,
                &at,
                &format!("there is no element set {other} (sets 1, 2, 3, 4, 5, 6, 10, 11)"),
            ))
        }
    };
    let extra: Vec<&str> = fields
        .iter()
        .filter(|(n, v)| v.is_some() && !wanted.contains(n))
        .map(|(n, _)| *n)
        .collect();
    let missing: Vec<&str> = wanted
        .iter()
        .filter(|n| fields.iter().any(|(m, v)| m == *n && v.is_none()))
        .copied()
        .collect();
    if !extra.is_empty() || !missing.is_empty() {
        return Err(invalid(
            source,
            &at,
            &format!(
                "set {} takes exactly {}{}{}",
                e.set,
                wanted.join(", "),
                if missing.is_empty() {
                    String::new()
                } else {
                    format!("; missing: {}", missing.join(", "))
                },
                if extra.is_empty() {
                    String::new()
                } else {
                    format!("; not of this set: {}", extra.join(", "))
                },
            ),
        ));
    }
    let get = |name: &str| -> f64 {
        fields
            .iter()
            .find(|(n, _)| *n == name)
            .and_then(|(_, v)| *v)
            .unwrap_or(f64::NAN)
    };
    let deg = |name: &str| get(name).to_radians();
    let set = match e.set {
        1 => ElementSet::Set1 {
            semi_major_axis: get("semi_major_axis"),
            eccentricity: get("eccentricity"),
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            arg_periapsis: deg("arg_periapsis_deg"),
            time_since_periapsis: get("time_since_periapsis"),
        },
        2 => ElementSet::Set2 {
            semi_major_axis: get("semi_major_axis"),
            eccentricity: get("eccentricity"),
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            arg_periapsis: deg("arg_periapsis_deg"),
            mean_anomaly: deg("mean_anomaly_deg"),
        },
        3 => ElementSet::Set3 {
            semi_latus_rectum: get("semi_latus_rectum"),
            eccentricity: get("eccentricity"),
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            arg_periapsis: deg("arg_periapsis_deg"),
            true_anomaly: deg("true_anomaly_deg"),
        },
        4 => ElementSet::Set4 {
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            periapsis_altitude: get("periapsis_altitude"),
            apoapsis_altitude: get("apoapsis_altitude"),
            arg_periapsis: deg("arg_periapsis_deg"),
            true_anomaly: deg("true_anomaly_deg"),
        },
        5 => ElementSet::Set5 {
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            periapsis_altitude: get("periapsis_altitude"),
            apoapsis_altitude: get("apoapsis_altitude"),
            arg_periapsis: deg("arg_periapsis_deg"),
            time_since_periapsis: get("time_since_periapsis"),
        },
        6 => ElementSet::Set6 {
            semi_major_axis: get("semi_major_axis"),
            inclination: deg("inclination_deg"),
            raan: deg("raan_deg"),
            arg_latitude: deg("arg_latitude_deg"),
            radius: get("radius"),
            radial_velocity: get("radial_velocity"),
        },
        10 => ElementSet::Set10 {
            semi_major_axis: get("semi_major_axis"),
            eccentricity: get("eccentricity"),
            inclination: deg("inclination_deg"),
            true_anomaly: deg("true_anomaly_deg"),
            raan: deg("raan_deg"),
            arg_periapsis: deg("arg_periapsis_deg"),
        },
        _ => ElementSet::Set11 {
            apoapsis_altitude: get("apoapsis_altitude"),
            periapsis_altitude: get("periapsis_altitude"),
            inclination: deg("inclination_deg"),
            true_anomaly: deg("true_anomaly_deg"),
            raan: deg("raan_deg"),
            arg_periapsis: deg("arg_periapsis_deg"),
        },
    };
    Ok(set)
}

/// Core mass properties of a `set_mass` event.
pub(super) fn mass_properties(
    spec: &SetMassSpec,
    source: &str,
    at: &str,
    attitude: &dyn Fn(&str, &str, &AttitudeSpec) -> Result<LeftQuaternion>,
) -> Result<MassProperties> {
    let what = || at.to_string();
    let inertia = match (spec.inertia, spec.principal_moments) {
        (Some(m), None) => located(
            source,
            at,
            InertiaTensor::new(Matrix3::from_row_slice(&m.concat()), what),
        )?,
        (None, Some(p)) => located(
            source,
            at,
            InertiaTensor::new(Matrix3::from_diagonal(&Vector3::from(p)), what),
        )?,
        _ => {
            return Err(invalid(
                source,
                at,
                "give exactly one of inertia or principal_moments",
            ))
        }
    };
    let t_sb = match &spec.body_axes {
        Some(a) => attitude(source, at, a)?.matrix(),
        None => Matrix3::identity(),
    };
    located(
        source,
        at,
        MassProperties::new(spec.mass, Vector3::from(spec.center_of_mass), t_sb, inertia, what),
    )
}
