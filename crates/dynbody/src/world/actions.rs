//! Applying body actions: the staged loop, the state compositions, and the errors of actions
//! that never become ready.

use super::action_readiness::Requirement;
use super::World;
use crate::actions::{
    ActionKind, ActionReport, BodyAction, ElementsVelocity, Reference, StateInit, StateValues,
};
use crate::body::StateItems;
use crate::derived::PlanetShape;
use crate::derived::{lvlh_frame_state, ned_frame_state};
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::FrameId;

impl World {
    /// Applies `actions` in JEOD's staged order (see the module doc of [`crate::actions`]).
    /// On any error nothing changes.
    pub fn apply_actions(&mut self, actions: &[BodyAction]) -> Result<ActionReport> {
        for (k, a) in actions.iter().enumerate() {
            Error::check_name("body action", &a.name)?;
            if actions[..k].iter().any(|b| b.name == a.name) {
                return Err(Error::DuplicateName {
                    kind: "body action",
                    name: a.name.clone(),
                });
            }
        }
        self.transaction(
            || "body actions".to_string(),
            |world| world.apply_actions_in_place(actions),
        )
    }

    fn apply_actions_in_place(&mut self, actions: &[BodyAction]) -> Result<ActionReport> {
        let mut report = ActionReport::default();
        let named = |a: &BodyAction, e: Error| Error::InAction {
            action: a.name.clone(),
            error: Box::new(e),
        };
        // 1. Mass properties.
        for a in actions {
            if let ActionKind::MassProperties { body, properties } = &a.kind {
                let id = self.body_id(body).map_err(|e| named(a, e))?;
                self.set_core_properties(id, *properties)
                    .map_err(|e| named(a, e))?;
                report.applied.push(a.name.clone());
            }
        }
        // 2. Attachments.
        for a in actions {
            if let ActionKind::Attach {
                child,
                parent,
                geometry,
            } = &a.kind
            {
                let c = self.body_id(child).map_err(|e| named(a, e))?;
                let p = self.body_id(parent).map_err(|e| named(a, e))?;
                self.attach_at_initialization(c, p, geometry.as_geometry())
                    .map_err(|e| named(a, e))?;
                report.applied.push(a.name.clone());
            }
        }
        // 3. State initializations, in passes until all applied or a pass applies none.
        let mut pending: Vec<(&str, &StateInit)> = actions
            .iter()
            .filter_map(|a| match &a.kind {
                ActionKind::State(s) => Some((a.name.as_str(), s)),
                _ => None,
            })
            .collect();
        while !pending.is_empty() {
            report.passes += 1;
            let mut still = Vec::new();
            let mut applied_any = false;
            for (name, init) in pending {
                let ready = self.ready(init).map_err(|e| Error::InAction {
                    action: name.to_string(),
                    error: Box::new(e),
                })?;
                if ready {
                    self.apply_state_init(init).map_err(|e| Error::InAction {
                        action: name.to_string(),
                        error: Box::new(e),
                    })?;
                    report.applied.push(name.to_string());
                    applied_any = true;
                } else {
                    still.push((name, init));
                }
            }
            pending = still;
            if !applied_any && !pending.is_empty() {
                return Err(self.stuck_actions_error(&pending)?);
            }
        }
        Ok(report)
    }

    /// The error for actions none of which is ready: a cycle among them if there is one,
    /// else each with what it waits for.
    fn stuck_actions_error(&self, pending: &[(&str, &StateInit)]) -> Result<Error> {
        // What each action still misses: (requirement, the items of it not known yet).
        let mut unmet: Vec<Vec<(Requirement, StateItems)>> = Vec::with_capacity(pending.len());
        for (_, init) in pending {
            let mut missing = Vec::new();
            for r in self.requirements(init)? {
                let lacking = r.items.without(self.initialized_items(r.frame)?);
                if !lacking.is_empty() {
                    missing.push((r, lacking));
                }
            }
            if missing.is_empty() {
                return Err(Error::InvalidValue {
                    what: "body actions".into(),
                    rule: "an action whose requirements hold was not applied (internal inconsistency)".into(),
                });
            }
            unmet.push(missing);
        }
        let mut roots = Vec::with_capacity(pending.len());
        for (_, init) in pending {
            roots.push(self.root_body(self.body_id(&init.body)?)?);
        }
        // Action j provides for action k when it sets, in a tree k waits for, an item k
        // still misses there (a rotation-only action does not provide a position).
        let providers = |k: usize| -> Vec<usize> {
            (0..pending.len())
                .filter(|&j| {
                    let provided = pending[j].1.values.items();
                    unmet[k]
                        .iter()
                        .any(|(r, lacking)| roots[j] == r.root && provided.without(*lacking) != provided)
                })
                .collect()
        };
        // Depth-first search for a cycle in the wait graph.
        let n = pending.len();
        let mut state = vec![0u8; n]; // 0 unvisited, 1 on the stack, 2 done
        let mut stack: Vec<usize> = Vec::new();
        fn visit(
            k: usize,
            state: &mut [u8],
            stack: &mut Vec<usize>,
            providers: &dyn Fn(usize) -> Vec<usize>,
        ) -> Option<Vec<usize>> {
            state[k] = 1;
            stack.push(k);
            for j in providers(k) {
                if state[j] == 1 {
                    let start = stack.iter().position(|&s| s == j).unwrap_or(0);
                    return Some(stack[start..].to_vec());
                }
                if state[j] == 0 {
                    if let Some(c) = visit(j, state, stack, providers) {
                        return Some(c);
                    }
                }
            }
            stack.pop();
            state[k] = 2;
            None
        }
        for k in 0..n {
            if state[k] == 0 {
                if let Some(cycle) = visit(k, &mut state, &mut stack, &providers) {
                    let mut names: Vec<String> =
                        cycle.iter().map(|&k| format!("'{}'", pending[k].0)).collect();
                    names.push(format!("'{}'", pending[cycle[0]].0));
                    return Ok(Error::ActionCycle {
                        cycle: names.join(" waits for "),
                    });
                }
            }
        }
        let mut waiting = Vec::with_capacity(n);
        for ((name, _), missing) in pending.iter().zip(&unmet) {
            let mut parts = Vec::with_capacity(missing.len());
            for (r, lacking) in missing {
                let known = self.initialized_items(r.frame)?;
                parts.push(format!(
                    "{lacking} of '{}' (known: {})",
                    self.frame_name(r.frame),
                    if known.is_empty() {
                        "nothing".to_string()
                    } else {
                        known.to_string()
                    }
                ));
            }
            waiting.push(format!(
                "'{name}' waits for {}, which no action sets",
                parts.join(" and ")
            ));
        }
        Ok(Error::ActionsNotReady {
            waiting: waiting.join("; "),
        })
    }

    /// The state of the reference of `init` relative to the integration frame of its body.
    fn reference_state(&self, init: &StateInit) -> Result<FrameState> {
        let body = self.body_id(&init.body)?;
        let integration = self.body(body)?.integration_frame();
        match &init.reference {
            Reference::Frame(name) => self.relative_state(self.frame_id(name)?, integration),
            Reference::Lvlh {
                vehicle,
                planet,
                point,
                ..
            } => {
                let inertial = self.planet_inertial_frame(planet)?;
                let s = self.relative_state(self.lvlh_origin(vehicle, point)?, inertial)?;
                let lvlh = lvlh_frame_state(&s.position, &s.velocity)?;
                Ok(FrameState::compose(
                    &self.relative_state(inertial, integration)?,
                    &lvlh,
                ))
            }
            Reference::Ned { planet, site, shape } => {
                let (fixed, shape) = self.planet_fixed_and_shape(planet, shape)?;
                let ned = ned_frame_state(&shape, site)?;
                Ok(FrameState::compose(
                    &self.relative_state(fixed, integration)?,
                    &ned,
                ))
            }
            Reference::VehicleNed {
                vehicle,
                planet,
                shape,
            } => {
                let (fixed, shape) = self.planet_fixed_and_shape(planet, shape)?;
                let v = self.body_id(vehicle)?;
                let r = self
                    .relative_state(self.body(v)?.composite_body(), fixed)?
                    .position;
                let ned = crate::derived::ned_of_point(&shape, &r)?;
                Ok(FrameState::compose(
                    &self.relative_state(fixed, integration)?,
                    &ned,
                ))
            }
        }
    }

    /// The origin of `vehicle`'s LVLH frame: the body frame `point` of its tree (short or
    /// full name), else its composite body frame.
    pub(crate) fn lvlh_origin(&self, vehicle: &str, point: &Option<String>) -> Result<FrameId> {
        let v = self.body_id(vehicle)?;
        match point {
            Some(name) => self.resolve_body_frame(v, name),
            None => Ok(self.body(v)?.composite_body()),
        }
    }

    /// The inertial frame of `planet` (LVLH references need an environment with it).
    fn planet_inertial_frame(&self, planet: &str) -> Result<FrameId> {
        let env = self.environment().ok_or_else(|| Error::InvalidValue {
            what: format!("LVLH reference about planet '{planet}'"),
            rule: "LVLH and NED references need an environment with the planet".into(),
        })?;
        env.frames_of(planet)
            .map(|(inertial, _)| inertial)
            .ok_or_else(|| Error::UnknownName {
                kind: "planet",
                name: planet.to_string(),
            })
    }

    /// The planet-fixed frame of `planet` and its shape (`shape`, else the planet's default).
    fn planet_fixed_and_shape(
        &self,
        planet: &str,
        shape: &Option<PlanetShape>,
    ) -> Result<(FrameId, PlanetShape)> {
        let env = self.environment().ok_or_else(|| Error::InvalidValue {
            what: format!("NED reference on planet '{planet}'"),
            rule: "LVLH and NED references need an environment with the planet".into(),
        })?;
        let (_, fixed) = env.frames_of(planet).ok_or_else(|| Error::UnknownName {
            kind: "planet",
            name: planet.to_string(),
        })?;
        let fixed = fixed.ok_or_else(|| Error::InvalidValue {
            what: format!("NED reference on planet '{planet}'"),
            rule: "the planet has no planet-fixed frame (its rotation is 'none')".into(),
        })?;
        let shape = match shape {
            Some(s) => *s,
            None => crate::actions::default_shape(env, planet)?,
        };
        Ok((fixed, shape))
    }

    /// The subject's state relative to the reference: its current state relative to the
    /// reference (`current`) with the given items laid over it (JEOD's
    /// `DynBodyInit::apply_user_inputs`), or the state of the orbital elements.
    fn subject_in_reference(&self, init: &StateInit, current: &FrameState) -> Result<FrameState> {
        let what = || format!("state initialization of body '{}'", init.body);
        // Curvilinear LVLH values are laid over the current state in curvilinear
        // coordinates, whose reference radius is the LVLH origin's distance from the
        // planet's centre.
        let curvilinear_radius = match &init.reference {
            Reference::Lvlh {
                vehicle,
                planet,
                curvilinear: true,
                point,
            } => {
                if !init.values.items().contains(StateItems::POSITION) {
                    return Err(Error::InvalidValue {
                        what: what(),
                        rule: "curvilinear LVLH coordinates need the position among the given items (the local frame turns with it)"
                            .into(),
                    });
                }
                let inertial = self.planet_inertial_frame(planet)?;
                Some(
                    self.relative_state(self.lvlh_origin(vehicle, point)?, inertial)?
                        .position
                        .norm(),
                )
            }
            _ => None,
        };
        let mut s = match curvilinear_radius {
            Some(radius) => crate::derived::curvilinear_from_rectilinear(radius, current)?,
            None => *current,
        };
        match &init.values {
            StateValues::Items(given) => {
                if given.items().is_empty() {
                    return Err(Error::InvalidValue {
                        what: what(),
                        rule: "it gives no state item (give any of position, velocity, attitude, ang_vel, or elements)".into(),
                    });
                }
                if let Some(p) = given.position {
                    s.set_position(p, what)?;
                }
                if let Some(v) = given.velocity {
                    s.set_velocity(v, what)?;
                }
                if let Some(q) = given.attitude {
                    s.set_attitude(q);
                }
                if let Some(w) = given.rate {
                    s.set_ang_vel(w, what)?;
                }
            }
            StateValues::Elements {
                set,
                planet_radius,
                velocity,
            } => {
                let Reference::Frame(name) = &init.reference else {
                    return Err(Error::InvalidValue {
                        what: what(),
                        rule: "orbital elements are relative to a planet's inertial or planet-fixed frame"
                            .into(),
                    });
                };
                let frame = self.frame_id(name)?;
                let env = self.environment().ok_or_else(|| Error::InvalidValue {
                    what: what(),
                    rule: "orbital elements need an environment with the planet".into(),
                })?;
                let (planet, planet_fixed) = env.planet_of_frame(frame).ok_or_else(|| Error::InvalidValue {
                    what: what(),
                    rule: format!("orbital elements are relative to a planet's inertial or planet-fixed frame, and '{name}' is neither"),
                })?;
                let radius = match planet_radius {
                    Some(r) => *r,
                    None => env.radius(planet)?,
                };
                let (r, v) = set.to_state(env.mu(planet)?, radius)?;
                // JEOD's meaning in a planet-fixed frame: (r, v) is the inertial state in
                // the fixed axes, so the state relative to the rotating frame is
                // (r, v − ω × r), ω the frame's rate relative to the planet's inertial
                // frame (fixed axes): composed with the frame it gives Tᵀ v.
                let v = if planet_fixed && *velocity == ElementsVelocity::Inertial {
                    // P.pfix is a child of P.inertial: its state is relative to it.
                    let omega = self.frames.get(frame)?.state().ang_vel;
                    v - omega.cross(&r)
                } else {
                    v
                };
                s.set_position(r, what)?;
                s.set_velocity(v, what)?;
            }
        }
        if let Some(radius) = curvilinear_radius {
            s = crate::derived::rectilinear_from_curvilinear(radius, &s)?;
        }
        Ok(s)
    }

    /// Applies one state initialization now (during a run: a state override relative to any
    /// reference), after checking that its reference has the state it needs; changes
    /// nothing on error.
    pub fn initialize_now(&mut self, init: &StateInit) -> Result<()> {
        for r in self.requirements(init)? {
            if !self.requirement_met(&r)? {
                let known = self.initialized_items(r.frame)?;
                return Err(Error::ActionsNotReady {
                    waiting: format!(
                        "the initialization of body '{}' waits for {} of '{}'",
                        init.body,
                        r.items.without(known),
                        self.frame_name(r.frame)
                    ),
                });
            }
        }
        let body = init.body.clone();
        self.transaction(
            || format!("state initialization of '{body}'"),
            |world| world.apply_state_init(init),
        )
    }

    /// Applies one state initialization (its requirement met) and propagates the tree.
    pub(crate) fn apply_state_init(&mut self, init: &StateInit) -> Result<()> {
        let body = self.body_id(&init.body)?;
        let subject = self.resolve_body_frame(body, &init.subject)?;
        let reference = self.reference_state(init)?;
        let integration = self.body(body)?.integration_frame();
        let current = FrameState::compose(&reference.inverse(), &self.relative_state(subject, integration)?);
        let relative = self.subject_in_reference(init, &current)?;
        let state = FrameState::compose(&reference, &relative);
        self.set_state(body, init.values.items(), &state, subject)?;
        self.propagate_state_in_place(body)?;
        Ok(())
    }
}
