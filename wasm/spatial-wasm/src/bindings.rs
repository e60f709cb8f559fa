//! The wasm-bindgen layer: the JavaScript class `RobotModel` over [`Dynamics`], the panic hook,
//! and the helpers that crates building on this one share ([`error`], [`set`]). Every `Err`
//! becomes a JavaScript `Error` carrying the library's message.
//!
//! The TypeScript declarations say what the glue really takes: every vector parameter is an
//! `ArrayLike<number>` (a `Float64Array` or a plain array, copied into WebAssembly memory), and
//! the derivatives come back as the interfaces `RneaDerivatives` and `AbaDerivatives`.

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use crate::dynamics::{AbaDerivatives, Dynamics, RneaDerivatives};

#[wasm_bindgen(typescript_custom_section)]
const DERIVATIVES: &str = r#"
/** What `rneaDerivatives` returns; each matrix nv x nv, row-major. */
export interface RneaDerivatives {
  /** The torques tau(q, v, a), as `rnea` gives them (nv). */
  tau: Float64Array;
  /** d tau / dq: `dtauDq[i * nv + j]` is d tau_i / dq_j, along q's tangent direction j (the index of v). */
  dtauDq: Float64Array;
  /** d tau / dv. */
  dtauDv: Float64Array;
}

/** What `abaDerivatives` returns; each matrix nv x nv, row-major. */
export interface AbaDerivatives {
  /** The accelerations ddq(q, v, tau), as `aba` gives them (nv). */
  ddq: Float64Array;
  /** d ddq / dq: `ddqDq[i * nv + j]` is d ddq_i / dq_j, along q's tangent direction j (the index of v). */
  ddqDq: Float64Array;
  /** d ddq / dv. */
  ddqDv: Float64Array;
  /** d ddq / dtau, the inverse of the mass matrix. */
  ddqDtau: Float64Array;
}
"#;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Installs the panic hook: a panic (a bug, never bad input) is written to the console with
/// its message and location before the module traps.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| console_error(&format!("spatial-wasm panicked: {info}"))));
}

/// Panics with `message`, to check the panic hook. The call throws a `RuntimeError` after the
/// console has the message.
#[wasm_bindgen(js_name = debugPanic)]
pub fn debug_panic(message: &str) {
    panic!("{message}");
}

/// A JavaScript `Error` carrying `message`: what every binding's `Err` becomes.
pub fn error(message: String) -> JsError {
    JsError::new(&message)
}

/// Sets `object[key] = value` on a plain object built here.
pub fn set(object: &Object, key: &str, value: JsValue) {
    // Setting a property on a plain new object cannot fail.
    let _ = Reflect::set(object, &JsValue::from_str(key), &value);
}

/// A plain object of `Float64Array`s.
fn arrays<const N: usize>(entries: [(&str, Vec<f64>); N]) -> Object {
    let o = Object::new();
    for (key, values) in entries {
        set(&o, key, Float64Array::from(values.as_slice()).into());
    }
    o
}

/// A URDF model and its workspace: the dynamics library for JavaScript. Vectors go in as any
/// array-like of numbers and come back as `Float64Array`s; matrices come back row-major
/// (`m[i * cols + j]`). External forces `fext` are flat: 6 numbers per joint (`jointCount`, in
/// `jointNames()` order), the force then the moment, in that joint's frame.
#[wasm_bindgen(js_name = RobotModel)]
pub struct JsRobotModel(Dynamics);

#[wasm_bindgen(js_class = RobotModel)]
impl JsRobotModel {
    /// Reads URDF text; `floatingBase` (default true) gives the root link a free-flyer joint
    /// (Pinocchio's `buildModelFromXML` with `JointModelFreeFlyer`). Throws an `Error` naming
    /// what is wrong with the file.
    #[wasm_bindgen(constructor)]
    pub fn new(
        urdf: &str,
        #[wasm_bindgen(js_name = floatingBase)] floating_base: Option<bool>,
    ) -> Result<JsRobotModel, JsError> {
        Dynamics::from_urdf(urdf, floating_base.unwrap_or(true)).map(Self).map_err(error)
    }

    /// Size of q (`model.nq`).
    #[wasm_bindgen(getter)]
    pub fn nq(&self) -> usize {
        self.0.nq()
    }

    /// Size of v (`model.nv`).
    #[wasm_bindgen(getter)]
    pub fn nv(&self) -> usize {
        self.0.nv()
    }

    /// Total mass in kg (`computeTotalMass`).
    #[wasm_bindgen(getter, js_name = totalMass)]
    pub fn total_mass(&self) -> f64 {
        self.0.model().total_mass()
    }

    /// The model's name (the URDF robot's).
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.0.model().name().to_string()
    }

    /// The neutral configuration (`neutral`), nq long: a free-flyer's base at the origin with
    /// the identity quaternion, `q[3]` to `q[6]` = `[qx, qy, qz, qw]` = `[0, 0, 0, 1]`.
    pub fn neutral(&self) -> Vec<f64> {
        self.0.neutral()
    }

    /// The number of joints, `jointNames().length` (the free-flyer `root_joint` counted, the
    /// universe not): `fext` holds `6 * jointCount` numbers.
    #[wasm_bindgen(getter, js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.0.joint_count()
    }

    /// Joint names in model order (`model.names[1:]`).
    #[wasm_bindgen(js_name = jointNames)]
    pub fn joint_names(&self) -> Vec<String> {
        self.0.joint_names()
    }

    /// Frame names, the order of `framePlacements` (`model.frames`).
    #[wasm_bindgen(js_name = frameNames)]
    pub fn frame_names(&self) -> Vec<String> {
        self.0.frame_names()
    }

    /// The mass matrix M(q), nv x nv row-major (`crba`, both triangles filled).
    #[wasm_bindgen(js_name = massMatrix)]
    pub fn mass_matrix(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.mass_matrix(q).map_err(error)
    }

    /// Inverse dynamics tau(q, v, a) (`rnea`). `fext` (optional; `undefined` or `null` for
    /// none): external forces on the bodies, 6 numbers per joint (`jointCount`), the force then
    /// the moment, each in its joint's frame; then tau = M a + C v + g - sum J_i^T fext_i
    /// (`rnea(model, data, q, v, a, fext)`).
    pub fn rnea(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: &[f64],
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number> | null")] fext: Option<
            Vec<f64>,
        >,
    ) -> Result<Vec<f64>, JsError> {
        match fext {
            Some(fext) => self.0.rnea_with_external_forces(q, v, a, &fext),
            None => self.0.rnea(q, v, a),
        }
        .map_err(error)
    }

    /// The derivatives of inverse dynamics at (q, v, a), with the external forces `fext` when
    /// given (as `rnea`; `computeRNEADerivatives`): `{tau, dtauDq, dtauDv}`, `tau` of length nv
    /// and the two nv x nv row-major (`dtauDq[i * nv + j]` = d tau_i / dq_j, q's tangent
    /// direction j, the index of v). d tau / da is `massMatrix(q)`.
    #[wasm_bindgen(js_name = rneaDerivatives, unchecked_return_type = "RneaDerivatives")]
    pub fn rnea_derivatives(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] a: &[f64],
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number> | null")] fext: Option<
            Vec<f64>,
        >,
    ) -> Result<Object, JsError> {
        let RneaDerivatives { tau, dtau_dq, dtau_dv } =
            self.0.rnea_derivatives(q, v, a, fext.as_deref()).map_err(error)?;
        Ok(arrays([("tau", tau), ("dtauDq", dtau_dq), ("dtauDv", dtau_dv)]))
    }

    /// C(q, v) v + g(q) (`nonLinearEffects`).
    #[wasm_bindgen(js_name = nonlinearEffects)]
    pub fn nonlinear_effects(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.nonlinear_effects(q, v).map_err(error)
    }

    /// Forward dynamics a(q, v, tau) (`aba`), with the external forces `fext` when given (as
    /// `rnea`).
    pub fn aba(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] tau: &[f64],
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number> | null")] fext: Option<
            Vec<f64>,
        >,
    ) -> Result<Vec<f64>, JsError> {
        match fext {
            Some(fext) => self.0.aba_with_external_forces(q, v, tau, &fext),
            None => self.0.aba(q, v, tau),
        }
        .map_err(error)
    }

    /// The derivatives of forward dynamics at (q, v, tau), with the external forces `fext` when
    /// given (as `rnea`; `computeABADerivatives`): `{ddq, ddqDq, ddqDv, ddqDtau}`, `ddq` (what
    /// `aba` returns) of length nv and the three nv x nv row-major (`ddqDq[i * nv + j]` =
    /// d ddq_i / dq_j, q's tangent direction j). `ddqDtau` is M^-1.
    #[wasm_bindgen(js_name = abaDerivatives, unchecked_return_type = "AbaDerivatives")]
    pub fn aba_derivatives(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] tau: &[f64],
        #[wasm_bindgen(unchecked_optional_param_type = "ArrayLike<number> | null")] fext: Option<
            Vec<f64>,
        >,
    ) -> Result<Object, JsError> {
        let AbaDerivatives { ddq, ddq_dq, ddq_dv, ddq_dtau } =
            self.0.aba_derivatives(q, v, tau, fext.as_deref()).map_err(error)?;
        Ok(arrays([("ddq", ddq), ("ddqDq", ddq_dq), ("ddqDv", ddq_dv), ("ddqDtau", ddq_dtau)]))
    }

    /// The centroidal momentum matrix Ag(q), 6 x nv row-major, linear rows first
    /// (`ccrba`'s `data.Ag`).
    #[wasm_bindgen(js_name = centroidalMap)]
    pub fn centroidal_map(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.centroidal_map(q).map_err(error)
    }

    /// The centroidal momentum hg = Ag v, linear first (`ccrba`'s `data.hg`).
    #[wasm_bindgen(js_name = centroidalMomentum)]
    pub fn centroidal_momentum(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] v: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.centroidal_momentum(q, v).map_err(error)
    }

    /// The centre of mass in the world frame (`centerOfMass`).
    #[wasm_bindgen(js_name = centerOfMass)]
    pub fn center_of_mass(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.center_of_mass(q).map_err(error)
    }

    /// The world placement of every frame (`forwardKinematics` then `updateFramePlacements`'s
    /// `data.oMf`): 16 values each, a row-major 4 x 4 homogeneous matrix, in `frameNames()`
    /// order.
    #[wasm_bindgen(js_name = framePlacements)]
    pub fn frame_placements(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] q: &[f64],
    ) -> Result<Vec<f64>, JsError> {
        self.0.frame_placements(q).map_err(error)
    }
}
