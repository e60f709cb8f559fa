//! Loads that land on the torso and leave it, as the plant's events.

use models::Description;
use serde::Serialize;
use sim::{Event, LoadDrop, LoadRemoval};

/// How far a scripted load falls before it lands (m): it is released this far above the
/// torso's top face, `sqrt(2 h / g)` = 0.20 s before its landing time, on every robot.
pub const DROP_HEIGHT: f64 = 0.2;

/// How fast a load is lifted off (m/s) and for how long it is carried before it is removed
/// (s): clear of the torso in a few milliseconds, half a metre up.
pub const LIFT: (f64, f64) = (1.0, 0.5);

/// A load of `mass` kg that lands on the torso at `t0` and is lifted off at `t1` (a `t1` past
/// the end of the run: it stays).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Load {
    /// Mass (kg).
    pub mass: f64,
    /// Landing time (s).
    pub t0: f64,
    /// Lift-off time (s).
    pub t1: f64,
    /// Where its centre lands from the top face's centre, forward and left along the torso
    /// (m).
    pub offset: [f64; 2],
}

/// A load box of `mass` kg released now (at `time`) `drop_height` above the top face of
/// `robot`, `offset` forward and left of its centre (m), sized to that face
/// ([`models::TopFace::load_size`]).
pub fn drop_now(
    robot: &Description,
    time: f64,
    mass: f64,
    drop_height: f64,
    offset: [f64; 2],
) -> LoadDrop {
    LoadDrop {
        time,
        mass,
        size: robot.top_face.load_size(),
        drop_height,
        offset,
        yaw: 0.0,
        velocity: None,
    }
}

/// A lift-off now (at `time`), at [`LIFT`].
pub fn lift_now(time: f64) -> LoadRemoval {
    LoadRemoval { time, lift_speed: LIFT.0, lift_duration: LIFT.1 }
}

/// The plant's events for `loads` in a run of `duration` s: each released [`DROP_HEIGHT`]
/// above the torso so that it lands at `t0` (or lower when `t0` is too early for that under
/// `gravity`, m/s^2), and lifted off at `t1` if that comes before the end.
pub fn events(robot: &Description, loads: &[Load], duration: f64, gravity: f64) -> Vec<Event> {
    let mut in_order = loads.to_vec();
    in_order.sort_by(|a, b| a.t0.total_cmp(&b.t0));
    let mut events = Vec::new();
    for l in in_order {
        let drop_height = DROP_HEIGHT.min(0.5 * gravity * l.t0 * l.t0);
        let fall = (2.0 * drop_height / gravity).sqrt();
        let time = (l.t0 - fall).max(0.0);
        events.push(Event::LoadDrop(drop_now(robot, time, l.mass, drop_height, l.offset)));
        if l.t1 < duration {
            events.push(Event::LoadRemoval(lift_now(l.t1)));
        }
    }
    events
}
