//! What the spatial-eval fuzz target (`fuzz/fuzz_targets/spatial_eval.rs`, run by
//! `scripts/fuzz spatial_eval SECONDS`) relies on and what it found.
//!
//! - Its committed seeds (`fuzz/corpus/spatial_eval/`: requests on the zoo with both roots, the
//!   UR5, solo12 and the vehicle, cut from the committed fixtures, and two bad ones) parse, and
//!   the good ones evaluate, so the fuzzer starts from requests that reach the algorithms.
//! - Crashes found: none (the README's reliability section has the figures). Each crash found
//!   is to become a test here, with its input.

use std::path::Path;

#[test]
fn the_committed_fuzz_seeds_parse_and_the_good_ones_evaluate() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let dir = root.join("fuzz/corpus/spatial_eval");
    let mut names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    names.sort();
    let (mut good, mut bad) = (0, 0);
    for path in names {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let request: oracle_tests::Request =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let result = oracle_tests::evaluate(&request, &root);
        if name.starts_with("bad_") || name.starts_with("empty_") {
            assert!(result.is_err(), "{name} should be refused");
            bad += 1;
        } else {
            let response = result.unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(response.results.len(), request.states.len(), "{name}");
            good += 1;
        }
    }
    assert!(good >= 5 && bad >= 2, "{good} good and {bad} bad seeds");
}
