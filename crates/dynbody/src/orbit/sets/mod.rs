//! JEOD's numbered orbital element sets: six numbers each, in JEOD's order, that fix an orbit
//! and the body's place on it.
//!
//! | set | values, in order | orbits |
//! |---|---|---|
//! | 1 | a, e, i, Ω, ω, time since periapsis | elliptic, hyperbolic |
//! | 2 | a, e, i, Ω, ω, mean anomaly M | elliptic, hyperbolic |
//! | 3 | p, e, i, Ω, ω, true anomaly ν | any, including parabolic |
//! | 4 | i, Ω, periapsis altitude, apoapsis altitude, ω, ν | elliptic |
//! | 5 | i, Ω, periapsis altitude, apoapsis altitude, ω, time since periapsis | elliptic |
//! | 6 | a, i, Ω, argument of latitude u, radius r, radial velocity ṙ | elliptic, hyperbolic |
//! | 10 | a, e, i, ν, Ω, ω | elliptic, hyperbolic |
//! | 11 | apoapsis altitude, periapsis altitude, i, ν, Ω, ω | elliptic |
//!
//! Angles in rad, lengths in m, times in s, ṙ in m/s; altitudes are above the planet's
//! equatorial radius R (radius = R + altitude). The angles and the state are in the axes of
//! one frame (see the [module doc](super)); ranges and singular-case conventions of the
//! values produced by [`ElementSet::from_state`] are those of
//! [`OrbitalElements`](super::OrbitalElements).
//!
//! Computation paths: 1 and 2 solve Kepler's equation (`M = n t` for set 1) and continue as
//! 10; 10 goes through the perifocal frame with `p = a(1 − e²)`; 3 directly with p; 4 turns the
//! altitudes into `a = (r_a + r_p)/2`, `e = (r_a − r_p)/(r_a + r_p)` and continues as 10, 5
//! likewise as 1; 11 turns them into `p = 2 r_a r_p/(r_a + r_p)` and the same e and continues
//! as 3, so that 4 and 11 check each other; 6 uses vis-viva, `v² = μ(2/r − 1/a)`, the
//! tangential speed `v_t = √(v² − ṙ²)`, `h = r v_t`, `p = h²/μ`, `e cos ν = p/r − 1`,
//! `e sin ν = ṙ h/μ`, `ω = u − ν`, and continues as 3.
//!
//! # Source files
//!
//! - `kind`: [`ElementSetKind`], the catalogue of the sets: their numbers and value names.
//! - `element_set`: [`ElementSet`], a set with its six values.
//! - `conversion`: [`ElementSet::to_state`] and [`ElementSet::from_state`], which follow the
//!   computation paths above for every set.
//! - `periapsis_time`: the step of sets 1 and 5 from the time since periapsis to the true
//!   anomaly.
//! - `altitudes`: the step of sets 4, 5 and 11 from the apsis altitudes to the orbit's shape.
//! - `vis_viva`: the step of set 6 from the radius and radial velocity to the orbit's shape.

mod altitudes;
mod conversion;
mod element_set;
mod kind;
mod periapsis_time;
#[cfg(test)]
mod tests;
mod vis_viva;

pub use element_set::ElementSet;
pub use kind::ElementSetKind;

use super::{check_finite, invalid};
use crate::error::Result;

fn check_planet_radius(context: &str, planet_radius: f64) -> Result<()> {
    check_finite(|| format!("{context} planet radius"), planet_radius)?;
    if planet_radius >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            format!("{context} planet radius"),
            format!("must be >= 0 m (got {planet_radius} m)"),
        ))
    }
}
