//! Validated inertia tensors (kg·m²).
//!
//! The tensor is stored in *tensor form*: diagonal elements are the moments of inertia
//! `I_xx = ∫(y² + z²) dm`, off-diagonal elements are the **negated** products of inertia,
//! `I_xy = −∫x·y dm` (docs/conventions.md). An `InertiaTensor` is always symmetric, positive
//! definite and satisfies the triangle inequality on its principal moments; the rules are
//! checked once, at construction.

use nalgebra::SymmetricEigen;
use serde::{Deserialize, Serialize};

use super::{Matrix3, Vector3};
use crate::error::{Error, InertiaRule, Result};

/// Relative tolerance of the symmetry and triangle-inequality checks, against the largest
/// element (symmetry) or the trace (triangle inequality). Large enough to accept tensors
/// that went through a few rotations and shifts in f64 (errors ~1e-15 relative), small enough
/// to reject a typo.
pub const INERTIA_RELATIVE_TOLERANCE: f64 = 1e-10;

/// A symmetric, positive-definite inertia tensor (kg·m²) about a stated point in stated axes
/// (the owner says which; see docs/conventions.md for the product-of-inertia sign).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InertiaTensor(Matrix3);

impl InertiaTensor {
    /// Validates `matrix` (tensor form) and returns its symmetric part.
    pub fn new(matrix: Matrix3, what: impl Fn() -> String) -> Result<Self> {
        Self::checked(matrix, what, true)
    }

    /// As [`Self::new`] without the triangle inequality: symmetric and positive definite,
    /// but principal moments that no mass distribution has are accepted (to port inputs such
    /// as JEOD's Apollo example, 1e5, 2e5, 4e5 slug·ft²; `allow_nonphysical_inertia`).
    pub fn new_allowing_nonphysical(matrix: Matrix3, what: impl Fn() -> String) -> Result<Self> {
        Self::checked(matrix, what, false)
    }

    /// [`Self::new`] or [`Self::new_allowing_nonphysical`].
    pub fn with_triangle_check(matrix: Matrix3, what: impl Fn() -> String, triangle: bool) -> Result<Self> {
        Self::checked(matrix, what, triangle)
    }

    fn checked(matrix: Matrix3, what: impl Fn() -> String, triangle: bool) -> Result<Self> {
        Error::check_finite(&what, matrix.as_slice())?;
        let scale = matrix.abs().max();
        let asymmetry = (matrix - matrix.transpose()).abs().max();
        if asymmetry > INERTIA_RELATIVE_TOLERANCE * scale {
            return Err(Error::InvalidInertia {
                what: what(),
                rule: InertiaRule::Symmetric,
            });
        }
        let symmetric = (matrix + matrix.transpose()) * 0.5;
        let moments = SymmetricEigen::new(symmetric).eigenvalues;
        if moments.min() <= 0.0 {
            return Err(Error::InvalidInertia {
                what: what(),
                rule: InertiaRule::PositiveDefinite,
            });
        }
        let trace = moments.sum();
        for n in (0..3).filter(|_| triangle) {
            let others = trace - moments[n];
            if moments[n] - others > INERTIA_RELATIVE_TOLERANCE * trace {
                return Err(Error::InvalidInertia {
                    what: what(),
                    rule: InertiaRule::TriangleInequality,
                });
            }
        }
        Ok(Self(symmetric))
    }

    /// From principal moments (kg·m²) and the transformation `T_principal_axes` from the
    /// axes the tensor is wanted in to the principal axes: `I = Tᵀ · diag(moments) · T`.
    pub fn from_principal(
        moments: [f64; 3],
        t_axes_principal: &Matrix3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        Error::check_finite(&what, &moments)?;
        super::validate_transformation_matrix(t_axes_principal, &what)?;
        let diagonal = Matrix3::from_diagonal(&Vector3::from(moments));
        Self::new(t_axes_principal.transpose() * diagonal * t_axes_principal, what)
    }

    /// From the six independent elements: moments `[I_xx, I_yy, I_zz]` and **products**
    /// `[P_xy, P_xz, P_yz]` with `P_xy = +∫x·y dm` (the tensor holds `−P`).
    pub fn from_moments_and_products(
        moments: [f64; 3],
        products: [f64; 3],
        what: impl Fn() -> String,
    ) -> Result<Self> {
        let [ixx, iyy, izz] = moments;
        let [pxy, pxz, pyz] = products;
        let m = Matrix3::new(ixx, -pxy, -pxz, -pxy, iyy, -pyz, -pxz, -pyz, izz);
        Self::new(m, what)
    }

    /// The inverse tensor (1/(kg·m²)), by nalgebra's closed-form 3×3 inverse (cofactors over
    /// the determinant; a Cholesky inverse cost 4× more in the composite benchmark) of the
    /// tensor scaled by its largest element `s`: `I⁻¹ = (I/s)⁻¹ / s`. Unscaled, the
    /// determinant (the cube of the moments) under- or overflows for moments beyond about
    /// 1e±102 kg·m² and the cofactor formula gives zeros or NaN; scaled, its elements are of
    /// order one. The tensor is positive definite by construction, so the determinant is
    /// positive; the zero fallback is unreachable and only keeps this function panic-free.
    pub fn inverse(&self) -> Matrix3 {
        let scale = self.0.amax();
        let inverse = (self.0 / scale).try_inverse().unwrap_or_else(Matrix3::zeros) / scale;
        (inverse + inverse.transpose()) * 0.5
    }

    /// A tensor known to be valid because it was built from valid tensors by rotations and
    /// parallel-axis additions (composite properties); symmetrized, not re-checked.
    pub(crate) fn from_valid_sum(matrix: Matrix3) -> Self {
        Self((matrix + matrix.transpose()) * 0.5)
    }

    /// The tensor (kg·m², tensor form).
    pub fn matrix(&self) -> &Matrix3 {
        &self.0
    }

    /// Principal moments (kg·m²), ascending.
    pub fn principal_moments(&self) -> [f64; 3] {
        let mut m: Vec<f64> = SymmetricEigen::new(self.0).eigenvalues.iter().copied().collect();
        m.sort_by(f64::total_cmp);
        [m[0], m[1], m[2]]
    }

    /// The same tensor in other axes: with `t_old_new` mapping old-axis components to new,
    /// `I_new = T · I_old · Tᵀ` (the point it is about is unchanged).
    pub fn in_axes(&self, t_old_new: &Matrix3) -> Self {
        let rotated = t_old_new * self.0 * t_old_new.transpose();
        Self((rotated + rotated.transpose()) * 0.5)
    }

    /// Parallel-axis theorem, away from the centre of mass: `self` is about the CoM of a body
    /// of `mass` (kg, finite and > 0); `offset` (m, same axes, finite) is the vector between
    /// the CoM and a point P (its sign does not matter). Returns the inertia about P:
    /// `I_P = I_cm + m·(|d|²·E − d·dᵀ)`.
    pub fn shifted_from_center_of_mass(
        &self,
        mass: f64,
        offset: &Vector3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        check_shift_inputs(mass, offset, &what)?;
        Ok(Self(self.0 + parallel_axis_term(mass, offset)))
    }

    /// Parallel-axis theorem, towards the centre of mass: `self` is about a point P; the CoM
    /// of the body of `mass` (kg) is at `offset` from P. Returns the inertia about the CoM,
    /// `I_cm = I_P − m·(|d|²·E − d·dᵀ)`, validated (subtracting too much is an error).
    pub fn shifted_to_center_of_mass(
        &self,
        mass: f64,
        offset: &Vector3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        check_shift_inputs(mass, offset, &what)?;
        Self::new(self.0 - parallel_axis_term(mass, offset), what)
    }
}

fn check_shift_inputs(mass: f64, offset: &Vector3, what: impl Fn() -> String) -> Result<()> {
    Error::check_finite(|| format!("{} mass", what()), &[mass])?;
    Error::check_finite(|| format!("{} offset", what()), offset.as_slice())?;
    if mass <= 0.0 {
        return Err(Error::InvalidValue {
            what: format!("{} mass", what()),
            rule: format!("must be positive (kg), got {mass}"),
        });
    }
    Ok(())
}

/// `m·(|d|²·E − d·dᵀ)`: the inertia (kg·m²) of a point mass `m` at `d` about the origin.
pub(crate) fn parallel_axis_term(mass: f64, offset: &Vector3) -> Matrix3 {
    (Matrix3::identity() * offset.norm_squared() - offset * offset.transpose()) * mass
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w() -> String {
        "test body".into()
    }

    #[test]
    fn each_rule_is_enforced() {
        let asym = Matrix3::new(2.0, 0.1, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0);
        assert_eq!(
            InertiaTensor::new(asym, w),
            Err(Error::InvalidInertia {
                what: "test body".into(),
                rule: InertiaRule::Symmetric
            })
        );
        let indefinite = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -0.5));
        assert!(matches!(
            InertiaTensor::new(indefinite, w),
            Err(Error::InvalidInertia {
                rule: InertiaRule::PositiveDefinite,
                ..
            })
        ));
        let triangle = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0));
        assert!(matches!(
            InertiaTensor::new(triangle, w),
            Err(Error::InvalidInertia {
                rule: InertiaRule::TriangleInequality,
                ..
            })
        ));
        // A thin plate lies exactly on the triangle-inequality boundary and is accepted.
        assert!(InertiaTensor::new(Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)), w).is_ok());
        let mut nan = Matrix3::identity();
        nan[(1, 2)] = f64::NAN;
        assert!(matches!(InertiaTensor::new(nan, w), Err(Error::NonFinite { .. })));
    }

    /// The inverse is the inverse, and symmetric, even for an ill-conditioned tensor.
    #[test]
    fn inverse_is_consistent() {
        let t = crate::math::EulerSequence::YawPitchRoll.to_matrix([0.3, 0.2, 0.1]);
        for moments in [[3.0, 4.0, 5.0], [1e-3, 1e4, 1e4]] {
            let i = InertiaTensor::from_principal(moments, &t, w).unwrap();
            let inv = i.inverse();
            assert_eq!(inv, inv.transpose());
            // Relative residual ~ condition number (1e7) × ε ≈ 2e-9 in the worst case.
            assert!((i.matrix() * inv - Matrix3::identity()).amax() < 1e-8);
        }
    }

    /// Moments beyond 1e±102 kg·m² overflow or underflow the unscaled determinant (its cube);
    /// the scaled inverse is still the inverse: for a diagonal tensor 1/moment to a few ulps
    /// (the scaling by the largest element is a multiplication by a power-of-two multiple, so
    /// the only round-off is that of the 3×3 inverse of moments of order one: 4ε).
    #[test]
    fn inverse_of_extreme_tensors() {
        for scale in [1e-300, 1e-120, 1e150, 1e300] {
            let moments = Vector3::new(2.0, 3.0, 4.0) * scale;
            let i = InertiaTensor::new(Matrix3::from_diagonal(&moments), w).unwrap();
            let inv = i.inverse();
            for k in 0..3 {
                let expected = 1.0 / moments[k];
                assert!(
                    (inv[(k, k)] - expected).abs() <= 4.0 * f64::EPSILON * expected,
                    "{scale}: {inv}"
                );
            }
            assert!((i.matrix() * inv - Matrix3::identity()).amax() < 1e-15);
        }
    }

    #[test]
    fn products_are_negated_in_the_tensor() {
        let i = InertiaTensor::from_moments_and_products([3.0, 4.0, 5.0], [0.1, 0.2, 0.3], w).unwrap();
        assert_eq!(i.matrix()[(0, 1)], -0.1);
        assert_eq!(i.matrix()[(2, 0)], -0.2);
        assert_eq!(i.matrix()[(1, 2)], -0.3);
    }

    /// A point mass m at d about the origin: the tensor-form definition written out.
    #[test]
    fn parallel_axis_term_is_a_point_mass_inertia() {
        let (m, d) = (2.0, Vector3::new(1.0, 2.0, 3.0));
        let t = parallel_axis_term(m, &d);
        assert_eq!(t[(0, 0)], m * (d.y * d.y + d.z * d.z));
        assert_eq!(t[(0, 1)], -m * d.x * d.y);
        assert_eq!(t[(1, 2)], -m * d.y * d.z);
    }

    #[test]
    fn shift_round_trip_and_rotation_keep_principal_moments() {
        let i = InertiaTensor::from_moments_and_products([3.0, 4.0, 5.0], [0.1, 0.2, 0.3], w).unwrap();
        let d = Vector3::new(0.5, -1.0, 2.0);
        let back = i
            .shifted_from_center_of_mass(7.0, &d, w)
            .unwrap()
            .shifted_to_center_of_mass(7.0, &d, w)
            .unwrap();
        assert!(matches!(
            i.shifted_from_center_of_mass(0.0, &d, w),
            Err(Error::InvalidValue { .. })
        ));
        assert!(matches!(
            i.shifted_from_center_of_mass(f64::NAN, &d, w),
            Err(Error::NonFinite { .. })
        ));
        assert!((back.matrix() - i.matrix()).abs().max() < 1e-13);
        let t = crate::math::EulerSequence::YawPitchRoll.to_matrix([0.4, 0.9, -2.0]);
        let (a, b) = (i.principal_moments(), i.in_axes(&t).principal_moments());
        for n in 0..3 {
            assert!((a[n] - b[n]).abs() < 1e-14 * a[2]);
        }
        // Shifting too far towards the CoM leaves an invalid tensor: an error, not a result.
        assert!(i.shifted_to_center_of_mass(7.0, &d, w).is_err());
    }

    #[test]
    fn from_principal_rotates_the_diagonal() {
        let t = crate::math::EulerSequence::RollPitchYaw.to_matrix([0.1, 0.2, 0.3]);
        let i = InertiaTensor::from_principal([1.0, 2.0, 2.5], &t, w).unwrap();
        // The principal axes (rows of T) are eigenvectors with the given moments.
        for (n, moment) in [1.0, 2.0, 2.5].into_iter().enumerate() {
            let axis = t.row(n).transpose();
            assert!((i.matrix() * axis - axis * moment).norm() < 1e-14);
        }
    }
}
