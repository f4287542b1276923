//! Kinematic attachment of a DynBody to any reference frame (spec §3.1.1.5, §3.4.5
//! `attach_to_frame`; requirement DynBody_9.2): the body is held rigidly to the frame, its
//! mass tree is unchanged, and no conservation law is applied. Detaching releases it with
//! the frame's motion at that instant.

use serde::{Deserialize, Serialize};

use super::StateItems;
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::{BodyId, FrameId};
use crate::math::Pose;
use crate::sim::World;

/// A kinematic attachment: `body_frame` (a body frame of the root body's tree) held at
/// `offset` (its pose in `reference`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KinematicLink {
    /// The frame the body is held to.
    pub reference: FrameId,
    /// The body frame that is held.
    pub body_frame: FrameId,
    /// Its pose in `reference`.
    pub offset: Pose,
}

impl World {
    /// Holds `body`'s tree rigidly to `reference`: its body frame `body_frame` sits at
    /// `offset` in `reference` (for "at its current pose", see
    /// [`Self::attach_to_frame_here`]). The state is set at once (velocity and rate become
    /// the frame's motion) and after every step; the tree is not integrated meanwhile.
    ///
    /// Rules: `body`'s tree is a root tree with full state; `body_frame` belongs to it;
    /// `reference` is not a frame of the same tree (nor below one of its frames).
    pub fn attach_to_frame(
        &mut self,
        body: BodyId,
        reference: FrameId,
        body_frame: FrameId,
        offset: Pose,
    ) -> Result<()> {
        let (_, _, root) = self.check_body_frame(body, body_frame)?;
        self.frames.get(reference)?;
        let name = self.bodies[root].name.clone();
        if self.bodies[root].kinematic.is_some() {
            return Err(Error::AlreadyAttached {
                kind: "body",
                child: name,
                parent: "a frame (kinematically)".into(),
                new_parent: self.frame_name(reference),
            });
        }
        // The reference must not move with this tree.
        for &b in &self.bodies[root].tree {
            for f in &self.bodies[b].frames {
                if self.frames.is_ancestor_or_self(f.frame, reference) {
                    return Err(Error::Cycle {
                        kind: "frame",
                        child: name.clone(),
                        new_parent: self.frame_name(reference),
                    });
                }
            }
        }
        let known = self.integrated_items(root);
        if known != StateItems::ALL {
            return Err(Error::IncompleteState {
                body: name,
                operation: "a kinematic attachment".into(),
                frame: self.frame_name(self.bodies[root].integrated_frame()),
                missing: StateItems::ALL.without(known).to_string(),
                initialized: known.to_string(),
            });
        }
        self.bodies[root].kinematic = Some(KinematicLink {
            reference,
            body_frame,
            offset,
        });
        self.integrators.remove(root);
        self.apply_kinematic(root)
    }

    /// [`Self::attach_to_frame`] at the body frame's current pose in `reference`.
    pub fn attach_to_frame_here(
        &mut self,
        body: BodyId,
        reference: FrameId,
        body_frame: FrameId,
    ) -> Result<()> {
        self.check_body_frame(body, body_frame)?;
        let here = self.frames.relative_state(body_frame, reference)?;
        let offset = Pose::from_quaternion(here.position, here.attitude(), || "current pose".into())?;
        self.attach_to_frame(body, reference, body_frame, offset)
    }

    /// Releases a kinematic attachment: the tree keeps the state the frame gave it (its
    /// motion at this instant) and is integrated again from the next step.
    pub fn detach_from_frame(&mut self, body: BodyId) -> Result<()> {
        let root = self.root_body(body)?;
        if self.bodies[root].kinematic.take().is_none() {
            return Err(Error::NotAttached {
                kind: "body (kinematically)",
                name: self.bodies[root].name.clone(),
            });
        }
        self.integrators.remove(root);
        Ok(())
    }

    /// The kinematic attachment of `body`'s tree, if any.
    pub fn kinematic_link(&self, body: BodyId) -> Result<Option<KinematicLink>> {
        Ok(self.bodies[self.root_body(body)?].kinematic)
    }

    /// Sets a kinematically attached tree's state from its reference frame and propagates it.
    pub(crate) fn apply_kinematic(&mut self, root: BodyId) -> Result<()> {
        let Some(link) = self.bodies[root].kinematic else {
            return Ok(());
        };
        let integration = self.bodies[root].integration_frame;
        let reference = self.frames.relative_state(link.reference, integration)?;
        let held: FrameState = reference.offset_by(&link.offset);
        self.set_state(root, StateItems::ALL, &held, link.body_frame)?;
        self.propagate_full_state(root)
    }
}
