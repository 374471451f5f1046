//! `rccs-bench`: runs solver-comparison experiments and writes results, summary and charts (the
//! command line of the `rccs-bench` library; package `rccs-bench-cli`).
//!
//! ```text
//! rccs-bench run [EXPERIMENT.toml] [--out DIR]   # default: benches/experiments/default.toml → bench-out/<name>/
//! rccs-bench list [EXPERIMENT.toml]              # validate and print the runs, no solving
//! rccs-bench report RESULTS.json [--out DIR]      # re-write summary.md, results.csv and charts from results.json
//! rccs-bench run EXPERIMENT.toml --shard K/N --out DIR   # only the runs with id mod N = K − 1
//! rccs-bench merge DIR... --out DIR                # shards' results → one results.json, summary, charts
//! ```
//!
//! Sweeps over several machines or processes (Slurm job arrays, GNU parallel): `docs/sweeps.md`.
//!
//! `run` clears the outputs of an earlier experiment in its directory first (results.json, .csv,
//! summary.md, charts/, plans/, the checkpoint), and writes every file atomically. The first
//! Ctrl-C (SIGINT, SIGTERM) stops the running run as its time limit would and starts no other:
//! results.json then holds every finished run, the cut one (stop reason `interrupted`) and the
//! ids of those not run (`not_run`), and the command exits 130; `run --resume` continues it in
//! the same directory, keeping the finished runs. A second Ctrl-C exits at once (130; the
//! checkpoint results.partial.json keeps the finished runs' records).
//!
//! Exit codes: 0 all runs done, 1 an error (a bad experiment, a failed run, unwritable output),
//! 130 interrupted.

use rccs_cli_support::interrupt;
mod progress;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use interrupt::Interrupt;
use progress::{ProgressMode, ProgressObserver};
use rccs_bench::experiment::strategy_name;
use rccs_bench::output::charts::safe_name;
use rccs_bench::shard::{self, Part, Shard, ShardManifest};
use rccs_bench::{
    output, CheckpointObserver, Executor, Experiment, ExperimentPlan, Observe, ObserverMode,
};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

/// Solver comparisons for rccs: experiments of scenarios × backends × formulations × pipeline
/// variants × repetitions.
#[derive(Debug, Parser)]
#[command(
    name = "rccs-bench",
    version,
    about,
    after_help = "Exit codes: 0 done, 1 error (bad experiment, failed run, unwritable output), \
130 interrupted (Ctrl-C, SIGTERM). The first Ctrl-C stops the running run and keeps every \
finished one in results.json; `run --resume` continues it; a second Ctrl-C exits at once."
)]
struct Cli {
    /// Show the libraries' log on stderr: -v info, -vv debug, -vvv trace (warnings always).
    /// `RUST_LOG` overrides it.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run an experiment and write results.json, results.csv, summary.md, charts/ and plans/
    /// (clearing an earlier experiment's outputs there first, unless --resume).
    Run {
        /// The experiment file (TOML); default: the workspace's benches/experiments/default.toml.
        #[arg(value_name = "EXPERIMENT.toml")]
        experiment: Option<PathBuf>,
        /// Output directory (default bench-out/<experiment name>/).
        #[arg(long, short = 'o', value_name = "DIR")]
        out: Option<PathBuf>,
        /// No progress display (the final file list is still printed).
        #[arg(long, short = 'q')]
        quiet: bool,
        /// Seconds between progress lines when stdout is not a terminal.
        #[arg(long, value_name = "S", default_value_t = 10.0)]
        progress_interval: f64,
        /// Continue an interrupted experiment in its output directory: keep the runs its
        /// results.json holds as finished, run the cut one and those not run.
        #[arg(long)]
        resume: bool,
        /// Run shard K of N only: the runs whose id mod N is K − 1 (K from 1); writes shard.json
        /// beside results.json for `rccs-bench merge`.
        #[arg(long, value_name = "K/N")]
        shard: Option<Shard>,
    },
    /// Merge the output directories of an experiment's shards (or of runs of disjoint ids) into
    /// one results.json, results.csv, summary.md, charts/ and plans/.
    Merge {
        /// The shards' output directories (each with results.json and shard.json).
        #[arg(value_name = "DIR", required = true, num_args = 1..)]
        dirs: Vec<PathBuf>,
        /// Output directory of the merged results.
        #[arg(long, short = 'o', value_name = "DIR")]
        out: PathBuf,
    },
    /// Validate an experiment and list its runs without solving.
    List {
        /// The experiment file (TOML); default: the workspace's benches/experiments/default.toml.
        #[arg(value_name = "EXPERIMENT.toml")]
        experiment: Option<PathBuf>,
    },
    /// Re-write summary.md, results.csv, results.json and charts/ from a results.json (for
    /// instance after a change of the summary's layout), without solving; plans/ is kept.
    Report {
        /// The results.json of an earlier run, or the directory that holds it.
        #[arg(value_name = "RESULTS.json")]
        results: PathBuf,
        /// Output directory (default: the directory of RESULTS.json).
        #[arg(long, short = 'o', value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

fn load(path: Option<PathBuf>) -> Result<ExperimentPlan> {
    let path = path.unwrap_or_else(|| {
        let p = PathBuf::from(rccs_bench::DEFAULT_EXPERIMENT);
        p.canonicalize().unwrap_or(p)
    });
    Experiment::load(&path).with_context(|| format!("cannot use experiment {}", path.display()))
}

/// Writes every output of `results` into `dir` and says what it wrote.
fn write(results: &mut rccs_bench::Results, dir: &Path) -> Result<()> {
    let written = output::write_outputs(results, dir)
        .with_context(|| format!("cannot write the results into {}", dir.display()))?;
    println!(
        "wrote {} files into {}: results.json, results.csv, summary.md, {} charts, {} plans",
        written.files.len(),
        dir.display(),
        written.charts.len(),
        results.plans.iter().flatten().count()
    );
    Ok(())
}

/// Stops the experiment at the first signal and says so.
struct StopOnSignal {
    interrupt: Interrupt,
    announced: bool,
}

impl Observe for StopOnSignal {
    fn stop_requested(&mut self) -> bool {
        let stop = self.interrupt.requested();
        if stop && !self.announced {
            self.announced = true;
            println!(
                "stopping… (Ctrl-C again to abort): the running run ends as at its time limit, no other starts"
            );
        }
        stop
    }
}

/// The exit status of an interrupted experiment (128 + SIGINT).
const INTERRUPTED: u8 = interrupt::INTERRUPTED_EXIT;

fn main() -> ExitCode {
    // `rccs-bench list … | head`: a print to the closed stdout exits quietly with 141, as a
    // command killed by SIGPIPE; every other panic keeps std's report.
    let report = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if rccs_cli_support::is_broken_pipe(&rccs_cli_support::panic_message(info)) {
            std::process::exit(rccs_cli_support::BROKEN_PIPE_EXIT);
        }
        report(info)
    }));
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("Error: {e:?}");
            ExitCode::FAILURE
        }
    }
}

/// Prints the points of `[[generated]]` groups the generator refused (left out).
fn print_refused(plan: &ExperimentPlan) {
    if !plan.refused_points.is_empty() {
        println!(
            "{} generated point(s) refused by the generator, left out:",
            plan.refused_points.len()
        );
        for p in &plan.refused_points {
            println!("  {p}");
        }
    }
}

fn run() -> Result<ExitCode> {
    let cli = Cli::parse();
    rccs_cli_support::init_logging(cli.verbose);
    match cli.command {
        Command::Merge { dirs, out } => {
            if dirs.iter().any(|d| d == &out) {
                anyhow::bail!(
                    "--out {} is one of the shards: merge into another directory",
                    out.display()
                );
            }
            let parts = dirs
                .iter()
                .map(|d| Part::read(d))
                .collect::<Result<Vec<_>, _>>()?;
            let mut merged = shard::merge(parts)?;
            let stale = out.join(shard::MANIFEST_FILE);
            if stale.is_file() {
                std::fs::remove_file(&stale)
                    .with_context(|| format!("cannot remove {}", stale.display()))?;
            }
            write(&mut merged, &out)?;
        }
        Command::Report { results, out } => {
            // The plans are not part of results.json: they are read back from the files it lists
            // (writing the outputs replaces plans/).
            let results = if results.is_dir() {
                results.join("results.json")
            } else {
                results
            };
            let mut parsed = output::read_results(&results)?;
            let dir = out.unwrap_or_else(|| {
                results
                    .parent()
                    .map_or_else(|| PathBuf::from("."), PathBuf::from)
            });
            write(&mut parsed, &dir)?;
        }
        Command::List { experiment } => {
            let plan = load(experiment)?;
            print_refused(&plan);
            for r in &plan.runs {
                println!(
                    "{:>4}  group {:<2} rep {:<2} {:<22} {:<8} {:<7} {:<12} {:>6} s",
                    r.id,
                    r.group,
                    r.repetition,
                    r.scenario,
                    r.backend,
                    strategy_name(r.variant),
                    r.formulation,
                    r.time_limit_s
                );
            }
            println!(
                "{} runs; time limits sum to {:.0} s ({:.1} min), the most the solvers can take",
                plan.runs.len(),
                plan.total_time_limit().as_secs_f64(),
                plan.total_time_limit().as_secs_f64() / 60.0
            );
        }
        Command::Run {
            experiment,
            out,
            quiet,
            progress_interval,
            resume,
            shard,
        } => {
            let mut plan = load(experiment)?;
            print_refused(&plan);
            let total_runs = plan.runs.len();
            if let Some(s) = shard {
                plan = plan.shard(s);
            }
            let manifest = shard.map(|s| ShardManifest::new(s, &plan, total_runs));
            if !(progress_interval.is_finite() && progress_interval > 0.0) {
                anyhow::bail!(
                    "--progress-interval must be a positive number of seconds, got {progress_interval}"
                );
            }
            let dir = out.unwrap_or_else(|| {
                PathBuf::from("bench-out").join(safe_name(&plan.experiment.name))
            });
            let previous_path = dir.join("results.json");
            let previous = if resume {
                if !previous_path.is_file() {
                    anyhow::bail!(
                        "nothing to resume: {} does not exist (an experiment killed before it wrote its results leaves only {}, which holds no plans); run it without --resume",
                        previous_path.display(),
                        output::CHECKPOINT_FILE
                    );
                }
                Some(output::read_results(&previous_path)?)
            } else {
                // Fail before solving if the results could not be written.
                output::prepare_dir(&dir)
                    .with_context(|| format!("cannot use output directory {}", dir.display()))?;
                let stale = dir.join(shard::MANIFEST_FILE);
                if stale.is_file() {
                    std::fs::remove_file(&stale)
                        .with_context(|| format!("cannot remove {}", stale.display()))?;
                }
                None
            };
            let checkpoint = dir.join(output::CHECKPOINT_FILE);
            let interrupt = Interrupt::install(quiet).map_err(anyhow::Error::msg)?;
            let mut executor = Executor::new(plan);
            if let Some(previous) = previous {
                executor = executor
                    .resume(previous)
                    .with_context(|| format!("cannot resume {}", previous_path.display()))?;
                println!(
                    "resuming {}: {} of {} runs are kept from the interrupted execution",
                    dir.display(),
                    executor.kept_runs(),
                    executor.plan().runs.len()
                );
            }
            let mut executor = executor
                .add_observer(
                    StopOnSignal {
                        interrupt: interrupt.clone(),
                        announced: false,
                    },
                    ObserverMode::Always,
                )
                .add_observer(CheckpointObserver::new(&checkpoint), ObserverMode::Always);
            if !quiet {
                executor = executor.add_observer(
                    ProgressObserver::new(
                        ProgressMode::detect(),
                        Duration::from_secs_f64(progress_interval),
                    ),
                    ObserverMode::Always,
                );
            }
            let mut results = executor.run();
            write(&mut results, &dir)?;
            if let Some(m) = &manifest {
                let path = m.write(&dir)?;
                println!(
                    "shard {} of experiment '{}': {} of its {} runs; {} written",
                    m.shard,
                    m.experiment,
                    m.run_ids.len(),
                    m.total_runs,
                    path.display()
                );
            }
            if !results.is_complete() {
                println!(
                    "interrupted: {} run(s) finished, cut: {:?}, not run: {}; continue with `rccs-bench run {} --out {} --resume`",
                    results.runs.iter().filter(|r| !r.interrupted()).count(),
                    results.cut_runs(),
                    results.not_run.len(),
                    results.experiment_origin,
                    dir.display()
                );
                return Ok(ExitCode::from(INTERRUPTED));
            }
            let failed = results.runs.iter().filter(|r| r.error.is_some()).count();
            if failed > 0 {
                anyhow::bail!("{failed} run(s) failed; see summary.md");
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}
