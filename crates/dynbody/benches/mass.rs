//! Composite update of a 100-node mass tree after one leaf's mass changes (a fuel burn),
//! against a hand-written baseline: the direct sum of all 100 bodies' contributions to the
//! root composite from flat arrays with every pose pre-composed into the root's structure
//! (the least work any from-scratch recomputation can do). `make bench` prints the ratios.

use criterion::{criterion_group, criterion_main, Criterion};
use dynbody::mass::{MassId, MassProperties, MassTree};
use dynbody::math::{EulerSequence, InertiaTensor, Matrix3, Pose, Vector3};
use std::hint::black_box;

const NODES: usize = 100;

fn core(i: usize, mass: f64) -> MassProperties {
    let f = i as f64;
    let w = || "bench".to_string();
    let inertia = InertiaTensor::from_principal(
        [2.0 + f, 3.0 + f, 4.0 + f],
        &EulerSequence::RollPitchYaw.to_matrix([0.1 * f, 0.2, 0.3]),
        w,
    )
    .unwrap();
    MassProperties::new(
        mass,
        Vector3::new(0.1 * f, -0.2, 0.3),
        EulerSequence::YawPitchRoll.to_matrix([0.05 * f, 0.1, 0.0]),
        inertia,
        w,
    )
    .unwrap()
}

/// A tree where node i > 0 hangs under `parent(i)`; returns the tree, handles, and a leaf.
fn build(parent: impl Fn(usize) -> usize) -> (MassTree, Vec<MassId>) {
    let mut t = MassTree::new();
    let ids: Vec<MassId> = (0..NODES)
        .map(|i| t.add_body(&format!("n{i}"), core(i, 10.0 + i as f64)).unwrap())
        .collect();
    for i in 1..NODES {
        let f = i as f64;
        let pose = Pose::new(
            Vector3::new(1.0 + 0.01 * f, 0.5, -0.2),
            EulerSequence::YawPitchRoll.to_matrix([0.3 * f, 0.0, 0.1]),
            || "pose".into(),
        )
        .unwrap();
        t.attach(ids[i], ids[parent(i)], pose).unwrap();
    }
    (t, ids)
}

/// Baseline: M, CoM and inertia about the CoM of 100 point contributions already in root axes.
#[inline(never)]
fn baseline_direct_sum(parts: &[(f64, Vector3, Matrix3)]) -> (f64, Vector3, Matrix3) {
    let mut mass = 0.0;
    let mut moment = Vector3::zeros();
    for (m, r, _) in parts {
        mass += m;
        moment += r * *m;
    }
    let center = moment / mass;
    let mut inertia = Matrix3::zeros();
    for (m, r, i) in parts {
        let d = r - center;
        inertia += i + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m;
    }
    (mass, center, inertia)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("mass_composite_100_nodes");
    type ParentOf = fn(usize) -> usize;
    let shapes: [(&str, ParentOf); 2] = [("ternary", |i| (i - 1) / 3), ("chain", |i| i - 1)];
    for (shape, parent) in shapes {
        let (mut tree, ids) = build(parent);
        let leaf = ids[NODES - 1];
        let (light, heavy) = (core(NODES - 1, 50.0), core(NODES - 1, 60.0));
        let mut flip = false;
        group.bench_function(format!("engine_leaf_mass_change_{shape}"), |b| {
            b.iter(|| {
                flip = !flip;
                tree.set_core_properties(black_box(leaf), if flip { light } else { heavy })
                    .unwrap();
                black_box(tree.get(ids[0]).unwrap().composite().mass())
            })
        });
    }
    let parts: Vec<(f64, Vector3, Matrix3)> = (0..NODES)
        .map(|i| {
            let p = core(i, 10.0 + i as f64);
            (
                p.mass(),
                Vector3::new(i as f64, 0.5, -0.2),
                *p.inertia_in_structure_axes(),
            )
        })
        .collect();
    group.bench_function("baseline_direct_sum_all_nodes", |b| {
        b.iter(|| black_box(baseline_direct_sum(black_box(&parts))))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
