//! Mass trees: analytic composites, random trees against an
//! independent direct sum, attach/detach round trips, order independence.

mod common;

use common::attitude_strategy;
use dynbody::mass::{mated_point_turn, MassId, MassPoint, MassProperties, MassTree};
use dynbody::math::{EulerSequence, InertiaTensor, LeftQuaternion, Matrix3, Pose, Vector3};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Relative tolerance of composites against the direct sum: each composite is a sum over at
/// most 30 bodies of rotated and shifted tensors, each term a few ulps off; 1e-12 leaves a
/// margin of ~100 over 30·4·2.2e-16 ≈ 3e-14.
const RELATIVE: f64 = 1e-12;

fn sphere(mass: f64, radius: f64, center: Vector3) -> MassProperties {
    MassProperties::aligned(
        mass,
        center,
        Matrix3::from_diagonal_element(0.4 * mass * radius * radius),
        || "sphere".into(),
    )
    .unwrap()
}

fn parallel_axis(m: f64, d: &Vector3) -> Matrix3 {
    m * (Matrix3::identity() * d.dot(d) - d * d.transpose())
}

/// Two spheres on the x axis: composite CoM at m₂d/M from the first; Ixx is the sum of the
/// spheres' moments, Iyy = Izz add the reduced-mass term m₁m₂d²/M.
#[test]
fn two_spheres_composite_is_analytic() {
    let (m1, r1, m2, r2, d) = (50.0, 1.5, 20.0, 0.5, 4.0);
    let mut t = MassTree::new();
    let a = t.add_body("a", sphere(m1, r1, Vector3::zeros())).unwrap();
    let b = t.add_body("b", sphere(m2, r2, Vector3::zeros())).unwrap();
    t.attach(
        b,
        a,
        Pose::new(Vector3::new(d, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
    )
    .unwrap();
    let c = t.get(a).unwrap().composite();
    let big_m = m1 + m2;
    assert_eq!(c.mass(), big_m);
    assert!((c.position() - Vector3::new(m2 * d / big_m, 0.0, 0.0)).norm() < 1e-15);
    let (i1, i2) = (0.4 * m1 * r1 * r1, 0.4 * m2 * r2 * r2);
    let transverse = i1 + i2 + m1 * m2 * d * d / big_m;
    let expected = Matrix3::from_diagonal(&Vector3::new(i1 + i2, transverse, transverse));
    assert!((c.inertia().matrix() - expected).amax() < 1e-13 * transverse);
    // The inverse is kept consistent.
    assert!((c.inertia().matrix() * c.inverse_inertia() - Matrix3::identity()).amax() < 1e-14);
}

/// JEOD's force/torque pair (vv/force_torque.md): an oblate spheroid and a sphere mated at
/// their ports make a spherical composite.
#[test]
fn force_torque_spheroid_and_sphere_make_a_spherical_composite() {
    let (r1, rho1, lambda, r2, rho2): (f64, f64, f64, f64, f64) = (5.0, 36.8, 41.0 / 23.0, 1.0, 1000.0);
    let m1 = 4.0 / 3.0 * PI * rho1 * lambda * r1.powi(3);
    let ixx1 = 0.2 * m1 * (1.0 + lambda) * r1 * r1;
    let izz1 = 0.4 * m1 * lambda * r1 * r1;
    let m2 = 4.0 / 3.0 * PI * rho2 * r2.powi(3);
    let i2 = 0.4 * m2 * r2 * r2;
    let yaw180 = EulerSequence::YawPitchRoll.to_matrix([PI, 0.0, 0.0]);
    let port_matrix = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let w = || "body".to_string();
    let body1 = MassProperties::new(
        m1,
        Vector3::new(0.0, 0.0, 5.0),
        yaw180,
        InertiaTensor::new(Matrix3::from_diagonal(&Vector3::new(ixx1, ixx1, izz1)), w).unwrap(),
        w,
    )
    .unwrap();
    let body2 = MassProperties::new(
        m2,
        Vector3::new(0.0, 0.0, 1.0),
        yaw180,
        InertiaTensor::new(Matrix3::from_diagonal_element(i2), w).unwrap(),
        w,
    )
    .unwrap();
    let mut t = MassTree::new();
    let b1 = t.add_body("body1", body1).unwrap();
    let b2 = t.add_body("body2", body2).unwrap();
    t.add_point(
        b1,
        MassPoint::new("port", Vector3::new(0.0, 0.0, 10.0), port_matrix).unwrap(),
    )
    .unwrap();
    t.add_point(
        b2,
        MassPoint::new("port", Vector3::new(0.0, 0.0, 2.0), port_matrix).unwrap(),
    )
    .unwrap();
    t.attach_by_points(b2, "port", b1, "port").unwrap();

    // Mated geometry: the point z axis is the structural y axis, so body2's structure is
    // body1's turned 180° about y, with its origin at z = 10 + 2 = 12.
    let pose = t.get(b2).unwrap().structure_pose();
    assert!((pose.position() - Vector3::new(0.0, 0.0, 12.0)).norm() < 1e-14);
    assert!((pose.matrix() - Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, -1.0))).amax() < 1e-15);

    let c = t.get(b1).unwrap().composite();
    let mass_c = m1 + m2;
    assert!((c.mass() - mass_c).abs() < 1e-12 * mass_c);
    // Body2's CoM sits at z = 12 − 1 = 11 in body1's structure.
    let z_composite = (5.0 * m1 + 11.0 * m2) / mass_c;
    assert!((c.position() - Vector3::new(0.0, 0.0, z_composite)).norm() < 1e-12 * 11.0);
    let zpos_2 = m1 / mass_c * (r1 + r2);
    assert!((11.0 - c.position().z - zpos_2).abs() < 1e-12 * 11.0);
    // Spherical: all principal moments equal Izz_c = Izz1 + Izz2.
    let izz_c = izz1 + i2;
    for moment in c.inertia().principal_moments() {
        assert!(
            (moment - izz_c).abs() < 1e-12 * izz_c,
            "moment {moment} vs {izz_c}"
        );
    }
    // Composite body axes are the core body axes.
    assert_eq!(c.t_struct_body(), t.get(b1).unwrap().core().t_struct_body());
}

// ---------- random trees ----------

#[derive(Debug, Clone)]
struct NodeSpec {
    mass: f64,
    center: Vector3,
    t_struct_body: LeftQuaternion,
    moments: [f64; 3],
    principal: LeftQuaternion,
    parent_choice: usize,
    mated: bool,
    pose_position: Vector3,
    pose_attitude: LeftQuaternion,
    port: (Vector3, LeftQuaternion),
    dock: (Vector3, LeftQuaternion),
}

fn vec3(bound: f64) -> impl Strategy<Value = Vector3> {
    prop::array::uniform3(-bound..bound).prop_map(Vector3::from)
}

fn node_strategy() -> impl Strategy<Value = NodeSpec> {
    (
        (1.0f64..1000.0, vec3(10.0), attitude_strategy()),
        (1.0f64..100.0, 1.0f64..100.0, 0.0f64..1.0, attitude_strategy()),
        (any::<usize>(), any::<bool>(), vec3(20.0), attitude_strategy()),
        (vec3(5.0), attitude_strategy(), vec3(5.0), attitude_strategy()),
    )
        .prop_map(
            |(
                (mass, center, tsb),
                (a, b, u, principal),
                (parent_choice, mated, pp, pa),
                (p1, q1, p2, q2),
            )| {
                // Third moment between |a − b| and a + b: the triangle inequality holds.
                let c = (a - b).abs() + u * (a + b - (a - b).abs());
                NodeSpec {
                    mass,
                    center,
                    t_struct_body: tsb,
                    moments: [a, b, c.max(1e-3)],
                    principal,
                    parent_choice,
                    mated,
                    pose_position: pp,
                    pose_attitude: pa,
                    port: (p1, q1),
                    dock: (p2, q2),
                }
            },
        )
}

fn core_of(s: &NodeSpec) -> MassProperties {
    let w = || "random".to_string();
    let inertia = InertiaTensor::from_principal(s.moments, &s.principal.matrix(), w).unwrap();
    MassProperties::new(s.mass, s.center, s.t_struct_body.matrix(), inertia, w).unwrap()
}

/// Adds every node as a root with points "port" and "dock"; returns the handles.
fn add_nodes(t: &mut MassTree, specs: &[NodeSpec], prefix: &str) -> Vec<MassId> {
    specs
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let id = t.add_body(&format!("{prefix}{i}"), core_of(s)).unwrap();
            t.add_point(
                id,
                MassPoint::from_quaternion("port", s.port.0, &s.port.1).unwrap(),
            )
            .unwrap();
            t.add_point(
                id,
                MassPoint::from_quaternion("dock", s.dock.0, &s.dock.1).unwrap(),
            )
            .unwrap();
            id
        })
        .collect()
}

/// The attachments of a random tree: node i > 0 under node parent_choice % i.
fn attachments(specs: &[NodeSpec]) -> Vec<(usize, usize)> {
    (1..specs.len())
        .map(|i| (i, specs[i].parent_choice % i))
        .collect()
}

fn attach_one(t: &mut MassTree, ids: &[MassId], specs: &[NodeSpec], child: usize, parent: usize) {
    let s = &specs[child];
    if s.mated {
        t.attach_by_points(ids[child], "dock", ids[parent], "port")
            .unwrap();
    } else {
        let pose = Pose::from_quaternion(s.pose_position, &s.pose_attitude, || "pose".into()).unwrap();
        t.attach(ids[child], ids[parent], pose).unwrap();
    }
}

/// The test's own mated-point geometry: child point frame = parent point frame turned 180°
/// about the point z axis, points coincident.
fn independent_mated_pose(
    parent_port: &(Vector3, LeftQuaternion),
    child_dock: &(Vector3, LeftQuaternion),
) -> (Vector3, Matrix3) {
    let t_ps_pp = parent_port.1.matrix();
    let t_cs_cp = child_dock.1.matrix();
    let t_pp_cp = Matrix3::from_diagonal(&Vector3::new(-1.0, -1.0, 1.0));
    let t_ps_cs = t_cs_cp.transpose() * t_pp_cp * t_ps_pp;
    (parent_port.0 - t_ps_cs.transpose() * child_dock.0, t_ps_cs)
}

/// Direct sum over node `n`'s subtree from the leaf data: (mass, CoM in n's structure,
/// inertia about that CoM in n's body axes). Poses of descendants come from the test's own
/// composition of the attachment poses it chose.
fn direct_sum(specs: &[NodeSpec], parent_of: &[Option<usize>], n: usize) -> (f64, Vector3, Matrix3) {
    // Pose (position, T) of node k's structure in node n's structure, if k is in n's subtree.
    let pose_in_n = |k: usize| -> Option<(Vector3, Matrix3)> {
        let (mut r, mut t) = (Vector3::zeros(), Matrix3::identity()); // k in k
        let mut cursor = k;
        while cursor != n {
            let p = parent_of[cursor]?;
            let (pr, pt) = if specs[cursor].mated {
                independent_mated_pose(&specs[p].port, &specs[cursor].dock)
            } else {
                (specs[cursor].pose_position, specs[cursor].pose_attitude.matrix())
            };
            // k in p = (cursor in p) ∘ (k in cursor)
            r = pr + pt.transpose() * r;
            t *= pt;
            cursor = p;
        }
        Some((r, t))
    };
    let members: Vec<(usize, Vector3, Matrix3)> = (0..specs.len())
        .filter_map(|k| pose_in_n(k).map(|(r, t)| (k, r, t)))
        .collect();
    let mass: f64 = members.iter().map(|(k, _, _)| specs[*k].mass).sum();
    let com = members
        .iter()
        .map(|(k, r, t)| (r + t.transpose() * specs[*k].center) * specs[*k].mass)
        .sum::<Vector3>()
        / mass;
    let mut inertia = Matrix3::zeros();
    for (k, r, t) in &members {
        let s = &specs[*k];
        let t_n_body = s.t_struct_body.matrix() * t; // n-structure → k body axes
        let i_body = core_of(s).inertia().matrix().to_owned();
        inertia += t_n_body.transpose() * i_body * t_n_body
            + parallel_axis(s.mass, &(r + t.transpose() * s.center - com));
    }
    let t_sb = specs[n].t_struct_body.matrix();
    (mass, com, t_sb * inertia * t_sb.transpose())
}

fn close(
    got: &MassProperties,
    want: (f64, Vector3, Matrix3),
    length_scale: f64,
) -> Result<(), TestCaseError> {
    prop_assert!((got.mass() - want.0).abs() <= RELATIVE * want.0);
    prop_assert!(
        (got.position() - want.1).amax() <= RELATIVE * length_scale,
        "CoM {:?} vs {:?}",
        got.position(),
        want.1
    );
    let scale = want.2.amax();
    prop_assert!(
        (got.inertia().matrix() - want.2).amax() <= RELATIVE * scale,
        "inertia differs by {:e} (scale {scale:e})",
        (got.inertia().matrix() - want.2).amax()
    );
    Ok(())
}

fn composites(t: &MassTree, ids: &[MassId]) -> Vec<MassProperties> {
    ids.iter().map(|&id| *t.get(id).unwrap().composite()).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every node's composite equals the direct sum over its subtree, and every stored
    /// mated-point pose equals the test's own mated geometry.
    #[test]
    fn composites_equal_the_direct_sum(specs in prop::collection::vec(node_strategy(), 1..31)) {
        let mut t = MassTree::new();
        let ids = add_nodes(&mut t, &specs, "n");
        let mut parent_of = vec![None; specs.len()];
        for (child, parent) in attachments(&specs) {
            attach_one(&mut t, &ids, &specs, child, parent);
            parent_of[child] = Some(parent);
        }
        // Lengths: offsets up to 20 + 5 + 5 + 10 m per level of up to 30 levels.
        let length_scale = 1.0 + 40.0 * specs.len() as f64;
        for n in 0..specs.len() {
            if specs[n].mated && parent_of[n].is_some() {
                let (r, m) = independent_mated_pose(&specs[parent_of[n].unwrap()].port, &specs[n].dock);
                let stored = t.get(ids[n]).unwrap().structure_pose();
                prop_assert!((stored.position() - r).amax() < 1e-12 * 10.0);
                prop_assert!((stored.matrix() - m).amax() < 1e-14);
            }
            close(t.get(ids[n]).unwrap().composite(), direct_sum(&specs, &parent_of, n), length_scale)?;
        }
    }

    /// Attaching a random subtree anywhere and detaching it again restores every node's
    /// core and composite properties exactly (composites are recomputed, not subtracted).
    #[test]
    fn attach_then_detach_restores_every_node(
        specs in prop::collection::vec(node_strategy(), 1..16),
        extra in prop::collection::vec(node_strategy(), 1..15),
        where_to in any::<usize>(),
    ) {
        let mut t = MassTree::new();
        let ids = add_nodes(&mut t, &specs, "n");
        for (child, parent) in attachments(&specs) {
            attach_one(&mut t, &ids, &specs, child, parent);
        }
        let extra_ids = add_nodes(&mut t, &extra, "x");
        for (child, parent) in attachments(&extra) {
            attach_one(&mut t, &extra_ids, &extra, child, parent);
        }
        let before: Vec<_> = ids.iter().chain(&extra_ids).map(|&id| format!("{:?}", t.get(id).unwrap())).collect();
        let host = ids[where_to % ids.len()];
        t.attach_by_points(extra_ids[0], "dock", host, "port").unwrap();
        prop_assert!(t.get(t.root_of(host).unwrap()).unwrap().composite().mass()
            > t.get(ids[0]).unwrap().core().mass());
        t.detach(extra_ids[0]).unwrap();
        let after: Vec<_> = ids.iter().chain(&extra_ids).map(|&id| format!("{:?}", t.get(id).unwrap())).collect();
        prop_assert_eq!(before, after);
    }

    /// The same attachments made in any order give the same composites.
    #[test]
    fn composites_do_not_depend_on_attachment_order(
        specs in prop::collection::vec(node_strategy(), 2..31),
        shuffle in any::<u64>(),
    ) {
        let build = |order: &[(usize, usize)]| {
            let mut t = MassTree::new();
            let ids = add_nodes(&mut t, &specs, "n");
            for &(child, parent) in order {
                attach_one(&mut t, &ids, &specs, child, parent);
            }
            composites(&t, &ids)
        };
        let forward = attachments(&specs);
        let mut shuffled = forward.clone();
        // Fisher–Yates with a simple LCG seeded by proptest.
        let mut state = shuffle | 1;
        for i in (1..shuffled.len()).rev() {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            shuffled.swap(i, (state >> 33) as usize % (i + 1));
        }
        let (a, b) = (build(&forward), build(&shuffled));
        let length_scale = 1.0 + 40.0 * specs.len() as f64;
        for (x, y) in a.iter().zip(&b) {
            close(x, (y.mass(), *y.position(), *y.inertia().matrix()), length_scale)?;
        }
    }
}

#[test]
fn mated_point_turn_is_180_degrees_about_z() {
    let q = LeftQuaternion::from_axis_angle(Vector3::z(), PI, || "turn".into()).unwrap();
    assert!((q.matrix() - mated_point_turn()).amax() < 1e-15);
}
