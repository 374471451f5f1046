//! The backend registry against the manifests: every registered backend's feature is declared by
//! this crate and forwarded by `rccs`, `rccs-cli`, `rccs-bench` and `rccs-bench-cli` (so
//! `--features <feature>` works on every binary), and `BackendKind` parses exactly the compiled-in registry names.

use rccs_backends::registry::{self, BACKENDS};
use rccs_backends::BackendKind;
use std::path::Path;

/// The `[features]` table of the manifest at `path` (relative to this crate), as `name = value` lines.
fn features_of(path: &str) -> Vec<(String, String)> {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    let text = std::fs::read_to_string(&file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    let mut in_features = false;
    let mut out = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_features = line == "[features]";
            continue;
        }
        if in_features {
            if let Some((k, v)) = line.split_once('=') {
                out.push((k.trim().to_string(), v.trim().to_string()));
            }
        }
    }
    assert!(
        !out.is_empty(),
        "{} has no [features] table",
        file.display()
    );
    out
}

#[test]
fn every_registry_feature_is_declared_and_forwarded() {
    let own = features_of("Cargo.toml");
    let forwarding = [
        ("../../Cargo.toml", "rccs-backends"),
        ("../rccs-cli/Cargo.toml", "rccs"),
        ("../rccs-bench/Cargo.toml", "rccs"),
        ("../rccs-bench-cli/Cargo.toml", "rccs-bench"),
    ];
    for feature in registry::features() {
        assert!(
            own.iter().any(|(k, _)| k == feature),
            "rccs-backends/Cargo.toml does not declare feature `{feature}`"
        );
        for (manifest, via) in forwarding {
            let table = features_of(manifest);
            let value = table
                .iter()
                .find(|(k, _)| k == feature)
                .map(|(_, v)| v.as_str())
                .unwrap_or_else(|| panic!("{manifest} does not forward feature `{feature}`"));
            assert!(
                value.contains(&format!("\"{via}/{feature}\"")),
                "{manifest}: `{feature} = {value}` does not forward to {via}/{feature}"
            );
        }
    }
}

#[test]
fn kinds_are_the_compiled_registry_entries() {
    for info in &BACKENDS {
        match (info.kind(), info.name.parse::<BackendKind>()) {
            (Some(kind), Ok(parsed)) => {
                assert_eq!(kind, parsed);
                assert_eq!(kind.as_str(), info.name);
                assert_eq!(kind.info().feature, info.feature);
                assert_eq!(
                    kind.backend().honours_stop_requests(),
                    info.capabilities.stops_on_request
                );
            }
            (None, Err(e)) => {
                assert_eq!(e.missing_feature, Some(info.feature));
                assert!(
                    e.to_string()
                        .contains(&format!("compiled without feature `{}`", info.feature)),
                    "{e}"
                );
            }
            (kind, parsed) => panic!("{}: kind {kind:?} but parse {parsed:?}", info.name),
        }
    }
    let err = "gurobi".parse::<BackendKind>().unwrap_err();
    assert_eq!(err.missing_feature, None);
    assert!(err
        .to_string()
        .starts_with("unknown backend 'gurobi'; this build has: "));
    assert_eq!(BackendKind::default(), BackendKind::ALL[0]);
    assert_eq!(
        " HIGHS ".parse::<BackendKind>().is_ok(),
        cfg!(feature = "highs")
    );
}
