//! Solution vector ↔ plan: [`Formulation::decode`] and [`Formulation::encode`], which let every
//! family of the formulation write its part (see [`ConstraintFamily`](super::ConstraintFamily)).

use super::family::{Assignment, DecodeContext};
use super::Formulation;
use crate::ir::VarKind;
use crate::plan::Plan;
use crate::scenario::Scenario;

/// Why a plan could not be encoded as a solution vector of a formulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EncodeError {
    /// The plan's shape does not match the formulation (agents, steps, targets).
    #[error("plan does not fit the formulation: {0}")]
    Shape(String),
    /// The plan uses a link the formulation has no variable for (e.g. a non-chain link in fixed mode).
    #[error("step {step}: link {from} -> {to} is not a candidate link of this formulation")]
    UnknownLink {
        /// Step.
        step: usize,
        /// Transmitter.
        from: usize,
        /// Receiver.
        to: usize,
    },
    /// The encoded vector violates a row: the plan is infeasible for this encoding (for instance a link
    /// the exact geometry accepts but a conservative LOS encoding cannot represent).
    #[error("the plan violates row '{row}' by {amount:.3e}")]
    RowViolated {
        /// Row name.
        row: String,
        /// Violation.
        amount: f64,
    },
}

impl Formulation {
    /// Decodes a solution vector into a [`Plan`].
    ///
    /// Every family writes its part, in the set's order. With the built-in families: the discrete
    /// decisions (headings, links, visits) are read by rounding the binaries; the accelerations are
    /// taken from `x` (clamped to their bounds) and the speeds, displacements and positions are rebuilt
    /// from them with the exact dynamics (family `dynamics`), so the plan obeys the dynamics to
    /// floating-point precision rather than to the solver's tolerances; the objective is recomputed
    /// from the plan (family `cost`).
    pub fn decode(&self, scenario: &Scenario, x: &[f64]) -> Plan {
        let n = self.vars.steps;
        let mut plan = Plan {
            scenario: scenario.name.clone(),
            sampling_period: scenario.params.sampling_period,
            horizon: 0,
            max_horizon: n,
            objective: 0.0,
            agents: Vec::with_capacity(self.vars.n_agents),
            links: vec![Vec::new(); n + 1],
            target_visits: Vec::new(),
        };
        let ctx = DecodeContext {
            scenario,
            options: &self.options,
            vars: &self.vars,
            x,
        };
        for family in self.families.iter() {
            family.decode(&ctx, &mut plan);
        }
        plan
    }

    /// Encodes a plan as a full solution vector of this formulation.
    ///
    /// Shared variables are set from the plan; auxiliary binaries of every family (LOS directions,
    /// facing sides, collision faces, …) are set to 1 exactly where all their indicator rows hold, so a
    /// plan the encodings can represent yields a feasible vector. Returns the first violated row
    /// otherwise. Useful for MIP starts built by heuristics and for tests.
    pub fn encode(&self, plan: &Plan) -> Result<Vec<f64>, EncodeError> {
        let x = self.assign(plan)?;
        let model = &self.model;
        for (j, var) in model.vars().iter().enumerate() {
            let viol = (var.lower - x[j]).max(x[j] - var.upper);
            if viol > 1e-7 * (1.0 + x[j].abs()) {
                return Err(EncodeError::RowViolated {
                    row: format!("bounds of '{}'", var.name),
                    amount: viol,
                });
            }
        }
        let activities = model.row_activities(&x);
        let mut worst: Option<(usize, f64)> = None;
        for (r, row) in model.rows().iter().enumerate() {
            let a = activities[r];
            let viol = (row.lower - a).max(a - row.upper);
            let tol = 1e-7 * (1.0 + row.lower.abs().min(row.upper.abs()).min(1e6));
            if viol > tol && worst.is_none_or(|w| viol > w.1) {
                worst = Some((r, viol));
            }
        }
        if let Some((r, amount)) = worst {
            return Err(EncodeError::RowViolated {
                row: model.rows()[r].name.clone(),
                amount,
            });
        }
        Ok(x)
    }

    /// Writes a plan into a full solution vector like [`Formulation::encode`], without checking
    /// feasibility: the vector of an invalid plan violates the rows that encode what is wrong with it
    /// (see [`crate::ir::check::check_solution`]). Only a shape mismatch (or a link the formulation
    /// has no column for) is an error.
    ///
    /// Every family writes the columns it owns ([`ConstraintFamily::encode`](super::ConstraintFamily::encode));
    /// the remaining columns keep 0 clamped to their bounds, except auxiliary binaries, which are 1
    /// exactly where every indicator row they switch holds.
    pub fn assign(&self, plan: &Plan) -> Result<Vec<f64>, EncodeError> {
        let v = &self.vars;
        let model = &self.model;
        let n = v.steps;
        if plan.agents.len() != v.n_agents
            || plan.agents.iter().any(|a| a.states.len() != n + 1)
            || plan.links.len() != n + 1
            || plan.target_visits.len() != v.target.len()
        {
            return Err(EncodeError::Shape(format!(
                "expected {} agents with {} states, {} link steps and {} targets",
                v.n_agents,
                n + 1,
                n + 1,
                v.target.len()
            )));
        }
        let x: Vec<f64> = model
            .vars()
            .iter()
            .map(|var| 0.0f64.clamp(var.lower, var.upper))
            .collect();
        let mut out = Assignment::new(v, x);
        for family in self.families.iter() {
            family.encode(plan, &mut out)?;
        }

        // Auxiliary binaries: 1 exactly where every indicator row they switch holds (also when the
        // bounds already make all their rows redundant).
        let rows_of = indicator_rows_by_var(model);
        let activities = model.row_activities(out.values());
        for (j, var) in model.vars().iter().enumerate() {
            if out.is_set(j) || var.kind != VarKind::Binary || var.upper < 0.5 {
                continue;
            }
            let ok = rows_of[j].iter().all(|&(r, m)| {
                // Setting b = 1 adds m to the activity (the row carries +m·b).
                let row = &model.rows()[r];
                activities[r] + m <= row.upper + 1e-9
            });
            if ok {
                out.values_mut()[j] = 1.0;
            }
        }
        Ok(out.into_vec())
    }
}

/// For each column, the big-M rows it switches, with its coefficient in each.
fn indicator_rows_by_var(model: &crate::ir::MilpModel) -> Vec<Vec<(usize, f64)>> {
    let mut out = vec![Vec::new(); model.num_vars()];
    for (r, row) in model.rows().iter().enumerate() {
        if let Some(bm) = &row.big_m {
            for &(b, _) in &bm.terms {
                if let Some((_, coef)) = model.csr().row(r).find(|&(c, _)| c == b.0) {
                    out[b.0].push((r, coef));
                }
            }
        }
    }
    out
}
