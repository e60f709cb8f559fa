//! The soak: the paper's vehicle trots for a long simulated time under CD+SMC (the parameters
//! `Params::for_robot` gives it) while loads of 0 to 80 kg land on it and leave, pushes hit
//! it and the command changes, all drawn from one seed, and the run reports falls, the largest
//! height error, the largest mass-estimate error once settled, and whether memory stays flat
//! (resident pages from /proc/self/statm, and the live heap bytes and allocations of
//! `alloc_count` when the binary installs its `CountingAllocator`).
//!
//! The schedule, per seed:
//! - loads: after 4 to 10 s without one, a box sized to the torso's top face (0.6 x 0.3 x
//!   0.2 m on the vehicle, [`loads::drop_now`]) and a mass uniform in (0, 80] kg is dropped
//!   from 2 to 20 cm above the torso; it stays 6 to 15 s, then is lifted off
//!   ([`loads::lift_now`]);
//! - pushes: every 5 to 15 s, a horizontal force of 100 to 500 N in a random direction for 0.1
//!   to 0.3 s at the torso's origin (at most 150 N s);
//! - commands: every 4 to 12 s, trotting with probability 0.85 at a forward speed uniform in
//!   [-0.5, 1.0] m/s, lateral in [-0.3, 0.3] m/s, yaw rate in [-0.3, 0.3] rad/s, at the
//!   vehicle's standing height; else standing, with such speeds asked all the same.
//!
//! A fall (the one fall rule, [`closed_loop::fall`]) or the plant diverging is counted with
//! the load and the command at the time, and the run starts again standing, with the rest of
//! the schedule. Heights are [`closed_loop::Sample::z`], speeds its `vx` and `vy` in the
//! terrain-heading frame.
//!
//! To chase a fall: `SOAK_TRACE=T0,T1` prints the schedule (`PLAN` lines) and the state every
//! 10 ms of simulated time between T0 and T1 s (`TRACE` lines: height, tilt, heading
//! velocity, command, gait, stance feet, mass estimate, saturation, normal forces, load).

use std::time::{Duration, Instant};

use closed_loop::controller::{Command, Gait};
use closed_loop::loads;
use closed_loop::metrics::BOUNCE;
use closed_loop::sim::{Event, Push, Scenario};

use super::{ClosedLoop, resident_bytes, tilt, vehicle};

/// SplitMix64: the soak's own seeded generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The load on the torso over [drop, removal).
#[derive(Clone, Copy, Debug)]
struct LoadWindow {
    drop: f64,
    removal: f64,
    mass: f64,
}

/// The whole schedule of a soak.
struct Schedule {
    loads: Vec<LoadWindow>,
    events: Vec<Event>,
    /// (time, command), in time order.
    commands: Vec<(f64, Command)>,
}

/// Seconds after a load lands or leaves, a push ends or the command changes, before the
/// estimate and the height count as settled.
pub const SETTLE: f64 = 3.0;

fn schedule(seconds: f64, seed: u64) -> Schedule {
    let robot = vehicle();
    let mut rng = Rng(seed);
    let (mut loads, mut events, mut commands) = (Vec::new(), Vec::new(), Vec::new());
    let mut t = 3.0;
    loop {
        t += rng.uniform(4.0, 10.0);
        let stay = rng.uniform(6.0, 15.0);
        if t + stay > seconds {
            break;
        }
        let mass = 80.0 * (1.0 - rng.uniform(0.0, 1.0)); // (0, 80]
        let drop_height = rng.uniform(0.02, 0.2);
        loads.push(LoadWindow { drop: t, removal: t + stay, mass });
        events.push(Event::LoadDrop(loads::drop_now(&robot, t, mass, drop_height, [0.0; 2])));
        events.push(Event::LoadRemoval(loads::lift_now(t + stay)));
        t += stay;
    }
    let mut t = 2.0;
    loop {
        t += rng.uniform(5.0, 15.0);
        if t > seconds {
            break;
        }
        let (magnitude, direction) =
            (rng.uniform(100.0, 500.0), rng.uniform(0.0, std::f64::consts::TAU));
        let duration = rng.uniform(0.1, 0.3);
        let force = [magnitude * direction.cos(), magnitude * direction.sin(), 0.0];
        events.push(Event::Push(Push { time: t, duration, force, point: [0.0; 3] }));
    }
    let mut t = 1.0;
    while t < seconds {
        let trot = rng.uniform(0.0, 1.0) < 0.85;
        let (forward, lateral, yaw) =
            (rng.uniform(-0.5, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        // Standing commands keep their speeds: the controller holds the torso still until trot.
        let command = Command {
            forward_speed: forward,
            lateral_speed: lateral,
            yaw_rate: yaw,
            gait: if trot { Gait::Trot } else { Gait::Stand },
            ..Command::standing(robot.standing_height)
        };
        commands.push((t, command));
        t += rng.uniform(4.0, 12.0);
    }
    Schedule { loads, events, commands }
}

/// What a soak found.
#[derive(Clone, Debug, Default)]
pub struct SoakReport {
    pub seed: u64,
    pub simulated: f64,
    pub wall: Duration,
    pub loads: usize,
    pub pushes: usize,
    pub commands: usize,
    /// The vehicle's mass without load (kg).
    pub vehicle_mass: f64,
    /// Each fall: when (s) and why.
    pub falls: Vec<String>,
    /// Largest |height - commanded| over the run, from 2 s in (m), and when.
    pub height_error: (f64, f64),
    /// The same, counting only settled times (`SETTLE` s after every load event, push and
    /// command change).
    pub settled_height_error: (f64, f64),
    /// Largest |mass estimate - (vehicle + load resting on the torso)| at settled times (kg),
    /// and when; the load rests on the torso while it touches it or touched it less than
    /// [`BOUNCE`] ago (a bounce).
    pub mass_error: (f64, f64),
    /// The same at any time from 2 s in (transients included).
    pub any_mass_error: (f64, f64),
    /// Settled time, as a fraction of the run.
    pub settled_fraction: f64,
    /// Resident bytes sampled every simulated minute, from the end of the first one.
    pub resident: Vec<u64>,
    /// Live heap bytes at the same samples (zeros without the counting allocator).
    pub live_heap: Vec<u64>,
    /// Heap allocations per control tick between the first and the last sample: the loop's
    /// (the controller's tick and the plant's step), and the measurement's (the samples: sim's
    /// `Plant::load` copies the load's state into a new `LoadState`).
    pub allocations_per_tick: f64,
    pub sample_allocations_per_tick: f64,
}

impl SoakReport {
    /// Resident growth from the first sample to the largest later one (bytes).
    pub fn resident_growth(&self) -> i64 {
        match (self.resident.first(), self.resident.iter().max()) {
            (Some(&first), Some(&max)) => max as i64 - first as i64,
            _ => 0,
        }
    }

    /// Live-heap growth from the first sample to the largest later one (bytes).
    pub fn heap_growth(&self) -> i64 {
        match (self.live_heap.first(), self.live_heap.iter().max()) {
            (Some(&first), Some(&max)) => max as i64 - first as i64,
            _ => 0,
        }
    }
}

impl std::fmt::Display for SoakReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
        writeln!(
            f,
            "soak, seed {}: {:.0} s simulated in {:.1} s of wall time",
            self.seed,
            self.simulated,
            self.wall.as_secs_f64()
        )?;
        writeln!(
            f,
            "  {} loads (0-80 kg) dropped and lifted off, {} pushes, {} command changes",
            self.loads, self.pushes, self.commands
        )?;
        writeln!(f, "  falls: {}", self.falls.len())?;
        for fall in &self.falls {
            writeln!(f, "    {fall}")?;
        }
        writeln!(
            f,
            "  largest height error: {:.1} mm at t = {:.1} s",
            1e3 * self.height_error.0,
            self.height_error.1
        )?;
        writeln!(
            f,
            "  settled ({SETTLE} s after any load event, push or command change; {:.0} % of the run):",
            100.0 * self.settled_fraction
        )?;
        writeln!(
            f,
            "    largest height error {:.1} mm at t = {:.1} s",
            1e3 * self.settled_height_error.0,
            self.settled_height_error.1
        )?;
        writeln!(
            f,
            "    largest mass-estimate error {:.1} kg at t = {:.1} s (against the vehicle's {:.1} kg + the load on it)",
            self.mass_error.0, self.mass_error.1, self.vehicle_mass
        )?;
        writeln!(
            f,
            "  largest mass-estimate error at any time: {:.1} kg at t = {:.1} s",
            self.any_mass_error.0, self.any_mass_error.1
        )?;
        let (first, last) = (
            self.resident.first().copied().unwrap_or(0),
            self.resident.last().copied().unwrap_or(0),
        );
        writeln!(
            f,
            "  resident memory, each simulated minute: {:.2} MiB after the first, {:.2} MiB at the end, largest growth {} bytes ({} samples)",
            mib(first),
            mib(last),
            self.resident_growth(),
            self.resident.len()
        )?;
        if self.live_heap.iter().any(|&b| b > 0) {
            let (first, last) = (
                self.live_heap.first().copied().unwrap_or(0),
                self.live_heap.last().copied().unwrap_or(0),
            );
            writeln!(
                f,
                "  live heap: {first} bytes after the first minute, {last} at the end, largest growth {} bytes",
                self.heap_growth()
            )?;
            write!(
                f,
                "  heap allocations per control tick after the first minute: {:.2} in the loop, {:.2} in the measurement",
                self.allocations_per_tick, self.sample_allocations_per_tick
            )?;
        }
        Ok(())
    }
}

/// Runs a soak of `seconds` simulated seconds from `seed`; `progress` is called each simulated
/// minute with the time reached.
pub fn soak(seconds: f64, seed: u64, mut progress: impl FnMut(f64)) -> SoakReport {
    let started = Instant::now();
    let trace: Option<(f64, f64)> = std::env::var("SOAK_TRACE").ok().and_then(|v| {
        let (a, b) = v.split_once(',')?;
        Some((a.parse().ok()?, b.parse().ok()?))
    });
    let plan = schedule(seconds, seed);
    if trace.is_some() {
        print_plan(&plan);
    }
    let mut report = SoakReport {
        seed,
        loads: plan.loads.len(),
        pushes: plan.events.iter().filter(|e| matches!(e, Event::Push(_))).count(),
        commands: plan.commands.len(),
        ..SoakReport::default()
    };
    // Times after which the run is not settled.
    let mut unsettled: Vec<(f64, f64)> = Vec::new();
    for w in &plan.loads {
        unsettled.push((w.drop, w.drop + SETTLE));
        unsettled.push((w.removal, w.removal + SETTLE));
    }
    for e in &plan.events {
        if let Event::Push(p) = e {
            unsettled.push((p.time, p.time + p.duration + SETTLE));
        }
    }
    for (t, _) in &plan.commands {
        unsettled.push((*t, *t + SETTLE));
    }
    let settled = |t: f64| t > SETTLE && !unsettled.iter().any(|&(a, b)| a <= t && t < b);

    // The run, restarted after a fall with the rest of the schedule (times shifted).
    let mut offset = 0.0;
    let mut next_command = 0;
    let mut next_sample = 60.0;
    let mut first_sample_allocations = None;
    let mut ticks_since_first_sample = 0u64;
    let mut sample_allocations = 0u64;
    let (mut settled_ticks, mut all_ticks) = (0u64, 0u64);
    let mut last_on = f64::NEG_INFINITY;
    'episodes: while offset < seconds {
        let scenario =
            Scenario { events: remaining_events(&plan.events, offset), ..Scenario::default() };
        // After a restart, stand until the next command.
        let mut l = ClosedLoop::new(scenario);
        report.vehicle_mass = l.rig.robot_mass();
        while offset + l.time() < seconds {
            let t = offset + l.time();
            while next_command < plan.commands.len() && plan.commands[next_command].0 <= t {
                l.command = plan.commands[next_command].1;
                next_command += 1;
            }
            let before = l.sample_allocations;
            let result = l.tick();
            if first_sample_allocations.is_some() {
                sample_allocations += l.sample_allocations - before;
            }
            if let Err(stop) = result {
                let at = offset + l.time();
                let load = plan.loads.iter().find(|w| w.drop <= at && at < w.removal + 0.5);
                let load = load.map_or("no load".to_string(), |w| {
                    format!("{:.1} kg load dropped at {:.1} s", w.mass, w.drop)
                });
                let c = l.command;
                report.falls.push(format!(
                    "t = {at:.1} s: {stop} [{load}; command ({:.2}, {:.2}) m/s, {:.2} rad/s, gait {}]",
                    c.forward_speed, c.lateral_speed, c.yaw_rate, c.gait
                ));
                offset = at + 1.0;
                continue 'episodes;
            }
            let s = l.sample;
            let t = offset + s.t;
            if let Some((a, b)) = trace
                && t >= a
                && t <= b
                && ((t * 1000.0).round() as u64).is_multiple_of(10)
            {
                println!("{}", trace_line(&l, t));
            }
            if t > 2.0 {
                let error = (s.z - s.z_des).abs();
                if error > report.height_error.0 {
                    report.height_error = (error, t);
                }
                // The load rests on the torso while it touches it, or touched it less than a
                // bounce ago: a rocking box leaves the face for a tick or two and is still
                // carried.
                if s.load_on {
                    last_on = t;
                }
                let resting = t - last_on < BOUNCE;
                let truth = report.vehicle_mass + if resting { s.load_mass } else { 0.0 };
                let mass_error = (s.mass_est - truth).abs();
                if mass_error > report.any_mass_error.0 {
                    report.any_mass_error = (mass_error, t);
                }
                settled_ticks += u64::from(settled(t));
                all_ticks += 1;
                if settled(t) {
                    if error > report.settled_height_error.0 {
                        report.settled_height_error = (error, t);
                    }
                    if mass_error > report.mass_error.0 {
                        report.mass_error = (mass_error, t);
                    }
                }
            }
            if first_sample_allocations.is_some() {
                ticks_since_first_sample += 1;
            }
            if t >= next_sample {
                let (allocations, live) =
                    (alloc_count::process_allocations(), alloc_count::live_bytes());
                report.resident.push(resident_bytes().unwrap_or(0));
                report.live_heap.push(live);
                match first_sample_allocations {
                    None => first_sample_allocations = Some(allocations),
                    Some(first) if ticks_since_first_sample > 0 => {
                        let ticks = ticks_since_first_sample as f64;
                        let all = allocations - first;
                        report.allocations_per_tick =
                            all.saturating_sub(sample_allocations) as f64 / ticks;
                        report.sample_allocations_per_tick = sample_allocations as f64 / ticks;
                    }
                    Some(_) => {}
                }
                progress(t);
                next_sample += 60.0;
            }
        }
        offset = seconds;
    }
    report.simulated = seconds;
    report.settled_fraction = settled_ticks as f64 / all_ticks.max(1) as f64;
    report.wall = started.elapsed();
    report
}

/// The schedule, a `PLAN` line an item (`SOAK_TRACE`).
fn print_plan(plan: &Schedule) {
    for w in &plan.loads {
        println!("PLAN {w:?}");
    }
    for e in &plan.events {
        if let Event::Push(p) = e {
            println!("PLAN push at {:.2} for {:.2} force {:.0?}", p.time, p.duration, p.force);
        }
    }
    for (t, c) in &plan.commands {
        println!("PLAN command at {t:.2}: {c:?}");
    }
}

/// One `TRACE` line of the state at soak time `t` (`SOAK_TRACE`): height, tilt, heading
/// velocity, command, gait mode, stance feet, mass estimate, saturation, normal forces, load.
fn trace_line(l: &ClosedLoop, t: f64) -> String {
    let d = l.rig.controller().output().diagnostics;
    let (c, s) = (l.command, l.sample);
    let load = l.rig.plant().load().map_or_else(String::new, |x| {
        format!("load z {:.3} on {} w {:.2?} m {:.1}", x.position.z, x.on_torso, &x.v[3..6], x.mass)
    });
    format!(
        "TRACE t {t:.3} h {:.3} tilt {:.3} vel ({:.2}, {:.2}) cmd ({:.2},{:.2},{:.2},{}) mode {:?} st {:?} m {:.0} sat {} fz {:.0?} {load}",
        s.z,
        tilt(&s),
        s.vx,
        s.vy,
        c.forward_speed,
        c.lateral_speed,
        c.yaw_rate,
        c.gait,
        d.mode,
        d.stance.map(u8::from),
        d.mass_estimate,
        d.saturated,
        d.forces.map(|f| f.z)
    )
}

/// The events after `offset`, shifted to start at 0, without a removal whose drop came
/// before the offset (the restarted plant has no load).
fn remaining_events(events: &[Event], offset: f64) -> Vec<Event> {
    let mut out = Vec::new();
    let mut load_on = false;
    let mut sorted: Vec<&Event> = events.iter().collect();
    sorted.sort_by(|a, b| a.time().total_cmp(&b.time()));
    for e in sorted.into_iter().filter(|e| e.time() >= offset) {
        let mut e = e.clone();
        match &mut e {
            Event::LoadDrop(d) => {
                d.time -= offset;
                load_on = true;
            }
            Event::LoadRemoval(r) if load_on => {
                r.time -= offset;
                load_on = false;
            }
            Event::LoadRemoval(_) => continue,
            Event::Push(p) => p.time -= offset,
        }
        out.push(e);
    }
    out
}
