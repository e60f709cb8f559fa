//! Exponential and logarithm maps of SO(3) and SE(3), used to integrate and difference
//! configurations on their manifold.

use super::{Matrix3, Matrix6, Motion, SE3, Vector3, skew};

/// Below this angle the closed forms are replaced by their Taylor series.
const SMALL_ANGLE: f64 = 1e-2;

/// The same for the closed forms that cancel hardest, `t - sin t` (to `t^3 / 6`) and the SE(3)
/// coupling's `t^2 + 2 cos t - 2` and `2t - 3 sin t + t cos t` (to `t^5 / 60`): their series,
/// to `t^6`, keep 15 digits below it, the closed forms lose at most 1e-15 above it.
const WIDE_SMALL_ANGLE: f64 = 0.1;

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

/// The right Jacobian of [`exp3`], Pinocchio's `Jexp3`: to first order in `dw`,
/// `exp3(w + dw) = exp3(w) * exp3(jexp3(w) * dw)`.
///
/// It is `I - (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2` with `t = |w|`, the left
/// Jacobian at `-w`; [`jlog3`] inverts it.
///
/// ```
/// use spatial::algebra::{exp3, jexp3, jlog3, log3};
/// use spatial::{Matrix3, Vector3};
///
/// let w = Vector3::new(0.3, -1.2, 0.8);
/// let dw = Vector3::new(1e-7, -2e-7, 3e-7);
/// // The body-frame rotation from exp3(w) to exp3(w + dw) is jexp3(w) dw, to first order.
/// let body = log3(&(exp3(&w).transpose() * exp3(&(w + dw))));
/// assert!((body - jexp3(&w) * dw).norm() < 1e-13);
/// assert!((jlog3(&exp3(&w)) * jexp3(&w) - Matrix3::identity()).amax() < 1e-14);
/// ```
pub fn jexp3(w: &Vector3) -> Matrix3 {
    left_jacobian(&-w)
}

/// The right Jacobian of [`log3`], Pinocchio's `Jlog3`: to first order in `dw`,
/// `log3(r * exp3(dw)) = log3(r) + jlog3(r) * dw`. It is the inverse of
/// `jexp3(log3(r))`; `r` must be a rotation.
pub fn jlog3(r: &Matrix3) -> Matrix3 {
    left_jacobian_inverse(&-log3(r))
}

/// The right Jacobian of [`exp6`], Pinocchio's `Jexp6`, linear part first: to first order in
/// `dm`, `exp6(m + dm) = exp6(m) * exp6(jexp6(m) * dm)`.
///
/// It is `[[J, Q], [0, J]]` with `J = jexp3(m.angular)`: the left Jacobian of SE(3) at `-m`.
pub fn jexp6(m: &Motion) -> Matrix6 {
    let (v, w) = (-m.linear, -m.angular);
    block_upper_triangular(&left_jacobian(&w), &left_jacobian_coupling(&v, &w))
}

/// The right Jacobian of [`log6`], Pinocchio's `Jlog6`, linear part first: to first order in
/// `dm`, `log6(x * exp6(dm)) = log6(x) + jlog6(x) * dm`. It is the inverse of
/// `jexp6(log6(x))`.
pub fn jlog6(x: &SE3) -> Matrix6 {
    let m = log6(x);
    let (v, w) = (-m.linear, -m.angular);
    // [[J, Q], [0, J]]^-1 = [[J^-1, -J^-1 Q J^-1], [0, J^-1]].
    let inverse = left_jacobian_inverse(&w);
    let coupling = -(inverse * left_jacobian_coupling(&v, &w) * inverse);
    block_upper_triangular(&inverse, &coupling)
}

/// `[[diagonal, upper], [0, diagonal]]`.
fn block_upper_triangular(diagonal: &Matrix3, upper: &Matrix3) -> Matrix6 {
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(diagonal);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(diagonal);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(upper);
    out
}

/// `V(w) = I + (1 - cos t)/t^2 [w]x + (t - sin t)/t^3 [w]x^2`, with `t = |w|`.
fn left_jacobian(w: &Vector3) -> Matrix3 {
    let (a, b) = left_jacobian_coefficients(w.norm_squared());
    let wx = skew(w);
    Matrix3::identity() + wx * a + wx * wx * b
}

/// `((1 - cos t)/t^2, (t - sin t)/t^3)` from `t^2`.
fn left_jacobian_coefficients(t2: f64) -> (f64, f64) {
    let (t, t4) = (t2.sqrt(), t2 * t2);
    let a = if t < SMALL_ANGLE {
        0.5 - t2 / 24.0 + t4 / 720.0
    } else {
        // 1 - cos t written as 2 sin^2(t/2), which keeps its digits at small t.
        2.0 * (0.5 * t).sin().powi(2) / t2
    };
    let b = if t < WIDE_SMALL_ANGLE {
        1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0 - t4 * t2 / 362880.0
    } else {
        (t - t.sin()) / (t2 * t)
    };
    (a, b)
}

/// The block `Q(v, w)` of SE(3)'s left Jacobian `[[V(w), Q], [0, V(w)]]` at the twist
/// `(v, w)` (Barfoot and Furgale, 2014). With `W = [w]x`, `U = [v]x`, `t = |w|`:
/// `Q = U/2 + b (WU + UW + WUW) + c (WWU + UWW - 3 WUW) + d (WUWW + WWUW)`, where
/// `b = (t - sin t)/t^3`, `c = (t^2 + 2 cos t - 2)/(2 t^4)`, `d = (2t - 3 sin t + t cos t)/(2 t^5)`.
fn left_jacobian_coupling(v: &Vector3, w: &Vector3) -> Matrix3 {
    let t2 = w.norm_squared();
    let t = t2.sqrt();
    let (_, b) = left_jacobian_coefficients(t2);
    let (c, d) = if t < WIDE_SMALL_ANGLE {
        let t4 = t2 * t2;
        (
            1.0 / 24.0 - t2 / 720.0 + t4 / 40320.0 - t4 * t2 / 3628800.0,
            1.0 / 120.0 - t2 / 2520.0 + t4 / 120960.0 - t4 * t2 / 9979200.0,
        )
    } else {
        // t^2 + 2 cos t - 2 = (t - 2 sin(t/2)) (t + 2 sin(t/2)), without the cancellation of
        // cos t against 1.
        let s = 2.0 * (0.5 * t).sin();
        let t4 = t2 * t2;
        ((t - s) * (t + s) / (2.0 * t4), (2.0 * t - 3.0 * t.sin() + t * t.cos()) / (2.0 * t4 * t))
    };
    let (wx, ux) = (skew(w), skew(v));
    let (wu, uw) = (wx * ux, ux * wx);
    let wuw = wu * wx;
    ux * 0.5 + (wu + uw + wuw) * b + (wx * wu + uw * wx - wuw * 3.0) * c + (wuw * wx + wx * wuw) * d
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
    use nalgebra::{SMatrix, SVector};

    /// The angles where the closed forms and their series are exercised: zero, deep inside and
    /// just outside the series' range, and up to near pi.
    const ANGLES: [f64; 6] = [0.0, 1e-7, 1e-3, 0.5, 2.0, 3.1];

    /// Central differences use this step: truncation `STEP^2 |f'''| / 6 ~ 1e-13` and rounding
    /// `eps |f| / STEP ~ 1e-10` for the O(1) maps below, hence `FD_TOLERANCE`.
    const STEP: f64 = 1e-6;
    const FD_TOLERANCE: f64 = 1e-8;

    fn twist(angle: f64) -> Motion {
        Motion::new(Vector3::new(0.3, -1.2, 0.7), Vector3::new(0.2, -0.5, 0.8).normalize() * angle)
    }

    /// The Jacobian of `f` at zero by central differences, a column per coordinate.
    fn central<const N: usize>(
        f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    ) -> SMatrix<f64, N, N> {
        let mut jacobian = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            let mut step = SVector::<f64, N>::zeros();
            step[k] = STEP;
            jacobian.set_column(k, &((f(&step) - f(&-step)) / (2.0 * STEP)));
        }
        jacobian
    }

    #[test]
    fn jexp3_and_jlog3_match_finite_differences() {
        for angle in ANGLES {
            let w = twist(angle).angular;
            let r = exp3(&w);
            let fd = central(|dw| log3(&(r.transpose() * exp3(&(w + dw)))));
            let error = (fd - jexp3(&w)).amax();
            assert!(error < FD_TOLERANCE, "jexp3 at {angle}: error {error}");
            let fd = central(|dw| log3(&(r * exp3(dw))));
            let error = (fd - jlog3(&r)).amax();
            assert!(error < FD_TOLERANCE, "jlog3 at {angle}: error {error}");
        }
    }

    #[test]
    fn jexp6_and_jlog6_match_finite_differences() {
        for angle in ANGLES {
            let m = twist(angle);
            let x = exp6(&m);
            let x_inv = x.inverse();
            let fd = central(|dm| {
                let moved = exp6(&Motion::from_vector(&(m.to_vector() + dm)));
                log6(&(x_inv * moved)).to_vector()
            });
            let error = (fd - jexp6(&m)).amax();
            assert!(error < FD_TOLERANCE, "jexp6 at {angle}: error {error}");
            let fd = central(|dm| log6(&(x * exp6(&Motion::from_vector(dm)))).to_vector());
            let error = (fd - jlog6(&x)).amax();
            assert!(error < FD_TOLERANCE, "jlog6 at {angle}: error {error}");
        }
    }

    #[test]
    fn jlog_inverts_jexp_across_angles() {
        for angle in ANGLES {
            let m = twist(angle);
            let w = m.angular;
            let so3 = (jlog3(&exp3(&w)) * jexp3(&w) - Matrix3::identity()).amax();
            assert!(so3 < 1e-13, "SO(3) at {angle}: {so3}");
            let se3 = (jlog6(&exp6(&m)) * jexp6(&m) - Matrix6::identity()).amax();
            assert!(se3 < 1e-13, "SE(3) at {angle}: {se3}");
            // The path t -> exp6(t m) has body velocity m at every t.
            assert!((jexp6(&m) * m.to_vector() - m.to_vector()).amax() < 1e-14);
        }
    }

    #[test]
    fn series_and_closed_forms_agree_at_the_switches() {
        for switch in [SMALL_ANGLE, WIDE_SMALL_ANGLE] {
            let below = twist(switch * (1.0 - 1e-14));
            let above = twist(switch * (1.0 + 1e-14));
            let jexp = (jexp6(&below) - jexp6(&above)).amax();
            let jlog = (jlog6(&exp6(&below)) - jlog6(&exp6(&above))).amax();
            assert!(jexp < 1e-14 && jlog < 1e-14, "at {switch}: {jexp}, {jlog}");
        }
    }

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
