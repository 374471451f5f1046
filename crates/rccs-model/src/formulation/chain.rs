//! Family `chain_connectivity`: link binaries b_con(i→j, k) and the degree rules of Theorem 1 (`const:indeg`–`const:gen_outdeg`).
//!
//! Transmitters are the base and the relays, receivers the relays and the leader; the base never
//! receives and the leader never transmits, so those variables are not created (`const:base_indeg`,
//! `const:leader_outdeg` hold by construction). For every step k in 0..=N̄: every relay and the leader
//! receive from exactly one agent (`const:gen_indeg`), the base and every relay transmit to exactly one
//! (`const:gen_outdeg`). Theorem 1: these rows imply a directed path base → leader.
//!
//! With [`ChainMode::Fixed`] only the links of the file order
//! (base → relay 1 → … → leader) exist, fixed to 1 at every step.

use super::{
    Assignment, ChainMode, ConstraintFamily, DecodeContext, EncodeError, FormulationContext,
    FormulationError, InitialCheck,
};
use crate::ir::{VarId, VarKind};
use crate::plan::{Link, Plan};

/// The `chain_connectivity` family.
#[derive(Debug, Clone, Copy, Default)]
pub struct ChainConnectivity;

/// The directed pairs that may hold a link under `mode`, for `n_agents` agents (0 = base, last = leader).
pub fn candidate_links(n_agents: usize, mode: ChainMode) -> Vec<(usize, usize)> {
    let leader = n_agents.saturating_sub(1);
    let mut out = Vec::new();
    for i in 0..leader {
        for j in 1..=leader {
            if i == j {
                continue;
            }
            if mode == ChainMode::Fixed && j != i + 1 {
                continue;
            }
            out.push((i, j));
        }
    }
    out
}

impl ConstraintFamily for ChainConnectivity {
    fn name(&self) -> &str {
        "chain_connectivity"
    }

    fn required(&self) -> bool {
        true
    }

    /// Some chain must exist at k = 0 among the candidate links that every family accepts
    /// ([`InitialCheck::link`]); otherwise the error explains with the file-order chain, which the
    /// scenario's validation accepted with the exact geometry.
    fn check_initial_data(&self, check: &InitialCheck<'_>) -> Result<(), FormulationError> {
        let (scenario, options) = (check.scenario, check.options);
        let n = scenario.n_agents();
        let leader = scenario.leader_index();
        let ok: Vec<(usize, usize)> = candidate_links(n, options.chain)
            .into_iter()
            .filter(|&(i, j)| check.link(i, j).is_ok())
            .collect();
        if has_perfect_matching(n, leader, &ok) {
            return Ok(());
        }
        for i in 0..leader {
            if let Err(why) = check.link(i, i + 1) {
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

    /// The links of every step: the link binaries above 0.5.
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let v = ctx.vars;
        plan.links = (0..=v.steps)
            .map(|k| {
                v.link
                    .iter()
                    .filter(|(_, vs)| ctx.value(vs[k]) > 0.5)
                    .map(|(&(from, to), _)| Link { from, to })
                    .collect()
            })
            .collect();
    }

    /// The link binaries: 1 for the plan's links, 0 otherwise; a link without a column is an error.
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let v = out.vars;
        for ids in v.link.values() {
            for &id in ids {
                out.set(id, 0.0);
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
                out.set(id, 1.0);
            }
        }
        Ok(())
    }

    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
        let f = ctx.builder.family(self.name());
        let b = &mut *ctx.builder;
        let v = &mut *ctx.vars;
        let n = v.steps;
        let mode = ctx.options.chain;
        let fixed = if mode == ChainMode::Fixed { 1.0 } else { 0.0 };
        for (i, j) in candidate_links(v.n_agents, mode) {
            let vars: Vec<VarId> = (0..=n)
                .map(|k| b.add_var(format!("bcon_{i}_{j}_{k}"), fixed, 1.0, VarKind::Binary, f))
                .collect();
            v.link.insert((i, j), vars);
        }
        let leader = v.n_agents.saturating_sub(1);
        for k in 0..=n {
            for m in 1..=leader {
                let ins: Vec<(VarId, f64)> = v
                    .link
                    .iter()
                    .filter(|((_, j), _)| *j == m)
                    .map(|(_, vs)| (vs[k], 1.0))
                    .collect();
                b.add_row(format!("indeg_{m}_{k}"), f, &ins, 1.0, 1.0);
            }
            for m in 0..leader {
                let outs: Vec<(VarId, f64)> = v
                    .link
                    .iter()
                    .filter(|((i, _), _)| *i == m)
                    .map(|(_, vs)| (vs[k], 1.0))
                    .collect();
                b.add_row(format!("outdeg_{m}_{k}"), f, &outs, 1.0, 1.0);
            }
        }
        Ok(())
    }
}

/// Whether the links `ok` hold a chain at k = 0: a perfect matching of the transmitters
/// `0..leader` to the receivers `1..=leader` (augmenting paths).
fn has_perfect_matching(n: usize, leader: usize, ok: &[(usize, usize)]) -> bool {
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
    let mut owner: Vec<Option<usize>> = vec![None; n];
    (0..leader).all(|i| {
        let mut seen = vec![false; n];
        augment(i, ok, &mut seen, &mut owner)
    })
}
