//! The process-wide lock around CBC.
//!
//! CBC is not thread-safe (its solver driver uses global state). `coin_cbc`'s `singlethread-cbc` lock only
//! guards model creation, `solve`, cloning and destruction — verified in `coin_cbc` 0.1.9's `raw.rs`
//! (`lock(|| ...)` wraps `Cbc_newModel`, `Cbc_solve`, `Cbc_clone` and `Cbc_deleteModel` only). This
//! backend therefore holds its own process-wide lock for the whole life of a CBC model — creation,
//! loading, parameters, solve, every query and destruction — so every CBC call of this backend is
//! serialised; `solve` additionally takes `coin_cbc`'s lock inside it, which also keeps other `coin_cbc`
//! users in the process out. The only call made without the lock is `Cbc_getVersion`, which returns a
//! compile-time constant string. Concurrent solves therefore queue; the wait counts against each solve's
//! time limit (a solve whose deadline passes while it waits ends as `no_solution`, or `feasible` with its
//! full MIP start when that start passes the IR checker), and [`ProgressRecorder::should_stop`] is
//! polled while waiting.

use crate::ProgressRecorder;
use std::sync::{Mutex, MutexGuard, TryLockError};
use std::time::Duration;

/// The process-wide lock held for the whole life of every CBC model of this backend.
static CBC_LOCK: Mutex<()> = Mutex::new(());

/// Waits for [`CBC_LOCK`], ticking the recorder; `None` when the deadline passes or a stop is requested.
pub(super) fn wait_for_lock(
    recorder: &mut ProgressRecorder<'_>,
) -> Option<MutexGuard<'static, ()>> {
    loop {
        match CBC_LOCK.try_lock() {
            Ok(guard) => return Some(guard),
            // The lock guards no data, only CBC's global state, which a panic on the Rust side (e.g. an
            // observer) cannot have left half-written: keep going.
            Err(TryLockError::Poisoned(poisoned)) => return Some(poisoned.into_inner()),
            Err(TryLockError::WouldBlock) => {
                if recorder.should_stop() {
                    return None;
                }
                recorder.tick();
                std::thread::sleep(Duration::from_millis(2));
            }
        }
    }
}
