//! Light links and the chain at the sample instants kT: valid roles, the true sector shrunk by d, exact line of sight, no facing, a directed path base → leader.

use std::collections::VecDeque;

use super::{fmt_point, pos, Verifier, ViolationKind};
use crate::geometry::segment_clip;
use crate::plan::wrap_angle;
use crate::scenario::Role;

impl Verifier<'_> {
    // -- links and chain at step k --------------------------------------------------------------

    pub(super) fn links(&mut self, k: usize) {
        let (scn, tol, d) = (self.scn, self.tol, self.d);
        let (base, leader, n) = (scn.base_index(), self.leader(), self.n_agents);
        let links = self.plan.links_at(k);
        let mut adjacency = vec![Vec::new(); n];
        for link in links {
            let (i, j) = (link.from, link.to);
            let invalid = if i >= n || j >= n {
                Some("names an agent the scenario does not have")
            } else if i == j {
                Some("is a self link")
            } else if i == leader {
                Some("has the leader transmitting (the leader transmits to nobody)")
            } else if j == base {
                Some("has the base receiving (the base receives from nobody)")
            } else {
                None
            };
            if i < n && j < n && i != j {
                adjacency[i].push(j);
            }
            if let Some(why) = invalid {
                self.push(
                    ViolationKind::InvalidLink { to: j },
                    Some(i),
                    Some(k),
                    1.0,
                    format!("link {} → {} {why}", self.label(i), self.label(j)),
                );
                continue;
            }
            let (Some(tx), Some(rx)) = (self.state(i, k), self.state(j, k)) else {
                continue;
            };
            let (ri, rj) = (pos(tx), pos(rx));
            let rel = rj - ri;
            let name = format!("{} → {}", self.label(i), self.label(j));
            // Receiver in the true sector shrunk by d.
            if let Some(cone) = self.cone {
                let m = cone.sector_margin(tx.heading, rel, d);
                if m < -tol {
                    let bearing = wrap_angle(rel.y.atan2(rel.x) - tx.heading).to_degrees();
                    self.push(ViolationKind::LinkOutOfCone { to: j }, Some(i), Some(k), -m, format!("link {name}: the receiver is {:.4} m away at {bearing:.2}° off the transmitter's heading, {:.4} m outside the light sector shrunk by d = {d} m", rel.norm(), -m));
                }
            }
            // Line of sight against every original obstacle.
            for (c, obstacle) in scn.obstacles.iter().enumerate() {
                let Some(eroded) = &self.eroded[c] else {
                    continue;
                };
                if segment_clip(ri, rj, eroded).is_none() {
                    continue;
                }
                let inside = segment_clip(ri, rj, obstacle)
                    .map(|(t0, t1)| (t1 - t0) * rel.norm())
                    .unwrap_or(0.0);
                self.push(ViolationKind::LinkBlocked { to: j, obstacle: c }, Some(i), Some(k), inside, format!("link {name}: the line of sight from {} to {} crosses obstacles[{c}] over {inside:.4} m", fmt_point(ri), fmt_point(rj)));
            }
            // No facing: a relay receiver must not see the transmitter in its own cone.
            if scn.agents[j].role == Role::Relay {
                if let Some(cone) = self.cone {
                    let own = cone.polytope(rx.heading).translate(rj);
                    let depth = -own.signed_distance(ri);
                    if depth > tol {
                        self.push(ViolationKind::LinkFacing { to: j }, Some(i), Some(k), depth, format!("link {name}: the receiving relay faces the transmitter ({depth:.4} m inside the receiver's own light-cone polytope at heading {:.1}°)", rx.heading.to_degrees()));
                    }
                }
            }
        }
        // A directed path base → leader.
        let mut seen = vec![false; n];
        let mut queue = VecDeque::from([base]);
        seen[base] = true;
        while let Some(u) = queue.pop_front() {
            for &w in &adjacency[u] {
                if !seen[w] {
                    seen[w] = true;
                    queue.push_back(w);
                }
            }
        }
        if !seen[leader] {
            let reached: Vec<String> = (0..n).filter(|&u| seen[u]).map(|u| self.label(u)).collect();
            self.push(ViolationKind::ChainBroken, None, Some(k), 1.0, format!("no directed path base → leader over the {} link(s) of this step (the base reaches only {})", links.len(), reached.join(", ")));
        }
    }
}
