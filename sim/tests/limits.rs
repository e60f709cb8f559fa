//! Joint position limits: a joint driven into its limit stops within the overshoot of the
//! limit's critically damped mode, and a joint inside its limits, or without limits, feels
//! nothing (the step is bit-identical to one with the limits off).

mod common;

use sim::{Plant, Scenario};

/// The vehicle hanging from its torso (no ground), the other joints held by the PD.
fn hanging(limits: bool) -> Plant {
    let json = format!(
        r#"{{"model": {{"fixed_base": true}}, "terrain": {{"type": "none"}}, "joints": {{"position_limits": {limits}}}}}"#
    );
    Plant::new(&common::scenario(&json)).unwrap()
}

/// The inertia the knee (velocity index `dof`) moves at the plant's configuration (kg m^2):
/// `1 / (M^-1)_jj`, the limit's rule for a joint alone beyond its limit.
fn inertia(plant: &Plant, dof: usize) -> f64 {
    let model = plant.model();
    let mut data = spatial::Data::new(model);
    spatial::crba(model, &mut data, plant.q()).unwrap();
    1.0 / spatial::mass_matrix_inverse(model, &mut data).unwrap()[(dof, dof)]
}

/// The FL knee driven at its full effort (500 N m) from the standing posture into its upper
/// limit (0, the straight leg) and into its lower one (-2.6 rad): it arrives at over 100 rad/s
/// and stops within `v0 / (e w) + tau / k`, the overshoot of the critically damped mode
/// (`w = 2 pi / (10 dt)`, `k = I w^2`) plus the torque's static deflection, then rests at
/// that deflection.
#[test]
fn a_knee_driven_into_its_limits_stops_within_the_overshoot_of_the_limit_mode() {
    let w = std::f64::consts::TAU / (10.0 * 5e-4);
    for (torque, limit) in [(500.0, 0.0), (-500.0, -2.6)] {
        let mut plant = hanging(true);
        let standing = common::vehicle_standing();
        let knee = 2; // FL knee, in q after the (fixed) base and in v
        let (mut arrival, mut overshoot, mut k) = (0.0f64, 0.0f64, 0.0);
        for _ in 0..300 {
            let before = plant.v()[knee];
            let mut tau = common::pd(&plant, &standing, common::KP, common::KD);
            tau[knee] = torque;
            plant.step(&tau).unwrap();
            let beyond = (plant.q()[knee] - limit) * torque.signum();
            if beyond > 0.0 && arrival == 0.0 {
                arrival = before.abs();
                k = inertia(&plant, knee) * w * w;
            }
            overshoot = overshoot.max(beyond);
        }
        let resting = (plant.q()[knee] - limit) * torque.signum();
        let (static_deflection, bound) =
            (torque.abs() / k, arrival / (std::f64::consts::E * w) + torque.abs() / k);
        println!(
            "FL knee at {torque} N m into its limit {limit} rad: arrives at {arrival:.1} rad/s, \
             overshoots {:.2} mrad (bound {:.2} mrad), rests {:.2} mrad beyond (tau / k = {:.2} mrad, \
             k = {k:.3e} N m/rad)",
            overshoot * 1e3,
            bound * 1e3,
            resting * 1e3,
            static_deflection * 1e3
        );
        assert!(arrival > 100.0 && overshoot < 1.1 * bound, "{torque} N m");
        assert!(
            (resting / static_deflection - 1.0).abs() < 0.2,
            "{torque} N m: rests at {resting}"
        );
    }
}

/// Standing with a load landing on it, no joint of the vehicle reaches a limit: the run is the
/// one without limits, bit for bit.
#[test]
fn joints_inside_their_limits_feel_nothing() {
    let run = |limits: bool| {
        let scenario = common::scenario(&format!(
            r#"{{"joints": {{"position_limits": {limits}}},
                "events": [{{"type": "load_drop", "time": 0.1, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.05}}]}}"#
        ));
        let mut plant = Plant::new(&scenario).unwrap();
        let standing = common::standing(&plant);
        let mut bits = Vec::new();
        for _ in 0..500 {
            let tau = common::pd(&plant, &standing, common::KP, common::KD);
            plant.step(&tau).unwrap();
            bits.extend(plant.q().iter().chain(plant.v()).map(|x| x.to_bits()));
        }
        bits
    };
    assert_eq!(run(true), run(false));
}

/// A continuous joint has no limits: a pendulum spun through many turns is the same with the
/// limits on and off, bit for bit.
#[test]
fn a_joint_without_limits_feels_nothing() {
    let urdf = r#"<robot name="pendulum"><link name="base"/>
        <joint name="spin" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>
        <link name="arm"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
            <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>"#;
    let run = |limits: bool| {
        let json = serde_json::json!({
            "model": {"robot": {"urdf": {"text": urdf}}, "fixed_base": true},
            "terrain": {"type": "none"},
            "joints": {"position_limits": limits},
            "initial": {"joint_velocities": [30.0]},
        });
        let mut plant = Plant::new(&Scenario::from_json(&json.to_string()).unwrap()).unwrap();
        let mut bits = Vec::new();
        for _ in 0..1000 {
            plant.step(&[0.0]).unwrap();
            bits.extend(plant.q().iter().chain(plant.v()).map(|x| x.to_bits()));
        }
        let turns = plant.q()[1].atan2(plant.q()[0]);
        (bits, turns)
    };
    let (on, off) = (run(true), run(false));
    println!("pendulum spun at 30 rad/s for 1 s: ends at the angle {:.3} rad", on.1);
    assert_eq!(on.0, off.0);
}
