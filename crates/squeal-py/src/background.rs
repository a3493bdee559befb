//! Long computations with the GIL released, reporting progress and obeying Ctrl-C.
//!
//! The work runs on a worker thread (and whatever rayon pool it starts); the calling thread
//! waits with the GIL released and wakes every [`POLL`] to call the Python progress callback
//! `progress(done, total)` (with the GIL, on the calling thread, only when `done` changed)
//! and to check for signals (`Python::check_signals`: Ctrl-C raises `KeyboardInterrupt` on
//! the main thread). When either raises, the work is told to stop (its `keep_going`
//! returns `false` from then on), the calling thread waits for it to end (with the GIL
//! released), and the exception is raised.

use crate::errors::to_py;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{RecvTimeoutError, channel};
use std::time::Duration;

/// How often a waiting call wakes to report progress and check for Ctrl-C.
pub const POLL: Duration = Duration::from_millis(100);

/// Runs `work` in the background. `work` calls its argument after each step (of `total`)
/// and stops early when it returns `false`.
pub fn run<T, F>(py: Python<'_>, progress: Option<&Py<PyAny>>, total: usize, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&(dyn Fn() -> bool + Sync)) -> anyhow::Result<T> + Send,
{
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (tx, mut rx) = channel();
    std::thread::scope(|s| {
        s.spawn(|| {
            let result = work(&|| {
                done.fetch_add(1, Ordering::Relaxed);
                !stop.load(Ordering::Relaxed)
            });
            // The receiver is gone only if the calling thread panicked.
            let _ = tx.send(result);
        });
        let mut reported = usize::MAX;
        loop {
            let (back, got) = py.detach(move || {
                let got = rx.recv_timeout(POLL);
                (rx, got)
            });
            rx = back;
            let now = done.load(Ordering::Relaxed).min(total);
            let checked = match progress {
                Some(callback) if now != reported => {
                    reported = now;
                    callback.call1(py, (now, total)).map(drop)
                }
                _ => Ok(()),
            }
            .and_then(|()| py.check_signals());
            match (got, checked) {
                (Ok(result), Ok(())) => return result.map_err(|e| to_py(&e)),
                (Ok(_), Err(e)) => return Err(e),
                (Err(RecvTimeoutError::Timeout), Ok(())) => {}
                (Err(RecvTimeoutError::Timeout), Err(e)) => {
                    stop.store(true, Ordering::Relaxed);
                    // The steps under way finish; then the work ends (stopped).
                    let _ = py.detach(move || rx.recv());
                    return Err(e);
                }
                (Err(RecvTimeoutError::Disconnected), _) => {
                    return Err(PyRuntimeError::new_err("the worker thread ended early"));
                }
            }
        }
    })
}
