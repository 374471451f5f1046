//! End-to-end tests of the plan verifier: plans built by construction from the dynamics are accepted, perturbed copies are rejected with the right violation kind.
//!
//! The plans here are integrated by this file's own [`build`] (not by the library), so the
//! verifier is judged against an independent computation of the design's dynamics.

use std::f64::consts::PI;

use rccs_model::geometry::ConvexPolygon;
use rccs_model::plan::{AgentControls, AgentState, AgentTrajectory, Link, Plan};
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, VerifyReport, ViolationKind};

/// No relay: base and leader face +x; a thin wall stands beyond the target on the same line.
const LINE: &str = r#"
name = "line"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 4
[base]
position = [0.3, 1.5]
heading_deg = 0.0
rotates = true
[leader]
position = [0.9, 1.5]
heading_deg = 0.0
[[obstacles]]
box = [2.3, 1.3, 2.4, 1.7]
[[targets]]
box = [1.6, 1.4, 1.9, 1.6]
"#;

/// One relay between base and leader, all on a line facing +x, no obstacle.
const RELAY_LINE: &str = r#"
name = "relay-line"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 4
[base]
position = [0.3, 1.5]
[[relays]]
position = [0.9, 1.5]
[leader]
position = [1.5, 1.5]
[[targets]]
box = [2.2, 1.4, 2.4, 1.6]
"#;

/// A relay off the base → leader line, turned to 30°; a small box blocks the direct line of
/// sight base → leader but neither base → relay nor relay → leader.
const RELAY_OFFSET: &str = r#"
name = "relay-offset"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[[relays]]
position = [1.1, 1.5]
heading_deg = 30.0
[leader]
position = [1.7, 1.9]
[[obstacles]]
box = [0.7, 1.55, 0.9, 1.75]
[[targets]]
box = [2.4, 1.8, 2.6, 2.0]
"#;

fn scenario(text: &str) -> Scenario {
    Scenario::from_toml_str(text, "inline.toml").unwrap_or_else(|e| panic!("test scenario: {e}"))
}

/// Open-loop controls of every agent: accelerations for k in 0..N̄ and heading indices for
/// k in 0..=N̄.
struct Controls {
    accel: Vec<Vec<f64>>,
    heading: Vec<Vec<usize>>,
}

impl Controls {
    /// Everyone at rest with the scenario's headings.
    fn idle(s: &Scenario) -> Controls {
        let n = s.params.max_horizon;
        Controls {
            accel: vec![vec![0.0; n]; s.n_agents()],
            heading: s
                .agents
                .iter()
                .map(|a| vec![a.heading_index; n + 1])
                .collect(),
        }
    }
}

/// The wrapped increment into (−π, π], computed here independently of the library.
fn wrap(a: f64) -> f64 {
    let mut x = a % (2.0 * PI);
    if x <= -PI {
        x += 2.0 * PI;
    }
    if x > PI {
        x -= 2.0 * PI;
    }
    x
}

/// Integrates the design's dynamics exactly: σ = ξT + aT²/2, ξ' = ξ + aT,
/// r' = r + σ(cos ψ, sin ψ); N = max(visits); objective N + Σ γ_a|a| + γ_Δψ|Δψ̄|.
fn build(s: &Scenario, c: &Controls, links: Vec<Vec<Link>>, visits: Vec<usize>) -> Plan {
    let p = &s.params;
    let (n, t) = (p.max_horizon, p.sampling_period);
    let angle = |g: usize| 2.0 * PI * g as f64 / p.orientations as f64;
    let horizon = visits.iter().copied().max().unwrap_or(0);
    let mut objective = horizon as f64;
    let mut agents = Vec::new();
    for (i, agent) in s.agents.iter().enumerate() {
        let (mut x, mut y, mut xi) = (agent.position.x, agent.position.y, 0.0);
        let mut states = Vec::new();
        for k in 0..=n {
            let psi = angle(c.heading[i][k]);
            let (a, sigma, dpsi) = if k < n {
                let a = c.accel[i][k];
                (
                    a,
                    xi * t + 0.5 * a * t * t,
                    wrap(angle(c.heading[i][k + 1]) - psi),
                )
            } else {
                (0.0, 0.0, 0.0)
            };
            objective += p.gamma_accel * a.abs() + p.gamma_heading * dpsi.abs();
            states.push(AgentState {
                step: k,
                time: k as f64 * t,
                position: [x, y],
                heading_index: c.heading[i][k],
                heading: psi,
                speed: xi,
                accel: a,
                displacement: sigma,
                heading_increment: dpsi,
            });
            x += sigma * psi.cos();
            y += sigma * psi.sin();
            xi += a * t;
        }
        agents.push(AgentTrajectory {
            role: agent.role,
            states,
        });
    }
    Plan {
        scenario: s.name.clone(),
        sampling_period: t,
        horizon,
        max_horizon: n,
        objective,
        agents,
        links,
        target_visits: visits,
    }
}

fn same_links(s: &Scenario, links: &[Link]) -> Vec<Vec<Link>> {
    vec![links.to_vec(); s.params.max_horizon + 1]
}

fn verify(s: &Scenario, p: &Plan) -> VerifyReport {
    verify_plan(s, p, &VerifyOptions::default())
}

/// The plan is rejected, `expected` is among the kinds, and every kind is in `allowed`
/// (which always includes `expected`).
fn rejected_with(r: &VerifyReport, expected: &str, allowed: &[&str]) {
    assert!(!r.is_valid(), "expected {expected}, the plan was accepted");
    let kinds = r.kind_names();
    assert!(kinds.contains(&expected), "expected {expected} in\n{r}");
    for k in &kinds {
        assert!(
            *k == expected || allowed.contains(k),
            "unexpected {k} in\n{r}"
        );
    }
}

/// Only `expected` (the plan is otherwise consistent).
fn rejected_only(r: &VerifyReport, expected: &str) {
    rejected_with(r, expected, &[]);
}

// -- the "line" scenario: base → leader ---------------------------------------------------------

/// The leader accelerates at 0.05 m/s² for one step and decelerates for the next: 0.4 m per
/// step, from x = 0.9 to 1.7 (the target) at k = 2, inside the base's shrunk cone throughout.
fn line_controls(s: &Scenario) -> Controls {
    let mut c = Controls::idle(s);
    c.accel[1] = vec![0.05, -0.05, 0.0, 0.0];
    c
}

fn line_plan(s: &Scenario, c: &Controls) -> Plan {
    build(s, c, same_links(s, &[Link::new(0, 1)]), vec![2])
}

#[test]
fn line_plan_is_accepted() {
    let s = scenario(LINE);
    let plan = line_plan(&s, &line_controls(&s));
    let r = verify(&s, &plan);
    assert!(r.is_valid(), "{r}");
    assert_eq!(r.checked_steps, 5);
    assert!((r.recomputed_objective - 2.01).abs() < 1e-12);
    assert!((plan.agents[1].states[2].position[0] - 1.7).abs() < 1e-12);
    // The library's integrator gives the same plan.
    let controls: Vec<AgentControls> = (0..2)
        .map(|i| AgentControls {
            accel: line_controls(&s).accel[i].clone(),
            heading_index: vec![0; 5],
        })
        .collect();
    let lib = Plan::from_controls(&s, &controls, plan.links.clone(), vec![2]).unwrap();
    assert_eq!(lib.horizon, plan.horizon);
    assert!((lib.objective - plan.objective).abs() < 1e-12);
    for (a, b) in lib.agents.iter().zip(&plan.agents) {
        for (x, y) in a.states.iter().zip(&b.states) {
            assert!((x.position[0] - y.position[0]).abs() < 1e-12);
            assert!((x.speed - y.speed).abs() < 1e-12);
        }
    }
    // JSON keeps it valid and identical.
    let back = Plan::from_json(&plan.to_json(), "plan.json").unwrap();
    assert_eq!(back, plan);
    assert!(verify(&s, &back).is_valid());
}

#[test]
fn leader_driving_into_an_obstacle_is_a_collision() {
    let s = scenario(LINE);
    // Consistent dynamics: after the target the leader goes on by 0.48 m, to x = 2.18, which
    // is 0.049 m inside the wall grown by the padded body (x >= 2.3 - 0.169).
    let mut c = line_controls(&s);
    c.accel[1] = vec![0.05, -0.05, 0.03, -0.03];
    let r = verify(&s, &line_plan(&s, &c));
    rejected_only(&r, "obstacle_collision");
    let v = &r.violations[0];
    assert_eq!(v.kind, ViolationKind::ObstacleCollision { obstacle: 0 });
    assert_eq!((v.agent, v.step), (Some(1), Some(4)));
    assert!((v.amount - 0.049).abs() < 1e-9, "{}", v.amount);
    // A perturbed copy: the leader put into the wall at the last step.
    let mut p = line_plan(&s, &line_controls(&s));
    p.agents[1].states[4].position = [2.35, 1.5];
    let r = verify(&s, &p);
    // Jumping into the wall blocks the line of sight at k = 4, and at 4T + Δt too (the
    // leader stays at r(N̄) after the last step).
    rejected_with(
        &r,
        "obstacle_collision",
        &["dynamics", "link_blocked", "link_blocked_after_rotation"],
    );
}

#[test]
fn base_turning_away_puts_the_link_out_of_the_cone() {
    let s = scenario(LINE);
    let mut c = line_controls(&s);
    c.heading[0] = vec![0, 2, 2, 2, 2]; // the base turns 60° (allowed), away from the leader
    let r = verify(&s, &line_plan(&s, &c));
    // Out of the cone at every kT from k = 1, and 1 s later too (the continuous check).
    rejected_with(&r, "link_out_of_cone", &["link_out_of_cone_after_rotation"]);
    assert_eq!(r.count(|k| *k == ViolationKind::LinkOutOfCone { to: 1 }), 4);
    assert_eq!(
        r.count(|k| *k == ViolationKind::LinkOutOfConeAfterRotation { to: 1 }),
        4
    );
    assert!(r
        .violations
        .iter()
        .all(|v| v.agent == Some(0) && v.step >= Some(1)));
}

#[test]
fn leader_beyond_the_wall_is_blocked() {
    let s = scenario(LINE);
    let mut p = line_plan(&s, &line_controls(&s));
    p.agents[1].states[4].position = [2.7, 1.5]; // behind the wall, still inside the cone
    let r = verify(&s, &p);
    // The jump from x = 1.7 to 2.7 also drives through the wall (continuous checks).
    rejected_with(
        &r,
        "link_blocked",
        &[
            "dynamics",
            "swept_obstacle_collision",
            "link_blocked_after_rotation",
        ],
    );
    assert!(r.has(|k| *k == ViolationKind::SweptObstacleCollision { obstacle: 0 }));
    let v = r
        .worst(|k| matches!(k, ViolationKind::LinkBlocked { .. }))
        .unwrap();
    assert_eq!(v.kind, ViolationKind::LinkBlocked { to: 1, obstacle: 0 });
    assert!(
        (v.amount - 0.1).abs() < 1e-9,
        "the wall is 0.1 m thick: {}",
        v.amount
    );
}

#[test]
fn a_missed_target_is_rejected() {
    let s = scenario(LINE);
    let c = line_controls(&s);
    // Claimed visit at k = 1, where the leader is at x = 1.3, 0.3 m short of the target.
    let r = verify(
        &s,
        &build(&s, &c, same_links(&s, &[Link::new(0, 1)]), vec![1]),
    );
    rejected_only(&r, "target_missed");
    assert!((r.violations[0].amount - 0.3).abs() < 1e-9);
    // A perturbed copy: the target moved away from the plan's visit.
    let mut far = s.clone();
    far.targets[0] = ConvexPolygon::from_box(3.0, 1.4, 3.2, 1.6).unwrap();
    let r = verify(&far, &line_plan(&s, &c));
    rejected_only(&r, "target_missed");
}

#[test]
fn a_90_degree_heading_jump_is_rejected() {
    let s = scenario(LINE);
    let mut c = line_controls(&s);
    c.heading[1] = vec![0, 0, 0, 3, 3]; // at rest on the target, then 0° → 90° in one step
    let r = verify(&s, &line_plan(&s, &c));
    rejected_only(&r, "heading_increment");
    let v = &r.violations[0];
    assert_eq!((v.agent, v.step), (Some(1), Some(2)));
    assert!(
        (v.amount - PI / 6.0).abs() < 1e-9,
        "30° over the 60° bound: {}",
        v.amount
    );
    // A perturbed copy: only the heading at k = 3 changed (the increment field goes stale too).
    let mut p = line_plan(&s, &line_controls(&s));
    p.agents[1].states[3].heading_index = 3;
    p.agents[1].states[3].heading = PI / 2.0;
    let r = verify(&s, &p);
    rejected_with(&r, "heading_increment", &["objective"]);
}

#[test]
fn a_speed_above_the_bound_is_rejected() {
    let s = scenario(LINE);
    let mut c = line_controls(&s);
    c.accel[1] = vec![0.06, -0.06, 0.0, 0.0]; // ξ(1) = 0.24 > 0.22 m/s; ends at x = 1.86
    let r = verify(&s, &line_plan(&s, &c));
    rejected_only(&r, "speed_bound");
    let v = &r.violations[0];
    assert_eq!((v.agent, v.step), (Some(1), Some(1)));
    assert!((v.amount - 0.02).abs() < 1e-9);
    // A perturbed copy: one speed raised (the speed update breaks too).
    let mut p = line_plan(&s, &line_controls(&s));
    p.agents[1].states[1].speed = 0.3;
    rejected_with(&verify(&s, &p), "speed_bound", &["dynamics"]);
}

#[test]
fn a_wrong_objective_is_rejected() {
    let s = scenario(LINE);
    let mut p = line_plan(&s, &line_controls(&s));
    p.objective += 0.5;
    let r = verify(&s, &p);
    rejected_only(&r, "objective");
    assert!((r.violations[0].amount - 0.5).abs() < 1e-9);
    // Within the relative tolerance it is fine.
    p.objective -= 0.5 - 1e-9;
    assert!(verify(&s, &p).is_valid());
}

#[test]
fn the_base_moving_is_rejected() {
    let s = scenario(LINE);
    let mut c = line_controls(&s);
    c.accel[0] = vec![0.01, -0.01, 0.0, 0.0]; // consistent dynamics, but the base must not move
    let r = verify(&s, &line_plan(&s, &c));
    rejected_only(&r, "base_moved");
    assert!(r.violations.iter().all(|v| v.agent == Some(0)));
    // A perturbed copy: the base displaced at one step.
    let mut p = line_plan(&s, &line_controls(&s));
    p.agents[0].states[2].position[1] += 0.05;
    rejected_with(&verify(&s, &p), "base_moved", &["dynamics"]);
}

#[test]
fn a_broken_chain_is_rejected() {
    let s = scenario(LINE);
    let mut p = line_plan(&s, &line_controls(&s));
    p.links[3].clear();
    let r = verify(&s, &p);
    rejected_only(&r, "chain_broken");
    assert_eq!(r.violations[0].step, Some(3));
}

#[test]
fn the_leader_cannot_transmit() {
    let s = scenario(LINE);
    let mut p = line_plan(&s, &line_controls(&s));
    p.links[1].push(Link::new(1, 0));
    rejected_only(&verify(&s, &p), "invalid_link");
}

// -- the "relay-line" scenario: base → relay → leader -------------------------------------------

fn relay_line_controls(s: &Scenario) -> Controls {
    let mut c = Controls::idle(s);
    c.accel[2] = vec![0.05, -0.05, 0.0, 0.0]; // leader: x = 1.5 → 1.9 → 2.3 (target)
    c
}

#[test]
fn relay_line_plan_is_accepted() {
    let s = scenario(RELAY_LINE);
    let p = build(
        &s,
        &relay_line_controls(&s),
        same_links(&s, &[Link::new(0, 1), Link::new(1, 2)]),
        vec![2],
    );
    let r = verify(&s, &p);
    assert!(r.is_valid(), "{r}");
    // The direct link base → leader is valid too (no obstacle), so a redundant link set is.
    let p = build(
        &s,
        &relay_line_controls(&s),
        same_links(&s, &[Link::new(0, 1), Link::new(1, 2), Link::new(0, 2)]),
        vec![2],
    );
    assert!(verify(&s, &p).is_valid());
}

#[test]
fn a_relay_turned_to_face_its_transmitter_is_rejected() {
    let s = scenario(RELAY_LINE);
    let mut c = relay_line_controls(&s);
    // The relay turns round in three allowed 60° steps; the base keeps the chain through a
    // direct link to the leader, and still transmits to the relay, which now faces it.
    c.heading[1] = vec![0, 2, 4, 6, 6];
    let p = build(
        &s,
        &c,
        same_links(&s, &[Link::new(0, 1), Link::new(0, 2)]),
        vec![2],
    );
    let r = verify(&s, &p);
    rejected_with(&r, "link_facing", &["link_facing_after_rotation"]);
    assert_eq!(r.count(|k| *k == ViolationKind::LinkFacing { to: 1 }), 2); // k = 3 and 4
    assert_eq!(
        r.count(|k| *k == ViolationKind::LinkFacingAfterRotation { to: 1 }),
        2
    );
    let v = &r.violations[0];
    assert_eq!((v.agent, v.step), (Some(0), Some(3)));
    // 0.6 m straight ahead of the receiver: 0.6·sin 30° = 0.3 m inside its cone polytope.
    assert!((v.amount - 0.3).abs() < 1e-9, "{}", v.amount);
    // Without the link to the facing relay the same motion is fine.
    let mut ok = p.clone();
    for (k, links) in ok.links.iter_mut().enumerate() {
        if k >= 3 {
            links.retain(|l| l.to != 1);
        }
    }
    assert!(verify(&s, &ok).is_valid(), "{}", verify(&s, &ok));
}

#[test]
fn a_relay_driving_onto_the_leader_is_a_collision() {
    let s = scenario(RELAY_LINE);
    let mut c = relay_line_controls(&s);
    // The relay follows 0.4 m per step: x = 0.9, 1.3, 1.7, 2.1, 2.5 while the leader stops at
    // 2.3: |Δx| = 0.2 m < s = 0.338 m at k = 3 and 4.
    c.accel[1] = vec![0.05, -0.05, 0.05, -0.05];
    let p = build(
        &s,
        &c,
        same_links(&s, &[Link::new(0, 1), Link::new(0, 2)]),
        vec![2],
    );
    let r = verify(&s, &p);
    // Between k = 3 and 4 the relay drives from 2.1 right through the leader at 2.3 to 2.5
    // (the continuous check): their centres coincide during the step.
    rejected_with(&r, "robot_collision", &["swept_robot_collision"]);
    assert_eq!(
        r.count(|k| *k == ViolationKind::RobotCollision { other: 2 }),
        2
    );
    let swept = r
        .worst(|k| *k == ViolationKind::SweptRobotCollision { other: 2 })
        .expect("the relay drives through the leader");
    assert_eq!(swept.step, Some(3));
    assert!(
        (swept.amount - s.body_side()).abs() < 1e-9,
        "{}",
        swept.amount
    );
    assert_eq!(r.violations.len(), 3);
    assert!(r.violations.iter().all(|v| v.agent == Some(1)));
    assert!((r.violations[0].amount - (s.body_side() - 0.2)).abs() < 1e-9);
    // A perturbed copy: the relay put next to the leader at the last step.
    let mut p = build(
        &s,
        &relay_line_controls(&s),
        same_links(&s, &[Link::new(0, 1), Link::new(1, 2)]),
        vec![2],
    );
    p.agents[1].states[4].position = [2.2, 1.55];
    rejected_with(
        &verify(&s, &p),
        "robot_collision",
        &["dynamics", "link_out_of_cone"],
    );
}

// -- the "relay-offset" scenario: an obstacle between base and leader ---------------------------

fn relay_offset_plan(s: &Scenario, links: &[Link]) -> Plan {
    let mut c = Controls::idle(s);
    c.accel[2] = vec![0.05, -0.05, 0.0]; // leader: (1.7, 1.9) → (2.1, 1.9) → (2.5, 1.9)
    build(s, &c, same_links(s, links), vec![2])
}

#[test]
fn relay_offset_plan_is_accepted_and_the_direct_link_is_blocked() {
    let s = scenario(RELAY_OFFSET);
    let p = relay_offset_plan(&s, &[Link::new(0, 1), Link::new(1, 2)]);
    let r = verify(&s, &p);
    assert!(r.is_valid(), "{r}");
    // The base can reach the leader's position with its cone, but the box is in the way.
    let p = relay_offset_plan(&s, &[Link::new(0, 1), Link::new(1, 2), Link::new(0, 2)]);
    let r = verify(&s, &p);
    rejected_with(&r, "link_blocked", &["link_blocked_after_rotation"]);
    assert_eq!(
        r.count(|k| *k == ViolationKind::LinkBlocked { to: 2, obstacle: 0 }),
        s.params.max_horizon + 1
    );
    assert_eq!(
        r.count(|k| *k == ViolationKind::LinkBlockedAfterRotation { to: 2, obstacle: 0 }),
        s.params.max_horizon + 1
    );
    assert!(r
        .violations
        .iter()
        .all(|v| v.amount > 0.1 && v.agent == Some(0)));
    // With the blocked link as the only way to the leader, the blocked link is what is
    // reported: the chain check is topological over the listed links.
    let p = relay_offset_plan(&s, &[Link::new(0, 1), Link::new(0, 2)]);
    let r = verify(&s, &p);
    rejected_with(&r, "link_blocked", &["link_blocked_after_rotation"]);
    assert!(!r.has(|k| *k == ViolationKind::ChainBroken));
}

#[test]
fn the_relay_turning_off_its_receiver_is_rejected() {
    let s = scenario(RELAY_OFFSET);
    let mut p = relay_offset_plan(&s, &[Link::new(0, 1), Link::new(1, 2)]);
    // A perturbed copy: the relay's heading at k = 2 set to 90° (30° off; the cone misses the
    // leader, and the increments and the objective no longer match).
    p.agents[1].states[2].heading_index = 3;
    p.agents[1].states[2].heading = PI / 2.0;
    rejected_with(
        &verify(&s, &p),
        "link_out_of_cone",
        &[
            "heading_increment",
            "objective",
            "link_out_of_cone_after_rotation",
        ],
    );
}

// -- a scenario file: scenarios/no_relay.toml ---------------------------------------------------

#[test]
fn no_relay_file_plan_is_accepted_and_its_base_may_not_turn() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/no_relay.toml");
    let s = Scenario::from_file(path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.n_agents(), 2);
    assert!(!s.base_rotates);
    // Accelerate, brake: x = 0.9 → 1.3 → 1.7, inside the target [1.6, 2.0] at k = 2.
    let mut c = Controls::idle(&s);
    c.accel[1] = vec![0.05, -0.05, 0.0];
    let p = build(&s, &c, same_links(&s, &[Link::new(0, 1)]), vec![2]);
    let r = verify(&s, &p);
    assert!(r.is_valid(), "{r}");
    assert!((r.recomputed_objective - 2.01).abs() < 1e-12);
    // The base turns 45° although `rotates = false` (and so loses the leader).
    c.heading[0] = vec![0, 1, 1, 1];
    let r = verify(
        &s,
        &build(&s, &c, same_links(&s, &[Link::new(0, 1)]), vec![2]),
    );
    rejected_with(
        &r,
        "base_moved",
        &["link_out_of_cone", "link_out_of_cone_after_rotation"],
    );
    assert_eq!(r.count(|k| *k == ViolationKind::BaseMoved), 3);
}
