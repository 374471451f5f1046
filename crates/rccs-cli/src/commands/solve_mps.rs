//! `rccs solve-mps`: solves any free-MPS model with a compiled-in backend.

use crate::args::SolverArgs;
use crate::exit::{CliError, Exit, OrExit};
use crate::interrupt::Interrupt;
use crate::progress::{stopping_note, Progress, ProgressMode};
use crate::report::MpsReport;
use clap::Args;
use rccs::backends::{SolveOptions, SolveStatus, Verbosity};
use rccs::ir::mps::read_mps_file;
use rccs::model::fmt::{num, opt_num, opt_pct};
use std::path::PathBuf;
use std::time::Duration;

/// Arguments of `rccs solve-mps`.
#[derive(Debug, Clone, Args)]
pub struct SolveMpsArgs {
    /// The free-MPS file.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Solver settings.
    #[command(flatten)]
    pub solver: SolverArgs,
    /// Print the report as JSON on stdout (and nothing else there; so not with a solver log).
    #[arg(long)]
    pub json: bool,
    /// Print only the final summary (no live progress).
    #[arg(long, short = 'q')]
    pub quiet: bool,
    /// Seconds between progress lines when stdout is not a terminal.
    #[arg(long, value_name = "S", default_value_t = 5.0, hide = true)]
    pub progress_interval: f64,
}

/// Runs `rccs solve-mps`: exit 0 with a solution, 1 without one, 130 when interrupted without one.
pub fn run(args: &SolveMpsArgs) -> Result<Exit, CliError> {
    if args.json && args.solver.solver_log != Verbosity::Quiet {
        return Err(CliError::bad_input(
            "--json prints only JSON on stdout, so it cannot be combined with --solver-log",
        ));
    }
    args.solver.check_limits().map_err(CliError::bad_input)?;
    let model = read_mps_file(&args.file).or_exit(Exit::BadInput)?;
    let stats = model.statistics();
    let options = SolveOptions {
        time_limit: Some(args.solver.time_limit),
        relative_gap: args.solver.gap,
        threads: args.solver.threads as usize,
        seed: args.solver.seed,
        verbosity: args.solver.solver_log,
        node_limit: args.solver.node_limit,
        memory_limit: args.solver.memory_limit,
        ..SolveOptions::default()
    };
    let mode = ProgressMode::detect(args.quiet || args.json);
    let interval = Duration::try_from_secs_f64(args.progress_interval.max(0.05))
        .unwrap_or(Duration::from_secs(5));
    let backend = args.solver.backend.backend();
    let interrupt = Interrupt::install(mode == ProgressMode::Quiet).map_err(CliError::internal)?;
    let mut progress = Progress::start(mode, interval, false);
    let kind = args.solver.backend;
    let waiting = (!kind.capabilities().stops_on_request)
        .then(|| format!("{kind} cannot stop a running solve, waiting for it to end"));
    progress.watch_interrupts(interrupt.clone(), stopping_note(waiting.as_deref()));
    progress.begin_phase("solve", &stats);
    let result = backend.solve(&model, &options, &mut progress);
    progress.finish();
    let report = result.or_exit_with(Exit::Internal, || {
        format!("{}: the solver backend failed", args.file.display())
    })?;
    let out = MpsReport::new(
        &report,
        &stats,
        args.file.display().to_string(),
        model.name().to_string(),
        args.solver.time_limit.as_secs_f64(),
        args.solver.gap,
        args.solver.threads as usize,
        args.solver.seed,
    );
    if args.json {
        println!("{}", out.to_json());
    } else {
        println!(
            "{}: {}, objective {} (bound {}, gap {}); {} in {} s{}",
            args.file.display(),
            out.status,
            opt_num(out.objective, 9),
            opt_num(out.bound, 9),
            opt_pct(out.gap),
            out.backend,
            num(out.time_s, 2),
            out.nodes.map_or(String::new(), |n| format!(", {n} nodes"))
        );
    }
    Ok(match report.status {
        SolveStatus::Optimal | SolveStatus::Feasible => Exit::Success,
        SolveStatus::NoSolution if interrupt.requested() => Exit::Interrupted,
        SolveStatus::Infeasible | SolveStatus::Unbounded | SolveStatus::NoSolution => Exit::NoPlan,
    })
}
