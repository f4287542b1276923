//! `MassTree` and `MassProperties`: the mass bodies of `dynbody::mass`, addressed by body
//! name.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyString;

use dynbody::mass::{MassId, MassProperties, MassTree};
use dynbody::math::Pose;

use crate::convert::{fmt_vec, matrix_to_py, to_array1, vector_to_py};
use crate::errors::IntoPyResult;
use crate::forms::{self, PropertiesArgs};

/// A position (3,) and a transformation matrix (3, 3), as returned by the pose queries.
type PosePair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

fn pose_to_py<'py>(py: Python<'py>, pose: &Pose) -> PosePair<'py> {
    (vector_to_py(py, pose.position()), matrix_to_py(py, pose.matrix()))
}

/// Mass properties of a body alone (core) or of a body with everything attached below it
/// (composite); read-only (JEOD ``MassProperties``; SI units).
///
/// - ``mass``: kg;
/// - ``center_of_mass``: m, the centre of mass in the body's *structural* frame, shape (3,);
/// - ``t_struct_body``: T_struct_body, shape (3, 3): v_body = T · v_struct (the rows are the
///   body axes in structural components). A composite uses the core body axes;
/// - ``inertia``: kg·m², about the centre of mass in *body* axes, tensor form (diagonal =
///   moments, off-diagonal = **negated** products of inertia, I_xy = −∫x·y dm), shape (3, 3);
/// - ``inverse_inertia``: 1/(kg·m²), the inverse of ``inertia``;
/// - ``inertia_in_structure_axes``: kg·m², about the centre of mass in structural axes,
///   T_struct_bodyᵀ · inertia · T_struct_body;
/// - ``principal_moments``: kg·m², ascending, shape (3,).
///
/// Each property returns a new float64 array.
#[pyclass(name = "MassProperties", module = "dynbody", frozen)]
pub struct PyMassProperties {
    inner: MassProperties,
}

#[pymethods]
impl PyMassProperties {
    /// Mass (kg).
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass()
    }

    /// Centre of mass in the structural frame (m), shape (3,).
    #[getter]
    fn center_of_mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector_to_py(py, self.inner.position())
    }

    /// T_struct_body, shape (3, 3): v_body = T · v_struct.
    #[getter]
    fn t_struct_body<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_to_py(py, self.inner.t_struct_body())
    }

    /// Inertia about the centre of mass in body axes (kg·m², tensor form), shape (3, 3).
    #[getter]
    fn inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_to_py(py, self.inner.inertia().matrix())
    }

    /// Inverse of ``inertia`` (1/(kg·m²)), shape (3, 3).
    #[getter]
    fn inverse_inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_to_py(py, self.inner.inverse_inertia())
    }

    /// Inertia about the centre of mass in structural axes (kg·m²), shape (3, 3).
    #[getter]
    fn inertia_in_structure_axes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix_to_py(py, self.inner.inertia_in_structure_axes())
    }

    /// Principal moments of inertia (kg·m², ascending), shape (3,).
    #[getter]
    fn principal_moments<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        to_array1(py, &self.inner.inertia().principal_moments())
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        format!(
            "MassProperties(mass={:?} kg, center_of_mass={} m, principal_moments={} kg·m²)",
            p.mass(),
            fmt_vec(p.position().as_slice()),
            fmt_vec(&p.inertia().principal_moments()),
        )
    }
}

impl From<MassProperties> for PyMassProperties {
    fn from(inner: MassProperties) -> Self {
        Self { inner }
    }
}

/// A set of mass bodies with unique names, attached to each other in trees (JEOD's Mass
/// Body Model: ``MassBody``, ``MassPoint``, ``attach_to``/``detach``).
///
/// Each body has *core* properties (itself alone) and *composite* properties (itself and
/// everything attached below it), both given in its own structural frame (see
/// :class:`MassProperties`: CoM in the structural frame, inertia about the CoM in body axes,
/// T_struct_body). Composites are kept current by every change (attach, detach, new core
/// properties such as a fuel burn).
///
/// An attached body's structural frame has a fixed pose in its parent's structural frame:
/// the position of its origin (m, parent structural axes) and T_parent_child (v_child =
/// T · v_parent), given either explicitly (``attach``) or by mating two *mass points*
/// (``attach_by_points``): the child's point is placed on the parent's point with the child
/// point frame equal to the parent point frame turned 180° about the point z axis (x and y
/// opposed, z aligned). A mass point has a position in its body's structural frame and an
/// orientation T_struct_point.
///
/// Orientations are accepted as a matrix T_parent_this, a JEOD left transformation
/// quaternion [s, x, y, z] (scalar first, parent→this; its Hamilton matrix is T_parent_this)
/// or, where stated, a pair ``(sequence_name, angles_rad)`` of a JEOD Euler transformation
/// sequence such as ``("yaw_pitch_roll", [yaw, pitch, roll])`` with angles in **radians**.
///
/// Every method validates before it changes anything: when it raises, the tree is unchanged.
#[pyclass(name = "MassTree", module = "dynbody")]
pub struct PyMassTree {
    tree: MassTree,
}

impl PyMassTree {
    fn id(&self, name: &str) -> PyResult<MassId> {
        self.tree.id(name).py()
    }

    fn name_of(&self, id: MassId) -> PyResult<String> {
        Ok(self.tree.get(id).py()?.name().to_owned())
    }
}

#[pymethods]
impl PyMassTree {
    /// An empty set of mass bodies.
    #[new]
    fn new() -> Self {
        Self {
            tree: MassTree::new(),
        }
    }

    /// Adds the mass body ``name`` (a new root, with no mass points) with these core
    /// properties (SI units):
    ///
    /// - ``mass``: kg, finite and > 0;
    /// - ``center_of_mass``: m, in the body's structural frame, shape (3,);
    /// - the inertia, in exactly one form: ``inertia`` (kg·m², shape (3, 3), about the CoM in
    ///   body axes, tensor form with negated products of inertia); or ``principal_moments``
    ///   (kg·m², shape (3,)) with ``principal_axes`` (T_body_principal, shape (3, 3), rows =
    ///   principal axes in body components; default identity); or
    ///   ``inertia_about_structure_origin`` (kg·m², shape (3, 3), about the structural
    ///   origin in structural axes; moved to the CoM by the parallel-axis theorem);
    /// - the body axes, in at most one form (default: aligned with the structural axes):
    ///   ``t_struct_body`` (T_struct_body, shape (3, 3), v_body = T · v_struct) or
    ///   ``body_euler`` = (sequence_name, angles_rad), e.g. ("yaw_pitch_roll", [π, 0, 0]).
    ///
    /// Everything is validated before the body is added. Raises InvalidValueError (mass ≤ 0,
    /// no or two inertia forms, wrong array shape, invalid name), NonFiniteError,
    /// InvalidInertiaError (not symmetric, not positive definite, triangle inequality),
    /// InvalidMatrixError, UnknownNameError (Euler sequence), DuplicateNameError.
    #[pyo3(signature = (
        name, *, mass, center_of_mass, inertia=None, principal_moments=None, principal_axes=None,
        inertia_about_structure_origin=None, t_struct_body=None, body_euler=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn add_body(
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
            allow_nonphysical_inertia: false,
        }
        .build(name)?;
        self.tree.add_body(name, core).py()?;
        Ok(())
    }

    /// Replaces the core properties of ``name`` (a run-time mass change such as a fuel burn);
    /// the composites of the body and of all its ancestors are updated. Same keyword
    /// arguments and errors as ``add_body``.
    #[pyo3(signature = (
        name, *, mass, center_of_mass, inertia=None, principal_moments=None, principal_axes=None,
        inertia_about_structure_origin=None, t_struct_body=None, body_euler=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn set_core_properties(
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
        let id = self.id(name)?;
        let core = PropertiesArgs {
            mass,
            center_of_mass,
            inertia,
            principal_moments,
            principal_axes,
            inertia_about_structure_origin,
            t_struct_body,
            body_euler,
            allow_nonphysical_inertia: false,
        }
        .build(name)?;
        self.tree.set_core_properties(id, core).py()
    }

    /// Removes the mass body ``name``, which must be attached to nothing: no parent and no
    /// children (else TopologyError).
    fn remove_body(&mut self, name: &str) -> PyResult<()> {
        let id = self.id(name)?;
        self.tree.remove_body(id).py()
    }

    /// Adds the mass point ``name`` to ``body``: ``position`` (m, in the body's structural
    /// frame, shape (3,)) and the orientation T_struct_point of the point frame in at most
    /// one form — ``matrix`` (shape (3, 3)), ``quaternion`` (left, [s, x, y, z], unit norm
    /// within 1e-9) or ``euler`` = (sequence_name, angles_rad) — default identity.
    ///
    /// Point names are unique within a body (DuplicateNameError). Raises UnknownNameError
    /// for an unknown body or Euler sequence, InvalidMatrixError, InvalidQuaternionError,
    /// NonFiniteError, InvalidValueError (name, shape, two orientation forms).
    #[pyo3(signature = (body, name, *, position, matrix=None, quaternion=None, euler=None))]
    fn add_point(
        &mut self,
        body: &str,
        name: &str,
        position: &Bound<'_, PyAny>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
        euler: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.id(body)?;
        let point = forms::mass_point(body, name, position, matrix, quaternion, euler)?;
        self.tree.add_point(id, point).py()
    }

    /// Attaches ``child`` (which must not be attached yet) to ``parent`` with the child's
    /// structural frame at ``position`` (m, in the parent's structural frame, shape (3,)) and
    /// orientation T_parent_child in at most one form: ``matrix`` (shape (3, 3)) or
    /// ``quaternion`` (left, [s, x, y, z]); default identity. The composites of the parent
    /// and its ancestors are updated.
    ///
    /// Raises TopologyError if ``child`` already has a parent, or if ``parent`` is ``child``
    /// or one of its descendants (cycle); UnknownNameError, InvalidMatrixError,
    /// InvalidQuaternionError, NonFiniteError, InvalidValueError.
    #[pyo3(signature = (child, parent, *, position, matrix=None, quaternion=None))]
    fn attach(
        &mut self,
        child: &str,
        parent: &str,
        position: &Bound<'_, PyAny>,
        matrix: Option<&Bound<'_, PyAny>>,
        quaternion: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let c = self.id(child)?;
        let p = self.id(parent)?;
        // The attach rules first: an impossible attachment is reported as such, whatever the pose.
        self.tree.validate_attach(c, p).py()?;
        let pose_what = || format!("pose of mass body '{child}' in '{parent}'");
        let pose = forms::pose(&pose_what, position, matrix, quaternion)?;
        self.tree.attach(c, p, pose).py()
    }

    /// Attaches ``child`` to ``parent`` by mated points: the child's point ``child_point``
    /// is placed on the parent's point ``parent_point``, the child point frame being the
    /// parent point frame turned 180° about the point z axis. Same rules as ``attach``;
    /// UnknownNameError for an unknown body or point.
    fn attach_by_points(
        &mut self,
        child: &str,
        child_point: &str,
        parent: &str,
        parent_point: &str,
    ) -> PyResult<()> {
        let c = self.id(child)?;
        let p = self.id(parent)?;
        self.tree.attach_by_points(c, child_point, p, parent_point).py()
    }

    /// Detaches ``child`` (with everything below it) from its parent: it becomes a root
    /// (its structure pose is reset to the identity) and the composites of the old parent
    /// and its ancestors are updated. TopologyError if ``child`` is not attached.
    fn detach(&mut self, child: &str) -> PyResult<()> {
        let id = self.id(child)?;
        self.tree.detach(id).py()
    }

    /// The core properties of ``name`` (the body alone).
    fn core(&self, name: &str) -> PyResult<PyMassProperties> {
        let id = self.id(name)?;
        Ok((*self.tree.get(id).py()?.core()).into())
    }

    /// The composite properties of ``name`` (the body and everything attached below it), in
    /// its structural frame and core body axes.
    fn composite(&self, name: &str) -> PyResult<PyMassProperties> {
        let id = self.id(name)?;
        Ok((*self.tree.get(id).py()?.composite()).into())
    }

    /// The pose of the structural frame of ``name`` in its parent's structural frame, as
    /// ``(position, matrix)``: position (m, parent structural axes, shape (3,)) and
    /// T_parent_this (shape (3, 3)). The identity for a root.
    fn structure_pose<'py>(&self, py: Python<'py>, name: &str) -> PyResult<PosePair<'py>> {
        let id = self.id(name)?;
        Ok(pose_to_py(py, self.tree.get(id).py()?.structure_pose()))
    }

    /// The names of the mass points of ``name``, in the order they were added.
    fn points(&self, name: &str) -> PyResult<Vec<String>> {
        let id = self.id(name)?;
        Ok(self
            .tree
            .get(id)
            .py()?
            .points()
            .iter()
            .map(|p| p.name().to_owned())
            .collect())
    }

    /// The mass point ``name`` of ``body`` as ``(position, matrix)``: position (m, body
    /// structural frame, shape (3,)) and T_struct_point (shape (3, 3)).
    fn point<'py>(&self, py: Python<'py>, body: &str, name: &str) -> PyResult<PosePair<'py>> {
        let id = self.id(body)?;
        Ok(pose_to_py(py, self.tree.get(id).py()?.point(name).py()?.pose()))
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

    /// The name of the root of the tree ``name`` belongs to (``name`` itself for a root).
    fn root(&self, name: &str) -> PyResult<String> {
        let id = self.id(name)?;
        self.name_of(self.tree.root_of(id).py()?)
    }

    /// All body names, depth first (every parent before its children): roots in
    /// alphabetical order, children in the order they were attached.
    fn names(&self) -> PyResult<Vec<String>> {
        let mut roots: Vec<(&str, MassId)> = self
            .tree
            .iter()
            .filter(|(_, n)| n.parent().is_none())
            .map(|(id, n)| (n.name(), id))
            .collect();
        roots.sort_by(|a, b| a.0.cmp(b.0));
        let mut stack: Vec<MassId> = roots.into_iter().rev().map(|(_, id)| id).collect();
        let mut out = Vec::with_capacity(self.tree.len());
        while let Some(id) = stack.pop() {
            let node = self.tree.get(id).py()?;
            out.push(node.name().to_owned());
            stack.extend(node.children().iter().rev());
        }
        Ok(out)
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
        Ok(format!("MassTree({} bodies: {})", names.len(), listed.join(", ")))
    }
}
