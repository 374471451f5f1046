//! The runner: executes a [`PhasePlan`] on one scenario: formulates each phase's model (the
//! restriction once, when a phase first needs it), solves it with its budget and MIP start,
//! verifies every plan a solve returns, and keeps the best verified plan, the bound of the full
//! model, the incumbents and the trace across the phases ([`Tracker`]).
//!
//! A strategy that is not a sequence of phases over one scenario (a receding horizon, a
//! decomposition by visit schedule) would live in a module of its own and reuse these pieces:
//! [`run_phase`] solves one phase of a model and verifies what comes back; [`Tracker`] merges the
//! phases into one [`PlanOutcome`].

use super::model_files::write_model;
use super::observer::{
    feasibility_report, MissionBound, PhaseContext, PhaseObserver, PipelineObserver,
};
use super::outcome::{
    final_status, improves, IncumbentRecord, ModelSummary, PhaseOutcome, PipelineTracePoint,
    PlanOutcome, StopReason, ViolationRecord,
};
use super::planner::{
    next_after, MipStartRule, Next, PhaseKind, PhasePlan, PhaseSolver, PhaseSpec,
};
use super::receding::{self, RecedingRun, RecedingSummary};
use super::{PipelineError, PipelineOptions};
use rccs_backends::portfolio::solve_portfolio;
use rccs_backends::{relative_gap, Backend, MipStart, SolveOptions, SolveReport, SolveStatus};
use rccs_model::formulation::{
    formulate, formulate_within, FamilySet, Formulation, FormulationError, FormulationOptions,
};
use rccs_model::ir::{MilpModel, ModelStatistics, Sense, VarId};
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyReport};
use std::time::Instant;

/// Runs `plan` on `scenario` with `backend`; `start` is when the pipeline started (every time in
/// the outcome counts from it).
pub(super) fn run_plan(
    scenario: &Scenario,
    options: &PipelineOptions,
    plan: &PhasePlan,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
) -> Result<PlanOutcome, PipelineError> {
    let full = formulate_within(scenario, &options.formulation, &options.model_limit)?;
    run_plan_of(scenario, options, plan, backend, observer, start, full)
}

/// [`run_plan`] on `full`, the requested formulation already built (within the size limit).
pub(super) fn run_plan_of(
    scenario: &Scenario,
    options: &PipelineOptions,
    plan: &PhasePlan,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
    full: Formulation,
) -> Result<PlanOutcome, PipelineError> {
    let mut models = Formulations {
        scenario,
        requested: options.formulation,
        full,
        restricted: None,
    };
    let statistics = models.full.statistics();
    let mut tracker = Tracker::new(models.full.model.objective().sense);
    let receding_phase = plan.phases.iter().any(|p| p.kind == PhaseKind::Receding);
    if receding_phase && options.receding.beyond_max_horizon(scenario) {
        tracker.plans_may_exceed(scenario.params.max_horizon);
    }
    let mut skip_restricted = false;
    for spec in &plan.phases {
        let solves_full = spec.kind.solves_full_model();
        if !solves_full && skip_restricted {
            continue;
        }
        // A stop requested while a backend that cannot be stopped solved, or between phases.
        if observer.stop_requested() {
            tracker.stop_reason = Some(StopReason::Interrupted);
            break;
        }
        if tracker.nodes_left(options.node_limit) == Some(0) {
            tracker.stop_reason = Some(StopReason::NodeLimit);
            break;
        }
        if spec
            .max_binaries
            .is_some_and(|most| statistics.total.binary > most)
            || spec
                .min_binaries
                .is_some_and(|least| statistics.total.binary <= least)
        {
            continue;
        }
        if spec.kind == PhaseKind::Receding {
            let (stopped, status) = run_receding_phase(
                scenario,
                options,
                spec,
                backend,
                observer,
                &mut tracker,
                start,
            )?;
            if stopped {
                break;
            }
            if next_after(spec.kind, status, false) == Next::SkipRestricted {
                skip_restricted = true;
            }
            continue;
        }
        let Some(formulation) = models.for_phase(spec)? else {
            continue;
        };
        // The feasibility phase runs on the first-plan backend when the options name one.
        let first_plan = options
            .distinct_first_plan_backend()
            .filter(|_| spec.kind == PhaseKind::Feasibility)
            .map(|kind| (options.for_first_plan(), kind.backend()));
        let (phase_options, phase_backend): (&PipelineOptions, &dyn Backend) = match &first_plan {
            Some((o, b)) => (o, b.as_ref()),
            None => (options, backend),
        };
        let run = run_phase(
            scenario,
            phase_options,
            spec,
            formulation,
            phase_backend,
            observer,
            &tracker,
            start,
        )?;
        let (stopped, gave_up, status) = (run.stopped, run.gave_up, run.report.status);
        tracker.record(scenario, options, spec, formulation, run);
        if stopped || observer.stop_requested() {
            tracker.stop_reason = Some(StopReason::Interrupted);
            break;
        }
        let at_a_limit = matches!(status, SolveStatus::Feasible | SolveStatus::NoSolution);
        if at_a_limit && tracker.nodes_left(options.node_limit) == Some(0) {
            tracker.stop_reason = Some(StopReason::NodeLimit);
            break;
        }
        match next_after(spec.kind, status, gave_up) {
            Next::Continue => {}
            Next::SkipRestricted => skip_restricted = true,
            Next::Finish => break,
        }
    }
    Ok(tracker.finish(&statistics, backend.name(), start.elapsed().as_secs_f64()))
}

/// The models of one run: the requested formulation, and its restriction, built when a
/// restricted phase first needs it (a probe that finishes needs none).
struct Formulations<'s> {
    scenario: &'s Scenario,
    requested: FormulationOptions,
    full: Formulation,
    /// `None` until needed; the inner `None` when the restriction's encodings reject the
    /// scenario's data at k = 0 (the restricted phases are then skipped; the full model still
    /// runs).
    restricted: Option<Option<Formulation>>,
}

impl<'s> Formulations<'s> {
    /// The formulation `spec` solves; `None` if it is a restriction the scenario's data rule out.
    fn for_phase(&mut self, spec: &PhaseSpec) -> Result<Option<&Formulation>, PipelineError> {
        if spec.kind.solves_full_model() || spec.formulation == self.requested {
            return Ok(Some(&self.full));
        }
        if self.restricted.is_none() {
            self.restricted = Some(formulate_if_start_fits(self.scenario, &spec.formulation)?);
        }
        Ok(self.restricted.as_ref().and_then(Option::as_ref))
    }
}

/// `scenario` formulated with `options`, or `None` when those encodings reject the scenario's
/// data at k = 0 (a restriction the start rules out: its phases are skipped, nothing fails).
pub(super) fn formulate_if_start_fits(
    scenario: &Scenario,
    options: &FormulationOptions,
) -> Result<Option<Formulation>, PipelineError> {
    match formulate(scenario, options) {
        Ok(f) => Ok(Some(f)),
        Err(FormulationError::InitialDataRejected(_)) => Ok(None),
        Err(e) => Err(e.into()),
    }
}

/// One phase as it ran: its solver report and what its observer recorded.
pub(super) struct PhaseRun {
    /// The solver's report (with the solution vector).
    pub report: SolveReport,
    /// Seconds since the pipeline started when the phase began.
    pub offset_s: f64,
    /// Whether a MIP start was handed to the solver.
    pub mip_start: bool,
    /// The phase's incumbents.
    pub incumbents: Vec<IncumbentRecord>,
    /// The best plan verified while it ran.
    pub in_flight: Option<(Plan, VerifyReport)>,
    /// When the first plan verified while it ran passed.
    pub first_verified_s: Option<f64>,
    /// The user asked to stop the pipeline.
    pub stopped: bool,
    /// The phase was given up for having no plan by its give-up time.
    pub gave_up: bool,
    /// The mission bounds its observer derived while it ran (queue phases; see [`MissionBound`]).
    pub bounds: Vec<PipelineTracePoint>,
}

/// Solves one phase of `formulation` as `spec` says: its budget from the time left since
/// `start`, the best plan so far as MIP start where the spec takes one, one solve with `backend`
/// or a seed portfolio of `options.backend`; incumbents the backend hands over are verified as
/// they arrive.
#[allow(clippy::too_many_arguments)]
pub(super) fn run_phase(
    scenario: &Scenario,
    options: &PipelineOptions,
    spec: &PhaseSpec,
    formulation: &Formulation,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    tracker: &Tracker,
    start: Instant,
) -> Result<PhaseRun, PipelineError> {
    // The feasibility phase solves with a zero objective: every feasible point is optimal, so it
    // ends at its first plan, found by a search that only looks for feasibility.
    let zero_objective;
    let model: &MilpModel = if spec.kind.zero_objective() {
        zero_objective = formulation.model.with_zero_objective();
        &zero_objective
    } else {
        &formulation.model
    };
    let elapsed = start.elapsed();
    let limits = spec.budget.limits(options.time_limit, elapsed);
    let mip_start = phase_mip_start(spec, formulation, tracker);
    let has_mip_start = mip_start.is_some();
    let solve_options = SolveOptions {
        time_limit: Some(limits.time_limit),
        relative_gap: options.relative_gap,
        threads: options.threads,
        seed: spec.seed,
        verbosity: options.verbosity,
        mip_start,
        node_limit: tracker.nodes_left(options.node_limit),
        memory_limit: options.memory_limit,
        ..SolveOptions::default()
    };
    let offset_s = elapsed.as_secs_f64();
    let mut phase_observer = observe_phase(
        observer,
        spec,
        (scenario, formulation, options),
        tracker,
        limits,
        offset_s,
        None,
    );
    write_model(options, spec.name(), model)?;
    // A portfolio of one is one solve (as `solve_portfolio` would run it); larger ones need a
    // backend per thread, built from the kind.
    let report = match spec.solver {
        PhaseSolver::Single | PhaseSolver::Portfolio { members: ..=1 } => {
            backend.solve(model, &solve_options, &mut phase_observer)?
        }
        PhaseSolver::Portfolio { members } => solve_portfolio(
            options.backend,
            model,
            &solve_options,
            members,
            &mut phase_observer,
        )?,
    };
    let seen = phase_observer.finish();
    Ok(PhaseRun {
        report,
        offset_s,
        mip_start: has_mip_start,
        incumbents: seen.incumbents,
        in_flight: seen.in_flight,
        first_verified_s: seen.first_verified_s,
        stopped: seen.stopped,
        gave_up: seen.gave_up,
        bounds: seen.bounds,
    })
}

/// Runs the receding-horizon planner as the phase `spec` (its budget from the time left since
/// `start`) and records it in `tracker`. Returns whether the user stopped the run (the stop
/// reason is then set) and the phase's status.
pub(super) fn run_receding_phase(
    scenario: &Scenario,
    options: &PipelineOptions,
    spec: &PhaseSpec,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    tracker: &mut Tracker,
    start: Instant,
) -> Result<(bool, SolveStatus), PipelineError> {
    let offset_s = start.elapsed().as_secs_f64();
    let limits = spec.budget.limits(options.time_limit, start.elapsed());
    let deadline = Instant::now() + limits.time_limit;
    let run = receding::run_receding(
        spec.name(),
        scenario,
        options,
        &FamilySet::builtin(),
        backend,
        observer,
        start,
        deadline,
    )?;
    let (stopped, status) = (run.stopped, run.report.status);
    tracker.record_receding(spec, run, offset_s);
    let stopped = stopped || observer.stop_requested();
    if stopped {
        tracker.stop_reason = Some(StopReason::Interrupted);
    }
    Ok((stopped, status))
}

/// The MIP start `spec` gets: the best verified plan encoded in `formulation`, where the spec
/// takes one and the plan encodes.
fn phase_mip_start(
    spec: &PhaseSpec,
    formulation: &Formulation,
    tracker: &Tracker,
) -> Option<MipStart> {
    match (spec.mip_start, tracker.best_plan()) {
        (MipStartRule::BestPlan, Some(plan)) => formulation.encode(plan).ok().map(MipStart::Full),
        _ => None,
    }
}

/// Announces the phase of `spec` to `observer` and wraps it in the [`PhaseObserver`] that decodes
/// and verifies the incumbents the phase's solves hand over.
fn observe_phase<'a>(
    observer: &'a mut dyn PipelineObserver,
    spec: &PhaseSpec,
    (scenario, formulation, options): (&'a Scenario, &'a Formulation, &'a PipelineOptions),
    tracker: &Tracker,
    limits: super::planner::PhaseLimits,
    offset_s: f64,
    mission_bound: Option<MissionBound>,
) -> PhaseObserver<'a> {
    observer.phase_started(spec.name(), &formulation.statistics());
    PhaseObserver::new(
        observer,
        PhaseContext {
            phase: spec.name(),
            offset_s,
            scenario,
            formulation,
            verify: &options.verify,
            prior_best: tracker.best_objective(),
            feasibility: spec.kind.zero_objective(),
            limits,
            mission_bound,
        },
    )
}

/// One item of a queue phase: the phase formulation's model with column bounds tightened (built
/// when the item starts, [`rccs_backends::queue::QueueItem::bounds`]), and whether the best plan
/// so far may be its MIP start (it satisfies the item's column bounds).
pub(super) struct QueueModel {
    /// The bounds tightened on the phase formulation's model.
    pub bounds: Vec<(VarId, f64, f64)>,
    /// Whether the best plan's encoding fits it.
    pub takes_start: bool,
    /// The longest it may run (`None`: the phase's budget).
    pub time_limit: Option<std::time::Duration>,
}

/// Solves the `items` of one phase as a work queue on `workers` threads
/// ([`rccs_backends::queue::solve_queue`]), every incumbent verified as it arrives as in
/// [`run_phase`] (the items share `formulation`'s columns, so any item's solution decodes as a plan
/// of it). The phase's report is the best item's, with the nodes of all; the per-item reports and
/// cutoffs come back beside it for the caller, who knows what the items mean.
#[allow(clippy::too_many_arguments)]
pub(super) fn run_queue_phase(
    scenario: &Scenario,
    options: &PipelineOptions,
    spec: &PhaseSpec,
    formulation: &Formulation,
    items: &[QueueModel],
    workers: usize,
    mission_bound: Option<MissionBound>,
    observer: &mut dyn PipelineObserver,
    tracker: &Tracker,
    start: Instant,
) -> Result<(PhaseRun, rccs_backends::queue::QueueReport), PipelineError> {
    let elapsed = start.elapsed();
    let limits = spec.budget.limits(options.time_limit, elapsed);
    let mip_start = phase_mip_start(spec, formulation, tracker);
    let solve_options = SolveOptions {
        time_limit: Some(limits.time_limit),
        relative_gap: options.relative_gap,
        threads: 1,
        seed: spec.seed,
        verbosity: options.verbosity,
        node_limit: tracker.nodes_left(options.node_limit),
        memory_limit: options.memory_limit,
        objective_cutoff: tracker.best_objective(),
        ..SolveOptions::default()
    };
    if options.write_models.is_some() {
        for (k, item) in items.iter().enumerate() {
            // An item whose bounds are empty is the worker's error to report, not a file.
            if let Ok(model) = formulation.model.with_tightened_bounds(&item.bounds) {
                write_model(options, &format!("{}-item{k}", spec.name()), &model)?;
            }
        }
    }
    let queue: Vec<rccs_backends::queue::QueueItem<'_>> = items
        .iter()
        .map(|i| rccs_backends::queue::QueueItem {
            model: &formulation.model,
            bounds: &i.bounds,
            mip_start: if i.takes_start {
                mip_start.as_ref()
            } else {
                None
            },
            time_limit: i.time_limit,
        })
        .collect();
    let offset_s = elapsed.as_secs_f64();
    let mut phase_observer = observe_phase(
        observer,
        spec,
        (scenario, formulation, options),
        tracker,
        limits,
        offset_s,
        mission_bound,
    );
    let t0 = Instant::now();
    let out = rccs_backends::queue::solve_queue(
        options.backend,
        &queue,
        &solve_options,
        workers,
        &mut phase_observer,
    )?;
    let seen = phase_observer.finish();
    // The item with the best objective (in the model's sense).
    let sign = match formulation.model.objective().sense {
        Sense::Minimize => 1.0,
        Sense::Maximize => -1.0,
    };
    let best = out
        .reports
        .iter()
        .flatten()
        .filter_map(|r| Some((r, sign * r.objective?)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(r, _)| r);
    let settled = out.reports.iter().all(|r| {
        r.as_ref()
            .is_some_and(|r| matches!(r.status, SolveStatus::Optimal | SolveStatus::Infeasible))
    });
    let report = SolveReport {
        backend: options.backend.as_str().to_string(),
        status: match (settled, best.is_some()) {
            (true, true) => SolveStatus::Optimal,
            (true, false) => SolveStatus::Infeasible,
            (false, true) => SolveStatus::Feasible,
            (false, false) => SolveStatus::NoSolution,
        },
        x: best.and_then(|r| r.x.clone()),
        objective: best.and_then(|r| r.objective),
        bound: None,
        gap: None,
        nodes: out
            .reports
            .iter()
            .flatten()
            .map(|r| r.nodes)
            .try_fold(0u64, |acc, n| n.map(|n| acc + n)),
        time_s: t0.elapsed().as_secs_f64(),
        time_to_first_s: seen.first_verified_s.map(|t| t - offset_s),
        trace: Vec::new(),
    };
    Ok((
        PhaseRun {
            report,
            offset_s,
            mip_start: mip_start.is_some(),
            incumbents: seen.incumbents,
            in_flight: seen.in_flight,
            first_verified_s: seen.first_verified_s,
            stopped: seen.stopped,
            gave_up: seen.gave_up,
            bounds: seen.bounds,
        },
        out,
    ))
}

/// What the phases found so far: the best verified plan, a rejected one, the full model's bound,
/// the phases, incumbents and trace.
pub(super) struct Tracker {
    sense: Sense,
    best: Option<(Plan, VerifyReport)>,
    rejected: Option<(Plan, VerifyReport)>,
    time_to_first: Option<f64>,
    phases: Vec<PhaseOutcome>,
    incumbents: Vec<IncumbentRecord>,
    trace: Vec<PipelineTracePoint>,
    /// The tightest bound of the full model so far (probe and full phase solve the same model).
    full_bound: Option<f64>,
    /// The last solve of the full model (the probe's or the full phase's) and whether its plan
    /// passed the verifier.
    final_report: Option<(SolveReport, Option<bool>)>,
    /// Why the run ended before its phases did.
    pub(super) stop_reason: Option<StopReason>,
    /// The receding phase's windows.
    receding: Option<RecedingSummary>,
    /// The other receding planner's windows, when two raced.
    receding_race: Option<RecedingSummary>,
    /// `Some(N̄)` when reported plans may have N > N̄ (see [`Tracker::plans_may_exceed`]).
    beyond: Option<usize>,
}

impl Tracker {
    /// Nothing found yet, for a model of objective sense `sense`.
    pub(super) fn new(sense: Sense) -> Tracker {
        Tracker {
            sense,
            best: None,
            rejected: None,
            time_to_first: None,
            phases: Vec::new(),
            incumbents: Vec::new(),
            trace: vec![PipelineTracePoint {
                time_s: 0.0,
                incumbent: None,
                bound: None,
                phase: String::new(),
            }],
            full_bound: None,
            final_report: None,
            receding: None,
            receding_race: None,
            beyond: None,
            stop_reason: None,
        }
    }

    /// Plans of this run may have N > `max_horizon` (a receding plan allowed more steps than the
    /// full model's N̄): the full model's bound and proofs cover only plans with N ≤ N̄, so the
    /// outcome's bound is min(full bound, N̄ + 1) (any longer plan costs more than N̄ + 1, effort
    /// being ≥ 0), an infeasible full model proves nothing, and its optimum is the mission's only
    /// when it costs at most N̄ + 1.
    pub(super) fn plans_may_exceed(&mut self, max_horizon: usize) {
        self.beyond = Some(max_horizon);
    }

    /// Takes in the receding phase: its plan (verified by the planner, against the scenario with
    /// N̄ = its length when it is longer), its windows and its summary report.
    pub(super) fn record_receding(&mut self, spec: &PhaseSpec, run: RecedingRun, offset_s: f64) {
        let name = spec.name();
        let prior_best = self.best_objective();
        if let Some(t) = run.verified_at_s {
            self.time_to_first.get_or_insert(t);
        }
        let verified = match (&run.plan, &run.rejected) {
            (Some(_), _) => Some(true),
            (None, Some(_)) => Some(false),
            (None, None) => None,
        };
        if let Some((plan, check)) = run.plan {
            let objective = plan.objective;
            let time_s = run.verified_at_s.unwrap_or(offset_s + run.report.time_s);
            self.offer(plan, check);
            self.incumbents.push(IncumbentRecord {
                time_s,
                objective,
                phase: name.to_string(),
            });
            self.trace.push(PipelineTracePoint {
                time_s,
                incumbent: Some(prior_best.map_or(objective, |b| b.min(objective))),
                bound: None,
                phase: name.to_string(),
            });
        }
        if let Some(r) = run.rejected {
            self.rejected = Some(r);
        }
        self.phases.push(PhaseOutcome {
            name: name.to_string(),
            formulation: spec.formulation,
            start_s: offset_s,
            mip_start: false,
            report: run.report,
            verified,
            model: run
                .first_window
                .as_ref()
                .map(ModelSummary::new)
                .unwrap_or_default(),
        });
        // Two receding planners may race for the first plan (`pipeline::race`): the outcome's
        // `receding` holds the windows of the first recorded with a plan (both may have one when
        // they finish together), else those of the first recorded, and `receding_race` the
        // other's.
        let first_without_plan = self
            .receding
            .as_ref()
            .is_some_and(|r| r.plan_steps.is_none());
        if self.receding.is_none() {
            self.receding = Some(run.summary);
        } else if run.summary.plan_steps.is_some() && first_without_plan {
            self.receding_race = self.receding.replace(run.summary);
        } else {
            self.receding_race = Some(run.summary);
        }
    }

    /// The nodes a node budget of `limit` leaves after the phases so far (`None` without a
    /// limit). A phase that reports no node count counts none.
    pub(super) fn nodes_left(&self, limit: Option<u64>) -> Option<u64> {
        let used: u64 = self.phases.iter().filter_map(|p| p.report.nodes).sum();
        limit.map(|l| l.saturating_sub(used))
    }

    /// The best verified plan so far.
    pub(super) fn best_plan(&self) -> Option<&Plan> {
        self.best.as_ref().map(|(p, _)| p)
    }

    /// Its objective.
    pub(super) fn best_objective(&self) -> Option<f64> {
        self.best_plan().map(|p| p.objective)
    }

    /// Adds a trace point with a bound that a strategy of its own proved (`+∞` is left out).
    pub(super) fn push_bound(&mut self, time_s: f64, bound: f64, phase: &str) {
        if bound.is_finite() {
            self.trace.push(PipelineTracePoint {
                time_s,
                incumbent: self.best_objective(),
                bound: Some(bound),
                phase: phase.to_string(),
            });
        }
    }

    /// Keeps `plan` if it improves on the best verified plan.
    fn offer(&mut self, plan: Plan, check: VerifyReport) -> bool {
        let better = improves(plan.objective, self.best_objective());
        if better {
            self.best = Some((plan, check));
        }
        better
    }

    /// Takes in one phase: verifies its final solution, merges its plans, incumbents, bound and
    /// trace points, and records its [`PhaseOutcome`].
    pub(super) fn record(
        &mut self,
        scenario: &Scenario,
        options: &PipelineOptions,
        spec: &PhaseSpec,
        formulation: &Formulation,
        run: PhaseRun,
    ) {
        let name = spec.name();
        let feasibility = spec.kind.zero_objective();
        let offset_s = run.offset_s;
        let report = run.report;
        let mut incumbents = run.incumbents;
        // The best verified objective of the earlier phases: this phase's trace points improve on
        // it, never on what the phase itself finds later.
        let prior_best = self.best_objective();
        if let Some(t) = run.first_verified_s {
            self.time_to_first.get_or_insert(t);
        }
        let mut verified = None;
        if let Some(x) = &report.x {
            let plan = formulation.decode(scenario, x);
            let check = verify_plan(scenario, &plan, &options.verify);
            verified = Some(check.is_valid());
            if check.is_valid() {
                if self.offer(plan, check) {
                    self.time_to_first.get_or_insert(offset_s + report.time_s);
                }
            } else {
                self.rejected = Some((plan, check));
            }
        }
        // A feasibility phase's incumbents are recorded with their plan's objective, so one whose
        // backend hands nothing over while solving gets its single record here, when its plan is
        // known (and verified).
        if feasibility && incumbents.is_empty() && verified == Some(true) {
            if let Some(objective) = self.best_objective() {
                incumbents.push(IncumbentRecord {
                    time_s: offset_s + report.time_s,
                    objective,
                    phase: name.to_string(),
                });
            }
        }
        // A plan verified while the phase ran stands in when the final one is missing or worse
        // (for instance rejected by the verifier).
        if let Some((plan, check)) = run.in_flight {
            self.offer(plan, check);
        }
        // A queue phase's mission bounds (valid for the whole mission as its observer derived
        // them), with the incumbent known when each was.
        self.trace.extend(run.bounds);
        for inc in &incumbents {
            self.trace.push(PipelineTracePoint {
                time_s: inc.time_s,
                incumbent: Some(prior_best.map_or(inc.objective, |b| b.min(inc.objective))),
                bound: None,
                phase: name.to_string(),
            });
        }
        if spec.kind.solves_full_model() {
            // The probe's bound holds for the full phase too: the trace shows the tighter one.
            let earlier_bound = self.full_bound;
            for t in &report.trace {
                self.trace.push(PipelineTracePoint {
                    time_s: offset_s + t.time_s,
                    incumbent: match (t.incumbent, prior_best) {
                        (Some(a), Some(b)) => Some(a.min(b)),
                        (a, b) => a.or(b),
                    },
                    bound: tighter_bound(t.bound, earlier_bound, self.sense),
                    phase: name.to_string(),
                });
            }
            self.full_bound = tighter_bound(report.bound, self.full_bound, self.sense);
        }
        let first_record_s = incumbents.first().map(|i| i.time_s - offset_s);
        self.incumbents.extend(incumbents);
        let mut stored = if feasibility {
            feasibility_report(&report, self.best_objective(), first_record_s)
        } else {
            report.clone()
        };
        stored.x = None;
        self.phases.push(PhaseOutcome {
            name: name.to_string(),
            formulation: spec.formulation,
            start_s: offset_s,
            mip_start: run.mip_start,
            report: stored,
            verified,
            model: ModelSummary::new(&formulation.statistics()),
        });
        if spec.kind.solves_full_model() {
            self.final_report = Some((report, verified));
        }
    }

    /// The outcome: the final status and figures of the full model (of size `statistics`), the
    /// phases, incumbents and the trace in time order.
    pub(super) fn finish(
        mut self,
        statistics: &ModelStatistics,
        backend: &str,
        time_s: f64,
    ) -> PlanOutcome {
        self.trace.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        let objective = self.best_objective();
        let mut bound = self.full_bound;
        let mut status = final_status(
            self.final_report.as_ref().map(|(r, v)| (r.status, *v)),
            self.best.is_some(),
        );
        if let Some(nbar) = self.beyond {
            (status, bound) =
                beyond_max_horizon(status, bound, objective, nbar, self.best.is_some());
        }
        let nodes = self
            .phases
            .iter()
            .map(|p| p.report.nodes)
            .sum::<Option<u64>>();
        let plan = self.best_plan().cloned();
        PlanOutcome {
            status,
            stop_reason: self.stop_reason,
            objective,
            bound,
            gap: relative_gap(objective, bound),
            nodes,
            time_s,
            time_to_first_s: self.time_to_first,
            time_to_first_incumbent_s: self
                .incumbents
                .iter()
                .map(|i| i.time_s)
                .min_by(f64::total_cmp),
            horizon: plan.as_ref().map(|p| p.horizon),
            mission_time_s: plan.as_ref().map(|p| p.horizon as f64 * p.sampling_period),
            target_visits: plan.as_ref().map(|p| p.target_visits.clone()),
            verified: plan.is_some(),
            backend: backend.to_string(),
            model: ModelSummary::new(statistics),
            phases: self.phases,
            incumbents: self.incumbents,
            trace: self.trace,
            violations: self
                .rejected
                .as_ref()
                .map(|(_, r)| ViolationRecord::list(r))
                .unwrap_or_default(),
            plan,
            verification: self.best.map(|(_, v)| v),
            rejected: self.rejected,
            receding: self.receding,
            receding_race: self.receding_race,
            horizon_proof: None,
        }
    }
}

/// The status and bound of a run whose plans may have N > `nbar` (see
/// [`Tracker::plans_may_exceed`]), from the full model's `status` and `bound` (which cover
/// N ≤ N̄ only) and the best verified `objective`.
fn beyond_max_horizon(
    status: SolveStatus,
    bound: Option<f64>,
    objective: Option<f64>,
    nbar: usize,
    has_plan: bool,
) -> (SolveStatus, Option<f64>) {
    let longer = (nbar + 1) as f64;
    match status {
        // No plan within N̄: every plan costs at least N̄ + 1.
        SolveStatus::Infeasible => (
            if has_plan {
                SolveStatus::Feasible
            } else {
                SolveStatus::NoSolution
            },
            Some(longer),
        ),
        SolveStatus::Optimal if objective.is_some_and(|o| o <= longer) => {
            (SolveStatus::Optimal, bound.map(|b| b.min(longer)))
        }
        SolveStatus::Optimal => (SolveStatus::Feasible, bound.map(|b| b.min(longer))),
        other => (other, bound.map(|b| b.min(longer))),
    }
}

/// The tighter of two dual bounds of the same model (`None` only if both are).
fn tighter_bound(a: Option<f64>, b: Option<f64>, sense: Sense) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(match sense {
            Sense::Minimize => a.max(b),
            Sense::Maximize => a.min(b),
        }),
        (a, b) => a.or(b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tighter_bound_depends_on_the_sense() {
        assert_eq!(
            tighter_bound(Some(1.0), Some(2.0), Sense::Minimize),
            Some(2.0)
        );
        assert_eq!(
            tighter_bound(Some(1.0), Some(2.0), Sense::Maximize),
            Some(1.0)
        );
        assert_eq!(tighter_bound(None, Some(2.0), Sense::Minimize), Some(2.0));
        assert_eq!(tighter_bound(Some(1.0), None, Sense::Maximize), Some(1.0));
        assert_eq!(tighter_bound(None, None, Sense::Minimize), None);
    }
}
