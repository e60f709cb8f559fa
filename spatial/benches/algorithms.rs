//! Criterion benchmarks of the algorithms of the side-by-side comparison (`states::ALGORITHMS`),
//! on its states (`target/bench/states/<robot>.txt`, written by the `write_states` bench), for
//! working on one algorithm with criterion's history and change reports:
//!
//! ```text
//! cargo bench -p spatial --bench algorithms -- talos/aba
//! ```
//!
//! Each iteration is one call on the next of the 100 states; the ids are `<robot>/<algorithm>`.
//! The comparison with Pinocchio is scripts/bench-compare's (`interleaved.rs`), not this.
//! `BENCH_QUICK=1` shortens the measurement.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use spatial::Data;

mod states;

fn algorithms(c: &mut Criterion) {
    for (robot, _) in states::ROBOTS {
        let (model, states) = states::read(robot).unwrap_or_else(|e| panic!("{e}"));
        let mut data = Data::new(&model);
        let mut group = c.benchmark_group(robot);
        for &(name, algorithm) in states::ALGORITHMS {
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
