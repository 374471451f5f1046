//! End-to-end tests of issue 20's cases: scenarios that tempt a plan to cut through an obstacle get, from the default formulation, optimal plans that keep clear over every step; the rows of the sample instants alone give cheaper plans that the verifier rejects.

// Without HiGHS only the closed-loop test runs; the helpers of the other are then unused.
#![cfg_attr(not(feature = "highs"), allow(unused_imports, dead_code))]

use rccs::backends::{BackendKind, SolveStatus};
use rccs::formulation::{CollisionEncoding, FormulationOptions, LinkWindow};
use rccs::pipeline::{run_pipeline, PipelineOptions, Strategy};
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions, ViolationKind};
use std::time::Duration;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn expected_optimum(name: &str) -> f64 {
    let path = format!("{}/scenarios/expected.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    table[name]["optimal_objective"]
        .as_float()
        .expect("expected.toml records the optimum")
}

#[cfg(feature = "highs")]
fn solve(
    s: &Scenario,
    formulation: FormulationOptions,
    verify: VerifyOptions,
) -> rccs::pipeline::PlanOutcome {
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(60),
        strategy: Strategy::Plain,
        formulation,
        verify,
        ..PipelineOptions::default()
    };
    run_pipeline(s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

// HiGHS only: the test needs a solver that proves these models within seconds.
#[cfg(feature = "highs")]
#[test]
fn corner_tempting_scenarios_get_optimal_plans_that_keep_clear() {
    // (file, N with the default rows, N with the sample rows only)
    for (name, n_safe, n_samples) in [
        ("thin_wall.toml", 4, 2),
        ("triangle.toml", 3, 3),
        ("corner.toml", 4, 3),
    ] {
        let s = scenario(name);
        let out = solve(&s, FormulationOptions::default(), VerifyOptions::default());
        assert_eq!(out.status, SolveStatus::Optimal, "{name}");
        assert!(out.rejected.is_none(), "{name}: a plan failed verification");
        let plan = out.plan.expect("a verified plan");
        let check = verify_plan(&s, &plan, &VerifyOptions::default());
        assert!(check.is_valid(), "{name}: {check}");
        let obj = out.objective.expect("objective");
        let expected = expected_optimum(name);
        assert!(
            (obj - expected).abs() <= 1e-6 * expected,
            "{name}: {obj}, expected.toml {expected}"
        );
        assert_eq!(plan.horizon, n_safe, "{name}");

        // The paper's rows at the sample instants only: a cheaper plan, valid at every kT, that
        // drives through the obstacle between two samples.
        let paper = FormulationOptions {
            collision: CollisionEncoding::Samples,
            links: LinkWindow::Samples,
            ..FormulationOptions::default()
        };
        let sample_only = VerifyOptions {
            continuous: false,
            ..VerifyOptions::default()
        };
        let old = solve(&s, paper, sample_only);
        assert_eq!(old.status, SolveStatus::Optimal, "{name}");
        let old_plan = old.plan.expect("a plan valid at the samples");
        assert!(old.objective.expect("objective") < obj - 0.1, "{name}");
        assert_eq!(old_plan.horizon, n_samples, "{name}");
        let r = verify_plan(&s, &old_plan, &VerifyOptions::default());
        assert!(
            r.has(|k| *k == ViolationKind::SweptObstacleCollision { obstacle: 0 }),
            "{name}: {r}"
        );
    }
}

/// The paper mission's default showcase plan (a fixture of rccs-model's tests) in closed loop:
/// no collision of the physical bodies, the chain at every kT + Δt, every turn within Δt, and the
/// maximum tracking error reported beside the paper's 0.078 m.
#[test]
fn the_default_paper_plan_is_tracked_in_closed_loop() {
    let s = scenario("paper_4x3.toml");
    let plan = rccs::plan::Plan::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/crates/rccs-model/tests/data/paper_4x3_default_plan.json"
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    let r = rccs::sim::simulate(&s, &plan, &rccs::sim::SimOptions::default()).expect("simulate");
    let run = &r.first;
    assert!(run.collisions.is_empty(), "{:?}", run.collisions);
    assert!(
        run.chain.held_at_every_kt_plus_dt,
        "{:?}",
        run.chain.at_kt_plus_dt
    );
    assert!(run.rotations.iter().all(|t| t.within_delay));
    assert!(run.max_error_m > 0.0 && run.max_error_m < s.params.safety_margin + 0.05);
    assert_eq!(r.paper_max_tracking_error_m, 0.078);
    let md = r.to_markdown(&s);
    assert!(
        md.contains("(paper, Gazebo with Turtlebot3: 0.078 m)"),
        "{md}"
    );
}
