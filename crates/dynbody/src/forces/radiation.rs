//! Solar radiation pressure with conical shadows (Montenbruck & Gill, *Satellite Orbits*,
//! 2000, §3.4).
//!
//! The pressure at distance d from the Sun is `P = (Φ / c) (AU / d)²` with the solar flux at
//! 1 AU `Φ` = 1361 W/m² (IAU 2015 Resolution B3's nominal total solar irradiance), c the
//! speed of light and AU = 149 597 870 700 m (IAU 2012). With `ŝ` the unit vector from the
//! body to the Sun and ν the fraction of the Sun's disc seen ([`shadow_fraction`]):
//! - a cannonball (area A, coefficient C_R): `F = −ν P C_R A ŝ`, through the composite CoM
//!   (M&G eq. 3.75);
//! - a flat plate (area A, outward unit normal n̂, specular and diffuse reflectivities ρ_s,
//!   ρ_d, the rest absorbed), lit when `cos θ = n̂ · ŝ > 0`:
//!   `F = −ν P A cos θ [(1 − ρ_s) ŝ + 2 (ρ_s cos θ + ρ_d / 3) n̂]` at its centre of pressure
//!   (M&G eq. 3.73 extended by the Lambertian diffuse term, Wertz, *Spacecraft Attitude
//!   Determination and Control*, §17.2). Plates give a wrench, off-centre plates a torque.
//!
//! The shadow of each occulting body (radius R_b, a sphere) is the conical model of M&G
//! §3.4.2: with the apparent radii `a = asin(R_sun / |s|)`, `b = asin(R_b / |r_b|)` and
//! their separation `c = acos(r_b · s / (|r_b| |s|))` (s the body-to-Sun vector, r_b the
//! body-to-occulter vector), the Sun is fully seen when `c ≥ a + b`, hidden (umbra) when
//! `c ≤ b − a`, seen as a ring when `c ≤ a − b` (ν = 1 − b²/a²), and otherwise partly
//! covered (penumbra) by the area of the two discs' overlap. Several occulters multiply
//! their fractions (their shadows rarely overlap). Written here: a few lines of geometry
//! that no crate of the index offers in this form.

use serde::{Deserialize, Serialize};

use super::{checks, no_load, LoadModel, ModelInput, PlanetAtStage};
use crate::error::{Error, Result};
use crate::loads::Load;
use crate::math::Vector3;

/// Total solar irradiance at 1 AU, W/m² (IAU 2015 Resolution B3, nominal).
pub const SOLAR_FLUX_AT_1_AU: f64 = 1361.0;
/// Speed of light, m/s.
pub const SPEED_OF_LIGHT: f64 = 299_792_458.0;
/// The astronomical unit, m (IAU 2012 Resolution B2).
pub const ASTRONOMICAL_UNIT: f64 = 149_597_870_700.0;
/// The Sun's radius for shadows, m (IAU 2015 Resolution B3 nominal solar radius).
pub const SUN_RADIUS: f64 = 6.957e8;

/// A flat plate of a radiation model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReflectingPlate {
    /// Area, m² (> 0).
    pub area: f64,
    /// Outward unit normal, structural frame.
    pub normal: Vector3,
    /// Specular reflectivity ρ_s (0 ≤ ρ_s, ρ_s + ρ_d ≤ 1).
    pub specular: f64,
    /// Diffuse reflectivity ρ_d.
    pub diffuse: f64,
    /// Centre of pressure, m, structural frame.
    pub center_of_pressure: Vector3,
}

/// What the light sees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RadiationShape {
    /// The same area from every side, the force through the CoM.
    Cannonball {
        /// Area, m² (> 0).
        area: f64,
        /// Radiation pressure coefficient C_R (1 absorbing, 2 a perfect mirror; 0 ≤ C_R ≤ 2).
        coefficient: f64,
    },
    /// Flat plates lit on their outward face (1 to 16).
    Plates(Vec<ReflectingPlate>),
}

/// Solar radiation pressure on one body, shadowed by the occulting bodies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolarRadiation {
    /// The occulting bodies (planets of the environment), e.g. `["Earth", "Moon"]`.
    pub occulters: Vec<String>,
    /// What the light sees.
    pub shape: RadiationShape,
}

impl SolarRadiation {
    /// Checks the parameters: areas > 0, 0 ≤ C_R ≤ 2, reflectivities ≥ 0 with
    /// ρ_s + ρ_d ≤ 1, unit normals (to 1e-9), finite centres of pressure, 1 to 16 plates, at
    /// most 3 occulters, none of them the Sun.
    pub fn validate(&self, what: &str) -> Result<()> {
        let invalid = |rule: String| Error::InvalidValue {
            what: what.to_string(),
            rule,
        };
        if self.occulters.len() > super::MAX_MODEL_PLANETS - 1 {
            return Err(invalid(format!(
                "it names {} occulting bodies; at most {}",
                self.occulters.len(),
                super::MAX_MODEL_PLANETS - 1
            )));
        }
        if self.occulters.iter().any(|o| crate::env::naif_id(o) == Some(10)) {
            return Err(invalid(
                "the Sun cannot shadow itself: remove it from the occulters".into(),
            ));
        }
        match &self.shape {
            RadiationShape::Cannonball { area, coefficient } => {
                checks::area(what, "", *area)?;
                if !(coefficient.is_finite() && (0.0..=2.0).contains(coefficient)) {
                    return Err(invalid(format!(
                        "the radiation pressure coefficient must be between 0 and 2 (got {coefficient})"
                    )));
                }
                Ok(())
            }
            RadiationShape::Plates(plates) => {
                checks::plate_count(what, plates.len())?;
                for (k, p) in plates.iter().enumerate() {
                    let at = format!("plates[{k}] ");
                    checks::area(what, &at, p.area)?;
                    let reflectivities_ok = p.specular.is_finite()
                        && p.diffuse.is_finite()
                        && p.specular >= 0.0
                        && p.diffuse >= 0.0
                        && p.specular + p.diffuse <= 1.0;
                    if !reflectivities_ok {
                        return Err(invalid(format!(
                            "{at}reflectivities must be ≥ 0 with specular + diffuse ≤ 1 (got {} and {})",
                            p.specular, p.diffuse
                        )));
                    }
                    checks::plate_geometry(what, &at, &p.normal, &p.center_of_pressure)?;
                }
                Ok(())
            }
        }
    }
}

/// The fraction of the Sun's disc seen from a point (M&G §3.4.2, conical model): `to_sun`
/// the vector from the point to the Sun's centre, `to_body` to the occulter's centre (m),
/// `body_radius` the occulter's radius (m). 1 in full light, 0 in the umbra.
pub fn shadow_fraction(to_sun: &Vector3, to_body: &Vector3, body_radius: f64) -> f64 {
    let (ds, db) = (to_sun.norm(), to_body.norm());
    if db <= body_radius {
        return 0.0; // inside the occulter
    }
    let a = (SUN_RADIUS / ds).min(1.0).asin();
    let b = (body_radius / db).asin();
    let c = (to_body.dot(to_sun) / (db * ds)).clamp(-1.0, 1.0).acos();
    if c >= a + b {
        1.0
    } else if c <= b - a {
        0.0
    } else if c <= a - b {
        1.0 - (b * b) / (a * a)
    } else {
        let x = (c * c + a * a - b * b) / (2.0 * c);
        let y = (a * a - x * x).max(0.0).sqrt();
        let overlap =
            a * a * (x / a).clamp(-1.0, 1.0).acos() + b * b * ((c - x) / b).clamp(-1.0, 1.0).acos() - c * y;
        (1.0 - overlap / (std::f64::consts::PI * a * a)).clamp(0.0, 1.0)
    }
}

impl LoadModel for SolarRadiation {
    fn evaluate(&self, input: &ModelInput<'_>) -> Result<Load> {
        let Some((sun, occulters)) = input.planets.split_first() else {
            return Err(Error::InvalidValue {
                what: "solar radiation pressure".into(),
                rule: "the Sun's state is not available at this stage (internal inconsistency)".into(),
            });
        };
        let body = &input.body;
        let to_sun = sun.position - body.position;
        let distance = to_sun.norm();
        let mut fraction = 1.0;
        for o in occulters {
            let PlanetAtStage { position, shape, .. } = o;
            fraction *= shadow_fraction(&to_sun, &(position - body.position), shape.equatorial_radius());
        }
        if fraction == 0.0 || distance == 0.0 {
            return Ok(no_load(matches!(self.shape, RadiationShape::Plates(_))));
        }
        let ratio = ASTRONOMICAL_UNIT / distance;
        let pressure = fraction * SOLAR_FLUX_AT_1_AU / SPEED_OF_LIGHT * ratio * ratio;
        // The Sun's direction in structural axes.
        let s = body.attitude * (to_sun / distance);
        match &self.shape {
            RadiationShape::Cannonball { area, coefficient } => {
                Ok(Load::Force(-pressure * coefficient * area * s))
            }
            RadiationShape::Plates(plates) => {
                let mut force = Vector3::zeros();
                let mut torque = Vector3::zeros();
                for p in plates {
                    let cosine = p.normal.dot(&s);
                    if cosine > 0.0 {
                        let f = -pressure
                            * p.area
                            * cosine
                            * ((1.0 - p.specular) * s
                                + 2.0 * (p.specular * cosine + p.diffuse / 3.0) * p.normal);
                        force += f;
                        torque += p.center_of_pressure.cross(&f);
                    }
                }
                Ok(Load::Wrench {
                    force,
                    torque,
                    point: Vector3::zeros(),
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Full light, umbra, ring and the continuity of the penumbra at its two edges.
    #[test]
    fn shadow_fraction_cases() {
        let sun = Vector3::new(ASTRONOMICAL_UNIT, 0.0, 0.0);
        let earth_radius = 6.378137e6;
        // The Earth behind the point: full light.
        assert_eq!(
            shadow_fraction(&sun, &Vector3::new(-7e6, 0.0, 0.0), earth_radius),
            1.0
        );
        // The Earth between the point and the Sun: umbra.
        assert_eq!(
            shadow_fraction(&sun, &Vector3::new(7e6, 0.0, 0.0), earth_radius),
            0.0
        );
        // Far out on the axis beyond the umbra's tip (1.38e9 m): a ring.
        let ring = shadow_fraction(
            &(sun + Vector3::new(2e9, 0.0, 0.0)),
            &Vector3::new(2e9, 0.0, 0.0),
            earth_radius,
        );
        let (a, b) = (
            (SUN_RADIUS / (ASTRONOMICAL_UNIT + 2e9)).asin(),
            (earth_radius / 2e9).asin(),
        );
        assert!((ring - (1.0 - b * b / (a * a))).abs() < 1e-15);
        // Across the penumbra at 7000 km: from 0 to 1, monotone, continuous.
        let mut last = 0.0;
        let mut y = 6.30e6;
        while y < 6.45e6 {
            let f = shadow_fraction(&sun, &Vector3::new(7e6, -y, 0.0), earth_radius);
            assert!(f >= last - 1e-15 && (0.0..=1.0).contains(&f), "{y}: {f}");
            last = f;
            y += 1e3;
        }
        assert_eq!(last, 1.0);
    }
}
