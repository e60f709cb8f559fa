//! A reused solve allocates nothing: neither our code nor clarabel (the workspace's clarabel
//! carries one change to its timers for this, see vendor/README.md). The fallback and
//! no-contact paths allocate nothing either.

use alloc_count::{CountingAllocator, count};
use centroidal::{ContactProblem, FEET, GrfQp, LegActuation, QpSettings, QpStatus};
use nalgebra::{Matrix3, Vector3};
use spatial::Force;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

/// The paper's vehicle's settings: stance feet between 10 N and 2500 N and moment weights 10.
fn vehicle_settings() -> QpSettings {
    QpSettings {
        min_normal_force: 10.0,
        max_normal_force: 2500.0,
        ..QpSettings::for_weight(1.0, 10.0)
    }
}

#[test]
fn a_reused_solve_allocates_nothing() {
    let mut qp = GrfQp::new(vehicle_settings()).unwrap();
    let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
        .map(|(x, y)| Vector3::new(x, y, -0.657));
    let mut p = ContactProblem {
        wrench: Force::new(Vector3::new(50.0, -20.0, 2000.0), Vector3::new(5.0, -3.0, 1.0)),
        com: Vector3::zeros(),
        feet,
        stance: [true, false, false, true],
        frame: Matrix3::identity(),
        legs: [LegActuation::unlimited(); FEET],
    };
    // Every one of the 15 contact patterns: clarabel solves each (its iterations count), and
    // none allocates.
    for pattern in 1..16usize {
        p.stance = std::array::from_fn(|foot| pattern & (1 << foot) != 0);
        qp.solve(&p); // warm-up of this pattern
        let (solution, used) = count(|| qp.solve(&p));
        assert!(
            solution.status == QpStatus::Solved && solution.iterations > 0,
            "{:?}: {solution:?}",
            p.stance
        );
        assert_eq!(used, 0, "allocations of one solve with stance {:?}", p.stance);
    }
    // The fallback and no-contact paths do not call clarabel and allocate nothing.
    p.wrench.linear.x = f64::NAN;
    let ((), used) = count(|| {
        qp.solve(&p);
        p.stance = [false; 4];
        qp.solve(&p);
    });
    assert_eq!(used, 0, "allocations of the fallback and no-contact paths");
}

#[test]
fn a_solve_with_the_torque_rows_allocates_nothing() {
    let mut qp = GrfQp::new(QpSettings { max_normal_force: 6000.0, ..vehicle_settings() }).unwrap();
    // Legs whose knees push down with at most (500 - 10) / 0.15 = 3267 N, asked for 8000 N:
    // on one or two feet the forces without the torque rows are over the limits, so the solver
    // with them runs too.
    let leg = LegActuation {
        jacobian: Matrix3::new(0.0, -0.55, -0.28, 0.55, 0.0, 0.0, 0.0, 0.02, 0.15),
        bias: Vector3::new(0.0, 5.0, 10.0),
        effort: Vector3::new(250.0, 300.0, 500.0),
    };
    let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
        .map(|(x, y)| Vector3::new(x, y, -0.657));
    let mut p = ContactProblem {
        wrench: Force::new(Vector3::new(0.0, 0.0, 8000.0), Vector3::zeros()),
        com: Vector3::zeros(),
        feet,
        stance: [true; FEET],
        frame: Matrix3::identity(),
        legs: [leg; FEET],
    };
    for pattern in (1..16usize).filter(|p| p.count_ones() <= 2) {
        p.stance = std::array::from_fn(|foot| pattern & (1 << foot) != 0);
        qp.solve(&p); // warm-up of this pattern
        let (solution, used) = count(|| qp.solve(&p));
        // Without the rows the 8000 N would be delivered whole: the rows held it back.
        assert!(
            solution.status == QpStatus::Solved && solution.achieved.linear.z < 8000.0 - 100.0,
            "{:?}: {solution:?}",
            p.stance
        );
        assert_eq!(used, 0, "allocations of one solve with the torque rows, stance {:?}", p.stance);
    }
}
