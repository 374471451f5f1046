//! The generic backend tests (`tests/common`) instantiated for HiGHS.
#![cfg(feature = "highs")]

mod common;

use rccs_backends::highs::HighsBackend;

backend_tests! {
    make: HighsBackend,
    name: "highs",
    progress: true,
    skip: [],
}

/// The time-limit model really is hard for HiGHS: at a 10 s limit it is still at a gap (so the 1 s
/// limit of `time_limit_holds` is what ends that solve).
#[test]
#[ignore = "slow by design (a 10 s solve); shows that the model of time_limit_holds is far from solved in 1 s"]
fn time_limit_model_is_hard() {
    use rccs_backends::{Backend, SolveOptions, SolveStatus};
    use std::time::Duration;
    let model = common::market_split(5, 7);
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(10)),
        ..SolveOptions::default()
    };
    let report = HighsBackend
        .solve(&model, &options, &mut ())
        .expect("solve");
    eprintln!(
        "market_split(5, 7) after 10 s: {} obj {:?} bound {:?} nodes {:?}",
        report.status, report.objective, report.bound, report.nodes
    );
    assert_eq!(report.status, SolveStatus::Feasible);
}

/// A panic inside an observer called from HiGHS's C callback does not unwind into C: it is caught,
/// HiGHS is interrupted, and the panic resumes in Rust once `Highs_run` has returned.
#[test]
fn observer_panic_resumes_after_the_run() {
    use rccs_backends::{Backend, SolveObserver, SolveOptions};
    struct Boom;
    impl SolveObserver for Boom {
        fn stop_requested(&mut self) -> bool {
            panic!("observer exploded");
        }
    }
    let model = common::market_split(4, 3);
    let result = std::panic::catch_unwind(|| {
        HighsBackend.solve(&model, &SolveOptions::default(), &mut Boom)
    });
    let payload = result.expect_err("the observer's panic must come through");
    let message = payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or_default();
    assert_eq!(message, "observer exploded");
    // The thread is still usable for HiGHS afterwards.
    let again = HighsBackend
        .solve(
            &common::small_knapsack("after"),
            &SolveOptions::default(),
            &mut (),
        )
        .expect("solve");
    assert_eq!(again.objective, Some(10.0));
}

/// The unbounded LP gas11: HiGHS used to hand its last simplex point over with `unbounded`, which
/// the report's invariant (x only with optimal/feasible) rejects.
#[test]
fn gas11_is_unbounded() {
    common::gas11_unbounded(&HighsBackend);
}

/// Two plan models (free-MPS exports of generated missions with `--heading flow --dynamics hull`;
/// the second is one visit schedule of strategy horizon) on which HiGHS 1.16 with its default
/// presolve answered wrongly: "optimal" at 5.533258 and 7.696784, or "infeasible", depending on the
/// seed. Their optima are known independently: each has a verified plan whose encoding is feasible
/// with objective 5.425637 / 7.688980 (the plain wrap + big-M solve of the same mission), HiGHS with
/// presolve off proves those values, and on the second CBC and bnb prove 7.688980 as well. The
/// backend's presolve settings (`PRESOLVE_RULES_OFF`) must give them on every seed.
#[test]
fn flow_hull_models_get_their_optimum_on_every_seed() {
    use rccs_backends::{Backend, SolveOptions, SolveStatus};
    for (file, optimum) in [
        ("flow_hull_restart.mps", 5.425_636_653),
        ("flow_hull_schedule.mps", 7.688_979_932),
    ] {
        let model = common::load_fixture(file);
        for seed in 0..4 {
            let options = SolveOptions {
                seed,
                time_limit: Some(common::INSTANCE_LIMIT),
                ..SolveOptions::default()
            };
            let report = HighsBackend
                .solve(&model, &options, &mut ())
                .expect("solve");
            assert_eq!(report.status, SolveStatus::Optimal, "{file}, seed {seed}");
            let obj = report.objective.expect("objective");
            assert!(
                (obj - optimum).abs() <= 1e-6 * optimum,
                "{file}, seed {seed}: {obj} instead of {optimum}"
            );
            common::check_report(&model, &report);
        }
    }
}
