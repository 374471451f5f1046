//! SIGINT (Ctrl-C), SIGTERM and SIGHUP while a command of `rccs` or `rccs-bench` solves: the
//! first asks the work to stop (as a time limit would end it, keeping the best plan or the
//! finished runs so far), a second exits at once with status 130.
//!
//! [`Interrupt::install`] sets the process's handler (the `ctrlc` crate; the handler runs on a
//! thread of its own, not in signal context). The first signal only raises a flag, which the
//! command polls ([`Interrupt::requested`]): the pipeline's observer returns it from
//! `stop_requested`, so HiGHS and bnb stop at once and CBC and microlp at the end of their running
//! solve. A second signal ends the process with `_exit(130)` (128 + SIGINT): no destructor runs
//! while solver threads may still be working, and the files already written stay whole (every
//! output is renamed into place complete).
//!
//! CBC's solver library installs its own SIGINT handler while it solves (`signal(SIGINT, …)` in
//! `CbcMain1`), which would take Ctrl-C away from this one: the run would go on to its next
//! phase and a second Ctrl-C would not exit. [`Interrupt::install`] therefore also starts a
//! thread that puts this handler back within [`REASSERT_EVERY`] whenever a library replaced it.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

/// How often the handler is checked and put back if a library replaced it.
pub const REASSERT_EVERY: Duration = Duration::from_millis(20);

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
        keep_sigint_handler()?;
        let _ = SIGNALS.set(Arc::clone(&signals));
        Ok(Interrupt { signals })
    }

    /// Whether a first signal came (the solve should stop).
    pub fn requested(&self) -> bool {
        self.signals.load(Ordering::SeqCst) > 0
    }
}

/// Saves the SIGINT disposition just installed and starts the thread that restores it whenever
/// it changes (see the module documentation).
fn keep_sigint_handler() -> Result<(), String> {
    // SAFETY: sigaction with a null new action only reads the current disposition into `saved`,
    // a zeroed sigaction struct (a valid bit pattern for it).
    let mut saved: libc::sigaction = unsafe { std::mem::zeroed() };
    if unsafe { libc::sigaction(libc::SIGINT, std::ptr::null(), &mut saved) } != 0 {
        return Err(format!(
            "cannot read the SIGINT handler: {}",
            std::io::Error::last_os_error()
        ));
    }
    std::thread::Builder::new()
        .name("rccs-sigint".to_string())
        .spawn(move || loop {
            std::thread::sleep(REASSERT_EVERY);
            // SAFETY: as above for the read; the write installs the disposition read from the
            // kernel after ctrlc set it, unchanged.
            let mut now: libc::sigaction = unsafe { std::mem::zeroed() };
            unsafe {
                if libc::sigaction(libc::SIGINT, std::ptr::null(), &mut now) == 0
                    && now.sa_sigaction != saved.sa_sigaction
                {
                    libc::sigaction(libc::SIGINT, &saved, std::ptr::null_mut());
                }
            }
        })
        .map(|_| ())
        .map_err(|e| format!("cannot start the signal thread: {e}"))
}
