//! The environment in the World (spec §3.1.1.3, §3.1.1.11, §4.1.1, §4.2.1):
//! planetary frames, apparent gravity in moving integration frames, per-body gravity
//! controls, harmonics in the planet-fixed frame, gravity-gradient torque, the
//! distance-triggered frame switch, and the rules of bad input.

use dynbody::body::{BodyOptions, StateItems};
use dynbody::env::{
    EnvironmentSpec, EphemerisSource, GravityControl, PlanetRotation, PlanetSpec, SphericalHarmonicField,
};
use dynbody::frame::FrameState;
use dynbody::handles::BodyId;
use dynbody::mass::MassProperties;
use dynbody::math::{InertiaTensor, LeftQuaternion, Matrix3, Vector3};
use dynbody::sim::{FrameSwitchTrigger, Simulation, SwitchSense};
use dynbody::time::Duration;
use dynbody::world::World;
use dynbody::Error;

const MU_EARTH: f64 = 3.986004418e14;
const MU_MOON: f64 = 4.9028e12;
const MOON_AT: [f64; 3] = [3.844e8, 0.0, 0.0];

/// Earth at the origin and the Moon 384,400 km away on x, both fixed (no ephemeris).
fn earth_moon_fixed() -> World {
    let mut w = World::new();
    let mut earth = PlanetSpec::new("Earth");
    earth.mu = Some(MU_EARTH);
    earth.rotation = Some(PlanetRotation::None);
    let mut moon = PlanetSpec::new("Moon");
    moon.mu = Some(MU_MOON);
    moon.rotation = Some(PlanetRotation::None);
    moon.fixed_position = Vector3::from(MOON_AT);
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![earth, moon],
    })
    .unwrap();
    w
}

fn add_body(w: &mut World, name: &str, frame: &str, inertia: Matrix3, com: Vector3) -> BodyId {
    let f = w.frame_id(frame).unwrap();
    let inertia = InertiaTensor::new(inertia, || "inertia".into()).unwrap();
    let core = MassProperties::new(100.0, com, Matrix3::identity(), inertia, || name.into()).unwrap();
    w.add_body(name, core, f, BodyOptions::default()).unwrap()
}

fn set_state(w: &mut World, b: BodyId, r: Vector3, v: Vector3, q: LeftQuaternion, omega: Vector3) {
    let name = w.body(b).unwrap().name().to_string();
    let comp = w.frame_id(&format!("{name}.composite_body")).unwrap();
    let mut s = FrameState::identity();
    s.position = r;
    s.velocity = v;
    s.set_attitude(q);
    s.ang_vel = omega;
    w.set_state(b, StateItems::ALL, &s, comp).unwrap();
    w.propagate_state(b).unwrap();
}

fn point_mass(mu: f64, r: &Vector3) -> Vector3 {
    -r * (mu / r.norm().powi(3))
}

/// The planetary frames exist with the documented names and parents, and fixed planets sit
/// where they were put.
#[test]
fn fixed_mode_creates_the_planetary_frames() {
    let w = earth_moon_fixed();
    let root = w.frame_id("SSB.inertial").unwrap();
    for name in ["Earth.inertial", "Moon.inertial"] {
        let f = w.frame_id(name).unwrap();
        assert_eq!(w.frames().get(f).unwrap().parent(), Some(root));
        assert!(w.frames().get(f).unwrap().is_inertial());
    }
    assert!(
        w.frame_id("Earth.pfix").is_err(),
        "rotation none: no planet-fixed frame"
    );
    let s = w
        .relative_state(
            w.frame_id("Moon.inertial").unwrap(),
            w.frame_id("Earth.inertial").unwrap(),
        )
        .unwrap();
    assert_eq!(s.position, Vector3::from(MOON_AT));
}

/// The apparent acceleration in Earth.inertial and in Moon.inertial equals the independent
/// sum Σ a_s(r) − Σ_{s ≠ origin} a_s(origin). Both sides do the same few flops in different
/// order: 1e-15 relative of the largest term (|a_E| ≈ 8 m/s² in LEO).
#[test]
fn apparent_gravity_subtracts_the_origin_acceleration() {
    let mut w = earth_moon_fixed();
    let moon = Vector3::from(MOON_AT);
    let r = Vector3::new(6.0e6, 2.5e6, -1.5e6);
    for frame in ["Earth.inertial", "Moon.inertial"] {
        let b = add_body(
            &mut w,
            &format!("probe_{}", &frame[..4]),
            frame,
            Matrix3::identity() * 10.0,
            Vector3::zeros(),
        );
        set_state(
            &mut w,
            b,
            r,
            Vector3::zeros(),
            LeftQuaternion::identity(),
            Vector3::zeros(),
        );
        w.set_gravity_controls(
            b,
            vec![GravityControl::new("Earth"), GravityControl::new("Moon")],
            false,
        )
        .unwrap();
        let (a, _) = w.gravity_at_center_of_mass(b).unwrap();
        let expected = if frame == "Earth.inertial" {
            // Body at r from the Earth; the Earth falls toward the Moon.
            point_mass(MU_EARTH, &r) + point_mass(MU_MOON, &(r - moon)) - point_mass(MU_MOON, &(-moon))
        } else {
            // Body at r from the Moon; the Moon falls toward the Earth.
            point_mass(MU_EARTH, &(r + moon)) + point_mass(MU_MOON, &r) - point_mass(MU_EARTH, &moon)
        };
        let scale = point_mass(MU_EARTH.max(MU_MOON), &r).norm();
        assert!(
            (a - expected).norm() < 1e-15 * scale,
            "{frame}: {a} vs {expected}"
        );
    }
}

/// An inactive source acts nowhere: neither on the body nor on the frame's origin.
#[test]
fn inactive_sources_are_ignored_everywhere() {
    let mut w = earth_moon_fixed();
    let b = add_body(
        &mut w,
        "probe",
        "Earth.inertial",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    let r = Vector3::new(7.0e6, 0.0, 0.0);
    set_state(
        &mut w,
        b,
        r,
        Vector3::zeros(),
        LeftQuaternion::identity(),
        Vector3::zeros(),
    );
    let mut moon = GravityControl::new("Moon");
    moon.active = false;
    w.set_gravity_controls(b, vec![GravityControl::new("Earth"), moon], false)
        .unwrap();
    let (a, _) = w.gravity_at_center_of_mass(b).unwrap();
    assert_eq!(a, point_mass(MU_EARTH, &r));
    // Switched on during a run (set_gravity_control replaces one source).
    w.set_gravity_control(b, GravityControl::new("Moon")).unwrap();
    let (a2, _) = w.gravity_at_center_of_mass(b).unwrap();
    assert!(a2 != a);
    assert_eq!(w.gravity_controls(b).unwrap().controls().len(), 2);
}

/// A spherical-harmonic source is evaluated in the planet-fixed frame: the engine's
/// acceleration equals Tᵀ·field(T·r) with T the Earth.pfix attitude read back from the frame
/// tree (same arithmetic: 1e-15 relative), differs from the point mass by the J2 order
/// (1e-3), and degree 0 (or `spherical`) is the point mass.
#[test]
fn harmonics_are_evaluated_in_the_planet_fixed_frame() {
    let mut w = World::new();
    w.set_epoch(dynbody::time::parse_epoch("2026-01-01T00:00:00 UTC").unwrap())
        .unwrap();
    let field = SphericalHarmonicField::builtin("earth_egm2008_36x36")
        .unwrap()
        .unwrap();
    let mut earth = PlanetSpec::new("Earth");
    earth.field = Some(field.clone());
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![earth],
    })
    .unwrap();
    let b = add_body(
        &mut w,
        "sat",
        "Earth.inertial",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    let r = Vector3::new(4.0e6, -3.0e6, 4.5e6);
    set_state(
        &mut w,
        b,
        r,
        Vector3::zeros(),
        LeftQuaternion::identity(),
        Vector3::zeros(),
    );
    let mut c = GravityControl::new("Earth");
    c.degree = Some(8);
    c.order = Some(8);
    c.gradient = true;
    w.set_gravity_controls(b, vec![c.clone()], false).unwrap();
    let (a, g) = w.gravity_at_center_of_mass(b).unwrap();
    let pfix = w.frame_id("Earth.pfix").unwrap();
    let t = *w
        .relative_state(pfix, w.frame_id("Earth.inertial").unwrap())
        .unwrap()
        .matrix();
    let sample = field.evaluate(&(t * r), 8, 8, true).unwrap();
    let expected = t.transpose() * sample.acceleration;
    assert!((a - expected).norm() < 1e-15 * a.norm(), "{a} vs {expected}");
    let expected_g = t.transpose() * sample.gradient.unwrap() * t;
    assert!((g - expected_g).amax() < 1e-15 * g.amax());
    assert!(
        (g - g.transpose()).amax() < 1e-15 * g.amax(),
        "gradient symmetric"
    );
    let pm = point_mass(field.mu(), &r);
    let relative = (a - pm).norm() / pm.norm();
    assert!(
        relative > 1e-4 && relative < 3e-3,
        "J2-order difference, got {relative}"
    );
    c.spherical = true;
    w.set_gravity_control(b, c).unwrap();
    let (a0, _) = w.gravity_at_center_of_mass(b).unwrap();
    assert!((a0 - pm).norm() < 1e-15 * pm.norm());
}

/// Gravity-gradient torque: the angular acceleration the step computes for a body in a
/// point-mass field equals I⁻¹(3μ/r³ r̂ × I r̂ − ω × I ω) at the committed state, with r̂ in
/// body axes (independent formula; 1e-12 relative from the different evaluation order and
/// the inverse), and it is absent when switched off.
#[test]
fn gravity_gradient_torque_drives_the_attitude() {
    let mut w = World::new();
    let mut earth = PlanetSpec::new("Earth");
    earth.mu = Some(MU_EARTH);
    earth.rotation = Some(PlanetRotation::None);
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![earth],
    })
    .unwrap();
    let inertia = Matrix3::new(400.0, 12.0, -7.0, 12.0, 2500.0, 30.0, -7.0, 30.0, 2600.0);
    let b = add_body(
        &mut w,
        "bar",
        "Earth.inertial",
        inertia,
        Vector3::new(0.5, 0.1, 0.0),
    );
    let r = Vector3::new(6.9e6, 1.0e5, -2.0e5);
    let v = Vector3::new(0.0, 7600.0, 0.0);
    let q = LeftQuaternion::from_axis_angle(Vector3::new(1.0, 2.0, 3.0), 0.7, || "q".into()).unwrap();
    set_state(&mut w, b, r, v, q, Vector3::new(0.001, -0.002, 0.0005));
    let mut c = GravityControl::new("Earth");
    c.gradient = true;
    w.set_gravity_controls(b, vec![c], true).unwrap();
    let comp = w.frame_id("bar.composite_body").unwrap();
    // Point derivatives of the composite frame are computed for flagged bodies; use a
    // vehicle point at the CoM instead of changing options.
    w.step(Duration::from_seconds(1.0)).unwrap();
    let s = *w.frames().get(comp).unwrap().state();
    let t = *s.matrix();
    let u = t * s.position.normalize();
    let torque = u.cross(&(inertia * u)) * (3.0 * MU_EARTH / s.position.norm().powi(3));
    let omega = s.ang_vel;
    let expected = inertia.try_inverse().unwrap() * (torque - omega.cross(&(inertia * omega)));
    let (accel, _) = w.gravity_at_center_of_mass(b).unwrap();
    assert!((accel - point_mass(MU_EARTH, &s.position)).norm() < 1e-15 * accel.norm());
    // The rate change over the step matches the analytic angular acceleration to first order.
    let mut w2 = w.clone();
    w2.step(Duration::from_seconds(1e-3)).unwrap();
    let s2 = *w2.frames().get(comp).unwrap().state();
    let rate = (s2.ang_vel - s.ang_vel) / 1e-3;
    // Forward difference over h = 1e-3 s: error ~ h/2·|ω̈| ≈ 5e-4·|ω|·|ω̇| ≈ 1e-12 rad/s²
    // beside |ω̇| ≈ 1e-7: 1e-4 relative.
    assert!(
        (rate - expected).norm() < 1e-4 * expected.norm(),
        "{rate} vs {expected}"
    );
    // Without the torque only the Euler term remains.
    w.set_gravity_gradient_torque(b, false).unwrap();
    let mut w3 = w.clone();
    let s = *w3.frames().get(comp).unwrap().state();
    w3.step(Duration::from_seconds(1e-3)).unwrap();
    let s3 = *w3.frames().get(comp).unwrap().state();
    let rate = (s3.ang_vel - s.ang_vel) / 1e-3;
    let euler_only = inertia.try_inverse().unwrap() * (-s.ang_vel.cross(&(inertia * s.ang_vel)));
    assert!((rate - euler_only).norm() < 1e-4 * euler_only.norm());
}

/// A distance-triggered switch fires once, at the end of the first step inside the
/// distance, and keeps the state relative to the common parent.
#[test]
fn frame_switch_trigger_fires_on_approach() {
    let mut w = earth_moon_fixed();
    let b = add_body(
        &mut w,
        "probe",
        "Earth.inertial",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    // 70,000 km from the Moon, moving toward it at 2 km/s: within 66,100 km after ~1950 s.
    let r = Vector3::from(MOON_AT) - Vector3::new(7.0e7, 0.0, 0.0);
    set_state(
        &mut w,
        b,
        r,
        Vector3::new(2000.0, 0.0, 0.0),
        LeftQuaternion::identity(),
        Vector3::zeros(),
    );
    w.set_gravity_controls(
        b,
        vec![GravityControl::new("Earth"), GravityControl::new("Moon")],
        false,
    )
    .unwrap();
    let moon = w.frame_id("Moon.inertial").unwrap();
    let mut sim = Simulation::new(
        w,
        Duration::from_seconds(10.0),
        Duration::from_seconds(3000.0),
        Vec::new(),
        None,
        Vec::new(),
    );
    sim.frame_switches.push(FrameSwitchTrigger {
        body: b,
        frame: moon,
        reference: moon,
        distance: 6.61e7,
        sense: SwitchSense::Approach,
        fired_at: None,
    });
    sim.run_until(Duration::from_seconds(1000.0)).unwrap();
    assert_eq!(sim.frame_switches[0].fired_at, None);
    sim.run().unwrap();
    let fired = sim.frame_switches[0].fired_at.unwrap();
    assert_eq!(sim.world.body(b).unwrap().integration_frame(), moon);
    assert!(fired > 1900.0 && fired < 2100.0, "fired at {fired}");
    assert_eq!(fired % 10.0, 0.0, "on a step boundary");
}

/// Bad input: every rule gives a typed error naming the object, and changes nothing.
#[test]
fn bad_gravity_input_is_rejected_and_changes_nothing() {
    let mut w = earth_moon_fixed();
    let b = add_body(
        &mut w,
        "probe",
        "Earth.inertial",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    w.set_gravity_controls(b, vec![GravityControl::new("Earth")], false)
        .unwrap();
    let before = w.gravity_controls(b).unwrap().clone();
    let e = w
        .set_gravity_controls(b, vec![GravityControl::new("Mars")], false)
        .unwrap_err();
    assert!(
        matches!(e, Error::UnknownName { .. }) && e.to_string().contains("Mars"),
        "{e}"
    );
    let mut deep = GravityControl::new("Earth");
    deep.degree = Some(4);
    let e = w.set_gravity_controls(b, vec![deep], false).unwrap_err();
    assert!(e.to_string().contains("needs a spherical-harmonic field"), "{e}");
    let e = w
        .set_gravity_controls(
            b,
            vec![GravityControl::new("Earth"), GravityControl::new("Earth")],
            false,
        )
        .unwrap_err();
    assert!(e.to_string().contains("only once"), "{e}");
    let e = w
        .set_gravity_controls(b, vec![GravityControl::new("Earth")], true)
        .unwrap_err();
    assert!(e.to_string().contains("gradient = true"), "{e}");
    assert_eq!(w.gravity_controls(b).unwrap(), &before);
    // A second environment.
    let frames_before = w.frames().len();
    let e = w
        .set_environment(EnvironmentSpec {
            ephemeris: EphemerisSource::Fixed,
            planets: vec![PlanetSpec::new("Earth")],
        })
        .unwrap_err();
    assert!(e.to_string().contains("already has one"), "{e}");
    assert_eq!(w.frames().len(), frames_before);
    // Non-finite and non-positive GM; duplicate planets; unknown name without GM.
    let mut w = World::new();
    let mut bad = PlanetSpec::new("Earth");
    bad.mu = Some(f64::NAN);
    assert!(matches!(
        w.set_environment(EnvironmentSpec {
            ephemeris: EphemerisSource::Fixed,
            planets: vec![bad]
        }),
        Err(Error::NonFinite { .. })
    ));
    let e = w
        .set_environment(EnvironmentSpec {
            ephemeris: EphemerisSource::Fixed,
            planets: vec![PlanetSpec::new("Vulcan")],
        })
        .unwrap_err();
    assert!(
        e.to_string().contains("Vulcan") && e.to_string().contains("mu"),
        "{e}"
    );
    let e = w
        .set_environment(EnvironmentSpec {
            ephemeris: EphemerisSource::Fixed,
            planets: vec![PlanetSpec::new("Earth"), PlanetSpec::new("Earth")],
        })
        .unwrap_err();
    assert!(matches!(e, Error::DuplicateName { .. }), "{e}");
    assert_eq!(w.frames().len(), 0, "nothing was created");
    // Controls without an environment.
    let mut w = World::new();
    w.add_frame("inertial", None, true).unwrap();
    let b = add_body(
        &mut w,
        "lonely",
        "inertial",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    let e = w
        .set_gravity_controls(b, vec![GravityControl::new("Earth")], false)
        .unwrap_err();
    assert!(e.to_string().contains("need an environment"), "{e}");
}

/// A body whose integration frame is not connected to the environment cannot feel its
/// planets: the step says so rather than silently ignoring the controls.
#[test]
fn controls_on_a_body_outside_the_environment_are_an_error_at_the_step() {
    let mut w = earth_moon_fixed();
    w.add_frame("elsewhere", None, true).unwrap();
    let b = add_body(
        &mut w,
        "probe",
        "elsewhere",
        Matrix3::identity() * 10.0,
        Vector3::zeros(),
    );
    set_state(
        &mut w,
        b,
        Vector3::new(7e6, 0.0, 0.0),
        Vector3::zeros(),
        LeftQuaternion::identity(),
        Vector3::zeros(),
    );
    w.set_gravity_controls(b, vec![GravityControl::new("Earth")], false)
        .unwrap();
    let e = w.step(Duration::from_seconds(1.0)).unwrap_err();
    assert!(matches!(e, Error::NotConnected { .. }), "{e}");
    assert_eq!(w.clock().elapsed_seconds(), 0.0);
}

/// Vehicle-point accelerations with environment gravity (EGM2008 8×8 in the rotating Earth
/// frame, gradient on): the point's acceleration equals centred finite differences of its
/// velocity, and its non-gravitational acceleration equals the total minus the field
/// evaluated independently at the point (Tᵀ·field(T·r_P), T the Earth.pfix attitude), up to
/// the gradient linearization over the 3.7 m offset (|ρ|²·|∂²g| ≈ 14·3μ/r⁴ ≈ 7e-12 m/s²).
#[test]
fn point_accelerations_use_the_environment_gradient() {
    use dynbody::loads::{Load, LoadCategory};
    use dynbody::mass::MassPoint;
    let mut w = World::new();
    w.set_epoch(dynbody::time::parse_epoch("2026-03-01T00:00:00 UTC").unwrap())
        .unwrap();
    let field = SphericalHarmonicField::builtin("earth_egm2008_36x36")
        .unwrap()
        .unwrap();
    let mut earth = PlanetSpec::new("Earth");
    earth.field = Some(field.clone());
    w.set_environment(EnvironmentSpec {
        ephemeris: EphemerisSource::Fixed,
        planets: vec![earth],
    })
    .unwrap();
    w.set_orientation_update_interval(0.0).unwrap();
    let inertia = Matrix3::new(120.0, 5.0, -3.0, 5.0, 180.0, 2.0, -3.0, 2.0, 240.0);
    let b = add_body(
        &mut w,
        "sat",
        "Earth.inertial",
        inertia,
        Vector3::new(0.5, 0.2, -0.4),
    );
    w.add_mass_point(
        b,
        MassPoint::new("imu", Vector3::new(3.0, -2.0, 1.0), Matrix3::identity()).unwrap(),
    )
    .unwrap();
    let imu = w.register_vehicle_point(b, "imu").unwrap();
    set_state(
        &mut w,
        b,
        Vector3::new(4.0e6, 3.0e6, 4.5e6),
        Vector3::new(-5.0e3, 5.5e3, 0.8e3),
        LeftQuaternion::identity(),
        Vector3::new(0.3, -0.2, 0.4),
    );
    let mut c = GravityControl::new("Earth");
    c.degree = Some(8);
    c.order = Some(8);
    c.gradient = true;
    w.set_gravity_controls(b, vec![c], true).unwrap();
    w.add_load(
        b,
        "thrust",
        LoadCategory::Effector,
        Load::Force(Vector3::new(5.0, -2.0, 1.0)),
    )
    .unwrap();
    let h = 1e-3;
    let step = Duration::from_seconds(h);
    for _ in 0..5 {
        w.step(step).unwrap();
    }
    let before = *w.frames().get(imu).unwrap().state();
    w.step(step).unwrap();
    let now = *w.frames().get(imu).unwrap().state();
    let d = w.frame_derivatives(imu).unwrap();
    let pfix = w.frame_id("Earth.pfix").unwrap();
    let t = *w
        .relative_state(pfix, w.frame_id("Earth.inertial").unwrap())
        .unwrap()
        .matrix();
    w.step(step).unwrap();
    let after = *w.frames().get(imu).unwrap().state();
    // Centred differences: truncation h²/6·|jerk| (|jerk| ≲ |ρ|ω³ + orbital ≈ 0.1 m/s³:
    // 2e-8 m/s²), round-off ε|v|/h ≈ 2e-9 m/s², against |a| ≈ 8 m/s²: 1e-6 relative.
    let fd = (after.velocity - before.velocity) / (2.0 * h);
    assert!(
        (fd - d.acceleration).norm() < 1e-6 * d.acceleration.norm(),
        "{fd} vs {}",
        d.acceleration
    );
    let gravity_at_point = t.transpose()
        * field
            .evaluate(&(t * now.position), 8, 8, false)
            .unwrap()
            .acceleration;
    let expected = d.acceleration - gravity_at_point;
    assert!(
        (d.non_gravitational_acceleration - expected).norm() < 1e-10,
        "{:e}",
        (d.non_gravitational_acceleration - expected).norm()
    );
}
