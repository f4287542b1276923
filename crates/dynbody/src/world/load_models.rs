//! Load models of the World's bodies ([`crate::forces`]): adding them, switching them, and
//! the list of a tree's active models that a step evaluates at every stage.

use super::World;
use crate::error::{Error, Result};
use crate::forces::{ModelEntry, ModelKind};
use crate::handles::BodyId;
use crate::loads::LoadCategory;
use crate::math::{Matrix3, Vector3};

/// One active model of a tree as the stages see it: where its body's structural frame S
/// sits in the root's integrated frame X (fixed over a step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StageModel {
    /// The model's body and its index among the body's models.
    pub(crate) body: BodyId,
    pub(crate) index: usize,
    /// `T_X_S`.
    pub(crate) t_xs: Matrix3,
    /// S's origin in X, m, X axes.
    pub(crate) origin: Vector3,
    /// The body's composite CoM in X, m, X axes (a model's force acts through it).
    pub(crate) center_of_mass: Vector3,
}

impl World {
    /// Adds the load model `model` to `body` as `name` (unique among the body's loads and
    /// models), active, in `category`. A model that names a planet needs an environment with
    /// it; its parameters are checked (a typed error names the model and the rule).
    pub fn add_load_model(
        &mut self,
        body: BodyId,
        name: &str,
        category: LoadCategory,
        model: ModelKind,
    ) -> Result<()> {
        let b = self.body(body)?;
        Error::check_name("load model", name)?;
        let label = format!("{} model '{}.{name}'", model.kind(), b.name);
        let taken = b.loads.index(name).is_some()
            || self
                .load_models
                .get(body)
                .is_some_and(|m| m.iter().any(|e| e.name == name));
        if taken {
            return Err(Error::DuplicateName {
                kind: "load",
                name: format!("{}.{name}", b.name),
            });
        }
        model.validate(&label)?;
        let mut planets = Vec::new();
        for planet in model.planets() {
            let env = self.environment().ok_or_else(|| Error::InvalidValue {
                what: label.clone(),
                rule: format!("it needs an environment with the planet '{planet}' (set_environment)"),
            })?;
            let node = env.planet_index(planet)?;
            let shape = if crate::env::naif_id(planet) == Some(10) {
                crate::derived::PlanetShape::Spherical {
                    radius: crate::forces::SUN_RADIUS,
                }
            } else {
                crate::actions::default_shape(env, planet)?
            };
            planets.push((node, shape));
        }
        if planets.len() > crate::forces::MAX_MODEL_PLANETS {
            return Err(Error::InvalidValue {
                what: label,
                rule: format!(
                    "it names {} planets; at most {}",
                    planets.len(),
                    crate::forces::MAX_MODEL_PLANETS
                ),
            });
        }
        if !self.load_models.contains_key(body) {
            self.load_models.insert(body, Vec::new());
        }
        if let Some(models) = self.load_models.get_mut(body) {
            models.push(ModelEntry {
                name: name.into(),
                category,
                active: true,
                model,
                planets,
            });
        }
        Ok(())
    }

    /// Switches the load model `name` of `body` on or off.
    pub fn set_load_model_active(&mut self, body: BodyId, name: &str, active: bool) -> Result<()> {
        let body_name = self.body(body)?.name.clone();
        let entry = self
            .load_models
            .get_mut(body)
            .and_then(|m| m.iter_mut().find(|e| e.name == name))
            .ok_or_else(|| Error::UnknownName {
                kind: "load model",
                name: format!("{body_name}.{name}"),
            })?;
        entry.active = active;
        Ok(())
    }

    /// The load models of `body`, in the order they were added.
    pub fn load_models(&self, body: BodyId) -> Result<&[ModelEntry]> {
        self.body(body)?;
        Ok(self.load_models.get(body).map_or(&[], |m| m.as_slice()))
    }

    /// The loads of the active models of `root`'s tree at the current state (each body's
    /// structural frame relative to the root's integration frame) and the planets as they
    /// are now: `(body, category, load in the body's structural frame)`. Allocates (for
    /// queries and recordings, not the step).
    pub(crate) fn model_loads_now(
        &self,
        root: BodyId,
    ) -> Result<Vec<(BodyId, LoadCategory, crate::loads::Load)>> {
        let mut out = Vec::new();
        if self.load_models.is_empty() {
            return Ok(out);
        }
        let integration = self.bodies[root].integration_frame;
        let origin = self.integration_origin_in_environment(root)?;
        for &body in &self.bodies[root].tree {
            let Some(models) = self.load_models.get(body) else {
                continue;
            };
            if !models.iter().any(|m| m.active) {
                continue;
            }
            if !self.bodies[body].frames[crate::body::STRUCTURE]
                .items
                .contains(crate::body::StateItems::ALL)
            {
                continue;
            }
            let s = self.relative_state(self.bodies[body].structure(), integration)?;
            let frame = crate::forces::FrameAtStage {
                position: s.position,
                velocity: s.velocity,
                attitude: *s.matrix(),
                ang_vel: s.ang_vel,
            };
            for m in models.iter().filter(|m| m.active) {
                let mut buffer =
                    [crate::forces::PlanetAtStage::PLACEHOLDER; crate::forces::MAX_MODEL_PLANETS];
                let n = planets_at_stage(
                    m,
                    self.environment.as_ref().zip(origin.as_ref()),
                    &self.environment_snapshot,
                    &mut buffer,
                );
                let load = crate::forces::LoadModel::evaluate(
                    &m.model,
                    &crate::forces::ModelInput {
                        time: self.clock.elapsed_seconds(),
                        body: frame,
                        planets: &buffer[..n],
                    },
                )?;
                out.push((body, m.category, load));
            }
        }
        Ok(out)
    }

    /// Fills the scratch `stage_models` with the active models of `root`'s tree that act on
    /// the root: all of the root's own, and those of attached bodies whose category is
    /// transmitted (spec §3.1.1.8). Returns whether any of them needs a planet.
    pub(crate) fn gather_stage_models(&mut self, root: BodyId) -> bool {
        self.stage_models.clear();
        let mut needs_planet = false;
        if self.load_models.is_empty() {
            return false;
        }
        let integrated = self.integrated_index(root);
        let x_inverse = self.pose_in_root_structure(root, root, integrated).inverse();
        for k in 0..self.bodies[root].tree.len() {
            let body = self.bodies[root].tree[k];
            let Some(models) = self.load_models.get(body) else {
                continue;
            };
            let structure = x_inverse.then(&self.pose_in_root_structure(root, body, crate::body::STRUCTURE));
            let composite =
                x_inverse.then(&self.pose_in_root_structure(root, body, crate::body::COMPOSITE_BODY));
            for (index, m) in models.iter().enumerate() {
                if !m.active || (body != root && m.category == LoadCategory::NonTransmitted) {
                    continue;
                }
                needs_planet |= !m.planets.is_empty();
                self.stage_models.push(StageModel {
                    body,
                    index,
                    t_xs: *structure.matrix(),
                    origin: *structure.position(),
                    center_of_mass: *composite.position(),
                });
            }
        }
        needs_planet
    }
}

/// Fills `buffer` with the planets of `entry` relative to the integration frame (`place`:
/// the environment and the integration frame's place in it; `None`: no environment, no
/// planets) as in `snapshot`; returns how many.
pub(crate) fn planets_at_stage(
    entry: &ModelEntry,
    place: Option<(&crate::env::Environment, &crate::env::IntegrationOrigin)>,
    snapshot: &[crate::env::NodeSnapshot],
    buffer: &mut [crate::forces::PlanetAtStage; crate::forces::MAX_MODEL_PLANETS],
) -> usize {
    let Some((environment, origin)) = place else {
        return 0;
    };
    let mut n = 0;
    for (slot, &(node, shape)) in buffer.iter_mut().zip(&entry.planets) {
        let (position, velocity, to_fixed, fixed_rate) = environment.node_relative(node, origin, snapshot);
        *slot = crate::forces::PlanetAtStage {
            position,
            velocity,
            to_fixed,
            fixed_rate,
            shape,
        };
        n += 1;
    }
    n
}
