//! The light links at kT + Δt, after the rotation window: the paper's claim that cones shrunk by d = ξ_max·Δt keep every link through the turn, tested with exact geometry.
//!
//! A robot turns to its new heading ψ(k) during [kT, kT + Δt] while it already drives its step
//! (the plan assumes the turn is instant; the paper compensates the delay by shrinking every
//! cone by d, the farthest a *receiver* moves in Δt). At t = kT + Δt each robot has its heading
//! ψ(k) and stands where its step k has taken it by then ([`Verifier::path`] at λ = Δt/T; at
//! k = N̄ it stays at r(N̄)). Every valid link of step k is checked there: the receiver in the
//! transmitter's **true, unshrunk** sector, the line of sight between the two moved centres
//! clear of every original obstacle, and no facing (a relay receiver's own cone polytope does
//! not contain the transmitter). The transmitter moves too, so the shrink by d alone does not
//! guarantee the first check: that is what this module measures.

use super::{fmt_point, Verifier, ViolationKind};
use crate::geometry::{segment_clip, Vec2};
use crate::plan::wrap_angle;
use crate::scenario::Role;

impl Verifier<'_> {
    /// Where agent i stands at kT + Δt (None: a missing or non-finite state).
    fn position_after_rotation(&self, i: usize, k: usize) -> Option<Vec2> {
        let p = &self.scn.params;
        if k >= self.nbar {
            return self.state(i, k).map(super::pos);
        }
        let lambda = (p.rotation_delay / p.sampling_period).clamp(0.0, 1.0);
        let lambda = if lambda.is_finite() { lambda } else { 0.0 };
        self.path(i, k).map(|path| path.at(lambda))
    }

    /// The checks of step k's links at kT + Δt.
    pub(super) fn links_after_rotation(&mut self, k: usize) {
        let (scn, tol) = (self.scn, self.tol);
        let (base, leader, n) = (scn.base_index(), self.leader(), self.n_agents);
        let when = scn.time_of_step(k) + scn.params.rotation_delay;
        let mut found = Vec::new();
        for link in self.plan.links_at(k) {
            let (i, j) = (link.from, link.to);
            // Invalid links are reported (once) by the checks at kT.
            if i >= n || j >= n || i == j || i == leader || j == base {
                continue;
            }
            let (Some(tx), Some(rx)) = (self.state(i, k), self.state(j, k)) else {
                continue;
            };
            let (Some(ri), Some(rj)) = (
                self.position_after_rotation(i, k),
                self.position_after_rotation(j, k),
            ) else {
                continue;
            };
            let rel = rj - ri;
            let name = format!("{} → {}", self.label(i), self.label(j));
            if let Some(cone) = self.cone {
                let m = cone.sector_margin(tx.heading, rel, 0.0);
                if m < -tol {
                    let bearing = wrap_angle(rel.y.atan2(rel.x) - tx.heading).to_degrees();
                    found.push((
                        ViolationKind::LinkOutOfConeAfterRotation { to: j },
                        i,
                        -m,
                        format!(
                            "link {name} at t = kT + Δt = {when:.3} s: the transmitter at {} \
                             (heading {:.1}°) and the receiver at {} have moved; the receiver is \
                             {:.4} m away at {bearing:.2}° off the heading, {:.4} m outside the \
                             true light sector",
                            fmt_point(ri),
                            tx.heading.to_degrees(),
                            fmt_point(rj),
                            rel.norm(),
                            -m
                        ),
                    ));
                }
            }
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
                found.push((
                    ViolationKind::LinkBlockedAfterRotation { to: j, obstacle: c },
                    i,
                    inside,
                    format!(
                        "link {name} at t = kT + Δt = {when:.3} s: the line of sight from {} to {} \
                         crosses obstacles[{c}] over {inside:.4} m",
                        fmt_point(ri),
                        fmt_point(rj)
                    ),
                ));
            }
            if scn.agents[j].role == Role::Relay {
                if let Some(cone) = self.cone {
                    let own = cone.polytope(rx.heading).translate(rj);
                    let depth = -own.signed_distance(ri);
                    if depth > tol {
                        found.push((
                            ViolationKind::LinkFacingAfterRotation { to: j },
                            i,
                            depth,
                            format!(
                                "link {name} at t = kT + Δt = {when:.3} s: the receiving relay at {} \
                                 faces the transmitter at {} ({depth:.4} m inside its own light-cone \
                                 polytope at heading {:.1}°)",
                                fmt_point(rj),
                                fmt_point(ri),
                                rx.heading.to_degrees()
                            ),
                        ));
                    }
                }
            }
        }
        for (kind, i, amount, message) in found {
            self.push(kind, Some(i), Some(k), amount, message);
        }
    }
}
