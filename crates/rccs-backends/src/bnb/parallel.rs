//! The tree search on a pool of worker threads, deterministic (fixed batches) or asynchronous.
//!
//! Each worker thread owns an [`LpWorker`] (clarabel solvers are reused from node to node on one
//! thread) and evaluates nodes it receives over a channel; the calling thread keeps the queue, the
//! incumbent and the pseudocosts, talks to the [`ProgressRecorder`] (which is not `Send`) and polls
//! the deadline and stop requests while waiting.
//!
//! *Deterministic mode* takes `batch` nodes at a time (a fixed number, independent of the thread
//! count), evaluates them all against the same [`Snapshot`], and merges the results in batch order.
//! Node evaluation is a pure function of the node and the snapshot, so the tree, the node count and
//! the result are the same on every run and for every number of threads — except where the time
//! limit or a stop request cuts the search. *Asynchronous mode* keeps every worker busy and merges
//! results as they arrive (faster, not reproducible).
//!
//! *Deferred heuristics.* Once the tree holds [`DEFER_MIN_OPEN`] open nodes, a node's dive or RINS
//! search ([`Deferred`]) is a job of its own, sent out as soon as the node is merged, ahead of the
//! next batch's nodes. In deterministic mode its solution is merged at the end of the batch
//! [`DIVE_LAG`] (a dive) or [`RINS_LAG`] (RINS) batches after the one whose merge created it, after
//! that batch's nodes, in creation order; the search waits there for it if it is not back yet. The merge points are counted in batches, not time, so
//! the tree is still the same for every worker count; meanwhile the other workers go on with the
//! batches instead of waiting at a batch's end for the worker that dives (on bell5, RINS and dives
//! are about a sixth of the work, all of it serial before). Asynchronous mode merges them as they
//! arrive.

use super::branching::Pseudocosts;
use super::heuristics::{Context, Solution};
use super::lp::LpWorker;
use super::node::{
    cutoff, evaluate, run_deferred, Deferred, EvalParams, NodeResult, Outcome, Snapshot,
};
use super::queue::{Limits, Node, NodeQueue};
use crate::ProgressRecorder;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How the search ended.
#[derive(Debug, Clone)]
pub(crate) struct SearchResult {
    /// Best solution (internal objective, x).
    pub incumbent: Option<Solution>,
    /// Safe global lower bound (internal; `+inf` when nothing is left and nothing was found).
    pub bound: f64,
    /// Nodes evaluated.
    pub nodes: u64,
    /// True when the tree was fully explored.
    pub exhausted: bool,
    /// Nodes given up for numerical reasons.
    pub dropped: u64,
    /// True when some node's relaxation was unbounded.
    pub unbounded: bool,
    /// True when the search stopped because an incumbent asked for a restart.
    pub restart: bool,
    /// The pseudocosts at the end (for the next pass after a restart).
    pub pseudocosts: Pseudocosts,
}

/// Static configuration of the search.
pub(crate) struct SearchConfig<'a> {
    pub ctx: Context<'a>,
    pub params: EvalParams,
    pub max_iter: u32,
    pub workers: usize,
    pub deterministic: bool,
    pub batch: usize,
    pub limits: Limits,
    /// Every point outside the root box costs at least this (a restart's cutoff; `+inf` before
    /// any): bounds are capped by it.
    pub bound_cap: f64,
    /// The incumbent value a root RINS of this solve already searched around (see
    /// `super::root::RootMemory`): while the incumbent is still that, the first RINS waits
    /// [`EvalParams::sub_mip_every`] nodes like every later one.
    pub rins_done_for: Option<f64>,
    /// Says, for a new incumbent value, whether the solve should restart (see `super::root`);
    /// the search then stops and reports [`SearchResult::restart`].
    pub restart_when: Option<&'a (dyn Fn(f64) -> bool + Sync)>,
}

/// Batches after the one whose merge created a dive before its solution is merged
/// (deterministic mode): a dive is at most [`EvalParams::dive_lps`] LPs, a few batches' worth.
pub(crate) const DIVE_LAG: u64 = 8;

/// Batches after the one whose merge created a RINS search before its solution is merged
/// (deterministic mode): a RINS search is up to a few hundred nodes, some fifty batches of one
/// worker.
pub(crate) const RINS_LAG: u64 = 64;

struct Job {
    slot: u64,
    node: Node,
    snap: Arc<Snapshot>,
}

/// The least number of open nodes (after a batch is taken) with which the batch's dives and RINS
/// are deferred: a smaller tree may be closed before their merge point, and leaves the other
/// workers little to do meanwhile, so there they run in place (gt2: its first RINS finds the
/// optimum and closes the tree after 2 nodes; deferred, after 176).
pub(crate) const DEFER_MIN_OPEN: usize = 16;

/// What a worker is sent.
enum Work {
    /// A node to evaluate.
    Node(Job),
    /// A deferred heuristic, with its creation number.
    Heuristic(u64, Deferred),
}

/// What a worker sends back.
enum Done {
    /// A node's slot, the node and its result.
    Node(u64, Node, NodeResult),
    /// A deferred heuristic's creation number and what it found.
    Heuristic(u64, Option<Solution>),
}

/// The deferred heuristics sent out and not merged yet.
#[derive(Default)]
struct Heuristics {
    next_id: u64,
    /// Creation number → the batch at whose end the result is merged (deterministic mode).
    due: BTreeMap<u64, u64>,
    /// Results back and not merged yet, by creation number.
    back: BTreeMap<u64, Option<Solution>>,
}

impl Heuristics {
    /// Whether every heuristic due by the end of batch `batch` is back.
    fn ready(&self, batch: u64) -> bool {
        self.due
            .iter()
            .all(|(id, &due)| due > batch || self.back.contains_key(id))
    }

    /// Takes the results due by the end of batch `batch` (every result back when `batch` is
    /// `u64::MAX`), in creation order.
    fn take_due(&mut self, batch: u64) -> Vec<Option<Solution>> {
        let ids: Vec<u64> = self
            .back
            .keys()
            .copied()
            .filter(|id| self.due.get(id).is_some_and(|&due| due <= batch))
            .collect();
        ids.into_iter()
            .filter_map(|id| {
                self.due.remove(&id);
                self.back.remove(&id)
            })
            .collect()
    }
}

struct State {
    queue: NodeQueue,
    incumbent: Option<Solution>,
    pc: Pseudocosts,
    next_id: u64,
    nodes: u64,
    dropped: u64,
    dropped_min: f64,
    unbounded: bool,
    /// The node count when the last RINS was dispatched.
    last_sub_mip: Option<u64>,
    /// An incumbent asked for a restart.
    restart: bool,
}

impl State {
    fn inc_value(&self) -> Option<f64> {
        self.incumbent.as_ref().map(|s| s.0)
    }
}

/// Runs the search from `root` with an optional starting incumbent and the pseudocosts learnt
/// so far (empty at the first pass; a restart hands on the previous tree's, as HiGHS does).
pub(crate) fn search(
    cfg: &SearchConfig<'_>,
    recorder: &mut ProgressRecorder<'_>,
    root: Node,
    incumbent: Option<Solution>,
    pseudocosts: Pseudocosts,
    stop: &Arc<AtomicBool>,
) -> SearchResult {
    let p = cfg.ctx.problem;
    let mut st = State {
        queue: NodeQueue::new(),
        incumbent,
        pc: pseudocosts,
        next_id: root.id + 1,
        nodes: 0,
        dropped: 0,
        dropped_min: f64::INFINITY,
        unbounded: false,
        last_sub_mip: None,
        restart: false,
    };
    st.queue.push(root);
    let workers = cfg.workers.max(1);
    let (job_tx, job_rx) = mpsc::channel::<Work>();
    let job_rx = Mutex::new(job_rx);
    let (res_tx, res_rx) = mpsc::channel::<Done>();
    let mut exhausted = false;
    std::thread::scope(|scope| {
        for _ in 0..workers {
            let res_tx = res_tx.clone();
            let job_rx = &job_rx;
            let stop = Arc::clone(stop);
            scope.spawn(move || {
                let mut lp = LpWorker::new(p, stop, cfg.limits.deadline, cfg.max_iter);
                loop {
                    let job = match job_rx.lock() {
                        Ok(rx) => rx.recv(),
                        Err(_) => break,
                    };
                    let Ok(job) = job else { break };
                    let done = match job {
                        Work::Node(job) => {
                            let r = evaluate(&cfg.ctx, &cfg.params, &job.snap, &mut lp, &job.node);
                            Done::Node(job.slot, job.node, r)
                        }
                        Work::Heuristic(id, h) => {
                            Done::Heuristic(id, run_deferred(&cfg.ctx, &cfg.params, &mut lp, &h))
                        }
                    };
                    if res_tx.send(done).is_err() {
                        break;
                    }
                }
            });
        }
        drop(res_tx);
        let mut in_flight: BTreeMap<u64, f64> = BTreeMap::new();
        let mut pending: BTreeMap<u64, (Node, NodeResult)> = BTreeMap::new();
        let mut heuristics = Heuristics::default();
        // Batches dispatched so far (deterministic mode): the one in flight is number `batches - 1`.
        let mut batches = 0u64;
        let mut next_slot = 0u64;
        let mut stopping = false;
        loop {
            let open_min = in_flight
                .values()
                .fold(st.queue.best_bound(), |a, &b| a.min(b));
            let global = open_min
                .min(st.queue.pruned_min)
                .min(st.dropped_min)
                .min(cfg.bound_cap);
            if let Some(inc) = st.inc_value() {
                recorder.bound(p.to_model(global.min(inc)));
            } else if global.is_finite() {
                recorder.bound(p.to_model(global));
            }
            recorder.nodes(st.nodes);
            recorder.tick();
            if !stopping {
                let done = in_flight.is_empty() && st.queue.is_empty();
                if done {
                    exhausted = true;
                }
                if done
                    || st.restart
                    || cfg.limits.gap_closed(st.inc_value(), global)
                    || cfg.limits.memory_reached(&st.queue)
                    || cfg.limits.reached(st.nodes)
                    || recorder.should_stop()
                {
                    if cfg.limits.memory_reached(&st.queue) {
                        log::warn!(
                            "bnb stopped at its memory limit: {} open nodes hold {} bytes, more than the limit of {} bytes",
                            st.queue.len(),
                            st.queue.bytes(),
                            cfg.limits.memory.unwrap_or(0)
                        );
                    }
                    stopping = true;
                    stop.store(true, Ordering::Relaxed);
                }
            }
            if stopping && in_flight.is_empty() && heuristics.due.is_empty() {
                break;
            }
            // Dispatch.
            if !stopping {
                let want = if cfg.deterministic {
                    if in_flight.is_empty() {
                        cfg.batch.max(1)
                    } else {
                        0
                    }
                } else {
                    workers.saturating_sub(in_flight.len() + heuristics.due.len())
                };
                // Never more nodes than the node limit leaves (a batch would overshoot it).
                let want = match cfg.limits.nodes {
                    Some(limit) => {
                        let left = limit.saturating_sub(st.nodes + in_flight.len() as u64);
                        want.min(usize::try_from(left).unwrap_or(usize::MAX))
                    }
                    None => want,
                };
                if want > 0 && !st.queue.is_empty() {
                    batches += 1;
                    let nodes = st.queue.take(want);
                    let sub_mip_node = sub_mip_due(cfg, &mut st)
                        .then(|| nodes.first().map(|n| n.id))
                        .flatten();
                    let snap = Arc::new(Snapshot {
                        incumbent: st.inc_value(),
                        // Copied only for the batch that runs RINS.
                        incumbent_x: sub_mip_node
                            .and(st.incumbent.as_ref())
                            .map(|s| Arc::new(s.1.clone())),
                        sub_mip_node,
                        pseudocosts: st.pc.clone(),
                        defer_heuristics: st.queue.len() >= DEFER_MIN_OPEN,
                    });
                    for node in nodes {
                        in_flight.insert(next_slot, node.bound);
                        let job = Job {
                            slot: next_slot,
                            node,
                            snap: Arc::clone(&snap),
                        };
                        next_slot += 1;
                        if job_tx.send(Work::Node(job)).is_err() {
                            stopping = true;
                        }
                    }
                }
            }
            // Collect.
            let mut created: Vec<Deferred> = Vec::new();
            match res_rx.recv_timeout(Duration::from_millis(20)) {
                Ok(Done::Node(slot, node, r)) => {
                    if cfg.deterministic {
                        pending.insert(slot, (node, r));
                    } else {
                        in_flight.remove(&slot);
                        created.extend(merge(cfg, &mut st, recorder, node, r));
                    }
                }
                Ok(Done::Heuristic(id, found)) => {
                    heuristics.back.insert(id, found);
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if !stopping && (cfg.limits.reached(st.nodes) || recorder.should_stop()) {
                        stopping = true;
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
            // The batch in flight (deterministic mode).
            let batch = batches.saturating_sub(1);
            if !cfg.deterministic || stopping {
                // No merge point to wait for: every heuristic back is merged now.
                for found in heuristics.take_due(u64::MAX) {
                    merge_solutions(cfg, &mut st, recorder, found);
                }
            }
            // The end of a batch (deterministic mode): its nodes in slot order, then the
            // heuristics due by now in creation order, once all of them are back.
            if cfg.deterministic
                && !in_flight.is_empty()
                && pending.len() == in_flight.len()
                && (stopping || heuristics.ready(batch))
            {
                for (s, (node, r)) in std::mem::take(&mut pending) {
                    in_flight.remove(&s);
                    created.extend(merge(cfg, &mut st, recorder, node, r));
                }
                let due = if stopping { u64::MAX } else { batch };
                for found in heuristics.take_due(due) {
                    merge_solutions(cfg, &mut st, recorder, found);
                }
            }
            // Deferred heuristics go out at once, ahead of the next batch's nodes.
            for h in created {
                if stopping {
                    break;
                }
                let lag = if h.is_rins() { RINS_LAG } else { DIVE_LAG };
                let id = heuristics.next_id;
                heuristics.next_id += 1;
                heuristics.due.insert(id, batch + lag);
                if job_tx.send(Work::Heuristic(id, h)).is_err() {
                    heuristics.due.remove(&id);
                    stopping = true;
                }
            }
        }
        drop(job_tx);
    });
    let open_min = st.queue.best_bound();
    if log::log_enabled!(log::Level::Debug) {
        log::debug!(
            "bnb search: {} nodes, open {} (min bound {open_min}), pruned min {}, {} dropped (min {})",
            st.nodes,
            st.queue.len(),
            st.queue.pruned_min,
            st.dropped,
            st.dropped_min
        );
    }
    let mut bound = open_min
        .min(st.queue.pruned_min)
        .min(st.dropped_min)
        .min(cfg.bound_cap);
    if let Some(inc) = st.inc_value() {
        bound = bound.min(inc);
    }
    SearchResult {
        incumbent: st.incumbent,
        bound,
        nodes: st.nodes,
        exhausted: exhausted && st.queue.is_empty(),
        dropped: st.dropped,
        unbounded: st.unbounded,
        restart: st.restart,
        pseudocosts: st.pc,
    }
}

/// Whether the next dispatch runs RINS: once there is an incumbent, then at most every
/// [`EvalParams::sub_mip_every`] nodes, so that the sub-MIPs take a bounded share of the search
/// (each searches [`SubMipLimits::nodes`](super::submip::SubMipLimits) nodes at most). Books the
/// decision.
fn sub_mip_due(cfg: &SearchConfig<'_>, st: &mut State) -> bool {
    let every = cfg.params.sub_mip_every;
    if every == 0 || st.incumbent.is_none() {
        return false;
    }
    if st.last_sub_mip.is_none()
        && cfg.rins_done_for.is_some()
        && st.inc_value() == cfg.rins_done_for
    {
        st.last_sub_mip = Some(st.nodes);
        return false;
    }
    let due = st.last_sub_mip.is_none_or(|at| st.nodes >= at + every);
    if due {
        st.last_sub_mip = Some(st.nodes);
    }
    due
}

/// Takes the better of `solution` and the incumbent, pruning the queue against a new one.
fn merge_solutions(
    cfg: &SearchConfig<'_>,
    st: &mut State,
    recorder: &mut ProgressRecorder<'_>,
    solutions: impl IntoIterator<Item = Solution>,
) {
    let p = cfg.ctx.problem;
    for s in solutions {
        if st.inc_value().is_none_or(|i| s.0 < i) {
            let (objective, x) = cfg.ctx.original_solution(&s);
            recorder.incumbent_solution(objective, &x);
            st.incumbent = Some(s);
            st.queue.prune(cutoff(p, cfg.params.gap, st.inc_value()));
            if let (Some(wants), Some(v)) = (cfg.restart_when, st.inc_value()) {
                st.restart |= wants(v);
            }
        }
    }
}

/// Merges a node's result into the search; returns the heuristics it asks for.
fn merge(
    cfg: &SearchConfig<'_>,
    st: &mut State,
    recorder: &mut ProgressRecorder<'_>,
    node: Node,
    r: NodeResult,
) -> Vec<Deferred> {
    let p = cfg.ctx.problem;
    if matches!(r.outcome, Outcome::Aborted) {
        st.queue.push(node);
        return Vec::new();
    }
    st.nodes += 1;
    merge_solutions(cfg, st, recorder, r.solutions);
    for o in &r.observations {
        st.pc.record(o);
    }
    let cut = cutoff(p, cfg.params.gap, st.inc_value());
    match r.outcome {
        Outcome::Infeasible | Outcome::Aborted => {}
        Outcome::Pruned(b) => st.queue.pruned_min = st.queue.pruned_min.min(b),
        Outcome::Dropped(b) => {
            st.dropped += 1;
            st.dropped_min = st.dropped_min.min(b);
        }
        Outcome::Unbounded => {
            st.unbounded = true;
            st.dropped += 1;
            st.dropped_min = f64::NEG_INFINITY;
        }
        Outcome::Branched {
            children,
            preferred,
        } => {
            let best = st.queue.best_bound();
            for (k, c) in children.into_iter().enumerate() {
                let child = Node {
                    id: st.next_id,
                    depth: node.depth + 1,
                    bound: c.bound,
                    changes: c.changes,
                    branch: Some(c.branch),
                };
                st.next_id += 1;
                if child.bound >= cut {
                    st.queue.pruned_min = st.queue.pruned_min.min(child.bound);
                    continue;
                }
                let plunge = k == preferred
                    && match st.inc_value() {
                        None => true,
                        Some(inc) => !best.is_finite() || child.bound <= best + 0.3 * (inc - best),
                    };
                if plunge {
                    st.queue.push_plunge(child);
                } else {
                    st.queue.push(child);
                }
            }
        }
    }
    r.deferred
}

#[cfg(test)]
mod tests {
    use super::Heuristics;

    #[test]
    fn heuristics_wait_for_their_batch_and_merge_in_creation_order() {
        let mut h = Heuristics::default();
        // Two heuristics due at the end of batch 3, one at the end of batch 10.
        for due in [3, 10, 3] {
            h.due.insert(h.next_id, due);
            h.next_id += 1;
        }
        assert!(h.ready(2), "nothing is due by batch 2");
        assert!(!h.ready(3), "batch 3 waits for both of its heuristics");
        h.back.insert(2, Some((1.0, vec![1.0])));
        h.back.insert(1, Some((0.5, vec![0.5])));
        assert!(!h.ready(3), "heuristic 0 is not back yet");
        assert!(
            h.take_due(2).is_empty(),
            "nothing is merged before its batch"
        );
        h.back.insert(0, None);
        assert!(h.ready(3));
        // Heuristic 1 is back but due later: batch 3 merges 0 and 2, in creation order.
        let merged: Vec<Option<f64>> = h.take_due(3).into_iter().map(|s| s.map(|s| s.0)).collect();
        assert_eq!(merged, vec![None, Some(1.0)]);
        assert_eq!(h.due.len(), 1);
        assert!(h.ready(10), "heuristic 1, due at batch 10, is back");
        // At a stop every result back is merged, due or not.
        let rest: Vec<Option<f64>> = h
            .take_due(u64::MAX)
            .into_iter()
            .map(|s| s.map(|s| s.0))
            .collect();
        assert_eq!(rest, vec![Some(0.5)]);
        assert!(h.due.is_empty() && h.back.is_empty());
    }
}
