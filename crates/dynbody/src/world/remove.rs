//! Removing a DynBody from the World (attached or not; JEOD's SIM_verif_shutdown concern:
//! teardown with attached bodies must be clean).

use super::World;
use crate::error::{Error, Result};
use crate::handles::BodyId;

impl World {
    /// Removes `body`: a kinematic hold is released (its own, and those of trees held to
    /// one of its frames), its child bodies are detached (each
    /// keeps its state and becomes a root), it is detached from its parent (which keeps its
    /// core state), pure mass bodies on it are detached (they stay in the mass tree, free),
    /// and its frames, mass and name are removed.
    ///
    /// Rule, checked before anything changes: no frame other than its own body frames hangs
    /// under one of its body frames (remove those first).
    pub fn remove_body(&mut self, body: BodyId) -> Result<()> {
        let b = self.body(body)?;
        for f in &b.frames {
            let frame = self.frames.get(f.frame)?;
            if let Some(&child) = frame.children().first() {
                return Err(Error::HasChildren {
                    kind: "frame",
                    name: frame.name().to_string(),
                    count: frame.children().len(),
                    first_child: self.frames.name(child)?.to_string(),
                });
            }
        }
        if self.bodies[body].kinematic.is_some() {
            self.detach_from_frame(body)?;
        }
        // Trees held kinematically to one of its frames are released (with that frame's
        // motion at this instant, which they already have).
        let own: Vec<_> = self.bodies[body].frames.iter().map(|f| f.frame).collect();
        let held: Vec<BodyId> = self
            .bodies
            .iter()
            .filter(|(_, b)| b.kinematic.is_some_and(|k| own.contains(&k.reference)))
            .map(|(id, _)| id)
            .collect();
        for other in held {
            self.detach_from_frame(other)?;
        }
        for child in self.bodies[body].children.clone() {
            self.detach(child)?;
        }
        if self.bodies[body].parent.is_some() {
            self.detach(body)?;
        }
        let mass = self.bodies[body].mass;
        let payloads: Vec<_> = self.mass.get(mass)?.children().to_vec();
        for p in payloads {
            self.mass.detach(p)?;
        }
        for f in self.bodies[body].frames.clone() {
            self.frames.remove_frame(f.frame)?;
            self.body_frame_owner.remove(f.frame);
            self.derivatives.remove(f.frame);
        }
        self.mass.remove_body(mass)?;
        self.integrators.remove(body);
        self.user_states.remove(body);
        self.body_gravity.remove(body);
        self.load_models.remove(body);
        self.wheels.remove(body);
        let name = self.bodies[body].name.clone();
        self.body_names.remove(&name);
        self.bodies.remove(body);
        Ok(())
    }
}
