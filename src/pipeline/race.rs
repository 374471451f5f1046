//! The first-plan race of `receding_first` on large models: the receding-horizon planner and a
//! second first-plan search side by side on two cores, the first verified plan ending both.
//!
//! The receding planner needs no big model and finds good plans when the mission leaves it room,
//! but it cannot find one when the scenario's N̄ is (nearly) the least horizon a plan needs: its
//! windows see a few steps ahead, and a plan that must be optimal in its step count is what they
//! cannot promise (on the paper mission, N̄ = N* = 8, every receding run ends without a plan).
//! What runs beside it ([`RaceSide`]) depends on the mission's length:
//!
//! - **At most two windows long** (N̄ ≤ 2H, [`RaceSide::for_mission`]): the fixed-chain
//!   restriction of the whole model with a zero objective ([`PhaseKind::Feasibility`], as in
//!   strategy `feasibility_first`; its plans are plans of the mission). Such a model is not much
//!   larger than two windows, and it finds the paper mission's plan in seconds.
//! - **Longer**: the receding planner again, on the restriction's encodings (fixed chain, faces,
//!   adjacency: [`PhaseKind::RecedingRestricted`]). The whole restriction of a long mission finds
//!   nothing in time (no plan within 30 s on any of the 24 `scaling-30s` missions, 1198 to 10849
//!   binaries), while fixed-chain windows are smaller and easier than free-chain ones: where the
//!   free planner's windows cannot improve on standing still before their time cap, the
//!   fixed-chain planner often gets through (measured in `docs/measurements.md`). Every window
//!   of either planner starts from a state whose chain is its own (the fixed planner's is the
//!   file order from the start on), so both plans are plans of the mission.
//!
//! Neither entrant is known to win in advance, so both run: the receding planner on the calling
//! thread with the pipeline's backend, the side on a second thread with a backend of its own
//! ([`PipelineOptions::first_plan_kind`]). The first verified plan stops the other (a backend
//! that honours stop requests ends at once); an entrant that ends without a plan leaves the other
//! running until its own end. Both phases are recorded, in that order, with what they found.
//!
//! On a backend whose search gains nothing from a zero objective
//! ([`rccs_backends::Backend::zero_objective_speeds_feasibility`] false: bnb) the restriction runs
//! with its objective and ends at its first plan ([`PhaseKind::Restricted`] with a zero soft
//! share).
//!
//! The side's events reach the pipeline's observer from the calling thread (its phase start and
//! its verified plans, passed through a channel and handed on whenever the receding planner's
//! solver polls for a stop, and while the calling thread waits for the side); a user's stop
//! request ends both.

use super::observer::PipelineObserver;
use super::outcome::StopReason;
use super::planner::{Budget, PhaseKind, PhaseSolver, PhaseSpec};
use super::receding;
use super::runner::{run_phase, PhaseRun, Tracker};
use super::{PipelineError, PipelineOptions};
use rccs_backends::{Backend, SolveEvent};
use rccs_model::formulation::{DynamicsEncoding, FamilySet, Formulation, FormulationOptions};
use rccs_model::ir::ModelStatistics;
use rccs_model::scenario::Scenario;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// What the side thread tells the calling thread's observer.
enum SideMessage {
    PhaseStarted(&'static str, Box<ModelStatistics>),
    PlanVerified(&'static str, f64, f64),
}

/// The side thread's observer: forwards what the user sees, notes a verified plan, stops when
/// told to.
struct SideObserver<'a> {
    phase: &'static str,
    found: &'a AtomicBool,
    stop: &'a AtomicBool,
    tx: mpsc::Sender<SideMessage>,
}

impl PipelineObserver for SideObserver<'_> {
    fn phase_started(&mut self, _phase: &str, statistics: &ModelStatistics) {
        let _ = self.tx.send(SideMessage::PhaseStarted(
            self.phase,
            Box::new(statistics.clone()),
        ));
    }

    fn plan_verified(&mut self, _phase: &str, time_s: f64, objective: f64) {
        self.found.store(true, Ordering::Relaxed);
        let _ = self
            .tx
            .send(SideMessage::PlanVerified(self.phase, time_s, objective));
    }

    fn stop_requested(&mut self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// The calling thread's observer during the race: the pipeline's, with the side thread's
/// messages handed on, and a stop once the side has a verified plan.
struct RaceObserver<'a> {
    inner: &'a mut dyn PipelineObserver,
    found: &'a AtomicBool,
    rx: mpsc::Receiver<SideMessage>,
    /// The user asked to stop (through `inner`).
    user_stop: bool,
}

impl RaceObserver<'_> {
    /// Hands the side thread's messages so far to the pipeline's observer.
    fn drain(&mut self) {
        while let Ok(message) = self.rx.try_recv() {
            match message {
                SideMessage::PhaseStarted(phase, statistics) => {
                    self.inner.phase_started(phase, &statistics)
                }
                SideMessage::PlanVerified(phase, time_s, objective) => {
                    self.inner.plan_verified(phase, time_s, objective)
                }
            }
        }
    }

    /// Polls the user's stop request.
    fn user_stopped(&mut self) -> bool {
        self.user_stop = self.user_stop || self.inner.stop_requested();
        self.user_stop
    }
}

impl PipelineObserver for RaceObserver<'_> {
    fn phase_started(&mut self, phase: &str, statistics: &ModelStatistics) {
        self.drain();
        self.inner.phase_started(phase, statistics);
    }

    fn event(&mut self, phase: &str, offset_s: f64, event: &SolveEvent<'_>) {
        self.drain();
        self.inner.event(phase, offset_s, event);
    }

    fn plan_verified(&mut self, phase: &str, time_s: f64, objective: f64) {
        self.drain();
        self.inner.plan_verified(phase, time_s, objective);
    }

    fn stop_requested(&mut self) -> bool {
        self.drain();
        self.user_stopped() || self.found.load(Ordering::Relaxed)
    }
}

/// What races the receding planner for the first plan (see the module docs).
pub(super) enum RaceSide<'a> {
    /// The restriction of the whole model, phase `spec` on the model `model` (built with
    /// `spec`'s formulation).
    Restriction {
        /// The phase.
        spec: PhaseSpec,
        /// Its model.
        model: &'a Formulation,
    },
    /// The receding planner with `spec`'s formulation (the restriction's encodings).
    Receding {
        /// The phase ([`PhaseKind::RecedingRestricted`]).
        spec: PhaseSpec,
    },
}

impl RaceSide<'_> {
    /// Whether the side of `scenario`'s race is the whole restriction (N̄ ≤ 2H, H the receding
    /// window; the paper mission's N̄ = 8 with the default H = 4) rather than the fixed-chain
    /// receding planner.
    pub(super) fn whole_restriction(scenario: &Scenario, options: &PipelineOptions) -> bool {
        scenario.params.max_horizon <= 2 * options.receding.window
    }

    /// The side's phase.
    fn spec(&self) -> &PhaseSpec {
        match self {
            RaceSide::Restriction { spec, .. } | RaceSide::Receding { spec } => spec,
        }
    }
}

/// The whole restriction's phase in the race: with a zero objective where that speeds the
/// backend's first plan, else with its objective, ending at its first plan; either until
/// `end_share` of the limit. Its dynamics are the indicator rows whatever the requested encoding:
/// the hull's extra columns find the first plan later (4.8 s against 1.4–1.8 s on the paper
/// mission's restriction, `docs/formulations.md`), and the plan, a plan of the mission, is a MIP
/// start of any encoding.
pub(super) fn side_spec(
    options: &PipelineOptions,
    zero_objective: bool,
    end_share: f64,
) -> PhaseSpec {
    let kind = if zero_objective {
        PhaseKind::Feasibility
    } else {
        PhaseKind::Restricted
    };
    let formulation = FormulationOptions {
        dynamics: DynamicsEncoding::BigM,
        ..super::planner::restricted_formulation(&options.formulation)
    };
    race_phase(kind, formulation, options, end_share)
}

/// The fixed-chain receding planner's phase in the race, until `end_share` of the limit: the
/// requested formulation with the restriction's chain, line-of-sight and heading encodings.
pub(super) fn receding_side_spec(options: &PipelineOptions, end_share: f64) -> PhaseSpec {
    let formulation = super::planner::restricted_formulation(&options.formulation);
    race_phase(
        PhaseKind::RecedingRestricted,
        formulation,
        options,
        end_share,
    )
}

/// A phase of the race: `kind` on `formulation`, one solve with the pipeline's seed, until
/// `end_share` of the limit (no earlier soft end), with `kind`'s MIP-start rule.
pub(super) fn race_phase(
    kind: PhaseKind,
    formulation: FormulationOptions,
    options: &PipelineOptions,
    end_share: f64,
) -> PhaseSpec {
    PhaseSpec {
        kind,
        formulation,
        budget: Budget::Shares {
            end_share,
            soft_share: 0.0,
        },
        solver: PhaseSolver::Single,
        seed: options.seed,
        mip_start: kind.mip_start(),
        max_binaries: None,
        min_binaries: None,
    }
}

/// What the side thread ran: a phase on the restriction's model, or the receding planner.
enum SideRun<'a> {
    Phase(Box<PhaseRun>, &'a Formulation),
    Receding(Box<receding::RecedingRun>),
}

/// Runs the receding phase `receding_spec` and `side` side by side, until the first verified
/// plan or the end of both (see the module docs), and records both in `tracker`. Returns whether
/// the user stopped the run (the stop reason is then set).
#[allow(clippy::too_many_arguments)]
pub(super) fn race_first_plan(
    scenario: &Scenario,
    options: &PipelineOptions,
    receding_spec: &PhaseSpec,
    side: &RaceSide<'_>,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    tracker: &mut Tracker,
    start: Instant,
) -> Result<bool, PipelineError> {
    let found = AtomicBool::new(false);
    let stop_side = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel();
    let offset_s = start.elapsed().as_secs_f64();
    let limits = receding_spec
        .budget
        .limits(options.time_limit, start.elapsed());
    let deadline = Instant::now() + limits.time_limit;
    let side_spec = side.spec();
    let mut race_observer = RaceObserver {
        inner: observer,
        found: &found,
        rx,
        user_stop: false,
    };
    let (receding_run, side_run) = std::thread::scope(|scope| {
        let side = scope.spawn(|| -> Result<SideRun<'_>, PipelineError> {
            let side_options = options.for_first_plan();
            let side_backend = side_options.backend.backend();
            let mut side_observer = SideObserver {
                phase: side_spec.name(),
                found: &found,
                stop: &stop_side,
                tx,
            };
            match side {
                RaceSide::Restriction { spec, model } => {
                    // The side phase is the first of the run: no plan to start from.
                    let empty = Tracker::new(model.model.objective().sense);
                    run_phase(
                        scenario,
                        &side_options,
                        spec,
                        model,
                        side_backend.as_ref(),
                        &mut side_observer,
                        &empty,
                        start,
                    )
                    .map(|run| SideRun::Phase(Box::new(run), model))
                }
                RaceSide::Receding { spec } => {
                    let side_options = PipelineOptions {
                        formulation: spec.formulation,
                        ..side_options
                    };
                    receding::run_receding(
                        spec.name(),
                        scenario,
                        &side_options,
                        &FamilySet::builtin(),
                        side_backend.as_ref(),
                        &mut side_observer,
                        start,
                        deadline,
                    )
                    .map(|run| SideRun::Receding(Box::new(run)))
                }
            }
        });
        let receding_run = receding::run_receding(
            receding_spec.name(),
            scenario,
            options,
            &FamilySet::builtin(),
            backend,
            &mut race_observer,
            start,
            deadline,
        );
        // A plan (or an error) ends the side at once; without one the side runs on to its end.
        if !matches!(&receding_run, Ok(run) if run.plan.is_none()) {
            stop_side.store(true, Ordering::Relaxed);
        }
        while !side.is_finished() {
            race_observer.drain();
            if race_observer.user_stopped() {
                stop_side.store(true, Ordering::Relaxed);
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        let side_run = side.join();
        race_observer.drain();
        (receding_run, side_run)
    });
    let receding_run = receding_run?;
    let side_run = match side_run {
        Ok(run) => run?,
        Err(panic) => std::panic::resume_unwind(panic),
    };
    let user_stop = race_observer.user_stopped();
    // A receding planner stopped by the other entrant's plan, not by the user.
    let stopped_by = |mut run: receding::RecedingRun, winner: &PhaseSpec| {
        if run.stopped && !user_stop {
            run.stopped = false;
            run.summary.ended = format!("stopped: phase {} found a plan first", winner.name());
        }
        run
    };
    tracker.record_receding(receding_spec, stopped_by(receding_run, side_spec), offset_s);
    match side_run {
        SideRun::Phase(run, model) => tracker.record(scenario, options, side_spec, model, *run),
        SideRun::Receding(run) => {
            tracker.record_receding(side_spec, stopped_by(*run, receding_spec), offset_s)
        }
    }
    if user_stop {
        tracker.stop_reason = Some(StopReason::Interrupted);
    }
    Ok(user_stop)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missions_of_at_most_two_windows_race_the_whole_restriction() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper_4x3.toml");
        let paper = Scenario::from_file(path).expect("the paper mission parses");
        let options = PipelineOptions::default();
        let h = options.receding.window;
        assert!(RaceSide::whole_restriction(
            &paper.with_max_horizon(2 * h),
            &options
        ));
        assert!(RaceSide::whole_restriction(
            &paper.with_max_horizon(h),
            &options
        ));
        assert!(!RaceSide::whole_restriction(
            &paper.with_max_horizon(2 * h + 1),
            &options
        ));
        // Longer windows make longer missions "short".
        let longer = PipelineOptions {
            receding: receding::RecedingOptions {
                window: 6,
                longest_window: 8,
                ..options.receding
            },
            ..PipelineOptions::default()
        };
        assert!(RaceSide::whole_restriction(
            &paper.with_max_horizon(12),
            &longer
        ));
        // The fixed-chain planner's phase keeps the requested formulation but for the
        // restriction's encodings.
        let spec = receding_side_spec(&options, 0.9);
        assert_eq!(spec.kind, PhaseKind::RecedingRestricted);
        assert_eq!(
            spec.formulation,
            super::super::planner::restricted_formulation(&options.formulation)
        );
    }
}
