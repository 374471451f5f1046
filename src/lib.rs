//! `rccs`: the facade crate — re-exports the model (scenario, geometry, IR), the closed-loop simulation and, behind features, the solver backends.
//!
//! Plans trajectories for a Robot Chain Control System (a static base, relay robots and a leader
//! that talk over visible light) as one mixed-integer linear program. See the README.

#![warn(missing_docs)]

pub mod pipeline;
pub mod render;

pub use rccs_backends as backends;
pub use rccs_model as model;
pub use rccs_model::{files, formulation, geometry, ir, plan, scenario, verify};
pub use rccs_sim as sim;

/// The README's Rust examples, compiled and run as doc tests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
