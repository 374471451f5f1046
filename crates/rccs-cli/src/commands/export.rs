//! `rccs export`: writes the scenario's MILP as free MPS.

use crate::args::{describe_formulation, FormulationArgs};
use crate::commands::{formulation_error, load_scenario};
use crate::exit::{CliError, Exit, OrExit};
use clap::Args;
use rccs::formulation::formulate_within;
use rccs::ir::mps::write_mps_file;
use std::path::PathBuf;

/// Arguments of `rccs export`.
#[derive(Debug, Clone, Args)]
pub struct ExportArgs {
    /// The scenario file (TOML).
    #[arg(value_name = "SCENARIO")]
    pub scenario: PathBuf,
    /// The MPS file to write (free MPS).
    #[arg(long, value_name = "FILE")]
    pub mps: PathBuf,
    /// Formulation choices.
    #[command(flatten)]
    pub formulation: FormulationArgs,
}

/// Runs `rccs export`.
pub fn run(args: &ExportArgs) -> Result<Exit, CliError> {
    let scenario = load_scenario(&args.scenario)?;
    let options = args.formulation.options(&scenario);
    let f = formulate_within(&scenario, &options, &args.formulation.model_limit)
        .map_err(|e| formulation_error(e, &args.scenario))?;
    write_mps_file(&f.model, &args.mps).or_exit(Exit::BadInput)?;
    let t = f.statistics().total;
    println!(
        "wrote {}: {} ({}), {} variables ({} binary, {} integer), {} rows, {} nonzeros",
        args.mps.display(),
        scenario.name,
        describe_formulation(&options),
        t.continuous + t.integer + t.binary,
        t.binary,
        t.integer,
        t.rows,
        t.nonzeros
    );
    Ok(Exit::Success)
}
