//! Mission-level checks: every target visited by the leader at a step ≤ N, and the objective recomputed from the states.

use super::{fmt_point, pos, Verifier, ViolationKind};
use crate::plan::wrap_angle;

impl Verifier<'_> {
    // -- targets --------------------------------------------------------------------------------

    pub(super) fn targets(&mut self) {
        let (scn, plan, tol) = (self.scn, self.plan, self.tol);
        let leader = self.leader();
        for (e, target) in scn.targets.iter().enumerate() {
            let miss = ViolationKind::TargetMissed { target: e };
            let Some(&v) = plan.target_visits.get(e) else {
                self.push(
                    miss,
                    Some(leader),
                    None,
                    f64::INFINITY,
                    format!("targets[{e}] has no visit step"),
                );
                continue;
            };
            if v > plan.horizon {
                self.push(
                    miss,
                    Some(leader),
                    Some(v),
                    (v - plan.horizon) as f64,
                    format!(
                        "targets[{e}] is visited at step {v}, after the horizon N = {}",
                        plan.horizon
                    ),
                );
            }
            if v > self.nbar {
                continue; // beyond the trajectories; already reported above or as a shape error
            }
            let Some(st) = self.state(leader, v) else {
                continue;
            };
            let dist = target.distance(pos(st));
            if dist > tol {
                self.push(miss, Some(leader), Some(v), dist, format!("targets[{e}]: at its visit step {v} the leader's centre {} is {dist:.4} m outside the target", fmt_point(pos(st))));
            }
        }
    }

    // -- objective ------------------------------------------------------------------------------

    pub(super) fn objective(&mut self) -> f64 {
        let p = &self.scn.params;
        let mut total = self.plan.horizon as f64;
        let mut complete = self.n_common == self.n_agents;
        for i in 0..self.n_common {
            for k in 0..self.nbar {
                match (self.state(i, k), self.state(i, k + 1)) {
                    (Some(a), Some(b)) => {
                        let inc = wrap_angle(b.heading - a.heading);
                        total += p.gamma_accel * a.accel.abs() + p.gamma_heading * inc.abs();
                    }
                    _ => complete = false,
                }
            }
        }
        if !complete {
            return f64::NAN;
        }
        let claimed = self.plan.objective;
        let diff = (claimed - total).abs();
        if claimed.is_finite() && diff > self.tol * total.abs().max(1.0) {
            self.push(ViolationKind::Objective, None, None, diff, format!("the plan claims objective {claimed}, recomputed N + Σ(γ_a|a| + γ_Δψ|Δψ̄|) = {total}"));
        }
        total
    }
}
