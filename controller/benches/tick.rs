//! One control tick of CD+SMC in trot (QP included), the VMC baseline's tick, the QP alone,
//! and the state estimator's update that precedes a tick on a robot without a perfect state,
//! on the paper's vehicle. The goal for CD+SMC is at most 25 us.

use std::hint::black_box;

use controller::{ControllerKind, Terrain};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;

#[path = "../tests/support/mod.rs"]
mod support;
use support::{trotting_command, trotting_state, vehicle_controller};

fn ticks(c: &mut Criterion) {
    let command = trotting_command(0.687);
    for (name, kind) in [
        ("tick CD+SMC trot", ControllerKind::CentroidalSmc),
        ("tick VMC trot", ControllerKind::Vmc),
    ] {
        let mut controller = vehicle_controller(kind);
        let mut s = trotting_state(0.0, Terrain::default());
        // 1 kHz control: the gait cycles through both diagonal pairs as the benchmark runs.
        c.bench_function(name, |b| {
            b.iter(|| {
                s.time += 0.001;
                black_box(controller.tick(black_box(&s), &command).map(|o| o.torques[0]).unwrap())
            })
        });
    }
}

fn estimation(c: &mut Criterion) {
    use controller::estimation::{Estimation, EstimationParams, Readings};
    use controller::estimator::{ImuMount, ImuSample};
    let command = trotting_command(0.687);
    let mut controller = vehicle_controller(ControllerKind::CentroidalSmc);
    let robot = controller::models::Description::builtin("vehicle").unwrap();
    let mut s = trotting_state(0.0, Terrain::default());
    let mut estimation = Estimation::new(
        &robot,
        controller.model(),
        EstimationParams::default(),
        ImuMount::default(),
        s.base_position,
        s.base_orientation,
        &s.joint_positions,
    )
    .unwrap();
    // A level torso's IMU at 1 kHz, the feet on flat ground.
    let mut imu = ImuSample {
        time: 0.0,
        accelerometer: Vector3::new(0.0, 0.0, 9.81),
        gyroscope: Vector3::zeros(),
    };
    let ground = Some([0.0; 4]);
    c.bench_function("tick CD+SMC trot with the estimator", |b| {
        b.iter(|| {
            s.time += 0.001;
            imu.time = s.time;
            let readings =
                Readings::new(s.time, imu, &s.joint_positions, &s.joint_velocities, None, ground)
                    .unwrap();
            let state = estimation.update(black_box(&readings), &controller).unwrap();
            black_box(controller.tick(&state, &command).map(|o| o.torques[0]).unwrap())
        })
    });
}

fn qp(c: &mut Criterion) {
    use centroidal::{ContactProblem, GrfQp};
    // The vehicle's settings, as its description gives them.
    let settings = vehicle_controller(ControllerKind::CentroidalSmc).params().qp.clone();
    let mut qp = GrfQp::new(settings).unwrap();
    let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
        .map(|(x, y)| Vector3::new(x, y, -0.687));
    let mut problem = ContactProblem {
        wrench: spatial::Force::new(
            Vector3::new(600.0, -150.0, 1471.5),
            Vector3::new(10.0, -20.0, 5.0),
        ),
        com: Vector3::zeros(),
        feet,
        stance: [true, false, false, true],
        frame: nalgebra::Matrix3::identity(),
        legs: [centroidal::LegActuation::unlimited(); 4],
    };
    let mut k = 0u32;
    c.bench_function("QP two feet", |b| {
        b.iter(|| {
            k += 1;
            problem.wrench.linear.x = 600.0 + f64::from(k % 100);
            black_box(qp.solve(black_box(&problem)).iterations)
        })
    });
}

criterion_group!(benches, ticks, estimation, qp);
criterion_main!(benches);
