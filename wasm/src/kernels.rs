//! The dynamics kernels timed the same way natively and in WebAssembly: the same model, the
//! same states (drawn by a seeded SplitMix64, which gives the same numbers on 32- and 64-bit
//! targets), the same loop. The caller holds the clock: `std::time::Instant` natively
//! (`src/bin/kernels.rs`), `performance.now()` in JavaScript (`web/bench/kernels.mjs`).

use rand::RngCore;
use spatial::urdf::{self, Root};
use spatial::{Data, Model};

/// The kernels, by the names the benchmark prints.
pub const KERNELS: [&str; 7] = ["fk", "rnea", "crba", "aba", "ccrba", "jacobians", "dccrba"];

/// States drawn per model.
pub const STATES: usize = 64;

/// SplitMix64: a tiny generator whose output does not depend on the pointer width (rand's
/// `SmallRng` does).
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl RngCore for SplitMix64 {
    fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn fill_bytes(&mut self, dest: &mut [u8]) {
        for chunk in dest.chunks_mut(8) {
            let bytes = self.next_u64().to_le_bytes();
            chunk.copy_from_slice(&bytes[..chunk.len()]);
        }
    }
}

/// One model with its states and workspace.
pub struct KernelBench {
    model: Model,
    data: Data,
    states: Vec<[Vec<f64>; 4]>,
}

impl KernelBench {
    /// A floating-base model from URDF text and [`STATES`] random states (q within the joint
    /// limits, v, a and tau uniform in [-1, 1]) from `seed`.
    pub fn new(xml: &str, seed: u64) -> Result<Self, String> {
        let model = urdf::from_str(xml, Root::FreeFlyer).map_err(|e| e.to_string())?;
        let mut rng = SplitMix64(seed);
        let uniform = |rng: &mut SplitMix64, n: usize| -> Vec<f64> {
            (0..n).map(|_| 2.0 * unit(rng.next_u64()) - 1.0).collect()
        };
        let mut states = Vec::with_capacity(STATES);
        for _ in 0..STATES {
            let mut q = vec![0.0; model.nq()];
            spatial::random_configuration(&model, &mut rng, &mut q).map_err(|e| e.to_string())?;
            let (v, a, tau) = (
                uniform(&mut rng, model.nv()),
                uniform(&mut rng, model.nv()),
                uniform(&mut rng, model.nv()),
            );
            states.push([q, v, a, tau]);
        }
        let data = Data::new(&model);
        Ok(Self { model, data, states })
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Runs `kernel` `iterations` times, cycling through the states, and returns a sum of
    /// results (so that nothing is optimised away).
    pub fn run(&mut self, kernel: &str, iterations: usize) -> Result<f64, String> {
        let (model, data) = (&self.model, &mut self.data);
        let mut sum = 0.0;
        for i in 0..iterations {
            let [q, v, a, tau] = &self.states[i % STATES];
            let r = match kernel {
                "fk" => spatial::forward_kinematics_acceleration(model, data, q, v, a)
                    .map(|()| data.joint_placements()[1].translation.x),
                "rnea" => spatial::rnea(model, data, q, v, a).map(|t| t[0]),
                "crba" => spatial::crba(model, data, q).map(|m| m[(0, 0)]),
                "aba" => spatial::aba(model, data, q, v, tau).map(|a| a[0]),
                "ccrba" => spatial::ccrba(model, data, q, v).map(|ag| ag[(0, 0)]),
                "jacobians" => spatial::compute_joint_jacobians(model, data, q).map(|j| j[(0, 0)]),
                "dccrba" => spatial::dccrba(model, data, q, v).map(|d| d[(0, 0)]),
                other => return Err(format!("unknown kernel '{other}': one of {KERNELS:?}")),
            };
            sum += r.map_err(|e| e.to_string())?;
        }
        Ok(sum)
    }
}

/// A uniform number in [0, 1) from 53 random bits.
fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 / (1u64 << 53) as f64
}
