//! Reference frames: an arena of frames addressed by typed handles, each holding its state
//! relative to its parent, and relative states between any two frames (JEOD's Reference
//! Frame Model, which the Dynamic Body Model builds on: spec §3.1.1.2–3.1.1.4, §3.3.6).
//!
//! - [`FrameState`]: position, velocity, attitude and angular velocity of one frame relative
//!   to another, with the two operations (`compose`, `inverse`) every relative state is
//!   built from.
//! - [`FrameTree`]: the arena (add, remove, re-parent, set states, query relative states).
//! - [`StateItems`]: which elements of a state (position, velocity, attitude, rate) are
//!   initialized (JEOD `RefFrameItems`).

mod items;
mod state;
mod tree;

pub use items::{StateItem, StateItems};
pub use state::FrameState;
pub use tree::{Frame, FrameId, FrameTree, Reparent};
