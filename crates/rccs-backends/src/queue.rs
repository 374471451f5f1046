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
//!   ticks carry that incumbent, with no bound (no item's bound is valid for the others);
//! - the observer's stop request stops every running item, and no further item starts.
//!
//! Unlike [`crate::portfolio::solve_portfolio`], nothing is stopped when one item proves its result:
//! every item is a different model.

use crate::portfolio::{better, MemberObserver, Message};
use crate::{
    BackendError, BackendKind, MipStart, SolveEvent, SolveObserver, SolveOptions, SolveReport,
};
use rccs_ir::{MilpModel, Sense};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Mutex};
use std::time::{Duration, Instant};

/// One model of the queue and its MIP start (`None`: none, or the caller's start does not fit it).
#[derive(Debug, Clone, Copy)]
pub struct QueueItem<'a> {
    /// The model.
    pub model: &'a MilpModel,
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
/// // Two subproblems: y = 0 and y ≥ 1.
/// let y0 = model.with_tightened_bounds(&[(y, 0.0, 0.0)]).unwrap();
/// let y1 = model.with_tightened_bounds(&[(y, 1.0, 3.0)]).unwrap();
/// let items = [
///     QueueItem { model: &y0, mip_start: None, time_limit: None },
///     QueueItem { model: &y1, mip_start: None, time_limit: None },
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
                let backend = kind.backend();
                let mut obs = MemberObserver {
                    id,
                    tx: tx.clone(),
                    stop,
                };
                let result = backend.solve(item.model, &item_options, &mut obs);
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
                        SolveEvent::Tick { time_s, nodes, .. } => {
                            observer.observe(&SolveEvent::Tick {
                                time_s: time_s + offset,
                                incumbent: best_incumbent,
                                bound: None,
                                gap: None,
                                nodes,
                            });
                        }
                        _ => {}
                    }
                }
                Ok(Message::Done(id, result)) => match result {
                    Ok(r) => {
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

    /// A knapsack split by x's value: every split solved; the best objective over the splits is the
    /// whole model's optimum, and an item started after a better objective was known is cut off.
    #[test]
    fn splits_cover_the_optimum_and_later_items_get_the_cutoff() {
        let mut b = ModelBuilder::new("split");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
        let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
        b.add_row("cover", f, &[(x, 2.0), (y, 3.0)], 7.0, f64::INFINITY);
        b.set_objective(Sense::Minimize, &[(x, 3.0), (y, 4.0)], 0.0);
        let model = b.build().expect("valid");
        let whole = BackendKind::Highs
            .backend()
            .solve(&model, &SolveOptions::default(), &mut ())
            .expect("solve");
        let splits: Vec<MilpModel> = (0..=3)
            .map(|v| {
                let v = f64::from(v);
                model.with_tightened_bounds(&[(x, v, v)]).expect("valid")
            })
            .collect();
        let items: Vec<QueueItem<'_>> = splits
            .iter()
            .map(|m| QueueItem {
                model: m,
                mip_start: None,
                time_limit: None,
            })
            .collect();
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
}
