//! The force QP of eq. 15: it reproduces feasible wrenches, its forces always lie in the
//! friction pyramids and the normal-force bounds, swing feet carry nothing, and bad input
//! falls back to the safe distribution instead of panicking.

use centroidal::{ContactProblem, FEET, FallbackReason, GrfQp, LegActuation, QpSettings, QpStatus};
use nalgebra::{Matrix3, Rotation3, SVector, Vector3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use spatial::Force;

/// Foot centres of the vehicle standing 0.687 m above flat ground (torso at the origin).
fn feet() -> [Vector3<f64>; FEET] {
    [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
        .map(|(x, y)| Vector3::new(x, y, -0.657))
}

fn problem(wrench: Force, stance: [bool; FEET]) -> ContactProblem {
    ContactProblem {
        wrench,
        com: Vector3::zeros(),
        feet: feet(),
        stance,
        frame: Matrix3::identity(),
        legs: [LegActuation::unlimited(); FEET],
    }
}

/// The paper's vehicle's settings: stance feet between 10 N and 2500 N and moment weights 10,
/// the other fields as `QpSettings::for_weight` gives them.
fn vehicle_settings() -> QpSettings {
    QpSettings {
        min_normal_force: 10.0,
        max_normal_force: 2500.0,
        ..QpSettings::for_weight(1.0, 10.0)
    }
}

const ALL: [bool; FEET] = [true; FEET];
const TROT_A: [bool; FEET] = [true, false, false, true];
const TROT_B: [bool; FEET] = [false, true, true, false];

/// Every force is in its pyramid and bounds (in the contact frame), and swing feet have none.
fn assert_admissible(qp: &GrfQp, p: &ContactProblem) {
    let s = qp.settings();
    let slope = s.friction / 2f64.sqrt();
    for (foot, f) in qp.solution().forces.iter().enumerate() {
        if !p.stance[foot] {
            assert_eq!(*f, Vector3::zeros(), "swing foot {foot} carries {f}");
            continue;
        }
        let local = p.frame.transpose() * f;
        let eps = 1e-9 * s.max_normal_force;
        assert!(
            local.z >= s.min_normal_force - eps && local.z <= s.max_normal_force + eps,
            "foot {foot}: f_z = {}",
            local.z
        );
        assert!(
            local.x.abs() <= slope * local.z + eps && local.y.abs() <= slope * local.z + eps,
            "foot {foot}: {local} outside the pyramid"
        );
    }
}

/// The wrench produced by forces drawn inside the pyramids, well within the bounds.
fn feasible_wrench(rng: &mut SmallRng, p: &ContactProblem) -> Force {
    let slope = 0.6 / 2f64.sqrt();
    let mut wrench = Force::zero();
    for foot in (0..FEET).filter(|&f| p.stance[f]) {
        let fz = rng.random_range(200.0..1500.0);
        let local = Vector3::new(
            rng.random_range(-0.8..0.8) * slope * fz,
            rng.random_range(-0.8..0.8) * slope * fz,
            fz,
        );
        let world = p.frame * local;
        wrench += Force::new(world, (p.feet[foot] - p.com).cross(&world));
    }
    wrench
}

fn relative_error(a: &Force, b: &Force) -> f64 {
    (a.to_vector() - b.to_vector()).norm() / b.to_vector().norm()
}

#[test]
fn feasible_wrenches_are_reproduced_on_four_and_on_two_feet() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let mut rng = SmallRng::seed_from_u64(7);
    let mut worst: f64 = 0.0;
    for stance in [ALL, TROT_A, TROT_B, [true, true, true, false]] {
        for _ in 0..50 {
            let mut p = problem(Force::zero(), stance);
            p.wrench = feasible_wrench(&mut rng, &p);
            let solution = *qp.solve(&p);
            assert_eq!(solution.status, QpStatus::Solved);
            assert_admissible(&qp, &p);
            worst = worst.max(relative_error(&solution.achieved, &p.wrench));
        }
    }
    println!("worst relative wrench error when feasible: {worst:.2e}");
    assert!(worst < 1e-3, "{worst}");
}

#[test]
fn the_weight_is_shared_by_the_stance_feet() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let weight = Force::new(Vector3::new(0.0, 0.0, 210.0 * 9.81), Vector3::zeros());
    let s = *qp.solve(&problem(weight, ALL));
    for f in &s.forces {
        assert!((f.z - 210.0 * 9.81 / 4.0).abs() < 1.0 && f.xy().norm() < 1e-3, "{f}");
    }
    let s = *qp.solve(&problem(weight, TROT_A));
    assert!((s.forces[0].z - 210.0 * 9.81 / 2.0).abs() < 1.0 && s.forces[1] == Vector3::zeros());
}

/// A leg standing 0.55 m under its hip with the knee's lever 0.15 m (columns: hip roll, hip
/// pitch, knee), with the vehicle's effort limits and a small gravity torque of its own: its
/// knee alone can push down with at most (500 - 10) / 0.15 = 3267 N.
fn limited_leg() -> LegActuation {
    LegActuation {
        jacobian: Matrix3::new(0.0, -0.55, -0.28, 0.55, 0.0, 0.0, 0.0, 0.02, 0.15),
        bias: Vector3::new(0.0, 5.0, 10.0),
        effort: Vector3::new(250.0, 300.0, 500.0),
    }
}

/// Each stance leg's torques `bias - J^T f` are within its limits (to the solver's tolerance).
fn assert_within_torque_limits(qp: &GrfQp, p: &ContactProblem) {
    for foot in (0..FEET).filter(|&f| p.stance[f]) {
        let leg = &p.legs[foot];
        let torques =
            leg.bias + centroidal::stance_leg_torques(&leg.jacobian, &qp.solution().forces[foot]);
        for joint in 0..3 {
            assert!(
                torques[joint].abs() <= leg.effort[joint] + 1e-3,
                "foot {foot}, joint {joint}: {} N m of {}",
                torques[joint],
                leg.effort[joint]
            );
        }
    }
}

#[test]
fn the_forces_keep_each_leg_s_torques_within_its_limits() {
    let settings = QpSettings { max_normal_force: 6000.0, ..vehicle_settings() };
    let mut qp = GrfQp::new(settings).unwrap();
    // Within the limits the torque rows change nothing: the weight is shared as without them.
    let weight = Force::new(Vector3::new(0.0, 0.0, 420.0 * 9.81), Vector3::zeros());
    let free = *qp.solve(&problem(weight, TROT_A));
    let limited = ContactProblem { legs: [limited_leg(); FEET], ..problem(weight, TROT_A) };
    let within = *qp.solve(&limited);
    assert_eq!(within.status, QpStatus::Solved);
    assert!(relative_error(&within.achieved, &weight) < 1e-3);
    for foot in 0..FEET {
        assert!((within.forces[foot] - free.forces[foot]).norm() < 0.1, "foot {foot}");
    }
    // Asked for more than the knees can give (a landing's 8000 N on two feet), the QP gives
    // forces the torques allow, instead of ones a clamp would distort: it tilts them (within
    // friction) to push harder than straight-down pushes could, and gives up the rest.
    let landing = Force::new(Vector3::new(0.0, 0.0, 8000.0), Vector3::zeros());
    let p = ContactProblem { legs: [limited_leg(); FEET], ..problem(landing, TROT_A) };
    let s = *qp.solve(&p);
    assert_eq!(s.status, QpStatus::Solved);
    assert_admissible(&qp, &p);
    assert_within_torque_limits(&qp, &p);
    let pushed = s.achieved.linear.z;
    assert!(pushed > 2.0 * 3267.0 && pushed < 8000.0 - 100.0, "{pushed} N");
    // Without limits, the same wrench is delivered.
    let p = ContactProblem { legs: [LegActuation::unlimited(); FEET], ..p };
    let s = *qp.solve(&p);
    assert!(relative_error(&s.achieved, &landing) < 1e-3, "{:?}", s.achieved);
}

#[test]
fn constraints_hold_for_any_wrench_even_unreachable_ones() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let mut rng = SmallRng::seed_from_u64(11);
    let mut iterations = Vec::new();
    for trial in 0..400 {
        let stance: [bool; FEET] = std::array::from_fn(|_| rng.random_bool(0.6));
        let scale = if trial % 2 == 0 { 3000.0 } else { 20000.0 };
        let mut r = || Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0));
        let wrench = Force::new(r() * scale, r() * scale * 0.3);
        let mut p = problem(wrench, stance);
        p.frame = Rotation3::from_euler_angles(0.0, -0.3 * (trial % 3) as f64, 0.5).into_inner();
        let s = *qp.solve(&p);
        if stance.iter().any(|&x| x) {
            assert!(
                matches!(s.status, QpStatus::Solved | QpStatus::AlmostSolved),
                "trial {trial}: {:?}",
                s.status
            );
            iterations.push(s.iterations);
        } else {
            assert_eq!(s.status, QpStatus::NoContact);
        }
        assert_admissible(&qp, &p);
    }
    iterations.sort();
    println!(
        "clarabel iterations: median {}, max {}",
        iterations[iterations.len() / 2],
        iterations.last().unwrap()
    );
}

#[test]
fn an_upward_pull_gets_the_minimum_force_not_a_negative_one() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let pull = Force::new(Vector3::new(0.0, 0.0, -1000.0), Vector3::zeros());
    let s = *qp.solve(&problem(pull, TROT_B));
    assert!(
        (s.forces[1].z - 10.0).abs() < 1e-2 && (s.forces[2].z - 10.0).abs() < 1e-2,
        "{:?}",
        s.forces
    );
}

#[test]
fn non_finite_input_falls_back_to_the_safe_distribution() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let mut p = problem(Force::new(Vector3::new(100.0, 0.0, 2000.0), Vector3::zeros()), TROT_A);
    p.feet[0].x = f64::NAN;
    let s = *qp.solve(&p);
    assert_eq!(s.status, QpStatus::Fallback(FallbackReason::NonFiniteInput));
    assert_eq!(s.forces[0], Vector3::new(0.0, 0.0, 1000.0));
    assert_eq!(s.forces[3], Vector3::new(0.0, 0.0, 1000.0));
    assert_admissible(&qp, &p);
    p.wrench.linear.z = f64::INFINITY;
    p.feet[0].x = 0.475;
    let s = *qp.solve(&p);
    assert_eq!(s.status, QpStatus::Fallback(FallbackReason::NonFiniteInput));
    assert_eq!(s.forces[0].z, 10.0, "a non-finite desired force gets the minimum");
    // A good problem afterwards is solved again by the same solver.
    let p = problem(Force::new(Vector3::new(0.0, 0.0, 2000.0), Vector3::zeros()), TROT_A);
    assert_eq!(qp.solve(&p).status, QpStatus::Solved);
}

#[test]
fn no_stance_foot_means_no_force() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let s = *qp.solve(&problem(
        Force::new(Vector3::new(0.0, 0.0, 2000.0), Vector3::zeros()),
        [false; FEET],
    ));
    assert_eq!(s.status, QpStatus::NoContact);
    assert!(s.forces.iter().all(|f| *f == Vector3::zeros()));
}

#[test]
fn bad_settings_are_refused() {
    let cases: [fn(&mut QpSettings); 4] = [
        |s| s.friction = 0.0,
        |s| s.wrench_weights[3] = -1.0,
        |s| s.min_normal_force = 3000.0,
        |s| s.tolerance = f64::NAN,
    ];
    for change in cases {
        let mut s = vehicle_settings();
        change(&mut s);
        assert!(GrfQp::new(s).is_err());
    }
}

#[test]
fn the_settings_for_a_weight_scale_the_normal_force_bounds_with_it() {
    let s = QpSettings::for_weight(2000.0, 7.5);
    assert_eq!((s.min_normal_force, s.max_normal_force), (10.0, 3000.0));
    assert_eq!(s.wrench_weights, [1.0, 1.0, 1.0, 7.5, 7.5, 7.5]);
    assert!(s.validate().is_ok());
}

#[test]
fn the_grasp_matrix_maps_forces_to_the_wrench_about_the_com() {
    let mut p = problem(Force::zero(), TROT_A);
    p.com = Vector3::new(0.01, 0.02, -0.03);
    let a = centroidal::grasp_matrix(&p);
    let mut f = SVector::<f64, 12>::zeros();
    f[2] = 100.0;
    let w = a * f;
    let expected = (p.feet[0] - p.com).cross(&Vector3::new(0.0, 0.0, 100.0));
    assert!((w.fixed_rows::<3>(3) - expected).norm() < 1e-12 && (w[2] - 100.0).abs() < 1e-12);
    assert!(a.fixed_columns::<3>(3).norm() == 0.0, "a swing foot's block is zero");
}
