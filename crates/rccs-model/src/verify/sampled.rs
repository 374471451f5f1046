//! Bodies at the sample instants kT: region, grown obstacles and pairwise separation of the padded squares.

use super::{fmt_point, pos, Verifier, ViolationKind};

impl Verifier<'_> {
    // -- bodies at step k -----------------------------------------------------------------------

    pub(super) fn bodies(&mut self, k: usize) {
        let tol = self.tol;
        let free = self.scn.free_region();
        for i in 0..self.n_common {
            let Some(st) = self.state(i, k) else { continue };
            let p = pos(st);
            let label = self.label(i);
            let out = (free.min.x - p.x)
                .max(p.x - free.max.x)
                .max(free.min.y - p.y)
                .max(p.y - free.max.y);
            if out > tol {
                self.push(ViolationKind::Region, Some(i), Some(k), out, format!("{label}: centre {} is {out:.4} m outside the free region [{}, {}] x [{}, {}]", fmt_point(p), free.min.x, free.max.x, free.min.y, free.max.y));
            }
            if let Some(grown) = &self.grown {
                let hits: Vec<(usize, f64)> = grown
                    .iter()
                    .enumerate()
                    .map(|(c, g)| (c, -g.signed_distance(p)))
                    .filter(|&(_, depth)| depth > tol)
                    .collect();
                for (c, depth) in hits {
                    self.push(ViolationKind::ObstacleCollision { obstacle: c }, Some(i), Some(k), depth, format!("{label}: the padded body at {} overlaps obstacles[{c}] ({depth:.4} m inside the grown obstacle)", fmt_point(p)));
                }
            }
        }
        let s = self.s;
        for i in 0..self.n_common {
            for j in i + 1..self.n_common {
                let (Some(a), Some(b)) = (self.state(i, k), self.state(j, k)) else {
                    continue;
                };
                let d = pos(b) - pos(a);
                let overlap = (s - d.x.abs()).min(s - d.y.abs());
                if overlap > tol {
                    self.push(ViolationKind::RobotCollision { other: j }, Some(i), Some(k), overlap, format!("{} and {} overlap: |Δx| = {:.4} m and |Δy| = {:.4} m are both below s = {s} m", self.label(i), self.label(j), d.x.abs(), d.y.abs()));
                }
            }
        }
    }
}
