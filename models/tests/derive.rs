//! `Description::derive` and `Description::builtin` on the built-in URDFs and on variants of
//! the vehicle's URDF (renamed, reordered, broken), and the description JSON's refusals.

use models::spatial::{self, Data, Model, Vector3};
use models::{Description, Error, LEG_NAMES, STANDING_REACH, UrdfSource, vehicle};

/// What a derived description must hold: the legs' URDF joints and the standing height's range.
struct Expected {
    joints: [[String; 3]; 4],
    height: (f64, f64),
    foot_radius: f64,
    /// Front knees behind the hip-foot line and rear knees in front (else all behind).
    x_shaped: bool,
}

/// A robot at its standing configuration, the base at `standing_height` and level.
struct Standing {
    model: Model,
    data: Data,
    desc: Description,
}

impl Standing {
    fn new(desc: Description) -> Standing {
        let model = desc.model().expect("the model accepts its derived description");
        let mut data = Data::new(&model);
        let q = desc.standing_configuration(&model).unwrap();
        spatial::forward_kinematics(&model, &mut data, &q).unwrap();
        Standing { model, data, desc }
    }

    /// World position of the origin of the joint `joints[k]` of leg `leg`.
    fn joint(&self, leg: usize, k: usize) -> Vector3 {
        let index = self.model.joint_index(&self.desc.legs[leg].joints[k]).unwrap();
        self.data.joint_placements()[index].translation
    }

    /// World position of leg `leg`'s foot frame.
    fn foot(&self, leg: usize) -> Vector3 {
        let frame = self.model.frame_index(&self.desc.legs[leg].foot).unwrap();
        spatial::frame_placement(&self.model, &self.data, frame).unwrap().translation
    }

    /// Whether leg `leg`'s knee is behind the line from its hip-flexion origin to its foot.
    fn knee_behind(&self, leg: usize) -> bool {
        let (h, k, f) = (self.joint(leg, 1), self.joint(leg, 2), self.foot(leg));
        k.x < h.x + (k.z - h.z) / (f.z - h.z) * (f.x - h.x)
    }
}

/// The foot positions of `desc` at the neutral configuration, in the base frame.
fn neutral_feet(desc: &Description) -> [Vector3; 4] {
    let model = desc.model().unwrap();
    let mut data = Data::new(&model);
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(&model, &mut q).unwrap();
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    std::array::from_fn(|k| {
        let frame = model.frame_index(&desc.legs[k].foot).unwrap();
        spatial::frame_placement(&model, &data, frame).unwrap().translation
    })
}

/// The URDF joint names `{leg}_{joint}{suffix}` of each leg.
fn named(legs: [&str; 4], joints: [&str; 3], suffix: &str) -> [[String; 3]; 4] {
    legs.map(|leg| joints.map(|joint| format!("{leg}_{joint}{suffix}")))
}

fn check(desc: &Description, expected: &Expected) {
    let name = &desc.name;
    for (leg, (joints, leg_name)) in desc.legs.iter().zip(expected.joints.iter().zip(LEG_NAMES)) {
        assert_eq!(leg.name, leg_name);
        assert_eq!(&leg.joints, joints, "{name} {leg_name}");
        assert!((leg.foot_radius - expected.foot_radius).abs() < 1e-5, "{name}: {leg:?}");
        assert_eq!((leg.effort, leg.range), (None, None));
    }
    let (low, high) = expected.height;
    assert!((low..high).contains(&desc.standing_height), "{name}: {}", desc.standing_height);
    assert_eq!(Description::from_json(&desc.to_json()).unwrap(), *desc, "{name}");
    assert!(desc.contact_spheres.is_empty() && desc.controller.is_empty());

    let neutral = neutral_feet(desc);
    let at = Standing::new(desc.clone());
    for (leg, neutral_foot) in neutral.iter().enumerate() {
        let limits = |k: usize| {
            let joint = at.model.joint_index(&desc.legs[leg].joints[k]).unwrap();
            at.model.joints()[joint].limits
        };
        for (k, &value) in desc.legs[leg].standing.iter().enumerate() {
            assert!((limits(k).lower..=limits(k).upper).contains(&value), "{name} {leg} {k}");
        }
        // The abduction held at 0, the foot sphere on the ground (world z = its radius), the
        // foot directly below the hip-flexion joint with its neutral lateral offset.
        assert_eq!(desc.legs[leg].standing[0], 0.0);
        let (foot, hip) = (at.foot(leg), at.joint(leg, 1));
        assert!((foot.z - desc.legs[leg].foot_radius).abs() < 1e-9, "{name} {leg}: {foot:?}");
        assert!((foot.x - hip.x).abs() < 1e-6, "{name} {leg}: foot {foot:?}, hip {hip:?}");
        assert!((foot.y - neutral_foot.y).abs() < 1e-6, "{name} {leg}: {foot:?}");
        let front = leg < 2;
        let behind = !expected.x_shaped || front;
        assert_eq!(at.knee_behind(leg), behind, "{name} {}", LEG_NAMES[leg]);
    }
}

#[test]
fn go1_derives() {
    let go1 = Description::builtin("go1").unwrap();
    let joints = named(LEG_NAMES, ["hip", "thigh", "calf"], "_joint");
    check(&go1, &Expected { joints, height: (0.25, 0.35), foot_radius: 0.02, x_shaped: false });
    // Thigh and calf 0.213 m: the foot 0.75 x 0.426 m below the hip, the hip at z = 0.
    assert!((go1.standing_height - (STANDING_REACH * 0.426 + 0.02)).abs() < 1e-12);
    let [_, thigh, calf] = go1.legs[0].standing;
    assert!((thigh - STANDING_REACH.acos()).abs() < 1e-9 && (calf + 2.0 * thigh).abs() < 1e-9);
    // The trunk box (0.3762 x 0.0935 x 0.114), not the IMU's or a camera's.
    assert_eq!(go1.top_face.center, [0.0, 0.0, 0.057]);
    assert_eq!(go1.top_face.size, [0.3762, 0.0935]);
    assert_eq!(go1.top_face.depth, 0.057);
    assert_eq!(
        go1.legs.each_ref().map(|l| l.foot.as_str()),
        ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]
    );
}

#[test]
fn a1_derives() {
    let a1 = Description::builtin("a1").unwrap();
    let joints = named(LEG_NAMES, ["hip", "thigh", "calf"], "_joint");
    check(&a1, &Expected { joints, height: (0.25, 0.35), foot_radius: 0.02, x_shaped: false });
    assert_eq!(a1.top_face.size, [0.267, 0.194]);
}

#[test]
fn solo12_derives() {
    let solo = Description::builtin("solo12").unwrap();
    let joints = named(["FL", "FR", "HL", "HR"], ["HAA", "HFE", "KFE"], "");
    // Mesh feet: the solid sphere of FL_FOOT's inertial (6.94 g, mean moment 6.47e-7 kg m^2).
    let expected = Expected { joints, height: (0.2, 0.3), foot_radius: 0.015268, x_shaped: true };
    check(&solo, &expected);
    assert_eq!(solo.legs[0].foot, "FL_FOOT");
    // Mesh torso: the box of the base's inertia, about 0.45 x 0.24 x 0.046 m.
    let face = &solo.top_face;
    assert_eq!([face.center[0], face.center[1]], [0.0, 0.0]);
    assert!((face.size[0] - 0.4452).abs() < 1e-3 && (face.size[1] - 0.2402).abs() < 1e-3);
    assert!((face.depth - 0.0229).abs() < 1e-3 && (face.center[2] - face.depth).abs() < 1e-12);
}

#[test]
fn anymal_c_derives() {
    let anymal = Description::builtin("anymal_c").unwrap();
    let joints = named(["LF", "RF", "LH", "RH"], ["HAA", "HFE", "KFE"], "");
    // The foot frame is 22.5 mm below the centre of the 30 mm foot sphere: the sphere about
    // the frame inscribed in it has 7.5 mm.
    let expected = Expected { joints, height: (0.45, 0.6), foot_radius: 0.0075, x_shaped: true };
    check(&anymal, &expected);
    assert_eq!(anymal.top_face.size, [0.58, 0.14]);
    let [_, hfe, kfe] = anymal.legs[0].standing;
    assert!(hfe > 0.4 && kfe < -0.8, "{hfe} {kfe}");
}

#[test]
fn hyq_derives() {
    let hyq = Description::builtin("hyq").unwrap();
    let joints = named(["lf", "rf", "lh", "rh"], ["haa", "hfe", "kfe"], "_joint");
    let expected = Expected { joints, height: (0.5, 0.7), foot_radius: 0.02175, x_shaped: true };
    check(&hyq, &expected);
}

/// The vehicle's own URDF, derived rather than read from `robots/vehicle.json`.
fn derived_vehicle(text: &str) -> models::Result<Description> {
    Description::derive("vehicle", UrdfSource::Text(text.to_string()))
}

#[test]
fn the_vehicle_urdf_derives_its_legs() {
    let derived = derived_vehicle(vehicle::URDF).unwrap();
    let builtin = Description::builtin("vehicle").unwrap();
    for (d, b) in derived.legs.iter().zip(&builtin.legs) {
        assert_eq!((&d.joints, &d.foot, d.foot_radius), (&b.joints, &b.foot, b.foot_radius));
    }
    let face = |d: &Description| (d.top_face.center, d.top_face.size, d.top_face.depth);
    assert_eq!(face(&derived), face(&builtin));
    let joints = named(LEG_NAMES, ["hip_roll", "hip_pitch", "knee"], "");
    let expected = Expected { joints, height: (0.5, 0.7), foot_radius: 0.03, x_shaped: false };
    check(&derived, &expected);
    // Thigh 0.31 m, shank 0.30 m, the hip-pitch axis 0.09 m below the torso origin.
    let depth = STANDING_REACH * 0.61;
    assert!((derived.standing_height - (0.09 + depth + 0.03)).abs() < 1e-12);
    let (l2, l3) = (0.31_f64, 0.30_f64);
    let knee =
        -(std::f64::consts::PI - ((l2 * l2 + l3 * l3 - depth * depth) / (2.0 * l2 * l3)).acos());
    let hip = ((l2 * l2 + depth * depth - l3 * l3) / (2.0 * l2 * depth)).acos();
    for leg in &derived.legs {
        assert!((leg.standing[1] - hip).abs() < 1e-9 && (leg.standing[2] - knee).abs() < 1e-9);
    }
}

/// `text` with every quoted string in `renames` replaced.
fn renamed(text: &str, renames: &[(String, String)]) -> String {
    let mut out = text.to_string();
    for (from, to) in renames {
        out = out.replace(&format!("\"{from}\""), &format!("\"{to}\""));
    }
    out
}

/// Every quoted name of the vehicle's URDF that starts with one of the leg prefixes.
fn leg_names(text: &str) -> Vec<String> {
    let mut names: Vec<String> = text
        .split('"')
        .skip(1)
        .step_by(2)
        .filter(|s| ["FL_", "FR_", "RL_", "RR_"].iter().any(|p| s.starts_with(p)))
        .map(String::from)
        .collect();
    names.sort();
    names.dedup();
    names
}

#[test]
fn meaningless_names_derive_the_same_legs() {
    // Each leg name becomes a token from a small generator, unrelated to the leg or its order.
    let mut state = 0x2545_f491_u64;
    let mut token = || {
        state =
            state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        format!("j{:08x}", state >> 32)
    };
    let mut renames: Vec<(String, String)> =
        leg_names(vehicle::URDF).into_iter().map(|n| (n, token())).collect();
    renames.push(("torso".into(), token()));
    let text = renamed(vehicle::URDF, &renames);
    assert!(!text.contains("\"FL_") && !text.contains("\"torso\""));
    let original = derived_vehicle(vehicle::URDF).unwrap();
    let scrambled = derived_vehicle(&text).unwrap();
    let back = |name: &str| renames.iter().find(|(_, t)| t == name).unwrap().0.clone();
    for (o, s) in original.legs.iter().zip(&scrambled.legs) {
        assert_eq!(o.joints, s.joints.clone().map(|j| back(&j)));
        assert_eq!(o.foot, back(&s.foot));
        assert_eq!(o.standing, s.standing);
    }
    let (a, b) = (Standing::new(original), Standing::new(scrambled));
    for leg in 0..4 {
        assert!((a.foot(leg) - b.foot(leg)).norm() < 1e-12, "{leg}");
    }
}

#[test]
fn anymal_style_prefixes_map_to_positions() {
    let prefixes = [("FL_", "LF_"), ("FR_", "RF_"), ("RL_", "LH_"), ("RR_", "RH_")];
    let renames: Vec<(String, String)> = leg_names(vehicle::URDF)
        .into_iter()
        .map(|n| {
            let (from, to) = prefixes.iter().find(|(p, _)| n.starts_with(p)).unwrap();
            (n.clone(), n.replacen(from, to, 1))
        })
        .collect();
    let desc = derived_vehicle(&renamed(vehicle::URDF, &renames)).unwrap();
    let knees = desc.legs.each_ref().map(|l| l.joints[2].as_str());
    assert_eq!(knees, ["LF_knee", "RF_knee", "LH_knee", "RH_knee"]);
}

/// The vehicle's URDF with the first `from` after `anchor` replaced by `to`.
fn edited(anchor: &str, from: &str, to: &str) -> String {
    let at = vehicle::URDF.find(anchor).expect("anchor");
    let offset = vehicle::URDF[at..].find(from).expect("text after anchor") + at;
    format!("{}{to}{}", &vehicle::URDF[..offset], &vehicle::URDF[offset + from.len()..])
}

/// The message of the refusal to derive the vehicle edited as `text`.
fn refusal(text: &str) -> String {
    match derived_vehicle(text) {
        Err(e @ Error::Model(_)) => e.to_string(),
        Err(e) => panic!("expected Error::Model, got {e:?}"),
        Ok(desc) => panic!("expected a refusal, got legs {:?}", desc.legs),
    }
}

/// The vehicle's URDF without the elements named with `prefix` (leg RR's joints and links).
fn without_leg(prefix: &str) -> String {
    let mut text = vehicle::URDF.to_string();
    for tag in ["joint", "link"] {
        while let Some(start) = text.find(&format!("<{tag} name=\"{prefix}")) {
            let end = text[start..].find(&format!("</{tag}>")).unwrap() + start + tag.len() + 3;
            text.replace_range(start..end, "");
        }
    }
    text
}

#[test]
fn three_legs_are_refused() {
    let message = refusal(&without_leg("RR_"));
    assert!(message.contains("found 3 legs"), "{message}");
    for first in ["'FL_hip_roll'", "'FR_hip_roll'", "'RL_hip_roll'", "four"] {
        assert!(message.contains(first), "{message}");
    }
}

#[test]
fn a_leg_of_two_joints_is_refused() {
    let message = refusal(&edited("<joint name=\"FL_knee\"", "\"revolute\"", "\"fixed\""));
    assert!(
        message.contains(
            "'FL_hip_roll' starts a chain of 2 moving joints ('FL_hip_roll', 'FL_hip_pitch'): a \
             leg needs three"
        ),
        "{message}"
    );
}

#[test]
fn a_leg_without_a_leaf_is_refused() {
    // The foot at the knee: nothing of the shank lies beyond the knee joint.
    let message = refusal(&edited("<joint name=\"FL_foot_fixed\"", "0 0 -0.3", "0 0 0"));
    assert!(message.contains("has no leaf: no frame beyond its last joint 'FL_knee'"), "{message}");
}

#[test]
fn two_floating_bases_are_refused() {
    let message = refusal(&edited("<joint name=\"FL_knee\"", "\"revolute\"", "\"floating\""));
    assert!(message.contains("'FL_knee' is a floating joint"), "{message}");
    assert!(message.contains("two floating bases"), "{message}");
}

#[test]
fn other_trees_are_refused() {
    // A fourth moving joint at the ankle.
    let text = edited("<joint name=\"FL_foot_fixed\"", "\"fixed\"", "\"continuous\"");
    let message = refusal(&text);
    assert!(message.contains("'FL_hip_roll' starts a chain of 4 moving joints"), "{message}");
    assert!(message.contains("three per leg"), "{message}");
    // A continuous knee: two coordinates.
    let message = refusal(&edited("<joint name=\"FL_knee\"", "\"revolute\"", "\"continuous\""));
    assert!(message.contains("'FL_knee'") && message.contains("2 coordinates"), "{message}");
    // A branch at the thigh, and a joint that is no leg's.
    let extra = |parent: &str| {
        let joint = format!(
            "<joint name=\"extra\" type=\"continuous\"><parent link=\"{parent}\"/>\
             <child link=\"extra_link\"/></joint><link name=\"extra_link\"/></robot>"
        );
        vehicle::URDF.replace("</robot>", &joint)
    };
    let message = refusal(&extra("FL_thigh"));
    assert!(message.contains("branches at 'FL_hip_pitch' into 'FL_knee', 'extra'"), "{message}");
    let message = refusal(&extra("torso"));
    assert!(message.contains("joint 'extra' moves but belongs to no leg"), "{message}");
    // Two feet in the rear left quadrant.
    let message = refusal(&edited("<joint name=\"RR_hip_roll\"", "-0.475 -0.175", "-0.475 0.175"));
    assert!(message.contains("not one to each quadrant"), "{message}");
    assert!(
        message.contains("'RR_foot' (of 'RR_hip_roll') at (-0.4750, 0.0900, -0.7000)"),
        "{message}"
    );
    // A knee that cannot bend to the standing depth.
    let message = refusal(&edited("<joint name=\"FL_knee\"", "lower=\"-2.6\"", "lower=\"-0.2\""));
    assert!(message.contains("leg FL"), "{message}");
    assert!(message.contains("'FL_knee' = -1.4457, outside its limits [-0.2, 0]"), "{message}");
}

#[test]
fn description_json_refuses_an_unknown_key() {
    let go1 = Description::builtin("go1").unwrap().to_json();
    let typo = go1.replacen("\"foot_radius\"", "\"foot_raduis\"", 1);
    match Description::from_json(&typo) {
        Err(e @ Error::Parse(_)) => assert!(e.to_string().contains("foot_raduis"), "{e}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn description_json_refuses_a_joint_the_urdf_lacks() {
    let json = Description::builtin("go1").unwrap().to_json().replace("FL_calf_joint", "FL_knee");
    let desc = Description::from_json(&json).unwrap();
    let e = desc.model().unwrap_err();
    assert!(matches!(e, Error::UnknownName { .. }), "{e:?}");
    let message = e.to_string();
    assert!(message.contains("legs[FL].joints[2]") && message.contains("'FL_knee'"), "{message}");
}

#[test]
fn description_json_refuses_a_posture_outside_the_limits() {
    let mut desc = Description::builtin("go1").unwrap();
    desc.legs[2].standing[2] = 0.5; // the calf's limits are [-2.818, -0.888]
    let e = Description::from_json(&desc.to_json()).unwrap().model().unwrap_err();
    let message = e.to_string();
    assert!(message.contains("legs[RL].standing[2]"), "{message}");
    assert!(message.contains("'RL_calf_joint'") && message.contains("-2.818"), "{message}");
}
