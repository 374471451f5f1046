//! End-to-end test of the runner: the quick experiment (two small scenarios, every compiled-in
//! backend, plain, staged, feasibility_first and probe_first, 10 s limits) through the executor and every output file.
//!
//! Checks correctness only (never wall time): the JSON against the in-memory records, the CSV
//! against the JSON, every plan recorded as verified against the independent verifier (what
//! `rccs verify` runs), the SVGs parse as XML and hold one series per backend.

use rccs::backends::BackendKind;
use rccs::plan::Plan;
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use rccs_bench::output::csv::{header, parse_csv, row, GAP_TIMES_S};
use rccs_bench::output::{self, ChartKind};
use rccs_bench::{
    Executor, Experiment, Observe, ObserverMode, Results, RunProgress, RunRecord, RunSpec,
};
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// Counts observer calls.
#[derive(Default)]
struct Counts {
    init: usize,
    starts: usize,
    progress: usize,
    ends: usize,
    finals: usize,
}

struct Counter(Arc<Mutex<Counts>>);

impl Observe for Counter {
    fn observe_init(&mut self, _plan: &rccs_bench::ExperimentPlan) {
        self.0.lock().unwrap().init += 1;
    }
    fn observe_run_start(&mut self, _run: &RunSpec, _total: usize) {
        self.0.lock().unwrap().starts += 1;
    }
    fn observe_progress(&mut self, _run: &RunSpec, _p: &RunProgress) {
        self.0.lock().unwrap().progress += 1;
    }
    fn observe_run_end(&mut self, _run: &RunSpec, _r: &RunRecord) {
        self.0.lock().unwrap().ends += 1;
    }
    fn observe_final(&mut self, _r: &Results) {
        self.0.lock().unwrap().finals += 1;
    }
}

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn series_backends(doc: &roxmltree::Document<'_>, kind: &str) -> Vec<String> {
    let mut ids = BTreeSet::new();
    let mut backends = BTreeSet::new();
    for n in doc.descendants().filter(|n| n.is_element()) {
        let class = n.attribute("class").unwrap_or("");
        let classes: Vec<&str> = class.split_whitespace().collect();
        if classes.contains(&"series") && classes.contains(&kind) {
            let id = n.attribute("id").expect("series have ids");
            assert!(ids.insert(id.to_string()), "duplicate id {id}");
            backends.insert(
                n.attribute("data-backend")
                    .expect("data-backend")
                    .to_string(),
            );
        }
    }
    backends.into_iter().collect()
}

fn opt_cell<T: ToString>(v: Option<T>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// Pipeline variants in quick.toml: plain, staged, feasibility_first, probe_first.
const VARIANTS: usize = 4;

#[test]
fn quick_experiment_writes_consistent_outputs() {
    let plan = Experiment::load(rccs_bench::QUICK_EXPERIMENT).expect("quick.toml is valid");
    let n_backends = BackendKind::ALL.len();
    assert_eq!(plan.scenarios.len(), 2);
    assert_eq!(
        plan.runs.len(),
        2 * n_backends * VARIANTS,
        "2 scenarios × backends × variants"
    );
    assert!(plan.runs.iter().all(|r| r.time_limit_s <= 10.0));
    let scenarios: Vec<(String, Scenario)> = plan
        .scenarios
        .iter()
        .map(|l| (l.scenario.name.clone(), l.scenario.clone()))
        .collect();

    let counts = Arc::new(Mutex::new(Counts::default()));
    let mut results = Executor::new(plan.clone())
        .add_observer(Counter(Arc::clone(&counts)), ObserverMode::Always)
        .add_observer((), ObserverMode::Never)
        .run();
    {
        let c = counts.lock().unwrap();
        assert_eq!((c.init, c.finals), (1, 1));
        assert_eq!(c.starts, plan.runs.len());
        assert_eq!(c.ends, plan.runs.len());
        assert!(c.progress > 0, "solver events reach the observers");
    }
    assert_eq!(results.runs.len(), plan.runs.len());
    for r in &results.runs {
        assert!(r.error.is_none(), "run {} failed: {:?}", r.id, r.error);
        let time_s = r.time_s().expect("a run without an error has an outcome");
        assert!(
            !r.rejected_plan(),
            "run {}: a plan failed verification",
            r.id
        );
        // Both small scenarios are feasible (hand-built witnesses exist): a run without a verified
        // plan may only be one stopped by its 10 s limit (microlp, a simplex without cuts, can be
        // that slow on a loaded machine), never an infeasibility claim or an error.
        if !r.verified() {
            assert!(
                matches!(
                    r.status(),
                    Some(rccs::backends::SolveStatus::NoSolution)
                        | Some(rccs::backends::SolveStatus::Feasible)
                ),
                "run {} ({} {:?}) has no verified plan and status {:?}",
                r.id,
                r.backend(),
                r.variant(),
                r.status()
            );
            assert!(
                time_s >= 0.5 * r.time_limit_s(),
                "run {}: no plan, yet stopped early",
                r.id
            );
            assert!(
                r.plan_file.is_none(),
                "run {}: a plan file without a verified plan",
                r.id
            );
            continue;
        }
        assert!(r.objective().is_some() && !r.trace().is_empty() && !r.phases().is_empty());
        let ttf = r
            .time_to_first_verified_s()
            .expect("verified ⇒ time to first plan");
        assert!(ttf <= time_s + 1e-9);
    }

    // The consistency checks below must see verified plans of both scenarios.
    for (name, _) in &scenarios {
        assert!(
            results
                .runs
                .iter()
                .any(|r| r.scenario() == name && r.verified()),
            "no backend planned {name}"
        );
    }

    let dir = out_dir("quick");
    let written = output::write_outputs(&mut results, &dir).expect("outputs written");
    for f in output::TOP_FILES {
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    for f in &written.files {
        assert!(f.is_file(), "{} missing", f.display());
    }

    // The records against the solver reports of their phases.
    for r in &results.runs {
        let full = r.phases().last().expect("a full phase");
        assert!(
            rccs::pipeline::is_full_model_phase(&full.name),
            "run {}: last phase {}",
            r.id,
            full.name
        );
        // The tightest bound of the phases that solved the full model (probe and full).
        let tightest = r
            .phases()
            .iter()
            .filter(|p| rccs::pipeline::is_full_model_phase(&p.name))
            .filter_map(|p| p.report.bound)
            .reduce(f64::max);
        assert_eq!(r.bound(), tightest, "run {}: bound of the full model", r.id);
        assert_eq!(
            r.nodes(),
            r.phases()
                .iter()
                .map(|p| p.report.nodes)
                .sum::<Option<u64>>(),
            "run {}: nodes over the phases",
            r.id
        );
        assert_eq!(
            r.gap(),
            rccs::backends::relative_gap(r.objective(), r.bound())
        );
        let status = r.status().expect("no error");
        if status == rccs::backends::SolveStatus::Optimal {
            assert_eq!(full.report.status, status);
        }
        let time_s = r.time_s().expect("an outcome");
        for p in r.phases() {
            assert!(p.report.x.is_none(), "solution vectors are dropped");
            assert!(p.start_s + p.report.time_s <= time_s + 1e-6);
        }
        if !r.verified() {
            continue;
        }
        let first_incumbent = r
            .time_to_first_incumbent_s()
            .expect("verified ⇒ an incumbent");
        let first_report = r
            .phases()
            .iter()
            .filter_map(|p| p.report.time_to_first_s.map(|t| p.start_s + t))
            .fold(f64::INFINITY, f64::min);
        assert!(first_incumbent <= first_report + 1e-6, "run {}", r.id);
        assert!(r.trace().len() > 1);
    }

    // JSON against the in-memory records.
    let json = std::fs::read_to_string(dir.join("results.json")).unwrap();
    let back = Results::from_json(&json).expect("results.json parses");
    assert_eq!(
        back.runs, results.runs,
        "results.json holds exactly the records"
    );
    assert_eq!(back.experiment, results.experiment);
    assert_eq!(back.environment, results.environment);
    assert!(back.environment.solvers.len() == n_backends);
    assert!(!back.environment.build.crates.is_empty());

    // CSV against the JSON: one row per run, every cell as the JSON record gives it.
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let rows = parse_csv(&csv);
    assert_eq!(rows.len(), back.runs.len() + 1, "header + one row per run");
    assert_eq!(rows[0], header());
    let col = |name: &str| rows[0].iter().position(|h| h == name).expect(name);
    for (cells, r) in rows[1..].iter().zip(&back.runs) {
        assert_eq!(cells, &row(r));
        assert_eq!(cells[col("id")], r.id.to_string());
        assert_eq!(cells[col("backend")], r.backend());
        assert_eq!(
            cells[col("status")],
            opt_cell(r.status().map(|s| s.as_str()))
        );
        assert_eq!(cells[col("verified")], r.verified().to_string());
        let parse = |name: &str| -> Option<f64> {
            let c = &cells[col(name)];
            (!c.is_empty()).then(|| c.parse::<f64>().expect(name))
        };
        assert_eq!(parse("objective"), r.objective());
        assert_eq!(parse("bound"), r.bound());
        assert_eq!(parse("gap"), r.gap());
        assert_eq!(parse("time_s"), r.time_s());
        assert_eq!(
            parse("time_to_first_verified_s"),
            r.time_to_first_verified_s()
        );
        assert_eq!(parse("nodes"), r.nodes().map(|n| n as f64));
        for t in GAP_TIMES_S {
            assert_eq!(parse(&format!("gap_at_{t}s")), r.gap_at(t).value());
            if t > r.time_limit_s() {
                assert!(cells[col(&format!("gap_at_{t}s"))].is_empty());
            }
        }
        assert_eq!(
            cells[col("plan_file")],
            r.plan_file.clone().unwrap_or_default()
        );
    }

    // Every plan recorded as verified passes the verifier again, read back from its file.
    for r in back.runs.iter().filter(|r| r.verified()) {
        let file = r
            .plan_file
            .as_ref()
            .expect("verified runs have a plan file");
        let plan = Plan::from_file(dir.join(file)).expect("plan file parses");
        let scenario = &scenarios
            .iter()
            .find(|(n, _)| *n == r.scenario())
            .unwrap()
            .1;
        let report = verify_plan(scenario, &plan, &VerifyOptions::default());
        assert!(report.is_valid(), "run {}: {report}", r.id);
        let objective = r.objective().unwrap();
        assert!((plan.objective - objective).abs() <= 1e-9 * objective.abs().max(1.0));
    }

    // Charts: valid XML, one series per backend.
    let (mut traces, mut gaps, mut bars) = (0, 0, 0);
    let with_incumbent = |scenario: &str| -> BTreeSet<String> {
        back.runs
            .iter()
            .filter(|r| r.scenario() == scenario && r.trace().iter().any(|p| p.incumbent.is_some()))
            .map(|r| r.backend().to_string())
            .collect()
    };
    let mut traced: BTreeSet<String> = BTreeSet::new();
    for c in &written.charts {
        let text = std::fs::read_to_string(dir.join(&c.path)).unwrap();
        let doc = roxmltree::Document::parse(&text)
            .unwrap_or_else(|e| panic!("{} is not XML: {e}", c.path));
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        match c.kind {
            ChartKind::Trace => {
                traces += 1;
                // One series per backend that has an incumbent to draw (a backend stopped by the
                // limit without any, e.g. microlp in 10 s, has none); the chart lists exactly those.
                let found = series_backends(&doc, "incumbent");
                let mut listed = c.backends.clone();
                listed.sort();
                assert_eq!(found, listed, "{}", c.path);
                assert!(!found.is_empty(), "{}", c.path);
                assert!(
                    found
                        .iter()
                        .all(|b| with_incumbent(&c.scenario).contains(b)),
                    "{}",
                    c.path
                );
                traced.extend(found);
            }
            ChartKind::Gap => {
                gaps += 1;
                // Backends without a bound have no gap; those that report one have a series.
                let with_bound: BTreeSet<String> = back
                    .runs
                    .iter()
                    .filter(|r| {
                        r.scenario() == c.scenario && r.trace().iter().any(|p| p.bound.is_some())
                    })
                    .map(|r| r.backend().to_string())
                    .collect();
                let found = series_backends(&doc, "gap");
                assert!(found.iter().all(|b| with_bound.contains(b)), "{}", c.path);
                let mut listed = c.backends.clone();
                listed.sort();
                assert_eq!(found, listed, "{}", c.path);
            }
            ChartKind::TimeToFirstPlan => {
                bars += 1;
                // One bar series per backend with a verified plan of the scenario.
                let planned: BTreeSet<String> = back
                    .runs
                    .iter()
                    .filter(|r| r.scenario() == c.scenario && r.verified())
                    .map(|r| r.backend().to_string())
                    .collect();
                assert_eq!(
                    series_backends(&doc, "time-to-first-plan"),
                    planned.into_iter().collect::<Vec<_>>(),
                    "{}",
                    c.path
                );
            }
            ChartKind::Scaling => {
                panic!("{}: the quick experiment has no generated missions", c.path)
            }
        }
    }
    assert_eq!(traces, 2 * VARIANTS, "per scenario and variant");
    // Every backend that found an incumbent anywhere has a trace series somewhere.
    let any_incumbent: BTreeSet<String> = back
        .runs
        .iter()
        .filter(|r| r.trace().iter().any(|p| p.incumbent.is_some()))
        .map(|r| r.backend().to_string())
        .collect();
    assert_eq!(traced, any_incumbent);
    assert_eq!(gaps, 2 * VARIANTS);
    assert_eq!(bars, 2);

    // The summary: machine and date at the top, one section per scenario, every cell a row.
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("**Machine:**") && md.contains("**Date:**"));
    for (name, _) in &scenarios {
        assert!(md.contains(&format!("## {name} (")), "section for {name}");
    }
    let table_rows = md
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| backend"))
        .count();
    assert_eq!(
        table_rows,
        2 * VARIANTS * n_backends,
        "one row per scenario × variant × backend"
    );

    // `rccs-bench report` (read_results, then write_outputs) re-renders the same outputs from
    // results.json and the plans it lists.
    let again = out_dir("quick-report");
    let mut reread = output::read_results(&dir.join("results.json")).expect("results read back");
    output::write_outputs(&mut reread, &again).expect("outputs re-written");
    for f in ["summary.md", "results.csv", "results.json"] {
        let a = std::fs::read_to_string(dir.join(f)).unwrap();
        let b = std::fs::read_to_string(again.join(f)).unwrap();
        assert!(a == b, "{f} differs after `rccs-bench report`");
    }
    for r in back.runs.iter().filter(|r| r.verified()) {
        let file = r.plan_file.as_ref().expect("plan file");
        assert!(again.join(file).is_file(), "{file} not re-written");
    }
}

#[test]
fn shipped_experiments_are_valid() {
    for path in [rccs_bench::QUICK_EXPERIMENT, rccs_bench::DEFAULT_EXPERIMENT] {
        // Both resolve in every build: quick.toml uses "all", default.toml skips missing backends.
        let plan = Experiment::load(path).unwrap_or_else(|e| panic!("{e}"));
        assert!(!plan.runs.is_empty());
        assert!(plan.runs.iter().all(|r| r.backend_kind().is_some()));
    }
    let default = Experiment::load(rccs_bench::DEFAULT_EXPERIMENT).unwrap();
    assert!(default
        .scenarios
        .iter()
        .any(|s| s.scenario.name == "paper-4x3"));
    assert_eq!(default.experiment.repetitions, 3);
}
