//! Live progress while solving: an updating line (indicatif) on a terminal, plain periodic log
//! lines when stdout is not a terminal, nothing with `--quiet`.
//!
//! [`Progress`] observes both the plan pipeline ([`PipelineObserver`]) and a bare solve
//! ([`SolveObserver`], used by `solve-mps`). It keeps the latest phase, incumbent, bound, gap and
//! node count; a background thread prints one log line every `interval` (so lines keep coming
//! even while a solver reports nothing), and the terminal spinner redraws itself.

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
    state: Arc<Mutex<State>>,
    bar: Option<ProgressBar>,
    logger: Option<(Sender<()>, JoinHandle<()>)>,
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
        let mut logger = None;
        match mode {
            ProgressMode::Quiet => {}
            ProgressMode::Bar => {
                let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stdout());
                let style = ProgressStyle::with_template("{spinner} {elapsed_precise} {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner());
                b.set_style(style);
                b.set_message("formulating");
                b.enable_steady_tick(Duration::from_millis(200));
                bar = Some(b);
            }
            ProgressMode::Log => {
                let (tx, rx) = mpsc::channel::<()>();
                let shared = Arc::clone(&state);
                let handle = std::thread::spawn(move || loop {
                    match rx.recv_timeout(interval) {
                        Err(RecvTimeoutError::Timeout) => {
                            let line = match shared.lock() {
                                Ok(s) => s.line(start.elapsed().as_secs_f64()),
                                Err(_) => return,
                            };
                            println!("{line}");
                        }
                        _ => return,
                    }
                });
                logger = Some((tx, handle));
            }
        }
        Progress {
            mode,
            start,
            state,
            bar,
            logger,
        }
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
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
        if let Some((tx, handle)) = self.logger.take() {
            drop(tx);
            let _ = handle.join();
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
}

impl SolveObserver for Progress {
    fn observe(&mut self, event: &SolveEvent<'_>) {
        self.on_event(event);
    }
}
