//! `loci`: the eigenvalue loci of one case (`squeal_cli::loci`), handed to Python as
//! little-endian float64 bytes (re, im interleaved), one row of `width` eigenvalues per
//! frequency (NaN where a frequency has fewer).

use crate::errors::to_py;
use crate::scenario::Scenario;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

/// The loci of case `case` (None: nominal) of `scenario`: a dict of `frequency_hz`,
/// `width`, `eigenvalues` (bytes), `case`, `band_hz`, and `crossings` (tuples of frequency,
/// Re λ, sense and mode frequency or None).
#[pyfunction]
#[pyo3(signature = (scenario, case = None, min_hz = None, max_hz = None, points = 20_000))]
pub fn loci<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    case: Option<i64>,
    min_hz: Option<f64>,
    max_hz: Option<f64>,
    points: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let source = scenario.load(None, None).map_err(|e| to_py(&e))?;
    let l = py
        .detach(|| squeal_cli::loci::compute(&source.scenario, case, min_hz, max_hz, points))
        .map_err(|e| to_py(&e))?;
    let width = l.samples.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let mut bytes = Vec::with_capacity(16 * width * l.samples.len());
    for (_, lam) in &l.samples {
        for j in 0..width {
            let (re, im) = lam.get(j).map_or((f64::NAN, f64::NAN), |c| (c.re, c.im));
            bytes.extend(re.to_le_bytes());
            bytes.extend(im.to_le_bytes());
        }
    }
    let out = PyDict::new(py);
    let freqs: Vec<f64> = l.samples.iter().map(|(f, _)| *f).collect();
    out.set_item("frequency_hz", freqs)?;
    out.set_item("width", width)?;
    out.set_item("eigenvalues", PyBytes::new(py, &bytes))?;
    out.set_item("case", l.case)?;
    out.set_item("band_hz", l.frequency_hz.to_vec())?;
    let crossings: Vec<(f64, f64, i8, Option<f64>)> = l
        .analysis
        .unstable
        .iter()
        .map(|u| {
            (
                u.frequency_hz,
                u.re_lambda,
                u.sense,
                u.mode.map(|m| m.frequency_hz),
            )
        })
        .collect();
    out.set_item("crossings", crossings)?;
    Ok(out)
}
