//! The choice of integration method (plain data: a scenario or a user names it).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A fixed-step integration method for the state of a body's integrated frame.
///
/// Every method advances the state from `t` to `t + h` for a step `h` chosen by the caller;
/// time itself is advanced by the caller, separately from the state (spec §3.2.7). See the
/// [module documentation](super) for the equations each method integrates.
///
/// | kind | family | derivative evaluations per step | global order |
/// |---|---|---|---|
/// | `Euler` | explicit Runge–Kutta | 1 | 1 |
/// | `SymplecticEuler` | kick–drift splitting | 1 | 1 |
/// | `Rk2Heun` | explicit Runge–Kutta | 2 | 2 |
/// | `Rk2Midpoint` | explicit Runge–Kutta | 2 | 2 |
/// | `Rk4` | explicit Runge–Kutta | 4 | 4 |
/// | `Rkf45` | Runge–Kutta–Fehlberg 4(5), 5th-order solution propagated | 6 | 5 |
/// | `Rkf78` | Runge–Kutta–Fehlberg 7(8), 8th-order solution propagated | 13 | 8 |
/// | `Abm4` | Adams–Bashforth–Moulton PECE (multistep) | 2 (4 while starting) | 4 |
/// | `VelocityVerlet` | kick–drift–kick splitting | 2 | 2 |
/// | `Beeman` | Beeman predictor–corrector (multistep) | 2 | 2 |
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorKind {
    /// Explicit (forward) Euler: `y₁ = y₀ + h f(t₀, y₀)`.
    Euler,
    /// Symplectic Euler, kick then drift: velocities first with the accelerations at the
    /// start, then positions (and the attitude, by the exact exponential map) with the new
    /// velocities.
    SymplecticEuler,
    /// Heun's method (explicit trapezoidal rule), two stages.
    Rk2Heun,
    /// Explicit midpoint rule, two stages.
    Rk2Midpoint,
    /// The classical fourth-order Runge–Kutta method.
    Rk4,
    /// Fehlberg's 4(5) pair (NASA TR R-315, 1969) at fixed step, propagating the
    /// fifth-order solution (local extrapolation).
    Rkf45,
    /// Fehlberg's 7(8) pair (NASA TR R-287, 1968) at fixed step, propagating the
    /// eighth-order solution (local extrapolation).
    Rkf78,
    /// Fourth-order Adams–Bashforth predictor with fourth-order Adams–Moulton corrector
    /// (PECE), started by RK4 steps.
    Abm4,
    /// Velocity Verlet (kick–drift–kick), with an Euler predictor for the velocity at which
    /// velocity-dependent accelerations are evaluated at the end of the step.
    VelocityVerlet,
    /// Beeman's method in its predictor–corrector form, started by a velocity-Verlet step.
    Beeman,
}

impl IntegratorKind {
    /// Every kind, in declaration order.
    pub const ALL: [IntegratorKind; 10] = [
        IntegratorKind::Euler,
        IntegratorKind::SymplecticEuler,
        IntegratorKind::Rk2Heun,
        IntegratorKind::Rk2Midpoint,
        IntegratorKind::Rk4,
        IntegratorKind::Rkf45,
        IntegratorKind::Rkf78,
        IntegratorKind::Abm4,
        IntegratorKind::VelocityVerlet,
        IntegratorKind::Beeman,
    ];

    /// The name used in scenarios and by `FromStr`: `"euler"`, `"symplectic_euler"`,
    /// `"rk2_heun"`, `"rk2_midpoint"`, `"rk4"`, `"rkf45"`, `"rkf78"`, `"abm4"`,
    /// `"velocity_verlet"`, `"beeman"` (the same strings serde uses).
    pub const fn name(self) -> &'static str {
        match self {
            IntegratorKind::Euler => "euler",
            IntegratorKind::SymplecticEuler => "symplectic_euler",
            IntegratorKind::Rk2Heun => "rk2_heun",
            IntegratorKind::Rk2Midpoint => "rk2_midpoint",
            IntegratorKind::Rk4 => "rk4",
            IntegratorKind::Rkf45 => "rkf45",
            IntegratorKind::Rkf78 => "rkf78",
            IntegratorKind::Abm4 => "abm4",
            IntegratorKind::VelocityVerlet => "velocity_verlet",
            IntegratorKind::Beeman => "beeman",
        }
    }

    /// The theoretical global order `p` of the method as used here (fixed step): the global
    /// error at a fixed end time is `O(hᵖ)` for smooth dynamics. For velocity-dependent
    /// accelerations the splitting methods keep this order thanks to the predictors
    /// described in the module documentation.
    pub const fn order(self) -> u32 {
        match self {
            IntegratorKind::Euler | IntegratorKind::SymplecticEuler => 1,
            IntegratorKind::Rk2Heun
            | IntegratorKind::Rk2Midpoint
            | IntegratorKind::VelocityVerlet
            | IntegratorKind::Beeman => 2,
            IntegratorKind::Rk4 | IntegratorKind::Abm4 => 4,
            IntegratorKind::Rkf45 => 5,
            IntegratorKind::Rkf78 => 8,
        }
    }

    /// Whether the method keeps a history of past derivatives (`Abm4`, `Beeman`), which
    /// [`Integrator::reset`](super::Integrator::reset) discards.
    pub const fn is_multistep(self) -> bool {
        matches!(self, IntegratorKind::Abm4 | IntegratorKind::Beeman)
    }
}

/// How the Runge–Kutta kinds (`Euler`, `Rk2Heun`, `Rk2Midpoint`, `Rk4`, `Rkf45`, `Rkf78`)
/// integrate the attitude.
///
/// The other kinds are not affected: the splitting methods (`SymplecticEuler`,
/// `VelocityVerlet`, `Beeman`) always turn the attitude by the exact exponential map, and
/// `Abm4` (a multistep method, with its RK4 starter) integrates the quaternion components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AttitudeIntegration {
    /// On the rotation group (Runge–Kutta–Munthe-Kaas, see `integ::runge_kutta`): the stage
    /// attitudes are rotations of the start attitude, the method keeps its order, and a
    /// body spinning at a constant rate keeps its exact attitude (to round-off), as JEOD's
    /// rotational integration does. The default.
    #[default]
    LieGroup,
    /// The four quaternion components integrated like any other component and normalized
    /// after the step (the classical scheme; same order, but a steady lag at a constant
    /// rate: 5.2e-12 rad/s at ω = 1 rad/s, h = 0.01 s with RK4).
    Components,
}

crate::error::named_choices!(AttitudeIntegration, "attitude integration", {
    LieGroup => "lie_group",
    Components => "components",
});

impl FromStr for AttitudeIntegration {
    type Err = Error;

    /// [`AttitudeIntegration::from_name`].
    fn from_str(s: &str) -> Result<Self> {
        Self::from_name(s)
    }
}

impl fmt::Display for IntegratorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for IntegratorKind {
    type Err = Error;

    /// Parses one of the names of [`IntegratorKind::name`], ignoring ASCII case (`"RK4"` is
    /// `Rk4`); anything else is [`Error::UnknownChoice`] of kind `"integrator"`, whose
    /// message lists the valid names.
    fn from_str(s: &str) -> Result<Self> {
        IntegratorKind::ALL
            .into_iter()
            .find(|kind| kind.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| Error::UnknownChoice {
                kind: "integrator",
                name: s.to_string(),
                expected: IntegratorKind::ALL.map(IntegratorKind::name).join(", "),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_are_unique() {
        for kind in IntegratorKind::ALL {
            assert_eq!(kind.name().parse::<IntegratorKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), kind.name());
        }
        let mut names: Vec<_> = IntegratorKind::ALL.iter().map(|k| k.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), IntegratorKind::ALL.len());
    }

    #[test]
    fn item10_integrator_names_ignore_case() {
        for kind in IntegratorKind::ALL {
            assert_eq!(
                kind.name().to_uppercase().parse::<IntegratorKind>().unwrap(),
                kind
            );
        }
        assert_eq!("RK4".parse::<IntegratorKind>().unwrap(), IntegratorKind::Rk4);
        assert_eq!(
            "Velocity_Verlet".parse::<IntegratorKind>().unwrap(),
            IntegratorKind::VelocityVerlet
        );
    }

    #[test]
    fn item10_unknown_integrator_lists_the_valid_names() {
        let err = "RK5".parse::<IntegratorKind>().unwrap_err();
        assert!(
            matches!(&err, Error::UnknownChoice { kind: "integrator", name, .. } if name == "RK5"),
            "{err:?}"
        );
        let message = err.to_string();
        for kind in IntegratorKind::ALL {
            assert!(message.contains(kind.name()), "{message}");
        }
        assert!(
            message.starts_with("unknown integrator 'RK5' (expected one of euler, "),
            "{message}"
        );
    }

    #[test]
    fn multistep_kinds_are_exactly_abm4_and_beeman() {
        let multistep: Vec<_> = IntegratorKind::ALL
            .into_iter()
            .filter(|k| k.is_multistep())
            .collect();
        assert_eq!(multistep, [IntegratorKind::Abm4, IntegratorKind::Beeman]);
    }
}
