//! A global allocator that counts, for the tests that show an algorithm, a plant step or a
//! control tick allocates nothing.
//!
//! A test binary installs it with
//!
//! ```ignore
//! #[global_allocator]
//! static ALLOCATOR: alloc_count::CountingAllocator = alloc_count::CountingAllocator;
//! ```
//!
//! and then measures a region with [`count`]. Two counters are kept:
//! - per thread ([`thread_allocations`], used by [`count`]): the test harness runs the other
//!   tests of a binary on other threads, so they cannot disturb a measurement;
//! - per process ([`process_allocations`], [`live_bytes`]): for long runs that watch the whole
//!   heap for growth.
//!
//! Every call is forwarded unchanged to [`System`]; without the allocator installed the
//! counters stay at zero.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;
use std::sync::atomic::{AtomicU64, Ordering};

/// The counting allocator: [`System`] with counters (see the crate docs).
pub struct CountingAllocator;

thread_local! {
    // Const-initialised and without a destructor: touching it never allocates or registers
    // anything, so the allocator itself may use it.
    static THREAD_ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

static PROCESS_ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
static LIVE_BYTES: AtomicU64 = AtomicU64::new(0);

fn counted(new_bytes: usize, freed_bytes: usize) {
    // `try_with` fails only while the thread is being torn down; nothing is measured then.
    let _ = THREAD_ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
    PROCESS_ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    LIVE_BYTES.fetch_add(new_bytes as u64, Ordering::Relaxed);
    LIVE_BYTES.fetch_sub(freed_bytes as u64, Ordering::Relaxed);
}

// SAFETY: every call is forwarded unchanged to `System`; the counters have no effect on memory.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        counted(layout.size(), 0);
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        counted(layout.size(), 0);
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        counted(new_size, layout.size());
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE_BYTES.fetch_sub(layout.size() as u64, Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Allocations (alloc, alloc_zeroed and realloc calls) this thread has made so far.
pub fn thread_allocations() -> usize {
    THREAD_ALLOCATIONS.with(Cell::get)
}

/// Runs `body` and returns what it returned and how many allocations this thread made in it.
pub fn count<T>(body: impl FnOnce() -> T) -> (T, usize) {
    let before = thread_allocations();
    let out = black_box(body());
    (out, thread_allocations() - before)
}

/// Allocations all threads have made so far.
pub fn process_allocations() -> u64 {
    PROCESS_ALLOCATIONS.load(Ordering::Relaxed)
}

/// Heap bytes allocated and not yet freed, over all threads.
pub fn live_bytes() -> u64 {
    LIVE_BYTES.load(Ordering::Relaxed)
}
