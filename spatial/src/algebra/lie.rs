//! Exponential and logarithm maps of SO(3) and SE(3), used to integrate and difference
//! configurations on their manifold.

use super::{Matrix3, Motion, SE3, Vector3, skew};

/// Below this angle the closed forms are replaced by their Taylor series.
const SMALL_ANGLE: f64 = 1e-2;

/// The rotation `exp([w]x)` of the rotation vector `w` (Rodrigues' formula).
pub fn exp3(w: &Vector3) -> Matrix3 {
    nalgebra::Rotation3::new(*w).into_inner()
}

/// The rotation vector `w` with `exp3(w) = r`, of norm in `[0, pi]`. `r` must be a rotation.
pub fn log3(r: &Matrix3) -> Vector3 {
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(*r);
    nalgebra::UnitQuaternion::from_rotation_matrix(&rotation).scaled_axis()
}

/// The transform reached after a unit time at the constant twist `m` (expressed in the moving
/// frame): Pinocchio's `exp6`.
pub fn exp6(m: &Motion) -> SE3 {
    let rotation = exp3(&m.angular);
    SE3::new(rotation, left_jacobian(&m.angular) * m.linear)
}

/// The twist `m` with `exp6(m) = x`: Pinocchio's `log6`.
pub fn log6(x: &SE3) -> Motion {
    let w = log3(&x.rotation);
    Motion::new(left_jacobian_inverse(&w) * x.translation, w)
}

/// `V(w) = I + (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2`, with `t = |w|`.
fn left_jacobian(w: &Vector3) -> Matrix3 {
    let t2 = w.norm_squared();
    let t = t2.sqrt();
    let (a, b) = if t < SMALL_ANGLE {
        (0.5 - t2 / 24.0 + t2 * t2 / 720.0, 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0)
    } else {
        // 1 - cos t written as 2 sin^2(t/2), which keeps its digits at small t.
        (2.0 * (0.5 * t).sin().powi(2) / t2, (t - t.sin()) / (t2 * t))
    };
    let wx = skew(w);
    Matrix3::identity() + wx * a + wx * wx * b
}

/// `V(w)^-1 = I - [w]x / 2 + (1/t^2) (1 - (t/2) cot(t/2)) [w]x^2`.
fn left_jacobian_inverse(w: &Vector3) -> Matrix3 {
    let t2 = w.norm_squared();
    let t = t2.sqrt();
    let c = if t < SMALL_ANGLE {
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    } else {
        (1.0 - 0.5 * t / (0.5 * t).tan()) / t2
    };
    let wx = skew(w);
    Matrix3::identity() - wx * 0.5 + wx * wx * c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log6_inverts_exp6_across_angles() {
        for &scale in &[0.0, 1e-7, 1e-3, 0.5, 2.0, 3.1] {
            let m = Motion::new(
                Vector3::new(0.3, -1.2, 0.7),
                Vector3::new(0.2, -0.5, 0.8).normalize() * scale,
            );
            let back = log6(&exp6(&m));
            assert!((back.to_vector() - m.to_vector()).amax() < 1e-12, "scale {scale}: {back:?}");
        }
    }

    #[test]
    fn exp6_of_a_pure_rotation_about_the_origin_fixes_the_origin() {
        let x = exp6(&Motion::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 1.0)));
        assert!(x.translation.norm() < 1e-15);
        assert!((x.rotation - exp3(&Vector3::new(0.0, 0.0, 1.0))).amax() < 1e-15);
    }
}
