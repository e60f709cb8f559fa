//! Writes the benchmark states, `target/bench/states/<robot>.txt`, that both timing servers
//! (`interleaved.rs` and `bench/pinocchio/harness.cpp`) and the criterion benchmarks
//! (`algorithms.rs`) read.
//! scripts/bench-compare runs it first:
//!
//! ```text
//! cargo bench -p spatial --bench write_states
//! ```

mod states;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    for (i, (robot, _)) in states::ROBOTS.iter().enumerate() {
        let path = states::write(i)?;
        println!("{robot}: {} states in {}", states::COUNT, path.display());
    }
    Ok(())
}
