//! Plans: per-agent, per-step poses, speeds and inputs, the links of every step, target visits; JSON and CSV.
//!
//! A [`Plan`] is what a solved MILP means for the robots, decoded from the solution vector by
//! the formulation (or built by hand / by a heuristic, e.g. with [`Plan::from_controls`]). It is
//! judged by the independent [`crate::verify`] module, which never looks at the MILP.
//!
//! Conventions (`docs/design.md`, "Conventions that fix the numbers"): agent 0 is the base, the last
//! agent the leader; every trajectory has the states of k = 0..=N̄; the inputs of step k
//! (acceleration, displacement, heading increment) are stored with the state of step k and are
//! 0 at the last step k = N̄; headings are grid angles `2πg/n_ψ` in radians, increments are
//! wrapped into (−π, π] ([`wrap_angle`]).
//!
//! JSON ([`Plan::to_json`], [`Plan::from_json`]) is the file format and round-trips exactly for
//! finite numbers; CSV ([`Plan::to_csv`]) is for tables and plots.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

pub use crate::scenario::Role;
use crate::scenario::Scenario;

/// The state of one agent at step `k` and the input it applies during step `k`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AgentState {
    /// Step index `k` (0..=N̄).
    pub step: usize,
    /// Time `k·T` in seconds.
    pub time: f64,
    /// Centre position `[x, y]` in metres.
    pub position: [f64; 2],
    /// Heading index `g` on the orientation grid (heading `2πg/n_ψ`).
    pub heading_index: usize,
    /// Heading in radians, in `[0, 2π)`.
    pub heading: f64,
    /// Linear speed ξ(k) in m/s.
    pub speed: f64,
    /// Acceleration a(k) applied during step k (m/s²); 0 at the last step.
    pub accel: f64,
    /// Displacement σ(k) = ξ(k)T + a(k)T²/2 during step k (m); 0 at the last step.
    pub displacement: f64,
    /// Wrapped heading increment Δψ̄(k) from step k to k+1 (radians, in [-π, π]); 0 at the last step.
    pub heading_increment: f64,
}

/// One agent's trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AgentTrajectory {
    /// Base, relay or leader.
    pub role: Role,
    /// States for k = 0..=N̄.
    pub states: Vec<AgentState>,
}

/// A directed light link `from → to` (agent indices; 0 is the base).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Link {
    /// Transmitter.
    pub from: usize,
    /// Receiver.
    pub to: usize,
}

impl Link {
    /// The link `from → to`.
    pub fn new(from: usize, to: usize) -> Link {
        Link { from, to }
    }
}

/// A complete plan for a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// Name of the scenario it was planned for.
    pub scenario: String,
    /// Sampling period T in seconds.
    pub sampling_period: f64,
    /// Mission horizon N (steps until every target is visited).
    pub horizon: usize,
    /// Maximum horizon N̄ (the trajectories cover k = 0..=N̄).
    pub max_horizon: usize,
    /// The objective the planner reports for this plan.
    pub objective: f64,
    /// One trajectory per agent, in scenario order (base, relays, leader).
    pub agents: Vec<AgentTrajectory>,
    /// Active links per step k = 0..=N̄.
    pub links: Vec<Vec<Link>>,
    /// For each target, the step at which the leader visits it.
    pub target_visits: Vec<usize>,
}

/// The open-loop controls of one agent, from which [`Plan::from_controls`] integrates the
/// states.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct AgentControls {
    /// Accelerations a(k) [m/s²] for the input steps k = 0..N̄ (length N̄).
    pub accel: Vec<f64>,
    /// Grid heading indices g(k) for k = 0..=N̄ (length N̄ + 1); the heading of step k is
    /// `2πg(k)/n_ψ` and is the direction of the displacement of step k.
    pub heading_index: Vec<usize>,
}

impl AgentControls {
    /// Controls that keep an agent still with the constant heading index `g` over `max_horizon`
    /// input steps.
    pub fn idle(max_horizon: usize, g: usize) -> AgentControls {
        AgentControls {
            accel: vec![0.0; max_horizon],
            heading_index: vec![g; max_horizon + 1],
        }
    }
}

/// Errors reading or writing plan files, or building a plan from controls.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// A plan file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A plan file is not valid plan JSON.
    #[error("{path}:{line}:{column}: not a valid plan: {message}")]
    Json {
        /// The file (or origin).
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What serde_json said.
        message: String,
    },
    /// Controls given to [`Plan::from_controls`] do not fit the scenario.
    #[error("invalid controls: {message}")]
    Controls {
        /// What does not fit (which agent, which vector, which lengths).
        message: String,
    },
}

/// Wraps an angle into (−π, π] (radians); NaN stays NaN.
///
/// The wrapped heading increment of the design: Δψ̄ = `wrap_angle(ψ(k+1) − ψ(k))`, so that a
/// turn from 330° to 0° is +30°.
///
/// ```
/// use rccs_model::plan::wrap_angle;
/// let d = wrap_angle(0f64.to_radians() - 330f64.to_radians());
/// assert!((d - 30f64.to_radians()).abs() < 1e-12);
/// assert_eq!(wrap_angle(std::f64::consts::PI), std::f64::consts::PI);
/// assert_eq!(wrap_angle(-std::f64::consts::PI), std::f64::consts::PI);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    let x = a.rem_euclid(2.0 * PI);
    if x > PI {
        x - 2.0 * PI
    } else {
        x
    }
}

impl Plan {
    /// Number of agents.
    pub fn n_agents(&self) -> usize {
        self.agents.len()
    }

    /// The state of agent `i` at step `k`, if the plan has it.
    pub fn state(&self, i: usize, k: usize) -> Option<&AgentState> {
        self.agents.get(i).and_then(|a| a.states.get(k))
    }

    /// The links of step `k` (empty if the plan has none for that step).
    pub fn links_at(&self, k: usize) -> &[Link] {
        self.links.get(k).map(Vec::as_slice).unwrap_or(&[])
    }

    /// Integrates the dynamics of the design from the scenario's initial poses (at rest) under
    /// the given controls and returns the plan, with the given links per step (k = 0..=N̄) and
    /// target visits, N = max(target_visits) (0 without targets) and the objective
    /// N + Σ_{k<N̄} Σ_i (γ_a|a_i(k)| + γ_Δψ|Δψ̄_i(k)|).
    ///
    /// For k in 0..N̄: σ(k) = ξ(k)T + a(k)T²/2, ξ(k+1) = ξ(k) + a(k)T,
    /// r(k+1) = r(k) + σ(k)(cos ψ(k), sin ψ(k)), Δψ̄(k) = wrap(ψ(k+1) − ψ(k)).
    ///
    /// Nothing but the shapes is checked (bounds, the initial heading, links and visits are
    /// taken as given): run [`crate::verify::verify_plan`] on the result. Errors
    /// ([`PlanError::Controls`]): wrong number of agents or of steps, a non-finite
    /// acceleration, a heading index off the grid, wrong number of link lists or of visits.
    ///
    /// ```
    /// use rccs_model::plan::{AgentControls, Link, Plan};
    /// use rccs_model::scenario::Scenario;
    /// let s = Scenario::paper_4x3();
    /// let n = s.params.max_horizon;
    /// let controls: Vec<_> = s.agents.iter().map(|a| AgentControls::idle(n, a.heading_index)).collect();
    /// let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
    /// let plan = Plan::from_controls(&s, &controls, vec![chain; n + 1], vec![0, 0]).unwrap();
    /// assert_eq!(plan.agents[3].states.len(), n + 1);
    /// assert_eq!(plan.objective, 0.0);
    /// ```
    pub fn from_controls(
        scenario: &Scenario,
        controls: &[AgentControls],
        links: Vec<Vec<Link>>,
        target_visits: Vec<usize>,
    ) -> Result<Plan, PlanError> {
        let p = &scenario.params;
        let nbar = p.max_horizon;
        let t = p.sampling_period;
        let err = |message: String| Err(PlanError::Controls { message });
        if controls.len() != scenario.n_agents() {
            return err(format!(
                "{} agents' controls for a scenario with {} agents",
                controls.len(),
                scenario.n_agents()
            ));
        }
        if links.len() != nbar + 1 {
            return err(format!(
                "{} link lists, expected N̄ + 1 = {}",
                links.len(),
                nbar + 1
            ));
        }
        if target_visits.len() != scenario.targets.len() {
            return err(format!(
                "{} target visits for {} targets",
                target_visits.len(),
                scenario.targets.len()
            ));
        }
        let horizon = target_visits.iter().copied().max().unwrap_or(0);
        let mut objective = horizon as f64;
        let mut agents = Vec::with_capacity(controls.len());
        for (i, (agent, c)) in scenario.agents.iter().zip(controls).enumerate() {
            let label = scenario.agent_label(i);
            if c.accel.len() != nbar || c.heading_index.len() != nbar + 1 {
                return err(format!(
                    "{label}: {} accelerations and {} heading indices, expected N̄ = {nbar} and N̄ + 1 = {}",
                    c.accel.len(),
                    c.heading_index.len(),
                    nbar + 1
                ));
            }
            if let Some(k) = c.accel.iter().position(|a| !a.is_finite()) {
                return err(format!("{label}: non-finite acceleration at step {k}"));
            }
            if let Some(k) = c.heading_index.iter().position(|&g| g >= p.orientations) {
                return err(format!(
                    "{label}: heading index {} at step {k} is off the grid of {} orientations",
                    c.heading_index[k], p.orientations
                ));
            }
            let mut states = Vec::with_capacity(nbar + 1);
            let (mut r, mut xi) = (agent.position, 0.0_f64);
            for k in 0..=nbar {
                let g = c.heading_index[k];
                let psi = scenario.heading_angle(g);
                let (a, sigma, dpsi) = if k < nbar {
                    let a = c.accel[k];
                    let dpsi = wrap_angle(scenario.heading_angle(c.heading_index[k + 1]) - psi);
                    (a, xi * t + a * t * t / 2.0, dpsi)
                } else {
                    (0.0, 0.0, 0.0)
                };
                objective += p.gamma_accel * a.abs() + p.gamma_heading * dpsi.abs();
                states.push(AgentState {
                    step: k,
                    time: scenario.time_of_step(k),
                    position: [r.x, r.y],
                    heading_index: g,
                    heading: psi,
                    speed: xi,
                    accel: a,
                    displacement: sigma,
                    heading_increment: dpsi,
                });
                r.x += sigma * psi.cos();
                r.y += sigma * psi.sin();
                xi += a * t;
            }
            agents.push(AgentTrajectory {
                role: agent.role,
                states,
            });
        }
        Ok(Plan {
            scenario: scenario.name.clone(),
            sampling_period: t,
            horizon,
            max_horizon: nbar,
            objective,
            agents,
            links,
            target_visits,
        })
    }

    /// The plan as pretty JSON (non-finite numbers, which a valid plan never has, become `null`).
    pub fn to_json(&self) -> String {
        // Serialising plain data cannot fail for this type (serde_json writes NaN as null).
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// Parses a plan from JSON; `origin` names the source in errors.
    pub fn from_json(text: &str, origin: &str) -> Result<Plan, PlanError> {
        serde_json::from_str(text).map_err(|e| PlanError::Json {
            path: origin.to_string(),
            line: e.line(),
            column: e.column(),
            message: e.to_string(),
        })
    }

    /// Reads a plan JSON file; a file over [`crate::files::limits::PLAN`] is refused before it is
    /// read.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Plan, PlanError> {
        let path = path.as_ref();
        let text = crate::files::read_to_string_capped(path, crate::files::limits::PLAN).map_err(
            |source| PlanError::Io {
                path: path.display().to_string(),
                source,
            },
        )?;
        Plan::from_json(&text, &path.display().to_string())
    }

    /// Writes the plan as pretty JSON ([`Plan::to_json`]) to `path`, atomically
    /// ([`crate::files::write_atomic`]).
    pub fn write_json(&self, path: impl AsRef<Path>) -> Result<(), PlanError> {
        let path = path.as_ref();
        crate::files::write_atomic(path, self.to_json().as_bytes()).map_err(|source| {
            PlanError::Io {
                path: path.display().to_string(),
                source,
            }
        })
    }

    /// Writes the plan as CSV ([`Plan::to_csv`]) to `path`, atomically
    /// ([`crate::files::write_atomic`]).
    pub fn write_csv(&self, path: impl AsRef<Path>) -> Result<(), PlanError> {
        let path = path.as_ref();
        crate::files::write_atomic(path, self.to_csv().as_bytes()).map_err(|source| PlanError::Io {
            path: path.display().to_string(),
            source,
        })
    }

    /// The CSV header of [`Plan::to_csv`].
    pub const CSV_HEADER: &'static str = "agent,role,step,time,x,y,heading_index,heading_deg,speed,accel,displacement,heading_increment_deg,transmits_to";

    /// The plan as CSV, one header line then one row per agent and step (agent-major):
    /// `agent,role,step,time,x,y,heading_index,heading_deg,speed,accel,displacement,heading_increment_deg,transmits_to`,
    /// where `transmits_to` lists the receivers of the agent's links at that step, separated
    /// by `;`. Numbers are written in Rust's shortest round-trip form.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(Self::CSV_HEADER);
        out.push('\n');
        for (i, a) in self.agents.iter().enumerate() {
            for s in &a.states {
                let to: Vec<String> = self
                    .links_at(s.step)
                    .iter()
                    .filter(|l| l.from == i)
                    .map(|l| l.to.to_string())
                    .collect();
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    i,
                    a.role.as_str(),
                    s.step,
                    s.time,
                    s.position[0],
                    s.position[1],
                    s.heading_index,
                    s.heading.to_degrees(),
                    s.speed,
                    s.accel,
                    s.displacement,
                    s.heading_increment.to_degrees(),
                    to.join(";")
                );
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
[[targets]]
box = [1.8, 1.3, 2.2, 1.7]
"#;

    fn tiny_plan() -> (Scenario, Plan) {
        let s = Scenario::from_toml_str(TINY, "tiny.toml").unwrap();
        let controls = vec![
            AgentControls::idle(3, 0),
            AgentControls {
                accel: vec![0.0; 3],
                heading_index: vec![0, 1, 1, 0],
            },
            AgentControls {
                accel: vec![0.03, -0.03, 0.0],
                heading_index: vec![0; 4],
            },
        ];
        let chain = vec![Link::new(0, 1), Link::new(1, 2)];
        let plan = Plan::from_controls(&s, &controls, vec![chain; 4], vec![2]).unwrap();
        (s, plan)
    }

    #[test]
    fn wrap_angle_convention() {
        let deg = |d: f64| d.to_radians();
        assert!((wrap_angle(deg(0.0) - deg(330.0)) - deg(30.0)).abs() < 1e-12);
        assert!((wrap_angle(deg(330.0) - deg(0.0)) + deg(30.0)).abs() < 1e-12);
        assert!((wrap_angle(deg(720.0 + 90.0)) - deg(90.0)).abs() < 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert!(wrap_angle(f64::NAN).is_nan());
    }

    #[test]
    fn from_controls_integrates_the_dynamics() {
        let (s, plan) = tiny_plan();
        assert_eq!(plan.n_agents(), 3);
        assert_eq!(plan.horizon, 2);
        assert_eq!(plan.max_horizon, 3);
        let leader = &plan.agents[2];
        assert_eq!(leader.role, Role::Leader);
        // σ(0) = 0.03·16/2 = 0.24, ξ(1) = 0.12, σ(1) = 0.48 − 0.24 = 0.24, ξ(2) = 0.
        assert!((leader.states[0].displacement - 0.24).abs() < 1e-12);
        assert!((leader.states[1].speed - 0.12).abs() < 1e-12);
        assert!((leader.states[2].position[0] - 1.98).abs() < 1e-12);
        assert!(leader.states[2].speed.abs() < 1e-12);
        assert_eq!(leader.states[3].accel, 0.0);
        assert!((leader.states[3].time - 12.0).abs() < 1e-12);
        // The relay turns +30° and back: two increments of 30°.
        let relay = &plan.agents[1];
        assert!((relay.states[0].heading_increment - PI / 6.0).abs() < 1e-12);
        assert!((relay.states[2].heading_increment + PI / 6.0).abs() < 1e-12);
        assert_eq!(relay.states[1].heading_index, 1);
        let expected = 2.0 + 0.1 * 0.06 + 0.1 * (PI / 3.0);
        assert!((plan.objective - expected).abs() < 1e-12);
        assert_eq!(plan.scenario, s.name);
    }

    #[test]
    fn from_controls_rejects_bad_shapes() {
        let (s, _) = tiny_plan();
        let idle = AgentControls::idle(3, 0);
        let chain = vec![vec![Link::new(0, 1), Link::new(1, 2)]; 4];
        let e = Plan::from_controls(&s, &[idle.clone(), idle.clone()], chain.clone(), vec![0]);
        assert!(matches!(e, Err(PlanError::Controls { .. })));
        let short = AgentControls::idle(2, 0);
        let e = Plan::from_controls(
            &s,
            &[idle.clone(), short, idle.clone()],
            chain.clone(),
            vec![0],
        );
        assert!(e.unwrap_err().to_string().contains("relays[0]"));
        let mut off = idle.clone();
        off.heading_index[1] = 12;
        let e = Plan::from_controls(
            &s,
            &[idle.clone(), idle.clone(), off],
            chain.clone(),
            vec![0],
        );
        assert!(e.unwrap_err().to_string().contains("off the grid"));
        let mut nan = idle.clone();
        nan.accel[0] = f64::NAN;
        let e = Plan::from_controls(
            &s,
            &[nan, idle.clone(), idle.clone()],
            chain.clone(),
            vec![0],
        );
        assert!(e.unwrap_err().to_string().contains("non-finite"));
        let e = Plan::from_controls(
            &s,
            &[idle.clone(), idle.clone(), idle.clone()],
            chain,
            vec![],
        );
        assert!(e.is_err());
    }

    #[test]
    fn json_round_trip_is_identical() {
        let (_, plan) = tiny_plan();
        let text = plan.to_json();
        let back = Plan::from_json(&text, "plan.json").unwrap();
        assert_eq!(back, plan);
        // Awkward floats survive bit for bit.
        let mut odd = plan.clone();
        odd.objective = 0.1 + 0.2;
        odd.agents[2].states[1].position = [1.0 / 3.0, 2.0f64.sqrt()];
        odd.agents[2].states[1].speed = 1e-300;
        odd.agents[2].states[1].accel = -123456.789e-12;
        let back = Plan::from_json(&odd.to_json(), "odd.json").unwrap();
        assert_eq!(back, odd);
        assert_eq!(back.objective.to_bits(), odd.objective.to_bits());
        // Values that serde_json's default (not float_roundtrip) parser gets 1 ulp wrong, and
        // a sweep of solver-like numbers.
        let mut many = plan.clone();
        let mut values = vec![
            1.3980333333333335,
            1.2833783541886625,
            1.947700395895162e-169,
        ];
        values.extend((1..2000).map(|n| (n as f64 * 0.7391).sqrt() / 3.0 + 1e-7 * n as f64));
        for (n, chunk) in values.chunks(3).enumerate() {
            let st = &mut many.agents[n % 3].states[n % 4];
            st.position = [chunk[0], chunk.get(1).copied().unwrap_or(0.5)];
            st.speed = chunk.get(2).copied().unwrap_or(0.25);
            let back = Plan::from_json(&many.to_json(), "many.json").unwrap();
            assert_eq!(back, many, "values {chunk:?}");
        }
    }

    #[test]
    fn json_errors_name_the_origin() {
        let e = Plan::from_json("{\"scenario\": 3}", "bad.json").unwrap_err();
        let msg = e.to_string();
        assert!(msg.starts_with("bad.json:1:"), "{msg}");
        let e = Plan::from_file("/nonexistent/dir/plan.json").unwrap_err();
        assert!(matches!(e, PlanError::Io { .. }));
    }

    #[test]
    fn file_round_trip() {
        let (_, plan) = tiny_plan();
        let dir = std::env::temp_dir().join(format!("rccs-plan-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("plan.json");
        plan.write_json(&path).unwrap();
        assert_eq!(Plan::from_file(&path).unwrap(), plan);
        let csv = dir.join("plan.csv");
        plan.write_csv(&csv).unwrap();
        assert_eq!(std::fs::read_to_string(&csv).unwrap(), plan.to_csv());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn csv_has_header_and_one_row_per_agent_and_step() {
        let (_, plan) = tiny_plan();
        let csv = plan.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], Plan::CSV_HEADER);
        assert_eq!(lines.len(), 1 + plan.n_agents() * (plan.max_horizon + 1));
        let columns = Plan::CSV_HEADER.split(',').count();
        for l in &lines[1..] {
            assert_eq!(l.split(',').count(), columns, "{l}");
        }
        assert!(lines[1].starts_with("0,base,0,0,0.3,1.5,0,0,0,0,0,0,1"));
        // The relay transmits to the leader at every step; the leader to nobody.
        assert!(lines[1 + 4].ends_with(",2"));
        assert!(lines[1 + 8].ends_with(','));
        assert!(lines[1 + 8 + 2].starts_with("2,leader,2,8,1.98"));
        // The relay's heading at step 1 is 30° (index 1).
        let relay1: Vec<&str> = lines[1 + 4 + 1].split(',').collect();
        assert_eq!(relay1[6], "1");
        assert!((relay1[7].parse::<f64>().unwrap() - 30.0).abs() < 1e-9);
    }
}
