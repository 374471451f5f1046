//! The serialisable result of a pipeline run: [`PlanOutcome`], and the [`PlanSettings`] it ran with.
//!
//! These are the one description of a run that every consumer shares: `rccs plan` writes them into
//! `report.json` (adding its file list and version), `rccs-bench` into every record of
//! `results.json` (adding run ids and repetitions). Figures a backend cannot give are `None`
//! (`null` in JSON, as are non-finite numbers such as an infinite gap).
//!
//! The plans themselves are not serialised with the outcome (they are written to their own files):
//! [`PlanOutcome::plan`], [`PlanOutcome::verification`] and [`PlanOutcome::rejected`] are skipped
//! by serde; [`PlanOutcome::take_plan`] moves them out of an outcome that is kept as a record.

use super::receding::RecedingSummary;
use super::{DecompositionEncodings, PipelineOptions, Strategy};
use rccs_backends::{SolveReport, SolveStatus};
use rccs_model::formulation::FormulationOptions;
use rccs_model::ir::{FamilyStatistics, ModelStatistics};
use rccs_model::plan::Plan;
use rccs_model::verify::VerifyReport;
use serde::{Deserialize, Serialize};

/// The settings a pipeline run was asked to use: everything of [`PipelineOptions`] that bears on
/// its result, and the scenario's name.
///
/// ```
/// use rccs::pipeline::{PipelineOptions, PlanSettings, Strategy};
/// let settings = PlanSettings::new("no-relay", &PipelineOptions::default());
/// assert_eq!(settings.strategy, Strategy::RecedingFirst);
/// assert_eq!(settings.time_limit_s, 60.0);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanSettings {
    /// Scenario name.
    pub scenario: String,
    /// The backend every phase used ([`rccs_backends::BackendKind::as_str`]).
    pub backend: String,
    /// plain | staged | feasibility_first | probe_first | receding | receding_first.
    pub strategy: Strategy,
    /// Formulation of the full model.
    pub formulation: FormulationOptions,
    /// Time limit of the whole run, in seconds.
    pub time_limit_s: f64,
    /// Relative gap at which the final phase stops.
    pub relative_gap: f64,
    /// Solver threads per phase.
    pub threads: usize,
    /// Solver seed (restricted-phase portfolio members use `seed, seed + 1, …`).
    pub seed: u64,
    /// Share of the limit the probe may run without a plan (`probe_first`).
    pub probe_share: f64,
    /// The least time the probe gets, in seconds (`probe_first`).
    pub probe_at_least_s: f64,
    /// Share of the limit after which the fixed-chain phase hands over once it has a plan.
    pub restricted_share: f64,
    /// Share of the limit the feasibility phase may use at most (`feasibility_first`).
    pub feasibility_share: f64,
    /// Share of the limit always left to the full phase (staged strategies).
    pub full_reserve: f64,
    /// Restricted-phase solves side by side with consecutive seeds (staged strategies).
    pub restricted_portfolio: usize,
    /// Visit-schedule solves side by side (strategy `horizon`; 0 in reports written before it).
    #[serde(default)]
    pub workers: usize,
    /// The encodings of the horizon decomposition's models (`None` in reports written before the
    /// choice existed: their decomposition used the requested formulation).
    #[serde(default)]
    pub decomposition: Option<DecompositionEncodings>,
    /// Branch-and-bound nodes the run could use (`None`: no limit).
    #[serde(default)]
    pub node_limit: Option<u64>,
    /// Bound on each solve's search memory, in bytes (`None`: no bound).
    #[serde(default)]
    pub memory_limit: Option<u64>,
    /// The backend of the first-plan phases when it is not `backend`
    /// ([`PipelineOptions::first_plan_backend`]); `None`: `backend`.
    #[serde(default)]
    pub first_plan_backend: Option<String>,
}

impl PlanSettings {
    /// The settings of a run of the scenario named `scenario` with `options`.
    pub fn new(scenario: &str, options: &PipelineOptions) -> PlanSettings {
        PlanSettings {
            scenario: scenario.to_string(),
            backend: options.backend.as_str().to_string(),
            strategy: options.strategy,
            formulation: options.formulation,
            time_limit_s: options.time_limit.as_secs_f64(),
            relative_gap: options.relative_gap,
            threads: options.threads,
            seed: options.seed,
            probe_share: options.probe_share,
            probe_at_least_s: options.probe_at_least.as_secs_f64(),
            restricted_share: options.restricted_share,
            feasibility_share: options.feasibility_share,
            full_reserve: options.full_reserve,
            restricted_portfolio: options.restricted_portfolio,
            workers: options.workers,
            decomposition: Some(options.decomposition),
            node_limit: options.node_limit,
            memory_limit: options.memory_limit,
            first_plan_backend: options
                .distinct_first_plan_backend()
                .map(|k| k.as_str().to_string()),
        }
    }
}

/// Model size: totals and the per-family breakdown (the JSON `model` of reports).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ModelSummary {
    /// All columns.
    pub variables: usize,
    /// Binary columns.
    pub binaries: usize,
    /// General integer columns.
    pub integers: usize,
    /// Continuous columns.
    pub continuous: usize,
    /// Rows.
    pub rows: usize,
    /// Nonzeros of the constraint matrix.
    pub nonzeros: usize,
    /// Big-M (indicator) rows.
    pub big_m_rows: usize,
    /// One entry per constraint family, in creation order.
    pub families: Vec<FamilyStatistics>,
}

impl ModelSummary {
    /// The summary of `stats`.
    pub fn new(stats: &ModelStatistics) -> ModelSummary {
        let t = &stats.total;
        ModelSummary {
            variables: t.continuous + t.integer + t.binary,
            binaries: t.binary,
            integers: t.integer,
            continuous: t.continuous,
            rows: t.rows,
            nonzeros: t.nonzeros,
            big_m_rows: t.big_m_rows,
            families: stats.per_family.clone(),
        }
    }
}

impl From<&ModelStatistics> for ModelSummary {
    fn from(stats: &ModelStatistics) -> ModelSummary {
        ModelSummary::new(stats)
    }
}

/// One incumbent of the pipeline and the phase that found it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IncumbentRecord {
    /// Seconds since the pipeline started.
    pub time_s: f64,
    /// Objective as the solver reported it (a feasibility phase's: its verified plan's).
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
    /// Phase name (`probe`, `feasibility`, `fixed-chain`, `full`).
    pub name: String,
    /// The formulation it solved.
    pub formulation: FormulationOptions,
    /// Seconds since the pipeline started when the phase began.
    pub start_s: f64,
    /// Whether a MIP start was handed to the solver.
    pub mip_start: bool,
    /// The solver's report (the solution vector is dropped). A feasibility phase's objective is
    /// its verified plan's and it has no bound, gap or trace (its solver objective is 0).
    pub report: SolveReport,
    /// Whether the phase's plan passed the verifier (`None` without a plan).
    pub verified: Option<bool>,
    /// Size of the model the phase solved.
    pub model: ModelSummary,
}

/// One violation of a rejected plan, as reports list it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ViolationRecord {
    /// Kind with indices, e.g. `link_blocked(to 2, obstacle 0)`.
    pub kind: String,
    /// The agent concerned.
    pub agent: Option<usize>,
    /// The step concerned.
    pub step: Option<usize>,
    /// The measured size of the violation.
    pub amount: f64,
    /// The explanation.
    pub message: String,
}

impl ViolationRecord {
    /// The violations of `report`, in its order.
    pub fn list(report: &VerifyReport) -> Vec<ViolationRecord> {
        report
            .violations
            .iter()
            .map(|v| ViolationRecord {
                kind: v.kind.to_string(),
                agent: v.agent,
                step: v.step,
                amount: v.amount,
                message: v.message.clone(),
            })
            .collect()
    }
}

/// Why a run ended before its phases did (the JSON `stop_reason` of [`PlanOutcome`]).
///
/// An interrupted or node-limited run keeps everything it found: its status is `feasible` with
/// the best verified plan so far (or `optimal`, if the last solve proved it just before the
/// stop), `no_solution` without one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// A stop request of the observer
    /// ([`stop_requested`](super::PipelineObserver::stop_requested)): in `rccs plan` and
    /// `rccs-bench run`, the first
    /// SIGINT (Ctrl-C) or SIGTERM.
    Interrupted,
    /// The node budget ([`PipelineOptions::node_limit`]) was used up.
    NodeLimit,
}

impl StopReason {
    /// The name reports use (`interrupted`, `node_limit`).
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::Interrupted => "interrupted",
            StopReason::NodeLimit => "node_limit",
        }
    }
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The result of [`run_pipeline`](super::run_pipeline): the final figures of the full model, every
/// phase, incumbent and trace point, and the plans (not serialised).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanOutcome {
    /// Final status (for the full model): `optimal` only when the full model's own optimum passed
    /// the verifier.
    pub status: SolveStatus,
    /// Why the run ended before its phases did, if it did: `interrupted` (a stop request, e.g.
    /// Ctrl-C) or `node_limit`; `null` for a run that ended by its phases' own criteria or its
    /// time limit. An interrupted run's status is `feasible` with the best verified plan so far.
    #[serde(default)]
    pub stop_reason: Option<StopReason>,
    /// Objective of the best verified plan (recomputed from the plan).
    pub objective: Option<f64>,
    /// Dual bound of the full model (the tightest of the phases that solved it).
    pub bound: Option<f64>,
    /// `|objective − bound| / |objective|`.
    pub gap: Option<f64>,
    /// Nodes over all phases (where every phase reported them).
    pub nodes: Option<u64>,
    /// Wall-clock seconds of the run (formulation included).
    pub time_s: f64,
    /// Seconds until the first plan that passed the verifier.
    pub time_to_first_s: Option<f64>,
    /// Seconds until the first incumbent any phase's solver reported (before verification).
    pub time_to_first_incumbent_s: Option<f64>,
    /// Mission horizon N of the verified plan (steps).
    pub horizon: Option<usize>,
    /// Mission duration N·T of the verified plan, in seconds.
    pub mission_time_s: Option<f64>,
    /// Step at which the verified plan visits each target.
    pub target_visits: Option<Vec<usize>>,
    /// Whether the run ended with a plan that passed the verifier (stays `true` after
    /// [`PlanOutcome::take_plan`]).
    pub verified: bool,
    /// Backend name as the backend reports it.
    pub backend: String,
    /// Size of the full model.
    pub model: ModelSummary,
    /// The phases, in order.
    pub phases: Vec<PhaseOutcome>,
    /// Every incumbent with its phase.
    pub incumbents: Vec<IncumbentRecord>,
    /// Incumbent and bound over time (bounds of the full model only).
    pub trace: Vec<PipelineTracePoint>,
    /// Violations of the plan a backend returned that failed verification; empty if none did.
    pub violations: Vec<ViolationRecord>,
    /// How strategy `horizon` proved its bound (`None` for the other strategies).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub horizon_proof: Option<super::horizon::HorizonProof>,
    /// The best verified plan (not serialised).
    #[serde(skip)]
    pub plan: Option<Plan>,
    /// Its verification report (not serialised).
    #[serde(skip)]
    pub verification: Option<VerifyReport>,
    /// A plan a backend returned that failed verification (never presented as valid), with its
    /// report (not serialised; [`PlanOutcome::violations`] lists its violations).
    #[serde(skip)]
    pub rejected: Option<(Plan, VerifyReport)>,
    /// The receding-horizon phase's windows, when the strategy ran it (with two receding
    /// planners in the first-plan race, those of the first recorded that found a plan, the free
    /// one when both did; its [`RecedingSummary::phase`] names it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub receding: Option<RecedingSummary>,
    /// The other receding planner's windows when two raced for the first plan (the one
    /// [`PlanOutcome::receding`] does not hold), so that a race without a plan shows both.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub receding_race: Option<RecedingSummary>,
}

impl PlanOutcome {
    /// Whether a backend returned a plan that the verifier rejected.
    pub fn has_rejected_plan(&self) -> bool {
        !self.violations.is_empty()
    }

    /// Takes the verified plan out and drops the verification reports (the fields serde skips),
    /// so that the outcome equals what its JSON reads back as.
    pub fn take_plan(&mut self) -> Option<Plan> {
        self.verification = None;
        self.rejected = None;
        self.plan.take()
    }
}

/// Whether a plan of objective `candidate` improves on the best verified one so far (`best`,
/// `None` if there is none): lower by more than 1e-12 (the pipeline minimises). Every comparison
/// of plans in the pipeline uses it.
pub(super) fn improves(candidate: f64, best: Option<f64>) -> bool {
    best.is_none_or(|b| candidate < b - 1e-12)
}

/// The final status of a run from the last solve of the full model (its status and whether its
/// plan passed the verifier) and whether any phase left a verified plan: `optimal` only when the
/// full model's own optimum passed the verifier; an infeasibility or unboundedness proof stands;
/// otherwise `feasible` with a verified plan and `no_solution` without.
pub(super) fn final_status(
    last_full_solve: Option<(SolveStatus, Option<bool>)>,
    has_verified_plan: bool,
) -> SolveStatus {
    match last_full_solve {
        Some((SolveStatus::Optimal, Some(true))) => SolveStatus::Optimal,
        Some((SolveStatus::Infeasible, _)) => SolveStatus::Infeasible,
        Some((SolveStatus::Unbounded, _)) => SolveStatus::Unbounded,
        _ if has_verified_plan => SolveStatus::Feasible,
        _ => SolveStatus::NoSolution,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rccs_backends::BackendKind;

    #[test]
    fn improvements_need_more_than_rounding() {
        assert!(improves(5.0, None));
        assert!(improves(4.0, Some(5.0)));
        assert!(!improves(5.0, Some(5.0)));
        assert!(!improves(5.0 - 1e-13, Some(5.0)));
        assert!(!improves(6.0, Some(5.0)));
        assert!(!improves(f64::NAN, Some(5.0)));
    }

    #[test]
    fn the_final_status_needs_a_verified_optimum() {
        use SolveStatus::*;
        assert_eq!(final_status(Some((Optimal, Some(true))), true), Optimal);
        // The full model's optimum failed the verifier; an earlier phase's plan stands.
        assert_eq!(final_status(Some((Optimal, Some(false))), true), Feasible);
        assert_eq!(
            final_status(Some((Optimal, Some(false))), false),
            NoSolution
        );
        assert_eq!(final_status(Some((Infeasible, None)), false), Infeasible);
        assert_eq!(final_status(Some((Unbounded, None)), false), Unbounded);
        assert_eq!(final_status(Some((NoSolution, None)), true), Feasible);
        assert_eq!(final_status(None, false), NoSolution);
    }
    use std::time::Duration;

    fn outcome() -> PlanOutcome {
        PlanOutcome {
            status: SolveStatus::Feasible,
            stop_reason: Some(StopReason::Interrupted),
            objective: Some(10.5),
            bound: Some(10.0),
            gap: Some(f64::INFINITY),
            nodes: None,
            time_s: 1.25,
            time_to_first_s: Some(0.5),
            time_to_first_incumbent_s: Some(0.25),
            horizon: Some(7),
            mission_time_s: Some(3.5),
            target_visits: Some(vec![7]),
            verified: true,
            backend: "highs".into(),
            model: ModelSummary::default(),
            phases: Vec::new(),
            incumbents: vec![IncumbentRecord {
                time_s: 0.25,
                objective: 10.5,
                phase: "full".into(),
            }],
            trace: Vec::new(),
            violations: Vec::new(),
            plan: None,
            verification: None,
            rejected: None,
            horizon_proof: None,
            receding: None,
            receding_race: None,
        }
    }

    #[test]
    fn missing_and_non_finite_figures_are_null() {
        let json = serde_json::to_value(outcome()).expect("serialises");
        assert!(json["nodes"].is_null());
        // An infinite gap (objective 0, bound not) is no number JSON can hold.
        assert!(json["gap"].is_null());
        assert_eq!(json["objective"], 10.5);
        assert_eq!(json["stop_reason"], "interrupted");
        for key in ["plan", "verification", "rejected"] {
            assert!(json.get(key).is_none(), "{key} is not serialised");
        }
    }

    #[test]
    fn outcome_round_trips_through_json() {
        let mut o = outcome();
        o.gap = Some(0.05);
        let back: PlanOutcome =
            serde_json::from_str(&serde_json::to_string(&o).expect("json")).expect("parses");
        assert_eq!(back, o);
        assert!(!back.has_rejected_plan());
    }

    #[test]
    fn settings_take_the_options() {
        let options = PipelineOptions {
            backend: BackendKind::default(),
            time_limit: Duration::from_millis(2500),
            restricted_portfolio: 2,
            ..PipelineOptions::default()
        };
        let s = PlanSettings::new("wall", &options);
        assert_eq!(s.scenario, "wall");
        assert_eq!(s.backend, BackendKind::default().as_str());
        assert_eq!(s.time_limit_s, 2.5);
        assert_eq!(s.restricted_portfolio, 2);
        assert_eq!(s.probe_at_least_s, 1.0);
    }
}
