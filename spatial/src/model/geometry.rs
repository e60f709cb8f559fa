//! The visual and collision shapes of links, kept for rendering and contact; dynamics
//! ignores them.

use crate::algebra::{SE3, Vector3};

/// A geometric primitive or mesh, in the shape's own frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A box with these full side lengths along x, y, z (m).
    Box {
        /// Side lengths (m).
        size: Vector3,
    },
    /// A cylinder along z, centred at the origin.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length along z (m).
        length: f64,
    },
    /// A sphere centred at the origin.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A mesh file, as named in the URDF (not loaded).
    Mesh {
        /// The file name, e.g. `package://robot/meshes/thigh.stl`.
        filename: String,
        /// Scale along x, y, z.
        scale: Vector3,
    },
}

/// Whether a geometry is drawn or collides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeometryRole {
    /// URDF `<visual>`.
    Visual,
    /// URDF `<collision>`.
    Collision,
}

/// A shape attached to a frame of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The link the shape belongs to.
    pub link: String,
    /// Index of the link's frame in the model's frames.
    pub frame: usize,
    /// Placement of the shape in the link's frame.
    pub placement: SE3,
    /// The shape.
    pub shape: Shape,
    /// Visual or collision.
    pub role: GeometryRole,
}
