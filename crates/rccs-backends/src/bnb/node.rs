//! Evaluation of one node: propagation, LP, pruning, heuristics, reduced-cost fixing, branching.
//!
//! [`evaluate`] is a pure function of the node, a [`Snapshot`] of the global state (cutoff,
//! pseudocosts) and the shared read-only context, so nodes can be evaluated on any thread and the
//! results merged in a fixed order (deterministic mode). Pruning decisions use only safe bounds:
//! the propagated domain, the LP's re-checked certificates and Lagrangian bounds (see
//! [`super::lp`]). A failed LP keeps the parent's bound and branches; a node that cannot be branched
//! any further and whose LP failed is *dropped* — its bound stays part of the global bound, and the
//! search can then no longer claim infeasibility.
//!
//! The two long heuristics, fractional diving and RINS, run inside the evaluation only while the
//! tree is small ([`Snapshot::defer_heuristics`] false: nothing else to do meanwhile, and their
//! plan is needed at once) or, for a dive, while there is no incumbent; otherwise the node returns
//! them as [`Deferred`] work, which the search runs as jobs of their own ([`run_deferred`])
//! and whose solutions it merges a fixed number of batches later (see [`super::parallel`]). A
//! worker that dives then holds up no batch, and the tree is still the same for every worker
//! count.

use super::branching::{self, Observation, Pseudocosts, SelectParams};
use super::domain::{propagate_from, reduced_cost_fixing, BoundChange, Domain};
use super::heuristics::{Context, Solution};
use super::lp::{LpStatus, LpWorker};
use super::problem::Problem;
use super::queue::{BranchInfo, Node};
use super::submip::{neighbourhood, search_neighbourhood, SubMipLimits};
use std::sync::Arc;

/// Relative distance between a node's bound and the incumbent above which the node is rounded as
/// if there were no incumbent.
const POOR_INCUMBENT_GAP: f64 = 0.1;

/// The global state a node evaluation sees (fixed for one batch).
#[derive(Debug, Clone)]
pub(crate) struct Snapshot {
    /// Internal incumbent objective, if any.
    pub incumbent: Option<f64>,
    /// The incumbent itself, in the batch that runs RINS only.
    pub incumbent_x: Option<Arc<Vec<f64>>>,
    /// The node of the batch that runs RINS around the incumbent, if any (chosen by the search).
    pub sub_mip_node: Option<u64>,
    /// Pseudocosts at the start of the batch.
    pub pseudocosts: Pseudocosts,
    /// Return dives and RINS as [`Deferred`] work instead of running them in place (the search
    /// sets it while the tree holds enough open nodes to keep the other workers busy meanwhile).
    pub defer_heuristics: bool,
}

/// Settings of node evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct EvalParams {
    /// Variable selection.
    pub select: SelectParams,
    /// Relative gap at which nodes are pruned against the incumbent.
    pub gap: f64,
    /// Run fractional diving at nodes whose id is a multiple of this (0: never).
    pub dive_every: u64,
    /// LP solves per dive.
    pub dive_lps: usize,
    /// Run rounding at every node while there is no incumbent, else every this many nodes.
    pub round_every: u64,
    /// Also round at every node while the incumbent is poor (more than [`POOR_INCUMBENT_GAP`]
    /// above the node's bound): the main tree does, a sub-MIP does not.
    pub round_while_poor: bool,
    /// Run RINS (see [`super::submip`]) at most every this many nodes once there is an incumbent
    /// (0: never).
    pub sub_mip_every: u64,
    /// Limits of each RINS search.
    pub sub_mip: SubMipLimits,
}

/// A child to be created by the merge (which assigns ids).
#[derive(Debug, Clone)]
pub(crate) struct ChildSpec {
    pub bound: f64,
    pub changes: Vec<BoundChange>,
    pub branch: BranchInfo,
}

/// What became of a node.
#[derive(Debug, Clone)]
pub(crate) enum Outcome {
    /// Proven infeasible.
    Infeasible,
    /// Closed with this safe bound (at or above the cutoff, or fully explored).
    Pruned(f64),
    /// Branched: children and the index of the preferred one.
    Branched {
        children: Vec<ChildSpec>,
        preferred: usize,
    },
    /// Given up for numerical reasons with this (inherited) bound.
    Dropped(f64),
    /// The LP relaxation is unbounded.
    Unbounded,
    /// Interrupted by the time limit or a stop request; the node goes back to the queue.
    Aborted,
}

/// A node's outcome plus what it found on the way.
#[derive(Debug, Clone)]
pub(crate) struct NodeResult {
    pub outcome: Outcome,
    pub solutions: Vec<Solution>,
    pub observations: Vec<Observation>,
    /// Heuristics the node asks for, to be run as jobs of their own ([`run_deferred`]).
    pub deferred: Vec<Deferred>,
}

/// A primal heuristic a node asks for, run apart from the node's evaluation ([`run_deferred`]);
/// its data are fixed when the node is evaluated, so the result does not depend on when or on
/// which thread it runs.
#[derive(Debug, Clone)]
pub(crate) enum Deferred {
    /// Fractional diving from the node's LP point `x` in its propagated domain, against the
    /// pruning threshold the node knew.
    Dive {
        domain: Domain,
        x: Vec<f64>,
        cutoff: f64,
    },
    /// RINS: a sub-search of the neighbourhood `sub` for a solution better than `incumbent`,
    /// guided by the pseudocosts of the node's batch.
    Rins {
        sub: Domain,
        incumbent: Option<f64>,
        pseudocosts: Pseudocosts,
    },
}

impl Deferred {
    /// Whether this is a RINS search (the longer kind: the search merges it later).
    pub fn is_rins(&self) -> bool {
        matches!(self, Deferred::Rins { .. })
    }
}

/// Runs a deferred heuristic with `lp` (any thread's): the solution it found, if any, checked as
/// every heuristic's.
pub(crate) fn run_deferred(
    ctx: &Context<'_>,
    params: &EvalParams,
    lp: &mut LpWorker<'_>,
    job: &Deferred,
) -> Option<Solution> {
    match job {
        Deferred::Dive { domain, x, cutoff } => {
            ctx.dive(lp, domain, x, params.dive_lps, *cutoff, &mut || true)
        }
        Deferred::Rins {
            sub,
            incumbent,
            pseudocosts,
        } => search_neighbourhood(ctx, params, lp, sub, *incumbent, pseudocosts, &mut || true),
    }
}

/// The pruning threshold for an internal incumbent value: nodes whose bound is at or above it cannot
/// contain a solution better than the incumbent by more than the gap tolerance (or, with an
/// integral objective, any better solution at all).
pub(crate) fn cutoff(p: &Problem, gap: f64, incumbent: Option<f64>) -> f64 {
    match incumbent {
        None => f64::INFINITY,
        Some(inc) => {
            let by_gap = inc - (gap * inc.abs()).max(1e-9 * inc.abs().max(1.0));
            if p.integral_objective {
                by_gap.max(inc - 1.0 + 1e-6)
            } else {
                by_gap
            }
        }
    }
}

/// Evaluates `node`.
pub(crate) fn evaluate(
    ctx: &Context<'_>,
    params: &EvalParams,
    snap: &Snapshot,
    lp: &mut LpWorker<'_>,
    node: &Node,
) -> NodeResult {
    let p = ctx.problem;
    let mut res = NodeResult {
        outcome: Outcome::Infeasible,
        solutions: Vec::new(),
        observations: Vec::new(),
        deferred: Vec::new(),
    };
    let mut d: Domain = ctx.root.clone();
    d.apply(&node.changes);
    let touched: Vec<usize> = node.changes.iter().map(|c| c.var).collect();
    if !propagate_from(p, &mut d, &touched, ctx.prop_budget) {
        return res;
    }
    let mut incumbent = snap.incumbent;
    let r = lp.solve(&d);
    match r.status {
        LpStatus::Aborted => {
            res.outcome = Outcome::Aborted;
            return res;
        }
        LpStatus::Infeasible => return res,
        LpStatus::Unbounded => {
            res.outcome = Outcome::Unbounded;
            return res;
        }
        LpStatus::Failed => {
            res.outcome = failed(ctx, lp, &d, node, &mut res.solutions);
            return res;
        }
        LpStatus::Optimal => {}
    }
    let Some(x) = r.x.as_deref() else {
        res.outcome = failed(ctx, lp, &d, node, &mut res.solutions);
        return res;
    };
    if let Some(b) = node.branch {
        res.observations.push(Observation {
            var: b.var,
            up: b.up,
            per_unit: (r.obj - b.parent_obj).max(0.0) / b.dist.max(1e-9),
        });
    }
    let bound = p.round_bound(node.bound.max(r.bound));
    let mut cut = cutoff(p, params.gap, incumbent);
    if bound >= cut {
        res.outcome = Outcome::Pruned(bound);
        return res;
    }
    let found = |res: &mut NodeResult, s: Solution, inc: &mut Option<f64>| {
        if inc.is_none_or(|i| s.0 < i) {
            *inc = Some(s.0);
        }
        res.solutions.push(s);
    };
    let cands = branching::candidates(p, &d, x);
    if cands.is_empty() {
        let mut fixed = d.clone();
        for &j in &p.int_vars {
            let v = x[j].round().clamp(fixed.lb[j], fixed.ub[j]);
            fixed.lb[j] = v;
            fixed.ub[j] = v;
        }
        if let Some(s) = ctx.complete(lp, &fixed) {
            found(&mut res, s, &mut incumbent);
            cut = cutoff(p, params.gap, incumbent);
        }
        if bound >= cut || d.integers_fixed(p) {
            // Either proven, or nothing is left to branch on: the bound stays in the global bound.
            res.outcome = if res.solutions.is_empty() && bound < cut {
                Outcome::Dropped(bound)
            } else {
                Outcome::Pruned(bound)
            };
            return res;
        }
        // An integral LP point (within INT_TOL) whose completion is not good enough: the LP
        // profits from residual fractions below the tolerance (a binary at 1 − 1e-7 in a big-M
        // row buys M · 1e-7 of slack). Split the unfixed integer variable whose residual buys the
        // most (residual × largest coefficient of its column), so that the child holding its
        // rounded value loses that slack; each side strictly shrinks the domain.
        let Some(j) = residual_split_var(p, &d, x) else {
            res.outcome = Outcome::Pruned(bound);
            return res;
        };
        let v = x[j].round().clamp(d.lb[j], d.ub[j]);
        let split = if v < d.ub[j] { v } else { v - 1.0 };
        let preferred = usize::from(v > split);
        res.outcome = split_children(
            node,
            bound,
            j,
            split,
            x[j],
            r.obj,
            Vec::new(),
            None,
            preferred,
        );
        return res;
    }
    // Heuristics.
    let every = |k: u64| k > 0 && node.id.is_multiple_of(k);
    // Rounding at every node while there is no incumbent, or only a poor one (a MIP start from a
    // restricted model: one_relay_wall's fixed-chain plan is 51 % above the root bound), else
    // every `round_every` nodes.
    let poor =
        |inc: f64| params.round_while_poor && inc - bound > POOR_INCUMBENT_GAP * inc.abs().max(1.0);
    if incumbent.is_none_or(poor) || every(params.round_every) {
        if let Some(s) = ctx.round(lp, &d, x) {
            found(&mut res, s, &mut incumbent);
        }
    }
    if every(params.dive_every) {
        let job = Deferred::Dive {
            domain: d.clone(),
            x: x.to_vec(),
            cutoff: cutoff(p, params.gap, incumbent),
        };
        // Without an incumbent the dive's plan is what lets this node and the next ones be
        // pruned at all: it runs here, before the node's outcome.
        if snap.defer_heuristics && incumbent.is_some() {
            res.deferred.push(job);
        } else if let Some(s) = run_deferred(ctx, params, lp, &job) {
            found(&mut res, s, &mut incumbent);
        }
    }
    if snap.sub_mip_node == Some(node.id) {
        // RINS around the best solution this node knows: its own if rounding found a better one,
        // else the batch's incumbent.
        let own = res.solutions.iter().min_by(|a, b| a.0.total_cmp(&b.0));
        let centre = match (own, snap.incumbent_x.as_deref()) {
            (Some(s), _) if incumbent == Some(s.0) => Some(s.1.as_slice()),
            (_, Some(x)) => Some(x.as_slice()),
            _ => None,
        };
        let shares = params.sub_mip.shares;
        // The neighbourhood lies in the root box, not this node's: it must contain its centre.
        if let Some(sub) = centre.and_then(|c| neighbourhood(ctx, ctx.root, x, Some(c), shares)) {
            let job = Deferred::Rins {
                sub,
                incumbent,
                pseudocosts: snap.pseudocosts.clone(),
            };
            if snap.defer_heuristics {
                res.deferred.push(job);
            } else if let Some(s) = run_deferred(ctx, params, lp, &job) {
                found(&mut res, s, &mut incumbent);
            }
        }
    }
    cut = cutoff(p, params.gap, incumbent);
    if bound >= cut {
        res.outcome = Outcome::Pruned(bound);
        return res;
    }
    // Reduced-cost fixing against the cutoff.
    let mut fixings = Vec::new();
    if let (Some(red), true) = (
        r.reduced.as_deref(),
        cut.is_finite() && r.lagrangian.is_finite(),
    ) {
        fixings = reduced_cost_fixing(p, &d, red, r.lagrangian, cut);
        d.apply(&fixings);
    }
    let choice = branching::select(
        &d,
        x,
        r.obj,
        node.depth,
        &cands,
        &snap.pseudocosts,
        &params.select,
        lp,
        &mut res.observations,
    );
    let j = choice.var;
    let v = choice.value;
    let preferred = usize::from(v - v.floor() >= 0.5);
    let mut out = split_children(
        node,
        bound,
        j,
        v.floor(),
        v,
        r.obj,
        fixings,
        choice.child_bounds,
        preferred,
    );
    if let Outcome::Branched {
        children,
        preferred,
    } = &mut out
    {
        let (down_inf, up_inf) = choice.infeasible;
        let keep: Vec<ChildSpec> = children
            .drain(..)
            .filter(|c| !((c.branch.up && up_inf) || (!c.branch.up && down_inf)))
            .map(|mut c| {
                c.bound = p.round_bound(c.bound);
                c
            })
            .collect();
        *preferred = (*preferred).min(keep.len().saturating_sub(1));
        if keep.is_empty() {
            res.outcome = Outcome::Infeasible;
            return res;
        }
        *children = keep;
    }
    res.outcome = out;
    res
}

/// The unfixed integer variable whose residual fraction `|x_j − round(x_j)|`, weighted by the
/// largest absolute coefficient of its column, is largest (lowest index on ties; a variable with
/// no residual at all still qualifies, so an unfixed variable is always found when one exists).
fn residual_split_var(p: &Problem, d: &Domain, x: &[f64]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for &j in &p.int_vars {
        if d.lb[j] >= d.ub[j] {
            continue;
        }
        let scale = p.col(j).fold(1.0f64, |a, (_, v)| a.max(v.abs()));
        let score = Problem::frac(x[j]) * scale;
        if best.is_none_or(|(_, s)| score > s) {
            best = Some((j, score));
        }
    }
    best.map(|(j, _)| j)
}

/// Two children `x_j <= split` and `x_j >= split + 1`.
#[allow(clippy::too_many_arguments)]
fn split_children(
    node: &Node,
    bound: f64,
    j: usize,
    split: f64,
    value: f64,
    obj: f64,
    extra: Vec<BoundChange>,
    child_bounds: Option<(f64, f64)>,
    preferred: usize,
) -> Outcome {
    let mut base = node.changes.clone();
    base.extend(extra);
    let (bd, bu) = child_bounds.unwrap_or((bound, bound));
    let mut down = base.clone();
    down.push(BoundChange {
        var: j,
        lower: f64::NEG_INFINITY,
        upper: split,
    });
    let mut up = base;
    up.push(BoundChange {
        var: j,
        lower: split + 1.0,
        upper: f64::INFINITY,
    });
    Outcome::Branched {
        children: vec![
            ChildSpec {
                bound: bound.max(bd),
                changes: down,
                branch: BranchInfo {
                    var: j,
                    up: false,
                    dist: (value - split).max(0.0),
                    parent_obj: obj,
                },
            },
            ChildSpec {
                bound: bound.max(bu),
                changes: up,
                branch: BranchInfo {
                    var: j,
                    up: true,
                    dist: (split + 1.0 - value).max(0.0),
                    parent_obj: obj,
                },
            },
        ],
        preferred,
    }
}

/// A node whose LP failed: keep the parent's bound and branch on an unfixed integer variable (the
/// one with the widest domain, lowest index on ties), or, when every integer is fixed, decide the
/// single remaining integer point exactly (pure-integer models) or drop the node.
fn failed(
    ctx: &Context<'_>,
    lp: &mut LpWorker<'_>,
    d: &Domain,
    node: &Node,
    solutions: &mut Vec<Solution>,
) -> Outcome {
    let p = ctx.problem;
    let mut best: Option<(usize, f64)> = None;
    for &j in &p.int_vars {
        let w = d.ub[j] - d.lb[j];
        if w > 0.0 && best.is_none_or(|(_, bw)| w > bw) {
            best = Some((j, w));
        }
    }
    match best {
        Some((j, _)) => {
            let (l, u) = (d.lb[j], d.ub[j]);
            let split = if l.is_finite() && u.is_finite() {
                ((l + u) / 2.0).floor()
            } else if l.is_finite() {
                l
            } else if u.is_finite() {
                u - 1.0
            } else {
                0.0
            };
            split_children(
                node,
                node.bound,
                j,
                split,
                split + 0.5,
                node.bound,
                Vec::new(),
                None,
                0,
            )
        }
        None => {
            if p.int_vars.len() == p.n {
                // The node is one integer point: decide it exactly with the checker.
                match ctx.accept(d.lb.clone()) {
                    Some(s) => {
                        let b = s.0;
                        solutions.push(s);
                        Outcome::Pruned(b)
                    }
                    None => Outcome::Infeasible,
                }
            } else if let Some(s) = ctx.complete(lp, d) {
                solutions.push(s);
                Outcome::Dropped(node.bound)
            } else {
                Outcome::Dropped(node.bound)
            }
        }
    }
}
