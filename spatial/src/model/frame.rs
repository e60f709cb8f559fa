//! Named frames attached to joints: links, joints, merged fixed joints.

use crate::algebra::SE3;

/// What a frame marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameKind {
    /// The frame of a link (URDF `<link>`).
    Body,
    /// The frame of a moving joint, at the joint.
    Joint,
    /// The frame of a URDF fixed joint, merged into its parent body.
    FixedJoint,
    /// A frame added by the user.
    Operational,
}

/// A named frame rigidly attached to a joint's body (or to the world).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Name (a link or joint name for frames read from URDF).
    pub name: String,
    /// What the frame marks.
    pub kind: FrameKind,
    /// The joint whose body carries the frame; `None` for the world (the universe).
    pub parent_joint: Option<usize>,
    /// Placement of the frame in the parent joint's frame (or in the world).
    pub placement: SE3,
}
