//! A block on an inclined plane: it sticks when tan(theta) < mu, and slides with acceleration
//! g (sin theta - mu cos theta) otherwise. The block is a tiny URDF box on a free-flyer, its
//! eight corners the contact points.

mod common;

use sim::{Plant, Scenario};

const THETA: f64 = 0.35; // 20 degrees: tan = 0.365
const G: f64 = 9.81;

/// A 10 kg, 0.4 x 0.3 x 0.1 m box resting on the incline, with friction `mu`.
fn block(mu: f64) -> Plant {
    let urdf = r#"<robot name="block"><link name="block">
        <inertial><mass value="10"/><inertia ixx="0.0833" iyy="0.1417" izz="0.2083" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><geometry><box size="0.4 0.3 0.1"/></geometry></collision></link></robot>"#;
    // The centre sits h / (2 cos theta) above the surface point below it; 0.1 mm of clearance.
    let height = 0.05 / THETA.cos() + 1e-4;
    let json = serde_json::json!({
        "model": {"robot": {"urdf": {"text": urdf}}},
        "terrain": {"type": "incline", "angle": THETA},
        "contact": {"ground": {"friction": mu}},
        "initial": {"base_height": height, "base_rpy": [0.0, -THETA, 0.0]},
    });
    Plant::new(&Scenario::from_json(&json.to_string()).unwrap()).unwrap()
}

/// Runs `seconds` and returns the box's speed along the slope, downhill positive (m/s).
fn run(plant: &mut Plant, seconds: f64) -> f64 {
    for _ in 0..(seconds / plant.control_period()).round() as usize {
        plant.step(&[]).unwrap();
    }
    -plant.v()[0] // the box's x axis points uphill
}

#[test]
fn a_block_slides_down_a_slope_steeper_than_its_friction_angle_at_the_coulomb_rate() {
    let mu = 0.2;
    let mut plant = block(mu);
    let v1 = run(&mut plant, 0.5);
    let v2 = run(&mut plant, 1.0);
    let measured = v2 - v1;
    let predicted = G * (THETA.sin() - mu * THETA.cos());
    println!(
        "mu = {mu}, theta = {THETA} rad: acceleration {measured:.5} m/s^2, predicted g (sin - mu cos) = {predicted:.5} m/s^2 (relative error {:+.2e})",
        measured / predicted - 1.0
    );
    // While it slides the friction force sits on the cone; only the decaying normal bounce of
    // the landing remains.
    assert!((measured / predicted - 1.0).abs() < 1e-3);
}

#[test]
fn a_block_sticks_on_a_slope_gentler_than_its_friction_angle() {
    let mu = 0.5;
    let mut plant = block(mu);
    // The landing rocks it for about a second, with micro-slips of the lighter uphill
    // corners (they carry 0.445 of their normal force as friction, near the cap).
    run(&mut plant, 1.5);
    let x0 = plant.q()[0];
    let speed = run(&mut plant, 2.0).abs();
    let creep = (plant.q()[0] - x0).abs();
    println!(
        "mu = {mu} > tan(theta) = {:.3}: over 2 s after settling it moved {creep:.2e} m, speed {speed:.2e} m/s (at mu = 0.2 it would slide 3 m)",
        THETA.tan()
    );
    // The stick springs hold it: it does not creep.
    assert!(creep < 1e-9 && speed < 1e-9);
}
