//! The wasm-bindgen layer: JavaScript classes over [`Demo`] and [`KernelBench`] (`RobotModel`,
//! the panic hook and the error helper are `spatial_wasm`'s). Every `Err` becomes a JavaScript
//! `Error` carrying the library's message.

use js_sys::{Array, Object};
use spatial_wasm::bindings::{error, set};
use wasm_bindgen::prelude::*;

use controller::models::{BUILTIN, Description, UrdfSource};

use crate::demo::{Demo, DemoState, TerrainChoice, parse_estimator, parse_gait, parse_kind};
use crate::kernels::KernelBench;

/// The paper's vehicle on the plant with the paper's controller (module `demo`).
#[wasm_bindgen]
pub struct Simulation {
    demo: Demo,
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
