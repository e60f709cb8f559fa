//! # trot
//!
//! The `trot` command line's library: run specifications ([`spec`]), the closed loop of
//! plant and controller ([`run`]), metrics and summary.json ([`metrics`]), trace.csv and the
//! output folder ([`output`]), the paper's claims ([`claims`]), the plots ([`plot`],
//! [`figures`]) and the paper reproduction ([`paper`]).

#![warn(missing_docs)]

pub mod claims;
pub mod figures;
pub mod metrics;
pub mod output;
pub mod paper;
pub mod plot;
pub mod run;
pub mod spec;
