//! Mass points and mated-point attachment geometry.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::{EulerSequence, LeftQuaternion, Matrix3, Pose, Vector3};

/// A named point of a body (JEOD `MassPoint`): a position in the structural frame (m) and
/// the orientation `T_struct_point` of the point frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MassPoint {
    name: String,
    pose: Pose,
}

impl MassPoint {
    /// From the position (m, structural frame) and `T_struct_point` (validated).
    pub fn new(name: &str, position: Vector3, t_struct_point: Matrix3) -> Result<Self> {
        check_point_name(name)?;
        Ok(Self {
            name: name.into(),
            pose: Pose::new(position, t_struct_point, || format!("mass point '{name}'"))?,
        })
    }

    /// From the position and a left quaternion `Q_struct_point`.
    pub fn from_quaternion(name: &str, position: Vector3, q_struct_point: &LeftQuaternion) -> Result<Self> {
        check_point_name(name)?;
        Ok(Self {
            name: name.into(),
            pose: Pose::from_quaternion(position, q_struct_point, || format!("mass point '{name}'"))?,
        })
    }

    /// From the position and an Euler transformation sequence (angles in rad).
    pub fn from_euler(
        name: &str,
        position: Vector3,
        sequence: EulerSequence,
        angles: [f64; 3],
    ) -> Result<Self> {
        let t = sequence.try_to_matrix(angles, || format!("mass point '{name}' Euler angles"))?;
        Self::new(name, position, t)
    }

    /// The point's name (unique within its body).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Position (m, structural frame) and `T_struct_point`.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }
}

fn check_point_name(name: &str) -> Result<()> {
    Error::check_name("mass point", name)
}

/// `T_parent_point_child_point` of mated points: the child's point frame is the parent's
/// point frame turned 180° about the point z axis (x axes opposed, y axes opposed, z axes
/// aligned). The spec's prose (§3.4.5) says "opposing in X and aligned in Y", but JEOD's own
/// verification runs (force_torque, attach_detach) are consistent only with this rule
/// (`docs/conventions.md`).
pub fn mated_point_turn() -> Matrix3 {
    Matrix3::new(-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0)
}

/// The pose of the child's structural frame in the parent's structural frame when the child
/// point `child_point` is mated to the parent point `parent_point`:
/// `T_ps_cs = T_cs_cpᵀ · T_pp_cp · T_ps_pp` and `r_ps(cs) = r_ps(pp) − T_ps_csᵀ · r_cs(cp)`
/// (the two points coincide).
pub fn mated_pose(parent_point: &MassPoint, child_point: &MassPoint) -> Pose {
    let t_ps_cs = child_point.pose.matrix().transpose() * mated_point_turn() * parent_point.pose.matrix();
    let position = parent_point.pose.position() - t_ps_cs.tr_mul(child_point.pose.position());
    Pose::from_rotation_product(position, &t_ps_cs)
}
