//! `rccs-bench run --shard K/N` and `rccs-bench merge` on the command line: bad shard values are
//! refused before anything runs, two shards of a small experiment merge into the outputs of
//! both runs, and merging into a shard's own directory is refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("bench-shards-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn bench(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rccs-bench"))
        .args(args)
        .output()
        .expect("the rccs-bench binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// no_relay on every compiled-in backend, plain, two repetitions.
fn two_run_experiment(dir: &Path) -> PathBuf {
    let scenario = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/no_relay.toml"
    ));
    let path = dir.join("two.toml");
    let toml = format!(
        "name = \"two\"\nrepetitions = 2\n[[runs]]\nscenarios = [{:?}]\nbackends = [\"all\"]\nvariants = [\"plain\"]\ntime_limit_s = 30\n",
        s(&scenario)
    );
    std::fs::write(&path, toml).expect("write the experiment");
    path
}

#[test]
fn bad_shards_are_refused_before_running() {
    let dir = scratch("bad");
    let experiment = two_run_experiment(&dir);
    for (value, why) in [
        ("0/2", "between 1 and 2"),
        ("3/2", "between 1 and 2"),
        ("x", "K/N"),
        ("1/0", "N must be at least 1"),
        ("1/2/3", "not a whole number"),
    ] {
        let out = dir.join("out");
        let o = bench(&[
            "run",
            s(&experiment),
            "--shard",
            value,
            "--out",
            s(&out),
            "-q",
        ]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--shard {value}: {err}");
        assert!(
            err.contains("--shard") && err.contains(why),
            "--shard {value}: {err}"
        );
        assert!(!out.exists(), "--shard {value}: nothing may be written");
    }
}

#[test]
fn two_shards_merge_into_both_runs() {
    let dir = scratch("merge");
    let experiment = two_run_experiment(&dir);
    let mut shard_dirs = Vec::new();
    let mut totals = Vec::new();
    for k in 1..=2u64 {
        let out = dir.join(format!("shard-{k}"));
        let shard = format!("{k}/2");
        let o = bench(&[
            "run",
            s(&experiment),
            "--shard",
            &shard,
            "--out",
            s(&out),
            "-q",
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        assert!(
            text(&o.stdout).contains(&format!("shard {k}/2")),
            "{}",
            text(&o.stdout)
        );
        let manifest: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join("shard.json")).expect("shard.json"),
        )
        .expect("JSON");
        // Two repetitions on every compiled-in backend: the shard holds every other run id.
        let total = manifest["total_runs"].as_u64().expect("total_runs");
        assert!(total >= 2 && total.is_multiple_of(2), "{manifest}");
        let expected: Vec<u64> = (0..total).filter(|i| i % 2 == k - 1).collect();
        assert_eq!(
            manifest["run_ids"],
            serde_json::json!(expected),
            "{manifest}"
        );
        totals.push(total);
        shard_dirs.push(out);
    }
    let merged = dir.join("merged");
    let o = bench(&[
        "merge",
        s(&shard_dirs[0]),
        s(&shard_dirs[1]),
        "--out",
        s(&merged),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(merged.join("results.json")).expect("results.json"),
    )
    .expect("JSON");
    let ids: Vec<u64> = json["runs"]
        .as_array()
        .expect("runs")
        .iter()
        .map(|r| r["id"].as_u64().expect("id"))
        .collect();
    assert_eq!(ids, (0..totals[0]).collect::<Vec<u64>>());
    assert!(merged.join("summary.md").is_file());
    assert!(
        !merged.join("shard.json").exists(),
        "the merge is not a shard"
    );
    // A missing shard and merging into a shard are refused.
    let o = bench(&["merge", s(&shard_dirs[0]), "--out", s(&merged)]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("2/2 missing"),
        "{}",
        text(&o.stderr)
    );
    let o = bench(&[
        "merge",
        s(&shard_dirs[0]),
        s(&shard_dirs[1]),
        "--out",
        s(&shard_dirs[1]),
    ]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("is one of the shards"),
        "{}",
        text(&o.stderr)
    );
}
