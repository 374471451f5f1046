//! Family `no_facing`: a relay receiver must not face its transmitter (`const:front_1`, `const:front_2`).
//!
//! For every candidate link i → j whose receiver j is a relay, at every step, the transmitter must lie
//! outside the receiver's own (unshrunk) cone polytope C_g for the receiver's heading g: beyond at least
//! one side s, `P_{g,s}·(r_i − r_j) ≥ q_{g,s}`.
//! - [`NoFacingEncoding::Paper`]: the paper's rows, n_s binaries per pair, step **and heading**:
//!   side rows enforced when `b_fro(g,s) = 1` (`const:front_1`), and
//!   `b_con ≤ Σ_s b_fro(g,s) + (1 − b_ori(j,k,g))` for every g (`const:front_2`).
//! - [`NoFacingEncoding::Compact`] (default): n_s binaries per pair and step; the side row for (g, s)
//!   is enforced when `b_fro(s) = 1` **and** `b_ori(j,k,g) = 1`, and `Σ_s b_fro(s) ≥ b_con`. For the
//!   active heading this is exactly the paper's condition, with n_ψ times fewer binaries.
//!
//! With [`LinkWindow::Rotation`] (the default) the side chosen at step k must also separate the two
//! robots at kT + Δt, after the rotation window, with the receiver's heading ψ(k): each side row
//! asks for the margin [`window_margin`] = m_i + m_j·max(0, n_s·u_g), where m is how far a robot
//! moves in the window ([`window_reach`]: ξ_max·Δt, a_max·Δt²/2 from rest at k = 0, nothing for the
//! base or after N̄) and u_g the receiver's heading (its cone moves forward with it). No rows are
//! added; the transmitters of a chain sit behind their receivers, far beyond a radial side, so the
//! margin seldom binds (measured: no optimum of the scenarios changed).

use super::bigm::{add_indicator_ge, clean, out_of_reach, Indicator, PRUNE_TOL};
use super::{
    ConstraintFamily, FormulationContext, FormulationError, InitialCheck, LinkWindow,
    NoFacingEncoding,
};
use crate::geometry::HalfSpace;
use crate::ir::{VarId, VarKind};
use crate::scenario::links::{link_geometry, LinkEnd};
use crate::scenario::Scenario;

/// The `no_facing` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoFacing;

/// The half-spaces of the unshrunk cone polytope for every grid heading (apex at the origin).
pub fn facing_cones(scenario: &Scenario) -> Vec<Vec<HalfSpace>> {
    let cone = scenario.light_cone();
    (0..scenario.params.orientations)
        .map(|g| cone.polytope(scenario.heading_angle(g)).half_spaces())
        .collect()
}

fn side_terms(
    v: &super::Variables,
    i: usize,
    j: usize,
    k: usize,
    h: &HalfSpace,
) -> Vec<(VarId, f64)> {
    let (nx, ny) = (clean(h.normal.x), clean(h.normal.y));
    [
        (v.rx[i][k], nx),
        (v.rx[j][k], -nx),
        (v.ry[i][k], ny),
        (v.ry[j][k], -ny),
    ]
    .into_iter()
    .filter(|t| t.1 != 0.0)
    .collect()
}

/// How far a robot moves at most during the rotation window of step k, [kT, kT + Δt]: nothing
/// for the base or after the last step, a_max·Δt²/2 (at most ξ_max·Δt) from rest at k = 0,
/// ξ_max·Δt after that (Δt at most T).
pub fn window_reach(s: &Scenario, i: usize, k: usize) -> f64 {
    window_reach_from(s, i, k, 0.0)
}

/// [`window_reach`] for an agent that starts with speed `speed0` at k = 0 (a receding-horizon
/// window, [`InitialState`](super::InitialState)): |ξ₀|·Δt + a_max·Δt²/2, at most ξ_max·Δt, at
/// k = 0; the same as [`window_reach`] at every other step.
pub fn window_reach_from(s: &Scenario, i: usize, k: usize, speed0: f64) -> f64 {
    let p = &s.params;
    let dt = p.rotation_delay.min(p.sampling_period).max(0.0);
    if i == s.base_index() || k >= p.max_horizon {
        0.0
    } else if k == 0 {
        (speed0.abs() * dt + p.accel_max.max(-p.accel_min) * dt * dt / 2.0).min(p.speed_max * dt)
    } else {
        p.speed_max * dt
    }
}

/// The margin a side s of the receiver j's polytope (heading g) needs at step k so that the side
/// still separates the two robots at kT + Δt: the transmitter may move m_i in any direction and
/// the receiver's apex m_j forward along its heading u_g, which moves the side by m_j·(n_s·u_g)
/// when that is positive: `m_i + m_j·max(0, n_s·u_g)`.
pub fn window_margin(s: &Scenario, i: usize, j: usize, k: usize, g: usize, h: &HalfSpace) -> f64 {
    window_margin_from(s, [0.0, 0.0], i, j, k, g, h)
}

/// [`window_margin`] with the speeds `speeds0 = [ξ_i(0), ξ_j(0)]` the two agents start with
/// ([`window_reach_from`]).
pub fn window_margin_from(
    s: &Scenario,
    speeds0: [f64; 2],
    i: usize,
    j: usize,
    k: usize,
    g: usize,
    h: &HalfSpace,
) -> f64 {
    let psi = s.heading_angle(g);
    let along = h.normal.x * psi.cos() + h.normal.y * psi.sin();
    window_reach_from(s, i, k, speeds0[0]) + window_reach_from(s, j, k, speeds0[1]) * along.max(0.0)
}

impl ConstraintFamily for NoFacing {
    fn name(&self) -> &str {
        "no_facing"
    }

    /// A relay receiver must not have the transmitter inside its own cone polytope at k = 0
    /// ([`link_geometry`]'s facing depth; the rows accept the boundary, within [`PRUNE_TOL`]).
    fn check_initial_link(
        &self,
        check: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        let s = check.scenario;
        let g = link_geometry(s, LinkEnd::initial(s, from), LinkEnd::initial(s, to));
        if g.facing_depth.is_some_and(|depth| depth > PRUNE_TOL) {
            return Err(
                "the transmitter is inside the receiver's cone polytope (facing)".to_string(),
            );
        }
        if check.options.links == LinkWindow::Rotation && s.relay_indices().contains(&to) {
            // The rows at k = 0 ask for the margin of the rotation window on some side.
            let rel = s.agents[from].position - s.agents[to].position;
            let gi = s.agents[to].heading_index;
            let speeds0 = [check.initial.speed(from), check.initial.speed(to)];
            let sides = s.light_cone().polytope(s.heading_angle(gi)).half_spaces();
            let best = sides
                .iter()
                .map(|h| {
                    h.normal.dot(&rel)
                        - h.offset
                        - window_margin_from(s, speeds0, from, to, 0, gi, h)
                })
                .fold(f64::NEG_INFINITY, f64::max);
            if best < -PRUNE_TOL {
                return Err(format!(
                    "the transmitter is {:.2e} m too close to the receiver's cone polytope to stay outside it while both move during the first rotation window (links = \"rotation\"; \"samples\" checks kT only)",
                    -best
                ));
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let s = ctx.scenario;
        let cones = facing_cones(s);
        let n_sides = cones.first().map_or(0, Vec::len);
        let relays = s.relay_indices();
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &*ctx.vars;
        let window = ctx.options.links == LinkWindow::Rotation;
        let speed0 = |i: usize| v.initial_speed.get(i).copied().unwrap_or(0.0);
        let margin = |i: usize, j: usize, k: usize, g: usize, h: &HalfSpace| {
            if window {
                let speeds0 = [speed0(i), speed0(j)];
                window_margin_from(s, speeds0, i, j, k, g, h)
            } else {
                0.0
            }
        };
        for (&(i, j), links) in &v.link {
            if !relays.contains(&j) {
                continue;
            }
            for (k, &l) in links.iter().enumerate() {
                let tag = format!("{i}_{j}_{k}");
                let live_heading = |b: &crate::ir::ModelBuilder, g: usize| {
                    b.var(v.heading[j][k][g]).is_some_and(|x| x.upper > 0.5)
                };
                match ctx.options.no_facing {
                    NoFacingEncoding::Compact => {
                        let mut chosen = Vec::new();
                        for si in 0..n_sides {
                            let possible = (0..cones.len()).any(|g| {
                                live_heading(b, g)
                                    && !out_of_reach(
                                        b,
                                        &side_terms(v, i, j, k, &cones[g][si]),
                                        cones[g][si].offset,
                                    )
                            });
                            if !possible {
                                continue;
                            }
                            let fr =
                                b.add_var(format!("bfro_{tag}_{si}"), 0.0, 1.0, VarKind::Binary, f);
                            for (g, sides) in cones.iter().enumerate() {
                                let h = &sides[si];
                                add_indicator_ge(
                                    b,
                                    format!("front_{tag}_{g}_{si}"),
                                    f,
                                    &side_terms(v, i, j, k, h),
                                    h.offset + margin(i, j, k, g, h),
                                    &[Indicator::on(fr), Indicator::on(v.heading[j][k][g])],
                                )?;
                            }
                            chosen.push((fr, 1.0));
                        }
                        chosen.push((l, -1.0));
                        b.add_row(format!("front_pick_{tag}"), f, &chosen, 0.0, f64::INFINITY);
                    }
                    NoFacingEncoding::Paper => {
                        for (g, sides) in cones.iter().enumerate() {
                            if !live_heading(b, g) {
                                continue;
                            }
                            let mut chosen = Vec::new();
                            for (si, h) in sides.iter().enumerate() {
                                let terms = side_terms(v, i, j, k, h);
                                if out_of_reach(b, &terms, h.offset) {
                                    continue;
                                }
                                let fr = b.add_var(
                                    format!("bfro_{tag}_{g}_{si}"),
                                    0.0,
                                    1.0,
                                    VarKind::Binary,
                                    f,
                                );
                                add_indicator_ge(
                                    b,
                                    format!("front_{tag}_{g}_{si}"),
                                    f,
                                    &terms,
                                    h.offset + margin(i, j, k, g, h),
                                    &[Indicator::on(fr)],
                                )?;
                                chosen.push((fr, 1.0));
                            }
                            // const:front_2: b_con − Σ_s b_fro(g,s) + b_ori(j,k,g) ≤ 1
                            let mut row: Vec<(VarId, f64)> =
                                chosen.iter().map(|&(x, _)| (x, -1.0)).collect();
                            row.push((l, 1.0));
                            row.push((v.heading[j][k][g], 1.0));
                            b.add_row(
                                format!("front_pick_{tag}_{g}"),
                                f,
                                &row,
                                f64::NEG_INFINITY,
                                1.0,
                            );
                        }
                    }
                }
            }
        }
        Ok(())
    }
}
