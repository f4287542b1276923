//! The engine's one error type.
//!
//! Every public operation that can fail returns [`Result<T>`]. Each variant names the
//! offending object (a frame name, a field such as `"frame 'iss.structure' position"`) and
//! the rule that was broken, so that a message read in a Python traceback or on the command
//! line says what to fix. Operations validate before they change anything: when an `Err` is
//! returned, the object it was called on is unchanged.

use thiserror::Error;

/// Shorthand for `std::result::Result<T, dynbody::Error>`.
pub type Result<T> = std::result::Result<T, Error>;

/// Which rule an inertia tensor broke (see [`crate::math::InertiaTensor`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaRule {
    /// `I` must equal its transpose (within the tolerance stated in `InertiaTensor::new`).
    Symmetric,
    /// Every principal moment must be strictly positive.
    PositiveDefinite,
    /// Each principal moment must not exceed the sum of the other two.
    TriangleInequality,
}

impl std::fmt::Display for InertiaRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            InertiaRule::Symmetric => "must be symmetric",
            InertiaRule::PositiveDefinite => "must be positive definite",
            InertiaRule::TriangleInequality => {
                "must satisfy the triangle inequality (each principal moment <= sum of the other two)"
            }
        })
    }
}

/// Everything that can go wrong in the engine.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// An input number was NaN or infinite.
    #[error("{what} contains NaN or infinity")]
    NonFinite {
        /// The input, e.g. `"frame 'a' velocity"`.
        what: String,
    },

    /// A quaternion given as a unit (attitude) quaternion has a norm too far from 1.
    #[error("{what} is not a unit quaternion: norm {norm} differs from 1 by more than {tolerance:e}")]
    NotUnitQuaternion {
        /// The input.
        what: String,
        /// Its Euclidean norm.
        norm: f64,
        /// The accepted deviation of the norm from 1.
        tolerance: f64,
    },

    /// A matrix given as a transformation matrix is not orthonormal.
    #[error("{what} is not orthonormal: max |T T^T - I| = {deviation:e} exceeds {tolerance:e}")]
    NotOrthonormal {
        /// The input.
        what: String,
        /// Largest element of `|T Tᵀ − I|`.
        deviation: f64,
        /// The accepted deviation.
        tolerance: f64,
    },

    /// A matrix given as a transformation matrix is orthonormal but a reflection.
    #[error("{what} is a reflection, not a rotation: determinant {determinant}")]
    NotProperRotation {
        /// The input.
        what: String,
        /// Its determinant (close to −1).
        determinant: f64,
    },

    /// An inertia tensor broke one of the rules of [`InertiaRule`].
    #[error("inertia tensor of {what} {rule}")]
    InvalidInertia {
        /// The owner, e.g. `"mass body 'tank'"`.
        what: String,
        /// The rule broken.
        rule: InertiaRule,
    },

    /// A value is outside the range the operation accepts.
    #[error("{what} is invalid: {rule}")]
    InvalidValue {
        /// The input.
        what: String,
        /// The rule, in words.
        rule: String,
    },

    /// No object of this kind has this name.
    #[error("unknown {kind} '{name}'")]
    UnknownName {
        /// `"frame"`, `"body"`, ...
        kind: &'static str,
        /// The name asked for.
        name: String,
    },

    /// A handle refers to an object that has been removed (or to another arena).
    #[error("{kind} handle {handle} does not refer to a live {kind}")]
    StaleHandle {
        /// `"frame"`, ...
        kind: &'static str,
        /// Debug form of the handle.
        handle: String,
    },

    /// Names must be unique among objects of one kind.
    #[error("a {kind} named '{name}' already exists")]
    DuplicateName {
        /// `"frame"`, ...
        kind: &'static str,
        /// The name.
        name: String,
    },

    /// Names must be non-empty, free of surrounding white space and of control characters
    /// (see [`Error::check_name`]). Control characters in the name are shown escaped
    /// (`\u{0}`, `\n`, `\t`), so that they are visible in the message.
    #[error(
        "invalid {kind} name '{}': names must be non-empty, have no leading or trailing white space and contain no control characters",
        escape_controls(name)
    )]
    InvalidName {
        /// `"frame"`, ...
        kind: &'static str,
        /// The name.
        name: String,
    },

    /// A name that is not one of a fixed set of choices (an integrator, ...).
    #[error("unknown {kind} '{name}' (expected one of {expected})")]
    UnknownChoice {
        /// `"integrator"`, ...
        kind: &'static str,
        /// The name given.
        name: String,
        /// The valid names, comma-separated.
        expected: String,
    },

    /// An object cannot be removed while something still refers to it (e.g. a simulation's
    /// recording or a scheduled event refers to a body or one of its frames).
    #[error("cannot remove {kind} '{name}': {user} still refers to it{detail}")]
    InUse {
        /// `"body"`, ...
        kind: &'static str,
        /// The object.
        name: String,
        /// What refers to it, e.g. `"recording variable 'x.structure.position'"`.
        user: String,
        /// What exactly it refers to, e.g. `" (its frame 'x.structure')"`; may be empty.
        detail: String,
    },

    /// Re-parenting `frame` under `new_parent` would make a cycle (the new parent is the
    /// frame itself or one of its descendants).
    #[error("cannot make '{new_parent}' the parent of {kind} '{child}': '{new_parent}' is '{child}' or one of its descendants (cycle)")]
    Cycle {
        /// `"frame"`, ...
        kind: &'static str,
        /// The object being moved.
        child: String,
        /// The parent asked for.
        new_parent: String,
    },

    /// An object that still has children cannot be removed.
    #[error("cannot remove {kind} '{name}': it still has {count} child(ren), e.g. '{first_child}'")]
    HasChildren {
        /// `"frame"`, ...
        kind: &'static str,
        /// The object.
        name: String,
        /// How many children it has.
        count: usize,
        /// The name of one of them.
        first_child: String,
    },

    /// A pure mass body cannot be detached while a DynBody's vehicle point stands for one
    /// of its mass points (or those of a mass body below it): the frame would lose its place.
    #[error("cannot detach mass body '{mass_body}': vehicle point '{frame}' stands for one of its points (remove the vehicle point first)")]
    HasVehiclePoint {
        /// The mass body.
        mass_body: String,
        /// The vehicle point's frame.
        frame: String,
    },

    /// A body has no mass point of this name.
    #[error("{kind} '{body}' has no mass point '{point}'")]
    UnknownPoint {
        /// `"mass body"`, ...
        kind: &'static str,
        /// The body.
        body: String,
        /// The point asked for.
        point: String,
    },

    /// The child is already attached to a parent (a node has at most one parent).
    #[error("cannot attach {kind} '{child}' to '{new_parent}': it is already attached to '{parent}' (detach it first)")]
    AlreadyAttached {
        /// `"mass body"`, ...
        kind: &'static str,
        /// The child.
        child: String,
        /// Its current parent.
        parent: String,
        /// The parent asked for.
        new_parent: String,
    },

    /// An attached object cannot be removed; detach it first.
    #[error("cannot remove {kind} '{name}': it is attached to '{parent}' (detach it first)")]
    StillAttached {
        /// `"mass body"`, ...
        kind: &'static str,
        /// The object.
        name: String,
        /// Its parent.
        parent: String,
    },

    /// The object is not attached to anything, so it cannot be detached.
    #[error("cannot detach {kind} '{name}': it is not attached to a parent")]
    NotAttached {
        /// `"mass body"`, ...
        kind: &'static str,
        /// The object.
        name: String,
    },

    /// A DynBody's mass may not become a subcomponent of a pure mass body (spec §3.1.1,
    /// §3.4.5: "a DynBody may not attach as a child to a MassBody parent").
    #[error("cannot attach mass body '{child}' (owned by a DynBody) under the pure mass body '{parent}': a DynBody may not be a subcomponent of a MassBody (spec §3.4.5)")]
    DynBodyUnderMassBody {
        /// The DynBody-owned child.
        child: String,
        /// The pure mass parent.
        parent: String,
    },

    /// A frame passed to a body's setter is not one of the frames of that body's tree.
    #[error("frame '{frame}' cannot be used to set the state of body '{body}': {reason}")]
    FrameNotOfBody {
        /// The frame.
        frame: String,
        /// The body.
        body: String,
        /// Why not (not a body frame, or a frame of an unattached body).
        reason: String,
    },

    /// An operation needs state items that are not initialized yet.
    #[error("body '{body}': {operation} needs {missing} initialized at '{frame}', which is not (initialized: {initialized})")]
    IncompleteState {
        /// The (root) body.
        body: String,
        /// What was asked.
        operation: String,
        /// The frame that lacks them.
        frame: String,
        /// The missing items.
        missing: String,
        /// The items that are initialized.
        initialized: String,
    },

    /// Two frames are in different trees, so no relative state exists.
    #[error("frames '{a}' and '{b}' are not connected: they have no common ancestor")]
    NotConnected {
        /// One frame.
        a: String,
        /// The other.
        b: String,
    },

    /// A frame that must be inertial (an integration frame) is not.
    #[error("frame '{frame}' is not inertial: it cannot be {purpose}")]
    NotInertial {
        /// The frame.
        frame: String,
        /// What it was meant to be.
        purpose: String,
    },

    /// An inertial frame must hang under an inertial frame (or be a root) and must not rotate
    /// (spec §3.1.1.3).
    #[error("inertial frame '{frame}': {rule}")]
    InertialFrameRule {
        /// The frame.
        frame: String,
        /// The rule broken, in words.
        rule: String,
    },

    /// A scenario file is malformed (unknown key, wrong type, missing field) or names
    /// something that does not exist.
    #[error("{file}:{line}:{column}: {message}")]
    Scenario {
        /// The file.
        file: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        column: usize,
        /// What is wrong.
        message: String,
    },

    /// A data file (ephemeris, gravity table, Earth-orientation table) is missing,
    /// unreadable or corrupt.
    #[error("data file '{path}': {reason}")]
    DataFile {
        /// The file (path as given).
        path: String,
        /// What is wrong: missing, unreadable, or which structural rule the content breaks.
        reason: String,
    },

    /// An ephemeris or Earth-orientation query cannot be answered: an unknown body, a pair
    /// of bodies no segment chain connects, or an epoch outside the data's time span.
    #[error("ephemeris: {what}: {reason}")]
    Ephemeris {
        /// The query (body, pair, epoch).
        what: String,
        /// Why it cannot be answered.
        reason: String,
    },

    /// Body actions that could not be applied: none of them became ready (each listed with
    /// what it waits for).
    #[error("body actions not applied: {waiting}")]
    ActionsNotReady {
        /// Every unapplied action with what it waits for, e.g. `'chaser_lvlh' waits for the
        /// state of body 'target' (position, velocity)`.
        waiting: String,
    },

    /// Body actions wait for each other in a cycle, so none can ever apply.
    #[error("body actions wait for each other in a cycle: {cycle}")]
    ActionCycle {
        /// The actions of the cycle in order, each waiting for the next.
        cycle: String,
    },

    /// An error raised while applying the named body action (the inner error keeps its
    /// kind: an unknown name, a non-finite value, ...).
    #[error("body action '{action}': {error}")]
    InAction {
        /// The action's name.
        action: String,
        /// What went wrong.
        error: Box<Error>,
    },

    /// An error while integrating a body's tree over a step (the inner error keeps its kind):
    /// names the root body and the time the step started.
    #[error("body '{body}', step from t = {time} s: {source}")]
    InBody {
        /// The root body of the tree.
        body: String,
        /// Elapsed time at the start of the step, s.
        time: f64,
        /// What went wrong.
        source: Box<Error>,
    },

    /// An error raised when a scheduled event or a trigger of a simulation fired (the inner
    /// error keeps its kind: a topology rule, an incomplete state, ...). `file` and `line`
    /// locate the scenario entry (`events[index]` or `triggers[index]`; empty and 0 when the
    /// simulation was not built from a scenario); `time` is the simulation time, s.
    #[error("{}{kind}[{index}] at t = {time} s: {source}", location(file, *line))]
    InEvent {
        /// The scenario file (empty when unknown).
        file: String,
        /// `"events"` or `"triggers"`.
        kind: &'static str,
        /// The entry's index in its table.
        index: usize,
        /// The entry's 1-based line (0 when unknown).
        line: usize,
        /// Simulation time (s from the start) when it fired.
        time: f64,
        /// What went wrong.
        source: Box<Error>,
    },

    /// A body's composite centre of mass is below the reference surface of a planet (an
    /// altitude typed in the wrong unit, a periapsis inside the planet): the run stops.
    #[error("body '{body}' is {depth:.3} m below the reference surface of {planet} at t = {time} s (altitude {altitude:.3} m); check the initial state's units, or set [simulation] surface_check = false to fly through")]
    BelowSurface {
        /// The body (the root of its tree).
        body: String,
        /// The planet.
        planet: String,
        /// Altitude of the composite CoM above the planet's reference ellipsoid, m (< 0).
        altitude: f64,
        /// The same as a positive depth, m.
        depth: f64,
        /// Elapsed time, s.
        time: f64,
    },

    /// An epoch string could not be parsed, or a time computation overflowed.
    #[error("time: {what}: {reason}")]
    Time {
        /// The input.
        what: String,
        /// Why it failed.
        reason: String,
    },
}

/// `name` with its control characters escaped (`\u{0}`, `\n`, ...), the rest as is.
pub(crate) fn escape_controls(name: &str) -> String {
    name.chars()
        .flat_map(|c| {
            let escaped: Vec<char> = if c.is_control() {
                c.escape_default().collect()
            } else {
                vec![c]
            };
            escaped
        })
        .collect()
}

/// `file:line: ` (or `file: `, or nothing) before a located message.
fn location(file: &str, line: usize) -> String {
    match (file.is_empty(), line) {
        (true, _) => String::new(),
        (false, 0) => format!("{file}: "),
        (false, line) => format!("{file}:{line}: "),
    }
}

impl Error {
    /// The rule for the names of frames, bodies, mass bodies, mass points, loads, events
    /// and actions: non-empty, no leading or trailing white space, no control characters
    /// (NUL, newline, tab, DEL, the C1 controls, ...). `Err(InvalidName)` of `kind` otherwise.
    pub fn check_name(kind: &'static str, name: &str) -> Result<()> {
        if name.is_empty() || name.trim() != name || name.chars().any(char::is_control) {
            return Err(Error::InvalidName {
                kind,
                name: name.into(),
            });
        }
        Ok(())
    }

    /// `Err(NonFinite)` naming `what` unless every number is finite.
    pub fn check_finite(what: impl FnOnce() -> String, values: &[f64]) -> Result<()> {
        if values.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Error::NonFinite { what: what() })
        }
    }
}

/// Gives a plain enum of choices its scenario names: `ALL` (every choice, in order),
/// `name()` (its name in scenarios and Python), `from_name()` (ASCII case ignored; anything
/// else is [`Error::UnknownChoice`] of kind `$kind`, whose message lists the names) and
/// `Display` (the name).
///
/// ```ignore
/// named_choices!(EventTiming, "event timing", { Exact => "exact", StepGrid => "step_grid" });
/// ```
macro_rules! named_choices {
    ($ty:ident, $kind:literal, { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every choice, in declaration order.
            pub const ALL: [$ty; [$($name),+].len()] = [$($ty::$variant),+];

            /// The name in scenarios and Python.
            pub const fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }

            /// The choice named `name` (ASCII case ignored); anything else is
            /// `Error::UnknownChoice` listing the names.
            pub fn from_name(name: &str) -> $crate::error::Result<Self> {
                Self::ALL
                    .into_iter()
                    .find(|choice| choice.name().eq_ignore_ascii_case(name))
                    .ok_or_else(|| $crate::error::Error::UnknownChoice {
                        kind: $kind,
                        name: name.to_string(),
                        expected: Self::ALL.map(Self::name).join(", "),
                    })
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}
pub(crate) use named_choices;
