//! The scenario folder as a test suite: every good file validates and matches `expected.toml`;
//! every file of `scenarios/invalid/` fails with the message fragment (and line) it announces.
//!
//! Each invalid file starts with two header lines:
//!
//! ```text
//! # expect: <fragment that must appear in the error's Display>
//! # line: <1-based line the error must point at> | none
//! ```
//!
//! A new bad file is a new test case; all failures are reported at once.

use std::fs;
use std::path::{Path, PathBuf};

use rccs_model::plan::Plan;
use rccs_model::scenario::{Scenario, ScenarioError, PAPER_4X3_TOML};
use rccs_model::verify::{verify_plan, VerifyOptions};

fn scenarios_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

/// The `*.toml` files directly in `dir`, sorted by name.
fn toml_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn good_files() -> Vec<PathBuf> {
    toml_files(&scenarios_dir())
        .into_iter()
        .filter(|p| file_name(p) != "expected.toml")
        .collect()
}

fn expected() -> toml::Table {
    let path = scenarios_dir().join("expected.toml");
    let text = fs::read_to_string(&path).expect("scenarios/expected.toml");
    toml::from_str(&text).expect("expected.toml is TOML")
}

#[test]
fn every_good_scenario_validates() {
    let files = good_files();
    assert!(
        files.len() >= 6,
        "expected at least 6 good scenarios, found {files:?}"
    );
    let mut failures = Vec::new();
    for path in &files {
        if let Err(e) = Scenario::from_file(path) {
            failures.push(format!("{}: {e}", file_name(path)));
        }
    }
    assert!(
        failures.is_empty(),
        "good scenarios rejected:\n{}",
        failures.join("\n")
    );
}

#[test]
fn expected_list_matches_the_folder() {
    let table = expected();
    let mut listed: Vec<String> = table.keys().cloned().collect();
    listed.sort();
    let mut present: Vec<String> = good_files().iter().map(|p| file_name(p)).collect();
    present.sort();
    assert_eq!(
        listed, present,
        "expected.toml must list exactly the good scenario files"
    );

    let mut failures = Vec::new();
    for (name, entry) in &table {
        let Some(entry) = entry.as_table() else {
            failures.push(format!("{name}: not a table"));
            continue;
        };
        for key in entry.keys() {
            if !["valid", "feasible", "basis", "optimal_objective"].contains(&key.as_str()) {
                failures.push(format!("{name}: unknown key `{key}`"));
            }
        }
        if entry.get("valid").and_then(|v| v.as_bool()) != Some(true) {
            failures.push(format!("{name}: `valid` must be true"));
        }
        let Some(feasible) = entry.get("feasible").and_then(|v| v.as_bool()) else {
            failures.push(format!("{name}: `feasible` must be a boolean"));
            continue;
        };
        if let Some(v) = entry.get("optimal_objective") {
            // N ≥ 1 step plus a non-negative effort; only a feasible scenario has an optimum.
            match v.as_float() {
                Some(o) if o.is_finite() && o >= 1.0 && feasible => {}
                _ => failures.push(format!(
                    "{name}: `optimal_objective` must be a number >= 1 of a feasible scenario, got {v}"
                )),
            }
        }
        let basis = entry.get("basis").and_then(|v| v.as_str()).unwrap_or("");
        match (feasible, basis) {
            (true, "witness" | "paper") => {}
            (true, "plan") => {
                // The claimed proof: a plan file the verifier accepts, continuous checks included.
                let stem = name.trim_end_matches(".toml");
                let plan_path = scenarios_dir()
                    .join("plans")
                    .join(format!("{stem}.plan.json"));
                let s = Scenario::from_file(scenarios_dir().join(name));
                let plan = Plan::from_file(&plan_path);
                match (s, plan) {
                    (Ok(s), Ok(plan)) => {
                        let r = verify_plan(&s, &plan, &VerifyOptions::default());
                        if !r.is_valid() {
                            failures.push(format!(
                                "{name}: its plan {} is invalid: {r}",
                                plan_path.display()
                            ));
                        }
                        if let Some(o) = entry.get("optimal_objective").and_then(|v| v.as_float()) {
                            if (r.recomputed_objective - o).abs() > 1e-6 * o.abs() {
                                failures.push(format!(
                                    "{name}: its plan has objective {}, expected.toml says {o}",
                                    r.recomputed_objective
                                ));
                            }
                        }
                    }
                    (Err(e), _) => failures.push(format!("{name}: {e}")),
                    (_, Err(e)) => failures.push(format!("{name}: {e}")),
                }
            }
            (false, "distance") => {
                // The claimed proof: some target is farther from the leader's start than the
                // leader can travel in max_horizon steps.
                let s = match Scenario::from_file(scenarios_dir().join(name)) {
                    Ok(s) => s,
                    Err(e) => {
                        failures.push(format!("{name}: {e}"));
                        continue;
                    }
                };
                let start = s.agents[s.leader_index()].position;
                let reach = s.params.max_horizon as f64 * s.max_step_displacement();
                let farthest = s
                    .targets
                    .iter()
                    .map(|t| t.distance(start))
                    .fold(0.0, f64::max);
                if farthest <= reach {
                    failures.push(format!(
                        "{name}: claimed unreachable, but the farthest target is {farthest} m away and the leader can travel {reach} m"
                    ));
                }
            }
            other => failures.push(format!("{name}: unsupported feasible/basis {other:?}")),
        }
    }
    assert!(
        failures.is_empty(),
        "expected.toml:\n{}",
        failures.join("\n")
    );
}

#[test]
fn paper_file_is_the_design_example() {
    let path = scenarios_dir().join("paper_4x3.toml");
    let text = fs::read_to_string(&path).expect("paper_4x3.toml");
    assert_eq!(
        text, PAPER_4X3_TOML,
        "paper_4x3.toml must be PAPER_4X3_TOML, the format's reference example"
    );
    let s = Scenario::from_file(&path).expect("paper scenario validates");
    assert_eq!(s, Scenario::paper_4x3());
    assert_eq!(s.name, "paper-4x3");
    assert_eq!(s.n_agents(), 4);
    assert_eq!(s.obstacles.len(), 2);
    assert_eq!(s.targets.len(), 2);
}

/// The `# expect:` fragment and the `# line:` expectation of an invalid file.
fn header(text: &str) -> Result<(String, Option<usize>), String> {
    let mut lines = text.lines();
    let expect = lines
        .next()
        .and_then(|l| l.strip_prefix("# expect: "))
        .map(str::trim)
        .filter(|f| !f.is_empty())
        .ok_or("first line must be `# expect: <fragment>`")?;
    let line = lines
        .next()
        .and_then(|l| l.strip_prefix("# line: "))
        .map(str::trim)
        .ok_or("second line must be `# line: <n>` or `# line: none`")?;
    let line = match line {
        "none" => None,
        n => Some(
            n.parse::<usize>()
                .map_err(|_| format!("bad `# line:` value {n:?}"))?,
        ),
    };
    Ok((expect.to_string(), line))
}

#[test]
fn every_invalid_scenario_fails_with_its_message() {
    let dir = scenarios_dir().join("invalid");
    let files = toml_files(&dir);
    assert!(
        files.len() >= 20,
        "scenarios/invalid must hold at least 20 files, found {}",
        files.len()
    );
    let mut failures = Vec::new();
    for path in &files {
        let name = file_name(path);
        let text = match fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => {
                failures.push(format!("{name}: unreadable: {e}"));
                continue;
            }
        };
        let (fragment, line) = match header(&text) {
            Ok(h) => h,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        let origin = path.display().to_string();
        match Scenario::from_file(path) {
            Ok(_) => failures.push(format!(
                "{name}: accepted, expected an error containing {fragment:?}"
            )),
            Err(e) => {
                let shown = e.to_string();
                // Visible with `--nocapture`: the whole catalogue of messages.
                eprintln!("{shown}");
                if !shown.contains(&fragment) {
                    failures.push(format!("{name}: message {shown:?} lacks {fragment:?}"));
                }
                if !shown.starts_with(&origin) {
                    failures.push(format!(
                        "{name}: message {shown:?} does not start with the origin"
                    ));
                }
                if matches!(e, ScenarioError::Io { .. }) {
                    failures.push(format!("{name}: I/O error {shown}"));
                }
                if e.line() != line {
                    failures.push(format!(
                        "{name}: error points at line {:?}, expected {line:?} ({shown})",
                        e.line()
                    ));
                }
                if let Some(l) = line {
                    if !shown.starts_with(&format!("{origin}:{l}:")) {
                        failures.push(format!("{name}: line {l} not shown in {shown:?}"));
                    }
                }
                if shown.contains('\n') {
                    failures.push(format!("{name}: message spans several lines: {shown:?}"));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} invalid scenarios misbehave:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

#[test]
fn missing_file_is_an_io_error() {
    let err = Scenario::from_file(scenarios_dir().join("does_not_exist.toml")).unwrap_err();
    assert!(matches!(err, ScenarioError::Io { .. }), "{err}");
    assert!(err.to_string().contains("does_not_exist.toml"));
}
