//! Family `heading_increments`: ψ = Ψᵀ b_ori, wrap-around and increment bounds (`const:disc_1`–`const:ori_increment2`).
//!
//! Per robot and input step k in 0..N̄, with ψ(k) = Σ_g ψ̂_g b_ori(i,k,g) as an explicit variable and
//! Δψ(k) = ψ(k+1) − ψ(k):
//! - `const:disc_1`: Δψ ≤ π + M·b₁, `const:disc_2`: −Δψ ≤ π + M·b₂ (M = max Δψ − π = π − 2π/n_ψ);
//! - `const:disc_3` **corrected** (`docs/design.md`): Δψ̄ = Δψ − 2π·b₁ + 2π·b₂. The paper prints
//!   Δψ̄ = Δψ − 2π(1−b₁) + 2π(1−b₂), which is inverted against `const:disc_1/2` (with b₁ = b₂ = 0, the
//!   no-wrap case, it would shift by ±2π); so 330° → 0° gives Δψ = −330°, b₂ = 1, Δψ̄ = +30°;
//! - `const:ori_increment1/2`: Δψ̄ in [Δψ_min, Δψ_max], as the variable's bounds.
//!
//! |Δψ̄| for the cost is added by the `cost` family.
//!
//! With [`HeadingEncoding::Adjacency`] (a tighter, equivalent encoding) no ψ, Δψ̄ or wrap variables
//! exist: a heading g' at k+1 is allowed only if the heading at k is within the increment bounds of it,
//! `b_ori(k+1,g') ≤ Σ_{g ∈ adj(g')} b_ori(k,g)`, and the cost's |Δψ̄| is
//! `τ ≥ |Δψ̄(g,g')|·(b_ori(k,g) + b_ori(k+1,g') − 1)` for every allowed pair (this family then creates τ).
//!
//! With [`HeadingEncoding::Flow`] (the ideal formulation of the heading sequence) no ψ, Δψ̄ or wrap
//! variables exist either: the headings of robot i over the steps form a network flow of one unit,
//! with one continuous arc z(k,g,g') ≥ 0 for every transition from a heading g the robot can have at k
//! to a heading g' it can have at k+1 whose wrapped increment Δψ̄(g,g') lies in [Δψ_min, Δψ_max]:
//! `Σ_g' z(k,g,g') = b_ori(k,g)` and `Σ_g z(k,g,g') = b_ori(k+1,g')`. With one-hot b_ori exactly the
//! arc of the plan's transition carries 1. The cost's |Δψ̄| is the equality
//! `τ = Σ_(g,g') |Δψ̄(g,g')|·z(k,g,g')` (this family creates τ; none where every arc costs 0, as for a
//! base that does not rotate). Every vertex of the relaxation of these rows has integral b_ori and z
//! (a flow polytope), so the heading part relaxes to its convex hull.

use super::bigm::{add_indicator_le, Indicator};
use super::{
    Assignment, ConstraintFamily, EncodeError, FormulationContext, FormulationError,
    HeadingEncoding, Variables,
};
use crate::ir::{VarId, VarKind};
use crate::plan::{wrap_angle, AgentState, Plan};
use std::f64::consts::PI;

/// The `heading_increments` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct HeadingIncrements;

impl ConstraintFamily for HeadingIncrements {
    fn name(&self) -> &str {
        "heading_increments"
    }

    fn required(&self) -> bool {
        true
    }

    /// ψ, Δψ̄ and the wrap binaries from the plan's heading indices, or the transition arcs of
    /// [`HeadingEncoding::Flow`] (nothing with [`HeadingEncoding::Adjacency`]; the `cost` family
    /// writes |Δψ̄|).
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for (i, a) in plan.agents.iter().enumerate() {
            for (k, arcs) in v.heading_arcs.get(i).into_iter().flatten().enumerate() {
                let (from, to) = (a.states[k].heading_index, a.states[k + 1].heading_index);
                for &(g, g2, z) in arcs {
                    out.set(z, if (g, g2) == (from, to) { 1.0 } else { 0.0 });
                }
            }
            for (k, s) in a.states.iter().enumerate() {
                if let Some(&id) = v.psi.get(i).and_then(|p| p.get(k)) {
                    let g = v.heading[i][k].len().max(1) as f64;
                    out.set(id, 2.0 * PI * s.heading_index as f64 / g);
                }
            }
            for k in 0..v.steps {
                let (raw, wrapped) = heading_increment(v, i, k, &a.states[k], &a.states[k + 1]);
                if let Some(&id) = v.dpsi.get(i).and_then(|d| d.get(k)) {
                    out.set(id, wrapped);
                }
                if let Some(&(b1, b2)) = v.wrap.get(i).and_then(|w| w.get(k)) {
                    out.set(b1, if raw > PI + 1e-9 { 1.0 } else { 0.0 });
                    out.set(b2, if raw < -PI - 1e-9 { 1.0 } else { 0.0 });
                }
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        match ctx.options.heading {
            HeadingEncoding::Adjacency => return add_adjacency(self.name(), ctx),
            HeadingEncoding::Flow => return add_flow(self.name(), ctx),
            HeadingEncoding::Wrap => {}
        }
        let s = ctx.scenario;
        let p = &s.params;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let n = v.steps;
        let psi_max = s.heading_angle(p.orientations.saturating_sub(1));
        for i in 0..v.n_agents {
            let mut psi = Vec::with_capacity(n + 1);
            for k in 0..=n {
                let hk = &v.heading[i][k];
                // Bounds from the heading binaries' own bounds (fixed headings give a fixed ψ).
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for (g, &h) in hk.iter().enumerate() {
                    if b.var(h).is_some_and(|var| var.upper > 0.5) {
                        let a = s.heading_angle(g);
                        lo = lo.min(a);
                        hi = hi.max(a);
                    }
                }
                if lo > hi {
                    (lo, hi) = (0.0, psi_max);
                }
                let ps = b.add_var(format!("psi_{i}_{k}"), lo, hi, VarKind::Continuous, f);
                let mut row = vec![(ps, 1.0)];
                row.extend(
                    hk.iter()
                        .enumerate()
                        .map(|(g, &h)| (h, -s.heading_angle(g)))
                        .filter(|&(_, c)| c != 0.0),
                );
                b.add_row(format!("psi_def_{i}_{k}"), f, &row, 0.0, 0.0);
                psi.push(ps);
            }
            let mut dpsi = Vec::with_capacity(n);
            let mut wrap = Vec::with_capacity(n);
            for k in 0..n {
                let d = b.add_var(
                    format!("dpsibar_{i}_{k}"),
                    p.heading_step_min,
                    p.heading_step_max,
                    VarKind::Continuous,
                    f,
                );
                let b1 = b.add_var(format!("bdisc1_{i}_{k}"), 0.0, 1.0, VarKind::Binary, f);
                let b2 = b.add_var(format!("bdisc2_{i}_{k}"), 0.0, 1.0, VarKind::Binary, f);
                let delta = [(psi[k + 1], 1.0), (psi[k], -1.0)];
                // const:disc_1: Δψ ≤ π unless b1; const:disc_2: −Δψ ≤ π unless b2.
                add_indicator_le(
                    b,
                    format!("disc1_{i}_{k}"),
                    f,
                    &delta,
                    PI,
                    &[Indicator::off(b1)],
                )?;
                let neg = [(psi[k + 1], -1.0), (psi[k], 1.0)];
                add_indicator_le(
                    b,
                    format!("disc2_{i}_{k}"),
                    f,
                    &neg,
                    PI,
                    &[Indicator::off(b2)],
                )?;
                // const:disc_3 (corrected): Δψ̄ = Δψ − 2π b1 + 2π b2.
                b.add_row(
                    format!("disc3_{i}_{k}"),
                    f,
                    &[
                        (d, 1.0),
                        (psi[k + 1], -1.0),
                        (psi[k], 1.0),
                        (b1, 2.0 * PI),
                        (b2, -2.0 * PI),
                    ],
                    0.0,
                    0.0,
                );
                // Valid: both wraps at once would leave Δψ̄ = Δψ, never needed.
                b.add_row(
                    format!("disc_excl_{i}_{k}"),
                    f,
                    &[(b1, 1.0), (b2, 1.0)],
                    f64::NEG_INFINITY,
                    1.0,
                );
                dpsi.push(d);
                wrap.push((b1, b2));
            }
            v.psi.push(psi);
            v.dpsi.push(dpsi);
            v.wrap.push(wrap);
        }
        Ok(())
    }
}

/// The raw and the wrapped heading increment of agent `i` from state `s` (step `k`) to `next`, on
/// the formulation's heading grid.
pub(super) fn heading_increment(
    v: &Variables,
    i: usize,
    k: usize,
    s: &AgentState,
    next: &AgentState,
) -> (f64, f64) {
    let g = v.heading[i][k].len().max(1) as f64;
    let raw = 2.0 * PI * (next.heading_index as f64 - s.heading_index as f64) / g;
    (raw, wrap_angle(raw))
}

fn add_adjacency(name: &str, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
    let s = ctx.scenario;
    let p = &s.params;
    let f = ctx.builder.family(name);
    let b = &mut *ctx.builder;
    let v = &mut *ctx.vars;
    let n_psi = p.orientations;
    let hmax = p.heading_step_max.abs().max(p.heading_step_min.abs());
    // step(g, g2): the wrapped increment from heading g to g2, if allowed.
    let step = |g: usize, g2: usize| -> Option<f64> {
        let d = wrap_angle(s.heading_angle(g2) - s.heading_angle(g));
        (d >= p.heading_step_min - 1e-9 && d <= p.heading_step_max + 1e-9).then_some(d)
    };
    let live = |b: &crate::ir::ModelBuilder, id| b.var(id).is_some_and(|x| x.upper > 0.5);
    for i in 0..v.n_agents {
        let mut taus = Vec::with_capacity(v.steps);
        for k in 0..v.steps {
            for g2 in 0..n_psi {
                let to = v.heading[i][k + 1][g2];
                if !live(b, to) {
                    continue;
                }
                let mut row = vec![(to, 1.0)];
                row.extend(
                    (0..n_psi)
                        .filter(|&g| step(g, g2).is_some())
                        .map(|g| (v.heading[i][k][g], -1.0)),
                );
                b.add_row(format!("adj_{i}_{k}_{g2}"), f, &row, f64::NEG_INFINITY, 0.0);
            }
            let tau = b.add_var(
                format!("dpsiabs_{i}_{k}"),
                0.0,
                hmax,
                VarKind::Continuous,
                f,
            );
            for g in 0..n_psi {
                let from = v.heading[i][k][g];
                if !live(b, from) {
                    continue;
                }
                for g2 in 0..n_psi {
                    let to = v.heading[i][k + 1][g2];
                    let Some(d) = step(g, g2) else { continue };
                    if d.abs() < 1e-12 || !live(b, to) {
                        continue;
                    }
                    let c = d.abs();
                    b.add_row(
                        format!("adj_cost_{i}_{k}_{g}_{g2}"),
                        f,
                        &[(tau, 1.0), (from, -c), (to, -c)],
                        -c,
                        f64::INFINITY,
                    );
                }
            }
            taus.push(Some(tau));
        }
        v.dpsi_abs.push(taus);
    }
    Ok(())
}

/// The wrapped increment from heading `g` to `g2` on the grid of `s`, if the increment bounds allow it.
fn allowed_step(s: &crate::scenario::Scenario, g: usize, g2: usize) -> Option<f64> {
    let p = &s.params;
    let d = wrap_angle(s.heading_angle(g2) - s.heading_angle(g));
    (d >= p.heading_step_min - 1e-9 && d <= p.heading_step_max + 1e-9).then_some(d)
}

fn add_flow(name: &str, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
    let s = ctx.scenario;
    let p = &s.params;
    let f = ctx.builder.family(name);
    let b = &mut *ctx.builder;
    let v = &mut *ctx.vars;
    let n_psi = p.orientations;
    let hmax = p.heading_step_max.abs().max(p.heading_step_min.abs());
    let live = |b: &crate::ir::ModelBuilder, id| b.var(id).is_some_and(|x| x.upper > 0.5);
    for i in 0..v.n_agents {
        let mut taus = Vec::with_capacity(v.steps);
        let mut arcs_i = Vec::with_capacity(v.steps);
        for k in 0..v.steps {
            let mut arcs = Vec::new();
            let mut cost = Vec::new();
            let from_live: Vec<usize> = (0..n_psi)
                .filter(|&g| live(b, v.heading[i][k][g]))
                .collect();
            let to_live: Vec<usize> = (0..n_psi)
                .filter(|&g| live(b, v.heading[i][k + 1][g]))
                .collect();
            for &g in &from_live {
                for &g2 in &to_live {
                    let Some(d) = allowed_step(s, g, g2) else {
                        continue;
                    };
                    let z = b.add_var(
                        format!("zhead_{i}_{k}_{g}_{g2}"),
                        0.0,
                        1.0,
                        VarKind::Continuous,
                        f,
                    );
                    if d.abs() > 1e-12 {
                        cost.push((z, -d.abs()));
                    }
                    arcs.push((g, g2, z));
                }
            }
            // Σ_g' z(k,g,g') = b(k,g) for every heading g possible at k; Σ_g z(k,g,g') = b(k+1,g')
            // likewise (a heading with no arc is forced to 0 by its row).
            for &g in &from_live {
                let mut row: Vec<(VarId, f64)> = arcs
                    .iter()
                    .filter(|a| a.0 == g)
                    .map(|a| (a.2, 1.0))
                    .collect();
                row.push((v.heading[i][k][g], -1.0));
                b.add_row(format!("flow_out_{i}_{k}_{g}"), f, &row, 0.0, 0.0);
            }
            for &g2 in &to_live {
                let mut row: Vec<(VarId, f64)> = arcs
                    .iter()
                    .filter(|a| a.1 == g2)
                    .map(|a| (a.2, 1.0))
                    .collect();
                row.push((v.heading[i][k + 1][g2], -1.0));
                b.add_row(format!("flow_in_{i}_{k}_{g2}"), f, &row, 0.0, 0.0);
            }
            if cost.is_empty() {
                taus.push(None);
            } else {
                let tau = b.add_var(
                    format!("dpsiabs_{i}_{k}"),
                    0.0,
                    hmax,
                    VarKind::Continuous,
                    f,
                );
                cost.push((tau, 1.0));
                b.add_row(format!("flow_cost_{i}_{k}"), f, &cost, 0.0, 0.0);
                taus.push(Some(tau));
            }
            arcs_i.push(arcs);
        }
        v.dpsi_abs.push(taus);
        v.heading_arcs.push(arcs_i);
    }
    Ok(())
}
