//! End-to-end tests of issue 20's cases: scenarios that tempt a plan to cut through an obstacle get, from the default formulation, optimal plans that keep clear over every step; the rows of the sample instants alone give cheaper plans that the verifier rejects.
// HiGHS only: the tests need a solver that proves these models within seconds.
#![cfg(feature = "highs")]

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

fn solve(
    s: &Scenario,
    formulation: FormulationOptions,
    verify: VerifyOptions,
) -> rccs::pipeline::PipelineOutcome {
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
