//! The flat-buffer dynamics layer the JavaScript bindings wrap, against `spatial` itself
//! (the Node tests check the WebAssembly build against Pinocchio's fixtures).

use spatial_wasm::dynamics::Dynamics;

const VEHICLE: &str = include_str!("../../../models/vehicle.urdf");

#[test]
fn matrices_are_row_major_copies_of_the_library_s() {
    let mut d = Dynamics::from_urdf(VEHICLE, true).unwrap();
    let model = d.model().clone();
    let mut data = spatial::Data::new(&model);
    let mut q = d.neutral();
    q[7..].copy_from_slice(&[0.1, 0.4, -0.8, -0.1, 0.3, -0.7, 0.05, 0.5, -0.9, 0.0, 0.2, -0.6]);
    let v: Vec<f64> = (0..18).map(|i| 0.1 * i as f64 - 0.5).collect();
    let a: Vec<f64> = (0..18).map(|i| 0.05 * i as f64).collect();
    let m = d.mass_matrix(&q).unwrap();
    let reference = spatial::crba(&model, &mut data, &q).unwrap().clone();
    for (i, j) in (0..18).flat_map(|i| (0..18).map(move |j| (i, j))) {
        assert_eq!(m[18 * i + j], reference[(i, j)]);
    }
    let ag = d.centroidal_map(&q).unwrap();
    let reference = spatial::ccrba(&model, &mut data, &q, &v).unwrap().clone();
    assert_eq!(ag[18 + 5], reference[(1, 5)]);
    assert_eq!(ag[5 * 18 + 17], reference[(5, 17)]);
    assert_eq!(
        d.rnea(&q, &v, &a).unwrap(),
        spatial::rnea(&model, &mut data, &q, &v, &a).unwrap().as_slice()
    );
    let tau = d.rnea(&q, &v, &a).unwrap();
    let back = d.aba(&q, &v, &tau).unwrap();
    assert!(back.iter().zip(&a).all(|(x, y)| (x - y).abs() < 1e-9), "ABA inverts RNEA: {back:?}");
    let placements = d.frame_placements(&q).unwrap();
    let foot = model.frame_index("FL_foot").unwrap();
    spatial::forward_kinematics(&model, &mut data, &q).unwrap();
    let p = spatial::frame_placement(&model, &data, foot).unwrap().to_homogeneous();
    assert_eq!(
        &placements[16 * foot..16 * foot + 4],
        &[p[(0, 0)], p[(0, 1)], p[(0, 2)], p[(0, 3)]]
    );
    assert_eq!(d.link_names().len(), 17);
    assert_eq!(d.joint_names()[0], "root_joint");
}

#[test]
fn errors_are_the_library_s_messages() {
    assert_eq!(
        Dynamics::from_urdf("<robot", true).unwrap_err(),
        "URDF: malformed XML: the document does not have a root node"
    );
    let mut d = Dynamics::from_urdf(VEHICLE, false).unwrap();
    assert_eq!(d.nq(), 12);
    assert_eq!(d.mass_matrix(&[0.0; 3]).unwrap_err(), "q has length 3, but the model needs 12");
    assert_eq!(
        d.rnea(&[0.0; 12], &[f64::NAN; 12], &[0.0; 12]).unwrap_err(),
        "v[0] is not finite (NaN)"
    );
}
