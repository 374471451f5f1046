//! `rccs verify`: checks a plan file against its scenario and prints every violation.

use crate::commands::load_scenario;
use crate::exit::{CliError, Exit, OrExit};
use clap::Args;
use rccs::plan::Plan;
use rccs::verify::{verify_plan, VerifyOptions};
use std::path::PathBuf;

/// Arguments of `rccs verify`.
#[derive(Debug, Clone, Args)]
pub struct VerifyArgs {
    /// The scenario file (TOML) the plan was made for.
    #[arg(value_name = "SCENARIO")]
    pub scenario: PathBuf,
    /// The plan (`plan.json` as written by `rccs plan`).
    #[arg(value_name = "PLAN.json")]
    pub plan: PathBuf,
    /// Absolute tolerance of every comparison.
    #[arg(long, value_name = "TOL", default_value_t = VerifyOptions::default().tolerance)]
    pub tolerance: f64,
    /// Check the sample instants kT only, without the continuous-time checks (swept bodies,
    /// pairs over each step, links at kT + Δt); for comparison with older plans.
    #[arg(long)]
    pub sample_only: bool,
}

/// Runs `rccs verify`: exit 0 if the plan has no violation, 3 if it has any.
pub fn run(args: &VerifyArgs) -> Result<Exit, CliError> {
    let scenario = load_scenario(&args.scenario)?;
    let plan = Plan::from_file(&args.plan).or_exit(Exit::BadInput)?;
    if !(args.tolerance.is_finite() && args.tolerance >= 0.0) {
        return Err(CliError::bad_input(format!(
            "--tolerance must be a finite number >= 0, got {}",
            args.tolerance
        )));
    }
    if plan.scenario != scenario.name {
        eprintln!(
            "warning: {} was planned for scenario '{}', not '{}'",
            args.plan.display(),
            plan.scenario,
            scenario.name
        );
    }
    let report = verify_plan(
        &scenario,
        &plan,
        &VerifyOptions {
            tolerance: args.tolerance,
            continuous: !args.sample_only,
        },
    );
    println!("{}: {report}", args.plan.display());
    Ok(if report.is_valid() {
        Exit::Success
    } else {
        Exit::Internal
    })
}
