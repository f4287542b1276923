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
//! rotating frames are handled exactly. A [`StateValues::Items`] gives any subset of the four
//! items (JEOD's `set_items`): the subject's current state relative to R takes the given
//! items, is composed into I, and only the given items are set (JEOD's
//! `DynBodyInit::apply_user_inputs`); a velocity alone needs the subject's position and a
//! rate alone its attitude ([`GivenItems::subject_needs`]). Orbital elements (JEOD's sets 1–6, 10, 11) give the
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
    /// Any non-empty subset of the four state items (JEOD's `set_items`: position only,
    /// velocity only, attitude only, rate only, or any combination), relative to the
    /// reference. The items not given keep the subject's current state.
    Items(GivenItems),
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
    /// Position and velocity.
    pub fn translational(position: Vector3, velocity: Vector3) -> StateValues {
        StateValues::Items(GivenItems {
            position: Some(position),
            velocity: Some(velocity),
            ..GivenItems::default()
        })
    }

    /// Attitude and angular velocity.
    pub fn rotational(attitude: LeftQuaternion, rate: Vector3) -> StateValues {
        StateValues::Items(GivenItems {
            attitude: Some(attitude),
            rate: Some(rate),
            ..GivenItems::default()
        })
    }

    /// All four items.
    pub fn full(
        position: Vector3,
        velocity: Vector3,
        attitude: LeftQuaternion,
        rate: Vector3,
    ) -> StateValues {
        StateValues::Items(GivenItems {
            position: Some(position),
            velocity: Some(velocity),
            attitude: Some(attitude),
            rate: Some(rate),
        })
    }

    /// The state items it sets.
    pub fn items(&self) -> crate::body::StateItems {
        match self {
            StateValues::Items(given) => given.items(),
            StateValues::Elements { .. } => crate::body::StateItems::TRANSLATIONAL,
        }
    }
}

/// The items a state initialization gives (`None`: not set by it), each relative to the
/// reference R in the conventions of `docs/conventions.md`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GivenItems {
    /// Position of the subject's origin (m, R's axes).
    pub position: Option<Vector3>,
    /// Velocity of the subject's origin as seen in R (m/s, R's axes).
    pub velocity: Option<Vector3>,
    /// Attitude `T_R_subject`.
    pub attitude: Option<LeftQuaternion>,
    /// Angular velocity relative to R (rad/s, subject axes).
    pub rate: Option<Vector3>,
}

impl GivenItems {
    /// The state items given.
    pub fn items(&self) -> crate::body::StateItems {
        use crate::body::StateItems;
        [
            (self.position.is_some(), StateItems::POSITION),
            (self.velocity.is_some(), StateItems::VELOCITY),
            (self.attitude.is_some(), StateItems::ATTITUDE),
            (self.rate.is_some(), StateItems::RATE),
        ]
        .into_iter()
        .filter(|(given, _)| *given)
        .fold(StateItems::NONE, |all, (_, item)| all.with(item))
    }

    /// What the subject must already know for these items to be computed (JEOD's
    /// `DynBodyInit::is_ready`): its position for a velocity given alone (the reference's
    /// rotation carries `ω × r`), its attitude for a rate given alone (`T_R_subject ω_R`).
    pub fn subject_needs(&self) -> crate::body::StateItems {
        use crate::body::StateItems;
        let mut needs = StateItems::NONE;
        if self.velocity.is_some() && self.position.is_none() {
            needs = needs.with(StateItems::POSITION);
        }
        if self.rate.is_some() && self.attitude.is_none() {
            needs = needs.with(StateItems::ATTITUDE);
        }
        needs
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
