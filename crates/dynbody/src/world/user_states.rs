//! User states: an ODE of the user's integrated in lockstep with a body, by the same
//! integrator and at the same stages (JEOD's associated integrable objects, spec §3.1), e.g.
//! a propellant tank's mass, a battery's charge or an accumulated sensor angle.
//!
//! The user states of every body of a tree are integrated with the tree's root, whatever
//! attaches or detaches: JEOD moves a child's integrable objects to its root on attach and
//! back on detach, so a child's states never stop.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::World;
use crate::error::{Error, Result};
use crate::handles::BodyId;
use crate::integ::RigidState;

/// `derivative(t, body_state, values, derivative_out)`: the time derivative of the user's
/// values at a stage, given the stage time (s from the start), the integrated frame state of
/// the body's tree at that stage (its root's: for an attached body, the composite's), and
/// the values at that stage.
pub type UserStateDerivative = Arc<dyn Fn(f64, &RigidState, &[f64], &mut [f64]) + Send + Sync>;

/// A body's user states.
#[derive(Clone, Serialize, Deserialize)]
pub struct UserStates {
    /// The current values.
    pub(crate) values: Vec<f64>,
    /// Their derivative (not serialized: a restored World needs it set again).
    #[serde(skip)]
    pub(crate) derivative: Option<UserStateDerivative>,
}

impl std::fmt::Debug for UserStates {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("UserStates")
            .field("values", &self.values)
            .field("derivative", &self.derivative.as_ref().map(|_| "<fn>"))
            .finish()
    }
}

impl World {
    /// Attaches user states to a body: `initial` values (finite) and their derivative. They
    /// are integrated with the body's tree from the next step on (the tree's multi-step
    /// history restarts). Replaces any user states the body had.
    pub fn set_user_states(
        &mut self,
        body: BodyId,
        initial: Vec<f64>,
        derivative: UserStateDerivative,
    ) -> Result<()> {
        let b = self.body(body)?;
        Error::check_finite(|| format!("user states of body '{}'", b.name), &initial)?;
        let root = self.root_body(body)?;
        self.user_states.insert(
            body,
            UserStates {
                values: initial,
                derivative: Some(derivative),
            },
        );
        self.integrators.remove(root);
        Ok(())
    }

    /// The current user-state values of a body, if it has any.
    pub fn user_states(&self, body: BodyId) -> Option<&[f64]> {
        self.user_states.get(body).map(|u| u.values.as_slice())
    }
}
