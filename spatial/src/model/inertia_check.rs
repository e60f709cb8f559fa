//! Whether a body's inertia is physical, and what a model does with one that is not.
//!
//! A rigid body's rotational inertia about its centre of mass is positive semi-definite and
//! its principal moments obey the triangle inequality (each at most the sum of the other two).
//! Real URDFs break both by small amounts (rounded CAD exports), and Pinocchio loads them: so
//! does this library by default, with a [`ModelWarning`] on the model. [`InertiaCheck::Strict`]
//! refuses them instead.

use crate::algebra::Inertia;
use crate::{Error, Result};

/// Relative tolerance on the eigenvalues and the triangle inequality: a slight violation from
/// rounding in a URDF is no violation.
const TOLERANCE: f64 = 1e-9;

/// What to do with a body whose rotational inertia is not physical.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InertiaCheck {
    /// Accept the body and record a [`ModelWarning`] (Pinocchio's behaviour).
    #[default]
    Warn,
    /// Refuse the body with an [`Error::Model`] that names it.
    Strict,
}

/// A doubt about a model that loaded: the body and what is wrong with it.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelWarning {
    /// The rotational inertia about the centre of mass has a negative eigenvalue. Algorithms
    /// that factorise an inertia (ABA, the mass matrix's factorisation) may fail on it.
    NotPositiveSemiDefinite {
        /// The body (URDF link).
        body: String,
        /// The smallest eigenvalue (kg m^2).
        eigenvalue: f64,
    },
    /// One principal moment exceeds the sum of the other two, which no distribution of mass
    /// gives.
    TriangleInequality {
        /// The body (URDF link).
        body: String,
        /// The principal moments, smallest first (kg m^2).
        moments: [f64; 3],
    },
}

impl std::fmt::Display for ModelWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotPositiveSemiDefinite { body, eigenvalue } => write!(
                f,
                "body '{body}' has a rotational inertia with eigenvalue {eigenvalue:.4e}, which \
                 is not positive semi-definite"
            ),
            Self::TriangleInequality { body, moments: [a, b, c] } => write!(
                f,
                "body '{body}' has principal moments {a:.4e}, {b:.4e}, {c:.4e}, which break the \
                 triangle inequality"
            ),
        }
    }
}

/// Checks a body's inertia. A mass that is negative or not finite, or an inertia that is not
/// finite, is always an error; a rotational inertia that is not physical is a warning or, with
/// [`InertiaCheck::Strict`], an error.
pub(crate) fn check_inertia(
    inertia: &Inertia,
    body: &str,
    check: InertiaCheck,
) -> Result<Option<ModelWarning>> {
    let m = inertia.mass();
    if !m.is_finite() || m < 0.0 {
        return Err(Error::Model(format!(
            "body '{body}' has mass {m}, which must be finite and non-negative"
        )));
    }
    let rotational = inertia.rotational_at_com();
    if !rotational.iter().chain(inertia.first_moment().iter()).all(|x| x.is_finite()) {
        return Err(Error::Model(format!("body '{body}' has an inertia that is not finite")));
    }
    // Rounding: the inertia about the centre of mass is recovered from the one about the
    // origin by adding m [c]x^2, so it is known only to about eps m |c|^2; the tolerance is
    // relative to that size too. The eigenvalues are those of the inertia scaled to unit size,
    // since at full size entries near f64::MAX overflow them (and the tolerance) to infinity.
    let c = inertia.com();
    let size = rotational.amax().max(m * c.amax() * c.amax());
    if size == 0.0 {
        return Ok(None);
    }
    let mut scaled: [f64; 3] = (rotational / size).symmetric_eigenvalues().into();
    scaled.sort_by(f64::total_cmp);
    let moments = scaled.map(|x| x * size);
    let warning = if scaled[0] < -TOLERANCE {
        Some(ModelWarning::NotPositiveSemiDefinite {
            body: body.to_string(),
            eigenvalue: moments[0],
        })
    } else if scaled[2] > scaled[0] + scaled[1] + TOLERANCE {
        Some(ModelWarning::TriangleInequality { body: body.to_string(), moments })
    } else {
        None
    };
    match (warning, check) {
        (Some(w), InertiaCheck::Strict) => Err(Error::Model(w.to_string())),
        (warning, _) => Ok(warning),
    }
}
