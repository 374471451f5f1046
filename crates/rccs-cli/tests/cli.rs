//! End-to-end tests of the `rccs` binary: every command, every exit code, the files `plan` writes.
//!
//! Each test spawns the built binary (`CARGO_BIN_EXE_rccs`) in the repository root and works in
//! its own directory under `CARGO_TARGET_TMPDIR`. Solves use small scenarios and time limits of
//! at most 20 s.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root (scenario paths are relative to it).
fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Runs `rccs ARGS` in the repository root.
fn rccs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the rccs binary runs")
}

/// A fresh, empty directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exited with a code (not a signal)")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts the exit code, printing both streams on failure.
fn expect_code(o: &Output, expected: i32, what: &str) {
    assert_eq!(
        code(o),
        expected,
        "{what}: exit code\n--- stdout\n{}\n--- stderr\n{}",
        stdout(o),
        stderr(o)
    );
    assert!(
        !stderr(o).contains("panicked"),
        "{what}: panicked\n{}",
        stderr(o)
    );
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// Elements with `class` attribute exactly `class` in an SVG document (which must parse as XML).
/// Used by the HiGHS-only plan test.
#[cfg(feature = "highs")]
fn count_class(svg_path: &Path, class: &str) -> usize {
    let text = std::fs::read_to_string(svg_path).expect("SVG file");
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", svg_path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .count()
}

#[test]
fn help_documents_commands_and_exit_codes() {
    let o = rccs(&["--help"]);
    expect_code(&o, 0, "rccs --help");
    let out = stdout(&o);
    for word in [
        "plan",
        "verify",
        "inspect",
        "export",
        "solve-mps",
        "Exit codes",
        "0  success",
        "1  no plan",
        "2  bad input",
        "3  internal failure",
        "130 interrupted",
    ] {
        assert!(out.contains(word), "--help lacks {word:?}:\n{out}");
    }
    let o = rccs(&["plan", "--help"]);
    expect_code(&o, 0, "rccs plan --help");
    let out = stdout(&o);
    for word in [
        "--backend",
        "--time-limit",
        "--gap",
        "--threads",
        "--seed",
        "--strategy",
        "--out",
        "--quiet",
        "--los",
        "--chain",
        "--heading",
        "--no-facing",
        "--node-limit",
        "--memory-limit",
        "Exit codes",
    ] {
        assert!(out.contains(word), "plan --help lacks {word:?}:\n{out}");
    }
    expect_code(&rccs(&["--version"]), 0, "rccs --version");
}

#[test]
fn usage_errors_exit_2() {
    let wall = "scenarios/one_relay_wall.toml";
    let cases: Vec<Vec<&str>> = vec![
        vec![],
        vec!["frobnicate"],
        vec!["plan"],
        vec!["plan", wall, "--backend", "gurobi"],
        vec!["plan", wall, "--time-limit", "-1"],
        vec!["plan", wall, "--gap", "nan"],
        vec!["plan", wall, "--threads", "0"],
        vec!["plan", wall, "--strategy", "greedy"],
        vec!["plan", wall, "--restricted-share", "1.5"],
        vec!["plan", wall, "--restricted-share", "half"],
        vec!["plan", wall, "--los", "sampled:0"],
        vec!["plan", wall, "--chain", "loose"],
        vec!["plan", wall, "--solver-log", "chatty"],
        vec!["inspect", wall, "--heading", "north"],
        vec!["export", wall],
        vec!["verify", wall],
        vec!["solve-mps"],
    ];
    for args in cases {
        let o = rccs(&args);
        expect_code(&o, 2, &format!("rccs {}", args.join(" ")));
        assert!(!stderr(&o).is_empty(), "{args:?}: no message");
    }
    // Messages that name the offending option (and, for backends, what the build has).
    let named: [(&[&str], &[&str]); 5] = [
        (
            &["--probe-share", "1"],
            &["--probe-share must lie in (0, 1)"],
        ),
        (
            &["--restricted-share", "0"],
            &["--restricted-share must lie in (0, 1)"],
        ),
        (
            &["--decomposition", "loose"],
            &["--decomposition", "expected tight or requested"],
        ),
        (
            &["--backend", "gurobi"],
            &["unknown backend 'gurobi'", "this build has"],
        ),
        (
            &["--first-plan-backend", "gurobi"],
            &["--first-plan-backend", "unknown backend 'gurobi'"],
        ),
    ];
    for (flags, needles) in named {
        let args: Vec<&str> = ["plan", wall].iter().chain(flags).copied().collect();
        let o = rccs(&args);
        expect_code(&o, 2, &format!("rccs {}", args.join(" ")));
        let err = stderr(&o);
        for needle in needles {
            assert!(err.contains(needle), "{args:?}: {needle:?} not in {err}");
        }
    }
}

#[test]
fn every_invalid_scenario_exits_2_with_its_message() {
    let dir = root().join("scenarios/invalid");
    let out = scratch("invalid");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("scenarios/invalid")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() > 10, "too few invalid scenarios");
    for f in &files {
        let text = std::fs::read_to_string(f).expect("scenario text");
        let first = text.lines().next().unwrap_or_default();
        let fragment = first
            .strip_prefix("# expect:")
            .unwrap_or_else(|| panic!("{}: first line is not '# expect: ...'", f.display()))
            .trim();
        for cmd in ["plan", "inspect"] {
            let mut args = vec![cmd, s(f)];
            if cmd == "plan" {
                args.extend(["--out", s(&out), "--quiet"]);
            }
            let o = rccs(&args);
            expect_code(&o, 2, &format!("rccs {cmd} {}", f.display()));
            let err = stderr(&o);
            assert!(
                err.contains(fragment),
                "rccs {cmd} {}: message lacks {fragment:?}:\n{err}",
                f.display()
            );
            assert!(err.starts_with("error: "), "{err}");
            assert!(
                !err.contains("Error {") && !err.contains("Invalid {"),
                "{err}"
            );
        }
    }
    // Nothing was planned, so nothing was written.
    assert!(!out.join("plan.json").exists());
}

#[test]
fn unreadable_inputs_exit_2() {
    let dir = scratch("unreadable");
    let o = rccs(&["plan", "scenarios/no_such_file.toml"]);
    expect_code(&o, 2, "plan of a missing file");
    assert!(stderr(&o).contains("scenarios/no_such_file.toml"));

    let missing_plan = dir.join("missing.json");
    let o = rccs(&["verify", "scenarios/no_relay.toml", s(&missing_plan)]);
    expect_code(&o, 2, "verify of a missing plan");
    assert!(stderr(&o).contains("missing.json"));

    let bad_plan = dir.join("bad.json");
    std::fs::write(&bad_plan, "{ \"scenario\": 3 }").expect("write");
    let o = rccs(&["verify", "scenarios/no_relay.toml", s(&bad_plan)]);
    expect_code(&o, 2, "verify of a malformed plan");
    assert!(stderr(&o).contains("bad.json:1:"), "{}", stderr(&o));

    let bad_mps = dir.join("bad.mps");
    std::fs::write(&bad_mps, "NAME t\nROWS\n N obj\n Q c\nCOLUMNS\nENDATA\n").expect("write");
    let o = rccs(&["solve-mps", s(&bad_mps)]);
    expect_code(&o, 2, "solve-mps of a malformed file");
    assert!(stderr(&o).contains("bad.mps:4"), "{}", stderr(&o));

    let o = rccs(&["solve-mps", s(&dir.join("none.mps"))]);
    expect_code(&o, 2, "solve-mps of a missing file");

    let o = rccs(&[
        "export",
        "scenarios/no_relay.toml",
        "--mps",
        s(&dir.join("no/such/dir/m.mps")),
    ]);
    expect_code(&o, 2, "export into a missing directory");
}

#[test]
fn unreachable_target_exits_1_without_a_plan() {
    let out = scratch("unreachable");
    let o = rccs(&[
        "plan",
        "scenarios/unreachable_target.toml",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--quiet",
    ]);
    expect_code(&o, 1, "plan of unreachable_target");
    assert!(stdout(&o).contains("no plan"), "{}", stdout(&o));
    assert!(!out.join("plan.json").exists());
    assert!(!out.join("plan.rejected.json").exists());
    let report = read_json(&out.join("report.json"));
    assert_eq!(report["status"], "infeasible");
    assert_eq!(report["verified"], false);
    assert!(report["objective"].is_null());
    assert!(report["horizon"].is_null());
    assert!(out.join("report.md").exists());
}

/// The keys every `report.json` and `solve-mps --json` carry.
const SOLVE_KEYS: [&str; 9] = [
    "status",
    "objective",
    "bound",
    "gap",
    "nodes",
    "time_s",
    "time_to_first_s",
    "backend",
    "model",
];

// HiGHS only: the test plans one_relay_wall with the default backend under a 20 s limit, which
// of the backends only HiGHS is relied on for in a debug build on a busy machine; the pure-Rust
// builds plan no_relay in `exported_mps_solves_to_the_plan_optimum`.
#[cfg(feature = "highs")]
#[test]
fn plan_writes_every_file_and_verify_judges_it() {
    let out = scratch("wall");
    let o = rccs(&[
        "plan",
        "scenarios/one_relay_wall.toml",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--progress-interval",
        "0.1",
    ]);
    expect_code(&o, 0, "plan of one_relay_wall");
    let text = stdout(&o);
    // Not a terminal: plain progress lines, then the summary naming the figures.
    // The default strategy (probe_first) solves this small model in its first phase, the probe.
    assert!(text.contains("phase probe"), "{text}");
    assert!(text.contains("incumbent"), "{text}");
    assert!(text.contains("verified"), "{text}");
    assert!(text.contains("trajectories.svg"), "{text}");

    for f in [
        "plan.json",
        "plan.csv",
        "report.json",
        "report.md",
        "trajectories.svg",
        "snapshots.svg",
        "headings.svg",
        "trace.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(!out.join("plan.rejected.json").exists());

    let report = read_json(&out.join("report.json"));
    for key in SOLVE_KEYS.iter().chain(&[
        "horizon",
        "verified",
        "phases",
        "incumbents",
        "trace",
        "violations",
        "settings",
        "scenario_file",
        "files",
    ]) {
        assert!(report.get(*key).is_some(), "report.json lacks {key}");
    }
    let status = report["status"].as_str().expect("status");
    assert!(status == "optimal" || status == "feasible", "{status}");
    assert_eq!(report["verified"], true);
    assert_eq!(report["settings"]["scenario"], "one-relay-wall");
    assert_eq!(report["settings"]["time_limit_s"], 20.0);
    assert_eq!(report["scenario_file"], "scenarios/one_relay_wall.toml");
    for key in ["variables", "binaries", "rows", "nonzeros"] {
        assert!(
            report["model"][key].as_u64().unwrap_or(0) > 0,
            "model.{key}"
        );
    }
    let phases = report["phases"].as_array().expect("phases");
    assert!(phases
        .iter()
        .any(|p| p["name"] == "probe" || p["name"] == "full"));
    let incumbents = report["incumbents"].as_array().expect("incumbents");
    assert!(!incumbents.is_empty());
    assert!(incumbents.iter().all(|i| i["phase"].is_string()));

    let plan = read_json(&out.join("plan.json"));
    let n_agents = plan["agents"].as_array().expect("agents").len();
    let steps = plan["max_horizon"].as_u64().expect("max_horizon") as usize + 1;
    assert_eq!(n_agents, 3);
    assert_eq!(report["horizon"], plan["horizon"]);

    assert_eq!(
        count_class(&out.join("trajectories.svg"), "robot-path"),
        n_agents
    );
    assert_eq!(count_class(&out.join("snapshots.svg"), "panel"), steps);
    count_class(&out.join("headings.svg"), "none");
    count_class(&out.join("trace.svg"), "none");

    let md = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    assert!(md.contains("trace.svg"), "{md}");
    assert!(
        md.contains("| family |") && md.contains("line_of_sight"),
        "{md}"
    );
    let csv = std::fs::read_to_string(out.join("plan.csv")).expect("plan.csv");
    assert!(csv.starts_with("agent,role,step,"));

    // The written plan verifies.
    let plan_path = out.join("plan.json");
    let o = rccs(&["verify", "scenarios/one_relay_wall.toml", s(&plan_path)]);
    expect_code(&o, 0, "verify of the written plan");
    assert!(stdout(&o).contains("plan valid"), "{}", stdout(&o));

    // Tampered: a speed changed at step 1 of the leader.
    let mut speedy = plan.clone();
    let v = speedy["agents"][2]["states"][1]["speed"]
        .as_f64()
        .expect("speed");
    speedy["agents"][2]["states"][1]["speed"] = Value::from(v + 1.0);
    let p = out.join("speedy.json");
    std::fs::write(&p, serde_json::to_string(&speedy).expect("json")).expect("write");
    let o = rccs(&["verify", "scenarios/one_relay_wall.toml", s(&p)]);
    expect_code(&o, 3, "verify of a plan with a changed speed");
    let text = stdout(&o);
    assert!(
        text.contains("plan INVALID") && text.contains("[speed_bound]"),
        "{text}"
    );

    // Tampered: the leader moved into the wall at step 1.
    let mut crash = plan;
    crash["agents"][2]["states"][1]["position"] = serde_json::json!([1.15, 0.5]);
    let p = out.join("crash.json");
    std::fs::write(&p, serde_json::to_string(&crash).expect("json")).expect("write");
    let o = rccs(&["verify", "scenarios/one_relay_wall.toml", s(&p)]);
    expect_code(&o, 3, "verify of a plan through the wall");
    assert!(
        stdout(&o).contains("[obstacle_collision(obstacle 0)]"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn exported_mps_solves_to_the_plan_optimum() {
    let dir = scratch("mps");
    let out = dir.join("plan");
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--quiet",
    ]);
    expect_code(&o, 0, "plan of no_relay");
    // --quiet: the summary only.
    assert!(!stdout(&o).contains("planning"), "{}", stdout(&o));
    let report = read_json(&out.join("report.json"));
    assert_eq!(report["status"], "optimal");
    let planned = report["objective"].as_f64().expect("objective");

    let mps = dir.join("no_relay.mps");
    let o = rccs(&["export", "scenarios/no_relay.toml", "--mps", s(&mps)]);
    expect_code(&o, 0, "export of no_relay");
    assert!(stdout(&o).contains("variables"), "{}", stdout(&o));

    let o = rccs(&["solve-mps", s(&mps), "--json", "--time-limit", "20"]);
    expect_code(&o, 0, "solve-mps of the export");
    let solved: Value = serde_json::from_str(&stdout(&o)).expect("stdout is JSON only");
    for key in SOLVE_KEYS {
        assert!(solved.get(key).is_some(), "solve-mps --json lacks {key}");
    }
    assert_eq!(solved["status"], "optimal");
    let objective = solved["objective"].as_f64().expect("objective");
    assert!(
        (objective - planned).abs() <= 1e-6 * planned.abs().max(1.0),
        "plan {planned} vs MPS {objective}"
    );
    assert_eq!(report["model"]["variables"], solved["model"]["variables"]);
    assert_eq!(report["model"]["rows"], solved["model"]["rows"]);
}

#[test]
fn solve_mps_of_an_infeasible_model_exits_1() {
    let dir = scratch("mps-infeasible");
    let mps = dir.join("infeasible.mps");
    std::fs::write(
        &mps,
        "NAME infeasible\nROWS\n N obj\n G c\nCOLUMNS\n    MARKER 'MARKER' 'INTORG'\n x obj 1 c 1\n    MARKER 'MARKER' 'INTEND'\nRHS\n rhs c 5\nBOUNDS\n UP bnd x 3\nENDATA\n",
    )
    .expect("write");
    let o = rccs(&["solve-mps", s(&mps), "--json"]);
    expect_code(&o, 1, "solve-mps of an infeasible model");
    let solved: Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(solved["status"], "infeasible");
    assert!(solved["objective"].is_null());
    // A solver log would break the JSON on stdout: refused, with the reason.
    let o = rccs(&["solve-mps", s(&mps), "--json", "--solver-log", "normal"]);
    expect_code(&o, 2, "solve-mps --json --solver-log normal");
    assert!(stderr(&o).contains("cannot be combined with --solver-log"));
    // The solver's own log (HiGHS, the default backend where compiled in, prints its banner) on
    // request only.
    if cfg!(feature = "highs") {
        let o = rccs(&["solve-mps", s(&mps), "--quiet", "--solver-log", "normal"]);
        expect_code(&o, 1, "solve-mps --solver-log normal");
        assert!(stdout(&o).contains("Running HiGHS"), "{}", stdout(&o));
        let o = rccs(&["solve-mps", s(&mps), "--quiet"]);
        assert!(!stdout(&o).contains("Running HiGHS"), "{}", stdout(&o));
    }
}

#[test]
fn inspect_shows_the_chain_and_the_families() {
    let o = rccs(&["inspect", "scenarios/one_relay_wall.toml"]);
    expect_code(&o, 0, "inspect");
    let text = stdout(&o);
    for word in [
        "scenario one-relay-wall",
        "obstacles[0] box [1, 0, 1.3, 1.1]",
        "initial chain (k = 0): connected",
        "base -> relays[0]: ok",
        "relays[0] -> leader: ok",
        "dynamics",
        "line_of_sight",
        "no_facing",
        "total",
    ] {
        assert!(text.contains(word), "inspect lacks {word:?}:\n{text}");
    }

    let binaries = |args: &[&str]| -> u64 {
        let o = rccs(args);
        expect_code(&o, 0, &args.join(" "));
        let v: Value = serde_json::from_str(&stdout(&o)).expect("inspect --json is JSON");
        assert_eq!(v["initial_chain"]["connected"], true);
        assert_eq!(v["scenario"]["name"], "one-relay-wall");
        let families = v["model"]["families"].as_array().expect("families");
        assert!(families.iter().any(|f| f["family"] == "line_of_sight"));
        v["model"]["binaries"].as_u64().expect("binaries")
    };
    let default = binaries(&["inspect", "scenarios/one_relay_wall.toml", "--json"]);
    let faces = binaries(&[
        "inspect",
        "scenarios/one_relay_wall.toml",
        "--json",
        "--los",
        "faces",
    ]);
    assert!(
        faces < default,
        "faces {faces} vs separating_lines {default}"
    );
}

/// `rccs backends` lists the whole registry, compiled in or not; `--backend` of a registered backend
/// this build lacks names the missing feature.
#[test]
fn backends_lists_the_registry() {
    let o = rccs(&["backends", "--json"]);
    expect_code(&o, 0, "backends --json");
    let v: Value = serde_json::from_str(&stdout(&o)).expect("backends --json is JSON");
    let entries = v.as_array().expect("an array");
    let names: Vec<&str> = entries.iter().filter_map(|e| e["name"].as_str()).collect();
    assert_eq!(names, ["highs", "cbc", "microlp", "bnb"]);
    for e in entries {
        let name = e["name"].as_str().unwrap_or_default();
        let compiled = e["compiled"].as_bool().expect("compiled is a boolean");
        assert!(e["capabilities"]["stops_on_request"].is_boolean());
        if !compiled {
            let feature = e["feature"].as_str().unwrap_or_default();
            let o = rccs(&["solve-mps", "x.mps", "--backend", name]);
            expect_code(&o, 2, &format!("--backend {name}"));
            assert!(
                stderr(&o).contains(&format!("compiled without feature `{feature}`")),
                "{}",
                stderr(&o)
            );
        }
    }
    let o = rccs(&["backends"]);
    expect_code(&o, 0, "backends");
    assert!(
        stdout(&o).starts_with("backend  feature  compiled"),
        "{}",
        stdout(&o)
    );
}

/// A scenario's `[formulation]` table is the default of every formulation flag; a flag overrides
/// its entry only.
#[test]
fn the_scenario_formulation_is_the_default_and_flags_override_it() {
    let dir = scratch("scenario-formulation");
    let text = std::fs::read_to_string(root().join("scenarios/one_relay_wall.toml"))
        .expect("one_relay_wall.toml");
    let file = dir.join("carrying.toml");
    std::fs::write(
        &file,
        format!("{text}\n[formulation]\nlos = \"faces\"\nchain = \"fixed\"\n"),
    )
    .expect("write scenario");
    let file = file.display().to_string();
    let formulation = |extra: &[&str]| -> Value {
        let mut args = vec!["inspect", file.as_str(), "--json"];
        args.extend_from_slice(extra);
        let o = rccs(&args);
        expect_code(&o, 0, &args.join(" "));
        let v: Value = serde_json::from_str(&stdout(&o)).expect("inspect --json is JSON");
        v["formulation"].clone()
    };
    let from_file = formulation(&[]);
    assert_eq!(from_file["los"], "faces");
    assert_eq!(from_file["chain"], "fixed");
    assert_eq!(from_file["heading"], "wrap");
    let overridden = formulation(&["--chain", "free", "--heading", "adjacency"]);
    assert_eq!(overridden["los"], "faces");
    assert_eq!(overridden["chain"], "free");
    assert_eq!(overridden["heading"], "adjacency");
    // The text form says which formulation it used.
    let o = rccs(&["inspect", file.as_str()]);
    expect_code(&o, 0, "inspect carrying.toml");
    assert!(
        stdout(&o).contains("los faces, chain fixed, heading wrap, no-facing compact"),
        "{}",
        stdout(&o)
    );
}

/// A scenario with no valid plan, whose targets the unsafe `sampled:1` line-of-sight encoding
/// seems to reach through a thin wall: the solver's plan fails verification.
const THIN_WALL: &str = r#"
name = "thin-wall"
[region]
min = [0.0, 0.0]
max = [3.0, 2.0]
[params]
max_horizon = 3
[base]
position = [0.3, 1.0]
heading_deg = 0.0
rotates = false
[leader]
position = [1.0, 1.1]
heading_deg = 0.0
[[obstacles]]
box = [1.6, 0.0, 1.65, 0.9]
[[targets]]
box = [2.0, 0.3, 2.4, 0.7]
"#;

#[test]
fn a_plan_failing_verification_is_rejected_with_exit_3() {
    let dir = scratch("rejected");
    let scenario = dir.join("thin_wall.toml");
    std::fs::write(&scenario, THIN_WALL).expect("write");
    let out = dir.join("out");
    let o = rccs(&[
        "plan",
        s(&scenario),
        "--los",
        "sampled:1",
        "--time-limit",
        "20",
        "--out",
        s(&out),
        "--quiet",
    ]);
    expect_code(&o, 3, "plan with sampled:1 through a thin wall");
    assert!(stderr(&o).contains("failed verification"), "{}", stderr(&o));
    assert!(stderr(&o).contains("link_blocked"), "{}", stderr(&o));
    assert!(!out.join("plan.json").exists());
    let rejected = read_json(&out.join("plan.rejected.json"));
    assert_eq!(rejected["verified"], false);
    assert!(!rejected["violations"]
        .as_array()
        .expect("violations")
        .is_empty());
    let report = read_json(&out.join("report.json"));
    assert_eq!(report["verified"], false);
    assert!(!report["violations"]
        .as_array()
        .expect("violations")
        .is_empty());
}

/// Output into a pipe whose reader has gone (`rccs inspect … | head`) stops the command quietly
/// with SIGPIPE's status 141, not with "internal failure, this is a bug" (std's print macros panic
/// on the broken pipe).
#[test]
fn a_closed_stdout_stops_quietly() {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(["inspect", "scenarios/no_relay.toml"])
        .current_dir(root())
        .stdout(writer)
        .stderr(std::process::Stdio::piped())
        .output()
        .expect("the rccs binary runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("internal failure"), "{err}");
    assert_eq!(code(&out), 141, "{err}");
}

/// `--write-models` writes the model of every solve: for a small model solved whole (the probe
/// phase) that is exactly the file `rccs export` writes; for the paper mission, the receding
/// windows and the decomposition's items too, each a model `solve-mps` reads.
#[cfg(feature = "highs")]
#[test]
fn plan_writes_the_model_of_every_solve() {
    let dir = scratch("write-models");
    let models = dir.join("models");
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "--time-limit",
        "20",
        "--out",
        s(&dir.join("out")),
        "--write-models",
        s(&models),
    ]);
    expect_code(&o, 0, "plan of no_relay");
    let probe = models.join("0000-probe.mps");
    let exported = dir.join("export.mps");
    let e = rccs(&["export", "scenarios/no_relay.toml", "--mps", s(&exported)]);
    expect_code(&e, 0, "export of no_relay");
    let read =
        |p: &Path| std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert_eq!(read(&probe), read(&exported));

    let paper = dir.join("paper");
    let o = rccs(&[
        "plan",
        "scenarios/paper_4x3.toml",
        "--time-limit",
        "8",
        "--out",
        s(&dir.join("out-paper")),
        "--write-models",
        s(&paper),
    ]);
    assert!(code(&o) <= 1, "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&paper)
        .expect("the models directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(
        names.iter().any(|n| n.contains("-receding-window0.mps")),
        "{names:?}"
    );
    for name in &names {
        assert!(name.ends_with(".mps") && name[..4].bytes().all(|b| b.is_ascii_digit()));
    }
    let first = paper.join(&names[0]);
    let solved = rccs(&["solve-mps", s(&first), "--time-limit", "5", "--json"]);
    assert!(code(&solved) <= 1, "{}", stderr(&solved));

    // A directory that cannot be created is bad input naming the flag.
    let blocked = dir.join("file");
    std::fs::write(&blocked, "not a directory").expect("write");
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "--out",
        s(&dir.join("out2")),
        "--write-models",
        s(&blocked.join("models")),
    ]);
    expect_code(&o, 2, "an impossible --write-models directory");
    assert!(stderr(&o).contains("--write-models"), "{}", stderr(&o));
}
