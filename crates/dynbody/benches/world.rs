//! Body-steps per second of the World pipeline (collect loads, equations of motion, RK4,
//! commit, propagate to every body frame) against a hand-written RK4 loop of the same
//! rigid-body equations on raw arrays, in the same run (`make bench` prints the ratios).
//! - one rigid body (3 body frames) with a constant body-fixed force and torque;
//! - a chain of 10 bodies attached at initialization (30 body frames): the equations are
//!   those of the one composite body, so the baseline is the same loop.

use criterion::{criterion_group, criterion_main, Criterion};
use dynbody::body::{AttachGeometry, BodyOptions, StateItems};
use dynbody::frame::FrameState;
use dynbody::loads::{Load, LoadCategory};
use dynbody::mass::MassProperties;
use dynbody::math::{LeftQuaternion, Matrix3, Pose, Vector3};
use dynbody::time::duration_from_seconds;
use dynbody::world::World;
use std::hint::black_box;

const H: f64 = 0.01;

fn world(bodies: usize) -> World {
    let mut w = World::new();
    let root = w.add_frame("inertial", None, true).unwrap();
    let mut ids = Vec::new();
    for i in 0..bodies {
        let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 300.0));
        let core =
            MassProperties::aligned(100.0, Vector3::new(0.1, 0.0, 0.0), inertia, || "b".into()).unwrap();
        let id = w
            .add_body(&format!("b{i}"), core, root, BodyOptions::default())
            .unwrap();
        if i > 0 {
            let pose = Pose::new(Vector3::new(2.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap();
            w.attach_at_initialization(id, ids[i - 1], AttachGeometry::Pose(pose))
                .unwrap();
        }
        ids.push(id);
    }
    let comp = w.body(ids[0]).unwrap().composite_body();
    let s = FrameState::new(
        Vector3::new(7.0e6, 0.0, 0.0),
        Vector3::new(0.0, 7.5e3, 0.0),
        LeftQuaternion::identity(),
        Vector3::new(0.1, 0.02, -0.05),
        || "s".into(),
    )
    .unwrap();
    w.set_state(ids[0], StateItems::ALL, &s, comp).unwrap();
    w.propagate_full_state(ids[0]).unwrap();
    w.add_load(
        ids[0],
        "f",
        LoadCategory::Effector,
        Load::Force(Vector3::new(1.0, 0.5, 0.0)),
    )
    .unwrap();
    w.add_load(
        ids[0],
        "t",
        LoadCategory::Effector,
        Load::Torque(Vector3::new(0.0, 0.01, 0.02)),
    )
    .unwrap();
    w
}

/// State [r, v, q(4), ω] and the same equations: a = T_IBᵀ F_B / m, ω̇ = I⁻¹(τ − ω × Iω),
/// Q̇ = [0, −½ω] ⊗ Q; RK4 then renormalization.
#[derive(Clone, Copy)]
struct Raw {
    r: [f64; 3],
    v: [f64; 3],
    q: [f64; 4],
    w: [f64; 3],
}

#[inline(always)]
fn derivative(s: &Raw, f: &[f64; 3], tau: &[f64; 3], inertia: &[f64; 3], m: f64) -> Raw {
    let [q0, q1, q2, q3] = s.q;
    // Tᵀ f with T the Hamilton matrix of q (left quaternion: T maps I → B).
    let t = [
        [
            1.0 - 2.0 * (q2 * q2 + q3 * q3),
            2.0 * (q1 * q2 - q0 * q3),
            2.0 * (q1 * q3 + q0 * q2),
        ],
        [
            2.0 * (q1 * q2 + q0 * q3),
            1.0 - 2.0 * (q1 * q1 + q3 * q3),
            2.0 * (q2 * q3 - q0 * q1),
        ],
        [
            2.0 * (q1 * q3 - q0 * q2),
            2.0 * (q2 * q3 + q0 * q1),
            1.0 - 2.0 * (q1 * q1 + q2 * q2),
        ],
    ];
    let a = [
        (t[0][0] * f[0] + t[1][0] * f[1] + t[2][0] * f[2]) / m,
        (t[0][1] * f[0] + t[1][1] * f[1] + t[2][1] * f[2]) / m,
        (t[0][2] * f[0] + t[1][2] * f[1] + t[2][2] * f[2]) / m,
    ];
    let [wx, wy, wz] = s.w;
    let l = [inertia[0] * wx, inertia[1] * wy, inertia[2] * wz];
    let alpha = [
        (tau[0] - (wy * l[2] - wz * l[1])) / inertia[0],
        (tau[1] - (wz * l[0] - wx * l[2])) / inertia[1],
        (tau[2] - (wx * l[1] - wy * l[0])) / inertia[2],
    ];
    // [0, −ω/2] ⊗ q
    let (hx, hy, hz) = (-0.5 * wx, -0.5 * wy, -0.5 * wz);
    let qd = [
        -(hx * q1 + hy * q2 + hz * q3),
        hx * q0 + hy * q3 - hz * q2,
        hy * q0 + hz * q1 - hx * q3,
        hz * q0 + hx * q2 - hy * q1,
    ];
    Raw {
        r: s.v,
        v: a,
        q: qd,
        w: alpha,
    }
}

#[inline(always)]
fn add(s: &Raw, d: &Raw, h: f64) -> Raw {
    let mut o = *s;
    for k in 0..3 {
        o.r[k] += h * d.r[k];
        o.v[k] += h * d.v[k];
        o.w[k] += h * d.w[k];
    }
    for k in 0..4 {
        o.q[k] += h * d.q[k];
    }
    o
}

#[inline(never)]
fn baseline_rk4_step(s: &mut Raw, f: &[f64; 3], tau: &[f64; 3], inertia: &[f64; 3], m: f64) {
    let k1 = derivative(s, f, tau, inertia, m);
    let k2 = derivative(&add(s, &k1, 0.5 * H), f, tau, inertia, m);
    let k3 = derivative(&add(s, &k2, 0.5 * H), f, tau, inertia, m);
    let k4 = derivative(&add(s, &k3, H), f, tau, inertia, m);
    let mut o = *s;
    for k in 0..3 {
        o.r[k] += H / 6.0 * (k1.r[k] + 2.0 * k2.r[k] + 2.0 * k3.r[k] + k4.r[k]);
        o.v[k] += H / 6.0 * (k1.v[k] + 2.0 * k2.v[k] + 2.0 * k3.v[k] + k4.v[k]);
        o.w[k] += H / 6.0 * (k1.w[k] + 2.0 * k2.w[k] + 2.0 * k3.w[k] + k4.w[k]);
    }
    for k in 0..4 {
        o.q[k] += H / 6.0 * (k1.q[k] + 2.0 * k2.q[k] + 2.0 * k3.q[k] + k4.q[k]);
    }
    let n = (o.q.iter().map(|x| x * x).sum::<f64>()).sqrt();
    for x in &mut o.q {
        *x /= n;
    }
    *s = o;
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("world_step");
    let step = duration_from_seconds(H, "step").unwrap();
    for (name, n) in [("engine_one_body_rk4", 1), ("engine_chain_10_bodies_rk4", 10)] {
        let mut w = world(n);
        group.bench_function(name, |b| b.iter(|| w.step(black_box(step)).unwrap()));
    }
    let mut s = Raw {
        r: [7.0e6, 0.0, 0.0],
        v: [0.0, 7.5e3, 0.0],
        q: [1.0, 0.0, 0.0, 0.0],
        w: [0.1, 0.02, -0.05],
    };
    let (f, tau, inertia) = ([1.0, 0.5, 0.0], [0.0, 0.01, 0.02], [100.0, 200.0, 300.0]);
    group.bench_function("baseline_rk4_rigid_body", |b| {
        b.iter(|| {
            baseline_rk4_step(
                black_box(&mut s),
                black_box(&f),
                black_box(&tau),
                black_box(&inertia),
                black_box(100.0),
            )
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
