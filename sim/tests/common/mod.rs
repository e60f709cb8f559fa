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

/// The standing posture of the plant's robot, its description's (joints in model order).
pub fn standing(plant: &Plant) -> Vec<f64> {
    let description = plant.description().expect("a described robot");
    description.standing_configuration(plant.model()).expect("the description fits")[7..].to_vec()
}

/// The paper's vehicle's standing posture (its description's, joints in model order).
pub fn vehicle_standing() -> Vec<f64> {
    let vehicle = sim::models::Description::builtin("vehicle").unwrap();
    vehicle.standing_configuration(&vehicle.model().unwrap()).unwrap()[7..].to_vec()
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

/// The stomping posture at the plant's time: every 0.5 s, FL and RR fold (knee by 0.8 rad, hip
/// by 0.4) over 0.25 s from `standing` and are driven back down onto the ground.
pub fn stomp(plant: &Plant, standing: &[f64]) -> Vec<f64> {
    let phase = (plant.time() % 0.5 / 0.25 * std::f64::consts::PI).sin().max(0.0);
    let mut target = standing.to_vec();
    for leg in [0, 3] {
        target[3 * leg + 1] += 0.4 * phase;
        target[3 * leg + 2] -= 0.8 * phase;
    }
    target
}
