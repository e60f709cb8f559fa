//! Identifying where the carried load's weight acts: the horizontal offset of the centre of
//! mass of the torso and what rests on it from the torso's own, estimated online beside the
//! mass (an addition to the paper, which puts the load at the torso's centre).
//!
//! A weight `W` whose centre lies `r` from where the torso model puts it tilts the torso until
//! eq. 13's attitude loops hold the moment `r x W`: in steady state the moment they ask of the
//! ground, `M = I a` (torso axes), balances it: `M_x = r_y W` and `M_y = -r_x W`, with `r` the
//! error of the estimate. So the estimate integrates the offset that moment implies,
//!
//! `dr/dt = (-M_y, M_x) / (W T)`,
//!
//! whose error decays over the time constant `T` on a quasi-static torso: the moment is asked
//! about the estimated centre, and it vanishes when the estimate is right. `W` is the weight
//! of the torso and its load, `g (m_hat - m_legs)`: the legs stand under the torso and carry
//! no part of the moment. The torso model, which carries the whole `m_hat`, puts its centre
//! `r (m_hat - m_legs) / m_hat` from the torso's. The estimate is held within the top face (a
//! load's centre cannot lie beyond it) and while no foot stands.

use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::{Error, Result};

/// The identification's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BalanceParams {
    /// Identify the offset (CD+SMC only). On.
    pub enabled: bool,
    /// `T`, the time constant over which the estimate follows the implied offset, in gait
    /// periods. By rule 2: slower than a stride's sway, which averages out.
    pub periods: f64,
    /// The largest offset either way along the torso's x and y (m): half the top face's
    /// sides, by rule.
    pub max_offset: [f64; 2],
}

impl BalanceParams {
    pub(crate) fn validate(&self) -> Result<()> {
        if !(self.periods.is_finite() && self.periods > 0.0) {
            return Err(Error::BadParameter { what: "balance.periods", value: self.periods });
        }
        for limit in self.max_offset {
            if !(limit.is_finite() && limit >= 0.0) {
                return Err(Error::BadParameter { what: "balance.max_offset", value: limit });
            }
        }
        Ok(())
    }
}

/// The offset estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct ComOffset {
    params: BalanceParams,
    /// `T` (s).
    time_constant: f64,
    /// Along the torso's x and y (m).
    offset: Vector2<f64>,
}

impl ComOffset {
    /// An estimate at the torso's own centre, for a gait of `period` s.
    pub fn new(params: BalanceParams, period: f64) -> Self {
        Self { time_constant: params.periods * period, params, offset: Vector2::zeros() }
    }

    /// Back to the torso's own centre.
    pub fn reset(&mut self) {
        self.offset = Vector2::zeros();
    }

    /// The estimate (m, torso x and y).
    pub fn offset(&self) -> Vector2<f64> {
        self.offset
    }

    /// One step of `dt` s: `moment` is the attitude moment asked of the ground (torso axes,
    /// N m), `weight` that of the torso and its load (N); held when `standing` is false.
    pub fn update(
        &mut self,
        moment: &Vector3<f64>,
        weight: f64,
        standing: bool,
        dt: f64,
    ) -> Vector2<f64> {
        if self.params.enabled && standing && weight > 0.0 {
            let implied = Vector2::new(-moment.y, moment.x) / weight;
            self.offset += implied * (dt / self.time_constant);
            let [x, y] = self.params.max_offset;
            self.offset.x = self.offset.x.clamp(-x, x);
            self.offset.y = self.offset.y.clamp(-y, y);
        }
        self.offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> BalanceParams {
        BalanceParams { enabled: true, periods: 2.0, max_offset: [0.5, 0.2] }
    }

    #[test]
    fn a_nose_down_moment_moves_the_estimate_forward_and_a_left_roll_moment_to_the_left() {
        let mut c = ComOffset::new(params(), 0.5);
        // A load forward tilts the nose down; the loop asks for a nose-up moment (-y).
        let r = c.update(&Vector3::new(0.0, -100.0, 0.0), 1000.0, true, 0.1);
        assert!((r.x - 0.01).abs() < 1e-15 && r.y == 0.0, "{r}");
        // A load to the left rolls the torso to the left; the loop asks for a moment about +x.
        let r = c.update(&Vector3::new(100.0, 0.0, 0.0), 1000.0, true, 0.1);
        assert!((r.y - 0.01).abs() < 1e-15, "{r}");
    }

    #[test]
    fn the_estimate_stays_on_the_top_face_and_holds_in_the_air() {
        let mut c = ComOffset::new(params(), 0.5);
        for _ in 0..100 {
            c.update(&Vector3::new(-1e4, -1e4, 0.0), 100.0, true, 0.1);
        }
        assert_eq!(c.offset(), Vector2::new(0.5, -0.2));
        let held = c.update(&Vector3::new(1e4, 1e4, 0.0), 100.0, false, 0.1);
        assert_eq!(held, Vector2::new(0.5, -0.2));
    }
}
