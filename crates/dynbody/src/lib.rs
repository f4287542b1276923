//! # dynbody
//!
//! A spacecraft rigid-body dynamics engine: the Dynamic Body Model of NASA's JEOD (the spec,
//! `jeod_dyn_body_model.md`) rebuilt in memory-safe Rust.
//!
//! Modules, lower layers first (see `ARCHITECTURE.md`):
//! - [`math`]: vectors, transformation matrices, JEOD left quaternions, Euler sequences,
//!   inertia tensors;
//! - [`orbit`]: Keplerian orbital elements to and from states, Kepler's equation, JEOD's element sets;
//! - [`time`]: epochs and time scales (hifitime), the exact simulation clock;
//! - [`frame`]: the reference-frame tree and relative states;
//! - [`mass`]: mass properties, mass points, mass trees, composite properties, attach/detach;
//! - [`handles`]: the typed handles of the arenas;
//! - [`body`]: DynBody: body frames, vehicle points, staged state setting and
//!   propagation, the integration frame and its switch, initialization-time attachment;
//! - [`loads`]: forces, torques and wrenches in three categories, collected across a tree;
//! - [`env`]: the environment — JPL ephemerides, planetary frames and rotation, gravity
//!   fields, per-body gravity controls and the apparent gravity in moving frames;
//! - [`derived`]: derived states — geodetic coordinates and planet shapes, NED and LVLH frames;
//! - [`dynamics`]: equations of motion (composite- or structure-integrated), gravity hook,
//!   vehicle-point accelerations;
//! - [`integ`]: fixed-step integrators of a body's translational and rotational state;
//! - [`scenario`]: TOML scenario files (serde, located errors) built into simulations;
//! - [`actions`]: body actions and staged initialization (states relative to any frame,
//!   LVLH, NED, orbital elements; order-independent resolution);
//! - [`sim`]: the World that owns frames, mass bodies and DynBodies;
//! - [`error`]: the one error type.
//!
//! ```
//! use dynbody::frame::FrameTree;
//! use dynbody::math::{LeftQuaternion, Vector3};
//!
//! let mut tree = FrameTree::new();
//! let earth = tree.add_frame("Earth.inertial", None, true)?;
//! let body = tree.add_frame("body", Some(earth), false)?;
//! tree.set_attitude(body, LeftQuaternion::from_axis_angle(Vector3::z(), 0.5, || "body".into())?)?;
//! tree.set_position(body, Vector3::new(7.0e6, 0.0, 0.0))?;
//! let state = tree.relative_state(earth, body)?; // Earth's origin as seen from the body
//! assert!((state.position.norm() - 7.0e6).abs() < 1e-6);
//! # Ok::<(), dynbody::Error>(())
//! ```
//!
//! The engine does no printing and has no global state. Conventions (units, frames,
//! quaternions, Euler sequences, time scales): `docs/conventions.md`.

#![warn(missing_docs)]

pub mod actions;
pub mod body;
pub mod data_file;
pub mod derived;
pub mod dynamics;
pub mod env;
pub mod error;
pub mod forces;
pub mod frame;
pub mod handles;
pub mod integ;
pub mod loads;
pub mod mass;
pub mod math;
pub mod orbit;
pub mod scenario;
pub mod sim;
pub mod time;
pub mod world;

pub use error::{Error, Result};
pub use world::World;
