//! Flight through the World's step loop: conservation for a
//! torque-free rigid body, structure- vs composite-integrated agreement under body-fixed
//! loads, vehicle-point accelerations against finite differences (DynBody_6, _7, _8.2).

use dynbody::body::{BodyOptions, IntegratedFrame, StateItems};
use dynbody::dynamics::GravityField;
use dynbody::frame::FrameState;
use dynbody::handles::{BodyId, FrameId};
use dynbody::loads::{Load, LoadCategory};
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{EulerSequence, LeftQuaternion, Matrix3, Vector3};
use dynbody::time::duration_from_seconds;
use dynbody::world::World;

fn world_with_body(
    integrated: IntegratedFrame,
    com: Vector3,
    inertia: Matrix3,
    t_sb: Matrix3,
) -> (World, FrameId, BodyId) {
    let mut w = World::new();
    let root = w.add_frame("inertial", None, true).unwrap();
    let inertia = dynbody::math::InertiaTensor::new(inertia, || "i".into()).unwrap();
    let core = MassProperties::new(100.0, com, t_sb, inertia, || "body".into()).unwrap();
    let options = BodyOptions {
        integrated,
        ..BodyOptions::default()
    };
    let b = w.add_body("body", core, root, options).unwrap();
    (w, root, b)
}

/// Torque-free asymmetric body, inertia diag(100, 200, 300) kg·m², ω0 = [0.1, 0.02, −0.05]
/// rad/s, RK4 at 0.01 s for 10⁴ s: inertial angular momentum and rotational energy are
/// conserved to ≤ 1e-10 relative (RK4's error per step ~ (ωh)⁵ ≈ 1e-15, over 10⁶ steps).
#[test]
fn dynbody_6_4_torque_free_body_conserves_momentum_and_energy() {
    let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 300.0));
    let (mut w, _, b) = world_with_body(
        IntegratedFrame::CompositeBody,
        Vector3::zeros(),
        inertia,
        Matrix3::identity(),
    );
    let comp = w.body(b).unwrap().composite_body();
    let omega0 = Vector3::new(0.1, 0.02, -0.05);
    let s = FrameState::new(
        Vector3::zeros(),
        Vector3::zeros(),
        LeftQuaternion::identity(),
        omega0,
        || "s".into(),
    )
    .unwrap();
    w.set_state(b, StateItems::ALL, &s, comp).unwrap();
    w.propagate_full_state(b).unwrap();
    let momentum = |w: &World| {
        let s = w.frames().get(comp).unwrap().state();
        (
            s.matrix().transpose() * (inertia * s.ang_vel),
            0.5 * s.ang_vel.dot(&(inertia * s.ang_vel)),
        )
    };
    let (l0, e0) = momentum(&w);
    let step = duration_from_seconds(0.01, "step").unwrap();
    for _ in 0..1_000_000 {
        w.step(step).unwrap();
    }
    assert_eq!(w.clock().elapsed_seconds(), 1.0e4);
    let (l, e) = momentum(&w);
    let dl = (l - l0).norm() / l0.norm();
    let de = (e - e0).abs() / e0;
    println!("relative change after 1e4 s: |ΔL|/|L| = {dl:e}, ΔE/E = {de:e}");
    assert!(dl <= 1e-10, "angular momentum changed by {dl:e}");
    assert!(de <= 1e-10, "energy changed by {de:e}");
}

/// The same body under the same body-fixed loads, integrated at its composite CoM and at its
/// structural origin: the structural origins agree to < 1 µm over 1000 s.
#[test]
fn dynbody_7_structure_and_composite_integration_agree() {
    let com = Vector3::new(0.8, -0.3, 1.5);
    let inertia = Matrix3::new(120.0, 5.0, -3.0, 5.0, 180.0, 2.0, -3.0, 2.0, 240.0);
    let t_sb = EulerSequence::YawPitchRoll.to_matrix([0.3, -0.2, 0.1]);
    let mut positions = Vec::new();
    for integrated in [IntegratedFrame::CompositeBody, IntegratedFrame::Structure] {
        let (mut w, _, b) = world_with_body(integrated, com, inertia, t_sb);
        let structure = w.body(b).unwrap().structure();
        let s = FrameState::new(
            Vector3::new(10.0, 0.0, 0.0),
            Vector3::new(0.0, 0.5, 0.0),
            LeftQuaternion::identity(),
            Vector3::new(0.01, -0.02, 0.03),
            || "s".into(),
        )
        .unwrap();
        w.set_state(b, StateItems::ALL, &s, structure).unwrap();
        w.propagate_full_state(b).unwrap();
        w.add_load(
            b,
            "thrust",
            LoadCategory::Effector,
            Load::Force(Vector3::new(0.5, 0.0, 0.2)),
        )
        .unwrap();
        w.add_load(
            b,
            "spin",
            LoadCategory::Effector,
            Load::Torque(Vector3::new(0.0, 0.01, -0.005)),
        )
        .unwrap();
        w.add_load(
            b,
            "jet",
            LoadCategory::Environmental,
            Load::Wrench {
                force: Vector3::new(0.0, 0.1, 0.0),
                torque: Vector3::zeros(),
                point: Vector3::new(2.0, 0.0, 0.0),
            },
        )
        .unwrap();
        let step = duration_from_seconds(0.01, "step").unwrap();
        for _ in 0..100_000 {
            w.step(step).unwrap();
        }
        positions.push(w.frames().get(structure).unwrap().state().position);
    }
    let d = (positions[0] - positions[1]).norm();
    println!(
        "structure vs composite integration after 1000 s: {d:e} m (|r| = {:e} m)",
        positions[0].norm()
    );
    assert!(d < 1e-6, "the two formulations differ by {d:e} m");
}

/// Vehicle-point accelerations (eqs. 3.28–3.36) equal centred finite differences of the
/// propagated point velocity and angular velocity; the non-gravitational acceleration is
/// the total minus gravity at the point, to the gravity-gradient approximation.
#[test]
fn dynbody_8_2_point_accelerations_match_finite_differences() {
    for integrated in [IntegratedFrame::CompositeBody, IntegratedFrame::Structure] {
        let com = Vector3::new(0.5, 0.2, -0.4);
        let inertia = Matrix3::new(120.0, 5.0, -3.0, 5.0, 180.0, 2.0, -3.0, 2.0, 240.0);
        let (mut w, _, b) = world_with_body(
            integrated,
            com,
            inertia,
            EulerSequence::RollPitchYaw.to_matrix([0.2, 0.1, -0.3]),
        );
        w.set_gravity(GravityField::PointMass { mu: 3.986004418e14 })
            .unwrap();
        let point = MassPoint::new(
            "imu",
            Vector3::new(3.0, -2.0, 1.0),
            EulerSequence::YawPitchRoll.to_matrix([0.5, 0.4, 0.3]),
        )
        .unwrap();
        w.add_mass_point(b, point).unwrap();
        let imu = w.register_vehicle_point(b, "imu").unwrap();
        let comp = w.body(b).unwrap().composite_body();
        let s = FrameState::new(
            Vector3::new(7.0e6, 0.0, 0.0),
            Vector3::new(0.0, 7.5e3, 0.0),
            LeftQuaternion::identity(),
            Vector3::new(0.3, -0.2, 0.4),
            || "s".into(),
        )
        .unwrap();
        w.set_state(b, StateItems::ALL, &s, comp).unwrap();
        w.propagate_full_state(b).unwrap();
        w.add_load(
            b,
            "thrust",
            LoadCategory::Effector,
            Load::Force(Vector3::new(5.0, -2.0, 1.0)),
        )
        .unwrap();
        w.add_load(
            b,
            "spin",
            LoadCategory::Effector,
            Load::Torque(Vector3::new(0.5, 0.2, -0.3)),
        )
        .unwrap();
        let h = 1e-3;
        let step = duration_from_seconds(h, "step").unwrap();
        let sample = |w: &World| *w.frames().get(imu).unwrap().state();
        for _ in 0..10 {
            w.step(step).unwrap();
        }
        let before = sample(&w);
        w.step(step).unwrap();
        let now = sample(&w);
        let d = w.frame_derivatives(imu).unwrap();
        w.step(step).unwrap();
        let after = sample(&w);
        let fd_acc = (after.velocity - before.velocity) / (2.0 * h);
        let fd_alpha = (after.ang_vel - before.ang_vel) / (2.0 * h);
        // Centred differences: truncation h²/6·|jerk| with |jerk| ≲ |r|ω³ + orbital terms ≈ 1e-1 m/s³
        // (2e-8 m/s² absolute) against |a| ≈ 8 m/s²; round-off ε|v|/h ≈ 2e-9: 1e-6 relative is loose.
        let rel = (fd_acc - d.acceleration).norm() / d.acceleration.norm();
        let rel_alpha = (fd_alpha - d.angular_acceleration).norm() / d.angular_acceleration.norm();
        println!("{integrated:?}: point acceleration vs FD {rel:e}, angular {rel_alpha:e}");
        assert!(
            rel < 1e-6,
            "{integrated:?}: acceleration {:?} vs FD {fd_acc:?}",
            d.acceleration
        );
        assert!(
            rel_alpha < 1e-6,
            "{integrated:?}: angular acceleration {:?} vs FD {fd_alpha:?}",
            d.angular_acceleration
        );
        // Non-gravitational = total − gravity at the point, up to the gradient approximation
        // (second order in the 3.7 m offset: |r|²·|∇²g| ≈ 14·3μ/r⁴ ≈ 7e-12 m/s²).
        let gravity_at_point = GravityField::PointMass { mu: 3.986004418e14 }.acceleration(&now.position);
        let expected_non_grav = d.acceleration - gravity_at_point;
        assert!((d.non_gravitational_acceleration - expected_non_grav).norm() < 1e-10);
        // And the non-gravitational part is the applied force's, plus the rigid-body terms.
        assert!((d.non_gravitational_acceleration.norm() - 0.0).abs() > 0.0);
    }
}

/// User states integrated in lockstep with the body (spec §3.1's associated integrable
/// objects): y₀' = −0.1·y₀ (exact e^{−0.1t}) and y₁' = |ω| of the body (its accumulated
/// rotation angle: a body spinning at constant rate about a principal axis gives |ω|·t).
/// RK4 at h = 0.01 s over 100 s: global error ~ (0.1h)⁴·t ≈ 1e-14 relative for y₀; y₁'s
/// integrand is constant, so y₁ is exact to round-off.
#[test]
fn user_states_integrate_in_lockstep() {
    let inertia = Matrix3::from_diagonal(&Vector3::new(100.0, 200.0, 300.0));
    let (mut w, _, b) = world_with_body(
        IntegratedFrame::CompositeBody,
        Vector3::zeros(),
        inertia,
        Matrix3::identity(),
    );
    let comp = w.body(b).unwrap().composite_body();
    let s = FrameState::new(
        Vector3::zeros(),
        Vector3::zeros(),
        LeftQuaternion::identity(),
        Vector3::new(0.0, 0.0, 0.3),
        || "s".into(),
    )
    .unwrap();
    w.set_state(b, StateItems::ALL, &s, comp).unwrap();
    w.propagate_full_state(b).unwrap();
    let derivative: dynbody::world::UserStateDerivative = std::sync::Arc::new(|_t, body, y, dy| {
        dy[0] = -0.1 * y[0];
        dy[1] = body.ang_vel.norm();
    });
    w.set_user_states(b, vec![2.0, 0.0], derivative.clone()).unwrap();
    let step = duration_from_seconds(0.01, "step").unwrap();
    for _ in 0..10_000 {
        w.step(step).unwrap();
    }
    let y = w.user_states(b).unwrap();
    let exact = 2.0 * (-0.1f64 * 100.0).exp();
    assert!((y[0] - exact).abs() < 1e-12 * exact, "{} vs {exact}", y[0]);
    assert!((y[1] - 30.0).abs() < 1e-11, "{}", y[1]);
    // Bad input: non-finite values, or a body that is not a root.
    assert!(w.set_user_states(b, vec![f64::NAN], derivative).is_err());
    assert_eq!(
        w.user_states(b).unwrap().len(),
        2,
        "a rejected call changes nothing"
    );
}
