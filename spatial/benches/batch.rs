//! `aba_batch` on the side-by-side comparison's states (`target/bench/states/<robot>.txt`,
//! written by the `write_states` bench) against `aba` called on each state in turn:
//!
//! ```text
//! cargo bench -p spatial --bench batch
//! ```
//!
//! Each iteration computes all 100 states; the ids are `<robot>/aba_loop` and `<robot>/aba_batch`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use spatial::{BatchData, Data};

mod states;

fn batch(c: &mut Criterion) {
    for (robot, _) in states::ROBOTS {
        let (model, states) = states::read(robot).unwrap_or_else(|e| panic!("{e}"));
        let rows = states.len();
        let flat = |part: fn(&states::State) -> &Vec<f64>| -> Vec<f64> {
            states.iter().flat_map(|s| part(s).iter().copied()).collect()
        };
        let (q, v, tau) = (flat(|s| &s.q), flat(|s| &s.v), flat(|s| &s.tau));
        let mut ddq = vec![0.0; rows * model.nv()];
        let mut group = c.benchmark_group(robot);
        let mut data = Data::new(&model);
        group.bench_function("aba_loop", |b| {
            b.iter(|| {
                for s in &states {
                    black_box(spatial::aba(&model, &mut data, &s.q, &s.v, &s.tau).unwrap()[0]);
                }
            })
        });
        let mut work = BatchData::new(&model);
        group.bench_function("aba_batch", |b| {
            b.iter(|| {
                spatial::aba_batch(&model, &mut work, &q, &v, &tau, &mut ddq).unwrap();
                black_box(ddq[0])
            })
        });
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default();
    targets = batch
}
criterion_main!(benches);
