//! State propagation through a rigid body tree (spec §3.3.6, eqs. 3.20–3.27; §3.4.16 and
//! Table 3.1; DynBody_5.2, _7.2).
//!
//! Every body frame F of a tree rooted at body R has a fixed pose `P_F` in R's structural
//! frame: the body's structure pose in R's structure (the mass tree) composed with the
//! frame's own pose in its body's structure (identity, core CoM and body axes, composite CoM
//! and body axes, or a mass point). With `I` the root's integrated frame, the pose of F in I
//! is `P_I⁻¹ ∘ P_F`, and F's state follows from I's by a rigid offset
//! ([`FrameState::offset_by`], eqs. 3.20–3.23; going the other way, from a source frame to
//! I, is the same with the inverted pose, eqs. 3.24–3.27).

use super::World;
use crate::body::{
    BodyFrameKind, FrameOffset, IntegratedFrame, StateItem, StateItems, COMPOSITE_BODY, STRUCTURE,
};
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::BodyId;
use crate::math::{LeftQuaternion, Pose};

impl World {
    /// Propagates the set state items of `body`'s tree from their source frames to the
    /// root's integrated frame and from there to every body frame of the tree, item by item
    /// in the order of spec Table 3.1. An item whose prerequisites are not yet known stays
    /// where it was set (and uninitialized elsewhere). Returns the items now known at the
    /// integrated frame, which becomes the source of all of them.
    ///
    /// Nothing changes when it fails, or when a propagated state would overflow (a vehicle
    /// point 1e300 m out on a spinning body): `NonFinite` naming the frame.
    pub fn propagate_state(&mut self, body: BodyId) -> Result<StateItems> {
        let name = self.body_name_or_handle(body);
        self.transaction(
            || format!("state propagation of '{name}'"),
            |world| world.propagate_state_in_place(body),
        )
    }

    /// [`Self::propagate_state`] without its transaction, for callers that run in one.
    pub(crate) fn propagate_state_in_place(&mut self, body: BodyId) -> Result<StateItems> {
        let root = self.root_body(body)?;
        let integrated = self.integrated_index(root);
        let integrated_frame = self.bodies[root].frames[integrated].frame;
        let pose_integrated = self.pose_in_root_structure(root, root, integrated);
        let mut known = self.bodies[root].frames[integrated].items;
        for item in StateItem::PROPAGATION_ORDER {
            let Some(source) = self.bodies[root].sources[item.index()] else {
                continue;
            };
            if !known.contains(item.prerequisites()) {
                continue;
            }
            if source != integrated_frame {
                let Some(&(owner, index)) = self.body_frame_owner.get(source) else {
                    continue;
                };
                let pose_source = self.pose_in_root_structure(root, owner, index);
                let integrated_in_source = pose_source.inverse().then(&pose_integrated);
                let source_state = *self.frames.get(source)?.state();
                let computed = source_state.offset_by(&integrated_in_source);
                if let Some(target) = self.frames.state_mut(integrated_frame) {
                    target.copy_items(&computed, item.as_set());
                }
            }
            known = known.with(item.as_set());
            let f = &mut self.bodies[root].frames[integrated];
            f.items = f.items.with(item.as_set());
            self.propagate_items_from_integrated(root, item.as_set());
            self.bodies[root].sources[item.index()] = Some(integrated_frame);
        }
        Ok(known)
    }

    /// [`Self::propagate_state`], then an error unless all four items are known: for
    /// callers that need a complete state (not a partial one that looks like one).
    pub fn propagate_full_state(&mut self, body: BodyId) -> Result<()> {
        let known = self.propagate_state(body)?;
        if known != StateItems::ALL {
            let root = self.root_body(body)?;
            let integrated = self.bodies[root].frames[self.integrated_index(root)].frame;
            return Err(Error::IncompleteState {
                body: self.bodies[root].name.clone(),
                operation: "a full state propagation".into(),
                frame: self.frame_name(integrated),
                missing: StateItems::ALL.without(known).to_string(),
                initialized: known.to_string(),
            });
        }
        Ok(())
    }

    /// Writes `items` of every body frame of `root`'s tree from the integrated frame's state
    /// (no allocation once the frame offsets are cached, no name look-up: the step loop's
    /// propagation).
    pub(crate) fn propagate_items_from_integrated(&mut self, root: BodyId, items: StateItems) {
        let integrated = self.integrated_index(root);
        let integrated_frame = self.bodies[root].frames[integrated].frame;
        let Ok(state_integrated) = self.frames.get(integrated_frame).map(|f| *f.state()) else {
            return;
        };
        if self.bodies[root].frame_offsets.is_none() {
            let offsets = self.frame_offsets(root);
            self.bodies[root].frame_offsets = Some(offsets);
        }
        let Some(offsets) = self.bodies[root].frame_offsets.take() else {
            return;
        };
        for o in &offsets {
            let computed = state_integrated.offset_by_known(&o.pose, &o.quaternion);
            if let Some(target) = self.frames.state_mut(o.frame) {
                target.copy_items(&computed, items);
            }
            let f = &mut self.bodies[o.body].frames[o.index];
            f.items = f.items.with(items);
        }
        self.bodies[root].frame_offsets = Some(offsets);
    }

    /// Every body frame of `root`'s tree but the integrated one, with its pose in the
    /// integrated frame: `P_I⁻¹ ∘ P_F`.
    pub(crate) fn frame_offsets(&self, root: BodyId) -> Vec<FrameOffset> {
        let integrated = self.integrated_index(root);
        let pose_integrated_inverse = self.pose_in_root_structure(root, root, integrated).inverse();
        let mut out = Vec::new();
        for &body in &self.bodies[root].tree {
            for index in 0..self.bodies[body].frames.len() {
                if body == root && index == integrated {
                    continue;
                }
                let offset = pose_integrated_inverse.then(&self.pose_in_root_structure(root, body, index));
                let quaternion = LeftQuaternion::from_matrix_unchecked(offset.matrix());
                let frame = self.bodies[body].frames[index].frame;
                out.push(FrameOffset {
                    frame,
                    body,
                    index,
                    pose: offset,
                    quaternion,
                });
            }
        }
        out
    }

    /// Pose of frame `index` of `body` in the structural frame of `root` (`body` must be in
    /// `root`'s tree: callers take both from the tree).
    pub(crate) fn pose_in_root_structure(&self, root: BodyId, body: BodyId, index: usize) -> Pose {
        let b = &self.bodies[body];
        let structure_in_root = if body == root {
            Pose::identity()
        } else {
            self.mass
                .structure_pose_in(b.mass, self.bodies[root].mass)
                .unwrap_or_default()
        };
        let Ok(node) = self.mass.get(b.mass) else {
            return structure_in_root;
        };
        let local = match b.frames[index].kind {
            BodyFrameKind::Structure => return structure_in_root,
            BodyFrameKind::CoreBody => {
                Pose::from_trusted(*node.core().position(), *node.core().t_struct_body())
            }
            BodyFrameKind::CompositeBody => {
                Pose::from_trusted(*node.composite().position(), *node.composite().t_struct_body())
            }
            BodyFrameKind::Point(i) => match node.points().get(i) {
                Some(p) => *p.pose(),
                None => Pose::identity(),
            },
            BodyFrameKind::MassBodyPoint { mass, point } => {
                // The mass body hangs on the body's mass: its structure's pose in the
                // root's structure, then the point's pose in it.
                let Ok(payload) = self.mass.get(mass) else {
                    return structure_in_root;
                };
                let payload_in_root = self
                    .mass
                    .structure_pose_in(mass, self.bodies[root].mass)
                    .unwrap_or_default();
                return match payload.points().get(point) {
                    Some(p) => payload_in_root.then(p.pose()),
                    None => payload_in_root,
                };
            }
        };
        structure_in_root.then(&local)
    }

    /// Index in the root's frame list of its integrated frame.
    pub(crate) fn integrated_index(&self, root: BodyId) -> usize {
        match self.bodies[root].options.integrated {
            IntegratedFrame::CompositeBody => COMPOSITE_BODY,
            IntegratedFrame::Structure => STRUCTURE,
        }
    }

    /// The state of a body frame relative to the integration frame, with its initialized
    /// items (for queries).
    pub fn body_frame_state(&self, body: BodyId, index: usize) -> Result<(FrameState, StateItems)> {
        let b = self.body(body)?;
        let f = b.frames.get(index).ok_or_else(|| Error::InvalidValue {
            what: format!("frame index {index} of body '{}'", b.name),
            rule: format!("the body has {} frames", b.frames.len()),
        })?;
        Ok((*self.frames.get(f.frame)?.state(), f.items))
    }
}
