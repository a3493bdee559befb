//! File formats, canvas size, and the one place where a figure becomes files.
//!
//! Every public plotting function validates its input completely, turns it into a prepared
//! figure (plot-space numbers only), and hands it to [`render`], which draws it once per
//! requested format. Nothing is written when the input is rejected, and an SVG is built in
//! memory and written in one go, so a failed run never leaves a half-written file.

use super::font;
use crate::error::{Error, Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ffi::OsString;
use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// Output file format of a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Scalable vector graphics (`.svg`): for reports, zoomable, text stays text.
    Svg,
    /// Portable network graphics (`.png`, 8-bit RGB): for quick looks and slides.
    Png,
}

impl Format {
    /// File-name extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }
}

impl FromStr for Format {
    type Err = Error;

    /// Parses `svg` or `png` (any case), as given on the command line.
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "svg" => Ok(Format::Svg),
            "png" => Ok(Format::Png),
            _ => reject!("figure format {s:?} is not supported: allowed are svg and png"),
        }
    }
}

/// Size of the canvas in pixels (SVG user units and PNG pixels alike).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Canvas {
    /// Width, px (allowed 480 to 8000).
    pub width_px: u32,
    /// Height, px (allowed 360 to 8000).
    pub height_px: u32,
}

impl Default for Canvas {
    /// 1200 x 750 px: readable at 100 % on a laptop screen and on an A4 page.
    fn default() -> Self {
        Self {
            width_px: 1200,
            height_px: 750,
        }
    }
}

impl Canvas {
    /// Smallest canvas on which the fixed label areas and fonts still leave a plot.
    const MIN: (u32, u32) = (480, 360);
    /// Largest canvas (a 8000 x 8000 RGB bitmap is 192 MB in memory).
    const MAX: u32 = 8000;

    fn check(self) -> Result<()> {
        if !(Self::MIN.0..=Self::MAX).contains(&self.width_px) {
            reject!(
                "canvas.width_px = {}: allowed {}..={}",
                self.width_px,
                Self::MIN.0,
                Self::MAX
            );
        }
        if !(Self::MIN.1..=Self::MAX).contains(&self.height_px) {
            reject!(
                "canvas.height_px = {}: allowed {}..={}",
                self.height_px,
                Self::MIN.1,
                Self::MAX
            );
        }
        Ok(())
    }
}

/// A validated figure that can draw itself on any plotters backend.
pub(crate) trait Figure {
    /// Draws the whole figure on a white root area of the canvas size.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Turns plotters' backend-generic errors into [`Error::Draw`] (their types are not
/// `'static` in generic code, so they are carried as text).
pub(crate) trait Drawn<T> {
    /// Attaches what was being drawn.
    fn drawn(self, what: &str) -> Result<T>;
}

impl<T, E: Display> Drawn<T> for std::result::Result<T, E> {
    fn drawn(self, what: &str) -> Result<T> {
        self.map_err(|e| Error::Draw {
            what: what.to_owned(),
            message: e.to_string(),
        })
    }
}

/// `base` with `.ext` appended (not replaced: `fig.4` becomes `fig.4.svg`).
fn with_extension(base: &Path, format: Format) -> PathBuf {
    let mut name = OsString::from(base.as_os_str());
    name.push(".");
    name.push(format.extension());
    PathBuf::from(name)
}

/// Draws `figure` once per format (duplicates drawn once) to `base.svg` / `base.png`.
/// Returns the files written, in the order of `formats`.
pub(crate) fn render(
    figure: &impl Figure,
    canvas: Canvas,
    base: &Path,
    formats: &[Format],
) -> Result<Vec<PathBuf>> {
    canvas.check()?;
    if formats.is_empty() {
        reject!("formats is empty: ask for at least one of svg, png");
    }
    if base.as_os_str().is_empty() {
        reject!("the figure's base path is empty");
    }
    font::register()?;
    let size = (canvas.width_px, canvas.height_px);
    let mut written = Vec::new();
    for (i, &format) in formats.iter().enumerate() {
        if formats[..i].contains(&format) {
            continue;
        }
        let path = with_extension(base, format);
        match format {
            Format::Svg => {
                let mut text = String::new();
                {
                    let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
                    draw_root(figure, &root)?;
                    root.present().drawn("the SVG document")?;
                }
                if let Err(source) = std::fs::write(&path, text) {
                    return Err(Error::Write { path, source });
                }
            }
            Format::Png => {
                let root = BitMapBackend::new(&path, size).into_drawing_area();
                draw_root(figure, &root)?;
                if let Err(e) = root.present() {
                    return Err(Error::Png {
                        message: e.to_string(),
                        path: path.clone(),
                    });
                }
            }
        }
        written.push(path);
    }
    Ok(written)
}

fn draw_root<DB: DrawingBackend>(
    figure: &impl Figure,
    root: &DrawingArea<DB, Shift>,
) -> Result<()> {
    root.fill(&WHITE).drawn("the background")?;
    figure.draw(root)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extension_is_appended_not_replaced() {
        assert_eq!(
            with_extension(Path::new("out/fig.4"), Format::Png),
            PathBuf::from("out/fig.4.png")
        );
        assert_eq!(
            with_extension(Path::new("out/mobility"), Format::Svg),
            PathBuf::from("out/mobility.svg")
        );
    }

    #[test]
    fn formats_parse_and_reject() {
        assert_eq!("SVG".parse::<Format>().unwrap(), Format::Svg);
        assert_eq!("png".parse::<Format>().unwrap(), Format::Png);
        let e = "pdf".parse::<Format>().unwrap_err().to_string();
        assert!(e.contains("\"pdf\"") && e.contains("svg and png"), "{e}");
    }

    #[test]
    fn canvas_limits_are_enforced() {
        assert!(Canvas::default().check().is_ok());
        let e = Canvas {
            width_px: 100,
            height_px: 750,
        }
        .check()
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("canvas.width_px = 100") && e.contains("480..=8000"),
            "{e}"
        );
        let e = Canvas {
            width_px: 1200,
            height_px: 9000,
        }
        .check()
        .unwrap_err()
        .to_string();
        assert!(e.contains("canvas.height_px = 9000"), "{e}");
    }
}
