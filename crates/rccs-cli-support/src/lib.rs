//! What the `rccs` and `rccs-bench` command lines share: the Ctrl-C handling of long solves
//! ([`interrupt`]) and the log output of the libraries ([`init_logging`]).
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
