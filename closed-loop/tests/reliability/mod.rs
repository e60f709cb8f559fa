//! The paper's vehicle in the loop ([`Rig`]) for the fault tests (`tests/faults.rs`) and the
//! soak (`tests/soak.rs`, `examples/soak.rs`): the operator's command, a [`Sample`] of the
//! true state after each control period, and the process's resident memory. The rest is the
//! [`Rig`]'s: the state the controller is given (contact flags included, the terrain as the
//! robot estimates it from its footholds), the plant's step and the one fall rule.

#![allow(dead_code)]

pub mod soak;

use closed_loop::controller::{Command, ControllerKind, Gait, Output, Terrain};
use closed_loop::models::Description;
use closed_loop::sim::Scenario;
use closed_loop::{Asked, Rig, Sample, Stop};

/// The paper's vehicle in the loop with CD+SMC, and the command the operator gives.
pub struct ClosedLoop {
    pub rig: Rig,
    pub command: Command,
    /// Hide the slope from the controller: it is given level ground at the height below its
    /// torso instead of the [`Rig`]'s estimate (an unseen ramp).
    pub level_terrain: bool,
    /// The true state after the last control period.
    pub sample: Sample,
    /// Heap allocations made taking the samples, with `alloc_count`'s allocator installed
    /// (sim's `Plant::load` copies the load's state into a new `LoadState`): the measurement's,
    /// not the loop's.
    pub sample_allocations: u64,
}

/// The paper's vehicle.
pub fn vehicle() -> Description {
    Description::builtin("vehicle").expect("the built-in vehicle loads")
}

impl ClosedLoop {
    /// The paper's vehicle on the plant of `scenario`, standing.
    pub fn new(scenario: Scenario) -> Self {
        Self::with_robot(&vehicle(), scenario)
    }

    /// `robot` on the plant of `scenario` under CD+SMC with the parameters
    /// `Params::for_robot` gives it, given the contact flags, standing at its height.
    pub fn with_robot(robot: &Description, scenario: Scenario) -> Self {
        let rig = Rig::new(robot, scenario, ControllerKind::CentroidalSmc, None, true)
            .expect("the rig builds");
        let command = Command::standing(robot.standing_height);
        let sample = rig.sample(&Asked { height: command.height, ..Asked::default() });
        Self { rig, command, level_terrain: false, sample, sample_allocations: 0 }
    }

    /// A trot command at these speeds and the robot's standing height.
    pub fn trot(&self, forward: f64, lateral: f64) -> Command {
        Command {
            forward_speed: forward,
            lateral_speed: lateral,
            gait: Gait::Trot,
            ..Command::standing(self.rig.robot().standing_height)
        }
    }

    /// One control period under `self.command`; [`ClosedLoop::sample`] is then the state after
    /// it (after a fall too).
    pub fn tick(&mut self) -> Result<Output, Stop> {
        let mut state = self.rig.state()?;
        if self.level_terrain {
            let q = self.rig.plant().q();
            let height = self.rig.plant().terrain().height_at(q[0], q[1]);
            state.terrain = Terrain { height, slope: 0.0, roughness: 0.0 };
        }
        let out = self.rig.control(&state, &self.command)?;
        let stepped = self.rig.step(&out.torques);
        let c = &self.command;
        let asked = Asked {
            height: c.height,
            speed: (c.forward_speed, c.lateral_speed),
            yaw_rate: c.yaw_rate,
            mass_estimate: out.diagnostics.mass_estimate,
            saturated: out.diagnostics.saturated,
            com_offset: out.diagnostics.com_offset,
        };
        let (sample, allocations) = alloc_count::count(|| self.rig.sample(&asked));
        self.sample = sample;
        self.sample_allocations += allocations as u64;
        stepped.map(|()| out)
    }

    /// The simulated time (s).
    pub fn time(&self) -> f64 {
        self.rig.plant().time()
    }
}

/// The tilt of `s`'s torso from upright: the angle between its z axis and the world's (rad).
/// For roll-pitch-yaw `Rz Ry Rx` the z axis's vertical component is `cos(roll) cos(pitch)`.
pub fn tilt(s: &Sample) -> f64 {
    (s.roll.cos() * s.pitch.cos()).clamp(-1.0, 1.0).acos()
}

/// Resident memory of this process (bytes), from /proc/self/statm; `None` where there is none.
pub fn resident_bytes() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}
