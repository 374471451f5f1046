//! Experiments: the TOML file format, its validation (errors name the field), and the expanded run list.
//!
//! An experiment is a list of run groups; each group is the cross product scenarios × backends ×
//! formulations × variants, with one time limit, repeated `repetitions` times:
//!
//! ```toml
//! name = "quick"
//! description = "small scenarios, short limits"
//! repetitions = 3            # default 3 (a group may override)
//! threads = 1                # solver threads per run (default 1)
//! seed = 0                   # solver seed (default 0)
//! seed_per_repetition = false  # true: repetition r uses seed + r - 1 (default false: same seed)
//! relative_gap = 1e-6        # gap at which a run stops (default 1e-6)
//! restricted_share = 0.15    # staged: the fixed-chain phase stops after this share once it has a plan
//! feasibility_share = 0.25   # feasibility_first: the feasibility phase's most share of the budget
//! probe_share = 0.02         # probe_first: the full model's share without a plan before the phases
//! full_reserve = 0.1         # staged: share of the budget always left to the full phase
//! restricted_portfolio = 1   # staged: fixed-chain solves side by side (default 1)
//! first_plan_backend = "highs"  # the first-plan phases' backend (default: each run's backend)
//! missing_backends = "error" # a named backend this build lacks: "error" (default) or "skip"
//! decomposition = "tight"    # horizon decomposition's encodings: "tight" (default) or "requested"
//!
//! [formulations]             # named formulation options; `default` is always defined
//! paper_facing = { no_facing = "paper" }
//!
//! [[runs]]
//! scenarios = ["../../scenarios/no_relay.toml"]   # relative to the experiment file
//! backends = ["all"]                               # names, or "all" = every compiled-in backend
//! variants = ["plain", "staged"]                   # plain, staged, feasibility_first, probe_first; default ["probe_first"]
//! formulations = ["default"]                       # default ["default"]
//! time_limit_s = 10
//! repetitions = 1                                  # optional override
//! ```
//!
//! Generated missions (`rccs generate`, [`rccs::scenario::generate`]) are a second source of
//! cases: each `[[generated]]` group is the cross product of its lists of relays, targets,
//! obstacles, horizons and seeds, one generated scenario per point, run like a `[[runs]]` group
//! (its groups are numbered after the `[[runs]]` groups):
//!
//! ```toml
//! [[generated]]
//! relays = [0, 2, 4]         # R values
//! targets = [1, 3]           # M values
//! obstacles = [0, 4]         # O values (default [0])
//! max_horizon = [8, 16]      # N̄ values (default []: the generator chooses N̄ from the tour)
//! seeds = [1, 2, 3]          # one mission per seed at every point
//! region = "6x4"             # optional; default: 4 + 0.75 R by 3 + 0.5 R metres
//! refused = "skip"           # a point the generator refuses: "skip" (default, listed) or "error"
//! backends = ["highs"]
//! variants = ["plain", "probe_first"]   # any strategy the pipeline knows
//! time_limit_s = 10
//! ```
//!
//! [`Experiment::from_toml_str`] parses (unknown keys are errors), [`Experiment::resolve`] checks
//! every value, loads every scenario and expands the runs into an [`ExperimentPlan`]. Runs are
//! ordered repetition-major (every cell once, then every cell again, ...) so that slow drifts of
//! the machine hit every backend alike.

use rccs::backends::{registry, BackendKind};
use rccs::formulation::FormulationOptions;
use rccs::model::toml_error::locate;
use rccs::pipeline::{check_share, DecompositionEncodings, PipelineOptions, Strategy};
use rccs::scenario::generate::{generate, GenerateSpec, RegionSize};
use rccs::scenario::{Scenario, ScenarioError};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The name of the formulation that is always defined ([`FormulationOptions::default`]).
pub const DEFAULT_FORMULATION: &str = "default";

fn default_repetitions() -> usize {
    3
}
fn default_threads() -> usize {
    1
}
fn default_gap() -> f64 {
    1e-6
}
fn default_share() -> f64 {
    PipelineOptions::default().restricted_share
}
fn default_feasibility_share() -> f64 {
    PipelineOptions::default().feasibility_share
}
fn default_probe_share() -> f64 {
    PipelineOptions::default().probe_share
}
fn default_portfolio() -> usize {
    PipelineOptions::default().restricted_portfolio
}
fn default_reserve() -> f64 {
    PipelineOptions::default().full_reserve
}
fn default_variants() -> Vec<Strategy> {
    vec![Strategy::default()]
}
fn default_formulation_names() -> Vec<String> {
    vec![DEFAULT_FORMULATION.to_string()]
}

/// An experiment file (see the [module docs](self) for the format).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Name; also the default output directory `bench-out/<name>/`.
    pub name: String,
    /// Free text, copied into the summary.
    #[serde(default)]
    pub description: String,
    /// Repetitions of every run (a group may override). Default 3.
    #[serde(default = "default_repetitions")]
    pub repetitions: usize,
    /// Solver threads per run. Default 1.
    #[serde(default = "default_threads")]
    pub threads: usize,
    /// Solver seed. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Whether repetition `r` uses `seed + r − 1` (measuring seed variance) instead of the same
    /// seed (measuring timing noise). Default false.
    #[serde(default)]
    pub seed_per_repetition: bool,
    /// Relative gap at which a run stops. Default `1e-6`.
    #[serde(default = "default_gap")]
    pub relative_gap: f64,
    /// Staged pipeline: share of the budget after which the fixed-chain phase stops once it has an
    /// incumbent, in (0, 1). Default: the pipeline's (0.15).
    #[serde(default = "default_share")]
    pub restricted_share: f64,
    /// `feasibility_first` pipeline: share of the budget the feasibility phase may use at most, in
    /// (0, 1). Default: the pipeline's (0.25).
    #[serde(default = "default_feasibility_share")]
    pub feasibility_share: f64,
    /// `probe_first` pipeline: share of the budget the full model may run without a plan before
    /// the restricted phases take over, in (0, 1) (at least the pipeline's `probe_at_least`, 1 s).
    /// Default: the pipeline's (0.02).
    #[serde(default = "default_probe_share")]
    pub probe_share: f64,
    /// Staged pipeline: fixed-chain solves run side by side (seeds `seed, seed + 1, …`), ≥ 1.
    /// Default: the pipeline's (1). More than 1 uses more cores than `threads` says.
    #[serde(default = "default_portfolio")]
    pub restricted_portfolio: usize,
    /// The backend of every run's first-plan phases (the pipeline's `first_plan_backend`: the
    /// zero-objective fixed-chain model, the first-plan race's side), a name this build has; its
    /// plan is the MIP start of the run's own backend. Default: each run's backend.
    #[serde(default)]
    pub first_plan_backend: Option<String>,
    /// Staged pipeline: share of the budget always left to the full phase, in
    /// [0, 1 − restricted_share]. Default: the pipeline's (0.1).
    #[serde(default = "default_reserve")]
    pub full_reserve: f64,
    /// The encodings of the horizon decomposition's models (strategies `horizon` and
    /// `receding_first`): `tight` (default, the pipeline's) or `requested` (each run's named
    /// formulation as it is).
    #[serde(default)]
    pub decomposition: DecompositionEncodings,
    /// What to do with a backend the experiment names that is not compiled in: `error` (default)
    /// or `skip` (the summary lists the skipped backends).
    #[serde(default)]
    pub missing_backends: MissingBackends,
    /// Named formulation options; `default` is [`FormulationOptions::default`] unless redefined.
    #[serde(default)]
    pub formulations: BTreeMap<String, FormulationOptions>,
    /// The run groups of scenario files.
    #[serde(default)]
    pub runs: Vec<RunGroup>,
    /// The run groups of generated missions (`[[generated]]`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub generated: Vec<GeneratedGroup>,
}

/// What to do with a point of a `[[generated]]` group that the generator refuses (a region too
/// small for the robots, a horizon too short for the targets, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RefusedPoints {
    /// Leave it out (listed in [`ExperimentPlan::refused_points`]).
    #[default]
    Skip,
    /// Refuse the experiment with the generator's message.
    Error,
}

fn default_obstacles() -> Vec<usize> {
    vec![0]
}

/// A `[[generated]]` group: generated missions, the cross product of its lists (one mission per
/// relays × targets × obstacles × horizon × seed), each run on every backend × variant ×
/// formulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneratedGroup {
    /// Relay counts R.
    pub relays: Vec<usize>,
    /// Target counts M.
    pub targets: Vec<usize>,
    /// Obstacle counts O. Default `[0]`.
    #[serde(default = "default_obstacles")]
    pub obstacles: Vec<usize>,
    /// Horizons N̄; empty (the default): the generator chooses N̄ from the leader's tour.
    #[serde(default)]
    pub max_horizon: Vec<usize>,
    /// Generator seeds: one mission per seed at every point.
    pub seeds: Vec<u64>,
    /// The region of every mission; default [`default_region`] of the point's relays.
    #[serde(default)]
    pub region: Option<RegionSize>,
    /// What to do with a point the generator refuses. Default `skip`.
    #[serde(default)]
    pub refused: RefusedPoints,
    /// Backend names or `all`, as in `[[runs]]`.
    pub backends: Vec<String>,
    /// Pipeline strategies, as in `[[runs]]`. Default `["probe_first"]`.
    #[serde(default = "default_variants")]
    pub variants: Vec<Strategy>,
    /// Formulation names, as in `[[runs]]`. Default `["default"]`.
    #[serde(default = "default_formulation_names")]
    pub formulations: Vec<String>,
    /// Wall-clock limit of every run of the group, in seconds.
    pub time_limit_s: f64,
    /// Overrides the experiment's repetitions.
    #[serde(default)]
    pub repetitions: Option<usize>,
}

/// The region of a generated mission with `relays` relays when the group names none:
/// (4 + 0.75 R) × (3 + 0.5 R) metres, room for the chain to unfold.
pub fn default_region(relays: usize) -> RegionSize {
    RegionSize {
        width: 4.0 + 0.75 * relays as f64,
        height: 3.0 + 0.5 * relays as f64,
    }
}

impl GeneratedGroup {
    /// The generator specs of the group, in the order relays, targets, obstacles, horizon, seed
    /// (the last varies fastest).
    pub fn specs(&self) -> Vec<GenerateSpec> {
        let horizons: Vec<Option<usize>> = if self.max_horizon.is_empty() {
            vec![None]
        } else {
            self.max_horizon.iter().map(|&n| Some(n)).collect()
        };
        let mut out = Vec::new();
        for &relays in &self.relays {
            for &targets in &self.targets {
                for &obstacles in &self.obstacles {
                    for &max_horizon in &horizons {
                        for &seed in &self.seeds {
                            out.push(GenerateSpec {
                                relays,
                                targets,
                                obstacles,
                                region: self.region.unwrap_or_else(|| default_region(relays)),
                                seed,
                                max_horizon,
                            });
                        }
                    }
                }
            }
        }
        out
    }

    /// The group as a `[[runs]]` group without scenario files (its scenarios are generated).
    fn as_run_group(&self) -> RunGroup {
        RunGroup {
            scenarios: Vec::new(),
            backends: self.backends.clone(),
            variants: self.variants.clone(),
            formulations: self.formulations.clone(),
            time_limit_s: self.time_limit_s,
            repetitions: self.repetitions,
        }
    }
}

/// What to do with a known backend that is not compiled into this build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MissingBackends {
    /// Refuse the experiment, listing the compiled-in backends.
    #[default]
    Error,
    /// Leave the backend's runs out (recorded in [`ExperimentPlan::skipped_backends`]).
    Skip,
}

/// One block of runs: the cross product of its lists, with one time limit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunGroup {
    /// Scenario files, relative to the experiment file's directory.
    pub scenarios: Vec<PathBuf>,
    /// Backend names (`highs`, `cbc`, `microlp`, `bnb`) or `all` (every compiled-in backend).
    pub backends: Vec<String>,
    /// Pipeline variants (`plain`, `staged`, `feasibility_first`, `probe_first`). Default `["probe_first"]`
    /// (the pipeline's default strategy).
    #[serde(default = "default_variants")]
    pub variants: Vec<Strategy>,
    /// Names of formulations (keys of the experiment's `formulations`). Default `["default"]`.
    #[serde(default = "default_formulation_names")]
    pub formulations: Vec<String>,
    /// Wall-clock limit of every run of the group, in seconds.
    pub time_limit_s: f64,
    /// Overrides the experiment's repetitions.
    #[serde(default)]
    pub repetitions: Option<usize>,
}

/// Errors of reading and validating an experiment; each names the file and the field.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// The experiment file could not be read.
    #[error("{}: cannot read experiment file: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// Not TOML, or not the shape of an experiment (unknown key, wrong type, missing key).
    #[error("{origin}{}: TOML error{}: {message}", at(*line, *column), in_field(field.as_deref()))]
    Parse {
        /// The file (or label).
        origin: String,
        /// 1-based line, when known.
        line: Option<usize>,
        /// 1-based column, when known.
        column: Option<usize>,
        /// Dotted path of the offending key, when it can be located.
        field: Option<String>,
        /// The parser's message.
        message: String,
    },
    /// A value the runner cannot accept.
    #[error("{origin}: invalid `{field}`: {message}")]
    Invalid {
        /// The file (or label).
        origin: String,
        /// Dotted path with indices, e.g. `runs[1].time_limit_s`.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A backend that is not compiled into this build (or does not exist).
    #[error("{origin}: invalid `{field}`: {message}; this build has: {}", available.join(", "))]
    Backend {
        /// The file (or label).
        origin: String,
        /// Dotted path, e.g. `runs[0].backends[1]`.
        field: String,
        /// Why it is refused.
        message: String,
        /// The compiled-in backends.
        available: Vec<&'static str>,
    },
    /// A scenario file that does not load.
    #[error("{origin}: invalid `{field}`: {source}")]
    Scenario {
        /// The file (or label).
        origin: String,
        /// Dotted path, e.g. `runs[0].scenarios[2]`.
        field: String,
        /// The scenario's own error (with its file, line and field).
        #[source]
        source: Box<ScenarioError>,
    },
}

impl ExperimentError {
    /// The dotted path of the offending field, when the error has one.
    pub fn field(&self) -> Option<&str> {
        match self {
            ExperimentError::Io { .. } => None,
            ExperimentError::Parse { field, .. } => field.as_deref(),
            ExperimentError::Invalid { field, .. }
            | ExperimentError::Backend { field, .. }
            | ExperimentError::Scenario { field, .. } => Some(field),
        }
    }
}

fn at(line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!(":{l}:{c}"),
        (Some(l), None) => format!(":{l}"),
        _ => String::new(),
    }
}

fn in_field(field: Option<&str>) -> String {
    field.map(|f| format!(" in `{f}`")).unwrap_or_default()
}

/// One run of an expanded experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    /// Index in the run list (0-based, execution order).
    pub id: usize,
    /// Index of the group (`runs[group]`) it comes from.
    pub group: usize,
    /// Repetition, 1-based.
    pub repetition: usize,
    /// Index into [`ExperimentPlan::scenarios`].
    pub scenario_index: usize,
    /// The scenario's name.
    pub scenario: String,
    /// The formulation's name (a key of the experiment's `formulations`).
    pub formulation: String,
    /// The formulation options.
    pub formulation_options: FormulationOptions,
    /// The backend's name ([`BackendKind::as_str`]).
    pub backend: String,
    /// The pipeline variant.
    pub variant: Strategy,
    /// The run's time limit in seconds.
    pub time_limit_s: f64,
    /// Solver seed of this run.
    pub seed: u64,
}

impl RunSpec {
    /// The backend to run (the name was checked against the compiled-in backends).
    pub fn backend_kind(&self) -> Option<BackendKind> {
        self.backend.parse().ok()
    }

    /// A one-line label, e.g. `no-relay highs staged default #1`.
    pub fn label(&self) -> String {
        format!(
            "{} {} {} {} #{}",
            self.scenario,
            self.backend,
            strategy_name(self.variant),
            self.formulation,
            self.repetition
        )
    }
}

/// The variant's name (`plain`, `staged`, `feasibility_first`, `probe_first`: [`Strategy::as_str`]).
pub fn strategy_name(s: Strategy) -> &'static str {
    s.as_str()
}

/// A scenario of an experiment, loaded and validated.
#[derive(Debug, Clone)]
pub struct LoadedScenario {
    /// The path as written in the experiment file.
    pub file: PathBuf,
    /// The resolved path that was read.
    pub path: PathBuf,
    /// The scenario.
    pub scenario: Scenario,
}

/// A validated experiment with its scenarios loaded and its runs expanded.
#[derive(Debug, Clone)]
pub struct ExperimentPlan {
    /// The experiment as parsed (with `default` added to `formulations`).
    pub experiment: Experiment,
    /// Where the experiment came from (a path or a label).
    pub origin: String,
    /// Every distinct scenario, in first-use order.
    pub scenarios: Vec<LoadedScenario>,
    /// Every run, in execution order.
    pub runs: Vec<RunSpec>,
    /// Backends named by the experiment but not compiled in, left out (`missing_backends = "skip"`).
    pub skipped_backends: Vec<String>,
    /// Points of `[[generated]]` groups the generator refused, left out (`refused = "skip"`): the
    /// `rccs generate` command line and the generator's message.
    pub refused_points: Vec<String>,
}

impl ExperimentPlan {
    /// The sum of all time limits: an upper bound on solver time (formulation, verification and
    /// chart drawing come on top).
    pub fn total_time_limit(&self) -> Duration {
        Duration::from_secs_f64(self.runs.iter().map(|r| r.time_limit_s).sum())
    }

    /// The distinct backends of the experiment, in [`BackendKind::ALL`] order.
    pub fn backends(&self) -> Vec<BackendKind> {
        BackendKind::ALL
            .iter()
            .copied()
            .filter(|k| self.runs.iter().any(|r| r.backend == k.as_str()))
            .collect()
    }
}

impl Experiment {
    /// Parses experiment TOML; `origin` labels errors. Unknown keys are errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Experiment, ExperimentError> {
        toml::from_str::<Experiment>(text).map_err(|e| parse_error(&e, text, origin))
    }

    /// Reads and parses an experiment file; a file over [`rccs::files::limits::EXPERIMENT`] is
    /// refused before it is read.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Experiment, ExperimentError> {
        let path = path.as_ref();
        let text = rccs::files::read_to_string_capped(path, rccs::files::limits::EXPERIMENT)
            .map_err(|source| ExperimentError::Io {
                path: path.to_path_buf(),
                source,
            })?;
        Experiment::from_toml_str(&text, &path.display().to_string())
    }

    /// Reads, validates and expands an experiment file; scenario paths are relative to its directory.
    pub fn load(path: impl AsRef<Path>) -> Result<ExperimentPlan, ExperimentError> {
        let path = path.as_ref();
        let experiment = Experiment::from_file(path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        experiment.resolve(base, &path.display().to_string())
    }

    /// Checks every value, loads the scenarios (paths relative to `base_dir`) and expands the runs.
    ///
    /// In this order: the experiment-wide settings, the formulations (with `default` added), each
    /// `[[runs]]` group (its limits and lists, backends, formulation names, variants, scenarios,
    /// and its cells, each at most once in the experiment), and finally the run list, repetition
    /// by repetition. The first failure is the error.
    pub fn resolve(
        &self,
        base_dir: &Path,
        origin: &str,
    ) -> Result<ExperimentPlan, ExperimentError> {
        let fail = Fail { origin };
        self.check_settings(&fail)?;
        let experiment = self.with_formulations(&fail)?;
        let mut resolver = Resolver::new(&experiment, base_dir, fail);
        for (g, group) in experiment.runs.iter().enumerate() {
            resolver.add_group(g, group)?;
        }
        for (i, group) in experiment.generated.iter().enumerate() {
            resolver.add_generated(experiment.runs.len() + i, i, group)?;
        }
        let Resolver {
            scenarios,
            cells,
            skipped,
            refused,
            ..
        } = resolver;
        if cells.is_empty() {
            return Err(ExperimentError::Backend {
                origin: origin.to_string(),
                field: "runs".into(),
                message: format!(
                    "no run left: every backend it names is missing from this build (skipped: {})",
                    skipped.join(", ")
                ),
                available: compiled_backends(),
            });
        }
        let runs = expand_runs(&experiment, &scenarios, &cells);
        Ok(ExperimentPlan {
            experiment,
            origin: origin.to_string(),
            scenarios,
            runs,
            skipped_backends: skipped,
            refused_points: refused,
        })
    }

    /// The experiment-wide settings: name, repetitions, threads, gap, shares, portfolio, reserve.
    fn check_settings(&self, fail: &Fail<'_>) -> Result<(), ExperimentError> {
        if self.name.trim().is_empty() {
            return Err(fail.invalid("name", "must not be empty"));
        }
        if self.repetitions == 0 {
            return Err(fail.invalid("repetitions", "must be at least 1"));
        }
        if self.threads == 0 {
            return Err(fail.invalid("threads", "must be at least 1"));
        }
        if !(self.relative_gap.is_finite() && self.relative_gap >= 0.0) {
            return Err(fail.invalid(
                "relative_gap",
                format!("must be a finite number >= 0, got {}", self.relative_gap),
            ));
        }
        for (name, value) in [
            ("restricted_share", self.restricted_share),
            ("feasibility_share", self.feasibility_share),
            ("probe_share", self.probe_share),
        ] {
            check_share(value).map_err(|e| fail.invalid(name, e.to_string()))?;
        }
        if self.restricted_portfolio == 0 {
            return Err(fail.invalid("restricted_portfolio", "must be at least 1"));
        }
        if let Some(name) = &self.first_plan_backend {
            name.parse::<BackendKind>()
                .map_err(|e| fail.invalid("first_plan_backend", e.to_string()))?;
        }
        if !(self.full_reserve >= 0.0 && self.full_reserve <= 1.0 - self.restricted_share) {
            return Err(fail.invalid(
                "full_reserve",
                format!(
                    "must lie in [0, 1 − restricted_share] = [0, {}], got {}",
                    1.0 - self.restricted_share,
                    self.full_reserve
                ),
            ));
        }
        Ok(())
    }

    /// A copy with `default` added to the formulations, each of them valid, and at least one run
    /// group.
    fn with_formulations(&self, fail: &Fail<'_>) -> Result<Experiment, ExperimentError> {
        let mut experiment = self.clone();
        experiment
            .formulations
            .entry(DEFAULT_FORMULATION.to_string())
            .or_default();
        for (name, f) in &experiment.formulations {
            if name.trim().is_empty() {
                return Err(fail.invalid("formulations", "a formulation name is empty"));
            }
            f.validate()
                .map_err(|e| fail.invalid(&format!("formulations.{name}"), e.to_string()))?;
        }
        if experiment.runs.is_empty() && experiment.generated.is_empty() {
            return Err(fail.invalid("runs", "needs at least one [[runs]] or [[generated]] group"));
        }
        Ok(experiment)
    }
}

/// Builds the errors of one experiment file.
struct Fail<'a> {
    origin: &'a str,
}

impl Fail<'_> {
    fn invalid(&self, field: &str, message: impl Into<String>) -> ExperimentError {
        ExperimentError::Invalid {
            origin: self.origin.to_string(),
            field: field.to_string(),
            message: message.into(),
        }
    }
}

/// The names of the backends compiled into this build.
fn compiled_backends() -> Vec<&'static str> {
    BackendKind::ALL.iter().map(|k| k.as_str()).collect()
}

/// One cell of the cross product (before repetition).
struct Cell {
    group: usize,
    scenario: usize,
    backend: BackendKind,
    variant: Strategy,
    formulation: String,
    time_limit_s: f64,
    repetitions: usize,
}

/// The state of resolving the run groups one after the other: the scenarios loaded so far (each
/// file once), the cells, the skipped backends.
struct Resolver<'e> {
    experiment: &'e Experiment,
    base_dir: &'e Path,
    fail: Fail<'e>,
    scenarios: Vec<LoadedScenario>,
    scenario_by_path: HashMap<PathBuf, usize>,
    cells: Vec<Cell>,
    skipped: Vec<String>,
    refused: Vec<String>,
    /// Each (scenario, backend, variant, formulation) and the group that has it.
    seen: HashMap<(usize, &'static str, &'static str, String, u64), usize>,
}

impl<'e> Resolver<'e> {
    fn new(experiment: &'e Experiment, base_dir: &'e Path, fail: Fail<'e>) -> Resolver<'e> {
        Resolver {
            experiment,
            base_dir,
            fail,
            scenarios: Vec::new(),
            scenario_by_path: HashMap::new(),
            cells: Vec::new(),
            skipped: Vec::new(),
            refused: Vec::new(),
            seen: HashMap::new(),
        }
    }

    /// Checks group `g` and adds its cells.
    fn add_group(&mut self, g: usize, group: &RunGroup) -> Result<(), ExperimentError> {
        let field = |f: &str| format!("runs[{g}].{f}");
        if group.scenarios.is_empty() {
            return Err(self.fail.invalid(&field("scenarios"), "must not be empty"));
        }
        let (repetitions, backends) = self.check_group(group, &field)?;
        let scenarios = self.group_scenarios(group, &field)?;
        self.add_cells(g, group, repetitions, &backends, &scenarios)
    }

    /// Checks `[[generated]]` group `i` (run group `g`), generates its missions and adds its
    /// cells.
    fn add_generated(
        &mut self,
        g: usize,
        i: usize,
        generated: &GeneratedGroup,
    ) -> Result<(), ExperimentError> {
        let field = |f: &str| format!("generated[{i}].{f}");
        for (name, empty) in [
            ("relays", generated.relays.is_empty()),
            ("targets", generated.targets.is_empty()),
            ("obstacles", generated.obstacles.is_empty()),
            ("seeds", generated.seeds.is_empty()),
        ] {
            if empty {
                return Err(self.fail.invalid(&field(name), "must not be empty"));
            }
        }
        let group = generated.as_run_group();
        let (repetitions, backends) = self.check_group(&group, &field)?;
        let mut scenarios = Vec::new();
        for spec in generated.specs() {
            let made = match generate(&spec) {
                Ok(made) => made,
                Err(e) if e.parameter().is_some() && generated.refused == RefusedPoints::Skip => {
                    self.refused.push(format!("{}: {e}", spec.command_line()));
                    continue;
                }
                Err(e) => {
                    let key = e.parameter().map_or("seeds", |p| p.key());
                    return Err(self.fail.invalid(
                        &field(key),
                        format!("`{}` is refused: {e}", spec.command_line()),
                    ));
                }
            };
            let file = PathBuf::from(format!("generated/{}.toml", made.scenario.name));
            scenarios.push(self.add_scenario(
                file.clone(),
                file,
                made.scenario,
                &field("seeds"),
            )?);
        }
        if scenarios.is_empty() {
            return Err(self.fail.invalid(
                &format!("generated[{i}]"),
                "the generator refused every point of the group (see the refusals with `rccs generate`)",
            ));
        }
        self.add_cells(g, &group, repetitions, &backends, &scenarios)
    }

    /// The checks every group gets: limit, repetitions (returned), lists, backends (returned),
    /// formulation names, variants.
    fn check_group(
        &mut self,
        group: &RunGroup,
        field: &dyn Fn(&str) -> String,
    ) -> Result<(usize, Vec<BackendKind>), ExperimentError> {
        let repetitions = self.check_group_shape(group, field)?;
        let backends = self.group_backends(group, field)?;
        self.check_formulation_names(group, field)?;
        check_variants(group, field, &self.fail)?;
        Ok((repetitions, backends))
    }

    /// Adds the cells of group `g` over `scenarios`.
    fn add_cells(
        &mut self,
        g: usize,
        group: &RunGroup,
        repetitions: usize,
        backends: &[BackendKind],
        scenarios: &[usize],
    ) -> Result<(), ExperimentError> {
        for &scenario in scenarios {
            for formulation in &group.formulations {
                for &variant in &group.variants {
                    for &backend in backends {
                        self.add_cell(Cell {
                            group: g,
                            scenario,
                            backend,
                            variant,
                            formulation: formulation.clone(),
                            time_limit_s: group.time_limit_s,
                            repetitions,
                        })?;
                    }
                }
            }
        }
        Ok(())
    }

    /// The time limit, the repetitions (returned) and the lists of a group.
    fn check_group_shape(
        &self,
        group: &RunGroup,
        field: &dyn Fn(&str) -> String,
    ) -> Result<usize, ExperimentError> {
        if !(group.time_limit_s.is_finite() && group.time_limit_s > 0.0) {
            return Err(self.fail.invalid(
                &field("time_limit_s"),
                format!(
                    "must be a positive number of seconds, got {}",
                    group.time_limit_s
                ),
            ));
        }
        let repetitions = group.repetitions.unwrap_or(self.experiment.repetitions);
        if repetitions == 0 {
            return Err(self
                .fail
                .invalid(&field("repetitions"), "must be at least 1"));
        }
        for (name, list_empty) in [
            ("backends", group.backends.is_empty()),
            ("variants", group.variants.is_empty()),
            ("formulations", group.formulations.is_empty()),
        ] {
            if list_empty {
                return Err(self.fail.invalid(&field(name), "must not be empty"));
            }
        }
        Ok(repetitions)
    }

    /// The group's backends (`all` expanded, duplicates dropped); a known backend this build
    /// lacks is skipped or refused as `missing_backends` says.
    fn group_backends(
        &mut self,
        group: &RunGroup,
        field: &dyn Fn(&str) -> String,
    ) -> Result<Vec<BackendKind>, ExperimentError> {
        let mut kinds: Vec<BackendKind> = Vec::new();
        for (b, name) in group.backends.iter().enumerate() {
            let wanted = name.trim().to_ascii_lowercase();
            let found: Vec<BackendKind> = if wanted == "all" {
                BackendKind::ALL.to_vec()
            } else if let Ok(k) = wanted.parse::<BackendKind>() {
                vec![k]
            } else {
                // Registered but not compiled in (the registry lists every backend).
                let known = registry::find(&wanted);
                if known.is_some() && self.experiment.missing_backends == MissingBackends::Skip {
                    if !self.skipped.contains(&wanted) {
                        self.skipped.push(wanted);
                    }
                    continue;
                }
                let message = match known {
                    Some(info) => format!(
                        "backend '{}' is not compiled into this build (build rccs-bench with `--features {}`)",
                        info.name, info.feature
                    ),
                    None => {
                        let names: Vec<&str> = registry::BACKENDS.iter().map(|b| b.name).collect();
                        format!(
                            "unknown backend '{name}' (known: {}, or all)",
                            names.join(", ")
                        )
                    }
                };
                return Err(ExperimentError::Backend {
                    origin: self.fail.origin.to_string(),
                    field: field(&format!("backends[{b}]")),
                    message,
                    available: compiled_backends(),
                });
            };
            for k in found {
                if !kinds.contains(&k) {
                    kinds.push(k);
                }
            }
        }
        Ok(kinds)
    }

    /// Every formulation the group names is defined.
    fn check_formulation_names(
        &self,
        group: &RunGroup,
        field: &dyn Fn(&str) -> String,
    ) -> Result<(), ExperimentError> {
        let defined = &self.experiment.formulations;
        for (f, name) in group.formulations.iter().enumerate() {
            if !defined.contains_key(name) {
                let known: Vec<&str> = defined.keys().map(|s| s.as_str()).collect();
                return Err(self.fail.invalid(
                    &field(&format!("formulations[{f}]")),
                    format!(
                        "no formulation named '{name}' (defined: {}; add it under [formulations])",
                        known.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The indices of the group's scenarios, loading each file the first time it is named.
    fn group_scenarios(
        &mut self,
        group: &RunGroup,
        field: &dyn Fn(&str) -> String,
    ) -> Result<Vec<usize>, ExperimentError> {
        let mut indices = Vec::new();
        for (s, file) in group.scenarios.iter().enumerate() {
            let entry = field(&format!("scenarios[{s}]"));
            let index = self.load_scenario(file, &entry)?;
            if indices.contains(&index) {
                return Err(self
                    .fail
                    .invalid(&entry, format!("{} is listed twice", file.display())));
            }
            indices.push(index);
        }
        Ok(indices)
    }

    /// The index of the scenario `file` (relative to the experiment's directory); a new file is
    /// loaded and must not reuse another scenario's name.
    fn load_scenario(&mut self, file: &Path, entry: &str) -> Result<usize, ExperimentError> {
        let path = if file.is_absolute() {
            file.to_path_buf()
        } else {
            self.base_dir.join(file)
        };
        if let Some(&i) = self.scenario_by_path.get(&path) {
            return Ok(i);
        }
        let scenario = Scenario::from_file(&path).map_err(|source| ExperimentError::Scenario {
            origin: self.fail.origin.to_string(),
            field: entry.to_string(),
            source: Box::new(source),
        })?;
        self.add_scenario(file.to_path_buf(), path, scenario, entry)
    }

    /// Adds a loaded scenario (its name must be new) and returns its index.
    fn add_scenario(
        &mut self,
        file: PathBuf,
        path: PathBuf,
        scenario: Scenario,
        entry: &str,
    ) -> Result<usize, ExperimentError> {
        if let Some(other) = self
            .scenarios
            .iter()
            .find(|l| l.scenario.name == scenario.name)
        {
            return Err(self.fail.invalid(
                entry,
                format!(
                    "{} has the scenario name '{}', like {}; names must be unique within an experiment",
                    path.display(),
                    scenario.name,
                    other.path.display()
                ),
            ));
        }
        self.scenarios.push(LoadedScenario {
            file,
            path: path.clone(),
            scenario,
        });
        let index = self.scenarios.len() - 1;
        self.scenario_by_path.insert(path, index);
        Ok(index)
    }

    /// Adds a cell, unless an earlier group has the same combination (the same time limit
    /// included: one combination may be run at several limits, in several groups).
    fn add_cell(&mut self, cell: Cell) -> Result<(), ExperimentError> {
        let key = (
            cell.scenario,
            cell.backend.as_str(),
            strategy_name(cell.variant),
            cell.formulation.clone(),
            cell.time_limit_s.to_bits(),
        );
        if let Some(&other) = self.seen.get(&key) {
            return Err(self.fail.invalid(
                &format!("runs[{}]", cell.group),
                format!(
                    "scenario '{}' × backend {} × variant {} × formulation {} at {} s is already in runs[{other}]; each combination may appear once per time limit",
                    self.scenarios[cell.scenario].scenario.name,
                    cell.backend.as_str(),
                    strategy_name(cell.variant),
                    cell.formulation,
                    cell.time_limit_s
                ),
            ));
        }
        self.seen.insert(key, cell.group);
        self.cells.push(cell);
        Ok(())
    }
}

/// A variant listed twice in a group is an error.
fn check_variants(
    group: &RunGroup,
    field: &dyn Fn(&str) -> String,
    fail: &Fail<'_>,
) -> Result<(), ExperimentError> {
    for (v, variant) in group.variants.iter().enumerate() {
        if group.variants[..v].contains(variant) {
            return Err(fail.invalid(
                &field(&format!("variants[{v}]")),
                format!("'{}' is listed twice", strategy_name(*variant)),
            ));
        }
    }
    Ok(())
}

/// The run list: every cell once per repetition, repetition-major (all cells once, then all
/// again, ...), each run with its seed (`seed + r − 1` with `seed_per_repetition`).
fn expand_runs(
    experiment: &Experiment,
    scenarios: &[LoadedScenario],
    cells: &[Cell],
) -> Vec<RunSpec> {
    let max_reps = cells.iter().map(|c| c.repetitions).max().unwrap_or(1);
    let mut runs = Vec::new();
    for rep in 1..=max_reps {
        for c in cells.iter().filter(|c| rep <= c.repetitions) {
            let seed = if experiment.seed_per_repetition {
                experiment.seed.wrapping_add(rep as u64 - 1)
            } else {
                experiment.seed
            };
            runs.push(RunSpec {
                id: runs.len(),
                group: c.group,
                repetition: rep,
                scenario_index: c.scenario,
                scenario: scenarios[c.scenario].scenario.name.clone(),
                formulation: c.formulation.clone(),
                formulation_options: experiment.formulations[&c.formulation],
                backend: c.backend.as_str().to_string(),
                variant: c.variant,
                time_limit_s: c.time_limit_s,
                seed,
            });
        }
    }
    runs
}

// ---------------------------------------------------------------------------------------------
// Parse errors with the field's path
// ---------------------------------------------------------------------------------------------

/// A TOML error of the experiment file, located by [`rccs::model::toml_error::locate`].
fn parse_error(e: &toml::de::Error, text: &str, origin: &str) -> ExperimentError {
    let at = locate(e, text);
    ExperimentError::Parse {
        origin: origin.to_string(),
        line: at.line,
        column: at.column,
        field: at.field,
        message: at.message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = r#"
name = "t"
[[runs]]
scenarios = ["no_relay.toml"]
backends = ["all"]
time_limit_s = 5
"#;

    fn scenarios_dir() -> PathBuf {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios"))
    }

    #[test]
    fn minimal_experiment_expands() {
        let e = Experiment::from_toml_str(OK, "t.toml").expect("parses");
        let plan = e.resolve(&scenarios_dir(), "t.toml").expect("valid");
        assert_eq!(plan.runs.len(), 3 * BackendKind::ALL.len());
        assert_eq!(plan.scenarios.len(), 1);
        // Repetition-major order.
        assert!(plan
            .runs
            .windows(2)
            .all(|w| w[0].repetition <= w[1].repetition));
        assert!(plan.runs.iter().all(|r| r.variant == Strategy::default()));
    }

    #[test]
    fn type_error_names_the_field() {
        let text = OK.replace("time_limit_s = 5", "time_limit_s = \"five\"");
        let err = Experiment::from_toml_str(&text, "t.toml").unwrap_err();
        assert_eq!(err.field(), Some("runs[0].time_limit_s"), "{err}");
        assert!(err.to_string().contains("runs[0].time_limit_s"), "{err}");
    }

    #[test]
    fn missing_key_names_the_field() {
        let text = OK.replace("time_limit_s = 5", "");
        let err = Experiment::from_toml_str(&text, "t.toml").unwrap_err();
        assert!(err.to_string().contains("time_limit_s"), "{err}");
    }
}
