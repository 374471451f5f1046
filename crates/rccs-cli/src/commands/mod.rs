//! The `rccs` commands, one module each, and the helpers they share.

pub mod backends;
pub mod export;
pub mod generate;
pub mod inspect;
pub mod plan;
pub mod simulate;
pub mod solve_mps;
pub mod verify;

use crate::exit::{CliError, Exit, OrExit};
use rccs::formulation::FormulationError;
use rccs::pipeline::PipelineError;
use rccs::scenario::Scenario;
use std::path::Path;

/// Reads and validates a scenario file; every failure is bad input (exit 2).
pub fn load_scenario(path: &Path) -> Result<Scenario, CliError> {
    Scenario::from_file(path).or_exit(Exit::BadInput)
}

/// The exit code of a formulation failure: options or initial data the encodings reject are the
/// user's input (2); anything else is a bug of a constraint family (3).
pub fn formulation_exit(e: &FormulationError) -> Exit {
    match e {
        FormulationError::Options(_)
        | FormulationError::InitialDataRejected(_)
        | FormulationError::TooLarge { .. } => Exit::BadInput,
        FormulationError::UnboundedIndicatorRow { .. }
        | FormulationError::Geometry(_)
        | FormulationError::Ir(_) => Exit::Internal,
    }
}

/// A formulation failure as a [`CliError`].
pub fn formulation_error(e: FormulationError, scenario: &Path) -> CliError {
    let exit = formulation_exit(&e);
    CliError {
        exit,
        error: anyhow::Error::new(e).context(format!(
            "{}: cannot formulate the scenario",
            scenario.display()
        )),
    }
}

/// A pipeline failure as a [`CliError`].
pub fn pipeline_error(e: PipelineError, scenario: &Path) -> CliError {
    match e {
        PipelineError::Formulation(f) => formulation_error(f, scenario),
        PipelineError::Backend(b) => CliError {
            exit: Exit::Internal,
            error: anyhow::Error::new(b).context("the solver backend failed"),
        },
        PipelineError::Options(o) => CliError::bad_input(o),
        e @ PipelineError::WriteModel { .. } => CliError::bad_input(e.to_string()),
    }
}

/// A file-system-safe directory name for a scenario name (`paper-4x3` stays `paper-4x3`).
pub fn safe_dir_name(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let s = s.trim_matches('.').to_string();
    if s.is_empty() {
        "scenario".to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::safe_dir_name;

    #[test]
    fn dir_names_are_safe() {
        assert_eq!(safe_dir_name("paper-4x3"), "paper-4x3");
        assert_eq!(safe_dir_name("a/b c"), "a_b_c");
        assert_eq!(safe_dir_name(".."), "scenario");
        assert_eq!(safe_dir_name(""), "scenario");
    }
}
