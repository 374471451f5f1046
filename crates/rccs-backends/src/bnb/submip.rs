//! Large-neighbourhood search: RENS and RINS, small branch-and-bound runs on a restricted box.
//!
//! Both fix part of the integer variables and search the rest with the node evaluation of the main
//! tree ([`super::node::evaluate`]), sequentially, with a node limit and no further sub-searches:
//!
//! - **RINS** (relaxation-induced neighbourhood search, Danna, Rothberg and Le Pape): with an
//!   incumbent, every integer variable on which the LP point and the incumbent agree is fixed to
//!   that value.
//! - **RENS** (relaxation enforced neighbourhood search, Berthold): without one, every integer
//!   variable the LP point sets integrally is fixed, and the others are bounded by the floor and
//!   the ceiling of their LP value.
//!
//! The restricted LPs are small (fixed variables are constants in [`super::lp`]). The sub-search's
//! nodes are not counted in the report's node count. The default spaces the tree's RINS runs out
//! (every 1000 nodes): run more often they cost more than they found on the MIPLIB fixtures
//! (measurements in `docs/bnb.md`). Deterministic: the result is a function of the box, the LP
//! point, the incumbent and the limits only.

use super::branching::{Pseudocosts, SelectParams};
use super::domain::{propagate_from, Domain};
use super::heuristics::{Context, Solution};
use super::lp::LpWorker;
use super::node::{cutoff, evaluate, EvalParams, Outcome, Snapshot};
use super::problem::Problem;
use super::queue::{Node, NodeQueue};

/// A sub-search rounds at the nodes whose id is a multiple of this (the first one included), and
/// at every node while it has no incumbent.
const SUB_MIP_ROUND_EVERY: u64 = 5;

/// Limits of one sub-search.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SubMipLimits {
    /// Nodes the sub-search may evaluate.
    pub nodes: u64,
    /// The neighbourhood's size.
    pub shares: NeighbourhoodShares,
}

/// The neighbourhood of the LP point `x` in the box `d`: RINS around `incumbent` if there is one,
/// else RENS. The variables fixed are the `fix_share` of the box's free integer variables whose LP
/// values lie closest to the incumbent (RINS) or to an integer (RENS), among those closer than ½;
/// under RENS the others are bounded by the floor and the ceiling of their LP value. Returns the
/// restricted, propagated box, or `None` when fewer than `min_fixed_share` could be fixed or the
/// box is empty.
///
/// An interior-point LP point is the centre of its optimal face, so it is hardly ever exactly
/// integral and rarely agrees exactly with an incumbent (one_relay_wall's root: 6 of 270 free
/// binaries within 1e-6 of an integer, 263 farther than 1e-3). The classic rules, which fix only
/// exact agreement, would fix nearly nothing; ranking by distance keeps their idea.
pub(crate) fn neighbourhood(
    ctx: &Context<'_>,
    d: &Domain,
    x: &[f64],
    incumbent: Option<&[f64]>,
    shares: NeighbourhoodShares,
) -> Option<Domain> {
    let p: &Problem = ctx.problem;
    let mut sub = d.clone();
    // (distance, variable, value to fix) for the free integer variables.
    let mut ranked: Vec<(f64, usize, f64)> = Vec::new();
    let mut free = 0usize;
    for &j in &p.int_vars {
        if d.lb[j] >= d.ub[j] {
            continue;
        }
        free += 1;
        let v = x[j].clamp(d.lb[j], d.ub[j]);
        let centre = match incumbent {
            Some(inc) => inc[j].round().clamp(d.lb[j], d.ub[j]),
            None => v.round(),
        };
        let dist = (v - centre).abs();
        if dist < 0.5 {
            ranked.push((dist, j, centre));
        }
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let want = (shares.fix * free as f64).ceil() as usize;
    if free == 0 || (ranked.len() as f64) < shares.min_fixed * free as f64 {
        return None;
    }
    // Fix one variable at a time, closest first, propagating each fixing; a fixing that
    // propagation refutes is skipped (the variable stays free), so the box is never empty
    // by propagation.
    let count_fixed = |b: &Domain| {
        p.int_vars
            .iter()
            .filter(|&&j| d.lb[j] < d.ub[j] && b.lb[j] == b.ub[j])
            .count()
    };
    let mut fixed = 0usize;
    for &(_, j, t) in &ranked {
        if fixed >= want {
            break;
        }
        if sub.lb[j] == sub.ub[j] {
            continue;
        }
        if let Some(trial) = sub.fixed(p, j, t, ctx.prop_budget) {
            sub = trial;
            // Propagation fixes others too: they count.
            fixed = count_fixed(&sub);
        }
    }
    if log::log_enabled!(log::Level::Debug) {
        log::debug!(
            "bnb neighbourhood ({}): {free} free integers, {fixed} fixed",
            if incumbent.is_some() { "RINS" } else { "RENS" },
        );
    }
    if (fixed as f64) < shares.min_fixed * free as f64 {
        return None;
    }
    if incumbent.is_none() {
        let mut touched = Vec::new();
        for &j in &p.int_vars {
            if sub.lb[j] < sub.ub[j] {
                let v = x[j].clamp(d.lb[j], d.ub[j]);
                let (lo, hi) = (v.floor().max(sub.lb[j]), v.ceil().min(sub.ub[j]));
                if lo > sub.lb[j] || hi < sub.ub[j] {
                    sub.lb[j] = lo;
                    sub.ub[j] = hi;
                    touched.push(j);
                }
            }
        }
        if !propagate_from(p, &mut sub, &touched, ctx.prop_budget) {
            return None;
        }
    }
    Some(sub)
}

/// How much of the free integer variables a neighbourhood fixes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NeighbourhoodShares {
    /// The share to fix (the closest ones).
    pub fix: f64,
    /// The least share that must be fixable (closer than ½), else there is no neighbourhood.
    pub min_fixed: f64,
}

/// Searches the box `sub` (from [`neighbourhood`]) for a solution better than `incumbent` (internal
/// objective) with at most `params.sub_mip.nodes` nodes, evaluated as in the main tree with `params`
/// (diving and sub-searches switched off) and the main tree's pseudocosts `pc` as a start. Returns
/// the best solution found, if any; `keep_going` is asked before every node (a stop request or the
/// deadline ends the search with what it has).
pub(crate) fn search_neighbourhood(
    ctx: &Context<'_>,
    params: &EvalParams,
    lp: &mut LpWorker<'_>,
    sub: &Domain,
    incumbent: Option<f64>,
    pc: &Pseudocosts,
    keep_going: &mut dyn FnMut() -> bool,
) -> Option<Solution> {
    let p = ctx.problem;
    let limits = params.sub_mip;
    let sub_ctx = Context {
        model: ctx.model,
        original: ctx.original,
        problem: p,
        root: sub,
        prop_budget: ctx.prop_budget,
    };
    // No strong branching either: the main tree's pseudocosts guide the sub-search, whose nodes
    // then cost one LP each, plus rounding at every fifth node. The incumbent handed in is the
    // main search's, usually poor against the neighbourhood's bounds, so rounding at every node
    // while it is poor (as the main tree does) would round at all of them (one_relay_wall's
    // first RINS found its 2.113726 at an integral LP point all the same; measured in
    // `docs/bnb.md`).
    let params = EvalParams {
        dive_every: 0,
        sub_mip_every: 0,
        round_every: SUB_MIP_ROUND_EVERY,
        round_while_poor: false,
        select: SelectParams {
            strong_candidates: 0,
            ..params.select
        },
        ..*params
    };
    let mut snap = Snapshot {
        incumbent,
        incumbent_x: None,
        sub_mip_node: None,
        pseudocosts: pc.clone(),
        defer_heuristics: false,
    };
    let mut queue = NodeQueue::new();
    queue.push(Node {
        id: 0,
        depth: 0,
        bound: f64::NEG_INFINITY,
        changes: Vec::new(),
        branch: None,
    });
    let mut next_id = 1u64;
    let mut best: Option<Solution> = None;
    let mut nodes = 0u64;
    while nodes < limits.nodes && keep_going() {
        let Some(node) = queue.take(1).pop() else {
            break;
        };
        nodes += 1;
        let r = evaluate(&sub_ctx, &params, &snap, lp, &node);
        for s in r.solutions {
            if snap.incumbent.is_none_or(|i| s.0 < i) {
                snap.incumbent = Some(s.0);
                best = Some(s);
                queue.prune(cutoff(p, params.gap, snap.incumbent));
            }
        }
        for o in &r.observations {
            snap.pseudocosts.record(o);
        }
        match r.outcome {
            Outcome::Aborted => break,
            Outcome::Branched {
                children,
                preferred,
            } => {
                let cut = cutoff(p, params.gap, snap.incumbent);
                for (k, c) in children.into_iter().enumerate() {
                    if c.bound >= cut {
                        continue;
                    }
                    let child = Node {
                        id: next_id,
                        depth: node.depth + 1,
                        bound: c.bound,
                        changes: c.changes,
                        branch: Some(c.branch),
                    };
                    next_id += 1;
                    if k == preferred {
                        queue.push_plunge(child);
                    } else {
                        queue.push(child);
                    }
                }
            }
            _ => {}
        }
    }
    if log::log_enabled!(log::Level::Debug) {
        log::debug!(
            "bnb sub-MIP: {nodes} nodes, {} open, found {:?}",
            queue.len(),
            best.as_ref().map(|s| s.0)
        );
    }
    best
}
