//! Family `dynamics`: unicycle dynamics on the heading grid (`eq:dyn_sigma`, `eq:lin_vel`, `const:dyn_1a`–`const:ori_binary`).
//!
//! Per robot `i` and step `k`:
//! - σ(k) = ξ(k)T + a(k)T²/2 and ξ(k+1) = ξ(k) + a(k)T (`eq:dyn_sigma`, `eq:lin_vel`), k in 0..N̄;
//! - ξ(k) in [ξ_min, ξ_max] for every k in 0..=N̄, a(k) in [a_min, a_max]; every robot starts at rest;
//! - one-hot headings Σ_g b_ori(i,k,g) = 1 (`const:ori_binary`), k in 0..=N̄, fixed at k = 0;
//! - the position update per heading (`const:dyn_1a`–`const:dyn_2b`) as indicator rows on
//!   `dx(k) = x(k+1) − x(k)` and `dy(k)`: `dx − cos ψ_g σ = 0` when `b_ori(i,k,g) = 1`.
//!
//! Departure from the printed paper (a tightening, no feasible plan is cut): the increments `dx`, `dy`
//! are explicit variables bounded by |dx|, |dy| ≤ ξ_max·T and σ is bounded by [ξ_min·T, ξ_max·T] (valid
//! because σ = T(ξ(k) + ξ(k+1))/2). This is what makes each row's M small: with those bounds the
//! largest M of `dx − cos ψ_g σ ≤ 0` is ξ_max·T·(1 + max(0, −cos ψ_g)) instead of the region's width.
//!
//! The base is static: its position, speed and acceleration are fixed (no dynamics rows); it may turn
//! in place when `base.rotates` (its headings stay free), otherwise its heading is fixed too.

use super::bigm::{add_indicator_le, Indicator};
use super::{grid_directions, ConstraintFamily, FormulationContext, FormulationError};
use crate::ir::VarKind;

/// The `dynamics` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct Dynamics;

impl ConstraintFamily for Dynamics {
    fn name(&self) -> &str {
        "dynamics"
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let s = ctx.scenario;
        let p = &s.params;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let n = v.steps;
        let t = p.sampling_period;
        let dmax = p.speed_max * t;
        let free = s.free_region();
        let dirs = grid_directions(s);

        for (i, agent) in s.agents.iter().enumerate() {
            let is_base = i == s.base_index();
            let (mut rx, mut ry, mut speed) = (Vec::new(), Vec::new(), Vec::new());
            for k in 0..=n {
                let fixed = is_base || k == 0;
                let (xl, xu, yl, yu) = if fixed {
                    (
                        agent.position.x,
                        agent.position.x,
                        agent.position.y,
                        agent.position.y,
                    )
                } else {
                    (free.min.x, free.max.x, free.min.y, free.max.y)
                };
                rx.push(b.add_var(format!("rx_{i}_{k}"), xl, xu, VarKind::Continuous, f));
                ry.push(b.add_var(format!("ry_{i}_{k}"), yl, yu, VarKind::Continuous, f));
                let (sl, su) = if is_base || k == 0 {
                    (0.0, 0.0)
                } else {
                    (p.speed_min, p.speed_max)
                };
                speed.push(b.add_var(format!("xi_{i}_{k}"), sl, su, VarKind::Continuous, f));
            }
            let mut heading = Vec::new();
            for k in 0..=n {
                let fixed = k == 0 || (is_base && !s.base_rotates);
                let mut hk = Vec::new();
                for g in 0..p.orientations {
                    let (lo, hi) = if fixed {
                        let on = if g == agent.heading_index { 1.0 } else { 0.0 };
                        (on, on)
                    } else {
                        (0.0, 1.0)
                    };
                    hk.push(b.add_var(format!("bori_{i}_{k}_{g}"), lo, hi, VarKind::Binary, f));
                }
                let ones: Vec<_> = hk.iter().map(|&h| (h, 1.0)).collect();
                b.add_row(format!("ori_onehot_{i}_{k}"), f, &ones, 1.0, 1.0);
                heading.push(hk);
            }
            let (mut accel, mut disp, mut dx, mut dy) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            for k in 0..n {
                let (al, au, sl, su, dl) = if is_base {
                    (0.0, 0.0, 0.0, 0.0, 0.0)
                } else {
                    (p.accel_min, p.accel_max, p.speed_min * t, dmax, dmax)
                };
                let a = b.add_var(format!("a_{i}_{k}"), al, au, VarKind::Continuous, f);
                let sg = b.add_var(format!("sigma_{i}_{k}"), sl, su, VarKind::Continuous, f);
                let ddx = b.add_var(format!("dx_{i}_{k}"), -dl, dl, VarKind::Continuous, f);
                let ddy = b.add_var(format!("dy_{i}_{k}"), -dl, dl, VarKind::Continuous, f);
                // σ(k) = ξ(k)T + a(k)T²/2
                b.add_row(
                    format!("sigma_def_{i}_{k}"),
                    f,
                    &[(sg, 1.0), (speed[k], -t), (a, -t * t / 2.0)],
                    0.0,
                    0.0,
                );
                // ξ(k+1) = ξ(k) + a(k)T
                b.add_row(
                    format!("speed_update_{i}_{k}"),
                    f,
                    &[(speed[k + 1], 1.0), (speed[k], -1.0), (a, -t)],
                    0.0,
                    0.0,
                );
                // dx = x(k+1) − x(k), dy likewise
                b.add_row(
                    format!("dx_def_{i}_{k}"),
                    f,
                    &[(ddx, 1.0), (rx[k + 1], -1.0), (rx[k], 1.0)],
                    0.0,
                    0.0,
                );
                b.add_row(
                    format!("dy_def_{i}_{k}"),
                    f,
                    &[(ddy, 1.0), (ry[k + 1], -1.0), (ry[k], 1.0)],
                    0.0,
                    0.0,
                );
                if !is_base {
                    for (g, &(c, sn)) in dirs.iter().enumerate() {
                        let on = [Indicator::on(heading[k][g])];
                        for (axis, d, coef) in [("x", ddx, c), ("y", ddy, sn)] {
                            add_indicator_le(
                                b,
                                format!("dyn_{axis}_up_{i}_{k}_{g}"),
                                f,
                                &[(d, 1.0), (sg, -coef)],
                                0.0,
                                &on,
                            )?;
                            add_indicator_le(
                                b,
                                format!("dyn_{axis}_lo_{i}_{k}_{g}"),
                                f,
                                &[(d, -1.0), (sg, coef)],
                                0.0,
                                &on,
                            )?;
                        }
                    }
                }
                accel.push(a);
                disp.push(sg);
                dx.push(ddx);
                dy.push(ddy);
            }
            v.rx.push(rx);
            v.ry.push(ry);
            v.speed.push(speed);
            v.heading.push(heading);
            v.accel.push(accel);
            v.disp.push(disp);
            v.dx.push(dx);
            v.dy.push(dy);
        }
        Ok(())
    }
}
