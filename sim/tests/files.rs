//! The committed data files: the embedded vehicle is the workspace's, the paper's scenarios
//! load, and the MJCF exports in sim/mujoco/ are what the exporter writes today.

use sim::{Plant, Scenario, mjcf};

const DIR: &str = env!("CARGO_MANIFEST_DIR");

#[test]
fn the_paper_scenarios_load_and_survive_a_json_round_trip() {
    for name in ["paper_flat", "paper_slope"] {
        let text = std::fs::read_to_string(format!("{DIR}/scenarios/{name}.json")).unwrap();
        let scenario = Scenario::from_json(&text).unwrap();
        assert_eq!(Scenario::from_json(&scenario.to_json()).unwrap(), scenario);
        let mut plant = Plant::new(&scenario).unwrap();
        for _ in 0..10 {
            plant.step(&[0.0; 12]).unwrap();
        }
        println!("{name}: {} events, terrain {:?}", scenario.events.len(), scenario.terrain);
    }
}

#[test]
fn the_committed_mjcf_files_are_current() {
    // Regenerate with: cargo run -p sim --example export_mjcf [-- --load] > sim/mujoco/vehicle[_load].xml
    let scenario = Scenario::default();
    let model = scenario.model.load().unwrap();
    let vehicle = scenario.model.description().unwrap().unwrap();
    let resting = mjcf::resting_load(&vehicle);
    for (file, load) in [("vehicle.xml", None), ("vehicle_load.xml", Some(resting))] {
        let committed = std::fs::read_to_string(format!("{DIR}/mujoco/{file}")).unwrap();
        assert_eq!(
            committed,
            mjcf::to_mjcf(&model, &scenario, load.as_ref()).unwrap(),
            "sim/mujoco/{file} is stale"
        );
    }
}
