//! Helpers shared by the tests: a joint PD that holds a posture (computed here, not a
//! controller crate), and small scenario builders.

#![allow(dead_code)]

use sim::{Plant, Scenario};

/// PD gains that hold the vehicle's standing posture under its own weight and a 60 kg load.
pub const KP: f64 = 2000.0;
pub const KD: f64 = 50.0;

/// Joint torques `kp (q_ref - q) - kd qd` from what the plant's sensor gives.
pub fn pd(plant: &Plant, posture: &[f64], kp: f64, kd: f64) -> Vec<f64> {
    let obs = plant.observe();
    let (q0, v0) = (obs.q.len() - posture.len(), obs.v.len() - posture.len());
    posture
        .iter()
        .enumerate()
        .map(|(k, target)| kp * (target - obs.q[q0 + k]) - kd * obs.v[v0 + k])
        .collect()
}

/// Runs `seconds` of the plant with the standing PD.
pub fn hold(plant: &mut Plant, posture: &[f64], seconds: f64) {
    let ticks = (seconds / plant.control_period()).round() as usize;
    for _ in 0..ticks {
        let tau = pd(plant, posture, KP, KD);
        plant.step(&tau).unwrap();
    }
}

/// The default scenario (the vehicle standing on flat ground) with these changes.
pub fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}
