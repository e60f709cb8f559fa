//! The algorithms promise to run without allocating once a `Data` exists (see `Data`'s docs).
//! A counting global allocator checks that promise for every public algorithm, on the paper
//! vehicle and on the zoo tree (continuous joints), both with a free-flyer base.
//! The counter (`alloc_count`) is per thread, so the other tests of this binary cannot
//! disturb a measurement.

use nalgebra::Matrix6xX;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use spatial::urdf::{self, Root};
use spatial::{Data, Model, ReferenceFrame};

use alloc_count::{CountingAllocator, count};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

/// Warms up, then measures, each algorithm once; returns "name: count" for those that
/// allocated.
fn allocating_algorithms(model: &Model, frame: usize, seed: u64) -> Vec<String> {
    let (nq, nv) = (model.nq(), model.nv());
    let mut rng = SmallRng::seed_from_u64(seed);
    let mut data = Data::new(model);
    let mut q = vec![0.0; nq];
    spatial::random_configuration(model, &mut rng, &mut q).unwrap();
    let mut uniform =
        |n: usize| -> Vec<f64> { (0..n).map(|_| rng.random_range(-1.0..1.0)).collect() };
    let (v, a, tau, mut b) = (uniform(nv), uniform(nv), uniform(nv), uniform(nv));
    let mut rng = SmallRng::seed_from_u64(seed + 1);
    let mut q_out = vec![0.0; nq];
    let mut v_out = vec![0.0; nv];
    let mut jacobian = Matrix6xX::zeros(nv);
    let joint = model.frames()[frame].parent_joint.expect("the measured frame is on a moving body");
    let mut failures = Vec::new();

    // Each algorithm runs twice: a warm-up (anything lazily initialised happens here), then
    // the measured call. Results are checked after the measurement, so that an error's
    // message, which does allocate, is not counted against a successful call.
    macro_rules! check {
        ($name:literal, $call:expr) => {{
            let warm: spatial::Result<()> = $call.map(|_| ());
            warm.unwrap_or_else(|e| panic!("{} ({}): {e}", $name, model.name()));
            let (result, n): (spatial::Result<()>, usize) = count(|| $call.map(|_| ()));
            result.unwrap_or_else(|e| panic!("{} ({}): {e}", $name, model.name()));
            if n != 0 {
                failures.push(format!("{}: {n}", $name));
            }
        }};
    }

    check!("forward_kinematics", spatial::forward_kinematics(model, &mut data, &q));
    check!(
        "forward_kinematics_velocity",
        spatial::forward_kinematics_velocity(model, &mut data, &q, &v)
    );
    check!(
        "forward_kinematics_acceleration",
        spatial::forward_kinematics_acceleration(model, &mut data, &q, &v, &a)
    );
    check!("update_frame_placements", spatial::update_frame_placements(model, &mut data));
    check!("frame_placement", spatial::frame_placement(model, &data, frame));
    for reference in
        [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
    {
        check!("frame_velocity", spatial::frame_velocity(model, &data, frame, reference));
        check!(
            "frame_classical_acceleration",
            spatial::frame_classical_acceleration(model, &data, frame, reference)
        );
    }
    check!("rnea", spatial::rnea(model, &mut data, &q, &v, &a));
    check!("nonlinear_effects", spatial::nonlinear_effects(model, &mut data, &q, &v));
    check!("generalized_gravity", spatial::generalized_gravity(model, &mut data, &q));
    check!("joint_torque_regressor", spatial::joint_torque_regressor(model, &mut data, &q, &v, &a));
    check!("crba", spatial::crba(model, &mut data, &q));
    check!("aba", spatial::aba(model, &mut data, &q, &v, &tau));
    check!("crba", spatial::crba(model, &mut data, &q));
    check!("cholesky_decompose", spatial::cholesky_decompose(model, &mut data));
    check!("cholesky_solve", spatial::cholesky_solve(model, &data, &mut b));
    check!("mass_matrix_inverse", spatial::mass_matrix_inverse(model, &mut data));
    check!("compute_joint_jacobians", spatial::compute_joint_jacobians(model, &mut data, &q));
    for reference in
        [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
    {
        check!(
            "joint_jacobian",
            spatial::joint_jacobian(model, &data, joint, reference, &mut jacobian)
        );
        check!(
            "frame_jacobian",
            spatial::frame_jacobian(model, &data, frame, reference, &mut jacobian)
        );
        check!(
            "compute_frame_jacobian",
            spatial::compute_frame_jacobian(model, &mut data, &q, frame, reference, &mut jacobian)
        );
    }
    check!("center_of_mass", spatial::center_of_mass(model, &mut data, &q));
    check!("center_of_mass_velocity", spatial::center_of_mass_velocity(model, &mut data, &q, &v));
    check!("jacobian_center_of_mass", spatial::jacobian_center_of_mass(model, &mut data, &q));
    check!("ccrba", spatial::ccrba(model, &mut data, &q, &v));
    check!("dccrba", spatial::dccrba(model, &mut data, &q, &v));
    check!(
        "centroidal_momentum_drift",
        spatial::centroidal_momentum_drift(model, &mut data, &q, &v)
    );
    check!("kinetic_energy", spatial::kinetic_energy(model, &mut data, &q, &v));
    check!("potential_energy", spatial::potential_energy(model, &mut data, &q));
    check!("neutral", spatial::neutral(model, &mut q_out));
    check!("random_configuration", spatial::random_configuration(model, &mut rng, &mut q_out));
    check!("integrate", spatial::integrate(model, &q, &v, &mut q_out));
    check!("difference", spatial::difference(model, &q, &q_out, &mut v_out));
    let fext: Vec<spatial::Force> = (0..model.joints().len())
        .map(|j| {
            spatial::Force::new(
                spatial::Vector3::new(1.0, -2.0, j as f64),
                spatial::Vector3::zeros(),
            )
        })
        .collect();
    check!(
        "rnea_with_external_forces",
        spatial::rnea_with_external_forces(model, &mut data, &q, &v, &a, &fext)
    );
    check!(
        "aba_with_external_forces",
        spatial::aba_with_external_forces(model, &mut data, &q, &v, &tau, &fext)
    );
    for forces in [None, Some(fext.as_slice())] {
        check!("rnea_derivatives", spatial::rnea_derivatives(model, &mut data, &q, &v, &a, forces));
        check!("aba_derivatives", spatial::aba_derivatives(model, &mut data, &q, &v, &tau, forces));
    }
    check!(
        "centroidal_dynamics_derivatives",
        spatial::centroidal_dynamics_derivatives(model, &mut data, &q, &v, &a)
    );
    check!(
        "forward_kinematics_derivatives",
        spatial::forward_kinematics_derivatives(model, &mut data, &q, &v, &a)
    );
    let mut d: Vec<Matrix6xX<f64>> = (0..3).map(|_| Matrix6xX::zeros(nv)).collect();
    let [d0, d1, d2] = &mut d[..] else { unreachable!() };
    for reference in
        [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
    {
        check!(
            "frame_velocity_derivatives",
            spatial::frame_velocity_derivatives(model, &data, frame, reference, d0, d1)
        );
        check!(
            "frame_acceleration_derivatives",
            spatial::frame_acceleration_derivatives(model, &data, frame, reference, d0, d1, d2)
        );
    }
    check!(
        "compute_joint_jacobians_time_variation",
        spatial::compute_joint_jacobians_time_variation(model, &mut data, &q, &v)
    );
    for reference in
        [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
    {
        check!(
            "frame_jacobian_time_variation",
            spatial::frame_jacobian_time_variation(model, &data, frame, reference, d0)
        );
    }
    let mut tangent = nalgebra::DMatrix::zeros(nv, nv);
    for wrt in [spatial::ArgumentPosition::First, spatial::ArgumentPosition::Second] {
        check!("d_integrate", spatial::d_integrate(model, &q, &v, wrt, &mut tangent));
        check!("d_difference", spatial::d_difference(model, &q, &q_out, wrt, &mut tangent));
    }
    failures
}

/// The frame with the longest chain of moving joints above it (ties: the last one), so the
/// frame algorithms walk a whole branch.
fn deepest_frame(model: &Model) -> usize {
    let depth = |mut joint: Option<usize>| {
        let mut d = 0;
        while let Some(j) = joint {
            d += 1;
            joint = model.joints()[j].parent;
        }
        d
    };
    (0..model.frames().len()).max_by_key(|&f| depth(model.frames()[f].parent_joint)).unwrap()
}

#[test]
fn algorithms_do_not_allocate() {
    let vehicle =
        urdf::from_str(include_str!("../../models/vehicle.urdf"), Root::FreeFlyer).unwrap();
    let zoo =
        urdf::from_str(include_str!("../../oracle-tests/urdf/zoo.urdf"), Root::FreeFlyer).unwrap();
    assert!(
        zoo.joints().iter().any(|j| matches!(j.kind, spatial::JointKind::RevoluteUnbounded { .. })),
        "the zoo should exercise continuous joints"
    );
    let foot = vehicle.frame_index("RR_foot").unwrap();
    let mut failures = Vec::new();
    for (model, frame) in [(&vehicle, foot), (&zoo, deepest_frame(&zoo))] {
        for seed in [1, 2] {
            for f in allocating_algorithms(model, frame, seed) {
                failures.push(format!("{} (seed {seed}) {f}", model.name()));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "allocations during a call (name: count):\n{}",
        failures.join("\n")
    );
}
