//! Bad input gets a typed error that names the culprit (the link, the joint, the index, the
//! attribute): never a panic, never a hang.

use std::panic::{AssertUnwindSafe, catch_unwind};

use nalgebra::Matrix6xX;
use rand::SeedableRng;
use rand::rngs::SmallRng;
use spatial::urdf::{self, Root};
use spatial::{
    Data, Error, Inertia, InertiaCheck, JointKind, JointLimits, Matrix3, Model, ModelBuilder,
    ModelWarning, ReferenceFrame, SE3, Vector3,
};

// ------------------------------------------------------------------------------------------
// Helpers
// ------------------------------------------------------------------------------------------

/// A `<robot>` document around `body`.
fn robot(body: &str) -> String {
    format!(r#"<?xml version="1.0"?><robot name="r">{body}</robot>"#)
}

/// A link with a valid inertial.
fn link(name: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0 0 0.1"/><mass value="1"/>
           <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>"#
    )
}

/// A link whose `<inertial>` holds `inner` (mass, inertia, origin).
fn link_with_inertial(name: &str, inner: &str) -> String {
    format!(r#"<link name="{name}"><inertial>{inner}</inertial></link>"#)
}

/// A joint of URDF type `kind` from `parent` to `child`, with `extra` inside.
fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{extra}</joint>"#
    )
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    joint(
        name,
        "revolute",
        parent,
        child,
        r#"<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#,
    )
}

/// The error of loading `xml`, which must fail (and not panic).
fn load_err(xml: &str, root: Root) -> Error {
    match urdf::from_str(xml, root) {
        Ok(model) => {
            panic!("the URDF loaded ({} joints) but should not have:\n{xml}", model.joints().len())
        }
        Err(e) => e,
    }
}

/// The message of `e` names every one of `parts`.
#[track_caller]
fn assert_names(e: &Error, parts: &[&str]) {
    assert_names_str(&e.to_string(), parts);
}

/// `message` names every one of `parts`.
#[track_caller]
fn assert_names_str(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(message.contains(part), "the message {message:?} does not name {part:?}");
    }
}

/// The `Error::Urdf` message of loading `xml`, which must name `parts`.
#[track_caller]
fn assert_urdf_error(xml: &str, root: Root, parts: &[&str]) -> String {
    let e = load_err(xml, root);
    assert!(matches!(e, Error::Urdf(_)), "expected Error::Urdf, got {e:?}");
    assert_names(&e, parts);
    e.to_string()
}

/// The `Error::Model` message of loading `xml`, which must name `parts`.
#[track_caller]
fn assert_model_error(xml: &str, root: Root, parts: &[&str]) -> String {
    let e = load_err(xml, root);
    assert!(matches!(e, Error::Model(_)), "expected Error::Model, got {e:?}");
    assert_names(&e, parts);
    e.to_string()
}

/// A floating model where nq != nv: root_joint (nq 7, nv 6), a continuous joint (nq 2, nv 1)
/// and a revolute joint: nq = 10, nv = 8. Frames: the links, the joints.
fn floating_model() -> Model {
    let xml = robot(&format!(
        "{}{}{}{}{}",
        link("base"),
        link("upper"),
        link("lower"),
        joint("spin", "continuous", "base", "upper", r#"<axis xyz="0 0 1"/>"#),
        revolute("elbow", "upper", "lower"),
    ));
    let model = urdf::from_str(&xml, Root::FreeFlyer).unwrap();
    assert_eq!((model.nq(), model.nv()), (10, 8));
    model
}

fn neutral_q(model: &Model) -> Vec<f64> {
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(model, &mut q).unwrap();
    q
}

// ------------------------------------------------------------------------------------------
// Malformed documents
// ------------------------------------------------------------------------------------------

#[test]
fn xml_with_an_unclosed_tag_is_malformed() {
    assert_urdf_error(
        r#"<robot name="r"><link name="base"/>"#,
        Root::Fixed,
        &["malformed XML", "never closed"],
    );
    // An inner tag left open: roxmltree names the tags and says where (line:column).
    let m = assert_urdf_error(
        r#"<robot name="r"><link name="base"></robot>"#,
        Root::Fixed,
        &["malformed XML", "link", "robot"],
    );
    assert!(m.contains("1:"), "{m}");
    assert_urdf_error(
        r#"<robot name="r"><link name="base"/><joint name="j""#,
        Root::Fixed,
        &["malformed XML"],
    );
}

#[test]
fn text_that_is_not_xml_is_malformed() {
    assert_urdf_error("this is not XML at all", Root::Fixed, &["malformed XML"]);
    assert_urdf_error("", Root::Fixed, &["malformed XML"]);
}

#[test]
fn a_root_element_other_than_robot_is_refused() {
    assert_urdf_error(
        r#"<model name="r"><link name="base"/></model>"#,
        Root::Fixed,
        &["<model>", "<robot>"],
    );
}

#[test]
fn a_robot_without_links_is_refused() {
    assert_urdf_error(r#"<robot name="r"/>"#, Root::Fixed, &["no links"]);
}

#[test]
fn missing_required_attributes_and_tags_are_named() {
    assert_urdf_error(&robot("<link/>"), Root::Fixed, &["<link>", "'name'"]);
    let no_type = robot(&format!(
        r#"{}{}<joint name="j"><parent link="base"/><child link="b"/></joint>"#,
        link("base"),
        link("b")
    ));
    assert_urdf_error(&no_type, Root::Fixed, &["joint 'j'", "'type'"]);
    let no_parent = robot(&format!(
        r#"{}{}<joint name="j" type="fixed"><child link="b"/></joint>"#,
        link("base"),
        link("b")
    ));
    assert_urdf_error(&no_parent, Root::Fixed, &["joint 'j'", "<parent>"]);
    let no_child_link = robot(&format!(
        r#"{}{}<joint name="j" type="fixed"><parent link="base"/><child/></joint>"#,
        link("base"),
        link("b")
    ));
    assert_urdf_error(&no_child_link, Root::Fixed, &["joint 'j'", "<child>", "'link'"]);
    let no_mass = robot(&link_with_inertial(
        "b",
        r#"<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#,
    ));
    assert_urdf_error(&no_mass, Root::Fixed, &["link 'b'", "<mass>"]);
    let no_izz = robot(&link_with_inertial(
        "b",
        r#"<mass value="1"/><inertia ixx="1" iyy="1" ixy="0" ixz="0" iyz="0"/>"#,
    ));
    assert_urdf_error(&no_izz, Root::Fixed, &["link 'b'", "<inertia>", "'izz'"]);
    let no_geometry = robot(r#"<link name="b"><visual><origin xyz="0 0 0"/></visual></link>"#);
    assert_urdf_error(&no_geometry, Root::Fixed, &["link 'b'", "<visual>", "<geometry>"]);
    let odd_shape = robot(
        r#"<link name="b"><collision><geometry><cone radius="1"/></geometry></collision></link>"#,
    );
    assert_urdf_error(&odd_shape, Root::Fixed, &["link 'b'", "<cone>"]);
    let box_without_size =
        robot(r#"<link name="b"><visual><geometry><box/></geometry></visual></link>"#);
    assert_urdf_error(&box_without_size, Root::Fixed, &["link 'b'", "<box>", "'size'"]);
}

// ------------------------------------------------------------------------------------------
// Tree structure
// ------------------------------------------------------------------------------------------

#[test]
fn an_unknown_joint_type_names_the_joint_and_the_type() {
    let xml = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("hinge_1", "hinge", "base", "b", "")
    ));
    assert_urdf_error(&xml, Root::Fixed, &["joint 'hinge_1'", "'hinge'", "unknown type"]);
}

#[test]
fn a_joint_naming_a_missing_link_names_the_joint_and_the_link() {
    let child = robot(&format!("{}{}", link("base"), revolute("j", "base", "ghost")));
    assert_urdf_error(&child, Root::Fixed, &["joint 'j'", "link 'ghost'", "does not exist"]);
    let parent = robot(&format!("{}{}", link("base"), revolute("k", "phantom", "base")));
    assert_urdf_error(&parent, Root::Fixed, &["joint 'k'", "link 'phantom'", "does not exist"]);
}

#[test]
fn two_links_with_the_same_name_are_refused() {
    let xml = robot(&format!("{}{}{}", link("base"), link("twin"), link("twin")));
    assert_urdf_error(&xml, Root::Fixed, &["two links", "'twin'"]);
}

#[test]
fn two_joints_with_the_same_name_are_refused() {
    let xml = robot(&format!(
        "{}{}{}{}{}",
        link("base"),
        link("a"),
        link("b"),
        revolute("j", "base", "a"),
        revolute("j", "base", "b")
    ));
    assert_urdf_error(&xml, Root::Fixed, &["two joints", "'j'"]);
}

#[test]
fn a_urdf_joint_called_root_joint_clashes_with_the_free_flyer() {
    let xml =
        robot(&format!("{}{}{}", link("base"), link("a"), revolute("root_joint", "base", "a")));
    assert!(urdf::from_str(&xml, Root::Fixed).is_ok());
    assert_model_error(&xml, Root::FreeFlyer, &["two joints", "'root_joint'"]);
}

#[test]
fn a_link_with_two_parent_joints_names_the_link_and_both_joints() {
    let xml = robot(&format!(
        "{}{}{}{}{}",
        link("base"),
        link("a"),
        link("b"),
        revolute("to_b_first", "base", "b"),
        revolute("to_b_second", "a", "b"),
    ));
    assert_urdf_error(
        &xml,
        Root::Fixed,
        &["link 'b'", "two parent joints", "'to_b_first'", "'to_b_second'"],
    );
}

#[test]
fn a_cycle_through_every_link_is_an_error_naming_its_links() {
    let xml = robot(&format!(
        "{}{}{}{}{}{}",
        link("a"),
        link("b"),
        link("c"),
        revolute("ab", "a", "b"),
        revolute("bc", "b", "c"),
        revolute("ca", "c", "a"),
    ));
    for root in [Root::Fixed, Root::FreeFlyer] {
        // In parent-to-child order, from the first link of the document.
        assert_urdf_error(&xml, root, &["cycle through links a, b, c"]);
    }
    // A link that is its own parent.
    let own_parent = robot(&format!("{}{}", link("loop"), revolute("self", "loop", "loop")));
    assert_urdf_error(&own_parent, Root::Fixed, &["cycle through links loop"]);
    // A cycle with a tail hanging off it: every link has a parent; the message names the
    // links of the cycle, from where the walk up from the tail enters it.
    let tail = robot(&format!(
        "{}{}{}{}{}{}",
        link("tail"),
        link("p"),
        link("q"),
        revolute("pq", "p", "q"),
        revolute("qp", "q", "p"),
        revolute("qtail", "q", "tail"),
    ));
    let m = assert_urdf_error(&tail, Root::Fixed, &["cycle through links q, p"]);
    assert!(!m.contains("tail"), "the tail is not part of the cycle: {m}");
}

#[test]
fn a_cycle_beside_a_valid_tree_is_reported_as_unconnected_links() {
    let xml = robot(&format!(
        "{}{}{}{}{}{}{}",
        link("base"),
        link("arm"),
        link("island_a"),
        link("island_b"),
        revolute("shoulder", "base", "arm"),
        revolute("ab", "island_a", "island_b"),
        revolute("ba", "island_b", "island_a"),
    ));
    for root in [Root::Fixed, Root::FreeFlyer] {
        let m = assert_urdf_error(&xml, root, &["not connected", "'base'", "island_a", "island_b"]);
        assert!(!m.contains("arm"), "arm is connected: {m}");
    }
}

#[test]
fn several_root_links_are_named() {
    let xml = robot(&format!(
        "{}{}{}{}",
        link("base"),
        link("arm"),
        link("stray"),
        revolute("j", "base", "arm")
    ));
    assert_urdf_error(&xml, Root::Fixed, &["several root links", "base", "stray"]);
}

// ------------------------------------------------------------------------------------------
// Numbers
// ------------------------------------------------------------------------------------------

#[test]
fn a_negative_mass_names_the_link() {
    let bad = link_with_inertial(
        "heavy",
        r#"<mass value="-1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#,
    );
    let xml = robot(&format!("{}{bad}{}", link("base"), revolute("j", "base", "heavy")));
    assert_model_error(&xml, Root::Fixed, &["body 'heavy'", "mass -1"]);
    // On the root link too, welded to the world or floating.
    let root_only = robot(&bad);
    assert_model_error(&root_only, Root::Fixed, &["body 'heavy'", "mass -1"]);
    assert_model_error(&root_only, Root::FreeFlyer, &["body 'heavy'", "mass -1"]);
}

#[test]
fn non_numbers_nan_and_infinities_name_the_link_and_attribute() {
    for value in ["abc", "nan", "NaN", "inf", "-inf", "1e999", "", "1 2"] {
        let bad = link_with_inertial("b", &format!(r#"<mass value="{value}"/>"#));
        let xml = robot(&format!("{}{bad}{}", link("base"), revolute("j", "base", "b")));
        assert_urdf_error(
            &xml,
            Root::Fixed,
            &["link 'b'", "<mass value=", value, "not a finite number"],
        );
    }
    for value in ["nan", "1e400", "x"] {
        let bad = link_with_inertial(
            "b",
            &format!(
                r#"<mass value="1"/><inertia ixx="{value}" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#
            ),
        );
        assert_urdf_error(&robot(&bad), Root::Fixed, &["link 'b'", "<inertia ixx=", value]);
    }
}

#[test]
fn a_vector_attribute_needs_three_finite_numbers() {
    for value in ["1 2", "1 2 3 4", ""] {
        let bad = link_with_inertial("b", &format!(r#"<origin xyz="{value}"/><mass value="1"/>"#));
        assert_urdf_error(
            &robot(&bad),
            Root::Fixed,
            &["link 'b'", &format!("<origin xyz=\"{value}\">"), "three numbers"],
        );
    }
    let bad_joint_origin = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("j", "revolute", "base", "b", r#"<origin xyz="0 0 0" rpy="0 nan 0"/>"#)
    ));
    assert_urdf_error(&bad_joint_origin, Root::Fixed, &["joint 'j'", "<origin rpy=", "nan"]);
    let bad_axis = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("j", "prismatic", "base", "b", r#"<axis xyz="0 0 inf"/>"#)
    ));
    assert_urdf_error(&bad_axis, Root::Fixed, &["joint 'j'", "<axis xyz=", "inf"]);
    let bad_limit = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("j", "revolute", "base", "b", r#"<limit lower="low" upper="1"/>"#)
    ));
    assert_urdf_error(&bad_limit, Root::Fixed, &["joint 'j'", "<limit lower=\"low\">"]);
}

/// The warnings of loading `xml` leniently, which must load, and the `Error::Model` of loading
/// it strictly, which must fail with the message of the first warning.
#[track_caller]
fn warnings_and_strict_error(xml: &str, root: Root) -> (Vec<ModelWarning>, String) {
    let model = urdf::from_str(xml, root).expect("a non-physical inertia loads with a warning");
    let warnings = model.warnings().to_vec();
    assert!(!warnings.is_empty(), "no warning for:\n{xml}");
    let e = urdf::from_str_with(xml, root, InertiaCheck::Strict)
        .expect_err("the strict check refuses a non-physical inertia");
    assert!(matches!(e, Error::Model(_)), "expected Error::Model, got {e:?}");
    assert_eq!(e.to_string(), format!("invalid model: {}", warnings[0]));
    (warnings, e.to_string())
}

#[test]
fn an_inertia_that_is_not_positive_semi_definite_loads_with_a_warning_naming_the_link() {
    let bad = link_with_inertial(
        "wobbly",
        r#"<mass value="1"/><inertia ixx="-1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#,
    );
    let xml = robot(&format!("{}{bad}{}", link("base"), revolute("j", "base", "wobbly")));
    let (warnings, strict) = warnings_and_strict_error(&xml, Root::Fixed);
    assert_eq!(
        warnings,
        [ModelWarning::NotPositiveSemiDefinite { body: "wobbly".into(), eigenvalue: -1.0 }]
    );
    assert_names_str(
        &strict,
        &["body 'wobbly'", "eigenvalue -1.0000e0", "not positive semi-definite"],
    );
    // Positive diagonal, but an off-diagonal term too large: eigenvalues -1, 1, 3.
    let off = link_with_inertial(
        "wobbly",
        r#"<mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="2" ixz="0" iyz="0"/>"#,
    );
    let (warnings, _) = warnings_and_strict_error(&robot(&off), Root::Fixed);
    let [ModelWarning::NotPositiveSemiDefinite { body, eigenvalue }] = &warnings[..] else {
        panic!("{warnings:?}")
    };
    assert_eq!(body, "wobbly");
    assert!((eigenvalue + 1.0).abs() < 1e-12, "{eigenvalue}");
}

#[test]
fn principal_moments_that_break_the_triangle_inequality_load_with_a_warning() {
    // 1 + 1 < 3: positive definite, but no body has these moments.
    let bad = link_with_inertial(
        "flat",
        r#"<mass value="2"/><inertia ixx="1" iyy="3" izz="1" ixy="0" ixz="0" iyz="0"/>"#,
    );
    let xml = robot(&format!("{}{bad}{}", link("base"), revolute("j", "base", "flat")));
    let (warnings, strict) = warnings_and_strict_error(&xml, Root::Fixed);
    assert_eq!(
        warnings,
        [ModelWarning::TriangleInequality { body: "flat".into(), moments: [1.0, 1.0, 3.0] }]
    );
    assert_names_str(
        &strict,
        &["body 'flat'", "1.0000e0, 1.0000e0, 3.0000e0", "triangle inequality"],
    );
    // A thin rod (0, 1, 1) and a flat plate (1, 1, 2) sit on the bound and are physical.
    for inertia in [r#"ixx="0" iyy="1" izz="1""#, r#"ixx="1" iyy="1" izz="2""#] {
        let ok = link_with_inertial(
            "edge",
            &format!(r#"<mass value="2"/><inertia {inertia} ixy="0" ixz="0" iyz="0"/>"#),
        );
        let xml = robot(&format!("{}{ok}{}", link("base"), revolute("j", "base", "edge")));
        let model = urdf::from_str_with(&xml, Root::Fixed, InertiaCheck::Strict).unwrap();
        assert!(model.warnings().is_empty(), "{:?}", model.warnings());
    }
}

#[test]
fn aba_on_an_inertia_it_cannot_invert_fails_naming_the_joint() {
    // The joint turns about x, where the body's moment is -1: the articulated inertia the
    // joint sees is negative, and ABA says so rather than returning NaN or garbage.
    let bad = link_with_inertial(
        "wobbly",
        r#"<mass value="1"/><inertia ixx="-1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#,
    );
    let about_x = joint(
        "roll",
        "revolute",
        "base",
        "wobbly",
        r#"<axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#,
    );
    let model =
        urdf::from_str(&robot(&format!("{}{bad}{about_x}", link("base"))), Root::Fixed).unwrap();
    assert_eq!(model.warnings().len(), 1);
    let mut data = Data::new(&model);
    let e = spatial::aba(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap_err();
    assert_eq!(e, Error::SingularInertia { joint: "roll".into() });
    // The algorithms that need no inverse still work on it.
    let tau = spatial::rnea(&model, &mut data, &[0.0], &[0.0], &[1.0]).unwrap();
    assert_eq!(tau[0], -1.0);
}

#[test]
fn an_indefinite_inertia_with_huge_entries_is_found() {
    // The eigenvalues of [[1, 1, 1], [1, 1, -1], [1, -1, 1]] are -1, 2, 2: scaled by 1e308,
    // the largest overflows to infinity. This used to overflow the relative tolerance as well
    // and let the negative eigenvalue through.
    let v = "1e308";
    let bad = link_with_inertial(
        "huge",
        &format!(
            r#"<mass value="1"/><inertia ixx="{v}" iyy="{v}" izz="{v}" ixy="{v}" ixz="{v}" iyz="-{v}"/>"#
        ),
    );
    let (_, strict) = warnings_and_strict_error(&robot(&bad), Root::Fixed);
    assert_names_str(&strict, &["body 'huge'", "not positive semi-definite"]);
    // And a huge but positive definite one is accepted without a word.
    let fine = link_with_inertial(
        "huge",
        &format!(
            r#"<mass value="1"/><inertia ixx="{v}" iyy="{v}" izz="{v}" ixy="0" ixz="0" iyz="0"/>"#
        ),
    );
    let model = urdf::from_str_with(&robot(&fine), Root::Fixed, InertiaCheck::Strict).unwrap();
    assert!(model.warnings().is_empty());
}

#[test]
fn a_zero_joint_axis_names_the_joint() {
    for kind in ["revolute", "continuous", "prismatic"] {
        let xml = robot(&format!(
            "{}{}{}",
            link("base"),
            link("b"),
            joint("pivot", kind, "base", "b", r#"<axis xyz="0 0 0"/>"#)
        ));
        assert_model_error(&xml, Root::Fixed, &["joint 'pivot'", "axis", "no direction"]);
    }
}

#[test]
fn a_planar_joint_is_refused_by_name() {
    let xml = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("slider_plane", "planar", "base", "b", "")
    ));
    assert_urdf_error(&xml, Root::Fixed, &["joint 'slider_plane'", "planar"]);
}

#[test]
fn limits_that_are_not_an_interval_name_the_joint() {
    let xml = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("j", "revolute", "base", "b", r#"<limit lower="1" upper="-1"/>"#)
    ));
    assert_model_error(&xml, Root::Fixed, &["joint 'j'", "[1, -1]", "not an interval"]);
    let damping = robot(&format!(
        "{}{}{}",
        link("base"),
        link("b"),
        joint("j", "revolute", "base", "b", r#"<dynamics damping="-2"/>"#)
    ));
    assert_model_error(&damping, Root::Fixed, &["joint 'j'", "damping -2"]);
}

#[test]
fn from_path_of_a_missing_file_names_the_path() {
    let path =
        std::env::temp_dir().join("spatial-bad-input-no-such-dir").join("missing_robot.urdf");
    let e = urdf::from_path(&path, Root::Fixed).unwrap_err();
    assert!(matches!(e, Error::Urdf(_)), "{e:?}");
    assert_names(&e, &["cannot read", &path.display().to_string()]);
}

// ------------------------------------------------------------------------------------------
// Dynamics
// ------------------------------------------------------------------------------------------

#[test]
fn a_massless_leaf_on_a_revolute_joint_makes_aba_name_the_joint() {
    let xml = robot(&format!(
        r#"{}<link name="ghost"/>{}"#,
        link("base"),
        revolute("to_ghost", "base", "ghost")
    ));
    let model = urdf::from_str(&xml, Root::Fixed).unwrap();
    let mut data = Data::new(&model);
    let e = spatial::aba(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap_err();
    assert_eq!(e, Error::SingularInertia { joint: "to_ghost".into() });
    assert_names(&e, &["'to_ghost'"]);
    // Its mass matrix is singular too.
    spatial::crba(&model, &mut data, &[0.0]).unwrap();
    assert_eq!(
        spatial::cholesky_decompose(&model, &mut data),
        Err(Error::NotPositiveDefinite { index: 0, joint: "to_ghost".into() })
    );
}

#[test]
fn a_massless_floating_body_makes_aba_name_root_joint() {
    let model = urdf::from_str(&robot(r#"<link name="base"/>"#), Root::FreeFlyer).unwrap();
    let mut data = Data::new(&model);
    let q = neutral_q(&model);
    let e = spatial::aba(&model, &mut data, &q, &[0.0; 6], &[0.0; 6]).unwrap_err();
    assert_eq!(e, Error::SingularInertia { joint: "root_joint".into() });
}

/// One argument of an algorithm that is checked.
#[derive(Clone, Copy, Debug)]
enum Slot {
    Q,
    Q1,
    V,
    A,
    Tau,
    QOut,
    VOut,
    B,
    /// The configuration that `neutral` and `random_configuration` fill.
    QFill,
}

impl Slot {
    /// The name the error gives it.
    fn what(self) -> &'static str {
        match self {
            Slot::Q | Slot::Q1 | Slot::QFill => "q",
            Slot::V => "v",
            Slot::A => "a",
            Slot::Tau => "tau",
            Slot::QOut => "q_out",
            Slot::VOut => "v_out",
            Slot::B => "b",
        }
    }

    fn expected(self, model: &Model) -> usize {
        match self {
            Slot::Q | Slot::Q1 | Slot::QOut | Slot::QFill => model.nq(),
            _ => model.nv(),
        }
    }

    /// Whether the values are checked (inputs) or only the length (output buffers).
    fn is_input(self) -> bool {
        !matches!(self, Slot::QOut | Slot::VOut | Slot::QFill)
    }
}

/// Valid arguments for every algorithm.
struct Args {
    q: Vec<f64>,
    q1: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    tau: Vec<f64>,
    q_out: Vec<f64>,
    v_out: Vec<f64>,
    b: Vec<f64>,
}

impl Args {
    fn valid(model: &Model) -> Self {
        let (nq, nv) = (model.nq(), model.nv());
        let q = neutral_q(model);
        let v: Vec<f64> = (0..nv).map(|i| 0.1 * i as f64).collect();
        Self {
            q1: q.clone(),
            q,
            a: v.iter().map(|x| -x).collect(),
            tau: v.iter().map(|x| 2.0 * x).collect(),
            v,
            q_out: vec![0.0; nq],
            v_out: vec![0.0; nv],
            b: vec![1.0; nv],
        }
    }

    fn slot(&mut self, slot: Slot) -> &mut Vec<f64> {
        match slot {
            Slot::Q => &mut self.q,
            Slot::Q1 => &mut self.q1,
            Slot::V => &mut self.v,
            Slot::A => &mut self.a,
            Slot::Tau => &mut self.tau,
            Slot::QOut | Slot::QFill => &mut self.q_out,
            Slot::VOut => &mut self.v_out,
            Slot::B => &mut self.b,
        }
    }
}

type Call = fn(&Model, &mut Data, &mut Args) -> spatial::Result<()>;

/// Every public function that takes q, v, a, tau (or an output buffer of their size), with
/// the arguments it checks.
fn algorithms() -> Vec<(&'static str, Vec<Slot>, Call)> {
    use Slot::*;
    vec![
        ("forward_kinematics", vec![Q], |m, d, x| spatial::forward_kinematics(m, d, &x.q)),
        ("forward_kinematics_velocity", vec![Q, V], |m, d, x| {
            spatial::forward_kinematics_velocity(m, d, &x.q, &x.v)
        }),
        ("forward_kinematics_acceleration", vec![Q, V, A], |m, d, x| {
            spatial::forward_kinematics_acceleration(m, d, &x.q, &x.v, &x.a)
        }),
        ("rnea", vec![Q, V, A], |m, d, x| spatial::rnea(m, d, &x.q, &x.v, &x.a).map(drop)),
        ("nonlinear_effects", vec![Q, V], |m, d, x| {
            spatial::nonlinear_effects(m, d, &x.q, &x.v).map(drop)
        }),
        ("generalized_gravity", vec![Q], |m, d, x| {
            spatial::generalized_gravity(m, d, &x.q).map(drop)
        }),
        ("aba", vec![Q, V, Tau], |m, d, x| spatial::aba(m, d, &x.q, &x.v, &x.tau).map(drop)),
        ("crba", vec![Q], |m, d, x| spatial::crba(m, d, &x.q).map(drop)),
        ("center_of_mass", vec![Q], |m, d, x| spatial::center_of_mass(m, d, &x.q).map(drop)),
        ("center_of_mass_velocity", vec![Q, V], |m, d, x| {
            spatial::center_of_mass_velocity(m, d, &x.q, &x.v).map(drop)
        }),
        ("jacobian_center_of_mass", vec![Q], |m, d, x| {
            spatial::jacobian_center_of_mass(m, d, &x.q).map(drop)
        }),
        ("ccrba", vec![Q, V], |m, d, x| spatial::ccrba(m, d, &x.q, &x.v).map(drop)),
        ("centroidal_momentum_drift", vec![Q, V], |m, d, x| {
            spatial::centroidal_momentum_drift(m, d, &x.q, &x.v).map(drop)
        }),
        ("kinetic_energy", vec![Q, V], |m, d, x| {
            spatial::kinetic_energy(m, d, &x.q, &x.v).map(drop)
        }),
        ("potential_energy", vec![Q], |m, d, x| spatial::potential_energy(m, d, &x.q).map(drop)),
        ("compute_joint_jacobians", vec![Q], |m, d, x| {
            spatial::compute_joint_jacobians(m, d, &x.q).map(drop)
        }),
        ("compute_frame_jacobian", vec![Q], |m, d, x| {
            let mut out = Matrix6xX::zeros(m.nv());
            spatial::compute_frame_jacobian(m, d, &x.q, 0, ReferenceFrame::Local, &mut out)
        }),
        ("neutral", vec![QFill], |m, _, x| spatial::neutral(m, &mut x.q_out)),
        ("random_configuration", vec![QFill], |m, _, x| {
            spatial::random_configuration(m, &mut SmallRng::seed_from_u64(1), &mut x.q_out)
        }),
        ("integrate", vec![Q, V, QOut], |m, _, x| spatial::integrate(m, &x.q, &x.v, &mut x.q_out)),
        ("difference", vec![Q, Q1, VOut], |m, _, x| {
            spatial::difference(m, &x.q, &x.q1, &mut x.v_out)
        }),
        ("cholesky_solve", vec![B], |m, d, x| {
            spatial::crba(m, d, &x.q)?;
            spatial::cholesky_decompose(m, d)?;
            spatial::cholesky_solve(m, d, &mut x.b)
        }),
    ]
}

#[test]
fn every_algorithm_succeeds_on_valid_arguments() {
    let model = floating_model();
    let mut data = Data::new(&model);
    for (name, _, call) in algorithms() {
        call(&model, &mut data, &mut Args::valid(&model)).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn wrong_lengths_are_dimension_errors_naming_the_argument() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let mut checked = 0;
    for (name, slots, call) in algorithms() {
        for slot in slots {
            let expected = slot.expected(&model);
            for got in [0, expected - 1, expected + 1, 3 * expected] {
                let mut args = Args::valid(&model);
                args.slot(slot).resize(got, 0.0);
                let e = call(&model, &mut data, &mut args).expect_err(name);
                assert_eq!(
                    e,
                    Error::Dimension { what: slot.what(), expected, got },
                    "{name}, {slot:?} of length {got}"
                );
                assert_names(
                    &e,
                    &[&format!("{} has length {got}", slot.what()), &format!("needs {expected}")],
                );
                checked += 1;
            }
        }
    }
    // 22 functions, 38 checked arguments, four wrong lengths each.
    assert_eq!(checked, 4 * 38);
}

#[test]
fn nan_and_infinities_are_non_finite_errors_at_the_first_bad_index() {
    let model = floating_model();
    let mut data = Data::new(&model);
    for (name, slots, call) in algorithms() {
        for slot in slots.into_iter().filter(|s| s.is_input()) {
            let n = slot.expected(&model);
            for index in [0, n / 2, n - 1] {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut args = Args::valid(&model);
                    let x = args.slot(slot);
                    x[index] = bad;
                    // A later bad value does not hide the first.
                    if index + 1 < n {
                        x[n - 1] = f64::NAN;
                    }
                    let e = call(&model, &mut data, &mut args).expect_err(name);
                    match e {
                        Error::NonFinite { what, index: i, value } => {
                            assert_eq!(
                                (what, i),
                                (slot.what(), index),
                                "{name}, {slot:?}[{index}] = {bad}"
                            );
                            assert!(
                                value.is_nan() == bad.is_nan() && (bad.is_nan() || value == bad),
                                "{name}: {value}"
                            );
                        }
                        other => panic!(
                            "{name}, {slot:?}[{index}] = {bad}: expected NonFinite, got {other:?}"
                        ),
                    }
                    assert_names(&e, &[&format!("{}[{index}]", slot.what()), "not finite"]);
                }
            }
        }
    }
}

#[test]
fn a_quaternion_far_from_unit_norm_names_root_joint_and_index_3() {
    let model = floating_model();
    let mut data = Data::new(&model);
    for quaternion in [
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 2.0],
        [0.5, 0.5, 0.5, 0.4],
        [0.0, 0.0, 0.0, 1.0 + 1e-3],
    ] {
        let mut q = neutral_q(&model);
        q[3..7].copy_from_slice(&quaternion);
        let e = spatial::crba(&model, &mut data, &q).unwrap_err();
        match &e {
            Error::NotNormalized { joint, index: 3, len: 4, norm } => {
                assert_eq!(joint, "root_joint");
                let expected = quaternion.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((norm - expected).abs() < 1e-12, "{norm} vs {expected}");
            }
            other => panic!("{quaternion:?}: expected NotNormalized at 3, got {other:?}"),
        }
        assert_names(&e, &["'root_joint'", "q[3..7]"]);
        // The same from every function that takes q, and for q1 of difference.
        for (name, slots, call) in algorithms() {
            for slot in slots.into_iter().filter(|s| matches!(s, Slot::Q | Slot::Q1)) {
                let mut args = Args::valid(&model);
                args.slot(slot).copy_from_slice(&q);
                let err = call(&model, &mut data, &mut args).expect_err(name);
                assert!(
                    matches!(&err, Error::NotNormalized { joint, index: 3, .. } if joint == "root_joint"),
                    "{name}: {err:?}"
                );
            }
        }
    }
    // Within the tolerance it is accepted.
    let mut q = neutral_q(&model);
    q[6] = 1.0 + 0.5 * spatial::UNIT_NORM_TOLERANCE;
    spatial::crba(&model, &mut data, &q).unwrap();
}

#[test]
fn a_continuous_joint_pair_far_from_unit_norm_names_the_joint() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let spin = &model.joints()[model.joint_index("spin").unwrap()];
    assert_eq!(spin.idx_q, 7);
    for pair in [[0.0, 0.0], [2.0, 0.0], [0.6, 0.6]] {
        let mut q = neutral_q(&model);
        q[7..9].copy_from_slice(&pair);
        let e = spatial::rnea(&model, &mut data, &q, &[0.0; 8], &[0.0; 8]).unwrap_err();
        assert!(
            matches!(&e, Error::NotNormalized { joint, index: 7, len: 2, .. } if joint == "spin"),
            "{pair:?}: {e:?}"
        );
        assert_names(&e, &["'spin'", "q[7..9]"]);
    }
}

// ------------------------------------------------------------------------------------------
// Frames and Jacobians
// ------------------------------------------------------------------------------------------

#[test]
fn an_unknown_frame_or_joint_name_is_named() {
    let model = floating_model();
    assert_eq!(
        model.frame_index("no_such_frame"),
        Err(Error::UnknownFrame("no_such_frame".into()))
    );
    assert_names(&model.frame_index("no_such_frame").unwrap_err(), &["'no_such_frame'"]);
    assert_eq!(
        model.joint_index("no_such_joint"),
        Err(Error::UnknownJoint("no_such_joint".into()))
    );
    assert!(model.frame_index("elbow").is_ok() && model.frame_index("lower").is_ok());
}

#[test]
fn frame_and_joint_indices_out_of_range_are_named() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let q = neutral_q(&model);
    spatial::forward_kinematics_acceleration(&model, &mut data, &q, &[0.0; 8], &[0.0; 8]).unwrap();
    spatial::compute_joint_jacobians(&model, &mut data, &q).unwrap();
    let nf = model.frames().len();
    let mut out = Matrix6xX::zeros(model.nv());
    for frame in [nf, nf + 1, usize::MAX] {
        let expected = Error::UnknownFrame(format!("#{frame}"));
        for reference in
            [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
        {
            assert_eq!(
                spatial::frame_velocity(&model, &data, frame, reference),
                Err(expected.clone())
            );
            assert_eq!(
                spatial::frame_classical_acceleration(&model, &data, frame, reference),
                Err(expected.clone())
            );
            assert_eq!(
                spatial::frame_jacobian(&model, &data, frame, reference, &mut out),
                Err(expected.clone())
            );
            assert_eq!(
                spatial::compute_frame_jacobian(&model, &mut data, &q, frame, reference, &mut out),
                Err(expected.clone())
            );
        }
        assert_eq!(spatial::frame_placement(&model, &data, frame), Err(expected.clone()));
        assert_names(&expected, &[&format!("#{frame}")]);
    }
    let nj = model.joints().len();
    for joint in [nj, usize::MAX] {
        let e = spatial::joint_jacobian(&model, &data, joint, ReferenceFrame::World, &mut out)
            .unwrap_err();
        assert_eq!(e, Error::UnknownJoint(format!("#{joint}")));
    }
    // The last valid indices work.
    spatial::frame_velocity(&model, &data, nf - 1, ReferenceFrame::Local).unwrap();
    spatial::joint_jacobian(&model, &data, nj - 1, ReferenceFrame::Local, &mut out).unwrap();
}

#[test]
fn a_jacobian_output_with_the_wrong_number_of_columns_is_a_dimension_error() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let q = neutral_q(&model);
    spatial::compute_joint_jacobians(&model, &mut data, &q).unwrap();
    let frame = model.frame_index("lower").unwrap();
    for cols in [0, 7, 9, 100] {
        let mut out = Matrix6xX::zeros(cols);
        let expected = Error::Dimension { what: "Jacobian columns", expected: 8, got: cols };
        for reference in
            [ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned]
        {
            assert_eq!(
                spatial::frame_jacobian(&model, &data, frame, reference, &mut out),
                Err(expected.clone())
            );
            assert_eq!(
                spatial::joint_jacobian(&model, &data, 2, reference, &mut out),
                Err(expected.clone())
            );
            assert_eq!(
                spatial::compute_frame_jacobian(&model, &mut data, &q, frame, reference, &mut out),
                Err(expected.clone())
            );
        }
        assert_names(&expected, &["Jacobian columns", &format!("length {cols}"), "needs 8"]);
    }
}

// ------------------------------------------------------------------------------------------
// Mass matrix
// ------------------------------------------------------------------------------------------

#[test]
fn cholesky_of_a_mass_matrix_never_computed_is_not_positive_definite() {
    let model = floating_model();
    // crba never ran: the mass matrix is all zeros; the factorisation starts at the last index.
    let mut data = Data::new(&model);
    let e = spatial::cholesky_decompose(&model, &mut data).unwrap_err();
    assert_eq!(e, Error::NotPositiveDefinite { index: 7, joint: "elbow".into() });
    assert_names(&e, &["velocity index 7", "joint 'elbow'"]);
    let mut data = Data::new(&model);
    assert_eq!(
        spatial::mass_matrix_inverse(&model, &mut data).unwrap_err(),
        Error::NotPositiveDefinite { index: 7, joint: "elbow".into() }
    );
    // After crba, both succeed.
    spatial::crba(&model, &mut data, &neutral_q(&model)).unwrap();
    spatial::cholesky_decompose(&model, &mut data).unwrap();
    spatial::mass_matrix_inverse(&model, &mut data).unwrap();
}

#[test]
fn cholesky_names_the_first_index_where_the_mass_matrix_is_singular() {
    // A chain base -> a -> b -> tip whose massless tip, on the last joint, leaves the last
    // row and column of M zero: the factorisation fails at index 2 of 3.
    let xml = robot(&format!(
        r#"{}{}{}<link name="tip"/>{}{}{}"#,
        link("base"),
        link("a"),
        link("b"),
        revolute("j0", "base", "a"),
        revolute("j1", "a", "b"),
        revolute("j2", "b", "tip"),
    ));
    let model = urdf::from_str(&xml, Root::Fixed).unwrap();
    let mut data = Data::new(&model);
    spatial::crba(&model, &mut data, &[0.0; 3]).unwrap();
    assert_eq!(
        spatial::cholesky_decompose(&model, &mut data),
        Err(Error::NotPositiveDefinite { index: 2, joint: "j2".into() })
    );
    assert_eq!(
        spatial::aba(&model, &mut data, &[0.0; 3], &[0.0; 3], &[0.0; 3]),
        Err(Error::SingularInertia { joint: "j2".into() })
    );
}

// ------------------------------------------------------------------------------------------
// ModelBuilder
// ------------------------------------------------------------------------------------------

fn hinge() -> JointKind {
    JointKind::Revolute { axis: Vector3::z() }
}

fn unit_body() -> Inertia {
    Inertia::new(1.0, Vector3::zeros(), Matrix3::identity() * 0.01)
}

#[test]
fn builder_refuses_an_unknown_parent_index() {
    let mut b = ModelBuilder::new("m");
    let first =
        b.add_joint(None, "first", hinge(), SE3::identity(), JointLimits::default()).unwrap();
    let e = b
        .add_joint(Some(first + 1), "second", hinge(), SE3::identity(), JointLimits::default())
        .unwrap_err();
    assert!(matches!(e, Error::Model(_)), "{e:?}");
    assert_names(&e, &["'second'", "parent joint 1", "does not exist"]);
    let e = b.add_body(Some(5), "body", SE3::identity(), unit_body()).unwrap_err();
    assert_names(&e, &["'body'", "parent joint 5"]);
    let e = b
        .add_frame("tool", spatial::FrameKind::Operational, Some(usize::MAX), SE3::identity())
        .unwrap_err();
    assert_names(&e, &["'tool'", &format!("parent joint {}", usize::MAX)]);
    let e = b.set_joint_dynamics(3, 0.0, 0.0).unwrap_err();
    assert_names(&e, &["joint with index 3"]);
    let geometry = spatial::Geometry {
        link: "shell".into(),
        frame: 42,
        placement: SE3::identity(),
        shape: spatial::Shape::Sphere { radius: 1.0 },
        role: spatial::GeometryRole::Visual,
    };
    let e = b.add_geometry(geometry).unwrap_err();
    assert_names(&e, &["link 'shell'", "frame 42"]);
}

#[test]
fn builder_refuses_a_duplicate_joint_name() {
    let mut b = ModelBuilder::new("m");
    let first =
        b.add_joint(None, "knee", hinge(), SE3::identity(), JointLimits::default()).unwrap();
    let e = b
        .add_joint(Some(first), "knee", hinge(), SE3::identity(), JointLimits::default())
        .unwrap_err();
    assert!(matches!(e, Error::Model(_)), "{e:?}");
    assert_names(&e, &["two joints", "'knee'"]);
}

#[test]
fn builder_refuses_limits_that_are_not_an_interval() {
    let mut b = ModelBuilder::new("m");
    for (lower, upper) in
        [(1.0, -1.0), (f64::NAN, 1.0), (0.0, f64::NAN), (f64::INFINITY, f64::NEG_INFINITY)]
    {
        let limits = JointLimits { lower, upper, ..JointLimits::default() };
        let e = b.add_joint(None, "wrist", hinge(), SE3::identity(), limits).unwrap_err();
        assert!(matches!(e, Error::Model(_)), "{e:?}");
        assert_names(&e, &["joint 'wrist'", "not an interval"]);
    }
    // lower == upper is an interval.
    let limits = JointLimits { lower: 0.5, upper: 0.5, ..JointLimits::default() };
    b.add_joint(None, "wrist", hinge(), SE3::identity(), limits).unwrap();
}

#[test]
fn an_effort_limit_is_at_least_0_and_infinity_is_none() {
    let mut b = ModelBuilder::new("m");
    for effort in [-5.0, f64::NAN, f64::NEG_INFINITY] {
        let limits = JointLimits { effort, ..JointLimits::default() };
        let e = b.add_joint(None, "elbow", hinge(), SE3::identity(), limits).unwrap_err();
        assert!(matches!(e, Error::Model(_)), "{e:?}");
        assert_names(&e, &["joint 'elbow'", &format!("effort limit {effort}"), "at least 0"]);
    }
    // From URDF: 0 is a limit of 0, and a <limit> without effort is none.
    for (effort, expected) in [(r#"effort="0""#, 0.0), ("", f64::INFINITY)] {
        let limit = format!(r#"<axis xyz="0 0 1"/><limit lower="-1" upper="1" {effort}/>"#);
        let xml = robot(&format!(
            "{}{}{}",
            link("base"),
            link("b"),
            joint("j", "revolute", "base", "b", &limit)
        ));
        assert_eq!(urdf::from_str(&xml, Root::Fixed).unwrap().effort_limit(), [expected]);
    }
}

#[test]
fn builder_refuses_bad_axes_placements_inertias_and_dynamics() {
    let mut b = ModelBuilder::new("m");
    for axis in
        [Vector3::zeros(), Vector3::new(f64::NAN, 0.0, 1.0), Vector3::new(0.0, f64::INFINITY, 0.0)]
    {
        for kind in [
            JointKind::Revolute { axis },
            JointKind::RevoluteUnbounded { axis },
            JointKind::Prismatic { axis },
        ] {
            let e = b
                .add_joint(None, "axle", kind, SE3::identity(), JointLimits::default())
                .unwrap_err();
            assert_names(&e, &["joint 'axle'", "axis"]);
        }
    }
    let nan_placement = SE3::from_translation(Vector3::new(0.0, f64::NAN, 0.0));
    let e =
        b.add_joint(None, "drifting", hinge(), nan_placement, JointLimits::default()).unwrap_err();
    assert_names(&e, &["joint 'drifting'", "not finite"]);
    let j = b.add_joint(None, "ok", hinge(), SE3::identity(), JointLimits::default()).unwrap();
    let e = b.add_body(Some(j), "lost", nan_placement, unit_body()).unwrap_err();
    assert_names(&e, &["body 'lost'", "not finite"]);
    let e = b
        .add_frame("lost_frame", spatial::FrameKind::Operational, Some(j), nan_placement)
        .unwrap_err();
    assert_names(&e, &["frame 'lost_frame'", "not finite"]);
    for inertia in [
        Inertia::new(-1.0, Vector3::zeros(), Matrix3::identity()),
        Inertia::new(f64::NAN, Vector3::zeros(), Matrix3::identity()),
        Inertia::new(1.0, Vector3::new(f64::INFINITY, 0.0, 0.0), Matrix3::identity()),
    ] {
        let e = b.add_body(Some(j), "odd", SE3::identity(), inertia).unwrap_err();
        assert!(matches!(e, Error::Model(_)), "{e:?}");
        assert_names(&e, &["body 'odd'"]);
    }
    // A negative rotational inertia is a warning, or with the strict check an error.
    let negative = Inertia::new(1.0, Vector3::zeros(), -Matrix3::identity());
    b.add_body(Some(j), "odd", SE3::identity(), negative).unwrap();
    b.inertia_check(InertiaCheck::Strict);
    let e = b.add_body(Some(j), "odder", SE3::identity(), negative).unwrap_err();
    assert_names(&e, &["body 'odder'", "eigenvalue -1.0000e0", "not positive semi-definite"]);
    for (damping, friction) in [(-1.0, 0.0), (0.0, -1.0), (f64::NAN, 0.0), (0.0, f64::INFINITY)] {
        let e = b.set_joint_dynamics(j, damping, friction).unwrap_err();
        assert_names(&e, &["joint 'ok'", "damping", "friction"]);
    }
}

// ------------------------------------------------------------------------------------------
// Panic-freedom sweep
// ------------------------------------------------------------------------------------------

const ZOO: &str = include_str!("../../oracle-tests/urdf/zoo.urdf");

/// Loads `xml` with each of `roots` and, when it loads, runs the main algorithms at the
/// neutral configuration; none of it may panic.
fn load_without_panic(xml: &str, roots: &[Root], what: &str) {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        for &root in roots {
            if let Ok(model) = urdf::from_str(xml, root) {
                let mut data = Data::new(&model);
                let q = neutral_q(&model);
                let v = vec![0.5; model.nv()];
                let _ = spatial::rnea(&model, &mut data, &q, &v, &v);
                let _ = spatial::aba(&model, &mut data, &q, &v, &v);
                let _ = spatial::crba(&model, &mut data, &q);
                let _ = spatial::cholesky_decompose(&model, &mut data);
                if let Some(frame) = model.frames().len().checked_sub(1) {
                    let mut out = Matrix6xX::zeros(model.nv());
                    let _ = spatial::compute_frame_jacobian(
                        &model,
                        &mut data,
                        &q,
                        frame,
                        ReferenceFrame::Local,
                        &mut out,
                    );
                }
            }
        }
    }));
    if outcome.is_err() {
        panic!("panicked on {what}");
    }
}

/// One root for mutation `k`, alternating, to keep the sweep short.
fn alternate(k: usize) -> [Root; 1] {
    [if k.is_multiple_of(2) { Root::Fixed } else { Root::FreeFlyer }]
}

/// Byte ranges of every attribute value (between the quotes) in the document.
fn attribute_values(xml: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut rest = 0;
    while let Some(k) = xml[rest..].find("=\"") {
        let start = rest + k + 2;
        let Some(len) = xml[start..].find('"') else { break };
        out.push((start, start + len));
        rest = start + len + 1;
    }
    out
}

/// Byte ranges of every number (a run of digits, signs, points and exponents) inside an
/// attribute value.
fn numbers(xml: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (start, end) in attribute_values(xml) {
        let value = &xml[start..end];
        let mut k = 0;
        for token in value.split(' ') {
            if !token.is_empty() && token.parse::<f64>().is_ok() {
                out.push((start + k, start + k + token.len()));
            }
            k += token.len() + 1;
        }
    }
    out
}

fn replace(xml: &str, (start, end): (usize, usize), with: &str) -> String {
    format!("{}{with}{}", &xml[..start], &xml[end..])
}

#[test]
fn mutated_urdf_never_panics() {
    const BOTH: &[Root] = &[Root::Fixed, Root::FreeFlyer];
    assert!(ZOO.is_ascii());
    for root in BOTH {
        urdf::from_str(ZOO, *root).unwrap();
    }
    let started = std::time::Instant::now();
    let mut cases = 0;

    // Truncation at every 3rd byte (these fail early, in the XML parser: both roots).
    for cut in (0..ZOO.len()).step_by(3) {
        load_without_panic(&ZOO[..cut], BOTH, &format!("the zoo cut at byte {cut}"));
        cases += 2;
    }

    // Every attribute value emptied, and every attribute removed.
    let values = attribute_values(ZOO);
    assert!(values.len() > 200, "{} attributes", values.len());
    for (k, &(start, end)) in values.iter().enumerate() {
        let emptied = replace(ZOO, (start, end), "");
        load_without_panic(
            &emptied,
            &alternate(k),
            &format!("the zoo with {:?} emptied at byte {start}", &ZOO[start..end]),
        );
        let name_start = ZOO[..start - 2].rfind(' ').unwrap();
        let removed = replace(ZOO, (name_start, end + 1), "");
        load_without_panic(
            &removed,
            &alternate(k + 1),
            &format!("the zoo without {:?}", &ZOO[name_start..=end]),
        );
        cases += 2;
    }

    // Every number replaced by something bad. The replacements that still load (and then go
    // through the algorithms) are the slow ones: each number gets two of them, in turn.
    let numbers = numbers(ZOO);
    assert!(numbers.len() > 300, "{} numbers", numbers.len());
    for (k, &range) in numbers.iter().enumerate() {
        let loading = if k % 2 == 0 { ["-1", "1e300"] } else { ["0", "1e-320"] };
        for bad in
            ["nan", "inf", "-inf", "1e999", "", "abc", "1 2", "0x10"].into_iter().chain(loading)
        {
            let what = format!(
                "the zoo with {:?} at byte {} replaced by {bad:?}",
                &ZOO[range.0..range.1],
                range.0
            );
            load_without_panic(&replace(ZOO, range, bad), &alternate(k / 2), &what);
            cases += 1;
        }
    }

    // Every tag removed.
    let mut rest = 0;
    while let Some(k) = ZOO[rest..].find('<') {
        let start = rest + k;
        let end = start + ZOO[start..].find('>').unwrap() + 1;
        load_without_panic(
            &replace(ZOO, (start, end), ""),
            &alternate(cases),
            &format!("the zoo without {:?}", &ZOO[start..end]),
        );
        cases += 1;
        rest = end;
    }
    eprintln!("{cases} mutated documents loaded without a panic in {:?}", started.elapsed());
}

#[test]
fn a_data_made_for_another_model_is_refused() {
    let model = floating_model();
    let other = spatial::urdf::from_str(ZOO, Root::Fixed).unwrap();
    let mut data = Data::new(&other);
    let q = neutral_q(&model);
    let e = spatial::crba(&model, &mut data, &q).unwrap_err();
    assert!(matches!(e, Error::DataMismatch { .. }), "{e:?}");
    assert_names(&e, &[model.name()]);
    let e = spatial::update_frame_placements(&model, &mut data).unwrap_err();
    assert!(matches!(e, Error::DataMismatch { .. }), "{e:?}");
}

#[test]
fn a_joint_added_under_a_subtree_already_left_is_refused() {
    let mut b = ModelBuilder::new("order");
    let axis = JointKind::Revolute { axis: Vector3::z() };
    let a = b.add_joint(None, "a", axis, SE3::identity(), JointLimits::default()).unwrap();
    let _child =
        b.add_joint(Some(a), "a_child", axis, SE3::identity(), JointLimits::default()).unwrap();
    b.add_joint(None, "b", axis, SE3::identity(), JointLimits::default()).unwrap();
    let e =
        b.add_joint(Some(a), "late", axis, SE3::identity(), JointLimits::default()).unwrap_err();
    assert!(matches!(e, Error::Model(_)), "{e:?}");
    assert_names(&e, &["late", "'a'", "depth first"]);
}

#[test]
fn external_forces_of_the_wrong_length_or_not_finite_are_named() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let (q, zero) = (neutral_q(&model), vec![0.0; model.nv()]);
    let nj = model.joints().len();
    let short = vec![spatial::Force::zero(); nj - 1];
    let mut nan = vec![spatial::Force::zero(); nj];
    nan[1].angular.y = f64::NAN;
    let expected_length = Error::Dimension { what: "fext", expected: nj, got: nj - 1 };
    let rnea = spatial::rnea_with_external_forces(&model, &mut data, &q, &zero, &zero, &short);
    assert_eq!(rnea.unwrap_err(), expected_length);
    let aba = spatial::aba_with_external_forces(&model, &mut data, &q, &zero, &zero, &short);
    assert_eq!(aba.unwrap_err(), expected_length);
    // The first bad entry by its flat index: joint 1, angular y, is entry 6 + 4.
    let e = spatial::rnea_derivatives(&model, &mut data, &q, &zero, &zero, Some(&nan)).unwrap_err();
    assert!(matches!(e, Error::NonFinite { what: "fext", index: 10, .. }), "{e}");
    let e = spatial::aba_derivatives(&model, &mut data, &q, &zero, &zero, Some(&nan)).unwrap_err();
    assert!(matches!(e, Error::NonFinite { what: "fext", index: 10, .. }), "{e}");
    assert_eq!(e.to_string(), "fext[10] is not finite (NaN)");
}

#[test]
fn frame_derivatives_of_a_missing_frame_or_into_narrow_buffers_are_refused() {
    let model = floating_model();
    let mut data = Data::new(&model);
    let (q, zero) = (neutral_q(&model), vec![0.0; model.nv()]);
    spatial::forward_kinematics_derivatives(&model, &mut data, &q, &zero, &zero).unwrap();
    let (mut a, mut b) = (Matrix6xX::zeros(model.nv()), Matrix6xX::zeros(model.nv()));
    let missing = model.frames().len();
    let e = spatial::frame_velocity_derivatives(
        &model,
        &data,
        missing,
        ReferenceFrame::Local,
        &mut a,
        &mut b,
    )
    .unwrap_err();
    assert_eq!(e, Error::UnknownFrame(format!("#{missing}")));
    let mut narrow = Matrix6xX::zeros(model.nv() - 1);
    let e = spatial::frame_jacobian_time_variation(
        &model,
        &data,
        0,
        ReferenceFrame::World,
        &mut narrow,
    )
    .unwrap_err();
    assert!(matches!(e, Error::Dimension { what: "derivative columns", .. }), "{e}");
}
