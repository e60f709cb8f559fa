//! Checks of the vectors a caller hands to an algorithm: lengths, finiteness, unit norms.

use crate::model::JointKind;
use crate::{Error, Model, Result};

/// How far from 1 the norm of a quaternion or of a `(cos, sin)` pair may be.
pub const UNIT_NORM_TOLERANCE: f64 = 1e-6;

/// A configuration must have length nq, be finite, and carry unit quaternions and unit
/// `(cos, sin)` pairs.
pub(crate) fn check_q(model: &Model, q: &[f64]) -> Result<()> {
    check_vector("q", model.nq(), q)?;
    for joint in model.joints() {
        let unit = match joint.kind {
            JointKind::FreeFlyer => joint.idx_q + 3..joint.idx_q + 7,
            JointKind::RevoluteUnbounded { .. } => joint.idx_q..joint.idx_q + 2,
            _ => continue,
        };
        let norm = q[unit.clone()].iter().map(|x| x * x).sum::<f64>().sqrt();
        if (norm - 1.0).abs() > UNIT_NORM_TOLERANCE {
            return Err(Error::NotNormalized {
                joint: joint.name.clone(),
                index: unit.start,
                len: unit.len(),
                norm,
            });
        }
    }
    Ok(())
}

/// A vector must have the expected length and be finite.
pub(crate) fn check_vector(what: &'static str, expected: usize, x: &[f64]) -> Result<()> {
    check_length(what, expected, x.len())?;
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index, value: x[index] }),
        None => Ok(()),
    }
}

/// A buffer must have the expected length.
pub(crate) fn check_length(what: &'static str, expected: usize, got: usize) -> Result<()> {
    if expected == got { Ok(()) } else { Err(Error::Dimension { what, expected, got }) }
}

/// A `Data` must have been made for a model of this shape; one made for another model would
/// index out of its buffers.
pub(crate) fn check_data(model: &Model, data: &crate::Data) -> Result<()> {
    let (joints, frames, nv) = data.shape();
    if (joints, frames, nv) == (model.joints().len(), model.frames().len(), model.nv()) {
        Ok(())
    } else {
        Err(Error::DataMismatch { model: model.name().to_string() })
    }
}

/// External forces must be one finite spatial force per joint (see
/// [`rnea_with_external_forces`](crate::rnea_with_external_forces)). An error names the first
/// bad entry by its flat index, linear part first: `fext[6 j + k]`.
pub(crate) fn check_forces(model: &Model, fext: &[crate::Force]) -> Result<()> {
    check_length("fext", model.joints().len(), fext.len())?;
    for (j, f) in fext.iter().enumerate() {
        if let Some(k) = f.to_vector().iter().position(|x| !x.is_finite()) {
            return Err(Error::NonFinite {
                what: "fext",
                index: 6 * j + k,
                value: f.to_vector()[k],
            });
        }
    }
    Ok(())
}

/// A frame index must exist in the model.
pub(crate) fn check_frame(model: &Model, frame: usize) -> Result<()> {
    if frame < model.frames().len() {
        Ok(())
    } else {
        Err(Error::UnknownFrame(format!("#{frame}")))
    }
}
