//! How often each frequency band squeals: bars of the fraction of cases with at least one
//! possible squeal frequency in the band (the paper's measure of occurrence, e.g. "involved
//! in squeal in less than 10 % of the 450 cases"), with the measured tones as labelled
//! lines.
//!
//! Bands are given as `[lo, hi)` pairs in Hz: one-third octaves (IEC 61260-1) on a
//! logarithmic axis, or equal bins (e.g. 25 Hz) on a linear one. Each bar spans its band,
//! so bar widths show the bandwidth and a one-third-octave bar is as wide on the log axis
//! at 500 Hz as at 4 kHz.

use super::axis::{Axis, AxisPlan, Fit, ticks_x, ticks_y};
use super::colour::{INK, series_colour, tint};
use super::draw::{self, Entry, Margins, Swatch};
use super::output::{Canvas, Drawn, Figure, Format, render};
use super::series::{Marker, MarkerLine, marker_lines};
use super::validate;
use crate::error::{Result, reject};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Occurrence of squeal by frequency band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Occurrence<'a> {
    /// Title (must not be empty).
    pub title: &'a str,
    /// Frequency axis (default logarithmic, "Frequency (Hz)", fitted to the bands).
    pub x: Axis<'a>,
    /// Label of the value axis (default "Cases with possible squeal (%)").
    pub y_label: &'a str,
    /// Frequency bands `[lo, hi)`, Hz, lo < hi (at least one).
    pub bands: &'a [[f64; 2]],
    /// Fraction of cases (0 ..= 1) with squeal in each band, as many as `bands`; drawn in %.
    pub fraction: &'a [f64],
    /// Text of the bars' legend entry (default "cases with possible squeal in the band").
    pub bar_label: &'a str,
    /// Vertical markers, e.g. the measured tones, `x` in Hz.
    pub markers: &'a [Marker<'a>],
    /// Canvas size.
    pub canvas: Canvas,
}

impl Default for Occurrence<'_> {
    fn default() -> Self {
        Self {
            title: "",
            x: Axis::log("Frequency (Hz)"),
            y_label: "Cases with possible squeal (%)",
            bands: &[],
            fraction: &[],
            bar_label: "cases with possible squeal in the band",
            markers: &[],
            canvas: Canvas::default(),
        }
    }
}

/// Writes `base.svg` / `base.png` (as `formats` ask) and returns the files written.
pub fn occurrence_histogram(
    base: &Path,
    formats: &[Format],
    fig: &Occurrence,
) -> Result<Vec<PathBuf>> {
    render(&Prepared::new(fig)?, fig.canvas, base, formats)
}

/// Bands `[lo r^i, lo r^(i+1))` of constant ratio `r` from `lo` until they cover `hi`:
/// equal widths on a logarithmic axis, e.g. `r = 1.01` for 1 % bands, narrow enough to tell
/// 1420 from 1550 Hz, or `r = 2^(1/3)` for one-third octaves. Empty unless
/// `0 < lo < hi` and `r > 1`.
///
/// ```
/// let bands = squeal_figures::constant_ratio_bands(100.0, 400.0, 2.0);
/// assert_eq!(bands, [[100.0, 200.0], [200.0, 400.0]]);
/// ```
pub fn constant_ratio_bands(lo: f64, hi: f64, ratio: f64) -> Vec<[f64; 2]> {
    if !(lo > 0.0 && hi > lo && ratio > 1.0 && hi.is_finite()) {
        return Vec::new();
    }
    let n = ((hi / lo).ln() / ratio.ln()).ceil() as i32;
    (0..n)
        .map(|i| [lo * ratio.powi(i), lo * ratio.powi(i + 1)])
        .collect()
}

struct Prepared {
    title: String,
    x_label: String,
    y_label: String,
    bar_label: String,
    x: AxisPlan,
    y: AxisPlan,
    /// (lo, hi, percent) in plot space.
    bars: Vec<(f64, f64, f64)>,
    markers: Vec<MarkerLine>,
}

impl Prepared {
    fn new(fig: &Occurrence) -> Result<Self> {
        validate::text("title", fig.title)?;
        validate::text("y_label", fig.y_label)?;
        if fig.bands.is_empty() {
            reject!("bands is empty: the histogram needs at least one band");
        }
        validate::same_len("bands", fig.bands.len(), "fraction", fig.fraction.len())?;
        validate::finite("fraction", fig.fraction)?;
        let bars = fig
            .bands
            .iter()
            .zip(fig.fraction)
            .enumerate()
            .map(|(i, (&[lo, hi], &fr))| {
                if !(0.0..=1.0).contains(&fr) {
                    reject!("fraction[{i}] = {fr}: allowed 0..=1 (a fraction of the cases)");
                }
                let a = validate::scalar(&format!("bands[{i}][0]"), lo, fig.x.scale)?;
                let b = validate::scalar(&format!("bands[{i}][1]"), hi, fig.x.scale)?;
                if a >= b {
                    reject!("bands[{i}] = [{lo}, {hi}]: needs lo < hi");
                }
                Ok((a, b, 100.0 * fr))
            })
            .collect::<Result<Vec<_>>>()?;
        let (x0, x1) = validate::extent(bars.iter().flat_map(|b| [b.0, b.1]));
        // 0 .. the largest bar rounded up to a nice step (at least 10 %), never above 100 %.
        let top = bars.iter().map(|b| b.2).fold(0.0, f64::max).max(10.0);
        let y_axis = Axis::linear(fig.y_label);
        let mut y = AxisPlan::new(&y_axis, "y_label", 0.0, top, Fit::Nice, ticks_y(fig.canvas))?;
        if y.hi > 100.0 {
            y = AxisPlan::new(
                &y_axis.with_range(0.0, 100.0),
                "y_label",
                0.0,
                100.0,
                Fit::Exact,
                ticks_y(fig.canvas),
            )?;
        }
        Ok(Self {
            title: fig.title.to_string(),
            x_label: fig.x.label.to_string(),
            y_label: fig.y_label.to_string(),
            bar_label: fig.bar_label.to_string(),
            x: AxisPlan::new(&fig.x, "x", x0, x1, Fit::Exact, ticks_x(fig.canvas))?,
            y,
            bars,
            markers: marker_lines("markers", fig.markers, fig.x.scale)?,
        })
    }
}

impl Figure for Prepared {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        let fill = tint(series_colour(0), 0.35);
        let area = draw::titled(root, &self.title)?;
        let entries = [Entry {
            swatch: Swatch::Fill(fill),
            text: self.bar_label.clone(),
        }];
        let area = draw::legend_band(&area, &entries)?;
        let mut chart = draw::chart(&area, &self.x, &self.y, Margins::default())?;
        draw::mesh(&mut chart, &self.x, &self.y, &self.x_label, &self.y_label)?;
        let plot = chart.plotting_area();
        let frame = draw::frame(&self.x, &self.y);
        for &(lo, hi, pct) in self.bars.iter().filter(|b| b.2 > 0.0) {
            let (lo, hi) = (lo.max(frame.x0), hi.min(frame.x1));
            if lo >= hi {
                continue;
            }
            let corners = [(lo, 0.0), (hi, pct.min(frame.y1))];
            plot.draw(&Rectangle::new(corners, fill.filled()))
                .drawn("a bar")?;
            plot.draw(&Rectangle::new(corners, INK.stroke_width(1)))
                .drawn("a bar")?;
        }
        draw::marker_lines(plot, &self.markers, &frame)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{check_outputs, out_dir, svg_texts};
    use super::*;

    /// One-third-octave bands of IEC 61260-1 (base 10): mid-bands 10^(k/10), edges at
    /// 10^(+-1/20) of the mid-band.
    fn third_octaves(k: std::ops::RangeInclusive<i32>) -> Vec<[f64; 2]> {
        k.map(|k| {
            let c = 10f64.powf(f64::from(k) / 10.0);
            [c * 10f64.powf(-0.05), c * 10f64.powf(0.05)]
        })
        .collect()
    }

    #[test]
    fn constant_ratio_bands_are_the_iec_third_octaves_and_cover_the_range() {
        // Base-10 third octaves from the 100 Hz band to the 5 kHz band, built by the other
        // route (edges around each mid-band).
        let iec = third_octaves(20..=37);
        let (lo, hi) = (iec[0][0], iec[iec.len() - 1][1]);
        let bands = constant_ratio_bands(lo, hi * (1.0 - 1e-12), 10f64.powf(0.1));
        assert_eq!(bands.len(), iec.len());
        for (b, want) in bands.iter().zip(&iec) {
            assert!((b[0] / want[0] - 1.0).abs() < 1e-12, "{b:?} {want:?}");
            assert!((b[1] / want[1] - 1.0).abs() < 1e-12, "{b:?} {want:?}");
        }
        // 1 % bands: contiguous, the last one the first to reach hi.
        let b = constant_ratio_bands(100.0, 5000.0, 1.01);
        assert!(b.windows(2).all(|w| w[0][1].to_bits() == w[1][0].to_bits()));
        assert!(b[b.len() - 1][1] >= 5000.0 && b[b.len() - 1][0] < 5000.0);
        assert!(constant_ratio_bands(0.0, 5000.0, 1.01).is_empty());
        assert!(constant_ratio_bands(100.0, 5000.0, 1.0).is_empty());
    }

    #[test]
    fn draws_one_bar_per_nonzero_band() {
        let bands = third_octaves(20..=37); // 100 Hz .. 5 kHz
        let mut fraction = vec![0.0; bands.len()];
        fraction[11] = 0.42; // 1250 Hz band
        fraction[12] = 0.18; // 1600 Hz band
        fraction[14] = 0.3; // 2500 Hz band
        let markers = [
            Marker {
                x: 530.0,
                label: "530",
            },
            Marker {
                x: 1330.0,
                label: "1330",
            },
            Marker {
                x: 1550.0,
                label: "1550",
            },
            Marker {
                x: 2550.0,
                label: "2550",
            },
        ];
        let fig = Occurrence {
            title: "Occurrence of squeal, 450 cases",
            bands: &bands,
            fraction: &fraction,
            markers: &markers,
            ..Default::default()
        };
        let svg = check_outputs(&out_dir("occurrence"), fig.canvas, |b, f| {
            occurrence_histogram(b, f, &fig)
        });
        // The white background; each non-zero bar a filled and an outlined rectangle; the
        // frame, the legend swatch (2) and the white grounds of the four marker labels.
        let rects = svg.matches("<rect").count();
        assert_eq!(rects, 1 + 2 * 3 + 1 + 2 + 4, "{rects} rectangles");
        // 0..42 % rounds out to 0..50 % in steps of 10 (Heckbert).
        let texts = svg_texts(&svg);
        for t in [
            "0",
            "10",
            "50",
            "1330",
            "Cases with possible squeal (%)",
            "cases with possible squeal in the band",
        ] {
            assert!(texts.iter().any(|s| s == t), "{t} missing from {texts:?}");
        }
        assert!(!texts.iter().any(|s| s == "60"));
    }

    #[test]
    fn rejects_bad_bands_and_fractions() {
        let bands = [[100.0, 125.0], [125.0, 160.0]];
        let base = Path::new("/nonexistent/x");
        let fig = Occurrence {
            title: "t",
            bands: &bands,
            fraction: &[0.1, 1.2],
            ..Default::default()
        };
        let e = occurrence_histogram(base, &[Format::Png], &fig)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "fraction[1] = 1.2: allowed 0..=1 (a fraction of the cases)"
        );
        let bad = [[100.0, 125.0], [160.0, 125.0]];
        let e = occurrence_histogram(
            base,
            &[Format::Png],
            &Occurrence {
                bands: &bad,
                fraction: &[0.1, 0.2],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert_eq!(e, "bands[1] = [160, 125]: needs lo < hi");
        let e = occurrence_histogram(
            base,
            &[Format::Png],
            &Occurrence {
                fraction: &[0.1],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("bands has 2 values but fraction has 1"), "{e}");
        let e = occurrence_histogram(
            base,
            &[Format::Png],
            &Occurrence {
                bands: &[],
                fraction: &[],
                ..fig
            },
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("bands is empty"), "{e}");
    }
}
