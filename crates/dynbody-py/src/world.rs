//! `World`: the frames, mass bodies and DynBodies of `dynbody::world::World`, addressed by
//! frame and body name.

use std::sync::{Arc, Mutex};

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyString};

use dynbody::body::{AttachGeometry, BodyOptions, DynBody, IntegratedFrame, StateItems};
use dynbody::dynamics::GravityField;
use dynbody::env::Environment;
use dynbody::frame::{FrameId, FrameState};
use dynbody::handles::BodyId;
use dynbody::integ::IntegratorKind;
use dynbody::loads::{Load, LoadCategory, LoadId};
use dynbody::math::{LeftQuaternion, Vector3};
use dynbody::scenario::{GravityControlSpec, LoadSpec};
use dynbody::time::{duration_from_seconds, Duration};
use dynbody::world::World;

use crate::convert::{arg, array4, matrix3, matrix_to_py, vector3, vector_to_py};
use crate::environment::{environment_spec, gravity_control_to_py, PyGravityField, VectorAndMatrix};
use crate::errors::{invalid_value, unknown_name, IntoPyResult};
use crate::forms::{self, AttitudeArgs, PropertiesArgs};
use crate::frames::{depth_first_names, PyFrameState};
use crate::mass::PyMassProperties;
use crate::time::PyEpoch;

/// The names `items` arguments accept.
const ITEM_NAMES: &str = "position, velocity, attitude, rate, translational, rotational, all";

/// `items`: one state-item name or an iterable of names (their union), each one of
/// [`ITEM_NAMES`] (case and surrounding white space ignored, as the engine parses them).
/// TypeError for anything else; InvalidValueError for an unknown name or no name at all.
fn items_arg(obj: &Bound<'_, PyAny>) -> PyResult<StateItems> {
    let type_error = |got: &Bound<'_, PyAny>| -> PyResult<PyErr> {
        Ok(PyTypeError::new_err(format!(
            "argument 'items' must be a state item name or a list of names ({ITEM_NAMES}), not {}",
            got.get_type().name()?
        )))
    };
    let mut names: Vec<String> = Vec::new();
    if let Ok(s) = obj.cast::<PyString>() {
        names.push(s.to_str()?.to_owned());
    } else if obj.is_instance_of::<PyBytes>() {
        return Err(type_error(obj)?);
    } else {
        let Ok(iter) = obj.try_iter() else {
            return Err(type_error(obj)?);
        };
        for element in iter {
            let element = element?;
            match element.cast::<PyString>() {
                Ok(s) => names.push(s.to_str()?.to_owned()),
                Err(_) => return Err(type_error(&element)?),
            }
        }
    }
    if names.is_empty() {
        return Err(invalid_value(
            "argument 'items'".into(),
            format!("it names no state item (give one or more of {ITEM_NAMES})"),
        ));
    }
    let mut items = StateItems::NONE;
    for name in &names {
        let item = StateItems::from_name(name).ok_or_else(|| {
            invalid_value(
                "argument 'items'".into(),
                format!("'{name}' is not a state item (expected one of {ITEM_NAMES})"),
            )
        })?;
        items = items.with(item);
    }
    Ok(items)
}

/// The names of `items`, in the order position, velocity, attitude, rate.
fn item_names(items: StateItems) -> Vec<&'static str> {
    items.iter().map(|i| i.name()).collect()
}

/// `"composite_body"` / `"structure"` → the integrated frame.
fn integrated_arg(name: &str) -> PyResult<IntegratedFrame> {
    match name {
        "composite_body" => Ok(IntegratedFrame::CompositeBody),
        "structure" => Ok(IntegratedFrame::Structure),
        _ => Err(invalid_value(
            "argument 'integrated'".into(),
            format!("it must be \"composite_body\" or \"structure\", got '{name}'"),
        )),
    }
}

fn integrated_name(i: IntegratedFrame) -> &'static str {
    match i {
        IntegratedFrame::CompositeBody => "composite_body",
        IntegratedFrame::Structure => "structure",
    }
}

/// A load category name (`"effector"`, `"environmental"`, `"non_transmitted"`).
fn category_arg(name: &str) -> PyResult<LoadCategory> {
    LoadCategory::from_name(name).map_err(|_| {
        let names = LoadCategory::ALL.map(LoadCategory::name).join(", ");
        unknown_name(format!(
            "unknown load category '{name}' (expected one of {names})"
        ))
    })
}

/// `Epoch` or epoch text.
fn epoch_arg(obj: &Bound<'_, PyAny>) -> PyResult<dynbody::time::Epoch> {
    if let Ok(e) = obj.cast::<PyEpoch>() {
        return Ok(e.get().inner);
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return dynbody::time::parse_epoch(s.to_str()?).py();
    }
    Err(PyTypeError::new_err(format!(
        "argument 'epoch' must be an Epoch or epoch text, not {}",
        obj.get_type().name()?
    )))
}

/// Steps taken per GIL release by `World.run` (Ctrl-C is noticed between chunks).
const RUN_CHUNK: u64 = 10_000;

/// Steps `world` from its current time to `end` with steps of `step`, the last one shortened
/// to end exactly on `end`, at most `limit` steps. Returns the steps taken, the first error
/// (the world then keeps its last good state) and whether `end` was reached.
fn step_towards(
    world: &mut World,
    end: Duration,
    step: Duration,
    limit: u64,
) -> (u64, dynbody::Result<()>, bool) {
    let mut taken = 0;
    while taken < limit {
        let now = world.clock().elapsed();
        if now >= end {
            return (taken, Ok(()), true);
        }
        if let Err(e) = world.step(step.min(end - now)) {
            return (taken, Err(e), true);
        }
        taken += 1;
    }
    (taken, Ok(()), world.clock().elapsed() >= end)
}

/// The frames, mass bodies and dynamic bodies of a simulation (JEOD's dynamics manager and
/// ``DynBody``), addressed by name. Every method validates before it changes anything: when
/// it raises, the world is unchanged (one documented exception: ``propagate_full_state``).
///
/// **Frames.** ``add_frame`` / ``set_frame_state`` build the non-body frames (planet frames,
/// reference points), exactly as :class:`FrameTree` does: each frame's state is relative to
/// its parent (position and velocity of its origin in the parent's axes, attitude
/// T_parent_this as a JEOD left transformation quaternion [s, x, y, z], angular velocity in
/// the frame's own axes; SI units, radians).
///
/// **Bodies.** ``add_body`` creates a DynBody with its mass body (same name, same keyword
/// forms as :meth:`MassTree.add_body`) and three *body frames*: ``<body>.structure`` (the
/// structural origin and axes), ``<body>.core_body`` (the body's own centre of mass and body
/// axes) and ``<body>.composite_body`` (the centre of mass of the body and everything attached
/// below it, body axes). ``register_vehicle_point`` adds ``<body>.<point>`` for a mass point.
/// Every body frame is a child of the body's *integration frame*, which must be inertial, and
/// its state is relative to it.
///
/// **States.** The setters (``set_position``, ``set_velocity``, ``set_attitude``,
/// ``set_attitude_rate``, ``set_state``) write items of one body frame of a body's tree —
/// the body, the bodies attached to it, the one it is attached to — and make that frame the
/// *source* of those items. ``propagate_state`` carries every item whose prerequisites are
/// known (attitude: none; rate and position: attitude; velocity: attitude and rate) from its
/// source to the tree root's integrated frame and from there to every body frame; an item
/// set before its prerequisites stays at its source until they are known. State item names:
/// ``"position"``, ``"velocity"``, ``"attitude"``, ``"rate"`` (also ``"translational"``,
/// ``"rotational"``, ``"all"`` where a set of items is asked for).
///
/// **Loads.** ``add_force`` / ``add_torque`` / ``add_wrench`` give a body named loads in
/// its structural frame, in a category (``"effector"``, ``"environmental"`` — both
/// transmitted to the body it is attached to — or ``"non_transmitted"``); ``set_force`` /
/// ``set_torque`` / ``set_wrench`` / ``set_load_active`` change them between steps;
/// ``loads`` lists them and ``collected_loads`` sums them over the body's tree.
///
/// **Time steps.** ``step(seconds)`` and ``run(duration, step)`` integrate every root
/// body (a body tree moves as one rigid body) with the chosen method (``set_integrator``;
/// RK4 by default) under its collected loads and the gravity field (``set_gravity``), then
/// propagate every body frame and compute the frames' accelerations
/// (``frame_derivatives``). The clock (``time``, ``epoch``, ``now()``) is exact to the
/// nanosecond. Scenario files build a World with a schedule: see :class:`Simulation`.
#[pyclass(name = "World", module = "dynbody")]
pub struct PyWorld {
    pub(crate) world: World,
    /// The first exception raised by a Python user-state derivative during a step; re-raised
    /// by the step (which then fails with nothing changed).
    user_state_error: Arc<Mutex<Option<PyErr>>>,
    /// What the Simulation whose World this is still refers to (its recording, pending
    /// events and triggers, unfired frame switches; kept up to date by the Simulation):
    /// `remove_body` refuses to remove a body one of them names. Empty for a World of its own.
    pub(crate) simulation_references: Vec<SimulationReference>,
}

/// Bodies and frames that one part of a Simulation (a recording variable, an event, ...)
/// refers to.
pub(crate) struct SimulationReference {
    /// The part, e.g. `recording variable 'x.structure.position'` or `events[3] (line 41, at
    /// t = 10 s)`.
    pub(crate) user: String,
    /// The bodies it names.
    pub(crate) bodies: Vec<BodyId>,
    /// The frames it names.
    pub(crate) frames: Vec<FrameId>,
}

impl PyWorld {
    /// Wraps a world (a simulation's).
    pub(crate) fn from_world(world: World) -> Self {
        Self {
            world,
            user_state_error: Arc::default(),
            simulation_references: Vec::new(),
        }
    }

    /// `Err(InUse)` when a part of the Simulation whose World this is refers to `body` or to
    /// one of its frames.
    fn check_not_referenced(&self, body: BodyId) -> PyResult<()> {
        let b = self.world.body(body).py()?;
        for r in &self.simulation_references {
            let detail = if r.bodies.contains(&body) {
                Some(String::new())
            } else {
                b.frames().iter().find(|f| r.frames.contains(&f.frame)).map(|f| {
                    format!(
                        " (its frame '{}')",
                        self.world.frames().name(f.frame).unwrap_or("?")
                    )
                })
            };
            if let Some(detail) = detail {
                return Err(crate::errors::to_py(dynbody::Error::InUse {
                    kind: "body",
                    name: b.name().to_owned(),
                    user: format!("{} of the simulation", r.user),
                    detail,
                }));
            }
        }
        Ok(())
    }

    /// The stashed user-state exception if there is one, else `error` as a Python exception.
    fn step_error(&self, error: dynbody::Error) -> PyErr {
        match self.user_state_error.lock().ok().and_then(|mut e| e.take()) {
            Some(e) => e,
            None => crate::errors::to_py(error),
        }
    }

    fn insert_load(&mut self, body: &str, name: &str, category: &str, load: Load) -> PyResult<()> {
        let id = self.body_id(body)?;
        let category = category_arg(category)?;
        self.world.add_load(id, name, category, load).py()?;
        Ok(())
    }

    fn load_handle(&self, body: &str, name: &str) -> PyResult<LoadId> {
        let id = self.body_id(body)?;
        self.world.load_id(id, name).py()
    }

    fn frame_id(&self, name: &str) -> PyResult<FrameId> {
        self.world.frame_id(name).py()
    }

    fn body_id(&self, name: &str) -> PyResult<BodyId> {
        self.world.body_id(name).py()
    }

    fn body(&self, name: &str) -> PyResult<&DynBody> {
        self.world.body(self.body_id(name)?).py()
    }

    fn frame_name(&self, id: FrameId) -> PyResult<String> {
        Ok(self.world.frames().name(id).py()?.to_owned())
    }

    fn body_name(&self, id: BodyId) -> PyResult<String> {
        Ok(self.world.body(id).py()?.name().to_owned())
    }

    /// The environment, for a query about `planet` (UnknownNameError without one).
    fn environment(&self, planet: &str) -> PyResult<&Environment> {
        self.world.environment().ok_or_else(|| {
            unknown_name(format!(
                "unknown planet '{planet}' (the World has no environment: see set_environment)"
            ))
        })
    }

    /// `(body, frame)` handles of a setter's arguments.
    fn target(&self, body: &str, frame: &str) -> PyResult<(BodyId, FrameId)> {
        Ok((self.body_id(body)?, self.frame_id(frame)?))
    }
}

#[pymethods]
impl PyWorld {
    /// An empty world.
    #[new]
    fn new() -> Self {
        Self::from_world(World::new())
    }

    // --- frames --------------------------------------------------------------------------

    /// Adds the frame ``name`` (not a body frame) under ``parent`` (a frame name; None: a
    /// new root) at the identity state relative to it. Same rules and errors as
    /// :meth:`FrameTree.add_frame`.
    #[pyo3(signature = (name, parent=None, inertial=false))]
    fn add_frame(&mut self, name: &str, parent: Option<&str>, inertial: bool) -> PyResult<()> {
        let parent = parent.map(|p| self.frame_id(p)).transpose()?;
        self.world.add_frame(name, parent, inertial).py()?;
        Ok(())
    }

    /// Sets parts of the state of the frame ``name`` relative to its parent; what is not
    /// given keeps its current value. Same keyword forms, units and errors as
    /// :meth:`FrameTree.set_state` (at most one of ``quaternion``, ``matrix``,
    /// ``right_quaternion``). A body frame is refused (InvalidValueError): its state is set
    /// through the body setters.
    #[pyo3(signature = (
        name, *, position=None, velocity=None, quaternion=None, matrix=None,
        right_quaternion=None, ang_vel=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn set_frame_state(
        &mut self,
        name: &str,
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        right_quaternion: Option<&Bound<'_, PyAny>>,
        ang_vel: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.frame_id(name)?;
        let current = *self.world.frames().get(id).py()?.state();
        let attitude = AttitudeArgs {
            quaternion,
            matrix,
            right_quaternion,
        };
        let state = forms::frame_state(name, &current, position, velocity, attitude, ang_vel)?;
        self.world.set_frame_state(id, state).py()
    }

    // --- bodies --------------------------------------------------------------------------

    /// Adds the DynBody ``name`` integrating in ``integration_frame`` (a frame name; the
    /// frame must be inertial and not a body frame), with its mass body ``name`` and the
    /// frames ``<name>.structure``, ``<name>.core_body`` and ``<name>.composite_body`` under
    /// the integration frame. No state item is initialized yet.
    ///
    /// The core mass properties take the keyword forms of :meth:`MassTree.add_body`
    /// (``mass``, ``center_of_mass``, exactly one of ``inertia`` / ``principal_moments``
    /// [+ ``principal_axes``] / ``inertia_about_structure_origin``, at most one of
    /// ``t_struct_body`` / ``body_euler``). Options: ``integrated`` = ``"composite_body"``
    /// (JEOD's default) or ``"structure"`` (the frame the integrator integrates);
    /// ``translational_dynamics``, ``rotational_dynamics``, ``compute_point_derivatives``.
    ///
    /// Raises UnknownNameError (integration frame, Euler sequence), TopologyError
    /// (integration frame not inertial), DuplicateNameError (body, mass body or one of the
    /// frame names taken), InvalidValueError, NonFiniteError, InvalidInertiaError,
    /// InvalidMatrixError as :meth:`MassTree.add_body`.
    #[pyo3(signature = (
        name, *, integration_frame, mass, center_of_mass, inertia=None, principal_moments=None,
        principal_axes=None, inertia_about_structure_origin=None, t_struct_body=None, body_euler=None,
        integrated="composite_body", translational_dynamics=true, rotational_dynamics=true,
        compute_point_derivatives=false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn add_body(
        &mut self,
        name: &str,
        integration_frame: &str,
        #[pyo3(from_py_with = crate::convert::float_arg::mass)] mass: f64,
        center_of_mass: &Bound<'_, PyAny>,
        inertia: Option<&Bound<'_, PyAny>>,
        principal_moments: Option<&Bound<'_, PyAny>>,
        principal_axes: Option<&Bound<'_, PyAny>>,
        inertia_about_structure_origin: Option<&Bound<'_, PyAny>>,
        t_struct_body: Option<&Bound<'_, PyAny>>,
        body_euler: Option<&Bound<'_, PyAny>>,
        integrated: &str,
        translational_dynamics: bool,
        rotational_dynamics: bool,
        compute_point_derivatives: bool,
    ) -> PyResult<()> {
        let frame = self.frame_id(integration_frame)?;
        let options = BodyOptions {
            integrated: integrated_arg(integrated)?,
            translational_dynamics,
            rotational_dynamics,
            compute_point_derivatives,
        };
        let core = PropertiesArgs {
            mass,
            center_of_mass,
            inertia,
            principal_moments,
            principal_axes,
            inertia_about_structure_origin,
            t_struct_body,
            body_euler,
        }
        .build(name)?;
        self.world.add_body(name, core, frame, options).py()?;
        Ok(())
    }

    /// Adds the mass point ``name`` to the mass of ``body``: ``position`` (m, structural
    /// frame) and T_struct_point in at most one of ``matrix``, ``quaternion``, ``euler``
    /// (default identity) — the forms and errors of :meth:`MassTree.add_point`. It becomes a
    /// frame only when registered with ``register_vehicle_point``.
    #[pyo3(signature = (body, name, *, position, matrix=None, quaternion=None, euler=None))]
    fn add_mass_point(
        &mut self,
        body: &str,
        name: &str,
        position: &Bound<'_, PyAny>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        euler: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        let point = forms::mass_point(body, name, position, matrix, quaternion, euler)?;
        self.world.add_mass_point(id, point).py()
    }

    /// Adds a pure mass body (a payload or tank: mass without a state of its own), free, with
    /// the mass keywords of ``add_body``. Mass-body names share a name space with bodies.
    #[pyo3(signature = (
        name, *, mass, center_of_mass, inertia=None, principal_moments=None, principal_axes=None,
        inertia_about_structure_origin=None, t_struct_body=None, body_euler=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn add_mass_body(
        &mut self,
        name: &str,
        #[pyo3(from_py_with = crate::convert::float_arg::mass)] mass: f64,
        center_of_mass: &Bound<'_, PyAny>,
        inertia: Option<&Bound<'_, PyAny>>,
        principal_moments: Option<&Bound<'_, PyAny>>,
        principal_axes: Option<&Bound<'_, PyAny>>,
        inertia_about_structure_origin: Option<&Bound<'_, PyAny>>,
        t_struct_body: Option<&Bound<'_, PyAny>>,
        body_euler: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let core = PropertiesArgs {
            mass,
            center_of_mass,
            inertia,
            principal_moments,
            principal_axes,
            inertia_about_structure_origin,
            t_struct_body,
            body_euler,
        }
        .build(name)?;
        self.world.add_mass_body(name, core).py()?;
        Ok(())
    }

    /// Adds a mass point to a pure mass body (the forms of ``add_mass_point``).
    #[pyo3(signature = (mass_body, name, *, position, matrix=None, quaternion=None, euler=None))]
    fn add_mass_body_point(
        &mut self,
        mass_body: &str,
        name: &str,
        position: &Bound<'_, PyAny>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        euler: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.world.mass().id(mass_body).py()?;
        let point = forms::mass_point(mass_body, name, position, matrix, quaternion, euler)?;
        self.world.add_mass_body_point(id, point).py()
    }

    /// Attaches the pure mass body ``mass_body`` under ``parent`` (a body's name — its mass —
    /// or another mass body's), at an explicit pose or by mated points (the geometry keywords
    /// of ``attach``). On a body with a state, the body's structure keeps its state and every
    /// frame is propagated from it (spec §3.4.5): no momentum is conserved, the mass appears.
    #[pyo3(signature = (
        mass_body, parent, *, position=None, matrix=None, quaternion=None, child_point=None,
        parent_point=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn attach_mass_body(
        &mut self,
        mass_body: &str,
        parent: &str,
        position: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        child_point: Option<&str>,
        parent_point: Option<&str>,
    ) -> PyResult<()> {
        let child = self.world.mass().id(mass_body).py()?;
        let parent_id = self.world.mass().id(parent).py()?;
        let geometry = attach_geometry(
            mass_body,
            parent,
            position,
            matrix,
            quaternion,
            child_point,
            parent_point,
        )?;
        match geometry {
            AttachGeometry::Pose(pose) => self.world.attach_mass_body(child, parent_id, pose, None).py(),
            AttachGeometry::Points {
                child_point,
                parent_point,
            } => self
                .world
                .attach_mass_body(
                    child,
                    parent_id,
                    dynbody::math::Pose::identity(),
                    Some((child_point, parent_point)),
                )
                .py(),
        }
    }

    /// Detaches a pure mass body; a body it was on keeps its structural state.
    fn detach_mass_body(&mut self, mass_body: &str) -> PyResult<()> {
        let id = self.world.mass().id(mass_body).py()?;
        self.world.detach_mass_body(id).py()
    }

    /// Removes a pure mass body that is attached to nothing.
    fn remove_mass_body(&mut self, mass_body: &str) -> PyResult<()> {
        let id = self.world.mass().id(mass_body).py()?;
        self.world.remove_mass_body(id).py()
    }

    /// Removes the body ``name``: a kinematic hold is released, its children are detached
    /// (each keeps its state), it is detached from its parent, payload mass bodies on it are
    /// set free, and its frames, mass and name are removed. Raises TopologyError when a frame
    /// other than its body frames hangs under one of them, or, for the World of a
    /// :class:`Simulation`, while the simulation's recording, a pending event or trigger or
    /// an unfired frame switch still refers to the body or one of its frames (the message
    /// names it). Nothing changes on error.
    fn remove_body(&mut self, name: &str) -> PyResult<()> {
        let id = self.body_id(name)?;
        self.check_not_referenced(id)?;
        self.world.remove_body(id).py()
    }

    /// Registers the mass point ``point`` of ``body`` as a vehicle point: a new body frame
    /// ``<body>.<point>`` (returned) at the point's pose. If the body's tree already has
    /// initialized state, the new frame receives every item the integrated frame knows.
    ///
    /// Raises UnknownNameError (body, point), DuplicateNameError (already registered, or a
    /// frame of that name exists).
    fn register_vehicle_point(&mut self, body: &str, point: &str) -> PyResult<String> {
        let id = self.body_id(body)?;
        let frame = self.world.register_vehicle_point(id, point).py()?;
        self.frame_name(frame)
    }

    /// Replaces the core mass properties of ``body`` (a run-time mass change; keyword forms
    /// and errors of :meth:`MassTree.set_core_properties`). Composites update; if the tree
    /// has initialized state, the root's structural frame keeps its state and every other
    /// body frame is propagated from it.
    #[pyo3(signature = (
        body, *, mass, center_of_mass, inertia=None, principal_moments=None, principal_axes=None,
        inertia_about_structure_origin=None, t_struct_body=None, body_euler=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn set_core_properties(
        &mut self,
        body: &str,
        #[pyo3(from_py_with = crate::convert::float_arg::mass)] mass: f64,
        center_of_mass: &Bound<'_, PyAny>,
        inertia: Option<&Bound<'_, PyAny>>,
        principal_moments: Option<&Bound<'_, PyAny>>,
        principal_axes: Option<&Bound<'_, PyAny>>,
        inertia_about_structure_origin: Option<&Bound<'_, PyAny>>,
        t_struct_body: Option<&Bound<'_, PyAny>>,
        body_euler: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        let core = PropertiesArgs {
            mass,
            center_of_mass,
            inertia,
            principal_moments,
            principal_axes,
            inertia_about_structure_origin,
            t_struct_body,
            body_euler,
        }
        .build(body)?;
        self.world.set_core_properties(id, core).py()
    }

    /// Attaches ``child`` (a root body) under ``parent`` before either tree has any state
    /// (initialization-time attachment: only the mass properties change; the child's frames
    /// move under the parent tree's integration frame). The geometry is either
    ///
    /// - an explicit pose of the child's structural frame in the parent's: ``position`` (m,
    ///   parent structural axes; required) and T_parent_child in at most one of ``matrix``,
    ///   ``quaternion`` (left; default identity); or
    /// - mated points: ``child_point`` and ``parent_point`` (both), the child point placed on
    ///   the parent point with its frame turned 180° about the point z axis.
    ///
    /// Raises TopologyError (``child`` already attached, or ``parent`` is ``child`` or one of
    /// its descendants: checked first, whatever the geometry), InvalidValueError (a mixed or
    /// incomplete geometry; either tree already has an initialized state item), UnknownNameError
    /// (body, point), InvalidMatrixError, InvalidQuaternionError, NonFiniteError.
    #[pyo3(signature = (
        child, parent, *, position=None, matrix=None, quaternion=None, child_point=None,
        parent_point=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn attach_at_initialization(
        &mut self,
        child: &str,
        parent: &str,
        position: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        child_point: Option<&str>,
        parent_point: Option<&str>,
    ) -> PyResult<()> {
        let c = self.body_id(child)?;
        let p = self.body_id(parent)?;
        // The attach rules first: an impossible attachment is reported as such, whatever the
        // geometry.
        let (child_mass, parent_mass) = (self.world.body(c).py()?.mass(), self.world.body(p).py()?.mass());
        self.world.mass().validate_attach(child_mass, parent_mass).py()?;
        let geometry = attach_geometry(
            child,
            parent,
            position,
            matrix,
            quaternion,
            child_point,
            parent_point,
        )?;
        self.world.attach_at_initialization(c, p, geometry).py()
    }

    /// Attaches ``child`` to ``parent`` in flight (spec §3.3.1): same geometry arguments as
    /// ``attach_at_initialization``. If ``child`` is attached already, its root's tree
    /// attaches so that ``child`` lands at the geometry. When both trees have full states,
    /// linear momentum and the angular momentum about the new composite CoM are conserved
    /// (the parent's structure keeps its place, the child snaps into place); when neither
    /// has any state, only mass properties change. Raises TopologyError (same tree),
    /// InvalidValueError (only one tree with a full state, or a partial state; a bad
    /// geometry), UnknownNameError, and the numeric errors; nothing changes on error.
    #[pyo3(signature = (
        child, parent, *, position=None, matrix=None, quaternion=None, child_point=None,
        parent_point=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn attach(
        &mut self,
        child: &str,
        parent: &str,
        position: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        child_point: Option<&str>,
        parent_point: Option<&str>,
    ) -> PyResult<()> {
        let c = self.body_id(child)?;
        let p = self.body_id(parent)?;
        let geometry = attach_geometry(
            child,
            parent,
            position,
            matrix,
            quaternion,
            child_point,
            parent_point,
        )?;
        self.world.attach(c, p, geometry).py()
    }

    /// Holds ``body``'s tree rigidly to the frame ``frame`` (kinematic attachment, spec
    /// §3.1.1.5): its body frame ``body_frame`` (default ``"<body>.structure"``) sits at
    /// ``position`` (m, default zero) with ``matrix`` or ``quaternion`` (default aligned) in
    /// ``frame``, or where it is now with ``here=True``. No conservation law is applied and
    /// the mass tree is unchanged; the tree is not integrated while held. Raises
    /// IncompleteStateError (no full state), TopologyError (already held, or ``frame``
    /// moves with the tree), UnknownNameError.
    #[pyo3(signature = (body, frame, *, body_frame=None, position=None, matrix=None, quaternion=None, here=false))]
    #[allow(clippy::too_many_arguments)]
    fn attach_to_frame(
        &mut self,
        py: Python<'_>,
        body: &str,
        frame: &str,
        body_frame: Option<&str>,
        position: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        here: bool,
    ) -> PyResult<()> {
        let b = self.body_id(body)?;
        let reference = self.frame_id(frame)?;
        let held_name = match body_frame {
            Some(f) => f.to_string(),
            None => format!("{body}.structure"),
        };
        let held = self.frame_id(&held_name)?;
        if here {
            if position.is_some() || matrix.is_some() || quaternion.is_some() {
                return Err(invalid_value(
                    format!("kinematic attachment of '{body}' to '{frame}'"),
                    "give a pose or here=True, not both",
                ));
            }
            return self.world.attach_to_frame_here(b, reference, held).py();
        }
        let what = || format!("pose of '{held_name}' in '{frame}'");
        let zero = pyo3::types::PyList::new(py, [0.0, 0.0, 0.0])?;
        let position = position.cloned().unwrap_or(zero.into_any());
        let pose = forms::pose(&what, &position, matrix, quaternion)?;
        self.world.attach_to_frame(b, reference, held, pose).py()
    }

    /// Releases ``body``'s kinematic attachment: the tree keeps the frame's motion at this
    /// instant and is integrated again. Raises TopologyError when it is not held.
    fn detach_from_frame(&mut self, body: &str) -> PyResult<()> {
        let b = self.body_id(body)?;
        self.world.detach_from_frame(b).py()
    }

    /// Detaches ``child`` (with its subtree) from its parent body — from ``parent``
    /// specifically when given. No body's core state changes; the child keeps the
    /// integration frame. Raises TopologyError (not attached), InvalidValueError (``parent``
    /// is not its parent), UnknownNameError.
    #[pyo3(signature = (child, parent=None))]
    fn detach(&mut self, child: &str, parent: Option<&str>) -> PyResult<()> {
        let c = self.body_id(child)?;
        match parent {
            Some(parent) => {
                let p = self.body_id(parent)?;
                self.world.detach_from(c, p).py()
            }
            None => self.world.detach(c).py(),
        }
    }

    // --- staged state setting ------------------------------------------------------------

    /// Sets the position (m, integration-frame axes) of the body frame ``frame`` relative to
    /// the integration frame, and makes ``frame`` the source of the position of ``body``'s
    /// tree. ``frame`` must be a body frame of that tree (else TopologyError). Raises
    /// NonFiniteError, InvalidValueError (shape), UnknownNameError.
    fn set_position(&mut self, body: &str, frame: &str, position: &Bound<'_, PyAny>) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let position = vector3(position, &|| format!("frame '{frame}' position"))?;
        self.world.set_position(b, f, position).py()
    }

    /// Sets the velocity (m/s, integration-frame axes; the derivative of the position as
    /// seen in the integration frame) of the body frame ``frame``; as ``set_position``.
    fn set_velocity(&mut self, body: &str, frame: &str, velocity: &Bound<'_, PyAny>) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let velocity = vector3(velocity, &|| format!("frame '{frame}' velocity"))?;
        self.world.set_velocity(b, f, velocity).py()
    }

    /// Sets the attitude T_integration_frame of the body frame ``frame`` in exactly one
    /// form: ``quaternion`` (left, [s, x, y, z]), ``matrix`` (shape (3, 3)) or
    /// ``right_quaternion`` (the conjugate of the left one); as ``set_position``. Raises
    /// InvalidQuaternionError (norm not 1 within 1e-9), InvalidMatrixError (not a rotation
    /// within 1e-9), InvalidValueError (no form or more than one, shape), NonFiniteError.
    #[pyo3(signature = (body, frame, *, quaternion=None, matrix=None, right_quaternion=None))]
    fn set_attitude(
        &mut self,
        body: &str,
        frame: &str,
        quaternion: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        right_quaternion: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let attitude = AttitudeArgs {
            quaternion,
            matrix,
            right_quaternion,
        };
        let given = attitude.given();
        if given.len() != 1 {
            let got = if given.is_empty() {
                "none was given".to_owned()
            } else {
                format!("got {}", given.join(" and "))
            };
            return Err(invalid_value(
                format!("attitude of frame '{frame}'"),
                format!("give exactly one of quaternion, matrix, right_quaternion ({got})"),
            ));
        }
        let what = |field: &'static str| move || format!("frame '{frame}' {field}");
        if let Some(q) = quaternion {
            let q = LeftQuaternion::from_scalar_first(array4(q, &what("quaternion"))?, what("quaternion"))
                .py()?;
            self.world.set_attitude(b, f, q).py()
        } else if let Some(m) = matrix {
            let m = matrix3(m, &what("matrix"))?;
            self.world.set_attitude_matrix(b, f, &m).py()
        } else if let Some(q) = right_quaternion {
            let q = array4(q, &what("right_quaternion"))?;
            self.world.set_attitude_right_quaternion(b, f, q).py()
        } else {
            Ok(())
        }
    }

    /// Sets the angular velocity (rad/s, in ``frame``'s own axes) of the body frame
    /// ``frame`` relative to the integration frame; as ``set_position``.
    fn set_attitude_rate(&mut self, body: &str, frame: &str, ang_vel: &Bound<'_, PyAny>) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let ang_vel = vector3(ang_vel, &|| format!("frame '{frame}' ang_vel"))?;
        self.world.set_attitude_rate(b, f, ang_vel).py()
    }

    /// Sets the state ``items`` (a name or a list of names: ``"position"``, ``"velocity"``,
    /// ``"attitude"``, ``"rate"``, ``"translational"``, ``"rotational"``, ``"all"``) of the
    /// body frame ``frame`` relative to the integration frame at once, and makes ``frame``
    /// their source. Every named item needs its value and no other value may be given:
    /// position ↔ ``position`` (m), velocity ↔ ``velocity`` (m/s), attitude ↔ exactly one of
    /// ``quaternion`` / ``matrix`` / ``right_quaternion``, rate ↔ ``ang_vel`` (rad/s, the
    /// frame's own axes).
    ///
    /// Raises InvalidValueError (unknown item name, missing or extra value, shape),
    /// NonFiniteError, InvalidQuaternionError, InvalidMatrixError, TopologyError (``frame``
    /// not a body frame of ``body``'s tree), UnknownNameError.
    #[pyo3(signature = (
        body, frame, items, *, position=None, velocity=None, quaternion=None, matrix=None,
        right_quaternion=None, ang_vel=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn set_state(
        &mut self,
        body: &str,
        frame: &str,
        items: &Bound<'_, PyAny>,
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        right_quaternion: Option<&Bound<'_, PyAny>>,
        ang_vel: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let items = items_arg(items)?;
        let attitude = AttitudeArgs {
            quaternion,
            matrix,
            right_quaternion,
        };
        let attitude_given = attitude.given().join(", ");
        let values = [
            (StateItems::POSITION, "position", "position", position.is_some()),
            (StateItems::VELOCITY, "velocity", "velocity", velocity.is_some()),
            (
                StateItems::ATTITUDE,
                "attitude",
                if attitude.is_given() {
                    attitude_given.as_str()
                } else {
                    "quaternion, matrix or right_quaternion"
                },
                attitude.is_given(),
            ),
            (StateItems::RATE, "rate", "ang_vel", ang_vel.is_some()),
        ];
        let mut problems = Vec::new();
        for (item, item_name, argument, given) in values {
            match (items.contains(item), given) {
                (true, false) => problems.push(format!(
                    "item '{item_name}' is named in items but no {argument} was given"
                )),
                (false, true) => problems.push(format!(
                    "{argument} was given but item '{item_name}' is not named in items"
                )),
                _ => {}
            }
        }
        if !problems.is_empty() {
            return Err(invalid_value(
                format!("set_state of frame '{frame}'"),
                problems.join("; "),
            ));
        }
        let state = forms::frame_state(
            frame,
            &FrameState::identity(),
            position,
            velocity,
            attitude,
            ang_vel,
        )?;
        self.world.set_state(b, items, &state, f).py()
    }

    /// Makes the body frame ``frame`` the source of ``items`` (names as in ``set_state``)
    /// for ``body``'s tree without setting them; they must already be initialized in
    /// ``frame`` (else IncompleteStateError).
    fn set_state_source(&mut self, body: &str, frame: &str, items: &Bound<'_, PyAny>) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        let items = items_arg(items)?;
        self.world.set_state_source(b, items, f).py()
    }

    // --- body actions (staged initialization) ---------------------------------------------

    /// Applies body actions in JEOD's staged order (spec §3.1.1.6–7, JEOD's ``BodyAction``
    /// family) and returns ``{"applied": [names in the order applied], "passes": n}``: first
    /// every mass-property action, then every attachment, then the state initializations in
    /// passes over the list — each pass applies every one whose reference has the state it
    /// needs — until all are applied. The result does not depend on the order of the list.
    ///
    /// ``actions``: a list of dicts spelled as in a scenario file (docs/scenarios.md), each
    /// with an optional ``name`` (unique; default the initializer's name, else
    /// ``actions[k]``) and exactly one of
    ///
    /// - ``"initialize"``: an ``[[initializers]]`` entry, as :meth:`initialize` takes it;
    /// - ``"attach"``: an ``[[attachments]]`` entry (``child``, ``parent``, and
    ///   ``child_point`` with ``parent_point``, or ``position`` with an optional
    ///   ``orientation``);
    /// - ``"set_mass"``: the ``set_mass`` event's table (``body``, ``mass``,
    ///   ``center_of_mass``, one of ``inertia`` / ``principal_moments`` [+
    ///   ``principal_axes``] / ``inertia_about_structure_origin``, optional ``body_axes``).
    ///
    /// Raises ActionError when the state initializations left never become ready: they wait
    /// for each other in a cycle (the message names the actions of the cycle), or for a state
    /// no action sets (the message names each action, the frame and the items it waits for).
    /// Raises InvalidValueError (an unknown key, a missing key — each with its path —, a
    /// wrong combination of values; an action that fails when applied, its message naming the
    /// action and the engine's reason), DuplicateNameError (two actions of one name),
    /// NonFiniteError, InvalidQuaternionError, InvalidMatrixError, InvalidInertiaError,
    /// UnknownNameError (an Euler sequence), TypeError (a value of the wrong type). On any
    /// error nothing changes.
    fn apply_actions<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let actions = crate::actions::body_actions(actions)?;
        let report = self.world.apply_actions(&actions).py()?;
        crate::actions::report_to_py(py, &report)
    }

    /// Initializes state items of a body frame now — before a run or between steps (a state
    /// override) — relative to any reference, and propagates the body's tree. ``state`` is a
    /// dict spelled as an ``[[initializers]]`` entry of a scenario file (docs/scenarios.md;
    /// angles in degrees in the keys named ``*_deg``):
    ///
    /// - ``body`` (required) and ``frame``: the subject body frame, by its short name
    ///   (``"composite_body"`` — the default —, ``"structure"``, ``"core_body"``, a vehicle
    ///   point) or its full name (a body frame of the body's tree);
    /// - exactly one reference: ``reference`` (a frame name: inertial, planet-fixed, another
    ///   vehicle's body frame, any frame); ``lvlh = {"vehicle": v, "planet": p}``, the LVLH
    ///   frame of ``v``'s composite body relative to ``p``'s inertial frame (z to the planet
    ///   centre, y along −h); or ``ned = {"planet": p, "latitude_deg", "longitude_deg",
    ///   "altitude": m, "shape": "wgs84" | "spherical" | radius | {"equatorial_radius",
    ///   "flattening"}}``, the NED frame of a site fixed in ``p``'s planet-fixed frame
    ///   (default shape WGS-84 for the Earth, else a sphere of the planet's radius);
    /// - the values, one of: ``position`` (m, reference axes) and ``velocity`` (m/s, the
    ///   derivative seen in the reference frame) — translational; ``attitude`` (T_reference_subject
    ///   as ``{"quaternion": [s, x, y, z]}`` (left), ``{"right_quaternion": ...}``,
    ///   ``{"matrix": rows}`` or ``{"euler_sequence": name, "euler_angles_deg": [..]}``) and
    ///   ``ang_vel`` (rad/s, relative to the reference, subject axes) — rotational; all four
    ///   — full; or ``elements``: ``{"set": n, ...}`` with JEOD's element set n
    ///   (``semi_major_axis``, ``inclination_deg``, …; ``planet_radius`` for the altitudes of
    ///   sets 4, 5 and 11), relative to a planet's inertial or planet-fixed frame (the
    ///   ``reference``).
    ///
    /// The state relative to the integration frame follows by composition with the
    /// reference's state (its motion included: ω × r for rotating frames).
    ///
    /// Raises ActionError (the reference needs a state that is not initialized yet, e.g. a
    /// vehicle's LVLH frame before the vehicle has a position and velocity),
    /// InvalidValueError (an unknown key, a missing key — each with its path —, a wrong
    /// combination of values, a reference in the body's own tree, elements relative to a
    /// frame that is not a planet's, no environment for LVLH / NED / elements),
    /// UnknownNameError, TopologyError, NonFiniteError, InvalidQuaternionError,
    /// InvalidMatrixError, TypeError. On any error nothing changes.
    fn initialize(&mut self, state: &Bound<'_, PyAny>) -> PyResult<()> {
        let init = crate::actions::state_init(state, "argument 'state'")?;
        self.world.initialize_now(&init).py()
    }

    // --- propagation and the integration frame -------------------------------------------

    /// Propagates the set items of ``body``'s tree from their sources to the root's
    /// integrated frame and to every body frame, in the order attitude, rate, position,
    /// velocity; an item whose prerequisites are unknown stays where it was set. Returns the
    /// names of the items now known at the integrated frame (in the order position,
    /// velocity, attitude, rate).
    fn propagate_state(&mut self, body: &str) -> PyResult<Vec<&'static str>> {
        let id = self.body_id(body)?;
        Ok(item_names(self.world.propagate_state(id).py()?))
    }

    /// ``propagate_state``, then IncompleteStateError unless all four items are known at
    /// the integrated frame. The error is raised *after* the partial propagation, which is
    /// kept (the engine's behaviour).
    fn propagate_full_state(&mut self, body: &str) -> PyResult<()> {
        let id = self.body_id(body)?;
        self.world.propagate_full_state(id).py()
    }

    /// The names of the initialized items of the body frame ``frame`` (in the order
    /// position, velocity, attitude, rate). TopologyError for a frame that is not a body
    /// frame.
    fn initialized_items(&self, frame: &str) -> PyResult<Vec<&'static str>> {
        let id = self.frame_id(frame)?;
        Ok(item_names(self.world.initialized_items(id).py()?))
    }

    /// Moves ``body``'s whole tree to the integration frame ``frame`` (inertial, connected to
    /// the old one), keeping every body frame's state relative to the rest of the world.
    /// Pending set items are propagated first. A tree without state only moves its frames.
    ///
    /// Raises TopologyError (not inertial, not connected), InvalidValueError (a body frame),
    /// IncompleteStateError (a partial state cannot be carried over), UnknownNameError.
    fn switch_integration_frame(&mut self, body: &str, frame: &str) -> PyResult<()> {
        let (b, f) = self.target(body, frame)?;
        self.world.switch_integration_frame(b, f).py()
    }

    // --- queries -------------------------------------------------------------------------

    /// The state of ``frame`` relative to its parent (for a body frame: relative to the
    /// integration frame); items not initialized hold whatever was there (a new frame: the
    /// identity state).
    fn state(&self, frame: &str) -> PyResult<PyFrameState> {
        let id = self.frame_id(frame)?;
        Ok((*self.world.frames().get(id).py()?.state()).into())
    }

    /// The state of ``subject`` relative to ``reference`` (JEOD relative state, as
    /// :meth:`FrameTree.relative_state`). TopologyError if the frames are not connected.
    fn relative_state(&self, subject: &str, reference: &str) -> PyResult<PyFrameState> {
        Ok(self
            .world
            .frames()
            .relative_state_by_name(subject, reference)
            .py()?
            .into())
    }

    /// The names of the body frames of ``body``: structure, core_body, composite_body, then
    /// the vehicle points in registration order.
    fn body_frames(&self, body: &str) -> PyResult<Vec<String>> {
        self.body(body)?
            .frames()
            .iter()
            .map(|f| self.frame_name(f.frame))
            .collect()
    }

    /// The name of ``body``'s integration frame.
    fn integration_frame(&self, body: &str) -> PyResult<String> {
        self.frame_name(self.body(body)?.integration_frame())
    }

    /// The name of the body frame ``body`` integrates (would integrate, for an attached
    /// child): ``<body>.composite_body`` or ``<body>.structure``.
    fn integrated_frame(&self, body: &str) -> PyResult<String> {
        self.frame_name(self.body(body)?.integrated_frame())
    }

    /// The options of ``body``: a dict with ``integrated`` (``"composite_body"`` or
    /// ``"structure"``), ``translational_dynamics``, ``rotational_dynamics``,
    /// ``compute_point_derivatives``.
    fn body_options<'py>(&self, py: Python<'py>, body: &str) -> PyResult<Bound<'py, PyDict>> {
        let o = *self.body(body)?.options();
        let d = PyDict::new(py);
        d.set_item("integrated", integrated_name(o.integrated))?;
        d.set_item("translational_dynamics", o.translational_dynamics)?;
        d.set_item("rotational_dynamics", o.rotational_dynamics)?;
        d.set_item("compute_point_derivatives", o.compute_point_derivatives)?;
        Ok(d)
    }

    /// The name of the body ``body`` is attached to, None for a root.
    fn parent_body(&self, body: &str) -> PyResult<Option<String>> {
        self.body(body)?.parent().map(|p| self.body_name(p)).transpose()
    }

    /// The names of the bodies attached to ``body``, in the order they were attached.
    fn child_bodies(&self, body: &str) -> PyResult<Vec<String>> {
        self.body(body)?
            .children()
            .iter()
            .map(|&c| self.body_name(c))
            .collect()
    }

    /// The name of the root of the body tree ``body`` belongs to (``body`` for a root).
    fn root_body(&self, body: &str) -> PyResult<String> {
        let id = self.body_id(body)?;
        self.body_name(self.world.root_body(id).py()?)
    }

    /// The core mass properties of ``body`` (the body alone), in its structural frame.
    fn core(&self, body: &str) -> PyResult<PyMassProperties> {
        let mass = self.body(body)?.mass();
        Ok((*self.world.mass().get(mass).py()?.core()).into())
    }

    /// The composite mass properties of ``body`` (with everything attached below it), in its
    /// structural frame and core body axes.
    fn composite(&self, body: &str) -> PyResult<PyMassProperties> {
        let mass = self.body(body)?.mass();
        Ok((*self.world.mass().get(mass).py()?.composite()).into())
    }

    /// All body names, depth first (every parent before the bodies attached to it): roots
    /// in alphabetical order, children in the order they were attached.
    fn bodies(&self) -> PyResult<Vec<String>> {
        let mut roots: Vec<(&str, BodyId)> = self
            .world
            .bodies()
            .filter(|(_, b)| b.parent().is_none())
            .map(|(id, b)| (b.name(), id))
            .collect();
        roots.sort_by(|a, b| a.0.cmp(b.0));
        let mut stack: Vec<BodyId> = roots.into_iter().rev().map(|(_, id)| id).collect();
        let mut out = Vec::new();
        while let Some(id) = stack.pop() {
            let body = self.world.body(id).py()?;
            out.push(body.name().to_owned());
            stack.extend(body.children().iter().rev());
        }
        Ok(out)
    }

    /// All frame names (body frames included), depth first: roots in alphabetical order,
    /// children in the order they were added.
    fn frame_names(&self) -> PyResult<Vec<String>> {
        depth_first_names(self.world.frames())
    }

    /// The name of the parent of ``frame`` (for a body frame: the integration frame), None
    /// for a root.
    fn frame_parent(&self, frame: &str) -> PyResult<Option<String>> {
        let id = self.frame_id(frame)?;
        self.world
            .frames()
            .get(id)
            .py()?
            .parent()
            .map(|p| self.frame_name(p))
            .transpose()
    }

    // --- time, integration method, gravity ------------------------------------------------

    /// Advances every root body by ``seconds`` (s) — one step of the integration method
    /// (``integrator``), rounded once to the nanosecond and added exactly to the clock. For
    /// each root body: the loads of its tree are collected, its integrated frame's state is
    /// integrated, then every body frame is propagated and the vehicle-point derivatives
    /// (``frame_derivatives``) are computed. Every root body needs a full state (position,
    /// velocity, attitude, rate) propagated to its integrated frame.
    ///
    /// Raises IncompleteStateError (a root body without a full state), NonFiniteError /
    /// TimeError (``seconds`` NaN, infinite, below 1 ns or above 2e10 s), NonFiniteError
    /// (the integrated state became non-finite). On error nothing changes: states and
    /// clock stay as they were.
    fn step(
        &mut self,
        #[pyo3(from_py_with = crate::convert::float_arg::seconds)] seconds: f64,
    ) -> PyResult<()> {
        let step = duration_from_seconds(seconds, "argument 'seconds'").py()?;
        self.world.step(step).map_err(|e| self.step_error(e))
    }

    /// Attaches user states to the body ``body``: values ``initial`` (floats) integrated
    /// with the body's tree by the same integrator, at the same stages (spec §3.1's associated
    /// integrable objects), also while the body is attached to another (JEOD moves them to the
    /// root). ``derivative(t, position, velocity, quaternion, ang_vel, values)`` gets the stage
    /// time (s), the integrated-frame state of the body's tree at that stage (its root's;
    /// numpy-free lists: m, m/s, left quaternion, rad/s in body axes) and the values, and returns their
    /// time derivatives (a sequence of the same length). An exception it raises is re-raised
    /// by the step, which then changes nothing. Replaces any user states the body had.
    fn set_user_states(
        &mut self,
        body: &str,
        #[pyo3(from_py_with = crate::convert::float_arg::initial)] initial: Vec<f64>,
        derivative: Py<PyAny>,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        let stash = self.user_state_error.clone();
        let f: dynbody::world::UserStateDerivative = Arc::new(move |t, state, y, dy| {
            Python::attach(|py| {
                let q = state.attitude.quaternion();
                let n = dy.len();
                let call = || -> PyResult<Vec<f64>> {
                    let out = derivative.call1(
                        py,
                        (
                            t,
                            [state.position.x, state.position.y, state.position.z],
                            [state.velocity.x, state.velocity.y, state.velocity.z],
                            [q.w, q.i, q.j, q.k],
                            [state.ang_vel.x, state.ang_vel.y, state.ang_vel.z],
                            y.to_vec(),
                        ),
                    )?;
                    let values = crate::convert::floats(out.bind(py), "the user-state derivative's result")?;
                    if values.len() != n {
                        return Err(invalid_value(
                            "the user-state derivative's result".to_string(),
                            format!("has {} values, the user states have {n}", values.len()),
                        ));
                    }
                    Ok(values)
                };
                match call() {
                    Ok(values) => dy.copy_from_slice(&values),
                    Err(e) => {
                        dy.fill(f64::NAN);
                        if let Ok(mut slot) = stash.lock() {
                            slot.get_or_insert(e);
                        }
                    }
                }
            })
        });
        self.world.set_user_states(id, initial, f).py()
    }

    /// The current user-state values of ``body`` (None when it has none).
    fn user_states(&self, body: &str) -> PyResult<Option<Vec<f64>>> {
        let id = self.body_id(body)?;
        Ok(self.world.user_states(id).map(<[f64]>::to_vec))
    }

    /// Runs for ``duration`` (s) from the current time with steps of ``step`` (s); the last
    /// step is shortened so that the run ends exactly at ``time + duration`` (the clock is
    /// exact to the nanosecond, so 1000 steps of 0.01 s end exactly 10 s later). Returns the
    /// number of steps taken. ``duration`` 0 takes no step.
    ///
    /// The GIL is released while stepping (other Python threads run; touching this World
    /// from one of them meanwhile raises RuntimeError "Already mutably borrowed") and Ctrl-C is
    /// honoured every 10 000 steps. Errors as ``step``; on an error (or KeyboardInterrupt)
    /// the world keeps the state of the last completed step.
    fn run(
        &mut self,
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::float_arg::duration)] duration: f64,
        #[pyo3(from_py_with = crate::convert::float_arg::step)] step: f64,
    ) -> PyResult<u64> {
        let step = duration_from_seconds(step, "argument 'step'").py()?;
        if duration == 0.0 {
            return Ok(0);
        }
        let duration = duration_from_seconds(duration, "argument 'duration'").py()?;
        let end = self.world.clock().elapsed() + duration;
        let mut total = 0;
        loop {
            let world = &mut self.world;
            let (taken, result, done) = py.detach(|| step_towards(world, end, step, RUN_CHUNK));
            total += taken;
            result.map_err(|e| self.step_error(e))?;
            if done {
                return Ok(total);
            }
            py.check_signals()?;
        }
    }

    /// Simulation time: seconds elapsed since the start epoch (rounded once from the exact
    /// integer nanoseconds).
    #[getter]
    fn time(&self) -> f64 {
        self.world.clock().elapsed_seconds()
    }

    /// Simulation time, exact: integer nanoseconds since the start epoch.
    #[getter]
    fn time_nanoseconds(&self) -> i128 {
        self.world.clock().elapsed().total_nanoseconds()
    }

    /// The start epoch of the clock (``time`` counts from it; default 2000-01-01T12:00:00
    /// TT). See ``now`` for the current epoch.
    #[getter]
    fn epoch(&self) -> PyEpoch {
        PyEpoch::from_engine(self.world.clock().start())
    }

    /// The current epoch: start epoch + ``time`` (exact).
    fn now(&self) -> PyEpoch {
        PyEpoch::from_engine(self.world.clock().now())
    }

    /// Restarts the clock at ``epoch`` (an :class:`Epoch` or epoch text such as
    /// ``"2026-12-12T00:00:00 UTC"``): ``epoch`` becomes the start epoch and ``time`` 0.
    /// Meant for before a run; states are not changed. Raises TimeError (unparsable text),
    /// TypeError.
    fn set_epoch(&mut self, epoch: &Bound<'_, PyAny>) -> PyResult<()> {
        let epoch = epoch_arg(epoch)?;
        self.world.set_epoch(epoch).py()
    }

    /// Chooses the integration method of every root body by name: ``"euler"``,
    /// ``"symplectic_euler"``, ``"rk2_heun"``, ``"rk2_midpoint"``, ``"rk4"`` (the default),
    /// ``"rkf45"``, ``"rkf78"``, ``"abm4"``, ``"velocity_verlet"``, ``"beeman"``. Multistep
    /// histories restart. Names are case-insensitive (``"RK4"`` is ``"rk4"``). Raises
    /// UnknownNameError (the message lists the names).
    fn set_integrator(&mut self, name: &str) -> PyResult<()> {
        let kind: IntegratorKind = name.parse().py()?;
        self.world.set_integrator(kind);
        Ok(())
    }

    /// The name of the integration method (see ``set_integrator``).
    #[getter]
    fn integrator(&self) -> &'static str {
        self.world.integrator().name()
    }

    /// Discards the multistep histories (``abm4``, ``beeman``): the next step restarts them,
    /// as after an event. Needed only after a discontinuity the engine cannot see (a step
    /// of another size, or a changed state, already restarts them); no effect on one-step
    /// methods.
    fn reset_integrators(&mut self) {
        self.world.reset_integrators();
    }

    /// Sets the gravity field of the equations of motion (every body, in its integration
    /// frame): ``"none"`` (empty space, the default); ``"uniform"`` with ``acceleration``
    /// (m/s², integration-frame axes, shape (3,)); ``"point_mass"`` with ``mu`` (GM, m³/s²)
    /// at the origin of each integration frame. Raises InvalidValueError (unknown kind, a
    /// missing or extra argument, shape), NonFiniteError.
    #[pyo3(signature = (kind="none", *, acceleration=None, mu=None))]
    fn set_gravity(
        &mut self,
        kind: &str,
        acceleration: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::convert::float_arg::opt_mu)] mu: Option<f64>,
    ) -> PyResult<()> {
        let what = || format!("gravity field '{kind}'");
        let field = match (kind, acceleration, mu) {
            ("none", None, None) => GravityField::None,
            ("uniform", Some(a), None) => GravityField::Uniform(vector3(a, &arg("acceleration"))?),
            ("point_mass", None, Some(mu)) => GravityField::PointMass { mu },
            ("none", ..) => return Err(invalid_value(what(), "it takes neither acceleration nor mu")),
            ("uniform", ..) => return Err(invalid_value(what(), "it needs acceleration (and no mu)")),
            ("point_mass", ..) => return Err(invalid_value(what(), "it needs mu (and no acceleration)")),
            _ => {
                return Err(invalid_value(
                    "argument 'kind'".into(),
                    format!("'{kind}' is not a gravity field (expected none, uniform or point_mass)"),
                ))
            }
        };
        self.world.set_gravity(field).py()
    }

    // --- environment: planets and gravity controls ----------------------------------------

    /// Installs the planets (JEOD's Environment): creates the root frame ``SSB.inertial``
    /// (solar-system barycentre, ICRF axes) and, for each planet ``P``, ``P.inertial``
    /// (origin at its centre, ICRF axes, non-rotating) and, when it turns, ``P.pfix``
    /// (planet-fixed). Planets that share a barycentre in the ephemeris (the Earth and the
    /// Moon) hang under that barycentre's frame (``EMBary.inertial``). The frames are set at
    /// the clock's time and kept there by every step. A World has at most one environment;
    /// install it before adding the bodies that integrate in its frames.
    ///
    /// ``planets``: a list of dicts with ``name`` (required; a NAIF name such as
    /// ``"Sun"``, ``"Earth"``, ``"Moon"``, ``"Mars"`` when an ephemeris is used, any name
    /// without), and optionally ``mu`` (GM, m³/s²; default the field's, else DE421's for the
    /// name), ``gravity_field`` (a :class:`GravityField`, a shipped table's name or a table
    /// file's path), ``rotation`` (``"iau2006"`` — the Earth's default —,
    /// ``"rotation_angle_only"``, ``"iau_moon"`` — the Moon's default —, ``"none"``; other
    /// planets do not turn by default), ``eop`` (an :class:`EopTable` or a ``finals2000A``
    /// path, for an Earth rotation; given alone it implies ``"iau2006"``) and ``position``
    /// (m, ICRF, relative to the barycentre; only without an ephemeris, default the origin).
    /// ``ephemeris``: an :class:`Ephemeris` or the path of an SPK file; None: every planet at
    /// its fixed position, at rest.
    ///
    /// Raises InvalidValueError (an unknown key — named —, a bad rotation, ``eop`` without an
    /// Earth rotation, ``position`` with an ephemeris, an environment already installed, a
    /// missing GM), DuplicateNameError (a planet twice, a frame name taken),
    /// EphemerisError (a planet the ephemeris lacks, the clock's epoch outside its span or
    /// the EOP table's), DataFileError, TypeError. Nothing changes on error.
    #[pyo3(signature = (planets, ephemeris=None))]
    fn set_environment(
        &mut self,
        planets: &Bound<'_, PyAny>,
        ephemeris: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let spec = environment_spec(planets, ephemeris)?;
        self.world.set_environment(spec).py()
    }

    /// The names of the environment's planets, in the order given (empty without an
    /// environment).
    fn planet_names(&self) -> Vec<String> {
        self.world
            .environment()
            .map(|e| e.planet_names().map(str::to_owned).collect())
            .unwrap_or_default()
    }

    /// The gravitational parameter GM (m³/s²) the environment uses for ``planet``. Raises
    /// UnknownNameError (no such planet, or no environment).
    fn planet_mu(&self, planet: &str) -> PyResult<f64> {
        self.environment(planet)?.mu(planet).py()
    }

    /// The gravity field of ``planet`` (a :class:`GravityField`), or None when it is a point
    /// mass. Raises UnknownNameError.
    fn planet_gravity_field(&self, planet: &str) -> PyResult<Option<PyGravityField>> {
        Ok(self
            .environment(planet)?
            .field(planet)
            .py()?
            .map(|f| PyGravityField {
                inner: Arc::new(f.clone()),
            }))
    }

    /// ``(inertial, fixed)``: the names of the frames of ``planet`` (or of a barycentre such
    /// as ``"EMBary"``): ``"<name>.inertial"`` and ``"<name>.pfix"`` (None when it does not
    /// turn). Raises UnknownNameError.
    fn planet_frames(&self, planet: &str) -> PyResult<(String, Option<String>)> {
        let (inertial, fixed) = self.environment(planet)?.frames_of(planet).ok_or_else(|| {
            unknown_name(format!(
                "unknown planet '{planet}' (the environment has: {})",
                self.planet_names().join(", ")
            ))
        })?;
        Ok((
            self.frame_name(inertial)?,
            fixed.map(|f| self.frame_name(f)).transpose()?,
        ))
    }

    /// How often (s of simulation time) the slowly varying Earth-orientation terms
    /// (precession–nutation, polar motion, UT1 − TT) are recomputed; None without an
    /// environment. Default 60 s (the pole then lags by ≤ 1e-9 rad, 6 mm at the surface).
    #[getter]
    fn orientation_update_interval(&self) -> Option<f64> {
        self.world.environment().map(|e| e.orientation_update_interval())
    }

    /// Sets ``orientation_update_interval`` (s, ≥ 0; 0 recomputes them at every step).
    /// Raises InvalidValueError (negative, no environment), NonFiniteError.
    fn set_orientation_update_interval(
        &mut self,
        #[pyo3(from_py_with = crate::convert::float_arg::seconds)] seconds: f64,
    ) -> PyResult<()> {
        self.world.set_orientation_update_interval(seconds).py()
    }

    /// Adds or replaces ``body``'s gravity control for ``source`` (a planet's name),
    /// keeping its others (JEOD's gravity controls; allowed between steps too):
    /// ``active``; ``spherical`` (point mass only); ``degree`` / ``order`` of the harmonic
    /// series (default: the field's maximum degree, order = degree; 0 without a field);
    /// ``gradient`` (add this source's gravity gradient, needed by gravity-gradient torque).
    /// Gravity acts on root bodies at the composite centre of mass; the acceleration in the
    /// integration frame is the sources' pull minus that of the frame's origin (see
    /// ``gravity_at_center_of_mass``).
    ///
    /// Raises UnknownNameError (body, source), InvalidValueError (no environment; degree
    /// above the field's maximum — naming the field —, order above the degree, harmonics of
    /// a planet without a field), TypeError. Nothing changes on error.
    #[pyo3(signature = (body, source, *, active=None, spherical=None, degree=None, order=None, gradient=None))]
    #[allow(clippy::too_many_arguments)]
    fn set_gravity_control(
        &mut self,
        py: Python<'_>,
        body: &str,
        source: &Bound<'_, PyAny>,
        active: Option<&Bound<'_, PyAny>>,
        spherical: Option<&Bound<'_, PyAny>>,
        degree: Option<&Bound<'_, PyAny>>,
        order: Option<&Bound<'_, PyAny>>,
        gradient: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        // The keywords are the fields of a `gravity` entry of `[[bodies]]`, read as one.
        let fields = PyDict::new(py);
        fields.set_item("source", source)?;
        for (key, value) in [
            ("active", active),
            ("spherical", spherical),
            ("degree", degree),
            ("order", order),
            ("gradient", gradient),
        ] {
            fields.set_item(key, value)?;
        }
        let spec: GravityControlSpec =
            crate::spec::from_py(fields.as_any(), &format!("gravity control of body '{body}'"))?;
        self.world
            .set_gravity_control(id, dynbody::scenario::call::gravity_control(&spec))
            .py()
    }

    /// Sets all of ``body``'s gravity controls (replacing any it had) and whether it feels
    /// gravity-gradient torque: ``controls`` is a list of dicts spelled as the ``gravity``
    /// entries of ``[[bodies]]`` in a scenario file: ``source`` (required) and optionally
    /// ``active``, ``spherical``, ``degree``, ``order``, ``gradient`` (as
    /// ``set_gravity_control``). Gravity-gradient torque needs a control with
    /// ``gradient=True``. Raises UnknownNameError, InvalidValueError (an unknown key, with its
    /// path; a source twice; the rules of ``set_gravity_control``), TypeError. Nothing
    /// changes on error.
    #[pyo3(signature = (body, controls, gradient_torque=false))]
    fn set_gravity_controls(
        &mut self,
        body: &str,
        controls: &Bound<'_, PyAny>,
        gradient_torque: bool,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        if controls.is_instance_of::<PyDict>() || controls.is_instance_of::<PyString>() {
            return Err(PyTypeError::new_err(
                "argument 'controls' must be a list of gravity-control dicts, not a single dict or str",
            ));
        }
        let specs: Vec<GravityControlSpec> = crate::spec::from_py(controls, "argument 'controls'")?;
        let list = specs
            .iter()
            .map(dynbody::scenario::call::gravity_control)
            .collect();
        self.world.set_gravity_controls(id, list, gradient_torque).py()
    }

    /// ``body``'s gravity controls as given: a list of dicts with ``source``, ``active``,
    /// ``spherical``, ``degree``, ``order`` (None: the defaults) and ``gradient``; empty
    /// when it has none. Raises UnknownNameError.
    fn gravity_controls<'py>(&self, py: Python<'py>, body: &str) -> PyResult<Bound<'py, PyList>> {
        let id = self.body_id(body)?;
        let out = PyList::empty(py);
        if let Some(g) = self.world.gravity_controls(id) {
            for c in g.controls() {
                out.append(gravity_control_to_py(py, c)?)?;
            }
        }
        Ok(out)
    }

    /// Whether ``body`` feels gravity-gradient torque. Raises UnknownNameError.
    fn gravity_gradient_torque(&self, body: &str) -> PyResult<bool> {
        let id = self.body_id(body)?;
        Ok(self
            .world
            .gravity_controls(id)
            .is_some_and(|g| g.gradient_torque()))
    }

    /// Switches ``body``'s gravity-gradient torque (a torque on the root body about its
    /// centre of mass from the gravity gradient of its ``gradient=True`` sources) on or off.
    /// Raises InvalidValueError (on without a control with ``gradient=True``; no
    /// environment), UnknownNameError. Nothing changes on error.
    fn set_gravity_gradient_torque(&mut self, body: &str, on: bool) -> PyResult<()> {
        let id = self.body_id(body)?;
        self.world.set_gravity_gradient_torque(id, on).py()
    }

    /// ``(acceleration, gradient)`` of the environment's gravity at the composite centre of
    /// mass of ``body``'s root now, as the equations of motion see it, in the integration
    /// frame's axes: ``acceleration`` (m/s², (3,)) is the apparent acceleration relative to
    /// the integration frame, ``Σ_s a_s(r) − a_O`` over the active sources, ``a_O`` being the
    /// point-mass pull of the same sources on the frame's origin (a planet does not pull
    /// itself; for a barycentre the mass-weighted mean over its members; zero for
    /// ``SSB.inertial``); ``gradient`` (1/s², (3, 3)) is ∂a/∂r summed over the sources with
    /// ``gradient=True``. Both zero when no active control acts. Raises UnknownNameError,
    /// InvalidValueError (the centre of mass at a source's centre), TopologyError.
    fn gravity_at_center_of_mass<'py>(&self, py: Python<'py>, body: &str) -> PyResult<VectorAndMatrix<'py>> {
        let id = self.body_id(body)?;
        let (a, g) = self.world.gravity_at_center_of_mass(id).py()?;
        Ok((vector_to_py(py, &a), matrix_to_py(py, &g)))
    }

    // --- loads -------------------------------------------------------------------------

    /// Adds a load spelled as a ``[[loads]]`` entry of a scenario file: a dict (or keyword
    /// arguments) with ``body``, ``name``, ``category`` (``"effector"``, ``"environmental"``,
    /// ``"non_transmitted"``; see ``add_force``) and ``force`` (N), ``torque`` (N·m), or
    /// ``force`` with ``point`` (m) and an optional ``torque`` (a wrench), all in the body's
    /// structural frame, and ``active`` (default true). ``add_force``, ``add_torque`` and
    /// ``add_wrench`` are the same with positional arguments.
    ///
    /// Raises UnknownNameError, DuplicateNameError, InvalidValueError (an unknown or missing
    /// key, with its path; a wrong combination), NonFiniteError, TypeError. Nothing changes
    /// on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn add_load(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: LoadSpec = crate::spec::dict_or_kwargs(py, spec, fields, "load")?;
        dynbody::scenario::call::add_load(&mut self.world, &spec, "load").py()
    }

    /// Adds the force ``name`` (N, ``body``'s structural frame, acting through the body's
    /// composite centre of mass; shape (3,)) to ``body``, active. ``category``:
    /// ``"effector"`` (default) or ``"environmental"`` (both transmitted to the body this
    /// one is attached to, with the moment of the force about its centre of mass), or
    /// ``"non_transmitted"`` (acts only while ``body`` is a root). Loads are kept for the
    /// life of the world (switch them off with ``set_load_active``).
    ///
    /// Raises UnknownNameError (body, category), DuplicateNameError (``body`` has a load of
    /// that name), InvalidValueError (name, shape), NonFiniteError.
    #[pyo3(signature = (body, name, value, category="effector"))]
    fn add_force(
        &mut self,
        body: &str,
        name: &str,
        value: &Bound<'_, PyAny>,
        category: &str,
    ) -> PyResult<()> {
        let force = vector3(value, &|| format!("force '{body}.{name}'"))?;
        self.insert_load(body, name, category, Load::Force(force))
    }

    /// Adds the torque ``name`` (N·m, structural frame, a free vector; shape (3,)) to
    /// ``body``; categories and errors as ``add_force``.
    #[pyo3(signature = (body, name, value, category="effector"))]
    fn add_torque(
        &mut self,
        body: &str,
        name: &str,
        value: &Bound<'_, PyAny>,
        category: &str,
    ) -> PyResult<()> {
        let torque = vector3(value, &|| format!("torque '{body}.{name}'"))?;
        self.insert_load(body, name, category, Load::Torque(torque))
    }

    /// Adds the wrench ``name`` to ``body``: a ``force`` (N) applied at ``point`` (m), plus
    /// a ``torque`` (N·m) that does *not* include the force's moment — the collection adds
    /// (point − composite CoM) × force. All in ``body``'s structural frame. Categories and
    /// errors as ``add_force``.
    #[pyo3(signature = (body, name, *, force, point, torque=None, category="effector"))]
    fn add_wrench(
        &mut self,
        body: &str,
        name: &str,
        force: &Bound<'_, PyAny>,
        point: &Bound<'_, PyAny>,
        torque: Option<&Bound<'_, PyAny>>,
        category: &str,
    ) -> PyResult<()> {
        let load = Load::Wrench {
            force: vector3(force, &|| format!("wrench '{body}.{name}' force"))?,
            torque: match torque {
                Some(t) => vector3(t, &|| format!("wrench '{body}.{name}' torque"))?,
                None => Vector3::zeros(),
            },
            point: vector3(point, &|| format!("wrench '{body}.{name}' point"))?,
        };
        self.insert_load(body, name, category, load)
    }

    /// Sets the value of ``body``'s force ``name`` (N, structural frame). Raises
    /// UnknownNameError (body, load), InvalidValueError (the load is not a force; shape),
    /// NonFiniteError.
    fn set_force(&mut self, body: &str, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let id = self.load_handle(body, name)?;
        let force = vector3(value, &|| format!("force '{body}.{name}'"))?;
        self.world.set_load(id, Load::Force(force)).py()
    }

    /// Sets the value of ``body``'s torque ``name`` (N·m, structural frame); as
    /// ``set_force``.
    fn set_torque(&mut self, body: &str, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let id = self.load_handle(body, name)?;
        let torque = vector3(value, &|| format!("torque '{body}.{name}'"))?;
        self.world.set_load(id, Load::Torque(torque)).py()
    }

    /// Changes parts of ``body``'s wrench ``name``: its ``force`` (N), ``torque`` (N·m)
    /// and/or application ``point`` (m); what is not given keeps its value. Raises
    /// UnknownNameError, InvalidValueError (the load is not a wrench; shape),
    /// NonFiniteError.
    #[pyo3(signature = (body, name, *, force=None, torque=None, point=None))]
    fn set_wrench(
        &mut self,
        body: &str,
        name: &str,
        force: Option<&Bound<'_, PyAny>>,
        torque: Option<&Bound<'_, PyAny>>,
        point: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.load_handle(body, name)?;
        let current = self
            .world
            .loads(id.body)
            .py()?
            .iter()
            .nth(id.index)
            .map(|l| l.load);
        let Some(Load::Wrench {
            force: f0,
            torque: t0,
            point: p0,
        }) = current
        else {
            let kind = current.map_or("missing load", |l| l.kind());
            return Err(invalid_value(
                format!("load '{body}.{name}'"),
                format!("it is a {kind}; set_wrench changes wrenches only"),
            ));
        };
        let part = |v: Option<&Bound<'_, PyAny>>, old: Vector3, field: &'static str| -> PyResult<Vector3> {
            match v {
                Some(v) => vector3(v, &|| format!("wrench '{body}.{name}' {field}")),
                None => Ok(old),
            }
        };
        let load = Load::Wrench {
            force: part(force, f0, "force")?,
            torque: part(torque, t0, "torque")?,
            point: part(point, p0, "point")?,
        };
        self.world.set_load(id, load).py()
    }

    /// Switches ``body``'s load ``name`` on or off (an inactive load is kept but not
    /// summed). Raises UnknownNameError.
    fn set_load_active(&mut self, body: &str, name: &str, active: bool) -> PyResult<()> {
        let id = self.load_handle(body, name)?;
        self.world.set_load_active(id, active).py()
    }

    /// The loads of ``body`` in the order they were added: a list of dicts with ``name``,
    /// ``category``, ``kind`` (``"force"``, ``"torque"`` or ``"wrench"``), ``active``, and
    /// the values as float64 arrays of shape (3,), structural frame: ``force`` (N) for a
    /// force, ``torque`` (N·m) for a torque, ``force``, ``torque`` and ``point`` (m) for a
    /// wrench.
    fn loads<'py>(&self, py: Python<'py>, body: &str) -> PyResult<Bound<'py, PyList>> {
        let id = self.body_id(body)?;
        let out = PyList::empty(py);
        for l in self.world.loads(id).py()?.iter() {
            let d = PyDict::new(py);
            d.set_item("name", &l.name)?;
            d.set_item("category", l.category.name())?;
            d.set_item("kind", l.load.kind())?;
            d.set_item("active", l.active)?;
            match &l.load {
                Load::Force(f) => d.set_item("force", vector_to_py(py, f))?,
                Load::Torque(t) => d.set_item("torque", vector_to_py(py, t))?,
                Load::Wrench { force, torque, point } => {
                    d.set_item("force", vector_to_py(py, force))?;
                    d.set_item("torque", vector_to_py(py, torque))?;
                    d.set_item("point", vector_to_py(py, point))?;
                }
            }
            out.append(d)?;
        }
        Ok(out)
    }

    /// ``body``'s collected loads now (as a step would collect them): a dict with, for each
    /// category ``"effector"``, ``"environmental"``, ``"non_transmitted"``, a dict of
    /// ``force`` (N) and ``torque`` (N·m, about ``body``'s composite centre of mass), both
    /// in ``body``'s structural frame — its own active loads plus what the bodies attached
    /// below it transmit (effector and environmental only, with the moment of their forces)
    /// — and the sums over the categories, ``total_force`` and ``total_torque``. For a body
    /// attached to another, its ``non_transmitted`` loads are listed here but do not move
    /// the tree. Raises UnknownNameError.
    fn collected_loads<'py>(&mut self, py: Python<'py>, body: &str) -> PyResult<Bound<'py, PyDict>> {
        let id = self.body_id(body)?;
        let c = self.world.collected_loads(id).py()?;
        let d = PyDict::new(py);
        for category in LoadCategory::ALL {
            let (force, torque) = c.category(category);
            let entry = PyDict::new(py);
            entry.set_item("force", vector_to_py(py, &force))?;
            entry.set_item("torque", vector_to_py(py, &torque))?;
            d.set_item(category.name(), entry)?;
        }
        d.set_item("total_force", vector_to_py(py, &c.total_force()))?;
        d.set_item("total_torque", vector_to_py(py, &c.total_torque()))?;
        Ok(d)
    }

    /// The second derivatives of the body frame ``frame`` computed by the last step, or
    /// None when the last step computed none for it: before the first step, and for every
    /// frame that is not a registered vehicle point (the engine computes them for vehicle
    /// points, spec §3.4.17 — register one at the centre of mass for the body's own) or that
    /// is a point of an attached body whose ``compute_point_derivatives`` is off. They are
    /// not recomputed when a state is set between steps. A dict of float64 arrays
    /// of shape (3,): ``acceleration`` (m/s², of the frame's origin relative to the
    /// integration frame, integration-frame axes), ``non_gravitational_acceleration``
    /// (m/s², what an accelerometer there senses, integration-frame axes),
    /// ``angular_acceleration`` (rad/s², relative to the integration frame, the frame's own
    /// axes). Raises UnknownNameError.
    fn frame_derivatives<'py>(&self, py: Python<'py>, frame: &str) -> PyResult<Option<Bound<'py, PyDict>>> {
        let id = self.frame_id(frame)?;
        let Some(fd) = self.world.frame_derivatives(id) else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("acceleration", vector_to_py(py, &fd.acceleration))?;
        d.set_item(
            "non_gravitational_acceleration",
            vector_to_py(py, &fd.non_gravitational_acceleration),
        )?;
        d.set_item("angular_acceleration", vector_to_py(py, &fd.angular_acceleration))?;
        Ok(Some(d))
    }

    fn __repr__(&self) -> PyResult<String> {
        let bodies = self.bodies()?;
        const SHOWN: usize = 8;
        let mut listed: Vec<String> = bodies.iter().take(SHOWN).map(|n| format!("'{n}'")).collect();
        if bodies.len() > SHOWN {
            listed.push("...".into());
        }
        let noun = if bodies.len() == 1 { "body" } else { "bodies" };
        Ok(format!(
            "World({} frames, {} {noun}: {})",
            self.world.frames().len(),
            bodies.len(),
            listed.join(", ")
        ))
    }
}

/// The attachment geometry from the keyword forms: an explicit pose (position, with at most
/// one of matrix, quaternion) or both mated points.
pub(crate) fn attach_geometry<'a>(
    child: &str,
    parent: &str,
    position: Option<&Bound<'_, PyAny>>,
    matrix: Option<&Bound<'_, PyAny>>,
    quaternion: Option<&Bound<'_, PyAny>>,
    child_point: Option<&'a str>,
    parent_point: Option<&'a str>,
) -> PyResult<AttachGeometry<'a>> {
    let geometry_what = || format!("geometry of the attachment of body '{child}' to '{parent}'");
    let explicit = position.is_some() || matrix.is_some() || quaternion.is_some();
    match (explicit, position, child_point, parent_point) {
        (false, _, Some(child_point), Some(parent_point)) => Ok(AttachGeometry::Points {
            child_point,
            parent_point,
        }),
        (true, Some(position), None, None) => {
            let pose_what = || format!("pose of body '{child}' in '{parent}'");
            Ok(AttachGeometry::Pose(forms::pose(
                &pose_what, position, matrix, quaternion,
            )?))
        }
        (true, None, None, None) => Err(invalid_value(
            geometry_what(),
            "a matrix or quaternion needs the position of the child's structural origin too",
        )),
        _ => Err(invalid_value(
            geometry_what(),
            "give either position (with at most one of matrix, quaternion) or both child_point \
             and parent_point",
        )),
    }
}
