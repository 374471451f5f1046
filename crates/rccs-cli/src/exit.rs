//! Exit codes of the `rccs` binary and the error type that carries one.
//!
//! | code | meaning |
//! |---|---|
//! | 0 | success: a plan written and verified (`plan`), a valid plan (`verify`), a finished solve (`solve-mps`) |
//! | 1 | no plan: infeasible, unbounded, or a limit reached without any solution |
//! | 2 | bad input: usage, an unreadable or invalid scenario, plan or MPS file, an unusable output path |
//! | 3 | internal failure: a plan that fails verification, a backend error, a figure that cannot be drawn |
//! | 130 | interrupted (SIGINT, SIGTERM or SIGHUP) without a plan; a second signal exits at once with 130 too (an interrupted `plan` that has a verified plan exits 0) |

use std::fmt;
use std::process::ExitCode;

/// The exit codes of `rccs` (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// 0: the command did what it was asked.
    Success,
    /// 1: no plan (infeasible, unbounded, no solution within the limits).
    NoPlan,
    /// 2: bad input (usage, unreadable or invalid files).
    BadInput,
    /// 3: internal failure (a plan failing verification, a backend error).
    Internal,
    /// 130 (128 + SIGINT): interrupted without a plan.
    Interrupted,
}

impl Exit {
    /// The process exit status.
    pub fn code(self) -> u8 {
        match self {
            Exit::Success => 0,
            Exit::NoPlan => 1,
            Exit::BadInput => 2,
            Exit::Internal => 3,
            Exit::Interrupted => crate::interrupt::INTERRUPTED_EXIT,
        }
    }
}

impl From<Exit> for ExitCode {
    fn from(e: Exit) -> ExitCode {
        ExitCode::from(e.code())
    }
}

/// An error for people, with the exit code it ends the process with.
#[derive(Debug)]
pub struct CliError {
    /// The exit code.
    pub exit: Exit,
    /// What went wrong (printed as `error: ...` with its cause chain).
    pub error: anyhow::Error,
}

impl CliError {
    /// A bad-input error (exit 2) with this message.
    pub fn bad_input(message: impl fmt::Display) -> CliError {
        CliError {
            exit: Exit::BadInput,
            error: anyhow::anyhow!("{message}"),
        }
    }

    /// An internal failure (exit 3) with this message.
    pub fn internal(message: impl fmt::Display) -> CliError {
        CliError {
            exit: Exit::Internal,
            error: anyhow::anyhow!("{message}"),
        }
    }

    /// The message with its cause chain on one line; a cause whose text the message already
    /// contains (many errors print their source themselves) is not repeated.
    pub fn message(&self) -> String {
        chain_message(&self.error)
    }
}

/// The Display chain of `e` on one line, without repeating causes already in the text.
pub fn chain_message(e: &anyhow::Error) -> String {
    let mut msg = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !msg.contains(&c) {
            msg.push_str(": ");
            msg.push_str(&c);
        }
    }
    msg
}

/// Attaches an exit code (and optionally a context line) to any error.
pub trait OrExit<T> {
    /// Maps the error to a [`CliError`] with exit code `exit`.
    fn or_exit(self, exit: Exit) -> Result<T, CliError>;
    /// Like [`OrExit::or_exit`], with a context message in front of the error.
    fn or_exit_with<C: fmt::Display>(
        self,
        exit: Exit,
        context: impl FnOnce() -> C,
    ) -> Result<T, CliError>;
}

impl<T, E> OrExit<T> for Result<T, E>
where
    E: Into<anyhow::Error>,
{
    fn or_exit(self, exit: Exit) -> Result<T, CliError> {
        self.map_err(|e| CliError {
            exit,
            error: e.into(),
        })
    }

    fn or_exit_with<C: fmt::Display>(
        self,
        exit: Exit,
        context: impl FnOnce() -> C,
    ) -> Result<T, CliError> {
        self.map_err(|e| CliError {
            exit,
            error: e.into().context(context().to_string()),
        })
    }
}
