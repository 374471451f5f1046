//! Solution vector ↔ plan: decoding a MILP solution into a [`Plan`], encoding a plan into a solution
//! vector, and the check that the k = 0 data is representable by the chosen encodings.

use super::chain::candidate_links;
use super::los::separating_directions;
use super::{ChainMode, Formulation, FormulationError, FormulationOptions, LosEncoding};
use crate::geometry::{ConvexPolygon, Vec2};
use crate::ir::{VarId, VarKind};
use crate::plan::{AgentState, AgentTrajectory, Link, Plan};
use crate::scenario::Scenario;
use std::collections::HashSet;
use std::f64::consts::PI;

/// Why a plan could not be encoded as a solution vector of a formulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EncodeError {
    /// The plan's shape does not match the formulation (agents, steps, targets).
    #[error("plan does not fit the formulation: {0}")]
    Shape(String),
    /// The plan uses a link the formulation has no variable for (e.g. a non-chain link in fixed mode).
    #[error("step {step}: link {from} -> {to} is not a candidate link of this formulation")]
    UnknownLink {
        /// Step.
        step: usize,
        /// Transmitter.
        from: usize,
        /// Receiver.
        to: usize,
    },
    /// The encoded vector violates a row: the plan is infeasible for this encoding (for instance a link
    /// the exact geometry accepts but a conservative LOS encoding cannot represent).
    #[error("the plan violates row '{row}' by {amount:.3e}")]
    RowViolated {
        /// Row name.
        row: String,
        /// Violation.
        amount: f64,
    },
}

use crate::plan::wrap_angle;

impl Formulation {
    /// Decodes a solution vector into a [`Plan`].
    ///
    /// The discrete decisions (headings, links, visits) are read by rounding the binaries; the
    /// accelerations are taken from `x` (clamped to their bounds) and the speeds, displacements and
    /// positions are rebuilt from them with the exact dynamics, so the plan obeys the dynamics to
    /// floating-point precision rather than to the solver's tolerances. The objective is recomputed from
    /// the plan.
    pub fn decode(&self, scenario: &Scenario, x: &[f64]) -> Plan {
        let v = &self.vars;
        let p = &scenario.params;
        let t = p.sampling_period;
        let n = v.steps;
        let val = |id: VarId| x.get(id.0).copied().unwrap_or(0.0);
        let mut agents = Vec::with_capacity(v.n_agents);
        let mut effort = 0.0;
        for (i, agent) in scenario.agents.iter().enumerate() {
            let headings: Vec<usize> = (0..=n)
                .map(|k| {
                    v.heading[i][k]
                        .iter()
                        .enumerate()
                        .max_by(|a, b| val(*a.1).total_cmp(&val(*b.1)))
                        .map_or(agent.heading_index, |(g, _)| g)
                })
                .collect();
            let mut pos = agent.position;
            let mut speed = 0.0;
            let mut states = Vec::with_capacity(n + 1);
            for k in 0..=n {
                let heading = scenario.heading_angle(headings[k]);
                let (accel, disp, dpsi) = if k < n {
                    let a = if i == scenario.base_index() {
                        0.0
                    } else {
                        val(v.accel[i][k]).clamp(p.accel_min, p.accel_max)
                    };
                    let d = wrap_angle(
                        scenario.heading_angle(headings[k + 1])
                            - scenario.heading_angle(headings[k]),
                    );
                    (a, speed * t + a * t * t / 2.0, d)
                } else {
                    (0.0, 0.0, 0.0)
                };
                states.push(AgentState {
                    step: k,
                    time: scenario.time_of_step(k),
                    position: [pos.x, pos.y],
                    heading_index: headings[k],
                    heading,
                    speed,
                    accel,
                    displacement: disp,
                    heading_increment: dpsi,
                });
                if k < n {
                    effort += p.gamma_accel * accel.abs() + p.gamma_heading * dpsi.abs();
                    pos += Vec2::new(heading.cos(), heading.sin()) * disp;
                    speed += accel * t;
                }
            }
            agents.push(AgentTrajectory {
                role: agent.role,
                states,
            });
        }
        let links: Vec<Vec<Link>> = (0..=n)
            .map(|k| {
                v.link
                    .iter()
                    .filter(|(_, vs)| val(vs[k]) > 0.5)
                    .map(|(&(from, to), _)| Link { from, to })
                    .collect()
            })
            .collect();
        let target_visits: Vec<usize> = v
            .target
            .iter()
            .map(|cols| {
                cols.iter()
                    .enumerate()
                    .filter_map(|(k, c)| c.map(|id| (k, val(id))))
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .map_or(n, |(k, _)| k)
            })
            .collect();
        let horizon = target_visits.iter().copied().max().unwrap_or(0);
        Plan {
            scenario: scenario.name.clone(),
            sampling_period: t,
            horizon,
            max_horizon: n,
            objective: horizon as f64 + effort,
            agents,
            links,
            target_visits,
        }
    }

    /// Encodes a plan as a full solution vector of this formulation.
    ///
    /// Shared variables are set from the plan; auxiliary binaries of every family (LOS directions,
    /// facing sides, collision faces, …) are set to 1 exactly where all their indicator rows hold, so a
    /// plan the encodings can represent yields a feasible vector. Returns the first violated row
    /// otherwise. Useful for MIP starts built by heuristics and for tests.
    pub fn encode(&self, plan: &Plan) -> Result<Vec<f64>, EncodeError> {
        let x = self.assign(plan)?;
        let model = &self.model;
        for (j, var) in model.vars().iter().enumerate() {
            let viol = (var.lower - x[j]).max(x[j] - var.upper);
            if viol > 1e-7 * (1.0 + x[j].abs()) {
                return Err(EncodeError::RowViolated {
                    row: format!("bounds of '{}'", var.name),
                    amount: viol,
                });
            }
        }
        let activities = model.row_activities(&x);
        let mut worst: Option<(usize, f64)> = None;
        for (r, row) in model.rows().iter().enumerate() {
            let a = activities[r];
            let viol = (row.lower - a).max(a - row.upper);
            let tol = 1e-7 * (1.0 + row.lower.abs().min(row.upper.abs()).min(1e6));
            if viol > tol && worst.is_none_or(|w| viol > w.1) {
                worst = Some((r, viol));
            }
        }
        if let Some((r, amount)) = worst {
            return Err(EncodeError::RowViolated {
                row: model.rows()[r].name.clone(),
                amount,
            });
        }
        Ok(x)
    }

    /// Writes a plan into a full solution vector like [`Formulation::encode`], without checking
    /// feasibility: the vector of an invalid plan violates the rows that encode what is wrong with it
    /// (see [`crate::ir::check::check_solution`]). Only a shape mismatch is an error.
    pub fn assign(&self, plan: &Plan) -> Result<Vec<f64>, EncodeError> {
        let v = &self.vars;
        let model = &self.model;
        let n = v.steps;
        if plan.agents.len() != v.n_agents
            || plan.agents.iter().any(|a| a.states.len() != n + 1)
            || plan.links.len() != n + 1
            || plan.target_visits.len() != v.target.len()
        {
            return Err(EncodeError::Shape(format!(
                "expected {} agents with {} states, {} link steps and {} targets",
                v.n_agents,
                n + 1,
                n + 1,
                v.target.len()
            )));
        }
        let mut x: Vec<f64> = model
            .vars()
            .iter()
            .map(|var| 0.0f64.clamp(var.lower, var.upper))
            .collect();
        let mut shared: HashSet<usize> = HashSet::new();
        let mut set = |x: &mut Vec<f64>, id: VarId, value: f64| {
            x[id.0] = value;
            shared.insert(id.0);
        };
        for (i, a) in plan.agents.iter().enumerate() {
            for (k, s) in a.states.iter().enumerate() {
                set(&mut x, v.rx[i][k], s.position[0]);
                set(&mut x, v.ry[i][k], s.position[1]);
                set(&mut x, v.speed[i][k], s.speed);
                for (g, &h) in v.heading[i][k].iter().enumerate() {
                    set(&mut x, h, if g == s.heading_index { 1.0 } else { 0.0 });
                }
                if let Some(&id) = v.psi.get(i).and_then(|p| p.get(k)) {
                    let g = v.heading[i][k].len().max(1) as f64;
                    set(&mut x, id, 2.0 * PI * s.heading_index as f64 / g);
                }
            }
            for k in 0..n {
                let s = &a.states[k];
                let next = &a.states[k + 1];
                set(&mut x, v.accel[i][k], s.accel);
                set(&mut x, v.disp[i][k], s.displacement);
                set(&mut x, v.dx[i][k], next.position[0] - s.position[0]);
                set(&mut x, v.dy[i][k], next.position[1] - s.position[1]);
                let g = v.heading[i][k].len().max(1) as f64;
                let raw = 2.0 * PI * (next.heading_index as f64 - s.heading_index as f64) / g;
                let wrapped = wrap_angle(raw);
                if let Some(&id) = v.dpsi.get(i).and_then(|d| d.get(k)) {
                    set(&mut x, id, wrapped);
                }
                if let Some(&(b1, b2)) = v.wrap.get(i).and_then(|w| w.get(k)) {
                    set(&mut x, b1, if raw > PI + 1e-9 { 1.0 } else { 0.0 });
                    set(&mut x, b2, if raw < -PI - 1e-9 { 1.0 } else { 0.0 });
                }
                if let Some(id) = v.accel_abs[i][k] {
                    set(&mut x, id, s.accel.abs());
                }
                if let Some(id) = v.dpsi_abs[i][k] {
                    set(&mut x, id, wrapped.abs());
                }
            }
        }
        for ids in v.link.values() {
            for &id in ids {
                set(&mut x, id, 0.0);
            }
        }
        for (k, links) in plan.links.iter().enumerate() {
            for l in links {
                let id = v
                    .link_var(l.from, l.to, k)
                    .ok_or(EncodeError::UnknownLink {
                        step: k,
                        from: l.from,
                        to: l.to,
                    })?;
                set(&mut x, id, 1.0);
            }
        }
        for (e, cols) in v.target.iter().enumerate() {
            for (k, c) in cols.iter().enumerate() {
                if let Some(id) = *c {
                    set(
                        &mut x,
                        id,
                        if plan.target_visits[e] == k { 1.0 } else { 0.0 },
                    );
                }
            }
        }
        if let Some(h) = v.horizon {
            set(&mut x, h, plan.horizon as f64);
        }

        // Auxiliary binaries: 1 exactly where every indicator row they switch holds (also when the
        // bounds already make all their rows redundant).
        let rows_of = indicator_rows_by_var(model);
        let activities = model.row_activities(&x);
        for (j, var) in model.vars().iter().enumerate() {
            if shared.contains(&j) || var.kind != VarKind::Binary || var.upper < 0.5 {
                continue;
            }
            let ok = rows_of[j].iter().all(|&(r, m)| {
                // Setting b = 1 adds m to the activity (the row carries +m·b).
                let row = &model.rows()[r];
                activities[r] + m <= row.upper + 1e-9
            });
            if ok {
                x[j] = 1.0;
            }
        }
        Ok(x)
    }
}

/// For each column, the big-M rows it switches, with its coefficient in each.
fn indicator_rows_by_var(model: &crate::ir::MilpModel) -> Vec<Vec<(usize, f64)>> {
    let mut out = vec![Vec::new(); model.num_vars()];
    for (r, row) in model.rows().iter().enumerate() {
        if let Some(bm) = &row.big_m {
            for &(b, _) in &bm.terms {
                if let Some((_, coef)) = model.csr().row(r).find(|&(c, _)| c == b.0) {
                    out[b.0].push((r, coef));
                }
            }
        }
    }
    out
}

/// Which encodings accept the directed link i → j with the k = 0 poses; `Err` says why not.
fn initial_link_representable(
    scenario: &Scenario,
    options: &FormulationOptions,
    i: usize,
    j: usize,
) -> Result<(), String> {
    let (ri, rj) = (scenario.agents[i].position, scenario.agents[j].position);
    let gi = scenario.agent_heading(i);
    let cone = scenario.light_cone();
    let d = scenario.shrink_distance();
    let shrunk = cone
        .shrunk_polytope(gi, d)
        .map_err(|e| format!("shrunk cone: {e}"))?;
    let depth = shrunk.signed_distance(rj - ri);
    if depth > 1e-9 {
        return Err(format!(
            "the receiver is inside the exact shrunk sector but {depth:.4} m outside the shrunk cone polytope ({} sides)",
            scenario.params.cone_sides
        ));
    }
    for (c, obstacle) in scenario.obstacles.iter().enumerate() {
        match separating_directions(scenario, obstacle, options.los) {
            Some(dirs) => {
                if !dirs
                    .iter()
                    .any(|&(u, h)| u.dot(&ri) >= h - 1e-9 && u.dot(&rj) >= h - 1e-9)
                {
                    return Err(format!(
                        "no separating line of the {:?} LOS encoding has both ends beyond obstacles[{c}]",
                        options.los
                    ));
                }
            }
            None => {
                if let LosEncoding::Sampled { points } = options.los {
                    for t in 1..=points {
                        let lam = t as f64 / (points + 1) as f64;
                        let p = ri * (1.0 - lam) + rj * lam;
                        if obstacle.signed_distance(p) < -1e-9 {
                            return Err(format!(
                                "sampled point {t} of {points} lies inside obstacles[{c}]"
                            ));
                        }
                    }
                }
            }
        }
    }
    if scenario.relay_indices().contains(&j) {
        let own: ConvexPolygon = cone.polytope(scenario.agent_heading(j));
        if own.signed_distance(ri - rj) < -1e-9 {
            return Err(
                "the transmitter is inside the receiver's cone polytope (facing)".to_string(),
            );
        }
    }
    Ok(())
}

/// Rejects fixed k = 0 data that the chosen encodings cannot represent, with the reason.
pub(super) fn check_initial_data(
    scenario: &Scenario,
    options: &FormulationOptions,
) -> Result<(), FormulationError> {
    if scenario.params.speed_min > 0.0 {
        return Err(FormulationError::InitialDataRejected(format!(
            "params.speed = [{}, ..]: every robot starts at rest, so the minimum speed must be 0",
            scenario.params.speed_min
        )));
    }
    let n = scenario.n_agents();
    let leader = scenario.leader_index();
    let links = candidate_links(n, options.chain);
    let ok: Vec<(usize, usize)> = links
        .iter()
        .copied()
        .filter(|&(i, j)| initial_link_representable(scenario, options, i, j).is_ok())
        .collect();
    // A chain at k = 0 is a perfect matching transmitters {0..leader} → receivers {1..=leader}.
    let mut owner: Vec<Option<usize>> = vec![None; n];
    fn augment(
        i: usize,
        ok: &[(usize, usize)],
        seen: &mut [bool],
        owner: &mut [Option<usize>],
    ) -> bool {
        for &(a, j) in ok {
            if a != i || seen[j] {
                continue;
            }
            seen[j] = true;
            if owner[j].is_none_or(|o| augment(o, ok, seen, owner)) {
                owner[j] = Some(i);
                return true;
            }
        }
        false
    }
    let matched = (0..leader).all(|i| {
        let mut seen = vec![false; n];
        augment(i, &ok, &mut seen, &mut owner)
    });
    if matched {
        return Ok(());
    }
    // Explain with the file-order chain, which the exact validation accepted.
    for i in 0..leader {
        if let Err(why) = initial_link_representable(scenario, options, i, i + 1) {
            let rest = if options.chain == ChainMode::Fixed {
                "the chain is fixed to the file order".to_string()
            } else {
                "no other chain satisfies the encodings at k = 0 either".to_string()
            };
            return Err(FormulationError::InitialDataRejected(format!(
                "at k = 0 the link {} -> {}: {why}; {rest}",
                scenario.agent_label(i),
                scenario.agent_label(i + 1)
            )));
        }
    }
    Err(FormulationError::InitialDataRejected(
        "no chain at k = 0 satisfies the encodings".to_string(),
    ))
}
