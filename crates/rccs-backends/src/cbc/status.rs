//! What a finished CBC solve means: status, bound, solution and node count.
//!
//! CBC's status is trusted only with the gap it implies (CBC has reported "optimal" after a time stop):
//!
//! - "linear relaxation unbounded" (secondary status 7 or `isContinuousUnbounded`) → unbounded;
//! - proven infeasible (secondary status 1 or `isProvenInfeasible`) → infeasible, once the LP
//!   relaxation solved again without scaling and presolve is not unbounded (else unbounded: Clp's
//!   dual simplex has called an unbounded LP infeasible, see `confirm_infeasible`);
//! - a solution → optimal if the bound-implied gap is within the requested gap (`|objective − bound| ≤
//!   g·|objective|`, or `≤ 1e-9·max(1, |objective|)`, round-off on an objective near 0 — CBC's own
//!   default absolute gap is `1e-10`), or if the model has no integer variable and CBC proved the LP
//!   optimal, or if CBC completed the search (status 0 with secondary status 0, or 1 = root worse
//!   than the incumbent's cutoff; no time limit reached): CBC then leaves its best possible value stale when the tree runs out under a good incumbent, so
//!   the bound reported is the one the completed search implies (objective ∓ the allowed gap) when
//!   that is tighter; otherwise feasible;
//! - no solution: stopped on a limit → no solution; abandoned (numerical difficulties) or finished
//!   without a solution and without an infeasibility proof → [`BackendError::Solver`].

use super::ffi::{raw_ptr, Cbc_bestSolution, Cbc_getNodeCount, Cbc_secondaryStatus, Cbc_status};
use super::{Problem, ABS_GAP_TOL, CBC_INFINITY, NAME};
use crate::{BackendError, RawOutcome, SolveStatus};
use coin_cbc::raw::Model;
use rccs_ir::Sense;
use std::ffi::c_int;

/// CBC's secondary status codes (`Cbc_secondaryStatus`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Secondary {
    /// 1: linear relaxation not feasible (or worse than the cutoff).
    RelaxationInfeasible,
    /// 7: linear relaxation unbounded.
    RelaxationUnbounded,
    /// Any other code (-1 unset, 0 completed, 2 gap, 3 nodes, 4 time, 5 user event, 6 solutions,
    /// 8 iterations).
    Other(c_int),
}

impl Secondary {
    fn from_code(code: c_int) -> Self {
        match code {
            1 => Secondary::RelaxationInfeasible,
            7 => Secondary::RelaxationUnbounded,
            other => Secondary::Other(other),
        }
    }
}

impl Problem<'_> {
    /// Reads the result of a finished `solve` (see the module documentation for the mapping).
    pub(super) fn outcome(
        &self,
        cbc: &Model,
        requested_gap: f64,
    ) -> Result<RawOutcome, BackendError> {
        let ptr = raw_ptr(cbc);
        let n = self.model.num_vars();
        // SAFETY: `ptr` is the live, solved model (`cbc` is borrowed for this whole function).
        let (status, secondary, nodes, best) = unsafe {
            (
                Cbc_status(ptr),
                Secondary::from_code(Cbc_secondaryStatus(ptr)),
                Cbc_getNodeCount(ptr),
                Cbc_bestSolution(ptr),
            )
        };
        let x = if best.is_null() {
            None
        } else {
            // SAFETY: a non-null `Cbc_bestSolution` points to CBC's best solution, one value per column
            // of the loaded model (`num_cols >= n`); it stays valid while `cbc` lives, and is copied here.
            Some(unsafe { std::slice::from_raw_parts(best, n) }.to_vec())
        };
        let nodes = u64::try_from(nodes).ok();
        let unbounded =
            secondary == Secondary::RelaxationUnbounded || cbc.is_continuous_unbounded();
        let infeasible = secondary == Secondary::RelaxationInfeasible || cbc.is_proven_infeasible();
        let none = |status| RawOutcome {
            status,
            x: None,
            objective: None,
            bound: None,
            nodes,
        };
        if unbounded {
            return Ok(none(SolveStatus::Unbounded));
        }
        if infeasible && x.is_none() {
            return Ok(none(SolveStatus::Infeasible));
        }
        let raw_bound = cbc.best_possible_value();
        let bound = (raw_bound.is_finite() && raw_bound.abs() < CBC_INFINITY)
            .then(|| self.to_model(raw_bound));
        let Some(x) = x else {
            let stopped = status == 1 || cbc.is_seconds_limit_reached();
            return if stopped {
                Ok(RawOutcome {
                    bound,
                    ..none(SolveStatus::NoSolution)
                })
            } else {
                let what = if cbc.is_abandoned() || status == 2 {
                    "abandoned the search (numerical difficulties)"
                } else {
                    "ended without a solution and without proving infeasibility"
                };
                Err(BackendError::Solver {
                    backend: NAME,
                    message: format!(
                        "CBC {what} (status {status}, secondary status {secondary:?})"
                    ),
                })
            };
        };
        let objective = self.model.objective_value(&x);
        let sense = self.model.objective().sense;
        let mut bound = bound.and_then(|b| consistent_bound(sense, objective, b));
        // A search CBC completed (status 0, secondary 0, no limit hit) proves the incumbent within the
        // requested gap, but CBC does not always update its best possible value when the tree runs
        // out (with a MIP start at the optimum it stays at the root bound): the completed search
        // itself implies the bound `objective ∓ allowed gap`, used when it is the tighter one.
        // Secondary status 1 with a solution: the relaxation was worse than the incumbent's cutoff
        // (a MIP start at the optimum cuts off the root), which also completes the search.
        let completed = status == 0
            && matches!(
                secondary,
                Secondary::Other(0) | Secondary::RelaxationInfeasible
            )
            && !cbc.is_seconds_limit_reached()
            && self.has_integers;
        if completed {
            let allowed =
                (requested_gap * objective.abs()).max(ABS_GAP_TOL * objective.abs().max(1.0));
            let implied = match sense {
                Sense::Minimize => objective - allowed,
                Sense::Maximize => objective + allowed,
            };
            bound = Some(match (sense, bound) {
                (_, None) => implied,
                (Sense::Minimize, Some(b)) => b.max(implied),
                (Sense::Maximize, Some(b)) => b.min(implied),
            });
        }
        let lp_optimal = !self.has_integers && cbc.is_proven_optimal();
        let status = if lp_optimal || completed || within_gap(objective, bound, requested_gap) {
            SolveStatus::Optimal
        } else {
            SolveStatus::Feasible
        };
        Ok(RawOutcome {
            status,
            x: Some(x),
            objective: Some(objective),
            bound,
            nodes,
        })
    }
}

/// The bound if it lies on the correct side of `objective` (clamped when off by round-off only).
fn consistent_bound(sense: Sense, objective: f64, bound: f64) -> Option<f64> {
    let wrong_side_by = match sense {
        Sense::Minimize => bound - objective,
        Sense::Maximize => objective - bound,
    };
    if wrong_side_by <= 0.0 {
        Some(bound)
    } else if wrong_side_by <= ABS_GAP_TOL * objective.abs().max(1.0) {
        Some(objective)
    } else {
        None
    }
}

/// True when `bound` proves `objective` optimal within the relative gap `gap`.
fn within_gap(objective: f64, bound: Option<f64>, gap: f64) -> bool {
    let Some(bound) = bound else {
        return false;
    };
    let diff = (objective - bound).abs();
    diff <= gap * objective.abs() || diff <= ABS_GAP_TOL * objective.abs().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bound_consistency_and_gap() {
        assert_eq!(consistent_bound(Sense::Minimize, 10.0, 9.0), Some(9.0));
        assert_eq!(
            consistent_bound(Sense::Minimize, 10.0, 10.0 + 1e-12),
            Some(10.0)
        );
        assert_eq!(consistent_bound(Sense::Minimize, 10.0, 11.0), None);
        assert_eq!(consistent_bound(Sense::Maximize, 10.0, 11.0), Some(11.0));
        assert_eq!(consistent_bound(Sense::Maximize, 10.0, 9.0), None);
        assert!(within_gap(100.0, Some(99.5), 0.01));
        assert!(!within_gap(100.0, Some(98.0), 0.01));
        assert!(within_gap(0.0, Some(-1e-12), 0.0));
        assert!(!within_gap(5.0, None, 1.0));
    }

    #[test]
    fn seeds_are_positive_32_bit() {
        for seed in [0u64, 1, i32::MAX as u64 - 2, i32::MAX as u64 - 1, u64::MAX] {
            let s = 1 + seed % (i32::MAX as u64 - 1);
            assert!(s >= 1 && s < i32::MAX as u64, "{seed} -> {s}");
        }
    }
}
