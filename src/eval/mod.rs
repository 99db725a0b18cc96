//! The evaluation protocol (DESIGN §6): rollouts over K seeds from the paper's initial state,
//! the performance indices, their mean and spread, reports, figures, and the analytic
//! Ornstein–Uhlenbeck prediction for the reference controller.

pub mod metrics;
pub mod paired;
pub mod plot;
pub mod prediction;
pub mod protocol;
pub mod report;
pub mod run;
