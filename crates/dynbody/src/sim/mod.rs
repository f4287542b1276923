//! The World (JEOD's dynamics manager): the one owner of every frame, mass body and
//! DynBody, addressed by handles and, at the edge, by names.

pub(crate) mod world;

pub use world::World;
