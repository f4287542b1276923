//! One step of an explicit Runge–Kutta method on the flat first-order system.

use super::system::{axpy, evaluate};
use super::tableau::Tableau;
use super::{Dynamics, Work};
use crate::error::Result;

/// Advances `work.y0` (packed by the caller) by one step `h` (s) from time `t` (s) with the
/// tableau `tab`: `kᵢ = f(t + cᵢh, y₀ + h Σⱼ aᵢⱼ kⱼ)`, `y₁ = y₀ + h Σ bᵢ kᵢ` (HNW I, §II.1).
/// Leaves `y₁` (quaternion not yet normalized) in `work.y_new` and the stage derivatives in
/// `work.k` (`k₁ = f(t, y₀)` first). Zero coefficients are skipped. Allocates nothing: the
/// caller sized `work.k` for `tab.stages()` stages.
pub(super) fn step<D: Dynamics + ?Sized>(
    tab: &Tableau,
    work: &mut Work,
    t: f64,
    h: f64,
    dynamics: &mut D,
) -> Result<()> {
    let n = work.y0.len();
    for (i, (row, &c)) in tab.a.iter().zip(tab.c).enumerate() {
        let (done, rest) = work.k.split_at_mut(i * n);
        let k_i = &mut rest[..n];
        if row.is_empty() {
            // The first stage (c₁ = 0) is evaluated at the start state itself.
            evaluate(dynamics, t + c * h, &work.y0, k_i)?;
            continue;
        }
        work.y_stage.copy_from_slice(&work.y0);
        for (&a, k_j) in row.iter().zip(done.chunks_exact(n)) {
            if a != 0.0 {
                axpy(h * a, k_j, &mut work.y_stage);
            }
        }
        evaluate(dynamics, t + c * h, &work.y_stage, k_i)?;
    }
    work.y_new.copy_from_slice(&work.y0);
    for (&b, k_i) in tab.b.iter().zip(work.k.chunks_exact(n)) {
        if b != 0.0 {
            axpy(h * b, k_i, &mut work.y_new);
        }
    }
    Ok(())
}
