//! DynBody states: propagation from any source frame against an
//! independent geometric computation, staged initialization in the order of spec
//! Table 3.1, the integration-frame switch, and bad input.

mod common;

use common::{attitude_strategy, compose, Raw};
use dynbody::body::{AttachGeometry, BodyOptions, IntegratedFrame, StateItems};
use dynbody::frame::FrameState;
use dynbody::handles::{BodyId, FrameId};
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{InertiaTensor, LeftQuaternion, Matrix3, Pose, Vector3};
use dynbody::world::World;
use dynbody::Error;
use proptest::prelude::*;

// ---------- random geometry ----------

#[derive(Debug, Clone)]
struct BodySpec {
    mass: f64,
    com: Vector3,
    t_sb: LeftQuaternion,
    points: Vec<(Vector3, LeftQuaternion)>,
    parent_choice: usize,
    attach_position: Vector3,
    attach_attitude: LeftQuaternion,
    structure_integrated: bool,
}

fn vec3(bound: f64) -> impl Strategy<Value = Vector3> {
    prop::array::uniform3(-bound..bound).prop_map(Vector3::from)
}

fn body_strategy() -> impl Strategy<Value = BodySpec> {
    (
        (1.0f64..1000.0, vec3(5.0), attitude_strategy()),
        prop::collection::vec((vec3(5.0), attitude_strategy()), 0..3),
        (any::<usize>(), vec3(10.0), attitude_strategy(), any::<bool>()),
    )
        .prop_map(
            |((mass, com, t_sb), points, (parent_choice, attach_position, attach_attitude, s))| BodySpec {
                mass,
                com,
                t_sb,
                points,
                parent_choice,
                attach_position,
                attach_attitude,
                structure_integrated: s,
            },
        )
}

fn core_of(s: &BodySpec) -> MassProperties {
    let w = || "random body".to_string();
    let inertia =
        InertiaTensor::new(Matrix3::from_diagonal(&Vector3::new(3.0, 4.0, 5.0)) * s.mass, w).unwrap();
    MassProperties::new(s.mass, s.com, s.t_sb.matrix(), inertia, w).unwrap()
}

/// A world with an inertial root, the bodies attached at initialization (body i under
/// body `parent_choice % i` at the random pose), every mass point registered.
fn build(specs: &[BodySpec]) -> (World, FrameId, Vec<BodyId>, Vec<Option<usize>>) {
    let mut w = World::new();
    let root = w.add_frame("inertial", None, true).unwrap();
    let mut ids = Vec::new();
    let mut parent_of = Vec::new();
    for (i, s) in specs.iter().enumerate() {
        let options = BodyOptions {
            integrated: if s.structure_integrated {
                IntegratedFrame::Structure
            } else {
                IntegratedFrame::CompositeBody
            },
            ..BodyOptions::default()
        };
        let id = w.add_body(&format!("b{i}"), core_of(s), root, options).unwrap();
        for (k, (p, q)) in s.points.iter().enumerate() {
            w.add_mass_point(id, MassPoint::from_quaternion(&format!("p{k}"), *p, q).unwrap())
                .unwrap();
            w.register_vehicle_point(id, &format!("p{k}")).unwrap();
        }
        ids.push(id);
        parent_of.push(None);
        if i > 0 {
            let p = s.parent_choice % i;
            let pose =
                Pose::from_quaternion(s.attach_position, &s.attach_attitude, || "pose".into()).unwrap();
            w.attach_at_initialization(id, ids[p], AttachGeometry::Pose(pose))
                .unwrap();
            parent_of[i] = Some(p);
        }
    }
    (w, root, ids, parent_of)
}

/// The test's own pose algebra: (r, T) of C in A from B in A and C in B.
fn then(ab: &(Vector3, Matrix3), bc: &(Vector3, Matrix3)) -> (Vector3, Matrix3) {
    (ab.0 + ab.1.transpose() * bc.0, bc.1 * ab.1)
}

fn inverse(ab: &(Vector3, Matrix3)) -> (Vector3, Matrix3) {
    (-(ab.1 * ab.0), ab.1.transpose())
}

/// Pose of body i's structure in body 0's structure, from the chosen attach poses.
fn structure_in_root(specs: &[BodySpec], parent_of: &[Option<usize>], i: usize) -> (Vector3, Matrix3) {
    match parent_of[i] {
        None => (Vector3::zeros(), Matrix3::identity()),
        Some(p) => then(
            &structure_in_root(specs, parent_of, p),
            &(specs[i].attach_position, specs[i].attach_attitude.matrix()),
        ),
    }
}

/// Composite CoM of body i's subtree in body i's structure (direct mass-weighted sum).
fn composite_com(specs: &[BodySpec], parent_of: &[Option<usize>], i: usize) -> Vector3 {
    let in_i = |k: usize| -> Option<(Vector3, Matrix3)> {
        let mut pose = (Vector3::zeros(), Matrix3::identity());
        let mut c = k;
        while c != i {
            let p = parent_of[c]?;
            pose = then(
                &(specs[c].attach_position, specs[c].attach_attitude.matrix()),
                &pose,
            );
            c = p;
        }
        Some(pose)
    };
    let (mut m, mut moment) = (0.0, Vector3::zeros());
    for (k, s) in specs.iter().enumerate() {
        if let Some((r, t)) = in_i(k) {
            m += s.mass;
            moment += (r + t.transpose() * s.com) * s.mass;
        }
    }
    moment / m
}

/// Every body frame's pose in body 0's structure, keyed by frame handle.
fn frame_poses(
    w: &World,
    specs: &[BodySpec],
    ids: &[BodyId],
    parent_of: &[Option<usize>],
) -> Vec<(FrameId, (Vector3, Matrix3))> {
    let mut out = Vec::new();
    for (i, s) in specs.iter().enumerate() {
        let sr = structure_in_root(specs, parent_of, i);
        let b = w.body(ids[i]).unwrap();
        let t_sb = s.t_sb.matrix();
        out.push((b.structure(), sr));
        out.push((b.core_body(), then(&sr, &(s.com, t_sb))));
        out.push((
            b.composite_body(),
            then(&sr, &(composite_com(specs, parent_of, i), t_sb)),
        ));
        for (k, (p, q)) in s.points.iter().enumerate() {
            let frame = w.frame_id(&format!("b{i}.p{k}")).unwrap();
            out.push((frame, then(&sr, &(*p, q.matrix()))));
        }
    }
    out
}

/// The rigid offset of a frame at `pose` in a frame with state `s` (zero relative motion).
fn offset(s: &Raw, pose: &(Vector3, Matrix3)) -> Raw {
    compose(
        s,
        &Raw {
            r: pose.0,
            v: Vector3::zeros(),
            t: pose.1,
            w: Vector3::zeros(),
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// A full state set on any body frame of a random tree (points of children included:
    /// reverse paths; the root's frames: forward paths) propagates to every frame as the
    /// independent geometry says, to 1e-12 relative.
    #[test]
    fn propagation_from_any_source_matches_geometry(
        specs in prop::collection::vec(body_strategy(), 1..5),
        pick in any::<usize>(),
        position in vec3(1.0e3), velocity in vec3(10.0), attitude in attitude_strategy(), rate in vec3(0.5),
    ) {
        let (mut w, _, ids, parent_of) = build(&specs);
        let poses = frame_poses(&w, &specs, &ids, &parent_of);
        let (source, source_pose) = poses[pick % poses.len()];
        let state = FrameState::new(position, velocity, attitude, rate, || "input".into()).unwrap();
        // Set through the tree's root body or through the source's own body: both are the same tree.
        w.set_state(ids[pick % ids.len()], StateItems::ALL, &state, source).unwrap();
        w.propagate_full_state(ids[0]).unwrap();
        let source_raw = Raw::of(&state);
        let source_inverse = inverse(&source_pose);
        // Round-off is relative to the largest lengths and speeds involved.
        let length = 1.0e3 + 100.0;
        let speed = 10.0 + 0.5 * 100.0;
        for (frame, pose) in &poses {
            let expected = offset(&source_raw, &then(&source_inverse, pose));
            let got = Raw::of(w.frames().get(*frame).unwrap().state());
            let name = w.frames().name(*frame).unwrap().to_string();
            prop_assert!((got.r - expected.r).amax() <= 1e-12 * length, "{name} position {:?} vs {:?}", got.r, expected.r);
            prop_assert!((got.v - expected.v).amax() <= 1e-12 * speed, "{name} velocity");
            prop_assert!((got.t - expected.t).amax() <= 1e-12, "{name} attitude");
            prop_assert!((got.w - expected.w).amax() <= 1e-12, "{name} rate");
            prop_assert_eq!(w.initialized_items(*frame).unwrap(), StateItems::ALL);
        }
    }
}

// ---------- staged initialization ----------

fn two_body_world() -> (World, FrameId, BodyId, BodyId) {
    let mut w = World::new();
    let root = w.add_frame("inertial", None, true).unwrap();
    let spec = |m: f64, com: Vector3| {
        MassProperties::aligned(m, com, Matrix3::from_diagonal_element(10.0 * m), || "b".into()).unwrap()
    };
    let a = w
        .add_body(
            "a",
            spec(100.0, Vector3::new(1.0, 0.5, 0.0)),
            root,
            BodyOptions::default(),
        )
        .unwrap();
    let b = w
        .add_body(
            "b",
            spec(50.0, Vector3::new(0.0, 0.0, 2.0)),
            root,
            BodyOptions::default(),
        )
        .unwrap();
    w.add_mass_point(
        a,
        MassPoint::new("port", Vector3::new(3.0, 0.0, 0.0), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.add_mass_point(
        b,
        MassPoint::new("dock", Vector3::zeros(), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.add_mass_point(
        b,
        MassPoint::new("antenna", Vector3::new(0.0, 1.0, 4.0), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.register_vehicle_point(b, "antenna").unwrap();
    w.attach_at_initialization(
        b,
        a,
        AttachGeometry::Points {
            child_point: "dock",
            parent_point: "port",
        },
    )
    .unwrap();
    (w, root, a, b)
}

fn all_body_frames(w: &World) -> Vec<FrameId> {
    w.bodies()
        .flat_map(|(_, b)| b.frames().iter().map(|f| f.frame).collect::<Vec<_>>())
        .collect()
}

/// Orientation, then rate, then position, then velocity, each from a different frame: each
/// item propagates as soon as its prerequisites exist (spec Table 3.1); an item set too
/// early waits at its source.
#[test]
fn dynbody_5_staged_initialization_follows_table_3_1() {
    let (mut w, _, a, b) = two_body_world();
    let antenna = w.frame_id("b.antenna").unwrap();
    let a_structure = w.body(a).unwrap().structure();
    let b_core = w.body(b).unwrap().core_body();
    let a_composite = w.body(a).unwrap().composite_body();
    // Position first (needs attitude): it stays at its source.
    w.set_position(a, antenna, Vector3::new(7.0e6, 0.0, 0.0)).unwrap();
    assert_eq!(w.propagate_state(a).unwrap(), StateItems::NONE);
    assert_eq!(w.initialized_items(antenna).unwrap(), StateItems::POSITION);
    assert_eq!(w.initialized_items(a_composite).unwrap(), StateItems::NONE);
    assert!(matches!(
        w.propagate_full_state(a),
        Err(Error::IncompleteState { .. })
    ));
    // Velocity too early as well (needs attitude and rate).
    w.set_velocity(b, a_structure, Vector3::new(0.0, 7.5e3, 0.0))
        .unwrap();
    assert_eq!(w.propagate_state(b).unwrap(), StateItems::NONE);
    // Attitude from b's core body: attitude and the waiting position propagate.
    let q = LeftQuaternion::from_axis_angle(Vector3::new(0.3, -1.0, 0.2), 0.8, || "q".into()).unwrap();
    w.set_attitude(b, b_core, q).unwrap();
    let known = w.propagate_state(a).unwrap();
    assert_eq!(known, StateItems::ATTITUDE.with(StateItems::POSITION));
    for f in all_body_frames(&w) {
        let items = w.initialized_items(f).unwrap();
        assert!(
            items.contains(StateItems::ATTITUDE.with(StateItems::POSITION)),
            "{}",
            w.frames().name(f).unwrap()
        );
        assert!(!items.contains(StateItems::RATE));
    }
    // The velocity set on a's structure is still waiting (only there).
    assert_eq!(
        w.initialized_items(a_structure).unwrap(),
        StateItems::ATTITUDE
            .with(StateItems::POSITION)
            .with(StateItems::VELOCITY)
    );
    let err = w.propagate_full_state(a).unwrap_err();
    assert!(
        matches!(err, Error::IncompleteState { ref missing, .. } if missing == "velocity, rate"),
        "{err}"
    );
    // Rate from the antenna: rate and the waiting velocity propagate: full state.
    w.set_attitude_rate(a, antenna, Vector3::new(0.0, 0.0, 1e-3))
        .unwrap();
    w.propagate_full_state(a).unwrap();
    for f in all_body_frames(&w) {
        assert_eq!(w.initialized_items(f).unwrap(), StateItems::ALL);
    }
    // And the values are the ones set, read back at their frames.
    let s = w.frames().get(antenna).unwrap().state();
    assert!((s.position - Vector3::new(7.0e6, 0.0, 0.0)).norm() < 1e-8);
    assert!(
        s.attitude().angle_to(&q) < 1e-15,
        "b's core and antenna axes coincide (identity offsets)"
    );
    assert!((s.ang_vel - Vector3::new(0.0, 0.0, 1e-3)).norm() < 1e-18);
    assert!(
        (w.frames().get(a_structure).unwrap().state().velocity - Vector3::new(0.0, 7.5e3, 0.0)).norm() < 1e-9
    );
}

#[test]
fn set_state_source_requires_initialized_items() {
    let (mut w, _, a, _) = two_body_world();
    let comp = w.body(a).unwrap().composite_body();
    let err = w.set_state_source(a, StateItems::ATTITUDE, comp).unwrap_err();
    assert!(matches!(err, Error::IncompleteState { .. }), "{err}");
    w.set_attitude(a, comp, LeftQuaternion::identity()).unwrap();
    w.set_state_source(a, StateItems::ATTITUDE, comp).unwrap();
    assert_eq!(w.propagate_state(a).unwrap(), StateItems::ATTITUDE);
}

// ---------- integration frame switch ----------

/// Two inertial frames in uniform relative motion with aligned axes: switching keeps every
/// body frame's state relative to their common parent (DynBody_3).
#[test]
fn dynbody_3_frame_switch_preserves_world_state() {
    let mut w = World::new();
    let root = w.add_frame("root", None, true).unwrap();
    let a = w.add_frame("A", Some(root), true).unwrap();
    let b = w.add_frame("B", Some(root), true).unwrap();
    let mut sa = FrameState::identity();
    // Offsets of a few hundred km and states of ~1e6 m, ~1e3 m/s relative to the common
    // parent: one ulp is ~1.2e-10 m and ~1.1e-13 m/s, so the limits of 1e-9 m and
    // 1e-12 m/s are ~8 ulps (the switch adds and subtracts each offset once).
    sa.position = Vector3::new(2.0e5, -1.0e5, 5.0e4);
    w.set_frame_state(a, sa).unwrap();
    let mut sb = FrameState::identity();
    sb.position = Vector3::new(-3.0e5, 4.0e5, 1.0e5);
    sb.velocity = Vector3::new(-100.0, 90.0, 3.0);
    w.set_frame_state(b, sb).unwrap();
    let core = MassProperties::aligned(
        1000.0,
        Vector3::new(0.7, -0.2, 1.5),
        Matrix3::from_diagonal(&Vector3::new(900.0, 1000.0, 1100.0)),
        || "v".into(),
    )
    .unwrap();
    let v = w.add_body("vehicle", core, a, BodyOptions::default()).unwrap();
    w.add_mass_point(
        v,
        MassPoint::new("sensor", Vector3::new(2.0, 1.0, -1.0), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.register_vehicle_point(v, "sensor").unwrap();
    let comp = w.body(v).unwrap().composite_body();
    let state = FrameState::new(
        Vector3::new(7.0e5, 1.0e5, -2.0e4),
        Vector3::new(10.0, 750.0, 5.0),
        LeftQuaternion::identity(),
        Vector3::new(1e-3, -2e-3, 5e-4),
        || "s".into(),
    )
    .unwrap();
    w.set_state(v, StateItems::ALL, &state, comp).unwrap();
    w.propagate_full_state(v).unwrap();
    let frames: Vec<FrameId> = w.body(v).unwrap().frames().iter().map(|f| f.frame).collect();
    let before: Vec<FrameState> = frames
        .iter()
        .map(|&f| w.relative_state(f, root).unwrap())
        .collect();
    w.switch_integration_frame(v, b).unwrap();
    assert_eq!(w.body(v).unwrap().integration_frame(), b);
    for (k, &f) in frames.iter().enumerate() {
        assert_eq!(w.frames().get(f).unwrap().parent(), Some(b));
        let after = w.relative_state(f, root).unwrap();
        let dr = (after.position - before[k].position).amax();
        let dv = (after.velocity - before[k].velocity).amax();
        assert!(dr <= 1e-9, "position moved by {dr:e} m");
        assert!(dv <= 1e-12, "velocity changed by {dv:e} m/s");
        assert_eq!(after.matrix(), before[k].matrix(), "aligned axes: attitude exact");
        assert_eq!(after.ang_vel, before[k].ang_vel, "aligned axes: rate exact");
    }
}

/// The same switch with B's axes turned (still non-rotating): attitude and rate relative to
/// the root survive to round-off (a few ulps of unit-size elements).
#[test]
fn frame_switch_with_turned_axes_preserves_attitude() {
    let (mut w, root, a, _) = two_body_world();
    let b = w.add_frame("B", Some(root), true).unwrap();
    let mut sb = FrameState::identity();
    sb.set_attitude(
        LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, -0.5), 2.1, || "q".into()).unwrap(),
    );
    sb.position = Vector3::new(1.0e4, 0.0, -3.0e3);
    sb.velocity = Vector3::new(0.0, -5.0, 2.0);
    w.set_frame_state(b, sb).unwrap();
    let comp = w.body(a).unwrap().composite_body();
    let q = LeftQuaternion::from_axis_angle(Vector3::new(0.0, 1.0, 1.0), -0.4, || "q".into()).unwrap();
    let state = FrameState::new(
        Vector3::new(7.0e5, 0.0, 1.0e4),
        Vector3::new(0.0, 750.0, 1.0),
        q,
        Vector3::new(0.01, 0.0, -0.02),
        || "s".into(),
    )
    .unwrap();
    w.set_state(a, StateItems::ALL, &state, comp).unwrap();
    w.propagate_full_state(a).unwrap();
    let frames = all_body_frames(&w);
    let before: Vec<FrameState> = frames
        .iter()
        .map(|&f| w.relative_state(f, root).unwrap())
        .collect();
    w.switch_integration_frame(a, b).unwrap();
    for (k, &f) in frames.iter().enumerate() {
        let after = w.relative_state(f, root).unwrap();
        assert!((after.position - before[k].position).amax() <= 1e-9);
        assert!((after.velocity - before[k].velocity).amax() <= 1e-12);
        assert!((after.matrix() - before[k].matrix()).amax() <= 1e-15);
        assert!((after.ang_vel - before[k].ang_vel).amax() <= 1e-17);
    }
}

// ---------- bad input: a typed error, and no state changed ----------

/// Every frame's name, parent and state, and every body frame's initialized items.
fn snapshot(w: &World) -> Vec<String> {
    let mut rows: Vec<String> = w
        .frames()
        .iter()
        .map(|(id, f)| {
            let parent = f.parent().map(|p| w.frames().name(p).unwrap().to_string());
            format!(
                "{} {:?} {:?} {:?}",
                f.name(),
                parent,
                f.state(),
                w.initialized_items(id).ok()
            )
        })
        .collect();
    rows.sort();
    rows
}

#[test]
fn non_inertial_integration_frame_is_rejected() {
    let (mut w, root, a, _) = two_body_world();
    let spinning = w.add_frame("Earth.pfix", Some(root), false).unwrap();
    let before = snapshot(&w);
    let core = MassProperties::aligned(1.0, Vector3::zeros(), Matrix3::identity(), || "c".into()).unwrap();
    let err = w
        .add_body("c", core, spinning, BodyOptions::default())
        .unwrap_err();
    assert!(
        matches!(err, Error::NotInertial { ref frame, .. } if frame == "Earth.pfix"),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "frame 'Earth.pfix' is not inertial: it cannot be the integration frame of body 'c' (an integration frame must be inertial, spec §3.1.1.4)"
    );
    let err = w.switch_integration_frame(a, spinning).unwrap_err();
    assert!(matches!(err, Error::NotInertial { .. }), "{err}");
    // A body frame is not an integration frame either.
    let b_structure = w.frame_id("b.structure").unwrap();
    assert!(w
        .add_body("d", core, b_structure, BodyOptions::default())
        .is_err());
    assert!(matches!(w.body_id("c"), Err(Error::UnknownName { .. })));
    assert_eq!(snapshot(&w), before);
}

#[test]
fn unknown_names_are_rejected() {
    let (mut w, _, a, b) = two_body_world();
    let before = snapshot(&w);
    assert_eq!(
        w.frame_id("b.nose"),
        Err(Error::UnknownName {
            kind: "frame",
            name: "b.nose".into()
        })
    );
    assert_eq!(
        w.body_id("c"),
        Err(Error::UnknownName {
            kind: "body",
            name: "c".into()
        })
    );
    let err = w.register_vehicle_point(b, "nose").unwrap_err();
    assert_eq!(
        err,
        Error::UnknownPoint {
            kind: "mass body",
            body: "b".into(),
            point: "nose".into()
        }
    );
    let err = w
        .attach_at_initialization(
            a,
            b,
            AttachGeometry::Points {
                child_point: "x",
                parent_point: "y",
            },
        )
        .unwrap_err();
    assert!(
        matches!(err, Error::Cycle { .. } | Error::UnknownPoint { .. }),
        "{err}"
    );
    assert_eq!(snapshot(&w), before);
}

#[test]
fn a_frame_of_another_unattached_body_is_rejected() {
    let (mut w, root, a, _) = two_body_world();
    let core = MassProperties::aligned(5.0, Vector3::zeros(), Matrix3::identity(), || "c".into()).unwrap();
    let c = w.add_body("c", core, root, BodyOptions::default()).unwrap();
    let before = snapshot(&w);
    let c_structure = w.body(c).unwrap().structure();
    let err = w.set_position(a, c_structure, Vector3::x()).unwrap_err();
    assert!(
        matches!(err, Error::FrameNotOfBody { ref frame, ref body, ref reason } if frame == "c.structure" && body == "a" && reason.contains("'c'")),
        "{err}"
    );
    // A frame that is not a body frame at all.
    let err = w.set_attitude(a, root, LeftQuaternion::identity()).unwrap_err();
    assert!(matches!(err, Error::FrameNotOfBody { .. }), "{err}");
    assert!(matches!(
        w.initialized_items(root),
        Err(Error::InvalidValue { .. })
    ));
    // Setting a body frame's state behind the body's back is refused.
    assert!(w.set_frame_state(c_structure, FrameState::identity()).is_err());
    assert_eq!(snapshot(&w), before);
}

#[test]
fn nan_anywhere_is_rejected_and_nothing_changes() {
    let (mut w, _, a, b) = two_body_world();
    let frame = w.frame_id("b.antenna").unwrap();
    let bad = Vector3::new(0.0, f64::NAN, 0.0);
    let inf = Vector3::new(f64::INFINITY, 0.0, 0.0);
    let before = snapshot(&w);
    for v in [bad, inf] {
        assert!(matches!(
            w.set_position(a, frame, v),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            w.set_velocity(b, frame, v),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            w.set_attitude_rate(a, frame, v),
            Err(Error::NonFinite { .. })
        ));
        let mut s = FrameState::identity();
        s.position = v;
        assert!(matches!(
            w.set_state(a, StateItems::ALL, &s, frame),
            Err(Error::NonFinite { .. })
        ));
    }
    let mut m = Matrix3::identity();
    m[(0, 1)] = f64::NAN;
    assert!(matches!(
        w.set_attitude_matrix(a, frame, &m),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        w.set_attitude_right_quaternion(a, frame, [1.0, 0.0, f64::NAN, 0.0]),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        w.set_attitude_right_quaternion(a, frame, [2.0, 0.0, 0.0, 0.0]),
        Err(Error::NotUnitQuaternion { .. })
    ));
    assert_eq!(snapshot(&w), before);
    assert_eq!(
        w.propagate_state(a).unwrap(),
        StateItems::NONE,
        "no source was recorded by a failed setter"
    );
}

#[test]
fn attaching_after_states_exist_or_twice_is_rejected() {
    let (mut w, root, a, b) = two_body_world();
    let core = MassProperties::aligned(5.0, Vector3::zeros(), Matrix3::identity(), || "c".into()).unwrap();
    let c = w.add_body("c", core, root, BodyOptions::default()).unwrap();
    let before = snapshot(&w);
    let err = w
        .attach_at_initialization(b, c, AttachGeometry::Pose(Pose::identity()))
        .unwrap_err();
    assert!(
        matches!(err, Error::AlreadyAttached { ref child, ref parent, .. } if child == "b" && parent == "a"),
        "{err}"
    );
    assert!(matches!(
        w.attach_at_initialization(a, a, AttachGeometry::Pose(Pose::identity())),
        Err(Error::Cycle { .. })
    ));
    assert!(matches!(
        w.attach_at_initialization(a, b, AttachGeometry::Pose(Pose::identity())),
        Err(Error::Cycle { .. })
    ));
    assert_eq!(snapshot(&w), before);
    let comp = w.body(c).unwrap().composite_body();
    w.set_attitude(c, comp, LeftQuaternion::identity()).unwrap();
    let before = snapshot(&w);
    let err = w
        .attach_at_initialization(c, a, AttachGeometry::Pose(Pose::identity()))
        .unwrap_err();
    assert!(
        matches!(err, Error::InvalidValue { ref rule, .. } if rule.contains("momentum")),
        "{err}"
    );
    assert_eq!(snapshot(&w), before);
}

/// Items set but not yet propagated survive a mass change (they are propagated first).
#[test]
fn mass_change_keeps_pending_items() {
    let (mut w, _, a, _) = two_body_world();
    let comp = w.body(a).unwrap().composite_body();
    let core_body = w.body(a).unwrap().core_body();
    let state = FrameState::new(
        Vector3::zeros(),
        Vector3::zeros(),
        LeftQuaternion::identity(),
        Vector3::zeros(),
        || "s".into(),
    )
    .unwrap();
    w.set_state(a, StateItems::ALL, &state, comp).unwrap();
    w.propagate_full_state(a).unwrap();
    w.set_position(a, core_body, Vector3::new(50.0, 0.0, 0.0))
        .unwrap();
    let heavier = MassProperties::aligned(
        400.0,
        Vector3::new(-2.0, 0.0, 0.0),
        Matrix3::from_diagonal_element(4000.0),
        || "a".into(),
    )
    .unwrap();
    w.set_core_properties(a, heavier).unwrap();
    // a's core CoM moved from (1, 0.5, 0) to (−2, 0, 0) in its structure; the structure kept
    // the place the pending core-body position gave it.
    let structure = w.body(a).unwrap().structure();
    let p = w.frames().get(structure).unwrap().state().position;
    assert!((p - Vector3::new(49.0, -0.5, 0.0)).norm() < 1e-12, "{p:?}");
    let c = w.frames().get(core_body).unwrap().state().position;
    assert!((c - Vector3::new(47.0, -0.5, 0.0)).norm() < 1e-12, "{c:?}");
}

/// Registering a vehicle point after the state exists gives it the propagated state;
/// changing the mass keeps the structure's state and moves the composite frame.
#[test]
fn late_vehicle_point_and_mass_change_keep_the_structure_in_place() {
    let (mut w, _, a, b) = two_body_world();
    let comp = w.body(a).unwrap().composite_body();
    let state = FrameState::new(
        Vector3::new(1.0, 2.0, 3.0),
        Vector3::new(0.1, 0.0, 0.0),
        LeftQuaternion::identity(),
        Vector3::new(0.0, 0.0, 0.2),
        || "s".into(),
    )
    .unwrap();
    w.set_state(a, StateItems::ALL, &state, comp).unwrap();
    w.propagate_full_state(a).unwrap();
    let dock = w.register_vehicle_point(b, "dock").unwrap();
    assert_eq!(w.initialized_items(dock).unwrap(), StateItems::ALL);
    let b_structure = w.body(b).unwrap().structure();
    let d = w.relative_state(dock, b_structure).unwrap();
    assert!(
        d.position.norm() < 1e-14 && d.velocity.norm() < 1e-14,
        "dock is at b's structural origin"
    );
    let structure = w.body(a).unwrap().structure();
    let before = *w.frames().get(structure).unwrap().state();
    let heavier = MassProperties::aligned(
        400.0,
        Vector3::new(-2.0, 0.0, 0.0),
        Matrix3::from_diagonal_element(4000.0),
        || "a".into(),
    )
    .unwrap();
    w.set_core_properties(a, heavier).unwrap();
    let after = *w.frames().get(structure).unwrap().state();
    assert!((after.position - before.position).norm() < 1e-14);
    assert!((after.velocity - before.velocity).norm() < 1e-14);
    let com = *w
        .mass()
        .get(w.body(a).unwrap().mass())
        .unwrap()
        .composite()
        .position();
    let comp_state = w.relative_state(comp, structure).unwrap();
    assert!(
        (comp_state.position - com).norm() < 1e-14,
        "composite frame at the new composite CoM"
    );
}
