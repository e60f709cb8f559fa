//! Writes the MJCF of a scenario's robot (default: the vehicle standing on flat ground), with
//! the 60 kg load resting on the torso if asked: the files in sim/mujoco/.
//!
//! ```text
//! cargo run -p sim --example export_mjcf [-- --load] [-- scenario.json] > vehicle.xml
//! ```

use sim::{Scenario, mjcf};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let with_load = args.iter().any(|a| a == "--load");
    let scenario = match args.iter().find(|a| !a.starts_with("--")) {
        Some(path) => Scenario::from_json(&std::fs::read_to_string(path)?)?,
        None => Scenario::default(),
    };
    let model = scenario.model.load()?;
    let description = scenario.model.description()?;
    let load = match (with_load, &description) {
        (false, _) => None,
        (true, Some(robot)) => Some(mjcf::resting_load(robot)),
        (true, None) => return Err("--load needs a described robot (its top face)".into()),
    };
    print!("{}", mjcf::to_mjcf(&model, &scenario, load.as_ref())?);
    Ok(())
}
