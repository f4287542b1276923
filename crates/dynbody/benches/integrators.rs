//! One RK4 step of a torque-free asymmetric rigid body (spec eq. 3.19 with zero torque:
//! `ω̇ = I⁻¹(−ω × Iω)`, `Q̇ = [0, −½ω] ⊗ Q`, `ṙ = v`, `v̇ = 0`) through `Integrator::step`,
//! against a hand-written baseline: the same RK4 step of the same 13 equations on raw
//! `[f64; 13]` arrays, with the quaternion renormalized at the end as the engine does (the
//! least work any RK4 step of this state can do). `make bench` prints the ratio.

use criterion::{criterion_group, criterion_main, Criterion};
use dynbody::integ::{
    AttitudeIntegration, Dynamics, Integrator, IntegratorKind, RigidDerivative, RigidState,
};
use dynbody::math::{LeftQuaternion, Vector3};
use dynbody::Result;
use std::hint::black_box;

/// Principal inertia, kg·m² (body axes).
const INERTIA: [f64; 3] = [100.0, 200.0, 300.0];
/// Step, s.
const H: f64 = 0.01;

/// The torque-free body as the engine's integrator sees it.
struct TorqueFree {
    inertia: Vector3,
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
            acceleration: Vector3::zeros(),
            angular_acceleration: (-w.cross(&l)).component_div(&self.inertia),
        })
    }
}

/// `ẏ` for `y = [r, v, Q (s, x, y, z), ω]`.
#[inline(always)]
fn baseline_derivative(y: &[f64; 13]) -> [f64; 13] {
    let [i1, i2, i3] = INERTIA;
    let (q0, q1, q2, q3) = (y[6], y[7], y[8], y[9]);
    // [0, −½ω] ⊗ Q, Hamilton product written out.
    let (a1, a2, a3) = (-0.5 * y[10], -0.5 * y[11], -0.5 * y[12]);
    let (w1, w2, w3) = (y[10], y[11], y[12]);
    let (l1, l2, l3) = (i1 * w1, i2 * w2, i3 * w3);
    [
        y[3],
        y[4],
        y[5],
        0.0,
        0.0,
        0.0,
        -(a1 * q1 + a2 * q2 + a3 * q3),
        a1 * q0 + a2 * q3 - a3 * q2,
        a2 * q0 + a3 * q1 - a1 * q3,
        a3 * q0 + a1 * q2 - a2 * q1,
        -(w2 * l3 - w3 * l2) / i1,
        -(w3 * l1 - w1 * l3) / i2,
        -(w1 * l2 - w2 * l1) / i3,
    ]
}

#[inline(always)]
fn add_scaled(y: &[f64; 13], k: &[f64; 13], c: f64) -> [f64; 13] {
    let mut out = *y;
    for (o, ki) in out.iter_mut().zip(k) {
        *o += c * ki;
    }
    out
}

/// The baseline: one classical RK4 step of the 13 equations, quaternion renormalized.
#[inline(never)]
fn baseline_rk4_step(y: &[f64; 13], h: f64) -> [f64; 13] {
    let k1 = baseline_derivative(y);
    let k2 = baseline_derivative(&add_scaled(y, &k1, 0.5 * h));
    let k3 = baseline_derivative(&add_scaled(y, &k2, 0.5 * h));
    let k4 = baseline_derivative(&add_scaled(y, &k3, h));
    let mut out = *y;
    for i in 0..13 {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    let norm = (out[6] * out[6] + out[7] * out[7] + out[8] * out[8] + out[9] * out[9]).sqrt();
    for q in &mut out[6..10] {
        *q /= norm;
    }
    out
}

fn start() -> RigidState {
    let attitude = *LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, -1.0), 0.8, || "bench".into())
        .unwrap()
        .as_unit_quaternion();
    RigidState {
        position: Vector3::new(7.0e6, 0.0, 0.0),
        velocity: Vector3::new(0.0, 7.5e3, 0.0),
        attitude,
        ang_vel: Vector3::new(0.1, 0.02, -0.05),
    }
}

fn flat(s: &RigidState) -> [f64; 13] {
    let q = s.attitude.quaternion();
    [
        s.position.x,
        s.position.y,
        s.position.z,
        s.velocity.x,
        s.velocity.y,
        s.velocity.z,
        q.w,
        q.i,
        q.j,
        q.k,
        s.ang_vel.x,
        s.ang_vel.y,
        s.ang_vel.z,
    ]
}

fn bench(c: &mut Criterion) {
    let s0 = start();
    let y0 = flat(&s0);
    let mut dynamics = TorqueFree {
        inertia: Vector3::from(INERTIA),
    };
    let mut integ = Integrator::new(IntegratorKind::Rk4, 0);

    // Both compute the same step (to round-off of the differently ordered arithmetic).
    let mut check = s0;
    integ.step(0.0, H, &mut check, &mut [], &mut dynamics).unwrap();
    let (engine, baseline) = (flat(&check), baseline_rk4_step(&y0, H));
    for (e, b) in engine.iter().zip(&baseline) {
        assert!(
            (e - b).abs() <= 4e-15 * b.abs().max(1.0),
            "engine {engine:?} vs baseline {baseline:?}"
        );
    }

    let mut group = c.benchmark_group("integrator_rk4_step");
    group.bench_function("engine_rk4_step", |b| {
        b.iter(|| {
            let mut s = black_box(s0);
            integ
                .step(black_box(0.0), black_box(H), &mut s, &mut [], &mut dynamics)
                .unwrap();
            black_box(s)
        })
    });
    let mut components = Integrator::with_attitude(IntegratorKind::Rk4, 0, AttitudeIntegration::Components);
    group.bench_function("engine_rk4_step_components", |b| {
        b.iter(|| {
            let mut s = black_box(s0);
            components
                .step(black_box(0.0), black_box(H), &mut s, &mut [], &mut dynamics)
                .unwrap();
            black_box(s)
        })
    });
    group.bench_function("baseline_rk4_step", |b| {
        b.iter(|| black_box(baseline_rk4_step(black_box(&y0), black_box(H))))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .measurement_time(std::time::Duration::from_secs(3))
        .warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
