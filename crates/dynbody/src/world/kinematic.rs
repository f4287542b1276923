//! Kinematic attachment of a DynBody to any reference frame (spec §3.1.1.5, §3.4.5
//! `attach_to_frame`; requirement DynBody_9.2): the body is held rigidly to the frame, its
//! mass tree is unchanged, and no conservation law is applied. Detaching releases it with
//! the frame's motion at that instant.

use super::World;
use crate::body::KinematicLink;
use crate::body::StateItems;
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::{BodyId, FrameId};
use crate::math::Pose;

impl World {
    /// Holds `body`'s tree rigidly to `reference`: its body frame `body_frame` sits at
    /// `offset` in `reference` (for "at its current pose", see
    /// [`Self::attach_to_frame_here`]). The state is set at once (velocity and rate become
    /// the frame's motion) and after every step; the tree is not integrated meanwhile.
    ///
    /// Rules: `body`'s tree is a root tree with full state; `body_frame` belongs to it;
    /// `reference` is not a frame of the same tree (nor below one of its frames); the held
    /// states are finite (an offset of 1e308 m overflows). On any error nothing changes: the
    /// hold is not kept (it runs as a [`World::transaction`]).
    pub fn attach_to_frame(
        &mut self,
        body: BodyId,
        reference: FrameId,
        body_frame: FrameId,
        offset: Pose,
    ) -> Result<()> {
        let what = || {
            format!(
                "kinematic attachment of body '{}'",
                self.body_name_or_handle(body)
            )
        };
        let what = what();
        self.transaction(
            || what.clone(),
            |world| world.attach_to_frame_in_transaction(body, reference, body_frame, offset),
        )
    }

    /// [`Self::attach_to_frame`] without the transaction.
    fn attach_to_frame_in_transaction(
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
        self.kinematic_generation += 1;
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
        self.kinematic_generation += 1;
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
        let known = self.propagate_state_in_place(root)?;
        if known != StateItems::ALL {
            return Err(Error::IncompleteState {
                body: self.bodies[root].name.clone(),
                operation: "a kinematic hold".into(),
                frame: self.frame_name(link.body_frame),
                missing: StateItems::ALL.without(known).to_string(),
                initialized: known.to_string(),
            });
        }
        Ok(())
    }

    /// The step's last stage: every held tree follows its frame, in the order of
    /// [`Self::order_kinematic_holds`] (a tree held to a frame of another held tree after
    /// that tree), so one pass suffices.
    pub(crate) fn apply_kinematic_holds(&mut self) -> Result<()> {
        for k in 0..self.kinematic_order.len() {
            let root = self.kinematic_order[k];
            self.apply_kinematic(root)?;
        }
        Ok(())
    }

    /// Orders the kinematically held trees so that a tree held to a frame of another held
    /// tree (or to a frame below one) comes after it; recomputed only when the frame tree's
    /// shape or the set of holds changed since the last order. Then checks that each hold
    /// can be applied (its reference is connected to its integration frame), so that the
    /// step's last stage does not fail. A cycle of holds (A held to B's frame, B to A's) is
    /// a `Cycle` error.
    pub(crate) fn order_kinematic_holds(&mut self) -> Result<()> {
        let key = (self.frames.topology_generation(), self.kinematic_generation);
        if self.kinematic_order_key != Some(key) {
            let held: Vec<(BodyId, Option<BodyId>)> = self
                .bodies
                .iter()
                .filter_map(|(id, b)| b.kinematic.map(|link| (id, link.reference)))
                .map(|(id, reference)| (id, self.held_tree_owning(reference, id)))
                .collect();
            let mut order: Vec<BodyId> = Vec::with_capacity(held.len());
            while order.len() < held.len() {
                let before = order.len();
                for &(root, after) in &held {
                    if !order.contains(&root) && after.is_none_or(|a| order.contains(&a)) {
                        order.push(root);
                    }
                }
                if order.len() == before {
                    let (root, after) = held
                        .iter()
                        .find(|(r, _)| !order.contains(r))
                        .copied()
                        .unwrap_or((held[0].0, None));
                    return Err(Error::Cycle {
                        kind: "kinematic hold",
                        child: self.bodies[root].name.clone(),
                        new_parent: after.map_or_else(String::new, |a| self.bodies[a].name.clone()),
                    });
                }
            }
            self.kinematic_order = order;
            self.kinematic_order_key = Some(key);
        }
        for k in 0..self.kinematic_order.len() {
            let root = self.kinematic_order[k];
            if let Some(link) = self.bodies[root].kinematic {
                self.frames
                    .relative_state(link.reference, self.bodies[root].integration_frame)?;
            }
        }
        Ok(())
    }

    /// The held tree (other than `except`) one of whose body frames is `frame` or an
    /// ancestor of it, if any.
    fn held_tree_owning(&self, frame: FrameId, except: BodyId) -> Option<BodyId> {
        let mut cursor = Some(frame);
        while let Some(f) = cursor {
            if let Some(&(body, _)) = self.body_frame_owner.get(f) {
                let root = self.root_body(body).ok()?;
                if root != except && self.bodies[root].kinematic.is_some() {
                    return Some(root);
                }
            }
            cursor = self.frames.get(f).ok()?.parent();
        }
        None
    }
}
