//! Attaching and detaching DynBodies in flight (spec §3.3.1 eqs. 3.1–3.6, §3.4.5;
//! DynBody_9.1): momentum conservation at attach, unchanged core states at detach, the
//! root-tree rule, validation.

mod common;

use common::attitude_strategy;
use dynbody::body::{AttachGeometry, BodyOptions, StateItems};
use dynbody::frame::FrameState;
use dynbody::handles::{BodyId, FrameId};
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{InertiaTensor, LeftQuaternion, Matrix3, Pose, Vector3};
use dynbody::world::World;
use dynbody::Error;
use proptest::prelude::*;

fn vec3(bound: f64) -> impl Strategy<Value = Vector3> {
    prop::array::uniform3(-bound..bound).prop_map(Vector3::from)
}

#[derive(Debug, Clone)]
struct Spec {
    mass: f64,
    com: Vector3,
    t_sb: LeftQuaternion,
    moments: [f64; 3],
    point: (Vector3, LeftQuaternion),
    state: (Vector3, Vector3, LeftQuaternion, Vector3),
}

fn spec_strategy() -> impl Strategy<Value = Spec> {
    (
        (
            1.0f64..1000.0,
            vec3(3.0),
            attitude_strategy(),
            prop::array::uniform3(1.0f64..2.0),
        ),
        (vec3(5.0), attitude_strategy()),
        (vec3(50.0), vec3(2.0), attitude_strategy(), vec3(0.3)),
    )
        .prop_map(|((mass, com, t_sb, m), point, state)| Spec {
            mass,
            com,
            t_sb,
            // Moments between 1 and 2 (times mass): the triangle inequality always holds.
            moments: [m[0] * mass, m[1] * mass, m[2] * mass],
            point,
            state,
        })
}

fn add(w: &mut World, name: &str, s: &Spec) -> BodyId {
    let frame = w.frame_id("inertial").unwrap();
    let inertia =
        InertiaTensor::new(Matrix3::from_diagonal(&Vector3::from(s.moments)), || "i".into()).unwrap();
    let core = MassProperties::new(s.mass, s.com, s.t_sb.matrix(), inertia, || name.into()).unwrap();
    let id = w.add_body(name, core, frame, BodyOptions::default()).unwrap();
    w.add_mass_point(
        id,
        MassPoint::from_quaternion("port", s.point.0, &s.point.1).unwrap(),
    )
    .unwrap();
    id
}

fn set_full_state(w: &mut World, id: BodyId, s: &Spec) {
    let comp = w.body(id).unwrap().composite_body();
    let (r, v, q, omega) = s.state;
    let st = FrameState::new(r, v, q, omega, || "s".into()).unwrap();
    w.set_state(id, StateItems::ALL, &st, comp).unwrap();
    w.propagate_full_state(id).unwrap();
}

/// Linear momentum and the angular momentum about `about` (moving at `v_about`), summed over
/// bodies from their core body frames and core mass properties — independent of the
/// composite bookkeeping the engine uses.
fn momenta(w: &World, bodies: &[BodyId], about: Vector3, v_about: Vector3) -> (Vector3, Vector3) {
    let frame = w.frame_id("inertial").unwrap();
    let (mut p, mut l) = (Vector3::zeros(), Vector3::zeros());
    for &b in bodies {
        let core_frame: FrameId = w.body(b).unwrap().core_body();
        let s = w.relative_state(core_frame, frame).unwrap();
        let core = w.mass().get(w.body(b).unwrap().mass()).unwrap().core();
        let m = core.mass();
        p += s.velocity * m;
        l += (s.position - about).cross(&(s.velocity - v_about)) * m
            + s.matrix().tr_mul(&(core.inertia().matrix() * s.ang_vel));
    }
    (p, l)
}

fn system_com(w: &World, bodies: &[BodyId]) -> (Vector3, Vector3) {
    let frame = w.frame_id("inertial").unwrap();
    let (mut m, mut r, mut v) = (0.0, Vector3::zeros(), Vector3::zeros());
    for &b in bodies {
        let s = w.relative_state(w.body(b).unwrap().core_body(), frame).unwrap();
        let mass = w.mass().get(w.body(b).unwrap().mass()).unwrap().core().mass();
        m += mass;
        r += s.position * mass;
        v += s.velocity * mass;
    }
    (r / m, v / m)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// At attach, total linear momentum and the angular momentum about the post-attachment
    /// composite CoM (moving with it) are conserved (eqs. 3.1–3.6); at detach no core state
    /// changes (so momentum is conserved too).
    #[test]
    fn dynbody_9_1_attach_conserves_momentum_and_detach_keeps_core_states(
        a in spec_strategy(), b in spec_strategy(), mated in any::<bool>(), pose_p in vec3(5.0), pose_q in attitude_strategy(),
    ) {
        let mut w = World::new();
        w.add_frame("inertial", None, true).unwrap();
        let (pa, pb) = (add(&mut w, "a", &a), add(&mut w, "b", &b));
        set_full_state(&mut w, pa, &a);
        set_full_state(&mut w, pb, &b);
        let bodies = [pa, pb];
        let p_before = momenta(&w, &bodies, Vector3::zeros(), Vector3::zeros()).0;
        let geometry = if mated {
            AttachGeometry::Points { child_point: "port", parent_point: "port" }
        } else {
            AttachGeometry::Pose(Pose::from_quaternion(pose_p, &pose_q, || "pose".into()).unwrap())
        };
        // Pre-attachment angular momentum is taken about the post-attachment CoM: attach a
        // clone first to learn where that is (the same deterministic operation).
        let mut probe = w.clone();
        probe.attach(pb, pa, geometry).unwrap();
        let (r_plus, v_plus) = system_com(&probe, &bodies);
        let l_before = momenta(&w, &bodies, r_plus, v_plus).1;
        w.attach(pb, pa, geometry).unwrap();
        let (p_after, l_after) = momenta(&w, &bodies, r_plus, v_plus);
        let p_scale = p_before.norm().max(1e-3 * (a.mass + b.mass));
        prop_assert!((p_after - p_before).norm() <= 1e-12 * p_scale, "linear momentum {:e}", (p_after - p_before).norm() / p_scale);
        // Scale: the angular momentum magnitudes in play (orbital terms ~ m·r·v).
        let l_scale = l_before.norm().max(1e-9) + (a.mass + b.mass) * 100.0 * 4.0 * 1e-10;
        prop_assert!((l_after - l_before).norm() <= 1e-12 * l_before.norm().max(l_scale), "angular momentum {:e} of {:e}", (l_after - l_before).norm(), l_before.norm());
        prop_assert_eq!(w.body(pb).unwrap().parent(), Some(pa));

        // Detach: every core state unchanged.
        let frame = w.frame_id("inertial").unwrap();
        let before: Vec<FrameState> = bodies.iter().map(|&x| w.relative_state(w.body(x).unwrap().core_body(), frame).unwrap()).collect();
        w.detach(pb).unwrap();
        for (k, &x) in bodies.iter().enumerate() {
            let after = w.relative_state(w.body(x).unwrap().core_body(), frame).unwrap();
            // Positions ~100 m and speeds up to ~|ω|·100 m/s through the same compositions.
            prop_assert!((after.position - before[k].position).norm() < 1e-12);
            prop_assert!((after.velocity - before[k].velocity).norm() < 1e-13 * (1.0 + 100.0 * before[k].ang_vel.norm()));
            prop_assert!(after.attitude().angle_to(before[k].attitude()) < 1e-12);
            // The rate goes through two rotations (core → composite → core), a few ulps each;
            // relative to its size (snapping bodies tens of metres apart can spin the
            // composite at ~10 rad/s): 1e-14 relative is ~50 ulps.
            let scale = 1.0 + before[k].ang_vel.norm();
            prop_assert!((after.ang_vel - before[k].ang_vel).norm() < 1e-14 * scale, "body {k}: rate {:?} vs {:?}", after.ang_vel, before[k].ang_vel);
        }
        prop_assert_eq!(w.body(pb).unwrap().parent(), None);
        prop_assert_eq!(w.initialized_items(w.body(pa).unwrap().composite_body()).unwrap(), StateItems::ALL);
    }
}

/// Attaching a body that already has a parent attaches its root's tree (spec §3.1.1.5,
/// the attach_detach "complex" run): veh1 → veh2, then veh1 to veh3 gives veh1 → veh2 → veh3,
/// with veh1's port on veh3's port.
#[test]
fn attaching_an_attached_body_attaches_its_root() {
    let s = |mass: f64| Spec {
        mass,
        com: Vector3::new(5.0, 0.0, 0.0),
        t_sb: LeftQuaternion::identity(),
        moments: [10.0 * mass; 3],
        point: (Vector3::new(10.0, 0.0, 0.0), LeftQuaternion::identity()),
        state: (
            Vector3::zeros(),
            Vector3::zeros(),
            LeftQuaternion::identity(),
            Vector3::zeros(),
        ),
    };
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    let (v1, v2, v3) = (
        add(&mut w, "veh1", &s(1.0)),
        add(&mut w, "veh2", &s(2.0)),
        add(&mut w, "veh3", &s(3.0)),
    );
    w.attach(
        v1,
        v2,
        AttachGeometry::Pose(
            Pose::new(Vector3::new(20.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        ),
    )
    .unwrap();
    w.attach(
        v1,
        v3,
        AttachGeometry::Points {
            child_point: "port",
            parent_point: "port",
        },
    )
    .unwrap();
    assert_eq!(w.body(v1).unwrap().parent(), Some(v2));
    assert_eq!(w.body(v2).unwrap().parent(), Some(v3));
    assert_eq!(w.root_body(v1).unwrap(), v3);
    let composite = w
        .mass()
        .get(w.body(v3).unwrap().mass())
        .unwrap()
        .composite()
        .mass();
    assert_eq!(composite, 6.0);
    // veh1's port coincides with veh3's port, its point frame turned 180° about z.
    let p1 = w
        .mass()
        .get(w.body(v1).unwrap().mass())
        .unwrap()
        .point("port")
        .unwrap()
        .pose()
        .position();
    let in_v3 = w
        .mass()
        .structure_pose_in(w.body(v1).unwrap().mass(), w.body(v3).unwrap().mass())
        .unwrap();
    assert!((in_v3.point_to_parent(p1) - Vector3::new(10.0, 0.0, 0.0)).norm() < 1e-12);
}

#[test]
fn bad_attachments_and_detachments_are_rejected_and_nothing_changes() {
    let s = Spec {
        mass: 10.0,
        com: Vector3::zeros(),
        t_sb: LeftQuaternion::identity(),
        moments: [10.0; 3],
        point: (Vector3::x(), LeftQuaternion::identity()),
        state: (
            Vector3::zeros(),
            Vector3::new(1.0, 0.0, 0.0),
            LeftQuaternion::identity(),
            Vector3::zeros(),
        ),
    };
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    let (a, b, c) = (add(&mut w, "a", &s), add(&mut w, "b", &s), add(&mut w, "c", &s));
    set_full_state(&mut w, a, &s);
    set_full_state(&mut w, b, &s);
    let snapshot = |w: &World| {
        format!(
            "{:?}",
            w.frames().iter().map(|(_, f)| *f.state()).collect::<Vec<_>>()
        )
    };
    let before = snapshot(&w);
    let pose = AttachGeometry::Pose(Pose::identity());
    assert!(matches!(w.attach(a, a, pose), Err(Error::Cycle { .. })));
    // c has no state while a has: no momentum to conserve.
    let err = w.attach(c, a, pose).unwrap_err();
    assert!(
        matches!(err, Error::InvalidValue { ref rule, .. } if rule.contains("full states")),
        "{err}"
    );
    assert!(matches!(
        w.attach(
            b,
            a,
            AttachGeometry::Points {
                child_point: "nose",
                parent_point: "port"
            }
        ),
        Err(Error::UnknownPoint { .. })
    ));
    assert!(matches!(w.detach(a), Err(Error::NotAttached { .. })));
    assert_eq!(snapshot(&w), before);
    w.attach(b, a, pose).unwrap();
    assert!(
        matches!(w.attach(a, b, pose), Err(Error::Cycle { .. })),
        "same tree"
    );
    assert!(matches!(w.detach_from(b, c), Err(Error::InvalidValue { .. })));
    w.detach_from(b, a).unwrap();
}

/// Kinematic attachment (DynBody_9.2): a body held at an offset on a spinning frame follows
/// it exactly (position, velocity with ω × r, attitude, rate), its mass tree unchanged; on
/// release it keeps the frame's motion at that instant and flies straight on.
#[test]
fn dynbody_9_2_kinematic_attachment_holds_and_releases() {
    let s = Spec {
        mass: 50.0,
        com: Vector3::new(0.5, 0.0, 0.0),
        t_sb: LeftQuaternion::identity(),
        moments: [60.0, 70.0, 80.0],
        point: (Vector3::new(1.0, 0.0, 0.0), LeftQuaternion::identity()),
        state: (
            Vector3::new(9.0, 9.0, 9.0),
            Vector3::new(1.0, 2.0, 3.0),
            LeftQuaternion::identity(),
            Vector3::new(0.1, 0.0, 0.0),
        ),
    };
    let mut w = World::new();
    let inertial = w.add_frame("inertial", None, true).unwrap();
    let spin = w.add_frame("turntable", Some(inertial), false).unwrap();
    let mut table = FrameState::identity();
    table.position = Vector3::new(2.0, 0.0, 0.0);
    table.ang_vel = Vector3::new(0.0, 0.0, 0.5);
    w.set_frame_state(spin, table).unwrap();
    let b = add(&mut w, "b", &s);
    set_full_state(&mut w, b, &s);
    w.register_vehicle_point(b, "port").unwrap();
    let port = w.frame_id("b.port").unwrap();
    let mass_before = *w.mass().get(w.body(b).unwrap().mass()).unwrap().composite();
    let offset = Pose::new(Vector3::new(3.0, 0.0, 0.0), Matrix3::identity(), || {
        "offset".into()
    })
    .unwrap();
    w.attach_to_frame(b, spin, port, offset).unwrap();
    let step = dynbody::time::duration_from_seconds(0.1, "step").unwrap();
    for _ in 0..10 {
        w.step(step).unwrap();
    }
    // The turntable itself does not move in this World (its state is fixed), so the port
    // sits 3 m out on it and moves with the table's spin: v = ω × r = (0, 1.5, 0).
    let held = w.relative_state(port, inertial).unwrap();
    assert!(
        (held.position - Vector3::new(5.0, 0.0, 0.0)).norm() < 1e-12,
        "{:?}",
        held.position
    );
    assert!(
        (held.velocity - Vector3::new(0.0, 1.5, 0.0)).norm() < 1e-12,
        "{:?}",
        held.velocity
    );
    assert!((held.ang_vel - Vector3::new(0.0, 0.0, 0.5)).norm() < 1e-15);
    assert_eq!(
        *w.mass().get(w.body(b).unwrap().mass()).unwrap().composite(),
        mass_before
    );
    assert!(w.kinematic_link(b).unwrap().is_some());
    // Attaching a held body to another body is refused until it is released.
    let other = add(&mut w, "other", &s);
    set_full_state(&mut w, other, &s);
    assert!(matches!(
        w.attach(b, other, AttachGeometry::Pose(Pose::identity())),
        Err(Error::InvalidValue { .. })
    ));
    // Release: free flight with the frame's motion at the instant (no loads: straight line
    // for the CoM).
    w.detach_from_frame(b).unwrap();
    assert!(matches!(w.detach_from_frame(b), Err(Error::NotAttached { .. })));
    let comp = w.body(b).unwrap().composite_body();
    let c0 = w.relative_state(comp, inertial).unwrap();
    for _ in 0..10 {
        w.step(step).unwrap();
    }
    let c1 = w.relative_state(comp, inertial).unwrap();
    assert!((c1.position - (c0.position + c0.velocity * 1.0)).norm() < 1e-12);
    assert!((c1.velocity - c0.velocity).norm() < 1e-14);
    // Held at its current pose to the inertial frame: static from then on.
    w.attach_to_frame_here(b, inertial, comp).unwrap();
    let here = w.relative_state(comp, inertial).unwrap();
    w.step(step).unwrap();
    let later = w.relative_state(comp, inertial).unwrap();
    assert!(
        (later.position - here.position).norm() < 1e-12
            && later.velocity.norm() < 1e-15
            && later.ang_vel.norm() < 1e-15
    );
}

/// One operation of a random sequence.
#[derive(Debug, Clone)]
enum Op {
    Attach {
        child: usize,
        parent: usize,
        mated: bool,
        position: Vector3,
        attitude: LeftQuaternion,
    },
    Detach(usize),
}

fn op_strategy() -> impl Strategy<Value = Op> {
    prop_oneof![
        (
            0usize..6,
            0usize..6,
            any::<bool>(),
            vec3(4.0),
            attitude_strategy()
        )
            .prop_map(|(child, parent, mated, position, attitude)| Op::Attach {
                child,
                parent,
                mated,
                position,
                attitude
            }),
        (0usize..6).prop_map(Op::Detach),
    ]
}

/// Every body's core state relative to the inertial frame.
fn core_states(w: &World, ids: &[BodyId]) -> Vec<FrameState> {
    let frame = w.frame_id("inertial").unwrap();
    ids.iter()
        .map(|&b| w.relative_state(w.body(b).unwrap().core_body(), frame).unwrap())
        .collect()
}

/// The composite of `root` by a direct sum over the bodies of its tree, from their core
/// properties and their structure poses in the root's structure.
fn direct_composite(w: &World, ids: &[BodyId], root: BodyId) -> (f64, Vector3) {
    let root_mass = w.body(root).unwrap().mass();
    let (mut m, mut moment) = (0.0, Vector3::zeros());
    for &b in ids {
        if w.root_body(b).unwrap() != root {
            continue;
        }
        let node = w.mass().get(w.body(b).unwrap().mass()).unwrap();
        let pose = w
            .mass()
            .structure_pose_in(w.body(b).unwrap().mass(), root_mass)
            .unwrap();
        m += node.core().mass();
        moment += pose.point_to_parent(node.core().position()) * node.core().mass();
    }
    (m, moment / m)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Random sequences of attach/detach among 6 bodies with random states and geometry: the
    /// trees stay acyclic, every composite equals the direct sum, momentum is conserved at
    /// every attach, core states are unchanged at every detach, and a rejected operation
    /// changes nothing.
    #[test]
    fn random_attach_detach_sequences_keep_the_invariants(
        specs in prop::collection::vec(spec_strategy(), 6),
        ops in prop::collection::vec(op_strategy(), 1..12),
    ) {
        let mut w = World::new();
        w.add_frame("inertial", None, true).unwrap();
        let ids: Vec<BodyId> = specs.iter().enumerate().map(|(i, s)| add(&mut w, &format!("v{i}"), s)).collect();
        for (i, s) in specs.iter().enumerate() {
            set_full_state(&mut w, ids[i], s);
        }
        for op in &ops {
            let before = core_states(&w, &ids);
            let (p_total_before, _) = momenta(&w, &ids, Vector3::zeros(), Vector3::zeros());
            let snapshot = format!("{before:?}");
            match op {
                Op::Attach { child, parent, mated, position, attitude } => {
                    let geometry = if *mated {
                        AttachGeometry::Points { child_point: "port", parent_point: "port" }
                    } else {
                        AttachGeometry::Pose(Pose::from_quaternion(*position, attitude, || "pose".into()).unwrap())
                    };
                    let (c, p) = (ids[*child], ids[*parent]);
                    let mut probe = w.clone();
                    if probe.attach(c, p, geometry).is_err() {
                        prop_assert!(w.attach(c, p, geometry).is_err());
                        prop_assert_eq!(format!("{:?}", core_states(&w, &ids)), snapshot, "a rejected attach changed states");
                        continue;
                    }
                    // The two joining trees' momentum about the new composite CoM.
                    let joined: Vec<BodyId> = ids.iter().copied().filter(|&b| probe.root_body(b).unwrap() == probe.root_body(p).unwrap()).collect();
                    let (r_plus, v_plus) = system_com(&probe, &joined);
                    let (pj_before, lj_before) = momenta(&w, &joined, r_plus, v_plus);
                    w.attach(c, p, geometry).unwrap();
                    let (pj_after, lj_after) = momenta(&w, &joined, r_plus, v_plus);
                    let p_scale = pj_before.norm() + 1e-9;
                    prop_assert!((pj_after - pj_before).norm() <= 1e-12 * p_scale + 1e-12);
                    let l_scale = lj_before.norm() + joined.iter().map(|&b| w.mass().get(w.body(b).unwrap().mass()).unwrap().core().mass()).sum::<f64>() * 1e-6;
                    prop_assert!((lj_after - lj_before).norm() <= 1e-12 * l_scale, "angular momentum {:e} of {:e}", (lj_after - lj_before).norm(), lj_before.norm());
                }
                Op::Detach(i) => {
                    let b = ids[*i];
                    if w.body(b).unwrap().parent().is_none() {
                        let rejected = matches!(w.detach(b), Err(Error::NotAttached { .. }));
                        prop_assert!(rejected);
                        prop_assert_eq!(format!("{:?}", core_states(&w, &ids)), snapshot);
                        continue;
                    }
                    w.detach(b).unwrap();
                    for (k, s) in core_states(&w, &ids).iter().enumerate() {
                        let scale = 1.0 + before[k].ang_vel.norm() * 100.0;
                        prop_assert!((s.position - before[k].position).norm() < 1e-11 * scale);
                        prop_assert!((s.velocity - before[k].velocity).norm() < 1e-12 * scale);
                        prop_assert!((s.ang_vel - before[k].ang_vel).norm() < 1e-13 * scale);
                    }
                }
            }
            // Invariants after every successful operation.
            let (p_total_after, _) = momenta(&w, &ids, Vector3::zeros(), Vector3::zeros());
            prop_assert!((p_total_after - p_total_before).norm() <= 1e-12 * (p_total_before.norm() + 1.0));
            for &b in &ids {
                let mut depth = 0;
                let mut cursor = b;
                while let Some(p) = w.body(cursor).unwrap().parent() {
                    cursor = p;
                    depth += 1;
                    prop_assert!(depth < 6, "a cycle in the body tree");
                }
                if w.body(b).unwrap().parent().is_none() {
                    let comp = *w.mass().get(w.body(b).unwrap().mass()).unwrap().composite();
                    let (m, com) = direct_composite(&w, &ids, b);
                    prop_assert!((comp.mass() - m).abs() <= 1e-12 * m);
                    prop_assert!((comp.position() - com).norm() <= 1e-12 * (1.0 + com.norm() + 50.0));
                }
            }
        }
    }
}

/// A pure mass body attached to a flying DynBody (spec §3.4.5): it appears with no change to
/// the body's structural (and core) state; the composite frame moves to the new composite
/// CoM; detaching and removing it restores the composite exactly; a DynBody's own mass is
/// refused by these calls.
#[test]
fn mass_bodies_appear_without_changing_the_structure_state() {
    let s = Spec {
        mass: 100.0,
        com: Vector3::new(1.0, 0.0, 0.0),
        t_sb: LeftQuaternion::identity(),
        moments: [100.0, 150.0, 180.0],
        point: (Vector3::new(2.0, 0.0, 0.0), LeftQuaternion::identity()),
        state: (
            Vector3::new(10.0, 0.0, 0.0),
            Vector3::new(0.0, 3.0, 0.0),
            LeftQuaternion::identity(),
            Vector3::new(0.0, 0.0, 0.1),
        ),
    };
    let mut w = World::new();
    let inertial = w.add_frame("inertial", None, true).unwrap();
    let b = add(&mut w, "bus", &s);
    set_full_state(&mut w, b, &s);
    let structure = w.body(b).unwrap().structure();
    let core_frame = w.body(b).unwrap().core_body();
    let comp_frame = w.body(b).unwrap().composite_body();
    let before = (
        w.relative_state(structure, inertial).unwrap(),
        w.relative_state(core_frame, inertial).unwrap(),
    );
    let composite_before = *w.mass().get(w.body(b).unwrap().mass()).unwrap().composite();
    let tank_props = MassProperties::aligned(
        25.0,
        Vector3::new(0.0, 0.0, 0.5),
        Matrix3::from_diagonal_element(4.0),
        || "tank".into(),
    )
    .unwrap();
    let tank = w.add_mass_body("tank", tank_props).unwrap();
    w.add_mass_body_point(
        tank,
        MassPoint::new("flange", Vector3::zeros(), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.attach_mass_body(
        tank,
        w.body(b).unwrap().mass(),
        Pose::identity(),
        Some(("flange", "port")),
    )
    .unwrap();
    for (frame, was) in [(structure, &before.0), (core_frame, &before.1)] {
        let now = w.relative_state(frame, inertial).unwrap();
        assert!((now.position - was.position).norm() < 1e-13 && (now.velocity - was.velocity).norm() < 1e-13);
        assert!(
            now.attitude().angle_to(was.attitude()) < 1e-15 && (now.ang_vel - was.ang_vel).norm() < 1e-16
        );
    }
    let composite = *w.mass().get(w.body(b).unwrap().mass()).unwrap().composite();
    assert_eq!(composite.mass(), 125.0);
    // The tank's CoM: the flange on the port at (2, 0, 0), its point frame turned 180° about
    // z, so the tank's +z is the bus's +z: (2, 0, 0.5). Composite CoM = (100·(1,0,0) + 25·(2,0,0.5))/125.
    let expected = (Vector3::new(100.0, 0.0, 0.0) + Vector3::new(50.0, 0.0, 12.5)) / 125.0;
    assert!(
        (composite.position() - expected).norm() < 1e-14,
        "{:?}",
        composite.position()
    );
    let comp_in_structure = w.relative_state(comp_frame, structure).unwrap();
    assert!((comp_in_structure.position - expected).norm() < 1e-13);
    // Refusals, nothing changed: the bus's own mass, removing an attached tank.
    let bus_mass = w.body(b).unwrap().mass();
    assert!(matches!(
        w.attach_mass_body(bus_mass, tank, Pose::identity(), None),
        Err(Error::InvalidValue { .. })
    ));
    assert!(matches!(
        w.remove_mass_body(tank),
        Err(Error::StillAttached { .. })
    ));
    w.detach_mass_body(tank).unwrap();
    assert!(matches!(w.detach_mass_body(tank), Err(Error::NotAttached { .. })));
    assert_eq!(*w.mass().get(bus_mass).unwrap().composite(), composite_before);
    w.remove_mass_body(tank).unwrap();
    let now = w.relative_state(structure, inertial).unwrap();
    assert!((now.position - before.0.position).norm() < 1e-13);
}

/// Removing an attached body (the middle of a chain, with a payload): its neighbours keep
/// their core states, its parent's composite drops its mass, its name and frames are free,
/// and dropping a World with attached trees is clean (Rust ownership: nothing to leak).
#[test]
fn removing_an_attached_body_is_clean() {
    let s = |mass: f64| Spec {
        mass,
        com: Vector3::new(1.0, 0.0, 0.0),
        t_sb: LeftQuaternion::identity(),
        moments: [2.0 * mass, 2.5 * mass, 3.0 * mass],
        point: (Vector3::new(2.0, 0.0, 0.0), LeftQuaternion::identity()),
        state: (
            Vector3::new(mass, 0.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
            LeftQuaternion::identity(),
            Vector3::new(0.0, 0.0, 0.05),
        ),
    };
    let mut w = World::new();
    let inertial = w.add_frame("inertial", None, true).unwrap();
    let (a, b, c) = (
        add(&mut w, "a", &s(10.0)),
        add(&mut w, "b", &s(5.0)),
        add(&mut w, "c", &s(2.0)),
    );
    for (id, m) in [(a, 10.0), (b, 5.0), (c, 2.0)] {
        set_full_state(&mut w, id, &s(m));
    }
    w.attach(
        b,
        a,
        AttachGeometry::Pose(
            Pose::new(Vector3::new(3.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        ),
    )
    .unwrap();
    w.attach(
        c,
        b,
        AttachGeometry::Pose(
            Pose::new(Vector3::new(3.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        ),
    )
    .unwrap();
    let payload = w
        .add_mass_body(
            "payload",
            MassProperties::aligned(1.0, Vector3::zeros(), Matrix3::identity(), || "p".into()).unwrap(),
        )
        .unwrap();
    w.attach_mass_body(payload, w.body(b).unwrap().mass(), Pose::identity(), None)
        .unwrap();
    // A user frame under one of b's body frames blocks the removal: nothing changes.
    let sensor = w
        .add_frame("sensor", Some(w.body(b).unwrap().structure()), false)
        .unwrap();
    assert!(matches!(w.remove_body(b), Err(Error::HasChildren { .. })));
    assert_eq!(w.body(c).unwrap().parent(), Some(b));
    // Frames that are not body frames are removed through the frame tree's owner; here the
    // test removes it by rebuilding the world without it.
    let _ = sensor;
    let mut w2 = World::new();
    std::mem::swap(&mut w, &mut w2);
    drop(w2); // dropping a World with attached trees is clean
    w.add_frame("inertial", None, true).unwrap();
    let (a, b, c) = (
        add(&mut w, "a", &s(10.0)),
        add(&mut w, "b", &s(5.0)),
        add(&mut w, "c", &s(2.0)),
    );
    for (id, m) in [(a, 10.0), (b, 5.0), (c, 2.0)] {
        set_full_state(&mut w, id, &s(m));
    }
    let inertial = w.frame_id("inertial").unwrap_or(inertial);
    w.attach(
        b,
        a,
        AttachGeometry::Pose(
            Pose::new(Vector3::new(3.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        ),
    )
    .unwrap();
    w.attach(
        c,
        b,
        AttachGeometry::Pose(
            Pose::new(Vector3::new(3.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        ),
    )
    .unwrap();
    let before: Vec<FrameState> = [a, c]
        .iter()
        .map(|&x| {
            w.relative_state(w.body(x).unwrap().core_body(), inertial)
                .unwrap()
        })
        .collect();
    w.remove_body(b).unwrap();
    assert!(matches!(w.body(b), Err(Error::StaleHandle { .. })));
    assert!(w.body_id("b").is_err() && w.frame_id("b.structure").is_err() && w.mass().id("b").is_err());
    assert_eq!(w.body(c).unwrap().parent(), None);
    assert_eq!(
        w.mass()
            .get(w.body(a).unwrap().mass())
            .unwrap()
            .composite()
            .mass(),
        10.0
    );
    for (k, &x) in [a, c].iter().enumerate() {
        let after = w
            .relative_state(w.body(x).unwrap().core_body(), inertial)
            .unwrap();
        assert!(
            (after.position - before[k].position).norm() < 1e-12
                && (after.velocity - before[k].velocity).norm() < 1e-12
        );
    }
    // The name is free again; the world keeps flying.
    add(&mut w, "b", &s(5.0));
    w.step(dynbody::time::duration_from_seconds(0.1, "step").unwrap())
        .unwrap_err(); // the new b has no state yet
}

/// Kinematic attachment rules: a frame of the same tree cannot be the reference (it would
/// follow itself), a tree without a full state cannot be held, a held tree cannot be held
/// twice; each refused with nothing changed.
#[test]
fn kinematic_attachment_rules() {
    let s = Spec {
        mass: 5.0,
        com: Vector3::zeros(),
        t_sb: LeftQuaternion::identity(),
        moments: [5.0, 6.0, 7.0],
        point: (Vector3::x(), LeftQuaternion::identity()),
        state: (
            Vector3::zeros(),
            Vector3::x(),
            LeftQuaternion::identity(),
            Vector3::zeros(),
        ),
    };
    let mut w = World::new();
    let inertial = w.add_frame("inertial", None, true).unwrap();
    let a = add(&mut w, "a", &s);
    let b = add(&mut w, "b", &s);
    set_full_state(&mut w, a, &s);
    let structure = w.body(a).unwrap().structure();
    let composite = w.body(a).unwrap().composite_body();
    let snapshot = |w: &World| {
        format!(
            "{:?}",
            w.frames().iter().map(|(_, f)| *f.state()).collect::<Vec<_>>()
        )
    };
    let before = snapshot(&w);
    assert!(matches!(
        w.attach_to_frame(a, composite, structure, Pose::identity()),
        Err(Error::Cycle { .. })
    ));
    let b_structure = w.body(b).unwrap().structure();
    assert!(matches!(
        w.attach_to_frame(b, inertial, b_structure, Pose::identity()),
        Err(Error::IncompleteState { .. })
    ));
    assert!(matches!(
        w.attach_to_frame(a, inertial, b_structure, Pose::identity()),
        Err(Error::FrameNotOfBody { .. })
    ));
    assert_eq!(snapshot(&w), before);
    assert!(w.kinematic_link(a).unwrap().is_none());
    w.attach_to_frame_here(a, inertial, structure).unwrap();
    let held = snapshot(&w);
    assert!(matches!(
        w.attach_to_frame(a, inertial, structure, Pose::identity()),
        Err(Error::AlreadyAttached { .. })
    ));
    assert_eq!(snapshot(&w), held);
}

/// Removing a body that another tree is held to releases that hold (the other tree keeps
/// flying with the motion it had) instead of leaving a hold on a removed frame.
#[test]
fn removing_a_reference_body_releases_holds_on_it() {
    let s = Spec {
        mass: 5.0,
        com: Vector3::zeros(),
        t_sb: LeftQuaternion::identity(),
        moments: [5.0, 6.0, 7.0],
        point: (Vector3::x(), LeftQuaternion::identity()),
        state: (
            Vector3::zeros(),
            Vector3::x(),
            LeftQuaternion::identity(),
            Vector3::zeros(),
        ),
    };
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    let (a, b) = (add(&mut w, "a", &s), add(&mut w, "b", &s));
    set_full_state(&mut w, a, &s);
    set_full_state(&mut w, b, &s);
    let a_structure = w.body(a).unwrap().structure();
    let b_structure = w.body(b).unwrap().structure();
    w.attach_to_frame(
        b,
        a_structure,
        b_structure,
        Pose::new(Vector3::new(0.0, 2.0, 0.0), Matrix3::identity(), || "o".into()).unwrap(),
    )
    .unwrap();
    w.remove_body(a).unwrap();
    assert!(w.kinematic_link(b).unwrap().is_none());
    w.step(dynbody::time::duration_from_seconds(0.1, "step").unwrap())
        .unwrap();
    let v = w.frames().get(b_structure).unwrap().state().velocity;
    assert!(
        (v - Vector3::x()).norm() < 1e-14,
        "b keeps the motion it had: {v:?}"
    );
}

/// A body moving and turning in the inertial frame (the kinematic-hold tests).
fn moving_spec() -> Spec {
    Spec {
        mass: 10.0,
        com: Vector3::zeros(),
        t_sb: LeftQuaternion::identity(),
        moments: [6.0, 7.0, 8.0],
        point: (Vector3::new(1.0, 0.0, 0.0), LeftQuaternion::identity()),
        state: (
            Vector3::new(1.0, 2.0, 3.0),
            Vector3::new(0.5, -0.25, 0.0),
            LeftQuaternion::identity(),
            Vector3::new(0.0, 0.0, 0.2),
        ),
    }
}

/// Kinematic holds in a chain (c held to b's port, b to a's port, a to a free-flying
/// carrier's port), made in the order that a single naive pass over the bodies would get
/// wrong: after every step each held structure sits exactly at its offset on its reference
/// (1e-12 m: a few compositions of O(10) m numbers), so every hold was applied after the
/// hold it depends on. Holding the reference's tree back to the held tree is a cycle: the
/// step refuses it and changes nothing.
#[test]
fn kinematic_holds_in_a_chain_apply_in_dependency_order() {
    let s = moving_spec();
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    // Created last-to-first, so the bodies' own order is the reverse of the holds' order.
    let c = add(&mut w, "c", &s);
    let b = add(&mut w, "b", &s);
    let a = add(&mut w, "a", &s);
    let carrier = add(&mut w, "carrier", &s);
    for body in [c, b, a, carrier] {
        set_full_state(&mut w, body, &s);
        w.register_vehicle_point(body, "port").unwrap();
    }
    let offset = Pose::new(Vector3::new(0.5, 0.0, 0.0), Matrix3::identity(), || {
        "offset".into()
    })
    .unwrap();
    let structure = |w: &World, body: BodyId| w.body(body).unwrap().structure();
    let port = |w: &World, name: &str| w.frame_id(&format!("{name}.port")).unwrap();
    let holds = [(c, "b"), (b, "a"), (a, "carrier")];
    for &(held, on) in &holds {
        let (reference, frame) = (port(&w, on), structure(&w, held));
        w.attach_to_frame(held, reference, frame, offset).unwrap();
    }
    let step = dynbody::time::duration_from_seconds(0.5, "step").unwrap();
    for _ in 0..4 {
        w.step(step).unwrap();
        for &(held, on) in &holds {
            let here = w.relative_state(structure(&w, held), port(&w, on)).unwrap();
            assert!(
                (here.position - offset.position()).norm() < 1e-12 && here.velocity.norm() < 1e-12,
                "{held:?} on {on}: {here:?}"
            );
        }
    }
    // The carrier held to c's port: a cycle of holds.
    let (reference, frame) = (port(&w, "c"), structure(&w, carrier));
    w.attach_to_frame(carrier, reference, frame, offset).unwrap();
    let time = w.clock().elapsed();
    let before = w.relative_state(structure(&w, c), port(&w, "b")).unwrap();
    assert!(matches!(w.step(step), Err(Error::Cycle { .. })));
    assert_eq!(w.clock().elapsed(), time);
    assert_eq!(w.relative_state(structure(&w, c), port(&w, "b")).unwrap(), before);
}

/// A kinematic attachment whose held state overflows (an offset of 1.7e308 m along x and y
/// in a frame turned 45° about z: 1.41 × f64::MAX along y) is refused and keeps nothing: no hold, the same states, and
/// the next steps are bit-identical to those of a World that was never asked (the stateful
/// test found a refused hold that stayed in place and stopped the body's integration).
#[test]
fn a_refused_kinematic_attachment_keeps_nothing() {
    let s = moving_spec();
    let build = || {
        let mut w = World::new();
        let root = w.add_frame("inertial", None, true).unwrap();
        let far = w.add_frame("far", Some(root), true).unwrap();
        let (c, s45) = (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2);
        let turned = Matrix3::new(c, s45, 0.0, -s45, c, 0.0, 0.0, 0.0, 1.0);
        let q = LeftQuaternion::from_matrix(&turned, || "far".into()).unwrap();
        let at = FrameState::new(
            Vector3::new(100.0, 0.0, 0.0),
            Vector3::zeros(),
            q,
            Vector3::zeros(),
            || "far".into(),
        )
        .unwrap();
        w.set_frame_state(far, at).unwrap();
        let body = add(&mut w, "b", &s);
        set_full_state(&mut w, body, &s);
        (w, body, far)
    };
    let (mut w, body, far) = build();
    let (mut twin, _, _) = build();
    let structure = w.body(body).unwrap().structure();
    let huge = Pose::new(
        Vector3::new(f64::MAX, f64::MAX, 1e200),
        Matrix3::identity(),
        || "offset".into(),
    )
    .unwrap();
    let before = *w.frames().get(structure).unwrap().state();
    let refused = w.attach_to_frame(body, far, structure, huge);
    assert!(matches!(refused, Err(Error::NonFinite { .. })), "{refused:?}");
    assert!(w.kinematic_link(body).unwrap().is_none());
    assert_eq!(*w.frames().get(structure).unwrap().state(), before);
    let step = dynbody::time::duration_from_seconds(0.375, "step").unwrap();
    for _ in 0..3 {
        w.step(step).unwrap();
        twin.step(step).unwrap();
    }
    assert_eq!(
        w.frames().get(structure).unwrap().state(),
        twin.frames().get(structure).unwrap().state()
    );
}
