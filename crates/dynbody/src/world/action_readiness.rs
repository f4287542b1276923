//! When a state initialization is ready: what state of which body its reference needs.

use super::World;
use crate::actions::{Reference, StateInit};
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

    /// What `init` needs before it can apply (`None`: nothing, it is ready once its names
    /// resolve). A reference in the subject's own tree is an error (its state is what is
    /// being set), except the LVLH frame of the body's own tree for the attitude and rate,
    /// which waits for the tree's translational state.
    pub(crate) fn requirement(&self, init: &StateInit) -> Result<Option<Requirement>> {
        let body = self.body_id(&init.body)?;
        let own_root = self.root_body(body)?;
        let (frame, items) = match &init.reference {
            Reference::Frame(name) => (self.frame_id(name)?, StateItems::ALL),
            Reference::Lvlh { vehicle, point, .. } => (
                self.lvlh_origin(vehicle, point)?,
                StateItems::POSITION.with(StateItems::VELOCITY),
            ),
            Reference::VehicleNed { vehicle, .. } => {
                let v = self.body_id(vehicle)?;
                (self.body(v)?.composite_body(), StateItems::POSITION)
            }
            Reference::Ned { .. } => return Ok(None),
        };
        let Some((owner, _)) = self.body_frame_owner(frame) else {
            return Ok(None);
        };
        let root = self.root_body(owner)?;
        // A body may fly relative to its own LVLH frame (JEOD's DynBodyInitLvlhRotState with
        // the subject as its own reference): the attitude and rate only, once its own
        // tree's translational state is known (the LVLH frame is built from it when the
        // initialization applies).
        let own_lvlh = matches!(
            init.reference,
            Reference::Lvlh { .. } | Reference::VehicleNed { .. }
        ) && StateItems::ATTITUDE
            .with(StateItems::RATE)
            .with(init.values.items())
            == StateItems::ATTITUDE.with(StateItems::RATE);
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
        Ok(Some(Requirement { root, frame, items }))
    }

    /// Whether a requirement holds now.
    pub(crate) fn requirement_met(&self, requirement: &Requirement) -> Result<bool> {
        let known = self.initialized_items(requirement.frame)?;
        Ok(known.with(requirement.items) == known)
    }
}
