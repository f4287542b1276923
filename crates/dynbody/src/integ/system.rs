//! The first-order system the Runge–Kutta and Adams methods integrate, its flat layout, and
//! the exact rotation increment the splitting methods use.
//!
//! The rigid-body part of the state is the fixed-size array
//! `y = [r (3), v (3), Q (4: scalar, x, y, z), ω (3)]` ([`Rigid`]) and its derivative
//! `ẏ = [v, a, [0, −½ω] ⊗ Q, α]`; the extra states `x` and their derivatives `ẋ` are slices
//! of the length given to `Integrator::new` (see the [module documentation](super)).

use nalgebra::{Quaternion, Unit, UnitQuaternion};

use super::{Dynamics, RigidDerivative, RigidState};
use crate::error::{Error, Result};
use crate::math::Vector3;

/// Offset of the position (m) in [`Rigid`].
const POS: usize = 0;
/// Offset of the velocity (m/s); in a derivative, of the acceleration (m/s²).
pub(super) const VEL: usize = 3;
/// Offset of the quaternion components `[s, x, y, z]`; under the Lie-group Runge–Kutta
/// methods a stage state and a stage derivative hold `[0, θ]` and `[0, θ̇]` there instead
/// (`runge_kutta`).
pub(super) const QUAT: usize = 6;
/// Offset of the angular velocity (rad/s, body axes); in a derivative, of the angular
/// acceleration (rad/s²).
pub(super) const OMEGA: usize = 10;
/// Length of the rigid-body part of the state.
pub(super) const RIGID_LEN: usize = 13;

/// The rigid-body part of a flat state or derivative.
pub(super) type Rigid = [f64; RIGID_LEN];

pub(super) fn vector_at(y: &Rigid, at: usize) -> Vector3 {
    Vector3::new(y[at], y[at + 1], y[at + 2])
}

fn put_vector(y: &mut Rigid, at: usize, v: &Vector3) {
    y[at] = v.x;
    y[at + 1] = v.y;
    y[at + 2] = v.z;
}

/// The raw (not normalized) quaternion components.
pub(super) fn quaternion_at(y: &Rigid) -> Quaternion<f64> {
    Quaternion::new(y[QUAT], y[QUAT + 1], y[QUAT + 2], y[QUAT + 3])
}

pub(super) fn put_quaternion(y: &mut Rigid, q: &Quaternion<f64>) {
    y[QUAT] = q.w;
    y[QUAT + 1] = q.i;
    y[QUAT + 2] = q.j;
    y[QUAT + 3] = q.k;
}

/// The rigid part of `state` as a flat array.
pub(super) fn pack(state: &RigidState) -> Rigid {
    let mut y = [0.0; RIGID_LEN];
    pack_rigid(
        &mut y,
        &state.position,
        &state.velocity,
        state.attitude.quaternion(),
        &state.ang_vel,
    );
    y
}

/// Writes a flat array from its pieces (`q` as given, not normalized).
pub(super) fn pack_rigid(y: &mut Rigid, r: &Vector3, v: &Vector3, q: &Quaternion<f64>, w: &Vector3) {
    put_vector(y, POS, r);
    put_vector(y, VEL, v);
    put_quaternion(y, q);
    put_vector(y, OMEGA, w);
}

/// `1/‖q‖`, or `Err` naming `what` if the norm is not finite or zero.
#[inline]
fn inverse_norm(q: &Quaternion<f64>, what: impl FnOnce() -> String) -> Result<f64> {
    let norm = q.norm();
    if !norm.is_finite() {
        return Err(Error::NonFinite { what: what() });
    }
    if norm <= f64::MIN_POSITIVE {
        return Err(Error::InvalidValue {
            what: what(),
            rule: "the attitude quaternion has zero norm".into(),
        });
    }
    Ok(1.0 / norm)
}

/// Normalizes the quaternion of `y` in place (the projection onto ‖Q‖ = 1 after a step).
/// `Err` if its norm is zero or not finite (the step diverged).
pub(super) fn normalize_quaternion(y: &mut Rigid, what: impl FnOnce() -> String) -> Result<()> {
    let q = quaternion_at(y);
    let inv = inverse_norm(&q, what)?;
    put_quaternion(y, &(q * inv));
    Ok(())
}

/// The unit quaternion `Q/‖Q‖` of a stage state, as the dynamics sees it.
#[inline]
fn stage_attitude(q: &Quaternion<f64>) -> Result<UnitQuaternion<f64>> {
    let inv = inverse_norm(q, || "integrator stage attitude quaternion".into())?;
    Ok(Unit::new_unchecked(q * inv))
}

/// Writes `state` from a flat array whose quaternion is already normalized.
pub(super) fn unpack(y: &Rigid, state: &mut RigidState) {
    state.position = vector_at(y, POS);
    state.velocity = vector_at(y, VEL);
    state.attitude = Unit::new_unchecked(quaternion_at(y));
    state.ang_vel = vector_at(y, OMEGA);
}

/// `Q̇ = [0, −½ω] ⊗ Q` (JEOD left-quaternion kinematics, `docs/conventions.md`) for the raw
/// components `q` and the body-axis angular velocity `omega` (rad/s); 1/s.
pub(super) fn quaternion_rate(q: &Quaternion<f64>, omega: &Vector3) -> Quaternion<f64> {
    Quaternion::new(0.0, -0.5 * omega.x, -0.5 * omega.y, -0.5 * omega.z) * q
}

/// Calls the dynamics with `extra_derivative` zeroed first, so that a `Dynamics` that writes
/// nothing for some extra state gives it a zero derivative.
pub(super) fn call<D: Dynamics + ?Sized>(
    dynamics: &mut D,
    t: f64,
    state: &RigidState,
    extra: &[f64],
    extra_derivative: &mut [f64],
) -> Result<RigidDerivative> {
    extra_derivative.fill(0.0);
    dynamics.derivative(t, state, extra, extra_derivative)
}

/// `(dy, dx) = f(t, y, x)` for the first-order system. The dynamics sees the attitude
/// `Q/‖Q‖`; `Q̇` is formed from the raw components (the linear kinematic equation).
#[inline]
pub(super) fn evaluate<D: Dynamics + ?Sized>(
    dynamics: &mut D,
    t: f64,
    y: &Rigid,
    x: &[f64],
    dy: &mut Rigid,
    dx: &mut [f64],
) -> Result<()> {
    let q = quaternion_at(y);
    let state = RigidState {
        position: vector_at(y, POS),
        velocity: vector_at(y, VEL),
        attitude: stage_attitude(&q)?,
        ang_vel: vector_at(y, OMEGA),
    };
    let d = call(dynamics, t, &state, x, dx)?;
    pack_rigid(
        dy,
        &state.velocity,
        &d.acceleration,
        &quaternion_rate(&q, &state.ang_vel),
        &d.angular_acceleration,
    );
    Ok(())
}

/// The rotation vector `θ` (rad, body axes of the step's start attitude) held in the
/// quaternion slots `[0, θ]` of a Lie-group stage state.
pub(super) fn rotation_vector_at(y: &Rigid) -> Vector3 {
    vector_at(y, QUAT + 1)
}

/// Below this rotation angle (rad), `c(φ) = (1 − (φ/2)cot(φ/2))/φ²` of [`dexp_inverse`] is
/// evaluated by its series `1/12 + φ²/720 + φ⁴/30240 + φ⁶/1209600`. The first neglected
/// term, `φ⁸/47900160`, is below 2.1e-16 at φ = 0.1; `c` multiplies `θ × (θ × ω)` of size
/// `φ²|ω|`, so the error in `θ̇` is below 2.1e-18·|ω|. Above it, the closed form loses at
/// most `ε/(φ²/12) ≈ 1.3e-13` of `c` to the cancellation, again below 1e-16·|ω| in `θ̇`.
const SERIES_ANGLE: f64 = 0.1;

/// `dexp⁻¹_θ(ω) = ω + ½ θ × ω + c(|θ|) θ × (θ × ω)`: the rate of the rotation vector `θ`
/// (rad, body axes of the start attitude) of `Q = E(θ) ⊗ Q₀` when the body turns at `ω`
/// (rad/s, body axes of `Q`) under `Q̇ = [0, −½ω] ⊗ Q` (see `runge_kutta`); rad/s.
pub(super) fn dexp_inverse(theta: &Vector3, omega: &Vector3) -> Vector3 {
    let phi2 = theta.norm_squared();
    let c = if phi2 < SERIES_ANGLE * SERIES_ANGLE {
        1.0 / 12.0 + phi2 * (1.0 / 720.0 + phi2 * (1.0 / 30240.0 + phi2 / 1_209_600.0))
    } else {
        let half = 0.5 * phi2.sqrt();
        (1.0 - half / half.tan()) / phi2
    };
    let cross = theta.cross(omega);
    omega + 0.5 * cross + c * theta.cross(&cross)
}

/// `(dy, dx) = f(t, y, x)` for a Lie-group stage: `y` holds `[0, θ]` in its quaternion
/// slots, the stage attitude is `E(θ) ⊗ q0` (`q0` the unit start quaternion), and `dy`
/// receives `[v, a, [0, dexp⁻¹_θ(ω)], α]`.
#[inline]
pub(super) fn evaluate_on_group<D: Dynamics + ?Sized>(
    dynamics: &mut D,
    t: f64,
    y: &Rigid,
    q0: &Quaternion<f64>,
    x: &[f64],
    dy: &mut Rigid,
    dx: &mut [f64],
) -> Result<()> {
    let theta = rotation_vector_at(y);
    // E(θ) ⊗ Q₀ is of unit norm to round-off (both factors are): no renormalization. The
    // first stage (θ = 0) is Q₀ itself. A non-finite θ gives a non-finite attitude, which
    // the step's final check reports.
    let attitude = if theta == Vector3::zeros() {
        *q0
    } else {
        rotation_increment(&theta, 1.0) * q0
    };
    let state = RigidState {
        position: vector_at(y, POS),
        velocity: vector_at(y, VEL),
        attitude: Unit::new_unchecked(attitude),
        ang_vel: vector_at(y, OMEGA),
    };
    let d = call(dynamics, t, &state, x, dx)?;
    let rate = dexp_inverse(&theta, &state.ang_vel);
    pack_rigid(
        dy,
        &state.velocity,
        &d.acceleration,
        &Quaternion::new(0.0, rate.x, rate.y, rate.z),
        &d.angular_acceleration,
    );
    Ok(())
}

/// `y += alpha · x` over the rigid part.
pub(super) fn axpy_rigid(alpha: f64, x: &Rigid, y: &mut Rigid) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// `y += alpha · x` over equal-length slices (the extras).
pub(super) fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// Below this half angle `x` (rad) `cos x` and `sin(x)/x` are evaluated by their Taylor
/// series to `x⁸` (no `sin`/`cos` calls: the increments of a step are usually far below it,
/// e.g. x = 5e-4 for 0.1 rad/s at h = 0.01 s). The first neglected terms, `x¹⁰/10!` and
/// `x¹⁰/11!`, are below 2.7e-20 at x = 0.05: far below the f64 resolution of 1.
const SERIES_HALF_ANGLE: f64 = 0.05;

/// The exact rotation increment for a constant body rate: the left quaternion
/// `E(ω Δt) = [cos(|ω|Δt/2), −sin(|ω|Δt/2)·ω̂]` of a frame turned by `|ω|Δt` about `ω̂`, so
/// that `E ⊗ Q(t)` is the exact solution `Q(t + Δt)` of `Q̇ = [0, −½ω] ⊗ Q` for constant
/// `ω` (rad/s, body axes; the body axes of `Q(t)` and `Q(t + Δt)` agree on `ω̂`). `dt` in s.
pub(super) fn rotation_increment(omega: &Vector3, dt: f64) -> Quaternion<f64> {
    let half_squared = 0.25 * dt * dt * omega.norm_squared();
    let (cosine, sinc) = if half_squared < SERIES_HALF_ANGLE * SERIES_HALF_ANGLE {
        let x2 = half_squared;
        (
            1.0 + x2 * (-1.0 / 2.0 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 / 40_320.0))),
            1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5_040.0 + x2 / 362_880.0))),
        )
    } else {
        let half = half_squared.sqrt();
        (half.cos(), half.sin() / half)
    };
    // −sin(half)·ω̂ = −(sin(half)/half)·(dt/2)·ω.
    let k = -0.5 * dt * sinc;
    Quaternion::new(cosine, k * omega.x, k * omega.y, k * omega.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::LeftQuaternion;

    /// E(ωΔt) must be the left quaternion of a rotation by |ω|Δt about ω̂ (the library's own
    /// `from_axis_angle`), to round-off: components of size ≤ 1 computed along two different
    /// paths (axis normalization, sin/cos of the half angle) agree to a few ulps of 1 (1e-15).
    #[test]
    fn rotation_increment_is_the_axis_angle_left_quaternion() {
        let omega = Vector3::new(0.3, -1.2, 0.7);
        for dt in [1e-9, 1e-5, 0.01, 0.5, 3.0] {
            let e = rotation_increment(&omega, dt);
            let reference = LeftQuaternion::from_axis_angle(omega, omega.norm() * dt, || "ref".into())
                .unwrap()
                .to_scalar_first();
            let got = [e.w, e.i, e.j, e.k];
            for (g, r) in got.iter().zip(reference) {
                assert!((g - r).abs() < 1e-15, "dt {dt}: {got:?} vs {reference:?}");
            }
        }
        // Zero rate: exactly the identity.
        let e = rotation_increment(&Vector3::zeros(), 0.1);
        assert_eq!([e.w, e.i, e.j, e.k], [1.0, 0.0, 0.0, 0.0]);
    }

    /// The increment's derivative at Δt = 0 is the kinematic rate: (E(ωΔt) − 1)/Δt → [0, −½ω],
    /// checked by a forward difference: truncation error Δt·|ω|²/8 = 2.5e-8 for Δt = 1e-7 s and
    /// |ω|² = 2.02 rad²/s², round-off ~1e-16/Δt = 1e-9; tolerance 1e-7.
    #[test]
    fn rotation_increment_matches_the_kinematics() {
        let omega = Vector3::new(0.3, -1.2, 0.7);
        let q0 = Quaternion::new(0.5, 0.5, -0.5, 0.5);
        let dt = 1e-7;
        let fd = (rotation_increment(&omega, dt) * q0 - q0) / dt;
        let rate = quaternion_rate(&q0, &omega);
        assert!((fd - rate).norm() < 1e-7, "{fd:?} vs {rate:?}");
    }

    /// `evaluate` lays out `[v, a, Q̇, α]`, shows the dynamics the normalized attitude, and
    /// forms Q̇ from the raw (non-unit) components.
    #[test]
    fn evaluate_lays_out_the_derivative_and_normalizes_the_stage_attitude() {
        let mut seen_norm = 0.0;
        let mut dynamics = |_t: f64, s: &RigidState, _x: &[f64], dx: &mut [f64]| -> Result<RigidDerivative> {
            seen_norm = s.attitude.quaternion().norm();
            dx[0] = 5.0;
            Ok(RigidDerivative {
                acceleration: Vector3::new(1.0, 2.0, 3.0),
                angular_acceleration: Vector3::new(4.0, 5.0, 6.0),
            })
        };
        let q = Quaternion::new(0.5, 0.5, -0.5, 0.5) * 1.1;
        let (v, w) = (Vector3::new(7.0, 8.0, 9.0), Vector3::new(0.1, 0.2, 0.3));
        let mut y = [0.0; RIGID_LEN];
        pack_rigid(&mut y, &Vector3::zeros(), &v, &q, &w);
        let (mut dy, mut dx) = ([0.0; RIGID_LEN], [9.0]);
        evaluate(&mut dynamics, 0.0, &y, &[1.0], &mut dy, &mut dx).unwrap();
        assert!((seen_norm - 1.0).abs() < 1e-15);
        let qd = quaternion_rate(&q, &w);
        let expected = [
            7.0, 8.0, 9.0, 1.0, 2.0, 3.0, qd.w, qd.i, qd.j, qd.k, 4.0, 5.0, 6.0,
        ];
        assert_eq!(dy, expected);
        assert_eq!(dx, [5.0]);
    }
}
