//! Curves against frequency: mobilities, receptances, transfer functions.
//!
//! Several labelled curves on a logarithmic (or linear) frequency axis, the y axis linear,
//! logarithmic or in decibels. For a mobility `Y` (m/(N s)) the decibel axis with
//! `reference = 1` shows `20 log10 |Y|` dB re 1 m/(N s), so a value of -60 dB is 1 mm/(N s).
//! Vertical dashed markers with labels show measured tones or natural frequencies.

use super::axis::{Axis, AxisPlan, Fit, ticks_x, ticks_y};
use super::draw::{self, Entry, Margins};
use super::output::{Canvas, Figure, Format, render};
use super::series::{Curve, Marker, MarkerLine, Series, curves, extent, marker_lines};
use super::validate;
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Curves against frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyLines<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Frequency axis (default: logarithmic, "Frequency (Hz)", fitted to the data).
    pub x: Axis<'a>,
    /// Value axis (default: dB re 1 m/(N s), "Mobility (dB re 1 m/(N s))").
    pub y: Axis<'a>,
    /// The curves (at least one), `x` in Hz, `y` in the value axis' data unit.
    pub series: &'a [Series<'a>],
    /// Vertical marker lines, `x` in Hz (those outside the frequency range are not drawn).
    pub markers: &'a [Marker<'a>],
    /// Canvas size.
    pub canvas: Canvas,
}

impl Default for FrequencyLines<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x: Axis::log("Frequency (Hz)"),
            y: Axis::decibel("Mobility (dB re 1 m/(N s))", 1.0),
            series: &[],
            markers: &[],
            canvas: Canvas::default(),
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn frequency_lines(
    base: &Path,
    formats: &[Format],
    fig: &FrequencyLines,
) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

struct Prepared {
    title: String,
    x_label: String,
    y_label: String,
    x: AxisPlan,
    y: AxisPlan,
    curves: Vec<Curve>,
    markers: Vec<MarkerLine>,
}

impl Prepared {
    fn new(fig: &FrequencyLines) -> Result<Self> {
        validate::text("title", fig.title)?;
        let curves = curves("series", fig.series, fig.x.scale, fig.y.scale, 0)?;
        let (x0, x1, y0, y1) = extent(&curves);
        Ok(Self {
            title: fig.title.to_string(),
            x_label: fig.x.label.to_string(),
            y_label: fig.y.label.to_string(),
            x: AxisPlan::new(&fig.x, "x", x0, x1, Fit::Exact, ticks_x(fig.canvas))?,
            y: AxisPlan::new(&fig.y, "y", y0, y1, Fit::Nice, ticks_y(fig.canvas))?,
            markers: marker_lines("markers", fig.markers, fig.x.scale)?,
            curves,
        })
    }
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let area = draw::titled(root, &self.title)?;
        let entries: Vec<Entry> = self.curves.iter().map(Entry::of).collect();
        let area = draw::legend_band(&area, &entries)?;
        let mut chart = draw::chart(&area, &self.x, &self.y, Margins::default())?;
        draw::mesh(&mut chart, &self.x, &self.y, &self.x_label, &self.y_label)?;
        let frame = draw::frame(&self.x, &self.y);
        let plot = chart.plotting_area();
        draw::marker_lines(plot, &self.markers, &frame)?;
        for c in &self.curves {
            draw::curve(plot, c, &frame, 2)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::series::Line;
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    /// One mode, mass-normalised: Y = i w phi^2 / (w_n^2 - w^2 + 2 i zeta w_n w).
    fn single_mode(f_hz: &[f64], fn_hz: f64, zeta: f64, phi2: f64) -> Vec<f64> {
        let wn = 2.0 * std::f64::consts::PI * fn_hz;
        f_hz.iter()
            .map(|f| {
                let w = 2.0 * std::f64::consts::PI * f;
                let (re, im) = (wn * wn - w * w, 2.0 * zeta * wn * w);
                w * phi2 / (re * re + im * im).sqrt()
            })
            .collect()
    }

    #[test]
    fn writes_svg_and_png_with_ticks_labels_and_markers() {
        let f: Vec<f64> = (0..400)
            .map(|i| 100.0 * 50f64.powf(f64::from(i) / 399.0))
            .collect();
        let y1 = single_mode(&f, 1420.0, 0.01, 0.05);
        let y2 = single_mode(&f, 2480.0, 0.005, 0.02);
        let series = [
            Series {
                label: "tangential",
                x: &f,
                y: &y1,
                line: Line::Solid,
            },
            Series {
                label: "normal",
                x: &f,
                y: &y2,
                line: Line::Dashed,
            },
        ];
        let markers = [
            Marker {
                x: 1330.0,
                label: "1330 Hz",
            },
            Marker {
                x: 1550.0,
                label: "1550 Hz",
            },
            Marker {
                x: 3600.0,
                label: "3600 Hz",
            },
            Marker {
                x: 3730.0,
                label: "3730 Hz",
            },
        ];
        let fig = FrequencyLines {
            title: "Wheel mobility at the flange contact",
            series: &series,
            markers: &markers,
            ..Default::default()
        };
        let dir = out_dir("frequency_lines");
        let svg = check_outputs(&dir, fig.canvas, |base, formats| {
            frequency_lines(base, formats, &fig)
        });
        let texts = svg_texts(&svg);
        // Log axis 100..5000 Hz: 1-2-5 labels; dB axis -160..-60 in steps of 20.
        for text in [
            "Wheel mobility at the flange contact",
            "Frequency (Hz)",
            "Mobility (dB re 1 m/(N s))",
            "tangential",
            "normal",
            "1330 Hz",
            "3730 Hz",
            "100",
            "200",
            "500",
            "1000",
            "2000",
            "5000",
            "-60",
            "-80",
            "-160",
        ] {
            assert!(
                texts.iter().any(|t| t == text),
                "{text} missing from {texts:?}"
            );
        }
        // The dB range follows from the curves: the highest value is the first mode's peak
        // phi^2 / (2 zeta w_n) = 0.05 / (0.02 * 2 pi 1420) = 2.8e-4 m/(N s) = -71 dB, the
        // lowest the second mode at 100 Hz, w phi^2 / (w_n^2 - w^2) = 5.2e-8 m/(N s) =
        // -146 dB; 75 dB rounds out to -160..-60 in steps of 20 (Heckbert).
    }

    #[test]
    fn rejects_bad_data_before_writing() {
        let dir = out_dir("frequency_lines_bad");
        let f = [100.0, 200.0];
        let nan = [1e-3, f64::NAN];
        let base = dir.join("bad");
        let fig = FrequencyLines {
            title: "t",
            series: &[Series {
                label: "s",
                x: &f,
                y: &nan,
                line: Line::Solid,
            }],
            ..Default::default()
        };
        let e = frequency_lines(&base, &[Format::Svg, Format::Png], &fig)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "series[0] 's'.y[1] = NaN: values must be finite");
        assert!(!dir.join("bad.svg").exists() && !dir.join("bad.png").exists());
        let e = frequency_lines(
            &base,
            &[Format::Svg],
            &FrequencyLines {
                title: "t",
                ..Default::default()
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("series is empty"), "{e}");
        let zero = [1e-3, 0.0];
        let fig = FrequencyLines {
            title: "t",
            series: &[Series {
                label: "s",
                x: &f,
                y: &zero,
                line: Line::Solid,
            }],
            ..Default::default()
        };
        let e = frequency_lines(&base, &[Format::Svg], &fig)
            .unwrap_err()
            .to_string();
        assert!(e.contains("y[1] = 0") && e.contains("decibel"), "{e}");
        let fig = FrequencyLines { title: "", ..fig };
        let e = frequency_lines(&base, &[Format::Svg], &fig)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("title is empty"), "{e}");
    }
}
