//! End-to-end tests of `rccs simulate` (and `rccs plan --simulate`, `rccs verify --sample-only`): the files it writes, the summary, and bad input exiting 2 with the flag or field named.
//!
//! The plan simulated here is the first showcase plan of the paper mission (a fixture of
//! rccs-model's tests): it passes every check at the sample instants, and its relays drive
//! through each other between steps 4 and 5.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

const SCENARIO: &str = "scenarios/paper_4x3.toml";
const PLAN: &str = "crates/rccs-model/tests/data/paper_4x3_sample_only_plan.json";

fn rccs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the rccs binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("sim-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

fn expect_code(o: &Output, expected: i32, what: &str) {
    assert_eq!(
        o.status.code(),
        Some(expected),
        "{what}\n--- stdout\n{}\n--- stderr\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
}

fn count_class(path: &Path, class: &str) -> usize {
    let text = std::fs::read_to_string(path).expect("SVG file");
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .count()
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).expect("JSON file");
    serde_json::from_str(&text).expect("JSON")
}

#[test]
fn simulate_writes_the_report_and_the_figures() {
    let out = scratch("files");
    let o = rccs(&["simulate", SCENARIO, PLAN, "--out", s(&out)]);
    expect_code(&o, 0, "simulate of the showcase plan");
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(text.contains("max tracking error"), "{text}");
    assert!(text.contains("paper, Gazebo: 0.078 m"), "{text}");
    assert!(text.contains("collisions 1"), "{text}");
    for f in ["sim.json", "sim.md", "tracking.svg", "chain.svg"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(!out.join("error_histogram.svg").exists());
    let r = read_json(&out.join("sim.json"));
    assert_eq!(r["scenario"], "paper-4x3");
    assert_eq!(r["paper_max_tracking_error_m"], 0.078);
    assert_eq!(r["options"]["kp"], 6.5);
    let first = &r["first"];
    let e = first["max_error_m"].as_f64().expect("max error");
    assert!(e > 0.0 && e < 0.2, "{e}");
    assert_eq!(first["robots"].as_array().expect("robots").len(), 4);
    // relays[0] and relays[1] drive through each other (issue 20).
    let c = &first["collisions"][0];
    assert_eq!(
        (c["agent"].as_u64(), c["contact"]["other"].as_u64()),
        (Some(1), Some(2))
    );
    assert_eq!(
        first["chain"]["at_kt_plus_dt"]
            .as_array()
            .expect("chain")
            .len(),
        9
    );
    assert!(!first["rotations"].as_array().expect("rotations").is_empty());
    assert!(r.get("monte_carlo").is_none());
    let md = std::fs::read_to_string(out.join("sim.md")).expect("sim.md");
    assert!(md.contains("# Simulation of paper-4x3"), "{md}");
    assert!(md.contains("0.078 m") && md.contains("## Chain"), "{md}");
    assert_eq!(count_class(&out.join("tracking.svg"), "sim-path"), 4);
    assert_eq!(count_class(&out.join("tracking.svg"), "planned-path"), 4);
    assert_eq!(
        count_class(&out.join("tracking.svg"), "collision-marker"),
        1
    );
    let links = first["trace"]["links"].as_array().expect("links").len();
    assert_eq!(count_class(&out.join("chain.svg"), "link-row"), links);
    assert_eq!(count_class(&out.join("chain.svg"), "chain-row"), 1);
    // Every kT from 0 to (N̄ + 1)T = 36 s.
    assert_eq!(count_class(&out.join("chain.svg"), "sample-instant"), 10);
}

#[test]
fn monte_carlo_runs_add_the_histogram_and_are_reproducible() {
    let out = scratch("mc");
    let args = |dir: &Path| {
        vec![
            "simulate".to_string(),
            SCENARIO.to_string(),
            PLAN.to_string(),
            "--runs".to_string(),
            "4".to_string(),
            "--noise".to_string(),
            "0.01,0.05".to_string(),
            "--seed".to_string(),
            "3".to_string(),
            "--dt".to_string(),
            "0.01".to_string(),
            "--out".to_string(),
            s(dir).to_string(),
        ]
    };
    let a: Vec<String> = args(&out);
    let o = rccs(&a.iter().map(String::as_str).collect::<Vec<_>>());
    expect_code(&o, 0, "Monte-Carlo simulate");
    assert!(out.join("error_histogram.svg").is_file());
    count_class(&out.join("error_histogram.svg"), "none");
    let r = read_json(&out.join("sim.json"));
    assert_eq!(r["monte_carlo"]["runs"].as_array().expect("runs").len(), 4);
    assert_eq!(r["options"]["dt"], 0.01);
    let again = scratch("mc-again");
    let b: Vec<String> = args(&again);
    let o = rccs(&b.iter().map(String::as_str).collect::<Vec<_>>());
    expect_code(&o, 0, "the same again");
    assert_eq!(
        std::fs::read_to_string(out.join("sim.json")).expect("first"),
        std::fs::read_to_string(again.join("sim.json")).expect("second")
    );
}

#[test]
fn bad_simulation_input_exits_2_naming_the_field() {
    let out = scratch("bad");
    for (extra, needle) in [
        (vec!["--kp", "-1"], "--kp"),
        (vec!["--kp", "0"], "--kp"),
        (vec!["--dt", "0"], "--dt"),
        (vec!["--dt", "-0.005"], "--dt"),
        (vec!["--runs", "0"], "--runs"),
        (vec!["--noise", "-0.1"], "--noise"),
        (vec!["--max-turn-rate", "nan"], "--max-turn-rate"),
    ] {
        let mut args = vec!["simulate", SCENARIO, PLAN, "--out", s(&out)];
        args.extend(&extra);
        let o = rccs(&args);
        expect_code(&o, 2, &format!("{extra:?}"));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{extra:?}: {err}");
    }
    // A plan of another scenario.
    let o = rccs(&[
        "simulate",
        "scenarios/no_relay.toml",
        PLAN,
        "--out",
        s(&out),
    ]);
    expect_code(&o, 2, "plan of another scenario");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("scenario") && err.contains("paper-4x3") && err.contains("no-relay"),
        "{err}"
    );
    // A missing plan file.
    let o = rccs(&["simulate", SCENARIO, "no/such/plan.json", "--out", s(&out)]);
    expect_code(&o, 2, "missing plan");
    // Nothing was written by the failed runs.
    assert!(!out.join("sim.json").exists());
}

#[test]
fn verify_sample_only_accepts_what_the_continuous_checks_reject() {
    let o = rccs(&["verify", SCENARIO, PLAN]);
    expect_code(&o, 3, "verify with the continuous checks");
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        text.contains("[swept_robot_collision(other 2)] agent 1 step 4"),
        "{text}"
    );
    let o = rccs(&["verify", SCENARIO, PLAN, "--sample-only"]);
    expect_code(&o, 0, "verify at the sample instants only");
    assert!(String::from_utf8_lossy(&o.stdout).contains("plan valid"));
}

// HiGHS only: the test plans no_relay with the default backend.
#[cfg(feature = "highs")]
#[test]
fn plan_simulate_simulates_the_plan_it_made() {
    let out = scratch("plan");
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--quiet",
        "--simulate",
    ]);
    expect_code(&o, 0, "plan --simulate");
    for f in [
        "plan.json",
        "sim.json",
        "sim.md",
        "tracking.svg",
        "chain.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let r = read_json(&out.join("sim.json"));
    assert_eq!(r["scenario"], "no-relay");
    assert!(r["first"]["collisions"]
        .as_array()
        .expect("collisions")
        .is_empty());
    // A second plan without --simulate removes the stale simulation files.
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--quiet",
    ]);
    expect_code(&o, 0, "plan again");
    assert!(!out.join("sim.json").exists());
}
