//! Reaction wheels of the World's bodies ([`crate::forces::wheel`]): adding them, commanding
//! their torques, reading their speeds, and what a step needs of them.

use super::World;
use crate::error::{Error, Result};
use crate::forces::{ReactionWheel, WheelEntry};
use crate::handles::BodyId;
use crate::math::{Matrix3, Vector3};

/// One wheel of the tree being integrated, as the stages see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StageWheel {
    /// Spin axis in the root's integrated frame X.
    pub(crate) axis: Vector3,
    /// Parameters.
    pub(crate) wheel: ReactionWheel,
    /// Commanded torque, N·m.
    pub(crate) command: f64,
    /// Index of its momentum among the tree's extra states.
    pub(crate) slot: usize,
}

impl World {
    /// Adds the reaction wheel `name` to `body`, spinning at `speed` (rad/s relative to the
    /// body) with no torque commanded. Errors: bad parameters, a duplicate name, a speed
    /// that is not finite.
    pub fn add_reaction_wheel(
        &mut self,
        body: BodyId,
        name: &str,
        wheel: ReactionWheel,
        speed: f64,
    ) -> Result<()> {
        let b = self.body(body)?;
        Error::check_name("reaction wheel", name)?;
        let label = format!("reaction wheel '{}.{name}'", b.name);
        wheel.validate(&label)?;
        Error::check_finite(|| format!("{label} speed"), &[speed])?;
        if self
            .wheels
            .get(body)
            .is_some_and(|w| w.iter().any(|e| e.name == name))
        {
            return Err(Error::DuplicateName {
                kind: "reaction wheel",
                name: format!("{}.{name}", b.name),
            });
        }
        // h = J (Ω + â·ω): the body's rate about the axis now (0 before its rate is set).
        let frame = b.structure();
        let omega = if self
            .initialized_items(frame)?
            .contains(crate::body::StateItems::RATE)
        {
            self.frames.get(frame)?.state().ang_vel
        } else {
            Vector3::zeros()
        };
        let momentum = wheel.spin_inertia * (speed + wheel.axis.dot(&omega));
        if !self.wheels.contains_key(body) {
            self.wheels.insert(body, Vec::new());
        }
        if let Some(list) = self.wheels.get_mut(body) {
            list.push(WheelEntry {
                name: name.into(),
                wheel,
                momentum,
                command: 0.0,
            });
        }
        let root = self.root_body(body)?;
        self.integrators.remove(root);
        Ok(())
    }

    fn wheel_mut(&mut self, body: BodyId, name: &str) -> Result<&mut WheelEntry> {
        let body_name = self.body(body)?.name.clone();
        self.wheels
            .get_mut(body)
            .and_then(|w| w.iter_mut().find(|e| e.name == name))
            .ok_or_else(|| Error::UnknownName {
                kind: "reaction wheel",
                name: format!("{body_name}.{name}"),
            })
    }

    /// Commands the motor torque (N·m, finite) of a wheel; held until changed.
    pub fn set_wheel_torque(&mut self, body: BodyId, name: &str, torque: f64) -> Result<()> {
        Error::check_finite(|| format!("torque command of reaction wheel '{name}'"), &[torque])?;
        self.wheel_mut(body, name)?.command = torque;
        Ok(())
    }

    /// A wheel's spin momentum `h` (N·m·s) and its speed relative to the body (rad/s).
    pub fn wheel_state(&self, body: BodyId, name: &str) -> Result<(f64, f64)> {
        let b = self.body(body)?;
        let e = self
            .wheels
            .get(body)
            .and_then(|w| w.iter().find(|e| e.name == name))
            .ok_or_else(|| Error::UnknownName {
                kind: "reaction wheel",
                name: format!("{}.{name}", b.name),
            })?;
        let omega = self.frames.get(b.structure())?.state().ang_vel;
        Ok((
            e.momentum,
            e.momentum / e.wheel.spin_inertia - e.wheel.axis.dot(&omega),
        ))
    }

    /// [`Self::wheel_state`] of the wheel at `index` (in the order they were added).
    pub fn wheel_state_at(&self, body: BodyId, index: usize) -> Result<(f64, f64)> {
        let b = self.body(body)?;
        let e = self
            .wheels
            .get(body)
            .and_then(|w| w.get(index))
            .ok_or_else(|| Error::InvalidValue {
                what: format!("reaction wheel {index} of body '{}'", b.name),
                rule: "the body has fewer wheels".into(),
            })?;
        let omega = self.frames.get(b.structure())?.state().ang_vel;
        Ok((
            e.momentum,
            e.momentum / e.wheel.spin_inertia - e.wheel.axis.dot(&omega),
        ))
    }

    /// The wheels of `body`, in the order they were added.
    pub fn wheels(&self, body: BodyId) -> Result<&[WheelEntry]> {
        self.body(body)?;
        Ok(self.wheels.get(body).map_or(&[], |w| w.as_slice()))
    }

    /// Appends the momenta of the wheels of `root`'s tree to the step's extra states (after
    /// the tree's user states, which start at `start`) and fills `stage_wheels`; returns
    /// the new end of the tree's extras.
    pub(crate) fn gather_wheels(&mut self, root: BodyId, start: usize) -> usize {
        self.stage_wheels.clear();
        if self.wheels.is_empty() {
            return self.pending_user_states.len();
        }
        let integrated = self.integrated_index(root);
        let x_inverse = self.pose_in_root_structure(root, root, integrated).inverse();
        for k in 0..self.bodies[root].tree.len() {
            let body = self.bodies[root].tree[k];
            let Some(list) = self.wheels.get(body) else {
                continue;
            };
            let t_xs = *x_inverse
                .then(&self.pose_in_root_structure(root, body, crate::body::STRUCTURE))
                .matrix();
            for (index, e) in list.iter().enumerate() {
                let slot = self.pending_user_states.len();
                self.pending_user_states.push(e.momentum);
                self.pending_wheels.push((body, index, slot));
                self.stage_wheels.push(StageWheel {
                    axis: t_xs.tr_mul(&e.wheel.axis),
                    wheel: e.wheel,
                    command: e.command,
                    slot: slot - start,
                });
            }
        }
        self.pending_user_states.len()
    }

    /// Calls `f` with every wheel of `root`'s tree and its axis in the axes of the root's
    /// integrated frame X.
    fn for_each_wheel_in_x(&self, root: BodyId, mut f: impl FnMut(&WheelEntry, Vector3)) {
        if self.wheels.is_empty() {
            return;
        }
        let integrated = self.integrated_index(root);
        let x_inverse = self.pose_in_root_structure(root, root, integrated).inverse();
        for &body in &self.bodies[root].tree {
            let Some(list) = self.wheels.get(body) else {
                continue;
            };
            let t_xs = *x_inverse
                .then(&self.pose_in_root_structure(root, body, crate::body::STRUCTURE))
                .matrix();
            for e in list {
                f(e, t_xs.tr_mul(&e.wheel.axis));
            }
        }
    }

    /// The wheels' torque on `root`'s tree now (X axes), its integrated frame turning at
    /// `omega` (X axes), with the committed momenta and the current commands.
    pub(crate) fn wheel_torque_now(&self, root: BodyId, omega: &Vector3) -> Vector3 {
        let mut torque = Vector3::zeros();
        self.for_each_wheel_in_x(root, |e, a| {
            let speed = e.momentum / e.wheel.spin_inertia - a.dot(omega);
            let tau = e.wheel.applied_torque(e.command, speed);
            torque += -omega.cross(&(a * e.momentum)) - a * tau;
        });
        torque
    }

    /// `Σ J â âᵀ` of the wheels of `root`'s tree, in the axes of its integrated frame.
    pub(crate) fn wheel_spin_inertia(&self, root: BodyId) -> Matrix3 {
        let mut sum = Matrix3::zeros();
        self.for_each_wheel_in_x(root, |e, a| sum += a * a.transpose() * e.wheel.spin_inertia);
        sum
    }
}

/// The wheels' terms of Euler's equation at a stage with angular velocity `omega` (X axes)
/// and the wheels' momenta in `extra` (indexed by their slots): the torque on the body
/// `−ω × Σ h â − Σ τ â` (X axes); writes each wheel's `ḣ = τ` into `extra_derivative`.
pub(crate) fn wheel_torque(
    wheels: &[StageWheel],
    omega: &Vector3,
    extra: &[f64],
    extra_derivative: &mut [f64],
) -> Vector3 {
    let mut momentum = Vector3::zeros();
    let mut reaction = Vector3::zeros();
    for w in wheels {
        let h = extra[w.slot];
        let speed = h / w.wheel.spin_inertia - w.axis.dot(omega);
        let torque = w.wheel.applied_torque(w.command, speed);
        extra_derivative[w.slot] = torque;
        momentum += w.axis * h;
        reaction += w.axis * torque;
    }
    -omega.cross(&momentum) - reaction
}
