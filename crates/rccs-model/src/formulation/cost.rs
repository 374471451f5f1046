//! Family `cost`: N + Σ_k Σ_i (γ_a|a_i(k)| + γ_Δψ|Δψ̄_i(k)|) over every input step 0..N̄−1 (`eq:cost`).
//!
//! Absolute values through auxiliary variables: α ≥ a, α ≥ −a and τ ≥ Δψ̄, τ ≥ −Δψ̄, both minimised.
//! The static base pays no acceleration (its a is fixed at 0) but pays for turning when it rotates.

use super::heading::heading_increment;
use super::{
    Assignment, ConstraintFamily, DecodeContext, EncodeError, FormulationContext, FormulationError,
};
use crate::ir::{Sense, VarKind};
use crate::plan::Plan;

/// The `cost` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct Cost;

impl ConstraintFamily for Cost {
    fn name(&self) -> &str {
        "cost"
    }

    fn required(&self) -> bool {
        true
    }

    /// The objective, recomputed from the decoded plan: N + Σ (γ_a|a| + γ_Δψ|Δψ̄|).
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let p = &ctx.scenario.params;
        let n = ctx.vars.steps;
        let mut effort = 0.0;
        for a in &plan.agents {
            for s in a.states.iter().take(n) {
                effort +=
                    p.gamma_accel * s.accel.abs() + p.gamma_heading * s.heading_increment.abs();
            }
        }
        plan.objective = plan.horizon as f64 + effort;
    }

    /// |a| and |Δψ̄| (also when the `heading_increments` family created |Δψ̄|).
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for (i, a) in plan.agents.iter().enumerate() {
            for k in 0..v.steps {
                let s = &a.states[k];
                if let Some(id) = v.accel_abs[i][k] {
                    out.set(id, s.accel.abs());
                }
                if let Some(id) = v.dpsi_abs[i][k] {
                    let (_, wrapped) = heading_increment(v, i, k, s, &a.states[k + 1]);
                    out.set(id, wrapped.abs());
                }
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let p = &ctx.scenario.params;
        let base = ctx.scenario.base_index();
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let mut obj = Vec::new();
        if let Some(n) = v.horizon {
            obj.push((n, 1.0));
        }
        let amax = p.accel_max.abs().max(p.accel_min.abs());
        // The adjacency heading encoding creates |Δψ̄| itself.
        let heading_abs_given = v.dpsi_abs.len() == v.n_agents;
        let hmax = p.heading_step_max.abs().max(p.heading_step_min.abs());
        for i in 0..v.n_agents {
            let (mut aa, mut ha) = (Vec::new(), Vec::new());
            if heading_abs_given {
                for tau in v.dpsi_abs[i].iter().flatten() {
                    if p.gamma_heading > 0.0 {
                        obj.push((*tau, p.gamma_heading));
                    }
                }
            }
            for k in 0..v.steps {
                if i != base && p.gamma_accel > 0.0 {
                    let al = b.add_var(format!("aabs_{i}_{k}"), 0.0, amax, VarKind::Continuous, f);
                    let a = v.accel[i][k];
                    b.add_row(
                        format!("aabs_p_{i}_{k}"),
                        f,
                        &[(al, 1.0), (a, -1.0)],
                        0.0,
                        f64::INFINITY,
                    );
                    b.add_row(
                        format!("aabs_n_{i}_{k}"),
                        f,
                        &[(al, 1.0), (a, 1.0)],
                        0.0,
                        f64::INFINITY,
                    );
                    obj.push((al, p.gamma_accel));
                    aa.push(Some(al));
                } else {
                    aa.push(None);
                }
                let turns = i != base || ctx.scenario.base_rotates;
                if heading_abs_given {
                    continue;
                }
                if turns && p.gamma_heading > 0.0 {
                    let tl = b.add_var(
                        format!("dpsiabs_{i}_{k}"),
                        0.0,
                        hmax,
                        VarKind::Continuous,
                        f,
                    );
                    let d = v.dpsi[i][k];
                    b.add_row(
                        format!("dpsiabs_p_{i}_{k}"),
                        f,
                        &[(tl, 1.0), (d, -1.0)],
                        0.0,
                        f64::INFINITY,
                    );
                    b.add_row(
                        format!("dpsiabs_n_{i}_{k}"),
                        f,
                        &[(tl, 1.0), (d, 1.0)],
                        0.0,
                        f64::INFINITY,
                    );
                    obj.push((tl, p.gamma_heading));
                    ha.push(Some(tl));
                } else {
                    ha.push(None);
                }
            }
            v.accel_abs.push(aa);
            if !heading_abs_given {
                v.dpsi_abs.push(ha);
            }
        }
        b.set_objective(Sense::Minimize, &obj, 0.0);
        Ok(())
    }
}
