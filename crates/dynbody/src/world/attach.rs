//! Attaching DynBodies in flight, conserving momentum (spec §3.1.1.5, §3.3.1 eqs. 3.1–3.6,
//! §3.4.5; requirement DynBody_9.1).

use super::World;
use crate::body::{AttachGeometry, StateItems};
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::BodyId;
use crate::math::Pose;

impl World {
    /// Attaches `child` to `parent` at `geometry` (the child's structure in the parent's
    /// structure, or mated points).
    ///
    /// - If `child` is itself attached, its *root* attaches, placed so that `child` ends up at
    ///   `geometry` (spec §3.1.1.5); the trees join into one.
    /// - When both trees have full states, linear momentum (eq. 3.2) and angular momentum
    ///   about the new composite CoM (eqs. 3.3–3.6) are conserved: the parent's structural
    ///   frame keeps its position and attitude, the child snaps into place, and the composite
    ///   gets the conserved velocity and rate, propagated to every frame. The child's tree
    ///   takes the parent's integration frame; multi-step integrators restart.
    /// - When neither tree has any state, this is [`Self::attach_at_initialization`].
    ///
    /// Rules, checked before anything changes: both bodies exist and are in different trees;
    /// the points exist; the trees are either both fully initialized or both without state.
    pub fn attach(&mut self, child: BodyId, parent: BodyId, geometry: AttachGeometry) -> Result<()> {
        let (child_name, parent_name) = (self.body_name_or_handle(child), self.body_name_or_handle(parent));
        self.transaction(
            || format!("attachment of '{child_name}' to '{parent_name}'"),
            |world| world.attach_in_transaction(child, parent, geometry),
        )
    }

    /// JEOD's `BodyReattach`: moves the attached `child` to a new place on its `parent`
    /// (`geometry`: mated points or an explicit pose), keeping it attached. Carried out as a
    /// detachment (no state changes, spec §3.3.1) and an attachment at the new place
    /// (momentum conserved: eqs. 3.1–3.6), in one transaction: on any error nothing
    /// changes. Errors: `child` is not attached to `parent` ([`Error::InvalidValue`]), and
    /// those of [`Self::attach`].
    pub fn reattach(&mut self, child: BodyId, parent: BodyId, geometry: AttachGeometry) -> Result<()> {
        let (child_name, parent_name) = (self.body_name_or_handle(child), self.body_name_or_handle(parent));
        self.transaction(
            || format!("reattachment of '{child_name}' to '{parent_name}'"),
            |world| {
                if world.body(child)?.parent != Some(parent) {
                    return Err(Error::InvalidValue {
                        what: format!("reattachment of '{child_name}' to '{parent_name}'"),
                        rule: format!("'{child_name}' must be attached directly to '{parent_name}'"),
                    });
                }
                world.detach_in_transaction(child)?;
                world.attach_in_transaction(child, parent, geometry)
            },
        )
    }

    fn attach_in_transaction(
        &mut self,
        child: BodyId,
        parent: BodyId,
        geometry: AttachGeometry,
    ) -> Result<()> {
        let child_name = self.body(child)?.name.clone();
        let parent_name = self.body(parent)?.name.clone();
        let (child_root, parent_root) = (self.root_body(child)?, self.root_body(parent)?);
        if child_root == parent_root {
            return Err(Error::Cycle {
                kind: "body",
                child: child_name,
                new_parent: parent_name,
            });
        }
        if self.bodies[child_root].kinematic.is_some() || self.bodies[parent_root].kinematic.is_some() {
            return Err(Error::InvalidValue {
                what: format!("attachment of '{child_name}' to '{parent_name}'"),
                rule: "a kinematically held tree must be released (detach_from_frame) before it attaches"
                    .into(),
            });
        }
        let child_known = self.integrated_items(child_root);
        let parent_known = self.integrated_items(parent_root);
        let any_state = |w: &World, root: BodyId| {
            w.bodies[root]
                .tree
                .iter()
                .any(|&b| w.bodies[b].frames.iter().any(|f| !f.items.is_empty()))
        };
        let (child_state, parent_state) = (any_state(self, child_root), any_state(self, parent_root));
        if !child_state && !parent_state {
            if child != child_root {
                let pose = self.child_root_pose(child, child_root, parent, geometry)?;
                return self.attach_at_initialization(child_root, parent, AttachGeometry::Pose(pose));
            }
            return self.attach_at_initialization(child, parent, geometry);
        }
        if child_known != StateItems::ALL || parent_known != StateItems::ALL {
            return Err(Error::InvalidValue {
                what: format!("attachment of '{child_name}' to '{parent_name}'"),
                rule: format!(
                    "both trees need full states to conserve momentum, or neither may have any state (child tree: {child_known}; parent tree: {parent_known})"
                ),
            });
        }
        let pose = self.child_root_pose(child, child_root, parent, geometry)?;
        self.mass
            .validate_attach(self.bodies[child_root].mass, self.bodies[parent].mass)?;

        // Pre-attachment states, all in the parent's integration frame I.
        let frame_i = self.bodies[parent_root].integration_frame;
        let parent_comp = self.bodies[parent_root].composite_body();
        let child_comp = self.bodies[child_root].composite_body();
        let sp = *self.frames.get(parent_comp)?.state();
        let sc = self.frames.relative_state(child_comp, frame_i)?;
        let pm = *self.mass.get(self.bodies[parent_root].mass)?.composite();
        let cm = *self.mass.get(self.bodies[child_root].mass)?.composite();
        let parent_structure = *self.frames.get(self.bodies[parent_root].structure())?.state();

        // The attachment (validated above; the mass tree re-checks and cannot fail now).
        self.link_bodies(child_root, parent, pose)?;

        // Post-attachment composite: CoM from the geometry with the parent's structure fixed.
        let new = *self.mass.get(self.bodies[parent_root].mass)?.composite();
        let r_plus = parent_structure.position + parent_structure.matrix().tr_mul(new.position());
        let (mp, mc) = (pm.mass(), cm.mass());
        // Eq. 3.2.
        let v_plus = (sp.velocity * mp + sc.velocity * mc) / (mp + mc);
        // Eqs. 3.3–3.4: angular momentum about the new CoM, in the parent's body axes.
        let t_p = sp.matrix();
        let t_c = sc.matrix();
        let orbital = (sp.position - r_plus).cross(&(sp.velocity - v_plus)) * mp
            + (sc.position - r_plus).cross(&(sc.velocity - v_plus)) * mc;
        let l_body = t_p * orbital
            + pm.inertia().matrix() * sp.ang_vel
            + t_p * t_c.tr_mul(&(cm.inertia().matrix() * sc.ang_vel));
        // Eq. 3.6.
        let omega_plus = new.inverse_inertia() * l_body;
        let state = FrameState::new(r_plus, v_plus, *sp.attitude(), omega_plus, || {
            format!("composite state of '{parent_name}' after attaching '{child_name}'")
        })?;
        self.set_state(parent_root, StateItems::ALL, &state, parent_comp)?;
        self.propagate_full_state(parent_root)?;
        self.integrators.remove(parent_root);
        self.integrators.remove(child_root);
        Ok(())
    }

    /// The pose of `child_root`'s structure in `parent`'s structure that puts `child` at
    /// `geometry` (the identity composition when `child` is its own root).
    fn child_root_pose(
        &self,
        child: BodyId,
        child_root: BodyId,
        parent: BodyId,
        geometry: AttachGeometry,
    ) -> Result<Pose> {
        let (child_mass, parent_mass) = (self.bodies[child].mass, self.bodies[parent].mass);
        let child_in_parent = match geometry {
            AttachGeometry::Pose(p) => p,
            AttachGeometry::Points {
                child_point,
                parent_point,
            } => self
                .mass
                .mated_points_pose(child_mass, child_point, parent_mass, parent_point)?,
        };
        if child == child_root {
            return Ok(child_in_parent);
        }
        // root in parent = (child in parent) ∘ (root in child) = (child in parent) ∘ (child in root)⁻¹.
        let child_in_root = self
            .mass
            .structure_pose_in(child_mass, self.bodies[child_root].mass)?;
        Ok(child_in_parent.then(&child_in_root.inverse()))
    }

    /// Links `child` (a root) under `parent` in the mass tree and the body tree and moves the
    /// child's tree into the parent's integration frame (numbers kept; the caller sets state).
    pub(crate) fn link_bodies(&mut self, child: BodyId, parent: BodyId, pose: Pose) -> Result<()> {
        let (child_mass, parent_mass) = (self.bodies[child].mass, self.bodies[parent].mass);
        self.mass.attach(child_mass, parent_mass, pose)?;
        let child_tree = std::mem::take(&mut self.bodies[child].tree);
        self.bodies[child].parent = Some(parent);
        self.bodies[parent].children.push(child);
        self.bodies[child].sources = [None; 4];
        self.bodies[child].frame_offsets = None;
        let root = self.root_body(parent)?;
        let integration_frame = self.bodies[root].integration_frame;
        self.rebuild_tree(root);
        // Only the child's frames move (the parent's are there already).
        let mut moved = child_tree;
        moved.retain(|b| self.bodies[*b].integration_frame != integration_frame);
        for &b in &moved {
            for k in 0..self.bodies[b].frames.len() {
                let f = self.bodies[b].frames[k].frame;
                self.frames.reparent(
                    f,
                    Some(integration_frame),
                    crate::frame::Reparent::KeepRelativeState,
                )?;
            }
            self.bodies[b].integration_frame = integration_frame;
        }
        Ok(())
    }
}
