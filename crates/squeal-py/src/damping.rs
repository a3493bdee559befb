//! `damping`: the damping study (`squeal_cli::damping`) in the background
//! ([`crate::background`]), and its result (`DampingResult`): `damping.json` as JSON text and
//! `save(dir)`.
//!
//! Ctrl-C or a raised progress callback stops the study: no further case starts, the cases
//! under way finish, and the exception is raised.

use crate::background;
use crate::errors::to_py;
use crate::scenario::Scenario;
use pyo3::prelude::*;
use squeal_cli::damping::{Damping, Request, run, write};
use squeal_cli::flags;
use squeal_cli::scenario_source::Source;
use squeal_loop::scenario::DampingMultiplier;
use squeal_loop::scenario::ranges::CASES;
use std::path::PathBuf;

/// The result of a damping study (native half of `squeal.DampingResult`).
#[pyclass(frozen, module = "squeal._squeal")]
pub struct DampingResult {
    source: Source,
    damping: Damping,
}

#[pymethods]
impl DampingResult {
    /// The content of `damping.json`, as JSON text.
    fn report_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.damping.report).map_err(|e| to_py(&e.into()))
    }

    /// Writes the files of `squeal damping --out dir` (`damping.json`, `manifest.json`).
    #[pyo3(signature = (dir, force = false))]
    fn save(&self, py: Python<'_>, dir: PathBuf, force: bool) -> PyResult<()> {
        py.detach(|| -> anyhow::Result<()> {
            let mut set = self.source.results(&dir, force)?;
            write(&mut set, &self.damping)?;
            set.finish()
        })
        .map_err(|e| to_py(&e))
    }
}

/// The damping study of `scenario`: `modes` as (mode Hz, factor) pairs, or a search.
#[pyfunction]
#[pyo3(signature = (scenario, modes = Vec::new(), search = false, target = 0.1,
    max_factor = 100.0, cases = None, seed = None, threads = None, progress = None))]
pub fn damping(
    py: Python<'_>,
    scenario: &Scenario,
    modes: Vec<(f64, f64)>,
    search: bool,
    target: f64,
    max_factor: f64,
    cases: Option<i64>,
    seed: Option<u64>,
    threads: Option<i64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<DampingResult> {
    let checked = (|| -> anyhow::Result<(Request, Option<usize>)> {
        let mut request = Request {
            multipliers: modes
                .iter()
                .map(|&(mode_hz, factor)| DampingMultiplier { mode_hz, factor })
                .collect(),
            search,
            target,
            max_factor,
            threads: None,
        };
        request.check()?;
        let cases = flags::whole_opt("cases", cases, &CASES)?;
        request.threads = flags::whole_opt("threads", threads, &flags::THREADS)?;
        Ok((request, cases))
    })();
    let (request, cases) = checked.map_err(|e| to_py(&e))?;
    let source = scenario.load(seed, cases).map_err(|e| to_py(&e))?;
    let steps = request.steps(source.scenario.file.cases);
    let damping = background::run(py, progress.as_ref(), steps, |keep_going| {
        run(&source, &request, keep_going)
    })?;
    Ok(DampingResult { source, damping })
}
