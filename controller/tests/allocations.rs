//! A control tick allocates nothing of its own after construction. The counter is per thread,
//! so other tests of this binary cannot disturb it. The one allocation clarabel 0.11.1 makes
//! inside every solve (in its timers; see centroidal's `qp_allocations` test) is the only
//! one allowed, once per QP solve.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use controller::{Command, Controller, ControllerKind, Params, RobotState, Terrain};
use nalgebra::{UnitQuaternion, Vector3};
use spatial::urdf::{self, Root};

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

/// Allocations clarabel 0.11.1 makes per solve.
const CLARABEL_PER_SOLVE: usize = 1;

/// A trotting vehicle's state at `time`: a little off the nominal posture, moving.
fn state(time: f64) -> RobotState {
    let posture = [0.02, 0.371267, -0.755545];
    RobotState {
        time,
        base_position: Vector3::new(0.8 * time, -0.2 * time, 0.68),
        base_orientation: UnitQuaternion::from_euler_angles(0.01, -0.02, 0.05),
        base_linear_velocity: Vector3::new(0.7, -0.15, 0.01),
        base_angular_velocity: Vector3::new(0.05, -0.1, 0.02),
        joint_positions: std::array::from_fn(|i| posture[i % 3] + 0.01 * i as f64),
        joint_velocities: std::array::from_fn(|i| 0.1 * (i as f64 - 6.0)),
        contacts: None,
        terrain: Terrain { height: 0.0, slope: 0.02 },
    }
}

#[test]
fn a_tick_allocates_nothing_but_clarabels_timer() {
    let model = urdf::from_str(include_str!("../../models/vehicle.urdf"), Root::FreeFlyer).unwrap();
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        let mut c = Controller::new(model.clone(), Params::default(), kind).unwrap();
        let expected = if kind == ControllerKind::CentroidalSmc { CLARABEL_PER_SOLVE } else { 0 };
        let trot = Command { forward_speed: 0.8, lateral_speed: -0.2, yaw_rate: 0.1, trot: true, ..Command::default() };
        let stand = Command::default();
        // Standing, starting, trotting through both pairs, a foot out of contact, stopping.
        let mut worst = 0;
        for k in 0..600 {
            let t = k as f64 * 0.002;
            let mut s = state(t);
            if k % 7 == 0 {
                s.contacts = Some([true, k % 2 == 0, true, true]);
            }
            let command = if (100..500).contains(&k) { &trot } else { &stand };
            let before = allocations();
            let result = c.tick(&s, command).map(|o| o.diagnostics.qp_iterations);
            let used = allocations() - before;
            result.unwrap();
            worst = worst.max(used);
        }
        assert_eq!(worst, expected, "{kind:?}: at most {expected} allocation(s) a tick, saw {worst}");
    }
}
