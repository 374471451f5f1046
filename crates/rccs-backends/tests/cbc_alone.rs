//! CBC's node count and bound at a time limit, in a test binary of their own: the time limit covers
//! the wait for the process-wide CBC lock, so with the other CBC tests of `tests/cbc.rs` running in
//! parallel a 0.7 s limit could pass before CBC started (a solve stopped before its start rightly
//! reports no node count). Cargo runs test binaries one after another, so here nothing else holds
//! the lock.
#![cfg(feature = "cbc")]

mod common;

use common::{load, market_split};
use rccs_backends::cbc::CbcBackend;
use rccs_backends::{SolveOptions, SolveStatus};
use rccs_ir::MilpModel;
use std::time::Duration;

fn solve(model: &MilpModel, options: &SolveOptions) -> rccs_backends::SolveReport {
    common::solve_checked(&CbcBackend, model, options)
}

#[test]
fn nodes_and_bound_are_reported() {
    let model = load("gt2.mps");
    let report = solve(&model, &SolveOptions::default());
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(report.nodes.is_some(), "Cbc_getNodeCount is read");
    assert!(report.bound.is_some());
    assert!(report.gap.expect("gap") <= 1e-6);

    // At a time limit the bound is CBC's tree bound, below the incumbent.
    let hard = market_split(5, 7);
    let report = solve(
        &hard,
        &SolveOptions {
            time_limit: Some(Duration::from_millis(700)),
            ..SolveOptions::default()
        },
    );
    eprintln!(
        "market split at 0.7 s: {} obj {:?} bound {:?} nodes {:?}",
        report.status, report.objective, report.bound, report.nodes
    );
    assert!(matches!(
        report.status,
        SolveStatus::Feasible | SolveStatus::NoSolution
    ));
    assert!(report.nodes.is_some());
    if report.status == SolveStatus::Feasible {
        assert!(report.gap.expect("gap") > 1e-6);
    }
}
