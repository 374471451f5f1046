//! Solve options shared by every backend, validated before any backend sees them.

use rccs_ir::{MilpModel, VarId};
use serde::{Deserialize, Serialize};
use std::time::Duration;

/// How much the solver itself prints (to stdout/stderr, in the solver's own format).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verbosity {
    /// Nothing (the default; progress comes through the observer instead).
    #[default]
    Quiet,
    /// The solver's normal log.
    Normal,
    /// Everything the solver can print.
    Verbose,
}

impl Verbosity {
    /// The name `FromStr` accepts and `Display` prints: `quiet`, `normal` or `verbose`.
    pub fn as_str(self) -> &'static str {
        match self {
            Verbosity::Quiet => "quiet",
            Verbosity::Normal => "normal",
            Verbosity::Verbose => "verbose",
        }
    }
}

impl std::fmt::Display for Verbosity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An unknown solver log level.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown solver log level '{given}' (expected quiet, normal or verbose)")]
pub struct UnknownVerbosity {
    /// The name given (trimmed, lower case).
    pub given: String,
}

impl std::str::FromStr for Verbosity {
    type Err = UnknownVerbosity;
    /// `quiet`, `normal` or `verbose`, ignoring case and surrounding blanks.
    ///
    /// ```
    /// use rccs_backends::Verbosity;
    /// assert_eq!(" Normal".parse::<Verbosity>(), Ok(Verbosity::Normal));
    /// assert!("chatty".parse::<Verbosity>().unwrap_err().to_string().contains("quiet, normal or verbose"));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "quiet" => Ok(Verbosity::Quiet),
            "normal" => Ok(Verbosity::Normal),
            "verbose" => Ok(Verbosity::Verbose),
            other => Err(UnknownVerbosity {
                given: other.to_string(),
            }),
        }
    }
}

/// A MIP start: values for some or all variables, handed to the solver as a first incumbent or hint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum MipStart {
    /// One value per model variable.
    Full(Vec<f64>),
    /// Values for some variables; the solver completes the rest (where it can).
    Partial(Vec<(VarId, f64)>),
}

impl MipStart {
    /// The start as `(variable, value)` pairs.
    pub fn pairs(&self) -> Vec<(VarId, f64)> {
        match self {
            MipStart::Full(x) => x.iter().enumerate().map(|(i, &v)| (VarId(i), v)).collect(),
            MipStart::Partial(p) => p.clone(),
        }
    }

    /// A full vector if this start is [`MipStart::Full`].
    pub fn as_full(&self) -> Option<&[f64]> {
        match self {
            MipStart::Full(x) => Some(x),
            MipStart::Partial(_) => None,
        }
    }
}

/// Options of one solve. Build with [`SolveOptions::default`] and struct update syntax; every backend
/// validates them (see [`SolveOptions::validate`]) before solving.
///
/// ```
/// use rccs_backends::SolveOptions;
/// use std::time::Duration;
/// let opts = SolveOptions { time_limit: Some(Duration::from_secs(10)), ..SolveOptions::default() };
/// assert_eq!(opts.threads, 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolveOptions {
    /// Wall-clock limit; `None` for none. Backends keep their own watchdog so the limit always holds.
    pub time_limit: Option<Duration>,
    /// Stop when the relative gap (see [`crate::relative_gap`]) is at most this. Default `1e-6`.
    pub relative_gap: f64,
    /// Solver threads. Default `1`.
    pub threads: usize,
    /// Random seed handed to the solver. Default `0`.
    pub seed: u64,
    /// How much the solver prints. Default quiet.
    pub verbosity: Verbosity,
    /// Optional MIP start.
    pub mip_start: Option<MipStart>,
    /// How often the observer gets a [`crate::SolveEvent::Tick`]. Default 1 s.
    pub tick_interval: Duration,
    /// Stop after this many branch-and-bound nodes (HiGHS `mip_max_nodes`, CBC `maxNodes`, bnb);
    /// the solve then ends `feasible` or `no_solution`, never with an error. `None` (default): no
    /// limit. A backend without node limits ([`crate::registry::Capabilities::node_limit`])
    /// refuses the option ([`crate::BackendError::Unsupported`]).
    #[serde(default)]
    pub node_limit: Option<u64>,
    /// Bound, in bytes, on the memory the backend's search may hold (bnb: its open nodes); at the
    /// bound the solve ends `feasible` or `no_solution`. `None` (default): no bound. A backend
    /// without one ([`crate::registry::Capabilities::memory_limit`]: HiGHS, CBC and microlp have
    /// none) refuses the option ([`crate::BackendError::Unsupported`]).
    #[serde(default)]
    pub memory_limit: Option<u64>,
    /// An objective value no solution of interest reaches: the search may prune every node whose
    /// bound is not better than it (HiGHS `objective_bound`, minimisation only). A hint: backends
    /// without cutoffs (CBC, bnb, microlp) and maximisation models ignore it, which is always
    /// sound. A solve that used it and ends [`crate::SolveStatus::Infeasible`] has proven only that
    /// no solution is *better* than the cutoff (the report's `bound` is then `None`); callers that
    /// set a cutoff read that status so. `None` (default): no cutoff.
    #[serde(default)]
    pub objective_cutoff: Option<f64>,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            time_limit: None,
            relative_gap: 1e-6,
            threads: 1,
            seed: 0,
            verbosity: Verbosity::Quiet,
            mip_start: None,
            tick_interval: Duration::from_secs(1),
            node_limit: None,
            memory_limit: None,
            objective_cutoff: None,
        }
    }
}

/// Invalid solve options, found before any solver runs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptionsError {
    /// The relative gap is negative or not finite.
    #[error("relative_gap must be a finite number >= 0, got {0}")]
    Gap(f64),
    /// Zero threads.
    #[error("threads must be at least 1")]
    Threads,
    /// A MIP start of the wrong length.
    #[error("MIP start has {given} values but the model has {expected} variables")]
    StartLength {
        /// Values given.
        given: usize,
        /// Variables in the model.
        expected: usize,
    },
    /// A MIP start naming a variable that does not exist.
    #[error("MIP start names variable index {index}, but the model has {count} variables")]
    StartIndex {
        /// The bad index.
        index: usize,
        /// Variables in the model.
        count: usize,
    },
    /// A MIP start value that is NaN or infinite.
    #[error("MIP start value for variable '{name}' is not finite ({value})")]
    StartValue {
        /// Variable name.
        name: String,
        /// The value.
        value: f64,
    },
    /// A zero tick interval.
    #[error("tick_interval must be positive")]
    Tick,
    /// A zero memory limit.
    #[error("memory_limit must be at least 1 byte")]
    MemoryLimit,
    /// An objective cutoff that is NaN.
    #[error("objective_cutoff must be a number, got NaN")]
    Cutoff,
}

impl SolveOptions {
    /// Checks the options against `model`.
    pub fn validate(&self, model: &MilpModel) -> Result<(), OptionsError> {
        if !self.relative_gap.is_finite() || self.relative_gap < 0.0 {
            return Err(OptionsError::Gap(self.relative_gap));
        }
        if self.threads == 0 {
            return Err(OptionsError::Threads);
        }
        if self.tick_interval.is_zero() {
            return Err(OptionsError::Tick);
        }
        if self.memory_limit == Some(0) {
            return Err(OptionsError::MemoryLimit);
        }
        if self.objective_cutoff.is_some_and(f64::is_nan) {
            return Err(OptionsError::Cutoff);
        }
        if let Some(start) = &self.mip_start {
            if let MipStart::Full(x) = start {
                if x.len() != model.num_vars() {
                    return Err(OptionsError::StartLength {
                        given: x.len(),
                        expected: model.num_vars(),
                    });
                }
            }
            for (v, value) in start.pairs() {
                let Some(var) = model.vars().get(v.0) else {
                    return Err(OptionsError::StartIndex {
                        index: v.0,
                        count: model.num_vars(),
                    });
                };
                if !value.is_finite() {
                    return Err(OptionsError::StartValue {
                        name: var.name.clone(),
                        value,
                    });
                }
            }
        }
        Ok(())
    }
}
