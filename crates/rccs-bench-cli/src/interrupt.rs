//! SIGINT (Ctrl-C), SIGTERM and SIGHUP while `rccs-bench run` runs an experiment: the first
//! stops the running run (as its time limit would, keeping what it found) and starts no other,
//! a second exits at once with status 130 (the same handling as `rccs plan`'s).
//!
//! [`Interrupt::install`] sets the process's handler (the `ctrlc` crate; the handler runs on a
//! thread of its own, not in signal context). The first signal only raises a flag, which the
//! executor polls through an observer ([`Interrupt::requested`]): HiGHS and bnb stop at once, CBC
//! and microlp at the end of their running solve. A second signal ends the process with
//! `_exit(130)` (128 + SIGINT): no destructor runs while solver threads may still be working, and
//! the files already written stay whole (every output is renamed into place complete; the
//! checkpoint `results.partial.json` keeps the finished runs' records).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// The exit status of an interrupted command: 128 + SIGINT.
pub const INTERRUPTED_EXIT: u8 = 130;

/// The count of signals received, shared with the handler.
static SIGNALS: OnceLock<Arc<AtomicUsize>> = OnceLock::new();

/// A handle on the signals received since [`Interrupt::install`].
#[derive(Debug, Clone)]
pub struct Interrupt {
    signals: Arc<AtomicUsize>,
}

impl Interrupt {
    /// Installs the handler (once per process; later calls return the same handle). `quiet`:
    /// the handler itself says "stopping…" on stderr (no progress display would).
    pub fn install(quiet: bool) -> Result<Interrupt, String> {
        if let Some(signals) = SIGNALS.get() {
            return Ok(Interrupt {
                signals: Arc::clone(signals),
            });
        }
        let signals = Arc::new(AtomicUsize::new(0));
        let shared = Arc::clone(&signals);
        ctrlc::set_handler(move || {
            let before = shared.fetch_add(1, Ordering::SeqCst);
            if before >= 1 {
                eprintln!("\naborted: second interrupt, exiting at once (status 130)");
                // SAFETY: `_exit` ends the process without running destructors or atexit
                // handlers, which solver threads still running could not survive.
                unsafe { libc::_exit(i32::from(INTERRUPTED_EXIT)) };
            }
            if quiet {
                eprintln!("stopping… (Ctrl-C again to abort)");
            }
        })
        .map_err(|e| format!("cannot install the Ctrl-C handler: {e}"))?;
        let _ = SIGNALS.set(Arc::clone(&signals));
        Ok(Interrupt { signals })
    }

    /// Whether a first signal came (the solve should stop).
    pub fn requested(&self) -> bool {
        self.signals.load(Ordering::SeqCst) > 0
    }
}
