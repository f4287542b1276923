//! Vehicle-point accelerations (spec §3.3.7, eqs. 3.28–3.36; DynBody_8.2).

use serde::{Deserialize, Serialize};

use super::Accelerations;
use crate::math::{Matrix3, Pose, Vector3};

/// Second derivatives of a body frame's state (the state itself holds only first ones).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FrameDerivatives {
    /// Acceleration of the frame's origin relative to the integration frame, m/s²,
    /// integration-frame axes (eq. 3.31).
    pub acceleration: Vector3,
    /// Non-gravitational acceleration of the origin (what an accelerometer there senses),
    /// m/s², integration-frame axes (eq. 3.36).
    pub non_gravitational_acceleration: Vector3,
    /// Angular acceleration relative to the integration frame, rad/s², this frame's axes (eq. 3.28).
    pub angular_acceleration: Vector3,
}

impl FrameDerivatives {
    /// The derivatives of a frame rigidly fixed at `offset` (its pose in X, the integrated
    /// frame), given X's attitude `t_ix`, rate `omega` (X axes), accelerations `acc`, the
    /// composite CoM `com` relative to X's origin (X axes) and the gravity gradient
    /// `gradient` at the CoM (integration-frame axes).
    pub fn of_point(
        offset: &Pose,
        com: &Vector3,
        t_ix: &Matrix3,
        omega: &Vector3,
        acc: &Accelerations,
        gradient: &Matrix3,
    ) -> FrameDerivatives {
        // The point relative to the composite CoM, X axes.
        let r = offset.position() - com;
        // Eq. 3.29 (in X axes), 3.30.
        let delta_rot = t_ix.tr_mul(&(omega.cross(&omega.cross(&r)) + acc.angular.cross(&r)));
        let a_cm = acc.non_gravitational_at_com + acc.gravitational_at_com;
        // Eq. 3.35: the gravity-gradient estimate of the gravity difference across r.
        let delta_grav = gradient * t_ix.tr_mul(&r);
        FrameDerivatives {
            acceleration: a_cm + delta_rot,
            non_gravitational_acceleration: acc.non_gravitational_at_com + delta_rot - delta_grav,
            angular_acceleration: offset.matrix() * acc.angular,
        }
    }
}
