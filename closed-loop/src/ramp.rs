//! Speed commands that follow an operator's target at a bounded rate.

/// A forward and lateral speed command that moves toward its target at most `rate` m/s^2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedRamp {
    /// The largest change of each speed per second (m/s^2).
    pub rate: f64,
    /// The command now (m/s): forward, lateral.
    pub command: (f64, f64),
    /// Where it is headed (m/s).
    pub target: (f64, f64),
}

impl SpeedRamp {
    /// At rest, headed for rest, at `rate` m/s^2.
    pub fn new(rate: f64) -> Self {
        Self { rate, command: (0.0, 0.0), target: (0.0, 0.0) }
    }

    /// The command `dt` seconds on.
    pub fn advance(&mut self, dt: f64) -> (f64, f64) {
        let step = self.rate * dt;
        let toward = |from: f64, to: f64| from + (to - from).clamp(-step, step);
        self.command =
            (toward(self.command.0, self.target.0), toward(self.command.1, self.target.1));
        self.command
    }
}
