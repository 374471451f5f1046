//! Property tests of the collision rows that hold between the samples (`formulation::segments`), evaluated through their actual MILP rows against exact geometry and a dense-sampling oracle.
//!
//! As in `encodings.rs`, a hand-built plan is written into a solution vector with
//! [`Formulation::assign`] (which sets every auxiliary binary to 1 exactly where the indicator rows
//! it switches hold, the best assignment for these rows) and the IR solution checker judges only
//! the rows under test, copied into a model of their own:
//!
//! - obstacles (rows `seg_*`): for random convex obstacles (thin ones included) and random step
//!   segments r(1) → r(2) of the leader, `segments` accepts ⇒ `segment_lines` accepts ⇒ the segment
//!   misses the obstacle grown by the padded body (exact, `segment_penetration`) ⇒ the padded
//!   square at every one of 500 points along the segment misses the bare obstacle (dense
//!   sampling); the rows mean what the module documents (a separating direction with both ends
//!   beyond it); and some segments whose two ends are clear are refused (what the sample rows
//!   would have let through).
//! - pairs (rows `sweep_*` and `lead_*`): for two relays with random positions, headings, speeds
//!   and displacements over step 1 (consistent with the dynamics, so each drives its segment with
//!   a linearly changing speed), the rows accept ⇒ the padded squares stay apart over the whole
//!   step, checked exactly (`min_chebyshev_norm` of the relative Bézier path) and at 500 instants
//!   of the motion integrated by hand (ξτ + aτ²/2 along each heading).
//! - links at kT + Δt (rows `cone_dt_*`, `los_dt_*` with their pick rows): for a moving relay and
//!   leader with random motions, the cone rows accept ⇒ the leader is in the relay's true sector at
//!   kT + Δt, and the line-of-sight rows accept ⇒ the moved segment misses the post; and a link the
//!   rows at kT accept is refused by the rows at kT + Δt (the case of `continuous.rs`); the
//!   no-facing rows accept ⇒ the base is outside the moved relay's own cone polytope.
//!
//! The runners have a fixed seed, so the counts that keep each property from being vacuous are the
//! same on every run.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRng, TestRunner};
use rccs_model::formulation::{
    formulate, segments::segment_directions, CollisionEncoding, Formulation, FormulationOptions,
};
use rccs_model::geometry::{segment_penetration, ConvexPolygon, QuadraticPath, Vec2};
use rccs_model::ir::check::{check_solution, Tolerances};
use rccs_model::ir::{MilpModel, ModelBuilder, VarId};
use rccs_model::plan::{AgentControls, Link, Plan};
use rccs_model::scenario::Scenario;
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Margins closer to 0 than this are decided by the checker's tolerance and not asserted.
const BAND: f64 = 1e-5;

/// Points of the dense-sampling oracles along a step.
const SAMPLES: usize = 500;

/// The rows of a formulation whose names start with one of `prefixes`, as a model of their own.
struct Rows {
    model: MilpModel,
    cols: Vec<usize>,
}

impl Rows {
    fn new(full: &MilpModel, prefixes: &[&str]) -> Rows {
        let rows: Vec<usize> = (0..full.num_rows())
            .filter(|&r| prefixes.iter().any(|p| full.rows()[r].name.starts_with(p)))
            .collect();
        assert!(!rows.is_empty(), "no rows {prefixes:?}");
        let mut b = ModelBuilder::new("rows".to_string());
        let f = b.family("rows");
        let mut map: BTreeMap<usize, VarId> = BTreeMap::new();
        let mut cols = Vec::new();
        for &r in &rows {
            for (c, _) in full.csr().row(r) {
                map.entry(c).or_insert_with(|| {
                    let v = &full.vars()[c];
                    cols.push(c);
                    b.add_var(v.name.clone(), v.lower, v.upper, v.kind, f)
                });
            }
        }
        for &r in &rows {
            let row = &full.rows()[r];
            let coefs: Vec<(VarId, f64)> = full.csr().row(r).map(|(c, a)| (map[&c], a)).collect();
            b.add_row(row.name.clone(), f, &coefs, row.lower, row.upper);
        }
        Rows {
            model: b.build().expect("a copy of valid rows is valid"),
            cols,
        }
    }

    fn admits(&self, x: &[f64]) -> bool {
        let xs: Vec<f64> = self.cols.iter().map(|&c| x[c]).collect();
        let tol = Tolerances::default();
        check_solution(&self.model, &xs, &tol).is_feasible(&tol)
    }
}

/// A runner with a fixed seed: the counts below (which keep the properties from being vacuous)
/// are the same on every run.
fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(config.rng_algorithm);
    TestRunner::new_with_rng(config, rng)
}

fn idle_plan(s: &Scenario) -> Plan {
    let n = s.params.max_horizon;
    let controls: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect();
    let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
    Plan::from_controls(s, &controls, vec![chain; n + 1], vec![n; s.targets.len()])
        .expect("idle plan")
}

// ---------------------------------------------------------------------------------------------
// Obstacles
// ---------------------------------------------------------------------------------------------

/// A random convex obstacle: points on a rotated ellipse (semi-axes 0.03–0.8 m: thin walls occur).
fn obstacle() -> impl Strategy<Value = Option<ConvexPolygon>> {
    (
        (2.6..3.4f64, 2.6..3.4f64),
        (0.03..0.8f64, 0.03..0.8f64),
        0.0..PI,
        proptest::collection::vec(0.0..2.0 * PI, 3..=7),
    )
        .prop_map(|((cx, cy), (ax, ay), rot, angles)| {
            let (c, s) = (rot.cos(), rot.sin());
            let pts: Vec<Vec2> = angles
                .iter()
                .map(|&t| {
                    let (ex, ey) = (ax * t.cos(), ay * t.sin());
                    Vec2::new(cx + c * ex - s * ey, cy + s * ex + c * ey)
                })
                .collect();
            ConvexPolygon::convex_hull(&pts)
                .ok()
                .filter(|p| p.area() > 1e-4)
        })
}

/// Base and leader in the bottom-left corner, the obstacle around (3, 3) in a 6 m × 6 m area;
/// N̄ = 2, so the leader's segment of step 1 (r(1) → r(2)) has two free ends.
fn obstacle_scenario(obstacle: &ConvexPolygon) -> Scenario {
    let verts: Vec<String> = obstacle
        .vertices()
        .iter()
        .map(|v| format!("[{:?}, {:?}]", v.x, v.y))
        .collect();
    let text = format!(
        r#"
name = "segment-probe"
[region]
min = [0.0, 0.0]
max = [6.0, 6.0]
[params]
max_horizon = 2
[base]
position = [0.3, 0.3]
[leader]
position = [0.9, 0.3]
[[obstacles]]
vertices = [{}]
[[targets]]
box = [5.4, 0.2, 5.8, 0.6]
"#,
        verts.join(", ")
    );
    Scenario::from_toml_str(&text, "segment_probe.toml")
        .unwrap_or_else(|e| panic!("probe scenario is invalid: {e}\n{text}"))
}

struct SegProbe {
    formulation: Formulation,
    rows: Rows,
}

impl SegProbe {
    fn new(s: &Scenario, collision: CollisionEncoding) -> SegProbe {
        let options = FormulationOptions {
            collision,
            ..FormulationOptions::default()
        };
        let formulation = formulate(s, &options).expect("formulate the probe");
        // The rows of the leader (agent 1) against obstacle 0 over step 1 only.
        let rows = Rows::new(&formulation.model, &["seg_1_0_1_", "seg_any_1_0_1"]);
        SegProbe { formulation, rows }
    }

    /// Whether the obstacle rows admit the leader at `a` at k = 1 and at `b` at k = 2.
    fn admits(&self, plan: &Plan, a: Vec2, b: Vec2) -> bool {
        let mut p = plan.clone();
        p.agents[1].states[1].position = [a.x, a.y];
        p.agents[1].states[2].position = [b.x, b.y];
        let x = self.formulation.assign(&p).expect("plan shape");
        self.rows.admits(&x)
    }
}

/// max over the encoding's directions u of min(u·a − h(u), u·b − h(u)).
fn margin(s: &Scenario, grown: &ConvexPolygon, e: CollisionEncoding, a: Vec2, b: Vec2) -> f64 {
    segment_directions(s, grown, e)
        .expect("a segment encoding")
        .iter()
        .map(|&(u, h)| (u.dot(&a) - h).min(u.dot(&b) - h))
        .fold(f64::NEG_INFINITY, f64::max)
}

#[derive(Debug, Default)]
struct SegCounts {
    segments: usize,
    faces_accept: usize,
    lines_only: usize,
    ends_clear_refused: usize,
    hit: usize,
}

#[test]
fn segment_rows_imply_the_swept_body_misses_the_obstacle() {
    let counts = RefCell::new(SegCounts::default());
    let strategy = (
        obstacle(),
        proptest::collection::vec((0.0..1.0f64, 0.0..1.0f64, 0.0..2.0 * PI, 0.0..1.0f64), 24),
    );
    let result = runner(20).run(&strategy, |(poly, segs)| {
        let Some(poly) = poly else {
            return Ok(());
        };
        let s = obstacle_scenario(&poly);
        let grown = s.grown_obstacles()[0].clone();
        let bare = s.obstacles[0].clone();
        let faces = SegProbe::new(&s, CollisionEncoding::Segments);
        let lines = SegProbe::new(&s, CollisionEncoding::SegmentLines);
        let plan = idle_plan(&s);
        let free = s.free_region();
        let (lo, hi) = grown.bounding_box();
        let (x0, x1) = ((lo.x - 0.9).max(free.min.x), (hi.x + 0.9).min(free.max.x));
        let (y0, y1) = ((lo.y - 0.9).max(free.min.y), (hi.y + 0.9).min(free.max.y));
        let half = s.body_side() / 2.0;
        let corners = grown.vertices().to_vec();
        let centre = grown.centroid();
        for (n, &(u, v, dir, len)) in segs.iter().enumerate() {
            // Half the segments: a start near the obstacle and a step of up to ξ_max·T = 0.88 m
            // in any direction. The other half pass a corner of the grown obstacle: their middle
            // lies up to 0.15 m outside it, beyond the corner (where one face cannot separate a
            // diagonal step but another direction can). Clamped to the free region.
            let (a, b) = if n % 2 == 0 {
                let a = Vec2::new(x0 + u * (x1 - x0), y0 + v * (y1 - y0));
                (a, a + Vec2::new(dir.cos(), dir.sin()) * (0.88 * len))
            } else {
                let c = corners[((u * corners.len() as f64) as usize).min(corners.len() - 1)];
                let out = (c - centre).normalize();
                let mid = c + out * (0.15 * v);
                let d = Vec2::new(dir.cos(), dir.sin()) * (0.44 * len);
                (mid - d, mid + d)
            };
            let clamp = |p: Vec2| {
                Vec2::new(
                    p.x.clamp(free.min.x, free.max.x),
                    p.y.clamp(free.min.y, free.max.y),
                )
            };
            let (a, b) = (clamp(a), b);
            let b = Vec2::new(
                b.x.clamp(free.min.x, free.max.x),
                b.y.clamp(free.min.y, free.max.y),
            );
            let f_ok = faces.admits(&plan, a, b);
            let l_ok = lines.admits(&plan, a, b);
            let ctx = || {
                format!(
                    "obstacle {:?}, segment ({:?}, {:?}) -> ({:?}, {:?}), faces {f_ok}, lines {l_ok}",
                    bare.vertices(), a.x, a.y, b.x, b.y
                )
            };
            let mf = margin(&s, &grown, CollisionEncoding::Segments, a, b);
            let ml = margin(&s, &grown, CollisionEncoding::SegmentLines, a, b);
            for (m, ok, name) in [(mf, f_ok, "segments"), (ml, l_ok, "segment_lines")] {
                if m.abs() > BAND {
                    prop_assert_eq!(ok, m > 0.0, "{} rows vs margin {}: {}", name, m, ctx());
                }
            }
            if f_ok && mf.abs() > BAND {
                prop_assert!(l_ok, "segments accepts, segment_lines refuses: {}", ctx());
            }
            let (depth, _) = segment_penetration(a, b, &grown);
            if l_ok {
                prop_assert!(depth <= BAND, "accepted, {} m deep: {}", depth, ctx());
                // Dense sampling: the padded square at SAMPLES points along the segment misses the
                // bare obstacle (square ∩ polygon = ∅ iff no separating axis fails: test by the
                // grown polygon's point test, independent of Minkowski sums, by checking the
                // square's corners and the polygon's vertices).
                for t in 0..=SAMPLES {
                    let c = a + (b - a) * (t as f64 / SAMPLES as f64);
                    let inside_square = |p: &Vec2| (p.x - c.x).abs() < half - BAND && (p.y - c.y).abs() < half - BAND;
                    prop_assert!(!bare.vertices().iter().any(inside_square), "a vertex inside the body at {:?}: {}", c, ctx());
                    for corner in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                        let q = c + Vec2::new(corner.0 * half, corner.1 * half);
                        prop_assert!(bare.signed_distance(q) > -BAND, "a corner of the body in the obstacle at {:?}: {}", c, ctx());
                    }
                    // Edges of the square crossing the polygon without a corner inside: the
                    // segment between two corners against the polygon.
                    let corners = [
                        c + Vec2::new(-half, -half),
                        c + Vec2::new(half, -half),
                        c + Vec2::new(half, half),
                        c + Vec2::new(-half, half),
                    ];
                    for e in 0..4 {
                        let (p, q) = (corners[e], corners[(e + 1) % 4]);
                        let (d, _) = segment_penetration(p, q, &bare);
                        prop_assert!(d <= BAND, "an edge of the body through the obstacle at {:?}: {}", c, ctx());
                    }
                }
            }
            let ends_clear = -grown.signed_distance(a) < -BAND && -grown.signed_distance(b) < -BAND;
            let mut cnt = counts.borrow_mut();
            cnt.segments += 1;
            cnt.faces_accept += usize::from(f_ok);
            cnt.lines_only += usize::from(l_ok && !f_ok);
            cnt.ends_clear_refused += usize::from(ends_clear && depth > BAND);
            cnt.hit += usize::from(depth > BAND);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let c = counts.into_inner();
    println!("{c:?}");
    // Not vacuous: both outcomes occur, segment_lines is strictly less conservative, and some
    // segments with both ends clear cut through the grown obstacle (refused by the rows above).
    assert!(c.segments >= 300, "{c:?}");
    assert!(c.faces_accept > 0 && c.hit > 0, "{c:?}");
    assert!(c.lines_only > 0, "segment_lines never beat segments: {c:?}");
    assert!(c.ends_clear_refused > 0, "no corner-cutting segment: {c:?}");
}

// ---------------------------------------------------------------------------------------------
// Pairs
// ---------------------------------------------------------------------------------------------

/// Base, two relays and the leader far apart; N̄ = 2 (step 1 is the step under test).
const PAIR: &str = r#"
name = "pair-probe"
[region]
min = [0.0, 0.0]
max = [6.0, 6.0]
[params]
max_horizon = 2
[base]
position = [0.3, 0.3]
[[relays]]
position = [0.9, 0.3]
[[relays]]
position = [1.5, 0.3]
[leader]
position = [2.1, 0.3]
[[targets]]
box = [5.4, 0.2, 5.8, 0.6]
"#;

/// One relay's step 1: start, heading index, start speed, and the share of the feasible
/// displacement range [ξT/2, T(ξ + ξ_max)/2] (σ for a speed that ends in [0, ξ_max]).
type Motion = ((f64, f64), usize, f64, f64);

fn motion() -> impl Strategy<Value = Motion> {
    (
        (2.0..3.2f64, 2.0..3.2f64),
        0usize..12,
        0.0..1.0f64,
        0.0..1.0f64,
    )
}

#[derive(Debug, Default)]
struct PairCounts {
    cases: usize,
    accepted: usize,
    refused_with_clear_ends: usize,
    colliding: usize,
}

#[test]
fn sweep_rows_imply_two_moving_bodies_stay_apart() {
    let s = Scenario::from_toml_str(PAIR, "pair.toml").expect("pair scenario");
    let f = formulate(&s, &FormulationOptions::default()).expect("formulate");
    let rows = Rows::new(&f.model, &["sweep_1_2_1_", "sweep_any_1_2_1", "lead_"]);
    let plan = idle_plan(&s);
    let p = &s.params;
    let t = p.sampling_period;
    let side = s.body_side();
    let counts = RefCell::new(PairCounts::default());
    let result = runner(800).run(&(motion(), motion()), |(m1, m2)| {
        let mut plan = plan.clone();
        let mut paths = Vec::new();
        let mut hand: Vec<Box<dyn Fn(f64) -> Vec2>> = Vec::new();
        for (agent, ((x, y), g, xi_share, sigma_share)) in [(1usize, m1), (2usize, m2)] {
            let xi = p.speed_max * xi_share;
            let (lo, hi) = (xi * t / 2.0, t * (xi + p.speed_max) / 2.0);
            let sigma = lo + (hi - lo) * sigma_share;
            let accel = 2.0 * (sigma - xi * t) / (t * t);
            let psi = s.heading_angle(g);
            let u = Vec2::new(psi.cos(), psi.sin());
            let r1 = Vec2::new(x, y);
            let r2 = r1 + u * sigma;
            let st = &mut plan.agents[agent].states;
            st[1].position = [r1.x, r1.y];
            st[1].heading_index = g;
            st[1].heading = psi;
            st[1].speed = xi;
            st[1].accel = accel;
            st[1].displacement = sigma;
            st[2].position = [r2.x, r2.y];
            st[2].speed = xi + accel * t;
            paths.push(QuadraticPath::new(r1, r1 + u * (xi * t / 2.0), r2));
            hand.push(Box::new(move |tau: f64| {
                r1 + u * (xi * tau + accel * tau * tau / 2.0)
            }));
        }
        let x = f.assign(&plan).expect("shape");
        let ok = rows.admits(&x);
        let rel = paths[1].relative_to(&paths[0]);
        let (m, _) = rel.min_chebyshev_norm();
        let cheb = |v: Vec2| v.x.abs().max(v.y.abs());
        let ends_clear = cheb(rel.p0) > side + BAND && cheb(rel.p2) > side + BAND;
        if ok {
            prop_assert!(
                m >= side - BAND,
                "accepted, but {} < s = {}: {:?}",
                m,
                side,
                rel
            );
            for n in 0..=SAMPLES {
                let tau = t * n as f64 / SAMPLES as f64;
                let d = hand[1](tau) - hand[0](tau);
                prop_assert!(
                    cheb(d) >= side - BAND,
                    "accepted, overlap at τ = {}: {:?}",
                    tau,
                    d
                );
            }
        }
        let mut c = counts.borrow_mut();
        c.cases += 1;
        c.accepted += usize::from(ok);
        c.refused_with_clear_ends += usize::from(!ok && ends_clear);
        c.colliding += usize::from(m < side - BAND && ends_clear);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let c = counts.into_inner();
    println!("{c:?}");
    assert!(c.accepted > 50, "{c:?}");
    // Pairs whose ends are clear but which collide within the step occur, and are refused.
    assert!(c.colliding > 0, "{c:?}");
    assert!(c.refused_with_clear_ends >= c.colliding, "{c:?}");
}

// ---------------------------------------------------------------------------------------------
// Links at kT + Δt
// ---------------------------------------------------------------------------------------------

/// Base, a relay and the leader; a small post in the middle of the area. N̄ = 2: the links
/// relay → leader and base → relay of step 1 are the ones under test.
const WINDOW: &str = r#"
name = "window-probe"
[region]
min = [0.0, 0.0]
max = [6.0, 6.0]
[params]
max_horizon = 2
[base]
position = [1.8, 2.0]
[[relays]]
position = [2.4, 2.0]
[leader]
position = [3.0, 2.0]
[[obstacles]]
box = [3.2, 3.1, 3.4, 3.4]
[[targets]]
box = [5.4, 0.2, 5.8, 0.6]
"#;

#[derive(Debug, Default)]
struct WindowCounts {
    cases: usize,
    cone_accepted: usize,
    los_accepted: usize,
    facing_accepted: usize,
    facing_refused: usize,
}

#[test]
fn window_rows_imply_the_link_holds_at_kt_plus_dt() {
    let s = Scenario::from_toml_str(WINDOW, "window.toml").expect("window scenario");
    let f = formulate(&s, &FormulationOptions::default()).expect("formulate");
    let cone_rows = Rows::new(&f.model, &["cone_dt_1_2_1_"]);
    let cone_at_kt = Rows::new(&f.model, &["cone_1_2_1_"]);
    let los_rows = Rows::new(
        &f.model,
        &["los_1_2_0_1_", "los_dt_1_2_0_1_", "los_pick_1_2_0_1_"],
    );
    // No facing for the relay receiving from the (static) base, at kT and at kT + Δt.
    let facing_rows = Rows::new(&f.model, &["front_0_1_1_", "front_pick_0_1_1"]);
    let base_at = s.agents[0].position;
    let base_plan = idle_plan(&s);
    let p = &s.params;
    let t = p.sampling_period;
    let lambda = p.rotation_delay / t;
    let cone = s.light_cone();
    let counts = RefCell::new(WindowCounts::default());
    let result = runner(1500).run(&(motion(), motion()), |(mt, mr)| {
        let mut plan = base_plan.clone();
        plan.links[1] = vec![Link::new(0, 1), Link::new(1, 2)];
        let mut at_dt = Vec::new();
        for (agent, ((x, y), g, xi_share, sigma_share)) in [(1usize, mt), (2usize, mr)] {
            let xi = p.speed_max * xi_share;
            let (lo, hi) = (xi * t / 2.0, t * (xi + p.speed_max) / 2.0);
            let sigma = lo + (hi - lo) * sigma_share;
            let accel = 2.0 * (sigma - xi * t) / (t * t);
            let psi = s.heading_angle(g);
            let u = Vec2::new(psi.cos(), psi.sin());
            // Positions around the post.
            let r1 = Vec2::new(x + 0.4, y + 0.4);
            let r2 = r1 + u * sigma;
            let st = &mut plan.agents[agent].states;
            st[1].position = [r1.x, r1.y];
            st[1].heading_index = g;
            st[1].heading = psi;
            st[1].speed = xi;
            st[1].accel = accel;
            st[1].displacement = sigma;
            st[2].position = [r2.x, r2.y];
            st[2].speed = xi + accel * t;
            let tau = lambda * t;
            at_dt.push(r1 + u * (xi * tau + accel * tau * tau / 2.0));
        }
        let x = f.assign(&plan).expect("shape");
        let psi_t = plan.agents[1].states[1].heading;
        let rel = at_dt[1] - at_dt[0];
        let margin = cone.sector_margin(psi_t, rel, 0.0);
        let cone_ok = cone_rows.admits(&x);
        if cone_ok {
            prop_assert!(
                margin >= -BAND,
                "cone rows accept, {} outside the sector at kT + Δt",
                -margin
            );
        }
        let blocked =
            rccs_model::geometry::segment_intersects_polygon(at_dt[0], at_dt[1], &s.obstacles[0]);
        let deep = s.obstacles[0].pontryagin_ball(BAND).is_ok_and(|e| {
            rccs_model::geometry::segment_intersects_polygon(at_dt[0], at_dt[1], &e)
        });
        let los_ok = los_rows.admits(&x);
        if los_ok && blocked {
            prop_assert!(!deep, "LOS rows accept a line of sight blocked at kT + Δt");
        }
        // The relay's own cone polytope at kT + Δt (its heading ψ(1), apex where it has driven).
        let facing_ok = facing_rows.admits(&x);
        if facing_ok {
            let own = cone.polytope(psi_t).translate(at_dt[0]);
            prop_assert!(
                own.signed_distance(base_at) >= -BAND,
                "facing rows accept, the base is {} m inside the relay's cone at kT + Δt",
                -own.signed_distance(base_at)
            );
        }
        let mut c = counts.borrow_mut();
        c.cases += 1;
        c.facing_accepted += usize::from(facing_ok);
        c.facing_refused += usize::from(!facing_ok);
        c.cone_accepted += usize::from(cone_ok);
        c.los_accepted += usize::from(los_ok);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let c = counts.into_inner();
    println!("{c:?}");
    assert!(c.cone_accepted > 20 && c.los_accepted > 20, "{c:?}");
    assert!(c.facing_accepted > 20 && c.facing_refused > 20, "{c:?}");
    // Random motions rarely put a receiver right at the edge of the shrunk cone; the case of
    // tests/continuous.rs does: the relay drives at 0.22 m/s along +x (braking), the leader,
    // (1.2, 0.4041) from it at k = 1, at 0.22 m/s along +y. The rows at kT accept it, the rows at
    // kT + Δt refuse it (the leader leaves the true sector by 1.3 cm).
    let mut plan = base_plan.clone();
    plan.links[1] = vec![Link::new(0, 1), Link::new(1, 2)];
    for (agent, r1, g) in [
        (1usize, Vec2::new(1.34, 1.0), 0usize),
        (2, Vec2::new(2.54, 1.4041), 3),
    ] {
        let psi = s.heading_angle(g);
        let (xi, accel) = (0.22, -0.055);
        let sigma = xi * t + accel * t * t / 2.0;
        let st = &mut plan.agents[agent].states;
        st[1].position = [r1.x, r1.y];
        st[1].heading_index = g;
        st[1].heading = psi;
        st[1].speed = xi;
        st[1].accel = accel;
        st[1].displacement = sigma;
        st[2].position = [r1.x + sigma * psi.cos(), r1.y + sigma * psi.sin()];
        st[2].speed = 0.0;
    }
    let x = f.assign(&plan).expect("shape");
    assert!(
        cone_at_kt.admits(&x),
        "the shrunk cone at kT holds the leader"
    );
    assert!(!cone_rows.admits(&x), "the rows at kT + Δt must refuse it");
}
