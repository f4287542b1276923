//! A run split into pieces ends bit-identical to one run ("the progress bar
//! changes the result"). `Simulation::run_until` never shortens a step, so any sequence of
//! `run_until` calls followed by `run` takes exactly the steps of one `run`, with the events
//! at the same step ends and the multistep histories restarted at the same places.
//!
//! The property test builds random scenarios (one to three bodies with random mass
//! properties and states, point-mass or no gravity, effector loads switched by events at
//! times on and off the step grid, a docking and an undocking, every integrator including
//! the multistep `abm4` and `beeman`), runs each once whole and once in random pieces, and
//! compares every recorded number and every frame's final state bit for bit.

use dynbody::scenario;
use dynbody::sim::Simulation;
use dynbody::time::duration_from_seconds;
use proptest::prelude::*;

const INTEGRATORS: [&str; 10] = [
    "euler",
    "symplectic_euler",
    "rk2_heun",
    "rk2_midpoint",
    "rk4",
    "rkf45",
    "rkf78",
    "abm4",
    "velocity_verlet",
    "beeman",
];

/// A body's initial position (m), velocity (m/s), angular velocity (rad/s) and mass (kg).
type BodyStart = ([f64; 3], [f64; 3], [f64; 3], f64);

/// One random scenario's free parameters.
#[derive(Debug, Clone)]
struct Case {
    integrator: usize,
    step: f64,
    steps: u32,
    gravity: bool,
    bodies: Vec<BodyStart>,
    event_times: Vec<f64>,
    forces: Vec<[f64; 3]>,
    dock_at: Option<f64>,
    interval_steps: u32,
}

fn case() -> impl Strategy<Value = Case> {
    let body = (
        prop::array::uniform3(-50.0..50.0f64),
        prop::array::uniform3(-1.0..1.0f64),
        prop::array::uniform3(-0.05..0.05f64),
        100.0..2000.0f64,
    );
    (
        0..INTEGRATORS.len(),
        prop::sample::select(vec![0.1, 0.25, 0.5, 1.0]),
        20u32..120,
        any::<bool>(),
        prop::collection::vec(body, 1..=3),
        prop::collection::vec(0.0..1.0f64, 0..6),
        prop::collection::vec(prop::array::uniform3(-5.0..5.0f64), 6),
        prop::option::of(0.1..0.6f64),
        1u32..5,
    )
        .prop_map(
            |(integrator, step, steps, gravity, bodies, event_times, forces, dock_at, interval_steps)| Case {
                integrator,
                step,
                steps,
                gravity,
                bodies,
                event_times,
                forces,
                dock_at,
                interval_steps,
            },
        )
}

/// The scenario text of a case: event times are fractions of the run, so most are off the
/// step grid (they shorten a step, which the split run must do identically).
fn scenario_text(c: &Case) -> String {
    let duration = c.step * f64::from(c.steps);
    let mut text = format!(
        "[simulation]\nduration = {duration}\nstep = {}\nintegrator = \"{}\"\n",
        c.step, INTEGRATORS[c.integrator]
    );
    if c.gravity {
        // A point mass 7000 km away: the bodies move in a curved, non-uniform field.
        text += "gravity = { kind = \"point_mass\", mu = 3.986e14 }\n";
    } else {
        text += "gravity = { kind = \"none\" }\n";
    }
    text += "\n[[frames]]\nname = \"space\"\ninertial = true\n";
    let docking = c.dock_at.is_some() && c.bodies.len() > 1;
    for (k, (position, velocity, ang_vel, mass)) in c.bodies.iter().enumerate() {
        let offset = if c.gravity { 7.0e6 } else { 0.0 };
        // A docking child starts near its parent and nearly co-moving (a docking from far
        // away would set the composite spinning at tens of rad/s, beyond every step here).
        let (position, velocity) = if docking && k == 1 {
            let (p0, v0) = (c.bodies[0].0, c.bodies[0].1);
            (
                &[p0[0] + 1.5, p0[1] - 0.5, p0[2] + 0.2],
                &[
                    v0[0] + 0.01 * velocity[0],
                    v0[1] + 0.01 * velocity[1],
                    v0[2] + 0.01 * velocity[2],
                ],
            )
        } else {
            (position, velocity)
        };
        text += &format!(
            "\n[[bodies]]\nname = \"b{k}\"\nintegration_frame = \"space\"\nmass = {mass}\n\
             center_of_mass = [0.1, -0.2, 0.05]\nprincipal_moments = [{}, {}, {}]\n\
             [[bodies.points]]\nname = \"port\"\nposition = [1.0, 0.5, 0.0]\n\
             \n[[states]]\nbody = \"b{k}\"\nframe = \"composite_body\"\n\
             position = [{}, {}, {}]\nvelocity = [{}, {}, {}]\n\
             attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}\nang_vel = [{}, {}, {}]\n\
             \n[[loads]]\nbody = \"b{k}\"\nname = \"jet\"\ncategory = \"effector\"\n\
             force = [0.0, 0.0, 0.0]\npoint = [0.3, 0.7, -0.2]\n",
            mass * 0.5,
            mass * 0.6,
            mass * 0.9,
            position[0] + offset,
            position[1],
            position[2],
            velocity[0],
            velocity[1] + if c.gravity { 7546.0 } else { 0.0 },
            velocity[2],
            ang_vel[0],
            ang_vel[1],
            ang_vel[2],
        );
    }
    for (k, fraction) in c.event_times.iter().enumerate() {
        let body = k % c.bodies.len();
        let f = c.forces[k % c.forces.len()];
        text += &format!(
            "\n[[events]]\ntime = {}\nset_load = {{ body = \"b{body}\", name = \"jet\", force = [{}, {}, {}] }}\n",
            fraction * duration,
            f[0],
            f[1],
            f[2]
        );
    }
    if let (Some(fraction), true) = (c.dock_at, c.bodies.len() > 1) {
        text += &format!(
            "\n[[events]]\ntime = {}\nattach = {{ child = \"b1\", parent = \"b0\", child_point = \"port\", parent_point = \"port\" }}\n\
             \n[[events]]\ntime = {}\ndetach = {{ child = \"b1\" }}\n",
            fraction * duration,
            (fraction + 0.3) * duration
        );
    }
    text += &format!(
        "\n[recording]\ninterval = {}\nvariables = [\"b0.composite_body.position\", \"b0.composite_body.velocity\", \
         \"b0.composite_body.quaternion\", \"b0.composite_body.ang_vel\", \"b0.port.position\"]\n",
        c.step * f64::from(c.interval_steps)
    );
    text
}

/// Every frame's state relative to its parent, as bits.
fn frame_bits(sim: &Simulation) -> Vec<(String, Vec<u64>)> {
    let frames = sim.world.frames();
    let mut out: Vec<(String, Vec<u64>)> = frames
        .iter()
        .map(|(_, frame)| {
            let name = frame.name();
            let s = frame.state();
            let mut bits: Vec<u64> = s
                .position
                .iter()
                .chain(s.velocity.iter())
                .map(|x| x.to_bits())
                .collect();
            bits.extend(s.attitude().to_scalar_first().iter().map(|x| x.to_bits()));
            bits.extend(s.ang_vel.iter().map(|x| x.to_bits()));
            (name.to_owned(), bits)
        })
        .collect();
    out.sort();
    out
}

fn recording_bits(sim: &Simulation) -> (Vec<u64>, Vec<u64>) {
    (
        sim.recording.times.iter().map(|x| x.to_bits()).collect(),
        sim.recording.values.iter().map(|x| x.to_bits()).collect(),
    )
}

proptest! {
    // A fixed seed: the same 120 cases in every run (CI must not depend on luck).
    #![proptest_config(ProptestConfig {
        cases: 120,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x0d15_b0d7),
        ..ProptestConfig::default()
    })]

    /// Item 3: random scenarios split into random `run_until` pieces (times on and off the
    /// step grid, repeated and decreasing ones included) end bit-identical to one `run()`,
    /// with the same number of steps and the same samples. A random case whose run diverges
    /// (a multistep method at a large step can) must fail the same way split, at the same
    /// step, keeping the same samples.
    #[test]
    fn item3_split_runs_are_bit_identical(c in case(), cuts in prop::collection::vec(0.0..1.2f64, 1..8)) {
        let text = scenario_text(&c);
        let mut whole = scenario::load(&text, "split.toml").expect("scenario builds");
        let whole_result = whole.run();
        let mut pieces = scenario::load(&text, "split.toml").expect("scenario builds");
        let duration = whole.duration.to_seconds();
        let mut pieces_result = Ok(());
        for cut in &cuts {
            let until = duration_from_seconds(cut * duration, "until").expect("finite");
            pieces_result = pieces.run_until(until);
            if pieces_result.is_err() {
                break;
            }
        }
        if pieces_result.is_ok() {
            pieces_result = pieces.run();
        }
        prop_assert_eq!(
            whole_result.as_ref().map_err(ToString::to_string),
            pieces_result.as_ref().map_err(ToString::to_string),
            "{}",
            text
        );
        prop_assert_eq!(pieces.steps_taken, whole.steps_taken, "{}", text);
        prop_assert_eq!(recording_bits(&pieces), recording_bits(&whole), "{}", text);
        prop_assert_eq!(frame_bits(&pieces), frame_bits(&whole), "{}", text);
    }
}

/// The reported case: a run in 100 chunks (the progress bar's) whose chunk ends fall inside
/// steps takes the same steps as one run and ends bit-identical (with `abm4`, whose restarts
/// made the two differ by 9.9 km in a day of LEO).
#[test]
fn item3_progress_bar_chunks_take_the_same_steps() {
    let c = Case {
        integrator: 7, // abm4
        step: 0.3,
        steps: 997,
        gravity: true,
        bodies: vec![([0.0; 3], [0.0; 3], [0.0, 0.0, 0.001], 500.0)],
        event_times: vec![],
        forces: vec![[0.0; 3]; 6],
        dock_at: None,
        interval_steps: 10,
    };
    let text = scenario_text(&c);
    let mut whole = scenario::load(&text, "chunks.toml").expect("builds");
    whole.run().expect("run");
    let mut chunked = scenario::load(&text, "chunks.toml").expect("builds");
    let total = chunked.duration.to_seconds();
    for k in 1..=100 {
        let until = duration_from_seconds(total * f64::from(k) / 100.0, "until").expect("finite");
        chunked.run_until(until).expect("chunk");
    }
    chunked.run().expect("rest");
    assert_eq!(whole.steps_taken, 997);
    assert_eq!(chunked.steps_taken, whole.steps_taken);
    assert_eq!(frame_bits(&chunked), frame_bits(&whole));
    assert_eq!(recording_bits(&chunked), recording_bits(&whole));
}

/// `run_until` of a time inside a step stops at the step end before it (never shortens).
#[test]
fn item3_run_until_stops_at_the_last_step_end_before_the_time() {
    let c = Case {
        integrator: 4,
        step: 0.5,
        steps: 10,
        gravity: false,
        bodies: vec![([0.0; 3], [0.1, 0.0, 0.0], [0.0; 3], 100.0)],
        event_times: vec![],
        forces: vec![[0.0; 3]; 6],
        dock_at: None,
        interval_steps: 1,
    };
    let mut sim = scenario::load(&scenario_text(&c), "until.toml").expect("builds");
    sim.run_until(duration_from_seconds(1.7, "until").expect("finite"))
        .expect("run");
    assert_eq!(sim.world.clock().elapsed_seconds(), 1.5);
    assert_eq!(sim.steps_taken, 3);
    sim.run().expect("rest");
    assert_eq!(sim.world.clock().elapsed_seconds(), 5.0);
    assert_eq!(sim.steps_taken, 10);
}
