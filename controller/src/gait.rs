//! The trot schedule: which feet are in stance and how far each is through its phase, with
//! standing, starting and stopping.
//!
//! A trot cycle starts when trotting is requested, at the request's time, with the legs of
//! offset 0 (FL and RR by default) lifting first. On a stop request, swings in progress end
//! normally but no new swing starts; once every foot is down the robot stands.

use crate::LEGS;
use crate::params::GaitParams;

/// What the schedule is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GaitMode {
    /// All feet on the ground.
    Standing,
    /// Trotting.
    Trotting,
    /// Finishing the swings in progress before standing.
    Stopping,
}

/// One leg's phase, with the fraction of it already done (0 to 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LegPhase {
    /// The foot should be on the ground.
    Stance {
        /// Fraction of the stance done (0 while standing).
        progress: f64,
    },
    /// The foot is in the air.
    Swing {
        /// Fraction of the swing done.
        progress: f64,
    },
}

impl LegPhase {
    /// Whether the foot should be on the ground.
    pub fn is_stance(&self) -> bool {
        matches!(self, LegPhase::Stance { .. })
    }
}

/// The trot scheduler.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitScheduler {
    params: GaitParams,
    mode: GaitMode,
    cycle_start: f64,
    phases: [LegPhase; LEGS],
}

impl GaitScheduler {
    /// A standing scheduler.
    pub fn new(params: GaitParams) -> Self {
        Self {
            params,
            mode: GaitMode::Standing,
            cycle_start: 0.0,
            phases: [LegPhase::Stance { progress: 0.0 }; LEGS],
        }
    }

    /// Back to standing.
    pub fn reset(&mut self) {
        *self = Self::new(self.params.clone());
    }

    /// The current mode.
    pub fn mode(&self) -> GaitMode {
        self.mode
    }

    /// The phases of the last update.
    pub fn phases(&self) -> &[LegPhase; LEGS] {
        &self.phases
    }

    /// Time a foot spends in stance during a trot (s).
    pub fn stance_duration(&self) -> f64 {
        self.params.duty * self.params.period
    }

    /// Time a foot spends in the air (s).
    pub fn swing_duration(&self) -> f64 {
        (1.0 - self.params.duty) * self.params.period
    }

    /// Advances the schedule to `time` with trotting requested or not, and returns the phases.
    pub fn update(&mut self, time: f64, trot: bool) -> &[LegPhase; LEGS] {
        self.mode = match (self.mode, trot) {
            (GaitMode::Standing, true) => {
                self.cycle_start = time;
                GaitMode::Trotting
            }
            (GaitMode::Stopping, true) => GaitMode::Trotting,
            (GaitMode::Trotting, false) => GaitMode::Stopping,
            (mode, _) => mode,
        };
        match self.mode {
            GaitMode::Standing => self.phases = [LegPhase::Stance { progress: 0.0 }; LEGS],
            GaitMode::Trotting => {
                self.phases = std::array::from_fn(|leg| self.scheduled(time, leg))
            }
            GaitMode::Stopping => self.stop(time),
        }
        &self.phases
    }

    /// The trot's phase of `leg` at `time`.
    fn scheduled(&self, time: f64, leg: usize) -> LegPhase {
        let cycle = (time - self.cycle_start) / self.params.period + self.params.offsets[leg];
        let phase = cycle.rem_euclid(1.0);
        let swing = 1.0 - self.params.duty;
        if phase < swing {
            LegPhase::Swing { progress: phase / swing }
        } else {
            LegPhase::Stance { progress: (phase - swing) / self.params.duty }
        }
    }

    /// Lets swings in progress go on, keeps stance feet down, and stands once all are down.
    fn stop(&mut self, time: f64) {
        for leg in 0..LEGS {
            let next = self.scheduled(time, leg);
            // A swing goes on only if it had started and has not wrapped round to a new one.
            self.phases[leg] = match (self.phases[leg], next) {
                (LegPhase::Swing { progress: before }, LegPhase::Swing { progress })
                    if progress >= before =>
                {
                    next
                }
                (LegPhase::Swing { .. }, _) | (LegPhase::Stance { .. }, _) => {
                    LegPhase::Stance { progress: 1.0 }
                }
            };
        }
        if self.phases.iter().all(LegPhase::is_stance) {
            self.mode = GaitMode::Standing;
            self.phases = [LegPhase::Stance { progress: 0.0 }; LEGS];
        }
    }
}
