//! The study overview, after Fig. 4 of the paper: one dot per possible squeal frequency of
//! every case, over the wheel mobility at the flange contact.
//!
//! x: frequency (Hz). Left axis: case number; each case of the Monte Carlo is a row, and a
//! dot marks every frequency at which that case has an unstable eigenvalue locus. Columns of
//! dots are the likely squeal frequencies; how full a column is shows how often it squeals.
//! Right axis: the magnitude of the wheel mobility at the flange (or flange-back) contact
//! point in the normal (dashed) and tangential (solid) directions, in dB re 1 m/(N s), so the
//! wheel modes each column belongs to, and the shift of the squeal frequency above them, can
//! be read off.

use super::axis::{Axis, AxisPlan, Fit, ticks_x, ticks_y};
use super::colour::INK;
use super::draw::{self, Entry, Margins, Swatch};
use super::output::{Canvas, Figure, Format, render};
use super::series::{Curve, Marker, MarkerLine, Series, curves, extent, marker_lines};
use super::validate;
use crate::error::{Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One possible squeal frequency of one case.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SquealDot {
    /// Case number (0 ..= `cases`).
    pub case: usize,
    /// Frequency of the unstable crossing, Hz.
    pub frequency_hz: f64,
}

/// The study overview (the paper's Fig. 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SquealDots<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Frequency axis (default linear, "Frequency (Hz)", fitted to dots and mobility).
    pub x: Axis<'a>,
    /// Number of cases in the study (> 0): the left axis runs from 0 to it.
    pub cases: usize,
    /// Label of the left axis (default "Case number").
    pub case_label: &'a str,
    /// The dots (may be empty: a study without squeal).
    pub dots: &'a [SquealDot],
    /// Mobility magnitudes |Y| (m/(N s)) against frequency (Hz), at least one curve; the
    /// paper draws the normal direction dashed and the tangential one solid.
    pub mobility: &'a [Series<'a>],
    /// Right axis (default dB re 1 m/(N s), "Mobility (dB re 1 m/(N s))").
    pub mobility_axis: Axis<'a>,
    /// Vertical markers, e.g. the measured tones, `x` in Hz.
    pub markers: &'a [Marker<'a>],
    /// Canvas size.
    pub canvas: Canvas,
}

impl Default for SquealDots<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x: Axis::linear("Frequency (Hz)"),
            cases: 0,
            case_label: "Case number",
            dots: &[],
            mobility: &[],
            mobility_axis: Axis::decibel("Mobility (dB re 1 m/(N s))", 1.0),
            markers: &[],
            canvas: Canvas::default(),
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn squeal_dots_over_mobility(
    base: &Path,
    formats: &[Format],
    fig: &SquealDots,
) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

struct Prepared {
    title: String,
    x_label: String,
    case_label: String,
    mobility_label: String,
    x: AxisPlan,
    cases: AxisPlan,
    mobility_y: AxisPlan,
    dots: Vec<(f64, f64)>,
    dot_px: u32,
    curves: Vec<Curve>,
    markers: Vec<MarkerLine>,
}

impl Prepared {
    fn new(fig: &SquealDots) -> Result<Self> {
        validate::text("title", fig.title)?;
        validate::text("case_label", fig.case_label)?;
        if fig.cases == 0 {
            reject!("cases = 0: the study must have at least one case");
        }
        let dots = fig
            .dots
            .iter()
            .enumerate()
            .map(|(i, d)| {
                if d.case > fig.cases {
                    reject!(
                        "dots[{i}].case = {}: allowed 0..={} (cases)",
                        d.case,
                        fig.cases
                    );
                }
                let f = validate::scalar(
                    &format!("dots[{i}].frequency_hz"),
                    d.frequency_hz,
                    fig.x.scale,
                )?;
                Ok((f, d.case as f64))
            })
            .collect::<Result<Vec<_>>>()?;
        let curves = curves(
            "mobility",
            fig.mobility,
            fig.x.scale,
            fig.mobility_axis.scale,
            0,
        )?;
        let (mut x0, mut x1, y0, y1) = extent(&curves);
        for d in &dots {
            x0 = x0.min(d.0);
            x1 = x1.max(d.0);
        }
        let case_axis = Axis::linear(fig.case_label).with_range(0.0, fig.cases as f64);
        Ok(Self {
            title: fig.title.to_string(),
            x_label: fig.x.label.to_string(),
            case_label: fig.case_label.to_string(),
            mobility_label: fig.mobility_axis.label.to_string(),
            x: AxisPlan::new(&fig.x, "x", x0, x1, Fit::Exact, ticks_x(fig.canvas))?,
            cases: AxisPlan::new(
                &case_axis,
                "case_label",
                0.0,
                fig.cases as f64,
                Fit::Exact,
                ticks_y(fig.canvas),
            )?,
            mobility_y: AxisPlan::new(
                &fig.mobility_axis,
                "mobility_axis",
                y0,
                y1,
                Fit::Nice,
                ticks_y(fig.canvas),
            )?,
            // Small dots when the study is large, so that a column of 450 cases stays a column.
            dot_px: if fig.cases > 150 || dots.len() > 1500 {
                2
            } else {
                3
            },
            dots,
            markers: marker_lines("markers", fig.markers, fig.x.scale)?,
            curves,
        })
    }
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let area = draw::titled(root, &self.title)?;
        let mut entries = vec![Entry {
            swatch: Swatch::Dot(INK),
            text: "possible squeal (one dot per case and frequency)".to_string(),
        }];
        entries.extend(self.curves.iter().map(Entry::of));
        let area = draw::legend_band(&area, &entries)?;
        let margins = Margins {
            right_axis: true,
            ..Margins::default()
        };
        let mut chart = draw::chart(&area, &self.x, &self.cases, margins)?;
        draw::mesh(
            &mut chart,
            &self.x,
            &self.cases,
            &self.x_label,
            &self.case_label,
        )?;
        let plot = chart.plotting_area();
        draw::right_axis(&area, plot, &self.mobility_y, &self.mobility_label)?;
        let frame = draw::frame(&self.x, &self.cases);
        for c in &self.curves {
            // Mobility in dB, drawn in case-number coordinates.
            let rescaled = Curve {
                points: c
                    .points
                    .iter()
                    .map(|&(x, y)| (x, draw::rescale(y, &self.mobility_y, &self.cases)))
                    .collect(),
                ..c.clone()
            };
            draw::curve(plot, &rescaled, &frame, 2)?;
        }
        draw::marker_lines(plot, &self.markers, &frame)?;
        draw::dots(plot, &self.dots, &frame, INK, self.dot_px)
    }
}

#[cfg(test)]
mod tests {
    use super::super::series::Line;
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    fn mobility(f: &[f64], fn_hz: f64, level: f64) -> Vec<f64> {
        f.iter()
            .map(|f| level / (1.0 + ((f - fn_hz) / (0.01 * fn_hz)).powi(2)).sqrt())
            .collect()
    }

    #[test]
    fn draws_every_dot_inside_and_both_axes() {
        let f: Vec<f64> = (0..=490).map(|i| 100.0 + 10.0 * f64::from(i)).collect();
        let normal = mobility(&f, 1420.0, 1e-3);
        let tangential = mobility(&f, 2480.0, 3e-3);
        let series = [
            Series {
                label: "normal",
                x: &f,
                y: &normal,
                line: Line::Dashed,
            },
            Series {
                label: "tangential",
                x: &f,
                y: &tangential,
                line: Line::Solid,
            },
        ];
        // 60 cases, squeal near 1550 Hz in every other case and near 2550 Hz in every third.
        let mut dots = Vec::new();
        for case in 0..60 {
            if case % 2 == 0 {
                dots.push(SquealDot {
                    case,
                    frequency_hz: 1550.0 + case as f64,
                });
            }
            if case % 3 == 0 {
                dots.push(SquealDot {
                    case,
                    frequency_hz: 2550.0 - case as f64,
                });
            }
        }
        let markers = [Marker {
            x: 1550.0,
            label: "1550 Hz (measured)",
        }];
        let fig = SquealDots {
            title: "18 m curve, inner leading wheel",
            cases: 60,
            dots: &dots,
            mobility: &series,
            markers: &markers,
            ..Default::default()
        };
        let svg = check_outputs(&out_dir("squeal_dots"), fig.canvas, |b, f| {
            squeal_dots_over_mobility(b, f, &fig)
        });
        // One circle per dot (the legend's dot is the only other circle).
        assert_eq!(svg.matches("<circle").count(), dots.len() + 1);
        let texts = svg_texts(&svg);
        for t in [
            "Case number",
            "Mobility (dB re 1 m/(N s))",
            "Frequency (Hz)",
            "1550 Hz (measured)",
            "normal",
            "tangential",
        ] {
            assert!(texts.iter().any(|s| s == t), "{t} missing");
        }
        // Right axis: peaks -50 dB (3e-3) and -60 dB; lowest about 20 log10(1e-3 / 250) = -108
        // dB at 5000 Hz, 58 dB rounded out to -120..-40 in steps of 20.
        for t in ["-40", "-120", "0", "60"] {
            assert!(
                texts.iter().any(|s| s == t),
                "tick {t} missing from {texts:?}"
            );
        }
    }

    #[test]
    fn smallest_canvas_still_draws() {
        // The legend wraps to more rows and the plot shrinks; nothing may fail.
        let f: Vec<f64> = (0..=49).map(|i| 100.0 + 100.0 * f64::from(i)).collect();
        let n = mobility(&f, 1420.0, 1e-3);
        let t = mobility(&f, 2480.0, 3e-3);
        let series = [
            Series {
                label: "normal",
                x: &f,
                y: &n,
                line: Line::Dashed,
            },
            Series {
                label: "tangential",
                x: &f,
                y: &t,
                line: Line::Solid,
            },
        ];
        let dots = [SquealDot {
            case: 3,
            frequency_hz: 1550.0,
        }];
        let canvas = Canvas {
            width_px: 480,
            height_px: 360,
        };
        let fig = SquealDots {
            title: "Small",
            cases: 10,
            dots: &dots,
            mobility: &series,
            canvas,
            ..Default::default()
        };
        let dir = out_dir("squeal_dots_small");
        let files =
            squeal_dots_over_mobility(&dir.join("fig"), &[Format::Svg, Format::Png], &fig).unwrap();
        let png = std::fs::read(&files[1]).unwrap();
        assert_eq!(super::super::test_support::png_dimensions(&png), (480, 360));
        // 280 px of plot width leave room for 3 labels: 100..5000 Hz in steps of 2000.
        let texts = svg_texts(&std::fs::read_to_string(&files[0]).unwrap());
        assert!(
            texts.iter().any(|t| t == "4000") && !texts.iter().any(|t| t == "1000"),
            "{texts:?}"
        );
    }

    #[test]
    fn rejects_cases_outside_the_study() {
        let f = [100.0, 200.0];
        let y = [1e-3, 1e-3];
        let series = [Series {
            label: "n",
            x: &f,
            y: &y,
            line: Line::Dashed,
        }];
        let dots = [SquealDot {
            case: 11,
            frequency_hz: 150.0,
        }];
        let fig = SquealDots {
            title: "t",
            cases: 10,
            dots: &dots,
            mobility: &series,
            ..Default::default()
        };
        let e = squeal_dots_over_mobility(Path::new("/nonexistent/x"), &[Format::Svg], &fig)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "dots[0].case = 11: allowed 0..=10 (cases)");
        let dots = [SquealDot {
            case: 1,
            frequency_hz: f64::INFINITY,
        }];
        let e = squeal_dots_over_mobility(
            Path::new("/nonexistent/x"),
            &[Format::Svg],
            &SquealDots { dots: &dots, ..fig },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "dots[0].frequency_hz = inf: must be finite");
        let e = squeal_dots_over_mobility(
            Path::new("/nonexistent/x"),
            &[Format::Svg],
            &SquealDots { cases: 0, ..fig },
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("cases = 0"), "{e}");
    }
}
