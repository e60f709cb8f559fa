//! Featherstone's recursive algorithms and the quantities built on them. Each takes the
//! [`Model`](crate::Model), a [`Data`](crate::Data) made for it and the state, checks the state,
//! writes its results into the `Data` and allocates nothing.

mod aba;
mod aba_batch;
mod aba_derivatives;
mod centroidal;
mod centroidal_derivatives;
mod cholesky;
mod configuration;
mod configuration_derivatives;
mod crba;
mod energy;
mod frames;
pub(crate) mod input;
mod jacobians;
mod kinematics;
mod kinematics_derivatives;
mod regressor;
mod rnea;
mod rnea_derivatives;

pub use aba::{aba, aba_with_external_forces};
pub use aba_batch::{BatchData, aba_batch};
pub use aba_derivatives::aba_derivatives;
pub use centroidal::{
    ccrba, center_of_mass, center_of_mass_velocity, centroidal_momentum_drift, dccrba,
    jacobian_center_of_mass,
};
pub use centroidal_derivatives::centroidal_dynamics_derivatives;
pub use cholesky::{cholesky_decompose, cholesky_solve, mass_matrix_inverse};
pub use configuration::{difference, integrate, neutral, random_configuration};
pub use configuration_derivatives::{ArgumentPosition, d_difference, d_integrate};
pub use crba::crba;
pub use energy::{kinetic_energy, potential_energy};
pub use frames::{
    ReferenceFrame, frame_classical_acceleration, frame_placement, frame_velocity,
    update_frame_placements,
};
pub use input::UNIT_NORM_TOLERANCE;
pub use jacobians::{
    compute_frame_jacobian, compute_joint_jacobians, frame_jacobian, joint_jacobian,
};
pub use kinematics::{
    forward_kinematics, forward_kinematics_acceleration, forward_kinematics_velocity,
};
pub use kinematics_derivatives::{
    compute_joint_jacobians_time_variation, forward_kinematics_derivatives,
    frame_acceleration_derivatives, frame_jacobian_time_variation, frame_velocity_derivatives,
};
pub use regressor::{body_regressor, joint_torque_regressor};
pub use rnea::{generalized_gravity, nonlinear_effects, rnea, rnea_with_external_forces};
pub use rnea_derivatives::rnea_derivatives;
