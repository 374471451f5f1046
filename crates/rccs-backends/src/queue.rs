//! A work queue: several models of one column space solved on a few worker threads, each to its end.
//!
//! A decomposition splits one model into subproblems that differ only in their column bounds (the
//! plan pipeline's visit schedules, for example) and needs every one of them settled: optimal,
//! infeasible, or its bound at the time limit. [`solve_queue`] hands the items to `workers`
//! single-threaded solves, in order, each with its own backend instance on its own thread, and
//! returns one report per item. Across items:
//! - the best objective found so far becomes the next items' [`SolveOptions::objective_cutoff`]
//!   (an item that then ends `infeasible` has no solution better than that cutoff; the cutoff each
//!   item started with is in [`QueueReport::cutoffs`]);
//! - an incumbent is forwarded to the observer when it improves on every item's so far (with its
//!   solution: the items share their columns, so the caller decodes it as one of its own), and
//!   ticks carry that incumbent;
//! - once every item has started (or ended), the **queue's bound** is forwarded as a
//!   [`SolveEvent::Bound`] whenever it improves, and ticks carry it: the weakest of the items'
//!   bounds ([`item_bound`]), a bound of the union of the items' models (no single item's bound is
//!   valid for the others, and an item not started yet bounds nothing);
//! - the observer's stop request stops every running item, and no further item starts.
//!
//! Unlike [`crate::portfolio::solve_portfolio`], nothing is stopped when one item proves its result:
//! every item is a different model.

use crate::portfolio::{better, MemberObserver, Message};
use crate::{
    BackendError, BackendKind, MipStart, SolveEvent, SolveObserver, SolveOptions, SolveReport,
    SolveStatus,
};
use rccs_ir::{MilpModel, Sense, VarId};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Mutex};
use std::time::{Duration, Instant};

/// One model of the queue and its MIP start (`None`: none, or the caller's start does not fit it).
///
/// The model is `model` with the column bounds `bounds` tightened on it
/// ([`MilpModel::with_tightened_bounds`]), built by the worker when the item starts: items that
/// are bound changes of one large model (a decomposition's subproblems) then hold at most one
/// copy of it per worker, however many there are, and an item never started costs nothing.
#[derive(Debug, Clone, Copy)]
pub struct QueueItem<'a> {
    /// The model (before `bounds`).
    pub model: &'a MilpModel,
    /// Column bounds tightened on `model` when the item starts (empty: `model` as it is). Bounds
    /// that leave a column empty, or name no column, are an error of the item.
    pub bounds: &'a [(VarId, f64, f64)],
    /// Its MIP start.
    pub mip_start: Option<&'a MipStart>,
    /// The longest this item may run (within the queue's time limit); `None`: no cap of its own.
    pub time_limit: Option<Duration>,
}

/// What [`solve_queue`] returns: per item its report (`None`: the item never started, because the
/// run was stopped or the time limit was reached first) and the cutoff it started with.
#[derive(Debug, Clone)]
pub struct QueueReport {
    /// Per item, its report.
    pub reports: Vec<Option<SolveReport>>,
    /// Per item, the objective cutoff it was solved with (`None`: none).
    pub cutoffs: Vec<Option<f64>>,
    /// Per item, the seconds since the queue's start at which it started.
    pub started_s: Vec<Option<f64>>,
}

/// Solves `items` on `workers` threads (see the module documentation). `options` applies to every
/// item (its `threads` is set to 1, its `mip_start` replaced by the item's, its time limit counted
/// from the queue's start, its `objective_cutoff` tightened by the best objective so far). Errors:
/// the first item error.
///
/// ```
/// # #[cfg(feature = "highs")] {
/// use rccs_backends::queue::{solve_queue, QueueItem};
/// use rccs_backends::{BackendKind, SolveOptions, SolveStatus};
/// use rccs_ir::{ModelBuilder, Sense, VarKind};
/// let mut b = ModelBuilder::new("tiny");
/// let f = b.family("f");
/// let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
/// let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
/// b.add_row("r", f, &[(x, 2.0), (y, 2.0)], 3.0, f64::INFINITY);
/// b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 1.5)], 0.0);
/// let model = b.build().unwrap();
/// // Two subproblems, y = 0 and y ≥ 1, built when their solves start.
/// let (y0, y1) = ([(y, 0.0, 0.0)], [(y, 1.0, 3.0)]);
/// let items = [
///     QueueItem { model: &model, bounds: &y0, mip_start: None, time_limit: None },
///     QueueItem { model: &model, bounds: &y1, mip_start: None, time_limit: None },
/// ];
/// let out = solve_queue(BackendKind::Highs, &items, &SolveOptions::default(), 2, &mut ()).unwrap();
/// let best = out.reports.iter().flatten().filter_map(|r| r.objective).fold(f64::INFINITY, f64::min);
/// assert_eq!(best, 2.0);
/// # }
/// ```
pub fn solve_queue(
    kind: BackendKind,
    items: &[QueueItem<'_>],
    options: &SolveOptions,
    workers: usize,
    observer: &mut dyn SolveObserver,
) -> Result<QueueReport, BackendError> {
    let n = items.len();
    let sense = items
        .first()
        .map_or(Sense::Minimize, |i| i.model.objective().sense);
    let start = Instant::now();
    let stop = AtomicBool::new(false);
    let next = AtomicUsize::new(0);
    // The best objective so far (for the cutoffs of items not yet started).
    let best: Mutex<Option<f64>> = Mutex::new(None);
    let cutoffs: Mutex<Vec<Option<f64>>> = Mutex::new(vec![None; n]);
    let started: Mutex<Vec<Option<f64>>> = Mutex::new(vec![None; n]);
    let (tx, rx) = mpsc::channel::<Message>();
    let mut reports: Vec<Option<SolveReport>> = (0..n).map(|_| None).collect();
    let mut first_error = None;
    std::thread::scope(|scope| {
        for _ in 0..workers.clamp(1, n.max(1)) {
            let tx = tx.clone();
            let (stop, next, best, cutoffs, started) = (&stop, &next, &best, &cutoffs, &started);
            scope.spawn(move || loop {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                let id = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = items.get(id) else { break };
                let elapsed = start.elapsed();
                let time_limit = match options.time_limit {
                    Some(t) if t <= elapsed => break,
                    Some(t) => Some(t - elapsed),
                    None => None,
                };
                let time_limit = match (time_limit, item.time_limit) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                };
                let known = *best.lock().unwrap_or_else(|e| e.into_inner());
                let cutoff = best_of(sense, options.objective_cutoff, known);
                if let Some(slot) = cutoffs
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .get_mut(id)
                {
                    *slot = cutoff;
                }
                if let Some(slot) = started
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .get_mut(id)
                {
                    *slot = Some(elapsed.as_secs_f64());
                }
                let item_options = SolveOptions {
                    threads: 1,
                    time_limit,
                    mip_start: item.mip_start.cloned(),
                    objective_cutoff: cutoff,
                    ..options.clone()
                };
                let tightened;
                let model = if item.bounds.is_empty() {
                    item.model
                } else {
                    match item.model.with_tightened_bounds(item.bounds) {
                        Ok(m) => {
                            tightened = m;
                            &tightened
                        }
                        Err(e) => {
                            let _ = tx.send(Message::Done(
                                id,
                                Err(BackendError::Rejected {
                                    backend: kind.as_str(),
                                    message: format!("queue item {id}'s bounds: {e}"),
                                }),
                            ));
                            continue;
                        }
                    }
                };
                let backend = kind.backend();
                let mut obs = MemberObserver {
                    id,
                    tx: tx.clone(),
                    stop,
                };
                let result = backend.solve(model, &item_options, &mut obs);
                // Backends that hand no incumbents over report their plan only here.
                if let Ok(r) = &result {
                    offer(best, sense, r.objective);
                }
                let _ = tx.send(Message::Done(id, result));
            });
        }
        drop(tx);
        let mut best_incumbent: Option<f64> = None;
        let mut announced = false;
        // Per item, its latest dual bound while running, and what its report proves once ended.
        let mut live: Vec<Option<f64>> = vec![None; n];
        let mut ended: Vec<Option<f64>> = vec![None; n];
        let mut queue_bound: Option<f64> = None;
        loop {
            match rx.recv_timeout(Duration::from_millis(20)) {
                Ok(Message::Event(id, event, solution)) => {
                    // Item times are from the item's own start; the observer gets the queue's.
                    let offset = started
                        .lock()
                        .unwrap_or_else(|e| e.into_inner())
                        .get(id)
                        .copied()
                        .flatten()
                        .unwrap_or(0.0);
                    match event {
                        SolveEvent::Started { .. } if !announced => {
                            announced = true;
                            observer.observe(&SolveEvent::Started {
                                backend: kind.as_str(),
                            });
                        }
                        SolveEvent::Incumbent {
                            time_s, objective, ..
                        } if best_incumbent.is_none_or(|b| better(sense, objective, b)) => {
                            best_incumbent = Some(objective);
                            offer(&best, sense, Some(objective));
                            observer.observe(&SolveEvent::Incumbent {
                                time_s: time_s + offset,
                                objective,
                                x: solution.as_deref(),
                            });
                        }
                        SolveEvent::Bound { bound, .. } => {
                            keep_tighter(&mut live[id], sense, bound);
                        }
                        SolveEvent::Tick {
                            time_s,
                            nodes,
                            bound,
                            ..
                        } => {
                            if let Some(b) = bound {
                                keep_tighter(&mut live[id], sense, b);
                            }
                            observer.observe(&SolveEvent::Tick {
                                time_s: time_s + offset,
                                incumbent: best_incumbent,
                                bound: queue_bound,
                                gap: crate::relative_gap(best_incumbent, queue_bound),
                                nodes,
                            });
                        }
                        _ => {}
                    }
                }
                Ok(Message::Done(id, result)) => match result {
                    Ok(r) => {
                        let cutoff = cutoffs
                            .lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .get(id)
                            .copied()
                            .flatten();
                        if let Some(slot) = ended.get_mut(id) {
                            *slot = Some(item_bound(sense, &r, cutoff));
                        }
                        if let Some(slot) = reports.get_mut(id) {
                            *slot = Some(r);
                        }
                    }
                    Err(e) => {
                        first_error.get_or_insert(e);
                    }
                },
                Err(mpsc::RecvTimeoutError::Timeout) => {}
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
            let now = {
                let started = started.lock().unwrap_or_else(|e| e.into_inner());
                let cutoffs = cutoffs.lock().unwrap_or_else(|e| e.into_inner());
                union_bound(sense, &live, &ended, &started, &cutoffs)
            };
            if let Some(b) = now.filter(|b| queue_bound.is_none_or(|q| better(sense, q, *b))) {
                queue_bound = Some(b);
                observer.observe(&SolveEvent::Bound {
                    time_s: start.elapsed().as_secs_f64(),
                    bound: b,
                });
            }
            if observer.stop_requested() {
                stop.store(true, Ordering::Relaxed);
            }
        }
    });
    if let Some(e) = first_error {
        return Err(e);
    }
    Ok(QueueReport {
        reports,
        cutoffs: cutoffs.into_inner().unwrap_or_else(|e| e.into_inner()),
        started_s: started.into_inner().unwrap_or_else(|e| e.into_inner()),
    })
}

/// What an ended item's report proves of its model's solutions, given the objective cutoff it
/// ran with: [`proven_bound`] of its status, objective and [`report_bound`].
///
/// ```
/// use rccs_backends::queue::item_bound;
/// use rccs_backends::{SolveReport, SolveStatus};
/// use rccs_ir::Sense;
/// let report = |status, bound| SolveReport {
///     backend: "example".into(), status, x: None, objective: None, bound, gap: None,
///     nodes: None, time_s: 0.0, time_to_first_s: None, trace: Vec::new(),
/// };
/// let min = Sense::Minimize;
/// assert_eq!(item_bound(min, &report(SolveStatus::Infeasible, None), None), f64::INFINITY);
/// assert_eq!(item_bound(min, &report(SolveStatus::Infeasible, None), Some(9.0)), 9.0);
/// assert_eq!(item_bound(min, &report(SolveStatus::Feasible, Some(9.5)), Some(9.0)), 9.0);
/// assert_eq!(item_bound(min, &report(SolveStatus::Feasible, Some(8.5)), Some(9.0)), 8.5);
/// assert_eq!(item_bound(min, &report(SolveStatus::NoSolution, None), None), f64::NEG_INFINITY);
/// ```
pub fn item_bound(sense: Sense, report: &SolveReport, cutoff: Option<f64>) -> f64 {
    proven_bound(
        sense,
        report.status,
        report.objective,
        report_bound(report),
        cutoff,
    )
}

/// The dual bound a solve ended with: the report's, else the last one of its trace (a solve
/// stopped without a plan reports no bound; the solver's dual bound then still holds).
pub fn report_bound(report: &SolveReport) -> Option<f64> {
    report
        .bound
        .or_else(|| report.trace.iter().rev().find_map(|p| p.bound))
}

/// What a solve that ended with `status`, `objective` and dual bound `bound` under the objective
/// cutoff `cutoff` proves of its model's solutions (in `sense`: a lower bound when minimising, an
/// upper bound when maximising):
/// - infeasible: +∞ without a cutoff (no solution at all), the cutoff with one (none better);
/// - otherwise its bound (the objective of an optimal solve without one), capped by the cutoff (a
///   bound under a cutoff covers only the solutions better than the cutoff; the others are no
///   better than the cutoff);
/// - −∞ (nothing known) when there is no bound, or the solve was unbounded.
///
/// ```
/// use rccs_backends::queue::proven_bound;
/// use rccs_backends::SolveStatus::*;
/// use rccs_ir::Sense::Minimize;
/// assert_eq!(proven_bound(Minimize, Optimal, Some(5.0), None, None), 5.0);
/// assert_eq!(proven_bound(Minimize, Feasible, Some(7.0), Some(6.5), Some(6.0)), 6.0);
/// assert_eq!(proven_bound(Minimize, Infeasible, None, None, None), f64::INFINITY);
/// ```
pub fn proven_bound(
    sense: Sense,
    status: SolveStatus,
    objective: Option<f64>,
    bound: Option<f64>,
    cutoff: Option<f64>,
) -> f64 {
    let (worst, none) = match sense {
        Sense::Minimize => (f64::NEG_INFINITY, f64::INFINITY),
        Sense::Maximize => (f64::INFINITY, f64::NEG_INFINITY),
    };
    let proven = match status {
        SolveStatus::Infeasible => return cutoff.unwrap_or(none),
        SolveStatus::Unbounded => return worst,
        SolveStatus::Optimal => bound.or(objective),
        _ => bound,
    };
    match (proven, cutoff) {
        (Some(b), Some(c)) if better(sense, c, b) => c,
        (Some(b), _) if !b.is_nan() => b,
        _ => worst,
    }
}

/// The bound of the union of the items' models while the queue runs: the weakest of the items'
/// (an ended item's [`item_bound`]; a running item's latest dual bound, capped by its cutoff),
/// `None` while an item has not started or a running one has reported no bound yet, and `None`
/// when it is not finite (every item infeasible: their reports say so).
fn union_bound(
    sense: Sense,
    live: &[Option<f64>],
    ended: &[Option<f64>],
    started: &[Option<f64>],
    cutoffs: &[Option<f64>],
) -> Option<f64> {
    let mut weakest: Option<f64> = None;
    for i in 0..live.len() {
        let b = match (ended[i], started.get(i).copied().flatten(), live[i]) {
            (Some(b), _, _) => b,
            (None, Some(_), Some(b)) => match cutoffs.get(i).copied().flatten() {
                Some(c) if better(sense, c, b) => c,
                _ => b,
            },
            _ => return None,
        };
        weakest = Some(match weakest {
            Some(w) if better(sense, b, w) => b,
            Some(w) => w,
            None => b,
        });
    }
    weakest.filter(|b| b.is_finite())
}

/// Keeps the tighter of a running item's dual bounds (a solve's bound only moves one way; this
/// keeps a stale event from undoing a newer one).
fn keep_tighter(slot: &mut Option<f64>, sense: Sense, bound: f64) {
    if bound.is_nan() {
        return;
    }
    *slot = Some(match *slot {
        Some(b) if better(sense, b, bound) => bound,
        Some(b) => b,
        None => bound,
    });
}

/// The better of two optional objectives under `sense` (either when the other is `None`).
fn best_of(sense: Sense, a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if better(sense, x, y) { x } else { y }),
        (x, y) => x.or(y),
    }
}

/// Keeps `objective` in `best` when it is better (the cutoff of items not started yet).
fn offer(best: &Mutex<Option<f64>>, sense: Sense, objective: Option<f64>) {
    let mut b = best.lock().unwrap_or_else(|e| e.into_inner());
    *b = best_of(sense, *b, objective);
}

#[cfg(all(test, feature = "highs"))]
mod tests {
    use super::*;
    use crate::SolveStatus;
    use rccs_ir::{ModelBuilder, VarKind};

    /// The least objective over the items' reports.
    fn best_objective(out: &QueueReport) -> f64 {
        out.reports
            .iter()
            .flatten()
            .filter_map(|r| r.objective)
            .fold(f64::INFINITY, f64::min)
    }

    /// Minimising 3x + 4y with 2x + 3y ≥ 7, x, y ∈ {0..3} (optimum 10), and its split by x's
    /// value into four models.
    fn knapsack_splits() -> (MilpModel, Vec<MilpModel>) {
        let mut b = ModelBuilder::new("split");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
        let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
        b.add_row("cover", f, &[(x, 2.0), (y, 3.0)], 7.0, f64::INFINITY);
        b.set_objective(Sense::Minimize, &[(x, 3.0), (y, 4.0)], 0.0);
        let model = b.build().expect("valid");
        let splits = (0..=3)
            .map(|v| {
                let v = f64::from(v);
                model.with_tightened_bounds(&[(x, v, v)]).expect("valid")
            })
            .collect();
        (model, splits)
    }

    /// The queue items of `splits`, without starts or limits of their own.
    fn queue_items(splits: &[MilpModel]) -> Vec<QueueItem<'_>> {
        splits
            .iter()
            .map(|m| QueueItem {
                model: m,
                bounds: &[],
                mip_start: None,
                time_limit: None,
            })
            .collect()
    }

    /// Items given as bound changes of one model solve the same subproblems as the models those
    /// changes build; bounds that empty a column are the item's error.
    #[test]
    fn items_built_from_bounds_at_their_start_match_prebuilt_ones() {
        let (model, splits) = knapsack_splits();
        let x = VarId(0);
        let changes: Vec<[(VarId, f64, f64); 1]> =
            (0..=3).map(|v| [(x, f64::from(v), f64::from(v))]).collect();
        let lazy: Vec<QueueItem<'_>> = changes
            .iter()
            .map(|c| QueueItem {
                model: &model,
                bounds: c,
                mip_start: None,
                time_limit: None,
            })
            .collect();
        let options = SolveOptions::default();
        let a = solve_queue(BackendKind::Highs, &lazy, &options, 2, &mut ()).expect("queue");
        let built = queue_items(&splits);
        let b = solve_queue(BackendKind::Highs, &built, &options, 1, &mut ()).expect("queue");
        for (ra, rb) in a.reports.iter().zip(&b.reports) {
            let (ra, rb) = (ra.as_ref().expect("ran"), rb.as_ref().expect("ran"));
            assert_eq!(ra.status, rb.status);
            if ra.status == SolveStatus::Optimal && rb.status == SolveStatus::Optimal {
                assert_eq!(ra.objective, rb.objective);
            }
        }
        assert_eq!(best_objective(&a), 10.0);
        let empty = [(x, 5.0, 6.0)];
        let bad = [QueueItem {
            model: &model,
            bounds: &empty,
            mip_start: None,
            time_limit: None,
        }];
        let err = solve_queue(BackendKind::Highs, &bad, &options, 1, &mut ()).unwrap_err();
        assert!(err.to_string().contains("queue item 0's bounds"), "{err}");
    }

    /// A knapsack split by x's value: every split solved; the best objective over the splits is the
    /// whole model's optimum, and an item started after a better objective was known is cut off.
    #[test]
    fn splits_cover_the_optimum_and_later_items_get_the_cutoff() {
        let (model, splits) = knapsack_splits();
        let whole = BackendKind::Highs
            .backend()
            .solve(&model, &SolveOptions::default(), &mut ())
            .expect("solve");
        let items = queue_items(&splits);
        // One worker: the items run in order, so every item after the first plan gets a cutoff.
        let out = solve_queue(
            BackendKind::Highs,
            &items,
            &SolveOptions::default(),
            1,
            &mut (),
        )
        .expect("queue");
        let best = best_objective(&out);
        assert_eq!(Some(best), whole.objective);
        assert_eq!(out.cutoffs[0], None);
        for (r, c) in out.reports.iter().zip(&out.cutoffs) {
            let r = r.as_ref().expect("every item ran");
            match r.status {
                SolveStatus::Optimal => {}
                SolveStatus::Infeasible => {}
                other => panic!("split ended {other:?}"),
            }
            if let (Some(c), Some(o)) = (c, r.objective) {
                assert!(o < *c, "an item under cutoff {c} returned {o}");
            }
        }
        // Two workers give the same best objective.
        let two = solve_queue(
            BackendKind::Highs,
            &items,
            &SolveOptions::default(),
            2,
            &mut (),
        )
        .expect("queue");
        assert_eq!(best_objective(&two), best);
    }

    /// The queue's bound events hold for the union of its items (the whole model): never above its
    /// optimum, each tighter than the last, the last at the optimum once every item has ended.
    #[test]
    fn the_queue_bound_holds_for_the_union_and_ends_at_its_optimum() {
        struct Bounds(Vec<f64>);
        impl SolveObserver for Bounds {
            fn observe(&mut self, event: &SolveEvent<'_>) {
                if let SolveEvent::Bound { bound, .. } = *event {
                    self.0.push(bound);
                }
            }
        }
        let (_, splits) = knapsack_splits();
        let optimum = 10.0;
        let items = queue_items(&splits);
        for workers in [1, 2] {
            let mut seen = Bounds(Vec::new());
            let options = SolveOptions::default();
            solve_queue(BackendKind::Highs, &items, &options, workers, &mut seen).expect("queue");
            let last = *seen.0.last().expect("a bound once every item ended");
            assert!(seen.0.iter().all(|&b| b <= optimum + 1e-9), "{:?}", seen.0);
            assert!(seen.0.windows(2).all(|w| w[0] < w[1]), "{:?}", seen.0);
            assert!((last - optimum).abs() <= 2e-6 * optimum, "{last}");
        }
    }

    /// What ended items prove, by status and cutoff, in both senses.
    #[test]
    fn item_bounds_follow_the_status_and_the_cutoff() {
        let report = |status, objective, bound| SolveReport {
            backend: "test".into(),
            status,
            x: None,
            objective,
            bound,
            gap: None,
            nodes: None,
            time_s: 0.0,
            time_to_first_s: None,
            trace: Vec::new(),
        };
        let (min, max) = (Sense::Minimize, Sense::Maximize);
        let optimal = report(SolveStatus::Optimal, Some(5.0), None);
        assert_eq!(item_bound(min, &optimal, None), 5.0);
        assert_eq!(item_bound(min, &optimal, Some(6.0)), 5.0);
        let limited = report(SolveStatus::Feasible, Some(7.0), Some(6.5));
        assert_eq!(item_bound(min, &limited, Some(6.0)), 6.0);
        // Maximising: an upper bound, raised to the cutoff when the cutoff is above it.
        let limited = report(SolveStatus::Feasible, Some(6.0), Some(6.5));
        assert_eq!(item_bound(max, &limited, Some(7.0)), 7.0);
        assert_eq!(item_bound(max, &limited, Some(6.2)), 6.5);
        let infeasible = report(SolveStatus::Infeasible, None, None);
        assert_eq!(item_bound(max, &infeasible, None), f64::NEG_INFINITY);
        assert_eq!(item_bound(max, &infeasible, Some(3.0)), 3.0);
        let unbounded = report(SolveStatus::Unbounded, None, None);
        assert_eq!(item_bound(min, &unbounded, None), f64::NEG_INFINITY);
        assert_eq!(item_bound(max, &unbounded, None), f64::INFINITY);
    }
}
