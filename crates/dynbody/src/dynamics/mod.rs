//! Equations of motion of a root body and vehicle-point accelerations (spec §3.3.4 eqs.
//! 3.13–3.19, §3.4.14–3.4.15, §3.3.7 eqs. 3.28–3.36; DynBody_6.3, _6.4, _8.2).
//!
//! One form covers both integrated frames. Let X be the integrated frame (the composite
//! body frame B, or the structural frame S of a structure-integrated body), `T_IX` its
//! attitude in the integration frame I, ω its angular velocity in X axes, `c` the composite
//! CoM relative to X's origin in X axes (0 for B), `I_X` the composite inertia about the CoM
//! in X axes, and `F_X`, `τ_X` the total external force and torque about the CoM in X axes
//! (`T_SX` applied to the structural totals, eqs. 3.9 and 3.12). Then
//! - ω̇ = I_X⁻¹ (τ_X − ω × I_X ω)                                    (eqs. 3.15–3.19)
//! - a_cm = T_IXᵀ F_X / m + g(r_cm)                                  (eqs. 3.13–3.14)
//! - a_X = a_cm − T_IXᵀ (ω̇ × c + ω × (ω × c))                        (§3.4.15)
//!
//! where g is the apparent gravitational acceleration in the integration frame.

mod gravity;
mod point;

pub use gravity::GravityField;
pub use point::FrameDerivatives;

use serde::{Deserialize, Serialize};

use crate::math::{Matrix3, Vector3};

/// Everything about one root body that stays constant over a time step: mass properties
/// and the collected loads in integrated-frame axes (loads are set between steps).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigidBodyModel {
    /// Composite mass, kg.
    pub mass: f64,
    /// Composite inertia about the composite CoM in X axes, kg·m².
    pub inertia: Matrix3,
    /// Its inverse, 1/(kg·m²).
    pub inverse_inertia: Matrix3,
    /// Total external force in X axes, N.
    pub force: Vector3,
    /// Total external torque about the composite CoM in X axes, N·m.
    pub torque: Vector3,
    /// Composite CoM relative to X's origin, X axes, m (zero for composite-integrated).
    pub center_of_mass: Vector3,
    /// Apparent gravity in the integration frame.
    pub gravity: GravityField,
    /// Translational dynamics on (off: zero acceleration).
    pub translational: bool,
    /// Rotational dynamics on (off: zero angular acceleration).
    pub rotational: bool,
}

/// Accelerations of the integrated frame at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Accelerations {
    /// Acceleration of X's origin relative to the integration frame, m/s², integration-frame axes.
    pub linear: Vector3,
    /// Angular acceleration of X, rad/s², X axes.
    pub angular: Vector3,
    /// Non-gravitational acceleration of the composite CoM, m/s², integration-frame axes (eq. 3.13).
    pub non_gravitational_at_com: Vector3,
    /// Apparent gravitational acceleration at the composite CoM, m/s², integration-frame axes.
    pub gravitational_at_com: Vector3,
}

/// Terms from the environment at one instant, added to the model's own: apparent gravity at
/// the composite CoM (m/s², integration-frame axes) and gravity-gradient torque about the
/// composite CoM (N·m, X axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnvironmentTerms {
    /// Apparent gravitational acceleration of the composite CoM, m/s², integration-frame axes.
    pub gravity: Vector3,
    /// Extra torque about the composite CoM (gravity gradient, load models), N·m, X axes.
    pub torque: Vector3,
    /// Extra force (load models evaluated at the stage), N, X axes.
    pub force: Vector3,
}

impl RigidBodyModel {
    /// Position of the composite CoM (m, integration frame) when X's origin is at `r` with
    /// attitude `t_ix`.
    #[inline]
    pub fn center_of_mass_position(&self, r: &Vector3, t_ix: &Matrix3) -> Vector3 {
        if self.center_of_mass == Vector3::zeros() {
            *r
        } else {
            r + t_ix.tr_mul(&self.center_of_mass)
        }
    }

    /// The accelerations at position `r` (m, of X's origin in the integration frame),
    /// attitude `t_ix`, angular velocity `omega` (rad/s, X axes), with the model's gravity
    /// hook only.
    #[inline]
    pub fn accelerations(&self, r: &Vector3, t_ix: &Matrix3, omega: &Vector3) -> Accelerations {
        self.accelerations_with(r, t_ix, omega, &EnvironmentTerms::default())
    }

    /// [`Self::accelerations`] with environment terms added (gravity at the CoM to the hook's,
    /// torque to the collected torque).
    #[inline]
    pub fn accelerations_with(
        &self,
        r: &Vector3,
        t_ix: &Matrix3,
        omega: &Vector3,
        environment: &EnvironmentTerms,
    ) -> Accelerations {
        let angular = if self.rotational {
            self.inverse_inertia * (self.torque + environment.torque - omega.cross(&(self.inertia * omega)))
        } else {
            Vector3::zeros()
        };
        if !self.translational {
            return Accelerations {
                angular,
                ..Default::default()
            };
        }
        let c = &self.center_of_mass;
        let non_gravitational_at_com = t_ix.tr_mul(&(self.force + environment.force)) / self.mass;
        // A composite-integrated body has c = 0: no rigid-body terms, gravity at X's origin.
        let at_origin = *c == Vector3::zeros();
        let hook = match self.gravity {
            GravityField::None => Vector3::zeros(),
            g if at_origin => g.acceleration(r),
            g => g.acceleration(&(r + t_ix.tr_mul(c))),
        };
        let gravitational_at_com = hook + environment.gravity;
        let mut linear = non_gravitational_at_com + gravitational_at_com;
        if !at_origin {
            linear -= t_ix.tr_mul(&(angular.cross(c) + omega.cross(&omega.cross(c))));
        }
        Accelerations {
            linear,
            angular,
            non_gravitational_at_com,
            gravitational_at_com,
        }
    }
}
