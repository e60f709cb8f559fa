//! The dynamics kernels timed in WebAssembly, natively: the states' generator and every kernel.

use rand::RngCore;
use trot_wasm::kernels::{KERNELS, KernelBench, SplitMix64};

const VEHICLE: &str = include_str!("../../models/vehicle.urdf");

#[test]
fn splitmix64_gives_its_reference_sequence() {
    // The first outputs for seed 1234567 (Vigna's splitmix64.c).
    let mut rng = SplitMix64(1234567);
    let first: Vec<u64> = (0..3).map(|_| rng.next_u64()).collect();
    assert_eq!(first, [6457827717110365317, 3203168211198807973, 9817491932198370423]);
}

#[test]
fn every_kernel_runs_and_the_states_do_not_depend_on_the_run() {
    let mut a = KernelBench::new(VEHICLE, 7).unwrap();
    let mut b = KernelBench::new(VEHICLE, 7).unwrap();
    for kernel in KERNELS {
        let (x, y) = (a.run(kernel, 70).unwrap(), b.run(kernel, 70).unwrap());
        assert!(x.is_finite() && x == y, "{kernel}: {x} vs {y}");
    }
    assert!(a.run("fft", 1).unwrap_err().contains("unknown kernel 'fft'"));
}
