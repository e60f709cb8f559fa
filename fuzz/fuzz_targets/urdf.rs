//! The URDF loader on arbitrary text, with a fixed and with a free-flyer root; a model that
//! loads then goes through the algorithms at its neutral configuration and at a random one.
//! Nothing may panic: bad input is a `spatial::Error`.

#![no_main]

use libfuzzer_sys::fuzz_target;
use nalgebra::Matrix6xX;
use rand::SeedableRng;
use spatial::urdf::{self, Root};
use spatial::{Data, Model, ReferenceFrame};

fuzz_target!(|bytes: &[u8]| {
    let Ok(xml) = std::str::from_utf8(bytes) else { return };
    for root in [Root::Fixed, Root::FreeFlyer] {
        if let Ok(model) = urdf::from_str(xml, root) {
            exercise(&model);
        }
    }
});

/// Every algorithm, at the neutral configuration and at a random one, with unit velocities,
/// accelerations and torques. Their errors are fine; a panic is not.
fn exercise(model: &Model) {
    // A model that loads but is too large to be worth running (the fuzzer's inputs are a few
    // kB, so this never triggers on real trees).
    if model.nv() > 64 {
        return;
    }
    let mut data = Data::new(model);
    let mut q = vec![0.0; model.nq()];
    let _ = spatial::neutral(model, &mut q);
    let mut rng = rand::rngs::SmallRng::seed_from_u64(model.nq() as u64);
    let mut q_random = vec![0.0; model.nq()];
    let _ = spatial::random_configuration(model, &mut rng, &mut q_random);
    let ones = vec![1.0; model.nv()];
    let mut out = Matrix6xX::zeros(model.nv());
    for q in [&q, &q_random] {
        let _ = spatial::rnea(model, &mut data, q, &ones, &ones);
        let _ = spatial::nonlinear_effects(model, &mut data, q, &ones);
        let _ = spatial::generalized_gravity(model, &mut data, q);
        let _ = spatial::aba(model, &mut data, q, &ones, &ones);
        let _ = spatial::crba(model, &mut data, q);
        if spatial::cholesky_decompose(model, &mut data).is_ok() {
            let mut b = ones.clone();
            let _ = spatial::cholesky_solve(model, &data, &mut b);
        }
        let _ = spatial::mass_matrix_inverse(model, &mut data);
        let _ = spatial::center_of_mass_velocity(model, &mut data, q, &ones);
        let _ = spatial::jacobian_center_of_mass(model, &mut data, q);
        let _ = spatial::ccrba(model, &mut data, q, &ones);
        let _ = spatial::dccrba(model, &mut data, q, &ones);
        let _ = spatial::centroidal_momentum_drift(model, &mut data, q, &ones);
        let _ = spatial::kinetic_energy(model, &mut data, q, &ones);
        let _ = spatial::potential_energy(model, &mut data, q);
        let mut q_next = vec![0.0; model.nq()];
        let mut v_back = vec![0.0; model.nv()];
        if spatial::integrate(model, q, &ones, &mut q_next).is_ok() {
            let _ = spatial::difference(model, q, &q_next, &mut v_back);
        }
        let _ = spatial::compute_joint_jacobians(model, &mut data, q);
        let _ = spatial::forward_kinematics_acceleration(model, &mut data, q, &ones, &ones);
        let _ = spatial::update_frame_placements(model, &mut data);
        for frame in 0..model.frames().len() {
            let _ = spatial::frame_placement(model, &data, frame);
            for reference in
                [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
            {
                let _ = spatial::frame_velocity(model, &data, frame, reference);
                let _ = spatial::frame_classical_acceleration(model, &data, frame, reference);
                let _ = spatial::frame_jacobian(model, &data, frame, reference, &mut out);
            }
        }
    }
}
