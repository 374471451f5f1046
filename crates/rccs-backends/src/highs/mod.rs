//! HiGHS backend (feature `highs`): bulk load through `highs-sys`, progress and a wall-clock watchdog
//! through the callback API.
//!
//! - `ffi.rs`: the safe wrapper around one HiGHS instance (options, bulk load, MIP start, infos,
//!   solution).
//! - `callbacks.rs`: the run with HiGHS's C callback attached (incumbents, bound, nodes, ticks, the
//!   deadline and stop requests), and the per-thread scheduler handling.
//! - `status.rs`: HiGHS's model status → [`SolveStatus`], including the "unbounded or infeasible"
//!   re-solve.
//!
//! The model goes to HiGHS in one call (`Highs_passMip` / `Highs_passLp` with the IR's CSC arrays), never
//! row by row. Progress comes from HiGHS's C callback: improving MIP solutions become incumbents, the
//! MIP-interrupt callback (fired at every limit check of the branch-and-bound) feeds the dual bound, the
//! node count and ticks, and the simplex/IPM interrupt callbacks tick during LP solves. Every interrupt
//! callback also checks the wall-clock deadline and [`ProgressRecorder::should_stop`] and stops HiGHS
//! (`user_interrupt = 1`) when either says so, so a time limit holds even in HiGHS releases that have
//! ignored `time_limit`; HiGHS's own `time_limit` is set as well.
//!
//! Reported figures: `x` from `Highs_getSolution`, objective from the `objective_function_value` info,
//! the MIP bound from `mip_dual_bound` and nodes from the int64 info `mip_node_count`. For a pure LP
//! there are no nodes (`None`) and the bound is the Lagrangian dual objective computed from HiGHS's row
//! duals (reduced costs recomputed from the model, so the bound is valid for any duals), reported only
//! when the LP is optimal with a feasible dual solution.

mod callbacks;
mod ffi;
mod status;

use self::ffi::{Highs, SOLUTION_STATUS_FEASIBLE};
use self::status::{decide_unbounded_or_infeasible, map_model_status, Mapped};
use crate::{Backend, BackendError, ProgressRecorder, RawOutcome, SolveOptions, SolveStatus};
use rccs_ir::{MilpModel, Sense};

const NAME: &str = "highs";

/// Absolute MIP gap handed to HiGHS (its default, 1e-6, would stop early on objectives near zero).
const MIP_ABS_GAP: f64 = 1e-9;

/// HiGHS presolve rules switched off (`presolve_rule_off` bits): rule 5, dominated column. With
/// it HiGHS 1.16 answered "optimal" at an objective above a verified plan's, or "infeasible", on
/// two models of the plan pipeline (the fixtures `tests/data/flow_hull_*.mps`; CBC, bnb and HiGHS
/// without presolve agree on their optima); without it the answer was right on every seed tried
/// (8 seeds on one, 4 on the other). Switching off sparsify (rule 14) or the aggregator (rule 12)
/// instead also fixed both, but cost more on the paper mission's schedule models (docs/formulations.md).
const PRESOLVE_RULES_OFF: highs_sys::HighsInt = 1 << 5;

/// The HiGHS backend (feature `highs`). Stateless: every solve creates and destroys its own instance.
///
/// ```
/// use rccs_backends::highs::HighsBackend;
/// use rccs_backends::Backend;
/// assert!(HighsBackend.solver_version().unwrap().starts_with("1."));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct HighsBackend;

impl HighsBackend {
    /// The linked HiGHS version as `major.minor.patch`.
    pub fn version() -> String {
        ffi::version()
    }
}

impl Backend for HighsBackend {
    fn name(&self) -> &'static str {
        NAME
    }

    fn honours_stop_requests(&self) -> bool {
        true
    }

    fn supports_node_limit(&self) -> bool {
        true
    }

    fn zero_objective_speeds_feasibility(&self) -> bool {
        true
    }

    fn solver_version(&self) -> Option<String> {
        Some(Self::version())
    }

    fn run(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        recorder: &mut ProgressRecorder<'_>,
    ) -> Result<RawOutcome, BackendError> {
        // `solve` validated already; `run` is public, and the MIP start's length is a safety condition
        // of `Highs_setSolution` below, so check again.
        options.validate(model)?;
        if model.num_vars() == 0 {
            // HiGHS reports "model empty" without a solution; the answer needs no solver.
            return Ok(empty_model_outcome(model));
        }
        let costs = &model.objective().coefficients;
        let mut highs = Highs::new()?;
        highs.configure(options, recorder.remaining_s())?;
        highs.load(model, costs)?;
        highs.set_cutoff(options, model.objective().sense)?;
        if let Some(start) = &options.mip_start {
            highs.set_start(start)?;
        }
        let run_status = highs.run_with_callback(recorder, options.threads)?;
        let status = highs.model_status();
        let has_integers = model.has_integers();

        let solution_status = highs.int_info(c"primal_solution_status");
        let has_primal = solution_status == Some(SOLUTION_STATUS_FEASIBLE);
        let (x, row_dual) = if has_primal {
            let (x, dual) = highs.solution(model.num_vars(), model.num_rows())?;
            (Some(x), Some(dual))
        } else {
            (None, None)
        };
        let objective = x.as_ref().and_then(|x| {
            highs
                .double_info(c"objective_function_value")
                .filter(|o| o.is_finite())
                .or_else(|| Some(model.objective_value(x)))
        });
        let nodes = if has_integers {
            highs
                .int64_info(c"mip_node_count")
                .and_then(|n| u64::try_from(n).ok())
        } else {
            None
        };
        let mip_bound = if has_integers {
            highs
                .double_info(c"mip_dual_bound")
                .filter(|b| b.is_finite())
        } else {
            None
        };

        let status = match map_model_status(status, has_primal, run_status)? {
            Mapped::Status(status) => status,
            Mapped::UnboundedOrInfeasible => {
                let status = decide_unbounded_or_infeasible(model, options, recorder)?;
                return Ok(RawOutcome {
                    status,
                    x: None,
                    objective: None,
                    bound: None,
                    nodes,
                });
            }
        };

        let bound = if !status.has_solution() {
            None
        } else if has_integers {
            mip_bound
        } else if status == SolveStatus::Optimal
            && highs.int_info(c"dual_solution_status") == Some(SOLUTION_STATUS_FEASIBLE)
        {
            row_dual.as_deref().and_then(|y| {
                lp_dual_bound(model, y).filter(|&b| {
                    // A bound on the wrong side of the optimum means the duals are off; report none.
                    objective.is_some_and(|o| {
                        let slack = 1e-6 * (1.0 + o.abs());
                        match model.objective().sense {
                            Sense::Minimize => b <= o + slack,
                            Sense::Maximize => b >= o - slack,
                        }
                    })
                })
            })
        } else {
            None
        };

        // A point only with a solution status: on an unbounded LP (netlib's gas11) HiGHS keeps
        // the last simplex point, which is not a solution the report may carry.
        let (x, objective) = if status.has_solution() {
            (x, objective)
        } else {
            (None, None)
        };
        Ok(RawOutcome {
            status,
            x,
            objective,
            bound,
            nodes,
        })
    }
}

/// A model without variables: optimal at its constant if every (empty) row admits 0, else infeasible.
fn empty_model_outcome(model: &MilpModel) -> RawOutcome {
    let feasible = model
        .rows()
        .iter()
        .all(|r| r.lower <= 0.0 && 0.0 <= r.upper);
    let constant = model.objective().constant;
    RawOutcome {
        status: if feasible {
            SolveStatus::Optimal
        } else {
            SolveStatus::Infeasible
        },
        x: feasible.then(Vec::new),
        objective: feasible.then_some(constant),
        bound: feasible.then_some(constant),
        nodes: None,
    }
}

fn solver_error(message: String) -> BackendError {
    BackendError::Solver {
        backend: NAME,
        message,
    }
}

/// The Lagrangian dual objective of an LP for row duals `y`: `c·x = y·(Ax) + z·x` with `z = c − Aᵀy`,
/// each term bounded over the row and column boxes. `None` when a needed box side is infinite.
fn lp_dual_bound(model: &MilpModel, y: &[f64]) -> Option<f64> {
    let obj = model.objective();
    let minimise = obj.sense == Sense::Minimize;
    // Pick the side of [lo, hi] that bounds coef·v from below (minimising) or above (maximising).
    let term = |coef: f64, lo: f64, hi: f64, scale: f64| -> Option<f64> {
        if coef.abs() <= 1e-9 * scale {
            return Some(0.0);
        }
        let use_lower = (coef > 0.0) == minimise;
        let side = if use_lower { lo } else { hi };
        side.is_finite().then_some(coef * side)
    };
    let mut bound = obj.constant;
    for (r, row) in model.rows().iter().enumerate() {
        bound += term(*y.get(r)?, row.lower, row.upper, 1.0)?;
    }
    let csc = model.csc();
    for (j, var) in model.vars().iter().enumerate() {
        let c = obj.coefficients[j];
        let aty: f64 = csc.col(j).map(|(r, a)| a * y[r]).sum();
        let z = c - aty;
        bound += term(z, var.lower, var.upper, 1.0 + c.abs() + aty.abs())?;
    }
    bound.is_finite().then_some(bound)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rccs_ir::{ModelBuilder, VarKind};

    #[test]
    fn lp_bound_is_the_dual_objective() {
        let mut b = ModelBuilder::new("lp");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Continuous, f);
        let y = b.add_var("y", 0.0, f64::INFINITY, VarKind::Continuous, f);
        b.add_row("c1", f, &[(x, 1.0), (y, 2.0)], 4.0, f64::INFINITY);
        b.add_row("c2", f, &[(x, 3.0), (y, 1.0)], 6.0, f64::INFINITY);
        b.set_objective(Sense::Minimize, &[(x, 1.0), (y, 1.0)], 1.0);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Optimal);
        let obj = report.objective.unwrap();
        assert!((obj - 3.8).abs() < 1e-9, "{obj}");
        let bound = report.bound.unwrap();
        assert!((bound - obj).abs() < 1e-7, "{bound} vs {obj}");
        assert_eq!(report.nodes, None);
    }

    #[test]
    fn maximisation_lp_bound() {
        let mut b = ModelBuilder::new("lpmax");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, 3.0, VarKind::Continuous, f);
        let y = b.add_var("y", 0.0, f64::INFINITY, VarKind::Continuous, f);
        b.add_row("c", f, &[(x, 1.0), (y, 1.0)], f64::NEG_INFINITY, 5.0);
        b.set_objective(Sense::Maximize, &[(x, 2.0), (y, 1.0)], 0.0);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Optimal);
        assert!((report.objective.unwrap() - 8.0).abs() < 1e-9);
        assert!(
            (report.bound.unwrap() - 8.0).abs() < 1e-7,
            "{:?}",
            report.bound
        );
    }

    #[test]
    fn unbounded_mip_is_unbounded() {
        let mut b = ModelBuilder::new("unb");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Integer, f);
        let y = b.add_var("y", 0.0, 1.0, VarKind::Binary, f);
        b.add_row("c", f, &[(x, 1.0), (y, -1.0)], 0.0, f64::INFINITY);
        b.set_objective(Sense::Maximize, &[(x, 1.0)], 0.0);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Unbounded);
    }

    #[test]
    fn infeasible_mip_with_an_unbounded_ray_is_infeasible() {
        // The LP relaxation is unbounded (x) and feasible (y = 0.5); the MIP is infeasible (2y = 1).
        let mut b = ModelBuilder::new("inf_ray");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, f64::INFINITY, VarKind::Integer, f);
        let y = b.add_var("y", 0.0, 5.0, VarKind::Integer, f);
        let z = b.add_var("z", 0.0, 5.0, VarKind::Integer, f);
        b.add_row("odd", f, &[(y, 2.0), (z, 4.0)], 1.0, 1.0);
        b.add_row("link", f, &[(x, 1.0), (y, -1.0)], 0.0, f64::INFINITY);
        b.set_objective(Sense::Maximize, &[(x, 1.0)], 0.0);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Infeasible);
    }

    #[test]
    fn infeasible_lp_is_infeasible() {
        let mut b = ModelBuilder::new("inf");
        let f = b.family("f");
        let x = b.add_var("x", 0.0, 1.0, VarKind::Continuous, f);
        b.add_row("c", f, &[(x, 1.0)], 2.0, f64::INFINITY);
        b.set_objective(Sense::Minimize, &[(x, 1.0)], 0.0);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Infeasible);
        assert!(report.x.is_none());
    }

    #[test]
    fn empty_model_is_optimal_at_the_constant() {
        let mut b = ModelBuilder::new("empty");
        b.set_objective(Sense::Minimize, &[], 2.5);
        let model = b.build().unwrap();
        let report = HighsBackend
            .solve(&model, &SolveOptions::default(), &mut ())
            .unwrap();
        assert_eq!(report.status, SolveStatus::Optimal);
        assert_eq!(report.objective, Some(2.5));
    }
}
