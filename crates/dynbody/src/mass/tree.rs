//! The arena of mass bodies.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};
use slotmap::SlotMap;

use super::{MassPoint, MassProperties};
use crate::error::{Error, Result};
use crate::handles::{BodyId, MassId};
use crate::math::Pose;

pub(super) const KIND: &str = "mass body";

/// One mass body: a node of a mass tree (JEOD `MassBody`).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MassNode {
    pub(super) name: String,
    pub(super) core: MassProperties,
    pub(super) composite: MassProperties,
    /// Pose of this node's structural frame in its parent's structural frame (JEOD's
    /// `structure_point`); the identity for a root.
    pub(super) structure_pose: Pose,
    pub(super) points: Vec<MassPoint>,
    pub(super) parent: Option<MassId>,
    pub(super) children: Vec<MassId>,
    pub(super) owner: Option<BodyId>,
}

impl MassNode {
    /// The node's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Core properties: this body alone.
    pub fn core(&self) -> &MassProperties {
        &self.core
    }
    /// Composite properties: this body and all its descendants (CoM in this body's
    /// structural frame, inertia about the composite CoM in this body's body axes; the
    /// composite body axes are the core body axes, as in JEOD).
    pub fn composite(&self) -> &MassProperties {
        &self.composite
    }
    /// Pose of the structural frame in the parent's structural frame (identity for a root).
    pub fn structure_pose(&self) -> &Pose {
        &self.structure_pose
    }
    /// The mass points, in the order they were added.
    pub fn points(&self) -> &[MassPoint] {
        &self.points
    }
    /// The point named `name`.
    pub fn point(&self, name: &str) -> Result<&MassPoint> {
        self.points
            .iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| Error::UnknownPoint {
                kind: KIND,
                body: self.name.clone(),
                point: name.into(),
            })
    }
    /// The parent, `None` for a root.
    pub fn parent(&self) -> Option<MassId> {
        self.parent
    }
    /// The children, in the order they were attached.
    pub fn children(&self) -> &[MassId] {
        &self.children
    }
    /// The DynBody that owns this mass, `None` for a pure mass body.
    pub fn owner(&self) -> Option<BodyId> {
        self.owner
    }
}

/// An arena of mass bodies forming trees, with unique names. Every mutating method
/// validates first and changes nothing when it returns `Err`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct MassTree {
    pub(super) nodes: SlotMap<MassId, MassNode>,
    by_name: HashMap<String, MassId>,
}

impl MassTree {
    /// An empty arena.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of mass bodies.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// All nodes with their handles.
    pub fn iter(&self) -> impl Iterator<Item = (MassId, &MassNode)> {
        self.nodes.iter()
    }

    /// Adds a pure mass body (no owner) as a new root.
    pub fn add_body(&mut self, name: &str, core: MassProperties) -> Result<MassId> {
        self.insert(name, core, None)
    }

    /// Adds the mass of a DynBody (`owner`) as a new root. Called by the DynBody layer; the
    /// ownership rule it enables is tested in this module's tests.
    #[allow(dead_code)]
    pub(crate) fn add_owned_body(
        &mut self,
        name: &str,
        core: MassProperties,
        owner: BodyId,
    ) -> Result<MassId> {
        self.insert(name, core, Some(owner))
    }

    fn insert(&mut self, name: &str, core: MassProperties, owner: Option<BodyId>) -> Result<MassId> {
        Error::check_name(KIND, name)?;
        if self.by_name.contains_key(name) {
            return Err(Error::DuplicateName {
                kind: KIND,
                name: name.into(),
            });
        }
        let id = self.nodes.insert(MassNode {
            name: name.into(),
            core,
            composite: core,
            structure_pose: Pose::identity(),
            points: Vec::new(),
            parent: None,
            children: Vec::new(),
            owner,
        });
        self.by_name.insert(name.into(), id);
        Ok(id)
    }

    /// Removes a mass body that is attached to nothing (no parent, no children).
    pub fn remove_body(&mut self, id: MassId) -> Result<()> {
        let node = self.get(id)?;
        if let Some(&first) = node.children.first() {
            return Err(Error::HasChildren {
                kind: KIND,
                name: node.name.clone(),
                count: node.children.len(),
                first_child: self.nodes[first].name.clone(),
            });
        }
        if let Some(parent) = node.parent {
            return Err(Error::StillAttached {
                kind: KIND,
                name: node.name.clone(),
                parent: self.nodes[parent].name.clone(),
            });
        }
        let name = node.name.clone();
        self.by_name.remove(&name);
        self.nodes.remove(id);
        Ok(())
    }

    /// Adds a mass point; point names are unique within a body.
    pub fn add_point(&mut self, id: MassId, point: MassPoint) -> Result<()> {
        let node = self.get(id)?;
        if node.points.iter().any(|p| p.name() == point.name()) {
            return Err(Error::DuplicateName {
                kind: "mass point",
                name: format!("{}.{}", node.name, point.name()),
            });
        }
        self.nodes[id].points.push(point);
        Ok(())
    }

    /// The handle of the mass body named `name`.
    pub fn id(&self, name: &str) -> Result<MassId> {
        self.by_name.get(name).copied().ok_or_else(|| Error::UnknownName {
            kind: KIND,
            name: name.into(),
        })
    }

    /// The node behind a handle.
    pub fn get(&self, id: MassId) -> Result<&MassNode> {
        self.nodes.get(id).ok_or_else(|| Error::StaleHandle {
            kind: KIND,
            handle: format!("{id:?}"),
        })
    }

    /// Replaces a body's core properties (a run-time mass change such as a fuel burn) and
    /// updates the composites of it and its ancestors.
    pub fn set_core_properties(&mut self, id: MassId, core: MassProperties) -> Result<()> {
        self.get(id)?;
        let old = std::mem::replace(&mut self.nodes[id].core, core);
        self.update_composites_from(id);
        if let Err(error) = self.check_composites_from(id) {
            self.nodes[id].core = old;
            self.update_composites_from(id);
            return Err(error);
        }
        Ok(())
    }

    /// The root of the tree that `id` belongs to.
    pub fn root_of(&self, id: MassId) -> Result<MassId> {
        let mut cursor = id;
        let mut node = self.get(id)?;
        while let Some(p) = node.parent {
            cursor = p;
            node = &self.nodes[p];
        }
        Ok(cursor)
    }

    /// True when `ancestor` is `id` or one of its ancestors.
    pub fn is_ancestor_or_self(&self, ancestor: MassId, id: MassId) -> bool {
        let mut cursor = Some(id);
        while let Some(c) = cursor {
            if c == ancestor {
                return true;
            }
            cursor = self.nodes.get(c).and_then(|n| n.parent);
        }
        false
    }

    /// Pose of `id`'s structural frame in `ancestor`'s structural frame (composing the
    /// structure poses along the path). Error if `ancestor` is not on `id`'s path to its root.
    pub fn structure_pose_in(&self, id: MassId, ancestor: MassId) -> Result<Pose> {
        let mut pose = Pose::identity();
        let mut cursor = id;
        let mut node = self.get(id)?;
        self.get(ancestor)?;
        while cursor != ancestor {
            let Some(parent) = node.parent else {
                return Err(Error::InvalidValue {
                    what: format!(
                        "structure pose of mass body '{}' in '{}'",
                        self.nodes[id].name, self.nodes[ancestor].name
                    ),
                    rule: format!(
                        "'{}' is not an ancestor of '{}'",
                        self.nodes[ancestor].name, self.nodes[id].name
                    ),
                });
            };
            pose = node.structure_pose.then(&pose);
            cursor = parent;
            node = &self.nodes[parent];
        }
        Ok(pose)
    }
}
