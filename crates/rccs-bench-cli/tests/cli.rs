//! The `rccs-bench` binary end to end: `list` validates without solving, `run` writes every output
//! of a one-run experiment, `report` re-renders them byte for byte and refuses a results.json of
//! another schema version, and a bad experiment exits non-zero naming the field.
//!
//! The library's own test (`crates/rccs-bench/tests/quick.rs`) checks the contents of the outputs;
//! this one checks the command line around them.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("bench-cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn bench(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs-bench"))
        .args(args)
        .output()
        .expect("the rccs-bench binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A one-run experiment: no_relay, the default backend, plain.
fn one_run_experiment(dir: &Path) -> PathBuf {
    let scenario = root().join("scenarios/no_relay.toml");
    let path = dir.join("one.toml");
    let toml = format!(
        "name = \"one\"\nrepetitions = 1\n[[runs]]\nscenarios = [{:?}]\nbackends = [\"all\"]\nvariants = [\"plain\"]\ntime_limit_s = 30\n",
        s(&scenario)
    );
    std::fs::write(&path, toml).expect("write the experiment");
    path
}

#[test]
fn list_validates_without_solving() {
    let quick = root().join("benches/experiments/quick.toml");
    let o = bench(&["list", s(&quick)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("no-relay"), "{out}");
    assert!(out.contains("runs; time limits sum to"), "{out}");
}

#[test]
fn run_then_report_rewrites_the_same_outputs() {
    let dir = scratch("run");
    let experiment = one_run_experiment(&dir);
    let out = dir.join("out");
    let o = bench(&["run", s(&experiment), "--out", s(&out), "--quiet"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("wrote"), "{}", text(&o.stdout));
    for f in ["results.json", "results.csv", "summary.md"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    // The checkpoint is gone once the outputs are written.
    assert!(!out.join("results.partial.json").exists());
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("results.json")).expect("results.json"),
    )
    .expect("results.json is JSON");
    assert_eq!(json["schema_version"], 2);
    let runs = json["runs"].as_array().expect("runs");
    assert!(!runs.is_empty());
    for r in runs {
        assert_eq!(r["settings"]["scenario"], "no-relay");
        assert_eq!(r["outcome"]["verified"], true, "{r}");
        assert!(r["plan_file"].is_string());
    }

    let again = dir.join("again");
    let o = bench(&["report", s(&out.join("results.json")), "--out", s(&again)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for f in ["summary.md", "results.csv", "results.json"] {
        let a = std::fs::read_to_string(out.join(f)).expect(f);
        let b = std::fs::read_to_string(again.join(f)).expect(f);
        assert!(a == b, "{f} differs after `rccs-bench report`");
    }
    for r in runs {
        let file = r["plan_file"].as_str().expect("plan file");
        assert!(again.join(file).is_file(), "{file} not re-written");
    }
}

#[test]
fn report_refuses_another_schema_version() {
    let dir = scratch("old-schema");
    let old = dir.join("results.json");
    std::fs::write(&old, r#"{"schema_version": 1, "runs": []}"#).expect("write");
    let o = bench(&["report", s(&old)]);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains("schema_version 1"), "{err}");
    assert!(err.contains("results.json"), "{err}");
}

#[test]
fn a_bad_experiment_names_the_field() {
    let dir = scratch("bad");
    let path = dir.join("bad.toml");
    std::fs::write(
        &path,
        "name = \"bad\"\n[[runs]]\nscenarios = []\nbackends = [\"all\"]\ntime_limit_s = 5\n",
    )
    .expect("write");
    let o = bench(&["list", s(&path)]);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains("runs[0].scenarios"), "{err}");
}
