//! Sweeps beyond one process: a deterministic share of an experiment's runs ([`Shard`], `rccs-bench
//! run --shard K/N`) and the merge of the shards' results into one ([`merge`], `rccs-bench merge`).
//!
//! Shard K of N runs the runs whose id `i` (the position in the expanded run list, the same on
//! every machine for the same experiment file and scenarios) has `i mod N = K − 1`. The run list
//! is repetition-major, so each shard gets a share of every cell's repetitions spread over the
//! list. Each shard's output directory gets a [`ShardManifest`] (`shard.json`) next to its
//! `results.json`; [`merge`] checks that the shards come from the same experiment, that none was
//! interrupted (resume it first), that no run appears twice and, with manifests, that every shard
//! 1..N is there, then orders the runs by id:
//! the merged `results.json` lists the same runs, specs and statuses as one unsharded run.
//!
//! ```
//! use rccs_bench::shard::Shard;
//! let s: Shard = "2/3".parse()?;
//! assert_eq!((s.index, s.count), (2, 3));
//! assert!(s.contains(1) && s.contains(4) && !s.contains(0));
//! assert!("0/2".parse::<Shard>().unwrap_err().contains("between 1 and 2"));
//! assert!("x".parse::<Shard>().unwrap_err().contains("K/N"));
//! # Ok::<(), String>(())
//! ```

use crate::experiment::ExperimentPlan;
use crate::record::Results;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// The manifest a shard writes next to its `results.json`.
pub const MANIFEST_FILE: &str = "shard.json";

/// Shard `index` of `count` (1-based), written `K/N`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Shard {
    /// K, in `1..=count`.
    pub index: usize,
    /// N, at least 1.
    pub count: usize,
}

impl Shard {
    /// Whether the run with id `run_id` belongs to this shard (`run_id mod N = K − 1`).
    pub fn contains(&self, run_id: usize) -> bool {
        run_id % self.count == self.index - 1
    }
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let t = s.trim();
        let Some((k, n)) = t.split_once('/') else {
            return Err(format!(
                "'{s}' is not a shard: expected K/N with 1 <= K <= N, e.g. 2/8"
            ));
        };
        let number = |v: &str, what: &str| -> Result<usize, String> {
            v.trim().parse::<usize>().map_err(|_| {
                format!(
                    "'{s}': {what} '{}' is not a whole number (expected K/N with 1 <= K <= N, e.g. 2/8)",
                    v.trim()
                )
            })
        };
        let (index, count) = (number(k, "K")?, number(n, "N")?);
        if count == 0 {
            return Err(format!("'{s}': N must be at least 1"));
        }
        if index == 0 || index > count {
            return Err(format!(
                "'{s}': K must lie between 1 and {count} (shards are numbered from 1), got {index}"
            ));
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl TryFrom<String> for Shard {
    type Error = String;
    fn try_from(s: String) -> Result<Shard, String> {
        s.parse()
    }
}

impl From<Shard> for String {
    fn from(s: Shard) -> String {
        s.to_string()
    }
}

impl ExperimentPlan {
    /// The plan cut to the runs of `shard` (ids kept, so the shards' runs are disjoint and
    /// together the whole list).
    #[must_use]
    pub fn shard(mut self, shard: Shard) -> ExperimentPlan {
        self.runs.retain(|r| shard.contains(r.id));
        self
    }
}

/// What a shard ran: written to `shard.json` beside its `results.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardManifest {
    /// The shard.
    pub shard: Shard,
    /// The experiment's name.
    pub experiment: String,
    /// Runs of the whole (unsharded) experiment.
    pub total_runs: usize,
    /// The ids this shard ran.
    pub run_ids: Vec<usize>,
}

impl ShardManifest {
    /// The manifest of `shard` of a plan with `total_runs` runs, after cutting (`plan` is the
    /// shard's plan).
    pub fn new(shard: Shard, plan: &ExperimentPlan, total_runs: usize) -> ShardManifest {
        ShardManifest {
            shard,
            experiment: plan.experiment.name.clone(),
            total_runs,
            run_ids: plan.runs.iter().map(|r| r.id).collect(),
        }
    }

    /// Writes the manifest into `dir`.
    pub fn write(&self, dir: &Path) -> Result<PathBuf, MergeError> {
        let path = dir.join(MANIFEST_FILE);
        let json = serde_json::to_string_pretty(self).map_err(|e| MergeError::Manifest {
            path: path.clone(),
            message: e.to_string(),
        })?;
        std::fs::write(&path, json + "\n").map_err(|e| MergeError::Manifest {
            path: path.clone(),
            message: e.to_string(),
        })?;
        Ok(path)
    }

    /// Reads `dir/shard.json`; `Ok(None)` when there is none (an unsharded run).
    pub fn read(dir: &Path) -> Result<Option<ShardManifest>, MergeError> {
        let path = dir.join(MANIFEST_FILE);
        if !path.is_file() {
            return Ok(None);
        }
        let bad = |message: String| MergeError::Manifest {
            path: path.clone(),
            message,
        };
        let text = std::fs::read_to_string(&path).map_err(|e| bad(e.to_string()))?;
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|e| bad(e.to_string()))
    }
}

/// Why shards cannot be merged.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// Nothing to merge.
    #[error("no results to merge")]
    Empty,
    /// A shard's results that cannot be read back.
    #[error(transparent)]
    Read {
        /// Why (names the file).
        source: crate::output::ReadError,
    },
    /// A `shard.json` that cannot be read or written.
    #[error("{}: {message}", path.display())]
    Manifest {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// Results of another experiment (or another version of its file).
    #[error("{} holds results of experiment '{other}', {} of '{first}' (or another version of its file): shards must come from the same experiment", dir.display(), first_dir.display())]
    OtherExperiment {
        /// The directory that differs.
        dir: PathBuf,
        /// Its experiment's name.
        other: String,
        /// The first directory.
        first_dir: PathBuf,
        /// The first directory's experiment name.
        first: String,
    },
    /// The same run in two directories.
    #[error("run {id} is in both {} and {}", a.display(), b.display())]
    Duplicate {
        /// The run id.
        id: usize,
        /// One directory.
        a: PathBuf,
        /// The other.
        b: PathBuf,
    },
    /// Shards of different splits, or a shard missing or given twice.
    #[error("{0}")]
    Shards(String),
}

/// One shard's results, read back from its directory.
pub struct Part {
    /// The directory.
    pub dir: PathBuf,
    /// Its results (with plans).
    pub results: Results,
    /// Its manifest, when it was a shard.
    pub manifest: Option<ShardManifest>,
}

/// Merges the parts into one [`Results`]: runs (and plans) ordered by id, the first part's
/// machine and build, the earliest start and latest end, the shards' wall times summed, and an
/// origin that names the merged directories. See the [module docs](self) for the checks.
pub fn merge(parts: Vec<Part>) -> Result<Results, MergeError> {
    let first = parts.first().ok_or(MergeError::Empty)?;
    let (first_dir, first_exp) = (first.dir.clone(), first.results.experiment.clone());
    let first_origin = first.results.experiment_origin.clone();
    for p in &parts[1..] {
        if p.results.experiment != first_exp {
            return Err(MergeError::OtherExperiment {
                dir: p.dir.clone(),
                other: p.results.experiment.name.clone(),
                first_dir: first_dir.clone(),
                first: first_exp.name.clone(),
            });
        }
    }
    if let Some(p) = parts.iter().find(|p| !p.results.is_complete()) {
        return Err(MergeError::Shards(format!(
            "{} holds an interrupted experiment (cut: {:?}, not run: {:?}): finish it with `rccs-bench run … --resume` (and its --shard) before merging",
            p.dir.display(),
            p.results.cut_runs(),
            p.results.not_run
        )));
    }
    check_shards(&parts)?;
    let mut merged = first.results.clone();
    merged.runs.clear();
    merged.plans.clear();
    let mut owner: std::collections::BTreeMap<usize, PathBuf> = Default::default();
    let mut all = Vec::new();
    let mut origins = Vec::new();
    let mut machines_differ = false;
    let mut wall_s = 0.0;
    for p in parts {
        let env = &p.results.environment;
        if env.started_utc < merged.environment.started_utc {
            merged.environment.started_utc.clone_from(&env.started_utc);
        }
        if env.finished_utc > merged.environment.finished_utc {
            merged
                .environment
                .finished_utc
                .clone_from(&env.finished_utc);
        }
        machines_differ |= env.machine != merged.environment.machine;
        wall_s += env.wall_s;
        let label = match &p.manifest {
            Some(m) => format!("{} (shard {})", p.dir.display(), m.shard),
            None => p.dir.display().to_string(),
        };
        origins.push(label);
        for b in &p.results.skipped_backends {
            if !merged.skipped_backends.contains(b) {
                merged.skipped_backends.push(b.clone());
            }
        }
        let mut plans = p.results.plans.into_iter();
        for run in p.results.runs {
            if let Some(a) = owner.insert(run.id, p.dir.clone()) {
                return Err(MergeError::Duplicate {
                    id: run.id,
                    a,
                    b: p.dir.clone(),
                });
            }
            all.push((run, plans.next().flatten()));
        }
    }
    // The shards' wall times summed: what the sweep cost, not how long it took.
    merged.environment.wall_s = wall_s;
    all.sort_by_key(|(r, _)| r.id);
    for (run, plan) in all {
        merged.runs.push(run);
        merged.plans.push(plan);
    }
    merged.experiment_origin = format!(
        "{} (merged from {}{})",
        first_origin,
        origins.join(", "),
        if machines_differ {
            "; the shards ran on different machines, the environment is the first's"
        } else {
            ""
        }
    );
    Ok(merged)
}

impl Part {
    /// Reads a part from its output directory (`results.json`, the plans it lists, `shard.json`).
    pub fn read(dir: &Path) -> Result<Part, MergeError> {
        let results = crate::output::read_results(&dir.join("results.json"))
            .map_err(|source| MergeError::Read { source })?;
        let manifest = ShardManifest::read(dir)?;
        Ok(Part {
            dir: dir.to_path_buf(),
            results,
            manifest,
        })
    }
}

/// With manifests: every part a shard of the same N, each K once, all N there, each shard's runs
/// as its manifest lists. Without any: nothing to check beyond duplicates.
fn check_shards(parts: &[Part]) -> Result<(), MergeError> {
    let manifests: Vec<(&Part, &ShardManifest)> = parts
        .iter()
        .filter_map(|p| p.manifest.as_ref().map(|m| (p, m)))
        .collect();
    if manifests.is_empty() {
        return Ok(());
    }
    if manifests.len() != parts.len() {
        let plain: Vec<String> = parts
            .iter()
            .filter(|p| p.manifest.is_none())
            .map(|p| p.dir.display().to_string())
            .collect();
        return Err(MergeError::Shards(format!(
            "{} has no {MANIFEST_FILE}: it is not a shard, and the others are",
            plain.join(", ")
        )));
    }
    let n = manifests[0].1.shard.count;
    let mut seen = vec![None::<&Path>; n];
    for (p, m) in &manifests {
        if m.shard.count != n {
            return Err(MergeError::Shards(format!(
                "{} is shard {} but {} is shard {}: all shards must split the runs into the same N",
                p.dir.display(),
                m.shard,
                manifests[0].0.dir.display(),
                manifests[0].1.shard
            )));
        }
        if let Some(other) = seen[m.shard.index - 1] {
            return Err(MergeError::Shards(format!(
                "shard {} is given twice: {} and {}",
                m.shard,
                other.display(),
                p.dir.display()
            )));
        }
        seen[m.shard.index - 1] = Some(&p.dir);
        let ran: Vec<usize> = p.results.runs.iter().map(|r| r.id).collect();
        if ran != m.run_ids {
            return Err(MergeError::Shards(format!(
                "{}: results.json holds runs {ran:?}, its {MANIFEST_FILE} lists {:?}",
                p.dir.display(),
                m.run_ids
            )));
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| seen[k - 1].is_none())
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        return Err(MergeError::Shards(format!(
            "shard(s) {} missing: run them or pass their directories",
            missing.join(", ")
        )));
    }
    let total: usize = manifests.iter().map(|(_, m)| m.run_ids.len()).sum();
    if total != manifests[0].1.total_runs {
        return Err(MergeError::Shards(format!(
            "the shards hold {total} runs, the experiment has {}",
            manifests[0].1.total_runs
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_partition() {
        for bad in ["", "x", "1", "1/", "/2", "a/2", "1/b", "-1/2", "1.5/2"] {
            let e = bad.parse::<Shard>().unwrap_err();
            assert!(e.contains("K/N"), "{bad}: {e}");
        }
        assert!("0/2"
            .parse::<Shard>()
            .unwrap_err()
            .contains("between 1 and 2"));
        assert!("3/2".parse::<Shard>().unwrap_err().contains("got 3"));
        assert!("1/0".parse::<Shard>().unwrap_err().contains("at least 1"));
        assert_eq!(" 1 / 1 ".parse::<Shard>(), Ok(Shard { index: 1, count: 1 }));
        let shards: Vec<Shard> = (1..=3).map(|k| Shard { index: k, count: 3 }).collect();
        for id in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.contains(id)).count(), 1, "{id}");
        }
        let json = serde_json::to_string(&shards[1]).unwrap();
        assert_eq!(json, "\"2/3\"");
        assert_eq!(serde_json::from_str::<Shard>(&json).unwrap(), shards[1]);
    }
}
