//! Simulation options (controller, integrator, disturbances, Monte-Carlo runs) and their validation, each error naming its field.

use serde::{Deserialize, Serialize};

use crate::SimError;

/// Disturbances, redrawn every [`Noise::hold`] seconds and held in between (zero-order hold).
///
/// Each robot's commanded speed gets an added N(0, `speed_std`²) error and its turning rate an
/// added N(0, `turn_rate_std`²) error (wheel slip, uneven floor); the static base gets neither.
/// Holding each draw for a fixed time keeps the disturbance independent of the integration step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Noise {
    /// Standard deviation of the speed error, m/s (default 0).
    pub speed_std: f64,
    /// Standard deviation of the turning-rate error, rad/s (default 0).
    pub turn_rate_std: f64,
    /// How long each draw is held, s (default 0.1).
    pub hold: f64,
}

impl Default for Noise {
    fn default() -> Self {
        Noise {
            speed_std: 0.0,
            turn_rate_std: 0.0,
            hold: 0.1,
        }
    }
}

impl Noise {
    /// Whether any disturbance is on.
    pub fn is_active(&self) -> bool {
        self.speed_std > 0.0 || self.turn_rate_std > 0.0
    }
}

/// Options of [`crate::simulate`]. The defaults are the paper's Gazebo setup: K_p = 6.5, the
/// Turtlebot3's 2.84 rad/s, no disturbance, one run.
///
/// ```
/// use rccs_sim::SimOptions;
/// let o = SimOptions { kp: 4.0, ..SimOptions::default() };
/// assert!(o.validate().is_ok());
/// let bad = SimOptions { dt: 0.0, ..SimOptions::default() };
/// assert!(bad.validate().unwrap_err().to_string().contains("dt"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimOptions {
    /// Proportional gain of the heading controller ω = K_p·wrap(ψ_ref − θ), 1/s (default 6.5).
    pub kp: f64,
    /// Saturation of the commanded turning rate, rad/s (default 2.84, the Turtlebot3 Burger's).
    pub max_turn_rate: f64,
    /// Integration step of the fixed-step RK4, s (default 0.005). Steps are cut at every
    /// sample instant kT and at every kT + Δt, so those instants are hit exactly.
    pub dt: f64,
    /// Disturbances (default none).
    pub noise: Noise,
    /// Seed of the disturbances; run r of a Monte-Carlo series uses `seed + r`.
    pub seed: u64,
    /// Number of runs (default 1); with more than one, the report adds the Monte-Carlo summary.
    pub runs: usize,
    /// A heading step has settled when |wrap(ψ_ref − θ)| is at most this, rad (default 1°).
    pub settle_tolerance: f64,
    /// Interval of the recorded trace (figures, `trace` in the report), s (default 0.05).
    pub record_interval: f64,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            kp: 6.5,
            max_turn_rate: 2.84,
            dt: 0.005,
            noise: Noise::default(),
            seed: 0,
            runs: 1,
            settle_tolerance: 1f64.to_radians(),
            record_interval: 0.05,
        }
    }
}

fn positive(field: &'static str, v: f64) -> Result<(), SimError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SimError::Option {
            field,
            reason: format!("must be a finite number > 0, got {v}"),
        })
    }
}

fn non_negative(field: &'static str, v: f64) -> Result<(), SimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(SimError::Option {
            field,
            reason: format!("must be a finite number >= 0, got {v}"),
        })
    }
}

impl SimOptions {
    /// Checks every field; the error names the first bad one (`kp`, `max_turn_rate`, `dt`,
    /// `noise.speed_std`, `noise.turn_rate_std`, `noise.hold`, `runs`, `settle_tolerance`,
    /// `record_interval`).
    pub fn validate(&self) -> Result<(), SimError> {
        positive("kp", self.kp)?;
        positive("max_turn_rate", self.max_turn_rate)?;
        positive("dt", self.dt)?;
        non_negative("noise.speed_std", self.noise.speed_std)?;
        non_negative("noise.turn_rate_std", self.noise.turn_rate_std)?;
        positive("noise.hold", self.noise.hold)?;
        if self.runs == 0 {
            return Err(SimError::Option {
                field: "runs",
                reason: "must be at least 1".to_string(),
            });
        }
        positive("settle_tolerance", self.settle_tolerance)?;
        positive("record_interval", self.record_interval)?;
        Ok(())
    }
}
