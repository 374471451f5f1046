//! Strategy `horizon`: decomposition by the mission horizon N, with a proof of the bound.
//!
//! The objective is N + effort, with N an integer in [N_lo, N̄] (N_lo: the earliest step at which
//! the leader can have reached every target; see [`rccs_model::formulation::targets`]) and an
//! effort bounded below by `e_lo` (the least value of the rest of the objective over the column
//! bounds; 0 with the paper's nonnegative weights). Plans are grouped by horizon, and each group
//! [a, b] is the full model with `a ≤ N ≤ b` and every visit binary past step b fixed to 0
//! ([`horizon_slab`]): a restriction of the full model, so every plan it finds is a plan of the
//! mission (verified like any other), and its bound holds for every plan whose horizon lies in
//! [a, b] (a plan that visits every target before a is priced at N = a there, never below its own
//! objective).
//!
//! The run:
//! 1. **Feasibility at fixed horizons**: N = N_lo, N_lo + 1, … until one has a plan. At each N a
//!    quick solve of the mission's slab with a zero objective (phase `horizon-feasibility`,
//!    [`QUICK_SHARE`] of the limit; presolve often proves a short horizon infeasible at once);
//!    if it settles nothing, the fixed-chain restriction's slab
//!    ([`restricted_formulation`], phase
//!    `horizon-fixed-chain-feasibility`) looks for a plan, and without one the mission's slab
//!    goes on. Each horizon proven infeasible (by the mission's slab only: the restriction proves
//!    nothing) is closed for good; N* is the least horizon with a plan (all below it proven
//!    infeasible). The loop stops at [`FEASIBILITY_SHARE`] of the time limit.
//! 2. **Effort at N***: the restriction's slab [N*, N*] with its objective (phase
//!    `horizon-fixed-chain`, as in strategy `staged`), then the mission's (phase
//!    `horizon-effort`), each warm-started with the best plan. With few visit schedules the
//!    horizon is split by them instead (phase `horizon-schedules`, a work queue on every core): a
//!    triage round, then the schedules it left open with the chain fixed to the file order and
//!    the decomposition's other encodings (phase `horizon-fixed-chain`, [`FIXED_CHAIN_SHARE`] of
//!    the limit: an incumbent, MIP start and cutoff, not a bound; on the paper mission it finds
//!    the optimum 4.3 s into the round, the free-chain schedules after 98 s), then the open
//!    schedules until the end.
//! 3. **Longer horizons**, one at a time: N = N* + 1, N* + 2, … is solved only while its trivial
//!    bound N + e_lo is below the incumbent, split by visit schedule like N* (or as its slab,
//!    phase `horizon-rest`, when it has too many schedules), each with half of the time left while
//!    a longer horizon is still open (all of it for the last); the horizons past the last such one
//!    are closed by that bound as one group. Time left at the end (a better plan closed horizons
//!    that had time kept for them) goes back to the horizons still open, the lowest bound first.
//!    (One slab [N* + 1, N̄] for all of them bounded little above N* + 1 on generated missions
//!    whose plans had N = N* + 3: `docs/formulations.md`.)
//!
//! Every model of the decomposition (the mission's slabs and schedules, and the restriction's) is
//! built with [`PipelineOptions::decomposition`]'s encodings: by default the tight ones (heading
//! flow, hull dynamics), whatever the receding windows and the first-plan race
//! (`race.rs`) use. Plans are physical, so a plan found under one encoding is a MIP start
//! and a cutoff under another; the optima agree because both encode the same plans.
//!
//! If step 1 runs out of time before a plan, the group [h, N̄] of the horizons not proven infeasible
//! is solved with its objective for the rest of the time.
//!
//! **The combined bound** ([`combined_bound`]) is the minimum over the groups, which cover
//! [N_lo, N̄], of each group's bound: +∞ for a group proven infeasible, max(its solver bound,
//! a + e_lo) for a solved one, a + e_lo for one not solved. It is a valid lower bound of the
//! mission: every plan lies in one group and is bounded by that group's bound. The run is proven
//! optimal when the combined bound reaches the best verified plan's objective within the relative
//! gap, and proven infeasible when every group is. The outcome's [`HorizonProof`] lists the
//! groups, which horizons were proven infeasible and by which solve.

use super::observer::{MissionBound, PipelineObserver};
use super::outcome::PlanOutcome;
use super::planner::{restricted_formulation, Budget, PhaseKind, PhaseSolver, PhaseSpec};
use super::race::{race_first_plan, race_phase, receding_side_spec, side_spec, RaceSide};
use super::runner::{
    formulate_if_start_fits, run_phase, run_queue_phase, run_receding_phase, QueueModel, Tracker,
};
use super::{PipelineError, PipelineOptions};
use rccs_backends::{relative_gap, Backend, SolveStatus};
use rccs_model::formulation::{
    formulate, ChainMode, Formulation, FormulationError, FormulationOptions,
};
use rccs_model::ir::{MilpModel, Sense, VarId};
use rccs_model::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Share of the time limit after which the feasibility solves of step 1 stop (the horizon then
/// open and all above it are solved together with the objective).
pub const FEASIBILITY_SHARE: f64 = 0.6;

/// Share of the time limit the first, quick feasibility solve of each horizon gets (presolve and
/// the root often prove a short horizon infeasible within it) before the restriction looks for a
/// plan at that horizon.
pub const QUICK_SHARE: f64 = 0.02;

/// Most visit schedules step 2 splits the least feasible horizon into; with more (many targets,
/// long horizons) that horizon is solved as one model.
pub const MAX_SCHEDULES: usize = 256;

/// Share of the time limit (at least 1 s) the fixed-chain round of the least feasible horizon's
/// schedules may run, each schedule at most as long (the module docs' step 2): long enough
/// for an incumbent (the paper mission's optimum came 4.3 s into the round), short enough not to
/// delay the free-chain round, whose bound work is the proof.
pub const FIXED_CHAIN_SHARE: f64 = 0.05;

/// The schedules of `records` that no solve has settled yet (never run, or stopped at a limit;
/// the triage round, `round` 0, takes the ones never run only), the best plan's schedule
/// (`incumbent`, its visit steps) first, then the lowest bounds (at least `trivial`).
fn open_schedules(
    records: &[ScheduleRecord],
    round: usize,
    incumbent: Option<&[usize]>,
    trivial: f64,
) -> Vec<usize> {
    let key = |r: &ScheduleRecord| r.bound.lower_bound(trivial);
    let mut open: Vec<usize> = (0..records.len())
        .filter(|&i| match records[i].status {
            None => true,
            Some(SolveStatus::Optimal | SolveStatus::Infeasible) => false,
            Some(_) => round > 0,
        })
        .collect();
    open.sort_by(|&a, &b| key(&records[a]).total_cmp(&key(&records[b])));
    if let Some(pos) = open
        .iter()
        .position(|&i| Some(records[i].visits.as_slice()) == incumbent)
    {
        let first = open.remove(pos);
        open.insert(0, first);
    }
    open
}

/// The visit steps of the best plan so far.
fn best_visits(tracker: &Tracker) -> Option<&[usize]> {
    tracker.best_plan().map(|p| p.target_visits.as_slice())
}

/// Share of the time limit (at least 1 s) each visit schedule gets in the triage round of step 2,
/// before the schedules it left open share the rest.
pub const TRIAGE_SHARE: f64 = 0.01;

/// What is known of the plans of one group of horizons.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "value")]
pub enum GroupBound {
    /// Proven infeasible: no plan has its horizon in the group.
    Infeasible,
    /// A solver's dual bound of the group's model (valid for every plan in the group).
    Solved(f64),
    /// Not solved (or the solve gave no bound): only the trivial bound a + e_lo.
    Unsolved,
}

impl GroupBound {
    /// The least objective of the plans it bounds, whose trivial bound is `trivial`: +∞ when
    /// infeasible, a finite solved value raised to `trivial`, else `trivial`.
    ///
    /// ```
    /// use rccs::pipeline::horizon::GroupBound;
    /// assert_eq!(GroupBound::Solved(8.6).lower_bound(8.0), 8.6);
    /// assert_eq!(GroupBound::Solved(7.5).lower_bound(8.0), 8.0);
    /// assert_eq!(GroupBound::Unsolved.lower_bound(8.0), 8.0);
    /// assert_eq!(GroupBound::Infeasible.lower_bound(8.0), f64::INFINITY);
    /// ```
    pub fn lower_bound(self, trivial: f64) -> f64 {
        match self {
            GroupBound::Infeasible => f64::INFINITY,
            GroupBound::Solved(b) if b.is_finite() => b.max(trivial),
            GroupBound::Solved(_) | GroupBound::Unsolved => trivial,
        }
    }
}

/// One group [from, to] of horizons and what is known of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HorizonGroup {
    /// Least horizon of the group.
    pub from: usize,
    /// Largest horizon of the group.
    pub to: usize,
    /// Its bound.
    pub bound: GroupBound,
    /// The phase that settled it (`horizon-feasibility`, `horizon-effort`, `horizon-rest`), or
    /// `trivial` when it was closed by its trivial bound.
    pub phase: String,
    /// The solver status of that phase (`None` for a trivial group).
    pub status: Option<SolveStatus>,
    /// Seconds since the start of the run when the phase ended.
    pub time_s: f64,
    /// Nodes of that solve, where the backend reports them.
    pub nodes: Option<u64>,
}

impl HorizonGroup {
    /// The group's lower bound on the objective of its plans: +∞ when infeasible, otherwise at
    /// least `from + effort_lower`.
    pub fn lower_bound(&self, effort_lower: f64) -> f64 {
        self.bound.lower_bound(self.from as f64 + effort_lower)
    }
}

/// The combined bound: the minimum over `groups` of their lower bounds (+∞ when every group is
/// infeasible, or there is none). Sound when the groups cover every horizon a plan can have.
///
/// ```
/// use rccs::pipeline::horizon::{combined_bound, GroupBound, HorizonGroup};
/// let g = |from, to, bound| HorizonGroup {
///     from, to, bound, phase: String::new(), status: None, time_s: 0.0, nodes: None,
/// };
/// let groups = [
///     g(5, 7, GroupBound::Infeasible),
///     g(8, 8, GroupBound::Solved(8.79)),
///     g(9, 12, GroupBound::Unsolved),
/// ];
/// assert_eq!(combined_bound(&groups, 0.0), 8.79);
/// assert_eq!(combined_bound(&groups[..1], 0.0), f64::INFINITY);
/// ```
pub fn combined_bound(groups: &[HorizonGroup], effort_lower: f64) -> f64 {
    groups
        .iter()
        .map(|g| g.lower_bound(effort_lower))
        .fold(f64::INFINITY, f64::min)
}

/// Whether `groups` cover every horizon in `[lo, hi]` (each at least once, none outside).
pub fn covers(groups: &[HorizonGroup], lo: usize, hi: usize) -> bool {
    groups
        .iter()
        .all(|g| g.from <= g.to && g.from >= lo && g.to <= hi)
        && (lo..=hi).all(|n| groups.iter().any(|g| g.from <= n && n <= g.to))
}

/// How a run of strategy `horizon` proved its bound (in the outcome, report.json and report.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HorizonProof {
    /// N_lo: the least horizon of any plan (from the targets' reachability).
    pub earliest: usize,
    /// N̄.
    pub max_horizon: usize,
    /// e_lo: the least effort over the column bounds.
    pub effort_lower_bound: f64,
    /// The groups of horizons, covering [earliest, max_horizon], in order.
    pub groups: Vec<HorizonGroup>,
    /// The combined bound (`None` when +∞: every horizon proven infeasible).
    pub bound: Option<f64>,
    /// The visit schedules the horizons were split into (the least feasible horizon's, then the
    /// longer ones', each schedule's last visit its horizon; empty when every horizon was solved
    /// as one model): each horizon's group is bounded by the least of its schedules' bounds.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub schedules: Vec<ScheduleRecord>,
}

/// One visit schedule of the least feasible horizon N*: every target's visit step, and what its
/// solve settled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduleRecord {
    /// Per target (in the scenario's order), the step of its visit; the last is N*.
    pub visits: Vec<usize>,
    /// Its bound: `Infeasible` (no plan has this schedule), `Solved(b)` (every plan with this
    /// schedule costs at least b: its optimum, its solver bound, or the cutoff no plan of it
    /// beat), `Unsolved` (not settled: only the trivial bound N* + e_lo).
    pub bound: GroupBound,
    /// The objective cutoff its solve ran with (the best plan's objective when it started).
    pub cutoff: Option<f64>,
    /// Its solve's status (`None`: never started).
    pub status: Option<SolveStatus>,
    /// Its best objective, if it found a plan.
    pub objective: Option<f64>,
    /// Its nodes, where the backend reports them.
    pub nodes: Option<u64>,
}

impl HorizonProof {
    /// The horizons proven infeasible, in order.
    pub fn infeasible_horizons(&self) -> Vec<usize> {
        self.groups
            .iter()
            .filter(|g| g.bound == GroupBound::Infeasible)
            .flat_map(|g| g.from..=g.to)
            .collect()
    }
}

/// The model of the plans whose horizon lies in `[from, to]`: `full` with `from ≤ N ≤ to` and
/// every target-visit binary past step `to` fixed to 0. `None` when the group is empty by the
/// column bounds (no solve needed: it is infeasible).
pub fn horizon_slab(full: &Formulation, from: usize, to: usize) -> Option<MilpModel> {
    let n = full.vars.horizon?;
    let mut changes: Vec<(VarId, f64, f64)> = vec![(n, from as f64, to as f64)];
    for cols in &full.vars.target {
        for (k, c) in cols.iter().enumerate() {
            if let (Some(id), true) = (*c, k > to) {
                changes.push((id, 0.0, 0.0));
            }
        }
    }
    full.model.with_tightened_bounds(&changes).ok()
}

/// The visit schedules of horizon `n`: per target a step k ≤ n at which its visit column exists,
/// with the latest visit at exactly `n` (valid when every horizon below `n` is proven infeasible:
/// a plan whose visits all end earlier is a plan of a shorter horizon), and, in the order of the
/// visits, every two consecutive targets no farther apart than the leader can drive between their
/// steps (T·ξ_max per step; [`polygon_distance`] of the target polygons, 0 when they meet).
/// `None` when there are no targets, or more than `limit` schedules.
///
/// [`polygon_distance`]: rccs_model::scenario::generate::tour::polygon_distance
pub fn visit_schedules(
    scenario: &Scenario,
    full: &Formulation,
    n: usize,
    limit: usize,
) -> Option<Vec<Vec<usize>>> {
    use rccs_model::scenario::generate::tour::polygon_distance;
    let targets = &full.vars.target;
    if targets.is_empty() || targets.len() != scenario.targets.len() {
        return None;
    }
    let vars = full.model.vars();
    let steps: Vec<Vec<usize>> = targets
        .iter()
        .map(|cols| {
            cols.iter()
                .enumerate()
                .filter(|&(k, c)| k <= n && c.is_some_and(|id| vars[id.0].upper > 0.5))
                .map(|(k, _)| k)
                .collect()
        })
        .collect();
    let per_step = scenario.params.sampling_period * scenario.params.speed_max;
    let apart: Vec<Vec<f64>> = scenario
        .targets
        .iter()
        .map(|a| {
            scenario
                .targets
                .iter()
                .map(|b| polygon_distance(a, b))
                .collect()
        })
        .collect();
    let feasible = |visits: &[usize]| {
        let mut order: Vec<usize> = (0..visits.len()).collect();
        order.sort_by_key(|&e| visits[e]);
        order.windows(2).all(|w| {
            let gap = (visits[w[1]] - visits[w[0]]) as f64;
            apart[w[0]][w[1]] <= gap * per_step + 1e-9
        })
    };
    let mut out = Vec::new();
    let mut visits = vec![0usize; targets.len()];
    // Depth-first over the targets' steps; the count is checked as schedules are found.
    fn walk(
        e: usize,
        steps: &[Vec<usize>],
        visits: &mut Vec<usize>,
        n: usize,
        out: &mut Vec<Vec<usize>>,
        limit: usize,
        keep: &dyn Fn(&[usize]) -> bool,
    ) -> bool {
        if e == steps.len() {
            if visits.iter().max() == Some(&n) && keep(visits) {
                out.push(visits.clone());
            }
            return out.len() <= limit;
        }
        for &k in &steps[e] {
            visits[e] = k;
            if !walk(e + 1, steps, visits, n, out, limit, keep) {
                return false;
            }
        }
        true
    }
    walk(0, &steps, &mut visits, n, &mut out, limit, &feasible).then_some(out)
}

/// The model of the plans of horizon `n` with the target visits `visits`: the slab [n, n] with
/// every visit column fixed (1 at the schedule's step, 0 elsewhere). `None` when empty by the
/// column bounds.
pub fn schedule_slab(full: &Formulation, n: usize, visits: &[usize]) -> Option<MilpModel> {
    let changes = schedule_bounds(full, n, visits)?;
    full.model.with_tightened_bounds(&changes).ok()
}

/// The column bounds that make `full`'s model the schedule's ([`schedule_slab`]) without building
/// it: N = `n`, every visit column fixed. `None` when they leave a column empty (no visit column
/// at a schedule's step, or a bound outside the column's), so that the schedule is infeasible
/// without a solve.
pub fn schedule_bounds(
    full: &Formulation,
    n: usize,
    visits: &[usize],
) -> Option<Vec<(VarId, f64, f64)>> {
    let n_var = full.vars.horizon?;
    let mut changes: Vec<(VarId, f64, f64)> = vec![(n_var, n as f64, n as f64)];
    for (cols, &at) in full.vars.target.iter().zip(visits) {
        cols.get(at).copied().flatten()?;
        for (k, c) in cols.iter().enumerate() {
            if let Some(id) = *c {
                let v = if k == at { 1.0 } else { 0.0 };
                changes.push((id, v, v));
            }
        }
    }
    let vars = full.model.vars();
    let fits = changes.iter().all(|&(id, lo, up)| {
        vars.get(id.0)
            .is_some_and(|v| v.lower.max(lo) <= v.upper.min(up))
    });
    fits.then_some(changes)
}

/// The tighter of two valid bounds of the same plans: infeasible over any value, the larger
/// value over the smaller, either over none.
///
/// ```
/// use rccs::pipeline::horizon::{tighter_group_bound, GroupBound};
/// use GroupBound::*;
/// assert_eq!(tighter_group_bound(Solved(8.6), Solved(8.4)), Solved(8.6));
/// assert_eq!(tighter_group_bound(Unsolved, Solved(8.4)), Solved(8.4));
/// assert_eq!(tighter_group_bound(Solved(9.0), Infeasible), Infeasible);
/// ```
pub fn tighter_group_bound(a: GroupBound, b: GroupBound) -> GroupBound {
    match (a, b) {
        (GroupBound::Infeasible, _) | (_, GroupBound::Infeasible) => GroupBound::Infeasible,
        (GroupBound::Solved(x), GroupBound::Solved(y)) => GroupBound::Solved(x.max(y)),
        (GroupBound::Solved(x), GroupBound::Unsolved)
        | (GroupBound::Unsolved, GroupBound::Solved(x)) => GroupBound::Solved(x),
        (GroupBound::Unsolved, GroupBound::Unsolved) => GroupBound::Unsolved,
    }
}

/// The records of `list`'s schedules before any solve: every one open.
pub fn schedule_records(list: Vec<Vec<usize>>) -> Vec<ScheduleRecord> {
    list.into_iter()
        .map(|visits| ScheduleRecord {
            visits,
            bound: GroupBound::Unsolved,
            cutoff: None,
            status: None,
            objective: None,
            nodes: None,
        })
        .collect()
}

/// What one schedule's solve proves about the plans with that schedule
/// ([`rccs_backends::queue::proven_bound`], the queue's rule for its items): `Infeasible` when it
/// proved there is none (without a cutoff), `Solved(cutoff)` when it proved none beats its cutoff,
/// `Solved(objective)` when optimal, `Solved(bound)` at a limit with a bound (each capped by the
/// cutoff), else `Unsolved`.
pub fn schedule_bound(
    status: Option<SolveStatus>,
    objective: Option<f64>,
    bound: Option<f64>,
    cutoff: Option<f64>,
) -> GroupBound {
    let Some(status) = status else {
        return GroupBound::Unsolved;
    };
    let b = rccs_backends::queue::proven_bound(Sense::Minimize, status, objective, bound, cutoff);
    if status == SolveStatus::Infeasible && b == f64::INFINITY {
        GroupBound::Infeasible
    } else if b.is_finite() {
        GroupBound::Solved(b)
    } else {
        GroupBound::Unsolved
    }
}

/// The bound of a horizon split into schedules: the least schedule bound, each at least
/// `trivial` (+∞ when every schedule is proven infeasible).
///
/// ```
/// use rccs::pipeline::horizon::{schedules_bound, GroupBound};
/// let b = [GroupBound::Infeasible, GroupBound::Solved(8.79), GroupBound::Solved(8.85)];
/// assert_eq!(schedules_bound(&b, 8.0), 8.79);
/// assert_eq!(schedules_bound(&[GroupBound::Unsolved, GroupBound::Solved(8.9)], 8.0), 8.0);
/// assert_eq!(schedules_bound(&[GroupBound::Infeasible], 8.0), f64::INFINITY);
/// ```
pub fn schedules_bound(bounds: &[GroupBound], trivial: f64) -> f64 {
    bounds
        .iter()
        .map(|b| b.lower_bound(trivial))
        .fold(f64::INFINITY, f64::min)
}

/// The least value of the objective without its N term over the column bounds (−∞ when
/// unbounded below), and the coefficient of N.
fn effort_lower_bound(model: &MilpModel, n: VarId) -> (f64, f64) {
    let o = model.objective();
    let mut lo = o.constant;
    let mut n_coef = 0.0;
    for (j, (&c, v)) in o.coefficients.iter().zip(model.vars()).enumerate() {
        if j == n.0 {
            n_coef = c;
            continue;
        }
        if c > 0.0 {
            lo += c * v.lower;
        } else if c < 0.0 {
            lo += c * v.upper;
        }
    }
    (if lo.is_nan() { f64::NEG_INFINITY } else { lo }, n_coef)
}

/// One solve of a slab: the solver report, whether a verified plan exists now, whether the
/// user stopped the run.
struct SlabRun {
    status: SolveStatus,
    bound: Option<f64>,
    objective: Option<f64>,
    nodes: Option<u64>,
    stopped: bool,
}

/// What the run needs to solve slabs: the scenario, options, backend and clock.
struct Slabs<'a> {
    scenario: &'a Scenario,
    options: &'a PipelineOptions,
    backend: &'a dyn Backend,
    start: Instant,
    /// The decomposition's model with the chain fixed to the file order, built at its first use
    /// (`None` inside: the chain is fixed already, or the encodings reject the start).
    fixed_chain: std::cell::OnceCell<Option<Formulation>>,
}

impl Slabs<'_> {
    /// `full`'s formulation with the chain fixed to the file order (its other encodings kept),
    /// built once; `None` when `full` fixes the chain already or the start does not fit it.
    fn fixed_chain_model(&self, full: &Formulation) -> Result<Option<&Formulation>, PipelineError> {
        if let Some(built) = self.fixed_chain.get() {
            return Ok(built.as_ref());
        }
        let built = if full.options.chain == ChainMode::Free {
            let fixed = FormulationOptions {
                chain: ChainMode::Fixed,
                ..full.options
            };
            formulate_if_start_fits(self.scenario, &fixed)?
        } else {
            None
        };
        Ok(self.fixed_chain.get_or_init(|| built).as_ref())
    }

    /// The phase's spec: the restriction's phases run as a seed portfolio of
    /// [`PipelineOptions::restricted_portfolio`] members (as in the staged strategies), the
    /// mission's as one solve.
    fn spec(&self, kind: PhaseKind, f: &Formulation, budget: Budget) -> PhaseSpec {
        let restricted = matches!(
            kind,
            PhaseKind::HorizonRestrictedFeasibility | PhaseKind::HorizonRestricted
        );
        PhaseSpec {
            kind,
            formulation: f.options,
            budget,
            solver: if restricted {
                PhaseSolver::Portfolio {
                    members: self.options.restricted_portfolio,
                }
            } else {
                PhaseSolver::Single
            },
            seed: self.options.seed,
            mip_start: kind.mip_start(),
            max_binaries: None,
            min_binaries: None,
        }
    }

    /// Solves the slab [from, to] of `f` as `kind` says with `budget`; `None` when the slab is
    /// empty by its column bounds.
    fn solve(
        &self,
        tracker: &mut Tracker,
        observer: &mut dyn PipelineObserver,
        f: &Formulation,
        (from, to): (usize, usize),
        kind: PhaseKind,
        budget: Budget,
    ) -> Result<Option<SlabRun>, PipelineError> {
        let Some(model) = horizon_slab(f, from, to) else {
            return Ok(None);
        };
        let slab = Formulation {
            model,
            vars: f.vars.clone(),
            options: f.options,
            families: f.families.clone(),
        };
        let spec = self.spec(kind, f, budget);
        let run = run_phase(
            self.scenario,
            self.options,
            &spec,
            &slab,
            self.backend,
            observer,
            tracker,
            self.start,
        )?;
        let r = SlabRun {
            status: run.report.status,
            bound: run.report.bound,
            objective: run.report.objective,
            nodes: run.report.nodes,
            stopped: run.stopped,
        };
        tracker.record(self.scenario, self.options, &spec, &slab, run);
        Ok(Some(r))
    }

    /// The group [from, to] of the full model after `run` (`None`: empty by its column bounds).
    fn group(
        &self,
        (from, to): (usize, usize),
        kind: PhaseKind,
        run: Option<&SlabRun>,
    ) -> HorizonGroup {
        let time_s = self.start.elapsed().as_secs_f64();
        let Some(r) = run else {
            return HorizonGroup {
                from,
                to,
                bound: GroupBound::Infeasible,
                phase: "bounds".to_string(),
                status: Some(SolveStatus::Infeasible),
                time_s,
                nodes: Some(0),
            };
        };
        let bound = match r.status {
            SolveStatus::Infeasible => GroupBound::Infeasible,
            // A zero-objective solve proves nothing about the effort.
            _ if kind.zero_objective() => GroupBound::Unsolved,
            SolveStatus::Optimal => {
                GroupBound::Solved(r.bound.or(r.objective).unwrap_or(f64::NEG_INFINITY))
            }
            _ => r.bound.map_or(GroupBound::Unsolved, GroupBound::Solved),
        };
        HorizonGroup {
            from,
            to,
            bound,
            phase: kind.name().to_string(),
            status: Some(r.status),
            time_s,
            nodes: r.nodes,
        }
    }

    /// Solves one horizon of steps 2–4 until `end_share` of the limit: its open visit schedules
    /// ([`Slabs::solve_schedules`]) or its slab with the objective (phase `horizon-effort` at
    /// N* = `n_star`, `horizon-rest` above). Returns its group and whether the user stopped the
    /// run.
    #[allow(clippy::too_many_arguments)]
    fn solve_horizon(
        &self,
        tracker: &mut Tracker,
        observer: &mut dyn PipelineObserver,
        full: &Formulation,
        work: &mut HorizonWork,
        n_star: usize,
        effort_lower: f64,
        end_share: f64,
        outer: f64,
    ) -> Result<(HorizonGroup, bool), PipelineError> {
        let m = work.horizon;
        if let Some(records) = work.schedules.as_mut() {
            let fixed_chain = if work.fixed_chain_done {
                None
            } else {
                work.fixed_chain_done = true;
                self.fixed_chain_model(full)?
            };
            return self.solve_schedules(
                tracker,
                observer,
                (full, fixed_chain),
                m,
                records,
                effort_lower,
                end_share,
                outer,
            );
        }
        let kind = if m == n_star {
            PhaseKind::HorizonEffort
        } else {
            PhaseKind::HorizonRest
        };
        let run = self.solve(
            tracker,
            observer,
            full,
            (m, m),
            kind,
            Budget::until(end_share),
        )?;
        let stopped = run.as_ref().is_some_and(|r| r.stopped);
        Ok((self.group((m, m), kind, run.as_ref()), stopped))
    }

    /// One horizon by visit schedule, in rounds of a work queue on [`PipelineOptions::workers`]
    /// threads until `end_share` of the limit, each solve with the best objective so far as its
    /// cutoff: a triage round gives every schedule never solved at most [`TRIAGE_SHARE`] of the
    /// limit (presolve settles most of them at once), then the schedules still open get the rest
    /// of the time (the best plan's schedule first, with the plan as MIP start, then the lowest
    /// bounds). `records` (from [`schedule_records`]) are updated in place, so that a later call
    /// resumes the schedules still open. Returns the group [n, n] bounded by the least schedule
    /// bound and whether the user stopped the run.
    ///
    /// `outer` is the least bound of the plans of the other horizons (+∞ without any): while a
    /// round runs, the queue's bound of its schedules, with the bounds of the schedules outside the
    /// round and `outer`, is the mission's bound, passed on live and kept in the trace
    /// ([`MissionBound`]).
    ///
    /// With `fixed_chain` (the least feasible horizon's first call), the schedules the triage
    /// round leaves open are solved first with the chain fixed to the file order
    /// ([`Slabs::fixed_chain_round`]), for an incumbent and cutoff before the free-chain round.
    #[allow(clippy::too_many_arguments)]
    fn solve_schedules(
        &self,
        tracker: &mut Tracker,
        observer: &mut dyn PipelineObserver,
        (full, fixed_chain): (&Formulation, Option<&Formulation>),
        n: usize,
        records: &mut [ScheduleRecord],
        effort_lower: f64,
        end_share: f64,
        outer: f64,
    ) -> Result<(HorizonGroup, bool), PipelineError> {
        let kind = PhaseKind::HorizonSchedules;
        let triage = self
            .options
            .time_limit
            .mul_f64(TRIAGE_SHARE)
            .max(std::time::Duration::from_secs(1));
        let mut stopped = false;
        let mut last_status = SolveStatus::NoSolution;
        let mut nodes_total: Option<u64> = Some(0);
        let end = self.options.time_limit.mul_f64(end_share.min(1.0));
        let budget = Budget::until(end_share);
        let trivial = n as f64 + effort_lower;
        let key = |r: &ScheduleRecord| r.bound.lower_bound(trivial);
        for round in 0..2 {
            let left = end.saturating_sub(self.start.elapsed());
            if stopped || left.is_zero() {
                break;
            }
            if let (1, Some(fixed)) = (round, fixed_chain) {
                let open = open_schedules(records, round, best_visits(tracker), trivial);
                stopped =
                    self.fixed_chain_round(tracker, observer, fixed, n, &open, records, end_share)?;
                if stopped {
                    break;
                }
            }
            // The open schedules of this round: the best plan's first, then the lowest bounds
            // (the group's bound is the least of them).
            let incumbent = tracker.best_plan().map(|p| p.target_visits.clone());
            let mut open = open_schedules(records, round, best_visits(tracker), trivial);
            if open.is_empty() {
                if round == 0 {
                    continue;
                }
                break;
            }
            // Past the triage round every open schedule may run to the end (equal slices of the
            // time left, tried on generated missions, restarted the solves too often to pay:
            // docs/formulations.md).
            let slice = (round == 0).then_some(triage);
            // The schedules' bound changes: each model is built when its solve starts (a
            // horizon's schedules together would hold hundreds of copies of the mission's model,
            // and building them all first took 17 s of a 30 s run on a 40455-binary mission). A
            // schedule empty by its column bounds is infeasible without a solve.
            let mut items: Vec<QueueModel> = Vec::with_capacity(open.len());
            open.retain(|&i| match schedule_bounds(full, n, &records[i].visits) {
                Some(bounds) => {
                    items.push(QueueModel {
                        bounds,
                        takes_start: Some(&records[i].visits) == incumbent.as_ref(),
                        time_limit: slice,
                    });
                    true
                }
                None => {
                    records[i].status = Some(SolveStatus::Infeasible);
                    records[i].bound = GroupBound::Infeasible;
                    records[i].nodes = Some(0);
                    false
                }
            });
            if items.is_empty() {
                continue;
            }
            // The plans outside this round: the other horizons', and those of the schedules it
            // does not solve (each at least the horizon's trivial bound). A round's bound b of
            // its schedules then gives the mission min(others, max(b, floor)).
            let others = (0..records.len())
                .filter(|i| !open.contains(i))
                .map(|i| key(&records[i]))
                .fold(outer, f64::min);
            // Every schedule of the round keeps what an earlier solve proved (at least the
            // trivial bound), so the least of those is a floor of the round's bound.
            let floor = open
                .iter()
                .map(|&i| key(&records[i]))
                .fold(f64::INFINITY, f64::min)
                .max(trivial);
            let mission_bound = MissionBound {
                outer: others,
                floor,
            };
            let spec = self.spec(kind, full, budget);
            let (run, queue) = run_queue_phase(
                self.scenario,
                self.options,
                &spec,
                full,
                &items,
                self.options.workers,
                Some(mission_bound),
                observer,
                tracker,
                self.start,
            )?;
            for (&i, (report, cutoff)) in open.iter().zip(queue.reports.iter().zip(&queue.cutoffs))
            {
                let Some(report) = report else { continue };
                let r = &mut records[i];
                // Nodes over both rounds: a first solve's own count, then the sum (unknown once
                // a solve could not count them).
                r.nodes = match (r.status, r.nodes, report.nodes) {
                    (None, _, b) => b,
                    (Some(_), Some(a), Some(b)) => Some(a + b),
                    _ => None,
                };
                r.cutoff = *cutoff;
                r.status = Some(report.status);
                let bound = rccs_backends::queue::report_bound(report);
                let now = schedule_bound(r.status, report.objective, bound, *cutoff);
                // A schedule solved again (a later round or call) keeps the tighter of its two
                // bounds (both hold) and its best plan.
                r.bound = tighter_group_bound(r.bound, now);
                r.objective = match (r.objective, report.objective) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                };
            }
            last_status = run.report.status;
            nodes_total = match (nodes_total, run.report.nodes) {
                (Some(a), Some(b)) => Some(a + b),
                _ => None,
            };
            stopped = run.stopped;
            tracker.record(self.scenario, self.options, &spec, full, run);
            if round > 0 && slice.is_none() {
                break;
            }
        }
        let bounds: Vec<GroupBound> = records.iter().map(|r| r.bound).collect();
        let b = schedules_bound(&bounds, n as f64 + effort_lower);
        let group = HorizonGroup {
            from: n,
            to: n,
            bound: if b == f64::INFINITY {
                GroupBound::Infeasible
            } else {
                GroupBound::Solved(b)
            },
            phase: kind.name().to_string(),
            status: Some(last_status),
            time_s: self.start.elapsed().as_secs_f64(),
            nodes: nodes_total,
        };
        Ok((group, stopped))
    }

    /// The fixed-chain round of horizon `n`'s open schedules (`open`, indices into `records`, in
    /// the order the free-chain round takes them): each schedule's model with the chain fixed to
    /// the file order (`fixed`, the decomposition's other encodings kept), with the objective, as
    /// a work queue until [`FIXED_CHAIN_SHARE`] of the limit from now, each solve at most that
    /// long, the best plan as MIP start where it encodes. Its plans are plans of the mission:
    /// the best becomes the incumbent, the MIP start and cutoff of the free-chain round that
    /// follows. Its bounds and infeasibility prove nothing about the mission (the fixed chain is
    /// a restriction), so the schedules' records are left as they are. Returns whether the user
    /// stopped the run.
    #[allow(clippy::too_many_arguments)]
    fn fixed_chain_round(
        &self,
        tracker: &mut Tracker,
        observer: &mut dyn PipelineObserver,
        fixed: &Formulation,
        n: usize,
        open: &[usize],
        records: &[ScheduleRecord],
        end_share: f64,
    ) -> Result<bool, PipelineError> {
        let incumbent = tracker.best_plan().map(|p| p.target_visits.clone());
        let slice = self
            .options
            .time_limit
            .mul_f64(FIXED_CHAIN_SHARE)
            .max(std::time::Duration::from_secs(1));
        let items: Vec<QueueModel> = open
            .iter()
            .filter_map(|&i| {
                let bounds = schedule_bounds(fixed, n, &records[i].visits)?;
                Some(QueueModel {
                    bounds,
                    takes_start: Some(&records[i].visits) == incumbent.as_ref(),
                    time_limit: Some(slice),
                })
            })
            .collect();
        if items.is_empty() {
            return Ok(false);
        }
        let share = slice.as_secs_f64() / self.options.time_limit.as_secs_f64();
        let budget = Budget::until(self.share_from_now(share, end_share));
        let spec = self.spec(PhaseKind::HorizonRestricted, fixed, budget);
        let (run, _) = run_queue_phase(
            self.scenario,
            self.options,
            &spec,
            fixed,
            &items,
            self.options.workers,
            None,
            observer,
            tracker,
            self.start,
        )?;
        let stopped = run.stopped;
        tracker.record(self.scenario, self.options, &spec, fixed, run);
        Ok(stopped)
    }

    /// The end of a phase that may run `share` of the limit from now, capped at `cap`.
    fn share_from_now(&self, share: f64, cap: f64) -> f64 {
        let now = self.start.elapsed().as_secs_f64() / self.options.time_limit.as_secs_f64();
        (now + share).min(cap)
    }
}

/// Runs strategy `horizon` (see the module docs).
pub(super) fn run_horizon(
    scenario: &Scenario,
    options: &PipelineOptions,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
) -> Result<PlanOutcome, PipelineError> {
    let full = formulate(scenario, &options.decomposition.apply(&options.formulation))?;
    run_horizon_of(scenario, options, backend, observer, start, full, false)
}

/// Strategy `horizon` on the built model `full`; with `receding_first` the receding-horizon
/// planner runs first (as the first phase of `receding_first`, up to `1 − full_reserve` of the
/// limit) and its plan is the incumbent the decomposition starts from: the feasibility loop then
/// stops at the first horizon its quick solve does not prove infeasible (at the latest the plan's),
/// and every schedule's cutoff is at most the plan's objective.
pub(super) fn run_horizon_of(
    scenario: &Scenario,
    options: &PipelineOptions,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
    full: Formulation,
    receding_first: bool,
) -> Result<PlanOutcome, PipelineError> {
    let statistics = full.statistics();
    let mut tracker = Tracker::new(full.model.objective().sense);
    // The restriction of the staged strategies finds plans much sooner (its plans are plans of
    // the mission; its bounds and infeasibility prove nothing about the mission).
    let restricted = if full.options.chain == ChainMode::Free {
        formulate_if_start_fits(scenario, &restricted_formulation(&full.options))?
    } else {
        None
    };
    if receding_first {
        let end_share = 1.0 - options.full_reserve;
        let spec = race_phase(PhaseKind::Receding, options.formulation, options, end_share);
        // With a second core (and no node budget, which a race would share unpredictably) a
        // fixed-chain search races the receding planner for the first plan (`pipeline::race`):
        // the whole restriction on a mission of at most two windows, else the fixed-chain
        // receding planner. The side runs on the first-plan backend: its traits decide.
        let racing = options.workers >= 2 && options.node_limit.is_none();
        let zero_objective_helps =
            options.first_plan_zero_objective_helps(backend.zero_objective_speeds_feasibility());
        let whole = side_spec(options, zero_objective_helps, end_share);
        let whole_side = RaceSide::whole_restriction(scenario, options);
        // The whole restriction's model in the side's encodings (`restricted` when they agree).
        let side_model = match &restricted {
            Some(r) if racing && whole_side && r.options == whole.formulation => {
                Some(std::borrow::Cow::Borrowed(r))
            }
            Some(_) if racing && whole_side => {
                formulate_if_start_fits(scenario, &whole.formulation)?.map(std::borrow::Cow::Owned)
            }
            _ => None,
        };
        let side = match (&restricted, &side_model) {
            (_, Some(model)) => Some(RaceSide::Restriction {
                spec: whole,
                model: model.as_ref(),
            }),
            (Some(_), None) if racing && !whole_side => Some(RaceSide::Receding {
                spec: receding_side_spec(options, end_share),
            }),
            _ => None,
        };
        let stopped = match &side {
            Some(side) => race_first_plan(
                scenario,
                options,
                &spec,
                side,
                backend,
                observer,
                &mut tracker,
                start,
            )?,
            None => {
                run_receding_phase(
                    scenario,
                    options,
                    &spec,
                    backend,
                    observer,
                    &mut tracker,
                    start,
                )?
                .0
            }
        };
        if stopped {
            return Ok(tracker.finish(&statistics, backend.name(), start.elapsed().as_secs_f64()));
        }
    }
    let n_var = full.vars.horizon.ok_or_else(|| {
        PipelineError::Formulation(FormulationError::Options(
            "strategy horizon needs the horizon column N".to_string(),
        ))
    })?;
    let (effort_lower, n_coef) = effort_lower_bound(&full.model, n_var);
    if full.model.objective().sense != Sense::Minimize || n_coef != 1.0 {
        return Err(PipelineError::Options(
            "strategy horizon needs an objective N + effort (minimised, N with coefficient 1)"
                .to_string(),
        ));
    }
    let var = &full.model.vars()[n_var.0];
    let (earliest, max_horizon) = (var.lower.round() as usize, var.upper.round() as usize);
    let slabs = Slabs {
        scenario,
        options,
        backend,
        start,
        fixed_chain: std::cell::OnceCell::new(),
    };
    let mut groups: Vec<HorizonGroup> = Vec::new();
    let mut schedules: Vec<ScheduleRecord> = Vec::new();
    let mut stopped = false;
    let feasibility_end = options.time_limit.mul_f64(FEASIBILITY_SHARE);

    // 1. Feasibility at fixed horizons.
    let mut h = earliest;
    let mut n_star = None;
    while h <= max_horizon && start.elapsed() < feasibility_end && !stopped {
        let kind = PhaseKind::HorizonFeasibility;
        // A quick try of the mission's slab: presolve often proves a short horizon infeasible.
        let quick = Budget::Shares {
            end_share: slabs.share_from_now(QUICK_SHARE, FEASIBILITY_SHARE),
            soft_share: 0.0,
        };
        let run = slabs.solve(&mut tracker, observer, &full, (h, h), kind, quick)?;
        stopped = run.as_ref().is_some_and(|r| r.stopped);
        let mut settled = run
            .as_ref()
            .is_none_or(|r| r.status == SolveStatus::Infeasible);
        let mut last = run;
        if !settled && tracker.best_plan().is_none() && !stopped {
            // The restriction's slab with a zero objective for a plan at this horizon.
            if let Some(r) = &restricted {
                let budget = Budget::Shares {
                    end_share: FEASIBILITY_SHARE,
                    soft_share: 0.0,
                };
                let kind = PhaseKind::HorizonRestrictedFeasibility;
                let run = slabs.solve(&mut tracker, observer, r, (h, h), kind, budget)?;
                stopped = run.as_ref().is_some_and(|r| r.stopped);
            }
            if tracker.best_plan().is_none() && !stopped && start.elapsed() < feasibility_end {
                // No plan from the restriction: the mission's slab for the rest of the share.
                let budget = Budget::Shares {
                    end_share: FEASIBILITY_SHARE,
                    soft_share: 0.0,
                };
                last = slabs.solve(&mut tracker, observer, &full, (h, h), kind, budget)?;
                stopped = last.as_ref().is_some_and(|r| r.stopped);
                settled = last
                    .as_ref()
                    .is_none_or(|r| r.status == SolveStatus::Infeasible);
            }
        }
        if settled {
            groups.push(slabs.group((h, h), kind, last.as_ref()));
            h += 1;
        } else {
            if tracker.best_plan().is_some() {
                n_star = Some(h);
            }
            break;
        }
    }
    let push_trace = |tracker: &mut Tracker, groups: &[HorizonGroup], phase: &str| {
        let b = combined_bound(groups, effort_lower);
        tracker.push_bound(start.elapsed().as_secs_f64(), b, phase);
    };
    if !stopped && h <= max_horizon {
        match n_star {
            Some(n) => {
                push_trace(
                    &mut tracker,
                    &[groups.as_slice(), &[trivial_group(n, max_horizon, start)]].concat(),
                    "horizon-feasibility",
                );
                // 2. and 3. The effort at N*, then the longer horizons one at a time while their
                //    trivial bound is below the incumbent, each with half of the time left (all of
                //    it for the last one open). A horizon with few visit schedules is
                //    split by them (each far smaller and tighter than the slab; they find their
                //    own plans); otherwise its slab is solved (at N*, the restriction's slab first,
                //    as in `staged`), warm-started with the best plan.
                let mut open_work: Vec<HorizonWork> = Vec::new();
                let mut m = n;
                while m <= max_horizon {
                    let incumbent = tracker.best_objective().unwrap_or(f64::INFINITY);
                    let tol = options.relative_gap * incumbent.abs().max(1.0);
                    let left = options.time_limit.saturating_sub(start.elapsed());
                    let last = last_open_horizon(m, max_horizon, effort_lower, incumbent - tol);
                    let Some(last) = last.filter(|_| !stopped && !left.is_zero()) else {
                        break;
                    };
                    if m > n {
                        push_trace(
                            &mut tracker,
                            &[groups.as_slice(), &[trivial_group(m, max_horizon, start)]].concat(),
                            "horizon-effort",
                        );
                    }
                    // Half of what is left while longer horizons are open, else all of it: a plan
                    // at a shorter horizon is the better one, and it closes every horizon it beats.
                    let end_share = if last == m {
                        1.0
                    } else {
                        slabs.share_from_now(
                            0.5 * left.as_secs_f64() / options.time_limit.as_secs_f64(),
                            1.0,
                        )
                    };
                    let split = visit_schedules(scenario, &full, m, MAX_SCHEDULES)
                        .filter(|s| !s.is_empty());
                    let mut work = HorizonWork {
                        horizon: m,
                        schedules: split.map(schedule_records),
                        group: groups.len(),
                        // Only the least feasible horizon gets the fixed-chain round.
                        fixed_chain_done: m != n,
                    };
                    if let (Some(r), None, true) = (&restricted, &work.schedules, m == n) {
                        let budget = Budget::Shares {
                            end_share: (1.0 - options.full_reserve).min(end_share),
                            soft_share: slabs.share_from_now(options.restricted_share, end_share),
                        };
                        let kind = PhaseKind::HorizonRestricted;
                        let run = slabs.solve(&mut tracker, observer, r, (m, m), kind, budget)?;
                        stopped = run.as_ref().is_some_and(|r| r.stopped);
                    }
                    let (group, was_stopped) = if stopped {
                        (trivial_group(m, m, start), true)
                    } else {
                        // The other horizons: those settled so far, and the longer ones (not
                        // solved yet: their trivial bound).
                        let longer = if m < max_horizon {
                            vec![trivial_group(m + 1, max_horizon, start)]
                        } else {
                            Vec::new()
                        };
                        let outer =
                            combined_bound(&[groups.as_slice(), &longer].concat(), effort_lower);
                        slabs.solve_horizon(
                            &mut tracker,
                            observer,
                            &full,
                            &mut work,
                            n,
                            effort_lower,
                            end_share,
                            outer,
                        )?
                    };
                    stopped = was_stopped;
                    groups.push(group);
                    open_work.push(work);
                    m += 1;
                }
                if m <= max_horizon {
                    groups.push(trivial_group(m, max_horizon, start));
                }
                // 4. Time left (a better plan closed the horizons the shares were kept for):
                //    the horizons still open again, the lowest bound first, each with an equal
                //    share of what is left.
                let incumbent = tracker.best_objective().unwrap_or(f64::INFINITY);
                let tol = options.relative_gap * incumbent.abs().max(1.0);
                let mut again: Vec<&mut HorizonWork> = open_work
                    .iter_mut()
                    .filter(|w| groups[w.group].lower_bound(effort_lower) < incumbent - tol)
                    .collect();
                again.sort_by(|a, b| {
                    let key = |w: &HorizonWork| groups[w.group].lower_bound(effort_lower);
                    key(a).total_cmp(&key(b))
                });
                let count = again.len();
                for (done, work) in again.into_iter().enumerate() {
                    let incumbent = tracker.best_objective().unwrap_or(f64::INFINITY);
                    let tol = options.relative_gap * incumbent.abs().max(1.0);
                    let left = options.time_limit.saturating_sub(start.elapsed());
                    let bound = groups[work.group].lower_bound(effort_lower);
                    if stopped || left.is_zero() {
                        break;
                    }
                    if bound >= incumbent - tol {
                        continue;
                    }
                    let share = left.as_secs_f64()
                        / options.time_limit.as_secs_f64()
                        / (count - done) as f64;
                    let end_share = slabs.share_from_now(share, 1.0);
                    let outer = groups
                        .iter()
                        .enumerate()
                        .filter(|&(g, _)| g != work.group)
                        .map(|(_, g)| g.lower_bound(effort_lower))
                        .fold(f64::INFINITY, f64::min);
                    let (group, was_stopped) = slabs.solve_horizon(
                        &mut tracker,
                        observer,
                        &full,
                        work,
                        n,
                        effort_lower,
                        end_share,
                        outer,
                    )?;
                    stopped = was_stopped;
                    // A second solve of the same models: its bound holds as the first's does,
                    // so the group keeps the tighter one.
                    let earlier = &groups[work.group];
                    if group.lower_bound(effort_lower) >= earlier.lower_bound(effort_lower) {
                        groups[work.group] = group;
                    }
                }
                schedules = open_work
                    .into_iter()
                    .filter_map(|w| w.schedules)
                    .flatten()
                    .collect();
            }
            None => {
                // Step 1 ran out of time at h: the open horizons together, with the objective.
                let left = options.time_limit.saturating_sub(start.elapsed());
                if left.is_zero() {
                    groups.push(trivial_group(h, max_horizon, start));
                } else {
                    let kind = PhaseKind::HorizonRest;
                    let range = (h, max_horizon);
                    let run = slabs.solve(
                        &mut tracker,
                        observer,
                        &full,
                        range,
                        kind,
                        Budget::Remaining,
                    )?;
                    groups.push(slabs.group(range, kind, run.as_ref()));
                }
            }
        }
    } else if h <= max_horizon {
        groups.push(trivial_group(h, max_horizon, start));
    }
    debug_assert!(earliest > max_horizon || covers(&groups, earliest, max_horizon));
    let bound = combined_bound(&groups, effort_lower);
    tracker.push_bound(start.elapsed().as_secs_f64(), bound, "horizon");
    if stopped || observer.stop_requested() {
        tracker.stop_reason = Some(super::outcome::StopReason::Interrupted);
    }
    let mut outcome = tracker.finish(&statistics, backend.name(), start.elapsed().as_secs_f64());
    outcome.bound = bound.is_finite().then_some(bound);
    outcome.gap = relative_gap(outcome.objective, outcome.bound);
    outcome.status = match outcome.objective {
        Some(obj) if bound >= obj - options.relative_gap * obj.abs().max(1e-9) => {
            SolveStatus::Optimal
        }
        Some(_) => SolveStatus::Feasible,
        None if bound == f64::INFINITY => SolveStatus::Infeasible,
        None => SolveStatus::NoSolution,
    };
    outcome.horizon_proof = Some(HorizonProof {
        earliest,
        max_horizon,
        effort_lower_bound: effort_lower,
        groups,
        bound: outcome.bound,
        schedules,
    });
    Ok(outcome)
}

/// The last horizon of `m..=max_horizon` whose trivial bound N + `effort_lower` lies below
/// `below` (the incumbent less the gap's tolerance): horizons past it cannot hold a better plan.
/// `None` when not even `m` can.
///
/// Horizons are integers, so the last is the largest N with N + e_lo < below.
fn last_open_horizon(m: usize, max_horizon: usize, effort_lower: f64, below: f64) -> Option<usize> {
    // Not below (or not comparable, a NaN): no horizon from m on can beat it.
    if (m as f64 + effort_lower).partial_cmp(&below) != Some(std::cmp::Ordering::Less) {
        return None;
    }
    if !below.is_finite() {
        return Some(max_horizon);
    }
    // The largest integer strictly below `below − e_lo`.
    let x = below - effort_lower;
    let last = if x.fract() == 0.0 { x - 1.0 } else { x.floor() };
    Some((last as usize).clamp(m, max_horizon))
}

/// One horizon of steps 2–4: its visit schedules' records (`None`: solved as its slab) and the
/// index of its group.
struct HorizonWork {
    horizon: usize,
    schedules: Option<Vec<ScheduleRecord>>,
    group: usize,
    /// Whether the fixed-chain round of its schedules ran ([`Slabs::solve_schedules`]).
    fixed_chain_done: bool,
}

/// A group closed (or left open) by its trivial bound only.
fn trivial_group(from: usize, to: usize, start: Instant) -> HorizonGroup {
    HorizonGroup {
        from,
        to,
        bound: GroupBound::Unsolved,
        phase: "trivial".to_string(),
        status: None,
        time_s: start.elapsed().as_secs_f64(),
        nodes: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn open_schedules_put_the_incumbents_first_then_the_lowest_bounds() {
        let mut records = schedule_records(vec![vec![3, 8], vec![4, 8], vec![5, 8], vec![8, 2]]);
        // (3, 8) settled, (4, 8) cut at a limit with bound 8.6, (5, 8) cut with 8.5, (8, 2)
        // never run.
        records[0].status = Some(SolveStatus::Infeasible);
        records[0].bound = GroupBound::Infeasible;
        for (i, b) in [(1, 8.6), (2, 8.5)] {
            records[i].status = Some(SolveStatus::Feasible);
            records[i].bound = GroupBound::Solved(b);
        }
        // The triage round takes the schedules never run only.
        assert_eq!(open_schedules(&records, 0, None, 8.0), [3]);
        // Later rounds every unsettled one, the lowest bound first (never run: the trivial 8.0)…
        assert_eq!(open_schedules(&records, 1, None, 8.0), [3, 2, 1]);
        // …but the best plan's schedule before all.
        assert_eq!(open_schedules(&records, 1, Some(&[4, 8]), 8.0), [1, 3, 2]);
        // A settled schedule stays out even when it holds the best plan.
        records[1].status = Some(SolveStatus::Optimal);
        assert_eq!(open_schedules(&records, 1, Some(&[4, 8]), 8.0), [3, 2]);
    }

    fn group(from: usize, to: usize, bound: GroupBound) -> HorizonGroup {
        HorizonGroup {
            from,
            to,
            bound,
            phase: String::new(),
            status: None,
            time_s: 0.0,
            nodes: None,
        }
    }

    #[test]
    fn longer_horizons_stay_open_while_their_trivial_bound_is_below_the_incumbent() {
        // Incumbent 8.64, no effort below 0: N = 6, 7, 8 could hold a better plan, 9 cannot.
        assert_eq!(last_open_horizon(6, 12, 0.0, 8.64), Some(8));
        // An integer incumbent: N = 8 with zero effort would only tie it.
        assert_eq!(last_open_horizon(6, 12, 0.0, 8.0), Some(7));
        assert_eq!(last_open_horizon(9, 12, 0.0, 8.64), None);
        assert_eq!(last_open_horizon(8, 12, 0.0, 8.0), None);
        // Capped by N̄, and no incumbent leaves every horizon open.
        assert_eq!(last_open_horizon(6, 7, 0.0, 8.64), Some(7));
        assert_eq!(last_open_horizon(6, 12, 0.0, f64::INFINITY), Some(12));
        // A positive effort bound closes horizons sooner.
        assert_eq!(last_open_horizon(6, 12, 0.7, 8.64), Some(7));
    }

    #[test]
    fn infeasible_groups_do_not_bound_and_unsolved_ones_bound_trivially() {
        let groups = [
            group(3, 4, GroupBound::Infeasible),
            group(5, 5, GroupBound::Solved(5.2)),
            group(6, 9, GroupBound::Unsolved),
        ];
        assert_eq!(combined_bound(&groups, 0.0), 5.2);
        // A solver bound below the trivial one is lifted to it.
        let low = [group(5, 5, GroupBound::Solved(4.0))];
        assert_eq!(combined_bound(&low, 0.25), 5.25);
        assert_eq!(combined_bound(&[], 0.0), f64::INFINITY);
        assert_eq!(combined_bound(&groups[..1], 0.0), f64::INFINITY);
        assert_eq!(combined_bound(&groups[2..], 0.5), 6.5);
        assert!(covers(&groups, 3, 9));
        assert!(!covers(&groups[1..], 3, 9));
        assert!(!covers(&groups, 3, 8));
    }

    #[test]
    fn schedule_bounds_read_cutoffs_and_limits_soundly() {
        use SolveStatus::*;
        // Proven infeasible without a cutoff: no plan has the schedule.
        assert_eq!(
            schedule_bound(Some(Infeasible), None, None, None),
            GroupBound::Infeasible
        );
        // Infeasible under a cutoff: no plan beats the cutoff.
        assert_eq!(
            schedule_bound(Some(Infeasible), None, None, Some(8.79)),
            GroupBound::Solved(8.79)
        );
        assert_eq!(
            schedule_bound(Some(Optimal), Some(8.85), Some(8.85), None),
            GroupBound::Solved(8.85)
        );
        // At a limit: the solver bound, never above the cutoff it ran under.
        assert_eq!(
            schedule_bound(Some(Feasible), Some(8.9), Some(8.6), None),
            GroupBound::Solved(8.6)
        );
        assert_eq!(
            schedule_bound(Some(NoSolution), None, Some(8.95), Some(8.8)),
            GroupBound::Solved(8.8)
        );
        assert_eq!(
            schedule_bound(Some(NoSolution), None, None, None),
            GroupBound::Unsolved
        );
        assert_eq!(
            schedule_bound(None, None, None, Some(8.8)),
            GroupBound::Unsolved
        );
        // The horizon's bound: the least schedule bound, lifted to the trivial one.
        let b = [
            GroupBound::Solved(8.79),
            GroupBound::Infeasible,
            GroupBound::Solved(7.5),
        ];
        assert_eq!(schedules_bound(&b, 8.0), 8.0);
        assert_eq!(schedules_bound(&b[..2], 8.0), 8.79);
        assert_eq!(schedules_bound(&[], 8.0), f64::INFINITY);
    }

    #[test]
    fn paper_schedules_end_at_the_horizon_and_respect_the_leader_speed() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper_4x3.toml");
        let s = Scenario::from_file(path).expect("paper scenario");
        let full = formulate(&s, &rccs_model::formulation::FormulationOptions::default())
            .expect("formulates");
        let list = visit_schedules(&s, &full, 8, MAX_SCHEDULES).expect("few schedules");
        assert!(!list.is_empty());
        let per_step = s.params.sampling_period * s.params.speed_max;
        let d =
            rccs_model::scenario::generate::tour::polygon_distance(&s.targets[0], &s.targets[1]);
        for v in &list {
            assert_eq!(v.iter().max(), Some(&8), "{v:?}");
            let gap = v[0].abs_diff(v[1]) as f64;
            assert!(d <= gap * per_step + 1e-9, "{v:?}: targets {d} m apart");
        }
        // The targets are 1.92 m apart and the leader drives at most 0.88 m per step: both at
        // step 8 is pruned, and (4, 8) (the optimum's schedule) is kept.
        assert!(!list.contains(&vec![8, 8]));
        assert!(list.contains(&vec![4, 8]));
        // Every schedule's slab fixes its visits; too small a limit gives up.
        for v in &list {
            let m = schedule_slab(&full, 8, v).expect("slab");
            for (e, cols) in full.vars.target.iter().enumerate() {
                if let Some(id) = cols[v[e]] {
                    assert_eq!(m.vars()[id.0].lower, 1.0);
                }
            }
        }
        assert!(visit_schedules(&s, &full, 8, 1).is_none() || list.len() <= 1);
    }

    /// A random mission: per horizon n in [lo, hi] either no plan or a set of plan objectives
    /// n + effort (effort ≥ e_lo). The groups partition [lo, hi]; each group is proven infeasible
    /// only if it has no plan, and a solved group's bound is at most its best plan's objective.
    /// (lo, hi, efforts per horizon, group lengths, (kind, fraction) per group).
    type Mission = (usize, usize, Vec<Vec<f64>>, Vec<usize>, Vec<(u8, f64)>);

    fn mission() -> impl Strategy<Value = Mission> {
        (0usize..4, 1usize..6).prop_flat_map(|(lo, len)| {
            let hi = lo + len - 1;
            (
                Just(lo),
                Just(hi),
                prop::collection::vec(prop::collection::vec(0.0f64..0.999, 0..3), len),
                prop::collection::vec(1usize..3, len),
                prop::collection::vec((0u8..3, 0.0f64..1.0), len),
            )
        })
    }

    proptest! {
        #[test]
        fn the_combined_bound_never_exceeds_a_plan((lo, hi, efforts, cuts, kinds) in mission()) {
            // Plans per horizon: objective n + effort.
            let plans: Vec<Vec<f64>> = efforts
                .iter()
                .enumerate()
                .map(|(i, es)| es.iter().map(|e| (lo + i) as f64 + e).collect())
                .collect();
            // Partition [lo, hi] into groups of the random lengths.
            let mut groups = Vec::new();
            let mut from = lo;
            let mut i = 0;
            while from <= hi {
                let to = (from + cuts[i] - 1).min(hi);
                let best = (from..=to)
                    .flat_map(|n| plans[n - lo].iter().copied())
                    .fold(f64::INFINITY, f64::min);
                let (kind, frac) = kinds[i];
                let bound = match kind {
                    // Infeasible only when it truly has no plan.
                    0 if best.is_infinite() => GroupBound::Infeasible,
                    1 if best.is_finite() => GroupBound::Solved(from as f64 + frac * (best - from as f64)),
                    1 => GroupBound::Solved(from as f64 + 1e6 * frac),
                    _ => GroupBound::Unsolved,
                };
                groups.push(group(from, to, bound));
                from = to + 1;
                i += 1;
            }
            prop_assert!(covers(&groups, lo, hi));
            let b = combined_bound(&groups, 0.0);
            let optimum = plans.iter().flatten().copied().fold(f64::INFINITY, f64::min);
            // Never above any plan's objective; +∞ exactly when there is no plan and every
            // group is proven infeasible.
            prop_assert!(b <= optimum + 1e-12, "bound {b} above the optimum {optimum}");
            if b == f64::INFINITY {
                prop_assert!(optimum.is_infinite());
            }
            // Never below lo (every plan costs at least its horizon).
            prop_assert!(b >= lo as f64);
        }
    }
}
