//! Featherstone's recursive algorithms and the quantities built on them. Each takes the
//! [`Model`](crate::Model), a [`Data`](crate::Data) made for it and the state, checks the state,
//! writes its results into the `Data` and allocates nothing.

mod aba;
mod centroidal;
mod cholesky;
mod configuration;
mod crba;
mod energy;
mod frames;
pub(crate) mod input;
mod jacobians;
mod kinematics;
mod rnea;

pub use aba::aba;
pub use centroidal::{
    ccrba, center_of_mass, center_of_mass_velocity, centroidal_momentum_drift, dccrba,
    jacobian_center_of_mass,
};
pub use cholesky::{cholesky_decompose, cholesky_solve, mass_matrix_inverse};
pub use configuration::{difference, integrate, neutral, random_configuration};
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
pub use rnea::{generalized_gravity, nonlinear_effects, rnea};
