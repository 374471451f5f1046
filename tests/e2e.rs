//! End-to-end tests: scenario file → formulate → solve (every compiled-in backend) → decode → verify.
// Without HiGHS only the cross-backend test runs; the helpers of the others are then unused.
#![cfg_attr(not(feature = "highs"), allow(unused_imports, dead_code))]

use rccs::backends::{
    Backend, BackendError, BackendKind, ProgressRecorder, RawOutcome, SolveOptions, SolveStatus,
};
use rccs::formulation::{
    ChainMode, DynamicsEncoding, FormulationOptions, HeadingEncoding, LosEncoding, NoFacingEncoding,
};
use rccs::ir::MilpModel;
use rccs::pipeline::planner::{BackendTraits, PhasePlan};
use rccs::pipeline::{run_phase_plan, run_pipeline, PipelineOptions, Strategy};
use rccs::scenario::Scenario;
use std::cell::Cell;
use std::collections::BTreeMap;
use std::time::Duration;

// The tests of formulation variants and pipeline mechanics run on HiGHS (`#[cfg(feature =
// "highs")]`): they need a solver that proves every small scenario within seconds, which bnb and
// microlp do not (see `skip`). A pure-Rust build (`--no-default-features --features bnb`) runs the
// cross-backend test on its own backends.

fn scenario(name: &str) -> Scenario {
    let path = format!("{}/scenarios/{name}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Small scenarios every backend must solve to optimality, and whether a plan exists.
const SMALL: &[(&str, bool)] = &[
    ("no_relay.toml", true),
    ("one_relay_wall.toml", true),
    ("open_far_target.toml", true),
    ("three_relays.toml", true),
    ("unreachable_target.toml", false),
];

/// Backends too slow for some small scenarios within the test budget: microlp (a simplex without
/// cuts, no bound) finds no plan of open_far_target or three_relays within the plain solve's limit
/// (`docs/measurements.md`, "Figures moved from test and module comments"); the others, bnb
/// included, prove every small scenario with the plain solve.
fn skip(kind: BackendKind, name: &str) -> bool {
    match kind.as_str() {
        "microlp" => matches!(name, "open_far_target.toml" | "three_relays.toml"),
        _ => false,
    }
}

/// The proven optimum `scenarios/expected.toml` records for the scenario file `name`, if any.
fn expected_optimum(name: &str) -> Option<f64> {
    let path = format!("{}/scenarios/expected.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    table.get(name)?.get("optimal_objective")?.as_float()
}

/// Asserts that `obj`, found by `who` on the scenario file `name`, is the proven optimum
/// `expected.toml` records, to 1e-6 relative.
fn assert_expected_optimum(who: &str, name: &str, obj: f64) {
    let expected = expected_optimum(name).expect("expected.toml records the optimum");
    assert!(
        (obj - expected).abs() <= 1e-6 * expected.abs(),
        "{who} on {name}: {obj}, expected.toml {expected}"
    );
}

/// Runs the pipeline with a 180 s limit. The tests ask for proven optima, so the limit is a
/// safety net, not a budget: microlp (no cuts) proves one_relay_wall in the default formulation
/// (safe between the samples) after about 20 s in a debug build, and more when the machine is
/// loaded (`docs/measurements.md`).
fn solve(
    s: &Scenario,
    kind: BackendKind,
    formulation: FormulationOptions,
    strategy: Strategy,
) -> rccs::pipeline::PlanOutcome {
    let options = PipelineOptions {
        backend: kind,
        time_limit: Duration::from_secs(180),
        formulation,
        strategy,
        ..PipelineOptions::default()
    };
    run_pipeline(s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

#[test]
fn every_backend_gives_verified_optimal_plans_that_agree() {
    let mut optimum: BTreeMap<&str, (String, f64)> = BTreeMap::new();
    for &kind in BackendKind::ALL {
        for &(name, feasible) in SMALL {
            if skip(kind, name) {
                continue;
            }
            let s = scenario(name);
            let out = solve(&s, kind, FormulationOptions::default(), Strategy::Plain);
            if !feasible {
                assert_eq!(out.status, SolveStatus::Infeasible, "{kind} on {name}");
                assert!(out.plan.is_none());
                continue;
            }
            assert_eq!(out.status, SolveStatus::Optimal, "{kind} on {name}");
            assert!(
                out.rejected.is_none(),
                "{kind} on {name}: a plan failed verification"
            );
            let plan = out.plan.expect("optimal comes with a plan");
            let check = out.verification.expect("verified plan has a report");
            assert!(check.is_valid(), "{kind} on {name}: {check}");
            let obj = out.objective.expect("objective");
            assert_expected_optimum(kind.as_str(), name, obj);
            match optimum.get(name) {
                Some((first, o)) => assert!(
                    (obj - o).abs() <= 1e-6 * o.abs().max(1.0),
                    "{name}: {kind} found {obj}, {first} found {o}"
                ),
                None => {
                    optimum.insert(name, (kind.to_string(), obj));
                }
            }
            assert_eq!(plan.horizon, *plan.target_visits.iter().max().unwrap_or(&0));
        }
    }
}

/// The pairs `skip` leaves out of the plain solve, through the default pipeline (`probe_first`;
/// on microlp that is `staged`) with a 60 s limit: verified plans with the proven optimum of
/// `expected.toml`, also where the backend cannot prove it (microlp reports no bound), so their
/// status is `optimal` or `feasible`.
#[test]
fn skipped_pairs_plan_the_optimum_through_the_pipeline() {
    for &kind in BackendKind::ALL {
        for &(name, feasible) in SMALL {
            if !feasible || !skip(kind, name) {
                continue;
            }
            let s = scenario(name);
            // microlp reports no bound, so the pipeline always runs to this limit; it is the
            // budget of a weak backend on a loaded machine, not a claim about its speed.
            let options = PipelineOptions {
                backend: kind,
                time_limit: Duration::from_secs(60),
                ..PipelineOptions::default()
            };
            let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(
                matches!(out.status, SolveStatus::Optimal | SolveStatus::Feasible),
                "{kind} on {name}: {}",
                out.status
            );
            assert!(
                out.rejected.is_none(),
                "{kind} on {name}: a plan failed verification"
            );
            let check = out.verification.as_ref().expect("a verified plan");
            assert!(check.is_valid(), "{kind} on {name}: {check}");
            let obj = out.objective.expect("objective");
            assert_expected_optimum(&format!("{kind} (gap {:?})", out.gap), name, obj);
        }
    }
}

#[cfg(feature = "highs")]
#[test]
fn formulation_variants_keep_the_optimum() {
    let kind = BackendKind::Highs;
    let mut variants = every_dynamics_and_heading_encoding();
    variants.extend([
        FormulationOptions {
            no_facing: NoFacingEncoding::Paper,
            ..FormulationOptions::default()
        },
        FormulationOptions {
            los: LosEncoding::Faces,
            ..FormulationOptions::default()
        },
    ]);
    for name in [
        "no_relay.toml",
        "one_relay_wall.toml",
        "open_far_target.toml",
        "three_relays.toml",
    ] {
        let s = scenario(name);
        let base = solve(&s, kind, FormulationOptions::default(), Strategy::Plain);
        let reference = base.objective.expect("feasible");
        for v in &variants {
            let out = solve(&s, kind, *v, Strategy::Plain);
            assert_eq!(out.status, SolveStatus::Optimal, "{name} {v:?}");
            let obj = out.objective.expect("objective");
            // Faces LOS is more conservative: never better, equal where no corner matters.
            if v.los == LosEncoding::Faces {
                assert!(
                    obj >= reference - 1e-6 * reference.abs(),
                    "{name} {v:?}: {obj} < {reference}"
                );
            } else {
                assert!(
                    (obj - reference).abs() <= 1e-6 * reference.abs().max(1.0),
                    "{name} {v:?}: {obj} vs {reference}"
                );
            }
        }
        // The fixed chain is a restriction: never better than the free chain.
        let fixed = solve(
            &s,
            kind,
            FormulationOptions {
                chain: ChainMode::Fixed,
                ..FormulationOptions::default()
            },
            Strategy::Plain,
        );
        if let Some(o) = fixed.objective {
            assert!(
                o >= reference - 1e-6 * reference.abs(),
                "{name}: fixed chain {o} < free {reference}"
            );
        }
    }
}

/// Every heading encoding (wrap, adjacency, flow) × dynamics encoding (big_m, hull), the other
/// options at their defaults, plus flow + hull with the reach bounds (valid bounds, so the same
/// optimum and every plan a feasible start).
fn every_dynamics_and_heading_encoding() -> Vec<FormulationOptions> {
    let mut out = Vec::new();
    for heading in [
        HeadingEncoding::Wrap,
        HeadingEncoding::Adjacency,
        HeadingEncoding::Flow,
    ] {
        for dynamics in DynamicsEncoding::ALL {
            out.push(FormulationOptions {
                heading,
                dynamics,
                ..FormulationOptions::default()
            });
        }
    }
    out.push(FormulationOptions {
        heading: HeadingEncoding::Flow,
        dynamics: DynamicsEncoding::Hull,
        reach_bounds: true,
        ..FormulationOptions::default()
    });
    out
}

/// The optimal plan of every heading × dynamics encoding, decoded and encoded again in every
/// encoding, is a feasible MIP start of each (the IR checker accepts the vector, the model's
/// objective is the plan's) and decodes back to the same plan; every encoding's optimum is
/// expected.toml's.
#[cfg(feature = "highs")]
#[test]
fn every_encoding_encodes_every_encodings_optimal_plan() {
    use rccs::formulation::formulate;
    use rccs::ir::check::{check_solution, Tolerances};

    let encodings = every_dynamics_and_heading_encoding();
    for name in [
        "no_relay.toml",
        "one_relay_wall.toml",
        "open_far_target.toml",
        "three_relays.toml",
    ] {
        let s = scenario(name);
        let formulations: Vec<_> = encodings
            .iter()
            .map(|o| formulate(&s, o).expect("formulate"))
            .collect();
        for solved_with in &encodings {
            let out = solve(&s, BackendKind::Highs, *solved_with, Strategy::Plain);
            assert_eq!(out.status, SolveStatus::Optimal, "{name} {solved_with:?}");
            let plan = out.plan.expect("a verified plan");
            assert_expected_optimum(&format!("{solved_with:?}"), name, plan.objective);
            for f in &formulations {
                let who = format!("{name}: the plan of {solved_with:?} in {:?}", f.options);
                let x = f.encode(&plan).unwrap_or_else(|e| panic!("{who}: {e}"));
                let tol = Tolerances::default();
                let check = check_solution(&f.model, &x, &tol);
                assert!(check.is_feasible(&tol), "{who}: {check}");
                assert!(
                    (check.objective - plan.objective).abs() <= 1e-9 * plan.objective,
                    "{who}: {} vs {}",
                    check.objective,
                    plan.objective
                );
                let back = f.decode(&s, &x);
                assert_eq!(back.links, plan.links, "{who}");
                assert_eq!(back.target_visits, plan.target_visits, "{who}");
                assert!((back.objective - plan.objective).abs() <= 1e-9, "{who}");
            }
        }
    }
}

#[cfg(feature = "highs")]
#[test]
fn staged_pipelines_plan_verify_and_match_plain() {
    let kind = BackendKind::Highs;
    for name in ["one_relay_wall.toml", "three_relays.toml"] {
        let s = scenario(name);
        let plain = solve(&s, kind, FormulationOptions::default(), Strategy::Plain);
        for (strategy, phases) in [
            (Strategy::Staged, &["fixed-chain", "full"][..]),
            (
                Strategy::FeasibilityFirst,
                &["feasibility", "fixed-chain", "full"][..],
            ),
            // The full model finds a plan within the probe and runs on to its optimum.
            (Strategy::ProbeFirst, &["probe"][..]),
        ] {
            let staged = solve(&s, kind, FormulationOptions::default(), strategy);
            check_staged(name, &plain, &staged, strategy, phases);
        }
        // A fixed-chain request is its own restriction: feasibility version, then the model.
        let fixed = FormulationOptions {
            chain: ChainMode::Fixed,
            ..FormulationOptions::default()
        };
        let plain_fixed = solve(&s, kind, fixed, Strategy::Plain);
        let first = solve(&s, kind, fixed, Strategy::FeasibilityFirst);
        check_staged(
            name,
            &plain_fixed,
            &first,
            Strategy::FeasibilityFirst,
            &["feasibility", "full"],
        );
    }
}

/// A staged outcome: optimal, verified, the expected phases, the plain optimum, mission objectives
/// only, a consistent trace.
fn check_staged(
    name: &str,
    plain: &rccs::pipeline::PlanOutcome,
    staged: &rccs::pipeline::PlanOutcome,
    strategy: Strategy,
    phases: &[&str],
) {
    {
        assert_eq!(staged.status, SolveStatus::Optimal, "{name} {strategy}");
        assert!(staged.verification.as_ref().is_some_and(|v| v.is_valid()));
        let names: Vec<&str> = staged.phases.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, phases, "{name} {strategy}");
        let (a, b) = (plain.objective.unwrap(), staged.objective.unwrap());
        assert!(
            (a - b).abs() <= 1e-6 * a.abs().max(1.0),
            "{name}: plain {a}, {strategy} {b}"
        );
        assert!(!staged.incumbents.is_empty());
        // Every recorded incumbent is a mission objective (N steps plus effort, so at least 1):
        // the feasibility phase's solver objective (0) never leaks into records or reports.
        for inc in &staged.incumbents {
            assert!(inc.objective >= 1.0, "{name} {strategy}: {inc:?}");
        }
        for phase in &staged.phases {
            if let Some(o) = phase.report.objective {
                assert!(
                    o >= 1.0,
                    "{name} {strategy}: phase {} objective {o}",
                    phase.name
                );
            }
        }
        // The first verified plan comes no later than the end of the first phase that had one.
        let first_end = staged
            .phases
            .iter()
            .find(|p| p.verified == Some(true))
            .map(|p| p.start_s + p.report.time_s)
            .expect("a phase with a verified plan");
        let first = staged.time_to_first_s.expect("time to first plan");
        assert!(
            first <= first_end + 1e-6,
            "{name} {strategy}: {first} > {first_end}"
        );
        // The trace's incumbent at time t is one some phase had found by t (never a later one).
        for point in &staged.trace {
            if let Some(value) = point.incumbent {
                assert!(
                    staged
                        .incumbents
                        .iter()
                        .any(|i| i.time_s <= point.time_s + 1e-9 && i.objective <= value + 1e-9),
                    "{name}: trace point {point:?} is better than every incumbent found by then"
                );
            }
        }
    }
}

/// A probe stopped without a plan hands over to feasibility_first's phases, which reach the same
/// verified optimum; the probe's bound, valid for the full model, never loosens the reported one.
#[cfg(feature = "highs")]
#[test]
fn probe_without_a_plan_hands_over_to_the_restricted_phases() {
    let kind = BackendKind::Highs;
    let s = scenario("three_relays.toml");
    let plain = solve(&s, kind, FormulationOptions::default(), Strategy::Plain);
    let options = PipelineOptions {
        backend: kind,
        time_limit: Duration::from_secs(60),
        strategy: Strategy::ProbeFirst,
        // Give up at the first poll: no backend finds this model's first plan that soon.
        probe_share: 1e-9,
        probe_at_least: Duration::ZERO,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).expect("probe pipeline");
    check_staged(
        "three_relays.toml",
        &plain,
        &out,
        Strategy::ProbeFirst,
        &["probe", "feasibility", "fixed-chain", "full"],
    );
    let probe = &out.phases[0].report;
    assert_eq!(probe.status, SolveStatus::NoSolution, "{probe:?}");
    assert_eq!(out.phases[0].verified, None);
    if let (Some(pb), Some(b)) = (probe.bound, out.bound) {
        assert!(b >= pb, "reported bound {b} looser than the probe's {pb}");
    }
}

/// one_relay_wall and CBC's plain solve of it, the reference of the CBC pipeline tests.
#[cfg(feature = "cbc")]
fn cbc_plain_one_relay_wall() -> (Scenario, rccs::pipeline::PlanOutcome) {
    let s = scenario("one_relay_wall.toml");
    let plain = solve(
        &s,
        BackendKind::Cbc,
        FormulationOptions::default(),
        Strategy::Plain,
    );
    (s, plain)
}

/// The probe needs a backend that can be stopped while it solves, and the feasibility phase one
/// that a zero objective helps: CBC is neither, so probe_first is staged there, with plain's
/// verified optimum.
#[cfg(feature = "cbc")]
#[test]
fn cbc_probe_first_runs_the_staged_phases() {
    let (s, plain) = cbc_plain_one_relay_wall();
    let out = solve(
        &s,
        BackendKind::Cbc,
        FormulationOptions::default(),
        Strategy::ProbeFirst,
    );
    check_staged(
        "one_relay_wall.toml",
        &plain,
        &out,
        Strategy::ProbeFirst,
        &["fixed-chain", "full"],
    );
}

/// With HiGHS as the first-plan backend, CBC (which gets no feasibility phase of its own: a zero
/// objective does not speed it up) starts from HiGHS's zero-objective plan: the feasibility phase
/// runs on HiGHS, every later phase on CBC, and the optimum is the plain solve's.
#[cfg(all(feature = "cbc", feature = "highs"))]
#[test]
fn cbc_starts_from_the_first_plan_backends_plan() {
    let (s, plain) = cbc_plain_one_relay_wall();
    let options = PipelineOptions {
        backend: BackendKind::Cbc,
        first_plan_backend: Some(BackendKind::Highs),
        time_limit: Duration::from_secs(180),
        strategy: Strategy::FeasibilityFirst,
        ..PipelineOptions::default()
    };
    let out = run_pipeline(&s, &options, &mut ()).unwrap_or_else(|e| panic!("{}: {e}", s.name));
    check_staged(
        "one_relay_wall.toml",
        &plain,
        &out,
        Strategy::FeasibilityFirst,
        &["feasibility", "fixed-chain", "full"],
    );
    let backends: Vec<&str> = out
        .phases
        .iter()
        .map(|p| p.report.backend.as_str())
        .collect();
    assert_eq!(backends, ["highs", "cbc", "cbc"]);
    assert!(out.phases[0].verified == Some(true), "{:?}", out.phases[0]);
    assert!(
        out.phases[1].mip_start,
        "the fixed-chain phase starts from HiGHS's plan"
    );
    assert_eq!(out.backend, "cbc");
    let settings = rccs::pipeline::PlanSettings::new(&s.name, &options);
    assert_eq!(settings.first_plan_backend.as_deref(), Some("highs"));
}

/// A backend whose first solve (the probe) reports nothing and returns only once it is asked to
/// stop, and which hands every later solve to `inner`. With a zero give-up time the probe then
/// gives up at its first poll whatever the real backend could have found, so the hand-over to the
/// restricted phases is tested without relying on a backend being slow.
struct BlindProbe {
    inner: Box<dyn Backend + Send + Sync>,
    calls: Cell<usize>,
}

impl Backend for BlindProbe {
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn solver_version(&self) -> Option<String> {
        self.inner.solver_version()
    }
    fn honours_stop_requests(&self) -> bool {
        true
    }
    fn zero_objective_speeds_feasibility(&self) -> bool {
        self.inner.zero_objective_speeds_feasibility()
    }
    fn run(
        &self,
        model: &MilpModel,
        options: &SolveOptions,
        recorder: &mut ProgressRecorder<'_>,
    ) -> Result<RawOutcome, BackendError> {
        let call = self.calls.get();
        self.calls.set(call + 1);
        if call > 0 {
            return self.inner.run(model, options, recorder);
        }
        while !recorder.should_stop() {
            std::thread::sleep(Duration::from_millis(1));
        }
        Ok(RawOutcome {
            status: SolveStatus::NoSolution,
            x: None,
            objective: None,
            bound: None,
            nodes: None,
        })
    }
}

/// On every backend, a probe that has no plan by its give-up time hands over to the restricted
/// phases the backend runs (feasibility where a zero objective helps it, then fixed-chain) and the
/// full model, which reach the verified optimum of `expected.toml`.
#[test]
fn a_probe_without_a_plan_hands_over_on_every_backend() {
    let name = "no_relay.toml";
    let s = scenario(name);
    for &kind in BackendKind::ALL {
        let options = PipelineOptions {
            backend: kind,
            time_limit: Duration::from_secs(60),
            strategy: Strategy::ProbeFirst,
            probe_share: 1e-9,
            probe_at_least: Duration::ZERO,
            ..PipelineOptions::default()
        };
        let backend = BlindProbe {
            inner: kind.backend(),
            calls: Cell::new(0),
        };
        let plan = PhasePlan::new(&options, BackendTraits::of(&backend));
        let planned = plan.names();
        assert_eq!(planned.first(), Some(&"probe"), "{kind}");
        assert_eq!(planned.last(), Some(&"full"), "{kind}");
        assert!(planned.contains(&"fixed-chain"), "{kind}: {planned:?}");
        let out = run_phase_plan(&s, &options, &plan, &backend, &mut ())
            .unwrap_or_else(|e| panic!("{kind}: {e}"));
        let names: Vec<&str> = out.phases.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, planned, "{kind}");
        let probe = &out.phases[0];
        assert_eq!(probe.report.status, SolveStatus::NoSolution, "{kind}");
        assert_eq!(probe.verified, None, "{kind}");
        assert!(!probe.mip_start);
        assert!(
            out.incumbents.iter().all(|i| i.phase != "probe"),
            "{kind}: {:?}",
            out.incumbents
        );
        // The full phase starts from the restricted phases' plan.
        assert!(out.phases.last().is_some_and(|p| p.mip_start), "{kind}");
        assert_eq!(out.status, SolveStatus::Optimal, "{kind}");
        assert!(out.rejected.is_none(), "{kind}");
        assert!(out.verification.as_ref().is_some_and(|v| v.is_valid()));
        assert_expected_optimum(kind.as_str(), name, out.objective.expect("objective"));
    }
}

/// On bnb, `probe_first` plans the probe and, should it give up, the fixed-chain and full phases:
/// bnb can be stopped while it solves (its root work, probing, cuts and dive included, polls the
/// stop request), and a zero objective does not help it find plans, so there is no feasibility
/// phase. The hand-over itself is `a_probe_without_a_plan_hands_over_on_every_backend`.
#[cfg(feature = "bnb")]
#[test]
fn bnb_probe_first_plans_the_probe_then_the_staged_phases() {
    let backend = BackendKind::Bnb.backend();
    let traits = BackendTraits::of(backend.as_ref());
    assert_eq!(
        traits,
        BackendTraits {
            honours_stop_requests: true,
            zero_objective_speeds_feasibility: false,
        }
    );
    let options = PipelineOptions {
        backend: BackendKind::Bnb,
        strategy: Strategy::ProbeFirst,
        ..PipelineOptions::default()
    };
    assert_eq!(
        PhasePlan::new(&options, traits).names(),
        ["probe", "fixed-chain", "full"]
    );
}

#[cfg(feature = "highs")]
#[test]
fn fixed_chain_portfolio_keeps_the_optimum() {
    // Two seeds side by side in the fixed-chain phase: same verified optimum as one solve.
    let s = scenario("one_relay_wall.toml");
    let options = PipelineOptions {
        backend: BackendKind::Highs,
        time_limit: Duration::from_secs(60),
        strategy: Strategy::Staged,
        restricted_portfolio: 2,
        ..PipelineOptions::default()
    };
    let two = run_pipeline(&s, &options, &mut ()).expect("portfolio pipeline");
    let one = solve(
        &s,
        BackendKind::Highs,
        FormulationOptions::default(),
        Strategy::Staged,
    );
    assert_eq!(two.status, SolveStatus::Optimal);
    assert!(two.verification.as_ref().is_some_and(|v| v.is_valid()));
    assert_eq!(two.phases[0].name, "fixed-chain");
    assert_eq!(two.phases[0].verified, Some(true));
    let (a, b) = (one.objective.expect("one"), two.objective.expect("two"));
    assert!(
        (a - b).abs() <= 1e-6 * a.abs().max(1.0),
        "one seed {a}, two seeds {b}"
    );
    let zero = PipelineOptions {
        restricted_portfolio: 0,
        ..options
    };
    assert!(matches!(
        run_pipeline(&s, &zero, &mut ()),
        Err(rccs::pipeline::PipelineError::Options(_))
    ));
}

/// bnb proves one_relay_wall's optimum with the plain solve, deterministically: one worker and a
/// node limit (the 600 s time limit is only a safety net), so the same tree is searched on every
/// machine, and its bound and gap are checked. The tree of the paper's sample-only formulation
/// (incumbents from the root pump, root RINS, restarts with objective-cutoff probing, the tree's
/// RINS; proven after 20 nodes) is described in `docs/measurements.md`; the default formulation,
/// safe between the samples, needs 216 nodes. Before root probing, cuts and restarts the bound
/// stalled 2.7e-6 below the optimum after thousands of nodes. The plan is decoded and verified
/// here as the pipeline does.
#[cfg(feature = "bnb")]
#[test]
fn bnb_proves_the_one_relay_wall_optimum_within_a_node_limit() {
    bnb_proves_one_relay_wall(FormulationOptions::default(), 1000);
}

/// The same with the adjacency heading encoding, whose tree sat on a dual-degenerate LP plateau
/// 2.7e-6 below the optimum until the restart check counted the binaries that probing against the
/// objective cutoff fixes (after two restarts the optimum is proven at 42 nodes;
/// `docs/measurements.md`). The optimum is the default formulation's.
#[cfg(feature = "bnb")]
#[test]
fn bnb_proves_the_one_relay_wall_optimum_with_adjacency_headings_within_a_node_limit() {
    let options = FormulationOptions {
        heading: HeadingEncoding::Adjacency,
        ..FormulationOptions::default()
    };
    bnb_proves_one_relay_wall(options, 1000);
}

/// Solves one_relay_wall with bnb, one worker and `node_limit`, and checks the proof, the plan and
/// the bound against expected.toml's optimum.
#[cfg(feature = "bnb")]
fn bnb_proves_one_relay_wall(formulation: FormulationOptions, node_limit: u64) {
    use rccs::backends::bnb::{BnbBackend, BnbSettings};
    use rccs::backends::{relative_gap, Backend, SolveOptions};
    use rccs::formulation::formulate;
    use rccs::verify::{verify_plan, VerifyOptions};

    let name = "one_relay_wall.toml";
    let s = scenario(name);
    let f = formulate(&s, &formulation).expect("one_relay_wall formulates");
    let backend = BnbBackend::new(BnbSettings {
        node_limit: Some(node_limit),
        threads: Some(1),
        ..BnbSettings::default()
    });
    let options = SolveOptions {
        time_limit: Some(Duration::from_secs(600)),
        ..SolveOptions::default()
    };
    let report = backend
        .solve(&f.model, &options, &mut ())
        .expect("bnb solves");
    assert_eq!(report.status, SolveStatus::Optimal);
    assert!(
        report.nodes.is_some_and(|n| n < node_limit),
        "proven before the node limit: {:?} nodes",
        report.nodes
    );
    // `optimal` with fewer nodes than the limit: the proof, neither the node limit nor the
    // safety-net time limit, ended the run.
    let x = report.x.as_deref().expect("a solution");
    let plan = f.decode(&s, x);
    let check = verify_plan(&s, &plan, &VerifyOptions::default());
    assert!(check.is_valid(), "{check}");
    let obj = report.objective.expect("objective");
    assert_expected_optimum("bnb", name, obj);
    let expected = expected_optimum(name).expect("expected.toml records the optimum");
    let bound = report.bound.expect("bnb reports its bound");
    assert!(bound <= obj, "bound {bound} above objective {obj}");
    // Valid: no plan is better than the proven optimum, up to the verifier's tolerance.
    assert!(
        bound <= expected * (1.0 + 1e-9),
        "bound {bound} above the optimum {expected}"
    );
    let gap = report.gap.expect("gap");
    let convention = relative_gap(Some(obj), Some(bound)).expect("finite");
    assert!(
        (gap - convention).abs() <= 1e-12,
        "gap {gap}, |obj - bound| / |obj| = {convention}"
    );
}
