//! Property tests of relative states on random frame trees:
//! composition, inversion, agreement with an independent root-based computation, and
//! velocity / angular velocity against finite differences along analytic motions.

mod common;

use common::*;
use dynbody::frame::{FrameState, FrameTree};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use proptest::prelude::*;

/// Relative tolerance of the algebraic identities. Each relative state is a chain of at most
/// ~2×12 compositions, each adding a few ulps of the largest magnitude in the chain; 1e-12
/// relative to that magnitude leaves a margin of ~100 over 24·4·2.2e-16 ≈ 2e-14.
const RELATIVE: f64 = 1e-12;

/// The largest magnitude of each group (position, velocity, attitude = 1, rate) over every
/// frame's state relative to the root, plus 1: the scale round-off is relative to.
fn scales(tree: &FrameTree, ids: &[dynbody::frame::FrameId], parents: &[Option<usize>]) -> [f64; 4] {
    let mut s = [1.0f64, 1.0, 1.0, 1.0];
    for i in 0..ids.len() {
        let r = raw_in_root(tree, ids, parents, i);
        s[0] = s[0].max(r.r.norm() + 1.0);
        s[1] = s[1].max(r.v.norm() + 1.0);
        s[3] = s[3].max(r.w.norm() + 1.0);
    }
    s
}

fn assert_close(got: &Raw, want: &Raw, scale: [f64; 4], context: &str) -> Result<(), TestCaseError> {
    let d = diff(got, want);
    for k in 0..4 {
        prop_assert!(
            d[k] <= RELATIVE * scale[k],
            "{context}: group {k} (r, v, T, ω) differs by {:e}, limit {:e}",
            d[k],
            RELATIVE * scale[k]
        );
    }
    Ok(())
}

fn tree_strategy() -> impl Strategy<Value = (Vec<FrameSpec>, [usize; 3])> {
    (
        prop::collection::vec(frame_spec_strategy(100.0, 10.0, 0.5), 2..13),
        prop::array::uniform3(any::<usize>()),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// rel(A→C) = rel(A→B) ∘ rel(B→C) for any three frames of a random tree.
    #[test]
    fn relative_states_compose((specs, pick) in tree_strategy()) {
        let (tree, ids, parents) = build_tree(&specs);
        let [a, b, c] = pick.map(|p| ids[p % ids.len()]);
        let c_in_a = Raw::of(&tree.relative_state(c, a).unwrap());
        let b_in_a = Raw::of(&tree.relative_state(b, a).unwrap());
        let c_in_b = Raw::of(&tree.relative_state(c, b).unwrap());
        assert_close(&c_in_a, &compose(&b_in_a, &c_in_b), scales(&tree, &ids, &parents), "composition")?;
    }

    /// rel(B→A) is the inverse of rel(A→B).
    #[test]
    fn relative_state_inverts((specs, pick) in tree_strategy()) {
        let (tree, ids, parents) = build_tree(&specs);
        let (a, b) = (ids[pick[0] % ids.len()], ids[pick[1] % ids.len()]);
        let a_in_b = Raw::of(&tree.relative_state(a, b).unwrap());
        let b_in_a = Raw::of(&tree.relative_state(b, a).unwrap());
        assert_close(&a_in_b, &inverse(&b_in_a), scales(&tree, &ids, &parents), "inversion")?;
    }

    /// The engine's common-ancestor path agrees with the test's own route through the root:
    /// rel(R→S) = inverse(root→R) ∘ (root→S), each composed link by link in the test.
    #[test]
    fn relative_state_matches_independent_root_route((specs, pick) in tree_strategy()) {
        let (tree, ids, parents) = build_tree(&specs);
        let (s, r) = (pick[0] % ids.len(), pick[1] % ids.len());
        let engine = Raw::of(&tree.relative_state(ids[s], ids[r]).unwrap());
        let independent = compose(
            &inverse(&raw_in_root(&tree, &ids, &parents, r)),
            &raw_in_root(&tree, &ids, &parents, s),
        );
        assert_close(&engine, &independent, scales(&tree, &ids, &parents), "root route")?;
        // And the engine's own composition, FrameState::compose, agrees with the test's.
        let sa = tree.relative_state(ids[s], ids[0]).unwrap();
        let ra = tree.relative_state(ids[r], ids[0]).unwrap();
        let via_engine = Raw::of(&FrameState::compose(&ra.inverse(), &sa));
        assert_close(&via_engine, &independent, scales(&tree, &ids, &parents), "FrameState::compose")?;
    }
}

/// A frame moving relative to its parent along an analytic path: r(t) = r0 + v0·t + ½a·t²,
/// T(t) = E(u, w·t)·T0 (E = elementary transformation about the unit axis u, which E leaves
/// fixed, so the body-axis rate is the constant ω = w·u).
#[derive(Debug, Clone)]
struct Motion {
    parent_choice: usize,
    r0: Vector3,
    v0: Vector3,
    a: Vector3,
    t0: LeftQuaternion,
    axis: Vector3,
    rate: f64,
}

impl Motion {
    fn state(&self, t: f64) -> FrameState {
        let turn = LeftQuaternion::from_axis_angle(self.axis, self.rate * t, || "axis".into()).unwrap();
        FrameState::new(
            self.r0 + self.v0 * t + self.a * (0.5 * t * t),
            self.v0 + self.a * t,
            self.t0.then(&turn),
            self.axis.normalize() * self.rate,
            || "motion".into(),
        )
        .unwrap()
    }
}

fn motion_strategy() -> impl Strategy<Value = Motion> {
    (
        any::<usize>(),
        vector_strategy(10.0),
        vector_strategy(1.0),
        vector_strategy(0.1),
        attitude_strategy(),
        vector_strategy(1.0).prop_filter("axis", |v| v.norm() > 0.1),
        -0.3f64..0.3,
    )
        .prop_map(|(parent_choice, r0, v0, a, t0, axis, rate)| Motion {
            parent_choice,
            r0,
            v0,
            a,
            t0,
            axis,
            rate,
        })
}

/// Five-point centred derivative, f'(t) ≈ (f(−2h) − 8f(−h) + 8f(h) − f(2h)) / 12h, with
/// truncation error h⁴/30·|f⁽⁵⁾|.
fn five_point<F: Fn(f64) -> Raw, G: Fn(&Raw) -> Vec<f64>>(f: &F, pick: G, t: f64, h: f64) -> Vec<f64> {
    let (m2, m1, p1, p2) = (
        pick(&f(t - 2.0 * h)),
        pick(&f(t - h)),
        pick(&f(t + h)),
        pick(&f(t + 2.0 * h)),
    );
    (0..m2.len())
        .map(|k| (m2[k] - 8.0 * m1[k] + 8.0 * p1[k] - p2[k]) / (12.0 * h))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The relative velocity and angular velocity of any two frames equal the derivatives of
    /// their relative position and attitude, by finite differences along analytic motions.
    #[test]
    fn relative_rates_are_derivatives_of_relative_pose(
        motions in prop::collection::vec(motion_strategy(), 2..8),
        pick in prop::array::uniform2(any::<usize>()),
        t in 0.0f64..2.0,
    ) {
        let mut tree = FrameTree::new();
        let mut ids = vec![tree.add_frame("root", None, true).unwrap()];
        let mut parent_of = vec![None];
        for (i, m) in motions.iter().enumerate().skip(1) {
            let p = m.parent_choice % i;
            ids.push(tree.add_frame(&format!("m{i}"), Some(ids[p]), false).unwrap());
            parent_of.push(Some(p));
        }
        let (s, r) = (pick[0] % ids.len(), pick[1] % ids.len());
        let at = |time: f64| -> Raw {
            let mut tr = tree.clone();
            for i in 1..ids.len() {
                tr.set_state(ids[i], motions[i].state(time)).unwrap();
            }
            Raw::of(&tr.relative_state(ids[s], ids[r]).unwrap())
        };
        // Error budget from the path between the frames: Ω = sum of link rates; the 5th
        // derivative of the relative position is at most Σ(|r_i|Ω⁵ + 5|v_i|Ω⁴ + 10|a_i|Ω³)
        // over the links (Leibniz rule on products of rotations and quadratic offsets).
        let mut on_path = vec![false; ids.len()];
        for start in [s, r] {
            let mut c = start;
            while let Some(p) = parent_of[c] { on_path[c] = !on_path[c]; c = p; }
        }
        let (mut omega, mut distance) = (0.0f64, 0.0f64);
        for i in (1..ids.len()).filter(|&i| on_path[i]) {
            omega += motions[i].rate.abs();
            distance += motions[i].r0.norm() + 2.0 * motions[i].v0.norm() + 2.0 * motions[i].a.norm();
        }
        let mut fifth = 0.0f64;
        for i in (1..ids.len()).filter(|&i| on_path[i]) {
            let m = &motions[i];
            let (rmax, vmax) = (m.r0.norm() + 2.0 * m.v0.norm() + 2.0 * m.a.norm(), m.v0.norm() + 2.0 * m.a.norm());
            fifth += rmax * omega.powi(5) + 5.0 * vmax * omega.powi(4) + 10.0 * m.a.norm() * omega.powi(3);
        }
        let h: f64 = 5e-4;
        // Truncation + round-off (stencil weights sum to 18/12 of ε·|f|/h), times 4 for margin.
        let eps = f64::EPSILON;
        let tol_v = 4.0 * (h.powi(4) / 30.0 * fifth + 1.5 * eps * (distance + 1.0) / h);
        let tol_w = 4.0 * (h.powi(4) / 30.0 * 3.0 * omega.powi(5) + 1.5 * eps * 3.0 / h);

        let now = at(t);
        let dr = five_point(&at, |x| x.r.as_slice().to_vec(), t, h);
        for (k, fd) in dr.iter().enumerate() {
            prop_assert!((fd - now.v[k]).abs() <= tol_v,
                "velocity[{k}] {} vs finite difference {fd} (tol {tol_v:e})", now.v[k]);
        }
        // Ṫ = −[ω×]·T  ⇒  [ω×] = −Ṫ·Tᵀ.
        let dt = five_point(&at, |x| x.t.as_slice().to_vec(), t, h);
        let t_dot = Matrix3::from_column_slice(&dt);
        let skew = -t_dot * now.t.transpose();
        let omega_fd = Vector3::new(skew[(2, 1)] - skew[(1, 2)], skew[(0, 2)] - skew[(2, 0)], skew[(1, 0)] - skew[(0, 1)]) * 0.5;
        prop_assert!((omega_fd - now.w).amax() <= tol_w,
            "angular velocity {:?} vs finite difference {:?} (tol {tol_w:e})", now.w, omega_fd);
    }
}
