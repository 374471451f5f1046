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
/// start, across threads (the race's two sides, the decomposition's items).
static NEXT: AtomicUsize = AtomicUsize::new(0);

/// Writes `model` as `NNNN-<label>.mps` into [`PipelineOptions::write_models`] (nothing when it is
/// `None`), creating the directory. A file that cannot be written is an error naming it.
pub(super) fn write_model(
    options: &PipelineOptions,
    label: &str,
    model: &MilpModel,
) -> Result<(), PipelineError> {
    let Some(dir) = &options.write_models else {
        return Ok(());
    };
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let path = dir.join(format!("{n:04}-{label}.mps"));
    let failed = |message: String| PipelineError::WriteModel {
        path: path.display().to_string(),
        message,
    };
    std::fs::create_dir_all(dir).map_err(|e| failed(e.to_string()))?;
    write_mps_file(model, &path).map_err(|e| failed(e.to_string()))?;
    log::debug!("model written: {}", path.display());
    Ok(())
}
