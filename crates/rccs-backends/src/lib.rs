//! `rccs-backends`: MILP solver backends for the rccs IR behind one small trait.
//!
//! Each backend lives in its own module behind its cargo feature, and has one entry in the
//! [`registry`] (name, feature, constructor, capabilities), which the CLI, the bench and
//! `scripts/test.sh` read:
//!
//! | name | feature   | backend                                   | needs                         |
//! |------|-----------|-------------------------------------------|-------------------------------|
//! | `highs` | `highs`   | HiGHS (default), compiled from source     | cmake, a C++ compiler, libclang |
//! | `cbc` | `cbc`     | COIN-OR CBC 2.10 from the system          | `coinor-libcbc-dev`           |
//! | `microlp` | `good_lp` | any good_lp solver; microlp (pure Rust)   | nothing                       |
//! | `bnb` | `bnb`     | in-house branch-and-bound, clarabel LPs   | nothing (pure Rust)           |
//!
//! Every backend implements [`Backend`]; users call [`Backend::solve`], which validates the options, runs
//! the backend, and (in debug builds and tests) checks every returned solution with the IR's exact
//! checker — a violated solution is an error, never a silent "optimal". At run time a backend is chosen
//! with [`BackendKind`], a handle to a compiled-in registry entry, whose `FromStr` lists the
//! compiled-in choices (and names the missing feature of a registered backend this build lacks).
//!
//! # Adding a backend
//!
//! 1. **A module**: `src/<name>.rs` (or `src/<name>/mod.rs`) with a type implementing [`Backend`]
//!    (`name`, `solver_version`, `run`; override `honours_stop_requests` and
//!    `zero_objective_speeds_feasibility` where they are true), declared in this file as
//!    `#[cfg(feature = "<feature>")] pub mod <name>;`.
//! 2. **Its feature**: `<feature> = ["dep:<solver crate>"]` in this crate's `Cargo.toml`, forwarded
//!    as `<feature> = ["rccs-backends/<feature>"]` (or `["rccs/<feature>"]`) by the `rccs`, `rccs-cli`
//!    and `rccs-bench` manifests so that `--features <feature>` works on them (`tests/registry.rs`
//!    fails when a registry feature is not forwarded).
//! 3. **One registry entry** in [`registry::BACKENDS`]: name, feature, summary, needs, capabilities
//!    and `constructor!("<feature>", crate::<name>::MyBackend)`.
//!
//! Nothing else: `--backend <name>`, `rccs backends`, the bench's backend lists and the feature loops
//! of `scripts/test.sh` read the registry, and the shared backend test suite (`tests/common`) runs on
//! every compiled-in backend once it is instantiated in a `tests/<name>.rs` (`backend_suite!`).
//!
//! ```
//! use rccs_backends::{Backend, BackendKind, SolveOptions, SolveStatus};
//! use rccs_ir::{ModelBuilder, Sense, VarKind};
//! let mut b = ModelBuilder::new("knap");
//! let f = b.family("example");
//! let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
//! let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
//! b.add_row("cap", f, &[(x, 2.0), (y, 3.0)], f64::NEG_INFINITY, 7.0);
//! b.set_objective(Sense::Maximize, &[(x, 3.0), (y, 4.0)], 0.0);
//! let model = b.build().unwrap();
//! let report = BackendKind::default().backend().solve(&model, &SolveOptions::default(), &mut ()).unwrap();
//! assert_eq!(report.status, SolveStatus::Optimal);
//! assert!((report.objective.unwrap() - 10.0).abs() < 1e-6);
//! ```

#![warn(missing_docs)]

#[cfg(not(any(
    feature = "highs",
    feature = "cbc",
    feature = "good_lp",
    feature = "bnb"
)))]
compile_error!(
    "rccs-backends needs at least one backend feature: enable `highs`, `cbc`, `good_lp` or `bnb`"
);

pub mod observer;
pub mod options;
pub mod portfolio;
pub mod queue;
pub mod registry;
pub mod report;

pub use observer::{NoopObserver, ObserverList, ProgressRecorder, SolveEvent, SolveObserver};
pub use options::{MipStart, OptionsError, SolveOptions, UnknownVerbosity, Verbosity};
pub use report::{relative_gap, SolveReport, SolveStatus, TracePoint};

use rccs_ir::check::{check_solution, Tolerances};
use rccs_ir::MilpModel;
use std::fmt;
use std::str::FromStr;

/// What a backend's solver produced, before the shared bookkeeping turns it into a [`SolveReport`].
#[derive(Debug, Clone, PartialEq)]
pub struct RawOutcome {
    /// How the solve ended.
    pub status: SolveStatus,
    /// Best solution, one value per variable.
    pub x: Option<Vec<f64>>,
    /// Objective of `x` (constant included, in the model's sense).
    pub objective: Option<f64>,
    /// Best dual bound, where the solver reports one.
    pub bound: Option<f64>,
    /// Node count, where the solver reports one.
    pub nodes: Option<u64>,
}

/// Failures of a backend (not outcomes: infeasible, unbounded and limits are [`SolveStatus`]es).
#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    /// The options are invalid for this model.
    #[error("invalid solve options: {0}")]
    Options(#[from] OptionsError),
    /// The solver rejected the model or an option.
    #[error("{backend} rejected the model: {message}")]
    Rejected {
        /// Backend name.
        backend: &'static str,
        /// What the solver said.
        message: String,
    },
    /// The solver failed while solving (numerical trouble, internal error).
    #[error("{backend} failed: {message}")]
    Solver {
        /// Backend name.
        backend: &'static str,
        /// What went wrong.
        message: String,
    },
    /// An option the backend cannot honour ([`SolveOptions::node_limit`] or
    /// [`SolveOptions::memory_limit`] on a backend without it, see [`registry::Capabilities`]).
    #[error("{backend} does not support {option}{}", if alternatives.is_empty() { String::new() } else { format!(" (backends that do: {})", alternatives.join(", ")) })]
    Unsupported {
        /// Backend name.
        backend: &'static str,
        /// The option, as the CLI names it (`--node-limit`, `--memory-limit`).
        option: &'static str,
        /// The compiled-in backends that support it.
        alternatives: Vec<&'static str>,
    },
    /// The solver returned a solution that violates the model beyond tolerance.
    #[error("{backend} returned a solution that violates the model: {details}")]
    InvalidSolution {
        /// Backend name.
        backend: &'static str,
        /// The checker's findings (worst row, bound or integrality violation).
        details: String,
    },
}

/// A MILP solver for [`MilpModel`]s. Object-safe: backends can be held as `Box<dyn Backend>`.
pub trait Backend {
    /// Short name (`highs`, `cbc`, ...), used in reports.
    fn name(&self) -> &'static str;

    /// Version of the underlying solver, where it can be queried.
    fn solver_version(&self) -> Option<String>;

    /// Whether the backend polls [`ProgressRecorder::should_stop`] *while* it solves, so that an
    /// observer's [`SolveObserver::stop_requested`] ends a running solve (HiGHS through its
    /// callback, bnb between nodes). `false` (the default) means stop requests are honoured only
    /// before the solver starts and a solve ends at its time limit or its own criteria; callers
    /// that need to cut a solve short must then give it a shorter time limit. Must agree with the
    /// backend's [`registry::Capabilities`].
    fn honours_stop_requests(&self) -> bool {
        false
    }

    /// Whether the backend finds a first feasible point markedly sooner when the objective is
    /// replaced by zero (so that every feasible point is optimal and the search looks for
    /// feasibility only). The plan pipeline's `feasibility` phase runs only on such backends.
    /// Measured on the plan models (the figures are in the README's measurements): HiGHS yes; CBC
    /// no (slower to a first plan with a zero objective than with the real one); bnb no (an
    /// interior-point relaxation with a zero objective returns the centre of the feasible region,
    /// which gives rounding and diving no direction). Must agree with the backend's
    /// [`registry::Capabilities`]. Default `false`.
    fn zero_objective_speeds_feasibility(&self) -> bool {
        false
    }

    /// Whether the backend honours [`SolveOptions::node_limit`] (HiGHS, CBC, bnb). Must agree with
    /// the backend's [`registry::Capabilities::node_limit`]. Default `false`: [`Backend::solve`]
    /// then refuses a node limit with [`BackendError::Unsupported`].
    fn supports_node_limit(&self) -> bool {
        false
    }

    /// Whether the backend honours [`SolveOptions::memory_limit`] (bnb). Must agree with the
    /// backend's [`registry::Capabilities::memory_limit`]. Default `false`: [`Backend::solve`]
    /// then refuses a memory limit with [`BackendError::Unsupported`].
    fn supports_memory_limit(&self) -> bool {
        false
    }

    /// Runs the solver. Implementations report progress through `recorder` and must honour its
    /// deadline and [`ProgressRecorder::should_stop`]. Called by [`Backend::solve`], which validates
    /// the options first; call that instead.
    fn run(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        recorder: &mut ProgressRecorder<'_>,
    ) -> Result<RawOutcome, BackendError>;

    /// Solves `model`: validates `options`, runs the backend, and returns the report.
    ///
    /// In debug builds (and so in tests) every returned solution is checked with the IR's exact
    /// checker at [`Tolerances::default`]; a violation is [`BackendError::InvalidSolution`].
    fn solve(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        observer: &mut dyn SolveObserver,
    ) -> Result<SolveReport, BackendError> {
        options.validate(model)?;
        check_supported(self, options)?;
        let mut recorder = ProgressRecorder::new(
            self.name(),
            model.objective().sense,
            options.time_limit,
            options.tick_interval,
            observer,
        );
        let outcome = self.run(model, options, &mut recorder)?;
        if cfg!(debug_assertions) {
            if let Some(x) = &outcome.x {
                let tol = Tolerances::default();
                let check = check_solution(model, x, &tol);
                if !check.is_feasible(&tol) {
                    return Err(BackendError::InvalidSolution {
                        backend: self.name(),
                        details: check.to_string(),
                    });
                }
            }
        }
        Ok(recorder.finish(outcome))
    }
}

/// Refuses the limits `backend` cannot honour ([`BackendError::Unsupported`], naming the
/// compiled-in backends that can).
fn check_supported<B: Backend + ?Sized>(
    backend: &B,
    options: &SolveOptions,
) -> Result<(), BackendError> {
    let refuse = |option, has: fn(registry::Capabilities) -> bool| BackendError::Unsupported {
        backend: backend.name(),
        option,
        alternatives: BackendKind::ALL
            .iter()
            .filter(|k| has(k.capabilities()))
            .map(|k| k.as_str())
            .collect(),
    };
    if options.node_limit.is_some() && !backend.supports_node_limit() {
        return Err(refuse("--node-limit", |c| c.node_limit));
    }
    if options.memory_limit.is_some() && !backend.supports_memory_limit() {
        return Err(refuse("--memory-limit", |c| c.memory_limit));
    }
    Ok(())
}

/// A backend compiled into this build: a handle to its [`registry`] entry, for choosing one at run
/// time (`"highs".parse::<BackendKind>()`, [`BackendKind::ALL`], `--backend`).
///
/// The associated constants ([`BackendKind::Highs`], …) name the built-in backends of this build.
#[derive(Clone, Copy)]
pub struct BackendKind {
    info: &'static registry::BackendInfo,
    make: registry::Constructor,
}

#[allow(non_upper_case_globals)]
impl BackendKind {
    /// HiGHS (feature `highs`).
    #[cfg(feature = "highs")]
    pub const Highs: BackendKind = registry::named("highs");
    /// CBC (feature `cbc`).
    #[cfg(feature = "cbc")]
    pub const Cbc: BackendKind = registry::named("cbc");
    /// good_lp with microlp (feature `good_lp`).
    #[cfg(feature = "good_lp")]
    pub const GoodLpMicrolp: BackendKind = registry::named("microlp");
    /// In-house branch-and-bound with clarabel relaxations (feature `bnb`).
    #[cfg(feature = "bnb")]
    pub const Bnb: BackendKind = registry::named("bnb");

    /// Every backend compiled into this build, in the registry's order of preference.
    pub const ALL: &'static [BackendKind] = &registry::compiled::<{ registry::count_compiled() }>();

    pub(crate) const fn new(
        info: &'static registry::BackendInfo,
        make: registry::Constructor,
    ) -> BackendKind {
        BackendKind { info, make }
    }

    /// The name accepted by `FromStr` and printed by `Display`.
    pub fn as_str(self) -> &'static str {
        self.info.name
    }

    /// Its registry entry (feature, summary, capabilities).
    pub fn info(self) -> &'static registry::BackendInfo {
        self.info
    }

    /// What it can do ([`registry::Capabilities`]).
    pub fn capabilities(self) -> registry::Capabilities {
        self.info.capabilities
    }

    /// A ready-to-use backend of this kind.
    pub fn backend(self) -> Box<dyn Backend + Send + Sync> {
        (self.make)()
    }
}

impl PartialEq for BackendKind {
    fn eq(&self, other: &Self) -> bool {
        self.info.name == other.info.name
    }
}

impl Eq for BackendKind {}

impl std::hash::Hash for BackendKind {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.info.name.hash(state);
    }
}

impl fmt::Debug for BackendKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("BackendKind").field(&self.info.name).finish()
    }
}

impl Default for BackendKind {
    /// The first compiled-in backend of the registry (`highs`, `cbc`, `microlp`, `bnb`, in that order).
    fn default() -> Self {
        BackendKind::ALL[0]
    }
}

impl fmt::Display for BackendKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A backend name this build cannot run: unknown, or registered but compiled out; the message
/// lists the compiled-in choices and, for a compiled-out backend, the missing feature.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}; this build has: {}", reason(given, *missing_feature), available.join(", "))]
pub struct UnknownBackend {
    /// The name given.
    pub given: String,
    /// For a registered backend that is not compiled in, the cargo feature that would add it.
    pub missing_feature: Option<&'static str>,
    /// The compiled-in names.
    pub available: Vec<&'static str>,
}

fn reason(given: &str, missing_feature: Option<&str>) -> String {
    match missing_feature {
        Some(f) => {
            format!("backend '{given}' is not in this build: compiled without feature `{f}`")
        }
        None => format!("unknown backend '{given}'"),
    }
}

impl FromStr for BackendKind {
    type Err = UnknownBackend;
    /// A registry name, ignoring case and surrounding blanks.
    ///
    /// ```
    /// use rccs_backends::BackendKind;
    /// let err = "gurobi".parse::<BackendKind>().unwrap_err();
    /// assert!(err.to_string().starts_with("unknown backend 'gurobi'; this build has: "));
    /// # #[cfg(not(feature = "cbc"))]
    /// assert!("cbc".parse::<BackendKind>().unwrap_err().to_string().contains("compiled without feature `cbc`"));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let wanted = s.trim().to_ascii_lowercase();
        let info = registry::find(&wanted);
        info.and_then(registry::BackendInfo::kind)
            .ok_or_else(|| UnknownBackend {
                given: s.to_string(),
                missing_feature: info.map(|i| i.feature),
                available: BackendKind::ALL.iter().map(|k| k.as_str()).collect(),
            })
    }
}

#[cfg(feature = "bnb")]
pub mod bnb;
#[cfg(feature = "cbc")]
pub mod cbc;
/// The former path of [`cbc`], kept for existing callers.
#[cfg(feature = "cbc")]
pub use self::cbc as cbc_backend;
#[cfg(feature = "good_lp")]
pub mod good_lp_bridge;
#[cfg(feature = "highs")]
pub mod highs;
/// The former path of [`highs`], kept for existing callers.
#[cfg(feature = "highs")]
pub use self::highs as highs_backend;
