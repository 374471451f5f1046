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
    // The directory that holds results.json does as well as the file.
    let from_dir = dir.join("from-dir");
    let o = bench(&["report", s(&out), "--out", s(&from_dir)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    for f in ["summary.md", "results.csv", "results.json"] {
        let a = std::fs::read_to_string(out.join(f)).expect(f);
        let b = std::fs::read_to_string(from_dir.join(f)).expect(f);
        assert!(a == b, "{f} differs after `rccs-bench report DIR`");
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

/// Three runs: no_relay (quick), the paper mission's plain full model on HiGHS (no plan for
/// minutes; 20 s limit), open_far_target (quick).
#[cfg(feature = "highs")]
fn three_run_experiment(dir: &Path, description: &str) -> PathBuf {
    let no_relay = root().join("scenarios/no_relay.toml");
    let paper = root().join("scenarios/paper_4x3.toml");
    let far = root().join("scenarios/open_far_target.toml");
    let group = |scenario: &Path, backends: &str, limit: u32| {
        format!(
            "[[runs]]\nscenarios = [{:?}]\nbackends = [{backends}]\nvariants = [\"plain\"]\ntime_limit_s = {limit}\n",
            s(scenario)
        )
    };
    let toml = format!(
        "name = \"three\"\ndescription = \"{description}\"\nrepetitions = 1\n{}{}{}",
        group(&no_relay, "\"highs\"", 30),
        group(&paper, "\"highs\"", 20),
        group(&far, "\"highs\"", 30)
    );
    let path = dir.join(format!("three-{description}.toml"));
    std::fs::write(&path, toml).expect("write the experiment");
    path
}

/// SIGINT during the second run: it is cut (kept with stop reason `interrupted`), the third is not
/// run, the command exits 130; `--resume` keeps the first and runs the other two; a changed
/// experiment is refused.
#[cfg(feature = "highs")]
#[test]
fn an_interrupted_experiment_keeps_its_runs_and_resumes() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    let dir = scratch("interrupt");
    let experiment = three_run_experiment(&dir, "first");
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_rccs-bench"))
        .args([
            "run",
            s(&experiment),
            "--out",
            s(&out),
            "--progress-interval",
            "1",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rccs-bench runs");
    let stdout = BufReader::new(child.stdout.take().expect("stdout"));
    let mut seen = Vec::new();
    let mut lines = stdout.lines();
    // The run-start line of the second run comes once the first has finished.
    loop {
        let line = lines
            .next()
            .unwrap_or_else(|| panic!("no [2/3] start line; stdout:\n{}", seen.join("\n")))
            .expect("a line");
        let found = line.starts_with("[2/3]") && line.contains("started");
        seen.push(line);
        if found {
            break;
        }
    }
    let pid = i32::try_from(child.id()).expect("pid");
    // SAFETY: kill on our own child with a valid signal.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0);
    seen.extend(lines.map_while(Result::ok));
    let status = child.wait().expect("wait");
    let all = seen.join("\n");
    assert_eq!(status.code(), Some(130), "stdout:\n{all}");
    assert!(all.contains("stopping… (Ctrl-C again to abort)"), "{all}");
    let read = |p: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).expect("results.json")).expect("JSON")
    };
    let results = read(&out.join("results.json"));
    let runs = results["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 2, "the finished run and the cut one");
    assert!(runs[0]["outcome"]["stop_reason"].is_null());
    assert_eq!(runs[0]["outcome"]["verified"], true);
    assert_eq!(runs[1]["outcome"]["stop_reason"], "interrupted");
    assert_eq!(results["not_run"], serde_json::json!([2]));
    let summary = std::fs::read_to_string(out.join("summary.md")).expect("summary.md");
    assert!(summary.contains("**Interrupted:**"), "{summary}");
    let first_time = runs[0]["outcome"]["time_s"].clone();

    // A changed experiment is not resumed.
    let changed = three_run_experiment(&dir, "second");
    let o = bench(&["run", s(&changed), "--out", s(&out), "--quiet", "--resume"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("without --resume"),
        "{}",
        text(&o.stderr)
    );

    let o = bench(&[
        "run",
        s(&experiment),
        "--out",
        s(&out),
        "--quiet",
        "--resume",
    ]);
    assert!(
        o.status.success(),
        "{}\n{}",
        text(&o.stdout),
        text(&o.stderr)
    );
    assert!(
        text(&o.stdout).contains("1 of 3 runs are kept"),
        "{}",
        text(&o.stdout)
    );
    let results = read(&out.join("results.json"));
    let runs = results["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 3);
    assert_eq!(results["not_run"], serde_json::json!([]));
    assert_eq!(
        runs[0]["outcome"]["time_s"], first_time,
        "the first run was kept"
    );
    assert!(
        runs[1]["outcome"]["stop_reason"].is_null(),
        "the cut run ran again"
    );
    assert_eq!(runs[2]["outcome"]["verified"], true);
    assert!(out.join("plans/run-0.json").is_file() && out.join("plans/run-2.json").is_file());
    assert!(!out.join("results.partial.json").exists());
}

#[test]
fn resume_needs_results_to_continue() {
    let dir = scratch("resume-nothing");
    let experiment = one_run_experiment(&dir);
    let o = bench(&[
        "run",
        s(&experiment),
        "--out",
        s(&dir.join("out")),
        "--resume",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("nothing to resume"),
        "{}",
        text(&o.stderr)
    );
}

/// Output into a pipe whose reader has gone (`rccs-bench list … | head`) stops the command quietly
/// with SIGPIPE's status 141, not with a panic report.
#[test]
fn a_closed_stdout_stops_quietly() {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    let experiment = root().join("benches/experiments/scaling.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_rccs-bench"))
        .args(["list", s(&experiment)])
        .stdout(writer)
        .stderr(std::process::Stdio::piped())
        .output()
        .expect("the rccs-bench binary runs");
    let err = text(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(141), "{err}");
}
