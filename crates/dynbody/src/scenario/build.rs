//! Building a [`Simulation`] from a parsed scenario. Every failure is an
//! [`Error::Scenario`] naming the table entry (e.g. `bodies[2] 'tug'`) and wrapping the
//! engine's own error; the World is new, so nothing is left half-built.

use super::conventions::Conventions;
use super::convert::{attitude, invalid, located, owned_geometry, v3, MassFields};
use super::locate::Locator;
use super::origin::Origin;
use super::schema::*;
use crate::actions::{Reference, StateInit, StateValues};
use crate::body::OwnedGeometry;
use crate::body::{BodyOptions, IntegratedFrame, StateItems};
use crate::dynamics::GravityField;
use crate::env::EphemerisUpdate;
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::{BodyId, FrameId};
use crate::integ::{AttitudeIntegration, IntegratorKind};
use crate::loads::{Load, LoadCategory};
use crate::mass::MassPoint;
use crate::math::{EulerSequence, LeftQuaternion, Pose};
use crate::sim::{Event, Origins, Probe, Simulation};
use crate::time::{duration_from_seconds, parse_epoch_with_utc, Duration, UtcBefore1972};
use crate::world::World;

/// A body frame of `body` by its short name (`composite_body`, `structure`, `core_body`, a
/// vehicle point) or the full name of a body frame (of `body` or, when it fires, of a body
/// attached to it: that is checked then).
fn body_frame(world: &World, source: Origin<'_>, at: &str, body: BodyId, frame: &str) -> Result<FrameId> {
    let name = located(source, at, world.body(body))?.name().to_string();
    let id = world
        .frame_id(&format!("{name}.{frame}"))
        .or_else(|_| world.frame_id(frame))
        .map_err(|_| {
            invalid(
                source,
                at,
                &format!("body '{name}' has no frame '{frame}' (nor is there a frame of that full name)"),
            )
        })?;
    if world.body_frame_owner(id).is_none() {
        return Err(invalid(
            source,
            at,
            &format!(
                "frame '{frame}' is not a body frame (give a frame of body '{name}': composite_body, structure, core_body, a vehicle point, or a body frame's full name)"
            ),
        ));
    }
    Ok(id)
}

/// `point` is a mass point of `body`.
fn check_point(world: &World, source: Origin<'_>, at: &str, body: BodyId, point: &str) -> Result<()> {
    let mass = located(source, at, world.body(body))?.mass();
    let node = located(source, at, world.mass().get(mass))?;
    located(source, at, node.point(point).map(|_| ()))
}

/// The parts of a state initialization (an `initialize` event) that can be checked before
/// it fires: the body, its subject frame, the reference (a frame that is not one of the
/// body's own; an LVLH frame of another vehicle; a planet of the environment) and, for
/// orbital elements, that the reference is a planet's frame and the elements give a state.
/// Whether the reference has its state then is checked when it fires.
fn check_state_init(world: &World, source: Origin<'_>, at: &str, init: &StateInit) -> Result<()> {
    let body = located(source, at, world.body_id(&init.body))?;
    body_frame(world, source, at, body, &init.subject)?;
    let environment = || {
        world.environment().ok_or_else(|| {
            invalid(
                source,
                at,
                "LVLH and NED references and orbital elements need an [environment] with the planet",
            )
        })
    };
    let planet_frames = |planet: &str| -> Result<(FrameId, Option<FrameId>)> {
        environment()?.frames_of(planet).ok_or_else(|| {
            invalid(
                source,
                at,
                &format!(
                    "unknown planet '{planet}' (the environment has: {})",
                    world
                        .environment()
                        .map(|e| e.planet_names().collect::<Vec<_>>().join(", "))
                        .unwrap_or_default()
                ),
            )
        })
    };
    match &init.reference {
        Reference::Frame(name) => {
            let frame = located(source, at, world.frame_id(name))?;
            if world
                .body_frame_owner(frame)
                .is_some_and(|(owner, _)| owner == body)
            {
                return Err(invalid(
                    source,
                    at,
                    &format!(
                        "the reference '{name}' is a frame of body '{}' itself, whose state is what is being set",
                        init.body
                    ),
                ));
            }
            if let StateValues::Elements {
                set, planet_radius, ..
            } = &init.values
            {
                let env = environment()?;
                let Some((planet, _)) = env.planet_of_frame(frame) else {
                    return Err(invalid(
                        source,
                        at,
                        &format!("orbital elements are relative to a planet's inertial or planet-fixed frame, and '{name}' is neither"),
                    ));
                };
                let radius = match planet_radius {
                    Some(r) => *r,
                    None => located(source, at, env.radius(planet))?,
                };
                let mu = located(source, at, env.mu(planet))?;
                located(source, at, set.to_state(mu, radius))?;
            }
        }
        Reference::Lvlh { vehicle, planet, .. } | Reference::VehicleNed { vehicle, planet, .. } => {
            let v = located(source, at, world.body_id(vehicle))?;
            if v == body && !crate::body::StateItems::ROTATIONAL.contains(init.values.items()) {
                return Err(invalid(
                    source,
                    at,
                    &format!(
                        "body '{vehicle}' can set only its attitude and rate (attitude, ang_vel or both) relative to its own LVLH or NED frame"
                    ),
                ));
            }
            let (_, fixed) = planet_frames(planet)?;
            if matches!(init.reference, Reference::VehicleNed { .. }) && fixed.is_none() {
                return Err(invalid(
                    source,
                    at,
                    &format!("NED reference on planet '{planet}': the planet has no planet-fixed frame (its rotation is 'none')"),
                ));
            }
        }
        Reference::Ned { planet, site, shape } => {
            let (_, fixed) = planet_frames(planet)?;
            if fixed.is_none() {
                return Err(invalid(
                    source,
                    at,
                    &format!("NED reference on planet '{planet}': the planet has no planet-fixed frame (its rotation is 'none')"),
                ));
            }
            let shape = match shape {
                Some(s) => *s,
                None => located(source, at, crate::actions::default_shape(environment()?, planet))?,
            };
            located(source, at, crate::derived::ned_frame_state(&shape, site))?;
        }
    }
    Ok(())
}

fn state_action(
    world: &World,
    source: Origin<'_>,
    at: &str,
    s: &StateSpec,
) -> Result<(BodyId, FrameId, StateItems, FrameState)> {
    let body = located(source, at, world.body_id(&s.body))?;
    let frame = body_frame(world, source, at, body, &s.frame)?;
    let mut state = FrameState::identity();
    let mut items = StateItems::NONE;
    let what = || at.to_string();
    if let Some(p) = s.position {
        located(source, at, state.set_position(v3(p), what))?;
        items = items.with(StateItems::POSITION);
    }
    if let Some(v) = s.velocity {
        located(source, at, state.set_velocity(v3(v), what))?;
        items = items.with(StateItems::VELOCITY);
    }
    if let Some(a) = &s.attitude {
        state.set_attitude(attitude(source, at, a)?);
        items = items.with(StateItems::ATTITUDE);
    }
    if let Some(w) = s.ang_vel {
        located(source, at, state.set_ang_vel(v3(w), what))?;
        items = items.with(StateItems::RATE);
    }
    if items.is_empty() {
        return Err(invalid(
            source,
            at,
            "sets nothing: give position, velocity, attitude and/or ang_vel",
        ));
    }
    Ok((body, frame, items, state))
}

pub(super) fn build(file: &ScenarioFile, file_name: &str, locator: &Locator<'_>) -> Result<Simulation> {
    let source = Origin::File(file_name);
    let mut world = World::new();
    let sim = &file.simulation;
    // A setting's error is located at its value.
    let setting = |at: &'static str, e: Error| locator.locate(e, at);
    let conventions = match &sim.conventions {
        Some(name) => located(source, "simulation.conventions", Conventions::from_name(name))
            .map_err(|e| setting("simulation.conventions", e))?,
        None => Conventions::Default,
    };
    let utc = match &sim.utc_before_1972 {
        Some(name) => located(
            source,
            "simulation.utc_before_1972",
            UtcBefore1972::from_name(name),
        )
        .map_err(|e| setting("simulation.utc_before_1972", e))?,
        None => conventions.utc_before_1972(),
    };
    if let Some(epoch) = &sim.epoch {
        let set = |world: &mut World| {
            let epoch = located(source, "simulation.epoch", parse_epoch_with_utc(epoch, None, utc))?;
            located(source, "simulation.epoch", world.set_epoch(epoch))
        };
        set(&mut world).map_err(|e| setting("simulation.epoch", e))?;
    }
    let step = located(
        source,
        "simulation.step",
        duration_from_seconds(sim.step, "simulation.step"),
    )
    .map_err(|e| setting("simulation.step", e))?;
    let duration = located(
        source,
        "simulation.duration",
        duration_from_seconds(sim.duration, "simulation.duration"),
    )
    .map_err(|e| setting("simulation.duration", e))?;
    if let Some(name) = &sim.integrator {
        let kind = located(source, "simulation.integrator", name.parse::<IntegratorKind>())
            .map_err(|e| setting("simulation.integrator", e))?;
        world.set_integrator(kind);
    }
    let attitude = match &sim.attitude_integration {
        Some(name) => located(
            source,
            "simulation.attitude_integration",
            name.parse::<AttitudeIntegration>(),
        )
        .map_err(|e| setting("simulation.attitude_integration", e))?,
        None => conventions.attitude_integration(),
    };
    world.set_attitude_integration(attitude);
    let ephemeris_update = match &sim.ephemeris_update {
        Some(name) => located(
            source,
            "simulation.ephemeris_update",
            EphemerisUpdate::from_name(name),
        )
        .map_err(|e| setting("simulation.ephemeris_update", e))?,
        None => conventions.ephemeris_update(),
    };
    world.set_ephemeris_update(ephemeris_update);
    if let Some(g) = &sim.gravity {
        let field = match g {
            GravitySpec::None => GravityField::None,
            GravitySpec::Uniform { acceleration } => GravityField::Uniform(v3(*acceleration)),
            GravitySpec::PointMass { mu } => GravityField::PointMass { mu: *mu },
        };
        located(source, "simulation.gravity", world.set_gravity(field))
            .map_err(|e| setting("simulation.gravity", e))?;
    }

    if let Some(environment) = &file.environment {
        super::environment::build_environment(&mut world, environment, file_name, conventions)?;
    }

    for (i, f) in file.frames.iter().enumerate() {
        add_frame(&mut world, source, i, f).map_err(|e| locator.locate(e, &format!("frames[{i}]")))?;
    }

    for (i, b) in file.bodies.iter().enumerate() {
        let id =
            add_body(&mut world, source, i, b).map_err(|e| locator.locate(e, &format!("bodies[{i}]")))?;
        for (k, p) in b.points.iter().enumerate() {
            let at = format!("bodies[{i}] '{}' points[{k}] '{}'", b.name, p.name);
            add_point(&mut world, source, &at, id, p)
                .map_err(|e| locator.locate(e, &format!("bodies[{i}].points[{k}]")))?;
        }
    }

    for (i, a) in file.attachments.iter().enumerate() {
        let at = format!("attachments[{i}] '{}' to '{}'", a.child, a.parent);
        let attach = |world: &mut World| -> Result<()> {
            let child = located(source, &at, world.body_id(&a.child))?;
            let parent = located(source, &at, world.body_id(&a.parent))?;
            let geometry = owned_geometry(source, &at, a)?;
            located(
                source,
                &at,
                world.attach_at_initialization(child, parent, geometry.as_geometry()),
            )
        };
        attach(&mut world).map_err(|e| locator.locate(e, &format!("attachments[{i}]")))?;
    }

    let mut touched = Vec::new();
    for (i, s) in file.states.iter().enumerate() {
        let at = format!("states[{i}] '{}' {}", s.body, s.frame);
        let set = |world: &mut World| -> Result<BodyId> {
            let (body, frame, items, state) = state_action(world, source, &at, s)?;
            located(source, &at, world.set_state(body, items, &state, frame))?;
            Ok(body)
        };
        touched.push(set(&mut world).map_err(|e| locator.locate(e, &format!("states[{i}]")))?);
    }
    for body in touched {
        located(source, "states", world.propagate_state(body))?;
    }

    // Body actions: staged, order-independent.
    let actions = super::convert::initializer_actions(&file.initializers, source, locator)?;
    if !actions.is_empty() {
        if let Err(e) = world.apply_actions(&actions) {
            // An error of one action is located at its entry.
            let entry = match &e {
                Error::InAction { action, .. } => actions.iter().position(|a| &a.name == action),
                _ => None,
            };
            let e = source.wrap("initializers", e);
            return Err(match entry {
                Some(k) => locator.locate(e, &format!("initializers[{k}]")),
                None => e,
            });
        }
    }

    for (i, l) in file.loads.iter().enumerate() {
        add_load(&mut world, source, &format!("loads[{i}]"), l)
            .map_err(|e| locator.locate(e, &format!("loads[{i}]")))?;
    }
    for (i, d) in file.drag.iter().enumerate() {
        add_drag(&mut world, source, &format!("drag[{i}]"), d)
            .map_err(|e| locator.locate(e, &format!("drag[{i}]")))?;
    }
    for (i, w) in file.reaction_wheels.iter().enumerate() {
        let at = format!("reaction_wheels[{i}] '{}.{}'", w.body, w.name);
        let add = |world: &mut World| -> Result<()> {
            let body = located(source, &at, world.body_id(&w.body))?;
            let wheel = crate::forces::ReactionWheel {
                axis: v3(w.axis),
                spin_inertia: w.spin_inertia,
                max_torque: w.max_torque.unwrap_or(f64::INFINITY),
                max_speed: w.max_speed.unwrap_or(f64::INFINITY),
            };
            located(
                source,
                &at,
                world.add_reaction_wheel(body, &w.name, wheel, w.speed.unwrap_or(0.0)),
            )?;
            if let Some(t) = w.torque {
                located(source, &at, world.set_wheel_torque(body, &w.name, t))?;
            }
            Ok(())
        };
        add(&mut world).map_err(|e| locator.locate(e, &format!("reaction_wheels[{i}]")))?;
    }
    for (i, r) in file.solar_radiation.iter().enumerate() {
        add_solar_radiation(&mut world, source, &format!("solar_radiation[{i}]"), r)
            .map_err(|e| locator.locate(e, &format!("solar_radiation[{i}]")))?;
    }

    // Events, with their entry and line, in time order (stable: file order at equal times).
    let mut scheduled = Vec::new();
    for (i, e) in file.events.iter().enumerate() {
        let line = locator.line(&format!("events[{i}]"));
        for (time, action) in event(&world, source, &format!("events[{i}]"), e, duration)
            .map_err(|e| locator.locate(e, &format!("events[{i}]")))?
        {
            scheduled.push((time, action, (i, line)));
        }
    }
    scheduled.sort_by_key(|(time, _, _)| *time);
    let (events, event_origins): (Vec<_>, Vec<_>) = scheduled
        .into_iter()
        .map(|(time, action, origin)| ((time, action), origin))
        .unzip();

    let (interval, probes) = match &file.recording {
        None => (None, Vec::new()),
        Some(r) => {
            let (interval, probes) = recording(&world, source, r, step, &|e, path| locator.locate(e, path))?;
            (Some(interval), probes)
        }
    };
    let frame_switches = super::environment::frame_switches(&world, &file.frame_switches, file_name)?;
    let mut triggers = Vec::new();
    let mut trigger_origins = Vec::new();
    for (i, t) in file.triggers.iter().enumerate() {
        let line = locator.line(&format!("triggers[{i}]"));
        for trigger in trigger(&world, source, &format!("triggers[{i}]"), t)
            .map_err(|e| locator.locate(e, &format!("triggers[{i}]")))?
        {
            triggers.push(trigger);
            trigger_origins.push((i, line));
        }
    }
    let mut simulation = Simulation::new(world, step, duration, events, interval, probes);
    simulation.frame_switches = frame_switches;
    simulation.surface_check = file.simulation.surface_check.unwrap_or(true);
    if let Some(name) = &file.simulation.on_invalid_event {
        simulation.on_invalid_event = located(
            source,
            "simulation.on_invalid_event",
            crate::sim::OnInvalidEvent::from_name(name),
        )
        .map_err(|e| setting("simulation.on_invalid_event", e))?;
    }
    simulation.event_timing = match &file.simulation.event_timing {
        Some(name) => located(
            source,
            "simulation.event_timing",
            crate::sim::EventTiming::from_name(name),
        )
        .map_err(|e| setting("simulation.event_timing", e))?,
        None => conventions.event_timing(),
    };
    simulation.triggers = triggers;
    simulation.origins = Origins {
        file: file_name.into(),
        events: event_origins,
        triggers: trigger_origins,
    };
    simulation.recording_file = file.recording.as_ref().and_then(|r| r.file.clone());
    Ok(simulation)
}

/// The interval and probes of a `[recording]` table for a run of step `step`; `locate`
/// places an error at the path of its entry (`recording.interval`, `recording.variables[k]`).
pub(super) fn recording(
    world: &World,
    source: Origin<'_>,
    r: &RecordingSpec,
    step: Duration,
    locate: &dyn Fn(Error, &str) -> Error,
) -> Result<(Duration, Vec<(String, Probe)>)> {
    let interval = located(
        source,
        "recording.interval",
        duration_from_seconds(r.interval, "recording.interval"),
    )
    .map_err(|e| locate(e, "recording.interval"))?;
    if interval.total_nanoseconds() % step.total_nanoseconds() != 0 {
        return Err(locate(
            invalid(
                source,
                "recording.interval",
                "must be a whole multiple of simulation.step",
            ),
            "recording.interval",
        ));
    }
    let mut probes = Vec::new();
    for (k, v) in r.variables.iter().enumerate() {
        let p = probe(world, source, v).map_err(|e| locate(e, &format!("recording.variables[{k}]")))?;
        probes.push((v.clone(), p));
    }
    Ok((interval, probes))
}

/// `frames[i]`.
fn add_frame(world: &mut World, source: Origin<'_>, i: usize, f: &FrameSpec) -> Result<()> {
    let at = format!("frames[{i}] '{}'", f.name);
    let parent = match &f.parent {
        Some(p) => Some(located(source, &at, world.frame_id(p))?),
        None => None,
    };
    let id = located(source, &at, world.add_frame(&f.name, parent, f.inertial))?;
    if parent.is_some() {
        let mut s = FrameState::identity();
        let what = || at.clone();
        if let Some(p) = f.position {
            located(source, &at, s.set_position(v3(p), what))?;
        }
        if let Some(v) = f.velocity {
            located(source, &at, s.set_velocity(v3(v), what))?;
        }
        if let Some(a) = &f.attitude {
            s.set_attitude(attitude(source, &at, a)?);
        }
        if let Some(w) = f.ang_vel {
            located(source, &at, s.set_ang_vel(v3(w), what))?;
        }
        located(source, &at, world.set_frame_state(id, s))?;
    } else if f.position.is_some() || f.velocity.is_some() || f.attitude.is_some() || f.ang_vel.is_some() {
        return Err(invalid(
            source,
            &at,
            "a root frame has no state relative to a parent; remove position/velocity/attitude/ang_vel",
        ));
    }
    Ok(())
}

/// `bodies[i]` without its points.
fn add_body(world: &mut World, source: Origin<'_>, i: usize, b: &BodySpec) -> Result<BodyId> {
    let at = format!("bodies[{i}] '{}'", b.name);
    let core = super::convert::core_properties(source, &at, &MassFields::of_body(b))?;
    let integrated = match b.integrated.as_deref() {
        None | Some("composite_body") => IntegratedFrame::CompositeBody,
        Some("structure") => IntegratedFrame::Structure,
        Some(other) => {
            return Err(invalid(
                source,
                &at,
                &format!("integrated must be \"composite_body\" or \"structure\", not \"{other}\""),
            ))
        }
    };
    let options = BodyOptions {
        integrated,
        translational_dynamics: b.translational_dynamics.unwrap_or(true),
        rotational_dynamics: b.rotational_dynamics.unwrap_or(true),
        compute_point_derivatives: b.compute_point_derivatives.unwrap_or(false),
    };
    let frame = located(source, &at, world.frame_id(&b.integration_frame))?;
    let id = located(source, &at, world.add_body(&b.name, core, frame, options))?;
    let torque = b.gravity_gradient_torque.unwrap_or(false);
    if !b.gravity.is_empty() || torque {
        let controls = b
            .gravity
            .iter()
            .map(super::environment::gravity_control)
            .collect();
        located(source, &at, world.set_gravity_controls(id, controls, torque))?;
    }
    Ok(id)
}

/// A point of the body `id` (`at`: `bodies[i] '...' points[k] '...'`).
fn add_point(world: &mut World, source: Origin<'_>, at: &str, id: BodyId, p: &PointSpec) -> Result<()> {
    let q = match &p.orientation {
        Some(a) => attitude(source, at, a)?,
        None => LeftQuaternion::identity(),
    };
    let point = located(
        source,
        at,
        MassPoint::from_quaternion(&p.name, v3(p.position), &q),
    )?;
    located(source, at, world.add_mass_point(id, point))?;
    if p.vehicle_point.unwrap_or(true) {
        located(source, at, world.register_vehicle_point(id, &p.name))?;
    }
    Ok(())
}

/// `loads[i]`.
pub(super) fn add_load(world: &mut World, source: Origin<'_>, entry: &str, l: &LoadSpec) -> Result<()> {
    let at = format!("{entry} '{}.{}'", l.body, l.name);
    let body = located(source, &at, world.body_id(&l.body))?;
    let category = located(source, &at, LoadCategory::from_name(&l.category))?;
    let load = match (l.force, l.torque, l.point) {
        (Some(f), None, None) => Load::Force(v3(f)),
        (None, Some(t), None) => Load::Torque(v3(t)),
        (Some(f), t, Some(p)) => Load::Wrench {
            force: v3(f),
            torque: v3(t.unwrap_or_default()),
            point: v3(p),
        },
        _ => {
            return Err(invalid(
                source,
                &at,
                "give force, or torque, or force and point (a wrench, with an optional torque)",
            ))
        }
    };
    let id = located(source, &at, world.add_load(body, &l.name, category, load))?;
    if l.active == Some(false) {
        located(source, &at, world.set_load_active(id, false))?;
    }
    Ok(())
}

/// A `[[drag]]` entry, added to its body.
pub(super) fn add_drag(world: &mut World, source: Origin<'_>, entry: &str, d: &DragSpec) -> Result<()> {
    use crate::forces::{Atmosphere, Drag, DragShape, ModelKind, Plate};
    let at = format!("{entry} '{}.{}'", d.body, d.name);
    let body = located(source, &at, world.body_id(&d.body))?;
    let category = match &d.category {
        Some(c) => located(source, &at, LoadCategory::from_name(c))?,
        None => LoadCategory::Environmental,
    };
    let atmosphere = match &d.atmosphere {
        Some(a) => located(source, &at, Atmosphere::from_name(a))?,
        None => Atmosphere::Exponential,
    };
    let shape = match (d.area, d.drag_coefficient, &d.plates) {
        (Some(area), Some(drag_coefficient), None) => DragShape::Cannonball {
            area,
            drag_coefficient,
        },
        (None, None, Some(plates)) => DragShape::Plates(
            plates
                .iter()
                .map(|p| Plate {
                    area: p.area,
                    normal: v3(p.normal),
                    drag_coefficient: p.drag_coefficient,
                    center_of_pressure: v3(p.center_of_pressure),
                })
                .collect(),
        ),
        _ => {
            return Err(invalid(
                source,
                &at,
                "give area and drag_coefficient (a cannonball), or plates",
            ))
        }
    };
    let model = ModelKind::Drag(Drag {
        planet: d.planet.clone().unwrap_or_else(|| "Earth".into()),
        atmosphere,
        shape,
    });
    located(source, &at, world.add_load_model(body, &d.name, category, model))?;
    if d.active == Some(false) {
        located(source, &at, world.set_load_model_active(body, &d.name, false))?;
    }
    Ok(())
}

/// A `[[solar_radiation]]` entry, added to its body.
pub(super) fn add_solar_radiation(
    world: &mut World,
    source: Origin<'_>,
    entry: &str,
    r: &SolarRadiationSpec,
) -> Result<()> {
    use crate::forces::{ModelKind, RadiationShape, ReflectingPlate, SolarRadiation};
    let at = format!("{entry} '{}.{}'", r.body, r.name);
    let body = located(source, &at, world.body_id(&r.body))?;
    let category = match &r.category {
        Some(c) => located(source, &at, LoadCategory::from_name(c))?,
        None => LoadCategory::Environmental,
    };
    let shape = match (r.area, r.coefficient, &r.plates) {
        (Some(area), Some(coefficient), None) => RadiationShape::Cannonball { area, coefficient },
        (None, None, Some(plates)) => RadiationShape::Plates(
            plates
                .iter()
                .map(|p| ReflectingPlate {
                    area: p.area,
                    normal: v3(p.normal),
                    specular: p.specular,
                    diffuse: p.diffuse,
                    center_of_pressure: v3(p.center_of_pressure),
                })
                .collect(),
        ),
        _ => {
            return Err(invalid(
                source,
                &at,
                "give area and coefficient (a cannonball), or plates",
            ))
        }
    };
    let occulters = match &r.occulters {
        Some(list) => list.clone(),
        None => ["Earth", "Moon"]
            .into_iter()
            .filter(|p| world.environment().is_some_and(|e| e.planet_index(p).is_ok()))
            .map(String::from)
            .collect(),
    };
    let model = ModelKind::SolarRadiation(SolarRadiation { occulters, shape });
    located(source, &at, world.add_load_model(body, &r.name, category, model))?;
    if r.active == Some(false) {
        located(source, &at, world.set_load_model_active(body, &r.name, false))?;
    }
    Ok(())
}

/// `events[i]`: its time and actions, checked against the World as built.
pub(super) fn event(
    world: &World,
    source: Origin<'_>,
    entry: &str,
    e: &EventSpec,
    duration: crate::time::Duration,
) -> Result<Vec<(crate::time::Duration, Event)>> {
    let Some(event_time) = e.time else {
        return Err(invalid(source, entry, "needs a time (s from the start)"));
    };
    let at = format!("{entry} at t = {event_time} s");
    let time = if event_time == 0.0 {
        crate::time::Duration::ZERO
    } else {
        located(source, &at, duration_from_seconds(event_time, "event time"))?
    };
    if time > duration {
        return Err(invalid(
            source,
            &at,
            &format!(
                "is after the end of the run ({} s): it would never happen",
                duration.to_seconds()
            ),
        ));
    }
    Ok(event_actions(world, source, &at, e)?
        .into_iter()
        .map(|action| (time, action))
        .collect())
}

/// `triggers[i]`: one trigger per action of its `then`, checked against the World as built.
pub(super) fn trigger(
    world: &World,
    source: Origin<'_>,
    entry: &str,
    t: &TriggerSpec,
) -> Result<Vec<crate::sim::Trigger>> {
    let name = t.name.clone().unwrap_or_else(|| entry.to_string());
    let at = format!("{entry} '{}'", crate::error::escape_controls(&name));
    located(source, &at, Error::check_name("trigger", &name))?;
    if t.then.time.is_some() {
        return Err(invalid(
            source,
            &at,
            "a trigger's action has no time: it happens when the condition holds",
        ));
    }
    let frame = located(source, &at, world.frame_id(&t.when.frame))?;
    let reference = located(source, &at, world.frame_id(&t.when.reference))?;
    if frame == reference {
        return Err(invalid(
            source,
            &at,
            &format!(
                "the condition measures the distance of frame '{}' to itself (always 0 m): give two different frames",
                t.when.frame
            ),
        ));
    }
    let (distance, sense) = match (t.when.below, t.when.above) {
        (Some(d), None) => (d, crate::sim::SwitchSense::Approach),
        (None, Some(d)) => (d, crate::sim::SwitchSense::Departure),
        _ => return Err(invalid(source, &at, "when needs exactly one of below, above")),
    };
    if !(distance.is_finite() && distance >= 0.0) {
        return Err(invalid(
            source,
            &at,
            &format!("the distance must be finite and ≥ 0 m (got {distance})"),
        ));
    }
    Ok(event_actions(world, source, &at, &t.then)?
        .into_iter()
        .map(|action| crate::sim::Trigger {
            name: name.clone(),
            condition: crate::sim::Condition::Distance {
                frame,
                reference,
                distance,
                sense,
            },
            action,
            fired_at: None,
        })
        .collect())
}

/// The actions of one event or trigger entry (a `set_load` with `active` gives two).
fn event_actions(world: &World, source: Origin<'_>, at: &str, e: &EventSpec) -> Result<Vec<Event>> {
    let mut out = Vec::new();
    let at = at.to_string();
    let forms = [
        e.set_load.is_some(),
        e.set_state.is_some(),
        e.attach.is_some(),
        e.reattach.is_some(),
        e.detach.is_some(),
        e.attach_to_frame.is_some(),
        e.detach_from_frame.is_some(),
        e.set_gravity.is_some(),
        e.switch_frame.is_some(),
        e.initialize.is_some(),
        e.set_mass.is_some(),
        e.set_wheel_torque.is_some(),
        e.set_model.is_some(),
    ];
    if forms.iter().filter(|f| **f).count() != 1 {
        return Err(invalid(
            source,
            &at,
            "give exactly one of set_load, set_state, attach, reattach, detach, attach_to_frame, detach_from_frame, set_gravity, switch_frame, initialize, set_mass, set_wheel_torque, set_model",
        ));
    }
    if let Some(w) = &e.set_wheel_torque {
        let body = located(source, &at, world.body_id(&w.body))?;
        let mut probe_world = world.clone();
        located(source, &at, probe_world.set_wheel_torque(body, &w.name, w.torque))?;
        out.push(Event::SetWheelTorque {
            body,
            wheel: w.name.clone(),
            torque: w.torque,
        });
        return Ok(out);
    }
    if let Some(m) = &e.set_model {
        let body = located(source, &at, world.body_id(&m.body))?;
        if !located(source, &at, world.load_models(body))?
            .iter()
            .any(|x| x.name == m.name)
        {
            return Err(invalid(
                source,
                &at,
                &format!("body '{}' has no load model '{}'", m.body, m.name),
            ));
        }
        out.push(Event::SetModelActive {
            body,
            model: m.name.clone(),
            active: m.active,
        });
        return Ok(out);
    }
    if let Some(spec) = &e.initialize {
        let init = super::convert::state_init(spec, source, &at)?;
        check_state_init(world, source, &at, &init)?;
        out.push(Event::Initialize(Box::new(init)));
        return Ok(out);
    }
    if let Some(spec) = &e.set_mass {
        let body = located(source, &at, world.body_id(&spec.body))?;
        let properties = super::convert::core_properties(source, &at, &MassFields::of_set_mass(spec))?;
        out.push(Event::SetMass {
            body,
            properties: Box::new(properties),
        });
        return Ok(out);
    }
    if let Some(g) = &e.set_gravity {
        let body = located(source, &at, world.body_id(&g.body))?;
        let control = super::environment::set_gravity_control(g);
        // Validate now (against a copy), so a bad event fails at load time.
        let mut probe_world = world.clone();
        located(
            source,
            &at,
            probe_world.set_gravity_control(body, control.clone()),
        )?;
        out.push(Event::SetGravity { body, control });
        return Ok(out);
    }
    if let Some(w) = &e.switch_frame {
        let body = located(source, &at, world.body_id(&w.body))?;
        let frame = located(source, &at, world.frame_id(&w.frame))?;
        // An integration frame is inertial and not a body frame (fixed properties of a frame).
        located(source, &at, world.check_integration_frame(&w.body, frame))?;
        out.push(Event::SwitchFrame { body, frame });
        return Ok(out);
    }
    if let Some(k) = &e.attach_to_frame {
        let body = located(source, &at, world.body_id(&k.body))?;
        let reference = located(source, &at, world.frame_id(&k.frame))?;
        let body_frame = body_frame(
            world,
            source,
            &at,
            body,
            k.body_frame.as_deref().unwrap_or("structure"),
        )?;
        // The body's own frames move with it: it cannot be held to one (or to a frame below one).
        let own = located(source, &at, world.body(body))?;
        if let Some(f) = own
            .frames()
            .iter()
            .find(|f| world.frames().is_ancestor_or_self(f.frame, reference))
        {
            return Err(invalid(
                source,
                &at,
                &format!(
                    "body '{}' cannot be held to frame '{}': it moves with the body (it is, or hangs under, the body's own frame '{}')",
                    k.body,
                    k.frame,
                    world.frame_name(f.frame)
                ),
            ));
        }
        let offset = if k.here {
            None
        } else {
            let q = match &k.orientation {
                Some(o) => attitude(source, &at, o)?,
                None => LeftQuaternion::identity(),
            };
            let position = v3(k.position.unwrap_or_default());
            Some(located(
                source,
                &at,
                Pose::from_quaternion(position, &q, || at.clone()),
            )?)
        };
        out.push(Event::AttachToFrame {
            body,
            reference,
            body_frame,
            offset,
        });
        return Ok(out);
    }
    if let Some(k) = &e.detach_from_frame {
        let body = located(source, &at, world.body_id(&k.body))?;
        out.push(Event::DetachFromFrame(body));
        return Ok(out);
    }
    let (attach, reattach) = match (&e.attach, &e.reattach) {
        (Some(a), None) => (Some(a), false),
        (None, Some(a)) => (Some(a), true),
        _ => (None, false),
    };
    if let Some(a) = attach {
        if e.set_load.is_some() || e.set_state.is_some() || e.detach.is_some() {
            return Err(invalid(
                source,
                &at,
                "give exactly one of set_load, set_state, attach, detach",
            ));
        }
        let child = located(source, &at, world.body_id(&a.child))?;
        let parent = located(source, &at, world.body_id(&a.parent))?;
        if child == parent {
            return Err(invalid(
                source,
                &at,
                &format!("body '{}' cannot be attached to itself", a.child),
            ));
        }
        let geometry = owned_geometry(source, &at, a)?;
        if let OwnedGeometry::Points {
            child_point,
            parent_point,
        } = &geometry
        {
            check_point(world, source, &at, child, child_point)?;
            check_point(world, source, &at, parent, parent_point)?;
        }
        out.push(if reattach {
            Event::Reattach {
                child,
                parent,
                geometry,
            }
        } else {
            Event::Attach {
                child,
                parent,
                geometry,
            }
        });
        return Ok(out);
    }
    if let Some(d) = &e.detach {
        if e.set_load.is_some() || e.set_state.is_some() {
            return Err(invalid(
                source,
                &at,
                "give exactly one of set_load, set_state, attach, detach",
            ));
        }
        let child = located(source, &at, world.body_id(&d.child))?;
        let parent = match &d.parent {
            Some(p) => Some(located(source, &at, world.body_id(p))?),
            None => None,
        };
        if parent == Some(child) {
            return Err(invalid(
                source,
                &at,
                &format!("body '{}' cannot be detached from itself", d.child),
            ));
        }
        out.push(Event::Detach { child, parent });
        return Ok(out);
    }
    match (&e.set_load, &e.set_state) {
        (Some(s), None) => {
            let body = located(source, &at, world.body_id(&s.body))?;
            let id = located(source, &at, world.load_id(body, &s.name))?;
            let current = located(source, &at, world.loads(body))?
                .iter()
                .nth(id.index)
                .map(|l| l.load);
            let new = match (current, s.force, s.torque) {
                (_, None, None) => None,
                (Some(Load::Force(_)), Some(f), None) => Some(Load::Force(v3(f))),
                (Some(Load::Torque(_)), None, Some(t)) => Some(Load::Torque(v3(t))),
                (Some(Load::Wrench { point, torque, .. }), Some(f), t) => Some(Load::Wrench {
                    force: v3(f),
                    torque: t.map(v3).unwrap_or(torque),
                    point,
                }),
                (Some(Load::Wrench { point, force, .. }), None, Some(t)) => Some(Load::Wrench {
                    force,
                    torque: v3(t),
                    point,
                }),
                _ => {
                    return Err(invalid(
                        source,
                        &at,
                        &format!("load '{}' is not of the kind given", s.name),
                    ))
                }
            };
            if let Some(load) = new {
                load.check_finite(|| at.clone())
                    .map_err(|e| invalid(source, &at, &e.to_string()))?;
                out.push(Event::SetLoad(id, load));
            }
            if let Some(active) = s.active {
                out.push(Event::SetLoadActive(id, active));
            }
        }
        (None, Some(s)) => {
            let (body, frame, items, state) = state_action(world, source, &at, s)?;
            out.push(Event::SetState {
                body,
                frame,
                items,
                state,
            });
        }
        _ => {
            return Err(invalid(
                source,
                &at,
                "give exactly one of set_load, set_state, attach, detach",
            ))
        }
    }
    Ok(out)
}

/// Resolves a recording variable (see [`RecordingSpec::variables`]).
fn probe(world: &World, source: Origin<'_>, variable: &str) -> Result<Probe> {
    let at = format!("recording.variables '{variable}'");
    let Some((subject, item)) = variable.rsplit_once('.') else {
        return Err(invalid(
            source,
            &at,
            "expected '<frame>.<item>' or '<frame>@<reference>.<item>'",
        ));
    };
    let (frame_name, reference_name) = match subject.split_once('@') {
        Some((f, r)) => (f, Some(r)),
        None => (subject, None),
    };
    let frame = located(source, &at, world.frame_id(frame_name))?;
    if let Some(which) = item.strip_prefix("lvlh_") {
        return lvlh_probe(world, source, &at, frame, reference_name, which);
    }
    // Without '@reference' the reference is the frame's parent at each sample (a body
    // frame's current integration frame, also after a switch).
    let follow = reference_name.is_none();
    let reference = match reference_name {
        Some(r) => located(source, &at, world.frame_id(r))?,
        None => match located(source, &at, world.frames().get(frame))?.parent() {
            Some(p) => p,
            None => frame,
        },
    };
    let owner = world.body_frame_owner(frame);
    let derivative = |item| -> Result<Probe> {
        if owner.is_none() {
            return Err(invalid(
                source,
                &at,
                "accelerations are those of body frames (a body's composite_body, core_body, structure or vehicle points)",
            ));
        }
        Ok(Probe::Derivative { frame, item })
    };
    // Mass properties and collected loads: of the body whose composite_body (its composite
    // properties, the loads collected on it) or core_body (its core properties) is named.
    let body_property = |make: &dyn Fn(crate::handles::BodyId, bool) -> Probe| -> Result<Probe> {
        let kind =
            owner.and_then(|(body, index)| world.body(body).ok().map(|b| (body, b.frames()[index].kind)));
        match kind {
            Some((body, crate::body::BodyFrameKind::CompositeBody)) => Ok(make(body, true)),
            Some((body, crate::body::BodyFrameKind::CoreBody)) => Ok(make(body, false)),
            _ => Err(invalid(
                source,
                &at,
                "mass properties and collected loads are read from '<body>.composite_body' (composite properties, the loads collected on the body) or '<body>.core_body' (core properties)",
            )),
        }
    };
    let loads = |item: u8| -> Result<Probe> {
        if frame_is_core(world, frame) {
            return Err(invalid(
                source,
                &at,
                "collected loads are read from '<body>.composite_body'",
            ));
        }
        body_property(&|body, _| Probe::Loads { body, item })
    };
    match item {
        "position" => Ok(Probe::State { frame, reference, follow, item: 0 }),
        "velocity" => Ok(Probe::State { frame, reference, follow, item: 1 }),
        "quaternion" => Ok(Probe::State { frame, reference, follow, item: 2 }),
        "ang_vel" => Ok(Probe::State { frame, reference, follow, item: 3 }),
        "orbital_elements" => {
            let (planet, _) = planet_frame(world, source, &at, reference)?;
            let mu = located(source, &at, planet_environment(world, source, &at)?.mu(&planet))?;
            Ok(Probe::Elements { frame, reference, mu })
        }
        "geodetic" | "ned_velocity" | "ned_quaternion" | "ned_ang_vel" => {
            let (planet, fixed) = planet_frame(world, source, &at, reference)?;
            if !fixed {
                return Err(invalid(source, &at, "geodetic and NED states are relative to a planet-fixed frame (e.g. '@Earth.pfix')"));
            }
            let environment = planet_environment(world, source, &at)?;
            let shape = located(source, &at, crate::actions::default_shape(environment, &planet))?;
            Ok(match item {
                "geodetic" => Probe::Geodetic { frame, fixed: reference, shape },
                "ned_velocity" => Probe::Ned { frame, fixed: reference, shape, item: 1 },
                "ned_quaternion" => Probe::Ned { frame, fixed: reference, shape, item: 2 },
                _ => Probe::Ned { frame, fixed: reference, shape, item: 3 },
            })
        }
        euler if euler.starts_with("euler_") => {
            let sequence: EulerSequence = located(source, &at, euler["euler_".len()..].parse())?;
            Ok(Probe::Euler {
                frame,
                reference,
                follow,
                sequence,
            })
        }
        "wheel_speeds" | "wheel_momenta" => {
            let (body, count) = match owner {
                Some((body, _)) if !frame_is_core(world, frame) && owner.is_some_and(|(b, i)| {
                    world.body(b).is_ok_and(|x| x.frames()[i].kind == crate::body::BodyFrameKind::CompositeBody)
                }) => (body, located(source, &at, world.wheels(body))?.len()),
                _ => return Err(invalid(source, &at, "wheel speeds and momenta are read from '<body>.composite_body'")),
            };
            if count == 0 {
                return Err(invalid(source, &at, "the body has no reaction wheels (declare them in [[reaction_wheels]])"));
            }
            Ok(Probe::Wheels {
                body,
                item: u8::from(item == "wheel_momenta"),
                count,
            })
        }
        "mass" => body_property(&|body, composite| Probe::Mass { body, composite, item: 0 }),
        "center_of_mass" => body_property(&|body, composite| Probe::Mass { body, composite, item: 1 }),
        "inertia" => body_property(&|body, composite| Probe::Mass { body, composite, item: 2 }),
        "effector_force" => loads(0),
        "environmental_force" => loads(1),
        "non_transmitted_force" => loads(2),
        "effector_torque" => loads(3),
        "environmental_torque" => loads(4),
        "non_transmitted_torque" => loads(5),
        "total_force" => loads(6),
        "total_torque" => loads(7),
        "acceleration" => derivative(0),
        "non_grav_acceleration" => derivative(1),
        "angular_acceleration" => derivative(2),
        other => Err(invalid(source, &at, &format!("unknown item '{other}' (position, velocity, quaternion, ang_vel, acceleration, non_grav_acceleration, angular_acceleration, mass, center_of_mass, inertia, effector_force, environmental_force, non_transmitted_force, effector_torque, environmental_torque, non_transmitted_torque, total_force, total_torque, euler_<sequence>, orbital_elements, geodetic, ned_velocity, ned_quaternion, ned_ang_vel, lvlh_position, lvlh_velocity, lvlh_quaternion, lvlh_ang_vel)"))),
    }
}

/// Whether `frame` is a body's core_body frame.
fn frame_is_core(world: &World, frame: FrameId) -> bool {
    world
        .body_frame_owner(frame)
        .and_then(|(body, index)| world.body(body).ok().map(|b| b.frames()[index].kind))
        .is_some_and(|kind| matches!(kind, crate::body::BodyFrameKind::CoreBody))
}

/// The environment, for probes that need planets.
fn planet_environment<'a>(
    world: &'a World,
    source: Origin<'_>,
    at: &str,
) -> Result<&'a crate::env::Environment> {
    world.environment().ok_or_else(|| {
        invalid(
            source,
            at,
            "this derived state needs an [environment] with the planet",
        )
    })
}

/// The planet whose inertial or planet-fixed frame `frame` is, and whether it is the fixed one.
fn planet_frame(world: &World, source: Origin<'_>, at: &str, frame: FrameId) -> Result<(String, bool)> {
    planet_environment(world, source, at)?
        .planet_of_frame(frame)
        .map(|(p, fixed)| (p.to_string(), fixed))
        .ok_or_else(|| {
            invalid(
                source,
                at,
                "the reference must be a planet's inertial or planet-fixed frame (e.g. '@Earth.inertial')",
            )
        })
}

/// `<frame>@<vehicle>.lvlh_<item>`: the state relative to the LVLH frame of a vehicle about
/// the planet whose inertial frame is that vehicle's integration frame.
fn lvlh_probe(
    world: &World,
    source: Origin<'_>,
    at: &str,
    frame: FrameId,
    vehicle: Option<&str>,
    which: &str,
) -> Result<Probe> {
    let Some(vehicle) = vehicle else {
        return Err(invalid(
            source,
            at,
            "an LVLH state names its vehicle: '<frame>@<vehicle>.lvlh_<item>'",
        ));
    };
    let body = located(source, at, world.body_id(vehicle))?;
    let b = located(source, at, world.body(body))?;
    let integration = b.integration_frame();
    let (_, fixed) = planet_frame(world, source, at, integration)?;
    if fixed {
        return Err(invalid(
            source,
            at,
            "the vehicle's integration frame must be a planet's inertial frame",
        ));
    }
    let (curvilinear, which) = match which.strip_prefix("curvilinear_") {
        Some(rest) => (true, rest),
        None => (false, which),
    };
    let item = match which {
        "position" => 0,
        "velocity" => 1,
        "quaternion" => 2,
        "ang_vel" => 3,
        other => {
            return Err(invalid(
                source,
                at,
                &format!(
                    "unknown LVLH item '{other}' (position, velocity, quaternion, ang_vel, each also as curvilinear_<item>)"
                ),
            ))
        }
    };
    Ok(Probe::Lvlh {
        frame,
        vehicle: b.composite_body(),
        planet: integration,
        item,
        curvilinear,
    })
}
