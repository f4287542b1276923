//! Collection of loads over a body tree (spec §3.3.3 eqs. 3.7–3.12, §3.4.8).

use serde::{Deserialize, Serialize};

use super::LoadCategory;
use crate::math::Vector3;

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
