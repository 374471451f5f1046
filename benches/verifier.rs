//! Verifier benchmarks on solved plans: the independent verifier on a moving paper-size plan (4 agents, N̄ = 8) and on the small scenarios' plans.

use criterion::{criterion_group, criterion_main, Criterion};
use rccs::backends::BackendKind;
use rccs::pipeline::{run_pipeline, PipelineOptions};
use rccs::plan::Plan;
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use std::hint::black_box;
use std::time::Duration;

fn scenario(file: &str) -> Scenario {
    let path = format!("{}/scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A verified plan of `s` from the default backend's staged pipeline, stopping at the first plan
/// within `gap` (so setup stays short); `None` if none is found within `limit`.
fn solved_plan(s: &Scenario, limit: Duration, gap: f64) -> Option<Plan> {
    let options = PipelineOptions {
        backend: BackendKind::default(),
        time_limit: limit,
        relative_gap: gap,
        ..PipelineOptions::default()
    };
    let outcome = run_pipeline(s, &options, &mut ()).expect("pipeline runs");
    outcome.plan
}

/// Runs the verifier on a solved (moving, re-linking) plan of the paper mission, found by the default backend within 120 s at a 50% gap.
fn verify_solved_paper_plan(c: &mut Criterion) {
    let s = scenario("paper_4x3.toml");
    let Some(plan) = solved_plan(&s, Duration::from_secs(120), 0.5) else {
        eprintln!("verify_solved_paper_plan: no plan found within 120 s; skipped");
        return;
    };
    let o = VerifyOptions::default();
    assert!(verify_plan(&s, &plan, &o).is_valid());
    c.bench_function("verify_solved_paper_plan", |b| {
        b.iter(|| verify_plan(black_box(&s), black_box(&plan), &o))
    });
}

/// Runs the verifier on the optimal plan of each feasible small scenario.
fn verify_small_plans(c: &mut Criterion) {
    let mut group = c.benchmark_group("verify_small_plan");
    for file in [
        "no_relay.toml",
        "one_relay_wall.toml",
        "open_far_target.toml",
        "three_relays.toml",
    ] {
        let s = scenario(file);
        let Some(plan) = solved_plan(&s, Duration::from_secs(60), 1e-6) else {
            eprintln!("verify_small_plan/{}: no plan within 60 s; skipped", s.name);
            continue;
        };
        let o = VerifyOptions::default();
        group.bench_function(s.name.as_str(), |b| {
            b.iter(|| verify_plan(black_box(&s), black_box(&plan), &o))
        });
    }
    group.finish();
}

criterion_group!(benches, verify_solved_paper_plan, verify_small_plans);
criterion_main!(benches);
