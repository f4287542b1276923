//! Adding, changing and querying loads (between steps, from Rust, Python or scenario events).

use serde::{Deserialize, Serialize};

use super::{BodyLoads, CollectedLoads, Load, LoadCategory, NamedLoad};
use crate::error::{Error, Result};
use crate::handles::BodyId;
use crate::sim::World;

/// Handle of one load: its body and its index among the body's loads (loads are never
/// removed, only deactivated, so the index is stable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct LoadId {
    /// The owning body.
    pub body: BodyId,
    /// Index in the body's load list.
    pub index: usize,
}

impl World {
    /// Adds a named load (active) to `body`, in its structural frame.
    pub fn add_load(
        &mut self,
        body: BodyId,
        name: &str,
        category: LoadCategory,
        load: Load,
    ) -> Result<LoadId> {
        let b = self.body(body)?;
        Error::check_name("load", name)?;
        if b.loads.index(name).is_some() {
            return Err(Error::DuplicateName {
                kind: "load",
                name: format!("{}.{name}", b.name),
            });
        }
        load.check_finite(|| format!("load '{}.{name}'", b.name))?;
        let index = b.loads.loads.len();
        self.bodies[body].loads.loads.push(NamedLoad {
            name: name.into(),
            category,
            active: true,
            load,
        });
        Ok(LoadId { body, index })
    }

    /// The handle of `body`'s load named `name`.
    pub fn load_id(&self, body: BodyId, name: &str) -> Result<LoadId> {
        let b = self.body(body)?;
        b.loads
            .index(name)
            .map(|index| LoadId { body, index })
            .ok_or_else(|| Error::UnknownName {
                kind: "load",
                name: format!("{}.{name}", b.name),
            })
    }

    /// Replaces a load's value; it must be of the same kind (a force stays a force).
    pub fn set_load(&mut self, id: LoadId, load: Load) -> Result<()> {
        let existing = self.named_load(id)?;
        let label = || format!("load '{}.{}'", self.bodies[id.body].name, existing.name);
        if existing.load.kind() != load.kind() {
            return Err(Error::InvalidValue {
                what: label(),
                rule: format!(
                    "it is a {}; it cannot be set to a {}",
                    existing.load.kind(),
                    load.kind()
                ),
            });
        }
        load.check_finite(label)?;
        self.bodies[id.body].loads.loads[id.index].load = load;
        Ok(())
    }

    /// Switches a load on or off (an inactive load is not summed).
    pub fn set_load_active(&mut self, id: LoadId, active: bool) -> Result<()> {
        self.named_load(id)?;
        self.bodies[id.body].loads.loads[id.index].active = active;
        Ok(())
    }

    /// The loads of a body.
    pub fn loads(&self, body: BodyId) -> Result<&BodyLoads> {
        Ok(&self.body(body)?.loads)
    }

    /// Collects the loads of `body`'s whole tree now and returns `body`'s sums (per
    /// category, structural frame, torques about its composite CoM, children's transmitted
    /// loads included).
    pub fn collected_loads(&mut self, body: BodyId) -> Result<CollectedLoads> {
        let root = self.root_body(body)?;
        self.collect_loads(root);
        Ok(self.bodies[body].collected)
    }

    fn named_load(&self, id: LoadId) -> Result<&NamedLoad> {
        let b = self.body(id.body)?;
        b.loads.loads.get(id.index).ok_or_else(|| Error::StaleHandle {
            kind: "load",
            handle: format!("{id:?}"),
        })
    }
}
