//! `World` methods: loads (forces, torques, wrenches) and their collection.

use super::*;

#[pymethods]
impl PyWorld {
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

    /// Adds an aerodynamic drag model spelled as a ``[[drag]]`` entry of a scenario file: a
    /// dict (or keyword arguments) with ``body``, ``name`` (unique among the body's loads and
    /// models), ``planet`` (default ``"Earth"``), ``atmosphere`` (``"exponential"``, Vallado's
    /// table, the default), ``category`` (default ``"environmental"``), and either ``area``
    /// (m²) with ``drag_coefficient`` (a cannonball, the force through the composite CoM) or
    /// ``plates``: a list of ``{area, normal, drag_coefficient, center_of_pressure}`` (m², a
    /// unit outward normal and m in the structural frame; a plate meets the flow on its
    /// outward face, so off-centre plates give a torque). The air co-rotates with the
    /// planet; the drag is evaluated at every integrator stage. ``active`` (default true).
    ///
    /// Raises UnknownNameError (body, planet, atmosphere), DuplicateNameError,
    /// InvalidValueError (an unknown or missing key; area ≤ 0, negative coefficient,
    /// non-unit normal, no environment), NonFiniteError. Nothing changes on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn add_drag(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: dynbody::scenario::DragSpec = crate::spec::dict_or_kwargs(py, spec, fields, "drag")?;
        dynbody::scenario::call::add_drag(&mut self.world, &spec, "drag").py()
    }

    /// Adds a solar radiation pressure model spelled as a ``[[solar_radiation]]`` entry: a
    /// dict (or keyword arguments) with ``body``, ``name``, ``occulters`` (planets whose
    /// conical umbra and penumbra shadow the body; default the Earth and the Moon, those
    /// installed), ``category`` (default ``"environmental"``), and either ``area`` (m²) with
    /// ``coefficient`` (C_R, 0 to 2; a cannonball) or ``plates``: a list of ``{area, normal,
    /// specular, diffuse, center_of_pressure}`` (reflectivities ≥ 0 summing to ≤ 1; the
    /// rest is absorbed). The pressure is 1361 W/m² / c at 1 AU, scaled by the inverse square
    /// of the distance from the Sun, which must be installed. ``active`` (default true).
    ///
    /// Raises UnknownNameError (body, Sun, occulter), DuplicateNameError, InvalidValueError
    /// (an unknown or missing key; a bad parameter). Nothing changes on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn add_solar_radiation(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: dynbody::scenario::SolarRadiationSpec =
            crate::spec::dict_or_kwargs(py, spec, fields, "solar_radiation")?;
        dynbody::scenario::call::add_solar_radiation(&mut self.world, &spec, "solar_radiation").py()
    }

    /// Adds a load model given as a Python callable, evaluated at every integrator stage:
    /// ``function(t, position, velocity, matrix, ang_vel)`` gets the stage time (s since the
    /// start) and the state of ``body``'s structural frame relative to its integration frame
    /// (position m and velocity m/s as 3-tuples in integration-frame axes, ``matrix`` the
    /// attitude T_integration_structure as a tuple of three row tuples, ``ang_vel`` rad/s in
    /// structural axes; wrap them with ``numpy.asarray`` as needed) and returns ``(force,
    /// torque)``: N and N·m in the structural frame, the force through the body's composite
    /// CoM, or at ``point`` (m, structural frame) when given. ``category`` as for
    /// ``add_force``. One call costs about 1 µs of Python overhead (1.1 µs measured by
    /// ``make bench`` on a 2-core machine), four per RK4 step.
    ///
    /// An exception raised by ``function`` (or a result that is not two triples of finite
    /// floats) stops the step with the state unchanged and is re-raised from ``step`` /
    /// ``run``. Raises UnknownNameError, DuplicateNameError, InvalidValueError now.
    #[pyo3(signature = (body, name, function, *, category="effector", point=None))]
    fn add_load_function(
        &mut self,
        body: &str,
        name: &str,
        function: Py<PyAny>,
        category: &str,
        point: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        let category = category_arg(category)?;
        let point = point.map(|p| vector3(p, &|| "point".to_string())).transpose()?;
        if let Some(p) = &point {
            dynbody::Error::check_finite(|| format!("load function '{body}.{name}' point"), p.as_slice())
                .py()?;
        }
        let stash = self.user_state_error.clone();
        let label = format!("load function '{body}.{name}'");
        let f: dynbody::forces::LoadFunction = Arc::new(move |input| {
            Python::attach(|py| {
                let b = &input.body;
                let m = &b.attitude;
                let call = || -> PyResult<(Vector3, Vector3)> {
                    let out = function.call1(
                        py,
                        (
                            input.time,
                            (b.position.x, b.position.y, b.position.z),
                            (b.velocity.x, b.velocity.y, b.velocity.z),
                            (
                                (m[(0, 0)], m[(0, 1)], m[(0, 2)]),
                                (m[(1, 0)], m[(1, 1)], m[(1, 2)]),
                                (m[(2, 0)], m[(2, 1)], m[(2, 2)]),
                            ),
                            (b.ang_vel.x, b.ang_vel.y, b.ang_vel.z),
                        ),
                    )?;
                    let (force, torque): ([f64; 3], [f64; 3]) = out.extract(py).map_err(|_| {
                        invalid_value(
                            format!("the result of {label}"),
                            "must be (force, torque), two sequences of three floats".to_string(),
                        )
                    })?;
                    Ok((Vector3::from(force), Vector3::from(torque)))
                };
                match call() {
                    Ok((force, torque)) => Ok(match point {
                        None if torque == Vector3::zeros() => Load::Force(force),
                        None => Load::Wrench {
                            force,
                            torque,
                            point: Vector3::zeros(),
                        },
                        Some(point) => Load::Wrench { force, torque, point },
                    }),
                    Err(e) => {
                        if let Ok(mut slot) = stash.lock() {
                            slot.get_or_insert(e);
                        }
                        Err(dynbody::Error::InvalidValue {
                            what: label.clone(),
                            rule: "the Python function raised an exception".into(),
                        })
                    }
                }
            })
        });
        let model = dynbody::forces::ModelKind::Function(dynbody::forces::FunctionModel {
            function: Some(f),
            planets: Vec::new(),
        });
        self.world.add_load_model(id, name, category, model).py()
    }

    /// Switches the load model ``name`` of ``body`` (e.g. a drag model) on or off. Raises
    /// UnknownNameError.
    fn set_load_model_active(&mut self, body: &str, name: &str, active: bool) -> PyResult<()> {
        let id = self.body_id(body)?;
        self.world.set_load_model_active(id, name, active).py()
    }

    /// The names of ``body``'s load models, in the order they were added.
    fn load_models(&self, body: &str) -> PyResult<Vec<String>> {
        let id = self.body_id(body)?;
        Ok(self
            .world
            .load_models(id)
            .py()?
            .iter()
            .map(|m| m.name.clone())
            .collect())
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

    /// The loads of ``body`` in the order they were added: a list of :class:`Load` with
    /// ``name``, ``category``, ``kind`` (``"force"``, ``"torque"`` or ``"wrench"``),
    /// ``active``, and the values as float64 arrays of shape (3,), structural frame:
    /// ``force`` (N) for a force, ``torque`` (N·m) for a torque, ``force``, ``torque`` and
    /// ``point`` (m) for a wrench (None where the kind has none).
    fn loads(&self, body: &str) -> PyResult<Vec<crate::results::PyLoad>> {
        let id = self.body_id(body)?;
        Ok(self
            .world
            .loads(id)
            .py()?
            .iter()
            .map(crate::results::PyLoad::of)
            .collect())
    }

    /// ``body``'s collected loads now (as a step would collect them): a
    /// :class:`CollectedLoads` with, for each category ``effector``, ``environmental``,
    /// ``non_transmitted``, a :class:`ForceAndTorque` of ``force`` (N) and ``torque`` (N·m,
    /// about ``body``'s composite centre of mass), both
    /// in ``body``'s structural frame — its own active loads plus what the bodies attached
    /// below it transmit (effector and environmental only, with the moment of their forces)
    /// — and the sums over the categories, ``total_force`` and ``total_torque``. For a body
    /// attached to another, its ``non_transmitted`` loads are listed here but do not move
    /// the tree. Raises UnknownNameError.
    fn collected_loads(&mut self, body: &str) -> PyResult<crate::results::PyCollectedLoads> {
        let id = self.body_id(body)?;
        let c = self.world.collected_loads(id).map_err(|e| self.step_error(e))?;
        Ok(crate::results::PyCollectedLoads::of(&c))
    }

    /// Computes the second derivatives of every frame of every body with a full state at
    /// the current state and loads (after an event, an attachment or a new load they are
    /// those of the new configuration; a root needs no ``compute_point_derivatives``), for
    /// ``frame_derivatives``. Held bodies keep theirs. Changes no state. Raises
    /// EphemerisError (the environment cannot be evaluated).
    fn update_derivatives(&mut self) -> PyResult<()> {
        self.world.update_derivatives().map_err(|e| self.step_error(e))
    }

    /// The second derivatives of the body frame ``frame`` computed by the last step (or by
    /// ``update_derivatives``), or None when none were computed for it: before the first
    /// step, and for every frame that is not a registered vehicle point (the step computes
    /// them for vehicle points, spec §3.4.17) or that is a point of an attached body whose
    /// ``compute_point_derivatives`` is off, unless ``update_derivatives`` ran. They are not
    /// recomputed when a state is set between steps (call ``update_derivatives``). A :class:`FrameDerivatives` of
    /// float64 arrays of shape (3,): ``acceleration`` (m/s², of the frame's origin relative to the
    /// integration frame, integration-frame axes), ``non_gravitational_acceleration``
    /// (m/s², what an accelerometer there senses, integration-frame axes),
    /// ``angular_acceleration`` (rad/s², relative to the integration frame, the frame's own
    /// axes). Raises UnknownNameError.
    fn frame_derivatives(&self, frame: &str) -> PyResult<Option<crate::results::PyFrameDerivatives>> {
        let id = self.frame_id(frame)?;
        Ok(self
            .world
            .frame_derivatives(id)
            .map(|d| crate::results::PyFrameDerivatives::of(&d)))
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
