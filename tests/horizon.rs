//! End-to-end tests of strategy `horizon` (decomposition by the mission horizon): the same optimum
//! as a plain solve on every small scenario, a verified plan, a bound never above it, and a proof
//! whose groups cover every horizon.
#![cfg(feature = "highs")]

use rccs::backends::{BackendKind, SolveStatus};
use rccs::formulation::formulate;
use rccs::formulation::FormulationOptions;
use rccs::pipeline::horizon::{
    combined_bound, covers, schedules_bound, visit_schedules, GroupBound, MAX_SCHEDULES,
};
use rccs::pipeline::{run_pipeline, PipelineOptions, Strategy};
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use std::time::Duration;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn solve(s: &Scenario, strategy: Strategy) -> rccs::pipeline::PlanOutcome {
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(120),
        formulation: FormulationOptions::default(),
        strategy,
        ..PipelineOptions::default()
    };
    run_pipeline(s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

/// Every bound in `out`'s trace is at most `optimum` (to a relative 1e-6).
fn assert_trace_bounds_below(out: &rccs::pipeline::PlanOutcome, optimum: f64, name: &str) {
    for p in &out.trace {
        if let Some(b) = p.bound {
            assert!(
                b <= optimum + 1e-6 * optimum.abs(),
                "{name}: bound {b} at {:.2} s ({}) above the optimum {optimum}",
                p.time_s,
                p.phase
            );
        }
    }
}

#[test]
fn horizon_decomposition_matches_the_plain_optimum_and_proves_it() {
    for name in [
        "no_relay.toml",
        "one_relay_wall.toml",
        "open_far_target.toml",
        "three_relays.toml",
        "thin_wall.toml",
        "triangle.toml",
        "corner.toml",
    ] {
        let s = scenario(name);
        let plain = solve(&s, Strategy::Plain);
        assert_eq!(plain.status, SolveStatus::Optimal, "{name}: plain");
        let reference = plain.objective.expect("plain optimum");
        let out = solve(&s, Strategy::Horizon);
        assert_eq!(out.status, SolveStatus::Optimal, "{name}: horizon");
        let obj = out.objective.expect("a verified plan");
        assert!(
            (obj - reference).abs() <= 1e-6 * reference.abs(),
            "{name}: horizon {obj} vs plain {reference}"
        );
        // The plan is verified here again, and the bound is never above its objective.
        let plan = out.plan.as_ref().expect("plan");
        assert!(verify_plan(&s, plan, &VerifyOptions::default()).is_valid());
        let bound = out.bound.expect("a finite bound");
        assert!(bound <= obj + 1e-9, "{name}: bound {bound} above {obj}");
        // Nor is any bound the run reported on the way (the schedules' live bounds included).
        assert_trace_bounds_below(&out, reference, name);
        // The proof: groups covering [earliest, N̄], every horizon below the plan's proven
        // infeasible, the plan's horizon in a solved group, the bound their combination.
        let proof = out.horizon_proof.as_ref().expect("a horizon proof");
        assert!(
            covers(&proof.groups, proof.earliest, proof.max_horizon),
            "{name}"
        );
        let n = plan.horizon;
        assert_eq!(
            proof.infeasible_horizons(),
            (proof.earliest..n).collect::<Vec<_>>(),
            "{name}: horizons below N = {n}"
        );
        assert!(
            proof
                .groups
                .iter()
                .any(|g| g.from == n && g.to == n && matches!(g.bound, GroupBound::Solved(_))),
            "{name}: N = {n} solved"
        );
        assert_eq!(
            Some(combined_bound(&proof.groups, proof.effort_lower_bound)),
            out.bound,
            "{name}"
        );
        // The split by visit schedule: the plain optimum's schedule is never pruned, every
        // schedule ends at N, the plan's schedule is among the solved ones, and the group of N
        // is bounded by the least schedule bound.
        let plain_plan = plain.plan.as_ref().expect("plain plan");
        if plain_plan.horizon == n {
            let full = formulate(&s, &FormulationOptions::default()).expect("formulates");
            if let Some(list) = visit_schedules(&s, &full, n, MAX_SCHEDULES) {
                assert!(
                    list.contains(&plain_plan.target_visits),
                    "{name}: the plain optimum's visits {:?} pruned",
                    plain_plan.target_visits
                );
            }
        }
        if !proof.schedules.is_empty() {
            assert!(proof
                .schedules
                .iter()
                .all(|r| r.visits.iter().max() == Some(&n)));
            assert!(
                proof
                    .schedules
                    .iter()
                    .any(|r| r.visits == plan.target_visits),
                "{name}: the plan's schedule is not listed"
            );
            let bounds: Vec<GroupBound> = proof.schedules.iter().map(|r| r.bound).collect();
            let group = proof
                .groups
                .iter()
                .find(|g| g.from == n && g.to == n)
                .expect("group of N");
            assert_eq!(
                group.lower_bound(proof.effort_lower_bound),
                schedules_bound(&bounds, n as f64 + proof.effort_lower_bound),
                "{name}"
            );
        }
        // It serialises and reads back (report.json).
        let json = serde_json::to_string(&out).expect("json");
        let back: rccs::pipeline::PlanOutcome = serde_json::from_str(&json).expect("read back");
        assert_eq!(back.horizon_proof, out.horizon_proof);
    }
}

#[test]
fn the_restricted_phases_as_a_portfolio_keep_the_optimum() {
    // corner: N = 3 infeasible, the restriction's slab finds N = 4's plans with two seeds.
    let s = scenario("corner.toml");
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(120),
        strategy: Strategy::Horizon,
        restricted_portfolio: 2,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).expect("runs");
    let plain = solve(&s, Strategy::Plain);
    assert_eq!(out.status, SolveStatus::Optimal);
    let (obj, reference) = (out.objective.expect("plan"), plain.objective.expect("plan"));
    assert!(
        (obj - reference).abs() <= 1e-6 * reference,
        "{obj} vs {reference}"
    );
    assert!(out.bound.expect("bound") <= obj + 1e-9);
}

#[test]
fn every_horizon_of_an_unreachable_target_is_proven_infeasible() {
    let s = scenario("unreachable_target.toml");
    let out = solve(&s, Strategy::Horizon);
    assert_eq!(out.status, SolveStatus::Infeasible);
    assert!(out.objective.is_none() && out.bound.is_none());
    let proof = out.horizon_proof.expect("proof");
    assert_eq!(
        proof.infeasible_horizons(),
        (proof.earliest..=proof.max_horizon).collect::<Vec<_>>()
    );
}

/// Generated missions (the two that showed HiGHS presolve answering wrongly with the flow + hull
/// encodings, and two more): strategy horizon with the flow + hull encodings (visit schedules and
/// cutoffs) gives the optimum of a plain solve of the default encodings, to 1e-6.
#[test]
fn horizon_with_schedules_matches_plain_on_generated_missions() {
    use rccs::formulation::{DynamicsEncoding, HeadingEncoding};
    use rccs::scenario::generate::{generate, GenerateSpec, RegionSize};
    for (relays, targets, obstacles, seed) in
        [(0, 3, 0, 1), (0, 3, 3, 2), (0, 2, 1, 3), (0, 2, 3, 4)]
    {
        let spec = GenerateSpec {
            relays,
            targets,
            obstacles,
            region: RegionSize {
                width: 4.0,
                height: 3.0,
            },
            seed,
            max_horizon: Some(12),
        };
        let s = generate(&spec).expect("generates").scenario;
        let plain = solve(&s, Strategy::Plain);
        let tight = FormulationOptions {
            heading: HeadingEncoding::Flow,
            dynamics: DynamicsEncoding::Hull,
            ..FormulationOptions::default()
        };
        let options = PipelineOptions {
            backend: BackendKind::Highs,
            time_limit: Duration::from_secs(120),
            formulation: tight,
            strategy: Strategy::Horizon,
            workers: 2,
            ..PipelineOptions::default()
        };
        let out = run_pipeline(&s, &options, &mut ()).expect("runs");
        assert_eq!(plain.status, SolveStatus::Optimal, "{}: plain", s.name);
        assert_eq!(out.status, SolveStatus::Optimal, "{}: horizon", s.name);
        let (a, b) = (plain.objective.expect("plan"), out.objective.expect("plan"));
        assert!(
            (a - b).abs() <= 1e-6 * a.abs(),
            "{}: plain {a}, horizon {b}",
            s.name
        );
        // No bound on the way (the schedules' live bounds included) above the optimum.
        assert_trace_bounds_below(&out, a, &s.name);
    }
}

/// The default pipeline, no option changed (the quick start's command), proves the paper
/// mission's optimum (scenarios/expected.toml) within a 180 s limit on a 2-core machine: the
/// first-plan race, N = 3..7 infeasible, N = 8 split by visit schedule on both cores with the
/// tight decomposition encodings.
#[test]
#[ignore = "about 2 minutes of both cores (measured 124-126 s); run with --ignored on an idle machine"]
fn the_quick_start_proves_the_paper_optimum() {
    let s = scenario("paper_4x3.toml");
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(180),
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).expect("runs");
    assert_eq!(out.status, SolveStatus::Optimal);
    let obj = out.objective.expect("plan");
    let expected = 8.791_904_789_044_974;
    assert!((obj - expected).abs() <= 1e-6 * expected, "{obj}");
    let proof = out.horizon_proof.as_ref().expect("proof");
    assert_eq!(proof.infeasible_horizons(), vec![3, 4, 5, 6, 7]);
    assert!(!proof.schedules.is_empty());
}
