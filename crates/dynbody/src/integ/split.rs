//! The position/velocity splitting methods: symplectic Euler, velocity Verlet, Beeman.
//!
//! They treat `(r, v)` and `(Q, ω)` as position/velocity pairs. A translational "drift"
//! over `Δt` is `r ← r + Δt·v`; the rotational drift is the exact motion at constant body
//! rate, `Q ← E(ω Δt) ⊗ Q` with `E = [cos(|ω|Δt/2), −sin(|ω|Δt/2)·ω̂]`
//! ([`rotation_increment`]). Equations, predictors and orders: the
//! [module documentation](super). Each function leaves the new state (quaternion not yet
//! normalized) in `work.y_new` and `work.x_new`; the caller commits it.

use nalgebra::{Quaternion, Unit};

use super::system::{call, pack_rigid, rotation_increment};
use super::{Dynamics, RigidDerivative, RigidState, Work};
use crate::error::Result;
use crate::math::Vector3;

/// `E(ω Δt) ⊗ Q`.
fn drift_attitude(q: &Quaternion<f64>, omega: &Vector3, dt: f64) -> Quaternion<f64> {
    rotation_increment(omega, dt) * q
}

/// The state at which the end-of-step accelerations are evaluated.
fn predicted(r: Vector3, v: Vector3, q: &Quaternion<f64>, w: Vector3) -> RigidState {
    RigidState {
        position: r,
        velocity: v,
        // ‖q‖ = 1 to round-off (a product of unit quaternions); normalize exactly for the
        // dynamics. A non-finite q stays non-finite and is rejected when the step commits.
        attitude: Unit::new_normalize(*q),
        ang_vel: w,
    }
}

/// Symplectic Euler, kick then drift (HLW GNI Chapter I, the "symplectic Euler method"):
///
/// ```text
/// vₙ₊₁ = vₙ + h aₙ,   rₙ₊₁ = rₙ + h vₙ₊₁
/// ωₙ₊₁ = ωₙ + h αₙ,   Qₙ₊₁ = E(ωₙ₊₁ h) ⊗ Qₙ
/// xₙ₊₁ = xₙ + h ẋₙ   (explicit Euler)
/// ```
///
/// with `aₙ, αₙ, ẋₙ` evaluated once, at `(tₙ, rₙ, vₙ, Qₙ, ωₙ, xₙ)`.
pub(super) fn symplectic_euler<D: Dynamics + ?Sized>(
    work: &mut Work,
    t: f64,
    h: f64,
    state: &RigidState,
    extra: &[f64],
    dynamics: &mut D,
) -> Result<()> {
    let d0 = call(dynamics, t, state, extra, &mut work.g0)?;
    let v1 = state.velocity + d0.acceleration * h;
    let r1 = state.position + v1 * h;
    let w1 = state.ang_vel + d0.angular_acceleration * h;
    let q1 = drift_attitude(state.attitude.quaternion(), &w1, h);
    pack_rigid(&mut work.y_new, &r1, &v1, &q1, &w1);
    for ((x1, x0), g0) in work.x_new.iter_mut().zip(extra).zip(&work.g0) {
        *x1 = x0 + h * g0;
    }
    Ok(())
}

/// `x* = x₀ + h ẋ₀` (the Euler predictor of Heun's method for the extra states).
fn predict_extras(work: &mut Work, h: f64, extra: &[f64]) {
    for ((xp, x0), g0) in work.x_pred.iter_mut().zip(extra).zip(&work.g0) {
        *xp = x0 + h * g0;
    }
}

/// `x₁ = x₀ + h/2 (ẋ₀ + ẋ*)` (Heun's corrector), into `work.x_new`.
fn correct_extras(work: &mut Work, h: f64, extra: &[f64]) {
    for (((x1, x0), g0), g1) in work.x_new.iter_mut().zip(extra).zip(&work.g0).zip(&work.g1) {
        *x1 = x0 + 0.5 * h * (g0 + g1);
    }
}

/// Velocity Verlet, kick–drift–kick (Swope, Andersen, Berens & Wilson, J. Chem. Phys. 76,
/// 637 (1982); HLW GNI Chapter I, Störmer–Verlet), with Euler predictors for the velocities at
/// which the end-of-step accelerations are evaluated:
///
/// ```text
/// v½ = vₙ + h/2 aₙ,            ω½ = ωₙ + h/2 αₙ
/// rₙ₊₁ = rₙ + h v½,            Qₙ₊₁ = E(ω½ h) ⊗ Qₙ
/// v* = vₙ + h aₙ,              ω* = ωₙ + h αₙ,        x* = xₙ + h ẋₙ
/// (aₙ₊₁, αₙ₊₁, ẋ*) at (tₙ + h, rₙ₊₁, v*, Qₙ₊₁, ω*, x*)
/// vₙ₊₁ = v½ + h/2 aₙ₊₁,        ωₙ₊₁ = ω½ + h/2 αₙ₊₁,  xₙ₊₁ = xₙ + h/2 (ẋₙ + ẋ*)
/// ```
///
/// Returns the start-of-step derivative `(aₙ, αₙ)`.
pub(super) fn velocity_verlet<D: Dynamics + ?Sized>(
    work: &mut Work,
    t: f64,
    h: f64,
    state: &RigidState,
    extra: &[f64],
    dynamics: &mut D,
) -> Result<RigidDerivative> {
    let d0 = call(dynamics, t, state, extra, &mut work.g0)?;
    let v_half = state.velocity + d0.acceleration * (0.5 * h);
    let w_half = state.ang_vel + d0.angular_acceleration * (0.5 * h);
    let r1 = state.position + v_half * h;
    let q1 = drift_attitude(state.attitude.quaternion(), &w_half, h);
    let at_end = predicted(
        r1,
        state.velocity + d0.acceleration * h,
        &q1,
        state.ang_vel + d0.angular_acceleration * h,
    );
    predict_extras(work, h, extra);
    let d1 = call(dynamics, t + h, &at_end, &work.x_pred, &mut work.g1)?;
    let v1 = v_half + d1.acceleration * (0.5 * h);
    let w1 = w_half + d1.angular_acceleration * (0.5 * h);
    pack_rigid(&mut work.y_new, &r1, &v1, &q1, &w1);
    correct_extras(work, h, extra);
    Ok(d0)
}

/// Beeman's method (D. Beeman, J. Comput. Phys. 20, 130 (1976)) in its predictor–corrector
/// form, with `(aₙ₋₁, αₙ₋₁)` = `previous` from the last step:
///
/// ```text
/// rₙ₊₁ = rₙ + h vₙ + h²/6 (4aₙ − aₙ₋₁)
/// Qₙ₊₁ = E(ω̄ h) ⊗ Qₙ,  ω̄ = ωₙ + h/6 (4αₙ − αₙ₋₁)     (the same update as a drift)
/// v* = vₙ + h/2 (3aₙ − aₙ₋₁),  ω* likewise            (2-step Adams–Bashforth predictor)
/// x* = xₙ + h ẋₙ
/// (aₙ₊₁, αₙ₊₁, ẋ*) at (tₙ + h, rₙ₊₁, v*, Qₙ₊₁, ω*, x*)
/// vₙ₊₁ = vₙ + h/6 (2aₙ₊₁ + 5aₙ − aₙ₋₁),  ωₙ₊₁ likewise
/// xₙ₊₁ = xₙ + h/2 (ẋₙ + ẋ*)                           (Heun)
/// ```
///
/// Returns the start-of-step derivative `(aₙ, αₙ)`, the next step's `previous`.
pub(super) fn beeman<D: Dynamics + ?Sized>(
    work: &mut Work,
    t: f64,
    h: f64,
    state: &RigidState,
    extra: &[f64],
    previous: &RigidDerivative,
    dynamics: &mut D,
) -> Result<RigidDerivative> {
    let d0 = call(dynamics, t, state, extra, &mut work.g0)?;
    let (a0, al0) = (d0.acceleration, d0.angular_acceleration);
    let (a_prev, al_prev) = (previous.acceleration, previous.angular_acceleration);
    let r1 = state.position + (state.velocity + (4.0 * a0 - a_prev) * (h / 6.0)) * h;
    let w_bar = state.ang_vel + (4.0 * al0 - al_prev) * (h / 6.0);
    let q1 = drift_attitude(state.attitude.quaternion(), &w_bar, h);
    let at_end = predicted(
        r1,
        state.velocity + (3.0 * a0 - a_prev) * (0.5 * h),
        &q1,
        state.ang_vel + (3.0 * al0 - al_prev) * (0.5 * h),
    );
    predict_extras(work, h, extra);
    let d1 = call(dynamics, t + h, &at_end, &work.x_pred, &mut work.g1)?;
    let v1 = state.velocity + (2.0 * d1.acceleration + 5.0 * a0 - a_prev) * (h / 6.0);
    let w1 = state.ang_vel + (2.0 * d1.angular_acceleration + 5.0 * al0 - al_prev) * (h / 6.0);
    pack_rigid(&mut work.y_new, &r1, &v1, &q1, &w1);
    correct_extras(work, h, extra);
    Ok(d0)
}
