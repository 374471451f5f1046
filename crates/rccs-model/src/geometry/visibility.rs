//! Shortest paths of a point robot around convex obstacles: the visibility graph of the obstacle
//! corners and Dijkstra's algorithm on it ([`VisibilityGraph`]).
//!
//! The receding-horizon planner's terminal cost is the leader's remaining path length to the
//! targets it has still to visit; the leader's centre must stay out of every obstacle grown by the
//! padded body and inside the free region, so the graph is built on the **grown** obstacles
//! ([`crate::scenario::Scenario::grown_obstacles`]) inside the free region
//! ([`crate::scenario::Scenario::free_region`]).
//!
//! Nodes are the obstacle vertices that lie in the free region and outside every other obstacle;
//! two points see each other when the segment between them stays in the free region (a box, so a
//! segment between two points inside it stays inside) and enters no obstacle's interior deeper
//! than [`CLEARANCE`] (a segment that runs along a face or through a corner is clear). In a plane
//! with convex obstacles the shortest collision-free path between two points turns only at
//! obstacle corners, so the shortest path in this graph is the shortest path of the plane among
//! the obstacles (up to corners outside the free region, which the graph drops: a path that would
//! need one is then longer, or missing, never through an obstacle).
//!
//! ```
//! use rccs_model::geometry::{ConvexPolygon, Vec2, VisibilityGraph};
//! let wall = ConvexPolygon::from_box(1.0, 0.0, 1.2, 2.0)?;
//! let g = VisibilityGraph::new(vec![wall], Vec2::new(0.0, 0.0), Vec2::new(3.0, 3.0));
//! let path = g.shortest_path(Vec2::new(0.5, 1.0), Vec2::new(1.7, 1.0)).unwrap();
//! // Over the top of the wall: through its corners (1.0, 2.0) and (1.2, 2.0).
//! assert_eq!(path.points.len(), 4);
//! assert!((path.length - (2.0 * (0.5f64.powi(2) + 1.0).sqrt() + 0.2)).abs() < 1e-9);
//! # Ok::<(), rccs_model::geometry::GeometryError>(())
//! ```

use super::{segment_clip, ConvexPolygon, Vec2};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// How deep (m) a segment may enter an obstacle and still count as clear: rounding, not geometry.
pub const CLEARANCE: f64 = 1e-9;

/// A polyline from a start to a goal, with its length.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    /// The start, the corners it turns at, the goal.
    pub points: Vec<Vec2>,
    /// Its Euclidean length (m).
    pub length: f64,
}

impl Path {
    /// The path of the points `points` (its length summed).
    pub fn through(points: Vec<Vec2>) -> Path {
        let length = points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
        Path { points, length }
    }

    /// The point at arc length `s` from the start (clamped to the path).
    ///
    /// ```
    /// use rccs_model::geometry::{visibility::Path, Vec2};
    /// let p = Path::through(vec![Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 2.0)]);
    /// assert_eq!(p.point_at(1.5), Vec2::new(1.0, 0.5));
    /// assert_eq!(p.point_at(9.0), Vec2::new(1.0, 2.0));
    /// ```
    pub fn point_at(&self, s: f64) -> Vec2 {
        let mut left = s.max(0.0);
        for w in self.points.windows(2) {
            let len = (w[1] - w[0]).norm();
            if left <= len && len > 0.0 {
                return w[0] + (w[1] - w[0]) * (left / len);
            }
            left -= len;
        }
        self.points.last().copied().unwrap_or_else(Vec2::zeros)
    }

    /// Arc length from the start to every point of the path (0 for the start).
    pub fn arc_lengths(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.points.len());
        let mut acc = 0.0;
        for (i, p) in self.points.iter().enumerate() {
            if i > 0 {
                acc += (p - self.points[i - 1]).norm();
            }
            out.push(acc);
        }
        out
    }
}

/// The visibility graph of convex obstacles inside a box (see the [module docs](self)).
#[derive(Debug, Clone)]
pub struct VisibilityGraph {
    obstacles: Vec<ConvexPolygon>,
    min: Vec2,
    max: Vec2,
    nodes: Vec<Vec2>,
    /// `edges[a]`: the nodes `a` sees, with the distance.
    edges: Vec<Vec<(usize, f64)>>,
}

impl VisibilityGraph {
    /// The graph of `obstacles` (in practice the grown ones) inside the box `[min, max]` (the free
    /// region).
    pub fn new(obstacles: Vec<ConvexPolygon>, min: Vec2, max: Vec2) -> VisibilityGraph {
        let mut g = VisibilityGraph {
            obstacles,
            min,
            max,
            nodes: Vec::new(),
            edges: Vec::new(),
        };
        let mut nodes = Vec::new();
        for (c, o) in g.obstacles.iter().enumerate() {
            for &v in o.vertices() {
                let inside_other = g
                    .obstacles
                    .iter()
                    .enumerate()
                    .any(|(d, q)| d != c && q.signed_distance(v) < -CLEARANCE);
                if g.in_box(v) && !inside_other {
                    nodes.push(v);
                }
            }
        }
        let n = nodes.len();
        let mut edges = vec![Vec::new(); n];
        for a in 0..n {
            for b in (a + 1)..n {
                if g.visible(nodes[a], nodes[b]) {
                    let d = (nodes[b] - nodes[a]).norm();
                    edges[a].push((b, d));
                    edges[b].push((a, d));
                }
            }
        }
        g.nodes = nodes;
        g.edges = edges;
        g
    }

    /// The obstacles.
    pub fn obstacles(&self) -> &[ConvexPolygon] {
        &self.obstacles
    }

    /// The corners the graph has as nodes.
    pub fn nodes(&self) -> &[Vec2] {
        &self.nodes
    }

    fn in_box(&self, p: Vec2) -> bool {
        let tol = CLEARANCE;
        p.x >= self.min.x - tol
            && p.x <= self.max.x + tol
            && p.y >= self.min.y - tol
            && p.y <= self.max.y + tol
    }

    /// Whether the segment `[a, b]` enters the interior of `poly` deeper than [`CLEARANCE`].
    pub fn segment_enters(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> bool {
        let Some((t0, t1)) = segment_clip(a, b, poly) else {
            return false;
        };
        // The clipped part is a chord of the convex polygon: it reaches the interior exactly when
        // its middle does (a chord along a face, or a single corner, stays on the boundary).
        let mid = a + (b - a) * ((t0 + t1) / 2.0);
        (t1 - t0) * (b - a).norm() > CLEARANCE && poly.signed_distance(mid) < -CLEARANCE
    }

    /// Whether `a` and `b` see each other: both in the box and the segment enters no obstacle.
    pub fn visible(&self, a: Vec2, b: Vec2) -> bool {
        self.in_box(a)
            && self.in_box(b)
            && !self
                .obstacles
                .iter()
                .any(|o| VisibilityGraph::segment_enters(a, b, o))
    }

    /// The shortest path from `from` to `to` around the obstacles, `None` if the goal cannot be
    /// reached (or an end lies outside the box).
    pub fn shortest_path(&self, from: Vec2, to: Vec2) -> Option<Path> {
        if !(self.in_box(from) && self.in_box(to)) {
            return None;
        }
        if self.visible(from, to) {
            return Some(Path::through(vec![from, to]));
        }
        // Dijkstra over the corners; node n is the start, n + 1 the goal.
        let n = self.nodes.len();
        let point = |i: usize| match i {
            i if i < n => self.nodes[i],
            i if i == n => from,
            _ => to,
        };
        let from_sees: Vec<(usize, f64)> = (0..n)
            .filter(|&i| self.visible(from, self.nodes[i]))
            .map(|i| (i, (self.nodes[i] - from).norm()))
            .collect();
        let sees_goal: Vec<bool> = (0..n).map(|i| self.visible(self.nodes[i], to)).collect();
        let mut dist = vec![f64::INFINITY; n + 2];
        let mut prev = vec![usize::MAX; n + 2];
        let mut heap = BinaryHeap::new();
        dist[n] = 0.0;
        heap.push(Entry(0.0, n));
        while let Some(Entry(d, u)) = heap.pop() {
            if d > dist[u] {
                continue;
            }
            if u == n + 1 {
                break;
            }
            let next: Vec<(usize, f64)> = if u == n {
                from_sees.clone()
            } else {
                let mut e = self.edges[u].clone();
                if sees_goal[u] {
                    e.push((n + 1, (to - self.nodes[u]).norm()));
                }
                e
            };
            for (v, w) in next {
                let nd = d + w;
                if nd < dist[v] {
                    dist[v] = nd;
                    prev[v] = u;
                    heap.push(Entry(nd, v));
                }
            }
        }
        if !dist[n + 1].is_finite() {
            return None;
        }
        let mut idx = vec![n + 1];
        let mut u = n + 1;
        while u != n {
            u = prev[u];
            idx.push(u);
        }
        idx.reverse();
        Some(Path::through(idx.into_iter().map(point).collect()))
    }

    /// The length of [`VisibilityGraph::shortest_path`] (infinite if there is none).
    pub fn distance(&self, from: Vec2, to: Vec2) -> f64 {
        self.shortest_path(from, to)
            .map_or(f64::INFINITY, |p| p.length)
    }
}

/// A heap entry ordered by smallest distance first.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::padded_square;
    use proptest::prelude::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    /// Whether every segment of `path` stays out of the interior of every obstacle.
    fn avoids(path: &Path, obstacles: &[ConvexPolygon]) -> bool {
        path.points.windows(2).all(|w| {
            obstacles
                .iter()
                .all(|o| !VisibilityGraph::segment_enters(w[0], w[1], o))
        })
    }

    /// A maze of walls grown by the paper's padded body (side 0.338 m): from the bottom left the
    /// only way to the top right winds through three gaps.
    fn maze() -> (Vec<ConvexPolygon>, Vec2, Vec2) {
        let body = padded_square(0.338).expect("body");
        let walls = [
            ConvexPolygon::from_box(1.0, 0.0, 1.2, 3.0),
            ConvexPolygon::from_box(2.2, 1.0, 2.4, 4.0),
            ConvexPolygon::from_box(3.4, 0.0, 3.6, 3.0),
            ConvexPolygon::from_box(1.6, 3.3, 2.0, 3.6),
        ];
        let grown = walls
            .into_iter()
            .map(|w| w.expect("wall").minkowski_sum(&body))
            .collect();
        (grown, v(0.169, 0.169), v(4.831, 3.831))
    }

    #[test]
    fn the_terminal_cost_path_winds_through_the_maze_around_the_grown_walls() {
        let (grown, min, max) = maze();
        let g = VisibilityGraph::new(grown.clone(), min, max);
        let (start, goal) = (v(0.5, 0.5), v(4.5, 0.5));
        let path = g
            .shortest_path(start, goal)
            .expect("the maze has a way through");
        assert!(avoids(&path, &grown), "{path:?}");
        // No segment may cut a grown wall: every point sampled along it is outside them all.
        for w in path.points.windows(2) {
            for t in 0..=200 {
                let p = w[0] + (w[1] - w[0]) * (t as f64 / 200.0);
                for o in &grown {
                    assert!(o.signed_distance(p) > -1e-7, "{p:?} inside {o:?}");
                }
                assert!(p.x >= min.x - 1e-9 && p.x <= max.x + 1e-9);
                assert!(p.y >= min.y - 1e-9 && p.y <= max.y + 1e-9);
            }
        }
        // Over the first wall (its grown top is at y = 3.169), under the second (bottom 0.831),
        // over the third: far longer than the straight 4 m.
        assert!(path.length > 4.0 + 2.0 * 2.4, "{}", path.length);
        let top = path.points.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        assert!(top >= 3.169 - 1e-9, "{path:?}");
        // A shorter path exists only through a wall: the straight segment is blocked.
        assert!(!g.visible(start, goal));
        // The path's length is that of its points.
        assert!((Path::through(path.points.clone()).length - path.length).abs() < 1e-12);
    }

    #[test]
    fn a_goal_walled_in_has_no_path() {
        let (mut grown, min, max) = maze();
        // Close the gap under the second wall.
        grown.push(ConvexPolygon::from_box(2.0, 0.0, 2.6, 1.2).expect("plug"));
        let g = VisibilityGraph::new(grown, min, max);
        assert!(g.shortest_path(v(0.5, 0.5), v(4.5, 0.5)).is_none());
        assert_eq!(g.distance(v(0.5, 0.5), v(4.5, 0.5)), f64::INFINITY);
        // Outside the box: no path.
        assert!(g.shortest_path(v(-1.0, 0.5), v(0.5, 0.5)).is_none());
    }

    #[test]
    fn segments_along_faces_and_through_corners_are_clear() {
        let sq = ConvexPolygon::from_box(0.0, 0.0, 1.0, 1.0).expect("square");
        assert!(!VisibilityGraph::segment_enters(
            v(0.0, 0.0),
            v(1.0, 0.0),
            &sq
        ));
        // Through the corner (0, 0) only: the diagonal x + y = 0 touches the square there.
        assert!(!VisibilityGraph::segment_enters(
            v(-1.0, 1.0),
            v(1.0, -1.0),
            &sq
        ));
        assert!(VisibilityGraph::segment_enters(
            v(-1.0, 0.5),
            v(2.0, 0.5),
            &sq
        ));
        assert!(VisibilityGraph::segment_enters(
            v(0.5, 0.5),
            v(0.6, 0.6),
            &sq
        ));
    }

    proptest! {
        /// Around random boxes, every path found stays out of them, and is no shorter than the
        /// straight line.
        #[test]
        fn paths_avoid_random_boxes(
            boxes in proptest::collection::vec((0.2f64..4.0, 0.2f64..4.0, 0.1f64..1.2, 0.1f64..1.2), 0..5),
            a in (0.0f64..5.0, 0.0f64..5.0),
            b in (0.0f64..5.0, 0.0f64..5.0),
        ) {
            let obstacles: Vec<ConvexPolygon> = boxes
                .iter()
                .filter_map(|&(x, y, w, h)| ConvexPolygon::from_box(x, y, x + w, y + h).ok())
                .collect();
            let (a, b) = (v(a.0, a.1), v(b.0, b.1));
            prop_assume!(obstacles.iter().all(|o| o.signed_distance(a) > 1e-6 && o.signed_distance(b) > 1e-6));
            let g = VisibilityGraph::new(obstacles.clone(), v(0.0, 0.0), v(5.0, 5.0));
            if let Some(path) = g.shortest_path(a, b) {
                prop_assert!(avoids(&path, &obstacles));
                prop_assert!(path.length >= (b - a).norm() - 1e-9);
                prop_assert_eq!(path.points[0], a);
                prop_assert_eq!(*path.points.last().unwrap(), b);
            }
        }
    }
}
