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
        self.add_body_frame(body, &frame_name, BodyFrameKind::Point(index))
    }

    /// Adds a body frame of `kind` to `body` under its integration frame; a tree with
    /// state gives it every item its integrated frame knows.
    pub(crate) fn add_body_frame(
        &mut self,
        body: BodyId,
        frame_name: &str,
        kind: BodyFrameKind,
    ) -> Result<FrameId> {
        let integration_frame = self.body(body)?.integration_frame;
        let frame = self
            .frames
            .add_frame(frame_name, Some(integration_frame), false)?;
        let b = &mut self.bodies[body];
        self.body_frame_owner.insert(frame, (body, b.frames.len()));
        b.frames.push(BodyFrame {
            frame,
            kind,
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

    /// Removes the vehicle point `frame` of `body` (one registered from a mass point of the
    /// body or of a pure mass body on it); the body's other frames keep their state.
    /// Rules, checked before anything changes: it is a vehicle point of `body`, and no frame
    /// hangs under it and no kinematic hold refers to it.
    pub fn remove_vehicle_point(&mut self, body: BodyId, frame: FrameId) -> Result<()> {
        let name = self.frame_name(frame);
        self.transaction(
            || format!("removal of vehicle point '{name}'"),
            |world| world.remove_vehicle_point_in_transaction(body, frame),
        )
    }

    fn remove_vehicle_point_in_transaction(&mut self, body: BodyId, frame: FrameId) -> Result<()> {
        let b = self.body(body)?;
        let index = match self.body_frame_owner.get(frame) {
            Some(&(owner, index)) if owner == body && b.frames[index].kind.is_vehicle_point() => index,
            _ => {
                return Err(Error::FrameNotOfBody {
                    frame: self.frame_name(frame),
                    body: b.name.clone(),
                    reason: "it is not a vehicle point of the body".into(),
                })
            }
        };
        let f = self.frames.get(frame)?;
        if let Some(&child) = f.children().first() {
            return Err(Error::HasChildren {
                kind: "vehicle point",
                name: f.name().to_string(),
                count: f.children().len(),
                first_child: self.frames.name(child)?.to_string(),
            });
        }
        if let Some((_, held)) = self
            .bodies
            .iter()
            .find(|(_, b)| b.kinematic.is_some_and(|k| k.reference == frame))
        {
            return Err(Error::InUse {
                kind: "vehicle point",
                name: self.frame_name(frame),
                user: format!("the kinematic hold of body '{}'", held.name),
                detail: String::new(),
            });
        }
        let root = self.root_body(body)?;
        // Items set at the point but not yet propagated go to the rest of the tree first.
        self.propagate_pending(root)?;
        if self.bodies[root].sources.contains(&Some(frame)) {
            return Err(Error::InUse {
                kind: "vehicle point",
                name: self.frame_name(frame),
                user: format!("the state of body '{}'", self.bodies[root].name),
                detail: " (an item set at it waits for its prerequisites: set them first)".into(),
            });
        }
        self.frames.remove_frame(frame)?;
        self.body_frame_owner.remove(frame);
        self.derivatives.remove(frame);
        let b = &mut self.bodies[body];
        b.frames.remove(index);
        for (k, later) in b.frames.iter().enumerate().skip(index) {
            self.body_frame_owner.insert(later.frame, (body, k));
        }
        self.bodies[root].frame_offsets = None;
        Ok(())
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
