//! Reaction wheels: momentum devices whose angular momentum is integrated with the state and
//! enters the rotational equations of motion of the body they sit on (and of the composite
//! when that body is attached).
//!
//! A wheel spins about a unit axis â (structural frame) with spin inertia J about it. Its
//! integrated state is its spin angular momentum `h = J (Ω + â·ω)` (Ω its speed relative to
//! the body, ω the body's angular velocity); the motor torque τ on the wheel makes
//! `ḣ = τ` and acts on the body as `−τ â`. The body's given inertia includes the wheels
//! (rotor masses and inertias), so with `I' = I − Σ J â âᵀ` the total angular momentum is
//! `H = I' ω + Σ h â` and Euler's equation becomes (Markley & Crassidis, *Fundamentals of
//! Spacecraft Attitude Determination and Control*, 2014, §3.3.5.2)
//! `I' ω̇ = τ_ext − ω × H − Σ τ â`.
//! The commanded torque is clamped to the wheel's torque limit, and a wheel at its speed
//! limit takes no torque that would spin it faster.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::Vector3;

/// A reaction wheel's fixed parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReactionWheel {
    /// Spin axis, unit, structural frame.
    pub axis: Vector3,
    /// Spin inertia J about the axis, kg·m² (> 0).
    pub spin_inertia: f64,
    /// Largest motor torque magnitude, N·m (> 0; infinite: none).
    pub max_torque: f64,
    /// Largest speed magnitude relative to the body, rad/s (> 0; infinite: none).
    pub max_speed: f64,
}

impl ReactionWheel {
    /// Checks the parameters (a typed error naming `what` and the rule).
    pub fn validate(&self, what: &str) -> Result<()> {
        let invalid = |rule: String| Error::InvalidValue {
            what: what.to_string(),
            rule,
        };
        super::checks::unit(what, "the ", "axis", &self.axis)?;
        if !(self.spin_inertia.is_finite() && self.spin_inertia > 0.0) {
            return Err(invalid(format!(
                "the spin inertia must be finite and > 0 kg·m² (got {})",
                self.spin_inertia
            )));
        }
        for (name, value) in [("max_torque", self.max_torque), ("max_speed", self.max_speed)] {
            if value.is_nan() || value <= 0.0 {
                return Err(invalid(format!("{name} must be > 0 (got {value})")));
            }
        }
        Ok(())
    }

    /// The motor torque (N·m) the wheel takes for `command` at speed `speed` (rad/s relative
    /// to the body): clamped to ±`max_torque`, and zero when at the speed limit and the
    /// torque would spin it faster.
    #[inline]
    pub fn applied_torque(&self, command: f64, speed: f64) -> f64 {
        let torque = command.clamp(-self.max_torque, self.max_torque);
        if speed.abs() >= self.max_speed && torque * speed > 0.0 {
            0.0
        } else {
            torque
        }
    }
}

/// One wheel of a body: its name, parameters, spin momentum and torque command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelEntry {
    /// Unique among the body's wheels.
    pub name: String,
    /// Parameters.
    pub wheel: ReactionWheel,
    /// Spin angular momentum `h = J (Ω + â·ω)`, N·m·s (integrated).
    pub momentum: f64,
    /// Commanded motor torque, N·m (held until changed).
    pub command: f64,
}
