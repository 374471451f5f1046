//! The solver-agnostic sparse MILP intermediate representation: variables, rows, objective, family tags, CSR/CSC.
//!
//! A model is built with a [`ModelBuilder`] (variables and rows are added one at a time, coefficients as
//! sparse `(variable, value)` pairs), then [`ModelBuilder::build`] validates it and assembles the constraint
//! matrix once into compressed sparse row ([`MilpModel::csr`]) and compressed sparse column
//! ([`MilpModel::csc`]) form. Backends only ever see a validated [`MilpModel`].
//!
//! Conventions:
//! - a row is `lower <= a·x <= upper`; `-inf`/`+inf` bounds mean "no bound" (an equality has `lower == upper`);
//! - duplicate `(row, column)` entries are **merged** by summing them; entries that are exactly zero after
//!   merging are dropped;
//! - every variable and row carries a [`FamilyId`] naming the constraint family that created it
//!   (e.g. `"dynamics"`, `"light_cone"`), so statistics and inspection can be given per family;
//! - a row created by a big-M construction records its indicator binaries and their M ([`BigM`]).
//!
//! ```
//! use rccs_ir::{ModelBuilder, Sense, VarKind};
//! let mut b = ModelBuilder::new("tiny");
//! let f = b.family("example");
//! let x = b.add_var("x", 0.0, 4.0, VarKind::Continuous, f);
//! let y = b.add_var("y", 0.0, 1.0, VarKind::Binary, f);
//! b.add_row("cap", f, &[(x, 1.0), (y, -4.0)], f64::NEG_INFINITY, 0.0);
//! b.set_objective(Sense::Maximize, &[(x, 1.0), (y, -0.5)], 0.0);
//! let model = b.build().unwrap();
//! assert_eq!(model.num_vars(), 2);
//! assert_eq!(model.csr().row(0).count(), 2);
//! ```
//!
//! Modules, one concern each:
//! - [`model`]: the validated [`MilpModel`] and its parts (variables, rows, objective, statistics);
//! - [`builder`]: [`ModelBuilder`], which validates and assembles a model;
//! - [`matrix`]: [`CompressedMatrix`] (CSR / CSC) and its assembly from triplets;
//! - [`mps`]: the free-MPS reader and writer;
//! - [`check`]: the exact solution checker;
//! - [`files`]: size-capped reads and atomic writes, shared by every reader and writer of the
//!   workspace.

#![warn(missing_docs)]

pub mod builder;
pub mod check;
pub mod error;
pub mod files;
pub mod matrix;
pub mod model;
pub mod mps;

pub use builder::ModelBuilder;
pub use error::IrError;
pub use matrix::CompressedMatrix;
pub use model::{
    BigM, FamilyId, FamilyStatistics, MilpModel, ModelStatistics, Objective, Row, RowId, Sense,
    VarId, VarKind, Variable,
};
