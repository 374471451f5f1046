//! The plan verifier: every requirement of a plan checked with continuous geometry only, never reusing the MILP rows.
//!
//! [`verify_plan`] judges a [`Plan`] against its [`Scenario`] independently of the formulation
//! that produced it: it recomputes the dynamics, measures bodies against the grown obstacles, the
//! free region and each other at the sample instants and over every step (swept bodies, pairs
//! moving at the same time), tests every light link at kT against the TRUE circular sector shrunk by
//! the rotation allowance d and against the ORIGINAL obstacles with an exact segment clip, and
//! again at kT + Δt after the rotation window, checks the no-facing rule, searches a directed path base → leader at every step, checks the target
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
//! | [`ViolationKind::LinkOutOfCone`] | the receiver in the transmitter's true sector shrunk by d ([`LightCone::sector_margin`](crate::geometry::LightCone::sector_margin)) |
//! | [`ViolationKind::LinkBlocked`] | the segment between the centres misses every original obstacle ([`segment_clip`](crate::geometry::segment_clip)) |
//! | [`ViolationKind::LinkFacing`] | a relay receiver does not have the transmitter inside its own (unshrunk) cone polytope |
//! | [`ViolationKind::ChainBroken`] | a directed path base → leader over the step's links |
//! | [`ViolationKind::TargetMissed`] | each target visited at a step ≤ N with the leader's centre inside it |
//! | [`ViolationKind::Objective`] | the plan's objective equals N + Σ_{k<N̄} Σ_i (γ_a\|a_i(k)\| + γ_Δψ\|Δψ̄_i(k)\|) recomputed from the states |
//!
//! Between the samples and after the rotation window ([`VerifyOptions::continuous`], on by
//! default): a robot drives the straight segment r(k) → r(k+1) over step k, its speed changing
//! linearly from ξ(k) (its heading ψ(k) held), and turns to ψ(k) during [kT, kT + Δt]:
//!
//! | kind | check, for every step k |
//! |---|---|
//! | [`ViolationKind::SweptObstacleCollision`] | the padded body swept along r(k) → r(k+1) (k < N̄) clear of every obstacle: the segment misses the obstacle grown by the body ([`segment_penetration`](crate::geometry::segment_penetration)) |
//! | [`ViolationKind::SweptRobotCollision`] | every pair over the whole step k < N̄, both moving at the same time: \|Δx(t)\| ≥ s or \|Δy(t)\| ≥ s for every t ([`QuadraticPath::min_chebyshev_norm`]) |
//! | [`ViolationKind::LinkOutOfConeAfterRotation`] | at kT + Δt, with the headings ψ(k) and the positions reached by then: the receiver in the transmitter's true, unshrunk sector |
//! | [`ViolationKind::LinkBlockedAfterRotation`] | at kT + Δt: the segment between the moved centres misses every original obstacle |
//! | [`ViolationKind::LinkFacingAfterRotation`] | at kT + Δt: a relay receiver does not have the moved transmitter inside its own cone polytope |
//!
//! A swept kind is reported when the step goes deeper than at either of its ends (a collision at
//! a sample instant is reported once, by the sample kind). The free region is convex, so the
//! swept body stays inside it iff both ends do ([`ViolationKind::Region`]).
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

mod dynamics;
mod links;
mod mission;
mod report;
mod rotation;
mod sampled;
mod shape;
mod swept;
#[cfg(test)]
mod tests;

pub use report::{VerifyReport, Violation, ViolationKind};

use crate::geometry::{padded_square, ConvexPolygon, LightCone, QuadraticPath, Vec2};
use crate::plan::{AgentState, Plan};
use crate::scenario::Scenario;
use serde::Serialize;

/// Options of [`verify_plan`].
///
/// ```
/// use rccs_model::verify::VerifyOptions;
/// // The checks at the sample instants kT only, for comparison with the full verifier.
/// let sample_only = VerifyOptions { continuous: false, ..VerifyOptions::default() };
/// assert!(VerifyOptions::default().continuous && !sample_only.continuous);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VerifyOptions {
    /// Tolerance of every comparison (absolute; relative to max(1, |objective|) for the
    /// objective). Default 1e-6. A negative or non-finite value is treated as 0.
    pub tolerance: f64,
    /// Also check what is driven between the samples (default `true`): every swept body, every
    /// pair of robots over the whole step and the links at kT + Δt after rotation (the kinds
    /// [`ViolationKind::is_continuous`] names). `false` keeps only the checks at the sample
    /// instants kT, which accept plans that cut through walls and robots.
    pub continuous: bool,
}

impl Default for VerifyOptions {
    fn default() -> Self {
        VerifyOptions {
            tolerance: 1e-6,
            continuous: true,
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
    let mut v = Verifier::new(scenario, plan, tol, options.continuous);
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
    if v.continuous {
        for k in 0..v.nbar {
            v.swept_bodies(k);
        }
        for k in 0..=v.nbar {
            v.links_after_rotation(k);
        }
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
    /// Whether the continuous-time checks run.
    continuous: bool,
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
    fn new(scn: &'a Scenario, plan: &'a Plan, tol: f64, continuous: bool) -> Self {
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
            continuous,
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

    /// What agent i drives over step k (k < N̄): the straight segment r(k) → r(k+1) as a
    /// [`QuadraticPath`] in the step fraction λ, timed by the plan's speed ξ(k) (the middle
    /// control point is r(k) + ξ(k)T/2 along the segment, so the speed changes linearly to
    /// what the end point requires). For a plan that obeys the dynamics this is exactly
    /// r(k) + (ξ(k)τ + a(k)τ²/2)(cos ψ(k), sin ψ(k)), τ = λT; for one that does not (reported
    /// as [`ViolationKind::Dynamics`]) it is still the segment between the two samples, with
    /// the middle point clamped onto it. `None` if a state is missing or non-finite.
    fn path(&self, i: usize, k: usize) -> Option<QuadraticPath> {
        let (a, b) = (self.state(i, k)?, self.state(i, k + 1)?);
        let (p0, p2) = (pos(a), pos(b));
        let len = (p2 - p0).norm();
        let head = a.speed * self.scn.params.sampling_period / 2.0;
        let mu = if len > 0.0 {
            (head / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mu = if mu.is_finite() { mu } else { 0.0 };
        Some(QuadraticPath::new(p0, p0 + (p2 - p0) * mu, p2))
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
