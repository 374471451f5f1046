//! An occupancy grid of the free space for the generator's plausibility checks: which cells a
//! robot centre may occupy (inside the free region, outside every grown obstacle), connectivity,
//! and shortest paths around the grown obstacles (8-connected Dijkstra without corner cutting).
//!
//! Cells are at most 0.25 m wide while a grown obstacle is at least the padded body side (0.338 m
//! with the paper's values) thick, so no path can jump through an obstacle between two cell
//! centres. Path lengths overestimate the true shortest path by at most the octile error (about
//! 8 %) plus a cell; they guide the placement of targets and the choice of N̄, never a proof.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::geometry::{ConvexPolygon, Vec2};
use crate::scenario::Region;

/// Largest cell side (m): below the thinnest grown obstacle, so paths cannot leak through one.
pub const MAX_CELL: f64 = 0.25;
/// Smallest cell side (m).
pub const MIN_CELL: f64 = 0.05;
/// About this many cells in the region (the side adapts between [`MIN_CELL`] and [`MAX_CELL`]).
const TARGET_CELLS: f64 = 1_200.0;

/// The free-space grid.
#[derive(Debug, Clone)]
pub struct Grid {
    origin: Vec2,
    cell: f64,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

/// A Dijkstra queue entry (min-heap on the distance).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    dist: f64,
    cell: usize,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .dist
            .total_cmp(&self.dist)
            .then_with(|| other.cell.cmp(&self.cell))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Grid {
    /// The grid of `region` for robot centres: a cell is free when its centre lies in `free`
    /// (the region shrunk by half the padded body) and outside every polygon of `grown`.
    pub fn new(region: &Region, free: &Region, grown: &[ConvexPolygon]) -> Grid {
        let area = (region.width() * region.height()).max(0.0);
        let cell = (area / TARGET_CELLS).sqrt().clamp(MIN_CELL, MAX_CELL);
        // Both sides are at most 50 m (checked by the generator), so these are small numbers.
        let nx = ((region.width() / cell).ceil() as usize).max(1);
        let ny = ((region.height() / cell).ceil() as usize).max(1);
        let mut grid = Grid {
            origin: region.min,
            cell,
            nx,
            ny,
            free: vec![false; nx * ny],
        };
        for j in 0..ny {
            for i in 0..nx {
                let c = grid.centre(j * nx + i);
                grid.free[j * nx + i] = free.contains(c, 0.0);
            }
        }
        for g in grown {
            grid.block(g);
        }
        grid
    }

    /// The cell side (m).
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// Marks every cell whose centre is not strictly outside `grown` as blocked.
    pub fn block(&mut self, grown: &ConvexPolygon) {
        let (lo, hi) = grown.bounding_box();
        let (i0, j0) = self.index_floor(lo);
        let (i1, j1) = self.index_floor(hi);
        for j in j0..=j1.min(self.ny - 1) {
            for i in i0..=i1.min(self.nx - 1) {
                let k = j * self.nx + i;
                if self.free[k] && grown.signed_distance(self.centre(k)) <= 1e-9 {
                    self.free[k] = false;
                }
            }
        }
    }

    fn index_floor(&self, p: Vec2) -> (usize, usize) {
        let f = |v: f64, n: usize| -> usize {
            if v.is_finite() && v > 0.0 {
                // Clamped to the grid: a float far beyond it saturates the cast.
                ((v / self.cell).floor() as usize).min(n - 1)
            } else {
                0
            }
        };
        (
            f(p.x - self.origin.x, self.nx),
            f(p.y - self.origin.y, self.ny),
        )
    }

    /// The centre of cell `k`.
    pub fn centre(&self, k: usize) -> Vec2 {
        let (i, j) = (k % self.nx, k / self.nx);
        self.origin + Vec2::new((i as f64 + 0.5) * self.cell, (j as f64 + 0.5) * self.cell)
    }

    /// Whether cell `k` is free.
    pub fn is_free(&self, k: usize) -> bool {
        self.free.get(k).copied().unwrap_or(false)
    }

    /// Every free cell.
    pub fn free_cells(&self) -> Vec<usize> {
        (0..self.free.len()).filter(|&k| self.free[k]).collect()
    }

    /// The free cell nearest `p` among the cell containing it and its eight neighbours.
    pub fn cell_of(&self, p: Vec2) -> Option<usize> {
        let (i, j) = self.index_floor(p);
        let mut best: Option<(f64, usize)> = None;
        for dj in -1i64..=1 {
            for di in -1i64..=1 {
                let (ci, cj) = (i as i64 + di, j as i64 + dj);
                if ci < 0 || cj < 0 || ci >= self.nx as i64 || cj >= self.ny as i64 {
                    continue;
                }
                // Non-negative and below nx, ny.
                let k = cj as usize * self.nx + ci as usize;
                if !self.free[k] {
                    continue;
                }
                let d = (self.centre(k) - p).norm();
                if best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, k));
                }
            }
        }
        best.map(|(_, k)| k)
    }

    /// The free cells whose centres lie in `poly`.
    pub fn cells_in(&self, poly: &ConvexPolygon) -> Vec<usize> {
        let (lo, hi) = poly.bounding_box();
        let (i0, j0) = self.index_floor(lo);
        let (i1, j1) = self.index_floor(hi);
        let mut out = Vec::new();
        for j in j0..=j1 {
            for i in i0..=i1 {
                let k = j * self.nx + i;
                if self.free[k] && poly.contains(self.centre(k), 0.0) {
                    out.push(k);
                }
            }
        }
        out
    }

    /// Shortest path lengths (m) from cell `source` to every cell (infinite when unreachable),
    /// moving to the 8 neighbours; a diagonal move needs both cells beside it free.
    pub fn distances(&self, source: usize) -> Vec<f64> {
        let mut dist = vec![f64::INFINITY; self.free.len()];
        if !self.is_free(source) {
            return dist;
        }
        let diag = self.cell * std::f64::consts::SQRT_2;
        let mut heap = BinaryHeap::new();
        dist[source] = 0.0;
        heap.push(Entry {
            dist: 0.0,
            cell: source,
        });
        let (nx, ny) = (self.nx as i64, self.ny as i64);
        while let Some(Entry { dist: d, cell }) = heap.pop() {
            if d > dist[cell] {
                continue;
            }
            let (i, j) = ((cell % self.nx) as i64, (cell / self.nx) as i64);
            for (di, dj) in [
                (1, 0),
                (-1, 0),
                (0, 1),
                (0, -1),
                (1, 1),
                (1, -1),
                (-1, 1),
                (-1, -1),
            ] {
                let (ci, cj) = (i + di, j + dj);
                if ci < 0 || cj < 0 || ci >= nx || cj >= ny {
                    continue;
                }
                let idx = |a: i64, b: i64| (b * nx + a) as usize;
                let k = idx(ci, cj);
                if !self.free[k] {
                    continue;
                }
                let step = if di != 0 && dj != 0 {
                    if !(self.free[idx(ci, j)] && self.free[idx(i, cj)]) {
                        continue;
                    }
                    diag
                } else {
                    self.cell
                };
                let nd = d + step;
                if nd < dist[k] {
                    dist[k] = nd;
                    heap.push(Entry { dist: nd, cell: k });
                }
            }
        }
        dist
    }

    /// Which cells are reachable from cell `source` (4-connected flood fill: the same components
    /// as [`Grid::distances`], whose diagonal moves need both cells beside them free).
    pub fn reachable(&self, source: usize) -> Vec<bool> {
        let mut seen = vec![false; self.free.len()];
        if !self.is_free(source) {
            return seen;
        }
        let mut stack = vec![source];
        seen[source] = true;
        while let Some(k) = stack.pop() {
            let (i, j) = (k % self.nx, k / self.nx);
            let mut visit = |n: usize| {
                if self.free[n] && !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            };
            if i > 0 {
                visit(k - 1);
            }
            if i + 1 < self.nx {
                visit(k + 1);
            }
            if j > 0 {
                visit(k - self.nx);
            }
            if j + 1 < self.ny {
                visit(k + self.nx);
            }
        }
        seen
    }

    /// The number of free cells.
    pub fn free_count(&self) -> usize {
        self.free.iter().filter(|&&f| f).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn region(w: f64, h: f64) -> Region {
        Region {
            min: Vec2::new(0.0, 0.0),
            max: Vec2::new(w, h),
        }
    }

    #[test]
    fn open_floor_distances_are_close_to_euclidean() {
        let r = region(4.0, 3.0);
        let g = Grid::new(&r, &r.shrunk(0.169), &[]);
        let a = g.cell_of(Vec2::new(0.5, 0.5)).unwrap();
        let b = g.cell_of(Vec2::new(3.5, 2.5)).unwrap();
        let d = g.distances(a)[b];
        let e = (g.centre(a) - g.centre(b)).norm();
        assert!(d >= e - 1e-9 && d <= 1.09 * e, "{d} vs {e}");
    }

    #[test]
    fn a_wall_is_walked_around_and_a_closed_one_seals() {
        let r = region(4.0, 3.0);
        let body = crate::geometry::padded_square(0.338).unwrap();
        // A wall from the bottom to y = 2.4: the path goes over its top.
        let wall = ConvexPolygon::from_box(1.9, 0.0, 2.1, 2.4).unwrap();
        let g = Grid::new(&r, &r.shrunk(0.169), &[wall.minkowski_sum(&body)]);
        let a = g.cell_of(Vec2::new(1.0, 0.5)).unwrap();
        let b = g.cell_of(Vec2::new(3.0, 0.5)).unwrap();
        let d = g.distances(a)[b];
        // Up to y ≈ 2.6 and back down on both sides: about 2 · 2.1 + 2 m.
        assert!(d > 5.0 && d < 7.0, "{d}");
        // A wall across the whole height seals the right half off.
        let full = ConvexPolygon::from_box(1.9, 0.0, 2.1, 3.0).unwrap();
        let g = Grid::new(&r, &r.shrunk(0.169), &[full.minkowski_sum(&body)]);
        let a = g.cell_of(Vec2::new(1.0, 0.5)).unwrap();
        let b = g.cell_of(Vec2::new(3.0, 0.5)).unwrap();
        assert!(g.distances(a)[b].is_infinite());
    }
}
