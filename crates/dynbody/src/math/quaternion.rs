//! JEOD's left transformation quaternion and transformation matrices.
//!
//! A frame's attitude relative to its parent is the transformation `T_parent_this`, which
//! maps parent-frame components of a vector into this frame's components:
//! `v_this = T_parent_this · v_parent`. Its rows are this frame's axes written in the parent.
//!
//! JEOD represents the same attitude by the *left transformation quaternion* `Q = [s, v]`
//! (scalar first) whose standard Hamilton rotation matrix equals `T_parent_this`. A frame
//! rotated by +θ about the unit axis `u` relative to its parent has
//! `Q = [cos(θ/2), −sin(θ/2)·u]` (JEOD Mathematical Functions, quaternion chapter;
//! §4). The *right* quaternion some other tools use is the conjugate of `Q`, whose matrix is
//! `T_parent_thisᵀ`.
//!
//! Internally the quaternion is a nalgebra `UnitQuaternion`; nalgebra's rotation matrix of a
//! unit quaternion is the Hamilton matrix, so `T_parent_this = q.to_rotation_matrix()`.

use nalgebra::{Quaternion, Rotation3, Unit, UnitQuaternion};
use serde::{Deserialize, Serialize};

use super::{Matrix3, Vector3};
use crate::error::{Error, Result};

/// Largest accepted `|‖q‖ − 1|` for a quaternion given as an attitude. Inputs within it are
/// normalized exactly; inputs outside it are an error (a quaternion typed with 6 significant
/// digits must be normalized by the caller, or passed to [`LeftQuaternion::from_unnormalized`]).
pub const UNIT_NORM_TOLERANCE: f64 = 1e-9;

/// Largest accepted element of `|T Tᵀ − I|` for a matrix given as a transformation.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-9;

/// JEOD left transformation quaternion, scalar first, parent→this (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LeftQuaternion(UnitQuaternion<f64>);

impl Default for LeftQuaternion {
    fn default() -> Self {
        Self::identity()
    }
}

impl LeftQuaternion {
    /// No rotation: `[1, 0, 0, 0]`.
    pub fn identity() -> Self {
        Self(UnitQuaternion::identity())
    }

    /// From `[scalar, x, y, z]`, which must be finite and of unit norm within
    /// [`UNIT_NORM_TOLERANCE`]; the result is normalized exactly.
    pub fn from_scalar_first(q: [f64; 4], what: impl Fn() -> String) -> Result<Self> {
        Error::check_finite(&what, &q)?;
        let raw = Quaternion::new(q[0], q[1], q[2], q[3]);
        let norm = raw.norm();
        if (norm - 1.0).abs() > UNIT_NORM_TOLERANCE {
            return Err(Error::NotUnitQuaternion {
                what: what(),
                norm,
                tolerance: UNIT_NORM_TOLERANCE,
            });
        }
        Ok(Self(Unit::new_normalize(raw)))
    }

    /// From `[scalar, x, y, z]` of any finite, non-zero norm, normalized. For quaternions that
    /// come out of an integrator or a low-precision source.
    pub fn from_unnormalized(q: [f64; 4], what: impl Fn() -> String) -> Result<Self> {
        Error::check_finite(&what, &q)?;
        let raw = Quaternion::new(q[0], q[1], q[2], q[3]);
        let norm = raw.norm();
        if norm <= f64::MIN_POSITIVE {
            return Err(Error::InvalidValue {
                what: what(),
                rule: "a quaternion of zero norm has no attitude".into(),
            });
        }
        Ok(Self(Unit::new_unchecked(raw / norm)))
    }

    /// From a JEOD *right* quaternion (the conjugate of the left one), same checks as
    /// [`Self::from_scalar_first`].
    pub fn from_right_scalar_first(q: [f64; 4], what: impl Fn() -> String) -> Result<Self> {
        Ok(Self::from_scalar_first(q, what)?.conjugate())
    }

    /// The attitude of a frame rotated by `angle` (rad, right-hand rule) about `axis`
    /// (parent components; need not be unit, must be non-zero and finite) relative to its parent:
    /// `Q = [cos(θ/2), −sin(θ/2)·û]`.
    pub fn from_axis_angle(axis: Vector3, angle: f64, what: impl Fn() -> String) -> Result<Self> {
        Error::check_finite(&what, &[axis.x, axis.y, axis.z, angle])?;
        let unit = Unit::try_new(axis, f64::MIN_POSITIVE).ok_or_else(|| Error::InvalidValue {
            what: what(),
            rule: "rotation axis must be non-zero".into(),
        })?;
        // nalgebra's from_axis_angle is the active rotation R(u, θ) = T_parent_thisᵀ.
        Ok(Self(UnitQuaternion::from_axis_angle(&unit, angle).conjugate()))
    }

    /// From a transformation matrix `T_parent_this`, checked to be orthonormal within
    /// [`ORTHONORMAL_TOLERANCE`] with determinant +1 (see [`validate_transformation_matrix`]).
    pub fn from_matrix(t_parent_this: &Matrix3, what: impl Fn() -> String) -> Result<Self> {
        validate_transformation_matrix(t_parent_this, &what)?;
        Ok(Self::from_matrix_unchecked(t_parent_this))
    }

    /// From a matrix already known to be a rotation (no checks; the nearest quaternion of a
    /// slightly non-orthonormal matrix, by nalgebra's Shepperd-type extraction).
    pub fn from_matrix_unchecked(t_parent_this: &Matrix3) -> Self {
        let rotation = Rotation3::from_matrix_unchecked(*t_parent_this);
        Self(UnitQuaternion::from_rotation_matrix(&rotation))
    }

    /// Wraps a nalgebra unit quaternion that already follows the left convention.
    pub fn from_unit_quaternion(q: UnitQuaternion<f64>) -> Self {
        Self(q)
    }

    /// The nalgebra unit quaternion (same components, left convention).
    pub fn as_unit_quaternion(&self) -> &UnitQuaternion<f64> {
        &self.0
    }

    /// `[scalar, x, y, z]`.
    pub fn to_scalar_first(&self) -> [f64; 4] {
        let q = self.0.quaternion();
        [q.w, q.i, q.j, q.k]
    }

    /// The equivalent JEOD right quaternion `[scalar, x, y, z]` (the conjugate).
    pub fn to_right_scalar_first(&self) -> [f64; 4] {
        self.conjugate().to_scalar_first()
    }

    /// `T_parent_this`.
    pub fn matrix(&self) -> Matrix3 {
        *self.0.to_rotation_matrix().matrix()
    }

    /// The inverse attitude (this→parent).
    pub fn conjugate(&self) -> Self {
        Self(self.0.conjugate())
    }

    /// If `self` is `Q_A_B` (A→B) and `next` is `Q_B_C`, returns `Q_A_C = Q_B_C ⊗ Q_A_B`,
    /// whose matrix is `T_B_C · T_A_B`.
    pub fn then(&self, next: &LeftQuaternion) -> Self {
        Self(next.0 * self.0)
    }

    /// Components in this frame of a vector given in parent components: `T · v`.
    pub fn transform(&self, v_parent: &Vector3) -> Vector3 {
        self.0.transform_vector(v_parent)
    }

    /// Components in the parent frame of a vector given in this frame: `Tᵀ · v`.
    pub fn transform_transpose(&self, v_this: &Vector3) -> Vector3 {
        self.0.inverse_transform_vector(v_this)
    }

    /// Time derivative of the quaternion components for angular velocity `omega_this`
    /// (rad/s, of this frame relative to the parent, in this frame's axes):
    /// `Q̇ = [0, −½ω] ⊗ Q` (JEOD left-quaternion kinematics, `docs/conventions.md`).
    pub fn derivative(&self, omega_this: &Vector3) -> [f64; 4] {
        let half_omega = Quaternion::new(0.0, -0.5 * omega_this.x, -0.5 * omega_this.y, -0.5 * omega_this.z);
        let d = half_omega * self.0.quaternion();
        [d.w, d.i, d.j, d.k]
    }

    /// Rotation angle (rad, in [0, π]) between two attitudes, sign-independent: the angle of
    /// `T_other · T_selfᵀ`. Use this, not component differences, to compare attitudes.
    pub fn angle_to(&self, other: &LeftQuaternion) -> f64 {
        self.0.angle_to(&other.0)
    }
}

/// Checks that `t` is a proper rotation: finite, `max |T Tᵀ − I| ≤ ORTHONORMAL_TOLERANCE`, and
/// `det T > 0`.
pub fn validate_transformation_matrix(t: &Matrix3, what: impl Fn() -> String) -> Result<()> {
    Error::check_finite(&what, t.as_slice())?;
    let deviation = (t * t.transpose() - Matrix3::identity()).abs().max();
    if deviation > ORTHONORMAL_TOLERANCE {
        return Err(Error::NotOrthonormal {
            what: what(),
            deviation,
            tolerance: ORTHONORMAL_TOLERANCE,
        });
    }
    let determinant = t.determinant();
    if determinant < 0.0 {
        return Err(Error::NotProperRotation {
            what: what(),
            determinant,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn w() -> String {
        "test quaternion".into()
    }

    /// `docs/conventions.md`: a frame turned +90° about its parent's z axis has
    /// Q = [cos 45°, 0, 0, −sin 45°] and maps the parent's x axis onto its own −y axis.
    #[test]
    fn plus_90_about_z_has_negative_vector_part_and_maps_x_to_minus_y() {
        let q = LeftQuaternion::from_axis_angle(Vector3::z(), FRAC_PI_2, w).unwrap();
        let c = std::f64::consts::FRAC_PI_4.cos();
        let expected = [c, 0.0, 0.0, -c];
        for (got, want) in q.to_scalar_first().iter().zip(expected) {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        let x_in_this = q.matrix() * Vector3::x();
        assert!((x_in_this - (-Vector3::y())).norm() < 1e-15);
        // The transformation via the quaternion agrees with the matrix.
        assert!((q.transform(&Vector3::x()) + Vector3::y()).norm() < 1e-15);
        // Rows of T are this frame's axes in parent components: this x = parent y.
        assert!((q.matrix().row(0).transpose() - Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn right_quaternion_is_the_conjugate() {
        let q = LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, 3.0), 0.7, w).unwrap();
        let r = q.to_right_scalar_first();
        let l = q.to_scalar_first();
        assert_eq!(r, [l[0], -l[1], -l[2], -l[3]]);
        let back = LeftQuaternion::from_right_scalar_first(r, w).unwrap();
        assert!(back.angle_to(&q) < 1e-15);
        // The right quaternion's Hamilton matrix is T transposed.
        let right_matrix = LeftQuaternion::from_scalar_first(r, w).unwrap().matrix();
        assert!((right_matrix - q.matrix().transpose()).abs().max() < 1e-15);
    }

    #[test]
    fn then_composes_transformations_in_order() {
        let q_ab = LeftQuaternion::from_axis_angle(Vector3::z(), 0.3, w).unwrap();
        let q_bc = LeftQuaternion::from_axis_angle(Vector3::x(), -1.1, w).unwrap();
        let q_ac = q_ab.then(&q_bc);
        assert!((q_ac.matrix() - q_bc.matrix() * q_ab.matrix()).abs().max() < 1e-15);
    }

    #[test]
    fn non_unit_quaternion_is_rejected_with_its_norm() {
        let err = LeftQuaternion::from_scalar_first([1.0, 0.1, 0.0, 0.0], w).unwrap_err();
        match err {
            Error::NotUnitQuaternion { what, norm, .. } => {
                assert_eq!(what, "test quaternion");
                assert!((norm - 1.01f64.sqrt()).abs() < 1e-15);
            }
            other => panic!("wrong error {other:?}"),
        }
        assert!(matches!(
            LeftQuaternion::from_scalar_first([f64::NAN, 0.0, 0.0, 0.0], w),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            LeftQuaternion::from_unnormalized([0.0; 4], w),
            Err(Error::InvalidValue { .. })
        ));
    }

    #[test]
    fn non_orthonormal_and_reflection_matrices_are_rejected() {
        let mut m = Matrix3::identity();
        m[(0, 1)] = 1e-6;
        assert!(matches!(
            LeftQuaternion::from_matrix(&m, w),
            Err(Error::NotOrthonormal { .. })
        ));
        let reflection = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
        assert!(matches!(
            LeftQuaternion::from_matrix(&reflection, w),
            Err(Error::NotProperRotation { .. })
        ));
        let mut inf = Matrix3::identity();
        inf[(2, 2)] = f64::INFINITY;
        assert!(matches!(
            LeftQuaternion::from_matrix(&inf, w),
            Err(Error::NonFinite { .. })
        ));
    }

    /// The derivative formula against a centred finite difference along a constant-rate
    /// rotation T(t) = E(u, |ω| t)·T0 (whose body-axis rate is the constant ω = |ω|u).
    /// Truncation error of the centred difference is h²/6·|d³Q/dt³| ≤ h²/6·(|ω|/2)³ = 3.6e-10
    /// for h = 1e-4 s, |ω| = 1.2 rad/s; round-off is ~1e-16/h = 1e-12: tolerance 4e-10.
    #[test]
    fn derivative_matches_finite_difference() {
        let axis = Vector3::new(0.2, -0.5, 0.8).normalize();
        let rate = 1.2;
        let omega = axis * rate;
        let q0 = LeftQuaternion::from_axis_angle(Vector3::new(1.0, 1.0, 0.0), 0.4, w).unwrap();
        let at = |t: f64| q0.then(&LeftQuaternion::from_axis_angle(axis, rate * t, w).unwrap());
        let h = 1e-4;
        let t = 0.37;
        let (qp, qm) = (at(t + h).to_scalar_first(), at(t - h).to_scalar_first());
        let analytic = at(t).derivative(&omega);
        for k in 0..4 {
            let fd = (qp[k] - qm[k]) / (2.0 * h);
            assert!(
                (fd - analytic[k]).abs() < 4e-10,
                "component {k}: {fd} vs {}",
                analytic[k]
            );
        }
    }
}
