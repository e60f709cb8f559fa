//! The dynamics library on flat `f64` buffers, the shape JavaScript's typed arrays have: a URDF
//! model with its workspace, and the mass matrix, RNEA, ABA, the centroidal momentum matrix and
//! frame placements for given `q`, `v`, `a`.
//!
//! Matrices are returned **row-major** (`m[i * cols + j]` is row `i`, column `j`), 4 x 4
//! placements one after the other. Errors are `spatial`'s messages as strings; the bindings turn
//! them into JavaScript exceptions.

use spatial::urdf::{self, Root};
use spatial::{Data, FrameKind, Model};

/// A model and its workspace.
#[derive(Clone, Debug)]
pub struct Dynamics {
    model: Model,
    data: Data,
}

/// The library's result: a message on error.
pub type Result<T> = std::result::Result<T, String>;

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

fn row_major(rows: usize, cols: usize, at: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    (0..rows).flat_map(|i| (0..cols).map(move |j| (i, j))).map(|(i, j)| at(i, j)).collect()
}
