//! A spectrogram: level (colour, dB) over time (x) and frequency (y), with a colour bar.
//!
//! The analogue of the paper's Fig. 2 (wheel vibration during the pass-by): squeal shows as
//! bright horizontal bands at the squeal frequencies, harmonics as bands at multiples. Each
//! value is drawn as a cell centred on its time and frequency; cell edges lie half-way
//! between neighbouring centres (in plot space, so geometric means on a log frequency axis),
//! the outer edges half a spacing beyond the first and last centre. Levels are coloured with
//! viridis (dark = low, yellow = high) over the level range, clamped at its ends; the
//! default range spans `dynamic_range_db` below the highest level.

use super::axis::{Axis, AxisPlan, Fit, Scale, ticks_x, ticks_y};
use super::colour::{INK, viridis};
use super::draw::{self, Margins};
use super::output::{Canvas, Drawn, Figure, Format, render};
use super::validate;
use crate::error::{Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Number of colour levels (the colour bar's steps; equal colours merge into one cell).
const LEVELS: usize = 256;
/// Width of the colour-bar strip right of the plot, px.
const BAR_STRIP: u32 = 150;

/// A spectrogram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heatmap<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Time axis (default linear, "Time (s)").
    pub x: Axis<'a>,
    /// Frequency axis (default linear, "Frequency (Hz)").
    pub y: Axis<'a>,
    /// Centres of the time frames, s, strictly increasing (at least 2).
    pub time_s: &'a [f64],
    /// Centres of the frequency bins, Hz, strictly increasing (at least 2).
    pub frequency_hz: &'a [f64],
    /// Levels, dB, time-major: `level_db[i * frequency_hz.len() + j]` at `time_s[i]`,
    /// `frequency_hz[j]`.
    pub level_db: &'a [f64],
    /// Colour-bar label with the reference, e.g. "Velocity level (dB re 1e-9 m/s)".
    pub level_label: &'a str,
    /// Level range coloured, dB; `None`: from the highest level down by `dynamic_range_db`
    /// (or to the lowest level if that is higher), rounded out to whole tick steps.
    pub level_range_db: Option<[f64; 2]>,
    /// Default span of the colour scale below the highest level, dB (> 0; default 60).
    pub dynamic_range_db: f64,
    /// Canvas size.
    pub canvas: Canvas,
}

impl Default for Heatmap<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x: Axis::linear("Time (s)"),
            y: Axis::linear("Frequency (Hz)"),
            time_s: &[],
            frequency_hz: &[],
            level_db: &[],
            level_label: "Level (dB)",
            level_range_db: None,
            dynamic_range_db: 60.0,
            canvas: Canvas::default(),
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn heatmap(base: &Path, formats: &[Format], fig: &Heatmap) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

struct Prepared {
    title: String,
    x_label: String,
    y_label: String,
    level_label: String,
    x: AxisPlan,
    y: AxisPlan,
    levels: AxisPlan,
    /// Cell edges in plot space.
    x_edges: Vec<f64>,
    y_edges: Vec<f64>,
    /// Colour index 0..LEVELS of every cell, time-major.
    index: Vec<usize>,
}

/// Cell edges around strictly increasing centres (at least two).
fn edges(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    let mut e = Vec::with_capacity(n + 1);
    e.push(c[0] - 0.5 * (c[1] - c[0]));
    e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
    e
}

fn centres(what: &str, values: &[f64], scale: Scale) -> Result<Vec<f64>> {
    let p = validate::to_plot(what, values, scale)?;
    if p.len() < 2 {
        reject!("{what} has {} value: a grid needs at least 2", p.len());
    }
    validate::increasing(what, values)?;
    Ok(p)
}

impl Prepared {
    fn new(fig: &Heatmap) -> Result<Self> {
        validate::text("title", fig.title)?;
        validate::text("level_label", fig.level_label)?;
        let tx = centres("time_s", fig.time_s, fig.x.scale)?;
        let fy = centres("frequency_hz", fig.frequency_hz, fig.y.scale)?;
        let cells = tx.len() * fy.len();
        if fig.level_db.len() != cells {
            reject!(
                "level_db has {} values: needs time_s.len() x frequency_hz.len() = {} x {} = {cells}",
                fig.level_db.len(),
                tx.len(),
                fy.len()
            );
        }
        validate::finite("level_db", fig.level_db)?;
        let level_axis = Axis::linear(fig.level_label);
        let levels = match fig.level_range_db {
            Some([a, b]) if a.is_finite() && b.is_finite() && a < b => AxisPlan::new(
                &level_axis.with_range(a, b),
                "level_label",
                a,
                b,
                Fit::Exact,
                ticks_y(fig.canvas),
            )?,
            Some([a, b]) => reject!("level_range_db = [{a}, {b}]: needs lo < hi, both finite"),
            None => {
                let d = fig.dynamic_range_db;
                if !(d.is_finite() && d > 0.0) {
                    reject!("dynamic_range_db = {d}: must be finite and > 0");
                }
                let (min, max) = validate::extent(fig.level_db.iter().copied());
                // At most `d` below the top, rounded out to whole tick steps.
                let lo = (max - d).max(min);
                AxisPlan::new(
                    &level_axis,
                    "level_label",
                    lo,
                    max,
                    Fit::Nice,
                    ticks_y(fig.canvas),
                )?
            }
        };
        let (lo, hi) = (levels.lo, levels.hi);
        let index = fig
            .level_db
            .iter()
            .map(|v| {
                ((((v - lo) / (hi - lo)) * LEVELS as f64).floor().max(0.0) as usize).min(LEVELS - 1)
            })
            .collect();
        let (x_edges, y_edges) = (edges(&tx), edges(&fy));
        Ok(Self {
            title: fig.title.to_string(),
            x_label: fig.x.label.to_string(),
            y_label: fig.y.label.to_string(),
            level_label: fig.level_label.to_string(),
            x: AxisPlan::new(
                &fig.x,
                "x",
                x_edges[0],
                x_edges[tx.len()],
                Fit::Exact,
                ticks_x(fig.canvas),
            )?,
            y: AxisPlan::new(
                &fig.y,
                "y",
                y_edges[0],
                y_edges[fy.len()],
                Fit::Exact,
                ticks_y(fig.canvas),
            )?,
            levels,
            x_edges,
            y_edges,
            index,
        })
    }
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let area = draw::titled(root, &self.title)?;
        let width = area.dim_in_pixel().0;
        let (main, bar) = area.split_horizontally(width - BAR_STRIP);
        let mut chart = draw::chart(&main, &self.x, &self.y, Margins::default())?;
        let frame = draw::frame(&self.x, &self.y);
        {
            let plot = chart.plotting_area();
            let ny = self.y_edges.len() - 1;
            for (i, column) in self.index.chunks(ny).enumerate() {
                let (x0, x1) = (
                    self.x_edges[i].max(frame.x0),
                    self.x_edges[i + 1].min(frame.x1),
                );
                if x0 >= x1 {
                    continue;
                }
                let mut j = 0;
                while j < ny {
                    let mut k = j + 1;
                    while k < ny && column[k] == column[j] {
                        k += 1;
                    }
                    let (y0, y1) = (self.y_edges[j].max(frame.y0), self.y_edges[k].min(frame.y1));
                    if y0 < y1 {
                        let colour = viridis((column[j] as f64 + 0.5) / LEVELS as f64);
                        plot.draw(&Rectangle::new([(x0, y0), (x1, y1)], colour.filled()))
                            .drawn("a cell")?;
                    }
                    j = k;
                }
            }
        }
        draw::mesh_over(&mut chart, &self.x, &self.y, &self.x_label, &self.y_label)?;
        self.colour_bar(&bar)
    }
}

impl Prepared {
    /// The colour bar: the level scale as a column of the colours, labelled on its right,
    /// aligned with the plot's top and bottom.
    fn colour_bar<DB: DrawingBackend>(&self, strip: &DrawingArea<DB, Shift>) -> Result<()> {
        let unit = AxisPlan {
            lo: 0.0,
            hi: 1.0,
            major: Vec::new(),
            minor: Vec::new(),
        };
        let chart = ChartBuilder::on(strip)
            .margin_top(draw::TOP_MARGIN)
            .margin_bottom(6 + draw::X_LABEL_AREA)
            .margin_left(14)
            .margin_right(draw::Y_LABEL_AREA + 8)
            .build_cartesian_2d(draw::coord(&unit), draw::coord(&self.levels))
            .drawn("the colour bar")?;
        let plot = chart.plotting_area();
        let step = (self.levels.hi - self.levels.lo) / LEVELS as f64;
        for k in 0..LEVELS {
            let y0 = self.levels.lo + k as f64 * step;
            plot.draw(&Rectangle::new(
                [(0.0, y0), (1.0, y0 + step)],
                viridis((k as f64 + 0.5) / LEVELS as f64).filled(),
            ))
            .drawn("the colour bar")?;
        }
        let (xr, yr) = plot.get_pixel_range();
        plot.strip_coord_spec()
            .draw(&Rectangle::new(
                [(0, 0), (xr.end - xr.start - 1, yr.end - yr.start - 1)],
                INK.stroke_width(1),
            ))
            .drawn("the colour bar")?;
        draw::right_axis(strip, plot, &self.levels, &self.level_label)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    #[test]
    fn cell_edges_halve_the_spacings() {
        assert_eq!(edges(&[0.0, 1.0, 3.0]), vec![-0.5, 0.5, 2.0, 4.0]);
    }

    #[test]
    fn draws_a_squeal_tone_and_its_harmonic() {
        // 40 frames over 2 s, 100 bins to 5 kHz; a tone at 1550 Hz that starts at 0.5 s and
        // its second harmonic 20 dB lower, over a noise floor at 40 dB.
        let t: Vec<f64> = (0..40).map(|i| 0.025 + 0.05 * f64::from(i)).collect();
        let f: Vec<f64> = (0..100).map(|j| 25.0 + 50.0 * f64::from(j)).collect();
        let mut level = Vec::new();
        for &ti in &t {
            for &fj in &f {
                let tone = |f0: f64, l: f64| {
                    if ti > 0.5 && (fj - f0).abs() < 30.0 {
                        l
                    } else {
                        0.0
                    }
                };
                level.push(40.0_f64.max(tone(1550.0, 110.0)).max(tone(3100.0, 90.0)));
            }
        }
        let fig = Heatmap {
            title: "Wheel vibration, axial",
            time_s: &t,
            frequency_hz: &f,
            level_db: &level,
            level_label: "Velocity level (dB re 1e-9 m/s)",
            ..Default::default()
        };
        let svg = check_outputs(&out_dir("heatmap"), fig.canvas, |b, fm| {
            heatmap(b, fm, &fig)
        });
        let texts = svg_texts(&svg);
        // Levels 40..110 dB, 60 dB range: 50..110, rounded out to 40..120 in steps of 20.
        for s in [
            "Time (s)",
            "Frequency (Hz)",
            "Velocity level (dB re 1e-9 m/s)",
            "40",
            "120",
        ] {
            assert!(texts.iter().any(|x| x == s), "{s} missing from {texts:?}");
        }
        // The floor (40 dB) takes the lowest colour; each frame is 1 run (silent) or 5 runs
        // (floor, tone, floor, harmonic, floor): 10 + 30 x 5 = 160 cells, plus 256
        // colour-bar steps, the frames of the plot and of the bar, and the white background.
        assert_eq!(svg.matches("<rect").count(), 160 + LEVELS + 2 + 1);
    }

    #[test]
    fn rejects_mismatched_grids() {
        let t = [0.0, 1.0];
        let f = [100.0, 200.0, 300.0];
        let base = Path::new("/nonexistent/x");
        let fig = Heatmap {
            title: "t",
            time_s: &t,
            frequency_hz: &f,
            level_db: &[0.0; 5],
            ..Default::default()
        };
        let e = heatmap(base, &[Format::Svg], &fig).unwrap_err().to_string();
        assert_eq!(
            e,
            "level_db has 5 values: needs time_s.len() x frequency_hz.len() = 2 x 3 = 6"
        );
        let e = heatmap(
            base,
            &[Format::Svg],
            &Heatmap {
                time_s: &[1.0, 0.0],
                level_db: &[0.0; 6],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("time_s[1] = 0 after time_s[0] = 1"), "{e}");
        let mut l = [0.0; 6];
        l[4] = f64::NEG_INFINITY;
        let e = heatmap(
            base,
            &[Format::Svg],
            &Heatmap {
                level_db: &l,
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "level_db[4] = -inf: values must be finite");
        let e = heatmap(
            base,
            &[Format::Svg],
            &Heatmap {
                level_db: &[0.0; 6],
                dynamic_range_db: 0.0,
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("dynamic_range_db = 0"), "{e}");
    }
}
