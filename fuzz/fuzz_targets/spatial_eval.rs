//! spatial-eval's path on arbitrary bytes: parse a protocol request, evaluate it, write the
//! answer, as the binary does. The request's URDF path is mapped onto the committed URDFs (the
//! path itself is not fuzzed against the file system: any string picks one of them, and the
//! exact name of one picks that one).

#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

/// The committed URDFs, relative to the repository root.
const URDFS: [&str; 11] = [
    "oracle-tests/urdf/zoo.urdf",
    "oracle-tests/urdf/ur5.urdf",
    "oracle-tests/urdf/panda.urdf",
    "oracle-tests/urdf/solo12.urdf",
    "oracle-tests/urdf/a1.urdf",
    "oracle-tests/urdf/go1.urdf",
    "oracle-tests/urdf/b1.urdf",
    "oracle-tests/urdf/hyq.urdf",
    "oracle-tests/urdf/anymal_c.urdf",
    "models/vehicle.urdf",
    "oracle-tests/urdf/no_such_robot.urdf",
];

fuzz_target!(|bytes: &[u8]| {
    let Ok(mut request) = serde_json::from_slice::<oracle_tests::Request>(bytes) else { return };
    let pick = URDFS.iter().position(|u| *u == request.urdf).unwrap_or_else(|| {
        request.urdf.bytes().fold(0usize, |h, b| h.wrapping_mul(31).wrapping_add(b as usize))
            % URDFS.len()
    });
    request.urdf = URDFS[pick].to_string();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    match oracle_tests::evaluate(&request, &root) {
        Ok(response) => {
            let mut sink = Vec::new();
            serde_json::to_writer(&mut sink, &response).expect("a response serialises");
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
