//! Initialization-time attachment of DynBodies (spec §3.4.5: "Neither the parent nor child
//! state has been initialized ... Only the MassBody properties are updated in this case").
//! Attachment of bodies in flight, conserving momentum, is `attach.rs`.

use super::World;
use super::BODY;
use crate::body::{AttachGeometry, StateItems};
use crate::error::{Error, Result};
use crate::handles::BodyId;

impl World {
    /// Attaches `child` (a root body) under `parent` before either tree has any state: the
    /// mass trees join (composites update), the child's frames move under the parent's
    /// integration frame, and from then on the root's integrated frame carries the state of
    /// the whole rigid tree.
    ///
    /// Rules, checked before anything changes: both bodies exist and differ; the child is
    /// a root; neither tree has any initialized state item (attaching bodies in flight
    /// conserves momentum and is a separate operation); the mass-tree rules (no cycle);
    /// mated points exist.
    pub fn attach_at_initialization(
        &mut self,
        child: BodyId,
        parent: BodyId,
        geometry: AttachGeometry,
    ) -> Result<()> {
        let c = self.body(child)?;
        let p = self.body(parent)?;
        if let Some(current) = c.parent {
            return Err(Error::AlreadyAttached {
                kind: BODY,
                child: c.name.clone(),
                parent: self.bodies[current].name.clone(),
                new_parent: p.name.clone(),
            });
        }
        let (child_mass, parent_mass) = (c.mass, p.mass);
        self.mass.validate_attach(child_mass, parent_mass)?;
        for tree_member in [child, parent] {
            let root = self.root_body(tree_member)?;
            for &b in &self.bodies[root].tree {
                for f in &self.bodies[b].frames {
                    if f.items != StateItems::NONE {
                        return Err(Error::InvalidValue {
                            what: format!("initialization-time attachment of '{}' to '{}'", self.bodies[child].name, self.bodies[parent].name),
                            rule: format!(
                                "{} already has initialized state ({}); bodies with states attach with momentum conservation instead",
                                self.frame_label(f.frame),
                                f.items
                            ),
                        });
                    }
                }
            }
        }
        let pose = match geometry {
            AttachGeometry::Pose(pose) => pose,
            AttachGeometry::Points {
                child_point,
                parent_point,
            } => self
                .mass
                .mated_points_pose(child_mass, child_point, parent_mass, parent_point)?,
        };
        // All checks passed.
        self.link_bodies(child, parent, pose)
    }

    /// Recomputes the pre-order member list of a root's tree. The trees' membership decides
    /// which held tree a reference frame belongs to, so the order of the kinematic holds is
    /// recomputed at the next step.
    pub(crate) fn rebuild_tree(&mut self, root: BodyId) {
        self.kinematic_generation += 1;
        let mut order = Vec::with_capacity(self.bodies[root].tree.len() + 1);
        let mut stack = vec![root];
        while let Some(b) = stack.pop() {
            order.push(b);
            stack.extend(self.bodies[b].children.iter().rev());
        }
        self.bodies[root].tree = order;
        self.bodies[root].frame_offsets = None;
    }
}
