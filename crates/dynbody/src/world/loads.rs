//! Loads of the World's bodies: adding, changing and querying them (between steps, from
//! Rust, Python or scenario events), and their collection over a body tree (spec §3.3.3
//! eqs. 3.7–3.12, §3.4.8).

use super::World;
use crate::error::{Error, Result};
use crate::handles::BodyId;
use crate::loads::{BodyLoads, CollectedLoads, Load, LoadCategory, LoadId, NamedLoad};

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
    /// The load models of the tree (evaluated at the current state and planets) are
    /// included, each in its category, as if it were a set load of its body.
    pub fn collected_loads(&mut self, body: BodyId) -> Result<CollectedLoads> {
        let root = self.root_body(body)?;
        let models = self.model_loads_now(root)?;
        self.collect_loads_with(root, &models);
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

impl World {
    /// Collects the loads of `root`'s tree, leaves first, storing each body's
    /// [`CollectedLoads`]; returns the root's. Allocation-free (the tree's pre-order list is
    /// walked backwards, so children come before parents).
    pub(crate) fn collect_loads(&mut self, root: BodyId) -> CollectedLoads {
        self.collect_loads_with(root, &[])
    }

    /// [`Self::collect_loads`] with extra loads `(body, category, load)` counted as active
    /// loads of their bodies (the load models' values at one state).
    pub(crate) fn collect_loads_with(
        &mut self,
        root: BodyId,
        extra: &[(BodyId, LoadCategory, Load)],
    ) -> CollectedLoads {
        for k in (0..self.bodies[root].tree.len()).rev() {
            let body = self.bodies[root].tree[k];
            let collected = self.collect_own_and_children(body, extra);
            self.bodies[body].collected = collected;
        }
        self.bodies[root].collected
    }

    /// One body's sums: its own active loads about its composite CoM, plus the transmitted
    /// categories of its (already collected) children, eqs. 3.7 and 3.10.
    fn collect_own_and_children(
        &self,
        body: BodyId,
        extra: &[(BodyId, LoadCategory, Load)],
    ) -> CollectedLoads {
        let b = &self.bodies[body];
        let Ok(node) = self.mass.get(b.mass) else {
            return CollectedLoads::default();
        };
        let com = *node.composite().position();
        let mut sums = CollectedLoads::default();
        let own = b
            .loads
            .loads
            .iter()
            .filter(|l| l.active)
            .map(|l| (l.category, l.load));
        let models = extra
            .iter()
            .filter(|(b, _, _)| *b == body)
            .map(|(_, c, l)| (*c, *l));
        for (category, load) in own.chain(models) {
            let c = category.index();
            match load {
                Load::Force(f) => sums.force[c] += f,
                Load::Torque(t) => sums.torque[c] += t,
                Load::Wrench { force, torque, point } => {
                    // Moving the wrench to the CoM adds the moment of its force (§3.1.1.9).
                    sums.force[c] += force;
                    sums.torque[c] += torque + (point - com).cross(&force);
                }
            }
        }
        for &child in &b.children {
            let cb = &self.bodies[child];
            let Ok(child_node) = self.mass.get(cb.mass) else {
                continue;
            };
            let pose = child_node.structure_pose();
            // r_{P_S: P_cm → C_cm}: the child's composite CoM relative to ours, our axes.
            let arm = pose.point_to_parent(child_node.composite().position()) - com;
            for category in [LoadCategory::Effector, LoadCategory::Environmental] {
                let c = category.index();
                let f = pose.matrix().tr_mul(&cb.collected.force[c]);
                sums.force[c] += f;
                sums.torque[c] += pose.matrix().tr_mul(&cb.collected.torque[c]) + arm.cross(&f);
            }
        }
        sums
    }
}
