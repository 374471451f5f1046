//! Fuzz target: the rccs-bench experiment reader and its validation never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rccs_bench::Experiment;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(experiment) = Experiment::from_toml_str(text, "fuzz.toml") {
        // Scenario paths resolve against the shipped experiments' folder, as for those files.
        let base = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../benches/experiments"));
        let _ = experiment.resolve(base, "fuzz.toml");
    }
});
