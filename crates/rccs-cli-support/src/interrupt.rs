//! SIGINT (Ctrl-C), SIGTERM and SIGHUP while a command of `rccs` or `rccs-bench` solves: the
//! first asks the work to stop (as a time limit would end it, keeping the best plan or the
//! finished runs so far), a second exits at once with status 130.
//!
//! [`Interrupt::install`] blocks the three signals in the calling thread, and so in every thread
//! started after it (a thread inherits its creator's mask), and starts one thread that takes
//! them with `sigwait`. The first signal only raises a flag, which the command polls
//! ([`Interrupt::requested`]): the pipeline's observer returns it from `stop_requested`, so HiGHS
//! and bnb stop at once and CBC and microlp at the end of their running solve. A second signal
//! ends the process with `_exit(130)` (128 + SIGINT): no destructor runs while solver threads may
//! still be working, and the files already written stay whole (every output is renamed into
//! place complete).
//!
//! Why `sigwait` and not a signal handler: CBC's solver library installs its own SIGINT handler
//! whenever it starts a branch-and-bound (`signal(SIGINT, …)`, also for its sub-MIPs), which
//! took Ctrl-C away from a handler of ours — a second Ctrl-C then did nothing. A blocked signal
//! runs no handler at all, whatever a library installs; the waiting thread receives it.
//! Install it early, before any solver starts a thread of its own.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// The exit status of an interrupted command: 128 + SIGINT.
pub const INTERRUPTED_EXIT: u8 = 130;

/// The signals that stop a command: Ctrl-C, `kill`, a closed terminal.
const SIGNALS_TAKEN: [libc::c_int; 3] = [libc::SIGINT, libc::SIGTERM, libc::SIGHUP];

/// The count of signals received, shared with the waiting thread.
static SIGNALS: OnceLock<Arc<AtomicUsize>> = OnceLock::new();

/// A handle on the signals received since [`Interrupt::install`].
#[derive(Debug, Clone)]
pub struct Interrupt {
    signals: Arc<AtomicUsize>,
}

impl Interrupt {
    /// Blocks the signals and starts the thread that takes them (once per process; later calls
    /// return the same handle). `quiet`: that thread itself says "stopping…" on stderr (no
    /// progress display would).
    pub fn install(quiet: bool) -> Result<Interrupt, String> {
        if let Some(signals) = SIGNALS.get() {
            return Ok(Interrupt {
                signals: Arc::clone(signals),
            });
        }
        let set = signal_set()?;
        // SAFETY: `set` is an initialised signal set; a null old-mask pointer is allowed.
        let blocked = unsafe { libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) };
        if blocked != 0 {
            return Err(format!(
                "cannot block SIGINT/SIGTERM/SIGHUP: {}",
                std::io::Error::from_raw_os_error(blocked)
            ));
        }
        let signals = Arc::new(AtomicUsize::new(0));
        let shared = Arc::clone(&signals);
        std::thread::Builder::new()
            .name("rccs-signals".to_string())
            .spawn(move || loop {
                let mut received: libc::c_int = 0;
                // SAFETY: `set` lives in this closure; `received` is a valid out-pointer.
                if unsafe { libc::sigwait(&set, &mut received) } != 0 {
                    continue;
                }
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
            .map_err(|e| format!("cannot start the signal thread: {e}"))?;
        let _ = SIGNALS.set(Arc::clone(&signals));
        Ok(Interrupt { signals })
    }

    /// Whether a first signal came (the solve should stop).
    pub fn requested(&self) -> bool {
        self.signals.load(Ordering::SeqCst) > 0
    }
}

/// The set of [`SIGNALS_TAKEN`].
fn signal_set() -> Result<libc::sigset_t, String> {
    // SAFETY: sigemptyset initialises the zeroed set; sigaddset only adds valid signal numbers.
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        if libc::sigemptyset(&mut set) != 0 {
            return Err("cannot build the signal set".to_string());
        }
        for signal in SIGNALS_TAKEN {
            if libc::sigaddset(&mut set, signal) != 0 {
                return Err(format!("cannot add signal {signal} to the set"));
            }
        }
        Ok(set)
    }
}
