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
//! 1. **Feasibility at fixed horizons** (phase `horizon-feasibility`, zero objective, so each
//!    solve ends at its first plan): N = N_lo, N_lo + 1, … until one has a plan. Each horizon
//!    proven infeasible is closed for good; that horizon N* is the least one with a plan (all
//!    below it are proven infeasible). The loop stops at [`FEASIBILITY_SHARE`] of the time limit.
//! 2. **Effort at N*** (phase `horizon-effort`): the group [N*, N*] with its objective, warm-started
//!    with the plan of step 1.
//! 3. **Longer horizons** (phase `horizon-rest`): the group [N* + 1, N̄] is solved only while its
//!    trivial bound N* + 1 + e_lo is below the incumbent; otherwise it is closed by that bound.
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

use super::observer::PipelineObserver;
use super::outcome::PlanOutcome;
use super::planner::{Budget, MipStartRule, PhaseKind, PhaseSolver, PhaseSpec};
use super::runner::{run_phase, Tracker};
use super::{PipelineError, PipelineOptions};
use rccs_backends::{relative_gap, Backend, SolveStatus};
use rccs_model::formulation::{formulate, Formulation, FormulationError};
use rccs_model::ir::{MilpModel, Sense, VarId};
use rccs_model::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Share of the time limit after which the feasibility solves of step 1 stop (the horizon then
/// open and all above it are solved together with the objective).
pub const FEASIBILITY_SHARE: f64 = 0.6;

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
        let trivial = self.from as f64 + effort_lower;
        match self.bound {
            GroupBound::Infeasible => f64::INFINITY,
            GroupBound::Solved(b) if b.is_finite() => b.max(trivial),
            GroupBound::Solved(_) | GroupBound::Unsolved => trivial,
        }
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

/// Runs strategy `horizon` (see the module docs).
pub(super) fn run_horizon(
    scenario: &Scenario,
    options: &PipelineOptions,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
) -> Result<PlanOutcome, PipelineError> {
    let full = formulate(scenario, &options.formulation)?;
    let statistics = full.statistics();
    let mut tracker = Tracker::new(full.model.objective().sense);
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
    let mut groups: Vec<HorizonGroup> = Vec::new();
    let spec = |kind: PhaseKind, budget: Budget, mip_start: MipStartRule| PhaseSpec {
        kind,
        formulation: options.formulation,
        budget,
        solver: PhaseSolver::Single,
        seed: options.seed,
        mip_start,
    };
    let mut stopped = false;
    // Solves the group [from, to] as `spec` says and records it.
    let solve_group = |tracker: &mut Tracker,
                       observer: &mut dyn PipelineObserver,
                       from: usize,
                       to: usize,
                       spec: &PhaseSpec|
     -> Result<(HorizonGroup, bool, bool), PipelineError> {
        let Some(model) = horizon_slab(&full, from, to) else {
            let g = HorizonGroup {
                from,
                to,
                bound: GroupBound::Infeasible,
                phase: "bounds".to_string(),
                status: Some(SolveStatus::Infeasible),
                time_s: start.elapsed().as_secs_f64(),
                nodes: Some(0),
            };
            return Ok((g, false, false));
        };
        let slab = Formulation {
            model,
            vars: full.vars.clone(),
            options: full.options,
            families: full.families.clone(),
        };
        let run = run_phase(
            scenario, options, spec, &slab, backend, observer, tracker, start,
        )?;
        let report = run.report.clone();
        let was_stopped = run.stopped;
        tracker.record(scenario, options, spec, &slab, run);
        let has_plan = tracker.best_plan().is_some();
        let bound = match report.status {
            SolveStatus::Infeasible => GroupBound::Infeasible,
            // A zero-objective solve proves nothing about the effort.
            _ if spec.kind.zero_objective() => GroupBound::Unsolved,
            SolveStatus::Optimal => GroupBound::Solved(
                report
                    .bound
                    .or(report.objective)
                    .unwrap_or(f64::NEG_INFINITY),
            ),
            _ => report
                .bound
                .map_or(GroupBound::Unsolved, GroupBound::Solved),
        };
        let g = HorizonGroup {
            from,
            to,
            bound,
            phase: spec.name().to_string(),
            status: Some(report.status),
            time_s: start.elapsed().as_secs_f64(),
            nodes: report.nodes,
        };
        Ok((g, has_plan, was_stopped))
    };

    // 1. Feasibility at fixed horizons.
    let feasibility_end = options.time_limit.mul_f64(FEASIBILITY_SHARE);
    let mut h = earliest;
    let mut n_star = None;
    while h <= max_horizon && start.elapsed() < feasibility_end {
        let s = spec(
            PhaseKind::HorizonFeasibility,
            Budget::Shares {
                end_share: FEASIBILITY_SHARE,
                soft_share: 0.0,
            },
            MipStartRule::None,
        );
        let (g, has_plan, was_stopped) = solve_group(&mut tracker, observer, h, h, &s)?;
        let infeasible = g.bound == GroupBound::Infeasible;
        if infeasible {
            groups.push(g);
            h += 1;
        } else if has_plan {
            n_star = Some(h);
            break;
        } else {
            break;
        }
        if was_stopped {
            stopped = true;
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
                // 2. The effort at N*.
                let s = spec(
                    PhaseKind::HorizonEffort,
                    Budget::Remaining,
                    MipStartRule::BestPlan,
                );
                let (g, _, was_stopped) = solve_group(&mut tracker, observer, n, n, &s)?;
                groups.push(g);
                stopped = was_stopped;
                // 3. Longer horizons, only while they could hold a better plan.
                if n < max_horizon {
                    let trivial = (n + 1) as f64 + effort_lower;
                    let incumbent = tracker.best_objective().unwrap_or(f64::INFINITY);
                    let tol = options.relative_gap * incumbent.abs().max(1.0);
                    let left = options.time_limit.saturating_sub(start.elapsed());
                    if !stopped && trivial < incumbent - tol && !left.is_zero() {
                        push_trace(
                            &mut tracker,
                            &[
                                groups.as_slice(),
                                &[trivial_group(n + 1, max_horizon, start)],
                            ]
                            .concat(),
                            "horizon-effort",
                        );
                        let s = spec(
                            PhaseKind::HorizonRest,
                            Budget::Remaining,
                            MipStartRule::None,
                        );
                        let (g, _, _) =
                            solve_group(&mut tracker, observer, n + 1, max_horizon, &s)?;
                        groups.push(g);
                    } else {
                        groups.push(trivial_group(n + 1, max_horizon, start));
                    }
                }
            }
            None => {
                // Step 1 ran out of time at h: the open horizons together, with the objective.
                let s = spec(
                    PhaseKind::HorizonRest,
                    Budget::Remaining,
                    MipStartRule::None,
                );
                let left = options.time_limit.saturating_sub(start.elapsed());
                if left.is_zero() {
                    groups.push(trivial_group(h, max_horizon, start));
                } else {
                    let (g, _, _) = solve_group(&mut tracker, observer, h, max_horizon, &s)?;
                    groups.push(g);
                }
            }
        }
    } else if h <= max_horizon {
        groups.push(trivial_group(h, max_horizon, start));
    }
    debug_assert!(earliest > max_horizon || covers(&groups, earliest, max_horizon));
    let bound = combined_bound(&groups, effort_lower);
    tracker.push_bound(start.elapsed().as_secs_f64(), bound, "horizon");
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
    });
    Ok(outcome)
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
