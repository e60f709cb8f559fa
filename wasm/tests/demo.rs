//! The demo's simulation natively, driven as the page drives it (the browser tests run the
//! same code compiled to WebAssembly).

use closed_loop::StateSource;
use controller::ControllerKind;
use controller::gait::Gait;
use controller::models::Description;
use spatial_wasm::dynamics::Dynamics;
use trot_wasm::demo::{
    Demo, LOAD_DROP_FRACTION, MAX_PUSH_RATIO, SAMPLE_WIDTH, TerrainChoice, parse_estimator,
    parse_gait, parse_kind,
};

fn demo() -> Demo {
    Demo::new(TerrainChoice::Flat).unwrap()
}

#[test]
fn it_trots_and_carries_a_dropped_load_with_the_estimate_rising_toward_the_true_mass() {
    let mut d = demo();
    d.advance(1.5).unwrap();
    let s = d.state();
    assert!(s.trotting && !s.fallen, "{s:?}");
    assert!(s.x > 0.2 && s.vx_command > 0.5, "{s:?}");
    let before = s.mass_estimate;
    d.drop_load(60.0).unwrap();
    d.advance(0.001).unwrap();
    let s = d.state();
    assert!(s.load_present && s.load_carried && s.mass_true == 270.0, "{s:?}");
    d.advance(1.0).unwrap();
    let s = d.state();
    assert!(!s.fallen && s.load_on, "{s:?}");
    assert!(
        s.mass_estimate > before + 30.0,
        "the estimate rose from {before} to {}",
        s.mass_estimate
    );
    assert!((s.mass_estimate - s.mass_true).abs() / s.mass_true < 0.1, "{s:?}");
    d.remove_load().unwrap();
    d.advance(0.001).unwrap();
    assert!(!d.state().load_carried && d.state().mass_true == 210.0);
    d.advance(0.6).unwrap();
    assert!(!d.state().load_present && !d.state().fallen);
}

#[test]
fn a_controller_switch_waits_for_the_next_trot_cycle_and_keeps_the_gait_in_step() {
    let mut d = demo();
    // Standing (before the trot starts), the switch is immediate.
    d.set_controller(ControllerKind::Vmc);
    d.advance(0.001).unwrap();
    assert_eq!((d.state().controller, d.state().pending), (ControllerKind::Vmc, None));
    d.advance(1.1).unwrap();
    d.set_controller(ControllerKind::CentroidalSmc);
    assert_eq!(d.state().pending, Some(ControllerKind::CentroidalSmc));
    let mut switched_at = None;
    let mut patterns = Vec::new();
    for _ in 0..600 {
        d.advance(0.001).unwrap();
        let s = d.state();
        if switched_at.is_none() && s.controller == ControllerKind::CentroidalSmc {
            switched_at = Some(s.t);
        }
        patterns.push(s.contacts);
    }
    let t = switched_at.expect("the switch happened within a gait period");
    // A cycle starts every 0.5 s from the trot's start at 0.3 s.
    let cycle = (t - 0.001 - 0.3) / 0.5;
    assert!(
        (cycle - cycle.round()).abs() < 0.01,
        "switched at {t} s, {cycle} cycles after the trot started"
    );
    assert!(!d.state().fallen);
    // The diagonal pairs still alternate after the switch.
    assert!(
        patterns.contains(&[true, false, false, true])
            && patterns.contains(&[false, true, true, false])
    );
}

#[test]
fn new_sliding_mode_parameters_keep_the_estimate() {
    let mut d = demo();
    d.advance(0.9).unwrap();
    let estimate = d.state().mass_estimate;
    d.set_smc(60.0, 1500.0, 30.0, 150.0).unwrap();
    assert_eq!(d.smc_params().lambda, 60.0);
    d.advance(0.5).unwrap();
    let s = d.state();
    assert_eq!(s.pending, None);
    assert!((s.mass_estimate - estimate).abs() < 20.0, "{estimate} then {}", s.mass_estimate);
    d.reset(TerrainChoice::Flat).unwrap();
    assert_eq!(d.smc_params().lambda, 60.0, "a reset keeps the parameters");
    assert_eq!(d.state().mass_estimate, 150.0, "and restarts the estimate");
}

#[test]
fn out_of_range_input_is_refused_with_a_message() {
    let mut d = demo();
    let messages = [
        d.set_command(2.0, 0.0).unwrap_err(),
        d.set_command(0.0, f64::NAN).unwrap_err(),
        d.drop_load(0.5).unwrap_err(),
        d.drop_load(1e4).unwrap_err(),
        d.drop_load_from(60.0, -0.1).unwrap_err(),
        d.remove_load().unwrap_err(),
        d.set_smc(0.0, 1500.0, 30.0, 150.0).unwrap_err(),
        d.set_smc(30.0, 1500.0, f64::INFINITY, 150.0).unwrap_err(),
        d.advance(-1.0).unwrap_err(),
        parse_kind("pid").unwrap_err(),
        TerrainChoice::parse("ice").unwrap_err(),
    ];
    let expected = [
        "forward speed 2 m/s is outside [-1.5, 1.5]",
        "lateral speed NaN m/s is outside [-0.5, 0.5]",
        "load mass 0.5 kg is outside [1.05, 315]",
        "load mass 10000 kg is outside [1.05, 315]",
        "drop height -0.1 m is outside [0, 1]",
        "scenario field `event`: there is no load on the robot to remove",
        "sliding-mode parameter lambda = 0 is outside (0, 1000]",
        "sliding-mode parameter D = inf is outside (0, 10000]",
        "cannot advance by -1 s: give a time in [0, 600] s",
        "unknown controller 'pid': use \"cd-smc\" or \"vmc\"",
        "unknown terrain 'ice': use \"flat\", \"slope\" or \"step\"",
    ];
    assert_eq!(messages, expected.map(String::from));
    d.drop_load(30.0).unwrap();
    assert!(d.drop_load(30.0).unwrap_err().contains("already on the robot"));
    d.advance(0.05).unwrap();
    assert!(d.fault().is_none());
}

#[test]
fn the_transforms_are_the_links_world_placements_column_major_then_the_load() {
    let mut d = demo();
    d.advance(0.02).unwrap();
    let scene: serde_json::Value = serde_json::from_str(&d.scene_json()).unwrap();
    let names: Vec<&str> =
        scene["links"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(names.len(), 1 + 4 * 4, "{names:?}");
    let mut m = Vec::new();
    d.transforms(&mut m);
    assert_eq!(m.len(), 16 * (names.len() + 1));
    assert!(m[16 * names.len()..].iter().all(|&x| x == 0.0), "no load yet");
    let mut dynamics = Dynamics::from_model(d.plant().model().clone());
    let frames = dynamics.frame_names();
    let placements = dynamics.frame_placements(d.plant().q()).unwrap();
    for (k, name) in names.iter().enumerate() {
        let f = frames.iter().position(|n| n == name).unwrap();
        for (i, j) in (0..4).flat_map(|i| (0..4).map(move |j| (i, j))) {
            // Column-major out, row-major from the dynamics library.
            let (ours, theirs) = (m[16 * k + 4 * j + i] as f64, placements[16 * f + 4 * i + j]);
            assert!((ours - theirs).abs() < 1e-6, "{name} ({i}, {j}): {ours} vs {theirs}");
        }
    }
    let torso_z = m[14] as f64;
    assert!((torso_z - 0.687).abs() < 0.01, "the torso stands at {torso_z}");
    d.drop_load(60.0).unwrap();
    d.advance(0.002).unwrap();
    d.transforms(&mut m);
    let load = &m[16 * names.len()..];
    assert_eq!(load[15], 1.0);
    let appears = torso_z + 0.125 + LOAD_DROP_FRACTION * 0.687 + 0.1;
    assert!(
        (load[14] as f64 - appears).abs() < 0.01,
        "the load appears above the torso: z = {} for {appears}",
        load[14]
    );
}

#[test]
fn the_scene_lists_every_visual_shape_on_its_link_and_the_terrain() {
    let mut d = demo();
    let scene: serde_json::Value = serde_json::from_str(&d.scene_json()).unwrap();
    let shapes = scene["shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), 17, "torso, and hip, thigh, shank, foot of four legs");
    assert_eq!(shapes[0]["shape"]["type"], "box");
    assert_eq!(shapes.iter().filter(|s| s["shape"]["type"] == "sphere").count(), 4);
    assert!(shapes.iter().all(|s| s["placement"].as_array().unwrap().len() == 16));
    assert_eq!(scene["terrain"]["type"], "flat");
    assert_eq!(scene["sampleWidth"], SAMPLE_WIDTH);
    // The shared scene's load entry (its size), with the masses and offsets the demo accepts.
    let load = &scene["load"];
    assert_eq!(load["size"], serde_json::json!(d.robot().top_face.load_size()));
    assert_eq!(load["range"], serde_json::json!(d.load_range()));
    assert_eq!(load["offsetRange"], serde_json::json!(d.load_offset_range()));
    d.reset(TerrainChoice::Slope).unwrap();
    let scene: serde_json::Value = serde_json::from_str(&d.scene_json()).unwrap();
    assert_eq!(scene["terrain"]["type"], "slope");
    assert_eq!(scene["terrain"]["angle"], 0.1);
}

#[test]
fn plot_samples_come_every_10_ms_and_are_taken_once() {
    let mut d = demo();
    d.advance(0.1).unwrap();
    let s = d.take_samples();
    assert_eq!(s.len() % SAMPLE_WIDTH, 0);
    let times: Vec<f64> = s.chunks(SAMPLE_WIDTH).map(|r| r[0]).collect();
    assert_eq!(times.len(), 10, "{times:?}");
    assert!(times.windows(2).all(|w| (w[1] - w[0] - 0.01).abs() < 1e-9), "{times:?}");
    assert!(d.take_samples().is_empty());
}

#[test]
fn with_the_estimator_the_run_restarts_and_the_estimate_follows_the_truth() {
    let mut d = demo();
    assert_eq!(d.estimator(), StateSource::Truth);
    d.advance(0.5).unwrap();
    d.set_estimator(parse_estimator("kf").unwrap()).unwrap();
    assert_eq!(
        (d.estimator(), d.state().estimator),
        (StateSource::Estimator, StateSource::Estimator)
    );
    assert_eq!((d.state().t, d.ticks()), (0.0, 0), "the run starts again");
    d.advance(3.0).unwrap();
    let s = d.take_samples();
    let rows: Vec<&[f64]> = s.chunks(SAMPLE_WIDTH).filter(|r| r[0] > 1.0).collect();
    let n = rows.len() as f64;
    // Row: t, z, z_des, mass, true mass, vx error, vy error, z estimate, vx error (estimate).
    let dz = rows.iter().map(|r| (r[7] - r[1]).abs()).sum::<f64>() / n;
    let dvx = rows.iter().map(|r| (r[8] - r[5]).abs()).sum::<f64>() / n;
    assert!(!d.state().fallen && d.state().trotting, "{:?}", d.state());
    assert!(dz < 0.02 && dvx < 0.1, "mean |z estimate - z| {dz} m, |vx estimate - vx| {dvx} m/s");
    // Reset keeps it; truth gives the true state again.
    d.reset(TerrainChoice::Flat).unwrap();
    assert_eq!(d.estimator(), StateSource::Estimator);
    d.set_estimator(StateSource::Truth).unwrap();
    d.advance(0.5).unwrap();
    let s = d.state();
    // The state given at the start of the last period: the truth one control period earlier.
    assert_eq!(s.estimator, StateSource::Truth);
    assert!((s.z_estimate - s.z).abs() < 1e-3 && (s.vx_estimate - s.vx).abs() < 0.01, "{s:?}");
    let e = parse_estimator("bogus").unwrap_err();
    assert!(e.contains("'bogus'") && e.contains("\"kf\"") && e.contains("\"truth\""), "{e}");
}

/// The mean of `f` over the states of `seconds` of simulation, sampled every 10 ms.
fn mean_over(d: &mut Demo, seconds: f64, f: impl Fn(&trot_wasm::demo::DemoState) -> f64) -> f64 {
    let n = (seconds / 0.01).round() as usize;
    let mut sum = 0.0;
    for _ in 0..n {
        d.advance(0.01).unwrap();
        sum += f(&d.state());
    }
    sum / n as f64
}

#[test]
fn a_yaw_rate_command_turns_the_trotting_vehicle_and_a_rate_out_of_range_is_refused() {
    let mut d = demo();
    d.advance(1.5).unwrap();
    d.set_yaw_rate(0.3).unwrap();
    d.advance(1.0).unwrap();
    let s = d.state();
    assert!((s.yaw_rate_command - 0.3).abs() < 1e-9 && s.yaw_rate_target == 0.3, "{s:?}");
    let rate = mean_over(&mut d, 2.0, |s| s.yaw_rate);
    println!("yaw rate commanded 0.3 rad/s, measured {rate:.3} rad/s on average over 2 s");
    assert!((rate - 0.3).abs() < 0.05, "mean yaw rate {rate} rad/s for 0.3");
    assert!(!d.state().fallen);
    assert_eq!(d.set_yaw_rate(0.6).unwrap_err(), "yaw rate 0.6 rad/s is outside [-0.5, 0.5]");
    assert!(d.set_yaw_rate(f64::NAN).is_err());
    assert_eq!(d.state().yaw_rate_target, 0.3, "a refused rate changes nothing");
}

#[test]
fn a_gait_chosen_at_run_time_takes_over_after_the_swings_in_progress() {
    let mut d = demo();
    d.set_command(0.3, 0.0).unwrap();
    d.advance(1.5).unwrap();
    d.set_gait(parse_gait("walk").unwrap());
    assert_eq!(d.gait(), Gait::Walk);
    d.advance(1.0).unwrap();
    assert_eq!(d.state().gait_running, Gait::Walk);
    // The walk lifts one foot at a time: three or four down nearly always (a late touchdown
    // leaves two for a few samples), where the trot has two.
    let mut three = 0;
    for _ in 0..200 {
        d.advance(0.01).unwrap();
        three += usize::from(d.state().contacts.iter().filter(|&&c| c).count() >= 3);
    }
    println!("walk: three or four feet down in {three} of 200 samples");
    assert!(three >= 170, "three or four feet down in {three} of 200 samples");
    // New parameters take over at the walk's cycle start, as RL lifts off after 0.75 s down
    // (not as FL does: RL would have been swinging then), and it walks on. The new controller
    // starts its cycle there, lifting RL.
    d.set_smc(60.0, 1500.0, 30.0, 150.0).unwrap();
    let (mut switched, mut three, mut rl_down) = (false, 0, Vec::new());
    for _ in 0..200 {
        d.advance(0.01).unwrap();
        let s = d.state();
        if !switched && s.pending.is_none() {
            switched = true;
            let before = &rl_down[rl_down.len().saturating_sub(10)..];
            let down = before.iter().filter(|&&c| c).count();
            assert!(
                before.len() >= 3 && down == before.len(),
                "RL down in {down} of the {} samples before the switch",
                before.len()
            );
        }
        rl_down.push(s.contacts[2]);
        three += usize::from(s.contacts.iter().filter(|&&c| c).count() >= 3);
    }
    println!("walk after new parameters: three or four feet down in {three} of 200 samples");
    assert!(switched && three >= 170 && !d.state().fallen, "{three} of 200 samples");
    d.set_gait(Gait::Stand);
    d.advance(1.0).unwrap();
    let s = d.state();
    assert!(!s.trotting && s.contacts == [true; 4] && !s.fallen, "{s:?}");
    assert_eq!(
        parse_gait("gallop").unwrap_err(),
        "unknown gait 'gallop': use one of \"stand\", \"trot\", \"walk\", \"pace\", \"bound\""
    );
}

#[test]
fn the_step_terrain_has_a_step_scaled_to_the_robot_and_the_vehicle_climbs_it() {
    let mut d = Demo::new(TerrainChoice::parse("step").unwrap()).unwrap();
    let scene: serde_json::Value = serde_json::from_str(&d.scene_json()).unwrap();
    assert_eq!(scene["terrain"]["type"], "steps");
    let steps = scene["terrain"]["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 1, "one step: {steps:?}");
    assert_eq!(steps[0]["x"], 2.0);
    let height = steps[0]["height"].as_f64().unwrap();
    assert!((height - 0.08).abs() < 1e-12, "8 cm on the vehicle: {height}");
    let go1 = Demo::with_robot(Description::builtin("go1").unwrap(), TerrainChoice::Step).unwrap();
    let scene: serde_json::Value = serde_json::from_str(&go1.scene_json()).unwrap();
    let expected = 0.08 / 0.687 * go1.robot().standing_height;
    let height = scene["terrain"]["steps"][0]["height"].as_f64().unwrap();
    assert!((height - expected).abs() < 1e-12);
    d.advance(6.0).unwrap();
    let s = d.state();
    println!("on the step: x {:.2} m, height {:.4} m for {:.3}", s.x, s.z, s.z_des);
    assert!(!s.fallen && s.x > 3.0, "past the step: {s:?}");
    assert!((s.z - s.z_des).abs() < 0.02, "the height above the step: {s:?}");
    let base_z = d.plant().q()[2];
    assert!(base_z > 0.687 + 0.06, "the torso rose with the ground: z = {base_z}");
}

#[test]
fn a_load_dropped_off_centre_stays_at_its_offset_and_one_over_the_edge_is_refused() {
    let mut d = demo();
    let [hx, hy] = d.load_offset_range();
    let (face, load) = (d.robot().top_face.size, d.robot().top_face.load_size());
    assert_eq!([hx, hy], [(face[0] - load[0]) / 2.0, (face[1] - load[1]) / 2.0]);
    assert!((hx - 0.25).abs() < 1e-9 && (hy - 0.025).abs() < 1e-9, "{hx} {hy}");
    d.advance(1.5).unwrap();
    // At the corner of the range, trotting: it lands there and rides there.
    let offset = [hx, -hy];
    d.drop_load_at(60.0, d.default_drop_height(), offset).unwrap();
    d.advance(2.0).unwrap();
    let load = d.plant().load().expect("the load is there");
    assert!(load.on_torso && !d.state().fallen);
    let q = d.plant().q();
    let centre = d.robot().top_face.center;
    let rel = closed_loop::orientation(q).inverse()
        * (load.position - nalgebra::Vector3::new(q[0], q[1], q[2]));
    let landed = [rel.x - centre[0], rel.y - centre[1]];
    println!("load offset asked {offset:?}, after 2 s of trot at {landed:?}");
    assert!((landed[0] - offset[0]).abs() < 0.02 && (landed[1] - offset[1]).abs() < 0.02);
    let mut d = demo();
    assert_eq!(
        d.drop_load_at(30.0, 0.05, [0.3, 0.0]).unwrap_err(),
        "load offset forward 0.3 m puts the load over the top face's edge: within \
         [-0.250, 0.250] m"
    );
    assert_eq!(
        d.drop_load_at(30.0, 0.05, [0.0, -0.05]).unwrap_err(),
        "load offset left -0.05 m puts the load over the top face's edge: within \
         [-0.025, 0.025] m"
    );
    assert!(d.drop_load_at(30.0, 0.05, [f64::NAN, 0.0]).is_err());
    assert!(!d.state().load_present, "a refused drop drops nothing");
}

#[test]
fn a_drag_pushes_the_torso_its_way_in_proportion_clamped_at_one_and_a_half_weights() {
    let mut d = demo();
    d.set_command(0.0, 0.0).unwrap();
    d.advance(1.5).unwrap();
    let weight = 210.0 * 9.81;
    let (gain, max) = d.push_limits();
    assert!((gain - weight / 0.687).abs() < 1e-6 && (max - MAX_PUSH_RATIO * weight).abs() < 1e-6);
    let force = d.drag_push([0.0, 0.1]).unwrap();
    assert!((force[1] - 0.1 * gain).abs() < 1e-9 && force[0] == 0.0, "{force:?}");
    let before = d.state();
    d.advance(0.3).unwrap();
    let pushed = d.state();
    assert_eq!(pushed.push, force);
    println!(
        "a {:.0} N push to the left for 0.3 s: vy {:.3} -> {:.3} m/s, y {:.3} -> {:.3} m",
        force[1], before.vy, pushed.vy, before.y, pushed.y
    );
    assert!(pushed.vy > before.vy + 0.1 && pushed.y > before.y + 0.02, "{before:?} {pushed:?}");
    d.release_push();
    assert_eq!(d.state().push, [0.0; 2]);
    d.advance(2.0).unwrap();
    assert!(!d.state().fallen);
    // A long drag is clamped at the limit, in its direction.
    let f = d.drag_push([-3.0, 4.0]).unwrap();
    assert!((f[0].hypot(f[1]) - max).abs() < 1e-6 && (f[1] / f[0] + 4.0 / 3.0).abs() < 1e-12);
    assert!(d.drag_push([f64::NAN, 0.0]).unwrap_err().contains("NaN"));
    d.release_push();
}
