//! A run: a World plus its schedule (timed events), step, end time and recording.

use crate::body::OwnedGeometry;
use crate::body::StateItems;
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::{BodyId, FrameId};
use crate::loads::{Load, LoadId};
use crate::time::Duration;
use crate::world::World;

/// What an event does.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// Set a load's value.
    SetLoad(LoadId, Load),
    /// Switch a load on or off.
    SetLoadActive(LoadId, bool),
    /// Attach `child` to `parent` (in flight: momentum conserved).
    Attach {
        /// The child.
        child: BodyId,
        /// The parent.
        parent: BodyId,
        /// Where.
        geometry: OwnedGeometry,
    },
    /// Move the attached `child` to a new place on its `parent` (JEOD's `BodyReattach`;
    /// momentum conserved, [`World::reattach`]).
    Reattach {
        /// The child.
        child: BodyId,
        /// Its parent.
        parent: BodyId,
        /// The new place.
        geometry: OwnedGeometry,
    },
    /// Detach `child` (from `parent` when given).
    Detach {
        /// The child.
        child: BodyId,
        /// Its expected parent.
        parent: Option<BodyId>,
    },
    /// Hold `body`'s tree to `reference` (kinematic attachment), at `offset`, or where it is
    /// when `offset` is `None`.
    AttachToFrame {
        /// The body.
        body: BodyId,
        /// The frame held to.
        reference: FrameId,
        /// The held body frame.
        body_frame: FrameId,
        /// Its pose in `reference` (`None`: its current pose).
        offset: Option<crate::math::Pose>,
    },
    /// Release a kinematic attachment.
    DetachFromFrame(BodyId),
    /// Switch the integration frame of a body's tree (state preserved, spec §3.4.4).
    SwitchFrame {
        /// The body.
        body: BodyId,
        /// The new integration frame.
        frame: FrameId,
    },
    /// Apply a state initialization (relative to any reference; it must be ready).
    Initialize(Box<crate::actions::StateInit>),
    /// Change a body's core mass properties (the structure's state is kept).
    SetMass {
        /// The body.
        body: BodyId,
        /// The new core properties.
        properties: Box<crate::mass::MassProperties>,
    },
    /// Command a reaction wheel's motor torque (N·m).
    SetWheelTorque {
        /// The body.
        body: BodyId,
        /// The wheel.
        wheel: String,
        /// The torque.
        torque: f64,
    },
    /// Switch a load model on or off.
    SetModelActive {
        /// The body.
        body: BodyId,
        /// The model.
        model: String,
        /// On or off.
        active: bool,
    },
    /// Add or replace one gravity control of a body.
    SetGravity {
        /// The body.
        body: BodyId,
        /// The control.
        control: crate::env::GravityControl,
    },
    /// Override state items of a body frame, then propagate.
    SetState {
        /// The body whose tree is set.
        body: BodyId,
        /// The body frame.
        frame: FrameId,
        /// Which items.
        items: StateItems,
        /// Their values.
        state: FrameState,
    },
}

/// When a distance-triggered frame switch fires.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwitchSense {
    /// When the body comes within the distance.
    Approach,
    /// When the body goes beyond the distance.
    Departure,
}

/// A frame switch that fires once, at the end of the first step after which the body's
/// composite CoM is within (approach) or beyond (departure) `distance` of `reference`'s
/// origin (JEOD's frame-switch body action; spec Test DynBody_4).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameSwitchTrigger {
    /// The body whose tree switches.
    pub body: BodyId,
    /// The new integration frame.
    pub frame: FrameId,
    /// The frame whose origin the distance is measured from.
    pub reference: FrameId,
    /// The distance, m.
    pub distance: f64,
    /// Approach or departure.
    pub sense: SwitchSense,
    /// Elapsed time (s) at which it fired, once it has.
    pub fired_at: Option<f64>,
}

/// A condition checked after every step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Condition {
    /// The distance between the origins of `frame` and `reference` (m) is below
    /// (approach) or above (departure) `distance`.
    Distance {
        /// One frame.
        frame: FrameId,
        /// The other.
        reference: FrameId,
        /// m.
        distance: f64,
        /// Below or above.
        sense: SwitchSense,
    },
}

/// An action fired once, after the first step at whose end its condition holds (JEOD's
/// body actions with an activation condition).
#[derive(Debug, Clone, PartialEq)]
pub struct Trigger {
    /// Name in reports.
    pub name: String,
    /// When.
    pub condition: Condition,
    /// What.
    pub action: Event,
    /// Elapsed time (s) at which it fired, once it has.
    pub fired_at: Option<f64>,
}

/// Where the scheduled actions come from, for the errors they raise when they fire (filled
/// by the scenario builder; empty for a Simulation built in code).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Origins {
    /// The scenario file.
    pub file: String,
    /// `(index in [[events]], line)` of each of `Simulation::events`, in the same order.
    pub events: Vec<(usize, usize)>,
    /// `(index in [[triggers]], line)` of each of `Simulation::triggers`, in the same order.
    pub triggers: Vec<(usize, usize)>,
}

impl Origins {
    /// `error` raised at `time` (s) by the action at `position` of `events` or `triggers`
    /// (`kind`), wrapped in [`Error::InEvent`].
    fn wrap(&self, kind: &'static str, position: usize, time: f64, error: Error) -> Error {
        let table = if kind == "events" {
            &self.events
        } else {
            &self.triggers
        };
        let (index, line) = table.get(position).copied().unwrap_or((position, 0));
        Error::InEvent {
            file: self.file.clone(),
            kind,
            index,
            line,
            time,
            source: Box::new(error),
        }
    }
}

/// One recorded quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Probe {
    /// Position (3), velocity (3), left quaternion (4) or angular velocity (3) of `frame`
    /// relative to `reference`.
    State {
        /// Subject.
        frame: FrameId,
        /// Reference (the subject's parent when the probe was made, if `follow`).
        reference: FrameId,
        /// Recorded as `<frame>.<item>`: relative to the subject's parent *at each sample*
        /// (for a body frame, its current integration frame, also after a frame switch).
        follow: bool,
        /// 0 position, 1 velocity, 2 quaternion, 3 angular velocity.
        item: u8,
    },
    /// A body frame's acceleration (0), non-gravitational acceleration (1) or angular
    /// acceleration (2) from the last step.
    Derivative {
        /// The body frame.
        frame: FrameId,
        /// Which one.
        item: u8,
    },
    /// Euler angles (rad) of `frame` relative to `reference` in `sequence` (JEOD
    /// transformation sequence of `T_reference_frame`).
    Euler {
        /// Subject.
        frame: FrameId,
        /// Reference (the subject's parent when the probe was made, if `follow`).
        reference: FrameId,
        /// Relative to the subject's parent at each sample (no `@reference` given).
        follow: bool,
        /// The sequence.
        sequence: crate::math::EulerSequence,
    },
    /// Orbital elements of `frame`'s origin relative to `reference` (a planet's inertial or
    /// planet-fixed frame) with the planet's GM `mu`: the columns of [`ELEMENT_COLUMNS`].
    Elements {
        /// Subject.
        frame: FrameId,
        /// The planet frame.
        reference: FrameId,
        /// GM, m³/s².
        mu: f64,
    },
    /// Mass properties of `body`: its composite (`composite`, the body and everything
    /// attached below it) or its core: mass (0; kg, 1 column), centre of mass (1; m,
    /// structural frame, 3) or inertia about the centre of mass (2; kg·m², body axes, 9,
    /// row-major).
    Mass {
        /// The body.
        body: crate::handles::BodyId,
        /// Composite (true) or core (false).
        composite: bool,
        /// Which property.
        item: u8,
    },
    /// The reaction wheels of `body`, in the order they were added (the first `count`):
    /// their speeds relative to the body (rad/s; item 0) or spin momenta (N·m·s; item 1).
    Wheels {
        /// The body.
        body: crate::handles::BodyId,
        /// Speeds (0) or momenta (1).
        item: u8,
        /// How many wheels (the columns).
        count: usize,
    },
    /// The loads collected on `body` (its own and those transmitted from the bodies below
    /// it; spec eqs. 3.7–3.12), structural frame, about its composite CoM: force (N) of the
    /// effector (0), environmental (1), non-transmitted (2) category or their total (6);
    /// torque (N·m) likewise (3, 4, 5; total 7).
    Loads {
        /// The body.
        body: crate::handles::BodyId,
        /// Which sum.
        item: u8,
    },
    /// Geodetic latitude, longitude (rad) and altitude (m) of `frame`'s origin on a planet
    /// of `shape` whose planet-fixed frame is `fixed`.
    Geodetic {
        /// Subject.
        frame: FrameId,
        /// The planet-fixed frame.
        fixed: FrameId,
        /// The planet's shape.
        shape: crate::derived::PlanetShape,
    },
    /// The state of `frame` relative to the LVLH frame of `vehicle` (its composite body
    /// frame) about the planet whose inertial frame is `planet`: position (0), velocity (1),
    /// quaternion (2), angular velocity (3).
    Lvlh {
        /// Subject.
        frame: FrameId,
        /// The vehicle's composite body frame.
        vehicle: FrameId,
        /// The planet's inertial frame.
        planet: FrameId,
        /// Which item.
        item: u8,
        /// In JEOD's circular curvilinear coordinates
        /// ([`crate::derived::curvilinear_from_rectilinear`]).
        curvilinear: bool,
    },
    /// The state of `frame` relative to the NED frame at its own geodetic sub-point on the
    /// planet of `shape` with planet-fixed frame `fixed`: velocity (1: north, east, down,
    /// m/s, relative to the planet-fixed frame), quaternion (2), angular velocity (3).
    Ned {
        /// Subject.
        frame: FrameId,
        /// The planet-fixed frame.
        fixed: FrameId,
        /// The planet's shape.
        shape: crate::derived::PlanetShape,
        /// Which item.
        item: u8,
    },
}

impl Probe {
    /// The frame this probe's values are relative to now (`None` for probes without one:
    /// accelerations), and whether it can change during a run.
    pub fn reference_frame(&self, world: &World) -> Option<FrameId> {
        let current_parent = |frame: FrameId, fallback: FrameId| {
            world
                .frames()
                .get(frame)
                .ok()
                .and_then(|f| f.parent())
                .unwrap_or(fallback)
        };
        match *self {
            Probe::State {
                frame,
                reference,
                follow,
                ..
            }
            | Probe::Euler {
                frame,
                reference,
                follow,
                ..
            } => Some(if follow {
                current_parent(frame, reference)
            } else {
                reference
            }),
            Probe::Elements { reference, .. } => Some(reference),
            Probe::Geodetic { fixed, .. } | Probe::Ned { fixed, .. } => Some(fixed),
            Probe::Lvlh { vehicle, .. } => Some(vehicle),
            Probe::Derivative { .. } | Probe::Wheels { .. } => None,
            Probe::Mass { body, .. } | Probe::Loads { body, .. } => world
                .body(body)
                .ok()
                .map(|b| b.structure())
                .filter(|_| matches!(*self, Probe::Loads { .. } | Probe::Mass { item: 1, .. })),
        }
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        match self {
            Probe::State { item: 2, .. } | Probe::Lvlh { item: 2, .. } | Probe::Ned { item: 2, .. } => 4,
            Probe::Elements { .. } => ELEMENT_COLUMNS.len(),
            Probe::Mass { item: 0, .. } => 1,
            Probe::Mass { item: 2, .. } => 9,
            Probe::Wheels { count, .. } => *count,
            _ => 3,
        }
    }
}

/// The columns of an orbital-elements probe, in order (SI: m, rad, s, J/kg).
pub const ELEMENT_COLUMNS: [&str; 12] = [
    "semi_major_axis",
    "eccentricity",
    "inclination",
    "raan",
    "arg_periapsis",
    "true_anomaly",
    "mean_anomaly",
    "period",
    "specific_energy",
    "periapsis_radius",
    "apoapsis_radius",
    "arg_latitude",
];

/// Recorded samples: `times` (s) and one row of `values` per time, columns named in `columns`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    /// Column names (`"<variable>[k]"`).
    pub columns: Vec<String>,
    /// Sample times, s from the start.
    pub times: Vec<f64>,
    /// Row-major samples, `times.len() × columns.len()`.
    pub values: Vec<f64>,
    /// The frame each variable's values are relative to, as it changes: `(probe index,
    /// time from which it holds (s), frame name)`, one entry at the first sample of every
    /// probe that has a reference (an LVLH probe names the vehicle frame, a derivative has
    /// none) and one each time it changes (a `<frame>.<item>` variable follows its frame's
    /// parent, which a frame switch changes).
    pub reference_frames: Vec<(usize, f64, String)>,
}

/// Appends position (0), velocity (1), quaternion (2) or angular velocity (3) of a state.
fn push_item(values: &mut Vec<f64>, s: &FrameState, item: u8) {
    match item {
        0 => values.extend_from_slice(s.position.as_slice()),
        1 => values.extend_from_slice(s.velocity.as_slice()),
        2 => values.extend_from_slice(&s.attitude().to_scalar_first()),
        _ => values.extend_from_slice(s.ang_vel.as_slice()),
    }
}

/// A ready-to-run simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The world.
    pub world: World,
    /// The integration step (exact).
    pub step: Duration,
    /// Run length (exact).
    pub duration: Duration,
    /// Events, sorted by time (stable for equal times: file order).
    pub events: Vec<(Duration, Event)>,
    /// Recording interval (exact); `None`: no recording.
    pub interval: Option<Duration>,
    /// Recorded variables and their column names.
    pub probes: Vec<(String, Probe)>,
    /// The samples so far.
    pub recording: Recording,
    /// The scenario's `[recording] file`, if any (for the caller to write).
    pub recording_file: Option<String>,
    /// Steps taken so far.
    pub steps_taken: u64,
    /// Distance-triggered frame switches (checked after every step).
    pub frame_switches: Vec<FrameSwitchTrigger>,
    /// Condition-triggered actions (checked after every step, after the frame switches).
    pub triggers: Vec<Trigger>,
    /// Stop with [`Error::BelowSurface`] when a body's composite CoM goes below the
    /// reference surface of an installed planet (checked after every step; default on).
    pub surface_check: bool,
    /// When a timed event applies: at its exact time (a step is shortened to end there;
    /// the default) or at the first step boundary at or after it (JEOD).
    pub event_timing: EventTiming,
    /// What a detach event of a body that is not attached (to the given parent, or to a
    /// frame) does: stop the run with the error (the default) or record a warning in
    /// `warnings` and do nothing (JEOD with `terminate_on_error = false`).
    pub on_invalid_event: OnInvalidEvent,
    /// The warnings of events that did nothing (`on_invalid_event = Warn`), in order.
    pub warnings: Vec<String>,
    /// Where `events` and `triggers` come from (for their errors).
    pub origins: Origins,
    next_event: usize,
}

/// What a detach event of a body that is not attached does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnInvalidEvent {
    /// Stop the run with the error.
    #[default]
    Error,
    /// Record a warning and do nothing.
    Warn,
}

crate::error::named_choices!(OnInvalidEvent, "on_invalid_event choice", {
    Error => "error",
    Warn => "warn",
});

/// When a timed event applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EventTiming {
    /// At its exact time: the step that would pass it is shortened to end there, and the
    /// next one ends on the step grid again.
    #[default]
    Exact,
    /// At the first boundary of the step grid at or after it, without shortening a step
    /// (JEOD's timed actions: one scheduled at 32.777 s with a 0.01 s step applies at
    /// 32.78 s).
    StepGrid,
}

crate::error::named_choices!(EventTiming, "event timing", {
    Exact => "exact",
    StepGrid => "step_grid",
});

/// The recording's column names of `probes` (`"<variable>[k]"`).
fn columns_of(probes: &[(String, Probe)]) -> Vec<String> {
    probes
        .iter()
        .flat_map(|(name, p)| (0..p.width()).map(move |k| format!("{name}[{k}]")))
        .collect()
}

impl Simulation {
    /// A simulation of `world` (its clock at the start) with the given schedule.
    pub fn new(
        world: World,
        step: Duration,
        duration: Duration,
        mut events: Vec<(Duration, Event)>,
        interval: Option<Duration>,
        probes: Vec<(String, Probe)>,
    ) -> Self {
        events.sort_by_key(|(t, _)| *t);
        let columns = columns_of(&probes);
        Self {
            world,
            step,
            duration,
            events,
            interval,
            probes,
            recording: Recording {
                columns,
                ..Default::default()
            },
            recording_file: None,
            steps_taken: 0,
            frame_switches: Vec::new(),
            triggers: Vec::new(),
            surface_check: true,
            event_timing: EventTiming::Exact,
            on_invalid_event: OnInvalidEvent::Error,
            warnings: Vec::new(),
            origins: Origins::default(),
            next_event: 0,
        }
    }

    /// Schedules `events` (all of one entry, e.g. a `set_load` with `active` gives two):
    /// after every scheduled event at or before their time, so events at equal times keep
    /// the order they were added in. Refused (nothing changes): a time already past, or
    /// after the end of the run. An event at the current time applies when the run goes
    /// on, before its next step.
    pub fn add_events(&mut self, events: Vec<(Duration, Event)>) -> Result<()> {
        let now = self.world.clock.elapsed();
        for (time, _) in &events {
            if *time < now {
                return Err(Error::InvalidValue {
                    what: format!("event at t = {} s", time.to_seconds()),
                    rule: format!(
                        "the run is at t = {} s already: it would never happen",
                        now.to_seconds()
                    ),
                });
            }
            if *time > self.duration {
                return Err(Error::InvalidValue {
                    what: format!("event at t = {} s", time.to_seconds()),
                    rule: format!(
                        "is after the end of the run ({} s): it would never happen",
                        self.duration.to_seconds()
                    ),
                });
            }
        }
        let index = self.origins.events.iter().map(|(i, _)| i + 1).max().unwrap_or(0);
        for (time, event) in events {
            let at = self.next_event
                + self.events[self.next_event..]
                    .iter()
                    .take_while(|(t, _)| *t <= time)
                    .count();
            self.events.insert(at, (time, event));
            if self.origins.events.len() + 1 == self.events.len() {
                self.origins.events.insert(at, (index, 0));
            }
        }
        Ok(())
    }

    /// Replaces what is recorded (`None`: nothing), before the run has begun. Refused once a
    /// step has been taken or a sample recorded (a recording does not change its columns
    /// part way).
    pub fn set_recording(&mut self, interval: Option<Duration>, probes: Vec<(String, Probe)>) -> Result<()> {
        if self.steps_taken > 0 || !self.recording.times.is_empty() {
            return Err(Error::InvalidValue {
                what: "recording".into(),
                rule: "cannot change once the run has begun (it has samples or steps already)".into(),
            });
        }
        let columns = columns_of(&probes);
        self.interval = interval;
        self.probes = probes;
        self.recording = Recording {
            columns,
            ..Default::default()
        };
        Ok(())
    }

    /// Adds condition-triggered actions (all of one entry), checked after every step from
    /// now on.
    pub fn add_triggers(&mut self, triggers: Vec<Trigger>) {
        let index = self
            .origins
            .triggers
            .iter()
            .map(|(i, _)| i + 1)
            .max()
            .unwrap_or(0);
        for trigger in triggers {
            if self.origins.triggers.len() == self.triggers.len() {
                self.origins.triggers.push((index, 0));
            }
            self.triggers.push(trigger);
        }
    }

    /// Runs to the end: events due at the start are applied first; every step ends on the
    /// step grid, on an event time or on the end, whichever comes first; events at a time are
    /// applied right after the step that reaches it (multi-step integrators restart); samples
    /// are taken at every multiple of the interval.
    pub fn run(&mut self) -> Result<()> {
        self.run_until(self.duration)
    }

    /// [`Self::run`] up to `until` (clamped to the end); may be called again to continue (a
    /// run resumed after an error continues from the last good state).
    ///
    /// `run_until` never shortens a step: it takes the steps of the whole run (on the step
    /// grid, ending on event times and on the end) that end at or before `until`, and stops
    /// at the last of them. So a run split into any pieces takes exactly the steps of one
    /// [`Self::run`] and ends bit-identical to it; the clock may stop short of an `until`
    /// that is not a step end (put an event there to stop exactly).
    pub fn run_until(&mut self, until: Duration) -> Result<()> {
        let until = until.min(self.duration);
        self.apply_due_events()?;
        self.record_if_due()?;
        if self.surface_check {
            self.world.check_above_surfaces()?;
        }
        while let Some(stop) = self.next_step_end() {
            if stop > until {
                break;
            }
            let now = self.world.clock.elapsed();
            self.world.step(stop - now)?;
            self.steps_taken += 1;
            self.apply_due_events()?;
            self.apply_frame_switches()?;
            self.apply_triggers()?;
            self.record_if_due()?;
            // After the sample, so that the recording shows the step that went below.
            if self.surface_check {
                self.world.check_above_surfaces()?;
            }
        }
        Ok(())
    }

    /// The end of the next step of the run: the next point of the step grid, or the next
    /// event time or the end of the run when either comes first; `None` at the end.
    fn next_step_end(&self) -> Option<Duration> {
        let now = self.world.clock.elapsed();
        if now >= self.duration {
            return None;
        }
        let step_ns = self.step.total_nanoseconds();
        let grid = Duration::from_total_nanoseconds((now.total_nanoseconds() / step_ns + 1) * step_ns);
        let mut stop = grid.min(self.duration);
        if self.event_timing == EventTiming::Exact {
            if let Some((t, _)) = self.events.get(self.next_event) {
                if *t > now && *t < stop {
                    stop = *t;
                }
            }
        }
        Some(stop)
    }

    fn apply_due_events(&mut self) -> Result<()> {
        let now = self.world.clock.elapsed();
        let mut applied = false;
        while let Some((t, action)) = self.events.get(self.next_event) {
            if *t > now {
                break;
            }
            let action = action.clone();
            if let Some(warning) = self.event_without_effect(&action)? {
                self.warnings.push(format!(
                    "event {} at t = {} s did nothing: {warning}",
                    self.next_event,
                    now.to_seconds()
                ));
            } else {
                self.apply_event(action)
                    .map_err(|e| self.origins.wrap("events", self.next_event, now.to_seconds(), e))?;
            }
            self.next_event += 1;
            applied = true;
        }
        if applied {
            self.world.reset_integrators();
        }
        Ok(())
    }

    /// With `on_invalid_event = Warn`: why a detach event would do nothing (the body is not
    /// attached to the parent it names, to any parent, or to a frame); `None` otherwise.
    fn event_without_effect(&self, action: &Event) -> Result<Option<String>> {
        if self.on_invalid_event == OnInvalidEvent::Error {
            return Ok(None);
        }
        let name = |body| self.world.body(body).map(|b| b.name.clone());
        Ok(match *action {
            Event::Detach { child, parent } => {
                let attached = match parent {
                    Some(p) => self.world.is_attached_to(child, p)?,
                    None => self.world.body(child)?.parent.is_some(),
                };
                match (attached, parent) {
                    (true, _) => None,
                    (false, Some(p)) => Some(format!("'{}' is not attached to '{}'", name(child)?, name(p)?)),
                    (false, None) => Some(format!("'{}' is not attached to a parent", name(child)?)),
                }
            }
            Event::DetachFromFrame(body) => {
                let root = self.world.root_body(body)?;
                match self.world.body(root)?.kinematic {
                    Some(_) => None,
                    None => Some(format!("'{}' is not attached to a frame", name(body)?)),
                }
            }
            _ => None,
        })
    }

    /// Carries out one action.
    fn apply_event(&mut self, action: Event) -> Result<()> {
        match action {
            Event::SetLoad(id, load) => self.world.set_load(id, load)?,
            Event::SetLoadActive(id, active) => self.world.set_load_active(id, active)?,
            Event::SetState {
                body,
                frame,
                items,
                state,
            } => {
                self.world.set_state(body, items, &state, frame)?;
                self.world.propagate_state(body)?;
            }
            Event::Attach {
                child,
                parent,
                geometry,
            } => self.world.attach(child, parent, geometry.as_geometry())?,
            Event::Reattach {
                child,
                parent,
                geometry,
            } => self.world.reattach(child, parent, geometry.as_geometry())?,
            Event::Detach { child, parent } => match parent {
                Some(p) => self.world.detach_from(child, p)?,
                None => self.world.detach(child)?,
            },
            Event::AttachToFrame {
                body,
                reference,
                body_frame,
                offset,
            } => match offset {
                Some(offset) => self.world.attach_to_frame(body, reference, body_frame, offset)?,
                None => self.world.attach_to_frame_here(body, reference, body_frame)?,
            },
            Event::DetachFromFrame(body) => self.world.detach_from_frame(body)?,
            Event::SwitchFrame { body, frame } => self.world.switch_integration_frame(body, frame)?,
            Event::SetGravity { body, control } => self.world.set_gravity_control(body, control)?,
            Event::SetWheelTorque { body, wheel, torque } => {
                self.world.set_wheel_torque(body, &wheel, torque)?
            }
            Event::SetModelActive { body, model, active } => {
                self.world.set_load_model_active(body, &model, active)?
            }
            Event::Initialize(init) => self.world.initialize_now(&init)?,
            Event::SetMass { body, properties } => self.world.set_core_properties(body, *properties)?,
        }
        Ok(())
    }

    /// Fires the triggers whose condition now holds (each once).
    fn apply_triggers(&mut self) -> Result<()> {
        let mut fired = false;
        for k in 0..self.triggers.len() {
            if self.triggers[k].fired_at.is_some() {
                continue;
            }
            let Condition::Distance {
                frame,
                reference,
                distance,
                sense,
            } = self.triggers[k].condition;
            let now = self.world.clock.elapsed_seconds();
            let d = match self.world.relative_state(frame, reference) {
                Ok(s) => s.position.norm(),
                Err(e) => return Err(self.origins.wrap("triggers", k, now, e)),
            };
            let due = match sense {
                SwitchSense::Approach => d < distance,
                SwitchSense::Departure => d > distance,
            };
            if due {
                let action = self.triggers[k].action.clone();
                self.apply_event(action)
                    .map_err(|e| self.origins.wrap("triggers", k, now, e))?;
                self.triggers[k].fired_at = Some(self.world.clock.elapsed_seconds());
                fired = true;
            }
        }
        if fired {
            self.world.reset_integrators();
        }
        Ok(())
    }

    /// Fires the distance-triggered frame switches whose condition now holds.
    fn apply_frame_switches(&mut self) -> Result<()> {
        let mut fired = false;
        for k in 0..self.frame_switches.len() {
            let trigger = self.frame_switches[k].clone();
            if trigger.fired_at.is_some() {
                continue;
            }
            let root = self.world.root_body(trigger.body)?;
            let composite = self.world.body(root)?.frames[crate::body::COMPOSITE_BODY].frame;
            let distance = self
                .world
                .relative_state(composite, trigger.reference)?
                .position
                .norm();
            let due = match trigger.sense {
                SwitchSense::Approach => distance < trigger.distance,
                SwitchSense::Departure => distance > trigger.distance,
            };
            if due {
                self.world.switch_integration_frame(trigger.body, trigger.frame)?;
                self.frame_switches[k].fired_at = Some(self.world.clock.elapsed_seconds());
                fired = true;
            }
        }
        if fired {
            self.world.reset_integrators();
        }
        Ok(())
    }

    fn record_if_due(&mut self) -> Result<()> {
        let Some(interval) = self.interval else {
            return Ok(());
        };
        let now = self.world.clock.elapsed();
        if now.total_nanoseconds() % interval.total_nanoseconds() != 0 {
            return Ok(());
        }
        // A resumed run does not sample the same instant twice.
        if self.recording.times.last() == Some(&now.to_seconds()) {
            return Ok(());
        }
        // Derivatives at the current state and loads (after this instant's events), for
        // every body frame recorded.
        if self
            .probes
            .iter()
            .any(|(_, p)| matches!(p, Probe::Derivative { .. }))
        {
            self.world.update_derivatives()?;
        }
        self.recording.times.push(now.to_seconds());
        self.note_reference_frames(now.to_seconds());
        for (_, probe) in &self.probes {
            let current = probe.reference_frame(&self.world);
            match *probe {
                Probe::State { frame, item, .. } => {
                    let reference = current.unwrap_or(frame);
                    let s = self.world.relative_state(frame, reference)?;
                    match item {
                        0 => self.recording.values.extend_from_slice(s.position.as_slice()),
                        1 => self.recording.values.extend_from_slice(s.velocity.as_slice()),
                        2 => self
                            .recording
                            .values
                            .extend_from_slice(&s.attitude().to_scalar_first()),
                        _ => self.recording.values.extend_from_slice(s.ang_vel.as_slice()),
                    }
                }
                Probe::Euler { frame, sequence, .. } => {
                    let s = self.world.relative_state(frame, current.unwrap_or(frame))?;
                    self.recording
                        .values
                        .extend_from_slice(&sequence.from_matrix(s.matrix()));
                }
                Probe::Elements { frame, reference, mu } => {
                    let s = self.world.relative_state(frame, reference)?;
                    let e = crate::orbit::OrbitalElements::from_state(mu, s.position, s.velocity)?;
                    self.recording.values.extend_from_slice(&[
                        e.semi_major_axis,
                        e.eccentricity,
                        e.inclination,
                        e.raan,
                        e.arg_periapsis,
                        e.true_anomaly,
                        e.mean_anomaly,
                        e.period,
                        e.specific_energy,
                        e.periapsis_radius,
                        e.apoapsis_radius,
                        e.arg_latitude,
                    ]);
                }
                Probe::Geodetic { frame, fixed, shape } => {
                    let s = self.world.relative_state(frame, fixed)?;
                    let g = shape.position_to_geodetic(&s.position)?;
                    self.recording
                        .values
                        .extend_from_slice(&[g.latitude, g.longitude, g.altitude]);
                }
                Probe::Lvlh {
                    frame,
                    vehicle,
                    planet,
                    item,
                    curvilinear,
                } => {
                    let v = self.world.relative_state(vehicle, planet)?;
                    let lvlh = crate::derived::lvlh_frame_state(&v.position, &v.velocity)?;
                    let s = self.world.relative_state(frame, planet)?;
                    let mut relative = FrameState::compose(&lvlh.inverse(), &s);
                    if curvilinear {
                        relative =
                            crate::derived::curvilinear_from_rectilinear(v.position.norm(), &relative)?;
                    }
                    push_item(&mut self.recording.values, &relative, item);
                }
                Probe::Ned {
                    frame,
                    fixed,
                    shape,
                    item,
                } => {
                    let s = self.world.relative_state(frame, fixed)?;
                    let ned = crate::derived::ned_of_point(&shape, &s.position)?;
                    let relative = FrameState::compose(&ned.inverse(), &s);
                    push_item(&mut self.recording.values, &relative, item);
                }
                Probe::Mass {
                    body,
                    composite,
                    item,
                } => {
                    let mass = self.world.body(body)?.mass();
                    let node = self.world.mass.get(mass)?;
                    let p = if composite { node.composite() } else { node.core() };
                    match item {
                        0 => self.recording.values.push(p.mass()),
                        1 => self.recording.values.extend_from_slice(p.position().as_slice()),
                        _ => {
                            let i = p.inertia().matrix();
                            for row in 0..3 {
                                for column in 0..3 {
                                    self.recording.values.push(i[(row, column)]);
                                }
                            }
                        }
                    }
                }
                Probe::Wheels { body, item, count } => {
                    for k in 0..count {
                        let (momentum, speed) = self.world.wheel_state_at(body, k)?;
                        self.recording
                            .values
                            .push(if item == 0 { speed } else { momentum });
                    }
                }
                Probe::Loads { body, item } => {
                    let loads = self.world.collected_loads(body)?;
                    let v = match item {
                        0..=2 => loads.force[usize::from(item)],
                        3..=5 => loads.torque[usize::from(item - 3)],
                        6 => loads.total_force(),
                        _ => loads.total_torque(),
                    };
                    self.recording.values.extend_from_slice(v.as_slice());
                }
                Probe::Derivative { frame, item } => {
                    let d = self.world.frame_derivatives(frame).unwrap_or_default();
                    let v = match item {
                        0 => d.acceleration,
                        1 => d.non_gravitational_acceleration,
                        _ => d.angular_acceleration,
                    };
                    self.recording.values.extend_from_slice(v.as_slice());
                }
            }
        }
        Ok(())
    }

    /// Adds an entry to [`Recording::reference_frames`] for every probe whose reference frame
    /// is new at this sample (allocates only then).
    fn note_reference_frames(&mut self, time: f64) {
        for (index, (_, probe)) in self.probes.iter().enumerate() {
            let Some(frame) = probe.reference_frame(&self.world) else {
                continue;
            };
            let Ok(name) = self.world.frames.name(frame) else {
                continue;
            };
            let last = self
                .recording
                .reference_frames
                .iter()
                .rev()
                .find(|(k, _, _)| *k == index)
                .map(|(_, _, n)| n.as_str());
            if last != Some(name) {
                self.recording
                    .reference_frames
                    .push((index, time, name.to_owned()));
            }
        }
    }

    /// The recorded column of `variable[k]`, if recorded.
    pub fn column(&self, name: &str) -> Result<Vec<f64>> {
        let c = self
            .recording
            .columns
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| Error::UnknownName {
                kind: "recorded column",
                name: name.into(),
            })?;
        let width = self.recording.columns.len();
        Ok(self
            .recording
            .values
            .iter()
            .skip(c)
            .step_by(width)
            .copied()
            .collect())
    }
}
