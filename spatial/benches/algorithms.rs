//! Criterion benchmarks of the algorithms that bench/pinocchio/harness.cpp times in Pinocchio,
//! on the same states (`target/bench/states/<robot>.txt`, written by the `write_states` bench).
//! Each iteration is one call on the next of the 100 states. scripts/bench-compare runs both
//! sides and sets them side by side; the benchmark ids are `<robot>/<algorithm>`.
//!
//! `dccrba` is `spatial::dccrba`, the whole matrix `dAg` (with `Ag` and `hg`), as Pinocchio's.
//!
//! `BENCH_QUICK=1` shortens the measurement, for iterating on the benchmark itself.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use spatial::{Data, Model};

mod states;
use states::State;

type Algorithm = fn(&Model, &mut Data, &State) -> f64;

/// Each runs one algorithm and returns one number of its output, for `black_box`.
const ALGORITHMS: [(&str, Algorithm); 7] = [
    ("fk", |m, d, s| {
        spatial::forward_kinematics_acceleration(m, d, &s.q, &s.v, &s.a).unwrap();
        d.joint_accelerations().last().unwrap().linear.x
    }),
    ("rnea", |m, d, s| spatial::rnea(m, d, &s.q, &s.v, &s.a).unwrap()[0]),
    ("crba", |m, d, s| spatial::crba(m, d, &s.q).unwrap()[(0, 0)]),
    ("aba", |m, d, s| spatial::aba(m, d, &s.q, &s.v, &s.tau).unwrap()[0]),
    ("ccrba", |m, d, s| {
        spatial::ccrba(m, d, &s.q, &s.v).unwrap();
        d.centroidal_momentum().linear.x
    }),
    ("jacobians", |m, d, s| spatial::compute_joint_jacobians(m, d, &s.q).unwrap()[(0, 0)]),
    ("dccrba", |m, d, s| spatial::dccrba(m, d, &s.q, &s.v).unwrap()[(0, 0)]),
];

fn algorithms(c: &mut Criterion) {
    for (robot, _) in states::ROBOTS {
        let (urdf, states) = states::read(robot).unwrap_or_else(|e| panic!("{e}"));
        let model = spatial::urdf::from_path(
            states::repo_root().join(&urdf),
            spatial::urdf::Root::FreeFlyer,
        )
        .unwrap();
        let mut data = Data::new(&model);
        let mut group = c.benchmark_group(robot);
        for (name, algorithm) in ALGORITHMS {
            let mut k = 0;
            group.bench_function(name, |b| {
                b.iter(|| {
                    let state = &states[k];
                    k = if k + 1 == states.len() { 0 } else { k + 1 };
                    black_box(algorithm(black_box(&model), &mut data, black_box(state)))
                })
            });
        }
        group.finish();
    }
}

fn config() -> Criterion {
    let quick = std::env::var_os("BENCH_QUICK").is_some_and(|v| !v.is_empty() && v != "0");
    if quick {
        Criterion::default()
            .sample_size(20)
            .warm_up_time(Duration::from_millis(300))
            .measurement_time(Duration::from_secs(1))
    } else {
        Criterion::default()
    }
}

criterion_group! { name = benches; config = config(); targets = algorithms }
criterion_main!(benches);
