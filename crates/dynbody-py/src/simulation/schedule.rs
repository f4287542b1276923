//! `Simulation`: a World with its schedule (events, triggers, frame switches, recording) and its run.

use super::*;

/// A ready-to-run simulation built from a TOML scenario (``dynbody docs scenarios``): a World
/// with its bodies, states and loads, the step, the run length, the timed events and what to
/// record. Make one with :func:`load_scenario` (a file) or ``Simulation.from_toml`` (text).
///
/// ``world`` is the simulation's :class:`World` (always the same object): inspect or change
/// it with the whole World API before ``run()`` — set a load, change the integrator, add a
/// body — and those changes are what runs. Scheduled events and recorded variables refer to
/// the scenario's loads, bodies and frames: ``world.remove_body`` refuses (TopologyError) a
/// body that the recording, a pending event or trigger or an unfired frame switch still
/// refers to, until the run is over.
///
/// An error raised when an event or trigger fires is of the class of the underlying error,
/// its message prefixed with the scenario entry, its line and the simulation time:
/// ``file.toml:57: events[4] at t = 120 s: cannot detach body 'visitor': ...``.
///
/// ``run()`` runs from the current time to ``duration``: events due at a time are applied
/// right after the step that reaches it (steps end exactly on event times; multistep
/// integrators restart), and samples are recorded at every multiple of ``interval``. A
/// second ``run()`` after a complete one does nothing. ``recording`` is a snapshot of the
/// samples so far.
///
/// Distance-triggered frame switches (the scenario's ``[[frame_switches]]``, or
/// ``add_frame_switch``) are checked after every step; ``frame_switches`` lists them with the
/// time each one fired.
#[pyclass(name = "Simulation", module = "dynbody")]
pub struct PySimulation {
    /// The schedule; its `world` field is a placeholder except during `run()`.
    sim: Simulation,
    world: Py<PyWorld>,
    source: String,
    finished: bool,
    /// Whether the events at the current time have all been applied (after a run that
    /// ended without error; not before the first run, whose events at 0 s are pending).
    applied_now: bool,
}

impl PySimulation {
    fn build(py: Python<'_>, text: &str, source: &str) -> PyResult<Self> {
        let mut sim = dynbody::scenario::load(text, source).py()?;
        let world = std::mem::take(&mut sim.world);
        let this = Self {
            sim,
            world: Py::new(py, PyWorld::from_world(world))?,
            source: source.to_owned(),
            finished: false,
            applied_now: false,
        };
        this.refresh_references(py)?;
        Ok(this)
    }

    /// Tells the World what the simulation still refers to (see
    /// `PyWorld::simulation_references`): nothing once finished.
    fn refresh_references(&self, py: Python<'_>) -> PyResult<()> {
        let mut world = self.world.bind(py).try_borrow_mut()?;
        world.simulation_references = if self.finished {
            Vec::new()
        } else {
            references(&self.sim, &world.world, self.applied_now)
        };
        Ok(())
    }
}

/// What `sim` still refers to: its recording variables, its pending events (after the
/// current time, or at it unless `applied_now`), its unfired triggers and frame switches.
/// `world` (the simulation's World) resolves the names of state initializations.
fn references(
    sim: &Simulation,
    world: &dynbody::world::World,
    applied_now: bool,
) -> Vec<SimulationReference> {
    let now = world.clock().elapsed();
    let mut out = Vec::new();
    for (name, probe) in &sim.probes {
        out.push(SimulationReference {
            user: format!("recording variable '{name}'"),
            bodies: match *probe {
                Probe::Mass { body, .. } | Probe::Loads { body, .. } | Probe::Wheels { body, .. } => {
                    vec![body]
                }
                _ => Vec::new(),
            },
            frames: probe_frames(probe),
        });
    }
    for (k, (time, action)) in sim.events.iter().enumerate() {
        if *time < now || (*time == now && applied_now) {
            continue;
        }
        let (index, line) = sim.origins.events.get(k).copied().unwrap_or((k, 0));
        let line = if line > 0 {
            format!("line {line}, ")
        } else {
            String::new()
        };
        let (bodies, frames) = action_references(world, action);
        out.push(SimulationReference {
            user: format!("events[{index}] ({line}at t = {} s)", time.to_seconds()),
            bodies,
            frames,
        });
    }
    for (k, t) in sim.triggers.iter().enumerate() {
        if t.fired_at.is_some() {
            continue;
        }
        let index = sim.origins.triggers.get(k).map_or(k, |(index, _)| *index);
        let (bodies, mut frames) = action_references(world, &t.action);
        let dynbody::sim::Condition::Distance { frame, reference, .. } = t.condition;
        frames.extend([frame, reference]);
        out.push(SimulationReference {
            user: format!("triggers[{index}] '{}'", t.name),
            bodies,
            frames,
        });
    }
    for (k, s) in sim.frame_switches.iter().enumerate() {
        if s.fired_at.is_none() {
            out.push(SimulationReference {
                user: format!("frame switch {k}"),
                bodies: vec![s.body],
                frames: vec![s.frame, s.reference],
            });
        }
    }
    out
}

/// The frames a recorded variable reads.
fn probe_frames(probe: &Probe) -> Vec<FrameId> {
    match *probe {
        Probe::State { frame, reference, .. }
        | Probe::Euler { frame, reference, .. }
        | Probe::Elements { frame, reference, .. } => vec![frame, reference],
        Probe::Derivative { frame, .. } => vec![frame],
        Probe::Mass { .. } | Probe::Loads { .. } | Probe::Wheels { .. } => Vec::new(),
        Probe::Geodetic { frame, fixed, .. } | Probe::Ned { frame, fixed, .. } => vec![frame, fixed],
        Probe::Lvlh {
            frame,
            vehicle,
            planet,
            ..
        } => vec![frame, vehicle, planet],
    }
}

/// The bodies and frames an event's action names (those of a state initialization by name,
/// as far as they exist now).
fn action_references(world: &dynbody::world::World, action: &Event) -> (Vec<BodyId>, Vec<FrameId>) {
    match action {
        Event::SetLoad(id, _) | Event::SetLoadActive(id, _) => (vec![id.body], Vec::new()),
        Event::Attach { child, parent, .. } | Event::Reattach { child, parent, .. } => {
            (vec![*child, *parent], Vec::new())
        }
        Event::Detach { child, parent } => (std::iter::once(*child).chain(*parent).collect(), Vec::new()),
        Event::AttachToFrame {
            body,
            reference,
            body_frame,
            ..
        } => (vec![*body], vec![*reference, *body_frame]),
        Event::DetachFromFrame(body)
        | Event::SetMass { body, .. }
        | Event::SetGravity { body, .. }
        | Event::SetWheelTorque { body, .. }
        | Event::SetModelActive { body, .. } => (vec![*body], Vec::new()),
        Event::SwitchFrame { body, frame } | Event::SetState { body, frame, .. } => {
            (vec![*body], vec![*frame])
        }
        Event::Initialize(init) => {
            let mut bodies: Vec<BodyId> = world.body_id(&init.body).into_iter().collect();
            let mut frames = Vec::new();
            match &init.reference {
                dynbody::actions::Reference::Frame(name) => frames.extend(world.frame_id(name).ok()),
                dynbody::actions::Reference::Lvlh { vehicle, .. }
                | dynbody::actions::Reference::VehicleNed { vehicle, .. } => {
                    bodies.extend(world.body_id(vehicle).ok())
                }
                dynbody::actions::Reference::Ned { .. } => {}
            }
            (bodies, frames)
        }
    }
}

impl PySimulation {
    fn run_to(&mut self, py: Python<'_>, until: dynbody::time::Duration) -> PyResult<()> {
        if self.finished {
            return Ok(());
        }
        let mut world = self.world.bind(py).try_borrow_mut()?;
        std::mem::swap(&mut self.sim.world, &mut world.world);
        let sim = &mut self.sim;
        let outcome = py.detach(|| catch_unwind(AssertUnwindSafe(|| sim.run_until(until))));
        std::mem::swap(&mut self.sim.world, &mut world.world);
        let done = world.world.clock().elapsed() >= self.sim.duration;
        drop(world);
        let result = match outcome {
            Ok(result) => result,
            Err(panic) => resume_unwind(panic),
        };
        self.applied_now = result.is_ok();
        self.finished = done && result.is_ok();
        self.refresh_references(py)?;
        // An exception raised by a Python callable (a load function, user states) is
        // re-raised as itself.
        result.map_err(|e| self.world.bind(py).borrow().step_error(e))
    }
}

#[pymethods]
impl PySimulation {
    /// Builds a simulation from scenario text; ``source`` names it in error messages.
    /// Raises ScenarioError (malformed text: ``source:line:column: ...``; an entry naming
    /// something that does not exist or breaking an engine rule:
    /// ``source:line:column: <entry>: ...``, at the entry's line, e.g. its ``[[events]]``).
    #[staticmethod]
    #[pyo3(signature = (text, source="<string>"))]
    fn from_toml(py: Python<'_>, text: &str, source: &str) -> PyResult<Self> {
        Self::build(py, text, source)
    }

    /// The simulation's World (the same object every time; see the class documentation).
    #[getter]
    fn world(&self, py: Python<'_>) -> Py<PyWorld> {
        self.world.clone_ref(py)
    }

    /// Runs to the end (see the class documentation), with the GIL released: other Python
    /// threads run, and touching this Simulation or its World from one of them meanwhile
    /// raises RuntimeError ("Already mutably borrowed"). The engine runs to the end in one
    /// call, so Ctrl-C is noticed only afterwards. Raises the engine's errors (e.g.
    /// IncompleteStateError for a body without a full state, NonFiniteError for a state that
    /// became non-finite); the world then keeps the state of the last completed step, the
    /// samples recorded so far are kept, and ``finished`` stays False: fix the World and
    /// ``run()`` again to resume from there.
    fn run(&mut self, py: Python<'_>) -> PyResult<()> {
        let end = self.sim.duration;
        self.run_to(py, end)
    }

    /// Runs up to ``seconds`` from the start (clamped to the end), as ``run()`` does; call
    /// it again with a later time to continue (e.g. in chunks, for a progress bar). It never
    /// shortens a step: it takes the steps of the whole run that end at or before
    /// ``seconds`` and stops after the last of them, so a run split into any pieces ends
    /// bit-identical to one ``run()``; ``time`` may stop short of a ``seconds`` that is not a
    /// step end (an event there makes a step end).
    fn run_until(
        &mut self,
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::float_arg::seconds)] seconds: f64,
    ) -> PyResult<()> {
        let until = if seconds <= 0.0 && seconds.is_finite() {
            dynbody::time::Duration::ZERO
        } else {
            dynbody::time::duration_from_seconds(seconds, "argument 'seconds'").py()?
        };
        self.run_to(py, until)
    }

    /// The samples recorded so far (a snapshot :class:`Recording`).
    #[getter]
    fn recording(&self) -> PyRecording {
        PyRecording::of(&self.sim)
    }

    /// The integration step (s).
    #[getter]
    fn step(&self) -> f64 {
        self.sim.step.to_seconds()
    }

    /// The run length (s from the start).
    #[getter]
    fn duration(&self) -> f64 {
        self.sim.duration.to_seconds()
    }

    /// The recording interval (s), None when nothing is recorded.
    #[getter]
    fn interval(&self) -> Option<f64> {
        self.sim.interval.map(|i| i.to_seconds())
    }

    /// The recorded variables, in recording order.
    #[getter]
    fn variables(&self) -> Vec<String> {
        self.sim.probes.iter().map(|(n, _)| n.clone()).collect()
    }

    /// The times of the scheduled events (s), sorted (one entry per action).
    #[getter]
    fn event_times(&self) -> Vec<f64> {
        self.sim.events.iter().map(|(t, _)| t.to_seconds()).collect()
    }

    /// Simulation time (s): the World's clock.
    #[getter]
    fn time(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.world.bind(py).try_borrow()?.world.clock().elapsed_seconds())
    }

    /// The number of steps ``run()`` has taken (every step ends on the step grid, on an
    /// event time or on the end).
    #[getter]
    fn steps_taken(&self) -> u64 {
        self.sim.steps_taken
    }

    /// True once ``run()`` has reached the end.
    #[getter]
    fn finished(&self) -> bool {
        self.finished
    }

    /// Adds a distance-triggered frame switch (JEOD's frame-switch body action; a
    /// ``[[frame_switches]]`` entry of a scenario file): at the end of the first step after
    /// which the composite centre of mass of ``body``'s tree is within (``when="approach"``)
    /// or beyond (``"departure"``) ``distance`` (m) of the origin of ``reference`` (a frame
    /// name; default ``frame``), the tree switches to the integration frame ``frame``
    /// (inertial), keeping its state relative to the rest of the world, and the multistep
    /// integrators restart. Each trigger fires once; see ``frame_switches``.
    ///
    /// Raises UnknownNameError (body, frame, reference), TopologyError (``frame`` not
    /// inertial), InvalidValueError (``distance`` not > 0, ``when``), NonFiniteError,
    /// TypeError.
    #[pyo3(signature = (body, frame, distance, *, reference=None, when=None))]
    fn add_frame_switch(
        &mut self,
        py: Python<'_>,
        body: &Bound<'_, PyAny>,
        frame: &Bound<'_, PyAny>,
        distance: &Bound<'_, PyAny>,
        reference: Option<&Bound<'_, PyAny>>,
        when: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let fields = PyDict::new(py);
        fields.set_item("body", body)?;
        fields.set_item("frame", frame)?;
        fields.set_item("distance", distance)?;
        fields.set_item("reference", reference)?;
        fields.set_item("when", when)?;
        let spec: FrameSwitchSpec = from_py(fields.as_any(), "frame switch")?;
        let world = self.world.bind(py).try_borrow()?;
        let trigger = call::frame_switch(&world.world, &spec, "frame switch").py()?;
        drop(world);
        self.sim.frame_switches.push(trigger);
        self.refresh_references(py)
    }

    /// Schedules an event, spelled as an ``[[events]]`` entry of a scenario file
    /// (docs/scenarios.md): a dict (or keyword arguments) with ``time`` (s from the start;
    /// a step ends exactly there) and exactly one action — ``set_load``, ``set_state``,
    /// ``attach``, ``detach``, ``attach_to_frame``, ``detach_from_frame``, ``set_gravity``,
    /// ``switch_frame``, ``initialize``, ``set_mass`` — e.g.
    /// ``sim.add_event(time=30.0, detach={"child": "pod"})``. It is checked against the
    /// World as it is now. Events at one time apply in the order they were scheduled (the
    /// scenario's first). Errors it raises when it fires name it ``events[k]``.
    ///
    /// Raises InvalidValueError (an unknown or missing key, with its path; a time already
    /// past or after the end; the rules of the action), UnknownNameError, TopologyError,
    /// NonFiniteError, TypeError. Nothing changes on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn add_event(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: EventSpec = dict_or_kwargs(py, spec, fields, "event")?;
        let world = self.world.bind(py).try_borrow()?;
        let scheduled = call::event(&world.world, &spec, self.sim.duration, "event").py()?;
        // The schedule's clock is the World's (the simulation's own World is a placeholder
        // between runs).
        let now = world.world.clock().elapsed();
        drop(world);
        if let Some((time, _)) = scheduled.iter().find(|(time, _)| *time < now) {
            return Err(invalid_value(
                format!("event at t = {} s", time.to_seconds()),
                format!(
                    "the run is at t = {} s already: it would never happen",
                    now.to_seconds()
                ),
            ));
        }
        self.sim.add_events(scheduled).py()?;
        self.finished = false;
        self.refresh_references(py)
    }

    /// Adds a trigger, spelled as a ``[[triggers]]`` entry of a scenario file: a dict (or
    /// keyword arguments) with an optional ``name``, ``when = {"frame", "reference", "below"
    /// | "above"}`` (the distance between the two frames' origins, m) and ``then`` (an event's
    /// action without ``time``), which fires once, after the first step at whose end the
    /// condition holds. Checked against the World as it is now.
    ///
    /// Raises InvalidValueError, UnknownNameError, TopologyError, NonFiniteError,
    /// TypeError. Nothing changes on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn add_trigger(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: TriggerSpec = dict_or_kwargs(py, spec, fields, "trigger")?;
        let world = self.world.bind(py).try_borrow()?;
        let what = format!("triggers[{}]", self.sim.triggers.len());
        let triggers = call::triggers(&world.world, &spec, &what).py()?;
        drop(world);
        self.sim.add_triggers(triggers);
        self.refresh_references(py)
    }

    /// Sets what is recorded, spelled as the ``[recording]`` table of a scenario file: a dict
    /// (or keyword arguments) with ``interval`` (s, a whole multiple of the step),
    /// ``variables`` (``"<frame>.<item>"``, ``"<frame>@<reference>.<item>"``, …; see
    /// docs/scenarios.md) and an optional ``file`` (the CLI's CSV). It replaces the
    /// scenario's recording; allowed only before the run has begun.
    ///
    /// Raises InvalidValueError (an unknown key, an interval that is not a multiple of the
    /// step, a variable the World cannot record, the run has begun), UnknownNameError,
    /// TypeError. Nothing changes on error.
    #[pyo3(signature = (spec=None, **fields))]
    fn set_recording(
        &mut self,
        py: Python<'_>,
        spec: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let spec: RecordingSpec = dict_or_kwargs(py, spec, fields, "recording")?;
        let world = self.world.bind(py).try_borrow()?;
        let (interval, probes) = call::recording(&world.world, &spec, self.sim.step).py()?;
        drop(world);
        self.sim.set_recording(Some(interval), probes).py()?;
        self.sim.recording_file = spec.file;
        self.refresh_references(py)
    }

    /// Removes every frame-switch trigger (those of the scenario's ``[[frame_switches]]``
    /// too).
    fn clear_frame_switches(&mut self, py: Python<'_>) -> PyResult<()> {
        self.sim.frame_switches.clear();
        self.refresh_references(py)
    }

    /// The frame-switch triggers, in the order added: a list of :class:`FrameSwitch` with
    /// ``body``, ``frame``, ``reference`` (names; None for one removed from the World since),
    /// ``distance`` (m), ``when`` (``"approach"`` or ``"departure"``) and ``fired_at`` (the
    /// simulation time, s, at which it fired; None until it has).
    #[getter]
    fn frame_switches(&self, py: Python<'_>) -> PyResult<Vec<PyFrameSwitch>> {
        let world = self.world.bind(py).try_borrow()?;
        let w = &world.world;
        let frame_name = |id| w.frames().name(id).ok().map(str::to_owned);
        Ok(self
            .sim
            .frame_switches
            .iter()
            .map(|t| PyFrameSwitch {
                body: w.body(t.body).ok().map(|b| b.name().to_owned()),
                frame: frame_name(t.frame),
                reference: frame_name(t.reference),
                distance: t.distance,
                when: match t.sense {
                    SwitchSense::Approach => "approach",
                    SwitchSense::Departure => "departure",
                },
                fired_at: t.fired_at,
            })
            .collect())
    }

    /// The condition-triggered actions (``[[triggers]]`` and ``add_trigger``): a list of
    /// :class:`TriggerState` with ``name``, ``frame`` and ``reference`` (the two frames whose
    /// distance is checked), ``distance`` (m), ``when`` (``"below"`` or ``"above"``) and
    /// ``fired_at`` (the simulation time, s, at which it fired; None until it has).
    #[getter]
    fn triggers(&self, py: Python<'_>) -> PyResult<Vec<PyTriggerState>> {
        let world = self.world.bind(py).try_borrow()?;
        let w = &world.world;
        let frame_name = |id| w.frames().name(id).ok().map(str::to_owned);
        Ok(self
            .sim
            .triggers
            .iter()
            .map(|t| {
                let dynbody::sim::Condition::Distance {
                    frame,
                    reference,
                    distance,
                    sense,
                } = t.condition;
                PyTriggerState {
                    name: t.name.clone(),
                    frame: frame_name(frame),
                    reference: frame_name(reference),
                    distance,
                    when: match sense {
                        SwitchSense::Approach => "below",
                        SwitchSense::Departure => "above",
                    },
                    fired_at: t.fired_at,
                }
            })
            .collect())
    }

    /// The name the scenario was loaded under (its path, or ``from_toml``'s ``source``).
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// ``[recording] file`` as written in the scenario (relative to the scenario file's
    /// directory, where ``dynbody run`` writes it), or None.
    #[getter]
    fn recording_file(&self) -> Option<String> {
        self.sim.recording_file.clone()
    }

    /// Whether the run stops with SurfaceImpactError when a body's composite centre of mass
    /// goes below the reference surface of an installed planet (checked after every step;
    /// the scenario's ``[simulation] surface_check``, default True).
    #[getter]
    fn surface_check(&self) -> bool {
        self.sim.surface_check
    }

    #[setter]
    fn set_surface_check(&mut self, value: bool) {
        self.sim.surface_check = value;
    }

    /// When a timed event applies: ``"exact"`` (a step is shortened to end on its time; the
    /// default) or ``"step_grid"`` (at the first step boundary at or after its time, without
    /// shortening a step, as JEOD's timed actions do); the scenario's ``[simulation]
    /// event_timing``. Setting another name raises UnknownNameError.
    #[getter]
    fn event_timing(&self) -> &'static str {
        self.sim.event_timing.name()
    }

    #[setter]
    fn set_event_timing(&mut self, value: &str) -> PyResult<()> {
        self.sim.event_timing = dynbody::sim::EventTiming::from_name(value).py()?;
        Ok(())
    }

    /// What a detach event of a body that is not attached (to the parent it names, to any
    /// parent, or to a frame) does: ``"error"`` (the default: the run stops with the error)
    /// or ``"warn"`` (it does nothing and its warning is added to ``warnings``, as JEOD with
    /// ``terminate_on_error = false``). Scenario key ``[simulation] on_invalid_event``.
    /// Another name raises UnknownNameError.
    #[getter]
    fn on_invalid_event(&self) -> &'static str {
        self.sim.on_invalid_event.name()
    }

    #[setter]
    fn set_on_invalid_event(&mut self, value: &str) -> PyResult<()> {
        self.sim.on_invalid_event = dynbody::sim::OnInvalidEvent::from_name(value).py()?;
        Ok(())
    }

    /// The warnings of the events that did nothing (``on_invalid_event = "warn"``), in the
    /// order they happened: each names the event's index, its time and why.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.sim.warnings.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation('{}', step {:?} s, duration {:?} s, {} events, {} recorded variables{})",
            self.source,
            self.sim.step.to_seconds(),
            self.sim.duration.to_seconds(),
            self.sim.events.len(),
            self.sim.probes.len(),
            if self.finished { ", finished" } else { "" }
        )
    }
}

/// Reads the scenario file ``path`` (a TOML scenario, ``dynbody docs scenarios``) and builds its
/// :class:`Simulation`. Raises ScenarioError naming the file: it cannot be read, it is not
/// UTF-8 text (``path:line:column: byte 0xE9 at byte offset N ...``, the first invalid
/// byte), it is malformed (``path:line:column: ...``), or an entry names something that
/// does not exist or breaks an engine rule (``path:line:column: bodies[1] 'payload': ...``,
/// the entry's line).
#[pyfunction]
pub fn load_scenario(py: Python<'_>, path: PathBuf) -> PyResult<PySimulation> {
    let source = path.display().to_string();
    let text = dynbody::scenario::read_file(&path, &source).py()?;
    PySimulation::build(py, &text, &source)
}
