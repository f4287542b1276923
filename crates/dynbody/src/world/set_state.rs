//! Staged state setting (spec §3.4.16: set_position, set_velocity, set_attitude_*,
//! set_attitude_rate, set_state, set_state_source; DynBody_5.1, _5.3).
//!
//! Each setter writes the given items into a body frame's state (relative to the
//! integration frame, in the conventions of `docs/conventions.md`), marks them initialized
//! there and makes that frame the definitive source of those items for the whole rigid tree;
//! [`World::propagate_state`] then carries them everywhere.

use super::World;
use crate::body::StateItems;
use crate::error::{Error, Result};
use crate::frame::FrameState;
use crate::handles::{BodyId, FrameId};
use crate::math::{LeftQuaternion, Matrix3, Vector3};

impl World {
    /// Sets the position (m, integration-frame axes) of body frame `frame` relative to the
    /// integration frame.
    pub fn set_position(&mut self, body: BodyId, frame: FrameId, position: Vector3) -> Result<()> {
        let mut s = FrameState::identity();
        s.set_position(position, || self.frame_label(frame))?;
        self.set_state(body, StateItems::POSITION, &s, frame)
    }

    /// Sets the velocity (m/s, integration-frame axes, derivative in the integration frame).
    pub fn set_velocity(&mut self, body: BodyId, frame: FrameId, velocity: Vector3) -> Result<()> {
        let mut s = FrameState::identity();
        s.set_velocity(velocity, || self.frame_label(frame))?;
        self.set_state(body, StateItems::VELOCITY, &s, frame)
    }

    /// Sets the attitude from a left quaternion `Q_integration_frame`.
    pub fn set_attitude(&mut self, body: BodyId, frame: FrameId, attitude: LeftQuaternion) -> Result<()> {
        let mut s = FrameState::identity();
        s.set_attitude(attitude);
        self.set_state(body, StateItems::ATTITUDE, &s, frame)
    }

    /// Sets the attitude from a right quaternion (scalar first; the conjugate of the left).
    pub fn set_attitude_right_quaternion(&mut self, body: BodyId, frame: FrameId, q: [f64; 4]) -> Result<()> {
        let attitude = LeftQuaternion::from_right_scalar_first(q, || {
            format!("{} right quaternion", self.frame_label(frame))
        })?;
        self.set_attitude(body, frame, attitude)
    }

    /// Sets the attitude from the transformation matrix `T_integration_frame_frame`.
    pub fn set_attitude_matrix(&mut self, body: BodyId, frame: FrameId, t: &Matrix3) -> Result<()> {
        let mut s = FrameState::identity();
        s.set_attitude_matrix(t, || self.frame_label(frame))?;
        self.set_state(body, StateItems::ATTITUDE, &s, frame)
    }

    /// Sets the angular velocity (rad/s, this frame's axes) relative to the integration frame.
    pub fn set_attitude_rate(&mut self, body: BodyId, frame: FrameId, ang_vel: Vector3) -> Result<()> {
        let mut s = FrameState::identity();
        s.set_ang_vel(ang_vel, || self.frame_label(frame))?;
        self.set_state(body, StateItems::RATE, &s, frame)
    }

    /// Sets the `items` of `frame`'s state from `state` (relative to the integration frame)
    /// and makes `frame` their source. `frame` must be a body frame of `body`'s tree.
    pub fn set_state(
        &mut self,
        body: BodyId,
        items: StateItems,
        state: &FrameState,
        frame: FrameId,
    ) -> Result<()> {
        let (owner, index, root) = self.check_body_frame(body, frame)?;
        for v in [&state.position, &state.velocity, &state.ang_vel] {
            Error::check_finite(|| format!("state of {}", self.frame_label(frame)), v.as_slice())?;
        }
        if let Some(target) = self.frames.state_mut(frame) {
            target.copy_items(state, items);
        }
        let b = &mut self.bodies[owner];
        b.frames[index].items = b.frames[index].items.with(items);
        for item in items.iter() {
            self.bodies[root].sources[item.index()] = Some(frame);
        }
        Ok(())
    }

    /// Makes `frame` the definitive source of `items` without setting them (spec §3.4.16:
    /// for when one frame is known to be right and the others are not). The items must
    /// already be initialized in `frame`.
    pub fn set_state_source(&mut self, body: BodyId, items: StateItems, frame: FrameId) -> Result<()> {
        let (owner, index, root) = self.check_body_frame(body, frame)?;
        let have = self.bodies[owner].frames[index].items;
        if !have.contains(items) {
            return Err(Error::IncompleteState {
                body: self.bodies[root].name.clone(),
                operation: "set_state_source".into(),
                frame: self.frame_name(frame),
                missing: items.without(have).to_string(),
                initialized: have.to_string(),
            });
        }
        for item in items.iter() {
            self.bodies[root].sources[item.index()] = Some(frame);
        }
        Ok(())
    }

    /// Which state items of a body frame are initialized (DynBody_5.3). A frame that is not
    /// a body frame is an error (it has no such record), to catch a wrong name early.
    pub fn initialized_items(&self, frame: FrameId) -> Result<StateItems> {
        match self.body_frame_owner.get(frame) {
            Some(&(body, index)) => Ok(self.bodies[body].frames[index].items),
            None => Err(Error::InvalidValue {
                what: self.frame_label(frame),
                rule: "it is not a body frame, so it has no initialized-items record".into(),
            }),
        }
    }

    /// `(owner body, frame index, root body)` of a body frame in `body`'s tree.
    pub(crate) fn check_body_frame(&self, body: BodyId, frame: FrameId) -> Result<(BodyId, usize, BodyId)> {
        let b = self.body(body)?;
        self.frames.get(frame)?;
        let Some(&(owner, index)) = self.body_frame_owner.get(frame) else {
            return Err(Error::FrameNotOfBody {
                frame: self.frame_name(frame),
                body: b.name.clone(),
                reason: "it is not a body frame".into(),
            });
        };
        let root = self.root_body(body)?;
        if self.root_body(owner)? != root {
            return Err(Error::FrameNotOfBody {
                frame: self.frame_name(frame),
                body: b.name.clone(),
                reason: format!(
                    "it belongs to body '{}', which is not attached to '{}'",
                    self.bodies[owner].name, b.name
                ),
            });
        }
        Ok((owner, index, root))
    }

    /// The frame's bare name (for messages that quote it themselves).
    pub(crate) fn frame_name(&self, frame: FrameId) -> String {
        match self.frames.name(frame) {
            Ok(name) => name.to_string(),
            Err(_) => format!("{frame:?}"),
        }
    }

    /// `frame '<name>'`, for messages that do not quote the frame.
    pub(crate) fn frame_label(&self, frame: FrameId) -> String {
        match self.frames.name(frame) {
            Ok(name) => format!("frame '{name}'"),
            Err(_) => format!("frame {frame:?}"),
        }
    }
}
