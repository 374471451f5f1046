//! Writing an experiment's results: `results.json`, `results.csv`, `summary.md`, `charts/*.svg` and
//! the verified plans `plans/run-<id>.json`.
//!
//! Stale outputs of an earlier experiment in the same directory (these files, the checkpoint
//! `results.partial.json`, and the `charts/` and `plans/` folders) are removed before it runs
//! ([`prepare_dir`]; not when it resumes an interrupted one), so a directory never mixes two
//! experiments. Every file is written atomically ([`rccs::files::write_atomic`]) and
//! `results.json`, which lists the plan files, after the plans and charts: a run killed while it
//! writes leaves complete files, and a `results.json` that describes them.

pub mod charts;
pub mod csv;
pub mod scaling;
pub mod summary;

use crate::record::{Results, ResultsError};
use rccs::files::{remove_stale_temporaries, write_atomic};
use std::path::{Path, PathBuf};

pub use charts::{ChartError, ChartFile, ChartKind};

/// The files at the top of the output directory.
pub const TOP_FILES: [&str; 3] = ["results.json", "results.csv", "summary.md"];

/// The checkpoint of finished runs while an experiment runs (removed once the outputs are written).
pub const CHECKPOINT_FILE: &str = "results.partial.json";

/// Errors while writing the outputs.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file or folder could not be written or removed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A chart could not be drawn.
    #[error(transparent)]
    Chart(#[from] ChartError),
    /// The results could not be serialised.
    #[error("cannot serialise the results: {0}")]
    Json(#[from] serde_json::Error),
    /// A plan could not be written.
    #[error("cannot write plan {path}: {message}", path = path.display())]
    Plan {
        /// The plan file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Errors while reading an earlier experiment's outputs back.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// A file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// `results.json` is not one this version reads.
    #[error("{}: {source}", path.display())]
    Results {
        /// The file.
        path: PathBuf,
        /// Why it cannot be used.
        #[source]
        source: ResultsError,
    },
    /// A plan file that `results.json` lists does not load.
    #[error("cannot read the plan {}: {message}", path.display())]
    Plan {
        /// The plan file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Reads an experiment's `results.json` back, with the verified plans it lists (relative to its
/// directory), so that [`write_outputs`] can re-render summary, CSV and charts without solving
/// (`rccs-bench report`).
pub fn read_results(path: &Path) -> Result<Results, ReadError> {
    let text = rccs::files::read_to_string_capped(path, rccs::files::limits::RESULTS).map_err(
        |source| ReadError::Io {
            path: path.to_path_buf(),
            source,
        },
    )?;
    let mut results = Results::from_json(&text).map_err(|source| ReadError::Results {
        path: path.to_path_buf(),
        source,
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    results.plans = results
        .runs
        .iter()
        .map(|r| {
            r.plan_file
                .as_ref()
                .map(|rel| {
                    let plan_path = dir.join(rel);
                    rccs::plan::Plan::from_file(&plan_path).map_err(|e| ReadError::Plan {
                        path: plan_path,
                        message: e.to_string(),
                    })
                })
                .transpose()
        })
        .collect::<Result<_, _>>()?;
    Ok(results)
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// What [`write_outputs`] wrote.
#[derive(Debug, Clone)]
pub struct Written {
    /// Every file, in writing order.
    pub files: Vec<PathBuf>,
    /// The charts.
    pub charts: Vec<ChartFile>,
}

/// Creates `dir` (with parents) and removes stale outputs of an earlier experiment. Call it before
/// running so that an unwritable directory fails before any solve.
pub fn prepare_dir(dir: &Path) -> Result<(), OutputError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    for f in TOP_FILES.iter().chain(&[CHECKPOINT_FILE]) {
        let p = dir.join(f);
        if p.is_file() {
            std::fs::remove_file(&p).map_err(io(&p))?;
        }
    }
    for sub in ["charts", "plans"] {
        let p = dir.join(sub);
        if p.is_dir() {
            std::fs::remove_dir_all(&p).map_err(io(&p))?;
        }
    }
    let names: Vec<&str> = TOP_FILES
        .iter()
        .chain(&[CHECKPOINT_FILE])
        .copied()
        .collect();
    remove_stale_temporaries(dir, &names).map_err(io(dir))?;
    Ok(())
}

/// Removes the files of `sub` (a folder of `dir`) that are not in `keep`.
fn remove_others(dir: &Path, sub: &str, keep: &[PathBuf]) -> Result<(), OutputError> {
    let folder = dir.join(sub);
    let Ok(entries) = std::fs::read_dir(&folder) else {
        return Ok(());
    };
    for entry in entries {
        let path = entry.map_err(io(&folder))?.path();
        if path.is_file() && !keep.iter().any(|k| k == &path) {
            std::fs::remove_file(&path).map_err(io(&path))?;
        }
    }
    Ok(())
}

/// Writes every output of `results` into `dir` (see the [module docs](self)) and returns what it
/// wrote: the plans, the charts, then `results.json`, `results.csv` and `summary.md`; files of
/// `plans/` and `charts/` it did not write are removed, and so is the checkpoint. Sets each
/// record's `plan_file` to the plan it writes, so call it on the results you keep:
/// `results.json` lists the plan files.
pub fn write_outputs(results: &mut Results, dir: &Path) -> Result<Written, OutputError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mut files = Vec::new();
    let plans_dir = dir.join("plans");
    for (record, plan) in results.runs.iter_mut().zip(&results.plans) {
        let Some(plan) = plan else {
            record.plan_file = None;
            continue;
        };
        std::fs::create_dir_all(&plans_dir).map_err(io(&plans_dir))?;
        let rel = format!("plans/run-{}.json", record.id);
        let path = dir.join(&rel);
        plan.write_json(&path).map_err(|e| OutputError::Plan {
            path: path.clone(),
            message: e.to_string(),
        })?;
        record.plan_file = Some(rel);
        files.push(path);
    }

    remove_others(dir, "plans", &files)?;

    let charts = charts::charts(results)?;
    let charts_dir = dir.join("charts");
    std::fs::create_dir_all(&charts_dir).map_err(io(&charts_dir))?;
    let mut chart_files = Vec::new();
    for c in &charts {
        let path = dir.join(&c.path);
        write_atomic(&path, c.svg.as_bytes()).map_err(io(&path))?;
        chart_files.push(path);
    }
    remove_others(dir, "charts", &chart_files)?;
    files.extend(chart_files);

    let json = serde_json::to_string_pretty(&*results)?;
    let path = dir.join("results.json");
    write_atomic(&path, (json + "\n").as_bytes()).map_err(io(&path))?;
    files.push(path);

    let path = dir.join("results.csv");
    write_atomic(&path, csv::to_csv(&results.runs).as_bytes()).map_err(io(&path))?;
    files.push(path);

    let path = dir.join("summary.md");
    write_atomic(
        &path,
        summary::summary_markdown(results, &charts).as_bytes(),
    )
    .map_err(io(&path))?;
    files.push(path);

    // The results are complete on disk: the checkpoint has served.
    let checkpoint = dir.join(CHECKPOINT_FILE);
    if checkpoint.is_file() {
        std::fs::remove_file(&checkpoint).map_err(io(&checkpoint))?;
    }

    Ok(Written { files, charts })
}
