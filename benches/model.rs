//! Model benchmarks: building the paper mission's MILP, encoding/decoding a plan, and verifying a paper-size plan.

use criterion::{criterion_group, criterion_main, Criterion};
use rccs::formulation::{formulate, FormulationOptions};
use rccs::plan::{AgentControls, Plan};
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use std::hint::black_box;

fn paper() -> Scenario {
    Scenario::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/paper_4x3.toml"
    ))
    .expect("paper scenario")
}

/// A paper-size plan: every robot holds still at its start (links of the file-order chain).
fn still_plan(s: &Scenario) -> Plan {
    let n = s.params.max_horizon;
    let controls: Vec<AgentControls> = s
        .agents
        .iter()
        .map(|a| AgentControls::idle(n, a.heading_index))
        .collect();
    let links = (0..=n)
        .map(|_| {
            (0..s.n_agents() - 1)
                .map(|i| rccs::plan::Link::new(i, i + 1))
                .collect()
        })
        .collect();
    let visits = vec![n; s.targets.len()];
    Plan::from_controls(s, &controls, links, visits).expect("plan from controls")
}

/// Builds the paper mission's complete MILP (all families, validation, CSR/CSC assembly).
fn model_build(c: &mut Criterion) {
    let s = paper();
    let o = FormulationOptions::default();
    c.bench_function("model_build", |b| {
        b.iter(|| formulate(black_box(&s), &o).expect("formulate"))
    });
}

/// Runs the independent verifier on a paper-size plan (4 agents, N̄ = 8).
fn verifier(c: &mut Criterion) {
    let s = paper();
    let plan = still_plan(&s);
    let o = VerifyOptions::default();
    c.bench_function("verify_paper_plan", |b| {
        b.iter(|| verify_plan(black_box(&s), &plan, &o))
    });
}

/// Encodes a paper-size plan as a full solution vector of the default model (a MIP start).
fn encode(c: &mut Criterion) {
    let s = paper();
    let f = formulate(&s, &FormulationOptions::default()).expect("formulate");
    let plan = still_plan(&s);
    c.bench_function("encode_paper_plan", |b| {
        b.iter(|| f.encode(black_box(&plan)))
    });
}

criterion_group!(benches, model_build, verifier, encode);
criterion_main!(benches);
