//! Standard output that a closed pipe or a full disk cannot crash.
//!
//! `print!` panics when the write fails (`squeal sweep | head -0`, `> /dev/full`). Tables
//! and JSON go through [`emit`] instead: a closed reader ends the program quietly with the
//! status a shell reports for SIGPIPE (141), any other failure is an ordinary one-line error.
//! Notes for people on standard error go through [`note!`]: when nobody reads them any more
//! (`2>&1 | head -1`) they are dropped instead of crashing the run.

use anyhow::{Context, Result};
use std::io::Write as _;

/// The exit status of a program whose reader went away (128 + SIGPIPE).
pub const CLOSED_PIPE_STATUS: u8 = 141;

/// The reader of standard output has gone away: nothing more to say, to anyone.
#[derive(Debug)]
pub struct ClosedPipe;

impl std::fmt::Display for ClosedPipe {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("standard output was closed")
    }
}

impl std::error::Error for ClosedPipe {}

/// Writes `text` to standard output and flushes it.
pub fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ClosedPipe.into()),
        other => other.context("writing to standard output"),
    }
}

/// Writes `value` as pretty JSON (one trailing newline), refusing a NaN or infinity with an
/// error naming its field, as the result files do.
pub fn emit_json<T: serde::Serialize + ?Sized>(value: &T) -> Result<()> {
    check_finite(value)?;
    emit(&(serde_json::to_string_pretty(value)? + "\n"))
}

/// Refuses a record with a NaN or infinity, naming its field, before anything of it is
/// written to standard output (as JSON or as a table made from it).
pub fn check_finite<T: serde::Serialize + ?Sized>(value: &T) -> Result<()> {
    crate::finite::check_json(value).map_err(|e| anyhow::anyhow!("standard output: {e}"))
}

/// Writes one line to standard error; a failure is ignored (no reader, nothing to tell).
pub fn note_line(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{text}");
}

/// `eprintln!` that cannot panic: formats its arguments and calls [`note_line`].
macro_rules! note {
    ($($arg:tt)*) => {
        $crate::stdout::note_line(&format!($($arg)*))
    };
}
pub(crate) use note;
