//! Forward dynamics for many states in one call: the articulated-body algorithm of
//! [`aba`](crate::aba), each step done for four states at once ([`lanes`]), so that one
//! instruction serves four states. On x86-64 with AVX2 (detected at run time) the lanes are one
//! 256-bit register; elsewhere the same code runs on what the target has.

// Spatial vectors by index, as the book writes them.
#![allow(clippy::needless_range_loop)]

mod lanes;

use nalgebra::Matrix6;

use self::lanes::{
    L, LANES, M6, Se3, V6, cholesky6, cholesky6_solve, const_mat3, const_mul3, cross_force,
    cross_motion, dot6, halves, join, mul6, splat3,
};
use super::input::{check_length, check_q, check_vector};
use crate::algebra::Vector3;
use crate::model::{Joint, JointKind};
use crate::{Error, Model, Result};

/// The workspace of [`aba_batch`] for one [`Model`]: one set of per-joint lanes, and the
/// bodies' inertias as 6 x 6 matrices (refreshed from the model at every call). Create it once
/// with [`BatchData::new`]; a call then allocates nothing.
#[derive(Clone, Debug)]
pub struct BatchData {
    model: String,
    inertia: Vec<Matrix6<f64>>,
    work: Vec<JointLanes>,
}

/// One joint's quantities for [`LANES`] states.
#[derive(Clone, Copy, Debug, Default)]
struct JointLanes {
    /// `liMi`, the joint's placement in its parent's frame.
    x: Se3,
    /// Twist, bias acceleration `v x S qd`, bias force and acceleration (gravity included).
    v: V6,
    c: V6,
    pa: V6,
    a: V6,
    /// Articulated inertia.
    ia: M6,
    /// `U = IA S` and `D^-1` for one degree of freedom; for a free-flyer the factor of `D = IA`.
    u_col: V6,
    d_inv: L,
    factor: M6,
    /// `u = tau - S^T pA`, six for a free-flyer.
    u: V6,
}

impl BatchData {
    /// The workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let joints = model.joints().len();
        Self {
            model: model.name().to_string(),
            inertia: vec![Matrix6::zeros(); joints],
            work: vec![JointLanes::default(); joints],
        }
    }
}

/// The joint accelerations of [`aba`](crate::aba) for many states: row `k` of `ddq` (N x nv,
/// row-major) from row `k` of `q` (N x nq), `v` and `tau` (N x nv). The same numbers as `aba`
/// row by row, to rounding.
///
/// Fails on arrays that do not make whole rows of the same count, naming the first that does
/// not, and naming the row on a state `aba` would refuse: a number that is not finite
/// (`row 7: v[2] is not finite (NaN)`), a quaternion that is not of norm 1, or an articulated
/// inertia that is not positive definite. Every row is checked before any is computed, so bad
/// input leaves `ddq` as it was; on a singular inertia the groups of four rows before the one
/// that failed are written.
///
/// ```
/// let model = spatial::urdf::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/hopper.urdf"), spatial::urdf::Root::FreeFlyer)?;
/// let (nq, nv, rows) = (model.nq(), model.nv(), 5);
/// let mut q = vec![0.0; nq];
/// spatial::neutral(&model, &mut q)?;
/// let q = q.repeat(rows);
/// let v: Vec<f64> = (0..rows * nv).map(|k| 0.1 * k as f64).collect();
/// let tau = vec![1.0; rows * nv];
/// let mut ddq = vec![0.0; rows * nv];
/// let mut batch = spatial::BatchData::new(&model);
/// spatial::aba_batch(&model, &mut batch, &q, &v, &tau, &mut ddq)?;
/// // Row 3 is aba's answer on the fourth state.
/// let mut data = spatial::Data::new(&model);
/// let one = spatial::aba(&model, &mut data, &q[3 * nq..4 * nq], &v[3 * nv..4 * nv], &tau[3 * nv..4 * nv])?;
/// assert!(one.iter().zip(&ddq[3 * nv..4 * nv]).all(|(a, b)| (a - b).abs() < 1e-9));
/// # Ok::<(), spatial::Error>(())
/// ```
pub fn aba_batch(
    model: &Model,
    data: &mut BatchData,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    ddq: &mut [f64],
) -> Result<()> {
    let (nq, nv) = (model.nq(), model.nv());
    let joints = model.joints();
    if data.model != model.name() || data.work.len() != joints.len() {
        return Err(Error::DataMismatch { model: model.name().to_string() });
    }
    let rows = q.len().div_ceil(nq.max(1));
    check_length("q", rows * nq, q.len())?;
    check_length("v", rows * nv, v.len())?;
    check_length("tau", rows * nv, tau.len())?;
    check_length("ddq", rows * nv, ddq.len())?;
    let in_row = |row: usize, error: Error| Error::Row { row, error: Box::new(error) };
    for row in 0..rows {
        check_q(model, &q[row * nq..(row + 1) * nq]).map_err(|e| in_row(row, e))?;
        check_vector("v", nv, &v[row * nv..(row + 1) * nv]).map_err(|e| in_row(row, e))?;
        check_vector("tau", nv, &tau[row * nv..(row + 1) * nv]).map_err(|e| in_row(row, e))?;
    }
    let up = model.gravity_bias().to_vector();
    let mut gravity = [L::ZERO; 6];
    for (k, g) in gravity.iter_mut().enumerate() {
        *g = L::splat(up[k]);
    }
    for (inertia, joint) in data.inertia.iter_mut().zip(joints) {
        *inertia = joint.inertia.to_matrix();
    }
    let mut states = States { q, v, tau, ddq, nq, nv, rows };
    let mut kernel = Kernel { joints, inertia: &data.inertia, work: &mut data.work };
    run(&mut kernel, &mut states, &gravity).map_err(|(row, joint)| {
        in_row(row, Error::SingularInertia { joint: joints[joint].name.clone() })
    })
}

/// The model's joints, their inertias as matrices, and the lanes.
struct Kernel<'a> {
    joints: &'a [Joint],
    inertia: &'a [Matrix6<f64>],
    work: &'a mut [JointLanes],
}

/// The rows of a batch.
struct States<'a> {
    q: &'a [f64],
    v: &'a [f64],
    tau: &'a [f64],
    ddq: &'a mut [f64],
    nq: usize,
    nv: usize,
    rows: usize,
}

impl States<'_> {
    /// The row computed in `lane` of the group starting at `first`: past the last row, the
    /// last row again (computed, not written).
    fn row(&self, first: usize, lane: usize) -> usize {
        (first + lane).min(self.rows - 1)
    }

    /// Entry `k` of row-major `x` (width `w`) in each lane of the group starting at `first`.
    fn gather(&self, x: &[f64], w: usize, first: usize, k: usize) -> L {
        let mut out = [0.0; LANES];
        for (lane, entry) in out.iter_mut().enumerate() {
            *entry = x[self.row(first, lane) * w + k];
        }
        L(out)
    }
}

/// Every group of [`LANES`] rows; on failure the row and the joint whose articulated inertia
/// is singular.
fn run(
    data: &mut Kernel<'_>,
    states: &mut States<'_>,
    gravity: &V6,
) -> std::result::Result<(), (usize, usize)> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, just checked.
        return unsafe { run_avx2(data, states, gravity) };
    }
    run_lanes(data, states, gravity)
}

/// [`run_lanes`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2(
    data: &mut Kernel<'_>,
    states: &mut States<'_>,
    gravity: &V6,
) -> std::result::Result<(), (usize, usize)> {
    run_lanes(data, states, gravity)
}

#[inline(always)]
fn run_lanes(
    data: &mut Kernel<'_>,
    states: &mut States<'_>,
    gravity: &V6,
) -> std::result::Result<(), (usize, usize)> {
    for first in (0..states.rows).step_by(LANES) {
        forward_dynamics(data, states, first, gravity)
            .map_err(|(lane, joint)| (states.row(first, lane), joint))?;
    }
    Ok(())
}

/// The three passes of ABA (RBDA 7.3, as [`aba`](crate::aba) does them) on the group of rows
/// starting at `first`; on failure the lane and the joint.
#[inline(always)]
fn forward_dynamics(
    data: &mut Kernel<'_>,
    s: &mut States<'_>,
    first: usize,
    gravity: &V6,
) -> std::result::Result<(), (usize, usize)> {
    let Kernel { joints, inertia, work } = data;
    for (i, joint) in joints.iter().enumerate() {
        let x = placed(joint, |k| s.gather(s.q, s.nq, first, joint.idx_q + k));
        let joint_twist = motion(&joint.kind, |k| s.gather(s.v, s.nv, first, joint.idx_v + k));
        let mut vi = joint_twist;
        if let Some(p) = joint.parent {
            let parent_v = x.act_inv_motion(&work[p].v);
            for k in 0..6 {
                vi[k] += parent_v[k];
            }
        }
        let w = &mut work[i];
        for r in 0..6 {
            for c in 0..6 {
                w.ia[r][c] = L::splat(inertia[i][(r, c)]);
            }
        }
        w.x = x;
        w.v = vi;
        w.c = cross_motion(&vi, &joint_twist);
        w.pa = cross_force(&vi, &mul6(&w.ia, &vi));
    }
    for (i, joint) in joints.iter().enumerate().rev() {
        let torque = |k: usize| s.gather(s.tau, s.nv, first, joint.idx_v + k);
        let (done, todo) = work.split_at_mut(i);
        let w = &mut todo[0];
        let parent = joint.parent.map(|p| &mut done[p]);
        if joint.kind == JointKind::FreeFlyer {
            // S = 1: D = IA, and the parent gets no inertia and the torques as a force.
            w.factor = cholesky6(&w.ia).map_err(|lane| (lane, i))?;
            let mut tau = [L::ZERO; 6];
            for k in 0..6 {
                tau[k] = torque(k);
                w.u[k] = tau[k] - w.pa[k];
            }
            if let Some(parent) = parent {
                let moved = w.x.act_force(&tau);
                for k in 0..6 {
                    parent.pa[k] += moved[k];
                }
            }
            continue;
        }
        let axis = axis(&joint.kind);
        let u_col = mul_subspace(&joint.kind, &w.ia, axis);
        let d = project(&joint.kind, &u_col, axis);
        if let Some(lane) = d.any_not_positive() {
            return Err((lane, i));
        }
        let d_inv = d.map(|x| 1.0 / x);
        let u = torque(0) - project(&joint.kind, &w.pa, axis);
        (w.u_col, w.d_inv, w.u[0]) = (u_col, d_inv, u);
        let Some(parent) = parent else { continue };
        // IA - U D^-1 U^T in place, then pA + Ia c + U D^-1 u, both handed to the parent.
        let mut u_d_inv = u_col;
        for k in 0..6 {
            u_d_inv[k] = u_col[k] * d_inv;
        }
        for r in 0..6 {
            for c in 0..6 {
                w.ia[r][c] -= u_d_inv[r] * u_col[c];
            }
        }
        let pushed = mul6(&w.ia, &w.c);
        let mut pa = w.pa;
        for k in 0..6 {
            pa[k] += pushed[k] + u_d_inv[k] * u;
        }
        w.x.add_act_inertia_matrix(&w.ia, &mut parent.ia);
        let moved = w.x.act_force(&pa);
        for k in 0..6 {
            parent.pa[k] += moved[k];
        }
    }
    for (i, joint) in joints.iter().enumerate() {
        let parent_a = joint.parent.map_or(*gravity, |p| work[p].a);
        let w = &mut work[i];
        let mut a = w.x.act_inv_motion(&parent_a);
        for k in 0..6 {
            a[k] += w.c[k];
        }
        let row_of = |lane: usize| (first + lane) * s.nv + joint.idx_v;
        let lanes = (0..LANES).filter(|&lane| first + lane < s.rows);
        if joint.kind == JointKind::FreeFlyer {
            // qdd = IA^-1 (u - IA a') = IA^-1 u - a', so the acceleration is IA^-1 u.
            let solved = cholesky6_solve(&w.factor, &w.u);
            for lane in lanes {
                for k in 0..6 {
                    s.ddq[row_of(lane) + k] = solved[k].0[lane] - a[k].0[lane];
                }
            }
            w.a = solved;
        } else {
            let qdd = (w.u[0] - dot6(&w.u_col, &a)) * w.d_inv;
            for lane in lanes {
                s.ddq[row_of(lane)] = qdd.0[lane];
            }
            let step = subspace(&joint.kind, qdd);
            for k in 0..6 {
                a[k] += step[k];
            }
            w.a = a;
        }
    }
    Ok(())
}

/// `liMi` in each lane: the joint's placement times its motion at `q(k)`, the k-th entry of
/// the joint's configuration.
#[inline(always)]
fn placed(joint: &Joint, q: impl Fn(usize) -> L) -> Se3 {
    let p = &joint.placement;
    let rotated = |axis: &Vector3, sin: L, cos: L| {
        // Rodrigues: cos 1 + sin [a]x + (1 - cos) a a^T.
        let one_minus = L::splat(1.0) - cos;
        let entry = |i: usize, j: usize| {
            let skew = match (i, j) {
                (0, 1) => -axis.z,
                (0, 2) => axis.y,
                (1, 0) => axis.z,
                (1, 2) => -axis.x,
                (2, 0) => -axis.y,
                (2, 1) => axis.x,
                _ => 0.0,
            };
            let diagonal = if i == j { cos } else { L::ZERO };
            diagonal + sin * skew + one_minus * (axis[i] * axis[j])
        };
        let mut r = [[L::ZERO; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = entry(i, j);
            }
        }
        Se3 { rotation: const_mat3(&p.rotation, &r), translation: splat3(&p.translation) }
    };
    match &joint.kind {
        JointKind::Revolute { axis } => {
            let (angle, mut sin, mut cos) = (q(0), L::ZERO, L::ZERO);
            for lane in 0..LANES {
                (sin.0[lane], cos.0[lane]) = angle.0[lane].sin_cos();
            }
            rotated(axis, sin, cos)
        }
        JointKind::RevoluteUnbounded { axis } => {
            let (cos, sin) = (q(0), q(1));
            let mut inv = L::ZERO;
            for lane in 0..LANES {
                inv.0[lane] = 1.0 / cos.0[lane].hypot(sin.0[lane]);
            }
            rotated(axis, sin * inv, cos * inv)
        }
        JointKind::Prismatic { axis } => {
            let along = p.rotation * axis;
            let mut x = Se3 { rotation: [[L::ZERO; 3]; 3], translation: splat3(&p.translation) };
            for i in 0..3 {
                x.translation[i] += q(0) * along[i];
                for j in 0..3 {
                    x.rotation[i][j] = L::splat(p.rotation[(i, j)]);
                }
            }
            x
        }
        JointKind::FreeFlyer => {
            let (x, y, z, w) = (q(3), q(4), q(5), q(6));
            // The unit quaternion (x, y, z, w) as a rotation, normalised as aba does.
            let n = (x * x + y * y + z * z + w * w).map(|s| 1.0 / s.sqrt());
            let (x, y, z, w) = (x * n, y * n, z * n, w * n);
            let two = |a: L, b: L| (a * b) * 2.0;
            let one = L::splat(1.0);
            let r = [
                [one - two(y, y) - two(z, z), two(x, y) - two(z, w), two(x, z) + two(y, w)],
                [two(x, y) + two(z, w), one - two(x, x) - two(z, z), two(y, z) - two(x, w)],
                [two(x, z) - two(y, w), two(y, z) + two(x, w), one - two(x, x) - two(y, y)],
            ];
            let t = [q(0), q(1), q(2)];
            let mut x = Se3 {
                rotation: const_mat3(&p.rotation, &r),
                translation: const_mul3(&p.rotation, &t),
            };
            for (k, shift) in x.translation.iter_mut().enumerate() {
                *shift += L::splat(p.translation[k]);
            }
            x
        }
    }
}

/// The joint twist `S v` from `v(k)`, the k-th entry of the joint's velocity.
#[inline(always)]
fn motion(kind: &JointKind, v: impl Fn(usize) -> L) -> V6 {
    match kind {
        JointKind::FreeFlyer => [v(0), v(1), v(2), v(3), v(4), v(5)],
        _ => subspace(kind, v(0)),
    }
}

/// `S x` for a joint of one degree of freedom.
#[inline(always)]
fn subspace(kind: &JointKind, x: L) -> V6 {
    let along = axis(kind);
    let scaled = [x * along.x, x * along.y, x * along.z];
    match kind {
        JointKind::Prismatic { .. } => join(scaled, [L::ZERO; 3]),
        _ => join([L::ZERO; 3], scaled),
    }
}

/// The axis of a joint of one degree of freedom (a free-flyer's first, x).
#[inline(always)]
fn axis(kind: &JointKind) -> Vector3 {
    match kind {
        JointKind::Revolute { axis }
        | JointKind::RevoluteUnbounded { axis }
        | JointKind::Prismatic { axis } => *axis,
        JointKind::FreeFlyer => Vector3::x(),
    }
}

/// `IA S` for a joint of one degree of freedom: IA's angular columns along the axis for a
/// revolute joint, its linear ones for a prismatic joint.
#[inline(always)]
fn mul_subspace(kind: &JointKind, ia: &M6, axis: Vector3) -> V6 {
    let first = if matches!(kind, JointKind::Prismatic { .. }) { 0 } else { 3 };
    let mut out = [L::ZERO; 6];
    for (r, entry) in out.iter_mut().enumerate() {
        *entry = ia[r][first] * axis.x + ia[r][first + 1] * axis.y + ia[r][first + 2] * axis.z;
    }
    out
}

/// `S^T f` for a joint of one degree of freedom.
#[inline(always)]
fn project(kind: &JointKind, f: &V6, axis: Vector3) -> L {
    let (linear, angular) = halves(f);
    let part = if matches!(kind, JointKind::Prismatic { .. }) { linear } else { angular };
    part[0] * axis.x + part[1] * axis.y + part[2] * axis.z
}
