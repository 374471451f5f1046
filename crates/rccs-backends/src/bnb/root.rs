//! The root node: probing and the cut loop, the root LP and its heuristics, and the restarts.
//!
//! # Strengthening
//!
//! [`strengthen_root`] probes the binaries of the root box ([`Probing`]) and then runs the cut
//! loop: solve the root LP, append the implied-bound cuts its point violates as rows of the
//! [`Problem`], until none is violated or [`BnbSettings::cut_rounds`] rounds are done. The cuts
//! are valid for every integer-feasible point of the root box, so the tree, the heuristics and the
//! certificates all work on the strengthened problem; solutions are still checked against the
//! model.
//!
//! # Restarts
//!
//! Once an incumbent exists, reduced-cost fixing with the root LP's duals removes every point of
//! the root box that cannot beat it ([`restart_fixings`]). When that fixes at least
//! [`RESTART_SHARE`] of the root's free integers — checked after the root heuristics, and at every
//! new incumbent of the tree against the stricter [`TREE_RESTART_SHARE`], since the tree is then
//! thrown away; where reduced costs alone fix too few, the binaries that probing against the
//! objective cutoff then fixes count too (in the tree only once the gap to the root bound has
//! halved since the last such probe) — the solve starts again from the reduced
//! box (at most [`MAX_RESTARTS`] times): probing and cuts on the smaller box find far more, and
//! each restart's root LP gives new duals for the next; probing on a restarted root also sees the
//! objective cutoff row (`Problem::with_objective_cutoff`, never an LP row), which refutes values
//! that would cost too much. HiGHS restarts the same way. On one_relay_wall the first restart,
//! with the root RINS's 2.113726, lifts the root bound from 2.0316 to 2.0590 (HiGHS's root bound
//! after its cuts is 2.0599); the dive on that relaxation finds 2.062468, a second restart lifts
//! the bound to 2.06118, and the optimum is proven after 20 nodes, where the tree alone stalled
//! for thousands of nodes on an LP plateau 2.7e-6 below the optimum.
//! Every point outside the reduced box costs at least the cutoff used, so the bounds reported
//! afterwards are capped by it.

use super::branching::Pseudocosts;
use super::cuts::base::row_efficacy;
use super::cuts::{Cut, CutKind, Separator};
use super::domain::{propagate_from, reduced_cost_fixing, BoundChange, Domain};
use super::heuristics::{Context, Solution};
use super::lp::{LpStatus, LpWorker};
use super::node::{cutoff, EvalParams};
use super::probing::Probing;
use super::problem::{CutRow, Problem, INT_TOL};
use super::submip::{neighbourhood, search_neighbourhood};
use super::{BnbSettings, SUB_MIP_SHARES};
use crate::{ProgressRecorder, SolveStatus};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Rounds of the root feasibility pump (each at most two LPs).
const PUMP_ROUNDS: usize = 20;

/// Restarts of the root after reduced-cost fixing, at most (each costs a root: probing, cut
/// loop, LP, rounding and a dive, but no pump or RINS).
pub(crate) const MAX_RESTARTS: usize = 4;

/// Share of the root's free integer variables reduced-cost fixing must fix for a restart: HiGHS's
/// threshold after its root cut loop (`HighsMipSolverData::evaluateRootNode`: 2.5 %; 10 % right
/// after the first root LP). Our check also comes after the cut loop.
pub(crate) const RESTART_SHARE: f64 = 0.025;

/// The share for a restart from inside the tree, which throws the tree away: HiGHS's stricter
/// root threshold. With 2.5 % here, issue-3451 (HiGHS's test instance, 29 integers) restarted
/// after 1, 956 and 10723 nodes on single fixings and took longer (measured in `docs/bnb.md`).
pub(crate) const TREE_RESTART_SHARE: f64 = 0.1;

/// Row visits allowed per propagation call.
pub(crate) fn prop_budget(p: &Problem) -> usize {
    20 * p.m.max(1) + 1000
}

/// Records a solution if it beats the incumbent (and hands it to the recorder in the original
/// model's columns).
pub(crate) fn take(
    ctx: &Context<'_>,
    inc: &mut Option<Solution>,
    s: Option<Solution>,
    rec: &mut ProgressRecorder<'_>,
) {
    if let Some(s) = s {
        if inc.as_ref().is_none_or(|i| s.0 < i.0) {
            let (objective, x) = ctx.original_solution(&s);
            rec.incumbent_solution(objective, &x);
            *inc = Some(s);
        }
    }
}

/// A restart: the root box's bound changes and the cutoff they rest on ([`restart_fixings`]).
pub(crate) type Restart = (Vec<BoundChange>, f64);

/// What the roots of one solve remember across its restarts, so that a restarted root does not
/// repeat a heuristic that already ran on the same incumbent.
#[derive(Debug, Default, Clone)]
pub(crate) struct RootMemory {
    /// The incumbent value a restarted root's dive found nothing better than: the next restarted
    /// root dives only for another incumbent (gesa2: the second restart's dive found nothing
    /// either; one_relay_wall's restarts each dive from a new incumbent).
    pub dive_failed_for: Option<f64>,
    /// The incumbent value after the root's RINS (found by it, or its centre): a restarted root
    /// dives, and the tree of a later pass runs its first RINS, only for another incumbent
    /// (p0548: the restarted root's dive and the restarted tree's RINS, both around the root
    /// RINS's optimum, found nothing).
    pub rins_for: Option<f64>,
}

/// How the root phase ended.
pub(crate) enum RootEnd {
    /// The solve ends here with this status (and node count).
    Status(SolveStatus, u64),
    /// The root LP's status and bound, its duals when it was solved, and the restart the final
    /// incumbent calls for at [`RESTART_SHARE`], if any.
    Solved {
        lp_status: LpStatus,
        bound: f64,
        duals: Option<RootDuals>,
        restart: Option<Restart>,
    },
}

/// The root LP and the root heuristics (rounding, diving, the feasibility pump, RENS/RINS), then
/// reduced-cost fixing of the root box against the incumbent.
///
/// `outside` bounds the objective of every point outside the root box (a restart's cutoff, `+inf`
/// before any): the bound recorded is never above it, and a finite one marks a restarted root,
/// which skips the feasibility pump and RINS (and dives although rounding found a plan).
/// `may_restart` says whether the solve may restart from here; the restart check runs only then,
/// and once per incumbent.
#[allow(clippy::too_many_arguments)]
pub(crate) fn root_phase(
    ctx: &Context<'_>,
    params: &EvalParams,
    settings: &BnbSettings,
    lp: &mut LpWorker<'_>,
    incumbent: &mut Option<Solution>,
    outside: f64,
    may_restart: bool,
    memory: &mut RootMemory,
    recorder: &mut ProgressRecorder<'_>,
) -> RootEnd {
    let p = ctx.problem;
    let root = ctx.root;
    let restarted = outside.is_finite();
    let mut r = lp.solve(root);
    let duals = match (r.status, r.reduced.take()) {
        (LpStatus::Optimal, Some(reduced)) if r.lagrangian.is_finite() => Some(RootDuals {
            reduced,
            lagrangian: r.lagrangian,
        }),
        _ => None,
    };
    let check = |inc: &Option<Solution>| match (&duals, inc) {
        (Some(d), Some(s)) if may_restart => {
            restart_fixings(p, root, params.gap, d, s.0, RESTART_SHARE, true)
        }
        _ => None,
    };
    // The incumbent value last checked, and the check's result.
    let mut checked: Option<(f64, Option<Restart>)> = None;
    let mut root_bound = f64::NEG_INFINITY;
    match r.status {
        LpStatus::Infeasible => return RootEnd::Status(SolveStatus::Infeasible, 1),
        LpStatus::Unbounded => return RootEnd::Status(SolveStatus::Unbounded, 1),
        LpStatus::Aborted => {
            let status = if incumbent.is_some() {
                SolveStatus::Feasible
            } else {
                SolveStatus::NoSolution
            };
            return RootEnd::Status(status, 0);
        }
        LpStatus::Failed => {}
        LpStatus::Optimal => {
            root_bound = p.round_bound(r.bound);
            recorder.bound(p.to_model(root_bound.min(outside)));
            if let Some(x) = r.x.as_deref() {
                if p.int_vars.is_empty() {
                    let s = ctx.complete(lp, root);
                    let s = s.or_else(|| {
                        let y: Vec<f64> = x
                            .iter()
                            .enumerate()
                            .map(|(j, v)| v.clamp(p.lb[j], p.ub[j]))
                            .collect();
                        ctx.accept(y)
                    });
                    take(ctx, incumbent, s, recorder);
                } else {
                    let s = ctx.round(lp, root, x);
                    debug_step("rounding", lp, &s);
                    take(ctx, incumbent, s, recorder);
                    // No heuristic runs once the incumbent is proven within the gap.
                    let open = |inc: &Option<Solution>| {
                        root_bound.min(outside) < cutoff(p, params.gap, inc.as_ref().map(|s| s.0))
                    };
                    if !restarted && open(incumbent) {
                        // The feasibility pump, also with an incumbent (a MIP start or the
                        // dive's): its first completion alone often beats a start from a
                        // restricted model (one_relay_wall: 2.115453 against the fixed-chain plan
                        // 4.111408). Its length is a round count, not a time, so that
                        // deterministic mode stays deterministic.
                        let s = ctx.feasibility_pump(lp, root, x, PUMP_ROUNDS, &mut || {
                            !recorder.should_stop()
                        });
                        debug_step("pump", lp, &s);
                        take(ctx, incumbent, s, recorder);
                    }
                    // The dive looks for a first solution, and after a restart for a better
                    // one on the much stronger relaxation (one_relay_wall: the first restart's
                    // dive finds 2.062468 at once, where the tree needed 287 nodes for 2.062260);
                    // it does not run on a first root whose rounding has a solution
                    // (three_relays: its 50 LPs found nothing better). The pump
                    // runs on the first root only.
                    let inc_value = incumbent.as_ref().map(|s| s.0);
                    // A restarted root does not dive again for the incumbent an earlier
                    // restarted root's dive could not improve, nor for the one the root RINS
                    // produced or searched around (its sub-MIP already explored that region).
                    let dived = restarted
                        && inc_value.is_some()
                        && (memory.dive_failed_for == inc_value || memory.rins_for == inc_value);
                    if (restarted && open(incumbent) && !dived) || incumbent.is_none() {
                        let dive_lps = (2 * p.int_vars.len()).clamp(10, 300);
                        // The root dive runs before the search polls the recorder: it polls
                        // itself, so that a stop request (a pipeline's probe giving up) ends it.
                        let cut = cutoff(p, params.gap, incumbent.as_ref().map(|s| s.0));
                        let mut go = || !recorder.should_stop();
                        let s = ctx.dive(lp, root, x, dive_lps, cut, &mut go);
                        debug_step("dive", lp, &s);
                        if s.is_none() && restarted {
                            memory.dive_failed_for = inc_value;
                        }
                        take(ctx, incumbent, s, recorder);
                    }
                    // RENS without an incumbent, RINS with one; not after a restart, whose tree
                    // runs RINS around the same incumbent at its first node anyway
                    // (one_relay_wall: three restart roots' RINS found nothing).
                    // A restart due anyway comes first: RINS runs on its stronger root.
                    if let Some(s) = incumbent.as_ref() {
                        checked = Some((s.0, check(incumbent)));
                    }
                    let restart_due = checked.as_ref().is_some_and(|c| c.1.is_some());
                    if settings.sub_mip_nodes > 0 && !restarted && !restart_due && open(incumbent) {
                        let centre = incumbent.as_ref().map(|s| s.1.as_slice());
                        let sub = neighbourhood(ctx, root, x, centre, SUB_MIP_SHARES);
                        if let Some(sub) = sub {
                            let s = search_neighbourhood(
                                ctx,
                                params,
                                lp,
                                &sub,
                                incumbent.as_ref().map(|s| s.0),
                                &Pseudocosts::new(p.n),
                                &mut || !recorder.should_stop(),
                            );
                            take(ctx, incumbent, s, recorder);
                            memory.rins_for = incumbent.as_ref().map(|s| s.0);
                        }
                    }
                }
            }
        }
    }
    let restart = match (checked, incumbent.as_ref()) {
        (Some((value, restart)), Some(s)) if value == s.0 => restart,
        _ => check(incumbent),
    };
    RootEnd::Solved {
        lp_status: r.status,
        bound: root_bound,
        duals,
        restart,
    }
}

/// Debug statistics of one root heuristic: LPs and seconds so far, and what it found.
fn debug_step(name: &str, lp: &LpWorker<'_>, found: &Option<Solution>) {
    if log::log_enabled!(log::Level::Debug) {
        log::debug!(
            "bnb root {name}: {:?}; {} LPs, {:.3} s so far",
            found.as_ref().map(|s| s.0),
            lp.solves,
            lp.seconds
        );
    }
}

/// The reduced costs and Lagrangian bound of the root LP, for reduced-cost fixing at a restart.
pub(crate) struct RootDuals {
    reduced: Vec<f64>,
    lagrangian: f64,
}

/// Reduced-cost fixing of the root box `root` against an incumbent of value `incumbent`, with the
/// cutoff used, when it fixes at least `share` of the box's free integers ([`RESTART_SHARE`] at
/// the root, [`TREE_RESTART_SHARE`] in the tree).
///
/// With `probe`, when reduced costs alone fix too few, the box they leave is probed against the
/// objective cutoff row as a restarted root would be ([`strengthen_root`]), and the binaries that
/// probing fixes count too (and are returned with the fixings: every point they exclude costs at
/// least the cutoff). Probing that refutes the whole box means nothing beats the cutoff: the
/// restart then proves the incumbent optimal. Reduced costs of a weak root bound fix little where
/// the cutoff row, propagated, fixes much: one_relay_wall with the adjacency heading encoding, at
/// the root RINS's 2.113726, fixes 4 of 186 free binaries by reduced costs and 57 more by probing;
/// the restart that follows proves the optimum after 42 nodes, where without it the tree did not
/// close the last 2.7e-6 of gap within the time limit. Probing fixings count against at least
/// [`TREE_RESTART_SHARE`], also at the root.
pub(crate) fn restart_fixings(
    p: &Problem,
    root: &Domain,
    gap: f64,
    duals: &RootDuals,
    incumbent: f64,
    share: f64,
    probe: bool,
) -> Option<Restart> {
    let cut = cutoff(p, gap, Some(incumbent));
    if !cut.is_finite() {
        return None;
    }
    let free = p
        .int_vars
        .iter()
        .filter(|&&j| root.lb[j] < root.ub[j])
        .count();
    let mut fixings = reduced_cost_fixing(p, root, &duals.reduced, duals.lagrangian, cut);
    let newly_fixed = fixings.iter().filter(|f| f.lower == f.upper).count();
    let debug = log::log_enabled!(log::Level::Debug);
    if debug {
        log::debug!(
            "bnb restart check: {newly_fixed} of {free} free integers fixed at cutoff {cut}"
        );
    }
    let enough = |k: usize| free > 0 && k > 0 && (k as f64) >= share * free as f64;
    if enough(newly_fixed) {
        return Some((fixings, cut));
    }
    if !probe || free == 0 {
        return None;
    }
    // Nothing in the box left by the fixings beats the cutoff: the restart proves optimality.
    let Some(reduced) = restart_box(p, root, &fixings) else {
        return Some((fixings, cut));
    };
    let with_cutoff = p.with_objective_cutoff(cut);
    let Some(probed) = Probing::run(&with_cutoff, &reduced, &mut || true) else {
        return Some((fixings, cut));
    };
    let already: std::collections::HashSet<usize> = fixings
        .iter()
        .filter(|f| f.lower == f.upper)
        .map(|f| f.var)
        .collect();
    let by_probing: Vec<BoundChange> = p
        .int_vars
        .iter()
        .copied()
        .filter(|&j| root.lb[j] < root.ub[j] && !already.contains(&j))
        .filter(|&j| probed.root.lb[j] == probed.root.ub[j])
        .map(|j| BoundChange {
            var: j,
            lower: probed.root.lb[j],
            upper: probed.root.ub[j],
        })
        .collect();
    if debug {
        log::debug!(
            "bnb restart check: {} more fixed by probing against the cutoff",
            by_probing.len()
        );
    }
    // Fixings that rest on probing must reach the tree's share even at the root: with 2.5 %,
    // one_relay_wall restarted on the pump's 3.115 and on the next two poor incumbents and spent
    // its restarts before the tree.
    let probe_share = share.max(TREE_RESTART_SHARE);
    if ((newly_fixed + by_probing.len()) as f64) < probe_share * free as f64 {
        return None;
    }
    fixings.extend(by_probing);
    Some((fixings, cut))
}

/// The root box with `fixings` applied and propagated; `None` when propagation refutes it.
pub(crate) fn restart_box(p: &Problem, root: &Domain, fixings: &[BoundChange]) -> Option<Domain> {
    let mut d = root.clone();
    d.apply(fixings);
    let vars: Vec<usize> = fixings.iter().map(|f| f.var).collect();
    propagate_from(p, &mut d, &vars, prop_budget(p)).then_some(d)
}

/// Root probing and the cut loop: the problem with the cuts appended and the tightened root box,
/// or `None` when probing proves the root infeasible. Without probing, or when a stop request
/// comes first, the problem and box come back as they were (or with the rounds done so far).
pub(crate) fn strengthen_root(
    p: Problem,
    root: Domain,
    cutoff: f64,
    settings: &BnbSettings,
    stop: &Arc<AtomicBool>,
    recorder: &mut ProgressRecorder<'_>,
) -> Option<(Problem, Domain)> {
    if p.int_vars.is_empty() {
        return Some((p, root));
    }
    let debug = log::log_enabled!(log::Level::Debug);
    let t0 = std::time::Instant::now();
    let mut probing = None;
    let mut root = root;
    if settings.probing {
        // After a restart, probing also sees the objective cutoff: a value that forces the
        // objective past it is refuted like any other (one_relay_wall: 48 binaries fixed instead
        // of 11 after the first restart, and the root bound 2.0590 instead of 2.0316).
        let with_cutoff = cutoff.is_finite().then(|| p.with_objective_cutoff(cutoff));
        let probed = with_cutoff.as_ref().unwrap_or(&p);
        let pr = Probing::run(probed, &root, &mut || !recorder.should_stop())?;
        drop(with_cutoff);
        if debug {
            log::debug!(
                "bnb probing: {} binaries probed, {} fixed, {} bounds tightened, {} implications, {:.3} s",
                pr.probed,
                pr.fixed,
                pr.tightened,
                pr.implication_count(),
                t0.elapsed().as_secs_f64()
            );
        }
        root = pr.root.clone();
        probing = Some(pr);
    }
    if settings.cut_rounds == 0 || (probing.is_none() && !settings.separation) {
        return Some((p, root));
    }
    let mut p = p;
    let mut separator = settings
        .separation
        .then(|| Separator::new(&p, &root, probing.as_ref()));
    if debug {
        if let Some(sep) = &separator {
            log::debug!("bnb separation: {} cliques", sep.clique_count());
        }
    }
    let max_cuts = p.n.max(50);
    let (mut first, mut last) = (f64::NAN, f64::NAN);
    let mut stall = 0;
    let rows_before = p.m;
    // The LP point of the current problem, for dropping slack cuts at the end.
    let mut final_x: Option<Vec<f64>> = None;
    for round in 0..settings.cut_rounds {
        if recorder.should_stop() {
            break;
        }
        // The separators read this point: refined KKT solves, as accurate as clarabel gets.
        let mut lp = LpWorker::new(
            &p,
            Arc::clone(stop),
            recorder.deadline(),
            settings.max_lp_iterations,
        )
        .refined();
        let r = lp.solve(&root);
        drop(lp);
        let (LpStatus::Optimal, Some(x)) = (r.status, r.x) else {
            break;
        };
        // Stall control (HiGHS's root loop): a round that adds less than 0.1 % to what the cuts
        // gained so far is a stall, and three stalls in a row end the loop.
        let bound = r.bound;
        if round == 0 {
            first = bound;
        } else if bound - first <= (last - first) * 1.001 + 1e-9 * (1.0 + bound.abs()) {
            stall += 1;
        } else {
            stall = 0;
        }
        last = last.max(bound);
        if !last.is_finite() {
            last = bound;
        }
        let fractional = p.int_vars.iter().any(|&j| Problem::frac(x[j]) > INT_TOL);
        if stall >= 3 || !fractional {
            final_x = Some(x);
            break;
        }
        let mut cuts: Vec<Cut> = Vec::new();
        if let Some(pr) = probing.as_mut() {
            for row in pr.separate(&x, max_cuts) {
                let efficacy = row_efficacy(&row, &x);
                cuts.push(Cut {
                    row,
                    efficacy,
                    kind: CutKind::Implied,
                });
            }
        }
        if let Some(sep) = separator.as_mut() {
            cuts.extend(sep.separate(&p, &root, &x));
        }
        let chosen = select_cuts(cuts, max_cuts);
        if debug {
            let count = |k: CutKind| chosen.iter().filter(|c| c.kind == k).count();
            log::debug!(
                "bnb cut round {round}: bound {:.9}, {} rows, cuts added: {} implied, {} mir, {} cover, {} clique; {:.3} s",
                p.to_model(r.bound),
                p.m,
                count(CutKind::Implied),
                count(CutKind::Mir),
                count(CutKind::Cover),
                count(CutKind::Clique),
                t0.elapsed().as_secs_f64()
            );
        }
        if chosen.is_empty() {
            final_x = Some(x);
            break;
        }
        let rows: Vec<CutRow> = chosen.into_iter().map(|c| c.row).collect();
        // The cuts of earlier rounds that this round's point leaves slack go (they are still
        // valid; the LPs of the tree are smaller without them).
        p = p.without_slack_rows(rows_before, &x);
        p = p.with_rows(&rows);
    }
    if let Some(x) = final_x {
        let before = p.m;
        p = p.without_slack_rows(rows_before, &x);
        if debug {
            log::debug!(
                "bnb cut loop: {} cuts kept of {}, {:.3} s",
                p.m - rows_before,
                before - rows_before,
                t0.elapsed().as_secs_f64()
            );
        }
    }
    Some((p, root))
}

/// The cuts of one round to add: by efficacy, skipping cuts nearly parallel to one already chosen,
/// at most `max`.
fn select_cuts(mut cuts: Vec<Cut>, max: usize) -> Vec<Cut> {
    cuts.sort_by(|a, b| b.efficacy.total_cmp(&a.efficacy));
    let mut chosen: Vec<Cut> = Vec::new();
    let norm = |r: &CutRow| r.entries.iter().map(|e| e.1 * e.1).sum::<f64>().sqrt();
    let mut dense = std::collections::HashMap::new();
    for c in cuts {
        if chosen.len() >= max {
            break;
        }
        let nc = norm(&c.row);
        if nc == 0.0 {
            continue;
        }
        let parallel = chosen.iter().enumerate().any(|(k, o)| {
            let map: &std::collections::HashMap<usize, f64> = dense
                .entry(k)
                .or_insert_with(|| o.row.entries.iter().copied().collect());
            let dot: f64 = c
                .row
                .entries
                .iter()
                .map(|(j, v)| v * map.get(j).copied().unwrap_or(0.0))
                .sum();
            dot.abs() > MAX_PARALLEL * nc * norm(&o.row)
        });
        if !parallel {
            chosen.push(c);
        }
    }
    chosen
}

/// Cosine above which a cut counts as parallel to one already chosen in the same round.
const MAX_PARALLEL: f64 = 0.99;

#[cfg(test)]
mod tests {
    use super::*;
    use rccs_ir::{ModelBuilder, Sense, VarKind};

    /// `min 3·b1 + 3·b2 + b3 + b4` subject to `b1 + b2 + b3 + b4 >= 1`, binaries.
    fn cover() -> Problem {
        let mut m = ModelBuilder::new("cover");
        let f = m.family("test");
        let b: Vec<_> = (0..4)
            .map(|i| m.add_var(format!("b{i}"), 0.0, 1.0, VarKind::Binary, f))
            .collect();
        let ones: Vec<_> = b.iter().map(|&v| (v, 1.0)).collect();
        m.add_row("cover", f, &ones, 1.0, f64::INFINITY);
        let costs = [3.0, 3.0, 1.0, 1.0];
        let obj: Vec<_> = b.iter().zip(costs).map(|(&v, c)| (v, c)).collect();
        m.set_objective(Sense::Minimize, &obj, 0.0);
        Problem::new(&m.build().expect("valid model"))
    }

    /// Duals that let reduced-cost fixing fix nothing.
    fn flat_duals(p: &Problem) -> RootDuals {
        RootDuals {
            reduced: vec![0.0; p.n],
            lagrangian: 0.0,
        }
    }

    #[test]
    fn probing_against_the_cutoff_counts_for_a_restart() {
        let p = cover();
        let root = Domain::root(&p);
        let duals = flat_duals(&p);
        // Reduced costs alone fix nothing: no restart without probing.
        assert!(restart_fixings(&p, &root, 1e-6, &duals, 3.0, RESTART_SHARE, false).is_none());
        // Against the incumbent 3, the cutoff row 3·b1 + 3·b2 + b3 + b4 < 3 refutes b1 = 1 and
        // b2 = 1: half of the free binaries.
        let (fixings, cut) = restart_fixings(&p, &root, 1e-6, &duals, 3.0, RESTART_SHARE, true)
            .expect("probing fixes half of the binaries");
        assert!(cut < 3.0 && cut > 2.9, "{cut}");
        let mut fixed: Vec<(usize, f64, f64)> =
            fixings.iter().map(|f| (f.var, f.lower, f.upper)).collect();
        fixed.sort_by_key(|f| f.0);
        assert_eq!(fixed, vec![(0, 0.0, 0.0), (1, 0.0, 0.0)]);
        // The restart box keeps every solution better than the incumbent.
        let reduced = restart_box(&p, &root, &fixings).expect("b3 = 1 is still in the box");
        assert_eq!((reduced.lb[2], reduced.ub[2]), (0.0, 1.0));
    }

    #[test]
    fn probing_that_refutes_every_better_point_restarts_into_a_proof() {
        let p = cover();
        let root = Domain::root(&p);
        let duals = flat_duals(&p);
        // Nothing costs less than the incumbent 1: every binary at 1 breaks the cutoff row, and
        // all at 0 break the cover row, so probing refutes the box and the restart proves 1.
        let restart = restart_fixings(&p, &root, 1e-6, &duals, 1.0, RESTART_SHARE, true);
        let (fixings, cut) = restart.expect("a restart that proves the incumbent optimal");
        assert!(cut < 1.0);
        let with_cutoff = p.with_objective_cutoff(cut);
        let reduced = restart_box(&p, &root, &fixings);
        let proven = reduced
            .map(|r| Probing::run(&with_cutoff, &r, &mut || true).is_none())
            .unwrap_or(true);
        assert!(proven);
    }
}
