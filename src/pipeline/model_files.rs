//! Writing every model the pipeline hands a backend as a free-MPS file
//! ([`PipelineOptions::write_models`]).
//!
//! The files let a user solve exactly what a phase solved with another backend (`rccs solve-mps
//! FILE -b bnb`) or cross-check backends on them (`scripts/cross-check-models.py`): a receding
//! window, a visit schedule of the horizon decomposition or a restricted phase is otherwise built
//! only in memory. A file holds the model (a queue item's with its bounds applied); MIP starts,
//! objective cutoffs and time limits are not part of MPS and are not written.

use super::{PipelineError, PipelineOptions};
use rccs_model::ir::mps::write_mps_file;
use rccs_model::ir::MilpModel;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The number of the next file: the files of one process are numbered in the order their solves
/// start, across threads (the race's two sides, the decomposition's items), after the files
/// already in the directory (a second run into it adds to the first run's files).
static NEXT: AtomicUsize = AtomicUsize::new(0);

/// One past the highest `NNNN` of the `NNNN-….mps` files in `dir` (0 for none).
fn after_existing(dir: &std::path::Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .filter_map(|e| {
            let name = e.ok()?.file_name();
            let name = name.to_str()?;
            let (number, rest) = name.split_once('-')?;
            rest.ends_with(".mps")
                .then(|| number.parse::<usize>().ok())?
        })
        .max()
        .map_or(0, |n| n + 1)
}

/// Writes `model` as `NNNN-<label>.mps` into [`PipelineOptions::write_models`] (nothing when it is
/// `None`), creating the directory; no file already there is overwritten. A file that cannot be
/// written is an error naming it.
pub(super) fn write_model(
    options: &PipelineOptions,
    label: &str,
    model: &MilpModel,
) -> Result<(), PipelineError> {
    let Some(dir) = &options.write_models else {
        return Ok(());
    };
    let failed = |path: &std::path::Path, e: &dyn std::fmt::Display| PipelineError::WriteModel {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| failed(dir, &e))?;
    NEXT.fetch_max(after_existing(dir), Ordering::Relaxed);
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let path = dir.join(format!("{n:04}-{label}.mps"));
    write_mps_file(model, &path).map_err(|e| failed(&path, &e))?;
    log::debug!("model written: {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_continue_after_the_files_already_there() {
        let dir = std::env::temp_dir().join(format!("rccs-model-files-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(after_existing(&dir), 0);
        std::fs::create_dir_all(&dir).expect("dir");
        for name in [
            "0003-probe.mps",
            "0011-receding-window2.mps",
            "notes.txt",
            "x-1.mps",
        ] {
            std::fs::write(dir.join(name), "").expect("file");
        }
        assert_eq!(after_existing(&dir), 12);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
