//! Property tests of the line-of-sight and no-facing encodings, evaluated through their actual MILP rows.
//!
//! Each property puts robots at random positions (and headings) at step k = 1 of a hand-built plan,
//! writes the plan into a solution vector with [`Formulation::assign`] and asks the IR solution checker
//! whether the rows of **one family** (`line_of_sight` or `no_facing`) hold. `assign` sets every
//! auxiliary binary of the family (a LOS direction λ_u, a sampled point's face, a facing side) to 1
//! exactly where all the indicator rows it switches hold. In both families such a binary appears
//! only in its own indicator rows and, with a helpful sign, in the "pick" rows (`Σ λ ≥ b_con`,
//! `Σ_s b_fro ≥ b_con`, `b_con − Σ_s b_fro(g,s) + b_ori ≤ 1`), so that assignment is the best one:
//! the family's rows admit the configuration for *some* assignment of its binaries iff they admit
//! it for this one. The family's rows are copied into a model of their own (same columns, bounds and
//! coefficients) so the checker judges them alone; the other families are violated by the random
//! jump of the positions and are not the subject here.
//!
//! At step 1 the plan holds only the link under test, so the rows of every other pair are
//! switched off, and the other steps keep the valid initial configuration.
//!
//! - LOS: for random convex obstacles and segments, `faces` accepts ⇒ `separating_lines` accepts ⇒
//!   the exact segment test says the segment misses the obstacle; each encoding's rows agree with
//!   the semantics documented in `formulation::los` (computed from
//!   [`formulation::los::separating_directions`] and the obstacle's faces); and `sampled` accepts
//!   segments that cross the obstacle. A hand-built plan through a thin wall is accepted by the whole
//!   `sampled` MILP and rejected by the verifier, which names the blocked link, its agents and step.
//! - No facing: for random positions and headings of two relays, the `compact` and `paper` encodings
//!   both admit the link exactly when the transmitter is outside the receiver's unshrunk cone
//!   polytope, and the verifier's facing check agrees.
//! - Light cone: for random positions of two relays and random transmitter headings, the `big_m`
//!   and `hull` light-cone rows (free and fixed chain) both admit the link exactly when the receiver
//!   lies in the transmitter's shrunk cone polytope, and both admit any positions without the link.
//! - Dynamics and headings: for random plans that obey the dynamics (random speeds and heading
//!   sequences of every robot, a rotating base), the rows of the families `dynamics`,
//!   `heading_increments` and `cost` admit the plan in every heading encoding (`wrap`, `adjacency`,
//!   `flow`) × dynamics encoding (`big_m`, `hull`), with the plan's objective as the model's
//!   objective; the `dynamics` rows of every encoding reject the plan with one heading turned or
//!   reversed under a moving robot, and
//!   every encoding rejects a turn beyond the increment bounds.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use rccs_model::formulation::cone::ConeEncoding;
use rccs_model::formulation::{
    formulate, los::separating_directions, ChainMode, DynamicsEncoding, Formulation,
    FormulationOptions, HeadingEncoding, LosEncoding, NoFacingEncoding,
};
use rccs_model::geometry::{segment_intersects_polygon, ConvexPolygon, Vec2};
use rccs_model::ir::check::{check_solution, Tolerances};
use rccs_model::ir::{MilpModel, ModelBuilder, VarId};
use rccs_model::plan::{AgentControls, Link, Plan};
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, ViolationKind};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Margins closer to 0 than this are a tolerance band (the checker accepts 1e-6 of violation): the
/// property's verdict there is decided by rounding and is not asserted.
const BAND: f64 = 1e-5;

/// The rows of one family of a formulation, as a model of their own.
struct FamilyRows {
    model: MilpModel,
    /// Column of the full model for each column of `model`.
    cols: Vec<usize>,
}

impl FamilyRows {
    fn new(full: &MilpModel, family: &str) -> FamilyRows {
        FamilyRows::of(full, &[family])
    }

    /// The rows of several families, as one model.
    fn of(full: &MilpModel, families: &[&str]) -> FamilyRows {
        FamilyRows::matching(full, families, |_| true)
    }

    /// The rows of several families whose name satisfies `keep`, as one model.
    fn matching(full: &MilpModel, families: &[&str], keep: impl Fn(&str) -> bool) -> FamilyRows {
        let fams: Vec<usize> = families
            .iter()
            .map(|family| {
                full.families()
                    .iter()
                    .position(|n| n == family)
                    .unwrap_or_else(|| panic!("no family {family}"))
            })
            .collect();
        let rows: Vec<usize> = (0..full.num_rows())
            .filter(|&r| fams.contains(&full.rows()[r].family.0) && keep(&full.rows()[r].name))
            .collect();
        let family = families.join("+");
        assert!(!rows.is_empty(), "family {family} has no rows");
        let mut b = ModelBuilder::new(format!("{}-{family}", full.name()));
        let f = b.family(&family);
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
        FamilyRows {
            model: b.build().expect("a copy of valid rows is valid"),
            cols,
        }
    }

    /// `Ok` if the family's rows (and the bounds of their columns) hold at `x` (a full-model vector).
    fn admits(&self, x: &[f64]) -> Result<(), String> {
        let xs: Vec<f64> = self.cols.iter().map(|&c| x[c]).collect();
        let tol = Tolerances::default();
        let check = check_solution(&self.model, &xs, &tol);
        if check.is_feasible(&tol) {
            Ok(())
        } else {
            Err(check.to_string())
        }
    }
}

/// A plan in which every agent stays at its initial pose with the file-order chain at every step.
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

fn runner(cases: u32) -> TestRunner {
    TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    })
}

// ---------------------------------------------------------------------------------------------
// Line of sight
// ---------------------------------------------------------------------------------------------

/// A random convex obstacle: points on a rotated ellipse (semi-axes 0.05–1 m, so thin walls occur).
#[derive(Debug, Clone)]
struct ObstacleSpec {
    centre: (f64, f64),
    semi_axes: (f64, f64),
    rotation: f64,
    angles: Vec<f64>,
}

impl ObstacleSpec {
    fn polygon(&self) -> Option<ConvexPolygon> {
        let (c, s) = (self.rotation.cos(), self.rotation.sin());
        let pts: Vec<Vec2> = self
            .angles
            .iter()
            .map(|&t| {
                let (ex, ey) = (self.semi_axes.0 * t.cos(), self.semi_axes.1 * t.sin());
                Vec2::new(
                    self.centre.0 + c * ex - s * ey,
                    self.centre.1 + s * ex + c * ey,
                )
            })
            .collect();
        ConvexPolygon::convex_hull(&pts).ok()
    }
}

fn obstacle_spec() -> impl Strategy<Value = ObstacleSpec> {
    (
        (3.0..4.8f64, 1.4..4.6f64),
        (0.05..1.0f64, 0.05..1.0f64),
        0.0..PI,
        proptest::collection::vec(0.0..2.0 * PI, 3..=7),
    )
        .prop_map(|(centre, semi_axes, rotation, angles)| ObstacleSpec {
            centre,
            semi_axes,
            rotation,
            angles,
        })
}

/// Base, relay and leader in a row heading east (0°) at the height of the obstacle's centroid, left of
/// it (x ≤ 1.5, the obstacle has x ≥ 2): every link of that row lies on a ray that enters the obstacle
/// later through some face f, so both ends of it are beyond f and every encoding accepts the initial
/// chain. The region is 6 m × 6 m; one target in a free corner. N̄ = 1: k = 1 is the step under test.
fn los_scenario(obstacle: &ConvexPolygon) -> Scenario {
    let y = obstacle.centroid().y;
    let verts: Vec<String> = obstacle
        .vertices()
        .iter()
        .map(|v| format!("[{:?}, {:?}]", v.x, v.y))
        .collect();
    let text = format!(
        r#"
name = "los-probe"
[region]
min = [0.0, 0.0]
max = [6.0, 6.0]
[params]
max_horizon = 1
[base]
position = [0.3, {y:?}]
heading_deg = 0.0
[[relays]]
position = [0.9, {y:?}]
heading_deg = 0.0
[leader]
position = [1.5, {y:?}]
heading_deg = 0.0
[[obstacles]]
vertices = [{}]
[[targets]]
box = [0.2, 5.4, 0.6, 5.8]
"#,
        verts.join(", ")
    );
    Scenario::from_toml_str(&text, "los_probe.toml")
        .unwrap_or_else(|e| panic!("probe scenario is invalid: {e}\n{text}"))
}

/// One encoding's formulation and its `line_of_sight` rows.
struct LosProbe {
    formulation: Formulation,
    rows: FamilyRows,
}

impl LosProbe {
    fn new(s: &Scenario, los: LosEncoding) -> LosProbe {
        let options = FormulationOptions {
            los,
            ..FormulationOptions::default()
        };
        let formulation = formulate(s, &options)
            .unwrap_or_else(|e| panic!("{los:?}: the probe's initial chain is rejected: {e}"));
        let rows = FamilyRows::new(&formulation.model, "line_of_sight");
        LosProbe { formulation, rows }
    }

    /// Whether the rows admit the link relay → leader with the relay at `a` and the leader at `b` at k = 1.
    fn admits(&self, plan: &Plan, a: Vec2, b: Vec2) -> Result<(), String> {
        let mut p = plan.clone();
        p.agents[1].states[1].position = [a.x, a.y];
        p.agents[2].states[1].position = [b.x, b.y];
        p.links[1] = vec![Link::new(1, 2)];
        let x = self.formulation.assign(&p).expect("plan shape");
        self.rows.admits(&x)
    }
}

/// The documented semantics of a separating-direction encoding: max over its directions u of
/// min(u·a − h(u), u·b − h(u)); `>= 0` iff both ends are beyond one of its lines.
fn separating_margin(
    s: &Scenario,
    obstacle: &ConvexPolygon,
    los: LosEncoding,
    a: Vec2,
    b: Vec2,
) -> f64 {
    separating_directions(s, obstacle, los)
        .expect("a separating-direction encoding")
        .iter()
        .map(|&(u, h)| (u.dot(&a) - h).min(u.dot(&b) - h))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The documented semantics of `sampled { points }`: min over the points at λ = t/(points+1) of the
/// largest face margin (`>= 0` iff every point is outside the obstacle through some face).
fn sampled_margin(obstacle: &ConvexPolygon, points: usize, a: Vec2, b: Vec2) -> f64 {
    (1..=points)
        .map(|t| {
            let lam = t as f64 / (points + 1) as f64;
            let p = a * (1.0 - lam) + b * lam;
            obstacle
                .half_spaces()
                .iter()
                .map(|h| h.signed_distance(p))
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .fold(f64::INFINITY, f64::min)
}

#[derive(Debug, Default)]
struct LosCounts {
    segments: usize,
    faces_accepts: usize,
    lines_only: usize,
    exact_only: usize,
    blocked: usize,
    sampled_through: usize,
}

const SAMPLED_POINTS: usize = 3;

#[test]
fn los_faces_implies_separating_lines_implies_exact_miss() {
    let counts = RefCell::new(LosCounts::default());
    let strategy = (
        obstacle_spec(),
        proptest::collection::vec((0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64), 24),
    );
    let result = runner(40).run(&strategy, |(spec, segments)| {
        let Some(obstacle) = spec.polygon() else {
            return Ok(()); // nearly collinear points: no polygon to test
        };
        let s = los_scenario(&obstacle);
        let obstacle = s.obstacles[0].clone();
        let faces = LosProbe::new(&s, LosEncoding::Faces);
        let lines = LosProbe::new(&s, LosEncoding::SeparatingLines);
        let sampled = LosProbe::new(
            &s,
            LosEncoding::Sampled {
                points: SAMPLED_POINTS,
            },
        );
        let plan = idle_plan(&s);
        // Ends in the obstacle's bounding box grown by 1.2 m, within the free region (the bounds of
        // the position columns at k = 1).
        let free = s.free_region();
        let (lo, hi) = obstacle.bounding_box();
        let (x0, x1) = ((lo.x - 1.2).max(free.min.x), (hi.x + 1.2).min(free.max.x));
        let (y0, y1) = ((lo.y - 1.2).max(free.min.y), (hi.y + 1.2).min(free.max.y));
        let at = |u: f64, v: f64| Vec2::new(x0 + u * (x1 - x0), y0 + v * (y1 - y0));
        let eroded = obstacle.pontryagin_ball(BAND).ok();
        for &(ua, va, ub, vb) in &segments {
            let (a, b) = (at(ua, va), at(ub, vb));
            let f_ok = faces.admits(&plan, a, b);
            let l_ok = lines.admits(&plan, a, b);
            let s_ok = sampled.admits(&plan, a, b);
            let blocked = segment_intersects_polygon(a, b, &obstacle);
            let ctx = || {
                format!(
                    "obstacle {:?}, relay at ({:?}, {:?}), leader at ({:?}, {:?}); faces: {f_ok:?}; separating_lines: {l_ok:?}; sampled: {s_ok:?}; exact: {}",
                    obstacle.vertices(), a.x, a.y, b.x, b.y,
                    if blocked { "blocked" } else { "clear" }
                )
            };
            // The rows mean what `formulation::los` documents.
            let mf = separating_margin(&s, &obstacle, LosEncoding::Faces, a, b);
            let ml = separating_margin(&s, &obstacle, LosEncoding::SeparatingLines, a, b);
            let ms = sampled_margin(&obstacle, SAMPLED_POINTS, a, b);
            for (name, m, ok) in [
                ("faces", mf, f_ok.is_ok()),
                ("separating_lines", ml, l_ok.is_ok()),
                ("sampled", ms, s_ok.is_ok()),
            ] {
                if m.abs() > BAND {
                    prop_assert_eq!(ok, m > 0.0, "{} rows vs margin {}: {}", name, m, ctx());
                }
            }
            // faces ⇒ separating_lines (its directions contain the face normals).
            if f_ok.is_ok() && mf.abs() > BAND {
                prop_assert!(l_ok.is_ok(), "faces accepts, separating_lines rejects: {}", ctx());
            }
            // separating_lines ⇒ the exact test says clear. Rows accepted within 1e-6 keep the
            // segment out of the obstacle eroded by BAND; only a touch shallower than that is waived.
            let deep = eroded
                .as_ref()
                .is_none_or(|e| segment_intersects_polygon(a, b, e));
            if l_ok.is_ok() && blocked {
                prop_assert!(!deep, "separating_lines accepts a blocked segment: {}", ctx());
            }
            if f_ok.is_ok() && blocked {
                prop_assert!(!deep, "faces accepts a blocked segment: {}", ctx());
            }
            let mut c = counts.borrow_mut();
            c.segments += 1;
            c.faces_accepts += usize::from(f_ok.is_ok());
            c.lines_only += usize::from(l_ok.is_ok() && f_ok.is_err());
            c.exact_only += usize::from(!blocked && l_ok.is_err());
            c.blocked += usize::from(blocked);
            c.sampled_through += usize::from(s_ok.is_ok() && blocked && deep);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let c = counts.into_inner();
    // Not vacuous: every side of every implication occurred, both encodings are strictly more
    // conservative than the next (faces < separating_lines < exact), and `sampled` (unsafe) accepted
    // segments through an obstacle.
    println!("{c:?}");
    assert!(c.segments >= 500, "{c:?}");
    assert!(c.faces_accepts > 0, "{c:?}");
    assert!(c.lines_only > 0, "separating_lines never beat faces: {c:?}");
    assert!(
        c.exact_only > 0,
        "the exact test never beat separating_lines: {c:?}"
    );
    assert!(c.blocked > 0, "{c:?}");
    assert!(
        c.sampled_through > 0,
        "sampled never accepted a blocked segment: {c:?}"
    );
}

/// A 0.3 m wall (the paper mission's walls are 0.3 m thick) between two of the three sample points.
const THIN_WALL: &str = r#"
name = "thin-wall"
[region]
min = [0.0, 0.0]
max = [3.0, 2.2]
[params]
max_horizon = 2
[base]
position = [0.3, 1.0]
heading_deg = 0.0
rotates = false
[leader]
position = [2.2, 0.7]
heading_deg = 90.0
[[obstacles]]
box = [0.87, 1.1, 1.17, 2.2]
[[targets]]
box = [2.0, 1.4, 2.4, 1.8]
"#;

/// The leader drives north 0.88 m (to ξ_max and back to rest) into the target. At k = 2 the link
/// base → leader runs from (0.3, 1.0) to (2.2, 1.58) through the wall x ∈ [0.87, 1.17], while the
/// sample points at x = 0.775, 1.25, 1.725 all lie outside it.
#[test]
fn sampled_accepts_a_plan_through_a_thin_wall_and_the_verifier_names_it() {
    let s = Scenario::from_toml_str(THIN_WALL, "thin_wall.toml").expect("valid scenario");
    let n = s.params.max_horizon;
    let mut leader = AgentControls::idle(n, 3);
    leader.accel = vec![0.055, -0.055];
    let controls = vec![AgentControls::idle(n, 0), leader];
    let plan = Plan::from_controls(&s, &controls, vec![vec![Link::new(0, 1)]; n + 1], vec![2])
        .expect("plan");
    let end = plan.agents[1].states[2].position;
    assert!((end[0] - 2.2).abs() < 1e-12 && (end[1] - 1.58).abs() < 1e-12);
    let (base, leader_at) = (Vec2::new(0.3, 1.0), Vec2::new(end[0], end[1]));
    assert!(segment_intersects_polygon(base, leader_at, &s.obstacles[0]));
    let at1 = plan.agents[1].states[1].position;
    assert!(!segment_intersects_polygon(
        base,
        Vec2::new(at1[0], at1[1]),
        &s.obstacles[0]
    ));

    // The whole `sampled { points: 3 }` MILP accepts the plan: every row of every family holds.
    let sampled = formulate(
        &s,
        &FormulationOptions {
            los: LosEncoding::Sampled { points: 3 },
            ..FormulationOptions::default()
        },
    )
    .expect("formulate sampled");
    let x = sampled
        .encode(&plan)
        .expect("sampled (unsafe) represents the blocked plan");
    let tol = Tolerances::default();
    let check = check_solution(&sampled.model, &x, &tol);
    assert!(check.is_feasible(&tol), "{check}");

    // The safe encodings reject it, and only in line-of-sight rows of the pair {0, 1}: at k = 2, where
    // the link is blocked, and possibly at k = 1, where the link clears the wall's corner by 6 cm but
    // runs so close to parallel to the corner's faces that no line of their direction sets separates
    // (the documented conservatism).
    for los in [LosEncoding::SeparatingLines, LosEncoding::Faces] {
        let f = formulate(
            &s,
            &FormulationOptions {
                los,
                ..FormulationOptions::default()
            },
        )
        .expect("formulate safe");
        assert!(
            f.encode(&plan).is_err(),
            "{los:?} represents a blocked link"
        );
        let x = f.assign(&plan).expect("plan shape");
        let violated: Vec<&str> = f
            .model
            .row_activities(&x)
            .iter()
            .zip(f.model.rows())
            .filter(|(a, r)| **a < r.lower - 1e-6 || **a > r.upper + 1e-6)
            .map(|(_, r)| r.name.as_str())
            .collect();
        assert!(
            violated.contains(&"los_pick_0_1_0_2_0"),
            "{los:?}: {violated:?}"
        );
        assert!(
            violated.iter().all(|r| r.starts_with("los_pick_0_1_0_")),
            "{los:?}: {violated:?}"
        );
    }

    // The verifier's exact test is the judge. At the sample instants: exactly one violation,
    // the blocked link at k = 2.
    let sample_only = VerifyOptions {
        continuous: false,
        ..VerifyOptions::default()
    };
    let report = verify_plan(&s, &plan, &sample_only);
    assert_eq!(report.violations.len(), 1, "{report}");
    let v = &report.violations[0];
    assert_eq!(
        v.kind,
        ViolationKind::LinkBlocked { to: 1, obstacle: 0 },
        "{report}"
    );
    assert_eq!((v.agent, v.step), (Some(0), Some(2)), "{report}");
    assert!(
        v.message.contains("base") && v.message.contains("leader"),
        "{}",
        v.message
    );
    // It crosses the whole 0.3 m wall at slope 0.58/1.9: 0.3·√(1.9² + 0.58²)/1.9 m inside it.
    let inside = 0.3 * (1.9f64.powi(2) + 0.58f64.powi(2)).sqrt() / 1.9;
    assert!((v.amount - inside).abs() < 1e-9, "{} vs {inside}", v.amount);

    // With the continuous checks (the default) the link is blocked at kT + Δt too, and already
    // after step 1's rotation window: 1 s into step 1 the leader has driven from (2.2, 1.2) to
    // (2.2, 1.3325) (ξ = 0.22 m/s, a = −0.055 m/s²), past the corner its line of sight cleared
    // by 6 cm at k = 1.
    let report = verify_plan(&s, &plan, &VerifyOptions::default());
    let after = ViolationKind::LinkBlockedAfterRotation { to: 1, obstacle: 0 };
    let steps: Vec<Option<usize>> = report
        .violations
        .iter()
        .filter(|v| v.kind == after)
        .map(|v| v.step)
        .collect();
    assert_eq!(steps, vec![Some(1), Some(2)], "{report}");
    assert_eq!(report.violations.len(), 3, "{report}");
    let at1 = report.violations.iter().find(|v| v.kind == after).unwrap();
    assert!(at1.message.contains("(2.2000, 1.3325)"), "{}", at1.message);
}

// ---------------------------------------------------------------------------------------------
// No facing
// ---------------------------------------------------------------------------------------------

/// Base, two relays and the leader in a row heading east; no obstacles; 8 m × 8 m region.
const TWO_RELAYS: &str = r#"
name = "two-relays"
[region]
min = [0.0, 0.0]
max = [8.0, 8.0]
[params]
max_horizon = 1
[base]
position = [0.5, 1.0]
heading_deg = 0.0
[[relays]]
position = [1.1, 1.0]
heading_deg = 0.0
[[relays]]
position = [1.7, 1.0]
heading_deg = 0.0
[leader]
position = [2.3, 1.0]
heading_deg = 0.0
[[targets]]
box = [7.0, 7.0, 7.5, 7.5]
"#;

/// A random configuration at k = 1: the receiving relay 2 at `receiver` with heading `g_rx`, the
/// transmitting relay 1 at distance `rho` and bearing `bearing` (relative to the receiver's heading)
/// from it, with heading `g_tx`.
#[derive(Debug, Clone)]
struct FacingCase {
    receiver: (f64, f64),
    g_rx: usize,
    g_tx: usize,
    rho: f64,
    bearing: f64,
}

fn facing_case() -> impl Strategy<Value = FacingCase> {
    (
        (3.3..4.7f64, 3.3..4.7f64),
        0..12usize,
        0..12usize,
        0.0..3.1f64,
        // Half of the bearings near the receiver's heading, where its cone is.
        prop_oneof![-PI..PI, -0.7..0.7f64],
    )
        .prop_map(|(receiver, g_rx, g_tx, rho, bearing)| FacingCase {
            receiver,
            g_rx,
            g_tx,
            rho,
            bearing,
        })
}

#[test]
fn no_facing_encodings_agree_with_the_unshrunk_cone() {
    let s = Scenario::from_toml_str(TWO_RELAYS, "two_relays.toml").expect("valid scenario");
    let probes: Vec<(NoFacingEncoding, Formulation, FamilyRows)> =
        [NoFacingEncoding::Compact, NoFacingEncoding::Paper]
            .into_iter()
            .map(|enc| {
                let f = formulate(
                    &s,
                    &FormulationOptions {
                        no_facing: enc,
                        ..FormulationOptions::default()
                    },
                )
                .expect("formulate");
                let rows = FamilyRows::new(&f.model, "no_facing");
                (enc, f, rows)
            })
            .collect();
    let base_plan = idle_plan(&s);
    let cone = s.light_cone();
    let counts = RefCell::new((0usize, 0usize, 0usize));
    let result = runner(400).run(&facing_case(), |c| {
        let rj = Vec2::new(c.receiver.0, c.receiver.1);
        let psi_rx = s.heading_angle(c.g_rx);
        let dir = psi_rx + c.bearing;
        let ri = rj + Vec2::new(dir.cos(), dir.sin()) * c.rho;
        let mut plan = base_plan.clone();
        for (i, p, g) in [(1, ri, c.g_tx), (2, rj, c.g_rx)] {
            let st = &mut plan.agents[i].states[1];
            st.position = [p.x, p.y];
            st.heading_index = g;
            st.heading = s.heading_angle(g);
        }
        plan.links[1] = vec![Link::new(1, 2)];
        // The transmitter outside the receiver's own unshrunk cone polytope (closed: the boundary is
        // outside enough, as `const:front_1` uses ≥).
        let sd = cone.polytope(psi_rx).translate(rj).signed_distance(ri);
        if sd.abs() <= BAND {
            return Ok(());
        }
        let outside = sd > 0.0;
        let mut verdicts = Vec::new();
        for (enc, f, rows) in &probes {
            let x = f.assign(&plan).expect("plan shape");
            let ok = rows.admits(&x);
            prop_assert_eq!(
                ok.is_ok(),
                outside,
                "{:?}: transmitter at ({:?}, {:?}), receiver at ({:?}, {:?}) heading {}°, signed distance {}: {:?}",
                enc, ri.x, ri.y, rj.x, rj.y, 30 * c.g_rx, sd, ok
            );
            verdicts.push(ok.is_ok());
        }
        prop_assert_eq!(verdicts[0], verdicts[1]);
        // The verifier's facing check agrees (the other violations of the jump are not its subject).
        let report = verify_plan(&s, &plan, &VerifyOptions::default());
        let facing = report.violations.iter().any(|v| {
            v.kind == ViolationKind::LinkFacing { to: 2 } && v.agent == Some(1) && v.step == Some(1)
        });
        prop_assert_eq!(facing, !outside, "verifier: {}", report);
        let mut n = counts.borrow_mut();
        n.0 += 1;
        n.1 += usize::from(outside);
        n.2 += usize::from(!outside);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (cases, admitted, facing) = counts.into_inner();
    println!("{cases} configurations: {admitted} admitted, {facing} facing");
    assert!(
        cases >= 300 && admitted >= 50 && facing >= 50,
        "{cases} {admitted} {facing}"
    );
}

#[test]
fn light_cone_encodings_agree_with_the_shrunk_cone_polytope() {
    let s = Scenario::from_toml_str(TWO_RELAYS, "two_relays.toml").expect("valid scenario");
    let mut probes = Vec::new();
    for chain in [ChainMode::Free, ChainMode::Fixed] {
        for cone in ConeEncoding::ALL {
            let options = FormulationOptions {
                chain,
                cone,
                ..FormulationOptions::default()
            };
            let f = formulate(&s, &options).expect("formulate");
            // The rows of the link 1 → 2 at k = 1: their names carry `_1_2_1` after the prefix.
            let rows = FamilyRows::matching(&f.model, &["light_cone"], |name| {
                let numbers: Vec<&str> = name
                    .split('_')
                    .skip_while(|t| t.parse::<usize>().is_err())
                    .take(3)
                    .collect();
                numbers == ["1", "2", "1"]
            });
            probes.push((options, f, rows));
        }
    }
    let base_plan = idle_plan(&s);
    let d = s.shrink_distance();
    let cone = s.light_cone();
    let counts = RefCell::new((0usize, 0usize, 0usize));
    // The transmitter (relay 1) at a random place and heading, the receiver (relay 2) at a random
    // distance and bearing from it; with or without the link 1 → 2 at k = 1 (the fixed chain
    // always has it).
    let strategy = (
        (3.3..4.7f64, 3.3..4.7f64),
        0..12usize,
        0.0..3.2f64,
        prop_oneof![-PI..PI, -0.7..0.7f64],
        any::<bool>(),
    );
    let result = runner(300).run(&strategy, |(tx, g, rho, bearing, linked)| {
        let ri = Vec2::new(tx.0, tx.1);
        let psi = s.heading_angle(g);
        let rj = ri + Vec2::new((psi + bearing).cos(), (psi + bearing).sin()) * rho;
        let mut plan = base_plan.clone();
        for (i, p) in [(1, ri), (2, rj)] {
            plan.agents[i].states[1].position = [p.x, p.y];
        }
        let st = &mut plan.agents[1].states[1];
        st.heading_index = g;
        st.heading = psi;
        let sd = cone
            .shrunk_polytope(psi, d)
            .expect("shrunk cone")
            .translate(ri)
            .signed_distance(rj);
        if sd.abs() <= BAND {
            return Ok(());
        }
        for (options, f, rows) in &probes {
            let mut p = plan.clone();
            let with_link = linked || options.chain == ChainMode::Fixed;
            p.links[1] = if with_link {
                vec![Link::new(1, 2)]
            } else {
                Vec::new()
            };
            let x = f.assign(&p).expect("plan shape");
            let ok = rows.admits(&x);
            let inside = sd < 0.0;
            prop_assert_eq!(
                ok.is_ok(),
                inside || !with_link,
                "{:?}: transmitter at ({:?}, {:?}) heading {}°, receiver at ({:?}, {:?}), link {}, signed distance {}: {:?}",
                options, ri.x, ri.y, 30 * g, rj.x, rj.y, with_link, sd, ok
            );
        }
        let mut n = counts.borrow_mut();
        n.0 += 1;
        n.1 += usize::from(sd < 0.0);
        n.2 += usize::from(sd > 0.0 && linked);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (cases, inside, rejected) = counts.into_inner();
    println!(
        "{cases} configurations: {inside} inside the shrunk cone, {rejected} outside with the link"
    );
    assert!(
        cases >= 250 && inside >= 40 && rejected >= 40,
        "{cases} {inside} {rejected}"
    );
}

// ---------------------------------------------------------------------------------------------
// Dynamics and heading encodings
// ---------------------------------------------------------------------------------------------

/// Base, two relays and the leader in a 20 m × 20 m region (no robot can leave it in 4 steps); the
/// base rotates; no obstacles; the target within reach at k = 4.
const OPEN_FIELD: &str = r#"
name = "open-field"
[region]
min = [0.0, 0.0]
max = [20.0, 20.0]
[params]
max_horizon = 4
[base]
position = [9.4, 10.0]
heading_deg = 0.0
rotates = true
[[relays]]
position = [10.0, 10.0]
heading_deg = 0.0
[[relays]]
position = [10.6, 10.0]
heading_deg = 0.0
[leader]
position = [11.2, 10.0]
heading_deg = 0.0
[[targets]]
box = [12.0, 9.8, 12.4, 10.2]
"#;

/// Every heading × dynamics encoding.
fn every_dynamics_and_heading_encoding() -> Vec<FormulationOptions> {
    let mut out = Vec::new();
    for heading in [
        HeadingEncoding::Wrap,
        HeadingEncoding::Adjacency,
        HeadingEncoding::Flow,
    ] {
        for dynamics in DynamicsEncoding::ALL {
            out.push(FormulationOptions {
                heading,
                dynamics,
                ..FormulationOptions::default()
            });
        }
    }
    for heading in [HeadingEncoding::Wrap, HeadingEncoding::Flow] {
        out.push(FormulationOptions {
            heading,
            heading_binaries: rccs_model::formulation::HeadingBinaries::Log,
            ..FormulationOptions::default()
        });
    }
    out
}

/// One encoding's formulation and the rows of its families `dynamics`, `heading_increments` and `cost`.
struct MotionProbe {
    options: FormulationOptions,
    formulation: Formulation,
    rows: FamilyRows,
    /// The rows of `dynamics` alone.
    dynamics: FamilyRows,
}

impl MotionProbe {
    fn all(s: &Scenario) -> Vec<MotionProbe> {
        every_dynamics_and_heading_encoding()
            .into_iter()
            .map(|options| {
                let formulation = formulate(s, &options).expect("formulate");
                let rows = FamilyRows::of(
                    &formulation.model,
                    &["dynamics", "heading_increments", "cost"],
                );
                let dynamics = FamilyRows::new(&formulation.model, "dynamics");
                MotionProbe {
                    options,
                    formulation,
                    rows,
                    dynamics,
                }
            })
            .collect()
    }

    /// Whether the rows admit `plan`, and the model's objective at its vector.
    fn admits(&self, plan: &Plan) -> (Result<(), String>, f64) {
        let x = self.formulation.assign(plan).expect("plan shape");
        (
            self.rows.admits(&x),
            self.formulation.model.objective_value(&x),
        )
    }
}

/// Random controls: per robot speeds ξ(1..=N̄) in [0, ξ_max] (ξ(0) = 0, some exactly 0) and heading
/// increments of −2..=2 grid steps (±60° on the 30° grid); the base only turns.
fn motion_controls(s: &Scenario) -> impl Strategy<Value = Vec<AgentControls>> + use<> {
    let n = s.params.max_horizon;
    let t = s.params.sampling_period;
    let xi_max = s.params.speed_max;
    let n_psi = s.params.orientations;
    let starts: Vec<usize> = s.agents.iter().map(|a| a.heading_index).collect();
    let base = s.base_index();
    let speed = prop_oneof![Just(0.0), 0.0..=xi_max];
    proptest::collection::vec(
        (
            proptest::collection::vec(speed, n),
            proptest::collection::vec(-2i64..=2, n),
        ),
        s.n_agents(),
    )
    .prop_map(move |per_agent| {
        per_agent
            .into_iter()
            .enumerate()
            .map(|(i, (speeds, turns))| {
                let mut heading_index = vec![starts[i]];
                for d in turns {
                    let g = *heading_index.last().expect("non-empty") as i64 + d;
                    heading_index.push(g.rem_euclid(n_psi as i64) as usize);
                }
                let accel = if i == base {
                    vec![0.0; n]
                } else {
                    let mut prev = 0.0;
                    speeds
                        .iter()
                        .map(|&xi| {
                            let a = (xi - prev) / t;
                            prev = xi;
                            a
                        })
                        .collect()
                };
                AgentControls {
                    accel,
                    heading_index,
                }
            })
            .collect()
    })
}

fn chain_plan(s: &Scenario, controls: &[AgentControls]) -> Plan {
    let n = s.params.max_horizon;
    let chain: Vec<Link> = (1..s.n_agents()).map(|j| Link::new(j - 1, j)).collect();
    Plan::from_controls(s, controls, vec![chain; n + 1], vec![n; s.targets.len()]).expect("plan")
}

#[test]
fn every_dynamics_and_heading_encoding_admits_exactly_the_dynamic_plans() {
    let s = Scenario::from_toml_str(OPEN_FIELD, "open_field.toml").expect("valid scenario");
    let probes = MotionProbe::all(&s);
    let counts = RefCell::new((0usize, 0usize));
    let shifts = prop_oneof![Just(1usize), Just(11), Just(6)];
    let result = runner(60).run(
        &(
            motion_controls(&s),
            any::<proptest::sample::Index>(),
            shifts,
        ),
        |(controls, pick, shift)| {
            let plan = chain_plan(&s, &controls);
            for p in &probes {
                let (ok, objective) = p.admits(&plan);
                prop_assert!(
                    ok.is_ok(),
                    "{:?} rejects a dynamic plan: {:?}",
                    p.options,
                    ok
                );
                prop_assert!(
                    (objective - plan.objective).abs() <= 1e-9 * plan.objective.abs().max(1.0),
                    "{:?}: model objective {} vs the plan's {}",
                    p.options,
                    objective,
                    plan.objective
                );
            }
            // One heading changed by ±30° or reversed under a robot that moves in that step.
            let moving: Vec<(usize, usize)> = (0..s.n_agents())
                .filter(|&i| i != s.base_index())
                .flat_map(|i| (1..s.params.max_horizon).map(move |k| (i, k)))
                .filter(|&(i, k)| plan.agents[i].states[k].displacement > 0.05)
                .collect();
            if moving.is_empty() {
                return Ok(());
            }
            let (i, k) = moving[pick.index(moving.len())];
            let mut bad = plan.clone();
            let st = &mut bad.agents[i].states[k];
            st.heading_index = (st.heading_index + shift) % 12;
            st.heading = s.heading_angle(st.heading_index);
            for p in &probes {
                let x = p.formulation.assign(&bad).expect("plan shape");
                prop_assert!(
                    p.dynamics.admits(&x).is_err(),
                    "{:?}: the dynamics rows admit robot {} moving off its heading at step {}",
                    p.options,
                    i,
                    k
                );
            }
            let mut c = counts.borrow_mut();
            c.0 += 1;
            c.1 += moving.len();
            Ok(())
        },
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    let (perturbed, moving) = counts.into_inner();
    println!("{perturbed} perturbed plans ({moving} moving steps)");
    assert!(perturbed >= 30, "{perturbed}");
}

#[test]
fn every_heading_encoding_rejects_a_turn_beyond_the_bounds_and_prices_an_allowed_one() {
    let s = Scenario::from_toml_str(OPEN_FIELD, "open_field.toml").expect("valid scenario");
    let probes = MotionProbe::all(&s);
    let n = s.params.max_horizon;
    let idle: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect();
    // The leader turns in place at k = 1 → 2 by 60° (allowed) or 90° (beyond Δψ_max), and the
    // base by −60° across the wrap (0° → 300°).
    for (turn, allowed) in [(2usize, true), (3, false)] {
        let mut controls = idle.clone();
        let leader = s.leader_index();
        for k in 2..=n {
            controls[leader].heading_index[k] = turn;
            controls[s.base_index()].heading_index[k] = 10;
        }
        let plan = chain_plan(&s, &controls);
        let turning = (turn as f64 * 30f64.to_radians()) + 60f64.to_radians();
        assert!((plan.objective - (n as f64 + 0.1 * turning)).abs() < 1e-12);
        for p in &probes {
            let (ok, objective) = p.admits(&plan);
            assert_eq!(
                ok.is_ok(),
                allowed,
                "{:?}, {}°: {ok:?}",
                p.options,
                30 * turn
            );
            if allowed {
                assert!((objective - plan.objective).abs() < 1e-9, "{:?}", p.options);
            } else {
                let message = ok.unwrap_err();
                assert!(
                    ["adj_", "flow_", "dpsibar_"]
                        .iter()
                        .any(|r| message.contains(r)),
                    "{:?}: {message}",
                    p.options
                );
            }
        }
    }
}
