//! The integration frame and its switch (spec §3.1.1.4, §3.4.4; DynBody_3).

use super::World;
use crate::body::StateItems;
use crate::error::{Error, Result};
use crate::frame::Reparent;
use crate::handles::{BodyId, FrameId};

impl World {
    /// Switches the integration frame of `body`'s whole tree to `new_frame` (inertial),
    /// keeping every frame's state with respect to the outside world: the integrated frame's
    /// state relative to `new_frame` is computed through the two frames' common ancestor
    /// (position, velocity with the transport terms, attitude, rate) and propagated to every
    /// body frame. Pending set items are propagated first. A tree with no state only moves
    /// its frames; a partial state cannot be carried over and is an error.
    pub fn switch_integration_frame(&mut self, body: BodyId, new_frame: FrameId) -> Result<()> {
        let name = self.body_name_or_handle(body);
        self.transaction(
            || format!("switch of the integration frame of '{name}'"),
            |world| world.switch_integration_frame_in_transaction(body, new_frame),
        )
    }

    fn switch_integration_frame_in_transaction(&mut self, body: BodyId, new_frame: FrameId) -> Result<()> {
        let root = self.root_body(body)?;
        let name = self.bodies[root].name.clone();
        self.check_integration_frame(&name, new_frame)?;
        if self.bodies[root].integration_frame == new_frame {
            return Ok(());
        }
        let has_sources = self.bodies[root].sources.iter().any(Option::is_some);
        let known = if has_sources {
            self.peek_propagation(root)?
        } else {
            StateItems::NONE
        };
        if !known.is_empty() && known != StateItems::ALL {
            let integrated = self.bodies[root].frames[self.integrated_index(root)].frame;
            return Err(Error::IncompleteState {
                body: name,
                operation: "an integration-frame switch".into(),
                frame: self.frame_name(integrated),
                missing: StateItems::ALL.without(known).to_string(),
                initialized: known.to_string(),
            });
        }
        // Reachability: the new frame must share a root with the old one (else no relative state).
        self.frames
            .common_ancestor(self.bodies[root].integration_frame, new_frame)?;
        if known == StateItems::ALL {
            self.propagate_state_in_place(root)?;
            let integrated = self.bodies[root].frames[self.integrated_index(root)].frame;
            let new_state = self.frames.relative_state(integrated, new_frame)?;
            self.set_integration_frame_without_preserving_state(root, new_frame)?;
            if let Some(target) = self.frames.state_mut(integrated) {
                *target = new_state;
            }
            self.propagate_items_from_integrated(root, StateItems::ALL);
        } else {
            self.set_integration_frame_without_preserving_state(root, new_frame)?;
        }
        Ok(())
    }

    /// Moves every body frame of `root`'s tree under `new_frame` keeping their numbers (so
    /// the bodies jump in the world) and records the new integration frame: spec §3.4.4's
    /// internal `set_integ_frame`, not for users.
    pub(crate) fn set_integration_frame_without_preserving_state(
        &mut self,
        root: BodyId,
        new_frame: FrameId,
    ) -> Result<()> {
        for k in 0..self.bodies[root].tree.len() {
            let body = self.bodies[root].tree[k];
            for index in 0..self.bodies[body].frames.len() {
                let frame = self.bodies[body].frames[index].frame;
                self.frames
                    .reparent(frame, Some(new_frame), Reparent::KeepRelativeState)?;
            }
            self.bodies[body].integration_frame = new_frame;
        }
        Ok(())
    }

    /// The items a propagation would leave known at the integrated frame, without doing it.
    fn peek_propagation(&self, root: BodyId) -> Result<StateItems> {
        let mut known = self.bodies[root].frames[self.integrated_index(root)].items;
        for item in crate::body::StateItem::PROPAGATION_ORDER {
            if self.bodies[root].sources[item.index()].is_some() && known.contains(item.prerequisites()) {
                known = known.with(item.as_set());
            }
        }
        Ok(known)
    }
}
