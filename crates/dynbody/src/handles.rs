//! Typed handles of the engine's arenas.
//!
//! Objects refer to each other by these handles, never by references. Each is
//! a generational `slotmap` key: cheap to copy, and a handle of a removed object is detected
//! ([`crate::Error::StaleHandle`]) rather than aliasing a newer object.

use slotmap::new_key_type;

new_key_type! {
    /// Handle of a reference frame in a [`crate::frame::FrameTree`].
    pub struct FrameId;
    /// Handle of a mass body (a node of the mass tree) in a [`crate::mass::MassTree`].
    pub struct MassId;
    /// Handle of a DynBody (the dynamic body that owns a mass node; spec §3.1.1.1).
    pub struct BodyId;
}
