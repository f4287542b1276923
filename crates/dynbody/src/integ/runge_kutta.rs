//! One step of an explicit Runge–Kutta method, either on the components of the first-order
//! system (the quaternion integrated linearly, then normalized) or with the attitude on the
//! rotation group (Runge–Kutta–Munthe-Kaas).
//!
//! # Runge–Kutta–Munthe-Kaas (RKMK)
//!
//! The attitude of a stage is written as a rotation of the step's start attitude,
//! `Q(t + s) = E(θ(s)) ⊗ Q₀`, with `θ` a rotation vector in the body axes of `Q₀` and `E(θ)`
//! the left quaternion `[cos(|θ|/2), −sin(|θ|/2)·θ̂]` of [`rotation_increment`]. `θ` lives
//! in a vector space and obeys
//!
//! ```text
//! θ̇ = dexp⁻¹_θ(ω) = ω + ½ θ × ω + c(|θ|) θ × (θ × ω),   c(φ) = (1 − (φ/2) cot(φ/2)) / φ²,
//! ```
//!
//! the inverse of the derivative of the exponential map of SO(3) (H. Munthe-Kaas, "High
//! order Runge–Kutta methods on manifolds", Appl. Numer. Math. 29, 115, 1999; Iserles,
//! Munthe-Kaas, Nørsett & Zanna, "Lie-group methods", Acta Numerica 9, 215, 2000, §5.1;
//! the sign of the ½ term is that of JEOD's left-quaternion kinematics
//! `Q̇ = [0, −½ω] ⊗ Q`, for which `d/ds E(θ) = [0, −½ω] ⊗ E(θ)`). The method integrates
//! `θ` (from `θ(0) = 0`) together with the other components with the same tableau:
//! `θᵢ = h Σⱼ aᵢⱼ θ̇ⱼ`, the stage attitude `E(θᵢ) ⊗ Q₀`, `θ̇ᵢ = dexp⁻¹_θᵢ(ωᵢ)` with `ωᵢ` the
//! stage's angular velocity, and at the end `Q₁ = E(h Σ bᵢ θ̇ᵢ) ⊗ Q₀`. Because `dexp⁻¹` is
//! evaluated exactly, the method has the order of the tableau (Munthe-Kaas 1999, Theorem
//! 1), and the attitude stays of unit norm to round-off at every stage. For a constant `ω`
//! every `θᵢ` is parallel to `ω`, so `θ̇ᵢ = ω` and `Q₁ = E(hω) ⊗ Q₀`: the exact solution.
//!
//! `c(φ)` is evaluated from its Taylor series below a small angle (`system::dexp_inverse`) (the closed form
//! loses digits to the cancellation in `1 − (φ/2)cot(φ/2)` as `φ → 0`).
//!
//! In the flat layout the quaternion slots of a stage derivative hold `[0, θ̇]` under RKMK
//! (and `Q̇` under component integration).

use super::system::{
    axpy, axpy_rigid, evaluate, evaluate_on_group, put_quaternion, quaternion_at, rotation_increment,
    rotation_vector_at, QUAT,
};
use super::tableau::Tableau;
use super::{Dynamics, Work};
use crate::error::Result;

/// Advances `(work.y0, work.x0)` (filled by the caller) by one step `h` (s) from time `t` (s)
/// with the tableau `tab`: `kᵢ = f(t + cᵢh, y₀ + h Σⱼ aᵢⱼ kⱼ)`, `y₁ = y₀ + h Σ bᵢ kᵢ`
/// (HNW I, §II.1), the quaternion components integrated like the others. Leaves `y₁`
/// (quaternion not yet normalized) in `work.y_new`/`work.x_new` and the stage derivatives in
/// `work.k`/`work.kx` (`k₁ = f(t, y₀)` first). Zero coefficients are skipped. Allocates
/// nothing: the caller sized `work.k` and `work.kx` for `tab.stages()` stages.
pub(super) fn step<D: Dynamics + ?Sized>(
    tab: &Tableau,
    work: &mut Work,
    t: f64,
    h: f64,
    dynamics: &mut D,
) -> Result<()> {
    stages(tab, work, t, h, dynamics, false)?;
    combine(tab, work, h, false);
    Ok(())
}

/// The same step with the attitude on the rotation group (RKMK, see the module
/// documentation): every component but the quaternion as in [`step`], the quaternion
/// `Q₁ = E(h Σ bᵢ θ̇ᵢ) ⊗ Q₀` (of unit norm to round-off). Allocates nothing.
pub(super) fn step_on_group<D: Dynamics + ?Sized>(
    tab: &Tableau,
    work: &mut Work,
    t: f64,
    h: f64,
    dynamics: &mut D,
) -> Result<()> {
    stages(tab, work, t, h, dynamics, true)?;
    combine(tab, work, h, true);
    let theta = rotation_vector_at(&work.y_new);
    put_quaternion(
        &mut work.y_new,
        &(rotation_increment(&theta, 1.0) * quaternion_at(&work.y0)),
    );
    Ok(())
}

/// `y₁ = y₀ + h Σ bᵢ kᵢ` into `work.y_new`/`work.x_new`; with `on_group` the quaternion
/// slots start from zero and so end holding `[0, θ]`, `θ = h Σ bᵢ θ̇ᵢ`.
fn combine(tab: &Tableau, work: &mut Work, h: f64, on_group: bool) {
    let m = work.x0.len();
    work.y_new = work.y0;
    if on_group {
        work.y_new[QUAT..QUAT + 4].fill(0.0);
    }
    work.x_new.copy_from_slice(&work.x0);
    for (i, (&b, k_i)) in tab.b.iter().zip(work.k.iter()).enumerate() {
        if b != 0.0 {
            axpy_rigid(h * b, k_i, &mut work.y_new);
            axpy(h * b, &work.kx[i * m..(i + 1) * m], &mut work.x_new);
        }
    }
}

/// Evaluates the stages of `tab` into `work.k`/`work.kx`; `on_group` chooses RKMK stages
/// (stage attitude `E(θᵢ) ⊗ Q₀`, derivative slots `[0, θ̇ᵢ]`) or component stages.
fn stages<D: Dynamics + ?Sized>(
    tab: &Tableau,
    work: &mut Work,
    t: f64,
    h: f64,
    dynamics: &mut D,
    on_group: bool,
) -> Result<()> {
    let m = work.x0.len();
    let q0 = quaternion_at(&work.y0);
    for (i, (row, &c)) in tab.a.iter().zip(tab.c).enumerate() {
        let (done, rest) = work.k.split_at_mut(i);
        let (done_x, rest_x) = work.kx.split_at_mut(i * m);
        let (k_i, kx_i) = (&mut rest[0], &mut rest_x[..m]);
        work.y_stage = work.y0;
        work.x_stage.copy_from_slice(&work.x0);
        if on_group {
            // θ starts at 0: the stage's quaternion slots accumulate θᵢ from zero.
            work.y_stage[QUAT..QUAT + 4].fill(0.0);
        }
        for (j, (&a, k_j)) in row.iter().zip(done.iter()).enumerate() {
            if a != 0.0 {
                axpy_rigid(h * a, k_j, &mut work.y_stage);
                axpy(h * a, &done_x[j * m..(j + 1) * m], &mut work.x_stage);
            }
        }
        if on_group {
            evaluate_on_group(dynamics, t + c * h, &work.y_stage, &q0, &work.x_stage, k_i, kx_i)?;
        } else {
            evaluate(dynamics, t + c * h, &work.y_stage, &work.x_stage, k_i, kx_i)?;
        }
    }
    Ok(())
}
