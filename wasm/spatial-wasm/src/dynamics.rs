//! The dynamics library on flat `f64` buffers, the shape JavaScript's typed arrays have: a URDF
//! model with its workspace, and the mass matrix, RNEA, ABA (both with external forces, and
//! their derivatives), the centroidal momentum matrix and frame placements for given `q`, `v`,
//! `a`.
//!
//! Matrices are returned **row-major** (`m[i * cols + j]` is row `i`, column `j`), 4 x 4
//! placements one after the other. External forces `fext` come flat: 6 numbers per joint
//! ([`Dynamics::joint_count`], the universe not counted), in model order, each the force then
//! the moment, in that joint's frame. Errors are `spatial`'s messages as strings; the bindings
//! turn them into JavaScript exceptions.

use spatial::urdf::{self, Root};
use spatial::{Data, Force, FrameKind, Model, Vector3};

/// A model and its workspace.
#[derive(Clone, Debug)]
pub struct Dynamics {
    model: Model,
    data: Data,
}

/// The library's result: a message on error.
pub type Result<T> = std::result::Result<T, String>;

/// The derivatives of inverse dynamics at `(q, v, a)`, nv x nv row-major each.
#[derive(Clone, Debug, PartialEq)]
pub struct RneaDerivatives {
    /// The torques `tau(q, v, a)` (with the external forces, when given).
    pub tau: Vec<f64>,
    /// `d tau / dq`, column `k` along the tangent direction `k` of the configuration.
    pub dtau_dq: Vec<f64>,
    /// `d tau / dv`.
    pub dtau_dv: Vec<f64>,
}

/// The derivatives of forward dynamics at `(q, v, tau)`, nv x nv row-major each.
#[derive(Clone, Debug, PartialEq)]
pub struct AbaDerivatives {
    /// The accelerations `ddq(q, v, tau)` (with the external forces, when given).
    pub ddq: Vec<f64>,
    /// `d ddq / dq`, column `k` along the tangent direction `k` of the configuration.
    pub ddq_dq: Vec<f64>,
    /// `d ddq / dv`.
    pub ddq_dv: Vec<f64>,
    /// `d ddq / dtau`, the inverse of the mass matrix.
    pub ddq_dtau: Vec<f64>,
}

fn message(e: spatial::Error) -> String {
    e.to_string()
}

impl Dynamics {
    /// Reads URDF text, with a free-flyer root (`floating`) or the root link welded to the world.
    pub fn from_urdf(xml: &str, floating: bool) -> Result<Self> {
        let root = if floating { Root::FreeFlyer } else { Root::Fixed };
        let model = urdf::from_str(xml, root).map_err(message)?;
        Ok(Self::from_model(model))
    }

    /// A model built in Rust.
    pub fn from_model(model: Model) -> Self {
        let data = Data::new(&model);
        Self { model, data }
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Size of q.
    pub fn nq(&self) -> usize {
        self.model.nq()
    }

    /// Size of v.
    pub fn nv(&self) -> usize {
        self.model.nv()
    }

    /// The neutral configuration.
    pub fn neutral(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.model.nq()];
        spatial::neutral(&self.model, &mut q).expect("q has length nq");
        q
    }

    /// The number of joints (the universe not counted, the free-flyer `root_joint` counted):
    /// `fext` holds 6 numbers for each.
    pub fn joint_count(&self) -> usize {
        self.model.joints().len()
    }

    /// Joint names, in model order (`root_joint` first for a floating base).
    pub fn joint_names(&self) -> Vec<String> {
        self.model.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// Frame names, in the order of [`Dynamics::frame_placements`].
    pub fn frame_names(&self) -> Vec<String> {
        self.model.frames().iter().map(|f| f.name.clone()).collect()
    }

    /// Link (body) frame names.
    pub fn link_names(&self) -> Vec<String> {
        self.model
            .frames()
            .iter()
            .filter(|f| f.kind == FrameKind::Body)
            .map(|f| f.name.clone())
            .collect()
    }

    /// The mass matrix `M(q)`, nv x nv, row-major.
    pub fn mass_matrix(&mut self, q: &[f64]) -> Result<Vec<f64>> {
        let m = spatial::crba(&self.model, &mut self.data, q).map_err(message)?;
        Ok(row_major(m.nrows(), m.ncols(), |i, j| m[(i, j)]))
    }

    /// Inverse dynamics `tau = M(q) a + C(q, v) v + g(q)` (RNEA).
    pub fn rnea(&mut self, q: &[f64], v: &[f64], a: &[f64]) -> Result<Vec<f64>> {
        Ok(spatial::rnea(&self.model, &mut self.data, q, v, a)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// Inverse dynamics with the external forces `fext` (flat, 6 per joint, force then moment,
    /// in the joint's frame): `tau = M a + C v + g - sum J_i^T fext_i`.
    pub fn rnea_with_external_forces(
        &mut self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        fext: &[f64],
    ) -> Result<Vec<f64>> {
        let fext = self.forces(fext)?;
        Ok(spatial::rnea_with_external_forces(&self.model, &mut self.data, q, v, a, &fext)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// The derivatives of inverse dynamics `d tau / dq` and `d tau / dv` at `(q, v, a)`, with
    /// the external forces `fext` when given (flat, as [`Dynamics::rnea_with_external_forces`]);
    /// `d tau / da` is the mass matrix.
    pub fn rnea_derivatives(
        &mut self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        fext: Option<&[f64]>,
    ) -> Result<RneaDerivatives> {
        let fext = fext.map(|f| self.forces(f)).transpose()?;
        let (dq, dv) =
            spatial::rnea_derivatives(&self.model, &mut self.data, q, v, a, fext.as_deref())
                .map_err(message)?;
        let (dtau_dq, dtau_dv) = (flat(dq), flat(dv));
        Ok(RneaDerivatives { tau: self.data.tau().as_slice().to_vec(), dtau_dq, dtau_dv })
    }

    /// The nonlinear effects `C(q, v) v + g(q)`.
    pub fn nonlinear_effects(&mut self, q: &[f64], v: &[f64]) -> Result<Vec<f64>> {
        Ok(spatial::nonlinear_effects(&self.model, &mut self.data, q, v)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// Forward dynamics: the accelerations under torques `tau` (ABA).
    pub fn aba(&mut self, q: &[f64], v: &[f64], tau: &[f64]) -> Result<Vec<f64>> {
        Ok(spatial::aba(&self.model, &mut self.data, q, v, tau)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// Forward dynamics with the external forces `fext` (flat, as
    /// [`Dynamics::rnea_with_external_forces`]).
    pub fn aba_with_external_forces(
        &mut self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        fext: &[f64],
    ) -> Result<Vec<f64>> {
        let fext = self.forces(fext)?;
        Ok(spatial::aba_with_external_forces(&self.model, &mut self.data, q, v, tau, &fext)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// The derivatives of forward dynamics `d ddq / dq`, `d ddq / dv` and `d ddq / dtau`
    /// (`M^-1`) at `(q, v, tau)`, with the external forces `fext` when given (flat, as
    /// [`Dynamics::rnea_with_external_forces`]).
    pub fn aba_derivatives(
        &mut self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        fext: Option<&[f64]>,
    ) -> Result<AbaDerivatives> {
        let fext = fext.map(|f| self.forces(f)).transpose()?;
        let (dq, dv, dtau) =
            spatial::aba_derivatives(&self.model, &mut self.data, q, v, tau, fext.as_deref())
                .map_err(message)?;
        let (ddq_dq, ddq_dv, ddq_dtau) = (flat(dq), flat(dv), flat(dtau));
        Ok(AbaDerivatives { ddq: self.data.ddq().as_slice().to_vec(), ddq_dq, ddq_dv, ddq_dtau })
    }

    /// The centroidal momentum matrix `Ag(q)`, 6 x nv row-major, linear rows first, at the
    /// centre of mass with world axes.
    pub fn centroidal_map(&mut self, q: &[f64]) -> Result<Vec<f64>> {
        let v = vec![0.0; self.model.nv()];
        let ag = spatial::ccrba(&self.model, &mut self.data, q, &v).map_err(message)?;
        Ok(row_major(6, ag.ncols(), |i, j| ag[(i, j)]))
    }

    /// The centroidal momentum `hg = Ag v` (linear first).
    pub fn centroidal_momentum(&mut self, q: &[f64], v: &[f64]) -> Result<Vec<f64>> {
        spatial::ccrba(&self.model, &mut self.data, q, v).map_err(message)?;
        Ok(self.data.centroidal_momentum().to_vector().as_slice().to_vec())
    }

    /// The centre of mass at `q` (world).
    pub fn center_of_mass(&mut self, q: &[f64]) -> Result<Vec<f64>> {
        Ok(spatial::center_of_mass(&self.model, &mut self.data, q)
            .map_err(message)?
            .as_slice()
            .to_vec())
    }

    /// The world placement of every frame at `q`: 16 values a frame, each a row-major 4 x 4
    /// homogeneous matrix, frames in [`Dynamics::frame_names`] order.
    pub fn frame_placements(&mut self, q: &[f64]) -> Result<Vec<f64>> {
        spatial::forward_kinematics(&self.model, &mut self.data, q).map_err(message)?;
        spatial::update_frame_placements(&self.model, &mut self.data).map_err(message)?;
        let mut out = Vec::with_capacity(16 * self.model.frames().len());
        for placement in self.data.frame_placements() {
            let h = placement.to_homogeneous();
            out.extend(row_major(4, 4, |i, j| h[(i, j)]));
        }
        Ok(out)
    }
}

impl Dynamics {
    /// Flat external forces as one [`Force`] per joint. The length is checked here, against 6
    /// numbers per joint; the values (finite) by `spatial`, which names a bad one by its flat
    /// index `fext[6 j + k]`.
    fn forces(&self, fext: &[f64]) -> Result<Vec<Force>> {
        let expected = 6 * self.joint_count();
        if fext.len() != expected {
            return Err(message(spatial::Error::Dimension {
                what: "fext",
                expected,
                got: fext.len(),
            }));
        }
        Ok(fext
            .chunks_exact(6)
            .map(|f| Force::new(Vector3::new(f[0], f[1], f[2]), Vector3::new(f[3], f[4], f[5])))
            .collect())
    }
}

/// A matrix, row-major.
fn flat(m: &spatial::nalgebra::DMatrix<f64>) -> Vec<f64> {
    row_major(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

fn row_major(rows: usize, cols: usize, at: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    (0..rows).flat_map(|i| (0..cols).map(move |j| (i, j))).map(|(i, j)| at(i, j)).collect()
}
