//! `rccs-model`: scenario files, planar geometry and the solver-agnostic sparse MILP IR of rccs.
//!
//! - [`scenario`]: the TOML scenario format, parsed and validated into a [`scenario::Scenario`]
//!   whose invariants later code can trust.
//! - [`geometry`]: convex polygons, Minkowski sums, Pontryagin differences, light cones and exact
//!   segment tests.
//! - [`ir`]: the sparse MILP intermediate representation every backend solves, with free-MPS I/O
//!   and an exact solution checker.
//! - [`formulation`]: the paper's MILP, one module per constraint family, with plan decoding.
//! - [`plan`]: plans (poses, inputs, links, visits per step) as JSON and CSV.
//! - [`verify`]: the independent plan verifier (continuous geometry, never the MILP rows).
//! - [`fmt`]: numbers for people, shared by every message and report; [`toml_error`]: where a
//!   TOML error points (line, column, key path), shared by every TOML file rccs reads.

#![warn(missing_docs)]

pub use rccs_ir as ir;
/// Size-capped reads and atomic writes ([`rccs_ir::files`]).
pub use rccs_ir::files;

pub mod fmt;
pub mod formulation;
pub mod geometry;
pub mod plan;
pub mod scenario;
pub mod toml_error;
pub mod verify;
