//! `FrameTree` and `FrameState`: the reference-frame tree of `dynbody::frame`, addressed by
//! frame name.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyString;

use dynbody::frame::{FrameId, FrameState, FrameTree, Reparent};

use crate::convert::{fmt_vec, matrix_to_py, to_array1, vector_to_py};
use crate::errors::IntoPyResult;
use crate::forms::{self, AttitudeArgs};

/// The state of one frame relative to another (read-only).
///
/// For "the state of frame B relative to frame A" (JEOD ``RefFrameState``; SI units):
///
/// - ``position``: m, B's origin relative to A's origin, in A's axes, shape (3,);
/// - ``velocity``: m/s, time derivative of ``position`` as seen in A, in A's axes;
/// - ``quaternion``: JEOD *left transformation quaternion* [s, x, y, z] (scalar first),
///   A→B, whose Hamilton rotation matrix is ``matrix``;
/// - ``right_quaternion``: the conjugate of ``quaternion`` (the convention some other tools use);
/// - ``matrix``: T_A_B, shape (3, 3): v_B = T_A_B · v_A; its rows are B's axes in A;
/// - ``ang_vel``: rad/s, B's angular velocity relative to A, in B's axes.
///
/// Each property returns a new float64 array.
#[pyclass(name = "FrameState", module = "dynbody", frozen)]
pub struct PyFrameState {
    inner: FrameState,
}

#[pymethods]
impl PyFrameState {
    /// Position of the frame's origin relative to the reference origin (m), reference axes.
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_to_py(py, &self.inner.position)
    }

    /// Velocity: derivative of ``position`` as seen in the reference frame (m/s), reference axes.
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_to_py(py, &self.inner.velocity)
    }

    /// Angular velocity relative to the reference frame (rad/s), in this frame's axes.
    #[getter]
    fn ang_vel<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_to_py(py, &self.inner.ang_vel)
    }

    /// Left transformation quaternion [s, x, y, z], reference→this (matrix = T_reference_this).
    #[getter]
    fn quaternion<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.inner.attitude().to_scalar_first())
    }

    /// Right quaternion [s, x, y, z]: the conjugate of ``quaternion``.
    #[getter]
    fn right_quaternion<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.inner.attitude().to_right_scalar_first())
    }

    /// Transformation matrix T_reference_this, shape (3, 3): v_this = T · v_reference.
    #[getter]
    fn matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_to_py(py, self.inner.matrix())
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!(
            "FrameState(position={} m, velocity={} m/s, quaternion={}, ang_vel={} rad/s)",
            fmt_vec(s.position.as_slice()),
            fmt_vec(s.velocity.as_slice()),
            fmt_vec(&s.attitude().to_scalar_first()),
            fmt_vec(s.ang_vel.as_slice()),
        )
    }
}

impl From<FrameState> for PyFrameState {
    fn from(inner: FrameState) -> Self {
        Self { inner }
    }
}

/// All frame names of `tree`, depth first (every parent before its children): roots in
/// alphabetical order, children in the order they were attached.
pub fn depth_first_names(tree: &FrameTree) -> PyResult<Vec<String>> {
    let mut roots: Vec<(&str, FrameId)> = tree
        .iter()
        .filter(|(_, f)| f.parent().is_none())
        .map(|(id, f)| (f.name(), id))
        .collect();
    roots.sort_by(|a, b| a.0.cmp(b.0));
    let mut stack: Vec<FrameId> = roots.into_iter().rev().map(|(_, id)| id).collect();
    let mut out = Vec::with_capacity(tree.len());
    while let Some(id) = stack.pop() {
        let frame = tree.get(id).py()?;
        out.push(frame.name().to_owned());
        stack.extend(frame.children().iter().rev());
    }
    Ok(out)
}

/// A tree (or forest) of reference frames with unique names.
///
/// Each frame holds its state relative to its parent (SI units): the position and velocity
/// of its origin relative to the parent's origin in the parent's axes, its attitude
/// T_parent_this as a JEOD left transformation quaternion [s, x, y, z] (scalar first,
/// parent→this; a frame rotated +θ about the unit axis u has [cos θ/2, −sin θ/2·u]), and its
/// angular velocity relative to the parent in its own axes. A new frame starts at the
/// identity state (coincident, aligned, at rest); a root's state is always the identity.
///
/// Inertial frames (``inertial=True``) hang under inertial frames (or are roots) and do not
/// rotate relative to their parent.
///
/// Every method validates before it changes anything: when it raises, the tree is unchanged.
#[pyclass(name = "FrameTree", module = "dynbody")]
pub struct PyFrameTree {
    tree: FrameTree,
}

impl PyFrameTree {
    fn id(&self, name: &str) -> PyResult<FrameId> {
        self.tree.id(name).py()
    }

    fn name_of(&self, id: FrameId) -> PyResult<String> {
        Ok(self.tree.name(id).py()?.to_owned())
    }
}

#[pymethods]
impl PyFrameTree {
    /// An empty tree.
    #[new]
    fn new() -> Self {
        Self {
            tree: FrameTree::new(),
        }
    }

    /// Adds the frame ``name`` under ``parent`` (a frame name; None: a new root) at the
    /// identity state relative to it.
    ///
    /// Raises DuplicateNameError if the name is taken, InvalidValueError for an empty name or
    /// one with leading/trailing white space, UnknownNameError for an unknown parent,
    /// TopologyError for an inertial frame under a non-inertial parent.
    #[pyo3(signature = (name, parent=None, inertial=false))]
    fn add_frame(&mut self, name: &str, parent: Option<&str>, inertial: bool) -> PyResult<()> {
        let parent = parent.map(|p| self.id(p)).transpose()?;
        self.tree.add_frame(name, parent, inertial).py()?;
        Ok(())
    }

    /// Removes the frame ``name``, which must have no children (else TopologyError).
    fn remove_frame(&mut self, name: &str) -> PyResult<()> {
        let id = self.id(name)?;
        self.tree.remove_frame(id).py()
    }

    /// Moves the frame ``name`` (with its subtree) under ``new_parent`` (None: make it a
    /// root, which requires ``preserve_world_state=False``).
    ///
    /// With ``preserve_world_state=True`` the frame stays where it is in the world (its state
    /// relative to every other frame is unchanged; its state relative to the new parent is
    /// recomputed). With False its state relative to the parent keeps its values, now
    /// relative to the new parent.
    ///
    /// Raises TopologyError if ``new_parent`` is the frame or one of its descendants (a
    /// cycle), if the frames are in different trees, or for an inertial-frame rule.
    #[pyo3(signature = (name, new_parent, preserve_world_state=true))]
    fn reparent(&mut self, name: &str, new_parent: Option<&str>, preserve_world_state: bool) -> PyResult<()> {
        let id = self.id(name)?;
        let parent = new_parent.map(|p| self.id(p)).transpose()?;
        let mode = if preserve_world_state {
            Reparent::PreserveWorldState
        } else {
            Reparent::KeepRelativeState
        };
        self.tree.reparent(id, parent, mode).py()
    }

    /// Sets parts of the state of ``name`` relative to its parent; what is not given keeps
    /// its current value.
    ///
    /// - ``position``: m, parent axes, shape (3,);
    /// - ``velocity``: m/s, parent axes, shape (3,);
    /// - the attitude T_parent_this, in at most one form: ``quaternion`` (left, [s, x, y, z]),
    ///   ``right_quaternion`` (its conjugate) — both of unit norm within 1e-9 — or ``matrix``
    ///   (shape (3, 3), a rotation within 1e-9);
    /// - ``ang_vel``: rad/s, this frame's angular velocity relative to the parent, in this
    ///   frame's axes.
    ///
    /// The complete new state is built and validated first and applied at once: when this
    /// raises (NonFiniteError, InvalidQuaternionError, InvalidMatrixError, InvalidValueError,
    /// TopologyError), nothing has changed.
    #[pyo3(signature = (
        name, *, position=None, velocity=None, quaternion=None, matrix=None,
        right_quaternion=None, ang_vel=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn set_state(
        &mut self,
        name: &str,
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        matrix: Option<&Bound<'_, PyAny>>,
        right_quaternion: Option<&Bound<'_, PyAny>>,
        ang_vel: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.id(name)?;
        let current = *self.tree.get(id).py()?.state();
        let attitude = AttitudeArgs {
            quaternion,
            matrix,
            right_quaternion,
        };
        let state = forms::frame_state(name, &current, position, velocity, attitude, ang_vel)?;
        self.tree.set_state(id, state).py()
    }

    /// The state of ``name`` relative to its parent (the identity for a root).
    fn state(&self, name: &str) -> PyResult<PyFrameState> {
        let id = self.id(name)?;
        Ok((*self.tree.get(id).py()?.state()).into())
    }

    /// The state of ``subject`` relative to ``reference`` (JEOD relative state): position and
    /// velocity of subject's origin relative to reference's origin in reference's axes, the
    /// velocity being the derivative seen in the (possibly rotating) reference frame, i.e.
    /// including the ω×r transport terms; attitude T_reference_subject; angular velocity of
    /// subject relative to reference in subject's axes.
    ///
    /// Raises TopologyError if the frames are in different trees.
    fn relative_state(&self, subject: &str, reference: &str) -> PyResult<PyFrameState> {
        Ok(self.tree.relative_state_by_name(subject, reference).py()?.into())
    }

    /// All frame names, depth first (every parent before its children): roots in
    /// alphabetical order, children in the order they were attached.
    fn names(&self) -> PyResult<Vec<String>> {
        depth_first_names(&self.tree)
    }

    /// The parent's name, None for a root.
    fn parent(&self, name: &str) -> PyResult<Option<String>> {
        let id = self.id(name)?;
        self.tree
            .get(id)
            .py()?
            .parent()
            .map(|p| self.name_of(p))
            .transpose()
    }

    /// The children's names, in the order they were attached.
    fn children(&self, name: &str) -> PyResult<Vec<String>> {
        let id = self.id(name)?;
        self.tree
            .get(id)
            .py()?
            .children()
            .iter()
            .map(|&c| self.name_of(c))
            .collect()
    }

    /// Whether ``name`` is an inertial frame.
    fn is_inertial(&self, name: &str) -> PyResult<bool> {
        let id = self.id(name)?;
        Ok(self.tree.get(id).py()?.is_inertial())
    }

    fn __len__(&self) -> usize {
        self.tree.len()
    }

    fn __contains__(&self, name: &Bound<'_, PyAny>) -> bool {
        match name.cast::<PyString>() {
            Ok(s) => s.to_str().is_ok_and(|s| self.tree.id(s).is_ok()),
            Err(_) => false,
        }
    }

    fn __repr__(&self) -> PyResult<String> {
        let names = self.names()?;
        const SHOWN: usize = 8;
        let mut listed: Vec<String> = names.iter().take(SHOWN).map(|n| format!("'{n}'")).collect();
        if names.len() > SHOWN {
            listed.push("...".into());
        }
        Ok(format!(
            "FrameTree({} frames: {})",
            names.len(),
            listed.join(", ")
        ))
    }
}
