//! Detaching DynBodies (spec §3.3.1 last paragraph, §3.4.5, §4.2.2; DynBody_9.1).

use super::World;
use crate::body::CORE_BODY;
use crate::error::{Error, Result};
use crate::handles::BodyId;

impl World {
    /// Detaches `child` (with its subtree) from its parent body. No body's core state
    /// changes: the child's tree keeps every frame's state (its composite frame is still
    /// right) and becomes a root tree; the remaining tree's composite is rebuilt from its
    /// root's core body frame (spec §3.4.16, set_state_source). The child keeps the parent's
    /// integration frame (spec §4.2.2). Multi-step integrators restart.
    pub fn detach(&mut self, child: BodyId) -> Result<()> {
        let name = self.body_name_or_handle(child);
        self.transaction(
            || format!("detachment of '{name}'"),
            |world| world.detach_in_transaction(child),
        )
    }

    pub(super) fn detach_in_transaction(&mut self, child: BodyId) -> Result<()> {
        let b = self.body(child)?;
        let Some(parent) = b.parent else {
            return Err(Error::NotAttached {
                kind: "body",
                name: b.name.clone(),
            });
        };
        let root = self.root_body(parent)?;
        let had_state = self.integrated_items(root);
        // Mass first: the only step that can fail, and it has validated everything.
        self.mass.detach(self.bodies[child].mass)?;
        self.bodies[parent].children.retain(|&c| c != child);
        self.bodies[child].parent = None;
        self.rebuild_tree(root);
        self.rebuild_tree(child);
        self.integrators.remove(root);
        if had_state.is_empty() {
            return Ok(());
        }
        // The remaining tree: its root's core body is still right.
        let core = self.bodies[root].frames[CORE_BODY].frame;
        self.set_state_source(root, had_state, core)?;
        self.propagate_state_in_place(root)?;
        // The child's tree: its frames are right; make its core body the source as well.
        let child_core = self.bodies[child].frames[CORE_BODY].frame;
        let child_items = self.bodies[child].frames[CORE_BODY].items;
        if !child_items.is_empty() {
            self.set_state_source(child, child_items, child_core)?;
            self.propagate_state_in_place(child)?;
        }
        Ok(())
    }

    /// Detaches `body` from `other` specifically: when `other` is `body`'s parent, `body`
    /// detaches; when `other` is a further ancestor, the branch under `other` that carries
    /// `body` detaches (its body whose parent is `other`), as in JEOD's attach/detach runs
    /// ("veh1 detaches specifically from veh3" with veh1 → veh2 → veh3). An error unless
    /// Whether `other` is an ancestor of `body` (directly or through other bodies).
    pub fn is_attached_to(&self, body: BodyId, other: BodyId) -> Result<bool> {
        self.body(body)?;
        self.body(other)?;
        let mut cursor = body;
        while let Some(parent) = self.bodies[cursor].parent {
            if parent == other {
                return Ok(true);
            }
            cursor = parent;
        }
        Ok(false)
    }

    /// `other` is an ancestor of `body`.
    pub fn detach_from(&mut self, body: BodyId, other: BodyId) -> Result<()> {
        let b = self.body(body)?;
        let o = self.body(other)?;
        let mut cursor = body;
        while let Some(parent) = self.bodies[cursor].parent {
            if parent == other {
                return self.detach(cursor);
            }
            cursor = parent;
        }
        Err(Error::InvalidValue {
            what: format!("detachment of '{}' from '{}'", b.name, o.name),
            rule: format!(
                "'{}' is not attached to '{}' (directly or through other bodies)",
                b.name, o.name
            ),
        })
    }
}
