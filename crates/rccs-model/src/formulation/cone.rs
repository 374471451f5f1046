//! Family `light_cone`: the receiver inside the transmitter's shrunk cone polytope (`const:cone` + rotation compensation).
//!
//! For every candidate link i → j, step k and heading g of the transmitter, each side s of the cone
//! polytope C̄_g = C_g ∼ B_d (the inscribed polytope of [`crate::geometry::LightCone`], every side moved inward by
//! d = ξ_max·Δt; see [`crate::geometry::LightCone::shrunk_polytope`]) gives the row
//! `P_s·(r_j − r_i) ≤ q_s`, enforced when `b_ori(i,k,g) = 1` and `b_con(i→j,k) = 1`, each with its own
//! smallest M from the region bounds.
//!
//! The shrink by d covers the receiver's motion during the rotation window [kT, kT + Δt], not the
//! transmitter's. With [`LinkWindow::Rotation`] (the default) every link of step k < N̄ also gets the
//! rows of the **unshrunk** polytope C_g at the positions both robots reach at kT + Δt
//! ([`super::segments::window_point`], exact through the step's lead), under the same indicators:
//! `P_s·(r_j(kT + Δt) − r_i(kT + Δt)) ≤ q_s` (rows `cone_dt_*`). The polytope is inscribed in the
//! true sector, so the receiver is in the transmitter's cone after the turn. They are not written
//! where the rows at kT already imply them: for the base (it does not move; the receiver moves at
//! most ξ_max·Δt = d) and at k = 0 when the two robots, starting from rest, move at most d together
//! (2·a_max·Δt²/2 ≤ d; 0.1 m against 0.22 m with the paper's values).
//!
//! # Two encodings ([`ConeEncoding`])
//!
//! - [`ConeEncoding::BigM`]: the rows above, switched by the pair (b_ori, b_con).
//! - [`ConeEncoding::Hull`]: the disjunction "no link, or a link and for the transmitter's heading g
//!   the receiver in C̄_g" in disaggregated form. Per link i → j and step k, a weight
//!   w_g ∈ [0, 1] per heading g the transmitter can have (w_g = b_ori(i,k,g)·b_con at integer points:
//!   `w_g ≤ b_ori(i,k,g)`, `Σ_g w_g = b_con`), the relative position split
//!   `r_j − r_i = Σ_g d_g + d_∅` with `P_s·d_g ≤ q_s·w_g` for every side s of C̄_g (d_g = 0 when
//!   w_g = 0: the polytope is bounded) and d_∅ within the box of possible relative positions scaled by
//!   1 − b_con. At integer points exactly the active heading's d_g is r_j − r_i, so the plans are
//!   those of the big-M rows.
//!   The rows at kT + Δt ([`LinkWindow::Rotation`]) are big-M rows in both encodings.

use super::bigm::{add_indicator_le, clean, Indicator, PRUNE_TOL};
use super::segments::{combine, window_fraction, window_point};
use super::{
    Assignment, ConstraintFamily, EncodeError, FormulationContext, FormulationError, InitialCheck,
    LinkWindow,
};
use crate::geometry::{HalfSpace, Vec2};
use crate::ir::{FamilyId, ModelBuilder, VarId, VarKind};
use crate::plan::{Link, Plan};
use crate::scenario::links::{link_geometry, LinkEnd};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How the light-cone rows are encoded (see the [module docs](self)): `big_m` or `hull`.
///
/// ```
/// use rccs_model::formulation::cone::ConeEncoding;
/// assert_eq!("hull".parse::<ConeEncoding>(), Ok(ConeEncoding::Hull));
/// assert_eq!(ConeEncoding::BigM.to_string(), "big_m");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ConeEncoding {
    /// One indicator row per link, step, transmitter heading and side (default).
    #[default]
    BigM,
    /// The receiver's relative position disaggregated per transmitter heading.
    Hull,
}

impl ConeEncoding {
    /// Every choice, in the order of the docs.
    pub const ALL: [ConeEncoding; 2] = [ConeEncoding::BigM, ConeEncoding::Hull];

    /// The name `FromStr` accepts and `Display` prints (also serde's spelling).
    pub fn as_str(self) -> &'static str {
        match self {
            ConeEncoding::BigM => "big_m",
            ConeEncoding::Hull => "hull",
        }
    }
}

impl fmt::Display for ConeEncoding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for ConeEncoding {
    type Err = String;
    /// `big_m` (also `big-m`, `bigm`) or `hull`, ignoring case and surrounding blanks.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
            "big_m" | "bigm" => Ok(ConeEncoding::BigM),
            "hull" => Ok(ConeEncoding::Hull),
            _ => Err(format!(
                "unknown light-cone encoding '{s}' (expected big_m or hull)"
            )),
        }
    }
}

/// The columns of one link and step in the [`ConeEncoding::Hull`] encoding.
#[derive(Debug, Clone, PartialEq)]
pub struct ConeSplit {
    /// The link's step.
    pub step: usize,
    /// Per transmitter heading g: `(g, w_g, d_g.x, d_g.y)`.
    pub parts: Vec<(usize, VarId, VarId, VarId)>,
    /// d_∅ (x, y): the relative position when the link is off (`None` when the link is fixed on).
    pub rest: Option<(VarId, VarId)>,
}

/// The `light_cone` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct LightConeFamily;

/// The half-spaces of the shrunk cone polytope for every grid heading (apex at the origin).
pub fn shrunk_cones(scenario: &Scenario) -> Result<Vec<Vec<HalfSpace>>, FormulationError> {
    let cone = scenario.light_cone();
    let d = scenario.shrink_distance();
    (0..scenario.params.orientations)
        .map(|g| {
            cone.shrunk_polytope(scenario.heading_angle(g), d)
                .map(|p| p.half_spaces())
                .map_err(|e| FormulationError::Geometry(format!("shrunk light cone: {e}")))
        })
        .collect()
}

impl ConstraintFamily for LightConeFamily {
    fn name(&self) -> &str {
        "light_cone"
    }

    /// The receiver must lie in the transmitter's shrunk cone polytope (what the rows encode), not
    /// only in the exact shrunk sector ([`link_geometry`]'s polytope distance, within
    /// [`PRUNE_TOL`]: a window's start is a state committed from an earlier solve).
    fn check_initial_link(
        &self,
        check: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        let s = check.scenario;
        let g = link_geometry(s, LinkEnd::initial(s, from), LinkEnd::initial(s, to));
        let depth = g
            .polytope_distance
            .map_err(|e| format!("shrunk cone: {e}"))?;
        if depth > PRUNE_TOL {
            return Err(format!(
                "the receiver is inside the exact shrunk sector but {depth:.2e} m outside the shrunk cone polytope ({} sides)",
                s.params.cone_sides
            ));
        }
        Ok(())
    }

    /// The weights and split positions of [`ConeEncoding::Hull`] (nothing with big-M rows).
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for (&(i, j), splits) in &v.cone_split {
            for split in splits {
                let k = split.step;
                let (si, sj) = (&plan.agents[i].states[k], &plan.agents[j].states[k]);
                let d = (
                    sj.position[0] - si.position[0],
                    sj.position[1] - si.position[1],
                );
                let on = plan.links[k].contains(&Link::new(i, j));
                for &(g, w, dx, dy) in &split.parts {
                    let active = on && g == si.heading_index;
                    out.set(w, if active { 1.0 } else { 0.0 });
                    out.set(dx, if active { d.0 } else { 0.0 });
                    out.set(dy, if active { d.1 } else { 0.0 });
                }
                if let Some((rx, ry)) = split.rest {
                    out.set(rx, if on { 0.0 } else { d.0 });
                    out.set(ry, if on { 0.0 } else { d.1 });
                }
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let cones = shrunk_cones(ctx.scenario)?;
        let f = ctx.builder.family(self.name());
        if ctx.options.cone == ConeEncoding::Hull {
            let polygons = shrunk_cone_polygons(ctx.scenario)?;
            let mut all = std::collections::BTreeMap::new();
            for (&(i, j), links) in &ctx.vars.link {
                let mut splits = Vec::new();
                for (k, &l) in links.iter().enumerate() {
                    if let Some(split) =
                        add_hull(ctx.builder, f, ctx.vars, (i, j, k), l, &cones, &polygons)
                    {
                        splits.push(split);
                    }
                }
                all.insert((i, j), splits);
            }
            ctx.vars.cone_split = all;
        }
        let b = &mut *ctx.builder;
        let v = &*ctx.vars;
        let big_m = ctx.options.cone == ConeEncoding::BigM;
        for (&(i, j), links) in v.link.iter().filter(|_| big_m) {
            for (k, &l) in links.iter().enumerate() {
                for (g, sides) in cones.iter().enumerate() {
                    let ind = [Indicator::on(v.heading[i][k][g]), Indicator::on(l)];
                    for (si, h) in sides.iter().enumerate() {
                        let terms = [
                            (v.rx[j][k], h.normal.x),
                            (v.rx[i][k], -h.normal.x),
                            (v.ry[j][k], h.normal.y),
                            (v.ry[i][k], -h.normal.y),
                        ];
                        let terms: Vec<_> = terms
                            .into_iter()
                            .map(|(v, c)| (v, clean(c)))
                            .filter(|t| t.1 != 0.0)
                            .collect();
                        add_indicator_le(
                            b,
                            format!("cone_{i}_{j}_{k}_{g}_{si}"),
                            f,
                            &terms,
                            h.offset,
                            &ind,
                        )?;
                    }
                }
            }
        }
        if ctx.options.links == LinkWindow::Rotation && v.lead.len() == v.n_agents {
            // At kT + Δt: the receiver in the transmitter's unshrunk polytope, both at the
            // positions reached by then, with the heading ψ(k).
            let s = ctx.scenario;
            let lambda = window_fraction(s);
            let cone = s.light_cone();
            let full: Vec<Vec<HalfSpace>> = (0..s.params.orientations)
                .map(|g| cone.polytope(s.heading_angle(g)).half_spaces())
                .collect();
            // Where the shrink by d already covers both motions the rows at kT imply these: a
            // static transmitter (the base) with a receiver that moves at most ξ_max·Δt = d, and
            // the first step, from rest, when both together move at most d (not in a receding-horizon
            // window whose robots start moving).
            let p = &s.params;
            let dt = p.rotation_delay.min(p.sampling_period);
            let from_rest = (p.accel_max.max(-p.accel_min) * dt * dt / 2.0).min(p.speed_max * dt);
            let covered_at_rest = 2.0 * from_rest <= s.shrink_distance();
            for (&(i, j), links) in &v.link {
                if i == s.base_index() {
                    continue;
                }
                for (k, &l) in links.iter().enumerate().take(v.steps) {
                    let at_rest = |a: usize| v.initial_speed.get(a).copied().unwrap_or(0.0) == 0.0;
                    if k == 0 && covered_at_rest && at_rest(i) && at_rest(j) {
                        continue;
                    }
                    let (pix, piy) = window_point(v, i, k, lambda);
                    let (pjx, pjy) = window_point(v, j, k, lambda);
                    for (g, sides) in full.iter().enumerate() {
                        let ind = [Indicator::on(v.heading[i][k][g]), Indicator::on(l)];
                        for (si, h) in sides.iter().enumerate() {
                            let terms = combine(&[
                                (&pjx, h.normal.x),
                                (&pix, -h.normal.x),
                                (&pjy, h.normal.y),
                                (&piy, -h.normal.y),
                            ]);
                            add_indicator_le(
                                b,
                                format!("cone_dt_{i}_{j}_{k}_{g}_{si}"),
                                f,
                                &terms,
                                h.offset,
                                &ind,
                            )?;
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// The shrunk cone polytopes (apex at the origin), one per grid heading.
fn shrunk_cone_polygons(
    scenario: &Scenario,
) -> Result<Vec<crate::geometry::ConvexPolygon>, FormulationError> {
    let cone = scenario.light_cone();
    let d = scenario.shrink_distance();
    (0..scenario.params.orientations)
        .map(|g| {
            cone.shrunk_polytope(scenario.heading_angle(g), d)
                .map_err(|e| FormulationError::Geometry(format!("shrunk light cone: {e}")))
        })
        .collect()
}

fn bounds(b: &ModelBuilder, id: VarId) -> (f64, f64) {
    b.var(id).map_or((0.0, 0.0), |x| (x.lower, x.upper))
}

/// The disaggregated rows of link `i → j` at step `k` (see the module docs); `None` when the link
/// is fixed off (no rows needed).
fn add_hull(
    b: &mut ModelBuilder,
    f: FamilyId,
    v: &super::Variables,
    (i, j, k): (usize, usize, usize),
    l: VarId,
    cones: &[Vec<HalfSpace>],
    polygons: &[crate::geometry::ConvexPolygon],
) -> Option<ConeSplit> {
    let (l_lo, l_hi) = bounds(b, l);
    if l_hi < 0.5 {
        return None;
    }
    let fixed_on = l_lo >= 0.5;
    let tag = format!("{i}_{j}_{k}");
    // r_j − r_i = Σ_g d_g + d_∅, per axis.
    let mut link_x = vec![(v.rx[j][k], 1.0), (v.rx[i][k], -1.0)];
    let mut link_y = vec![(v.ry[j][k], 1.0), (v.ry[i][k], -1.0)];
    let mut weights = vec![(l, -1.0)];
    let mut parts = Vec::new();
    for (g, sides) in cones.iter().enumerate() {
        let h = v.heading[i][k][g];
        if bounds(b, h).1 < 0.5 {
            continue;
        }
        let w = b.add_var(format!("wcone_{tag}_{g}"), 0.0, 1.0, VarKind::Continuous, f);
        let (lo, hi) = polygons[g].bounding_box();
        let (lo, hi) = (
            Vec2::new(lo.x.min(0.0), lo.y.min(0.0)),
            Vec2::new(hi.x.max(0.0), hi.y.max(0.0)),
        );
        let dx = b.add_var(
            format!("dcone_x_{tag}_{g}"),
            lo.x,
            hi.x,
            VarKind::Continuous,
            f,
        );
        let dy = b.add_var(
            format!("dcone_y_{tag}_{g}"),
            lo.y,
            hi.y,
            VarKind::Continuous,
            f,
        );
        for (si, side) in sides.iter().enumerate() {
            let mut row = vec![(w, -side.offset)];
            for (id, c) in [(dx, clean(side.normal.x)), (dy, clean(side.normal.y))] {
                if c != 0.0 {
                    row.push((id, c));
                }
            }
            b.add_row(
                format!("cone_hull_{tag}_{g}_{si}"),
                f,
                &row,
                f64::NEG_INFINITY,
                0.0,
            );
        }
        if bounds(b, h).0 < 0.5 {
            b.add_row(
                format!("cone_w_{tag}_{g}"),
                f,
                &[(w, 1.0), (h, -1.0)],
                f64::NEG_INFINITY,
                0.0,
            );
        }
        link_x.push((dx, -1.0));
        link_y.push((dy, -1.0));
        weights.push((w, 1.0));
        parts.push((g, w, dx, dy));
    }
    let rest = if fixed_on {
        None
    } else {
        // d_∅ in (1 − b_con)·[lo, hi], the box of r_j − r_i over the position bounds.
        let (xj, xi) = (bounds(b, v.rx[j][k]), bounds(b, v.rx[i][k]));
        let (yj, yi) = (bounds(b, v.ry[j][k]), bounds(b, v.ry[i][k]));
        let bx = (xj.0 - xi.1, xj.1 - xi.0);
        let by = (yj.0 - yi.1, yj.1 - yi.0);
        let mut ids = Vec::new();
        for (axis, (lo, hi)) in [("x", bx), ("y", by)] {
            let (lo, hi) = (lo.min(0.0), hi.max(0.0));
            let d = b.add_var(
                format!("dcone_{axis}_{tag}_off"),
                lo,
                hi,
                VarKind::Continuous,
                f,
            );
            // d ≤ hi·(1 − l) and d ≥ lo·(1 − l).
            b.add_row(
                format!("cone_off_{axis}_up_{tag}"),
                f,
                &[(d, 1.0), (l, hi)],
                f64::NEG_INFINITY,
                hi,
            );
            b.add_row(
                format!("cone_off_{axis}_lo_{tag}"),
                f,
                &[(d, 1.0), (l, lo)],
                lo,
                f64::INFINITY,
            );
            ids.push(d);
        }
        link_x.push((ids[0], -1.0));
        link_y.push((ids[1], -1.0));
        Some((ids[0], ids[1]))
    };
    b.add_row(format!("cone_split_x_{tag}"), f, &link_x, 0.0, 0.0);
    b.add_row(format!("cone_split_y_{tag}"), f, &link_y, 0.0, 0.0);
    b.add_row(format!("cone_weights_{tag}"), f, &weights, 0.0, 0.0);
    Some(ConeSplit {
        step: k,
        parts,
        rest,
    })
}
