//! Unit tests of the simulation: straight tracking, a 60° heading step against Δt, determinism of Monte-Carlo series, option and plan errors.

use super::*;
use rccs_model::plan::{AgentControls, Link, Plan};
use rccs_model::scenario::Scenario;

/// Base and leader facing +x on y = 1.5; the target 0.8 m ahead of the leader.
const LINE: &str = r#"
name = "line"
[region]
min = [0.0, 0.0]
max = [4.0, 3.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.5]
[leader]
position = [0.9, 1.5]
[[targets]]
box = [1.6, 1.4, 1.9, 1.6]
"#;

fn line() -> Scenario {
    Scenario::from_toml_str(LINE, "line.toml").unwrap()
}

fn plan(s: &Scenario, accel: Vec<f64>, headings: Vec<usize>) -> Plan {
    let n = s.params.max_horizon;
    let controls = vec![
        AgentControls::idle(n, 0),
        AgentControls {
            accel,
            heading_index: headings,
        },
    ];
    Plan::from_controls(s, &controls, vec![vec![Link::new(0, 1)]; n + 1], vec![2]).unwrap()
}

#[test]
fn a_straight_plan_is_tracked_with_near_zero_error() {
    let s = line();
    // 0.9 → 1.3 → 1.7 along +x, then at rest.
    let p = plan(&s, vec![0.05, -0.05, 0.0], vec![0; 4]);
    let r = simulate(&s, &p, &SimOptions::default()).unwrap();
    let run = &r.first;
    // The heading never changes and the speed is linear in time within each step, which RK4
    // integrates exactly: only rounding is left.
    assert!(run.max_error_m < 1e-9, "{}", run.max_error_m);
    assert!(run.robots.iter().all(|t| t.rms_error_m < 1e-9));
    assert!(run.collisions.is_empty() && run.margin_intrusions.is_empty());
    assert!(run.rotations.is_empty() && run.max_rotation_time_s.is_none());
    assert!(run.chain.held_at_every_kt_plus_dt);
    assert!((run.chain.fraction_held - 1.0).abs() < 1e-12);
    assert_eq!(run.duration_s, 16.0);
    // Steps of 5 ms over (N̄ + 1)·T = 16 s, cut at every kT and kT + Δt (on the grid here).
    assert_eq!(run.steps, 3200);
    let trace = run.trace.as_ref().unwrap();
    let last = trace.position[1].last().unwrap();
    assert!((last[0] - 1.7).abs() < 1e-9);
    assert_eq!(trace.links, vec![(0, 1)]);
    assert!(trace.link_state[0].iter().all(|s| *s == Some(true)));
    assert_eq!(r.paper_max_tracking_error_m, 0.078);
}

#[test]
fn a_60_degree_heading_step_settles_within_the_rotation_delay() {
    let s = line();
    // The leader turns +60° at t = 4 s (index 0 → 2 on the 30° grid) and stays.
    let p = plan(&s, vec![0.0; 3], vec![0, 2, 2, 2]);
    let o = SimOptions::default();
    assert_eq!(o.kp, 6.5);
    let r = simulate(&s, &p, &o).unwrap();
    let rot = &r.first.rotations;
    assert_eq!(rot.len(), 1);
    let turn = &rot[0];
    assert_eq!((turn.agent, turn.step), (1, 1));
    assert!((turn.turn_deg - 60.0).abs() < 1e-9);
    let measured = turn.rotation_time_s.expect("settles");
    // Analytic: saturated at 2.84 rad/s until the error is 2.84/6.5 rad, then e^{−6.5 t} down
    // to the 1° tolerance.
    let (e0, wmax, kp, tol) = (60f64.to_radians(), 2.84, 6.5, 1f64.to_radians());
    let knee = wmax / kp;
    let analytic = (e0 - knee) / wmax + (knee / tol).ln() / kp;
    assert!(
        (measured - analytic).abs() < 1e-3,
        "{measured} vs {analytic}"
    );
    assert!(measured < s.params.rotation_delay, "{measured}");
    assert!(turn.within_delay);
    // At kT + Δt the error has decayed far below the tolerance.
    assert!(turn.error_at_delay_deg < 0.2, "{}", turn.error_at_delay_deg);
    // A weaker gain does not make it: K_p = 2 needs ln(0.52/0.0175)/2 > 1.6 s.
    let slow = simulate(
        &s,
        &p,
        &SimOptions {
            kp: 2.0,
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert!(!slow.first.rotations[0].within_delay);
}

#[test]
fn turning_while_driving_leaves_a_tracking_error() {
    let s = line();
    // The leader drives at 0.22 m/s when it is told to turn 60° at k = 1: it curves off the
    // planned straight line until its heading has caught up.
    let p = plan(&s, vec![0.055, 0.0, -0.055], vec![0, 2, 2, 2]);
    let r = simulate(&s, &p, &SimOptions::default()).unwrap();
    let e = r.first.robots[1].max_error_m;
    // While turning (about 0.7 s at 0.22 m/s) it lags sideways by a few centimetres.
    assert!(e > 0.005 && e < 0.1, "{e}");
    assert!(r.first.robots[1].rms_error_m < e);
    assert_eq!(r.first.robots[0].max_error_m, 0.0);
}

#[test]
fn monte_carlo_reports_are_deterministic_for_a_fixed_seed() {
    let s = line();
    let p = plan(&s, vec![0.05, -0.05, 0.0], vec![0, 1, 1, 1]);
    let o = SimOptions {
        noise: Noise {
            speed_std: 0.02,
            turn_rate_std: 0.1,
            hold: 0.1,
        },
        runs: 5,
        seed: 7,
        ..SimOptions::default()
    };
    let a = simulate(&s, &p, &o).unwrap();
    let b = simulate(&s, &p, &o).unwrap();
    assert_eq!(a.to_json(), b.to_json());
    let mc = a.monte_carlo.as_ref().expect("5 runs");
    assert_eq!(mc.runs.len(), 5);
    assert_eq!(
        mc.runs.iter().map(|r| r.seed).collect::<Vec<_>>(),
        vec![7, 8, 9, 10, 11]
    );
    // The noise does something, and differently in every run.
    assert!(mc.max_error_m.min > 1e-4);
    assert!(mc.max_error_m.max > mc.max_error_m.min);
    assert!(
        mc.max_error_m.min <= mc.max_error_m.median && mc.max_error_m.median <= mc.max_error_m.p95
    );
    // Only the first run keeps its trace.
    assert!(a.first.trace.is_some());
    assert_eq!(a.first.seed, 7);
    let other = simulate(&s, &p, &SimOptions { seed: 8, ..o }).unwrap();
    assert_ne!(other.to_json(), a.to_json());
    // Run 1 of seed 7 is run 0 of seed 8.
    assert_eq!(other.first.max_error_m, mc.runs[1].max_error_m);
}

#[test]
fn bad_options_and_foreign_plans_name_the_field() {
    let s = line();
    let p = plan(&s, vec![0.05, -0.05, 0.0], vec![0; 4]);
    for (o, field) in [
        (
            SimOptions {
                kp: -1.0,
                ..SimOptions::default()
            },
            "kp",
        ),
        (
            SimOptions {
                dt: 0.0,
                ..SimOptions::default()
            },
            "dt",
        ),
        (
            SimOptions {
                dt: f64::NAN,
                ..SimOptions::default()
            },
            "dt",
        ),
        (
            SimOptions {
                runs: 0,
                ..SimOptions::default()
            },
            "runs",
        ),
        (
            SimOptions {
                noise: Noise {
                    speed_std: -0.1,
                    ..Noise::default()
                },
                ..SimOptions::default()
            },
            "noise.speed_std",
        ),
    ] {
        let e = simulate(&s, &p, &o).unwrap_err();
        assert!(
            matches!(&e, SimError::Option { field: f, .. } if *f == field),
            "{e}"
        );
        assert!(e.to_string().contains(field));
    }
    let paper = Scenario::paper_4x3();
    let e = simulate(&paper, &p, &SimOptions::default()).unwrap_err();
    assert!(
        matches!(&e, SimError::PlanMismatch { field, .. } if field == "scenario"),
        "{e}"
    );
    let mut moved = p.clone();
    moved.agents[1].states[0].position[0] += 0.1;
    let e = simulate(&s, &moved, &SimOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("agents[1].states[0].position"),
        "{e}"
    );
    let mut short = p.clone();
    short.agents[1].states.pop();
    let e = simulate(&s, &short, &SimOptions::default()).unwrap_err();
    assert!(e.to_string().contains("agents[1].states"), "{e}");
}

#[test]
fn a_collision_along_the_simulated_path_is_reported() {
    let mut s = line();
    // A box put on the leader's way after validation.
    s.obstacles
        .push(rccs_model::geometry::ConvexPolygon::from_box(1.45, 1.3, 1.55, 1.7).unwrap());
    let p = plan(&s, vec![0.05, -0.05, 0.0], vec![0; 4]);
    let r = simulate(&s, &p, &SimOptions::default()).unwrap();
    let hit = r
        .first
        .collisions
        .iter()
        .find(|c| c.agent == 1)
        .expect("the leader drives into the box");
    assert_eq!(hit.contact, report::Contact::Obstacle { obstacle: 0 });
    // The leader's body (0.178 m) meets the box when its centre passes x = 1.45 − 0.089.
    assert!(hit.start_s > 0.0 && hit.end_s > hit.start_s);
    assert!(
        (hit.max_depth_m - (0.05 + 0.089)).abs() < 1e-3,
        "{}",
        hit.max_depth_m
    );
    assert!(!r.first.margin_intrusions.is_empty());
    // The line of sight base → leader through the box breaks the chain while it is behind it.
    assert!(!r.first.chain.broken.is_empty());
}
