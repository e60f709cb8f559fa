//! Zero gravity, no contact, random joint torques: joint torques are internal, so the
//! centroidal momentum (linear, and angular about the centre of mass) is conserved exactly in
//! continuous time. Semi-implicit Euler keeps it to O(dt): the drift must halve with the step.

mod common;

use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use sim::Plant;

/// Largest drift of the linear (kg m/s) and angular (kg m^2/s) centroidal momentum over 1 s,
/// their initial sizes, and the fastest joint rate met (rad/s), at `substeps` per 1 ms
/// control period.
fn drift(substeps: usize) -> (f64, f64, f64, f64, f64) {
    let scenario = common::scenario(&format!(
        r#"{{"gravity": [0, 0, 0], "terrain": {{"type": "none"}}, "integration": {{"substeps": {substeps}}},
            "initial": {{"base_velocity": [0.3, -0.2, 0.1, 0.5, -1.0, 0.8]}}}}"#
    ));
    let mut plant = Plant::new(&scenario).unwrap();
    let model = plant.model().clone();
    let mut data = spatial::Data::new(&model);
    let mut momentum = |plant: &Plant| {
        spatial::ccrba(&model, &mut data, plant.q(), plant.v()).unwrap();
        *data.centroidal_momentum()
    };
    let h0 = momentum(&plant);
    let mut rng = SmallRng::seed_from_u64(7);
    let mut tau = vec![0.0; 12];
    let (mut linear, mut angular, mut rate) = (0.0f64, 0.0f64, 0.0f64);
    for tick in 0..1000 {
        if tick % 10 == 0 {
            tau.iter_mut().for_each(|t| *t = rng.random_range(-15.0..15.0));
        }
        plant.step(&tau).unwrap();
        let h = momentum(&plant);
        linear = linear.max((h.linear - h0.linear).norm());
        angular = angular.max((h.angular - h0.angular).norm());
        rate = plant.v()[6..].iter().fold(rate, |r, w| r.max(w.abs()));
    }
    (linear, angular, h0.linear.norm(), h0.angular.norm(), rate)
}

#[test]
fn centroidal_momentum_is_conserved_to_first_order_in_the_step() {
    let coarse = drift(2);
    let fine = drift(4);
    println!(
        "1 s of random joint torques (|tau| < 15 N m, joints up to {:.1} rad/s) in zero gravity; |h0| = {:.2} kg m/s, {:.2} kg m^2/s",
        coarse.4, coarse.2, coarse.3
    );
    println!(
        "  dt = 0.5 ms:  linear drift {:.3e} kg m/s, angular drift {:.3e} kg m^2/s",
        coarse.0, coarse.1
    );
    println!(
        "  dt = 0.25 ms: linear drift {:.3e} kg m/s, angular drift {:.3e} kg m^2/s",
        fine.0, fine.1
    );
    println!("  ratios {:.3}, {:.3} (first order: 0.5)", fine.0 / coarse.0, fine.1 / coarse.1);
    for (c, f) in [(coarse.0, fine.0), (coarse.1, fine.1)] {
        assert!((0.4..0.6).contains(&(f / c)), "{c} -> {f}");
    }
    // The per-step error is dt^2 times the rate of change of the legs' momentum terms, which
    // grows with the cube of the joint rates; at 0.5 ms and these rates it stays under 1 % of
    // the momentum.
    assert!(coarse.0 < 1e-2 * coarse.2 && coarse.1 < 1e-2 * coarse.3, "{coarse:?}");
}
