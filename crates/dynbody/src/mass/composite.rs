//! Composite mass properties (JEOD `MassBody::compute_composite_properties`).
//!
//! For a node N with core properties (m₀, r₀, T_sb, I₀) and children c with composite
//! properties (m_c, r_c in the child's structure, T_c = child T_struct_body, I_c) placed by
//! the structure poses (p_c, T_Nc):
//! - M = m₀ + Σ m_c;
//! - CoM in N's structure: R = (m₀ r₀ + Σ m_c (p_c + T_Ncᵀ r_c)) / M;
//! - inertia about R in N's structural axes, with the parallel-axis term
//!   P(d) = |d|² E − d dᵀ: I_s = T_sbᵀ I₀ T_sb + m₀ P(r₀ − R)
//!   + Σ [ (T_c T_Nc)ᵀ I_c (T_c T_Nc) + m_c P(p_c + T_Ncᵀ r_c − R) ];
//! - composite body axes = core body axes: I = T_sb I_s T_sbᵀ.

use super::tree::MassTree;
use super::MassProperties;
use crate::error::Result;
use crate::handles::MassId;
use crate::math::{InertiaTensor, Matrix3, Vector3};

impl MassTree {
    /// Recomputes the composite of `start` and of each of its ancestors, in that order
    /// (no allocation).
    pub(super) fn update_composites_from(&mut self, start: MassId) {
        let mut cursor = Some(start);
        while let Some(id) = cursor {
            let composite = self.combine(id);
            let node = &mut self.nodes[id];
            node.composite = composite;
            cursor = node.parent;
        }
    }

    /// `NonFinite` naming the first composite from `start` up to its root that overflowed
    /// (finite parts far apart, or extreme masses, can sum to infinity). The caller undoes its
    /// change and calls [`Self::update_composites_from`] again: a composite is a pure function
    /// of the cores, the poses and the children's order, so the old values come back exactly.
    pub(super) fn check_composites_from(&self, start: MassId) -> Result<()> {
        let mut cursor = Some(start);
        while let Some(id) = cursor {
            let node = &self.nodes[id];
            node.composite
                .check_finite(|| format!("composite mass properties of mass body '{}'", node.name))?;
            cursor = node.parent;
        }
        Ok(())
    }

    /// The composite of `id` from its core and its children's (current) composites.
    fn combine(&self, id: MassId) -> MassProperties {
        let node = &self.nodes[id];
        let core = &node.core;
        if node.children.is_empty() {
            // Exactly the core: no round-off from rotating to structure axes and back.
            return *core;
        }
        let mut mass = core.mass();
        let mut moment = core.position() * core.mass();
        for &c in &node.children {
            let child = &self.nodes[c];
            let m = child.composite.mass();
            mass += m;
            moment += child.structure_pose.point_to_parent(child.composite.position()) * m;
        }
        let center = moment / mass;
        let mut inertia_struct =
            core.inertia_in_structure_axes() + parallel_axis(core.mass(), &(core.position() - center));
        for &c in &node.children {
            let child = &self.nodes[c];
            let comp = &child.composite;
            // The child's composite inertia in its structural axes, then in ours:
            // (T_cb T_Nc)ᵀ I_c (T_cb T_Nc) = T_Ncᵀ (T_cbᵀ I_c T_cb) T_Nc.
            let t = child.structure_pose.matrix();
            let offset = child.structure_pose.point_to_parent(comp.position()) - center;
            inertia_struct +=
                t.transpose() * comp.inertia_in_structure_axes() * t + parallel_axis(comp.mass(), &offset);
        }
        let t_sb = core.t_struct_body();
        let inertia_body = InertiaTensor::from_valid_sum(t_sb * inertia_struct * t_sb.transpose());
        MassProperties::assemble_with_structure_inertia(mass, center, *t_sb, inertia_body, inertia_struct)
    }
}

/// `m (|d|² E − d dᵀ)` (kg·m²).
fn parallel_axis(mass: f64, d: &Vector3) -> Matrix3 {
    (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
}
