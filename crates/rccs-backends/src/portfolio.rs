//! A seed portfolio: the same model solved by several single-threaded solves side by side.
//!
//! MIP solvers' time to a first feasible point varies a lot with the random seed (on the paper
//! mission's fixed-chain model, HiGHS 1.16 finds its first plan anywhere between about one and more
//! than two minutes depending on the seed). [`solve_portfolio`] runs `members` solves of one model
//! with seeds `seed, seed + 1, …` on their own threads (each backend instance stays on its thread)
//! and multiplexes their progress into one [`SolveObserver`]: an incumbent or a bound is forwarded
//! when it improves on every member's so far, ticks come from the first member with the portfolio's
//! best values. When the observer asks to stop, or a member proves its result (optimal, infeasible,
//! unbounded), every member is stopped. The report returned is the member's with the best objective
//! (its nodes, times and trace are that member's own).

use crate::{
    BackendError, BackendKind, SolveEvent, SolveObserver, SolveOptions, SolveReport, SolveStatus,
};
use rccs_ir::{MilpModel, Sense};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// Messages from the members to the coordinating thread.
pub(crate) enum Message {
    /// A member's event; `Finished` is never sent (the report comes with `Done`). An `Incumbent`'s
    /// solution travels beside it (the event itself holds no borrow).
    Event(usize, SolveEvent<'static>, Option<Vec<f64>>),
    Done(usize, Result<SolveReport, BackendError>),
}

/// The observer each member solve runs with: it sends its events and obeys the shared stop flag.
pub(crate) struct MemberObserver<'a> {
    pub(crate) id: usize,
    pub(crate) tx: mpsc::Sender<Message>,
    pub(crate) stop: &'a AtomicBool,
}

impl SolveObserver for MemberObserver<'_> {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        // The same event without its borrow: the coordinator re-announces `Started` with the backend
        // name itself, and `Finished` is not forwarded (the report arrives with `Message::Done`).
        let mut solution = None;
        let owned = match *event {
            SolveEvent::Started { .. } => SolveEvent::Started { backend: "" },
            SolveEvent::Incumbent {
                time_s,
                objective,
                x,
            } => {
                solution = x.map(<[f64]>::to_vec);
                SolveEvent::Incumbent {
                    time_s,
                    objective,
                    x: None,
                }
            }
            SolveEvent::Bound { time_s, bound } => SolveEvent::Bound { time_s, bound },
            SolveEvent::Tick {
                time_s,
                incumbent,
                bound,
                gap,
                nodes,
            } => SolveEvent::Tick {
                time_s,
                incumbent,
                bound,
                gap,
                nodes,
            },
            SolveEvent::Finished { .. } => return,
        };
        // The coordinator outlives every member; a failed send only means it stopped listening.
        let _ = self.tx.send(Message::Event(self.id, owned, solution));
    }
    fn stop_requested(&mut self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// `a` is better than `b` under `sense`.
pub(crate) fn better(sense: Sense, a: f64, b: f64) -> bool {
    match sense {
        Sense::Minimize => a < b,
        Sense::Maximize => a > b,
    }
}

/// Solves `model` with `members` seeds side by side (see the module documentation).
///
/// `members = 1` is one ordinary solve on the calling thread. Errors: the first member error, if
/// no member returned a report.
///
/// ```
/// # #[cfg(feature = "highs")] {
/// use rccs_backends::portfolio::solve_portfolio;
/// use rccs_backends::{BackendKind, SolveOptions, SolveStatus};
/// use rccs_ir::{ModelBuilder, Sense, VarKind};
/// let mut b = ModelBuilder::new("tiny");
/// let f = b.family("f");
/// let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
/// let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
/// b.add_row("r", f, &[(x, 2.0), (y, 2.0)], 3.0, f64::INFINITY);
/// b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 1.5)], 0.0);
/// let model = b.build().unwrap();
/// let report = solve_portfolio(BackendKind::Highs, &model, &SolveOptions::default(), 2, &mut ())
///     .unwrap();
/// assert_eq!(report.status, SolveStatus::Optimal);
/// assert_eq!(report.objective, Some(2.0));
/// # }
/// ```
pub fn solve_portfolio(
    kind: BackendKind,
    model: &MilpModel,
    options: &SolveOptions,
    members: usize,
    observer: &mut dyn SolveObserver,
) -> Result<SolveReport, BackendError> {
    if members <= 1 {
        return kind.backend().solve(model, options, observer);
    }
    let sense = model.objective().sense;
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<Message>();
    let mut reports: Vec<Option<Result<SolveReport, BackendError>>> =
        (0..members).map(|_| None).collect();
    std::thread::scope(|scope| {
        for id in 0..members {
            let tx = tx.clone();
            let stop = &stop;
            let member_options = SolveOptions {
                seed: options.seed.wrapping_add(id as u64),
                threads: 1,
                ..options.clone()
            };
            scope.spawn(move || {
                let backend = kind.backend();
                let mut obs = MemberObserver {
                    id,
                    tx: tx.clone(),
                    stop,
                };
                let result = backend.solve(model, &member_options, &mut obs);
                let _ = tx.send(Message::Done(id, result));
            });
        }
        drop(tx);
        let mut best_incumbent: Option<f64> = None;
        let mut best_bound: Option<f64> = None;
        let mut done = 0;
        let mut started = false;
        while done < members {
            match rx.recv_timeout(Duration::from_millis(20)) {
                Ok(Message::Event(id, event, solution)) => match event {
                    SolveEvent::Started { .. } => {
                        if !started {
                            started = true;
                            observer.observe(&SolveEvent::Started {
                                backend: kind.as_str(),
                            });
                        }
                    }
                    SolveEvent::Incumbent {
                        time_s, objective, ..
                    } => {
                        if best_incumbent.is_none_or(|b| better(sense, objective, b)) {
                            best_incumbent = Some(objective);
                            observer.observe(&SolveEvent::Incumbent {
                                time_s,
                                objective,
                                x: solution.as_deref(),
                            });
                        }
                    }
                    SolveEvent::Bound { time_s, bound } => {
                        // Every member's bound is valid for the model: the best is the tightest.
                        if best_bound.is_none_or(|b| better(sense, b, bound)) {
                            best_bound = Some(bound);
                            observer.observe(&SolveEvent::Bound { time_s, bound });
                        }
                    }
                    SolveEvent::Tick {
                        time_s,
                        incumbent,
                        bound,
                        gap,
                        nodes,
                    } => {
                        if let Some(v) = incumbent {
                            if best_incumbent.is_none_or(|b| better(sense, v, b)) {
                                best_incumbent = Some(v);
                            }
                        }
                        if let Some(v) = bound {
                            if best_bound.is_none_or(|b| better(sense, b, v)) {
                                best_bound = Some(v);
                            }
                        }
                        if id == 0 {
                            let gap = match (best_incumbent, best_bound) {
                                (Some(_), Some(_)) => {
                                    crate::relative_gap(best_incumbent, best_bound)
                                }
                                _ => gap,
                            };
                            observer.observe(&SolveEvent::Tick {
                                time_s,
                                incumbent: best_incumbent,
                                bound: best_bound,
                                gap,
                                nodes,
                            });
                        }
                    }
                    // Never sent: a member's report arrives with `Message::Done`.
                    SolveEvent::Finished { .. } => {}
                },
                Ok(Message::Done(id, result)) => {
                    let proved = matches!(
                        &result,
                        Ok(r) if matches!(
                            r.status,
                            SolveStatus::Optimal | SolveStatus::Infeasible | SolveStatus::Unbounded
                        )
                    );
                    if proved {
                        stop.store(true, Ordering::Relaxed);
                    }
                    reports[id] = Some(result);
                    done += 1;
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {}
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
            if observer.stop_requested() {
                stop.store(true, Ordering::Relaxed);
            }
        }
    });
    choose(sense, reports)
}

/// The member report to return: a proof (optimal, infeasible, unbounded) first, then the best
/// objective, then the first member's; the first error if no member returned a report.
fn choose(
    sense: Sense,
    reports: Vec<Option<Result<SolveReport, BackendError>>>,
) -> Result<SolveReport, BackendError> {
    let mut first_error = None;
    let mut best: Option<SolveReport> = None;
    for result in reports.into_iter().flatten() {
        let report = match result {
            Ok(r) => r,
            Err(e) => {
                first_error.get_or_insert(e);
                continue;
            }
        };
        let rank = |r: &SolveReport| match r.status {
            SolveStatus::Optimal | SolveStatus::Infeasible | SolveStatus::Unbounded => 0,
            _ if r.objective.is_some() => 1,
            _ => 2,
        };
        let replace = match &best {
            None => true,
            Some(b) => {
                let (rr, rb) = (rank(&report), rank(b));
                rr < rb
                    || (rr == rb
                        && match (report.objective, b.objective) {
                            (Some(x), Some(y)) => better(sense, x, y),
                            _ => false,
                        })
            }
        };
        if replace {
            best = Some(report);
        }
    }
    match (best, first_error) {
        (Some(r), _) => Ok(r),
        (None, Some(e)) => Err(e),
        (None, None) => Err(BackendError::Solver {
            backend: "portfolio",
            message: "no member of the portfolio returned".to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn better_follows_the_sense() {
        assert!(better(Sense::Minimize, 1.0, 2.0));
        assert!(!better(Sense::Minimize, 2.0, 1.0));
        assert!(better(Sense::Maximize, 2.0, 1.0));
    }
}
