use super::{Motion, Vector3};

/// A spatial force vector (wrench or spatial momentum): the force, and the moment about the
/// frame's origin, both in the frame's axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Force {
    /// Linear part: the force (N), or linear momentum.
    pub linear: Vector3,
    /// Angular part: the moment about the origin (N m), or angular momentum.
    pub angular: Vector3,
}

impl Force {
    /// The same force with its moment taken about the point `p` instead of the origin
    /// (axes unchanged).
    pub fn moment_about(&self, p: &Vector3) -> Force {
        Force::new(self.linear, self.angular - p.cross(&self.linear))
    }

    /// The power pairing `m . self` of a motion with this force.
    pub fn dot(&self, m: &Motion) -> f64 {
        m.dot(self)
    }
}

super::spatial_vector_ops!(Force);
