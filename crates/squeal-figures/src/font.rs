//! The font every figure is drawn with: DejaVu Sans, embedded in the binary.
//!
//! plotters is built without its system-font support (`ttf`, which links fontconfig and
//! freetype through font-kit): text is measured and rasterised by `ab_glyph` from the font
//! file shipped in `assets/fonts/` (licence beside it). Embedding the bytes with
//! `include_bytes!` makes the figures independent of the working directory and of the fonts
//! installed on the machine. SVG files name the family `sans-serif`; the viewer picks its own
//! sans-serif face, laid out with DejaVu's metrics.

use crate::error::{Error, Result};
use plotters::style::{FontStyle, register_font};
use std::sync::OnceLock;

/// Family name under which the font is registered and by which every figure asks for it.
pub(crate) const FAMILY: &str = "sans-serif";

/// DejaVu Sans (Bitstream Vera licence, `assets/fonts/LICENSE-DejaVu.txt`).
static DEJAVU_SANS: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font once per process (later calls return the first outcome).
pub(crate) fn register() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok());
    if ok {
        Ok(())
    } else {
        Err(Error::Font {
            bytes: DEJAVU_SANS.len(),
        })
    }
}
