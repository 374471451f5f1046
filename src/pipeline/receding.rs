//! The receding-horizon planner: windows of H steps of the full model's families, the first steps
//! of each committed, until the leader has visited every target ([`RecedingOptions`]).
//!
//! # How it plans
//!
//! From the committed state at step s₀ (the scenario's start at rest for the first window), a
//! window is the mission's formulation over H steps from that state
//! ([`rccs_model::formulation::window`]): the same dynamics, heading, chain, cone, line-of-sight,
//! no-facing and collision families as the full model, so every one of these holds at every step
//! of every window exactly as in the full model; visits are optional and follow a visiting order;
//! every robot is at rest at the window's end; the objective is the full model's N + effort with N
//! replaced by the window's estimate of the steps to the last target (visits inside the window,
//! plus a terminal cost: the leader's remaining path around the grown obstacles through the
//! unvisited targets, from shortest paths on their visibility graph, in steps of ξ_max·T).
//! The window is solved (its time limit is its share of what is left, at most
//! [`RecedingOptions::window_time_limit`]; it stops at [`RecedingOptions::window_gap`]); its
//! first [`RecedingOptions::commit`] steps are committed and the next window starts from their
//! end. A window that visits every remaining target is committed whole and ends the plan.
//!
//! The visiting order is chosen once, at the start, from the leader's shortest paths: every
//! order for up to six targets, a heuristic beyond ([`rccs_model::geometry::tour`]); the next
//! best orders are kept for the no-progress rule below.
//!
//! # Recursive feasibility
//!
//! Every window ends with every robot at rest, except one that visits every remaining target and
//! reaches step N̄: that window is the end of the plan (the plan is cut at N̄, or at its last
//! visit when that comes later), so it may arrive moving as the full model's plans do, and
//! nothing follows it that needs a terminal set. Robots at rest keep whatever they had at their
//! last step for ever: the same positions (no collision, inside the region), the same headings
//! (no heading increment), the same links, which stay in their cones with line of sight and no
//! facing because nothing moved; the base never moves anyway. So "everyone stops" is always a
//! valid continuation, and the tail of window j after its committed steps — which ends at rest —
//! followed by standing still is a feasible point of window j + 1 (its visits are optional, so
//! the targets cannot make it infeasible). It is handed to the solver as the window's MIP start
//! ([`Window::standing_start`](rccs_model::formulation::window::Window::standing_start)); the
//! first window's is the scenario's start, standing still, with the file-order chain the
//! scenario's validation checked at k = 0. A window therefore always has a plan, and the solver
//! only improves on it. (Numerically the start must still satisfy the rows within the encoder's
//! tolerance; a window whose start is refused is solved without one, and if it finds nothing it
//! counts as a window without progress.)
//!
//! # Progress, never a loop
//!
//! A committed window must bring the leader closer to its targets: visit one, or shorten the
//! remaining path (start to the next target, then target to target, around the grown obstacles)
//! by at least 5 % of a step's length. One window that does not (the relays reposition while the
//! leader waits) is committed if anything moved; a second one in a row, or one in which nothing
//! moved or the solver found nothing, is discarded. If its solve was cut short by its time cap
//! (no proof that nothing better exists), the same window is solved again with twice the time, at
//! most [`MAX_BOOST`] times per state; otherwise the same state is planned again with a
//! window two steps longer, up to [`RecedingOptions::longest_window`]; then with the next best
//! visiting order ([`RecedingOptions::orders`] in all) that orders the targets left differently
//! from those already tried at this state, and the first window length again. When
//! those are exhausted, or after [`RecedingOptions::max_windows`] windows, or when the plan
//! cannot end by its step limit, the planner stops without a plan (and says why). Every window
//! either commits at least one step or moves down this finite ladder, so the planner always ends.
//!
//! A window never runs past the step limit ([`RecedingOptions::step_limit`]): near the end it
//! shrinks to the steps left, so the last window is the rest of the mission, and a window that
//! already reaches the limit is not retried longer. The tail handed on as the next MIP start
//! still fits: it ends where its own window ended, at most at the limit, and the next window is
//! at least as long as that tail unless the limit cuts it there too.
//!
//! # Plans longer than N̄
//!
//! The scenario's N̄ bounds the mission: by default ([`RecedingOptions::max_steps`] `None`) a
//! receding plan must visit every target by step N̄, like every plan of the full model, and it
//! is an ordinary plan of the scenario (N̄ + 1 states). N̄ also sizes the one-shot MILP, though, and
//! a receding plan needs no such MILP: with `max_steps = Some(n)`, n > N̄, plans may run to n
//! steps. A plan whose last visit N exceeds N̄ has exactly N + 1 states (`max_horizon = N`, its
//! trajectory cut after the last visit, as the full model's end at N̄) and is verified against the
//! scenario with N̄ = N ([`Scenario::with_max_horizon`]), so the verifier checks every step the
//! robots drive. Such a plan cannot be the full model's MIP start (the full model ends at N̄);
//! one with N ≤ N̄ is one, as is every receding plan by default. Bounds stay sound: the full
//! model's bound covers plans with N ≤ N̄ only, and any plan with N > N̄ costs at least N̄ + 1
//! (effort ≥ 0), so when plans may run past N̄ the bound reported is min(full-model bound,
//! N̄ + 1), and a full model proved infeasible leaves N̄ + 1 as the bound and no proof of
//! infeasibility.
//!
//! Plans are stitched from the committed steps: positions, speeds and headings continue exactly
//! (each window starts from the decoded end of the previous one, and decoding rebuilds the
//! trajectory from the accelerations with the exact dynamics); a plan that ends before its
//! length is continued standing still (it ends at rest), one that ends after is cut (its last
//! state gets no input). The objective is recomputed from the whole plan: N + Σ effort.

use super::model_files::write_model;
use super::observer::PipelineObserver;
use super::{PipelineError, PipelineOptions};
use rccs_backends::{
    Backend, MipStart, SolveObserver, SolveOptions, SolveReport, SolveStatus, TracePoint,
};
use rccs_model::formulation::window::{
    formulate_window, leader_graph, restart_steps, target_point, Window, WindowRequest,
};
use rccs_model::formulation::{FamilySet, FormulationError};
use rccs_model::geometry::tour::ranked_orders;
use rccs_model::geometry::{Vec2, VisibilityGraph};
use rccs_model::ir::ModelStatistics;
use rccs_model::plan::{AgentState, AgentTrajectory, Link, Plan};
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyReport};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// How often a window cut short by its time cap is retried with twice the time (per state).
pub const MAX_BOOST: u32 = 2;

/// Options of the receding-horizon planner ([`PipelineOptions::receding`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecedingOptions {
    /// H, the steps of a window. Default 4.
    pub window: usize,
    /// Steps committed from each window, in 1..=H. Default 2.
    pub commit: usize,
    /// The longest window tried when a window makes no progress (≥ H). Default 8.
    pub longest_window: usize,
    /// At most this many windows are solved (committed or not). Default 60.
    pub max_windows: usize,
    /// The most steps a plan may have: `None` (default) is the scenario's N̄, so that the plan is
    /// one of the scenario's; `Some(n)` with n > N̄ allows longer plans (see the module docs).
    pub max_steps: Option<usize>,
    /// The longest a window's solve may run (before the doublings of [`MAX_BOOST`]). Default 4 s.
    pub window_time_limit: Duration,
    /// The relative gap at which a window's solve stops. Default 0.02.
    pub window_gap: f64,
    /// How many visiting orders (best first) are tried before giving up. Default 3.
    pub orders: usize,
}

impl Default for RecedingOptions {
    fn default() -> Self {
        RecedingOptions {
            window: 4,
            commit: 2,
            longest_window: 8,
            max_windows: 60,
            max_steps: None,
            window_time_limit: Duration::from_secs(4),
            window_gap: 0.02,
            orders: 3,
        }
    }
}

impl RecedingOptions {
    /// Checks the options; the message names the option.
    ///
    /// ```
    /// use rccs::pipeline::receding::RecedingOptions;
    /// assert!(RecedingOptions::default().validate().is_ok());
    /// let bad = RecedingOptions { commit: 0, ..RecedingOptions::default() };
    /// assert!(bad.validate().unwrap_err().contains("receding.commit"));
    /// ```
    pub fn validate(&self) -> Result<(), String> {
        if self.window == 0 {
            return Err("receding.window must be at least 1 step".into());
        }
        if self.commit == 0 || self.commit > self.window {
            return Err(format!(
                "receding.commit must lie in 1..=receding.window = 1..={}, got {}",
                self.window, self.commit
            ));
        }
        if self.longest_window < self.window {
            return Err(format!(
                "receding.longest_window must be at least receding.window = {}, got {}",
                self.window, self.longest_window
            ));
        }
        if self.max_windows == 0 {
            return Err("receding.max_windows must be at least 1".into());
        }
        if self.orders == 0 {
            return Err("receding.orders must be at least 1".into());
        }
        if self.max_steps == Some(0) {
            return Err("receding.max_steps must be at least 1 step".into());
        }
        if self.window_time_limit.is_zero() {
            return Err("receding.window_time_limit must be positive".into());
        }
        if !(self.window_gap.is_finite() && self.window_gap >= 0.0) {
            return Err(format!(
                "receding.window_gap must be a finite number >= 0, got {}",
                self.window_gap
            ));
        }
        Ok(())
    }

    /// The most steps a plan of `scenario` may have: [`RecedingOptions::max_steps`] or N̄.
    pub fn step_limit(&self, scenario: &Scenario) -> usize {
        self.max_steps.unwrap_or(scenario.params.max_horizon)
    }

    /// Whether plans of `scenario` may run past its N̄.
    pub fn beyond_max_horizon(&self, scenario: &Scenario) -> bool {
        self.step_limit(scenario) > scenario.params.max_horizon
    }
}

/// What became of a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WindowOutcome {
    /// Its first steps were committed.
    Committed,
    /// It visited every remaining target and was committed whole.
    Finished,
    /// It was discarded: no progress.
    NoProgress,
    /// It was discarded: the solver returned no plan.
    NoSolution,
}

/// One window of a receding-horizon run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WindowRecord {
    /// The mission step it started at.
    pub start_step: usize,
    /// Its length H.
    pub steps: usize,
    /// The targets still to visit, in the order aimed at (mission indices).
    pub order: Vec<usize>,
    /// Seconds since the pipeline started when it was formulated.
    pub start_s: f64,
    /// Seconds to formulate and solve it.
    pub time_s: f64,
    /// Its solver's status.
    pub status: SolveStatus,
    /// Its objective (the window's, not the mission's).
    pub objective: Option<f64>,
    /// Whether its MIP start (the previous tail, then standing still) was accepted by the encoder.
    pub mip_start: bool,
    /// Binaries and rows of its model.
    pub binaries: usize,
    /// Rows of its model.
    pub rows: usize,
    /// Steps committed (0 when discarded).
    pub committed: usize,
    /// What became of it.
    pub outcome: WindowOutcome,
}

/// A receding-horizon run: its windows and how it ended (`report.json`'s `receding`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct RecedingSummary {
    /// The phase whose windows these are: `receding`, or `receding-fixed-chain` for the
    /// fixed-chain planner of the first-plan race (`pipeline::race`); `plan_steps` is set only
    /// for a planner that made a verified plan.
    #[serde(default)]
    pub phase: String,
    /// Every window solved, in order.
    pub windows: Vec<WindowRecord>,
    /// The most steps a plan could have ([`RecedingOptions::step_limit`]).
    pub step_limit: usize,
    /// Steps of the plan (its `max_horizon`), if there is one.
    pub plan_steps: Option<usize>,
    /// Why the run ended: `plan`, or the reason there is none.
    pub ended: String,
}

/// What the receding phase hands to the runner.
pub(super) struct RecedingRun {
    /// The verified plan.
    pub plan: Option<(Plan, VerifyReport)>,
    /// A stitched plan the verifier rejected (a bug somewhere, reported as such).
    pub rejected: Option<(Plan, VerifyReport)>,
    /// The windows.
    pub summary: RecedingSummary,
    /// The phase as one report: status, the plan's objective, total time and nodes, no bound.
    pub report: SolveReport,
    /// The first window's model size.
    pub first_window: Option<ModelStatistics>,
    /// The user asked to stop.
    pub stopped: bool,
    /// When the plan passed the verifier (seconds since the pipeline started).
    pub verified_at_s: Option<f64>,
}

/// Stops a window's solve when the pipeline's observer asks to.
struct WindowObserver<'a> {
    inner: &'a mut dyn PipelineObserver,
    stopped: bool,
}

impl SolveObserver for WindowObserver<'_> {
    fn stop_requested(&mut self) -> bool {
        self.stopped = self.stopped || self.inner.stop_requested();
        self.stopped
    }
}

/// Every agent's state at k = 0: the scenario's pose, at rest.
pub fn initial_states(scenario: &Scenario) -> Vec<AgentState> {
    scenario
        .agents
        .iter()
        .map(|a| AgentState {
            step: 0,
            time: 0.0,
            position: [a.position.x, a.position.y],
            heading_index: a.heading_index,
            heading: scenario.heading_angle(a.heading_index),
            speed: 0.0,
            accel: 0.0,
            displacement: 0.0,
            heading_increment: 0.0,
        })
        .collect()
}

/// The chain of the file order: base → relay 1 → … → leader.
pub fn file_order_chain(n_agents: usize) -> Vec<Link> {
    (1..n_agents).map(|j| Link::new(j - 1, j)).collect()
}

fn position(s: &AgentState) -> Vec2 {
    Vec2::new(s.position[0], s.position[1])
}

/// The leader's geometry: where it can go, the point of each target, the length of a step.
struct Geometry {
    graph: VisibilityGraph,
    points: Vec<Vec2>,
    step: f64,
    restart: f64,
}

impl Geometry {
    fn new(scenario: &Scenario) -> Geometry {
        let p = &scenario.params;
        Geometry {
            graph: leader_graph(scenario),
            points: scenario
                .targets
                .iter()
                .map(|t| target_point(scenario, t))
                .collect(),
            step: p.speed_max * p.sampling_period,
            restart: restart_steps(scenario),
        }
    }

    fn path(&self, a: Vec2, b: Vec2) -> f64 {
        self.graph.distance(a, b)
    }

    /// The leader's remaining path from `from` through `order` (mission target indices).
    fn remaining(&self, from: Vec2, order: &[usize]) -> f64 {
        let Some(&first) = order.first() else {
            return 0.0;
        };
        let legs: f64 = order
            .windows(2)
            .map(|w| self.path(self.points[w[0]], self.points[w[1]]))
            .sum();
        self.path(from, self.points[first]) + legs
    }

    /// The visiting orders of `targets` from `from`, best first.
    fn orders(&self, from: Vec2, targets: &[usize], count: usize) -> Vec<Vec<usize>> {
        let start: Vec<f64> = targets
            .iter()
            .map(|&e| self.path(from, self.points[e]))
            .collect();
        let between: Vec<Vec<f64>> = targets
            .iter()
            .map(|&a| {
                targets
                    .iter()
                    .map(|&b| {
                        if a == b {
                            0.0
                        } else {
                            self.path(self.points[a], self.points[b])
                        }
                    })
                    .collect()
            })
            .collect();
        ranked_orders(&start, &between, count)
            .into_iter()
            .map(|t| t.order.into_iter().map(|i| targets[i]).collect())
            .collect()
    }
}

/// The committed trajectory so far.
struct Committed {
    /// `states[i]`: agent i's states at the mission steps 0..=s₀.
    states: Vec<Vec<AgentState>>,
    /// The links of steps 0..=s₀.
    links: Vec<Vec<Link>>,
    /// The step at which each target was visited.
    visited: Vec<Option<usize>>,
}

impl Committed {
    fn step(&self) -> usize {
        self.links.len() - 1
    }

    fn last_states(&self) -> Vec<AgentState> {
        self.states.iter().map(|s| s[s.len() - 1].clone()).collect()
    }

    fn leader_at(&self, k: usize) -> Vec2 {
        position(&self.states[self.states.len() - 1][k])
    }

    /// Marks the targets the leader is inside of at steps `from..=to`.
    fn mark_visits(&mut self, scenario: &Scenario, from: usize, to: usize) {
        for k in from..=to {
            let r = self.leader_at(k);
            for (e, t) in scenario.targets.iter().enumerate() {
                if self.visited[e].is_none() && t.contains(r, 1e-7) {
                    self.visited[e] = Some(k);
                }
            }
        }
    }

    /// Appends steps 1..=len of `window` (a decoded window plan starting at the last committed
    /// step), replacing the inputs of the last committed state by the window's first ones.
    fn append(&mut self, scenario: &Scenario, window: &Plan, len: usize) {
        let s0 = self.step();
        for (states, traj) in self.states.iter_mut().zip(&window.agents) {
            for (k, st) in traj.states.iter().enumerate().take(len + 1) {
                let global = AgentState {
                    step: s0 + k,
                    time: scenario.time_of_step(s0 + k),
                    ..st.clone()
                };
                if k == 0 {
                    states[s0] = global;
                } else {
                    states.push(global);
                }
            }
        }
        for k in 1..=len {
            self.links.push(window.links_at(k).to_vec());
        }
    }
}

/// The plan of a finished trajectory: `len` steps (cut, or continued standing still), N the last
/// visit, the objective recomputed.
fn stitched_plan(scenario: &Scenario, c: &Committed, len: usize) -> Option<Plan> {
    let visits: Vec<usize> = c.visited.iter().copied().collect::<Option<Vec<_>>>()?;
    let horizon = visits.iter().copied().max().unwrap_or(0);
    let p = &scenario.params;
    let mut objective = horizon as f64;
    let agents = c
        .states
        .iter()
        .zip(&scenario.agents)
        .map(|(states, agent)| {
            let mut out: Vec<AgentState> = states.iter().take(len + 1).cloned().collect();
            let last = out.len() - 1;
            if last == len || out[last].speed == 0.0 {
                out[last].accel = 0.0;
                out[last].displacement = 0.0;
                out[last].heading_increment = 0.0;
            }
            let rest = out[last].clone();
            for k in out.len()..=len {
                out.push(AgentState {
                    step: k,
                    time: scenario.time_of_step(k),
                    speed: 0.0,
                    accel: 0.0,
                    displacement: 0.0,
                    heading_increment: 0.0,
                    ..rest.clone()
                });
            }
            for s in out.iter().take(len) {
                objective +=
                    p.gamma_accel * s.accel.abs() + p.gamma_heading * s.heading_increment.abs();
            }
            AgentTrajectory {
                role: agent.role,
                states: out,
            }
        })
        .collect();
    let mut links: Vec<Vec<Link>> = c.links.iter().take(len + 1).cloned().collect();
    while links.len() < len + 1 {
        let last = links.last().cloned().unwrap_or_default();
        links.push(last);
    }
    Some(Plan {
        scenario: scenario.name.clone(),
        sampling_period: p.sampling_period,
        horizon,
        max_horizon: len,
        objective,
        agents,
        links,
        target_visits: visits,
    })
}

/// The scenario a plan of `len` steps is verified against: the scenario itself when the plan has
/// its N̄ steps, the scenario with N̄ = len otherwise.
pub fn verification_scenario(scenario: &Scenario, plan: &Plan) -> Scenario {
    if plan.max_horizon == scenario.params.max_horizon {
        scenario.clone()
    } else {
        scenario.with_max_horizon(plan.max_horizon)
    }
}

/// Runs the receding-horizon planner on `scenario` as the phase named `phase` until `deadline`,
/// windows formulated with `families` (and `options.formulation`'s encodings) and solved by
/// `backend`; `start` is when the pipeline started.
#[allow(clippy::too_many_arguments)]
pub(super) fn run_receding(
    phase: &'static str,
    scenario: &Scenario,
    options: &PipelineOptions,
    families: &FamilySet,
    backend: &dyn Backend,
    observer: &mut dyn PipelineObserver,
    start: Instant,
    deadline: Instant,
) -> Result<RecedingRun, PipelineError> {
    let ro = options.receding;
    let phase_start = Instant::now();
    let limit = ro.step_limit(scenario);
    let nbar = scenario.params.max_horizon;
    let geo = Geometry::new(scenario);
    let n_agents = scenario.n_agents();
    let leader = scenario.leader_index();
    let mut committed = Committed {
        states: initial_states(scenario)
            .into_iter()
            .map(|s| vec![s])
            .collect(),
        links: vec![file_order_chain(n_agents)],
        visited: vec![None; scenario.targets.len()],
    };
    committed.mark_visits(scenario, 0, 0);
    let unvisited = |c: &Committed| -> Vec<usize> {
        (0..scenario.targets.len())
            .filter(|&e| c.visited[e].is_none())
            .collect()
    };
    let orders = geo.orders(committed.leader_at(0), &unvisited(&committed), ro.orders);
    // The tail of the last committed window (states from its committed end, ending at rest),
    // with its links: the next window's MIP start.
    let mut tail: (Vec<Vec<AgentState>>, Vec<Vec<Link>>) = (
        committed
            .last_states()
            .into_iter()
            .map(|s| vec![s])
            .collect(),
        vec![file_order_chain(n_agents)],
    );
    let mut summary = RecedingSummary {
        phase: phase.to_string(),
        step_limit: limit,
        ..RecedingSummary::default()
    };
    let mut order_index = 0;
    // The visiting orders (of the targets left) whose ladder has been climbed at this state: a
    // later order that agrees with one of them on the targets left is skipped.
    let mut tried_here: Vec<Vec<usize>> = Vec::new();
    let mut window_len = ro.window;
    let mut stalled = 0usize;
    // Doublings of the window's time cap at the current state (see the module docs).
    let mut boost = 0u32;
    let mut nodes: u64 = 0;
    let mut any_nodes = false;
    let mut first_window: Option<ModelStatistics> = None;
    let mut stopped = false;
    let ended: String = loop {
        let left = unvisited(&committed);
        if left.is_empty() {
            break "plan".into();
        }
        if orders.is_empty() {
            break "a target cannot be reached around the grown obstacles".into();
        }
        if summary.windows.len() >= ro.max_windows {
            break format!("{} windows without a complete plan", ro.max_windows);
        }
        let s0 = committed.step();
        if s0 >= limit {
            break format!("the plan cannot visit every target by step {limit}");
        }
        let now = Instant::now();
        if now >= deadline {
            break "time limit".into();
        }
        let order = order_of_left(&orders[order_index], &left);
        let first_states = committed.last_states();
        // A window never runs past the step limit: near the end it shrinks to the steps left,
        // and the last window is the rest of the mission.
        let steps = window_len.min(limit - s0);
        let request = WindowRequest {
            scenario,
            start: &first_states,
            targets: &order,
            steps,
            options: &options.formulation,
            families,
            graph: &geo.graph,
            points: &geo.points,
            // The plan has N̄ steps, or its last visit's when that comes later (see the module
            // docs): a window reaching step N̄ that visits every target is cut at or before its
            // end, so its robots need not stop.
            ends_plan: s0 + steps >= nbar,
        };
        let started_s = start.elapsed().as_secs_f64();
        let window = match formulate_window(&request) {
            Ok(w) => w,
            Err(FormulationError::InitialDataRejected(why)) => {
                break format!("the encodings reject the committed state at step {s0}: {why}");
            }
            Err(e) => return Err(e.into()),
        };
        let stats = window.formulation.statistics();
        if first_window.is_none() {
            observer.phase_started(phase, &stats);
            first_window = Some(stats.clone());
        }
        write_model(
            options,
            &format!("{phase}-window{}", summary.windows.len()),
            &window.formulation.model,
        )?;
        let mip_start = window.standing_start(&tail.0, &tail.1);
        let has_start = mip_start.is_some();
        // This window's share of what is left: the windows still needed at `commit` steps each.
        let remaining_steps =
            geo.remaining(committed.leader_at(s0), &order) / geo.step + geo.restart;
        let windows_left = (remaining_steps / ro.commit as f64).ceil().max(1.0) + 1.0;
        let share = deadline
            .saturating_duration_since(Instant::now())
            .div_f64(windows_left);
        let solve_options = SolveOptions {
            time_limit: Some(
                share
                    .min(ro.window_time_limit)
                    .saturating_mul(1 << boost)
                    .min(deadline.saturating_duration_since(Instant::now())),
            ),
            relative_gap: ro.window_gap,
            threads: options.threads,
            seed: options.seed,
            verbosity: options.verbosity,
            mip_start: mip_start.map(MipStart::Full),
            ..SolveOptions::default()
        };
        let mut window_observer = WindowObserver {
            inner: &mut *observer,
            stopped: false,
        };
        let report = backend.solve(
            &window.formulation.model,
            &solve_options,
            &mut window_observer,
        )?;
        if let Some(n) = report.nodes {
            nodes += n;
            any_nodes = true;
        }
        let mut record = WindowRecord {
            start_step: s0,
            steps,
            order: order.clone(),
            start_s: started_s,
            time_s: start.elapsed().as_secs_f64() - started_s,
            status: report.status,
            objective: report.objective,
            mip_start: has_start,
            binaries: stats.total.binary,
            rows: stats.total.rows,
            committed: 0,
            outcome: WindowOutcome::NoSolution,
        };
        if window_observer.stopped {
            stopped = true;
            summary.windows.push(record);
            break "stopped".into();
        }
        let plan = report.x.as_ref().map(|x| window.decode(x));
        let step_made = plan
            .as_ref()
            .and_then(|plan| assess(scenario, &geo, &committed, &window, plan, &order, ro.commit));
        match (plan, step_made) {
            (Some(plan), Some(made)) if made.leader_progress || (made.moved && stalled == 0) => {
                stalled = if made.leader_progress { 0 } else { stalled + 1 };
                boost = 0;
                tried_here.clear();
                committed.append(scenario, &plan, made.len);
                committed.mark_visits(scenario, s0 + 1, s0 + made.len);
                tail = window_tail(&plan, made.len);
                record.committed = made.len;
                record.outcome = if made.finished {
                    WindowOutcome::Finished
                } else {
                    WindowOutcome::Committed
                };
                summary.windows.push(record);
                // The next window must hold the tail (it ends at rest at the old window's end).
                window_len = ro.window.max(window_len - made.len.min(window_len));
                if made.leader_progress {
                    window_len = ro.window.max(window_len);
                }
            }
            (plan, _) => {
                record.outcome = if plan.is_some() {
                    WindowOutcome::NoProgress
                } else {
                    WindowOutcome::NoSolution
                };
                summary.windows.push(record);
                stalled = 0;
                let cut_short = report.status != SolveStatus::Optimal;
                if cut_short && boost < MAX_BOOST {
                    // The solve ran out of time, not out of better plans: the same window again,
                    // with twice the time.
                    boost += 1;
                } else if window_len + 2 <= ro.longest_window && window_len < limit - s0 {
                    window_len += 2;
                } else if let Some(next) = {
                    tried_here.push(order.clone());
                    next_untried_order(&orders, order_index, &left, &tried_here)
                } {
                    order_index = next;
                    window_len = ro.window;
                } else {
                    break format!(
                        "no progress from step {s0}, with windows up to {} steps and {} visiting orders",
                        ro.longest_window,
                        orders.len()
                    );
                }
            }
        }
        // Nothing can end before the leader's next position when a plan must end by N̄.
        let _ = leader;
    };

    let elapsed = phase_start.elapsed().as_secs_f64();
    let mut plan = None;
    let mut rejected = None;
    let mut verified_at_s = None;
    if ended == "plan" {
        let horizon = committed
            .visited
            .iter()
            .flatten()
            .copied()
            .max()
            .unwrap_or(0);
        let len = nbar.max(horizon);
        if horizon <= limit {
            if let Some(p) = stitched_plan(scenario, &committed, len) {
                let check = verify_plan(&verification_scenario(scenario, &p), &p, &options.verify);
                if check.is_valid() {
                    let t = start.elapsed().as_secs_f64();
                    observer.plan_verified(phase, t, p.objective);
                    verified_at_s = Some(t);
                    summary.plan_steps = Some(p.max_horizon);
                    plan = Some((p, check));
                } else {
                    rejected = Some((p, check));
                }
            }
        }
    }
    if plan.is_none() && ended == "plan" {
        summary.ended = if rejected.is_some() {
            "the stitched plan failed verification".into()
        } else {
            format!("the last visit comes after step {limit}")
        };
    } else {
        summary.ended = ended;
    }
    let objective = plan.as_ref().map(|(p, _)| p.objective);
    let report = SolveReport {
        backend: backend.name().to_string(),
        status: if plan.is_some() {
            SolveStatus::Feasible
        } else {
            SolveStatus::NoSolution
        },
        x: None,
        objective,
        bound: None,
        gap: None,
        nodes: any_nodes.then_some(nodes),
        time_s: elapsed,
        time_to_first_s: objective.map(|_| elapsed),
        trace: vec![
            TracePoint {
                time_s: 0.0,
                incumbent: None,
                bound: None,
            },
            TracePoint {
                time_s: elapsed,
                incumbent: objective,
                bound: None,
            },
        ],
    };
    Ok(RecedingRun {
        plan,
        rejected,
        summary,
        report,
        first_window,
        stopped,
        verified_at_s,
    })
}

/// The first of `orders` after `current` that visits the targets `left` in an order not in
/// `tried` (with one target left, or orders that differ only in visited targets, the next order
/// would repeat a ladder already climbed).
fn next_untried_order(
    orders: &[Vec<usize>],
    current: usize,
    left: &[usize],
    tried: &[Vec<usize>],
) -> Option<usize> {
    (current + 1..orders.len()).find(|&j| !tried.contains(&order_of_left(&orders[j], left)))
}

/// `order` without the targets visited: the targets `left`, in `order`'s order.
fn order_of_left(order: &[usize], left: &[usize]) -> Vec<usize> {
    order.iter().copied().filter(|e| left.contains(e)).collect()
}

/// What committing a window would do.
struct Made {
    /// Steps to commit.
    len: usize,
    /// The window visits every remaining target (and is committed whole).
    finished: bool,
    /// The committed steps visit a target or shorten the leader's remaining path.
    leader_progress: bool,
    /// Some robot moves in the committed steps.
    moved: bool,
}

/// How much of `plan` (a decoded window starting at the last committed step) to commit, and
/// whether that is progress.
fn assess(
    scenario: &Scenario,
    geo: &Geometry,
    committed: &Committed,
    window: &Window,
    plan: &Plan,
    order: &[usize],
    commit: usize,
) -> Option<Made> {
    let h = window.steps();
    if plan.agents.len() != scenario.n_agents() || plan.links.len() != h + 1 {
        return None;
    }
    let finished = plan.target_visits.iter().all(|&k| k <= h);
    let len = if finished { h } else { commit.min(h) };
    let leader = plan.agents.len() - 1;
    let at = |k: usize| position(&plan.agents[leader].states[k]);
    // Targets the leader enters in the committed steps (in the window's order or not).
    let newly: Vec<usize> = order
        .iter()
        .copied()
        .filter(|&e| (1..=len).any(|k| scenario.targets[e].contains(at(k), 1e-7)))
        .collect();
    let before = geo.remaining(at(0), order);
    let rest: Vec<usize> = order
        .iter()
        .copied()
        .filter(|e| !newly.contains(e))
        .collect();
    let after = geo.remaining(at(len), &rest);
    let leader_progress = !newly.is_empty() || after < before - 0.05 * geo.step;
    let moved = plan.agents.iter().any(|a| {
        (1..=len).any(|k| (position(&a.states[k]) - position(&a.states[0])).norm() > 1e-6)
            || (1..=len).any(|k| a.states[k].heading_index != a.states[0].heading_index)
    });
    let _ = committed;
    Some(Made {
        len,
        finished,
        leader_progress,
        moved,
    })
}

/// The states and links of `plan` from step `from` on (window-local steps re-based to 0).
fn window_tail(plan: &Plan, from: usize) -> (Vec<Vec<AgentState>>, Vec<Vec<Link>>) {
    let states = plan
        .agents
        .iter()
        .map(|a| a.states.iter().skip(from).cloned().collect())
        .collect();
    let links = plan.links.iter().skip(from).cloned().collect();
    (states, links)
}

#[cfg(test)]
mod tests {
    use super::next_untried_order;

    #[test]
    fn an_order_that_repeats_a_tried_one_on_the_targets_left_is_skipped() {
        let orders = vec![vec![0, 1, 2], vec![1, 0, 2], vec![0, 2, 1], vec![2, 1, 0]];
        // Target 0 visited: [1, 2] was tried (as order 0); order 1 is [1, 2] again, order 2 is
        // [2, 1], new.
        let tried = vec![vec![1, 2]];
        assert_eq!(next_untried_order(&orders, 0, &[1, 2], &tried), Some(2));
        // With [2, 1] tried as well, order 3 ([2, 1]) repeats it: nothing is left.
        let tried = vec![vec![1, 2], vec![2, 1]];
        assert_eq!(next_untried_order(&orders, 2, &[1, 2], &tried), None);
        // One target left: every order is the same.
        assert_eq!(next_untried_order(&orders, 0, &[2], &[vec![2]]), None);
        // Nothing tried yet at this state: the next order, whatever it is.
        assert_eq!(next_untried_order(&orders, 1, &[0, 1, 2], &[]), Some(2));
    }
}
