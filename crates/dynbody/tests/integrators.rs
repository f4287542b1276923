//! The integrators (`dynbody::integ`): convergence order of every kind on analytic problems,
//! conservation laws of the torque-free rigid body, bounded energy error of the splitting
//! methods, multistep restarts, failure atomicity, and an allocation-free step.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use dynbody::integ::{Dynamics, Integrator, IntegratorKind, RigidDerivative, RigidState};
use dynbody::math::{LeftQuaternion, Vector3};
use dynbody::{Error, Result};
use nalgebra::UnitQuaternion;

// ---------- a counting allocator (per thread, so parallel tests do not interfere) ----------

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_allocation() {
    // try_with: the thread-local may be gone while a thread is torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every method forwards to the system allocator with the caller's arguments.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_allocation();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count_allocation();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_allocation();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations_on_this_thread() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

// ---------- problem 1: damped 3-D oscillator + constant spin + two extra states ----------

/// `a = −k r − c v` (m/s², integration axes), `α = 0` (constant body rate), extras
/// `ẏ₀ = −y₀` and `ẏ₁ = cos t`.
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

const R0: [f64; 3] = [1.0, -0.5, 0.25];
const V0: [f64; 3] = [0.0, 0.8, -0.3];
const OMEGA0: [f64; 3] = [0.3, -0.2, 0.5];
const X0: [f64; 2] = [1.0, 0.5];

fn q0() -> UnitQuaternion<f64> {
    *LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, -1.0), 0.8, || "q0".into())
        .unwrap()
        .as_unit_quaternion()
}

fn initial_oscillator() -> (RigidState, Vec<f64>) {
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

/// The analytic solution at `t`: damped oscillator per component (β = c/2, ω_d = √(k − β²)),
/// `Q(t) = E(ω t) ⊗ Q₀` by the library's axis-angle constructor, `y₀ = e^{−t}`,
/// `y₁ = y₁(0) + sin t`.
fn exact_oscillator(p: OscillatorSpin, t: f64) -> (RigidState, Vec<f64>) {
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

/// Runs `steps` steps of `h` from t = 0; time as `i·h` (exact for the dyadic steps used).
fn run<D: Dynamics>(
    kind: IntegratorKind,
    dynamics: &mut D,
    mut state: RigidState,
    mut extra: Vec<f64>,
    h: f64,
    steps: usize,
) -> (RigidState, Vec<f64>) {
    let mut integ = Integrator::new(kind, extra.len());
    for i in 0..steps {
        integ
            .step(i as f64 * h, h, &mut state, &mut extra, dynamics)
            .unwrap();
    }
    (state, extra)
}

/// Global errors (translation: |Δr| + |Δv| in m and m/s with k = 1/s² so both scales agree;
/// rotation: attitude angle + |Δω|; extras: max |Δy|).
#[derive(Debug, Clone, Copy)]
struct Errors {
    translation: f64,
    rotation: f64,
    extra: f64,
}

fn errors(a: &(RigidState, Vec<f64>), b: &(RigidState, Vec<f64>)) -> Errors {
    let qa = LeftQuaternion::from_unit_quaternion(a.0.attitude);
    let qb = LeftQuaternion::from_unit_quaternion(b.0.attitude);
    Errors {
        translation: (a.0.position - b.0.position).norm() + (a.0.velocity - b.0.velocity).norm(),
        rotation: qa.angle_to(&qb) + (a.0.ang_vel - b.0.ang_vel).norm(),
        extra: a
            .1
            .iter()
            .zip(&b.1)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max),
    }
}

#[test]
fn explore() {
    for kind in IntegratorKind::ALL {
        for damping in [0.0, 0.1] {
            let p = OscillatorSpin { k: 1.0, c: damping };
            let t_end = 8.0;
            let exact = exact_oscillator(p, t_end);
            for h in [1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0078125] {
                let (s, x) = initial_oscillator();
                let got = run(kind, &mut p.clone(), s, x, h, (t_end / h) as usize);
                let e = errors(&got, &exact);
                println!(
                    "{:16} c={damping} h={h:<10} {:10.3e} {:10.3e} {:10.3e}",
                    kind.name(),
                    e.translation,
                    e.rotation,
                    e.extra
                );
            }
        }
    }
}
