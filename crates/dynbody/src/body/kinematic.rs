//! Kinematic attachment of a DynBody to any reference frame (spec §3.1.1.5, §3.4.5
//! `attach_to_frame`; requirement DynBody_9.2): the body is held rigidly to the frame, its
//! mass tree is unchanged, and no conservation law is applied. Detaching releases it with
//! the frame's motion at that instant.

use serde::{Deserialize, Serialize};

use crate::handles::FrameId;
use crate::math::Pose;

/// A kinematic attachment: `body_frame` (a body frame of the root body's tree) held at
/// `offset` (its pose in `reference`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KinematicLink {
    /// The frame the body is held to.
    pub reference: FrameId,
    /// The body frame that is held.
    pub body_frame: FrameId,
    /// Its pose in `reference`.
    pub offset: Pose,
}
