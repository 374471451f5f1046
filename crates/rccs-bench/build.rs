//! Build script: records the versions of the solver and support crates from the workspace's
//! `Cargo.lock` and the git commit, so every result says exactly what it was measured with.

use std::path::Path;
use std::process::Command;

/// Crates whose locked versions go into the results.
const CRATES: [&str; 9] = [
    "highs",
    "highs-sys",
    "coin_cbc",
    "coin_cbc_sys",
    "good_lp",
    "microlp",
    "clarabel",
    "plotters",
    "criterion",
];

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let lock = root.join("Cargo.lock");
    println!("cargo:rerun-if-changed={}", lock.display());
    let mut found: Vec<String> = Vec::new();
    if let Ok(text) = std::fs::read_to_string(&lock) {
        let mut name: Option<String> = None;
        for line in text.lines() {
            let line = line.trim();
            if line == "[[package]]" {
                name = None;
            } else if let Some(v) = line.strip_prefix("name = ") {
                name = Some(v.trim_matches('"').to_string());
            } else if let Some(v) = line.strip_prefix("version = ") {
                if let Some(n) = name.take() {
                    if CRATES.contains(&n.as_str()) {
                        found.push(format!("{n}={}", v.trim_matches('"')));
                    }
                }
            }
        }
    }
    println!(
        "cargo:rustc-env=RCCS_BENCH_LOCKED_VERSIONS={}",
        found.join(";")
    );

    let git_dir = root.join(".git");
    if git_dir.is_dir() {
        println!("cargo:rerun-if-changed={}", git_dir.join("HEAD").display());
        println!(
            "cargo:rerun-if-changed={}",
            git_dir.join("refs/heads").display()
        );
    }
    let commit = Command::new("git")
        .arg("-C")
        .arg(&root)
        .args(["rev-parse", "--short=12", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .unwrap_or_default();
    println!("cargo:rustc-env=RCCS_BENCH_GIT_COMMIT={commit}");
}
