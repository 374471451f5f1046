//! `bnb`: the in-house MILP branch-and-bound, pure Rust, with LP relaxations solved by clarabel.
//!
//! One module per concern:
//!
//! | module         | concern |
//! |----------------|---------|
//! | `presolve`     | reductions of the model before the search, and the postsolve stack that maps solutions back |
//! | `problem`      | the model in internal form (minimisation, integral integer bounds, CSR + CSC) |
//! | `lp`           | each node's LP reduced to its box (fixed variables as constants, rows the box cannot violate left out); safe Lagrangian bounds and re-checked certificates over the full rows |
//! | `domain`       | per-node bounds, activity-based bound propagation, reduced-cost fixing |
//! | `probing`      | root probing on the binaries: fixings, tighter bounds, implied-bound cuts |
//! | `cuts`         | cuts without a simplex basis: c-MIR and lifted covers of rows and aggregations, clique cuts |
//! | `root`         | the root: probing and the cut loop, root LP and heuristics, restarts after reduced-cost fixing |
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
//!   `1e-9 · max(1, |objective|)` used for objectives near 0), or a restarted root box proven
//!   empty (it holds every point better than the restart's cutoff, which lies within the gap of
//!   the incumbent);
//! - `infeasible`: the tree is exhausted without incumbent and no node was dropped for numerical
//!   reasons (a dropped node keeps its inherited bound in the global bound, so it also keeps a
//!   solve from claiming optimality beyond that bound);
//! - `unbounded`: the root relaxation has a re-checked recession direction of negative cost (the
//!   MILP is then unbounded or infeasible: with rational data a feasible MILP whose relaxation is
//!   unbounded is unbounded; this is the "infeasible or unbounded" case of [`SolveStatus::Unbounded`]);
//! - `feasible` / `no_solution`: a limit (time, nodes, stop request, memory) or dropped nodes left
//!   the gap open. The node limit is the tighter of [`BnbSettings::node_limit`] and
//!   [`SolveOptions::node_limit`]; the memory limit ([`SolveOptions::memory_limit`]) bounds the
//!   open nodes' storage (each node and its bound changes): the search stops once they hold more
//!   (a warning in the log says so). The model, the LP workers and the incumbent are not counted.
//!
//! The reported bound is the minimum of the safe bounds of every open, pruned and dropped node
//! (capped by the incumbent and, after restarts, by their cutoffs: every point outside a
//! restarted root box costs at least its cutoff), mapped back to the model's sense.
//!
//! Before the tree: presolve ([`BnbSettings::presolve`]; the search runs on the presolved model and
//! every solution is mapped back and checked against the model as given), root probing, the cut
//! loop and restarts (module `root`, settings [`BnbSettings::probing`],
//! [`BnbSettings::cut_rounds`] and [`BnbSettings::separation`]). The cuts are rows of the internal
//! problem, valid for every integer-feasible point of the root box; plans are still checked
//! against the model itself.
//!
//! ```
//! use rccs_backends::bnb::{BnbBackend, BnbSettings, Branching};
//! use rccs_backends::{Backend, SolveOptions, SolveStatus};
//! use rccs_ir::{ModelBuilder, Sense, VarKind};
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
mod cuts;
mod domain;
mod heuristics;
mod lp;
mod node;
mod parallel;
mod presolve;
mod probing;
mod problem;
mod queue;
mod root;
mod submip;

pub use branching::Branching;

use crate::{
    Backend, BackendError, MipStart, ProgressRecorder, RawOutcome, SolveOptions, SolveStatus,
};
use branching::{Pseudocosts, SelectParams};
use heuristics::{propagated_root, Context, Original, Solution};
use lp::{LpStatus, LpWorker};
use node::{cutoff, EvalParams};
use parallel::{search, SearchConfig};
use presolve::Presolved;
use problem::Problem;
use queue::{Limits, Node};
use rccs_ir::{MilpModel, VarId};
use root::{
    prop_budget, restart_box, restart_fixings, root_phase, strengthen_root, take, Restart, RootEnd,
    RootMemory, MAX_RESTARTS, TREE_RESTART_SHARE,
};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use submip::{NeighbourhoodShares, SubMipLimits};

/// How much of the free integer variables a RENS/RINS neighbourhood fixes.
pub(crate) const SUB_MIP_SHARES: NeighbourhoodShares = NeighbourhoodShares {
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
    /// Probe the binaries at the root (fix each to 0 and to 1 and propagate): fixings, tighter
    /// root bounds and the implications behind the implied-bound cuts. Default `true`.
    pub probing: bool,
    /// Rounds of the root cut loop, at most (LP, then the cuts its point violates; the loop also
    /// ends after three rounds that add less than 0.1 % to the bound the cuts gained); 0 adds no
    /// cuts. Default 10.
    pub cut_rounds: u32,
    /// Presolve the model first (module `presolve`): the search runs on the smaller model and
    /// every solution is mapped back and checked against the original. Default `true`.
    pub presolve: bool,
    /// Separate c-MIR, lifted cover and clique cuts in the root cut loop (module `cuts`), besides
    /// probing's implied-bound cuts. Default `true`.
    pub separation: bool,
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
            probing: true,
            cut_rounds: 10,
            separation: true,
            presolve: true,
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

    fn supports_node_limit(&self) -> bool {
        true
    }

    fn supports_memory_limit(&self) -> bool {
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
        let settings = &self.settings;
        if !settings.presolve {
            return Ok(solve(model, None, options, settings, recorder));
        }
        let t0 = std::time::Instant::now();
        match presolve::presolve(model) {
            Presolved::Infeasible => {
                log::debug!("bnb presolve: infeasible");
                Ok(RawOutcome {
                    status: SolveStatus::Infeasible,
                    x: None,
                    objective: None,
                    bound: None,
                    nodes: Some(0),
                })
            }
            Presolved::Reduced {
                model: reduced,
                postsolve,
                stats,
            } => {
                log::debug!(
                    "bnb presolve: {} x {} -> {} x {} in {:.3} s ({stats:?})",
                    model.num_rows(),
                    model.num_vars(),
                    reduced.num_rows(),
                    reduced.num_vars(),
                    t0.elapsed().as_secs_f64()
                );
                let original = Original {
                    model,
                    postsolve: &postsolve,
                };
                let mut options = options.clone();
                options.mip_start = options.mip_start.take().map(|start| match start {
                    MipStart::Full(x) => MipStart::Full(postsolve.reduce(&x)),
                    MipStart::Partial(pairs) => MipStart::Partial(
                        pairs
                            .into_iter()
                            .filter_map(|(v, value)| {
                                postsolve.reduced_column(v.0).map(|k| (VarId(k), value))
                            })
                            .collect(),
                    ),
                });
                Ok(solve(
                    &reduced,
                    Some(original),
                    &options,
                    settings,
                    recorder,
                ))
            }
        }
    }
}

fn outcome(
    model: &MilpModel,
    original: Option<Original<'_>>,
    status: SolveStatus,
    sol: Option<Solution>,
    bound: Option<f64>,
    nodes: u64,
    sign: f64,
) -> RawOutcome {
    let (x, objective) = match (sol, original) {
        (Some((_, x)), None) => {
            let o = model.objective_value(&x);
            (Some(x), Some(o))
        }
        (Some((_, x)), Some(orig)) => {
            let x = orig.postsolve.solution(&x);
            let o = orig.model.objective_value(&x);
            (Some(x), Some(o))
        }
        (None, _) => (None, None),
    };
    let bound = bound.filter(|b| b.is_finite()).map(|b| sign * b);
    // Never report a bound beyond the incumbent (tolerance noise).
    let bound = match (bound, objective) {
        (Some(b), Some(o)) => Some(if sign > 0.0 { b.min(o) } else { b.max(o) }),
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
    original: Option<Original<'_>>,
    options: &SolveOptions,
    settings: &BnbSettings,
    recorder: &mut ProgressRecorder<'_>,
) -> RawOutcome {
    let t_start = std::time::Instant::now();
    let p = Problem::new(model);
    let sign = p.sign;
    let Some(root) = propagated_root(&p, prop_budget(&p)) else {
        return outcome(
            model,
            original,
            SolveStatus::Infeasible,
            None,
            None,
            0,
            sign,
        );
    };
    let stop = Arc::new(AtomicBool::new(false));
    let deadline = recorder.deadline();
    let Some((mut p, mut root)) =
        strengthen_root(p, root, f64::INFINITY, settings, &stop, recorder)
    else {
        return outcome(
            model,
            original,
            SolveStatus::Infeasible,
            None,
            None,
            0,
            sign,
        );
    };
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
        round_while_poor: true,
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
    // The tighter of the backend's own node limit and the solve's.
    let node_limit = match (settings.node_limit, options.node_limit) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    let limits = Limits {
        nodes: node_limit,
        gap,
        deadline,
        memory: options.memory_limit,
    };
    // Each pass: the root (LP and heuristics), then the tree. A pass ends early in a restart when
    // an incumbent lets reduced-cost fixing with the root's duals fix enough integers: the next
    // pass probes and cuts the smaller box, which finds much more (see the `root` module).
    let mut restarts = 0usize;
    // Pseudocosts carry over from one pass to the next (the variables are the same).
    let mut pseudocosts = Pseudocosts::new(p.n);
    // Every point outside the current root box costs at least this (the restarts' cutoffs).
    let mut outside = f64::INFINITY;
    let mut nodes = 0u64;
    let mut memory = RootMemory::default();
    loop {
        let ctx = Context {
            model,
            original,
            problem: &p,
            root: &root,
            prop_budget: prop_budget(&p),
        };
        let mut lp = LpWorker::new(&p, Arc::clone(&stop), deadline, settings.max_lp_iterations);
        if let Some(start) = options.mip_start.as_ref().filter(|_| restarts == 0) {
            let s = ctx.mip_start(&mut lp, start);
            take(&ctx, &mut incumbent, s, recorder);
        }
        let may_restart = restarts < MAX_RESTARTS && settings.probing;
        let end = root_phase(
            &ctx,
            &params,
            settings,
            &mut lp,
            &mut incumbent,
            outside,
            may_restart,
            &mut memory,
            recorder,
        );
        drop(lp);
        let capped = |b: f64| b.min(outside);
        let (root_lp, root_bound, duals, root_restart) = match end {
            // A restarted box holds every point better than the cutoff, so its infeasibility
            // proves the incumbent (which restarts need) optimal.
            RootEnd::Status(SolveStatus::Infeasible, n) if restarts > 0 && incumbent.is_some() => {
                let b = incumbent.as_ref().map(|s| capped(s.0));
                return outcome(
                    model,
                    original,
                    SolveStatus::Optimal,
                    incumbent,
                    b,
                    nodes + n,
                    sign,
                );
            }
            // A root "infeasible" beside a checked MIP start contradicts itself (a certificate
            // that re-checked only within its tolerances): keep the plan, claim nothing.
            RootEnd::Status(SolveStatus::Infeasible, n) if incumbent.is_some() => {
                return outcome(
                    model,
                    original,
                    SolveStatus::Feasible,
                    incumbent,
                    None,
                    nodes + n,
                    sign,
                );
            }
            RootEnd::Status(status, n) => {
                let bound = match status {
                    SolveStatus::Infeasible | SolveStatus::Unbounded => None,
                    _ => outside.is_finite().then_some(outside),
                };
                return outcome(model, original, status, incumbent, bound, nodes + n, sign);
            }
            RootEnd::Solved {
                lp_status,
                bound,
                duals,
                restart,
            } => (lp_status, bound, duals, restart),
        };
        let fixings_for = |inc: f64, share: f64, probe: bool| {
            let d = duals.as_ref().filter(|_| may_restart)?;
            restart_fixings(&p, &root, gap, d, inc, share, probe)
        };
        let (fixings, cut) = match root_restart {
            Some(restart) => restart,
            None => {
                if p.int_vars.is_empty() {
                    // An LP: optimal when clarabel solved it with a bound (a Lagrangian one, or
                    // its padded objective where the duals are feasible up to rounding; see
                    // `lp`) and the point was completed.
                    let proven = root_lp == LpStatus::Optimal && root_bound.is_finite();
                    let status = if incumbent.is_some() && proven {
                        SolveStatus::Optimal
                    } else if incumbent.is_some() {
                        SolveStatus::Feasible
                    } else {
                        SolveStatus::NoSolution
                    };
                    let bound = (root_lp == LpStatus::Optimal).then_some(root_bound);
                    return outcome(model, original, status, incumbent, bound, 1, sign);
                }
                let inc_value = incumbent.as_ref().map(|s| s.0);
                if capped(root_bound) >= cutoff(&p, gap, inc_value) {
                    let b = inc_value.map(|v| capped(root_bound).min(v));
                    return outcome(
                        model,
                        original,
                        SolveStatus::Optimal,
                        incumbent,
                        b,
                        nodes + 1,
                        sign,
                    );
                }
                let root_node = Node {
                    id: 0,
                    depth: 0,
                    bound: root_bound,
                    changes: Vec::new(),
                    branch: None,
                };
                // Probing against the cutoff at a tree incumbent only once the gap to the root
                // bound has halved since the last probe (a probe is a pass over the binaries).
                let probed_gap = std::sync::Mutex::new(f64::INFINITY);
                // The restart the trigger found, with the incumbent value it is for.
                let triggered: std::sync::Mutex<Option<(f64, Restart)>> =
                    std::sync::Mutex::new(None);
                let trigger = |inc: f64| {
                    let g = inc - root_bound;
                    let probe = probed_gap
                        .lock()
                        .map(|mut last| {
                            let due = g <= 0.5 * *last;
                            if due {
                                *last = g;
                            }
                            due
                        })
                        .unwrap_or(false);
                    let restart = fixings_for(inc, TREE_RESTART_SHARE, probe);
                    let fired = restart.is_some();
                    if let (Some(r), Ok(mut slot)) = (restart, triggered.lock()) {
                        *slot = Some((inc, r));
                    }
                    fired
                };
                let cfg = SearchConfig {
                    ctx,
                    params,
                    max_iter: settings.max_lp_iterations,
                    workers: settings.threads.unwrap_or(options.threads).max(1),
                    deterministic: settings.deterministic,
                    batch: settings.batch,
                    // The node limit counts the nodes of every pass.
                    limits: Limits {
                        nodes: limits.nodes.map(|n| n.saturating_sub(nodes)),
                        ..limits
                    },
                    bound_cap: outside,
                    rins_done_for: memory.rins_for,
                    restart_when: Some(&trigger),
                };
                let res = search(
                    &cfg,
                    recorder,
                    root_node,
                    incumbent.take(),
                    std::mem::replace(&mut pseudocosts, Pseudocosts::new(0)),
                    &stop,
                );
                nodes += res.nodes;
                incumbent = res.incumbent;
                pseudocosts = res.pseudocosts;
                // No restart once the tree is exhausted or a stop request came. The trigger's
                // restart serves when the incumbent is still the one it fired for (a check with
                // probing gives the same answer then: reduced costs alone sufficed, or it probed).
                let restart = if res.restart && !res.exhausted && !recorder.should_stop() {
                    let fired = triggered.into_inner().ok().flatten();
                    incumbent.as_ref().and_then(|s| match fired {
                        Some((value, r)) if value == s.0 => Some(r),
                        _ => fixings_for(s.0, TREE_RESTART_SHARE, true),
                    })
                } else {
                    None
                };
                if let Some(restart) = restart {
                    // The search stopped itself for the restart; later LPs must run again.
                    stop.store(false, std::sync::atomic::Ordering::Relaxed);
                    restart
                } else {
                    let bound = capped(res.bound);
                    let inc_value = incumbent.as_ref().map(|s| s.0);
                    let closed = limits.gap_closed(inc_value, bound);
                    let status = match (&incumbent, res.exhausted, res.dropped) {
                        _ if res.unbounded && incumbent.is_none() => SolveStatus::Unbounded,
                        (Some(_), true, 0) => SolveStatus::Optimal,
                        (Some(_), _, _) if closed => SolveStatus::Optimal,
                        (Some(_), _, _) => SolveStatus::Feasible,
                        (None, true, 0) => SolveStatus::Infeasible,
                        (None, _, _) => SolveStatus::NoSolution,
                    };
                    let bound = match status {
                        SolveStatus::Infeasible | SolveStatus::Unbounded => None,
                        _ => Some(bound),
                    };
                    return outcome(model, original, status, incumbent, bound, nodes, sign);
                }
            }
        };
        restarts += 1;
        outside = outside.min(cut);
        if log::log_enabled!(log::Level::Debug) {
            log::debug!(
                "bnb restart {restarts} after {nodes} nodes, {:.2} s: {} bounds fixed, cutoff {cut:.9}",
                t_start.elapsed().as_secs_f64(),
                fixings.len()
            );
        }
        let proven = |incumbent: Option<Solution>| {
            let b = incumbent.as_ref().map(|s| s.0.min(outside));
            outcome(
                model,
                original,
                SolveStatus::Optimal,
                incumbent,
                b,
                nodes.max(1),
                sign,
            )
        };
        let Some(reduced) = restart_box(&p, &root, &fixings) else {
            return proven(incumbent);
        };
        match strengthen_root(p, reduced, outside, settings, &stop, recorder) {
            Some((p2, r2)) => {
                p = p2;
                root = r2;
            }
            // No point of the reduced box is feasible: nothing beats the cutoff.
            None => return proven(incumbent),
        }
    }
}
