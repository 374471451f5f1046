//! The HiGHS run with the C callback attached: improving MIP solutions become incumbents (with their
//! solution), the MIP-interrupt callback feeds the dual bound, the node count and ticks, the simplex and
//! IPM interrupt callbacks tick during LP solves, and every interrupt callback stops HiGHS
//! (`user_interrupt = 1`) once the deadline has passed or the recorder asks to stop.
//!
//! Threading: HiGHS keeps one task scheduler per OS thread, sized by the `threads` option of the first
//! solve on that thread; when a later solve on the same thread asks for a different count, the backend
//! resets that thread's scheduler first (HiGHS refuses to run otherwise). Callbacks that HiGHS might
//! issue from one of its worker threads only read the deadline and set an atomic stop flag; the
//! recorder (which is not `Send`) is touched only on the thread that called `run`. A panic inside the
//! callback (an observer's) never unwinds into C: it is caught, HiGHS is interrupted, and the panic
//! resumes once `Highs_run` has returned.

use super::ffi::{to_highs_int, Highs, HighsInt};
use crate::{BackendError, ProgressRecorder};
use highs_sys::*;
use std::any::Any;
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_void};
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::thread::{self, ThreadId};
use std::time::Instant;

thread_local! {
    /// The `threads` value this OS thread's HiGHS scheduler was created with (by this backend).
    static SCHEDULER_THREADS: Cell<Option<HighsInt>> = const { Cell::new(None) };
}

impl Highs {
    /// Runs HiGHS with the progress callback attached; re-raises any panic caught inside the callback.
    pub(super) fn run_with_callback(
        &mut self,
        recorder: &mut ProgressRecorder<'_>,
        threads: usize,
    ) -> Result<HighsInt, BackendError> {
        let threads = to_highs_int(threads, "threads")?;
        if SCHEDULER_THREADS.get() != Some(threads) {
            // SAFETY: no HiGHS instance is running on this thread (runs are synchronous), so its
            // scheduler may be shut down; HiGHS creates a new one with `threads` workers on the next run.
            unsafe { Highs_resetThreadScheduler(1) };
            SCHEDULER_THREADS.set(Some(threads));
        }
        let deadline = recorder.deadline();
        // SAFETY: `ptr` is a live instance.
        let num_col = usize::try_from(unsafe { Highs_getNumCol(self.as_ptr()) }).unwrap_or(0);
        let ctx = CallbackContext {
            recorder: RefCell::new(recorder),
            owner: thread::current().id(),
            deadline,
            stop: AtomicBool::new(false),
            panic: Mutex::new(None),
            num_col,
        };
        let user_data = ptr::from_ref(&ctx).cast_mut().cast::<c_void>();
        // SAFETY: `callback` matches HiGHS's C callback signature; `user_data` points to `ctx`, which
        // outlives `Highs_run` below, after which HiGHS no longer calls back (the instance is destroyed
        // before `ctx` could be reused).
        let s = unsafe { Highs_setCallback(self.as_ptr(), Some(callback), user_data) };
        self.check(s, "setting the callback")?;
        for kind in [
            kHighsCallbackMipImprovingSolution,
            kHighsCallbackMipInterrupt,
            kHighsCallbackSimplexInterrupt,
            kHighsCallbackIpmInterrupt,
        ] {
            // SAFETY: `ptr` is a live instance and `kind` a valid callback type constant.
            let s = unsafe { Highs_startCallback(self.as_ptr(), kind) };
            self.check(s, "starting a callback")?;
        }
        // SAFETY: the model is loaded; the callback and its data stay valid for the whole call.
        let status = unsafe { Highs_run(self.as_ptr()) };
        // Detach the callback so nothing can reach `ctx` once it is gone.
        for kind in [
            kHighsCallbackMipImprovingSolution,
            kHighsCallbackMipInterrupt,
            kHighsCallbackSimplexInterrupt,
            kHighsCallbackIpmInterrupt,
        ] {
            // SAFETY: as for `Highs_startCallback`.
            unsafe { Highs_stopCallback(self.as_ptr(), kind) };
        }
        let panic = ctx
            .panic
            .into_inner()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some(payload) = panic {
            resume_unwind(payload);
        }
        Ok(status)
    }
}

/// What the C callback sees through its `user_data` pointer.
///
/// HiGHS calls back on the thread running `Highs_run` (the owner); should it ever call from one of
/// its worker threads, only the `Sync` parts (deadline, stop flag, panic slot) are touched there.
struct CallbackContext<'r, 'o> {
    /// Touched only on `owner`.
    recorder: RefCell<&'r mut ProgressRecorder<'o>>,
    owner: ThreadId,
    deadline: Option<Instant>,
    stop: AtomicBool,
    panic: Mutex<Option<Box<dyn Any + Send>>>,
    /// The model's column count (an improving solution of another length is not handed on).
    num_col: usize,
}

impl CallbackContext<'_, '_> {
    /// Handles one callback; returns whether HiGHS should stop.
    fn handle(&self, kind: c_int, out: Option<&HighsCallbackDataOut>) -> bool {
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            self.stop.store(true, Ordering::Relaxed);
        }
        if thread::current().id() == self.owner {
            if let Ok(mut rec) = self.recorder.try_borrow_mut() {
                if let Some(out) = out {
                    if kind == kHighsCallbackMipImprovingSolution {
                        match improving_solution(out, self.num_col) {
                            Some(x) => rec.incumbent_solution(out.objective_function_value, x),
                            None => rec.incumbent(out.objective_function_value),
                        }
                    }
                    if kind == kHighsCallbackMipImprovingSolution
                        || kind == kHighsCallbackMipInterrupt
                    {
                        rec.bound(out.mip_dual_bound);
                        if let Ok(n) = u64::try_from(out.mip_node_count) {
                            rec.nodes(n);
                        }
                    }
                }
                rec.tick();
                if rec.should_stop() {
                    self.stop.store(true, Ordering::Relaxed);
                }
            }
        }
        self.stop.load(Ordering::Relaxed)
    }
}

/// The improving solution HiGHS hands to its callback, when it has the model's column count.
fn improving_solution(out: &HighsCallbackDataOut, num_col: usize) -> Option<&[f64]> {
    let len = usize::try_from(out.mip_solution_size).ok()?;
    if out.mip_solution.is_null() || len != num_col || len == 0 {
        return None;
    }
    // SAFETY: HiGHS points `mip_solution` at `mip_solution_size` doubles, valid during the
    // callback; the slice does not outlive it (the recorder's observers only borrow it).
    Some(unsafe { std::slice::from_raw_parts(out.mip_solution, len) })
}

/// The C callback HiGHS calls; never unwinds (panics are caught, stored and re-raised after the run).
unsafe extern "C" fn callback(
    kind: c_int,
    _message: *const c_char,
    data_out: *const HighsCallbackDataOut,
    data_in: *mut HighsCallbackDataIn,
    user_data: *mut c_void,
) {
    if user_data.is_null() {
        return;
    }
    // SAFETY: `user_data` is the `CallbackContext` installed by `run_with_callback`, alive for the
    // whole `Highs_run`; only shared references are created, mutation goes through cells and atomics.
    let ctx = unsafe { &*user_data.cast_const().cast::<CallbackContext<'_, '_>>() };
    // SAFETY: HiGHS passes either null or a pointer to a data-out struct valid during the callback.
    let out = unsafe { data_out.as_ref() };
    let result = catch_unwind(AssertUnwindSafe(|| ctx.handle(kind, out)));
    let stop = match result {
        Ok(stop) => stop,
        Err(payload) => {
            if let Ok(mut slot) = ctx.panic.lock() {
                slot.get_or_insert(payload);
            }
            ctx.stop.store(true, Ordering::Relaxed);
            true
        }
    };
    let is_interrupt = kind == kHighsCallbackMipInterrupt
        || kind == kHighsCallbackSimplexInterrupt
        || kind == kHighsCallbackIpmInterrupt;
    // HiGHS asserts that non-interrupt callbacks never ask to interrupt.
    if stop && is_interrupt && !data_in.is_null() {
        // SAFETY: HiGHS passes a data-in struct valid and writable during the callback.
        unsafe { (*data_in).user_interrupt = 1 };
    }
}
