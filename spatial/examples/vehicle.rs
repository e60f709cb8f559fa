//! The paper's walking vehicle standing still: its mass properties, the foot forces and joint
//! torques that hold it at the desired torso height on four feet, and on a trot's two diagonal
//! feet with a 60 kg load on its back, against the joints' effort limits.
//!
//! ```text
//! cargo run --release -p spatial --example vehicle [-- path/to/vehicle.urdf]
//! ```

use nalgebra::{DMatrix, DVector, Matrix6xX};
use spatial::{Data, Model, ReferenceFrame, Vector3, urdf};

/// Table 1: thigh and shank lengths, and the height of the leg base below the torso centre.
const THIGH: f64 = 0.31;
const SHANK: f64 = 0.30;
const LEG_BASE_DEPTH: f64 = 0.09;
/// Radius of the foot spheres (models/README.md).
const FOOT_RADIUS: f64 = 0.03;
/// The paper's desired torso height above the ground.
const HEIGHT: f64 = 0.687;
const LOAD_KG: f64 = 60.0;
const LEGS: [&str; 4] = ["FL", "FR", "RL", "RR"];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let default = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/vehicle.urdf").to_string();
    let path = std::env::args().nth(1).unwrap_or(default);
    let model = urdf::from_path(&path, urdf::Root::FreeFlyer)?;
    let mut data = Data::new(&model);
    println!(
        "{}: nq = {}, nv = {}, {} joints, total mass {:.1} kg",
        model.name(),
        model.nq(),
        model.nv(),
        model.joints().len(),
        model.total_mass()
    );

    let q = standing_configuration(&model)?;
    let com = *spatial::center_of_mass(&model, &mut data, &q)?;
    println!(
        "standing with the torso centre {HEIGHT} m above the ground: centre of mass at ({:.4}, {:.4}, {:.4}) m",
        com.x, com.y, com.z
    );
    spatial::ccrba(&model, &mut data, &q, &vec![0.0; model.nv()])?;
    let ig = data.centroidal_inertia().rotational_at_origin();
    println!(
        "centroidal inertia diagonal: ({:.3}, {:.3}, {:.3}) kg m^2",
        ig[(0, 0)],
        ig[(1, 1)],
        ig[(2, 2)]
    );

    let feet: Vec<usize> = LEGS
        .iter()
        .map(|leg| model.frame_index(&format!("{leg}_foot")))
        .collect::<Result<_, _>>()?;
    println!("\nfour feet, no load:");
    stance(&model, &mut data, &q, &feet, 0.0)?;
    println!(
        "\ntrot stance on FL and RR with {LOAD_KG} kg on the torso (two point feet cannot hold a moment about the line through them):"
    );
    stance(&model, &mut data, &q, &[feet[0], feet[3]], LOAD_KG)?;

    let zero = vec![0.0; model.nv()];
    let ddq = spatial::aba(&model, &mut data, &q, &zero, &zero)?;
    println!(
        "\nwith no torque and no ground the base falls at {:.4} m/s^2 (gravity {:.2})",
        -ddq[2],
        -model.gravity().z
    );
    Ok(())
}

/// Feet under the hip-pitch axes, knees bent backwards, so that the feet touch the ground when
/// the torso centre is `HEIGHT` above it (two-link inverse kinematics).
fn standing_configuration(model: &Model) -> spatial::Result<Vec<f64>> {
    let reach = HEIGHT - FOOT_RADIUS - LEG_BASE_DEPTH;
    let knee = -(std::f64::consts::PI
        - ((THIGH * THIGH + SHANK * SHANK - reach * reach) / (2.0 * THIGH * SHANK)).acos());
    let hip_pitch =
        ((THIGH * THIGH + reach * reach - SHANK * SHANK) / (2.0 * THIGH * reach)).acos();
    let mut q = vec![0.0; model.nq()];
    spatial::neutral(model, &mut q)?;
    q[2] = HEIGHT;
    for leg in LEGS {
        q[model.joints()[model.joint_index(&format!("{leg}_hip_pitch"))?].idx_q] = hip_pitch;
        q[model.joints()[model.joint_index(&format!("{leg}_knee"))?].idx_q] = knee;
    }
    Ok(q)
}

/// The least-norm foot forces that balance gravity (and the load's weight on the torso centre)
/// on the base, and the joint torques that then hold the legs: `g = J^T f + S^T tau`.
fn stance(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    feet: &[usize],
    load: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let nv = model.nv();
    let mut gravity = spatial::generalized_gravity(model, data, q)?.clone();
    // The load presses on the torso: its weight, in the base frame, enters the base rows as
    // gravity does.
    let torso = spatial::frame_placement(model, data, model.frame_index("torso")?)?;
    let up_in_torso = torso.rotation.transpose() * Vector3::z();
    for k in 0..3 {
        gravity[k] += load * -model.gravity().z * up_in_torso[k];
    }
    let mut contact = DMatrix::zeros(3 * feet.len(), nv);
    let mut jacobian = Matrix6xX::zeros(nv);
    for (k, &foot) in feet.iter().enumerate() {
        spatial::compute_frame_jacobian(
            model,
            data,
            q,
            foot,
            ReferenceFrame::LocalWorldAligned,
            &mut jacobian,
        )?;
        contact.rows_mut(3 * k, 3).copy_from(&jacobian.rows(0, 3));
    }
    let base = contact.columns(0, 6).transpose();
    let forces = base.clone().pseudo_inverse(1e-12)? * gravity.rows(0, 6);
    let torques: DVector<f64> =
        gravity.rows(6, nv - 6) - contact.columns(6, nv - 6).transpose() * &forces;
    let unbalanced = (base * &forces - gravity.rows(0, 6)).amax();
    for (k, &foot) in feet.iter().enumerate() {
        let f = forces.rows(3 * k, 3);
        println!(
            "  {:<8} force ({:7.1}, {:7.1}, {:7.1}) N",
            model.frames()[foot].name,
            f[0],
            f[1],
            f[2]
        );
    }
    let limits = model.effort_limit();
    for joint in model.joints().iter().skip(1) {
        let (tau, limit) = (torques[joint.idx_v - 6], limits[joint.idx_v]);
        println!(
            "  {:<14} {:8.1} N m   ({:4.0} % of its {limit:.0} N m limit)",
            joint.name,
            tau,
            100.0 * tau.abs() / limit
        );
    }
    println!("  largest unbalanced base wrench component: {unbalanced:.1e}");
    Ok(())
}
