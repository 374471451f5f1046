//! The oversized-model guard: the size a scenario's model would have, estimated before it is built, and the limit it must stay under.
//!
//! Every family adds the same variables and rows at each step once the step's targets and links
//! can be reached, so the model grows affinely in the horizon N̄. [`FamilySet::estimate_size`]
//! builds the one-, two- and three-step models of the scenario (a small fraction of the full
//! model) and adds, for each further step, the larger of the second and third steps'
//! increments. It is exact where every later step adds the same rows (the paper mission,
//! `triangle`), and a slight underestimate where later steps add a few more (targets reached
//! only later): 1 789 rows for the 1 797 of `open_far_target` (−0.45 %), 452 264 for the
//! 452 576 of a 6-relay, 5-target, 8-obstacle mission at N̄ = 24 (−0.07 %). It is a guard
//! against models orders of magnitude too large, not a size prediction to the row.
//!
//! The one-step model itself grows with the square of the agents (every pair is a link
//! candidate) and with the obstacles: 300 relays make 13.5 million rows in one step, 5 000
//! obstacles 1 million. Above [`PREDICT_ABOVE`] relays or [`PREDICT_OBSTACLES_ABOVE`] obstacles,
//! [`FamilySet::predicted_size`] first predicts the model from the estimates of the scenario
//! cut to its first relays and obstacles (13.39 million rows predicted for the 13.52 million of
//! one step with 300 relays), so such a scenario is refused without building any large model.
//! [`FamilySet::formulate_within`] refuses a model whose estimate exceeds a [`ModelSizeLimit`]
//! before building it, with [`FormulationError::TooLarge`].
//!
//! ```
//! use rccs_model::formulation::{FamilySet, FormulationError, FormulationOptions, ModelSizeLimit};
//! use rccs_model::scenario::Scenario;
//! let families = FamilySet::builtin();
//! let options = FormulationOptions::default();
//! let mut s = Scenario::paper_4x3();
//! let estimate = families.estimate_size(&s, &options)?;
//! let built = families.formulate(&s, &options)?.statistics().total;
//! let error = (estimate.rows as f64 - built.rows as f64) / built.rows as f64;
//! assert!(error.abs() < 0.01, "{estimate} for {} rows", built.rows);
//! s.params.max_horizon = 5_000;
//! let err = families.formulate_within(&s, &options, &ModelSizeLimit::default()).unwrap_err();
//! assert!(matches!(err, FormulationError::TooLarge { .. }));
//! assert!(err.to_string().contains("params.max_horizon = 5000"));
//! # Ok::<(), FormulationError>(())
//! ```

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::{FamilySet, Formulation, FormulationError, FormulationOptions, InitialState};
use crate::ir::ModelStatistics;
use crate::scenario::Scenario;

/// The size of a model: rows, variables (all kinds) and constraint-matrix nonzeros.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelSize {
    /// Constraint rows.
    pub rows: u64,
    /// Variables (continuous, integer and binary).
    pub variables: u64,
    /// Nonzeros of the constraint matrix.
    pub nonzeros: u64,
}

impl ModelSize {
    /// An empty model.
    pub const ZERO: ModelSize = ModelSize {
        rows: 0,
        variables: 0,
        nonzeros: 0,
    };

    /// The size of a built model.
    pub fn of(statistics: &ModelStatistics) -> ModelSize {
        let t = &statistics.total;
        ModelSize {
            rows: t.rows as u64,
            variables: (t.continuous + t.integer + t.binary) as u64,
            nonzeros: t.nonzeros as u64,
        }
    }
}

impl fmt::Display for ModelSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} rows, {} variables, {} nonzeros",
            self.rows, self.variables, self.nonzeros
        )
    }
}

/// The largest model the guard lets [`FamilySet::formulate_within`] build (`--model-limit
/// ROWS,VARIABLES,NONZEROS` in `rccs plan`).
///
/// The default (2 000 000 rows, 1 000 000 variables, 20 000 000 nonzeros) passes every file of
/// `scenarios/` by a factor above 100 and a 6-relay, 5-target, 8-obstacle mission at N̄ = 24
/// (452 576 rows, 78 096 variables, 2 701 718 nonzeros) by more than 4; the paper mission at
/// N̄ = 500 with 10 relays is far above it.
///
/// ```
/// use rccs_model::formulation::ModelSizeLimit;
/// let l: ModelSizeLimit = "3000000,1500000,30000000".parse().unwrap();
/// assert_eq!(l.rows, 3_000_000);
/// assert_eq!(l.to_string(), "3000000,1500000,30000000");
/// assert!("10,20".parse::<ModelSizeLimit>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelSizeLimit {
    /// Most rows.
    pub rows: u64,
    /// Most variables.
    pub variables: u64,
    /// Most nonzeros.
    pub nonzeros: u64,
}

impl Default for ModelSizeLimit {
    fn default() -> Self {
        ModelSizeLimit {
            rows: 2_000_000,
            variables: 1_000_000,
            nonzeros: 20_000_000,
        }
    }
}

impl ModelSizeLimit {
    /// No limit (the guard never refuses).
    pub const NONE: ModelSizeLimit = ModelSizeLimit {
        rows: u64::MAX,
        variables: u64::MAX,
        nonzeros: u64::MAX,
    };

    /// The quantities of `size` above the limit, as `(name, size, limit)`.
    pub fn exceeded(&self, size: &ModelSize) -> Vec<(&'static str, u64, u64)> {
        [
            ("rows", size.rows, self.rows),
            ("variables", size.variables, self.variables),
            ("nonzeros", size.nonzeros, self.nonzeros),
        ]
        .into_iter()
        .filter(|&(_, s, l)| s > l)
        .collect()
    }
}

impl fmt::Display for ModelSizeLimit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{},{},{}", self.rows, self.variables, self.nonzeros)
    }
}

impl FromStr for ModelSizeLimit {
    type Err = String;
    /// `ROWS,VARIABLES,NONZEROS`, each a positive integer (`_` may group digits).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(format!(
                "expected ROWS,VARIABLES,NONZEROS (three positive integers), got '{s}'"
            ));
        }
        let mut v = [0u64; 3];
        for (slot, (p, name)) in
            v.iter_mut()
                .zip(parts.iter().zip(["rows", "variables", "nonzeros"]))
        {
            *slot = p
                .replace('_', "")
                .parse::<u64>()
                .ok()
                .filter(|&n| n > 0)
                .ok_or_else(|| {
                    format!("the limit on {name} must be a positive integer, got '{p}'")
                })?;
        }
        Ok(ModelSizeLimit {
            rows: v[0],
            variables: v[1],
            nonzeros: v[2],
        })
    }
}

/// Scenarios with more relays than this get their one-step size predicted before it is built
/// ([`FamilySet::formulate_within`]).
pub const PREDICT_ABOVE: usize = 12;
/// The relays of the sub-scenarios of the prediction.
const PROBE_RELAYS: [usize; 3] = [2, 4, 6];
/// Scenarios with more obstacles than this get their one-step size predicted before it is built.
pub const PREDICT_OBSTACLES_ABOVE: usize = 40;
/// The obstacles of the sub-scenarios of the prediction.
const PROBE_OBSTACLES: [usize; 2] = [8, 16];

/// The polynomial through the points `(xs[i], ys[i])` (distinct `xs`; Lagrange form) at `x`.
fn through(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    (0..xs.len())
        .map(|i| {
            let weight: f64 = (0..xs.len())
                .filter(|&j| j != i)
                .map(|j| (x - xs[j]) / (xs[i] - xs[j]))
                .product();
            ys[i] * weight
        })
        .sum()
}

/// `c + k·max(b − a, c − b)` per quantity, saturating (the models only grow with the horizon).
fn extrapolate(one: ModelSize, two: ModelSize, three: ModelSize, extra_steps: u64) -> ModelSize {
    let f = |a: u64, b: u64, c: u64| {
        let step = b.saturating_sub(a).max(c.saturating_sub(b));
        c.saturating_add(step.saturating_mul(extra_steps))
    };
    ModelSize {
        rows: f(one.rows, two.rows, three.rows),
        variables: f(one.variables, two.variables, three.variables),
        nonzeros: f(one.nonzeros, two.nonzeros, three.nonzeros),
    }
}

/// The message of [`FormulationError::TooLarge`]: what is too large, the limit, and the
/// scenario fields the size grows with.
pub(super) fn too_large_message(
    scenario: &Scenario,
    estimate: &ModelSize,
    about: &str,
    limit: &ModelSizeLimit,
) -> String {
    let over: Vec<String> = limit
        .exceeded(estimate)
        .iter()
        .map(|(name, s, l)| format!("{s} {name} (limit {l})"))
        .collect();
    format!(
        "the model would be too large to build: {about} {estimate}; over the limit: {}. It grows \
         with params.max_horizon = {} (linearly), the agents ({} relays) and obstacles ({}) (about \
         quadratically and linearly per step), params.orientations = {} and params.cone_sides = {}: \
         lower these, or raise the limit (--model-limit ROWS,VARIABLES,NONZEROS, now {limit})",
        over.join(", "),
        scenario.params.max_horizon,
        scenario.relay_indices().len(),
        scenario.obstacles.len(),
        scenario.params.orientations,
        scenario.params.cone_sides,
    )
}

impl FamilySet {
    /// The size the model of `scenario` would have, from its one-, two- and three-step models
    /// (see the [module documentation](self)); exact for N̄ ≤ 3.
    ///
    /// Errors are those of formulating the small models (options, initial data).
    pub fn estimate_size(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
    ) -> Result<ModelSize, FormulationError> {
        let one = self.size_at(scenario, options, 1)?;
        self.estimate_from(scenario, options, one)
    }

    /// The size of the `steps`-step model of `scenario`, built.
    fn size_at(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
        steps: usize,
    ) -> Result<ModelSize, FormulationError> {
        let mut small = scenario.clone();
        small.params.max_horizon = steps;
        Ok(ModelSize::of(
            &self.formulate(&small, options)?.statistics(),
        ))
    }

    /// The estimate of a sub-scenario of [`FamilySet::predicted_size`], from its one-, two- and
    /// three-step models built without the k = 0 checks.
    fn estimate_unchecked(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
    ) -> Result<ModelSize, FormulationError> {
        let n = scenario.params.max_horizon;
        let mut sizes = [ModelSize::ZERO; 3];
        for (steps, size) in (1..=n.min(3)).zip(sizes.iter_mut()) {
            let mut small = scenario.clone();
            small.params.max_horizon = steps;
            *size = ModelSize::of(
                &self
                    .build(&small, options, &InitialState::at_rest())?
                    .statistics(),
            );
        }
        Ok(match n {
            0 | 1 => sizes[0],
            2 => sizes[1],
            _ => extrapolate(sizes[0], sizes[1], sizes[2], (n as u64) - 3),
        })
    }

    /// The estimate, given the size of the one-step model: the three-step model plus, for each
    /// further step, the larger of the second and third steps' increments.
    fn estimate_from(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
        one: ModelSize,
    ) -> Result<ModelSize, FormulationError> {
        let n = scenario.params.max_horizon;
        if n <= 1 {
            return Ok(one);
        }
        let two = self.size_at(scenario, options, 2)?;
        if n == 2 {
            return Ok(two);
        }
        let three = self.size_at(scenario, options, 3)?;
        Ok(extrapolate(one, two, three, (n as u64).saturating_sub(3)))
    }

    /// The model's size predicted for a scenario with many relays or obstacles, from the
    /// estimates ([`FamilySet::estimate_size`], the small models built without the k = 0
    /// checks, which a cut chain may fail) of sub-scenarios: with more than [`PREDICT_ABOVE`] relays, the first 2, 4 and 6 relays and a
    /// quadratic in the number of agents through them (every pair of agents is a link
    /// candidate); with more than [`PREDICT_OBSTACLES_ABOVE`] obstacles, the first 8 and 16
    /// obstacles and a line in the number of obstacles (base, leader and targets unchanged).
    /// `None` when neither count is that large (the one- to three-step models are then cheap to
    /// build).
    pub fn predicted_size(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
    ) -> Result<Option<ModelSize>, FormulationError> {
        let relays = scenario.relay_indices().len();
        let obstacles = scenario.obstacles.len();
        let cut_relays = relays > PREDICT_ABOVE;
        let cut_obstacles = obstacles > PREDICT_OBSTACLES_ABOVE;
        if !cut_relays && !cut_obstacles {
            return Ok(None);
        }
        let relay_counts: Vec<usize> = match cut_relays {
            true => PROBE_RELAYS.to_vec(),
            false => vec![relays],
        };
        let obstacle_counts: Vec<usize> = match cut_obstacles {
            true => PROBE_OBSTACLES.to_vec(),
            false => vec![obstacles],
        };
        // sizes[r][o]: the estimate with relay_counts[r] relays, obstacle_counts[o] obstacles.
        let mut sizes = Vec::new();
        for &m in &relay_counts {
            let mut row = Vec::new();
            for &o in &obstacle_counts {
                let mut sub = scenario.clone();
                let leader = sub.agents[scenario.leader_index()];
                sub.agents.truncate(1 + m);
                sub.agents.push(leader);
                sub.obstacles.truncate(o);
                row.push(self.estimate_unchecked(&sub, options)?);
            }
            sizes.push(row);
        }
        let xs_obstacles: Vec<f64> = obstacle_counts.iter().map(|&o| o as f64).collect();
        let xs_agents: Vec<f64> = relay_counts.iter().map(|&m| (m + 2) as f64).collect();
        let predict = |get: fn(&ModelSize) -> u64| {
            let per_relay_count: Vec<f64> = sizes
                .iter()
                .map(|row| {
                    let ys: Vec<f64> = row.iter().map(|s| get(s) as f64).collect();
                    through(&xs_obstacles, &ys, obstacles as f64)
                })
                .collect();
            let y = through(&xs_agents, &per_relay_count, scenario.n_agents() as f64);
            // Never below the largest probe; `as` saturates (beyond u64::MAX to u64::MAX).
            let largest = sizes.iter().flatten().map(get).max().unwrap_or(0) as f64;
            y.max(largest) as u64
        };
        Ok(Some(ModelSize {
            rows: predict(|s| s.rows),
            variables: predict(|s| s.variables),
            nonzeros: predict(|s| s.nonzeros),
        }))
    }

    /// [`FamilySet::formulate`], after the size guard: a model whose [estimate]
    /// (FamilySet::estimate_size) exceeds `limit` is refused with [`FormulationError::TooLarge`]
    /// before it is built. The one-step model is checked against the limit before the larger
    /// probes are built; a model of at most three steps is checked as built (it is at most about
    /// three times the one-step model, which passed).
    pub fn formulate_within(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
        limit: &ModelSizeLimit,
    ) -> Result<Formulation, FormulationError> {
        if *limit == ModelSizeLimit::NONE {
            return self.formulate(scenario, options);
        }
        let refuse = |estimate: ModelSize, about: &str| FormulationError::TooLarge {
            message: too_large_message(scenario, &estimate, about, limit),
            estimate,
            limit: *limit,
        };
        // A scenario with many relays or obstacles is refused from the prediction before any
        // large model is built; then one whose one-step model is over the limit before the
        // larger ones are built (the model only grows with N̄).
        if let Some(predicted) = self.predicted_size(scenario, options)? {
            if !limit.exceeded(&predicted).is_empty() {
                return Err(refuse(
                    predicted,
                    "predicted from its first relays and obstacles, about",
                ));
            }
        }
        let one = self.size_at(scenario, options, 1)?;
        if scenario.params.max_horizon > 1 && !limit.exceeded(&one).is_empty() {
            return Err(refuse(one, "at least"));
        }
        if scenario.params.max_horizon <= 3 {
            let f = self.formulate(scenario, options)?;
            let size = ModelSize::of(&f.statistics());
            return match limit.exceeded(&size).is_empty() {
                true => Ok(f),
                false => Err(refuse(size, "exactly")),
            };
        }
        let estimate = self.estimate_from(scenario, options, one)?;
        if !limit.exceeded(&estimate).is_empty() {
            return Err(refuse(estimate, "about"));
        }
        self.formulate(scenario, options)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extrapolation_is_affine_and_saturates() {
        let s = |r, v, z| ModelSize {
            rows: r,
            variables: v,
            nonzeros: z,
        };
        // Rows: increments 15 then 16; variables 4 then 3; nonzeros 40 then 40.
        assert_eq!(
            extrapolate(s(10, 5, 30), s(25, 9, 70), s(41, 12, 110), 3),
            s(89, 24, 230)
        );
        assert_eq!(
            extrapolate(s(0, 0, 0), s(u64::MAX / 2, 1, 1), s(u64::MAX / 2, 2, 2), 10).rows,
            u64::MAX
        );
    }

    #[test]
    fn the_interpolating_polynomial_passes_through_its_points() {
        assert_eq!(through(&[3.0], &[7.0], 100.0), 7.0);
        assert_eq!(through(&[1.0, 3.0], &[10.0, 20.0], 7.0), 40.0);
        // y = x² + 1 through x = 4, 6, 8, at 302.
        let y = through(&[4.0, 6.0, 8.0], &[17.0, 37.0, 65.0], 302.0);
        assert!((y - 91_205.0).abs() < 1e-6, "{y}");
    }

    #[test]
    fn a_limit_names_what_it_exceeds() {
        let limit = ModelSizeLimit {
            rows: 10,
            variables: 100,
            nonzeros: 1000,
        };
        let size = ModelSize {
            rows: 11,
            variables: 100,
            nonzeros: 5000,
        };
        assert_eq!(
            limit.exceeded(&size),
            vec![("rows", 11, 10), ("nonzeros", 5000, 1000)]
        );
        assert!(ModelSizeLimit::NONE.exceeded(&size).is_empty());
    }

    #[test]
    fn limits_parse_and_refuse_bad_text() {
        assert_eq!(
            "1_000, 2000 ,3".parse::<ModelSizeLimit>(),
            Ok(ModelSizeLimit {
                rows: 1000,
                variables: 2000,
                nonzeros: 3
            })
        );
        for bad in ["", "1,2", "1,2,3,4", "0,1,1", "-1,2,3", "a,b,c", "1,2,1e9"] {
            assert!(bad.parse::<ModelSizeLimit>().is_err(), "{bad}");
        }
        let err = "1,x,3".parse::<ModelSizeLimit>().unwrap_err();
        assert!(err.contains("variables"), "{err}");
    }
}
