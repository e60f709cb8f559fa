//! What a controller is given: what a real robot's state estimator would give, perfect by
//! default, or with seeded Gaussian noise and a delay of whole control ticks.

use nalgebra::UnitQuaternion;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use spatial::{SE3, Vector3};

use crate::error::{Result, invalid};

/// Standard deviations of the measurement noise, each per coordinate; zero is perfect.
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

/// The sensor model of a scenario.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorModel {
    /// Measurement noise.
    pub noise: Noise,
    /// The controller sees the measurement of this many control ticks ago (the first one
    /// until that many ticks have passed).
    pub delay_ticks: usize,
    /// Seed of the noise generator: the same seed gives the same noise.
    pub seed: u64,
    /// Whether observations carry foot contact flags.
    pub contact_flags: bool,
}

impl Default for SensorModel {
    fn default() -> Self {
        SensorModel { noise: Noise::default(), delay_ticks: 0, seed: 0, contact_flags: true }
    }
}

impl SensorModel {
    /// Checks the noise levels, naming the field under `field`.
    pub(crate) fn validate(&self, field: &str) -> Result<()> {
        let n = &self.noise;
        let levels = [
            ("base_position", n.base_position),
            ("base_orientation", n.base_orientation),
            ("base_linear_velocity", n.base_linear_velocity),
            ("base_angular_velocity", n.base_angular_velocity),
            ("joint_position", n.joint_position),
            ("joint_velocity", n.joint_velocity),
        ];
        match levels.iter().find(|(_, s)| !(s.is_finite() && *s >= 0.0)) {
            Some((name, s)) => Err(invalid(
                format!("{field}.noise.{name}"),
                format!("{s} is not a standard deviation"),
            )),
            None => Ok(()),
        }
    }
}

/// One measurement, in Pinocchio's layout.
#[derive(Clone, Debug, PartialEq)]
pub struct Observation {
    /// When it was measured (s).
    pub time: f64,
    /// Configuration: base position and quaternion (x, y, z, w) for a floating base, then
    /// the joints.
    pub q: Vec<f64>,
    /// Velocity: base twist in the base frame (linear first) for a floating base, then the
    /// joint rates.
    pub v: Vec<f64>,
    /// Whether each foot touches the ground: a described robot's legs in the order FL, FR,
    /// RL, RR, a bare URDF's collision spheres in model order (`Plant::foot_points`); empty
    /// when the sensor model has no contact flags.
    pub foot_contacts: Vec<bool>,
}

/// The sensor: a noise generator and a ring of past observations (allocated once).
#[derive(Clone, Debug)]
pub(crate) struct Sensor {
    model: SensorModel,
    floating: bool,
    rng: SmallRng,
    ring: Vec<Observation>,
    written: usize,
}

impl Sensor {
    pub fn new(model: SensorModel, floating: bool, nq: usize, nv: usize, feet: usize) -> Self {
        let feet = if model.contact_flags { feet } else { 0 };
        let blank = Observation {
            time: 0.0,
            q: vec![0.0; nq],
            v: vec![0.0; nv],
            foot_contacts: vec![false; feet],
        };
        Sensor {
            rng: SmallRng::seed_from_u64(model.seed),
            ring: vec![blank; model.delay_ticks + 1],
            written: 0,
            floating,
            model,
        }
    }

    /// Records a measurement of the true state.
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
        self.written += 1;
    }

    /// The observation the controller sees now: the one `delay_ticks` measurements old.
    pub fn latest(&self) -> &Observation {
        let age = self.model.delay_ticks.min(self.written - 1);
        &self.ring[(self.written - 1 - age) % self.ring.len()]
    }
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
        let turn = Vector3::new(gaussian(rng), gaussian(rng), gaussian(rng)) * std;
        let q = SE3::unit_quaternion_xyzw(xyzw);
        let r = q * UnitQuaternion::from_scaled_axis(turn);
        xyzw.copy_from_slice(&[r.i, r.j, r.k, r.w]);
    }
}

/// A standard normal sample (Box-Muller; `1 - u` keeps the logarithm finite).
fn gaussian(rng: &mut SmallRng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random(), rng.random());
    (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_delayed_sensor_shows_the_first_measurement_then_the_one_n_ticks_old() {
        let model = SensorModel { delay_ticks: 2, ..SensorModel::default() };
        let mut s = Sensor::new(model, false, 1, 1, 0);
        for k in 0..5 {
            s.measure(k as f64, &[k as f64], &[0.0], std::iter::empty());
            assert_eq!(s.latest().time, (k as f64 - 2.0).max(0.0));
        }
    }

    #[test]
    fn noise_has_the_standard_deviation_asked_for() {
        let model = SensorModel {
            noise: Noise { joint_position: 0.1, ..Noise::default() },
            ..SensorModel::default()
        };
        let mut s = Sensor::new(model, false, 1, 1, 0);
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
}
