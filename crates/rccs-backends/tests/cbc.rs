//! The generic backend tests (`tests/common`) instantiated for CBC, plus CBC-specific tests: concurrent
//! solves through the process-wide CBC lock, a time limit spent waiting for that lock, a MIP start that
//! CBC demonstrably uses, CBC's log levels. Node counts and bounds at a time limit are in
//! `tests/cbc_alone.rs`.
#![cfg(feature = "cbc")]

mod common;

use common::{load, market_split, small_knapsack, Rng, MIPLIB};
use rccs_backends::cbc::CbcBackend;
use rccs_backends::{Backend, MipStart, SolveOptions, SolveStatus, Verbosity};
use rccs_ir::{MilpModel, ModelBuilder, Sense, VarId, VarKind};
use std::sync::Barrier;
use std::time::{Duration, Instant};

backend_tests! {
    make: CbcBackend,
    name: "cbc",
    progress: false,
    skip: [
        observer_can_stop => "CBC 2.10's C interface cannot interrupt a running solve: it has no event or \
            interrupt callback; the message callback (Cbc_registerCallBack) goes silent after the first \
            mini branch-and-bound heuristic, and a cut callback (Cbc_addCutCallback) is not called at \
            every node (measured on market split: its calls stop well before the solve ends) and halved \
            the node throughput; stop requests are honoured only before the solve starts",
    ],
}

/// A planted market split: `Σ_j a_ij x_j + s⁺_i − s⁻_i = Σ_j a_ij x*_j` for a random binary `x*`,
/// minimising the slack. `(x*, 0)` is optimal with objective 0, but finding any zero-slack point is the
/// hard part of market split. Returns the model and `x*`.
fn planted_market_split(m: usize, seed: u64) -> (MilpModel, Vec<f64>) {
    let n = 10 * (m - 1);
    let mut rng = Rng::new(seed);
    let planted: Vec<f64> = (0..n).map(|_| rng.below(2) as f64).collect();
    let mut b = ModelBuilder::new(format!("planted_split_{m}_{seed}"));
    let f = b.family("market_split");
    let x: Vec<VarId> = (0..n)
        .map(|j| b.add_var(format!("x{j}"), 0.0, 1.0, VarKind::Binary, f))
        .collect();
    let mut objective = Vec::new();
    for i in 0..m {
        let a: Vec<f64> = (0..n).map(|_| rng.below(100) as f64).collect();
        let d: f64 = a.iter().zip(&planted).map(|(a, x)| a * x).sum();
        let sp = b.add_var(format!("sp{i}"), 0.0, f64::INFINITY, VarKind::Continuous, f);
        let sm = b.add_var(format!("sm{i}"), 0.0, f64::INFINITY, VarKind::Continuous, f);
        let mut row: Vec<(VarId, f64)> = x.iter().copied().zip(a).collect();
        row.push((sp, 1.0));
        row.push((sm, -1.0));
        b.add_row(format!("split{i}"), f, &row, d, d);
        objective.push((sp, 1.0));
        objective.push((sm, 1.0));
    }
    b.set_objective(Sense::Minimize, &objective, 0.0);
    (b.build().expect("valid model"), planted)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

fn solve(model: &MilpModel, options: &SolveOptions) -> rccs_backends::SolveReport {
    common::solve_checked(&CbcBackend, model, options)
}

#[test]
fn version_is_cbc_2_10() {
    let v = CbcBackend
        .solver_version()
        .expect("CBC reports its version");
    eprintln!("CBC version {v}");
    assert!(v.starts_with("2.10"), "{v}");
}

fn optimum(file: &str) -> f64 {
    MIPLIB
        .iter()
        .find_map(|(f, e)| match e {
            common::Expected::Optimal(o) if *f == file => Some(*o),
            _ => None,
        })
        .unwrap_or_else(|| panic!("{file} has no optimum in the README table"))
}

#[test]
fn four_threads_solve_at_once() {
    let files = ["gt2.mps", "p01.mps", "egout.mps", "rgn.mps"];
    let barrier = Barrier::new(files.len());
    std::thread::scope(|s| {
        for i in 0..files.len() {
            let barrier = &barrier;
            s.spawn(move || {
                // Each thread solves its own file, then its neighbour's (so models are shared too).
                let mine = [files[i], files[(i + 1) % files.len()]];
                let models: Vec<MilpModel> = mine.iter().map(|f| load(f)).collect();
                barrier.wait();
                for (file, model) in mine.iter().zip(&models) {
                    let report = solve(model, &SolveOptions::default());
                    assert_eq!(report.status, SolveStatus::Optimal, "{file}");
                    let obj = report.objective.expect("objective");
                    let expected = optimum(file);
                    assert!(
                        (obj - expected).abs() <= 1e-6 * expected.abs(),
                        "{file}: {obj} vs {expected}"
                    );
                }
            });
        }
    });
}

#[test]
fn deadline_spent_waiting_for_the_cbc_lock() {
    // One solve keeps CBC busy up to its 2 s limit; solves with a 0.5 s limit queued behind it must
    // return at their deadline, before the busy solve ends (waiting for the lock would make them
    // return after it): without a solution, or with their full start when that start is feasible.
    let hard = market_split(5, 7);
    let queued = small_knapsack("queued");
    let limit = SolveOptions {
        time_limit: Some(Duration::from_millis(500)),
        ..SolveOptions::default()
    };
    let with_start = SolveOptions {
        mip_start: Some(MipStart::Full(vec![2.0, 1.0])),
        ..limit.clone()
    };
    for attempt in 0..3 {
        let (plain, plain_end, started, busy_end) = std::thread::scope(|s| {
            let busy = s.spawn(|| {
                let report = solve(
                    &hard,
                    &SolveOptions {
                        time_limit: Some(Duration::from_secs(2)),
                        ..SolveOptions::default()
                    },
                );
                (report, Instant::now())
            });
            std::thread::sleep(Duration::from_millis(300));
            let plain = solve(&queued, &limit);
            let plain_end = Instant::now();
            let started = solve(&queued, &with_start);
            let (busy, busy_end) = busy.join().expect("busy solve");
            assert!(matches!(
                busy.status,
                SolveStatus::Feasible | SolveStatus::NoSolution
            ));
            (plain, plain_end, started, busy_end)
        });
        eprintln!(
            "attempt {attempt}: queued solves {}, {} with start",
            plain.status, started.status
        );
        if plain.status == SolveStatus::Optimal || started.status == SolveStatus::Optimal {
            // Another test held the CBC lock, so the busy solve was not running yet: try again.
            continue;
        }
        assert_eq!(plain.status, SolveStatus::NoSolution);
        assert!(
            plain_end < busy_end,
            "the queued solve waited for the lock past its deadline"
        );
        assert!(plain.bound.is_none() && plain.nodes.is_none());
        assert_eq!(started.status, SolveStatus::Feasible);
        assert_eq!(started.objective, Some(10.0));
        return;
    }
    panic!("the busy solve never held the CBC lock in three attempts");
}

#[test]
fn planted_start_is_used() {
    let (model, planted) = planted_market_split(5, 3);
    let mut start = planted.clone();
    start.resize(model.num_vars(), 0.0); // slacks 0
    let limit = Some(Duration::from_secs(1));

    // Without the start CBC does not find a zero-slack point within 1 s ...
    let without = solve(
        &model,
        &SolveOptions {
            time_limit: limit,
            ..SolveOptions::default()
        },
    );
    eprintln!(
        "planted split without start: {} obj {:?} in {:.3} s",
        without.status, without.objective, without.time_s
    );
    assert_ne!(without.status, SolveStatus::Optimal);

    // ... with it (full, or only the integer part), the start is optimal at once.
    let integer_part: Vec<(VarId, f64)> = planted
        .iter()
        .enumerate()
        .map(|(j, &v)| (VarId(j), v))
        .collect();
    for mip_start in [MipStart::Full(start), MipStart::Partial(integer_part)] {
        let kind = if mip_start.as_full().is_some() {
            "full"
        } else {
            "partial"
        };
        let report = solve(
            &model,
            &SolveOptions {
                time_limit: Some(Duration::from_secs(20)),
                mip_start: Some(mip_start),
                ..SolveOptions::default()
            },
        );
        eprintln!(
            "planted split with {kind} start: {} obj {:?} bound {:?} nodes {:?} in {:.3} s",
            report.status, report.objective, report.bound, report.nodes, report.time_s
        );
        assert_eq!(report.status, SolveStatus::Optimal, "{kind} start");
        assert!(report.objective.expect("objective").abs() < 1e-9);
    }
}

#[test]
fn verbosity_and_gap_options_are_accepted() {
    let model = load("p01.mps");
    for verbosity in [Verbosity::Normal, Verbosity::Verbose] {
        let report = solve(
            &model,
            &SolveOptions {
                verbosity,
                relative_gap: 0.05,
                ..SolveOptions::default()
            },
        );
        assert!(report.status.has_solution());
        if report.status == SolveStatus::Optimal {
            assert!(report.gap.expect("gap") <= 0.05);
        }
    }
}

/// The generic `maximisation_with_start_and_constant` at CBC's precision: objective to 1e-9, bound to 1e-6.
#[test]
fn maximisation_with_start_and_constant_to_1e_9() {
    let mut b = ModelBuilder::new("max_const");
    let f = b.family("f");
    let x = b.add_var("x", 0.0, 3.0, VarKind::Integer, f);
    let y = b.add_var("y", 0.0, 3.0, VarKind::Integer, f);
    let z = b.add_var("z", 0.0, 2.5, VarKind::Continuous, f);
    b.add_row(
        "cap",
        f,
        &[(x, 2.0), (y, 3.0), (z, 1.0)],
        f64::NEG_INFINITY,
        7.5,
    );
    b.set_objective(Sense::Maximize, &[(x, 3.0), (y, 4.0), (z, 0.5)], 100.0);
    let model = b.build().expect("valid");
    // Optimum: x = 2, y = 1, z = 0.5 → 6 + 4 + 0.25 + 100.
    for start in [None, Some(MipStart::Full(vec![0.0, 0.0, 0.0]))] {
        let report = solve(
            &model,
            &SolveOptions {
                mip_start: start,
                ..SolveOptions::default()
            },
        );
        assert_eq!(report.status, SolveStatus::Optimal);
        let obj = report.objective.expect("objective");
        assert!(close(obj, 110.25, 1e-9), "{obj}");
        let bound = report.bound.expect("CBC reports a MIP bound");
        assert!((bound - 110.25).abs() <= 1e-6, "{bound}");
    }
}

/// The unbounded LP gas11: Clp's dual simplex ends it as "primal infeasible" with objective −8e24,
/// so CBC's own answer is "infeasible"; the backend re-checks every "infeasible" on the LP
/// relaxation without scaling and presolve, which finds it unbounded. An infeasible MILP stays
/// infeasible.
#[test]
fn gas11_is_unbounded() {
    common::gas11_unbounded(&CbcBackend);
    let infeasible = load("infeasible-mip0.mps");
    let report = common::solve_checked(&CbcBackend, &infeasible, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Infeasible);
}
