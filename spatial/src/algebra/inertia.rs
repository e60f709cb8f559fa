use std::ops::{Add, AddAssign};

use super::{Force, Matrix3, Matrix6, Motion, Vector3, skew};

/// A spatial inertia: mass, centre of mass and rotational inertia of a rigid body, in some
/// frame.
///
/// It is stored as Featherstone recommends, by its moments about the frame's origin (mass `m`,
/// first moment `h = m c`, rotational inertia `I_o` about the origin), so that adding two
/// inertias is a sum and a body of zero mass needs no special case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    mass: f64,
    first_moment: Vector3,
    rotational: Matrix3,
}

impl Default for Inertia {
    fn default() -> Self {
        Self::zero()
    }
}

impl Inertia {
    /// The inertia of a body of `mass` whose centre of mass is at `com` and whose rotational
    /// inertia about its centre of mass, in the frame's axes, is `inertia_at_com`.
    pub fn new(mass: f64, com: Vector3, inertia_at_com: Matrix3) -> Self {
        let cx = skew(&com);
        Self { mass, first_moment: com * mass, rotational: inertia_at_com - cx * cx * mass }
    }

    /// An inertia from its moments about the origin: mass, first moment `m c` and rotational
    /// inertia about the origin.
    pub fn from_moments(mass: f64, first_moment: Vector3, rotational_at_origin: Matrix3) -> Self {
        Self { mass, first_moment, rotational: rotational_at_origin }
    }

    /// No mass at all.
    pub fn zero() -> Self {
        Self { mass: 0.0, first_moment: Vector3::zeros(), rotational: Matrix3::zeros() }
    }

    /// The mass (kg).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// The first moment of mass `m c` (kg m).
    pub fn first_moment(&self) -> Vector3 {
        self.first_moment
    }

    /// The centre of mass; the origin for a body of zero mass.
    pub fn com(&self) -> Vector3 {
        if self.mass > 0.0 { self.first_moment / self.mass } else { Vector3::zeros() }
    }

    /// The rotational inertia about the frame's origin (kg m^2).
    pub fn rotational_at_origin(&self) -> Matrix3 {
        self.rotational
    }

    /// The rotational inertia about the centre of mass (kg m^2).
    pub fn rotational_at_com(&self) -> Matrix3 {
        let c = self.com();
        let cx = skew(&c);
        self.rotational + cx * cx * self.mass
    }

    /// Adds the moments of another inertia in the same frame.
    #[inline(always)]
    pub(crate) fn add_moments(&mut self, mass: f64, first_moment: &Vector3, rotational: &Matrix3) {
        self.mass += mass;
        self.first_moment += first_moment;
        self.rotational += rotational;
    }

    /// The momentum `I v` of the body moving with the twist `v`.
    pub fn mul_motion(&self, v: &Motion) -> Force {
        let h = &self.first_moment;
        Force::new(
            v.linear * self.mass - h.cross(&v.angular),
            self.rotational * v.angular + h.cross(&v.linear),
        )
    }

    /// The linear-first 6x6 matrix `[[m 1, -[h]x], [[h]x, I_o]]`.
    pub fn to_matrix(&self) -> Matrix6 {
        let mut m = Matrix6::zeros();
        let hx = skew(&self.first_moment);
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * self.mass));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotational);
        m
    }

    /// The kinetic energy `v . I v / 2` of the body moving with the twist `v`.
    pub fn kinetic_energy(&self, v: &Motion) -> f64 {
        0.5 * v.dot(&self.mul_motion(v))
    }

    // --- Dynamic parameters (the regressors' parameter vector) ---

    /// The ten dynamic parameters `(m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz,
    /// I_zz)`, the rotational inertia taken about the frame's origin: Pinocchio's
    /// `Inertia::toDynamicParameters`. The inertia is linear in them, which the regressors
    /// ([`body_regressor`](crate::body_regressor),
    /// [`joint_torque_regressor`](crate::joint_torque_regressor)) rely on.
    pub fn to_dynamic_parameters(&self) -> nalgebra::SVector<f64, 10> {
        let (h, i) = (&self.first_moment, &self.rotational);
        nalgebra::SVector::from([
            self.mass,
            h.x,
            h.y,
            h.z,
            i[(0, 0)],
            i[(0, 1)],
            i[(1, 1)],
            i[(0, 2)],
            i[(1, 2)],
            i[(2, 2)],
        ])
    }

    /// The inertia of the ten dynamic parameters of
    /// [`to_dynamic_parameters`](Self::to_dynamic_parameters): Pinocchio's
    /// `Inertia::FromDynamicParameters`. Any ten numbers give an inertia; whether it is
    /// physically consistent is not checked.
    pub fn from_dynamic_parameters(p: &nalgebra::SVector<f64, 10>) -> Inertia {
        let rotational = Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]);
        Self::from_moments(p[0], Vector3::new(p[1], p[2], p[3]), rotational)
    }
}

impl Add for Inertia {
    type Output = Inertia;
    fn add(mut self, o: Inertia) -> Inertia {
        self += o;
        self
    }
}

impl AddAssign for Inertia {
    fn add_assign(&mut self, o: Inertia) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        self.rotational += o.rotational;
    }
}

/// The rate of change `v x* I - I v x` of a rigid body's (or a sum of bodies') spatial inertia
/// `I` moving with the twist `v`. As a matrix it is `[[0, -[k]x], [[k]x, Q]]` with
/// `k = m v + w x h` and `Q = [w]x I_o - I_o [w]x - ([v]x [h]x + [h]x [v]x)`, so it is kept as
/// `k` and the symmetric `Q`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct InertiaRate {
    k: Vector3,
    q: Matrix3,
}

impl InertiaRate {
    /// The rate of `inertia` moving with `v`.
    pub(crate) fn of(inertia: &Inertia, v: &Motion) -> Self {
        let (h, w, lin) = (&inertia.first_moment, &v.angular, &v.linear);
        let wi = skew(w) * inertia.rotational;
        let hv = h * lin.transpose();
        let q = wi + wi.transpose() - hv - hv.transpose()
            + Matrix3::from_diagonal_element(2.0 * h.dot(lin));
        Self { k: lin * inertia.mass + w.cross(h), q }
    }

    /// The rate of momentum `dI m` for the motion `m`.
    pub(crate) fn mul_motion(&self, m: &Motion) -> Force {
        Force::new(-self.k.cross(&m.angular), self.k.cross(&m.linear) + self.q * m.angular)
    }
}

impl AddAssign for InertiaRate {
    fn add_assign(&mut self, o: InertiaRate) {
        self.k += o.k;
        self.q += o.q;
    }
}
