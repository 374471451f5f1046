//! Shape and initial-state checks: the plan fits the scenario (agents, steps, times, links, visits) and starts where the scenario says.

use super::{fmt_point, non_finite_fields, pos, Verifier, ViolationKind};
use crate::plan::wrap_angle;

impl Verifier<'_> {
    // -- shape --------------------------------------------------------------------------------

    pub(super) fn shape(&mut self) {
        let (scn, plan, tol, nbar) = (self.scn, self.plan, self.tol, self.nbar);
        let t = scn.params.sampling_period;
        let shape = ViolationKind::Shape;
        if self.cone.is_none() {
            self.push(
                shape,
                None,
                None,
                1.0,
                "the scenario's light-cone parameters are invalid: cone checks skipped".into(),
            );
        }
        if self.grown.is_none() {
            self.push(
                shape,
                None,
                None,
                1.0,
                format!(
                    "the scenario's body side s = {} m is invalid: obstacle checks skipped",
                    self.s
                ),
            );
        }
        if !(plan.sampling_period.is_finite() && (plan.sampling_period - t).abs() <= tol) {
            self.push(
                shape,
                None,
                None,
                (plan.sampling_period - t).abs(),
                format!(
                    "sampling period {} s, the scenario has T = {t} s",
                    plan.sampling_period
                ),
            );
        }
        if plan.max_horizon != nbar {
            self.push(
                shape,
                None,
                None,
                plan.max_horizon.abs_diff(nbar) as f64,
                format!(
                    "max_horizon {} but the scenario has N̄ = {nbar}",
                    plan.max_horizon
                ),
            );
        }
        if plan.horizon > nbar {
            self.push(
                shape,
                None,
                None,
                (plan.horizon - nbar) as f64,
                format!("horizon N = {} exceeds N̄ = {nbar}", plan.horizon),
            );
        }
        if plan.agents.len() != self.n_agents {
            self.push(
                shape,
                None,
                None,
                plan.agents.len().abs_diff(self.n_agents) as f64,
                format!(
                    "{} agents in the plan, {} in the scenario",
                    plan.agents.len(),
                    self.n_agents
                ),
            );
        }
        for i in 0..self.n_common {
            let traj = &plan.agents[i];
            let label = self.label(i);
            let role = scn.agents[i].role;
            if traj.role != role {
                self.push(
                    shape,
                    Some(i),
                    None,
                    1.0,
                    format!(
                        "{label} has role {} in the plan, {} in the scenario",
                        traj.role.as_str(),
                        role.as_str()
                    ),
                );
            }
            if traj.states.len() != nbar + 1 {
                self.push(
                    shape,
                    Some(i),
                    None,
                    traj.states.len().abs_diff(nbar + 1) as f64,
                    format!(
                        "{label} has {} states, expected N̄ + 1 = {}",
                        traj.states.len(),
                        nbar + 1
                    ),
                );
            }
            for (k, st) in traj.states.iter().enumerate().take(nbar + 1) {
                if st.step != k {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        st.step.abs_diff(k) as f64,
                        format!("{label}: state {k} says step {}", st.step),
                    );
                }
                let bad = non_finite_fields(st);
                if !bad.is_empty() {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        f64::NAN,
                        format!("{label}: non-finite {}", bad.join(", ")),
                    );
                    continue;
                }
                let dt = (st.time - scn.time_of_step(k)).abs();
                if dt > tol {
                    self.push(
                        shape,
                        Some(i),
                        Some(k),
                        dt,
                        format!(
                            "{label}: time {} s, expected kT = {} s",
                            st.time,
                            scn.time_of_step(k)
                        ),
                    );
                }
                if k == nbar {
                    let worst = st
                        .accel
                        .abs()
                        .max(st.displacement.abs())
                        .max(st.heading_increment.abs());
                    if worst > tol {
                        self.push(shape, Some(i), Some(k), worst, format!("{label}: the last step k = N̄ has inputs (accel {}, displacement {}, heading_increment {}); they must be 0", st.accel, st.displacement, st.heading_increment));
                    }
                }
            }
        }
        if plan.links.len() != nbar + 1 {
            self.push(
                shape,
                None,
                None,
                plan.links.len().abs_diff(nbar + 1) as f64,
                format!(
                    "{} link lists, expected N̄ + 1 = {}",
                    plan.links.len(),
                    nbar + 1
                ),
            );
        }
        let n_t = scn.targets.len();
        if plan.target_visits.len() != n_t {
            self.push(
                shape,
                None,
                None,
                plan.target_visits.len().abs_diff(n_t) as f64,
                format!(
                    "{} target visits for {n_t} targets",
                    plan.target_visits.len()
                ),
            );
        }
        let last_visit = plan
            .target_visits
            .iter()
            .take(n_t)
            .copied()
            .max()
            .unwrap_or(0);
        if plan.horizon != last_visit {
            self.push(
                shape,
                None,
                None,
                plan.horizon.abs_diff(last_visit) as f64,
                format!(
                    "horizon N = {} but the last target visit is at step {last_visit}",
                    plan.horizon
                ),
            );
        }
        if !plan.objective.is_finite() {
            self.push(
                shape,
                None,
                None,
                f64::NAN,
                format!("non-finite objective {}", plan.objective),
            );
        }
    }

    // -- initial state ------------------------------------------------------------------------

    pub(super) fn initial_state(&mut self) {
        let tol = self.tol;
        for i in 0..self.n_common {
            let Some(st) = self.state(i, 0) else { continue };
            let label = self.label(i);
            let a = self.scn.agents[i];
            let p0 = a.position;
            let err = (pos(st) - p0).norm();
            if err > tol {
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    err,
                    format!(
                        "{label} starts at {}, the scenario says {}",
                        fmt_point(pos(st)),
                        fmt_point(p0)
                    ),
                );
            }
            if st.heading_index != a.heading_index {
                let diff = wrap_angle(st.heading - self.scn.heading_angle(a.heading_index)).abs();
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    diff,
                    format!(
                        "{label} starts with heading index {}, the scenario says {}",
                        st.heading_index, a.heading_index
                    ),
                );
            }
            if st.speed.abs() > tol {
                self.push(
                    ViolationKind::InitialState,
                    Some(i),
                    Some(0),
                    st.speed.abs(),
                    format!(
                        "{label} starts with speed {} m/s; every robot starts at rest",
                        st.speed
                    ),
                );
            }
        }
    }
}
