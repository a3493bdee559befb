//! `wheel_fe`: the axisymmetric FE model of a wheel cross-section (the section read by
//! `squeal_cli::fe_wheel`, solved by `wheel_fe`), as `squeal wheel-fe` writes it: the
//! modal model file's content (JSON text) and the table of modes.

use crate::errors::to_py;
use ::wheel_fe::{Params, solve_section};
use pyo3::prelude::*;

/// One mode of the table: frequency (Hz), nodal diameters, family, nodal circles, damping
/// ratio, rigid body.
type ModeRow = (f64, u32, String, u32, f64, bool);

/// The FE model of the section in `text` (`squeal-wheel-section/1`), `max_hz` overriding
/// its highest frequency kept: the `squeal-wheel-modal` file as JSON text, and its modes.
#[pyfunction]
#[pyo3(signature = (text, max_hz = None))]
pub fn wheel_fe(
    py: Python<'_>,
    text: String,
    max_hz: Option<f64>,
) -> PyResult<(String, Vec<ModeRow>)> {
    py.detach(|| -> anyhow::Result<(String, Vec<ModeRow>)> {
        let section = squeal_cli::fe_wheel::read(&text, max_hz)?;
        let result = solve_section(&section, &Params::default(), &mut |_| {})?;
        let model = result.wheel_model()?;
        let rows = result
            .modes
            .iter()
            .map(|m| {
                (
                    m.frequency_hz,
                    m.nodal_diameters,
                    format!("{:?}", m.family).to_lowercase(),
                    m.nodal_circles,
                    m.damping_ratio,
                    m.rigid_body,
                )
            })
            .collect();
        Ok((serde_json::to_string(&model.to_json_value())?, rows))
    })
    .map_err(|e| to_py(&e))
}
