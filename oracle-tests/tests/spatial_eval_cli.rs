//! The `spatial-eval` binary: a valid request gets a JSON answer on stdout; a bad one gets a
//! non-zero exit status, exactly one line on stderr naming the problem, and nothing on stdout.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

use serde_json::{Value, json};

/// Runs `spatial-eval` from the repository root with `input` on stdin.
fn run(input: &str) -> Output {
    run_bytes(input.as_bytes())
}

/// Runs `spatial-eval` from the repository root with raw bytes on stdin.
fn run_bytes(input: &[u8]) -> Output {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("oracle-tests sits in the repository");
    let mut child = Command::new(env!("CARGO_BIN_EXE_spatial-eval"))
        .current_dir(root)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spatial-eval starts");
    child.stdin.take().expect("stdin is piped").write_all(input).expect("stdin takes the request");
    child.wait_with_output().expect("spatial-eval finishes")
}

/// A state at the neutral configuration of a fixed-base model of revolute joints, with a q of
/// length `nq` and the rest of length 6.
fn neutral_state(nq: usize) -> Value {
    json!({"q": vec![0.0; nq], "v": vec![0.0; 6], "a": vec![0.0; 6], "tau": vec![0.0; 6]})
}

/// A request on the UR5 with one state at the neutral configuration (nq = nv = 6).
fn ur5_request() -> Value {
    json!({
        "urdf": "oracle-tests/urdf/ur5.urdf",
        "root": "fixed",
        "frames": ["tool0"],
        "states": [neutral_state(6)],
    })
}

/// The run failed with one line on stderr that contains every one of `parts`, and wrote
/// nothing on stdout. Returns the line.
#[track_caller]
fn assert_fails_naming(input: &str, parts: &[&str]) -> String {
    let out = run(input);
    let stderr = String::from_utf8(out.stderr).expect("stderr is UTF-8");
    assert!(!out.status.success(), "spatial-eval succeeded on {input}");
    assert_eq!(out.status.code(), Some(1), "exit status; stderr: {stderr}");
    assert!(out.stdout.is_empty(), "stdout is not empty: {}", String::from_utf8_lossy(&out.stdout));
    assert_eq!(stderr.lines().count(), 1, "stderr is not one line: {stderr:?}");
    assert!(stderr.ends_with('\n'), "{stderr:?}");
    assert!(stderr.starts_with("spatial-eval: "), "{stderr:?}");
    for part in parts {
        assert!(stderr.contains(part), "stderr {stderr:?} does not name {part:?}");
    }
    stderr
}

#[test]
fn a_valid_request_on_the_ur5_succeeds() {
    let out = run(&ur5_request().to_string());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "spatial-eval failed: {stderr}");
    assert!(out.stderr.is_empty(), "{stderr}");
    let answer: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    assert_eq!(answer["nq"], 6);
    assert_eq!(answer["nv"], 6);
    let names = answer["joint_names"].as_array().expect("joint_names is a list");
    assert_eq!(names.len(), 6);
    assert!(names.iter().all(Value::is_string), "{names:?}");
    let results = answer["results"].as_array().expect("results is a list");
    assert_eq!(results.len(), 1);
    let m = results[0]["M"].as_array().expect("M is a list of rows");
    assert_eq!(m.len(), 6);
    for row in m {
        let row = row.as_array().expect("a row is a list");
        assert_eq!(row.len(), 6);
        assert!(row.iter().all(|x| x.as_f64().is_some_and(f64::is_finite)), "{row:?}");
    }
    assert!(results[0]["frames"]["tool0"].is_object());
    // The answer is exactly one JSON line.
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 1);
}

#[test]
fn invalid_json_is_refused() {
    assert_fails_naming("{\"urdf\": ", &["invalid request", "EOF"]);
    assert_fails_naming("not json at all", &["invalid request", "line 1"]);
    assert_fails_naming("", &["invalid request"]);
}

#[test]
fn an_unknown_field_or_missing_field_is_named() {
    let mut request = ur5_request();
    request["colour"] = json!("red");
    assert_fails_naming(&request.to_string(), &["invalid request", "colour"]);
    let mut request = ur5_request();
    request.as_object_mut().unwrap().remove("states");
    assert_fails_naming(&request.to_string(), &["invalid request", "states"]);
}

#[test]
fn an_unknown_root_value_is_named() {
    let mut request = ur5_request();
    request["root"] = json!("floating");
    assert_fails_naming(
        &request.to_string(),
        &["invalid request", "floating", "free_flyer", "fixed"],
    );
}

#[test]
fn a_missing_urdf_path_is_named() {
    let mut request = ur5_request();
    request["urdf"] = json!("oracle-tests/urdf/no_such_robot.urdf");
    assert_fails_naming(
        &request.to_string(),
        &["cannot read", "oracle-tests/urdf/no_such_robot.urdf"],
    );
}

#[test]
fn an_unknown_frame_name_is_named() {
    let mut request = ur5_request();
    request["frames"] = json!(["tool0", "no_such_frame"]);
    assert_fails_naming(&request.to_string(), &["no frame named 'no_such_frame'"]);
}

#[test]
fn a_state_with_q_of_the_wrong_length_is_named() {
    let mut request = ur5_request();
    request["states"] = json!([neutral_state(6), neutral_state(5)]);
    assert_fails_naming(&request.to_string(), &["state 1", "q has length 5", "needs 6"]);
}

#[test]
fn a_state_with_a_non_finite_value_is_named() {
    // JSON has no NaN; a number too large for f64 is refused by the JSON parser.
    let input = ur5_request().to_string().replacen("\"tau\":[0.0", "\"tau\":[1e999", 1);
    assert!(input.contains("1e999"), "{input}");
    assert_fails_naming(&input, &["invalid request"]);
}

// ------------------------------------------------------------------------------------------
// More malformed input (the reliability sweep: every one is refused with one line, and none
// crashes the binary; the fuzz target `fuzz/fuzz_targets/spatial_eval.rs` runs the same path
// on arbitrary bytes)
// ------------------------------------------------------------------------------------------

#[test]
fn bytes_that_are_not_utf8_are_refused() {
    let out = run_bytes(b"{\"urdf\": \"\xff\xfe\"}");
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(out.stdout.is_empty());
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(stderr.starts_with("spatial-eval: cannot read stdin"), "{stderr:?}");
}

#[test]
fn values_of_the_wrong_type_are_named() {
    for (key, value) in [
        ("states", json!("many")),
        ("frames", json!({"tool0": 1})),
        ("root", json!(3)),
        ("urdf", json!(null)),
        ("urdf", json!(["oracle-tests/urdf/ur5.urdf"])),
    ] {
        let mut request = ur5_request();
        request[key] = value;
        let line = assert_fails_naming(&request.to_string(), &["invalid request"]);
        assert!(line.contains("invalid type") || line.contains("expected"), "{key}: {line}");
    }
    // Inside a state: a string, a null (JSON's only stand-in for NaN), a nested list.
    for (field, value) in [
        ("q", json!(vec!["0"; 6])),
        ("v", json!([0.0, null, 0.0, 0.0, 0.0, 0.0])),
        ("tau", json!(vec![[0.0]; 6])),
    ] {
        let mut request = ur5_request();
        request["states"][0][field] = value;
        assert_fails_naming(&request.to_string(), &["invalid request", "invalid type"]);
    }
    let mut request = ur5_request();
    request["states"][0].as_object_mut().unwrap().remove("a");
    assert_fails_naming(&request.to_string(), &["invalid request", "missing field `a`"]);
}

#[test]
fn a_duplicate_key_is_refused() {
    let input = ur5_request().to_string().replacen(
        "\"root\":\"fixed\"",
        "\"root\":\"fixed\",\"root\":\"free_flyer\"",
        1,
    );
    assert!(input.matches("\"root\"").count() == 2, "{input}");
    assert_fails_naming(&input, &["invalid request", "duplicate field `root`"]);
}

#[test]
fn deeply_nested_json_is_refused_without_overflowing_the_stack() {
    let deep = format!(
        "{{\"urdf\": \"x\", \"root\": \"fixed\", \"states\": {}{}}}",
        "[".repeat(100_000),
        "]".repeat(100_000)
    );
    // serde_json stops at the first bracket that cannot be a state, or at its recursion limit.
    assert_fails_naming(&deep, &["invalid request"]);
    assert_fails_naming(&"[".repeat(1_000_000), &["invalid request"]);
}

#[test]
fn a_urdf_path_that_is_a_directory_or_not_a_urdf_is_named() {
    let mut request = ur5_request();
    request["urdf"] = json!("oracle-tests/urdf");
    assert_fails_naming(&request.to_string(), &["cannot read", "oracle-tests/urdf"]);
    request["urdf"] = json!("oracle-tests/urdf/README.md");
    assert_fails_naming(&request.to_string(), &["malformed XML"]);
    request["urdf"] = json!("oracle-tests/urdf/panda.LICENSE");
    assert_fails_naming(&request.to_string(), &["malformed XML"]);
    request["urdf"] = json!("");
    assert_fails_naming(&request.to_string(), &["cannot read"]);
}

#[test]
fn a_quaternion_far_from_unit_norm_is_named() {
    let mut q = vec![0.0; 7 + 12];
    q[6] = 0.5; // |quaternion| = 0.5
    let request = json!({
        "urdf": "models/vehicle.urdf",
        "root": "free_flyer",
        "states": [{"q": q, "v": vec![0.0; 18], "a": vec![0.0; 18], "tau": vec![0.0; 18]}],
    });
    assert_fails_naming(&request.to_string(), &["state 0", "root_joint"]);
}

#[test]
fn huge_but_finite_values_give_an_answer_or_an_error_never_a_crash() {
    // Finite inputs that overflow inside the algorithms: the answer may hold non-finite
    // numbers (written as null), or the state is refused; the binary must not crash.
    let mut request = ur5_request();
    request["states"][0]["v"] = json!(vec![1e300; 6]);
    request["states"][0]["tau"] = json!(vec![-1e308; 6]);
    let out = run(&request.to_string());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(matches!(out.status.code(), Some(0 | 1)), "crashed: {:?} {stderr}", out.status);
    if out.status.success() {
        let _: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    } else {
        assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    }
}

#[test]
fn an_empty_list_of_states_is_answered_with_no_results() {
    let mut request = ur5_request();
    request["states"] = json!([]);
    let out = run(&request.to_string());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let answer: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(answer["results"], json!([]));
    assert_eq!(answer["nv"], 6);
}

#[test]
fn a_model_with_a_nonphysical_inertia_is_answered_with_warnings_and_per_quantity_errors() {
    // The joint turns about x, where the link's moment is -1: M = [-1], so neither ABA nor M⁻¹
    // exists, while every other quantity does.
    let urdf = Path::new(env!("CARGO_TARGET_TMPDIR")).join("nonphysical.urdf");
    std::fs::write(
        &urdf,
        r#"<robot name="r"><link name="base"/>
             <link name="wobbly"><inertial><mass value="1"/>
               <inertia ixx="-1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
             <joint name="roll" type="revolute"><parent link="base"/><child link="wobbly"/>
               <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
           </robot>"#,
    )
    .expect("the URDF is written");
    let request = json!({
        "urdf": urdf, "root": "fixed", "frames": ["wobbly"],
        "states": [{"q": [0.3], "v": [0.5], "a": [2.0], "tau": [1.0]}],
    });
    let out = run(&request.to_string());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let answer: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    let warnings = answer["warnings"].as_array().expect("warnings is a list");
    assert_eq!(warnings.len(), 1);
    let warning = warnings[0].as_str().expect("a warning is a string");
    assert!(warning.contains("'wobbly'") && warning.contains("eigenvalue -1"), "{warning}");
    let state = &answer["results"][0];
    assert_eq!(state["M"], json!([[-1.0]]));
    assert_eq!(state["rnea"], json!([-2.0]));
    assert!(state["frames"]["wobbly"]["placement"].is_array());
    for missing in ["aba", "Minv"] {
        assert!(state.get(missing).is_none(), "{missing} is in the answer: {state}");
    }
    let errors = state["errors"].as_object().expect("errors is an object");
    assert_eq!(errors.len(), 2, "{errors:?}");
    assert!(errors["aba"].as_str().unwrap().contains("joint 'roll'"), "{errors:?}");
    assert!(errors["Minv"].as_str().unwrap().contains("not positive definite"), "{errors:?}");
}

#[test]
fn a_model_whose_inertias_are_physical_answers_no_errors_and_no_warnings() {
    let out = run(&ur5_request().to_string());
    let answer: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    assert_eq!(answer["warnings"], json!([]));
    assert!(answer["results"][0].get("errors").is_none());
}

// ------------------------------------------------------------------------------------------
// Derivatives and external forces
// ------------------------------------------------------------------------------------------

/// A UR5 state away from the neutral configuration (nq = nv = 6, six joints).
fn ur5_state() -> Value {
    json!({
        "q": [0.3, -0.8, 1.1, -0.4, 0.9, 0.2],
        "v": [0.5, -0.2, 0.7, 0.1, -0.6, 0.3],
        "a": [-0.4, 0.9, 0.2, -0.7, 0.3, 0.5],
        "tau": [1.0, -20.0, 8.0, 0.5, -0.3, 0.1],
    })
}

/// One force per UR5 joint.
fn ur5_fext() -> Value {
    json!(
        (0..6)
            .map(|j| (0..6).map(|k| 0.1 * (j * 6 + k) as f64 - 1.5).collect())
            .collect::<Vec<Vec<f64>>>()
    )
}

/// A matrix of the answer as rows, after checking its shape.
#[track_caller]
fn matrix(value: &Value, rows: usize, columns: usize) -> Vec<Vec<f64>> {
    let m: Vec<Vec<f64>> = serde_json::from_value(value.clone()).expect("a list of rows");
    assert_eq!(m.len(), rows, "{value}");
    assert!(m.iter().all(|r| r.len() == columns && r.iter().all(|x| x.is_finite())), "{value}");
    m
}

#[test]
fn a_request_with_derivatives_and_fext_is_answered_with_every_derivative() {
    let mut with_forces = ur5_state();
    with_forces["fext"] = ur5_fext();
    let request = json!({
        "urdf": "oracle-tests/urdf/ur5.urdf", "root": "fixed", "frames": ["tool0", "elbow_joint"],
        "derivatives": true, "states": [ur5_state(), with_forces],
    });
    let out = run(&request.to_string());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stderr.is_empty());
    let answer: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    let results = answer["results"].as_array().expect("results is a list");
    assert_eq!(results.len(), 2);
    for state in results {
        assert!(state.get("errors").is_none(), "{state}");
        for name in [
            "rnea_dq",
            "rnea_dv",
            "aba_dq",
            "aba_dv",
            "aba_dtau",
            "integrate_dq",
            "integrate_dv",
            "difference_dq0",
            "difference_dq1",
            "dh_dq",
            "dhdot_dq",
            "dhdot_dv",
            "dhdot_da",
        ] {
            matrix(&state[name], 6, 6);
        }
        matrix(&state["regressor"], 6, 60);
        for frame in ["tool0", "elbow_joint"] {
            for name in [
                "velocity_dq",
                "velocity_dv",
                "acceleration_dq",
                "acceleration_dv",
                "acceleration_da",
                "jacobian_dot_local_world_aligned",
            ] {
                matrix(&state["frames"][frame][name], 6, 6);
            }
        }
        // d aba / d tau is the inverse of M, and d hdot / da is Ag.
        let dense = |name| {
            let rows = matrix(&state[name], 6, 6);
            nalgebra::DMatrix::from_fn(6, 6, |i, j| rows[i][j])
        };
        let identity = nalgebra::DMatrix::<f64>::identity(6, 6);
        assert!((dense("M") * dense("aba_dtau") - identity).amax() < 1e-9);
        // Two code paths (the derivatives' and ccrba's, Pinocchio's local-frame one): equal to
        // rounding.
        let ag = dense("Ag");
        assert!((dense("dhdot_da") - &ag).amax() < 1e-12 * (1.0 + ag.amax()));
        // The frame's acceleration derivative with respect to a is its Jacobian.
        let tool0 = &state["frames"]["tool0"];
        assert_eq!(tool0["acceleration_da"], tool0["J_local_world_aligned"]);
    }
    // The forces change rnea, aba and their derivatives in q, and nothing else (rnea is linear
    // in a, so its and aba's derivatives in v do not see them).
    let (plain, forced) = (&results[0], &results[1]);
    for name in ["rnea", "rnea_dq", "aba", "aba_dq"] {
        assert_ne!(plain[name], forced[name], "{name}");
    }
    for name in ["M", "rnea_dv", "aba_dv", "aba_dtau", "dh_dq", "dhdot_dq", "regressor", "frames"] {
        let (a, b) = (numbers(&plain[name]), numbers(&forced[name]));
        assert!(
            a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12),
            "{name}"
        );
    }
}

/// Every number in a JSON value, depth first.
fn numbers(value: &Value) -> Vec<f64> {
    match value {
        Value::Number(x) => vec![x.as_f64().expect("a double")],
        Value::Array(items) => items.iter().flat_map(numbers).collect(),
        Value::Object(fields) => fields.values().flat_map(numbers).collect(),
        _ => Vec::new(),
    }
}

#[test]
fn without_derivatives_the_answer_has_none() {
    let mut state = ur5_state();
    state["fext"] = ur5_fext();
    let request = json!({
        "urdf": "oracle-tests/urdf/ur5.urdf", "root": "fixed", "frames": ["tool0"],
        "derivatives": false, "states": [state],
    });
    let out = run(&request.to_string());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let answer: Value = serde_json::from_slice(&out.stdout).expect("the answer is JSON");
    let state = &answer["results"][0];
    assert!(state["rnea"].is_array());
    for name in ["rnea_dq", "aba_dtau", "dh_dq", "integrate_dq", "difference_dq1", "regressor"] {
        assert!(state.get(name).is_none(), "{name}");
    }
    assert!(state["frames"]["tool0"].get("velocity_dq").is_none());
}

#[test]
fn a_derivatives_value_that_is_not_a_boolean_is_named() {
    for value in [json!(1), json!("true"), json!(null), json!([true]), json!({"on": true})] {
        let mut request = ur5_request();
        request["derivatives"] = value;
        assert_fails_naming(&request.to_string(), &["invalid request", "`derivatives`", "boolean"]);
    }
}

#[test]
fn fext_with_the_wrong_number_of_forces_is_named() {
    let mut request = ur5_request();
    request["derivatives"] = json!(true);
    let mut short = ur5_state();
    short["fext"] = json!(vec![vec![0.0; 6]; 5]);
    request["states"] = json!([ur5_state(), short]);
    assert_fails_naming(
        &request.to_string(),
        &["state 1", "fext has 5 forces", "the model has 6 joints"],
    );
    let mut empty = ur5_state();
    empty["fext"] = json!([]);
    request["states"] = json!([empty]);
    assert_fails_naming(&request.to_string(), &["state 0", "fext has 0 forces"]);
}

#[test]
fn a_force_that_is_not_a_six_vector_is_named() {
    for length in [5, 7, 0] {
        let mut state = ur5_state();
        state["fext"] = ur5_fext();
        state["fext"][2] = json!(vec![1.0; length]);
        let mut request = ur5_request();
        request["states"] = json!([state]);
        assert_fails_naming(
            &request.to_string(),
            &["state 0", "fext[2] (joint 'elbow_joint')", &format!("has {length} entries")],
        );
    }
}

#[test]
fn a_force_with_a_non_finite_entry_is_named() {
    // JSON has no NaN: a number too large for a double, or a null, stands for one.
    for bad in ["1e999", "-1e400", "null"] {
        let mut state = ur5_state();
        state["fext"] = ur5_fext();
        state["fext"][3][4] = json!("BAD");
        let mut request = ur5_request();
        request["derivatives"] = json!(true);
        request["states"] = json!([ur5_state(), state]);
        let input = request.to_string().replace("\"BAD\"", bad);
        let line = assert_fails_naming(&input, &["invalid request", "state 1", "fext", "finite"]);
        assert_eq!(line.matches(" at line ").count(), 1, "one position: {line}");
    }
    // A list that is not one of forces.
    for bad in [json!(3), json!("none"), json!([1.0, 2.0]), json!({"tool0": vec![0.0; 6]})] {
        let mut state = ur5_state();
        state["fext"] = bad;
        let mut request = ur5_request();
        request["states"] = json!([state]);
        assert_fails_naming(&request.to_string(), &["invalid request", "state 0", "fext"]);
    }
}

#[test]
fn an_unknown_frame_is_named_with_derivatives_too() {
    let mut request = ur5_request();
    request["derivatives"] = json!(true);
    request["frames"] = json!(["tool0", "FL_foot"]);
    assert_fails_naming(&request.to_string(), &["no frame named 'FL_foot'"]);
}

#[test]
fn a_nan_in_fext_given_through_the_library_is_a_typed_error() {
    // The library's API takes what JSON cannot carry.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("the repository");
    let mut state: oracle_tests::State = serde_json::from_value(ur5_state()).unwrap();
    let mut fext = vec![vec![0.0; 6]; 6];
    fext[4][1] = f64::NAN;
    state.fext = Some(fext);
    let request = oracle_tests::Request {
        urdf: "oracle-tests/urdf/ur5.urdf".into(),
        root: oracle_tests::Root::Fixed,
        frames: vec![],
        derivatives: true,
        states: vec![serde_json::from_value(ur5_state()).unwrap(), state],
    };
    let error = oracle_tests::evaluate(&request, root).expect_err("a NaN force is refused");
    assert!(matches!(
        &error,
        oracle_tests::EvalError::Fext {
            state: 1,
            error: oracle_tests::FextError::NonFinite { index: 4, component: 1, .. },
        }
    ));
    assert_eq!(
        error.to_string(),
        "state 1: fext[4][1] (joint 'wrist_2_joint') is not finite (NaN)"
    );
}
