//! `World` methods: DynBodies, mass points, vehicle points, core mass properties, attachments (at initialization, in flight, kinematic), pure mass bodies, removal.

use super::*;

#[pymethods]
impl PyWorld {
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
    /// InvalidMatrixError as :meth:`MassTree.add_body`. ``allow_nonphysical_inertia=True``
    /// accepts principal moments that break the triangle inequality (no mass distribution
    /// has them; JEOD does not check: its Apollo example uses 1e5, 2e5, 4e5 slug·ft²), with
    /// ``inertia`` or ``principal_moments``.
    #[pyo3(signature = (
        name, *, integration_frame, mass, center_of_mass, inertia=None, principal_moments=None,
        principal_axes=None, inertia_about_structure_origin=None, t_struct_body=None, body_euler=None,
        integrated="composite_body", translational_dynamics=true, rotational_dynamics=true,
        compute_point_derivatives=false, allow_nonphysical_inertia=false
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
        allow_nonphysical_inertia: bool,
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
            allow_nonphysical_inertia,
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
            allow_nonphysical_inertia: false,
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
    /// ``<body>.<point>`` (returned) at the point's pose. With ``mass_body``, the point is
    /// one of that pure mass body's, which must hang on ``body`` (directly or through other
    /// pure mass bodies); the frame is ``<body>.<mass_body>.<point>`` and follows the mass
    /// body's pose; while it exists the mass body cannot be detached. If the body's tree
    /// already has initialized state, the new frame receives every item the integrated frame
    /// knows.
    ///
    /// Raises UnknownNameError (body, mass body, point), DuplicateNameError (already
    /// registered, or a frame of that name exists), InvalidValueError (the mass body does
    /// not hang on the body, or is a DynBody's mass).
    #[pyo3(signature = (body, point, *, mass_body=None))]
    fn register_vehicle_point(
        &mut self,
        body: &str,
        point: &str,
        mass_body: Option<&str>,
    ) -> PyResult<String> {
        let id = self.body_id(body)?;
        let frame = match mass_body {
            None => self.world.register_vehicle_point(id, point).py()?,
            Some(m) => {
                let mass = self.world.mass().id(m).py()?;
                self.world.register_mass_body_point(id, mass, point).py()?
            }
        };
        self.frame_name(frame)
    }

    /// Removes the vehicle point ``frame`` (a full frame name) of its body; its other frames
    /// keep their state. Raises InvalidValueError when ``frame`` is not a body frame,
    /// TopologyError when it is not a vehicle point, while a frame hangs under it, a
    /// kinematic hold refers to it, or (for the World of a :class:`Simulation`) the
    /// recording, a pending event or trigger does. Nothing changes on error.
    fn remove_vehicle_point(&mut self, frame: &str) -> PyResult<()> {
        let id = self.frame_id(frame)?;
        let Some((body, _)) = self.world.body_frame_owner(id) else {
            return Err(crate::errors::to_py(dynbody::Error::InvalidValue {
                what: format!("frame '{frame}'"),
                rule: "it is not a body frame, so not a vehicle point".into(),
            }));
        };
        if let Some(r) = self.simulation_references.iter().find(|r| r.frames.contains(&id)) {
            return Err(crate::errors::to_py(dynbody::Error::InUse {
                kind: "vehicle point",
                name: frame.to_owned(),
                user: format!("{} of the simulation", r.user),
                detail: String::new(),
            }));
        }
        self.world.remove_vehicle_point(body, id).py()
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
            allow_nonphysical_inertia: false,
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
}
