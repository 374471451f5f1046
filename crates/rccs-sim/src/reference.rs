//! The planned continuous trajectory of a plan: where each robot should be, how it should head and how fast it should drive at any time.
//!
//! Over step k (t ∈ [kT, (k+1)T), τ = t − kT) a robot drives along its heading ψ(k) with the
//! plan's speed ξ(k) + a(k)τ, so it is at r(k) + (ξ(k)τ + a(k)τ²/2)(cos ψ(k), sin ψ(k)): the
//! dynamics of the design, integrated exactly. After the last step (t ≥ N̄T) it stays at r(N̄)
//! with the heading ψ(N̄) and speed 0.

use rccs_model::geometry::Vec2;
use rccs_model::plan::Plan;

/// A pose of the planned trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePose {
    /// Planned position, m.
    pub position: Vec2,
    /// Commanded heading ψ(k), rad.
    pub heading: f64,
    /// Feed-forward speed ξ(k) + a(k)τ, m/s.
    pub speed: f64,
}

/// The planned trajectory of every agent of a plan (with finite states of equal length).
#[derive(Debug, Clone, Copy)]
pub struct Reference<'a> {
    plan: &'a Plan,
    period: f64,
    last: usize,
}

impl<'a> Reference<'a> {
    /// The reference of `plan` (its sampling period T, its N̄ = number of states − 1).
    pub fn new(plan: &'a Plan) -> Self {
        let last = plan
            .agents
            .iter()
            .map(|a| a.states.len())
            .min()
            .unwrap_or(1)
            .saturating_sub(1);
        Reference {
            plan,
            period: plan.sampling_period,
            last,
        }
    }

    /// The last step N̄.
    pub fn last_step(&self) -> usize {
        self.last
    }

    /// The step whose interval contains t: ⌊t/T⌋, clamped to 0..=N̄ (N̄ from N̄T on).
    pub fn step_at(&self, t: f64) -> usize {
        let k = (t / self.period + 1e-9).floor();
        if k <= 0.0 {
            0
        } else {
            (k as usize).min(self.last)
        }
    }

    /// Agent i's pose τ seconds into step k (τ clamped to [0, T]; at k = N̄, r(N̄) at rest).
    pub fn in_step(&self, i: usize, k: usize, tau: f64) -> ReferencePose {
        let states = &self.plan.agents[i].states;
        let k = k.min(self.last);
        let st = &states[k];
        let p = Vec2::new(st.position[0], st.position[1]);
        if k >= self.last {
            return ReferencePose {
                position: p,
                heading: st.heading,
                speed: 0.0,
            };
        }
        let tau = tau.clamp(0.0, self.period);
        let s = st.speed * tau + st.accel * tau * tau / 2.0;
        ReferencePose {
            position: p + Vec2::new(st.heading.cos(), st.heading.sin()) * s,
            heading: st.heading,
            speed: st.speed + st.accel * tau,
        }
    }

    /// Agent i's pose at time t.
    pub fn at(&self, i: usize, t: f64) -> ReferencePose {
        let k = self.step_at(t);
        self.in_step(i, k, t - k as f64 * self.period)
    }
}
