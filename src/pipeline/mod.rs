//! The plan pipeline: a quick restricted phase finds a verified plan, the full model improves it.
//!
//! [`run_pipeline`] validates nothing itself (it takes a validated [`Scenario`]); it formulates, solves,
//! decodes and **verifies** every plan a backend returns, so the outcome's plan is either verified or
//! reported as rejected.
//!
//! Strategies ([`Strategy`]):
//! - `plain`: one solve of the requested formulation for the whole time limit;
//! - `staged`: phase `fixed-chain` solves a restriction of the same model
//!   ([`planner::restricted_formulation`]: the relays in file order at every step, heading
//!   transitions as adjacency, line of sight by obstacle faces only); its verified plan is encoded
//!   as a MIP start for phase `full`, the requested formulation, which improves it for the rest of
//!   the time. The restriction is a subset of the full model's plans (a segment that one face of
//!   an obstacle separates from it is separated by every safe or sampled encoding too), so its plan
//!   is a valid start and the full model's bound is the one reported;
//! - `feasibility_first`: `staged` preceded by phase `feasibility`, the same restriction
//!   (with `chain = fixed`, the requested model itself, followed by the full phase directly)
//!   with a zero objective ([`rccs_model::ir::MilpModel::with_zero_objective`]): every feasible
//!   point is then optimal, so the solver stops at its first plan, and a search that looks for
//!   feasibility only finds one sooner (on the paper mission several times sooner with HiGHS; see
//!   `docs/measurements.md`). That plan warm-starts the fixed-chain phase, whose plans warm-start
//!   the full model. The feasibility phase runs only on backends where a zero objective does find
//!   plans sooner ([`rccs_backends::Backend::zero_objective_speeds_feasibility`]: HiGHS); on the
//!   others `feasibility_first` is `staged`;
//! - `probe_first` (default): phase `probe` solves the requested model first. A model the solver
//!   can handle on its own gets it unhindered: as soon as the probe has a plan it simply runs on
//!   as the final phase (a small scenario then costs exactly what `plain` costs). Only if it has
//!   no plan after [`PipelineOptions::probe_share`] of the limit (at least
//!   [`PipelineOptions::probe_at_least`]) is it stopped and `feasibility_first`'s phases follow;
//!   its bound, valid for the full model, still counts. The probe needs a backend that can be
//!   stopped while it solves ([`rccs_backends::Backend::honours_stop_requests`]: HiGHS, bnb); a
//!   backend that cannot (CBC, microlp) would lose its whole probe, so there `probe_first` is
//!   `feasibility_first` (on CBC the restricted phases beat its plain solve on every small
//!   scenario; `docs/measurements.md`).
//!
//! The fixed-chain phase's budget adapts: it stops once it has spent
//! [`PipelineOptions::restricted_share`] of the time limit **and** found an incumbent (or proved its
//! optimum); without an incumbent it goes on, up to [`PipelineOptions::full_reserve`] before the end,
//! because on the paper mission a first plan is what the full model cannot find on its own. The
//! feasibility phase ends at its first verified plan (or its proof that the restriction is
//! infeasible, which skips the fixed-chain phase too), or at
//! [`PipelineOptions::feasibility_share`] of the time limit without one.
//!
//! Plans are verified as they arrive when the backend hands its incumbents over while solving
//! (HiGHS, bnb: [`SolveEvent::Incumbent`](rccs_backends::SolveEvent::Incumbent)'s `x`), and at the
//! end of each phase otherwise; the outcome's `time_to_first_s` is the time of the first plan that
//! passed the verifier.
//!
//! Progress goes to a [`PipelineObserver`] (no-op by default): phase starts and every solver event,
//! with times measured from the start of the pipeline.
//!
//! # Stopping early
//!
//! [`PipelineObserver::stop_requested`] is polled while a backend that honours stop requests
//! solves (HiGHS, bnb: the solve ends at once), and before and after every phase (CBC and
//! microlp cannot be stopped while they solve: their running phase ends at its own limit, and no
//! phase follows). The run then ends as a limit would end it, with everything found so far and
//! [`PlanOutcome::stop_reason`] `interrupted`. A node budget
//! ([`PipelineOptions::node_limit`]) is shared by the phases; once used up the run ends with
//! stop reason `node_limit`.
//!
//! # Layout
//!
//! - [`options`]: [`Strategy`], [`PipelineOptions`] (and their validation), [`PipelineError`];
//! - [`planner`]: the pure phase planner — which phases a strategy runs on a backend, their
//!   formulations, budgets, solvers, seeds and MIP-start rules ([`planner::PhasePlan`]), and what
//!   follows a phase ([`planner::next_after`]); no solver involved;
//! - `runner`: executes a phase plan on one scenario, verifies every plan, tracks the bound of the
//!   full model, the incumbents and the trace;
//! - [`outcome`]: the serialisable [`PlanOutcome`] and [`PlanSettings`] that `rccs plan` and
//!   `rccs-bench` embed;
//! - [`observer`]: [`PipelineObserver`], and the adapter from one phase's solver events to it;
//! - [`horizon`]: strategy `horizon`, the decomposition by the mission horizon N and its proof.
//! - `race`: the first-plan race of `receding_first` on large models (the receding planner and
//!   a fixed-chain search side by side: the whole restriction on missions of at most two
//!   windows, else the receding planner on fixed-chain windows; the first verified plan stops
//!   the other).
//!
//! A new strategy that is a sequence of phases over the scenario is a [`Strategy`] variant and a
//! branch of [`planner::PhasePlan::new`]. One that changes the problem it solves (a receding
//! horizon, a decomposition by visit schedule) belongs in a module of its own beside these,
//! reusing the runner's `run_phase` and `Tracker` and returning a [`PlanOutcome`]. A caller can
//! also run a phase plan of its own making, or with a backend of its own (a wrapper that records
//! or scripts solves), with [`run_phase_plan`].
//!
//! ```no_run
//! use rccs::pipeline::{run_pipeline, PipelineOptions};
//! use rccs::scenario::Scenario;
//! let scenario = Scenario::from_file("scenarios/no_relay.toml")?;
//! let outcome = run_pipeline(&scenario, &PipelineOptions::default(), &mut ())?;
//! println!("{} {:?}", outcome.status, outcome.objective);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod horizon;
mod model_files;
pub mod observer;
pub mod options;
pub mod outcome;
pub mod planner;
mod race;
pub mod receding;
mod runner;

pub use observer::PipelineObserver;
pub use options::{
    check_share, DecompositionEncodings, PipelineError, PipelineOptions, ShareError, Strategy,
};
pub use outcome::{
    IncumbentRecord, ModelSummary, PhaseOutcome, PipelineTracePoint, PlanOutcome, PlanSettings,
    StopReason, ViolationRecord,
};
pub use planner::is_full_model_phase;

use planner::{BackendTraits, PhasePlan};
use rccs_backends::Backend;
use rccs_model::scenario::Scenario;
use std::time::Instant;

/// Plans `scenario`: formulate, solve (by the phases of [`PipelineOptions::strategy`]), decode
/// and verify.
pub fn run_pipeline(
    scenario: &Scenario,
    options: &PipelineOptions,
    observer: &mut dyn PipelineObserver,
) -> Result<PlanOutcome, PipelineError> {
    options.validate()?;
    let start = Instant::now();
    let backend = options.backend.backend();
    if options.strategy == Strategy::Horizon {
        return horizon::run_horizon(scenario, options, backend.as_ref(), observer, start);
    }
    let traits = BackendTraits::of(backend.as_ref());
    let mut built = None;
    // receding_first on a model of more than `probe_max_binaries` binaries, on a backend that can
    // be stopped while it solves: the receding plan, then the horizon decomposition (its visit
    // schedules on both cores) instead of one solve of the full model. Receding plans longer than
    // N̄ (`--max-steps`) keep the phase plan, whose bound accounts for them.
    if options.strategy == Strategy::RecedingFirst
        && traits.honours_stop_requests
        && !options.receding.beyond_max_horizon(scenario)
    {
        let full = rccs_model::formulation::formulate_within(
            scenario,
            &options.formulation,
            &options.model_limit,
        )?;
        if full.statistics().total.binary > options.probe_max_binaries
            && full.vars.horizon.is_some()
        {
            let decomposition = options.decomposition.apply(&options.formulation);
            let full = if decomposition == options.formulation {
                full
            } else {
                rccs_model::formulation::formulate_within(
                    scenario,
                    &decomposition,
                    &options.model_limit,
                )?
            };
            return horizon::run_horizon_of(
                scenario,
                options,
                backend.as_ref(),
                observer,
                start,
                full,
                true,
            );
        }
        // A small model keeps the phase plan, on the model just built.
        built = Some(full);
    }
    let plan = PhasePlan::new(options, traits);
    match built {
        Some(full) => runner::run_plan_of(
            scenario,
            options,
            &plan,
            backend.as_ref(),
            observer,
            start,
            full,
        ),
        None => runner::run_plan(scenario, options, &plan, backend.as_ref(), observer, start),
    }
}

/// Runs a given phase plan (for instance one [`PhasePlan::new`] made and a caller changed) on
/// `scenario` with `backend`, which solves every phase except seed portfolios of more than one
/// member (those need a backend per thread and use `options.backend`'s kind). Every plan is
/// verified as in [`run_pipeline`].
pub fn run_phase_plan(
    scenario: &Scenario,
    options: &PipelineOptions,
    plan: &PhasePlan,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
) -> Result<PlanOutcome, PipelineError> {
    options.validate()?;
    runner::run_plan(scenario, options, plan, backend, observer, Instant::now())
}
