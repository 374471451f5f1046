//! Light cones: the inscribed cone polytope of the design, its shrunk (rotation-compensated) version, and the exact margin of a point in the true circular sector.

use super::{ConvexPolygon, GeometryError, HalfSpace, Vec2};

/// Light cone geometry (aperture in radians, range h, number of polytope sides n_s >= 3).
///
/// The true cone of a transmitter at the origin with heading `psi` is the circular sector
/// `{p : |p| <= h, |angle(p) - psi| <= theta/2}`; the MILP uses its inscribed polytope
/// ([`LightCone::polytope`]). Build it with [`LightCone::new`], which validates the fields; the
/// methods do not panic on a value built by hand with invalid fields (`sides < 3` is treated as
/// 3), but the polygons they return are then meaningless.
///
/// ```
/// use rccs_model::geometry::{LightCone, Vec2};
/// let cone = LightCone::new(60f64.to_radians(), 2.8, 6)?;
/// let poly = cone.polytope(0.0);
/// assert_eq!(poly.vertices().len(), 6);
/// assert!(cone.sector_contains(0.0, Vec2::new(2.0, 0.5), 0.0));
/// assert!(!cone.sector_contains(0.0, Vec2::new(2.0, 1.5), 0.0)); // outside the aperture
/// # Ok::<(), rccs_model::geometry::GeometryError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightCone {
    /// Full opening angle θ in radians, `0 < θ < π`.
    pub aperture: f64,
    /// Range h (radius of the sector), `h > 0`.
    pub range: f64,
    /// Number of sides n_s of the polytope (two radial sides and `n_s - 2` chords), `n_s >= 3`.
    pub sides: usize,
}

impl LightCone {
    /// A validated light cone: `0 < aperture < π`, `range > 0` (both finite), `sides >= 3`.
    ///
    /// Errors: [`GeometryError::InvalidCone`] naming the parameter.
    pub fn new(aperture: f64, range: f64, sides: usize) -> Result<Self, GeometryError> {
        if !(aperture.is_finite() && aperture > 0.0 && aperture < std::f64::consts::PI) {
            return Err(GeometryError::InvalidCone {
                parameter: "aperture",
                reason: format!("must be finite and in (0, pi) radians, got {aperture}"),
            });
        }
        if !(range.is_finite() && range > 0.0) {
            return Err(GeometryError::InvalidCone {
                parameter: "range",
                reason: format!("must be finite and > 0, got {range}"),
            });
        }
        if sides < 3 {
            return Err(GeometryError::InvalidCone {
                parameter: "sides",
                reason: format!("must be >= 3, got {sides}"),
            });
        }
        Ok(Self {
            aperture,
            range,
            sides,
        })
    }

    fn sides_checked(&self) -> usize {
        self.sides.max(3)
    }

    /// The polytope vertices for `heading` (see [`LightCone::polytope`]).
    fn polytope_vertices(&self, heading: f64) -> Vec<Vec2> {
        let n = self.sides_checked();
        let chords = (n - 2) as f64;
        let start = heading - self.aperture / 2.0;
        let mut v = Vec::with_capacity(n);
        v.push(Vec2::zeros());
        for t in 0..=(n - 2) {
            let a = start + self.aperture * t as f64 / chords;
            v.push(Vec2::new(self.range * a.cos(), self.range * a.sin()));
        }
        v
    }

    /// Convention: apex at the origin, vertices at the apex and at n_s-1 points of the arc of radius h at
    /// angles psi - theta/2 + theta*t/(n_s-2), t = 0..n_s-2 (two radial sides, n_s-2 chords), inscribed in the sector.
    ///
    /// Vertex order (counter-clockwise): `vertices[0]` is the apex, `vertices[1 + t]` the arc point
    /// `t`. Hence in [`ConvexPolygon::half_spaces`], edge 0 is the radial side at
    /// `psi - theta/2`, edges `1..=n_s-2` are the chords and edge `n_s - 1` is the radial side at
    /// `psi + theta/2`. Translate it by the transmitter's position for absolute coordinates.
    pub fn polytope(&self, heading: f64) -> ConvexPolygon {
        let v = self.polytope_vertices(heading);
        // Valid by construction for a validated cone. For hand-built invalid fields, the raw
        // vertex list (at least three vertices) is returned rather than panicking.
        ConvexPolygon::from_vertices(v.clone()).unwrap_or_else(|_| ConvexPolygon::from_raw(v))
    }

    /// The polytope with every side moved inward by d (Pontryagin difference with a ball of radius d); Err(Empty) if nothing is left.
    ///
    /// Side order as in [`LightCone::polytope`] when every side survives (vertex 0 is the
    /// shrunk apex, edge 0 the right radial side moved inward, ...); see
    /// [`ConvexPolygon::pontryagin_ball`].
    ///
    /// Errors: [`GeometryError::Empty`], [`GeometryError::InvalidRadius`] (`d < 0`),
    /// [`GeometryError::NonFinite`].
    pub fn shrunk_polytope(&self, heading: f64, d: f64) -> Result<ConvexPolygon, GeometryError> {
        self.polytope(heading).pontryagin_ball(d)
    }

    /// The two radial half-planes of the sector for `heading` (through the apex at the origin,
    /// outward unit normals): `[right side at psi - theta/2, left side at psi + theta/2]`.
    pub fn radial_half_spaces(&self, heading: f64) -> [HalfSpace; 2] {
        let (sr, cr) = (heading - self.aperture / 2.0).sin_cos();
        let (sl, cl) = (heading + self.aperture / 2.0).sin_cos();
        [
            HalfSpace {
                normal: Vec2::new(sr, -cr),
                offset: 0.0,
            },
            HalfSpace {
                normal: Vec2::new(-sl, cl),
                offset: 0.0,
            },
        ]
    }

    /// Exact margin of a relative position p (receiver minus apex) in the TRUE circular sector shrunk by d:
    /// min( signed distance inside each radial half-plane, (h - d) - |p| ) minus d for the radial sides, i.e. >= 0 iff p + B_d ⊆ sector.
    ///
    /// Precisely `min(-n_r·p - d, -n_l·p - d, (h - d) - |p|)` with `n_r`, `n_l` the outward unit
    /// normals of [`LightCone::radial_half_spaces`]. Since the sector (aperture < π) is the
    /// intersection of the two half-planes and the disc, `p + B_d ⊆ sector` iff every term is
    /// `>= 0`. For `d > h` the margin is negative everywhere. NaN input gives NaN.
    pub fn sector_margin(&self, heading: f64, p: Vec2, d: f64) -> f64 {
        let [r, l] = self.radial_half_spaces(heading);
        let inside_r = -r.signed_distance(p) - d;
        let inside_l = -l.signed_distance(p) - d;
        let radial = (self.range - d) - p.norm();
        inside_r.min(inside_l).min(radial)
    }

    /// `sector_margin >= 0` (d = 0: the true sector).
    pub fn sector_contains(&self, heading: f64, p: Vec2, d: f64) -> bool {
        self.sector_margin(heading, p, d) >= 0.0
    }

    /// Area of the polytope over the area of the true sector:
    /// `(n_s - 2)·sin(θ/(n_s - 2)) / θ` (each chord cuts a triangle of apex angle `θ/(n_s-2)`).
    pub fn polytope_to_sector_area_ratio(&self) -> f64 {
        let chords = (self.sides_checked() - 2) as f64;
        chords * (self.aperture / chords).sin() / self.aperture
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    fn paper_cone() -> LightCone {
        LightCone::new(60f64.to_radians(), 2.8, 6).unwrap()
    }

    #[test]
    fn new_validates() {
        assert!(LightCone::new(1.0, 2.0, 3).is_ok());
        for (a, h, n, which) in [
            (0.0, 2.0, 6, "aperture"),
            (PI, 2.0, 6, "aperture"),
            (-1.0, 2.0, 6, "aperture"),
            (f64::NAN, 2.0, 6, "aperture"),
            (1.0, 0.0, 6, "range"),
            (1.0, f64::INFINITY, 6, "range"),
            (1.0, 2.0, 2, "sides"),
        ] {
            match LightCone::new(a, h, n) {
                Err(GeometryError::InvalidCone { parameter, .. }) => assert_eq!(parameter, which),
                other => panic!("expected InvalidCone for {which}, got {other:?}"),
            }
        }
    }

    #[test]
    fn polytope_follows_the_convention() {
        let c = paper_cone();
        let psi = PI / 2.0;
        let p = c.polytope(psi);
        let v = p.vertices();
        assert_eq!(v.len(), 6);
        assert_eq!(v[0], Vec2::zeros());
        for t in 0..=4 {
            let a = psi - PI / 6.0 + (PI / 3.0) * t as f64 / 4.0;
            assert!((v[1 + t] - Vec2::new(2.8 * a.cos(), 2.8 * a.sin())).norm() < 1e-12);
        }
        // Every vertex lies in the true sector (the apex and arc points on its boundary).
        for &q in v {
            assert!(c.sector_margin(psi, q, 0.0) >= -1e-12);
            assert!(c.sector_margin(psi, q, 0.0) <= 1e-12);
        }
        // Edge 0 is the right radial side, edge n_s-1 the left one.
        let h = p.half_spaces();
        let [r, l] = c.radial_half_spaces(psi);
        assert!((h[0].normal - r.normal).norm() < 1e-12 && h[0].offset.abs() < 1e-12);
        assert!((h[5].normal - l.normal).norm() < 1e-12 && h[5].offset.abs() < 1e-12);
        // Triangle for n_s = 3.
        let tri = LightCone::new(1.0, 1.0, 3).unwrap().polytope(0.3);
        assert_eq!(tri.vertices().len(), 3);
    }

    #[test]
    fn area_ratio_paper_cone() {
        let c = paper_cone();
        let poly_area = c.polytope(0.7).area();
        let sector_area = 0.5 * c.aperture * c.range * c.range;
        let measured = poly_area / sector_area;
        // n_s = 6: four chords of apex angle 15°; ratio = 4·sin(π/12)/(π/3) = 3(√6 - √2)/π.
        let exact = 3.0 * (6f64.sqrt() - 2f64.sqrt()) / PI;
        println!(
            "light-cone polytope/sector area ratio (n_s = 6, theta = 60 deg, h = 2.8): \
             measured {measured:.12}, exact 3(sqrt6-sqrt2)/pi = {exact:.12}, \
             polytope area {poly_area:.12} m^2, sector area {sector_area:.12} m^2"
        );
        assert!((measured - exact).abs() < 1e-12);
        assert!((c.polytope_to_sector_area_ratio() - exact).abs() < 1e-14);
        assert!((exact - 0.988_615_929_465).abs() < 1e-12);
    }

    #[test]
    fn point_in_sector() {
        let c = paper_cone();
        let psi = 0.0;
        // On the axis, inside, with and without shrink.
        assert!(c.sector_contains(psi, Vec2::new(1.0, 0.0), 0.0));
        assert!(c.sector_contains(psi, Vec2::new(1.0, 0.0), 0.22));
        assert!((c.sector_margin(psi, Vec2::new(1.0, 0.0), 0.0) - 0.5).abs() < 1e-12); // sin 30°
                                                                                       // Beyond the range, and within range but not once shrunk.
        assert!(!c.sector_contains(psi, Vec2::new(2.81, 0.0), 0.0));
        assert!(c.sector_contains(psi, Vec2::new(2.7, 0.0), 0.0));
        assert!(!c.sector_contains(psi, Vec2::new(2.7, 0.0), 0.22));
        assert!((c.sector_margin(psi, Vec2::new(2.7, 0.0), 0.22) + 0.12).abs() < 1e-12);
        // Outside the aperture, behind the apex.
        let a = 31f64.to_radians();
        assert!(!c.sector_contains(psi, Vec2::new(a.cos(), a.sin()), 0.0));
        let a = 29f64.to_radians();
        assert!(c.sector_contains(psi, Vec2::new(a.cos(), a.sin()), 0.0));
        assert!(!c.sector_contains(psi, Vec2::new(-0.5, 0.0), 0.0));
        // The apex itself is in the closed sector, but not in the shrunk one.
        assert!(c.sector_contains(psi, Vec2::zeros(), 0.0));
        assert!(!c.sector_contains(psi, Vec2::zeros(), 0.01));
        // Shrunk near the radial side: a point 0.1 inside the side fails for d = 0.22.
        let side = Vec2::new((PI / 6.0).cos(), (PI / 6.0).sin());
        let inward = Vec2::new((PI / 6.0).sin(), -(PI / 6.0).cos());
        let q = side * 1.5 + inward * 0.1;
        assert!(c.sector_contains(psi, q, 0.05));
        assert!(!c.sector_contains(psi, q, 0.22));
        assert!((c.sector_margin(psi, q, 0.05) - 0.05).abs() < 1e-12);
        // Rotated heading: (0, 1) is on the axis for psi = 90°.
        assert!(c.sector_contains(PI / 2.0, Vec2::new(0.0, 1.0), 0.0));
        assert!(!c.sector_contains(PI / 2.0, Vec2::new(1.0, 0.0), 0.0));
        // d larger than the cone: nothing is contained, and the shrunk polytope is empty.
        assert!(!c.sector_contains(psi, Vec2::new(1.0, 0.0), 3.0));
        assert_eq!(c.shrunk_polytope(psi, 3.0), Err(GeometryError::Empty));
        assert!(!c.sector_contains(psi, Vec2::new(f64::NAN, 0.0), 0.0));
    }

    #[test]
    fn shrunk_polytope_paper_values() {
        let c = paper_cone();
        let d = 0.22;
        let s = c.shrunk_polytope(0.0, d).unwrap();
        // The apex (still vertex 0) moves along the axis to where both radial sides are d away:
        // d / sin(θ/2).
        let apex = s.vertices()[0];
        assert!((apex - Vec2::new(d / (PI / 6.0).sin(), 0.0)).norm() < 1e-12);
        assert_eq!(s.len(), 6);
        let p = c.polytope(0.0);
        // Side e of the shrunk polytope is side e of the polytope moved inward by d.
        for (hs, hp) in s.half_spaces().iter().zip(p.half_spaces()) {
            assert!((hs.normal - hp.normal).norm() < 1e-12);
            assert!((hs.offset - (hp.offset - d)).abs() < 1e-12);
        }
        for &q in s.vertices() {
            assert!(p.signed_distance(q) <= -d + 1e-12);
            assert!(c.sector_margin(0.0, q, d) >= -1e-12);
        }
        assert_eq!(
            c.shrunk_polytope(0.0, -1.0),
            Err(GeometryError::InvalidRadius { value: -1.0 })
        );
    }

    #[test]
    fn hand_built_invalid_cone_does_not_panic() {
        let bad = LightCone {
            aperture: 0.0,
            range: -1.0,
            sides: 0,
        };
        let _ = bad.polytope(0.0);
        let _ = bad.shrunk_polytope(0.0, 0.1);
        let _ = bad.sector_margin(0.0, Vec2::new(1.0, 0.0), 0.0);
        let _ = bad.polytope_to_sector_area_ratio();
        let nan = LightCone {
            aperture: f64::NAN,
            range: f64::NAN,
            sides: 5,
        };
        let _ = nan.polytope(0.0);
        let _ = nan.shrunk_polytope(0.0, 0.1);
    }

    proptest! {
        #[test]
        fn prop_cone_polytope_inside_sector(
            heading in -10.0..10.0f64,
            sides in 3usize..12,
            aperture in 0.05..3.0f64,
            range in 0.1..10.0f64,
            d_frac in 0.0..0.5f64,
        ) {
            let c = LightCone::new(aperture, range, sides).unwrap();
            let p = c.polytope(heading);
            prop_assert_eq!(p.len(), sides);
            let tol = 1e-12 * range;
            // Vertices in the true (convex) sector => the whole polytope is.
            for &q in p.vertices() {
                prop_assert!(c.sector_margin(heading, q, 0.0) >= -tol);
            }
            // Sampled interior points too.
            for (i, j) in [(0usize, 1usize), (1, 2), (0, sides - 1)] {
                let m = (p.vertices()[i] + p.vertices()[j]) * 0.5;
                prop_assert!(c.sector_margin(heading, m, 0.0) >= -tol);
            }
            let ratio = c.polytope_to_sector_area_ratio();
            let measured = p.area() / (0.5 * aperture * range * range);
            prop_assert!((ratio - measured).abs() < 1e-9);
            prop_assert!(ratio < 1.0 && ratio > 0.0);
            // Shrunk polytope lies in the polytope (d inside every side) and in the shrunk sector.
            let d = d_frac * range * (aperture / 2.0).sin();
            if let Ok(s) = c.shrunk_polytope(heading, d) {
                for &q in s.vertices() {
                    prop_assert!(p.signed_distance(q) <= -d + 1e-9 * range);
                    prop_assert!(c.sector_margin(heading, q, d) >= -1e-9 * range);
                }
                // Surviving sides keep the polytope's order: edge 0 is the right radial side.
                let hp = p.half_spaces();
                prop_assert!((s.half_spaces()[0].normal - hp[0].normal).norm() < 1e-9);
                if s.len() == sides {
                    for (a, b) in s.half_spaces().iter().zip(&hp) {
                        prop_assert!((a.normal - b.normal).norm() < 1e-9);
                        prop_assert!((a.offset - (b.offset - d)).abs() < 1e-9 * range);
                    }
                }
            }
        }
    }
}
