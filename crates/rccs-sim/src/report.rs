//! What a simulation reports: tracking errors per robot, collisions and margin intrusions, each planned link and the chain over time, each heading step's rotation time, the recorded trace, and the Monte-Carlo summary.

use serde::Serialize;

use crate::SimOptions;

/// The paper's maximum tracking error in its Gazebo validation (Turtlebot3, K_p = 6.5), m.
pub const PAPER_MAX_TRACKING_ERROR_M: f64 = 0.078;

/// Tracking of one agent against the planned continuous trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotTracking {
    /// Agent index (0 = base).
    pub agent: usize,
    /// Scenario label (`base`, `relays[r]`, `leader`).
    pub label: String,
    /// Largest distance between the simulated and the planned position, m.
    pub max_error_m: f64,
    /// When it occurred, s.
    pub max_error_time_s: f64,
    /// Root mean square of that distance over the run (time-weighted), m.
    pub rms_error_m: f64,
}

/// What a body overlaps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case", tag = "with")]
pub enum Contact {
    /// An obstacle (index into the scenario's obstacles).
    Obstacle {
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// Another robot.
    Robot {
        /// Index of the other agent.
        other: usize,
    },
    /// The edge of the operation area.
    Region,
}

/// One interval during which a body overlapped something.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactEvent {
    /// The agent (the first of a pair).
    pub agent: usize,
    /// What it overlapped.
    pub contact: Contact,
    /// Start of the overlap, s.
    pub start_s: f64,
    /// End of the overlap (the last instant it was seen), s.
    pub end_s: f64,
    /// Deepest overlap, m.
    pub max_depth_m: f64,
    /// When the deepest overlap occurred, s.
    pub max_depth_time_s: f64,
}

/// One planned link of one step, as it held in the simulation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinkRecord {
    /// The step k (the link is planned for [kT, (k+1)T); for k = N̄ until the end of the run).
    pub step: usize,
    /// Transmitter.
    pub from: usize,
    /// Receiver.
    pub to: usize,
    /// Share of the step's time during which the link held (true sector, clear line of sight,
    /// no facing).
    pub fraction_held: f64,
    /// Whether it held at kT + Δt, the paper's claim.
    pub holds_at_kt_plus_dt: bool,
    /// Why it failed at kT + Δt (`out_of_cone`, `blocked by obstacles[c]`, `facing`), if it did.
    pub failure_at_kt_plus_dt: Option<String>,
}

/// The chain base → leader over the planned links that hold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChainRecord {
    /// Share of the run's time during which a directed path base → leader held.
    pub fraction_held: f64,
    /// The same share outside the rotation windows [kT, kT + Δt).
    pub fraction_held_outside_rotation: f64,
    /// Per step k, whether the chain held at kT + Δt.
    pub at_kt_plus_dt: Vec<bool>,
    /// Whether it held at every kT + Δt.
    pub held_at_every_kt_plus_dt: bool,
    /// Intervals [start, end] (s) during which it did not hold.
    pub broken: Vec<[f64; 2]>,
}

/// One heading step ψ(k−1) → ψ(k) of one robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RotationRecord {
    /// Agent index.
    pub agent: usize,
    /// The step k whose heading is commanded at kT.
    pub step: usize,
    /// Commanded turn wrap(ψ(k) − ψ(k−1)), degrees.
    pub turn_deg: f64,
    /// Time from kT until |wrap(ψ(k) − θ)| first fell to the settle tolerance, s (`None`: not
    /// within the step).
    pub rotation_time_s: Option<f64>,
    /// Whether it settled within the rotation delay Δt of the scenario.
    pub within_delay: bool,
    /// Heading error at kT + Δt, degrees.
    pub error_at_delay_deg: f64,
}

/// The recorded trace of a run (every `record_interval`, plus every kT and kT + Δt).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    /// Times, s.
    pub time_s: Vec<f64>,
    /// Simulated positions `[agent][sample] = [x, y]`.
    pub position: Vec<Vec<[f64; 2]>>,
    /// Simulated headings `[agent][sample]`, rad.
    pub heading: Vec<Vec<f64>>,
    /// Planned positions `[agent][sample]`.
    pub planned: Vec<Vec<[f64; 2]>>,
    /// Tracking errors `[agent][sample]`, m.
    pub error_m: Vec<Vec<f64>>,
    /// The distinct planned links `(from, to)`, in the order of `link_state`.
    pub links: Vec<(usize, usize)>,
    /// `[link][sample]`: `None` when the link is not planned for that time's step, else whether
    /// it held.
    pub link_state: Vec<Vec<Option<bool>>>,
    /// `[sample]`: whether the chain held.
    pub chain: Vec<bool>,
}

/// Everything measured in one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunReport {
    /// The run's seed.
    pub seed: u64,
    /// Simulated time, s ((N̄ + 1)·T: the plan, then one period at rest).
    pub duration_s: f64,
    /// Integration steps taken.
    pub steps: usize,
    /// Per agent.
    pub robots: Vec<RobotTracking>,
    /// Largest tracking error over the agents, m.
    pub max_error_m: f64,
    /// Overlaps of the robots' physical bodies (the square of side `robot_size`) with the bare
    /// obstacles, each other and the area's edge.
    pub collisions: Vec<ContactEvent>,
    /// Overlaps of the padded bodies (side `robot_size + 2ε`) with the same: how much of the
    /// safety margin the tracking used.
    pub margin_intrusions: Vec<ContactEvent>,
    /// Every planned link of every step.
    pub links: Vec<LinkRecord>,
    /// The chain over time.
    pub chain: ChainRecord,
    /// Every heading step of every robot.
    pub rotations: Vec<RotationRecord>,
    /// The longest measured rotation time, s (`None` without heading steps, or if one never
    /// settled).
    pub max_rotation_time_s: Option<f64>,
    /// The recorded trace (only for the first run of a Monte-Carlo series).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trace: Option<Trace>,
}

/// One run of a Monte-Carlo series, in short.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// The run's seed.
    pub seed: u64,
    /// Largest tracking error, m.
    pub max_error_m: f64,
    /// Collisions of the physical bodies.
    pub collisions: usize,
    /// Intrusions into the safety margin.
    pub margin_intrusions: usize,
    /// Share of the time the chain held.
    pub chain_fraction_held: f64,
    /// Whether the chain held at every kT + Δt.
    pub chain_held_at_every_kt_plus_dt: bool,
    /// Longest rotation time, s.
    pub max_rotation_time_s: Option<f64>,
}

/// Statistics of one figure over the runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stats {
    /// Smallest value.
    pub min: f64,
    /// Mean.
    pub mean: f64,
    /// Median (linear interpolation).
    pub median: f64,
    /// 95th percentile (linear interpolation).
    pub p95: f64,
    /// Largest value.
    pub max: f64,
}

impl Stats {
    /// Statistics of a non-empty list (NaN everywhere for an empty one).
    pub fn of(values: &[f64]) -> Stats {
        let mut v: Vec<f64> = values.to_vec();
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            return Stats {
                min: f64::NAN,
                mean: f64::NAN,
                median: f64::NAN,
                p95: f64::NAN,
                max: f64::NAN,
            };
        }
        let q = |p: f64| {
            let x = p * (v.len() - 1) as f64;
            let (lo, hi) = (x.floor() as usize, x.ceil() as usize);
            v[lo] + (v[hi] - v[lo]) * (x - lo as f64)
        };
        Stats {
            min: v[0],
            mean: v.iter().sum::<f64>() / v.len() as f64,
            median: q(0.5),
            p95: q(0.95),
            max: v[v.len() - 1],
        }
    }
}

/// The Monte-Carlo summary (more than one run).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarlo {
    /// Every run.
    pub runs: Vec<RunSummary>,
    /// Largest tracking error per run, m.
    pub max_error_m: Stats,
    /// Share of the time the chain held, per run.
    pub chain_fraction_held: Stats,
    /// Runs with at least one collision of the physical bodies.
    pub runs_with_collisions: usize,
    /// Runs whose chain held at every kT + Δt.
    pub runs_chain_held_at_every_kt_plus_dt: usize,
}

/// The report of [`crate::simulate`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimReport {
    /// The scenario's name.
    pub scenario: String,
    /// The options used.
    pub options: SimOptions,
    /// The scenario's rotation delay Δt, s.
    pub rotation_delay_s: f64,
    /// The paper's maximum tracking error (Gazebo), for comparison, m.
    pub paper_max_tracking_error_m: f64,
    /// The first run, with its trace.
    pub first: RunReport,
    /// With more than one run: every run in short and the statistics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub monte_carlo: Option<MonteCarlo>,
}

impl SimReport {
    /// The report as pretty JSON (NaN, which only appears for a figure that does not exist,
    /// becomes `null`).
    pub fn to_json(&self) -> String {
        // Plain data: serialising cannot fail for these types.
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }
}
