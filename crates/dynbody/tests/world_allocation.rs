//! The World's step loop allocates nothing after its first step (the required performance
//! rule): a body in empty space, and a body in the full environment (Earth EGM2008 8×8 in
//! the rotating frame with its gradient, a fixed Moon, gravity-gradient torque, a vehicle
//! point whose accelerations are computed every step).

#[path = "support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations_on_this_thread;

use dynbody::body::{BodyOptions, StateItems};
use dynbody::env::{
    EnvironmentSpec, EphemerisSource, GravityControl, PlanetRotation, PlanetSpec, SphericalHarmonicField,
};
use dynbody::frame::FrameState;
use dynbody::loads::{Load, LoadCategory};
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{LeftQuaternion, Matrix3, Vector3};
use dynbody::time::Duration;
use dynbody::world::World;

fn add_body(w: &mut World, frame: &str) -> dynbody::handles::BodyId {
    let f = w.frame_id(frame).unwrap();
    let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 300.0));
    let core = MassProperties::aligned(500.0, Vector3::new(0.2, 0.0, 0.0), inertia, || "sat".into()).unwrap();
    let b = w.add_body("sat", core, f, BodyOptions::default()).unwrap();
    w.add_mass_point(
        b,
        MassPoint::new("imu", Vector3::new(1.0, 0.5, 0.0), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    w.register_vehicle_point(b, "imu").unwrap();
    let comp = w.body(b).unwrap().composite_body();
    let s = FrameState::new(
        Vector3::new(6.778e6, 0.0, 0.0),
        Vector3::new(0.0, 4761.0, 6010.3),
        LeftQuaternion::identity(),
        Vector3::new(0.01, 0.002, -0.005),
        || "s".into(),
    )
    .unwrap();
    w.set_state(b, StateItems::ALL, &s, comp).unwrap();
    w.propagate_full_state(b).unwrap();
    w.add_load(
        b,
        "thrust",
        LoadCategory::Effector,
        Load::Force(Vector3::new(0.1, 0.0, 0.0)),
    )
    .unwrap();
    b
}

fn count_steps(w: &mut World, steps: usize) -> usize {
    let step = Duration::from_seconds(1.0);
    for _ in 0..3 {
        w.step(step).unwrap();
    }
    let before = allocations_on_this_thread();
    for _ in 0..steps {
        w.step(step).unwrap();
    }
    allocations_on_this_thread() - before
}

#[test]
fn world_steps_allocate_nothing() {
    let mut empty = World::new();
    empty.add_frame("Earth.inertial", None, true).unwrap();
    add_body(&mut empty, "Earth.inertial");
    assert_eq!(count_steps(&mut empty, 50), 0, "empty space");

    let mut w = World::new();
    let mut earth = PlanetSpec::new("Earth");
    earth.field = Some(
        SphericalHarmonicField::builtin("earth_egm2008_36x36")
            .unwrap()
            .unwrap(),
    );
    let mut moon = PlanetSpec::new("Moon");
    moon.rotation = Some(PlanetRotation::None);
    moon.fixed_position = Vector3::new(3.844e8, 0.0, 0.0);
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![earth, moon],
    })
    .unwrap();
    // Recompute the slow Earth-orientation terms every step: that path must not allocate either.
    w.set_orientation_update_interval(0.0).unwrap();
    let b = add_body(&mut w, "Earth.inertial");
    let mut c = GravityControl::new("Earth");
    c.degree = Some(8);
    c.order = Some(8);
    c.gradient = true;
    w.set_gravity_controls(b, vec![c, GravityControl::new("Moon")], true)
        .unwrap();
    assert_eq!(count_steps(&mut w, 50), 0, "environment");

    // The counter sees this thread's allocations (the checks above are not vacuous).
    let before = allocations_on_this_thread();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations_on_this_thread() > before);
    drop(v);
}
