//! The order in which the leader visits its targets: open tours from a start through every target,
//! ranked by length ([`ranked_orders`]).
//!
//! The distances are given (the receding-horizon planner uses shortest paths around the grown
//! obstacles, [`super::VisibilityGraph`]). Up to [`EXACT_TARGETS`] targets every order is
//! enumerated (6! = 720 tours), so the ranking is exact; beyond, a heuristic gives one candidate
//! per first target: nearest neighbour from it, then 2-opt on the rest (reverse any stretch of
//! the order after the first target while that shortens the tour). The best candidate is never
//! worse than nearest neighbour, and the candidates differ (each starts elsewhere), which gives the
//! planner other orders to try.
//!
//! ```
//! use rccs_model::geometry::tour::ranked_orders;
//! // Targets 0, 1, 2 on a line at 3, 1 and 2 m from the start.
//! let start = [3.0, 1.0, 2.0];
//! let between = vec![vec![0.0, 2.0, 1.0], vec![2.0, 0.0, 1.0], vec![1.0, 1.0, 0.0]];
//! let tours = ranked_orders(&start, &between, 2);
//! assert_eq!(tours[0].order, [1, 2, 0]);
//! assert_eq!(tours[0].length, 3.0);
//! assert!(tours[1].length > 3.0);
//! ```

/// Up to this many targets every visiting order is enumerated.
pub const EXACT_TARGETS: usize = 6;

/// An open tour: the targets in visiting order and the length from the start through all of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Tour {
    /// Target indices in visiting order.
    pub order: Vec<usize>,
    /// Start to the first target, then target to target (m; infinite if a leg has no path).
    pub length: f64,
}

/// The length of visiting `order` from the start.
pub fn tour_length(start: &[f64], between: &[Vec<f64>], order: &[usize]) -> f64 {
    let Some(&first) = order.first() else {
        return 0.0;
    };
    let legs: f64 = order.windows(2).map(|w| between[w[0]][w[1]]).sum();
    start[first] + legs
}

/// Up to `count` distinct visiting orders of the targets, shortest first, with only finite
/// lengths (none if some target cannot be reached). `start[e]` is the distance from the start to
/// target `e`, `between[a][b]` between targets (square, `start.len()` on each side).
///
/// Exact for up to [`EXACT_TARGETS`] targets; nearest neighbour from every first target improved
/// by 2-opt beyond (see the [module docs](self)). No target gives the one empty tour.
pub fn ranked_orders(start: &[f64], between: &[Vec<f64>], count: usize) -> Vec<Tour> {
    let m = start.len();
    let mut tours: Vec<Tour> = if m <= EXACT_TARGETS {
        let mut all = Vec::new();
        let mut order: Vec<usize> = (0..m).collect();
        permutations(&mut order, 0, &mut |o| {
            all.push(Tour {
                order: o.to_vec(),
                length: tour_length(start, between, o),
            })
        });
        all
    } else {
        (0..m)
            .map(|first| {
                let order = two_opt(start, between, nearest_neighbour(between, first, m));
                Tour {
                    length: tour_length(start, between, &order),
                    order,
                }
            })
            .collect()
    };
    tours.retain(|t| t.length.is_finite());
    tours.sort_by(|a, b| a.length.total_cmp(&b.length).then(a.order.cmp(&b.order)));
    tours.dedup_by(|a, b| a.order == b.order);
    tours.truncate(count);
    tours
}

/// Calls `f` with every permutation of `order[k..]` (order[..k] fixed), Heap-free recursion.
fn permutations(order: &mut [usize], k: usize, f: &mut impl FnMut(&[usize])) {
    if k + 1 >= order.len() {
        f(order);
        return;
    }
    for i in k..order.len() {
        order.swap(k, i);
        permutations(order, k + 1, f);
        order.swap(k, i);
    }
}

/// Nearest neighbour from `first`: always on to the closest target not yet visited.
fn nearest_neighbour(between: &[Vec<f64>], first: usize, m: usize) -> Vec<usize> {
    let mut order = vec![first];
    let mut left: Vec<usize> = (0..m).filter(|&e| e != first).collect();
    while !left.is_empty() {
        let last = order[order.len() - 1];
        let (pos, _) = left
            .iter()
            .enumerate()
            .min_by(|a, b| between[last][*a.1].total_cmp(&between[last][*b.1]))
            .unwrap_or((0, &0));
        order.push(left.remove(pos));
    }
    order
}

/// 2-opt on an open tour with a fixed start and first target: reverses the stretch
/// `order[i..=j]` (i ≥ 1) while that shortens the tour.
fn two_opt(start: &[f64], between: &[Vec<f64>], mut order: Vec<usize>) -> Vec<usize> {
    let m = order.len();
    let mut best = tour_length(start, between, &order);
    let mut improved = true;
    while improved {
        improved = false;
        for i in 1..m {
            for j in (i + 1)..m {
                order[i..=j].reverse();
                let length = tour_length(start, between, &order);
                if length < best - 1e-12 {
                    best = length;
                    improved = true;
                } else {
                    order[i..=j].reverse();
                }
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Euclidean distances of points: (start distances, between).
    fn distances(start: (f64, f64), points: &[(f64, f64)]) -> (Vec<f64>, Vec<Vec<f64>>) {
        let d = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
        let s = points.iter().map(|&p| d(start, p)).collect();
        let b = points
            .iter()
            .map(|&p| points.iter().map(|&q| d(p, q)).collect())
            .collect();
        (s, b)
    }

    #[test]
    fn every_order_is_enumerated_up_to_six_targets() {
        let points = [
            (1.0, 0.0),
            (2.0, 1.0),
            (0.0, 3.0),
            (4.0, 4.0),
            (3.0, 0.5),
            (1.0, 2.0),
        ];
        let (s, b) = distances((0.0, 0.0), &points);
        let all = ranked_orders(&s, &b, usize::MAX);
        assert_eq!(all.len(), 720);
        for w in all.windows(2) {
            assert!(w[0].length <= w[1].length);
        }
        // Each is a permutation, all distinct.
        let mut seen = std::collections::HashSet::new();
        for t in &all {
            let mut o = t.order.clone();
            o.sort_unstable();
            assert_eq!(o, (0..6).collect::<Vec<_>>());
            assert!(seen.insert(t.order.clone()));
            assert!((tour_length(&s, &b, &t.order) - t.length).abs() < 1e-12);
        }
        assert_eq!(ranked_orders(&s, &b, 3).len(), 3);
        assert_eq!(ranked_orders(&s, &b, 3)[0], all[0]);
    }

    #[test]
    fn no_target_is_one_empty_tour_and_unreachable_ones_give_none() {
        assert_eq!(
            ranked_orders(&[], &[], 5),
            [Tour {
                order: vec![],
                length: 0.0
            }]
        );
        let s = [1.0, f64::INFINITY];
        let b = vec![vec![0.0, f64::INFINITY], vec![f64::INFINITY, 0.0]];
        assert!(ranked_orders(&s, &b, 5).is_empty());
    }

    #[test]
    fn beyond_six_targets_the_heuristic_orders_points_on_a_line() {
        // Ten targets on the x axis in shuffled index order: the best tour sweeps left to right.
        let xs = [5.0, 1.0, 9.0, 3.0, 7.0, 2.0, 10.0, 4.0, 8.0, 6.0];
        let points: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.0)).collect();
        let (s, b) = distances((0.0, 0.0), &points);
        let tours = ranked_orders(&s, &b, 3);
        assert!((tours[0].length - 10.0).abs() < 1e-9, "{tours:?}");
        let swept: Vec<f64> = tours[0].order.iter().map(|&e| xs[e]).collect();
        assert_eq!(swept, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0]);
        assert!(tours.len() > 1 && tours[1].order != tours[0].order);
    }

    proptest! {
        /// The heuristic's best tour is never longer than nearest neighbour from the closest
        /// target, and every tour it returns visits every target once.
        #[test]
        fn heuristic_tours_are_permutations_no_worse_than_nearest_neighbour(
            points in proptest::collection::vec((0.0f64..10.0, 0.0f64..10.0), 7..11)
        ) {
            let (s, b) = distances((0.0, 0.0), &points);
            let m = points.len();
            let tours = ranked_orders(&s, &b, 4);
            prop_assert!(!tours.is_empty());
            for t in &tours {
                let mut o = t.order.clone();
                o.sort_unstable();
                prop_assert_eq!(o, (0..m).collect::<Vec<_>>());
            }
            let closest = (0..m).min_by(|&a, &c| s[a].total_cmp(&s[c])).unwrap();
            let nn = tour_length(&s, &b, &nearest_neighbour(&b, closest, m));
            prop_assert!(tours[0].length <= nn + 1e-9);
        }
    }
}
