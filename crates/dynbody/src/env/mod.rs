//! The environment a body flies in: gravity fields of central bodies.
//!
//! - [`SphericalHarmonicField`]: a fully normalized spherical-harmonic gravity field (loaded
//!   from the tables in `data/gravity/` or from ICGEM `.gfc` files), evaluated to a chosen
//!   degree and order for potential, acceleration and gravity gradient in the body-fixed frame.

mod gravity_field;

pub use gravity_field::{GravitySample, SphericalHarmonicField, MAX_DEGREE};
