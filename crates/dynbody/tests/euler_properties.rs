//! Quaternion ↔ matrix ↔ Euler round trips for all twelve sequences, including at and near
//! gimbal lock.

mod common;

use common::attitude_strategy;
use dynbody::math::{EulerSequence, LeftQuaternion, Matrix3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Elementary transformation of a frame turned +θ about axis n, written out independently.
fn elementary(n: usize, a: f64) -> Matrix3 {
    let (s, c) = a.sin_cos();
    let mut m = Matrix3::identity();
    let (i, j) = ((n + 1) % 3, (n + 2) % 3);
    m[(i, i)] = c;
    m[(j, j)] = c;
    m[(i, j)] = s;
    m[(j, i)] = -s;
    m
}

fn independent_matrix(seq: EulerSequence, angles: [f64; 3]) -> Matrix3 {
    let [i, j, k] = seq.axes();
    elementary(k, angles[2]) * elementary(j, angles[1]) * elementary(i, angles[0])
}

fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

/// Matrix products of three rotations carry a few ulps per element: 1e-14 absolute on
/// elements of magnitude ≤ 1 is ~45 ulps.
const MATRIX_TOLERANCE: f64 = 1e-14;

fn sequence_strategy() -> impl Strategy<Value = EulerSequence> {
    (0usize..12).prop_map(|i| EulerSequence::ALL[i])
}

/// Middle angle for the sequence's range, at least 1e-2 rad from gimbal lock.
fn away_from_lock(seq: EulerSequence, u: f64) -> f64 {
    if seq.is_symmetric() {
        0.01 + u * (PI - 0.02)
    } else {
        -FRAC_PI_2 + 0.01 + u * (PI - 0.02)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// angles → matrix → angles returns the same angles (mod 2π) away from gimbal lock, and
    /// the engine's matrix equals the independent product of elementary transformations.
    /// Angle error is ~ε/|sin or cos of the middle angle| ≤ 2.2e-16/1e-2: tolerance 1e-12.
    #[test]
    fn euler_angles_round_trip(seq in sequence_strategy(), a in -PI..PI, u in 0.0f64..1.0, c in -PI..PI) {
        let angles = [a, away_from_lock(seq, u), c];
        let m = seq.to_matrix(angles);
        prop_assert!((m - independent_matrix(seq, angles)).amax() < MATRIX_TOLERANCE);
        let back = seq.from_matrix(&m);
        for n in 0..3 {
            prop_assert!(wrap(back[n] - angles[n]).abs() < 1e-12,
                "{seq}: angle {n}: {} vs {}", back[n], angles[n]);
        }
    }

    /// matrix → angles → matrix reproduces any rotation, for every sequence; and
    /// quaternion → matrix → quaternion reproduces the attitude.
    #[test]
    fn any_attitude_round_trips(seq in sequence_strategy(), q in attitude_strategy()) {
        let m = q.matrix();
        let angles = seq.from_matrix(&m);
        prop_assert!((seq.to_matrix(angles) - m).amax() < MATRIX_TOLERANCE, "{seq}");
        let q2 = LeftQuaternion::from_matrix(&m, || "m".into()).unwrap();
        prop_assert!(q.angle_to(&q2) < 1e-14);
        prop_assert!((q2.matrix() - m).amax() < MATRIX_TOLERANCE);
    }

    /// At and near gimbal lock (middle angle at the singular value ± 10⁻¹⁵…10⁻³ rad) the
    /// extracted angles still reproduce the matrix to round-off.
    #[test]
    fn near_gimbal_lock_reproduces_the_matrix(
        seq in sequence_strategy(), a in -PI..PI, c in -PI..PI,
        exponent in -15.0f64..-3.0, sign in prop::bool::ANY, upper in prop::bool::ANY, exact in prop::bool::ANY,
    ) {
        let lock = match (seq.is_symmetric(), upper) {
            (true, true) => PI,
            (true, false) => 0.0,
            (false, true) => FRAC_PI_2,
            (false, false) => -FRAC_PI_2,
        };
        let offset = if exact { 0.0 } else if sign { 10f64.powf(exponent) } else { -(10f64.powf(exponent)) };
        let angles = [a, lock + offset, c];
        let m = seq.to_matrix(angles);
        let back = seq.from_matrix(&m);
        prop_assert!(back.iter().all(|x| x.is_finite()));
        prop_assert!((seq.to_matrix(back) - m).amax() < MATRIX_TOLERANCE,
            "{seq} at lock {lock} + {offset:e}: {:e}", (seq.to_matrix(back) - m).amax());
    }
}

/// Exactly at gimbal lock the first angle is returned as 0 and the third carries the rotation.
#[test]
fn exact_gimbal_lock_puts_rotation_in_third_angle() {
    let m = EulerSequence::YawPitchRoll.to_matrix([0.3, FRAC_PI_2, 0.0]);
    let back = EulerSequence::YawPitchRoll.from_matrix(&m);
    assert!(back[0].abs() < 1e-15, "first angle {}", back[0]);
    assert!((back[1] - FRAC_PI_2).abs() < 1e-7, "second angle {}", back[1]);
    assert!((EulerSequence::YawPitchRoll.to_matrix(back) - m).amax() < MATRIX_TOLERANCE);
}
