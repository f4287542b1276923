//! Collection of loads over a body tree (spec §3.3.3 eqs. 3.7–3.12, §3.4.8).

use serde::{Deserialize, Serialize};

use super::{Load, LoadCategory};
use crate::handles::BodyId;
use crate::math::Vector3;
use crate::sim::World;

/// A body's collected loads: per-category sums of forces (N) and torques (N·m) in its
/// structural frame, torques about its composite centre of mass, including what its
/// children transmit (effector and environmental categories only).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct CollectedLoads {
    /// Sum of forces per category (effector, environmental, non-transmitted), N, structural frame.
    pub force: [Vector3; 3],
    /// Sum of torques per category about the composite CoM, N·m, structural frame.
    pub torque: [Vector3; 3],
}

impl CollectedLoads {
    /// The sum for one category: (force N, torque N·m), structural frame.
    pub fn category(&self, category: LoadCategory) -> (Vector3, Vector3) {
        (self.force[category.index()], self.torque[category.index()])
    }

    /// Total force (N, structural frame): eq. 3.8.
    pub fn total_force(&self) -> Vector3 {
        self.force[0] + self.force[1] + self.force[2]
    }

    /// Total torque about the composite CoM (N·m, structural frame): eq. 3.11.
    pub fn total_torque(&self) -> Vector3 {
        self.torque[0] + self.torque[1] + self.torque[2]
    }
}

impl World {
    /// Collects the loads of `root`'s tree, leaves first, storing each body's
    /// [`CollectedLoads`]; returns the root's. Allocation-free (the tree's pre-order list is
    /// walked backwards, so children come before parents).
    pub(crate) fn collect_loads(&mut self, root: BodyId) -> CollectedLoads {
        for k in (0..self.bodies[root].tree.len()).rev() {
            let body = self.bodies[root].tree[k];
            let collected = self.collect_own_and_children(body);
            self.bodies[body].collected = collected;
        }
        self.bodies[root].collected
    }

    /// One body's sums: its own active loads about its composite CoM, plus the transmitted
    /// categories of its (already collected) children, eqs. 3.7 and 3.10.
    fn collect_own_and_children(&self, body: BodyId) -> CollectedLoads {
        let b = &self.bodies[body];
        let Ok(node) = self.mass.get(b.mass) else {
            return CollectedLoads::default();
        };
        let com = *node.composite().position();
        let mut sums = CollectedLoads::default();
        for l in b.loads.loads.iter().filter(|l| l.active) {
            let c = l.category.index();
            match l.load {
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
