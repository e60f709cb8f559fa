//! The adaptive sliding-mode height controller and the online mass identification of
//! section 5 (eqs. 21-39).
//!
//! The height obeys eq. 35, `F_z = m z'' + m g cos(beta) + d_z` with `|d_z| <= D`. With the
//! error `z~ = z - z_d` (eq. 37) and the sliding variable `s = z~' + lambda z~` (eq. 36):
//! - control force (eq. 38): `F_z = -(lambda z~' - z_d'' - g cos beta) m_e - eta s`;
//! - adaptation (eq. 39): `m_e' = gamma (lambda z~' - z_d'' - g cos beta) s_delta`, with
//!   `s_delta = s - phi sat(s / phi)` (eq. 26) the distance to the boundary layer
//!   `|s| <= phi = D / eta`, and `sat(y) = y` for `|y| < 1`, `sign(y)` otherwise (eq. 27).
//!
//! The signs check out against the paper's Lyapunov argument: with `Y = lambda z~' - z_d'' -
//! g cos beta` and `m~ = m_e - m`, eqs. 35 and 38 give `m s' = -Y m~ - eta s - d_z`, so
//! `V = m s_delta^2 / 2 + m~^2 / (2 gamma)` has `V' = -Y m~ s_delta - eta s s_delta - d_z
//! s_delta + m~ m_e' / gamma`, and eq. 39 cancels the first and last terms, leaving
//! `V' <= -eta s_delta^2` when `eta phi = D` (eq. 34). Outside the layer a sinking vehicle has
//! `s < 0` and `Y ~ -g < 0`, so `m_e' > 0`: the estimate rises, as it must. Inside the layer
//! `s_delta = 0` and the estimate is frozen, which is what stops it drifting.
//!
//! The estimate is integrated by explicit Euler at each tick and clamped to a positive range.
//!
//! The argument assumes the plant gets eq. 38's force up to `d_z`. When the actuators' limits
//! take more than `D` from it (a load's impact asks more than the force QP can distribute
//! within the torque limits, or than the clamp lets through), the torso sinks for want of
//! torque rather than for a wrong mass, and eq. 39 would wind the estimate up to its ceiling;
//! the estimate then rises no higher than the weight the feet carry (conditional integration,
//! the usual anti-windup) and adapts freely again once the force is delivered.

use crate::params::SmcParams;
use crate::{Error, Result};

/// Eq. 27: `y` inside `[-1, 1]`, its sign outside.
pub fn sat(y: f64) -> f64 {
    y.clamp(-1.0, 1.0)
}

/// Eq. 26: `s_delta = s - phi sat(s / phi)`, how far `s` is outside the boundary layer
/// `|s| <= phi` (0 inside it).
pub fn boundary_distance(s: f64, phi: f64) -> f64 {
    s - phi * sat(s / phi)
}

/// The height error and the desired trajectory.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeightTracking {
    /// Height z (m).
    pub height: f64,
    /// Height rate z' (m/s).
    pub rate: f64,
    /// Desired height z_d (m).
    pub desired: f64,
    /// Desired rate z_d' (m/s).
    pub desired_rate: f64,
    /// Desired acceleration z_d'' (m/s^2).
    pub desired_acceleration: f64,
}

/// One step of the controller.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeightControl {
    /// Eq. 38's force along the terrain normal (N).
    pub force: f64,
    /// The sliding variable s (eq. 36).
    pub surface: f64,
    /// Its distance to the boundary layer, s_delta (eq. 26).
    pub distance: f64,
    /// The mass estimate after this step (kg).
    pub mass: f64,
}

/// The adaptive sliding-mode height controller with its mass estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightSmc {
    params: SmcParams,
    mass: f64,
}

impl HeightSmc {
    /// A controller whose estimate starts at `params.initial_mass`.
    pub fn new(params: SmcParams) -> Result<Self> {
        let [low, high] = params.mass_range;
        if !(low > 0.0 && low <= params.initial_mass && params.initial_mass <= high) {
            return Err(Error::BadParameter {
                what: "smc.initial_mass (inside a positive mass_range)",
                value: params.initial_mass,
            });
        }
        Ok(Self { mass: params.initial_mass, params })
    }

    /// The current mass estimate (kg).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// The boundary layer's thickness, `phi = D / eta`.
    pub fn boundary_layer(&self) -> f64 {
        self.params.disturbance_bound / self.params.eta
    }

    /// Restarts the estimate from the initial mass.
    pub fn reset(&mut self) {
        self.mass = self.params.initial_mass;
    }

    /// Eq. 38's force for the current estimate, then eq. 39 integrated over `dt` seconds on a
    /// slope of `slope` rad with gravity `gravity` (m/s^2, positive). `actuator_deficit` is how
    /// much of the last force did not reach the feet (N, along the normal: what the force QP
    /// or the torque clamp withheld): above `D` the estimate rises no higher than the weight
    /// the feet carry.
    pub fn update(
        &mut self,
        z: &HeightTracking,
        slope: f64,
        gravity: f64,
        dt: f64,
        actuator_deficit: f64,
    ) -> HeightControl {
        let p = &self.params;
        let (error, error_rate) = (z.height - z.desired, z.rate - z.desired_rate);
        let surface = error_rate + p.lambda * error;
        let regressor = p.lambda * error_rate - z.desired_acceleration - gravity * slope.cos();
        let force = -regressor * self.mass - p.eta * surface;
        let distance = boundary_distance(surface, self.boundary_layer());
        let [low, mut high] = p.mass_range;
        if actuator_deficit > p.disturbance_bound {
            // The integrator clamp of anti-windup: no higher than the weight the feet carry.
            let carried = (force - actuator_deficit) / (gravity * slope.cos());
            high = high.min(carried.max(self.mass));
        }
        self.mass = (self.mass + dt * p.gamma * regressor * distance).clamp(low, high.max(low));
        HeightControl { force, surface, distance, mass: self.mass }
    }
}
