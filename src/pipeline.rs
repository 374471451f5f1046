//! The plan pipeline: a quick restricted phase finds a verified plan, the full model improves it.
//!
//! [`run_pipeline`] validates nothing itself (it takes a validated [`Scenario`]); it formulates, solves,
//! decodes and **verifies** every plan a backend returns, so the outcome's plan is either verified or
//! reported as rejected.
//!
//! Strategies ([`Strategy`]):
//! - `plain`: one solve of the requested formulation for the whole time limit;
//! - `staged` (default): phase `fixed-chain` solves a restriction of the same model (the relays in file
//!   order at every step, heading transitions as adjacency, line of sight by obstacle faces only);
//!   its verified plan is encoded as a MIP start for phase `full`, the requested formulation, which
//!   improves it for the rest of the time. The restriction is a subset of the full model's plans
//!   (a segment that one face of an obstacle separates from it is separated by every safe or sampled
//!   encoding too), so its plan is a valid start and the full model's bound is the one reported.
//!
//! The fixed-chain phase's budget adapts: it stops once it has spent
//! [`PipelineOptions::restricted_share`] of the time limit **and** found an incumbent (or proved its
//! optimum); without an incumbent it goes on, up to [`PipelineOptions::full_reserve`] before the end,
//! because on the paper mission a first plan is what the full model cannot find on its own.
//!
//! Progress goes to a [`PipelineObserver`] (no-op by default): phase starts and every solver event,
//! with times measured from the start of the pipeline.

use crate::portfolio::solve_portfolio;
use rccs_backends::{
    relative_gap, BackendError, BackendKind, MipStart, SolveEvent, SolveObserver, SolveOptions,
    SolveReport, SolveStatus, Verbosity,
};
use rccs_model::formulation::{
    formulate, ChainMode, FormulationError, FormulationOptions, HeadingEncoding, LosEncoding,
};
use rccs_model::ir::ModelStatistics;
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, VerifyReport};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// How the pipeline spends its time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// One solve of the requested formulation.
    Plain,
    /// A fixed-chain phase, then the full model warm-started with its plan (default).
    #[default]
    Staged,
}

impl std::str::FromStr for Strategy {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "plain" => Ok(Strategy::Plain),
            "staged" => Ok(Strategy::Staged),
            other => Err(format!(
                "unknown strategy '{other}' (expected plain or staged)"
            )),
        }
    }
}

/// Options of [`run_pipeline`].
#[derive(Debug, Clone, PartialEq)]
pub struct PipelineOptions {
    /// The backend every phase uses.
    pub backend: BackendKind,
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
    /// Plain or staged.
    pub strategy: Strategy,
    /// Share of the budget after which the fixed-chain phase stops once it has an incumbent (staged
    /// only), in (0, 1).
    pub restricted_share: f64,
    /// Number of fixed-chain solves run side by side with seeds `seed, seed + 1, …` (staged only;
    /// ≥ 1; see [`crate::portfolio`]): the phase ends with the first member's incumbent past the
    /// soft limit. 1 = one single-threaded solve.
    pub restricted_portfolio: usize,
    /// Share of the budget always left to the full phase (staged only), in [0, 1 − restricted_share]:
    /// the fixed-chain phase never runs past `time_limit · (1 − full_reserve)`.
    pub full_reserve: f64,
    /// Verifier options.
    pub verify: VerifyOptions,
    /// Solver log verbosity.
    pub verbosity: Verbosity,
}

impl Default for PipelineOptions {
    fn default() -> Self {
        PipelineOptions {
            backend: BackendKind::default(),
            time_limit: Duration::from_secs(60),
            relative_gap: 1e-6,
            threads: 1,
            seed: 0,
            formulation: FormulationOptions::default(),
            strategy: Strategy::Staged,
            restricted_share: 0.4,
            full_reserve: 0.1,
            restricted_portfolio: 1,
            verify: VerifyOptions::default(),
            verbosity: Verbosity::Quiet,
        }
    }
}

/// Receives pipeline progress. Every method has a no-op default.
pub trait PipelineObserver {
    /// A phase starts, with the statistics of its model.
    fn phase_started(&mut self, phase: &str, statistics: &ModelStatistics) {
        let _ = (phase, statistics);
    }
    /// A solver event of `phase`; `offset_s` is the phase's start time since the pipeline began
    /// (event times are relative to the phase).
    fn event(&mut self, phase: &str, offset_s: f64, event: &SolveEvent<'_>) {
        let _ = (phase, offset_s, event);
    }
    /// Polled during solves; `true` stops the current phase and the pipeline.
    fn stop_requested(&mut self) -> bool {
        false
    }
}

impl PipelineObserver for () {}

/// One incumbent of the pipeline and the phase that found it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IncumbentRecord {
    /// Seconds since the pipeline started.
    pub time_s: f64,
    /// Objective as the solver reported it.
    pub objective: f64,
    /// The phase that found it.
    pub phase: String,
}

/// One point of the pipeline's trace: the best incumbent and the bound of the running phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PipelineTracePoint {
    /// Seconds since the pipeline started.
    pub time_s: f64,
    /// Best incumbent objective so far (any phase).
    pub incumbent: Option<f64>,
    /// Dual bound of the full model, where known (restricted phases' bounds are not valid for it).
    pub bound: Option<f64>,
    /// The running phase.
    pub phase: String,
}

/// What one phase did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhaseOutcome {
    /// Phase name (`fixed-chain`, `full`).
    pub name: String,
    /// The formulation it solved.
    pub formulation: FormulationOptions,
    /// Seconds since the pipeline started when the phase began.
    pub start_s: f64,
    /// Whether a MIP start was handed to the solver.
    pub mip_start: bool,
    /// The solver's report (the solution vector is dropped).
    pub report: SolveReport,
    /// Whether the phase's plan passed the verifier (`None` without a plan).
    pub verified: Option<bool>,
    /// Model statistics of the phase.
    pub statistics: ModelStatistics,
}

/// The result of [`run_pipeline`].
#[derive(Debug, Clone)]
pub struct PipelineOutcome {
    /// Final status (for the full model).
    pub status: SolveStatus,
    /// The best verified plan.
    pub plan: Option<Plan>,
    /// Its verification report.
    pub verification: Option<VerifyReport>,
    /// A plan a backend returned that failed verification (never presented as valid), with its report.
    pub rejected: Option<(Plan, VerifyReport)>,
    /// Objective of the best verified plan (recomputed from the plan).
    pub objective: Option<f64>,
    /// Dual bound of the full model.
    pub bound: Option<f64>,
    /// `|objective − bound| / |objective|`.
    pub gap: Option<f64>,
    /// Nodes over all phases (where every phase reported them).
    pub nodes: Option<u64>,
    /// Wall-clock seconds.
    pub time_s: f64,
    /// Seconds until the first verified plan.
    pub time_to_first_s: Option<f64>,
    /// The phases, in order.
    pub phases: Vec<PhaseOutcome>,
    /// Every incumbent with its phase.
    pub incumbents: Vec<IncumbentRecord>,
    /// Incumbent and bound over time.
    pub trace: Vec<PipelineTracePoint>,
    /// Statistics of the full model.
    pub statistics: ModelStatistics,
    /// Backend name.
    pub backend: String,
}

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
}

/// Adapts a [`PipelineObserver`] to one phase's [`SolveObserver`], recording incumbents.
struct PhaseObserver<'a> {
    inner: &'a mut dyn PipelineObserver,
    phase: &'a str,
    offset_s: f64,
    incumbents: Vec<IncumbentRecord>,
    /// The user (through the pipeline observer) asked to stop everything.
    stopped: bool,
    /// Phase-local time (s) after which the phase ends as soon as it has an incumbent.
    soft_limit_s: Option<f64>,
    /// When the phase started.
    phase_start: Instant,
    /// The phase ended early by its soft limit (not a user stop).
    soft_stopped: bool,
}

impl SolveObserver for PhaseObserver<'_> {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        if let SolveEvent::Incumbent { time_s, objective } = event {
            self.incumbents.push(IncumbentRecord {
                time_s: self.offset_s + time_s,
                objective: *objective,
                phase: self.phase.to_string(),
            });
        }
        self.inner.event(self.phase, self.offset_s, event);
    }
    fn stop_requested(&mut self) -> bool {
        self.stopped = self.stopped || self.inner.stop_requested();
        if let Some(limit) = self.soft_limit_s {
            if !self.incumbents.is_empty() && self.phase_start.elapsed().as_secs_f64() >= limit {
                self.soft_stopped = true;
            }
        }
        self.stopped || self.soft_stopped
    }
}

/// Plans `scenario`: formulate, solve (by phases), decode and verify.
pub fn run_pipeline(
    scenario: &Scenario,
    options: &PipelineOptions,
    observer: &mut dyn PipelineObserver,
) -> Result<PipelineOutcome, PipelineError> {
    if !(options.restricted_share > 0.0 && options.restricted_share < 1.0) {
        return Err(PipelineError::Options(format!(
            "restricted_share must lie in (0, 1), got {}",
            options.restricted_share
        )));
    }
    if options.restricted_portfolio == 0 {
        return Err(PipelineError::Options(
            "restricted_portfolio must be at least 1".to_string(),
        ));
    }
    if !(options.full_reserve >= 0.0 && options.full_reserve <= 1.0 - options.restricted_share) {
        return Err(PipelineError::Options(format!(
            "full_reserve must lie in [0, 1 − restricted_share] = [0, {}], got {}",
            1.0 - options.restricted_share,
            options.full_reserve
        )));
    }
    let start = Instant::now();
    let backend = options.backend.backend();
    let full = formulate(scenario, &options.formulation)?;
    let statistics = full.statistics();

    let mut phases = Vec::new();
    let mut incumbents = Vec::new();
    let mut trace = vec![PipelineTracePoint {
        time_s: 0.0,
        incumbent: None,
        bound: None,
        phase: String::new(),
    }];
    let mut best: Option<(Plan, VerifyReport)> = None;
    let mut rejected: Option<(Plan, VerifyReport)> = None;
    let mut time_to_first = None;
    let mut stopped = false;

    let mut plan_specs: Vec<(&str, FormulationOptions, f64)> = Vec::new();
    if options.strategy == Strategy::Staged && options.formulation.chain == ChainMode::Free {
        let restricted = FormulationOptions {
            chain: ChainMode::Fixed,
            heading: HeadingEncoding::Adjacency,
            los: LosEncoding::Faces,
            ..options.formulation
        };
        plan_specs.push(("fixed-chain", restricted, options.restricted_share));
    }
    plan_specs.push(("full", options.formulation, 1.0));

    let mut final_report: Option<SolveReport> = None;
    for (name, fopts, share) in plan_specs {
        if stopped {
            break;
        }
        let is_full = name == "full";
        let formulation = if is_full {
            full.clone()
        } else {
            match formulate(scenario, &fopts) {
                Ok(f) => f,
                // A restriction the encodings reject at k = 0 is skipped; the full model still runs.
                Err(FormulationError::InitialDataRejected(_)) => continue,
                Err(e) => return Err(e.into()),
            }
        };
        let elapsed = start.elapsed();
        let remaining = options.time_limit.saturating_sub(elapsed);
        // The fixed-chain phase may run until the full phase's reserve; its soft limit (the share)
        // ends it early once it has an incumbent.
        let (budget, soft_limit_s) = if is_full {
            (remaining, None)
        } else {
            let hard = options
                .time_limit
                .mul_f64(1.0 - options.full_reserve)
                .saturating_sub(elapsed);
            let soft = options.time_limit.mul_f64(share).saturating_sub(elapsed);
            (hard.min(remaining), Some(soft.as_secs_f64()))
        };
        let mip_start = match (&best, is_full) {
            (Some((plan, _)), true) => formulation.encode(plan).ok().map(MipStart::Full),
            _ => None,
        };
        let solve_options = SolveOptions {
            time_limit: Some(budget),
            relative_gap: options.relative_gap,
            threads: options.threads,
            seed: options.seed,
            verbosity: options.verbosity,
            mip_start: mip_start.clone(),
            ..SolveOptions::default()
        };
        observer.phase_started(name, &formulation.statistics());
        let offset_s = elapsed.as_secs_f64();
        let mut phase_observer = PhaseObserver {
            inner: observer,
            phase: name,
            offset_s,
            incumbents: Vec::new(),
            stopped: false,
            soft_limit_s,
            phase_start: Instant::now(),
            soft_stopped: false,
        };
        let report = if is_full {
            backend.solve(&formulation.model, &solve_options, &mut phase_observer)?
        } else {
            solve_portfolio(
                options.backend,
                &formulation.model,
                &solve_options,
                options.restricted_portfolio,
                &mut phase_observer,
            )?
        };
        stopped = phase_observer.stopped;
        let phase_incumbents = std::mem::take(&mut phase_observer.incumbents);
        // The best verified objective of the earlier phases: this phase's trace points improve on it,
        // never on what the phase itself finds later.
        let prior_best = best.as_ref().map(|(p, _)| p.objective);
        let mut verified = None;
        if let Some(x) = &report.x {
            let plan = formulation.decode(scenario, x);
            let check = verify_plan(scenario, &plan, &options.verify);
            verified = Some(check.is_valid());
            if check.is_valid() {
                let better = best
                    .as_ref()
                    .is_none_or(|(b, _)| plan.objective < b.objective - 1e-12);
                if better {
                    time_to_first.get_or_insert(offset_s + report.time_s);
                    best = Some((plan, check));
                }
            } else {
                rejected = Some((plan, check));
            }
        }
        let best_obj = prior_best;
        for inc in &phase_incumbents {
            trace.push(PipelineTracePoint {
                time_s: inc.time_s,
                incumbent: Some(best_obj.map_or(inc.objective, |b| b.min(inc.objective))),
                bound: None,
                phase: name.to_string(),
            });
        }
        if is_full {
            for t in &report.trace {
                trace.push(PipelineTracePoint {
                    time_s: offset_s + t.time_s,
                    incumbent: match (t.incumbent, best_obj) {
                        (Some(a), Some(b)) => Some(a.min(b)),
                        (a, b) => a.or(b),
                    },
                    bound: t.bound,
                    phase: name.to_string(),
                });
            }
        }
        incumbents.extend(phase_incumbents);
        let mut stored = report.clone();
        stored.x = None;
        phases.push(PhaseOutcome {
            name: name.to_string(),
            formulation: fopts,
            start_s: offset_s,
            mip_start: mip_start.is_some(),
            report: stored,
            verified,
            statistics: formulation.statistics(),
        });
        if is_full {
            final_report = Some(report);
        }
    }
    trace.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));

    let objective = best.as_ref().map(|(p, _)| p.objective);
    let full_report = final_report.as_ref();
    let bound = full_report.and_then(|r| r.bound);
    let status = match full_report.map(|r| r.status) {
        // Optimal only when the full model's own optimum passed the verifier.
        Some(SolveStatus::Optimal)
            if phases
                .last()
                .is_some_and(|p| p.name == "full" && p.verified == Some(true)) =>
        {
            SolveStatus::Optimal
        }
        Some(SolveStatus::Infeasible) => SolveStatus::Infeasible,
        Some(SolveStatus::Unbounded) => SolveStatus::Unbounded,
        _ if best.is_some() => SolveStatus::Feasible,
        _ => SolveStatus::NoSolution,
    };
    let nodes = phases.iter().map(|p| p.report.nodes).sum::<Option<u64>>();
    Ok(PipelineOutcome {
        status,
        objective,
        bound,
        gap: relative_gap(objective, bound),
        nodes,
        time_s: start.elapsed().as_secs_f64(),
        time_to_first_s: time_to_first,
        plan: best.as_ref().map(|(p, _)| p.clone()),
        verification: best.map(|(_, v)| v),
        rejected,
        phases,
        incumbents,
        trace,
        statistics,
        backend: backend.name().to_string(),
    })
}
