//! Body actions and staged initialization (spec §3.1.1.6–3.1.1.7, §3.2.2, §3.4.6–3.4.7,
//! §4.1.1–4.1.2; JEOD's `BodyAction` family: `MassBodyInit`, `BodyAttach`,
//! `DynBodyInit*`).
//!
//! A simulation's initial conditions are a list of actions, each naming the bodies and
//! frames it needs. [`crate::world::World::apply_actions`] applies them in JEOD's order — mass-property
//! initializations first, then attachments, then state initializations — and within the
//! state initializations repeats passes over the list, applying every action that is
//! *ready* (the frames it is given relative to have the state it needs), until all are
//! applied or a pass applies none. Then the unapplied actions are an error: a
//! [`Error::ActionCycle`] when they wait for each other in a cycle, else an
//! [`Error::ActionsNotReady`] naming each and what it waits for. The result does not
//! depend on the order the actions are listed in, and a failure changes nothing (the
//! actions are applied to a copy of the World that replaces it only on success).
//!
//! # State initializers
//!
//! A [`StateInit`] gives the state of a *subject* body frame (`composite_body`,
//! `structure`, `core_body`, a vehicle point) relative to a *reference* frame R, in the
//! conventions of `docs/conventions.md` (position and velocity of the subject's origin in
//! R's axes, the velocity as seen in R; attitude `T_R_subject`; angular velocity relative to
//! R in the subject's axes). The reference is any frame (an inertial frame, a planet-fixed
//! frame, another vehicle's body frame), the LVLH frame of a vehicle, or the NED frame of a
//! geodetic site. The state relative to the body's integration frame I follows by
//! composition with R's state relative to I (`FrameState::compose`, which carries R's motion:
//! `v = v_R + T_IRᵀ (v_SR + ω_R × r_SR)` and `ω_S = ω_SR + T_RS ω_R`), so states given in
//! rotating frames are handled exactly. Orbital elements (JEOD's sets 1–6, 10, 11) give the
//! position and velocity of the subject relative to a planet's inertial or planet-fixed frame
//! (in that frame's axes at the initialization time).

use serde::{Deserialize, Serialize};

use crate::body::OwnedGeometry;
use crate::derived::{Geodetic, PlanetShape};
use crate::error::Result;
use crate::mass::MassProperties;
use crate::math::{LeftQuaternion, Vector3};
use crate::orbit::ElementSet;

/// One body action (JEOD's `BodyAction`): a named initialization step.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyAction {
    /// Name used in errors and reports.
    pub name: String,
    /// What it does.
    pub kind: ActionKind,
}

/// The kinds of body action, in the order of application.
#[derive(Debug, Clone, PartialEq)]
pub enum ActionKind {
    /// Set a body's core mass properties (JEOD `MassBodyInit`).
    MassProperties {
        /// The body.
        body: String,
        /// Its core properties (structural frame CoM, body-axes inertia).
        properties: MassProperties,
    },
    /// Attach `child` to `parent` at initialization (JEOD `BodyAttach`; mass only, no
    /// momentum transfer).
    Attach {
        /// The child body.
        child: String,
        /// The parent body.
        parent: String,
        /// Where.
        geometry: OwnedGeometry,
    },
    /// Initialize state items of a body frame (JEOD `DynBodyInit*`).
    State(StateInit),
}

/// The state of a subject body frame relative to a reference.
#[derive(Debug, Clone, PartialEq)]
pub struct StateInit {
    /// The body whose tree is set.
    pub body: String,
    /// The subject frame: a full frame name or a short one (`composite_body`, `structure`,
    /// `core_body`, a vehicle point) of `body`.
    pub subject: String,
    /// What the values are relative to.
    pub reference: Reference,
    /// The values.
    pub values: StateValues,
}

/// What an initialization is relative to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Reference {
    /// A frame by name: inertial, planet-fixed, another vehicle's body frame, any frame.
    Frame(String),
    /// The LVLH frame (JEOD's axes: z to the planet centre, y along −h) of `vehicle`'s
    /// composite body relative to `planet`'s inertial frame.
    Lvlh {
        /// The vehicle whose LVLH frame it is.
        vehicle: String,
        /// The planet it orbits.
        planet: String,
        /// The values are JEOD's circular curvilinear LVLH coordinates
        /// ([`crate::derived::curvilinear_from_rectilinear`]), not rectilinear ones.
        #[serde(default)]
        curvilinear: bool,
        /// The LVLH origin: this body frame of the vehicle (a vehicle point, `structure`,
        /// …; JEOD's LVLH frame built on a vehicle point) instead of its composite CoM.
        #[serde(default)]
        point: Option<String>,
    },
    /// The NED frame (x north, y east, z down) of a geodetic site on `planet`, fixed in its
    /// planet-fixed frame.
    Ned {
        /// The planet (it must have a planet-fixed frame).
        planet: String,
        /// The site.
        site: Geodetic,
        /// The planet's shape (`None`: the default of the planet, WGS-84 for the Earth,
        /// else a sphere of its equatorial radius).
        shape: Option<PlanetShape>,
    },
    /// The NED frame of a vehicle (JEOD's `NedDerivedState`): origin at the vehicle's
    /// composite CoM, axes north, east, down at its geodetic sub-point on `planet`, at rest
    /// in the planet-fixed frame at this instant ([`crate::derived::ned_of_point`]).
    VehicleNed {
        /// The vehicle.
        vehicle: String,
        /// The planet (it must have a planet-fixed frame).
        planet: String,
        /// The planet's shape (`None`: the planet's default).
        shape: Option<PlanetShape>,
    },
}

/// The values of a state initialization.
#[derive(Debug, Clone, PartialEq)]
pub enum StateValues {
    /// Position (m, reference axes) and velocity (m/s, derivative in the reference frame).
    Translational {
        /// Position.
        position: Vector3,
        /// Velocity.
        velocity: Vector3,
    },
    /// Attitude `T_reference_subject` and angular velocity relative to the reference
    /// (rad/s, subject axes).
    Rotational {
        /// Attitude.
        attitude: LeftQuaternion,
        /// Angular velocity.
        rate: Vector3,
    },
    /// Both.
    Full {
        /// Position.
        position: Vector3,
        /// Velocity.
        velocity: Vector3,
        /// Attitude.
        attitude: LeftQuaternion,
        /// Angular velocity.
        rate: Vector3,
    },
    /// Orbital elements of the subject relative to a planet whose inertial or planet-fixed
    /// frame is the reference (which must be a [`Reference::Frame`]).
    Elements {
        /// The element set.
        set: ElementSet,
        /// The radius altitudes are measured from (m; `None`: the planet's equatorial
        /// radius, see [`crate::env::default_radius`]).
        planet_radius: Option<f64>,
        /// What the elements' velocity is when the reference is a planet-fixed frame.
        velocity: ElementsVelocity,
    },
}

/// The meaning of orbital elements given relative to a planet-fixed (rotating) frame; for
/// a planet's inertial frame both are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ElementsVelocity {
    /// JEOD's orbit initializer (`DynBodyInitOrbit`): the elements describe an inertial
    /// orbit whose position and velocity are expressed in the planet-fixed axes at the
    /// epoch: the inertial state is `(Tᵀ r, Tᵀ v)` with `T` the planet-fixed frame's
    /// attitude, no `ω × r` (the default).
    #[default]
    Inertial,
    /// The elements' position and velocity are the state relative to the rotating frame
    /// (the inertial velocity is `Tᵀ (v + ω × r)`); for the ISS the two differ by |ω × r| ≈ 430 m/s.
    Relative,
}

crate::error::named_choices!(ElementsVelocity, "elements velocity", {
    Inertial => "inertial",
    Relative => "relative",
});

impl StateValues {
    /// The state items it sets.
    pub fn items(&self) -> crate::body::StateItems {
        use crate::body::StateItems;
        match self {
            StateValues::Translational { .. } | StateValues::Elements { .. } => {
                StateItems::POSITION.with(StateItems::VELOCITY)
            }
            StateValues::Rotational { .. } => StateItems::ATTITUDE.with(StateItems::RATE),
            StateValues::Full { .. } => StateItems::ALL,
        }
    }
}

/// What [`crate::world::World::apply_actions`] did: the names of the actions in the order they applied.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ActionReport {
    /// Action names in application order.
    pub applied: Vec<String>,
    /// Number of passes the state initializations took.
    pub passes: usize,
}

/// The default shape of a planet: WGS-84 for the Earth, else a sphere of its radius.
pub fn default_shape(env: &crate::env::Environment, planet: &str) -> Result<PlanetShape> {
    if crate::env::naif_id(planet) == Some(399) {
        return Ok(PlanetShape::wgs84());
    }
    Ok(PlanetShape::Spherical {
        radius: env.radius(planet)?,
    })
}
