//! # spatial_wasm
//!
//! The dynamics library `spatial` for JavaScript, through wasm-bindgen (the crate and the
//! `wasm-bindgen` CLI pinned to the same exact version, 0.2.130); `wasm/pkg` is its npm package,
//! `spatial-wasm`.
//!
//! - `RobotModel`: a URDF model and its workspace; the mass matrix, RNEA, ABA (with external
//!   forces, and their derivatives), the centroidal momentum matrix `Ag`, the centre of mass and
//!   frame placements for given `q`, `v`, `a` on typed arrays ([`dynamics`], bound in
//!   [`bindings`]).
//!
//! Every error is a JavaScript `Error` with the library's message; a panic (a bug) is reported
//! on the console with its message by the panic hook installed at start. Crates that build on
//! this one (the trotting demo) reuse the hook and [`bindings::error`], and their wasm-bindgen
//! build exports `RobotModel` too.
//!
//! [`dynamics`] holds no JavaScript types, so native tests cover it; [`bindings`] is the thin
//! wasm-bindgen layer.

#![warn(missing_docs)]

pub mod bindings;
pub mod dynamics;
