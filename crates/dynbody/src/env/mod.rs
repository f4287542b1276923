//! The environment a body flies in: ephemerides, planetary rotation and gravity.
//!
//! - [`SphericalHarmonicField`]: a fully normalized spherical-harmonic gravity field (loaded
//!   from the tables in `data/gravity/` or from ICGEM `.gfc` files), evaluated to a chosen
//!   degree and order for potential, acceleration and gravity gradient in the body-fixed frame.
//! - [`spk`]: JPL SPK ephemeris files (types 2 and 3).
//! - [`earth_orientation`]: the Earth's orientation (IAU 2006/2000A with IERS EOP).
//! - [`moon_orientation`]: the Moon's orientation (IAU rotation elements).
//! - [`Environment`]: the installed planets, their frames and ephemeris.
//! - [`GravityControl`]: how one source acts on one body; the apparent acceleration in a
//!   moving integration frame and gravity-gradient torque.

pub mod earth_orientation;
mod environment;
mod gravity_controls;
mod gravity_field;
pub mod moon_orientation;
pub mod spk;

pub use crate::time::{EopTable, EopValues};
pub use earth_orientation::{
    EarthOrientation, EarthRotationModel, EarthSlowTerms, EopUse, EquationOfEquinoxes,
};
pub use environment::{
    default_mu, default_radius, Environment, EnvironmentSpec, EphemerisSource, EphemerisUpdate,
    PlanetRotation, PlanetSpec, SharedSpk, ROOT_FRAME,
};
pub(crate) use environment::{EnvironmentTime, NodeSnapshot};
pub(crate) use gravity_controls::{gravity_gradient_torque, ApparentGravity, IntegrationOrigin};
pub use gravity_controls::{BodyGravity, GravityControl};
pub use gravity_field::{GravitySample, SphericalHarmonicField, MAX_DEGREE};
pub use spk::{naif_id, naif_name, SpkFile, TdbSeconds};
