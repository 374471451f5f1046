//! What the simulation watches at every instant: bodies against obstacles, each other and the area's edge; every planned link with the true cone, exact line of sight and no facing; the chain.

use std::collections::{BTreeMap, VecDeque};

use rccs_model::geometry::{
    padded_square, segment_intersects_polygon, ConvexPolygon, LightCone, Vec2,
};
use rccs_model::scenario::{Region, Role, Scenario};

use crate::report::{Contact, ContactEvent};

/// Overlaps shallower than this are touching, not overlapping (m).
const TOUCH: f64 = 1e-9;

/// One body size's geometry: the obstacles grown by it and the area shrunk by half of it.
pub(crate) struct Bodies {
    side: f64,
    grown: Vec<ConvexPolygon>,
    region: Region,
}

impl Bodies {
    pub(crate) fn new(scenario: &Scenario, side: f64) -> Bodies {
        let grown = match padded_square(side) {
            Ok(sq) => scenario
                .obstacles
                .iter()
                .map(|o| o.minkowski_sum(&sq))
                .collect(),
            // A validated scenario has a positive body side; without one nothing is grown.
            Err(_) => scenario.obstacles.clone(),
        };
        Bodies {
            side,
            grown,
            region: scenario.region.shrunk(side / 2.0),
        }
    }

    /// Every overlap at these positions: (agent, what, depth).
    pub(crate) fn contacts(&self, positions: &[Vec2]) -> Vec<(usize, Contact, f64)> {
        let mut out = Vec::new();
        for (i, &p) in positions.iter().enumerate() {
            for (c, g) in self.grown.iter().enumerate() {
                let depth = -g.signed_distance(p);
                if depth > TOUCH {
                    out.push((i, Contact::Obstacle { obstacle: c }, depth));
                }
            }
            let r = &self.region;
            let outside = (r.min.x - p.x)
                .max(p.x - r.max.x)
                .max(r.min.y - p.y)
                .max(p.y - r.max.y);
            if outside > TOUCH {
                out.push((i, Contact::Region, outside));
            }
            for (j, &q) in positions.iter().enumerate().skip(i + 1) {
                let d = q - p;
                let overlap = self.side - d.x.abs().max(d.y.abs());
                if overlap > TOUCH {
                    out.push((i, Contact::Robot { other: j }, overlap));
                }
            }
        }
        out
    }
}

/// Open and closed contact intervals.
#[derive(Default)]
pub(crate) struct ContactLog {
    open: BTreeMap<(usize, Contact), ContactEvent>,
    closed: Vec<ContactEvent>,
}

impl ContactLog {
    /// The contacts seen at time t.
    pub(crate) fn observe(&mut self, t: f64, now: Vec<(usize, Contact, f64)>) {
        let mut seen = Vec::with_capacity(now.len());
        for (agent, contact, depth) in now {
            seen.push((agent, contact));
            let e = self
                .open
                .entry((agent, contact))
                .or_insert_with(|| ContactEvent {
                    agent,
                    contact,
                    start_s: t,
                    end_s: t,
                    max_depth_m: depth,
                    max_depth_time_s: t,
                });
            e.end_s = t;
            if depth > e.max_depth_m {
                e.max_depth_m = depth;
                e.max_depth_time_s = t;
            }
        }
        let gone: Vec<(usize, Contact)> = self
            .open
            .keys()
            .filter(|k| !seen.contains(k))
            .copied()
            .collect();
        for k in gone {
            if let Some(e) = self.open.remove(&k) {
                self.closed.push(e);
            }
        }
    }

    /// Every interval, in order of start.
    pub(crate) fn finish(mut self) -> Vec<ContactEvent> {
        self.closed.extend(self.open.into_values());
        self.closed
            .sort_by(|a, b| a.start_s.total_cmp(&b.start_s).then(a.agent.cmp(&b.agent)));
        self.closed
    }
}

/// Why a link does not hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LinkFailure {
    /// The receiver is outside the transmitter's true circular sector.
    OutOfCone,
    /// The line of sight crosses this obstacle.
    Blocked(usize),
    /// A relay receiver has the transmitter inside its own true sector.
    Facing,
}

impl LinkFailure {
    pub(crate) fn describe(&self) -> String {
        match self {
            LinkFailure::OutOfCone => "out_of_cone".to_string(),
            LinkFailure::Blocked(c) => format!("blocked by obstacles[{c}]"),
            LinkFailure::Facing => "facing".to_string(),
        }
    }
}

/// The light links of the scenario.
pub(crate) struct Links {
    cone: LightCone,
    obstacles: Vec<ConvexPolygon>,
    relay: Vec<bool>,
    base: usize,
    leader: usize,
}

impl Links {
    pub(crate) fn new(scenario: &Scenario) -> Links {
        Links {
            cone: scenario.light_cone(),
            obstacles: scenario.obstacles.clone(),
            relay: scenario
                .agents
                .iter()
                .map(|a| a.role == Role::Relay)
                .collect(),
            base: scenario.base_index(),
            leader: scenario.leader_index(),
        }
    }

    /// Whether i → j holds with these poses: the receiver in the transmitter's true sector,
    /// the segment between the centres clear of every obstacle (touching blocks), and for a
    /// relay receiver the transmitter outside the receiver's own true sector.
    pub(crate) fn check(
        &self,
        pos: &[Vec2],
        heading: &[f64],
        i: usize,
        j: usize,
    ) -> Result<(), LinkFailure> {
        if !self.cone.sector_contains(heading[i], pos[j] - pos[i], 0.0) {
            return Err(LinkFailure::OutOfCone);
        }
        if let Some(c) = self
            .obstacles
            .iter()
            .position(|o| segment_intersects_polygon(pos[i], pos[j], o))
        {
            return Err(LinkFailure::Blocked(c));
        }
        if self.relay.get(j) == Some(&true)
            && self.cone.sector_contains(heading[j], pos[i] - pos[j], 0.0)
        {
            return Err(LinkFailure::Facing);
        }
        Ok(())
    }

    /// Whether a directed path base → leader exists over the links that hold.
    pub(crate) fn chain(&self, n: usize, holding: &[(usize, usize)]) -> bool {
        let mut seen = vec![false; n];
        let mut queue = VecDeque::from([self.base]);
        if self.base >= n || self.leader >= n {
            return false;
        }
        seen[self.base] = true;
        while let Some(u) = queue.pop_front() {
            for &(a, b) in holding {
                if a == u && b < n && !seen[b] {
                    seen[b] = true;
                    queue.push_back(b);
                }
            }
        }
        seen[self.leader]
    }
}
