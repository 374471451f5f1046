//! What the `rccs` and `rccs-bench` command lines share: the Ctrl-C handling of long solves
//! ([`interrupt`]), the log output of the libraries ([`init_logging`]) and a quiet exit when
//! stdout's reader goes away ([`is_broken_pipe`]).
//!
//! This crate is linked by the two binaries only; the libraries that users link (`rccs`,
//! `rccs-model`, `rccs-ir`, `rccs-backends`, `rccs-bench`) do not depend on it.

pub mod interrupt;

/// Routes the `log` records of the libraries (the solvers' statistics, a checkpoint that cannot
/// be written) to stderr: warnings by default, more with `-v` (repeated: `info`, `debug`,
/// `trace`), or whatever `RUST_LOG` says.
pub fn init_logging(verbose: u8) {
    let level = match verbose {
        0 => "warn",
        1 => "info",
        2 => "debug",
        _ => "trace",
    };
    let env = env_logger::Env::default().default_filter_or(level);
    // A binary calls this once from main; a second initialisation would only be refused, so the
    // error is ignored.
    let _ = env_logger::Builder::from_env(env)
        .format_timestamp_millis()
        .try_init();
}

/// Exit status when stdout's reader has gone away: that of a command killed by SIGPIPE
/// (128 + 13), since the work may be unfinished.
pub const BROKEN_PIPE_EXIT: i32 = 128 + 13;

/// The message of a panic (its `&str` or `String` payload).
pub fn panic_message(info: &std::panic::PanicHookInfo<'_>) -> String {
    info.payload()
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| info.payload().downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown failure".to_string())
}

/// Whether a panic's message is std's print macros failing on a closed stdout or stderr (EPIPE,
/// os error 32: `rccs-bench list … | head`). Not a bug: a binary's panic hook then exits quietly
/// with [`BROKEN_PIPE_EXIT`].
///
/// ```
/// use rccs_cli_support::is_broken_pipe;
/// assert!(is_broken_pipe("failed printing to stdout: Broken pipe (os error 32)"));
/// assert!(!is_broken_pipe("index out of bounds"));
/// ```
pub fn is_broken_pipe(message: &str) -> bool {
    message.starts_with("failed printing to std") && message.contains("os error 32")
}
