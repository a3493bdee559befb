//! A wheel cross-section for the axisymmetric FE model: what `squeal wheel-fe` reads,
//! shared with the Python package's `wheel_fe`.

use anyhow::Result;
use squeal_loop::LoopError;
use wheel_fe::Section;

/// Reads a `squeal-wheel-section/1` file's text and overrides its highest natural frequency
/// kept with `max_hz` (`--max-hz`, in (0, 1e6] Hz) when given.
pub fn read(text: &str, max_hz: Option<f64>) -> Result<Section> {
    let mut section = Section::from_json_str(text)?;
    if let Some(f) = max_hz {
        if !(f.is_finite() && f > 0.0 && f <= 1e6) {
            return Err(LoopError::Invalid {
                path: "--max-hz".to_owned(),
                message: format!("{f} is outside the allowed range (0, 1e6] Hz"),
            }
            .into());
        }
        section.max_hz = f;
    }
    Ok(section)
}
