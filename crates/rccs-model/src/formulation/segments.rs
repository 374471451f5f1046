//! Family `collision`, variant safe between the samples (issue 20): every step's segment r(k) → r(k+1) clear of every grown obstacle, and every pair of robots clear over the whole step, not only at kT.
//!
//! A robot drives the straight segment r(k) → r(k+1) over step k, up to ξ_max·T = 0.88 m with the
//! paper's parameters, more than a 0.3 m wall is thick. Rows at the sample instants alone
//! (`eq:freeSpace` at kT, [`CollisionEncoding::Samples`]) let plans drive through thin walls, across
//! obstacle corners and through each other. This family's rows are sufficient conditions for the
//! whole motion, for k in 0..N̄ (the last step's end is covered as the end of step N̄ − 1):
//!
//! - **obstacles**, for every mobile robot i, step k and obstacle grown by the padded body G_c: one
//!   binary per direction u of a set U (see [`CollisionEncoding`]), with `u·r_i(k) ≥ h_G(u)` and
//!   `u·r_i(k+1) ≥ h_G(u)` when it is 1 (h_G the grown obstacle's support function), and at least
//!   one direction chosen. Both ends beyond a line that has the whole grown obstacle on its other
//!   side: the segment, and with it the padded body swept along it, misses the obstacle (the
//!   classical corner-cutting rows when U is the obstacle's face normals).
//! - **pairs**, for every pair i < j and step k: the robots' speeds change linearly over the step, so
//!   each position is a quadratic Bézier curve in the step fraction λ with control points r(k),
//!   r(k) + ℓ(k) and r(k+1), where ℓ(k) = (T/2)·ξ(k)·(cos ψ(k), sin ψ(k)) is the *lead* of step k;
//!   the relative position r_j − r_i is the Bézier curve of the differences of the control points.
//!   One binary per side (|Δx| ≥ s to the right or left, |Δy| ≥ s above or below), each enforcing
//!   its inequality at all three relative control points, at least one side chosen: a Bézier curve
//!   lies in the convex hull of its control points, so the pair stays apart over the whole step,
//!   both robots moving at the same time. With a constant speed over the step the middle point is
//!   the average of the ends and its row is implied: the rows only bite when a robot accelerates.
//! - **leads** ([`add_leads`], added by `dynamics` when the options need them): ℓ_x(i,k), ℓ_y(i,k)
//!   continuous, |ℓ| ≤ (T/2)·ξ_max, with `ℓ_x − (T/2)cos ψ_g·ξ(k) = 0` and
//!   `ℓ_y − (T/2)sin ψ_g·ξ(k) = 0` when `b_ori(i,k,g) = 1` (like the dynamics rows); 0 for the base
//!   and fixed at k = 0 (0 when the robot starts at rest, as every robot of a scenario does). They also give the positions at kT + Δt exactly
//!   ([`window_point`]), which the light-cone and line-of-sight rows of
//!   [`super::LinkWindow::Rotation`] use.
//! - the region: the free region is convex, so a segment whose ends are inside lies inside; the
//!   bounds of the position variables (set by `dynamics`) are enough.
//!
//! These rows imply the sample-instant rows of [`CollisionEncoding::Samples`] at every k ≥ 1, which
//! are therefore not written. The verifier's continuous checks
//! ([`crate::verify::ViolationKind::SweptObstacleCollision`],
//! [`crate::verify::ViolationKind::SweptRobotCollision`]) are the judge, with exact geometry.

use super::bigm::{add_indicator_ge, add_indicator_le, clean, out_of_reach, Indicator};
use super::{
    grid_directions, Assignment, CollisionEncoding, ConstraintFamily, FormulationContext,
    FormulationError, Variables,
};
use crate::geometry::{ConvexPolygon, Vec2};
use crate::ir::{FamilyId, ModelBuilder, VarId, VarKind};
use crate::plan::Plan;
use crate::scenario::Scenario;

/// The directions of the separating lines that may certify a step's segment against the grown
/// obstacle `grown`, with the grown obstacle's support value h_G(u): its face normals for
/// [`CollisionEncoding::Segments`], the n_ψ grid directions plus the face normals not among them for
/// [`CollisionEncoding::SegmentLines`] (`None` for [`CollisionEncoding::Samples`]).
///
/// ```
/// use rccs_model::formulation::{segments::segment_directions, CollisionEncoding};
/// use rccs_model::scenario::Scenario;
/// let s = Scenario::paper_4x3();
/// let grown = &s.grown_obstacles()[0];
/// let faces = segment_directions(&s, grown, CollisionEncoding::Segments).unwrap();
/// assert_eq!(faces.len(), 4); // a box grown by a square is a box
/// let lines = segment_directions(&s, grown, CollisionEncoding::SegmentLines).unwrap();
/// assert_eq!(lines.len(), 12); // its normals are on the 30° grid
/// ```
pub fn segment_directions(
    scenario: &Scenario,
    grown: &ConvexPolygon,
    encoding: CollisionEncoding,
) -> Option<Vec<(Vec2, f64)>> {
    let normals: Vec<Vec2> = grown
        .half_spaces()
        .iter()
        .map(|h| Vec2::new(clean(h.normal.x), clean(h.normal.y)))
        .collect();
    let dirs = match encoding {
        CollisionEncoding::Samples => return None,
        CollisionEncoding::Segments => normals,
        CollisionEncoding::SegmentLines => {
            let mut d: Vec<Vec2> = grid_directions(scenario)
                .into_iter()
                .map(|(c, s)| Vec2::new(c, s))
                .collect();
            for n in normals {
                if !d.iter().any(|u| (u - n).norm() < 1e-9) {
                    d.push(n);
                }
            }
            d
        }
    };
    Some(dirs.into_iter().map(|u| (u, grown.support(u))).collect())
}

/// The `collision` family's variant safe between the samples (the rows of the
/// [module docs](self)); the built-in [`super::collision::Collision`] runs it for
/// [`CollisionEncoding::Segments`] and [`CollisionEncoding::SegmentLines`]. As a family of its own
/// (named `collision`, a drop-in for [`super::FamilySet::replace`]) it uses its `encoding` field
/// and ignores the options' choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SweptCollision {
    /// The direction set of the obstacle rows ([`CollisionEncoding::Segments`] or
    /// [`CollisionEncoding::SegmentLines`]; `Samples` is treated as `Segments`).
    pub encoding: CollisionEncoding,
}

impl Default for SweptCollision {
    fn default() -> Self {
        SweptCollision {
            encoding: CollisionEncoding::Segments,
        }
    }
}

/// The terms `Σ c·x` of one linear expression.
pub type Terms = Vec<(VarId, f64)>;

/// One Bézier control point of a robot over step k: `(x terms, y terms)`.
type Point = ([(VarId, f64); 2], [(VarId, f64); 2]);

impl ConstraintFamily for SweptCollision {
    fn name(&self) -> &str {
        "collision"
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let encoding = match self.encoding {
            CollisionEncoding::Samples => CollisionEncoding::Segments,
            e => e,
        };
        let s = ctx.scenario;
        let side = s.body_side();
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let base = s.base_index();
        let n = v.steps;

        if v.lead.len() != v.n_agents {
            add_leads(b, f, v, s)?;
        }
        let leads = v.lead.clone();

        // Obstacles: both ends of every step's segment beyond one separating line.
        for i in 0..v.n_agents {
            if i == base {
                continue;
            }
            for (c, grown) in ctx.grown_obstacles.iter().enumerate() {
                let lines = segment_directions(s, grown, encoding).unwrap_or_default();
                for k in 0..n {
                    let ends = [(v.rx[i][k], v.ry[i][k]), (v.rx[i][k + 1], v.ry[i][k + 1])];
                    let mut chosen = Vec::new();
                    for (ui, &(u, h)) in lines.iter().enumerate() {
                        let terms = |(x, y): (VarId, VarId)| -> Vec<(VarId, f64)> {
                            [(x, u.x), (y, u.y)]
                                .into_iter()
                                .filter(|t| t.1 != 0.0)
                                .collect()
                        };
                        if ends.iter().any(|&e| out_of_reach(b, &terms(e), h)) {
                            continue; // no position within the bounds is beyond this line
                        }
                        let bl = b.add_var(
                            format!("bseg_{i}_{c}_{k}_{ui}"),
                            0.0,
                            1.0,
                            VarKind::Binary,
                            f,
                        );
                        for (e, &end) in ends.iter().enumerate() {
                            add_indicator_ge(
                                b,
                                format!("seg_{i}_{c}_{k}_{ui}_{e}"),
                                f,
                                &terms(end),
                                h,
                                &[Indicator::on(bl)],
                            )?;
                        }
                        chosen.push((bl, 1.0));
                    }
                    b.add_row(
                        format!("seg_any_{i}_{c}_{k}"),
                        f,
                        &chosen,
                        1.0,
                        f64::INFINITY,
                    );
                }
            }
        }

        // Pairs: the three relative control points of every step beyond one side.
        let point = |i: usize, k: usize, which: usize| -> Point {
            match which {
                0 => (
                    [(v.rx[i][k], 1.0), (v.rx[i][k], 0.0)],
                    [(v.ry[i][k], 1.0), (v.ry[i][k], 0.0)],
                ),
                1 => (
                    [(v.rx[i][k], 1.0), (leads[i][k].0, 1.0)],
                    [(v.ry[i][k], 1.0), (leads[i][k].1, 1.0)],
                ),
                _ => (
                    [(v.rx[i][k + 1], 1.0), (v.rx[i][k + 1], 0.0)],
                    [(v.ry[i][k + 1], 1.0), (v.ry[i][k + 1], 0.0)],
                ),
            }
        };
        for k in 0..n {
            for i in 0..v.n_agents {
                for j in (i + 1)..v.n_agents {
                    let mut chosen = Vec::new();
                    // (tag, axis: 0 = x, 1 = y, sign of r_i − r_j)
                    for (tag, axis, sign) in [
                        ("xp", 0, 1.0),
                        ("xn", 0, -1.0),
                        ("yp", 1, 1.0),
                        ("yn", 1, -1.0),
                    ] {
                        let rows: Vec<Vec<(VarId, f64)>> = (0..3)
                            .map(|w| {
                                let (pi, pj) = (point(i, k, w), point(j, k, w));
                                let (ti, tj) = if axis == 0 {
                                    (pi.0, pj.0)
                                } else {
                                    (pi.1, pj.1)
                                };
                                let mut t: Vec<(VarId, f64)> = Vec::new();
                                for &(var, c) in &ti {
                                    push_term(&mut t, var, sign * c);
                                }
                                for &(var, c) in &tj {
                                    push_term(&mut t, var, -sign * c);
                                }
                                t
                            })
                            .collect();
                        if rows.iter().any(|t| out_of_reach(b, t, side)) {
                            continue;
                        }
                        let bs = b.add_var(
                            format!("bsweep_{i}_{j}_{k}_{tag}"),
                            0.0,
                            1.0,
                            VarKind::Binary,
                            f,
                        );
                        for (w, t) in rows.iter().enumerate() {
                            add_indicator_ge(
                                b,
                                format!("sweep_{i}_{j}_{k}_{tag}_{w}"),
                                f,
                                t,
                                side,
                                &[Indicator::on(bs)],
                            )?;
                        }
                        chosen.push((bs, 1.0));
                    }
                    b.add_row(
                        format!("sweep_any_{i}_{j}_{k}"),
                        f,
                        &chosen,
                        1.0,
                        f64::INFINITY,
                    );
                }
            }
        }
        Ok(())
    }
}

/// Adds the leads ℓ(i, k) = (T/2)·ξ(k)·(cos ψ(k), sin ψ(k)) of every agent and step k in 0..N̄ to
/// the model, tagged with `family`, and records them in [`Variables::lead`]: continuous,
/// |ℓ| ≤ (T/2)·ξ_max (0 for the base; fixed at k = 0, to 0 from rest or to the
/// [`InitialState`](super::InitialState)'s speed along the initial heading), with `ℓ_x − (T/2)cos ψ_g·ξ(k) = 0` and
/// `ℓ_y − (T/2)sin ψ_g·ξ(k) = 0` when `b_ori(i,k,g) = 1`. `dynamics` calls it when the options
/// need leads ([`super::FormulationOptions::needs_leads`]); [`SweptCollision`] when no family has.
pub fn add_leads(
    b: &mut ModelBuilder,
    family: FamilyId,
    v: &mut Variables,
    s: &Scenario,
) -> Result<(), FormulationError> {
    let p = &s.params;
    let half_t = p.sampling_period / 2.0;
    let lead_max = half_t * p.speed_max;
    let base = s.base_index();
    let dirs = grid_directions(s);
    let mut leads: Vec<Vec<(VarId, VarId)>> = Vec::with_capacity(v.n_agents);
    for i in 0..v.n_agents {
        let mut row = Vec::with_capacity(v.steps);
        for k in 0..v.steps {
            let bound = if i == base || k == 0 { 0.0 } else { lead_max };
            // At k = 0 the lead is data: (T/2)·ξ(0)·(cos ψ(0), sin ψ(0)), 0 from rest.
            let (cx, cy) = if i != base && k == 0 {
                let l0 = half_t * v.initial_speed.get(i).copied().unwrap_or(0.0);
                let psi = s.heading_angle(s.agents[i].heading_index);
                (clean(l0 * psi.cos()), clean(l0 * psi.sin()))
            } else {
                (0.0, 0.0)
            };
            let lx = b.add_var(
                format!("lead_x_{i}_{k}"),
                cx - bound,
                cx + bound,
                VarKind::Continuous,
                family,
            );
            let ly = b.add_var(
                format!("lead_y_{i}_{k}"),
                cy - bound,
                cy + bound,
                VarKind::Continuous,
                family,
            );
            if bound > 0.0 {
                for (g, &(c, sn)) in dirs.iter().enumerate() {
                    let on = [Indicator::on(v.heading[i][k][g])];
                    for (axis, l, coef) in [("x", lx, c), ("y", ly, sn)] {
                        let terms = [(l, 1.0), (v.speed[i][k], -half_t * coef)];
                        let terms: Vec<_> = terms.into_iter().filter(|t| t.1 != 0.0).collect();
                        add_indicator_le(
                            b,
                            format!("lead_{axis}_up_{i}_{k}_{g}"),
                            family,
                            &terms,
                            0.0,
                            &on,
                        )?;
                        add_indicator_ge(
                            b,
                            format!("lead_{axis}_lo_{i}_{k}_{g}"),
                            family,
                            &terms,
                            0.0,
                            &on,
                        )?;
                    }
                }
            }
            row.push((lx, ly));
        }
        leads.push(row);
    }
    v.lead = leads;
    Ok(())
}

/// Writes the leads ℓ(k) = (T/2)·ξ(k)·(cos ψ(k), sin ψ(k)) of the plan's states (nothing when the
/// formulation has none).
pub fn encode_leads(plan: &Plan, out: &mut Assignment<'_>) {
    let v = out.vars;
    for (i, leads) in v.lead.iter().enumerate() {
        let Some(states) = plan.agents.get(i).map(|a| &a.states) else {
            continue;
        };
        for (k, &(lx, ly)) in leads.iter().enumerate() {
            if let Some(st) = states.get(k) {
                let l = plan.sampling_period / 2.0 * st.speed;
                out.set(lx, l * st.heading.cos());
                out.set(ly, l * st.heading.sin());
            }
        }
    }
}

/// The step fraction λ = Δt/T of the instant kT + Δt (clamped to [0, 1]).
pub fn window_fraction(s: &Scenario) -> f64 {
    let l = s.params.rotation_delay / s.params.sampling_period;
    if l.is_finite() {
        l.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// The position of agent `i` at kT + λT (k < N̄) as linear terms `(x terms, y terms)` of the
/// step's Bézier control points: (1 − λ²)·r(k) + 2λ(1 − λ)·ℓ(k) + λ²·r(k+1), exact for the
/// plan's motion (ξ(k)τ + a(k)τ²/2 along ψ(k)). Needs the leads ([`Variables::lead`]).
pub fn window_point(v: &Variables, i: usize, k: usize, lambda: f64) -> (Terms, Terms) {
    let (w0, w1, w2) = (
        1.0 - lambda * lambda,
        2.0 * lambda * (1.0 - lambda),
        lambda * lambda,
    );
    let (lx, ly) = v.lead[i][k];
    let axis = |r: &Vec<Vec<VarId>>, l: VarId| {
        let mut t = Vec::new();
        push_term(&mut t, r[i][k], w0);
        push_term(&mut t, l, w1);
        push_term(&mut t, r[i][k + 1], w2);
        t
    };
    (axis(&v.rx, lx), axis(&v.ry, ly))
}

/// `Σ c·(x terms) + Σ d·(y terms)` as one row's terms.
pub(crate) fn combine(parts: &[(&[(VarId, f64)], f64)]) -> Vec<(VarId, f64)> {
    let mut t = Vec::new();
    for (terms, scale) in parts {
        for &(var, c) in *terms {
            push_term(&mut t, var, clean(c * scale));
        }
    }
    t
}

/// Adds `c·var` to a row's terms, merging a repeated variable and dropping zeros.
fn push_term(terms: &mut Vec<(VarId, f64)>, var: VarId, c: f64) {
    if c == 0.0 {
        return;
    }
    if let Some(t) = terms.iter_mut().find(|t| t.0 == var) {
        t.1 += c;
        if t.1 == 0.0 {
            terms.retain(|t| t.0 != var);
        }
    } else {
        terms.push((var, c));
    }
}
