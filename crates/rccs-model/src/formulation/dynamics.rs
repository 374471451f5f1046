//! Family `dynamics`: unicycle dynamics on the heading grid (`eq:dyn_sigma`, `eq:lin_vel`, `const:dyn_1a`–`const:ori_binary`).
//!
//! Per robot `i` and step `k`:
//! - σ(k) = ξ(k)T + a(k)T²/2 and ξ(k+1) = ξ(k) + a(k)T (`eq:dyn_sigma`, `eq:lin_vel`), k in 0..N̄;
//! - ξ(k) in [ξ_min, ξ_max] for every k in 0..=N̄, a(k) in [a_min, a_max]; every robot starts at rest
//!   (or, in a receding-horizon window, at the speed of its [`InitialState`](super::InitialState));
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
//!
//! When the options need them ([`super::FormulationOptions::needs_leads`]: rows between the samples
//! or at kT + Δt), the family also adds every step's lead ℓ(k) = (T/2)·ξ(k)·(cos ψ(k), sin ψ(k)),
//! the middle Bézier control point of the step's motion ([`super::segments::add_leads`]).

use super::bigm::{add_indicator_le, Indicator};
use super::{
    grid_directions, Assignment, ConstraintFamily, DecodeContext, EncodeError, FormulationContext,
    FormulationError, InitialCheck,
};
use crate::geometry::Vec2;
use crate::ir::VarKind;
use crate::plan::{wrap_angle, AgentState, AgentTrajectory, Plan};

/// The `dynamics` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct Dynamics;

impl ConstraintFamily for Dynamics {
    fn name(&self) -> &str {
        "dynamics"
    }

    fn required(&self) -> bool {
        true
    }

    /// Every robot starts at rest (or at its [`InitialState`](super::InitialState) speed), which
    /// must lie in [ξ_min, ξ_max]: at rest, a positive minimum speed makes the MILP infeasible.
    fn check_initial_data(&self, check: &InitialCheck<'_>) -> Result<(), FormulationError> {
        let p = &check.scenario.params;
        let (speed_min, speed_max) = (p.speed_min, p.speed_max);
        if check.initial.is_at_rest() {
            if speed_min > 0.0 {
                return Err(FormulationError::InitialDataRejected(format!(
                    "params.speed = [{speed_min}, ..]: every robot starts at rest, so the minimum speed must be 0"
                )));
            }
            return Ok(());
        }
        for i in 0..check.scenario.n_agents() {
            let v0 = check.initial.speed(i);
            let allowed = if i == check.scenario.base_index() {
                v0 == 0.0
            } else {
                v0.is_finite() && v0 >= speed_min - 1e-12 && v0 <= speed_max + 1e-12
            };
            if !allowed {
                return Err(FormulationError::InitialDataRejected(format!(
                    "{} starts at speed {v0} m/s, outside params.speed = [{speed_min}, {speed_max}] (the base never moves)",
                    check.scenario.agent_label(i)
                )));
            }
        }
        Ok(())
    }

    /// The trajectories: headings by rounding the one-hot binaries, accelerations from the solution
    /// (clamped to their bounds, 0 for the base), and speeds, displacements and positions rebuilt
    /// from them with the exact dynamics.
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let (scenario, v) = (ctx.scenario, ctx.vars);
        let p = &scenario.params;
        let t = p.sampling_period;
        let n = v.steps;
        for (i, agent) in scenario.agents.iter().enumerate() {
            let headings: Vec<usize> = (0..=n)
                .map(|k| {
                    v.heading[i][k]
                        .iter()
                        .enumerate()
                        .max_by(|a, b| ctx.value(*a.1).total_cmp(&ctx.value(*b.1)))
                        .map_or(agent.heading_index, |(g, _)| g)
                })
                .collect();
            let mut pos = agent.position;
            let mut speed = v.initial_speed.get(i).copied().unwrap_or(0.0);
            let mut states = Vec::with_capacity(n + 1);
            for k in 0..=n {
                let heading = scenario.heading_angle(headings[k]);
                let (accel, disp, dpsi) = if k < n {
                    let a = if i == scenario.base_index() {
                        0.0
                    } else {
                        ctx.value(v.accel[i][k]).clamp(p.accel_min, p.accel_max)
                    };
                    let d = wrap_angle(
                        scenario.heading_angle(headings[k + 1])
                            - scenario.heading_angle(headings[k]),
                    );
                    (a, speed * t + a * t * t / 2.0, d)
                } else {
                    (0.0, 0.0, 0.0)
                };
                states.push(AgentState {
                    step: k,
                    time: scenario.time_of_step(k),
                    position: [pos.x, pos.y],
                    heading_index: headings[k],
                    heading,
                    speed,
                    accel,
                    displacement: disp,
                    heading_increment: dpsi,
                });
                if k < n {
                    pos += Vec2::new(heading.cos(), heading.sin()) * disp;
                    speed += accel * t;
                }
            }
            plan.agents.push(AgentTrajectory {
                role: agent.role,
                states,
            });
        }
    }

    /// Positions, speeds, one-hot headings, accelerations, displacements and position increments.
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for (i, a) in plan.agents.iter().enumerate() {
            for (k, s) in a.states.iter().enumerate() {
                out.set(v.rx[i][k], s.position[0]);
                out.set(v.ry[i][k], s.position[1]);
                out.set(v.speed[i][k], s.speed);
                for (g, &h) in v.heading[i][k].iter().enumerate() {
                    out.set(h, if g == s.heading_index { 1.0 } else { 0.0 });
                }
            }
            for k in 0..v.steps {
                let (s, next) = (&a.states[k], &a.states[k + 1]);
                out.set(v.accel[i][k], s.accel);
                out.set(v.disp[i][k], s.displacement);
                out.set(v.dx[i][k], next.position[0] - s.position[0]);
                out.set(v.dy[i][k], next.position[1] - s.position[1]);
            }
        }
        super::segments::encode_leads(plan, out);
        Ok(())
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
                let (sl, su) = if is_base {
                    (0.0, 0.0)
                } else if k == 0 {
                    let v0 = v.initial_speed.get(i).copied().unwrap_or(0.0);
                    (v0, v0)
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
        if ctx.options.needs_leads() {
            super::segments::add_leads(b, f, v, s)?;
        }
        Ok(())
    }
}
