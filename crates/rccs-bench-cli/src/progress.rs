//! The progress display of `rccs-bench run`: an indicatif bar (which run, elapsed, incumbent,
//! gap) on a terminal, plain lines when stdout is not a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rccs::model::fmt::{opt_num, opt_pct};
use rccs_bench::{ExperimentPlan, Observe, Results, RunProgress, RunRecord, RunSpec};
use std::io::IsTerminal;
use std::sync::mpsc::{self, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How [`ProgressObserver`] shows progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProgressMode {
    /// An updating indicatif bar on the terminal.
    Bar,
    /// Plain lines (stdout is not a terminal): one per run start and end, and one every interval.
    Lines,
}

impl ProgressMode {
    /// `Bar` when stdout is a terminal, `Lines` otherwise.
    pub fn detect() -> ProgressMode {
        if std::io::stdout().is_terminal() {
            ProgressMode::Bar
        } else {
            ProgressMode::Lines
        }
    }
}

/// What the display knows about the running run.
#[derive(Debug, Clone, Default)]
struct LiveState {
    /// `[i/n] scenario backend variant formulation #rep`, empty between runs.
    head: String,
    started: Option<Instant>,
    phase: String,
    incumbent: Option<f64>,
    gap: Option<f64>,
}

impl LiveState {
    fn line(&self) -> Option<String> {
        let started = self.started?;
        Some(format!(
            "{} | {:.1} s | phase {} | incumbent {} | gap {}",
            self.head,
            started.elapsed().as_secs_f64(),
            if self.phase.is_empty() {
                "—"
            } else {
                &self.phase
            },
            opt_num(self.incumbent, 4),
            opt_pct(self.gap)
        ))
    }
}

/// Shows which run is going, its elapsed time, incumbent and gap: an indicatif bar redrawn by a
/// background thread on a terminal, or a plain line every `interval` (also while a solver reports
/// nothing), plus one line per finished run.
pub struct ProgressObserver {
    mode: ProgressMode,
    interval: Duration,
    state: Arc<Mutex<LiveState>>,
    bar: Option<ProgressBar>,
    heartbeat: Option<(Sender<()>, JoinHandle<()>)>,
    position: usize,
    total: usize,
}

impl ProgressObserver {
    /// A display in `mode`; in [`ProgressMode::Lines`] a progress line comes every `interval`.
    pub fn new(mode: ProgressMode, interval: Duration) -> ProgressObserver {
        ProgressObserver {
            mode,
            interval,
            state: Arc::new(Mutex::new(LiveState::default())),
            bar: None,
            heartbeat: None,
            position: 0,
            total: 0,
        }
    }

    fn print(&self, line: &str) {
        match &self.bar {
            Some(b) => b.println(line),
            None => println!("{line}"),
        }
    }

    fn update(&self, f: impl FnOnce(&mut LiveState)) {
        if let Ok(mut s) = self.state.lock() {
            f(&mut s);
        }
    }

    fn start_heartbeat(&mut self) {
        let (tx, rx) = mpsc::channel::<()>();
        let state = Arc::clone(&self.state);
        let bar = self.bar.clone();
        let period = if bar.is_some() {
            Duration::from_millis(500)
        } else {
            self.interval
        };
        let handle = std::thread::spawn(move || loop {
            match rx.recv_timeout(period) {
                Err(RecvTimeoutError::Timeout) => {
                    let line = match state.lock() {
                        Ok(s) => s.line(),
                        Err(_) => return,
                    };
                    if let Some(line) = line {
                        match &bar {
                            Some(b) => b.set_message(line),
                            None => println!("{line}"),
                        }
                    }
                }
                _ => return,
            }
        });
        self.heartbeat = Some((tx, handle));
    }

    fn stop_heartbeat(&mut self) {
        if let Some((tx, handle)) = self.heartbeat.take() {
            let _ = tx.send(());
            let _ = handle.join();
        }
    }
}

impl Drop for ProgressObserver {
    fn drop(&mut self) {
        self.stop_heartbeat();
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

impl Observe for ProgressObserver {
    fn observe_init(&mut self, plan: &ExperimentPlan) {
        self.total = plan.runs.len();
        let line = format!(
            "experiment {}: {} runs, {} scenarios, backends {}; time limits sum to {:.0} s",
            plan.experiment.name,
            plan.runs.len(),
            plan.scenarios.len(),
            plan.backends()
                .iter()
                .map(|k| k.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            plan.total_time_limit().as_secs_f64()
        );
        if self.mode == ProgressMode::Bar {
            let bar = ProgressBar::with_draw_target(
                Some(self.total as u64),
                ProgressDrawTarget::stdout(),
            );
            let style = ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {pos}/{len} {wide_msg}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar());
            bar.set_style(style);
            bar.enable_steady_tick(Duration::from_millis(250));
            self.bar = Some(bar);
        }
        self.print(&line);
        self.start_heartbeat();
    }

    fn observe_run_start(&mut self, run: &RunSpec, total: usize) {
        self.position = run.id + 1;
        self.total = total;
        // The bar shows the count itself.
        let head = if self.bar.is_some() {
            run.label()
        } else {
            format!("[{}/{}] {}", self.position, total, run.label())
        };
        self.update(|s| {
            *s = LiveState {
                head: head.clone(),
                started: Some(Instant::now()),
                ..LiveState::default()
            }
        });
        match &self.bar {
            Some(b) => {
                b.set_position(run.id as u64);
                b.set_message(format!("{head} | starting"));
            }
            None => println!("{head} (limit {} s): started", run.time_limit_s),
        }
    }

    fn observe_progress(&mut self, _run: &RunSpec, p: &RunProgress) {
        self.update(|s| {
            s.phase.clone_from(&p.phase);
            s.incumbent = p.incumbent;
            s.gap = p.gap;
        });
        if let (Some(b), Ok(s)) = (&self.bar, self.state.lock()) {
            if let Some(line) = s.line() {
                b.set_message(line);
            }
        }
    }

    fn observe_run_end(&mut self, run: &RunSpec, r: &RunRecord) {
        self.update(|s| s.started = None);
        let line = format!(
            "[{}/{}] {}: {} in {} s, objective {}, gap {}, first verified plan {}{}",
            self.position,
            self.total,
            run.label(),
            r.status().map_or("error", |s| s.as_str()),
            opt_num(r.time_s(), 1),
            opt_num(r.objective(), 4),
            opt_pct(r.gap()),
            r.time_to_first_verified_s()
                .map_or("none".into(), |t| format!("at {t:.2} s")),
            r.error
                .as_deref()
                .map(|e| format!(" — error: {e}"))
                .unwrap_or_default()
        );
        self.print(&line);
        if let Some(b) = &self.bar {
            b.set_position(self.position as u64);
        }
    }

    fn observe_run_kept(&mut self, run: &RunSpec, r: &RunRecord) {
        self.print(&format!(
            "[{}/{}] {}: {} (kept from the interrupted execution)",
            run.id + 1,
            self.total,
            run.label(),
            r.status().map_or("error", |s| s.as_str())
        ));
        if let Some(b) = &self.bar {
            b.set_position(run.id as u64 + 1);
        }
    }

    fn observe_final(&mut self, results: &Results) {
        self.stop_heartbeat();
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
        println!(
            "{} runs in {:.0} s",
            results.runs.len(),
            results.environment.wall_s
        );
    }
}
