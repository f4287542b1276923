//! Pure mass bodies on DynBodies after initialization (spec §3.4.5: "a simple MassBody is
//! attached to a DynBody after initialization. The MassBody magically appears alongside the
//! DynBody ... with no change to the parent body's core and structural states. State is
//! propagated from the parent body's structural frame"; `add_mass_body`,
//! `remove_mass_body`).

use super::World;
use crate::body::BodyFrameKind;
use crate::error::{Error, Result};
use crate::handles::{BodyId, FrameId, MassId};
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
        if let Some(frame) = self.vehicle_point_below(mass)? {
            return Err(Error::HasVehiclePoint {
                mass_body: self.mass.get(mass)?.name().to_string(),
                frame: self.frame_name(frame),
            });
        }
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

    /// Registers the mass point `point` of the pure mass body `mass_body` as a vehicle point
    /// of `body`: a body frame `<body>.<mass body>.<point>` (DynBody_8.1: a payload's port, a
    /// tank's sensor). The mass body must hang on `body`'s own mass, directly or through
    /// other pure mass bodies (not on another DynBody attached to it: register the point on
    /// that one). The frame follows the mass body's pose on the body; while it exists, the
    /// mass body (and any pure mass body it hangs through) cannot be detached. If the body's
    /// tree has initialized state, the frame receives every item the integrated frame knows.
    pub fn register_mass_body_point(
        &mut self,
        body: BodyId,
        mass_body: MassId,
        point: &str,
    ) -> Result<FrameId> {
        let name = self.body_name_or_handle(body);
        self.transaction(
            || format!("vehicle point '{name}' of a mass body's point '{point}'"),
            |world| world.register_mass_body_point_in_transaction(body, mass_body, point),
        )
    }

    fn register_mass_body_point_in_transaction(
        &mut self,
        body: BodyId,
        mass_body: MassId,
        point: &str,
    ) -> Result<FrameId> {
        self.check_pure(mass_body)?;
        let own_mass = self.body(body)?.mass;
        let payload = self.mass.get(mass_body)?;
        let payload_name = payload.name().to_string();
        payload.point(point)?;
        let index = payload
            .points()
            .iter()
            .position(|p| p.name() == point)
            .unwrap_or_default();
        // The chain from the mass body up to the body's mass: pure mass bodies only.
        let mut cursor = payload.parent();
        loop {
            match cursor {
                Some(m) if m == own_mass => break,
                Some(m) if self.mass.get(m)?.owner().is_none() => cursor = self.mass.get(m)?.parent(),
                _ => {
                    return Err(Error::InvalidValue {
                        what: format!("vehicle point '{point}' of mass body '{payload_name}' on body '{}'", self.body(body)?.name),
                        rule: "the mass body must hang on the body's own mass, directly or through other pure mass bodies (attach it first, or register the point on the DynBody it hangs on)".into(),
                    })
                }
            }
        }
        let kind = BodyFrameKind::MassBodyPoint {
            mass: mass_body,
            point: index,
        };
        let b = self.body(body)?;
        let frame_name = format!("{}.{payload_name}.{point}", b.name);
        if b.frames.iter().any(|f| f.kind == kind) {
            return Err(Error::DuplicateName {
                kind: "vehicle point",
                name: frame_name,
            });
        }
        self.add_body_frame(body, &frame_name, kind)
    }

    /// A vehicle point of any DynBody standing for a mass point of `mass` or of a pure
    /// mass body below it.
    fn vehicle_point_below(&self, mass: MassId) -> Result<Option<FrameId>> {
        for (_, b) in self.bodies.iter() {
            for f in &b.frames {
                if let BodyFrameKind::MassBodyPoint { mass: payload, .. } = f.kind {
                    let mut cursor = Some(payload);
                    while let Some(m) = cursor {
                        if m == mass {
                            return Ok(Some(f.frame));
                        }
                        cursor = self.mass.get(m)?.parent();
                    }
                }
            }
        }
        Ok(None)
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
