//! JEOD's twelve Euler sequences, as *transformation* sequences.
//!
//! A sequence names three axes in the order the rotations are applied to go from the parent
//! frame to this frame (roll = x, pitch = y, yaw = z). `yaw_pitch_roll` means: turn by the
//! first angle about z, then by the second about the new y, then by the third about the
//! newest x, so `T_parent_this = T_x(roll) · T_y(pitch) · T_z(yaw)`, where `T_k(θ)` is the
//! elementary transformation of a frame turned by +θ about its k axis
//! (`T_z(θ) = [[c, s, 0], [−s, c, 0], [0, 0, 1]]`).
//!
//! Angle ranges returned by [`EulerSequence::from_matrix`]: first and third in (−π, π];
//! second in [−π/2, π/2] for the six Tait–Bryan sequences (three different axes) and in
//! [0, π] for the six symmetric ones (first axis = third axis). At gimbal lock (second angle
//! ±π/2, respectively 0 or π) only the sum or difference of the first and third angles is
//! defined; when the cosine (Tait–Bryan) or sine (symmetric) of the second angle is below
//! 8ε the extraction returns the first angle as 0 and puts the whole rotation into the
//! third. Near but not at lock the first angle is poorly conditioned, but the third is
//! computed from the matrix with the first rotation removed, so the returned angles always
//! reproduce the matrix to round-off.
//!
//! Written by hand because no maintained crate offers JEOD's transformation-sequence naming
//! for all twelve sequences; the extraction follows the standard two-step scheme (first
//! angle from one row/column pair, third from the matrix with the first rotation removed)
//! so that it stays accurate near gimbal lock.

use serde::{Deserialize, Serialize};
use std::str::FromStr;

use super::Matrix3;
use crate::error::{Error, Result};

/// Below this value of |cos| (Tait–Bryan) or |sin| (symmetric) of the middle angle the
/// attitude is treated as gimbal-locked and the first angle is set to 0. At 8ε the error this
/// costs in the reproduced matrix (≤ 8ε) is at round-off level.
const GIMBAL_LOCK: f64 = 8.0 * f64::EPSILON;

/// One of JEOD's twelve Euler transformation sequences (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum EulerSequence {
    RollPitchYaw,
    RollYawPitch,
    PitchYawRoll,
    PitchRollYaw,
    YawRollPitch,
    YawPitchRoll,
    RollPitchRoll,
    RollYawRoll,
    PitchYawPitch,
    PitchRollPitch,
    YawRollYaw,
    YawPitchYaw,
}

impl EulerSequence {
    /// All twelve, Tait–Bryan first.
    pub const ALL: [EulerSequence; 12] = [
        Self::RollPitchYaw,
        Self::RollYawPitch,
        Self::PitchYawRoll,
        Self::PitchRollYaw,
        Self::YawRollPitch,
        Self::YawPitchRoll,
        Self::RollPitchRoll,
        Self::RollYawRoll,
        Self::PitchYawPitch,
        Self::PitchRollPitch,
        Self::YawRollYaw,
        Self::YawPitchYaw,
    ];

    /// The axes (0 = x, 1 = y, 2 = z) in the order of the transformation.
    pub fn axes(self) -> [usize; 3] {
        use EulerSequence::*;
        match self {
            RollPitchYaw => [0, 1, 2],
            RollYawPitch => [0, 2, 1],
            PitchYawRoll => [1, 2, 0],
            PitchRollYaw => [1, 0, 2],
            YawRollPitch => [2, 0, 1],
            YawPitchRoll => [2, 1, 0],
            RollPitchRoll => [0, 1, 0],
            RollYawRoll => [0, 2, 0],
            PitchYawPitch => [1, 2, 1],
            PitchRollPitch => [1, 0, 1],
            YawRollYaw => [2, 0, 2],
            YawPitchYaw => [2, 1, 2],
        }
    }

    /// JEOD's name, e.g. `"yaw_pitch_roll"`.
    pub fn name(self) -> &'static str {
        use EulerSequence::*;
        match self {
            RollPitchYaw => "roll_pitch_yaw",
            RollYawPitch => "roll_yaw_pitch",
            PitchYawRoll => "pitch_yaw_roll",
            PitchRollYaw => "pitch_roll_yaw",
            YawRollPitch => "yaw_roll_pitch",
            YawPitchRoll => "yaw_pitch_roll",
            RollPitchRoll => "roll_pitch_roll",
            RollYawRoll => "roll_yaw_roll",
            PitchYawPitch => "pitch_yaw_pitch",
            PitchRollPitch => "pitch_roll_pitch",
            YawRollYaw => "yaw_roll_yaw",
            YawPitchYaw => "yaw_pitch_yaw",
        }
    }

    /// True for the six sequences whose first and third axes coincide.
    pub fn is_symmetric(self) -> bool {
        let a = self.axes();
        a[0] == a[2]
    }

    /// `T_parent_this` for angles (rad) in the order of the sequence:
    /// `T = T_k(θ3) · T_j(θ2) · T_i(θ1)`.
    pub fn to_matrix(self, angles: [f64; 3]) -> Matrix3 {
        let [i, j, k] = self.axes();
        elementary_transformation(k, angles[2])
            * elementary_transformation(j, angles[1])
            * elementary_transformation(i, angles[0])
    }

    /// Checked version of [`Self::to_matrix`]: the angles must be finite.
    pub fn try_to_matrix(self, angles: [f64; 3], what: impl Fn() -> String) -> Result<Matrix3> {
        Error::check_finite(what, &angles)?;
        Ok(self.to_matrix(angles))
    }

    /// Angles (rad) of this sequence that reproduce `t_parent_this` (ranges and gimbal lock
    /// in the module doc). `t_parent_this` must be a rotation; validate it first when it
    /// comes from a user ([`super::validate_transformation_matrix`]).
    pub fn from_matrix(self, t_parent_this: &Matrix3) -> [f64; 3] {
        // Work with the active rotation R = Tᵀ = R_i(a) R_j(b) R_k(c), R_n(θ) = T_n(θ)ᵀ.
        let r = t_parent_this.transpose();
        let [i, j, k0] = self.axes();
        // `k` is the axis not among {i, j}; `parity` is +1 when (i, j, k) is cyclic.
        let k = 3 - i - j;
        let parity = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
        let (a, b) = if k0 != i {
            // Tait–Bryan: R[i][k] = ε sin b, R[j][k] = −ε cos b sin a, R[k][k] = cos a cos b.
            let cos_b = r[(i, i)].hypot(r[(i, j)]);
            let b = f64::atan2(parity * r[(i, k)], cos_b);
            let a = if cos_b < GIMBAL_LOCK {
                0.0
            } else {
                f64::atan2(-parity * r[(j, k)], r[(k, k)])
            };
            (a, b)
        } else {
            // Symmetric: R[i][i] = cos b, R[j][i] = sin a sin b, R[k][i] = −ε cos a sin b.
            let sin_b = r[(i, j)].hypot(r[(i, k)]);
            let b = f64::atan2(sin_b, r[(i, i)]);
            let a = if sin_b < GIMBAL_LOCK {
                0.0
            } else {
                f64::atan2(r[(j, i)], -parity * r[(k, i)])
            };
            (a, b)
        };
        // Remove the first rotation: row j of M = R_i(a)ᵀ R equals row j of R_k(c) (Tait–Bryan)
        // or of R_i(c) (symmetric), since row j of R_j(b) is e_jᵀ. Column j of R_i(a) is
        // cos a·e_j + ε sin a·e_k, so M[j][n] = cos a·R[j][n] + ε sin a·R[k][n].
        let (sa, ca) = a.sin_cos();
        let m = |n: usize| ca * r[(j, n)] + parity * sa * r[(k, n)];
        let c = if k0 != i {
            // R_k(c)[j][j] = cos c, R_k(c)[j][i] = ε sin c.
            f64::atan2(parity * m(i), m(j))
        } else {
            // R_i(c)[j][j] = cos c, R_i(c)[j][k] = −ε sin c.
            f64::atan2(-parity * m(k), m(j))
        };
        [a, b, c]
    }
}

impl std::fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for EulerSequence {
    type Err = Error;

    /// Parses JEOD's names (`"yaw_pitch_roll"`, case-insensitive).
    fn from_str(s: &str) -> Result<Self> {
        let lower = s.trim().to_ascii_lowercase();
        Self::ALL
            .into_iter()
            .find(|q| q.name() == lower)
            .ok_or_else(|| Error::UnknownName {
                kind: "Euler sequence",
                name: s.to_string(),
            })
    }
}

/// The elementary transformation `T_n(θ)` of a frame turned by +θ (rad) about its axis `n`.
pub(crate) fn elementary_transformation(axis: usize, angle: f64) -> Matrix3 {
    let (s, c) = angle.sin_cos();
    match axis {
        0 => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c),
        1 => Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c),
        _ => Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{LeftQuaternion, Vector3};

    #[test]
    fn names_round_trip_and_unknown_name_is_an_error() {
        for q in EulerSequence::ALL {
            assert_eq!(q.name().parse::<EulerSequence>().unwrap(), q);
        }
        assert!(matches!(
            "yaw_yaw_yaw".parse::<EulerSequence>(),
            Err(Error::UnknownName {
                kind: "Euler sequence",
                ..
            })
        ));
    }

    /// The elementary transformation about z agrees with the left-quaternion convention:
    /// a frame turned +θ about z.
    #[test]
    fn elementary_transformation_is_a_frame_turned_positively() {
        for axis in 0..3 {
            let mut u = Vector3::zeros();
            u[axis] = 1.0;
            let q = LeftQuaternion::from_axis_angle(u, 0.8, || "q".into()).unwrap();
            assert!((elementary_transformation(axis, 0.8) - q.matrix()).abs().max() < 1e-15);
        }
    }

    /// yaw_pitch_roll is z, then y, then x: T = T_x(roll) T_y(pitch) T_z(yaw).
    #[test]
    fn yaw_pitch_roll_is_z_then_y_then_x() {
        let angles = [0.3, -0.2, 1.1];
        let t = EulerSequence::YawPitchRoll.to_matrix(angles);
        let expected = elementary_transformation(0, 1.1)
            * elementary_transformation(1, -0.2)
            * elementary_transformation(2, 0.3);
        assert!((t - expected).abs().max() < 1e-15);
        // A pure 90° yaw maps parent x onto this frame's −y (`docs/conventions.md`).
        let t = EulerSequence::YawPitchRoll.to_matrix([std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
        assert!((t * Vector3::x() + Vector3::y()).norm() < 1e-15);
    }
}
