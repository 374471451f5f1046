//! The phase planner: which phases a [`Strategy`] runs on a backend, with their formulations,
//! budgets, solvers, seeds and MIP-start rules, as plain data (no solver involved).
//!
//! [`PhasePlan::new`] turns [`PipelineOptions`] and what the backend can do ([`BackendTraits`])
//! into a list of [`PhaseSpec`]s; the runner (`pipeline::runner`) executes them in order. What a phase
//! hands to the next and when the plan ends early are rules of the phase's [`PhaseKind`]
//! ([`PhaseKind::mip_start`], [`next_after`]), so they can be read and tested here too.
//!
//! ```
//! use rccs::pipeline::planner::{BackendTraits, PhaseKind, PhasePlan};
//! use rccs::pipeline::{PipelineOptions, Strategy};
//! let options = PipelineOptions { strategy: Strategy::ProbeFirst, ..PipelineOptions::default() };
//! let highs_like = BackendTraits { honours_stop_requests: true, zero_objective_speeds_feasibility: true };
//! let plan = PhasePlan::new(&options, highs_like);
//! assert_eq!(plan.names(), ["probe", "feasibility", "fixed-chain", "full"]);
//! assert_eq!(plan.phases[0].kind, PhaseKind::Probe);
//! ```

use super::{PipelineOptions, Strategy};
use rccs_backends::{Backend, SolveStatus};
use rccs_model::formulation::{ChainMode, FormulationOptions, HeadingEncoding, LosEncoding};
use std::time::Duration;

/// What the planner needs to know about a backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BackendTraits {
    /// The backend can be stopped while it solves
    /// ([`Backend::honours_stop_requests`]); the probe needs it.
    pub honours_stop_requests: bool,
    /// A zero objective finds a first plan sooner
    /// ([`Backend::zero_objective_speeds_feasibility`]); the feasibility phase needs it.
    pub zero_objective_speeds_feasibility: bool,
}

impl BackendTraits {
    /// The traits of `backend`.
    pub fn of(backend: &dyn Backend) -> BackendTraits {
        BackendTraits {
            honours_stop_requests: backend.honours_stop_requests(),
            zero_objective_speeds_feasibility: backend.zero_objective_speeds_feasibility(),
        }
    }
}

/// What a phase solves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseKind {
    /// The requested formulation, given up without a plan after the probe time.
    Probe,
    /// The restriction with a zero objective (ends at its first plan).
    Feasibility,
    /// The restriction with the objective.
    Restricted,
    /// The requested formulation.
    Full,
    /// Strategy `horizon`: the model of one fixed horizon with a zero objective
    /// ([`super::horizon`]).
    HorizonFeasibility,
    /// Strategy `horizon`: the model of the least feasible horizon, with its objective.
    HorizonEffort,
    /// Strategy `horizon`: the least feasible horizon split by visit schedule, the schedules
    /// solved as a work queue ([`rccs_backends::queue::solve_queue`]), with the objective.
    HorizonSchedules,
    /// Strategy `horizon`: the model of the longer horizons, with its objective.
    HorizonRest,
    /// Strategy `horizon`: the restriction's model of one fixed horizon, zero objective.
    HorizonRestrictedFeasibility,
    /// Strategy `horizon`: the restriction's model of the least feasible horizon, with its
    /// objective.
    HorizonRestricted,
    /// The receding-horizon planner ([`super::receding`]): windows of the requested formulation's
    /// families, not one model.
    Receding,
    /// The receding-horizon planner on the restriction's encodings (fixed chain): the second
    /// entrant of the first-plan race on missions longer than two windows (`pipeline::race`).
    RecedingRestricted,
}

impl PhaseKind {
    /// Every kind, in pipeline order.
    pub const ALL: [PhaseKind; 12] = [
        PhaseKind::Probe,
        PhaseKind::Receding,
        PhaseKind::RecedingRestricted,
        PhaseKind::Feasibility,
        PhaseKind::Restricted,
        PhaseKind::Full,
        PhaseKind::HorizonFeasibility,
        PhaseKind::HorizonEffort,
        PhaseKind::HorizonSchedules,
        PhaseKind::HorizonRest,
        PhaseKind::HorizonRestrictedFeasibility,
        PhaseKind::HorizonRestricted,
    ];

    /// The phase's name in outcomes, reports and observer calls.
    pub fn name(self) -> &'static str {
        match self {
            PhaseKind::Probe => "probe",
            PhaseKind::Feasibility => "feasibility",
            PhaseKind::Restricted => "fixed-chain",
            PhaseKind::Full => "full",
            PhaseKind::HorizonFeasibility => "horizon-feasibility",
            PhaseKind::HorizonEffort => "horizon-effort",
            PhaseKind::HorizonSchedules => "horizon-schedules",
            PhaseKind::HorizonRest => "horizon-rest",
            PhaseKind::HorizonRestrictedFeasibility => "horizon-fixed-chain-feasibility",
            PhaseKind::HorizonRestricted => "horizon-fixed-chain",
            PhaseKind::Receding => "receding",
            PhaseKind::RecedingRestricted => "receding-fixed-chain",
        }
    }

    /// Whether the phase solves the requested model with its objective, so that its bounds are
    /// bounds of the mission (the restricted phases' are not).
    pub fn solves_full_model(self) -> bool {
        matches!(self, PhaseKind::Probe | PhaseKind::Full)
    }

    /// Whether the phase solves its model with a zero objective: every feasible point is then
    /// optimal, so the solver stops at its first plan.
    pub fn zero_objective(self) -> bool {
        matches!(
            self,
            PhaseKind::Feasibility
                | PhaseKind::HorizonFeasibility
                | PhaseKind::HorizonRestrictedFeasibility
        )
    }

    /// What the phase is warm-started with.
    pub fn mip_start(self) -> MipStartRule {
        match self {
            PhaseKind::Restricted
            | PhaseKind::Full
            | PhaseKind::HorizonEffort
            | PhaseKind::HorizonSchedules
            | PhaseKind::HorizonRest
            | PhaseKind::HorizonRestricted => MipStartRule::BestPlan,
            PhaseKind::Probe
            | PhaseKind::Feasibility
            | PhaseKind::Receding
            | PhaseKind::RecedingRestricted
            | PhaseKind::HorizonFeasibility
            | PhaseKind::HorizonRestrictedFeasibility => MipStartRule::None,
        }
    }
}

/// Whether the phase of this name solves the requested model with its objective (`probe`,
/// `full`), so that its bounds are bounds of the mission; the restricted phases' are not.
///
/// ```
/// use rccs::pipeline::is_full_model_phase;
/// assert!(is_full_model_phase("probe") && is_full_model_phase("full"));
/// assert!(!is_full_model_phase("fixed-chain") && !is_full_model_phase("feasibility"));
/// ```
pub fn is_full_model_phase(phase: &str) -> bool {
    PhaseKind::ALL
        .iter()
        .any(|k| k.name() == phase && k.solves_full_model())
}

/// The MIP start a phase gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MipStartRule {
    /// None: the solver starts from scratch.
    None,
    /// The best verified plan of the earlier phases, encoded in the phase's formulation (none if
    /// there is no such plan or it cannot be encoded).
    BestPlan,
}

/// How a phase's solve is run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseSolver {
    /// One solve with the pipeline's threads.
    Single,
    /// `members` solves side by side with seeds `seed, seed + 1, …`
    /// ([`rccs_backends::portfolio::solve_portfolio`]; one member is one plain solve).
    Portfolio {
        /// Number of solves, ≥ 1.
        members: usize,
    },
}

/// A phase's share of the time limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Budget {
    /// Everything left of the time limit.
    Remaining,
    /// Until `end_share` of the time limit at most; past `soft_share` of it the phase ends as
    /// soon as it has a plan (its own incumbent or an earlier phase's).
    Shares {
        /// The hard end, as a share of the time limit.
        end_share: f64,
        /// The soft end, as a share of the time limit.
        soft_share: f64,
    },
    /// Everything left, but the phase is given up if it has no incumbent `give_up_after` the
    /// pipeline started (the probe).
    GiveUpWithoutPlan {
        /// Since the start of the pipeline.
        give_up_after: Duration,
    },
}

impl Budget {
    /// Until `end_share` of the limit, with no earlier soft end ([`Budget::Remaining`] for a share
    /// of 1 or more).
    ///
    /// ```
    /// use rccs::pipeline::planner::Budget;
    /// assert_eq!(Budget::until(1.0), Budget::Remaining);
    /// assert_eq!(Budget::until(0.5), Budget::Shares { end_share: 0.5, soft_share: 0.5 });
    /// ```
    pub fn until(end_share: f64) -> Budget {
        if end_share >= 1.0 {
            Budget::Remaining
        } else {
            Budget::Shares {
                end_share,
                soft_share: end_share,
            }
        }
    }
}

/// The limits of one phase, in the terms its observer and solver use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseLimits {
    /// The solver's time limit.
    pub time_limit: Duration,
    /// Phase-local seconds after which the phase ends as soon as it has a plan.
    pub soft_limit_s: Option<f64>,
    /// Phase-local seconds after which the phase ends if it has no incumbent.
    pub no_plan_limit_s: Option<f64>,
}

impl Budget {
    /// The limits of a phase that starts `elapsed` after the pipeline, whose whole budget is
    /// `time_limit`.
    ///
    /// ```
    /// use rccs::pipeline::planner::Budget;
    /// use std::time::Duration;
    /// let b = Budget::Shares { end_share: 0.9, soft_share: 0.15 };
    /// let l = b.limits(Duration::from_secs(100), Duration::from_secs(10));
    /// assert_eq!(l.time_limit, Duration::from_secs(80));
    /// assert_eq!(l.soft_limit_s, Some(5.0));
    /// ```
    pub fn limits(&self, time_limit: Duration, elapsed: Duration) -> PhaseLimits {
        let remaining = time_limit.saturating_sub(elapsed);
        match *self {
            Budget::Remaining => PhaseLimits {
                time_limit: remaining,
                soft_limit_s: None,
                no_plan_limit_s: None,
            },
            Budget::Shares {
                end_share,
                soft_share,
            } => {
                let hard = time_limit.mul_f64(end_share).saturating_sub(elapsed);
                let soft = time_limit.mul_f64(soft_share).saturating_sub(elapsed);
                PhaseLimits {
                    time_limit: hard.min(remaining),
                    soft_limit_s: Some(soft.as_secs_f64()),
                    no_plan_limit_s: None,
                }
            }
            Budget::GiveUpWithoutPlan { give_up_after } => PhaseLimits {
                time_limit: remaining,
                soft_limit_s: None,
                no_plan_limit_s: Some(give_up_after.saturating_sub(elapsed).as_secs_f64()),
            },
        }
    }
}

/// One phase of a plan.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseSpec {
    /// What it solves.
    pub kind: PhaseKind,
    /// The formulation it solves (the requested one, or its restriction).
    pub formulation: FormulationOptions,
    /// Its share of the time limit.
    pub budget: Budget,
    /// One solve or a seed portfolio.
    pub solver: PhaseSolver,
    /// The solver seed (a portfolio's first member's).
    pub seed: u64,
    /// What it is warm-started with.
    pub mip_start: MipStartRule,
    /// The phase runs only when the full model has at most this many binaries (`None`: always).
    pub max_binaries: Option<usize>,
    /// The phase runs only when the full model has more than this many binaries (`None`:
    /// always).
    pub min_binaries: Option<usize>,
}

impl PhaseSpec {
    /// The phase's name ([`PhaseKind::name`]).
    pub fn name(&self) -> &'static str {
        self.kind.name()
    }
}

/// The phases of one pipeline run, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct PhasePlan {
    /// The phases.
    pub phases: Vec<PhaseSpec>,
}

/// The restriction the staged strategies solve first: the relays in file order at every step,
/// heading transitions as adjacency, line of sight by obstacle faces only. Its plans are plans of
/// the full model (a segment that one face of an obstacle separates from it is separated by
/// every safe or sampled encoding too), so they are valid MIP starts.
pub fn restricted_formulation(full: &FormulationOptions) -> FormulationOptions {
    FormulationOptions {
        chain: ChainMode::Fixed,
        heading: HeadingEncoding::Adjacency,
        los: LosEncoding::Faces,
        ..*full
    }
}

impl PhasePlan {
    /// The phases `options.strategy` runs on a backend with `traits`:
    ///
    /// - `plain`: `full`;
    /// - `staged`: `fixed-chain`, `full`;
    /// - `feasibility_first`: `feasibility`, `fixed-chain`, `full` where a zero objective helps
    ///   the backend, `staged` elsewhere;
    /// - `probe_first`: `probe`, then `feasibility_first`'s phases, where the backend can be
    ///   stopped while it solves; `feasibility_first` elsewhere;
    /// - `receding`: `receding`;
    /// - `receding_first`: where the backend can be stopped, `probe_first`'s phases for a full
    ///   model of at most [`PipelineOptions::probe_max_binaries`] binaries
    ///   ([`PhaseSpec::max_binaries`]) and `receding`, then `feasibility_first`'s phases for a
    ///   larger one ([`PhaseSpec::min_binaries`]); elsewhere `receding`, then
    ///   `feasibility_first`'s phases. A receding plan skips the restricted phases to `full`
    ///   ([`next_after`]);
    /// - `horizon`: not a sequence of phases over one model ([`run_pipeline`](super::run_pipeline)
    ///   runs [`super::horizon`]); as a phase plan it is `plain`.
    ///
    /// A requested fixed chain is its own restriction: there is no `fixed-chain` phase, and the
    /// feasibility phase (where it runs) solves the requested model with a zero objective.
    pub fn new(options: &PipelineOptions, traits: BackendTraits) -> PhasePlan {
        let requested = options.formulation;
        let spec = |kind: PhaseKind, formulation: FormulationOptions, budget: Budget| PhaseSpec {
            kind,
            formulation,
            budget,
            solver: if kind.solves_full_model() {
                PhaseSolver::Single
            } else {
                PhaseSolver::Portfolio {
                    members: options.restricted_portfolio,
                }
            },
            seed: options.seed,
            mip_start: kind.mip_start(),
            max_binaries: None,
            min_binaries: None,
        };
        let feasibility_budget = Budget::Shares {
            end_share: options.feasibility_share.min(1.0 - options.full_reserve),
            soft_share: 0.0,
        };
        let mut phases = Vec::new();
        let probes = matches!(
            options.strategy,
            Strategy::ProbeFirst | Strategy::RecedingFirst
        );
        if probes && traits.honours_stop_requests {
            let give_up_after = options
                .time_limit
                .mul_f64(options.probe_share)
                .max(options.probe_at_least)
                .min(options.time_limit);
            let mut probe = spec(
                PhaseKind::Probe,
                requested,
                Budget::GiveUpWithoutPlan { give_up_after },
            );
            if options.strategy == Strategy::RecedingFirst {
                probe.max_binaries = Some(options.probe_max_binaries);
            }
            phases.push(probe);
        }
        match options.strategy {
            Strategy::Receding => {
                phases.push(spec(PhaseKind::Receding, requested, Budget::Remaining));
                return PhasePlan { phases };
            }
            // A backend that cannot be stopped inside a solve (CBC, microlp) gets no receding
            // phase by default: each window would run to its own cap whatever the budget says,
            // and CBC 2.10 crashed (SIGSEGV in CglPreProcess::postProcess) in a time-limited
            // window of the paper mission. `--strategy receding` still runs it.
            Strategy::RecedingFirst if traits.honours_stop_requests => {
                let mut receding = spec(
                    PhaseKind::Receding,
                    requested,
                    Budget::Shares {
                        end_share: 1.0 - options.full_reserve,
                        soft_share: 0.0,
                    },
                );
                // A model the probe gets is left to probe_first's phases.
                receding.min_binaries = Some(options.probe_max_binaries);
                phases.push(receding);
            }
            _ => {}
        }
        // The feasibility phase runs on the first-plan backend: its traits decide.
        let zero_objective_helps =
            options.first_plan_zero_objective_helps(traits.zero_objective_speeds_feasibility);
        let feasibility_first = matches!(
            options.strategy,
            Strategy::FeasibilityFirst | Strategy::ProbeFirst | Strategy::RecedingFirst
        ) && zero_objective_helps;
        if options.strategy.is_staged() && requested.chain == ChainMode::Free {
            let restricted = restricted_formulation(&requested);
            if feasibility_first {
                phases.push(spec(PhaseKind::Feasibility, restricted, feasibility_budget));
            }
            phases.push(spec(
                PhaseKind::Restricted,
                restricted,
                Budget::Shares {
                    end_share: 1.0 - options.full_reserve,
                    soft_share: options.restricted_share,
                },
            ));
        } else if feasibility_first {
            phases.push(spec(PhaseKind::Feasibility, requested, feasibility_budget));
        }
        phases.push(spec(PhaseKind::Full, requested, Budget::Remaining));
        PhasePlan { phases }
    }

    /// The phase names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.phases.iter().map(PhaseSpec::name).collect()
    }
}

/// What the runner does after a phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Next {
    /// The next phase of the plan.
    Continue,
    /// Skip the restricted phases, go on with the full model: the restriction was proved
    /// infeasible, or the receding planner has a plan.
    SkipRestricted,
    /// The plan is done: the phase settled the model or ran as the final one.
    Finish,
}

/// The rule after a phase of `kind` that ended with `status`; `gave_up` says whether the probe
/// was stopped for having no plan by its give-up time.
///
/// A probe that did not give up ran to the end of the budget or settled the model: it was the
/// final phase; one that gave up but proved something (optimal, infeasible, unbounded) ends the
/// plan too. A feasibility phase that proves the restriction infeasible skips the other
/// restricted phases; so does a receding phase with a plan (status `feasible`): the full model
/// takes it as its MIP start.
///
/// ```
/// use rccs::backends::SolveStatus;
/// use rccs::pipeline::planner::{next_after, Next, PhaseKind};
/// assert_eq!(next_after(PhaseKind::Probe, SolveStatus::NoSolution, true), Next::Continue);
/// assert_eq!(next_after(PhaseKind::Probe, SolveStatus::Feasible, false), Next::Finish);
/// assert_eq!(next_after(PhaseKind::Feasibility, SolveStatus::Infeasible, false), Next::SkipRestricted);
/// ```
pub fn next_after(kind: PhaseKind, status: SolveStatus, gave_up: bool) -> Next {
    match kind {
        PhaseKind::Probe => {
            let settled = matches!(
                status,
                SolveStatus::Optimal | SolveStatus::Infeasible | SolveStatus::Unbounded
            );
            if settled || !gave_up {
                Next::Finish
            } else {
                Next::Continue
            }
        }
        PhaseKind::Feasibility if status == SolveStatus::Infeasible => Next::SkipRestricted,
        PhaseKind::Receding | PhaseKind::RecedingRestricted if status == SolveStatus::Feasible => {
            Next::SkipRestricted
        }
        PhaseKind::Feasibility
        | PhaseKind::Restricted
        | PhaseKind::Full
        | PhaseKind::Receding
        | PhaseKind::RecedingRestricted
        | PhaseKind::HorizonFeasibility
        | PhaseKind::HorizonEffort
        | PhaseKind::HorizonSchedules
        | PhaseKind::HorizonRest
        | PhaseKind::HorizonRestrictedFeasibility
        | PhaseKind::HorizonRestricted => Next::Continue,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HIGHS: BackendTraits = BackendTraits {
        honours_stop_requests: true,
        zero_objective_speeds_feasibility: true,
    };
    const BNB: BackendTraits = BackendTraits {
        honours_stop_requests: true,
        zero_objective_speeds_feasibility: false,
    };
    const CBC: BackendTraits = BackendTraits {
        honours_stop_requests: false,
        zero_objective_speeds_feasibility: false,
    };

    fn options(strategy: Strategy) -> PipelineOptions {
        PipelineOptions {
            strategy,
            time_limit: Duration::from_secs(100),
            ..PipelineOptions::default()
        }
    }

    fn names(strategy: Strategy, traits: BackendTraits) -> Vec<&'static str> {
        PhasePlan::new(&options(strategy), traits).names()
    }

    #[test]
    fn strategies_choose_their_phases_by_backend() {
        for traits in [HIGHS, BNB, CBC] {
            assert_eq!(names(Strategy::Plain, traits), ["full"]);
            assert_eq!(names(Strategy::Staged, traits), ["fixed-chain", "full"]);
        }
        assert_eq!(
            names(Strategy::FeasibilityFirst, HIGHS),
            ["feasibility", "fixed-chain", "full"]
        );
        assert_eq!(
            names(Strategy::FeasibilityFirst, BNB),
            ["fixed-chain", "full"]
        );
        assert_eq!(
            names(Strategy::ProbeFirst, HIGHS),
            ["probe", "feasibility", "fixed-chain", "full"]
        );
        assert_eq!(
            names(Strategy::ProbeFirst, BNB),
            ["probe", "fixed-chain", "full"]
        );
        assert_eq!(names(Strategy::ProbeFirst, CBC), ["fixed-chain", "full"]);
        for traits in [HIGHS, BNB, CBC] {
            assert_eq!(names(Strategy::Receding, traits), ["receding"]);
        }
        assert_eq!(
            names(Strategy::RecedingFirst, HIGHS),
            ["probe", "receding", "feasibility", "fixed-chain", "full"]
        );
        assert_eq!(names(Strategy::RecedingFirst, CBC), ["fixed-chain", "full"]);
    }

    #[test]
    fn receding_first_leaves_small_models_to_the_probe() {
        // Where the backend can be stopped, a full model of at most probe_max_binaries binaries
        // gets probe_first's phases, a larger one the receding planner instead of the probe.
        let o = options(Strategy::RecedingFirst);
        let plan = PhasePlan::new(&o, HIGHS);
        let most = Some(o.probe_max_binaries);
        assert_eq!(
            (plan.phases[0].max_binaries, plan.phases[0].min_binaries),
            (most, None)
        );
        assert_eq!(
            (plan.phases[1].kind, plan.phases[1].min_binaries),
            (PhaseKind::Receding, most)
        );
        assert!(plan.phases[2..]
            .iter()
            .all(|p| p.max_binaries.is_none() && p.min_binaries.is_none()));
        // A backend that cannot be stopped gets no receding phase and no size gates.
        let plan = PhasePlan::new(&o, CBC);
        assert!(plan.phases.iter().all(|p| p.kind != PhaseKind::Receding));
        assert!(plan.phases.iter().all(|p| p.min_binaries.is_none()));
        // A receding plan skips the restricted phases.
        assert_eq!(
            next_after(PhaseKind::Receding, SolveStatus::Feasible, false),
            Next::SkipRestricted
        );
        assert_eq!(
            next_after(PhaseKind::Receding, SolveStatus::NoSolution, false),
            Next::Continue
        );
        // So does one of the fixed-chain receding planner (the race's side), which, like the
        // receding phase, starts from no plan and solves windows rather than one model.
        let side = PhaseKind::RecedingRestricted;
        assert_eq!(side.name(), "receding-fixed-chain");
        assert_eq!(
            next_after(side, SolveStatus::Feasible, false),
            Next::SkipRestricted
        );
        assert_eq!(side.mip_start(), MipStartRule::None);
        assert!(!side.solves_full_model() && !side.zero_objective());
    }

    #[test]
    fn a_fixed_chain_request_is_its_own_restriction() {
        let fixed = FormulationOptions {
            chain: ChainMode::Fixed,
            ..FormulationOptions::default()
        };
        let o = PipelineOptions {
            formulation: fixed,
            ..options(Strategy::FeasibilityFirst)
        };
        let plan = PhasePlan::new(&o, HIGHS);
        assert_eq!(plan.names(), ["feasibility", "full"]);
        assert!(plan.phases.iter().all(|p| p.formulation == fixed));
        let staged = PhasePlan::new(
            &PipelineOptions {
                strategy: Strategy::Staged,
                ..o
            },
            HIGHS,
        );
        assert_eq!(staged.names(), ["full"]);
    }

    #[test]
    fn restricted_phases_solve_the_restriction_with_a_portfolio() {
        let o = PipelineOptions {
            restricted_portfolio: 3,
            seed: 7,
            ..options(Strategy::ProbeFirst)
        };
        let plan = PhasePlan::new(&o, HIGHS);
        let restricted = restricted_formulation(&o.formulation);
        assert_eq!(restricted.chain, ChainMode::Fixed);
        assert_eq!(restricted.heading, HeadingEncoding::Adjacency);
        assert_eq!(restricted.los, LosEncoding::Faces);
        assert_eq!(restricted.no_facing, o.formulation.no_facing);
        for p in &plan.phases {
            assert_eq!(p.seed, 7);
            if p.kind.solves_full_model() {
                assert_eq!(p.formulation, o.formulation, "{}", p.name());
                assert_eq!(p.solver, PhaseSolver::Single);
            } else {
                assert_eq!(p.formulation, restricted, "{}", p.name());
                assert_eq!(p.solver, PhaseSolver::Portfolio { members: 3 });
            }
        }
    }

    #[test]
    fn only_the_fixed_chain_and_full_phases_take_the_best_plan() {
        let plan = PhasePlan::new(&options(Strategy::ProbeFirst), HIGHS);
        let starts: Vec<MipStartRule> = plan.phases.iter().map(|p| p.mip_start).collect();
        assert_eq!(
            starts,
            [
                MipStartRule::None,
                MipStartRule::None,
                MipStartRule::BestPlan,
                MipStartRule::BestPlan
            ]
        );
    }

    #[test]
    fn budgets_follow_the_shares() {
        let o = PipelineOptions {
            probe_share: 0.02,
            probe_at_least: Duration::from_secs(1),
            feasibility_share: 0.25,
            restricted_share: 0.15,
            full_reserve: 0.1,
            ..options(Strategy::ProbeFirst)
        };
        let plan = PhasePlan::new(&o, HIGHS);
        let budgets: Vec<Budget> = plan.phases.iter().map(|p| p.budget).collect();
        assert_eq!(
            budgets,
            [
                Budget::GiveUpWithoutPlan {
                    give_up_after: Duration::from_secs(2)
                },
                Budget::Shares {
                    end_share: 0.25,
                    soft_share: 0.0
                },
                Budget::Shares {
                    end_share: 0.9,
                    soft_share: 0.15
                },
                Budget::Remaining,
            ]
        );
        // The feasibility phase never runs into the full phase's reserve.
        let tight = PhasePlan::new(
            &PipelineOptions {
                feasibility_share: 0.95,
                ..o.clone()
            },
            HIGHS,
        );
        assert_eq!(
            tight.phases[1].budget,
            Budget::Shares {
                end_share: 0.9,
                soft_share: 0.0
            }
        );
        // The probe gets at least probe_at_least, and never more than the limit.
        let short = |limit: u64| {
            PhasePlan::new(
                &PipelineOptions {
                    time_limit: Duration::from_millis(limit),
                    ..o.clone()
                },
                HIGHS,
            )
            .phases[0]
                .budget
        };
        assert_eq!(
            short(10_000),
            Budget::GiveUpWithoutPlan {
                give_up_after: Duration::from_secs(1)
            }
        );
        assert_eq!(
            short(500),
            Budget::GiveUpWithoutPlan {
                give_up_after: Duration::from_millis(500)
            }
        );
    }

    #[test]
    fn limits_count_from_the_pipeline_start() {
        let limit = Duration::from_secs(100);
        let at = Duration::from_secs(10);
        assert_eq!(
            Budget::Remaining.limits(limit, at),
            PhaseLimits {
                time_limit: Duration::from_secs(90),
                soft_limit_s: None,
                no_plan_limit_s: None
            }
        );
        let probe = Budget::GiveUpWithoutPlan {
            give_up_after: Duration::from_secs(12),
        };
        assert_eq!(
            probe.limits(limit, at),
            PhaseLimits {
                time_limit: Duration::from_secs(90),
                soft_limit_s: None,
                no_plan_limit_s: Some(2.0)
            }
        );
        // Past its soft share already: a phase with a plan ends at once; the hard end is capped
        // by what is left of the limit and never negative.
        let late = Budget::Shares {
            end_share: 0.9,
            soft_share: 0.15,
        };
        let l = late.limits(limit, Duration::from_secs(95));
        assert_eq!(l.time_limit, Duration::ZERO);
        assert_eq!(l.soft_limit_s, Some(0.0));
        let l = late.limits(limit, Duration::from_secs(50));
        assert_eq!(l.time_limit, Duration::from_secs(40));
    }

    #[test]
    fn after_a_phase() {
        use SolveStatus::*;
        for status in [Optimal, Infeasible, Unbounded] {
            assert_eq!(next_after(PhaseKind::Probe, status, true), Next::Finish);
        }
        assert_eq!(
            next_after(PhaseKind::Probe, NoSolution, true),
            Next::Continue
        );
        assert_eq!(
            next_after(PhaseKind::Probe, NoSolution, false),
            Next::Finish
        );
        assert_eq!(
            next_after(PhaseKind::Feasibility, Infeasible, false),
            Next::SkipRestricted
        );
        assert_eq!(
            next_after(PhaseKind::Feasibility, Feasible, false),
            Next::Continue
        );
        assert_eq!(
            next_after(PhaseKind::Restricted, Infeasible, false),
            Next::Continue
        );
        assert_eq!(next_after(PhaseKind::Full, Optimal, false), Next::Continue);
    }

    #[test]
    fn phase_names_tell_full_model_phases() {
        for k in PhaseKind::ALL {
            assert_eq!(is_full_model_phase(k.name()), k.solves_full_model());
        }
        assert!(!is_full_model_phase("solve"));
    }
}
