//! The gait schedule: which feet are in stance and how far each is through its phase, for
//! each gait ([`Gait`]), with standing, starting, stopping and changing gait.
//!
//! A gait's cycle starts when it is requested, at the request's time, with its legs of offset
//! 0 lifting first. On a stop request, swings in progress end normally but no new swing
//! starts; once every foot is down the robot stands. A change from one gait to another goes
//! the same way: the swings in progress end, and at the tick all four feet are down the new
//! gait's cycle starts, so that no foot is ever lifted early or put down late by the change.

use serde::Serialize;

use crate::LEGS;
use crate::params::GaitParams;

/// A gait the schedule can follow. Each one's duty factor and phase offsets are in the table
/// of [`Gait::pattern`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Gait {
    /// All four feet on the ground; the torso holds still over them.
    Stand,
    /// Diagonal pairs alternate (the paper's gait).
    Trot,
    /// Four beats, one foot at a time in the order RL, FL, RR, FR (a lateral-sequence walk),
    /// the other three on the ground: slow, heavy carrying.
    Walk,
    /// The two legs of one side swing together, left then right.
    Pace,
    /// The front pair and the back pair swing in turn, front first.
    Bound,
}

impl Gait {
    /// Every gait, standing first.
    pub const ALL: [Gait; 5] = [Gait::Stand, Gait::Trot, Gait::Walk, Gait::Pace, Gait::Bound];

    /// Its name: `"stand"`, `"trot"`, `"walk"`, `"pace"` or `"bound"`.
    pub fn name(self) -> &'static str {
        match self {
            Gait::Stand => "stand",
            Gait::Trot => "trot",
            Gait::Walk => "walk",
            Gait::Pace => "pace",
            Gait::Bound => "bound",
        }
    }

    /// The gait of a [`name`](Gait::name), if it is one.
    pub fn from_name(name: &str) -> Option<Gait> {
        Gait::ALL.into_iter().find(|g| g.name() == name)
    }

    /// The gait's schedule, from the robot's trot (`Params::gait`); `None` for standing.
    ///
    /// | gait  | duty factor | offsets (FL, FR, RL, RR) | swing time        | period (pure trot T) |
    /// |-------|-------------|--------------------------|-------------------|----------------------|
    /// | trot  | the trot's  | the trot's               | the trot's        | T                    |
    /// | walk  | 0.75        | 0.75, 0.25, 0, 0.5       | the trot's        | 2 T                  |
    /// | pace  | 0.5         | 0, 0.5, 0, 0.5           | half the trot's   | T / 2                |
    /// | bound | 0.5         | 0, 0, 0.5, 0.5           | half the trot's   | T / 2                |
    ///
    /// The period is the swing time over the gait's swing fraction `1 - duty`. The walk keeps
    /// the trot's swing time, to which the swing legs' gains are sized (`controller::rules`).
    /// Pace and bound stand on a line of two feet that does not pass below the centre of mass
    /// (a side, or the front or back pair): the torso tips about it, and the ground can give no
    /// moment about that line to stop it, until the other pair lands; the tip grows with the
    /// square of the swing's length, so halving the swing quarters it (README gives the
    /// figures). A leg of offset `o` lifts off `1 - o` periods into
    /// the cycle (offset 0 at its start), so the walk lifts RL, FL, RR, FR a quarter period
    /// apart with the other three feet down. The early-touchdown threshold is the trot's.
    pub fn pattern(self, trot: &GaitParams) -> Option<GaitParams> {
        let (duty, offsets, swing_ratio) = match self {
            Gait::Stand => return None,
            Gait::Trot => return Some(trot.clone()),
            Gait::Walk => (0.75, [0.75, 0.25, 0.0, 0.5], 1.0),
            Gait::Pace => (0.5, [0.0, 0.5, 0.0, 0.5], 0.5),
            Gait::Bound => (0.5, [0.0, 0.0, 0.5, 0.5], 0.5),
        };
        let swing_time = swing_ratio * (1.0 - trot.duty) * trot.period;
        Some(GaitParams { period: swing_time / (1.0 - duty), duty, offsets, ..trot.clone() })
    }
}

impl std::fmt::Display for Gait {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What the schedule is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GaitMode {
    /// All feet on the ground.
    Standing,
    /// Following a gait's pattern ([`GaitScheduler::gait`] says which).
    Stepping,
    /// Finishing the swings in progress before standing or changing gait.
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

/// The gait scheduler.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitScheduler {
    /// The trot, from which every gait's pattern derives ([`Gait::pattern`]).
    trot: GaitParams,
    /// The gait followed (or being stopped), [`Gait::Stand`] while standing.
    gait: Gait,
    /// The pattern followed, or the last one (the trot's before any).
    params: GaitParams,
    mode: GaitMode,
    cycle_start: f64,
    phases: [LegPhase; LEGS],
}

impl GaitScheduler {
    /// A standing scheduler whose gaits derive from the trot `trot`.
    pub fn new(trot: GaitParams) -> Self {
        Self {
            params: trot.clone(),
            trot,
            gait: Gait::Stand,
            mode: GaitMode::Standing,
            cycle_start: 0.0,
            phases: [LegPhase::Stance { progress: 0.0 }; LEGS],
        }
    }

    /// Back to standing.
    pub fn reset(&mut self) {
        *self = Self::new(self.trot.clone());
    }

    /// The current mode.
    pub fn mode(&self) -> GaitMode {
        self.mode
    }

    /// The gait followed, or being stopped; [`Gait::Stand`] while standing.
    pub fn gait(&self) -> Gait {
        self.gait
    }

    /// The phases of the last update.
    pub fn phases(&self) -> &[LegPhase; LEGS] {
        &self.phases
    }

    /// Time a foot spends in stance in the gait followed, or the last one (s).
    pub fn stance_duration(&self) -> f64 {
        self.params.duty * self.params.period
    }

    /// Time a foot spends in the air in the gait followed, or the last one (s).
    pub fn swing_duration(&self) -> f64 {
        (1.0 - self.params.duty) * self.params.period
    }

    /// Advances the schedule to `time` with gait `wanted` requested, and returns the phases.
    /// Another gait than the one followed first stops it (see the module docs).
    pub fn update(&mut self, time: f64, wanted: Gait) -> &[LegPhase; LEGS] {
        match self.mode {
            GaitMode::Stopping if wanted == self.gait => self.mode = GaitMode::Stepping,
            GaitMode::Stepping if wanted != self.gait => self.mode = GaitMode::Stopping,
            _ => {}
        }
        if self.mode == GaitMode::Stopping {
            self.stop(time);
        }
        if self.mode == GaitMode::Standing {
            self.start(time, wanted);
        }
        match self.mode {
            GaitMode::Standing => self.phases = [LegPhase::Stance { progress: 0.0 }; LEGS],
            GaitMode::Stepping => {
                self.phases = std::array::from_fn(|leg| self.scheduled(time, leg))
            }
            GaitMode::Stopping => {}
        }
        &self.phases
    }

    /// Starts `gait`'s cycle at `time` (nothing for standing).
    fn start(&mut self, time: f64, gait: Gait) {
        if let Some(params) = gait.pattern(&self.trot) {
            (self.gait, self.params, self.mode) = (gait, params, GaitMode::Stepping);
            self.cycle_start = time;
        }
    }

    /// The pattern's phase of `leg` at `time`.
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
            (self.mode, self.gait) = (GaitMode::Standing, Gait::Stand);
            self.phases = [LegPhase::Stance { progress: 0.0 }; LEGS];
        }
    }
}
