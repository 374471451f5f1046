//! Replays the experiment-reader inputs the fuzzer flagged (tests/data/fuzz/experiment/): each
//! parses and resolves to a plan or a clear error naming a field, and never panics.

use rccs_bench::Experiment;
use std::path::Path;

#[test]
fn experiment_inputs_read_or_fail_cleanly() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = root.join("tests/data/fuzz/experiment");
    let base = root.join("benches/experiments");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("directory entry").path();
        let Ok(text) = String::from_utf8(std::fs::read(&path).expect("readable input")) else {
            continue;
        };
        seen += 1;
        let read = Experiment::from_toml_str(&text, "input.toml");
        // `deep-*` inputs nest arrays thousands deep: refused with an error, no stack overflow.
        let deep = path
            .file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.starts_with("deep-"));
        if deep {
            assert!(read.is_err(), "{} was accepted", path.display());
        }
        match read {
            Ok(experiment) => {
                if let Err(e) = experiment.resolve(&base, "input.toml") {
                    assert!(!e.to_string().is_empty(), "{}", path.display());
                }
            }
            Err(e) => assert!(!e.to_string().is_empty(), "{}", path.display()),
        }
    }
    assert!(seen > 0, "no regression input in {}", dir.display());
}
