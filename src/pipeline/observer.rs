//! Observing a run: the public [`PipelineObserver`], and the adapter that turns one phase's solver
//! events into pipeline events, records the phase's incumbents, verifies the ones the backend hands
//! over, and ends the phase at its soft limit or when the probe gives up.

use super::outcome::{improves, IncumbentRecord, PipelineTracePoint};
use super::planner::PhaseLimits;
use rccs_backends::{SolveEvent, SolveObserver, SolveReport};
use rccs_model::formulation::Formulation;
use rccs_model::ir::ModelStatistics;
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, VerifyReport};
use std::time::Instant;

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
    /// A plan found during `phase` passed the verifier, `time_s` seconds after the pipeline
    /// started, with this objective (only backends that hand their incumbents over while solving
    /// report these; every phase's final plan is verified when the phase ends).
    fn plan_verified(&mut self, phase: &str, time_s: f64, objective: f64) {
        let _ = (phase, time_s, objective);
    }
    /// Polled during solves; `true` stops the current phase and the pipeline.
    fn stop_requested(&mut self) -> bool {
        false
    }
}

impl PipelineObserver for () {}

/// A feasibility phase's report as observers and `report.json` see it: its solver objective (0)
/// and bound mean nothing for the mission, so the objective is the verified plan's (if any), the
/// time to the first incumbent that of the first recorded plan (phase-local seconds), and bound,
/// gap and trace are left out.
pub(super) fn feasibility_report(
    report: &SolveReport,
    plan_objective: Option<f64>,
    first_record_s: Option<f64>,
) -> SolveReport {
    SolveReport {
        objective: plan_objective,
        bound: None,
        gap: None,
        time_to_first_s: first_record_s,
        trace: Vec::new(),
        ..report.clone()
    }
}

/// Adapts a [`PipelineObserver`] to one phase's [`SolveObserver`], recording incumbents and
/// verifying, as they arrive, the ones whose solution the backend hands over.
pub(super) struct PhaseObserver<'a> {
    inner: &'a mut dyn PipelineObserver,
    phase: &'a str,
    offset_s: f64,
    incumbents: Vec<IncumbentRecord>,
    scenario: &'a Scenario,
    formulation: &'a Formulation,
    verify: &'a VerifyOptions,
    /// Objective to beat (the best verified plan of the earlier phases).
    prior_best: Option<f64>,
    /// The best plan verified during the phase, its report and when (seconds since the pipeline
    /// started) the first one was.
    in_flight: Option<(Plan, VerifyReport)>,
    first_verified_s: Option<f64>,
    /// A feasibility phase: the solver's objective values are not the mission's, so incumbents
    /// are passed on with their verified plan's objective and bounds are not passed on.
    feasibility: bool,
    /// The user (through the pipeline observer) asked to stop everything.
    stopped: bool,
    /// Phase-local time (s) after which the phase ends as soon as it has an incumbent.
    soft_limit_s: Option<f64>,
    /// When the phase started.
    phase_start: Instant,
    /// The phase ended early by its soft limit (not a user stop).
    soft_stopped: bool,
    /// Phase-local time (s) after which the phase ends if it has no incumbent (the probe).
    no_plan_limit_s: Option<f64>,
    /// The phase ended by `no_plan_limit_s`.
    gave_up: bool,
    /// How the solver's bounds become the mission's (`None`: passed on as they come).
    mission_bound: Option<MissionBound>,
    /// The mission bounds passed on so far, as trace points (with `mission_bound` only).
    bounds: Vec<PipelineTracePoint>,
}

/// How the bound of a phase that solves part of the mission (a minimisation) becomes a bound of
/// the whole mission: every plan of the part costs at least `floor` (its trivial bound, or what
/// earlier solves of it proved), every other plan at least `outer` (what the rest of the
/// decomposition proved), so a solver bound b of the part gives the mission
/// min(outer, max(b, floor)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct MissionBound {
    /// The least bound of the plans outside the part (+∞ when there are none).
    pub outer: f64,
    /// The trivial bound of the part's plans.
    pub floor: f64,
}

impl MissionBound {
    /// The mission's bound given the part's solver bound `bound`.
    pub(super) fn of(&self, bound: f64) -> f64 {
        self.outer.min(bound.max(self.floor))
    }
}

/// Where a phase observer reads its phase: the phase, the model it solves and what it must beat.
pub(super) struct PhaseContext<'a> {
    /// The phase's name.
    pub phase: &'a str,
    /// Its start, seconds since the pipeline started.
    pub offset_s: f64,
    /// The scenario (to decode and verify plans).
    pub scenario: &'a Scenario,
    /// The formulation whose solutions the backend hands over.
    pub formulation: &'a Formulation,
    /// The verifier's options.
    pub verify: &'a VerifyOptions,
    /// The best verified objective of the earlier phases.
    pub prior_best: Option<f64>,
    /// The phase solves with a zero objective (its solver objectives are not the mission's).
    pub feasibility: bool,
    /// Its soft and give-up limits.
    pub limits: PhaseLimits,
    /// How its solver's bounds become the mission's (`None`: passed on as they come).
    pub mission_bound: Option<MissionBound>,
}

/// What a phase observer saw, once the solve returned.
pub(super) struct PhaseObservation {
    /// The phase's incumbents (times since the pipeline started).
    pub incumbents: Vec<IncumbentRecord>,
    /// The best plan verified while the phase ran, with its report.
    pub in_flight: Option<(Plan, VerifyReport)>,
    /// When the first of them passed the verifier (seconds since the pipeline started).
    pub first_verified_s: Option<f64>,
    /// The user asked to stop the pipeline.
    pub stopped: bool,
    /// The phase was given up for having no incumbent by its give-up time.
    pub gave_up: bool,
    /// The mission bounds passed on (phases with a [`MissionBound`] only), as trace points.
    pub bounds: Vec<PipelineTracePoint>,
}

impl<'a> PhaseObserver<'a> {
    /// An observer of the phase `context` describes; its clock starts now.
    pub(super) fn new(
        inner: &'a mut dyn PipelineObserver,
        context: PhaseContext<'a>,
    ) -> PhaseObserver<'a> {
        PhaseObserver {
            inner,
            phase: context.phase,
            offset_s: context.offset_s,
            incumbents: Vec::new(),
            scenario: context.scenario,
            formulation: context.formulation,
            verify: context.verify,
            prior_best: context.prior_best,
            in_flight: None,
            first_verified_s: None,
            feasibility: context.feasibility,
            stopped: false,
            soft_limit_s: context.limits.soft_limit_s,
            phase_start: Instant::now(),
            soft_stopped: false,
            no_plan_limit_s: context.limits.no_plan_limit_s,
            gave_up: false,
            mission_bound: context.mission_bound,
            bounds: Vec::new(),
        }
    }

    /// What the observer recorded.
    pub(super) fn finish(self) -> PhaseObservation {
        PhaseObservation {
            incumbents: self.incumbents,
            in_flight: self.in_flight,
            first_verified_s: self.first_verified_s,
            stopped: self.stopped,
            gave_up: self.gave_up,
            bounds: self.bounds,
        }
    }

    /// The best objective known now: the earlier phases' and the plans verified in this one.
    fn best_known(&self) -> Option<f64> {
        match (
            self.in_flight.as_ref().map(|(p, _)| p.objective),
            self.prior_best,
        ) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

impl SolveObserver for PhaseObserver<'_> {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        match *event {
            SolveEvent::Incumbent {
                time_s,
                objective,
                x,
            } => {
                if self.feasibility {
                    let kept = x.and_then(|x| self.verify_in_flight(x).map(|o| (o, x)));
                    if let Some((objective, x)) = kept {
                        self.incumbents.push(IncumbentRecord {
                            time_s: self.offset_s + time_s,
                            objective,
                            phase: self.phase.to_string(),
                        });
                        let event = SolveEvent::Incumbent {
                            time_s,
                            objective,
                            x: Some(x),
                        };
                        self.inner.event(self.phase, self.offset_s, &event);
                    }
                    return;
                }
                self.incumbents.push(IncumbentRecord {
                    time_s: self.offset_s + time_s,
                    objective,
                    phase: self.phase.to_string(),
                });
                if let Some(x) = x {
                    self.verify_in_flight(x);
                }
            }
            SolveEvent::Bound { .. } if self.feasibility => return,
            SolveEvent::Bound { time_s, bound } if self.mission_bound.is_some() => {
                let Some(m) = self.mission_bound else { return };
                let mission = m.of(bound);
                let last = self.bounds.last().and_then(|p| p.bound);
                // Passed on when it improves by a relative 1e-6 (solvers report many tiny
                // steps; the trace keeps the ones that show).
                let improves = |l: f64| mission > l + 1e-6 * l.abs().max(1.0);
                if mission.is_finite() && last.is_none_or(improves) {
                    self.bounds.push(PipelineTracePoint {
                        time_s: self.offset_s + time_s,
                        incumbent: self.best_known(),
                        bound: Some(mission),
                        phase: self.phase.to_string(),
                    });
                    let event = SolveEvent::Bound {
                        time_s,
                        bound: mission,
                    };
                    self.inner.event(self.phase, self.offset_s, &event);
                }
                return;
            }
            SolveEvent::Tick {
                time_s,
                incumbent,
                nodes,
                ..
            } if self.mission_bound.is_some() => {
                let bound = self.bounds.last().and_then(|p| p.bound);
                let event = SolveEvent::Tick {
                    time_s,
                    incumbent,
                    bound,
                    gap: rccs_backends::relative_gap(incumbent, bound),
                    nodes,
                };
                self.inner.event(self.phase, self.offset_s, &event);
                return;
            }
            SolveEvent::Tick { time_s, nodes, .. } if self.feasibility => {
                let event = SolveEvent::Tick {
                    time_s,
                    incumbent: self.in_flight.as_ref().map(|(p, _)| p.objective),
                    bound: None,
                    gap: None,
                    nodes,
                };
                self.inner.event(self.phase, self.offset_s, &event);
                return;
            }
            SolveEvent::Finished { report } if self.feasibility => {
                let shown = feasibility_report(
                    report,
                    self.in_flight.as_ref().map(|(p, _)| p.objective),
                    self.incumbents.first().map(|i| i.time_s - self.offset_s),
                );
                let event = SolveEvent::Finished { report: &shown };
                self.inner.event(self.phase, self.offset_s, &event);
                return;
            }
            _ => {}
        }
        self.inner.event(self.phase, self.offset_s, event);
    }
    fn stop_requested(&mut self) -> bool {
        self.stopped = self.stopped || self.inner.stop_requested();
        if let Some(limit) = self.soft_limit_s {
            // A plan of an earlier phase (the MIP start) counts: a backend need not report its
            // start as an incumbent, and the phase must not then run on to its hard limit.
            let has_plan = !self.incumbents.is_empty() || self.prior_best.is_some();
            if has_plan && self.phase_start.elapsed().as_secs_f64() >= limit {
                self.soft_stopped = true;
            }
        }
        if let Some(limit) = self.no_plan_limit_s {
            if self.incumbents.is_empty() && self.phase_start.elapsed().as_secs_f64() >= limit {
                self.gave_up = true;
            }
        }
        self.stopped || self.soft_stopped || self.gave_up
    }
}

impl PhaseObserver<'_> {
    /// Decodes and verifies an incumbent the backend handed over; keeps it if it passes and beats
    /// every verified plan so far. A point that fails is only not kept: the phase's final solution
    /// is verified (and reported if rejected) when the phase ends.
    /// Returns the kept plan's objective.
    fn verify_in_flight(&mut self, x: &[f64]) -> Option<f64> {
        if x.len() != self.formulation.model.num_vars() {
            return None;
        }
        let plan = self.formulation.decode(self.scenario, x);
        let to_beat = match (&self.in_flight, self.prior_best) {
            (Some((p, _)), _) => Some(p.objective),
            (None, prior) => prior,
        };
        if !improves(plan.objective, to_beat) {
            return None;
        }
        let check = verify_plan(self.scenario, &plan, self.verify);
        if !check.is_valid() {
            return None;
        }
        let t = self.phase_start.elapsed().as_secs_f64() + self.offset_s;
        self.first_verified_s.get_or_insert(t);
        let objective = plan.objective;
        self.inner.plan_verified(self.phase, t, objective);
        self.in_flight = Some((plan, check));
        Some(objective)
    }
}

#[cfg(test)]
mod tests {
    use super::MissionBound;

    /// A part's bound counts up to what the rest of the mission proved, and never below the
    /// part's trivial bound.
    #[test]
    fn a_part_bound_becomes_the_mission_bound() {
        let m = MissionBound {
            outer: 9.0,
            floor: 8.0,
        };
        assert_eq!(m.of(8.5), 8.5);
        assert_eq!(m.of(7.0), 8.0);
        assert_eq!(m.of(9.7), 9.0);
        let alone = MissionBound {
            outer: f64::INFINITY,
            floor: 8.0,
        };
        assert_eq!(alone.of(8.7), 8.7);
    }
}
