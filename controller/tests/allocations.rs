//! A control tick allocates nothing after construction, for both controllers, through
//! standing, starting, trotting, a foot out of contact and stopping. The counter is per
//! thread, so other tests of this binary cannot disturb it.

mod support;

use alloc_count::{CountingAllocator, count};
use controller::{Command, ControllerKind, Terrain};
use support::{trotting_command, trotting_state, vehicle_controller};

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

#[test]
fn a_tick_allocates_nothing() {
    for kind in [ControllerKind::CentroidalSmc, ControllerKind::Vmc] {
        let mut c = vehicle_controller(kind);
        let stand = Command::standing(0.687);
        let trot = trotting_command(0.687);
        // Standing, starting, trotting through both pairs, a foot out of contact, stopping.
        let (mut worst, mut solves) = (0, 0);
        for k in 0..600 {
            let t = k as f64 * 0.002;
            let mut s = trotting_state(t, Terrain { height: 0.0, slope: 0.02, roughness: 0.0 });
            if k % 7 == 0 {
                s.contacts = Some([true, k % 2 == 0, true, true]);
            }
            let command = if (100..500).contains(&k) { &trot } else { &stand };
            let (result, used) = count(|| c.tick(&s, command).map(|o| o.diagnostics.qp_iterations));
            solves += usize::from(result.unwrap() > 0);
            worst = worst.max(used);
        }
        assert_eq!(worst, 0, "{kind:?}: the worst tick made {worst} allocation(s)");
        // CD+SMC solved its QP on every tick (VMC has none), so the solves were measured too.
        let expected_solves = if kind == ControllerKind::CentroidalSmc { 600 } else { 0 };
        assert_eq!(solves, expected_solves, "{kind:?}: ticks with a QP solve");
    }
}
