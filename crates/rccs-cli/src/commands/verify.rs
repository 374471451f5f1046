//! `rccs verify`: checks a plan file against its scenario and prints every violation.

use crate::commands::load_scenario;
use crate::exit::{CliError, Exit, OrExit};
use clap::builder::TypedValueParser;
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
    /// Accept a plan longer than the scenario's N̄, up to N steps (a receding-horizon plan of
    /// `rccs plan --max-steps N`): it is checked over all of its steps, against the scenario with
    /// N̄ = its length. Without it, a plan must have the scenario's N̄.
    #[arg(long, value_name = "N",
          value_parser = clap::value_parser!(u32).range(1..=100_000).map(|v| v as usize))]
    pub max_steps: Option<usize>,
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
    let nbar = scenario.params.max_horizon;
    let longer = plan.max_horizon > nbar && args.max_steps.is_some_and(|n| plan.max_horizon <= n);
    let scenario = if longer {
        eprintln!(
            "note: the plan has {} steps, past N̄ = {nbar}: every one of them is checked",
            plan.max_horizon
        );
        scenario.with_max_horizon(plan.max_horizon)
    } else {
        scenario
    };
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
