//! The integration tests, one binary (each file a module): one link of the crate and its
//! dependencies instead of one per file (docs/testing.md has the build times). Kept apart in their
//! own binaries: `learning.rs` (agents built in process draw from burn's global generator, which
//! must not be shared with other tests' threads), `lyapunov.rs` (it switches burn's CPU device
//! to f64 before any tensor exists), `load.rs` (a server measured under load) and `live.rs`
//! (paced episodes timed against the clock).

#[path = "../common/mod.rs"]
mod common;

mod api;
mod api_fuzz;
mod arm_model;
mod arm_plant;
mod cli;
mod em_convergence;
mod hardening;
mod hyperchaos_drift;
mod ou_statistics;
mod plant_contract;
mod reference_controller;
mod remote;
mod reproduce;
mod runs;
mod serve;
mod train;
