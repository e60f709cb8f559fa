//! The settle-time computation and the bridging of the load's bounces, on synthetic traces.

use closed_loop::Sample;
use closed_loop::metrics::bridge_bounces;
use closed_loop::metrics::settle_times;

/// A trace at 1 kHz over `[0, end]` with the estimate and the true mass given by functions of
/// time.
fn trace(end: f64, est: impl Fn(f64) -> f64, truth: impl Fn(f64) -> f64) -> Vec<Sample> {
    (0..=(end * 1000.0).round() as usize)
        .map(|k| {
            let t = k as f64 * 1e-3;
            Sample { t, mass_est: est(t), mass_true: truth(t), ..Sample::default() }
        })
        .collect()
}

fn close(a: Option<f64>, b: f64) -> bool {
    a.is_some_and(|a| (a - b).abs() < 1.5e-3)
}

#[test]
fn an_estimate_converging_exponentially_settles_when_it_enters_the_band_for_good() {
    // True mass steps from 210 to 270 kg at 5 s; the estimate follows with a 0.5 s time
    // constant: it is within 10 % (27 kg) once 60 exp(-(t - 5) / 0.5) <= 27, at 5 + 0.5 ln(60/27).
    let truth = |t: f64| if t < 5.0 { 210.0 } else { 270.0 };
    let est = |t: f64| if t < 5.0 { 210.0 } else { 270.0 - 60.0 * (-(t - 5.0) / 0.5).exp() };
    let s = settle_times(&trace(10.0, est, truth), &[5.0]);
    assert!(close(s[0], 0.5 * (60.0f64 / 27.0).ln()), "{s:?}");
}

#[test]
fn an_estimate_already_in_the_band_settles_at_once() {
    let s = settle_times(&trace(4.0, |_| 200.0, |_| 210.0), &[1.0]);
    assert_eq!(s, vec![Some(0.0)]);
}

#[test]
fn an_estimate_that_never_gets_within_10_percent_has_no_settle_time() {
    // VMC's fixed 210 kg against 270 kg: 22 % off for the whole window.
    let s = settle_times(&trace(8.0, |_| 210.0, |t| if t < 5.0 { 210.0 } else { 270.0 }), &[5.0]);
    assert_eq!(s, vec![None]);
}

#[test]
fn leaving_the_band_and_coming_back_counts_from_the_last_return() {
    // In the band at 5.2 s, out again 5.6-5.9 s (an overshoot), in for good from 5.9 s.
    let est = |t: f64| {
        if t < 5.2 {
            210.0
        } else if (5.6..5.9).contains(&t) {
            310.0
        } else {
            265.0
        }
    };
    let s = settle_times(&trace(8.0, est, |t| if t < 5.0 { 210.0 } else { 270.0 }), &[5.0]);
    assert!(close(s[0], 0.9), "{s:?}");
}

#[test]
fn each_change_is_judged_up_to_the_next_one() {
    // The load from 5 to 8 s: the estimate settles 0.3 s after the landing and 0.4 s after the
    // lift-off; what happens after 8 s does not count for the landing.
    let truth = |t: f64| if (5.0..8.0).contains(&t) { 270.0 } else { 210.0 };
    let est = |t: f64| {
        if t < 5.3 {
            210.0
        } else if t < 8.4 {
            268.0
        } else {
            212.0
        }
    };
    let s = settle_times(&trace(12.0, est, truth), &[5.0, 8.0]);
    assert!(close(s[0], 0.3) && close(s[1], 0.4), "{s:?}");
}

#[test]
fn an_estimate_out_of_the_band_at_the_end_has_not_settled() {
    let est = |t: f64| if t < 11.9 { 270.0 } else { 200.0 };
    let s = settle_times(&trace(12.0, est, |_| 270.0), &[5.0]);
    assert_eq!(s, vec![None]);
}

#[test]
fn a_change_after_the_trace_ends_has_no_settle_time() {
    let s = settle_times(&trace(2.0, |_| 210.0, |_| 210.0), &[5.0]);
    assert_eq!(s, vec![None]);
}

#[test]
fn short_bounces_of_the_load_are_bridged_and_long_ones_are_not() {
    // The load touches from 1 s, hops off for 0.05 s at 2 s, then leaves for 0.5 s at 3 s.
    let mut t = trace(4.0, |_| 210.0, |_| 210.0);
    for s in &mut t {
        s.load_on = s.t >= 1.0 && !(2.0..2.05).contains(&s.t) && !(3.0..3.5).contains(&s.t);
        s.load_mass = 60.0;
        s.resting = s.load_on;
        s.mass_true = 210.0 + if s.load_on { 60.0 } else { 0.0 };
    }
    bridge_bounces(&mut t, 210.0);
    let at = |time: f64| t.iter().find(|s| (s.t - time).abs() < 1e-9).unwrap();
    assert_eq!((at(0.5).mass_true, at(0.5).resting), (210.0, false), "before it lands");
    assert_eq!((at(2.02).mass_true, at(2.02).resting), (270.0, true), "a 0.05 s hop is bridged");
    assert!(!at(2.02).load_on, "the raw contact flag is kept");
    assert_eq!((at(3.2).mass_true, at(3.2).resting), (210.0, false), "a 0.5 s gap is not a bounce");
}
