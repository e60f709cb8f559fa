//! Faults the controller survives, in the loop with the plant ([`closed_loop::Rig`]), CD+SMC
//! with the parameters `Params::for_robot` gives the paper's vehicle: sensor noise, sensor
//! delay, torque saturation, early and late touchdowns, a force QP that fails, and a lateral
//! push with a 60 kg load on. Each test prints the figure it reached and asserts that the
//! vehicle did not fall (the one fall rule, [`closed_loop::fall`]) and that the figure is
//! within its bound.
//!
//! Closed-loop runs take seconds in release and minutes in debug: these tests are ignored in
//! debug builds; `scripts/test` runs them with
//! `cargo test --release -p closed-loop --test faults`.
//!
//! Every run: the vehicle stands for 1 s on flat ground (the scenario's default), then trots.
//! "Height error" is the largest |true torso height above the ground - commanded height|
//! ([`closed_loop::Sample::z`]) from 1 s after the trot starts (the start itself dips the
//! torso by a few millimetres); speeds are [`closed_loop::Sample`]'s, in the terrain-heading
//! frame.

mod reliability;

use closed_loop::controller::centroidal::FallbackReason;
use closed_loop::controller::gait::LegPhase;
use closed_loop::controller::{QpStatus, models::Description};
use closed_loop::sim::{Event, Push, Scenario};
use closed_loop::{Stop, loads};
use reliability::{ClosedLoop, tilt, vehicle};

/// When the trot starts (s).
const TROT: f64 = 1.0;

/// What a run measured.
#[derive(Clone, Copy, Debug, Default)]
struct Figures {
    /// Largest |height - commanded| from 1 s after the trot started (m).
    height_error: f64,
    /// Largest tilt of the torso from upright (rad).
    tilt: f64,
    /// Ticks where the controller clamped a torque, and where the plant did.
    saturated_controller: usize,
    saturated_plant: usize,
    /// Ticks where a joint's torque came within 1 % of its effort limit: put there by the
    /// force QP's torque rows or by the clamp.
    at_limits: usize,
    /// Ticks where the force QP fell back to the safe distribution.
    fallbacks: usize,
    /// Largest time a foot touched down before its swing was scheduled to end (s).
    early: f64,
    /// Largest time a foot touched down after its stance was scheduled to start (s).
    late: f64,
    /// Touchdowns counted.
    touchdowns: usize,
    /// Largest |lateral speed| (m/s, heading frame) and mean |forward speed error| (m/s).
    lateral_speed: f64,
    forward_error: f64,
}

/// Runs the loop to `until`, measuring.
fn run(l: &mut ClosedLoop, until: f64, figures: &mut Figures) -> Result<(), Stop> {
    let gait = l.rig.controller().params().gait.clone();
    let (swing, stance) = ((1.0 - gait.duty) * gait.period, gait.duty * gait.period);
    let mut down = feet_down(l);
    let (mut forward_sum, mut samples) = (0.0, 0usize);
    while l.time() < until - 0.5e-3 {
        let out = l.tick()?;
        let d = out.diagnostics;
        // A foot that touches down over this period is early or late against the phase the
        // controller gave it for this period's torques.
        let s = l.sample;
        let now = feet_down(l);
        for leg in 0..4 {
            if now[leg] && !down[leg] && s.t > TROT + 0.5 {
                figures.touchdowns += 1;
                match d.phases[leg] {
                    LegPhase::Swing { progress } => {
                        figures.early = figures.early.max((1.0 - progress) * swing)
                    }
                    LegPhase::Stance { progress } => {
                        figures.late = figures.late.max(progress * stance)
                    }
                }
            }
        }
        down = now;
        if s.t > TROT + 1.0 {
            figures.height_error = figures.height_error.max((s.z - s.z_des).abs());
            figures.lateral_speed = figures.lateral_speed.max(s.vy.abs());
            forward_sum += (s.vx - s.vx_des).abs();
            samples += 1;
        }
        figures.tilt = figures.tilt.max(tilt(&s));
        figures.saturated_controller += usize::from(d.saturated);
        let plant = l.rig.plant();
        let limits = plant.model().effort_limit();
        let at_limit = out.torques.iter().zip(&limits[6..]).any(|(t, &e)| t.abs() >= 0.99 * e);
        figures.at_limits += usize::from(at_limit);
        figures.saturated_plant += usize::from(plant.report().saturated.iter().any(|&s| s));
        figures.fallbacks += usize::from(matches!(d.qp_status, Some(QpStatus::Fallback(_))));
    }
    if samples > 0 {
        figures.forward_error = forward_sum / samples as f64;
    }
    Ok(())
}

/// Which feet touch the ground, in leg order (the plant's truth, not the sensor's).
fn feet_down(l: &ClosedLoop) -> [bool; 4] {
    let plant = l.rig.plant();
    let feet = plant.foot_points();
    std::array::from_fn(|leg| plant.ground_contacts()[feet[leg]].in_contact)
}

/// Stands for `TROT` seconds, then trots at (forward, lateral) until `until`.
fn stand_then_trot(
    l: &mut ClosedLoop,
    forward: f64,
    lateral: f64,
    until: f64,
) -> Result<Figures, Stop> {
    let mut f = Figures::default();
    run(l, TROT, &mut f)?;
    l.command = l.trot(forward, lateral);
    run(l, until, &mut f)?;
    Ok(f)
}

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

impl std::fmt::Display for Figures {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "height error {:.1} mm, tilt {:.3} rad, peak lateral speed {:.2} m/s, mean forward speed error {:.3} m/s, \
             {} touchdowns (earliest {:.0} ms before the swing's end, latest {:.0} ms into the stance), \
             {} ticks at the effort limits, {} clamped (plant: {}), {} QP fallbacks",
            1e3 * self.height_error,
            self.tilt,
            self.lateral_speed,
            self.forward_error,
            self.touchdowns,
            1e3 * self.early,
            1e3 * self.late,
            self.at_limits,
            self.saturated_controller,
            self.saturated_plant,
            self.fallbacks
        )
    }
}

#[track_caller]
fn survived(what: &str, result: Result<Figures, Stop>) -> Figures {
    match result {
        Ok(f) => {
            println!("{what}: survived; {f}");
            f
        }
        Err(stop) => panic!("{what}: {stop}"),
    }
}

/// The paper's vehicle with every effort limit scaled by `scale` (the description's
/// `legs[k].effort` in place of the URDF's limits).
fn weaker_vehicle(scale: f64) -> Description {
    let mut robot = vehicle();
    let model = robot.model().unwrap();
    let joints = robot.leg_joints(&model).unwrap();
    for (leg, joints) in robot.legs.iter_mut().zip(joints) {
        let effort = joints.map(|j| scale * model.joints()[j].limits.effort);
        assert!(effort.iter().all(|e| e.is_finite() && *e > 0.0), "{effort:?}");
        leg.effort = Some(effort);
    }
    robot
}

/// A 60 kg load (the paper's) dropped onto the standing vehicle from 5 cm at 0.3 s.
fn load_60() -> Event {
    Event::LoadDrop(loads::drop_now(&vehicle(), 0.3, 60.0, 0.05, [0.0; 2]))
}

/// `scenario` with `events`.
fn with_events(scenario: Scenario, events: Vec<Event>) -> Scenario {
    Scenario { events, ..scenario }
}

/// The reference: trotting at 0.5 m/s on flat ground with a perfect sensor.
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn reference_trot_on_flat_ground() {
    let mut l = ClosedLoop::new(Scenario::default());
    let f = survived("reference trot, 0.5 m/s", stand_then_trot(&mut l, 0.5, 0.0, 11.0));
    assert!(f.height_error < 0.005 && f.tilt < 0.05, "{f:?}");
}

/// Gaussian noise on the base twist and the joint encoders (per coordinate, seeded):
/// 0.1 m/s and 0.1 rad/s on the base twist, 0.005 rad and 0.2 rad/s on the joints; and the
/// same at twice those levels.
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn sensor_noise_on_the_base_twist_and_the_encoders() {
    for (k, scale) in [1.0, 2.0].into_iter().enumerate() {
        let (lin, ang, jq, jv) = (0.1 * scale, 0.1 * scale, 0.005 * scale, 0.2 * scale);
        let s = scenario(&format!(
            r#"{{"sensor": {{"seed": {k}, "noise": {{"base_linear_velocity": {lin}, "base_angular_velocity": {ang},
                "joint_position": {jq}, "joint_velocity": {jv}}}}}}}"#
        ));
        let mut l = ClosedLoop::new(s);
        let what = format!(
            "noise {lin} m/s, {ang} rad/s on the base twist, {jq} rad, {jv} rad/s on the joints"
        );
        let f = survived(&what, stand_then_trot(&mut l, 0.5, 0.0, 11.0));
        assert!(f.height_error < 0.01 * scale && f.tilt < 0.06, "{what}: {f:?}");
    }
}

/// The controller sees the state 5 control ticks (5 ms) late. Then, for the record, the
/// largest delay it survives (printed, not asserted: it moves with the swing gains; with the
/// first defaults it was 16 ticks; with the stiffer swing spring of 2026-12-13, 6).
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn sensor_delay_of_a_few_ticks() {
    let delayed = |ticks: usize| {
        let s = scenario(&format!(r#"{{"sensor": {{"delay_ticks": {ticks}}}}}"#));
        let mut l = ClosedLoop::new(s);
        stand_then_trot(&mut l, 0.5, 0.0, 11.0)
    };
    let f = survived("sensor delay 5 ticks", delayed(5));
    assert!(f.height_error < 0.01 && f.tilt < 0.1, "{f:?}");
    let mut largest = 5;
    for ticks in 6..=20 {
        match delayed(ticks) {
            Ok(_) => largest = ticks,
            Err(stop) => {
                println!("sensor delay {ticks} ticks: {stop}");
                break;
            }
        }
    }
    println!("largest sensor delay survived: {largest} ticks");
}

/// Every effort limit at 80 % of the model's, the 60 kg load on, and an aggressive manoeuvre:
/// trot off at 1 m/s, then reverse to -0.5 m/s while sidestepping at 0.3 m/s. The joints
/// reach their limits; the controller keeps its torques within them (its force QP's torque
/// rows, then its clamp, which says so in `Diagnostics::saturated`), so the plant's own clamp
/// never acts; the vehicle stays up. (At 60 % it stayed up too and at 50 % it fell, with
/// the defaults of 2026-12-13.)
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn torque_saturation_at_reduced_effort_limits() {
    let s = with_events(Scenario::default(), vec![load_60()]);
    let mut l = ClosedLoop::with_robot(&weaker_vehicle(0.8), s);
    let mut f = Figures::default();
    let result = (|| {
        run(&mut l, TROT, &mut f)?;
        l.command = l.trot(1.0, 0.0);
        run(&mut l, 4.0, &mut f)?;
        l.command = l.trot(-0.5, 0.3);
        run(&mut l, 7.0, &mut f)?;
        Ok(f)
    })();
    let f =
        survived("effort limits x 0.8, 60 kg, 1 m/s then -0.5 m/s and 0.3 m/s sideways", result);
    assert!(f.at_limits > 100, "the manoeuvre should reach the limits: {f:?}");
    assert_eq!(f.saturated_plant, 0, "the controller clamps first");
    assert!(f.height_error < 0.06 && f.tilt < 0.15, "{f:?}");
}

/// Early touchdowns: trotting at 0.5 m/s onto a 0.05 rad (2.9 degree) ramp up that the
/// controller is not told of (it is given level ground at the height below its torso, not the
/// slope): the front feet meet the ground before their swings end. (Flat ground: at most 14 ms
/// early. Unseen, 0.1 rad was survived and 0.15 rad was not, with the defaults of 2026-12-13.)
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn early_touchdowns_on_an_unseen_ramp_up() {
    let s = scenario(r#"{"terrain": {"type": "flat_then_slope", "start": 1.0, "angle": 0.05}}"#);
    let mut l = ClosedLoop::new(s);
    l.level_terrain = true;
    let f = survived("unseen ramp up, 0.05 rad", stand_then_trot(&mut l, 0.5, 0.0, 9.0));
    assert!(l.sample.x > 3.0, "it got onto the ramp: x = {}", l.sample.x);
    assert!(f.early > 0.02, "feet should land early: {f:?}");
    assert!(f.height_error < 0.02 && f.tilt < 0.15, "{f:?}");
}

/// Late touchdowns: the same onto a 0.05 rad ramp down: the feet find the ground after their
/// stance has started (and the controller holds them out of the force QP until they do).
/// (Unseen, 0.06 rad was survived and 0.08 rad was not, with the defaults of 2026-12-13.)
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn late_touchdowns_on_an_unseen_ramp_down() {
    let s = scenario(r#"{"terrain": {"type": "flat_then_slope", "start": 1.0, "angle": -0.05}}"#);
    let mut l = ClosedLoop::new(s);
    l.level_terrain = true;
    let f = survived("unseen ramp down, 0.05 rad", stand_then_trot(&mut l, 0.5, 0.0, 9.0));
    assert!(l.sample.x > 3.0, "it got onto the ramp: x = {}", l.sample.x);
    assert!(f.late > 0.03, "feet should land late: {f:?}");
    assert!(f.height_error < 0.02 && f.tilt < 0.15, "{f:?}");
}

/// The force QP fails for one tick (its contact problem gets a NaN through
/// `Controller::inject_qp_fault`, on the next tick with a foot in stance) while trotting with
/// the 60 kg load: the controller uses the safe distribution and says so, the next tick that
/// solves has the QP back, and the vehicle carries on. Then the same for 50 consecutive
/// ticks. (100 were survived and 150 were not, with the defaults of 2026-12-13.)
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn a_failed_force_qp_falls_back_and_recovers() {
    for ticks in [1usize, 50] {
        let s = with_events(Scenario::default(), vec![load_60()]);
        let mut l = ClosedLoop::new(s);
        let mut f = Figures::default();
        let result = (|| {
            run(&mut l, TROT, &mut f)?;
            l.command = l.trot(0.5, 0.0);
            run(&mut l, 4.0, &mut f)?;
            let mut failed = 0;
            while failed < ticks {
                l.rig.controller_mut().inject_qp_fault();
                match l.tick()?.diagnostics.qp_status {
                    Some(QpStatus::Fallback(FallbackReason::NonFiniteInput)) => failed += 1,
                    Some(QpStatus::NoContact) => {} // no foot down: the fault waits for one
                    other => panic!("an injected tick gave {other:?}"),
                }
            }
            loop {
                match l.tick()?.diagnostics.qp_status {
                    Some(QpStatus::Solved | QpStatus::AlmostSolved) => break,
                    Some(QpStatus::NoContact) => {}
                    other => panic!("after the fault: {other:?}"),
                }
            }
            let mut after = Figures::default();
            run(&mut l, 8.0, &mut after)?;
            f.height_error = f.height_error.max(after.height_error);
            f.tilt = f.tilt.max(after.tilt);
            f.fallbacks += ticks + after.fallbacks;
            Ok(f)
        })();
        let f = survived(&format!("force QP failed for {ticks} tick(s), 60 kg"), result);
        assert_eq!(f.fallbacks, ticks, "only the injected ticks fall back: {f:?}");
        // 50 ticks of the safe distribution with a NaN wrench give each foot only the
        // minimum normal force: 50 ms of nearly free fall (12 mm, 0.5 m/s down) to recover from.
        assert!(f.height_error < if ticks == 1 { 0.01 } else { 0.1 } && f.tilt < 0.1, "{f:?}");
    }
}

/// A lateral push of 800 N for 0.2 s (160 N s: 0.59 m/s on the loaded 270 kg vehicle, at the
/// torso's origin) during a 0.5 m/s trot with the 60 kg load on. (2500 N for 0.2 s was
/// survived and 3000 N was not, with the defaults of 2026-12-13.)
#[test]
#[cfg_attr(debug_assertions, ignore = "closed loop: run in release")]
fn a_lateral_push_while_trotting_with_60_kg() {
    let push = Push { time: 5.0, duration: 0.2, force: [0.0, 800.0, 0.0], point: [0.0; 3] };
    let s = with_events(Scenario::default(), vec![load_60(), Event::Push(push)]);
    let mut l = ClosedLoop::new(s);
    let f = survived("800 N x 0.2 s lateral push, 60 kg", stand_then_trot(&mut l, 0.5, 0.0, 10.0));
    assert!(f.lateral_speed > 0.3, "the push should move it sideways: {f:?}");
    assert!(f.height_error < 0.01 && f.tilt < 0.1, "{f:?}");
    // It is back to trotting straight by the end.
    let lateral = l.sample.vy;
    assert!(lateral.abs() < 0.1, "lateral speed at the end {lateral}");
}
