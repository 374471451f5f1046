//! Receding-horizon windows: the mission's formulation over H steps from a committed state, with
//! optional visits, a terminal cost and every robot at rest at the end ([`formulate_window`]).
//!
//! A window is the scenario **moved** to a state (the robots' positions and headings at some
//! step, [`moved_scenario`]), with only the targets still to visit (in the visiting order) and
//! N̄ = H, formulated by the families of the full model with the robots' speeds as the
//! [`InitialState`] ([`FamilySet::formulate_from`]). Dynamics, headings, chain, cones, line of
//! sight, no-facing and collision are the full model's families, unchanged: they hold at every
//! step of every window exactly as in the full model. Two families differ:
//!
//! - `window_targets` ([`WindowTargets`]) replaces `targets`. A window need not reach every
//!   target, so visits are optional and follow the visiting order: binaries q_p (p = 0..=m, m
//!   targets) say that exactly the first p are visited in the window, Σ q_p = 1, and target e has
//!   one visit binary b(e,k) per step k ≥ 1 that can reach it (the same indicator rows as
//!   `targets`), Σ_k b(e,k) = Σ_{p>e} q_p. The variable the `cost` family adds to the objective
//!   (the horizon N of the full model) is the window's estimate of the steps until the last
//!   target: est = N_w + Σ_p c_p, with N_w ≥ Σ_k k·b(e,k) for every e and N_w ≥ H when a target
//!   is left (q_m = 0), and c_p the **terminal cost** when exactly p targets are visited
//!   ([`TerminalCost`]): the leader's remaining path from its position r(H) through the
//!   unvisited targets, in steps of ξ_max·T, plus the steps it needs to regain full speed from
//!   rest. So the objective trades steps against effort exactly as the full model's N + effort.
//! - `rest_at_end` ([`RestAtEnd`]), added: every robot is at rest at the window's last step
//!   (ξ_i(H) = 0). This is the terminal set that makes the receding horizon recursively
//!   feasible: robots at rest keep the chain, cones, line of sight, no-facing and collision of
//!   their last step for ever (nothing moves; a heading never changes), so the tail of a window
//!   after its first steps, followed by standing still, is a feasible point of the next window
//!   (it is what [`Window::standing_start`] encodes as its MIP start).
//!   A window that reaches the plan's last step ([`WindowRequest::ends_plan`]) needs that
//!   terminal set only when it leaves a target for later: a window that visits every target is
//!   the end of the plan, and nothing follows it that the robots' speeds at its end could make
//!   infeasible (the full model, likewise, lets the robots arrive moving). There the rows become
//!   ξ_min·q_m ≤ ξ_i(H) ≤ ξ_max·q_m, with q_m = 1 exactly when every target is visited; a
//!   standing point still satisfies them, so the MIP start above is unchanged.
//!
//! The terminal cost is linear. For each p < m the path from the leader's start (p = 0) or the
//! p-th target (p ≥ 1) to the next target around the grown obstacles
//! ([`VisibilityGraph::shortest_path`]) gives a waypoint w, its first corner, and the remaining
//! length L(w) from there through the rest of the order; c_p ≥ (u·(r(H) − w) + L(w))/(ξ_max·T) +
//! restart for every direction u of a polyhedral norm ([`NORM_DIRECTIONS`] unit vectors, so
//! max_u u·(r − w) ≥ cos(π/16)·|r − w|), enforced when q_p = 1. Where the path turns a second
//! corner, a binary s_p lets the leader count from that corner instead once r(H) lies beyond the
//! line of the path's second segment (the side away from the start, where the second corner is in
//! view): without it, a leader that reached the first corner inside the window would gain nothing
//! by going on.
//!
//! The estimate also counts the steps the leader loses turning: Σ_g τ_p(g)·b(H, g) over its
//! heading binaries at the window's end, with τ_p(g) the loss of [`turn_steps`] from heading g
//! toward the leg's first segment (from the leader's start or the p-th target to w) at the
//! scenario's largest heading steps. Without it a leader facing away from its path gains nothing
//! in a window by turning toward it (the distance term sees positions only): where the turn must
//! come before any progress, e.g. because the relays must turn with it, every short window's
//! optimum was to stand still.

use super::bigm::{add_indicator_ge, add_indicator_le, clean, Indicator};
use super::targets::{possible_visit_steps_from, reach_by_step};
use super::{
    Assignment, ConstraintFamily, DecodeContext, EncodeError, FamilySet, Formulation,
    FormulationContext, FormulationError, FormulationOptions, InitialState,
};
use crate::geometry::{ConvexPolygon, HalfSpace, Vec2, VisibilityGraph};
use crate::ir::{VarId, VarKind};
use crate::plan::{AgentState, AgentTrajectory, Link, Plan};
use crate::scenario::Scenario;
use std::sync::Mutex;

/// Directions of the polyhedral norm of the terminal cost.
pub const NORM_DIRECTIONS: usize = 16;

/// One estimate of the leader's remaining path: from a waypoint on, with the region r(H) must be
/// in for it to count.
#[derive(Debug, Clone, PartialEq)]
pub struct LegOption {
    /// The waypoint w.
    pub waypoint: Vec2,
    /// Path length from w through the rest of the order (m).
    pub remaining: f64,
    /// Where the leader's last position must be (`None`: anywhere).
    pub region: Option<HalfSpace>,
}

/// The terminal cost of a window (see the [module docs](self)): for each p < m, the estimates
/// when exactly the first p targets are visited in the window.
#[derive(Debug, Clone, PartialEq)]
pub struct TerminalCost {
    /// `legs[p]`: one or two [`LegOption`]s (the first has no region).
    pub legs: Vec<Vec<LegOption>>,
    /// ξ_max·T: metres per step at full speed.
    pub step_length: f64,
    /// Steps lost by starting from rest instead of at full speed.
    pub restart_steps: f64,
    /// Unit vectors of the polyhedral norm.
    pub directions: Vec<Vec2>,
    /// `turn_steps[p][g]`: steps the leader loses turning from heading g at the window's end
    /// toward leg p's first direction ([`turn_steps`]); empty rows where the leg has no direction.
    pub turn_steps: Vec<Vec<f64>>,
}

/// The steps a robot heading `heading` loses before it drives along `direction` when it turns at
/// most `left` (radians, counter-clockwise) or `right` (clockwise) per step and each step drives
/// one step length along its new heading: Σ_k (1 − max(0, cos φ_k)) with φ_k the misalignment
/// left after k steps of turning (a step driven at more than 90° off is not driven at all, so it
/// is lost whole). 0 when aligned; no loss is counted when the robot cannot turn that way.
///
/// ```
/// use rccs_model::formulation::window::turn_steps;
/// use std::f64::consts::PI;
/// let rate = PI / 3.0; // 60° per step
/// assert_eq!(turn_steps(0.0, 0.0, rate, rate), 0.0);
/// assert_eq!(turn_steps(0.0, PI / 3.0, rate, rate), 0.0); // one turn, then aligned
/// // 90° off: 30° still off after the first step, which drives cos 30° of its length.
/// let quarter = turn_steps(0.0, PI / 2.0, rate, rate);
/// assert!((quarter - (1.0 - (PI / 6.0).cos())).abs() < 1e-12);
/// // Facing away: the first step drives 120° off (lost), the second 60° off (half lost).
/// assert!((turn_steps(0.0, PI, rate, rate) - 1.5).abs() < 1e-12);
/// ```
pub fn turn_steps(heading: f64, direction: f64, left: f64, right: f64) -> f64 {
    let tau = 2.0 * std::f64::consts::PI;
    let mut off = (direction - heading).rem_euclid(tau);
    if off > std::f64::consts::PI {
        off -= tau;
    }
    let rate = if off >= 0.0 { left } else { right };
    let mut off = off.abs();
    if off < 1e-9 || rate <= 1e-9 {
        return 0.0;
    }
    let mut lost = 0.0;
    while off > 1e-9 {
        off = (off - rate).max(0.0);
        lost += 1.0 - off.cos().max(0.0);
    }
    lost
}

impl TerminalCost {
    /// The cost (steps) of the leader ending at `r` with heading index `heading` (no turning term
    /// when `None`) and exactly `p < m` targets visited: the best option whose region holds `r`,
    /// and which option that is.
    pub fn value(&self, p: usize, r: Vec2, heading: Option<usize>) -> (f64, usize) {
        let turn = heading
            .and_then(|g| self.turn_steps.get(p).and_then(|t| t.get(g)))
            .copied()
            .unwrap_or(0.0);
        let (cost, option) = self.distance_value(p, r);
        (cost + turn, option)
    }

    /// [`TerminalCost::value`] without the turning term.
    fn distance_value(&self, p: usize, r: Vec2) -> (f64, usize) {
        self.legs[p]
            .iter()
            .enumerate()
            .filter(|(_, o)| o.region.is_none_or(|h| h.contains(r, 1e-9)))
            .map(|(i, o)| {
                let norm = self
                    .directions
                    .iter()
                    .map(|u| u.dot(&(r - o.waypoint)))
                    .fold(f64::NEG_INFINITY, f64::max);
                (
                    (norm + o.remaining) / self.step_length + self.restart_steps,
                    i,
                )
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or((0.0, 0))
    }
}

/// The steps a robot loses by starting from rest rather than at full speed: k − R(k)/(ξ_max·T)
/// once it has reached ξ_max (R(k) the farthest it can go in k steps), 0 if it never does.
pub fn restart_steps(scenario: &Scenario) -> f64 {
    let p = &scenario.params;
    let step = p.speed_max * p.sampling_period;
    let mut s = scenario.clone();
    // Enough steps to reach full speed: ξ_max/(a_max·T) of them, at most a thousand.
    let need = if p.accel_max > 0.0 {
        (p.speed_max / (p.accel_max * p.sampling_period)).ceil() as usize + 1
    } else {
        return 0.0;
    };
    s.params.max_horizon = need.clamp(1, 1000);
    let reach = reach_by_step(&s);
    let k = reach.len() - 1;
    if step > 0.0 {
        (k as f64 - reach[k] / step).max(0.0)
    } else {
        0.0
    }
}

/// A point of `target` the leader's centre can stand on: the centroid of its part in the free
/// region if that is outside every grown obstacle, else the free point of a grid over that part
/// nearest to it (the centroid of the target if there is none, which validation rules out).
pub fn target_point(scenario: &Scenario, target: &ConvexPolygon) -> Vec2 {
    let grown = scenario.grown_obstacles();
    let part = scenario
        .free_region()
        .to_polygon()
        .and_then(|box_| box_.intersection(target))
        .unwrap_or_else(|| target.clone());
    let c = part.centroid();
    let free = |p: Vec2| grown.iter().all(|o| o.signed_distance(p) >= 0.0);
    if free(c) {
        return c;
    }
    let (lo, hi) = part.bounding_box();
    let n = 24;
    let mut best: Option<(f64, Vec2)> = None;
    for i in 0..=n {
        for j in 0..=n {
            let p = Vec2::new(
                lo.x + (hi.x - lo.x) * i as f64 / n as f64,
                lo.y + (hi.y - lo.y) * j as f64 / n as f64,
            );
            if part.contains(p, 0.0) && free(p) {
                let d = (p - c).norm();
                if best.is_none_or(|b| d < b.0) {
                    best = Some((d, p));
                }
            }
        }
    }
    best.map_or(target.centroid(), |b| b.1)
}

/// The visibility graph of `scenario`'s grown obstacles in its free region: where the leader's
/// centre can go.
pub fn leader_graph(scenario: &Scenario) -> VisibilityGraph {
    let free = scenario.free_region();
    VisibilityGraph::new(scenario.grown_obstacles(), free.min, free.max)
}

/// The shortest path between two points, or the straight segment if the graph has none.
fn path_or_straight(
    graph: &VisibilityGraph,
    a: Vec2,
    b: Vec2,
) -> crate::geometry::visibility::Path {
    graph
        .shortest_path(a, b)
        .unwrap_or_else(|| crate::geometry::visibility::Path::through(vec![a, b]))
}

impl TerminalCost {
    /// The terminal cost of a window of `window` (the moved scenario, its targets in visiting
    /// order) whose leader starts at `start`, with `points[e]` the point aimed at in target e.
    pub fn new(window: &Scenario, graph: &VisibilityGraph, start: Vec2, points: &[Vec2]) -> Self {
        let p = &window.params;
        let m = points.len();
        // tail[e]: path length from target e's point through the targets after it.
        let mut tail = vec![0.0; m];
        for e in (0..m.saturating_sub(1)).rev() {
            tail[e] = tail[e + 1] + path_or_straight(graph, points[e], points[e + 1]).length;
        }
        // Leg q's options, and the leader's turning loss per heading toward its first segment.
        let (legs, turn_steps): (Vec<Vec<LegOption>>, Vec<Vec<f64>>) = (0..m)
            .map(|q| {
                let from = if q == 0 { start } else { points[q - 1] };
                let path = path_or_straight(graph, from, points[q]);
                let arc = path.arc_lengths();
                let after = |i: usize| path.length - arc[i] + tail[q];
                let mut options = vec![LegOption {
                    waypoint: path.points[1.min(path.points.len() - 1)],
                    remaining: after(1.min(path.points.len() - 1)),
                    region: None,
                }];
                if path.points.len() >= 3 {
                    let (v1, v2) = (path.points[1], path.points[2]);
                    let d = v2 - v1;
                    let mut n = Vec2::new(-d.y, d.x);
                    if n.dot(&(from - v1)) < 0.0 {
                        n = -n;
                    }
                    // Beyond the line through v1 and v2, on the side away from the start.
                    if let Ok(h) = HalfSpace::new(n, n.dot(&v1)) {
                        options.push(LegOption {
                            waypoint: v2,
                            remaining: after(2),
                            region: Some(h),
                        });
                    }
                }
                let d = options[0].waypoint - from;
                let turn = if d.norm() < 1e-9 {
                    Vec::new()
                } else {
                    let direction = d.y.atan2(d.x);
                    (0..p.orientations)
                        .map(|g| {
                            turn_steps(
                                window.heading_angle(g),
                                direction,
                                p.heading_step_max,
                                -p.heading_step_min,
                            )
                        })
                        .collect()
                };
                (options, turn)
            })
            .unzip();
        let directions = (0..NORM_DIRECTIONS)
            .map(|g| {
                let a = 2.0 * std::f64::consts::PI * g as f64 / NORM_DIRECTIONS as f64;
                Vec2::new(clean(a.cos()), clean(a.sin()))
            })
            .collect();
        TerminalCost {
            legs,
            step_length: p.speed_max * p.sampling_period,
            restart_steps: restart_steps(window),
            directions,
            turn_steps,
        }
    }
}

/// The family `window_targets` (replaces `targets` in a window; see the [module docs](self)).
///
/// One value formulates one window: it remembers the columns it created, which its
/// [`ConstraintFamily::encode`] writes (a second formulation with it replaces them).
#[derive(Debug)]
pub struct WindowTargets {
    /// The terminal cost of the window.
    pub cost: TerminalCost,
    columns: Mutex<WindowColumns>,
}

impl WindowTargets {
    /// The family for a window with terminal cost `cost`.
    pub fn new(cost: TerminalCost) -> WindowTargets {
        WindowTargets {
            cost,
            columns: Mutex::new(WindowColumns::default()),
        }
    }

    fn columns(&self) -> WindowColumns {
        self.columns.lock().map(|c| c.clone()).unwrap_or_default()
    }
}

/// The family `rest_at_end`: every robot at rest at the window's last step, or, with
/// `unless_all_visited`, only when the window leaves a target unvisited (see the
/// [module docs](self)).
#[derive(Debug, Clone, Copy, Default)]
pub struct RestAtEnd {
    /// Relax the rows when the window visits every target (its q_m = 1): for a window that
    /// reaches the plan's last step, whose end is then the plan's end.
    pub unless_all_visited: bool,
}

/// Name of a column of `window_targets`.
fn q_name(p: usize) -> String {
    format!("wq_{p}")
}

impl ConstraintFamily for WindowTargets {
    fn name(&self) -> &str {
        "window_targets"
    }

    fn required(&self) -> bool {
        true
    }

    /// The visit step of every target visited in the window; H + 1 for the others ("after the
    /// window"). The horizon is the last visit if every target is visited, else H.
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let n = ctx.vars.steps;
        plan.target_visits = ctx
            .vars
            .target
            .iter()
            .map(|cols| {
                let visits: Vec<(usize, f64)> = cols
                    .iter()
                    .enumerate()
                    .filter_map(|(k, c)| c.map(|id| (k, ctx.value(id))))
                    .collect();
                let total: f64 = visits.iter().map(|v| v.1).sum();
                if total > 0.5 {
                    visits
                        .iter()
                        .max_by(|a, b| a.1.total_cmp(&b.1))
                        .map_or(n + 1, |v| v.0)
                } else {
                    n + 1
                }
            })
            .collect();
        plan.horizon = if plan.target_visits.iter().all(|&k| k <= n) {
            plan.target_visits.iter().copied().max().unwrap_or(0)
        } else {
            n
        };
    }

    /// Visits as a prefix of the order (a target visited after one that is not counts as not
    /// visited), q, N_w, the active terminal cost and its option, est.
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        let n = v.steps;
        let m = v.target.len();
        let mut p = 0;
        while p < m && plan.target_visits[p] <= n && v.target[p][plan.target_visits[p]].is_some() {
            p += 1;
        }
        for (e, cols) in v.target.iter().enumerate() {
            for (k, c) in cols.iter().enumerate() {
                if let Some(id) = *c {
                    let on = e < p && plan.target_visits[e] == k;
                    out.set(id, if on { 1.0 } else { 0.0 });
                }
            }
        }
        let window = self.columns();
        for (q, &id) in window.q.iter().enumerate() {
            out.set(id, if q == p { 1.0 } else { 0.0 });
        }
        let last = (0..p).map(|e| plan.target_visits[e]).max().unwrap_or(0);
        let nw = if p < m { n.max(last) } else { last } as f64;
        if let Some(id) = window.nw {
            out.set(id, nw);
        }
        let leader = plan.agents.len().saturating_sub(1);
        let last = plan.state(leader, n);
        let r = last.map_or(Vec2::zeros(), |s| Vec2::new(s.position[0], s.position[1]));
        let heading = last.map(|s| s.heading_index);
        let mut active = 0.0;
        for q in 0..m {
            let (value, option) = if q == p {
                self.cost.value(q, r, heading)
            } else {
                (0.0, 0)
            };
            if q == p {
                active = value;
            }
            if let Some(&id) = window.c.get(q) {
                out.set(id, value);
            }
            if let Some(Some(id)) = window.s.get(q) {
                out.set(*id, if option == 1 { 1.0 } else { 0.0 });
            }
        }
        if let Some(h) = v.horizon {
            out.set(h, nw + active);
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let s = ctx.scenario;
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let n = v.steps;
        let m = s.targets.len();
        if self.cost.legs.len() != m {
            return Err(FormulationError::Options(format!(
                "window_targets: a terminal cost for {} targets, the window has {m}",
                self.cost.legs.len()
            )));
        }
        let leader = s.leader_index();
        let v0 = v.initial_speed.get(leader).copied().unwrap_or(0.0);
        let possible = possible_visit_steps_from(s, v0);
        let q: Vec<VarId> = (0..=m)
            .map(|p| b.add_var(q_name(p), 0.0, 1.0, VarKind::Binary, f))
            .collect();
        let ones: Vec<_> = q.iter().map(|&x| (x, 1.0)).collect();
        b.add_row("wq_one".to_string(), f, &ones, 1.0, 1.0);
        let nw = b.add_var("wN".to_string(), 0.0, n as f64, VarKind::Continuous, f);
        // N_w ≥ H unless every target is visited: N_w + H·q_m ≥ H.
        b.add_row(
            "wN_left".to_string(),
            f,
            &[(nw, 1.0), (q[m], n as f64)],
            n as f64,
            f64::INFINITY,
        );
        for (e, target) in s.targets.iter().enumerate() {
            let mut cols = vec![None; n + 1];
            let mut visit = Vec::new();
            let mut weighted = vec![(nw, 1.0)];
            for &k in possible[e].iter().filter(|&&k| k >= 1 && k <= n) {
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
                visit.push((bt, 1.0));
                weighted.push((bt, -(k as f64)));
                cols[k] = Some(bt);
            }
            // Visited in the window exactly when more than e targets are.
            visit.extend(q[(e + 1)..].iter().map(|&x| (x, -1.0)));
            b.add_row(format!("wvisit_{e}"), f, &visit, 0.0, 0.0);
            b.add_row(format!("wN_{e}"), f, &weighted, 0.0, f64::INFINITY);
            v.target.push(cols);
        }
        // The terminal cost of each p < m.
        let free = s.free_region();
        let corners = [
            Vec2::new(free.min.x, free.min.y),
            Vec2::new(free.max.x, free.min.y),
            Vec2::new(free.min.x, free.max.y),
            Vec2::new(free.max.x, free.max.y),
        ];
        let step = self.cost.step_length;
        let (rx, ry) = (v.rx[leader][n], v.ry[leader][n]);
        // The leader's heading binaries at the window's end, for the turning term.
        let heading_end: Vec<VarId> = v.heading[leader][n].clone();
        let mut total = vec![(nw, 1.0)];
        let mut largest: f64 = 0.0;
        let mut columns = WindowColumns {
            q: q.clone(),
            nw: Some(nw),
            c: Vec::new(),
            s: Vec::new(),
        };
        for (p, options) in self.cost.legs.iter().enumerate() {
            let turn: &[f64] = self
                .cost
                .turn_steps
                .get(p)
                .map(Vec::as_slice)
                .filter(|t| t.len() == heading_end.len())
                .unwrap_or(&[]);
            let turn_max = turn.iter().copied().fold(0.0, f64::max);
            let cmax = options
                .iter()
                .map(|o| {
                    let far = corners
                        .iter()
                        .map(|c| (c - o.waypoint).norm())
                        .fold(0.0, f64::max);
                    (far + o.remaining) / step + self.cost.restart_steps + turn_max
                })
                .fold(0.0, f64::max);
            largest = largest.max(cmax);
            let c = b.add_var(format!("wc_{p}"), 0.0, cmax, VarKind::Continuous, f);
            let choice = (options.len() > 1)
                .then(|| b.add_var(format!("ws_{p}"), 0.0, 1.0, VarKind::Binary, f));
            columns.c.push(c);
            columns.s.push(choice);
            for (oi, o) in options.iter().enumerate() {
                let mut ind = vec![Indicator::on(q[p])];
                if let Some(sp) = choice {
                    ind.push(if oi == 0 {
                        Indicator::off(sp)
                    } else {
                        Indicator::on(sp)
                    });
                }
                for (g, u) in self.cost.directions.iter().enumerate() {
                    let mut terms: Vec<_> = [(c, 1.0), (rx, -u.x / step), (ry, -u.y / step)]
                        .into_iter()
                        .filter(|t| t.1 != 0.0)
                        .collect();
                    terms.extend(
                        heading_end
                            .iter()
                            .zip(turn)
                            .filter(|(_, &t)| t > 0.0)
                            .map(|(&b, &t)| (b, -t)),
                    );
                    let rhs = (o.remaining - u.dot(&o.waypoint)) / step + self.cost.restart_steps;
                    add_indicator_ge(b, format!("wcost_{p}_{oi}_{g}"), f, &terms, rhs, &ind)?;
                }
                if let (Some(h), Some(sp)) = (o.region, choice) {
                    let terms: Vec<_> = [(rx, clean(h.normal.x)), (ry, clean(h.normal.y))]
                        .into_iter()
                        .filter(|t| t.1 != 0.0)
                        .collect();
                    add_indicator_le(
                        b,
                        format!("wregion_{p}_{oi}"),
                        f,
                        &terms,
                        h.offset,
                        &[Indicator::on(sp)],
                    )?;
                }
            }
            total.push((c, 1.0));
        }
        let est = b.add_var(
            "west".to_string(),
            0.0,
            n as f64 + largest,
            VarKind::Continuous,
            f,
        );
        let mut row = vec![(est, 1.0)];
        row.extend(total.iter().map(|&(x, c)| (x, -c)));
        b.add_row("west_def".to_string(), f, &row, 0.0, 0.0);
        v.horizon = Some(est);
        v.all_visited = Some(q[m]);
        if let Ok(mut kept) = self.columns.lock() {
            *kept = columns;
        }
        Ok(())
    }
}

/// The columns of `window_targets` other than the visit binaries (kept by the family when it adds
/// itself, for [`ConstraintFamily::encode`]).
#[derive(Debug, Clone, Default)]
struct WindowColumns {
    q: Vec<VarId>,
    nw: Option<VarId>,
    c: Vec<VarId>,
    s: Vec<Option<VarId>>,
}

impl ConstraintFamily for RestAtEnd {
    fn name(&self) -> &str {
        "rest_at_end"
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let f = ctx.builder.family(self.name());
        let v = &*ctx.vars;
        let n = v.steps;
        let finished = match (self.unless_all_visited, v.all_visited) {
            (false, _) => None,
            (true, Some(q)) => Some(q),
            (true, None) => {
                return Err(FormulationError::Options(
                    "rest_at_end: relaxed when every target is visited, but no window_targets \
                     family created the binary that says so"
                        .into(),
                ))
            }
        };
        for i in 0..v.n_agents {
            if i == ctx.scenario.base_index() {
                continue;
            }
            let speed = v.speed[i][n];
            match finished {
                None => {
                    ctx.builder
                        .add_row(format!("rest_{i}"), f, &[(speed, 1.0)], 0.0, 0.0);
                }
                Some(q) => {
                    // ξ_min·q ≤ ξ(H) ≤ ξ_max·q: the variable's own bounds when q = 1, rest when 0.
                    let (lo, hi) = ctx
                        .builder
                        .var(speed)
                        .map_or((0.0, 0.0), |x| (x.lower, x.upper));
                    if !(lo.is_finite() && hi.is_finite()) {
                        return Err(FormulationError::Options(format!(
                            "rest_at_end: the speed of agent {i} at step {n} has infinite bounds"
                        )));
                    }
                    ctx.builder.add_row(
                        format!("rest_{i}_hi"),
                        f,
                        &[(speed, 1.0), (q, -hi)],
                        f64::NEG_INFINITY,
                        0.0,
                    );
                    if lo < 0.0 {
                        ctx.builder.add_row(
                            format!("rest_{i}_lo"),
                            f,
                            &[(speed, 1.0), (q, -lo)],
                            0.0,
                            f64::INFINITY,
                        );
                    }
                }
            }
        }
        Ok(())
    }
}

/// `scenario` moved to a state: every agent at the position and heading of `start[i]`, only the
/// targets `targets` (in that order), and N̄ = `steps`. Speeds are not part of a scenario: they
/// are the window's [`InitialState`].
pub fn moved_scenario(
    scenario: &Scenario,
    start: &[AgentState],
    targets: &[usize],
    steps: usize,
) -> Scenario {
    let mut s = scenario.clone();
    for (agent, state) in s.agents.iter_mut().zip(start) {
        agent.position = Vec2::new(state.position[0], state.position[1]);
        agent.heading_index = state.heading_index;
    }
    s.targets = targets
        .iter()
        .filter_map(|&e| scenario.targets.get(e).cloned())
        .collect();
    s.params.max_horizon = steps;
    s
}

/// What a window is built from.
#[derive(Debug, Clone, Copy)]
pub struct WindowRequest<'a> {
    /// The mission.
    pub scenario: &'a Scenario,
    /// Every agent's state at the window's first step (its speed included).
    pub start: &'a [AgentState],
    /// The targets still to visit (indices into the mission's targets), in visiting order.
    pub targets: &'a [usize],
    /// H, the window's number of steps (≥ 1).
    pub steps: usize,
    /// The formulation of the full model.
    pub options: &'a FormulationOptions,
    /// The families of the full model (its `targets` family is replaced, `rest_at_end` added).
    pub families: &'a FamilySet,
    /// Where the leader's centre can go ([`leader_graph`] of the mission).
    pub graph: &'a VisibilityGraph,
    /// The point aimed at in each of the mission's targets ([`target_point`]).
    pub points: &'a [Vec2],
    /// The window reaches the plan's last step, so a window that visits every target is the end
    /// of the plan and its robots need not stop ([`RestAtEnd::unless_all_visited`]). Set it only
    /// when the plan is cut at or before the window's end.
    pub ends_plan: bool,
}

/// A formulated window: the moved scenario, the speeds it starts with, its targets and its MILP.
#[derive(Debug, Clone)]
pub struct Window {
    /// The mission moved to the window's first state ([`moved_scenario`]).
    pub scenario: Scenario,
    /// The agents' speeds at the window's first step.
    pub initial: InitialState,
    /// The mission's indices of the window's targets, in visiting order.
    pub targets: Vec<usize>,
    /// The terminal cost.
    pub cost: TerminalCost,
    /// The window's MILP.
    pub formulation: Formulation,
}

/// Formulates the window `request` describes (see the [module docs](self)).
///
/// Errors: those of [`FamilySet::formulate_from`], and [`FormulationError::Options`] when the
/// request has no step or no target, or its family set has no `targets` family to replace.
pub fn formulate_window(request: &WindowRequest<'_>) -> Result<Window, FormulationError> {
    let r = request;
    if r.steps == 0 || r.targets.is_empty() {
        return Err(FormulationError::Options(format!(
            "a window needs at least one step and one target (got {} steps, {} targets)",
            r.steps,
            r.targets.len()
        )));
    }
    if r.start.len() != r.scenario.n_agents() {
        return Err(FormulationError::Options(format!(
            "a window start with {} agent states for {} agents",
            r.start.len(),
            r.scenario.n_agents()
        )));
    }
    let scenario = moved_scenario(r.scenario, r.start, r.targets, r.steps);
    let initial = InitialState::with_speeds(r.start.iter().map(|s| s.speed).collect());
    let leader = scenario.leader_index();
    let start = scenario.agents[leader].position;
    let points: Vec<Vec2> = r
        .targets
        .iter()
        .map(|&e| r.points.get(e).copied().unwrap_or_else(Vec2::zeros))
        .collect();
    let cost = TerminalCost::new(&scenario, r.graph, start, &points);
    let families = r
        .families
        .clone()
        .replace("targets", WindowTargets::new(cost.clone()))
        .and_then(|set| {
            set.with(RestAtEnd {
                unless_all_visited: r.ends_plan,
            })
        })
        .map_err(|e| FormulationError::Options(format!("window families: {e}")))?;
    let formulation = families.formulate_from(&scenario, r.options, &initial)?;
    Ok(Window {
        scenario,
        initial,
        targets: r.targets.to_vec(),
        cost,
        formulation,
    })
}

impl Window {
    /// H, the window's number of steps.
    pub fn steps(&self) -> usize {
        self.scenario.params.max_horizon
    }

    /// A plan of the window: every agent follows `prefix[i]` (its states at the window's steps
    /// 0..=j, j ≤ H, the last one at rest) with the links `links` (one list per prefix step),
    /// then stands still to step H; each target counts as visited at the first step k ≥ 1 at
    /// which the leader is inside it. The tail of an earlier window, continued this way, is a
    /// feasible point of this one (see the [module docs](self)); `None` if the shapes do not fit.
    pub fn continued_plan(&self, prefix: &[Vec<AgentState>], links: &[Vec<Link>]) -> Option<Plan> {
        let n = self.steps();
        let s = &self.scenario;
        if prefix.len() != s.n_agents()
            || links.is_empty()
            || prefix.iter().any(|p| p.len() != links.len())
        {
            return None;
        }
        let j = (links.len() - 1).min(n);
        let agents = prefix
            .iter()
            .zip(&s.agents)
            .map(|(states, agent)| {
                let mut out: Vec<AgentState> = states[..=j]
                    .iter()
                    .enumerate()
                    .map(|(k, st)| AgentState {
                        step: k,
                        time: s.time_of_step(k),
                        ..st.clone()
                    })
                    .collect();
                let last = out[j].clone();
                out[j].accel = 0.0;
                out[j].displacement = 0.0;
                out[j].heading_increment = 0.0;
                for k in (j + 1)..=n {
                    out.push(AgentState {
                        step: k,
                        time: s.time_of_step(k),
                        speed: 0.0,
                        accel: 0.0,
                        displacement: 0.0,
                        heading_increment: 0.0,
                        ..last.clone()
                    });
                }
                AgentTrajectory {
                    role: agent.role,
                    states: out,
                }
            })
            .collect::<Vec<_>>();
        let mut all_links: Vec<Vec<Link>> = links[..=j].to_vec();
        while all_links.len() < n + 1 {
            all_links.push(links[j].clone());
        }
        let leader = s.leader_index();
        let target_visits = s
            .targets
            .iter()
            .map(|t| {
                (1..=n)
                    .find(|&k| {
                        let p = &agents[leader].states[k].position;
                        t.contains(Vec2::new(p[0], p[1]), 1e-9)
                    })
                    .unwrap_or(n + 1)
            })
            .collect();
        Some(Plan {
            scenario: s.name.clone(),
            sampling_period: s.params.sampling_period,
            horizon: n,
            max_horizon: n,
            objective: 0.0,
            agents,
            links: all_links,
            target_visits,
        })
    }

    /// [`Window::continued_plan`] encoded as a solution of the window's MILP (its MIP start);
    /// `None` if it does not fit or violates a row.
    pub fn standing_start(
        &self,
        prefix: &[Vec<AgentState>],
        links: &[Vec<Link>],
    ) -> Option<Vec<f64>> {
        let plan = self.continued_plan(prefix, links)?;
        self.formulation.encode(&plan).ok()
    }

    /// The window's plan decoded from a solution (window-local steps; a target not visited in
    /// the window has visit step H + 1).
    pub fn decode(&self, x: &[f64]) -> Plan {
        self.formulation.decode(&self.scenario, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::check::{check_solution, Tolerances};
    use crate::plan::AgentState;

    /// Every agent of `s` at its start pose, at rest (step 0).
    fn at_rest(s: &Scenario) -> Vec<AgentState> {
        s.agents
            .iter()
            .map(|a| AgentState {
                step: 0,
                time: 0.0,
                position: [a.position.x, a.position.y],
                heading_index: a.heading_index,
                heading: s.heading_angle(a.heading_index),
                speed: 0.0,
                accel: 0.0,
                displacement: 0.0,
                heading_increment: 0.0,
            })
            .collect()
    }

    fn paper_window(targets: &[usize], steps: usize, ends_plan: bool) -> (Scenario, Window) {
        let s = Scenario::paper_4x3();
        let graph = leader_graph(&s);
        let points: Vec<Vec2> = s.targets.iter().map(|t| target_point(&s, t)).collect();
        let start = at_rest(&s);
        let window = formulate_window(&WindowRequest {
            scenario: &s,
            start: &start,
            targets,
            steps,
            options: &FormulationOptions::default(),
            families: &FamilySet::builtin(),
            graph: &graph,
            points: &points,
            ends_plan,
        })
        .expect("the paper start formulates");
        (s, window)
    }

    /// The scenario's start standing still with the file-order chain, encoded for `window`.
    fn standing_point(s: &Scenario, window: &Window) -> Vec<f64> {
        let prefix: Vec<Vec<AgentState>> = at_rest(s).into_iter().map(|a| vec![a]).collect();
        let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
        window
            .standing_start(&prefix, &[chain])
            .expect("the standing start encodes")
    }

    /// `x` satisfies every row of `window` by the IR's exact checker.
    fn assert_feasible(window: &Window, x: &[f64]) {
        let tol = Tolerances::default();
        let check = check_solution(&window.formulation.model, x, &tol);
        assert!(check.is_feasible(&tol), "{check:?}");
    }

    #[test]
    fn standing_still_is_a_feasible_point_of_the_first_window() {
        // Recursive feasibility starts here: the scenario's start, standing still with the
        // file-order chain, satisfies every row of the default (segment-safe, rotation-window)
        // families of a window, by the exact checker of the IR.
        let (s, window) = paper_window(&[0, 1], 4, false);
        let x = standing_point(&s, &window);
        assert_feasible(&window, &x);
        // Nobody moves in the decoded plan, no target is visited, and every robot ends at rest.
        let plan = window.decode(&x);
        assert_eq!(plan.target_visits, vec![5, 5]);
        for a in &plan.agents {
            assert!(a.states.iter().all(|st| st.speed == 0.0));
            assert_eq!(a.states[0].position, a.states[4].position);
        }
    }

    #[test]
    fn a_window_ending_the_plan_may_arrive_moving_only_when_it_visits_every_target() {
        // Without `ends_plan` every robot stops at the window's end whatever it visits; with it,
        // the leader may end moving exactly when q_m = 1 (every target visited), and standing
        // still stays a feasible point (the MIP start of recursive feasibility).
        let (s, resting) = paper_window(&[0, 1], 4, false);
        let (_, ending) = paper_window(&[0, 1], 4, true);
        let leader = s.leader_index();
        let rest_rows_hold = |w: &Window, moving: bool, all_visited: bool| -> bool {
            let mut x = standing_point(&s, w);
            let v = &w.formulation.vars;
            if moving {
                x[v.speed[leader][4].0] = s.params.speed_max;
            }
            let q = w.formulation.vars.all_visited.expect("a window has q_m");
            x[q.0] = if all_visited { 1.0 } else { 0.0 };
            let model = &w.formulation.model;
            let family = model
                .families()
                .iter()
                .position(|f| f == "rest_at_end")
                .expect("the family exists");
            let activity = model.row_activities(&x);
            model
                .rows()
                .iter()
                .zip(&activity)
                .filter(|(r, _)| r.family.0 == family)
                .all(|(r, &a)| a >= r.lower - 1e-9 && a <= r.upper + 1e-9)
        };
        for all_visited in [false, true] {
            assert!(rest_rows_hold(&resting, false, all_visited));
            assert!(!rest_rows_hold(&resting, true, all_visited));
            assert!(rest_rows_hold(&ending, false, all_visited));
        }
        assert!(!rest_rows_hold(&ending, true, false));
        assert!(rest_rows_hold(&ending, true, true));
        // Standing still satisfies every row of the relaxed window too.
        assert_feasible(&ending, &standing_point(&s, &ending));
    }

    #[test]
    fn the_terminal_cost_counts_the_turn_toward_the_path() {
        // From the paper's start: the heading nearest the path's first segment loses nothing,
        // the one facing away at least a step, and the estimate adds the loss of the heading the
        // leader ends with to the distance term.
        let (s, window) = paper_window(&[0, 1], 4, false);
        let cost = &window.cost;
        let n = s.params.orientations;
        let turn = &cost.turn_steps[0];
        assert_eq!(turn.len(), n);
        let start = s.agents[s.leader_index()].position;
        let d = cost.legs[0][0].waypoint - start;
        let direction = d.y.atan2(d.x);
        let off = |g: usize| {
            let a = (s.heading_angle(g) - direction).rem_euclid(std::f64::consts::TAU);
            a.min(std::f64::consts::TAU - a)
        };
        let toward = (0..n).min_by(|&a, &b| off(a).total_cmp(&off(b))).unwrap();
        let away = (0..n).max_by(|&a, &b| off(a).total_cmp(&off(b))).unwrap();
        assert!(turn[toward] < 0.01, "{turn:?}");
        assert!(turn[away] >= 1.0, "{turn:?}");
        // The loss grows with the misalignment.
        for a in 0..n {
            for b in 0..n {
                if off(a) < off(b) - 1e-9 {
                    assert!(turn[a] <= turn[b] + 1e-12, "{a} {b}: {turn:?}");
                }
            }
        }
        let (distance, _) = cost.value(0, start, None);
        let (facing_away, _) = cost.value(0, start, Some(away));
        assert!((facing_away - distance - turn[away]).abs() < 1e-12);
    }

    #[test]
    fn the_terminal_cost_goes_around_the_grown_obstacle_in_the_way() {
        // From the leader's start (2.1, 2.2) the straight line to the second target (3.5, 2.5)
        // crosses obstacle 2 (x 2.6–2.9, y 1.7–3.0) grown by the body: the cost counts the path
        // around it, from its first corner on.
        let (s, window) = paper_window(&[1], 4, false);
        let cost = &window.cost;
        let start = s.agents[s.leader_index()].position;
        let goal = target_point(&s, &s.targets[1]);
        let grown = s.grown_obstacles();
        let corner = cost.legs[0][0].waypoint;
        assert!(
            grown.iter().any(|o| o.signed_distance(corner).abs() < 1e-6),
            "the waypoint {corner:?} is a grown corner"
        );
        assert!(grown.iter().all(|o| o.signed_distance(corner) > -1e-9));
        let straight = (goal - start).norm();
        let around = (corner - start).norm() + cost.legs[0][0].remaining;
        assert!(around > straight + 0.05, "{around} vs {straight}");
        let (value, _) = cost.value(0, start, None);
        let steps = straight / cost.step_length + cost.restart_steps;
        assert!(value > steps, "{value} vs the straight line's {steps}");
    }
}
