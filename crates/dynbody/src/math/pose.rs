//! A fixed rigid placement of one frame in another (JEOD's `MassBasicPoint` geometry: a
//! position and a transformation, no derivatives).

use serde::{Deserialize, Serialize};

use super::{validate_transformation_matrix, LeftQuaternion, Matrix3, Vector3};
use crate::error::{Error, Result};

/// The placement of a frame B in a frame A: `position` of B's origin in A's axes (m) and
/// `T_A_B` (`v_B = T_A_B · v_A`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    position: Vector3,
    t_parent_this: Matrix3,
}

impl Default for Pose {
    fn default() -> Self {
        Self::identity()
    }
}

impl Pose {
    /// Coincident and aligned.
    pub fn identity() -> Self {
        Self {
            position: Vector3::zeros(),
            t_parent_this: Matrix3::identity(),
        }
    }

    /// From a position (m, parent axes; finite) and a transformation matrix (validated as a
    /// rotation, see [`validate_transformation_matrix`]).
    pub fn new(position: Vector3, t_parent_this: Matrix3, what: impl Fn() -> String) -> Result<Self> {
        Error::check_finite(|| format!("{} position", what()), position.as_slice())?;
        validate_transformation_matrix(&t_parent_this, || format!("{} orientation", what()))?;
        // Re-orthonormalize through the quaternion so that round-off in the input (accepted
        // up to the tolerance) does not accumulate through compositions.
        let t = LeftQuaternion::from_matrix_unchecked(&t_parent_this).matrix();
        Ok(Self {
            position,
            t_parent_this: t,
        })
    }

    /// From a position and a left quaternion.
    pub fn from_quaternion(
        position: Vector3,
        attitude: &LeftQuaternion,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        Error::check_finite(|| format!("{} position", what()), position.as_slice())?;
        Ok(Self {
            position,
            t_parent_this: attitude.matrix(),
        })
    }

    /// From a finite position and a matrix that is a product of valid rotations (so a
    /// rotation to round-off); re-orthonormalized, not re-checked.
    pub(crate) fn from_rotation_product(position: Vector3, t_parent_this: &Matrix3) -> Self {
        Self {
            position,
            t_parent_this: LeftQuaternion::from_matrix_unchecked(t_parent_this).matrix(),
        }
    }

    /// From parts already known to be valid (a validated position and an exact rotation
    /// held by another validated object); neither checked nor re-orthonormalized.
    pub(crate) fn from_trusted(position: Vector3, t_parent_this: Matrix3) -> Self {
        Self {
            position,
            t_parent_this,
        }
    }

    /// Position of this frame's origin in the parent's axes (m).
    pub fn position(&self) -> &Vector3 {
        &self.position
    }

    /// `T_parent_this`.
    pub fn matrix(&self) -> &Matrix3 {
        &self.t_parent_this
    }

    /// Given `self` = B in A and `c_in_b` = C in B, the pose of C in A:
    /// `r_AC = r_AB + T_ABᵀ r_BC`, `T_AC = T_BC T_AB` (spec eqs. 3.20, 3.22).
    pub fn then(&self, c_in_b: &Pose) -> Pose {
        Pose {
            position: self.position + self.t_parent_this.tr_mul(&c_in_b.position),
            t_parent_this: c_in_b.t_parent_this * self.t_parent_this,
        }
    }

    /// A in B, from `self` = B in A: `r_BA = −T_AB r_AB`, `T_BA = T_ABᵀ`.
    pub fn inverse(&self) -> Pose {
        Pose {
            position: -(self.t_parent_this * self.position),
            t_parent_this: self.t_parent_this.transpose(),
        }
    }

    /// Parent-frame coordinates of a point given in this frame: `r_parent = r_AB + Tᵀ r_this`.
    pub fn point_to_parent(&self, point_in_this: &Vector3) -> Vector3 {
        self.position + self.t_parent_this.tr_mul(point_in_this)
    }
}
