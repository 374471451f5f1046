//! Light-link validity between two poses, computed once for the scenario validation, the
//! formulation's k = 0 checks and `rccs inspect` (the verifier keeps its own independent copy).
//!
//! A link transmitter → receiver holds when
//! 1. the receiver lies in the transmitter's true light sector shrunk by d = ξ_max·Δt
//!    ([`LightCone::sector_margin`](crate::geometry::LightCone::sector_margin) ≥ 0),
//! 2. and in the inscribed cone polytope shrunk by d that the MILP uses,
//! 3. the segment between the centres misses every (original) obstacle,
//! 4. and, for a relay receiver, the transmitter is not inside the receiver's own cone polytope
//!    (relays cannot receive from the front).
//!
//! [`link_geometry`] measures all four; [`LinkGeometry::check`] (and [`link_validity`]) gives the
//! first that fails as a [`LinkFailure`], whose `Display` is the message the scenario validation
//! prints.
//!
//! ```
//! use rccs_model::scenario::links::{link_validity, LinkEnd, LinkFailure};
//! use rccs_model::scenario::Scenario;
//! let s = Scenario::paper_4x3();
//! // The file-order chain holds at k = 0 …
//! assert!(link_validity(&s, LinkEnd::initial(&s, 0), LinkEnd::initial(&s, 1)).is_ok());
//! // … and with the base turned around the leader is behind it.
//! let mut base = LinkEnd::initial(&s, 0);
//! base.heading = std::f64::consts::PI;
//! let err = link_validity(&s, base, LinkEnd::initial(&s, 3)).unwrap_err();
//! assert!(matches!(err, LinkFailure::OutOfSector { .. }));
//! assert!(err.to_string().starts_with("the receiver is not inside the transmitter's light cone"));
//! ```

use super::validate::num;
use super::{Role, Scenario};
use crate::geometry::{segment_clip, Vec2};

/// Tolerance (m) of the polytope test (the receiver may lie this far outside the shrunk polytope).
pub const POLYTOPE_TOL: f64 = 1e-9;

/// One end of a link: where an agent is, where it points and what it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkEnd {
    /// Centre (m).
    pub position: Vec2,
    /// Heading (rad).
    pub heading: f64,
    /// Base, relay or leader (the no-facing rule applies to relay receivers only).
    pub role: Role,
}

impl LinkEnd {
    /// Agent `i` of `scenario` at k = 0.
    ///
    /// # Panics
    /// If `i >= scenario.n_agents()`.
    pub fn initial(scenario: &Scenario, i: usize) -> LinkEnd {
        let a = &scenario.agents[i];
        LinkEnd {
            position: a.position,
            heading: scenario.agent_heading(i),
            role: a.role,
        }
    }
}

/// An obstacle crossed by a line of sight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blockage {
    /// Index of the obstacle in the scenario.
    pub obstacle: usize,
    /// Where the segment enters and leaves it (fractions of the segment, `0 <= t0 <= t1 <= 1`).
    pub span: (f64, f64),
}

/// Everything measured about one link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkGeometry {
    /// The transmitter.
    pub tx: LinkEnd,
    /// The receiver.
    pub rx: LinkEnd,
    /// The shrink distance d = ξ_max·Δt (m).
    pub shrink: f64,
    /// Centre distance (m).
    pub distance: f64,
    /// Bearing of the receiver from the transmitter's heading, in `[-180, 180)` degrees.
    pub bearing_deg: f64,
    /// Margin of the receiver in the transmitter's true sector shrunk by d (m; `>= 0`: inside).
    pub sector_margin: f64,
    /// Signed distance of the receiver to the transmitter's cone polytope shrunk by d (m; `<= 0`:
    /// inside); `Err` with the reason when that polytope is empty.
    pub polytope_distance: Result<f64, String>,
    /// The obstacles the segment between the centres crosses, in scenario order.
    pub blocked_by: Vec<Blockage>,
    /// For a relay receiver, how far the transmitter lies inside the receiver's own cone polytope
    /// (m; `>= 0`: inside, the link faces the receiver); `None` for other receivers.
    pub facing_depth: Option<f64>,
}

/// Why a link does not hold (the first failing rule, in the order of the [module docs](self)).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkFailure {
    /// Rule 1: the receiver is outside the transmitter's true sector shrunk by d.
    #[error(
        "the receiver is not inside the transmitter's light cone shrunk by d = {} m (margin {} m): it is {} m away at {}° from the transmitter's heading {}°, the cone has range {} m and aperture {}°",
        num(*shrink), num(*margin), num(*distance), num(*bearing_deg), num(*heading_deg), num(*range), num(*aperture_deg)
    )]
    OutOfSector {
        /// d (m).
        shrink: f64,
        /// The (negative) sector margin (m).
        margin: f64,
        /// Centre distance (m).
        distance: f64,
        /// Bearing from the transmitter's heading (degrees).
        bearing_deg: f64,
        /// The transmitter's heading (degrees).
        heading_deg: f64,
        /// The cone range h (m).
        range: f64,
        /// The cone aperture θ (degrees).
        aperture_deg: f64,
    },
    /// Rule 2: inside the true sector but outside the polytope the MILP uses.
    #[error(
        "the receiver is inside the true sector shrunk by d = {} m but outside the {sides}-sided cone polytope shrunk by d that the MILP uses (margin {} m)",
        num(*shrink), num(*margin)
    )]
    OutsidePolytope {
        /// d (m).
        shrink: f64,
        /// The polytope's number of sides.
        sides: usize,
        /// The (negative) margin (m).
        margin: f64,
    },
    /// Rule 2: the transmitter's shrunk polytope is empty.
    #[error("the transmitter's shrunk cone polytope is empty: {reason}")]
    EmptyPolytope {
        /// The geometry error.
        reason: String,
    },
    /// Rule 3: an obstacle blocks the line of sight.
    #[error(
        "the line of sight from ({}, {}) to ({}, {}) is blocked by obstacles[{obstacle}] (between {}% and {}% of the segment)",
        num(from.x), num(from.y), num(to.x), num(to.y), num((100.0 * span.0).round()), num((100.0 * span.1).round())
    )]
    Blocked {
        /// Transmitter centre.
        from: Vec2,
        /// Receiver centre.
        to: Vec2,
        /// The first blocking obstacle.
        obstacle: usize,
        /// Where the segment crosses it (fractions of the segment).
        span: (f64, f64),
    },
    /// Rule 4: a relay receiver has the transmitter inside its own cone polytope.
    #[error(
        "relays cannot receive from the front: the transmitter at ({}, {}) is inside the receiver's own light-cone polytope (receiver heading {}°, {} m inside)",
        num(transmitter.x), num(transmitter.y), num(*receiver_heading_deg), num(*depth)
    )]
    Facing {
        /// Transmitter centre.
        transmitter: Vec2,
        /// The receiver's heading (degrees).
        receiver_heading_deg: f64,
        /// How far inside (m).
        depth: f64,
    },
}

impl LinkFailure {
    /// A short name of the rule (`out_of_sector`, `outside_polytope`, `empty_polytope`, `blocked`,
    /// `facing`), for tables and JSON.
    pub fn kind(&self) -> &'static str {
        match self {
            LinkFailure::OutOfSector { .. } => "out_of_sector",
            LinkFailure::OutsidePolytope { .. } => "outside_polytope",
            LinkFailure::EmptyPolytope { .. } => "empty_polytope",
            LinkFailure::Blocked { .. } => "blocked",
            LinkFailure::Facing { .. } => "facing",
        }
    }
}

/// Measures the link `tx → rx` in `scenario` (its cone, shrink distance and obstacles).
///
/// # Panics
/// Only for a hand-built scenario with invalid cone parameters (see [`Scenario::light_cone`]).
pub fn link_geometry(scenario: &Scenario, tx: LinkEnd, rx: LinkEnd) -> LinkGeometry {
    let cone = scenario.light_cone();
    let d = scenario.shrink_distance();
    let rel = rx.position - tx.position;
    let bearing = (rel.y.atan2(rel.x) - tx.heading).to_degrees();
    let polytope_distance = cone
        .shrunk_polytope(tx.heading, d)
        .map(|p| p.signed_distance(rel))
        .map_err(|e| e.to_string());
    let blocked_by = scenario
        .obstacles
        .iter()
        .enumerate()
        .filter_map(|(c, o)| {
            segment_clip(tx.position, rx.position, o).map(|span| Blockage { obstacle: c, span })
        })
        .collect();
    let facing_depth = (rx.role == Role::Relay).then(|| {
        -cone
            .polytope(rx.heading)
            .translate(rx.position)
            .signed_distance(tx.position)
    });
    LinkGeometry {
        tx,
        rx,
        shrink: d,
        distance: rel.norm(),
        bearing_deg: (bearing + 180.0).rem_euclid(360.0) - 180.0,
        sector_margin: cone.sector_margin(tx.heading, rel, d),
        polytope_distance,
        blocked_by,
        facing_depth,
    }
}

impl LinkGeometry {
    /// Whether the receiver lies in the shrunk cone polytope (within [`POLYTOPE_TOL`]).
    pub fn in_shrunk_polytope(&self) -> bool {
        self.polytope_distance
            .as_ref()
            .is_ok_and(|&sd| sd <= POLYTOPE_TOL)
    }

    /// Whether a relay receiver faces the transmitter (the transmitter inside or on the boundary of
    /// its own cone polytope).
    pub fn facing(&self) -> bool {
        self.facing_depth.is_some_and(|depth| depth >= 0.0)
    }

    /// Every rule the link breaks, in the order of the [module docs](self).
    pub fn failures(&self, scenario: &Scenario) -> Vec<LinkFailure> {
        let p = &scenario.params;
        let mut out = Vec::new();
        if self.sector_margin < 0.0 {
            out.push(LinkFailure::OutOfSector {
                shrink: self.shrink,
                margin: self.sector_margin,
                distance: self.distance,
                bearing_deg: self.bearing_deg,
                heading_deg: self.tx.heading.to_degrees(),
                range: p.cone_range,
                aperture_deg: p.cone_aperture.to_degrees(),
            });
        }
        match &self.polytope_distance {
            Ok(sd) if *sd > POLYTOPE_TOL => out.push(LinkFailure::OutsidePolytope {
                shrink: self.shrink,
                sides: p.cone_sides,
                margin: -sd,
            }),
            Ok(_) => {}
            Err(reason) => out.push(LinkFailure::EmptyPolytope {
                reason: reason.clone(),
            }),
        }
        out.extend(self.blocked_by.iter().map(|b| LinkFailure::Blocked {
            from: self.tx.position,
            to: self.rx.position,
            obstacle: b.obstacle,
            span: b.span,
        }));
        if let Some(depth) = self.facing_depth.filter(|&depth| depth >= 0.0) {
            out.push(LinkFailure::Facing {
                transmitter: self.tx.position,
                receiver_heading_deg: self.rx.heading.to_degrees(),
                depth,
            });
        }
        out
    }

    /// The first rule the link breaks, if any.
    pub fn check(&self, scenario: &Scenario) -> Result<(), LinkFailure> {
        match self.failures(scenario).into_iter().next() {
            Some(f) => Err(f),
            None => Ok(()),
        }
    }
}

/// Whether the link `tx → rx` holds in `scenario`; `Err` names the first rule it breaks.
pub fn link_validity(scenario: &Scenario, tx: LinkEnd, rx: LinkEnd) -> Result<(), LinkFailure> {
    link_geometry(scenario, tx, rx).check(scenario)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_relay_wall() -> Scenario {
        Scenario::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../scenarios/one_relay_wall.toml"
        ))
        .expect("one_relay_wall validates")
    }

    #[test]
    fn the_initial_chains_hold() {
        for s in [Scenario::paper_4x3(), one_relay_wall()] {
            for i in 0..s.n_agents() - 1 {
                let g = link_geometry(&s, LinkEnd::initial(&s, i), LinkEnd::initial(&s, i + 1));
                assert_eq!(g.check(&s), Ok(()), "{} link {i}", s.name);
                assert!(g.sector_margin >= 0.0 && g.in_shrunk_polytope());
                assert!(g.blocked_by.is_empty() && !g.facing());
            }
        }
    }

    #[test]
    fn each_rule_is_named() {
        let s = Scenario::paper_4x3();
        let (base, relay) = (LinkEnd::initial(&s, 0), LinkEnd::initial(&s, 1));
        // Through the first wall: from (1, 0.5) to (2, 0.5), heading east, range 2.8 m.
        let tx = LinkEnd {
            position: Vec2::new(1.0, 0.5),
            ..base
        };
        let rx = LinkEnd {
            position: Vec2::new(2.0, 0.5),
            ..base
        };
        let g = link_geometry(&s, tx, rx);
        assert_eq!(g.blocked_by.len(), 1);
        let err = g.check(&s).unwrap_err();
        assert_eq!(err.kind(), "blocked");
        assert_eq!(
            err.to_string(),
            "the line of sight from (1, 0.5) to (2, 0.5) is blocked by obstacles[0] (between 40% and 70% of the segment)"
        );
        // Too far: 3 m east.
        let far = LinkEnd {
            position: base.position + Vec2::new(3.0, 0.0),
            ..relay
        };
        let err = link_validity(&s, base, far).unwrap_err();
        assert_eq!(err.kind(), "out_of_sector");
        // A relay receiver turned back towards the base faces it.
        let turned = LinkEnd {
            heading: std::f64::consts::PI,
            ..relay
        };
        let g = link_geometry(&s, base, turned);
        assert!(g.facing());
        assert_eq!(g.check(&s).unwrap_err().kind(), "facing");
        // The leader is no relay: the rule does not apply.
        let leader = LinkEnd {
            role: Role::Leader,
            ..turned
        };
        assert_eq!(link_geometry(&s, base, leader).facing_depth, None);
        assert_eq!(link_validity(&s, base, leader), Ok(()));
    }
}
