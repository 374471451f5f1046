//! End-to-end tests of interrupts and kills: SIGINT to a spawned `rccs plan` after its first
//! verified plan (the plan, its report and exit 0), before any plan (exit 130, no `plan.json`), a
//! second SIGINT while a backend that cannot stop is still solving (exit 130 at once), and a
//! process aborted between writing an output file and renaming it into place (no partial JSON).
//!
//! The tests wait for events in the child's output (its progress lines, stdout being a pipe),
//! never for a fixed time; the upper limits are generous, for a loaded 2-core machine.

use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("interrupt-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A spawned `rccs` whose stdout lines arrive on a channel (and are kept for failure messages).
struct Running {
    child: Child,
    lines: Receiver<String>,
    seen: Vec<String>,
}

// The signal tests need HiGHS or CBC; the abort-before-rename tests run in every build.
#[cfg_attr(not(any(feature = "highs", feature = "cbc")), allow(dead_code))]
impl Running {
    fn spawn(args: &[&str], env: &[(&str, &str)]) -> Running {
        let mut command = Command::new(env!("CARGO_BIN_EXE_rccs"));
        command
            .args(args)
            .current_dir(root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        for (k, v) in env {
            command.env(k, v);
        }
        if !env.is_empty() {
            use std::os::unix::process::CommandExt;
            // SAFETY: `setrlimit` is async-signal-safe; no core file for the aborted runs.
            unsafe {
                command.pre_exec(|| {
                    let none = libc::rlimit {
                        rlim_cur: 0,
                        rlim_max: 0,
                    };
                    libc::setrlimit(libc::RLIMIT_CORE, &none);
                    Ok(())
                });
            }
        }
        let mut child = command.spawn().expect("the rccs binary runs");
        let stdout = child.stdout.take().expect("piped stdout");
        let (tx, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        Running {
            child,
            lines,
            seen: Vec::new(),
        }
    }

    /// Waits (at most `limit`) for a stdout line containing `needle`.
    fn wait_for_line(&mut self, needle: &str, limit: Duration) {
        let deadline = Instant::now() + limit;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.lines.recv_timeout(left) {
                Ok(line) => {
                    let found = line.contains(needle);
                    self.seen.push(line);
                    if found {
                        return;
                    }
                }
                Err(_) => break,
            }
        }
        let _ = self.child.kill();
        panic!(
            "no line with {needle:?} within {limit:?}; stdout so far:\n{}\nstderr:\n{}",
            self.seen.join("\n"),
            self.stderr()
        );
    }

    fn signal(&self, signal: i32) {
        let pid = i32::try_from(self.child.id()).expect("pid fits");
        // SAFETY: `kill` on our own child's pid, with a valid signal number.
        let r = unsafe { libc::kill(pid, signal) };
        assert_eq!(r, 0, "kill({pid}, {signal}) failed");
    }

    /// Waits (at most `limit`) for the process to end; kills it and fails past the limit.
    fn wait(&mut self, limit: Duration) -> ExitStatus {
        let deadline = Instant::now() + limit;
        loop {
            if let Some(status) = self.child.try_wait().expect("try_wait") {
                // The rest of stdout, for the assertions and failure messages.
                while let Ok(line) = self.lines.recv_timeout(Duration::from_secs(5)) {
                    self.seen.push(line);
                }
                return status;
            }
            if Instant::now() >= deadline {
                let _ = self.child.kill();
                panic!(
                    "rccs did not exit within {limit:?} after the signal; stdout:\n{}",
                    self.seen.join("\n")
                );
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn stderr(&mut self) -> String {
        use std::io::Read;
        let mut text = String::new();
        if let Some(mut e) = self.child.stderr.take() {
            let _ = e.read_to_string(&mut text);
        }
        text
    }

    fn stdout(&self) -> String {
        self.seen.join("\n")
    }
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

fn verify(scenario: &str, plan: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rccs"))
        .args(["verify", scenario, s(plan)])
        .current_dir(root())
        .output()
        .expect("rccs verify runs")
}

/// The paper mission finds its first verified plan after seconds (its feasibility phase) but is
/// far from proven within the limit: SIGINT then keeps that plan.
#[cfg(feature = "highs")]
#[test]
fn sigint_after_a_verified_plan_writes_it_and_exits_0() {
    let dir = scratch("with-plan");
    let mut run = Running::spawn(
        &[
            "plan",
            "scenarios/paper_4x3.toml",
            "-b",
            "highs",
            "--strategy",
            "feasibility_first",
            "--time-limit",
            "600",
            "--progress-interval",
            "1",
            "--simulate",
            "--out",
            s(&dir),
        ],
        &[],
    );
    run.wait_for_line("verified", Duration::from_secs(900));
    run.signal(libc::SIGINT);
    let status = run.wait(Duration::from_secs(300));
    let out = run.stdout();
    assert_eq!(
        status.code(),
        Some(0),
        "exit code; stdout:\n{out}\nstderr:\n{}",
        run.stderr()
    );
    assert!(out.contains("stopping… (Ctrl-C again to abort)"), "{out}");
    assert!(out.contains("(stopped: interrupted)"), "{out}");
    let report = read_json(&dir.join("report.json"));
    assert_eq!(report["stop_reason"], "interrupted");
    assert_eq!(report["verified"], true);
    assert_eq!(report["status"], "feasible");
    let files: Vec<&str> = report["files"]
        .as_array()
        .expect("files")
        .iter()
        .filter_map(Value::as_str)
        .collect();
    for f in [
        "plan.json",
        "plan.csv",
        "trajectories.svg",
        "report.json",
        "report.md",
    ] {
        assert!(files.contains(&f), "{f} not listed in {files:?}");
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    let plan = read_json(&dir.join("plan.json"));
    let objective = report["objective"].as_f64().expect("objective");
    assert!((plan["objective"].as_f64().expect("plan objective") - objective).abs() < 1e-9);
    let v = verify("scenarios/paper_4x3.toml", &dir.join("plan.json"));
    assert_eq!(
        v.status.code(),
        Some(0),
        "rccs verify: {}",
        String::from_utf8_lossy(&v.stdout)
    );
    assert!(std::fs::read_to_string(dir.join("report.md"))
        .expect("report.md")
        .contains("| stopped early | interrupted |"));
    // `--simulate` still simulates the plan that was kept.
    let sim = read_json(&dir.join("sim.json"));
    assert!(sim.is_object(), "{sim}");
    assert!(dir.join("tracking.svg").is_file());
}

/// The plain full model of the paper mission has no incumbent for minutes: SIGINT right after
/// its solve starts finds no plan.
#[cfg(feature = "highs")]
#[test]
fn sigint_before_any_plan_exits_130_without_plan_json() {
    let dir = scratch("no-plan");
    let mut run = Running::spawn(
        &[
            "plan",
            "scenarios/paper_4x3.toml",
            "-b",
            "highs",
            "--strategy",
            "plain",
            "--time-limit",
            "1200",
            "--progress-interval",
            "1",
            "--out",
            s(&dir),
        ],
        &[],
    );
    run.wait_for_line("phase full:", Duration::from_secs(300));
    run.signal(libc::SIGINT);
    let status = run.wait(Duration::from_secs(300));
    let out = run.stdout();
    assert_eq!(
        status.code(),
        Some(130),
        "exit code; stdout:\n{out}\nstderr:\n{}",
        run.stderr()
    );
    assert!(
        !dir.join("plan.json").exists(),
        "no plan.json without a plan"
    );
    assert!(out.contains("stopping… (Ctrl-C again to abort)"), "{out}");
    let report = read_json(&dir.join("report.json"));
    assert_eq!(report["stop_reason"], "interrupted");
    assert_eq!(report["verified"], false);
    assert_eq!(report["status"], "no_solution");
}

/// SIGTERM stops a run as SIGINT does.
#[cfg(feature = "highs")]
#[test]
fn sigterm_stops_like_sigint() {
    let dir = scratch("sigterm");
    let mut run = Running::spawn(
        &[
            "plan",
            "scenarios/paper_4x3.toml",
            "-b",
            "highs",
            "--strategy",
            "plain",
            "--time-limit",
            "1200",
            "--progress-interval",
            "1",
            "--out",
            s(&dir),
        ],
        &[],
    );
    run.wait_for_line("phase full:", Duration::from_secs(300));
    run.signal(libc::SIGTERM);
    let status = run.wait(Duration::from_secs(300));
    assert_eq!(status.code(), Some(130), "stderr:\n{}", run.stderr());
    assert!(!dir.join("plan.json").exists());
    let report = read_json(&dir.join("report.json"));
    assert_eq!(report["stop_reason"], "interrupted");
}

/// The default strategy on the paper mission races the receding planner against the fixed-chain
/// restriction on two threads: SIGINT during the race stops both (a side thread left running
/// would hold the run to its 600 s limit), and the run ends with what it has.
#[cfg(feature = "highs")]
#[test]
fn sigint_during_the_first_plan_race_stops_both_racers() {
    let dir = scratch("race");
    let mut run = Running::spawn(
        &[
            "plan",
            "scenarios/paper_4x3.toml",
            "-b",
            "highs",
            "--workers",
            "2",
            "--time-limit",
            "600",
            "--progress-interval",
            "1",
            "--out",
            s(&dir),
        ],
        &[],
    );
    run.wait_for_line("phase receding:", Duration::from_secs(300));
    run.signal(libc::SIGINT);
    let status = run.wait(Duration::from_secs(120));
    let report = read_json(&dir.join("report.json"));
    assert_eq!(report["stop_reason"], "interrupted");
    let phases: Vec<&str> = report["phases"]
        .as_array()
        .expect("phases")
        .iter()
        .filter_map(|p| p["name"].as_str())
        .collect();
    // Stopped during the race: nothing after it ran.
    assert_eq!(phases, ["receding", "feasibility"], "{phases:?}");
    // A plan verified before the signal is kept (exit 0), else none (exit 130).
    match status.code() {
        Some(0) => {
            assert_eq!(report["verified"], true);
            let v = verify("scenarios/paper_4x3.toml", &dir.join("plan.json"));
            assert_eq!(v.status.code(), Some(0));
        }
        Some(130) => {
            assert_eq!(report["verified"], false);
            assert!(!dir.join("plan.json").exists());
        }
        other => panic!("exit {other:?}; stderr:\n{}", run.stderr()),
    }
}

/// CBC cannot stop a running solve: the first SIGINT says what it waits for, the second exits
/// at once with 130.
#[cfg(feature = "cbc")]
#[test]
fn a_second_sigint_exits_at_once_while_cbc_solves() {
    let dir = scratch("second");
    let mut run = Running::spawn(
        &[
            "plan",
            "scenarios/paper_4x3.toml",
            "-b",
            "cbc",
            "--strategy",
            "plain",
            "--time-limit",
            "1200",
            "--progress-interval",
            "1",
            "--out",
            s(&dir),
        ],
        &[],
    );
    run.wait_for_line("phase full:", Duration::from_secs(300));
    run.signal(libc::SIGINT);
    run.wait_for_line("cbc cannot stop a running solve", Duration::from_secs(120));
    run.signal(libc::SIGINT);
    let status = run.wait(Duration::from_secs(120));
    assert_eq!(status.code(), Some(130), "stdout:\n{}", run.stdout());
    assert!(run.stderr().contains("aborted: second interrupt"));
    assert!(!dir.join("plan.json").exists());
    assert!(
        !dir.join("report.json").exists(),
        "the run was aborted before its report"
    );
}

/// Every `*.json` in `dir` parses (a truncated file would not).
fn every_json_parses(dir: &Path) {
    for entry in std::fs::read_dir(dir).expect("dir") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "json") {
            read_json(&path);
        }
    }
}

/// A run aborted (as by SIGKILL) between writing a file and renaming it into place leaves no
/// partial file under the final name, and `rccs verify` never reads garbage.
#[test]
fn an_abort_between_write_and_rename_leaves_no_partial_json() {
    let dir = scratch("fault");
    let scenario = "scenarios/no_relay.toml";
    let args = [
        "plan",
        scenario,
        "--time-limit",
        "60",
        "--quiet",
        "--out",
        s(&dir),
    ];
    let mut complete = Running::spawn(&args, &[]);
    let status = complete.wait(Duration::from_secs(300));
    assert_eq!(
        status.code(),
        Some(0),
        "the complete run: {}",
        complete.stderr()
    );
    assert!(dir.join("plan.json").is_file());

    // Aborted before plan.json is in place: the earlier run's files were cleared first, so there
    // is no plan.json (and no report claiming one), only the new run's temporary file.
    let mut aborted = Running::spawn(&args, &[("RCCS_FAULT_ABORT_BEFORE_RENAME", "plan.json")]);
    let status = aborted.wait(Duration::from_secs(300));
    assert_eq!(status.code(), None, "aborted by a signal (SIGABRT)");
    assert!(aborted
        .stderr()
        .contains("aborting before renaming plan.json"));
    assert!(!dir.join("plan.json").exists());
    assert!(!dir.join("report.json").exists());
    every_json_parses(&dir);
    let v = verify(scenario, &dir.join("plan.json"));
    assert_eq!(
        v.status.code(),
        Some(2),
        "a missing plan is bad input, not garbage"
    );

    // Aborted before report.json (the last file): the new plan is complete and verifies.
    let mut aborted = Running::spawn(&args, &[("RCCS_FAULT_ABORT_BEFORE_RENAME", "report.json")]);
    let status = aborted.wait(Duration::from_secs(300));
    assert_eq!(status.code(), None, "aborted by a signal (SIGABRT)");
    assert!(!dir.join("report.json").exists());
    every_json_parses(&dir);
    let v = verify(scenario, &dir.join("plan.json"));
    assert_eq!(
        v.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&v.stdout)
    );

    // With --simulate, aborted before sim.json (written after the report): the plan and the
    // report are complete, no partial sim.json.
    let mut sim_args = args.to_vec();
    sim_args.push("--simulate");
    let mut aborted = Running::spawn(&sim_args, &[("RCCS_FAULT_ABORT_BEFORE_RENAME", "sim.json")]);
    let status = aborted.wait(Duration::from_secs(300));
    assert_eq!(status.code(), None, "aborted by a signal (SIGABRT)");
    assert!(!dir.join("sim.json").exists());
    assert!(dir.join("report.json").is_file());
    every_json_parses(&dir);
    let v = verify(scenario, &dir.join("plan.json"));
    assert_eq!(v.status.code(), Some(0));

    // The next run clears the temporary files the aborted ones left.
    let mut again = Running::spawn(&args, &[]);
    assert_eq!(again.wait(Duration::from_secs(300)).code(), Some(0));
    let names: Vec<String> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.contains(".tmp-")),
        "temporary files left: {names:?}"
    );
    assert!(names.contains(&"report.json".to_string()));
}
