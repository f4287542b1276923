//! Forces, torques and wrenches on DynBodies, and their collection across a body tree
//! (spec §3.1.1.8–3.1.1.10, §3.3.3 eqs. 3.7–3.12, §3.4.8–3.4.10; DynBody_6.1, _6.2).
//!
//! Every load belongs to one body, has a unique name within that body, an active flag and
//! a category, and is expressed in the owning body's **structural** frame:
//! - a [`Load::Force`] (N) acts through the body's composite centre of mass (JEOD: "the
//!   forces in the collect vectors are assumed to act through the center of mass of the
//!   DynBody object that contains those collect vectors");
//! - a [`Load::Torque`] (N·m) is a free vector;
//! - a [`Load::Wrench`] is a force applied at a point (m, structural frame) plus a torque;
//!   its force induces the torque `(point − CoM) × F`, which the collection adds (the
//!   wrench's own torque must not include it, spec §3.1.1.9). JEOD limits wrenches to
//!   structure-integrated bodies and to effectors; dynbody allows them on every body and in
//!   every category.
//!
//! Categories ([`LoadCategory`]): effector and environmental loads of a child body are
//! transmitted to its parent (with the `r × F` torque of the child's force about the
//! parent's centre of mass, eq. 3.10); non-transmitted loads act on their own body only
//! and are dropped when that body is a child (aerodynamic drag on a docked vehicle, gravity
//! gradient torque).

mod collect;

pub use collect::CollectedLoads;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::handles::BodyId;
use crate::math::Vector3;

/// Handle of one load: its body and its index among the body's loads (loads are never
/// removed, only deactivated, so the index is stable).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct LoadId {
    /// The owning body.
    pub body: BodyId,
    /// Index in the body's load list.
    pub index: usize,
}

/// The three load categories (spec §3.1.1.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadCategory {
    /// Thrusters and other effectors; transmitted to the parent.
    Effector,
    /// Environment (drag, radiation pressure...); transmitted to the parent.
    Environmental,
    /// Not transmitted to the parent.
    NonTransmitted,
}

impl LoadCategory {
    /// All three, in the order of the per-category sums.
    pub const ALL: [LoadCategory; 3] = [
        LoadCategory::Effector,
        LoadCategory::Environmental,
        LoadCategory::NonTransmitted,
    ];

    /// `"effector"`, `"environmental"`, `"non_transmitted"`.
    pub fn name(self) -> &'static str {
        match self {
            LoadCategory::Effector => "effector",
            LoadCategory::Environmental => "environmental",
            LoadCategory::NonTransmitted => "non_transmitted",
        }
    }

    /// Parses the names of [`Self::name`].
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|c| c.name() == name.trim())
            .ok_or_else(|| Error::UnknownName {
                kind: "load category",
                name: name.into(),
            })
    }

    pub(crate) fn index(self) -> usize {
        match self {
            LoadCategory::Effector => 0,
            LoadCategory::Environmental => 1,
            LoadCategory::NonTransmitted => 2,
        }
    }

    /// True for the categories a child transmits to its parent.
    pub fn is_transmitted(self) -> bool {
        !matches!(self, LoadCategory::NonTransmitted)
    }
}

/// The physical content of a load (all vectors in the owning body's structural frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Load {
    /// A force (N) through the body's composite centre of mass.
    Force(Vector3),
    /// A torque (N·m).
    Torque(Vector3),
    /// A force (N) at `point` (m) plus a torque (N·m) that excludes the force's moment.
    Wrench {
        /// Force, N.
        force: Vector3,
        /// Torque, N·m (not including `(point − CoM) × force`).
        torque: Vector3,
        /// Point of application, m.
        point: Vector3,
    },
}

impl Load {
    /// A zero load of the same kind (and, for a wrench, at the same point).
    pub fn zeroed(&self) -> Load {
        match *self {
            Load::Force(_) => Load::Force(Vector3::zeros()),
            Load::Torque(_) => Load::Torque(Vector3::zeros()),
            Load::Wrench { point, .. } => Load::Wrench {
                force: Vector3::zeros(),
                torque: Vector3::zeros(),
                point,
            },
        }
    }

    /// `"force"`, `"torque"` or `"wrench"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Load::Force(_) => "force",
            Load::Torque(_) => "torque",
            Load::Wrench { .. } => "wrench",
        }
    }

    /// An error unless every vector of the load is finite.
    pub fn check_finite(&self, what: impl Fn() -> String) -> Result<()> {
        let vectors: [&Vector3; 3] = match self {
            Load::Force(f) => [f, f, f],
            Load::Torque(t) => [t, t, t],
            Load::Wrench { force, torque, point } => [force, torque, point],
        };
        for v in vectors {
            Error::check_finite(&what, v.as_slice())?;
        }
        Ok(())
    }
}

/// A named load of one body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedLoad {
    /// Unique within the body.
    pub name: String,
    /// Effector, environmental or non-transmitted.
    pub category: LoadCategory,
    /// Inactive loads are kept but not summed.
    pub active: bool,
    /// The load itself.
    pub load: Load,
}

/// The loads of one body.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct BodyLoads {
    pub(crate) loads: Vec<NamedLoad>,
}

impl BodyLoads {
    /// All loads, in the order they were added.
    pub fn iter(&self) -> impl Iterator<Item = &NamedLoad> {
        self.loads.iter()
    }

    /// Index of the load named `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.loads.iter().position(|l| l.name == name)
    }
}
