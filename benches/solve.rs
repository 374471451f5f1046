//! Solve benchmarks: the full default MILP of each small scenario solved to optimality from scratch by every compiled-in backend (one thread); pairs slower than 5 s per solve are skipped.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rccs::backends::{BackendKind, SolveOptions, SolveStatus};
use rccs::formulation::{formulate, FormulationOptions};
use rccs::scenario::Scenario;
use std::hint::black_box;
use std::time::Duration;

/// The small feasible scenarios.
const SCENARIOS: [&str; 4] = [
    "no_relay.toml",
    "one_relay_wall.toml",
    "open_far_target.toml",
    "three_relays.toml",
];

/// A probe solve longer than this skips the pair: 10 criterion samples would take minutes.
const MAX_SOLVE: Duration = Duration::from_secs(5);

/// Solves each small scenario's full default model with each compiled-in backend, from scratch (no MIP start).
fn solve_small(c: &mut Criterion) {
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(60)),
        ..SolveOptions::default()
    };
    let probe = SolveOptions {
        time_limit: Some(MAX_SOLVE * 2),
        ..SolveOptions::default()
    };
    for file in SCENARIOS {
        let path = format!("{}/scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
        let s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let f = formulate(&s, &FormulationOptions::default()).expect("formulate");
        let mut group = c.benchmark_group(format!("solve/{}", s.name));
        group.sample_size(10);
        for &kind in BackendKind::ALL {
            let backend = kind.backend();
            let check = backend
                .solve(&f.model, &probe, &mut ())
                .expect("backend solves");
            if check.status != SolveStatus::Optimal || check.time_s > MAX_SOLVE.as_secs_f64() {
                eprintln!(
                    "solve/{}/{kind}: {} after {:.1} s in the probe solve (needs optimal within {} s); skipped",
                    s.name,
                    check.status,
                    check.time_s,
                    MAX_SOLVE.as_secs()
                );
                continue;
            }
            group.bench_with_input(BenchmarkId::from_parameter(kind), &f.model, |b, m| {
                b.iter(|| {
                    backend
                        .solve(black_box(m), &options, &mut ())
                        .expect("backend solves")
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, solve_small);
criterion_main!(benches);
