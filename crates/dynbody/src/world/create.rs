//! Creating DynBodies and registering vehicle points (spec §3.4.2, §3.4.4; DynBody_4.2, _8.1).

use super::World;
use crate::body::{BodyFrame, BodyFrameKind, BodyOptions, DynBody, StateItems};
use crate::error::{Error, Result};
use crate::handles::{BodyId, FrameId};
use crate::mass::{MassPoint, MassProperties};
use crate::world::BODY;

impl World {
    /// Adds a DynBody named `name` with core mass properties `core`, integrating in
    /// `integration_frame` (which must be inertial, spec §3.1.1.4), with frames
    /// `<name>.structure`, `<name>.core_body` and `<name>.composite_body` under it. Its mass
    /// body is named `name` too. No state item is initialized yet.
    pub fn add_body(
        &mut self,
        name: &str,
        core: MassProperties,
        integration_frame: FrameId,
        options: BodyOptions,
    ) -> Result<BodyId> {
        Error::check_name(BODY, name)?;
        if self.body_names.contains_key(name) {
            return Err(Error::DuplicateName {
                kind: BODY,
                name: name.into(),
            });
        }
        if self.mass.id(name).is_ok() {
            return Err(Error::DuplicateName {
                kind: "mass body",
                name: name.into(),
            });
        }
        self.check_integration_frame(name, integration_frame)?;
        let frame_names = [
            format!("{name}.structure"),
            format!("{name}.core_body"),
            format!("{name}.composite_body"),
        ];
        for f in &frame_names {
            if self.frames.id(f).is_ok() {
                return Err(Error::DuplicateName {
                    kind: "frame",
                    name: f.clone(),
                });
            }
        }
        // Everything that can fail has been checked; the insertions below cannot fail.
        let id = self.bodies.insert_with_key(|_| DynBody {
            name: name.into(),
            mass: Default::default(),
            options,
            integration_frame,
            frames: Vec::with_capacity(4),
            parent: None,
            children: Vec::new(),
            tree: Vec::new(),
            sources: [None; 4],
            frame_offsets: None,
            kinematic: None,
            loads: Default::default(),
            collected: Default::default(),
        });
        let mass = self.mass.add_owned_body(name, core, id)?;
        let kinds = [
            BodyFrameKind::Structure,
            BodyFrameKind::CoreBody,
            BodyFrameKind::CompositeBody,
        ];
        let mut frames = Vec::with_capacity(4);
        for (frame_name, kind) in frame_names.iter().zip(kinds) {
            let frame = self
                .frames
                .add_frame(frame_name, Some(integration_frame), false)?;
            self.body_frame_owner.insert(frame, (id, frames.len()));
            frames.push(BodyFrame {
                frame,
                kind,
                items: StateItems::NONE,
            });
        }
        let body = &mut self.bodies[id];
        body.mass = mass;
        body.frames = frames;
        body.tree = vec![id];
        self.body_names.insert(name.into(), id);
        Ok(id)
    }

    /// Adds a mass point to a body's mass (it becomes a frame only when registered with
    /// [`Self::register_vehicle_point`]).
    pub fn add_mass_point(&mut self, body: BodyId, point: MassPoint) -> Result<()> {
        let mass = self.body(body)?.mass;
        self.mass.add_point(mass, point)
    }

    /// Registers the mass point `point` of `body` as a vehicle point: a body frame named
    /// `<body>.<point>` (DynBody_8.1). If the body's tree already has initialized state, the
    /// new frame receives every item the integrated frame knows.
    pub fn register_vehicle_point(&mut self, body: BodyId, point: &str) -> Result<FrameId> {
        let name = self.body_name_or_handle(body);
        self.transaction(
            || format!("vehicle point '{name}.{point}'"),
            |world| world.register_vehicle_point_in_transaction(body, point),
        )
    }

    fn register_vehicle_point_in_transaction(&mut self, body: BodyId, point: &str) -> Result<FrameId> {
        let b = self.body(body)?;
        let node = self.mass.get(b.mass)?;
        node.point(point)?;
        let index = node
            .points()
            .iter()
            .position(|p| p.name() == point)
            .unwrap_or_default();
        if b.frames.iter().any(|f| f.kind == BodyFrameKind::Point(index)) {
            return Err(Error::DuplicateName {
                kind: "vehicle point",
                name: format!("{}.{point}", b.name),
            });
        }
        let frame_name = format!("{}.{point}", b.name);
        let integration_frame = b.integration_frame;
        let frame = self
            .frames
            .add_frame(&frame_name, Some(integration_frame), false)?;
        let b = &mut self.bodies[body];
        self.body_frame_owner.insert(frame, (body, b.frames.len()));
        b.frames.push(BodyFrame {
            frame,
            kind: BodyFrameKind::Point(index),
            items: StateItems::NONE,
        });
        let root = self.root_body(body)?;
        self.bodies[root].frame_offsets = None;
        let known = self.integrated_items(root);
        if !known.is_empty() {
            self.propagate_items_from_integrated(root, known);
        }
        Ok(frame)
    }

    /// Replaces a body's core mass properties (a run-time mass change). Composites update;
    /// when the tree has initialized state, the root's structural frame keeps its state and
    /// every other frame (the composite CoM moves) is propagated from it, as JEOD does when
    /// mass appears on a body after initialization (spec §3.4.5).
    pub fn set_core_properties(&mut self, body: BodyId, core: MassProperties) -> Result<()> {
        let name = self.body_name_or_handle(body);
        self.transaction(
            || format!("mass change of '{name}'"),
            |world| world.set_core_properties_in_transaction(body, core),
        )
    }

    fn set_core_properties_in_transaction(&mut self, body: BodyId, core: MassProperties) -> Result<()> {
        let mass = self.body(body)?.mass;
        let root = self.root_body(body)?;
        // Items set but not yet propagated are propagated first, so the mass change does not
        // drop them.
        self.propagate_pending(root)?;
        self.mass.set_core_properties(mass, core)?;
        self.refresh_after_mass_change(Some(root))
    }

    pub(crate) fn check_integration_frame(&self, body: &str, frame: FrameId) -> Result<()> {
        let f = self.frames.get(frame)?;
        if !f.is_inertial() {
            return Err(Error::NotInertial {
                frame: f.name().into(),
                purpose: format!("the integration frame of body '{body}' (an integration frame must be inertial, spec §3.1.1.4)"),
            });
        }
        if self.body_frame_owner.contains_key(frame) {
            return Err(Error::InvalidValue {
                what: format!("integration frame '{}' of body '{body}'", f.name()),
                rule: "a body frame cannot be an integration frame".into(),
            });
        }
        Ok(())
    }

    /// The items known at the root's integrated frame.
    pub(crate) fn integrated_items(&self, root: BodyId) -> StateItems {
        self.bodies[root].frames[self.integrated_index(root)].items
    }
}
