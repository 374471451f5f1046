//! Fuzz target: the plan JSON reader and the verifier never panic on any plan, for five scenarios.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;
use rccs_model::verify::{verify_plan, VerifyOptions};
use std::sync::OnceLock;

/// The paper mission and the small scenarios whose plans seed the corpus, validated once.
fn scenarios() -> &'static [Scenario] {
    static S: OnceLock<Vec<Scenario>> = OnceLock::new();
    S.get_or_init(|| {
        let files = [
            ("paper_4x3.toml", include_str!("../../scenarios/paper_4x3.toml")),
            ("no_relay.toml", include_str!("../../scenarios/no_relay.toml")),
            ("one_relay_wall.toml", include_str!("../../scenarios/one_relay_wall.toml")),
            ("three_relays.toml", include_str!("../../scenarios/three_relays.toml")),
            ("open_far_target.toml", include_str!("../../scenarios/open_far_target.toml")),
        ];
        files
            .iter()
            .map(|(name, text)| {
                Scenario::from_toml_str(text, name).expect("the repository's scenarios are valid")
            })
            .collect()
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(plan) = Plan::from_json(text, "fuzz.json") {
        for scenario in scenarios() {
            let report = verify_plan(scenario, &plan, &VerifyOptions::default());
            // Rendering the report must not panic either.
            let _ = report.to_string();
        }
    }
});
