//! Generated missions as experiment cases, shards and their merge, on the quick scaling
//! experiment (`benches/experiments/scaling-quick.toml`: one scenario file and four tiny generated
//! missions, HiGHS `plain`).
//!
//! The merge of shards 1/2 and 2/2 must list the same runs as one unsharded run of the
//! experiment: ids, specs, statuses, verified or not, and the same objective where both runs
//! proved optimality (times differ from run to run and are not compared). Merge refusals (a
//! missing shard, a shard twice, another experiment) name what is wrong.

use rccs_bench::experiment::RefusedPoints;
use rccs_bench::output::{self, scaling, ChartKind};
use rccs_bench::shard::{merge, MergeError, Part, Shard, ShardManifest};
use rccs_bench::{Executor, Experiment, ExperimentPlan, Results};
use std::path::{Path, PathBuf};

const SCALING_QUICK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../benches/experiments/scaling-quick.toml"
);

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("shards-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn load() -> ExperimentPlan {
    Experiment::load(SCALING_QUICK).expect("the quick scaling experiment is valid")
}

/// Runs `plan` and writes its outputs (and the manifest of `shard`) into `dir`.
fn run_into(plan: ExperimentPlan, dir: &Path, shard: Option<(Shard, usize)>) -> Results {
    let manifest = shard.map(|(s, total)| ShardManifest::new(s, &plan, total));
    let mut results = Executor::new(plan).run();
    output::write_outputs(&mut results, dir).expect("outputs written");
    if let Some(m) = manifest {
        m.write(dir).expect("manifest written");
    }
    results
}

#[test]
#[cfg_attr(
    not(feature = "highs"),
    ignore = "the experiments name the highs backend"
)]
fn generated_groups_expand_into_runs() {
    let plan = load();
    let names: Vec<&str> = plan.runs.iter().map(|r| r.scenario.as_str()).collect();
    assert_eq!(
        names,
        [
            "no-relay",
            "gen-r0-t1-o0-4x3-s1",
            "gen-r0-t1-o1-4x3-s1",
            "gen-r1-t1-o0-4.75x3.5-s1",
            "gen-r1-t1-o1-4.75x3.5-s1"
        ],
        "{names:?}"
    );
    // The generated groups are numbered after the [[runs]] groups.
    assert_eq!(plan.runs[0].group, 0);
    assert!(plan.runs[1..].iter().all(|r| r.group == 1));
    assert!(plan.refused_points.is_empty());
    let gen = &plan.scenarios[1].scenario;
    assert_eq!(gen.n_agents(), 2);
    assert_eq!(gen.obstacles.len(), 0);
    assert_eq!(plan.scenarios[4].scenario.obstacles.len(), 1);
    // The same file expands into the same missions (the generator is deterministic).
    let again = load();
    for (a, b) in plan.scenarios.iter().zip(&again.scenarios) {
        assert_eq!(a.scenario, b.scenario);
    }
}

#[test]
#[cfg_attr(
    not(feature = "highs"),
    ignore = "the experiments name the highs backend"
)]
fn refused_points_are_skipped_or_named() {
    let base = r#"
name = "g"
repetitions = 1
[[generated]]
relays = [0]
targets = [1, 5]
max_horizon = [3]
seeds = [1]
backends = ["highs"]
time_limit_s = 5
"#;
    let dir = PathBuf::from(".");
    // Every point refused: the group is refused, naming it.
    let e = Experiment::from_toml_str(base, "g.toml").expect("parses");
    assert_eq!(e.generated[0].refused, RefusedPoints::Skip);
    let err = e.resolve(&dir, "g.toml").expect_err("every point refused");
    assert_eq!(err.field(), Some("generated[0]"), "{err}");
    // Skipped points are listed with their command line.
    let text = base.replace("max_horizon = [3]", "max_horizon = [3, 14]");
    let plan = Experiment::from_toml_str(&text, "g.toml")
        .expect("parses")
        .resolve(&dir, "g.toml")
        .expect("the N̄ = 14 points generate");
    assert_eq!(plan.refused_points.len(), 2, "{:?}", plan.refused_points);
    assert!(plan.refused_points[0].starts_with("rccs generate --relays 0 --targets 1"));
    assert!(plan.refused_points[0].contains("--max-horizon 3"));
    assert_eq!(plan.runs.len(), 2);
    // refused = "error": the first refusal names the argument's field.
    let text = base.replace("seeds = [1]", "seeds = [1]\nrefused = \"error\"");
    let err = Experiment::from_toml_str(&text, "g.toml")
        .expect("parses")
        .resolve(&dir, "g.toml")
        .expect_err("refused");
    assert_eq!(err.field(), Some("generated[0].max_horizon"), "{err}");
    assert!(err.to_string().contains("--max-horizon 3"), "{err}");
    // Empty lists and unknown strategies name their field.
    let err = Experiment::from_toml_str(&base.replace("seeds = [1]", "seeds = []"), "g.toml")
        .expect("parses")
        .resolve(&dir, "g.toml")
        .expect_err("no seeds");
    assert_eq!(err.field(), Some("generated[0].seeds"), "{err}");
    let err = Experiment::from_toml_str(
        &base.replace(
            "time_limit_s = 5",
            "time_limit_s = 5\nvariants = [\"greedy\"]",
        ),
        "g.toml",
    )
    .expect_err("unknown strategy");
    assert!(err.to_string().contains("generated[0].variants"), "{err}");
}

#[test]
#[cfg_attr(
    not(feature = "highs"),
    ignore = "the experiments name the highs backend"
)]
fn sharded_then_merged_equals_one_run() {
    let whole_dir = out_dir("whole");
    let whole = run_into(load(), &whole_dir, None);
    let total = whole.runs.len();
    assert_eq!(total, 5);
    let mut dirs = Vec::new();
    for k in 1..=2 {
        let s = Shard { index: k, count: 2 };
        let plan = load().shard(s);
        assert!(plan.runs.iter().all(|r| s.contains(r.id)));
        let dir = out_dir(&format!("shard-{k}"));
        run_into(plan, &dir, Some((s, total)));
        dirs.push(dir);
    }
    let parts: Vec<Part> = dirs.iter().map(|d| Part::read(d).expect("reads")).collect();
    assert_eq!(parts[0].results.runs.len(), 3);
    assert_eq!(parts[1].results.runs.len(), 2);
    let mut merged = merge(parts).expect("merges");
    let merged_dir = out_dir("merged");
    let written = output::write_outputs(&mut merged, &merged_dir).expect("written");

    // The merged results.json read back equals the unsharded run on everything but times.
    let back = output::read_results(&merged_dir.join("results.json")).expect("reads back");
    assert_eq!(back.experiment, whole.experiment);
    assert_eq!(back.runs.len(), whole.runs.len());
    for (m, w) in back.runs.iter().zip(&whole.runs) {
        assert_eq!(m.id, w.id);
        assert_eq!(m.group, w.group);
        assert_eq!(m.repetition, w.repetition);
        assert_eq!(m.scenario_file, w.scenario_file);
        assert_eq!(m.settings, w.settings, "run {}", m.id);
        assert_eq!(m.error, w.error, "run {}", m.id);
        assert_eq!(m.status(), w.status(), "run {}", m.id);
        assert_eq!(m.verified(), w.verified(), "run {}", m.id);
        assert_eq!(m.plan_file, w.plan_file, "run {}", m.id);
        assert_eq!(m.model(), w.model(), "run {}", m.id);
        if m.status() == Some(rccs::backends::SolveStatus::Optimal)
            && w.status() == Some(rccs::backends::SolveStatus::Optimal)
        {
            let (a, b) = (
                m.objective().expect("optimal"),
                w.objective().expect("optimal"),
            );
            assert!(
                (a - b).abs() <= 1e-6 * a.abs().max(1.0),
                "run {}: {a} vs {b}",
                m.id
            );
        }
    }
    assert!(
        back.experiment_origin.contains("shard 1/2"),
        "{}",
        back.experiment_origin
    );
    // Every run of these tiny missions proves its optimum with a verified plan; the plans are
    // merged too.
    assert!(whole
        .runs
        .iter()
        .all(|r| r.verified() && r.status() == Some(rccs::backends::SolveStatus::Optimal)));
    assert_eq!(back.plans.iter().flatten().count(), total);
    // The scaling chart and section exist in both, with one point per run.
    let chart = written
        .charts
        .iter()
        .find(|c| c.kind == ChartKind::Scaling)
        .expect("a scaling chart");
    roxmltree::Document::parse(&chart.svg).expect("the chart is SVG");
    let series = scaling::scaling_series(&back);
    assert_eq!(series.len(), 1);
    assert_eq!(series[0].label, "highs/plain");
    assert_eq!(series[0].points.len(), total);
    let summary = std::fs::read_to_string(merged_dir.join("summary.md")).expect("summary");
    assert!(summary.contains("## Scaling over generated missions"));
    assert!(
        summary.contains(&format!("| highs/plain | {total} | {total} |")),
        "{summary}"
    );
    assert!(whole_dir.join(&chart.path).is_file());
    // results.csv carries the model size and the objective by 10 s and 60 s of every run.
    let csv = std::fs::read_to_string(merged_dir.join("results.csv")).expect("results.csv");
    let rows = output::csv::parse_csv(&csv);
    let col = |name: &str| rows[0].iter().position(|h| h == name).expect(name);
    for (cells, r) in rows[1..].iter().zip(&back.runs) {
        let model = r.model().expect("a model");
        assert_eq!(cells[col("binaries")], model.binaries.to_string());
        assert_eq!(cells[col("rows")], model.rows.to_string());
        assert_eq!(cells[col("nonzeros")], model.nonzeros.to_string());
        let by_10 = rccs_bench::record::state_at(r.trace(), 10.0).0;
        assert_eq!(
            cells[col("objective_at_10s")],
            by_10.map(|v| v.to_string()).unwrap_or_default()
        );
        // Every run ends with its proven optimum before its 60 s limit, so the figure at 60 s is
        // the run's objective.
        let by_60 = rccs_bench::record::state_at(r.trace(), 60.0).0;
        assert_eq!(
            cells[col("objective_at_60s")],
            by_60.map(|v| v.to_string()).unwrap_or_default()
        );
        assert_eq!(by_60, r.objective(), "run {}", r.id);
        // Beyond the run's 60 s limit: no figure.
        assert!(cells[col("objective_at_120s")].is_empty());
    }

    // Refusals: a shard missing, given twice, or of another experiment.
    let one = || Part::read(&dirs[0]).expect("reads");
    let err = merge(vec![one()]).expect_err("shard 2/2 missing");
    assert!(
        matches!(err, MergeError::Shards(_)) && err.to_string().contains("2/2 missing"),
        "{err}"
    );
    let err = merge(vec![one(), one()]).expect_err("twice");
    assert!(
        err.to_string().contains("given twice") || err.to_string().contains("in both"),
        "{err}"
    );
    let mut other = Part::read(&dirs[1]).expect("reads");
    other.results.experiment.name = "another".into();
    let err = merge(vec![one(), other]).expect_err("another experiment");
    assert!(matches!(err, MergeError::OtherExperiment { .. }), "{err}");
    let mut cut = Part::read(&dirs[1]).expect("reads");
    cut.results.not_run = vec![3];
    let err = merge(vec![one(), cut]).expect_err("an interrupted shard");
    assert!(
        err.to_string().contains("interrupted") && err.to_string().contains("--resume"),
        "{err}"
    );
    let err = merge(vec![one(), Part::read(&whole_dir).expect("reads")]).expect_err("not a shard");
    assert!(err.to_string().contains("not a shard"), "{err}");
}
