//! Load models: forces and torques that depend on the state and are evaluated at every
//! integrator stage (spec §4.2.1: JEOD collects the effector and environment loads at every
//! derivative evaluation), as opposed to the set values of [`crate::loads`], which stay
//! constant over a step.
//!
//! A model is a [`LoadModel`]: given the stage's time and the state of its body's structural
//! frame (and of the planets it asked for), it returns a [`Load`] in that frame — a force
//! through the body's composite CoM, a torque, or a wrench at a point — which is collected
//! with the rules of [`crate::loads`] (its category decides whether a child transmits it to
//! its parent). Evaluation allocates nothing. The built-in models are [`ModelKind`]s:
//! aerodynamic drag on a cannonball or on flat plates ([`drag`]) in an atmosphere that
//! co-rotates with its planet ([`atmosphere`]), and solar radiation pressure with conical
//! shadows ([`radiation`]).

pub mod atmosphere;
pub mod drag;
pub mod radiation;
pub mod wheel;

use serde::{Deserialize, Serialize};

pub use atmosphere::Atmosphere;
pub use drag::{Drag, DragShape, Plate};
pub use radiation::{RadiationShape, ReflectingPlate, SolarRadiation, SUN_RADIUS};
pub use wheel::{ReactionWheel, WheelEntry};

use crate::derived::PlanetShape;
use crate::error::Result;
use crate::loads::{Load, LoadCategory};
use crate::math::{Matrix3, Vector3};

/// The state of a body's structural frame S at a stage, relative to the body's integration
/// frame I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameAtStage {
    /// Position of S's origin, m, I axes.
    pub position: Vector3,
    /// Velocity of S's origin, m/s, I axes.
    pub velocity: Vector3,
    /// `T_I_S` (v_S = T v_I).
    pub attitude: Matrix3,
    /// Angular velocity of S relative to I, rad/s, S axes.
    pub ang_vel: Vector3,
}

/// A planet at a stage, relative to the integration frame I (axes of I).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanetAtStage {
    /// Position of the planet's centre relative to I's origin, m, I axes.
    pub position: Vector3,
    /// Its velocity, m/s, I axes.
    pub velocity: Vector3,
    /// `T_I_fixed`: planet-fixed axes from I axes (v_fixed = T v_I).
    pub to_fixed: Matrix3,
    /// Angular velocity of the planet-fixed frame relative to the planet's inertial frame,
    /// rad/s, planet-fixed axes.
    pub fixed_rate: Vector3,
    /// The planet's reference surface (heights are measured above it).
    pub shape: PlanetShape,
}

/// What a model sees at a stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInput<'a> {
    /// Stage time, s since the start of the simulation.
    pub time: f64,
    /// The body's structural frame.
    pub body: FrameAtStage,
    /// The planets the model named ([`ModelKind::planets`]), in its order.
    pub planets: &'a [PlanetAtStage],
}

/// Largest number of planets one model may name.
pub const MAX_MODEL_PLANETS: usize = 4;

impl PlanetAtStage {
    /// A placeholder (a planet at the origin, at rest, not rotating, a unit sphere) for
    /// scratch arrays.
    pub const PLACEHOLDER: PlanetAtStage = PlanetAtStage {
        position: Vector3::new(0.0, 0.0, 0.0),
        velocity: Vector3::new(0.0, 0.0, 0.0),
        to_fixed: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        fixed_rate: Vector3::new(0.0, 0.0, 0.0),
        shape: PlanetShape::Spherical { radius: 1.0 },
    };
}

/// A state-dependent load on one body, evaluated at every integrator stage.
pub trait LoadModel {
    /// The load (in the body's structural frame) at this stage. It must not allocate.
    fn evaluate(&self, input: &ModelInput<'_>) -> Result<Load>;
}

/// A load model given as a function (e.g. a Python callable from the bindings), called at
/// every stage with the stage's [`ModelInput`].
pub type LoadFunction = std::sync::Arc<dyn Fn(&ModelInput<'_>) -> Result<Load> + Send + Sync>;

/// A model given as a [`LoadFunction`]. Functions are not serialized: a World restored from
/// a serialized one has the model without its function, and a step then fails with an
/// error saying so until the model is added again.
#[derive(Clone, Default, Serialize, Deserialize)]
pub struct FunctionModel {
    /// The function.
    #[serde(skip)]
    pub function: Option<LoadFunction>,
    /// The planets it is given (by name, in this order).
    pub planets: Vec<String>,
}

impl std::fmt::Debug for FunctionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FunctionModel")
            .field("function", &self.function.as_ref().map(|_| "<function>"))
            .field("planets", &self.planets)
            .finish()
    }
}

impl PartialEq for FunctionModel {
    fn eq(&self, other: &Self) -> bool {
        let same = match (&self.function, &other.function) {
            (Some(a), Some(b)) => std::sync::Arc::ptr_eq(a, b),
            (None, None) => true,
            _ => false,
        };
        same && self.planets == other.planets
    }
}

/// The built-in models.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ModelKind {
    /// Aerodynamic drag (and, for off-centre plates, torque).
    Drag(Drag),
    /// Solar radiation pressure with conical shadows.
    SolarRadiation(SolarRadiation),
    /// A function's load.
    Function(FunctionModel),
}

impl ModelKind {
    /// The planets the model needs, by name (at most [`MAX_MODEL_PLANETS`]), in the order
    /// [`ModelInput::planets`] gives them.
    pub fn planets(&self) -> Vec<&str> {
        match self {
            ModelKind::Drag(d) => vec![d.planet.as_str()],
            ModelKind::SolarRadiation(r) => std::iter::once("Sun")
                .chain(r.occulters.iter().map(String::as_str))
                .collect(),
            ModelKind::Function(f) => f.planets.iter().map(String::as_str).collect(),
        }
    }

    /// `"drag"`, `"solar radiation"`.
    pub fn kind(&self) -> &'static str {
        match self {
            ModelKind::Drag(_) => "drag",
            ModelKind::SolarRadiation(_) => "solar radiation",
            ModelKind::Function(_) => "function",
        }
    }

    /// Checks the parameters (a typed error naming `what` and the rule).
    pub fn validate(&self, what: &str) -> Result<()> {
        match self {
            ModelKind::Drag(d) => d.validate(what),
            ModelKind::SolarRadiation(r) => r.validate(what),
            ModelKind::Function(_) => Ok(()),
        }
    }
}

impl LoadModel for ModelKind {
    fn evaluate(&self, input: &ModelInput<'_>) -> Result<Load> {
        match self {
            ModelKind::Drag(d) => d.evaluate(input),
            ModelKind::SolarRadiation(r) => r.evaluate(input),
            ModelKind::Function(f) => match &f.function {
                Some(function) => {
                    let load = function(input)?;
                    load.check_finite(|| "the load of a function model".into())?;
                    Ok(load)
                }
                None => Err(crate::error::Error::InvalidValue {
                    what: "a function load model".into(),
                    rule: "its function was not restored with the World: add the model again".into(),
                }),
            },
        }
    }
}

/// One model on one body: its name (unique among the body's loads and models), category,
/// active flag, and the environment nodes of its planets (resolved when it is added).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelEntry {
    /// Unique within the body, together with its loads.
    pub name: String,
    /// Collection category.
    pub category: LoadCategory,
    /// Inactive models are not evaluated.
    pub active: bool,
    /// The model.
    pub model: ModelKind,
    /// The environment nodes of the model's planets and their shapes.
    pub(crate) planets: Vec<(usize, PlanetShape)>,
}

/// The shared parameter checks of the models, each an `Error::InvalidValue` naming `what`.
pub(crate) mod checks {
    use crate::error::{Error, Result};
    use crate::math::Vector3;

    fn invalid(what: &str, rule: String) -> Error {
        Error::InvalidValue {
            what: what.to_string(),
            rule,
        }
    }

    /// `{at}area` finite and > 0 m².
    pub(crate) fn area(what: &str, at: &str, area: f64) -> Result<()> {
        if area.is_finite() && area > 0.0 {
            Ok(())
        } else {
            Err(invalid(
                what,
                format!("{at}area must be finite and > 0 m² (got {area})"),
            ))
        }
    }

    /// `{at}{name}` a unit vector (to 1e-9).
    pub(crate) fn unit(what: &str, at: &str, name: &str, v: &Vector3) -> Result<()> {
        let n = v.norm();
        if n.is_finite() && (n - 1.0).abs() <= 1e-9 {
            Ok(())
        } else {
            Err(invalid(
                what,
                format!("{at}{name} must be a unit vector (norm {n})"),
            ))
        }
    }

    /// 1 to [`super::drag::MAX_PLATES`] plates.
    pub(crate) fn plate_count(what: &str, count: usize) -> Result<()> {
        let max = super::drag::MAX_PLATES;
        if (1..=max).contains(&count) {
            Ok(())
        } else {
            Err(invalid(what, format!("it has {count} plates; give 1 to {max}")))
        }
    }

    /// A plate's unit normal and finite centre of pressure (`at`: `"plates[k] "`).
    pub(crate) fn plate_geometry(
        what: &str,
        at: &str,
        normal: &Vector3,
        center_of_pressure: &Vector3,
    ) -> Result<()> {
        unit(what, at, "normal", normal)?;
        Error::check_finite(
            || format!("{what} {at}center_of_pressure"),
            center_of_pressure.as_slice(),
        )
    }
}

/// No load, of the kind a model's shape gives: a force through the CoM for a cannonball, a
/// wrench at the structural origin for plates.
pub(crate) fn no_load(plates: bool) -> Load {
    if plates {
        Load::Wrench {
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
            point: Vector3::zeros(),
        }
    } else {
        Load::Force(Vector3::zeros())
    }
}
