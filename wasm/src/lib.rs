//! # trot_wasm
//!
//! The workspace for JavaScript, through wasm-bindgen (the crate and the `wasm-bindgen` CLI
//! pinned to the same exact version, 0.2.130):
//!
//! - `RobotModel`: the dynamics library, from the crate `spatial_wasm` (its wasm-bindgen
//!   exports, the panic hook among them, are part of this crate's build).
//! - `Simulation`: a robot (the paper's vehicle, another built-in robot, or a URDF described
//!   on the fly) on the plant with the paper's controller, commanded (speeds, yaw rate, gait),
//!   pushed, loaded (off centre too) and unloaded, on flat ground, a slope or a step, switched
//!   between CD+SMC and VMC, with its state, its plot samples and the world
//!   transforms of every link, the feet and the load for rendering ([`demo`], drawn as
//!   `closed_loop::scene` says).
//! - `KernelBench`: the dynamics kernels timed in WebAssembly against native ([`kernels`]).
//!
//! Every error is a JavaScript `Error` with the library's message; a panic (a bug) is reported
//! on the console with its message by the panic hook installed at start.
//!
//! [`demo`] and [`kernels`] hold no JavaScript types, so native tests cover them;
//! `bindings` is the thin wasm-bindgen layer.

#![warn(missing_docs)]

mod bindings;
pub mod demo;
pub mod kernels;
