//! `aba_batch` against `aba` row by row, on every fixture robot (each joint kind, fixed and
//! floating roots), and its bad input: each refused row named.

#[allow(dead_code)]
mod common;

use common::State;
use spatial::urdf::{self, Root};
use spatial::{BatchData, Data, Error, Model};

fn fixture(name: &str, root: Root) -> Model {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../oracle-tests/urdf");
    urdf::from_path(format!("{dir}/{name}.urdf"), root).unwrap()
}

/// `rows` random states, row after row: (q, v, tau).
fn states(model: &Model, rows: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut q, mut v, mut tau) = (Vec::new(), Vec::new(), Vec::new());
    for row in 0..rows {
        let s = State::random(model, seed * 1000 + row as u64);
        q.extend(&s.q);
        v.extend(s.v.iter().map(|x| 3.0 * x));
        tau.extend(s.tau.iter().map(|x| 20.0 * x));
    }
    (q, v, tau)
}

#[test]
fn every_row_is_aba_s_answer_on_that_state() {
    let robots = [
        ("hyq", Root::FreeFlyer),
        ("solo12", Root::FreeFlyer),
        ("anymal_c", Root::FreeFlyer),
        ("go1", Root::FreeFlyer),
        ("zoo", Root::FreeFlyer),
        ("zoo", Root::Fixed),
        ("panda", Root::Fixed),
        ("ur5", Root::Fixed),
    ];
    for (name, root) in robots {
        let model = fixture(name, root);
        let (nq, nv) = (model.nq(), model.nv());
        let mut batch = BatchData::new(&model);
        let mut data = Data::new(&model);
        // 1 to 9 rows: a group of four short, full, and past full.
        for rows in [1, 3, 4, 5, 9] {
            let (q, v, tau) = states(&model, rows, rows as u64);
            let mut ddq = vec![f64::NAN; rows * nv];
            spatial::aba_batch(&model, &mut batch, &q, &v, &tau, &mut ddq).unwrap();
            assert!(ddq.iter().all(|x| x.is_finite()), "{name}: a row not written");
            for row in 0..rows {
                let (qs, vs) = (row * nq..(row + 1) * nq, row * nv..(row + 1) * nv);
                let one = spatial::aba(&model, &mut data, &q[qs], &v[vs.clone()], &tau[vs.clone()])
                    .unwrap();
                let scale = 1.0 + one.amax();
                let error =
                    one.iter().zip(&ddq[vs]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                assert!(
                    error < 1e-11 * scale,
                    "{name} ({root:?}), {rows} rows, row {row}: {error:e} at scale {scale}"
                );
            }
        }
    }
}

#[test]
fn a_bad_row_is_refused_naming_it() {
    let model = fixture("hyq", Root::FreeFlyer);
    let (nq, nv, rows) = (model.nq(), model.nv(), 6);
    let mut batch = BatchData::new(&model);
    let (q, v, tau) = states(&model, rows, 7);
    let mut ddq = vec![0.0; rows * nv];
    let refused = |q: &[f64], v: &[f64], tau: &[f64], ddq: &mut [f64], batch: &mut BatchData| {
        spatial::aba_batch(&model, batch, q, v, tau, ddq).unwrap_err()
    };
    let mut bad_v = v.clone();
    bad_v[4 * nv + 2] = f64::NAN;
    let e = refused(&q, &bad_v, &tau, &mut ddq, &mut batch);
    assert!(
        matches!(&e, Error::Row { row: 4, error } if matches!(**error, Error::NonFinite { what: "v", index: 2, .. })),
        "{e}"
    );
    assert_eq!(e.to_string(), "row 4: v[2] is not finite (NaN)");
    let mut bad_q = q.clone();
    bad_q[5 * nq + 3] = 2.0; // the base's quaternion, no longer of norm 1
    let e = refused(&bad_q, &v, &tau, &mut ddq, &mut batch);
    assert!(e.to_string().starts_with("row 5: joint 'root_joint': q[3..7] has norm"), "{e}");
    // Lengths that do not make whole rows.
    let e = refused(&q[..q.len() - 1], &v, &tau, &mut ddq, &mut batch);
    assert_eq!(
        e.to_string(),
        format!("q has length {}, but the model needs {}", rows * nq - 1, rows * nq)
    );
    let e = refused(&q, &v, &tau, &mut ddq[..rows * nv - 1], &mut batch);
    assert!(e.to_string().starts_with("ddq has length"), "{e}");
    // A workspace of another model.
    let other = fixture("solo12", Root::FreeFlyer);
    let e = refused(&q, &v, &tau, &mut ddq, &mut BatchData::new(&other));
    assert!(matches!(e, Error::DataMismatch { .. }), "{e}");
    // After all that, the same workspace still answers.
    spatial::aba_batch(&model, &mut batch, &q, &v, &tau, &mut ddq).unwrap();
    assert!(ddq.iter().all(|x| x.is_finite()));
}

#[test]
fn a_singular_articulated_inertia_names_the_joint_and_the_row() {
    // A massless leaf on a revolute joint: its articulated inertia is zero, in every row.
    let xml = r#"<?xml version="1.0"?><robot name="r">
        <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
        <link name="ghost"/>
        <joint name="to_ghost" type="revolute"><parent link="base"/><child link="ghost"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        </robot>"#;
    let model = urdf::from_str(xml, Root::Fixed).unwrap();
    let mut batch = BatchData::new(&model);
    let mut ddq = [0.0; 3];
    let e = spatial::aba_batch(&model, &mut batch, &[0.0; 3], &[0.0; 3], &[0.0; 3], &mut ddq)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        Error::Row { row: 0, error: Box::new(Error::SingularInertia { joint: "to_ghost".into() }) }
            .to_string()
    );
    // A massless floating body: the free-flyer's 6 x 6 inertia is singular.
    let model = urdf::from_str(
        r#"<?xml version="1.0"?><robot name="r"><link name="base"/></robot>"#,
        Root::FreeFlyer,
    )
    .unwrap();
    let mut batch = BatchData::new(&model);
    let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0].repeat(2);
    let mut ddq = [0.0; 12];
    let e =
        spatial::aba_batch(&model, &mut batch, &q, &[0.0; 12], &[0.0; 12], &mut ddq).unwrap_err();
    assert!(
        matches!(&e, Error::Row { row: 0, error } if **error == Error::SingularInertia { joint: "root_joint".into() }),
        "{e}"
    );
}

#[test]
fn the_workspace_takes_the_model_of_each_call() {
    // Two models of the same name and shape, one with a heavier base: a workspace made for the
    // first gives the second's answers when called with it.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../oracle-tests/urdf/hyq.urdf");
    let text = std::fs::read_to_string(path).unwrap();
    let light = urdf::from_str(&text, Root::FreeFlyer).unwrap();
    let heavy_text = text.replacen("<mass value=\"60.96\"", "<mass value=\"121.92\"", 1);
    let heavy = urdf::from_str(&heavy_text, Root::FreeFlyer).unwrap();
    assert!((heavy.total_mass() - light.total_mass() - 60.96).abs() < 1e-9);
    assert_eq!(heavy.name(), light.name());
    let (q, v, tau) = states(&heavy, 4, 3);
    let mut batch = BatchData::new(&light);
    let mut ddq = vec![0.0; 4 * heavy.nv()];
    spatial::aba_batch(&heavy, &mut batch, &q, &v, &tau, &mut ddq).unwrap();
    let mut data = Data::new(&heavy);
    let (nq, nv) = (heavy.nq(), heavy.nv());
    let one = spatial::aba(&heavy, &mut data, &q[..nq], &v[..nv], &tau[..nv]).unwrap();
    let error = one.iter().zip(&ddq[..nv]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(error < 1e-11 * (1.0 + one.amax()), "{error:e}");
}
