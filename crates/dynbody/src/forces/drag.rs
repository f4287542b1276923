//! Aerodynamic drag in an atmosphere that co-rotates with its planet.
//!
//! The air moves with the planet-fixed frame, so the flow velocity relative to the body is
//! `v_rel = v − ω × r` (r, v the body's structural origin relative to the planet's centre and
//! its inertial velocity, ω the planet's rotation). With `ρ` the [`Atmosphere`]'s density at
//! the body's height above the planet's reference ellipsoid, and `q = ½ ρ |v_rel|²`:
//! - a cannonball (area A, drag coefficient C_D): `F = −q C_D A v̂_rel`, through the body's
//!   composite CoM (Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed.,
//!   eq. 8-28);
//! - a flat plate (area A, outward unit normal n̂ and centre of pressure p in the structural
//!   frame, C_D): exposed when the flow meets its face, `cos θ = n̂ · v̂_rel > 0`, then
//!   `F = −q C_D A cos θ v̂_rel` at p (the projected area facing the flow; Basilisk's
//!   facet drag). A set of plates gives a wrench: the sum of the forces at the plates'
//!   centres of pressure, so off-centre plates give a torque `Σ (p_k − c) × F_k` about the
//!   CoM c (added by the load collection).

use serde::{Deserialize, Serialize};

use super::{checks, no_load, Atmosphere, LoadModel, ModelInput};
use crate::error::{Error, Result};
use crate::loads::Load;
use crate::math::Vector3;

/// A flat plate of a drag or radiation model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Plate {
    /// Area, m² (> 0).
    pub area: f64,
    /// Outward unit normal, structural frame.
    pub normal: Vector3,
    /// Drag coefficient (≥ 0).
    pub drag_coefficient: f64,
    /// Centre of pressure, m, structural frame.
    pub center_of_pressure: Vector3,
}

/// The shape the air sees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum DragShape {
    /// A sphere-like body: the same area from every side, the force through the CoM.
    Cannonball {
        /// Area, m² (> 0).
        area: f64,
        /// Drag coefficient (≥ 0).
        drag_coefficient: f64,
    },
    /// Flat plates, each exposed on its outward face (at most 16 plates; the force of all
    /// of them is one wrench).
    Plates(Vec<Plate>),
}

/// Drag of one body in `planet`'s atmosphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Drag {
    /// The planet whose atmosphere it is.
    pub planet: String,
    /// The density model.
    pub atmosphere: Atmosphere,
    /// What the air sees.
    pub shape: DragShape,
}

/// Largest number of plates of one model.
pub const MAX_PLATES: usize = 16;

impl Drag {
    /// Checks the parameters: areas > 0 and finite, coefficients ≥ 0 and finite, unit
    /// normals (to 1e-9), finite centres of pressure, 1 to [`MAX_PLATES`] plates.
    pub fn validate(&self, what: &str) -> Result<()> {
        let coefficient = |cd: f64, at: &str| -> Result<()> {
            if cd.is_finite() && cd >= 0.0 {
                Ok(())
            } else {
                Err(Error::InvalidValue {
                    what: what.to_string(),
                    rule: format!("{at}drag coefficient must be finite and ≥ 0 (got {cd})"),
                })
            }
        };
        match &self.shape {
            DragShape::Cannonball {
                area,
                drag_coefficient,
            } => {
                checks::area(what, "", *area)?;
                coefficient(*drag_coefficient, "")
            }
            DragShape::Plates(plates) => {
                checks::plate_count(what, plates.len())?;
                for (k, p) in plates.iter().enumerate() {
                    let at = format!("plates[{k}] ");
                    checks::area(what, &at, p.area)?;
                    coefficient(p.drag_coefficient, &at)?;
                    checks::plate_geometry(what, &at, &p.normal, &p.center_of_pressure)?;
                }
                Ok(())
            }
        }
    }
}

impl LoadModel for Drag {
    fn evaluate(&self, input: &ModelInput<'_>) -> Result<Load> {
        let planet = input.planets.first().ok_or_else(|| Error::InvalidValue {
            what: format!("drag in the atmosphere of '{}'", self.planet),
            rule: "the planet's state is not available at this stage (internal inconsistency)".into(),
        })?;
        let body = &input.body;
        let r = body.position - planet.position;
        let r_fixed = planet.to_fixed * r;
        let omega = planet.to_fixed.tr_mul(&planet.fixed_rate);
        let v_rel = (body.velocity - planet.velocity) - omega.cross(&r);
        let height = planet.shape.position_to_geodetic(&r_fixed)?.altitude;
        let rho = self.atmosphere.density(height);
        let speed = v_rel.norm();
        if speed == 0.0 || rho == 0.0 {
            return Ok(no_load(matches!(self.shape, DragShape::Plates(_))));
        }
        // Flow direction and dynamic pressure, the flow in structural axes.
        let q = 0.5 * rho * speed * speed;
        let flow = body.attitude * (v_rel / speed);
        match &self.shape {
            DragShape::Cannonball {
                area,
                drag_coefficient,
            } => Ok(Load::Force(-q * drag_coefficient * area * flow)),
            DragShape::Plates(plates) => {
                // One wrench at the structural origin: Σ F_k and Σ p_k × F_k.
                let mut force = Vector3::zeros();
                let mut torque = Vector3::zeros();
                for p in plates {
                    let cosine = p.normal.dot(&flow);
                    if cosine > 0.0 {
                        let f = -q * p.drag_coefficient * p.area * cosine * flow;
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
