//! Live progress while solving: an updating line (indicatif) on a terminal, plain periodic log
//! lines when stdout is not a terminal, nothing with `--quiet`.
//!
//! [`Progress`] observes both the plan pipeline ([`PipelineObserver`]) and a bare solve
//! ([`SolveObserver`], used by `solve-mps`). It keeps the latest phase, incumbent, bound, gap and
//! node count; a background thread prints one log line every `interval` (so lines keep coming
//! even while a solver reports nothing), and the terminal spinner redraws itself.
//!
//! With an [`Interrupt`] ([`Progress::watch_interrupts`]) it is also where a first Ctrl-C shows:
//! the solve's observer asks the backend to stop, and the progress line says
//! `stopping… (Ctrl-C again to abort)` (with what the command waits for, when the backend cannot
//! stop a running solve).

use crate::interrupt::Interrupt;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rccs::backends::{relative_gap, SolveEvent, SolveObserver};
use rccs::ir::ModelStatistics;
use rccs::model::fmt::{opt_num, opt_pct};
use rccs::pipeline::PipelineObserver;
use std::io::IsTerminal;
use std::sync::mpsc::{self, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How progress is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProgressMode {
    /// Nothing (`--quiet`, or `--json` output).
    Quiet,
    /// An updating line on the terminal.
    Bar,
    /// Periodic plain lines (stdout is not a terminal).
    Log,
}

impl ProgressMode {
    /// `Quiet` if asked, otherwise `Bar` on a terminal and `Log` elsewhere.
    pub fn detect(quiet: bool) -> ProgressMode {
        if quiet {
            ProgressMode::Quiet
        } else if std::io::stdout().is_terminal() {
            ProgressMode::Bar
        } else {
            ProgressMode::Log
        }
    }
}

/// What the progress display knows.
#[derive(Debug, Clone, Default)]
struct State {
    phase: String,
    /// Best incumbent over every phase (the pipeline minimises).
    best: Option<f64>,
    /// Latest incumbent of the running solve.
    incumbent: Option<f64>,
    /// Latest bound of the running solve.
    bound: Option<f64>,
    nodes: Option<u64>,
    /// Whether incumbents of all phases compare (pipeline: minimisation).
    minimise_across_phases: bool,
    /// Set once an interrupt came: what the progress line says from then on.
    stopping: Option<String>,
}

impl State {
    fn shown_incumbent(&self) -> Option<f64> {
        if self.minimise_across_phases {
            match (self.best, self.incumbent) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            }
        } else {
            self.incumbent
        }
    }

    fn line(&self, elapsed_s: f64) -> String {
        let inc = self.shown_incumbent();
        let mut s = format!("{elapsed_s:7.1} s");
        if let Some(note) = &self.stopping {
            s.push_str(&format!("  {note}"));
        }
        if !self.phase.is_empty() {
            s.push_str(&format!("  phase {}", self.phase));
        }
        s.push_str(&format!(
            "  incumbent {}  bound {}  gap {}",
            opt_num(inc, 4),
            opt_num(self.bound, 4),
            opt_pct(relative_gap(inc, self.bound))
        ));
        if let Some(n) = self.nodes {
            s.push_str(&format!("  nodes {n}"));
        }
        s
    }

    fn message(&self) -> String {
        let inc = self.shown_incumbent();
        let mut s = String::new();
        if let Some(note) = &self.stopping {
            s.push_str(&format!("{note} | "));
        }
        if !self.phase.is_empty() {
            s.push_str(&format!("phase {} | ", self.phase));
        }
        s.push_str(&format!(
            "incumbent {} | bound {} | gap {}",
            opt_num(inc, 4),
            opt_num(self.bound, 4),
            opt_pct(relative_gap(inc, self.bound))
        ));
        if let Some(n) = self.nodes {
            s.push_str(&format!(" | nodes {n}"));
        }
        s
    }
}

/// The live progress display (see the [module docs](self)).
pub struct Progress {
    mode: ProgressMode,
    start: Instant,
    interval: Duration,
    state: Arc<Mutex<State>>,
    bar: Option<ProgressBar>,
    logger: Option<(Sender<()>, JoinHandle<()>)>,
    interrupt: Option<Interrupt>,
    /// The line an interrupt shows.
    stop_note: Option<String>,
}

/// Shows `note` once (the first caller wins) above the live line and in it from then on.
fn announce(state: &Mutex<State>, bar: Option<&ProgressBar>, start: Instant, note: &str) {
    let first = match state.lock() {
        Ok(mut s) if s.stopping.is_none() => {
            s.stopping = Some(note.to_string());
            true
        }
        _ => false,
    };
    if first {
        let line = format!("{:7.1} s  {note}", start.elapsed().as_secs_f64());
        match bar {
            Some(b) => b.println(line),
            None => println!("{line}"),
        }
    }
}

/// The line a first interrupt shows; `waiting` says what the command still waits for.
pub fn stopping_note(waiting: Option<&str>) -> String {
    match waiting {
        Some(w) => format!("stopping… (Ctrl-C again to abort): {w}"),
        None => "stopping… (Ctrl-C again to abort)".to_string(),
    }
}

impl Progress {
    /// Starts showing progress in `mode`; log lines come every `interval`.
    pub fn start(mode: ProgressMode, interval: Duration, minimise_across_phases: bool) -> Progress {
        let start = Instant::now();
        let state = Arc::new(Mutex::new(State {
            minimise_across_phases,
            ..State::default()
        }));
        let mut bar = None;
        if mode == ProgressMode::Bar {
            let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stdout());
            let style = ProgressStyle::with_template("{spinner} {elapsed_precise} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner());
            b.set_style(style);
            b.set_message("formulating");
            b.enable_steady_tick(Duration::from_millis(200));
            bar = Some(b);
        }
        let mut progress = Progress {
            mode,
            start,
            interval,
            state,
            bar,
            logger: None,
            interrupt: None,
            stop_note: None,
        };
        if mode == ProgressMode::Log {
            progress.spawn_watcher(None);
        }
        progress
    }

    /// Polls `interrupt` from now on: a first signal makes the progress line say `note` (see
    /// [`stopping_note`]) and [`PipelineObserver::stop_requested`] return `true`.
    pub fn watch_interrupts(&mut self, interrupt: Interrupt, note: String) {
        self.interrupt = Some(interrupt.clone());
        self.stop_note = Some(note.clone());
        if self.mode == ProgressMode::Quiet {
            return;
        }
        self.stop_watcher();
        self.spawn_watcher(Some((interrupt, note)));
    }

    /// The background thread: a log line every interval (log mode), and the stopping note as soon
    /// as an interrupt comes (both modes).
    fn spawn_watcher(&mut self, interrupt: Option<(Interrupt, String)>) {
        let (tx, rx) = mpsc::channel::<()>();
        let shared = Arc::clone(&self.state);
        let (mode, start, interval) = (self.mode, self.start, self.interval);
        let bar = self.bar.clone();
        let poll = interval.min(Duration::from_millis(100));
        let handle = std::thread::spawn(move || {
            let mut last_line = Instant::now();
            loop {
                match rx.recv_timeout(poll) {
                    Err(RecvTimeoutError::Timeout) => {}
                    _ => return,
                }
                if let Some((i, note)) = &interrupt {
                    if i.requested() {
                        announce(&shared, bar.as_ref(), start, note);
                    }
                }
                match (&bar, mode) {
                    (Some(b), _) => {
                        if let Ok(s) = shared.lock() {
                            b.set_message(s.message());
                        }
                    }
                    (None, ProgressMode::Log) if last_line.elapsed() >= interval => {
                        last_line = Instant::now();
                        let line = match shared.lock() {
                            Ok(s) => s.line(start.elapsed().as_secs_f64()),
                            Err(_) => return,
                        };
                        println!("{line}");
                    }
                    _ => {}
                }
            }
        });
        self.logger = Some((tx, handle));
    }

    fn stop_watcher(&mut self) {
        if let Some((tx, handle)) = self.logger.take() {
            drop(tx);
            let _ = handle.join();
        }
    }

    /// Whether an interrupt asked the solve to stop (announced on the progress line the first
    /// time, if the watcher has not yet).
    pub fn interrupted(&self) -> bool {
        let interrupted = self.interrupt.as_ref().is_some_and(Interrupt::requested);
        if interrupted && self.mode != ProgressMode::Quiet {
            if let Some(note) = &self.stop_note {
                announce(&self.state, self.bar.as_ref(), self.start, note);
            }
        }
        interrupted
    }

    fn update(&self, f: impl FnOnce(&mut State)) {
        let message = match self.state.lock() {
            Ok(mut s) => {
                f(&mut s);
                s.message()
            }
            Err(_) => return,
        };
        if let Some(b) = &self.bar {
            b.set_message(message);
        }
    }

    /// Prints a line above the live display (or plainly in log mode; nothing when quiet).
    fn note(&self, text: &str) {
        match self.mode {
            ProgressMode::Quiet => {}
            ProgressMode::Bar => {
                if let Some(b) = &self.bar {
                    b.println(text);
                }
            }
            ProgressMode::Log => println!("{text}"),
        }
    }

    fn on_event(&self, event: &SolveEvent<'_>) {
        match *event {
            SolveEvent::Incumbent { objective, .. } => self.update(|s| {
                s.incumbent = Some(objective);
            }),
            SolveEvent::Bound { bound, .. } => self.update(|s| s.bound = Some(bound)),
            SolveEvent::Tick {
                incumbent,
                bound,
                nodes,
                ..
            } => self.update(|s| {
                if incumbent.is_some() {
                    s.incumbent = incumbent;
                }
                if bound.is_some() {
                    s.bound = bound;
                }
                if nodes.is_some() {
                    s.nodes = nodes;
                }
            }),
            SolveEvent::Finished { report } => self.update(|s| {
                if report.objective.is_some() {
                    s.incumbent = report.objective;
                }
                if report.bound.is_some() {
                    s.bound = report.bound;
                }
                if report.nodes.is_some() {
                    s.nodes = report.nodes;
                }
            }),
            SolveEvent::Started { .. } => {}
        }
    }

    /// Announces a phase (or a bare solve) and its model size.
    pub fn begin_phase(&self, phase: &str, statistics: &ModelStatistics) {
        let t = &statistics.total;
        self.note(&format!(
            "{:7.1} s  phase {phase}: {} variables ({} binary, {} integer), {} rows, {} nonzeros",
            self.start.elapsed().as_secs_f64(),
            t.continuous + t.integer + t.binary,
            t.binary,
            t.integer,
            t.rows,
            t.nonzeros
        ));
        self.update(|s| {
            if s.minimise_across_phases {
                s.best = s.shown_incumbent();
            }
            s.phase = phase.to_string();
            s.incumbent = None;
            s.bound = None;
            s.nodes = None;
        });
    }

    /// Stops the display (clears the live line, stops the log thread).
    pub fn finish(&mut self) {
        self.stop_watcher();
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

impl PipelineObserver for Progress {
    fn phase_started(&mut self, phase: &str, statistics: &ModelStatistics) {
        self.begin_phase(phase, statistics);
    }

    fn event(&mut self, _phase: &str, _offset_s: f64, event: &SolveEvent<'_>) {
        self.on_event(event);
    }

    fn plan_verified(&mut self, phase: &str, time_s: f64, objective: f64) {
        self.note(&format!(
            "{time_s:7.1} s  phase {phase}: plan {} verified",
            opt_num(Some(objective), 6)
        ));
    }

    fn stop_requested(&mut self) -> bool {
        self.interrupted()
    }
}

impl SolveObserver for Progress {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        self.on_event(event);
    }

    fn stop_requested(&mut self) -> bool {
        self.interrupted()
    }
}
