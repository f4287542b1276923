//! Mass bodies: mass properties, mass points, mass trees, composite properties and the
//! attachment of mass bodies to each other (JEOD's Mass Body Model as the Dynamic Body Model
//! uses it: spec §3.1.1.1, §3.2.4, §3.4.1, §3.4.5; requirement DynBody_2).
//!
//! - [`MassProperties`]: mass, CoM in the structural frame, `T_struct_body`, inertia about
//!   the CoM in body axes and its inverse.
//! - [`MassPoint`]: a named point with position and orientation in the structural frame.
//! - [`MassTree`]: the arena of mass bodies ([`MassNode`]s). Each node has core properties
//!   (itself) and composite properties (itself and all its descendants), the pose of its
//!   structural frame in its parent's structural frame, its mass points, and optionally the
//!   DynBody that owns it (a pure mass body has none).
//!
//! Composite properties are kept current: every change (attach, detach, a new core
//! property set at run time such as a fuel burn) recomputes the composites of the changed
//! node and of each of its ancestors, from their core properties and their children's
//! composites, without allocating.

mod attach;
mod composite;
mod point;
mod properties;
mod tree;

pub use crate::handles::MassId;
pub use point::{mated_point_turn, mated_pose, MassPoint};
pub use properties::MassProperties;
pub use tree::{MassNode, MassTree};

#[cfg(test)]
mod tests {
    //! Validation rules of the mass tree: each rule broken gives its typed error and changes
    //! nothing. Physics and property tests are in `tests/mass_properties.rs`.

    use super::*;
    use crate::error::Error;
    use crate::handles::{BodyId, MassId};
    use crate::math::{InertiaTensor, Matrix3, Pose, Vector3};
    use slotmap::SlotMap;

    fn sphere(mass: f64, radius: f64, center: Vector3) -> MassProperties {
        let i = 0.4 * mass * radius * radius;
        MassProperties::aligned(mass, center, Matrix3::from_diagonal_element(i), || {
            "sphere".into()
        })
        .unwrap()
    }

    /// Everything observable, sorted by name.
    fn snapshot(tree: &MassTree) -> Vec<String> {
        let mut rows: Vec<String> = tree.iter().map(|(_, n)| format!("{n:?}")).collect();
        rows.sort();
        rows
    }

    fn sample() -> (MassTree, MassId, MassId, MassId) {
        let mut t = MassTree::new();
        let a = t.add_body("a", sphere(10.0, 1.0, Vector3::zeros())).unwrap();
        let b = t
            .add_body("b", sphere(2.0, 0.5, Vector3::new(0.0, 0.0, 1.0)))
            .unwrap();
        let c = t.add_body("c", sphere(1.0, 0.2, Vector3::zeros())).unwrap();
        t.add_point(
            a,
            MassPoint::new("port", Vector3::new(2.0, 0.0, 0.0), Matrix3::identity()).unwrap(),
        )
        .unwrap();
        t.add_point(
            b,
            MassPoint::new("dock", Vector3::zeros(), Matrix3::identity()).unwrap(),
        )
        .unwrap();
        t.attach_by_points(b, "dock", a, "port").unwrap();
        (t, a, b, c)
    }

    #[test]
    fn non_positive_or_non_finite_mass_is_rejected() {
        let i = Matrix3::identity();
        for (mass, is_non_finite) in [
            (0.0, false),
            (-1.0, false),
            (f64::NAN, true),
            (f64::INFINITY, true),
        ] {
            let err =
                MassProperties::aligned(mass, Vector3::zeros(), i, || "mass body 'tank'".into()).unwrap_err();
            match err {
                Error::NonFinite { what } => assert!(is_non_finite && what == "mass body 'tank' mass"),
                Error::InvalidValue { what, rule } => {
                    assert!(!is_non_finite && what == "mass body 'tank' mass" && rule.contains("positive"))
                }
                other => panic!("unexpected {other:?}"),
            }
        }
        let err =
            MassProperties::aligned(1.0, Vector3::new(f64::NAN, 0.0, 0.0), i, || "m".into()).unwrap_err();
        assert!(matches!(err, Error::NonFinite { ref what } if what == "m center of mass"));
    }

    #[test]
    fn invalid_inertia_is_rejected() {
        let err = MassProperties::aligned(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal_element(-1.0),
            || "mass body 'x'".into(),
        )
        .unwrap_err();
        assert!(
            matches!(err, Error::InvalidInertia { ref what, .. } if what == "mass body 'x'"),
            "{err}"
        );
        // Given about the structural origin, an inertia smaller than the CoM offset implies is invalid.
        let err = MassProperties::from_inertia_about_structure_origin(
            10.0,
            Vector3::new(3.0, 0.0, 0.0),
            Matrix3::identity(),
            Matrix3::from_diagonal_element(1.0),
            || "mass body 'y'".into(),
        )
        .unwrap_err();
        assert!(matches!(err, Error::InvalidInertia { .. }), "{err}");
        let mut bad_t = Matrix3::identity();
        bad_t[(0, 0)] = 2.0;
        let inertia = InertiaTensor::new(Matrix3::identity(), || "i".into()).unwrap();
        assert!(matches!(
            MassProperties::new(1.0, Vector3::zeros(), bad_t, inertia, || "z".into()),
            Err(Error::NotOrthonormal { .. })
        ));
    }

    #[test]
    fn unknown_point_is_rejected_and_nothing_changes() {
        let (mut t, a, b, c) = sample();
        let before = snapshot(&t);
        let err = t.attach_by_points(c, "nose", a, "port").unwrap_err();
        assert_eq!(
            err,
            Error::UnknownPoint {
                kind: "mass body",
                body: "c".into(),
                point: "nose".into()
            }
        );
        let err = t.attach_by_points(c, "dock", b, "port").unwrap_err();
        assert!(matches!(err, Error::UnknownPoint { .. }));
        assert_eq!(snapshot(&t), before);
    }

    #[test]
    fn duplicate_point_and_body_names_are_rejected() {
        let (mut t, a, _, _) = sample();
        let before = snapshot(&t);
        let p = MassPoint::new("port", Vector3::zeros(), Matrix3::identity()).unwrap();
        assert!(matches!(
            t.add_point(a, p),
            Err(Error::DuplicateName {
                kind: "mass point",
                ..
            })
        ));
        assert!(matches!(
            t.add_body("a", sphere(1.0, 1.0, Vector3::zeros())),
            Err(Error::DuplicateName { .. })
        ));
        assert!(matches!(
            MassPoint::new(" p", Vector3::zeros(), Matrix3::identity()),
            Err(Error::InvalidName { .. })
        ));
        assert_eq!(snapshot(&t), before);
    }

    #[test]
    fn attaching_a_node_that_already_has_a_parent_is_rejected() {
        let (mut t, _, b, c) = sample();
        let before = snapshot(&t);
        let err = t.attach(b, c, Pose::identity()).unwrap_err();
        assert_eq!(
            err,
            Error::AlreadyAttached {
                kind: "mass body",
                child: "b".into(),
                parent: "a".into(),
                new_parent: "c".into()
            }
        );
        assert_eq!(snapshot(&t), before);
    }

    #[test]
    fn cycles_and_self_attachment_are_rejected() {
        let (mut t, a, b, _) = sample();
        let before = snapshot(&t);
        let err = t.attach(a, b, Pose::identity()).unwrap_err();
        assert_eq!(
            err,
            Error::Cycle {
                kind: "mass body",
                child: "a".into(),
                new_parent: "b".into()
            }
        );
        assert!(matches!(
            t.attach(a, a, Pose::identity()),
            Err(Error::Cycle { .. })
        ));
        assert_eq!(snapshot(&t), before);
    }

    #[test]
    fn dynbody_mass_under_a_pure_mass_body_is_rejected() {
        let (mut t, a, _, _) = sample();
        let mut bodies: SlotMap<BodyId, ()> = SlotMap::with_key();
        let owner = bodies.insert(());
        let vehicle = t
            .add_owned_body("vehicle", sphere(100.0, 2.0, Vector3::zeros()), owner)
            .unwrap();
        let before = snapshot(&t);
        let err = t.attach(vehicle, a, Pose::identity()).unwrap_err();
        assert_eq!(
            err,
            Error::DynBodyUnderMassBody {
                child: "vehicle".into(),
                parent: "a".into()
            }
        );
        assert!(err.to_string().contains("spec §3.4.5"));
        assert_eq!(snapshot(&t), before);
        // The other way round is allowed: a pure mass body (payload) on a DynBody's mass.
        t.attach(a, vehicle, Pose::identity()).unwrap();
        assert_eq!(t.get(vehicle).unwrap().composite().mass(), 100.0 + 10.0 + 2.0);
    }

    #[test]
    fn detaching_a_root_and_removing_attached_bodies_are_rejected() {
        let (mut t, a, b, c) = sample();
        let before = snapshot(&t);
        assert_eq!(
            t.detach(c),
            Err(Error::NotAttached {
                kind: "mass body",
                name: "c".into()
            })
        );
        assert!(matches!(t.remove_body(a), Err(Error::HasChildren { .. })));
        assert_eq!(
            t.remove_body(b),
            Err(Error::StillAttached {
                kind: "mass body",
                name: "b".into(),
                parent: "a".into()
            })
        );
        let r = t.structure_pose_in(a, b);
        assert!(matches!(r, Err(Error::InvalidValue { .. })), "{r:?}");
        assert_eq!(snapshot(&t), before);
        t.detach(b).unwrap();
        t.remove_body(b).unwrap();
        assert!(matches!(t.get(b), Err(Error::StaleHandle { .. })));
        assert!(matches!(
            t.attach(c, b, Pose::identity()),
            Err(Error::StaleHandle { .. })
        ));
        assert_eq!(t.get(a).unwrap().composite(), t.get(a).unwrap().core());
    }

    #[test]
    fn invalid_explicit_pose_is_rejected() {
        let mut m = Matrix3::identity();
        m[(1, 1)] = -1.0;
        assert!(matches!(
            Pose::new(Vector3::zeros(), m, || "pose".into()),
            Err(Error::NotProperRotation { .. })
        ));
        assert!(matches!(
            Pose::new(Vector3::new(0.0, f64::INFINITY, 0.0), Matrix3::identity(), || {
                "pose".into()
            }),
            Err(Error::NonFinite { .. })
        ));
    }

    /// A fuel burn: new core properties update the composites up to the root.
    #[test]
    fn run_time_mass_change_updates_composites_to_the_root() {
        let (mut t, a, b, c) = sample();
        t.attach(
            c,
            b,
            Pose::new(Vector3::new(0.0, 1.0, 0.0), Matrix3::identity(), || "p".into()).unwrap(),
        )
        .unwrap();
        let before = t.get(a).unwrap().composite().mass();
        t.set_core_properties(c, sphere(0.25, 0.2, Vector3::zeros()))
            .unwrap();
        assert_eq!(t.get(c).unwrap().composite().mass(), 0.25);
        assert_eq!(t.get(b).unwrap().composite().mass(), 2.25);
        assert!((t.get(a).unwrap().composite().mass() - (before - 0.75)).abs() < 1e-12);
    }
}
