//! Conversions to and from [glam](https://docs.rs/glam)'s types (the `glam` feature), for
//! renderers and game engines.
//!
//! - [`SE3`] to `DAffine3` and `DMat4` by `From` (exact: the same `f64`s), and back by `TryFrom`,
//!   which refuses a matrix that is not rigid ([`Error::NotRigid`], or [`Error::NonFinite`]
//!   for a NaN or an infinity) rather than returning an `SE3` that is not one.
//! - [`SE3`] to the `f32` `Affine3A` and `Mat4` a renderer draws with, by the named methods
//!   [`SE3::to_affine3a`] and [`SE3::to_mat4`]: they round to `f32`, so they are not `From`.
//! - [`Motion`] and [`Force`] to and from a pair of `DVec3`, **linear first** as everywhere in
//!   this crate: `(linear, angular)`, that is `(v, w)` for a twist and `(f, tau)` for a wrench.
//!   glam has no six-dimensional type, and a pair keeps the two parts apart, where a
//!   `[f64; 6]` would leave the order to be remembered.
//! - nalgebra's `Vector3` and `Matrix3` (points and rotations) to and from `DVec3`, `DMat3`
//!   and `DQuat` by functions ([`vector_to_dvec3`], [`rotation_to_dquat`], ...): both sides are
//!   foreign types, so the orphan rule allows no `From` here.
//!
//! glam's matrices are column-major like nalgebra's, and their products compose as [`SE3`]'s
//! do: `DAffine3::from(a * b)` is `DAffine3::from(a) * DAffine3::from(b)` up to rounding.
//!
//! ```
//! use spatial::glam::{DAffine3, DMat4, DVec3};
//! use spatial::glam_interop::{vector_from_dvec3, vector_to_dvec3};
//! use spatial::{SE3, Vector3};
//!
//! let placement = SE3::from_rpy(Vector3::new(1.0, 2.0, 3.0), 0.1, 0.2, 0.3);
//! let affine = DAffine3::from(&placement);
//! let p = Vector3::new(0.5, -0.25, 2.0);
//! let moved = vector_from_dvec3(affine.transform_point3(vector_to_dvec3(&p)));
//! assert!((moved - placement.act_point(&p)).norm() < 1e-12);
//! assert_eq!(SE3::try_from(affine), Ok(placement)); // the same f64s come back
//!
//! // A matrix that scales is not a placement.
//! let scaled = DMat4::from_scale(DVec3::splat(2.0)) * DMat4::from(&placement);
//! assert!(matches!(SE3::try_from(scaled), Err(spatial::Error::NotRigid { .. })));
//!
//! // What a renderer uploads: f32, column-major.
//! let columns: [f32; 16] = placement.to_mat4().to_cols_array();
//! assert_eq!(columns[12], 1.0); // the translation's x
//! ```

use glam::{Affine3A, DAffine3, DMat3, DMat4, DQuat, DVec3, Mat4, Quat, Vec3};

use crate::algorithms::input::check_vector;
use crate::{Error, Force, Matrix3, Motion, Result, SE3, Vector3};

/// How far a matrix may be from rigid and still convert to an [`SE3`]: the largest allowed
/// `|RᵀR - 1|` entry of its 3x3 block `R` (the squared length of a column minus 1, or the dot
/// product of two columns), and of the last row of a 4x4 matrix minus `[0, 0, 0, 1]`.
///
/// A rotation made in `f64` (from a unit quaternion, or a product of a few thousand rotations)
/// is within `1e-13`; a scale of `1 + 1e-9` or a rotation stored in `f32` is not, and is
/// refused.
pub const RIGID_TOLERANCE: f64 = 1e-9;

/// The point or vector `v` as a `DVec3`.
pub fn vector_to_dvec3(v: &Vector3) -> DVec3 {
    DVec3::new(v.x, v.y, v.z)
}

/// The `DVec3` `v` as a point or vector.
pub fn vector_from_dvec3(v: DVec3) -> Vector3 {
    Vector3::new(v.x, v.y, v.z)
}

/// The point or vector `v` rounded to an `f32` `Vec3`, for rendering.
pub fn vector_to_vec3(v: &Vector3) -> Vec3 {
    vector_to_dvec3(v).as_vec3()
}

/// The 3x3 matrix `m` (a rotation, an inertia, any matrix) as a `DMat3`, entry for entry.
pub fn matrix_to_dmat3(m: &Matrix3) -> DMat3 {
    // Both are column-major.
    DMat3::from_cols_slice(m.as_slice())
}

/// The `DMat3` `m` as a 3x3 matrix, entry for entry (no check that it is a rotation).
pub fn matrix_from_dmat3(m: &DMat3) -> Matrix3 {
    Matrix3::from_column_slice(&m.to_cols_array())
}

/// The unit quaternion of the rotation matrix `r`, which must be a rotation.
///
/// glam's `DQuat::from_mat3` divides by the square root of whichever of `4x², 4y², 4z², 4w²`
/// its branches show to be at least 1, so it keeps full precision at every angle, half turns
/// included; the result is then normalised.
/// Which of the two quaternions `±q` of the rotation comes out is not specified.
pub fn rotation_to_dquat(r: &Matrix3) -> DQuat {
    DQuat::from_mat3(&matrix_to_dmat3(r)).normalize()
}

/// The rotation matrix of the quaternion `q`, normalised first: any non-zero finite `q` gives a
/// rotation (a zero or non-finite `q` gives NaN entries).
pub fn rotation_from_dquat(q: DQuat) -> Matrix3 {
    matrix_from_dmat3(&DMat3::from_quat(q.normalize()))
}

/// The unit quaternion of the rotation matrix `r` rounded to an `f32` `Quat`, for rendering
/// (computed in `f64`, as [`rotation_to_dquat`], then rounded).
pub fn rotation_to_quat(r: &Matrix3) -> Quat {
    rotation_to_dquat(r).as_quat()
}

impl SE3 {
    /// This transform rounded to an `f32` `Affine3A`, for rendering.
    pub fn to_affine3a(&self) -> Affine3A {
        DAffine3::from(self).as_affine3a()
    }

    /// This transform's 4x4 homogeneous matrix rounded to an `f32` `Mat4`, for rendering
    /// (`to_cols_array` gives the column-major order WebGL and three.js take).
    pub fn to_mat4(&self) -> Mat4 {
        DMat4::from(self).as_mat4()
    }
}

impl From<&SE3> for DAffine3 {
    /// The same transform: `matrix3` is the rotation and `translation` the translation.
    fn from(x: &SE3) -> DAffine3 {
        DAffine3::from_mat3_translation(
            matrix_to_dmat3(&x.rotation),
            vector_to_dvec3(&x.translation),
        )
    }
}

impl From<SE3> for DAffine3 {
    /// The same transform: `matrix3` is the rotation and `translation` the translation.
    fn from(x: SE3) -> DAffine3 {
        DAffine3::from(&x)
    }
}

impl From<&SE3> for DMat4 {
    /// The 4x4 homogeneous matrix, as [`SE3::to_homogeneous`].
    fn from(x: &SE3) -> DMat4 {
        DMat4::from_mat3_translation(matrix_to_dmat3(&x.rotation), vector_to_dvec3(&x.translation))
    }
}

impl From<SE3> for DMat4 {
    /// The 4x4 homogeneous matrix, as [`SE3::to_homogeneous`].
    fn from(x: SE3) -> DMat4 {
        DMat4::from(&x)
    }
}

impl TryFrom<DAffine3> for SE3 {
    type Error = Error;

    /// The same transform, if it is rigid to [`RIGID_TOLERANCE`]. A NaN or an infinity gives
    /// [`Error::NonFinite`] with its index in `to_cols_array` order (the columns of `matrix3`,
    /// then `translation`); a scale, shear or reflection gives [`Error::NotRigid`]. The entries
    /// are taken as they are, not re-orthonormalised.
    fn try_from(a: DAffine3) -> Result<SE3> {
        check_vector("DAffine3", 12, &a.to_cols_array())?;
        check_rotation("DAffine3", &a.matrix3)?;
        Ok(SE3::new(matrix_from_dmat3(&a.matrix3), vector_from_dvec3(a.translation)))
    }
}

impl TryFrom<DMat4> for SE3 {
    type Error = Error;

    /// The transform of a homogeneous matrix, if it is rigid to [`RIGID_TOLERANCE`]. A NaN or
    /// an infinity gives [`Error::NonFinite`] with its index in `to_cols_array` (column-major)
    /// order; a last row other than `[0, 0, 0, 1]` (a projection) or a 3x3 block that scales,
    /// shears or reflects gives [`Error::NotRigid`]. The entries are taken as they are, not
    /// re-orthonormalised.
    fn try_from(m: DMat4) -> Result<SE3> {
        check_vector("DMat4", 16, &m.to_cols_array())?;
        let last_row = m.row(3);
        if (last_row - glam::DVec4::W).abs().max_element() > RIGID_TOLERANCE {
            return Err(Error::NotRigid {
                what: "DMat4",
                reason: format!("its last row is {last_row}, not [0, 0, 0, 1]"),
            });
        }
        let rotation = DMat3::from_mat4(m);
        check_rotation("DMat4", &rotation)?;
        Ok(SE3::new(matrix_from_dmat3(&rotation), vector_from_dvec3(m.w_axis.truncate())))
    }
}

/// [`Error::NotRigid`] unless the finite 3x3 block `r` is a rotation to [`RIGID_TOLERANCE`]:
/// unit columns (no scale), orthogonal columns (no shear) and determinant +1 (no reflection).
fn check_rotation(what: &'static str, r: &DMat3) -> Result<()> {
    let not_rigid = |reason: String| Err(Error::NotRigid { what, reason });
    let columns = [r.x_axis, r.y_axis, r.z_axis];
    for (i, c) in columns.iter().enumerate() {
        if (c.length_squared() - 1.0).abs() > RIGID_TOLERANCE {
            return not_rigid(format!(
                "it scales: column {i} of its 3x3 block has length {}, not 1",
                c.length()
            ));
        }
    }
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let dot = columns[i].dot(columns[j]);
        if dot.abs() > RIGID_TOLERANCE {
            return not_rigid(format!(
                "it shears: columns {i} and {j} of its 3x3 block have dot product {dot}, not 0"
            ));
        }
    }
    let det = r.determinant();
    if det < 0.0 {
        return not_rigid(format!("it reflects: its 3x3 block has determinant {det}, not 1"));
    }
    Ok(())
}

/// The conversions of a spatial vector type to and from its `(linear, angular)` pair.
macro_rules! pair_conversions {
    ($t:ident, $doc_to:literal, $doc_from:literal) => {
        impl From<$t> for (DVec3, DVec3) {
            #[doc = $doc_to]
            fn from(x: $t) -> (DVec3, DVec3) {
                (vector_to_dvec3(&x.linear), vector_to_dvec3(&x.angular))
            }
        }

        impl From<&$t> for (DVec3, DVec3) {
            #[doc = $doc_to]
            fn from(x: &$t) -> (DVec3, DVec3) {
                (vector_to_dvec3(&x.linear), vector_to_dvec3(&x.angular))
            }
        }

        impl From<(DVec3, DVec3)> for $t {
            #[doc = $doc_from]
            fn from((linear, angular): (DVec3, DVec3)) -> $t {
                $t::new(vector_from_dvec3(linear), vector_from_dvec3(angular))
            }
        }
    };
}

pair_conversions!(
    Motion,
    "The pair `(linear, angular)`: linear velocity first, then angular velocity.",
    "The motion of the pair `(linear, angular)`: linear velocity first, then angular velocity."
);
pair_conversions!(
    Force,
    "The pair `(linear, angular)`: the force first, then the moment.",
    "The force of the pair `(linear, angular)`: the force first, then the moment."
);
