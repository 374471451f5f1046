//! The pipeline's options: the [`Strategy`], the [`PipelineOptions`] and their validation, and
//! the [`PipelineError`] of a run.

use super::receding::RecedingOptions;
use rccs_backends::{BackendError, BackendKind, Verbosity};
use rccs_model::formulation::{
    DynamicsEncoding, FormulationError, FormulationOptions, HeadingEncoding, ModelSizeLimit,
};
use rccs_model::verify::VerifyOptions;
use serde::{Deserialize, Serialize};
use std::time::Duration;

/// How the pipeline spends its time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// One solve of the requested formulation.
    Plain,
    /// A fixed-chain phase, then the full model warm-started with its plan.
    Staged,
    /// A feasibility phase (the fixed-chain restriction with a zero objective, ending at its first
    /// plan), then the fixed-chain phase and the full model, each warm-started with the best plan
    /// so far. Without the feasibility phase (so `staged`) on backends where a zero objective does
    /// not help ([`rccs_backends::Backend::zero_objective_speeds_feasibility`]).
    FeasibilityFirst,
    /// The full model first (phase `probe`); only if it has no plan after
    /// [`PipelineOptions::probe_share`] of the limit, the phases of `feasibility_first`.
    /// On backends that cannot be stopped while solving
    /// ([`rccs_backends::Backend::honours_stop_requests`]) it is `feasibility_first`.
    ProbeFirst,
    /// Decomposition by the mission horizon N ([`super::horizon`]): feasibility at fixed horizons
    /// from the earliest up, the effort at the least feasible one, longer horizons only while
    /// they could hold a better plan; the bound is the minimum over the groups of horizons.
    Horizon,
    /// The receding-horizon planner alone (phase `receding`, see [`super::receding`]): windows of
    /// a few steps of the full model's families, the first steps of each committed; it ends with
    /// its plan. No bound.
    Receding,
    /// The default: the receding-horizon planner first, then the full model warm-started with its
    /// plan for the rest of the time; without a receding plan, the restricted phases of
    /// `feasibility_first` follow before the full model. A full model with at most
    /// [`PipelineOptions::probe_max_binaries`] binaries gets `probe_first` instead (on backends
    /// that can stop it): such a model is usually solved at once by the probe, and when it is
    /// not, the restricted phases found the first plan sooner than the receding planner on the
    /// small scenarios (`docs/measurements.md`).
    #[default]
    RecedingFirst,
}

impl Strategy {
    /// Every strategy, in the order of [`Strategy::as_str`]'s list.
    pub const ALL: [Strategy; 7] = [
        Strategy::Plain,
        Strategy::Staged,
        Strategy::FeasibilityFirst,
        Strategy::ProbeFirst,
        Strategy::Receding,
        Strategy::RecedingFirst,
        Strategy::Horizon,
    ];

    /// The name `FromStr`, `Display` and serde use (`plain`, `staged`, `feasibility_first`,
    /// `probe_first`, `receding`, `receding_first`, `horizon`).
    pub fn as_str(self) -> &'static str {
        match self {
            Strategy::Plain => "plain",
            Strategy::Staged => "staged",
            Strategy::FeasibilityFirst => "feasibility_first",
            Strategy::ProbeFirst => "probe_first",
            Strategy::Receding => "receding",
            Strategy::RecedingFirst => "receding_first",
            Strategy::Horizon => "horizon",
        }
    }

    /// Whether the strategy may run restricted (fixed-chain) phases before the full model.
    pub fn is_staged(self) -> bool {
        !matches!(
            self,
            Strategy::Plain | Strategy::Receding | Strategy::Horizon
        )
    }

    /// Whether the strategy runs the receding-horizon planner.
    pub fn is_receding(self) -> bool {
        matches!(self, Strategy::Receding | Strategy::RecedingFirst)
    }
}

impl std::fmt::Display for Strategy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for Strategy {
    type Err = String;
    /// Parses a strategy name; `-` may stand for `_` (`feasibility-first`, `probe-first`).
    ///
    /// ```
    /// use rccs::pipeline::Strategy;
    /// assert_eq!("feasibility-first".parse::<Strategy>(), Ok(Strategy::FeasibilityFirst));
    /// assert_eq!("probe_first".parse::<Strategy>(), Ok(Strategy::ProbeFirst));
    /// assert_eq!("receding-first".parse::<Strategy>(), Ok(Strategy::RecedingFirst));
    /// let err = "fast".parse::<Strategy>().unwrap_err();
    /// assert!(err.contains("plain, staged, feasibility_first, probe_first, receding, receding_first or horizon"));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "plain" => Ok(Strategy::Plain),
            "staged" => Ok(Strategy::Staged),
            "feasibility_first" | "feasibility-first" => Ok(Strategy::FeasibilityFirst),
            "probe_first" | "probe-first" => Ok(Strategy::ProbeFirst),
            "receding" => Ok(Strategy::Receding),
            "receding_first" | "receding-first" => Ok(Strategy::RecedingFirst),
            "horizon" => Ok(Strategy::Horizon),
            other => Err(format!(
                "unknown strategy '{other}' (expected plain, staged, feasibility_first, probe_first, receding, receding_first or horizon)"
            )),
        }
    }
}

/// The encodings of the horizon decomposition's models (strategy `horizon`, and the decomposition
/// `receding_first` runs on large models): [`PipelineOptions::decomposition`].
///
/// The decomposition is where a run proves its bound, and there the tight encodings pay: on the
/// paper mission they prove the optimum in about two minutes where the indicator rows end at a
/// 9 % gap in three (`docs/formulations.md`). Elsewhere (the receding windows, the first-plan
/// race, one-shot solves of small models) the requested encodings stay: there the tight ones'
/// extra columns cost more than their bound gains (fewer first plans at 10 s on the generated
/// missions of `benches/experiments/scaling-small.toml`).
///
/// ```
/// use rccs::formulation::{DynamicsEncoding, FormulationOptions, HeadingEncoding};
/// use rccs::pipeline::DecompositionEncodings;
/// let requested = FormulationOptions::default();
/// let tight = DecompositionEncodings::Tight.apply(&requested);
/// assert_eq!((tight.heading, tight.dynamics), (HeadingEncoding::Flow, DynamicsEncoding::Hull));
/// assert_eq!(tight.chain, requested.chain);
/// assert_eq!(DecompositionEncodings::Requested.apply(&requested), requested);
/// assert_eq!("requested".parse(), Ok(DecompositionEncodings::Requested));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DecompositionEncodings {
    /// The requested formulation with the heading sequence as a flow and the hull dynamics (their
    /// ideal formulations; every other choice as requested). Default.
    #[default]
    Tight,
    /// The requested formulation as it is.
    Requested,
}

impl DecompositionEncodings {
    /// The formulation the decomposition builds when `requested` is asked for.
    pub fn apply(self, requested: &FormulationOptions) -> FormulationOptions {
        match self {
            DecompositionEncodings::Tight => FormulationOptions {
                heading: HeadingEncoding::Flow,
                dynamics: DynamicsEncoding::Hull,
                ..*requested
            },
            DecompositionEncodings::Requested => *requested,
        }
    }

    /// The name `FromStr`, `Display` and serde use (`tight`, `requested`).
    pub fn as_str(self) -> &'static str {
        match self {
            DecompositionEncodings::Tight => "tight",
            DecompositionEncodings::Requested => "requested",
        }
    }
}

impl std::fmt::Display for DecompositionEncodings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for DecompositionEncodings {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "tight" => Ok(DecompositionEncodings::Tight),
            "requested" => Ok(DecompositionEncodings::Requested),
            other => Err(format!(
                "unknown decomposition encodings '{other}' (expected tight or requested)"
            )),
        }
    }
}

/// Options of [`run_pipeline`](super::run_pipeline).
#[derive(Debug, Clone, PartialEq)]
pub struct PipelineOptions {
    /// The backend every phase uses, but for the first-plan phases when
    /// [`PipelineOptions::first_plan_backend`] names another.
    pub backend: BackendKind,
    /// The backend of the phases that only look for a first plan: the zero-objective
    /// restriction ([`PhaseKind::Feasibility`](super::planner::PhaseKind::Feasibility)) and the
    /// fixed-chain side of the first-plan race (the restriction or the fixed-chain receding
    /// planner, `--first-plan-backend`). `None` (default): the
    /// [`PipelineOptions::backend`]. With HiGHS here, a backend that finds no first plan of a
    /// large mission on its own (CBC, bnb on the paper mission) gets HiGHS's first plan, verified,
    /// as its MIP start, and every later phase, bound and gap is still its own; the report names
    /// each phase's backend.
    pub first_plan_backend: Option<BackendKind>,
    /// Total wall-clock budget.
    pub time_limit: Duration,
    /// Relative gap at which the final phase stops.
    pub relative_gap: f64,
    /// Solver threads per phase.
    pub threads: usize,
    /// Random seed handed to the solver.
    pub seed: u64,
    /// The formulation of the final (full) model.
    pub formulation: FormulationOptions,
    /// The encodings of the horizon decomposition's models ([`DecompositionEncodings`]; default
    /// tight). A caller that asked for particular heading or dynamics encodings (`rccs plan
    /// --heading`, `--dynamics`, a scenario's `[formulation]`) gets them there too: the CLI sets
    /// `Requested` then.
    pub decomposition: DecompositionEncodings,
    /// Plain, staged, feasibility_first, probe_first, receding, receding_first (default) or
    /// horizon.
    pub strategy: Strategy,
    /// The receding-horizon planner's options (`receding`, `receding_first`).
    pub receding: RecedingOptions,
    /// `receding_first` runs `probe_first`'s phases (the probe, the full model, see
    /// [`PipelineOptions::probe_share`], first) when the full model has at most this many
    /// binaries; larger models go to the receding-horizon planner at once. Default 1000 (the small scenarios of
    /// `scenarios/` have 91–678, the paper mission 1895).
    pub probe_max_binaries: usize,
    /// Share of the budget the `probe` phase (the full model, `probe_first` only) may run without
    /// a plan before it gives way to the restricted phases, in (0, 1); the probe gets at least
    /// [`PipelineOptions::probe_at_least`]. Default 0.02: on a model the full solve cannot crack
    /// this is all the probe costs, and small models finish inside it.
    pub probe_share: f64,
    /// The least time the probe gets (capped by the time limit). Default 1 s.
    pub probe_at_least: Duration,
    /// Share of the budget after which the fixed-chain phase stops once it has an incumbent (staged
    /// only), in (0, 1). Default 0.15: the rest goes to the full model, whose bound is the one
    /// reported (the share was chosen on the paper mission; `docs/measurements.md`).
    pub restricted_share: f64,
    /// Share of the budget the feasibility phase may use at most (`feasibility_first` only), in
    /// (0, 1): without a plan by then it gives way to the fixed-chain phase.
    pub feasibility_share: f64,
    /// Number of fixed-chain solves run side by side with seeds `seed, seed + 1, …` (staged only;
    /// ≥ 1; see [`rccs_backends::portfolio`]): the phase ends with the first member's incumbent past the
    /// soft limit. 1 = one single-threaded solve.
    pub restricted_portfolio: usize,
    /// Solves side by side in strategy `horizon`'s split by visit schedule (the schedules are a
    /// work queue, [`rccs_backends::queue`]), ≥ 1. Default: the machine's cores
    /// (`std::thread::available_parallelism`).
    pub workers: usize,
    /// Share of the budget always left to the full phase (staged only), in [0, 1 − restricted_share]:
    /// the fixed-chain phase never runs past `time_limit · (1 − full_reserve)`.
    pub full_reserve: f64,
    /// Verifier options.
    pub verify: VerifyOptions,
    /// Solver log verbosity.
    pub verbosity: Verbosity,
    /// Branch-and-bound nodes the whole run may use (`--node-limit`): each phase's solver gets
    /// what the earlier phases left (a seed portfolio's members each get it), and once it is used
    /// up the run ends with [`StopReason::NodeLimit`](super::StopReason::NodeLimit). `None`
    /// (default): no limit. Backends without node limits refuse it
    /// ([`rccs_backends::BackendError::Unsupported`]).
    pub node_limit: Option<u64>,
    /// Bound in bytes on each solve's search memory ([`rccs_backends::SolveOptions::memory_limit`],
    /// `--memory-limit`; bnb only, others refuse it). `None` (default): no bound.
    pub memory_limit: Option<u64>,
    /// The largest model the run may build (`--model-limit`): a scenario whose full model would
    /// be larger is refused before it is built
    /// ([`formulate_within`](rccs_model::formulation::FamilySet::formulate_within),
    /// [`FormulationError::TooLarge`]).
    pub model_limit: ModelSizeLimit,
    /// Write every model handed to a backend (each phase's, each receding window's, each item of
    /// the horizon decomposition with its bounds applied) as free MPS into this directory, as
    /// `NNNN-<phase>[-window<K>|-item<K>].mps` numbered in the order the solves start, after the
    /// files already there (module `model_files`). MIP starts and cutoffs are not written.
    /// Default `None`.
    pub write_models: Option<std::path::PathBuf>,
}

/// The default [`PipelineOptions::workers`]: the machine's cores (1 when unknown).
pub fn default_workers() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
}

impl Default for PipelineOptions {
    fn default() -> Self {
        PipelineOptions {
            backend: BackendKind::default(),
            first_plan_backend: None,
            time_limit: Duration::from_secs(60),
            relative_gap: 1e-6,
            threads: 1,
            seed: 0,
            formulation: FormulationOptions::default(),
            decomposition: DecompositionEncodings::default(),
            strategy: Strategy::RecedingFirst,
            receding: RecedingOptions::default(),
            probe_max_binaries: 1000,
            probe_share: 0.02,
            probe_at_least: Duration::from_secs(1),
            restricted_share: 0.15,
            feasibility_share: 0.25,
            full_reserve: 0.1,
            restricted_portfolio: 1,
            workers: default_workers(),
            verify: VerifyOptions::default(),
            verbosity: Verbosity::Quiet,
            node_limit: None,
            memory_limit: None,
            model_limit: ModelSizeLimit::default(),
            write_models: None,
        }
    }
}

impl PipelineOptions {
    /// The backend of the first-plan phases: [`PipelineOptions::first_plan_backend`], else
    /// [`PipelineOptions::backend`].
    pub fn first_plan_kind(&self) -> BackendKind {
        self.first_plan_backend.unwrap_or(self.backend)
    }

    /// [`PipelineOptions::first_plan_backend`] when it is not [`PipelineOptions::backend`]: the
    /// case in which the first-plan phases run on a backend of their own.
    pub fn distinct_first_plan_backend(&self) -> Option<BackendKind> {
        self.first_plan_backend.filter(|k| *k != self.backend)
    }

    /// Whether the first-plan phases find their plan sooner with a zero objective: the trait of
    /// the first-plan backend when it is not the backend, else `backend_trait` (the trait of the
    /// backend the pipeline was handed).
    pub(super) fn first_plan_zero_objective_helps(&self, backend_trait: bool) -> bool {
        self.distinct_first_plan_backend()
            .map_or(backend_trait, |kind| {
                kind.backend().zero_objective_speeds_feasibility()
            })
    }

    /// These options with the first-plan backend as the backend (for a first-plan phase).
    pub(super) fn for_first_plan(&self) -> PipelineOptions {
        PipelineOptions {
            backend: self.first_plan_kind(),
            ..self.clone()
        }
    }

    /// Checks the shares, the reserve and the portfolio size; the error names the option.
    ///
    /// ```
    /// use rccs::pipeline::{PipelineError, PipelineOptions};
    /// assert!(PipelineOptions::default().validate().is_ok());
    /// let bad = PipelineOptions { probe_share: 1.0, ..PipelineOptions::default() };
    /// let Err(PipelineError::Options(message)) = bad.validate() else { panic!() };
    /// assert!(message.contains("probe_share"));
    /// ```
    pub fn validate(&self) -> Result<(), PipelineError> {
        for (name, value) in [
            ("restricted_share", self.restricted_share),
            ("probe_share", self.probe_share),
            ("feasibility_share", self.feasibility_share),
        ] {
            check_share(value).map_err(|e| PipelineError::Options(format!("{name} {e}")))?;
        }
        self.receding.validate().map_err(PipelineError::Options)?;
        if self.workers == 0 {
            return Err(PipelineError::Options(
                "workers must be at least 1".to_string(),
            ));
        }
        if self.restricted_portfolio == 0 {
            return Err(PipelineError::Options(
                "restricted_portfolio must be at least 1".to_string(),
            ));
        }
        if !(self.full_reserve >= 0.0 && self.full_reserve <= 1.0 - self.restricted_share) {
            return Err(PipelineError::Options(format!(
                "full_reserve must lie in [0, 1 − restricted_share] = [0, {}], got {}",
                1.0 - self.restricted_share,
                self.full_reserve
            )));
        }
        Ok(())
    }
}

/// Checks a share of the time limit: it must lie in the open interval (0, 1). Every place that
/// takes a share (these options, `rccs plan`'s flags, experiment files) checks it with this; the
/// caller names the option.
///
/// ```
/// use rccs::pipeline::check_share;
/// assert!(check_share(0.15).is_ok());
/// assert_eq!(check_share(1.0).unwrap_err().to_string(), "must lie in (0, 1), got 1");
/// assert!(check_share(f64::NAN).is_err());
/// ```
pub fn check_share(value: f64) -> Result<(), ShareError> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(ShareError(value))
    }
}

/// A share of the time limit outside (0, 1).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("must lie in (0, 1), got {0}")]
pub struct ShareError(pub f64);

/// Failures of the pipeline (not outcomes: infeasibility and limits are statuses).
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// The scenario cannot be formulated with these options.
    #[error(transparent)]
    Formulation(#[from] FormulationError),
    /// A backend failed.
    #[error(transparent)]
    Backend(#[from] BackendError),
    /// Invalid pipeline options.
    #[error("invalid pipeline options: {0}")]
    Options(String),
    /// A model file of [`PipelineOptions::write_models`] could not be written.
    #[error("cannot write the model file {path}: {message}")]
    WriteModel {
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strategies_round_trip_through_their_names() {
        for s in Strategy::ALL {
            assert_eq!(s.as_str().parse::<Strategy>(), Ok(s));
            assert_eq!(s.to_string(), s.as_str());
        }
    }

    #[test]
    fn invalid_options_name_the_option() {
        let message = |o: PipelineOptions| match o.validate() {
            Err(PipelineError::Options(m)) => m,
            other => panic!("{other:?}"),
        };
        let d = PipelineOptions::default;
        assert!(message(PipelineOptions {
            restricted_share: 0.0,
            ..d()
        })
        .contains("restricted_share"));
        assert!(message(PipelineOptions {
            feasibility_share: f64::NAN,
            ..d()
        })
        .contains("feasibility_share"));
        assert!(message(PipelineOptions {
            restricted_portfolio: 0,
            ..d()
        })
        .contains("restricted_portfolio"));
        assert!(message(PipelineOptions {
            full_reserve: 0.9,
            ..d()
        })
        .contains("full_reserve"));
        assert!(message(PipelineOptions {
            full_reserve: -0.1,
            ..d()
        })
        .contains("full_reserve"));
    }
}
