//! `trot robots`: the built-in robots in a table.

use std::fmt::Write;

use controller::Params;
use controller::models::{BUILTIN, Description};

/// The table of the built-in robots: name, mass, standing height, each leg's first joint
/// (FL, FR, RL, RR) and the gait period their parameters take.
pub fn table() -> Result<String, Box<dyn std::error::Error>> {
    let mut out = String::from(
        "| robot | mass (kg) | standing height (m) | legs (FL, FR, RL, RR: first joint) | gait period (s) |\n\
         |---|---:|---:|---|---:|\n",
    );
    for name in BUILTIN {
        let robot = Description::builtin(name)?;
        let model = robot.model()?;
        let params = Params::for_robot(&robot, &model)?;
        let legs: Vec<&str> = robot.legs.iter().map(|l| l.joints[0].as_str()).collect();
        writeln!(
            out,
            "| {name} | {:.2} | {:.3} | {} | {:.3} |",
            model.total_mass(),
            robot.standing_height,
            legs.join(", "),
            params.gait.period
        )?;
    }
    Ok(out)
}
