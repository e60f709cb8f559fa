//! The configuration manifold: neutral and random configurations, integration and difference.
//!
//! A free-flyer moves on SE(3) (`q1 = q0 * exp6(v)`, with `v` in the body frame), a continuous
//! joint on the circle, the others on the line, as in Pinocchio.

use rand::Rng;

use super::input::{check_length, check_q, check_vector};
use crate::algebra::{Motion, SE3, Vector6, exp6, log6};
use crate::model::JointKind;
use crate::{Model, Result};

/// Writes the neutral configuration (zero angles and positions, identity quaternion, `(1, 0)`
/// for continuous joints) into `q`, of length nq.
pub fn neutral(model: &Model, q: &mut [f64]) -> Result<()> {
    check_length("q", model.nq(), q.len())?;
    for joint in model.joints() {
        let qj = &mut q[joint.idx_q..joint.idx_q + joint.nq()];
        qj.fill(0.0);
        match joint.kind {
            JointKind::FreeFlyer => qj[6] = 1.0,
            JointKind::RevoluteUnbounded { .. } => qj[0] = 1.0,
            _ => {}
        }
    }
    Ok(())
}

/// Writes a random configuration into `q`: each bounded coordinate uniform between its limits,
/// an unbounded one (free-flyer translation without limits) uniform in `[-1, 1]`, free-flyer
/// orientations uniform on SO(3) and continuous joints uniform on the circle.
pub fn random_configuration<R: Rng + ?Sized>(
    model: &Model,
    rng: &mut R,
    q: &mut [f64],
) -> Result<()> {
    check_length("q", model.nq(), q.len())?;
    for joint in model.joints() {
        let qj = &mut q[joint.idx_q..joint.idx_q + joint.nq()];
        let (lo, hi) = (joint.limits.lower, joint.limits.upper);
        let uniform = |rng: &mut R| {
            if lo.is_finite() && hi.is_finite() {
                rng.random_range(lo..=hi)
            } else {
                rng.random_range(-1.0..=1.0)
            }
        };
        match joint.kind {
            JointKind::FreeFlyer => {
                for x in &mut qj[..3] {
                    *x = uniform(rng);
                }
                let rotation = random_rotation(rng);
                qj[3..7].copy_from_slice(&[rotation.i, rotation.j, rotation.k, rotation.w]);
            }
            JointKind::RevoluteUnbounded { .. } => {
                let angle = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                qj.copy_from_slice(&[angle.cos(), angle.sin()]);
            }
            _ => qj[0] = uniform(rng),
        }
    }
    Ok(())
}

/// A rotation uniform on SO(3) (Shoemake's method).
fn random_rotation<R: Rng + ?Sized>(rng: &mut R) -> nalgebra::Quaternion<f64> {
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    nalgebra::Quaternion::new(
        b * (tau * u3).cos(),
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
    )
}

/// Writes into `q_out` the configuration reached from `q` after a unit time at velocity `v`.
pub fn integrate(model: &Model, q: &[f64], v: &[f64], q_out: &mut [f64]) -> Result<()> {
    check_q(model, q)?;
    check_vector("v", model.nv(), v)?;
    check_length("q_out", model.nq(), q_out.len())?;
    for joint in model.joints() {
        let (iq, iv) =
            (joint.idx_q..joint.idx_q + joint.nq(), joint.idx_v..joint.idx_v + joint.nv());
        let (q0, vj, out) = (&q[iq.clone()], &v[iv], &mut q_out[iq]);
        match joint.kind {
            JointKind::FreeFlyer => {
                let step = Motion::from_vector(&Vector6::from_column_slice(vj));
                let x = joint.kind.transform(q0) * exp6(&step);
                // Compose quaternions rather than convert the matrix back, and keep the result
                // in the start's hemisphere (as Pinocchio does), so that the quaternion moves
                // continuously along a trajectory.
                let start = SE3::unit_quaternion_xyzw(&q0[3..7]);
                let mut r =
                    (start * nalgebra::UnitQuaternion::from_scaled_axis(step.angular)).into_inner();
                if r.coords.dot(&start.coords) < 0.0 {
                    r = -r;
                }
                out.copy_from_slice(&[
                    x.translation.x,
                    x.translation.y,
                    x.translation.z,
                    r.i,
                    r.j,
                    r.k,
                    r.w,
                ]);
            }
            JointKind::RevoluteUnbounded { .. } => {
                let (c, s) = (vj[0].cos(), vj[0].sin());
                out.copy_from_slice(&[q0[0] * c - q0[1] * s, q0[0] * s + q0[1] * c]);
            }
            _ => out[0] = q0[0] + vj[0],
        }
    }
    Ok(())
}

/// Writes into `v_out` the velocity that takes `q0` to `q1` in a unit time:
/// `integrate(q0, difference(q0, q1)) = q1`.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let mut data = spatial::Data::new(&model);
/// let mut q = vec![0.0; model.nq()];
/// spatial::neutral(&model, &mut q)?;
/// let v: Vec<f64> = (0..model.nv()).map(|k| 0.1 * k as f64).collect();
/// let mut q1 = vec![0.0; model.nq()];
/// spatial::integrate(&model, &q, &v, &mut q1)?;
/// let mut back = vec![0.0; model.nv()];
/// spatial::difference(&model, &q, &q1, &mut back)?;
/// assert!(back.iter().zip(&v).all(|(a, b)| (a - b).abs() < 1e-12));
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn difference(model: &Model, q0: &[f64], q1: &[f64], v_out: &mut [f64]) -> Result<()> {
    check_q(model, q0)?;
    check_q(model, q1)?;
    check_length("v_out", model.nv(), v_out.len())?;
    for joint in model.joints() {
        let iq = joint.idx_q..joint.idx_q + joint.nq();
        let (a, b) = (&q0[iq.clone()], &q1[iq]);
        let out = &mut v_out[joint.idx_v..joint.idx_v + joint.nv()];
        match joint.kind {
            JointKind::FreeFlyer => {
                let relative: SE3 = joint.kind.transform(a).inverse() * joint.kind.transform(b);
                out.copy_from_slice(log6(&relative).to_vector().as_slice());
            }
            JointKind::RevoluteUnbounded { .. } => {
                out[0] = (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
            }
            _ => out[0] = b[0] - a[0],
        }
    }
    Ok(())
}
