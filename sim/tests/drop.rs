//! A drop of the vehicle onto flat ground, its joints held by a PD on the standing posture:
//! it settles with each foot sunk by the depth that the stiffness gives for the share of the
//! weight that statics gives that foot.

mod common;

use sim::{ContactParams, Plant, PointKind};

#[test]
fn a_dropped_vehicle_settles_at_the_penetration_its_weight_and_the_stiffness_predict() {
    // Released 3 cm above the ground; joint damping in the plant (stepped every sub-step) so
    // that the PD's sway dies out.
    let scenario =
        common::scenario(r#"{"initial": {"base_height": 0.717}, "joints": {"damping": 100}}"#);
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let model = plant.model().clone();
    let mut data = spatial::Data::new(&model);
    let weight = model.total_mass() * 9.81;
    let feet: Vec<usize> = plant
        .contact_points()
        .iter()
        .enumerate()
        .filter(|(_, p)| p.kind == PointKind::Sphere)
        .map(|(k, _)| k)
        .collect();
    let (samples, mut depth, mut force, mut com_x, mut foot_x) =
        (500, [0.0; 4], [0.0; 4], 0.0, [0.0; 4]);
    let mut total = 0.0;
    for tick in 0..3500 {
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        plant.step(&tau).unwrap();
        if tick < 3500 - samples {
            continue;
        }
        // Averages over the last half second.
        spatial::forward_kinematics(&model, &mut data, plant.q()).unwrap();
        com_x += spatial::center_of_mass(&model, &mut data, plant.q()).unwrap().x / samples as f64;
        for (k, &i) in feet.iter().enumerate() {
            let p = &plant.contact_points()[i];
            let center = data.joint_placements()[p.joint].act_point(&p.local);
            depth[k] += (p.radius - center.z) / samples as f64;
            foot_x[k] += center.x / samples as f64;
            force[k] += plant.ground_contacts()[i].force.z / samples as f64;
        }
        total += plant.ground_contacts().iter().map(|c| c.force.z).sum::<f64>() / samples as f64;
    }
    // Statics of a body symmetric in y: the front pair and the rear pair share the weight so
    // that their moments about the centre of mass cancel (horizontal foot forces, all at
    // ground level and summing to zero, add no moment).
    let (front, rear) = ((foot_x[0] + foot_x[1]) / 2.0, (foot_x[2] + foot_x[3]) / 2.0);
    let front_share = weight * (com_x - rear) / (2.0 * (front - rear));
    let rear_share = weight / 2.0 - front_share;
    let ground = ContactParams::default();
    println!("weight {weight:.1} N, ground force {total:.1} N; centre of mass at x = {com_x:.4} m");
    let mut worst = 0.0f64;
    for (k, leg) in ["FL", "FR", "RL", "RR"].iter().enumerate() {
        let share = if k < 2 { front_share } else { rear_share };
        let predicted = (share / ground.stiffness).powf(1.0 / ground.exponent);
        let error = (depth[k] - predicted) / predicted;
        worst = worst.max(error.abs());
        println!(
            "  {leg}: statics {share:.1} N (measured {:.1} N) -> predicted {:.4} mm, measured {:.4} mm (relative error {error:+.2e})",
            force[k],
            predicted * 1e3,
            depth[k] * 1e3
        );
    }
    assert!((total - weight).abs() < 1e-3 * weight, "{total} vs {weight}");
    // At rest k d^1.5 = share exactly; what is left is the residual motion.
    assert!(worst < 1e-5, "worst relative error {worst}");
}
