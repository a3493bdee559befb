//! `mobility`: the nominal case's mobilities (`squeal_cli::mobility`), handed to Python as
//! little-endian float64 bytes (re, im interleaved) that NumPy views as complex arrays.

use crate::errors::to_py;
use crate::scenario::Scenario;
use num_complex::Complex64 as C;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use squeal_cli::flags;
use squeal_cli::mobility::{Mobilities, POINTS, nominal};
use squeal_loop::Study;
use squeal_loop::scenario::ranges::FREQUENCY_HZ;

/// The mobilities of `scenario`'s nominal case at `frequencies` (Hz; None: the command
/// line's grid of `points` frequencies): a dict of `frequency_hz`, `dofs`, and the parts
/// `wheel`, `rail`, `contact`, `total` (f x n x n), `wheel_ref`, `rail_ref` (f x 6 x 6, or
/// None) as bytes.
#[pyfunction]
#[pyo3(signature = (scenario, frequencies = None, points = 400))]
pub fn mobility<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    frequencies: Option<Vec<f64>>,
    points: i64,
) -> PyResult<Bound<'py, PyDict>> {
    let source = scenario.load(None, None).map_err(|e| to_py(&e))?;
    let s = &source.scenario;
    let m = py
        .detach(|| -> anyhow::Result<Mobilities> {
            let grid = match frequencies {
                Some(f) => {
                    for (i, &v) in f.iter().enumerate() {
                        FREQUENCY_HZ.check(&format!("frequencies[{i}]"), v)?;
                    }
                    f
                }
                None => {
                    let points = flags::whole("points", points, &POINTS)?;
                    let band = s.file.frequency_hz;
                    squeal_loop::frequency_grid(band.min, band.max, points, s.wheel.modes())
                }
            };
            let study = Study::new(s)?;
            nominal(s, &study, &grid, &|| {})
        })
        .map_err(|e| to_py(&e))?;
    let n = m.dofs.len();
    let out = PyDict::new(py);
    out.set_item("frequency_hz", &m.frequencies_hz)?;
    out.set_item("dofs", &m.dofs)?;
    let square = |rows: &mut dyn Iterator<Item = &[C]>| -> Vec<u8> {
        rows.flat_map(|row| row.iter())
            .flat_map(|c| [c.re.to_le_bytes(), c.im.to_le_bytes()])
            .flatten()
            .collect()
    };
    for (part, data) in [
        ("wheel", &m.wheel),
        ("rail", &m.rail),
        ("contact", &m.contact),
        ("total", &m.total),
    ] {
        let bytes = square(&mut data.iter().flat_map(|y| y[..n].iter().map(|r| &r[..n])));
        out.set_item(part, PyBytes::new(py, &bytes))?;
    }
    let wheel_ref = square(&mut m.wheel_ref.iter().flat_map(|y| y.iter().map(|r| &r[..])));
    out.set_item("wheel_ref", PyBytes::new(py, &wheel_ref))?;
    match &m.rail_ref {
        Some(r) => {
            let bytes = square(&mut r.iter().flat_map(|y| y.iter().map(|r| &r[..])));
            out.set_item("rail_ref", PyBytes::new(py, &bytes))?;
        }
        None => out.set_item("rail_ref", py.None())?,
    }
    Ok(out)
}
