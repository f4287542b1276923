//! One step of an explicit Runge–Kutta method on the first-order system.

use super::system::{axpy, axpy_rigid, evaluate};
use super::tableau::Tableau;
use super::{Dynamics, Work};
use crate::error::Result;

/// Advances `(work.y0, work.x0)` (filled by the caller) by one step `h` (s) from time `t` (s)
/// with the tableau `tab`: `kᵢ = f(t + cᵢh, y₀ + h Σⱼ aᵢⱼ kⱼ)`, `y₁ = y₀ + h Σ bᵢ kᵢ`
/// (HNW I, §II.1). Leaves `y₁` (quaternion not yet normalized) in `work.y_new`/`work.x_new`
/// and the stage derivatives in `work.k`/`work.kx` (`k₁ = f(t, y₀)` first). Zero
/// coefficients are skipped. Allocates nothing: the caller sized `work.k` and `work.kx` for
/// `tab.stages()` stages.
pub(super) fn step<D: Dynamics + ?Sized>(
    tab: &Tableau,
    work: &mut Work,
    t: f64,
    h: f64,
    dynamics: &mut D,
) -> Result<()> {
    let m = work.x0.len();
    for (i, (row, &c)) in tab.a.iter().zip(tab.c).enumerate() {
        let (done, rest) = work.k.split_at_mut(i);
        let (done_x, rest_x) = work.kx.split_at_mut(i * m);
        let (k_i, kx_i) = (&mut rest[0], &mut rest_x[..m]);
        if row.is_empty() {
            // The first stage (c₁ = 0) is evaluated at the start state itself.
            evaluate(dynamics, t + c * h, &work.y0, &work.x0, k_i, kx_i)?;
            continue;
        }
        work.y_stage = work.y0;
        work.x_stage.copy_from_slice(&work.x0);
        for (j, (&a, k_j)) in row.iter().zip(done.iter()).enumerate() {
            if a != 0.0 {
                axpy_rigid(h * a, k_j, &mut work.y_stage);
                axpy(h * a, &done_x[j * m..(j + 1) * m], &mut work.x_stage);
            }
        }
        evaluate(dynamics, t + c * h, &work.y_stage, &work.x_stage, k_i, kx_i)?;
    }
    work.y_new = work.y0;
    work.x_new.copy_from_slice(&work.x0);
    for (i, (&b, k_i)) in tab.b.iter().zip(work.k.iter()).enumerate() {
        if b != 0.0 {
            axpy_rigid(h * b, k_i, &mut work.y_new);
            axpy(h * b, &work.kx[i * m..(i + 1) * m], &mut work.x_new);
        }
    }
    Ok(())
}
