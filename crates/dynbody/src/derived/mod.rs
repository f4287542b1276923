//! Derived states: quantities JEOD computes from a vehicle's state for output and for
//! other models, without feeding back into the dynamics (JEOD's Derived State Model: the
//! LVLH, NED and planetary — latitude, longitude, altitude — derived states).
//!
//! Everything here is a pure function of states and shapes; nothing is stored or
//! registered. Units are SI (m, m/s, m/s², rad, rad/s) and states follow
//! `docs/conventions.md`: a [`FrameState`](crate::frame::FrameState) of frame B relative to
//! frame A has B's origin and its velocity in A's axes, the attitude `T_A_B`
//! (`v_B = T_A_B · v_A`, rows = B's axes in A) and B's angular velocity relative to A in B's
//! axes.
//!
//! - [`geodetic`]: planet shapes ([`PlanetShape`]: sphere or oblate ellipsoid, WGS-84) and
//!   the conversions between planet-fixed Cartesian positions and [`Geodetic`] coordinates
//!   (geodetic latitude on an ellipsoid, geocentric on a sphere; east longitude in (−π, π];
//!   altitude along the normal), the inverse solved to `f64` round-off everywhere from the
//!   centre region out.
//! - [`ned`]: North–East–Down frames (`x` north, `y` east, `z` down along the ellipsoid
//!   normal, `−r̂` on a sphere) of a site or at a vehicle's geodetic sub-point, relative to
//!   the planet-fixed frame.
//! - [`lvlh`]: the LVLH frame of a vehicle relative to the planet's inertial frame (`z`
//!   towards the planet centre, `y` against the orbital angular momentum, `x = y × z`),
//!   with its Keplerian angular velocity or the exact one for a given acceleration.

pub mod geodetic;
pub mod lvlh;
pub mod ned;

pub use geodetic::{Geodetic, PlanetShape, WGS84_EQUATORIAL_RADIUS, WGS84_FLATTENING};
pub use lvlh::{
    curvilinear_from_rectilinear, lvlh_frame_state, lvlh_frame_state_with_acceleration,
    rectilinear_from_curvilinear,
};
pub use ned::{ned_frame_state, ned_of_point, ned_transform};
