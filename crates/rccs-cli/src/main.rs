//! `rccs`: plan trajectories of a robot chain under visible-light communication from the command line.
//!
//! Commands:
//!
//! - `rccs plan SCENARIO`: validate, formulate, solve (the staged pipeline), decode and verify;
//!   writes `plan.json`, `plan.csv`, `report.json`, `report.md` and the figures
//!   (`trajectories.svg`, `snapshots.svg`, `headings.svg`, `trace.svg`) into `out/<scenario>/`
//!   (or `--out DIR`). A plan that fails verification is written as `plan.rejected.json`, never
//!   as `plan.json`. The files of an earlier run in that directory are removed before solving,
//!   and every file is written atomically (a temporary file renamed into place, `report.json`
//!   last), so a killed run never leaves a truncated file or a mix of two runs.
//! - `rccs verify SCENARIO PLAN.json`: checks a plan and prints every violation.
//! - `rccs simulate SCENARIO PLAN.json`: drives the plan with closed-loop unicycles (heading
//!   P-control, speed feed-forward, optional noise and Monte-Carlo runs) and writes `sim.json`,
//!   `sim.md`, `tracking.svg`, `chain.svg` (and `error_histogram.svg` for `--runs N > 1`);
//!   `rccs plan --simulate` does the same for the plan it just made.
//! - `rccs inspect SCENARIO [--json]`: scenario summary, initial-chain check, model statistics
//!   per constraint family.
//! - `rccs export SCENARIO --mps FILE`: the MILP as free MPS.
//! - `rccs generate --relays R --targets M --obstacles O --region WxH --seed S [--max-horizon N]
//!   [--out FILE]`: a random scenario, valid by construction; the same seed gives the same file.
//! - `rccs solve-mps FILE [--json]`: solves any free-MPS model with a compiled-in backend.
//! - `rccs backends [--json]`: every registered backend, whether this build has it, its capabilities.
//!
//! # Exit codes
//!
//! | code | meaning |
//! |---|---|
//! | 0 | success: plan written and verified (`plan`); the plan is valid (`verify`); a finished solve with a solution (`solve-mps`); `inspect`, `export`, `generate` and `simulate` done (a simulation that shows collisions still succeeds: it reports them) |
//! | 1 | no plan: infeasible, unbounded, or no solution within the limits (`plan`, `solve-mps`) |
//! | 2 | bad input: usage errors (clap's too), an unreadable or invalid scenario, plan or MPS file, an output path that cannot be created or written by `export` or `generate`, a `generate` request that cannot be met (naming its flag), formulation options the scenario's initial data contradicts, simulation settings out of range or a plan of another scenario (`simulate`, naming the flag or field) |
//! | 3 | internal failure: a plan that fails verification (`plan` when no verified plan exists; `verify` when violations are found), a backend error, a figure that cannot be drawn, a bug |
//! | 130 | interrupted (SIGINT/Ctrl-C, SIGTERM or SIGHUP) before any verified plan (`plan`) or solution (`solve-mps`) |
//! | 141 | stdout closed by its reader (`rccs inspect … \| head`): the command stops at its next print, quietly, as one killed by SIGPIPE would (128 + 13) |
//!
//! # Interrupts
//!
//! During `plan` and `solve-mps` the first SIGINT (Ctrl-C), SIGTERM or SIGHUP stops the solve
//! cleanly, as a time limit would: HiGHS and bnb stop at once, CBC and microlp (which cannot be
//! stopped while they solve) at the end of their running solve, and no later phase starts; the
//! progress line says `stopping… (Ctrl-C again to abort)`. `plan` then writes the best verified
//! plan so far with its report (status `feasible`, `stop_reason` `interrupted`) and figures, and
//! exits 0; without a plan it writes the report and exits 130. A second signal exits at once
//! with 130 (the files already written are whole).
//! Errors are printed as one line `error: ...` naming the file, the field or line and what was
//! expected.

mod args;
mod commands;
mod exit;
use rccs_cli_support::interrupt;
mod progress;
mod report;

use clap::{Parser, Subcommand};
use exit::Exit;
use std::process::ExitCode;

/// The exit-code table printed after every `--help`.
const EXIT_CODES: &str = "\
Exit codes:
  0  success: plan written and verified (plan); plan valid (verify); solve finished with a solution (solve-mps); inspect/export done
  1  no plan: infeasible, unbounded, or no solution within the limits
  2  bad input: usage, unreadable or invalid scenario / plan / MPS file, unusable output path
  3  internal failure: a plan that fails verification, a backend error, a figure that cannot be drawn
  130 interrupted (Ctrl-C, SIGTERM) without a plan; an interrupted plan with a verified plan writes it and exits 0.
      The first Ctrl-C stops the solve as a time limit would; a second one exits at once.";

/// Plans trajectories for a robot chain (static base, relays, leader) that must keep a
/// visible-light chain of links while the leader visits every target, as one MILP.
#[derive(Debug, Parser)]
#[command(
    name = "rccs",
    version,
    about = "Trajectory planning for robot chains under visible-light communication (one MILP)",
    long_about = "Trajectory planning for robot chains under visible-light communication.\n\n\
A static base, relay robots and a leader (unicycles) must keep a directed chain of light links \
base -> ... -> leader at every time step while the leader visits every target polygon. The plan \
is the solution of one mixed-integer linear program; every plan a solver returns is checked by \
an independent verifier before it is written.",
    after_help = EXIT_CODES,
    propagate_version = true
)]
struct Cli {
    /// Show the libraries' log on stderr: -v info, -vv debug (the branch-and-bound's root and
    /// restart statistics), -vvv trace. `RUST_LOG` overrides it (e.g. `RUST_LOG=rccs_backends=debug`).
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    #[command(subcommand)]
    command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
enum Command {
    /// Validate, formulate, solve, decode and verify a scenario; write the plan, reports and figures.
    #[command(after_help = EXIT_CODES)]
    Plan(commands::plan::PlanArgs),
    /// Check a plan against its scenario and print every violation.
    #[command(after_help = EXIT_CODES)]
    Verify(commands::verify::VerifyArgs),
    /// Drive a plan with closed-loop unicycles; write tracking errors, collisions and the chain over time.
    #[command(after_help = EXIT_CODES)]
    Simulate(commands::simulate::SimulateArgs),
    /// Summarise a scenario, check its initial chain and show the model statistics per family.
    #[command(after_help = EXIT_CODES)]
    Inspect(commands::inspect::InspectArgs),
    /// Write the scenario's MILP as a free-MPS file.
    #[command(after_help = EXIT_CODES)]
    Export(commands::export::ExportArgs),
    /// Write a random scenario of R relays, M targets and O obstacles, valid by construction.
    #[command(after_help = EXIT_CODES)]
    Generate(commands::generate::GenerateArgs),
    /// Solve any free-MPS model with a compiled-in backend.
    #[command(name = "solve-mps", after_help = EXIT_CODES)]
    SolveMps(commands::solve_mps::SolveMpsArgs),
    /// List every registered backend, whether this build has it, and its capabilities.
    Backends(commands::backends::BackendsArgs),
}

/// Turns a panic into an `error:` line and exit code 3 (a panic is always a bug of rccs), except a
/// print to a closed stdout, which exits quietly with 141.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let what = rccs_cli_support::panic_message(info);
        // The reader of stdout went away (`rccs inspect … | head`): std's print macros panic on
        // the broken pipe. Not a bug: stop quietly with the status of a command killed by
        // SIGPIPE, since the work may be unfinished (`plan` prints its header before it solves).
        if rccs_cli_support::is_broken_pipe(&what) {
            std::process::exit(rccs_cli_support::BROKEN_PIPE_EXIT);
        }
        let at = info
            .location()
            .map(|l| format!(" ({}:{})", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("error: internal failure, this is a bug in rccs: {what}{at}");
        std::process::exit(i32::from(Exit::Internal.code()));
    }));
}

fn main() -> ExitCode {
    install_panic_hook();
    let cli = Cli::parse();
    rccs_cli_support::init_logging(cli.verbose);
    let result = match &cli.command {
        Command::Plan(a) => commands::plan::run(a),
        Command::Verify(a) => commands::verify::run(a),
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Inspect(a) => commands::inspect::run(a),
        Command::Export(a) => commands::export::run(a),
        Command::Generate(a) => commands::generate::run(a),
        Command::SolveMps(a) => commands::solve_mps::run(a),
        Command::Backends(a) => commands::backends::run(a),
    };
    match result {
        Ok(exit) => exit.into(),
        Err(e) => {
            eprintln!("error: {}", e.message());
            e.exit.into()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    #[test]
    fn cli_is_consistent() {
        Cli::command().debug_assert();
    }
}
