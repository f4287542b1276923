//! The World's environment: installing planets, per-body gravity controls, keeping the
//! planetary frames at the clock's time, and the gravity seen by a body at an instant.

use super::World;
use crate::env::{
    ApparentGravity, BodyGravity, EarthSlowTerms, Environment, EnvironmentSpec, EnvironmentTime,
    EphemerisUpdate, GravityControl, IntegrationOrigin, NodeSnapshot,
};
use crate::error::{Error, Result};
use crate::handles::BodyId;
use crate::math::{Matrix3, Vector3};

impl World {
    /// Installs the planets of `spec`: creates `SSB.inertial`, the planets' (and shared
    /// barycentres') inertial frames and the planet-fixed frames, and sets their states at
    /// the clock's time. A World has at most one environment. On error nothing changes
    /// (an epoch outside the ephemeris, a name taken, an unknown body).
    pub fn set_environment(&mut self, spec: EnvironmentSpec) -> Result<()> {
        if self.environment.is_some() {
            return Err(Error::InvalidValue {
                what: "environment".into(),
                rule: "the World already has one (planets are installed once, before the bodies)".into(),
            });
        }
        let mut frames = self.frames.clone();
        let environment = Environment::build(spec, &mut frames)?;
        let n = environment.node_count();
        let mut slow = vec![None; n];
        let mut snapshot = vec![NodeSnapshot::default(); n];
        let time = EnvironmentTime::of(&self.clock.now());
        environment.slow_terms(&time, &mut slow)?;
        environment.snapshot(&time, &slow, u64::MAX, u64::MAX, &mut snapshot)?;
        for (frame, state) in environment.frame_states(&snapshot) {
            frames.set_state(frame, state)?;
        }
        self.frames = frames;
        self.environment = Some(environment);
        self.environment_slow = slow;
        self.environment_snapshot = snapshot;
        self.environment_slow_time = Some(time);
        Ok(())
    }

    /// The environment, if one is installed.
    pub fn environment(&self) -> Option<&Environment> {
        self.environment.as_ref()
    }

    /// Sets all gravity controls of `body` (replacing any it had) and whether it feels
    /// gravity-gradient torque. Gravity acts on root bodies (at the composite CoM, with the
    /// root's controls); a child's controls take effect when it flies on its own. Changes
    /// nothing on error.
    pub fn set_gravity_controls(
        &mut self,
        body: BodyId,
        controls: Vec<GravityControl>,
        gradient_torque: bool,
    ) -> Result<()> {
        let name = self.body(body)?.name.clone();
        let environment = self.environment.as_ref().ok_or_else(|| Error::InvalidValue {
            what: format!("gravity controls of body '{name}'"),
            rule: "need an environment (set_environment) with the planets they name".into(),
        })?;
        let gravity = environment.resolve_controls(&name, controls, gradient_torque)?;
        self.body_gravity.insert(body, gravity);
        Ok(())
    }

    /// Adds or replaces the control of one source of `body` (during a run too: JEOD's
    /// gravity controls may be changed at any time), keeping the others.
    pub fn set_gravity_control(&mut self, body: BodyId, control: GravityControl) -> Result<()> {
        let (mut controls, torque) = match self.body_gravity.get(body) {
            Some(g) => (g.controls.clone(), g.gradient_torque),
            None => (Vec::new(), false),
        };
        match controls.iter_mut().find(|c| c.source == control.source) {
            Some(c) => *c = control,
            None => controls.push(control),
        }
        self.set_gravity_controls(body, controls, torque)
    }

    /// Switches gravity-gradient torque of `body` on or off.
    pub fn set_gravity_gradient_torque(&mut self, body: BodyId, on: bool) -> Result<()> {
        let controls = self
            .body_gravity
            .get(body)
            .map(|g| g.controls.clone())
            .unwrap_or_default();
        self.set_gravity_controls(body, controls, on)
    }

    /// The gravity settings of `body`, if it has any.
    pub fn gravity_controls(&self, body: BodyId) -> Option<&BodyGravity> {
        self.body_gravity.get(body)
    }

    /// Puts every planetary frame at the clock's time (after a step, a new epoch).
    pub(crate) fn update_environment_frames(&mut self) -> Result<()> {
        let Some(environment) = &mut self.environment else {
            return Ok(());
        };
        if environment.needs_relink() {
            environment.relink()?;
        }
        let _ = environment;
        let time = EnvironmentTime::of(&self.clock.now());
        self.environment_slow_time = None;
        self.refresh_slow_terms(&time)?;
        if let Some(environment) = &self.environment {
            environment.snapshot(
                &time,
                &self.environment_slow,
                u64::MAX,
                u64::MAX,
                &mut self.environment_snapshot,
            )?;
        }
        self.set_environment_frames_from_snapshot();
        Ok(())
    }

    /// Where `root`'s integration frame sits among the environment's nodes, for a root that
    /// has active gravity controls (`None`: no environment gravity acts on it). Errors when
    /// the integration frame is not connected to the environment's root.
    pub(crate) fn integration_origin(&self, root: BodyId) -> Result<Option<IntegrationOrigin>> {
        let Some(gravity) = self.body_gravity.get(root) else {
            return Ok(None);
        };
        if !gravity.any_active() {
            return Ok(None);
        }
        self.integration_origin_in_environment(root)
    }

    /// Where `root`'s integration frame sits among the environment's nodes, whatever its
    /// gravity (`None`: no environment).
    pub(crate) fn integration_origin_in_environment(
        &self,
        root: BodyId,
    ) -> Result<Option<IntegrationOrigin>> {
        let Some(environment) = &self.environment else {
            return Ok(None);
        };
        let integration = self.bodies[root].integration_frame;
        // The nearest ancestor (or self) that is a node frame or the root.
        let mut cursor = Some(integration);
        while let Some(f) = cursor {
            let node = environment.node_of_frame(f);
            if node.is_some() || f == environment.root_frame() {
                let offset_state = self.frames.relative_state(integration, f)?;
                let turned = offset_state.matrix();
                let turned = if *turned == Matrix3::identity() {
                    None
                } else {
                    Some(*turned)
                };
                return Ok(Some(IntegrationOrigin {
                    node,
                    offset: offset_state.position,
                    turned,
                }));
            }
            cursor = self.frames.get(f)?.parent();
        }
        Err(Error::NotConnected {
            a: self.frame_name(integration),
            b: crate::env::ROOT_FRAME.into(),
        })
    }

    /// The apparent gravitational acceleration (m/s², integration-frame axes) and gradient
    /// (1/s²) at the composite CoM of `body`'s root now, as the equations of motion see it.
    pub fn gravity_at_center_of_mass(&self, body: BodyId) -> Result<(Vector3, Matrix3)> {
        let root = self.root_body(body)?;
        let Some(origin) = self.integration_origin(root)? else {
            return Ok((Vector3::zeros(), Matrix3::zeros()));
        };
        let (Some(environment), Some(gravity)) = (&self.environment, self.body_gravity.get(root)) else {
            return Ok((Vector3::zeros(), Matrix3::zeros()));
        };
        let composite = self.bodies[root].frames[crate::body::COMPOSITE_BODY].frame;
        let r = self.frames.get(composite)?.state().position;
        let ApparentGravity {
            acceleration,
            gradient,
        } = environment.apparent_gravity(gravity, &origin, &self.environment_snapshot, &r, true)?;
        Ok((acceleration, gradient))
    }
}

impl World {
    /// Recomputes the slow Earth-orientation terms when they are older than the
    /// environment's update interval (or missing).
    pub(crate) fn refresh_slow_terms(&mut self, time: &EnvironmentTime) -> Result<()> {
        let Some(environment) = &mut self.environment else {
            return Ok(());
        };
        if environment.needs_relink() {
            environment.relink()?;
        }
        let n = environment.node_count();
        if self.environment_slow.len() != n || self.environment_snapshot.len() != n {
            self.environment_slow.resize(n, None);
            self.environment_snapshot.resize(n, NodeSnapshot::default());
            self.environment_slow_time = None;
        }
        let due = match self.environment_slow_time {
            Some(last) => {
                (((time.tt_jd1 - last.tt_jd1) + (time.tt_jd2 - last.tt_jd2)) * 86_400.0).abs()
                    >= environment.orientation_update_interval
            }
            None => true,
        };
        if due {
            environment.slow_terms(time, &mut self.environment_slow)?;
            self.environment_slow_time = Some(*time);
        }
        Ok(())
    }

    /// Sets the planetary frames from the scratch snapshot (taken at the clock's time).
    /// `Err(BelowSurface)` for the first root body (in body order) whose composite CoM is
    /// below the reference surface of an installed planet: the Earth's WGS-84 ellipsoid in
    /// `Earth.pfix` (or a sphere of its equatorial radius without one), every other planet a
    /// sphere of its equatorial radius (its field's reference radius, else the IAU value of
    /// [`crate::env::default_radius`]). Planets of unknown radius are not checked; a body
    /// held kinematically is not checked.
    pub fn check_above_surfaces(&self) -> Result<()> {
        let Some(environment) = &self.environment else {
            return Ok(());
        };
        for (id, body) in self.bodies.iter() {
            if body.parent.is_some() || body.kinematic.is_some() {
                continue;
            }
            let composite = body.frames[crate::body::COMPOSITE_BODY].frame;
            for planet in environment.planet_names() {
                let (Ok(radius), Some((inertial, fixed))) =
                    (environment.radius(planet), environment.frames_of(planet))
                else {
                    continue;
                };
                let earth = planet == "Earth";
                let reference = if earth {
                    fixed.unwrap_or(inertial)
                } else {
                    inertial
                };
                let position = self.frames.relative_state(composite, reference)?.position;
                if position.norm() >= radius {
                    continue; // outside the sphere through the equator: above any ellipsoid
                }
                let shape = match (earth, fixed) {
                    (true, Some(_)) => crate::derived::PlanetShape::wgs84(),
                    _ => crate::derived::PlanetShape::Spherical { radius },
                };
                let altitude = shape.position_to_geodetic(&position)?.altitude;
                if altitude < 0.0 {
                    return Err(Error::BelowSurface {
                        body: self.bodies[id].name.clone(),
                        planet: planet.to_owned(),
                        altitude,
                        depth: -altitude,
                        time: self.clock.elapsed_seconds(),
                    });
                }
            }
        }
        Ok(())
    }

    pub(crate) fn set_environment_frames_from_snapshot(&mut self) {
        let Some(environment) = &self.environment else {
            return;
        };
        for (frame, state) in environment.frame_states(&self.environment_snapshot) {
            if let Some(target) = self.frames.state_mut(frame) {
                *target = state;
            }
        }
    }

    /// Environment terms (apparent gravity at the CoM, gravity-gradient torque) and the
    /// gravity gradient for `root` with its integrated frame at `r`, `t_ix`, the planets as
    /// in the scratch snapshot.
    pub(crate) fn environment_terms_now(
        &self,
        root: BodyId,
        model: &crate::dynamics::RigidBodyModel,
        r: &Vector3,
        t_ix: &Matrix3,
    ) -> Result<(crate::dynamics::EnvironmentTerms, Matrix3)> {
        let none = (crate::dynamics::EnvironmentTerms::default(), Matrix3::zeros());
        let Some(origin) = self.integration_origin(root)? else {
            return Ok(none);
        };
        let (Some(environment), Some(gravity)) = (&self.environment, self.body_gravity.get(root)) else {
            return Ok(none);
        };
        environment_terms(
            environment,
            gravity,
            &origin,
            &self.environment_snapshot,
            model,
            r,
            t_ix,
            true,
        )
    }
}

/// The environment terms of the equations of motion for a body with `gravity` controls whose
/// integration frame is `origin`, its integrated frame at `r` (m) with attitude `t_ix`, the
/// planets as in `snapshot`: the apparent gravity at the composite CoM, the gravity-gradient
/// torque about it (X axes; when switched on and the rotational dynamics are), and the
/// gravity gradient (integration-frame axes; computed when `with_gradient` or the torque
/// needs it, else zero).
#[allow(clippy::too_many_arguments)]
pub(crate) fn environment_terms(
    environment: &Environment,
    gravity: &BodyGravity,
    origin: &IntegrationOrigin,
    snapshot: &[NodeSnapshot],
    model: &crate::dynamics::RigidBodyModel,
    r: &Vector3,
    t_ix: &Matrix3,
    with_gradient: bool,
) -> Result<(crate::dynamics::EnvironmentTerms, Matrix3)> {
    let r_cm = model.center_of_mass_position(r, t_ix);
    let torque_on = gravity.gradient_torque() && model.rotational;
    let g = environment.apparent_gravity(gravity, origin, snapshot, &r_cm, with_gradient || torque_on)?;
    let torque = if torque_on {
        crate::env::gravity_gradient_torque(&(t_ix * g.gradient * t_ix.transpose()), &model.inertia)
    } else {
        Vector3::zeros()
    };
    Ok((
        crate::dynamics::EnvironmentTerms {
            gravity: g.acceleration,
            torque,
            force: Vector3::zeros(),
        },
        g.gradient,
    ))
}

/// Scratch type re-exported for the World's fields.
pub(crate) type SlowTerms = Option<EarthSlowTerms>;

impl World {
    /// Chooses when the stages of a step see the planets move: at every stage (the
    /// default) or held at the step's start (JEOD; see [`EphemerisUpdate`]).
    pub fn set_ephemeris_update(&mut self, update: EphemerisUpdate) {
        self.ephemeris_update = update;
    }

    /// When the stages of a step see the planets move.
    pub fn ephemeris_update(&self) -> EphemerisUpdate {
        self.ephemeris_update
    }

    /// Sets how often (s of simulation time, ≥ 0) the slow Earth-orientation terms are
    /// recomputed (see [`Environment::orientation_update_interval`]).
    pub fn set_orientation_update_interval(&mut self, seconds: f64) -> Result<()> {
        let environment = self.environment.as_mut().ok_or_else(|| Error::InvalidValue {
            what: "orientation update interval".into(),
            rule: "needs an environment (set_environment)".into(),
        })?;
        Error::check_finite(|| "orientation update interval".into(), &[seconds])?;
        if seconds < 0.0 {
            return Err(Error::InvalidValue {
                what: "orientation update interval".into(),
                rule: format!("must be ≥ 0 s (got {seconds})"),
            });
        }
        environment.orientation_update_interval = seconds;
        self.environment_slow_time = None;
        Ok(())
    }
}
