use std::ops::Mul;

use nalgebra::{Quaternion, UnitQuaternion};

use super::{Force, Inertia, Matrix3, Matrix6, Motion, Vector3, skew};

/// A rigid transform `aMb`: the placement of frame `b` in frame `a`.
///
/// It maps coordinates in `b` to coordinates in `a`: `p_a = rotation * p_b + translation`, as
/// Pinocchio's `SE3`. `act_*` moves a quantity expressed in `b` into `a`; `act_inv_*` goes back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SE3 {
    /// The orientation of `b`'s axes in `a`.
    pub rotation: Matrix3,
    /// The origin of `b` in `a`.
    pub translation: Vector3,
}

impl Default for SE3 {
    fn default() -> Self {
        Self::identity()
    }
}

impl SE3 {
    /// A transform from its rotation and translation.
    pub const fn new(rotation: Matrix3, translation: Vector3) -> Self {
        Self { rotation, translation }
    }

    /// The identity transform.
    pub fn identity() -> Self {
        Self::new(Matrix3::identity(), Vector3::zeros())
    }

    /// A pure translation.
    pub fn from_translation(translation: Vector3) -> Self {
        Self::new(Matrix3::identity(), translation)
    }

    /// A transform from a translation and a unit quaternion.
    pub fn from_quaternion(translation: Vector3, rotation: &UnitQuaternion<f64>) -> Self {
        Self::new(rotation.to_rotation_matrix().into_inner(), translation)
    }

    /// A transform from a translation and URDF roll-pitch-yaw angles (fixed axes X, Y, Z:
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`).
    pub fn from_rpy(translation: Vector3, roll: f64, pitch: f64, yaw: f64) -> Self {
        let r = nalgebra::Rotation3::from_euler_angles(roll, pitch, yaw);
        Self::new(r.into_inner(), translation)
    }

    /// The unit quaternion of the rotation (x, y, z, w order through `coords`).
    pub fn quaternion(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(
            self.rotation,
        ))
    }

    /// The inverse transform `bMa`.
    pub fn inverse(&self) -> SE3 {
        let rt = self.rotation.transpose();
        SE3::new(rt, -(rt * self.translation))
    }

    /// Maps a point of `b` into `a`.
    pub fn act_point(&self, p: &Vector3) -> Vector3 {
        self.rotation * p + self.translation
    }

    /// Maps a point of `a` into `b`.
    pub fn act_inv_point(&self, p: &Vector3) -> Vector3 {
        self.rotation.tr_mul(&(p - self.translation))
    }

    /// Expresses in `a` a motion given in `b`.
    pub fn act_motion(&self, m: &Motion) -> Motion {
        let angular = self.rotation * m.angular;
        Motion::new(self.rotation * m.linear + self.translation.cross(&angular), angular)
    }

    /// Expresses in `b` a motion given in `a`.
    pub fn act_inv_motion(&self, m: &Motion) -> Motion {
        Motion::new(
            self.rotation.tr_mul(&(m.linear - self.translation.cross(&m.angular))),
            self.rotation.tr_mul(&m.angular),
        )
    }

    /// Expresses in `a` a force given in `b`.
    pub fn act_force(&self, f: &Force) -> Force {
        let linear = self.rotation * f.linear;
        Force::new(linear, self.rotation * f.angular + self.translation.cross(&linear))
    }

    /// Expresses in `b` a force given in `a`.
    pub fn act_inv_force(&self, f: &Force) -> Force {
        Force::new(
            self.rotation.tr_mul(&f.linear),
            self.rotation.tr_mul(&(f.angular - self.translation.cross(&f.linear))),
        )
    }

    /// Expresses in `a` a spatial inertia given in `b`.
    pub fn act_inertia(&self, inertia: &Inertia) -> Inertia {
        let (r, p) = (&self.rotation, &self.translation);
        let rh = r * inertia.first_moment();
        let rotated = rotate_symmetric(r, &inertia.rotational_at_origin());
        shifted_inertia(inertia.mass(), rh, rotated, p)
    }

    /// `act_inertia` of a pure translation by `p`: the same numbers without the rotation.
    pub(crate) fn translate_inertia(p: &Vector3, inertia: &Inertia) -> Inertia {
        let (m, h) = (inertia.mass(), inertia.first_moment());
        shifted_inertia(m, h, inertia.rotational_at_origin(), p)
    }

    /// Adds to `target` (in `a`) the spatial inertia `inertia` given in `b`: `act_inertia`
    /// summed in place, without the round trip of the returned value through memory.
    #[inline(never)]
    pub(crate) fn add_act_inertia(&self, inertia: &Inertia, target: &mut Inertia) {
        let (r, p) = (&self.rotation, &self.translation);
        let m = inertia.mass();
        let rh = r * inertia.first_moment();
        // act_inertia's shift is p s^T + s p^T - 2 (s . p) 1 with s = Rh + m p / 2.
        let s = rh + p * (0.5 * m);
        let (d, t) = (2.0 * s.dot(p), rotate_composite(r, &inertia.rotational_at_origin()));
        let entry = |a: usize, b: usize| t[(a, b)] - (p[a] * s[b] + s[a] * p[b]);
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        let rotational =
            Matrix3::new(entry(0, 0) + d, xy, xz, xy, entry(1, 1) + d, yz, xz, yz, entry(2, 2) + d);
        target.add_moments(m, &(rh + p * m), &rotational);
    }

    /// Expresses in `a` a symmetric 6x6 inertia operator (an articulated-body inertia,
    /// linear first) given in `b`: `X* I X^-1`, done blockwise. With the blocks
    /// `[[A, B], [B^T, C]]` rotated into `a`'s axes (`A' = R A R^T`, ...), moving the origin by
    /// `p` gives `[[A', B' - A' P], [., C' - P A' P + P B' - B'^T P]]` with `P = [p]x`.
    pub fn act_inertia_matrix(&self, inertia: &Matrix6) -> Matrix6 {
        let r = &self.rotation;
        let rotate = |m: Matrix3| r * m * r.transpose();
        let a = rotate(inertia.fixed_view::<3, 3>(0, 0).into_owned());
        let b = rotate(inertia.fixed_view::<3, 3>(0, 3).into_owned());
        let c = rotate(inertia.fixed_view::<3, 3>(3, 3).into_owned());
        let px = skew(&self.translation);
        let a_p = a * px;
        let b_out = b - a_p;
        let pb = px * b;
        let c_out = c - px * a_p + pb + pb.transpose();
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&b_out);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&b_out.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&c_out);
        out
    }

    /// The 6x6 matrix acting on linear-first motion vectors: `X v` equals `act_motion(v)`.
    pub fn action_matrix(&self) -> Matrix6 {
        let mut x = Matrix6::zeros();
        let r = &self.rotation;
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&(skew(&self.translation) * r));
        x
    }

    /// The 4x4 homogeneous matrix.
    pub fn to_homogeneous(&self) -> nalgebra::Matrix4<f64> {
        let mut h = nalgebra::Matrix4::identity();
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        h.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        h
    }

    /// The unit quaternion of Pinocchio's `[qx, qy, qz, qw]` coordinates (a free-flyer's
    /// `q[3..7]`), normalised.
    ///
    /// ```
    /// let r = spatial::SE3::unit_quaternion_xyzw(&[0.0, 0.0, 2.0, 0.0]); // a half turn about z
    /// assert!((r * spatial::Vector3::x() + spatial::Vector3::x()).norm() < 1e-15);
    /// ```
    pub fn unit_quaternion_xyzw(c: &[f64]) -> UnitQuaternion<f64> {
        UnitQuaternion::new_normalize(Quaternion::new(c[3], c[0], c[1], c[2]))
    }
}

impl Mul for SE3 {
    type Output = SE3;
    /// Composition: `aMb * bMc = aMc`.
    fn mul(self, o: SE3) -> SE3 {
        SE3::new(self.rotation * o.rotation, self.rotation * o.translation + self.translation)
    }
}

impl Mul<&SE3> for &SE3 {
    type Output = SE3;
    fn mul(self, o: &SE3) -> SE3 {
        *self * *o
    }
}

/// The inertia of mass `m`, first moment `rh` and rotational inertia `rotated` about the origin
/// of frame `b` (in `a`'s axes), about `a`'s origin, `b`'s being at `p`:
/// `I' = I - ([Rh]x [p]x + [p]x [Rh]x + m [p]x^2)`, written with `[a]x [b]x = b a^T - (a . b) 1`
/// to avoid the 3x3 products.
fn shifted_inertia(m: f64, rh: Vector3, rotated: Matrix3, p: &Vector3) -> Inertia {
    let outer = p * rh.transpose();
    let shift = outer + outer.transpose() + p * p.transpose() * m
        - Matrix3::from_diagonal_element(2.0 * rh.dot(p) + m * p.norm_squared());
    Inertia::from_moments(m, rh + p * m, rotated - shift)
}

/// `R S R^T` for a symmetric `S`, computing only its six distinct entries: 45 products instead
/// of the two matrix products' 54, in the inner loop of CRBA.
fn rotate_symmetric(r: &Matrix3, s: &Matrix3) -> Matrix3 {
    let t = r * s;
    let entry =
        |a: usize, b: usize| t[(a, 0)] * r[(b, 0)] + t[(a, 1)] * r[(b, 1)] + t[(a, 2)] * r[(b, 2)];
    let (xx, xy, xz, yy, yz, zz) =
        (entry(0, 0), entry(0, 1), entry(0, 2), entry(1, 1), entry(1, 2), entry(2, 2));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// `R S R^T` for a symmetric `S` and a rotation `R`, as Pinocchio's `Symmetric3::rotate`: with
/// `S = zz 1 + S'`, the rotation leaves `zz 1` alone, and the orthonormality of R gives the
/// rest from rows 1 and 2 of R and the trace: 28 products instead of [`rotate_symmetric`]'s
/// 45, in the inner loop of CRBA. Its differences of entries overflow sooner, which only
/// matters for inertias near the largest float (the checks of a URDF's inertias meet those).
fn rotate_composite(r: &Matrix3, s: &Matrix3) -> Matrix3 {
    let (xx, xy, yy, xz, yz, zz) =
        (s[(0, 0)], s[(0, 1)], s[(1, 1)], s[(0, 2)], s[(1, 2)], s[(2, 2)]);
    // L (3 x 2) of S', and Y = R[1..3, :] L.
    let l = [[xx - zz, xy], [xy, yy - zz], [2.0 * xz, yz + yz]];
    let y = |a: usize, b: usize| r[(a, 0)] * l[0][b] + r[(a, 1)] * l[1][b] + r[(a, 2)] * l[2][b];
    let (y00, y01, y10, y11) = (y(1, 0), y(1, 1), y(2, 0), y(2, 1));
    let r_xy = y00 * r[(0, 0)] + y01 * r[(0, 1)];
    let r_yy = y00 * r[(1, 0)] + y01 * r[(1, 1)];
    let r_xz = y10 * r[(0, 0)] + y11 * r[(0, 1)];
    let r_yz = y10 * r[(1, 0)] + y11 * r[(1, 1)];
    let r_zz = y10 * r[(2, 0)] + y11 * r[(2, 1)];
    let v = |a: usize| -r[(a, 0)] * yz + r[(a, 1)] * xz;
    let r_xx = l[0][0] + l[1][1] - r_yy - r_zz;
    let (out_xy, out_xz, out_yz) = (r_xy + v(2), r_xz - v(1), r_yz + v(0));
    Matrix3::new(r_xx + zz, out_xy, out_xz, out_xy, r_yy + zz, out_yz, out_xz, out_yz, r_zz + zz)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn placement() -> SE3 {
        SE3::from_rpy(Vector3::new(0.3, -0.2, 0.7), 0.4, -1.1, 2.0)
    }

    #[test]
    fn the_blockwise_inertia_action_is_the_congruence_by_the_action_matrix() {
        let inertia = Inertia::new(
            2.5,
            Vector3::new(0.1, -0.3, 0.2),
            Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.4),
        );
        let (x, m) = (placement(), inertia.to_matrix());
        let x_inv = x.inverse().action_matrix();
        let expected = x_inv.transpose() * m * x_inv;
        assert!((x.act_inertia_matrix(&m) - expected).amax() < 1e-13);
        // On a rigid body's inertia it agrees with act_inertia.
        assert!((x.act_inertia(&inertia).to_matrix() - expected).amax() < 1e-13);
    }

    #[test]
    fn the_composite_sum_adds_what_act_inertia_gives() {
        let inertia = Inertia::new(
            2.5,
            Vector3::new(0.1, -0.3, 0.2),
            Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.4),
        );
        let base = Inertia::new(1.5, Vector3::new(-0.2, 0.1, 0.4), Matrix3::identity() * 0.1);
        let x = placement();
        let mut sum = base;
        x.add_act_inertia(&inertia, &mut sum);
        let expected = base + x.act_inertia(&inertia);
        assert!((sum.to_matrix() - expected.to_matrix()).amax() < 1e-13);
        let translated = SE3::translate_inertia(&x.translation, &inertia);
        assert_eq!(translated, SE3::from_translation(x.translation).act_inertia(&inertia));
    }

    #[test]
    fn motions_and_forces_keep_their_power_pairing() {
        let x = placement();
        let m = Motion::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.5, 0.2, 0.9));
        let f = Force::new(Vector3::new(0.3, -1.0, 2.0), Vector3::new(0.7, 0.1, -0.4));
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-13);
        assert!((x.act_inv_motion(&x.act_motion(&m)).to_vector() - m.to_vector()).amax() < 1e-14);
        assert!((x.act_inv_force(&x.act_force(&f)).to_vector() - f.to_vector()).amax() < 1e-14);
        assert!((x.action_matrix() * m.to_vector() - x.act_motion(&m).to_vector()).amax() < 1e-14);
    }
}
