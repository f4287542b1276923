//! Mass bodies: mass properties, mass points, mass trees, composite properties and the
//! attachment of mass bodies to each other (JEOD's Mass Body Model as the Dynamic Body Model
//! uses it: spec §3.1.1.1, §3.2.4, §3.4.1, §3.4.5; requirement DynBody_2).
//!
//! - [`MassProperties`]: mass, CoM in the structural frame, `T_struct_body`, inertia about
//!   the CoM in body axes and its inverse.
//! - [`MassPoint`]: a named point with position and orientation in the structural frame.
//! - [`MassTree`]: the arena of mass bodies ([`MassNode`]s). Each node has core properties
//!   (itself) and composite properties (itself and all its descendants), the pose of its
//!   structural frame in its parent's structural frame, its mass points, and optionally the
//!   DynBody that owns it (a pure mass body has none).
//!
//! Composite properties are kept current: every change (attach, detach, a new core
//! property set at run time such as a fuel burn) recomputes the composites of the changed
//! node and of each of its ancestors, from their core properties and their children's
//! composites, without allocating.

mod attach;
mod composite;
mod point;
mod properties;
mod tree;

pub use crate::handles::MassId;
pub use point::{mated_point_turn, mated_pose, MassPoint};
pub use properties::MassProperties;
pub use tree::{MassNode, MassTree};

#[cfg(test)]
mod tests;
