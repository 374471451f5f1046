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

use super::bigm::{add_indicator_le, clean, Indicator};
use super::segments::{combine, window_fraction, window_point};
use super::{ConstraintFamily, FormulationContext, FormulationError, InitialCheck, LinkWindow};
use crate::geometry::HalfSpace;
use crate::scenario::links::{link_geometry, LinkEnd};
use crate::scenario::Scenario;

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
    /// only in the exact shrunk sector ([`link_geometry`]'s polytope distance, within 1e-9 m).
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
        if depth > 1e-9 {
            return Err(format!(
                "the receiver is inside the exact shrunk sector but {depth:.4} m outside the shrunk cone polytope ({} sides)",
                s.params.cone_sides
            ));
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let cones = shrunk_cones(ctx.scenario)?;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &*ctx.vars;
        for (&(i, j), links) in &v.link {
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
