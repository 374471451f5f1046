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
//!
//! # Two encodings of the position update ([`DynamicsEncoding`])
//!
//! - [`DynamicsEncoding::BigM`]: the four indicator rows per heading above, each with its own M.
//! - [`DynamicsEncoding::Hull`] (the convex hull of the heading disjunction, Marcucci & Tedrake,
//!   HSCC 2019): one displacement σ_g(k) ≥ 0 per heading g that robot i can have at step k, with
//!   `σ_min·b_ori(i,k,g) ≤ σ_g ≤ ξ_max·T·b_ori(i,k,g)` (σ_min = ξ_min·T), and
//!   `σ = Σ_g σ_g`, `dx = Σ_g cos ψ_g σ_g`, `dy = Σ_g sin ψ_g σ_g`. With a one-hot b_ori only the
//!   active heading's σ_g is nonzero, so both encodings have the same integer solutions and the
//!   same plans (an exact reformulation: every optimum is unchanged); at a fractional b_ori the hull
//!   allows only convex combinations of the headings' rays, the big-M rows much more.

use super::bigm::{add_indicator_le, Indicator};
use super::{
    grid_directions, Assignment, ConstraintFamily, DecodeContext, EncodeError, FormulationContext,
    FormulationError, InitialCheck,
};
use crate::geometry::Vec2;
use crate::ir::{ModelBuilder, VarId, VarKind};
use crate::plan::{wrap_angle, AgentState, AgentTrajectory, Plan};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How the heading choice b_ori(i,k,·) is made integral: `one_hot` or `log`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum HeadingBinaries {
    /// n_ψ binaries b_ori per robot and step, one of them 1 (default).
    #[default]
    OneHot,
    /// The b_ori are continuous; ⌈log₂ n_ψ⌉ binaries per robot and step select one of them through
    /// a Gray code (Vielma & Nemhauser 2011). Fixed headings (k = 0, a base that does not rotate)
    /// keep fixed binaries.
    Log,
}

impl HeadingBinaries {
    /// The name `FromStr` accepts and `Display` prints (also serde's spelling).
    pub fn as_str(self) -> &'static str {
        match self {
            HeadingBinaries::OneHot => "one_hot",
            HeadingBinaries::Log => "log",
        }
    }
}

impl fmt::Display for HeadingBinaries {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for HeadingBinaries {
    type Err = String;
    /// `one_hot` (also `one-hot`) or `log`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
            "one_hot" => Ok(HeadingBinaries::OneHot),
            "log" => Ok(HeadingBinaries::Log),
            _ => Err(format!(
                "unknown heading binaries '{s}' (expected one_hot or log)"
            )),
        }
    }
}

/// How the position update per heading is encoded (see the [module docs](self)): `big_m` or `hull`.
///
/// ```
/// use rccs_model::formulation::DynamicsEncoding;
/// assert_eq!("hull".parse::<DynamicsEncoding>(), Ok(DynamicsEncoding::Hull));
/// assert_eq!(DynamicsEncoding::BigM.to_string(), "big_m");
/// assert!("convex".parse::<DynamicsEncoding>().unwrap_err().contains("expected big_m or hull"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum DynamicsEncoding {
    /// Indicator rows `dx − cos ψ_g σ = 0` (as two inequalities) when `b_ori(k,g) = 1`, each with its
    /// smallest M (default).
    #[default]
    BigM,
    /// The convex hull of the heading disjunction: one displacement σ_g per heading bounded by its
    /// b_ori, `dx = Σ_g cos ψ_g σ_g`, `dy = Σ_g sin ψ_g σ_g`.
    Hull,
}

impl DynamicsEncoding {
    /// Every choice, in the order of the docs.
    pub const ALL: [DynamicsEncoding; 2] = [DynamicsEncoding::BigM, DynamicsEncoding::Hull];

    /// The name `FromStr` accepts and `Display` prints (also serde's spelling).
    pub fn as_str(self) -> &'static str {
        match self {
            DynamicsEncoding::BigM => "big_m",
            DynamicsEncoding::Hull => "hull",
        }
    }
}

impl fmt::Display for DynamicsEncoding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for DynamicsEncoding {
    type Err = String;
    /// `big_m` (also `big-m`, `bigm`) or `hull`, ignoring case and surrounding blanks.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
            "big_m" | "bigm" => Ok(DynamicsEncoding::BigM),
            "hull" => Ok(DynamicsEncoding::Hull),
            _ => Err(format!(
                "unknown dynamics encoding '{s}' (expected big_m or hull)"
            )),
        }
    }
}

/// How far a rebuilt speed may leave `params.speed` through the solver's rounding and still be
/// brought back onto the bound (m/s): the IR checker's absolute tolerance.
const SPEED_SNAP: f64 = 1e-6;

/// The acceleration `a` (already within its bounds) from speed `speed`, changed where the speed it
/// gives after a step of `t` seconds leaves `[speed_min, speed_max]` by at most [`SPEED_SNAP`]:
/// then the acceleration that ends exactly on the bound. A solver's accelerations are exact only
/// to its tolerance (an interior-point solve returns `1e-10`-level noise), and summed over the
/// steps they can leave the speed `-4e-10` m/s below a minimum of 0, which the receding planner's
/// next window would reject as its start. A larger excursion is kept for the verifier to report.
fn speed_keeping_accel(a: f64, speed: f64, t: f64, (speed_min, speed_max): (f64, f64)) -> f64 {
    let next = speed + a * t;
    let target = if next < speed_min && next >= speed_min - SPEED_SNAP {
        speed_min
    } else if next > speed_max && next <= speed_max + SPEED_SNAP {
        speed_max
    } else {
        return a;
    };
    (target - speed) / t
}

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
                        speed_keeping_accel(
                            ctx.value(v.accel[i][k]).clamp(p.accel_min, p.accel_max),
                            speed,
                            t,
                            (p.speed_min, p.speed_max),
                        )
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
                if let Some(bits) = v.heading_code.get(i).and_then(|c| c.get(k)) {
                    let code = gray(s.heading_index);
                    for (l, &y) in bits.iter().enumerate() {
                        out.set(y, ((code >> l) & 1) as f64);
                    }
                }
            }
            for k in 0..v.steps {
                let (s, next) = (&a.states[k], &a.states[k + 1]);
                out.set(v.accel[i][k], s.accel);
                out.set(v.disp[i][k], s.displacement);
                out.set(v.dx[i][k], next.position[0] - s.position[0]);
                out.set(v.dy[i][k], next.position[1] - s.position[1]);
                if let Some(per_heading) = v.disp_heading.get(i).and_then(|d| d.get(k)) {
                    for &(g, id) in per_heading {
                        let d = if g == s.heading_index {
                            s.displacement
                        } else {
                            0.0
                        };
                        out.set(id, d);
                    }
                }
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
        // Reach bounds (valid): from the initial speed ξ(0), v[k] ≤ min(ξ_max, v[k−1] + a_max·T)
        // and the distance covered by step k at most reach[k] (per robot, in the loop below).
        let tight = ctx.options.reach_bounds;

        for (i, agent) in s.agents.iter().enumerate() {
            let is_base = i == s.base_index();
            let v0 = v.initial_speed.get(i).copied().unwrap_or(0.0);
            let reach = super::targets::reach_by_step_from(s, v0);
            let reach_at = |k: usize| reach.get(k).copied().unwrap_or(f64::INFINITY);
            let mut vmax = vec![v0];
            for _ in 0..n {
                let last = *vmax.last().unwrap_or(&v0);
                vmax.push((last + p.accel_max.max(0.0) * t).min(p.speed_max.max(v0)));
            }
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
                } else if tight {
                    let r = reach_at(k);
                    let c = agent.position;
                    (
                        free.min.x.max(c.x - r),
                        free.max.x.min(c.x + r),
                        free.min.y.max(c.y - r),
                        free.max.y.min(c.y + r),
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
                } else if tight {
                    // Never below ξ_min: an infeasible speed window stays the rows' business.
                    (
                        p.speed_min,
                        vmax.get(k).map_or(p.speed_max, |&m| m.max(p.speed_min)),
                    )
                } else {
                    (p.speed_min, p.speed_max)
                };
                speed.push(b.add_var(format!("xi_{i}_{k}"), sl, su, VarKind::Continuous, f));
            }
            let mut heading = Vec::new();
            let mut codes = Vec::new();
            let log = ctx.options.heading_binaries == HeadingBinaries::Log;
            for k in 0..=n {
                let fixed = k == 0 || (is_base && !s.base_rotates);
                let kind = if log && !fixed {
                    VarKind::Continuous
                } else {
                    VarKind::Binary
                };
                let mut hk = Vec::new();
                for g in 0..p.orientations {
                    let (lo, hi) = if fixed {
                        let on = if g == agent.heading_index { 1.0 } else { 0.0 };
                        (on, on)
                    } else {
                        (0.0, 1.0)
                    };
                    hk.push(b.add_var(format!("bori_{i}_{k}_{g}"), lo, hi, kind, f));
                }
                let ones: Vec<_> = hk.iter().map(|&h| (h, 1.0)).collect();
                b.add_row(format!("ori_onehot_{i}_{k}"), f, &ones, 1.0, 1.0);
                codes.push(if log && !fixed {
                    add_log_code(b, f, (i, k), &hk)
                } else {
                    Vec::new()
                });
                heading.push(hk);
            }
            let (mut accel, mut disp, mut dx, mut dy) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let mut disp_heading = Vec::new();
            for k in 0..n {
                // The displacement of step k is T(ξ(k) + ξ(k+1))/2 ≤ T(v[k] + v[k+1])/2.
                let smax = if tight {
                    (t * (vmax[k] + vmax[k + 1]) / 2.0)
                        .min(dmax)
                        .max(p.speed_min * t)
                } else {
                    dmax
                };
                let (al, au, sl, su, dl) = if is_base {
                    (0.0, 0.0, 0.0, 0.0, 0.0)
                } else {
                    (p.accel_min, p.accel_max, p.speed_min * t, smax, smax)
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
                    match ctx.options.dynamics {
                        DynamicsEncoding::BigM => {
                            add_big_m_rows(b, f, (i, k), &heading[k], &dirs, (sg, ddx, ddy))?;
                        }
                        DynamicsEncoding::Hull => {
                            let st = (p.speed_min * t, smax);
                            let cols =
                                add_hull_rows(b, f, (i, k), &heading[k], &dirs, (sg, ddx, ddy), st);
                            disp_heading.push(cols);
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
            if ctx.options.dynamics == DynamicsEncoding::Hull {
                v.disp_heading.push(disp_heading);
            }
            if log {
                v.heading_code.push(codes);
            }
        }
        if ctx.options.needs_leads() {
            super::segments::add_leads(b, f, v, s)?;
        }
        Ok(())
    }
}

/// The reflected binary Gray code of `g`: consecutive headings differ in one bit.
fn gray(g: usize) -> usize {
    g ^ (g >> 1)
}

/// The logarithmic encoding of one one-hot heading vector (Vielma & Nemhauser 2011): ⌈log₂ n_ψ⌉
/// binaries y_l with `Σ_{g: bit l of gray(g) is 1} b_ori(g) = y_l`. With Σ_g b_ori(g) = 1 and b_ori ≥ 0,
/// integer y leave exactly one b_ori(g) = 1 (the g whose code is y; an unused code is infeasible),
/// and the relaxation's projection on b_ori is the simplex, as with binary b_ori. Returns the y_l.
fn add_log_code(
    b: &mut ModelBuilder,
    f: crate::ir::FamilyId,
    (i, k): (usize, usize),
    heading: &[VarId],
) -> Vec<VarId> {
    let n = heading.len();
    let bits = (usize::BITS - n.saturating_sub(1).leading_zeros()) as usize;
    (0..bits)
        .map(|l| {
            let y = b.add_var(format!("yori_{i}_{k}_{l}"), 0.0, 1.0, VarKind::Binary, f);
            let mut row: Vec<(VarId, f64)> = heading
                .iter()
                .enumerate()
                .filter(|&(g, _)| (gray(g) >> l) & 1 == 1)
                .map(|(_, &h)| (h, 1.0))
                .collect();
            row.push((y, -1.0));
            b.add_row(format!("ori_code_{i}_{k}_{l}"), f, &row, 0.0, 0.0);
            y
        })
        .collect()
}

/// Whether heading binary `h` can be 1 (its upper bound).
fn live(b: &ModelBuilder, h: VarId) -> bool {
    b.var(h).is_some_and(|x| x.upper > 0.5)
}

/// `const:dyn_1a`–`const:dyn_2b` as indicator rows: `±(dx − cos ψ_g σ) ≤ 0` and `±(dy − sin ψ_g σ) ≤ 0`
/// when `b_ori(i,k,g) = 1`.
fn add_big_m_rows(
    b: &mut ModelBuilder,
    f: crate::ir::FamilyId,
    (i, k): (usize, usize),
    heading: &[VarId],
    dirs: &[(f64, f64)],
    (sg, ddx, ddy): (VarId, VarId, VarId),
) -> Result<(), FormulationError> {
    for (g, &(c, sn)) in dirs.iter().enumerate() {
        let on = [Indicator::on(heading[g])];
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
    Ok(())
}

/// The convex hull of the heading disjunction: σ_g in `[σ_min·b_g, σ_max·b_g]` for every heading g
/// the robot can have at step k, `σ = Σ σ_g`, `dx = Σ cos ψ_g σ_g`, `dy = Σ sin ψ_g σ_g`. Returns
/// the `(g, σ_g)` columns.
fn add_hull_rows(
    b: &mut ModelBuilder,
    f: crate::ir::FamilyId,
    (i, k): (usize, usize),
    heading: &[VarId],
    dirs: &[(f64, f64)],
    (sg, ddx, ddy): (VarId, VarId, VarId),
    (smin, smax): (f64, f64),
) -> Vec<(usize, VarId)> {
    let mut cols = Vec::new();
    let (mut sum, mut sx, mut sy) = (vec![(sg, -1.0)], vec![(ddx, -1.0)], vec![(ddy, -1.0)]);
    for (g, &(c, sn)) in dirs.iter().enumerate() {
        let h = heading[g];
        if !live(b, h) {
            continue;
        }
        let sgg = b.add_var(
            format!("sigma_{i}_{k}_{g}"),
            0.0,
            smax,
            VarKind::Continuous,
            f,
        );
        b.add_row(
            format!("dyn_hull_up_{i}_{k}_{g}"),
            f,
            &[(sgg, 1.0), (h, -smax)],
            f64::NEG_INFINITY,
            0.0,
        );
        if smin > 0.0 {
            b.add_row(
                format!("dyn_hull_lo_{i}_{k}_{g}"),
                f,
                &[(sgg, 1.0), (h, -smin)],
                0.0,
                f64::INFINITY,
            );
        }
        sum.push((sgg, 1.0));
        if c != 0.0 {
            sx.push((sgg, c));
        }
        if sn != 0.0 {
            sy.push((sgg, sn));
        }
        cols.push((g, sgg));
    }
    b.add_row(format!("dyn_hull_sigma_{i}_{k}"), f, &sum, 0.0, 0.0);
    b.add_row(format!("dyn_hull_x_{i}_{k}"), f, &sx, 0.0, 0.0);
    b.add_row(format!("dyn_hull_y_{i}_{k}"), f, &sy, 0.0, 0.0);
    cols
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_below_the_minimum_speed_ends_on_it() {
        // 0.1 m/s braked at -0.2 m/s² for 0.5 s, with solver noise: -4e-10 m/s left.
        let a = speed_keeping_accel(-0.2 - 8e-10, 0.1, 0.5, (0.0, 0.22));
        let next = 0.1 + a * 0.5;
        assert!(next.abs() <= 1e-15, "{next}");
        let a = speed_keeping_accel(0.04 + 2e-10, 0.2, 0.5, (0.0, 0.22));
        assert!((0.2 + a * 0.5 - 0.22).abs() <= 1e-15);
    }

    #[test]
    fn speeds_inside_the_bounds_or_far_outside_are_left_alone() {
        assert_eq!(speed_keeping_accel(0.1, 0.05, 0.5, (0.0, 0.22)), 0.1);
        // 1e-3 m/s below the minimum: the verifier's to report, not rounding to hide.
        assert_eq!(speed_keeping_accel(-0.202, 0.1, 0.5, (0.0, 0.22)), -0.202);
    }
}
