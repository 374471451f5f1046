//! Between the samples: the padded body swept along each step's segment against the grown obstacles, and every pair of robots over the whole step with both moving at the same time.
//!
//! A robot drives the straight segment r(k) → r(k+1) over step k ([`Verifier::path`]). Its
//! padded square swept along the segment overlaps an obstacle iff the segment meets the obstacle
//! grown by the square; the overlap's depth is the segment's deepest point inside the grown
//! obstacle ([`segment_penetration`]). Two robots' relative position over the step is one
//! quadratic path; their squares overlap by s minus its smallest Chebyshev norm
//! ([`QuadraticPath::min_chebyshev_norm`]). Both are exact, not sampled.
//!
//! A swept violation is reported when the motion goes deeper than the tolerance **and** deeper
//! than at either end of the step, so a collision at a sample instant is reported once, as the
//! sample kind ([`ViolationKind::ObstacleCollision`], [`ViolationKind::RobotCollision`]), and
//! a swept kind always means something the samples alone do not show.
//!
//! The free region is convex (a box shrunk by s/2): a segment whose two ends are inside it lies
//! inside it, so [`ViolationKind::Region`] at the sample instants already covers the swept body
//! against the region's edge.

use super::{fmt_point, Verifier, ViolationKind};
use crate::geometry::{segment_clip, segment_penetration, QuadraticPath};

impl Verifier<'_> {
    /// The swept checks of step k (the segment k → k+1), k < N̄.
    pub(super) fn swept_bodies(&mut self, k: usize) {
        let (tol, t) = (self.tol, self.scn.params.sampling_period);
        let paths: Vec<Option<QuadraticPath>> =
            (0..self.n_common).map(|i| self.path(i, k)).collect();
        let mut found = Vec::new();
        if let Some(grown) = &self.grown {
            for (i, path) in paths.iter().enumerate() {
                let Some(path) = path else { continue };
                let (a, b) = (path.p0, path.p2);
                for (c, g) in grown.iter().enumerate() {
                    let (depth, at) = segment_penetration(a, b, g);
                    let ends = (-g.signed_distance(a)).max(-g.signed_distance(b));
                    if !(depth > tol && depth > ends + tol) {
                        continue;
                    }
                    let share =
                        |poly| segment_clip(a, b, poly).map_or(0.0, |(t0, t1): (f64, f64)| t1 - t0);
                    let bare = share(&self.scn.obstacles[c]);
                    let padded = share(g);
                    let deepest = a + (b - a) * at;
                    let message = format!(
                        "{} drives the segment of step {k} → {} from {} to {} through obstacles[{c}]: \
                         the centre line crosses the bare obstacle over {:.0} % of its length and the \
                         obstacle grown by the padded body over {:.0} %; deepest {depth:.4} m inside \
                         the grown obstacle at {}",
                        self.label(i),
                        k + 1,
                        fmt_point(a),
                        fmt_point(b),
                        100.0 * bare,
                        100.0 * padded,
                        fmt_point(deepest),
                    );
                    found.push((
                        ViolationKind::SweptObstacleCollision { obstacle: c },
                        i,
                        depth,
                        message,
                    ));
                }
            }
        }
        let s = self.s;
        for i in 0..self.n_common {
            for j in i + 1..self.n_common {
                let (Some(pi), Some(pj)) = (paths[i], paths[j]) else {
                    continue;
                };
                let rel = pj.relative_to(&pi);
                let (m, lambda) = rel.min_chebyshev_norm();
                let overlap = s - m;
                let cheb = |p: crate::geometry::Vec2| p.x.abs().max(p.y.abs());
                let ends = (s - cheb(rel.p0)).max(s - cheb(rel.p2));
                if !(overlap > tol && overlap > ends + tol) {
                    continue;
                }
                let d = rel.at(lambda);
                let when = self.scn.time_of_step(k) + lambda * t;
                let message = format!(
                    "{} and {} collide between the samples of step {k} → {}: at t = {when:.3} s, \
                     with {} at {} and {} at {}, |Δx| = {:.4} m and |Δy| = {:.4} m are both below \
                     s = {s:.4} m (overlap {overlap:.4} m, more than at either end of the step)",
                    self.label(i),
                    self.label(j),
                    k + 1,
                    self.label(i),
                    fmt_point(pi.at(lambda)),
                    self.label(j),
                    fmt_point(pj.at(lambda)),
                    d.x.abs(),
                    d.y.abs(),
                );
                found.push((
                    ViolationKind::SweptRobotCollision { other: j },
                    i,
                    overlap,
                    message,
                ));
            }
        }
        for (kind, i, amount, message) in found {
            self.push(kind, Some(i), Some(k), amount, message);
        }
    }
}
