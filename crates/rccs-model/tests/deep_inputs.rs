//! Scenario TOML and plan JSON nested 100 000 deep are refused with an error naming the input,
//! never a stack overflow (on a test thread's default stack, smaller than a binary's main thread).

use rccs_model::plan::Plan;
use rccs_model::scenario::Scenario;

const DEEP: usize = 100_000;

#[test]
fn scenarios_nested_far_too_deep_are_refused() {
    let open = "[".repeat(DEEP);
    let close = "]".repeat(DEEP);
    let keys = vec!["a"; DEEP].join(".");
    for (what, text) in [
        ("arrays", format!("name = \"x\"\nregion = {open}{close}\n")),
        ("unclosed", format!("name = \"x\"\nregion = {open}\n")),
        (
            "inline tables",
            format!(
                "name = \"x\"\nregion = {}1{}\n",
                "{a = ".repeat(DEEP),
                "}".repeat(DEEP)
            ),
        ),
        ("dotted keys", format!("name = \"x\"\n{keys} = 1\n")),
        ("header", format!("name = \"x\"\n[{keys}]\n")),
        ("array of tables", format!("name = \"x\"\n[[{keys}]]\n")),
    ] {
        let err = Scenario::from_toml_str(&text, "deep.toml").expect_err(what);
        assert!(err.to_string().contains("deep.toml"), "{what}: {err}");
    }
}

#[test]
fn plans_nested_far_too_deep_are_refused() {
    let open = "[".repeat(DEEP);
    let close = "]".repeat(DEEP);
    for (what, text) in [
        ("arrays", format!("{{\"agents\": {open}{close}}}")),
        ("unknown field", format!("{{\"x\": {open}{close}}}")),
        (
            "objects",
            format!("{}1{}", "{\"a\":".repeat(DEEP), "}".repeat(DEEP)),
        ),
        ("unclosed", format!("{{\"agents\": {open}")),
    ] {
        let err = Plan::from_json(&text, "deep.json").expect_err(what);
        assert!(err.to_string().contains("deep.json"), "{what}: {err}");
    }
}
