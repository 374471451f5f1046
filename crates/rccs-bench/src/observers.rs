//! Observers of an experiment, in the shape of argmin's `core::observers`: an [`Observe`] trait with
//! no-op defaults, an [`ObserverMode`] per observer, and the [`Observers`] container the
//! [`Executor`](crate::Executor) calls.
//!
//! [`CheckpointObserver`] keeps the finished runs in a file while the experiment runs. The
//! progress display of the `rccs-bench` binary (package `rccs-bench-cli`) is an observer too.

use crate::experiment::{ExperimentPlan, RunSpec};
use crate::record::{Results, RunRecord};
use std::path::PathBuf;

/// Progress of the running run, as the executor sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunProgress {
    /// The pipeline phase (`fixed-chain`, `full`).
    pub phase: String,
    /// Seconds since the run started.
    pub elapsed_s: f64,
    /// Best incumbent so far (any phase).
    pub incumbent: Option<f64>,
    /// Latest bound of the full model.
    pub bound: Option<f64>,
    /// Their relative gap.
    pub gap: Option<f64>,
    /// Nodes of the running phase, where known.
    pub nodes: Option<u64>,
    /// Whether this event brought a better incumbent.
    pub new_best: bool,
    /// Index of this progress event within the run (0, 1, 2, ...).
    pub index: u64,
}

/// Receives the events of an experiment. Every method has a no-op default.
pub trait Observe {
    /// Before the first run, with the expanded experiment.
    fn observe_init(&mut self, plan: &ExperimentPlan) {
        let _ = plan;
    }
    /// A run starts (`total` runs in the experiment).
    fn observe_run_start(&mut self, run: &RunSpec, total: usize) {
        let _ = (run, total);
    }
    /// Progress of the running run (filtered by the observer's [`ObserverMode`]).
    fn observe_progress(&mut self, run: &RunSpec, progress: &RunProgress) {
        let _ = (run, progress);
    }
    /// A run ended with this record.
    fn observe_run_end(&mut self, run: &RunSpec, record: &RunRecord) {
        let _ = (run, record);
    }
    /// A run finished by an earlier, interrupted execution of the experiment is kept as it was
    /// ([`Executor::resume`](crate::Executor::resume)), not run again.
    fn observe_run_kept(&mut self, run: &RunSpec, record: &RunRecord) {
        let _ = (run, record);
    }
    /// Polled while a run solves and between runs; `true` stops the running run (as its time
    /// limit would) and starts no other: the experiment ends interrupted.
    fn stop_requested(&mut self) -> bool {
        false
    }
    /// After the last run.
    fn observe_final(&mut self, results: &Results) {
        let _ = results;
    }
}

/// The observer that does nothing.
impl Observe for () {}

/// When an observer sees progress events (run starts and ends, init and final always reach it,
/// except with [`ObserverMode::Never`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ObserverMode {
    /// Never call the observer.
    Never,
    /// Every progress event.
    #[default]
    Always,
    /// Every n-th progress event of a run (the first, the (n+1)-th, ...).
    Every(u64),
    /// Only events that bring a better incumbent.
    NewBest,
}

impl ObserverMode {
    fn wants(self, progress: &RunProgress) -> bool {
        match self {
            ObserverMode::Never => false,
            ObserverMode::Always => true,
            ObserverMode::Every(n) => n > 0 && progress.index.is_multiple_of(n),
            ObserverMode::NewBest => progress.new_best,
        }
    }
}

/// A list of observers with their modes; itself an [`Observe`].
#[derive(Default)]
pub struct Observers {
    observers: Vec<(Box<dyn Observe>, ObserverMode)>,
}

impl Observers {
    /// No observers.
    pub fn new() -> Observers {
        Observers::default()
    }

    /// Adds an observer with its mode.
    pub fn push<O: Observe + 'static>(&mut self, observer: O, mode: ObserverMode) -> &mut Self {
        self.observers.push((Box::new(observer), mode));
        self
    }

    /// Whether there is no observer.
    pub fn is_empty(&self) -> bool {
        self.observers.is_empty()
    }
}

impl Observe for Observers {
    fn observe_init(&mut self, plan: &ExperimentPlan) {
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                o.observe_init(plan);
            }
        }
    }
    fn observe_run_start(&mut self, run: &RunSpec, total: usize) {
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                o.observe_run_start(run, total);
            }
        }
    }
    fn observe_progress(&mut self, run: &RunSpec, progress: &RunProgress) {
        for (o, m) in &mut self.observers {
            if m.wants(progress) {
                o.observe_progress(run, progress);
            }
        }
    }
    fn observe_run_end(&mut self, run: &RunSpec, record: &RunRecord) {
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                o.observe_run_end(run, record);
            }
        }
    }
    fn observe_run_kept(&mut self, run: &RunSpec, record: &RunRecord) {
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                o.observe_run_kept(run, record);
            }
        }
    }
    fn observe_final(&mut self, results: &Results) {
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                o.observe_final(results);
            }
        }
    }
    /// Whether any observer asks to stop (every one is polled, so each sees the request).
    fn stop_requested(&mut self) -> bool {
        let mut stop = false;
        for (o, m) in &mut self.observers {
            if *m != ObserverMode::Never {
                stop |= o.stop_requested();
            }
        }
        stop
    }
}

/// Writes the records finished so far to a JSON file after every run (`results.partial.json` in
/// the binary; atomically, so a kill never leaves it truncated), so that an experiment killed
/// before it could write its results keeps the records of its finished runs. Write errors are
/// logged once (`log::warn!`); they do not stop the experiment.
pub struct CheckpointObserver {
    path: PathBuf,
    records: Vec<RunRecord>,
    warned: bool,
}

impl CheckpointObserver {
    /// Checkpoints into `path`.
    pub fn new(path: impl Into<PathBuf>) -> CheckpointObserver {
        CheckpointObserver {
            path: path.into(),
            records: Vec::new(),
            warned: false,
        }
    }
}

impl CheckpointObserver {
    fn write(&mut self) {
        let written = serde_json::to_string_pretty(&self.records)
            .map_err(|e| e.to_string())
            .and_then(|text| {
                rccs::files::write_atomic(&self.path, text.as_bytes()).map_err(|e| e.to_string())
            });
        if let Err(e) = written {
            if !self.warned {
                log::warn!("cannot write checkpoint {}: {e}", self.path.display());
                self.warned = true;
            }
        }
    }
}

impl Observe for CheckpointObserver {
    fn observe_run_end(&mut self, _run: &RunSpec, record: &RunRecord) {
        self.records.push(record.clone());
        self.write();
    }
    fn observe_run_kept(&mut self, _run: &RunSpec, record: &RunRecord) {
        self.records.push(record.clone());
        self.write();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn progress(index: u64, new_best: bool) -> RunProgress {
        RunProgress {
            phase: "full".into(),
            elapsed_s: 0.0,
            incumbent: None,
            bound: None,
            gap: None,
            nodes: None,
            new_best,
            index,
        }
    }

    #[test]
    fn modes_filter_progress() {
        assert!(!ObserverMode::Never.wants(&progress(0, true)));
        assert!(ObserverMode::Always.wants(&progress(5, false)));
        assert!(ObserverMode::Every(3).wants(&progress(3, false)));
        assert!(!ObserverMode::Every(3).wants(&progress(4, false)));
        assert!(!ObserverMode::Every(0).wants(&progress(0, false)));
        assert!(ObserverMode::NewBest.wants(&progress(7, true)));
        assert!(!ObserverMode::NewBest.wants(&progress(7, false)));
    }
}
