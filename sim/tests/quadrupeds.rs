//! Any described quadruped: its feet in leg order, standing under a joint PD without
//! diverging however light its feet, the paper's vehicle keeping its ground law exactly, a load
//! on the description's top face, and a diverging contact named.

mod common;

use sim::models::Description;
use sim::{Plant, PointKind, Scenario, SimError};
use spatial::{Data, ReferenceFrame, Vector3};

/// The default scenario with the built-in robot `name` and `json`'s other fields.
fn robot(name: &str, json: &str) -> Scenario {
    let fields = if json.is_empty() { String::new() } else { format!(", {json}") };
    common::scenario(&format!(r#"{{"model": {{"robot": {{"builtin": "{name}"}}}}{fields}}}"#))
}

/// How far a joint PD of stiffness `kp` (N m/rad) and the ground let a standing robot sink
/// (m), from the statics at its standing posture: each leg's joints yield
/// `dq = (J^T f - g) / kp` under the generalized gravity `g` and the ground's force `f` (N,
/// world) at the foot's contact point (J: that point's translation over the leg's joints),
/// which lifts the foot `(J dq)_z` towards the base, and the foot sinks `depth` (m) into the
/// ground; the mean over the legs.
fn predicted_sag(plant: &Plant, kp: f64, force: &[Vector3; 4], depth: &[f64; 4]) -> f64 {
    let (model, description) = (plant.model(), plant.description().unwrap());
    let q = description.standing_configuration(model).unwrap();
    let mut data = Data::new(model);
    let gravity = spatial::generalized_gravity(model, &mut data, &q).unwrap().clone();
    let mut jacobian = spatial::nalgebra::Matrix6xX::zeros(model.nv());
    let legs = description.leg_joints(model).unwrap();
    let mut sag = 0.0;
    for (k, (leg, joints)) in description.legs.iter().zip(legs).enumerate() {
        let foot = model.frame_index(&leg.foot).unwrap();
        let aligned = ReferenceFrame::LocalWorldAligned;
        spatial::compute_frame_jacobian(model, &mut data, &q, foot, aligned, &mut jacobian)
            .unwrap();
        let below = Vector3::new(0.0, 0.0, -leg.foot_radius);
        let column = |c: usize| {
            let v = joints[c];
            let v = model.joints()[v].idx_v;
            let linear = Vector3::new(jacobian[(0, v)], jacobian[(1, v)], jacobian[(2, v)]);
            let angular = Vector3::new(jacobian[(3, v)], jacobian[(4, v)], jacobian[(5, v)]);
            linear + angular.cross(&below)
        };
        let dq: Vec<f64> = (0..3)
            .map(|c| (column(c).dot(&force[k]) - gravity[model.joints()[joints[c]].idx_v]) / kp)
            .collect();
        let lift: f64 = (0..3).map(|c| column(c).z * dq[c]).sum();
        sag += (lift + depth[k]) / 4.0;
    }
    sag
}

/// Stands `name` for 2 s under a joint PD on its standing posture; the settled base height
/// must be the standing height less the predicted sag, to 0.3 mm or a tenth of the sag.
fn stands(name: &str, kp: f64, kd: f64) {
    let mut plant = Plant::new(&robot(name, "")).unwrap();
    let standing = common::standing(&plant);
    let (feet, model) = (plant.foot_points().to_vec(), plant.model().clone());
    let mut data = Data::new(&model);
    let (mut force, mut depth, samples) = ([Vector3::zeros(); 4], [0.0; 4], 500);
    for tick in 0..2000 {
        let tau = common::pd(&plant, &standing, kp, kd);
        plant.step(&tau).unwrap_or_else(|e| panic!("{name}: {e}"));
        if tick >= 2000 - samples {
            spatial::forward_kinematics(&model, &mut data, plant.q()).unwrap();
            for (k, &i) in feet.iter().enumerate() {
                let p = &plant.contact_points()[i];
                let center = data.joint_placements()[p.joint].act_point(&p.local);
                depth[k] += (p.radius - center.z) / samples as f64;
                force[k] += plant.ground_contacts()[i].force / samples as f64;
            }
        }
    }
    let target = plant.description().unwrap().standing_height;
    let (height, sag) = (plant.base_height().unwrap(), predicted_sag(&plant, kp, &force, &depth));
    println!(
        "{name} ({:.2} kg), PD {kp} N m/rad: base {:.2} mm below its standing height {target:.4} m; \
         predicted {:.2} mm (feet sink {:.3} mm under {:.1?} N)",
        model.total_mass(),
        (target - height) * 1e3,
        sag * 1e3,
        depth.iter().sum::<f64>() / 4.0 * 1e3,
        force.map(|f| f.z)
    );
    // To first order in the joints' yield: 0.3 mm, or a tenth of the sag.
    assert!(((target - height) - sag).abs() < (0.1 * sag).max(3e-4), "{name}: {height} m");
    assert_eq!(plant.observe().foot_contacts, [true; 4], "{name}");
}

/// Solo12 (2.5 kg, feet that move 37 g vertically and 26 g sideways): its mesh feet get
/// spheres at its foot frames, and their contact law is lowered to what the sub-step takes.
/// Regression: with the ground's parameters as they are, it diverged at 0.16 s.
#[test]
fn solo12_stands_on_spheres_at_its_foot_frames() {
    let plant = Plant::new(&robot("solo12", "")).unwrap();
    let names: Vec<&str> =
        plant.foot_points().iter().map(|&k| plant.contact_points()[k].name.as_str()).collect();
    assert_eq!(names, ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]);
    for (leg, &k) in plant.foot_points().iter().enumerate() {
        let p = &plant.contact_points()[k];
        assert_eq!((p.kind, p.leg), (PointKind::Foot, Some(leg)), "{}", p.name);
    }
    // The base is a mesh: the box below the description's top face gives the torso's corners.
    let corners = plant.contact_points().iter().filter(|p| p.kind == PointKind::BoxCorner).count();
    assert_eq!(corners, 8);
    stands("solo12", 20.0, 0.2);
}

#[test]
fn the_vehicle_stands() {
    stands("vehicle", common::KP, common::KD);
}

/// Go1's feet are collision spheres at its foot frames: they are used, not doubled.
#[test]
#[cfg_attr(debug_assertions, ignore = "2 s of a 148-point robot: run in release")]
fn go1_stands_on_its_own_foot_spheres() {
    let plant = Plant::new(&robot("go1", "")).unwrap();
    assert!(plant.contact_points().iter().all(|p| p.kind != PointKind::Foot));
    for (leg, &k) in plant.foot_points().iter().enumerate() {
        let p = &plant.contact_points()[k];
        assert_eq!((p.kind, p.leg, p.radius), (PointKind::Sphere, Some(leg), 0.02), "{}", p.name);
    }
    stands("go1", 300.0, 2.0);
}

/// HyQ's model orders its legs LF, LH, RF, RH; the observation gives them as FL, FR, RL, RR.
#[test]
fn foot_contacts_come_in_leg_order_whatever_the_model_order() {
    let mut plant = Plant::new(&robot("hyq", "")).unwrap();
    let names: Vec<&str> =
        plant.foot_points().iter().map(|&k| plant.contact_points()[k].name.as_str()).collect();
    assert_eq!(names, ["lf_foot", "rf_foot", "lh_foot", "rh_foot"]);
    // Lift the front left foot (the model's first leg) and stand on the other three.
    let mut target = common::standing(&plant);
    let lf = plant.actuated_joints().iter().position(|j| j == "lf_kfe_joint").unwrap();
    target[lf] -= 0.6;
    for _ in 0..50 {
        let tau = common::pd(&plant, &target, 2000.0, 30.0);
        plant.step(&tau).unwrap();
    }
    println!("HyQ, front left foot lifted: foot contacts {:?}", plant.observe().foot_contacts);
    assert_eq!(plant.observe().foot_contacts, [false, true, true, true]);
}

/// The vehicle's feet (1.39 kg sideways, 4.28 kg vertically at their contact point) keep the
/// ground's parameters exactly: no lowered gain acts on them even when stomping with the 60 kg
/// load on (the hardest contact of tests/substep.rs, 3.9 kN peaks).
#[test]
#[cfg_attr(debug_assertions, ignore = "1 s of stomping: run in release")]
fn the_vehicle_s_feet_keep_the_ground_law_when_stomping_with_the_load() {
    let scenario = common::scenario(
        r#"{"events": [{"type": "load_drop", "time": 0.0, "mass": 60, "size": [0.6, 0.3, 0.2], "drop_height": 0.0}]}"#,
    );
    let mut plant = Plant::new(&scenario).unwrap();
    let standing = common::standing(&plant);
    let (mut peak, mut lowered) = (0.0f64, 0);
    for _ in 0..1000 {
        let tau = common::pd(&plant, &common::stomp(&plant, &standing), 3000.0, 60.0);
        plant.step(&tau).unwrap();
        for &k in plant.foot_points() {
            let report = &plant.ground_contacts()[k];
            peak = peak.max(report.force.z);
            lowered += usize::from(report.lowered);
        }
    }
    println!(
        "stomping with the load: peak foot force {peak:.0} N, periods with a lowered gain {lowered}"
    );
    assert!(peak > 3000.0 && lowered == 0);
}

/// Go1's top face is its trunk box's (0.3762 x 0.0935 m, 0.057 m above the trunk's origin),
/// whatever its nine other boxes: a load lands on it and rests there.
#[test]
#[cfg_attr(debug_assertions, ignore = "2 s of a 148-point robot: run in release")]
fn a_load_lands_on_go1_s_trunk_and_rests() {
    let go1 = Description::builtin("go1").unwrap();
    let face = &go1.top_face;
    assert!((face.center[2] - 0.057).abs() < 1e-9, "{face:?}");
    assert!((face.size[0] - 0.3762).abs() < 1e-9 && (face.size[1] - 0.0935).abs() < 1e-9);
    let size = face.load_size();
    let drop = format!(
        r#""events": [{{"type": "load_drop", "time": 0.2, "mass": 3, "size": {size:?}, "drop_height": 0.05}}]"#
    );
    let mut plant = Plant::new(&robot("go1", &drop)).unwrap();
    let standing = common::standing(&plant);
    let on_trunk = |plant: &Plant| {
        let load = plant.load().unwrap();
        load.position - Vector3::new(plant.q()[0], plant.q()[1], plant.q()[2])
    };
    let (mut on_since, mut before) = (None, Vector3::zeros());
    for tick in 0..2000 {
        let tau = common::pd(&plant, &standing, 300.0, 2.0);
        let report = plant.step(&tau).unwrap();
        match (report.load_on, on_since) {
            (true, None) => on_since = Some(report.time),
            (false, _) => on_since = None,
            _ => {}
        }
        if tick == 1499 {
            before = on_trunk(&plant);
        }
    }
    let load = plant.load().unwrap();
    let gap = load.position.z - size[2] / 2.0 - (plant.q()[2] + face.center[2]);
    let creep = (on_trunk(&plant) - before).norm();
    println!(
        "3 kg {size:.3?} m on Go1: on the trunk since {on_since:?} s, its bottom {:.3} mm from the \
         face, moved {creep:.1e} m on it over the last 0.5 s; the trunk carries {:.2} N",
        gap * 1e3,
        -plant.report().load_force.z
    );
    assert!(on_since.is_some_and(|t| t < 0.5) && gap.abs() < 1e-3 && creep < 1e-3);
    assert!((plant.report().load_force.z + 3.0 * 9.81).abs() < 0.05 * 3.0 * 9.81);
}

/// When the run stops on too much energy, the error names the contact that pushed hardest.
#[test]
fn a_divergence_names_the_strongest_contact() {
    // A bound no moving robot stays under: it fires as Solo12, released 0.1 mm into the
    // ground, is pushed out by its feet.
    let json = r#""integration": {"divergence_speed": 1e-3}, "initial": {"base_height": 0.2551}"#;
    let mut plant = Plant::new(&robot("solo12", json)).unwrap();
    let err = (0..100).find_map(|_| plant.step(&[0.0; 12]).err()).expect("the run should stop");
    println!("{err}");
    assert!(
        matches!(&err, SimError::Divergence { reason, .. } if reason.contains("strongest contact is 'FL_FOOT'")),
        "{err:?}"
    );
}

/// The robot of a scenario: a built-in name, a description given in full (the same plant),
/// or a bare URDF (no legs: its collision spheres are its feet, in model order, and it starts
/// at its neutral posture with its lowest contact point on the ground).
#[test]
fn a_robot_is_a_built_in_a_description_or_a_bare_urdf() {
    let vehicle = Description::builtin("vehicle").unwrap();
    let described =
        format!(r#"{{"model": {{"robot": {{"description": {}}}}}}}"#, vehicle.to_json());
    let described = common::scenario(&described);
    assert_eq!(Scenario::from_json(&described.to_json()).unwrap(), described);
    let (mut a, mut b) =
        (Plant::new(&Scenario::default()).unwrap(), Plant::new(&described).unwrap());
    let standing = common::standing(&a);
    for _ in 0..20 {
        let tau = common::pd(&a, &standing, common::KP, common::KD);
        a.step(&tau).unwrap();
        b.step(&tau).unwrap();
    }
    assert_eq!(a.q(), b.q());
    assert_eq!(a.description(), Some(&vehicle));

    let bare = common::scenario(r#"{"model": {"robot": {"urdf": {"builtin": "vehicle"}}}}"#);
    let plant = Plant::new(&bare).unwrap();
    assert!(plant.description().is_none());
    let feet: Vec<&sim::ContactPoint> =
        plant.foot_points().iter().map(|&k| &plant.contact_points()[k]).collect();
    assert_eq!(
        feet.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
        ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]
    );
    assert!(feet.iter().all(|p| p.leg.is_none() && p.kind == PointKind::Sphere));
    assert!(plant.q()[7..].iter().all(|&x| x == 0.0), "the neutral posture");
    let model = plant.model();
    let mut data = Data::new(model);
    spatial::forward_kinematics(model, &mut data, plant.q()).unwrap();
    let lowest = plant
        .contact_points()
        .iter()
        .map(|p| data.joint_placements()[p.joint].act_point(&p.local).z - p.radius)
        .fold(f64::INFINITY, f64::min);
    println!(
        "bare vehicle URDF, straight legs: base at {:.4} m, lowest point at {lowest:.1e} m",
        plant.q()[2]
    );
    assert!(lowest.abs() < 1e-12);
}

/// A limp Solo12 folds onto the box below its top face and lies still. Regression: with the
/// ground's parameters unlowered, a corner of that box (a light 2.5 kg torso on 8 points) went
/// 4.8 cm into the ground at 0.23 s.
#[test]
fn a_limp_solo12_collapses_onto_its_torso_and_lies_still() {
    let mut plant = Plant::new(&robot("solo12", "")).unwrap();
    for _ in 0..2000 {
        plant.step(&[0.0; 12]).unwrap();
    }
    let model = plant.model().clone();
    let energy =
        spatial::kinetic_energy(&model, &mut Data::new(&model), plant.q(), plant.v()).unwrap();
    let touching: Vec<&str> =
        plant.ground_contacts().iter().filter(|c| c.in_contact).map(|c| c.name.as_str()).collect();
    println!(
        "Solo12 limp for 2 s: base origin {:.2} mm above the ground, kinetic energy {energy:.1e} J, touching {touching:?}",
        plant.base_height().unwrap() * 1e3
    );
    assert!(touching.iter().any(|n| n.contains("corner")) && energy < 1e-4);
    assert!(plant.base_height().unwrap() > -1e-3);
}
