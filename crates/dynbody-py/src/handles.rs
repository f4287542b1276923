//! `Body` and `Frame`: handles of one DynBody and one frame of a `World`, returned by
//! `World.body(name)` and `World.frame(name)`, with the body's or frame's attributes and
//! operations as methods (`station.state("structure")`, `station.attach_child("pod", ...)`,
//! `frame.relative_to("Earth.inertial")`).
//!
//! A handle is the World and a name, nothing more: every attribute is read from the World
//! when asked, and every method is the World's method of the same meaning with this body or
//! frame filled in (called through Python, so the arguments, rules and errors are exactly
//! the World's). A handle whose body or frame was removed raises UnknownNameError.

use pyo3::call::PyCallArgs;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::world::PyWorld;

/// The World's method `name` called with `args` and `kwargs`.
fn call<'py>(
    world: &Bound<'py, PyWorld>,
    name: &str,
    args: impl PyCallArgs<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    world.as_any().call_method(name, args, kwargs)
}

/// The hash of a handle: its World's identity and the name (as `__eq__` compares them).
fn handle_hash(world: &Py<PyWorld>, name: &str) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (world.as_ptr() as usize, name).hash(&mut h);
    h.finish()
}

/// A DynBody of a World, by name (``World.body(name)``).
#[pyclass(name = "Body", module = "dynbody", frozen)]
pub struct PyBody {
    world: Py<PyWorld>,
    name: String,
}

/// A frame of a World, by name (``World.frame(name)``).
#[pyclass(name = "Frame", module = "dynbody", frozen)]
pub struct PyFrame {
    world: Py<PyWorld>,
    name: String,
}

impl PyBody {
    /// The handle of `name` in `world` (which must have that body).
    pub(crate) fn of(world: &Bound<'_, PyWorld>, name: &str) -> PyResult<Self> {
        call(world, "root_body", (name,), None)?;
        Ok(Self {
            world: world.clone().unbind(),
            name: name.to_owned(),
        })
    }

    /// The full name of the body frame `frame` (a short name: `"structure"`, `"core_body"`,
    /// `"composite_body"`, a vehicle point; or a full name of one of the body's frames).
    fn frame_name(&self, world: &Bound<'_, PyWorld>, frame: &str) -> PyResult<String> {
        let frames: Vec<String> = call(world, "body_frames", (&self.name,), None)?.extract()?;
        if frames.iter().any(|f| f == frame) {
            return Ok(frame.to_owned());
        }
        let full = format!("{}.{frame}", self.name);
        if frames.contains(&full) {
            return Ok(full);
        }
        Err(crate::errors::unknown_name(format!(
            "body '{}' has no frame '{frame}' (its frames: {})",
            self.name,
            frames.join(", ")
        )))
    }

    fn optional_body(
        py: Python<'_>,
        world: &Bound<'_, PyWorld>,
        name: Option<String>,
    ) -> PyResult<Option<Py<PyBody>>> {
        name.map(|n| Py::new(py, PyBody::of(world, &n)?)).transpose()
    }
}

#[pymethods]
impl PyBody {
    /// The body's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The World it belongs to.
    #[getter]
    fn world(&self, py: Python<'_>) -> Py<PyWorld> {
        self.world.clone_ref(py)
    }

    /// The state of the body frame ``frame`` (default ``"composite_body"``; a short name or
    /// one of the body's full frame names) relative to its parent, the integration frame
    /// (``World.state``).
    #[pyo3(signature = (frame="composite_body"))]
    fn state<'py>(&self, py: Python<'py>, frame: &str) -> PyResult<Bound<'py, PyAny>> {
        let world = self.world.bind(py);
        call(world, "state", (self.frame_name(world, frame)?,), None)
    }

    /// The state of the body frame ``frame`` relative to the frame ``reference``
    /// (``World.relative_state``).
    #[pyo3(signature = (reference, frame="composite_body"))]
    fn relative_state<'py>(
        &self,
        py: Python<'py>,
        reference: &str,
        frame: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let world = self.world.bind(py);
        call(
            world,
            "relative_state",
            (self.frame_name(world, frame)?, reference),
            None,
        )
    }

    /// The handle of the body frame ``frame`` (a short or full name).
    fn frame(&self, py: Python<'_>, frame: &str) -> PyResult<PyFrame> {
        let world = self.world.bind(py);
        PyFrame::of(world, &self.frame_name(world, frame)?)
    }

    /// The full names of the body's frames (``World.body_frames``).
    #[getter]
    fn frames<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "body_frames", (&self.name,), None)
    }

    /// The body's own mass properties (``World.core``).
    #[getter]
    fn core<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "core", (&self.name,), None)
    }

    /// The mass properties of the body and everything attached below it
    /// (``World.composite``).
    #[getter]
    fn composite<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "composite", (&self.name,), None)
    }

    /// The body it is attached to (None for a root).
    #[getter]
    fn parent(&self, py: Python<'_>) -> PyResult<Option<Py<PyBody>>> {
        let world = self.world.bind(py);
        let parent: Option<String> = call(world, "parent_body", (&self.name,), None)?.extract()?;
        Self::optional_body(py, world, parent)
    }

    /// The bodies attached directly to it.
    #[getter]
    fn children(&self, py: Python<'_>) -> PyResult<Vec<PyBody>> {
        let world = self.world.bind(py);
        let names: Vec<String> = call(world, "child_bodies", (&self.name,), None)?.extract()?;
        names.iter().map(|n| PyBody::of(world, n)).collect()
    }

    /// The root of its tree (itself when it is a root).
    #[getter]
    fn root(&self, py: Python<'_>) -> PyResult<PyBody> {
        let world = self.world.bind(py);
        let root: String = call(world, "root_body", (&self.name,), None)?.extract()?;
        PyBody::of(world, &root)
    }

    /// Its integration frame.
    #[getter]
    fn integration_frame(&self, py: Python<'_>) -> PyResult<PyFrame> {
        let world = self.world.bind(py);
        let frame: String = call(world, "integration_frame", (&self.name,), None)?.extract()?;
        PyFrame::of(world, &frame)
    }

    /// ``World.body_options``.
    #[getter]
    fn options<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "body_options", (&self.name,), None)
    }

    /// ``World.loads``.
    #[getter]
    fn loads<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "loads", (&self.name,), None)
    }

    /// ``World.collected_loads``.
    #[getter]
    fn collected_loads<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "collected_loads", (&self.name,), None)
    }

    /// Attaches this body (with its subtree) to ``parent`` in flight, momentum conserved:
    /// ``World.attach(this, parent, **geometry)``.
    #[pyo3(signature = (parent, **geometry))]
    fn attach_to(&self, py: Python<'_>, parent: &str, geometry: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        call(self.world.bind(py), "attach", (&self.name, parent), geometry).map(|_| ())
    }

    /// Attaches ``child`` to this body in flight: ``World.attach(child, this, **geometry)``.
    #[pyo3(signature = (child, **geometry))]
    fn attach_child(
        &self,
        py: Python<'_>,
        child: &str,
        geometry: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        call(self.world.bind(py), "attach", (child, &self.name), geometry).map(|_| ())
    }

    /// Detaches this body from its parent: ``World.detach(this)``.
    fn detach(&self, py: Python<'_>) -> PyResult<()> {
        call(self.world.bind(py), "detach", (&self.name,), None).map(|_| ())
    }

    /// Holds this body's tree to ``frame``: ``World.attach_to_frame(this, frame, **options)``.
    #[pyo3(signature = (frame, **options))]
    fn attach_to_frame(
        &self,
        py: Python<'_>,
        frame: &str,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        call(
            self.world.bind(py),
            "attach_to_frame",
            (&self.name, frame),
            options,
        )
        .map(|_| ())
    }

    /// Releases a kinematic hold: ``World.detach_from_frame(this)``.
    fn detach_from_frame(&self, py: Python<'_>) -> PyResult<()> {
        call(self.world.bind(py), "detach_from_frame", (&self.name,), None).map(|_| ())
    }

    /// Sets state items of the body frame ``frame``: ``World.set_state(this, frame, items,
    /// **values)``.
    #[pyo3(signature = (frame, items, **values))]
    fn set_state(
        &self,
        py: Python<'_>,
        frame: &str,
        items: &Bound<'_, PyAny>,
        values: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let world = self.world.bind(py);
        let frame = self.frame_name(world, frame)?;
        call(world, "set_state", (&self.name, frame, items), values).map(|_| ())
    }

    /// Initializes a state now, spelled as an ``[[initializers]]`` entry without ``body``:
    /// ``World.initialize({"body": this, **spec})``.
    #[pyo3(signature = (**spec))]
    fn initialize(&self, py: Python<'_>, spec: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let full = PyDict::new(py);
        if let Some(spec) = spec {
            full.update(spec.as_mapping())?;
        }
        full.set_item("body", &self.name)?;
        call(self.world.bind(py), "initialize", (full,), None).map(|_| ())
    }

    /// Adds a load, spelled as a ``[[loads]]`` entry without ``body``:
    /// ``World.add_load(body=this, **spec)``.
    #[pyo3(signature = (**spec))]
    fn add_load(&self, py: Python<'_>, spec: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let full = PyDict::new(py);
        if let Some(spec) = spec {
            full.update(spec.as_mapping())?;
        }
        full.set_item("body", &self.name)?;
        call(self.world.bind(py), "add_load", (full,), None).map(|_| ())
    }

    fn __repr__(&self) -> String {
        format!("Body({:?})", self.name)
    }

    /// Two handles are equal when they name the same body of the same World.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyBody>()
            .is_ok_and(|o| o.get().world.is(&self.world) && o.get().name == self.name)
    }

    fn __hash__(&self) -> u64 {
        handle_hash(&self.world, &self.name)
    }
}

impl PyFrame {
    /// The handle of `name` in `world` (which must have that frame).
    pub(crate) fn of(world: &Bound<'_, PyWorld>, name: &str) -> PyResult<Self> {
        call(world, "frame_parent", (name,), None)?;
        Ok(Self {
            world: world.clone().unbind(),
            name: name.to_owned(),
        })
    }
}

#[pymethods]
impl PyFrame {
    /// The frame's name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The World it belongs to.
    #[getter]
    fn world(&self, py: Python<'_>) -> Py<PyWorld> {
        self.world.clone_ref(py)
    }

    /// Its parent frame (None for a root).
    #[getter]
    fn parent(&self, py: Python<'_>) -> PyResult<Option<PyFrame>> {
        let world = self.world.bind(py);
        let parent: Option<String> = call(world, "frame_parent", (&self.name,), None)?.extract()?;
        parent.map(|p| PyFrame::of(world, &p)).transpose()
    }

    /// Its state relative to its parent (``World.state``).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(self.world.bind(py), "state", (&self.name,), None)
    }

    /// Its state relative to the frame ``reference`` (``World.relative_state``).
    fn relative_to<'py>(&self, py: Python<'py>, reference: &str) -> PyResult<Bound<'py, PyAny>> {
        call(
            self.world.bind(py),
            "relative_state",
            (&self.name, reference),
            None,
        )
    }

    fn __repr__(&self) -> String {
        format!("Frame({:?})", self.name)
    }

    /// Two handles are equal when they name the same frame of the same World.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyFrame>()
            .is_ok_and(|o| o.get().world.is(&self.world) && o.get().name == self.name)
    }

    fn __hash__(&self) -> u64 {
        handle_hash(&self.world, &self.name)
    }
}

#[pymethods]
impl PyWorld {
    /// The handle of the DynBody ``name``: its attributes and operations as methods
    /// (``w.body("station").state("structure")``). Raises UnknownNameError.
    #[pyo3(name = "body")]
    fn body_handle(slf: &Bound<'_, Self>, name: &str) -> PyResult<PyBody> {
        PyBody::of(slf, name)
    }

    /// The handle of the frame ``name`` (``w.frame("Earth.inertial").state``). Raises
    /// UnknownNameError.
    #[pyo3(name = "frame")]
    fn frame_handle(slf: &Bound<'_, Self>, name: &str) -> PyResult<PyFrame> {
        PyFrame::of(slf, name)
    }
}
