//! HiGHS's model status → [`SolveStatus`].
//!
//! `kOptimal` → optimal; `kInfeasible` → infeasible; `kUnbounded` → unbounded;
//! `kUnboundedOrInfeasible` → the backend solves a second model with the same rows, bounds and
//! integrality but a zero objective, within the remaining time: infeasible there means infeasible,
//! feasible means unbounded, undecided (limit) stays unbounded (the "could not tell" case of
//! [`SolveStatus::Unbounded`]). Time, iteration, solution, memory, objective-bound/target limits and
//! interrupts → feasible when HiGHS holds a primal feasible solution, else no solution. Load/model
//! errors are [`BackendError::Rejected`], other solver errors [`BackendError::Solver`].

use super::ffi::{Highs, HighsInt};
use super::{solver_error, NAME};
use crate::{BackendError, ProgressRecorder, SolveOptions, SolveStatus};
use highs_sys::*;
use rccs_ir::MilpModel;

/// What a model status means for the report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Mapped {
    /// The status of the report.
    Status(SolveStatus),
    /// "Unbounded or infeasible": settle it with [`decide_unbounded_or_infeasible`].
    UnboundedOrInfeasible,
}

/// Maps HiGHS's model `status` (with whether it holds a primal feasible solution, and the run
/// status for messages).
pub(super) fn map_model_status(
    status: HighsInt,
    has_primal: bool,
    run_status: HighsInt,
) -> Result<Mapped, BackendError> {
    Ok(Mapped::Status(match status {
        MODEL_STATUS_OPTIMAL | MODEL_STATUS_MODEL_EMPTY => {
            if !has_primal {
                return Err(solver_error(format!(
                    "HiGHS reported optimal without a primal feasible solution (run status {run_status})"
                )));
            }
            SolveStatus::Optimal
        }
        MODEL_STATUS_INFEASIBLE => SolveStatus::Infeasible,
        MODEL_STATUS_UNBOUNDED => SolveStatus::Unbounded,
        MODEL_STATUS_UNBOUNDED_OR_INFEASIBLE => return Ok(Mapped::UnboundedOrInfeasible),
        MODEL_STATUS_OBJECTIVE_BOUND
        | MODEL_STATUS_OBJECTIVE_TARGET
        | MODEL_STATUS_REACHED_TIME_LIMIT
        | MODEL_STATUS_REACHED_ITERATION_LIMIT
        | MODEL_STATUS_REACHED_SOLUTION_LIMIT
        | MODEL_STATUS_REACHED_INTERRUPT
        | MODEL_STATUS_REACHED_MEMORY_LIMIT
        | MODEL_STATUS_HIGHS_INTERRUPT => {
            if has_primal {
                SolveStatus::Feasible
            } else {
                SolveStatus::NoSolution
            }
        }
        MODEL_STATUS_UNKNOWN if has_primal => SolveStatus::Feasible,
        MODEL_STATUS_LOAD_ERROR | MODEL_STATUS_MODEL_ERROR => {
            return Err(BackendError::Rejected {
                backend: NAME,
                message: format!("HiGHS model status {} ({status})", status_name(status)),
            })
        }
        other => {
            return Err(solver_error(format!(
                "HiGHS ended with model status {} ({other}), run status {run_status}",
                status_name(other)
            )))
        }
    }))
}

pub(super) fn status_name(status: HighsInt) -> &'static str {
    match status {
        MODEL_STATUS_NOTSET => "not set",
        MODEL_STATUS_LOAD_ERROR => "load error",
        MODEL_STATUS_MODEL_ERROR => "model error",
        MODEL_STATUS_PRESOLVE_ERROR => "presolve error",
        MODEL_STATUS_SOLVE_ERROR => "solve error",
        MODEL_STATUS_POSTSOLVE_ERROR => "postsolve error",
        MODEL_STATUS_MODEL_EMPTY => "model empty",
        MODEL_STATUS_OPTIMAL => "optimal",
        MODEL_STATUS_INFEASIBLE => "infeasible",
        MODEL_STATUS_UNBOUNDED_OR_INFEASIBLE => "unbounded or infeasible",
        MODEL_STATUS_UNBOUNDED => "unbounded",
        MODEL_STATUS_OBJECTIVE_BOUND => "objective bound",
        MODEL_STATUS_OBJECTIVE_TARGET => "objective target",
        MODEL_STATUS_REACHED_TIME_LIMIT => "time limit",
        MODEL_STATUS_REACHED_ITERATION_LIMIT => "iteration limit",
        MODEL_STATUS_UNKNOWN => "unknown",
        MODEL_STATUS_REACHED_SOLUTION_LIMIT => "solution limit",
        MODEL_STATUS_REACHED_INTERRUPT => "interrupt",
        MODEL_STATUS_REACHED_MEMORY_LIMIT => "memory limit",
        MODEL_STATUS_HIGHS_INTERRUPT => "HiGHS interrupt",
        _ => "unrecognised",
    }
}

/// Settles HiGHS's "unbounded or infeasible" by solving the model with a zero objective.
pub(super) fn decide_unbounded_or_infeasible(
    model: &MilpModel,
    options: &SolveOptions,
    recorder: &mut ProgressRecorder<'_>,
) -> Result<SolveStatus, BackendError> {
    let zero = vec![0.0; model.num_vars()];
    let mut highs = Highs::new()?;
    highs.configure(options, recorder.remaining_s())?;
    highs.load(model, &zero)?;
    // The feasibility model's incumbents are not incumbents of the real objective: no recorder events
    // beyond ticks and the stop checks.
    let mut ignore = ();
    let mut side = ProgressRecorder::new(
        NAME,
        model.objective().sense,
        recorder
            .remaining_s()
            .map(std::time::Duration::from_secs_f64),
        options.tick_interval,
        &mut ignore,
    );
    highs.run_with_callback(&mut side, options.threads)?;
    Ok(match highs.model_status() {
        MODEL_STATUS_INFEASIBLE => SolveStatus::Infeasible,
        _ => SolveStatus::Unbounded,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_and_interrupts_keep_a_solution_only_when_highs_has_one() {
        for s in [
            MODEL_STATUS_REACHED_TIME_LIMIT,
            MODEL_STATUS_REACHED_INTERRUPT,
            MODEL_STATUS_REACHED_MEMORY_LIMIT,
            MODEL_STATUS_OBJECTIVE_BOUND,
        ] {
            assert_eq!(
                map_model_status(s, true, 0).unwrap(),
                Mapped::Status(SolveStatus::Feasible)
            );
            assert_eq!(
                map_model_status(s, false, 0).unwrap(),
                Mapped::Status(SolveStatus::NoSolution)
            );
        }
        assert_eq!(
            map_model_status(MODEL_STATUS_UNBOUNDED_OR_INFEASIBLE, false, 0).unwrap(),
            Mapped::UnboundedOrInfeasible
        );
        assert!(matches!(
            map_model_status(MODEL_STATUS_MODEL_ERROR, false, 0),
            Err(BackendError::Rejected { .. })
        ));
        assert!(matches!(
            map_model_status(MODEL_STATUS_OPTIMAL, false, 0),
            Err(BackendError::Solver { .. })
        ));
        assert!(matches!(
            map_model_status(MODEL_STATUS_UNKNOWN, false, 0),
            Err(BackendError::Solver { .. })
        ));
        assert_eq!(status_name(MODEL_STATUS_HIGHS_INTERRUPT), "HiGHS interrupt");
    }
}
