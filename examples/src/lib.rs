//! # trot
//!
//! The `trot` command line's library: run specifications ([`spec`]), a run of a robot in the
//! loop ([`run`], on `closed_loop`), metrics and summary.json ([`metrics`]), trace.csv and the
//! output folder ([`output`]), the replay page and its data ([`replay`]), the paper's claims
//! ([`claims`]), the plots ([`plot`], [`figures`]), the paper reproduction ([`paper`]) and the
//! built-in robots' table ([`robots`]).

#![warn(missing_docs)]

pub mod claims;
pub mod figures;
pub mod metrics;
pub mod output;
pub mod paper;
pub mod plot;
pub mod replay;
pub mod robots;
pub mod run;
pub mod spec;
