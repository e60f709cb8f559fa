//! What a controller is given, in two layers, the whole of it delayed by whole control ticks:
//!
//! - the state a real robot's state estimator would give (`q`, `v`), perfect by default or
//!   with seeded Gaussian noise, and foot contact switches;
//! - the raw sensors such an estimator reads: an IMU on the torso (accelerometer and
//!   gyroscope, each with white noise and a bias random walk, ADIS16448 levels by default)
//!   and joint encoders (quantized, optionally noisy).
//!
//! The noise of the state, the IMU and the encoders come from three generators seeded from
//! the one `seed`, so that adding or changing one sensor leaves the others' noise as it was.

use nalgebra::UnitQuaternion;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use spatial::{JointKind, Model, SE3, Vector3};

use crate::error::{Result, invalid};

/// Standard deviations of the measurement noise of the estimated state (`q`, `v`), each per
/// coordinate; zero is perfect.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Noise {
    /// Base position (m).
    pub base_position: f64,
    /// Base orientation, a small rotation about each base axis (rad).
    pub base_orientation: f64,
    /// Base linear velocity, in the base frame (m/s).
    pub base_linear_velocity: f64,
    /// Base angular velocity, in the base frame (rad/s).
    pub base_angular_velocity: f64,
    /// Joint positions (rad or m).
    pub joint_position: f64,
    /// Joint velocities (rad/s or m/s).
    pub joint_velocity: f64,
}

/// The accelerometer's noise, in continuous time (Kalibr's IMU noise model); default the
/// ADIS16448's, as the EuRoC MAV dataset's `sensor.yaml` gives it.
///
/// Per sample at the IMU's rate `f`: white noise of standard deviation
/// `noise_density * sqrt(f)`, and a bias that takes a random-walk step of standard deviation
/// `bias_random_walk / sqrt(f)`. Zero is perfect.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Accelerometer {
    /// White noise density (m/s^2/sqrt(Hz)); default 2.0e-3.
    pub noise_density: f64,
    /// Bias random walk (m/s^3/sqrt(Hz)); default 3.0e-3.
    pub bias_random_walk: f64,
}

impl Default for Accelerometer {
    /// The ADIS16448's: 2.0e-3 m/s^2/sqrt(Hz) and 3.0e-3 m/s^3/sqrt(Hz).
    fn default() -> Self {
        Accelerometer { noise_density: 2.0e-3, bias_random_walk: 3.0e-3 }
    }
}

/// The gyroscope's noise, in continuous time (Kalibr's IMU noise model); default the
/// ADIS16448's, as the EuRoC MAV dataset's `sensor.yaml` gives it.
///
/// Per sample at the IMU's rate `f`: white noise of standard deviation
/// `noise_density * sqrt(f)`, and a bias that takes a random-walk step of standard deviation
/// `bias_random_walk / sqrt(f)`. Zero is perfect.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Gyroscope {
    /// White noise density (rad/s/sqrt(Hz)); default 1.6968e-4.
    pub noise_density: f64,
    /// Bias random walk (rad/s^2/sqrt(Hz)); default 1.9393e-5.
    pub bias_random_walk: f64,
}

impl Default for Gyroscope {
    /// The ADIS16448's: 1.6968e-4 rad/s/sqrt(Hz) and 1.9393e-5 rad/s^2/sqrt(Hz).
    fn default() -> Self {
        Gyroscope { noise_density: 1.6968e-4, bias_random_walk: 1.9393e-5 }
    }
}

/// An inertial measurement unit rigidly attached to the base body (the torso). It is always
/// simulated; zero noise densities make it perfect. Both biases start at zero.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Imu {
    /// The IMU's frame: a frame of the model (a URDF link or joint name, e.g. Go1's
    /// `imu_link`) on the base body; absent: the base body's origin and axes. With a fixed
    /// base, a frame of the root link, which is welded to the world.
    pub frame: Option<String>,
    /// Sampling rate (Hz), default 1000. The IMU samples at a control tick when at least
    /// `1 / rate_hz` has passed since its last sample (the first at t = 0); between samples
    /// the observation keeps the last one.
    pub rate_hz: f64,
    /// The accelerometer's noise.
    pub accelerometer: Accelerometer,
    /// The gyroscope's noise.
    pub gyroscope: Gyroscope,
}

impl Default for Imu {
    /// At the base origin, 1 kHz, the ADIS16448's noise.
    fn default() -> Self {
        Imu {
            frame: None,
            rate_hz: 1000.0,
            accelerometer: Accelerometer::default(),
            gyroscope: Gyroscope::default(),
        }
    }
}

/// Joint encoders: one per joint degree of freedom (revolute, continuous or prismatic), read
/// at every control tick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Encoders {
    /// Quantum of the position reading (rad, or m for a prismatic joint): readings are
    /// rounded to the nearest multiple; 0 is exact. Default `2 pi / 2^16` (a 16-bit encoder).
    pub resolution: f64,
    /// Standard deviation of the position noise, added after quantization (rad or m);
    /// default 0.
    pub noise: f64,
    /// Standard deviation of the velocity noise (rad/s or m/s); default 0.
    pub velocity_noise: f64,
}

impl Default for Encoders {
    /// 16 bits a turn, no noise.
    fn default() -> Self {
        Encoders { resolution: std::f64::consts::TAU / 65536.0, noise: 0.0, velocity_noise: 0.0 }
    }
}

/// The sensor model of a scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorModel {
    /// Measurement noise of the estimated state (`q`, `v`).
    pub noise: Noise,
    /// The controller sees the measurement of this many control ticks ago (the first one
    /// until that many ticks have passed): the whole observation, IMU and encoders included.
    pub delay_ticks: usize,
    /// Seed of the noise generators (state, IMU, encoders): the same seed gives the same
    /// noise.
    pub seed: u64,
    /// Whether observations carry foot contact flags.
    pub contact_flags: bool,
    /// The IMU on the torso.
    pub imu: Imu,
    /// The joint encoders.
    pub encoders: Encoders,
}

impl Default for SensorModel {
    fn default() -> Self {
        SensorModel {
            noise: Noise::default(),
            delay_ticks: 0,
            seed: 0,
            contact_flags: true,
            imu: Imu::default(),
            encoders: Encoders::default(),
        }
    }
}

impl SensorModel {
    /// Checks the noise levels, rates and resolutions, naming the field under `field`.
    pub(crate) fn validate(&self, field: &str) -> Result<()> {
        let (n, imu, e) = (&self.noise, &self.imu, &self.encoders);
        let levels = [
            ("noise.base_position", n.base_position),
            ("noise.base_orientation", n.base_orientation),
            ("noise.base_linear_velocity", n.base_linear_velocity),
            ("noise.base_angular_velocity", n.base_angular_velocity),
            ("noise.joint_position", n.joint_position),
            ("noise.joint_velocity", n.joint_velocity),
            ("imu.accelerometer.noise_density", imu.accelerometer.noise_density),
            ("imu.accelerometer.bias_random_walk", imu.accelerometer.bias_random_walk),
            ("imu.gyroscope.noise_density", imu.gyroscope.noise_density),
            ("imu.gyroscope.bias_random_walk", imu.gyroscope.bias_random_walk),
            ("encoders.resolution", e.resolution),
            ("encoders.noise", e.noise),
            ("encoders.velocity_noise", e.velocity_noise),
        ];
        if let Some((name, s)) = levels.iter().find(|(_, s)| !(s.is_finite() && *s >= 0.0)) {
            return Err(invalid(
                format!("{field}.{name}"),
                format!("{s} must be finite and non-negative"),
            ));
        }
        if !(imu.rate_hz.is_finite() && imu.rate_hz > 0.0) {
            return Err(invalid(
                format!("{field}.imu.rate_hz"),
                format!("{} Hz must be positive and finite", imu.rate_hz),
            ));
        }
        Ok(())
    }
}

/// One IMU sample, in the IMU frame's axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImuReading {
    /// When it was sampled (s): the last control tick at which the IMU sampled.
    pub time: f64,
    /// Specific force (m/s^2): the IMU point's acceleration minus gravity, so that an IMU at
    /// rest reads +9.81 along its up axis, plus bias and noise. It is the mean over the time
    /// since the previous sample (the previous control tick at the default rate), rotated
    /// into the IMU frame at the sampling time: a real IMU's sampling filter averages, and
    /// the mean is what the velocity change over the period is, exactly. The sample at t = 0
    /// has no previous one and takes the acceleration as zero.
    pub accelerometer: Vector3,
    /// Angular velocity of the IMU frame at the sampling time (rad/s), plus bias and noise.
    pub gyroscope: Vector3,
}

/// One measurement, in Pinocchio's layout.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation {
    /// When it was measured (s).
    pub time: f64,
    /// Configuration as a state estimator would give it (the truth plus the model's
    /// [`Noise`]): base position and quaternion (x, y, z, w) for a floating base, then the
    /// joints.
    pub q: Vec<f64>,
    /// Velocity as a state estimator would give it (the truth plus the model's [`Noise`]):
    /// base twist in the base frame (linear first) for a floating base, then the joint rates.
    pub v: Vec<f64>,
    /// Whether each foot touches the ground: a described robot's legs in the order FL, FR,
    /// RL, RR, a bare URDF's collision spheres in model order (`Plant::foot_points`); empty
    /// when the sensor model has no contact flags.
    pub foot_contacts: Vec<bool>,
    /// The IMU's last sample.
    pub imu: ImuReading,
    /// The joint encoders' positions, one per joint degree of freedom in model order (the
    /// joints of `q[7..]` for a floating base, a continuous joint's angle in (-pi, pi] in place
    /// of its cosine and sine), quantized to [`Encoders::resolution`], plus noise (rad or m).
    pub joint_positions: Vec<f64>,
    /// The joint rates, in the order of `v[6..]` for a floating base (all of `v` for a fixed
    /// one), plus noise (rad/s or m/s).
    pub joint_velocities: Vec<f64>,
}

/// Seeds of the IMU's and the encoders' generators, derived from the model's `seed`.
const IMU_STREAM: u64 = 0x9E37_79B9_7F4A_7C15;
const ENCODER_STREAM: u64 = 0xD1B5_4A32_D192_ED03;

/// The sensor: noise generators, the IMU's state and a ring of past observations (all
/// allocated once).
#[derive(Clone, Debug)]
pub(crate) struct Sensor {
    model: SensorModel,
    floating: bool,
    rng: SmallRng,
    imu: ImuSampler,
    encoders: EncoderReader,
    ring: Vec<Observation>,
    written: usize,
}

impl Sensor {
    /// The sensor of `model` on `robot` (whose gravity the accelerometer feels) with `feet`
    /// contact switches; an IMU frame that is not on the base body is an error naming
    /// `{field}.imu.frame`.
    pub fn new(model: &SensorModel, robot: &Model, feet: usize, field: &str) -> Result<Self> {
        let floating = robot.has_floating_base();
        let feet = if model.contact_flags { feet } else { 0 };
        let imu = ImuSampler::new(&model.imu, robot, model.seed, &format!("{field}.imu.frame"))?;
        let encoders = EncoderReader::new(model.encoders, robot, model.seed);
        let joints = encoders.coordinates.len();
        let blank = Observation {
            time: 0.0,
            q: vec![0.0; robot.nq()],
            v: vec![0.0; robot.nv()],
            foot_contacts: vec![false; feet],
            imu: ImuReading::default(),
            joint_positions: vec![0.0; joints],
            joint_velocities: vec![0.0; joints],
        };
        Ok(Sensor {
            rng: SmallRng::seed_from_u64(model.seed),
            ring: vec![blank; model.delay_ticks + 1],
            written: 0,
            floating,
            imu,
            encoders,
            model: model.clone(),
        })
    }

    /// Records a measurement of the true state at a control tick.
    pub fn measure(
        &mut self,
        time: f64,
        q: &[f64],
        v: &[f64],
        contacts: impl Iterator<Item = bool>,
    ) {
        let slot = self.written % self.ring.len();
        let obs = &mut self.ring[slot];
        obs.time = time;
        obs.q.copy_from_slice(q);
        obs.v.copy_from_slice(v);
        for (flag, contact) in obs.foot_contacts.iter_mut().zip(contacts) {
            *flag = contact;
        }
        add_noise(&mut self.rng, &self.model.noise, self.floating, obs);
        obs.imu = self.imu.sample(time, q, v);
        self.encoders.read(q, v, &mut obs.joint_positions, &mut obs.joint_velocities);
        self.written += 1;
    }

    /// The observation the controller sees now: the one `delay_ticks` measurements old.
    pub fn latest(&self) -> &Observation {
        let age = self.model.delay_ticks.min(self.written - 1);
        &self.ring[(self.written - 1 - age) % self.ring.len()]
    }

    /// The IMU frame's placement in the base body's frame (in the world for a fixed base).
    pub fn imu_placement(&self) -> &SE3 {
        &self.imu.mount
    }
}

/// Per-sample standard deviations of one triad: white noise and bias random-walk step.
#[derive(Clone, Copy, Debug)]
struct Sigmas {
    white: f64,
    walk: f64,
}

impl Sigmas {
    /// The discrete-time sigmas at `rate` (Hz) of the continuous-time densities.
    fn at(rate: f64, noise_density: f64, bias_random_walk: f64) -> Self {
        Sigmas { white: noise_density * rate.sqrt(), walk: bias_random_walk / rate.sqrt() }
    }
}

/// The IMU: where it is on the base, its biases and its last sample.
#[derive(Clone, Debug)]
struct ImuSampler {
    /// The IMU frame in the base body's frame (in the world for a fixed base).
    mount: SE3,
    floating: bool,
    gravity: Vector3,
    /// The sampling period (s).
    period: f64,
    accelerometer: Sigmas,
    gyroscope: Sigmas,
    accelerometer_bias: Vector3,
    gyroscope_bias: Vector3,
    /// Time and world velocity of the IMU point at the last sample; `None` before the first.
    last: Option<(f64, Vector3)>,
    reading: ImuReading,
    rng: SmallRng,
}

impl ImuSampler {
    fn new(imu: &Imu, robot: &Model, seed: u64, field: &str) -> Result<Self> {
        let rate = imu.rate_hz;
        let (a, g) = (&imu.accelerometer, &imu.gyroscope);
        Ok(ImuSampler {
            mount: imu_mount(robot, imu.frame.as_deref(), field)?,
            floating: robot.has_floating_base(),
            gravity: robot.gravity(),
            period: 1.0 / rate,
            accelerometer: Sigmas::at(rate, a.noise_density, a.bias_random_walk),
            gyroscope: Sigmas::at(rate, g.noise_density, g.bias_random_walk),
            accelerometer_bias: Vector3::zeros(),
            gyroscope_bias: Vector3::zeros(),
            last: None,
            reading: ImuReading::default(),
            rng: SmallRng::seed_from_u64(seed ^ IMU_STREAM),
        })
    }

    /// The reading at the control tick `time` with the true state `(q, v)`: a new sample
    /// when one is due, else the last one.
    fn sample(&mut self, time: f64, q: &[f64], v: &[f64]) -> ImuReading {
        // A tolerance of a millionth of the period absorbs the rounding of tick times.
        if let Some((last, _)) = self.last
            && time - last < self.period * (1.0 - 1e-6)
        {
            return self.reading;
        }
        // World orientation of the IMU frame, world velocity of its point, its angular
        // velocity in its own axes.
        let (rotation, velocity, rate) = if self.floating {
            let base = SE3::unit_quaternion_xyzw(&q[3..7]);
            let linear = Vector3::new(v[0], v[1], v[2]);
            let omega = Vector3::new(v[3], v[4], v[5]);
            let (at, base) = (&self.mount, base.to_rotation_matrix().into_inner());
            (
                base * at.rotation,
                base * (linear + omega.cross(&at.translation)),
                at.rotation.transpose() * omega,
            )
        } else {
            (self.mount.rotation, Vector3::zeros(), Vector3::zeros())
        };
        let acceleration = match self.last {
            Some((last, before)) => (velocity - before) / (time - last),
            None => Vector3::zeros(),
        };
        if self.last.is_some() {
            self.accelerometer_bias += self.accelerometer.walk * gaussian3(&mut self.rng);
            self.gyroscope_bias += self.gyroscope.walk * gaussian3(&mut self.rng);
        }
        let specific_force = rotation.transpose() * (acceleration - self.gravity);
        self.reading = ImuReading {
            time,
            accelerometer: specific_force
                + self.accelerometer_bias
                + self.accelerometer.white * gaussian3(&mut self.rng),
            gyroscope: rate + self.gyroscope_bias + self.gyroscope.white * gaussian3(&mut self.rng),
        };
        self.last = Some((time, velocity));
        self.reading
    }
}

/// The IMU frame's placement in the base body's frame: `frame`'s (identity when absent), which
/// must be a frame of the base body (of the root link, fixed to the world, for a fixed base).
fn imu_mount(robot: &Model, frame: Option<&str>, field: &str) -> Result<SE3> {
    let Some(name) = frame else { return Ok(SE3::identity()) };
    let index = robot
        .frame_index(name)
        .map_err(|_| invalid(field, format!("the model has no frame named '{name}'")))?;
    let f = &robot.frames()[index];
    let base = if robot.has_floating_base() { Some(0) } else { None };
    if f.parent_joint == base {
        return Ok(f.placement);
    }
    let base_body = match base {
        Some(_) => "the base body (the free-flyer's)",
        None => "the root link (welded to the world)",
    };
    let on = match f.parent_joint {
        Some(j) => format!("moves with joint '{}'", robot.joints()[j].name),
        None => "is fixed to the world".to_string(),
    };
    Err(invalid(field, format!("'{name}' {on}, but the IMU must be on {base_body}")))
}

/// Where a joint's encoder reads its position in `q`.
#[derive(Clone, Copy, Debug)]
enum Coordinate {
    /// A revolute or prismatic joint's `q[k]`.
    Plain(usize),
    /// A continuous joint's angle from its `(cos, sin)` at `q[k], q[k + 1]`.
    Unbounded(usize),
}

/// The joint encoders.
#[derive(Clone, Debug)]
struct EncoderReader {
    model: Encoders,
    coordinates: Vec<Coordinate>,
    /// Index in `v` of the first joint rate.
    first_rate: usize,
    rng: SmallRng,
}

impl EncoderReader {
    fn new(model: Encoders, robot: &Model, seed: u64) -> Self {
        let coordinates = robot
            .joints()
            .iter()
            .filter_map(|j| match j.kind {
                JointKind::FreeFlyer => None,
                JointKind::RevoluteUnbounded { .. } => Some(Coordinate::Unbounded(j.idx_q)),
                JointKind::Revolute { .. } | JointKind::Prismatic { .. } => {
                    Some(Coordinate::Plain(j.idx_q))
                }
            })
            .collect();
        EncoderReader {
            model,
            coordinates,
            first_rate: if robot.has_floating_base() { 6 } else { 0 },
            rng: SmallRng::seed_from_u64(seed ^ ENCODER_STREAM),
        }
    }

    /// Reads the true state into `positions` and `rates`.
    fn read(&mut self, q: &[f64], v: &[f64], positions: &mut [f64], rates: &mut [f64]) {
        let e = &self.model;
        for (reading, coordinate) in positions.iter_mut().zip(&self.coordinates) {
            let x = match *coordinate {
                Coordinate::Plain(k) => q[k],
                Coordinate::Unbounded(k) => q[k + 1].atan2(q[k]),
            };
            *reading = quantize(x, e.resolution) + e.noise * gaussian(&mut self.rng);
        }
        for (reading, rate) in rates.iter_mut().zip(&v[self.first_rate..]) {
            *reading = rate + e.velocity_noise * gaussian(&mut self.rng);
        }
    }
}

/// `x` rounded to the nearest multiple of `resolution` (unchanged for 0).
fn quantize(x: f64, resolution: f64) -> f64 {
    if resolution > 0.0 { (x / resolution).round() * resolution } else { x }
}

/// Adds the noise of the model to a measurement: base first (floating base), then joints.
fn add_noise(rng: &mut SmallRng, n: &Noise, floating: bool, obs: &mut Observation) {
    let (joints_q, joints_v) = if floating {
        perturb(rng, &mut obs.q[..3], n.base_position);
        perturb_orientation(rng, &mut obs.q[3..7], n.base_orientation);
        perturb(rng, &mut obs.v[..3], n.base_linear_velocity);
        perturb(rng, &mut obs.v[3..6], n.base_angular_velocity);
        (7, 6)
    } else {
        (0, 0)
    };
    perturb(rng, &mut obs.q[joints_q..], n.joint_position);
    perturb(rng, &mut obs.v[joints_v..], n.joint_velocity);
}

/// Adds Gaussian noise of standard deviation `std` to each entry.
fn perturb(rng: &mut SmallRng, x: &mut [f64], std: f64) {
    if std > 0.0 {
        for xi in x {
            *xi += std * gaussian(rng);
        }
    }
}

/// Turns the quaternion `[x, y, z, w]` by a small random rotation in the base frame.
fn perturb_orientation(rng: &mut SmallRng, xyzw: &mut [f64], std: f64) {
    if std > 0.0 {
        let turn = gaussian3(rng) * std;
        let q = SE3::unit_quaternion_xyzw(xyzw);
        let r = q * UnitQuaternion::from_scaled_axis(turn);
        xyzw.copy_from_slice(&[r.i, r.j, r.k, r.w]);
    }
}

/// Three independent standard normal samples.
fn gaussian3(rng: &mut SmallRng) -> Vector3 {
    let x = gaussian(rng);
    let y = gaussian(rng);
    Vector3::new(x, y, gaussian(rng))
}

/// A standard normal sample (Box-Muller; `1 - u` keeps the logarithm finite).
fn gaussian(rng: &mut SmallRng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random(), rng.random());
    (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 1 kg body on a slider (a fixed base with one prismatic joint), or the same link
    /// alone on a free-flyer.
    const URDF: &str = r#"<robot name="probe">
        <link name="rail"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        <link name="cart"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        <joint name="slide" type="prismatic"><parent link="rail"/><child link="cart"/><axis xyz="1 0 0"/>
            <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
    </robot>"#;

    fn model(root: spatial::urdf::Root) -> Model {
        spatial::urdf::from_str(URDF, root).unwrap()
    }

    fn fixed() -> Model {
        model(spatial::urdf::Root::Fixed)
    }

    /// A perfect sensor model with these IMU noise levels at `rate_hz`.
    fn imu_only(rate_hz: f64, accelerometer: Accelerometer, gyroscope: Gyroscope) -> SensorModel {
        SensorModel {
            imu: Imu { frame: None, rate_hz, accelerometer, gyroscope },
            ..SensorModel::default()
        }
    }

    #[test]
    fn a_delayed_sensor_shows_the_first_measurement_then_the_one_n_ticks_old() {
        let model = SensorModel {
            delay_ticks: 2,
            encoders: Encoders { resolution: 0.0, ..Encoders::default() },
            ..SensorModel::default()
        };
        let mut s = Sensor::new(&model, &fixed(), 0, "sensor").unwrap();
        for k in 0..5 {
            s.measure(k as f64 * 1e-3, &[k as f64], &[0.0], std::iter::empty());
            let seen = s.latest();
            let expected = (k as f64 - 2.0).max(0.0);
            assert_eq!(seen.time, expected * 1e-3);
            assert_eq!(seen.imu.time, seen.time, "the IMU sample is delayed with the rest");
            assert_eq!(seen.joint_positions[0], expected, "and so are the encoders");
        }
    }

    #[test]
    fn noise_has_the_standard_deviation_asked_for() {
        let model = SensorModel {
            noise: Noise { joint_position: 0.1, ..Noise::default() },
            ..SensorModel::default()
        };
        let mut s = Sensor::new(&model, &fixed(), 0, "sensor").unwrap();
        let n = 20000;
        let (mut sum, mut sq) = (0.0, 0.0);
        for _ in 0..n {
            s.measure(0.0, &[0.0], &[0.0], std::iter::empty());
            let x = s.latest().q[0];
            sum += x;
            sq += x * x;
        }
        let (mean, std) = (sum / n as f64, (sq / n as f64).sqrt());
        println!("mean {mean:.5}, std {std:.5} (asked 0.1)");
        assert!(mean.abs() < 0.005 && (std - 0.1).abs() < 0.003);
    }

    /// Without bias walk, the readings of an IMU at rest scatter about the truth with
    /// `noise_density * sqrt(rate_hz)`, each axis and each sensor.
    #[test]
    fn white_noise_has_the_density_times_the_root_of_the_rate() {
        let (rate, accel_density, gyro_density) = (400.0, 2.0e-3, 1.6968e-4);
        let model = imu_only(
            rate,
            Accelerometer { noise_density: accel_density, bias_random_walk: 0.0 },
            Gyroscope { noise_density: gyro_density, bias_random_walk: 0.0 },
        );
        let body = model_free();
        let mut s = Sensor::new(&model, &body, 0, "sensor").unwrap();
        let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let up = Vector3::new(0.0, 0.0, 9.81);
        let n = 20000;
        let (mut accel_sq, mut gyro_sq, mut accel_sum) = (0.0, 0.0, Vector3::zeros());
        for k in 0..n {
            s.measure(k as f64 / rate, &q, &[0.0; 7], std::iter::empty());
            let r = s.latest().imu;
            assert_eq!(r.time, k as f64 / rate);
            accel_sum += r.accelerometer - up;
            accel_sq += (r.accelerometer - up).norm_squared();
            gyro_sq += r.gyroscope.norm_squared();
        }
        let count = 3.0 * n as f64;
        let accel_std = (accel_sq / count).sqrt();
        let gyro_std = (gyro_sq / count).sqrt();
        let (accel_sigma, gyro_sigma) = (accel_density * rate.sqrt(), gyro_density * rate.sqrt());
        println!(
            "accelerometer std {accel_std:.5} m/s^2 (asked {accel_sigma:.5}), gyroscope {gyro_std:.6} rad/s (asked {gyro_sigma:.6}); mean accelerometer error {:.5}",
            accel_sum.norm() / n as f64
        );
        assert!((accel_std / accel_sigma - 1.0).abs() < 0.02);
        assert!((gyro_std / gyro_sigma - 1.0).abs() < 0.02);
        assert!(accel_sum.norm() / (n as f64) < 4.0 * accel_sigma / (n as f64).sqrt());
    }

    /// Without white noise, the reading of an IMU at rest is its bias: across runs of
    /// different seeds, its variance after `k` samples past the first is
    /// `k bias_random_walk^2 / rate_hz`, growing linearly with time.
    #[test]
    fn the_bias_random_walk_variance_grows_linearly() {
        let (rate, accel_walk, gyro_walk) = (200.0, 3.0e-3, 1.9393e-5);
        let body = model_free();
        let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let up = Vector3::new(0.0, 0.0, 9.81);
        let checkpoints = [50, 100, 200, 400];
        let (runs, mut accel_var, mut gyro_var) = (1000, [0.0; 4], [0.0; 4]);
        for seed in 0..runs {
            let model = SensorModel {
                seed,
                ..imu_only(
                    rate,
                    Accelerometer { noise_density: 0.0, bias_random_walk: accel_walk },
                    Gyroscope { noise_density: 0.0, bias_random_walk: gyro_walk },
                )
            };
            let mut s = Sensor::new(&model, &body, 0, "sensor").unwrap();
            for k in 0..=400 {
                s.measure(k as f64 / rate, &q, &[0.0; 7], std::iter::empty());
                if let Some(c) = checkpoints.iter().position(|&c| c == k) {
                    let r = s.latest().imu;
                    accel_var[c] += (r.accelerometer - up).norm_squared() / (3 * runs) as f64;
                    gyro_var[c] += r.gyroscope.norm_squared() / (3 * runs) as f64;
                }
            }
        }
        for (c, &k) in checkpoints.iter().enumerate() {
            let elapsed = k as f64 / rate;
            let (accel_expected, gyro_expected) =
                (accel_walk.powi(2) * elapsed, gyro_walk.powi(2) * elapsed);
            println!(
                "after {elapsed:.2} s: accelerometer bias variance {:.4e} (expected {accel_expected:.4e}), gyroscope {:.4e} ({gyro_expected:.4e})",
                accel_var[c], gyro_var[c]
            );
            // 3000 values per estimate: its relative standard deviation is sqrt(2 / 3000).
            assert!((accel_var[c] / accel_expected - 1.0).abs() < 0.12);
            assert!((gyro_var[c] / gyro_expected - 1.0).abs() < 0.12);
        }
    }

    #[test]
    fn the_imu_samples_at_its_rate_and_holds_between_samples() {
        let model = imu_only(250.0, Accelerometer::default(), Gyroscope::default());
        let mut s = Sensor::new(&model, &model_free(), 0, "sensor").unwrap();
        let q = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let mut times = Vec::new();
        for k in 0..13 {
            s.measure(k as f64 * 1e-3, &q, &[0.0; 7], std::iter::empty());
            let r = s.latest().imu;
            if times.last() != Some(&r.time) {
                times.push(r.time);
            }
        }
        assert_eq!(times, [0.0, 0.004, 0.008, 0.012]);
    }

    #[test]
    fn encoders_read_each_joint_and_quantize_to_the_resolution() {
        let resolution = 1e-3;
        let model = SensorModel {
            encoders: Encoders { resolution, noise: 0.0, velocity_noise: 0.0 },
            ..SensorModel::default()
        };
        let mut s = Sensor::new(&model, &fixed(), 0, "sensor").unwrap();
        for x in [0.0, 0.0004, 0.0006, -0.0123456, 0.98765] {
            s.measure(0.0, &[x], &[2.5 * x], std::iter::empty());
            let (p, w) = (s.latest().joint_positions[0], s.latest().joint_velocities[0]);
            let steps = p / resolution;
            assert!((steps - steps.round()).abs() < 1e-9, "{p} is not a multiple of {resolution}");
            assert!((p - x).abs() <= 0.5 * resolution + 1e-12, "{p} vs {x}");
            assert_eq!(w, 2.5 * x);
        }
    }

    /// The same link on a free-flyer: nq = 8, nv = 7 (the slider's cart a joint).
    fn model_free() -> Model {
        model(spatial::urdf::Root::FreeFlyer)
    }
}
