//! Experiment files with mistakes: every error names the offending field (and the file).

use rccs::backends::BackendKind;
use rccs::pipeline::Strategy;
use rccs_bench::{Experiment, ExperimentError};
use std::path::PathBuf;

fn scenarios_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios"))
}

const GOOD: &str = r#"
name = "t"
repetitions = 2

[formulations]
paper = { no_facing = "paper" }

[[runs]]
scenarios = ["no_relay.toml"]
backends = ["all"]
variants = ["plain", "staged"]
formulations = ["default", "paper"]
time_limit_s = 5
"#;

/// Parses and resolves `text`, expecting an error that names `field`.
fn error_of(text: &str) -> ExperimentError {
    match Experiment::from_toml_str(text, "exp.toml") {
        Err(e) => e,
        Ok(e) => e
            .resolve(&scenarios_dir(), "exp.toml")
            .expect_err("the experiment should be refused"),
    }
}

fn assert_names(text: &str, field: &str) {
    let err = error_of(text);
    let msg = err.to_string();
    assert_eq!(err.field(), Some(field), "{msg}");
    assert!(
        msg.contains(field),
        "message does not name `{field}`: {msg}"
    );
    assert!(
        msg.contains("exp.toml"),
        "message does not name the file: {msg}"
    );
}

#[test]
fn good_experiment_resolves() {
    let e = Experiment::from_toml_str(GOOD, "exp.toml").unwrap();
    let plan = e.resolve(&scenarios_dir(), "exp.toml").unwrap();
    assert_eq!(plan.runs.len(), 2 * 2 * 2 * BackendKind::ALL.len());
    assert!(plan.skipped_backends.is_empty());
}

#[test]
fn unknown_key_is_refused_with_its_name() {
    let err = error_of(&GOOD.replace("time_limit_s = 5", "time_limit_s = 5\ntime_limt = 3"));
    let msg = err.to_string();
    assert!(msg.contains("time_limt"), "{msg}");
    assert!(msg.contains("exp.toml:"), "{msg}");
    let err = error_of(&GOOD.replace("repetitions = 2", "repetitons = 2"));
    assert!(err.to_string().contains("repetitons"), "{err}");
}

#[test]
fn wrong_types_name_the_field() {
    assert_names(
        &GOOD.replace("time_limit_s = 5", "time_limit_s = \"five\""),
        "runs[0].time_limit_s",
    );
    assert_names(
        &GOOD.replace("repetitions = 2", "repetitions = -1"),
        "repetitions",
    );
    assert_names(
        &GOOD.replace(
            r#"variants = ["plain", "staged"]"#,
            r#"variants = ["plain", "fast"]"#,
        ),
        "runs[0].variants[1]",
    );
    assert_names(
        &GOOD.replace(r#"no_facing = "paper""#, r#"no_facing = "sometimes""#),
        "formulations.paper.no_facing",
    );
}

#[test]
fn bad_values_name_the_field() {
    assert_names(
        &GOOD.replace("time_limit_s = 5", "time_limit_s = 0"),
        "runs[0].time_limit_s",
    );
    assert_names(
        &GOOD.replace("time_limit_s = 5", "time_limit_s = nan"),
        "runs[0].time_limit_s",
    );
    assert_names(
        &GOOD.replace("repetitions = 2", "repetitions = 0"),
        "repetitions",
    );
    assert_names(&GOOD.replace(r#"name = "t""#, r#"name = " ""#), "name");
    assert_names(
        &GOOD.replace(
            r#"formulations = ["default", "paper"]"#,
            r#"formulations = ["default", "papr"]"#,
        ),
        "runs[0].formulations[1]",
    );
    assert_names(
        &GOOD.replace(
            r#"variants = ["plain", "staged"]"#,
            r#"variants = ["plain", "plain"]"#,
        ),
        "runs[0].variants[1]",
    );
    assert_names(
        &GOOD.replace(r#"backends = ["all"]"#, "backends = []"),
        "runs[0].backends",
    );
    assert_names(
        &GOOD.replace(
            r#"paper = { no_facing = "paper" }"#,
            "paper = { los = { sampled = { points = 0 } } }",
        ),
        "formulations.paper",
    );
    assert_names(
        &GOOD.replace("repetitions = 2", "repetitions = 2\nrestricted_share = 1.5"),
        "restricted_share",
    );
    assert_names(
        &GOOD.replace(
            "repetitions = 2",
            "repetitions = 2\nrestricted_share = 0.5\nfull_reserve = 0.6",
        ),
        "full_reserve",
    );
    assert_names(
        &GOOD.replace(
            "repetitions = 2",
            "repetitions = 2\nrestricted_portfolio = 0",
        ),
        "restricted_portfolio",
    );
    assert_names(
        &GOOD.replace(
            "repetitions = 2",
            "repetitions = 2\nfirst_plan_backend = \"gurobi\"",
        ),
        "first_plan_backend",
    );
}

#[test]
fn unknown_backend_lists_the_compiled_in_ones() {
    // The first entry is a backend of this build (HiGHS need not be one), the second unknown.
    let first = BackendKind::ALL[0].as_str();
    let err = error_of(&GOOD.replace(
        r#"backends = ["all"]"#,
        &format!(r#"backends = ["{first}", "gurobi"]"#),
    ));
    let msg = err.to_string();
    assert_eq!(err.field(), Some("runs[0].backends[1]"), "{msg}");
    assert!(msg.contains("gurobi"), "{msg}");
    for k in BackendKind::ALL {
        assert!(msg.contains(k.as_str()), "{msg} does not list {k}");
    }
}

#[test]
#[cfg_attr(
    all(
        feature = "highs",
        feature = "cbc",
        feature = "good_lp",
        feature = "bnb"
    ),
    ignore = "every backend is compiled in: none can be missing (runs in single-backend builds)"
)]
fn missing_backend_is_an_error_or_skipped() {
    let compiled: Vec<&str> = BackendKind::ALL.iter().map(|k| k.as_str()).collect();
    let missing = ["highs", "cbc", "microlp", "bnb"]
        .into_iter()
        .find(|b| !compiled.contains(b))
        .expect("a build without every backend misses one");
    let with = |extra: &str| {
        GOOD.replace(
            r#"backends = ["all"]"#,
            &format!(r#"backends = ["{}", "{missing}"]"#, compiled[0]),
        )
        .replace("repetitions = 2", &format!("repetitions = 2\n{extra}"))
    };
    let err = error_of(&with(""));
    let msg = err.to_string();
    assert_eq!(err.field(), Some("runs[0].backends[1]"), "{msg}");
    assert!(
        msg.contains("not compiled into this build") && msg.contains("--features"),
        "{msg}"
    );
    let e = Experiment::from_toml_str(&with(r#"missing_backends = "skip""#), "exp.toml").unwrap();
    let plan = e.resolve(&scenarios_dir(), "exp.toml").unwrap();
    assert_eq!(plan.skipped_backends, vec![missing.to_string()]);
    assert!(plan.runs.iter().all(|r| r.backend == compiled[0]));
}

#[test]
fn scenario_errors_name_the_entry() {
    assert_names(
        &GOOD.replace(
            r#"scenarios = ["no_relay.toml"]"#,
            r#"scenarios = ["no_relay.toml", "nope.toml"]"#,
        ),
        "runs[0].scenarios[1]",
    );
    assert_names(
        &GOOD.replace(
            r#"scenarios = ["no_relay.toml"]"#,
            r#"scenarios = ["no_relay.toml", "no_relay.toml"]"#,
        ),
        "runs[0].scenarios[1]",
    );
    // An invalid scenario file: the scenario's own error (file, field) is part of the message.
    let bad = std::fs::read_dir(scenarios_dir().join("invalid"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|x| x == "toml"))
        .expect("an invalid scenario file");
    let text = GOOD.replace(
        r#"scenarios = ["no_relay.toml"]"#,
        &format!("scenarios = [{:?}]", bad.display().to_string()),
    );
    let err = error_of(&text);
    assert_eq!(err.field(), Some("runs[0].scenarios[0]"));
    assert!(
        err.to_string().contains(&bad.display().to_string()),
        "{err}"
    );
}

#[test]
fn duplicate_cells_across_groups_are_refused() {
    let group = |limit: u32| {
        format!(
            "{GOOD}\n[[runs]]\nscenarios = [\"no_relay.toml\"]\nbackends = [\"{}\"]\nvariants = [\"plain\"]\ntime_limit_s = {limit}\n",
            BackendKind::ALL[0].as_str()
        )
    };
    // The same combination at the same limit as runs[0]: refused, naming both groups.
    let err = error_of(&group(5));
    assert_eq!(err.field(), Some("runs[1]"), "{err}");
    assert!(err.to_string().contains("runs[0]"), "{err}");
    // At another limit it is a cell of its own (a budget sweep), run at both limits.
    let e = Experiment::from_toml_str(&group(7), "exp.toml").expect("parses");
    let plan = e.resolve(&scenarios_dir(), "exp.toml").expect("resolves");
    let limits: Vec<f64> = plan
        .runs
        .iter()
        .filter(|r| r.backend == BackendKind::ALL[0].as_str() && r.variant == Strategy::Plain)
        .filter(|r| r.formulation == "default")
        .map(|r| r.time_limit_s)
        .collect();
    assert!(limits.contains(&5.0) && limits.contains(&7.0), "{limits:?}");
}

#[test]
fn the_decomposition_encodings_parse_and_a_bad_one_is_named() {
    use rccs::pipeline::DecompositionEncodings;
    let e = Experiment::from_toml_str(GOOD, "exp.toml").unwrap();
    assert_eq!(e.decomposition, DecompositionEncodings::Tight);
    let text = GOOD.replace(
        "repetitions = 2",
        "repetitions = 2\ndecomposition = \"requested\"",
    );
    let e = Experiment::from_toml_str(&text, "exp.toml").unwrap();
    assert_eq!(e.decomposition, DecompositionEncodings::Requested);
    let text = GOOD.replace(
        "repetitions = 2",
        "repetitions = 2\ndecomposition = \"ideal\"",
    );
    let msg = error_of(&text).to_string();
    assert!(
        msg.contains("exp.toml") && msg.contains("decomposition") && msg.contains("ideal"),
        "{msg}"
    );
}
