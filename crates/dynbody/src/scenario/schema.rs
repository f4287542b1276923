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
    /// Timed events.
    #[serde(default)]
    pub events: Vec<EventSpec>,
    /// What to record.
    pub recording: Option<RecordingSpec>,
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
    /// Or principal moments, kg·m² (principal axes = body axes).
    pub principal_moments: Option<[f64; 3]>,
    /// Body axes relative to structure (`T_struct_body`; default aligned).
    pub body_axes: Option<AttitudeSpec>,
    /// Mass points.
    #[serde(default)]
    pub points: Vec<PointSpec>,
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

/// `[[events]]`: at `time`, one action.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventSpec {
    /// Seconds from the start; a step ends exactly here.
    pub time: f64,
    /// Set a load's value (same kind as declared).
    pub set_load: Option<SetLoadSpec>,
    /// Override a state (then propagated).
    pub set_state: Option<StateSpec>,
    /// Attach two bodies (in flight: momentum conserved).
    pub attach: Option<AttachmentSpec>,
    /// Detach a body from its parent (`{ child = "..." }`, optionally `parent = "..."`).
    pub detach: Option<DetachSpec>,
    /// Hold a body's tree rigidly to a frame (kinematic attachment).
    pub attach_to_frame: Option<AttachToFrameSpec>,
    /// Release a kinematic attachment (`{ body = "..." }`).
    pub detach_from_frame: Option<BodyRef>,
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
