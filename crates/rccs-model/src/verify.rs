//! The plan verifier: every requirement of a plan checked with continuous geometry only, never reusing the MILP rows.
//!
//! [`verify_plan`] judges a [`Plan`] against its [`Scenario`] independently of the formulation
//! that produced it: it recomputes the dynamics, measures bodies against the grown obstacles, the
//! free region and each other, tests every light link against the TRUE circular sector shrunk by
//! the rotation allowance d and against the ORIGINAL obstacles with an exact segment clip, checks
//! the no-facing rule, searches a directed path base → leader at every step, checks the target
//! visits and recomputes the objective. Every violation is reported (nothing stops at the first
//! one) with the quantity it measured, so a report says how wrong a plan is, not only that it is.
//!
//! The list of checks, for every step k in 0..=N̄ (inputs on 0..N̄):
//!
//! | kind | check |
//! |---|---|
//! | [`ViolationKind::Shape`] | agents (count and roles), N̄ + 1 states each with `step == k` and `time == kT`, N̄ + 1 link lists, one visit per target, T, N ≤ N̄, N = max(visits), inputs 0 at k = N̄, every number finite |
//! | [`ViolationKind::InitialState`] | k = 0: the scenario's position and heading, ξ(0) = 0 |
//! | [`ViolationKind::BaseMoved`] | the base keeps r, ξ = 0, a = 0 (and its heading unless it rotates) |
//! | [`ViolationKind::Dynamics`] | σ(k) = ξ(k)T + a(k)T²/2 (the plan's field), ξ(k+1) = ξ(k) + a(k)T, r(k+1) = r(k) + σ(k)(cos ψ(k), sin ψ(k)) |
//! | [`ViolationKind::SpeedBound`], [`ViolationKind::AccelBound`] | ξ(k) ∈ [ξ_min, ξ_max], a(k) ∈ [a_min, a_max] |
//! | [`ViolationKind::HeadingOffGrid`] | `heading == 2π·heading_index/n_ψ`, index < n_ψ |
//! | [`ViolationKind::HeadingIncrement`] | wrap(ψ(k+1) − ψ(k)) ∈ [Δψ_min, Δψ_max], and the plan's `heading_increment` field agrees |
//! | [`ViolationKind::Region`] | the centre in [`Scenario::free_region`] |
//! | [`ViolationKind::ObstacleCollision`] | the centre not inside any obstacle grown by the padded body |
//! | [`ViolationKind::RobotCollision`] | \|Δx\| ≥ s or \|Δy\| ≥ s for every pair, s = [`Scenario::body_side`] |
//! | [`ViolationKind::InvalidLink`] | the transmitter is the base or a relay, the receiver a relay or the leader, no self link |
//! | [`ViolationKind::LinkOutOfCone`] | the receiver in the transmitter's true sector shrunk by d ([`LightCone::sector_margin`]) |
//! | [`ViolationKind::LinkBlocked`] | the segment between the centres misses every original obstacle ([`segment_clip`]) |
//! | [`ViolationKind::LinkFacing`] | a relay receiver does not have the transmitter inside its own (unshrunk) cone polytope |
//! | [`ViolationKind::ChainBroken`] | a directed path base → leader over the step's links |
//! | [`ViolationKind::TargetMissed`] | each target visited at a step ≤ N with the leader's centre inside it |
//! | [`ViolationKind::Objective`] | the plan's objective equals N + Σ_{k<N̄} Σ_i (γ_a\|a_i(k)\| + γ_Δψ\|Δψ̄_i(k)\|) recomputed from the states |
//!
//! The tolerance of [`VerifyOptions`] applies to every comparison: absolute in metres, m/s,
//! m/s², radians and seconds, relative (to max(1, |objective|)) for the objective. A
//! segment is blocked when part of it lies deeper than the tolerance inside an obstacle (a line
//! of sight grazing a corner or running along a face is clear). Malformed plans (wrong lengths,
//! NaN) never panic: they are [`ViolationKind::Shape`] violations, and the checks that need a
//! missing or non-finite state are skipped.
//!
//! ```
//! use rccs_model::plan::{AgentControls, Link, Plan};
//! use rccs_model::scenario::Scenario;
//! use rccs_model::verify::{verify_plan, VerifyOptions, ViolationKind};
//! let s = Scenario::paper_4x3();
//! let n = s.params.max_horizon;
//! // Everyone stays still: the chain holds, but the leader never reaches the targets.
//! let controls: Vec<_> = s.agents.iter().map(|a| AgentControls::idle(n, a.heading_index)).collect();
//! let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
//! let plan = Plan::from_controls(&s, &controls, vec![chain; n + 1], vec![3, 5]).unwrap();
//! let report = verify_plan(&s, &plan, &VerifyOptions::default());
//! assert!(!report.is_valid());
//! assert!(report.has(|k| matches!(k, ViolationKind::TargetMissed { target: 1 })));
//! assert!(!report.has(|k| matches!(k, ViolationKind::ChainBroken)));
//! assert_eq!(report.checked_steps, n + 1);
//! ```

use std::collections::VecDeque;
use std::fmt;

use serde::Serialize;

use crate::geometry::{padded_square, segment_clip, ConvexPolygon, LightCone, Vec2};
use crate::plan::{wrap_angle, AgentState, Plan};
use crate::scenario::{Role, Scenario};

/// Options of [`verify_plan`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VerifyOptions {
    /// Tolerance of every comparison (absolute; relative to max(1, |objective|) for the
    /// objective). Default 1e-6. A negative or non-finite value is treated as 0.
    pub tolerance: f64,
}

impl Default for VerifyOptions {
    fn default() -> Self {
        VerifyOptions { tolerance: 1e-6 }
    }
}

/// What a [`Violation`] violates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum ViolationKind {
    /// The plan does not fit the scenario: numbers of agents, steps, link lists or visits, roles,
    /// step indices and times, T, N > N̄ or N ≠ max(visits), inputs at k = N̄, non-finite numbers.
    Shape,
    /// Step 0 differs from the scenario's initial pose, or ξ(0) ≠ 0.
    InitialState,
    /// The base moves (r, ξ or a), or turns although it may not rotate.
    BaseMoved,
    /// The displacement field, the speed update or the position update is violated.
    Dynamics,
    /// ξ outside [ξ_min, ξ_max].
    SpeedBound,
    /// a outside [a_min, a_max].
    AccelBound,
    /// The heading is not the grid angle of its index, or the index is off the grid.
    HeadingOffGrid,
    /// The wrapped increment is outside [Δψ_min, Δψ_max], or the plan's increment field
    /// disagrees with the headings.
    HeadingIncrement,
    /// The centre is outside the free region (the area shrunk by s/2).
    Region,
    /// The padded body overlaps an obstacle (the centre is inside the grown obstacle).
    ObstacleCollision {
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// Two padded bodies overlap (`agent` and `other`).
    RobotCollision {
        /// Index of the other agent.
        other: usize,
    },
    /// The receiver is outside the transmitter's true sector shrunk by d.
    LinkOutOfCone {
        /// The receiver.
        to: usize,
    },
    /// The line of sight crosses an obstacle.
    LinkBlocked {
        /// The receiver.
        to: usize,
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// A relay receives from the front: the transmitter is inside the receiver's own cone.
    LinkFacing {
        /// The receiver.
        to: usize,
    },
    /// A link that cannot exist: the base receives, the leader transmits, a self link or an
    /// unknown agent.
    InvalidLink {
        /// The receiver.
        to: usize,
    },
    /// No directed path base → leader at this step.
    ChainBroken,
    /// A target is not visited (no visit, a visit after N, or the leader not inside it).
    TargetMissed {
        /// Index of the target.
        target: usize,
    },
    /// The plan's objective differs from the recomputed one.
    Objective,
}

impl ViolationKind {
    /// A short snake_case name of the kind, without its indices (e.g. `"link_blocked"`).
    pub fn name(&self) -> &'static str {
        match self {
            ViolationKind::Shape => "shape",
            ViolationKind::InitialState => "initial_state",
            ViolationKind::BaseMoved => "base_moved",
            ViolationKind::Dynamics => "dynamics",
            ViolationKind::SpeedBound => "speed_bound",
            ViolationKind::AccelBound => "accel_bound",
            ViolationKind::HeadingOffGrid => "heading_off_grid",
            ViolationKind::HeadingIncrement => "heading_increment",
            ViolationKind::Region => "region",
            ViolationKind::ObstacleCollision { .. } => "obstacle_collision",
            ViolationKind::RobotCollision { .. } => "robot_collision",
            ViolationKind::LinkOutOfCone { .. } => "link_out_of_cone",
            ViolationKind::LinkBlocked { .. } => "link_blocked",
            ViolationKind::LinkFacing { .. } => "link_facing",
            ViolationKind::InvalidLink { .. } => "invalid_link",
            ViolationKind::ChainBroken => "chain_broken",
            ViolationKind::TargetMissed { .. } => "target_missed",
            ViolationKind::Objective => "objective",
        }
    }
}

impl fmt::Display for ViolationKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.name();
        match *self {
            ViolationKind::ObstacleCollision { obstacle } => {
                write!(f, "{name}(obstacle {obstacle})")
            }
            ViolationKind::RobotCollision { other } => write!(f, "{name}(other {other})"),
            ViolationKind::LinkOutOfCone { to }
            | ViolationKind::LinkFacing { to }
            | ViolationKind::InvalidLink { to } => write!(f, "{name}(to {to})"),
            ViolationKind::LinkBlocked { to, obstacle } => {
                write!(f, "{name}(to {to}, obstacle {obstacle})")
            }
            ViolationKind::TargetMissed { target } => write!(f, "{name}(target {target})"),
            _ => f.write_str(name),
        }
    }
}

/// One violated requirement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Violation {
    /// What is violated.
    pub kind: ViolationKind,
    /// The agent concerned (the transmitter for link kinds, the first of a pair for robot
    /// collisions), if any.
    pub agent: Option<usize>,
    /// The step k concerned, if any.
    pub step: Option<usize>,
    /// The measured size of the violation, in the quantity's unit: metres of penetration,
    /// distance or position error, m/s or m/s² beyond a bound, radians, seconds, the objective
    /// difference, metres of line of sight inside an obstacle; a count for shape mismatches,
    /// steps for late visits, 1 for discrete facts (invalid link, broken chain, a role), and
    /// infinity for a target without a visit.
    pub amount: f64,
    /// A human-readable explanation naming agents by their scenario label.
    pub message: String,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}]", self.kind)?;
        if let Some(i) = self.agent {
            write!(f, " agent {i}")?;
        }
        if let Some(k) = self.step {
            write!(f, " step {k}")?;
        }
        write!(f, ": {} (amount {:.3e})", self.message, self.amount)
    }
}

/// The outcome of [`verify_plan`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VerifyReport {
    /// Every violation found, in check order (shape, initial state, per agent and step, bodies,
    /// links and chain per step, targets, objective).
    pub violations: Vec<Violation>,
    /// The objective recomputed from the plan's states and its N (NaN if states are missing or
    /// non-finite).
    pub recomputed_objective: f64,
    /// The number of steps k in 0..=N̄ at which every agent had a finite state, so that every
    /// per-step check ran.
    pub checked_steps: usize,
}

impl VerifyReport {
    /// Whether the plan satisfies every requirement (no violation).
    pub fn is_valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// Whether some violation's kind satisfies `pred`, e.g.
    /// `report.has(|k| matches!(k, ViolationKind::LinkBlocked { .. }))`.
    pub fn has(&self, pred: impl Fn(&ViolationKind) -> bool) -> bool {
        self.violations.iter().any(|v| pred(&v.kind))
    }

    /// The number of violations whose kind satisfies `pred`.
    pub fn count(&self, pred: impl Fn(&ViolationKind) -> bool) -> usize {
        self.violations.iter().filter(|v| pred(&v.kind)).count()
    }

    /// The distinct kind names present ([`ViolationKind::name`]), sorted.
    pub fn kind_names(&self) -> Vec<&'static str> {
        let mut names: Vec<&'static str> = self.violations.iter().map(|v| v.kind.name()).collect();
        names.sort_unstable();
        names.dedup();
        names
    }

    /// The violation with the largest amount among those whose kind satisfies `pred`.
    pub fn worst(&self, pred: impl Fn(&ViolationKind) -> bool) -> Option<&Violation> {
        self.violations
            .iter()
            .filter(|v| pred(&v.kind))
            .max_by(|a, b| a.amount.total_cmp(&b.amount))
    }
}

impl fmt::Display for VerifyReport {
    /// A summary line, then every violation on its own line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_valid() {
            write!(
                f,
                "plan valid: {} steps checked, recomputed objective {}",
                self.checked_steps, self.recomputed_objective
            )
        } else {
            write!(
                f,
                "plan INVALID: {} violation(s), {} steps checked, recomputed objective {}",
                self.violations.len(),
                self.checked_steps,
                self.recomputed_objective
            )?;
            for v in &self.violations {
                write!(f, "\n  {v}")?;
            }
            Ok(())
        }
    }
}

/// Verifies `plan` against `scenario` (see the module documentation for the list of checks).
///
/// The scenario is assumed validated; a hand-built one with invalid cone or body parameters is
/// reported as a [`ViolationKind::Shape`] violation and the checks needing them are skipped.
/// Never panics.
pub fn verify_plan(scenario: &Scenario, plan: &Plan, options: &VerifyOptions) -> VerifyReport {
    let tol = if options.tolerance.is_finite() && options.tolerance >= 0.0 {
        options.tolerance
    } else {
        0.0
    };
    let mut v = Verifier::new(scenario, plan, tol);
    if scenario.n_agents() < 2 {
        v.push(
            ViolationKind::Shape,
            None,
            None,
            1.0,
            format!(
                "the scenario has {} agents; a base and a leader are needed",
                scenario.n_agents()
            ),
        );
        return v.finish(f64::NAN, 0);
    }
    v.shape();
    v.initial_state();
    for i in 0..v.n_common {
        v.agent_trajectory(i);
    }
    for k in 0..=v.nbar {
        v.bodies(k);
        v.links(k);
    }
    v.targets();
    let objective = v.objective();
    let checked = (0..=v.nbar)
        .filter(|&k| (0..v.n_agents).all(|i| v.state(i, k).is_some()))
        .count();
    v.finish(objective, checked)
}

/// The verifier's working state: the scenario's derived geometry and the violations so far.
struct Verifier<'a> {
    scn: &'a Scenario,
    plan: &'a Plan,
    tol: f64,
    /// N̄ of the scenario.
    nbar: usize,
    /// Agents of the scenario.
    n_agents: usize,
    /// Agents present in both the scenario and the plan.
    n_common: usize,
    /// `finite[i][k]`: the plan has a state for agent i at step k with only finite numbers.
    finite: Vec<Vec<bool>>,
    cone: Option<LightCone>,
    grown: Option<Vec<ConvexPolygon>>,
    /// Each original obstacle eroded by the tolerance (None: nothing is deeper than that).
    eroded: Vec<Option<ConvexPolygon>>,
    d: f64,
    s: f64,
    out: Vec<Violation>,
}

fn pos(s: &AgentState) -> Vec2 {
    Vec2::new(s.position[0], s.position[1])
}

fn fmt_point(p: Vec2) -> String {
    format!("({:.4}, {:.4})", p.x, p.y)
}

/// How far `x` lies outside `[lo, hi]` (0 inside; NaN for NaN).
fn outside(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        f64::NAN
    } else {
        (lo - x).max(x - hi).max(0.0)
    }
}

impl<'a> Verifier<'a> {
    fn new(scn: &'a Scenario, plan: &'a Plan, tol: f64) -> Self {
        let p = &scn.params;
        let nbar = p.max_horizon;
        let n_agents = scn.n_agents();
        let n_common = n_agents.min(plan.agents.len());
        let finite = (0..n_common)
            .map(|i| {
                (0..=nbar)
                    .map(|k| plan.state(i, k).is_some_and(state_is_finite))
                    .collect()
            })
            .collect();
        let cone = LightCone::new(p.cone_aperture, p.cone_range, p.cone_sides).ok();
        let s = scn.body_side();
        let grown = padded_square(s).ok().map(|body| {
            scn.obstacles
                .iter()
                .map(|o| o.minkowski_sum(&body))
                .collect()
        });
        let eroded = scn
            .obstacles
            .iter()
            .map(|o| o.pontryagin_ball(tol).ok())
            .collect();
        Verifier {
            scn,
            plan,
            tol,
            nbar,
            n_agents,
            n_common,
            finite,
            cone,
            grown,
            eroded,
            d: scn.shrink_distance(),
            s,
            out: Vec::new(),
        }
    }

    fn finish(self, recomputed_objective: f64, checked_steps: usize) -> VerifyReport {
        VerifyReport {
            violations: self.out,
            recomputed_objective,
            checked_steps,
        }
    }

    fn push(
        &mut self,
        kind: ViolationKind,
        agent: Option<usize>,
        step: Option<usize>,
        amount: f64,
        message: String,
    ) {
        self.out.push(Violation {
            kind,
            agent,
            step,
            amount,
            message,
        });
    }

    fn label(&self, i: usize) -> String {
        if i < self.n_agents {
            self.scn.agent_label(i)
        } else {
            format!("agent {i} (unknown)")
        }
    }

    /// The state of agent i at step k if it exists, belongs to the scenario and is finite.
    fn state(&self, i: usize, k: usize) -> Option<&'a AgentState> {
        if *self.finite.get(i)?.get(k)? {
            self.plan.state(i, k)
        } else {
            None
        }
    }

    fn leader(&self) -> usize {
        self.scn.leader_index()
    }

    // -- shape --------------------------------------------------------------------------------

    fn shape(&mut self) {
        let (scn, plan, tol, nbar) = (self.scn, self.plan, self.tol, self.nbar);
        let t = scn.params.sampling_period;
        let shape = ViolationKind::Shape;
        if self.cone.is_none() {
            self.push(
                shape,
                None,
                None,
                1.0,
                "the scenario's light-cone parameters are invalid: cone checks skipped".into(),
            );
        }
        if self.grown.is_none() {
            self.push(
                shape,
                None,
                None,
                1.0,
                format!(
                    "the scenario's body side s = {} m is invalid: obstacle checks skipped",
                    self.s
                ),
            );
        }
        if !(plan.sampling_period.is_finite() && (plan.sampling_period - t).abs() <= tol) {
            self.push(
                shape,
                None,
                None,
                (plan.sampling_period - t).abs(),
                format!(
                    "sampling period {} s, the scenario has T = {t} s",
                    plan.sampling_period
                ),
            );
        }
        if plan.max_horizon != nbar {
            self.push(
                shape,
                None,
                None,
                plan.max_horizon.abs_diff(nbar) as f64,
                format!(
                    "max_horizon {} but the scenario has N̄ = {nbar}",
                    plan.max_horizon
                ),
            );
        }
        if plan.horizon > nbar {
            self.push(
                shape,
                None,
                None,
                (plan.horizon - nbar) as f64,
                format!("horizon N = {} exceeds N̄ = {nbar}", plan.horizon),
            );
        }
        if plan.agents.len() != self.n_agents {
            self.push(
                shape,
                None,
                None,
                plan.agents.len().abs_diff(self.n_agents) as f64,
                format!(
                    "{} agents in the plan, {} in the scenario",
                    plan.agents.len(),
                    self.n_agents
                ),
            );
        }
        for i in 0..self.n_common {
            let traj = &plan.agents[i];
            let label = self.label(i);
            let role = scn.agents[i].role;
            if traj.role != role {
                self.push(
                    shape,
                    Some(i),
                    None,
                    1.0,
                    format!(
                        "{label} has role {} in the plan, {} in the scenario",
                        traj.role.as_str(),
                        role.as_str()
                    ),
                );
            }
            if traj.states.len() != nbar + 1 {
                self.push(
                    shape,
                    Some(i),
                    None,
                    traj.states.len().abs_diff(nbar + 1) as f64,
                    format!(
                        "{label} has {} states, expected N̄ + 1 = {}",
                        traj.states.len(),
                        nbar + 1
                    ),
                );
            }
            for (k, st) in traj.states.iter().enumerate().take(nbar + 1) {
                if st.step != k {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        st.step.abs_diff(k) as f64,
                        format!("{label}: state {k} says step {}", st.step),
                    );
                }
                let bad = non_finite_fields(st);
                if !bad.is_empty() {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        f64::NAN,
                        format!("{label}: non-finite {}", bad.join(", ")),
                    );
                    continue;
                }
                let dt = (st.time - scn.time_of_step(k)).abs();
                if dt > tol {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        dt,
                        format!(
                            "{label}: time {} s, expected kT = {} s",
                            st.time,
                            scn.time_of_step(k)
                        ),
                    );
                }
                if k == nbar {
                    let worst = st
                        .accel
                        .abs()
                        .max(st.displacement.abs())
                        .max(st.heading_increment.abs());
                    if worst > tol {
                        self.push(shape, Some(i), Some(k), worst, format!("{label}: the last step k = N̄ has inputs (accel {}, displacement {}, heading_increment {}); they must be 0", st.accel, st.displacement, st.heading_increment));
                    }
                }
            }
        }
        if plan.links.len() != nbar + 1 {
            self.push(
                shape,
                None,
                None,
                plan.links.len().abs_diff(nbar + 1) as f64,
                format!(
                    "{} link lists, expected N̄ + 1 = {}",
                    plan.links.len(),
                    nbar + 1
                ),
            );
        }
        let n_t = scn.targets.len();
        if plan.target_visits.len() != n_t {
            self.push(
                shape,
                None,
                None,
                plan.target_visits.len().abs_diff(n_t) as f64,
                format!(
                    "{} target visits for {n_t} targets",
                    plan.target_visits.len()
                ),
            );
        }
        let last_visit = plan
            .target_visits
            .iter()
            .take(n_t)
            .copied()
            .max()
            .unwrap_or(0);
        if plan.horizon != last_visit {
            self.push(
                shape,
                None,
                None,
                plan.horizon.abs_diff(last_visit) as f64,
                format!(
                    "horizon N = {} but the last target visit is at step {last_visit}",
                    plan.horizon
                ),
            );
        }
        if !plan.objective.is_finite() {
            self.push(
                shape,
                None,
                None,
                f64::NAN,
                format!("non-finite objective {}", plan.objective),
            );
        }
    }

    // -- initial state ------------------------------------------------------------------------

    fn initial_state(&mut self) {
        let tol = self.tol;
        for i in 0..self.n_common {
            let Some(st) = self.state(i, 0) else { continue };
            let label = self.label(i);
            let a = self.scn.agents[i];
            let p0 = a.position;
            let err = (pos(st) - p0).norm();
            if err > tol {
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    err,
                    format!(
                        "{label} starts at {}, the scenario says {}",
                        fmt_point(pos(st)),
                        fmt_point(p0)
                    ),
                );
            }
            if st.heading_index != a.heading_index {
                let diff = wrap_angle(st.heading - self.scn.heading_angle(a.heading_index)).abs();
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    diff,
                    format!(
                        "{label} starts with heading index {}, the scenario says {}",
                        st.heading_index, a.heading_index
                    ),
                );
            }
            if st.speed.abs() > tol {
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    st.speed.abs(),
                    format!(
                        "{label} starts with speed {} m/s; every robot starts at rest",
                        st.speed
                    ),
                );
            }
        }
    }

    // -- one agent's trajectory: grid, bounds, dynamics, increments, base ----------------------

    fn agent_trajectory(&mut self, i: usize) {
        let (scn, tol, nbar) = (self.scn, self.tol, self.nbar);
        let p = &scn.params;
        let t = p.sampling_period;
        let label = self.label(i);
        let is_base = i == scn.base_index();
        let init = scn.agents[i];
        for k in 0..=nbar {
            let Some(st) = self.state(i, k) else { continue };
            // Heading on the grid.
            if st.heading_index >= p.orientations {
                self.push(
                    ViolationKind::HeadingOffGrid,
                    Some(i),
                    Some(k),
                    st.heading_index as f64,
                    format!(
                        "{label}: heading index {} is off the grid of {} orientations",
                        st.heading_index, p.orientations
                    ),
                );
            } else {
                let grid = scn.heading_angle(st.heading_index);
                let diff = (st.heading - grid).abs();
                if diff > tol {
                    self.push(
                        ViolationKind::HeadingOffGrid,
                        Some(i),
                        Some(k),
                        diff,
                        format!(
                            "{label}: heading {} rad but index {} means {} rad",
                            st.heading, st.heading_index, grid
                        ),
                    );
                }
            }
            // Speed bound at every k.
            let over = outside(st.speed, p.speed_min, p.speed_max);
            if over > tol {
                self.push(
                    ViolationKind::SpeedBound,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: speed {} m/s outside [{}, {}]",
                        st.speed, p.speed_min, p.speed_max
                    ),
                );
            }
            // The base stays put.
            if is_base {
                let moved = (pos(st) - init.position).norm();
                if k > 0 && moved > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        moved,
                        format!(
                            "the base is at {}, {moved:.3e} m from its position",
                            fmt_point(pos(st))
                        ),
                    );
                }
                if k > 0 && st.speed.abs() > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        st.speed.abs(),
                        format!("the base has speed {} m/s", st.speed),
                    );
                }
                if k < nbar && st.accel.abs() > tol {
                    self.push(
                        ViolationKind::BaseMoved,
                        Some(i),
                        Some(k),
                        st.accel.abs(),
                        format!("the base accelerates ({} m/s²)", st.accel),
                    );
                }
                if !scn.base_rotates && k > 0 {
                    let turned =
                        wrap_angle(st.heading - scn.heading_angle(init.heading_index)).abs();
                    if st.heading_index != init.heading_index || turned > tol {
                        self.push(
                            ViolationKind::BaseMoved,
                            Some(i),
                            Some(k),
                            turned,
                            format!(
                                "the base turns to heading index {} although it may not rotate",
                                st.heading_index
                            ),
                        );
                    }
                }
            }
            if k == nbar {
                continue;
            }
            // Input bound.
            let over = outside(st.accel, p.accel_min, p.accel_max);
            if over > tol {
                self.push(
                    ViolationKind::AccelBound,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: acceleration {} m/s² outside [{}, {}]",
                        st.accel, p.accel_min, p.accel_max
                    ),
                );
            }
            // Dynamics of step k.
            let sigma = st.speed * t + st.accel * t * t / 2.0;
            let e = (st.displacement - sigma).abs();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k),
                    e,
                    format!(
                        "{label}: displacement {} m but ξT + aT²/2 = {sigma} m",
                        st.displacement
                    ),
                );
            }
            let Some(next) = self.state(i, k + 1) else {
                continue;
            };
            let xi = st.speed + st.accel * t;
            let e = (next.speed - xi).abs();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k + 1),
                    e,
                    format!(
                        "{label}: speed {} m/s but ξ(k) + a(k)T = {xi} m/s",
                        next.speed
                    ),
                );
            }
            let expected = pos(st) + Vec2::new(st.heading.cos(), st.heading.sin()) * sigma;
            let e = (pos(next) - expected).norm();
            if e > tol {
                self.push(
                    ViolationKind::Dynamics,
                    Some(i),
                    Some(k + 1),
                    e,
                    format!(
                        "{label}: position {} but r(k) + σ(k)(cos ψ(k), sin ψ(k)) = {}",
                        fmt_point(pos(next)),
                        fmt_point(expected)
                    ),
                );
            }
            // Heading increment.
            let inc = wrap_angle(next.heading - st.heading);
            let over = outside(inc, p.heading_step_min, p.heading_step_max);
            if over > tol {
                self.push(
                    ViolationKind::HeadingIncrement,
                    Some(i),
                    Some(k),
                    over,
                    format!(
                        "{label}: turns {:.2}° from step {k} to {}, outside [{:.2}°, {:.2}°]",
                        inc.to_degrees(),
                        k + 1,
                        p.heading_step_min.to_degrees(),
                        p.heading_step_max.to_degrees()
                    ),
                );
            }
            let field = st.heading_increment;
            let mut e = (field - inc).abs();
            // ±π are the same turn; the design lets the MILP pick either sign.
            if (inc.abs() - std::f64::consts::PI).abs() <= tol {
                e = e.min((field + inc).abs());
            }
            if e > tol {
                self.push(ViolationKind::HeadingIncrement, Some(i), Some(k), e, format!("{label}: heading_increment field {} rad but the headings turn by {inc} rad", field));
            }
        }
    }

    // -- bodies at step k -----------------------------------------------------------------------

    fn bodies(&mut self, k: usize) {
        let tol = self.tol;
        let free = self.scn.free_region();
        for i in 0..self.n_common {
            let Some(st) = self.state(i, k) else { continue };
            let p = pos(st);
            let label = self.label(i);
            let out = (free.min.x - p.x)
                .max(p.x - free.max.x)
                .max(free.min.y - p.y)
                .max(p.y - free.max.y);
            if out > tol {
                self.push(ViolationKind::Region, Some(i), Some(k), out, format!("{label}: centre {} is {out:.4} m outside the free region [{}, {}] x [{}, {}]", fmt_point(p), free.min.x, free.max.x, free.min.y, free.max.y));
            }
            if let Some(grown) = &self.grown {
                let hits: Vec<(usize, f64)> = grown
                    .iter()
                    .enumerate()
                    .map(|(c, g)| (c, -g.signed_distance(p)))
                    .filter(|&(_, depth)| depth > tol)
                    .collect();
                for (c, depth) in hits {
                    self.push(ViolationKind::ObstacleCollision { obstacle: c }, Some(i), Some(k), depth, format!("{label}: the padded body at {} overlaps obstacles[{c}] ({depth:.4} m inside the grown obstacle)", fmt_point(p)));
                }
            }
        }
        let s = self.s;
        for i in 0..self.n_common {
            for j in i + 1..self.n_common {
                let (Some(a), Some(b)) = (self.state(i, k), self.state(j, k)) else {
                    continue;
                };
                let d = pos(b) - pos(a);
                let overlap = (s - d.x.abs()).min(s - d.y.abs());
                if overlap > tol {
                    self.push(ViolationKind::RobotCollision { other: j }, Some(i), Some(k), overlap, format!("{} and {} overlap: |Δx| = {:.4} m and |Δy| = {:.4} m are both below s = {s} m", self.label(i), self.label(j), d.x.abs(), d.y.abs()));
                }
            }
        }
    }

    // -- links and chain at step k --------------------------------------------------------------

    fn links(&mut self, k: usize) {
        let (scn, tol, d) = (self.scn, self.tol, self.d);
        let (base, leader, n) = (scn.base_index(), self.leader(), self.n_agents);
        let links = self.plan.links_at(k);
        let mut adjacency = vec![Vec::new(); n];
        for link in links {
            let (i, j) = (link.from, link.to);
            let invalid = if i >= n || j >= n {
                Some("names an agent the scenario does not have")
            } else if i == j {
                Some("is a self link")
            } else if i == leader {
                Some("has the leader transmitting (the leader transmits to nobody)")
            } else if j == base {
                Some("has the base receiving (the base receives from nobody)")
            } else {
                None
            };
            if i < n && j < n && i != j {
                adjacency[i].push(j);
            }
            if let Some(why) = invalid {
                self.push(
                    ViolationKind::InvalidLink { to: j },
                    Some(i),
                    Some(k),
                    1.0,
                    format!("link {} → {} {why}", self.label(i), self.label(j)),
                );
                continue;
            }
            let (Some(tx), Some(rx)) = (self.state(i, k), self.state(j, k)) else {
                continue;
            };
            let (ri, rj) = (pos(tx), pos(rx));
            let rel = rj - ri;
            let name = format!("{} → {}", self.label(i), self.label(j));
            // Receiver in the true sector shrunk by d.
            if let Some(cone) = self.cone {
                let m = cone.sector_margin(tx.heading, rel, d);
                if m < -tol {
                    let bearing = wrap_angle(rel.y.atan2(rel.x) - tx.heading).to_degrees();
                    self.push(ViolationKind::LinkOutOfCone { to: j }, Some(i), Some(k), -m, format!("link {name}: the receiver is {:.4} m away at {bearing:.2}° off the transmitter's heading, {:.4} m outside the light sector shrunk by d = {d} m", rel.norm(), -m));
                }
            }
            // Line of sight against every original obstacle.
            for (c, obstacle) in scn.obstacles.iter().enumerate() {
                let Some(eroded) = &self.eroded[c] else {
                    continue;
                };
                if segment_clip(ri, rj, eroded).is_none() {
                    continue;
                }
                let inside = segment_clip(ri, rj, obstacle)
                    .map(|(t0, t1)| (t1 - t0) * rel.norm())
                    .unwrap_or(0.0);
                self.push(ViolationKind::LinkBlocked { to: j, obstacle: c }, Some(i), Some(k), inside, format!("link {name}: the line of sight from {} to {} crosses obstacles[{c}] over {inside:.4} m", fmt_point(ri), fmt_point(rj)));
            }
            // No facing: a relay receiver must not see the transmitter in its own cone.
            if scn.agents[j].role == Role::Relay {
                if let Some(cone) = self.cone {
                    let own = cone.polytope(rx.heading).translate(rj);
                    let depth = -own.signed_distance(ri);
                    if depth > tol {
                        self.push(ViolationKind::LinkFacing { to: j }, Some(i), Some(k), depth, format!("link {name}: the receiving relay faces the transmitter ({depth:.4} m inside the receiver's own light-cone polytope at heading {:.1}°)", rx.heading.to_degrees()));
                    }
                }
            }
        }
        // A directed path base → leader.
        let mut seen = vec![false; n];
        let mut queue = VecDeque::from([base]);
        seen[base] = true;
        while let Some(u) = queue.pop_front() {
            for &w in &adjacency[u] {
                if !seen[w] {
                    seen[w] = true;
                    queue.push_back(w);
                }
            }
        }
        if !seen[leader] {
            let reached: Vec<String> = (0..n).filter(|&u| seen[u]).map(|u| self.label(u)).collect();
            self.push(ViolationKind::ChainBroken, None, Some(k), 1.0, format!("no directed path base → leader over the {} link(s) of this step (the base reaches only {})", links.len(), reached.join(", ")));
        }
    }

    // -- targets --------------------------------------------------------------------------------

    fn targets(&mut self) {
        let (scn, plan, tol) = (self.scn, self.plan, self.tol);
        let leader = self.leader();
        for (e, target) in scn.targets.iter().enumerate() {
            let miss = ViolationKind::TargetMissed { target: e };
            let Some(&v) = plan.target_visits.get(e) else {
                self.push(
                    miss,
                    Some(leader),
                    None,
                    f64::INFINITY,
                    format!("targets[{e}] has no visit step"),
                );
                continue;
            };
            if v > plan.horizon {
                self.push(
                    miss,
                    Some(leader),
                    Some(v),
                    (v - plan.horizon) as f64,
                    format!(
                        "targets[{e}] is visited at step {v}, after the horizon N = {}",
                        plan.horizon
                    ),
                );
            }
            if v > self.nbar {
                continue; // beyond the trajectories; already reported above or as a shape error
            }
            let Some(st) = self.state(leader, v) else {
                continue;
            };
            let dist = target.distance(pos(st));
            if dist > tol {
                self.push(miss, Some(leader), Some(v), dist, format!("targets[{e}]: at its visit step {v} the leader's centre {} is {dist:.4} m outside the target", fmt_point(pos(st))));
            }
        }
    }

    // -- objective ------------------------------------------------------------------------------

    fn objective(&mut self) -> f64 {
        let p = &self.scn.params;
        let mut total = self.plan.horizon as f64;
        let mut complete = self.n_common == self.n_agents;
        for i in 0..self.n_common {
            for k in 0..self.nbar {
                match (self.state(i, k), self.state(i, k + 1)) {
                    (Some(a), Some(b)) => {
                        let inc = wrap_angle(b.heading - a.heading);
                        total += p.gamma_accel * a.accel.abs() + p.gamma_heading * inc.abs();
                    }
                    _ => complete = false,
                }
            }
        }
        if !complete {
            return f64::NAN;
        }
        let claimed = self.plan.objective;
        let diff = (claimed - total).abs();
        if claimed.is_finite() && diff > self.tol * total.abs().max(1.0) {
            self.push(ViolationKind::Objective, None, None, diff, format!("the plan claims objective {claimed}, recomputed N + Σ(γ_a|a| + γ_Δψ|Δψ̄|) = {total}"));
        }
        total
    }
}

fn state_is_finite(s: &AgentState) -> bool {
    non_finite_fields(s).is_empty()
}

fn non_finite_fields(s: &AgentState) -> Vec<&'static str> {
    [
        ("time", s.time),
        ("x", s.position[0]),
        ("y", s.position[1]),
        ("heading", s.heading),
        ("speed", s.speed),
        ("accel", s.accel),
        ("displacement", s.displacement),
        ("heading_increment", s.heading_increment),
    ]
    .into_iter()
    .filter(|(_, x)| !x.is_finite())
    .map(|(name, _)| name)
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::{AgentControls, Link};
    use std::f64::consts::PI;

    /// Base, one relay and a leader on a line; the leader starts at 330° on its target.
    const TINY: &str = r#"
name = "tiny"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[[relays]]
position = [0.9, 1.5]
[leader]
position = [1.5, 1.5]
heading_deg = 330.0
[[targets]]
box = [1.4, 1.4, 1.6, 1.6]
"#;

    fn tiny() -> Scenario {
        Scenario::from_toml_str(TINY, "tiny.toml").unwrap()
    }

    fn chain() -> Vec<Link> {
        vec![Link::new(0, 1), Link::new(1, 2)]
    }

    /// Everyone idle except the leader, which turns 330° → 0° at step 1.
    fn tiny_plan(s: &Scenario) -> Plan {
        let mut controls: Vec<AgentControls> = s
            .agents
            .iter()
            .map(|a| AgentControls::idle(3, a.heading_index))
            .collect();
        controls[2].heading_index = vec![11, 0, 0, 0];
        Plan::from_controls(s, &controls, vec![chain(); 4], vec![0]).unwrap()
    }

    fn verify(s: &Scenario, p: &Plan) -> VerifyReport {
        verify_plan(s, p, &VerifyOptions::default())
    }

    fn only(report: &VerifyReport, names: &[&str]) {
        assert!(!report.is_valid(), "expected a violation");
        let got = report.kind_names();
        for n in &got {
            assert!(names.contains(n), "unexpected {n} in\n{report}");
        }
        for n in names {
            assert!(got.contains(n), "missing {n} in\n{report}");
        }
    }

    #[test]
    fn wrapped_turn_330_to_0_is_plus_30_and_costs_30_degrees() {
        let s = tiny();
        let plan = tiny_plan(&s);
        let r = verify(&s, &plan);
        assert!(r.is_valid(), "{r}");
        assert_eq!(r.checked_steps, 4);
        assert!((r.recomputed_objective - 0.1 * PI / 6.0).abs() < 1e-12);
        assert!((plan.agents[2].states[0].heading_increment - PI / 6.0).abs() < 1e-12);
        assert!(r.to_string().starts_with("plan valid: 4 steps checked"));
    }

    #[test]
    fn heading_field_and_increment_field_are_checked() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.agents[2].states[1].heading = 2.0 * PI; // index 0 means 0 rad, not 2π
        let r = verify(&s, &p);
        assert!(r.has(|k| *k == ViolationKind::HeadingOffGrid));
        let mut p = tiny_plan(&s);
        p.agents[2].states[0].heading_increment = -11.0 * PI / 6.0; // unwrapped
        only(&verify(&s, &p), &["heading_increment"]);
        let mut p = tiny_plan(&s);
        p.agents[1].states[2].heading_index = 12;
        let r = verify(&s, &p);
        assert!(r.has(|k| *k == ViolationKind::HeadingOffGrid));
    }

    #[test]
    fn initial_state_and_dynamics() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.agents[1].states[0].speed = 0.1;
        let r = verify(&s, &p);
        assert!(r.has(|k| *k == ViolationKind::InitialState), "{r}");
        let mut p = tiny_plan(&s);
        p.agents[2].states[0].heading_index = 0;
        p.agents[2].states[0].heading = 0.0;
        let r = verify(&s, &p);
        assert!(r.has(|k| *k == ViolationKind::InitialState), "{r}");
        // A displacement field that disagrees with ξT + aT²/2.
        let mut p = tiny_plan(&s);
        p.agents[1].states[1].displacement = 0.1;
        only(&verify(&s, &p), &["dynamics"]);
        // A position jump between steps 1 and 2.
        let mut p = tiny_plan(&s);
        p.agents[1].states[2].position[1] += 0.01;
        p.agents[1].states[3].position[1] += 0.01;
        let r = verify(&s, &p);
        only(&r, &["dynamics"]);
        let v = r.worst(|k| *k == ViolationKind::Dynamics).unwrap();
        assert_eq!((v.agent, v.step), (Some(1), Some(2)));
        assert!((v.amount - 0.01).abs() < 1e-9);
        // Speed update: ξ(k+1) = ξ(k) + a(k)T with an acceleration the speed ignores.
        let mut p = tiny_plan(&s);
        p.agents[1].states[1].accel = 0.05;
        let r = verify(&s, &p);
        assert!(r.has(|k| *k == ViolationKind::Dynamics));
        assert!(r.has(|k| *k == ViolationKind::Objective));
    }

    #[test]
    fn accel_and_region_bounds() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.agents[2].states[1].accel = 0.2;
        let r = verify(&s, &p);
        let v = r.worst(|k| *k == ViolationKind::AccelBound).unwrap();
        assert!((v.amount - 0.1).abs() < 1e-12);
        // A hand-made scenario whose region leaves the base outside the free region.
        let mut small = tiny();
        small.region.min.x = 0.2;
        let r = verify(&small, &tiny_plan(&small));
        let v = r.worst(|k| *k == ViolationKind::Region).unwrap();
        assert_eq!(v.agent, Some(0));
        assert!((v.amount - (0.2 + small.body_side() / 2.0 - 0.3)).abs() < 1e-12);
        assert_eq!(r.count(|k| *k == ViolationKind::Region), 4);
    }

    #[test]
    fn invalid_links_are_reported_and_ignored_for_geometry() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.links[1].push(Link::new(2, 1)); // leader transmits
        p.links[1].push(Link::new(1, 0)); // base receives
        p.links[1].push(Link::new(1, 1)); // self link
        p.links[1].push(Link::new(0, 7)); // unknown agent
        let r = verify(&s, &p);
        only(&r, &["invalid_link"]);
        assert_eq!(
            r.count(|k| matches!(k, ViolationKind::InvalidLink { .. })),
            4
        );
        assert!(r.has(|k| *k == ViolationKind::InvalidLink { to: 7 }));
        // An extra valid link (base → leader) is fine: links need not form a minimal chain.
        let mut p = tiny_plan(&s);
        p.links[2].push(Link::new(0, 2));
        assert!(verify(&s, &p).is_valid());
    }

    #[test]
    fn chain_over_the_links() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.links[2] = vec![Link::new(0, 1)];
        let r = verify(&s, &p);
        only(&r, &["chain_broken"]);
        assert_eq!(r.violations[0].step, Some(2));
        // The direct link alone is a chain.
        let mut p = tiny_plan(&s);
        p.links[2] = vec![Link::new(0, 2)];
        assert!(verify(&s, &p).is_valid());
    }

    #[test]
    fn grazing_line_of_sight_is_clear_crossing_is_blocked() {
        // Obstacles added by hand (validation would refuse a touching initial link).
        let mut s = tiny();
        let mut p = tiny_plan(&s);
        p.links = vec![vec![Link::new(0, 2)]; 4];
        // Top face exactly on the line y = 1.5, between the relay and the leader's reach.
        s.obstacles
            .push(ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.5).unwrap());
        let mut far = p.clone();
        for st in &mut far.agents[2].states {
            st.position = [2.8, 1.5];
        }
        // Not the right dynamics or start, but the line of sight is what is looked at here.
        let r = verify(&s, &far);
        assert!(
            !r.has(|k| matches!(k, ViolationKind::LinkBlocked { .. })),
            "{r}"
        );
        // 1 mm higher, the face cuts the segment over its whole width.
        s.obstacles[0] = ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.501).unwrap();
        let r = verify(&s, &far);
        let v = r
            .worst(|k| matches!(k, ViolationKind::LinkBlocked { .. }))
            .unwrap();
        assert_eq!(v.kind, ViolationKind::LinkBlocked { to: 2, obstacle: 0 });
        assert!((v.amount - 0.2).abs() < 1e-9);
        assert_eq!(
            r.count(|k| matches!(k, ViolationKind::LinkBlocked { .. })),
            4
        );
        // With zero tolerance the touching face blocks too.
        s.obstacles[0] = ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.5).unwrap();
        let r = verify_plan(&s, &far, &VerifyOptions { tolerance: 0.0 });
        assert!(r.has(|k| matches!(k, ViolationKind::LinkBlocked { .. })));
    }

    #[test]
    fn tolerance_applies() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        for st in &mut p.agents[1].states {
            st.position[0] += 1e-8;
        }
        assert!(verify(&s, &p).is_valid());
        let strict = verify_plan(&s, &p, &VerifyOptions { tolerance: 1e-10 });
        only(&strict, &["initial_state"]);
        // A negative or NaN tolerance behaves as 0.
        for tolerance in [-1.0, f64::NAN] {
            let r = verify_plan(&s, &p, &VerifyOptions { tolerance });
            assert!(r.has(|k| *k == ViolationKind::InitialState));
        }
    }

    #[test]
    fn malformed_plans_never_panic() {
        let s = tiny();
        let base = tiny_plan(&s);
        let mut variants = Vec::new();
        let mut p = base.clone();
        p.agents.pop();
        variants.push(p);
        let mut p = base.clone();
        p.agents.push(base.agents[1].clone());
        variants.push(p);
        let mut p = base.clone();
        p.agents[1].states.truncate(2);
        variants.push(p);
        let mut p = base.clone();
        p.agents[2].states.clear();
        variants.push(p);
        let mut p = base.clone();
        p.agents[1].states[2].position[0] = f64::NAN;
        p.agents[2].states[1].speed = f64::INFINITY;
        variants.push(p);
        let mut p = base.clone();
        p.links.clear();
        p.target_visits.clear();
        variants.push(p);
        let mut p = base.clone();
        p.target_visits = vec![99];
        p.horizon = 99;
        p.max_horizon = 1;
        p.objective = f64::NAN;
        p.sampling_period = -1.0;
        variants.push(p);
        let mut p = base.clone();
        p.agents[0].role = Role::Leader;
        p.agents[1].states[1].step = 5;
        p.agents[1].states[1].time = 1.0;
        p.agents[1].states[3].accel = 0.01;
        variants.push(p);
        let mut p = base.clone();
        p.agents.clear();
        p.links = vec![vec![Link::new(usize::MAX, 0)]];
        variants.push(p);
        for (n, p) in variants.iter().enumerate() {
            let r = verify(&s, p);
            assert!(r.has(|k| *k == ViolationKind::Shape), "variant {n}: {r}");
            let text = r.to_string();
            assert_eq!(text.lines().count(), 1 + r.violations.len());
        }
        // Missing or non-finite states leave the objective unknown and the steps unchecked.
        let r = verify(&s, &variants[4]);
        assert!(r.recomputed_objective.is_nan());
        assert_eq!(r.checked_steps, 2);
        // A target beyond the horizon and N̄.
        let r = verify(&s, &variants[6]);
        assert!(r.has(|k| *k == ViolationKind::Shape));
        // A hand-built scenario without agents, or with an invalid cone, is reported.
        let mut empty = s.clone();
        empty.agents.clear();
        assert!(verify(&empty, &base).has(|k| *k == ViolationKind::Shape));
        let mut bad = s.clone();
        bad.params.cone_aperture = f64::NAN;
        bad.params.robot_size = -1.0;
        bad.params.safety_margin = 0.0;
        let r = verify(&bad, &base);
        assert!(r.count(|k| *k == ViolationKind::Shape) >= 2, "{r}");
    }

    #[test]
    fn missed_and_late_targets() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.target_visits = vec![2];
        p.horizon = 2;
        p.objective += 2.0;
        assert!(verify(&s, &p).is_valid()); // the leader stays on its target
        p.target_visits = vec![3];
        only(&verify(&s, &p), &["target_missed", "shape"]); // visit after N, N != max visit
        let mut far = tiny();
        far.targets[0] = ConvexPolygon::from_box(3.0, 1.4, 3.2, 1.6).unwrap();
        let r = verify(&far, &tiny_plan(&far));
        only(&r, &["target_missed"]);
        assert!((r.violations[0].amount - 1.5).abs() < 1e-12);
    }

    #[test]
    fn report_display_lists_every_violation() {
        let s = tiny();
        let mut p = tiny_plan(&s);
        p.objective = 42.0;
        p.links[3].clear();
        let r = verify(&s, &p);
        only(&r, &["chain_broken", "objective"]);
        let text = r.to_string();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(lines[0].starts_with("plan INVALID: 2 violation(s)"));
        assert!(lines[1].contains("[chain_broken] step 3"), "{text}");
        assert!(lines[2].contains("[objective]"), "{text}");
        let kind = ViolationKind::LinkBlocked { to: 2, obstacle: 1 };
        assert_eq!(kind.to_string(), "link_blocked(to 2, obstacle 1)");
        assert_eq!(kind.name(), "link_blocked");
    }

    #[test]
    fn base_rules() {
        // A 5° grid: the base can turn one step and keep the relay in its shrunk cone.
        let text = TINY.replace("max_horizon = 3", "max_horizon = 3\norientations = 72");
        let mut s = Scenario::from_toml_str(&text, "tiny72.toml").unwrap();
        assert_eq!(s.agents[2].heading_index, 66);
        let mut controls: Vec<AgentControls> = s
            .agents
            .iter()
            .map(|a| AgentControls::idle(3, a.heading_index))
            .collect();
        controls[0].heading_index = vec![0, 1, 0, 0]; // the base turns 5° and back
        let p = Plan::from_controls(
            &s,
            &controls,
            vec![vec![Link::new(0, 1), Link::new(1, 2)]; 4],
            vec![0],
        )
        .unwrap();
        let r = verify(&s, &p);
        assert!(r.is_valid(), "{r}");
        assert!((r.recomputed_objective - 0.1 * 2.0 * 5f64.to_radians()).abs() < 1e-12);
        s.base_rotates = false;
        let r = verify(&s, &p);
        only(&r, &["base_moved"]);
        assert_eq!(r.violations[0].step, Some(1));
    }
}
