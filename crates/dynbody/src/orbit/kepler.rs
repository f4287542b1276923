//! Kepler's equation and the conversions between true, eccentric and mean anomalies.
//!
//! | conic | auxiliary anomaly | Kepler's equation | ranges returned |
//! |---|---|---|---|
//! | elliptic, `0 ≤ e < 1` | eccentric anomaly `E` | `M = E − e sin E` | ν, E, M in `[0, 2π)` |
//! | hyperbolic, `e > 1` | hyperbolic anomaly `H` | `M = e sinh H − H` | ν in `(−ν∞, ν∞)`, H and M signed |
//! | parabolic, `e = 1` | parabolic anomaly `D = tan(ν/2)` | `M = D + D³/3` (Barker) | ν in `(−π, π)`, D and M signed |
//!
//! `ν∞ = acos(−1/e)` is the true anomaly of the hyperbola's asymptotes; a negative anomaly
//! means before periapsis passage. The mean anomaly is `n·(t − t_periapsis)` with the mean
//! motion `n = √(μ/|a|³)` (elliptic, hyperbolic) or `n = 2√(μ/p³)` (parabolic), see
//! [`OrbitalElements`](super::OrbitalElements). All angles are in rad.
//!
//! The solvers are Newton's method on the convex branch of each equation (Vallado,
//! *Fundamentals of Astrodynamics and Applications*, 4th ed., Algorithms 2 and 4, with
//! different starting values): by the odd symmetry of the equations only `M ≥ 0` is solved,
//! on which `f(x) = M(x) − M` is increasing and convex (for the elliptic case on `[0, π]`),
//! so from a start bracketed by known bounds every Newton iterate after the first lies on
//! the upper side of the root and the iteration decreases monotonically to it. The start is
//! a cubic approximation near the parabolic limit (`sin E ≈ E − E³/6`, resp. `sinh H ≈ H +
//! H³/6`, solved in closed form) and `M + 0.85 e` (elliptic, Danby's value) or
//! `asinh(M/e)` (hyperbolic) elsewhere. The iteration stops when a step is below 16 ε of the
//! iterate (the quadratic convergence then leaves an error far below one ulp) and fails with
//! [`Error::InvalidValue`](crate::Error::InvalidValue) after [`MAX_ITERATIONS`] steps (over the
//! test grids it needs at most 7).
//!
//! `M(E)` and `M(H)` are evaluated as `(1 − e) sin E + (E − sin E)` and
//! `(e − 1) sinh H + (sinh H − H)`, with `E − sin E` and `sinh H − H` summed as series for
//! `|x| < 2`, so that near periapsis of a near-parabolic orbit, where `E` and `e sin E` nearly
//! cancel, the mean anomaly keeps its relative precision and the solver its accuracy.

use std::f64::consts::PI;

use super::{check_finite, invalid, wrap_pi, wrap_two_pi};
use crate::error::Result;

/// Largest number of Newton iterations the solvers take before reporting non-convergence.
pub const MAX_ITERATIONS: usize = 50;

/// A Newton step smaller than this many ε of the iterate ends the iteration.
const STEP_TOLERANCE: f64 = 16.0 * f64::EPSILON;

/// `1/(2k+3)!` for k = 0..=12: the series of `x − sin x` and `sinh x − x`, used for
/// `|x| <` [`SERIES_LIMIT`]. The first omitted term, `x²⁶/29!` relative to `1/6`, is below
/// 5e-23 there.
const ODD_FACTORIAL_INVERSES: [f64; 13] = [
    1.0 / 6.0,
    1.0 / 120.0,
    1.0 / 5_040.0,
    1.0 / 362_880.0,
    1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
    1.0 / 121_645_100_408_832_000.0,
    1.0 / 51_090_942_171_709_440_000.0,
    1.0 / 25_852_016_738_884_976_640_000.0,
    1.0 / 15_511_210_043_330_985_984_000_000.0,
    1.0 / 10_888_869_450_418_352_160_768_000_000.0,
];

/// Below this |x| (rad) `x − sin x` and `sinh x − x` are summed as series; above it the
/// plain forms lose at most log2((2 + sin 2)/(2 − sin 2)) ≈ 1.4 bits (resp. less for sinh).
const SERIES_LIMIT: f64 = 2.0;

/// `x − sin x` without cancellation for small `|x|`.
fn x_minus_sin(x: f64) -> f64 {
    if x.abs() < SERIES_LIMIT {
        let x2 = x * x;
        let sum = ODD_FACTORIAL_INVERSES
            .iter()
            .rev()
            .fold(0.0, |sum, c| c - x2 * sum);
        x * x2 * sum
    } else {
        x - x.sin()
    }
}

/// `sinh x − x` without cancellation for small `|x|`.
fn sinh_minus_x(x: f64) -> f64 {
    if x.abs() < SERIES_LIMIT {
        let x2 = x * x;
        let sum = ODD_FACTORIAL_INVERSES
            .iter()
            .rev()
            .fold(0.0, |sum, c| c + x2 * sum);
        x * x2 * sum
    } else {
        x.sinh() - x
    }
}

/// Positive root of `x³ + c₁ x − c₀ = 0` with `c₁ > 0`, `c₀ ≥ 0`, in the cancellation-free
/// form `x = 2k sinh(asinh(c₀/(2k³))/3)`, `k = √(c₁/3)` (from `sinh 3φ = 3 sinh φ + 4 sinh³ φ`).
fn depressed_cubic_root(linear: f64, constant: f64) -> f64 {
    let k = (linear / 3.0).sqrt();
    2.0 * k * ((constant / (2.0 * k * k * k)).asinh() / 3.0).sinh()
}

pub(crate) fn check_elliptic_eccentricity(context: &str, eccentricity: f64) -> Result<()> {
    check_finite(|| format!("{context} eccentricity"), eccentricity)?;
    if (0.0..1.0).contains(&eccentricity) {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} eccentricity"),
            format!("must be in [0, 1) for an elliptic orbit (got {eccentricity})"),
        ))
    }
}

pub(crate) fn check_hyperbolic_eccentricity(context: &str, eccentricity: f64) -> Result<()> {
    check_finite(|| format!("{context} eccentricity"), eccentricity)?;
    if eccentricity > 1.0 {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} eccentricity"),
            format!("must be > 1 for a hyperbolic orbit (got {eccentricity})"),
        ))
    }
}

fn check_nonnegative_eccentricity(context: &str, eccentricity: f64) -> Result<()> {
    check_finite(|| format!("{context} eccentricity"), eccentricity)?;
    if eccentricity >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} eccentricity"),
            format!("must be >= 0 (got {eccentricity})"),
        ))
    }
}

/// Newton's method for `function(x).0 = target` on `[lower, upper]`, `function` returning the
/// value and the derivative. See the module doc for why this converges.
fn newton(
    target: f64,
    start: f64,
    lower: f64,
    upper: f64,
    function: impl Fn(f64) -> (f64, f64),
    describe: impl Fn() -> String,
) -> Result<f64> {
    let mut x = start.max(lower).min(upper);
    for _ in 0..MAX_ITERATIONS {
        let (value, slope) = function(x);
        let residual = value - target;
        if residual == 0.0 {
            return Ok(x);
        }
        let next = (x - residual / slope).max(lower).min(upper);
        if !(next.is_finite() && residual.is_finite() && slope.is_finite()) {
            break;
        }
        if (next - x).abs() <= STEP_TOLERANCE * next.abs() {
            return Ok(next);
        }
        x = next;
    }
    Err(invalid(
        describe(),
        format!("Newton iteration did not converge in {MAX_ITERATIONS} iterations"),
    ))
}

// ---------------------------------------------------------------------------------------------
// Elliptic

/// `M = E − e sin E` for an already validated `e`, evaluated without cancellation (module doc).
pub(crate) fn mean_from_eccentric_unchecked(eccentric_anomaly: f64, eccentricity: f64) -> f64 {
    let reduced = wrap_pi(eccentric_anomaly);
    let turns = eccentric_anomaly - reduced;
    turns + ((1.0 - eccentricity) * reduced.sin() + x_minus_sin(reduced))
}

/// `dM/dE = 1 − e cos E = (1 − e) + 2e sin²(E/2)`.
fn mean_slope_eccentric(eccentric_anomaly: f64, eccentricity: f64) -> f64 {
    let half_sine = (0.5 * eccentric_anomaly).sin();
    (1.0 - eccentricity) + 2.0 * eccentricity * half_sine * half_sine
}

/// Mean anomaly `M = E − e sin E` (rad) from the eccentric anomaly `E` (rad) of an elliptic
/// orbit, `0 ≤ e < 1`. `E` may be any finite angle; the result is in `[0, 2π)`.
pub fn mean_from_eccentric(eccentric_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_elliptic_eccentricity("Kepler's equation", eccentricity)?;
    check_finite(|| "eccentric anomaly".into(), eccentric_anomaly)?;
    Ok(wrap_two_pi(mean_from_eccentric_unchecked(
        eccentric_anomaly,
        eccentricity,
    )))
}

pub(crate) fn eccentric_from_mean_unchecked(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    Ok(wrap_two_pi(eccentric_from_mean_signed(
        mean_anomaly,
        eccentricity,
    )?))
}

/// The solution E in `(−π, π]` for M reduced to `(−π, π]` (no loss of precision for small
/// negative M, which `[0, 2π)` would put next to 2π).
fn eccentric_from_mean_signed(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    let reduced = wrap_pi(mean_anomaly);
    let target = reduced.abs();
    if target == 0.0 || eccentricity == 0.0 {
        return Ok(reduced);
    }
    // E − M = e sin E ∈ [0, e] for M ∈ [0, π].
    let lower = target;
    let upper = (target + eccentricity).min(PI);
    let mut start = target + 0.85 * eccentricity;
    if eccentricity > 0.5 && target < 1.0 {
        // (1 − e) E + e E³/6 = M, i.e. E³ + 6(1 − e)/e E − 6M/e = 0.
        let cubic = depressed_cubic_root(
            6.0 * (1.0 - eccentricity) / eccentricity,
            6.0 * target / eccentricity,
        );
        if cubic.is_finite() {
            start = cubic;
        }
    }
    let root = newton(
        target,
        start,
        lower,
        upper,
        |x| {
            (
                mean_from_eccentric_unchecked(x, eccentricity),
                mean_slope_eccentric(x, eccentricity),
            )
        },
        || {
            format!(
                "elliptic Kepler equation for mean anomaly {mean_anomaly} rad, eccentricity {eccentricity}"
            )
        },
    )?;
    Ok(root.copysign(reduced))
}

/// Eccentric anomaly `E` (rad, in `[0, 2π)`) solving Kepler's equation `M = E − e sin E` for
/// the mean anomaly `M` (rad, any finite value; it is reduced modulo 2π) of an elliptic orbit,
/// `0 ≤ e < 1`. Converged to machine precision (module doc).
///
/// # Errors
/// `NonFinite` for NaN or infinite inputs; `InvalidValue` for `e` outside `[0, 1)` or (not
/// expected to happen) if the iteration fails to converge in [`MAX_ITERATIONS`].
pub fn eccentric_from_mean(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_elliptic_eccentricity("Kepler's equation", eccentricity)?;
    check_finite(|| "mean anomaly".into(), mean_anomaly)?;
    eccentric_from_mean_unchecked(mean_anomaly, eccentricity)
}

pub(crate) fn eccentric_from_true_unchecked(true_anomaly: f64, eccentricity: f64) -> f64 {
    // tan(E/2) = √((1 − e)/(1 + e)) tan(ν/2), with the quadrant kept by atan2.
    let half = 0.5 * true_anomaly;
    wrap_two_pi(
        2.0 * ((1.0 - eccentricity).sqrt() * half.sin()).atan2((1.0 + eccentricity).sqrt() * half.cos()),
    )
}

/// Eccentric anomaly `E` (rad, `[0, 2π)`) from the true anomaly `ν` (rad, any finite value)
/// of an elliptic orbit, `0 ≤ e < 1`: `tan(E/2) = √((1 − e)/(1 + e)) tan(ν/2)`.
pub fn eccentric_from_true(true_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_elliptic_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "true anomaly".into(), true_anomaly)?;
    Ok(eccentric_from_true_unchecked(true_anomaly, eccentricity))
}

pub(crate) fn true_from_eccentric_unchecked(eccentric_anomaly: f64, eccentricity: f64) -> f64 {
    let half = 0.5 * eccentric_anomaly;
    wrap_two_pi(
        2.0 * ((1.0 + eccentricity).sqrt() * half.sin()).atan2((1.0 - eccentricity).sqrt() * half.cos()),
    )
}

/// True anomaly `ν` (rad, `[0, 2π)`) from the eccentric anomaly `E` (rad, any finite value)
/// of an elliptic orbit, `0 ≤ e < 1`: `tan(ν/2) = √((1 + e)/(1 − e)) tan(E/2)`.
pub fn true_from_eccentric(eccentric_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_elliptic_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "eccentric anomaly".into(), eccentric_anomaly)?;
    Ok(true_from_eccentric_unchecked(eccentric_anomaly, eccentricity))
}

// ---------------------------------------------------------------------------------------------
// Hyperbolic

/// `M = e sinh H − H` for an already validated `e > 1`, evaluated without cancellation.
pub(crate) fn mean_from_hyperbolic_unchecked(hyperbolic_anomaly: f64, eccentricity: f64) -> f64 {
    let magnitude = hyperbolic_anomaly.abs();
    let value = (eccentricity - 1.0) * magnitude.sinh() + sinh_minus_x(magnitude);
    value.copysign(hyperbolic_anomaly)
}

/// `dM/dH = e cosh H − 1 = (e − 1) cosh H + 2 sinh²(H/2)`.
fn mean_slope_hyperbolic(hyperbolic_anomaly: f64, eccentricity: f64) -> f64 {
    let half_sinh = (0.5 * hyperbolic_anomaly).sinh();
    (eccentricity - 1.0) * hyperbolic_anomaly.cosh() + 2.0 * half_sinh * half_sinh
}

/// Mean anomaly `M = e sinh H − H` (rad, signed) from the hyperbolic anomaly `H` (rad) of a
/// hyperbolic orbit, `e > 1`.
///
/// # Errors
/// `NonFinite` for NaN or infinite inputs, or if `M` overflows (|H| ≳ 710).
pub fn mean_from_hyperbolic(hyperbolic_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_hyperbolic_eccentricity("Kepler's equation", eccentricity)?;
    check_finite(|| "hyperbolic anomaly".into(), hyperbolic_anomaly)?;
    let mean = mean_from_hyperbolic_unchecked(hyperbolic_anomaly, eccentricity);
    check_finite(
        || format!("mean anomaly of hyperbolic anomaly {hyperbolic_anomaly} rad"),
        mean,
    )?;
    Ok(mean)
}

pub(crate) fn hyperbolic_from_mean_unchecked(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    let target = mean_anomaly.abs();
    if target == 0.0 {
        return Ok(mean_anomaly);
    }
    // (e − 1) sinh H ≤ e sinh H − H ≤ e sinh H bound the root by asinh(M/e) and
    // asinh(M/(e − 1)); sinh H ≥ H + H³/6 makes the root of (e − 1) H + e H³/6 = M a second
    // upper bound.
    let lower = (target / eccentricity).asinh();
    let mut upper = (target / (eccentricity - 1.0)).asinh();
    let cubic = depressed_cubic_root(
        6.0 * (eccentricity - 1.0) / eccentricity,
        6.0 * target / eccentricity,
    );
    if cubic.is_finite() {
        upper = upper.min(cubic);
    }
    let upper = upper.max(lower);
    // For M < e the root is near the upper bounds (H ≈ M/(e − 1) or the cubic), beyond it
    // near asinh(M/e).
    let start = if target < eccentricity { upper } else { lower };
    let root = newton(
        target,
        start,
        lower,
        upper,
        |x| {
            (
                mean_from_hyperbolic_unchecked(x, eccentricity),
                mean_slope_hyperbolic(x, eccentricity),
            )
        },
        || {
            format!(
                "hyperbolic Kepler equation for mean anomaly {mean_anomaly} rad, eccentricity {eccentricity}"
            )
        },
    )?;
    Ok(root.copysign(mean_anomaly))
}

/// Hyperbolic anomaly `H` (rad, same sign as `M`) solving `M = e sinh H − H` for the mean
/// anomaly `M` (rad, signed, not reduced) of a hyperbolic orbit, `e > 1`. Converged to
/// machine precision (module doc).
///
/// # Errors
/// `NonFinite` for NaN or infinite inputs; `InvalidValue` for `e ≤ 1` or if the iteration
/// fails (only when `e sinh H` overflows, for `|M|` near `f64::MAX`).
pub fn hyperbolic_from_mean(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_hyperbolic_eccentricity("Kepler's equation", eccentricity)?;
    check_finite(|| "mean anomaly".into(), mean_anomaly)?;
    hyperbolic_from_mean_unchecked(mean_anomaly, eccentricity)
}

/// The true anomaly of the asymptotes of a hyperbola, `ν∞ = acos(−1/e)` (rad, in `(π/2, π)`).
pub(crate) fn asymptote_true_anomaly(eccentricity: f64) -> f64 {
    (-1.0 / eccentricity).acos()
}

pub(crate) fn hyperbolic_from_true_unchecked(true_anomaly: f64, eccentricity: f64) -> Result<f64> {
    let reduced = wrap_pi(true_anomaly);
    // tanh(H/2) = √((e − 1)/(e + 1)) tan(ν/2), below 1 in magnitude exactly inside the asymptotes.
    let half_tanh = ((eccentricity - 1.0) / (eccentricity + 1.0)).sqrt() * (0.5 * reduced).tan();
    if half_tanh.abs() < 1.0 {
        Ok(2.0 * half_tanh.atanh())
    } else {
        Err(invalid(
            "true anomaly",
            format!(
                "must lie strictly between the asymptotes of the hyperbola, |nu| < acos(-1/e) = {} rad for e = {eccentricity} (got {true_anomaly} rad)",
                asymptote_true_anomaly(eccentricity)
            ),
        ))
    }
}

/// Hyperbolic anomaly `H` (rad, signed) from the true anomaly `ν` (rad) of a hyperbolic
/// orbit, `e > 1`: `tanh(H/2) = √((e − 1)/(e + 1)) tan(ν/2)`.
///
/// # Errors
/// `InvalidValue` unless `ν` (reduced to `(−π, π]`) lies strictly between the asymptotes,
/// `|ν| < acos(−1/e)`.
pub fn hyperbolic_from_true(true_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_hyperbolic_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "true anomaly".into(), true_anomaly)?;
    hyperbolic_from_true_unchecked(true_anomaly, eccentricity)
}

pub(crate) fn true_from_hyperbolic_unchecked(hyperbolic_anomaly: f64, eccentricity: f64) -> f64 {
    2.0 * (((eccentricity + 1.0) / (eccentricity - 1.0)).sqrt() * (0.5 * hyperbolic_anomaly).tanh()).atan()
}

/// True anomaly `ν` (rad, in `(−ν∞, ν∞)`) from the hyperbolic anomaly `H` (rad) of a
/// hyperbolic orbit, `e > 1`: `tan(ν/2) = √((e + 1)/(e − 1)) tanh(H/2)`.
pub fn true_from_hyperbolic(hyperbolic_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_hyperbolic_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "hyperbolic anomaly".into(), hyperbolic_anomaly)?;
    Ok(true_from_hyperbolic_unchecked(hyperbolic_anomaly, eccentricity))
}

// ---------------------------------------------------------------------------------------------
// Parabolic

/// Parabolic anomaly `D = tan(ν/2)` from the true anomaly `ν` (rad) of a parabolic orbit.
///
/// # Errors
/// `InvalidValue` for `ν = π` (mod 2π), the point at infinity.
pub fn parabolic_from_true(true_anomaly: f64) -> Result<f64> {
    check_finite(|| "true anomaly".into(), true_anomaly)?;
    parabolic_from_true_unchecked(true_anomaly)
}

pub(crate) fn parabolic_from_true_unchecked(true_anomaly: f64) -> Result<f64> {
    let reduced = wrap_pi(true_anomaly);
    let parabolic = (0.5 * reduced).tan();
    if reduced.abs() < PI && parabolic.is_finite() {
        Ok(parabolic)
    } else {
        Err(invalid(
            "true anomaly",
            format!("must not be pi rad on a parabola (the point at infinity; got {true_anomaly} rad)"),
        ))
    }
}

/// True anomaly `ν = 2 atan D` (rad, in `(−π, π)`) from the parabolic anomaly `D`.
pub fn true_from_parabolic(parabolic_anomaly: f64) -> Result<f64> {
    check_finite(|| "parabolic anomaly".into(), parabolic_anomaly)?;
    Ok(2.0 * parabolic_anomaly.atan())
}

/// Barker's mean anomaly `M = D + D³/3` (rad, signed) from the parabolic anomaly `D`; with
/// the parabolic mean motion `n = 2√(μ/p³)`, `M = n (t − t_periapsis)`.
///
/// # Errors
/// `NonFinite` for a non-finite input or if `M` overflows (`|D|` ≳ 1e102).
pub fn mean_from_parabolic(parabolic_anomaly: f64) -> Result<f64> {
    check_finite(|| "parabolic anomaly".into(), parabolic_anomaly)?;
    let mean = mean_from_parabolic_unchecked(parabolic_anomaly);
    check_finite(
        || format!("mean anomaly of parabolic anomaly {parabolic_anomaly}"),
        mean,
    )?;
    Ok(mean)
}

pub(crate) fn mean_from_parabolic_unchecked(parabolic_anomaly: f64) -> f64 {
    parabolic_anomaly * (1.0 + parabolic_anomaly * parabolic_anomaly / 3.0)
}

pub(crate) fn parabolic_from_mean_unchecked(mean_anomaly: f64) -> f64 {
    // D³ + 3D − 3M = 0: D = 2 sinh(asinh(3M/2)/3), then two Newton polishing steps.
    let mut parabolic = 2.0 * ((1.5 * mean_anomaly).asinh() / 3.0).sinh();
    for _ in 0..2 {
        let residual = mean_from_parabolic_unchecked(parabolic) - mean_anomaly;
        let step = residual / (1.0 + parabolic * parabolic);
        if step.is_finite() {
            parabolic -= step;
        }
    }
    parabolic
}

/// Parabolic anomaly `D` solving Barker's equation `M = D + D³/3` (closed form) for the mean
/// anomaly `M` (rad, signed).
pub fn parabolic_from_mean(mean_anomaly: f64) -> Result<f64> {
    check_finite(|| "mean anomaly".into(), mean_anomaly)?;
    Ok(parabolic_from_mean_unchecked(mean_anomaly))
}

// ---------------------------------------------------------------------------------------------
// Any conic

/// Mean anomaly (rad) from the true anomaly `ν` (rad) for any `e ≥ 0`: elliptic (result in
/// `[0, 2π)`), parabolic (`e = 1`, Barker's `M`) or hyperbolic (signed).
///
/// # Errors
/// `InvalidValue` for `e < 0`, or `ν` outside the asymptotes (hyperbolic) or `ν = π`
/// (parabolic).
pub fn mean_from_true(true_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_nonnegative_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "true anomaly".into(), true_anomaly)?;
    mean_from_true_unchecked(true_anomaly, eccentricity)
}

pub(crate) fn mean_from_true_unchecked(true_anomaly: f64, eccentricity: f64) -> Result<f64> {
    if eccentricity < 1.0 {
        let eccentric = eccentric_from_true_unchecked(true_anomaly, eccentricity);
        Ok(wrap_two_pi(mean_from_eccentric_unchecked(
            eccentric,
            eccentricity,
        )))
    } else if eccentricity > 1.0 {
        let hyperbolic = hyperbolic_from_true_unchecked(true_anomaly, eccentricity)?;
        Ok(mean_from_hyperbolic_unchecked(hyperbolic, eccentricity))
    } else {
        Ok(mean_from_parabolic_unchecked(parabolic_from_true_unchecked(
            true_anomaly,
        )?))
    }
}

/// True anomaly (rad) from the mean anomaly `M` (rad) for any `e ≥ 0`, by Kepler's equation
/// (elliptic, `M` reduced modulo 2π, result in `[0, 2π)`), Barker's equation (`e = 1`, result
/// in `(−π, π)`) or the hyperbolic Kepler equation (result in `(−ν∞, ν∞)`).
pub fn true_from_mean(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    check_nonnegative_eccentricity("anomaly conversion", eccentricity)?;
    check_finite(|| "mean anomaly".into(), mean_anomaly)?;
    true_from_mean_unchecked(mean_anomaly, eccentricity)
}

pub(crate) fn true_from_mean_unchecked(mean_anomaly: f64, eccentricity: f64) -> Result<f64> {
    if eccentricity < 1.0 {
        let eccentric = eccentric_from_mean_unchecked(mean_anomaly, eccentricity)?;
        Ok(true_from_eccentric_unchecked(eccentric, eccentricity))
    } else if eccentricity > 1.0 {
        let hyperbolic = hyperbolic_from_mean_unchecked(mean_anomaly, eccentricity)?;
        Ok(true_from_hyperbolic_unchecked(hyperbolic, eccentricity))
    } else {
        Ok(2.0 * parabolic_from_mean_unchecked(mean_anomaly).atan())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;
    use std::f64::consts::TAU;

    /// The gap between `|x|` and the next larger double: one ulp of `x`.
    fn ulp(x: f64) -> f64 {
        let magnitude = x.abs();
        f64::from_bits(magnitude.to_bits() + 1) - magnitude
    }

    const ELLIPTIC_ECCENTRICITIES: [f64; 15] = [
        0.0, 1e-9, 1e-3, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97, 0.99, 0.999, 0.9999, 0.99999, 0.999999,
    ];

    /// Mean anomalies (rad) of the elliptic grid: near 0, near π, near 2π, a uniform sweep of
    /// [0, 2π), negative and multi-revolution values.
    fn elliptic_mean_anomalies() -> Vec<f64> {
        let mut values = vec![
            0.0, 1e-300, 1e-100, 1e-20, 1e-15, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0, 2.0, 3.0,
        ];
        for offset in [1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 0.0] {
            values.push(PI - offset);
            values.push(PI + offset);
            values.push(TAU - offset - 1e-16);
        }
        values.extend((0..720).map(|k| k as f64 * TAU / 720.0 + 1e-3));
        values.extend([-1e-12, -1e-6, -0.5, -3.0, 10.0, 100.0, -1000.0]);
        values
    }

    /// Kepler's elliptic equation: the residual `E − e sin E − M`, evaluated plainly in
    /// doubles, is at most 4 ulp of the largest of its terms. Tolerance: an exact root leaves
    /// a computed residual of up to ½ ulp from rounding E itself (times the slope
    /// `1 − e cos E ≤ 2`, i.e. 1 ulp of `|E|`), ½ ulp from the product `e sin E`, 1 ulp from
    /// `sin` and ½ ulp from each of the two subtractions: ≈ 3.5 ulp of the largest term.
    #[test]
    fn elliptic_residuals_within_four_ulp() {
        let mut worst = 0.0_f64;
        for &e in &ELLIPTIC_ECCENTRICITIES {
            for &mean in &elliptic_mean_anomalies() {
                let eccentric = eccentric_from_mean(mean, e).unwrap();
                assert!((0.0..TAU).contains(&eccentric), "E = {eccentric} out of [0, 2pi)");
                let raw = eccentric - e * eccentric.sin() - mean;
                // Whole turns between the reduced E and an unreduced M.
                let residual = raw - (raw / TAU).round() * TAU;
                let scale = eccentric.abs().max((e * eccentric.sin()).abs()).max(mean.abs());
                let ulps = residual.abs() / ulp(scale);
                worst = worst.max(ulps);
                assert!(
                    ulps <= 4.0,
                    "e = {e}, M = {mean:e}: residual {residual:e} = {ulps} ulp of {scale:e}"
                );
            }
        }
        eprintln!("elliptic Kepler residual worst: {worst:.2} ulp");
    }

    /// The solver converges on the cancellation-free form of `M(E)`: that form reproduces M to
    /// within 6 ulp of M itself (not only of the larger terms), including for e = 0.99999 and
    /// M → 0 where `E` and `e sin E` agree to five digits. Tolerance: one evaluation of the
    /// form sums positive terms, ≈ 1.5 ulp of M (½ ulp per operation, 1 ulp for sin); the
    /// solver's last iterate carries that noise once (divided by the slope, so 1.5 ulp of M
    /// again when mapped back) and this re-evaluation once more, and E's own rounding adds
    /// ½ ulp of E times the slope `1 − e cos E` ≤ M/E (module doc), ½ ulp of M: ≈ 3.5 ulp,
    /// with sin's last-bit freedom making 6.
    #[test]
    fn elliptic_solver_is_relatively_accurate_near_parabolic_periapsis() {
        let mut worst = 0.0_f64;
        for &e in &ELLIPTIC_ECCENTRICITIES {
            for &mean in &elliptic_mean_anomalies() {
                let reduced = wrap_pi(mean);
                if reduced.abs() > 1.0 || reduced == 0.0 {
                    continue;
                }
                let signed = eccentric_from_mean_signed(reduced, e).unwrap();
                assert_eq!(wrap_two_pi(signed), eccentric_from_mean(reduced, e).unwrap());
                let back = mean_from_eccentric_unchecked(signed, e);
                let ulps = (back - reduced).abs() / ulp(reduced);
                worst = worst.max(ulps);
                assert!(ulps <= 6.0, "e = {e}, M = {reduced:e}: M(E) off by {ulps} ulp");
            }
        }
        eprintln!("elliptic M(E(M)) worst, small M: {worst:.2} ulp of M");
    }

    /// The series branch of `x − sin x` and `sinh x − x` agrees with the plain formula at the
    /// switch (|x| = 2, where the plain form loses under 2 bits) to 16 ε relative, and with
    /// the leading series terms for tiny x to 2 ulp.
    #[test]
    fn cancellation_free_series_match_the_plain_forms() {
        for x in [1.999_999_999_f64, 2.0 - 1e-15, -1.999_999_999] {
            let plain = x - f64::sin(x);
            assert!((x_minus_sin(x) - plain).abs() <= 16.0 * f64::EPSILON * plain.abs());
            let plain = f64::sinh(x) - x;
            assert!((sinh_minus_x(x) - plain).abs() <= 16.0 * f64::EPSILON * plain.abs());
        }
        // Three leading terms: the fourth, x⁹/9!, is below 2e-23 of the first for |x| ≤ 1e-3.
        for x in [1e-3_f64, 1e-5, -1e-8] {
            let leading = x * x * x / 6.0 - x.powi(5) / 120.0 + x.powi(7) / 5040.0;
            // 2 ulp: both sides are sums of three rounded terms (½ ulp per operation).
            assert!((x_minus_sin(x) - leading).abs() <= 2.0 * ulp(leading));
            let leading = x * x * x / 6.0 + x.powi(5) / 120.0 + x.powi(7) / 5040.0;
            assert!((sinh_minus_x(x) - leading).abs() <= 2.0 * ulp(leading));
        }
    }

    const HYPERBOLIC_ECCENTRICITIES: [f64; 12] = [
        1.0 + 1e-9,
        1.0001,
        1.01,
        1.1,
        1.5,
        2.0,
        3.0,
        5.0,
        7.5,
        10.0,
        15.0,
        20.0,
    ];

    fn hyperbolic_mean_anomalies() -> Vec<f64> {
        let mut values = vec![
            0.0, 1e-300, 1e-15, 1e-12, 1e-9, 1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 5.0,
        ];
        values.extend((0..=300).map(|k| 10f64.powf(-2.0 + 5.0 * k as f64 / 300.0)));
        values.extend([10.0, 30.0, 100.0, 300.0, 999.0, 1000.0]);
        let negatives: Vec<f64> = values.iter().map(|m| -m).collect();
        values.extend(negatives);
        values
    }

    /// Kepler's hyperbolic equation for e up to 20 and |M| up to 1e3: the residual
    /// `e sinh H − H − M`, evaluated plainly, is at most 4 ulp of the largest term plus the
    /// residual that rounding H to a double alone causes, `(e cosh H − 1)·½ ulp(H)`. That
    /// second part is unavoidable: the slope is ≈ |M| for large H, so one ulp of H moves the
    /// residual by up to about H/2 ulp of M (≈ 2.3 ulp at H ≈ 4.6, e = 20, M = 1e3). The 4 ulp
    /// count the roundings of `sinh` (1 ulp, times e over the product's own ½ ulp) and of the
    /// two subtractions. Also reported: the worst plain residual in ulp of the largest term.
    #[test]
    fn hyperbolic_residuals_within_four_ulp() {
        let (mut worst, mut worst_plain) = (0.0_f64, 0.0_f64);
        for &e in &HYPERBOLIC_ECCENTRICITIES {
            for &mean in &hyperbolic_mean_anomalies() {
                let hyperbolic = hyperbolic_from_mean(mean, e).unwrap();
                assert_eq!(hyperbolic.signum(), mean.signum(), "H and M share their sign");
                let residual = e * hyperbolic.sinh() - hyperbolic - mean;
                let scale = (e * hyperbolic.sinh())
                    .abs()
                    .max(hyperbolic.abs())
                    .max(mean.abs());
                let rounding_of_h = (e * hyperbolic.cosh() - 1.0) * 0.5 * ulp(hyperbolic);
                let ulps = (residual.abs() - rounding_of_h).max(0.0) / ulp(scale);
                worst = worst.max(ulps);
                worst_plain = worst_plain.max(residual.abs() / ulp(scale));
                assert!(
                    ulps <= 4.0,
                    "e = {e}, M = {mean:e}: residual {residual:e}, {ulps} ulp beyond H's rounding"
                );
            }
        }
        eprintln!(
            "hyperbolic Kepler residual worst: {worst:.2} ulp beyond H's own rounding ({worst_plain:.2} ulp plain)"
        );
    }

    /// As for the ellipse: the cancellation-free `M(H)` reproduces M to 6 ulp of M for
    /// |M| ≤ 1 (where `e sinh H` and H nearly cancel when e → 1); same error count.
    #[test]
    fn hyperbolic_solver_is_relatively_accurate_near_parabolic_periapsis() {
        let mut worst = 0.0_f64;
        for &e in &HYPERBOLIC_ECCENTRICITIES {
            for &mean in hyperbolic_mean_anomalies()
                .iter()
                .filter(|m| m.abs() <= 1.0 && **m != 0.0)
            {
                let hyperbolic = hyperbolic_from_mean(mean, e).unwrap();
                let back = mean_from_hyperbolic_unchecked(hyperbolic, e);
                let ulps = (back - mean).abs() / ulp(mean);
                worst = worst.max(ulps);
                assert!(ulps <= 6.0, "e = {e}, M = {mean:e}: M(H) off by {ulps} ulp");
            }
        }
        eprintln!("hyperbolic M(H(M)) worst, |M| <= 1: {worst:.2} ulp of M");
    }

    /// Barker's equation in closed form: the residual `D + D³/3 − M` is within 4 ulp of the
    /// largest term (same rounding count as the elliptic case; slope `1 + D²`).
    #[test]
    fn parabolic_residuals_within_four_ulp() {
        for mean in [0.0, 1e-300, 1e-12, 1e-3, 0.5, 1.0, 3.0, 100.0, 1e6, -2.0, -1e-9] {
            let parabolic = parabolic_from_mean(mean).unwrap();
            let cube = parabolic * parabolic * parabolic / 3.0;
            let residual = parabolic + cube - mean;
            let rounding_of_d = (1.0 + parabolic * parabolic) * 0.5 * ulp(parabolic);
            let scale = parabolic.abs().max(cube.abs()).max(mean.abs());
            assert!(
                (residual.abs() - rounding_of_d).max(0.0) <= 4.0 * ulp(scale),
                "M = {mean}: residual {residual:e}"
            );
        }
    }

    /// `dν/dM = (1 + e cos ν)² / |1 − e²|^{3/2}`: how much an error in M moves ν.
    fn true_per_mean(true_anomaly: f64, e: f64) -> f64 {
        let factor = 1.0 + e * true_anomaly.cos();
        factor * factor / (1.0 - e * e).abs().powf(1.5)
    }

    /// ν → E → ν and ν → M → ν for ellipses. Tolerance per point: 16 ε × 2π (a few roundings
    /// of angles up to 2π) times `1 + dν/dM` (the amplification of M's error into ν; dν/dE
    /// is never larger), i.e. the conditioning of the inverse map.
    #[test]
    fn elliptic_anomaly_round_trips() {
        let mut worst = 0.0_f64;
        for &e in &[0.0, 1e-6, 0.1, 0.5, 0.9, 0.99] {
            for k in 0..1000 {
                let true_anomaly = k as f64 * TAU / 1000.0;
                let eccentric = eccentric_from_true(true_anomaly, e).unwrap();
                let via_eccentric = true_from_eccentric(eccentric, e).unwrap();
                let mean = mean_from_true(true_anomaly, e).unwrap();
                let via_mean = true_from_mean(mean, e).unwrap();
                let tolerance = 16.0 * f64::EPSILON * TAU * (1.0 + true_per_mean(true_anomaly, e));
                for back in [via_eccentric, via_mean] {
                    let error = wrap_pi(back - true_anomaly).abs();
                    worst = worst.max(error / tolerance);
                    assert!(
                        error <= tolerance,
                        "e = {e}, nu = {true_anomaly}: {error:e} > {tolerance:e}"
                    );
                }
                // M(E) agrees with the plain form to 4 ulp of 2π (plain form's own rounding).
                assert!(wrap_pi(mean - (eccentric - e * eccentric.sin())).abs() <= 4.0 * ulp(TAU));
            }
        }
        eprintln!("elliptic anomaly round trips worst: {worst:.3} of tolerance");
    }

    /// ν → H → ν and ν → M → ν for hyperbolas, ν up to 0.999 of the asymptote, and the
    /// parabola. Tolerance: 16 ε × max(1, |ν|) for the angle roundings, plus M's relative
    /// round-off 16 ε |M| amplified by dν/dM (which falls to 0 at the asymptotes).
    #[test]
    fn hyperbolic_and_parabolic_anomaly_round_trips() {
        let mut worst = 0.0_f64;
        for &e in &[1.0 + 1e-6, 1.1, 1.5, 2.0, 5.0, 20.0] {
            let asymptote = asymptote_true_anomaly(e);
            for k in -500..=500 {
                let true_anomaly = 0.999 * asymptote * k as f64 / 500.0;
                let hyperbolic = hyperbolic_from_true(true_anomaly, e).unwrap();
                let via_hyperbolic = true_from_hyperbolic(hyperbolic, e).unwrap();
                let mean = mean_from_true(true_anomaly, e).unwrap();
                assert_eq!(mean, mean_from_hyperbolic(hyperbolic, e).unwrap());
                let via_mean = true_from_mean(mean, e).unwrap();
                let tolerance = 16.0
                    * f64::EPSILON
                    * (1.0 + true_anomaly.abs() + mean.abs() * true_per_mean(true_anomaly, e));
                for back in [via_hyperbolic, via_mean] {
                    let error = (back - true_anomaly).abs();
                    worst = worst.max(error / tolerance);
                    assert!(
                        error <= tolerance,
                        "e = {e}, nu = {true_anomaly}: {error:e} > {tolerance:e}"
                    );
                }
            }
        }
        for k in -99..=99 {
            let true_anomaly = PI * k as f64 / 100.0;
            let parabolic = parabolic_from_true(true_anomaly).unwrap();
            let mean = mean_from_true(true_anomaly, 1.0).unwrap();
            assert_eq!(mean, mean_from_parabolic(parabolic).unwrap());
            let back = true_from_mean(mean, 1.0).unwrap();
            assert_eq!(true_from_parabolic(parabolic).unwrap(), 2.0 * parabolic.atan());
            // Same tolerance form, with dν/dM = 2/(1 + D²)² ≤ 2.
            let tolerance = 16.0 * f64::EPSILON * (1.0 + true_anomaly.abs() + 2.0 * mean.abs());
            assert!(
                (back - true_anomaly).abs() <= tolerance,
                "parabola nu = {true_anomaly}"
            );
        }
        eprintln!("hyperbolic anomaly round trips worst: {worst:.3} of tolerance");
    }

    /// e = 0 is the identity; e sin E = E − M and e sinh H = H + M for the hyperbola at
    /// moderate anomalies (spot values, 4 ulp as in the residual tests).
    #[test]
    fn special_values() {
        for mean in [0.0, 0.3, 3.0, 6.0] {
            assert_eq!(eccentric_from_mean(mean, 0.0).unwrap(), mean);
            assert_eq!(true_from_mean(mean, 0.0).unwrap(), mean);
        }
        assert_eq!(eccentric_from_mean(PI, 0.7).unwrap(), PI);
        assert_eq!(hyperbolic_from_mean(0.0, 3.0).unwrap(), 0.0);
        assert_eq!(true_from_hyperbolic(0.0, 3.0).unwrap(), 0.0);
        // Large |M| beyond the tested range still gives a finite root or a typed error.
        for mean in [1e10, 1e100, 1e300, f64::MAX] {
            match hyperbolic_from_mean(mean, 1.5) {
                Ok(h) => assert!(h.is_finite() && h > 0.0),
                Err(error) => assert!(matches!(error, Error::InvalidValue { .. })),
            }
        }
    }

    #[test]
    fn invalid_inputs_are_typed_errors() {
        let invalid_naming = |result: Result<f64>, word: &str| match result {
            Err(Error::InvalidValue { what, rule }) => {
                assert!(
                    what.contains(word) || rule.contains(word),
                    "{what}: {rule} lacks '{word}'"
                )
            }
            other => panic!("expected InvalidValue, got {other:?}"),
        };
        invalid_naming(eccentric_from_mean(1.0, 1.0), "eccentricity");
        invalid_naming(eccentric_from_mean(1.0, -0.1), "eccentricity");
        invalid_naming(true_from_eccentric(1.0, 1.5), "[0, 1)");
        invalid_naming(hyperbolic_from_mean(1.0, 1.0), "> 1");
        invalid_naming(hyperbolic_from_mean(1.0, 0.5), "hyperbolic");
        invalid_naming(mean_from_true(1.0, -1.0), ">= 0");
        invalid_naming(
            hyperbolic_from_true(asymptote_true_anomaly(2.0) + 1e-3, 2.0),
            "asymptotes",
        );
        invalid_naming(
            hyperbolic_from_true(-asymptote_true_anomaly(2.0), 2.0),
            "asymptotes",
        );
        invalid_naming(mean_from_true(3.0, 2.0), "asymptotes");
        invalid_naming(parabolic_from_true(PI), "infinity");
        invalid_naming(mean_from_true(-PI, 1.0), "infinity");
        let non_finite =
            |result: Result<f64>| assert!(matches!(result, Err(Error::NonFinite { .. })), "{result:?}");
        non_finite(eccentric_from_mean(f64::NAN, 0.5));
        non_finite(eccentric_from_mean(1.0, f64::NAN));
        non_finite(hyperbolic_from_mean(f64::INFINITY, 2.0));
        non_finite(true_from_mean(f64::NAN, 0.1));
        non_finite(mean_from_true(0.1, f64::INFINITY));
        non_finite(parabolic_from_mean(f64::NAN));
        non_finite(mean_from_parabolic(1e200));
        non_finite(mean_from_hyperbolic(800.0, 2.0));
    }
}
