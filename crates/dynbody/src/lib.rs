//! # dynbody
//!
//! A spacecraft rigid-body dynamics engine: the Dynamic Body Model of NASA's JEOD (the spec,
//! `jeod_dyn_body_model.md`) rebuilt in memory-safe Rust.
//!
//! Modules, lower layers first (see `ARCHITECTURE.md`):
//! - [`math`]: vectors, transformation matrices, JEOD left quaternions, Euler sequences,
//!   inertia tensors;
//! - [`time`]: epochs and time scales (hifitime), the exact simulation clock;
//! - [`frame`]: the reference-frame tree and relative states;
//! - [`error`]: the one error type.
//!
//! The engine does no printing and has no global state. Conventions (units, frames,
//! quaternions, Euler sequences, time scales): `docs/conventions.md`.

#![warn(missing_docs)]

pub mod error;
pub mod frame;
pub mod math;
pub mod time;

pub use error::{Error, Result};
