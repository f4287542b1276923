//! The scenario's specs from a program. The Python bindings convert a dict or keyword
//! arguments into these same serde types (so a body action, an event, a trigger, a load or
//! a gravity control is spelled exactly as in a scenario file, with the same defaults and
//! units) and build them here. Errors keep their engine type ([`Origin::Call`]); a broken
//! rule of a spec is an [`crate::Error::InvalidValue`] naming it.

use super::build;
use super::convert::{core_properties, owned_geometry, MassFields};
use super::origin::Origin;
use super::schema::*;
use crate::actions::{ActionKind, BodyAction, StateInit};
use crate::env::GravityControl;
use crate::error::Result;
use crate::sim::{Event, FrameSwitchTrigger, Probe, Trigger};
use crate::time::Duration;
use crate::world::World;

/// The body actions of `World.apply_actions` (`what` names the list in errors: entry `k`
/// is `{what}[k]`). A name defaults to the initializer's name, else to `{what}[k]`.
pub fn body_actions(specs: &[BodyActionSpec], what: &str) -> Result<Vec<BodyAction>> {
    let mut out = Vec::with_capacity(specs.len());
    for (k, spec) in specs.iter().enumerate() {
        let entry = format!("{what}[{k}]");
        let initializer_name = spec.initialize.as_ref().and_then(|i| i.name.clone());
        let name = spec
            .name
            .clone()
            .or(initializer_name)
            .unwrap_or_else(|| entry.clone());
        let at = format!("{entry} '{}'", crate::error::escape_controls(&name));
        let kind = match (&spec.initialize, &spec.attach, &spec.set_mass) {
            (Some(init), None, None) => {
                ActionKind::State(super::convert::state_init(init, Origin::Call, &at)?)
            }
            (None, Some(a), None) => ActionKind::Attach {
                child: a.child.clone(),
                parent: a.parent.clone(),
                geometry: owned_geometry(Origin::Call, &at, a)?,
            },
            (None, None, Some(m)) => ActionKind::MassProperties {
                body: m.body.clone(),
                properties: core_properties(Origin::Call, &at, &MassFields::of_set_mass(m))?,
            },
            _ => return Err(Origin::Call.rule(&at, "give exactly one of initialize, attach, set_mass")),
        };
        out.push(BodyAction { name, kind });
    }
    Ok(out)
}

/// The state initialization of `World.initialize` (an `[[initializers]]` entry; `what`
/// names it in errors).
pub fn state_init(spec: &InitializerSpec, what: &str) -> Result<StateInit> {
    super::convert::state_init(spec, Origin::Call, what)
}

/// The engine form of a gravity control (a `gravity` entry of `[[bodies]]`).
pub fn gravity_control(spec: &GravityControlSpec) -> GravityControl {
    super::environment::gravity_control(spec)
}

/// Adds a load (a `[[loads]]` entry) to its body; `what` names it in errors.
pub fn add_load(world: &mut World, spec: &LoadSpec, what: &str) -> Result<()> {
    world.transaction(
        || what.to_string(),
        |world| build::add_load(world, Origin::Call, what, spec),
    )
}

/// Adds a drag model (a `[[drag]]` entry) to its body; `what` names it in errors.
pub fn add_drag(world: &mut World, spec: &DragSpec, what: &str) -> Result<()> {
    world.transaction(
        || what.to_string(),
        |world| build::add_drag(world, Origin::Call, what, spec),
    )
}

/// Adds a solar radiation pressure model (a `[[solar_radiation]]` entry) to its body;
/// `what` names it in errors.
pub fn add_solar_radiation(world: &mut World, spec: &SolarRadiationSpec, what: &str) -> Result<()> {
    world.transaction(
        || what.to_string(),
        |world| build::add_solar_radiation(world, Origin::Call, what, spec),
    )
}

/// The scheduled actions of an event (an `[[events]]` entry; a `set_load` with `active`
/// gives two), checked against `world` as it is now, for a run of `duration`; `what` names
/// it in errors. Give them to [`Simulation::add_events`].
pub fn event(
    world: &World,
    spec: &EventSpec,
    duration: Duration,
    what: &str,
) -> Result<Vec<(Duration, Event)>> {
    build::event(world, Origin::Call, what, spec, duration)
}

/// The triggers of a `[[triggers]]` entry (one per action), checked against `world` as it
/// is now; the default name is `what`. Give them to [`Simulation::add_triggers`].
pub fn triggers(world: &World, spec: &TriggerSpec, what: &str) -> Result<Vec<Trigger>> {
    build::trigger(world, Origin::Call, what, spec)
}

/// The frame-switch trigger of a `[[frame_switches]]` entry, checked against `world`.
pub fn frame_switch(world: &World, spec: &FrameSwitchSpec, what: &str) -> Result<FrameSwitchTrigger> {
    super::environment::frame_switch(world, Origin::Call, what, spec)
}

/// The recording interval and probes of a `[recording]` table, checked against `world` for
/// a run of step `step`. Give them to [`crate::sim::Simulation::set_recording`].
pub fn recording(
    world: &World,
    spec: &RecordingSpec,
    step: Duration,
) -> Result<(Duration, Vec<(String, Probe)>)> {
    build::recording(world, Origin::Call, spec, step, &|e, _| e)
}
