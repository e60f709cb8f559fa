//! Joint position limits: beyond a finite limit, a stiff, damped spring pushes the joint back,
//! and nothing acts inside the limits.
//!
//! Beyond the upper limit `u`, the torque is `-k (q - u) - b max(qdot, 0)` (at the lower limit
//! `l`, `-k (q - l) - b min(qdot, 0)`): the damper only resists moving further out, so the
//! torque always points back inside and never holds the joint out. `k` and `b` make a
//! critically damped mode whose undamped period is [`PERIOD_SUBSTEPS`] sub-steps,
//! `w = 2 pi / (10 dt)`, `k = I w^2`, `b = 2 I w`, for the inertia `I` the joint moves now,
//! with the base and the other joints free within a sub-step: `I = 1 / (A_jj rho_j)`, `A` the
//! inverse mass matrix at the current configuration and `rho_j` (1 for a joint alone) its
//! coupling to the other joints beyond a limit at the same time ([`coupled_inertia`]).
//! Semi-implicit Euler then has `k dt^2 / I` = 0.39 and `b dt / I` = 1.26 for every mode of the
//! engaged limits, inside its stable region (`k dt^2 / I + 2 b dt / I` = 2.9 below 4, and
//! `b dt / I` below 2).
//!
//! The inertia is taken at the current configuration, not the initial one, because it moves a
//! lot: the vehicle's hip roll moves 0.66 kg m^2 standing and 0.054 kg m^2 with its leg swung
//! along the roll axis, where gains made for the standing posture diverged (a spinning free fall,
//! `tests/energy.rs`). It costs a mass matrix and its factorisation in the sub-steps where some
//! joint is beyond a limit, and nothing otherwise.

use nalgebra::DMatrix;
use spatial::{Data, JointKind, Model};

use crate::error::{Result, invalid};

/// The undamped period of a joint's limit mode, in sub-steps.
pub(crate) const PERIOD_SUBSTEPS: f64 = 10.0;

/// One joint coordinate with a finite limit.
#[derive(Clone, Debug, PartialEq)]
struct Limited {
    /// Index in v (and in the generalized force).
    dof: usize,
    /// Index in q.
    coordinate: usize,
    lower: f64,
    upper: f64,
}

/// The limits of a model's joints, and the buffers their springs need (allocated once).
#[derive(Clone, Debug)]
pub(crate) struct PositionLimits {
    joints: Vec<Limited>,
    /// `w` of the limit mode (rad/s).
    w: f64,
    /// Indices in `joints` of those beyond a limit now.
    engaged: Vec<usize>,
    /// Column `c` is `M^-1 e_dof` of the `c`-th engaged joint.
    columns: DMatrix<f64>,
    data: Data,
}

impl PositionLimits {
    /// The limits of every one-coordinate joint with a finite limit, stepped at `dt` (none
    /// when `enforced` is false). The initial configuration `q` must be inside them: an error
    /// names `initial.joint_positions[k]` and the joint.
    pub fn new(model: &Model, q: &[f64], dt: f64, enforced: bool) -> Result<Self> {
        let start = if model.has_floating_base() { 7 } else { 0 };
        let mut joints = Vec::new();
        for joint in model.joints().iter().filter(|_| enforced) {
            let l = joint.limits;
            let one =
                matches!(joint.kind, JointKind::Revolute { .. } | JointKind::Prismatic { .. });
            if !one || !(l.lower.is_finite() || l.upper.is_finite()) {
                continue;
            }
            let value = q[joint.idx_q];
            if !(l.lower..=l.upper).contains(&value) {
                return Err(invalid(
                    format!("initial.joint_positions[{}]", joint.idx_q - start),
                    format!(
                        "{value} is outside joint '{}''s limits [{}, {}] (the scenario's posture \
                         or the default one)",
                        joint.name, l.lower, l.upper
                    ),
                ));
            }
            let (dof, coordinate) = (joint.idx_v, joint.idx_q);
            joints.push(Limited { dof, coordinate, lower: l.lower, upper: l.upper });
        }
        Ok(PositionLimits {
            w: std::f64::consts::TAU / (PERIOD_SUBSTEPS * dt),
            engaged: Vec::with_capacity(joints.len()),
            columns: DMatrix::zeros(model.nv(), joints.len()),
            data: Data::new(model),
            joints,
        })
    }

    /// Adds to `tau` the torque of every joint of `model` beyond a limit at `(q, v)`; the
    /// others are left untouched, and nothing is computed when none is beyond.
    pub fn add_torques(
        &mut self,
        model: &Model,
        q: &[f64],
        v: &[f64],
        tau: &mut [f64],
    ) -> Result<()> {
        self.engaged.clear();
        let beyond = |j: &Limited| q[j.coordinate] > j.upper || q[j.coordinate] < j.lower;
        self.engaged.extend((0..self.joints.len()).filter(|&k| beyond(&self.joints[k])));
        if self.engaged.is_empty() {
            return Ok(());
        }
        spatial::crba(model, &mut self.data, q)?;
        spatial::cholesky_decompose(model, &mut self.data)?;
        for (c, &k) in self.engaged.iter().enumerate() {
            let mut column = self.columns.column_mut(c);
            column.fill(0.0);
            column[self.joints[k].dof] = 1.0;
            spatial::cholesky_solve(model, &self.data, column.as_mut_slice())?;
        }
        for (c, &k) in self.engaged.iter().enumerate() {
            let j = &self.joints[k];
            let inertia = coupled_inertia(&self.columns, &self.engaged, &self.joints, c);
            let (stiffness, damping) = (inertia * self.w * self.w, 2.0 * inertia * self.w);
            let (x, rate) = (q[j.coordinate], v[j.dof]);
            tau[j.dof] -= if x > j.upper {
                stiffness * (x - j.upper) + damping * rate.max(0.0)
            } else {
                stiffness * (x - j.lower) + damping * rate.min(0.0)
            };
        }
        Ok(())
    }
}

/// The inertia the `c`-th engaged joint is given: `1 / (A_jj rho_j)`, with `A = M^-1` and
/// `rho_j = sum_k |A_jk| / sqrt(A_jj A_kk)` over the engaged joints `k` (1 alone, at most
/// their number). With it every mode of the engaged limits together is at most as stiff as a
/// joint's alone: `K^1/2 A K^1/2 <= w^2` (a weighted Gershgorin bound, weights `sqrt(rho)`).
fn coupled_inertia(columns: &DMatrix<f64>, engaged: &[usize], joints: &[Limited], c: usize) -> f64 {
    let a = |row: usize, col: usize| columns[(joints[engaged[row]].dof, col)];
    let rho: f64 = (0..engaged.len()).map(|k| a(c, k).abs() / (a(c, c) * a(k, k)).sqrt()).sum();
    1.0 / (a(c, c) * rho)
}
