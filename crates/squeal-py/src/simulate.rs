//! `simulate`: one case integrated in time by `squeal_cli::simulate` (the code behind
//! `squeal simulate`) with the GIL released, and its result (`SimulationResult`): the time
//! histories as little-endian float64 bytes (turned into NumPy arrays on the Python side),
//! the case summary and the run summary as JSON, the analysis files as CSV text, and
//! `save(dir)`.
//!
//! The time steps run in the background ([`background::run`]), reporting progress per step;
//! a raised progress callback or a `KeyboardInterrupt` stops the integration within 1024
//! steps and raises (a stopped simulation has no result).

use crate::background;
use crate::errors::to_py;
use crate::scenario::Scenario;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use squeal_cli::flags;
use squeal_cli::scenario_source::Source;
use squeal_cli::simulate::{
    CaseRun, Options, analysis_csv, run_case_beside, setup, summary, write_case, write_summary,
};
use squeal_time::{ReportParams, SimulateSummary};
use std::path::PathBuf;

/// One case simulated (native half of `squeal.SimulationResult`).
#[pyclass(frozen, module = "squeal._squeal")]
pub struct SimulationResult {
    source: Source,
    report_params: ReportParams,
    run: CaseRun,
    summary: SimulateSummary,
}

/// `values` as little-endian float64 bytes.
fn f64_bytes<'py>(py: Python<'py>, values: impl Iterator<Item = f64>) -> Bound<'py, PyBytes> {
    let bytes: Vec<u8> = values.flat_map(f64::to_le_bytes).collect();
    PyBytes::new(py, &bytes)
}

#[pymethods]
impl SimulationResult {
    /// The content of the case's `summary.json`, as JSON text.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.run.summary).map_err(|e| to_py(&e.into()))
    }

    /// The content of the run's `summary.json` (over its one case), as JSON text.
    fn run_summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.summary).map_err(|e| to_py(&e.into()))
    }

    /// The case's folder in the result set: `case-N` or `nominal`.
    #[getter]
    fn label(&self) -> String {
        self.run.label.clone()
    }

    /// The recorded samples: a dict of `contacts` (the active contacts' names) and, as
    /// float64 bytes in sample order, `time_s`, `normal_n` (per contact), `tangential`
    /// (F_x, F_y, M_z per contact), `creepage` (3 per contact), `wheel_velocity` (x, y, z,
    /// spin per contact), `point0_velocity` (6) and the power and energy terms.
    fn histories<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let sim = &self.run.simulation;
        let samples = &sim.samples;
        let n = sim.contacts.len();
        let d = PyDict::new(py);
        let names: Vec<String> = sim.contacts.iter().map(|c| c.name.clone()).collect();
        d.set_item("contacts", names)?;
        let scalar = |f: fn(&squeal_time::Sample) -> f64| f64_bytes(py, samples.iter().map(f));
        d.set_item("time_s", scalar(|s| s.time_s))?;
        d.set_item("friction_power_w", scalar(|s| s.friction_power_w))?;
        d.set_item("damping_power_w", scalar(|s| s.damping_power_w))?;
        d.set_item("rail_power_w", scalar(|s| s.rail_power_w))?;
        d.set_item("wheel_energy_j", scalar(|s| s.wheel_energy_j))?;
        d.set_item("hertz_energy_j", scalar(|s| s.hertz_energy_j))?;
        let per_contact = |f: fn(&squeal_time::ContactSample) -> Vec<f64>| {
            f64_bytes(
                py,
                samples
                    .iter()
                    .flat_map(move |s| s.contacts[..n].iter().flat_map(f)),
            )
        };
        d.set_item("normal_n", per_contact(|c| vec![c.normal_n]))?;
        d.set_item("tangential", per_contact(|c| c.tangential.to_vec()))?;
        d.set_item("creepage", per_contact(|c| c.creepage.to_vec()))?;
        d.set_item("wheel_velocity", per_contact(|c| c.wheel_velocity.to_vec()))?;
        d.set_item(
            "point0_velocity",
            f64_bytes(py, samples.iter().flat_map(|s| s.point0_velocity)),
        )?;
        Ok(d)
    }

    /// The analysis files (`spectrum.csv`, `spectrogram.csv`, `sound.csv`) as (file name,
    /// text) pairs.
    fn analysis_csv(&self, py: Python<'_>) -> PyResult<Vec<(String, String)>> {
        py.detach(|| analysis_csv(&self.run.simulation, &self.report_params))
            .map(|files| {
                files
                    .into_iter()
                    .map(|(name, text)| (name.to_owned(), text))
                    .collect()
            })
            .map_err(|e| to_py(&e))
    }

    /// Writes the files of `squeal simulate --case N --out dir` (the same code writes
    /// them), with the GIL released.
    #[pyo3(signature = (dir, force = false, figures = true))]
    fn save(&self, py: Python<'_>, dir: PathBuf, force: bool, figures: bool) -> PyResult<()> {
        py.detach(|| -> anyhow::Result<()> {
            let mut set = self.source.results(&dir, force)?;
            write_case(&mut set, &self.report_params, &self.run, figures)?;
            let rows = [(self.run.summary.case, self.run.summary.report.clone())];
            write_summary(&mut set, &self.summary, &rows)?;
            set.finish()
        })
        .map_err(|e| to_py(&e))
    }
}

/// Simulates case `case` (None: the nominal case) of `scenario` with the options of
/// `squeal simulate`; `progress(step, steps)` is called on the calling thread.
#[pyfunction]
#[pyo3(signature = (scenario, case = None, seed = None, duration = 0.5, time_step = None,
    linear = false, perturbation = 1e-4, wheel_radius = 0.34, receiver_distance = 7.5,
    receiver_height = 1.2, progress = None))]
pub fn simulate(
    py: Python<'_>,
    scenario: &Scenario,
    case: Option<i64>,
    seed: Option<u64>,
    duration: f64,
    time_step: Option<f64>,
    linear: bool,
    perturbation: f64,
    wheel_radius: f64,
    receiver_distance: f64,
    receiver_height: f64,
    progress: Option<Py<PyAny>>,
) -> PyResult<SimulationResult> {
    let case = flags::whole_opt("case", case, &flags::CASE_INDEX).map_err(|e| to_py(&e))?;
    let options = Options {
        duration_s: duration,
        time_step_s: time_step,
        linear,
        perturbation_m_s: perturbation,
        wheel_radius_m: wheel_radius,
        receiver_distance_m: receiver_distance,
        receiver_height_m: receiver_height,
    };
    let source = scenario.load(seed, None).map_err(|e| to_py(&e))?;
    let prepared = py
        .detach(|| setup(&source, &options))
        .map_err(|e| to_py(&e))?;
    let steps = prepared.time_domain.steps();
    let run = background::run(py, progress.as_ref(), steps, |keep_going| {
        // Every step is counted; the simulation stops at its next report (within 1024
        // steps) once `keep_going` says so.
        let mut counted = 0;
        // The overlapped run of `squeal simulate` (the table and the crossings beside the
        // stepping); its files are written by `save`.
        run_case_beside(&source, &prepared, case, &mut |done, _| {
            let mut go = true;
            for _ in counted..done {
                go = keep_going();
            }
            counted = counted.max(done);
            go
        })
    })?;
    let rows = [(run.summary.case, run.summary.report.clone())];
    let summary = summary(&source, &prepared, &rows);
    Ok(SimulationResult {
        report_params: prepared.report_params,
        source,
        run,
        summary,
    })
}
