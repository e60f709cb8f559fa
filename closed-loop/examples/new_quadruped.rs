//! A quadruped this project has never seen, from its URDF alone: described, given a load of
//! 30 % of its mass at 2 s, trotted at 0.3 m/s for 6 s.
//!
//! ```text
//! cargo run --release -p closed-loop --example new_quadruped -- path/to/robot.urdf
//! ```

use closed_loop::controller::{Command, ControllerKind, Gait};
use closed_loop::models::{Description, UrdfSource};
use closed_loop::{Asked, Rig, loads, sim};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("give the path of a quadruped's URDF")?;
    let robot = Description::derive("robot", UrdfSource::Path(path))?;
    let mass = robot.model()?.total_mass();
    let load = loads::Load { mass: 0.3 * mass, t0: 2.0, t1: f64::INFINITY, offset: [0.0; 2] };
    let scenario =
        sim::Scenario { events: loads::events(&robot, &[load], 6.0, 9.81), ..Default::default() };
    let mut rig = Rig::new(&robot, scenario, ControllerKind::CentroidalSmc, None, true)?;
    let trot = Command {
        forward_speed: 0.3,
        gait: Gait::Trot,
        ..Command::standing(robot.standing_height)
    };
    while rig.plant().time() < 6.0 {
        let out = rig.tick(&trot)?;
        let s = rig.sample(&Asked::of(&trot, &out));
        if ((s.t * 1e3).round() as u64).is_multiple_of(500) {
            println!(
                "t {:.1} s: height {:.3} m, forward {:.2} m/s, mass {:.1} kg (true {:.1})",
                s.t, s.z, s.vx, s.mass_est, s.mass_true
            );
        }
    }
    Ok(())
}
