//! Body actions and staged initialization (spec §3.1.1.6–3.1.1.7, §3.4.6–3.4.7):
//! order independence, readiness, cycles, states relative to rotating frames, LVLH,
//! orbital elements in a planet-fixed frame, and the rules of bad input.

use dynbody::actions::{ActionKind, BodyAction, ElementsVelocity, Reference, StateInit, StateValues};
use dynbody::body::{BodyOptions, StateItems};
use dynbody::env::{EnvironmentSpec, EphemerisSource, PlanetSpec};
use dynbody::frame::FrameState;
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use dynbody::orbit::ElementSet;
use dynbody::world::World;
use dynbody::Error;

fn world_with(names: &[&str]) -> World {
    let mut w = World::new();
    w.set_epoch(dynbody::time::parse_epoch("2026-06-01T00:00:00 UTC").unwrap())
        .unwrap();
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![PlanetSpec::new("Earth")],
    })
    .unwrap();
    let frame = w.frame_id("Earth.inertial").unwrap();
    for name in names {
        let inertia = Matrix3::from_diagonal(&Vector3::new(2.0e4, 3.0e4, 3.5e4));
        let core =
            MassProperties::aligned(8000.0, Vector3::new(0.5, 0.1, -0.2), inertia, || name.to_string())
                .unwrap();
        let b = w.add_body(name, core, frame, BodyOptions::default()).unwrap();
        w.add_mass_point(
            b,
            MassPoint::new("probe", Vector3::new(3.0, 0.0, 0.5), Matrix3::identity()).unwrap(),
        )
        .unwrap();
        w.register_vehicle_point(b, "probe").unwrap();
    }
    w
}

fn q(axis: [f64; 3], angle: f64) -> LeftQuaternion {
    LeftQuaternion::from_axis_angle(Vector3::from(axis), angle, || "q".into()).unwrap()
}

fn state(name: &str, body: &str, subject: &str, reference: Reference, values: StateValues) -> BodyAction {
    BodyAction {
        name: name.into(),
        kind: ActionKind::State(StateInit {
            body: body.into(),
            subject: subject.into(),
            reference,
            values,
        }),
    }
}

fn full(position: [f64; 3], velocity: [f64; 3], attitude: LeftQuaternion, rate: [f64; 3]) -> StateValues {
    StateValues::full(
        Vector3::from(position),
        Vector3::from(velocity),
        attitude,
        Vector3::from(rate),
    )
}

/// The target on an orbit, spinning; a chaser relative to the target's point; a third body
/// relative to the chaser: a dependency chain of depth 2.
fn chain_actions() -> Vec<BodyAction> {
    vec![
        state(
            "third",
            "third",
            "composite_body",
            Reference::Frame("chaser.probe".into()),
            full(
                [0.0, 10.0, 0.0],
                [0.0, 0.0, 0.1],
                q([1.0, 0.0, 0.0], 0.3),
                [0.0, 0.0, 0.0],
            ),
        ),
        state(
            "chaser",
            "chaser",
            "probe",
            Reference::Frame("target.probe".into()),
            full(
                [5.0, -3.0, 40.0],
                [0.01, 0.0, -0.05],
                q([0.0, 0.0, 1.0], 2.0),
                [0.0, 0.001, 0.0],
            ),
        ),
        state(
            "target",
            "target",
            "structure",
            Reference::Frame("Earth.inertial".into()),
            full(
                [6.778e6, 1.0e5, -2.0e5],
                [0.0, 4761.0, 6010.3],
                q([0.3, 0.4, 0.5], 1.1),
                [0.02, -0.01, 0.005],
            ),
        ),
    ]
}

/// Every ordering of the chain gives the same states, bit for bit, and the report lists the
/// actions in dependency order.
#[test]
fn initialization_does_not_depend_on_the_order_of_the_actions() {
    let actions = chain_actions();
    let orders: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
    let mut reference: Option<Vec<FrameState>> = None;
    for order in orders {
        let mut w = world_with(&["target", "chaser", "third"]);
        let list: Vec<BodyAction> = order.iter().map(|&k| actions[k].clone()).collect();
        let report = w.apply_actions(&list).unwrap();
        assert_eq!(
            report.applied,
            vec!["target", "chaser", "third"],
            "order {order:?}"
        );
        let states: Vec<FrameState> = [
            "target.composite_body",
            "chaser.composite_body",
            "third.composite_body",
        ]
        .iter()
        .map(|f| *w.frames().get(w.frame_id(f).unwrap()).unwrap().state())
        .collect();
        for f in [
            "target.composite_body",
            "chaser.composite_body",
            "third.composite_body",
        ] {
            assert_eq!(
                w.initialized_items(w.frame_id(f).unwrap()).unwrap(),
                StateItems::ALL
            );
        }
        match &reference {
            None => reference = Some(states),
            Some(r) => assert_eq!(r, &states, "order {order:?}"),
        }
    }
}

/// A state given relative to a spinning vehicle's frame carries the frame's rotation: the
/// chaser's inertial velocity is v_R + T_IRᵀ (v_SR + ω_R × r_SR), computed here by hand.
/// (Same arithmetic in another order: 1e-12 m/s beside 7.6 km/s.)
#[test]
fn states_relative_to_a_rotating_frame_include_its_rotation() {
    let mut w = world_with(&["target", "chaser"]);
    w.apply_actions(&chain_actions()[1..]).unwrap();
    let get = |w: &World, f: &str| {
        w.relative_state(w.frame_id(f).unwrap(), w.frame_id("Earth.inertial").unwrap())
            .unwrap()
    };
    let target_point = get(&w, "target.probe");
    let chaser_point = get(&w, "chaser.probe");
    let r_sr = Vector3::new(5.0, -3.0, 40.0);
    let v_sr = Vector3::new(0.01, 0.0, -0.05);
    let t_ir = *target_point.matrix();
    let expected_position = target_point.position + t_ir.transpose() * r_sr;
    let expected_velocity =
        target_point.velocity + t_ir.transpose() * (v_sr + target_point.ang_vel.cross(&r_sr));
    assert!((chaser_point.position - expected_position).norm() < 1e-8);
    assert!((chaser_point.velocity - expected_velocity).norm() < 1e-12 * 7.6e3);
    // The rotation term is not negligible here (|ω × r| ≈ 0.9 m/s).
    assert!((target_point.ang_vel.cross(&r_sr)).norm() > 0.5);
}

/// A cycle (each vehicle relative to the other) is a typed error naming both actions; the
/// World is unchanged.
#[test]
fn a_cycle_of_dependencies_is_a_typed_error_naming_the_actions() {
    let mut w = world_with(&["a", "b"]);
    let before = w.frames().clone();
    let actions = vec![
        state(
            "a_from_b",
            "a",
            "composite_body",
            Reference::Frame("b.composite_body".into()),
            full([1.0, 0.0, 0.0], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
        ),
        state(
            "b_from_a",
            "b",
            "composite_body",
            Reference::Frame("a.structure".into()),
            full([-1.0, 0.0, 0.0], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
        ),
    ];
    let e = w.apply_actions(&actions).unwrap_err();
    match &e {
        Error::ActionCycle { cycle } => {
            assert!(
                cycle.contains("'a_from_b'") && cycle.contains("'b_from_a'"),
                "{cycle}"
            );
        }
        other => panic!("expected a cycle, got {other}"),
    }
    assert_eq!(format!("{:?}", w.frames()), format!("{before:?}"));
}

/// An action waiting for a state no action provides is named with what it waits for.
#[test]
fn an_action_that_never_becomes_ready_names_what_it_waits_for() {
    let mut w = world_with(&["target", "chaser"]);
    let actions = vec![
        state(
            "target_attitude_only",
            "target",
            "composite_body",
            Reference::Frame("Earth.inertial".into()),
            StateValues::rotational(LeftQuaternion::identity(), Vector3::zeros()),
        ),
        state(
            "chaser_lvlh",
            "chaser",
            "composite_body",
            Reference::Lvlh {
                vehicle: "target".into(),
                planet: "Earth".into(),
                curvilinear: false,
                point: None,
            },
            StateValues::translational(Vector3::new(-100.0, 0.0, 0.0), Vector3::zeros()),
        ),
    ];
    let e = w.apply_actions(&actions).unwrap_err();
    let Error::ActionsNotReady { waiting } = &e else {
        panic!("expected ActionsNotReady, got {e}");
    };
    assert!(
        waiting.contains("'chaser_lvlh'") && waiting.contains("target.composite_body"),
        "{waiting}"
    );
    assert!(
        waiting.contains("position") && waiting.contains("velocity"),
        "{waiting}"
    );
    assert!(!waiting.contains("target_attitude_only"), "{waiting}");
    // Nothing was applied, not even the ready action.
    let comp = w.frame_id("target.composite_body").unwrap();
    assert_eq!(w.initialized_items(comp).unwrap(), StateItems::NONE);
}

/// LVLH: a chaser 500 m behind the target (−x) on a circular orbit sits 500 m behind along
/// the velocity, and its velocity relative to the target is −ω × r of the LVLH rotation.
#[test]
fn lvlh_initialization_uses_jeod_axes_and_rotation() {
    let mut w = world_with(&["target", "chaser"]);
    let mu = w.environment().unwrap().mu("Earth").unwrap();
    let r = 6.778e6;
    let v = (mu / r).sqrt();
    let actions = vec![
        state(
            "chaser",
            "chaser",
            "composite_body",
            Reference::Lvlh {
                vehicle: "target".into(),
                planet: "Earth".into(),
                curvilinear: false,
                point: None,
            },
            StateValues::translational(Vector3::new(-500.0, 0.0, 0.0), Vector3::zeros()),
        ),
        state(
            "target",
            "target",
            "composite_body",
            Reference::Frame("Earth.inertial".into()),
            full([r, 0.0, 0.0], [0.0, v, 0.0], LeftQuaternion::identity(), [0.0; 3]),
        ),
    ];
    w.apply_actions(&actions).unwrap();
    let inertial = w.frame_id("Earth.inertial").unwrap();
    let c = w
        .relative_state(w.frame_id("chaser.composite_body").unwrap(), inertial)
        .unwrap();
    // x̂ = ŷ × ẑ with ẑ = −r̂ = −x, ŷ = −ĥ = −z: x̂ = +y (the velocity direction).
    assert!(
        (c.position - Vector3::new(r, -500.0, 0.0)).norm() < 1e-8,
        "{}",
        c.position
    );
    // Fixed in LVLH: inertial velocity v + ω × ρ with ω = (v/r) ẑ_inertial, ρ = −500 ŷ.
    let omega = v / r;
    let expected = Vector3::new(500.0 * omega, v, 0.0);
    assert!(
        (c.velocity - expected).norm() < 1e-11 * v,
        "{} vs {expected}",
        c.velocity
    );
}

/// Orbital elements relative to the rotating Earth frame, both meanings: `Relative` — the
/// Keplerian state is the state relative to Earth.pfix, so relative to Earth.inertial the
/// velocity gains ω⊕ × r (≈ 0.5 km/s at LEO: a wrong convention is obvious); `Inertial`
/// (JEOD's, the default) — an inertial orbit in the fixed axes: the inertial state is
/// `(Tᵀ r, Tᵀ v)`. Tolerances: rotations of 6.9e6 m and 7.6e3 m/s vectors, ~1e-9 m and
/// ~1e-12 m/s of rounding.
#[test]
fn elements_in_a_planet_fixed_frame_inertial_or_relative() {
    for meaning in ElementsVelocity::ALL {
        let mut w = world_with(&["sat"]);
        let set = ElementSet::Set2 {
            semi_major_axis: 6.9e6,
            eccentricity: 0.001,
            inclination: 45f64.to_radians(),
            raan: 0.0,
            arg_periapsis: 0.0,
            mean_anomaly: 90f64.to_radians(),
        };
        let mu = w.environment().unwrap().mu("Earth").unwrap();
        let (r, v) = set.to_state(mu, 6378137.0).unwrap();
        w.apply_actions(&[
            state(
                "sat_elements",
                "sat",
                "composite_body",
                Reference::Frame("Earth.pfix".into()),
                StateValues::Elements {
                    set,
                    planet_radius: None,
                    velocity: meaning,
                },
            ),
            state(
                "sat_attitude",
                "sat",
                "composite_body",
                Reference::Frame("Earth.inertial".into()),
                StateValues::rotational(LeftQuaternion::identity(), Vector3::zeros()),
            ),
        ])
        .unwrap();
        let comp = w.frame_id("sat.composite_body").unwrap();
        let pfix = w.frame_id("Earth.pfix").unwrap();
        let s = w.relative_state(comp, pfix).unwrap();
        assert!((s.position - r).norm() < 1e-8, "{}", s.position);
        let inertial = w
            .relative_state(comp, w.frame_id("Earth.inertial").unwrap())
            .unwrap();
        let earth = w
            .relative_state(pfix, w.frame_id("Earth.inertial").unwrap())
            .unwrap();
        let t = *earth.matrix();
        let expected = match meaning {
            ElementsVelocity::Relative => {
                assert!((s.velocity - v).norm() < 1e-11, "{}", s.velocity);
                t.transpose() * (v + earth.ang_vel.cross(&r))
            }
            ElementsVelocity::Inertial => t.transpose() * v,
        };
        assert!(
            (inertial.velocity - expected).norm() < 1e-11 * v.norm(),
            "{meaning:?}: {} vs {expected}",
            inertial.velocity
        );
        assert!((earth.ang_vel.cross(&r)).norm() > 300.0);
    }
}

/// Mass initializations and attachments apply before states (JEOD's staging), whatever the
/// list order; bad input is a typed error that changes nothing.
#[test]
fn mass_and_attachment_actions_come_first_and_bad_actions_change_nothing() {
    let mut w = world_with(&["target", "module"]);
    let heavier = MassProperties::aligned(
        9000.0,
        Vector3::new(0.0, 0.0, 0.0),
        Matrix3::from_diagonal(&Vector3::new(3.0e4, 3.0e4, 3.0e4)),
        || "m".into(),
    )
    .unwrap();
    let pose =
        dynbody::math::Pose::new(Vector3::new(10.0, 0.0, 0.0), Matrix3::identity(), || "p".into()).unwrap();
    let actions = vec![
        state(
            "target",
            "target",
            "composite_body",
            Reference::Frame("Earth.inertial".into()),
            full(
                [7.0e6, 0.0, 0.0],
                [0.0, 7.5e3, 0.0],
                LeftQuaternion::identity(),
                [0.0; 3],
            ),
        ),
        BodyAction {
            name: "attach".into(),
            kind: ActionKind::Attach {
                child: "module".into(),
                parent: "target".into(),
                geometry: dynbody::body::OwnedGeometry::Pose(pose),
            },
        },
        BodyAction {
            name: "mass".into(),
            kind: ActionKind::MassProperties {
                body: "module".into(),
                properties: heavier,
            },
        },
    ];
    let report = w.apply_actions(&actions).unwrap();
    assert_eq!(report.applied, vec!["mass", "attach", "target"]);
    let comp = w.body(w.body_id("target").unwrap()).unwrap().composite_body();
    // The composite (17000 kg) is at the origin of the composite frame at 7e6 m.
    assert!((w.frames().get(comp).unwrap().state().position - Vector3::new(7.0e6, 0.0, 0.0)).norm() < 1e-9);
    assert_eq!(
        w.mass()
            .get(w.body(w.body_id("target").unwrap()).unwrap().mass())
            .unwrap()
            .composite()
            .mass(),
        17000.0
    );

    // Bad input.
    let mut w = world_with(&["a", "b"]);
    let before = format!("{:?}", w.frames());
    let good = state(
        "ok",
        "a",
        "composite_body",
        Reference::Frame("Earth.inertial".into()),
        full([7.0e6, 0.0, 0.0], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
    );
    let cases: Vec<(Vec<BodyAction>, &str)> = vec![
        (vec![good.clone(), good.clone()], "ok"),
        (
            vec![
                good.clone(),
                state(
                    "own",
                    "a",
                    "structure",
                    Reference::Frame("a.probe".into()),
                    full([0.0; 3], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
                ),
            ],
            "own tree",
        ),
        (
            vec![state(
                "nobody",
                "ghost",
                "composite_body",
                Reference::Frame("Earth.inertial".into()),
                full([0.0; 3], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
            )],
            "ghost",
        ),
        (
            vec![state(
                "bad_frame",
                "a",
                "composite_body",
                Reference::Frame("Mars.inertial".into()),
                full([0.0; 3], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
            )],
            "Mars.inertial",
        ),
        (
            vec![state(
                "nan",
                "a",
                "composite_body",
                Reference::Frame("Earth.inertial".into()),
                full(
                    [f64::NAN, 0.0, 0.0],
                    [0.0; 3],
                    LeftQuaternion::identity(),
                    [0.0; 3],
                ),
            )],
            "nan",
        ),
        (
            vec![state(
                "elements_inertial_frame_of_nothing",
                "a",
                "composite_body",
                Reference::Frame("a.structure".into()),
                StateValues::Elements {
                    set: ElementSet::Set10 {
                        semi_major_axis: 7e6,
                        eccentricity: 0.0,
                        inclination: 0.1,
                        true_anomaly: 0.0,
                        raan: 0.0,
                        arg_periapsis: 0.0,
                    },
                    planet_radius: None,
                    velocity: ElementsVelocity::Inertial,
                },
            )],
            "own tree",
        ),
        (
            vec![state(
                "elements_not_planet",
                "b",
                "composite_body",
                Reference::Frame("SSB.inertial".into()),
                StateValues::Elements {
                    set: ElementSet::Set10 {
                        semi_major_axis: 7e6,
                        eccentricity: 0.0,
                        inclination: 0.1,
                        true_anomaly: 0.0,
                        raan: 0.0,
                        arg_periapsis: 0.0,
                    },
                    planet_radius: None,
                    velocity: ElementsVelocity::Inertial,
                },
            )],
            "neither",
        ),
    ];
    for (actions, expected) in cases {
        let e = w.apply_actions(&actions).unwrap_err();
        assert!(e.to_string().contains(expected), "expected '{expected}' in: {e}");
        assert_eq!(format!("{:?}", w.frames()), before);
    }
}

/// Waiting is by state item, not by tree: a rotation-only action of the target (relative to
/// the chaser) does not provide the position the chaser's LVLH initialization needs, so the
/// two do not form a cycle — the chaser waits for a position nobody sets. Errors raised
/// inside an action keep their kind, wrapped with the action's name.
#[test]
fn waits_are_by_state_item_and_errors_keep_their_kind() {
    let mut w = world_with(&["target", "chaser"]);
    let actions = vec![
        state(
            "chaser_lvlh",
            "chaser",
            "composite_body",
            Reference::Lvlh {
                vehicle: "target".into(),
                planet: "Earth".into(),
                curvilinear: false,
                point: None,
            },
            full([-100.0, 0.0, 0.0], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
        ),
        state(
            "target_rotation",
            "target",
            "composite_body",
            Reference::Frame("chaser.composite_body".into()),
            StateValues::rotational(LeftQuaternion::identity(), Vector3::zeros()),
        ),
    ];
    let e = w.apply_actions(&actions).unwrap_err();
    let Error::ActionsNotReady { waiting } = &e else {
        panic!("expected ActionsNotReady, got {e}");
    };
    assert!(
        waiting.contains("'chaser_lvlh' waits for position, velocity"),
        "{waiting}"
    );
    // A bad name inside an action: UnknownName, wrapped with the action's name.
    let e = w
        .apply_actions(&[state(
            "ghost_action",
            "ghost",
            "composite_body",
            Reference::Frame("Earth.inertial".into()),
            full([0.0; 3], [0.0; 3], LeftQuaternion::identity(), [0.0; 3]),
        )])
        .unwrap_err();
    match &e {
        Error::InAction { action, error } => {
            assert_eq!(action, "ghost_action");
            assert!(matches!(**error, Error::UnknownName { .. }), "{error}");
        }
        other => panic!("expected InAction, got {other}"),
    }
    let e = w
        .apply_actions(&[state(
            "nan_action",
            "target",
            "composite_body",
            Reference::Frame("Earth.inertial".into()),
            full(
                [f64::NAN, 0.0, 0.0],
                [0.0; 3],
                LeftQuaternion::identity(),
                [0.0; 3],
            ),
        )])
        .unwrap_err();
    assert!(
        matches!(&e, Error::InAction { error, .. } if matches!(**error, Error::NonFinite { .. })),
        "{e}"
    );
}
