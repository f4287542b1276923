//! Frame-tree conventions (docs/conventions.md) and bad input: every rule broken gives a
//! typed error naming the offender, and the tree is unchanged.

use dynbody::frame::{FrameState, FrameTree, Reparent};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use dynbody::Error;
use std::f64::consts::FRAC_PI_2;

/// One frame as observed: name, parent name, children names, inertial flag, state.
type FrameRow = (String, Option<String>, Vec<String>, bool, FrameState);

/// Everything observable about a tree, in a comparable form.
fn snapshot(tree: &FrameTree) -> Vec<FrameRow> {
    let mut rows: Vec<_> = tree
        .iter()
        .map(|(_, f)| {
            let parent = f.parent().map(|p| tree.name(p).unwrap().to_string());
            let children = f
                .children()
                .iter()
                .map(|c| tree.name(*c).unwrap().to_string())
                .collect();
            (
                f.name().to_string(),
                parent,
                children,
                f.is_inertial(),
                *f.state(),
            )
        })
        .collect();
    rows.sort_by(|a, b| a.0.cmp(&b.0));
    rows
}

fn sample_tree() -> FrameTree {
    let mut t = FrameTree::new();
    let root = t.add_frame("root", None, true).unwrap();
    let earth = t.add_frame("Earth.inertial", Some(root), true).unwrap();
    t.set_position(earth, Vector3::new(1.5e11, 0.0, 0.0)).unwrap();
    let pfix = t.add_frame("Earth.pfix", Some(earth), false).unwrap();
    t.set_ang_vel(pfix, Vector3::new(0.0, 0.0, 7.292e-5)).unwrap();
    let body = t.add_frame("body", Some(earth), false).unwrap();
    t.add_frame("body.antenna", Some(body), false).unwrap();
    t
}

fn w() -> String {
    "q".into()
}

/// A frame turned +90° about its parent's z axis: Q = [cos 45°, 0, 0, −sin 45°]; a point on
/// the parent's x axis lies on the frame's −y axis; a point on the frame's x axis lies on the
/// parent's +y axis.
#[test]
fn frame_turned_90_degrees_about_z() {
    let mut t = FrameTree::new();
    let a = t.add_frame("A", None, true).unwrap();
    let b = t.add_frame("B", Some(a), false).unwrap();
    let q = LeftQuaternion::from_axis_angle(Vector3::z(), FRAC_PI_2, w).unwrap();
    t.set_attitude(b, q).unwrap();
    let c = 45f64.to_radians().cos();
    let got = t.get(b).unwrap().state().attitude().to_scalar_first();
    for (g, e) in got.iter().zip([c, 0.0, 0.0, -c]) {
        assert!((g - e).abs() < 1e-15);
    }
    // Point P one metre along A's x axis, expressed relative to B: B's −y.
    let p = t.add_frame("P", Some(a), false).unwrap();
    t.set_position(p, Vector3::x()).unwrap();
    let p_in_b = t.relative_state(p, b).unwrap();
    assert!(
        (p_in_b.position + Vector3::y()).norm() < 1e-15,
        "{:?}",
        p_in_b.position
    );
    // Point C one metre along B's x axis, relative to A: A's +y.
    let cpt = t.add_frame("C", Some(b), false).unwrap();
    t.set_position(cpt, Vector3::x()).unwrap();
    assert!((t.relative_state(cpt, a).unwrap().position - Vector3::y()).norm() < 1e-15);
}

/// A point fixed in a frame spinning at ω about z moves, seen from the parent, at ω × r.
/// Seen from the point's own frame (rigidly carried round A's origin), A's origin stands
/// still: the −T·v term and the −ω × r transport term cancel exactly; A spins at −ω.
#[test]
fn transport_velocity_of_a_point_on_a_spinning_frame() {
    let mut t = FrameTree::new();
    let a = t.add_frame("A", None, true).unwrap();
    let spin = t.add_frame("spin", Some(a), false).unwrap();
    let omega = 0.2;
    t.set_ang_vel(spin, Vector3::new(0.0, 0.0, omega)).unwrap();
    let tip = t.add_frame("tip", Some(spin), false).unwrap();
    t.set_position(tip, Vector3::new(3.0, 0.0, 0.0)).unwrap();
    let tip_in_a = t.relative_state(tip, a).unwrap();
    assert!((tip_in_a.velocity - Vector3::new(0.0, 3.0 * omega, 0.0)).norm() < 1e-15);
    assert!((tip_in_a.ang_vel - Vector3::new(0.0, 0.0, omega)).norm() < 1e-15);
    let a_in_tip = t.relative_state(a, tip).unwrap();
    assert!((a_in_tip.position - Vector3::new(-3.0, 0.0, 0.0)).norm() < 1e-15);
    assert!(a_in_tip.velocity.norm() < 1e-15, "{:?}", a_in_tip.velocity);
    assert!((a_in_tip.ang_vel - Vector3::new(0.0, 0.0, -omega)).norm() < 1e-15);
}

#[test]
fn re_parenting_preserving_world_state_keeps_relative_states() {
    let mut t = sample_tree();
    let ant = t.id("body.antenna").unwrap();
    t.set_position(ant, Vector3::new(1.0, 2.0, 3.0)).unwrap();
    t.set_ang_vel(ant, Vector3::new(0.01, 0.0, 0.0)).unwrap();
    let pfix = t.id("Earth.pfix").unwrap();
    let before = t.relative_state(ant, pfix).unwrap();
    t.reparent(ant, Some(pfix), Reparent::PreserveWorldState).unwrap();
    assert_eq!(t.get(ant).unwrap().parent(), Some(pfix));
    assert_eq!(t.get(ant).unwrap().depth(), 3);
    let after = t.relative_state(ant, t.id("root").unwrap()).unwrap();
    let root_before = {
        let mut u = sample_tree();
        let a = u.id("body.antenna").unwrap();
        u.set_position(a, Vector3::new(1.0, 2.0, 3.0)).unwrap();
        u.set_ang_vel(a, Vector3::new(0.01, 0.0, 0.0)).unwrap();
        u.relative_state(a, u.id("root").unwrap()).unwrap()
    };
    // Positions near 1.5e11 m: round-off ~1e11·ε ≈ 3e-5 m.
    assert!((after.position - root_before.position).norm() < 1e-4);
    assert!((after.velocity - root_before.velocity).norm() < 1e-9);
    assert!(after.attitude().angle_to(root_before.attitude()) < 1e-14);
    assert!((t.get(ant).unwrap().state().position - before.position).norm() < 1e-12);
    // KeepRelativeState moves the frame: its numbers are unchanged, now relative to 'body'.
    let body = t.id("body").unwrap();
    let numbers = *t.get(ant).unwrap().state();
    t.reparent(ant, Some(body), Reparent::KeepRelativeState).unwrap();
    assert_eq!(*t.get(ant).unwrap().state(), numbers);
}

// ---- bad input: a typed error naming the offender, and the tree unchanged ----

fn assert_unchanged(before: &FrameTree, after: &FrameTree) {
    assert_eq!(
        snapshot(before),
        snapshot(after),
        "a failed operation changed the tree"
    );
}

#[test]
fn non_unit_quaternion_is_rejected() {
    let err = LeftQuaternion::from_scalar_first([0.9, 0.0, 0.0, 0.0], || "frame 'body' attitude".into())
        .unwrap_err();
    assert!(matches!(err, Error::NotUnitQuaternion { ref what, .. } if what == "frame 'body' attitude"));
    assert!(err.to_string().contains("frame 'body' attitude"));
}

#[test]
fn non_orthonormal_matrix_is_rejected_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let body = t.id("body").unwrap();
    let mut m = Matrix3::identity();
    m[(0, 0)] = 1.1;
    let err = t.set_attitude_matrix(body, &m).unwrap_err();
    assert!(
        matches!(err, Error::NotOrthonormal { ref what, .. } if what.contains("'body'")),
        "{err}"
    );
    let reflection = -Matrix3::identity();
    let err = t.set_attitude_matrix(body, &reflection).unwrap_err();
    assert!(
        matches!(err, Error::NotProperRotation { ref what, .. } if what.contains("'body'")),
        "{err}"
    );
    assert_unchanged(&before, &t);
}

#[test]
fn nan_and_infinity_are_rejected_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let body = t.id("body").unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let v = Vector3::new(1.0, bad, 0.0);
        for err in [
            t.set_position(body, v).unwrap_err(),
            t.set_velocity(body, v).unwrap_err(),
            t.set_ang_vel(body, v).unwrap_err(),
        ] {
            assert!(
                matches!(err, Error::NonFinite { ref what } if what.contains("'body'")),
                "{err}"
            );
        }
        // A state whose public fields were written directly is checked too.
        let mut s = FrameState::identity();
        s.velocity = v;
        assert!(matches!(t.set_state(body, s), Err(Error::NonFinite { .. })));
    }
    assert_unchanged(&before, &t);
}

#[test]
fn unknown_name_is_rejected() {
    let t = sample_tree();
    let err = t.id("Mars.inertial").unwrap_err();
    assert_eq!(
        err,
        Error::UnknownName {
            kind: "frame",
            name: "Mars.inertial".into()
        }
    );
    assert_eq!(err.to_string(), "unknown frame 'Mars.inertial'");
    assert!(t.relative_state_by_name("body", "nowhere").is_err());
}

#[test]
fn duplicate_and_invalid_names_are_rejected_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let root = t.id("root").unwrap();
    let err = t.add_frame("body", Some(root), false).unwrap_err();
    assert_eq!(
        err,
        Error::DuplicateName {
            kind: "frame",
            name: "body".into()
        }
    );
    for bad in ["", " body2", "body2 "] {
        assert!(matches!(
            t.add_frame(bad, Some(root), false),
            Err(Error::InvalidName { .. })
        ));
    }
    assert_unchanged(&before, &t);
}

#[test]
fn reparenting_into_a_cycle_is_rejected_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let body = t.id("body").unwrap();
    let antenna = t.id("body.antenna").unwrap();
    for mode in [Reparent::PreserveWorldState, Reparent::KeepRelativeState] {
        let err = t.reparent(body, Some(antenna), mode).unwrap_err();
        assert_eq!(
            err,
            Error::Cycle {
                kind: "frame",
                child: "body".into(),
                new_parent: "body.antenna".into()
            }
        );
        assert!(matches!(
            t.reparent(body, Some(body), mode),
            Err(Error::Cycle { .. })
        ));
    }
    assert_unchanged(&before, &t);
}

#[test]
fn removing_a_frame_with_children_is_rejected_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let body = t.id("body").unwrap();
    let err = t.remove_frame(body).unwrap_err();
    assert_eq!(
        err,
        Error::HasChildren {
            kind: "frame",
            name: "body".into(),
            count: 1,
            first_child: "body.antenna".into()
        }
    );
    assert_unchanged(&before, &t);
    // Removing the leaf first, then the parent, works; the old handle is then stale.
    let antenna = t.id("body.antenna").unwrap();
    t.remove_frame(antenna).unwrap();
    t.remove_frame(body).unwrap();
    assert!(matches!(t.get(body), Err(Error::StaleHandle { .. })));
    assert!(matches!(t.id("body"), Err(Error::UnknownName { .. })));
    assert_eq!(t.len(), 3);
}

#[test]
fn inertial_frame_rules_are_enforced_and_tree_unchanged() {
    let mut t = sample_tree();
    let before = t.clone();
    let pfix = t.id("Earth.pfix").unwrap();
    let earth = t.id("Earth.inertial").unwrap();
    // An inertial frame under a rotating frame.
    let err = t.add_frame("bad.inertial", Some(pfix), true).unwrap_err();
    assert!(
        matches!(err, Error::InertialFrameRule { ref frame, .. } if frame == "bad.inertial"),
        "{err}"
    );
    // An inertial frame that rotates.
    let err = t.set_ang_vel(earth, Vector3::new(0.0, 0.0, 1e-9)).unwrap_err();
    assert!(matches!(err, Error::InertialFrameRule { ref frame, .. } if frame == "Earth.inertial"));
    // Moving an inertial frame under a rotating one.
    assert!(matches!(
        t.reparent(earth, Some(pfix), Reparent::KeepRelativeState),
        Err(Error::Cycle { .. }) | Err(Error::InertialFrameRule { .. })
    ));
    // A root's state is the identity.
    let root = t.id("root").unwrap();
    assert!(matches!(
        t.set_position(root, Vector3::x()),
        Err(Error::InvalidValue { .. })
    ));
    assert_unchanged(&before, &t);
}

#[test]
fn frames_in_different_trees_have_no_relative_state() {
    let mut t = sample_tree();
    let other = t.add_frame("other_root", None, true).unwrap();
    let err = t.relative_state(other, t.id("body").unwrap()).unwrap_err();
    assert_eq!(
        err,
        Error::NotConnected {
            a: "other_root".into(),
            b: "body".into()
        }
    );
    // Preserving world state across trees is impossible: an error, tree unchanged.
    let before = t.clone();
    let body = t.id("body").unwrap();
    assert!(matches!(
        t.reparent(body, Some(other), Reparent::PreserveWorldState),
        Err(Error::NotConnected { .. })
    ));
    assert_unchanged(&before, &t);
}
