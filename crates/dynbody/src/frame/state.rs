//! The state of one frame relative to another, and the algebra of relative states.
//!
//! Fields follow JEOD's `RefFrameState` (`docs/conventions.md`). For "the state of frame B relative
//! to frame A":
//! - `position`: m, B's origin relative to A's origin, in A's axes;
//! - `velocity`: m/s, time derivative of `position` as seen in A, in A's axes;
//! - `attitude`: `T_A_B` (left quaternion and matrix, kept consistent);
//! - `ang_vel`: rad/s, B's angular velocity relative to A, in B's axes.
//!
//! [`FrameState::compose`] and [`FrameState::inverse`] are the two operations from which any
//! relative state is built (they generalise the forward and reverse propagations of spec
//! §3.3.6, eqs. 3.20–3.27, to a moving offset: with `v_BC = 0` and `ω_BC = 0`, `compose` is
//! exactly eqs. 3.20–3.23).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::{validate_transformation_matrix, LeftQuaternion, Matrix3, Pose, Vector3};

/// Translational and rotational state of a frame relative to a reference frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrameState {
    /// Position of this frame's origin relative to the reference origin (m), reference axes.
    pub position: Vector3,
    /// Velocity: derivative of `position` in the reference frame (m/s), reference axes.
    pub velocity: Vector3,
    attitude: LeftQuaternion,
    t_parent_this: Matrix3,
    /// Angular velocity of this frame relative to the reference (rad/s), this frame's axes.
    pub ang_vel: Vector3,
}

impl Default for FrameState {
    fn default() -> Self {
        Self::identity()
    }
}

impl FrameState {
    /// Coincident, aligned, at rest.
    pub fn identity() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            attitude: LeftQuaternion::identity(),
            t_parent_this: Matrix3::identity(),
            ang_vel: Vector3::zeros(),
        }
    }

    /// A state from its four elements (units and frames as in the field docs). The vectors
    /// are checked to be finite; `what` names the owner in the error.
    pub fn new(
        position: Vector3,
        velocity: Vector3,
        attitude: LeftQuaternion,
        ang_vel: Vector3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        let mut s = Self::identity();
        s.set_position(position, &what)?;
        s.set_velocity(velocity, &what)?;
        s.set_attitude(attitude);
        s.set_ang_vel(ang_vel, &what)?;
        Ok(s)
    }

    /// True when every element (position, velocity, angular velocity, the attitude matrix)
    /// is finite: a state derived from finite states can still overflow.
    pub fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(self.velocity.iter())
            .chain(self.ang_vel.iter())
            .chain(self.t_parent_this.iter())
            .all(|v| v.is_finite())
    }

    /// The attitude `T_reference_this` as a left quaternion.
    pub fn attitude(&self) -> &LeftQuaternion {
        &self.attitude
    }

    /// The attitude as the transformation matrix `T_reference_this`.
    pub fn matrix(&self) -> &Matrix3 {
        &self.t_parent_this
    }

    /// Sets the position (m, reference axes); rejects NaN or infinity.
    pub fn set_position(&mut self, position: Vector3, what: impl Fn() -> String) -> Result<()> {
        Error::check_finite(|| format!("{} position", what()), position.as_slice())?;
        self.position = position;
        Ok(())
    }

    /// Sets the velocity (m/s, reference axes); rejects NaN or infinity.
    pub fn set_velocity(&mut self, velocity: Vector3, what: impl Fn() -> String) -> Result<()> {
        Error::check_finite(|| format!("{} velocity", what()), velocity.as_slice())?;
        self.velocity = velocity;
        Ok(())
    }

    /// Sets the attitude; the matrix is recomputed from the quaternion.
    pub fn set_attitude(&mut self, attitude: LeftQuaternion) {
        self.attitude = attitude;
        self.t_parent_this = attitude.matrix();
    }

    /// Sets the attitude from `T_reference_this`, validated as a rotation.
    pub fn set_attitude_matrix(&mut self, t: &Matrix3, what: impl Fn() -> String) -> Result<()> {
        validate_transformation_matrix(t, || format!("{} attitude matrix", what()))?;
        self.attitude = LeftQuaternion::from_matrix_unchecked(t);
        self.t_parent_this = self.attitude.matrix();
        Ok(())
    }

    /// Sets the angular velocity (rad/s, this frame's axes); rejects NaN or infinity.
    pub fn set_ang_vel(&mut self, ang_vel: Vector3, what: impl Fn() -> String) -> Result<()> {
        Error::check_finite(|| format!("{} angular velocity", what()), ang_vel.as_slice())?;
        self.ang_vel = ang_vel;
        Ok(())
    }

    /// Given `b_in_a` (B relative to A) and `c_in_b` (C relative to B), the state of C
    /// relative to A (formulas at [`Kinematics::compose`]).
    pub fn compose(b_in_a: &FrameState, c_in_b: &FrameState) -> FrameState {
        let k = Kinematics::of(b_in_a).compose(&Kinematics::of(c_in_b));
        FrameState {
            position: k.position,
            velocity: k.velocity,
            attitude: b_in_a.attitude.then(&c_in_b.attitude),
            t_parent_this: k.t_parent_this,
            ang_vel: k.ang_vel,
        }
    }

    /// The state of a frame C fixed in this frame B at `c_in_b` (no relative motion), given
    /// `self` = B relative to A: C relative to A by [`Self::compose`] with `v_BC = ω_BC = 0`,
    /// which is spec eqs. 3.20–3.23 (forward propagation; a reverse propagation, eqs.
    /// 3.24–3.27, is this with the inverted pose).
    pub fn offset_by(&self, c_in_b: &Pose) -> FrameState {
        let mut k = Kinematics {
            position: *c_in_b.position(),
            velocity: Vector3::zeros(),
            t_parent_this: *c_in_b.matrix(),
            ang_vel: Vector3::zeros(),
        };
        k.prepend(&self.position, &self.velocity, &self.t_parent_this, &self.ang_vel);
        k.into_state()
    }

    /// [`Self::offset_by`] when the offset's quaternion `q_b_c` is known (cached): the
    /// attitude is the quaternion product, not an extraction from the composed matrix.
    #[inline]
    pub(crate) fn offset_by_known(&self, c_in_b: &Pose, q_b_c: &LeftQuaternion) -> FrameState {
        let mut k = Kinematics {
            position: *c_in_b.position(),
            velocity: Vector3::zeros(),
            t_parent_this: *c_in_b.matrix(),
            ang_vel: Vector3::zeros(),
        };
        k.prepend(&self.position, &self.velocity, &self.t_parent_this, &self.ang_vel);
        FrameState {
            position: k.position,
            velocity: k.velocity,
            attitude: self.attitude.then(q_b_c),
            t_parent_this: k.t_parent_this,
            ang_vel: k.ang_vel,
        }
    }

    /// Copies the given items from `other` (the rest of `self` is unchanged).
    pub(crate) fn copy_items(&mut self, other: &FrameState, items: super::StateItems) {
        use super::StateItems;
        if items.contains(StateItems::POSITION) {
            self.position = other.position;
        }
        if items.contains(StateItems::VELOCITY) {
            self.velocity = other.velocity;
        }
        if items.contains(StateItems::ATTITUDE) {
            self.attitude = other.attitude;
            self.t_parent_this = other.t_parent_this;
        }
        if items.contains(StateItems::RATE) {
            self.ang_vel = other.ang_vel;
        }
    }

    /// Given B relative to A (`self`), the state of A relative to B:
    /// - `r_BA = −T_AB r_AB`
    /// - `v_BA = −T_AB v_AB − ω_AB × r_BA`  (derivative as seen in B)
    /// - `T_BA = T_ABᵀ`
    /// - `ω_BA = −T_ABᵀ ω_AB`  (A's axes)
    pub fn inverse(&self) -> FrameState {
        let k = Kinematics::of(self).inverse();
        FrameState {
            position: k.position,
            velocity: k.velocity,
            attitude: self.attitude.conjugate(),
            t_parent_this: k.t_parent_this,
            ang_vel: k.ang_vel,
        }
    }
}

/// A relative state carried as matrix and vectors only, for chains of compositions: the
/// quaternion is extracted once at the end ([`Kinematics::into_state`]) instead of being
/// multiplied along at every link.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kinematics {
    pub position: Vector3,
    pub velocity: Vector3,
    pub t_parent_this: Matrix3,
    pub ang_vel: Vector3,
}

impl Kinematics {
    #[inline]
    pub fn of(s: &FrameState) -> Self {
        Self {
            position: s.position,
            velocity: s.velocity,
            t_parent_this: s.t_parent_this,
            ang_vel: s.ang_vel,
        }
    }

    /// `self` = B relative to A, `c_in_b` = C relative to B; returns C relative to A
    /// (formulas at [`Kinematics::prepend`]).
    #[inline]
    pub fn compose(&self, c_in_b: &Kinematics) -> Kinematics {
        let mut out = *c_in_b;
        out.prepend(&self.position, &self.velocity, &self.t_parent_this, &self.ang_vel);
        out
    }

    /// In place, `self` ← (B relative to A) ∘ `self`, where `self` is C relative to B and
    /// the arguments are B's state relative to A (r_AB, v_AB in A; T_AB; ω_AB in B):
    /// - `r_AC = r_AB + T_ABᵀ r_BC`
    /// - `v_AC = v_AB + T_ABᵀ (v_BC + ω_AB × r_BC)`
    /// - `T_AC = T_BC T_AB`
    /// - `ω_AC = T_BC ω_AB + ω_BC`  (C's axes)
    ///
    /// In place so that chains of compositions copy nothing (a returned 120-byte struct cost
    /// a `memcpy` per link in the relative-state benchmark).
    #[inline(always)]
    pub fn prepend(&mut self, r_ab: &Vector3, v_ab: &Vector3, t_ab: &Matrix3, w_ab: &Vector3) {
        let transport = self.velocity + w_ab.cross(&self.position);
        self.velocity = v_ab + t_ab.tr_mul(&transport);
        self.position = r_ab + t_ab.tr_mul(&self.position);
        self.ang_vel += self.t_parent_this * w_ab;
        self.t_parent_this *= t_ab;
    }

    /// `self` = B relative to A; returns A relative to B (formulas at [`FrameState::inverse`]).
    #[inline]
    pub fn inverse(&self) -> Kinematics {
        let t = &self.t_parent_this;
        let position = -(t * self.position);
        Kinematics {
            velocity: -(t * self.velocity) - self.ang_vel.cross(&position),
            position,
            t_parent_this: t.transpose(),
            ang_vel: -t.tr_mul(&self.ang_vel),
        }
    }

    /// The state, with the quaternion extracted from the composed matrix (the two agree to
    /// round-off; the matrix is kept as composed rather than rebuilt from the quaternion).
    #[inline]
    pub fn into_state(self) -> FrameState {
        let attitude = LeftQuaternion::from_matrix_unchecked(&self.t_parent_this);
        FrameState {
            position: self.position,
            velocity: self.velocity,
            t_parent_this: self.t_parent_this,
            attitude,
            ang_vel: self.ang_vel,
        }
    }
}
