//! The arena of reference frames (JEOD's Reference Frame Model: `RefFrame` links and states).

use std::collections::HashMap;

use serde::{Deserialize, Serialize};
use slotmap::SlotMap;

use super::state::Kinematics;
use super::FrameState;
use crate::error::{Error, Result};
use crate::math::{LeftQuaternion, Matrix3, Vector3};

pub use crate::handles::FrameId;

/// Whether re-parenting keeps the frame where it is in the world or keeps its numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Reparent {
    /// The frame's state relative to every other frame is unchanged; its state relative to
    /// its new parent is recomputed (what a physical re-parenting, such as an
    /// integration-frame switch, needs).
    PreserveWorldState,
    /// The frame's state relative to its parent keeps its values, now relative to the new
    /// parent (the frame and its subtree move in the world).
    KeepRelativeState,
}

/// One reference frame: links, state relative to its parent, and the inertial flag.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Frame {
    name: String,
    parent: Option<FrameId>,
    children: Vec<FrameId>,
    /// Number of links to the root (a root has depth 0).
    depth: u32,
    inertial: bool,
    state: FrameState,
}

impl Frame {
    /// The frame's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Its parent, `None` for a root.
    pub fn parent(&self) -> Option<FrameId> {
        self.parent
    }
    /// Its children, in the order they were attached.
    pub fn children(&self) -> &[FrameId] {
        &self.children
    }
    /// Links between it and its root.
    pub fn depth(&self) -> u32 {
        self.depth
    }
    /// Whether it is one of the simulation's inertial frames (spec §3.1.1.3).
    pub fn is_inertial(&self) -> bool {
        self.inertial
    }
    /// Its state relative to its parent (identity for a root).
    pub fn state(&self) -> &FrameState {
        &self.state
    }
}

/// An arena of reference frames forming one or more trees, with unique names.
///
/// Every mutating method validates first and changes nothing when it returns `Err`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct FrameTree {
    frames: SlotMap<FrameId, Frame>,
    by_name: HashMap<String, FrameId>,
    /// Counts the changes of the tree's shape (frames added, removed or re-parented), so
    /// that what is derived from the shape (the order of kinematic holds) is recomputed
    /// only when it changes. Not serialized: a restored tree starts a new count.
    #[serde(skip)]
    topology_generation: u64,
}

const KIND: &str = "frame";

impl FrameTree {
    /// An empty tree.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// True when there are no frames.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// The count of shape changes (see the field's doc): equal values mean the same shape.
    pub fn topology_generation(&self) -> u64 {
        self.topology_generation
    }

    /// All frames with their handles, in no particular order.
    pub fn iter(&self) -> impl Iterator<Item = (FrameId, &Frame)> {
        self.frames.iter()
    }

    /// Adds a frame at the identity state relative to `parent` (`None`: a new root).
    ///
    /// Rules: the name is unique, non-empty, has no surrounding white space and no control
    /// characters ([`Error::check_name`]); an inertial frame's parent must be inertial (spec
    /// §3.1.1.3: inertial frames connect to the root through inertial frames).
    pub fn add_frame(&mut self, name: &str, parent: Option<FrameId>, inertial: bool) -> Result<FrameId> {
        check_name(name)?;
        if self.by_name.contains_key(name) {
            return Err(Error::DuplicateName {
                kind: KIND,
                name: name.into(),
            });
        }
        let depth = match parent {
            Some(p) => {
                let parent_frame = self.get(p)?;
                if inertial && !parent_frame.inertial {
                    return Err(Error::InertialFrameRule {
                        frame: name.into(),
                        rule: format!("its parent '{}' is not inertial", parent_frame.name),
                    });
                }
                parent_frame.depth + 1
            }
            None => 0,
        };
        let id = self.frames.insert(Frame {
            name: name.into(),
            parent,
            children: Vec::new(),
            depth,
            inertial,
            state: FrameState::identity(),
        });
        if let Some(p) = parent {
            self.frames[p].children.push(id);
        }
        self.by_name.insert(name.into(), id);
        self.topology_generation += 1;
        Ok(id)
    }

    /// Removes a frame that has no children.
    pub fn remove_frame(&mut self, id: FrameId) -> Result<()> {
        let frame = self.get(id)?;
        if let Some(&first) = frame.children.first() {
            return Err(Error::HasChildren {
                kind: KIND,
                name: frame.name.clone(),
                count: frame.children.len(),
                first_child: self.frames[first].name.clone(),
            });
        }
        let parent = frame.parent;
        let name = frame.name.clone();
        if let Some(p) = parent {
            self.frames[p].children.retain(|&c| c != id);
        }
        self.by_name.remove(&name);
        self.frames.remove(id);
        self.topology_generation += 1;
        Ok(())
    }

    /// Moves `id` (with its subtree) under `new_parent` (`None`: make it a root, allowed only
    /// with [`Reparent::KeepRelativeState`] since a new root has no world to stay in).
    ///
    /// Rules: the new parent is neither the frame nor one of its descendants (no cycle); an
    /// inertial frame goes only under an inertial frame; with `PreserveWorldState` the new
    /// parent must be in the same tree.
    pub fn reparent(&mut self, id: FrameId, new_parent: Option<FrameId>, mode: Reparent) -> Result<()> {
        let frame = self.get(id)?;
        let new_state = match new_parent {
            Some(p) => {
                let parent_frame = self.get(p)?;
                if self.is_ancestor_or_self(id, p) {
                    return Err(Error::Cycle {
                        kind: KIND,
                        child: frame.name.clone(),
                        new_parent: parent_frame.name.clone(),
                    });
                }
                if frame.inertial && !parent_frame.inertial {
                    return Err(Error::InertialFrameRule {
                        frame: frame.name.clone(),
                        rule: format!(
                            "cannot move it under the non-inertial frame '{}'",
                            parent_frame.name
                        ),
                    });
                }
                match mode {
                    Reparent::PreserveWorldState => {
                        let state = self.relative_state(id, p)?;
                        if !state.is_finite() {
                            return Err(Error::NonFinite {
                                what: format!(
                                    "state of frame '{}' relative to its new parent '{}' (it overflows)",
                                    frame.name, parent_frame.name
                                ),
                            });
                        }
                        state
                    }
                    Reparent::KeepRelativeState => frame.state,
                }
            }
            None => {
                if mode == Reparent::PreserveWorldState && frame.parent.is_some() {
                    return Err(Error::InvalidValue {
                        what: format!("re-parenting frame '{}' to no parent", frame.name),
                        rule: "a root has no world state to preserve; use KeepRelativeState".into(),
                    });
                }
                frame.state
            }
        };
        if frame.inertial && new_state.ang_vel != Vector3::zeros() {
            return Err(Error::InertialFrameRule {
                frame: frame.name.clone(),
                rule: "it would rotate relative to its new parent".into(),
            });
        }
        // All checks passed: relink.
        let old_parent = frame.parent;
        self.topology_generation += 1;
        if let Some(old) = old_parent {
            self.frames[old].children.retain(|&c| c != id);
        }
        if let Some(p) = new_parent {
            self.frames[p].children.push(id);
        }
        let f = &mut self.frames[id];
        f.parent = new_parent;
        f.state = if new_parent.is_some() {
            new_state
        } else {
            FrameState::identity()
        };
        self.update_depths(id);
        Ok(())
    }

    /// The handle of the frame named `name`.
    pub fn id(&self, name: &str) -> Result<FrameId> {
        self.by_name.get(name).copied().ok_or_else(|| Error::UnknownName {
            kind: KIND,
            name: name.into(),
        })
    }

    /// The frame behind a handle.
    pub fn get(&self, id: FrameId) -> Result<&Frame> {
        self.frames.get(id).ok_or_else(|| Error::StaleHandle {
            kind: KIND,
            handle: format!("{id:?}"),
        })
    }

    /// The frame's name.
    pub fn name(&self, id: FrameId) -> Result<&str> {
        Ok(&self.get(id)?.name)
    }

    /// Replaces the frame's whole state relative to its parent.
    ///
    /// Rules: a root's state is the identity by definition; an inertial frame does not rotate
    /// relative to its (inertial) parent (its angular velocity must be exactly zero).
    pub fn set_state(&mut self, id: FrameId, state: FrameState) -> Result<()> {
        let frame = self.get(id)?;
        if frame.parent.is_none() && state != FrameState::identity() {
            return Err(Error::InvalidValue {
                what: format!("state of root frame '{}'", frame.name),
                rule: "a root frame's state is the identity by definition".into(),
            });
        }
        if frame.inertial && state.ang_vel != Vector3::zeros() {
            return Err(Error::InertialFrameRule {
                frame: frame.name.clone(),
                rule: "an inertial frame does not rotate: its angular velocity must be zero".into(),
            });
        }
        // FrameState's own constructors and setters keep its vectors finite, but its public
        // fields can be written directly: check again here.
        for v in [&state.position, &state.velocity, &state.ang_vel] {
            Error::check_finite(|| format!("state of frame '{}'", frame.name), v.as_slice())?;
        }
        self.frames[id].state = state;
        Ok(())
    }

    /// Sets only the position (m, parent axes) relative to the parent.
    pub fn set_position(&mut self, id: FrameId, position: Vector3) -> Result<()> {
        let mut s = self.get(id)?.state;
        s.set_position(position, || format!("frame '{}'", self.frames[id].name))?;
        self.set_state(id, s)
    }

    /// Sets only the velocity (m/s, parent axes) relative to the parent.
    pub fn set_velocity(&mut self, id: FrameId, velocity: Vector3) -> Result<()> {
        let mut s = self.get(id)?.state;
        s.set_velocity(velocity, || format!("frame '{}'", self.frames[id].name))?;
        self.set_state(id, s)
    }

    /// Sets only the attitude `T_parent_this`.
    pub fn set_attitude(&mut self, id: FrameId, attitude: LeftQuaternion) -> Result<()> {
        let mut s = self.get(id)?.state;
        s.set_attitude(attitude);
        self.set_state(id, s)
    }

    /// Sets only the attitude, from the matrix `T_parent_this` (validated as a rotation).
    pub fn set_attitude_matrix(&mut self, id: FrameId, t_parent_this: &Matrix3) -> Result<()> {
        let mut s = self.get(id)?.state;
        s.set_attitude_matrix(t_parent_this, || format!("frame '{}'", self.frames[id].name))?;
        self.set_state(id, s)
    }

    /// Sets only the angular velocity (rad/s, this frame's axes) relative to the parent.
    pub fn set_ang_vel(&mut self, id: FrameId, ang_vel: Vector3) -> Result<()> {
        let mut s = self.get(id)?.state;
        s.set_ang_vel(ang_vel, || format!("frame '{}'", self.frames[id].name))?;
        self.set_state(id, s)
    }

    /// Mutable access to a frame's state for the engine's own propagation (the values it
    /// writes are computed from validated inputs).
    pub(crate) fn state_mut(&mut self, id: FrameId) -> Option<&mut FrameState> {
        self.frames.get_mut(id).map(|f| &mut f.state)
    }

    /// True when `ancestor` is `id` or lies on the path from `id` to its root.
    pub fn is_ancestor_or_self(&self, ancestor: FrameId, id: FrameId) -> bool {
        let mut cursor = Some(id);
        while let Some(c) = cursor {
            if c == ancestor {
                return true;
            }
            cursor = self.frames.get(c).and_then(|f| f.parent);
        }
        false
    }

    /// The deepest frame that is an ancestor of (or equal to) both `a` and `b`.
    pub fn common_ancestor(&self, a: FrameId, b: FrameId) -> Result<FrameId> {
        let (mut fa, mut fb) = (self.get(a)?, self.get(b)?);
        let (mut ia, mut ib) = (a, b);
        while fa.depth > fb.depth {
            ia = fa.parent.unwrap_or(ia);
            fa = &self.frames[ia];
        }
        while fb.depth > fa.depth {
            ib = fb.parent.unwrap_or(ib);
            fb = &self.frames[ib];
        }
        while ia != ib {
            match (fa.parent, fb.parent) {
                (Some(pa), Some(pb)) => {
                    ia = pa;
                    ib = pb;
                    fa = &self.frames[ia];
                    fb = &self.frames[ib];
                }
                _ => {
                    return Err(Error::NotConnected {
                        a: self.frames[a].name.clone(),
                        b: self.frames[b].name.clone(),
                    })
                }
            }
        }
        Ok(ia)
    }

    /// The state of `subject` relative to `reference`, as JEOD's relative states: position
    /// and velocity of `subject`'s origin relative to `reference`'s origin, in `reference`'s
    /// axes, the velocity being the derivative seen in `reference` (with the ω×r transport
    /// terms); attitude `T_reference_subject`; angular velocity of `subject` relative to
    /// `reference` in `subject`'s axes.
    ///
    /// Computed through the frames' deepest common ancestor, never through a distant root,
    /// which would cost precision (two vehicles 1 AU from the root differ by ~1e-5 m in
    /// round-off alone), in one allocation-free pass up both paths.
    pub fn relative_state(&self, subject: FrameId, reference: FrameId) -> Result<FrameState> {
        let mut s = Climber::new(self.get(subject)?, subject);
        let mut r = Climber::new(self.get(reference)?, reference);
        while s.frame.depth > r.frame.depth {
            s.climb(self);
        }
        while r.frame.depth > s.frame.depth {
            r.climb(self);
        }
        while s.cursor != r.cursor {
            if !(s.climb(self) && r.climb(self)) {
                return Err(Error::NotConnected {
                    a: self.frames[subject].name.clone(),
                    b: self.frames[reference].name.clone(),
                });
            }
        }
        // Now s.chain = subject relative to the common ancestor K, r.chain = reference relative to K.
        let result = match (r.climbed, s.climbed) {
            (false, false) => return Ok(FrameState::identity()),
            (false, true) => s.chain,
            (true, climbed) => {
                let k_in_reference = r.chain.inverse();
                if climbed {
                    k_in_reference.compose(&s.chain)
                } else {
                    k_in_reference
                }
            }
        };
        Ok(result.into_state())
    }

    /// [`Self::relative_state`] by names.
    pub fn relative_state_by_name(&self, subject: &str, reference: &str) -> Result<FrameState> {
        self.relative_state(self.id(subject)?, self.id(reference)?)
    }

    fn update_depths(&mut self, root_of_subtree: FrameId) {
        let mut stack = vec![root_of_subtree];
        while let Some(id) = stack.pop() {
            let depth = match self.frames[id].parent {
                Some(p) => self.frames[p].depth + 1,
                None => 0,
            };
            let f = &mut self.frames[id];
            f.depth = depth;
            stack.extend_from_slice(&f.children);
        }
    }
}

fn check_name(name: &str) -> Result<()> {
    Error::check_name(KIND, name)
}

/// Walks from a frame towards its root, composing the links passed: `chain` is the start
/// frame's state relative to `cursor` (meaningful once `climbed`).
struct Climber<'a> {
    cursor: FrameId,
    frame: &'a Frame,
    chain: Kinematics,
    climbed: bool,
}

impl<'a> Climber<'a> {
    #[inline(always)]
    fn new(frame: &'a Frame, start: FrameId) -> Self {
        Self {
            cursor: start,
            frame,
            chain: Kinematics::of(&frame.state),
            climbed: false,
        }
    }

    /// One link up; false at a root. Every parent link refers to a live frame (a frame with
    /// children cannot be removed), so indexing by it cannot fail.
    #[inline(always)]
    fn climb(&mut self, tree: &'a FrameTree) -> bool {
        let Some(parent) = self.frame.parent else {
            return false;
        };
        if self.climbed {
            let link = &self.frame.state;
            self.chain
                .prepend(&link.position, &link.velocity, link.matrix(), &link.ang_vel);
        }
        self.climbed = true;
        self.cursor = parent;
        self.frame = &tree.frames[parent];
        true
    }
}
