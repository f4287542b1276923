//! The TOML scenario schema, version 1 (serde; every table rejects unknown keys).
//!
//! Units: SI; angles in degrees only in fields named `*_deg`. Times in seconds from the
//! start of the run. See `docs/scenarios.md` for a commented example.

use serde::Deserialize;

/// A whole scenario file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Run settings.
    pub simulation: SimulationSpec,
    /// Planets, ephemeris and planetary frames (absent: no planets).
    pub environment: Option<EnvironmentFileSpec>,
    /// Reference frames that are not body frames, parents before children.
    #[serde(default)]
    pub frames: Vec<FrameSpec>,
    /// DynBodies.
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// Initialization-time attachments, applied in order after all bodies exist.
    #[serde(default)]
    pub attachments: Vec<AttachmentSpec>,
    /// Initial states, applied in order, then propagated.
    #[serde(default)]
    pub states: Vec<StateSpec>,
    /// Loads, all starting at the given value.
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// Aerodynamic drag models, evaluated at every integrator stage.
    #[serde(default)]
    pub drag: Vec<DragSpec>,
    /// Solar radiation pressure models, evaluated at every integrator stage.
    #[serde(default)]
    pub solar_radiation: Vec<SolarRadiationSpec>,
    /// Reaction wheels.
    #[serde(default)]
    pub reaction_wheels: Vec<ReactionWheelSpec>,
    /// Timed events.
    #[serde(default)]
    pub events: Vec<EventSpec>,
    /// What to record.
    pub recording: Option<RecordingSpec>,
    /// Distance-triggered integration-frame switches.
    #[serde(default)]
    pub frame_switches: Vec<FrameSwitchSpec>,
    /// Actions fired once when a condition first holds after a step.
    #[serde(default)]
    pub triggers: Vec<TriggerSpec>,
    /// State initializations relative to any frame, an LVLH or NED frame, or by orbital
    /// elements (JEOD body actions), applied after `attachments` and `states` in staged
    /// passes: the order they are listed in does not matter.
    #[serde(default)]
    pub initializers: Vec<InitializerSpec>,
}

/// `[[triggers]]`: `when` a distance condition first holds (checked after every step), do
/// `then` (any event action: attach, detach, switch_frame, initialize, set_mass, set_load,
/// set_state, set_gravity, attach_to_frame, detach_from_frame) once.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TriggerSpec {
    /// Name in errors and reports (default `triggers[k]`).
    pub name: Option<String>,
    /// The condition.
    pub when: DistanceConditionSpec,
    /// The action (an `[[events]]` entry without `time`).
    pub then: EventSpec,
}

/// `{ frame = "chaser.probe", reference = "target.dock", below = 0.5 }` (or `above`): the
/// distance between the two frames' origins, m.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistanceConditionSpec {
    /// One frame.
    pub frame: String,
    /// The other.
    pub reference: String,
    /// Fires when the distance is below this, m.
    pub below: Option<f64>,
    /// Fires when the distance is above this, m.
    pub above: Option<f64>,
}

/// `[[initializers]]`: the state of a body frame relative to a reference (JEOD
/// `DynBodyInit*`). Give exactly one reference (`reference`, `lvlh` or `ned`) and the values:
/// any non-empty subset of `position`, `velocity`, `attitude`, `ang_vel` (JEOD's
/// `set_items`; the others keep the subject's state), or `elements` (with a planet's
/// inertial or planet-fixed frame as `reference`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitializerSpec {
    /// Name in errors and reports (default `initializers[k]`).
    pub name: Option<String>,
    /// The body whose tree is set.
    pub body: String,
    /// The subject body frame (short or full name; default `"composite_body"`).
    pub frame: Option<String>,
    /// A reference frame by name.
    pub reference: Option<String>,
    /// The LVLH frame of a vehicle: `{ vehicle = "...", planet = "Earth" }`.
    pub lvlh: Option<LvlhSpec>,
    /// The NED frame of a geodetic site.
    pub ned: Option<NedSpec>,
    /// Position, m, reference axes.
    pub position: Option<[f64; 3]>,
    /// Velocity, m/s, as seen in the reference frame.
    pub velocity: Option<[f64; 3]>,
    /// Attitude relative to the reference.
    pub attitude: Option<AttitudeSpec>,
    /// Angular velocity relative to the reference, rad/s, the subject's axes.
    pub ang_vel: Option<[f64; 3]>,
    /// Orbital elements.
    pub elements: Option<ElementsSpec>,
}

/// A body action (JEOD's `BodyAction`) of `World.apply_actions`: exactly one of
/// `initialize` (an `[[initializers]]` entry), `attach` (an `[[attachments]]` entry) or
/// `set_mass` (the `set_mass` event). Mass changes apply first, then attachments, then the
/// state initializations in passes until every reference has the state it needs.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyActionSpec {
    /// Name in errors and the report (default: the initializer's name, else `actions[k]`).
    pub name: Option<String>,
    /// A state initialization relative to a reference.
    pub initialize: Option<InitializerSpec>,
    /// An initialization-time attachment.
    pub attach: Option<AttachmentSpec>,
    /// Core mass properties of a body.
    pub set_mass: Option<SetMassSpec>,
}

/// `{ vehicle = "...", planet = "Earth" }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LvlhSpec {
    /// The vehicle whose LVLH frame it is.
    pub vehicle: String,
    /// The planet it orbits.
    pub planet: String,
    /// The position and velocity (and attitude) are JEOD's circular curvilinear LVLH
    /// coordinates: arc length along the reference circle, cross-track, height below it
    /// (default false: rectilinear).
    pub curvilinear: Option<bool>,
    /// The LVLH origin: this frame of the vehicle (a vehicle point such as `"dock"`, or
    /// `"structure"`) instead of its composite CoM (default).
    pub point: Option<String>,
}

/// `{ planet = "Earth", latitude_deg, longitude_deg, altitude, shape }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NedSpec {
    /// The planet (with a planet-fixed frame).
    pub planet: String,
    /// Geodetic latitude of the site, degrees.
    pub latitude_deg: Option<f64>,
    /// Longitude of the site, degrees east.
    pub longitude_deg: Option<f64>,
    /// Altitude of the site above the planet's surface, m.
    pub altitude: Option<f64>,
    /// Instead of a site: the NED frame that moves with this vehicle (origin at its
    /// composite CoM, axes at its geodetic sub-point).
    pub vehicle: Option<String>,
    /// `"wgs84"` (the Earth's default), `"spherical"` (the default elsewhere), a sphere's
    /// radius in m, or `{ equatorial_radius, flattening }`.
    pub shape: Option<ShapeSpec>,
}

/// A planet shape.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ShapeSpec {
    /// `"wgs84"` or `"spherical"`.
    Named(String),
    /// A sphere of this radius, m.
    Radius(f64),
    /// An ellipsoid.
    Ellipsoid {
        /// m.
        equatorial_radius: f64,
        /// 0 for a sphere.
        flattening: f64,
    },
}

/// `elements = { set = 2, semi_major_axis = .., eccentricity = .., inclination_deg = .., ... }`:
/// JEOD's element sets and their inputs (angles in degrees, lengths in m, times in s):
/// 1: `semi_major_axis, eccentricity, inclination_deg, raan_deg, arg_periapsis_deg,
/// time_since_periapsis`; 2: the same with `mean_anomaly_deg`; 3: `semi_latus_rectum,
/// eccentricity, inclination_deg, raan_deg, arg_periapsis_deg, true_anomaly_deg`; 4:
/// `inclination_deg, raan_deg, periapsis_altitude, apoapsis_altitude, arg_periapsis_deg,
/// true_anomaly_deg`; 5: set 4 with `time_since_periapsis`; 6: `semi_major_axis,
/// inclination_deg, raan_deg, arg_latitude_deg, radius, radial_velocity`; 10:
/// `semi_major_axis, eccentricity, inclination_deg, true_anomaly_deg, raan_deg,
/// arg_periapsis_deg`; 11: `apoapsis_altitude, periapsis_altitude, inclination_deg,
/// true_anomaly_deg, raan_deg, arg_periapsis_deg`. Altitudes are above `planet_radius`
/// (default: the planet's equatorial radius).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementsSpec {
    /// 1–6, 10 or 11.
    pub set: u8,
    /// m.
    pub semi_major_axis: Option<f64>,
    /// —.
    pub eccentricity: Option<f64>,
    /// Degrees.
    pub inclination_deg: Option<f64>,
    /// Right ascension of the ascending node, degrees.
    pub raan_deg: Option<f64>,
    /// Degrees.
    pub arg_periapsis_deg: Option<f64>,
    /// s.
    pub time_since_periapsis: Option<f64>,
    /// Degrees.
    pub mean_anomaly_deg: Option<f64>,
    /// m.
    pub semi_latus_rectum: Option<f64>,
    /// Degrees.
    pub true_anomaly_deg: Option<f64>,
    /// m above `planet_radius`.
    pub periapsis_altitude: Option<f64>,
    /// m above `planet_radius`.
    pub apoapsis_altitude: Option<f64>,
    /// Argument of latitude ω + ν, degrees.
    pub arg_latitude_deg: Option<f64>,
    /// Orbital radius, m.
    pub radius: Option<f64>,
    /// Radial velocity, m/s.
    pub radial_velocity: Option<f64>,
    /// The radius altitudes are measured from, m.
    pub planet_radius: Option<f64>,
    /// Relative to a planet-fixed frame: `"inertial"` (default, JEOD's: an inertial orbit
    /// expressed in the planet-fixed axes, no ω × r) or `"relative"` (the state relative to
    /// the rotating frame).
    pub velocity: Option<String>,
}

/// `[environment]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentFileSpec {
    /// JPL SPK file (types 2/3), e.g. `"de421.bsp"`: a path (relative to the scenario file)
    /// or a file name found in a directory of `$DYNBODY_DATA_PATH`. Absent: planets at fixed
    /// positions.
    pub ephemeris: Option<String>,
    /// Seconds between recomputations of the slow Earth-orientation terms (default 60).
    pub orientation_update_interval: Option<f64>,
    /// The planets.
    #[serde(default)]
    pub planets: Vec<PlanetFileSpec>,
}

/// `[[environment.planets]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanetFileSpec {
    /// NAIF name (`"Sun"`, `"Earth"`, `"Moon"`, `"Mars"`, …) or, without an ephemeris, any name.
    pub name: String,
    /// GM, m³/s² (default: the field's, else DE421's).
    pub mu: Option<f64>,
    /// Spherical-harmonic field: a shipped table (`"earth_egm2008_36x36"`,
    /// `"earth_jgm3_36x36"`, `"moon_grgm1200a_36x36"`), or a table / ICGEM `.gfc` file.
    pub gravity_field: Option<String>,
    /// `"iau2006"` (Earth default; `"iau76_80"` with `conventions = "jeod"`), `"iau76_80"`
    /// (IAU 1976 precession, IAU 1980 nutation, GAST: JEOD's RNP), `"rotation_angle_only"`,
    /// `"iau_moon"` (Moon default), `"none"`.
    pub rotation: Option<String>,
    /// IERS `finals2000A.all` for the Earth's polar motion, UT1 and pole offsets.
    pub eop: Option<String>,
    /// Use the table's polar motion (default true; needs `eop`).
    pub polar_motion: Option<bool>,
    /// Use the table's celestial-pole offsets (default true, false with `conventions =
    /// "jeod"`; needs `eop`).
    pub pole_offsets: Option<bool>,
    /// The `"iau76_80"` model's equation of the equinoxes: `"iau1994"` (default, with the
    /// complementary terms) or `"iau1982"` (`Δψ cos ε`, JEOD's; the default with
    /// `conventions = "jeod"`).
    pub equation_of_equinoxes: Option<String>,
    /// Fixed position relative to the barycentre, m (without an ephemeris; default origin).
    pub position: Option<[f64; 3]>,
}

/// `{ source = "Earth", degree = 8, order = 8, gradient = true }`: one gravity control.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravityControlSpec {
    /// The planet.
    pub source: String,
    /// Default true.
    pub active: Option<bool>,
    /// Point mass only (default false).
    pub spherical: Option<bool>,
    /// Degree (default: the field's maximum; 0 without a field).
    pub degree: Option<usize>,
    /// Order (default: the degree).
    pub order: Option<usize>,
    /// Compute the gravity gradient (default false; needed by gravity-gradient torque).
    pub gradient: Option<bool>,
}

/// A gravity-control change event: `{ body = "...", source = "Earth", active = false }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetGravitySpec {
    /// The body.
    pub body: String,
    /// The planet (the body's control of it is replaced).
    pub source: String,
    /// Default true.
    pub active: Option<bool>,
    /// Point mass only (default false).
    pub spherical: Option<bool>,
    /// Degree (default: the field's maximum).
    pub degree: Option<usize>,
    /// Order (default: the degree).
    pub order: Option<usize>,
    /// Compute the gravity gradient (default false).
    pub gradient: Option<bool>,
}

/// A timed integration-frame switch: `{ body = "...", frame = "Moon.inertial" }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwitchFrameSpec {
    /// The body (its whole tree switches).
    pub body: String,
    /// The new (inertial) integration frame.
    pub frame: String,
}

/// `[[frame_switches]]`: switch when the body comes within (or goes beyond) a distance.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameSwitchSpec {
    /// The body.
    pub body: String,
    /// The new integration frame.
    pub frame: String,
    /// Measure the distance from this frame's origin (default: `frame`).
    pub reference: Option<String>,
    /// Distance, m.
    pub distance: f64,
    /// `"approach"` (default) or `"departure"`.
    pub when: Option<String>,
}

/// `[simulation]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Start epoch, e.g. `"2026-12-12T00:00:00 UTC"` (default J2000 TT).
    pub epoch: Option<String>,
    /// Run length, s.
    pub duration: f64,
    /// Integration step, s.
    pub step: f64,
    /// Integrator name (default `"rk4"`).
    pub integrator: Option<String>,
    /// Gravity hook (default none).
    pub gravity: Option<GravitySpec>,
    /// Stop the run when a body's composite CoM goes below an installed planet's reference
    /// surface (default true).
    pub surface_check: Option<bool>,
    /// `"exact"` (default: a step is shortened to end on an event's time) or `"step_grid"`
    /// (an event applies at the first step boundary at or after its time, as JEOD's timed
    /// actions do).
    pub event_timing: Option<String>,
    /// How the Runge–Kutta integrators integrate the attitude: `"lie_group"` (default: on
    /// the rotation group, exact at a constant rate, as JEOD) or `"components"` (the
    /// quaternion components, normalized after each step).
    pub attitude_integration: Option<String>,
    /// `"per_stage"` (default: the stages see the planets at their own times) or
    /// `"per_step"` (held at the step's start, as JEOD).
    pub ephemeris_update: Option<String>,
    /// How a UTC epoch before 1972 is read: `"erfa"` (default: the official UTC of the
    /// time, ERFA's `dat`) or `"jeod"` (TAI − UTC = 10 s, JEOD's table).
    pub utc_before_1972: Option<String>,
    /// `"error"` (default: a detach event of a body that is not attached stops the run) or
    /// `"warn"` (it is recorded in the simulation's warnings and does nothing, as JEOD with
    /// `terminate_on_error = false`).
    pub on_invalid_event: Option<String>,
    /// `"default"` or `"jeod"`: sets every JEOD-versus-default choice at once (see
    /// `docs/conventions.md`); an explicit key wins.
    pub conventions: Option<String>,
}

/// `gravity = { kind = "none" | "uniform" | "point_mass", ... }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "snake_case")]
pub enum GravitySpec {
    /// Empty space.
    None,
    /// Uniform field, m/s², integration-frame axes.
    Uniform {
        /// The acceleration.
        acceleration: [f64; 3],
    },
    /// Point mass at each integration frame's origin.
    PointMass {
        /// GM, m³/s².
        mu: f64,
    },
}

/// An attitude: exactly one of the forms.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AttitudeSpec {
    /// Left quaternion, scalar first.
    pub quaternion: Option<[f64; 4]>,
    /// Right quaternion (conjugate of the left), scalar first.
    pub right_quaternion: Option<[f64; 4]>,
    /// Transformation matrix `T_parent_this`, rows.
    pub matrix: Option<[[f64; 3]; 3]>,
    /// Euler transformation sequence, e.g. `"yaw_pitch_roll"`.
    pub euler_sequence: Option<String>,
    /// Euler angles in degrees, in the order of the sequence.
    pub euler_angles_deg: Option<[f64; 3]>,
}

/// `[[frames]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrameSpec {
    /// Unique name.
    pub name: String,
    /// Parent frame (absent: a root).
    pub parent: Option<String>,
    /// Inertial frame?
    #[serde(default)]
    pub inertial: bool,
    /// Position relative to the parent, m, parent axes.
    pub position: Option<[f64; 3]>,
    /// Velocity relative to the parent, m/s, parent axes.
    pub velocity: Option<[f64; 3]>,
    /// Attitude relative to the parent.
    pub attitude: Option<AttitudeSpec>,
    /// Angular velocity relative to the parent, rad/s, this frame's axes.
    pub ang_vel: Option<[f64; 3]>,
}

/// `[[bodies]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Unique name.
    pub name: String,
    /// Inertial integration frame.
    pub integration_frame: String,
    /// `"composite_body"` (default) or `"structure"`.
    pub integrated: Option<String>,
    /// Default true.
    pub translational_dynamics: Option<bool>,
    /// Default true.
    pub rotational_dynamics: Option<bool>,
    /// Default false.
    pub compute_point_derivatives: Option<bool>,
    /// Mass, kg.
    pub mass: f64,
    /// CoM in the structural frame, m.
    pub center_of_mass: [f64; 3],
    /// Inertia about the CoM in body axes, kg·m², rows (tensor form).
    pub inertia: Option<[[f64; 3]; 3]>,
    /// Or principal moments, kg·m².
    pub principal_moments: Option<[f64; 3]>,
    /// With `principal_moments`: the principal axes relative to the body axes
    /// (`T_body_principal`; default aligned).
    pub principal_axes: Option<AttitudeSpec>,
    /// Or the inertia about the structural origin in structural axes, kg·m², rows (shifted
    /// to the CoM by the parallel-axis theorem).
    pub inertia_about_structure_origin: Option<[[f64; 3]; 3]>,
    /// Body axes relative to structure (`T_struct_body`; default aligned).
    pub body_axes: Option<AttitudeSpec>,
    /// Accept an inertia whose principal moments break the triangle inequality (no mass
    /// distribution has them; JEOD does not check): default false.
    pub allow_nonphysical_inertia: Option<bool>,
    /// Mass points.
    #[serde(default)]
    pub points: Vec<PointSpec>,
    /// Gravity controls (needs `[environment]`).
    #[serde(default)]
    pub gravity: Vec<GravityControlSpec>,
    /// Gravity-gradient torque (default false; needs a control with `gradient = true`).
    pub gravity_gradient_torque: Option<bool>,
}

/// `[[bodies.points]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSpec {
    /// Unique within the body.
    pub name: String,
    /// Position in the structural frame, m.
    pub position: [f64; 3],
    /// Orientation `T_struct_point` (default aligned).
    pub orientation: Option<AttitudeSpec>,
    /// Register as a vehicle point (a body frame `<body>.<point>`; default true).
    pub vehicle_point: Option<bool>,
}

/// `[[attachments]]` (initialization time).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AttachmentSpec {
    /// Child body.
    pub child: String,
    /// Parent body.
    pub parent: String,
    /// Mated points (both or neither).
    pub child_point: Option<String>,
    /// Mated points (both or neither).
    pub parent_point: Option<String>,
    /// Or an explicit pose: child structure origin in the parent structure, m.
    pub position: Option<[f64; 3]>,
    /// Explicit pose orientation (`T_parent_structure_child_structure`).
    pub orientation: Option<AttitudeSpec>,
}

/// `[[states]]` and the state part of events.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateSpec {
    /// Body whose tree is set.
    pub body: String,
    /// Body frame: a full frame name or a short one (`"composite_body"`, `"structure"`,
    /// `"core_body"`, a point name) of `body`.
    pub frame: String,
    /// Position relative to the integration frame, m.
    pub position: Option<[f64; 3]>,
    /// Velocity, m/s.
    pub velocity: Option<[f64; 3]>,
    /// Attitude relative to the integration frame.
    pub attitude: Option<AttitudeSpec>,
    /// Angular velocity, rad/s, the frame's axes.
    pub ang_vel: Option<[f64; 3]>,
}

/// `[[loads]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadSpec {
    /// Owning body.
    pub body: String,
    /// Unique within the body.
    pub name: String,
    /// `"effector"`, `"environmental"`, `"non_transmitted"`.
    pub category: String,
    /// A force, N, structural frame (through the composite CoM).
    pub force: Option<[f64; 3]>,
    /// A torque, N·m, structural frame.
    pub torque: Option<[f64; 3]>,
    /// With `force` (and optionally `torque`): a wrench applied at this point, m, structural frame.
    pub point: Option<[f64; 3]>,
    /// Default true.
    pub active: Option<bool>,
}

/// `[[drag]]`: aerodynamic drag of a body in a planet's co-rotating atmosphere, evaluated at
/// every integrator stage: a cannonball (`area`, `drag_coefficient`) or flat `plates`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragSpec {
    /// The body.
    pub body: String,
    /// Unique among the body's loads and models.
    pub name: String,
    /// The planet whose atmosphere it is (default `"Earth"`).
    pub planet: Option<String>,
    /// `"exponential"` (Vallado's table; the default).
    pub atmosphere: Option<String>,
    /// `"environmental"` (default), `"effector"` or `"non_transmitted"`.
    pub category: Option<String>,
    /// Cannonball: area, m².
    pub area: Option<f64>,
    /// Cannonball: drag coefficient.
    pub drag_coefficient: Option<f64>,
    /// Flat plates instead of a cannonball.
    pub plates: Option<Vec<PlateSpec>>,
    /// Default true.
    pub active: Option<bool>,
}

/// `[[solar_radiation]]`: solar radiation pressure on a body, shadowed by the `occulters`
/// (conical umbra and penumbra), evaluated at every integrator stage: a cannonball (`area`,
/// `coefficient`) or flat `plates`. Needs the Sun among the planets.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolarRadiationSpec {
    /// The body.
    pub body: String,
    /// Unique among the body's loads and models.
    pub name: String,
    /// The occulting bodies (default: the Earth and the Moon, those installed).
    pub occulters: Option<Vec<String>>,
    /// `"environmental"` (default), `"effector"` or `"non_transmitted"`.
    pub category: Option<String>,
    /// Cannonball: area, m².
    pub area: Option<f64>,
    /// Cannonball: radiation pressure coefficient C_R (1 absorbing … 2 mirror).
    pub coefficient: Option<f64>,
    /// Flat plates instead of a cannonball.
    pub plates: Option<Vec<ReflectingPlateSpec>>,
    /// Default true.
    pub active: Option<bool>,
}

/// `[[reaction_wheels]]`: a reaction wheel on a body, its spin momentum integrated with the
/// state.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReactionWheelSpec {
    /// The body.
    pub body: String,
    /// Unique among the body's wheels.
    pub name: String,
    /// Spin axis, unit, structural frame.
    pub axis: [f64; 3],
    /// Spin inertia about the axis, kg·m² (part of the body's inertia).
    pub spin_inertia: f64,
    /// Largest motor torque, N·m (default none).
    pub max_torque: Option<f64>,
    /// Largest speed relative to the body, rad/s (default none).
    pub max_speed: Option<f64>,
    /// Initial speed relative to the body, rad/s (default 0).
    pub speed: Option<f64>,
    /// Initial torque command, N·m (default 0).
    pub torque: Option<f64>,
}

/// `set_wheel_torque = { body, name, torque }`: a wheel's motor torque command.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetWheelTorqueSpec {
    /// The body.
    pub body: String,
    /// The wheel.
    pub name: String,
    /// N·m.
    pub torque: f64,
}

/// `set_model = { body, name, active }`: switch a load model (drag, radiation) on or off.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetModelSpec {
    /// The body.
    pub body: String,
    /// The model.
    pub name: String,
    /// On or off.
    pub active: bool,
}

/// One flat plate of a `[[solar_radiation]]` model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReflectingPlateSpec {
    /// Area, m².
    pub area: f64,
    /// Outward unit normal, structural frame.
    pub normal: [f64; 3],
    /// Specular reflectivity.
    pub specular: f64,
    /// Diffuse reflectivity.
    pub diffuse: f64,
    /// Centre of pressure, m, structural frame.
    pub center_of_pressure: [f64; 3],
}

/// One flat plate of a `[[drag]]` model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlateSpec {
    /// Area, m².
    pub area: f64,
    /// Outward unit normal, structural frame.
    pub normal: [f64; 3],
    /// Drag coefficient.
    pub drag_coefficient: f64,
    /// Centre of pressure, m, structural frame.
    pub center_of_pressure: [f64; 3],
}

/// `[[events]]`: at `time`, one action.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventSpec {
    /// Seconds from the start; a step ends exactly here (required in `[[events]]`; absent
    /// in a trigger's `then`).
    pub time: Option<f64>,
    /// Set a load's value (same kind as declared).
    pub set_load: Option<SetLoadSpec>,
    /// Override a state (then propagated).
    pub set_state: Option<StateSpec>,
    /// Attach two bodies (in flight: momentum conserved).
    pub attach: Option<AttachmentSpec>,
    /// Move an attached child to a new place on its parent (JEOD's `BodyReattach`: the same
    /// keys as `attach`, the parent its current one; momentum conserved).
    pub reattach: Option<AttachmentSpec>,
    /// Detach a body from its parent (`{ child = "..." }`, optionally `parent = "..."`).
    pub detach: Option<DetachSpec>,
    /// Hold a body's tree rigidly to a frame (kinematic attachment).
    pub attach_to_frame: Option<AttachToFrameSpec>,
    /// Release a kinematic attachment (`{ body = "..." }`).
    pub detach_from_frame: Option<BodyRef>,
    /// Change one gravity control of a body.
    pub set_gravity: Option<SetGravitySpec>,
    /// Command a reaction wheel's torque.
    pub set_wheel_torque: Option<SetWheelTorqueSpec>,
    /// Switch a load model on or off.
    pub set_model: Option<SetModelSpec>,
    /// Switch a body's integration frame.
    pub switch_frame: Option<SwitchFrameSpec>,
    /// Override a state relative to any reference (the form of `[[initializers]]`; the
    /// reference must be ready at that time).
    pub initialize: Option<InitializerSpec>,
    /// Change a body's core mass properties.
    pub set_mass: Option<SetMassSpec>,
}

/// A mass-property change: `{ body, mass, center_of_mass, inertia | principal_moments,
/// body_axes }` (the structure's state is kept).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetMassSpec {
    /// The body.
    pub body: String,
    /// kg.
    pub mass: f64,
    /// Structural frame, m.
    pub center_of_mass: [f64; 3],
    /// Body axes, about the CoM, kg·m² (tensor form).
    pub inertia: Option<[[f64; 3]; 3]>,
    /// Or principal moments, kg·m².
    pub principal_moments: Option<[f64; 3]>,
    /// With `principal_moments`: the principal axes relative to the body axes
    /// (`T_body_principal`; default aligned).
    pub principal_axes: Option<AttitudeSpec>,
    /// Or the inertia about the structural origin in structural axes, kg·m², rows (shifted
    /// to the CoM by the parallel-axis theorem).
    pub inertia_about_structure_origin: Option<[[f64; 3]; 3]>,
    /// `T_struct_body` (default aligned).
    pub body_axes: Option<AttitudeSpec>,
    /// Accept an inertia whose principal moments break the triangle inequality (no mass
    /// distribution has them; JEOD does not check): default false.
    pub allow_nonphysical_inertia: Option<bool>,
}

/// A kinematic attachment event.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AttachToFrameSpec {
    /// The body (its whole tree is held).
    pub body: String,
    /// The frame it is held to (any frame, e.g. `"central_point.inertial"` or `"veh1.node13"`).
    pub frame: String,
    /// The body frame that is held (short or full name; default `"structure"`).
    pub body_frame: Option<String>,
    /// Its position in `frame`, m (default zero). Ignored with `here = true`.
    pub position: Option<[f64; 3]>,
    /// Its orientation relative to `frame` (default aligned).
    pub orientation: Option<AttitudeSpec>,
    /// Hold it where it is now.
    #[serde(default)]
    pub here: bool,
}

/// `{ body = "..." }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyRef {
    /// The body.
    pub body: String,
}

/// A detachment event.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetachSpec {
    /// The body that detaches (with its subtree).
    pub child: String,
    /// Its parent, checked when given.
    pub parent: Option<String>,
}

/// A load change.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetLoadSpec {
    /// Owning body.
    pub body: String,
    /// Load name.
    pub name: String,
    /// New force, N.
    pub force: Option<[f64; 3]>,
    /// New torque, N·m.
    pub torque: Option<[f64; 3]>,
    /// Switch on or off.
    pub active: Option<bool>,
}

/// `[recording]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordingSpec {
    /// Interval, s (a multiple of the step).
    pub interval: f64,
    /// Variables: `"<frame>.<item>"` with item `position`, `velocity`, `quaternion`,
    /// `ang_vel` (relative to the frame's parent), or `"<frame>@<reference>.<item>"` for a
    /// relative state; `"<frame>.acceleration"`, `".non_grav_acceleration"`,
    /// `".angular_acceleration"` for vehicle points after a step.
    pub variables: Vec<String>,
    /// Output CSV file (the CLI writes it; relative to the scenario file).
    pub file: Option<String>,
}
