//! [`Data`]: the preallocated workspace of the algorithms and the results of their last call.

use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6xX};

use crate::Model;
use crate::algebra::{Force, Inertia, InertiaRate, Matrix6, Motion, SE3, Vector3, Vector6};

/// Workspace and results for one [`Model`].
///
/// Create it once with [`Data::new`]; every algorithm then runs without allocating, writes its
/// results here and returns a reference to the main one. Per-joint arrays are indexed like
/// [`Model::joints`], per-frame arrays like [`Model::frames`].
#[derive(Clone, Debug)]
pub struct Data {
    pub(crate) li_m_i: Vec<SE3>,
    pub(crate) o_m_i: Vec<SE3>,
    pub(crate) o_m_f: Vec<SE3>,
    pub(crate) v: Vec<Motion>,
    pub(crate) a: Vec<Motion>,
    pub(crate) a_gf: Vec<Motion>,
    pub(crate) f: Vec<Force>,
    pub(crate) tau: DVector<f64>,
    pub(crate) nle: DVector<f64>,
    pub(crate) gravity_torque: DVector<f64>,
    pub(crate) ddq: DVector<f64>,
    pub(crate) mass_matrix: DMatrix<f64>,
    /// The sparsity pattern (`Model::dof_parent`) whose structural zeros `mass_matrix` holds:
    /// CRBA writes only the other entries.
    pub(crate) mass_matrix_pattern: Vec<Option<usize>>,
    pub(crate) mass_factor: DMatrix<f64>,
    pub(crate) mass_inverse: DMatrix<f64>,
    pub(crate) composite: Vec<Inertia>,
    /// Each body's own inertia in world axes, about the world origin (the centroidal passes).
    pub(crate) world_inertia: Vec<Inertia>,
    pub(crate) articulated: Vec<Matrix6>,
    pub(crate) bias_force: Vec<Force>,
    pub(crate) bias_acceleration: Vec<Motion>,
    pub(crate) aba_u: Vec<Matrix6>,
    pub(crate) aba_d_inv: Vec<Matrix6>,
    pub(crate) aba_u_tau: Vec<Vector6>,
    pub(crate) jacobian: Matrix6xX<f64>,
    pub(crate) momentum: Matrix6xX<f64>,
    pub(crate) column_forces: Vec<Force>,
    pub(crate) com: Vector3,
    pub(crate) vcom: Vector3,
    pub(crate) jacobian_com: Matrix3xX<f64>,
    pub(crate) ag: Matrix6xX<f64>,
    pub(crate) hg: Force,
    pub(crate) ig: Inertia,
    pub(crate) dag_v: Force,
    pub(crate) dag: Matrix6xX<f64>,
    pub(crate) composite_rate: Vec<InertiaRate>,
    pub(crate) world_twist: Vec<Motion>,
    pub(crate) kinetic_energy: f64,
    pub(crate) potential_energy: f64,
    /// World spatial acceleration of each body, about the world origin (the derivative passes;
    /// with gravity folded in for RNEA's).
    pub(crate) world_acceleration: Vec<Motion>,
    /// Per velocity coordinate k of joint j, world columns (see `kinematics_derivatives`):
    /// `ov_parent x J_k`, `oa_parent x J_k + ov_parent x dvdq_k` and `(ov_j + ov_parent) x J_k`.
    pub(crate) dvdq: Matrix6xX<f64>,
    pub(crate) dadq: Matrix6xX<f64>,
    pub(crate) dadv: Matrix6xX<f64>,
    /// Momentum and force (world, about the origin) of each joint's subtree.
    pub(crate) subtree_momentum: Vec<Force>,
    pub(crate) subtree_force: Vec<Force>,
    /// The derivatives of the force on joint j's subtree along each of its coordinates k.
    pub(crate) dfdq: Matrix6xX<f64>,
    pub(crate) dfdv: Matrix6xX<f64>,
    pub(crate) dtau_dq: DMatrix<f64>,
    pub(crate) dtau_dv: DMatrix<f64>,
    pub(crate) ddq_dq: DMatrix<f64>,
    pub(crate) ddq_dv: DMatrix<f64>,
    /// `[1; dtau_dq^T; dtau_dv^T]` (3 nv x nv), solved with M's factors in ABA's derivatives.
    pub(crate) minv_rows: DMatrix<f64>,
    pub(crate) dh_dq: Matrix6xX<f64>,
    pub(crate) dhdot_dq: Matrix6xX<f64>,
    pub(crate) dhdot_dv: Matrix6xX<f64>,
    /// nv x (10 nj): the joint torque regressor.
    pub(crate) joint_torque_regressor: DMatrix<f64>,
}

impl Data {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        let (nj, nf, nv) = (model.joints().len(), model.frames().len(), model.nv());
        Self {
            li_m_i: vec![SE3::identity(); nj],
            o_m_i: vec![SE3::identity(); nj],
            o_m_f: vec![SE3::identity(); nf],
            v: vec![Motion::zero(); nj],
            a: vec![Motion::zero(); nj],
            a_gf: vec![Motion::zero(); nj],
            f: vec![Force::zero(); nj],
            tau: DVector::zeros(nv),
            nle: DVector::zeros(nv),
            gravity_torque: DVector::zeros(nv),
            ddq: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nv, nv),
            mass_matrix_pattern: model.dof_parent().to_vec(),
            mass_factor: DMatrix::zeros(nv, nv),
            mass_inverse: DMatrix::zeros(nv, nv),
            composite: vec![Inertia::zero(); nj],
            world_inertia: vec![Inertia::zero(); nj],
            articulated: vec![Matrix6::zeros(); nj],
            bias_force: vec![Force::zero(); nj],
            bias_acceleration: vec![Motion::zero(); nj],
            aba_u: vec![Matrix6::zeros(); nj],
            aba_d_inv: vec![Matrix6::zeros(); nj],
            aba_u_tau: vec![Vector6::zeros(); nj],
            jacobian: Matrix6xX::zeros(nv),
            momentum: Matrix6xX::zeros(nv),
            column_forces: vec![Force::zero(); nv],
            com: Vector3::zeros(),
            vcom: Vector3::zeros(),
            jacobian_com: Matrix3xX::zeros(nv),
            ag: Matrix6xX::zeros(nv),
            hg: Force::zero(),
            ig: Inertia::zero(),
            dag_v: Force::zero(),
            dag: Matrix6xX::zeros(nv),
            composite_rate: vec![InertiaRate::default(); nj],
            world_twist: vec![Motion::zero(); nj],
            kinetic_energy: 0.0,
            potential_energy: 0.0,
            world_acceleration: vec![Motion::zero(); nj],
            dvdq: Matrix6xX::zeros(nv),
            dadq: Matrix6xX::zeros(nv),
            dadv: Matrix6xX::zeros(nv),
            subtree_momentum: vec![Force::zero(); nj],
            subtree_force: vec![Force::zero(); nj],
            dfdq: Matrix6xX::zeros(nv),
            dfdv: Matrix6xX::zeros(nv),
            dtau_dq: DMatrix::zeros(nv, nv),
            dtau_dv: DMatrix::zeros(nv, nv),
            ddq_dq: DMatrix::zeros(nv, nv),
            ddq_dv: DMatrix::zeros(nv, nv),
            minv_rows: DMatrix::zeros(3 * nv, nv),
            dh_dq: Matrix6xX::zeros(nv),
            dhdot_dq: Matrix6xX::zeros(nv),
            dhdot_dv: Matrix6xX::zeros(nv),
            joint_torque_regressor: DMatrix::zeros(nv, 10 * nj),
        }
    }

    /// The number of joints, frames and velocity coordinates this workspace was made for.
    pub(crate) fn shape(&self) -> (usize, usize, usize) {
        (self.o_m_i.len(), self.o_m_f.len(), self.tau.len())
    }

    /// World placement of each joint frame: forward kinematics, and the algorithms that work
    /// with world placements (Jacobians, centre of mass, centroidal quantities, energies).
    /// RNEA, CRBA and ABA work in body frames and leave it as it was.
    pub fn joint_placements(&self) -> &[SE3] {
        &self.o_m_i
    }

    /// Placement of each joint frame in its parent joint's frame (forward kinematics).
    pub fn joint_placements_in_parent(&self) -> &[SE3] {
        &self.li_m_i
    }

    /// World placement of each frame ([`update_frame_placements`](crate::update_frame_placements)).
    pub fn frame_placements(&self) -> &[SE3] {
        &self.o_m_f
    }

    /// Twist of each joint's body in its own frame (forward kinematics with velocity, and every
    /// algorithm that takes v).
    pub fn joint_velocities(&self) -> &[Motion] {
        &self.v
    }

    /// Spatial acceleration of each joint's body in its own frame, without gravity (forward
    /// kinematics with acceleration).
    pub fn joint_accelerations(&self) -> &[Motion] {
        &self.a
    }

    /// The joint torques of the last [`rnea`](crate::rnea).
    pub fn tau(&self) -> &DVector<f64> {
        &self.tau
    }

    /// The nonlinear effects `C(q, v) v + g(q)` of the last
    /// [`nonlinear_effects`](crate::nonlinear_effects).
    pub fn nle(&self) -> &DVector<f64> {
        &self.nle
    }

    /// The generalized gravity `g(q)` of the last
    /// [`generalized_gravity`](crate::generalized_gravity).
    pub fn generalized_gravity(&self) -> &DVector<f64> {
        &self.gravity_torque
    }

    /// The joint accelerations of the last [`aba`](crate::aba).
    pub fn ddq(&self) -> &DVector<f64> {
        &self.ddq
    }

    /// The full symmetric mass matrix of the last [`crba`](crate::crba).
    pub fn mass_matrix(&self) -> &DMatrix<f64> {
        &self.mass_matrix
    }

    /// The inverse mass matrix of the last [`mass_matrix_inverse`](crate::mass_matrix_inverse).
    pub fn mass_inverse(&self) -> &DMatrix<f64> {
        &self.mass_inverse
    }

    /// The joint Jacobians in the world frame, one column per velocity coordinate
    /// ([`compute_joint_jacobians`](crate::compute_joint_jacobians)).
    pub fn joint_jacobians(&self) -> &Matrix6xX<f64> {
        &self.jacobian
    }

    /// Centre of mass in the world ([`center_of_mass`](crate::center_of_mass)).
    pub fn com(&self) -> &Vector3 {
        &self.com
    }

    /// Velocity of the centre of mass in the world
    /// ([`center_of_mass_velocity`](crate::center_of_mass_velocity)).
    pub fn vcom(&self) -> &Vector3 {
        &self.vcom
    }

    /// Jacobian of the centre of mass, 3 x nv
    /// ([`jacobian_center_of_mass`](crate::jacobian_center_of_mass)).
    pub fn jacobian_com(&self) -> &Matrix3xX<f64> {
        &self.jacobian_com
    }

    /// The centroidal momentum matrix `Ag`, 6 x nv, at the centre of mass with world axes
    /// ([`ccrba`](crate::ccrba)).
    pub fn centroidal_map(&self) -> &Matrix6xX<f64> {
        &self.ag
    }

    /// The centroidal momentum `hg = Ag v` ([`ccrba`](crate::ccrba)).
    pub fn centroidal_momentum(&self) -> &Force {
        &self.hg
    }

    /// The centroidal composite inertia: the whole model's inertia at its centre of mass, with
    /// world axes ([`ccrba`](crate::ccrba)).
    pub fn centroidal_inertia(&self) -> &Inertia {
        &self.ig
    }

    /// `dAg v`, the rate of `hg` at zero joint acceleration
    /// ([`centroidal_momentum_drift`](crate::centroidal_momentum_drift)).
    pub fn centroidal_momentum_drift(&self) -> &Force {
        &self.dag_v
    }

    /// `dAg`, the time variation of the centroidal momentum matrix ([`dccrba`](crate::dccrba)).
    pub fn centroidal_map_time_variation(&self) -> &Matrix6xX<f64> {
        &self.dag
    }

    /// Kinetic energy of the last [`kinetic_energy`](crate::kinetic_energy) (J).
    pub fn kinetic_energy(&self) -> f64 {
        self.kinetic_energy
    }

    /// Potential energy of the last [`potential_energy`](crate::potential_energy) (J).
    pub fn potential_energy(&self) -> f64 {
        self.potential_energy
    }

    /// `d tau / dq` of the last [`rnea_derivatives`](crate::rnea_derivatives), nv x nv, in the
    /// tangent space (Pinocchio's `data.dtau_dq`). `d tau / da` is the mass matrix.
    pub fn dtau_dq(&self) -> &DMatrix<f64> {
        &self.dtau_dq
    }

    /// `d tau / dv` of the last [`rnea_derivatives`](crate::rnea_derivatives), nv x nv.
    pub fn dtau_dv(&self) -> &DMatrix<f64> {
        &self.dtau_dv
    }

    /// `d ddq / dq` of the last [`aba_derivatives`](crate::aba_derivatives), nv x nv, in the
    /// tangent space (Pinocchio's `data.ddq_dq`). `d ddq / dtau` is
    /// [`Data::mass_inverse`].
    pub fn ddq_dq(&self) -> &DMatrix<f64> {
        &self.ddq_dq
    }

    /// `d ddq / dv` of the last [`aba_derivatives`](crate::aba_derivatives), nv x nv.
    pub fn ddq_dv(&self) -> &DMatrix<f64> {
        &self.ddq_dv
    }

    /// `d hg / dq` of the last
    /// [`centroidal_dynamics_derivatives`](crate::centroidal_dynamics_derivatives), 6 x nv.
    pub fn dh_dq(&self) -> &Matrix6xX<f64> {
        &self.dh_dq
    }

    /// `d (d hg / dt) / dq` of the last
    /// [`centroidal_dynamics_derivatives`](crate::centroidal_dynamics_derivatives), 6 x nv.
    pub fn dhdot_dq(&self) -> &Matrix6xX<f64> {
        &self.dhdot_dq
    }

    /// `d (d hg / dt) / dv` of the last
    /// [`centroidal_dynamics_derivatives`](crate::centroidal_dynamics_derivatives), 6 x nv.
    /// `d (d hg / dt) / da` is `Ag`, [`Data::centroidal_map`].
    pub fn dhdot_dv(&self) -> &Matrix6xX<f64> {
        &self.dhdot_dv
    }

    /// The joint torque regressor of the last
    /// [`joint_torque_regressor`](crate::joint_torque_regressor), nv x (10 nj): columns
    /// `10 j..10 j + 10` multiply joint `j`'s dynamic parameters. Pinocchio's
    /// `data.jointTorqueRegressor`.
    pub fn joint_torque_regressor(&self) -> &DMatrix<f64> {
        &self.joint_torque_regressor
    }
}
