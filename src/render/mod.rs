//! Figures of a plan for people, as SVG text: trajectories, per-step snapshots, headings, solve traces, and the closed-loop simulation's tracking, chain and error histogram.
//!
//! Functions each returning the SVG document as a `String`:
//!
//! | function | figure | like the paper's |
//! |---|---|---|
//! | [`trajectories_svg`] | region, obstacles (filled) and their grown outlines (dashed), targets (green squares with a white x), every robot's path with a marker per step, start and end poses, the links of the last step, a legend | Fig. 2a |
//! | [`snapshots_svg`] | one panel per step k = 0..=N̄ (grid layout, titled `k = …, t = … s`): robots as oriented squares, every transmitter's light-cone polytope and its shrunk polytope, the step's links, obstacles, targets | Fig. 3 |
//! | [`headings_svg`] | the commanded heading of every robot over time (degrees, step lines), one chart per robot | Fig. 4 |
//! | [`trace_svg`], [`trace_svg_with_axis`] | incumbent and dual bound of a solve over time | — |
//! | [`tracking_svg`] | a closed-loop simulation (`rccs_sim`): planned (dashed) against simulated (solid) paths, obstacles, targets, collision and margin rings, the max tracking error beside the paper's 0.078 m | Fig. 2a (commanded and followed) |
//! | [`chain_svg`] | each planned link's state over time in the simulation (held, failed, not planned) and the chain's, with the sample instants and rotation windows | Fig. 3 (kT + Δt) |
//! | [`error_histogram_svg`] | the Monte-Carlo runs' maximum tracking errors, the paper's 0.078 m marked | — |
//!
//! The geometric figures have equal scales on x and y (one metre is the same number of pixels
//! both ways) and y pointing up, as in the scenario's coordinates.
//!
//! # Libraries
//!
//! The geometric figures are built with the [`svg`] crate's document builder: every element
//! can carry the stable `class`/`id` attributes below, the geometry is drawn exactly in world
//! coordinates mapped to pixels, and the figure can be clipped to the region. The charts
//! ([`headings_svg`], [`trace_svg`]) are drawn by [`plotters`] through its SVG backend (axes,
//! ticks, legends, logarithmic time axis). plotters is built without its `ttf` feature, so no
//! system font library is needed: its SVG backend writes `<text>` elements and lays labels out
//! with an estimate of the text width (the viewer renders the glyphs). plotters' SVG backend
//! writes no `class` attributes, so chart series are identified by their legend texts.
//!
//! # Element classes and ids (stable, for tests and styling)
//!
//! Trajectories ([`trajectories_svg`]); `i` is the agent index (0 = base), `j` an obstacle,
//! `e` a target:
//!
//! | element | class | id |
//! |---|---|---|
//! | `<rect>` operation area | `region` | `region` |
//! | `<polygon>` obstacle | `obstacle` | `obstacle-{j}` |
//! | `<polygon>` obstacle grown by the padded body (dashed) | `obstacle-grown` | `obstacle-grown-{j}` |
//! | `<g>` target (polygon + white x + label) | `target` | `target-{e}` |
//! | `<path>` one per robot through all its positions | `robot-path` | `robot-path-{i}` |
//! | `<g>` of the step markers of one robot | `robot-steps` | `robot-steps-{i}` |
//! | `<circle>` one per robot and step | `step-marker` | — (`data-step="{k}"`) |
//! | `<g>` start pose (oriented square + heading line) | `pose-start` | `pose-start-{i}` |
//! | `<g>` end pose (last step) | `pose-end` | `pose-end-{i}` |
//! | `<line>` link of the last step (arrow) | `link` | `link-{from}-{to}` |
//! | `<g>` legend, one entry per agent and per symbol | `legend`, `legend-entry` | `legend`, `legend-{i}` |
//!
//! Snapshots ([`snapshots_svg`]), `k` the step:
//!
//! | element | class | id |
//! |---|---|---|
//! | `<g>` one per step | `panel` | `panel-{k}` (`data-step="{k}"`) |
//! | `<text>` panel title `k = …, t = … s` | `panel-title` | — |
//! | `<polygon>` full light-cone polytope, one per transmitter (base, relays) and step | `cone-full` | `cone-full-{k}-{i}` |
//! | `<polygon>` cone shrunk by d = ξ_max·Δt, one per transmitter and step (`points=""` and `data-empty="true"` if nothing is left) | `cone-shrunk` | `cone-shrunk-{k}-{i}` |
//! | `<g>` robot (oriented square + heading line), one per agent and step | `robot` | `robot-{k}-{i}` |
//! | `<line>` active link of step k (arrow) | `link` | `link-{k}-{from}-{to}` |
//! | `<path>` the robot's path up to step k (dotted) | `trail` | `trail-{k}-{i}` |
//! | obstacles, targets | `obstacle`, `target` | `obstacle-{k}-{j}`, `target-{k}-{e}` |
//!
//! Every robot group, path and legend entry also has `data-agent="{label}"` with the label of
//! [`Scenario::agent_label`] (`base`, `relays[r]`, `leader`).
//!
//! # Errors
//!
//! Nothing panics on user data: an empty plan (no agents or no steps), a plan whose agent count
//! or step counts do not match the scenario, non-finite positions, headings or times, links
//! naming unknown agents, invalid scenario geometry and traces without data are
//! [`RenderError`]s.
//!
//! ```
//! use rccs::render::{snapshots_svg, trajectories_svg};
//! use rccs::model::plan::{AgentControls, Link, Plan};
//! use rccs::scenario::Scenario;
//! let s = Scenario::paper_4x3();
//! let n = s.params.max_horizon;
//! let idle: Vec<_> = s.agents.iter().map(|a| AgentControls::idle(n, a.heading_index)).collect();
//! let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
//! let plan = Plan::from_controls(&s, &idle, vec![chain; n + 1], vec![0, 0]).unwrap();
//! let svg = trajectories_svg(&s, &plan)?;
//! assert!(svg.starts_with("<svg"));
//! assert_eq!(svg.matches("class=\"robot-path\"").count(), s.n_agents());
//! let panels = snapshots_svg(&s, &plan)?;
//! assert_eq!(panels.matches("class=\"panel\"").count(), n + 1);
//! # Ok::<(), rccs::render::RenderError>(())
//! ```

mod charts;
mod scene;
mod simulation;
mod snapshots;
mod trajectories;

pub use charts::{headings_svg, trace_svg, trace_svg_with_axis, TimeAxis};
pub use simulation::{chain_svg, error_histogram_svg, tracking_svg};
pub use snapshots::snapshots_svg;
pub use trajectories::trajectories_svg;

use rccs_model::geometry::{padded_square, ConvexPolygon, GeometryError, LightCone};
use rccs_model::plan::Plan;
use rccs_model::scenario::{Role, Scenario};

/// Everything that can keep a figure from being drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// The plan has no agents, or its agents have no states.
    #[error("the plan is empty (no agents or no steps)")]
    EmptyPlan,
    /// The plan's agent count differs from the scenario's.
    #[error("the plan has {plan} agents but the scenario has {scenario}")]
    AgentCountMismatch {
        /// Agents in the plan.
        plan: usize,
        /// Agents in the scenario.
        scenario: usize,
    },
    /// An agent's trajectory has a different number of states than agent 0's.
    #[error("{agent} has {got} states but the base has {expected}")]
    StepCountMismatch {
        /// The agent's label (`relays[0]`, `leader`, ...).
        agent: String,
        /// Its number of states.
        got: usize,
        /// The number of states of agent 0.
        expected: usize,
    },
    /// A number the figure needs is NaN or infinite.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which number (agent, step and field, or scenario field).
        what: String,
    },
    /// A link names an agent outside the plan or links an agent to itself.
    #[error("link {from} -> {to} at step {step} is invalid for {n_agents} agents")]
    InvalidLink {
        /// The step of the link list.
        step: usize,
        /// Transmitter index.
        from: usize,
        /// Receiver index.
        to: usize,
        /// Number of agents.
        n_agents: usize,
    },
    /// The scenario cannot be drawn (no agents, an empty or non-finite region, ...).
    #[error("scenario cannot be drawn: {0}")]
    InvalidScenario(String),
    /// Invalid scenario geometry (light cone or body parameters).
    #[error("scenario geometry: {0}")]
    Geometry(#[from] GeometryError),
    /// The solve trace has no finite incumbent and no finite bound.
    #[error("the solve trace has no finite incumbent or bound to draw")]
    EmptyTrace,
    /// A time in the solve trace is NaN, infinite or negative.
    #[error("trace point {index}: time {time} is not a finite non-negative number")]
    InvalidTraceTime {
        /// Index of the trace point.
        index: usize,
        /// Its time.
        time: f64,
    },
    /// The chart library reported an error.
    #[error("chart drawing failed: {0}")]
    Chart(String),
    /// A simulation figure needs the recorded trace of the first run, and the report has none.
    #[error("the simulation report has no recorded trace to draw")]
    NoSimulationTrace,
    /// The error histogram needs a Monte-Carlo series (more than one run).
    #[error("the simulation report has a single run: no error histogram to draw")]
    SingleRun,
}

/// A plan checked against its scenario, with the derived geometry every figure needs.
pub(crate) struct Checked<'a> {
    pub scenario: &'a Scenario,
    pub plan: &'a Plan,
    /// Number of states per agent (N̄ + 1 for a decoded plan).
    pub steps: usize,
    pub cone: LightCone,
    pub grown: Vec<ConvexPolygon>,
    /// The cone shrink distance d.
    pub shrink: f64,
}

impl<'a> Checked<'a> {
    /// Checks the plan against the scenario and computes the derived geometry.
    pub fn new(scenario: &'a Scenario, plan: &'a Plan) -> Result<Checked<'a>, RenderError> {
        let n = scenario.n_agents();
        if n == 0 {
            return Err(RenderError::InvalidScenario("it has no agents".into()));
        }
        let r = &scenario.region;
        if ![r.min.x, r.min.y, r.max.x, r.max.y]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(RenderError::NonFinite {
                what: "the region".into(),
            });
        }
        if !(r.max.x > r.min.x && r.max.y > r.min.y) {
            return Err(RenderError::InvalidScenario(
                "the region is empty or inverted".into(),
            ));
        }
        let first = plan.agents.first().ok_or(RenderError::EmptyPlan)?;
        if plan.agents.len() != n {
            return Err(RenderError::AgentCountMismatch {
                plan: plan.agents.len(),
                scenario: n,
            });
        }
        let steps = first.states.len();
        if steps == 0 {
            return Err(RenderError::EmptyPlan);
        }
        for (i, a) in plan.agents.iter().enumerate() {
            let label = scenario.agent_label(i);
            if a.states.len() != steps {
                return Err(RenderError::StepCountMismatch {
                    agent: label,
                    got: a.states.len(),
                    expected: steps,
                });
            }
            for (k, s) in a.states.iter().enumerate() {
                let bad = if !(s.position[0].is_finite() && s.position[1].is_finite()) {
                    Some("position")
                } else if !s.heading.is_finite() {
                    Some("heading")
                } else if !s.time.is_finite() {
                    Some("time")
                } else {
                    None
                };
                if let Some(field) = bad {
                    return Err(RenderError::NonFinite {
                        what: format!("{label}: the {field} of step {k}"),
                    });
                }
            }
        }
        for (step, links) in plan.links.iter().enumerate() {
            for l in links {
                if l.from >= n || l.to >= n || l.from == l.to {
                    return Err(RenderError::InvalidLink {
                        step,
                        from: l.from,
                        to: l.to,
                        n_agents: n,
                    });
                }
            }
        }
        let p = &scenario.params;
        let cone = LightCone::new(p.cone_aperture, p.cone_range, p.cone_sides)?;
        let body = padded_square(scenario.body_side())?;
        let grown = scenario
            .obstacles
            .iter()
            .map(|o| o.minkowski_sum(&body))
            .collect();
        let shrink = scenario.shrink_distance();
        if !shrink.is_finite() || shrink < 0.0 {
            return Err(RenderError::NonFinite {
                what: "the cone shrink distance ξ_max·Δt".into(),
            });
        }
        if !(p.robot_size.is_finite() && p.robot_size > 0.0) {
            return Err(RenderError::InvalidScenario(
                "robot_size must be positive".into(),
            ));
        }
        Ok(Checked {
            scenario,
            plan,
            steps,
            cone,
            grown,
            shrink,
        })
    }

    /// Number of agents.
    pub fn n_agents(&self) -> usize {
        self.plan.agents.len()
    }

    /// Whether agent `i` transmits (base and relays; the leader never does).
    pub fn is_transmitter(&self, i: usize) -> bool {
        self.scenario
            .agents
            .get(i)
            .is_some_and(|a| a.role != Role::Leader)
    }

    /// The time of step `k` [s]: the plan's time if it has that step, else k·T.
    pub fn time(&self, k: usize) -> f64 {
        self.plan
            .state(0, k)
            .map(|s| s.time)
            .unwrap_or_else(|| self.scenario.time_of_step(k))
    }
}

/// The colour of agent `i` of `n`: the base dark grey, the leader red, relays from a palette
/// without red or green (green is for targets).
pub(crate) fn agent_colour(scenario: &Scenario, i: usize) -> &'static str {
    const RELAYS: [&str; 7] = [
        "#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
    ];
    match scenario.agents.get(i).map(|a| a.role) {
        Some(Role::Base) => "#404040",
        Some(Role::Leader) => "#d62728",
        _ => RELAYS[i.saturating_sub(1) % RELAYS.len()],
    }
}
