//! `rccs-bench`: solver comparisons for rccs — experiments, one executor with observers, and
//! results as JSON, CSV, a Markdown summary and SVG charts.
//!
//! An [`Experiment`] (a TOML file, see [`experiment`]) is scenarios × backends × formulation
//! options × pipeline variants (`plain`, `staged`, `feasibility_first`, `probe_first`) × repetitions, each run with a time limit.
//! [`Experiment::load`] validates it (errors name the field) and expands it into an
//! [`ExperimentPlan`]; the [`Executor`] runs every run through [`rccs::pipeline::run_pipeline`]
//! (so every plan is verified) and reports to its [`observers`]; [`output::write_outputs`] writes
//! `results.json`, `results.csv`, `summary.md`, `charts/*.svg` and `plans/*.json`.
//!
//! ```no_run
//! use rccs_bench::{output, CheckpointObserver, Executor, Experiment, ObserverMode};
//! let plan = Experiment::load("benches/experiments/quick.toml")?;
//! let mut results = Executor::new(plan)
//!     .add_observer(CheckpointObserver::new("quick.partial.json"), ObserverMode::Always)
//!     .run();
//! output::write_outputs(&mut results, "bench-out/quick".as_ref())?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Backends are the ones compiled in (features `highs` (default), `cbc`, `good_lp`, `bnb`, forwarded
//! to `rccs`); an experiment naming another one is an error that lists the compiled-in backends.
//!
//! This is the library; the `rccs-bench` command line (`run`, `list`, `report`, with a progress
//! bar) is the package `rccs-bench-cli`, so that the library depends on no argument parser,
//! terminal UI or `anyhow`.

#![warn(missing_docs)]

pub mod environment;
pub mod executor;
pub mod experiment;
pub mod observers;
pub mod output;
pub mod record;
pub mod shard;

pub use environment::{Build, Environment, Machine};
pub use executor::{Executor, ResumeError};
pub use experiment::{Experiment, ExperimentError, ExperimentPlan, RunGroup, RunSpec};
pub use observers::{CheckpointObserver, Observe, ObserverMode, Observers, RunProgress};
pub use record::{GapAt, Results, ResultsError, RunRecord};
pub use shard::{merge, MergeError, Part, Shard, ShardManifest};

/// The default experiment shipped with the workspace (`benches/experiments/default.toml`).
pub const DEFAULT_EXPERIMENT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../benches/experiments/default.toml"
);

/// The quick experiment (small scenarios, short limits; used by the tests).
pub const QUICK_EXPERIMENT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../benches/experiments/quick.toml"
);
