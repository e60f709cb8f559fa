//! The torso's centroidal model: one rigid body, because the paper neglects the legs (eq. 8).

use nalgebra::{Matrix3, Matrix6, Vector3};
use spatial::{Force, Model};

use crate::{Error, Result};

/// The torso as one rigid body: its mass, its centre of mass in the torso (base) frame and
/// its rotational inertia about that centre, in torso axes.
///
/// The paper's control model keeps only the torso (eq. 8: "only the weight of the torso is
/// considered"), so the centroidal momentum matrix of eq. 11 is the torso's spatial inertia
/// at its centre of mass, and the mass is the one quantity the height controller identifies
/// and writes back ([`TorsoModel::set_mass`]). The inertia stays the nominal one: the paper
/// identifies only the weight.
#[derive(Clone, Debug, PartialEq)]
pub struct TorsoModel {
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl TorsoModel {
    /// A torso of `mass` (kg) with its centre of mass at `com` in the torso frame and the
    /// rotational inertia `inertia` about that centre, in torso axes.
    pub fn new(mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Result<Self> {
        check_mass("torso mass", mass)?;
        Ok(Self { mass, com, inertia })
    }

    /// The body carried by the free-flyer joint of `model` (the URDF root link, with any
    /// links fixed to it merged in).
    pub fn from_model(model: &Model) -> Result<Self> {
        if !model.has_floating_base() {
            return Err(Error::NoFloatingBase);
        }
        let body = &model.joints()[0].inertia;
        Self::new(body.mass(), body.com(), body.rotational_at_com())
    }

    /// The whole robot as one rigid body at configuration `q` (the standing posture): its
    /// total mass, its centre of mass in the base frame, and its composite rotational inertia
    /// about that centre in base axes (`spatial::ccrba`'s `Ig`, rotated into the base frame).
    /// On robots whose legs are heavy, this is the body whose balance the stance forces
    /// decide: the base alone puts the centre of mass where it is not.
    pub fn whole_body(model: &Model, q: &[f64]) -> Result<Self> {
        if !model.has_floating_base() {
            return Err(Error::NoFloatingBase);
        }
        let mut data = spatial::Data::new(model);
        let v = vec![0.0; model.nv()];
        spatial::ccrba(model, &mut data, q, &v)?;
        let base = data.joint_placements()[0];
        let rotation = base.rotation;
        let ig = data.centroidal_inertia();
        let com = base.inverse().act_point(data.com());
        let inertia = rotation.transpose() * ig.rotational_at_com() * rotation;
        Self::new(ig.mass(), com, inertia)
    }

    /// The mass used in the dynamics (kg): the nominal one, or the last identified one.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Replaces the mass by an identified one (the paper's section 5.2). Refuses a mass that
    /// is not positive and finite, and keeps the previous one.
    pub fn set_mass(&mut self, mass: f64) -> Result<()> {
        check_mass("identified mass", mass)?;
        self.mass = mass;
        Ok(())
    }

    /// Moves the centre of mass to `com` (torso frame), as an identified offset of the load
    /// does. Refuses a non-finite one.
    pub fn set_com(&mut self, com: Vector3<f64>) -> Result<()> {
        if let Some(&value) = com.iter().find(|x| !x.is_finite()) {
            return Err(Error::BadSetting { what: "centre of mass", value });
        }
        self.com = com;
        Ok(())
    }

    /// The centre of mass in the torso frame.
    pub fn com(&self) -> &Vector3<f64> {
        &self.com
    }

    /// The rotational inertia about the centre of mass, in torso axes.
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }

    /// The centre of mass in the world, for a torso frame at `position` with orientation
    /// `rotation` (torso to world).
    pub fn com_in_world(&self, position: &Vector3<f64>, rotation: &Matrix3<f64>) -> Vector3<f64> {
        position + rotation * self.com
    }

    /// The rotational inertia about the centre of mass in world axes, `R I R^T`.
    pub fn inertia_in_world(&self, rotation: &Matrix3<f64>) -> Matrix3<f64> {
        rotation * self.inertia * rotation.transpose()
    }

    /// Eq. 11 for the torso alone: the centroidal momentum matrix `A_G1`, which maps the
    /// torso's twist at its centre of mass in world axes (linear first) to its centroidal
    /// momentum: `diag(m 1, R I R^T)`.
    pub fn centroidal_map(&self, rotation: &Matrix3<f64>) -> Matrix6<f64> {
        let mut a = Matrix6::zeros();
        a.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * self.mass));
        a.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia_in_world(rotation));
        a
    }

    /// Eq. 12 for the torso alone: `dA_G1 q1`, the rate of centroidal momentum at zero
    /// acceleration, which is the gyroscopic moment `w x (R I R^T) w` and no force.
    pub fn momentum_drift(
        &self,
        rotation: &Matrix3<f64>,
        angular_velocity: &Vector3<f64>,
    ) -> Force {
        let spin = self.inertia_in_world(rotation) * angular_velocity;
        Force::new(Vector3::zeros(), angular_velocity.cross(&spin))
    }
}

fn check_mass(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 { Ok(()) } else { Err(Error::BadMass { what, value }) }
}
