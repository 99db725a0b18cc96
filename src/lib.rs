//! mtlhrl: stochastic plants, their models, reference controllers and the evaluation protocol
//! of the MTLHRL paper (multi-timescale, Lyapunov-constrained hierarchical RL).
//!
//! Dependencies point one way: [`plant`] and [`model`] know nothing of control, learning or
//! HTTP; [`control`] and [`eval`] see plants only through [`plant::Plant`] and
//! [`model::Dynamics`]. `ARCHITECTURE.md` maps the folders to the design.
//!
//! ```
//! use mtlhrl::plant::hyperchaos::{Hyperchaos8d, Hyperchaos8dConfig};
//! use mtlhrl::plant::{Plant, ResetOptions};
//!
//! let mut plant = Hyperchaos8d::new(Hyperchaos8dConfig::default())?;
//! let reset = plant.reset(Some(0), &ResetOptions::default())?;
//! assert_eq!(reset.observation.len(), 8); // the error x_d - x
//! // u = -f(x_d) holds the target; the step reports the applied action and the true state.
//! let hold = [-1.0, -76.0, 1.0, 6.0, 1.2, 0.1, 0.1, 0.0];
//! let step = plant.step(&hold)?;
//! assert!(!step.terminated && !step.truncated && step.info.step == 1);
//! assert!(plant.step(&[f64::NAN; 8]).is_err()); // refused, state unchanged
//! # Ok::<(), mtlhrl::Error>(())
//! ```

#![warn(missing_docs)]

pub mod api;
pub mod bench;
pub mod client;
pub mod config;
pub mod control;
pub mod error;
pub mod eval;
pub mod learn;
pub mod linalg;
pub mod model;
pub mod plant;
pub mod reproduce;
pub mod runs;

pub use error::{Error, Result};
