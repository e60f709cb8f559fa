//! Time stepping of one articulated system: a `spatial` model with its state `(q, v)`, the
//! external forces applied to its bodies, and the semi-implicit Euler step on the
//! configuration manifold.
//!
//! The step is `a = ABA(q, v, tau, f_ext)`, `v += dt a`, `q = integrate(q, v dt)`, where `f_ext`
//! are the applied forces, one per body, as `spatial`'s external forces:
//! symplectic Euler, first order, with the velocity updated first so that the position moves
//! with the new velocity. It is the scheme MuJoCo calls `Euler`. A higher-order scheme would
//! not pay for itself here: the step is set by the contact stiffness (see the crate
//! documentation), not by accuracy, and contacts are not smooth.

use spatial::{Data, Force, Model, SE3, Vector3};

use crate::error::{Result, check_finite};

/// A model, its state, and the buffers a step needs (allocated once).
#[derive(Clone, Debug)]
pub(crate) struct Articulation {
    model: Model,
    data: Data,
    /// Configuration, Pinocchio's layout.
    pub q: Vec<f64>,
    /// Velocity, Pinocchio's layout (free-flyer twist in the base frame).
    pub v: Vec<f64>,
    /// Generalized force of the coming steps, set by the caller; it stays as set.
    pub tau: Vec<f64>,
    /// External force on each joint's body, in the world frame about the world origin.
    wrenches: Vec<Force>,
    /// The same forces in each joint's frame, as `spatial`'s `fext`, for the step being taken.
    fext: Vec<Force>,
    q_next: Vec<f64>,
    displacement: Vec<f64>,
    /// How errors name the velocity (`"v"`, `"load v"`).
    label: &'static str,
}

impl Articulation {
    /// A system at rest at `q`; errors name its velocity `label`.
    pub fn new(model: Model, q: Vec<f64>, label: &'static str) -> Result<Self> {
        let (nv, nj) = (model.nv(), model.joints().len());
        let mut body = Articulation {
            data: Data::new(&model),
            v: vec![0.0; nv],
            tau: vec![0.0; nv],
            wrenches: vec![Force::zero(); nj],
            fext: vec![Force::zero(); nj],
            q_next: q.clone(),
            displacement: vec![0.0; nv],
            label,
            q,
            model,
        };
        body.forward_kinematics()?;
        Ok(body)
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The model, the state and the generalized force, to set the force from the state.
    pub fn torque_inputs(&mut self) -> (&Model, &[f64], &[f64], &mut [f64]) {
        (&self.model, &self.q, &self.v, &mut self.tau)
    }

    /// Computes the placement and twist of every body at the current state.
    pub fn forward_kinematics(&mut self) -> Result<()> {
        spatial::forward_kinematics_velocity(&self.model, &mut self.data, &self.q, &self.v)?;
        Ok(())
    }

    /// World placement of a joint's body (current kinematics).
    pub fn placement(&self, joint: usize) -> &SE3 {
        &self.data.joint_placements()[joint]
    }

    /// World velocity of the material point of `joint`'s body now at the world point `p`.
    pub fn point_velocity(&self, joint: usize, p: &Vector3) -> Vector3 {
        let x = self.placement(joint);
        let twist = &self.data.joint_velocities()[joint];
        let omega = x.rotation * twist.angular;
        x.rotation * twist.linear + omega.cross(&(p - x.translation))
    }

    /// The kinetic energy `v^T M v / 2` (J), from the current kinematics.
    pub fn kinetic_energy(&self) -> f64 {
        self.model
            .joints()
            .iter()
            .zip(self.data.joint_velocities())
            .map(|(j, v)| j.inertia.kinetic_energy(v))
            .sum()
    }

    /// Applies the world force `f` at the world point `p` of `joint`'s body for the coming step.
    pub fn apply_force(&mut self, joint: usize, p: &Vector3, f: &Vector3) {
        self.wrenches[joint] += Force::new(*f, p.cross(f));
    }

    /// One semi-implicit Euler step of `dt` with the generalized force `tau` plus the applied
    /// external forces, which are then cleared. Kinematics must be current.
    pub fn advance(&mut self, dt: f64, time: f64) -> Result<()> {
        for ((local, wrench), x) in
            self.fext.iter_mut().zip(&mut self.wrenches).zip(self.data.joint_placements())
        {
            *local = x.act_inv_force(wrench);
            *wrench = Force::zero();
        }
        let (model, data) = (&self.model, &mut self.data);
        let a = spatial::aba_with_external_forces(
            model, data, &self.q, &self.v, &self.tau, &self.fext,
        )?;
        for ((v, a), d) in self.v.iter_mut().zip(a.iter()).zip(&mut self.displacement) {
            *v += dt * a;
            *d = dt * *v;
        }
        check_finite(self.label, &self.v, time)?;
        spatial::integrate(&self.model, &self.q, &self.displacement, &mut self.q_next)?;
        std::mem::swap(&mut self.q, &mut self.q_next);
        Ok(())
    }

    /// Moves the body along the twist `v` (its own layout) for `dt` without dynamics: a body
    /// carried by something outside the simulation. External forces are dropped.
    pub fn carry(&mut self, dt: f64) -> Result<()> {
        self.wrenches.fill(Force::zero());
        for (d, v) in self.displacement.iter_mut().zip(&self.v) {
            *d = dt * v;
        }
        spatial::integrate(&self.model, &self.q, &self.displacement, &mut self.q_next)?;
        std::mem::swap(&mut self.q, &mut self.q_next);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A force applied at a foot moves the body as `J^T f` added to the joint torques would.
    #[test]
    fn applied_forces_act_through_the_jacobian_transpose() {
        let xml = models::vehicle::URDF;
        let model = spatial::urdf::from_str(xml, spatial::urdf::Root::FreeFlyer).unwrap();
        let mut q = vec![0.0; model.nq()];
        spatial::neutral(&model, &mut q).unwrap();
        q[8] = 0.4;
        q[9] = -0.7;
        q[3..7].copy_from_slice(&[0.1, -0.2, 0.05, (1.0f64 - 0.0525).sqrt()]);
        let mut body = Articulation::new(model.clone(), q.clone(), "v").unwrap();
        let foot = model.frame_index("FL_foot").unwrap();
        let joint = model.frames()[foot].parent_joint.unwrap();
        let p = (body.placement(joint) * &model.frames()[foot].placement).translation;
        let f = Vector3::new(10.0, -20.0, 300.0);
        body.apply_force(joint, &p, &f);
        let dt = 1e-3;
        body.advance(dt, 0.0).unwrap();

        let mut data = Data::new(&model);
        let mut jac = nalgebra::Matrix6xX::zeros(model.nv());
        spatial::compute_frame_jacobian(
            &model,
            &mut data,
            &q,
            foot,
            spatial::ReferenceFrame::LocalWorldAligned,
            &mut jac,
        )
        .unwrap();
        let tau = jac.fixed_rows::<3>(0).transpose() * f;
        let v = vec![0.0; model.nv()];
        let a = spatial::aba(&model, &mut data, &q, &v, tau.as_slice()).unwrap();
        for (k, (got, a)) in body.v.iter().zip(a.iter()).enumerate() {
            let expected = dt * a;
            assert!(
                (got - expected).abs() < 1e-9 * (1.0 + expected.abs()),
                "dof {k}: {got} vs {expected}"
            );
        }
    }
}
