//! The World: registry of frames, mass bodies and DynBodies.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};
use slotmap::{SecondaryMap, SlotMap};

use crate::body::DynBody;
use crate::error::{Error, Result};
use crate::frame::{FrameState, FrameTree};
use crate::handles::{BodyId, FrameId};
use crate::mass::MassTree;

/// Owns every frame, mass body and DynBody of a simulation (DESIGN.md §2). Operations
/// validate first and change nothing when they fail. `Clone` (Monte Carlo forks) and
/// serializable (checkpoints).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct World {
    pub(crate) frames: FrameTree,
    pub(crate) mass: MassTree,
    pub(crate) bodies: SlotMap<BodyId, DynBody>,
    pub(crate) body_names: HashMap<String, BodyId>,
    /// For every body frame: its body and its index in the body's frame list.
    pub(crate) body_frame_owner: SecondaryMap<FrameId, (BodyId, usize)>,
}

pub(crate) const BODY: &str = "body";

impl World {
    /// An empty world.
    pub fn new() -> Self {
        Self::default()
    }

    /// The frame tree (read-only: body frames are changed only through body operations).
    pub fn frames(&self) -> &FrameTree {
        &self.frames
    }

    /// The mass tree (read-only: DynBody masses change only through body operations).
    pub fn mass(&self) -> &MassTree {
        &self.mass
    }

    /// Adds a frame that is not a body frame (planet frames, reference points, sites).
    pub fn add_frame(&mut self, name: &str, parent: Option<FrameId>, inertial: bool) -> Result<FrameId> {
        self.frames.add_frame(name, parent, inertial)
    }

    /// Sets the state of a frame that is not a body frame, relative to its parent.
    pub fn set_frame_state(&mut self, frame: FrameId, state: FrameState) -> Result<()> {
        if let Some(&(body, _)) = self.body_frame_owner.get(frame) {
            return Err(Error::InvalidValue {
                what: format!("frame '{}'", self.frames.name(frame)?),
                rule: format!(
                    "it is a body frame of '{}'; set its state through the body's setters",
                    self.bodies[body].name
                ),
            });
        }
        self.frames.set_state(frame, state)
    }

    /// The handle of the frame named `name`.
    pub fn frame_id(&self, name: &str) -> Result<FrameId> {
        self.frames.id(name)
    }

    /// The handle of the body named `name`.
    pub fn body_id(&self, name: &str) -> Result<BodyId> {
        self.body_names
            .get(name)
            .copied()
            .ok_or_else(|| Error::UnknownName {
                kind: BODY,
                name: name.into(),
            })
    }

    /// The body behind a handle.
    pub fn body(&self, id: BodyId) -> Result<&DynBody> {
        self.bodies.get(id).ok_or_else(|| Error::StaleHandle {
            kind: BODY,
            handle: format!("{id:?}"),
        })
    }

    /// All bodies.
    pub fn bodies(&self) -> impl Iterator<Item = (BodyId, &DynBody)> {
        self.bodies.iter()
    }

    /// The root of the body tree `id` belongs to.
    pub fn root_body(&self, id: BodyId) -> Result<BodyId> {
        let mut cursor = id;
        let mut body = self.body(id)?;
        while let Some(p) = body.parent {
            cursor = p;
            body = &self.bodies[p];
        }
        Ok(cursor)
    }

    /// The state of `subject` relative to `reference` (JEOD relative state; see
    /// [`FrameTree::relative_state`]).
    pub fn relative_state(&self, subject: FrameId, reference: FrameId) -> Result<FrameState> {
        self.frames.relative_state(subject, reference)
    }

    /// The body and index of a body frame, or `None` for other frames.
    pub fn body_frame_owner(&self, frame: FrameId) -> Option<(BodyId, usize)> {
        self.body_frame_owner.get(frame).copied()
    }
}
