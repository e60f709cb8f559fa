//! A timing server for spatial's algorithms (`states::ALGORITHMS`), the twin of
//! bench/pinocchio/harness.cpp: bench/compare.py (run by scripts/bench-compare) drives both,
//! interleaved, so that the machine's drift cancels out of the ratios.
//!
//! ```text
//! cargo bench -p spatial --bench interleaved -- serve
//! ```
//!
//! It loads every robot once (the states in `target/bench/states/<robot>.txt`, written by the
//! `write_states` bench), prints `ready <algorithm> ...`, then answers each line of stdin:
//!
//! ```text
//! time <robot> <algorithm> <calls>  ->  the mean ns per call over <calls> calls, one state per
//!                                       call, cycling through the states from the first, after
//!                                       a warm-up of calls / 10 calls
//! ```
//!
//! and `error <why>` to a bad line, until the end of stdin. The clock is the thread's CPU time,
//! which stops while the scheduler gives our core to other work (Linux only, as the harness).
//! Without `serve` (as in a plain `cargo bench`) it says what it is and exits.

use std::hint::black_box;
use std::io::{BufRead, Write};
use std::time::Duration;

use spatial::{Data, Model};

mod states;
use states::{Algorithm, State};

struct Robot {
    name: &'static str,
    model: Model,
    data: Data,
    states: Vec<State>,
}

/// The calling thread's CPU time: unlike the wall clock, it does not count the time that other
/// processes on this shared machine hold our core.
#[cfg(all(target_os = "linux", target_pointer_width = "64"))]
fn thread_time() -> Duration {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    unsafe extern "C" {
        fn clock_gettime(clock: i32, time: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut time = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime writes one timespec (two longs on 64-bit Linux) into `time`.
    assert_eq!(unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut time) }, 0);
    Duration::new(time.sec as u64, time.nsec as u32)
}

#[cfg(not(all(target_os = "linux", target_pointer_width = "64")))]
fn thread_time() -> Duration {
    unimplemented!("the timing server reads the thread CPU clock of 64-bit Linux")
}

/// Runs `algorithm` `calls` times, one state per call from the first, and returns the CPU
/// seconds.
fn run(algorithm: Algorithm, robot: &mut Robot, calls: u64) -> f64 {
    let start = thread_time();
    let mut k = 0;
    for _ in 0..calls {
        black_box(algorithm(black_box(&robot.model), &mut robot.data, black_box(&robot.states[k])));
        k = if k + 1 == robot.states.len() { 0 } else { k + 1 };
    }
    (thread_time() - start).as_secs_f64()
}

/// The answer to one line of stdin.
fn answer(robots: &mut [Robot], line: &str) -> String {
    let words: Vec<&str> = line.split_whitespace().collect();
    let ["time", robot, algorithm, calls] = words[..] else {
        return format!("error: expected `time <robot> <algorithm> <calls>`, got `{line}`");
    };
    let Some(calls) = calls.parse::<u64>().ok().filter(|&calls| calls > 0) else {
        return format!("error: bad call count {calls}");
    };
    let Some(robot) = robots.iter_mut().find(|r| r.name == robot) else {
        return format!("error: no robot {robot}");
    };
    let Some(&(_, algorithm)) = states::ALGORITHMS.iter().find(|(name, _)| *name == algorithm)
    else {
        return format!("error: no algorithm {algorithm}");
    };
    run(algorithm, robot, (calls / 10).max(1));
    format!("{:.3}", run(algorithm, robot, calls) * 1e9 / calls as f64)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    if !std::env::args().any(|arg| arg == "serve") {
        println!("interleaved: the timing server of scripts/bench-compare; `serve` starts it");
        return Ok(());
    }
    let mut robots = Vec::new();
    for (name, _) in states::ROBOTS {
        let (model, states) = states::read(name)?;
        let data = Data::new(&model);
        robots.push(Robot { name, model, data, states });
    }

    let mut out = std::io::stdout().lock();
    let names: Vec<&str> = states::ALGORITHMS.iter().map(|(name, _)| *name).collect();
    writeln!(out, "ready {}", names.join(" "))?;
    out.flush()?;
    for line in std::io::stdin().lock().lines() {
        writeln!(out, "{}", answer(&mut robots, &line?))?;
        out.flush()?;
    }
    Ok(())
}
