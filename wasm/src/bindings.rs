//! The wasm-bindgen layer: JavaScript classes over [`Dynamics`], [`Demo`] and [`KernelBench`].
//! Every `Err` becomes a JavaScript `Error` carrying the library's message.

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

use controller::models::{BUILTIN, Description, UrdfSource};

use crate::demo::{Demo, DemoState, TerrainChoice, parse_estimator, parse_gait, parse_kind};
use crate::dynamics::{AbaDerivatives, Dynamics, RneaDerivatives};
use crate::kernels::KernelBench;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Installs the panic hook: a panic (a bug, never bad input) is written to the console with
/// its message and location before the module traps.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| console_error(&format!("trot_wasm panicked: {info}"))));
}

/// Panics with `message`, to check the panic hook. The call throws a `RuntimeError` after the
/// console has the message.
#[wasm_bindgen(js_name = debugPanic)]
pub fn debug_panic(message: &str) {
    panic!("{message}");
}

fn error(message: String) -> JsError {
    JsError::new(&message)
}

/// A URDF model and its workspace: the dynamics library for JavaScript. Matrices come back
/// row-major in a `Float64Array`. External forces `fext` are flat: 6 numbers per joint
/// (`jointCount`, in `jointNames()` order), the force then the moment, in that joint's frame.
#[wasm_bindgen(js_name = RobotModel)]
pub struct JsRobotModel(Dynamics);

#[wasm_bindgen(js_class = RobotModel)]
impl JsRobotModel {
    /// Reads URDF text; `floatingBase` (default true) gives the root link a free-flyer joint.
    /// Throws an `Error` naming what is wrong with the file.
    #[wasm_bindgen(constructor)]
    pub fn new(urdf: &str, floating_base: Option<bool>) -> Result<JsRobotModel, JsError> {
        Dynamics::from_urdf(urdf, floating_base.unwrap_or(true)).map(Self).map_err(error)
    }

    /// Size of q.
    #[wasm_bindgen(getter)]
    pub fn nq(&self) -> usize {
        self.0.nq()
    }

    /// Size of v.
    #[wasm_bindgen(getter)]
    pub fn nv(&self) -> usize {
        self.0.nv()
    }

    /// Total mass (kg).
    #[wasm_bindgen(getter, js_name = totalMass)]
    pub fn total_mass(&self) -> f64 {
        self.0.model().total_mass()
    }

    /// The model's name.
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.0.model().name().to_string()
    }

    /// The neutral configuration.
    pub fn neutral(&self) -> Vec<f64> {
        self.0.neutral()
    }

    /// The number of joints, `jointNames().length` (the free-flyer `root_joint` counted, the
    /// universe not): `fext` holds `6 * jointCount` numbers.
    #[wasm_bindgen(getter, js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.0.joint_count()
    }

    /// Joint names in model order.
    #[wasm_bindgen(js_name = jointNames)]
    pub fn joint_names(&self) -> Vec<String> {
        self.0.joint_names()
    }

    /// Frame names, the order of `framePlacements`.
    #[wasm_bindgen(js_name = frameNames)]
    pub fn frame_names(&self) -> Vec<String> {
        self.0.frame_names()
    }

    /// The mass matrix M(q), nv x nv row-major (CRBA).
    #[wasm_bindgen(js_name = massMatrix)]
    pub fn mass_matrix(&mut self, q: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.mass_matrix(q).map_err(error)
    }

    /// Inverse dynamics tau(q, v, a) (RNEA). `fext` (optional; `undefined` or `null` for none):
    /// external forces on the bodies, 6 numbers per joint (`jointCount`), the force then the
    /// moment, each in its joint's frame; then tau = M a + C v + g - sum J_i^T fext_i.
    pub fn rnea(
        &mut self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        fext: Option<Vec<f64>>,
    ) -> Result<Vec<f64>, JsError> {
        match fext {
            Some(fext) => self.0.rnea_with_external_forces(q, v, a, &fext),
            None => self.0.rnea(q, v, a),
        }
        .map_err(error)
    }

    /// The derivatives of inverse dynamics at (q, v, a), with the external forces `fext` when
    /// given (as `rnea`): `{tau, dtauDq, dtauDv}`, `tau` of length nv and the two nv x nv
    /// row-major (`dtauDq[i * nv + j]` = d tau_i / dq_j, q's tangent direction j, the index of
    /// v). d tau / da is `massMatrix(q)`.
    #[wasm_bindgen(js_name = rneaDerivatives)]
    pub fn rnea_derivatives(
        &mut self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        fext: Option<Vec<f64>>,
    ) -> Result<Object, JsError> {
        let RneaDerivatives { tau, dtau_dq, dtau_dv } =
            self.0.rnea_derivatives(q, v, a, fext.as_deref()).map_err(error)?;
        Ok(arrays([("tau", tau), ("dtauDq", dtau_dq), ("dtauDv", dtau_dv)]))
    }

    /// C(q, v) v + g(q).
    #[wasm_bindgen(js_name = nonlinearEffects)]
    pub fn nonlinear_effects(&mut self, q: &[f64], v: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.nonlinear_effects(q, v).map_err(error)
    }

    /// Forward dynamics a(q, v, tau) (ABA), with the external forces `fext` when given (as
    /// `rnea`).
    pub fn aba(
        &mut self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        fext: Option<Vec<f64>>,
    ) -> Result<Vec<f64>, JsError> {
        match fext {
            Some(fext) => self.0.aba_with_external_forces(q, v, tau, &fext),
            None => self.0.aba(q, v, tau),
        }
        .map_err(error)
    }

    /// The derivatives of forward dynamics at (q, v, tau), with the external forces `fext` when
    /// given (as `rnea`): `{ddq, ddqDq, ddqDv, ddqDtau}`, `ddq` (what `aba` returns) of length
    /// nv and the three nv x nv row-major (`ddqDq[i * nv + j]` = d ddq_i / dq_j, q's tangent
    /// direction j). `ddqDtau` is M^-1.
    #[wasm_bindgen(js_name = abaDerivatives)]
    pub fn aba_derivatives(
        &mut self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        fext: Option<Vec<f64>>,
    ) -> Result<Object, JsError> {
        let AbaDerivatives { ddq, ddq_dq, ddq_dv, ddq_dtau } =
            self.0.aba_derivatives(q, v, tau, fext.as_deref()).map_err(error)?;
        Ok(arrays([("ddq", ddq), ("ddqDq", ddq_dq), ("ddqDv", ddq_dv), ("ddqDtau", ddq_dtau)]))
    }

    /// The centroidal momentum matrix Ag(q), 6 x nv row-major, linear rows first (CCRBA).
    #[wasm_bindgen(js_name = centroidalMap)]
    pub fn centroidal_map(&mut self, q: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.centroidal_map(q).map_err(error)
    }

    /// The centroidal momentum hg = Ag v, linear first.
    #[wasm_bindgen(js_name = centroidalMomentum)]
    pub fn centroidal_momentum(&mut self, q: &[f64], v: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.centroidal_momentum(q, v).map_err(error)
    }

    /// The centre of mass (world).
    #[wasm_bindgen(js_name = centerOfMass)]
    pub fn center_of_mass(&mut self, q: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.center_of_mass(q).map_err(error)
    }

    /// The world placement of every frame: 16 values each, row-major 4 x 4.
    #[wasm_bindgen(js_name = framePlacements)]
    pub fn frame_placements(&mut self, q: &[f64]) -> Result<Vec<f64>, JsError> {
        self.0.frame_placements(q).map_err(error)
    }
}

/// The paper's vehicle on the plant with the paper's controller (module `demo`).
#[wasm_bindgen]
pub struct Simulation {
    demo: Demo,
}

fn set(object: &Object, key: &str, value: JsValue) {
    // Setting a property on a plain new object cannot fail.
    let _ = Reflect::set(object, &JsValue::from_str(key), &value);
}

/// A plain object of `Float64Array`s.
fn arrays<const N: usize>(entries: [(&str, Vec<f64>); N]) -> Object {
    let o = Object::new();
    for (key, values) in entries {
        set(&o, key, js_sys::Float64Array::from(values.as_slice()).into());
    }
    o
}

fn state_object(s: &DemoState, fault: Option<&str>) -> Object {
    let o = Object::new();
    for (key, value) in [
        ("t", s.t),
        ("z", s.z),
        ("zDes", s.z_des),
        ("vx", s.vx),
        ("vy", s.vy),
        ("vxCommand", s.vx_command),
        ("vyCommand", s.vy_command),
        ("vxTarget", s.vx_target),
        ("vyTarget", s.vy_target),
        ("yawRateCommand", s.yaw_rate_command),
        ("yawRateTarget", s.yaw_rate_target),
        ("yawRate", s.yaw_rate),
        ("pushX", s.push[0]),
        ("pushY", s.push[1]),
        ("massEstimate", s.mass_estimate),
        ("massTrue", s.mass_true),
        ("loadMass", s.load_mass),
        ("x", s.x),
        ("y", s.y),
        ("zEstimate", s.z_estimate),
        ("vxEstimate", s.vx_estimate),
        ("vyEstimate", s.vy_estimate),
    ] {
        set(&o, key, JsValue::from_f64(value));
    }
    set(&o, "controller", JsValue::from_str(s.controller.name()));
    set(&o, "estimator", JsValue::from_str(s.estimator.name()));
    set(&o, "gait", JsValue::from_str(s.gait.name()));
    set(&o, "gaitRunning", JsValue::from_str(s.gait_running.name()));
    set(&o, "pendingController", s.pending.map_or(JsValue::NULL, |k| JsValue::from_str(k.name())));
    for (key, value) in [
        ("fallen", s.fallen),
        ("loadPresent", s.load_present),
        ("loadCarried", s.load_carried),
        ("loadOn", s.load_on),
        ("trotting", s.trotting),
    ] {
        set(&o, key, JsValue::from_bool(value));
    }
    let contacts: Array = s.contacts.iter().map(|&c| JsValue::from_bool(c)).collect();
    set(&o, "contacts", contacts.into());
    set(&o, "fault", fault.map_or(JsValue::NULL, JsValue::from_str));
    o
}

#[wasm_bindgen]
impl Simulation {
    /// The built-in robot `robot` (default `"vehicle"`; `robots()` lists them) standing on
    /// `terrain` (`"flat"`, the default, or `"slope"`) under CD+SMC, commanded its default
    /// speeds (the vehicle: the paper's 0.8 m/s forward and 0.2 m/s to the right).
    #[wasm_bindgen(constructor)]
    pub fn new(terrain: Option<String>, robot: Option<String>) -> Result<Simulation, JsError> {
        let terrain = TerrainChoice::parse(terrain.as_deref().unwrap_or("flat")).map_err(error)?;
        let robot = Description::builtin(robot.as_deref().unwrap_or("vehicle"))
            .map_err(|e| error(e.to_string()))?;
        Ok(Self { demo: Demo::with_robot(robot, terrain).map_err(error)? })
    }

    /// A robot described on the fly from URDF text (as `trot describe` does), named `name`,
    /// standing on `terrain`. Throws an `Error` saying what the URDF lacks to be a quadruped.
    #[wasm_bindgen(js_name = fromUrdf)]
    pub fn from_urdf(
        name: &str,
        urdf: String,
        terrain: Option<String>,
    ) -> Result<Simulation, JsError> {
        let terrain = TerrainChoice::parse(terrain.as_deref().unwrap_or("flat")).map_err(error)?;
        let robot =
            Description::derive(name, UrdfSource::Text(urdf)).map_err(|e| error(e.to_string()))?;
        Ok(Self { demo: Demo::with_robot(robot, terrain).map_err(error)? })
    }

    /// The built-in robots' names.
    pub fn robots() -> Vec<String> {
        BUILTIN.iter().map(|s| s.to_string()).collect()
    }

    /// The robot's name.
    #[wasm_bindgen(getter)]
    pub fn robot(&self) -> String {
        self.demo.robot().name.clone()
    }

    /// Advances by `seconds` of simulated time, as fast as it can.
    pub fn advance(&mut self, seconds: f64) -> Result<(), JsError> {
        self.demo.advance(seconds).map_err(error)
    }

    /// The operator's target speeds (m/s): forward, lateral (positive to the left).
    #[wasm_bindgen(js_name = setCommand)]
    pub fn set_command(&mut self, forward: f64, lateral: f64) -> Result<(), JsError> {
        self.demo.set_command(forward, lateral).map_err(error)
    }

    /// The operator's target yaw rate (rad/s, counter-clockwise seen from above), within
    /// `scene().yawRateMax` either way.
    #[wasm_bindgen(js_name = setYawRate)]
    pub fn set_yaw_rate(&mut self, rate: f64) -> Result<(), JsError> {
        self.demo.set_yaw_rate(rate).map_err(error)
    }

    /// The gait, one of `scene().gaits`: `"stand"`, `"trot"`, `"walk"`, `"pace"` or
    /// `"bound"`. The controller finishes the swings in progress, then starts it.
    #[wasm_bindgen(js_name = setGait)]
    pub fn set_gait(&mut self, name: &str) -> Result<(), JsError> {
        self.demo.set_gait(parse_gait(name).map_err(error)?);
        Ok(())
    }

    /// The gait chosen.
    #[wasm_bindgen(getter)]
    pub fn gait(&self) -> String {
        self.demo.gait().name().to_string()
    }

    /// Pushes the torso by a drag of `dx`, `dy` m (world): a horizontal force of
    /// `scene().push.gain` N/m times the drag, clamped at `scene().push.max` N, until
    /// `releasePush()`. Returns the force `[fx, fy]` (N).
    #[wasm_bindgen(js_name = dragPush)]
    pub fn drag_push(&mut self, dx: f64, dy: f64) -> Result<Vec<f64>, JsError> {
        self.demo.drag_push([dx, dy]).map(|f| f.to_vec()).map_err(error)
    }

    /// Ends the push.
    #[wasm_bindgen(js_name = releasePush)]
    pub fn release_push(&mut self) {
        self.demo.release_push();
    }

    /// `"cd-smc"` or `"vmc"`; takes over at the next trot cycle.
    #[wasm_bindgen(js_name = setController)]
    pub fn set_controller(&mut self, name: &str) -> Result<(), JsError> {
        self.demo.set_controller(parse_kind(name).map_err(error)?);
        Ok(())
    }

    /// Where the controller's state comes from: `"kf"` (the robot's own estimate from its IMU
    /// and joint encoders) or `"truth"` (the plant's true state). Starts the run again on the
    /// same terrain, as `setTerrain` does: the estimator starts from the robot at rest.
    #[wasm_bindgen(js_name = setEstimator)]
    pub fn set_estimator(&mut self, name: &str) -> Result<(), JsError> {
        let source = parse_estimator(name).map_err(error)?;
        self.demo.set_estimator(source).map_err(error)
    }

    /// `"kf"` or `"truth"`.
    #[wasm_bindgen(getter)]
    pub fn estimator(&self) -> String {
        self.demo.estimator().name().to_string()
    }

    /// The sliding-mode parameters lambda, eta, D and gamma_1.
    #[wasm_bindgen(js_name = setSmcParams)]
    pub fn set_smc_params(
        &mut self,
        lambda: f64,
        eta: f64,
        disturbance_bound: f64,
        gamma: f64,
    ) -> Result<(), JsError> {
        self.demo.set_smc(lambda, eta, disturbance_bound, gamma).map_err(error)
    }

    /// `[lambda, eta, D, gamma_1]` in use (or waiting to take over).
    #[wasm_bindgen(js_name = smcParams)]
    pub fn smc_params(&self) -> Vec<f64> {
        let p = self.demo.smc_params();
        vec![p.lambda, p.eta, p.disturbance_bound, p.gamma]
    }

    /// Drops a load of `mass` kg onto the torso now, from `dropHeight` m above it (default
    /// 7 % of the robot's standing height: 0.05 m on the vehicle), its centre `forward` and
    /// `left` m from the top face's centre (default 0; within `scene().load.offsetRange`).
    #[wasm_bindgen(js_name = dropLoad)]
    pub fn drop_load(
        &mut self,
        mass: f64,
        drop_height: Option<f64>,
        forward: Option<f64>,
        left: Option<f64>,
    ) -> Result<(), JsError> {
        let offset = [forward.unwrap_or(0.0), left.unwrap_or(0.0)];
        match drop_height {
            Some(height) => self.demo.drop_load_at(mass, height, offset),
            None => {
                let height = self.demo.default_drop_height();
                self.demo.drop_load_at(mass, height, offset)
            }
        }
        .map_err(error)
    }

    /// Lifts the load off now.
    #[wasm_bindgen(js_name = removeLoad)]
    pub fn remove_load(&mut self) -> Result<(), JsError> {
        self.demo.remove_load().map_err(error)
    }

    /// Starts again on the same terrain.
    pub fn reset(&mut self) -> Result<(), JsError> {
        let terrain = self.demo.terrain();
        self.demo.reset(terrain).map_err(error)
    }

    /// Starts again on `"flat"`, `"slope"` or `"step"`.
    #[wasm_bindgen(js_name = setTerrain)]
    pub fn set_terrain(&mut self, name: &str) -> Result<(), JsError> {
        let terrain = TerrainChoice::parse(name).map_err(error)?;
        self.demo.reset(terrain).map_err(error)
    }

    /// `"flat"`, `"slope"` or `"step"`.
    #[wasm_bindgen(getter)]
    pub fn terrain(&self) -> String {
        self.demo.terrain().name().to_string()
    }

    /// `{t, z, zDes, vx, vy, vxCommand, vyCommand, vxTarget, vyTarget, yawRateCommand,
    /// yawRateTarget, yawRate, pushX, pushY, massEstimate, massTrue, loadMass, x, y,
    /// zEstimate, vxEstimate, vyEstimate, controller, estimator, gait, gaitRunning,
    /// pendingController, fallen, loadPresent, loadCarried, loadOn, trotting, contacts, fault}`.
    /// `zEstimate`, `vxEstimate` and `vyEstimate` are the state the controller was given (the
    /// truth under `"truth"`).
    pub fn state(&self) -> Object {
        state_object(&self.demo.state(), self.demo.fault())
    }

    /// The world transforms of every link (feet included), then of the load: a Float32Array
    /// of column-major 4 x 4 matrices, the load's all zeros while there is none.
    pub fn transforms(&mut self) -> Vec<f32> {
        let mut out = Vec::new();
        self.demo.transforms(&mut out);
        out
    }

    /// The plot samples since the last call: a Float64Array of `[t, z, zDes, massEstimate,
    /// massTrue, vxError, vyError, zEstimate, vxErrorEstimate]` rows (`sampleWidth` of
    /// `scene()`), the errors command minus actual and command minus estimate.
    #[wasm_bindgen(js_name = takeSamples)]
    pub fn take_samples(&mut self) -> Vec<f64> {
        self.demo.take_samples()
    }

    /// The scene to draw: `{links, shapes: [{link, name, shape, placement}], load: {size,
    /// range, offsetRange}, push: {gain, max}, step: {x, height}, yawRateMax, gaits,
    /// standingHeight, terrain, samplePeriod, sampleWidth, controlPeriod}`.
    pub fn scene(&self) -> Result<JsValue, JsError> {
        js_sys::JSON::parse(&self.demo.scene_json())
            .map_err(|_| error("the scene is not valid JSON".into()))
    }
}

/// The dynamics kernels timed in WebAssembly (module `kernels`).
#[wasm_bindgen(js_name = KernelBench)]
pub struct JsKernelBench(KernelBench);

#[wasm_bindgen(js_class = KernelBench)]
impl JsKernelBench {
    /// A floating-base model from URDF text and its random states from `seed`.
    #[wasm_bindgen(constructor)]
    pub fn new(urdf: &str, seed: u32) -> Result<JsKernelBench, JsError> {
        KernelBench::new(urdf, u64::from(seed)).map(Self).map_err(error)
    }

    /// Size of v.
    #[wasm_bindgen(getter)]
    pub fn nv(&self) -> usize {
        self.0.model().nv()
    }

    /// Runs `kernel` `iterations` times; returns a checksum.
    pub fn run(&mut self, kernel: &str, iterations: usize) -> Result<f64, JsError> {
        self.0.run(kernel, iterations).map_err(error)
    }
}
