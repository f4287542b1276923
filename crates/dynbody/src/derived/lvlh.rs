//! JEOD's Local-Vertical–Local-Horizontal (LVLH) frame of a vehicle.
//!
//! From the vehicle's position `r` (m) and velocity `v` (m/s) relative to the planet's
//! inertial frame (non-rotating, planet-centred; in its axes), with `h = r × v`:
//!
//! - origin at the vehicle (its composite centre of mass);
//! - `ẑ = −r / |r|` (towards the planet centre);
//! - `ŷ = −h / |h|` (against the orbital angular momentum);
//! - `x̂ = ŷ × ẑ` (completes the right-handed set; `x̂ = ĥ × r̂`, along `v` on a circular
//!   orbit, in general along the transverse part of `v`).
//!
//! The attitude `T_inertial_LVLH` has rows `x̂, ŷ, ẑ`. Nothing here is specific to an
//! inertial reference: given a state relative to any frame (derivatives taken in that
//! frame), the functions return the LVLH frame relative to that frame.
//!
//! # Angular velocity
//! For any frame with unit axes `ê_x, ê_y, ê_z` rotating at ω, `dê_i/dt = ω × ê_i`, so its
//! components in its own axes are `ω_x = ê̇_y · ê_z`, `ω_y = ê̇_z · ê_x`, `ω_z = ê̇_x · ê_y =
//! −ê_x · ê̇_y` (for instance `ê̇_y · ê_z = (ω × ê_y) · ê_z = ω · (ê_y × ê_z) = ω · ê_x`).
//! With `a = v̇`, `ḣ = r × a`:
//!
//! - `ê̇_z = −(v − (r̂ · v) r̂) / r`, so `ω_y = −(v · x̂) / r`; `v · x̂ = v · (ĥ × r̂) =
//!   ĥ · (r̂ × v) = |h| / r`, hence **`ω_y = −|h| / r²`** (the orbital rate, about −ŷ);
//! - `ê̇_y = −(ḣ − (ĥ · ḣ) ĥ) / |h|`, so `ω_x = ê̇_y · ê_z = (ḣ · r̂) / |h| = ((r × a) · r̂) / |h|`
//!   **`= 0`** (the `ĥ` term drops since `ĥ ⊥ r̂`): `r̂` moves along `v`, which lies in
//!   the orbital plane, so the frame never turns about `x̂`;
//! - `ω_z = −ê_x · ê̇_y = (ḣ · x̂) / |h| = ((r × a) · (ĥ × r̂)) / |h|`, and by the
//!   Binet–Cauchy identity `(r × a) · (ĥ × r̂) = (r · ĥ)(a · r̂) − (r · r̂)(a · ĥ) = −r (a · ĥ)`,
//!   hence **`ω_z = −r (a · ĥ) / |h|`**.
//!
//! So `ω = (0, −|h|/r², −r (a·ĥ)/|h|)` in LVLH axes: an acceleration normal to the orbital
//! plane turns the plane about the radius vector (`ẑ`), at `(a·ĥ) / (|h|/r)` — the normal
//! acceleration over the transverse speed. (This is the angular velocity of the RSW frame,
//! `ω = (r a_W / h) R̂ + (h / r²) Ŵ`, behind Gauss's equations for the node and inclination,
//! written with `ẑ = −R̂`, `ŷ = −Ŵ`.) Note that the precession term lies along `ẑ`, not along
//! `x̂`: a rotation about `x̂` would move `ẑ = −r̂` out of the plane of `r` and `v`. For
//! Keplerian (or any central-force) motion `a ∥ r`, `a · ĥ = 0`, and only the orbital rate
//! remains; that is [`lvlh_frame_state`]. Both are exact kinematics; the tests check them
//! against finite differences of the attitude along a two-body orbit and along a synthetic
//! non-planar trajectory.

use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::math::{LeftQuaternion, Matrix3, Vector3};

/// `|r × v|` at or below this multiple of `ε·|r|·|v|` is the rounding error of the cross
/// product itself (each component of `r × v` is a difference of two products, each rounded
/// to ½ ulp), so the orbital plane is undefined.
const PARALLEL_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// The LVLH frame's axes and the quantities of its rate.
struct Axes {
    transform: Matrix3,
    normal: Vector3,
    radius: f64,
    angular_momentum: f64,
}

fn axes(position: &Vector3, velocity: &Vector3) -> Result<Axes> {
    Error::check_finite(|| "LVLH frame position".into(), position.as_slice())?;
    Error::check_finite(|| "LVLH frame velocity".into(), velocity.as_slice())?;
    let radius = position.norm();
    if radius == 0.0 {
        return Err(Error::InvalidValue {
            what: "LVLH frame position".into(),
            rule: "must be non-zero: the LVLH z axis points from the vehicle to the planet centre".into(),
        });
    }
    let momentum = position.cross(velocity);
    let angular_momentum = momentum.norm();
    if angular_momentum <= PARALLEL_TOLERANCE * radius * velocity.norm() {
        return Err(Error::InvalidValue {
            what: "LVLH frame velocity".into(),
            rule: format!(
                "the orbital angular momentum r x v must be non-zero (|r x v| > 8 eps |r| |v|): \
                 rectilinear motion or rest defines no orbital plane and no LVLH y axis, got |r x v| = \
                 {angular_momentum:e} m^2/s"
            ),
        });
    }
    let normal = momentum / angular_momentum;
    let z_axis = -(position / radius);
    let y_axis = -normal;
    let x_axis = y_axis.cross(&z_axis);
    let transform = Matrix3::from_rows(&[x_axis.transpose(), y_axis.transpose(), z_axis.transpose()]);
    Ok(Axes {
        transform,
        normal,
        radius,
        angular_momentum,
    })
}

fn state(position: &Vector3, velocity: &Vector3, axes: &Axes, ang_vel: Vector3) -> Result<FrameState> {
    FrameState::new(
        *position,
        *velocity,
        LeftQuaternion::from_matrix_unchecked(&axes.transform),
        ang_vel,
        || "LVLH frame".into(),
    )
}

/// The state of the LVLH frame of a vehicle at position `position` (m) with velocity
/// `velocity` (m/s), both relative to the planet's inertial frame in its axes, relative to
/// that frame, for Keplerian motion (acceleration along `r`): position `position`, velocity
/// `velocity`, attitude `T_inertial_LVLH`, angular velocity `(0, −|h|/r², 0)` rad/s in LVLH
/// axes (module doc). Errors: non-finite input ([`Error::NonFinite`]), `r = 0` or
/// `r × v = 0` ([`Error::InvalidValue`]).
pub fn lvlh_frame_state(position: &Vector3, velocity: &Vector3) -> Result<FrameState> {
    let axes = axes(position, velocity)?;
    let orbital_rate = axes.angular_momentum / (axes.radius * axes.radius);
    state(position, velocity, &axes, Vector3::new(0.0, -orbital_rate, 0.0))
}

/// [`lvlh_frame_state`] for any acceleration `acceleration` (m/s², the derivative of
/// `velocity` in the same frame and axes): the angular velocity is the exact
/// `(0, −|h|/r², −r (a·ĥ)/|h|)` rad/s in LVLH axes, whose third component is the precession
/// of the orbital plane about the radius vector under an out-of-plane acceleration (derived
/// in the module doc). Errors: as [`lvlh_frame_state`], and a non-finite acceleration.
pub fn lvlh_frame_state_with_acceleration(
    position: &Vector3,
    velocity: &Vector3,
    acceleration: &Vector3,
) -> Result<FrameState> {
    Error::check_finite(|| "LVLH frame acceleration".into(), acceleration.as_slice())?;
    let axes = axes(position, velocity)?;
    let orbital_rate = axes.angular_momentum / (axes.radius * axes.radius);
    let transverse_speed = axes.angular_momentum / axes.radius;
    let precession = -acceleration.dot(&axes.normal) / transverse_speed;
    state(
        position,
        velocity,
        &axes,
        Vector3::new(0.0, -orbital_rate, precession),
    )
}

/// The turn `θ` (rad) of the local frame at a point of LVLH position `position` (m) relative
/// to the LVLH axes, about ŷ, for a reference radius `radius` (m): `θ = atan2(x, R − z)`,
/// and the transformation `T_lvlh_local` whose rows are the local axes
/// `x̂′ = (cos θ, 0, sin θ)`, `ŷ′ = ŷ`, `ẑ′ = (−sin θ, 0, cos θ)` (ẑ′ towards the planet's
/// centre, in the reference orbit's plane).
fn local_turn(theta: f64) -> Matrix3 {
    let (sine, cosine) = theta.sin_cos();
    Matrix3::new(cosine, 0.0, sine, 0.0, 1.0, 0.0, -sine, 0.0, cosine)
}

/// JEOD's circular curvilinear LVLH coordinates (`LvlhType::CircularCurvilinear`) of a state
/// `rectilinear` relative to an LVLH frame whose origin is `radius` (m, > 0) from the planet's
/// centre. With `θ = atan2(x, R − z)`: position `(R θ, y, R − √((R − z)² + x²))` (the arc
/// along the reference circle, the cross-track offset, the height below the reference
/// circle's radius); velocity, attitude and rate expressed in the local frame turned by `θ`
/// about ŷ (`v′ = T_lvlh_local v`, `T′ = T · T_lvlh_localᵀ`, the rate unchanged, JEOD without
/// its optional θ̇ correction). Errors: a radius that is not finite and > 0.
pub fn curvilinear_from_rectilinear(radius: f64, rectilinear: &FrameState) -> Result<FrameState> {
    check_radius(radius)?;
    let r = rectilinear.position;
    let theta = r.x.atan2(radius - r.z);
    let turn = local_turn(theta);
    let mut out = FrameState::identity();
    let what = || "curvilinear LVLH state".to_string();
    out.set_position(
        Vector3::new(radius * theta, r.y, radius - (radius - r.z).hypot(r.x)),
        what,
    )?;
    out.set_velocity(turn * rectilinear.velocity, what)?;
    out.set_attitude(LeftQuaternion::from_matrix_unchecked(
        &(rectilinear.matrix() * turn.transpose()),
    ));
    out.set_ang_vel(rectilinear.ang_vel, what)?;
    Ok(out)
}

/// The inverse of [`curvilinear_from_rectilinear`]: with `θ = x′/R` and `ρ = R − z′`, the
/// position `(ρ sin θ, y′, R − ρ cos θ)`, the velocity `T_lvlh_localᵀ v′`, the attitude
/// `T′ · T_lvlh_local`, the rate unchanged. Errors: as [`curvilinear_from_rectilinear`].
pub fn rectilinear_from_curvilinear(radius: f64, curvilinear: &FrameState) -> Result<FrameState> {
    check_radius(radius)?;
    let c = curvilinear.position;
    let theta = c.x / radius;
    let rho = radius - c.z;
    let turn = local_turn(theta);
    let mut out = FrameState::identity();
    let what = || "rectilinear LVLH state".to_string();
    out.set_position(
        Vector3::new(rho * theta.sin(), c.y, radius - rho * theta.cos()),
        what,
    )?;
    out.set_velocity(turn.transpose() * curvilinear.velocity, what)?;
    out.set_attitude(LeftQuaternion::from_matrix_unchecked(
        &(curvilinear.matrix() * turn),
    ));
    out.set_ang_vel(curvilinear.ang_vel, what)?;
    Ok(out)
}

fn check_radius(radius: f64) -> Result<()> {
    if radius.is_finite() && radius > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidValue {
            what: format!("curvilinear LVLH reference radius {radius} m"),
            rule: "must be finite and > 0 (the LVLH origin's distance from the planet's centre)".into(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::validate_transformation_matrix;
    use proptest::prelude::*;

    const EPS: f64 = f64::EPSILON;
    /// Earth's gravitational parameter (m³/s², EGM2008/WGS-84 value); any value would do.
    const MU: f64 = 3.986_004_418e14;

    /// The angular velocity (rad/s, in the frame's axes at the mid time) from the attitudes
    /// `before` and `after`, `2·step` seconds apart: the rotation vector of the relative
    /// transformation `T_after · T_beforeᵀ` over `2·step`. A left quaternion of a turn by θ
    /// about û is `[cos(θ/2), −sin(θ/2) û]`, so the rotation vector is
    /// `−2 atan2(|q_v|, q_s) q_v / |q_v|`. For a rotation about a fixed axis at a rate ω(t)
    /// the error is `ω″ step² / 6`; round-off adds ≈ 4ε / (2·step).
    fn rate_from_attitudes(before: &Matrix3, after: &Matrix3, step: f64) -> Vector3 {
        let relative = after * before.transpose();
        let mut q = LeftQuaternion::from_matrix_unchecked(&relative).to_scalar_first();
        if q[0] < 0.0 {
            q = q.map(|c| -c);
        }
        let vector = Vector3::new(q[1], q[2], q[3]);
        let sine = vector.norm();
        if sine == 0.0 {
            return Vector3::zeros();
        }
        let angle = 2.0 * sine.atan2(q[0]);
        -vector / sine * angle / (2.0 * step)
    }

    fn two_body(state: &[f64; 6]) -> [f64; 6] {
        let r = Vector3::new(state[0], state[1], state[2]);
        let a = -MU / r.norm().powi(3) * r;
        [state[3], state[4], state[5], a.x, a.y, a.z]
    }

    fn rk4_step(state: &[f64; 6], dt: f64) -> [f64; 6] {
        let add = |s: &[f64; 6], k: &[f64; 6], h: f64| {
            let mut out = *s;
            for (o, d) in out.iter_mut().zip(k) {
                *o += h * d;
            }
            out
        };
        let k1 = two_body(state);
        let k2 = two_body(&add(state, &k1, dt / 2.0));
        let k3 = two_body(&add(state, &k2, dt / 2.0));
        let k4 = two_body(&add(state, &k3, dt));
        let mut out = *state;
        for i in 0..6 {
            out[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    }

    fn split(state: &[f64; 6]) -> (Vector3, Vector3) {
        (
            Vector3::new(state[0], state[1], state[2]),
            Vector3::new(state[3], state[4], state[5]),
        )
    }

    /// A circular orbit of radius `radius` in the plane spanned by the orthonormal `first`,
    /// `second`, at angle `angle` from `first`.
    fn circular(radius: f64, first: &Vector3, second: &Vector3, angle: f64) -> (Vector3, Vector3) {
        let speed = (MU / radius).sqrt();
        let position = radius * (angle.cos() * first + angle.sin() * second);
        let velocity = speed * (-angle.sin() * first + angle.cos() * second);
        (position, velocity)
    }

    fn plane(tilt: f64, node: f64) -> (Vector3, Vector3) {
        let first = Vector3::new(node.cos(), node.sin(), 0.0);
        let second = Vector3::new(-node.sin() * tilt.cos(), node.cos() * tilt.cos(), tilt.sin());
        (first, second)
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 1000,
            failure_persistence: None,
            ..ProptestConfig::default()
        })]

        /// Circular orbits of any orientation: x̂ ∥ v, ẑ = −r̂, ŷ = −ĥ, and the rate is the
        /// orbital rate √(μ/r³) about −ŷ. The axes are normalized vectors of rounded inputs
        /// and the state's matrix is rebuilt from its quaternion: ≈ 8ε per element.
        #[test]
        fn circular_orbit_axes(
            radius in 6.6e6..5e7_f64,
            tilt in 0.0..std::f64::consts::PI,
            node in -3.2..3.2_f64,
            angle in -3.2..3.2_f64,
        ) {
            let (first, second) = plane(tilt, node);
            let (position, velocity) = circular(radius, &first, &second, angle);
            let frame = lvlh_frame_state(&position, &velocity).unwrap();
            let t = frame.matrix();
            let (x, y, z) = (t.row(0).transpose(), t.row(1).transpose(), t.row(2).transpose());
            let tolerance = 16.0 * EPS;
            prop_assert!((x - velocity.normalize()).abs().max() <= tolerance);
            prop_assert!((z + position.normalize()).abs().max() <= tolerance);
            prop_assert!((y + position.cross(&velocity).normalize()).abs().max() <= tolerance);
            let rate = (MU / radius.powi(3)).sqrt();
            prop_assert!((frame.ang_vel - Vector3::new(0.0, -rate, 0.0)).norm() <= 8.0 * EPS * rate);
            prop_assert_eq!(frame.position, position);
            prop_assert_eq!(frame.velocity, velocity);
        }

        /// Any state with an orbital plane gives an orthonormal, proper attitude. The matrix is
        /// rebuilt from the state's quaternion: each element is a sum of quaternion products
        /// with ≤ 4ε of round-off, and an element of T Tᵀ sums three products of two such
        /// elements, so |T Tᵀ − I| ≤ 3·2·4ε = 24ε (5.3e-15); 1e-15 was exceeded in practice.
        #[test]
        fn orthonormal_and_proper(
            rx in -1e8..1e8_f64, ry in -1e8..1e8_f64, rz in -1e8..1e8_f64,
            vx in -1e4..1e4_f64, vy in -1e4..1e4_f64, vz in -1e4..1e4_f64,
        ) {
            let (position, velocity) = (Vector3::new(rx, ry, rz), Vector3::new(vx, vy, vz));
            prop_assume!(position.cross(&velocity).norm() > 1e-6 * position.norm() * velocity.norm());
            let frame = lvlh_frame_state(&position, &velocity).unwrap();
            let t = frame.matrix();
            prop_assert!((t * t.transpose() - Matrix3::identity()).abs().max() <= 24.0 * EPS);
            // The determinant by cofactors sums six triple products of entries ≤ 1 (≈ 8ε of
            // round-off) on top of the orthonormality deviation (≈ 4ε): 16ε.
            prop_assert!((t.determinant() - 1.0).abs() <= 16.0 * EPS);
            prop_assert!(validate_transformation_matrix(t, || "LVLH".into()).is_ok());
            // x̂ is the transverse direction: v = v_r r̂ + (|h|/r) x̂.
            let x = t.row(0).transpose();
            prop_assert!((velocity.dot(&x) - position.cross(&velocity).norm() / position.norm()).abs()
                <= 1e-12 * velocity.norm());
        }
    }

    /// Along the analytic circular motion, finite differences of the attitude give the
    /// orbital rate exactly (a rotation about a fixed axis at constant rate: no truncation
    /// error; round-off ≈ 4ε / (2·step) = 4.4e-16 rad/s at step 1 s, against a rate of
    /// 1.1e-3 rad/s).
    #[test]
    fn circular_rate_matches_finite_differences() {
        let (first, second) = plane(0.9, -0.3);
        let radius: f64 = 7.0e6;
        let rate = (MU / radius.powi(3)).sqrt();
        let step = 1.0;
        let attitude_at = |time: f64| {
            let (position, velocity) = circular(radius, &first, &second, 0.4 + rate * time);
            *lvlh_frame_state(&position, &velocity).unwrap().matrix()
        };
        let (position, velocity) = circular(radius, &first, &second, 0.4);
        let frame = lvlh_frame_state(&position, &velocity).unwrap();
        let measured = rate_from_attitudes(&attitude_at(-step), &attitude_at(step), step);
        let error = (measured - frame.ang_vel).norm();
        eprintln!("circular: |ω − ω_fd| = {error:.3e} rad/s (rate {rate:.4e})");
        assert!(error <= 1e-14, "{error}");
    }

    /// Along a Keplerian ellipse (perigee 7000 km, e = 0.3, 6000 s from perigee to past
    /// apogee) propagated with RK4 at 0.5 s steps, the analytic rate matches centred finite
    /// differences of the LVLH attitude over ±Δ = ±0.5 s (neighbouring steps).
    ///
    /// Tolerance: the rotation is about the fixed −ĥ axis at ν̇ = |h|/r², so the centred
    /// difference errs by |ν⃛| Δ²/6; |ν⃛| is largest near perigee, 2|h| r̈ / r³ ≈ 8.5e-10
    /// rad/s³ (r̈ = |h|²/r³ − μ/r² ≈ 2.4 m/s²), giving ≈ 3.5e-11 rad/s. RK4's local error
    /// (≈ (ν̇·dt)⁵ r / 120 ≈ 5e-12 m per step) changes the numerical trajectory's derivative
    /// by ≈ 1e-11 m/s, i.e. ≈ 1e-18 rad/s of rate; round-off is ≈ 4ε/(2Δ) ≈ 1e-15 rad/s.
    /// 1e-10 rad/s, against rates of 3e-4 to 1.2e-3 rad/s.
    #[test]
    fn keplerian_rate_matches_finite_differences() {
        let perigee = 7.0e6;
        let eccentricity = 0.3;
        let speed = (MU * (1.0 + eccentricity) / perigee).sqrt();
        let (first, second) = plane(0.7, 1.1);
        let mut state = {
            let (position, velocity) = (perigee * first, speed * second);
            [
                position.x, position.y, position.z, velocity.x, velocity.y, velocity.z,
            ]
        };
        let dt = 0.5;
        let mut frames = Vec::with_capacity(12_001);
        for _ in 0..=12_000 {
            let (position, velocity) = split(&state);
            let frame = lvlh_frame_state(&position, &velocity).unwrap();
            // The acceleration is along r: the general formula agrees with the Keplerian one
            // (a·ĥ is the round-off of a dot product of ≲ 10 m/s² with a unit vector, ≲ 4e-15
            // m/s², over |h|/r ≳ 5e3 m/s: ≲ 1e-18 rad/s).
            let derivative = two_body(&state);
            let acceleration = Vector3::new(derivative[3], derivative[4], derivative[5]);
            let general = lvlh_frame_state_with_acceleration(&position, &velocity, &acceleration).unwrap();
            assert!((general.ang_vel - frame.ang_vel).norm() <= 1e-18);
            frames.push(frame);
            state = rk4_step(&state, dt);
        }
        let mut worst = 0.0_f64;
        for window in frames.windows(3) {
            let measured = rate_from_attitudes(window[0].matrix(), window[2].matrix(), dt);
            worst = worst.max((measured - window[1].ang_vel).norm());
        }
        eprintln!("Keplerian (e = 0.3, 6000 s from perigee): max |ω − ω_fd| = {worst:.3e} rad/s");
        assert!(worst <= 1e-10, "{worst}");
    }

    /// A synthetic non-planar trajectory with analytic v and a that has a large acceleration
    /// normal to the orbital plane: the general formula (precession about ẑ) matches the
    /// finite differences, and the precession term is large, so the check is sensitive to it.
    ///
    /// r(t) = (R cos θ, R sin θ cos ψ, R sin θ sin ψ + c t²) with θ = n t, ψ = m t: an orbit
    /// whose plane turns at m plus a vertical drift, sampled every 50 s over 2000 s (r from
    /// 7e6 to 1.7e7 m; later the drift makes the transverse speed, and the precession term's
    /// denominator, small and the rate spiky). Tolerance: centred differences over Δ = 0.01 s
    /// err by |ω″| Δ²/6 with |ω″| ≲ (n + m)² |ω| ≈ 2.3e-6 s⁻² · 2e-3 rad/s ≈ 5e-9 rad/s³, i.e.
    /// ≈ 8e-14 rad/s; round-off ≈ 4ε/(2Δ) ≈ 4e-14 rad/s. 5e-13 rad/s against rates of
    /// 5e-4 to 2e-3 rad/s.
    #[test]
    fn general_rate_matches_finite_differences() {
        let (radius, n, m, c) = (7.0e6, 1.1e-3, 4.0e-4, 3.0);
        let kinematics = |t: f64| {
            let (st, ct) = (n * t).sin_cos();
            let (sp, cp) = (m * t).sin_cos();
            let position = Vector3::new(radius * ct, radius * st * cp, radius * st * sp + c * t * t);
            let velocity = Vector3::new(
                -radius * n * st,
                radius * (n * ct * cp - m * st * sp),
                radius * (n * ct * sp + m * st * cp) + 2.0 * c * t,
            );
            let acceleration = Vector3::new(
                -radius * n * n * ct,
                radius * (-(n * n + m * m) * st * cp - 2.0 * n * m * ct * sp),
                radius * (-(n * n + m * m) * st * sp + 2.0 * n * m * ct * cp) + 2.0 * c,
            );
            (position, velocity, acceleration)
        };
        let step = 0.01;
        let mut worst = 0.0_f64;
        let mut largest_precession = 0.0_f64;
        for index in 0..40 {
            let t = 50.0 * index as f64;
            let attitude = |time: f64| {
                let (position, velocity, _) = kinematics(time);
                *lvlh_frame_state(&position, &velocity).unwrap().matrix()
            };
            let (position, velocity, acceleration) = kinematics(t);
            let frame = lvlh_frame_state_with_acceleration(&position, &velocity, &acceleration).unwrap();
            let measured = rate_from_attitudes(&attitude(t - step), &attitude(t + step), step);
            worst = worst.max((measured - frame.ang_vel).norm());
            largest_precession = largest_precession.max(measured.z.abs());
            // The finite differences confirm ω_x = 0 (no term along x̂).
            assert!(measured.x.abs() <= 5e-13, "{measured:?}");
        }
        eprintln!("general trajectory: max |ω − ω_fd| = {worst:.3e} rad/s");
        assert!(worst <= 5e-13, "{worst}");
        // The out-of-plane term is exercised: the finite differences see a rotation about ẑ
        // comparable to the orbital rate (a formula without it, or with it along x̂, fails).
        eprintln!("general trajectory: largest |ω_z| = {largest_precession:.3e} rad/s");
        assert!(largest_precession > 1e-4);
    }

    #[test]
    fn errors() {
        let position = Vector3::new(7e6, 0.0, 0.0);
        let velocity = Vector3::new(0.0, 7.5e3, 0.0);
        assert!(matches!(
            lvlh_frame_state(&Vector3::zeros(), &velocity),
            Err(Error::InvalidValue { .. })
        ));
        // Rectilinear motion (v ∥ r, either way) and rest.
        for bad_velocity in [
            Vector3::new(3.0, 0.0, 0.0),
            Vector3::new(-3.0, 0.0, 0.0),
            Vector3::zeros(),
        ] {
            assert!(matches!(
                lvlh_frame_state(&position, &bad_velocity),
                Err(Error::InvalidValue { .. })
            ));
            assert!(matches!(
                lvlh_frame_state_with_acceleration(&position, &bad_velocity, &Vector3::zeros()),
                Err(Error::InvalidValue { .. })
            ));
        }
        // Parallel up to rounding: r × v is pure round-off.
        let along = Vector3::new(1.0, 2.0, 3.0);
        assert!(matches!(
            lvlh_frame_state(&(along * 1e6), &(along * 0.1)),
            Err(Error::InvalidValue { .. })
        ));
        for value in [f64::NAN, f64::INFINITY] {
            let bad = Vector3::new(value, 0.0, 0.0);
            assert!(matches!(
                lvlh_frame_state(&bad, &velocity),
                Err(Error::NonFinite { .. })
            ));
            assert!(matches!(
                lvlh_frame_state(&position, &bad),
                Err(Error::NonFinite { .. })
            ));
            assert!(matches!(
                lvlh_frame_state_with_acceleration(&position, &velocity, &bad),
                Err(Error::NonFinite { .. })
            ));
        }
        // The messages name the rule.
        let message = lvlh_frame_state(&position, &Vector3::zeros())
            .unwrap_err()
            .to_string();
        assert!(message.contains("angular momentum"), "{message}");
        let message = lvlh_frame_state(&Vector3::zeros(), &velocity)
            .unwrap_err()
            .to_string();
        assert!(message.contains("non-zero"), "{message}");
    }
}
