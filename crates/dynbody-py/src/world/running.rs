//! `World` methods: stepping, the clock, the integration method, the World-wide gravity hook, user states.

use super::*;

#[pymethods]
impl PyWorld {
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
            let (progress, result) = py.detach(|| world.step_towards(end, step, RUN_CHUNK));
            total += progress.taken;
            result.map_err(|e| self.step_error(e))?;
            if progress.done {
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

    /// How the Runge–Kutta methods (``euler``, ``rk2_heun``, ``rk2_midpoint``, ``rk4``,
    /// ``rkf45``, ``rkf78``) integrate the attitude: ``"lie_group"`` (the default: on the
    /// rotation group, Runge–Kutta–Munthe-Kaas, so a body spinning at a constant rate keeps
    /// its exact attitude, as in JEOD) or ``"components"`` (the quaternion components,
    /// normalized after each step). Setting it restarts the integrators; another name
    /// raises UnknownNameError.
    #[getter]
    fn attitude_integration(&self) -> &'static str {
        self.world.attitude_integration().name()
    }

    #[setter]
    fn set_attitude_integration(&mut self, name: &str) -> PyResult<()> {
        let attitude: dynbody::integ::AttitudeIntegration = name.parse().py()?;
        self.world.set_attitude_integration(attitude);
        Ok(())
    }

    /// When the stages of a step see the planets move: ``"per_stage"`` (the default: at
    /// each stage's time) or ``"per_step"`` (held where they were at the step's start, as
    /// JEOD's environment jobs). Another name raises UnknownNameError.
    #[getter]
    fn ephemeris_update(&self) -> &'static str {
        self.world.ephemeris_update().name()
    }

    #[setter]
    fn set_ephemeris_update(&mut self, name: &str) -> PyResult<()> {
        let update = dynbody::env::EphemerisUpdate::from_name(name).py()?;
        self.world.set_ephemeris_update(update);
        Ok(())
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
}
