//! The robot as the controller sees it: the `spatial` model with the legs found by name, and
//! the per-tick kinematics (foot positions, velocities, leg Jacobians, leg dynamics) computed
//! into preallocated buffers.

use nalgebra::{Matrix3, Matrix6x3, Matrix6xX, UnitQuaternion, Vector3};
use spatial::{Data, Model, ReferenceFrame};

use models::Description;

use crate::state::{JOINTS, LEGS, RobotState};
use crate::{Error, Result};

/// Kinematics of one leg at the current state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct LegKinematics {
    /// Foot centre in the world.
    pub position: Vector3<f64>,
    /// Foot centre velocity in the world.
    pub velocity: Vector3<f64>,
    /// Linear LOCAL_WORLD_ALIGNED Jacobian of the foot, leg joint columns only.
    pub jacobian: Matrix3<f64>,
    /// The leg rows of `C(q, v) v + g(q)`.
    pub bias: Vector3<f64>,
    /// The leg's block of the joint-space inertia matrix `M(q)`.
    pub inertia: Matrix3<f64>,
    /// The foot centre's acceleration at zero joint and base acceleration, `J' v` (world).
    pub drift: Vector3<f64>,
    /// The base rows of `M(q)` in the leg's columns: the wrench on the base (base frame, at
    /// its origin, linear first) that unit joint accelerations of the leg ask for.
    pub coupling: Matrix6x3<f64>,
}

/// The model, its workspace and the leg layout.
pub(crate) struct Robot {
    model: Model,
    data: Data,
    q: Vec<f64>,
    v: Vec<f64>,
    jacobian: Matrix6xX<f64>,
    feet: [usize; LEGS],
    /// Foot sphere radii (m).
    foot_radius: [f64; LEGS],
    /// q index of each leg's three joints, legs in [`models::LEG_NAMES`] order.
    joint_q: [[usize; 3]; LEGS],
    /// v index of each leg's three joints.
    joint_v: [[usize; 3]; LEGS],
    /// Foot centres in the torso frame at the standing posture.
    nominal_feet: [Vector3<f64>; LEGS],
    /// Effort limit of each actuated joint, in model order.
    effort: [f64; JOINTS],
    legs: [LegKinematics; LEGS],
}

impl Robot {
    /// Finds the legs of `description` in `model` by name and computes the standing foot
    /// positions. The model's moving joints must be the free-flyer and the twelve leg joints.
    pub fn new(model: Model, description: &Description) -> Result<Self> {
        if !model.has_floating_base() {
            return Err(Error::Model("the first joint must be a free-flyer".into()));
        }
        if model.nv() != 6 + JOINTS || model.nq() != 7 + JOINTS {
            return Err(Error::Model(format!(
                "the model has nq = {} and nv = {}; a quadruped of twelve one-coordinate joints \
                 has nq = 19 and nv = 18",
                model.nq(),
                model.nv()
            )));
        }
        let indices = description.leg_joints(&model).map_err(|e| Error::Model(e.to_string()))?;
        let joint = |leg: usize, k: usize| &model.joints()[indices[leg][k]];
        let joint_q = std::array::from_fn(|leg| std::array::from_fn(|k| joint(leg, k).idx_q));
        let joint_v = std::array::from_fn(|leg| std::array::from_fn(|k| joint(leg, k).idx_v));
        let effort = std::array::from_fn(|k| model.effort_limit()[6 + k]);
        let mut feet = [0; LEGS];
        for (leg, foot) in description.legs.iter().zip(&mut feet) {
            *foot = model
                .frame_index(&leg.foot)
                .map_err(|_| Error::Model(format!("no frame named '{}'", leg.foot)))?;
        }
        let (nq, nv) = (model.nq(), model.nv());
        let mut robot = Self {
            data: Data::new(&model),
            q: vec![0.0; nq],
            v: vec![0.0; nv],
            jacobian: Matrix6xX::zeros(nv),
            model,
            feet,
            foot_radius: description.legs.each_ref().map(|l| l.foot_radius),
            joint_q,
            joint_v,
            nominal_feet: [Vector3::zeros(); LEGS],
            effort,
            legs: [LegKinematics::default(); LEGS],
        };
        let posture = description.legs.each_ref().map(|l| l.standing);
        robot.nominal_feet = robot.feet_at_posture(&posture)?;
        Ok(robot)
    }

    /// Foot centres in the torso frame with each leg at its `posture`.
    fn feet_at_posture(&mut self, posture: &[[f64; 3]; LEGS]) -> Result<[Vector3<f64>; LEGS]> {
        spatial::neutral(&self.model, &mut self.q)?;
        for (joints, values) in self.joint_q.iter().zip(posture) {
            for (&iq, &value) in joints.iter().zip(values) {
                self.q[iq] = value;
            }
        }
        spatial::forward_kinematics(&self.model, &mut self.data, &self.q)?;
        let mut out = [Vector3::zeros(); LEGS];
        for (o, &foot) in out.iter_mut().zip(&self.feet) {
            *o = spatial::frame_placement(&self.model, &self.data, foot)?.translation;
        }
        Ok(out)
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Foot centres in the torso frame at the nominal posture.
    pub fn nominal_feet(&self) -> &[Vector3<f64>; LEGS] {
        &self.nominal_feet
    }

    /// Foot sphere radii (m), per leg.
    pub fn foot_radius(&self) -> &[f64; LEGS] {
        &self.foot_radius
    }

    /// Effort limit of each actuated joint in model order (N m): infinity for none, never
    /// negative (the model refuses a negative one).
    pub fn effort(&self) -> &[f64; JOINTS] {
        &self.effort
    }

    /// The kinematics of the last update.
    pub fn legs(&self) -> &[LegKinematics; LEGS] {
        &self.legs
    }

    /// Computes every leg's kinematics at `state`, without allocating.
    pub fn update(&mut self, state: &RobotState) -> Result<()> {
        self.write_generalized(state);
        // The feet's drift accelerations (forward kinematics at zero acceleration) first: the
        // dynamics calls below do not promise to leave Data's twists and accelerations as
        // forward kinematics left them.
        spatial::forward_kinematics_velocity(&self.model, &mut self.data, &self.q, &self.v)?;
        for leg in 0..LEGS {
            let foot = self.feet[leg];
            let a = spatial::frame_classical_acceleration(
                &self.model,
                &self.data,
                foot,
                ReferenceFrame::LocalWorldAligned,
            )?;
            self.legs[leg].drift = a.linear;
        }
        spatial::crba(&self.model, &mut self.data, &self.q)?;
        for leg in 0..LEGS {
            let columns = self.joint_v[leg];
            let m = self.data.mass_matrix();
            self.legs[leg].inertia = Matrix3::from_fn(|r, c| m[(columns[r], columns[c])]);
            self.legs[leg].coupling = Matrix6x3::from_fn(|r, c| m[(r, columns[c])]);
        }
        spatial::nonlinear_effects(&self.model, &mut self.data, &self.q, &self.v)?;
        spatial::compute_joint_jacobians(&self.model, &mut self.data, &self.q)?;
        for leg in 0..LEGS {
            spatial::frame_jacobian(
                &self.model,
                &self.data,
                self.feet[leg],
                ReferenceFrame::LocalWorldAligned,
                &mut self.jacobian,
            )?;
            let position =
                spatial::frame_placement(&self.model, &self.data, self.feet[leg])?.translation;
            let linear = self.jacobian.fixed_rows::<3>(0);
            let columns = self.joint_v[leg];
            let bias = self.data.nle();
            let kin = &mut self.legs[leg];
            kin.position = position;
            kin.velocity = linear * nalgebra::DVectorView::from_slice(&self.v, self.v.len());
            kin.jacobian = Matrix3::from_fn(|r, c| linear[(r, columns[c])]);
            kin.bias = Vector3::from_fn(|r, _| bias[columns[r]]);
        }
        Ok(())
    }

    /// The v index of each leg's three joints: where its torques go in model order, less 6.
    pub fn joint_v(&self) -> &[[usize; 3]; LEGS] {
        &self.joint_v
    }

    /// Fills Pinocchio-layout `q` and `v` (base twist in the base frame) from `state`, whose
    /// joints are in model order.
    fn write_generalized(&mut self, state: &RobotState) {
        let rotation = state.base_orientation.to_rotation_matrix();
        let (v_base, w_base) = (
            rotation.inverse() * state.base_linear_velocity,
            rotation.inverse() * state.base_angular_velocity,
        );
        let quaternion: &UnitQuaternion<f64> = &state.base_orientation;
        self.q[..3].copy_from_slice(state.base_position.as_slice());
        self.q[3..7].copy_from_slice(quaternion.coords.as_slice());
        self.v[..3].copy_from_slice(v_base.as_slice());
        self.v[3..6].copy_from_slice(w_base.as_slice());
        self.q[7..].copy_from_slice(&state.joint_positions);
        self.v[6..].copy_from_slice(&state.joint_velocities);
    }
}
