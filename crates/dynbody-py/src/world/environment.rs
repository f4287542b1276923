//! `World` methods: planets (the environment) and the bodies' gravity controls.

use super::*;

#[pymethods]
impl PyWorld {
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

    /// ``body``'s gravity controls as given: a list of :class:`GravityControl` with
    /// ``source``, ``active``, ``spherical``, ``degree``, ``order`` (None: the defaults) and
    /// ``gradient``; empty when it has none. Raises UnknownNameError.
    fn gravity_controls(&self, body: &str) -> PyResult<Vec<crate::results::PyGravityControl>> {
        let id = self.body_id(body)?;
        Ok(self
            .world
            .gravity_controls(id)
            .map(|g| {
                g.controls()
                    .iter()
                    .map(crate::results::PyGravityControl::of)
                    .collect()
            })
            .unwrap_or_default())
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
}
