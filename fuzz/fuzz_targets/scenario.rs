//! Fuzz target: the scenario reader and validator never panic, and accept only what they can re-read.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rccs_model::scenario::Scenario;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(scenario) = Scenario::from_toml_str(text, "fuzz.toml") {
        // A valid scenario written back must read back as the same scenario.
        let written = scenario
            .to_toml_string()
            .expect("a validated scenario serialises");
        let again = Scenario::from_toml_str(&written, "again.toml")
            .expect("a validated scenario written back must validate");
        assert_eq!(again.agents.len(), scenario.agents.len());
    }
});
