//! Test support: an independent implementation of relative-state algebra (raw nalgebra
//! matrices, no engine code) and random frame trees.
#![allow(dead_code)]

use dynbody::frame::{FrameId, FrameState, FrameTree};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use proptest::prelude::*;

/// A relative state held as raw numbers: r and v (m, m/s, reference axes), T_ref_this, ω (this axes).
#[derive(Debug, Clone, Copy)]
pub struct Raw {
    pub r: Vector3,
    pub v: Vector3,
    pub t: Matrix3,
    pub w: Vector3,
}

impl Raw {
    pub fn of(s: &FrameState) -> Raw {
        Raw {
            r: s.position,
            v: s.velocity,
            t: *s.matrix(),
            w: s.ang_vel,
        }
    }
    pub fn identity() -> Raw {
        Raw {
            r: Vector3::zeros(),
            v: Vector3::zeros(),
            t: Matrix3::identity(),
            w: Vector3::zeros(),
        }
    }
}

/// C relative to A from B relative to A and C relative to B, written from kinematics:
/// a point fixed at r_BC in B moves in A with the transport velocity ω_AB × r_BC.
pub fn compose(ab: &Raw, bc: &Raw) -> Raw {
    let t_ab_inv = ab.t.transpose();
    Raw {
        r: ab.r + t_ab_inv * bc.r,
        v: ab.v + t_ab_inv * (bc.v + ab.w.cross(&bc.r)),
        t: bc.t * ab.t,
        w: bc.t * ab.w + bc.w,
    }
}

/// A relative to B from B relative to A: r_BA = −T r_AB; differentiate in B.
pub fn inverse(ab: &Raw) -> Raw {
    let r = -(ab.t * ab.r);
    Raw {
        r,
        v: -(ab.t * ab.v) - ab.w.cross(&r),
        t: ab.t.transpose(),
        w: -(ab.t.transpose() * ab.w),
    }
}

/// Largest difference between two raw states, each component group scaled by `scale`:
/// returns (position, velocity, matrix, angular-velocity) maximum absolute differences.
pub fn diff(a: &Raw, b: &Raw) -> [f64; 4] {
    [
        (a.r - b.r).amax(),
        (a.v - b.v).amax(),
        (a.t - b.t).amax(),
        (a.w - b.w).amax(),
    ]
}

/// A random unit quaternion as an attitude (uniform on SO(3) is not needed; broad coverage is).
pub fn attitude_strategy() -> impl Strategy<Value = LeftQuaternion> {
    (prop::array::uniform4(-1.0f64..1.0)).prop_filter_map("zero norm", |q| {
        let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
        (n > 1e-3)
            .then(|| LeftQuaternion::from_unnormalized(q, || "random".into()).ok())
            .flatten()
    })
}

pub fn vector_strategy(bound: f64) -> impl Strategy<Value = Vector3> {
    prop::array::uniform3(-bound..bound).prop_map(Vector3::from)
}

/// One frame of a random tree: index of its parent among the earlier frames, and its state.
#[derive(Debug, Clone)]
pub struct FrameSpec {
    pub parent_choice: usize,
    pub position: Vector3,
    pub velocity: Vector3,
    pub attitude: LeftQuaternion,
    pub ang_vel: Vector3,
}

pub fn frame_spec_strategy(r: f64, v: f64, w: f64) -> impl Strategy<Value = FrameSpec> {
    (
        any::<usize>(),
        vector_strategy(r),
        vector_strategy(v),
        attitude_strategy(),
        vector_strategy(w),
    )
        .prop_map(
            |(parent_choice, position, velocity, attitude, ang_vel)| FrameSpec {
                parent_choice,
                position,
                velocity,
                attitude,
                ang_vel,
            },
        )
}

/// Builds a tree: frame 0 is the (inertial) root named "f0"; frame i > 0 hangs under frame
/// `parent_choice % i`. Returns the tree, the handles, and each frame's parent index.
pub fn build_tree(specs: &[FrameSpec]) -> (FrameTree, Vec<FrameId>, Vec<Option<usize>>) {
    let mut tree = FrameTree::new();
    let mut ids = vec![tree.add_frame("f0", None, true).unwrap()];
    let mut parents = vec![None];
    for (i, s) in specs.iter().enumerate().skip(1) {
        let p = s.parent_choice % i;
        let id = tree.add_frame(&format!("f{i}"), Some(ids[p]), false).unwrap();
        let state =
            FrameState::new(s.position, s.velocity, s.attitude, s.ang_vel, || format!("f{i}")).unwrap();
        tree.set_state(id, state).unwrap();
        ids.push(id);
        parents.push(Some(p));
    }
    (tree, ids, parents)
}

/// State of frame `i` relative to the root, composed by the test's own `compose`.
pub fn raw_in_root(tree: &FrameTree, ids: &[FrameId], parents: &[Option<usize>], i: usize) -> Raw {
    match parents[i] {
        None => Raw::identity(),
        Some(p) => compose(
            &raw_in_root(tree, ids, parents, p),
            &Raw::of(tree.get(ids[i]).unwrap().state()),
        ),
    }
}
