//! The safe wrapper around one HiGHS instance (`highs-sys`): creation and destruction, options,
//! the bulk load of the model, the MIP start, infos and the solution. Every `unsafe` call to HiGHS
//! outside the callback lives here, each with the reason it is sound.
//!
//! A [`Highs`] is created, loaded, solved and destroyed inside one call to
//! [`Backend::run`](crate::Backend::run), on the calling OS thread; it never crosses threads (it
//! holds a raw pointer, so it is not `Send`).

use super::{solver_error, MIP_ABS_GAP, NAME, PRESOLVE_RULES_OFF};
use crate::{BackendError, MipStart, SolveOptions, Verbosity};
use highs_sys::*;
use rccs_ir::{MilpModel, Sense, VarKind};
use std::ffi::{c_void, CStr};
use std::ptr::{self, NonNull};

pub(super) use highs_sys::{HighsInt, SOLUTION_STATUS_FEASIBLE};

/// The linked HiGHS version as `major.minor.patch`.
pub(super) fn version() -> String {
    // SAFETY: these functions take no arguments, touch no state and return plain integers.
    let (major, minor, patch) = unsafe {
        (
            Highs_versionMajor(),
            Highs_versionMinor(),
            Highs_versionPatch(),
        )
    };
    format!("{major}.{minor}.{patch}")
}

pub(super) fn to_highs_int(value: usize, what: &str) -> Result<HighsInt, BackendError> {
    HighsInt::try_from(value).map_err(|_| BackendError::Rejected {
        backend: NAME,
        message: format!("{what} ({value}) exceeds HiGHS's index range"),
    })
}

/// One HiGHS instance, destroyed on drop. Not `Send` (it holds a raw pointer): it stays on its thread.
pub(super) struct Highs {
    ptr: NonNull<c_void>,
}

impl Drop for Highs {
    fn drop(&mut self) {
        // SAFETY: `ptr` came from `Highs_create`, is destroyed exactly once here, and no callback is
        // running (callbacks only run inside `Highs_run`, which has returned).
        unsafe { Highs_destroy(self.ptr.as_ptr()) }
    }
}

impl Highs {
    /// The raw instance pointer, for the callback run (`callbacks.rs`).
    pub(super) fn as_ptr(&self) -> *mut c_void {
        self.ptr.as_ptr()
    }

    pub(super) fn new() -> Result<Self, BackendError> {
        // SAFETY: `Highs_create` has no preconditions; a null result is handled below.
        let raw = unsafe { Highs_create() };
        let ptr =
            NonNull::new(raw).ok_or_else(|| solver_error("Highs_create returned null".into()))?;
        let mut highs = Highs { ptr };
        // Quiet from the very first call (HiGHS prints its banner on some setters otherwise).
        highs.set_bool(c"output_flag", false)?;
        Ok(highs)
    }

    pub(super) fn check(&self, status: HighsInt, what: &str) -> Result<(), BackendError> {
        if status == STATUS_ERROR {
            Err(BackendError::Rejected {
                backend: NAME,
                message: format!("{what} failed"),
            })
        } else {
            Ok(())
        }
    }

    fn set_bool(&mut self, name: &CStr, value: bool) -> Result<(), BackendError> {
        // SAFETY: `ptr` is a live instance; `name` is a NUL-terminated string that outlives the call.
        let s = unsafe { Highs_setBoolOptionValue(self.ptr.as_ptr(), name.as_ptr(), value.into()) };
        self.check(s, &format!("setting option {name:?}"))
    }

    fn set_int(&mut self, name: &CStr, value: HighsInt) -> Result<(), BackendError> {
        // SAFETY: as in `set_bool`.
        let s = unsafe { Highs_setIntOptionValue(self.ptr.as_ptr(), name.as_ptr(), value) };
        self.check(s, &format!("setting option {name:?} to {value}"))
    }

    fn set_double(&mut self, name: &CStr, value: f64) -> Result<(), BackendError> {
        // SAFETY: as in `set_bool`.
        let s = unsafe { Highs_setDoubleOptionValue(self.ptr.as_ptr(), name.as_ptr(), value) };
        self.check(s, &format!("setting option {name:?} to {value}"))
    }

    pub(super) fn configure(
        &mut self,
        options: &SolveOptions,
        remaining_s: Option<f64>,
    ) -> Result<(), BackendError> {
        match options.verbosity {
            Verbosity::Quiet => {
                self.set_bool(c"output_flag", false)?;
                self.set_bool(c"log_to_console", false)?;
            }
            Verbosity::Normal | Verbosity::Verbose => {
                self.set_bool(c"output_flag", true)?;
                self.set_bool(c"log_to_console", true)?;
                if options.verbosity == Verbosity::Verbose {
                    self.set_int(c"log_dev_level", 1)?;
                }
            }
        }
        if let Some(t) = remaining_s {
            self.set_double(c"time_limit", t.max(0.0))?;
        }
        self.set_double(c"mip_rel_gap", options.relative_gap)?;
        self.set_double(c"mip_abs_gap", MIP_ABS_GAP)?;
        // HiGHS 1.16's MIP presolve returns wrong optima ("optimal" above a verified plan's
        // objective, or "infeasible") on two plan models with the flow + hull encodings
        // (tests/data/flow_hull_*.mps, checked against CBC, bnb and presolve off); switching
        // off its dominated-column reduction gives the right optimum on every seed.
        self.set_int(c"presolve_rule_off", PRESOLVE_RULES_OFF)?;
        let threads = to_highs_int(options.threads, "threads")?;
        self.set_int(c"threads", threads)?;
        // HiGHS seeds are in [0, i32::MAX].
        let seed = options.seed % (i32::MAX as u64 + 1);
        self.set_int(c"random_seed", to_highs_int(seed as usize, "random_seed")?)?;
        if let Some(nodes) = options.node_limit {
            // HiGHS counts nodes in its int type; a larger limit is no limit in practice.
            let nodes = HighsInt::try_from(nodes).unwrap_or(HighsInt::MAX);
            self.set_int(c"mip_max_nodes", nodes)?;
        }
        Ok(())
    }

    /// Sets HiGHS's `objective_bound` (the MIP search's initial upper limit: nodes whose bound is
    /// not below it are pruned) from [`SolveOptions::objective_cutoff`], for minimisation models.
    ///
    /// The bundled HiGHS 1.16.0 honours it in MIP solves; HiGHS 1.16.1 ignores it there (it warns
    /// that the option "is currently interpreted incorrectly in the MIP solver" and resets it to
    /// +∞), which would make every cutoff a no-op: sound, but the test `objective_cutoff_is_sound`
    /// (which requires HiGHS to prune) fails on such an upgrade, so it cannot pass unnoticed.
    pub(super) fn set_cutoff(
        &mut self,
        options: &SolveOptions,
        sense: Sense,
    ) -> Result<(), BackendError> {
        match (options.objective_cutoff, sense) {
            (Some(c), Sense::Minimize) if c.is_finite() => self.set_double(c"objective_bound", c),
            _ => Ok(()),
        }
    }

    pub(super) fn load(&mut self, model: &MilpModel, costs: &[f64]) -> Result<(), BackendError> {
        let n = model.num_vars();
        let m = model.num_rows();
        let csc = model.csc();
        let num_col = to_highs_int(n, "column count")?;
        let num_row = to_highs_int(m, "row count")?;
        let num_nz = to_highs_int(csc.nnz(), "nonzero count")?;
        let starts = csc
            .starts
            .iter()
            .map(|&s| to_highs_int(s, "column start"))
            .collect::<Result<Vec<_>, _>>()?;
        let index = csc
            .indices
            .iter()
            .map(|&i| to_highs_int(i, "row index"))
            .collect::<Result<Vec<_>, _>>()?;
        let col_lower: Vec<f64> = model.vars().iter().map(|v| v.lower).collect();
        let col_upper: Vec<f64> = model.vars().iter().map(|v| v.upper).collect();
        let row_lower: Vec<f64> = model.rows().iter().map(|r| r.lower).collect();
        let row_upper: Vec<f64> = model.rows().iter().map(|r| r.upper).collect();
        let sense = match model.objective().sense {
            Sense::Minimize => OBJECTIVE_SENSE_MINIMIZE,
            Sense::Maximize => OBJECTIVE_SENSE_MAXIMIZE,
        };
        let offset = model.objective().constant;
        if costs.len() != n {
            return Err(solver_error(format!(
                "objective has {} coefficients for {n} columns",
                costs.len()
            )));
        }
        // Empty vectors have dangling (non-null) pointers; HiGHS reads nothing from them.
        let status = if model.has_integers() {
            let integrality: Vec<HighsInt> = model
                .vars()
                .iter()
                .map(|v| match v.kind {
                    VarKind::Continuous => VAR_TYPE_CONTINUOUS,
                    VarKind::Integer | VarKind::Binary => VAR_TYPE_INTEGER,
                })
                .collect();
            // SAFETY: every array has the length HiGHS expects for `num_col`, `num_row` and `num_nz`
            // (CSC starts have n + 1 entries, HiGHS reads the first n), all outlive the call, and HiGHS
            // copies them.
            unsafe {
                Highs_passMip(
                    self.ptr.as_ptr(),
                    num_col,
                    num_row,
                    num_nz,
                    MATRIX_FORMAT_COLUMN_WISE,
                    sense,
                    offset,
                    costs.as_ptr(),
                    col_lower.as_ptr(),
                    col_upper.as_ptr(),
                    row_lower.as_ptr(),
                    row_upper.as_ptr(),
                    starts.as_ptr(),
                    index.as_ptr(),
                    csc.values.as_ptr(),
                    integrality.as_ptr(),
                )
            }
        } else {
            // SAFETY: as for `Highs_passMip`, without the integrality array.
            unsafe {
                Highs_passLp(
                    self.ptr.as_ptr(),
                    num_col,
                    num_row,
                    num_nz,
                    MATRIX_FORMAT_COLUMN_WISE,
                    sense,
                    offset,
                    costs.as_ptr(),
                    col_lower.as_ptr(),
                    col_upper.as_ptr(),
                    row_lower.as_ptr(),
                    row_upper.as_ptr(),
                    starts.as_ptr(),
                    index.as_ptr(),
                    csc.values.as_ptr(),
                )
            }
        };
        self.check(status, "loading the model")
    }

    pub(super) fn set_start(&mut self, start: &MipStart) -> Result<(), BackendError> {
        let status = match start {
            MipStart::Full(x) => {
                // SAFETY: `x` has one value per column (checked by `SolveOptions::validate` in `run`);
                // the other arrays are optional and passed as null; HiGHS copies the values.
                unsafe {
                    Highs_setSolution(
                        self.ptr.as_ptr(),
                        x.as_ptr(),
                        ptr::null(),
                        ptr::null(),
                        ptr::null(),
                    )
                }
            }
            MipStart::Partial(pairs) => {
                let index = pairs
                    .iter()
                    .map(|(v, _)| to_highs_int(v.0, "MIP start index"))
                    .collect::<Result<Vec<_>, _>>()?;
                let value: Vec<f64> = pairs.iter().map(|&(_, v)| v).collect();
                let count = to_highs_int(pairs.len(), "MIP start length")?;
                // SAFETY: `index` and `value` both have `count` entries, indices are in range (checked by
                // `SolveOptions::validate` in `run`), and HiGHS copies them.
                unsafe {
                    Highs_setSparseSolution(
                        self.ptr.as_ptr(),
                        count,
                        index.as_ptr(),
                        value.as_ptr(),
                    )
                }
            }
        };
        self.check(status, "setting the MIP start")
    }

    pub(super) fn model_status(&self) -> HighsInt {
        // SAFETY: `ptr` is a live instance.
        unsafe { Highs_getModelStatus(self.ptr.as_ptr()) }
    }

    pub(super) fn int_info(&self, name: &CStr) -> Option<HighsInt> {
        let mut value: HighsInt = 0;
        // SAFETY: `ptr` is live, `name` NUL-terminated, `value` a valid out-pointer of the right type.
        let s = unsafe { Highs_getIntInfoValue(self.ptr.as_ptr(), name.as_ptr(), &mut value) };
        (s == STATUS_OK).then_some(value)
    }

    pub(super) fn int64_info(&self, name: &CStr) -> Option<i64> {
        let mut value: i64 = 0;
        // SAFETY: as in `int_info`, with an int64 out-pointer.
        let s = unsafe { Highs_getInt64InfoValue(self.ptr.as_ptr(), name.as_ptr(), &mut value) };
        (s == STATUS_OK).then_some(value)
    }

    pub(super) fn double_info(&self, name: &CStr) -> Option<f64> {
        let mut value = 0.0;
        // SAFETY: as in `int_info`, with a double out-pointer.
        let s = unsafe { Highs_getDoubleInfoValue(self.ptr.as_ptr(), name.as_ptr(), &mut value) };
        (s == STATUS_OK).then_some(value)
    }

    /// Column values and row duals.
    pub(super) fn solution(
        &self,
        n: usize,
        m: usize,
    ) -> Result<(Vec<f64>, Vec<f64>), BackendError> {
        // SAFETY: `ptr` is a live instance.
        let (cols, rows) = unsafe {
            (
                Highs_getNumCol(self.ptr.as_ptr()),
                Highs_getNumRow(self.ptr.as_ptr()),
            )
        };
        if usize::try_from(cols).ok() != Some(n) || usize::try_from(rows).ok() != Some(m) {
            return Err(solver_error(format!(
                "HiGHS holds {cols} columns and {rows} rows, the model has {n} and {m}"
            )));
        }
        let mut col_value = vec![0.0; n];
        let mut col_dual = vec![0.0; n];
        let mut row_value = vec![0.0; m];
        let mut row_dual = vec![0.0; m];
        // SAFETY: each buffer has the length HiGHS writes (its column and row counts, checked above).
        let s = unsafe {
            Highs_getSolution(
                self.ptr.as_ptr(),
                col_value.as_mut_ptr(),
                col_dual.as_mut_ptr(),
                row_value.as_mut_ptr(),
                row_dual.as_mut_ptr(),
            )
        };
        self.check(s, "reading the solution")?;
        Ok((col_value, row_dual))
    }
}
