//! `bnb`: the in-house MILP branch-and-bound, pure Rust, with LP relaxations solved by clarabel.
//!
//! One module per concern:
//!
//! | module         | concern |
//! |----------------|---------|
//! | `problem`      | the model in internal form (minimisation, integral integer bounds, CSR + CSC) |
//! | `lp`           | each node's LP reduced to its box (fixed variables as constants, rows the box cannot violate left out); safe Lagrangian bounds and re-checked certificates over the full rows |
//! | `domain`       | per-node bounds, activity-based bound propagation, reduced-cost fixing |
//! | `queue`        | best-bound queue with depth-first plunging; node, gap and time limits |
//! | `branching`    | most-fractional or reliability pseudocost branching ([`Branching`]) |
//! | `heuristics`   | rounding with propagation, fractional diving, feasibility pump, the MIP start |
//! | `submip`       | RENS and RINS: small searches of a neighbourhood of the LP point / incumbent |
//! | `node`         | evaluation of one node |
//! | `parallel`     | worker threads, deterministic batches or asynchronous |
//!
//! # Status rules
//!
//! - `optimal`: an incumbent and a safe global bound within `SolveOptions::relative_gap`, or the
//!   tree exhausted without dropped nodes (every pruned node was then pruned against the incumbent
//!   within the gap tolerance, so the final bound is within it up to the absolute floor
//!   `1e-9 · max(1, |objective|)` used for objectives near 0);
//! - `infeasible`: the tree is exhausted without incumbent and no node was dropped for numerical
//!   reasons (a dropped node keeps its inherited bound in the global bound, so it also keeps a
//!   solve from claiming optimality beyond that bound);
//! - `unbounded`: the root relaxation has a re-checked recession direction of negative cost (the
//!   MILP is then unbounded or infeasible: with rational data a feasible MILP whose relaxation is
//!   unbounded is unbounded; this is the "infeasible or unbounded" case of [`SolveStatus::Unbounded`]);
//! - `feasible` / `no_solution`: a limit (time, nodes, stop request) or dropped nodes left the gap
//!   open.
//!
//! The reported bound is the minimum of the safe bounds of every open, pruned and dropped node
//! (capped by the incumbent), mapped back to the model's sense.
//!
//! ```
//! use rccs_backends::bnb::{BnbBackend, BnbSettings, Branching};
//! use rccs_backends::{Backend, SolveOptions, SolveStatus};
//! use rccs_model::ir::{ModelBuilder, Sense, VarKind};
//! let mut b = ModelBuilder::new("knap");
//! let f = b.family("example");
//! let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
//! let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
//! b.add_row("cap", f, &[(x, 2.0), (y, 3.0)], f64::NEG_INFINITY, 7.0);
//! b.set_objective(Sense::Maximize, &[(x, 3.0), (y, 4.0)], 0.0);
//! let model = b.build().unwrap();
//! let backend = BnbBackend::new(BnbSettings { branching: Branching::MostFractional, ..BnbSettings::default() });
//! let report = backend.solve(&model, &SolveOptions::default(), &mut ()).unwrap();
//! assert_eq!(report.status, SolveStatus::Optimal);
//! assert!((report.objective.unwrap() - 10.0).abs() < 1e-6);
//! ```

mod branching;
mod domain;
mod heuristics;
mod lp;
mod node;
mod parallel;
mod problem;
mod queue;
mod submip;

pub use branching::Branching;

use crate::{Backend, BackendError, ProgressRecorder, RawOutcome, SolveOptions, SolveStatus};
use branching::{Pseudocosts, SelectParams};
use heuristics::{propagated_root, Context, Solution};
use lp::{LpStatus, LpWorker};
use node::{cutoff, EvalParams};
use parallel::{search, SearchConfig};
use problem::Problem;
use queue::{Limits, Node};
use rccs_model::ir::MilpModel;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use submip::{neighbourhood, search_neighbourhood, NeighbourhoodShares, SubMipLimits};

/// Rounds of the root feasibility pump (each at most two LPs).
const PUMP_ROUNDS: usize = 20;

/// How much of the free integer variables a RENS/RINS neighbourhood fixes.
const SUB_MIP_SHARES: NeighbourhoodShares = NeighbourhoodShares {
    fix: 0.5,
    min_fixed: 0.3,
};

/// Settings of the branch-and-bound (the shared [`SolveOptions`] give time limit, gap, threads,
/// MIP start).
#[derive(Debug, Clone, PartialEq)]
pub struct BnbSettings {
    /// Branching rule. Default [`Branching::Pseudocost`].
    pub branching: Branching,
    /// Observations per direction before a pseudocost counts as reliable (strong branching is used
    /// below). Default 1.
    pub reliability: u32,
    /// Strong-branching candidates per node. Default 8.
    pub strong_candidates: usize,
    /// Deepest node that still strong-branches. Default 10.
    pub strong_max_depth: u32,
    /// Same tree, node count and result on every run and for every thread count (nodes are
    /// evaluated in fixed batches and merged in order). Default `true`.
    pub deterministic: bool,
    /// Nodes per batch in deterministic mode. Default 4.
    pub batch: usize,
    /// Worker threads; `None` takes [`SolveOptions::threads`]. Default `None`.
    pub threads: Option<usize>,
    /// Node limit. Default none.
    pub node_limit: Option<u64>,
    /// Run fractional diving at every this many nodes (0: only at the root). Default 50.
    pub dive_every: u64,
    /// Interior-point iterations per LP. Default 100.
    pub max_lp_iterations: u32,
    /// Run RINS around the incumbent at most every this many nodes of the tree (0: never; see
    /// [`BnbSettings::sub_mip_nodes`]), so that the sub-MIPs take a bounded share of the search.
    /// RENS (no incumbent yet) or RINS also runs once at the root unless
    /// [`BnbSettings::sub_mip_nodes`] is 0. Default 1000.
    pub sub_mip_every: u64,
    /// Nodes of each RENS/RINS search (0 switches them off). Default 200.
    pub sub_mip_nodes: u64,
}

impl Default for BnbSettings {
    fn default() -> Self {
        BnbSettings {
            branching: Branching::Pseudocost,
            reliability: 1,
            strong_candidates: 8,
            strong_max_depth: 10,
            deterministic: true,
            batch: 4,
            threads: None,
            node_limit: None,
            dive_every: 50,
            max_lp_iterations: 100,
            sub_mip_every: 1000,
            sub_mip_nodes: 200,
        }
    }
}

/// The in-house branch-and-bound backend (feature `bnb`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BnbBackend {
    /// Its settings.
    pub settings: BnbSettings,
}

impl BnbBackend {
    /// A backend with these settings.
    pub fn new(settings: BnbSettings) -> Self {
        BnbBackend { settings }
    }
}

impl Backend for BnbBackend {
    fn name(&self) -> &'static str {
        "bnb"
    }

    fn honours_stop_requests(&self) -> bool {
        true
    }

    fn solver_version(&self) -> Option<String> {
        Some(format!(
            "rccs bnb {} (clarabel 0.11)",
            env!("CARGO_PKG_VERSION")
        ))
    }

    fn run(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        recorder: &mut ProgressRecorder<'_>,
    ) -> Result<RawOutcome, BackendError> {
        Ok(solve(model, options, &self.settings, recorder))
    }
}

fn outcome(
    model: &MilpModel,
    status: SolveStatus,
    sol: Option<Solution>,
    bound: Option<f64>,
    nodes: u64,
    p: &Problem,
) -> RawOutcome {
    let (x, objective) = match sol {
        Some((_, x)) => {
            let o = model.objective_value(&x);
            (Some(x), Some(o))
        }
        None => (None, None),
    };
    let bound = bound.filter(|b| b.is_finite()).map(|b| p.to_model(b));
    // Never report a bound beyond the incumbent (tolerance noise).
    let bound = match (bound, objective) {
        (Some(b), Some(o)) => Some(if p.sign > 0.0 { b.min(o) } else { b.max(o) }),
        (b, _) => b,
    };
    RawOutcome {
        status,
        x,
        objective,
        bound,
        nodes: Some(nodes),
    }
}

fn solve(
    model: &MilpModel,
    options: &SolveOptions,
    settings: &BnbSettings,
    recorder: &mut ProgressRecorder<'_>,
) -> RawOutcome {
    let p = Problem::new(model);
    let budget = 20 * p.m.max(1) + 1000;
    let Some(root) = propagated_root(&p, budget) else {
        return outcome(model, SolveStatus::Infeasible, None, None, 0, &p);
    };
    let stop = Arc::new(AtomicBool::new(false));
    let deadline = recorder.deadline();
    let ctx = Context {
        model,
        problem: &p,
        root: &root,
        prop_budget: budget,
    };
    let mut lp = LpWorker::new(&p, Arc::clone(&stop), deadline, settings.max_lp_iterations);
    let gap = options.relative_gap;
    let params = EvalParams {
        select: SelectParams {
            rule: settings.branching,
            reliability: settings.reliability,
            strong_candidates: settings.strong_candidates,
            strong_max_depth: settings.strong_max_depth,
        },
        gap,
        dive_every: settings.dive_every,
        dive_lps: (p.int_vars.len() / 2).clamp(5, 50),
        round_every: 10,
        sub_mip_every: if settings.sub_mip_nodes == 0 {
            0
        } else {
            settings.sub_mip_every
        },
        sub_mip: SubMipLimits {
            nodes: settings.sub_mip_nodes,
            shares: SUB_MIP_SHARES,
        },
    };
    let mut incumbent: Option<Solution> = None;
    let take = |inc: &mut Option<Solution>, s: Option<Solution>, rec: &mut ProgressRecorder<'_>| {
        if let Some(s) = s {
            if inc.as_ref().is_none_or(|i| s.0 < i.0) {
                rec.incumbent_solution(p.to_model(s.0), &s.1);
                *inc = Some(s);
            }
        }
    };
    if let Some(start) = &options.mip_start {
        let s = ctx.mip_start(&mut lp, start);
        take(&mut incumbent, s, recorder);
    }
    // Root LP.
    let r = lp.solve(&root);
    let mut root_bound = f64::NEG_INFINITY;
    match r.status {
        LpStatus::Infeasible => {
            return outcome(model, SolveStatus::Infeasible, None, None, 1, &p);
        }
        LpStatus::Unbounded => {
            return outcome(model, SolveStatus::Unbounded, None, None, 1, &p);
        }
        LpStatus::Aborted => {
            let status = if incumbent.is_some() {
                SolveStatus::Feasible
            } else {
                SolveStatus::NoSolution
            };
            return outcome(model, status, incumbent, None, 0, &p);
        }
        LpStatus::Failed => {}
        LpStatus::Optimal => {
            root_bound = p.round_bound(r.bound);
            recorder.bound(p.to_model(root_bound));
            if let Some(x) = r.x.as_deref() {
                if p.int_vars.is_empty() {
                    let s = ctx.complete(&mut lp, &root);
                    let s = s.or_else(|| {
                        let y: Vec<f64> = x
                            .iter()
                            .enumerate()
                            .map(|(j, v)| v.clamp(p.lb[j], p.ub[j]))
                            .collect();
                        ctx.accept(y)
                    });
                    take(&mut incumbent, s, recorder);
                } else {
                    let s = ctx.round(&mut lp, &root, x);
                    take(&mut incumbent, s, recorder);
                    let dive_lps = (2 * p.int_vars.len()).clamp(10, 300);
                    // The root dive runs before the search polls the recorder: it polls itself,
                    // so that a stop request (a pipeline's probe giving up) ends it.
                    let s = ctx.dive(&mut lp, &root, x, dive_lps, &mut || !recorder.should_stop());
                    take(&mut incumbent, s, recorder);
                    // The feasibility pump, also with an incumbent (a MIP start or the dive's):
                    // its first completion alone often beats a start from a restricted model
                    // (one_relay_wall: 2.115453 against the fixed-chain plan 4.111408). Its
                    // length is a round count, not a time, so that deterministic mode stays
                    // deterministic.
                    let s = ctx.feasibility_pump(&mut lp, &root, x, PUMP_ROUNDS, &mut || {
                        !recorder.should_stop()
                    });
                    take(&mut incumbent, s, recorder);
                    // RENS without an incumbent, RINS with one.
                    if settings.sub_mip_nodes > 0 {
                        let centre = incumbent.as_ref().map(|s| s.1.as_slice());
                        let sub = neighbourhood(&ctx, &root, x, centre, SUB_MIP_SHARES);
                        if let Some(sub) = sub {
                            let s = search_neighbourhood(
                                &ctx,
                                &params,
                                &mut lp,
                                &sub,
                                incumbent.as_ref().map(|s| s.0),
                                &Pseudocosts::new(p.n),
                                &mut || !recorder.should_stop(),
                            );
                            take(&mut incumbent, s, recorder);
                        }
                    }
                }
            }
        }
    }
    let limits = Limits {
        nodes: settings.node_limit,
        gap,
        deadline,
    };
    if p.int_vars.is_empty() {
        let status = if incumbent.is_some() && r.status == LpStatus::Optimal {
            SolveStatus::Optimal
        } else if incumbent.is_some() {
            SolveStatus::Feasible
        } else {
            SolveStatus::NoSolution
        };
        let bound = (r.status == LpStatus::Optimal).then_some(root_bound);
        return outcome(model, status, incumbent, bound, 1, &p);
    }
    let root_node = Node {
        id: 0,
        depth: 0,
        bound: root_bound,
        changes: Vec::new(),
        branch: None,
    };
    if root_bound >= cutoff(&p, gap, incumbent.as_ref().map(|s| s.0)) {
        let b = incumbent.as_ref().map(|s| root_bound.min(s.0));
        return outcome(model, SolveStatus::Optimal, incumbent, b, 1, &p);
    }
    let workers = settings.threads.unwrap_or(options.threads).max(1);
    let cfg = SearchConfig {
        ctx,
        params,
        max_iter: settings.max_lp_iterations,
        workers,
        deterministic: settings.deterministic,
        batch: settings.batch,
        limits,
    };
    drop(lp);
    let res = search(&cfg, recorder, root_node, incumbent, &stop);
    let inc_value = res.incumbent.as_ref().map(|s| s.0);
    let closed = limits.gap_closed(inc_value, res.bound);
    let status = match (&res.incumbent, res.exhausted, res.dropped) {
        _ if res.unbounded && res.incumbent.is_none() => SolveStatus::Unbounded,
        (Some(_), true, 0) => SolveStatus::Optimal,
        (Some(_), _, _) if closed => SolveStatus::Optimal,
        (Some(_), _, _) => SolveStatus::Feasible,
        (None, true, 0) => SolveStatus::Infeasible,
        (None, _, _) => SolveStatus::NoSolution,
    };
    let bound = match status {
        SolveStatus::Infeasible | SolveStatus::Unbounded => None,
        _ => Some(res.bound),
    };
    outcome(model, status, res.incumbent, bound, res.nodes, &p)
}
