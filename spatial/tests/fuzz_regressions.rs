//! What the URDF fuzz target (`fuzz/fuzz_targets/urdf.rs`, run by `scripts/fuzz urdf SECONDS`)
//! relies on and what it found.
//!
//! - Its committed seeds (`fuzz/corpus/urdf/`, URDFs from oracle-tests/urdf and models/
//!   trimmed small, and a hand-written one with a floating joint, a mimic tag and every shape)
//!   load with both roots and go through the algorithms, so that the fuzzer starts from models
//!   that reach the dynamics and not only the parser.
//! - Crashes found: none, in 2.7 million executions over 11 minutes (the README's reliability
//!   section has the figures). Each crash found is to become a test here, with its input.

use spatial::Data;
use spatial::urdf::{self, Root};

fn seeds() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/corpus/urdf");
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| {
            let path = entry.unwrap().path();
            (
                path.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&path).unwrap(),
            )
        })
        .collect();
    out.sort();
    out
}

#[test]
fn the_committed_fuzz_seeds_load_with_both_roots_and_run_the_algorithms() {
    let seeds = seeds();
    assert!(seeds.len() >= 5, "{} seeds", seeds.len());
    for (name, xml) in &seeds {
        assert!(xml.len() <= 8192, "{name}: {} bytes; the seeds are kept small", xml.len());
        for root in [Root::Fixed, Root::FreeFlyer] {
            let model =
                urdf::from_str(xml, root).unwrap_or_else(|e| panic!("{name} ({root:?}): {e}"));
            assert!(model.nv() > 0, "{name}: no degree of freedom");
            let mut data = Data::new(&model);
            let mut q = vec![0.0; model.nq()];
            spatial::neutral(&model, &mut q).unwrap();
            let v = vec![0.1; model.nv()];
            spatial::rnea(&model, &mut data, &q, &v, &v).unwrap_or_else(|e| panic!("{name}: {e}"));
            spatial::crba(&model, &mut data, &q).unwrap();
            spatial::ccrba(&model, &mut data, &q, &v).unwrap();
        }
    }
}
