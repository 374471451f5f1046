//! A hand-built feasible plan encoded as a MILP solution: the IR checker and the verifier accept it;
//! perturbed copies are rejected by both, each naming the right family / violation.

use rccs_model::formulation::{formulate, Formulation, FormulationOptions};
use rccs_model::ir::check::{check_solution, Tolerances};
use rccs_model::plan::{AgentControls, Link, Plan};
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions, ViolationKind};
use std::collections::BTreeSet;

/// `no_relay.toml` plus a low box the straight path clears but a link to (2.0, 0.3) crosses.
const SCENARIO: &str = r#"
name = "line-with-box"
[region]
min = [0.0, 0.0]
max = [3.0, 2.0]
[params]
max_horizon = 3
orientations = 8
[base]
position = [0.3, 1.0]
heading_deg = 0.0
rotates = false
[leader]
position = [0.9, 1.0]
heading_deg = 0.0
[[obstacles]]
box = [1.3, 0.5, 1.5, 0.6]
[[targets]]
box = [1.6, 0.8, 2.0, 1.2]
"#;

fn setup() -> (Scenario, Formulation, Plan) {
    let s = Scenario::from_toml_str(SCENARIO, "line_with_box.toml").expect("valid scenario");
    let f = formulate(&s, &FormulationOptions::default()).expect("formulate");
    // The leader accelerates to ξ_max in one step, brakes to rest in the next: 0.88 m straight ahead.
    let n = s.params.max_horizon;
    let mut leader = AgentControls::idle(n, 0);
    leader.accel[0] = 0.055;
    leader.accel[1] = -0.055;
    let controls = vec![AgentControls::idle(n, 0), leader];
    let links = vec![vec![Link::new(0, 1)]; n + 1];
    let plan = Plan::from_controls(&s, &controls, links, vec![2]).expect("plan");
    (s, f, plan)
}

/// Families with a row (or `bounds`) violated by more than 1e-6 at `x`.
fn violated_families(f: &Formulation, x: &[f64]) -> BTreeSet<String> {
    let m = &f.model;
    let mut out = BTreeSet::new();
    for (j, v) in m.vars().iter().enumerate() {
        if x[j] < v.lower - 1e-6 || x[j] > v.upper + 1e-6 {
            out.insert("bounds".to_string());
        }
    }
    for (r, a) in m.row_activities(x).iter().enumerate() {
        let row = &m.rows()[r];
        if *a < row.lower - 1e-6 || *a > row.upper + 1e-6 {
            out.insert(m.family_name(row.family).to_string());
        }
    }
    out
}

#[test]
fn hand_built_plan_is_accepted_by_checker_and_verifier() {
    let (s, f, plan) = setup();
    let check = verify_plan(&s, &plan, &VerifyOptions::default());
    assert!(check.is_valid(), "{check}");
    let x = f.encode(&plan).expect("the plan is representable");
    let tol = Tolerances::default();
    let sol = check_solution(&f.model, &x, &tol);
    assert!(sol.is_feasible(&tol), "{sol}");
    assert!((f.model.objective_value(&x) - plan.objective).abs() < 1e-9);
    // Decoding the vector gives the plan back.
    let back = f.decode(&s, &x);
    assert_eq!(back.horizon, plan.horizon);
    assert_eq!(back.links, plan.links);
    assert!((back.objective - plan.objective).abs() < 1e-9);
}

fn rejected(
    name: &str,
    mutate: impl FnOnce(&mut Plan),
    family: &str,
    kind: impl Fn(&ViolationKind) -> bool,
) {
    let (s, f, mut plan) = setup();
    mutate(&mut plan);
    let report = verify_plan(&s, &plan, &VerifyOptions::default());
    assert!(
        report.has(&kind),
        "{name}: verifier did not name it: {report}"
    );
    let x = f.assign(&plan).expect("shape unchanged");
    let fams = violated_families(&f, &x);
    assert!(
        fams.contains(family),
        "{name}: checker families {fams:?}, expected {family}"
    );
    let tol = Tolerances::default();
    assert!(
        !check_solution(&f.model, &x, &tol).is_feasible(&tol),
        "{name}"
    );
    assert!(f.encode(&plan).is_err(), "{name}");
}

#[test]
fn collision_is_rejected() {
    rejected(
        "leader onto the base",
        |p| p.agents[1].states[3].position = [0.35, 1.0],
        "collision",
        |k| matches!(k, ViolationKind::RobotCollision { .. }),
    );
}

#[test]
fn link_outside_cone_is_rejected() {
    rejected(
        "leader beside the base",
        |p| p.agents[1].states[3].position = [0.9, 1.8],
        "light_cone",
        |k| matches!(k, ViolationKind::LinkOutOfCone { .. }),
    );
}

#[test]
fn link_through_obstacle_is_rejected() {
    rejected(
        "leader behind the box",
        |p| p.agents[1].states[3].position = [2.0, 0.3],
        "line_of_sight",
        |k| matches!(k, ViolationKind::LinkBlocked { .. }),
    );
}

#[test]
fn missed_target_is_rejected() {
    rejected(
        "visit claimed at k = 1",
        |p| {
            p.target_visits = vec![1];
            p.horizon = 1;
        },
        "targets",
        |k| matches!(k, ViolationKind::TargetMissed { .. }),
    );
}

#[test]
fn heading_jump_is_rejected() {
    rejected(
        "90 degree jump",
        |p| {
            let st = &mut p.agents[1].states[3];
            st.heading_index = 2;
            st.heading = std::f64::consts::FRAC_PI_2;
        },
        "bounds",
        |k| matches!(k, ViolationKind::HeadingIncrement),
    );
}

#[test]
fn speed_above_max_is_rejected() {
    rejected(
        "speed 0.3",
        |p| p.agents[1].states[1].speed = 0.3,
        "bounds",
        |k| matches!(k, ViolationKind::SpeedBound),
    );
}
