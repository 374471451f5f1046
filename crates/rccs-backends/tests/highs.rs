//! The generic backend tests (`tests/common`) instantiated for HiGHS.
#![cfg(feature = "highs")]

mod common;

use rccs_backends::highs_backend::HighsBackend;

backend_tests! {
    make: HighsBackend,
    name: "highs",
    progress: true,
    skip: [],
}

/// The time-limit model really is hard for HiGHS: measured, `market_split(5, 7)` is still at a gap
/// after 60 s (incumbent 8, bound 0, about 20 700 nodes). Ignored by default (it runs 10 s).
#[test]
#[ignore = "runs 10 s; shows that the model of time_limit_holds needs far more than 1 s"]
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
