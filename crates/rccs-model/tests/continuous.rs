//! The verifier's continuous-time checks: hand-built plans that pass every check at the sample instants kT and fail between them (a body through a thin wall, two robots through each other with both moving) or at kT + Δt after the rotation window (a link out of the true cone, blocked, or facing); and the first wave's showcase plan of the paper mission, whose relay drives through the other relay.

use rccs_model::plan::{AgentControls, Link, Plan};
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, VerifyReport, ViolationKind};

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "inline.toml").unwrap_or_else(|e| panic!("test scenario: {e}"))
}

fn idle(s: &Scenario) -> Vec<AgentControls> {
    let n = s.params.max_horizon;
    s.agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect()
}

fn sample_only(s: &Scenario, p: &Plan) -> VerifyReport {
    verify_plan(
        s,
        p,
        &VerifyOptions {
            continuous: false,
            ..VerifyOptions::default()
        },
    )
}

/// Valid at every kT, and the continuous verifier reports exactly one violation, of `kind`, for
/// `agent` at `step`; returns it.
fn only_between_samples(
    s: &Scenario,
    p: &Plan,
    kind: ViolationKind,
    agent: usize,
    step: usize,
) -> rccs_model::verify::Violation {
    let at_samples = sample_only(s, p);
    assert!(at_samples.is_valid(), "{at_samples}");
    let r = verify_plan(s, p, &VerifyOptions::default());
    assert_eq!(r.violations.len(), 1, "{r}");
    let v = r.violations[0].clone();
    assert_eq!(v.kind, kind, "{r}");
    assert!(v.kind.is_continuous());
    assert_eq!((v.agent, v.step), (Some(agent), Some(step)), "{r}");
    v
}

/// Base and leader on the line y = 1.5, facing +x; a 0.15 m wall stands above the line.
const WALL: &str = r#"
name = "wall-above-the-line"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[leader]
position = [0.9, 1.5]
[[obstacles]]
box = [1.7, 1.6, 1.85, 2.2]
[[targets]]
box = [2.5, 1.4, 2.8, 1.6]
"#;

#[test]
fn a_step_past_a_thin_wall_is_caught_between_the_samples() {
    let s = scenario(WALL);
    let mut c = idle(&s);
    // x = 0.9 → 1.34 → 2.22 → 2.66: the step 1 → 2 is 0.88 m long and passes under the wall,
    // 0.1 m below it; the padded body reaches 0.169 m above its centre, into the wall.
    c[1].accel = vec![0.055, 0.0, -0.055];
    let p = Plan::from_controls(&s, &c, vec![vec![Link::new(0, 1)]; 4], vec![3]).unwrap();
    let x = |k: usize| p.agents[1].states[k].position[0];
    assert!((x(1) - 1.34).abs() < 1e-12 && (x(2) - 2.22).abs() < 1e-12);
    let v = only_between_samples(
        &s,
        &p,
        ViolationKind::SweptObstacleCollision { obstacle: 0 },
        1,
        1,
    );
    // The grown wall starts at y = 1.6 − 0.169 = 1.431: 0.069 m below the centre line.
    assert!((v.amount - 0.069).abs() < 1e-9, "{}", v.amount);
    // It names the segment and the obstacle; the padded body crosses the grown wall
    // (x ∈ [1.531, 2.019]) over 0.488 / 0.88 = 55 % of the step, the centre line misses the wall.
    for part in [
        "leader",
        "step 1 → 2",
        "obstacles[0]",
        "bare obstacle over 0 %",
        "over 55 %",
    ] {
        assert!(v.message.contains(part), "{part} not in: {}", v.message);
    }
}

/// Base, one relay and the leader on the line y = 1.5, all facing +x; the leader 0.84 m ahead
/// of the relay.
const CONVOY: &str = r#"
name = "convoy"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[[relays]]
position = [0.9, 1.5]
[leader]
position = [1.74, 1.5]
[[targets]]
box = [2.5, 1.4, 2.8, 1.6]
"#;

#[test]
fn two_robots_moving_into_each_other_within_a_step_are_caught() {
    let s = scenario(CONVOY);
    let mut c = idle(&s);
    // Step 1: the relay brakes from 0.22 m/s to rest while the leader, 0.4 m ahead, starts
    // from rest: both drive 0.44 m and are 0.4 m apart at k = 1 and at k = 2, but at mid-step
    // the relay has driven 0.33 m and the leader 0.11 m: 0.18 m apart.
    c[1].accel = vec![0.055, -0.055, 0.0];
    c[2].accel = vec![0.0, 0.055, -0.055];
    let links = vec![vec![Link::new(0, 1), Link::new(0, 2)]; 4];
    let p = Plan::from_controls(&s, &c, links, vec![3]).unwrap();
    for k in 1..=2 {
        let gap = p.agents[2].states[k].position[0] - p.agents[1].states[k].position[0];
        assert!((gap - 0.4).abs() < 1e-12, "k = {k}: {gap}");
    }
    let v = only_between_samples(
        &s,
        &p,
        ViolationKind::SweptRobotCollision { other: 2 },
        1,
        1,
    );
    assert!(
        (v.amount - (s.body_side() - 0.18)).abs() < 1e-9,
        "{}",
        v.amount
    );
    assert!(v.message.contains("t = 6.000 s"), "{}", v.message);
}

/// Base → relay → leader: the relay faces +x, the leader (facing +90°) is ahead of it near the
/// left edge of its cone.
const DRIFT: &str = r#"
name = "drift"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.0]
[[relays]]
position = [0.9, 1.0]
[leader]
position = [2.54, 0.9641]
heading_deg = 90.0
[[targets]]
box = [2.4, 1.7, 2.7, 2.0]
"#;

#[test]
fn a_link_that_holds_at_kt_but_not_at_kt_plus_dt_is_caught() {
    let s = scenario(DRIFT);
    let mut c = idle(&s);
    // Step 0: both reach 0.22 m/s (the relay along +x, the leader along +y); step 1 they brake
    // to rest. At k = 1 the leader is (1.2, 0.4041) from the relay: 0.25 m inside the left
    // radial side of the relay's cone, 0.03 m more than the shrink d = 0.22 m asks. In the
    // next Δt = 1 s the leader drives 0.1925 m up and the relay 0.1925 m forward: the leader's
    // offset changes by (−0.1925, 0.1925), 0.263 m across that side, more than d.
    c[1].accel = vec![0.055, -0.055, 0.0];
    c[2].accel = vec![0.055, -0.055, 0.0];
    // At k = 2 the leader (at (2.54, 1.8441), stopped) is off the relay's cone and the base
    // serves it directly.
    let mut links = vec![vec![Link::new(0, 1), Link::new(1, 2)]; 2];
    links.extend(vec![vec![Link::new(0, 1), Link::new(0, 2)]; 2]);
    let p = Plan::from_controls(&s, &c, links, vec![2]).unwrap();
    let cone = s.light_cone();
    let (r1, l1) = (
        p.agents[1].states[1].position,
        p.agents[2].states[1].position,
    );
    let rel = rccs_model::geometry::Vec2::new(l1[0] - r1[0], l1[1] - r1[1]);
    let margin = cone.sector_margin(0.0, rel, s.shrink_distance());
    assert!((margin - 0.03).abs() < 1e-4, "{margin}");
    let v = only_between_samples(
        &s,
        &p,
        ViolationKind::LinkOutOfConeAfterRotation { to: 2 },
        1,
        1,
    );
    // 0.25 − 0.1925·(sin 30° + cos 30°) outside the true sector.
    let expected = 0.1925 * (0.5 + 3f64.sqrt() / 2.0) - 0.25;
    assert!(
        (v.amount - expected).abs() < 1e-3,
        "{} vs {expected}",
        v.amount
    );
    assert!(v.message.contains("t = kT + Δt = 5.000 s"), "{}", v.message);
}

/// Base → leader along +x; a 5 cm post below the line of sight, near the leader, which drives
/// down (270°) past it.
const POST: &str = r#"
name = "post"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[leader]
position = [1.9, 1.66]
heading_deg = 270.0
[[obstacles]]
box = [1.6, 1.33, 1.65, 1.38]
[[targets]]
box = [1.8, 1.1, 2.0, 1.3]
"#;

#[test]
fn a_line_of_sight_swept_across_a_post_is_caught_at_kt_plus_dt() {
    let s = scenario(POST);
    let mut c = idle(&s);
    // y = 1.66 → 1.44 → 1.22: at k = 1 the line of sight passes above the post, at k = 2 below
    // it, and 1 s after k = 1 (y = 1.344) through it.
    c[1].accel = vec![0.0275, -0.0275, 0.0];
    let p = Plan::from_controls(&s, &c, vec![vec![Link::new(0, 1)]; 4], vec![2]).unwrap();
    let v = only_between_samples(
        &s,
        &p,
        ViolationKind::LinkBlockedAfterRotation { to: 1, obstacle: 0 },
        0,
        1,
    );
    assert!(v.amount > 0.0);
    assert!(v.message.contains("(1.9000, 1.3438)"), "{}", v.message);
}

/// Base → relay A → relay B on a 15° heading grid; B is turned to 225° and moved after
/// validation so that A, which drives towards it, is just outside B's cone at k = 1.
const FACE: &str = r#"
name = "face"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
orientations = 24
[base]
position = [0.3, 1.0]
[[relays]]
position = [0.9, 1.0]
[[relays]]
position = [1.5, 1.0]
[leader]
position = [2.1, 1.0]
[[targets]]
box = [2.5, 0.6, 2.7, 0.8]
"#;

#[test]
fn a_transmitter_driving_into_the_receivers_cone_is_caught_at_kt_plus_dt() {
    let mut s = scenario(FACE);
    // A reaches (1.34, 1.0) at k = 1 with 0.22 m/s. B stands 1 m from it at a bearing of 13°;
    // A is 2° (3.5 cm) outside B's cone [195°, 255°] then, and 1 s later, 0.1925 m closer, 1.6°
    // inside it. The leader waits where the base sees it directly.
    let b = rccs_model::geometry::Vec2::new(
        1.34 + 13f64.to_radians().cos(),
        1.0 + 13f64.to_radians().sin(),
    );
    s.agents[2].position = b;
    s.agents[2].heading_index = 15;
    s.agents[3].position = rccs_model::geometry::Vec2::new(2.6, 0.7);
    let mut c = idle(&s);
    c[1].accel = vec![0.055, -0.055, 0.0];
    let mut links = vec![vec![Link::new(0, 1), Link::new(1, 2), Link::new(0, 3)]; 2];
    links.extend(vec![vec![Link::new(0, 1), Link::new(0, 3)]; 2]);
    let p = Plan::from_controls(&s, &c, links, vec![0]).unwrap();
    let v = only_between_samples(
        &s,
        &p,
        ViolationKind::LinkFacingAfterRotation { to: 2 },
        1,
        1,
    );
    assert!(v.amount > 0.01 && v.amount < 0.05, "{}", v.amount);
}

/// The first wave's showcase plan of `scenarios/paper_4x3.toml` (formerly
/// `docs/paper-4x3/plan.json`), verified and written by `rccs plan` before the continuous checks
/// existed.
#[test]
fn the_first_showcase_plan_drives_relay_1_through_relay_2() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/paper_4x3.toml"
    );
    let s = Scenario::from_file(path).unwrap_or_else(|e| panic!("{e}"));
    let plan = Plan::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/paper_4x3_sample_only_plan.json"
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    let at_samples = sample_only(&s, &plan);
    assert!(at_samples.is_valid(), "{at_samples}");
    let r = verify_plan(&s, &plan, &VerifyOptions::default());
    assert!(!r.is_valid());
    assert!(r.violations.iter().all(|v| v.kind.is_continuous()), "{r}");
    // Between steps 4 and 5 relay 1 drives from (1.516, 2.2) to (2.278, 1.76) while relay 2
    // waits at (1.897, 1.98): their centres coincide at mid-step.
    let v = r
        .violations
        .iter()
        .find(|v| v.kind == ViolationKind::SweptRobotCollision { other: 2 } && v.step == Some(4))
        .unwrap_or_else(|| panic!("relay 1 through relay 2 not found in\n{r}"));
    assert_eq!(v.agent, Some(1));
    assert!((v.amount - s.body_side()).abs() < 1e-3, "{}", v.amount);
    assert!(
        v.message.contains("relays[0]") && v.message.contains("relays[1]"),
        "{}",
        v.message
    );
}

/// The optimal plans of issue 20's three cases with the rows of the sample instants only (the
/// paper's formulation, `collision = "samples"`, `links = "samples"`, HiGHS): valid at every kT,
/// and each drives its leader through the obstacle between two samples.
#[test]
fn the_sample_only_plans_of_the_issue_cases_drive_through_their_obstacles() {
    for (name, leader, step, segment, crossing) in [
        ("thin_wall", 1, 1, "step 1 → 2", "bare obstacle over 16 %"),
        ("triangle", 1, 2, "step 2 → 3", "bare obstacle over 0 %"),
        ("corner", 2, 1, "step 1 → 2", "bare obstacle over 0 %"),
    ] {
        let s = Scenario::from_file(format!(
            "{}/../../scenarios/{name}.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap_or_else(|e| panic!("{e}"));
        let plan = Plan::from_file(format!(
            "{}/tests/data/{name}_sample_only_plan.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap_or_else(|e| panic!("{e}"));
        let at_samples = sample_only(&s, &plan);
        assert!(at_samples.is_valid(), "{name}: {at_samples}");
        let r = verify_plan(&s, &plan, &VerifyOptions::default());
        assert_eq!(r.violations.len(), 1, "{name}: {r}");
        let v = &r.violations[0];
        assert_eq!(
            v.kind,
            ViolationKind::SweptObstacleCollision { obstacle: 0 },
            "{name}: {r}"
        );
        assert_eq!((v.agent, v.step), (Some(leader), Some(step)), "{name}");
        // The message names the robot, the segment and the obstacle.
        for part in ["leader", segment, "obstacles[0]", crossing] {
            assert!(
                v.message.contains(part),
                "{name}: {part} not in {}",
                v.message
            );
        }
    }
}

/// The paper mission's showcase plan of the default formulation (`docs/paper-4x3/plan.json` when
/// this fixture was copied: `rccs plan scenarios/paper_4x3.toml --time-limit 170 --portfolio 2`)
/// passes every check, the continuous ones included.
#[test]
fn the_default_showcase_plan_passes_the_continuous_checks() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/paper_4x3.toml"
    );
    let s = Scenario::from_file(path).unwrap_or_else(|e| panic!("{e}"));
    let plan = Plan::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/paper_4x3_default_plan.json"
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    let r = verify_plan(&s, &plan, &VerifyOptions::default());
    assert!(r.is_valid(), "{r}");
    assert_eq!(plan.horizon, 8);
}
