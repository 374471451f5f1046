//! End-to-end tests of the receding-horizon planner (`rccs::pipeline::receding`): its plans of the
//! small scenarios pass the independent verifier, and a window that makes no progress leads to a
//! longer window or a clean stop, never a loop.
#![cfg(feature = "highs")]

use rccs::backends::{BackendKind, SolveStatus};
use rccs::pipeline::receding::{verification_scenario, RecedingOptions, WindowOutcome};
use rccs::pipeline::{run_pipeline, PipelineOptions, PlanOutcome, Strategy};
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use std::time::Duration;

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The proven optimum `scenarios/expected.toml` records for the scenario file `name`.
fn expected_optimum(name: &str) -> f64 {
    let path = format!("{}/scenarios/expected.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    table
        .get(name)
        .and_then(|t| t.get("optimal_objective"))
        .and_then(|v| v.as_float())
        .unwrap_or_else(|| panic!("{path}: no optimal_objective for {name}"))
}

/// The receding planner alone, on HiGHS, with windows given time enough to reach their gap (the
/// test checks plans, not speed).
fn receding(s: &Scenario, receding: RecedingOptions) -> PlanOutcome {
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(300),
        strategy: Strategy::Receding,
        receding,
        ..PipelineOptions::default()
    };
    run_pipeline(s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

fn patient() -> RecedingOptions {
    RecedingOptions {
        window_time_limit: Duration::from_secs(60),
        ..RecedingOptions::default()
    }
}

/// The plan of `out` passes the verifier with its continuous checks, run again here.
fn assert_verified(name: &str, s: &Scenario, out: &PlanOutcome) {
    let plan = out
        .plan
        .as_ref()
        .unwrap_or_else(|| panic!("{name}: no receding plan: {:?}", out.receding));
    let report = verify_plan(
        &verification_scenario(s, plan),
        plan,
        &VerifyOptions::default(),
    );
    assert!(report.is_valid(), "{name}: {report}");
    assert!(out.verification.as_ref().is_some_and(|v| v.is_valid()));
    // Every target visited by the plan's horizon, which fits the step limit (N̄ by default).
    assert!(plan.target_visits.iter().all(|&k| k <= plan.horizon));
    assert!(
        plan.horizon <= s.params.max_horizon,
        "{name}: N = {}",
        plan.horizon
    );
    assert_eq!(plan.max_horizon, s.params.max_horizon);
    let summary = out.receding.as_ref().expect("a receding summary");
    assert_eq!(summary.ended, "plan");
    assert!(summary
        .windows
        .last()
        .is_some_and(|w| w.outcome == WindowOutcome::Finished));
    // The reported objective is the plan's (N + effort), with no bound.
    assert_eq!(out.objective, Some(plan.objective));
    assert!(out.bound.is_none(), "the receding planner proves no bound");
}

#[test]
fn a_receding_plan_of_each_small_scenario_verifies() {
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
        let out = receding(&s, patient());
        assert_eq!(out.status, SolveStatus::Feasible, "{name}");
        assert_verified(name, &s, &out);
    }
}

#[test]
fn a_single_window_reaching_n_bar_plans_the_optimum_and_may_arrive_moving() {
    // N̄ ≤ H: the first window is the whole mission. It visits every target and reaches N̄, so
    // nothing follows it and its robots need not stop (the full model's plans arrive moving):
    // solved to optimality, it is the full model's optimum. With every robot held at rest at the
    // window's end, no_relay ended at 2.005833 against its optimum 2.002917.
    let mut moving_at_the_end = 0;
    for name in ["no_relay.toml", "one_relay_wall.toml", "three_relays.toml"] {
        let s = scenario(name);
        assert!(s.params.max_horizon <= RecedingOptions::default().window);
        let out = receding(
            &s,
            RecedingOptions {
                window_gap: 0.0,
                ..patient()
            },
        );
        assert_verified(name, &s, &out);
        let summary = out.receding.as_ref().expect("a receding summary");
        assert_eq!(summary.windows.len(), 1, "{name}: {summary:?}");
        let optimum = expected_optimum(name);
        let objective = out.objective.expect("an objective");
        assert!(
            (objective - optimum).abs() <= 1e-6 * optimum,
            "{name}: {objective} against the optimum {optimum}"
        );
        let plan = out.plan.as_ref().expect("a plan");
        if plan
            .agents
            .iter()
            .any(|a| a.states.last().is_some_and(|st| st.speed > 1e-9))
        {
            moving_at_the_end += 1;
        }
    }
    assert!(moving_at_the_end > 0, "no plan arrives moving");
}

#[test]
fn a_mission_out_of_reach_ends_without_a_plan() {
    let s = scenario("unreachable_target.toml");
    let out = receding(&s, patient());
    assert!(out.plan.is_none());
    assert_eq!(out.status, SolveStatus::NoSolution);
    let ended = &out.receding.as_ref().expect("summary").ended;
    assert!(ended.contains("by step 3"), "{ended}");
}

#[test]
fn windows_without_progress_end_the_run_instead_of_looping() {
    // A window of one step ends at rest, so nobody can move in it (ξ(1) = 0 gives σ(0) = 0):
    // no window can make progress, and with no longer window and one order the run must stop.
    let s = scenario("no_relay.toml");
    let out = receding(
        &s,
        RecedingOptions {
            window: 1,
            commit: 1,
            longest_window: 1,
            orders: 1,
            ..patient()
        },
    );
    assert!(out.plan.is_none());
    let summary = out.receding.as_ref().expect("summary");
    assert!(
        summary.ended.contains("no progress from step 0"),
        "{}",
        summary.ended
    );
    assert!(
        !summary.windows.is_empty() && summary.windows.len() <= 2,
        "{summary:?}"
    );
    assert!(summary
        .windows
        .iter()
        .all(|w| w.outcome != WindowOutcome::Finished && w.start_step == 0));
    assert!(summary
        .windows
        .iter()
        .any(|w| w.outcome == WindowOutcome::NoProgress));
}

#[test]
fn a_window_without_progress_is_retried_longer() {
    // The same one-step windows, now allowed to grow to three steps: the first makes no
    // progress, a longer one does, and the plan verifies.
    let s = scenario("no_relay.toml");
    let out = receding(
        &s,
        RecedingOptions {
            window: 1,
            commit: 1,
            longest_window: 3,
            orders: 1,
            ..patient()
        },
    );
    let summary = out.receding.as_ref().expect("summary");
    let first = summary.windows.first().expect("a window");
    assert_eq!(
        (first.steps, first.outcome),
        (1, WindowOutcome::NoProgress),
        "{summary:?}"
    );
    assert!(summary.windows.iter().any(|w| w.steps == 3), "{summary:?}");
    assert_verified("no_relay.toml (growing windows)", &s, &out);
}

#[test]
fn plans_stitched_from_several_windows_that_start_moving_verify() {
    // Windows of two steps, one committed: every window after the first starts from robots in
    // motion (the InitialState speeds, the leads at k = 0, the rotation-window margins from a
    // moving start). The plan may run past N̄ (a short window is myopic) and is then verified
    // over all of its steps.
    for name in ["one_relay_wall.toml", "open_far_target.toml"] {
        let s = scenario(name);
        let out = receding(
            &s,
            RecedingOptions {
                window: 2,
                commit: 1,
                longest_window: 4,
                max_steps: Some(3 * s.params.max_horizon),
                ..patient()
            },
        );
        let summary = out.receding.as_ref().expect("summary");
        let plan = out
            .plan
            .as_ref()
            .unwrap_or_else(|| panic!("{name}: no plan: {summary:?}"));
        let committed = summary.windows.iter().filter(|w| w.committed > 0).count();
        assert!(committed >= 2, "{name}: {summary:?}");
        // Some window started with a robot in motion.
        let moving_start = plan.agents.iter().any(|a| {
            summary
                .windows
                .iter()
                .filter(|w| w.committed > 0 && w.start_step > 0)
                .any(|w| a.states[w.start_step].speed > 0.0)
        });
        assert!(moving_start, "{name}: every window started at rest");
        let report = verify_plan(
            &verification_scenario(&s, plan),
            plan,
            &VerifyOptions::default(),
        );
        assert!(report.is_valid(), "{name}: {report}");
        assert!(plan.target_visits.iter().all(|&k| k <= plan.horizon));
        assert_eq!(plan.max_horizon, s.params.max_horizon.max(plan.horizon));
    }
}

#[test]
fn the_receding_plan_warm_starts_the_horizon_decomposition() {
    // receding_first with every model counted as large (probe_max_binaries = 0): the receding
    // plan (within N̄) is the incumbent of the horizon decomposition that follows it (the MIP
    // start of the visit schedule it belongs to, the cutoff of the others), which then proves
    // the optimum expected.toml records.
    let s = scenario("one_relay_wall.toml");
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(300),
        strategy: Strategy::RecedingFirst,
        probe_max_binaries: 0,
        receding: patient(),
        // One worker: the receding phase alone, no race with the fixed-chain restriction.
        workers: 1,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = out.phases.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names[0], "receding", "{names:?}");
    assert!(
        names[1..].iter().all(|n| n.starts_with("horizon-")),
        "{names:?}"
    );
    assert_eq!(out.phases[0].verified, Some(true));
    assert!(
        out.phases[1..].iter().any(|p| p.mip_start),
        "no phase after the receding one got its plan as MIP start: {names:?}"
    );
    assert!(out.horizon_proof.is_some());
    assert_eq!(out.status, SolveStatus::Optimal);
    let obj = out.objective.expect("an objective");
    let expected = expected_optimum("one_relay_wall.toml");
    assert!(
        (obj - expected).abs() <= 1e-6 * expected,
        "{obj} vs {expected}"
    );
    assert!(out.verification.as_ref().is_some_and(|v| v.is_valid()));
}

#[test]
fn the_first_plan_race_ends_with_a_verified_plan_and_both_phases_recorded() {
    // The paper mission: N̄ = N* = 8, so the receding planner cannot finish in time; on two
    // workers the fixed-chain restriction races it. Whichever wins, its plan is verified, both
    // phases are recorded (receding first), the loser ends when the winner has its plan, and the
    // horizon decomposition that follows never reports a bound above the plan.
    let s = scenario("paper_4x3.toml");
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(20),
        strategy: Strategy::RecedingFirst,
        workers: 2,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = out.phases.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(&names[..2], ["receding", "feasibility"], "{names:?}");
    assert!(
        out.phases[..2].iter().any(|p| p.verified == Some(true)),
        "neither racer has a verified plan: {names:?}"
    );
    let summary = out.receding.as_ref().expect("a receding summary");
    assert_ne!(summary.ended, "stopped", "the user stopped nothing");
    assert!(out.stop_reason.is_none(), "{:?}", out.stop_reason);
    assert!(
        names[2..].iter().all(|n| n.starts_with("horizon-")),
        "{names:?}"
    );
    let obj = out.objective.expect("a plan");
    assert!(out.verification.as_ref().is_some_and(|v| v.is_valid()));
    if let Some(bound) = out.bound {
        assert!(bound <= obj + 1e-9, "bound {bound} above the plan {obj}");
    }
    // Never below the proven optimum.
    assert!(obj >= expected_optimum("paper_4x3.toml") - 1e-6, "{obj}");
}

#[test]
fn past_two_windows_the_fixed_chain_receding_planner_races() {
    // one_relay_wall with N̄ = 10 > 2H = 8: the side of the first-plan race is the receding
    // planner on the restriction's encodings, not the whole restriction. Both planners are
    // recorded (the free one first); whichever wins, its plan is verified, the outcome keeps the
    // windows of the first one with a plan (both may have one when they finish together) and the
    // other's beside them, and the loser ends when the winner has its plan.
    let s = scenario("one_relay_wall.toml").with_max_horizon(10);
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(120),
        strategy: Strategy::RecedingFirst,
        probe_max_binaries: 0,
        receding: patient(),
        workers: 2,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = out.phases.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        &names[..2],
        ["receding", "receding-fixed-chain"],
        "{names:?}"
    );
    let winner = out.phases[..2]
        .iter()
        .find(|p| p.verified == Some(true))
        .unwrap_or_else(|| panic!("neither planner has a verified plan: {names:?}"));
    let summary = out.receding.as_ref().expect("a receding summary");
    let verified: Vec<_> = out.phases[..2]
        .iter()
        .map(|p| (&p.name, p.verified))
        .collect();
    assert_eq!(summary.phase, winner.name, "{verified:?}");
    assert_eq!(summary.ended, "plan", "{verified:?}");
    let other = out
        .receding_race
        .as_ref()
        .expect("the other planner's windows");
    assert_ne!(other.phase, winner.name, "{verified:?}");
    assert!(["receding", "receding-fixed-chain"].contains(&other.phase.as_str()));
    assert!(out.stop_reason.is_none(), "{:?}", out.stop_reason);
    assert!(
        names[2..].iter().all(|n| n.starts_with("horizon-")),
        "{names:?}"
    );
    // The pipeline's plan (the race's, or a better one of the decomposition) passes the
    // verifier run again here.
    let plan = out.plan.as_ref().expect("a plan");
    let report = verify_plan(&s, plan, &VerifyOptions::default());
    assert!(report.is_valid(), "{report}");
    if let Some(bound) = out.bound {
        assert!(
            bound <= plan.objective + 1e-9,
            "bound {bound} above the plan"
        );
    }
}

/// The receding planner alone on `backend`, short windows (`window` steps committing `commit`):
/// most windows then start from a state taken from the previous solve while the robots move.
fn short_windows(s: &Scenario, backend: BackendKind, window: usize, commit: usize) -> PlanOutcome {
    let options = PipelineOptions {
        backend,
        time_limit: Duration::from_secs(25),
        strategy: Strategy::Receding,
        receding: RecedingOptions {
            window,
            commit,
            ..RecedingOptions::default()
        },
        ..PipelineOptions::default()
    };
    run_pipeline(s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

/// Recursive feasibility (module docs of `rccs::pipeline::receding`): the tail of the committed
/// window, ending at rest, is a point of the next window, so no window is infeasible and the
/// encodings accept every committed state. A state is exact only to the solver's tolerance: an
/// interior-point solve left the paper leader's speed at -4e-10 m/s (rejected as the next
/// start), its position 1.7e-9 m past a grown obstacle's edge (every line of that obstacle
/// pruned: an empty row) and a receiver just outside a shrunk cone polytope (the start check
/// asked for 1e-9 m), and bnb's presolve called a window infeasible from bounds crossed by
/// 1.7e-9.
fn assert_no_window_infeasible(name: &str, out: &PlanOutcome) {
    let summary = out.receding.as_ref().expect("a receding summary");
    assert!(
        !summary.ended.contains("reject"),
        "{name}: {}",
        summary.ended
    );
    for w in &summary.windows {
        assert_ne!(w.status, SolveStatus::Infeasible, "{name}: {w:?}");
    }
    assert!(summary.windows.len() > 2, "{name}: {summary:?}");
}

/// The paper mission's windows of 2 committing 1 and of 3 committing 2 on `backend`.
fn assert_no_window_infeasible_on(backend: BackendKind) {
    let s = scenario("paper_4x3.toml");
    for (window, commit) in [(2, 1), (3, 2)] {
        let out = short_windows(&s, backend, window, commit);
        assert_no_window_infeasible(&format!("{backend}, {window}/{commit}"), &out);
    }
}

#[test]
fn no_window_from_a_committed_state_is_infeasible_on_highs() {
    assert_no_window_infeasible_on(BackendKind::Highs);
}

#[cfg(feature = "bnb")]
#[test]
fn no_window_from_a_committed_state_is_infeasible_on_bnb() {
    assert_no_window_infeasible_on(BackendKind::Bnb);
}
