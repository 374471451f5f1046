//! What one run records, the results of an experiment, and the figures derived from a run's trace.

use crate::environment::Environment;
use crate::experiment::{Experiment, RunSpec};
use rccs::backends::{relative_gap, SolveStatus};
use rccs::pipeline::{
    ModelSummary, PhaseOutcome, PipelineTracePoint, PlanOutcome, PlanSettings, StopReason, Strategy,
};
use rccs::plan::Plan;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Version of the `results.json` layout. 2: every run holds the pipeline's
/// [`PlanOutcome`] and [`PlanSettings`] (1 had its own flat copy of their figures).
pub const SCHEMA_VERSION: u32 = 2;

/// Everything one run produced: the bench's own bookkeeping (ids, repetition, the names the
/// experiment gave) around the pipeline's [`PlanSettings`] and [`PlanOutcome`]. Times are seconds
/// since the start of the run's pipeline (formulation included).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Index in execution order.
    pub id: usize,
    /// The `[[runs]]` group it comes from.
    pub group: usize,
    /// Repetition, 1-based.
    pub repetition: usize,
    /// Formulation name (a key of the experiment's `formulations`).
    pub formulation: String,
    /// Scenario file as written in the experiment.
    pub scenario_file: String,
    /// What the run was asked to do (also for a run that failed).
    pub settings: PlanSettings,
    /// The pipeline's error, if the run failed (then there is no outcome).
    pub error: Option<String>,
    /// The pipeline's outcome (its plan is written to `plan_file`, not into the record).
    pub outcome: Option<PlanOutcome>,
    /// The verified plan's file, relative to the output directory (`plans/run-<id>.json`).
    pub plan_file: Option<String>,
}

impl RunRecord {
    /// The record of a run that has not run yet: its spec and settings, no outcome.
    pub fn from_spec(spec: &RunSpec, scenario_file: &Path, settings: PlanSettings) -> RunRecord {
        RunRecord {
            id: spec.id,
            group: spec.group,
            repetition: spec.repetition,
            formulation: spec.formulation.clone(),
            scenario_file: scenario_file.display().to_string(),
            settings,
            error: None,
            outcome: None,
            plan_file: None,
        }
    }

    /// Scenario name.
    pub fn scenario(&self) -> &str {
        &self.settings.scenario
    }

    /// Backend name (as the experiment names it).
    pub fn backend(&self) -> &str {
        &self.settings.backend
    }

    /// Pipeline variant.
    pub fn variant(&self) -> Strategy {
        self.settings.strategy
    }

    /// Time limit in seconds.
    pub fn time_limit_s(&self) -> f64 {
        self.settings.time_limit_s
    }

    /// Final status (of the full model); `None` if the run failed with an error.
    pub fn status(&self) -> Option<SolveStatus> {
        self.outcome.as_ref().map(|o| o.status)
    }

    /// Whether the run was cut short by an interrupt (its outcome's `stop_reason` is
    /// `interrupted`): it is kept in `results.json` with what it found, and run again by
    /// `--resume`.
    pub fn interrupted(&self) -> bool {
        self.outcome
            .as_ref()
            .is_some_and(|o| o.stop_reason == Some(StopReason::Interrupted))
    }

    /// Whether the record describes the same run as `spec` with `settings` (for
    /// [`Executor::resume`](crate::Executor::resume)).
    pub fn is_run_of(&self, spec: &RunSpec, settings: &PlanSettings) -> bool {
        self.id == spec.id
            && self.group == spec.group
            && self.repetition == spec.repetition
            && self.formulation == spec.formulation
            && &self.settings == settings
    }

    /// Whether the run ended with a plan that passed the verifier.
    pub fn verified(&self) -> bool {
        self.outcome.as_ref().is_some_and(|o| o.verified)
    }

    /// Whether a backend returned a plan that the verifier rejected (never counted as a plan).
    pub fn rejected_plan(&self) -> bool {
        self.outcome.as_ref().is_some_and(|o| o.has_rejected_plan())
    }

    /// Objective of the best verified plan.
    pub fn objective(&self) -> Option<f64> {
        self.outcome.as_ref().and_then(|o| o.objective)
    }

    /// Dual bound of the full model.
    pub fn bound(&self) -> Option<f64> {
        self.outcome.as_ref().and_then(|o| o.bound)
    }

    /// `|objective − bound| / |objective|`.
    pub fn gap(&self) -> Option<f64> {
        self.outcome.as_ref().and_then(|o| o.gap)
    }

    /// Branch-and-bound nodes over all phases (where every phase reported them).
    pub fn nodes(&self) -> Option<u64> {
        self.outcome.as_ref().and_then(|o| o.nodes)
    }

    /// Wall-clock seconds of the run; `None` if it failed.
    pub fn time_s(&self) -> Option<f64> {
        self.outcome.as_ref().map(|o| o.time_s)
    }

    /// Seconds until the first incumbent any phase's solver reported (before verification).
    pub fn time_to_first_incumbent_s(&self) -> Option<f64> {
        self.outcome
            .as_ref()
            .and_then(|o| o.time_to_first_incumbent_s)
    }

    /// Seconds until the first plan that passed the verifier (plans are decoded and verified when
    /// a phase ends unless the backend hands its incumbents over, so for `plain` on such a backend
    /// this is the end of the solve).
    pub fn time_to_first_verified_s(&self) -> Option<f64> {
        self.outcome.as_ref().and_then(|o| o.time_to_first_s)
    }

    /// Seconds until the run proved its plan optimal (its whole time when it ended `optimal`;
    /// `None` otherwise: no proof, or the run failed).
    pub fn time_to_proof_s(&self) -> Option<f64> {
        self.outcome
            .as_ref()
            .filter(|o| o.status == SolveStatus::Optimal && o.objective.is_some())
            .map(|o| o.time_s)
    }

    /// Size of the full model; `None` if the run failed.
    pub fn model(&self) -> Option<&ModelSummary> {
        self.outcome.as_ref().map(|o| &o.model)
    }

    /// The phases (empty if the run failed).
    pub fn phases(&self) -> &[PhaseOutcome] {
        self.outcome.as_ref().map_or(&[], |o| &o.phases)
    }

    /// Incumbent and bound over time (empty if the run failed).
    pub fn trace(&self) -> &[PipelineTracePoint] {
        self.outcome.as_ref().map_or(&[], |o| &o.trace)
    }

    /// The state of the run at `t` seconds, from its trace (see [`GapAt`]).
    pub fn gap_at(&self, t: f64) -> GapAt {
        gap_at(self.trace(), self.time_limit_s(), t)
    }

    /// The cell the run belongs to: (scenario, formulation, variant, backend).
    pub fn cell(&self) -> (&str, &str, Strategy, &str) {
        (
            self.scenario(),
            &self.formulation,
            self.variant(),
            self.backend(),
        )
    }
}

/// The gap of a run at one time, read off its trace.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
pub enum GapAt {
    /// A relative gap (incumbent and bound known).
    Gap(f64),
    /// An incumbent, but no bound of the full model yet.
    NoBound,
    /// No incumbent yet.
    NoIncumbent,
    /// The time lies beyond the run's time limit: no figure.
    BeyondLimit,
}

impl GapAt {
    /// The gap, if there is one.
    pub fn value(self) -> Option<f64> {
        match self {
            GapAt::Gap(g) => Some(g),
            _ => None,
        }
    }

    /// A sort key: gaps first (ascending), then no bound, no incumbent, beyond the limit.
    pub fn rank(self) -> (u8, f64) {
        match self {
            GapAt::Gap(g) => (0, g),
            GapAt::NoBound => (1, 0.0),
            GapAt::NoIncumbent => (2, 0.0),
            GapAt::BeyondLimit => (3, 0.0),
        }
    }
}

/// The gap at `t` seconds of a pipeline trace of a run with limit `limit_s`.
///
/// The incumbent at `t` is the best (lowest: the pipeline minimises) incumbent of any point at or
/// before `t`, the bound the latest bound of the full model at or before `t`; a run that ended
/// before `t` keeps its final state. `t` beyond the limit is [`GapAt::BeyondLimit`].
pub fn gap_at(trace: &[PipelineTracePoint], limit_s: f64, t: f64) -> GapAt {
    if t > limit_s * (1.0 + 1e-9) {
        return GapAt::BeyondLimit;
    }
    let (incumbent, bound) = state_at(trace, t);
    match (incumbent, bound) {
        (None, _) => GapAt::NoIncumbent,
        (Some(_), None) => GapAt::NoBound,
        (i, b) => relative_gap(i, b).map_or(GapAt::NoBound, GapAt::Gap),
    }
}

/// Best incumbent and latest bound at `t` (see [`gap_at`]).
pub fn state_at(trace: &[PipelineTracePoint], t: f64) -> (Option<f64>, Option<f64>) {
    let mut incumbent: Option<f64> = None;
    let mut bound: Option<f64> = None;
    let mut points: Vec<&PipelineTracePoint> = trace.iter().filter(|p| p.time_s <= t).collect();
    points.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    for p in points {
        if let Some(i) = p.incumbent.filter(|v| v.is_finite()) {
            incumbent = Some(incumbent.map_or(i, |c: f64| c.min(i)));
        }
        if let Some(b) = p.bound.filter(|v| v.is_finite()) {
            bound = Some(b);
        }
    }
    (incumbent, bound)
}

/// One step of [`trace_steps`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceStep {
    /// Seconds since the run started.
    pub time_s: f64,
    /// Best incumbent so far.
    pub incumbent: Option<f64>,
    /// Latest bound of the full model so far.
    pub bound: Option<f64>,
    /// Their relative gap.
    pub gap: Option<f64>,
}

/// The step function of a trace: at every trace time, the best incumbent, latest bound and gap.
pub fn trace_steps(trace: &[PipelineTracePoint]) -> Vec<TraceStep> {
    let mut points: Vec<&PipelineTracePoint> = trace.iter().collect();
    points.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let mut out: Vec<TraceStep> = Vec::new();
    let mut incumbent: Option<f64> = None;
    let mut bound: Option<f64> = None;
    for p in points {
        if let Some(i) = p.incumbent.filter(|v| v.is_finite()) {
            incumbent = Some(incumbent.map_or(i, |c: f64| c.min(i)));
        }
        if let Some(b) = p.bound.filter(|v| v.is_finite()) {
            bound = Some(b);
        }
        let step = TraceStep {
            time_s: p.time_s,
            incumbent,
            bound,
            gap: relative_gap(incumbent, bound),
        };
        match out.last_mut() {
            Some(last) if last.time_s == p.time_s => *last = step,
            _ => out.push(step),
        }
    }
    out
}

/// The results of an experiment: what ran, where, and every run's record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// Layout version ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
    /// The experiment (with `default` in its formulations).
    pub experiment: Experiment,
    /// Where it came from.
    pub experiment_origin: String,
    /// Machine, build, crate and solver versions, dates.
    pub environment: Environment,
    /// Backends the experiment names that this build lacks, left out.
    #[serde(default)]
    pub skipped_backends: Vec<String>,
    /// One record per run, in execution order (of an interrupted experiment: the runs that
    /// finished, and the one that was cut, [`RunRecord::interrupted`]).
    pub runs: Vec<RunRecord>,
    /// Ids of the runs an interrupted experiment did not start (empty once it is complete);
    /// `rccs-bench run --resume` runs them and the cut one.
    #[serde(default)]
    pub not_run: Vec<usize>,
    /// The verified plan of each run (written to `plans/`, not into `results.json`).
    #[serde(skip)]
    pub plans: Vec<Option<Plan>>,
}

/// Why a `results.json` cannot be read back.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    /// Not JSON, or not the shape of [`Results`].
    #[error("not an rccs-bench results.json: {0}")]
    Json(#[from] serde_json::Error),
    /// Written by another layout version.
    #[error(
        "results.json has schema_version {found}, this rccs-bench reads version {expected} only; \
         re-run the experiment (or use the rccs-bench that wrote it)"
    )]
    Schema {
        /// The file's `schema_version` (`None` if it has none).
        found: String,
        /// [`SCHEMA_VERSION`].
        expected: u32,
    },
}

impl Results {
    /// Reads `results.json` back (plans are not part of it). A file of another
    /// [`SCHEMA_VERSION`] is refused with [`ResultsError::Schema`].
    pub fn from_json(text: &str) -> Result<Results, ResultsError> {
        let value: serde_json::Value = serde_json::from_str(text)?;
        match value.get("schema_version").and_then(|v| v.as_u64()) {
            Some(v) if v == u64::from(SCHEMA_VERSION) => Ok(serde_json::from_value(value)?),
            other => Err(ResultsError::Schema {
                found: other.map_or("none".to_string(), |v| v.to_string()),
                expected: SCHEMA_VERSION,
            }),
        }
    }

    /// Whether every run of the experiment ran to its end (none cut, none left out).
    pub fn is_complete(&self) -> bool {
        self.not_run.is_empty() && !self.runs.iter().any(RunRecord::interrupted)
    }

    /// The ids of the runs an interrupt cut short.
    pub fn cut_runs(&self) -> Vec<usize> {
        self.runs
            .iter()
            .filter(|r| r.interrupted())
            .map(|r| r.id)
            .collect()
    }

    /// The distinct scenario names, in first-run order.
    pub fn scenarios(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in &self.runs {
            if !out.contains(&r.scenario()) {
                out.push(r.scenario());
            }
        }
        out
    }

    /// The distinct backend names, in first-run order.
    pub fn backends(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in &self.runs {
            if !out.contains(&r.backend()) {
                out.push(r.backend());
            }
        }
        out
    }
}

/// Median (mean of the two middle values for an even count), min and max of `values`.
pub fn median_min_max(values: &[f64]) -> Option<(f64, f64, f64)> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    };
    Some((median, v[0], v[n - 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(t: f64, i: Option<f64>, b: Option<f64>) -> PipelineTracePoint {
        PipelineTracePoint {
            time_s: t,
            incumbent: i,
            bound: b,
            phase: "full".into(),
        }
    }

    #[test]
    fn gap_at_carries_state_forward() {
        let trace = vec![
            p(0.0, None, None),
            p(1.0, Some(10.0), None),
            p(2.0, None, Some(8.0)),
            p(3.0, Some(9.0), None),
        ];
        assert_eq!(gap_at(&trace, 60.0, 0.5), GapAt::NoIncumbent);
        assert_eq!(gap_at(&trace, 60.0, 1.5), GapAt::NoBound);
        assert_eq!(gap_at(&trace, 60.0, 2.5), GapAt::Gap(0.2));
        let g = gap_at(&trace, 60.0, 50.0).value().unwrap();
        assert!((g - 1.0 / 9.0).abs() < 1e-12);
        assert_eq!(gap_at(&trace, 60.0, 61.0), GapAt::BeyondLimit);
    }

    #[test]
    fn other_schema_versions_are_refused() {
        let err = Results::from_json(r#"{"schema_version": 1, "runs": []}"#).unwrap_err();
        assert!(matches!(err, ResultsError::Schema { .. }), "{err}");
        assert!(err.to_string().contains("schema_version 1"), "{err}");
        let err = Results::from_json("{}").unwrap_err();
        assert!(err.to_string().contains("schema_version none"), "{err}");
        assert!(matches!(
            Results::from_json("not json"),
            Err(ResultsError::Json(_))
        ));
    }

    #[test]
    fn medians() {
        assert_eq!(median_min_max(&[3.0, 1.0, 2.0]), Some((2.0, 1.0, 3.0)));
        assert_eq!(median_min_max(&[4.0, 1.0]), Some((2.5, 1.0, 4.0)));
        assert_eq!(median_min_max(&[]), None);
    }
}
