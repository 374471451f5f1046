//! The leader's tour for the generator: how far the leader can get in n steps from rest, the
//! visiting order of the targets, and the straight-line lower bound of any tour.

use crate::geometry::{ConvexPolygon, Vec2};
use crate::scenario::Params;

/// Up to this many targets every visiting order is tried; beyond, nearest neighbour then 2-opt.
pub const EXACT_ORDER_LIMIT: usize = 7;

/// The longest distance (m) a robot covers in `n` steps from rest: full acceleration up to ξ_max
/// (σ = ξT + aT²/2, ξ(k+1) = ξ(k) + aT ≤ ξ_max), then full speed.
///
/// ```
/// use rccs_model::scenario::generate::tour::max_distance;
/// use rccs_model::scenario::Params;
/// let p = Params::default();
/// // From rest the first step covers 0.44 m, every further one ξ_max·T = 0.88 m.
/// assert!((max_distance(&p, 1) - 0.44).abs() < 1e-12);
/// assert!((max_distance(&p, 3) - 2.2).abs() < 1e-12);
/// ```
pub fn max_distance(p: &Params, n: usize) -> f64 {
    FullSpeed::new(p).take(n).sum()
}

/// The displacements of the steps of a robot that accelerates from rest as fast as it may.
struct FullSpeed {
    period: f64,
    speed: f64,
    speed_max: f64,
    accel_max: f64,
}

impl FullSpeed {
    fn new(p: &Params) -> FullSpeed {
        FullSpeed {
            period: p.sampling_period,
            speed: 0.0,
            speed_max: p.speed_max,
            accel_max: p.accel_max,
        }
    }
}

impl Iterator for FullSpeed {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        let t = self.period;
        let a = self
            .accel_max
            .min((self.speed_max - self.speed) / t)
            .max(0.0);
        let step = self.speed * t + a * t * t / 2.0;
        self.speed = (self.speed + a * t).min(self.speed_max);
        Some(step)
    }
}

/// The fewest steps in which a robot from rest can cover `distance` m (`None` beyond 10 000
/// steps).
pub fn steps_to_cover(p: &Params, distance: f64) -> Option<usize> {
    if distance <= 0.0 {
        return Some(0);
    }
    let mut total = 0.0;
    for (k, step) in FullSpeed::new(p).take(10_000).enumerate() {
        total += step;
        if total >= distance {
            return Some(k + 1);
        }
    }
    None
}

/// The shortest tour start → every target (in some order), given `start[j]` = the distance from
/// the start to target j and `between[i][j]` = from target i to target j: its length and order.
pub fn best_order(start: &[f64], between: &[Vec<f64>]) -> (f64, Vec<usize>) {
    let m = start.len();
    if m == 0 {
        return (0.0, Vec::new());
    }
    let length = |order: &[usize]| -> f64 {
        let mut l = start[order[0]];
        for w in order.windows(2) {
            l += between[w[0]][w[1]];
        }
        l
    };
    if m <= EXACT_ORDER_LIMIT {
        let mut order: Vec<usize> = (0..m).collect();
        let mut best = (length(&order), order.clone());
        // Heap's algorithm, iterative: every permutation once, in a fixed order.
        let mut c = vec![0usize; m];
        let mut i = 0;
        while i < m {
            if c[i] < i {
                if i % 2 == 0 {
                    order.swap(0, i);
                } else {
                    order.swap(c[i], i);
                }
                let l = length(&order);
                if l < best.0 {
                    best = (l, order.clone());
                }
                c[i] += 1;
                i = 0;
            } else {
                c[i] = 0;
                i += 1;
            }
        }
        return best;
    }
    // Nearest neighbour, then 2-opt on the open path.
    let mut order = Vec::with_capacity(m);
    let mut left: Vec<usize> = (0..m).collect();
    let mut at: Option<usize> = None;
    while !left.is_empty() {
        let d = |j: usize| at.map_or(start[j], |a| between[a][j]);
        let (pos, _) = left
            .iter()
            .enumerate()
            .min_by(|a, b| d(*a.1).total_cmp(&d(*b.1)))
            .unwrap_or((0, &0));
        let j = left.remove(pos);
        order.push(j);
        at = Some(j);
    }
    let mut best = length(&order);
    let mut improved = true;
    while improved {
        improved = false;
        for i in 0..m - 1 {
            for k in i + 1..m {
                let mut cand = order.clone();
                cand[i..=k].reverse();
                let l = length(&cand);
                if l < best - 1e-12 {
                    best = l;
                    order = cand;
                    improved = true;
                }
            }
        }
    }
    (best, order)
}

/// The distance between two convex polygons (0 when they meet): the least distance of a vertex
/// of one to the other.
pub fn polygon_distance(a: &ConvexPolygon, b: &ConvexPolygon) -> f64 {
    if a.intersection(b).is_some() {
        return 0.0;
    }
    let edge_min = |p: &ConvexPolygon, q: &ConvexPolygon| -> f64 {
        p.edges()
            .map(|(u, v)| crate::geometry::segment_polygon_distance(u, v, q))
            .fold(f64::INFINITY, f64::min)
    };
    edge_min(a, b).min(edge_min(b, a))
}

/// The straight-line lower bound of any tour from `start` through every target (each entered
/// anywhere): the shortest order of set distances, which no path around obstacles can beat.
pub fn straight_line_bound(start: Vec2, targets: &[ConvexPolygon]) -> f64 {
    let s: Vec<f64> = targets.iter().map(|t| t.distance(start)).collect();
    let b: Vec<Vec<f64>> = targets
        .iter()
        .map(|a| targets.iter().map(|t| polygon_distance(a, t)).collect())
        .collect();
    best_order(&s, &b).0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_and_steps_follow_the_dynamics() {
        let p = Params::default();
        assert_eq!(max_distance(&p, 0), 0.0);
        assert!((max_distance(&p, 2) - 1.32).abs() < 1e-12);
        assert!((max_distance(&p, 10) - (0.44 + 9.0 * 0.88)).abs() < 1e-9);
        assert_eq!(steps_to_cover(&p, 0.0), Some(0));
        assert_eq!(steps_to_cover(&p, 0.44), Some(1));
        assert_eq!(steps_to_cover(&p, 0.45), Some(2));
        // unreachable_target.toml's bound: 2.8 m need 4 steps (3 cover 2.2 m).
        assert_eq!(steps_to_cover(&p, 2.8), Some(4));
        // A slow robot: a = 0.01 m/s² needs several steps to reach ξ_max.
        let slow = Params {
            accel_max: 0.01,
            ..Params::default()
        };
        let brute: f64 = {
            let (mut v, mut d) = (0.0_f64, 0.0);
            for _ in 0..20 {
                let a = slow.accel_max.min((slow.speed_max - v) / 4.0);
                d += v * 4.0 + a * 8.0;
                v += a * 4.0;
            }
            d
        };
        assert!((max_distance(&slow, 20) - brute).abs() < 1e-9);
    }

    #[test]
    fn orders_are_optimal() {
        // Targets on a line at 3, 1, 2: the best order is 1, 2, 0 (length 3).
        let pos = [3.0, 1.0, 2.0];
        let start: Vec<f64> = pos.to_vec();
        let between: Vec<Vec<f64>> = pos
            .iter()
            .map(|a| pos.iter().map(|b| (a - b).abs()).collect())
            .collect();
        let (l, order) = best_order(&start, &between);
        assert_eq!(order, vec![1, 2, 0]);
        assert!((l - 3.0).abs() < 1e-12);
        // Nine targets on a line (beyond the exact limit): 2-opt finds the sweep.
        let pos: Vec<f64> = vec![5.0, 1.0, 9.0, 3.0, 7.0, 2.0, 8.0, 4.0, 6.0];
        let between: Vec<Vec<f64>> = pos
            .iter()
            .map(|a| pos.iter().map(|b| (a - b).abs()).collect())
            .collect();
        let (l, _) = best_order(&pos, &between);
        assert!((l - 9.0).abs() < 1e-12, "{l}");
    }

    #[test]
    fn straight_line_bound_of_boxes() {
        let a = ConvexPolygon::from_box(1.0, 0.0, 2.0, 1.0).unwrap();
        let b = ConvexPolygon::from_box(4.0, 0.0, 5.0, 1.0).unwrap();
        assert!((polygon_distance(&a, &b) - 2.0).abs() < 1e-12);
        let l = straight_line_bound(Vec2::new(0.0, 0.5), &[b.clone(), a.clone()]);
        assert!((l - 3.0).abs() < 1e-12, "{l}");
    }
}
