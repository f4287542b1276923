//! `World`: the frames, mass bodies and DynBodies of `dynbody::world::World`, addressed by
//! frame and body name. The class and its frame methods are here; its other methods are
//! grouped by domain in the submodules (one `#[pymethods]` block each).

mod bodies;
mod environment;
mod loads;
mod queries;
mod running;
mod states;
mod wheels;

use std::sync::{Arc, Mutex};

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyString};

use dynbody::body::{AttachGeometry, BodyOptions, DynBody, IntegratedFrame, StateItems};
use dynbody::dynamics::GravityField;
use dynbody::env::Environment;
use dynbody::frame::{FrameId, FrameState};
use dynbody::handles::BodyId;
use dynbody::integ::IntegratorKind;
use dynbody::loads::{Load, LoadCategory, LoadId};
use dynbody::math::{LeftQuaternion, Vector3};
use dynbody::scenario::{GravityControlSpec, LoadSpec};
use dynbody::time::duration_from_seconds;
use dynbody::world::World;

use crate::convert::{arg, array4, matrix3, matrix_to_py, vector3, vector_to_py};
use crate::environment::{environment_spec, PyGravityField, VectorAndMatrix};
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
    pub(crate) fn step_error(&self, error: dynbody::Error) -> PyErr {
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
