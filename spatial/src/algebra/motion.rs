use super::{Force, Vector3};

/// A spatial motion vector (twist or spatial acceleration): the linear velocity of the point at
/// the frame's origin and the angular velocity, both in the frame's axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Linear part (m/s, or m/s^2 for an acceleration).
    pub linear: Vector3,
    /// Angular part (rad/s, or rad/s^2).
    pub angular: Vector3,
}

impl Motion {
    /// The motion cross product `self x m` (Featherstone's `crm(self) m`).
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion::new(
            self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
            self.angular.cross(&m.angular),
        )
    }

    /// The force cross product `self x* f` (Featherstone's `crf(self) f`).
    pub fn cross_force(&self, f: &Force) -> Force {
        Force::new(
            self.angular.cross(&f.linear),
            self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
        )
    }

    /// The power pairing `self . f` of a motion with a force.
    pub fn dot(&self, f: &Force) -> f64 {
        self.linear.dot(&f.linear) + self.angular.dot(&f.angular)
    }
}

super::spatial_vector_ops!(Motion);
