//! Where a child body attaches to its parent: a pose of the child's structural frame in
//! the parent's, or a pair of mated points (spec §3.4.5).

use crate::math::Pose;

/// Where a child attaches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttachGeometry<'a> {
    /// The child's structural frame at this pose in the parent's structural frame.
    Pose(Pose),
    /// The child's point mated to the parent's point (180° about the point z axis).
    Points {
        /// The child's mass point.
        child_point: &'a str,
        /// The parent's mass point.
        parent_point: &'a str,
    },
}

/// An attachment geometry that owns its point names (for events).
#[derive(Debug, Clone, PartialEq)]
pub enum OwnedGeometry {
    /// Child structure in parent structure.
    Pose(Pose),
    /// Mated points.
    Points {
        /// Child point.
        child_point: String,
        /// Parent point.
        parent_point: String,
    },
}

impl OwnedGeometry {
    /// The borrowed form.
    pub fn as_geometry(&self) -> AttachGeometry<'_> {
        match self {
            OwnedGeometry::Pose(p) => AttachGeometry::Pose(*p),
            OwnedGeometry::Points {
                child_point,
                parent_point,
            } => AttachGeometry::Points {
                child_point,
                parent_point,
            },
        }
    }
}
