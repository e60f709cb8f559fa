//! Each equation on its own: the sliding-mode controller (eqs. 26-27, 36-39), the gait
//! schedule, the swing profile and foothold rule (eqs. 17-18), the task-space PD (eq. 13) with
//! the heading hold, and the VMC baseline's wrench and distribution.

use centroidal::ContactProblem;
use controller::gait::{Gait, GaitMode, GaitScheduler, LegPhase};
use controller::heading::{HeadingHold, MAX_HEADING_ERROR, wrap};
use controller::models::Description;
use controller::smc::{HeightSmc, HeightTracking, boundary_distance, sat};
use controller::stance::{TorsoFrame, task_space_acceleration};
use controller::swing::{
    FootholdInputs, foothold, inertial_torques, joint_accelerations, lift, lift_curvature,
    smoothstep, smoothstep_curvature, swing_target,
};
use controller::{Command, GaitParams, Params, SmcParams, Terrain, TorsoGains, vmc};
use nalgebra::{Matrix3, Rotation3, Vector3};
use spatial::Force;

const G: f64 = 9.81;

/// The paper's vehicle's parameters, as its description gives them (the paper's values where
/// it gives them: `robots.rs` checks them one by one).
fn vehicle() -> Params {
    let robot = Description::builtin("vehicle").unwrap();
    Params::for_robot(&robot, &robot.model().unwrap()).unwrap()
}

/// The vehicle's sliding-mode parameters.
fn smc_params() -> SmcParams {
    vehicle().smc
}

/// The vehicle's trot.
fn gait() -> GaitParams {
    vehicle().gait
}

/// Stand at the vehicle's 0.687 m.
fn stand() -> Command {
    Command::standing(0.687)
}

#[test]
fn sat_is_the_identity_inside_and_the_sign_outside() {
    for (y, expected) in
        [(0.0, 0.0), (0.5, 0.5), (-0.99, -0.99), (1.0, 1.0), (2.5, 1.0), (-7.0, -1.0)]
    {
        assert_eq!(sat(y), expected, "sat({y})");
    }
}

#[test]
fn s_delta_is_zero_inside_the_layer_and_the_distance_to_it_outside() {
    let phi = 0.02;
    for s in [0.0, 0.01, -0.019, 0.02, -0.02] {
        assert_eq!(boundary_distance(s, phi), 0.0, "s = {s}");
    }
    assert!((boundary_distance(0.05, phi) - 0.03).abs() < 1e-15);
    assert!((boundary_distance(-0.5, phi) + 0.48).abs() < 1e-15);
}

fn tracking(height: f64, rate: f64) -> HeightTracking {
    HeightTracking { height, rate, desired: 0.687, ..Default::default() }
}

#[test]
fn a_sinking_vehicle_raises_the_estimate_and_a_rising_one_lowers_it() {
    let mut smc = HeightSmc::new(smc_params()).unwrap();
    let step = smc.update(&tracking(0.65, -0.1), 0.0, G, 0.001, 0.0);
    assert!(step.surface < 0.0 && step.distance < 0.0);
    assert!(step.mass > 150.0, "sinking: {}", step.mass);
    // Eq. 39 by hand: gamma * (lambda z~' - g) * s_delta * dt.
    let s: f64 = -0.1 + 30.0 * (0.65 - 0.687);
    let expected = 150.0 + 0.001 * 150.0 * (30.0 * -0.1 - G) * (s + 0.02);
    assert!((step.mass - expected).abs() < 1e-9, "{} vs {expected}", step.mass);
    let mut smc = HeightSmc::new(smc_params()).unwrap();
    assert!(smc.update(&tracking(0.72, 0.1), 0.0, G, 0.001, 0.0).mass < 150.0, "rising");
}

#[test]
fn while_the_actuators_withhold_force_the_estimate_rises_no_higher_than_the_carried_weight() {
    let params = smc_params();
    let bound = params.disturbance_bound;
    let sinking = tracking(0.62, -0.4);
    let fresh = || HeightSmc::new(params.clone()).unwrap();
    // Eq. 38's force at the initial 150 kg (dt = 0 leaves the estimate alone).
    let force = fresh().update(&sinking, 0.0, G, 0.0, 0.0).force;
    let (dt, carrying) = (0.01, |kg: f64| force - kg * G);
    let free = fresh().update(&sinking, 0.0, G, dt, 0.0).mass;
    assert!(free > 200.0, "eq. 39 alone: {free}");
    // A deficit up to D is the disturbance eq. 34 allows for: eq. 39 as it is.
    assert_eq!(fresh().update(&sinking, 0.0, G, dt, bound).mass, free);
    // The feet carry the weight of 155 kg: the estimate rises that far and no further.
    let capped = fresh().update(&sinking, 0.0, G, dt, carrying(155.0)).mass;
    assert!((capped - 155.0).abs() < 1e-9, "{capped}");
    // They carry less than the estimate's weight: it holds.
    assert_eq!(fresh().update(&sinking, 0.0, G, dt, carrying(140.0)).mass, 150.0);
    // Held high above the layer, the estimate still falls while the actuators withhold force.
    let high = fresh().update(&tracking(0.75, 0.0), 0.0, G, dt, 1e9).mass;
    assert!(high < 150.0, "{high}");
}

#[test]
fn the_estimate_is_frozen_inside_the_boundary_layer() {
    let mut smc = HeightSmc::new(smc_params()).unwrap();
    assert!((smc.boundary_layer() - 0.02).abs() < 1e-15, "phi = D / eta = 30 / 1500");
    // s = z~' + 30 z~ = 0.01 - 0.006 = 0.004, inside |s| < 0.02.
    for _ in 0..1000 {
        let step = smc.update(&tracking(0.6868, 0.01), 0.0, G, 0.001, 0.0);
        assert_eq!(step.distance, 0.0);
    }
    assert_eq!(smc.mass(), 150.0);
}

#[test]
fn at_the_desired_height_the_force_is_the_estimated_weight_along_the_normal() {
    let mut smc = HeightSmc::new(SmcParams { initial_mass: 200.0, ..smc_params() }).unwrap();
    let slope: f64 = 0.2;
    let step = smc.update(&tracking(0.687, 0.0), slope, G, 0.001, 0.0);
    assert!((step.force - 200.0 * G * slope.cos()).abs() < 1e-9);
    // Eq. 38 away from it: F_z = -(lambda z~' - g) m_e - eta s.
    let step = smc.update(&tracking(0.68, 0.05), 0.0, G, 0.0, 0.0);
    let (e, de) = (0.68 - 0.687, 0.05);
    let expected = -(30.0 * de - G) * 200.0 - 1500.0 * (de + 30.0 * e);
    assert!((step.force - expected).abs() < 1e-9);
}

#[test]
fn the_estimate_stays_in_its_range() {
    let params = SmcParams { mass_range: [100.0, 300.0], ..smc_params() };
    let mut smc = HeightSmc::new(params).unwrap();
    for _ in 0..100 {
        smc.update(&tracking(0.2, -5.0), 0.0, G, 0.02, 0.0);
    }
    assert_eq!(smc.mass(), 300.0);
    // Too high and rising slowly (lambda z~' < g, so the regressor is still about -g).
    for _ in 0..100 {
        smc.update(&tracking(1.5, 0.1), 0.0, G, 0.02, 0.0);
    }
    assert_eq!(smc.mass(), 100.0);
    assert!(
        HeightSmc::new(SmcParams {
            initial_mass: 50.0,
            mass_range: [100.0, 300.0],
            ..smc_params()
        })
        .is_err()
    );
}

/// The sliding-mode controller alone on eq. 35's plant, a point mass of 270 kg (torso, legs
/// and the 60 kg load) with a bounded disturbance: the height converges to z_d and the
/// estimate to the true mass, within the boundary layer's band
/// `|m_e - m| <= phi eta / g = D / g`.
#[test]
fn on_a_point_mass_the_height_and_the_mass_converge() {
    let mut smc = HeightSmc::new(smc_params()).unwrap();
    let (mass, dt) = (270.0, 0.0005);
    let (mut z, mut dz) = (0.687, 0.0);
    let mut worst_late_error: f64 = 0.0;
    for k in 0..20000 {
        let t = k as f64 * dt;
        let disturbance = 20.0 * (7.0 * t).sin();
        let step = smc.update(&tracking(z, dz), 0.0, G, dt, 0.0);
        let ddz = (step.force - mass * G - disturbance) / mass;
        dz += ddz * dt;
        z += dz * dt;
        if t > 5.0 {
            worst_late_error = worst_late_error.max((z - 0.687).abs());
        }
    }
    println!(
        "point mass: m_e = {:.2} kg, worst height error after 5 s = {:.2e} m",
        smc.mass(),
        worst_late_error
    );
    assert!((smc.mass() - mass).abs() < 30.0 / G + 1.0, "m_e = {}", smc.mass());
    assert!(worst_late_error < 1e-3, "{worst_late_error}");
}

#[test]
fn the_trot_alternates_diagonal_pairs() {
    let mut gait = GaitScheduler::new(gait());
    assert!(gait.update(0.0, Gait::Stand).iter().all(LegPhase::is_stance));
    assert_eq!(gait.mode(), GaitMode::Standing);
    let phases = *gait.update(1.0, Gait::Trot); // the cycle starts now: FL and RR lift first
    assert_eq!(gait.mode(), GaitMode::Stepping);
    assert!(matches!(phases[0], LegPhase::Swing { progress } if progress == 0.0));
    assert!(!phases[3].is_stance() && phases[1].is_stance() && phases[2].is_stance());
    let phases = *gait.update(1.1, Gait::Trot);
    assert!(matches!(phases[3], LegPhase::Swing { progress } if (progress - 0.4).abs() < 1e-12));
    let phases = *gait.update(1.3, Gait::Trot);
    assert!(
        phases[0].is_stance()
            && phases[3].is_stance()
            && !phases[1].is_stance()
            && !phases[2].is_stance()
    );
    assert!(matches!(phases[0], LegPhase::Stance { progress } if (progress - 0.2).abs() < 1e-12));
}

#[test]
fn stopping_finishes_the_swing_in_progress_then_stands() {
    let mut gait = GaitScheduler::new(gait());
    gait.update(0.0, Gait::Trot);
    gait.update(0.1, Gait::Trot);
    let phases = *gait.update(0.2, Gait::Stand); // FL/RR are 80 % through their swing
    assert_eq!(gait.mode(), GaitMode::Stopping);
    assert!(!phases[0].is_stance() && phases[1].is_stance());
    let phases = *gait.update(0.24, Gait::Stand);
    assert!(!phases[0].is_stance() && gait.mode() == GaitMode::Stopping);
    let phases = *gait.update(0.26, Gait::Stand); // FL/RR have landed; FR/RL must not lift
    assert!(phases.iter().all(LegPhase::is_stance));
    assert_eq!(gait.mode(), GaitMode::Standing);
    assert!(gait.update(0.5, Gait::Stand).iter().all(LegPhase::is_stance));
}

#[test]
fn a_longer_duty_gives_four_foot_support_phases() {
    let mut gait = GaitScheduler::new(GaitParams { duty: 0.6, ..gait() });
    gait.update(0.0, Gait::Trot);
    let phases = *gait.update(0.22, Gait::Trot); // FL/RR swing for 0.2 s: all four are down
    assert!(phases.iter().all(LegPhase::is_stance), "{phases:?}");
}

#[test]
fn each_gait_s_pattern_comes_from_the_trot_by_the_table() {
    let trot = gait();
    assert_eq!(Gait::Stand.pattern(&trot), None);
    assert_eq!(Gait::Trot.pattern(&trot), Some(trot.clone()));
    let walk = Gait::Walk.pattern(&trot).unwrap();
    // The trot's 0.25 s swing: a 1 s period at duty 0.75.
    assert_eq!((walk.period, walk.duty, walk.offsets), (1.0, 0.75, [0.75, 0.25, 0.0, 0.5]));
    let pace = Gait::Pace.pattern(&trot).unwrap();
    assert_eq!((pace.period, pace.duty, pace.offsets), (0.25, 0.5, [0.0, 0.5, 0.0, 0.5]));
    let bound = Gait::Bound.pattern(&trot).unwrap();
    assert_eq!((bound.period, bound.duty, bound.offsets), (0.25, 0.5, [0.0, 0.0, 0.5, 0.5]));
    assert!([walk, pace, bound].iter().all(|g| g.early_touchdown == trot.early_touchdown));
    for g in Gait::ALL {
        assert_eq!(Gait::from_name(g.name()), Some(g));
    }
    assert_eq!(Gait::from_name("gallop"), None);
}

/// The legs in swing at each 5 ms over `cycles` periods of `gait` started at 0.
fn swinging(gait_wanted: Gait, cycles: f64) -> Vec<Vec<usize>> {
    let mut scheduler = GaitScheduler::new(gait());
    let period = gait_wanted.pattern(&gait()).unwrap().period;
    (0..(cycles * period / 0.005).round() as usize)
        .map(|k| {
            let phases = *scheduler.update(k as f64 * 0.005, gait_wanted);
            (0..4).filter(|&leg| !phases[leg].is_stance()).collect()
        })
        .collect()
}

#[test]
fn the_walk_lifts_one_foot_at_a_time_rl_fl_rr_fr() {
    let swings = swinging(Gait::Walk, 2.0);
    assert!(swings.iter().all(|s| s.len() == 1), "three feet down throughout");
    let mut order: Vec<usize> = swings.iter().map(|s| s[0]).collect();
    order.dedup();
    // FL, FR, RL, RR are 0, 1, 2, 3.
    assert_eq!(order, [2, 0, 3, 1, 2, 0, 3, 1]);
    // A quarter of the 1 s period each.
    assert_eq!(swings.iter().take_while(|s| s[0] == 2).count(), 50);
}

#[test]
fn pace_pairs_the_sides_and_bound_the_front_and_back() {
    for (gait_wanted, first, second) in
        [(Gait::Pace, vec![0, 2], vec![1, 3]), (Gait::Bound, vec![0, 1], vec![2, 3])]
    {
        let swings = swinging(gait_wanted, 2.0);
        let half = swings.len() / 4;
        assert!(swings[..half].iter().all(|s| *s == first), "{gait_wanted}: {swings:?}");
        assert!(swings[half..2 * half].iter().all(|s| *s == second), "{gait_wanted}: {swings:?}");
    }
}

#[test]
fn a_change_of_gait_lands_the_swings_then_starts_the_new_gait() {
    let mut scheduler = GaitScheduler::new(gait());
    scheduler.update(0.0, Gait::Trot);
    let phases = *scheduler.update(0.2, Gait::Walk); // FL/RR are 80 % through their swing
    assert_eq!((scheduler.mode(), scheduler.gait()), (GaitMode::Stopping, Gait::Trot));
    assert!(!phases[0].is_stance() && !phases[3].is_stance());
    assert!(phases[1].is_stance() && phases[2].is_stance(), "FR/RL do not lift");
    let phases = *scheduler.update(0.26, Gait::Walk); // FL/RR are down: the walk starts, RL first
    assert_eq!((scheduler.mode(), scheduler.gait()), (GaitMode::Stepping, Gait::Walk));
    assert!(matches!(phases[2], LegPhase::Swing { progress } if progress == 0.0));
    assert!(phases[0].is_stance() && phases[1].is_stance() && phases[3].is_stance());
    assert_eq!((scheduler.stance_duration(), scheduler.swing_duration()), (0.75, 0.25));
    // Back to the trot before the walk's first swing is done: RL lands first.
    let phases = *scheduler.update(0.3, Gait::Trot);
    assert_eq!((scheduler.mode(), scheduler.gait()), (GaitMode::Stopping, Gait::Walk));
    assert!(!phases[2].is_stance());
    let phases = *scheduler.update(0.52, Gait::Trot);
    assert_eq!((scheduler.mode(), scheduler.gait()), (GaitMode::Stepping, Gait::Trot));
    assert!(!phases[0].is_stance() && !phases[3].is_stance());
}

#[test]
fn the_swing_profile_starts_and_ends_at_rest() {
    assert_eq!(smoothstep(0.0), (0.0, 0.0));
    assert_eq!(smoothstep(1.0), (1.0, 0.0));
    assert_eq!(lift(0.0), (0.0, 0.0));
    assert_eq!(lift(1.0).0, 0.0);
    assert!((lift(0.5).0 - 1.0).abs() < 1e-15 && lift(0.5).1.abs() < 1e-12);
    // Derivatives against finite differences.
    let h = 1e-6;
    for t in [0.1, 0.3, 0.5, 0.77, 0.9] {
        assert!(
            ((smoothstep(t + h).0 - smoothstep(t - h).0) / (2.0 * h) - smoothstep(t).1).abs()
                < 1e-6
        );
        assert!(((lift(t + h).0 - lift(t - h).0) / (2.0 * h) - lift(t).1).abs() < 1e-6);
    }
    let (start, end, up) =
        (Vector3::new(0.4, 0.26, 0.03), Vector3::new(0.6, 0.26, 0.03), Vector3::z());
    let mid = swing_target(&start, &end, &up, 0.08, 0.5, 0.25, 1.0);
    assert!((mid.position - Vector3::new(0.5, 0.26, 0.11)).norm() < 1e-12);
    assert!((mid.velocity.x - 1.875 * 0.2 / 0.25).abs() < 1e-12, "peak speed {}", mid.velocity.x);
    let last = swing_target(&start, &end, &up, 0.08, 1.0, 0.25, 1.0);
    assert!((last.position - end).norm() < 1e-12 && last.velocity.norm() < 1e-12);
}

#[test]
fn the_swing_target_s_velocity_and_acceleration_are_its_derivatives() {
    let h = 1e-6;
    for t in [0.05, 0.3, 0.5, 0.77, 0.9] {
        let fd = (smoothstep(t + h).1 - smoothstep(t - h).1) / (2.0 * h);
        assert!((fd - smoothstep_curvature(t)).abs() < 1e-5, "smoothstep'' at {t}");
        let fd = (lift(t + h).1 - lift(t - h).1) / (2.0 * h);
        assert!((fd - lift_curvature(t)).abs() < 1e-5, "lift'' at {t}");
    }
    let (start, end) = (Vector3::new(0.4, 0.26, 0.03), Vector3::new(0.6, 0.2, 0.05));
    let up = Vector3::new(0.0, 0.1, 1.0).normalize();
    let (duration, travel) = (0.25, 0.75);
    let at = |progress: f64| swing_target(&start, &end, &up, 0.08, progress, duration, travel);
    let dt = 1e-6;
    for progress in [0.1, 0.4, 0.6, 0.74, 0.8, 0.95] {
        let (before, now, after) =
            (at(progress - dt / duration), at(progress), at(progress + dt / duration));
        assert!(
            ((after.position - before.position) / (2.0 * dt) - now.velocity).norm() < 1e-5,
            "velocity at {progress}"
        );
        let acceleration = (after.velocity - before.velocity) / (2.0 * dt);
        assert!((acceleration - now.acceleration).norm() < 1e-3, "acceleration at {progress}");
    }
    // The travel along the ground is done by `travel` of the swing; the rest is straight down.
    let done = at(travel);
    let along = |p: Vector3<f64>| p - p.dot(&up) * up;
    assert!((along(done.position - start) - along(end - start)).norm() < 1e-12);
    for progress in [0.8, 0.9, 0.99] {
        let late = at(progress);
        assert!(
            (along(late.position - end)).norm() < 1e-12 && along(late.velocity).norm() < 1e-12,
            "{progress}: {late:?}"
        );
        assert!(late.velocity.dot(&up) < 0.0, "descending at {progress}");
    }
    assert!((at(1.0).position - end).norm() < 1e-12 && at(1.0).velocity.norm() < 1e-12);
}

#[test]
fn the_inertial_feed_forward_is_the_leg_inertia_times_the_joint_accelerations_asked() {
    let jacobian = Matrix3::new(0.0, -0.6, -0.3, 0.6, 0.0, 0.0, 0.08, 0.1, 0.25);
    let inertia = Matrix3::new(1.2, 0.1, 0.05, 0.1, 0.9, 0.2, 0.05, 0.2, 0.3);
    let (drift, wanted) = (Vector3::new(0.5, -0.2, 3.0), Vector3::new(10.0, 2.0, -30.0));
    // Undamped, the joint accelerations reproduce the foot's acceleration exactly.
    let tau = inertial_torques(&jacobian, &inertia, &drift, &wanted, 0.0);
    let qdd = inertia.try_inverse().unwrap() * tau;
    assert!((qdd - joint_accelerations(&jacobian, &drift, &wanted, 0.0)).norm() < 1e-9);
    assert!((jacobian * qdd + drift - wanted).norm() < 1e-9, "{}", jacobian * qdd + drift);
    // Damped, they are smaller, and bounded for a singular leg.
    let damped = inertia.try_inverse().unwrap()
        * inertial_torques(&jacobian, &inertia, &drift, &wanted, 0.02);
    assert!(damped.norm() < qdd.norm());
    let straight = Matrix3::new(0.0, -0.6, -0.3, 0.6, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert!(
        inertial_torques(&straight, &inertia, &drift, &wanted, 0.02).iter().all(|x| x.is_finite())
    );
}

#[test]
fn the_foothold_is_under_the_hip_plus_half_the_stride_plus_the_error_term() {
    let params = vehicle().swing;
    let hip = Vector3::new(1.0, 0.26, 0.0);
    let still = FootholdInputs {
        hip,
        base: Vector3::new(0.525, 0.0, 0.0),
        normal: Vector3::z(),
        velocity: Vector3::zeros(),
        desired_velocity: Vector3::zeros(),
        yaw_rate: 0.0,
        desired_yaw_rate: 0.0,
        height: 0.687,
        gravity: G,
        time_to_touchdown: 0.1,
        stance_duration: 0.25,
    };
    assert_eq!(foothold(&still, &params), hip);
    let moving = FootholdInputs {
        velocity: Vector3::new(0.6, 0.0, 0.0),
        desired_velocity: Vector3::new(0.8, 0.0, 0.0),
        ..still
    };
    // 0.6 * 0.1 carried + 0.8 * 0.125 half stride + 0.05 * (0.6 - 0.8) error.
    let expected = hip + Vector3::new(0.06 + 0.1 - 0.01, 0.0, 0.0);
    assert!((foothold(&moving, &params) - expected).norm() < 1e-12);
    let fast = FootholdInputs {
        desired_velocity: Vector3::new(3.0, 0.0, 0.0),
        velocity: Vector3::new(3.0, 0.0, 0.0),
        time_to_touchdown: 0.0,
        ..still
    };
    assert!(
        ((foothold(&fast, &params) - hip).norm() - params.max_step).abs() < 1e-12,
        "the step is limited"
    );
}

#[test]
fn turning_the_foothold_follows_the_hip_around_the_turn() {
    let params = vehicle().swing;
    let (base, offset) = (Vector3::new(0.3, -0.2, 0.0), Vector3::new(0.475, 0.26, 0.0));
    // The hip's velocity w z x r for a yaw rate w.
    let spin = |w: f64| w * Vector3::new(-offset.y, offset.x, 0.0);
    let turning = FootholdInputs {
        hip: base + offset,
        base,
        normal: Vector3::z(),
        velocity: Vector3::zeros(),
        desired_velocity: Vector3::zeros(),
        yaw_rate: 0.5,
        desired_yaw_rate: 0.5,
        height: 0.687,
        gravity: G,
        time_to_touchdown: 0.1,
        stance_duration: 0.25,
    };
    // Turning on the spot: the hip turns 0.05 rad by touchdown, and the foot lands half the
    // hip's stance travel ahead of it along the turn.
    let turn = Rotation3::from_euler_angles(0.0, 0.0, 0.05);
    let expected = base + turn * (offset + spin(0.5) * 0.125);
    assert!((foothold(&turning, &params) - expected).norm() < 1e-12);
    // Turning slower than asked: the yaw-rate error is stepped towards, as a speed error is.
    let slow = FootholdInputs { yaw_rate: 0.4, ..turning };
    let turn = Rotation3::from_euler_angles(0.0, 0.0, 0.04);
    let expected =
        base + turn * (offset + spin(0.5) * 0.125 + params.velocity_gain * (spin(0.4) - spin(0.5)));
    assert!((foothold(&slow, &params) - expected).norm() < 1e-12);
    // Trotting round a turn: the torso travels along the arc of radius v / w, and the foot is
    // placed outward by h / g times the centripetal acceleration v w.
    let (v, w, t): (f64, f64, f64) = (0.3, 0.5, 0.1);
    let arcing = FootholdInputs {
        velocity: Vector3::new(v, 0.0, 0.0),
        desired_velocity: Vector3::new(v, 0.0, 0.0),
        ..turning
    };
    let turn = Rotation3::from_euler_angles(0.0, 0.0, w * t);
    let arc = Vector3::new((w * t).sin(), 1.0 - (w * t).cos(), 0.0) * (v / w);
    let outward = Vector3::new(0.0, -v * w * 0.687 / G, 0.0);
    let stride = (Vector3::new(v, 0.0, 0.0) + spin(w)) * 0.125;
    let expected = base + arc + turn * (offset + stride + outward);
    let got = foothold(&arcing, &params);
    assert!((got - expected).norm() < 1e-12, "{got} against {expected}");
    // Without a turn the rule is the straight one.
    let straight = FootholdInputs { yaw_rate: 0.0, desired_yaw_rate: 0.0, ..arcing };
    let expected = base + offset + Vector3::new(v * t + v * 0.125, 0.0, 0.0);
    assert!((foothold(&straight, &params) - expected).norm() < 1e-12);
}

#[test]
fn the_desired_heading_integrates_the_yaw_rate_and_is_dragged_past_its_bound() {
    let mut hold = HeadingHold::new();
    assert_eq!(hold.desired(), None);
    // The first update takes the torso's heading, whatever the yaw rate says.
    assert_eq!(hold.update(0.3, 0.5, 0.1), 0.0);
    assert_eq!(hold.desired(), Some(0.3));
    // Then it integrates the command: 0.5 rad/s over 0.1 s ahead of a torso that did not turn.
    assert!((hold.update(0.3, 0.5, 0.1) - 0.05).abs() < 1e-12);
    // The error is the short way round across +-pi.
    let mut across = HeadingHold::new();
    across.update(3.1, 0.0, 0.0);
    let error = across.update(-3.1, 0.0, 0.01);
    assert!((error - (6.2 - std::f64::consts::TAU)).abs() < 1e-12, "{error}");
    // A push that turns the torso by 1 rad: the error is bounded, the desired heading dragged.
    let mut pushed = HeadingHold::new();
    pushed.update(0.0, 0.0, 0.0);
    assert_eq!(pushed.update(1.0, 0.0, 0.001), -MAX_HEADING_ERROR);
    assert!((pushed.desired().unwrap() - (1.0 - MAX_HEADING_ERROR)).abs() < 1e-12);
    // A reset takes the heading afresh.
    pushed.reset();
    assert_eq!(pushed.update(-2.0, 0.0, 0.01), 0.0);
    assert_eq!(pushed.desired(), Some(-2.0));
    assert!((wrap(7.0) - (7.0 - std::f64::consts::TAU)).abs() < 1e-12 && wrap(-0.5) == -0.5);
}

fn level_frame(
    roll: f64,
    pitch: f64,
    velocity: Vector3<f64>,
    omega: Vector3<f64>,
    height: f64,
) -> TorsoFrame {
    let r = Rotation3::from_euler_angles(roll, pitch, 0.3).into_inner();
    TorsoFrame::new(&r, &Vector3::new(0.0, 0.0, height), &velocity, &omega, &Terrain::default())
}

#[test]
fn the_task_space_pd_pushes_back_on_every_error() {
    let gains = TorsoGains::default();
    // Speeds small enough that the acceleration asked stays under `max_acceleration`.
    let command = Command { forward_speed: 0.1, lateral_speed: -0.05, yaw_rate: 0.1, ..stand() };
    let frame = level_frame(0.05, -0.04, Vector3::zeros(), Vector3::zeros(), 0.687);
    assert!((frame.roll - 0.05).abs() < 1e-12 && (frame.pitch + 0.04).abs() < 1e-12);
    let acc = task_space_acceleration(&gains, &frame, &command, 0.0);
    let local_ang = frame.axes.transpose() * acc.angular;
    let local_lin = frame.axes.transpose() * acc.linear;
    assert!(
        (local_ang.x + 1500.0 * 0.05).abs() < 1e-9 && (local_ang.y - 600.0 * 0.04).abs() < 1e-9
    );
    assert!((local_ang.z - 10.0 * 0.1).abs() < 1e-9, "eq. 13's first y row is the yaw-rate loop");
    // The heading hold adds its spring to that row.
    let held =
        frame.axes.transpose() * task_space_acceleration(&gains, &frame, &command, 0.02).angular;
    assert!((held.z - (10.0 * 0.1 + 25.0 * 0.02)).abs() < 1e-9, "{held}");
    assert!((held.xy() - local_ang.xy()).norm() < 1e-12, "and to no other");
    assert!(
        (local_lin - Vector3::new(gains.forward * 0.1, gains.lateral * -0.05, 0.0)).norm() < 1e-9
    );
    // A large speed error asks at most `max_acceleration` along the ground, in its direction.
    let fast = Command { forward_speed: 0.8, lateral_speed: -0.2, ..stand() };
    let local = frame.axes.transpose() * task_space_acceleration(&gains, &frame, &fast, 0.0).linear;
    assert!((local.xy().norm() - gains.max_acceleration).abs() < 1e-9, "{local}");
    assert!((local.y / local.x - (gains.lateral * -0.2) / (gains.forward * 0.8)).abs() < 1e-9);
}

#[test]
fn on_a_slope_the_frame_follows_the_ground() {
    let slope: f64 = 0.1;
    let terrain = Terrain { height: 0.5, slope, roughness: 0.0 };
    // A torso pitched parallel to the slope (nose up is a negative pitch about y).
    let r = Rotation3::from_euler_angles(0.0, -slope, 0.0).into_inner();
    let frame = TorsoFrame::new(
        &r,
        &Vector3::new(2.0, 0.0, 1.2),
        &Vector3::new(slope.cos(), 0.0, slope.sin()),
        &Vector3::zeros(),
        &terrain,
    );
    assert!(
        frame.roll.abs() < 1e-12 && frame.pitch.abs() < 1e-12,
        "parallel to the slope is level"
    );
    assert!(
        (frame.velocity - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12,
        "moving up the slope at 1 m/s"
    );
    assert!((frame.height - 0.7 * slope.cos()).abs() < 1e-12);
    let ahead = frame.above_ground(&Vector3::new(3.0, 0.0, 0.0), 0.0);
    assert!((ahead.z - (0.5 + slope.tan())).abs() < 1e-12, "the ground rises ahead");
}

#[test]
fn vmc_compensates_a_fixed_weight_and_distributes_it() {
    let params = vehicle().vmc;
    let frame = level_frame(0.0, 0.0, Vector3::zeros(), Vector3::zeros(), 0.687);
    let gravity = Vector3::new(0.0, 0.0, -G);
    let w = vmc::virtual_wrench(&params, &frame, &stand(), 0.0, &gravity);
    assert!(
        (w.linear - Vector3::new(0.0, 0.0, 210.0 * G)).norm() < 1e-9 && w.angular.norm() < 1e-9
    );
    let sagging = level_frame(0.0, 0.0, Vector3::zeros(), Vector3::zeros(), 0.657);
    let w_sag = vmc::virtual_wrench(&params, &sagging, &stand(), 0.0, &gravity);
    assert!((w_sag.linear.z - 210.0 * G - 20000.0 * 0.03).abs() < 1e-6, "the spring adds k dz");
    // The heading spring: 0.25 m l^2 / tau^2 = 0.25 m l g by rule, 292 N m/rad on the vehicle,
    // about the terrain normal.
    assert!((params.heading - 292.1).abs() < 0.1, "{}", params.heading);
    let turned = vmc::virtual_wrench(&params, &frame, &stand(), -0.1, &gravity);
    assert!((turned.angular - Vector3::new(0.0, 0.0, -0.1 * params.heading)).norm() < 1e-9);

    let feet = [(0.475, 0.26), (0.475, -0.26), (-0.475, 0.26), (-0.475, -0.26)]
        .map(|(x, y)| Vector3::new(x, y, -0.687));
    let problem = ContactProblem {
        wrench: w,
        com: Vector3::zeros(),
        feet,
        stance: [true, false, false, true],
        frame: Matrix3::identity(),
        legs: [centroidal::LegActuation::unlimited(); 4],
    };
    let qp = vehicle().qp;
    let forces = vmc::distribute(&problem, &qp);
    assert!(forces[1] == Vector3::zeros() && forces[2] == Vector3::zeros());
    assert!(
        (forces[0].z + forces[3].z - 210.0 * G).abs() < 0.5
            && (forces[0].z - forces[3].z).abs() < 0.5
    );
    // The other diagonal, whose swing feet include the last (RR): every foot's block is
    // regularised or pinned, so the system solves and RR is given nothing.
    let other = ContactProblem { stance: [false, true, true, false], ..problem };
    let forces = vmc::distribute(&other, &qp);
    assert!(forces[0] == Vector3::zeros() && forces[3] == Vector3::zeros(), "{forces:?}");
    assert!(
        (forces[1].z + forces[2].z - 210.0 * G).abs() < 0.5
            && (forces[1].z - forces[2].z).abs() < 0.5,
        "{forces:?}"
    );
    let pull = ContactProblem {
        wrench: Force::new(Vector3::new(0.0, 0.0, -500.0), Vector3::zeros()),
        ..problem
    };
    assert!(
        vmc::distribute(&pull, &qp).iter().all(|f| *f == Vector3::zeros()),
        "the ground cannot pull"
    );
}
