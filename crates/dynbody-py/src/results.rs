//! Results as frozen classes with a `__repr__` (and equality), not dicts: the report of
//! `World.apply_actions` (`ActionReport`), a load as `World.loads` lists it (`Load`), a
//! gravity control as `World.gravity_controls` lists it (`GravityControl`), and the
//! accelerations of a frame after a step (`FrameDerivatives`).

use numpy::PyArray1;
use pyo3::prelude::*;

use dynbody::actions::ActionReport;
use dynbody::dynamics::FrameDerivatives;
use dynbody::env::GravityControl;
use dynbody::loads::{Load, NamedLoad};

use crate::convert::to_array1;

/// `True` / `False`, as Python writes a bool.
fn py_bool(b: bool) -> &'static str {
    if b {
        "True"
    } else {
        "False"
    }
}

/// `None`, or the value as Python writes it (a quoted string, a number).
fn py_option<T: std::fmt::Debug>(value: Option<T>) -> String {
    value.map_or_else(|| "None".to_owned(), |v| format!("{v:?}"))
}

/// `[x, y, z]` as Python writes a list of floats.
fn triple(v: &[f64; 3]) -> String {
    format!("[{:?}, {:?}, {:?}]", v[0], v[1], v[2])
}

/// What ``World.apply_actions`` did: ``applied`` (the action names in the order they were
/// applied) and ``passes`` (the passes over the state initializations it took).
#[pyclass(name = "ActionReport", module = "dynbody", frozen, eq, get_all)]
#[derive(Clone, PartialEq)]
pub struct PyActionReport {
    /// The action names in the order they were applied.
    applied: Vec<String>,
    /// The passes over the state initializations.
    passes: usize,
}

impl PyActionReport {
    pub(crate) fn of(report: &ActionReport) -> Self {
        Self {
            applied: report.applied.clone(),
            passes: report.passes,
        }
    }
}

#[pymethods]
impl PyActionReport {
    fn __repr__(&self) -> String {
        format!("ActionReport(applied={:?}, passes={})", self.applied, self.passes)
    }
}

/// A load of a body (``World.loads``): ``name``, ``category`` (``"effector"``,
/// ``"environmental"``, ``"non_transmitted"``), ``kind`` (``"force"``, ``"torque"``,
/// ``"wrench"``), ``active``, and ``force`` (N), ``torque`` (N·m), ``point`` (m) in the
/// body's structural frame — None where the kind has none.
#[pyclass(name = "Load", module = "dynbody", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyLoad {
    name: String,
    category: &'static str,
    kind: &'static str,
    active: bool,
    force: Option<[f64; 3]>,
    torque: Option<[f64; 3]>,
    point: Option<[f64; 3]>,
}

impl PyLoad {
    pub(crate) fn of(l: &NamedLoad) -> Self {
        let v = |x: &dynbody::math::Vector3| [x.x, x.y, x.z];
        let (force, torque, point) = match &l.load {
            Load::Force(f) => (Some(v(f)), None, None),
            Load::Torque(t) => (None, Some(v(t)), None),
            Load::Wrench { force, torque, point } => (Some(v(force)), Some(v(torque)), Some(v(point))),
        };
        Self {
            name: l.name.clone(),
            category: l.category.name(),
            kind: l.load.kind(),
            active: l.active,
            force,
            torque,
            point,
        }
    }
}

#[pymethods]
impl PyLoad {
    /// The load's name (unique within its body).
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// ``"effector"``, ``"environmental"`` or ``"non_transmitted"``.
    #[getter]
    fn category(&self) -> &'static str {
        self.category
    }

    /// ``"force"``, ``"torque"`` or ``"wrench"``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind
    }

    /// Whether it acts.
    #[getter]
    fn active(&self) -> bool {
        self.active
    }

    /// The force, N, structural frame (None for a torque).
    #[getter]
    fn force<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.force.map(|f| to_array1(py, &f))
    }

    /// The torque, N·m, structural frame (None for a force).
    #[getter]
    fn torque<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.torque.map(|t| to_array1(py, &t))
    }

    /// The point of application of a wrench, m, structural frame (None otherwise).
    #[getter]
    fn point<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.point.map(|p| to_array1(py, &p))
    }

    fn __repr__(&self) -> String {
        let mut parts = vec![
            format!("{:?}", self.name),
            format!("category={:?}", self.category),
        ];
        for (key, value) in [
            ("force", &self.force),
            ("torque", &self.torque),
            ("point", &self.point),
        ] {
            if let Some(v) = value {
                parts.push(format!("{key}={}", triple(v)));
            }
        }
        parts.push(format!("active={}", py_bool(self.active)));
        format!("Load({})", parts.join(", "))
    }
}

/// A gravity control of a body (``World.gravity_controls``): ``source`` (a planet),
/// ``active``, ``spherical`` (point mass only), ``degree`` and ``order`` (None: the field's
/// maximum, order = degree) and ``gradient`` — the fields of a ``gravity`` entry of
/// ``[[bodies]]``.
#[pyclass(name = "GravityControl", module = "dynbody", frozen, eq, get_all)]
#[derive(Clone, PartialEq)]
pub struct PyGravityControl {
    /// The planet.
    source: String,
    /// Whether it pulls.
    active: bool,
    /// Point mass only.
    spherical: bool,
    /// Degree of the harmonic series (None: the field's maximum).
    degree: Option<usize>,
    /// Order (None: the degree).
    order: Option<usize>,
    /// Whether its gravity gradient is computed.
    gradient: bool,
}

impl PyGravityControl {
    pub(crate) fn of(c: &GravityControl) -> Self {
        Self {
            source: c.source.clone(),
            active: c.active,
            spherical: c.spherical,
            degree: c.degree,
            order: c.order,
            gradient: c.gradient,
        }
    }
}

#[pymethods]
impl PyGravityControl {
    fn __repr__(&self) -> String {
        format!(
            "GravityControl(source={:?}, active={}, spherical={}, degree={}, order={}, gradient={})",
            self.source,
            py_bool(self.active),
            py_bool(self.spherical),
            py_option(self.degree),
            py_option(self.order),
            py_bool(self.gradient)
        )
    }
}

/// The second derivatives of a body frame from the last step (``World.frame_derivatives``):
/// ``acceleration`` (m/s², of the frame's origin relative to the integration frame,
/// integration-frame axes), ``non_gravitational_acceleration`` (m/s², what an accelerometer
/// there senses, integration-frame axes) and ``angular_acceleration`` (rad/s², relative to
/// the integration frame, the frame's own axes).
#[pyclass(name = "FrameDerivatives", module = "dynbody", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyFrameDerivatives {
    acceleration: [f64; 3],
    non_gravitational_acceleration: [f64; 3],
    angular_acceleration: [f64; 3],
}

impl PyFrameDerivatives {
    pub(crate) fn of(d: &FrameDerivatives) -> Self {
        let v = |x: &dynbody::math::Vector3| [x.x, x.y, x.z];
        Self {
            acceleration: v(&d.acceleration),
            non_gravitational_acceleration: v(&d.non_gravitational_acceleration),
            angular_acceleration: v(&d.angular_acceleration),
        }
    }
}

#[pymethods]
impl PyFrameDerivatives {
    /// m/s², of the frame's origin relative to the integration frame, integration-frame axes.
    #[getter]
    fn acceleration<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.acceleration)
    }

    /// m/s², integration-frame axes: what an accelerometer there senses.
    #[getter]
    fn non_gravitational_acceleration<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.non_gravitational_acceleration)
    }

    /// rad/s², relative to the integration frame, the frame's own axes.
    #[getter]
    fn angular_acceleration<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.angular_acceleration)
    }

    fn __repr__(&self) -> String {
        format!(
            "FrameDerivatives(acceleration={}, non_gravitational_acceleration={}, angular_acceleration={})",
            triple(&self.acceleration),
            triple(&self.non_gravitational_acceleration),
            triple(&self.angular_acceleration)
        )
    }
}

/// A force (N) and a torque (N·m) in a body's structural frame: one category of
/// :class:`CollectedLoads`.
#[pyclass(name = "ForceAndTorque", module = "dynbody", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyForceAndTorque {
    force: [f64; 3],
    torque: [f64; 3],
}

#[pymethods]
impl PyForceAndTorque {
    /// N, structural frame.
    #[getter]
    fn force<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.force)
    }

    /// N·m about the composite centre of mass, structural frame.
    #[getter]
    fn torque<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.torque)
    }

    fn __repr__(&self) -> String {
        format!(
            "ForceAndTorque(force={}, torque={})",
            triple(&self.force),
            triple(&self.torque)
        )
    }
}

/// The loads of a body's tree collected at the body (``World.collected_loads``; spec eqs.
/// 3.7–3.12), per category — ``effector``, ``environmental``, ``non_transmitted`` (each a
/// :class:`ForceAndTorque`, or ``category(name)``) — and their sums ``total_force`` (N)
/// and ``total_torque`` (N·m), all in the body's structural frame.
#[pyclass(name = "CollectedLoads", module = "dynbody", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyCollectedLoads {
    effector: PyForceAndTorque,
    environmental: PyForceAndTorque,
    non_transmitted: PyForceAndTorque,
    total_force: [f64; 3],
    total_torque: [f64; 3],
}

impl PyCollectedLoads {
    pub(crate) fn of(c: &dynbody::loads::CollectedLoads) -> Self {
        use dynbody::loads::LoadCategory;
        let v = |x: &dynbody::math::Vector3| [x.x, x.y, x.z];
        let part = |category| {
            let (force, torque) = c.category(category);
            PyForceAndTorque {
                force: v(&force),
                torque: v(&torque),
            }
        };
        Self {
            effector: part(LoadCategory::Effector),
            environmental: part(LoadCategory::Environmental),
            non_transmitted: part(LoadCategory::NonTransmitted),
            total_force: v(&c.total_force()),
            total_torque: v(&c.total_torque()),
        }
    }
}

#[pymethods]
impl PyCollectedLoads {
    /// The effector loads (transmitted to the parent).
    #[getter]
    fn effector(&self) -> PyForceAndTorque {
        self.effector.clone()
    }

    /// The environmental loads (transmitted to the parent).
    #[getter]
    fn environmental(&self) -> PyForceAndTorque {
        self.environmental.clone()
    }

    /// The non-transmitted loads (they act only while the body is a root).
    #[getter]
    fn non_transmitted(&self) -> PyForceAndTorque {
        self.non_transmitted.clone()
    }

    /// One category by name (``"effector"``, ``"environmental"``, ``"non_transmitted"``).
    /// Raises UnknownNameError.
    fn category(&self, name: &str) -> PyResult<PyForceAndTorque> {
        match name {
            "effector" => Ok(self.effector.clone()),
            "environmental" => Ok(self.environmental.clone()),
            "non_transmitted" => Ok(self.non_transmitted.clone()),
            _ => Err(crate::errors::unknown_name(format!(
                "unknown load category '{name}' (expected one of effector, environmental, non_transmitted)"
            ))),
        }
    }

    /// The sum of the categories, N, structural frame.
    #[getter]
    fn total_force<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.total_force)
    }

    /// The sum of the categories, N·m, structural frame.
    #[getter]
    fn total_torque<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.total_torque)
    }

    fn __repr__(&self) -> String {
        format!(
            "CollectedLoads(total_force={}, total_torque={})",
            triple(&self.total_force),
            triple(&self.total_torque)
        )
    }
}

/// How a body is integrated (``World.body_options``): ``integrated`` (``"composite_body"``
/// or ``"structure"``), ``translational_dynamics``, ``rotational_dynamics`` and
/// ``compute_point_derivatives`` — the options of ``World.add_body``.
#[pyclass(name = "BodyOptions", module = "dynbody", frozen, eq, get_all)]
#[derive(Clone, PartialEq)]
pub struct PyBodyOptions {
    /// ``"composite_body"`` or ``"structure"``.
    integrated: &'static str,
    /// Whether position and velocity are integrated.
    translational_dynamics: bool,
    /// Whether attitude and rate are integrated.
    rotational_dynamics: bool,
    /// Whether every body frame's derivatives are computed (not only vehicle points').
    compute_point_derivatives: bool,
}

impl PyBodyOptions {
    pub(crate) fn of(o: &dynbody::body::BodyOptions, integrated: &'static str) -> Self {
        Self {
            integrated,
            translational_dynamics: o.translational_dynamics,
            rotational_dynamics: o.rotational_dynamics,
            compute_point_derivatives: o.compute_point_derivatives,
        }
    }
}

#[pymethods]
impl PyBodyOptions {
    fn __repr__(&self) -> String {
        format!(
            "BodyOptions(integrated={:?}, translational_dynamics={}, rotational_dynamics={}, compute_point_derivatives={})",
            self.integrated,
            py_bool(self.translational_dynamics),
            py_bool(self.rotational_dynamics),
            py_bool(self.compute_point_derivatives)
        )
    }
}

/// A distance-triggered frame switch of a Simulation (``Simulation.frame_switches``):
/// ``body``, ``frame`` (the new integration frame) and ``reference`` (names; None for one
/// removed from the World since), ``distance`` (m), ``when`` (``"approach"`` or
/// ``"departure"``) and ``fired_at`` (the simulation time, s, at which it fired; None until
/// it has).
#[pyclass(name = "FrameSwitch", module = "dynbody", frozen, eq, get_all)]
#[derive(Clone, PartialEq)]
pub struct PyFrameSwitch {
    /// The body whose tree switches.
    pub(crate) body: Option<String>,
    /// The new integration frame.
    pub(crate) frame: Option<String>,
    /// The frame whose origin the distance is measured from.
    pub(crate) reference: Option<String>,
    /// m.
    pub(crate) distance: f64,
    /// ``"approach"`` or ``"departure"``.
    pub(crate) when: &'static str,
    /// s, or None.
    pub(crate) fired_at: Option<f64>,
}

#[pymethods]
impl PyFrameSwitch {
    fn __repr__(&self) -> String {
        format!(
            "FrameSwitch(body={}, frame={}, reference={}, distance={:?}, when={:?}, fired_at={})",
            py_option(self.body.as_ref()),
            py_option(self.frame.as_ref()),
            py_option(self.reference.as_ref()),
            self.distance,
            self.when,
            py_option(self.fired_at)
        )
    }
}

/// A condition-triggered action of a Simulation (``Simulation.triggers``): ``name``,
/// ``frame`` and ``reference`` (the two frames whose distance is checked; None for one
/// removed since), ``distance`` (m), ``when`` (``"below"`` or ``"above"``) and ``fired_at``
/// (the simulation time, s, at which it fired; None until it has).
#[pyclass(name = "TriggerState", module = "dynbody", frozen, eq, get_all)]
#[derive(Clone, PartialEq)]
pub struct PyTriggerState {
    /// The trigger's name.
    pub(crate) name: String,
    /// One frame.
    pub(crate) frame: Option<String>,
    /// The other.
    pub(crate) reference: Option<String>,
    /// m.
    pub(crate) distance: f64,
    /// ``"below"`` or ``"above"``.
    pub(crate) when: &'static str,
    /// s, or None.
    pub(crate) fired_at: Option<f64>,
}

#[pymethods]
impl PyTriggerState {
    fn __repr__(&self) -> String {
        format!(
            "TriggerState(name={:?}, frame={}, reference={}, distance={:?}, when={:?}, fired_at={})",
            self.name,
            py_option(self.frame.as_ref()),
            py_option(self.reference.as_ref()),
            self.distance,
            self.when,
            py_option(self.fired_at)
        )
    }
}
