//! Eq. 15: the ground-reaction-force QP, on clarabel.
//!
//! Variables are the forces of the stance feet in a contact frame whose third axis is the
//! terrain normal, so that the friction pyramid `|f_x|, |f_y| <= mu / sqrt(2) f_z` and the
//! bounds `f_min <= f_z <= f_max` are the same constant rows whatever the terrain. Each stance
//! leg's joint torques, `bias - J^T f` (eq. 16 and the leg's own dynamics), must stay within
//! the joints' effort limits ([`LegActuation`]): when the forces of the QP without them ask a
//! joint for more, the QP is solved again with six more rows a foot, written from the legs'
//! Jacobians, so that the forces are ones the actuators can give and the wrench they cannot
//! give is traded off by the cost rather than clipped joint by joint. (A convex problem's
//! optimum that meets the extra rows is the optimum with them, so the first answer stands
//! whenever it meets them, and the cheaper problem is the one solved on most ticks.) The cost is
//! the paper's `(A f - b)^T S (A f - b) + f^T W f`, with `A` the grasp matrix of the stance
//! feet about the centre of mass and `b` the desired wrench; clarabel minimises
//! `1/2 x^T P x + q^T x`, so `P = A^T S A + W` and `q = -A^T S b` (the factor 2 drops out).
//!
//! Two clarabel solvers exist per contact pattern (the 15 non-empty subsets of the four feet),
//! without and with the torque rows, all built by [`GrfQp::new`]. A tick only writes new values
//! into `P`, `q` and the torque rows of `A` and `b` of the pattern's solvers (`update_P`, `update_q`, `update_A`,
//! `update_b`: the sparsity never changes, and presolve and equilibration are off so that
//! clarabel accepts the updates) and solves.
//!
//! clarabel solves for the forces in units of `max_normal_force`, which keeps the problem data
//! near unity whatever the vehicle's weight (equilibration, which would do this, is off):
//! with `f = F x`, the cost becomes `1/2 x^T P x + (q / F)^T x` (the same minimiser) and the
//! bounds `x_z <= 1`, `-x_z <= -f_min / F`.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use serde::{Deserialize, Serialize};
use spatial::Force;

use crate::{Error, Result};

/// The number of feet the QP knows of (a quadruped).
pub const FEET: usize = 4;
/// Variables when all feet stand.
const MAX_VARS: usize = 3 * FEET;
/// Constant constraint rows per stance foot: four pyramid faces and two normal-force bounds.
const FORCE_ROWS: usize = 6;
/// Torque-limit rows per stance foot: each of its three joints' torque, from above and below.
const TORQUE_ROWS: usize = 6;

/// The weights and limits of the force QP, ours (the paper gives none):
/// [`QpSettings::for_weight`] gives them for a robot, as the field docs say.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QpSettings {
    /// Diagonal of `S`, linear rows first (force in N, then moment about the centre of mass in
    /// N m). The paper's vehicle: `[1, 1, 1, 10, 10, 10]`, a moment error of 1 N m costing as
    /// much as a force error of about 3 N, which matches lever arms of about 0.3 m.
    pub wrench_weights: [f64; 6],
    /// Diagonal of `W` per contact-frame axis (tangential, tangential, normal), per foot.
    /// `1e-4` on each: just enough to make the problem strictly convex when the
    /// stance feet cannot produce every wrench (two diagonal feet cannot produce a moment
    /// about the diagonal), small enough that feasible wrenches are reproduced to about
    /// 0.01 %.
    pub force_weights: [f64; 3],
    /// The friction coefficient `mu` the controller assumes: 0.6.
    pub friction: f64,
    /// Minimum normal force of a stance foot (N), so that no stance foot unloads: 0.5 % of the
    /// weight (the paper's vehicle: 10).
    pub min_normal_force: f64,
    /// Maximum normal force of a stance foot (N): 1.5 times the weight, more than twice a
    /// trotting foot's static load with a load of 30 % of the robot's mass. (`controller`'s
    /// rules raise it to carry heavier loads; the legs' torque limits, [`LegActuation`], bound
    /// the forces further.) It is also the unit clarabel's variables are scaled by.
    pub max_normal_force: f64,
    /// clarabel's absolute and relative gap and feasibility tolerances: 1e-6.
    pub tolerance: f64,
    /// clarabel's iteration limit: 50 (the problems here take 4 to 15).
    pub max_iterations: u32,
    /// clarabel's iterative refinement of each KKT solve: off, with the forces scaled
    /// to units of `max_normal_force` these 6- to 12-variable systems are well conditioned,
    /// the answers agree to the tolerance either way, and refinement costs a quarter of the
    /// solve time.
    pub iterative_refinement: bool,
}

impl QpSettings {
    /// The settings for a robot of weight `weight` (N) whose torso model has `moment_weight`
    /// as its mass over its moment of inertia about the pitch axis (1/m^2): stance feet
    /// between 0.5 % and 1.5 times the weight, `S = [1, 1, 1, s, s, s]` with
    /// `s = moment_weight` (a moment error then costs what the force error of the same angular
    /// acceleration does), and the other fields as their documentation gives.
    pub fn for_weight(weight: f64, moment_weight: f64) -> Self {
        Self {
            wrench_weights: [1.0, 1.0, 1.0, moment_weight, moment_weight, moment_weight],
            force_weights: [1e-4; 3],
            friction: 0.6,
            min_normal_force: 0.005 * weight,
            max_normal_force: 1.5 * weight,
            tolerance: 1e-6,
            max_iterations: 50,
            iterative_refinement: false,
        }
    }

    /// Checks that every weight is positive and the limits are consistent.
    pub fn validate(&self) -> Result<()> {
        let positive = |what: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(Error::BadSetting { what, value })
            }
        };
        for &w in &self.wrench_weights {
            positive("wrench_weights", w)?;
        }
        for &w in &self.force_weights {
            positive("force_weights", w)?;
        }
        positive("friction", self.friction)?;
        positive("tolerance", self.tolerance)?;
        positive("max_iterations", f64::from(self.max_iterations))?;
        if !(self.min_normal_force >= 0.0
            && self.min_normal_force < self.max_normal_force
            && self.max_normal_force.is_finite())
        {
            return Err(Error::BadSetting {
                what: "min_normal_force < max_normal_force",
                value: self.min_normal_force,
            });
        }
        Ok(())
    }

    /// The pyramid's slope `mu / sqrt(2)`.
    fn pyramid_slope(&self) -> f64 {
        self.friction / std::f64::consts::SQRT_2
    }
}

/// One tick's force-distribution problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactProblem {
    /// The desired wrench on the robot at the centre of mass, world axes (eq. 14).
    pub wrench: Force,
    /// The centre of mass in the world.
    pub com: Vector3<f64>,
    /// Contact points of the feet in the world (swing feet are ignored).
    pub feet: [Vector3<f64>; FEET],
    /// Which feet are in stance.
    pub stance: [bool; FEET],
    /// The contact frame in world axes: columns are two tangents and the terrain normal.
    pub frame: Matrix3<f64>,
    /// What each leg's joints can give its foot (swing legs are ignored).
    pub legs: [LegActuation; FEET],
}

/// What a stance leg's joints can give its foot: for the ground force `f` on the robot (world
/// axes) its torques are `bias - J^T f` ([`crate::stance_leg_torques`] plus what the leg's own
/// dynamics take), and each must stay within its effort limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegActuation {
    /// The linear part of the foot's LOCAL_WORLD_ALIGNED Jacobian on the leg's three joints.
    pub jacobian: Matrix3<f64>,
    /// The torques the leg needs besides eq. 16's (N m): its own `C(q, v) v + g(q)`, say.
    pub bias: Vector3<f64>,
    /// Each joint's effort limit (N m, positive); an infinite one is no limit.
    pub effort: Vector3<f64>,
}

impl LegActuation {
    /// A leg whose joints have no effort limit.
    pub fn unlimited() -> Self {
        Self {
            jacobian: Matrix3::zeros(),
            bias: Vector3::zeros(),
            effort: Vector3::repeat(f64::INFINITY),
        }
    }
}

/// Why the QP's answer was replaced by the safe distribution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FallbackReason {
    /// The problem held a NaN or an infinity; the solver was not called.
    NonFiniteInput,
    /// clarabel found the constraints infeasible (it should not: the bounds are consistent).
    Infeasible,
    /// clarabel hit its iteration limit.
    IterationLimit,
    /// clarabel stopped on a numerical error or lack of progress.
    NumericalError,
    /// clarabel refused the data update (a bug: the sparsity pattern is fixed).
    UpdateRejected,
}

/// What the last solve returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QpStatus {
    /// Solved to the tolerances.
    Solved,
    /// Solved to clarabel's reduced tolerances; the forces are used.
    AlmostSolved,
    /// No foot in stance: all forces are zero and nothing was solved.
    NoContact,
    /// The safe distribution was used instead (see [`GrfQp::solve`]).
    Fallback(FallbackReason),
}

/// The forces of one solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GrfSolution {
    /// Force of the ground on each foot, world axes; exactly zero for swing feet.
    pub forces: [Vector3<f64>; FEET],
    /// How the forces were obtained.
    pub status: QpStatus,
    /// clarabel's iterations (0 when it was not called).
    pub iterations: u32,
    /// The wrench these forces produce at the centre of mass, world axes.
    pub achieved: Force,
}

impl GrfSolution {
    fn zero() -> Self {
        Self {
            forces: [Vector3::zeros(); FEET],
            status: QpStatus::NoContact,
            iterations: 0,
            achieved: Force::zero(),
        }
    }
}

/// The solver of one contact pattern and the buffers its updates are written from.
struct PatternSolver {
    /// The stance feet, in increasing order; only the first `count` entries are used.
    feet: [usize; FEET],
    count: usize,
    /// Whether it has the torque rows.
    limited: bool,
    solver: DefaultSolver<f64>,
    /// Upper triangle of `P`, column by column (the dense pattern clarabel was built with).
    p_values: Vec<f64>,
    q: Vec<f64>,
    /// The values of `A` and `b`, whose torque rows change every tick.
    a_values: Vec<f64>,
    b: Vec<f64>,
    /// Where, in `a_values`, torque row `r` of local foot `i` has its coefficient of that
    /// foot's force axis `k`: `torque_entries[i][r][k]`.
    torque_entries: [[[usize; 3]; TORQUE_ROWS]; FEET],
}

impl PatternSolver {
    fn new(pattern: usize, limited: bool, settings: &QpSettings) -> Result<Self> {
        let mut feet = [0; FEET];
        let mut count = 0;
        for foot in (0..FEET).filter(|f| pattern & (1 << f) != 0) {
            feet[count] = foot;
            count += 1;
        }
        let n = 3 * count;
        let p = dense_upper_triangle(n);
        let (a, b) = constraints(count, limited, settings);
        let q = vec![0.0; n];
        let cones = [SupportedConeT::NonnegativeConeT(rows_per_foot(limited) * count)];
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, solver_settings(settings)?)
            .map_err(|_| Error::SolverSetup { pattern })?;
        // A first solve creates clarabel's internal bookkeeping (its timers), so that the
        // control loop's first tick costs what every other tick costs.
        solver.solve();
        let torque_entries =
            if limited { torque_entries(&a, count) } else { [[[0; 3]; TORQUE_ROWS]; FEET] };
        Ok(Self {
            feet,
            count,
            limited,
            solver,
            p_values: p.nzval,
            q,
            a_values: a.nzval,
            b,
            torque_entries,
        })
    }

    /// Writes the torque rows of this tick's legs into `a_values` and `b`: for joint `j` of a
    /// foot, `tau_j = bias_j - (M x)_j F` with `M = J^T R_c` and `x` the scaled force, so
    /// `-M_j x <= (e_j - bias_j) / F` and `M_j x <= (e_j + bias_j) / F`. A row is loosened to
    /// admit the foot's minimum push when the leg's own dynamics alone exceed a limit (the
    /// problem stays feasible), and emptied for a joint without a limit or one that no force
    /// within the pyramid and bounds can drive to its limit (a redundant row, whose barrier
    /// would only pull the solution off the optimum).
    fn write_torque_rows(&mut self, problem: &ContactProblem, settings: &QpSettings) {
        let scale = settings.max_normal_force;
        let least = settings.min_normal_force / scale;
        let slope = settings.pyramid_slope();
        for i in 0..self.count {
            let foot = self.feet[i];
            let leg = &problem.legs[foot];
            let m = leg.jacobian.transpose() * problem.frame;
            let base = rows_per_foot(true) * i + FORCE_ROWS;
            for joint in 0..3 {
                let (effort, bias) = (leg.effort[joint], leg.bias[joint]);
                // The most torque a force within the pyramid and `f_z <= F` can take.
                let reach = (m[(joint, 2)].abs()
                    + slope * (m[(joint, 0)].abs() + m[(joint, 1)].abs()))
                    * scale
                    + bias.abs();
                for (side, sign) in [(0, -1.0), (1, 1.0)] {
                    let r = 2 * joint + side;
                    let limited = effort.is_finite() && reach > effort;
                    for k in 0..3 {
                        let value = if limited { sign * m[(joint, k)] } else { 0.0 };
                        self.a_values[self.torque_entries[i][r][k]] = value;
                    }
                    self.b[base + r] = if limited {
                        ((effort + sign * bias) / scale).max(sign * m[(joint, 2)] * least)
                    } else {
                        1.0
                    };
                }
            }
        }
    }

    /// The last solution's contact-frame forces, projected onto the constraints, by foot
    /// (zero for feet not in this pattern).
    fn forces(&self, settings: &QpSettings) -> [Vector3<f64>; FEET] {
        let x = &self.solver.solution.x;
        let mut local = [Vector3::zeros(); FEET];
        for (i, &foot) in self.feet[..self.count].iter().enumerate() {
            let scaled = Vector3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
            local[foot] = project(settings, scaled * settings.max_normal_force);
        }
        local
    }

    /// Global variable index (3 foot + axis) of local variable `i`.
    fn global(&self, i: usize) -> usize {
        3 * self.feet[i / 3] + i % 3
    }
}

/// The force QP of eq. 15 with its 30 prebuilt solvers.
pub struct GrfQp {
    settings: QpSettings,
    /// Without the torque rows, indexed by contact pattern (bit `i` for foot `i`); entry 0 (no
    /// contact) is `None`.
    patterns: Vec<Option<PatternSolver>>,
    /// The same with the torque rows.
    limited: Vec<Option<PatternSolver>>,
    solution: GrfSolution,
}

impl std::fmt::Debug for GrfQp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GrfQp")
            .field("settings", &self.settings)
            .field("solution", &self.solution)
            .finish_non_exhaustive()
    }
}

impl GrfQp {
    /// Validates `settings` and builds (and solves once) two solvers for every non-empty
    /// contact pattern: about 2 ms. Afterwards a solve allocates nothing, with the clarabel of
    /// this workspace (0.11.1 with its timers patched, see `vendor/README.md`); the upstream
    /// 0.11.1 allocates one small block per solve inside its timers.
    pub fn new(settings: QpSettings) -> Result<Self> {
        settings.validate()?;
        let build = |limited: bool| -> Result<Vec<Option<PatternSolver>>> {
            let mut solvers = Vec::with_capacity(1 << FEET);
            solvers.push(None);
            for pattern in 1..1 << FEET {
                solvers.push(Some(PatternSolver::new(pattern, limited, &settings)?));
            }
            Ok(solvers)
        };
        let (patterns, limited) = (build(false)?, build(true)?);
        Ok(Self { settings, patterns, limited, solution: GrfSolution::zero() })
    }

    /// The settings the solvers were built with.
    pub fn settings(&self) -> &QpSettings {
        &self.settings
    }

    /// The last solution.
    pub fn solution(&self) -> &GrfSolution {
        &self.solution
    }

    /// Distributes `problem.wrench` over the stance feet.
    ///
    /// Whatever happens, the returned forces satisfy the friction pyramid and the normal-force
    /// bounds exactly (clarabel's answer, feasible to its tolerance, is projected onto them),
    /// and swing feet get exactly zero. If the problem is not finite or clarabel does not
    /// solve it, the **safe distribution** is returned and the status says why: the desired
    /// force along the terrain normal, clamped to the stance feet's total bounds, shared
    /// equally, with no tangential force (the minimum normal force on each foot if that
    /// desired force is not finite). It holds the robot up without slipping, and nothing
    /// else.
    pub fn solve(&mut self, problem: &ContactProblem) -> &GrfSolution {
        let pattern = (0..FEET).filter(|&f| problem.stance[f]).fold(0, |p, f| p | (1 << f));
        let settings = &self.settings;
        self.solution = match self.patterns[pattern].as_mut() {
            None => GrfSolution::zero(),
            Some(_) if !is_finite(problem) => {
                fallback(settings, problem, &grasp_matrix(problem), FallbackReason::NonFiniteInput)
            }
            Some(free) => {
                let a = grasp_matrix(problem);
                let first = run(free, problem, &a, settings)
                    .map(|(status, iterations)| (free.forces(settings), status, iterations));
                let answer = match first {
                    Ok((forces, ..)) if !within_limits(problem, &forces) => {
                        let limited = self.limited[pattern].as_mut().expect("built with the free");
                        run(limited, problem, &a, settings).map(|(status, iterations)| {
                            (limited.forces(settings), status, iterations)
                        })
                    }
                    first => first,
                };
                match answer {
                    Ok((forces, status, iterations)) => {
                        in_world(problem, &a, &forces, status, iterations)
                    }
                    Err(reason) => fallback(settings, problem, &a, reason),
                }
            }
        };
        &self.solution
    }
}

/// The safe distribution (see [`GrfQp::solve`]).
fn fallback(
    settings: &QpSettings,
    problem: &ContactProblem,
    a: &GraspMatrix,
    reason: FallbackReason,
) -> GrfSolution {
    let count = stance_count(problem) as f64;
    let (low, high) = (settings.min_normal_force, settings.max_normal_force);
    let wanted = problem.wrench.linear.dot(&problem.frame.column(2));
    let each = if wanted.is_finite() { (wanted / count).clamp(low, high) } else { low };
    let mut local = [Vector3::zeros(); FEET];
    for foot in (0..FEET).filter(|&f| problem.stance[f]) {
        local[foot] = Vector3::new(0.0, 0.0, each);
    }
    in_world(problem, a, &local, QpStatus::Fallback(reason), 0)
}

/// Clamps a contact-frame force onto the bounds and the pyramid.
fn project(settings: &QpSettings, f: Vector3<f64>) -> Vector3<f64> {
    let normal = f.z.clamp(settings.min_normal_force, settings.max_normal_force);
    let limit = settings.pyramid_slope() * normal;
    Vector3::new(f.x.clamp(-limit, limit), f.y.clamp(-limit, limit), normal)
}

/// Maps contact-frame forces to the world and computes the wrench they produce (`a` is the
/// problem's grasp matrix).
fn in_world(
    problem: &ContactProblem,
    a: &GraspMatrix,
    local: &[Vector3<f64>; FEET],
    status: QpStatus,
    iterations: u32,
) -> GrfSolution {
    let forces = local.map(|f| problem.frame * f);
    let mut stacked = SVector::<f64, MAX_VARS>::zeros();
    for (foot, f) in local.iter().enumerate() {
        stacked.fixed_rows_mut::<3>(3 * foot).copy_from(f);
    }
    let achieved = Force::from_vector(&(a * stacked));
    GrfSolution { forces, status, iterations, achieved }
}

/// The grasp matrix `A` of eq. 15 (6 x 12, linear rows first): column block `i` maps the
/// contact-frame force of foot `i` to the wrench it produces at the centre of mass in world
/// axes, `[R_c; [p_i - c]x R_c]`; the blocks of swing feet are zero. It is eq. 14's
/// `X_G^T J_1^T` for point feet.
pub fn grasp_matrix(problem: &ContactProblem) -> GraspMatrix {
    let mut a = GraspMatrix::zeros();
    for foot in (0..FEET).filter(|&f| problem.stance[f]) {
        let lever = spatial::algebra::skew(&(problem.feet[foot] - problem.com));
        a.fixed_view_mut::<3, 3>(0, 3 * foot).copy_from(&problem.frame);
        a.fixed_view_mut::<3, 3>(3, 3 * foot).copy_from(&(lever * problem.frame));
    }
    a
}

/// The grasp matrix of eq. 15 ([`grasp_matrix`]).
pub type GraspMatrix = SMatrix<f64, 6, MAX_VARS>;

/// The wrench-tracking term of eq. 15, `(A f - b)^T S (A f - b)`, expanded: `A^T S A` and
/// `A^T S b`, for the grasp matrix `a`, the desired wrench `b` and the diagonal `weights` of
/// `S`. The QP and VMC's weighted least squares both start from it.
pub fn wrench_tracking(
    a: &GraspMatrix,
    wrench: &Force,
    weights: &[f64; 6],
) -> (SMatrix<f64, MAX_VARS, MAX_VARS>, SVector<f64, MAX_VARS>) {
    let s = Vector6::from(*weights);
    let sa = GraspMatrix::from_fn(|r, c| s[r] * a[(r, c)]);
    (a.transpose() * sa, sa.transpose() * wrench.to_vector())
}

/// Writes this tick's `P` and `q` into the pattern's solver and solves.
fn run(
    p: &mut PatternSolver,
    problem: &ContactProblem,
    a: &GraspMatrix,
    settings: &QpSettings,
) -> std::result::Result<(QpStatus, u32), FallbackReason> {
    let (hessian, rhs) = wrench_tracking(a, &problem.wrench, &settings.wrench_weights);
    let gradient = -rhs;
    let n = 3 * p.count;
    let mut k = 0;
    for j in 0..n {
        let gj = p.global(j);
        for i in 0..=j {
            let regularisation = if i == j { settings.force_weights[j % 3] } else { 0.0 };
            p.p_values[k] = hessian[(p.global(i), gj)] + regularisation;
            k += 1;
        }
        p.q[j] = gradient[gj] / settings.max_normal_force;
    }
    p.solver.update_P(&p.p_values).map_err(|_| FallbackReason::UpdateRejected)?;
    p.solver.update_q(&p.q).map_err(|_| FallbackReason::UpdateRejected)?;
    if p.limited {
        p.write_torque_rows(problem, settings);
        p.solver.update_A(&p.a_values).map_err(|_| FallbackReason::UpdateRejected)?;
        p.solver.update_b(&p.b).map_err(|_| FallbackReason::UpdateRejected)?;
    }
    p.solver.solve();
    let iterations = p.solver.solution.iterations;
    match p.solver.solution.status {
        SolverStatus::Solved => Ok((QpStatus::Solved, iterations)),
        SolverStatus::AlmostSolved => Ok((QpStatus::AlmostSolved, iterations)),
        SolverStatus::PrimalInfeasible
        | SolverStatus::DualInfeasible
        | SolverStatus::AlmostPrimalInfeasible
        | SolverStatus::AlmostDualInfeasible => Err(FallbackReason::Infeasible),
        SolverStatus::MaxIterations | SolverStatus::MaxTime => Err(FallbackReason::IterationLimit),
        _ => Err(FallbackReason::NumericalError),
    }
}

/// Whether the contact-frame `forces` leave every stance leg's joint torques within their
/// effort limits ([`LegActuation`]).
fn within_limits(problem: &ContactProblem, forces: &[Vector3<f64>; FEET]) -> bool {
    (0..FEET).filter(|&f| problem.stance[f]).all(|foot| {
        let leg = &problem.legs[foot];
        let torques = leg.bias - leg.jacobian.transpose() * (problem.frame * forces[foot]);
        torques.iter().zip(leg.effort.iter()).all(|(tau, effort)| tau.abs() <= *effort)
    })
}

/// Constraint rows per stance foot, with the torque rows or without.
fn rows_per_foot(limited: bool) -> usize {
    if limited { FORCE_ROWS + TORQUE_ROWS } else { FORCE_ROWS }
}

fn stance_count(problem: &ContactProblem) -> usize {
    problem.stance.iter().filter(|&&s| s).count()
}

fn is_finite(problem: &ContactProblem) -> bool {
    // A leg's effort limit may be infinite (no limit), never NaN.
    let feet = (0..FEET).filter(|&f| problem.stance[f]).all(|f| {
        let leg = &problem.legs[f];
        problem.feet[f]
            .iter()
            .chain(leg.jacobian.iter())
            .chain(leg.bias.iter())
            .all(|x| x.is_finite())
            && !leg.effort.iter().any(|x| x.is_nan())
    });
    feet && problem
        .wrench
        .to_vector()
        .iter()
        .chain(problem.com.iter())
        .chain(problem.frame.iter())
        .all(|x| x.is_finite())
}

/// An `n x n` upper-triangular CSC matrix with every entry stored (identity values), so that
/// any later `P` fits its sparsity pattern.
fn dense_upper_triangle(n: usize) -> CscMatrix<f64> {
    let mut colptr = Vec::with_capacity(n + 1);
    let mut rowval = Vec::with_capacity(n * (n + 1) / 2);
    let mut nzval = Vec::with_capacity(n * (n + 1) / 2);
    colptr.push(0);
    for j in 0..n {
        for i in 0..=j {
            rowval.push(i);
            nzval.push(if i == j { 1.0 } else { 0.0 });
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(n, n, colptr, rowval, nzval)
}

/// The rows `A x <= b` of `count` stance feet: per foot the constant
/// `f_x - k f_z <= 0`, `-f_x - k f_z <= 0`, the same for `f_y`, `f_z <= f_max`,
/// `-f_z <= -f_min`, with `k = mu / sqrt(2)`; then, if `limited`, the six torque rows, each
/// with all three of the foot's forces stored (placeholder values, rewritten each tick by
/// `PatternSolver::write_torque_rows`).
fn constraints(count: usize, limited: bool, settings: &QpSettings) -> (CscMatrix<f64>, Vec<f64>) {
    let k = settings.pyramid_slope();
    let per_foot = rows_per_foot(limited);
    let rows = per_foot * count;
    let mut dense = vec![vec![0.0; 3 * count]; rows];
    let mut b = vec![0.0; rows];
    for foot in 0..count {
        let (r, c) = (per_foot * foot, 3 * foot);
        for (face, (axis, sign)) in
            [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)].into_iter().enumerate()
        {
            dense[r + face][c + axis] = sign;
            dense[r + face][c + 2] = -k;
        }
        dense[r + 4][c + 2] = 1.0;
        b[r + 4] = 1.0;
        dense[r + 5][c + 2] = -1.0;
        b[r + 5] = -settings.min_normal_force / settings.max_normal_force;
        for row in &mut dense[r + FORCE_ROWS..r + per_foot] {
            row[c..c + 3].fill(1.0);
        }
        b[r + FORCE_ROWS..r + per_foot].fill(1.0);
    }
    (CscMatrix::from(&dense), b)
}

/// The places of the torque rows' entries in the values of `a` ([`constraints`]).
fn torque_entries(a: &CscMatrix<f64>, count: usize) -> [[[usize; 3]; TORQUE_ROWS]; FEET] {
    let mut entries = [[[0; 3]; TORQUE_ROWS]; FEET];
    for (foot, rows) in entries.iter_mut().enumerate().take(count) {
        for (r, row) in rows.iter_mut().enumerate() {
            for (k, entry) in row.iter_mut().enumerate() {
                let (column, wanted) = (3 * foot + k, rows_per_foot(true) * foot + FORCE_ROWS + r);
                *entry = (a.colptr[column]..a.colptr[column + 1])
                    .find(|&at| a.rowval[at] == wanted)
                    .expect("every torque row stores all three of its foot's forces");
            }
        }
    }
    entries
}

/// clarabel's settings: quiet; no presolve (clarabel refuses `update_P`/`update_q` after one);
/// no equilibration (its scaling is computed once, from the placeholder data of the setup, so
/// it would not fit the updated data: the forces are scaled by hand instead); our tolerances.
fn solver_settings(settings: &QpSettings) -> Result<DefaultSettings<f64>> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .equilibrate_enable(false)
        .tol_gap_abs(settings.tolerance)
        .tol_gap_rel(settings.tolerance)
        .tol_feas(settings.tolerance)
        .max_iter(settings.max_iterations)
        .iterative_refinement_enable(settings.iterative_refinement)
        .build()
        .map_err(|_| Error::BadSetting { what: "clarabel settings", value: settings.tolerance })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Diagonal feet of the paper's vehicle, 0.657 m below its centre of mass.
    fn trot_problem(weight: f64, legs: LegActuation) -> ContactProblem {
        let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
            .map(|(x, y)| Vector3::new(x, y, -0.657));
        ContactProblem {
            wrench: Force::new(Vector3::new(30.0, -10.0, weight), Vector3::new(4.0, -6.0, 2.0)),
            com: Vector3::zeros(),
            feet,
            stance: [true, false, false, true],
            frame: nalgebra::Matrix3::identity(),
            legs: [legs; FEET],
        }
    }

    /// The property that lets [`GrfQp::solve`] solve with the torque rows only when the forces
    /// without them ask a joint for too much: when those forces are within the limits, the
    /// solver with the rows finds the same forces. Over the limits it finds others.
    #[test]
    fn the_torque_rows_change_the_forces_only_when_they_are_over_the_limits() {
        let settings = QpSettings {
            min_normal_force: 10.0,
            max_normal_force: 6000.0,
            ..QpSettings::for_weight(1.0, 10.0)
        };
        // A leg 0.55 m under its hip whose knee can push down with (500 - 10) / 0.15 = 3267 N.
        let leg = LegActuation {
            jacobian: nalgebra::Matrix3::new(0.0, -0.55, -0.28, 0.55, 0.0, 0.0, 0.0, 0.02, 0.15),
            bias: Vector3::new(0.0, 5.0, 10.0),
            effort: Vector3::new(250.0, 300.0, 500.0),
        };
        let pattern = 0b1001;
        let mut free = PatternSolver::new(pattern, false, &settings).unwrap();
        let mut limited = PatternSolver::new(pattern, true, &settings).unwrap();
        let mut forces = |problem: &ContactProblem| {
            let a = grasp_matrix(problem);
            assert!(run(&mut free, problem, &a, &settings).is_ok());
            assert!(run(&mut limited, problem, &a, &settings).is_ok());
            (free.forces(&settings), limited.forces(&settings))
        };
        let within = trot_problem(4000.0, leg);
        let (without_rows, with_rows) = forces(&within);
        assert!(within_limits(&within, &without_rows));
        // The same forces to 1 N in 2000: both stop at clarabel's relative gap of 1e-6, and
        // the split between the feet is weighted only by the 1e-4 regularisation (0.35 N apart
        // here).
        for foot in [0, 3] {
            let gap = (without_rows[foot] - with_rows[foot]).norm();
            assert!(gap < 1.0, "foot {foot}: {gap} N apart");
        }
        let over = trot_problem(8000.0, leg);
        let (without_rows, with_rows) = forces(&over);
        assert!(!within_limits(&over, &without_rows));
        assert!(within_limits(&over, &with_rows.map(|f| f * (1.0 - 1e-6))));
        assert!((without_rows[0] - with_rows[0]).norm() > 100.0);
    }
}
