//! Moving bodies, exactly: how deep a segment runs inside a convex polygon (a body swept along one straight step against a grown obstacle) and the closest approach of two squares moving on quadratic paths over the same step.
//!
//! A robot of the plan drives the straight segment r(k) → r(k+1) with its speed changing
//! linearly, so its position over the step is a quadratic Bézier curve in the step fraction
//! λ ∈ [0, 1] ([`QuadraticPath`]). The axis-aligned square of side s swept along a segment
//! overlaps a convex obstacle iff the segment meets the obstacle grown by the square (Minkowski
//! sum), and it overlaps it by the depth [`segment_penetration`] measures. Two squares of side s
//! overlap at λ iff the Chebyshev norm of their relative position is below s; the relative
//! position of two quadratic paths is one quadratic path, and
//! [`QuadraticPath::min_chebyshev_norm`] finds its exact minimum over the step.

use super::{ConvexPolygon, Vec2};

fn finite(p: Vec2) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// How deep the segment `[a, b]` runs inside the convex polygon: the largest depth
/// `min_f (h_f − n_f·p)` over the points `p` of the segment (the distance from `p` to the
/// polygon's boundary when `p` is inside, see [`ConvexPolygon::signed_distance`]), and the
/// parameter `t ∈ [0, 1]` of the deepest point `a + t(b − a)`.
///
/// Positive: the segment enters the polygon that deep; 0: it touches; negative: it misses
/// (then the value is minus a lower bound of the gap, not the distance). Exact up to rounding:
/// the depth is a concave piecewise-linear function of t, maximised at an end or where two
/// faces' depths are equal, and every such point is evaluated. NaN input gives `(NaN, 0)`.
///
/// ```
/// use rccs_model::geometry::{segment_penetration, ConvexPolygon, Vec2};
/// // A 0.3 m wall crossed by a 0.88 m step: the centre line runs 0.15 m deep at the wall's middle.
/// let wall = ConvexPolygon::from_box(1.0, 0.0, 1.3, 2.0)?;
/// let (depth, t) = segment_penetration(Vec2::new(0.71, 1.0), Vec2::new(1.59, 1.0), &wall);
/// assert!((depth - 0.15).abs() < 1e-12);
/// assert!(((0.71 + 0.88 * t) - 1.15).abs() < 1e-12);
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
pub fn segment_penetration(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> (f64, f64) {
    if !(finite(a) && finite(b)) {
        return (f64::NAN, 0.0);
    }
    let d = b - a;
    // depth_f(t) = c_f − t·m_f
    let lines: Vec<(f64, f64)> = poly
        .half_spaces()
        .iter()
        .map(|h| (h.offset - h.normal.dot(&a), h.normal.dot(&d)))
        .collect();
    let depth = |t: f64| {
        lines
            .iter()
            .map(|&(c, m)| c - t * m)
            .fold(f64::INFINITY, f64::min)
    };
    let mut best = (depth(0.0), 0.0);
    let mut consider = |t: f64| {
        if (0.0..=1.0).contains(&t) {
            let v = depth(t);
            if v > best.0 {
                best = (v, t);
            }
        }
    };
    consider(1.0);
    for (f, &(cf, mf)) in lines.iter().enumerate() {
        for &(cg, mg) in &lines[f + 1..] {
            let dm = mf - mg;
            if dm != 0.0 {
                consider((cf - cg) / dm);
            }
        }
    }
    best
}

/// A quadratic Bézier path `p(λ) = (1−λ)²p0 + 2λ(1−λ)p1 + λ²p2`, λ ∈ [0, 1]: the position over
/// one step of a robot whose speed changes linearly (p0 = r(k), p2 = r(k+1), p1 = r(k) +
/// ξ(k)T/2 · (cos ψ, sin ψ)), or, as a difference of two such paths, the relative position of
/// two robots over the same step.
///
/// ```
/// use rccs_model::geometry::{QuadraticPath, Vec2};
/// // From rest with a constant acceleration: a quarter of the way at half time.
/// let p = QuadraticPath::new(Vec2::new(0.0, 0.0), Vec2::new(0.0, 0.0), Vec2::new(0.4, 0.0));
/// assert!((p.at(0.5) - Vec2::new(0.1, 0.0)).norm() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadraticPath {
    /// Start point (λ = 0).
    pub p0: Vec2,
    /// Middle control point: the tangent at λ = 0 is `2(p1 − p0)`.
    pub p1: Vec2,
    /// End point (λ = 1).
    pub p2: Vec2,
}

impl QuadraticPath {
    /// The path with these control points.
    pub fn new(p0: Vec2, p1: Vec2, p2: Vec2) -> Self {
        QuadraticPath { p0, p1, p2 }
    }

    /// A point that does not move.
    pub fn fixed(p: Vec2) -> Self {
        QuadraticPath::new(p, p, p)
    }

    /// The segment `a → b` driven at constant speed.
    pub fn uniform(a: Vec2, b: Vec2) -> Self {
        QuadraticPath::new(a, (a + b) / 2.0, b)
    }

    /// The point at step fraction `lambda`.
    pub fn at(&self, lambda: f64) -> Vec2 {
        let m = 1.0 - lambda;
        self.p0 * (m * m) + self.p1 * (2.0 * lambda * m) + self.p2 * (lambda * lambda)
    }

    /// `self − other`, point by point (the position of `self` relative to `other`).
    pub fn relative_to(&self, other: &QuadraticPath) -> QuadraticPath {
        QuadraticPath::new(self.p0 - other.p0, self.p1 - other.p1, self.p2 - other.p2)
    }

    /// Power-basis coefficients `(A, B, C)` of each coordinate: `x(λ) = Aλ² + Bλ + C`.
    fn coefficients(&self) -> [(f64, f64, f64); 2] {
        let c = |a: f64, b: f64, c: f64| (a - 2.0 * b + c, 2.0 * (b - a), a);
        [
            c(self.p0.x, self.p1.x, self.p2.x),
            c(self.p0.y, self.p1.y, self.p2.y),
        ]
    }

    /// The exact minimum over λ ∈ [0, 1] of the Chebyshev norm `max(|x(λ)|, |y(λ)|)`, and a λ
    /// where it is attained.
    ///
    /// Two axis-aligned squares of side s whose relative position is this path overlap at λ
    /// iff the norm is below s, so `s − min` is the deepest overlap over the step. The norm is
    /// piecewise one of ±x, ±y (quadratics), with pieces changing where a coordinate is 0 or
    /// where |x| = |y|; its minimum is at an end, at such a change, or where x' or y' is 0, and
    /// every such λ is evaluated. NaN input gives `(NaN, 0)`.
    ///
    /// ```
    /// use rccs_model::geometry::{QuadraticPath, Vec2};
    /// // Relay 2 waits at the origin; relay 1 drives from (-0.381, 0.22) to (0.381, -0.22):
    /// // their centres coincide at mid-step.
    /// let rel = QuadraticPath::uniform(Vec2::new(-0.381, 0.22), Vec2::new(0.381, -0.22));
    /// let (m, lambda) = rel.min_chebyshev_norm();
    /// assert!(m.abs() < 1e-12 && (lambda - 0.5).abs() < 1e-12);
    /// ```
    pub fn min_chebyshev_norm(&self) -> (f64, f64) {
        if !(finite(self.p0) && finite(self.p1) && finite(self.p2)) {
            return (f64::NAN, 0.0);
        }
        let [(ax, bx, cx), (ay, by, cy)] = self.coefficients();
        let norm = |l: f64| {
            let p = self.at(l);
            p.x.abs().max(p.y.abs())
        };
        let mut candidates = vec![0.0, 1.0];
        unit_roots(ax, bx, cx, &mut candidates);
        unit_roots(ay, by, cy, &mut candidates);
        unit_roots(0.0, 2.0 * ax, bx, &mut candidates);
        unit_roots(0.0, 2.0 * ay, by, &mut candidates);
        unit_roots(ax - ay, bx - by, cx - cy, &mut candidates);
        unit_roots(ax + ay, bx + by, cx + cy, &mut candidates);
        candidates
            .into_iter()
            .map(|l| (norm(l), l))
            .fold(
                (f64::INFINITY, 0.0),
                |best, c| if c.0 < best.0 { c } else { best },
            )
    }
}

/// Pushes the real roots in [0, 1] of `aλ² + bλ + c` (linear or constant when `a` or `a`
/// and `b` are 0; a constant has no root to add). Numerically stable form of the quadratic
/// formula.
fn unit_roots(a: f64, b: f64, c: f64, out: &mut Vec<f64>) {
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return;
    }
    let mut push = |t: f64| {
        if t.is_finite() && (0.0..=1.0).contains(&t) {
            out.push(t);
        }
    };
    if a.abs() <= 1e-14 * scale {
        if b != 0.0 {
            push(-c / b);
        }
        return;
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        // No real root; the nearest approach of the parabola to 0 is at its vertex, which the
        // caller covers through the derivative's root.
        return;
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q != 0.0 {
        push(q / a);
        push(c / q);
    } else {
        // b = 0 and disc = 0 (then c = 0): a double root at 0.
        push(0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::tests::arb_polygon;
    use proptest::prelude::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    #[test]
    fn penetration_of_a_crossing_a_grazing_and_a_missing_segment() {
        let b = ConvexPolygon::from_box(0.0, 0.0, 1.0, 1.0).unwrap();
        // Through the middle: 0.5 deep at the centre.
        let (d, t) = segment_penetration(v(-1.0, 0.5), v(2.0, 0.5), &b);
        assert!((d - 0.5).abs() < 1e-15);
        assert!((t - 0.5).abs() < 1e-15);
        // Along the top edge: touching.
        let (d, _) = segment_penetration(v(-1.0, 1.0), v(2.0, 1.0), &b);
        assert!(d.abs() < 1e-15);
        // Above it: negative.
        let (d, _) = segment_penetration(v(-1.0, 1.5), v(2.0, 1.5), &b);
        assert!(d < 0.0);
        // Ending inside: deepest at the end point.
        let (d, t) = segment_penetration(v(-1.0, 0.5), v(0.25, 0.5), &b);
        assert!((d - 0.25).abs() < 1e-15);
        assert_eq!(t, 1.0);
        // Cutting a corner diagonally.
        let (d, _) = segment_penetration(v(0.8, 1.2), v(1.2, 0.8), &b);
        assert!((d - 0.0).abs() < 1e-12, "{d}");
        let (d, _) = segment_penetration(v(0.7, 1.1), v(1.1, 0.7), &b);
        assert!((d - 0.1).abs() < 1e-12, "{d}");
        // A point.
        let (d, t) = segment_penetration(v(0.2, 0.3), v(0.2, 0.3), &b);
        assert!((d - 0.2).abs() < 1e-15);
        assert_eq!(t, 0.0);
        assert!(segment_penetration(v(f64::NAN, 0.0), v(0.0, 0.0), &b)
            .0
            .is_nan());
    }

    #[test]
    fn chebyshev_minimum_of_paths() {
        // Passing beside at constant speed: closest when level, 0.4 apart in y.
        let p = QuadraticPath::uniform(v(-1.0, 0.4), v(1.0, 0.4));
        let (m, l) = p.min_chebyshev_norm();
        assert!(
            (m - 0.4).abs() < 1e-15 && (0.3..=0.7).contains(&l),
            "{m} {l}"
        );
        // Same displacement, different timing: one robot decelerates from 0.22 m/s to rest, the
        // one ahead starts from rest; both drive 0.44 m in 4 s. They start and end 0.4 m apart
        // and are 0.18 m apart at mid-step.
        let t = 4.0;
        let behind = QuadraticPath::new(v(0.0, 0.0), v(0.22 * t / 2.0, 0.0), v(0.44, 0.0));
        let ahead = QuadraticPath::new(v(0.4, 0.0), v(0.4, 0.0), v(0.84, 0.0));
        let rel = ahead.relative_to(&behind);
        assert!((rel.p0.x - 0.4).abs() < 1e-15 && (rel.p2.x - 0.4).abs() < 1e-15);
        let (m, l) = rel.min_chebyshev_norm();
        assert!((m - 0.18).abs() < 1e-12, "{m}");
        assert!((l - 0.5).abs() < 1e-12);
        // A diagonal pass: |x| = |y| decides.
        let rel = QuadraticPath::uniform(v(-1.0, 0.5), v(1.0, -0.3));
        let (m, _) = rel.min_chebyshev_norm();
        let dense = (0..=100_000)
            .map(|k| {
                let p = rel.at(k as f64 / 100_000.0);
                p.x.abs().max(p.y.abs())
            })
            .fold(f64::INFINITY, f64::min);
        assert!(m <= dense + 1e-15 && m >= dense - 1e-4, "{m} {dense}");
        // A fixed point.
        assert_eq!(
            QuadraticPath::fixed(v(0.3, -0.5)).min_chebyshev_norm().0,
            0.5
        );
        assert!(QuadraticPath::fixed(v(f64::NAN, 0.0))
            .min_chebyshev_norm()
            .0
            .is_nan());
    }

    #[test]
    fn roots() {
        let mut r = Vec::new();
        unit_roots(1.0, -1.0, 0.1875, &mut r); // (λ − 0.25)(λ − 0.75)
        r.sort_by(f64::total_cmp);
        assert!((r[0] - 0.25).abs() < 1e-15 && (r[1] - 0.75).abs() < 1e-15);
        let mut r = Vec::new();
        unit_roots(0.0, 2.0, -1.0, &mut r);
        assert_eq!(r, vec![0.5]);
        let mut r = Vec::new();
        unit_roots(0.0, 0.0, 1.0, &mut r);
        unit_roots(1.0, 0.0, 1.0, &mut r);
        unit_roots(1.0, 0.0, -4.0, &mut r); // ±2, outside [0, 1]
        assert!(r.is_empty());
    }

    fn arb_point() -> impl Strategy<Value = Vec2> {
        (-6.0..6.0f64, -6.0..6.0f64).prop_map(|(x, y)| v(x, y))
    }

    proptest! {
        #[test]
        fn prop_penetration_agrees_with_dense_sampling(
            poly in arb_polygon(), a in arb_point(), b in arb_point(),
        ) {
            const SAMPLES: usize = 2000;
            let (depth, t) = segment_penetration(a, b, &poly);
            let at = |t: f64| a + (b - a) * t;
            let sampled = (0..=SAMPLES)
                .map(|k| -poly.signed_distance(at(k as f64 / SAMPLES as f64)))
                .fold(f64::NEG_INFINITY, f64::max);
            // The depth is 1-Lipschitz in the point: the exact maximum lies between the best
            // sample and the best sample plus half a sampling step.
            let step = (b - a).norm() / SAMPLES as f64;
            prop_assert!(depth >= sampled - 1e-12, "{depth} < {sampled}");
            prop_assert!(depth <= sampled + step / 2.0 + 1e-12, "{depth} > {sampled}");
            // It is attained where it says.
            prop_assert!((-poly.signed_distance(at(t)) - depth).abs() < 1e-9);
            // Positive depth <=> the segment meets the interior (a sample strictly inside, or
            // the clip interval).
            if depth > step {
                prop_assert!(crate::geometry::segment_intersects_polygon(a, b, &poly));
            }
            if depth < -1e-12 {
                prop_assert!(!crate::geometry::segment_intersects_polygon(a, b, &poly));
            }
        }

        #[test]
        fn prop_chebyshev_minimum_agrees_with_dense_sampling(
            p0 in arb_point(), p1 in arb_point(), p2 in arb_point(),
        ) {
            const SAMPLES: usize = 4000;
            let path = QuadraticPath::new(p0, p1, p2);
            let (m, l) = path.min_chebyshev_norm();
            let norm = |l: f64| { let p = path.at(l); p.x.abs().max(p.y.abs()) };
            let sampled = (0..=SAMPLES)
                .map(|k| norm(k as f64 / SAMPLES as f64))
                .fold(f64::INFINITY, f64::min);
            // |p'| <= 2 max(|p1 − p0|, |p2 − p1|): the norm changes by at most that per unit λ.
            let speed = 2.0 * (p1 - p0).norm().max((p2 - p1).norm());
            prop_assert!(m <= sampled + 1e-12, "{m} > {sampled}");
            prop_assert!(m >= sampled - speed / (2.0 * SAMPLES as f64) - 1e-12, "{m} < {sampled}");
            prop_assert!((0.0..=1.0).contains(&l));
            prop_assert!((norm(l) - m).abs() < 1e-12);
        }

        #[test]
        fn prop_moving_squares_overlap_iff_some_instant_overlaps(
            a0 in arb_point(), a2 in arb_point(), b0 in arb_point(), b2 in arb_point(),
            fa in 0.0..1.0f64, fb in 0.0..1.0f64, side in 0.1..1.5f64,
        ) {
            // Two robots on straight segments, each with its own timing (the middle control
            // point anywhere on its segment: any linear change of speed).
            let a = QuadraticPath::new(a0, a0 + (a2 - a0) * fa, a2);
            let b = QuadraticPath::new(b0, b0 + (b2 - b0) * fb, b2);
            let rel = b.relative_to(&a);
            let (m, _) = rel.min_chebyshev_norm();
            let overlap = side - m;
            const SAMPLES: usize = 4000;
            let sampled = (0..=SAMPLES)
                .map(|k| {
                    let l = k as f64 / SAMPLES as f64;
                    let (pa, pb) = (a.at(l), b.at(l));
                    // The two squares' overlap straight from their corners.
                    let ox = (pa.x.min(pb.x) + side / 2.0) - (pa.x.max(pb.x) - side / 2.0);
                    let oy = (pa.y.min(pb.y) + side / 2.0) - (pa.y.max(pb.y) - side / 2.0);
                    ox.min(oy)
                })
                .fold(f64::NEG_INFINITY, f64::max);
            let speed = 2.0 * (rel.p1 - rel.p0).norm().max((rel.p2 - rel.p1).norm());
            prop_assert!(overlap >= sampled - 1e-12);
            prop_assert!(overlap <= sampled + speed / (2.0 * SAMPLES as f64) + 1e-12);
        }
    }
}
