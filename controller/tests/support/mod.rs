//! A state of the paper's vehicle for the tests and benchmarks that drive the controller open
//! loop (no plant): `allocations.rs` and `benches/tick.rs`.

use controller::{RobotState, Terrain};
use nalgebra::{UnitQuaternion, Vector3};

/// The vehicle trotting at about (0.8, -0.2) m/s at `time`, a little off its nominal posture
/// and moving in every joint, on `terrain`.
pub fn trotting_state(time: f64, terrain: Terrain) -> RobotState {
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
        terrain,
    }
}
