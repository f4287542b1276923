//! `World` methods: the staged state setters (items of a body frame and their sources),
//! body actions (JEOD's staged initialization, in the scenario spelling), propagation and
//! the integration-frame switch.

use super::*;

#[pymethods]
impl PyWorld {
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
    /// family) and returns an :class:`ActionReport` (``applied``: the names in the order applied; ``passes``): first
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
    fn apply_actions(&mut self, actions: &Bound<'_, PyAny>) -> PyResult<crate::results::PyActionReport> {
        let actions = crate::actions::body_actions(actions)?;
        let report = self.world.apply_actions(&actions).py()?;
        Ok(crate::results::PyActionReport::of(&report))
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
}
