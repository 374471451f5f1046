//! `rccs-sim`: closed-loop simulation of a plan by unicycles, the kinematic stand-in for the paper's Gazebo runs with Turtlebot3 robots.
//!
//! Every robot is a unicycle ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω ([`Unicycle`]). It tracks the
//! plan's continuous trajectory ([`Reference`]): the heading by a proportional controller
//! ω = K_p·wrap(ψ(k) − θ) saturated at the Turtlebot3's 2.84 rad/s (the paper's K_p = 6.5),
//! the speed by feed-forward of the plan's ξ(k) + a(k)τ. Integration is fixed-step RK4 (5 ms by
//! default), cut at every kT and kT + Δt. Optional disturbances (speed and turning-rate noise,
//! seeded) and Monte-Carlo series ([`SimOptions`]).
//!
//! [`simulate`] reports ([`SimReport`]) per robot the maximum and RMS tracking error against
//! the planned trajectory (the paper saw 0.078 m in Gazebo,
//! [`report::PAPER_MAX_TRACKING_ERROR_M`]), the collisions of the physical bodies and the
//! intrusions into the safety margin along the simulated paths, every planned link and the
//! chain base → leader over time (true circular cones, exact line of sight, no facing) with the
//! share of the time it holds and its state at every kT + Δt, and each heading step's measured
//! rotation time against the rotation delay Δt that the plan assumes.
//!
//! ```
//! use rccs_model::plan::{AgentControls, Link, Plan};
//! use rccs_model::scenario::Scenario;
//! use rccs_sim::{simulate, SimOptions};
//! let s = Scenario::paper_4x3();
//! let n = s.params.max_horizon;
//! let mut controls: Vec<_> = s.agents.iter().map(|a| AgentControls::idle(n, a.heading_index)).collect();
//! controls[3].heading_index[1..].fill(1); // the leader turns 30° at t = 4 s
//! let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
//! let plan = Plan::from_controls(&s, &controls, vec![chain; n + 1], vec![3, 5]).unwrap();
//! let report = simulate(&s, &plan, &SimOptions::default()).unwrap();
//! let turn = &report.first.rotations[0];
//! assert_eq!((turn.agent, turn.step), (3, 1));
//! assert!(turn.within_delay); // settles within Δt = 1 s
//! ```

#![warn(missing_docs)]

mod markdown;
mod monitor;
mod options;
pub mod reference;
pub mod report;
mod rng;
mod run;
mod unicycle;

pub use options::{Noise, SimOptions};
pub use reference::{Reference, ReferencePose};
pub use report::SimReport;
pub use run::{check_plan, simulate};
pub use unicycle::Unicycle;

/// Why a simulation cannot run: an invalid option or a plan of another scenario (each names the
/// field).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// An option out of range.
    #[error("invalid simulation option {field}: {reason}")]
    Option {
        /// The option (`kp`, `dt`, `noise.speed_std`, …).
        field: &'static str,
        /// What is wrong, with the value given.
        reason: String,
    },
    /// The plan does not fit the scenario.
    #[error("the plan does not fit the scenario: {field}: {reason}")]
    PlanMismatch {
        /// The plan's field (`scenario`, `agents`, `agents[2].states`, …).
        field: String,
        /// What is wrong.
        reason: String,
    },
}

#[cfg(test)]
mod tests;
