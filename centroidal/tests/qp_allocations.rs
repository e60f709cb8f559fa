//! What one reused solve allocates. Our code allocates nothing per solve; clarabel 0.11.1
//! allocates exactly one block per `solve()`, inside its own timers (`SubTimersMap`: the
//! "IP iteration" timer's map of sub-timers is dropped and re-created every solve). This test
//! pins that figure, so that a clarabel that stops allocating, or a change of ours that
//! starts, is noticed.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use centroidal::{ContactProblem, GrfQp, QpSettings, QpStatus};
use nalgebra::{Matrix3, Vector3};
use spatial::Force;

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards every call to `System`; the counter does not touch the memory.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// Allocations per solve made by clarabel 0.11.1 itself (see the module docs).
const CLARABEL_ALLOCATIONS_PER_SOLVE: usize = 1;

#[test]
fn a_reused_solve_allocates_only_clarabels_timer() {
    let mut qp = GrfQp::new(QpSettings::default()).unwrap();
    let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)].map(|(x, y)| Vector3::new(x, y, -0.657));
    let mut p = ContactProblem {
        wrench: Force::new(Vector3::new(50.0, -20.0, 2000.0), Vector3::new(5.0, -3.0, 1.0)),
        com: Vector3::zeros(),
        feet,
        stance: [true, false, false, true],
        frame: Matrix3::identity(),
    };
    for stance in [[true, false, false, true], [false, true, true, false], [true; 4]] {
        p.stance = stance;
        qp.solve(&p); // warm-up of this pattern
        let before = allocations();
        let status = qp.solve(&p).status;
        let used = allocations() - before;
        assert_eq!(status, QpStatus::Solved);
        assert_eq!(used, CLARABEL_ALLOCATIONS_PER_SOLVE, "allocations of one solve");
    }
    // The fallback and no-contact paths do not call clarabel and allocate nothing.
    p.wrench.linear.x = f64::NAN;
    let before = allocations();
    qp.solve(&p);
    p.stance = [false; 4];
    qp.solve(&p);
    assert_eq!(allocations() - before, 0);
}
