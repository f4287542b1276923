//! All-or-nothing structural operations of the World.
//!
//! An attachment in flight, an integration-frame switch or a new vehicle point computes new
//! states for many frames of a tree; with extreme but finite inputs (a pose of 1e300 m, two
//! frames 1.7e308 m apart) a derived state can overflow after the first frames have been
//! changed. Rather than a check before every write, such an operation runs inside
//! [`World::transaction`]: the parts of the World it can change are copied first, every body
//! frame's state is checked to be finite afterwards, and on any error the copy is put back, so
//! a failed call leaves the World bit-identical. The copy costs one clone of the trees; these
//! operations are rare (events, set-up), never in the step.

use super::World;
use crate::error::{Error, Result};

/// The parts of a World that a structural operation changes.
struct Saved {
    frames: crate::frame::FrameTree,
    mass: crate::mass::MassTree,
    bodies: slotmap::SlotMap<crate::handles::BodyId, crate::body::DynBody>,
    body_frame_owner: slotmap::SecondaryMap<crate::handles::FrameId, (crate::handles::BodyId, usize)>,
    integrators: slotmap::SecondaryMap<crate::handles::BodyId, crate::integ::Integrator>,
    derivatives: slotmap::SecondaryMap<crate::handles::FrameId, crate::dynamics::FrameDerivatives>,
    user_states: slotmap::SecondaryMap<crate::handles::BodyId, crate::world::UserStates>,
}

impl World {
    /// Runs `operation`; if it fails, or leaves a body frame with a non-finite state (a
    /// `NonFinite` error naming `what` and the frame), restores the World as it was.
    pub(crate) fn transaction<T>(
        &mut self,
        what: impl Fn() -> String,
        operation: impl FnOnce(&mut Self) -> Result<T>,
    ) -> Result<T> {
        let saved = Saved {
            frames: self.frames.clone(),
            mass: self.mass.clone(),
            bodies: self.bodies.clone(),
            body_frame_owner: self.body_frame_owner.clone(),
            integrators: self.integrators.clone(),
            derivatives: self.derivatives.clone(),
            user_states: self.user_states.clone(),
        };
        let result = operation(self).and_then(|value| {
            self.check_body_frames_finite(&what)?;
            Ok(value)
        });
        if result.is_err() {
            self.frames = saved.frames;
            self.mass = saved.mass;
            self.bodies = saved.bodies;
            self.body_frame_owner = saved.body_frame_owner;
            self.integrators = saved.integrators;
            self.derivatives = saved.derivatives;
            self.user_states = saved.user_states;
            // The frame tree's shape counter went back with it: the cached order of the
            // kinematic holds may have been computed for a shape that no longer exists.
            self.kinematic_order_key = None;
        }
        result
    }

    /// The body's name (its handle when it does not exist: the operation then fails on it).
    pub(crate) fn body_name_or_handle(&self, body: crate::handles::BodyId) -> String {
        self.bodies
            .get(body)
            .map_or_else(|| format!("{body:?}"), |b| b.name.clone())
    }

    /// `NonFinite` naming the first body frame whose state has an infinite or NaN element.
    fn check_body_frames_finite(&self, what: &impl Fn() -> String) -> Result<()> {
        for body in self.bodies.values() {
            for body_frame in &body.frames {
                let frame = self.frames.get(body_frame.frame)?;
                if !frame.state().is_finite() {
                    return Err(Error::NonFinite {
                        what: format!("{}: the state of frame '{}' overflows", what(), frame.name()),
                    });
                }
            }
        }
        Ok(())
    }
}
