//! Attaching and detaching mass bodies (JEOD `MassBody::attach_to`, `detach`; spec §3.4.5).

use super::point::mated_pose;
use super::tree::{MassTree, KIND};
use crate::error::{Error, Result};
use crate::handles::MassId;
use crate::math::Pose;

impl MassTree {
    /// Attaches `child` (a root) to `parent` with the child's structural frame at `pose` in
    /// the parent's structural frame; the composites of the parent and its ancestors update.
    ///
    /// Rules, checked before anything changes: both handles live; the child is not the parent
    /// nor one of its ancestors (no cycle); the child has no parent yet; a DynBody-owned child
    /// does not go under a pure mass body.
    pub fn attach(&mut self, child: MassId, parent: MassId, pose: Pose) -> Result<()> {
        self.validate_attach(child, parent)?;
        self.link(child, parent, pose)
    }

    /// Attaches `child` to `parent` by mated points: the child's point `child_point` is placed
    /// on the parent's point `parent_point`, its point frame turned 180° about the point z
    /// axis (see [`super::mated_point_turn`]). Same rules as [`Self::attach`], and both points
    /// must exist.
    pub fn attach_by_points(
        &mut self,
        child: MassId,
        child_point: &str,
        parent: MassId,
        parent_point: &str,
    ) -> Result<()> {
        self.validate_attach(child, parent)?;
        let pose = self.mated_points_pose(child, child_point, parent, parent_point)?;
        self.link(child, parent, pose)
    }

    /// The structure pose that mating `child_point` to `parent_point` would give the child.
    pub fn mated_points_pose(
        &self,
        child: MassId,
        child_point: &str,
        parent: MassId,
        parent_point: &str,
    ) -> Result<Pose> {
        let cp = self.get(child)?.point(child_point)?;
        let pp = self.get(parent)?.point(parent_point)?;
        let pose = mated_pose(pp, cp);
        Error::check_finite(
            || {
                format!(
                    "pose of mass body '{}' mated at point '{child_point}' to point '{parent_point}'",
                    self.nodes[child].name
                )
            },
            pose.position().as_slice(),
        )?;
        Ok(pose)
    }

    /// Detaches `child` (with its subtree) from its parent; it becomes a root and the old
    /// parent's composites (and its ancestors') update. The child's own composite is unchanged.
    pub fn detach(&mut self, child: MassId) -> Result<()> {
        let node = self.get(child)?;
        let Some(parent) = node.parent else {
            return Err(Error::NotAttached {
                kind: KIND,
                name: node.name.clone(),
            });
        };
        let index = self.nodes[parent]
            .children
            .iter()
            .position(|&c| c == child)
            .unwrap_or(0);
        self.nodes[parent].children.retain(|&c| c != child);
        let node = &mut self.nodes[child];
        node.parent = None;
        let pose = std::mem::take(&mut node.structure_pose); // the identity
        self.update_composites_from(parent);
        if let Err(error) = self.check_composites_from(parent) {
            // Undo, with the child back at its place among the siblings (their order decides
            // the composite's round-off).
            self.nodes[parent].children.insert(index, child);
            let node = &mut self.nodes[child];
            node.parent = Some(parent);
            node.structure_pose = pose;
            self.update_composites_from(parent);
            return Err(error);
        }
        Ok(())
    }

    /// The attach rules (see [`Self::attach`]).
    pub fn validate_attach(&self, child: MassId, parent: MassId) -> Result<()> {
        let c = self.get(child)?;
        let p = self.get(parent)?;
        if self.is_ancestor_or_self(child, parent) {
            return Err(Error::Cycle {
                kind: KIND,
                child: c.name.clone(),
                new_parent: p.name.clone(),
            });
        }
        if let Some(current) = c.parent {
            return Err(Error::AlreadyAttached {
                kind: KIND,
                child: c.name.clone(),
                parent: self.nodes[current].name.clone(),
                new_parent: p.name.clone(),
            });
        }
        if c.owner.is_some() && p.owner.is_none() {
            return Err(Error::DynBodyUnderMassBody {
                child: c.name.clone(),
                parent: p.name.clone(),
            });
        }
        Ok(())
    }

    /// Links `child` under `parent` at `pose` and updates the composites; when one of them
    /// overflows (`NonFinite`), the link is undone and the old composites come back exactly.
    fn link(&mut self, child: MassId, parent: MassId, pose: Pose) -> Result<()> {
        let node = &mut self.nodes[child];
        node.parent = Some(parent);
        node.structure_pose = pose;
        self.nodes[parent].children.push(child);
        self.update_composites_from(parent);
        if let Err(error) = self.check_composites_from(parent) {
            self.nodes[parent].children.pop();
            let node = &mut self.nodes[child];
            node.parent = None;
            node.structure_pose = Pose::identity();
            self.update_composites_from(parent);
            return Err(error);
        }
        Ok(())
    }
}
