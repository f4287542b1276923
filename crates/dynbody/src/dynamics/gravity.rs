//! The World-wide gravity hook of the equations of motion: empty space, a uniform field, or
//! a point mass at the integration frame's origin, each with its gradient (for eq. 3.35).
//! The planets' gravity (ephemerides, spherical harmonics, the apparent acceleration of
//! moving integration frames) is `env`'s, added per body through its gravity controls.

use serde::{Deserialize, Serialize};

use crate::math::{Matrix3, Vector3};

/// Apparent gravitational acceleration in the integration frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum GravityField {
    /// Empty space.
    #[default]
    None,
    /// The same acceleration everywhere (m/s², integration-frame axes).
    Uniform(Vector3),
    /// A point mass of gravitational parameter `mu` (m³/s²) at the integration frame's origin.
    PointMass {
        /// GM, m³/s².
        mu: f64,
    },
}

impl GravityField {
    /// Acceleration (m/s²) at `r` (m, integration frame).
    pub fn acceleration(&self, r: &Vector3) -> Vector3 {
        match *self {
            GravityField::None => Vector3::zeros(),
            GravityField::Uniform(g) => g,
            GravityField::PointMass { mu } => {
                let d2 = r.norm_squared();
                if d2 > 0.0 {
                    -r * (mu / (d2 * d2.sqrt()))
                } else {
                    Vector3::zeros()
                }
            }
        }
    }

    /// Gradient ∂a/∂r (1/s²) at `r`: zero, or `μ/|r|³ (3 r̂ r̂ᵀ − E)` for a point mass.
    pub fn gradient(&self, r: &Vector3) -> Matrix3 {
        match *self {
            GravityField::None | GravityField::Uniform(_) => Matrix3::zeros(),
            GravityField::PointMass { mu } => {
                let d = r.norm();
                if d > 0.0 {
                    let u = r / d;
                    (u * u.transpose() * 3.0 - Matrix3::identity()) * (mu / (d * d * d))
                } else {
                    Matrix3::zeros()
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The gradient against centred finite differences of the acceleration. At r = 7e6 m,
    /// |a| ≈ 8 m/s² and |∇a| ≈ 1.2e-6 s⁻². With h = 10 m: round-off ε|a|/h ≈ 2e-16 s⁻²
    /// (2e-10 relative), truncation h²/6·|∂³a| ≈ h²·4μ/r⁵ ≈ 1e-18 s⁻²: tolerance 1e-8 relative.
    #[test]
    fn point_mass_gradient_matches_finite_differences() {
        let g = GravityField::PointMass { mu: 3.986004418e14 };
        let r = Vector3::new(6.0e6, -2.5e6, 1.2e6);
        let grad = g.gradient(&r);
        let h = 10.0;
        for k in 0..3 {
            let mut dr = Vector3::zeros();
            dr[k] = h;
            let fd = (g.acceleration(&(r + dr)) - g.acceleration(&(r - dr))) / (2.0 * h);
            let col = grad.column(k);
            assert!(
                (fd - col).amax() < 1e-8 * grad.amax(),
                "column {k}: {:e}",
                (fd - col).amax() / grad.amax()
            );
        }
        assert_eq!(GravityField::None.acceleration(&r), Vector3::zeros());
    }
}
