//! Convex polygons and half-planes: validated construction, vertex <-> half-space conversion, distances, Minkowski sums, Pontryagin differences and intersections.

use super::{GeometryError, Vec2};
use serde::{Deserialize, Serialize};

/// Relative tolerance of the degeneracy checks: an edge shorter than `REL_TOL` times the polygon's
/// size is a repeated vertex, and a corner whose turn has `|sin| <= REL_TOL` is collinear.
const REL_TOL: f64 = 1e-9;

/// Two half-plane normals with `|sin(angle)| <= PARALLEL_TOL` are treated as parallel.
const PARALLEL_TOL: f64 = 1e-12;

/// 2-D cross product (z component of `a × b`).
#[inline]
pub(crate) fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Distance from `p` to the closed segment `[a, b]` (a point when `a == b`).
pub(crate) fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    if len2 <= 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&d) / len2).clamp(0.0, 1.0);
    (p - (a + d * t)).norm()
}

fn all_finite(points: &[Vec2]) -> bool {
    points.iter().all(|p| p.x.is_finite() && p.y.is_finite())
}

/// Length of the bounding-box diagonal of `points` (0 for fewer than two distinct points).
fn extent(points: &[Vec2]) -> f64 {
    let Some(first) = points.first() else {
        return 0.0;
    };
    let (mut lo, mut hi) = (*first, *first);
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (hi - lo).norm()
}

/// Twice the signed area (shoelace), computed relative to the first vertex for accuracy.
fn twice_signed_area(v: &[Vec2]) -> f64 {
    let Some(&o) = v.first() else {
        return 0.0;
    };
    (1..v.len().saturating_sub(1))
        .map(|i| cross(v[i] - o, v[i + 1] - o))
        .sum()
}

/// `sin` of the turn at vertex `i` (positive: left turn), `None` if an adjacent edge has zero length.
fn turn_sin(v: &[Vec2], i: usize) -> Option<(f64, f64)> {
    let n = v.len();
    let e_in = v[i] - v[(i + n - 1) % n];
    let e_out = v[(i + 1) % n] - v[i];
    let l = e_in.norm() * e_out.norm();
    if l > 0.0 {
        Some((cross(e_in, e_out) / l, e_in.dot(&e_out) / l))
    } else {
        None
    }
}

/// Checks that `v` is a strictly convex, counter-clockwise, simple polygon.
fn check_vertices(v: &[Vec2]) -> Result<(), GeometryError> {
    let n = v.len();
    if n < 3 {
        return Err(GeometryError::TooFewVertices { count: n });
    }
    if !all_finite(v) {
        return Err(GeometryError::NonFinite);
    }
    let scale = extent(v);
    if !(scale > 0.0 && scale.is_finite()) {
        return Err(GeometryError::Degenerate);
    }
    if (0..n).any(|i| (v[(i + 1) % n] - v[i]).norm() <= REL_TOL * scale) {
        return Err(GeometryError::Degenerate);
    }
    let area2 = twice_signed_area(v);
    if area2.abs() <= REL_TOL * scale * scale {
        return Err(GeometryError::Degenerate);
    }
    if area2 < 0.0 {
        return Err(GeometryError::Clockwise);
    }
    let mut total_turn = 0.0;
    for i in 0..n {
        let (s, c) = turn_sin(v, i).ok_or(GeometryError::Degenerate)?;
        if s.abs() <= REL_TOL {
            return Err(GeometryError::Degenerate);
        }
        if s < 0.0 {
            return Err(GeometryError::NotConvex { vertex: i });
        }
        total_turn += s.atan2(c);
    }
    // A simple convex polygon turns by exactly 2π; a star polygon by 4π or more.
    if total_turn > 3.0 * std::f64::consts::PI {
        return Err(GeometryError::SelfIntersecting);
    }
    Ok(())
}

/// Removes (near-)repeated and (near-)collinear or reflex vertices until none is left, so that
/// the result passes [`check_vertices`] whenever it still has an area.
fn clean(mut v: Vec<Vec2>) -> Vec<Vec2> {
    loop {
        let n = v.len();
        if n < 3 {
            return v;
        }
        let scale = extent(&v);
        if let Some(i) = (0..n).find(|&i| (v[i] - v[(i + n - 1) % n]).norm() <= REL_TOL * scale) {
            v.remove(i);
            continue;
        }
        if let Some(i) = (0..n).find(|&i| turn_sin(&v, i).is_none_or(|(s, _)| s <= REL_TOL)) {
            v.remove(i);
            continue;
        }
        return v;
    }
}

/// Andrew's monotone chain: the convex hull of `points`, counter-clockwise, without collinear
/// points, starting at the lexicographically smallest point.
fn monotone_chain(points: &[Vec2]) -> Vec<Vec2> {
    let mut pts: Vec<Vec2> = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<Vec2> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Vec2>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2 {
                let a = hull[hull.len() - 2];
                let b = hull[hull.len() - 1];
                if cross(b - a, p - b) <= 0.0 {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(p);
        }
        hull.pop(); // the last point is the first of the other chain
    }
    hull
}

/// Half-plane `normal · z <= offset`, normal of unit length.
///
/// ```
/// use rccs_model::geometry::{HalfSpace, Vec2};
/// let h = HalfSpace::new(Vec2::new(0.0, 2.0), 4.0)?; // 2y <= 4, i.e. y <= 2
/// assert_eq!(h.normal, Vec2::new(0.0, 1.0));
/// assert_eq!(h.offset, 2.0);
/// assert_eq!(h.signed_distance(Vec2::new(5.0, 3.0)), 1.0);
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HalfSpace {
    /// Outward unit normal.
    #[serde(with = "super::serde_vec2")]
    pub normal: Vec2,
    /// Offset: the boundary line is `normal · z = offset`.
    pub offset: f64,
}

impl HalfSpace {
    /// The half-plane `normal · z <= offset`, rescaled so that the normal has unit length
    /// (the offset is divided by the same factor).
    ///
    /// Errors: [`GeometryError::NonFinite`], [`GeometryError::ZeroNormal`].
    pub fn new(normal: Vec2, offset: f64) -> Result<Self, GeometryError> {
        if !(normal.x.is_finite() && normal.y.is_finite() && offset.is_finite()) {
            return Err(GeometryError::NonFinite);
        }
        let len = normal.norm();
        if !(len > 0.0 && len.is_finite()) {
            return Err(GeometryError::ZeroNormal);
        }
        Ok(Self {
            normal: normal / len,
            offset: offset / len,
        })
    }

    /// `normal · p - offset`: the signed distance to the boundary line, `<= 0` inside.
    pub fn signed_distance(&self, p: Vec2) -> f64 {
        self.normal.dot(&p) - self.offset
    }

    /// Whether `p` lies in the closed half-plane grown by `tol`.
    pub fn contains(&self, p: Vec2, tol: f64) -> bool {
        self.signed_distance(p) <= tol
    }

    /// The same half-plane with its boundary moved inward by `d` (outward for `d < 0`).
    pub fn shifted_inward(&self, d: f64) -> Self {
        Self {
            normal: self.normal,
            offset: self.offset - d,
        }
    }
}

/// Serialised form of a [`ConvexPolygon`]; deserialisation goes through validation.
#[derive(Serialize, Deserialize)]
struct PolygonRepr {
    #[serde(with = "super::serde_vec2_seq")]
    vertices: Vec<Vec2>,
}

impl From<ConvexPolygon> for PolygonRepr {
    fn from(p: ConvexPolygon) -> Self {
        Self {
            vertices: p.vertices,
        }
    }
}

impl TryFrom<PolygonRepr> for ConvexPolygon {
    type Error = GeometryError;
    fn try_from(r: PolygonRepr) -> Result<Self, GeometryError> {
        ConvexPolygon::from_vertices(r.vertices)
    }
}

/// Convex polygon, vertices counter-clockwise, strictly convex (no repeated / collinear vertices).
///
/// Invariants (checked by every constructor): at least three finite vertices, counter-clockwise,
/// every corner a strict left turn, boundary winding once. Serialised as
/// `{"vertices": [[x, y], ...]}`; deserialisation validates like [`ConvexPolygon::from_vertices`].
///
/// ```
/// use rccs_model::geometry::{ConvexPolygon, Vec2};
/// let tri = ConvexPolygon::from_vertices(vec![
///     Vec2::new(0.0, 0.0),
///     Vec2::new(2.0, 0.0),
///     Vec2::new(0.0, 2.0),
/// ])?;
/// assert_eq!(tri.area(), 2.0);
/// assert!(tri.contains(Vec2::new(0.5, 0.5), 0.0));
/// assert_eq!(tri.distance(Vec2::new(-1.0, 0.0)), 1.0);
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PolygonRepr", into = "PolygonRepr")]
pub struct ConvexPolygon {
    vertices: Vec<Vec2>,
}

impl ConvexPolygon {
    /// The polygon with these vertices, which must be counter-clockwise and strictly convex.
    ///
    /// Errors: [`GeometryError::TooFewVertices`], [`GeometryError::NonFinite`],
    /// [`GeometryError::Degenerate`] (zero area, repeated or collinear consecutive vertices),
    /// [`GeometryError::Clockwise`] (negative signed area),
    /// [`GeometryError::NotConvex`] (first vertex with a right turn),
    /// [`GeometryError::SelfIntersecting`] (a star polygon).
    pub fn from_vertices(v: Vec<Vec2>) -> Result<Self, GeometryError> {
        check_vertices(&v)?;
        Ok(Self { vertices: v })
    }

    /// Like [`ConvexPolygon::from_vertices`], but a clockwise list is accepted and reversed
    /// (keeping `v[0]` as the first vertex: `v0, v_{n-1}, ..., v1`).
    ///
    /// ```
    /// use rccs_model::geometry::{ConvexPolygon, Vec2};
    /// let cw = vec![Vec2::new(0.0, 0.0), Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0)];
    /// let p = ConvexPolygon::from_vertices_any_orientation(cw)?;
    /// assert_eq!(p.vertices()[1], Vec2::new(1.0, 0.0));
    /// # Ok::<(), rccs_model::geometry::GeometryError>(())
    /// ```
    pub fn from_vertices_any_orientation(mut v: Vec<Vec2>) -> Result<Self, GeometryError> {
        if v.len() >= 3 && all_finite(&v) && twice_signed_area(&v) < 0.0 {
            v[1..].reverse();
        }
        Self::from_vertices(v)
    }

    /// The convex hull of a point cloud (any order, duplicates and interior points allowed).
    /// The first vertex is the lexicographically smallest (by `x`, then `y`).
    ///
    /// Errors: [`GeometryError::NonFinite`], [`GeometryError::TooFewVertices`] (fewer than three
    /// distinct points), [`GeometryError::Degenerate`] (all points (nearly) collinear).
    pub fn convex_hull(points: &[Vec2]) -> Result<Self, GeometryError> {
        if !all_finite(points) {
            return Err(GeometryError::NonFinite);
        }
        let hull = monotone_chain(points);
        if hull.len() < 3 {
            let distinct = hull.len();
            return Err(if distinct < 3 && points.len() < 3 {
                GeometryError::TooFewVertices { count: distinct }
            } else {
                GeometryError::Degenerate
            });
        }
        let cleaned = clean(hull);
        check_vertices(&cleaned).map_err(|e| match e {
            GeometryError::TooFewVertices { .. } => GeometryError::Degenerate,
            other => other,
        })?;
        Ok(Self { vertices: cleaned })
    }

    /// The axis-aligned box `[xmin, xmax] × [ymin, ymax]`, vertices counter-clockwise from
    /// `(xmin, ymin)`.
    ///
    /// Errors: [`GeometryError::NonFinite`], [`GeometryError::InvalidBox`] (`xmin >= xmax` or
    /// `ymin >= ymax`), [`GeometryError::Degenerate`] (a side negligible against the other).
    pub fn from_box(xmin: f64, ymin: f64, xmax: f64, ymax: f64) -> Result<Self, GeometryError> {
        if ![xmin, ymin, xmax, ymax].iter().all(|c| c.is_finite()) {
            return Err(GeometryError::NonFinite);
        }
        if xmin >= xmax || ymin >= ymax {
            return Err(GeometryError::InvalidBox {
                xmin,
                ymin,
                xmax,
                ymax,
            });
        }
        Self::from_vertices(vec![
            Vec2::new(xmin, ymin),
            Vec2::new(xmax, ymin),
            Vec2::new(xmax, ymax),
            Vec2::new(xmin, ymax),
        ])
    }

    /// The bounded intersection of the half-planes (their normals need not be unit; each is
    /// rescaled). Redundant half-planes are dropped: the result has one edge per non-redundant
    /// half-plane, counter-clockwise, and its edge 0 lies on the first non-redundant half-plane of
    /// `h` (so `from_half_spaces(&p.half_spaces())` gives back `p`'s vertices in `p`'s order).
    ///
    /// Errors: [`GeometryError::NonFinite`]; [`GeometryError::Unbounded`] if the normals do not
    /// positively span the plane (checked first, from the normals alone, so an unbounded
    /// arrangement is reported as unbounded even if it is also empty);
    /// [`GeometryError::Empty`] if the intersection is empty or has no interior (a point or a
    /// segment). A half-plane with a zero normal is ignored if `offset >= 0` (the whole plane)
    /// and makes the result empty otherwise.
    ///
    /// ```
    /// use rccs_model::geometry::{ConvexPolygon, HalfSpace, Vec2};
    /// let h = [
    ///     HalfSpace::new(Vec2::new(-1.0, 0.0), 0.0)?, // x >= 0
    ///     HalfSpace::new(Vec2::new(0.0, -1.0), 0.0)?, // y >= 0
    ///     HalfSpace::new(Vec2::new(1.0, 1.0), 1.0)?,  // x + y <= 1
    /// ];
    /// let tri = ConvexPolygon::from_half_spaces(&h)?;
    /// assert_eq!(tri.vertices().len(), 3);
    /// assert!((tri.area() - 0.5).abs() < 1e-12);
    /// # Ok::<(), rccs_model::geometry::GeometryError>(())
    /// ```
    pub fn from_half_spaces(h: &[HalfSpace]) -> Result<Self, GeometryError> {
        let mut hs: Vec<HalfSpace> = Vec::with_capacity(h.len());
        for s in h {
            if !(s.normal.x.is_finite() && s.normal.y.is_finite() && s.offset.is_finite()) {
                return Err(GeometryError::NonFinite);
            }
            let len = s.normal.norm();
            if len > 0.0 {
                hs.push(HalfSpace {
                    normal: s.normal / len,
                    offset: s.offset / len,
                });
            } else if s.offset < 0.0 {
                return Err(GeometryError::Empty);
            }
        }
        // Bounded iff the normal directions leave no angular gap of pi or more.
        let mut angles: Vec<f64> = hs.iter().map(|s| s.normal.y.atan2(s.normal.x)).collect();
        angles.sort_by(f64::total_cmp);
        if angles.len() < 3 {
            return Err(GeometryError::Unbounded);
        }
        let max_gap = angles.windows(2).map(|w| w[1] - w[0]).fold(
            angles[0] + std::f64::consts::TAU - angles[angles.len() - 1],
            f64::max,
        );
        if max_gap >= std::f64::consts::PI - PARALLEL_TOL {
            return Err(GeometryError::Unbounded);
        }
        let offset_scale = hs.iter().fold(0.0_f64, |m, s| m.max(s.offset.abs()));
        let mut points = Vec::new();
        for i in 0..hs.len() {
            for j in (i + 1)..hs.len() {
                let (a, b) = (hs[i], hs[j]);
                let det = cross(a.normal, b.normal);
                if det.abs() <= PARALLEL_TOL {
                    continue;
                }
                let x = Vec2::new(
                    (a.offset * b.normal.y - a.normal.y * b.offset) / det,
                    (a.normal.x * b.offset - a.offset * b.normal.x) / det,
                );
                if !(x.x.is_finite() && x.y.is_finite()) {
                    continue;
                }
                let tol = 1e-10 * offset_scale.max(x.amax()).max(f64::MIN_POSITIVE);
                if hs.iter().all(|s| s.signed_distance(x) <= tol) {
                    points.push(x);
                }
            }
        }
        let mut poly = Self::convex_hull(&points).map_err(|_| GeometryError::Empty)?;
        // Start with the edge of the first non-redundant input half-plane, so that the edges
        // follow the input order (cyclically) and round trips keep the vertex order.
        let edges = poly.half_spaces();
        let first = hs.iter().find_map(|s| {
            edges.iter().position(|e| {
                (e.normal - s.normal).norm() <= 1e-9
                    && (e.offset - s.offset).abs() <= 1e-9 * (1.0 + s.offset.abs())
            })
        });
        if let Some(e) = first {
            poly.vertices.rotate_left(e);
        }
        Ok(poly)
    }

    /// Wraps a vertex list without any check (crate-internal fallback paths only; callers must
    /// pass at least three vertices).
    pub(crate) fn from_raw(vertices: Vec<Vec2>) -> Self {
        Self { vertices }
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    /// Number of vertices (= number of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always `false` (a polygon has at least three vertices); provided for API symmetry.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Edge `e` as `(vertices[e], vertices[e + 1 mod n])`, for `e` in `0..n`.
    pub fn edges(&self) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
        let n = self.vertices.len();
        (0..n).map(move |e| (self.vertices[e], self.vertices[(e + 1) % n]))
    }

    /// One half-plane per edge: edge `e` from `vertices[e]` to `vertices[e + 1 mod n]`, outward
    /// unit normal, offset so that the edge lies on the boundary line.
    ///
    /// ```
    /// use rccs_model::geometry::{ConvexPolygon, Vec2};
    /// let sq = ConvexPolygon::from_box(0.0, 0.0, 1.0, 1.0)?;
    /// let h = sq.half_spaces();
    /// assert_eq!(h[0].normal, Vec2::new(0.0, -1.0)); // bottom edge
    /// assert_eq!(h[1].normal, Vec2::new(1.0, 0.0));  // right edge, x <= 1
    /// assert_eq!(h[1].offset, 1.0);
    /// # Ok::<(), rccs_model::geometry::GeometryError>(())
    /// ```
    pub fn half_spaces(&self) -> Vec<HalfSpace> {
        self.edges()
            .map(|(a, b)| {
                let d = b - a;
                let normal = Vec2::new(d.y, -d.x) / d.norm();
                HalfSpace {
                    normal,
                    offset: normal.dot(&a),
                }
            })
            .collect()
    }

    /// Whether `p` lies in the closed polygon grown by `tol` along every edge normal
    /// (`signed_distance(p) <= tol`).
    pub fn contains(&self, p: Vec2, tol: f64) -> bool {
        self.signed_distance(p) <= tol
    }

    /// Whether every vertex of `self` lies in `other` (with tolerance), i.e. `self ⊆ other`.
    pub fn is_subset_of(&self, other: &ConvexPolygon, tol: f64) -> bool {
        self.vertices.iter().all(|&v| other.contains(v, tol))
    }

    /// Max over the edge half-planes of their signed distance: `<= 0` inside, where it is exactly
    /// minus the distance to the boundary; outside a lower bound of the true distance.
    pub fn signed_distance(&self, p: Vec2) -> f64 {
        self.edges()
            .map(|(a, b)| {
                let d = b - a;
                cross(d, p - a) / -d.norm()
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Exact Euclidean distance from `p` to the polygon, 0 inside.
    pub fn distance(&self, p: Vec2) -> f64 {
        if self.signed_distance(p) <= 0.0 {
            return 0.0;
        }
        self.edges()
            .map(|(a, b)| point_segment_distance(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// Area (positive).
    pub fn area(&self) -> f64 {
        0.5 * twice_signed_area(&self.vertices)
    }

    /// Centroid (centre of mass of the uniform polygon).
    pub fn centroid(&self) -> Vec2 {
        let o = self.vertices[0];
        let mut acc = Vec2::zeros();
        let mut a2 = 0.0;
        for i in 1..self.vertices.len() - 1 {
            let (p, q) = (self.vertices[i] - o, self.vertices[i + 1] - o);
            let c = cross(p, q);
            acc += (p + q) * c;
            a2 += c;
        }
        o + acc / (3.0 * a2)
    }

    /// Support function `max_v u · v` over the vertices.
    pub fn support(&self, u: Vec2) -> f64 {
        self.vertices
            .iter()
            .map(|v| u.dot(v))
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// A vertex attaining [`ConvexPolygon::support`] in direction `u` (the first one on ties).
    pub fn support_point(&self, u: Vec2) -> Vec2 {
        let mut best = self.vertices[0];
        for v in &self.vertices[1..] {
            if u.dot(v) > u.dot(&best) {
                best = *v;
            }
        }
        best
    }

    /// The polygon moved by `t`.
    pub fn translate(&self, t: Vec2) -> Self {
        Self {
            vertices: self.vertices.iter().map(|v| v + t).collect(),
        }
    }

    /// Minkowski sum `self ⊕ other = {a + b}` (e.g. an obstacle grown by the robot's body),
    /// computed as the convex hull of all vertex sums; parallel edges are merged.
    ///
    /// ```
    /// use rccs_model::geometry::{padded_square, ConvexPolygon};
    /// let tri = ConvexPolygon::from_vertices_any_orientation(vec![
    ///     [0.0, 0.0].into(), [1.0, 0.0].into(), [0.0, 1.0].into(),
    /// ])?;
    /// let grown = tri.minkowski_sum(&padded_square(0.2)?);
    /// assert_eq!(grown.vertices().len(), 5); // 3 + 4 edges, two pairs parallel
    /// # Ok::<(), rccs_model::geometry::GeometryError>(())
    /// ```
    pub fn minkowski_sum(&self, other: &ConvexPolygon) -> ConvexPolygon {
        let sums: Vec<Vec2> = self
            .vertices
            .iter()
            .flat_map(|a| other.vertices.iter().map(move |b| a + b))
            .collect();
        // The sum of two polygons with area has area, so the hull is valid; should rounding
        // ever break a check, the raw hull is still the right convex set.
        Self::convex_hull(&sums).unwrap_or_else(|_| Self::from_raw(monotone_chain(&sums)))
    }

    /// Pontryagin difference `P ~ B_d` with the disc of radius `d`: every edge moved inward by
    /// `d` (exact for a polygon: `p + B_d ⊆ P` iff `p` is at least `d` inside every edge line).
    /// Sides that vanish are dropped; the others keep their order, edge 0 being the first
    /// surviving side of `self` (when every side survives, edge `e` is edge `e` of `self` moved
    /// inward).
    ///
    /// Errors: [`GeometryError::NonFinite`], [`GeometryError::InvalidRadius`] (`d < 0`),
    /// [`GeometryError::Empty`] if nothing (with an interior) is left.
    ///
    /// ```
    /// use rccs_model::geometry::ConvexPolygon;
    /// let sq = ConvexPolygon::from_box(0.0, 0.0, 2.0, 2.0)?;
    /// assert!((sq.pontryagin_ball(0.5)?.area() - 1.0).abs() < 1e-12);
    /// assert!(sq.pontryagin_ball(1.0).is_err()); // a single point is left
    /// # Ok::<(), rccs_model::geometry::GeometryError>(())
    /// ```
    pub fn pontryagin_ball(&self, d: f64) -> Result<ConvexPolygon, GeometryError> {
        if !d.is_finite() {
            return Err(GeometryError::NonFinite);
        }
        if d < 0.0 {
            return Err(GeometryError::InvalidRadius { value: d });
        }
        if d == 0.0 {
            return Ok(self.clone());
        }
        let shifted: Vec<HalfSpace> = self
            .half_spaces()
            .iter()
            .map(|h| h.shifted_inward(d))
            .collect();
        Self::from_half_spaces(&shifted).map_err(|_| GeometryError::Empty)
    }

    /// Intersection of two polygons (Sutherland–Hodgman clipping); `None` if it is empty or has
    /// no interior (e.g. two boxes sharing only an edge).
    pub fn intersection(&self, other: &ConvexPolygon) -> Option<ConvexPolygon> {
        let mut poly = self.vertices.clone();
        for h in other.half_spaces() {
            let n = poly.len();
            if n == 0 {
                return None;
            }
            let mut out = Vec::with_capacity(n + 1);
            for i in 0..n {
                let (p, q) = (poly[i], poly[(i + 1) % n]);
                let (dp, dq) = (h.signed_distance(p), h.signed_distance(q));
                if dp <= 0.0 {
                    out.push(p);
                }
                if (dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0) {
                    let t = dp / (dp - dq);
                    out.push(p + (q - p) * t);
                }
            }
            poly = out;
        }
        Self::convex_hull(&poly).ok()
    }

    /// Axis-aligned bounding box `(min corner, max corner)`.
    pub fn bounding_box(&self) -> (Vec2, Vec2) {
        let mut lo = self.vertices[0];
        let mut hi = lo;
        for v in &self.vertices {
            lo = lo.inf(v);
            hi = hi.sup(v);
        }
        (lo, hi)
    }
}

/// The axis-aligned square of side `side` centred at the origin (a robot body, e.g. with
/// `side = robot_size + 2·safety_margin`).
///
/// Errors: [`GeometryError::NonFinite`], [`GeometryError::InvalidBox`] for `side <= 0`.
///
/// ```
/// use rccs_model::geometry::padded_square;
/// let body = padded_square(0.338)?;
/// assert!((body.area() - 0.338 * 0.338).abs() < 1e-15);
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
pub fn padded_square(side: f64) -> Result<ConvexPolygon, GeometryError> {
    let h = side / 2.0;
    ConvexPolygon::from_box(-h, -h, h, h)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use proptest::prelude::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    /// Whether `a` and `b` have the same vertices up to a cyclic shift (within `tol`).
    pub(crate) fn same_cycle(a: &[Vec2], b: &[Vec2], tol: f64) -> bool {
        a.len() == b.len()
            && (0..b.len())
                .any(|s| (0..a.len()).all(|i| (a[i] - b[(i + s) % b.len()]).norm() <= tol))
    }

    /// Random convex polygons: hulls of 3..10 random points in a box around a random centre.
    pub(crate) fn arb_polygon() -> impl Strategy<Value = ConvexPolygon> {
        (
            prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 3..10),
            (-3.0..3.0f64, -3.0..3.0f64),
            0.1..3.0f64,
        )
            .prop_filter_map("degenerate hull", |(pts, (cx, cy), s)| {
                let pts: Vec<Vec2> = pts
                    .iter()
                    .map(|&(x, y)| v(cx + s * x, cy + s * y))
                    .collect();
                ConvexPolygon::convex_hull(&pts)
                    .ok()
                    .filter(|p| p.area() > 1e-3 * s * s)
            })
    }

    #[test]
    fn ccw_square_accepted_and_cw_normalised() {
        let ccw = vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)];
        let p = ConvexPolygon::from_vertices(ccw.clone()).unwrap();
        assert_eq!(p.vertices(), &ccw[..]);
        assert_eq!(p.area(), 1.0);

        let cw = vec![v(0.0, 0.0), v(0.0, 1.0), v(1.0, 1.0), v(1.0, 0.0)];
        assert_eq!(
            ConvexPolygon::from_vertices(cw.clone()),
            Err(GeometryError::Clockwise)
        );
        let q = ConvexPolygon::from_vertices_any_orientation(cw).unwrap();
        assert_eq!(q.vertices(), &ccw[..]);
        // Already CCW input is left unchanged.
        let r = ConvexPolygon::from_vertices_any_orientation(ccw.clone()).unwrap();
        assert_eq!(r.vertices(), &ccw[..]);
    }

    #[test]
    fn convexity_and_degeneracy_checks() {
        // Reflex corner at vertex 3.
        let dart = vec![
            v(0.0, 0.0),
            v(2.0, 0.0),
            v(2.0, 2.0),
            v(1.0, 0.5),
            v(0.0, 2.0),
        ];
        assert_eq!(
            ConvexPolygon::from_vertices(dart.clone()),
            Err(GeometryError::NotConvex { vertex: 3 })
        );
        assert_eq!(
            ConvexPolygon::from_vertices_any_orientation(dart),
            Err(GeometryError::NotConvex { vertex: 3 })
        );
        // Collinear vertex.
        let col = vec![v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(1.0, 1.0)];
        assert_eq!(
            ConvexPolygon::from_vertices(col),
            Err(GeometryError::Degenerate)
        );
        // Repeated vertex.
        let rep = vec![v(0.0, 0.0), v(1.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)];
        assert_eq!(
            ConvexPolygon::from_vertices(rep),
            Err(GeometryError::Degenerate)
        );
        // All on a line.
        let line = vec![v(0.0, 0.0), v(1.0, 1.0), v(2.0, 2.0)];
        assert_eq!(
            ConvexPolygon::from_vertices_any_orientation(line),
            Err(GeometryError::Degenerate)
        );
        assert_eq!(
            ConvexPolygon::from_vertices(vec![v(0.0, 0.0), v(1.0, 0.0)]),
            Err(GeometryError::TooFewVertices { count: 2 })
        );
        assert_eq!(
            ConvexPolygon::from_vertices(vec![v(0.0, 0.0), v(1.0, f64::NAN), v(0.0, 1.0)]),
            Err(GeometryError::NonFinite)
        );
        // Pentagram: every turn to the left, winds twice.
        let star: Vec<Vec2> = (0..5)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_2 + 2.0 * std::f64::consts::TAU * k as f64 / 5.0;
                v(a.cos(), a.sin())
            })
            .collect();
        assert_eq!(
            ConvexPolygon::from_vertices(star),
            Err(GeometryError::SelfIntersecting)
        );
        // Boxes.
        assert!(matches!(
            ConvexPolygon::from_box(1.0, 0.0, 1.0, 2.0),
            Err(GeometryError::InvalidBox { .. })
        ));
        assert!(matches!(
            ConvexPolygon::from_box(2.0, 0.0, 1.0, 2.0),
            Err(GeometryError::InvalidBox { .. })
        ));
        assert_eq!(
            ConvexPolygon::from_box(0.0, 0.0, f64::INFINITY, 2.0),
            Err(GeometryError::NonFinite)
        );
        assert!(padded_square(0.0).is_err());
        assert!(padded_square(-1.0).is_err());
        assert_eq!(padded_square(f64::NAN), Err(GeometryError::NonFinite));
    }

    #[test]
    fn half_space_new_normalises_and_rejects() {
        let h = HalfSpace::new(v(3.0, 4.0), 10.0).unwrap();
        assert!((h.normal - v(0.6, 0.8)).norm() < 1e-15);
        assert!((h.offset - 2.0).abs() < 1e-15);
        assert!(h.contains(v(0.0, 0.0), 0.0));
        assert!(!h.contains(v(10.0, 0.0), 0.0));
        assert_eq!(
            HalfSpace::new(v(0.0, 0.0), 1.0),
            Err(GeometryError::ZeroNormal)
        );
        assert_eq!(
            HalfSpace::new(v(1.0, 0.0), f64::NAN),
            Err(GeometryError::NonFinite)
        );
    }

    #[test]
    fn vertex_half_space_round_trip() {
        let hex: Vec<Vec2> = (0..6)
            .map(|k| {
                let a = 0.3 + std::f64::consts::TAU * k as f64 / 6.0;
                v(1.0 + 2.0 * a.cos(), -0.5 + 1.5 * a.sin())
            })
            .collect();
        let p = ConvexPolygon::from_vertices(hex).unwrap();
        let h = p.half_spaces();
        assert_eq!(h.len(), 6);
        for (e, hs) in h.iter().enumerate() {
            assert!((hs.normal.norm() - 1.0).abs() < 1e-15);
            // Edge e lies on the boundary of half-space e, every other vertex strictly inside.
            for (i, &q) in p.vertices().iter().enumerate() {
                let s = hs.signed_distance(q);
                if i == e || i == (e + 1) % 6 {
                    assert!(s.abs() < 1e-12);
                } else {
                    assert!(s < -1e-3);
                }
            }
        }
        let back = ConvexPolygon::from_half_spaces(&h).unwrap();
        assert!(same_cycle(back.vertices(), p.vertices(), 1e-12));
        // Same order, not only the same cycle.
        for (a, b) in back.vertices().iter().zip(p.vertices()) {
            assert!((a - b).norm() < 1e-12);
        }
        // A redundant half-space changes nothing.
        let mut h2 = h.clone();
        h2.push(HalfSpace::new(v(1.0, 1.0), 100.0).unwrap());
        let back2 = ConvexPolygon::from_half_spaces(&h2).unwrap();
        assert!(same_cycle(back2.vertices(), p.vertices(), 1e-12));
    }

    #[test]
    fn from_half_spaces_errors() {
        let x_ge_0 = HalfSpace::new(v(-1.0, 0.0), 0.0).unwrap();
        let y_ge_0 = HalfSpace::new(v(0.0, -1.0), 0.0).unwrap();
        let x_le_1 = HalfSpace::new(v(1.0, 0.0), 1.0).unwrap();
        let y_le_1 = HalfSpace::new(v(0.0, 1.0), 1.0).unwrap();
        let x_le_m1 = HalfSpace::new(v(1.0, 0.0), -1.0).unwrap();
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0, x_le_1]),
            Err(GeometryError::Unbounded)
        );
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0]),
            Err(GeometryError::Unbounded)
        );
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[]),
            Err(GeometryError::Unbounded)
        );
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0, x_le_m1, y_le_1]),
            Err(GeometryError::Empty)
        );
        let sq = ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0, x_le_1, y_le_1]).unwrap();
        assert!((sq.area() - 1.0).abs() < 1e-15);
        // Zero-width strip: no interior.
        let x_le_0 = HalfSpace::new(v(1.0, 0.0), 0.0).unwrap();
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0, x_le_0, y_le_1]),
            Err(GeometryError::Empty)
        );
        let bad = HalfSpace {
            normal: v(f64::NAN, 0.0),
            offset: 0.0,
        };
        assert_eq!(
            ConvexPolygon::from_half_spaces(&[bad, x_ge_0, y_ge_0, x_le_1]),
            Err(GeometryError::NonFinite)
        );
        // Unnormalised normals are rescaled.
        let big = HalfSpace {
            normal: v(0.0, 2.0),
            offset: 2.0,
        };
        let sq2 = ConvexPolygon::from_half_spaces(&[x_ge_0, y_ge_0, x_le_1, big]).unwrap();
        assert!((sq2.area() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn convex_hull_of_cloud() {
        let pts = vec![
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(0.5, 0.0), // collinear on the hull: dropped
            v(1.0, 1.0),
            v(0.5, 0.5), // interior
            v(0.0, 1.0),
            v(0.0, 1.0), // duplicate
        ];
        let h = ConvexPolygon::convex_hull(&pts).unwrap();
        assert_eq!(
            h.vertices(),
            &[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)][..]
        );
        assert_eq!(
            ConvexPolygon::convex_hull(&[v(0.0, 0.0), v(1.0, 1.0), v(2.0, 2.0)]),
            Err(GeometryError::Degenerate)
        );
        assert_eq!(
            ConvexPolygon::convex_hull(&[v(0.0, 0.0), v(1.0, 1.0)]),
            Err(GeometryError::TooFewVertices { count: 2 })
        );
    }

    #[test]
    fn measures_and_distances() {
        let p = ConvexPolygon::from_box(1.0, 2.0, 3.0, 6.0).unwrap();
        assert_eq!(p.area(), 8.0);
        assert!((p.centroid() - v(2.0, 4.0)).norm() < 1e-15);
        assert_eq!(p.bounding_box(), (v(1.0, 2.0), v(3.0, 6.0)));
        assert_eq!(p.support(v(1.0, 1.0)), 9.0);
        assert_eq!(p.support_point(v(-1.0, -1.0)), v(1.0, 2.0));
        assert_eq!(p.signed_distance(v(2.0, 4.0)), -1.0);
        assert_eq!(p.signed_distance(v(2.0, 7.0)), 1.0);
        assert_eq!(p.distance(v(2.0, 4.0)), 0.0);
        // Corner region: signed distance is a lower bound, distance is exact.
        assert_eq!(p.signed_distance(v(6.0, 10.0)), 4.0);
        assert_eq!(p.distance(v(6.0, 10.0)), 5.0);
        assert!(p.contains(v(3.0, 6.0), 0.0));
        assert!(!p.contains(v(3.0 + 1e-6, 6.0), 0.0));
        assert!(p.contains(v(3.0 + 1e-6, 6.0), 1e-5));
        let t = p.translate(v(-1.0, -2.0));
        assert_eq!(t.bounding_box(), (v(0.0, 0.0), v(2.0, 4.0)));
        // Triangle centroid.
        let tri =
            ConvexPolygon::from_vertices(vec![v(0.0, 0.0), v(3.0, 0.0), v(0.0, 3.0)]).unwrap();
        assert!((tri.centroid() - v(1.0, 1.0)).norm() < 1e-15);
        assert_eq!(tri.len(), 3);
        assert!(!tri.is_empty());
    }

    #[test]
    fn minkowski_with_padded_robot_square() {
        // The paper mission: robot 0.178 m padded by 0.08 m on each side.
        let body = padded_square(0.178 + 2.0 * 0.08).unwrap();
        let wall = ConvexPolygon::from_box(1.4, 0.0, 1.7, 1.3).unwrap();
        let grown = wall.minkowski_sum(&body);
        let expect = ConvexPolygon::from_box(1.231, -0.169, 1.869, 1.469).unwrap();
        assert!(same_cycle(grown.vertices(), expect.vertices(), 1e-12));
        // A triangle grown by the square: 3 + 4 edges, with its two axis edges merged.
        let tri =
            ConvexPolygon::from_vertices(vec![v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)]).unwrap();
        let g = tri.minkowski_sum(&body);
        let h = 0.169;
        let expect = [
            v(-h, -h),
            v(1.0 + h, -h),
            v(1.0 + h, h),
            v(h, 1.0 + h),
            v(-h, 1.0 + h),
        ];
        assert!(same_cycle(g.vertices(), &expect, 1e-12));
        // Area = A + B + mixed term (perimeter-ish): for a square body of side s, area(P ⊕ S) =
        // area(P) + s·(width_x + width_y) + s².
        let s = 0.338;
        assert!((g.area() - (0.5 + s * 2.0 + s * s)).abs() < 1e-12);
    }

    #[test]
    fn pontryagin_with_ball() {
        let sq = ConvexPolygon::from_box(0.0, 0.0, 4.0, 2.0).unwrap();
        let s = sq.pontryagin_ball(0.5).unwrap();
        let expect = ConvexPolygon::from_box(0.5, 0.5, 3.5, 1.5).unwrap();
        assert!(same_cycle(s.vertices(), expect.vertices(), 1e-12));
        assert_eq!(sq.pontryagin_ball(0.0).unwrap(), sq);
        assert_eq!(sq.pontryagin_ball(1.0), Err(GeometryError::Empty));
        assert_eq!(sq.pontryagin_ball(5.0), Err(GeometryError::Empty));
        assert_eq!(
            sq.pontryagin_ball(-0.1),
            Err(GeometryError::InvalidRadius { value: -0.1 })
        );
        assert_eq!(sq.pontryagin_ball(f64::NAN), Err(GeometryError::NonFinite));
        // Equilateral triangle of side 2√3 has inradius 1: shrinking by d gives the similar
        // triangle with inradius 1 - d (same incentre).
        let r3 = 3f64.sqrt();
        let tri =
            ConvexPolygon::from_vertices(vec![v(-r3, -1.0), v(r3, -1.0), v(0.0, 2.0)]).unwrap();
        let t = tri.pontryagin_ball(0.25).unwrap();
        assert_eq!(t.len(), 3);
        let k = 0.75;
        assert!((t.area() - tri.area() * k * k).abs() < 1e-12);
        assert!(t.centroid().norm() < 1e-12);
        for &q in t.vertices() {
            assert!((tri.signed_distance(q) + 0.25).abs() < 1e-12);
        }
        assert_eq!(tri.pontryagin_ball(1.0 + 1e-9), Err(GeometryError::Empty));
        assert!(tri.pontryagin_ball(1.0 - 1e-6).is_ok());
    }

    #[test]
    fn pontryagin_regular_polygons_vanish_at_the_inradius() {
        for n in 3..12 {
            let verts: Vec<Vec2> = (0..n)
                .map(|k| {
                    let a = 0.1 + std::f64::consts::TAU * k as f64 / n as f64;
                    v(2.0 + 1.5 * a.cos(), -1.0 + 1.5 * a.sin())
                })
                .collect();
            let p = ConvexPolygon::from_vertices(verts).unwrap();
            let r = 1.5 * (std::f64::consts::PI / n as f64).cos();
            let s = p.pontryagin_ball(r * (1.0 - 1e-6)).unwrap();
            assert_eq!(s.len(), n);
            assert!((s.centroid() - v(2.0, -1.0)).norm() < 1e-9);
            let half = p.pontryagin_ball(r / 2.0).unwrap();
            let k: f64 = 0.5;
            assert!((half.area() - p.area() * k * k).abs() < 1e-12);
            assert_eq!(
                p.pontryagin_ball(r * (1.0 + 1e-6)),
                Err(GeometryError::Empty)
            );
        }
    }

    #[test]
    fn intersections() {
        let a = ConvexPolygon::from_box(0.0, 0.0, 2.0, 2.0).unwrap();
        let b = ConvexPolygon::from_box(1.0, 1.0, 3.0, 3.0).unwrap();
        let i = a.intersection(&b).unwrap();
        assert!((i.area() - 1.0).abs() < 1e-15);
        let c = ConvexPolygon::from_box(2.0, 0.0, 3.0, 2.0).unwrap(); // shares an edge only
        assert!(a.intersection(&c).is_none());
        let d = ConvexPolygon::from_box(5.0, 5.0, 6.0, 6.0).unwrap();
        assert!(a.intersection(&d).is_none());
        let inner = ConvexPolygon::from_box(0.5, 0.5, 1.0, 1.0).unwrap();
        assert_eq!(a.intersection(&inner).unwrap().area(), inner.area());
        assert_eq!(inner.intersection(&a).unwrap().area(), inner.area());
        // Diamond clipped by a square.
        let dia = ConvexPolygon::from_vertices(vec![
            v(1.0, -1.0),
            v(3.0, 1.0),
            v(1.0, 3.0),
            v(-1.0, 1.0),
        ])
        .unwrap();
        let j = a.intersection(&dia).unwrap();
        assert!((j.area() - 4.0).abs() < 1e-12, "{}", j.area());
    }

    #[test]
    fn serde_round_trip_validates() {
        let p = ConvexPolygon::from_box(0.0, 0.0, 1.0, 2.0).unwrap();
        let s = serde_json::to_string(&p).unwrap();
        assert_eq!(
            s,
            r#"{"vertices":[[0.0,0.0],[1.0,0.0],[1.0,2.0],[0.0,2.0]]}"#
        );
        let back: ConvexPolygon = serde_json::from_str(&s).unwrap();
        assert_eq!(back, p);
        let cw = r#"{"vertices":[[0.0,0.0],[0.0,2.0],[1.0,2.0],[1.0,0.0]]}"#;
        let err = serde_json::from_str::<ConvexPolygon>(cw).unwrap_err();
        assert!(err.to_string().contains("clockwise"), "{err}");
        let h = HalfSpace::new(v(0.0, 1.0), 2.0).unwrap();
        let hs = serde_json::to_string(&h).unwrap();
        assert_eq!(hs, r#"{"normal":[0.0,1.0],"offset":2.0}"#);
        assert_eq!(serde_json::from_str::<HalfSpace>(&hs).unwrap(), h);
    }

    proptest! {
        #[test]
        fn prop_hull_is_valid_and_contains_points(
            pts in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 3..20)
        ) {
            let pts: Vec<Vec2> = pts.iter().map(|&(x, y)| v(x, y)).collect();
            if let Ok(h) = ConvexPolygon::convex_hull(&pts) {
                prop_assert!(ConvexPolygon::from_vertices(h.vertices().to_vec()).is_ok());
                for &p in &pts {
                    prop_assert!(h.contains(p, 1e-9));
                }
            }
        }

        #[test]
        fn prop_half_space_round_trip(p in arb_polygon()) {
            let back = ConvexPolygon::from_half_spaces(&p.half_spaces()).unwrap();
            prop_assert_eq!(back.len(), p.len());
            for (a, b) in back.vertices().iter().zip(p.vertices()) {
                prop_assert!((a - b).norm() < 1e-9);
            }
        }

        #[test]
        fn prop_cw_normalisation(p in arb_polygon(), rot in 0usize..10) {
            let mut cw: Vec<Vec2> = p.vertices().iter().rev().copied().collect();
            let n = cw.len();
            cw.rotate_left(rot % n);
            prop_assert_eq!(ConvexPolygon::from_vertices(cw.clone()), Err(GeometryError::Clockwise));
            let q = ConvexPolygon::from_vertices_any_orientation(cw.clone()).unwrap();
            prop_assert_eq!(q.vertices()[0], cw[0]);
            prop_assert!(same_cycle(q.vertices(), p.vertices(), 0.0));
        }

        #[test]
        fn prop_shrunk_is_inside_original(p in arb_polygon(), d in 0.0..1.0f64) {
            match p.pontryagin_ball(d) {
                Ok(s) => {
                    prop_assert!(s.is_subset_of(&p, 1e-9));
                    prop_assert!(s.area() <= p.area() + 1e-12);
                    // Every vertex keeps a ball of radius d inside p.
                    for &q in s.vertices() {
                        prop_assert!(p.signed_distance(q) <= -d + 1e-9);
                    }
                }
                Err(e) => {
                    prop_assert_eq!(e, GeometryError::Empty);
                    // Nothing is left: no candidate point is more than d inside.
                    let c = p.centroid();
                    for &q in p.vertices() {
                        for t in [0.25, 0.5, 0.75] {
                            let x = c + (q - c) * t;
                            prop_assert!(p.signed_distance(x) > -d - 1e-9);
                        }
                    }
                    prop_assert!(p.signed_distance(c) > -d - 1e-9);
                }
            }
        }

        #[test]
        fn prop_minkowski_contains_sums(
            a in arb_polygon(),
            b in arb_polygon(),
            dirs in prop::collection::vec(0.0..std::f64::consts::TAU, 8),
            weights in prop::collection::vec(
                (prop::collection::vec(0.0..1.0f64, 10), prop::collection::vec(0.0..1.0f64, 10)),
                8,
            ),
        ) {
            let s = a.minkowski_sum(&b);
            prop_assert!(ConvexPolygon::from_vertices(s.vertices().to_vec()).is_ok());
            // Extreme pairs: v_a + v_b for the support points in a direction are vertices of S
            // and the support functions add up.
            for &th in &dirs {
                let u = v(th.cos(), th.sin());
                let e = a.support_point(u) + b.support_point(u);
                prop_assert!(s.contains(e, 1e-9));
                prop_assert!((s.support(u) - a.support(u) - b.support(u)).abs() < 1e-9);
            }
            // Sampled points a + b (convex combinations of vertices).
            let combo = |p: &ConvexPolygon, w: &[f64]| {
                let w = &w[..p.len()];
                let tot: f64 = w.iter().sum::<f64>() + 1e-12;
                p.vertices().iter().zip(w).map(|(q, wi)| q * (*wi / tot)).sum::<Vec2>()
            };
            for (wa, wb) in &weights {
                let pa = combo(&a, wa);
                let pb = combo(&b, wb);
                prop_assert!(a.contains(pa, 1e-9) && b.contains(pb, 1e-9));
                prop_assert!(s.contains(pa + pb, 1e-9));
            }
            // Every vertex of S is a sum of vertices (S is not too large).
            for &q in s.vertices() {
                let ok = a.vertices().iter().any(|&x| b.vertices().iter().any(|&y| (x + y - q).norm() < 1e-12));
                prop_assert!(ok);
            }
            prop_assert!(s.area() >= a.area() + b.area() - 1e-9);
        }

        #[test]
        fn prop_intersection_is_inside_both(a in arb_polygon(), b in arb_polygon()) {
            if let Some(i) = a.intersection(&b) {
                prop_assert!(i.is_subset_of(&a, 1e-9));
                prop_assert!(i.is_subset_of(&b, 1e-9));
                prop_assert!(i.area() <= a.area().min(b.area()) + 1e-9);
            } else {
                // Disjoint (or touching): no vertex of one is strictly inside the other.
                prop_assert!(a.vertices().iter().all(|&q| b.signed_distance(q) > -1e-9));
                prop_assert!(b.vertices().iter().all(|&q| a.signed_distance(q) > -1e-9));
            }
        }

        #[test]
        fn prop_distance_vs_signed_distance(p in arb_polygon(), x in -6.0..6.0f64, y in -6.0..6.0f64) {
            let q = v(x, y);
            let sd = p.signed_distance(q);
            let d = p.distance(q);
            if sd <= 0.0 {
                prop_assert_eq!(d, 0.0);
            } else {
                prop_assert!(d >= sd - 1e-12);
                // The distance is attained: some boundary point at that distance.
                let best = p.edges().map(|(a, b)| point_segment_distance(q, a, b)).fold(f64::INFINITY, f64::min);
                prop_assert!((best - d).abs() < 1e-12);
            }
        }
    }
}
