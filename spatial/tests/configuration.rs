//! Random configurations stay inside the model's limits and on the configuration manifold.

use rand::SeedableRng;
use rand::rngs::SmallRng;
use spatial::urdf::{self, Root};

#[test]
fn random_configurations_respect_limits_and_unit_norms() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../oracle-tests/urdf");
    let mut rng = SmallRng::seed_from_u64(7);
    let mut checked = 0;
    for name in ["zoo", "panda", "ur5", "solo12", "anymal_c"] {
        let model = urdf::from_path(format!("{dir}/{name}.urdf"), Root::FreeFlyer).unwrap();
        let (lower, upper) = (model.lower_position_limit(), model.upper_position_limit());
        let mut q = vec![0.0; model.nq()];
        for _ in 0..200 {
            spatial::random_configuration(&model, &mut rng, &mut q).unwrap();
            for (k, x) in q.iter().enumerate() {
                // Unbounded coordinates (the free-flyer translation) are drawn in [-1, 1].
                let bounded = lower[k].is_finite() && upper[k].is_finite();
                let (lo, hi) = if bounded { (lower[k], upper[k]) } else { (-1.0, 1.0) };
                assert!((lo..=hi).contains(x), "{name}: q[{k}] = {x} outside [{lo}, {hi}]");
            }
            // Unit quaternion and (cos, sin) pairs: every algorithm accepts the result.
            spatial::forward_kinematics(&model, &mut spatial::Data::new(&model), &q).unwrap();
            assert!((q[3..7].iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
            checked += 1;
        }
    }
    assert_eq!(checked, 1000);
}
