//! scenario entries checked when the scenario is built (items 8, 10, 11), errors
//! located at the entry's line, and the errors of events and triggers that can only be
//! found when they fire naming the entry, its line and the simulation time.

use dynbody::error::Error;
use dynbody::math::{Matrix3, Vector3};
use dynbody::scenario;

/// Two bodies at rest in empty space, 10 s in 1 s steps, `a` with point `port`, `b` with
/// point `dock`; a non-inertial frame `marker`.
const BASE: &str = r#"[simulation]
duration = 10.0
step = 1.0

[[frames]]
name = "space"
inertial = true

[[frames]]
name = "marker"
parent = "space"
position = [5.0, 0.0, 0.0]

[[bodies]]
name = "a"
integration_frame = "space"
mass = 10.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]
  [[bodies.points]]
  name = "port"
  position = [1.0, 0.0, 0.0]

[[bodies]]
name = "b"
integration_frame = "space"
mass = 5.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]
  [[bodies.points]]
  name = "dock"
  position = [-1.0, 0.0, 0.0]

[[states]]
body = "a"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]

[[states]]
body = "b"
frame = "composite_body"
position = [3.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]
"#;

/// `BASE` with `[[events]]` entries at the given times, each with one action (inline table
/// text such as `attach = { ... }`).
fn with_events(events: &[(f64, &str)]) -> String {
    let mut text = BASE.to_string();
    for (time, action) in events {
        text.push_str(&format!("\n[[events]]\ntime = {time:?}\n{action}\n"));
    }
    text
}

/// The 1-based line of the `n`-th (0-based) line of `text` that is exactly `header`.
fn line_of(text: &str, header: &str, n: usize) -> usize {
    text.lines()
        .enumerate()
        .filter(|(_, l)| l.trim() == header)
        .nth(n)
        .map(|(k, _)| k + 1)
        .unwrap_or_else(|| panic!("no {n}-th '{header}'"))
}

/// The located scenario error of `text` (file `bad.toml`).
fn build_error(text: &str) -> (usize, usize, String) {
    match scenario::load(text, "bad.toml") {
        Err(Error::Scenario {
            file,
            line,
            column,
            message,
        }) => {
            assert_eq!(file, "bad.toml");
            (line, column, message)
        }
        Err(other) => panic!("expected a scenario error, got {other:?}"),
        Ok(_) => panic!("expected a scenario error, the scenario built"),
    }
}

/// Asserts that the one event of `action` is refused at build time, located at its
/// `[[events]]` line, with every one of `expected` in the message.
fn assert_event_refused(action: &str, expected: &[&str]) {
    let text = with_events(&[(1.0, action)]);
    let (line, column, message) = build_error(&text);
    assert_eq!(
        (line, column),
        (line_of(&text, "[[events]]", 0), 1),
        "{action}: {message}"
    );
    assert!(message.starts_with("events[0] at t = 1 s: "), "{message}");
    for e in expected {
        assert!(message.contains(e), "expected '{e}' in: {message}");
    }
}

#[test]
fn item8_the_base_scenario_and_valid_events_build_and_run() {
    let text = with_events(&[
        (
            1.0,
            r#"attach = { child = "b", parent = "a", child_point = "dock", parent_point = "port" }"#,
        ),
        (2.0, r#"detach = { child = "b", parent = "a" }"#),
        (3.0, r#"attach_to_frame = { body = "b", frame = "marker" }"#),
        (4.0, r#"detach_from_frame = { body = "b" }"#),
        (
            5.0,
            r#"set_state = { body = "a", frame = "a.port", velocity = [0.0, 1.0, 0.0] }"#,
        ),
        (
            6.0,
            r#"initialize = { body = "b", reference = "a.port", position = [1.0, 0.0, 0.0], velocity = [0.0, 0.0, 0.0] }"#,
        ),
    ]);
    let mut sim = scenario::load(&text, "ok.toml").unwrap();
    sim.run().unwrap();
    assert_eq!(sim.world.clock().elapsed_seconds(), 10.0);
}

#[test]
fn item8_attach_to_itself_is_rejected_at_build_time() {
    assert_event_refused(
        r#"attach = { child = "b", parent = "b", child_point = "dock", parent_point = "dock" }"#,
        &["body 'b' cannot be attached to itself"],
    );
}

#[test]
fn item8_attach_at_unknown_points_is_rejected_at_build_time() {
    assert_event_refused(
        r#"attach = { child = "b", parent = "a", child_point = "nose", parent_point = "port" }"#,
        &["'b'", "no mass point 'nose'"],
    );
    assert_event_refused(
        r#"attach = { child = "b", parent = "a", child_point = "dock", parent_point = "tail" }"#,
        &["'a'", "no mass point 'tail'"],
    );
    // The same in a trigger's action.
    let text = format!(
        "{BASE}\n[[triggers]]\nname = \"dock\"\nwhen = {{ frame = \"b.dock\", reference = \"a.port\", below = 0.5 }}\nthen = {{ attach = {{ child = \"b\", parent = \"a\", child_point = \"nose\", parent_point = \"port\" }} }}\n"
    );
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[triggers]]", 0), "{message}");
    assert!(
        message.starts_with("triggers[0] 'dock': ") && message.contains("no mass point 'nose'"),
        "{message}"
    );
}

#[test]
fn item8_detach_from_itself_is_rejected_at_build_time() {
    assert_event_refused(
        r#"detach = { child = "b", parent = "b" }"#,
        &["body 'b' cannot be detached from itself"],
    );
}

#[test]
fn item8_switch_frame_to_a_frame_that_is_not_inertial_is_rejected_at_build_time() {
    assert_event_refused(
        r#"switch_frame = { body = "b", frame = "a.structure" }"#,
        &[
            "frame 'a.structure' is not inertial",
            "integration frame of body 'b'",
        ],
    );
    assert_event_refused(
        r#"switch_frame = { body = "b", frame = "marker" }"#,
        &["frame 'marker' is not inertial"],
    );
    assert_event_refused(
        r#"switch_frame = { body = "b", frame = "nowhere" }"#,
        &["unknown frame 'nowhere'"],
    );
}

#[test]
fn item8_attach_to_a_frame_of_the_body_itself_is_rejected_at_build_time() {
    assert_event_refused(
        r#"attach_to_frame = { body = "b", frame = "b.dock" }"#,
        &["body 'b' cannot be held to frame 'b.dock'", "own frame 'b.dock'"],
    );
    // The held frame must be a body frame.
    assert_event_refused(
        r#"attach_to_frame = { body = "b", frame = "marker", body_frame = "space" }"#,
        &["frame 'space' is not a body frame"],
    );
}

#[test]
fn item8_set_state_of_a_frame_that_is_not_a_body_frame_is_rejected_at_build_time() {
    assert_event_refused(
        r#"set_state = { body = "b", frame = "marker", position = [0.0, 0.0, 0.0] }"#,
        &["frame 'marker' is not a body frame"],
    );
    assert_event_refused(
        r#"set_state = { body = "b", frame = "nose", position = [0.0, 0.0, 0.0] }"#,
        &["body 'b' has no frame 'nose'"],
    );
}

#[test]
fn item8_initialize_events_are_checked_at_build_time() {
    let init = |rest: &str| format!("initialize = {{ body = \"b\", {rest} }}");
    let pv = "position = [1.0, 0.0, 0.0], velocity = [0.0, 0.0, 0.0]";
    assert_event_refused(
        &init(&format!("reference = \"nowhere\", {pv}")),
        &["unknown frame 'nowhere'"],
    );
    assert_event_refused(
        &init(&format!("reference = \"b.dock\", {pv}")),
        &["the reference 'b.dock' is a frame of body 'b' itself"],
    );
    assert_event_refused(
        &init(&format!("frame = \"nose\", reference = \"space\", {pv}")),
        &["body 'b' has no frame 'nose'"],
    );
    assert_event_refused(
        &init(&format!("lvlh = {{ vehicle = \"b\", planet = \"Earth\" }}, {pv}")),
        &["body 'b' can set only its attitude and rate (attitude, ang_vel or both) relative to its own LVLH or NED frame"],
    );
    assert_event_refused(
        &init(&format!("lvlh = {{ vehicle = \"a\", planet = \"Earth\" }}, {pv}")),
        &["need an [environment]"],
    );
    assert_event_refused(
        &init(&format!(
            "lvlh = {{ vehicle = \"nobody\", planet = \"Earth\" }}, {pv}"
        )),
        &["unknown body 'nobody'"],
    );
}

#[test]
fn item8_unknown_names_in_other_actions_are_rejected_at_build_time() {
    assert_event_refused(
        r#"set_mass = { body = "c", mass = 1.0, center_of_mass = [0.0, 0.0, 0.0], principal_moments = [1.0, 1.0, 1.0] }"#,
        &["unknown body 'c'"],
    );
    assert_event_refused(
        r#"set_load = { body = "a", name = "jet", force = [1.0, 0.0, 0.0] }"#,
        &["unknown load 'a.jet'"],
    );
    assert_event_refused(r#"detach_from_frame = { body = "c" }"#, &["unknown body 'c'"]);
    assert_event_refused(r#"detach = { child = "b", parent = "c" }"#, &["unknown body 'c'"]);
}

#[test]
fn item8_a_trigger_comparing_a_frame_with_itself_is_rejected_at_build_time() {
    let text = format!(
        "{BASE}\n[[triggers]]\nwhen = {{ frame = \"b.dock\", reference = \"b.dock\", below = 0.5 }}\nthen = {{ detach = {{ child = \"b\" }} }}\n"
    );
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[triggers]]", 0), "{message}");
    assert!(
        message.starts_with("triggers[0] 'triggers[0]': ") && message.contains("to itself"),
        "{message}"
    );
    // A name with a control character.
    let text = text.replace("[[triggers]]\n", "[[triggers]]\nname = \"dock\\u0000\"\n");
    let (_, _, message) = build_error(&text);
    assert!(message.contains("invalid trigger name 'dock\\u{0}'"), "{message}");
}

#[test]
fn item8_an_event_that_fails_when_it_fires_names_the_event_its_line_and_the_time() {
    // `b` is not attached at 2 s: only the run can tell.
    let text = with_events(&[
        (
            1.0,
            r#"set_state = { body = "b", frame = "composite_body", velocity = [0.0, 0.0, 0.0] }"#,
        ),
        (2.0, r#"detach = { child = "b" }"#),
    ]);
    let mut sim = scenario::load(&text, "late.toml").unwrap();
    let err = sim.run().unwrap_err();
    let line = line_of(&text, "[[events]]", 1);
    match &err {
        Error::InEvent {
            file,
            kind,
            index,
            line: l,
            time,
            source,
        } => {
            assert_eq!(
                (file.as_str(), *kind, *index, *l, *time),
                ("late.toml", "events", 1, line, 2.0)
            );
            assert!(matches!(**source, Error::NotAttached { .. }), "{source:?}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        err.to_string(),
        format!(
            "late.toml:{line}: events[1] at t = 2 s: cannot detach body 'b': it is not attached to a parent"
        )
    );
    // The run stopped after the step that reached the event.
    assert_eq!(sim.world.clock().elapsed_seconds(), 2.0);
}

#[test]
fn item8_events_keep_their_entry_when_sorted_by_time() {
    // The failing event is listed first but happens last.
    let text = with_events(&[
        (5.0, r#"detach = { child = "b" }"#),
        (
            1.0,
            r#"set_state = { body = "b", frame = "composite_body", velocity = [0.0, 0.0, 0.0] }"#,
        ),
    ]);
    let mut sim = scenario::load(&text, "late.toml").unwrap();
    let err = sim.run().unwrap_err();
    let line = line_of(&text, "[[events]]", 0);
    assert!(
        matches!(&err, Error::InEvent { kind: "events", index: 0, line: l, time, .. } if *l == line && *time == 5.0),
        "{err:?}"
    );
}

#[test]
fn item8_a_trigger_that_fails_when_it_fires_names_the_trigger_its_line_and_the_time() {
    // `b` (3 m from `a`, at rest) is within 10 m after the first step; it is not attached.
    let text = format!(
        "{BASE}\n[[triggers]]\nname = \"release\"\nwhen = {{ frame = \"b.composite_body\", reference = \"a.composite_body\", below = 10.0 }}\nthen = {{ detach = {{ child = \"b\" }} }}\n"
    );
    let mut sim = scenario::load(&text, "t.toml").unwrap();
    let err = sim.run().unwrap_err();
    let line = line_of(&text, "[[triggers]]", 0);
    assert!(
        matches!(&err, Error::InEvent { kind: "triggers", index: 0, line: l, time, source, .. }
            if *l == line && *time == 1.0 && matches!(**source, Error::NotAttached { .. })),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .starts_with(&format!("t.toml:{line}: triggers[0] at t = 1 s: cannot detach")),
        "{err}"
    );
}

#[test]
fn item8_an_event_of_a_simulation_built_in_code_is_named_by_its_position() {
    let mut world = dynbody::world::World::new();
    let space = world.add_frame("space", None, true).unwrap();
    let core = dynbody::mass::MassProperties::new(
        1.0,
        Vector3::zeros(),
        Matrix3::identity(),
        dynbody::math::InertiaTensor::new(Matrix3::identity(), || "b".into()).unwrap(),
        || "b".into(),
    )
    .unwrap();
    let b = world.add_body("b", core, space, Default::default()).unwrap();
    let second = dynbody::time::duration_from_seconds(1.0, "t").unwrap();
    // At the start (before a step, which would need a state).
    let events = vec![(
        dynbody::time::Duration::ZERO,
        dynbody::sim::Event::Detach {
            child: b,
            parent: None,
        },
    )];
    let mut sim = dynbody::sim::Simulation::new(world, second, second, events, None, Vec::new());
    let err = sim.run().unwrap_err();
    assert_eq!(
        err.to_string(),
        "events[0] at t = 0 s: cannot detach body 'b': it is not attached to a parent"
    );
}

#[test]
fn item8_errors_of_other_entries_are_located_at_the_entry() {
    // A body with an unknown integration frame: the [[bodies]] line.
    let text = BASE.replacen(
        "integration_frame = \"space\"\nmass = 5.0",
        "integration_frame = \"nowhere\"\nmass = 5.0",
        1,
    );
    let (line, column, message) = build_error(&text);
    assert_eq!((line, column), (line_of(&text, "[[bodies]]", 1), 1), "{message}");
    assert!(
        message.contains("bodies[1] 'b'") && message.contains("unknown frame 'nowhere'"),
        "{message}"
    );
    // A point: its [[bodies.points]] line (column 3: it is indented).
    let text = BASE.replacen(
        "position = [-1.0, 0.0, 0.0]",
        "position = [-1.0, 0.0, 0.0]\n  orientation = { quaternion = [2.0, 0.0, 0.0, 0.0] }",
        1,
    );
    let (line, column, message) = build_error(&text);
    assert_eq!(
        (line, column),
        (line_of(&text, "[[bodies.points]]", 1), 3),
        "{message}"
    );
    assert!(
        message.contains("bodies[1] 'b' points[0] 'dock'") && message.contains("not a unit quaternion"),
        "{message}"
    );
    // A state and a frame.
    let text = BASE.replacen(
        "body = \"b\"\nframe = \"composite_body\"",
        "body = \"b\"\nframe = \"nose\"",
        1,
    );
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[states]]", 1), "{message}");
    let text = BASE.replacen("parent = \"space\"", "parent = \"spaec\"", 1);
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[frames]]", 1), "{message}");
    // A load.
    let text = format!(
        "{BASE}\n[[loads]]\nbody = \"c\"\nname = \"jet\"\ncategory = \"effector\"\nforce = [1.0, 0.0, 0.0]\n"
    );
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[loads]]", 0), "{message}");
    // An initializer whose reference never gets a state: its [[initializers]] line.
    let text = format!(
        "{BASE}\n[[frames]]\nname = \"lonely\"\n\n[[initializers]]\nname = \"x\"\nbody = \"b\"\nreference = \"lonely\"\nposition = [0.0, 0.0, 0.0]\nvelocity = [0.0, 0.0, 0.0]\n"
    );
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[initializers]]", 0), "{message}");
    assert!(message.contains("body action 'x'"), "{message}");
    // A recording variable: its string in the list; a setting: its value.
    let text = format!("{BASE}\n[recording]\ninterval = 1.0\nvariables = [\n  \"a.structure.position\",\n  \"a.nose.position\",\n]\n");
    let (line, column, message) = build_error(&text);
    let expected = text.lines().position(|l| l.contains("a.nose")).unwrap() + 1;
    assert_eq!((line, column), (expected, 3), "{message}");
    let text = BASE.replace("step = 1.0", "step = -1.0");
    let (line, column, message) = build_error(&text);
    assert_eq!((line, column), (3, 8), "{message}");
}

#[test]
fn item10_scenario_integrator_names_ignore_case_and_unknown_ones_are_listed() {
    let text = BASE.replace("step = 1.0\n", "step = 1.0\nintegrator = \"RK4\"\n");
    let sim = scenario::load(&text, "ok.toml").unwrap();
    assert_eq!(sim.world.integrator(), dynbody::integ::IntegratorKind::Rk4);
    let text = BASE.replace("step = 1.0\n", "step = 1.0\nintegrator = \"RK5\"\n");
    let (_, _, message) = build_error(&text);
    assert!(
        message.contains("unknown integrator 'RK5' (expected one of euler, symplectic_euler, rk2_heun"),
        "{message}"
    );
}

#[test]
fn item10_a_scenario_file_that_is_not_utf8_names_the_place_of_the_first_invalid_byte() {
    let dir = std::env::temp_dir().join(format!("dynbody-item10-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("latin1.toml");
    let mut bytes = b"[simulation]\nduration = 1.0\nstep = 0.1\n# fin de la pi".to_vec();
    bytes.extend_from_slice(&[0xE8, b'c', b'e', b'\n']);
    std::fs::write(&path, &bytes).unwrap();
    let source = path.display().to_string();
    let err = scenario::read_file(&path, &source).unwrap_err();
    assert!(
        matches!(&err, Error::Scenario { file, line: 4, column: 15, message }
            if *file == source && message.contains("byte 0xE8 at byte offset 53")),
        "{err:?}"
    );
    let err = scenario::read_file(&dir.join("missing.toml"), "missing.toml").unwrap_err();
    assert!(
        err.to_string()
            .starts_with("missing.toml:0:0: cannot read the file"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn item11_a_point_mass_gravity_needs_a_positive_mu() {
    for mu in ["-1.0", "0.0", "nan", "-inf"] {
        let text = BASE.replace(
            "step = 1.0\n",
            &format!("step = 1.0\ngravity = {{ kind = \"point_mass\", mu = {mu} }}\n"),
        );
        let (line, column, message) = build_error(&text);
        // Located at the gravity table's value.
        assert_eq!((line, column), (4, 11), "{mu}: {message}");
        assert!(message.starts_with("simulation.gravity: "), "{mu}: {message}");
        assert!(
            message.contains("mu") || message.contains("NaN"),
            "{mu}: {message}"
        );
    }
    let mut world = dynbody::world::World::new();
    for mu in [-1.0, 0.0, f64::NAN] {
        assert!(world
            .set_gravity(dynbody::dynamics::GravityField::PointMass { mu })
            .is_err());
    }
    world
        .set_gravity(dynbody::dynamics::GravityField::PointMass { mu: 3.986e14 })
        .unwrap();
}

#[test]
fn item11_names_with_control_characters_are_rejected() {
    let mut world = dynbody::world::World::new();
    for bad in ["a\0b", "a\nb", "tab\there", "del\u{7f}", "c1\u{85}"] {
        let err = world.add_frame(bad, None, true).unwrap_err();
        assert!(matches!(err, Error::InvalidName { kind: "frame", .. }), "{err:?}");
        assert!(err.to_string().contains("no control characters"), "{err}");
    }
    let err = world.add_frame("a\0b", None, true).unwrap_err();
    assert!(
        err.to_string().starts_with("invalid frame name 'a\\u{0}b'"),
        "{err}"
    );
    assert!(world.frames().is_empty());
    // Bodies, points, loads; non-ASCII names without control characters are fine.
    let space = world.add_frame("espace é", None, true).unwrap();
    let core = dynbody::mass::MassProperties::new(
        1.0,
        Vector3::zeros(),
        Matrix3::identity(),
        dynbody::math::InertiaTensor::new(Matrix3::identity(), || "b".into()).unwrap(),
        || "b".into(),
    )
    .unwrap();
    let err = world
        .add_body("b\r", core, space, Default::default())
        .unwrap_err();
    assert!(matches!(err, Error::InvalidName { kind: "body", .. }), "{err:?}");
    let b = world.add_body("b", core, space, Default::default()).unwrap();
    let err = dynbody::mass::MassPoint::new("p\0", Vector3::zeros(), Matrix3::identity()).unwrap_err();
    assert!(
        matches!(
            err,
            Error::InvalidName {
                kind: "mass point",
                ..
            }
        ),
        "{err:?}"
    );
    let err = world
        .add_load(
            b,
            "jet\0",
            dynbody::loads::LoadCategory::Effector,
            dynbody::loads::Load::Force(Vector3::zeros()),
        )
        .unwrap_err();
    assert!(matches!(err, Error::InvalidName { kind: "load", .. }), "{err:?}");
    let mut mass = dynbody::mass::MassTree::new();
    assert!(matches!(
        mass.add_body("m\u{1b}", core),
        Err(Error::InvalidName {
            kind: "mass body",
            ..
        })
    ));
    // In a scenario: a frame name with NUL (a TOML escape) is refused at its entry.
    let text = BASE.replacen("name = \"marker\"", "name = \"mark\\u0000er\"", 1);
    let (line, _, message) = build_error(&text);
    assert_eq!(line, line_of(&text, "[[frames]]", 1), "{message}");
    assert!(message.contains("invalid frame name 'mark\\u{0}er'"), "{message}");
}
