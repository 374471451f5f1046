//! Family `line_of_sight`: an active link's segment misses every obstacle (`const:LOS`), in three encodings.
//!
//! LOS rows apply to every unordered pair {a, b} that can hold a link in either direction, at every step,
//! for every (original, not grown) obstacle:
//! - [`LosEncoding::SeparatingLines`] (default, safe): a direction set U (the n_ψ grid directions plus
//!   the obstacle's face normals not already among them); for each u a binary λ_u with
//!   `u·r_a ≥ h(u)` and `u·r_b ≥ h(u)` when λ_u = 1, h(u) the obstacle's support function; and
//!   `Σ_u λ_u ≥ b_con` for each direction of the pair. Both endpoints lie beyond a line that has the
//!   whole obstacle on its other side, so the segment provably misses it.
//! - [`LosEncoding::Faces`] (safe): the same with U = the obstacle's face normals.
//! - [`LosEncoding::Sampled`] (unsafe, the paper's reference \[EJC\]): points at λ = t/(n+1) along the
//!   segment, each outside the obstacle through one of its faces (one binary per point and face).
//!
//! Directions that no position in the endpoints' bounds can satisfy are not created.
//!
//! With [`LinkWindow::Rotation`] (the default) the separating line a safe encoding picks for a pair
//! at step k < N̄ must also have both ends beyond it at kT + Δt, after the rotation window (rows
//! `los_dt_*`, the positions from [`super::segments::window_point`]): the link's line of sight
//! stays clear through the turn. `sampled` (unsafe) gets no such rows.

use super::bigm::{add_indicator_ge, clean, out_of_reach, Indicator, PRUNE_TOL};
use super::segments::{combine, window_fraction, window_point};
use super::{
    grid_directions, ConstraintFamily, FormulationContext, FormulationError, InitialCheck,
    LinkWindow, LosEncoding,
};
use crate::geometry::{ConvexPolygon, Vec2};
use crate::ir::{VarId, VarKind};
use crate::scenario::Scenario;
use std::collections::BTreeSet;

/// The `line_of_sight` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct LineOfSight;

/// The separating directions of `obstacle` under `encoding` (`None` for `sampled`), with h(u).
pub fn separating_directions(
    scenario: &Scenario,
    obstacle: &ConvexPolygon,
    encoding: LosEncoding,
) -> Option<Vec<(Vec2, f64)>> {
    let normals: Vec<Vec2> = obstacle
        .half_spaces()
        .iter()
        .map(|h| Vec2::new(clean(h.normal.x), clean(h.normal.y)))
        .collect();
    let dirs: Vec<Vec2> = match encoding {
        LosEncoding::Sampled { .. } => return None,
        LosEncoding::Faces => normals,
        LosEncoding::SeparatingLines => {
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
    Some(dirs.into_iter().map(|u| (u, obstacle.support(u))).collect())
}

/// The unordered pairs {a, b} (a < b) that can hold a link in either direction.
pub fn linkable_pairs(links: impl Iterator<Item = (usize, usize)>) -> BTreeSet<(usize, usize)> {
    links.map(|(i, j)| (i.min(j), i.max(j))).collect()
}

impl ConstraintFamily for LineOfSight {
    fn name(&self) -> &str {
        "line_of_sight"
    }

    /// The chosen encoding must represent the segment between the k = 0 poses: some separating
    /// line of the direction set with both ends beyond it, or every sampled point outside.
    fn check_initial_link(
        &self,
        check: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        let (s, los) = (check.scenario, check.options.los);
        let (ri, rj) = (s.agents[from].position, s.agents[to].position);
        for (c, obstacle) in s.obstacles.iter().enumerate() {
            match separating_directions(s, obstacle, los) {
                Some(dirs) => {
                    if !dirs
                        .iter()
                        .any(|&(u, h)| u.dot(&ri) >= h - PRUNE_TOL && u.dot(&rj) >= h - PRUNE_TOL)
                    {
                        return Err(format!(
                            "no separating line of the {los:?} LOS encoding has both ends beyond obstacles[{c}]"
                        ));
                    }
                }
                None => {
                    if let LosEncoding::Sampled { points } = los {
                        for t in 1..=points {
                            let lam = t as f64 / (points + 1) as f64;
                            let p = ri * (1.0 - lam) + rj * lam;
                            if obstacle.signed_distance(p) < -PRUNE_TOL {
                                return Err(format!(
                                    "sampled point {t} of {points} lies inside obstacles[{c}]"
                                ));
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let s = ctx.scenario;
        let enc = ctx.options.los;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &*ctx.vars;
        let pairs = linkable_pairs(v.link.keys().copied());
        let window = ctx.options.links == LinkWindow::Rotation && v.lead.len() == v.n_agents;
        let lambda = window_fraction(s);
        for (c, obstacle) in s.obstacles.iter().enumerate() {
            let dirs = separating_directions(s, obstacle, enc);
            for &(pa, pb) in &pairs {
                for k in 0..=v.steps {
                    let links: Vec<VarId> = [v.link_var(pa, pb, k), v.link_var(pb, pa, k)]
                        .into_iter()
                        .flatten()
                        .collect();
                    let ends = [(v.rx[pa][k], v.ry[pa][k]), (v.rx[pb][k], v.ry[pb][k])];
                    let tag = format!("{pa}_{pb}_{c}_{k}");
                    match (&dirs, enc) {
                        (Some(dirs), _) => {
                            let mut chosen: Vec<(VarId, f64)> = Vec::new();
                            for (ui, &(u, h)) in dirs.iter().enumerate() {
                                let possible = ends
                                    .iter()
                                    .all(|&(x, y)| !out_of_reach(b, &[(x, u.x), (y, u.y)], h));
                                if !possible {
                                    continue;
                                }
                                let lam = b.add_var(
                                    format!("blos_{tag}_{ui}"),
                                    0.0,
                                    1.0,
                                    VarKind::Binary,
                                    f,
                                );
                                for (e, &(x, y)) in ends.iter().enumerate() {
                                    let terms: Vec<_> = [(x, u.x), (y, u.y)]
                                        .into_iter()
                                        .filter(|t| t.1 != 0.0)
                                        .collect();
                                    add_indicator_ge(
                                        b,
                                        format!("los_{tag}_{ui}_{e}"),
                                        f,
                                        &terms,
                                        h,
                                        &[Indicator::on(lam)],
                                    )?;
                                }
                                if window && k < v.steps {
                                    // The same line separates the ends reached at kT + Δt.
                                    for (e, &agent) in [pa, pb].iter().enumerate() {
                                        let (px, py) = window_point(v, agent, k, lambda);
                                        add_indicator_ge(
                                            b,
                                            format!("los_dt_{tag}_{ui}_{e}"),
                                            f,
                                            &combine(&[(&px, u.x), (&py, u.y)]),
                                            h,
                                            &[Indicator::on(lam)],
                                        )?;
                                    }
                                }
                                chosen.push((lam, 1.0));
                            }
                            for (li, &l) in links.iter().enumerate() {
                                let mut row = chosen.clone();
                                row.push((l, -1.0));
                                b.add_row(
                                    format!("los_pick_{tag}_{li}"),
                                    f,
                                    &row,
                                    0.0,
                                    f64::INFINITY,
                                );
                            }
                        }
                        (None, LosEncoding::Sampled { points }) => {
                            let faces = obstacle.half_spaces();
                            for t in 1..=points {
                                let lam = t as f64 / (points + 1) as f64;
                                let mut chosen: Vec<(VarId, f64)> = Vec::new();
                                for (fi, h) in faces.iter().enumerate() {
                                    let (nx, ny) = (clean(h.normal.x), clean(h.normal.y));
                                    let terms: Vec<_> = [
                                        (ends[0].0, (1.0 - lam) * nx),
                                        (ends[0].1, (1.0 - lam) * ny),
                                        (ends[1].0, lam * nx),
                                        (ends[1].1, lam * ny),
                                    ]
                                    .into_iter()
                                    .filter(|t| t.1 != 0.0)
                                    .collect();
                                    if out_of_reach(b, &terms, h.offset) {
                                        continue;
                                    }
                                    let mu = b.add_var(
                                        format!("blos_{tag}_p{t}_{fi}"),
                                        0.0,
                                        1.0,
                                        VarKind::Binary,
                                        f,
                                    );
                                    add_indicator_ge(
                                        b,
                                        format!("los_{tag}_p{t}_{fi}"),
                                        f,
                                        &terms,
                                        h.offset,
                                        &[Indicator::on(mu)],
                                    )?;
                                    chosen.push((mu, 1.0));
                                }
                                for (li, &l) in links.iter().enumerate() {
                                    let mut row = chosen.clone();
                                    row.push((l, -1.0));
                                    b.add_row(
                                        format!("los_pick_{tag}_p{t}_{li}"),
                                        f,
                                        &row,
                                        0.0,
                                        f64::INFINITY,
                                    );
                                }
                            }
                        }
                        (None, _) => {}
                    }
                }
            }
        }
        Ok(())
    }
}
