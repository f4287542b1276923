//! `World` methods: reaction wheels (momentum devices integrated with the state).

use super::*;

#[pymethods]
impl PyWorld {
    /// Adds the reaction wheel ``name`` to ``body``: spin ``axis`` (unit, structural frame),
    /// ``spin_inertia`` J (kg·m² about the axis; part of the body's given inertia),
    /// ``max_torque`` (N·m) and ``max_speed`` (rad/s relative to the body; default none),
    /// spinning at ``speed`` (rad/s relative to the body) with no torque commanded. Its spin
    /// momentum ``h = J (Ω + â·ω)`` is integrated with the state (``ḣ`` = the motor torque,
    /// ``−τ â`` on the body; Euler's equation with ``I − Σ J â âᵀ``), so the total angular
    /// momentum of body and wheels is conserved under wheel torques.
    ///
    /// Raises UnknownNameError, DuplicateNameError, InvalidValueError (a non-unit axis,
    /// J ≤ 0, a limit ≤ 0), NonFiniteError.
    #[pyo3(signature = (body, name, *, axis, spin_inertia, max_torque=f64::INFINITY, max_speed=f64::INFINITY, speed=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn add_reaction_wheel(
        &mut self,
        body: &str,
        name: &str,
        axis: &Bound<'_, PyAny>,
        spin_inertia: f64,
        max_torque: f64,
        max_speed: f64,
        speed: f64,
    ) -> PyResult<()> {
        let id = self.body_id(body)?;
        let axis = vector3(axis, &|| "axis".to_string())?;
        let wheel = dynbody::forces::ReactionWheel {
            axis,
            spin_inertia,
            max_torque,
            max_speed,
        };
        self.world.add_reaction_wheel(id, name, wheel, speed).py()
    }

    /// Commands the motor torque (N·m) of a wheel, held until changed (clamped to its
    /// ``max_torque``; none taken that would spin it past ``max_speed``).
    fn set_wheel_torque(&mut self, body: &str, name: &str, torque: f64) -> PyResult<()> {
        let id = self.body_id(body)?;
        self.world.set_wheel_torque(id, name, torque).py()
    }

    /// ``(momentum, speed)`` of a wheel: its spin angular momentum (N·m·s) and its speed
    /// relative to the body (rad/s).
    fn wheel_state(&self, body: &str, name: &str) -> PyResult<(f64, f64)> {
        let id = self.body_id(body)?;
        self.world.wheel_state(id, name).py()
    }

    /// The names of ``body``'s reaction wheels.
    fn wheels(&self, body: &str) -> PyResult<Vec<String>> {
        let id = self.body_id(body)?;
        Ok(self
            .world
            .wheels(id)
            .py()?
            .iter()
            .map(|w| w.name.clone())
            .collect())
    }
}
