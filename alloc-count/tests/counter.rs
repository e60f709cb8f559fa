//! The counters see what they should, and nothing else.

use std::hint::black_box;

use alloc_count::{CountingAllocator, count, live_bytes, process_allocations};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
fn the_thread_counter_sees_allocations_and_reallocations() {
    let (v, n) = count(|| black_box(Vec::<f64>::with_capacity(16)));
    assert_eq!(n, 1, "one Vec allocation");
    drop(v);
    let ((), n) = count(|| {
        let mut v: Vec<u8> = Vec::with_capacity(1);
        v.extend_from_slice(&[0; 1024]);
        black_box(&v);
    });
    assert_eq!(n, 2, "an allocation and a reallocation");
    let ((), n) = count(|| black_box(()));
    assert_eq!(n, 0, "an empty region");
}

#[test]
fn the_process_counters_follow_live_bytes() {
    let before = process_allocations();
    let block = black_box(vec![0u8; 1 << 20]);
    assert!(process_allocations() > before);
    // Other tests may run alongside, but none holds a megabyte.
    let held = live_bytes();
    assert!(held >= 1 << 20, "a live megabyte, saw {held} bytes");
    drop(block);
    assert!(live_bytes() < held, "freeing the block lowers the live bytes");
}
