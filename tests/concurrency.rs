//! Several `run_pipeline` calls on different threads of one process, each with its own backend,
//! give the same results as the same calls one after the other (HiGHS, CBC behind its global
//! lock, bnb).
//!
//! Each backend plans two small scenarios with the plain strategy (one solve, no phase budgets
//! that depend on the clock) once sequentially and once on four threads at the same time; status,
//! objective, horizon and verification must agree. Every solve runs to proven optimality, so the
//! comparison does not depend on how fast the threads run.

#![cfg_attr(
    not(any(feature = "highs", feature = "cbc", feature = "bnb")),
    allow(dead_code, unused_imports)
)]

use rccs::backends::{BackendKind, SolveStatus};
use rccs::pipeline::{run_pipeline, PipelineOptions, Strategy};
use rccs::scenario::Scenario;
use std::time::Duration;

/// Scenarios every backend under test proves within the limit in a debug build.
const SCENARIOS: &[&str] = &[
    "no_relay.toml",
    "unreachable_target.toml",
    "three_relays.toml",
];

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// What must not depend on other threads: status, objective, horizon, whether it verified.
#[derive(Debug, Clone, PartialEq)]
struct Result {
    scenario: String,
    status: SolveStatus,
    objective: Option<f64>,
    horizon: Option<usize>,
    verified: bool,
}

fn plan(kind: BackendKind, name: &str) -> Result {
    let s = scenario(name);
    let options = PipelineOptions {
        backend: kind,
        time_limit: Duration::from_secs(120),
        strategy: Strategy::Plain,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{name}: {e}"));
    Result {
        scenario: name.to_string(),
        status: out.status,
        objective: out.objective,
        horizon: out.plan.as_ref().map(|p| p.horizon),
        verified: out.verification.as_ref().is_some_and(|v| v.is_valid()),
    }
}

/// Runs every scenario twice, sequentially then on parallel threads, and compares.
fn same_results_in_parallel(kind: BackendKind) {
    let jobs: Vec<&str> = SCENARIOS.iter().chain(SCENARIOS.iter()).copied().collect();
    let sequential: Vec<Result> = jobs.iter().map(|n| plan(kind, n)).collect();
    for r in &sequential {
        assert!(
            matches!(r.status, SolveStatus::Optimal | SolveStatus::Infeasible),
            "{kind} on {}: {:?} (the comparison needs proven results)",
            r.scenario,
            r.status
        );
        assert_eq!(
            r.verified,
            r.status == SolveStatus::Optimal,
            "{kind}: {r:?}"
        );
    }
    let parallel: Vec<Result> = std::thread::scope(|scope| {
        let handles: Vec<_> = jobs
            .iter()
            .map(|n| scope.spawn(move || plan(kind, n)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a planning thread panicked"))
            .collect()
    });
    for (a, b) in sequential.iter().zip(&parallel) {
        assert_eq!(a.scenario, b.scenario);
        assert_eq!(a.status, b.status, "{kind} on {}", a.scenario);
        assert_eq!(a.horizon, b.horizon, "{kind} on {}", a.scenario);
        assert_eq!(a.verified, b.verified, "{kind} on {}", a.scenario);
        match (a.objective, b.objective) {
            (Some(x), Some(y)) => assert!(
                (x - y).abs() <= 1e-6 * x.abs().max(1.0),
                "{kind} on {}: {x} sequential, {y} in parallel",
                a.scenario
            ),
            (x, y) => assert_eq!(x, y, "{kind} on {}", a.scenario),
        }
    }
}

#[cfg(feature = "highs")]
#[test]
fn highs_plans_the_same_on_parallel_threads() {
    same_results_in_parallel(BackendKind::Highs);
}

#[cfg(feature = "cbc")]
#[test]
fn cbc_plans_the_same_on_parallel_threads() {
    same_results_in_parallel(BackendKind::Cbc);
}

#[cfg(feature = "bnb")]
#[test]
fn bnb_plans_the_same_on_parallel_threads() {
    same_results_in_parallel(BackendKind::Bnb);
}
