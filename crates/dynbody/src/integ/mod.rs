//! Numerical integrators for the state of a body's integrated frame (the Integration Model
//! the Dynamic Body Model relies on; spec §3.3.5, §3.4.13).
//!
//! # What is integrated
//!
//! A [`RigidState`]: the position and velocity of the integrated frame's origin relative to
//! its integration frame (3-vectors), its attitude as a JEOD left quaternion (a 4-vector) and
//! its angular velocity (a 3-vector). This is the split of spec §3.4.13: "The created
//! translational state integrator uses 3-vectors for generalized position and velocity. The
//! created rotational state integrator uses a 4-vector for generalized position and a
//! 3-vector for generalized velocity." Here one [`Integrator`] advances both, plus the
//! user's *extra* states (an ODE integrated in lockstep, like the additional
//! IntegrableObjects a DynBody may carry, spec §3.1), because every stage of the
//! translational, rotational and extra integrations must see the same stage state:
//! accelerations depend on the attitude and the extras on both.
//!
//! Time is not part of the state: [`Integrator::step`] receives the start time `t` and the
//! step `h` and never returns a time. The caller advances its clock (an exact integer
//! duration) separately, as the Integration Model is required to (spec §3.2.7).
//!
//! The world enters through [`Dynamics::derivative`], which returns the translational and
//! angular accelerations at a stage (for a DynBody, spec eqs. 3.13–3.19; e.g. torque-free
//! rotation `ω̇ = I⁻¹(−ω × Iω)`, eq. 3.19 with zero torque) and writes the extras' time
//! derivative.
//!
//! # Runge–Kutta family (`Euler`, `Rk2Heun`, `Rk2Midpoint`, `Rk4`, `Rkf45`, `Rkf78`)
//!
//! The first-order system, with `y = (r, v, Q, ω, x)`:
//!
//! ```text
//! ṙ = v,   v̇ = a(t, y),   Q̇ = [0, −½ω] ⊗ Q,   ω̇ = α(t, y),   ẋ = g(t, y)
//! ```
//!
//! (`Q̇` is JEOD's left-quaternion kinematics, `docs/conventions.md`). The attitude is
//! integrated in one of two ways ([`AttitudeIntegration`]):
//!
//! - **On the rotation group** (the default): Runge–Kutta–Munthe-Kaas. Each stage attitude
//!   is a rotation `E(θᵢ) ⊗ Q₀` of the start attitude by a rotation vector `θᵢ`, which the
//!   tableau integrates from `θ̇ = dexp⁻¹_θ(ω)` like any other component (see
//!   `runge_kutta`). Every stage attitude is of unit norm, the method keeps the order of
//!   its tableau, and a constant body rate is integrated exactly (to round-off), as JEOD's
//!   rotational integration does.
//! - **By components**: the four quaternion components are integrated linearly like any
//!   other component, so stage quaternions are not of unit norm; the dynamics is shown the
//!   unit quaternion `Q/‖Q‖` of each stage (the exact flow keeps `‖Q‖ = 1`, so this changes
//!   neither the solution nor the order), and `Q̇` is formed from the raw components.
//!
//! After the step the quaternion is normalized: a projection onto the invariant `‖Q‖ = 1`
//! (which keeps the order of the method: Hairer, Lubich & Wanner, *Geometric Numerical
//! Integration*, 2nd ed. (HLW GNI), §IV.4); on the group it only removes round-off.
//!
//! The Butcher tableaux (Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations
//! I*, 2nd ed. (HNW I), §II.1, §II.5) are checked in the unit tests against every order
//! condition. `Rkf45` and `Rkf78` are Fehlberg's embedded pairs (E. Fehlberg, NASA TR R-315,
//! 1969, and NASA TR R-287, 1968) used at **fixed step**: no error estimate is formed, and
//! the **higher-order** solution is propagated (local extrapolation), so `Rkf45` is a
//! 6-stage method of order **5** and `Rkf78` a 13-stage method of order **8**.
//!
//! # Adams–Bashforth–Moulton (`Abm4`)
//!
//! The 4-step Adams–Bashforth predictor and the 3-step (4th-order) Adams–Moulton corrector
//! in PECE mode on the same first-order system (HNW I, §III.1), order 4, two derivative
//! evaluations per step. It needs the three past derivatives `fₙ₋₁, fₙ₋₂, fₙ₋₃`; until it
//! has them (after [`Integrator::new`], after [`Integrator::reset`], and after any detected
//! discontinuity) it takes classical RK4 steps (the starter, same order).
//!
//! # Splitting methods (`SymplecticEuler`, `VelocityVerlet`, `Beeman`)
//!
//! These treat `(r, v)` and `(Q, ω)` as position/velocity pairs. A drift over `Δt` moves
//! `r ← r + Δt·v` and turns the attitude by the exact motion at constant body rate,
//! `Q ← E(ω Δt) ⊗ Q` with `E(ω Δt) = [cos(|ω|Δt/2), −sin(|ω|Δt/2)·ω̂]`, so a body spinning at
//! constant rate is integrated exactly (to round-off).
//!
//! - `SymplecticEuler`, kick then drift: `vₙ₊₁ = vₙ + h aₙ`, `rₙ₊₁ = rₙ + h vₙ₊₁`,
//!   `ωₙ₊₁ = ωₙ + h αₙ`, `Qₙ₊₁ = E(ωₙ₊₁h) ⊗ Qₙ`, one evaluation at the start of the step;
//!   extras by explicit Euler. Order 1 whatever the accelerations depend on (no predictor is
//!   needed: the only evaluation is at the known start state). Symplectic for the
//!   translation when `a` depends on position only (HLW GNI §VI.3).
//! - `VelocityVerlet`, kick–drift–kick: `v½ = vₙ + h/2 aₙ`, `rₙ₊₁ = rₙ + h v½`,
//!   `ω½ = ωₙ + h/2 αₙ`, `Qₙ₊₁ = E(ω½ h) ⊗ Qₙ`, then `vₙ₊₁ = v½ + h/2 aₙ₊₁` and likewise `ω`.
//!   The end-of-step accelerations are evaluated at the *predicted* velocities
//!   `v* = vₙ + h aₙ`, `ω* = ωₙ + h αₙ` (explicit Euler). Accelerations that depend on
//!   velocity, such as the gyroscopic torque `−ω × Iω`, are then in error by `O(h²)` at the
//!   end of the step, which enters the velocity as `h/2 · O(h²) = O(h³)` per step: global
//!   order **2**, as for position-only accelerations, where the method is the standard
//!   velocity Verlet (Störmer–Verlet, HLW GNI Chapter I), symplectic and time-reversible in the
//!   translation. The rotational drift at the mid-step rate `ω½` matches `∫ω dt` to `O(h³)`
//!   and neglects the `O(h³)` commutator term of the Magnus series (HLW GNI §IV.7), so the
//!   attitude is also of order 2. Two evaluations per step; extras by Heun's method
//!   (explicit trapezoidal rule, order 2) with the predicted state at `t + h`.
//! - `Beeman` (D. Beeman, J. Comput. Phys. 20, 130, 1976), predictor–corrector form:
//!   `rₙ₊₁ = rₙ + h vₙ + h²/6 (4aₙ − aₙ₋₁)`, the attitude drifted at
//!   `ω̄ = ωₙ + h/6 (4αₙ − αₙ₋₁)`, the end-of-step accelerations evaluated at the 2-step
//!   Adams–Bashforth predictors `v* = vₙ + h/2 (3aₙ − aₙ₋₁)` (and likewise `ω*`), and the
//!   corrector `vₙ₊₁ = vₙ + h/6 (2aₙ₊₁ + 5aₙ − aₙ₋₁)` (likewise `ω`). The predictor error
//!   `O(h³)` enters the velocity as `O(h⁴)`, below the corrector's own `O(h³)` local error:
//!   global order **2** (its positions coincide with Verlet's for position-only
//!   accelerations). It keeps one past derivative `(aₙ₋₁, αₙ₋₁)` and starts (and restarts)
//!   with a velocity-Verlet step. Two evaluations per step; extras by Heun's method.
//!
//! # Multistep history and restarts
//!
//! `Abm4` and `Beeman` use their history only if this step continues the last one: the
//! state and extras passed in are, bit for bit, the ones the last step returned; `t` is the
//! last step's end time to within `1e-6·h` (plus a few ulps of `t`); and `h` equals the last
//! step within `1e-9` relative (the equal-spacing formulas' error from such a difference is
//! far below their truncation error). Otherwise they restart with their starter, so a
//! changed step size, a state set by the caller or a skipped time are all handled. Call
//! [`Integrator::reset`] on any other discontinuity the state does not show (an event that
//! changes the dynamics, attach/detach, a frame switch): history built on the old dynamics
//! would otherwise be used.
//!
//! # Failures
//!
//! [`Integrator::step`] validates first (`h` finite and `> 0`, `t` finite, the extras'
//! length, a finite input state) and commits last: if the `Dynamics` returns an error, or
//! the new state is not finite, it returns that error and the state, the extras and the
//! multistep history are unchanged.
//!
//! # Allocation
//!
//! [`Integrator::new`] allocates every buffer the chosen method needs (stage derivatives,
//! stage states, multistep history): the 13 rigid-body numbers live in fixed-size arrays,
//! the extras in vectors of `extra_len` sized once. `step` allocates nothing (the tests
//! count allocations).

mod adams;
mod kind;
mod runge_kutta;
mod split;
mod system;
mod tableau;

pub use kind::{AttitudeIntegration, IntegratorKind};

use nalgebra::UnitQuaternion;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::Vector3;
use system::{Rigid, OMEGA, RIGID_LEN, VEL};

/// Generalized state of one rigid body's integrated frame relative to its integration frame
/// (spec §3.4.13; a JEOD frame state, `docs/conventions.md`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigidState {
    /// Position of the integrated frame's origin relative to the integration frame's origin,
    /// in integration-frame axes, m.
    pub position: Vector3,
    /// Time derivative of `position` as seen in the integration frame, in integration-frame
    /// axes, m/s.
    pub velocity: Vector3,
    /// Attitude: the JEOD left transformation quaternion (scalar first), integration frame →
    /// integrated (body) frame, whose Hamilton matrix is `T_integration_body`. Must be of
    /// unit norm; the integrators keep it so.
    pub attitude: UnitQuaternion<f64>,
    /// Angular velocity of the integrated frame relative to the integration frame, in the
    /// integrated frame's (body) axes, rad/s.
    pub ang_vel: Vector3,
}

/// Time derivative of the velocities of a [`RigidState`], returned by [`Dynamics`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigidDerivative {
    /// Acceleration of the integrated frame's origin: the time derivative of
    /// [`RigidState::velocity`] as seen in the integration frame, in integration-frame axes,
    /// m/s².
    pub acceleration: Vector3,
    /// Angular acceleration: the time derivative of the body-axis components of
    /// [`RigidState::ang_vel`], in body axes, rad/s² (for a rigid body, spec eq. 3.19).
    pub angular_acceleration: Vector3,
}

/// What the integrator needs from the world: the accelerations at a stage, plus the time
/// derivative of the user's extra states (an ODE integrated in lockstep, like the
/// additional IntegrableObjects of spec §3.1).
///
/// Closures `FnMut(f64, &RigidState, &[f64], &mut [f64]) -> Result<RigidDerivative>`
/// implement it.
pub trait Dynamics {
    /// The derivative at time `t` (s) and stage state `state` (attitude of unit norm) with
    /// extra states `extra`. Writes `d extra/dt` (per s) into `extra_derivative` (same
    /// length as `extra`; it arrives zeroed) and returns the accelerations. An `Err` aborts
    /// the step, which then changes nothing.
    fn derivative(
        &mut self,
        t: f64,
        state: &RigidState,
        extra: &[f64],
        extra_derivative: &mut [f64],
    ) -> Result<RigidDerivative>;
}

impl<F> Dynamics for F
where
    F: FnMut(f64, &RigidState, &[f64], &mut [f64]) -> Result<RigidDerivative>,
{
    fn derivative(
        &mut self,
        t: f64,
        state: &RigidState,
        extra: &[f64],
        extra_derivative: &mut [f64],
    ) -> Result<RigidDerivative> {
        self(t, state, extra, extra_derivative)
    }
}

/// Relative difference of step sizes up to which a multistep history continues.
const STEP_SIZE_TOLERANCE: f64 = 1e-9;
/// Gap between the start time and the last step's end, as a fraction of `h`, up to which a
/// multistep history continues (a few ulps of `t` are allowed on top).
const TIME_GAP_TOLERANCE: f64 = 1e-6;

/// Preallocated scratch of one step (contents meaningless between steps). The rigid-body
/// part lives in fixed-size arrays; the `extra_len` extra states in vectors sized once.
#[derive(Debug, Clone)]
struct Work {
    /// The rigid state at the start of the step.
    y0: Rigid,
    /// A stage state.
    y_stage: Rigid,
    /// The new state.
    y_new: Rigid,
    /// The extras at the start of the step, at a stage, and new (`extra_len` each).
    x0: Vec<f64>,
    /// See `x0`.
    x_stage: Vec<f64>,
    /// See `x0`.
    x_new: Vec<f64>,
    /// Stage derivatives of the rigid state (Runge–Kutta and ABM4: one per stage).
    k: Vec<Rigid>,
    /// Stage derivatives of the extras, `stages × extra_len`.
    kx: Vec<f64>,
    /// Extra-state derivatives at the start and at the end of a splitting step (`extra_len`).
    g0: Vec<f64>,
    /// See `g0`.
    g1: Vec<f64>,
    /// Predicted extra states at the end of a splitting step (`extra_len`).
    x_pred: Vec<f64>,
}

/// Multistep history (plain data, serialized with the integrator).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct History {
    /// Number of valid past derivatives (ABM4: 0..=3, Beeman: 0..=1).
    count: usize,
    /// Step size of the last step, s.
    h: f64,
    /// Time the last step ended at, s.
    t_end: f64,
    /// Rigid state the last step returned.
    y_end: Rigid,
    /// Extras the last step returned (empty for one-step methods).
    x_end: Vec<f64>,
    /// Past rigid derivatives, newest first. ABM4: `fₙ₋₁, fₙ₋₂, fₙ₋₃`. Beeman: one, of
    /// which only the acceleration (m/s²) and angular acceleration (rad/s²) slots are used.
    past: Vec<Rigid>,
    /// ABM4: the extras' past derivatives, `PAST × extra_len`, newest first.
    past_extra: Vec<f64>,
}

impl History {
    fn sized(past: usize, extra_len: usize, past_extra: usize) -> Self {
        History {
            count: 0,
            h: 0.0,
            t_end: 0.0,
            y_end: [0.0; RIGID_LEN],
            x_end: vec![0.0; extra_len],
            past: vec![[0.0; RIGID_LEN]; past],
            past_extra: vec![0.0; past_extra],
        }
    }

    /// Whether a step from `t` with `h` at state `(y0, x0)` continues the last step (see the
    /// module documentation, "Multistep history and restarts").
    fn continues(&self, t: f64, h: f64, y0: &Rigid, x0: &[f64]) -> bool {
        self.count > 0
            && (h - self.h).abs() <= STEP_SIZE_TOLERANCE * self.h
            && (t - self.t_end).abs() <= TIME_GAP_TOLERANCE * h + 4.0 * f64::EPSILON * t.abs()
            && self.y_end == *y0
            && self.x_end.as_slice() == x0
    }

    fn record_end(&mut self, t: f64, h: f64, y_new: &Rigid, x_new: &[f64]) {
        self.h = h;
        self.t_end = t + h;
        self.y_end = *y_new;
        self.x_end.copy_from_slice(x_new);
    }
}

/// A fixed-step integrator of one [`RigidState`] and `extra_len` extra states, with its
/// preallocated buffers and (for multistep kinds) its history. See the
/// [module documentation](self) for the methods.
///
/// `Clone` forks it (Monte Carlo); serde serializes the kind, the number of extra states
/// and the history, so a restored integrator continues bit for bit.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(into = "IntegratorData", try_from = "IntegratorData")]
pub struct Integrator {
    kind: IntegratorKind,
    attitude: AttitudeIntegration,
    extra_len: usize,
    work: Work,
    history: History,
}

/// The serialized form of an [`Integrator`] (its buffers are rebuilt on deserialization).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct IntegratorData {
    kind: IntegratorKind,
    #[serde(default)]
    attitude: AttitudeIntegration,
    extra_len: usize,
    history: History,
}

impl From<Integrator> for IntegratorData {
    fn from(i: Integrator) -> Self {
        IntegratorData {
            kind: i.kind,
            attitude: i.attitude,
            extra_len: i.extra_len,
            history: i.history,
        }
    }
}

impl TryFrom<IntegratorData> for Integrator {
    type Error = Error;

    fn try_from(data: IntegratorData) -> Result<Self> {
        let mut integrator = Integrator::with_attitude(data.kind, data.extra_len, data.attitude);
        let expected = &integrator.history;
        let max_count = expected.past.len().min(match data.kind {
            IntegratorKind::Abm4 => adams::PAST,
            _ => 1,
        });
        if data.history.x_end.len() != expected.x_end.len()
            || data.history.past.len() != expected.past.len()
            || data.history.past_extra.len() != expected.past_extra.len()
            || data.history.count > max_count
        {
            return Err(Error::InvalidValue {
                what: format!("serialized {} integrator history", data.kind.name()),
                rule: format!(
                    "must hold {} extra states, {} past derivatives, {} past extra derivatives and a count \
                     of at most {max_count}",
                    expected.x_end.len(),
                    expected.past.len(),
                    expected.past_extra.len()
                ),
            });
        }
        integrator.history = data.history;
        Ok(integrator)
    }
}

impl Integrator {
    /// An integrator of the given kind for a [`RigidState`] plus `extra_len` extra states,
    /// with every buffer it will need allocated now, integrating the attitude on the
    /// rotation group ([`AttitudeIntegration::LieGroup`], the default).
    pub fn new(kind: IntegratorKind, extra_len: usize) -> Self {
        Self::with_attitude(kind, extra_len, AttitudeIntegration::default())
    }

    /// As [`Self::new`], with the attitude integrated as `attitude` says (which matters for
    /// the Runge–Kutta kinds only, see [`AttitudeIntegration`]).
    pub fn with_attitude(kind: IntegratorKind, extra_len: usize, attitude: AttitudeIntegration) -> Self {
        let m = extra_len;
        let stages = match kind {
            IntegratorKind::Euler => tableau::EULER.stages(),
            IntegratorKind::Rk2Heun => tableau::HEUN.stages(),
            IntegratorKind::Rk2Midpoint => tableau::MIDPOINT.stages(),
            IntegratorKind::Rk4 | IntegratorKind::Abm4 => tableau::RK4.stages(),
            IntegratorKind::Rkf45 => tableau::RKF45.stages(),
            IntegratorKind::Rkf78 => tableau::RKF78.stages(),
            IntegratorKind::SymplecticEuler | IntegratorKind::VelocityVerlet | IntegratorKind::Beeman => 0,
        };
        let split_extra = if stages == 0 { m } else { 0 };
        let history = match kind {
            IntegratorKind::Abm4 => History::sized(adams::PAST, m, adams::PAST * m),
            IntegratorKind::Beeman => History::sized(1, m, 0),
            _ => History::sized(0, 0, 0),
        };
        Integrator {
            kind,
            attitude,
            extra_len,
            work: Work {
                y0: [0.0; RIGID_LEN],
                y_stage: [0.0; RIGID_LEN],
                y_new: [0.0; RIGID_LEN],
                x0: vec![0.0; m],
                x_stage: vec![0.0; m],
                x_new: vec![0.0; m],
                k: vec![[0.0; RIGID_LEN]; stages],
                kx: vec![0.0; stages * m],
                g0: vec![0.0; split_extra],
                g1: vec![0.0; split_extra],
                x_pred: vec![0.0; split_extra],
            },
            history,
        }
    }

    /// The method.
    pub fn kind(&self) -> IntegratorKind {
        self.kind
    }

    /// How the attitude is integrated.
    pub fn attitude(&self) -> AttitudeIntegration {
        self.attitude
    }

    /// The number of extra states each step advances.
    pub fn extra_len(&self) -> usize {
        self.extra_len
    }

    /// Advances `state` and `extra` from time `t` (s) to `t + h`; `h` (s) must be finite and
    /// `> 0`, `t` finite, `extra.len()` equal to [`Self::extra_len`], and the state finite,
    /// else `Err` and nothing changes. The caller advances its own clock (spec §3.2.7). The
    /// attitude quaternion is renormalized after the step. On `Err` from `dynamics`, or if
    /// the new state is not finite ([`Error::NonFinite`] naming the method, `t` and `h`),
    /// `state`, `extra` and the multistep history are unchanged. Allocates nothing.
    pub fn step<D: Dynamics + ?Sized>(
        &mut self,
        t: f64,
        h: f64,
        state: &mut RigidState,
        extra: &mut [f64],
        dynamics: &mut D,
    ) -> Result<()> {
        self.validate(t, h, extra.len())?;
        let work = &mut self.work;
        work.y0 = system::pack(state);
        work.x0.copy_from_slice(extra);
        Error::check_finite(
            || "integrator input state (position, velocity, attitude, angular velocity)".into(),
            &work.y0,
        )?;
        Error::check_finite(|| "integrator input extra states".into(), &work.x0)?;
        let continues = self.kind.is_multistep() && self.history.continues(t, h, &work.y0, &work.x0);
        let mut start_derivative = None;
        match self.kind {
            IntegratorKind::Euler
            | IntegratorKind::Rk2Heun
            | IntegratorKind::Rk2Midpoint
            | IntegratorKind::Rk4
            | IntegratorKind::Rkf45
            | IntegratorKind::Rkf78 => {
                let tab = match self.kind {
                    IntegratorKind::Euler => &tableau::EULER,
                    IntegratorKind::Rk2Heun => &tableau::HEUN,
                    IntegratorKind::Rk2Midpoint => &tableau::MIDPOINT,
                    IntegratorKind::Rk4 => &tableau::RK4,
                    IntegratorKind::Rkf45 => &tableau::RKF45,
                    _ => &tableau::RKF78,
                };
                match self.attitude {
                    AttitudeIntegration::LieGroup => runge_kutta::step_on_group(tab, work, t, h, dynamics)?,
                    AttitudeIntegration::Components => runge_kutta::step(tab, work, t, h, dynamics)?,
                }
            }
            IntegratorKind::Abm4 => adams::step(work, &self.history, continues, t, h, dynamics)?,
            IntegratorKind::SymplecticEuler => split::symplectic_euler(work, t, h, state, extra, dynamics)?,
            IntegratorKind::VelocityVerlet => {
                split::velocity_verlet(work, t, h, state, extra, dynamics)?;
            }
            IntegratorKind::Beeman => {
                let d0 = if continues {
                    let p = &self.history.past[0];
                    let previous = RigidDerivative {
                        acceleration: system::vector_at(p, VEL),
                        angular_acceleration: system::vector_at(p, OMEGA),
                    };
                    split::beeman(work, t, h, state, extra, &previous, dynamics)?
                } else {
                    split::velocity_verlet(work, t, h, state, extra, dynamics)?
                };
                start_derivative = Some(d0);
            }
        }
        self.commit(t, h, state, extra)?;
        match self.kind {
            IntegratorKind::Abm4 => adams::record(&mut self.history, &self.work, continues),
            IntegratorKind::Beeman => {
                if let Some(d0) = start_derivative {
                    let p = &mut self.history.past[0];
                    p[VEL..VEL + 3].copy_from_slice(d0.acceleration.as_slice());
                    p[OMEGA..OMEGA + 3].copy_from_slice(d0.angular_acceleration.as_slice());
                    self.history.count = 1;
                }
            }
            _ => {}
        }
        if self.kind.is_multistep() {
            self.history.record_end(t, h, &self.work.y_new, &self.work.x_new);
        }
        Ok(())
    }

    /// Discards the multistep history: the next `Abm4` step is an RK4 starter step, the next
    /// `Beeman` step a velocity-Verlet step, exactly as after [`Self::new`]. Call it on any
    /// discontinuity (events, attach/detach, frame switch). No effect on one-step methods.
    pub fn reset(&mut self) {
        self.history.count = 0;
    }

    fn validate(&self, t: f64, h: f64, extra_len: usize) -> Result<()> {
        if !h.is_finite() {
            return Err(Error::NonFinite {
                what: format!("{} integrator step size h", self.kind.name()),
            });
        }
        if h <= 0.0 {
            return Err(Error::InvalidValue {
                what: format!("{} integrator step size h = {h} s", self.kind.name()),
                rule: "must be > 0 (time runs forward; the caller advances its clock by h)".into(),
            });
        }
        if !t.is_finite() {
            return Err(Error::NonFinite {
                what: format!("{} integrator start time t", self.kind.name()),
            });
        }
        if extra_len != self.extra_len {
            return Err(Error::InvalidValue {
                what: format!("{} integrator extra states", self.kind.name()),
                rule: format!(
                    "must hold {} values (the extra_len given to Integrator::new), got {extra_len}",
                    self.extra_len
                ),
            });
        }
        Ok(())
    }

    /// Normalizes the quaternion of the new state, checks it is finite, and writes it out.
    fn commit(&mut self, t: f64, h: f64, state: &mut RigidState, extra: &mut [f64]) -> Result<()> {
        let name = self.kind.name();
        let what = move || format!("state after a {name} step from t = {t} s with h = {h} s");
        system::normalize_quaternion(&mut self.work.y_new, what)?;
        Error::check_finite(what, &self.work.y_new)?;
        Error::check_finite(what, &self.work.x_new)?;
        system::unpack(&self.work.y_new, state);
        extra.copy_from_slice(&self.work.x_new);
        Ok(())
    }
}
