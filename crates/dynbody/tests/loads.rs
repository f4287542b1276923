//! Load collection: per category and per transmission rule against
//! hand-computed sums for a two- and a three-body tree; wrench sums against the explicit
//! r × F computation (spec eqs. 3.7–3.12).

use dynbody::body::{AttachGeometry, BodyOptions};
use dynbody::handles::BodyId;
use dynbody::loads::{Load, LoadCategory};
use dynbody::mass::MassProperties;
use dynbody::math::{EulerSequence, Matrix3, Pose, Vector3};
use dynbody::world::World;
use dynbody::Error;

fn body(w: &mut World, name: &str, mass: f64, com: Vector3) -> BodyId {
    let root = w.frame_id("inertial").unwrap();
    let core =
        MassProperties::aligned(mass, com, Matrix3::from_diagonal_element(mass), || name.into()).unwrap();
    w.add_body(name, core, root, BodyOptions::default()).unwrap()
}

fn world() -> World {
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    w
}

fn v(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3::new(x, y, z)
}

/// Parent P (2 kg, CoM at origin) and child C (1 kg, CoM at its origin) placed at (3, 0, 0)
/// and turned 90° about z (C's x axis is P's y axis). Composite CoM of P: (1, 0, 0).
/// - C effector force (1, 0, 0)_C = (0, 1, 0)_P at C's CoM (3, 0, 0)_P: arm from P's
///   composite CoM (1, 0, 0) is (2, 0, 0); torque (2,0,0) × (0,1,0) = (0, 0, 2).
/// - C environmental torque (0, 0, 5)_C = (0, 0, 5)_P (z axes aligned).
/// - C non-transmitted force (0, 0, 7)_C: not transmitted.
/// - P non-transmitted force (0, 0, −1) through its composite CoM: no torque.
#[test]
fn two_body_tree_hand_computed() {
    let mut w = world();
    let p = body(&mut w, "P", 2.0, v(0.0, 0.0, 0.0));
    let c = body(&mut w, "C", 1.0, v(0.0, 0.0, 0.0));
    let turn = EulerSequence::YawPitchRoll.to_matrix([std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
    w.attach_at_initialization(
        c,
        p,
        AttachGeometry::Pose(Pose::new(v(3.0, 0.0, 0.0), turn, || "pose".into()).unwrap()),
    )
    .unwrap();
    w.add_load(
        c,
        "thruster",
        LoadCategory::Effector,
        Load::Force(v(1.0, 0.0, 0.0)),
    )
    .unwrap();
    w.add_load(
        c,
        "solar",
        LoadCategory::Environmental,
        Load::Torque(v(0.0, 0.0, 5.0)),
    )
    .unwrap();
    w.add_load(
        c,
        "drag",
        LoadCategory::NonTransmitted,
        Load::Force(v(0.0, 0.0, 7.0)),
    )
    .unwrap();
    w.add_load(
        p,
        "drag",
        LoadCategory::NonTransmitted,
        Load::Force(v(0.0, 0.0, -1.0)),
    )
    .unwrap();
    let sums = w.collected_loads(p).unwrap();
    let close = |a: Vector3, b: Vector3| (a - b).amax() < 1e-15;
    let (f, t) = sums.category(LoadCategory::Effector);
    assert!(
        close(f, v(0.0, 1.0, 0.0)) && close(t, v(0.0, 0.0, 2.0)),
        "effector {f:?} {t:?}"
    );
    let (f, t) = sums.category(LoadCategory::Environmental);
    assert!(
        close(f, Vector3::zeros()) && close(t, v(0.0, 0.0, 5.0)),
        "environmental {f:?} {t:?}"
    );
    let (f, t) = sums.category(LoadCategory::NonTransmitted);
    assert!(
        close(f, v(0.0, 0.0, -1.0)) && close(t, Vector3::zeros()),
        "non-transmitted {f:?} {t:?}"
    );
    assert!(close(sums.total_force(), v(0.0, 1.0, -1.0)));
    assert!(close(sums.total_torque(), v(0.0, 0.0, 7.0)));
    // The child keeps its own sums, non-transmitted included.
    let child = *w.body(c).unwrap().collected();
    assert!(close(
        child.category(LoadCategory::NonTransmitted).0,
        v(0.0, 0.0, 7.0)
    ));
    // An inactive load is not summed.
    let id = w.load_id(c, "thruster").unwrap();
    w.set_load_active(id, false).unwrap();
    assert!(close(
        w.collected_loads(p).unwrap().category(LoadCategory::Effector).0,
        Vector3::zeros()
    ));
}

/// A general three-body chain A ← B ← C with rotations and CoM offsets, every kind of load
/// in every category on every body, against an independent computation: each body's
/// composite CoM and pose in A's structure by direct sums, transmitted loads rotated into
/// A's axes with their moment about A's composite CoM.
#[test]
fn three_body_tree_against_independent_sums() {
    let mut w = world();
    let masses = [50.0, 20.0, 5.0];
    let coms = [v(0.5, -0.2, 0.1), v(-1.0, 0.3, 0.7), v(0.2, 0.2, -0.4)];
    let ids: Vec<BodyId> = (0..3)
        .map(|i| body(&mut w, ["A", "B", "C"][i], masses[i], coms[i]))
        .collect();
    let poses = [
        (
            v(4.0, 1.0, -2.0),
            EulerSequence::YawPitchRoll.to_matrix([0.3, -0.7, 1.2]),
        ),
        (
            v(-1.5, 2.5, 0.5),
            EulerSequence::RollPitchYaw.to_matrix([2.0, 0.4, -0.9]),
        ),
    ];
    w.attach_at_initialization(
        ids[1],
        ids[0],
        AttachGeometry::Pose(Pose::new(poses[0].0, poses[0].1, || "p".into()).unwrap()),
    )
    .unwrap();
    w.attach_at_initialization(
        ids[2],
        ids[1],
        AttachGeometry::Pose(Pose::new(poses[1].0, poses[1].1, || "p".into()).unwrap()),
    )
    .unwrap();
    // Body i's structure in A's structure: (r, T_A_i).
    let in_a = [
        (Vector3::zeros(), Matrix3::identity()),
        (poses[0].0, poses[0].1),
        (
            poses[0].0 + poses[0].1.transpose() * poses[1].0,
            poses[1].1 * poses[0].1,
        ),
    ];
    let point_in_a = |i: usize, p: Vector3| in_a[i].0 + in_a[i].1.transpose() * p;
    // Composite CoM of the subtree of body i (i, and everything after it in the chain), in A.
    let composite_in_a = |i: usize| -> Vector3 {
        let m: f64 = masses[i..].iter().sum();
        (i..3)
            .map(|k| point_in_a(k, coms[k]) * masses[k])
            .sum::<Vector3>()
            / m
    };
    let mut expected_force = [Vector3::zeros(); 3];
    let mut expected_torque = [Vector3::zeros(); 3];
    let a_cm = composite_in_a(0);
    for (i, &id) in ids.iter().enumerate() {
        let f = i as f64 + 1.0;
        for category in LoadCategory::ALL {
            let c = category as usize;
            let g = c as f64 + 1.0;
            let force = v(f, -g, 0.5 * f * g);
            let torque = v(0.1 * g, 0.2 * f, -0.3);
            let (wf, wt, wp) = (v(-g, f, 1.0), v(0.0, 0.05 * f, 0.0), v(1.0, -2.0, 0.5 * g));
            let tag = category.name();
            w.add_load(id, &format!("f_{tag}"), category, Load::Force(force))
                .unwrap();
            w.add_load(id, &format!("t_{tag}"), category, Load::Torque(torque))
                .unwrap();
            w.add_load(
                id,
                &format!("w_{tag}"),
                category,
                Load::Wrench {
                    force: wf,
                    torque: wt,
                    point: wp,
                },
            )
            .unwrap();
            if !category.is_transmitted() && i > 0 {
                continue; // a child's non-transmitted loads stay with the child
            }
            let to_a = in_a[i].1.transpose();
            let body_cm = composite_in_a(i);
            expected_force[c] += to_a * (force + wf);
            expected_torque[c] += to_a * (torque + wt)
                + (body_cm - a_cm).cross(&(to_a * force))
                + (point_in_a(i, wp) - a_cm).cross(&(to_a * wf));
        }
    }
    let sums = w.collected_loads(ids[0]).unwrap();
    for category in LoadCategory::ALL {
        let (f, t) = sums.category(category);
        let c = category as usize;
        // Sums of O(10) terms of size O(10) with arms O(10): round-off ~1e-13.
        assert!(
            (f - expected_force[c]).amax() < 1e-12,
            "{} force {f:?} vs {:?}",
            category.name(),
            expected_force[c]
        );
        assert!(
            (t - expected_torque[c]).amax() < 1e-12,
            "{} torque {t:?} vs {:?}",
            category.name(),
            expected_torque[c]
        );
    }
}

/// A wrench equals a force plus the torque r × F about the body's composite CoM, written out.
#[test]
fn wrench_equals_explicit_moment() {
    let mut w = world();
    let b = body(&mut w, "B", 10.0, v(1.0, 2.0, 3.0));
    let (force, torque, point) = (v(0.3, -1.2, 4.0), v(0.01, 0.02, -0.03), v(-2.0, 0.5, 1.5));
    w.add_load(
        b,
        "jet",
        LoadCategory::Effector,
        Load::Wrench { force, torque, point },
    )
    .unwrap();
    let (f, t) = w.collected_loads(b).unwrap().category(LoadCategory::Effector);
    let r = point - v(1.0, 2.0, 3.0);
    let explicit = v(
        r.y * force.z - r.z * force.y,
        r.z * force.x - r.x * force.z,
        r.x * force.y - r.y * force.x,
    ) + torque;
    assert_eq!(f, force);
    assert!((t - explicit).amax() < 1e-15);
}

#[test]
fn bad_loads_are_rejected_and_nothing_changes() {
    let mut w = world();
    let b = body(&mut w, "B", 10.0, Vector3::zeros());
    let id = w
        .add_load(b, "f", LoadCategory::Effector, Load::Force(v(1.0, 0.0, 0.0)))
        .unwrap();
    let before = w.loads(b).unwrap().clone();
    assert!(matches!(
        w.add_load(b, "f", LoadCategory::Effector, Load::Force(Vector3::zeros())),
        Err(Error::DuplicateName { .. })
    ));
    assert!(matches!(
        w.add_load(b, "g", LoadCategory::Effector, Load::Force(v(f64::NAN, 0.0, 0.0))),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        w.set_load(id, Load::Torque(Vector3::zeros())),
        Err(Error::InvalidValue { .. })
    ));
    assert!(matches!(
        w.set_load(id, Load::Force(v(0.0, f64::INFINITY, 0.0))),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(
        w.load_id(b, "nope"),
        Err(Error::UnknownName {
            kind: "load",
            name: "B.nope".into()
        })
    );
    assert_eq!(w.loads(b).unwrap(), &before);
    assert!(LoadCategory::from_name("gravity").is_err());
}
