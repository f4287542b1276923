//! The fourth-order Adams–Bashforth–Moulton predictor–corrector (PECE) on the flat
//! first-order system (HNW I, §III.1: explicit Adams (Bashforth) and implicit Adams
//! (Moulton) methods; the predictor–corrector use of the pair, §III.1 "PECE").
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
//! `fₙ` (the starter, order 4 like the method).

use super::runge_kutta;
use super::system::evaluate;
use super::tableau::RK4;
use super::{Dynamics, History, Work};
use crate::error::Result;

/// Number of past derivatives the method needs.
pub(super) const PAST: usize = 3;

/// One step from `work.y0` (packed by the caller); leaves `yₙ₊₁` (quaternion not yet
/// normalized) in `work.y_new` and `fₙ` in `work.k[..n]`. `continues` says whether the
/// history belongs to this trajectory and step size (see [`History::continues`]).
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
    let n = work.y0.len();
    let (f_n, rest) = work.k.split_at_mut(n);
    let f_star = &mut rest[..n];
    let (f_1, older) = history.past.split_at(n);
    let (f_2, f_3) = older.split_at(n);
    evaluate(dynamics, t, &work.y0, f_n)?;
    let c = h / 24.0;
    for (((y, y0), f0), ((f1, f2), f3)) in work
        .y_stage
        .iter_mut()
        .zip(&work.y0)
        .zip(f_n.iter())
        .zip(f_1.iter().zip(f_2).zip(f_3))
    {
        *y = y0 + c * (55.0 * f0 - 59.0 * f1 + 37.0 * f2 - 9.0 * f3);
    }
    evaluate(dynamics, t + h, &work.y_stage, f_star)?;
    for (((y, y0), fs), ((f0, f1), f2)) in work
        .y_new
        .iter_mut()
        .zip(&work.y0)
        .zip(f_star.iter())
        .zip(f_n.iter().zip(f_1).zip(f_2))
    {
        *y = y0 + c * (9.0 * fs + 19.0 * f0 - 5.0 * f1 + f2);
    }
    Ok(())
}

/// After a committed step: pushes `fₙ` (in `work.k[..n]`) onto the history, which restarts
/// from this one derivative unless the step `continues` the previous one.
pub(super) fn record(history: &mut History, work: &Work, continues: bool) {
    let n = work.y0.len();
    history.past.copy_within(0..(PAST - 1) * n, n);
    history.past[..n].copy_from_slice(&work.k[..n]);
    history.count = if continues {
        (history.count + 1).min(PAST)
    } else {
        1
    };
}
