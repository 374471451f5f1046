//! `rccs-bench`: runs solver-comparison experiments and writes results, summary and charts (the
//! command line of the `rccs-bench` library; package `rccs-bench-cli`).
//!
//! ```text
//! rccs-bench run [EXPERIMENT.toml] [--out DIR]   # default: benches/experiments/default.toml → bench-out/<name>/
//! rccs-bench list [EXPERIMENT.toml]              # validate and print the runs, no solving
//! rccs-bench report RESULTS.json [--out DIR]      # re-write summary.md, results.csv and charts from results.json
//! ```

mod progress;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use progress::{ProgressMode, ProgressObserver};
use rccs_bench::experiment::strategy_name;
use rccs_bench::output::charts::safe_name;
use rccs_bench::{output, CheckpointObserver, Executor, Experiment, ExperimentPlan, ObserverMode};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Solver comparisons for rccs: experiments of scenarios × backends × formulations × pipeline
/// variants × repetitions.
#[derive(Debug, Parser)]
#[command(name = "rccs-bench", version, about)]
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
    /// Run an experiment and write results.json, results.csv, summary.md, charts/ and plans/.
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
        /// The results.json of an earlier run.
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

/// Routes the `log` records of the libraries (a checkpoint that cannot be written, the solvers'
/// statistics) to stderr: warnings by default, more with `-v`, or what `RUST_LOG` says.
fn init_logging(verbose: u8) {
    let level = match verbose {
        0 => "warn",
        1 => "info",
        2 => "debug",
        _ => "trace",
    };
    let env = env_logger::Env::default().default_filter_or(level);
    // main runs once, so this is the only initialisation; ignore the error all the same.
    let _ = env_logger::Builder::from_env(env)
        .format_timestamp_millis()
        .try_init();
}

fn main() -> Result<()> {
    let cli = Cli::parse();
    init_logging(cli.verbose);
    match cli.command {
        Command::Report { results, out } => {
            // The plans are not part of results.json: they are read back from the files it lists
            // (writing the outputs replaces plans/).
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
        } => {
            let plan = load(experiment)?;
            if !(progress_interval.is_finite() && progress_interval > 0.0) {
                anyhow::bail!(
                    "--progress-interval must be a positive number of seconds, got {progress_interval}"
                );
            }
            let dir = out.unwrap_or_else(|| {
                PathBuf::from("bench-out").join(safe_name(&plan.experiment.name))
            });
            // Fail before solving if the results could not be written.
            output::prepare_dir(&dir)
                .with_context(|| format!("cannot use output directory {}", dir.display()))?;
            let checkpoint = dir.join(output::CHECKPOINT_FILE);
            let mut executor = Executor::new(plan)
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
            let failed = results.runs.iter().filter(|r| r.error.is_some()).count();
            if failed > 0 {
                anyhow::bail!("{failed} run(s) failed; see summary.md");
            }
        }
    }
    Ok(())
}
