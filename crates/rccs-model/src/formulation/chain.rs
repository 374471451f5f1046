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

use super::{ChainMode, ConstraintFamily, FormulationContext, FormulationError};
use crate::ir::{VarId, VarKind};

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
