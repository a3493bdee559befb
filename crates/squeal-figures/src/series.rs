//! Plain data shared by the figures: labelled curves and labelled vertical markers.

use super::axis::Scale;
use super::colour::series_colour;
use super::validate;
use crate::error::{Result, reject};
use plotters::style::RGBColor;

/// How a curve is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Line {
    /// Continuous line.
    #[default]
    Solid,
    /// Long dashes (e.g. the normal direction in the paper's Fig. 4).
    Dashed,
}

/// One labelled curve: `y[i]` against `x[i]`, in data units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Series<'a> {
    /// Legend text (empty: not in the legend).
    pub label: &'a str,
    /// Abscissae (data units of the x axis).
    pub x: &'a [f64],
    /// Ordinates (data units of the y axis), as many as `x`.
    pub y: &'a [f64],
    /// Stroke.
    pub line: Line,
}

/// A labelled vertical line, e.g. a measured squeal tone.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Marker<'a> {
    /// Position on the x axis, data units (Hz on frequency axes).
    pub x: f64,
    /// Text written beside the line near the top, e.g. `"1550 Hz"` (may be empty).
    pub label: &'a str,
}

/// A validated curve in plot space.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub line: Line,
    pub colour: RGBColor,
}

/// Validates `series` (named `what[i]` in errors) and maps them to plot space; colours are
/// taken from the palette starting at `first_colour`.
pub(crate) fn curves(
    what: &str,
    series: &[Series],
    x: Scale,
    y: Scale,
    first_colour: usize,
) -> Result<Vec<Curve>> {
    if series.is_empty() {
        reject!("{what} is empty: a figure needs at least one curve");
    }
    series
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let name = if s.label.is_empty() {
                format!("{what}[{i}]")
            } else {
                format!("{what}[{i}] '{}'", s.label)
            };
            validate::same_len(
                &format!("{name}.x"),
                s.x.len(),
                &format!("{name}.y"),
                s.y.len(),
            )?;
            let px = validate::to_plot(&format!("{name}.x"), s.x, x)?;
            let py = validate::to_plot(&format!("{name}.y"), s.y, y)?;
            Ok(Curve {
                label: s.label.to_string(),
                points: px.into_iter().zip(py).collect(),
                line: s.line,
                colour: series_colour(first_colour + i),
            })
        })
        .collect()
}

/// Extent of the curves in plot space: (x_lo, x_hi, y_lo, y_hi).
pub(crate) fn extent(curves: &[Curve]) -> (f64, f64, f64, f64) {
    let pts = || curves.iter().flat_map(|c| c.points.iter());
    let (x0, x1) = validate::extent(pts().map(|p| p.0));
    let (y0, y1) = validate::extent(pts().map(|p| p.1));
    (x0, x1, y0, y1)
}

/// A validated marker in plot space.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct MarkerLine {
    pub x: f64,
    pub label: String,
}

/// Validates markers (may be empty) and maps them to plot space.
pub(crate) fn marker_lines(what: &str, markers: &[Marker], x: Scale) -> Result<Vec<MarkerLine>> {
    markers
        .iter()
        .enumerate()
        .map(|(i, m)| {
            Ok(MarkerLine {
                x: validate::scalar(&format!("{what}[{i}].x"), m.x, x)?,
                label: m.label.to_string(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_are_checked_and_mapped() {
        let f = [100.0, 1000.0];
        let y = [1e-3, 1e-4];
        let s = [Series {
            label: "tangential",
            x: &f,
            y: &y,
            line: Line::Solid,
        }];
        let c = curves(
            "series",
            &s,
            Scale::Log,
            Scale::Decibel { reference: 1.0 },
            0,
        )
        .unwrap();
        assert_eq!(c[0].points.len(), 2);
        assert!((c[0].points[1].0 - 3.0).abs() < 1e-15);
        assert!((c[0].points[1].1 + 80.0).abs() < 1e-12);
        let bad = [Series {
            label: "normal",
            x: &f,
            y: &y[..1],
            line: Line::Dashed,
        }];
        let e = curves("series", &bad, Scale::Log, Scale::Linear, 0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("series[0] 'normal'.x has 2 values but series[0] 'normal'.y has 1"),
            "{e}"
        );
        let e = curves("series", &[], Scale::Log, Scale::Linear, 0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("series is empty"), "{e}");
        let e = marker_lines(
            "markers",
            &[Marker {
                x: 0.0,
                label: "0 Hz",
            }],
            Scale::Log,
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "markers[0].x = 0: needs a value > 0 on a logarithmic axis"
        );
    }
}
