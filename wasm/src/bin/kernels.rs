//! Times the dynamics kernels natively on the states `web/bench/kernels.mjs` times in
//! WebAssembly, and prints one JSON object: `{model: {nv, kernels: {name: ns per call}}}`.
//!
//! ```sh
//! cargo run --release -p wasm --bin kernels -- models/vehicle.urdf oracle-tests/urdf/hyq.urdf
//! ```
//! Each kernel: the best of `REPEATS` batches of `BATCH` calls, cycling through the states.

use std::time::Instant;

use trot_wasm::kernels::{KERNELS, KernelBench, STATES};

/// Calls per timed batch.
const BATCH: usize = 2000;
/// Timed batches; the best one counts.
const REPEATS: usize = 30;
/// The seed of the states (the same in `web/bench/kernels.mjs`).
const SEED: u64 = 7;

fn main() -> Result<(), String> {
    let paths: Vec<String> = std::env::args().skip(1).collect();
    if paths.is_empty() {
        return Err("usage: kernels URDF... (floating base, e.g. models/vehicle.urdf)".into());
    }
    let mut models = Vec::new();
    for path in &paths {
        let xml = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        let mut bench = KernelBench::new(&xml, SEED)?;
        let mut kernels = Vec::new();
        let mut checksums = Vec::new();
        for kernel in KERNELS {
            checksums.push(format!("\"{kernel}\": {:e}", bench.run(kernel, STATES)?));
            bench.run(kernel, BATCH)?; // warm up
            let mut best = f64::INFINITY;
            for _ in 0..REPEATS {
                let start = Instant::now();
                std::hint::black_box(bench.run(kernel, BATCH)?);
                best = best.min(start.elapsed().as_secs_f64());
            }
            kernels.push(format!("\"{kernel}\": {:.2}", best / BATCH as f64 * 1e9));
        }
        let name = std::path::Path::new(path)
            .file_stem()
            .map_or(path.clone(), |s| s.to_string_lossy().into_owned());
        models.push(format!(
            "\"{name}\": {{\"nv\": {}, \"kernels\": {{{}}}, \"checksums\": {{{}}}}}",
            bench.model().nv(),
            kernels.join(", "),
            checksums.join(", ")
        ));
    }
    println!("{{{}}}", models.join(", "));
    Ok(())
}
