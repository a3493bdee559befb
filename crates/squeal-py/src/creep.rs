//! `creep`: one contact, the record of `squeal creep` (`squeal_cli::creep`).

use crate::errors::to_py;
use pyo3::prelude::*;

/// The `squeal-creep-result/1` record of a `squeal creep` input (JSON text), as JSON text.
#[pyfunction]
pub fn creep(py: Python<'_>, text: String) -> PyResult<String> {
    py.detach(|| -> anyhow::Result<String> {
        let creep = squeal_cli::creep::evaluate(&text)?;
        let record = creep.record();
        squeal_cli::finite::check_json(&record).map_err(anyhow::Error::msg)?;
        Ok(serde_json::to_string(&record)?)
    })
    .map_err(|e| to_py(&e))
}
