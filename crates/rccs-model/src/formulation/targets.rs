//! Family `targets`: the leader visits every target, and the horizon N (`const:target_1`, `const:target_2`, `eq:cost`'s N).
//!
//! For every target e and step k: `b_tar(e,k) ⇒ r_leader(k) ∈ T_e` (the original target polygon, one
//! indicator row per side), `Σ_k b_tar(e,k) = 1`, and `N ≥ Σ_k k·b_tar(e,k)` with N an integer in
//! [0, N̄].
//!
//! Valid pruning (no feasible plan is cut): a visit at step k is impossible when the target is farther
//! from the leader's start than the longest distance a robot starting at rest (or at its initial
//! speed, [`InitialState`](super::InitialState)) can cover in k steps
//! (accelerating at a_max up to ξ_max: Σ_m T(ξ(m) + ξ(m+1))/2); those b_tar columns are not created,
//! and N's lower bound is the earliest possible visit of the farthest target. A target no step can reach
//! leaves `Σ_k b_tar(e,k) = 1` with no columns: the MILP is infeasible, as it should be.

use super::bigm::{add_indicator_le, clean, Indicator};
use super::{
    Assignment, ConstraintFamily, DecodeContext, EncodeError, FormulationContext, FormulationError,
};
use crate::ir::VarKind;
use crate::plan::Plan;
use crate::scenario::Scenario;

/// The `targets` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct Targets;

/// Longest distance a robot starting at rest can cover in `k` steps, for k = 0..=N̄.
pub fn reach_by_step(scenario: &Scenario) -> Vec<f64> {
    reach_by_step_from(scenario, 0.0)
}

/// Longest distance a robot starting at speed `speed0` can cover in `k` steps, for k = 0..=N̄.
pub fn reach_by_step_from(scenario: &Scenario, speed0: f64) -> Vec<f64> {
    let p = &scenario.params;
    let t = p.sampling_period;
    let mut out = vec![0.0];
    let (mut xi, mut dist) = (speed0.clamp(0.0, p.speed_max), 0.0f64);
    for _ in 0..p.max_horizon {
        let next = (xi + p.accel_max.max(0.0) * t).min(p.speed_max);
        dist += t * (xi + next) / 2.0;
        xi = next;
        out.push(dist);
    }
    out
}

/// For each target, the steps at which the leader can possibly be inside it.
pub fn possible_visit_steps(scenario: &Scenario) -> Vec<Vec<usize>> {
    possible_visit_steps_from(scenario, 0.0)
}

/// [`possible_visit_steps`] for a leader that starts at speed `speed0`.
pub fn possible_visit_steps_from(scenario: &Scenario, speed0: f64) -> Vec<Vec<usize>> {
    let reach = reach_by_step_from(scenario, speed0);
    let start = scenario.agents[scenario.leader_index()].position;
    scenario
        .targets
        .iter()
        .map(|t| {
            let d = t.distance(start);
            (0..reach.len()).filter(|&k| d <= reach[k] + 1e-9).collect()
        })
        .collect()
}

impl ConstraintFamily for Targets {
    fn name(&self) -> &str {
        "targets"
    }

    fn required(&self) -> bool {
        true
    }

    /// The visit step of every target (its largest b_tar; N̄ when it has no column) and the mission
    /// horizon N, the last visit.
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let n = ctx.vars.steps;
        plan.target_visits = ctx
            .vars
            .target
            .iter()
            .map(|cols| {
                cols.iter()
                    .enumerate()
                    .filter_map(|(k, c)| c.map(|id| (k, ctx.value(id))))
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .map_or(n, |(k, _)| k)
            })
            .collect();
        plan.horizon = plan.target_visits.iter().copied().max().unwrap_or(0);
    }

    /// The visit binaries and the horizon N.
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for (e, cols) in v.target.iter().enumerate() {
            for (k, c) in cols.iter().enumerate() {
                if let Some(id) = *c {
                    out.set(id, if plan.target_visits[e] == k { 1.0 } else { 0.0 });
                }
            }
        }
        if let Some(h) = v.horizon {
            out.set(h, plan.horizon as f64);
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let s = ctx.scenario;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let leader = s.leader_index();
        let possible =
            possible_visit_steps_from(s, v.initial_speed.get(leader).copied().unwrap_or(0.0));
        let earliest = possible
            .iter()
            .map(|ks| ks.first().copied().unwrap_or(v.steps))
            .max()
            .unwrap_or(0);
        let horizon = b.add_var("N", earliest as f64, v.steps as f64, VarKind::Integer, f);
        v.horizon = Some(horizon);
        for (e, target) in s.targets.iter().enumerate() {
            let mut cols = vec![None; v.steps + 1];
            let mut once = Vec::new();
            let mut weighted = vec![(horizon, 1.0)];
            for &k in &possible[e] {
                let bt = b.add_var(format!("btar_{e}_{k}"), 0.0, 1.0, VarKind::Binary, f);
                for (si, h) in target.half_spaces().iter().enumerate() {
                    let terms: Vec<_> = [
                        (v.rx[leader][k], clean(h.normal.x)),
                        (v.ry[leader][k], clean(h.normal.y)),
                    ]
                    .into_iter()
                    .filter(|t| t.1 != 0.0)
                    .collect();
                    add_indicator_le(
                        b,
                        format!("target_{e}_{k}_{si}"),
                        f,
                        &terms,
                        h.offset,
                        &[Indicator::on(bt)],
                    )?;
                }
                once.push((bt, 1.0));
                if k > 0 {
                    weighted.push((bt, -(k as f64)));
                }
                cols[k] = Some(bt);
            }
            b.add_row(format!("target_once_{e}"), f, &once, 1.0, 1.0);
            b.add_row(format!("horizon_{e}"), f, &weighted, 0.0, f64::INFINITY);
            v.target.push(cols);
        }
        Ok(())
    }
}
