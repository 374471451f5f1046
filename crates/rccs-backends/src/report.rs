//! The outcome of a solve: status inside the report, incumbent/bound trace, and the gap convention.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How a solve ended. Infeasibility and limits are statuses, never errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    /// A solution proven optimal within the requested relative gap.
    Optimal,
    /// Stopped at a limit (time, nodes) with a solution whose optimality is not proven.
    Feasible,
    /// The model has no feasible point.
    Infeasible,
    /// The objective is unbounded (or the model is infeasible-or-unbounded and the solver could not tell).
    Unbounded,
    /// Stopped at a limit without any solution.
    NoSolution,
}

impl SolveStatus {
    /// The snake_case name used in reports (`optimal`, `feasible`, `infeasible`, `unbounded`, `no_solution`).
    pub fn as_str(self) -> &'static str {
        match self {
            SolveStatus::Optimal => "optimal",
            SolveStatus::Feasible => "feasible",
            SolveStatus::Infeasible => "infeasible",
            SolveStatus::Unbounded => "unbounded",
            SolveStatus::NoSolution => "no_solution",
        }
    }

    /// True for the statuses that come with a solution vector.
    pub fn has_solution(self) -> bool {
        matches!(self, SolveStatus::Optimal | SolveStatus::Feasible)
    }
}

impl fmt::Display for SolveStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for SolveStatus {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "optimal" => Ok(SolveStatus::Optimal),
            "feasible" => Ok(SolveStatus::Feasible),
            "infeasible" => Ok(SolveStatus::Infeasible),
            "unbounded" => Ok(SolveStatus::Unbounded),
            "no_solution" => Ok(SolveStatus::NoSolution),
            other => Err(format!(
                "unknown status '{other}' (expected optimal, feasible, infeasible, unbounded or no_solution)"
            )),
        }
    }
}

/// One point of the incumbent/bound trace.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TracePoint {
    /// Seconds since the solve started.
    pub time_s: f64,
    /// Best objective known at that time, if any.
    pub incumbent: Option<f64>,
    /// Best dual bound known at that time, if the backend reports one.
    pub bound: Option<f64>,
}

/// Everything a backend reports about one solve. Figures a backend cannot give are `None`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolveReport {
    /// Backend name (`highs`, `cbc`, `good_lp/microlp`, ...).
    pub backend: String,
    /// How the solve ended.
    pub status: SolveStatus,
    /// The best solution found, one value per model variable (with `optimal` and `feasible`).
    pub x: Option<Vec<f64>>,
    /// Objective of `x` in the model's own sense, constant included.
    pub objective: Option<f64>,
    /// Best proven dual bound (a lower bound when minimising, an upper bound when maximising).
    pub bound: Option<f64>,
    /// Relative gap `|objective - bound| / |objective|` (see [`relative_gap`]).
    pub gap: Option<f64>,
    /// Branch-and-bound nodes explored.
    pub nodes: Option<u64>,
    /// Wall-clock seconds of the solve.
    pub time_s: f64,
    /// Seconds until the first incumbent was known.
    pub time_to_first_s: Option<f64>,
    /// Incumbent and bound over time (first point at the start, last at the end).
    pub trace: Vec<TracePoint>,
}

/// The gap convention of every backend: `|objective - bound| / |objective|`.
///
/// It is `0` when both are equal (also at `0`), `+inf` when the objective is `0` and the bound is not,
/// and `None` when either figure is missing or not finite.
///
/// ```
/// use rccs_backends::relative_gap;
/// assert_eq!(relative_gap(Some(10.0), Some(9.0)), Some(0.1));
/// assert_eq!(relative_gap(Some(0.0), Some(0.0)), Some(0.0));
/// assert_eq!(relative_gap(Some(5.0), None), None);
/// ```
pub fn relative_gap(objective: Option<f64>, bound: Option<f64>) -> Option<f64> {
    let (o, b) = (objective?, bound?);
    if !o.is_finite() || !b.is_finite() {
        return None;
    }
    let diff = (o - b).abs();
    if diff == 0.0 {
        Some(0.0)
    } else if o == 0.0 {
        Some(f64::INFINITY)
    } else {
        Some(diff / o.abs())
    }
}
