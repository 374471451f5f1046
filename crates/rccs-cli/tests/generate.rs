//! End-to-end tests of `rccs generate`: the file it writes validates and `rccs inspect` accepts
//! its initial chain, the same seed gives the same bytes (stdout and `--out`),
//! and every bad argument exits 2 with the flag named.

use std::path::PathBuf;
use std::process::{Command, Output};

fn rccs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .expect("the rccs binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("generate-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn code(o: &Output) -> i32 {
    o.status.code().expect("exited with a code")
}

const ARGS: [&str; 11] = [
    "generate",
    "--relays",
    "2",
    "--targets",
    "3",
    "--obstacles",
    "3",
    "--region",
    "6x4",
    "--seed",
    "42",
];

#[test]
fn the_same_seed_writes_the_same_valid_file() {
    let dir = scratch("same");
    let a = dir.join("a/mission.toml");
    let b = dir.join("b.toml");
    let a_s = a.to_str().expect("utf-8 path");
    let b_s = b.to_str().expect("utf-8 path");
    for path in [a_s, b_s] {
        let mut args = ARGS.to_vec();
        args.extend(["--out", path]);
        let o = rccs(&args);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        assert!(
            stderr(&o).contains("gen-r2-t3-o3-6x4-s42"),
            "{}",
            stderr(&o)
        );
    }
    let bytes_a = std::fs::read(&a).expect("written");
    assert_eq!(bytes_a, std::fs::read(&b).expect("written"));
    // stdout carries the same bytes.
    let o = rccs(&ARGS);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(o.stdout, bytes_a);
    // Another seed, another file.
    let mut other = ARGS.to_vec();
    other[10] = "43";
    let o = rccs(&other);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_ne!(o.stdout, bytes_a);
    // The file is a scenario the other commands accept, its initial chain included.
    let o = rccs(&["inspect", a_s, "--json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("inspect --json");
    assert_eq!(v["scenario"]["name"], "gen-r2-t3-o3-6x4-s42", "{v}");
    assert_eq!(v["initial_chain"]["connected"], true, "{v}");
    assert_eq!(v["initial_chain"]["formulation_accepts"], true, "{v}");
}

#[test]
fn bad_arguments_exit_2_naming_the_argument() {
    let base = |flag: &str, value: &str| -> Vec<String> {
        let mut args: Vec<String> = ARGS.iter().map(|s| s.to_string()).collect();
        let at = args.iter().position(|a| a == flag);
        match at {
            Some(i) => args[i + 1] = value.to_string(),
            None => args.extend([flag.to_string(), value.to_string()]),
        }
        args
    };
    let cases: Vec<(Vec<String>, &str, &str)> = vec![
        (base("--region", "6"), "--region", "WxH"),
        (base("--region", "6x"), "--region", "WxH"),
        (base("--region", "0x4"), "--region", "positive"),
        (base("--region", "axb"), "--region", "not a number"),
        (
            base("--region", "0.3x0.3"),
            "--region",
            "too small for the robots",
        ),
        (base("--region", "51x4"), "--region", "at most 50"),
        (base("--targets", "0"), "--targets", "at least 1 target"),
        (base("--targets", "31"), "--targets", "at most 30"),
        (base("--relays", "31"), "--relays", "at most 30"),
        (base("--relays", "-1"), "--relays", ""),
        (base("--obstacles", "61"), "--obstacles", "at most 60"),
        (base("--obstacles", "many"), "--obstacles", ""),
        (base("--seed", "x"), "--seed", ""),
        (base("--max-horizon", "0"), "--max-horizon", ""),
        (base("--max-horizon", "3"), "--max-horizon", "too short"),
        (
            vec!["generate".into(), "--targets".into(), "1".into()],
            "--relays",
            "required",
        ),
    ];
    for (args, flag, message) in cases {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = rccs(&refs);
        let err = stderr(&o);
        assert_eq!(code(&o), 2, "rccs {}: {err}", args.join(" "));
        assert!(
            err.contains(flag) && err.contains(message),
            "rccs {}: expected {flag} and '{message}' in: {err}",
            args.join(" ")
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(o.stdout.is_empty(), "no scenario on a refusal");
    }
    // Too many robots for the room: 6 relays in a 1.5 × 1 m region.
    let mut args = base("--relays", "6");
    let i = args
        .iter()
        .position(|a| a == "--region")
        .expect("has --region");
    args[i + 1] = "1.5x1".into();
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = rccs(&refs);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("--region") && stderr(&o).contains("--relays"));
}
