//! Vectors, transformation matrices, quaternions, Euler sequences and inertia tensors with
//! JEOD's conventions (`docs/conventions.md`).
//!
//! The arithmetic is nalgebra's; this module adds only what nalgebra does not say: which way
//! a transformation goes (JEOD's *left transformation quaternion*, scalar first,
//! parent→this, whose Hamilton matrix is `T_parent_this`), JEOD's twelve Euler
//! *transformation* sequences, and inertia tensors that are validated once and then trusted.

mod euler;
mod inertia;
mod pose;
mod quaternion;

pub use euler::EulerSequence;
pub use inertia::InertiaTensor;
pub use pose::Pose;
pub use quaternion::{
    validate_transformation_matrix, LeftQuaternion, ORTHONORMAL_TOLERANCE, UNIT_NORM_TOLERANCE,
};

/// A 3-vector of `f64` (frame, point and unit are stated where each is used).
pub type Vector3 = nalgebra::Vector3<f64>;
/// A 3×3 matrix of `f64`.
pub type Matrix3 = nalgebra::Matrix3<f64>;

use crate::error::{Error, Result};

/// `Ok(v)` if all three components are finite, else [`Error::NonFinite`] naming `what`.
pub fn finite_vector(what: impl FnOnce() -> String, v: Vector3) -> Result<Vector3> {
    Error::check_finite(what, v.as_slice())?;
    Ok(v)
}

/// The skew-symmetric cross-product matrix `[a×]`, so that `[a×] b = a × b`.
pub fn cross_matrix(a: &Vector3) -> Matrix3 {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}
