//! The environment of an experiment: machine (CPU model, cores, OS), build, crate and solver versions, dates.
//!
//! Absolute times mean little without the machine they were measured on; every result file carries
//! this record and the summary prints it at the top.

use rccs::backends::BackendKind;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::time::{SystemTime, UNIX_EPOCH};

/// The machine a run was measured on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Machine {
    /// CPU model (`model name` of `/proc/cpuinfo`), when known.
    pub cpu_model: Option<String>,
    /// Logical CPUs listed in `/proc/cpuinfo`, when known.
    pub logical_cpus: Option<usize>,
    /// CPUs this process may use (`std::thread::available_parallelism`).
    pub available_parallelism: Option<usize>,
    /// Operating system (`PRETTY_NAME` of `/etc/os-release`, else `uname -sr`).
    pub os: Option<String>,
    /// Kernel release (`uname -r`), when known.
    pub kernel: Option<String>,
    /// CPU architecture of the build.
    pub arch: String,
}

impl Machine {
    /// Detects the current machine; every figure it cannot read is `None`.
    pub fn detect() -> Machine {
        let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").ok();
        let cpu_model = cpuinfo.as_deref().and_then(|t| {
            t.lines()
                .filter_map(|l| l.split_once(':'))
                .find(|(k, _)| {
                    let k = k.trim();
                    k == "model name" || k == "Model" || k == "cpu model"
                })
                .map(|(_, v)| v.trim().to_string())
                .filter(|v| !v.is_empty())
        });
        let logical_cpus = cpuinfo.as_deref().map(|t| {
            t.lines()
                .filter(|l| l.split(':').next().is_some_and(|k| k.trim() == "processor"))
                .count()
        });
        let os = std::fs::read_to_string("/etc/os-release")
            .ok()
            .and_then(|t| {
                t.lines()
                    .find_map(|l| l.strip_prefix("PRETTY_NAME="))
                    .map(|v| v.trim().trim_matches('"').to_string())
            })
            .filter(|s| !s.is_empty())
            .or_else(|| uname(&["-sr"]));
        Machine {
            cpu_model,
            logical_cpus: logical_cpus.filter(|&n| n > 0),
            available_parallelism: std::thread::available_parallelism().ok().map(|n| n.get()),
            os,
            kernel: uname(&["-r"]),
            arch: std::env::consts::ARCH.to_string(),
        }
    }

    /// One line, e.g. `Intel(R) Xeon(R) … (2 CPUs), Debian GNU/Linux 12, x86_64`.
    pub fn describe(&self) -> String {
        let cpus = match (self.available_parallelism, self.logical_cpus) {
            (Some(a), Some(l)) if a != l => format!("{a} of {l} CPUs usable"),
            (Some(a), _) => format!("{a} CPUs"),
            (None, Some(l)) => format!("{l} CPUs"),
            (None, None) => "CPU count unknown".into(),
        };
        format!(
            "{} ({cpus}), {}{}, {}",
            self.cpu_model.as_deref().unwrap_or("unknown CPU"),
            self.os.as_deref().unwrap_or("unknown OS"),
            self.kernel
                .as_deref()
                .map(|k| format!(" (kernel {k})"))
                .unwrap_or_default(),
            self.arch
        )
    }
}

fn uname(args: &[&str]) -> Option<String> {
    std::process::Command::new("uname")
        .args(args)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
}

/// How the measuring binary was built.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Build {
    /// `release` or `debug` (debug builds are slower: their times are not comparable).
    pub profile: String,
    /// Version of `rccs-bench` (the workspace version, shared by `rccs`, `rccs-model` and
    /// `rccs-backends`).
    pub rccs_bench_version: String,
    /// Git commit of the workspace when the binary was built (may have had local changes).
    pub git_commit: Option<String>,
    /// The backends compiled in.
    pub backends_compiled_in: Vec<String>,
    /// Locked versions of the solver and chart crates (from `Cargo.lock` at build time).
    pub crates: BTreeMap<String, String>,
}

impl Build {
    /// This build.
    pub fn current() -> Build {
        let crates = env!("RCCS_BENCH_LOCKED_VERSIONS")
            .split(';')
            .filter_map(|kv| kv.split_once('='))
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let commit = env!("RCCS_BENCH_GIT_COMMIT");
        Build {
            profile: if cfg!(debug_assertions) {
                "debug".into()
            } else {
                "release".into()
            },
            rccs_bench_version: env!("CARGO_PKG_VERSION").to_string(),
            git_commit: (!commit.is_empty()).then(|| commit.to_string()),
            backends_compiled_in: BackendKind::ALL
                .iter()
                .map(|k| k.as_str().to_string())
                .collect(),
            crates,
        }
    }
}

/// Machine, build, solver versions and the dates of an experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    /// The machine.
    pub machine: Machine,
    /// The build.
    pub build: Build,
    /// Solver version per backend of the experiment (`None` where the backend cannot tell).
    pub solvers: BTreeMap<String, Option<String>>,
    /// Start of the experiment, UTC, `YYYY-MM-DDTHH:MM:SSZ`.
    pub started_utc: String,
    /// End of the experiment, UTC.
    pub finished_utc: String,
    /// Wall-clock seconds of the whole experiment.
    pub wall_s: f64,
}

impl Environment {
    /// The environment for the given backends, started now (call [`Environment::finish`] at the end).
    pub fn start(backends: &[BackendKind]) -> Environment {
        let now = utc_now();
        Environment {
            machine: Machine::detect(),
            build: Build::current(),
            solvers: backends
                .iter()
                .map(|k| (k.as_str().to_string(), k.backend().solver_version()))
                .collect(),
            started_utc: now.clone(),
            finished_utc: now,
            wall_s: 0.0,
        }
    }

    /// Records the end time and the wall-clock duration.
    pub fn finish(&mut self, wall_s: f64) {
        self.finished_utc = utc_now();
        self.wall_s = wall_s;
    }
}

/// The current UTC time as `YYYY-MM-DDTHH:MM:SSZ`.
pub fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    format_utc(secs)
}

/// Formats seconds since the Unix epoch as `YYYY-MM-DDTHH:MM:SSZ` (proleptic Gregorian calendar).
pub fn format_utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Civil-from-days (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = if m <= 2 { y + 1 } else { y };
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        (rem % 3600) / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_formatting() {
        assert_eq!(format_utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(format_utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(format_utc(1_700_000_000), "2023-11-14T22:13:20Z");
    }

    #[test]
    fn machine_and_build_are_filled() {
        let m = Machine::detect();
        assert!(!m.arch.is_empty());
        assert!(!m.describe().is_empty());
        let b = Build::current();
        assert!(!b.backends_compiled_in.is_empty());
        assert!(b.crates.contains_key("plotters"), "{:?}", b.crates);
    }
}
