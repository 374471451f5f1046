//! Where a formulation starts: the speed of every agent at k = 0 ([`InitialState`]).
//!
//! A scenario's mission starts at rest, and [`formulate`](super::formulate) formulates it so. A
//! receding-horizon window (see [`window`](super::window)) is the same formulation over a few
//! steps from the state an earlier window committed: the robots' positions and headings are
//! those of a scenario moved to that state ([`window::moved_scenario`](super::window::moved_scenario)),
//! and their speeds, which a scenario cannot hold, come from an [`InitialState`] handed to
//! [`FamilySet::formulate_from`](super::FamilySet::formulate_from). The families read it through
//! [`Variables::initial_speed`](super::Variables::initial_speed) (`dynamics`: the fixed ξ(0) and
//! the decoded speeds; `targets`: the leader's reach, which prunes visit binaries) and
//! [`InitialCheck::initial`](super::InitialCheck::initial).

/// The speed ξ_i(0) of every agent at k = 0 (m/s); an agent without an entry is at rest.
///
/// ```
/// use rccs_model::formulation::InitialState;
/// assert!(InitialState::at_rest().is_at_rest());
/// let moving = InitialState::with_speeds(vec![0.0, 0.1, 0.22]);
/// assert_eq!(moving.speed(2), 0.22);
/// assert_eq!(moving.speed(7), 0.0);
/// assert!(!moving.is_at_rest());
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InitialState {
    speeds: Vec<f64>,
}

impl InitialState {
    /// Every agent at rest: a scenario's own start.
    pub fn at_rest() -> InitialState {
        InitialState::default()
    }

    /// Agent `i` starts with speed `speeds[i]` (agents beyond the list at rest).
    pub fn with_speeds(speeds: Vec<f64>) -> InitialState {
        InitialState { speeds }
    }

    /// The speed of agent `i` at k = 0.
    pub fn speed(&self, i: usize) -> f64 {
        self.speeds.get(i).copied().unwrap_or(0.0)
    }

    /// Whether every agent starts at rest.
    pub fn is_at_rest(&self) -> bool {
        self.speeds.iter().all(|&s| s == 0.0)
    }

    /// The speeds as given.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }
}
