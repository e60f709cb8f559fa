//! The paper's vehicle and a state of it for the tests and benchmarks that drive the controller
//! open loop (no plant): `allocations.rs`, `robots.rs` and `benches/tick.rs`.

use controller::models::Description;
use controller::{Command, Controller, ControllerKind, Gait, Params, RobotState, Terrain};
use nalgebra::{UnitQuaternion, Vector3};

/// A controller of `kind` for the paper's vehicle (the built-in description), with the
/// parameters its description gives.
pub fn vehicle_controller(kind: ControllerKind) -> Controller {
    let robot = Description::builtin("vehicle").unwrap();
    let params = Params::for_robot(&robot, &robot.model().unwrap()).unwrap();
    Controller::new(&robot, params, kind).unwrap()
}

/// Trotting at (0.8, -0.2) m/s and turning at 0.1 rad/s, `height` m high: the command of
/// [`trotting_state`].
pub fn trotting_command(height: f64) -> Command {
    Command {
        forward_speed: 0.8,
        lateral_speed: -0.2,
        yaw_rate: 0.1,
        gait: Gait::Trot,
        ..Command::standing(height)
    }
}

/// The vehicle trotting at about (0.8, -0.2) m/s at `time`, a little off its nominal posture
/// and moving in every joint, on `terrain`. Joint arrays in the vehicle's model order (FL, FR,
/// RL, RR, each hip roll, hip pitch, knee).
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
