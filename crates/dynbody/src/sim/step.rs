//! One time step of the World (spec §3.1.1.13–3.1.1.15, §3.4.13).
//!
//! For every root body: collect the loads of its tree (eqs. 3.7–3.12), build the
//! [`RigidBodyModel`] of its integrated frame, integrate that frame's state with the
//! World's integrator (the equations of motion are evaluated at every stage with the
//! stage's position, attitude and rate), and keep the result. Only when every root has a
//! finite new state are the states committed, propagated to every frame of each tree
//! (eqs. 3.20–3.27) and the vehicle-point derivatives computed (eqs. 3.28–3.36); then the
//! clock advances by the exact step. A failure leaves every state and the clock as they were.

use crate::body::{IntegratedFrame, StateItems};
use crate::dynamics::{Accelerations, EnvironmentTerms, FrameDerivatives, RigidBodyModel};
use crate::env::{
    BodyGravity, Environment, EnvironmentTime, EphemerisUpdate, IntegrationOrigin, NodeSnapshot,
};
use crate::error::{Error, Result};
use crate::forces::{FrameAtStage, LoadModel, ModelEntry, ModelInput, PlanetAtStage, MAX_MODEL_PLANETS};
use crate::handles::BodyId;
use crate::integ::{Dynamics, Integrator, RigidDerivative, RigidState};
use crate::loads::Load;
use crate::math::{LeftQuaternion, Matrix3, Pose, Vector3};
use crate::time::Duration;
use crate::world::environment::SlowTerms;
use crate::world::World;
use crate::world::{planets_at_stage, wheel_torque, StageModel, StageWheel};
use std::ops::Range;

/// The environment as one root body sees it during a step.
struct BodyEnvironment<'a> {
    environment: &'a Environment,
    gravity: &'a BodyGravity,
    origin: IntegrationOrigin,
    /// The nodes whose positions the evaluation needs.
    positions: u64,
    /// Time arguments at the step's start and the step's start in elapsed seconds.
    start: EnvironmentTime,
    start_elapsed: f64,
    /// Every stage sees the planets at the step's start (`EphemerisUpdate::PerStep`).
    held_at_start: bool,
    /// The nodes the load models need (positions and rotations).
    model_nodes: u64,
    slow: &'a [SlowTerms],
    snapshot: &'a mut [NodeSnapshot],
}

impl BodyEnvironment<'_> {
    /// Apparent gravity (and gravity-gradient torque, X axes) at elapsed time `t` for the
    /// integrated frame at `r` with attitude `t_ix`.
    fn terms(
        &mut self,
        model: &RigidBodyModel,
        t: f64,
        r: &Vector3,
        t_ix: &Matrix3,
    ) -> Result<(EnvironmentTerms, Matrix3)> {
        let time = if self.held_at_start {
            self.start
        } else {
            self.start.plus_seconds(t - self.start_elapsed)
        };
        self.environment.snapshot(
            &time,
            self.slow,
            self.positions | self.model_nodes,
            self.gravity.rotation_mask() | self.model_nodes,
            self.snapshot,
        )?;
        crate::world::environment::environment_terms(
            self.environment,
            self.gravity,
            &self.origin,
            self.snapshot,
            model,
            r,
            t_ix,
            // At the stages the gradient matters only to the torque, which asks for it.
            false,
        )
    }
}

/// The user states of one body tree during a step: every body's values occupy a range of
/// the tree's extra states (its segment, offset by the tree's start).
struct TreeUserStates<'a> {
    states: &'a slotmap::SecondaryMap<BodyId, crate::world::UserStates>,
    segments: &'a [(BodyId, std::ops::Range<usize>)],
    start: usize,
}

impl TreeUserStates<'_> {
    /// Each body's derivative at a stage, all given the tree's integrated-frame state.
    fn derivative(&self, t: f64, state: &RigidState, extra: &[f64], extra_derivative: &mut [f64]) {
        for (body, range) in self.segments {
            let local = range.start - self.start..range.end - self.start;
            if let Some(derivative) = self.states.get(*body).and_then(|u| u.derivative.as_ref()) {
                derivative(t, state, &extra[local.clone()], &mut extra_derivative[local]);
            }
        }
    }
}

/// The equations of motion of one root body (and its tree's user states), as the integrator
/// sees them.
struct BodyDynamics<'a> {
    model: &'a RigidBodyModel,
    user: TreeUserStates<'a>,
    environment: Option<BodyEnvironment<'a>>,
    models: StageModels<'a>,
    wheels: &'a [StageWheel],
}

/// The load models of one tree at the stages.
struct StageModels<'a> {
    entries: &'a [StageModel],
    models: &'a slotmap::SecondaryMap<BodyId, Vec<ModelEntry>>,
}

impl StageModels<'_> {
    /// The total force (N, X axes) and torque about the composite CoM (N·m, X axes) of the
    /// models at stage time `t` with the integrated frame X at `state` (`t_ix` its
    /// attitude), the planets as in `planets` (the environment, the integration frame's
    /// place in it, and the stage's snapshot). Each model's body frame is its structural
    /// frame S, fixed in X: `r_S = r + T_IXᵀ p`, `v_S = v + T_IXᵀ (ω × p)`, `T_IS = T_XS T_IX`,
    /// `ω_S = T_XS ω`; its load in S is carried to X and to the composite CoM `c` as the
    /// collection of set loads does (a force acts through its body's composite CoM).
    fn loads(
        &self,
        t: f64,
        state: &RigidState,
        t_ix: &Matrix3,
        c: &Vector3,
        planets: Option<(&Environment, &IntegrationOrigin, &[NodeSnapshot])>,
    ) -> Result<(Vector3, Vector3)> {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for e in self.entries {
            let Some(entry) = self.models.get(e.body).and_then(|m| m.get(e.index)) else {
                continue;
            };
            let body = FrameAtStage {
                position: state.position + t_ix.tr_mul(&e.origin),
                velocity: state.velocity + t_ix.tr_mul(&state.ang_vel.cross(&e.origin)),
                attitude: e.t_xs * t_ix,
                ang_vel: e.t_xs * state.ang_vel,
            };
            let mut buffer = [PlanetAtStage::PLACEHOLDER; MAX_MODEL_PLANETS];
            let n = planets_at_stage(
                entry,
                planets.map(|(e, o, _)| (e, o)),
                planets.map_or(&[], |(_, _, s)| s),
                &mut buffer,
            );
            let load = entry.model.evaluate(&ModelInput {
                time: t,
                body,
                planets: &buffer[..n],
            })?;
            match load {
                Load::Force(f) => {
                    let f = e.t_xs.tr_mul(&f);
                    force += f;
                    torque += (e.center_of_mass - c).cross(&f);
                }
                Load::Torque(tau) => torque += e.t_xs.tr_mul(&tau),
                Load::Wrench {
                    force: f,
                    torque: tau,
                    point,
                } => {
                    let f = e.t_xs.tr_mul(&f);
                    force += f;
                    torque += e.t_xs.tr_mul(&tau) + (e.origin + e.t_xs.tr_mul(&point) - c).cross(&f);
                }
            }
        }
        Ok((force, torque))
    }
}

impl Dynamics for BodyDynamics<'_> {
    fn derivative(
        &mut self,
        t: f64,
        state: &RigidState,
        extra: &[f64],
        extra_derivative: &mut [f64],
    ) -> Result<RigidDerivative> {
        self.user.derivative(t, state, extra, extra_derivative);
        let t_ix = *state.attitude.to_rotation_matrix().matrix();
        let mut terms = match &mut self.environment {
            Some(e) => e.terms(self.model, t, &state.position, &t_ix)?.0,
            None => EnvironmentTerms::default(),
        };
        if !self.models.entries.is_empty() {
            let planets = self
                .environment
                .as_ref()
                .map(|e| (e.environment, &e.origin, &*e.snapshot));
            let (force, torque) = self
                .models
                .loads(t, state, &t_ix, &self.model.center_of_mass, planets)?;
            terms.force += force;
            terms.torque += torque;
        }
        if !self.wheels.is_empty() {
            terms.torque += wheel_torque(self.wheels, &state.ang_vel, extra, extra_derivative);
        }
        let a = self
            .model
            .accelerations_with(&state.position, &t_ix, &state.ang_vel, &terms);
        Ok(RigidDerivative {
            acceleration: a.linear,
            angular_acceleration: a.angular,
        })
    }
}

/// How far [`World::step_towards`] got.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepProgress {
    /// Steps taken.
    pub taken: u64,
    /// No more steps will be taken: the end was reached, or a step failed.
    pub done: bool,
}

impl World {
    /// Advances every root body by `step` (exact; see [`crate::time::SimClock`]), as the
    /// stages below, in this order. Everything that can fail runs before the commit, which
    /// changes nothing until every root has a finite new state and the planets are known at
    /// the step's end; a failure leaves every state and the clock as they were.
    pub fn step(&mut self, step: Duration) -> Result<()> {
        let h = self.begin_step(step)?;
        let step_start = self.environment_at_step_start()?;
        for k in 0..self.roots.len() {
            self.integrate_root(self.roots[k], h, step_start)?;
        }
        self.planets_at_step_end(step_start, h)?;
        // Commit: nothing below can fail.
        self.commit_pending_states();
        self.clock.advance_checked(step);
        self.set_environment_frames_from_snapshot();
        self.compute_pending_point_derivatives();
        // Checked in begin_step; only a held state that overflows (a reference frame near
        // 1e308 m) could still fail here, and it is reported, not hidden.
        self.apply_kinematic_holds()
    }

    /// Steps from the current time towards `end` with steps of `step`, the last one
    /// shortened to end exactly on `end`, taking at most `limit` steps (a caller that must
    /// stay responsive, e.g. to Ctrl-C, calls it in chunks: the steps do not depend on the
    /// chunks). Returns the steps taken, whether it is done (the end reached or a step failed), and the first error (the
    /// World then keeps the state of its last completed step).
    pub fn step_towards(&mut self, end: Duration, step: Duration, limit: u64) -> (StepProgress, Result<()>) {
        let mut taken = 0;
        while taken < limit {
            let now = self.clock.elapsed();
            if now >= end {
                return (StepProgress { taken, done: true }, Ok(()));
            }
            if let Err(e) = self.step(step.min(end - now)) {
                return (StepProgress { taken, done: true }, Err(e));
            }
            taken += 1;
        }
        let done = self.clock.elapsed() >= end;
        (StepProgress { taken, done }, Ok(()))
    }

    /// Stage 1: checks the step (positive, and the clock can take it), lists the integrated
    /// roots, orders the kinematically held trees if the topology changed, checks that every
    /// hold can be applied, and clears the scratch. Returns the step in seconds.
    fn begin_step(&mut self, step: Duration) -> Result<f64> {
        let h = step.to_seconds();
        if h <= 0.0 || !h.is_finite() {
            return Err(Error::Time {
                what: format!("step {step}"),
                reason: "a step must be positive".into(),
            });
        }
        self.clock.check_advance(step)?;
        self.order_kinematic_holds()?;
        self.roots.clear();
        self.roots.extend(
            self.bodies
                .iter()
                .filter(|(_, b)| b.parent.is_none() && b.kinematic.is_none())
                .map(|(id, _)| id),
        );
        self.pending.clear();
        self.pending_user_states.clear();
        self.pending_user_segments.clear();
        self.pending_wheels.clear();
        Ok(h)
    }

    /// Stage 2: the environment's time arguments at the step's start, and its slow terms
    /// (only with planets: the TDB conversion costs).
    fn environment_at_step_start(&mut self) -> Result<Option<EnvironmentTime>> {
        if self.environment.is_none() {
            return Ok(None);
        }
        let time = EnvironmentTime::of(&self.clock.now());
        self.refresh_slow_terms(&time)?;
        Ok(Some(time))
    }

    /// Stage 3, per integrated root: integrates the tree's integrated frame and its user
    /// states over the step and keeps the result in the scratch (`pending`), checked finite.
    fn integrate_root(&mut self, root: BodyId, h: f64, step_start: Option<EnvironmentTime>) -> Result<()> {
        let t = self.clock.elapsed_seconds();
        let model = self.rigid_body_model(root)?;
        let models_need_planets = self.gather_stage_models(root);
        let origin = match self.integration_origin(root)? {
            Some(o) => Some(o),
            None if models_need_planets => self.integration_origin_in_environment(root)?,
            None => None,
        };
        let frame = self.bodies[root].frames[self.integrated_index(root)].frame;
        let s = *self.frames.get(frame)?.state();
        let mut state = RigidState {
            position: s.position,
            velocity: s.velocity,
            attitude: *s.attitude().as_unit_quaternion(),
            ang_vel: s.ang_vel,
        };
        let (range, segments) = self.gather_user_states(root)?;
        let range = range.start..self.gather_wheels(root, range.start);
        let (kind, attitude) = (self.integrator_kind, self.attitude_integration);
        let integrator = match self.integrators.get_mut(root) {
            Some(i) if i.kind() == kind && i.attitude() == attitude && i.extra_len() == range.len() => i,
            _ => {
                self.integrators
                    .insert(root, Integrator::with_attitude(kind, range.len(), attitude));
                self.integrators.get_mut(root).ok_or_else(|| Error::StaleHandle {
                    kind: "integrator",
                    handle: format!("{root:?}"),
                })?
            }
        };
        let gravity = self.body_gravity.get(root).unwrap_or(&self.no_gravity);
        let model_nodes = self
            .stage_models
            .iter()
            .filter_map(|e| self.load_models.get(e.body)?.get(e.index))
            .flat_map(|m| m.planets.iter())
            .filter(|(node, _)| *node < 64)
            .fold(0u64, |mask, (node, _)| mask | (1u64 << node));
        let environment = match (origin, &self.environment, step_start) {
            (Some(origin), Some(environment), Some(step_start)) => Some(BodyEnvironment {
                environment,
                gravity,
                origin,
                positions: environment.position_mask(gravity.source_mask(), origin.node),
                start: step_start,
                start_elapsed: t,
                held_at_start: self.ephemeris_update == EphemerisUpdate::PerStep,
                model_nodes,
                slow: &self.environment_slow,
                snapshot: &mut self.environment_snapshot,
            }),
            _ => None,
        };
        let user = TreeUserStates {
            states: &self.user_states,
            segments: &self.pending_user_segments[segments.clone()],
            start: range.start,
        };
        integrator
            .step(
                t,
                h,
                &mut state,
                &mut self.pending_user_states[range.clone()],
                &mut BodyDynamics {
                    model: &model,
                    user,
                    environment,
                    models: StageModels {
                        entries: &self.stage_models,
                        models: &self.load_models,
                    },
                    wheels: &self.stage_wheels,
                },
            )
            .map_err(|error| Error::InBody {
                body: self.bodies[root].name.clone(),
                time: t,
                source: Box::new(error),
            })?;
        // A part whose dynamics is off is held, not integrated (JEOD DynBody): its loads
        // are still collected, and its rates stay what they were.
        if !model.translational {
            state.position = s.position;
            state.velocity = s.velocity;
        }
        if !model.rotational {
            state.attitude = *s.attitude().as_unit_quaternion();
            state.ang_vel = s.ang_vel;
        }
        self.check_integrated(root, t, &state, range)?;
        self.check_propagation_bounded(root, t, &state)?;
        self.pending.push((root, state, model, segments));
        Ok(())
    }

    /// The user states of every body of `root`'s tree, copied in a row into the scratch
    /// (integrated with the tree in lockstep: JEOD moves a child's integrable objects to its
    /// root on attach). Returns their range in `pending_user_states` and the range of their
    /// segments in `pending_user_segments`.
    fn gather_user_states(&mut self, root: BodyId) -> Result<(Range<usize>, Range<usize>)> {
        let start = self.pending_user_states.len();
        let first_segment = self.pending_user_segments.len();
        for &body in &self.bodies[root].tree {
            let Some(u) = self.user_states.get(body) else {
                continue;
            };
            if u.derivative.is_none() {
                return Err(Error::InvalidValue {
                    what: format!("user states of body '{}'", self.bodies[body].name),
                    rule:
                        "their derivative was not restored with the World: set it again with set_user_states"
                            .into(),
                });
            }
            let at = self.pending_user_states.len();
            self.pending_user_states.extend_from_slice(&u.values);
            self.pending_user_segments
                .push((body, at..self.pending_user_states.len()));
        }
        Ok((
            start..self.pending_user_states.len(),
            first_segment..self.pending_user_segments.len(),
        ))
    }

    /// An error unless the new state of `root` and its user states (`range` of the scratch)
    /// are finite: the run then stops with the last good state kept.
    fn check_integrated(&self, root: BodyId, t: f64, state: &RigidState, range: Range<usize>) -> Result<()> {
        if !self.pending_user_states[range].iter().all(|x| x.is_finite()) {
            return Err(Error::InvalidValue {
                what: format!(
                    "user states of body '{}' after the step from t = {t} s",
                    self.bodies[root].name
                ),
                rule: "they are not finite; the run stops with the last good state kept".into(),
            });
        }
        let finite = [state.position, state.velocity, state.ang_vel]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()))
            && state.attitude.coords.iter().all(|x| x.is_finite());
        if !finite {
            return Err(Error::InvalidValue {
                what: format!(
                    "state of body '{}' after the step from t = {t} s",
                    self.bodies[root].name
                ),
                rule: "the integrated state is not finite; the run stops with the last good state kept"
                    .into(),
            });
        }
        Ok(())
    }

    /// An error unless every body frame of `root`'s tree stays finite when the new state is
    /// propagated to it (the commit cannot fail): with `d` the largest distance of a body
    /// frame from the integrated frame's origin, `|r| + d` and `|v| + |ω| d` must stay below
    /// 1e307 (m, m/s), far from overflow whatever the rounding of the rigid offsets.
    fn check_propagation_bounded(&mut self, root: BodyId, t: f64, state: &RigidState) -> Result<()> {
        if self.bodies[root].frame_offsets.is_none() {
            let offsets = self.frame_offsets(root);
            self.bodies[root].frame_offsets = Some(offsets);
        }
        let reach = self.bodies[root].frame_offsets.as_ref().map_or(0.0, |o| {
            o.iter().fold(0.0f64, |d, f| d.max(f.pose.position().norm()))
        });
        const BOUND: f64 = 1e307;
        let position = state.position.norm() + reach;
        let velocity = state.velocity.norm() + state.ang_vel.norm() * reach;
        if position < BOUND && velocity < BOUND {
            return Ok(());
        }
        Err(Error::InvalidValue {
            what: format!("state of body '{}' after the step from t = {t} s", self.bodies[root].name),
            rule: format!(
                "propagated to its frames it would overflow (|r| + reach = {position:e} m, |v| + |ω| reach = {velocity:e} m/s); the run stops with the last good state kept"
            ),
        })
    }

    /// Stage 4: the planets at the step's end, into the snapshot (before anything is
    /// committed: an ephemeris error leaves the World as it was).
    fn planets_at_step_end(&mut self, step_start: Option<EnvironmentTime>, h: f64) -> Result<()> {
        if let (Some(environment), Some(step_start)) = (&self.environment, step_start) {
            environment.snapshot(
                &step_start.plus_seconds(h),
                &self.environment_slow,
                u64::MAX,
                u64::MAX,
                &mut self.environment_snapshot,
            )?;
        }
        Ok(())
    }

    /// Stage 5 (the commit): writes every root's new state to its integrated frame and its
    /// user states, and propagates the state to every body frame of its tree.
    fn commit_pending_states(&mut self) {
        for k in 0..self.pending.len() {
            let (root, state, _, segments) = self.pending[k].clone();
            for (body, range) in &self.pending_user_segments[segments] {
                if let Some(u) = self.user_states.get_mut(*body) {
                    u.values.copy_from_slice(&self.pending_user_states[range.clone()]);
                }
            }
            let frame = self.bodies[root].frames[self.integrated_index(root)].frame;
            if let Some(target) = self.frames.state_mut(frame) {
                target.position = state.position;
                target.velocity = state.velocity;
                target.set_attitude(LeftQuaternion::from_unit_quaternion(state.attitude));
                target.ang_vel = state.ang_vel;
            }
            self.propagate_items_from_integrated(root, StateItems::ALL);
        }
        for k in 0..self.pending_wheels.len() {
            let (body, index, slot) = self.pending_wheels[k];
            if let Some(e) = self.wheels.get_mut(body).and_then(|w| w.get_mut(index)) {
                e.momentum = self.pending_user_states[slot];
            }
        }
    }

    /// Stage 6: the vehicle-point derivatives of every committed root.
    fn compute_pending_point_derivatives(&mut self) {
        for k in 0..self.pending.len() {
            let (root, _, model, _) = self.pending[k].clone();
            self.compute_point_derivatives(root, &model, false);
        }
    }

    /// Computes the derivatives (acceleration, non-gravitational acceleration, angular
    /// acceleration; [`World::frame_derivatives`]) of every frame of every integrated body
    /// at the current state and loads, as the step does for vehicle points: after an event,
    /// an attachment or a change of loads they are those of the new configuration, and a
    /// root needs no `compute_point_derivatives`. Bodies without a full state and held
    /// bodies keep what they had. Changes no state; allocates (not for the step loop).
    pub fn update_derivatives(&mut self) -> Result<()> {
        let roots: Vec<BodyId> = self
            .bodies
            .iter()
            .filter(|(_, b)| b.parent.is_none() && b.kinematic.is_none())
            .map(|(id, _)| id)
            .collect();
        for root in roots {
            if self.integrated_items(root) != StateItems::ALL {
                continue;
            }
            let model = self.rigid_body_model(root)?;
            self.compute_point_derivatives(root, &model, true);
        }
        Ok(())
    }

    /// The model of `root`'s integrated frame from its composite mass properties and its
    /// tree's collected loads; requires the full state.
    pub(crate) fn rigid_body_model(&mut self, root: BodyId) -> Result<RigidBodyModel> {
        let known = self.integrated_items(root);
        if known != StateItems::ALL {
            let frame = self.bodies[root].frames[self.integrated_index(root)].frame;
            return Err(Error::IncompleteState {
                body: self.bodies[root].name.clone(),
                operation: "a time step".into(),
                frame: self.frame_name(frame),
                missing: StateItems::ALL.without(known).to_string(),
                initialized: known.to_string(),
            });
        }
        let loads = self.collect_loads(root);
        let b = &self.bodies[root];
        let node = self.mass.get(b.mass)?;
        let comp = node.composite();
        let t_sb = comp.t_struct_body();
        let (force, torque, com, inertia, inverse_inertia) = match b.options.integrated {
            IntegratedFrame::CompositeBody => (
                t_sb * loads.total_force(),
                t_sb * loads.total_torque(),
                Vector3::zeros(),
                *comp.inertia().matrix(),
                *comp.inverse_inertia(),
            ),
            IntegratedFrame::Structure => (
                loads.total_force(),
                loads.total_torque(),
                *comp.position(),
                *comp.inertia_in_structure_axes(),
                t_sb.transpose() * comp.inverse_inertia() * t_sb,
            ),
        };
        // Wheels: Euler's equation with I' = I − Σ J â âᵀ (the rotors' spin is integrated).
        let (inertia, inverse_inertia) = if self.wheels.is_empty() {
            (inertia, inverse_inertia)
        } else {
            let spin = self.wheel_spin_inertia(root);
            if spin == Matrix3::zeros() {
                (inertia, inverse_inertia)
            } else {
                let reduced = inertia - spin;
                let inverse = reduced.try_inverse().ok_or_else(|| Error::InvalidValue {
                    what: format!("reaction wheels of body '{}'", self.bodies[root].name),
                    rule: "the body's inertia less the wheels' spin inertias is singular: the wheels' inertia must be part of the body's".into(),
                })?;
                (reduced, inverse)
            }
        };
        let b = &self.bodies[root];
        Ok(RigidBodyModel {
            mass: comp.mass(),
            inertia,
            inverse_inertia,
            force,
            torque,
            center_of_mass: com,
            gravity: self.gravity,
            translational: b.options.translational_dynamics,
            rotational: b.options.rotational_dynamics,
        })
    }

    /// Vehicle-point derivatives (spec §3.4.17): for the registered vehicle points of the root
    /// body, and for every frame (CoM frames included) of any body of the tree whose
    /// `compute_point_derivatives` flag is set,
    /// from the equations of motion at the committed state. Nothing is evaluated for a tree
    /// without such points.
    fn compute_point_derivatives(&mut self, root: BodyId, model: &RigidBodyModel, every_frame: bool) {
        let wanted = |b: &crate::body::DynBody, is_root: bool| {
            every_frame
                || b.options.compute_point_derivatives
                || (is_root && b.frames.iter().any(|f| f.kind.is_vehicle_point()))
        };
        let any = self.bodies[root]
            .tree
            .iter()
            .any(|&b| wanted(&self.bodies[b], b == root));
        if !any {
            return;
        }
        let integrated = self.integrated_index(root);
        let frame = self.bodies[root].frames[integrated].frame;
        let Ok(s) = self.frames.get(frame).map(|f| *f.state()) else {
            return;
        };
        let t_ix: Matrix3 = *s.matrix();
        let r_cm = s.position + t_ix.tr_mul(&model.center_of_mass);
        // Environment terms at the committed state; the planets are at the step's end. (The
        // last stage evaluated gravity near this point, so an evaluation error here is not
        // expected; if one occurs the derivatives are left out rather than half-committed.)
        let (mut terms, environment_gradient) =
            match self.environment_terms_now(root, model, &s.position, &t_ix) {
                Ok(x) => x,
                Err(_) => return,
            };
        terms.torque += self.wheel_torque_now(root, &s.ang_vel);
        // The load models at the committed state (the planets at the step's end).
        self.gather_stage_models(root);
        if !self.stage_models.is_empty() {
            let Ok(origin) = self.integration_origin_in_environment(root) else {
                return;
            };
            let planets = match (&self.environment, &origin) {
                (Some(e), Some(o)) => Some((e, o, &self.environment_snapshot[..])),
                _ => None,
            };
            let models = StageModels {
                entries: &self.stage_models,
                models: &self.load_models,
            };
            let state = RigidState {
                position: s.position,
                velocity: s.velocity,
                attitude: *s.attitude().as_unit_quaternion(),
                ang_vel: s.ang_vel,
            };
            let t = self.clock.elapsed_seconds();
            match models.loads(t, &state, &t_ix, &model.center_of_mass, planets) {
                Ok((force, torque)) => {
                    terms.force += force;
                    terms.torque += torque;
                }
                Err(_) => return,
            }
        }
        let acc: Accelerations = model.accelerations_with(&s.position, &t_ix, &s.ang_vel, &terms);
        let gradient = model.gravity.gradient(&r_cm) + environment_gradient;
        let pose_x_inverse: Pose = self.pose_in_root_structure(root, root, integrated).inverse();
        for k in 0..self.bodies[root].tree.len() {
            let body = self.bodies[root].tree[k];
            if body != root && !self.bodies[body].options.compute_point_derivatives && !every_frame {
                continue;
            }
            let all_frames = self.bodies[body].options.compute_point_derivatives || every_frame;
            for index in 0..self.bodies[body].frames.len() {
                if !all_frames && !self.bodies[body].frames[index].kind.is_vehicle_point() {
                    continue;
                }
                let offset = pose_x_inverse.then(&self.pose_in_root_structure(root, body, index));
                let d = FrameDerivatives::of_point(
                    &offset,
                    &model.center_of_mass,
                    &t_ix,
                    &s.ang_vel,
                    &acc,
                    &gradient,
                );
                let f = self.bodies[body].frames[index].frame;
                self.derivatives.insert(f, d);
            }
        }
    }

    /// The last computed second derivatives of a body frame (after a step), if any.
    pub fn frame_derivatives(&self, frame: crate::handles::FrameId) -> Option<FrameDerivatives> {
        self.derivatives.get(frame).copied()
    }
}
