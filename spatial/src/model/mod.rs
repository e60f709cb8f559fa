//! The model: an immutable description of a kinematic tree (joints, bodies, frames,
//! geometry), built from URDF or in code with [`ModelBuilder`].

mod builder;
mod frame;
mod geometry;
mod inertia_check;
mod joint;

pub use builder::ModelBuilder;
pub use frame::{Frame, FrameKind};
pub use geometry::{Geometry, GeometryRole, Shape};
pub use inertia_check::{InertiaCheck, ModelWarning};
pub use joint::JointKind;

use crate::algebra::{Inertia, Motion, SE3, Vector3};
use crate::{Error, Result};

/// Position, velocity and effort limits of one joint's coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower position limit of each coordinate (rad or m).
    pub lower: f64,
    /// Upper position limit of each coordinate.
    pub upper: f64,
    /// Velocity limit (rad/s or m/s).
    pub velocity: f64,
    /// Effort limit (N m or N).
    pub effort: f64,
}

impl Default for JointLimits {
    /// No limits at all.
    fn default() -> Self {
        Self {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: f64::INFINITY,
            effort: f64::INFINITY,
        }
    }
}

impl JointLimits {
    /// Checks that the limits mean something, naming joint `name`: the position limits an
    /// interval, the effort at least 0 (infinity is none; 0 holds the joint at no effort, as
    /// Pinocchio reads a URDF).
    pub fn check(&self, name: &str) -> Result<()> {
        if self.lower.is_nan() || self.upper.is_nan() || self.lower > self.upper {
            return Err(Error::Model(format!(
                "joint '{name}': position limits [{}, {}] are not an interval",
                self.lower, self.upper
            )));
        }
        if self.effort.is_nan() || self.effort < 0.0 {
            return Err(Error::Model(format!(
                "joint '{name}' has the effort limit {}, which is not at least 0 (0 holds its \
                 torque at 0; leave the limit out for none)",
                self.effort
            )));
        }
        Ok(())
    }
}

/// One joint of the tree with the body it carries.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, unique in the model.
    pub name: String,
    /// Kind (and axis).
    pub kind: JointKind,
    /// Parent joint; `None` when the parent is the world.
    pub parent: Option<usize>,
    /// Placement of the joint frame in the parent joint's frame, at zero configuration.
    pub placement: SE3,
    /// Inertia of the body the joint moves (with the bodies merged into it), in the joint's
    /// child frame.
    pub inertia: Inertia,
    /// Index of the joint's first coordinate in q.
    pub idx_q: usize,
    /// Index of the joint's first coordinate in v.
    pub idx_v: usize,
    /// Limits of the joint.
    pub limits: JointLimits,
    /// Viscous damping coefficient (N m s/rad or N s/m); dynamics ignores it.
    pub damping: f64,
    /// Coulomb friction (N m or N); dynamics ignores it.
    pub friction: f64,
}

impl Joint {
    /// Size of the joint's configuration.
    pub fn nq(&self) -> usize {
        self.kind.nq()
    }

    /// Size of the joint's velocity.
    pub fn nv(&self) -> usize {
        self.kind.nv()
    }
}

/// An immutable kinematic tree with a fixed or floating base.
///
/// Joints are stored in topological order (every parent before its children) and carry the
/// body they move. Frames mark links, joints and merged fixed joints by name.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    name: String,
    joints: Vec<Joint>,
    frames: Vec<Frame>,
    geometries: Vec<Geometry>,
    world_inertia: Inertia,
    gravity: Vector3,
    nq: usize,
    nv: usize,
    /// For each velocity index, the velocity index of the nearest ancestor degree of freedom
    /// (`None` at a root): the sparsity pattern of the mass matrix.
    dof_parent: Vec<Option<usize>>,
    /// For each joint, the number of velocity coordinates of its subtree (itself included):
    /// they follow its own, since joints are added depth first.
    subtree_nv: Vec<usize>,
    /// What was accepted but is physically doubtful.
    warnings: Vec<ModelWarning>,
}

impl Model {
    /// The model's name (the URDF robot name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The bodies that were accepted with an inertia that is not physical (see
    /// [`InertiaCheck`]); empty for a model whose bodies are all physical.
    pub fn warnings(&self) -> &[ModelWarning] {
        &self.warnings
    }

    /// Size of the configuration vector q.
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// Size of the velocity vector v.
    pub fn nv(&self) -> usize {
        self.nv
    }

    /// The joints, parents before children.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The frames.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// The visual and collision geometry of the links.
    pub fn geometries(&self) -> &[Geometry] {
        &self.geometries
    }

    /// Inertia of the bodies fixed to the world (the root link of a fixed-base model); it
    /// takes no part in dynamics.
    pub fn world_inertia(&self) -> &Inertia {
        &self.world_inertia
    }

    /// The gravity acceleration (m/s^2), `(0, 0, -9.81)` by default.
    pub fn gravity(&self) -> Vector3 {
        self.gravity
    }

    /// The same model with another gravity vector.
    pub fn with_gravity(mut self, gravity: Vector3) -> Self {
        self.gravity = gravity;
        self
    }

    /// The same model with joint `name`'s limits replaced by `limits` (checked as
    /// [`JointLimits::check`] does).
    pub fn with_joint_limits(mut self, name: &str, limits: JointLimits) -> Result<Self> {
        limits.check(name)?;
        let index = self.joint_index(name)?;
        self.joints[index].limits = limits;
        Ok(self)
    }

    /// The spatial acceleration a body must have to hover: minus gravity.
    pub(crate) fn gravity_bias(&self) -> Motion {
        Motion::new(-self.gravity, Vector3::zeros())
    }

    /// Sum of the masses of all moving bodies (kg).
    pub fn total_mass(&self) -> f64 {
        self.joints.iter().map(|j| j.inertia.mass()).sum()
    }

    /// The joint whose velocity coordinates hold index `dof` of v, if `dof < nv`.
    pub fn joint_of_dof(&self, dof: usize) -> Option<&Joint> {
        self.joints.iter().find(|j| (j.idx_v..j.idx_v + j.nv()).contains(&dof))
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Result<usize> {
        self.joints
            .iter()
            .position(|j| j.name == name)
            .ok_or_else(|| Error::UnknownJoint(name.to_string()))
    }

    /// Index of the first frame called `name` (frames of a link and of a joint may share a
    /// name; the earlier one wins, as in Pinocchio).
    pub fn frame_index(&self, name: &str) -> Result<usize> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .ok_or_else(|| Error::UnknownFrame(name.to_string()))
    }

    /// Lower position limit of every coordinate of q.
    pub fn lower_position_limit(&self) -> Vec<f64> {
        self.position_limits(|l| l.lower, -1.0)
    }

    /// Upper position limit of every coordinate of q.
    pub fn upper_position_limit(&self) -> Vec<f64> {
        self.position_limits(|l| l.upper, 1.0)
    }

    /// Per-coordinate limits; the unit-norm coordinates of quaternions and `(cos, sin)` pairs
    /// are bounded by `unit_bound`.
    fn position_limits(&self, pick: impl Fn(&JointLimits) -> f64, unit_bound: f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.nq);
        for joint in &self.joints {
            match joint.kind {
                JointKind::FreeFlyer => {
                    out.extend([pick(&joint.limits); 3]);
                    out.extend([unit_bound; 4]);
                }
                JointKind::RevoluteUnbounded { .. } => out.extend([unit_bound; 2]),
                _ => out.push(pick(&joint.limits)),
            }
        }
        out
    }

    /// Velocity limit of every coordinate of v.
    pub fn velocity_limit(&self) -> Vec<f64> {
        self.joints.iter().flat_map(|j| std::iter::repeat_n(j.limits.velocity, j.nv())).collect()
    }

    /// Effort limit of every coordinate of v.
    pub fn effort_limit(&self) -> Vec<f64> {
        self.joints.iter().flat_map(|j| std::iter::repeat_n(j.limits.effort, j.nv())).collect()
    }

    /// For each velocity index, the nearest ancestor velocity index (`None` at a root).
    pub fn dof_parent(&self) -> &[Option<usize>] {
        &self.dof_parent
    }

    /// The velocity coordinates of joint `joint`'s subtree (itself included): a run of v that
    /// starts at the joint's own.
    pub(crate) fn subtree_dofs(&self, joint: usize) -> std::ops::Range<usize> {
        let start = self.joints[joint].idx_v;
        start..start + self.subtree_nv[joint]
    }

    /// Whether the first joint is a free-flyer, i.e. the model has a floating base.
    pub fn has_floating_base(&self) -> bool {
        self.joints.first().is_some_and(|j| j.kind == JointKind::FreeFlyer)
    }
}
