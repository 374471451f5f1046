//! Replays the inputs the fuzzers flagged (tests/data/fuzz/): the scenario reader and validator,
//! the MPS reader and writer, and the plan reader with the verifier return a value or a clear
//! error on each, exactly as the fuzz targets in `fuzz/` check, and never panic.

use rccs::ir::mps::{read_mps_str, write_mps};
use rccs::plan::Plan;
use rccs::scenario::Scenario;
use rccs::verify::{verify_plan, VerifyOptions};
use std::path::{Path, PathBuf};

/// The regression inputs of one fuzz target (possibly none yet).
fn inputs(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz")
        .join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "no regression input in {}",
        dir.display()
    );
    files
}

/// Inputs whose name starts with `deep-` nest arrays or tables thousands deep: the readers must
/// refuse them with an error, not recurse until the stack overflows.
fn must_be_refused(path: &Path) -> bool {
    path.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.starts_with("deep-"))
}

fn text(path: &Path) -> Option<String> {
    String::from_utf8(std::fs::read(path).expect("readable input")).ok()
}

#[test]
fn scenario_inputs_read_or_fail_cleanly() {
    for path in inputs("scenario") {
        let Some(text) = text(&path) else { continue };
        let read = Scenario::from_toml_str(&text, "input.toml");
        if must_be_refused(&path) {
            let e = read.as_ref().err();
            assert!(e.is_some(), "{} was accepted", path.display());
        }
        if let Ok(s) = read {
            let written = s.to_toml_string().expect("a valid scenario serialises");
            Scenario::from_toml_str(&written, "again.toml")
                .unwrap_or_else(|e| panic!("{}: written back, it fails: {e}", path.display()));
        }
    }
}

#[test]
fn mps_inputs_read_or_fail_cleanly() {
    for path in inputs("mps") {
        let Some(text) = text(&path) else { continue };
        match read_mps_str(&text, "input.mps") {
            Ok(model) => {
                let again = read_mps_str(&write_mps(&model), "again.mps")
                    .unwrap_or_else(|e| panic!("{}: round trip fails: {e}", path.display()));
                assert_eq!(again.num_vars(), model.num_vars(), "{}", path.display());
            }
            Err(e) => assert!(e.line().is_some() || !e.to_string().is_empty()),
        }
    }
}

#[test]
fn plan_inputs_read_and_verify_without_panic() {
    let paper = Scenario::paper_4x3();
    for path in inputs("plan") {
        let Some(text) = text(&path) else { continue };
        let read = Plan::from_json(&text, "input.json");
        if must_be_refused(&path) {
            assert!(read.is_err(), "{} was accepted", path.display());
        }
        if let Ok(plan) = read {
            let report = verify_plan(&paper, &plan, &VerifyOptions::default());
            assert!(!report.to_string().is_empty());
        }
    }
}
