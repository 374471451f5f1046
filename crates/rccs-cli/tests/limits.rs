//! End-to-end tests of the resource limits of `rccs plan`: `--node-limit` on every backend that
//! has one (stop reason `node_limit`), `--memory-limit` on bnb (a tiny limit stops with a status,
//! not a crash), the oversized-model guard (`--model-limit`) and inputs nested far too deep.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn rccs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(args)
        .current_dir(root())
        .env("RUST_BACKTRACE", "0")
        .output()
        .expect("the rccs binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("limits-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The exit code (a signal, e.g. a stack overflow's SIGSEGV or SIGABRT, fails the test).
fn code(o: &Output, what: &str) -> i32 {
    let (out, err) = text(o);
    assert!(!err.contains("panicked"), "{what} panicked:\n{err}");
    o.status
        .code()
        .unwrap_or_else(|| panic!("{what} was killed by a signal\n{out}\n{err}"))
}

fn read_json(path: &Path) -> Value {
    let t = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&t).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `corner` needs more than two branch-and-bound nodes on HiGHS, CBC and bnb: `--node-limit 2`
/// stops each with stop reason `node_limit`, a status (never an error) and at most 2 nodes; a
/// plan it has is verified.
#[cfg_attr(
    not(any(feature = "highs", feature = "cbc", feature = "bnb")),
    allow(dead_code)
)]
fn node_limit_stops(backend: &str) {
    let dir = scratch(&format!("nodes-{backend}"));
    let o = rccs(&[
        "plan",
        "scenarios/corner.toml",
        "-b",
        backend,
        "--strategy",
        "plain",
        "--node-limit",
        "2",
        "--time-limit",
        "120",
        "--quiet",
        "--out",
        s(&dir),
    ]);
    let c = code(&o, backend);
    let (out, err) = text(&o);
    let report = read_json(&dir.join("report.json"));
    assert_eq!(
        report["stop_reason"], "node_limit",
        "{backend}\n{out}\n{err}"
    );
    assert!(out.contains("(stopped: node_limit)"), "{out}");
    let nodes = report["nodes"].as_u64().expect("nodes reported");
    assert!(nodes <= 2, "{backend}: {nodes} nodes");
    match report["status"].as_str() {
        Some("feasible") => {
            assert_eq!(c, 0, "{backend}: a plan, exit 0\n{err}");
            assert_eq!(report["verified"], true);
            let v = rccs(&["verify", "scenarios/corner.toml", s(&dir.join("plan.json"))]);
            assert_eq!(code(&v, "verify"), 0, "{}", text(&v).0);
        }
        Some("no_solution") => {
            assert_eq!(c, 1, "{backend}: no plan, exit 1\n{err}");
            assert!(!dir.join("plan.json").exists());
        }
        other => panic!("{backend}: status {other:?} at a node limit"),
    }
}

#[cfg(feature = "highs")]
#[test]
fn node_limit_stops_highs() {
    node_limit_stops("highs");
}

#[cfg(feature = "cbc")]
#[test]
fn node_limit_stops_cbc() {
    node_limit_stops("cbc");
}

#[cfg(feature = "bnb")]
#[test]
fn node_limit_stops_bnb() {
    node_limit_stops("bnb");
}

/// A one-byte bound on bnb's open nodes stops it at the root: status no_solution, exit 1, the
/// reason on stderr, a report; no crash.
#[cfg(feature = "bnb")]
#[test]
fn a_tiny_memory_limit_stops_bnb_with_a_status() {
    let dir = scratch("memory");
    let o = rccs(&[
        "plan",
        "scenarios/corner.toml",
        "-b",
        "bnb",
        "--strategy",
        "plain",
        "--memory-limit",
        "1",
        "--time-limit",
        "120",
        "--quiet",
        "--out",
        s(&dir),
    ]);
    let (out, err) = text(&o);
    assert_eq!(code(&o, "bnb"), 1, "{out}\n{err}");
    assert!(
        err.contains("bnb stopped at its memory limit") && err.contains("the limit of 1 bytes"),
        "{err}"
    );
    let report = read_json(&dir.join("report.json"));
    assert_eq!(report["status"], "no_solution");
    assert_eq!(report["verified"], false);
    assert!(!dir.join("plan.json").exists());
}

/// The backends without a memory limit refuse the flag (exit 2) instead of ignoring it.
#[cfg(feature = "highs")]
#[test]
fn a_memory_limit_highs_cannot_honour_is_refused() {
    let o = rccs(&[
        "plan",
        "scenarios/no_relay.toml",
        "-b",
        "highs",
        "--memory-limit",
        "1G",
        "--out",
        s(&scratch("memory-highs")),
    ]);
    let (_, err) = text(&o);
    assert_eq!(code(&o, "plan"), 2, "{err}");
    assert!(err.contains("does not support --memory-limit"), "{err}");
}

const HUGE: &str = "crates/rccs-model/tests/data/huge_500_steps_10_relays.toml";

/// N̄ = 500 with 10 relays is refused before its model is built, by `plan`, `export` and
/// `inspect`, with its size and the limit; `--model-limit` raises or lowers the limit.
#[test]
fn an_oversized_model_is_refused_with_its_size_and_the_limit() {
    let dir = scratch("huge");
    let o = rccs(&["plan", HUGE, "--quiet", "--out", s(&dir)]);
    let (_, err) = text(&o);
    assert_eq!(code(&o, "plan"), 2, "{err}");
    for fragment in [
        "the model would be too large to build: about ",
        "rows (limit 2000000)",
        "nonzeros (limit 20000000)",
        "params.max_horizon = 500",
        "10 relays",
        "--model-limit",
    ] {
        assert!(err.contains(fragment), "{fragment:?} not in {err}");
    }
    assert!(!dir.join("plan.json").exists());
    assert!(!dir.join("report.json").exists());

    let mps = dir.join("huge.mps");
    let o = rccs(&["export", HUGE, "--mps", s(&mps)]);
    assert_eq!(code(&o, "export"), 2);
    assert!(text(&o).1.contains("too large"), "{}", text(&o).1);
    assert!(!mps.exists());

    let o = rccs(&["inspect", HUGE, "--json"]);
    let doc: Value = serde_json::from_str(&text(&o).0).expect("inspect --json");
    assert_eq!(doc["model"], Value::Null);
    let message = doc["initial_chain"]["formulation_message"]
        .as_str()
        .expect("the refusal");
    assert!(message.contains("too large"), "{message}");

    // A small scenario under a limit it exceeds; then the same with the default.
    let o = rccs(&[
        "export",
        "scenarios/no_relay.toml",
        "--mps",
        s(&mps),
        "--model-limit",
        "100,1000000,1000000",
    ]);
    let (_, err) = text(&o);
    assert_eq!(code(&o, "export"), 2, "{err}");
    assert!(err.contains("rows (limit 100)"), "{err}");
    assert!(
        !err.contains("variables (limit"),
        "only the rows are over: {err}"
    );
    let o = rccs(&["export", "scenarios/no_relay.toml", "--mps", s(&mps)]);
    assert_eq!(code(&o, "export"), 0, "{}", text(&o).1);
    assert!(mps.is_file());

    let o = rccs(&["export", HUGE, "--mps", s(&mps), "--model-limit", "1,2"]);
    let (_, err) = text(&o);
    assert_eq!(code(&o, "export"), 2, "{err}");
    assert!(err.contains("ROWS,VARIABLES,NONZEROS"), "{err}");
}

/// Depth of the generated inputs: far beyond any parser's recursion limit.
const DEEP: usize = 100_000;

/// Scenario files nested 100 000 deep (arrays, inline tables, dotted keys, table headers) and a
/// plan nested as deep are refused with an error naming the file, never a stack overflow.
#[test]
fn inputs_nested_far_too_deep_are_refused_cleanly() {
    let dir = scratch("deep");
    let open = "[".repeat(DEEP);
    let close = "]".repeat(DEEP);
    let keys = vec!["a"; DEEP].join(".");
    let scenarios = [
        ("arrays", format!("name = \"x\"\nregion = {open}{close}\n")),
        ("unclosed", format!("name = \"x\"\nregion = {open}\n")),
        (
            "inline-tables",
            format!(
                "name = \"x\"\nregion = {}1{}\n",
                "{a = ".repeat(DEEP),
                "}".repeat(DEEP)
            ),
        ),
        ("dotted-keys", format!("name = \"x\"\n{keys} = 1\n")),
        ("header", format!("name = \"x\"\n[{keys}]\n")),
    ];
    for (name, body) in scenarios {
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, body).expect("write");
        for command in ["inspect", "plan"] {
            let mut args = vec![command, s(&path)];
            if command == "plan" {
                args.extend(["--quiet", "--out", s(&dir)]);
            }
            let o = rccs(&args);
            let (_, err) = text(&o);
            assert_eq!(code(&o, name), 2, "{command} {name}: {err}");
            assert!(err.contains(&format!("{name}.toml")), "{name}: {err}");
        }
    }
    let plans = [
        ("plan-arrays", format!("{{\"agents\": {open}{close}}}")),
        (
            "plan-objects",
            format!("{}1{}", "{\"a\":".repeat(DEEP), "}".repeat(DEEP)),
        ),
        ("plan-unclosed", format!("{{\"agents\": {open}")),
    ];
    for (name, body) in plans {
        let path = dir.join(format!("{name}.json"));
        std::fs::write(&path, body).expect("write");
        let o = rccs(&["verify", "scenarios/no_relay.toml", s(&path)]);
        let (out, err) = text(&o);
        assert_eq!(code(&o, name), 2, "{name}: {out}{err}");
        assert!(err.contains(&format!("{name}.json")), "{name}: {err}");
    }
}
