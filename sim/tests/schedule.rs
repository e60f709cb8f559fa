//! Events added while the plant runs (`Plant::schedule`, the browser demo's drop and remove
//! buttons) act as the same events listed in the scenario.

mod common;

use sim::{Event, LoadDrop, LoadRemoval, Plant, Push, Scenario};

const DROP: LoadDrop = LoadDrop {
    time: 0.3,
    mass: 60.0,
    size: [0.6, 0.3, 0.2],
    drop_height: 0.15,
    offset: [0.0; 2],
    yaw: 0.0,
    velocity: None,
};
const REMOVAL: LoadRemoval = LoadRemoval { time: 0.7, lift_speed: 1.0, lift_duration: 0.2 };
const PUSH: Push = Push { time: 0.5, duration: 0.2, force: [100.0, 0.0, 0.0], point: [0.0; 3] };

/// States and load states of a 1 s PD-held run, as bits; `add` schedules events at their
/// time minus `lead` seconds.
fn run(scenario: &Scenario, add: &[Event], lead: f64) -> Vec<u64> {
    let mut plant = Plant::new(scenario).unwrap();
    let standing = common::standing(&plant);
    let mut pending: Vec<Event> = add.to_vec();
    let mut bits = Vec::new();
    for _ in 0..1000 {
        let now = plant.time();
        while pending.first().is_some_and(|e| e.time() - lead <= now + 1e-9) {
            plant.schedule(pending.remove(0)).unwrap();
        }
        let tau = common::pd(&plant, &standing, common::KP, common::KD);
        plant.step(&tau).unwrap();
        let load = plant.load().map(|l| l.v).unwrap_or_default();
        bits.extend(plant.q().iter().chain(plant.v()).chain(&load).map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn scheduled_events_give_the_trajectory_of_listed_ones() {
    let events = [Event::LoadDrop(DROP), Event::Push(PUSH), Event::LoadRemoval(REMOVAL)];
    let listed = Scenario { events: events.to_vec(), ..Scenario::default() };
    let reference = run(&listed, &[], 0.0);
    for lead in [0.0, 0.2] {
        let scheduled = run(&Scenario::default(), &events, lead);
        assert_eq!(reference.len(), scheduled.len());
        let first = reference.iter().zip(&scheduled).position(|(a, b)| a != b);
        assert_eq!(first, None, "scheduled {lead} s ahead: first difference at value {first:?}");
    }
}

#[test]
fn a_schedule_that_breaks_the_load_s_life_is_refused_with_the_reason() {
    let mut plant = Plant::new(&Scenario::default()).unwrap();
    let err = plant.schedule(Event::LoadRemoval(LoadRemoval { time: 0.0, ..REMOVAL })).unwrap_err();
    assert!(err.to_string().contains("no load"), "{err}");
    plant.schedule(Event::LoadDrop(LoadDrop { time: 0.0, ..DROP })).unwrap();
    let err = plant.schedule(Event::LoadDrop(LoadDrop { time: 0.1, ..DROP })).unwrap_err();
    assert!(err.to_string().contains("already on the robot"), "{err}");
    let err = plant.schedule(Event::LoadDrop(LoadDrop { mass: -1.0, ..DROP })).unwrap_err();
    assert!(err.to_string().contains("event.mass"), "{err}");
    let hold = vec![0.0; 12];
    for _ in 0..10 {
        plant.step(&hold).unwrap();
    }
    let err =
        plant.schedule(Event::LoadRemoval(LoadRemoval { time: 0.001, ..REMOVAL })).unwrap_err();
    assert!(err.to_string().contains("in the past"), "{err}");
    plant.schedule(Event::LoadRemoval(LoadRemoval { time: 0.01, ..REMOVAL })).unwrap();
    let err =
        plant.schedule(Event::LoadRemoval(LoadRemoval { time: 0.02, ..REMOVAL })).unwrap_err();
    assert!(err.to_string().contains("no load"), "{err}");
    // A new drop while the old load is still being lifted off is fine.
    plant.schedule(Event::LoadDrop(LoadDrop { time: 0.02, ..DROP })).unwrap();
}

#[test]
fn a_fixed_base_robot_takes_no_load_and_no_push() {
    let scenario = Scenario::from_json(r#"{"model": {"fixed_base": true}}"#).unwrap();
    let mut plant = Plant::new(&scenario).unwrap();
    assert!(
        plant.schedule(Event::LoadDrop(DROP)).unwrap_err().to_string().contains("floating base")
    );
    assert!(plant.schedule(Event::Push(PUSH)).unwrap_err().to_string().contains("floating base"));
}
