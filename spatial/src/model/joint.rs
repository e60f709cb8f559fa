//! Joint kinds: their configuration and velocity spaces and their motion.

use crate::algebra::{Matrix3, Motion, SE3, Vector3, skew};

/// What a joint lets its child body do relative to its parent.
///
/// Axes are unit vectors in the joint frame. Configuration and velocity layouts are
/// Pinocchio's: see [`JointKind::nq`] and [`JointKind::nv`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation about `axis` by the angle `q` (nq = nv = 1).
    Revolute {
        /// Unit rotation axis in the joint frame.
        axis: Vector3,
    },
    /// Rotation about `axis` with no limits: URDF's `continuous`. The configuration is
    /// `(cos q, sin q)` (nq = 2, nv = 1), as Pinocchio's unbounded revolute joint.
    RevoluteUnbounded {
        /// Unit rotation axis in the joint frame.
        axis: Vector3,
    },
    /// Translation along `axis` by `q` (nq = nv = 1).
    Prismatic {
        /// Unit translation axis in the joint frame.
        axis: Vector3,
    },
    /// Six degrees of freedom: configuration `[x, y, z, qx, qy, qz, qw]` (position in the
    /// parent, unit quaternion child-to-parent), velocity `[v, w]` in the child frame
    /// (nq = 7, nv = 6).
    FreeFlyer,
}

impl JointKind {
    /// Size of the joint's configuration.
    pub fn nq(&self) -> usize {
        match self {
            JointKind::Revolute { .. } | JointKind::Prismatic { .. } => 1,
            JointKind::RevoluteUnbounded { .. } => 2,
            JointKind::FreeFlyer => 7,
        }
    }

    /// Size of the joint's velocity.
    pub fn nv(&self) -> usize {
        match self {
            JointKind::FreeFlyer => 6,
            _ => 1,
        }
    }

    /// Short name of the kind, as in error messages.
    pub fn name(&self) -> &'static str {
        match self {
            JointKind::Revolute { .. } => "revolute",
            JointKind::RevoluteUnbounded { .. } => "continuous",
            JointKind::Prismatic { .. } => "prismatic",
            JointKind::FreeFlyer => "free-flyer",
        }
    }

    /// The placement of the child frame in the joint frame at configuration `q`
    /// (`q.len() == nq`).
    pub(crate) fn transform(&self, q: &[f64]) -> SE3 {
        match self {
            JointKind::Revolute { axis } => {
                let (sin, cos) = q[0].sin_cos();
                SE3::new(rotation_about(axis, sin, cos), Vector3::zeros())
            }
            JointKind::RevoluteUnbounded { axis } => {
                // The configuration is (cos, sin) itself: no trigonometry needed.
                let norm = q[0].hypot(q[1]);
                SE3::new(rotation_about(axis, q[1] / norm, q[0] / norm), Vector3::zeros())
            }
            JointKind::Prismatic { axis } => SE3::from_translation(axis * q[0]),
            JointKind::FreeFlyer => SE3::from_quaternion(
                Vector3::new(q[0], q[1], q[2]),
                &SE3::unit_quaternion_xyzw(&q[3..7]),
            ),
        }
    }

    /// The columns of the motion subspace `S` in the child frame, one per velocity coordinate:
    /// the twist of the child for a unit rate of that coordinate.
    pub fn subspace(&self) -> impl Iterator<Item = Motion> + '_ {
        (0..self.nv()).map(move |k| self.subspace_column(k))
    }

    /// `placement * transform(q)`: the placement of the child frame in the parent joint's
    /// frame. A rotation about a coordinate axis only mixes two columns of the placement's
    /// rotation, which is most joints of most robots, so that case skips the 3x3 product.
    pub(crate) fn placed(&self, placement: &SE3, q: &[f64]) -> SE3 {
        let (axis, sin, cos) = match self {
            JointKind::Revolute { axis } => {
                let (sin, cos) = q[0].sin_cos();
                (axis, sin, cos)
            }
            JointKind::RevoluteUnbounded { axis } => {
                let norm = q[0].hypot(q[1]);
                (axis, q[1] / norm, q[0] / norm)
            }
            _ => return placement * &self.transform(q),
        };
        let (c0, c1, c2) = (
            placement.rotation.column(0),
            placement.rotation.column(1),
            placement.rotation.column(2),
        );
        // R_k e_i = cos e_i + sin e_j and R_k e_j = -sin e_i + cos e_j, (i, j, k) cyclic. Each
        // case is written out: columns written at a run-time index stall the reads after them.
        let columns = match (0..3).find(|&k| axis[k] == 1.0) {
            Some(0) => [c0.into(), c1 * cos + c2 * sin, c2 * cos - c1 * sin],
            Some(1) => [c0 * cos - c2 * sin, c1.into(), c2 * cos + c0 * sin],
            Some(_) => [c0 * cos + c1 * sin, c1 * cos - c0 * sin, c2.into()],
            None => {
                return SE3::new(
                    placement.rotation * rotation_about(axis, sin, cos),
                    placement.translation,
                );
            }
        };
        let rotation = Matrix3::from_columns(&columns);
        SE3::new(rotation, placement.translation)
    }

    /// Column `k` of the motion subspace `S`, in the child frame: the twist of the child
    /// when `v = e_k`. `S` is constant in the child frame for every kind here, so the bias
    /// acceleration `dS/dt v` is zero.
    pub(crate) fn subspace_column(&self, k: usize) -> Motion {
        match self {
            JointKind::Revolute { axis } | JointKind::RevoluteUnbounded { axis } => {
                Motion::new(Vector3::zeros(), *axis)
            }
            JointKind::Prismatic { axis } => Motion::new(*axis, Vector3::zeros()),
            JointKind::FreeFlyer if k < 3 => Motion::new(unit(k), Vector3::zeros()),
            JointKind::FreeFlyer => Motion::new(Vector3::zeros(), unit(k - 3)),
        }
    }

    /// `I S_k`: the momentum, in the child frame, of the body `inertia` moving along column `k`
    /// of the subspace. The same as `inertia.mul_motion(&self.subspace_column(k))` without the
    /// products by the column's zero half.
    pub(crate) fn inertia_column(
        &self,
        inertia: &crate::algebra::Inertia,
        k: usize,
    ) -> crate::algebra::Force {
        use crate::algebra::Force;
        let (m, h, rotational) =
            (inertia.mass(), inertia.first_moment(), inertia.rotational_at_origin());
        let angular = |axis: &Vector3| Force::new(axis.cross(&h), rotational * axis);
        let linear = |axis: &Vector3| Force::new(axis * m, h.cross(axis));
        match self {
            JointKind::Revolute { axis } | JointKind::RevoluteUnbounded { axis } => angular(axis),
            JointKind::Prismatic { axis } => linear(axis),
            JointKind::FreeFlyer if k < 3 => linear(&unit(k)),
            JointKind::FreeFlyer => angular(&unit(k - 3)),
        }
    }

    /// The joint twist `S v` in the child frame (`v.len() == nv`).
    pub(crate) fn motion(&self, v: &[f64]) -> Motion {
        match self {
            JointKind::FreeFlyer => {
                Motion::new(Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]))
            }
            _ => self.subspace_column(0) * v[0],
        }
    }

    /// The projections `S^T f` of many forces, handed to `out` with each force's index: the
    /// joint's kind is matched once for all of them.
    pub(crate) fn project_forces(
        &self,
        forces: &[crate::algebra::Force],
        mut out: impl FnMut(usize, &[f64]),
    ) {
        match self {
            JointKind::Revolute { axis } | JointKind::RevoluteUnbounded { axis } => {
                forces.iter().enumerate().for_each(|(k, f)| out(k, &[axis.dot(&f.angular)]));
            }
            JointKind::Prismatic { axis } => {
                forces.iter().enumerate().for_each(|(k, f)| out(k, &[axis.dot(&f.linear)]))
            }
            JointKind::FreeFlyer => {
                forces.iter().enumerate().for_each(|(k, f)| out(k, f.to_vector().as_slice()))
            }
        }
    }

    /// The projection `S^T f` of a force onto the joint's velocity space, written to `out`
    /// (`out.len() == nv`).
    pub(crate) fn project_force(&self, f: &crate::algebra::Force, out: &mut [f64]) {
        self.project_forces(std::slice::from_ref(f), |_, values| out.copy_from_slice(values));
    }
}

/// The rotation by the angle of sine `sin` and cosine `cos` about the unit `axis` (Rodrigues):
/// `cos I + sin [a]x + (1 - cos) a a^T`.
fn rotation_about(axis: &Vector3, sin: f64, cos: f64) -> Matrix3 {
    Matrix3::from_diagonal_element(cos) + skew(axis) * sin + axis * axis.transpose() * (1.0 - cos)
}

/// The unit vector along axis `k` (0, 1, 2), each case written out: a component written at a
/// run-time index stalls the reads after it.
fn unit(k: usize) -> Vector3 {
    match k {
        0 => Vector3::x(),
        1 => Vector3::y(),
        _ => Vector3::z(),
    }
}
