//! mtlhrl: stochastic plants, their models, reference controllers and the evaluation protocol
//! of the MTLHRL paper (multi-timescale, Lyapunov-constrained hierarchical RL).
//!
//! Dependencies point one way: [`plant`] and [`model`] know nothing of control, learning or
//! HTTP; [`control`] and [`eval`] see plants only through [`plant::Plant`] and
//! [`model::Dynamics`]. `ARCHITECTURE.md` maps the folders to the design.

#![warn(missing_docs)]

pub mod bench;
pub mod config;
pub mod control;
pub mod error;
pub mod eval;
pub mod linalg;
pub mod model;
pub mod plant;

pub use error::{Error, Result};
