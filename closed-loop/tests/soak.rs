//! The short soak: two simulated minutes of what `examples/soak.rs` runs for as long as asked,
//! the paper's vehicle trotting under random loads of 0 to 80 kg, random pushes and random
//! commands, from a fixed seed (`tests/reliability/soak.rs` gives the schedule). It must not
//! fall, must hold its height and its mass estimate once settled, and its memory must stay
//! flat over the minute between its two memory samples. It is a closed-loop run: ignored in
//! debug builds, run in release by `scripts/test`
//! (`cargo test --release -p closed-loop --test soak`).

mod reliability;

use alloc_count::CountingAllocator;
use reliability::soak::{SETTLE, soak};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn short_soak() {
    // 121 s so that two memory samples (at 60 s and 120 s) bracket a full simulated minute of
    // steady running after the first one.
    let report = soak(121.0, 1, |_| {});
    println!("{report}");
    assert!(report.falls.is_empty(), "{report}");
    assert!(report.loads >= 3 && report.pushes >= 3 && report.commands >= 10, "{report}");
    assert!(report.settled_height_error.0 < 0.03, "height error {SETTLE} s after events: {report}");
    assert!(report.mass_error.0 < 40.0, "mass-estimate error once settled: {report}");
    assert_eq!(report.resident.len(), 2, "{report}");
    // Flat: no more than a page or two of resident growth, and no live-heap growth beyond a
    // few kB, over a minute of running.
    assert!(report.resident_growth() <= 64 * 1024, "{report}");
    assert!(report.heap_growth() <= 16 * 1024, "{report}");
}
