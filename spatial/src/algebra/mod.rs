//! Spatial algebra: six-dimensional motion and force vectors, rigid transforms and spatial
//! inertias, in Pinocchio's conventions.
//!
//! Every six-dimensional quantity is stored as a pair of 3-vectors and laid out **linear part
//! first** whenever it is flattened (`to_vector`, `from_vector`, matrices), as Pinocchio does.

mod force;
mod inertia;
mod lie;
mod motion;
mod se3;

pub use force::Force;
pub use inertia::Inertia;
pub(crate) use inertia::InertiaRate;
pub use lie::{exp3, exp6, jexp3, jexp6, jlog3, jlog6, log3, log6};
pub use motion::Motion;
pub use se3::SE3;

/// A 3-vector of `f64`.
pub type Vector3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix of `f64`.
pub type Matrix3 = nalgebra::Matrix3<f64>;
/// A 6-vector of `f64`, linear part first.
pub type Vector6 = nalgebra::Vector6<f64>;
/// A 6x6 matrix of `f64`, acting on linear-first 6-vectors.
pub type Matrix6 = nalgebra::Matrix6<f64>;

/// The skew-symmetric matrix `[v]x` such that `[v]x w = v x w`.
pub fn skew(v: &Vector3) -> Matrix3 {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// The constructors, conversions and linear-space arithmetic that motions and forces share.
macro_rules! spatial_vector_ops {
    ($t:ident) => {
        impl $t {
            /// A value from its linear and angular parts.
            pub const fn new(linear: super::Vector3, angular: super::Vector3) -> Self {
                Self { linear, angular }
            }

            /// The zero value.
            pub fn zero() -> Self {
                Self::default()
            }

            /// A value from a linear-first 6-vector.
            pub fn from_vector(v: &super::Vector6) -> Self {
                Self::new(v.fixed_rows::<3>(0).into(), v.fixed_rows::<3>(3).into())
            }

            /// The linear-first 6-vector of this value.
            pub fn to_vector(&self) -> super::Vector6 {
                let (l, a) = (&self.linear, &self.angular);
                super::Vector6::new(l.x, l.y, l.z, a.x, a.y, a.z)
            }
        }

        impl std::ops::Add for $t {
            type Output = $t;
            fn add(self, o: $t) -> $t {
                $t::new(self.linear + o.linear, self.angular + o.angular)
            }
        }

        impl std::ops::Sub for $t {
            type Output = $t;
            fn sub(self, o: $t) -> $t {
                $t::new(self.linear - o.linear, self.angular - o.angular)
            }
        }

        impl std::ops::Neg for $t {
            type Output = $t;
            fn neg(self) -> $t {
                $t::new(-self.linear, -self.angular)
            }
        }

        impl std::ops::Mul<f64> for $t {
            type Output = $t;
            fn mul(self, s: f64) -> $t {
                $t::new(self.linear * s, self.angular * s)
            }
        }

        impl std::ops::AddAssign for $t {
            fn add_assign(&mut self, o: $t) {
                self.linear += o.linear;
                self.angular += o.angular;
            }
        }

        impl std::ops::SubAssign for $t {
            fn sub_assign(&mut self, o: $t) {
                self.linear -= o.linear;
                self.angular -= o.angular;
            }
        }
    };
}
use spatial_vector_ops;
