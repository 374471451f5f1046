//! The executor: runs every run of an [`ExperimentPlan`] through the plan pipeline, one after the
//! other, and reports to its observers (the shape of argmin's `core::executor::Executor`).
//!
//! ```no_run
//! use rccs_bench::{CheckpointObserver, Executor, Experiment, ObserverMode};
//! let plan = Experiment::load("benches/experiments/quick.toml")?;
//! let mut results = Executor::new(plan)
//!     .add_observer(CheckpointObserver::new("quick.partial.json"), ObserverMode::Always)
//!     .run();
//! rccs_bench::output::write_outputs(&mut results, "bench-out/quick".as_ref())?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Runs are sequential (a benchmark that runs two solvers at once measures their contention); a
//! failing run (a formulation or backend error) is recorded with its error and the experiment goes on.
//!
//! An observer's [`Observe::stop_requested`] (the binary's first Ctrl-C) stops the running run as
//! its time limit would (it is kept, with stop reason `interrupted`) and starts no other; the
//! results list the runs not started ([`Results::not_run`]). [`Executor::resume`] continues such
//! results: it keeps every run that finished and runs the others.

use crate::environment::Environment;
use crate::experiment::{ExperimentPlan, RunSpec};
use crate::observers::{Observe, ObserverMode, Observers, RunProgress};
use crate::record::{Results, RunRecord, SCHEMA_VERSION};
use rccs::backends::{relative_gap, BackendKind, SolveEvent};
use rccs::ir::ModelStatistics;
use rccs::pipeline::{run_pipeline, PipelineObserver, PipelineOptions, PlanSettings};
use std::time::{Duration, Instant};

/// Runs an experiment.
pub struct Executor {
    plan: ExperimentPlan,
    observers: Observers,
    /// Finished runs of an earlier execution, with their plans, by run id.
    kept: Vec<Option<(RunRecord, Option<rccs::plan::Plan>)>>,
}

impl Executor {
    /// An executor for `plan`, with no observer.
    pub fn new(plan: ExperimentPlan) -> Executor {
        Executor {
            plan,
            observers: Observers::new(),
            kept: Vec::new(),
        }
    }

    /// Continues `previous`, the results of an interrupted execution of the same experiment:
    /// its runs that finished (not cut by the interrupt, the same spec and settings) are kept with
    /// their plans, the others run. An error when `previous` is of another experiment.
    pub fn resume(mut self, previous: Results) -> Result<Executor, ResumeError> {
        if previous.experiment != self.plan.experiment {
            return Err(ResumeError::OtherExperiment {
                found: previous.experiment.name.clone(),
                expected: self.plan.experiment.name.clone(),
            });
        }
        let mut kept: Vec<Option<(RunRecord, Option<rccs::plan::Plan>)>> =
            vec![None; self.plan.runs.len()];
        let plans = previous.plans.into_iter().chain(std::iter::repeat(None));
        for (record, plan) in previous.runs.into_iter().zip(plans) {
            let Some(spec) = self.plan.runs.get(record.id) else {
                continue;
            };
            let finished = !record.interrupted()
                && spec
                    .backend_kind()
                    .is_some_and(|b| record.is_run_of(spec, &settings_of(&self.plan, spec, b)));
            if finished {
                let id = record.id;
                kept[id] = Some((record, plan));
            }
        }
        self.kept = kept;
        Ok(self)
    }

    /// How many runs [`Executor::resume`] keeps.
    pub fn kept_runs(&self) -> usize {
        self.kept.iter().flatten().count()
    }

    /// Adds an observer with its [`ObserverMode`].
    #[must_use]
    pub fn add_observer<O: Observe + 'static>(
        mut self,
        observer: O,
        mode: ObserverMode,
    ) -> Executor {
        self.observers.push(observer, mode);
        self
    }

    /// The experiment this executor runs.
    pub fn plan(&self) -> &ExperimentPlan {
        &self.plan
    }

    /// Runs every run in order and returns the results.
    pub fn run(mut self) -> Results {
        let start = Instant::now();
        let mut environment = Environment::start(&self.plan.backends());
        self.observers.observe_init(&self.plan);
        let total = self.plan.runs.len();
        let mut runs = Vec::with_capacity(total);
        let mut plans = Vec::with_capacity(total);
        let mut not_run = Vec::new();
        let mut stopped = false;
        for spec in &self.plan.runs {
            if let Some((record, plan)) = self.kept.get_mut(spec.id).and_then(Option::take) {
                self.observers.observe_run_kept(spec, &record);
                runs.push(record);
                plans.push(plan);
                continue;
            }
            stopped = stopped || self.observers.stop_requested();
            if stopped {
                not_run.push(spec.id);
                continue;
            }
            self.observers.observe_run_start(spec, total);
            let (record, plan) = run_one(&self.plan, spec, &mut self.observers);
            self.observers.observe_run_end(spec, &record);
            stopped = record.interrupted();
            runs.push(record);
            plans.push(plan);
        }
        environment.finish(start.elapsed().as_secs_f64());
        let results = Results {
            schema_version: SCHEMA_VERSION,
            experiment: self.plan.experiment.clone(),
            experiment_origin: self.plan.origin.clone(),
            environment,
            skipped_backends: self.plan.skipped_backends.clone(),
            runs,
            not_run,
            plans,
        };
        self.observers.observe_final(&results);
        results
    }
}

/// Adapts the pipeline's observer to [`RunProgress`] events.
struct RunAdapter<'a> {
    spec: &'a RunSpec,
    observers: &'a mut Observers,
    phase: String,
    best: Option<f64>,
    bound: Option<f64>,
    nodes: Option<u64>,
    index: u64,
    start: Instant,
}

impl RunAdapter<'_> {
    fn emit(&mut self, elapsed_s: f64, new_best: bool) {
        let progress = RunProgress {
            phase: self.phase.clone(),
            elapsed_s,
            incumbent: self.best,
            bound: self.bound,
            gap: relative_gap(self.best, self.bound),
            nodes: self.nodes,
            new_best,
            index: self.index,
        };
        self.index += 1;
        self.observers.observe_progress(self.spec, &progress);
    }
}

impl PipelineObserver for RunAdapter<'_> {
    fn phase_started(&mut self, phase: &str, _statistics: &ModelStatistics) {
        self.phase = phase.to_string();
        self.nodes = None;
        let elapsed_s = self.start.elapsed().as_secs_f64();
        self.emit(elapsed_s, false);
    }

    fn event(&mut self, phase: &str, offset_s: f64, event: &SolveEvent<'_>) {
        // The pipeline minimises; bounds of restricted phases are not bounds of the full model.
        let full = rccs::pipeline::is_full_model_phase(phase);
        match *event {
            SolveEvent::Incumbent {
                time_s, objective, ..
            } => {
                let better = self.best.is_none_or(|b| objective < b);
                if better {
                    self.best = Some(objective);
                }
                self.emit(offset_s + time_s, better);
            }
            SolveEvent::Bound { time_s, bound } => {
                if full {
                    self.bound = Some(bound);
                }
                self.emit(offset_s + time_s, false);
            }
            SolveEvent::Tick {
                time_s,
                bound,
                nodes,
                ..
            } => {
                if full && bound.is_some() {
                    self.bound = bound;
                }
                self.nodes = nodes;
                self.emit(offset_s + time_s, false);
            }
            SolveEvent::Started { .. } | SolveEvent::Finished { .. } => {}
        }
    }

    fn stop_requested(&mut self) -> bool {
        self.observers.stop_requested()
    }
}

/// Why [`Executor::resume`] refused earlier results.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ResumeError {
    /// The results are of another experiment (or the experiment file changed since).
    #[error(
        "the results are of experiment '{found}' as it was then, not of '{expected}' as it is now \
         (the experiment file changed, or this is another experiment's directory); run it again \
         without --resume"
    )]
    OtherExperiment {
        /// The results' experiment name.
        found: String,
        /// This experiment's name.
        expected: String,
    },
}

/// The settings `spec` runs with on `backend`.
fn settings_of(plan: &ExperimentPlan, spec: &RunSpec, backend: BackendKind) -> PlanSettings {
    let options = pipeline_options(plan, spec, backend);
    PlanSettings::new(&plan.scenarios[spec.scenario_index].scenario.name, &options)
}

/// The pipeline options of one run on `backend`: the spec's limit, seed, formulation and variant,
/// the experiment's gap, threads and shares.
fn pipeline_options(
    plan: &ExperimentPlan,
    spec: &RunSpec,
    backend: BackendKind,
) -> PipelineOptions {
    let e = &plan.experiment;
    PipelineOptions {
        backend,
        time_limit: Duration::from_secs_f64(spec.time_limit_s),
        relative_gap: e.relative_gap,
        threads: e.threads,
        seed: spec.seed,
        formulation: spec.formulation_options,
        decomposition: e.decomposition,
        strategy: spec.variant,
        restricted_share: e.restricted_share,
        feasibility_share: e.feasibility_share,
        probe_share: e.probe_share,
        full_reserve: e.full_reserve,
        restricted_portfolio: e.restricted_portfolio,
        first_plan_backend: e
            .first_plan_backend
            .as_deref()
            .and_then(|name| name.parse().ok()),
        ..PipelineOptions::default()
    }
}

/// Runs one spec: the pipeline with the run's options, then the record.
fn run_one(
    plan: &ExperimentPlan,
    spec: &RunSpec,
    observers: &mut Observers,
) -> (RunRecord, Option<rccs::plan::Plan>) {
    let loaded = &plan.scenarios[spec.scenario_index];
    let Some(backend) = spec.backend_kind() else {
        // Resolving the experiment checked every backend against this build: only a hand-made
        // plan gets here. Its settings name the backend it asked for.
        let options = pipeline_options(plan, spec, BackendKind::default());
        let mut settings = PlanSettings::new(&loaded.scenario.name, &options);
        settings.backend.clone_from(&spec.backend);
        let mut record = RunRecord::from_spec(spec, &loaded.file, settings);
        record.error = Some(format!(
            "backend '{}' is not compiled into this build",
            spec.backend
        ));
        return (record, None);
    };
    let options = pipeline_options(plan, spec, backend);
    let settings = PlanSettings::new(&loaded.scenario.name, &options);
    let mut record = RunRecord::from_spec(spec, &loaded.file, settings);
    let mut adapter = RunAdapter {
        spec,
        observers,
        phase: String::new(),
        best: None,
        bound: None,
        nodes: None,
        index: 0,
        start: Instant::now(),
    };
    match run_pipeline(&loaded.scenario, &options, &mut adapter) {
        Ok(mut outcome) => {
            let plan = outcome.take_plan();
            record.outcome = Some(outcome);
            (record, plan)
        }
        Err(err) => {
            record.error = Some(err.to_string());
            (record, None)
        }
    }
}
