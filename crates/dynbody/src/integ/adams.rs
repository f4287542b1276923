//! The fourth-order Adams–Bashforth–Moulton predictor–corrector (PECE) on the first-order
//! system (HNW I, §III.1: explicit Adams (Bashforth) and implicit Adams (Moulton) methods
//! and their use as predictor–corrector pairs).
//!
//! With `fₘ = f(tₘ, yₘ)` and a constant step `h`:
//!
//! ```text
//! P:  y*   = yₙ + h/24 · (55 fₙ − 59 fₙ₋₁ + 37 fₙ₋₂ − 9 fₙ₋₃)      (4-step Adams–Bashforth)
//! E:  f*   = f(tₙ + h, y*)
//! C:  yₙ₊₁ = yₙ + h/24 · (9 f* + 19 fₙ − 5 fₙ₋₁ + fₙ₋₂)           (3-step Adams–Moulton, order 4)
//! E:  fₙ₊₁ = f(tₙ₊₁, yₙ₊₁)
//! ```
//!
//! The final evaluation is done at the start of the next step (it is the same number: the
//! state passed in is the state the previous step returned, which the history check
//! verifies), so one step evaluates `fₙ` and `f*`: two evaluations, and a failure in either
//! leaves everything unchanged. The history holds the three past derivatives
//! `fₙ₋₁, fₙ₋₂, fₙ₋₃`; until it is full, steps are classical RK4 steps whose first stage is
//! `fₙ` (the starter, of order 4 like the method).

use super::runge_kutta;
use super::system::{evaluate, Rigid};
use super::tableau::RK4;
use super::{Dynamics, History, Work};
use crate::error::Result;

/// Number of past derivatives the method needs.
pub(super) const PAST: usize = 3;

/// `out = y0 + c·(w0 f0 + w1 f1 + w2 f2 + w3 f3)` component by component.
fn combine(out: &mut [f64], y0: &[f64], c: f64, w: [f64; 4], f: [&[f64]; 4]) {
    for (i, (o, y)) in out.iter_mut().zip(y0).enumerate() {
        *o = y + c * (w[0] * f[0][i] + w[1] * f[1][i] + w[2] * f[2][i] + w[3] * f[3][i]);
    }
}

/// One step from `(work.y0, work.x0)` (filled by the caller); leaves `yₙ₊₁` (quaternion not
/// yet normalized) in `work.y_new`/`work.x_new` and `fₙ` in `work.k[0]`/`work.kx[..m]`.
/// `continues` says whether the history belongs to this trajectory and step size (see
/// [`History::continues`]).
pub(super) fn step<D: Dynamics + ?Sized>(
    work: &mut Work,
    history: &History,
    continues: bool,
    t: f64,
    h: f64,
    dynamics: &mut D,
) -> Result<()> {
    if !(continues && history.count >= PAST) {
        return runge_kutta::step(&RK4, work, t, h, dynamics);
    }
    let m = work.x0.len();
    let (f_n, rest) = work.k.split_at_mut(1);
    let (f_n, f_star): (&mut Rigid, &mut Rigid) = (&mut f_n[0], &mut rest[0]);
    let (fx_n, rest_x) = work.kx.split_at_mut(m);
    let fx_star = &mut rest_x[..m];
    let [p1, p2, p3] = [&history.past[0], &history.past[1], &history.past[2]];
    let [px1, px2, px3] = [0, 1, 2].map(|j| &history.past_extra[j * m..(j + 1) * m]);
    let c = h / 24.0;

    evaluate(dynamics, t, &work.y0, &work.x0, f_n, fx_n)?;
    let predictor = [55.0, -59.0, 37.0, -9.0];
    combine(&mut work.y_stage, &work.y0, c, predictor, [f_n, p1, p2, p3]);
    combine(&mut work.x_stage, &work.x0, c, predictor, [fx_n, px1, px2, px3]);
    evaluate(dynamics, t + h, &work.y_stage, &work.x_stage, f_star, fx_star)?;
    let corrector = [9.0, 19.0, -5.0, 1.0];
    combine(&mut work.y_new, &work.y0, c, corrector, [f_star, f_n, p1, p2]);
    combine(&mut work.x_new, &work.x0, c, corrector, [fx_star, fx_n, px1, px2]);
    Ok(())
}

/// After a committed step: pushes `fₙ` (in `work.k[0]`, `work.kx[..m]`) onto the history,
/// which restarts from this one derivative unless the step `continues` the previous one.
pub(super) fn record(history: &mut History, work: &Work, continues: bool) {
    let m = work.x0.len();
    history.past.copy_within(0..PAST - 1, 1);
    history.past[0] = work.k[0];
    history.past_extra.copy_within(0..(PAST - 1) * m, m);
    history.past_extra[..m].copy_from_slice(&work.kx[..m]);
    history.count = if continues {
        (history.count + 1).min(PAST)
    } else {
        1
    };
}
