//! When a state initialization is ready: what state of which body its reference needs.

use super::World;
use crate::actions::{Reference, StateInit, StateValues};
use crate::body::StateItems;
use crate::error::{Error, Result};
use crate::handles::{BodyId, FrameId};

/// What a state initialization waits for: `items` of body frame `frame` of the tree of
/// `root` (another vehicle's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Requirement {
    pub(crate) root: BodyId,
    pub(crate) frame: FrameId,
    pub(crate) items: StateItems,
}

impl World {
    /// A body frame of `body` named in full or by its short name (`composite_body`,
    /// `structure`, `core_body`, a vehicle point).
    pub(crate) fn resolve_body_frame(&self, body: BodyId, name: &str) -> Result<FrameId> {
        let body_name = &self.body(body)?.name;
        let full = format!("{body_name}.{name}");
        let frame = self.frame_id(&full).or_else(|_| self.frame_id(name))?;
        match self.body_frame_owner(frame) {
            Some((owner, _)) if self.root_body(owner)? == self.root_body(body)? => Ok(frame),
            _ => Err(Error::FrameNotOfBody {
                frame: name.into(),
                body: body_name.clone(),
                reason: "it is neither a short frame name of the body (composite_body, structure, core_body, a vehicle point) nor a body frame of its tree".into(),
            }),
        }
    }

    /// What `init` waits for before it can apply: the state its reference needs (when the
    /// reference is, or is built on, a body frame) and what the subject itself must
    /// already know ([`crate::actions::GivenItems::subject_needs`]); empty: it is ready
    /// once its names resolve. A reference in the subject's own tree is an error (its
    /// state is what is being set), except the LVLH or NED frame of the body's own tree
    /// for the attitude and rate, which waits for the tree's translational state.
    pub(crate) fn requirements(&self, init: &StateInit) -> Result<Vec<Requirement>> {
        let body = self.body_id(&init.body)?;
        let own_root = self.root_body(body)?;
        let given = init.values.items();
        let mut requirements = Vec::with_capacity(2);
        if let StateValues::Items(items) = &init.values {
            let needs = items.subject_needs();
            if !needs.is_empty() {
                requirements.push(Requirement {
                    root: own_root,
                    frame: self.resolve_body_frame(body, &init.subject)?,
                    items: needs,
                });
            }
        }
        let (frame, items) = match &init.reference {
            Reference::Frame(name) => (self.frame_id(name)?, reference_needs(given)),
            Reference::Lvlh { vehicle, point, .. } => {
                (self.lvlh_origin(vehicle, point)?, StateItems::TRANSLATIONAL)
            }
            Reference::VehicleNed { vehicle, .. } => {
                let v = self.body_id(vehicle)?;
                (self.body(v)?.composite_body(), StateItems::POSITION)
            }
            Reference::Ned { .. } => return Ok(requirements),
        };
        let Some((owner, _)) = self.body_frame_owner(frame) else {
            return Ok(requirements);
        };
        let root = self.root_body(owner)?;
        // A body may fly relative to its own LVLH frame (JEOD's DynBodyInitLvlhRotState with
        // the subject as its own reference): the attitude and rate only, once its own
        // tree's translational state is known (the LVLH frame is built from it when the
        // initialization applies).
        let own_lvlh = matches!(
            init.reference,
            Reference::Lvlh { .. } | Reference::VehicleNed { .. }
        ) && StateItems::ROTATIONAL.contains(given);
        if root == own_root && !own_lvlh {
            return Err(Error::InvalidValue {
                what: format!("state initialization of body '{}'", init.body),
                rule: format!(
                    "its reference '{}' is a frame of the body's own tree, whose state is what is being set \
                     (only the attitude and rate may be set relative to the body's own LVLH or NED frame)",
                    self.frame_name(frame)
                ),
            });
        }
        requirements.push(Requirement { root, frame, items });
        Ok(requirements)
    }

    /// Whether every requirement of `init` holds now.
    pub(crate) fn ready(&self, init: &StateInit) -> Result<bool> {
        for r in self.requirements(init)? {
            if !self.requirement_met(&r)? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// Whether a requirement holds now.
    pub(crate) fn requirement_met(&self, requirement: &Requirement) -> Result<bool> {
        let known = self.initialized_items(requirement.frame)?;
        Ok(known.with(requirement.items) == known)
    }
}

/// The items of a body-frame reference R that the composition with R reads for the
/// `given` items (`r = r_R + T_IRᵀ r_SR`, `v = v_R + T_IRᵀ (v_SR + ω_R × r_SR)`,
/// `T_IS = T_RS T_IR`, `ω_S = ω_SR + T_RS ω_R`): position → R's position and attitude;
/// velocity → all of R's four (r_SR comes from R's position); attitude → R's attitude;
/// rate → R's attitude and rate.
fn reference_needs(given: StateItems) -> StateItems {
    let mut needs = StateItems::NONE;
    if given.contains(StateItems::POSITION) {
        needs = needs.with(StateItems::POSITION).with(StateItems::ATTITUDE);
    }
    if given.contains(StateItems::VELOCITY) {
        needs = needs.with(StateItems::ALL);
    }
    if given.contains(StateItems::ATTITUDE) {
        needs = needs.with(StateItems::ATTITUDE);
    }
    if given.contains(StateItems::RATE) {
        needs = needs.with(StateItems::ROTATIONAL);
    }
    needs
}
