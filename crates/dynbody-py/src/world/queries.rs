//! `World` methods: queries of states, frames, bodies and mass properties.

use super::*;

#[pymethods]
impl PyWorld {
    // --- queries -------------------------------------------------------------------------

    /// The state of ``frame`` relative to its parent (for a body frame: relative to the
    /// integration frame); items not initialized hold whatever was there (a new frame: the
    /// identity state).
    fn state(&self, frame: &str) -> PyResult<PyFrameState> {
        let id = self.frame_id(frame)?;
        Ok((*self.world.frames().get(id).py()?.state()).into())
    }

    /// The state of ``subject`` relative to ``reference`` (JEOD relative state, as
    /// :meth:`FrameTree.relative_state`). TopologyError if the frames are not connected.
    fn relative_state(&self, subject: &str, reference: &str) -> PyResult<PyFrameState> {
        Ok(self
            .world
            .frames()
            .relative_state_by_name(subject, reference)
            .py()?
            .into())
    }

    /// The names of the body frames of ``body``: structure, core_body, composite_body, then
    /// the vehicle points in registration order.
    fn body_frames(&self, body: &str) -> PyResult<Vec<String>> {
        self.body(body)?
            .frames()
            .iter()
            .map(|f| self.frame_name(f.frame))
            .collect()
    }

    /// The name of ``body``'s integration frame.
    fn integration_frame(&self, body: &str) -> PyResult<String> {
        self.frame_name(self.body(body)?.integration_frame())
    }

    /// The name of the body frame ``body`` integrates (would integrate, for an attached
    /// child): ``<body>.composite_body`` or ``<body>.structure``.
    fn integrated_frame(&self, body: &str) -> PyResult<String> {
        self.frame_name(self.body(body)?.integrated_frame())
    }

    /// The options of ``body``: a :class:`BodyOptions` with ``integrated`` (``"composite_body"`` or
    /// ``"structure"``), ``translational_dynamics``, ``rotational_dynamics``,
    /// ``compute_point_derivatives``.
    fn body_options(&self, body: &str) -> PyResult<crate::results::PyBodyOptions> {
        let o = *self.body(body)?.options();
        Ok(crate::results::PyBodyOptions::of(
            &o,
            integrated_name(o.integrated),
        ))
    }

    /// The name of the body ``body`` is attached to, None for a root.
    fn parent_body(&self, body: &str) -> PyResult<Option<String>> {
        self.body(body)?.parent().map(|p| self.body_name(p)).transpose()
    }

    /// The names of the bodies attached to ``body``, in the order they were attached.
    fn child_bodies(&self, body: &str) -> PyResult<Vec<String>> {
        self.body(body)?
            .children()
            .iter()
            .map(|&c| self.body_name(c))
            .collect()
    }

    /// The name of the root of the body tree ``body`` belongs to (``body`` for a root).
    fn root_body(&self, body: &str) -> PyResult<String> {
        let id = self.body_id(body)?;
        self.body_name(self.world.root_body(id).py()?)
    }

    /// The core mass properties of ``body`` (the body alone), in its structural frame.
    fn core(&self, body: &str) -> PyResult<PyMassProperties> {
        let mass = self.body(body)?.mass();
        Ok((*self.world.mass().get(mass).py()?.core()).into())
    }

    /// The composite mass properties of ``body`` (with everything attached below it), in its
    /// structural frame and core body axes.
    fn composite(&self, body: &str) -> PyResult<PyMassProperties> {
        let mass = self.body(body)?.mass();
        Ok((*self.world.mass().get(mass).py()?.composite()).into())
    }

    /// All body names, depth first (every parent before the bodies attached to it): roots
    /// in alphabetical order, children in the order they were attached.
    pub(super) fn bodies(&self) -> PyResult<Vec<String>> {
        let mut roots: Vec<(&str, BodyId)> = self
            .world
            .bodies()
            .filter(|(_, b)| b.parent().is_none())
            .map(|(id, b)| (b.name(), id))
            .collect();
        roots.sort_by(|a, b| a.0.cmp(b.0));
        let mut stack: Vec<BodyId> = roots.into_iter().rev().map(|(_, id)| id).collect();
        let mut out = Vec::new();
        while let Some(id) = stack.pop() {
            let body = self.world.body(id).py()?;
            out.push(body.name().to_owned());
            stack.extend(body.children().iter().rev());
        }
        Ok(out)
    }

    /// All frame names (body frames included), depth first: roots in alphabetical order,
    /// children in the order they were added.
    fn frame_names(&self) -> PyResult<Vec<String>> {
        depth_first_names(self.world.frames())
    }

    /// The name of the parent of ``frame`` (for a body frame: the integration frame), None
    /// for a root.
    fn frame_parent(&self, frame: &str) -> PyResult<Option<String>> {
        let id = self.frame_id(frame)?;
        self.world
            .frames()
            .get(id)
            .py()?
            .parent()
            .map(|p| self.frame_name(p))
            .transpose()
    }
}
