//! The verifier's report: violation kinds, violations and the report with its queries and display.

use std::fmt;

use serde::Serialize;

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
    /// Between the samples: the padded body swept along the segment r(k) → r(k+1) (`step` k)
    /// runs deeper into an obstacle than at either end (the centre line enters the obstacle
    /// grown by the padded body), e.g. a step straight through a thin wall or across a corner.
    SweptObstacleCollision {
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// Between the samples: over step k (`step`), with both robots moving at the same time,
    /// the padded bodies of `agent` and `other` overlap more than at either end.
    SweptRobotCollision {
        /// Index of the other agent.
        other: usize,
    },
    /// At kT + Δt (`step` k), after the rotation window, with the headings ψ(k) and the
    /// positions reached by then: the receiver is outside the transmitter's true (unshrunk)
    /// sector. The paper shrinks the cones by d = ξ_max·Δt for the receiver's motion; the
    /// transmitter moves too.
    LinkOutOfConeAfterRotation {
        /// The receiver.
        to: usize,
    },
    /// At kT + Δt (`step` k): the line of sight between the moved centres crosses an obstacle.
    LinkBlockedAfterRotation {
        /// The receiver.
        to: usize,
        /// Index of the obstacle.
        obstacle: usize,
    },
    /// At kT + Δt (`step` k): a relay receiver has the moved transmitter inside its own cone.
    LinkFacingAfterRotation {
        /// The receiver.
        to: usize,
    },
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
            ViolationKind::SweptObstacleCollision { .. } => "swept_obstacle_collision",
            ViolationKind::SweptRobotCollision { .. } => "swept_robot_collision",
            ViolationKind::LinkOutOfConeAfterRotation { .. } => "link_out_of_cone_after_rotation",
            ViolationKind::LinkBlockedAfterRotation { .. } => "link_blocked_after_rotation",
            ViolationKind::LinkFacingAfterRotation { .. } => "link_facing_after_rotation",
        }
    }

    /// Whether the kind is one of the continuous-time checks (between the samples or at
    /// kT + Δt), which [`super::VerifyOptions::continuous`] switches.
    pub fn is_continuous(&self) -> bool {
        matches!(
            self,
            ViolationKind::SweptObstacleCollision { .. }
                | ViolationKind::SweptRobotCollision { .. }
                | ViolationKind::LinkOutOfConeAfterRotation { .. }
                | ViolationKind::LinkBlockedAfterRotation { .. }
                | ViolationKind::LinkFacingAfterRotation { .. }
        )
    }
}

impl fmt::Display for ViolationKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.name();
        match *self {
            ViolationKind::ObstacleCollision { obstacle }
            | ViolationKind::SweptObstacleCollision { obstacle } => {
                write!(f, "{name}(obstacle {obstacle})")
            }
            ViolationKind::RobotCollision { other }
            | ViolationKind::SweptRobotCollision { other } => write!(f, "{name}(other {other})"),
            ViolationKind::LinkOutOfCone { to }
            | ViolationKind::LinkFacing { to }
            | ViolationKind::InvalidLink { to }
            | ViolationKind::LinkOutOfConeAfterRotation { to }
            | ViolationKind::LinkFacingAfterRotation { to } => write!(f, "{name}(to {to})"),
            ViolationKind::LinkBlocked { to, obstacle }
            | ViolationKind::LinkBlockedAfterRotation { to, obstacle } => {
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
    /// The step k concerned, if any: the sample instant kT, the segment k → k+1 for the swept
    /// kinds, the instant kT + Δt for the kinds after rotation.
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

/// The outcome of [`verify_plan`](super::verify_plan).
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
