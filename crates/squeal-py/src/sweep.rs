//! `sweep`: the Monte Carlo of a scenario, run by `squeal_cli::sweep` with the GIL released,
//! and its result (`SweepResult`): the summary as JSON, `unstable.csv` and `cases.csv` as
//! text (turned into NumPy arrays on the Python side), and `save(dir)`.
//!
//! The cases run on a worker thread; the calling thread waits with the GIL released and
//! wakes every [`POLL`] to call the progress callback (with the GIL, on the calling thread)
//! and to check for signals. A raised callback or a `KeyboardInterrupt` tells the worker to
//! start no further case ([`squeal_loop::Study::run_while`]), waits for the cases under way,
//! and raises.

use crate::errors::to_py;
use crate::scenario::Scenario;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use squeal_cli::flags;
use squeal_cli::scenario_source::Source;
use squeal_cli::sweep::{Options, Sweep, cases_csv, run, unstable_csv, write};
use squeal_loop::Study;
use squeal_loop::scenario::ranges::CASES;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::time::{Duration, Instant};

/// How often a waiting `sweep` wakes to report progress and check for Ctrl-C.
pub const POLL: Duration = Duration::from_millis(100);

/// The result of a sweep (native half of `squeal.SweepResult`).
#[pyclass(frozen, module = "squeal._squeal")]
pub struct SweepResult {
    source: Source,
    sweep: Sweep,
}

#[pymethods]
impl SweepResult {
    /// The content of `summary.json`, as JSON text.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.sweep.summary).map_err(|e| to_py(&e.into()))
    }

    /// The text of `unstable.csv`.
    fn unstable_csv(&self) -> String {
        unstable_csv(&self.sweep.records)
    }

    /// The text of `cases.csv`.
    fn cases_csv(&self) -> String {
        cases_csv(&self.sweep.records)
    }

    /// Writes the files of `squeal sweep --out dir` (the same code writes them), with the
    /// GIL released.
    #[pyo3(signature = (dir, force = false, figures = true))]
    fn save(&self, py: Python<'_>, dir: PathBuf, force: bool, figures: bool) -> PyResult<()> {
        py.detach(|| -> anyhow::Result<()> {
            let study = Study::new(&self.source.scenario)?;
            let mut set = self.source.results(&dir, force)?;
            write(&mut set, &self.source, &study, &self.sweep, figures)?;
            set.finish()
        })
        .map_err(|e| to_py(&e))
    }
}

/// Runs the Monte Carlo of `scenario` (see the module docs for threads and interruption).
/// `progress(done, total)` is called on the calling thread as cases finish.
#[pyfunction]
#[pyo3(signature = (scenario, cases = None, seed = None, threads = None, tones = Vec::new(),
    tone_tolerance = 0.05, progress = None))]
pub fn sweep(
    py: Python<'_>,
    scenario: &Scenario,
    cases: Option<i64>,
    seed: Option<u64>,
    threads: Option<i64>,
    tones: Vec<f64>,
    tone_tolerance: f64,
    progress: Option<Py<PyAny>>,
) -> PyResult<SweepResult> {
    let options = (|| -> anyhow::Result<(Options, Option<usize>)> {
        let options = Options {
            threads: None,
            tones,
            tone_tolerance,
        };
        options.check()?;
        let cases = flags::whole_opt("cases", cases, &CASES)?;
        Ok((
            Options {
                threads: flags::whole_opt("threads", threads, &flags::THREADS)?,
                ..options
            },
            cases,
        ))
    })();
    let (options, cases) = options.map_err(|e| to_py(&e))?;
    let source = scenario.load(seed, cases).map_err(|e| to_py(&e))?;
    let total = source.scenario.file.cases;
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let (tx, rx) = channel();
    let outcome = std::thread::scope(|s| {
        s.spawn(|| {
            let start = Instant::now();
            let result = Study::new(&source.scenario)
                .map_err(anyhow::Error::from)
                .and_then(|study| {
                    run(&source, &study, &options, start, &|| {
                        done.fetch_add(1, Ordering::Relaxed);
                        !stop.load(Ordering::Relaxed)
                    })
                });
            // The receiver is gone only if the caller's thread panicked.
            let _ = tx.send(result);
        });
        wait(py, rx, &done, total, &stop, progress.as_ref())
    })?;
    let sweep = outcome.map_err(|e| to_py(&e))?;
    Ok(SweepResult { source, sweep })
}

/// Waits for the worker's result, reporting progress and checking for signals every
/// [`POLL`]; on an exception sets `stop`, waits for the worker to end, and raises it.
fn wait(
    py: Python<'_>,
    mut rx: Receiver<anyhow::Result<Sweep>>,
    done: &AtomicUsize,
    total: usize,
    stop: &AtomicBool,
    progress: Option<&Py<PyAny>>,
) -> PyResult<anyhow::Result<Sweep>> {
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
            (Ok(result), Ok(())) => return Ok(result),
            (Ok(_), Err(e)) => return Err(e),
            (Err(RecvTimeoutError::Timeout), Ok(())) => {}
            (Err(RecvTimeoutError::Timeout), Err(e)) => {
                stop.store(true, Ordering::Relaxed);
                // The cases under way finish; then the worker reports `Stopped`.
                let _ = py.detach(move || rx.recv());
                return Err(e);
            }
            (Err(RecvTimeoutError::Disconnected), _) => {
                return Err(PyRuntimeError::new_err(
                    "the sweep's worker thread ended early",
                ));
            }
        }
    }
}
