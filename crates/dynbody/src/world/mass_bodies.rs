//! Pure mass bodies on DynBodies after initialization (spec §3.4.5: "a simple MassBody is
//! attached to a DynBody after initialization. The MassBody magically appears alongside the
//! DynBody ... with no change to the parent body's core and structural states. State is
//! propagated from the parent body's structural frame"; `add_mass_body`,
//! `remove_mass_body`).

use super::World;
use crate::error::{Error, Result};
use crate::handles::{BodyId, MassId};
use crate::mass::{MassPoint, MassProperties};
use crate::math::Pose;

impl World {
    /// Adds a pure mass body (a payload, a tank, equipment: mass without a state of its
    /// own) as a free root of the mass tree; names share the mass tree's name space with
    /// DynBodies' masses.
    pub fn add_mass_body(&mut self, name: &str, core: MassProperties) -> Result<MassId> {
        self.mass.add_body(name, core)
    }

    /// Adds a mass point to a pure mass body.
    pub fn add_mass_body_point(&mut self, mass: MassId, point: MassPoint) -> Result<()> {
        self.check_pure(mass)?;
        self.mass.add_point(mass, point)
    }

    /// Attaches the pure mass body `mass` (with what hangs below it) under `parent` — a
    /// DynBody's mass (`World::body(b)?.mass()`) or another pure mass body — at `pose`, or by
    /// mated points when `points` = (child point, parent point) is given. If the tree it
    /// joins belongs to a DynBody with a state, that body's structural frame keeps its state
    /// and every frame is propagated from it.
    pub fn attach_mass_body(
        &mut self,
        mass: MassId,
        parent: MassId,
        pose: Pose,
        points: Option<(&str, &str)>,
    ) -> Result<()> {
        let name = self
            .mass
            .get(mass)
            .map(|n| n.name().to_string())
            .unwrap_or_default();
        self.transaction(
            || format!("attachment of mass body '{name}'"),
            |world| world.attach_mass_body_in_transaction(mass, parent, pose, points),
        )
    }

    fn attach_mass_body_in_transaction(
        &mut self,
        mass: MassId,
        parent: MassId,
        pose: Pose,
        points: Option<(&str, &str)>,
    ) -> Result<()> {
        self.check_pure(mass)?;
        let pose = match points {
            Some((child_point, parent_point)) => {
                self.mass
                    .mated_points_pose(mass, child_point, parent, parent_point)?
            }
            None => pose,
        };
        self.mass.validate_attach(mass, parent)?;
        let root = self.owning_root(parent)?;
        if let Some(root) = root {
            self.propagate_pending(root)?;
        }
        self.mass.attach(mass, parent, pose)?;
        self.refresh_after_mass_change(root)
    }

    /// Detaches a pure mass body from whatever it hangs on; a DynBody it was on keeps its
    /// structural state, and its frames are propagated from it.
    pub fn detach_mass_body(&mut self, mass: MassId) -> Result<()> {
        let name = self
            .mass
            .get(mass)
            .map(|n| n.name().to_string())
            .unwrap_or_default();
        self.transaction(
            || format!("detachment of mass body '{name}'"),
            |world| world.detach_mass_body_in_transaction(mass),
        )
    }

    fn detach_mass_body_in_transaction(&mut self, mass: MassId) -> Result<()> {
        self.check_pure(mass)?;
        let parent = self.mass.get(mass)?.parent().ok_or_else(|| Error::NotAttached {
            kind: "mass body",
            name: self
                .mass
                .get(mass)
                .map(|n| n.name().to_string())
                .unwrap_or_default(),
        })?;
        let root = self.owning_root(parent)?;
        if let Some(root) = root {
            self.propagate_pending(root)?;
        }
        self.mass.detach(mass)?;
        self.refresh_after_mass_change(root)
    }

    /// Removes a pure mass body that is attached to nothing.
    pub fn remove_mass_body(&mut self, mass: MassId) -> Result<()> {
        self.check_pure(mass)?;
        self.mass.remove_body(mass)
    }

    fn check_pure(&self, mass: MassId) -> Result<()> {
        let node = self.mass.get(mass)?;
        if node.owner().is_some() {
            return Err(Error::InvalidValue {
                what: format!("mass body '{}'", node.name()),
                rule: "it is a DynBody's mass: attach, detach or remove the DynBody instead".into(),
            });
        }
        Ok(())
    }

    /// The root DynBody of the tree the mass node `mass` belongs to, if it is on one.
    fn owning_root(&self, mass: MassId) -> Result<Option<BodyId>> {
        let root_mass = self.mass.root_of(mass)?;
        Ok(match self.mass.get(root_mass)?.owner() {
            Some(body) => Some(self.root_body(body)?),
            None => None,
        })
    }

    /// Propagates items set but not yet propagated (so a mass change does not drop them).
    pub(crate) fn propagate_pending(&mut self, root: BodyId) -> Result<()> {
        if self.bodies[root].sources.iter().any(Option::is_some) {
            self.propagate_state_in_place(root)?;
        }
        Ok(())
    }

    /// After the mass of `root`'s tree changed: the cached frame offsets are stale, and when
    /// the tree has a state, the root's structural frame keeps it and every other frame is
    /// propagated from it (the composite CoM moved).
    pub(crate) fn refresh_after_mass_change(&mut self, root: Option<BodyId>) -> Result<()> {
        let Some(root) = root else { return Ok(()) };
        self.bodies[root].frame_offsets = None;
        self.integrators.remove(root);
        let known = self.integrated_items(root);
        if known.is_empty() {
            return Ok(());
        }
        let structure = self.bodies[root].structure();
        for item in known.iter() {
            self.bodies[root].sources[item.index()] = Some(structure);
        }
        self.propagate_state_in_place(root)?;
        Ok(())
    }
}
