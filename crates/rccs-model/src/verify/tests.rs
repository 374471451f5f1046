//! Unit tests of the verifier on a tiny base–relay–leader scenario.

use super::*;
use crate::geometry::ConvexPolygon;
use crate::plan::{AgentControls, Link};
use crate::scenario::Role;
use std::f64::consts::PI;

/// Base, one relay and a leader on a line; the leader starts at 330° on its target.
const TINY: &str = r#"
name = "tiny"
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
position = [1.5, 1.5]
heading_deg = 330.0
[[targets]]
box = [1.4, 1.4, 1.6, 1.6]
"#;

fn tiny() -> Scenario {
    Scenario::from_toml_str(TINY, "tiny.toml").unwrap()
}

fn chain() -> Vec<Link> {
    vec![Link::new(0, 1), Link::new(1, 2)]
}

/// Everyone idle except the leader, which turns 330° → 0° at step 1.
fn tiny_plan(s: &Scenario) -> Plan {
    let mut controls: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(3, a.heading_index))
        .collect();
    controls[2].heading_index = vec![11, 0, 0, 0];
    Plan::from_controls(s, &controls, vec![chain(); 4], vec![0]).unwrap()
}

fn verify(s: &Scenario, p: &Plan) -> VerifyReport {
    verify_plan(s, p, &VerifyOptions::default())
}

fn only(report: &VerifyReport, names: &[&str]) {
    assert!(!report.is_valid(), "expected a violation");
    let got = report.kind_names();
    for n in &got {
        assert!(names.contains(n), "unexpected {n} in\n{report}");
    }
    for n in names {
        assert!(got.contains(n), "missing {n} in\n{report}");
    }
}

#[test]
fn wrapped_turn_330_to_0_is_plus_30_and_costs_30_degrees() {
    let s = tiny();
    let plan = tiny_plan(&s);
    let r = verify(&s, &plan);
    assert!(r.is_valid(), "{r}");
    assert_eq!(r.checked_steps, 4);
    assert!((r.recomputed_objective - 0.1 * PI / 6.0).abs() < 1e-12);
    assert!((plan.agents[2].states[0].heading_increment - PI / 6.0).abs() < 1e-12);
    assert!(r.to_string().starts_with("plan valid: 4 steps checked"));
}

#[test]
fn heading_field_and_increment_field_are_checked() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.agents[2].states[1].heading = 2.0 * PI; // index 0 means 0 rad, not 2π
    let r = verify(&s, &p);
    assert!(r.has(|k| *k == ViolationKind::HeadingOffGrid));
    let mut p = tiny_plan(&s);
    p.agents[2].states[0].heading_increment = -11.0 * PI / 6.0; // unwrapped
    only(&verify(&s, &p), &["heading_increment"]);
    let mut p = tiny_plan(&s);
    p.agents[1].states[2].heading_index = 12;
    let r = verify(&s, &p);
    assert!(r.has(|k| *k == ViolationKind::HeadingOffGrid));
}

#[test]
fn initial_state_and_dynamics() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.agents[1].states[0].speed = 0.1;
    let r = verify(&s, &p);
    assert!(r.has(|k| *k == ViolationKind::InitialState), "{r}");
    let mut p = tiny_plan(&s);
    p.agents[2].states[0].heading_index = 0;
    p.agents[2].states[0].heading = 0.0;
    let r = verify(&s, &p);
    assert!(r.has(|k| *k == ViolationKind::InitialState), "{r}");
    // A displacement field that disagrees with ξT + aT²/2.
    let mut p = tiny_plan(&s);
    p.agents[1].states[1].displacement = 0.1;
    only(&verify(&s, &p), &["dynamics"]);
    // A position jump between steps 1 and 2.
    let mut p = tiny_plan(&s);
    p.agents[1].states[2].position[1] += 0.01;
    p.agents[1].states[3].position[1] += 0.01;
    let r = verify(&s, &p);
    only(&r, &["dynamics"]);
    let v = r.worst(|k| *k == ViolationKind::Dynamics).unwrap();
    assert_eq!((v.agent, v.step), (Some(1), Some(2)));
    assert!((v.amount - 0.01).abs() < 1e-9);
    // Speed update: ξ(k+1) = ξ(k) + a(k)T with an acceleration the speed ignores.
    let mut p = tiny_plan(&s);
    p.agents[1].states[1].accel = 0.05;
    let r = verify(&s, &p);
    assert!(r.has(|k| *k == ViolationKind::Dynamics));
    assert!(r.has(|k| *k == ViolationKind::Objective));
}

#[test]
fn accel_and_region_bounds() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.agents[2].states[1].accel = 0.2;
    let r = verify(&s, &p);
    let v = r.worst(|k| *k == ViolationKind::AccelBound).unwrap();
    assert!((v.amount - 0.1).abs() < 1e-12);
    // A hand-made scenario whose region leaves the base outside the free region.
    let mut small = tiny();
    small.region.min.x = 0.2;
    let r = verify(&small, &tiny_plan(&small));
    let v = r.worst(|k| *k == ViolationKind::Region).unwrap();
    assert_eq!(v.agent, Some(0));
    assert!((v.amount - (0.2 + small.body_side() / 2.0 - 0.3)).abs() < 1e-12);
    assert_eq!(r.count(|k| *k == ViolationKind::Region), 4);
}

#[test]
fn invalid_links_are_reported_and_ignored_for_geometry() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.links[1].push(Link::new(2, 1)); // leader transmits
    p.links[1].push(Link::new(1, 0)); // base receives
    p.links[1].push(Link::new(1, 1)); // self link
    p.links[1].push(Link::new(0, 7)); // unknown agent
    let r = verify(&s, &p);
    only(&r, &["invalid_link"]);
    assert_eq!(
        r.count(|k| matches!(k, ViolationKind::InvalidLink { .. })),
        4
    );
    assert!(r.has(|k| *k == ViolationKind::InvalidLink { to: 7 }));
    // An extra valid link (base → leader) is fine: links need not form a minimal chain.
    let mut p = tiny_plan(&s);
    p.links[2].push(Link::new(0, 2));
    assert!(verify(&s, &p).is_valid());
}

#[test]
fn chain_over_the_links() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.links[2] = vec![Link::new(0, 1)];
    let r = verify(&s, &p);
    only(&r, &["chain_broken"]);
    assert_eq!(r.violations[0].step, Some(2));
    // The direct link alone is a chain.
    let mut p = tiny_plan(&s);
    p.links[2] = vec![Link::new(0, 2)];
    assert!(verify(&s, &p).is_valid());
}

#[test]
fn grazing_line_of_sight_is_clear_crossing_is_blocked() {
    // Obstacles added by hand (validation would refuse a touching initial link).
    let mut s = tiny();
    let mut p = tiny_plan(&s);
    p.links = vec![vec![Link::new(0, 2)]; 4];
    // Top face exactly on the line y = 1.5, between the relay and the leader's reach.
    s.obstacles
        .push(ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.5).unwrap());
    let mut far = p.clone();
    for st in &mut far.agents[2].states {
        st.position = [2.8, 1.5];
    }
    // Not the right dynamics or start, but the line of sight is what is looked at here.
    let r = verify(&s, &far);
    assert!(
        !r.has(|k| matches!(k, ViolationKind::LinkBlocked { .. })),
        "{r}"
    );
    // 1 mm higher, the face cuts the segment over its whole width.
    s.obstacles[0] = ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.501).unwrap();
    let r = verify(&s, &far);
    let v = r
        .worst(|k| matches!(k, ViolationKind::LinkBlocked { .. }))
        .unwrap();
    assert_eq!(v.kind, ViolationKind::LinkBlocked { to: 2, obstacle: 0 });
    assert!((v.amount - 0.2).abs() < 1e-9);
    assert_eq!(
        r.count(|k| matches!(k, ViolationKind::LinkBlocked { .. })),
        4
    );
    // With zero tolerance the touching face blocks too.
    s.obstacles[0] = ConvexPolygon::from_box(2.4, 0.5, 2.6, 1.5).unwrap();
    let r = verify_plan(
        &s,
        &far,
        &VerifyOptions {
            tolerance: 0.0,
            ..VerifyOptions::default()
        },
    );
    assert!(r.has(|k| matches!(k, ViolationKind::LinkBlocked { .. })));
}

#[test]
fn tolerance_applies() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    for st in &mut p.agents[1].states {
        st.position[0] += 1e-8;
    }
    assert!(verify(&s, &p).is_valid());
    let strict = verify_plan(
        &s,
        &p,
        &VerifyOptions {
            tolerance: 1e-10,
            ..VerifyOptions::default()
        },
    );
    only(&strict, &["initial_state"]);
    // A negative or NaN tolerance behaves as 0.
    for tolerance in [-1.0, f64::NAN] {
        let r = verify_plan(
            &s,
            &p,
            &VerifyOptions {
                tolerance,
                ..VerifyOptions::default()
            },
        );
        assert!(r.has(|k| *k == ViolationKind::InitialState));
    }
}

#[test]
fn malformed_plans_never_panic() {
    let s = tiny();
    let base = tiny_plan(&s);
    let mut variants = Vec::new();
    let mut p = base.clone();
    p.agents.pop();
    variants.push(p);
    let mut p = base.clone();
    p.agents.push(base.agents[1].clone());
    variants.push(p);
    let mut p = base.clone();
    p.agents[1].states.truncate(2);
    variants.push(p);
    let mut p = base.clone();
    p.agents[2].states.clear();
    variants.push(p);
    let mut p = base.clone();
    p.agents[1].states[2].position[0] = f64::NAN;
    p.agents[2].states[1].speed = f64::INFINITY;
    variants.push(p);
    let mut p = base.clone();
    p.links.clear();
    p.target_visits.clear();
    variants.push(p);
    let mut p = base.clone();
    p.target_visits = vec![99];
    p.horizon = 99;
    p.max_horizon = 1;
    p.objective = f64::NAN;
    p.sampling_period = -1.0;
    variants.push(p);
    let mut p = base.clone();
    p.agents[0].role = Role::Leader;
    p.agents[1].states[1].step = 5;
    p.agents[1].states[1].time = 1.0;
    p.agents[1].states[3].accel = 0.01;
    variants.push(p);
    let mut p = base.clone();
    p.agents.clear();
    p.links = vec![vec![Link::new(usize::MAX, 0)]];
    variants.push(p);
    for (n, p) in variants.iter().enumerate() {
        let r = verify(&s, p);
        assert!(r.has(|k| *k == ViolationKind::Shape), "variant {n}: {r}");
        let text = r.to_string();
        assert_eq!(text.lines().count(), 1 + r.violations.len());
    }
    // Missing or non-finite states leave the objective unknown and the steps unchecked.
    let r = verify(&s, &variants[4]);
    assert!(r.recomputed_objective.is_nan());
    assert_eq!(r.checked_steps, 2);
    // A target beyond the horizon and N̄.
    let r = verify(&s, &variants[6]);
    assert!(r.has(|k| *k == ViolationKind::Shape));
    // A hand-built scenario without agents, or with an invalid cone, is reported.
    let mut empty = s.clone();
    empty.agents.clear();
    assert!(verify(&empty, &base).has(|k| *k == ViolationKind::Shape));
    let mut bad = s.clone();
    bad.params.cone_aperture = f64::NAN;
    bad.params.robot_size = -1.0;
    bad.params.safety_margin = 0.0;
    let r = verify(&bad, &base);
    assert!(r.count(|k| *k == ViolationKind::Shape) >= 2, "{r}");
}

#[test]
fn missed_and_late_targets() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.target_visits = vec![2];
    p.horizon = 2;
    p.objective += 2.0;
    assert!(verify(&s, &p).is_valid()); // the leader stays on its target
    p.target_visits = vec![3];
    only(&verify(&s, &p), &["target_missed", "shape"]); // visit after N, N != max visit
    let mut far = tiny();
    far.targets[0] = ConvexPolygon::from_box(3.0, 1.4, 3.2, 1.6).unwrap();
    let r = verify(&far, &tiny_plan(&far));
    only(&r, &["target_missed"]);
    assert!((r.violations[0].amount - 1.5).abs() < 1e-12);
}

#[test]
fn report_display_lists_every_violation() {
    let s = tiny();
    let mut p = tiny_plan(&s);
    p.objective = 42.0;
    p.links[3].clear();
    let r = verify(&s, &p);
    only(&r, &["chain_broken", "objective"]);
    let text = r.to_string();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(lines[0].starts_with("plan INVALID: 2 violation(s)"));
    assert!(lines[1].contains("[chain_broken] step 3"), "{text}");
    assert!(lines[2].contains("[objective]"), "{text}");
    let kind = ViolationKind::LinkBlocked { to: 2, obstacle: 1 };
    assert_eq!(kind.to_string(), "link_blocked(to 2, obstacle 1)");
    assert_eq!(kind.name(), "link_blocked");
}

#[test]
fn base_rules() {
    // A 5° grid: the base can turn one step and keep the relay in its shrunk cone.
    let text = TINY.replace("max_horizon = 3", "max_horizon = 3\norientations = 72");
    let mut s = Scenario::from_toml_str(&text, "tiny72.toml").unwrap();
    assert_eq!(s.agents[2].heading_index, 66);
    let mut controls: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(3, a.heading_index))
        .collect();
    controls[0].heading_index = vec![0, 1, 0, 0]; // the base turns 5° and back
    let p = Plan::from_controls(
        &s,
        &controls,
        vec![vec![Link::new(0, 1), Link::new(1, 2)]; 4],
        vec![0],
    )
    .unwrap();
    let r = verify(&s, &p);
    assert!(r.is_valid(), "{r}");
    assert!((r.recomputed_objective - 0.1 * 2.0 * 5f64.to_radians()).abs() < 1e-12);
    s.base_rotates = false;
    let r = verify(&s, &p);
    only(&r, &["base_moved"]);
    assert_eq!(r.violations[0].step, Some(1));
}

#[test]
fn continuous_kinds_are_named_and_switchable() {
    let kinds = [
        (
            ViolationKind::SweptObstacleCollision { obstacle: 1 },
            "swept_obstacle_collision(obstacle 1)",
        ),
        (
            ViolationKind::SweptRobotCollision { other: 2 },
            "swept_robot_collision(other 2)",
        ),
        (
            ViolationKind::LinkOutOfConeAfterRotation { to: 2 },
            "link_out_of_cone_after_rotation(to 2)",
        ),
        (
            ViolationKind::LinkBlockedAfterRotation { to: 2, obstacle: 0 },
            "link_blocked_after_rotation(to 2, obstacle 0)",
        ),
        (
            ViolationKind::LinkFacingAfterRotation { to: 1 },
            "link_facing_after_rotation(to 1)",
        ),
    ];
    for (kind, text) in kinds {
        assert_eq!(kind.to_string(), text);
        assert!(kind.is_continuous());
    }
    assert!(!ViolationKind::RobotCollision { other: 1 }.is_continuous());
    assert!(!ViolationKind::LinkBlocked { to: 1, obstacle: 0 }.is_continuous());
    // The tiny plan (everyone idle, the leader turning) is clear with and without them.
    let s = tiny();
    let p = tiny_plan(&s);
    for continuous in [true, false] {
        let r = verify_plan(
            &s,
            &p,
            &VerifyOptions {
                continuous,
                ..VerifyOptions::default()
            },
        );
        assert!(r.is_valid(), "{r}");
    }
}
