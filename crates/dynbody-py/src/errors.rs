//! The Python exception hierarchy and the mapping of every engine error onto it.
//!
//! ```text
//! Exception
//! └── DynbodyError                         base of everything the engine raises
//!     ├── NonFiniteError          (+ValueError)   NaN or infinity in an input
//!     ├── InvalidQuaternionError  (+ValueError)   attitude quaternion not of unit norm
//!     ├── InvalidMatrixError      (+ValueError)   matrix not orthonormal, or a reflection
//!     ├── InvalidInertiaError     (+ValueError)   inertia tensor not symmetric / positive / triangle
//!     ├── InvalidValueError       (+ValueError)   value out of range, bad name, wrong array shape
//!     ├── UnknownNameError        (+LookupError)  no frame / body / mass body / mass point /
//!     │                                           sequence / time scale / integrator of that
//!     │                                           name (the message lists the valid choices
//!     │                                           of a fixed set)
//!     ├── DuplicateNameError      (+ValueError)   name already taken
//!     ├── TopologyError                           cycle, frame or body with children, not
//!     │                                           connected, inertial-frame rule, stale
//!     │                                           handle, already attached, not attached,
//!     │                                           DynBody mass under a pure mass body, a
//!     │                                           frame that is not a body frame of the
//!     │                                           body's tree, removing a body that a
//!     │                                           simulation's recording or events still
//!     │                                           refer to
//!     ├── IncompleteStateError                    an operation needs state items (position,
//!     │                                           velocity, attitude, rate) not initialized
//!     ├── TimeError               (+ValueError)   unparsable epoch, bad clock step
//!     ├── DataFileError           (+OSError)      a data file (ephemeris, EOP table) that is
//!     │                                           missing, unreadable or corrupt
//!     ├── EphemerisError          (+ValueError)   an ephemeris / Earth-orientation query that
//!     │                                           cannot be answered: unknown body, bodies not
//!     │                                           connected, epoch outside the data
//!     ├── ActionError                             body actions (staged initializations) that
//!     │                                           never become ready: waiting for each other
//!     │                                           in a cycle, or for a state no action sets
//!     ├── ScenarioError           (+ValueError)   a scenario file that cannot be read, is
//!                                                 malformed (unknown key, wrong type, missing
//!                                                 field) or names something that does not
//!                                                 exist; attributes `file`, `line`, `column`
//!     └── SurfaceImpactError                      a body's centre of mass went below a
//!                                                 planet's reference surface during a run
//! ```
//!
//! The classes need two bases each (a `DynbodyError` *and* the matching built-in), which
//! `pyo3::create_exception!` cannot express, so they are made once with Python's `type()`
//! and kept in a [`PyOnceLock`]. The message of every exception is the engine error's
//! `Display` text, which names the offending object — except a `ScenarioError` whose location
//! is unknown (line 0), whose message is `file: message` instead of `file:0:0: message`.
//!
//! An error raised when a scheduled event or a trigger fires (`Error::InEvent`), like one
//! raised inside a body action (`Error::InAction`), is of the class of the error inside it;
//! its message adds the context: `file:line: events[3] at t = 12.5 s: <the error>`.

use pyo3::exceptions::{PyException, PyLookupError, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};

/// The exception classes, created once per interpreter.
pub struct Exceptions {
    pub base: Py<PyType>,
    pub non_finite: Py<PyType>,
    pub invalid_quaternion: Py<PyType>,
    pub invalid_matrix: Py<PyType>,
    pub invalid_inertia: Py<PyType>,
    pub invalid_value: Py<PyType>,
    pub unknown_name: Py<PyType>,
    pub duplicate_name: Py<PyType>,
    pub topology: Py<PyType>,
    pub incomplete_state: Py<PyType>,
    pub time: Py<PyType>,
    pub data_file: Py<PyType>,
    pub ephemeris: Py<PyType>,
    pub action: Py<PyType>,
    pub scenario: Py<PyType>,
    pub surface_impact: Py<PyType>,
}

static EXCEPTIONS: PyOnceLock<Exceptions> = PyOnceLock::new();

/// Which class an error belongs to (kept separate from the `PyErr` construction so the
/// mapping reads as one table).
#[derive(Clone, Copy)]
enum Kind {
    Base,
    NonFinite,
    InvalidQuaternion,
    InvalidMatrix,
    InvalidInertia,
    InvalidValue,
    UnknownName,
    DuplicateName,
    Topology,
    IncompleteState,
    Time,
    DataFile,
    Ephemeris,
    Action,
    Scenario,
    SurfaceImpact,
}

fn kind_of(err: &dynbody::Error) -> Kind {
    use dynbody::Error as E;
    match err {
        E::NonFinite { .. } => Kind::NonFinite,
        E::NotUnitQuaternion { .. } => Kind::InvalidQuaternion,
        E::NotOrthonormal { .. } | E::NotProperRotation { .. } => Kind::InvalidMatrix,
        E::InvalidInertia { .. } => Kind::InvalidInertia,
        E::InvalidValue { .. } | E::InvalidName { .. } => Kind::InvalidValue,
        E::UnknownName { .. } | E::UnknownPoint { .. } | E::UnknownChoice { .. } => Kind::UnknownName,
        E::DuplicateName { .. } => Kind::DuplicateName,
        E::Cycle { .. }
        | E::HasChildren { .. }
        | E::NotConnected { .. }
        | E::InertialFrameRule { .. }
        | E::StaleHandle { .. }
        | E::AlreadyAttached { .. }
        | E::NotAttached { .. }
        | E::StillAttached { .. }
        | E::FrameNotOfBody { .. }
        | E::NotInertial { .. }
        | E::DynBodyUnderMassBody { .. }
        | E::InUse { .. }
        | E::HasVehiclePoint { .. } => Kind::Topology,
        E::IncompleteState { .. } => Kind::IncompleteState,
        E::Time { .. } => Kind::Time,
        E::DataFile { .. } => Kind::DataFile,
        E::Ephemeris { .. } => Kind::Ephemeris,
        E::ActionsNotReady { .. } | E::ActionCycle { .. } => Kind::Action,
        // An error inside a body action is of its own kind (the message names the action).
        E::InAction { error, .. } => kind_of(error),
        E::InBody { source, .. } => kind_of(source),
        // So is an error of a scheduled event or trigger (the message names the entry, its
        // line and the simulation time).
        E::InEvent { source, .. } => kind_of(source),
        E::Scenario { .. } => Kind::Scenario,
        E::BelowSurface { .. } => Kind::SurfaceImpact,
        // `dynbody::Error` is `#[non_exhaustive]`: a variant added later is still a DynbodyError.
        _ => Kind::Base,
    }
}

fn new_class(py: Python<'_>, name: &str, doc: &str, bases: &[&Bound<'_, PyType>]) -> PyResult<Py<PyType>> {
    let namespace = PyDict::new(py);
    // The classes are re-exported as `dynbody.<Name>` (and `dynbody.errors.<Name>`); naming
    // that module keeps tracebacks short and pickling working.
    namespace.set_item("__module__", "dynbody")?;
    namespace.set_item("__doc__", doc)?;
    let bases = PyTuple::new(py, bases)?;
    let class = py.get_type::<PyType>().call1((name, bases, namespace))?;
    Ok(class.cast_into::<PyType>()?.unbind())
}

fn create(py: Python<'_>) -> PyResult<Exceptions> {
    let base = new_class(
        py,
        "DynbodyError",
        "Base class of every error raised by the dynbody engine. The message names the \
         offending object (frame, argument) and the rule it broke.",
        &[&py.get_type::<PyException>()],
    )?;
    let b = base.bind(py);
    let value_error = py.get_type::<PyValueError>();
    let lookup_error = py.get_type::<PyLookupError>();
    let v = |name: &str, doc: &str| new_class(py, name, doc, &[b, &value_error]);
    Ok(Exceptions {
        non_finite: v("NonFiniteError", "An input number was NaN or infinite.")?,
        invalid_quaternion: v(
            "InvalidQuaternionError",
            "A quaternion given as an attitude is not of unit norm (tolerance 1e-9).",
        )?,
        invalid_matrix: v(
            "InvalidMatrixError",
            "A matrix given as a transformation matrix is not orthonormal (tolerance 1e-9) or \
             is a reflection (determinant -1).",
        )?,
        invalid_inertia: v(
            "InvalidInertiaError",
            "An inertia tensor is not symmetric, not positive definite, or breaks the triangle \
             inequality of its principal moments.",
        )?,
        invalid_value: v(
            "InvalidValueError",
            "A value is outside the range the operation accepts (including an invalid name and \
             an array of the wrong shape).",
        )?,
        unknown_name: new_class(
            py,
            "UnknownNameError",
            "No frame, body, mass body, mass point, Euler sequence, time scale or integrator has \
             this name (for a fixed set of choices, such as the integrators, the message lists \
             them).",
            &[b, &lookup_error],
        )?,
        duplicate_name: v(
            "DuplicateNameError",
            "A frame, mass body or mass point (within its body) of this name already exists.",
        )?,
        topology: new_class(
            py,
            "TopologyError",
            "The operation would break a frame or mass tree: a cycle, removing a frame or body \
             that has children (or a parent), frames in different trees, an inertial-frame \
             rule, attaching a body that is already attached, detaching one that is not, \
             a DynBody's mass under a pure mass body, a frame passed to a body's setter \
             that is not a body frame of that body's tree, or removing a body that a \
             Simulation's recording, events or triggers still refer to.",
            &[b],
        )?,
        incomplete_state: new_class(
            py,
            "IncompleteStateError",
            "An operation needs state items (position, velocity, attitude, rate) that are not \
             initialized yet, e.g. a full state propagation or an integration-frame switch of \
             a body whose state is only partly set. Not a ValueError: the arguments are \
             valid, the body is not ready.",
            &[b],
        )?,
        time: v(
            "TimeError",
            "An epoch could not be parsed, or a clock step is invalid.",
        )?,
        data_file: new_class(
            py,
            "DataFileError",
            "A data file (a JPL SPK ephemeris, an IERS EOP table) is missing, cannot be read or \
             is corrupt; the message names the file and the structural rule its content \
             breaks. Also an OSError.",
            &[b, &py.get_type::<PyOSError>()],
        )?,
        ephemeris: v(
            "EphemerisError",
            "An ephemeris or Earth-orientation query cannot be answered: an unknown body (the \
             message lists the file's bodies), bodies that no chain of segments connects, or an \
             epoch outside the span of the data (the message names the epoch and the span).",
        )?,
        action: new_class(
            py,
            "ActionError",
            "Body actions (World.apply_actions, World.initialize, a scenario's initializers) \
             that cannot be applied because they never become ready: they wait for each other \
             in a cycle (the message names the actions of the cycle in order), or for a state \
             that no action sets (the message names each action and the frame and state items \
             it waits for). Not a ValueError: each action is valid, their dependencies are not \
             satisfied. Nothing has changed.",
            &[b],
        )?,
        scenario: v(
            "ScenarioError",
            "A scenario file could not be read, is malformed (an unknown key, a wrong type, a \
             missing field: the message starts with file:line:column) or names something that \
             does not exist (the message names the table entry, e.g. bodies[1] 'payload'). \
             Attributes: file (the file name given), line and column (1-based; None when the \
             error is not tied to a place in the text).",
        )?,
        surface_impact: new_class(
            py,
            "SurfaceImpactError",
            "A run stopped because a body's composite centre of mass went below the reference \
             surface (ellipsoid or sphere) of an installed planet: the message names the body, \
             the planet, the altitude and the time. Usually an input in the wrong unit (a \
             periapsis in km instead of m). The World keeps the state of the step that went \
             below, and the samples recorded so far are kept. A scenario's [simulation] \
             surface_check = false (Simulation.surface_check = False) turns the check off.",
            &[b],
        )?,
        base,
    })
}

/// The exception classes (created on first use).
pub fn exceptions(py: Python<'_>) -> PyResult<&'static Exceptions> {
    EXCEPTIONS.get_or_try_init(py, || create(py))
}

/// Adds the classes to the extension module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let e = exceptions(py)?;
    for class in [
        &e.base,
        &e.non_finite,
        &e.invalid_quaternion,
        &e.invalid_matrix,
        &e.invalid_inertia,
        &e.invalid_value,
        &e.unknown_name,
        &e.duplicate_name,
        &e.topology,
        &e.incomplete_state,
        &e.time,
        &e.data_file,
        &e.ephemeris,
        &e.action,
        &e.scenario,
        &e.surface_impact,
    ] {
        let class = class.bind(py);
        m.add(class.name()?, class)?;
    }
    Ok(())
}

/// A `ScenarioError` carrying `file`, `line` and `column` (None for 0: unknown) as
/// attributes; its message is `file:line:column: message`, or `file: message` when the
/// location is unknown.
fn scenario_error(class: &Bound<'_, PyType>, file: &str, line: usize, column: usize, message: &str) -> PyErr {
    let text = if line == 0 {
        format!("{file}: {message}")
    } else {
        format!("{file}:{line}:{column}: {message}")
    };
    let place = |n: usize| (n > 0).then_some(n);
    let made = class.call1((text,)).and_then(|exc| {
        exc.setattr("file", file)?;
        exc.setattr("line", place(line))?;
        exc.setattr("column", place(column))?;
        Ok(exc)
    });
    match made {
        Ok(exc) => PyErr::from_value(exc),
        Err(failure) => failure,
    }
}

/// Converts an engine error into the matching Python exception, its message being the
/// engine's `Display` text (a `ScenarioError` also carries its location as attributes).
pub fn to_py(err: dynbody::Error) -> PyErr {
    Python::attach(|py| {
        let e = match exceptions(py) {
            Ok(e) => e,
            // Only reachable if creating the classes failed (e.g. out of memory): report that
            // failure rather than lose it.
            Err(creation_failure) => return creation_failure,
        };
        if let dynbody::Error::Scenario {
            file,
            line,
            column,
            message,
        } = &err
        {
            return scenario_error(e.scenario.bind(py), file, *line, *column, message);
        }
        let class = match kind_of(&err) {
            Kind::Base => &e.base,
            Kind::NonFinite => &e.non_finite,
            Kind::InvalidQuaternion => &e.invalid_quaternion,
            Kind::InvalidMatrix => &e.invalid_matrix,
            Kind::InvalidInertia => &e.invalid_inertia,
            Kind::InvalidValue => &e.invalid_value,
            Kind::UnknownName => &e.unknown_name,
            Kind::DuplicateName => &e.duplicate_name,
            Kind::Topology => &e.topology,
            Kind::IncompleteState => &e.incomplete_state,
            Kind::Time => &e.time,
            Kind::DataFile => &e.data_file,
            Kind::Ephemeris => &e.ephemeris,
            Kind::Action => &e.action,
            Kind::Scenario => &e.scenario,
            Kind::SurfaceImpact => &e.surface_impact,
        };
        PyErr::from_type(class.bind(py).clone(), (err.to_string(),))
    })
}

/// An `UnknownNameError` with a message of the bindings' own (e.g. listing the valid names).
pub fn unknown_name(message: String) -> PyErr {
    Python::attach(|py| match exceptions(py) {
        Ok(e) => PyErr::from_type(e.unknown_name.bind(py).clone(), (message,)),
        Err(creation_failure) => creation_failure,
    })
}

/// `Result<T, dynbody::Error>` → `PyResult<T>`.
pub trait IntoPyResult<T> {
    /// Maps the error with [`to_py`].
    fn py(self) -> PyResult<T>;
}

impl<T> IntoPyResult<T> for dynbody::Result<T> {
    fn py(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

/// An `InvalidValueError` raised by the bindings themselves (argument checks the engine does
/// not see, such as array shapes), phrased like the engine's own `InvalidValue`.
pub fn invalid_value(what: String, rule: impl Into<String>) -> PyErr {
    to_py(dynbody::Error::InvalidValue {
        what,
        rule: rule.into(),
    })
}
