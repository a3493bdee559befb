//! Signals against time, in one or more stacked panels that share the time axis (e.g.
//! contact forces above, wheel velocities below, as the time-domain solution gives them).
//!
//! Signals much longer than the plot is wide are thinned by min-max decimation per pixel
//! column (see `geometry`), which keeps every peak and the envelope as drawn at full
//! resolution while keeping the SVG small.

use super::axis::{Axis, AxisPlan, Fit, ticks_along, ticks_x};
use super::draw::{self, Entry, Margins};
use super::geometry::decimate_min_max;
use super::output::{Canvas, Figure, Format, render};
use super::series::{Curve, Series, curves, extent};
use super::validate;
use crate::error::{Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One panel: a value axis and the signals drawn against it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Panel<'a> {
    /// Value axis (label with unit, e.g. "Lateral force (kN)").
    pub y: Axis<'a>,
    /// Signals (at least one), `x` = time in s (strictly increasing), `y` in the axis' unit.
    pub series: &'a [Series<'a>],
}

/// Signals against time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeSeries<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Time axis shared by the panels (default linear, "Time (s)", fitted to all signals).
    pub x: Axis<'a>,
    /// Panels top to bottom (1 to 6).
    pub panels: &'a [Panel<'a>],
    /// Canvas size.
    pub canvas: Canvas,
}

impl Default for TimeSeries<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x: Axis::linear("Time (s)"),
            panels: &[],
            canvas: Canvas::default(),
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn time_series(base: &Path, formats: &[Format], fig: &TimeSeries) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

/// Most panels on one canvas (each keeps at least ~90 px of plot at the smallest canvas).
const MAX_PANELS: usize = 6;

struct Prepared {
    title: String,
    x_label: String,
    x: AxisPlan,
    panels: Vec<(String, AxisPlan, Vec<Curve>)>,
    /// Pixel columns the signals are thinned to.
    columns: usize,
}

impl Prepared {
    fn new(fig: &TimeSeries) -> Result<Self> {
        validate::text("title", fig.title)?;
        if !(1..=MAX_PANELS).contains(&fig.panels.len()) {
            reject!(
                "panels has {} entries: allowed 1..={MAX_PANELS}",
                fig.panels.len()
            );
        }
        let mut colour = 0;
        let mut panels = Vec::new();
        for (p, panel) in fig.panels.iter().enumerate() {
            let what = format!("panels[{p}].series");
            for (i, s) in panel.series.iter().enumerate() {
                validate::increasing(&format!("{what}[{i}].x"), s.x)?;
            }
            let c = curves(&what, panel.series, fig.x.scale, panel.y.scale, colour)?;
            colour += c.len();
            panels.push((panel, c));
        }
        let (x0, x1) = validate::extent(panels.iter().flat_map(|(_, c)| {
            let (a, b, _, _) = extent(c);
            [a, b]
        }));
        let x = AxisPlan::new(&fig.x, "x", x0, x1, Fit::Exact, ticks_x(fig.canvas))?;
        // One column per pixel of the widest possible plot: the canvas width.
        let columns = fig.canvas.width_px as usize;
        // Each panel gets its share of the height for its labels.
        let n = fig.panels.len() as u32;
        let panel_ticks = ticks_along(fig.canvas.height_px.saturating_sub(220) / n, 75, 7);
        let panels = panels
            .into_iter()
            .enumerate()
            .map(|(p, (panel, curves))| {
                let curves: Vec<Curve> = curves
                    .into_iter()
                    .map(|c| Curve {
                        points: decimate_min_max(&c.points, x.lo, x.hi, columns),
                        ..c
                    })
                    .collect();
                let (_, _, y0, y1) = extent(&curves);
                let y = AxisPlan::new(
                    &panel.y,
                    &format!("panels[{p}].y"),
                    y0,
                    y1,
                    Fit::Nice,
                    panel_ticks,
                )?;
                Ok((panel.y.label.to_string(), y, curves))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            title: fig.title.to_string(),
            x_label: fig.x.label.to_string(),
            x,
            panels,
            columns,
        })
    }
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let area = draw::titled(root, &self.title)?;
        let entries: Vec<Entry> = self
            .panels
            .iter()
            .flat_map(|p| p.2.iter().map(Entry::of))
            .collect();
        let area = draw::legend_band(&area, &entries)?;
        // Equal plot heights: the bottom panel also holds the time axis labels.
        let n = self.panels.len() as u32;
        let h = area.dim_in_pixel().1;
        let gaps = draw::X_LABEL_AREA + 6 + (n - 1) * draw::PANEL_GAP + n * draw::TOP_MARGIN;
        let plot_h = h.saturating_sub(gaps) / n;
        let mut rest = area;
        for (k, (label, y, curves)) in self.panels.iter().enumerate() {
            let last = k + 1 == self.panels.len();
            let (panel, below) = if last {
                (rest.clone(), rest.clone())
            } else {
                rest.split_vertically(plot_h + draw::TOP_MARGIN + draw::PANEL_GAP)
            };
            let margins = Margins {
                x_labels: last,
                ..Margins::default()
            };
            let mut chart = draw::chart(&panel, &self.x, y, margins)?;
            let x_label = if last { self.x_label.as_str() } else { "" };
            draw::mesh(&mut chart, &self.x, y, x_label, label)?;
            let frame = draw::frame(&self.x, y);
            // Thinned signals zigzag between each pixel column's min and max: a 1 px stroke,
            // since thick strokes draw miter spikes beyond the data at such sharp turns.
            for c in curves {
                let width = if c.points.len() > 2 * self.columns {
                    1
                } else {
                    2
                };
                draw::curve(chart.plotting_area(), c, &frame, width)?;
            }
            rest = below;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::series::Line;
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    #[test]
    fn stacks_panels_and_thins_long_signals() {
        // A growing 1550 Hz oscillation (a limit cycle being reached), 0.2 s at 50 kHz:
        // 10 001 samples, thinned to at most 4 per pixel column of the 1200 px canvas.
        let t: Vec<f64> = (0..=10_000).map(|i| f64::from(i) * 2e-5).collect();
        let w = 2.0 * std::f64::consts::PI * 1550.0;
        let v: Vec<f64> = t
            .iter()
            .map(|t| 1e-3 * (1.0 - (-t / 0.03).exp()) * (w * t).sin())
            .collect();
        let f: Vec<f64> = t
            .iter()
            .map(|t| -5.0 + 0.4 * (w * t).cos() * (1.0 - (-t / 0.03).exp()))
            .collect();
        let forces = [Series {
            label: "lateral force, tread",
            x: &t,
            y: &f,
            line: Line::Solid,
        }];
        let velocities = [Series {
            label: "axial velocity",
            x: &t,
            y: &v,
            line: Line::Solid,
        }];
        let panels = [
            Panel {
                y: Axis::linear("Force (kN)"),
                series: &forces,
            },
            Panel {
                y: Axis::linear("Velocity (m/s)"),
                series: &velocities,
            },
        ];
        let fig = TimeSeries {
            title: "Time-domain solution, case 3",
            panels: &panels,
            ..Default::default()
        };
        let svg = check_outputs(&out_dir("time_series"), fig.canvas, |b, fm| {
            time_series(b, fm, &fig)
        });
        let texts = svg_texts(&svg);
        for s in [
            "Force (kN)",
            "Velocity (m/s)",
            "Time (s)",
            "lateral force, tread",
            "axial velocity",
            "0.20",
            "0.00",
        ] {
            assert!(texts.iter().any(|x| x == s), "{s} missing from {texts:?}");
        }
        // "Time (s)" once: only the bottom panel carries the time axis description.
        assert_eq!(texts.iter().filter(|x| *x == "Time (s)").count(), 1);
        // Thinned: each signal is one polyline of at most 4 x 1200 points.
        for polyline in svg.split("<polyline").skip(1) {
            let points = polyline
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            assert!(
                points.split_whitespace().count() <= 4 * 1200 + 2,
                "{}",
                points.len()
            );
        }
    }

    #[test]
    fn rejects_unordered_time_and_bad_panel_counts() {
        let t = [0.0, 2.0, 1.0];
        let y = [0.0, 1.0, 2.0];
        let s = [Series {
            label: "a",
            x: &t,
            y: &y,
            line: Line::Solid,
        }];
        let panels = [Panel {
            y: Axis::linear("F (N)"),
            series: &s,
        }];
        let fig = TimeSeries {
            title: "t",
            panels: &panels,
            ..Default::default()
        };
        let e = time_series(Path::new("/nonexistent/x"), &[Format::Svg], &fig)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "panels[0].series[0].x[2] = 1 after panels[0].series[0].x[1] = 2: values must increase strictly"
        );
        let e = time_series(
            Path::new("/nonexistent/x"),
            &[Format::Svg],
            &TimeSeries { panels: &[], ..fig },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "panels has 0 entries: allowed 1..=6");
    }
}
