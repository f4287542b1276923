//! Relative-state computation between frames five levels apart, against a hand-written
//! baseline that does the same arithmetic on raw nalgebra values (no arena, no handles, no
//! validation). `make bench` prints the ratio engine / baseline from the same run
//! (tools/bench_report.py); absolute times across runs are not comparable on shared machines.

use criterion::{criterion_group, criterion_main, Criterion};
use dynbody::frame::{FrameId, FrameState, FrameTree};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use std::hint::black_box;

const LEVELS: usize = 5;

fn link_state(level: usize) -> FrameState {
    let l = level as f64 + 1.0;
    let q = LeftQuaternion::from_axis_angle(Vector3::new(1.0, l, 0.5), 0.3 * l, || "bench".into()).unwrap();
    FrameState::new(
        Vector3::new(10.0 * l, -3.0, 2.0 * l),
        Vector3::new(0.1, 0.2 * l, -0.3),
        q,
        Vector3::new(0.01 * l, -0.02, 0.03),
        || "bench".into(),
    )
    .unwrap()
}

/// A root with two branches of LEVELS frames each; returns (tree, root, leaf of branch a, leaf of branch b).
fn build() -> (FrameTree, FrameId, FrameId, FrameId) {
    let mut tree = FrameTree::new();
    let root = tree.add_frame("root", None, true).unwrap();
    let mut leaves = [root, root];
    for (branch, leaf) in leaves.iter_mut().enumerate() {
        for level in 0..LEVELS {
            let id = tree
                .add_frame(&format!("b{branch}_l{level}"), Some(*leaf), false)
                .unwrap();
            tree.set_state(id, link_state(level + branch)).unwrap();
            *leaf = id;
        }
    }
    (tree, root, leaves[0], leaves[1])
}

/// Baseline: the composition written inline over a plain array of (r, v, T, ω).
#[inline(never)]
fn baseline_chain(
    links: &[(Vector3, Vector3, Matrix3, Vector3); LEVELS],
) -> (Vector3, Vector3, Matrix3, Vector3) {
    let (mut r, mut v, mut t, mut w) = links[LEVELS - 1];
    for (pr, pv, pt, pw) in links[..LEVELS - 1].iter().rev() {
        let pt_tr = pt.transpose();
        v = pv + pt_tr * (v + pw.cross(&r));
        r = pr + pt_tr * r;
        w = t * pw + w;
        t *= pt;
    }
    (r, v, t, w)
}

/// Baseline for two frames in different branches: both chains, one inverse, one composition.
#[inline(never)]
fn baseline_cousins(
    a: &[(Vector3, Vector3, Matrix3, Vector3); LEVELS],
    b: &[(Vector3, Vector3, Matrix3, Vector3); LEVELS],
) -> (Vector3, Vector3, Matrix3, Vector3) {
    let (ra, va, ta, wa) = baseline_chain(a);
    let (rb, vb, tb, wb) = baseline_chain(b);
    // K relative to B (inverse of B relative to K), then compose with A relative to K.
    let r_inv = -(tb * rb);
    let v_inv = -(tb * vb) - wb.cross(&r_inv);
    let t_inv = tb.transpose();
    let w_inv = -(tb.transpose() * wb);
    let t_inv_tr = t_inv.transpose();
    (
        r_inv + t_inv_tr * ra,
        v_inv + t_inv_tr * (va + w_inv.cross(&ra)),
        ta * t_inv,
        ta * w_inv + wa,
    )
}

fn bench(c: &mut Criterion) {
    let (tree, root, leaf_a, leaf_b) = build();
    let links: [(Vector3, Vector3, Matrix3, Vector3); LEVELS] = std::array::from_fn(|level| {
        let s = link_state(level);
        (s.position, s.velocity, *s.matrix(), s.ang_vel)
    });
    let links_b: [(Vector3, Vector3, Matrix3, Vector3); LEVELS] = std::array::from_fn(|level| {
        let s = link_state(level + 1);
        (s.position, s.velocity, *s.matrix(), s.ang_vel)
    });
    let mut group = c.benchmark_group("relative_state_5_levels");
    group.bench_function("engine_leaf_to_root", |b| {
        b.iter(|| black_box(tree.relative_state(black_box(leaf_a), black_box(root)).unwrap()))
    });
    group.bench_function("baseline_leaf_to_root", |b| {
        b.iter(|| black_box(baseline_chain(black_box(&links))))
    });
    group.bench_function("engine_leaf_to_cousin_leaf", |b| {
        b.iter(|| black_box(tree.relative_state(black_box(leaf_a), black_box(leaf_b)).unwrap()))
    });
    group.bench_function("baseline_leaf_to_cousin_leaf", |b| {
        b.iter(|| black_box(baseline_cousins(black_box(&links), black_box(&links_b))))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
