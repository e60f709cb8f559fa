//! The soak: trots the paper's vehicle in the plant for a long simulated time under random
//! loads (0 to 80 kg), pushes and commands from one seed, and reports falls, the largest
//! height error, the largest mass-estimate error once settled, and whether memory stays flat.
//!
//! ```sh
//! cargo run --release -p closed-loop --example soak -- --minutes 10 [--seed 1]
//! ```
//!
//! Exits 1 if the vehicle fell or memory grew. The schedule is described in
//! `closed-loop/tests/reliability/soak.rs` (and `SOAK_TRACE=T0,T1` prints it and the state
//! between T0 and T1 s); `closed-loop/tests/soak.rs` runs the same for two simulated minutes.

#[path = "../tests/reliability/mod.rs"]
mod reliability;

use alloc_count::CountingAllocator;
use reliability::soak::soak;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

fn main() -> std::process::ExitCode {
    let mut minutes = 10.0;
    let mut seed = 1;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let value = args.next();
        let parsed = match (arg.as_str(), value.as_deref()) {
            ("--minutes", Some(v)) => {
                v.parse::<f64>().ok().filter(|m| m.is_finite() && *m > 0.0).map(|m| minutes = m)
            }
            ("--seed", Some(v)) => v.parse::<u64>().ok().map(|s| seed = s),
            _ => None,
        };
        if parsed.is_none() {
            eprintln!("soak: bad argument {arg:?}; usage: soak [--minutes M] [--seed S]");
            return std::process::ExitCode::from(2);
        }
    }
    let report = soak(60.0 * minutes + 1.0, seed, |t| eprintln!("soak: {t:.0} s simulated"));
    println!("{report}");
    let flat = report.resident_growth() <= 256 * 1024 && report.heap_growth() <= 64 * 1024;
    if report.falls.is_empty() && flat {
        std::process::ExitCode::SUCCESS
    } else {
        std::process::ExitCode::FAILURE
    }
}
