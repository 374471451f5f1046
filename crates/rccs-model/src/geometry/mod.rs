//! Planar geometry: convex polygons, Minkowski sums, Pontryagin differences, light cones, segment tests.
//!
//! Everything works in `f64` on [`Vec2`] (`nalgebra::Vector2<f64>`), in metres and radians.
//!
//! - [`ConvexPolygon`] (strictly convex, counter-clockwise vertices) and [`HalfSpace`]
//!   (`normal · z <= offset`, unit normal) with conversions both ways, distances, the support
//!   function, Minkowski sums (obstacles grown by the robot body), Pontryagin differences with a
//!   ball (cones shrunk by the rotation allowance `d`) and intersections.
//! - [`LightCone`]: the inscribed light-cone polytope of the design (apex, two radial sides and
//!   `n_s - 2` chords), its shrunk version, and the exact margin of a point in the true circular
//!   sector (the verifier's judge of a light link).
//! - [`segment_clip`], [`segment_intersects_polygon`], [`segment_polygon_distance`]: exact tests
//!   of a segment (a line of sight) against a convex polygon.
//! - [`VisibilityGraph`] ([`visibility`]): shortest paths of a point around convex obstacles;
//!   [`tour`]: the order in which to visit targets. Together they give the receding-horizon
//!   planner's terminal cost, the leader's remaining path length to its targets.
//! - [`segment_penetration`], [`QuadraticPath`]: moving bodies over one step, exactly (a body
//!   swept along a segment against a grown obstacle; two squares moving on quadratic paths).
//!
//! Errors are reported as [`GeometryError`]; no function panics on user data.
//!
//! ```
//! use rccs_model::geometry::{padded_square, ConvexPolygon, Vec2};
//! let wall = ConvexPolygon::from_box(1.4, 0.0, 1.7, 1.3)?;
//! let grown = wall.minkowski_sum(&padded_square(0.338)?);
//! let (lo, hi) = grown.bounding_box();
//! assert!((lo - Vec2::new(1.231, -0.169)).norm() < 1e-12);
//! assert!((hi - Vec2::new(1.869, 1.469)).norm() < 1e-12);
//! # Ok::<(), rccs_model::geometry::GeometryError>(())
//! ```

mod cone;
mod motion;
mod polygon;
mod segment;
pub mod tour;
pub mod visibility;

pub use cone::LightCone;
pub use motion::{segment_penetration, QuadraticPath};
pub use polygon::{padded_square, ConvexPolygon, HalfSpace};
pub use segment::{segment_clip, segment_intersects_polygon, segment_polygon_distance};
pub use visibility::VisibilityGraph;

/// A point or a vector of the plane (metres).
pub type Vec2 = nalgebra::Vector2<f64>;

/// Everything that can be wrong with geometric input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A polygon needs at least three vertices.
    #[error("a polygon needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// The number of vertices given.
        count: usize,
    },
    /// A coordinate or parameter is NaN or infinite.
    #[error("non-finite number (NaN or infinity) in geometric input")]
    NonFinite,
    /// The polygon turns clockwise (a reflex corner) at this vertex.
    #[error("polygon is not convex at vertex {vertex}")]
    NotConvex {
        /// Index of the first offending vertex.
        vertex: usize,
    },
    /// The polygon is convex but its vertices are listed clockwise.
    #[error("polygon vertices are in clockwise order; counter-clockwise order is required")]
    Clockwise,
    /// Zero area, repeated consecutive vertices or three collinear consecutive vertices.
    #[error("degenerate polygon (zero area, repeated or collinear vertices)")]
    Degenerate,
    /// Every turn is to the left but the boundary winds around more than once (a star polygon).
    #[error("polygon boundary crosses itself (it winds around more than once)")]
    SelfIntersecting,
    /// The set is empty (or has no interior).
    #[error("the set is empty (or has no interior)")]
    Empty,
    /// An intersection of half-planes is unbounded.
    #[error("the intersection of half-planes is unbounded")]
    Unbounded,
    /// A box with `min >= max` on some axis.
    #[error("invalid box [{xmin}, {ymin}, {xmax}, {ymax}]: needs xmin < xmax and ymin < ymax")]
    InvalidBox {
        /// Smallest x.
        xmin: f64,
        /// Smallest y.
        ymin: f64,
        /// Largest x.
        xmax: f64,
        /// Largest y.
        ymax: f64,
    },
    /// A ball radius (Pontryagin difference) that is negative.
    #[error("invalid radius {value}: must be >= 0")]
    InvalidRadius {
        /// The radius given.
        value: f64,
    },
    /// A half-space whose normal vector is zero.
    #[error("half-space normal has zero length")]
    ZeroNormal,
    /// A light-cone parameter out of range.
    #[error("invalid light cone: {parameter} {reason}")]
    InvalidCone {
        /// `"aperture"`, `"range"` or `"sides"`.
        parameter: &'static str,
        /// What is wrong, with the value given.
        reason: String,
    },
}

/// Serde helper: a [`Vec2`] as a two-element array `[x, y]`.
///
/// Use with `#[serde(with = "rccs_model::geometry::serde_vec2")]` on a `Vec2` field.
pub mod serde_vec2 {
    use super::Vec2;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serialises `v` as `[x, y]`.
    pub fn serialize<S: Serializer>(v: &Vec2, s: S) -> Result<S::Ok, S::Error> {
        [v.x, v.y].serialize(s)
    }

    /// Deserialises `[x, y]` into a [`Vec2`].
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec2, D::Error> {
        let [x, y] = <[f64; 2]>::deserialize(d)?;
        Ok(Vec2::new(x, y))
    }
}

/// Serde helper: a `Vec<Vec2>` as an array of `[x, y]` arrays.
///
/// Use with `#[serde(with = "rccs_model::geometry::serde_vec2_seq")]` on a `Vec<Vec2>` field.
pub mod serde_vec2_seq {
    use super::Vec2;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serialises `v` as `[[x, y], ...]`.
    pub fn serialize<S: Serializer>(v: &[Vec2], s: S) -> Result<S::Ok, S::Error> {
        let raw: Vec<[f64; 2]> = v.iter().map(|p| [p.x, p.y]).collect();
        raw.serialize(s)
    }

    /// Deserialises `[[x, y], ...]` into a `Vec<Vec2>`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Vec2>, D::Error> {
        let raw = Vec::<[f64; 2]>::deserialize(d)?;
        Ok(raw.into_iter().map(|[x, y]| Vec2::new(x, y)).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
    struct Holder {
        #[serde(with = "serde_vec2")]
        p: Vec2,
        #[serde(with = "serde_vec2_seq")]
        ps: Vec<Vec2>,
    }

    #[test]
    fn serde_helpers_round_trip() {
        let h = Holder {
            p: Vec2::new(1.5, -2.0),
            ps: vec![Vec2::new(0.0, 1.0), Vec2::new(2.0, 3.0)],
        };
        let s = serde_json::to_string(&h).unwrap();
        assert_eq!(s, r#"{"p":[1.5,-2.0],"ps":[[0.0,1.0],[2.0,3.0]]}"#);
        let back: Holder = serde_json::from_str(&s).unwrap();
        assert_eq!(back, h);
    }

    #[test]
    fn errors_display() {
        let e = GeometryError::NotConvex { vertex: 3 };
        assert_eq!(e.to_string(), "polygon is not convex at vertex 3");
        let e = GeometryError::TooFewVertices { count: 2 };
        assert!(e.to_string().contains('2'));
    }
}
