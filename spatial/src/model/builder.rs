//! Building a [`Model`] joint by joint.

use super::inertia_check::check_inertia;
use super::{
    Frame, FrameKind, Geometry, InertiaCheck, Joint, JointKind, JointLimits, Model, ModelWarning,
};
use crate::algebra::{Inertia, SE3, Vector3};
use crate::{Error, Result};

/// Builds a [`Model`]: add joints parent first, then the bodies and frames they carry.
///
/// ```
/// use spatial::{Inertia, JointKind, JointLimits, ModelBuilder, SE3, Vector3, Matrix3};
///
/// let mut builder = ModelBuilder::new("pendulum");
/// let hinge = builder
///     .add_joint(None, "hinge", JointKind::Revolute { axis: Vector3::y() }, SE3::identity(), JointLimits::default())
///     .unwrap();
/// let bob = Inertia::new(1.0, Vector3::new(0.0, 0.0, -0.5), Matrix3::identity() * 1e-3);
/// builder.add_body(Some(hinge), "bob", SE3::identity(), bob).unwrap();
/// let model = builder.build().unwrap();
/// assert_eq!((model.nq(), model.nv()), (1, 1));
/// ```
#[derive(Clone, Debug)]
pub struct ModelBuilder {
    name: String,
    joints: Vec<Joint>,
    frames: Vec<Frame>,
    geometries: Vec<Geometry>,
    world_inertia: Inertia,
    gravity: Vector3,
    inertia_check: InertiaCheck,
    warnings: Vec<ModelWarning>,
}

impl ModelBuilder {
    /// An empty model called `name`, with gravity `(0, 0, -9.81)`.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.to_string(),
            joints: Vec::new(),
            frames: Vec::new(),
            geometries: Vec::new(),
            world_inertia: Inertia::zero(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            inertia_check: InertiaCheck::default(),
            warnings: Vec::new(),
        }
    }

    /// Adds a joint under `parent` (`None`: the world) at `placement` in the parent joint's
    /// frame, and a [`FrameKind::Joint`] frame of the same name. Axes are normalised.
    /// Returns the joint's index.
    ///
    /// Joints are added depth first, as a URDF is walked: the parent is the last joint added
    /// or one of its ancestors. Each subtree then occupies one run of v, which the algorithms
    /// rely on.
    pub fn add_joint(
        &mut self,
        parent: Option<usize>,
        name: &str,
        kind: JointKind,
        placement: SE3,
        limits: JointLimits,
    ) -> Result<usize> {
        if self.joints.iter().any(|j| j.name == name) {
            return Err(Error::Model(format!("two joints are named '{name}'")));
        }
        self.check_parent(parent, name)?;
        self.check_depth_first(parent, name)?;
        check_finite_placement(&placement, &format!("joint '{name}'"))?;
        limits.check(name)?;
        let kind = normalized_axis(kind, name)?;
        let (idx_q, idx_v) =
            self.joints.last().map_or((0, 0), |j| (j.idx_q + j.nq(), j.idx_v + j.nv()));
        let index = self.joints.len();
        self.joints.push(Joint {
            name: name.to_string(),
            kind,
            parent,
            placement,
            inertia: Inertia::zero(),
            idx_q,
            idx_v,
            limits,
            damping: 0.0,
            friction: 0.0,
        });
        self.frames.push(Frame {
            name: name.to_string(),
            kind: FrameKind::Joint,
            parent_joint: Some(index),
            placement: SE3::identity(),
        });
        Ok(index)
    }

    /// Sets the viscous damping and Coulomb friction of a joint (kept for simulators).
    pub fn set_joint_dynamics(&mut self, joint: usize, damping: f64, friction: f64) -> Result<()> {
        let j = self
            .joints
            .get_mut(joint)
            .ok_or_else(|| Error::Model(format!("no joint with index {joint}")))?;
        if !(damping >= 0.0 && friction >= 0.0 && damping.is_finite() && friction.is_finite()) {
            return Err(Error::Model(format!(
                "joint '{}': damping {damping} and friction {friction} must be finite and non-negative",
                j.name
            )));
        }
        j.damping = damping;
        j.friction = friction;
        Ok(())
    }

    /// Attaches a body called `name` to the joint `parent` (`None`: the world) at `placement`
    /// in the joint's frame: its inertia (given in the body's own frame) is added to the
    /// joint's, and a [`FrameKind::Body`] frame is added. Returns the frame's index.
    ///
    /// A negative or non-finite mass is refused; a rotational inertia that is not physical is
    /// recorded in [`Model::warnings`] or refused, as [`inertia_check`](Self::inertia_check)
    /// says.
    pub fn add_body(
        &mut self,
        parent: Option<usize>,
        name: &str,
        placement: SE3,
        inertia: Inertia,
    ) -> Result<usize> {
        self.check_parent(parent, name)?;
        check_finite_placement(&placement, &format!("body '{name}'"))?;
        self.warnings.extend(check_inertia(&inertia, name, self.inertia_check)?);
        let in_joint_frame = placement.act_inertia(&inertia);
        match parent {
            Some(j) => self.joints[j].inertia += in_joint_frame,
            None => self.world_inertia += in_joint_frame,
        }
        self.add_frame(name, FrameKind::Body, parent, placement)
    }

    /// Adds a frame at `placement` in the frame of joint `parent` (`None`: the world).
    /// Returns its index.
    pub fn add_frame(
        &mut self,
        name: &str,
        kind: FrameKind,
        parent: Option<usize>,
        placement: SE3,
    ) -> Result<usize> {
        self.check_parent(parent, name)?;
        check_finite_placement(&placement, &format!("frame '{name}'"))?;
        self.frames.push(Frame { name: name.to_string(), kind, parent_joint: parent, placement });
        Ok(self.frames.len() - 1)
    }

    /// Adds a visual or collision shape; `geometry.frame` must be a frame already added.
    pub fn add_geometry(&mut self, geometry: Geometry) -> Result<()> {
        if geometry.frame >= self.frames.len() {
            return Err(Error::Model(format!(
                "geometry of link '{}' names frame {}, which does not exist",
                geometry.link, geometry.frame
            )));
        }
        self.geometries.push(geometry);
        Ok(())
    }

    /// Sets what [`add_body`](Self::add_body) does with an inertia that is not physical: warn
    /// (the default) or refuse.
    pub fn inertia_check(&mut self, check: InertiaCheck) -> &mut Self {
        self.inertia_check = check;
        self
    }

    /// Sets the gravity acceleration.
    pub fn gravity(&mut self, gravity: Vector3) -> &mut Self {
        self.gravity = gravity;
        self
    }

    /// The frame index of the last frame called `name`, if any.
    pub fn frame_index(&self, name: &str) -> Option<usize> {
        self.frames.iter().rposition(|f| f.name == name)
    }

    /// Finishes the model.
    pub fn build(self) -> Result<Model> {
        let mut dof_parent = Vec::new();
        for joint in &self.joints {
            let parent_dof = joint.parent.map(|p| self.joints[p].idx_v + self.joints[p].nv() - 1);
            dof_parent.push(parent_dof);
            dof_parent.extend((joint.idx_v..joint.idx_v + joint.nv() - 1).map(Some));
        }
        let mut subtree_nv: Vec<usize> = self.joints.iter().map(Joint::nv).collect();
        for (i, joint) in self.joints.iter().enumerate().rev() {
            if let Some(p) = joint.parent {
                subtree_nv[p] += subtree_nv[i];
            }
        }
        let last = self.joints.last();
        Ok(Model {
            subtree_nv,
            name: self.name,
            nq: last.map_or(0, |j| j.idx_q + j.nq()),
            nv: last.map_or(0, |j| j.idx_v + j.nv()),
            joints: self.joints,
            frames: self.frames,
            geometries: self.geometries,
            world_inertia: self.world_inertia,
            gravity: self.gravity,
            dof_parent,
            warnings: self.warnings,
        })
    }

    /// The parent of a new joint must lie on the path from the last joint added to the world.
    fn check_depth_first(&self, parent: Option<usize>, child: &str) -> Result<()> {
        let Some(p) = parent else { return Ok(()) };
        let mut on_path = self.joints.len().checked_sub(1);
        while let Some(j) = on_path {
            if j == p {
                return Ok(());
            }
            on_path = self.joints[j].parent;
        }
        Err(Error::Model(format!(
            "joint '{child}' is added under '{}' after that joint's subtree was left: add joints depth first",
            self.joints.get(p).map_or("?", |j| j.name.as_str())
        )))
    }

    fn check_parent(&self, parent: Option<usize>, child: &str) -> Result<()> {
        match parent {
            Some(p) if p >= self.joints.len() => {
                Err(Error::Model(format!("'{child}' names parent joint {p}, which does not exist")))
            }
            _ => Ok(()),
        }
    }
}

fn check_finite_placement(placement: &SE3, what: &str) -> Result<()> {
    if placement.rotation.iter().chain(placement.translation.iter()).all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::Model(format!("{what} has a placement that is not finite")))
    }
}

/// The joint kind with its axis scaled to unit length; an axis of zero or non-finite length
/// is refused.
fn normalized_axis(kind: JointKind, joint: &str) -> Result<JointKind> {
    let unit = |axis: Vector3| {
        // Scaled by its largest component first, so that a huge axis does not overflow.
        let scaled = axis / axis.amax();
        let n = scaled.norm();
        if axis.amax() > 1e-12 && n.is_finite() {
            Ok(scaled / n)
        } else {
            Err(Error::Model(format!(
                "joint '{joint}' has axis {:?}, which has no direction",
                axis.as_slice()
            )))
        }
    };
    Ok(match kind {
        JointKind::Revolute { axis } => JointKind::Revolute { axis: unit(axis)? },
        JointKind::RevoluteUnbounded { axis } => JointKind::RevoluteUnbounded { axis: unit(axis)? },
        JointKind::Prismatic { axis } => JointKind::Prismatic { axis: unit(axis)? },
        JointKind::FreeFlyer => JointKind::FreeFlyer,
    })
}
