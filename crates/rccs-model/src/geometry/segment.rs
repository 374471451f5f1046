//! Exact segment vs convex polygon tests (Cyrus–Beck clipping and distances): the verifier's line-of-sight judge.

use super::polygon::point_segment_distance;
use super::{ConvexPolygon, Vec2};

fn finite(p: Vec2) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// Exact segment vs convex polygon (closed sets; touching counts as intersecting).
///
/// Cyrus–Beck: the parameter interval `[t0, t1] ⊆ [0, 1]` of the points `a + t(b - a)` that lie
/// in `poly`, or `None` if the segment and the polygon are disjoint. A zero-length segment
/// (`a == b`) is the point `a`: `Some((0.0, 1.0))` if it lies in `poly`. Exact up to
/// floating-point rounding (no tolerance is added); non-finite input gives `None`.
///
/// ```
/// use rccs_model::geometry::{segment_clip, ConvexPolygon, Vec2};
/// let wall = ConvexPolygon::from_box(1.0, -1.0, 2.0, 1.0)?;
/// let (t0, t1) = segment_clip(Vec2::new(0.0, 0.0), Vec2::new(4.0, 0.0), &wall).unwrap();
/// assert_eq!((t0, t1), (0.25, 0.5));
/// assert!(segment_clip(Vec2::new(0.0, 2.0), Vec2::new(4.0, 2.0), &wall).is_none());
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
pub fn segment_clip(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> Option<(f64, f64)> {
    if !(finite(a) && finite(b)) {
        return None;
    }
    let dir = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for h in poly.half_spaces() {
        // Inside this half-plane iff num - t * den >= 0.
        let num = h.offset - h.normal.dot(&a);
        let den = h.normal.dot(&dir);
        if den == 0.0 {
            if num < 0.0 {
                return None; // parallel to the edge and outside it
            }
        } else {
            let t = num / den;
            if den > 0.0 {
                t1 = t1.min(t); // leaving through this edge
            } else {
                t0 = t0.max(t); // entering through this edge
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some((t0, t1))
}

/// Whether the closed segment `[a, b]` meets the closed polygon (touching counts).
///
/// ```
/// use rccs_model::geometry::{segment_intersects_polygon, ConvexPolygon, Vec2};
/// let wall = ConvexPolygon::from_box(1.0, -1.0, 2.0, 1.0)?;
/// // Grazing the corner (1, 1) counts as blocked.
/// assert!(segment_intersects_polygon(Vec2::new(0.0, 2.0), Vec2::new(2.0, 0.0), &wall));
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
pub fn segment_intersects_polygon(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> bool {
    segment_clip(a, b, poly).is_some()
}

/// Exact Euclidean distance between the closed segment `[a, b]` and the polygon, 0 if they meet.
///
/// For disjoint convex sets the minimum is attained at an endpoint against the polygon or at a
/// polygon vertex against the segment. NaN for non-finite input.
///
/// ```
/// use rccs_model::geometry::{segment_polygon_distance, ConvexPolygon, Vec2};
/// let wall = ConvexPolygon::from_box(1.0, -1.0, 2.0, 1.0)?;
/// let d = segment_polygon_distance(Vec2::new(0.0, 3.0), Vec2::new(4.0, 3.0), &wall);
/// assert!((d - 2.0).abs() < 1e-15);
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
pub fn segment_polygon_distance(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    if !(finite(a) && finite(b)) {
        return f64::NAN;
    }
    if segment_intersects_polygon(a, b, poly) {
        return 0.0;
    }
    poly.vertices()
        .iter()
        .map(|&v| point_segment_distance(v, a, b))
        .fold(poly.distance(a).min(poly.distance(b)), f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::tests::arb_polygon;
    use proptest::prelude::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    fn unit_box() -> ConvexPolygon {
        ConvexPolygon::from_box(0.0, 0.0, 1.0, 1.0).unwrap()
    }

    #[test]
    fn crossing_and_disjoint() {
        let p = unit_box();
        assert_eq!(
            segment_clip(v(-1.0, 0.5), v(3.0, 0.5), &p),
            Some((0.25, 0.5))
        );
        assert_eq!(
            segment_clip(v(3.0, 0.5), v(-1.0, 0.5), &p),
            Some((0.5, 0.75))
        );
        assert_eq!(segment_clip(v(-1.0, 2.0), v(3.0, 2.0), &p), None);
        assert_eq!(segment_polygon_distance(v(-1.0, 2.0), v(3.0, 2.0), &p), 1.0);
        // Ends before reaching the box.
        assert_eq!(segment_clip(v(-2.0, 0.5), v(-0.5, 0.5), &p), None);
        assert_eq!(
            segment_polygon_distance(v(-2.0, 0.5), v(-0.5, 0.5), &p),
            0.5
        );
        // Diagonal line passing near a corner: distance to the corner (1, 1).
        let d = segment_polygon_distance(v(1.0, 3.0), v(3.0, 1.0), &p);
        assert!((d - 2f64.sqrt()).abs() < 1e-15);
        // Entirely inside.
        assert_eq!(segment_clip(v(0.2, 0.2), v(0.8, 0.7), &p), Some((0.0, 1.0)));
        assert_eq!(segment_polygon_distance(v(0.2, 0.2), v(0.8, 0.7), &p), 0.0);
        // One end inside.
        let (t0, t1) = segment_clip(v(0.5, 0.5), v(2.5, 0.5), &p).unwrap();
        assert_eq!(t0, 0.0);
        assert!((t1 - 0.25).abs() < 1e-15);
    }

    #[test]
    fn touching_counts() {
        let p = unit_box();
        // Along an edge.
        assert!(segment_intersects_polygon(v(-1.0, 1.0), v(2.0, 1.0), &p));
        assert_eq!(
            segment_clip(v(-1.0, 1.0), v(2.0, 1.0), &p),
            Some((1.0 / 3.0, 2.0 / 3.0))
        );
        // Through a corner only.
        assert!(segment_intersects_polygon(v(0.0, 2.0), v(2.0, 0.0), &p));
        // Ending exactly on an edge.
        assert!(segment_intersects_polygon(v(-1.0, 0.5), v(0.0, 0.5), &p));
        assert_eq!(
            segment_clip(v(-1.0, 0.5), v(0.0, 0.5), &p),
            Some((1.0, 1.0))
        );
        // Just missing.
        assert!(!segment_intersects_polygon(
            v(-1.0, 0.5),
            v(-1e-12, 0.5),
            &p
        ));
        assert!(!segment_intersects_polygon(
            v(-1.0, 1.0 + 1e-12),
            v(2.0, 1.0 + 1e-12),
            &p
        ));
        let d = segment_polygon_distance(v(-1.0, 1.0 + 1e-9), v(2.0, 1.0 + 1e-9), &p);
        assert!((d - 1e-9).abs() < 1e-15);
    }

    #[test]
    fn zero_length_segment_is_a_point() {
        let p = unit_box();
        assert_eq!(segment_clip(v(0.5, 0.5), v(0.5, 0.5), &p), Some((0.0, 1.0)));
        assert_eq!(segment_clip(v(1.0, 1.0), v(1.0, 1.0), &p), Some((0.0, 1.0)));
        assert_eq!(segment_clip(v(2.0, 0.5), v(2.0, 0.5), &p), None);
        assert_eq!(segment_polygon_distance(v(2.0, 0.5), v(2.0, 0.5), &p), 1.0);
        assert_eq!(segment_polygon_distance(v(0.5, 0.5), v(0.5, 0.5), &p), 0.0);
    }

    #[test]
    fn non_finite_input() {
        let p = unit_box();
        assert_eq!(segment_clip(v(f64::NAN, 0.5), v(0.5, 0.5), &p), None);
        assert!(!segment_intersects_polygon(
            v(0.5, 0.5),
            v(f64::INFINITY, 0.5),
            &p
        ));
        assert!(segment_polygon_distance(v(f64::NAN, 0.5), v(0.5, 0.5), &p).is_nan());
    }

    #[test]
    fn thin_wall_blocks_link() {
        // The paper mission's 0.3 m wall: a link passing through it is blocked, one passing
        // above it is not.
        let wall = ConvexPolygon::from_box(1.4, 0.0, 1.7, 1.3).unwrap();
        assert!(segment_intersects_polygon(v(0.9, 0.5), v(2.2, 0.4), &wall));
        assert!(segment_intersects_polygon(v(0.9, 2.2), v(2.2, 0.4), &wall)); // clips the top
        assert!(!segment_intersects_polygon(v(0.9, 2.2), v(2.2, 1.8), &wall));
        let d = segment_polygon_distance(v(0.9, 2.2), v(2.2, 1.8), &wall);
        // Nearest point: the wall's top-right corner (1.7, 1.3) against the segment.
        let u = (v(2.2, 1.8) - v(0.9, 2.2)).normalize();
        let w = v(1.7, 1.3) - v(0.9, 2.2);
        assert!((d - (w.x * u.y - w.y * u.x).abs()).abs() < 1e-12);
    }

    proptest! {
        #[test]
        fn prop_segment_agrees_with_dense_sampling(
            poly in arb_polygon(),
            ax in -6.0..6.0f64, ay in -6.0..6.0f64,
            bx in -6.0..6.0f64, by in -6.0..6.0f64,
        ) {
            let (a, b) = (v(ax, ay), v(bx, by));
            const SAMPLES: usize = 400;
            let pts: Vec<Vec2> = (0..=SAMPLES).map(|k| a + (b - a) * (k as f64 / SAMPLES as f64)).collect();
            let hit = segment_intersects_polygon(a, b, &poly);
            let dist = segment_polygon_distance(a, b, &poly);
            prop_assert!(dist >= 0.0);
            prop_assert_eq!(hit, dist == 0.0);
            // A sample strictly inside => intersects.
            if pts.iter().any(|&p| poly.signed_distance(p) < -1e-9) {
                prop_assert!(hit);
            }
            // Exact distance > 1e-9 => no sample inside.
            if dist > 1e-9 {
                prop_assert!(pts.iter().all(|&p| !poly.contains(p, 0.0)));
            }
            // The exact distance bounds the sampled ones: below, and within half a step.
            let sampled = pts.iter().map(|&p| poly.distance(p)).fold(f64::INFINITY, f64::min);
            let step = (b - a).norm() / SAMPLES as f64;
            prop_assert!(dist <= sampled + 1e-12);
            prop_assert!(dist >= sampled - step / 2.0 - 1e-12);
            // The clipped interval is inside the polygon, and its ends are on the boundary
            // unless they are segment ends.
            if let Some((t0, t1)) = segment_clip(a, b, &poly) {
                prop_assert!((0.0..=1.0).contains(&t0) && t0 <= t1 && t1 <= 1.0);
                let scale = 1e-9 * (1.0 + (b - a).norm());
                for t in [t0, 0.5 * (t0 + t1), t1] {
                    prop_assert!(poly.contains(a + (b - a) * t, scale));
                }
                for (k, &p) in pts.iter().enumerate() {
                    let t = k as f64 / SAMPLES as f64;
                    if t < t0 - 1e-9 || t > t1 + 1e-9 {
                        prop_assert!(poly.signed_distance(p) > -1e-9);
                    }
                }
            }
        }
    }
}
