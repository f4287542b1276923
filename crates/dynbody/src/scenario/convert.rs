//! The conversions of specs into engine values that need no World: attitudes, state
//! initializations (`[[initializers]]`, `initialize` events and actions), element sets,
//! mass properties, attachment geometry. Errors follow the spec's [`Origin`].

use super::locate::Locator;
use super::origin::Origin;
use super::schema::*;
use crate::actions::{
    ActionKind, BodyAction, ElementsVelocity, GivenItems, Reference, StateInit, StateValues,
};
use crate::body::OwnedGeometry;
use crate::derived::{Geodetic, PlanetShape};
use crate::error::{Error, Result};
use crate::mass::MassProperties;
use crate::math::{EulerSequence, InertiaTensor, LeftQuaternion, Matrix3, Pose, Vector3};
use crate::orbit::ElementSet;

pub(super) fn v3(a: [f64; 3]) -> Vector3 {
    Vector3::from(a)
}

pub(super) fn m3(rows: [[f64; 3]; 3]) -> Matrix3 {
    Matrix3::from_row_slice(&rows.concat())
}

/// Wraps an engine error with the location `at` (see [`Origin`]).
pub(super) fn located<T>(source: Origin<'_>, at: &str, r: Result<T>) -> Result<T> {
    r.map_err(|e| source.wrap(at, e))
}

/// The entry `at` breaks `rule` (see [`Origin`]).
pub(super) fn invalid(source: Origin<'_>, at: &str, rule: &str) -> Error {
    source.rule(at, rule)
}

/// The attitude of an [`AttitudeSpec`]: exactly one form.
pub(super) fn attitude(source: Origin<'_>, at: &str, a: &AttitudeSpec) -> Result<LeftQuaternion> {
    let euler = a.euler_sequence.is_some() || a.euler_angles_deg.is_some();
    let forms = [
        a.quaternion.is_some(),
        a.right_quaternion.is_some(),
        a.matrix.is_some(),
        euler,
    ];
    if forms.iter().filter(|f| **f).count() != 1 {
        return Err(invalid(source, at, "give exactly one of quaternion, right_quaternion, matrix, or euler_sequence with euler_angles_deg"));
    }
    let what = || at.to_string();
    if let Some(q) = a.quaternion {
        return located(source, at, LeftQuaternion::from_scalar_first(q, what));
    }
    if let Some(q) = a.right_quaternion {
        return located(source, at, LeftQuaternion::from_right_scalar_first(q, what));
    }
    if let Some(m) = a.matrix {
        return located(source, at, LeftQuaternion::from_matrix(&m3(m), what));
    }
    let (Some(seq), Some(angles)) = (&a.euler_sequence, a.euler_angles_deg) else {
        return Err(invalid(
            source,
            at,
            "euler_sequence and euler_angles_deg go together",
        ));
    };
    let seq: EulerSequence = located(source, at, seq.parse())?;
    let t = located(source, at, seq.try_to_matrix(angles.map(f64::to_radians), what))?;
    Ok(LeftQuaternion::from_matrix_unchecked(&t))
}

/// The geometry of an attachment entry: mated points, or a pose.
pub(super) fn owned_geometry(source: Origin<'_>, at: &str, a: &AttachmentSpec) -> Result<OwnedGeometry> {
    match (&a.child_point, &a.parent_point, a.position) {
        (Some(c), Some(p), None) if a.orientation.is_none() => Ok(OwnedGeometry::Points {
            child_point: c.clone(),
            parent_point: p.clone(),
        }),
        (None, None, Some(position)) => {
            let q = match &a.orientation {
                Some(o) => attitude(source, at, o)?,
                None => LeftQuaternion::identity(),
            };
            Ok(OwnedGeometry::Pose(located(
                source,
                at,
                Pose::from_quaternion(v3(position), &q, || at.to_string()),
            )?))
        }
        _ => Err(invalid(
            source,
            at,
            "give child_point and parent_point, or position (with an optional orientation)",
        )),
    }
}

/// The body actions of the `[[initializers]]` table.
pub(super) fn initializer_actions(
    specs: &[InitializerSpec],
    source: Origin<'_>,
    locator: &Locator<'_>,
) -> Result<Vec<BodyAction>> {
    let mut actions = Vec::with_capacity(specs.len());
    for (i, spec) in specs.iter().enumerate() {
        let name = spec.name.clone().unwrap_or_else(|| format!("initializers[{i}]"));
        let at = format!("initializers[{i}] '{}'", crate::error::escape_controls(&name));
        let init =
            state_init(spec, source, &at).map_err(|e| locator.locate(e, &format!("initializers[{i}]")))?;
        actions.push(BodyAction {
            name,
            kind: ActionKind::State(init),
        });
    }
    Ok(actions)
}

/// The planet shape of a `ned` table (`None`: the planet's default).
fn ned_shape(n: &NedSpec, source: Origin<'_>, at: &str) -> Result<Option<PlanetShape>> {
    Ok(match &n.shape {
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
                &format!("shape must be \"wgs84\", \"spherical\", a radius (m) or {{ equatorial_radius, flattening }}, not \"{other}\""),
            ))
        }
        Some(ShapeSpec::Radius(radius)) => Some(located(source, at, PlanetShape::spherical(*radius))?),
        Some(ShapeSpec::Ellipsoid {
            equatorial_radius,
            flattening,
        }) => Some(located(source, at, PlanetShape::ellipsoid(*equatorial_radius, *flattening))?),
    })
}

/// One state initialization.
pub(super) fn state_init(spec: &InitializerSpec, source: Origin<'_>, at: &str) -> Result<StateInit> {
    let reference = match (&spec.reference, &spec.lvlh, &spec.ned) {
        (Some(frame), None, None) => Reference::Frame(frame.clone()),
        (None, Some(l), None) => Reference::Lvlh {
            vehicle: l.vehicle.clone(),
            planet: l.planet.clone(),
            curvilinear: l.curvilinear.unwrap_or(false),
            point: l.point.clone(),
        },
        (None, None, Some(n)) => {
            let shape = ned_shape(n, source, at)?;
            match (&n.vehicle, n.latitude_deg, n.longitude_deg, n.altitude) {
                (None, Some(latitude), Some(longitude), Some(altitude)) => Reference::Ned {
                    planet: n.planet.clone(),
                    site: Geodetic {
                        latitude: latitude.to_radians(),
                        longitude: longitude.to_radians(),
                        altitude,
                    },
                    shape,
                },
                (Some(vehicle), None, None, None) => Reference::VehicleNed {
                    vehicle: vehicle.clone(),
                    planet: n.planet.clone(),
                    shape,
                },
                _ => {
                    return Err(invalid(
                        source,
                        at,
                        "ned names a site (latitude_deg, longitude_deg, altitude) or a vehicle, not both",
                    ))
                }
            }
        }
        _ => return Err(invalid(source, at, "give exactly one of reference, lvlh, ned")),
    };
    let v3 = Vector3::from;
    let values = match &spec.elements {
        None => {
            let given = GivenItems {
                position: spec.position.map(v3),
                velocity: spec.velocity.map(v3),
                attitude: spec
                    .attitude
                    .as_ref()
                    .map(|a| attitude(source, at, a))
                    .transpose()?,
                rate: spec.ang_vel.map(v3),
            };
            if given.items().is_empty() {
                return Err(invalid(
                    source,
                    at,
                    "give any of position, velocity, attitude, ang_vel (the items set; the others keep the subject's state), or elements",
                ));
            }
            StateValues::Items(given)
        }
        Some(e) => {
            if spec.position.is_some()
                || spec.velocity.is_some()
                || spec.attitude.is_some()
                || spec.ang_vel.is_some()
            {
                return Err(invalid(
                    source,
                    at,
                    "elements give the position and velocity: give them without position, velocity, attitude or ang_vel (another initializer can set the attitude)",
                ));
            }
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
                velocity: match &e.velocity {
                    Some(name) => located(
                        source,
                        &format!("{at}.elements.velocity"),
                        ElementsVelocity::from_name(name),
                    )?,
                    None => ElementsVelocity::default(),
                },
            }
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
pub(super) fn element_set(e: &ElementsSpec, source: Origin<'_>, at: &str) -> Result<ElementSet> {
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

/// The mass-property fields shared by `[[bodies]]` and `set_mass` (one inertia form, at
/// most one body-axes orientation).
pub(super) struct MassFields<'a> {
    /// kg.
    pub mass: f64,
    /// Structural frame, m.
    pub center_of_mass: [f64; 3],
    /// About the CoM, body axes, kg·m².
    pub inertia: Option<[[f64; 3]; 3]>,
    /// Principal moments, kg·m².
    pub principal_moments: Option<[f64; 3]>,
    /// The principal axes relative to the body axes (with `principal_moments`).
    pub principal_axes: Option<&'a AttitudeSpec>,
    /// About the structural origin, structural axes, kg·m².
    pub inertia_about_structure_origin: Option<[[f64; 3]; 3]>,
    /// `T_struct_body`.
    pub body_axes: Option<&'a AttitudeSpec>,
    /// Accept principal moments that break the triangle inequality.
    pub allow_nonphysical_inertia: bool,
}

impl<'a> MassFields<'a> {
    /// The fields of a `[[bodies]]` entry.
    pub(super) fn of_body(b: &'a BodySpec) -> Self {
        Self {
            mass: b.mass,
            center_of_mass: b.center_of_mass,
            inertia: b.inertia,
            principal_moments: b.principal_moments,
            principal_axes: b.principal_axes.as_ref(),
            inertia_about_structure_origin: b.inertia_about_structure_origin,
            body_axes: b.body_axes.as_ref(),
            allow_nonphysical_inertia: b.allow_nonphysical_inertia.unwrap_or(false),
        }
    }

    /// The fields of a `set_mass` event or action.
    pub(super) fn of_set_mass(s: &'a SetMassSpec) -> Self {
        Self {
            mass: s.mass,
            center_of_mass: s.center_of_mass,
            inertia: s.inertia,
            principal_moments: s.principal_moments,
            principal_axes: s.principal_axes.as_ref(),
            inertia_about_structure_origin: s.inertia_about_structure_origin,
            body_axes: s.body_axes.as_ref(),
            allow_nonphysical_inertia: s.allow_nonphysical_inertia.unwrap_or(false),
        }
    }
}

/// The principal moments, checked finite.
fn check_finite_moments(moments: [f64; 3], what: impl Fn() -> String) -> Result<()> {
    Error::check_finite(what, &moments)
}

/// Core mass properties: `inertia` (about the CoM, body axes), `principal_moments` (with
/// optional `principal_axes`: `I = Tᵀ diag(moments) T`, T = T_body_principal) or
/// `inertia_about_structure_origin` (shifted to the CoM by the parallel-axis theorem and
/// rotated into body axes, [`MassProperties::from_inertia_about_structure_origin`]).
pub(super) fn core_properties(source: Origin<'_>, at: &str, m: &MassFields<'_>) -> Result<MassProperties> {
    let what = || at.to_string();
    let t_sb = match m.body_axes {
        Some(a) => attitude(source, at, a)?.matrix(),
        None => Matrix3::identity(),
    };
    if m.principal_axes.is_some() && m.principal_moments.is_none() {
        return Err(invalid(
            source,
            at,
            "principal_axes is only used together with principal_moments",
        ));
    }
    let triangle = !m.allow_nonphysical_inertia;
    let inertia = match (m.inertia, m.principal_moments, m.inertia_about_structure_origin) {
        (Some(i), None, None) => located(source, at, InertiaTensor::with_triangle_check(m3(i), what, triangle))?,
        (None, Some(p), None) => {
            located(source, at, check_finite_moments(p, what))?;
            let diagonal = Matrix3::from_diagonal(&v3(p));
            // I = Tᵀ diag(moments) T, T = T_body_principal (as InertiaTensor::from_principal).
            let tensor = match m.principal_axes {
                None => diagonal,
                Some(axes) => {
                    let t = attitude(source, at, axes)?.matrix();
                    t.transpose() * diagonal * t
                }
            };
            located(source, at, InertiaTensor::with_triangle_check(tensor, what, triangle))?
        }
        (None, None, Some(_)) if m.allow_nonphysical_inertia => {
            return Err(invalid(
                source,
                at,
                "allow_nonphysical_inertia applies to inertia or principal_moments, not inertia_about_structure_origin",
            ))
        }
        (None, None, Some(origin)) => {
            return located(
                source,
                at,
                MassProperties::from_inertia_about_structure_origin(
                    m.mass,
                    v3(m.center_of_mass),
                    t_sb,
                    m3(origin),
                    what,
                ),
            )
        }
        _ => {
            return Err(invalid(
                source,
                at,
                "give exactly one of inertia, principal_moments, inertia_about_structure_origin",
            ))
        }
    };
    located(
        source,
        at,
        MassProperties::new(m.mass, v3(m.center_of_mass), t_sb, inertia, what),
    )
}
