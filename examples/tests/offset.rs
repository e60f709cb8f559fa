//! A load off the torso's centre, identified: the paper's vehicle trots at 0.4 m/s and a 40 kg
//! load lands 0.15 m forward of the top face's centre at 3 s. From 3 s after the landing the
//! torso stays level (|roll| and |pitch| at most 0.05 rad) and the identified offset of the
//! centre of mass of the torso and its load is within 0.03 m of the truth, on the plant's
//! state and on the robot's own estimate.
//!
//! Release only: `cargo test --release -p trot --test offset -- --nocapture`.

use trot::run::{Ending, run};
use trot::spec::{Load, RunSpec, StateSource};

#[test]
#[cfg_attr(debug_assertions, ignore = "release only: cargo test --release -p trot --test offset")]
fn a_load_forward_of_the_centre_is_identified_and_the_torso_kept_level() {
    let landing = 3.0;
    for estimator in [StateSource::Truth, StateSource::Estimator] {
        let spec = RunSpec {
            name: "offset".into(),
            vx: 0.4,
            vy: 0.0,
            loads: vec![Load { mass: 40.0, t0: landing, t1: 100.0, offset: [0.15, 0.0] }],
            duration: 12.0,
            estimator,
            ..RunSpec::default()
        };
        spec.validate().unwrap_or_else(|e| panic!("{e}"));
        let r = run(&spec, |_| {}).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.ending, Ending::Completed, "{estimator:?}");
        let after: Vec<_> = r.trace.iter().filter(|s| s.t >= landing + 3.0).collect();
        let worst = |f: &dyn Fn(&closed_loop::Sample) -> f64| {
            after.iter().map(|s| f(s).abs()).fold(0.0, f64::max)
        };
        let roll = worst(&|s| s.roll);
        let pitch = worst(&|s| s.pitch);
        let error = worst(&|s| {
            (s.com_offset_est[0] - s.com_offset_true[0])
                .hypot(s.com_offset_est[1] - s.com_offset_true[1])
        });
        let last = after.last().unwrap();
        println!(
            "{}: |roll| {roll:.4} rad, |pitch| {pitch:.4} rad, offset {:.3}, {:.3} m for {:.3}, {:.3} (worst error {:.1} mm)",
            estimator.name(),
            last.com_offset_est[0],
            last.com_offset_est[1],
            last.com_offset_true[0],
            last.com_offset_true[1],
            1e3 * error
        );
        assert!(
            last.com_offset_true[0] > 0.02,
            "the load rests forward: {:?}",
            last.com_offset_true
        );
        // Identified, not merely near a small truth: the estimate is most of the way there.
        let share = last.com_offset_est[0] / last.com_offset_true[0];
        assert!(share > 0.5, "the estimate is {share} of the offset forward");
        assert!(roll <= 0.05 && pitch <= 0.05, "roll {roll}, pitch {pitch}");
        assert!(error <= 0.03, "the offset is {error} m off");
    }
}
