//! The environment a body flies in: ephemerides, planetary rotation and gravity fields.
//!
//! - [`SphericalHarmonicField`]: a fully normalized spherical-harmonic gravity field (loaded
//!   from the tables in `data/gravity/` or from ICGEM `.gfc` files), evaluated to a chosen
//!   degree and order for potential, acceleration and gravity gradient in the body-fixed frame.
//! - [`spk`]: JPL SPK ephemeris files (types 2 and 3).
//! - [`earth_orientation`]: the Earth's orientation (IAU 2006/2000A with IERS EOP).
//! - [`moon_orientation`]: the Moon's orientation (IAU rotation elements).

mod gravity_field;
pub mod earth_orientation;
pub mod moon_orientation;
pub mod spk;

pub use gravity_field::{GravitySample, SphericalHarmonicField, MAX_DEGREE};
