//! The World (JEOD's dynamics manager): the one owner of every frame, mass body and
//! DynBody, addressed by handles and, at the edge, by names. It keeps the frame tree, the
//! mass tree and the bodies consistent: a body frame's state changes only through the
//! operations here.
//!
//! The operations are method groups, one file each: `create.rs` (bodies, vehicle points,
//! mass changes), `set_state.rs` (staged setters), `propagate.rs` (propagation),
//! `frame_switch.rs` (integration frame), `attach_init.rs` (attachment before any state),
//! `attach.rs` (attachment in flight, momentum conserved), `detach.rs`, `kinematic.rs`
//! (holding a body to a frame), `mass_bodies.rs` (pure mass bodies), `remove.rs`,
//! `loads.rs` (loads and their collection), `user_states.rs`, `environment.rs` (planets and
//! gravity), `actions.rs` with `action_readiness.rs` (body actions), and `transaction.rs`
//! (all-or-nothing operations). Running a World (its step, events, recording) is
//! [`crate::sim`]'s.

mod action_readiness;
mod actions;
mod attach;
mod attach_init;
mod create;
mod detach;
pub(crate) mod environment;
mod frame_switch;
mod kinematic;
mod load_models;
mod loads;
mod mass_bodies;
mod propagate;
mod remove;
mod set_state;
mod transaction;
mod user_states;
mod wheels;

pub(crate) use load_models::{planets_at_stage, StageModel};
pub use user_states::{UserStateDerivative, UserStates};
pub(crate) use wheels::{wheel_torque, StageWheel};

use std::collections::HashMap;

use serde::{Deserialize, Serialize};
use slotmap::{SecondaryMap, SlotMap};

use crate::body::DynBody;
use crate::dynamics::{FrameDerivatives, GravityField, RigidBodyModel};
use crate::error::{Error, Result};
use crate::frame::{FrameState, FrameTree};
use crate::handles::{BodyId, FrameId};
use crate::integ::{AttitudeIntegration, Integrator, IntegratorKind, RigidState};
use crate::mass::MassTree;
use crate::time::{Epoch, SimClock};

/// Owns every frame, mass body and DynBody of a simulation. Operations
/// validate first and change nothing when they fail. `Clone` (Monte Carlo forks) and
/// serializable (checkpoints).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct World {
    pub(crate) frames: FrameTree,
    pub(crate) mass: MassTree,
    pub(crate) bodies: SlotMap<BodyId, DynBody>,
    pub(crate) body_names: HashMap<String, BodyId>,
    /// For every body frame: its body and its index in the body's frame list.
    pub(crate) body_frame_owner: SecondaryMap<FrameId, (BodyId, usize)>,
    /// Simulation time.
    pub(crate) clock: SimClock,
    /// The integration method of every root body.
    pub(crate) integrator_kind: IntegratorKind,
    /// How the Runge–Kutta kinds integrate the attitude.
    #[serde(default)]
    pub(crate) attitude_integration: AttitudeIntegration,
    /// One integrator (with its history) per root body; rebuilt when missing.
    pub(crate) integrators: SecondaryMap<BodyId, Integrator>,
    /// The World-wide gravity hook (none, uniform, point mass); the planets' gravity is the
    /// environment's, per body.
    pub(crate) gravity: GravityField,
    /// Second derivatives of body frames from the last step.
    pub(crate) derivatives: SecondaryMap<FrameId, FrameDerivatives>,
    /// Step scratch: the roots (reused, so the step loop allocates nothing after the first step).
    #[serde(skip)]
    pub(crate) roots: Vec<BodyId>,
    /// Step scratch: new states before they are committed (with the range of their tree's
    /// user-state segments in `pending_user_segments`).
    #[serde(skip)]
    pub(crate) pending: Vec<(BodyId, RigidState, RigidBodyModel, std::ops::Range<usize>)>,
    /// Step scratch: new user-state values, all roots in a row.
    #[serde(skip)]
    pub(crate) pending_user_states: Vec<f64>,
    /// Scratch of the step: which body's user states occupy which range of
    /// `pending_user_states` (every body of a tree, in the tree's pre-order).
    #[serde(skip)]
    pub(crate) pending_user_segments: Vec<(BodyId, std::ops::Range<usize>)>,
    /// User states of root bodies.
    pub(crate) user_states: SecondaryMap<BodyId, UserStates>,
    /// The planets, if installed ([`World::set_environment`]).
    pub(crate) environment: Option<crate::env::Environment>,
    /// When the stages of a step see the planets move.
    #[serde(default)]
    pub(crate) ephemeris_update: crate::env::EphemerisUpdate,
    /// Gravity controls per body.
    pub(crate) body_gravity: SecondaryMap<BodyId, crate::env::BodyGravity>,
    /// Load models per body ([`crate::forces`]), evaluated at every stage.
    #[serde(default)]
    pub(crate) load_models: SecondaryMap<BodyId, Vec<crate::forces::ModelEntry>>,
    /// Step scratch: the active models of the tree being integrated.
    #[serde(skip)]
    pub(crate) stage_models: Vec<load_models::StageModel>,
    /// Reaction wheels per body ([`crate::forces::wheel`]).
    #[serde(default)]
    pub(crate) wheels: SecondaryMap<BodyId, Vec<crate::forces::WheelEntry>>,
    /// Step scratch: the wheels of the tree being integrated.
    #[serde(skip)]
    pub(crate) stage_wheels: Vec<wheels::StageWheel>,
    /// Step scratch: every integrated wheel, `(body, index, slot in pending_user_states)`.
    #[serde(skip)]
    pub(crate) pending_wheels: Vec<(BodyId, usize, usize)>,
    /// No gravity controls: the environment of a body with load models but no gravity.
    #[serde(skip)]
    pub(crate) no_gravity: crate::env::BodyGravity,
    /// Environment scratch: slow Earth-orientation terms of the current step.
    #[serde(skip)]
    pub(crate) environment_slow: Vec<environment::SlowTerms>,
    /// Environment scratch: where the planets are (at the clock's time between steps, at
    /// the stage time inside a step).
    #[serde(skip)]
    pub(crate) environment_snapshot: Vec<crate::env::NodeSnapshot>,
    /// When the slow Earth-orientation terms were last computed.
    #[serde(skip)]
    pub(crate) environment_slow_time: Option<crate::env::EnvironmentTime>,
    /// Counts the changes of the set of kinematic holds and of the bodies' trees (with the
    /// frame tree's shape, the key of `kinematic_order`).
    #[serde(skip)]
    pub(crate) kinematic_generation: u64,
    /// The held trees in the order their holds apply (see `order_kinematic_holds`).
    #[serde(skip)]
    pub(crate) kinematic_order: Vec<BodyId>,
    /// The (frame-tree shape, hold set) counts `kinematic_order` was computed for.
    #[serde(skip)]
    pub(crate) kinematic_order_key: Option<(u64, u64)>,
}

impl Default for World {
    fn default() -> Self {
        Self {
            frames: Default::default(),
            mass: Default::default(),
            bodies: Default::default(),
            body_names: Default::default(),
            body_frame_owner: Default::default(),
            clock: SimClock::new(Epoch::from_gregorian_hms(
                2000,
                1,
                1,
                12,
                0,
                0,
                crate::time::TimeScale::TT,
            )),
            integrator_kind: IntegratorKind::Rk4,
            attitude_integration: AttitudeIntegration::default(),
            integrators: Default::default(),
            gravity: GravityField::None,
            derivatives: Default::default(),
            roots: Vec::new(),
            pending: Vec::new(),
            pending_user_states: Vec::new(),
            pending_user_segments: Vec::new(),
            user_states: Default::default(),
            environment: None,
            ephemeris_update: Default::default(),
            body_gravity: Default::default(),
            load_models: Default::default(),
            stage_models: Vec::new(),
            no_gravity: Default::default(),
            wheels: Default::default(),
            stage_wheels: Vec::new(),
            pending_wheels: Vec::new(),
            environment_slow: Vec::new(),
            environment_snapshot: Vec::new(),
            environment_slow_time: None,
            kinematic_generation: 0,
            kinematic_order: Vec::new(),
            kinematic_order_key: None,
        }
    }
}

pub(crate) const BODY: &str = "body";

impl World {
    /// An empty world.
    pub fn new() -> Self {
        Self::default()
    }

    /// The simulation clock.
    pub fn clock(&self) -> &SimClock {
        &self.clock
    }

    /// Restarts the clock at `epoch` (before a run) and moves the planets there. Fails
    /// (changing nothing) when the epoch is outside the ephemeris or Earth-orientation data.
    pub fn set_epoch(&mut self, epoch: Epoch) -> Result<()> {
        let previous = self.clock;
        self.clock = SimClock::new(epoch);
        if let Err(e) = self.update_environment_frames() {
            self.clock = previous;
            self.update_environment_frames()?;
            return Err(e);
        }
        Ok(())
    }

    /// Chooses the integration method (every root body; multi-step histories restart).
    pub fn set_integrator(&mut self, kind: IntegratorKind) {
        self.integrator_kind = kind;
        self.integrators.clear();
    }

    /// The integration method.
    pub fn integrator(&self) -> IntegratorKind {
        self.integrator_kind
    }

    /// Chooses how the Runge–Kutta methods integrate the attitude (on the rotation group,
    /// the default, or by components; see [`AttitudeIntegration`]).
    pub fn set_attitude_integration(&mut self, attitude: AttitudeIntegration) {
        self.attitude_integration = attitude;
        self.integrators.clear();
    }

    /// How the Runge–Kutta methods integrate the attitude.
    pub fn attitude_integration(&self) -> AttitudeIntegration {
        self.attitude_integration
    }

    /// Discards multi-step histories (after a discontinuity: an event, an attachment).
    pub fn reset_integrators(&mut self) {
        for (_, i) in self.integrators.iter_mut() {
            i.reset();
        }
    }

    /// Sets the gravity hook (finite values; a point mass's GM must be > 0).
    pub fn set_gravity(&mut self, gravity: GravityField) -> Result<()> {
        let values: &[f64] = match &gravity {
            GravityField::None => &[],
            GravityField::Uniform(g) => g.as_slice(),
            GravityField::PointMass { mu } => std::slice::from_ref(mu),
        };
        Error::check_finite(|| "gravity field".into(), values)?;
        if let GravityField::PointMass { mu } = gravity {
            if mu <= 0.0 {
                return Err(Error::InvalidValue {
                    what: "point-mass gravity field mu".into(),
                    rule: format!("must be > 0 m³/s² (got {mu:?})"),
                });
            }
        }
        self.gravity = gravity;
        Ok(())
    }

    /// The frame tree (read-only: body frames are changed only through body operations).
    pub fn frames(&self) -> &FrameTree {
        &self.frames
    }

    /// The mass tree (read-only: DynBody masses change only through body operations).
    pub fn mass(&self) -> &MassTree {
        &self.mass
    }

    /// Adds a frame that is not a body frame (planet frames, reference points, sites).
    pub fn add_frame(&mut self, name: &str, parent: Option<FrameId>, inertial: bool) -> Result<FrameId> {
        self.frames.add_frame(name, parent, inertial)
    }

    /// Sets the state of a frame that is not a body frame, relative to its parent.
    pub fn set_frame_state(&mut self, frame: FrameId, state: FrameState) -> Result<()> {
        if let Some(&(body, _)) = self.body_frame_owner.get(frame) {
            return Err(Error::InvalidValue {
                what: format!("frame '{}'", self.frames.name(frame)?),
                rule: format!(
                    "it is a body frame of '{}'; set its state through the body's setters",
                    self.bodies[body].name
                ),
            });
        }
        self.frames.set_state(frame, state)
    }

    /// The handle of the frame named `name`.
    pub fn frame_id(&self, name: &str) -> Result<FrameId> {
        self.frames.id(name)
    }

    /// The handle of the body named `name`.
    pub fn body_id(&self, name: &str) -> Result<BodyId> {
        self.body_names
            .get(name)
            .copied()
            .ok_or_else(|| Error::UnknownName {
                kind: BODY,
                name: name.into(),
            })
    }

    /// The body behind a handle.
    pub fn body(&self, id: BodyId) -> Result<&DynBody> {
        self.bodies.get(id).ok_or_else(|| Error::StaleHandle {
            kind: BODY,
            handle: format!("{id:?}"),
        })
    }

    /// All bodies.
    pub fn bodies(&self) -> impl Iterator<Item = (BodyId, &DynBody)> {
        self.bodies.iter()
    }

    /// The root of the body tree `id` belongs to.
    pub fn root_body(&self, id: BodyId) -> Result<BodyId> {
        let mut cursor = id;
        let mut body = self.body(id)?;
        while let Some(p) = body.parent {
            cursor = p;
            body = &self.bodies[p];
        }
        Ok(cursor)
    }

    /// The state of `subject` relative to `reference` (JEOD relative state; see
    /// [`FrameTree::relative_state`]).
    pub fn relative_state(&self, subject: FrameId, reference: FrameId) -> Result<FrameState> {
        self.frames.relative_state(subject, reference)
    }

    /// The body and index of a body frame, or `None` for other frames.
    pub fn body_frame_owner(&self, frame: FrameId) -> Option<(BodyId, usize)> {
        self.body_frame_owner.get(frame).copied()
    }
}
