//! Experiment files and results.json nested 100 000 deep are refused with an error, never a
//! stack overflow (the readers' parsers have recursion limits; this checks they hold at depths
//! far beyond them, on a test thread's default stack, smaller than a binary's main thread).

use rccs_bench::output::read_results;
use rccs_bench::{Experiment, Results};

const DEEP: usize = 100_000;

#[test]
fn experiments_nested_far_too_deep_are_refused() {
    let open = "[".repeat(DEEP);
    let close = "]".repeat(DEEP);
    let keys = vec!["a"; DEEP].join(".");
    for (what, text) in [
        (
            "arrays",
            format!("name = \"x\"\nrepetitions = {open}{close}\n"),
        ),
        ("unclosed", format!("name = \"x\"\nrepetitions = {open}\n")),
        (
            "inline tables",
            format!(
                "name = \"x\"\n[defaults]\nx = {}1{}\n",
                "{a = ".repeat(DEEP),
                "}".repeat(DEEP)
            ),
        ),
        ("dotted keys", format!("name = \"x\"\n{keys} = 1\n")),
        ("header", format!("name = \"x\"\n[[{keys}]]\n")),
    ] {
        let err = Experiment::from_toml_str(&text, "deep.toml").expect_err(what);
        assert!(err.to_string().contains("deep.toml"), "{what}: {err}");
    }
}

#[test]
fn results_nested_far_too_deep_are_refused() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("deep-results");
    std::fs::create_dir_all(&dir).expect("scratch directory");
    let open = "[".repeat(DEEP);
    let close = "]".repeat(DEEP);
    for (what, text) in [
        (
            "arrays",
            format!("{{\"schema\": 2, \"runs\": {open}{close}}}"),
        ),
        (
            "objects",
            format!("{}1{}", "{\"x\":".repeat(DEEP), "}".repeat(DEEP)),
        ),
        ("unclosed", format!("{{\"runs\": {open}")),
    ] {
        assert!(Results::from_json(&text).is_err(), "{what}");
        let path = dir.join("results.json");
        std::fs::write(&path, &text).expect("write");
        let err = read_results(&path).expect_err(what);
        assert!(err.to_string().contains("results.json"), "{what}: {err}");
    }
}
