//! DynBody: a rigid vehicle's connection to the outside world (spec §3.1.1.2–3.1.1.7,
//! §3.3.6, §3.4.2–3.4.7, §3.4.16; requirements DynBody_3, _4, _5, _7.2, _8.1).
//!
//! A DynBody owns a mass body (its node of the [`crate::mass::MassTree`]) and a set of
//! *body frames* — reference frames of the [`crate::frame::FrameTree`], all children of the
//! body's integration frame — one per mass point of interest:
//! - `<body>.structure`: the structural origin and axes;
//! - `<body>.core_body`: the body's own CoM and body axes;
//! - `<body>.composite_body`: the CoM of the body and everything attached below it, body axes;
//! - `<body>.<point>`: one per mass point registered as a vehicle point (DynBody_8.1).
//!
//! Each body frame records which of its state items are initialized. States are set
//! staged, on any body frame of a body's tree, which becomes the *source* of those items;
//! [`crate::world::World::propagate_state`] carries them to the root's integrated frame and
//! from there to every frame of the tree, in the order of spec Table 3.1.
//!
//! This module holds the data (a [`DynBody`], its body frames, options, attach geometry and
//! kinematic links); the operations on bodies are method groups of
//! [`crate::world::World`], which owns the frames, the mass tree and the bodies.

mod geometry;
mod kinematic;

pub use crate::frame::{StateItem, StateItems};
pub use geometry::{AttachGeometry, OwnedGeometry};
pub use kinematic::KinematicLink;

use serde::{Deserialize, Serialize};

use crate::handles::{BodyId, FrameId, MassId};
use crate::loads::{BodyLoads, CollectedLoads};

/// Which body frame the integrator integrates (spec §3.4.14–3.4.15).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum IntegratedFrame {
    /// The composite CoM and body axes (JEOD's default DynBody).
    #[default]
    CompositeBody,
    /// The structural frame (JEOD's StructureIntegratedDynBody).
    Structure,
}

/// The dynamics switches of a body (spec §4.1.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct BodyOptions {
    /// Which frame is integrated.
    pub integrated: IntegratedFrame,
    /// Integrate the translational state; `false` holds position and velocity (JEOD
    /// `DynBody::translational_dynamics`: the loads are still collected).
    pub translational_dynamics: bool,
    /// Integrate the rotational state; `false` holds attitude and rate.
    pub rotational_dynamics: bool,
    /// Compute vehicle-point derivatives for this body when it is an attached child.
    pub compute_point_derivatives: bool,
}

impl Default for BodyOptions {
    fn default() -> Self {
        Self {
            integrated: IntegratedFrame::CompositeBody,
            translational_dynamics: true,
            rotational_dynamics: true,
            compute_point_derivatives: false,
        }
    }
}

/// What a body frame stands for (its fixed pose in the body's structural frame follows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BodyFrameKind {
    /// The structural frame: the identity.
    Structure,
    /// Core CoM and body axes.
    CoreBody,
    /// Composite CoM and (core) body axes.
    CompositeBody,
    /// The mass point at this index of the body's mass node.
    Point(usize),
    /// The mass point at index `point` of the pure mass body `mass`, which hangs on the
    /// body's own mass node, directly or through other pure mass bodies (a payload's port
    /// as a vehicle point, DynBody_8.1).
    MassBodyPoint {
        /// The pure mass body.
        mass: crate::handles::MassId,
        /// The index of the point among its mass points.
        point: usize,
    },
}

impl BodyFrameKind {
    /// True for a vehicle point (a mass point of the body or of a pure mass body on it).
    pub fn is_vehicle_point(self) -> bool {
        matches!(
            self,
            BodyFrameKind::Point(_) | BodyFrameKind::MassBodyPoint { .. }
        )
    }
}

/// A body frame: a reference frame plus the mass point it stands for and its initialized
/// items (JEOD `BodyRefFrame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct BodyFrame {
    /// The frame in the frame tree.
    pub frame: FrameId,
    /// What it stands for.
    pub kind: BodyFrameKind,
    /// Which state items are initialized.
    pub items: StateItems,
}

/// A body frame's fixed placement in its tree's integrated frame (cached for propagation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FrameOffset {
    /// The frame.
    pub frame: FrameId,
    /// Its body.
    pub body: BodyId,
    /// Its index in the body's frame list.
    pub index: usize,
    /// Its pose in the integrated frame.
    pub pose: crate::math::Pose,
    /// The same orientation as a quaternion (so propagation multiplies quaternions instead of
    /// extracting one from a matrix).
    pub quaternion: crate::math::LeftQuaternion,
}

/// A dynamic body (see the module doc).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DynBody {
    pub(crate) name: String,
    pub(crate) mass: MassId,
    pub(crate) options: BodyOptions,
    pub(crate) integration_frame: FrameId,
    /// Structure, core body, composite body, then vehicle points in registration order.
    pub(crate) frames: Vec<BodyFrame>,
    pub(crate) parent: Option<BodyId>,
    pub(crate) children: Vec<BodyId>,
    /// For a root: every body of its tree, root first (pre-order); empty for a non-root.
    pub(crate) tree: Vec<BodyId>,
    /// For a root: the frame that is the definitive source of each item (indexed by
    /// [`StateItem::index`]).
    pub(crate) sources: [Option<FrameId>; 4],
    /// For a root: every body frame of the tree except the integrated frame, with its owner,
    /// index and fixed pose in the integrated frame; `None` when a topology or mass change
    /// made it stale (rebuilt on the next propagation).
    #[serde(skip)]
    pub(crate) frame_offsets: Option<Vec<FrameOffset>>,
    /// For a root: its kinematic attachment to a frame, if any (then it is not integrated).
    pub(crate) kinematic: Option<KinematicLink>,
    /// The body's own loads (structural frame).
    pub(crate) loads: BodyLoads,
    /// The last collection of its loads and its children's (structural frame, about the
    /// composite CoM).
    pub(crate) collected: CollectedLoads,
}

/// Index of the structure frame in [`DynBody::frames`].
pub(crate) const STRUCTURE: usize = 0;
/// Index of the core body frame.
pub(crate) const CORE_BODY: usize = 1;
/// Index of the composite body frame.
pub(crate) const COMPOSITE_BODY: usize = 2;

impl DynBody {
    /// The body's unique name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Its mass body.
    pub fn mass(&self) -> MassId {
        self.mass
    }
    /// Its options.
    pub fn options(&self) -> &BodyOptions {
        &self.options
    }
    /// Its integration frame (shared by every body of its tree).
    pub fn integration_frame(&self) -> FrameId {
        self.integration_frame
    }
    /// Its body frames: structure, core body, composite body, then the vehicle points.
    pub fn frames(&self) -> &[BodyFrame] {
        &self.frames
    }
    /// The structural frame.
    pub fn structure(&self) -> FrameId {
        self.frames[STRUCTURE].frame
    }
    /// The core body frame.
    pub fn core_body(&self) -> FrameId {
        self.frames[CORE_BODY].frame
    }
    /// The composite body frame.
    pub fn composite_body(&self) -> FrameId {
        self.frames[COMPOSITE_BODY].frame
    }
    /// The frame this body would integrate as a root.
    pub fn integrated_frame(&self) -> FrameId {
        match self.options.integrated {
            IntegratedFrame::CompositeBody => self.composite_body(),
            IntegratedFrame::Structure => self.structure(),
        }
    }
    /// The parent body, `None` for a root.
    pub fn parent(&self) -> Option<BodyId> {
        self.parent
    }
    /// The attached child bodies.
    pub fn children(&self) -> &[BodyId] {
        &self.children
    }
    /// The last collected loads (per category, structural frame, about the composite CoM).
    pub fn collected(&self) -> &CollectedLoads {
        &self.collected
    }
}
