//! The integrators (`dynbody::integ`): convergence order of every kind on an analytic
//! problem and on a coupled rigid-body problem, conservation laws of the torque-free rigid
//! body (spec eq. 3.19 with zero torque), bounded energy error of the splitting methods,
//! multistep restarts, failure atomicity, and an allocation-free step.
//!
//! Run in release mode (`cargo test --release -p dynbody --test integrators`): the
//! conservation test takes 10⁶ RK4 steps.

use dynbody::integ::{
    AttitudeIntegration, Dynamics, Integrator, IntegratorKind, RigidDerivative, RigidState,
};
use dynbody::math::{LeftQuaternion, Vector3};
use dynbody::{Error, Result};
use nalgebra::UnitQuaternion;

#[path = "support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations_on_this_thread;

// ---------- problem 1: damped 3-D oscillator + constant spin + two extra states ----------

/// `a = −k r − c v` (m/s², integration axes; isotropic, so each axis is a scalar damped
/// oscillator), `α = 0` (spin at constant body rate), extras `ẏ₀ = −y₀` and `ẏ₁ = cos t`
/// (the second checks that every stage is evaluated at its own time).
#[derive(Debug, Clone, Copy)]
struct OscillatorSpin {
    /// Stiffness, 1/s².
    k: f64,
    /// Damping, 1/s.
    c: f64,
}

impl Dynamics for OscillatorSpin {
    fn derivative(&mut self, t: f64, s: &RigidState, x: &[f64], dx: &mut [f64]) -> Result<RigidDerivative> {
        dx[0] = -x[0];
        dx[1] = t.cos();
        Ok(RigidDerivative {
            acceleration: -self.k * s.position - self.c * s.velocity,
            angular_acceleration: Vector3::zeros(),
        })
    }
}

/// Initial position (m), velocity (m/s), body rate (rad/s) and extras.
const R0: [f64; 3] = [1.0, -0.5, 0.25];
const V0: [f64; 3] = [0.0, 0.8, -0.3];
const OMEGA0: [f64; 3] = [0.3, -0.2, 0.5];
const X0: [f64; 2] = [1.0, 0.5];

fn q0() -> UnitQuaternion<f64> {
    *LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, -1.0), 0.8, || "q0".into())
        .unwrap()
        .as_unit_quaternion()
}

type Solution = (RigidState, Vec<f64>);

fn initial_oscillator() -> Solution {
    (
        RigidState {
            position: Vector3::from(R0),
            velocity: Vector3::from(V0),
            attitude: q0(),
            ang_vel: Vector3::from(OMEGA0),
        },
        X0.to_vec(),
    )
}

/// The analytic solution at `t` (s): per axis, with β = c/2 and ω_d = √(k − β²),
/// `r = e^{−βt}(r₀ cos ω_d t + (v₀ + β r₀)/ω_d sin ω_d t)`,
/// `v = e^{−βt}(v₀ cos ω_d t − (β v₀ + k r₀)/ω_d sin ω_d t)`; `Q(t) = E(ω t) ⊗ Q₀` built with
/// the library's axis-angle constructor (independent of the integrators' exponential map);
/// `y₀ = y₀(0) e^{−t}`, `y₁ = y₁(0) + sin t`.
fn exact_oscillator(p: OscillatorSpin, t: f64) -> Solution {
    let beta = 0.5 * p.c;
    let wd = (p.k - beta * beta).sqrt();
    let (r0, v0) = (Vector3::from(R0), Vector3::from(V0));
    let (cos, sin, decay) = ((wd * t).cos(), (wd * t).sin(), (-beta * t).exp());
    let r = decay * (r0 * cos + (v0 + beta * r0) / wd * sin);
    let v = decay * (v0 * cos - (beta * v0 + p.k * r0) / wd * sin);
    let omega = Vector3::from(OMEGA0);
    let turn = LeftQuaternion::from_axis_angle(omega, omega.norm() * t, || "turn".into()).unwrap();
    let q = LeftQuaternion::from_unit_quaternion(q0()).then(&turn);
    (
        RigidState {
            position: r,
            velocity: v,
            attitude: *q.as_unit_quaternion(),
            ang_vel: omega,
        },
        vec![X0[0] * (-t).exp(), X0[1] + t.sin()],
    )
}

// ---------- problem 2: torque-free asymmetric rigid body, optionally with thrust ----------

/// Spec eq. 3.19 with zero torque: `ω̇ = I⁻¹(−ω × Iω)` (rad/s², body axes) for a diagonal
/// inertia `I` (kg·m², body axes); translational acceleration `T_IBᵀ f_B` from a constant
/// body-fixed specific thrust `f_B` (m/s², body axes), which couples translation to attitude.
#[derive(Debug, Clone, Copy)]
struct TorqueFree {
    inertia: Vector3,
    thrust_body: Vector3,
}

impl Dynamics for TorqueFree {
    fn derivative(
        &mut self,
        _t: f64,
        s: &RigidState,
        _x: &[f64],
        _dx: &mut [f64],
    ) -> Result<RigidDerivative> {
        let w = s.ang_vel;
        let l = self.inertia.component_mul(&w);
        Ok(RigidDerivative {
            acceleration: s.attitude.inverse_transform_vector(&self.thrust_body),
            angular_acceleration: (-w.cross(&l)).component_div(&self.inertia),
        })
    }
}

const INERTIA: [f64; 3] = [100.0, 200.0, 300.0];

fn torque_free_start(omega: [f64; 3]) -> RigidState {
    RigidState {
        position: Vector3::zeros(),
        velocity: Vector3::zeros(),
        attitude: q0(),
        ang_vel: Vector3::from(omega),
    }
}

// ---------- helpers ----------

/// Runs `steps` steps of `h` (s) from t = 0 with the start time of step i computed as
/// `i·h` (exact for the dyadic steps used), as a caller with its own clock would.
fn run<D: Dynamics>(
    kind: IntegratorKind,
    dynamics: &mut D,
    start: Solution,
    h: f64,
    steps: usize,
) -> Solution {
    run_with(kind, AttitudeIntegration::default(), dynamics, start, h, steps)
}

/// [`run`] with the attitude integrated as `attitude` says.
fn run_with<D: Dynamics>(
    kind: IntegratorKind,
    attitude: AttitudeIntegration,
    dynamics: &mut D,
    start: Solution,
    h: f64,
    steps: usize,
) -> Solution {
    let (mut state, mut extra) = start;
    let mut integ = Integrator::with_attitude(kind, extra.len(), attitude);
    for i in 0..steps {
        integ
            .step(i as f64 * h, h, &mut state, &mut extra, dynamics)
            .unwrap();
    }
    (state, extra)
}

/// Global errors: translation |Δr| + |Δv| (m + m/s; the problems are scaled so that both
/// are of order 1), rotation = attitude angle (rad) + |Δω| (rad/s), extras = max over the
/// extras of the error relative to the exact magnitude where it is below 1 (so that the
/// decaying e^{−t} keeps its weight) and absolute otherwise.
#[derive(Debug, Clone, Copy)]
struct Errors {
    translation: f64,
    rotation: f64,
    extra: f64,
}

fn errors(got: &Solution, exact: &Solution) -> Errors {
    let qa = LeftQuaternion::from_unit_quaternion(got.0.attitude);
    let qb = LeftQuaternion::from_unit_quaternion(exact.0.attitude);
    Errors {
        translation: (got.0.position - exact.0.position).norm() + (got.0.velocity - exact.0.velocity).norm(),
        rotation: qa.angle_to(&qb) + (got.0.ang_vel - exact.0.ang_vel).norm(),
        extra: got
            .1
            .iter()
            .zip(&exact.1)
            .map(|(x, y)| (x - y).abs() / y.abs().clamp(f64::MIN_POSITIVE, 1.0))
            .fold(0.0, f64::max),
    }
}

/// Errors below this are treated as round-off and give no order estimate. Origin: the
/// convergence runs take at most 1024 steps; each step commits a few roundings of O(1)
/// numbers (ε = 1.1e-16), so accumulated round-off stays below ~1024 · ε ≈ 1.1e-13.
const ROUND_OFF: f64 = 1e-13;

/// The order estimates log₂(e(h)/e(h/2)) and log₂(e(h/2)/e(h/4)) whose smaller error is
/// above round-off.
fn orders(e: [f64; 3]) -> Vec<f64> {
    e.windows(2)
        .filter(|w| w[1] > ROUND_OFF)
        .map(|w| (w[0] / w[1]).log2())
        .collect()
}

/// All bits of a state and its extras (for bit-for-bit comparisons).
fn bits(state: &RigidState, extra: &[f64]) -> Vec<u64> {
    let q = state.attitude.quaternion();
    state
        .position
        .iter()
        .chain(state.velocity.iter())
        .chain([q.w, q.i, q.j, q.k].iter())
        .chain(state.ang_vel.iter())
        .chain(extra)
        .map(|v| v.to_bits())
        .collect()
}

fn is_exponential_map(kind: IntegratorKind) -> bool {
    matches!(
        kind,
        IntegratorKind::SymplecticEuler | IntegratorKind::VelocityVerlet | IntegratorKind::Beeman
    )
}

/// The kinds `AttitudeIntegration` applies to (the explicit Runge–Kutta methods).
fn is_runge_kutta(kind: IntegratorKind) -> bool {
    matches!(
        kind,
        IntegratorKind::Euler
            | IntegratorKind::Rk2Heun
            | IntegratorKind::Rk2Midpoint
            | IntegratorKind::Rk4
            | IntegratorKind::Rkf45
            | IntegratorKind::Rkf78
    )
}

/// Whether `kind` with `attitude` turns a body at constant rate exactly: the splitting
/// methods (exact exponential drift) and the Runge–Kutta methods on the rotation group.
fn keeps_constant_spin_exact(kind: IntegratorKind, attitude: AttitudeIntegration) -> bool {
    is_exponential_map(kind) || (is_runge_kutta(kind) && attitude == AttitudeIntegration::LieGroup)
}

/// The attitude choices that change `kind`'s results (one for the kinds it does not apply to).
fn attitudes_of(kind: IntegratorKind) -> &'static [AttitudeIntegration] {
    if is_runge_kutta(kind) {
        &AttitudeIntegration::ALL
    } else {
        &[AttitudeIntegration::LieGroup]
    }
}

// ---------- convergence ----------

/// Base steps (s) per kind for problem 1 (end time 8 s): (translation and rotation, extras).
/// Chosen so that e(h/4) stays well above round-off while h is in the asymptotic range. For
/// Rkf78 the extras need a smaller step: its error on ẏ = −y has a large h⁹ term (the
/// estimate from h = 0.5 s is 8.35), and at h/4 = 0.0625 s the error (~2e-15) is round-off,
/// so only the first ratio (h = 0.25 s → 0.125 s) is above `ROUND_OFF` and tested.
fn base_steps(kind: IntegratorKind) -> (f64, f64) {
    match kind {
        IntegratorKind::Euler | IntegratorKind::SymplecticEuler => (1.0 / 32.0, 1.0 / 32.0),
        IntegratorKind::Rk2Heun
        | IntegratorKind::Rk2Midpoint
        | IntegratorKind::VelocityVerlet
        | IntegratorKind::Beeman => (1.0 / 16.0, 1.0 / 16.0),
        IntegratorKind::Rk4 => (1.0 / 8.0, 1.0 / 8.0),
        IntegratorKind::Rkf45 => (0.25, 0.25),
        IntegratorKind::Rkf78 => (1.0, 0.25),
        IntegratorKind::Abm4 => (1.0 / 32.0, 1.0 / 32.0),
    }
}

/// Every kind, on problem 1 without and with damping (the damping makes the acceleration
/// depend on velocity, which the splitting methods handle with their predictors): the
/// measured orders of translation and extras are within 0.3 of `kind.order()`; the rotation
/// (constant body rate) is of at least that order (explicit Euler's normalized step is even
/// of order 2 on it, and odd-order RK methods gain one order), and exact to round-off for
/// the exponential-map methods.
#[test]
fn convergence_order_of_every_kind_on_the_analytic_problem() {
    const T_END: f64 = 8.0;
    for c in [0.0, 0.1] {
        let p = OscillatorSpin { k: 1.0, c };
        let exact = exact_oscillator(p, T_END);
        for (kind, &attitude) in IntegratorKind::ALL
            .into_iter()
            .flat_map(|k| attitudes_of(k).iter().map(move |a| (k, a)))
        {
            let (h_main, h_extra) = base_steps(kind);
            let errs = |h0: f64| -> [Errors; 3] {
                [h0, h0 / 2.0, h0 / 4.0].map(|h| {
                    let got = run_with(
                        kind,
                        attitude,
                        &mut p.clone(),
                        initial_oscillator(),
                        h,
                        (T_END / h) as usize,
                    );
                    errors(&got, &exact)
                })
            };
            let main = errs(h_main);
            let extra = if h_extra == h_main { main } else { errs(h_extra) };
            let p_theory = f64::from(kind.order());
            let translation = orders(main.map(|e| e.translation));
            let rotation = orders(main.map(|e| e.rotation));
            let extras = orders(extra.map(|e| e.extra));
            println!(
                "c = {c}: {:16} {attitude:10} order {p_theory}: translation {translation:.3?} (e = {:.3e}), \
                 extras {extras:.3?} (e = {:.3e}), rotation {rotation:.3?} (e = {:.3e})",
                kind.name(),
                main[2].translation,
                extra[2].extra,
                main[2].rotation
            );
            assert_eq!(
                translation.len(),
                2,
                "{}: translation errors at round-off",
                kind.name()
            );
            assert!(
                !extras.is_empty(),
                "{}: extra-state errors at round-off",
                kind.name()
            );
            for (what, measured) in [("translation", &translation), ("extras", &extras)] {
                for m in measured {
                    assert!(
                        (m - p_theory).abs() <= 0.3,
                        "c = {c}: {} {what}: measured order {m:.3}, theory {p_theory}",
                        kind.name()
                    );
                }
            }
            if keeps_constant_spin_exact(kind, attitude) {
                for e in main {
                    assert!(
                        e.rotation <= ROUND_OFF,
                        "{}: constant spin not exact: {:e}",
                        kind.name(),
                        e.rotation
                    );
                }
            } else {
                for m in &rotation {
                    assert!(
                        *m >= p_theory - 0.3,
                        "{}: rotation order {m:.3} < {p_theory}",
                        kind.name()
                    );
                }
            }
        }
    }
}

/// Every kind on the torque-free asymmetric body (ω0 = [1, 0.2, −0.5] rad/s, so the rate
/// varies and the gyroscopic acceleration depends on ω) with a body-fixed thrust of
/// 0.1 m/s² (translation depends on attitude), for 16 s, against an Rkf78 solution at
/// h = 1/256 s (error ~1e-13, from the same table at its smallest steps). Measured orders of
/// translation and rotation must be at least `order − 0.3`, and at most `order + 0.5`: the
/// upper margin is wider than in the analytic test because Rkf78's h⁹ term still raises
/// its estimate at |ω|h ≈ 0.55 (measured 8.41 for the rotation from h = 1 s), while any
/// smaller step puts its errors at the reference's round-off.
#[test]
fn convergence_order_of_every_kind_on_the_coupled_torque_free_body() {
    const T_END: f64 = 16.0;
    let mut dynamics = TorqueFree {
        inertia: Vector3::from(INERTIA),
        thrust_body: Vector3::new(0.1, 0.0, 0.0),
    };
    let start = (torque_free_start([1.0, 0.2, -0.5]), Vec::new());
    let reference = run(
        IntegratorKind::Rkf78,
        &mut dynamics,
        start.clone(),
        1.0 / 256.0,
        4096,
    );
    for (kind, &attitude) in IntegratorKind::ALL
        .into_iter()
        .flat_map(|k| attitudes_of(k).iter().map(move |a| (k, a)))
    {
        let h0 = match kind {
            IntegratorKind::Euler | IntegratorKind::SymplecticEuler => 1.0 / 32.0,
            IntegratorKind::Rk2Heun | IntegratorKind::Rk2Midpoint | IntegratorKind::Rk4 => 1.0 / 8.0,
            IntegratorKind::Rkf45 => 0.25,
            IntegratorKind::Rkf78 => 1.0,
            IntegratorKind::Abm4 | IntegratorKind::VelocityVerlet | IntegratorKind::Beeman => 1.0 / 16.0,
        };
        let e = [h0, h0 / 2.0, h0 / 4.0].map(|h| {
            let got = run_with(
                kind,
                attitude,
                &mut dynamics,
                start.clone(),
                h,
                (T_END / h) as usize,
            );
            errors(&got, &reference)
        });
        let p = f64::from(kind.order());
        let translation = orders(e.map(|e| e.translation));
        let rotation = orders(e.map(|e| e.rotation));
        println!(
            "torque-free: {:16} {attitude:10} order {p}: translation {translation:.3?}, rotation {rotation:.3?}",
            kind.name()
        );
        for (what, measured) in [("translation", &translation), ("rotation", &rotation)] {
            assert_eq!(measured.len(), 2, "{} {what}: errors at round-off", kind.name());
            for m in measured {
                assert!(
                    *m >= p - 0.3 && *m <= p + 0.5,
                    "{} {attitude} {what}: measured order {m:.3}, theory {p}",
                    kind.name()
                );
            }
        }
    }
}

/// A body spinning at a constant ω = 1 rad/s (about an oblique axis; no torque, spherical
/// inertia, so ω̇ = 0 exactly) for 10⁴ steps of 0.01 s (100 rad) keeps its exact attitude
/// `E(ω t) ⊗ Q₀` to 1e-13 rad with every Runge–Kutta method on the rotation group (issue
/// 15): every stage's rotation vector is parallel to ω, so `dexp⁻¹` returns ω and each step
/// is the exact rotation; what remains is the round-off of 10⁴ quaternion products and
/// normalizations, a random walk of ~1e-16 per step, ≈ 1e-14 rad. The component scheme
/// lags: RK4's steady lag of 5.2e-12 rad/s (issue 15) gives 5.2e-10 rad after 100 s, so it
/// must exceed 1e-10 rad (the test would fail on a scheme that is not exact).
#[test]
fn a_constant_spin_keeps_its_exact_attitude_on_the_rotation_group() {
    let omega = Vector3::new(2.0, -1.0, 2.0) / 3.0; // |ω| = 1 rad/s
    let (h, steps) = (0.01, 10_000usize);
    let mut spin = |_t: f64, _s: &RigidState, _x: &[f64], _dx: &mut [f64]| -> Result<RigidDerivative> {
        Ok(RigidDerivative {
            acceleration: Vector3::zeros(),
            angular_acceleration: Vector3::zeros(),
        })
    };
    let start = RigidState {
        position: Vector3::zeros(),
        velocity: Vector3::zeros(),
        attitude: q0(),
        ang_vel: omega,
    };
    let t_end = h * steps as f64;
    let turn = LeftQuaternion::from_axis_angle(omega, omega.norm() * t_end, || "turn".into()).unwrap();
    let exact = LeftQuaternion::from_unit_quaternion(q0()).then(&turn);
    for kind in IntegratorKind::ALL.into_iter().filter(|&k| is_runge_kutta(k)) {
        for attitude in AttitudeIntegration::ALL {
            let (state, _) = run_with(kind, attitude, &mut spin, (start, Vec::new()), h, steps);
            let error = LeftQuaternion::from_unit_quaternion(state.attitude).angle_to(&exact);
            println!(
                "{:12} {attitude:10}: attitude error after 100 rad {error:.3e} rad",
                kind.name()
            );
            match attitude {
                AttitudeIntegration::LieGroup => {
                    assert!(error <= 1e-13, "{} on the group: {error:e} rad", kind.name());
                }
                AttitudeIntegration::Components if kind == IntegratorKind::Rk4 => {
                    assert!(error > 1e-10, "rk4 by components should lag: {error:e} rad");
                }
                AttitudeIntegration::Components => {}
            }
        }
    }
}

// ---------- conservation ----------

/// RK4 at h = 0.01 s for 10⁴ s (10⁶ steps) on the torque-free body of inertia
/// diag(100, 200, 300) kg·m², ω0 = [0.1, 0.02, −0.05] rad/s: the inertial angular momentum
/// `L_I = T_IBᵀ I ω` and the rotational energy `½ωᵀIω` stay within 1e-10 relative (the
/// requirement). Expected: RK4's local error ~(|ω|h)⁵/5! ≈ 1e-17 per step and the
/// round-off of ~1e-16 per step give ≲ 1e-11 over 10⁶ steps.
#[test]
fn rk4_conserves_angular_momentum_and_energy_of_the_torque_free_body() {
    let inertia = Vector3::from(INERTIA);
    let mut dynamics = TorqueFree {
        inertia,
        thrust_body: Vector3::zeros(),
    };
    let momentum = |s: &RigidState| {
        s.attitude
            .inverse_transform_vector(&inertia.component_mul(&s.ang_vel))
    };
    let energy = |s: &RigidState| 0.5 * s.ang_vel.dot(&inertia.component_mul(&s.ang_vel));
    let mut state = torque_free_start([0.1, 0.02, -0.05]);
    let (l0, e0) = (momentum(&state), energy(&state));
    let mut integ = Integrator::new(IntegratorKind::Rk4, 0);
    let h = 0.01;
    let (mut worst_l, mut worst_e, mut worst_norm) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..1_000_000u32 {
        integ
            .step(f64::from(i) * h, h, &mut state, &mut [], &mut dynamics)
            .unwrap();
        if i % 100 == 99 {
            worst_l = worst_l.max((momentum(&state) - l0).norm() / l0.norm());
            worst_e = worst_e.max((energy(&state) - e0).abs() / e0);
            worst_norm = worst_norm.max((state.attitude.quaternion().norm() - 1.0).abs());
        }
    }
    println!(
        "RK4, 1e6 steps of 0.01 s: max relative |ΔL_I| = {worst_l:.3e}, max relative |ΔE| = {worst_e:.3e}, \
         max |‖Q‖ − 1| = {worst_norm:.1e}"
    );
    assert!(worst_l <= 1e-10, "angular momentum drift {worst_l:e}");
    assert!(worst_e <= 1e-10, "energy drift {worst_e:e}");
    // Renormalized every step: a few ulps of 1.
    assert!(worst_norm <= 1e-15, "quaternion norm {worst_norm:e}");
    // The body did tumble (the test is not vacuous): ω changed direction in body axes.
    assert!((state.ang_vel - Vector3::new(0.1, 0.02, -0.05)).norm() > 1e-3);
}

/// The splitting methods on the undamped oscillator (k = 1/s², h = 0.05 s, 10⁵ steps ≈ 800
/// periods): the energy error stays within its modified-energy bound and does not drift
/// (its maximum over the last tenth of the run equals that over the first tenth to 1 %).
/// Bounds: symplectic Euler conserves `|v|² + |r|² − h r·v` exactly, which bounds
/// `|ΔE|/E ≤ h/(1 − h/2)`; velocity Verlet conserves `|v|² + (1 − h²/4)|r|²`, so
/// `|ΔE|/E ≤ (h²/4)/(1 − h²/4)`; Beeman's positions are Verlet's (Beeman 1976) and its
/// velocity a more accurate function of them, so the Verlet bound is used (measured 0.11 of
/// it). Control: Heun and RK4 drift (their last-tenth maximum is ~10× the first), so the
/// drift check can fail. The constant spin stays exact and the quaternion of unit norm.
#[test]
fn splitting_methods_keep_the_oscillator_energy_error_bounded() {
    let h: f64 = 0.05;
    let steps = 100_000usize;
    let energy = |s: &RigidState| 0.5 * s.velocity.norm_squared() + 0.5 * s.position.norm_squared();
    let run_energy = |kind: IntegratorKind| -> (f64, f64, Solution) {
        let mut p = OscillatorSpin { k: 1.0, c: 0.0 };
        let (mut s, mut x) = initial_oscillator();
        let e0 = energy(&s);
        let mut integ = Integrator::new(kind, 2);
        let (mut first, mut last) = (0.0f64, 0.0f64);
        for i in 0..steps {
            integ.step(i as f64 * h, h, &mut s, &mut x, &mut p).unwrap();
            let de = (energy(&s) - e0).abs() / e0;
            if i < steps / 10 {
                first = first.max(de);
            } else if i >= steps - steps / 10 {
                last = last.max(de);
            }
        }
        (first, last, (s, x))
    };
    let exact = exact_oscillator(OscillatorSpin { k: 1.0, c: 0.0 }, steps as f64 * h);
    for (kind, bound) in [
        (IntegratorKind::SymplecticEuler, h / (1.0 - h / 2.0)),
        (
            IntegratorKind::VelocityVerlet,
            (h * h / 4.0) / (1.0 - h * h / 4.0),
        ),
        (IntegratorKind::Beeman, (h * h / 4.0) / (1.0 - h * h / 4.0)),
    ] {
        let (first, last, end) = run_energy(kind);
        println!(
            "{:16} energy error: max {first:.3e} (first tenth), {last:.3e} (last tenth), bound {bound:.3e}",
            kind.name()
        );
        assert!(
            first.max(last) <= bound,
            "{}: energy error {} > {bound}",
            kind.name(),
            first.max(last)
        );
        assert!(
            last <= 1.01 * first,
            "{}: energy drifts: {first:e} -> {last:e}",
            kind.name()
        );
        // Constant spin for 5000 s (3100 rad): exact up to round-off; the analytic attitude
        // itself carries the sin/cos argument error ~ulp(3100 rad) = 4.5e-13, and 10⁵ steps
        // accumulate ≲ 10⁵ · 1e-16: tolerance 1e-10 rad.
        let angle = LeftQuaternion::from_unit_quaternion(end.0.attitude)
            .angle_to(&LeftQuaternion::from_unit_quaternion(exact.0.attitude));
        assert!(angle <= 1e-10, "{}: attitude error {angle:e} rad", kind.name());
        assert!((end.0.attitude.quaternion().norm() - 1.0).abs() <= 1e-15);
    }
    for kind in [IntegratorKind::Rk2Heun, IntegratorKind::Rk4] {
        let (first, last, _) = run_energy(kind);
        println!(
            "{:16} energy error (control): {first:.3e} (first tenth), {last:.3e} (last tenth)",
            kind.name()
        );
        assert!(last > 5.0 * first, "{}: expected a secular drift", kind.name());
    }
}

// ---------- bad input and failures ----------

fn start_of_problem_1() -> (RigidState, Vec<f64>, OscillatorSpin) {
    let (s, x) = initial_oscillator();
    (s, x, OscillatorSpin { k: 1.0, c: 0.1 })
}

#[test]
fn invalid_step_sizes_times_and_inputs_are_rejected_and_change_nothing() {
    for kind in IntegratorKind::ALL {
        let (mut s, mut x, mut p) = start_of_problem_1();
        let mut integ = Integrator::new(kind, 2);
        for _ in 0..5 {
            integ.step(0.0, 0.1, &mut s, &mut x, &mut p).unwrap();
        }
        let before = bits(&s, &x);
        for h in [0.0, -0.1, -0.0] {
            let err = integ.step(0.5, h, &mut s, &mut x, &mut p).unwrap_err();
            assert!(
                matches!(err, Error::InvalidValue { .. }),
                "{}: h = {h}: {err:?}",
                kind.name()
            );
        }
        for h in [f64::NAN, f64::INFINITY] {
            let err = integ.step(0.5, h, &mut s, &mut x, &mut p).unwrap_err();
            assert!(
                matches!(err, Error::NonFinite { .. }),
                "{}: h = {h}: {err:?}",
                kind.name()
            );
        }
        let err = integ.step(f64::NAN, 0.1, &mut s, &mut x, &mut p).unwrap_err();
        assert!(matches!(err, Error::NonFinite { .. }), "{err:?}");
        let mut short = [0.0];
        let err = integ.step(0.5, 0.1, &mut s, &mut short, &mut p).unwrap_err();
        assert!(matches!(err, Error::InvalidValue { .. }), "{err:?}");
        assert_eq!(
            bits(&s, &x),
            before,
            "{}: a rejected step changed the state",
            kind.name()
        );
        let mut bad = s;
        bad.velocity.y = f64::NAN;
        let err = integ.step(0.5, 0.1, &mut bad, &mut x, &mut p).unwrap_err();
        assert!(matches!(err, Error::NonFinite { .. }), "{err:?}");
        assert!(bad.velocity.y.is_nan() && bad.position == s.position);
    }
}

/// A dynamics that fails on its `fail_at`-th call (1-based), else delegates.
struct FailAt<D> {
    inner: D,
    calls: usize,
    fail_at: usize,
}

impl<D: Dynamics> Dynamics for FailAt<D> {
    fn derivative(&mut self, t: f64, s: &RigidState, x: &[f64], dx: &mut [f64]) -> Result<RigidDerivative> {
        self.calls += 1;
        if self.calls == self.fail_at {
            // Scribble on the extra derivative first: it must not leak into the state.
            dx.fill(1e30);
            return Err(Error::InvalidValue {
                what: "test dynamics".into(),
                rule: format!("fails on call {}", self.fail_at),
            });
        }
        self.inner.derivative(t, s, x, dx)
    }
}

/// For every kind, and a failure at every derivative evaluation of a step (RKF78 has 13):
/// the error comes back, the state and extras are unchanged, and the history too (the next
/// successful step equals that of a clone taken before the failed step, bit for bit).
#[test]
fn a_failing_dynamics_changes_nothing_not_even_the_history() {
    for kind in IntegratorKind::ALL {
        let (mut s, mut x, mut p) = start_of_problem_1();
        let h = 0.1;
        let mut integ = Integrator::new(kind, 2);
        for i in 0..6 {
            integ.step(f64::from(i) * h, h, &mut s, &mut x, &mut p).unwrap();
        }
        let t = 6.0 * h;
        let mut failures = 0;
        for fail_at in 1..=13 {
            let mut probe = integ.clone();
            let (mut s1, mut x1) = (s, x.clone());
            let mut failing = FailAt {
                inner: p,
                calls: 0,
                fail_at,
            };
            match probe.step(t, h, &mut s1, &mut x1, &mut failing) {
                Err(Error::InvalidValue { what, .. }) => {
                    assert_eq!(what, "test dynamics");
                    failures += 1;
                }
                Ok(()) => continue,
                Err(other) => panic!("{}: unexpected {other:?}", kind.name()),
            }
            assert_eq!(
                bits(&s1, &x1),
                bits(&s, &x),
                "{}: failed step changed the state",
                kind.name()
            );
            let (mut s2, mut x2) = (s, x.clone());
            probe.step(t, h, &mut s1, &mut x1, &mut p).unwrap();
            integ.clone().step(t, h, &mut s2, &mut x2, &mut p).unwrap();
            assert_eq!(
                bits(&s1, &x1),
                bits(&s2, &x2),
                "{}: history changed by a failure",
                kind.name()
            );
        }
        // Each evaluation of the step was made to fail once.
        let evaluations = match kind {
            IntegratorKind::Euler | IntegratorKind::SymplecticEuler => 1,
            IntegratorKind::Rk2Heun
            | IntegratorKind::Rk2Midpoint
            | IntegratorKind::Abm4
            | IntegratorKind::VelocityVerlet
            | IntegratorKind::Beeman => 2,
            IntegratorKind::Rk4 => 4,
            IntegratorKind::Rkf45 => 6,
            IntegratorKind::Rkf78 => 13,
        };
        assert_eq!(failures, evaluations, "{}", kind.name());
    }
}

#[test]
fn a_non_finite_derivative_is_an_error_and_changes_nothing() {
    for kind in IntegratorKind::ALL {
        let (mut s, mut x, _) = start_of_problem_1();
        let before = bits(&s, &x);
        let mut nan = |_t: f64, _s: &RigidState, _x: &[f64], _dx: &mut [f64]| -> Result<RigidDerivative> {
            Ok(RigidDerivative {
                acceleration: Vector3::new(0.0, f64::NAN, 0.0),
                angular_acceleration: Vector3::zeros(),
            })
        };
        let err = Integrator::new(kind, 2)
            .step(0.0, 0.1, &mut s, &mut x, &mut nan)
            .unwrap_err();
        assert!(matches!(err, Error::NonFinite { .. }), "{}: {err:?}", kind.name());
        assert_eq!(bits(&s, &x), before);
    }
}

// ---------- multistep history ----------

/// `n` steps of `h` from (t0, state); returns the end state.
fn steps(integ: &mut Integrator, t0: f64, h: f64, n: u32, start: &Solution) -> Solution {
    let (mut s, mut x) = start.clone();
    let mut p = OscillatorSpin { k: 1.0, c: 0.1 };
    for i in 0..n {
        integ
            .step(t0 + f64::from(i) * h, h, &mut s, &mut x, &mut p)
            .unwrap();
    }
    (s, x)
}

#[test]
fn after_reset_a_multistep_integrator_equals_a_fresh_one_bit_for_bit() {
    for kind in [IntegratorKind::Abm4, IntegratorKind::Beeman] {
        let h = 0.1;
        let mut used = Integrator::new(kind, 2);
        let mid = steps(&mut used, 0.0, h, 7, &initial_oscillator());
        used.reset();
        // Continue from another state and time, as after an event.
        let (mut s, x) = mid;
        s.velocity.x += 0.25;
        let restart = (s, x);
        let a = steps(&mut used, 3.0, h, 10, &restart);
        let b = steps(&mut Integrator::new(kind, 2), 3.0, h, 10, &restart);
        assert_eq!(bits(&a.0, &a.1), bits(&b.0, &b.1), "{}", kind.name());
        // That restart would also be detected (the state changed), so check reset where
        // nothing else shows a discontinuity: same state and time as the last step's end.
        let mut used2 = Integrator::new(kind, 2);
        let mid2 = steps(&mut used2, 0.0, h, 7, &initial_oscillator());
        let mut fresh_like = used2.clone();
        fresh_like.reset();
        let c = steps(&mut fresh_like, 0.7, h, 1, &mid2);
        let d = steps(&mut Integrator::new(kind, 2), 0.7, h, 1, &mid2);
        let e = steps(&mut used2, 0.7, h, 1, &mid2);
        assert_eq!(bits(&c.0, &c.1), bits(&d.0, &d.1), "{}", kind.name());
        assert_ne!(
            bits(&c.0, &c.1),
            bits(&e.0, &e.1),
            "{}: history unused",
            kind.name()
        );
    }
}

/// ABM4 and Beeman use their history only when the step continues the last one; a changed
/// step, a time gap or a state changed by the caller restart them (the step then equals a
/// fresh integrator's first step: RK4 for ABM4, velocity Verlet for Beeman).
#[test]
fn multistep_history_restarts_on_a_changed_step_time_gap_or_state() {
    for kind in [IntegratorKind::Abm4, IntegratorKind::Beeman] {
        let h = 0.1;
        let mut integ = Integrator::new(kind, 2);
        let mid = steps(&mut integ, 0.0, h, 7, &initial_oscillator());
        let t = 0.7;
        let mut moved = mid.clone();
        moved.0.position.x += 1e-9;
        let cases: [(&str, f64, f64, &Solution, bool); 5] = [
            ("continued", t, h, &mid, false),
            ("step jitter of 1e-12 relative", t, h * (1.0 + 1e-12), &mid, false),
            ("halved step", t, h / 2.0, &mid, true),
            ("time gap", t + 0.5 * h, h, &mid, true),
            ("state set by the caller", t, h, &moved, true),
        ];
        for (what, t1, h1, start, restarts) in cases {
            let a = steps(&mut integ.clone(), t1, h1, 1, start);
            let fresh = steps(&mut Integrator::new(kind, 2), t1, h1, 1, start);
            let same = bits(&a.0, &a.1) == bits(&fresh.0, &fresh.1);
            assert_eq!(same, restarts, "{}: {what}", kind.name());
        }
    }
}

#[test]
fn a_clone_continues_bit_for_bit() {
    for kind in IntegratorKind::ALL {
        let h = 0.1;
        let mut integ = Integrator::new(kind, 2);
        let mid = steps(&mut integ, 0.0, h, 5, &initial_oscillator());
        let a = steps(&mut integ.clone(), 0.5, h, 5, &mid);
        let b = steps(&mut integ, 0.5, h, 5, &mid);
        assert_eq!(bits(&a.0, &a.1), bits(&b.0, &b.1), "{}", kind.name());
    }
}

// ---------- the Dynamics interface ----------

/// A closure is a `Dynamics`; `extra_derivative` arrives zeroed (an extra the closure does
/// not write stays constant); the integrator does not advance time (the caller passes it).
#[test]
fn closures_are_dynamics_and_extra_derivatives_arrive_zeroed() {
    for kind in IntegratorKind::ALL {
        let mut times = Vec::new();
        let mut dynamics = |t: f64, _s: &RigidState, _x: &[f64], dx: &mut [f64]| -> Result<RigidDerivative> {
            assert!(dx.iter().all(|v| *v == 0.0), "extra derivative not zeroed");
            times.push(t);
            dx[0] = 1.0;
            Ok(RigidDerivative {
                acceleration: Vector3::new(0.0, 0.0, -9.81),
                angular_acceleration: Vector3::zeros(),
            })
        };
        let (mut s, _) = initial_oscillator();
        let mut x = vec![0.0, 7.0];
        let mut integ = Integrator::new(kind, 2);
        for i in 0..4 {
            integ
                .step(10.0 + f64::from(i) * 0.5, 0.5, &mut s, &mut x, &mut dynamics)
                .unwrap();
        }
        // ẋ₀ = 1 is integrated exactly by every method; x₁ has a zero derivative.
        assert!(
            (x[0] - 2.0).abs() < 1e-14 && x[1] == 7.0,
            "{}: {x:?}",
            kind.name()
        );
        // Every stage time lies in the steps' span [10, 12] s.
        assert!(
            times.iter().all(|t| (10.0..=12.0).contains(t)),
            "{}: {times:?}",
            kind.name()
        );
    }
}

// ---------- allocation ----------

/// After construction, stepping allocates nothing: 60 steps of every kind, including a
/// changed step size (multistep restart) and a `reset`, leave the thread's allocation count
/// unchanged.
#[test]
fn step_allocates_nothing() {
    for kind in IntegratorKind::ALL {
        let (mut s, mut x, mut p) = start_of_problem_1();
        let mut integ = Integrator::new(kind, 2);
        let before = allocations_on_this_thread();
        let mut t = 0.0;
        for i in 0..60 {
            let h = if i < 30 { 0.1 } else { 0.05 };
            if i == 45 {
                integ.reset();
            }
            let ok = integ.step(t, h, &mut s, &mut x, &mut p).is_ok();
            t += h;
            assert!(ok);
        }
        let after = allocations_on_this_thread();
        assert_eq!(
            after - before,
            0,
            "{}: {} allocations in 60 steps",
            kind.name(),
            after - before
        );
    }
    // The counter does see this thread's allocations (the check above is not vacuous).
    let before = allocations_on_this_thread();
    let integ = std::hint::black_box(Integrator::new(IntegratorKind::Rk4, 2));
    assert!(allocations_on_this_thread() > before);
    drop(integ);
}
