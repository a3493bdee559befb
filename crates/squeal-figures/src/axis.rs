//! Axes: scales (linear, logarithmic, decibel), ranges, tick positions and tick labels.
//!
//! Every figure draws in *plot space*: linear axes keep the data value, logarithmic axes use
//! log10 of it, decibel axes use `20 log10(|v| / reference)` (a field quantity such as
//! mobility or velocity; dB re 1 m/(N s) for mobility with `reference = 1`). Ticks are then
//! placed in plot space:
//!
//! - linear and decibel axes: Heckbert's "nice numbers" (steps 1, 2 or 5 x 10^k; P. S.
//!   Heckbert, "Nice numbers for graph labels", Graphics Gems, Academic Press 1990,
//!   pp. 61-63), the range rounded out to whole steps unless it is given;
//! - logarithmic axes: decades, labelled 1-2-5 within a decade when fewer than three decades
//!   are shown (every integer multiple when less than one), light grid lines at the integer
//!   multiples 2..9 as on semi-logarithmic paper; the range is the data range (or the one
//!   given), not rounded out to decades, so a 100-5000 Hz study fills the width.

use super::output::Canvas;
use crate::error::{Result, reject};

/// How data values map onto an axis.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Scale {
    /// The value itself.
    #[default]
    Linear,
    /// log10 of the value (values must be > 0), ticks at decades.
    Log,
    /// `20 log10(|v| / reference)` in dB (values must be non-zero): a level of a field
    /// quantity (mobility, velocity, force) re `reference` in the data's unit.
    Decibel {
        /// Reference value in the data's unit (> 0), e.g. 1 m/(N s) for mobility.
        reference: f64,
    },
}

impl Scale {
    /// The plot-space value of a data value, `None` where the scale has none.
    pub(crate) fn to_plot(self, v: f64) -> Option<f64> {
        let p = match self {
            Scale::Linear => v,
            Scale::Log if v > 0.0 => v.log10(),
            Scale::Decibel { reference } if v != 0.0 => 20.0 * (v.abs() / reference).log10(),
            _ => return None,
        };
        p.is_finite().then_some(p)
    }

    /// What the scale needs of a value, for error messages.
    pub(crate) fn requirement(self) -> &'static str {
        match self {
            Scale::Linear => "a finite value",
            Scale::Log => "a value > 0 on a logarithmic axis",
            Scale::Decibel { .. } => "a non-zero value on a decibel axis",
        }
    }

    /// A given range (in the axis' displayed unit: data units, dB for decibel axes) in plot
    /// space.
    fn range_to_plot(self, v: f64) -> Option<f64> {
        match self {
            Scale::Log => Scale::Log.to_plot(v),
            Scale::Linear | Scale::Decibel { .. } => v.is_finite().then_some(v),
        }
    }

    fn check(self, what: &str) -> Result<()> {
        if let Scale::Decibel { reference } = self
            && !(reference.is_finite() && reference > 0.0)
        {
            reject!("{what}.scale reference = {reference}: must be finite and > 0");
        }
        Ok(())
    }
}

/// One axis of a figure.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Axis<'a> {
    /// Label with its unit, e.g. `"Frequency (Hz)"` (must not be empty).
    pub label: &'a str,
    /// Scale of the axis.
    pub scale: Scale,
    /// Range `[lo, hi]` in the displayed unit (data units; dB on decibel axes). `None`: fit
    /// the data. Data outside a given range is clipped at the plot frame.
    pub range: Option<[f64; 2]>,
}

impl<'a> Axis<'a> {
    /// A linear axis fitted to the data.
    pub fn linear(label: &'a str) -> Self {
        Self {
            label,
            scale: Scale::Linear,
            range: None,
        }
    }

    /// A logarithmic axis fitted to the data.
    pub fn log(label: &'a str) -> Self {
        Self {
            label,
            scale: Scale::Log,
            range: None,
        }
    }

    /// A decibel axis `20 log10(|v| / reference)` fitted to the data.
    pub fn decibel(label: &'a str, reference: f64) -> Self {
        Self {
            label,
            scale: Scale::Decibel { reference },
            range: None,
        }
    }

    /// The same axis with a given range (displayed unit).
    pub fn with_range(self, lo: f64, hi: f64) -> Self {
        Self {
            range: Some([lo, hi]),
            ..self
        }
    }
}

/// How an axis without a given range is fitted to the data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fit {
    /// Exactly the data range (frequency axes: the study's band fills the width).
    Exact,
    /// Rounded out to whole tick steps (levels, counts).
    Nice,
}

/// A laid-out axis in plot space: range, labelled (major) and grid-only (minor) positions.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct AxisPlan {
    /// Plot-space range.
    pub lo: f64,
    /// Plot-space range.
    pub hi: f64,
    /// Labelled tick positions (plot space) and their labels.
    pub major: Vec<(f64, String)>,
    /// Light grid positions (plot space).
    pub minor: Vec<f64>,
}

/// Target number of labelled ticks along an axis of about `px` pixels: one per `spacing`
/// px (room for a label and a gap), at least 3 and at most `max`.
pub(crate) fn ticks_along(px: u32, spacing: u32, max: usize) -> usize {
    ((px / spacing) as usize).clamp(3, max)
}

/// Target number of labelled ticks across a canvas (9 on the default 1200 px: the label
/// areas take about 200 px, a label about 110 px).
pub(crate) fn ticks_x(canvas: Canvas) -> usize {
    ticks_along(canvas.width_px.saturating_sub(200), 110, 9)
}

/// Target number of labelled ticks up a canvas (7 on the default 750 px: title, legend and
/// x labels take about 220 px, a label row about 75 px).
pub(crate) fn ticks_y(canvas: Canvas) -> usize {
    ticks_along(canvas.height_px.saturating_sub(220), 75, 7)
}

impl AxisPlan {
    /// Lays out `axis` for plot-space data spanning `[data_lo, data_hi]` (finite).
    pub(crate) fn new(
        axis: &Axis,
        what: &str,
        data_lo: f64,
        data_hi: f64,
        fit: Fit,
        ticks: usize,
    ) -> Result<Self> {
        if axis.label.trim().is_empty() {
            reject!("{what}.label is empty: every axis needs a label with its unit");
        }
        axis.scale.check(what)?;
        let (lo, hi, given) = match axis.range {
            Some([a, b]) => {
                let (pa, pb) = (axis.scale.range_to_plot(a), axis.scale.range_to_plot(b));
                match (pa, pb) {
                    (Some(pa), Some(pb)) if pa < pb => (pa, pb, true),
                    _ => reject!(
                        "{what}.range = [{a}, {b}]: needs lo < hi, both finite{}",
                        if axis.scale == Scale::Log {
                            " and > 0"
                        } else {
                            ""
                        }
                    ),
                }
            }
            None => {
                let (lo, hi) = widen_degenerate(axis.scale, data_lo, data_hi);
                (lo, hi, false)
            }
        };
        Ok(match axis.scale {
            Scale::Log => log_plan(lo, hi, ticks),
            Scale::Linear | Scale::Decibel { .. } => {
                linear_plan(lo, hi, if given { Fit::Exact } else { fit }, ticks)
            }
        })
    }

    /// The label of a labelled position (the formatter plotters calls back with it).
    pub(crate) fn label(&self, v: f64) -> String {
        self.major
            .iter()
            // plotters hands back the very values of `major`: compare bit for bit.
            .find(|(p, _)| p.to_bits() == v.to_bits())
            .map_or_else(String::new, |(_, s)| s.clone())
    }

    /// Labelled positions only.
    pub(crate) fn major_positions(&self) -> Vec<f64> {
        self.major.iter().map(|(p, _)| *p).collect()
    }

    /// Whether a plot-space value lies in the range (with a relative tolerance of 1e-9).
    #[cfg(test)]
    pub(crate) fn contains(&self, v: f64) -> bool {
        let tol = 1e-9 * (self.hi - self.lo);
        v >= self.lo - tol && v <= self.hi + tol
    }
}

/// A zero-width data range made visible: +-10 % of the value (+-1 near zero), a factor
/// sqrt(10) either way on a log axis.
fn widen_degenerate(scale: Scale, lo: f64, hi: f64) -> (f64, f64) {
    if hi > lo {
        return (lo, hi);
    }
    match scale {
        Scale::Log => (lo - 0.5, hi + 0.5),
        Scale::Linear | Scale::Decibel { .. } => {
            let d = (0.1 * lo.abs()).max(1.0);
            (lo - d, hi + d)
        }
    }
}

/// Heckbert's nice number: 1, 2, 5 or 10 times a power of ten near `x` (> 0), rounded to
/// the nearest when `round`, else the smallest not below `x`.
pub(crate) fn nice_number(x: f64, round: bool) -> f64 {
    let e = x.log10().floor();
    let p = 10f64.powf(e);
    let f = x / p;
    let nf = if round {
        if f < 1.5 {
            1.0
        } else if f < 3.0 {
            2.0
        } else if f < 7.0 {
            5.0
        } else {
            10.0
        }
    } else if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nf * p
}

fn linear_plan(lo: f64, hi: f64, fit: Fit, ticks: usize) -> AxisPlan {
    let step = nice_number(
        nice_number(hi - lo, false) / (ticks.max(2) - 1) as f64,
        true,
    );
    let (lo, hi) = match fit {
        Fit::Exact => (lo, hi),
        Fit::Nice => ((lo / step).floor() * step, (hi / step).ceil() * step),
    };
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let tol = 1e-9;
    let k0 = (lo / step - tol).ceil() as i64;
    let k1 = (hi / step + tol).floor() as i64;
    let major = (k0..=k1)
        .map(|k| {
            let v = k as f64 * step;
            (v, format_fixed(v, decimals))
        })
        .collect();
    AxisPlan {
        lo,
        hi,
        major,
        minor: Vec::new(),
    }
}

/// `v` with `decimals` decimals, never `-0`.
fn format_fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Label of `m x 10^d` (m = 1..9): plain decimals for 1e-4 <= v < 1e6, else `me<d>`.
fn format_decade(m: u32, d: i32) -> String {
    if (-4..6).contains(&d) {
        let v = f64::from(m) * 10f64.powi(d);
        format_fixed(v, (-d).max(0) as usize)
    } else {
        format!("{m}e{d}")
    }
}

fn log_plan(lo: f64, hi: f64, ticks: usize) -> AxisPlan {
    let span = hi - lo;
    let candidates = |multipliers: &[u32]| -> Vec<(f64, u32, i32)> {
        let mut out = Vec::new();
        for d in (lo.floor() as i32 - 1)..=(hi.ceil() as i32) {
            for &m in multipliers {
                let p = f64::from(m).log10() + f64::from(d);
                if p >= lo - 1e-9 && p <= hi + 1e-9 {
                    out.push((p, m, d));
                }
            }
        }
        out
    };
    let all: [u32; 9] = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    let sets: [&[u32]; 3] = [&[1], &[1, 2, 5], &all];
    let start = if span >= 3.0 {
        0
    } else if span >= 1.0 {
        1
    } else {
        2
    };
    let mut major = Vec::new();
    for set in &sets[start..] {
        major = candidates(set);
        if major.len() >= 2 {
            break;
        }
    }
    if major.len() < 2 {
        // Less than a factor two: nice linear ticks in data units, placed on the log axis.
        let (a, b) = (10f64.powf(lo), 10f64.powf(hi));
        let linear = linear_plan(a, b, Fit::Exact, ticks);
        return AxisPlan {
            lo,
            hi,
            major: linear
                .major
                .into_iter()
                .filter(|(v, _)| *v > 0.0)
                .map(|(v, s)| (v.log10(), s))
                .collect(),
            minor: Vec::new(),
        };
    }
    let minor = candidates(&all)
        .into_iter()
        .filter(|c| !major.iter().any(|m| m.1 == c.1 && m.2 == c.2))
        .map(|c| c.0)
        .collect();
    AxisPlan {
        lo,
        hi,
        major: major
            .into_iter()
            .map(|(p, m, d)| (p, format_decade(m, d)))
            .collect(),
        minor,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(p: &AxisPlan) -> Vec<&str> {
        p.major.iter().map(|(_, s)| s.as_str()).collect()
    }

    #[test]
    fn heckbert_loose_labels() {
        // Heckbert's loose labelling of 0..450 with about 7 ticks: range 500, step 100.
        let p = linear_plan(0.0, 450.0, Fit::Nice, 7);
        assert_eq!((p.lo, p.hi), (0.0, 500.0));
        assert_eq!(labels(&p), ["0", "100", "200", "300", "400", "500"]);
        // A dB range -131.3 .. -62.4 (69 dB): nice(69) = 100, 100 / 6 = 16.7 -> step 20.
        let p = linear_plan(-131.3, -62.4, Fit::Nice, 7);
        assert_eq!((p.lo, p.hi), (-140.0, -60.0));
        assert_eq!(labels(&p), ["-140", "-120", "-100", "-80", "-60"]);
        // Fractional steps keep their decimals and never print -0: range 0.034, nice(0.034)
        // = 0.05, 0.05 / 6 = 0.0083 rounds to 0.01.
        let p = linear_plan(-0.013, 0.021, Fit::Nice, 7);
        assert_eq!(
            labels(&p),
            ["-0.02", "-0.01", "0.00", "0.01", "0.02", "0.03"]
        );
    }

    #[test]
    fn nice_numbers_are_1_2_5_decades() {
        for (x, round, want) in [
            (0.7, true, 0.5),
            (1.4, true, 1.0),
            (2.9, true, 2.0),
            (6.9, true, 5.0),
            (7.0, true, 10.0),
            (1.0, false, 1.0),
            (1.01, false, 2.0),
            (4.2e-3, false, 5e-3),
            (5.01e3, false, 1e4),
        ] {
            let got = nice_number(x, round);
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "nice({x}, {round}) = {got}, want {want}"
            );
        }
    }

    #[test]
    fn exact_fit_keeps_the_range_and_ticks_inside() {
        // nice(4900) = 5000, 5000 / 8 = 625 rounds to 500.
        let p = linear_plan(100.0, 5000.0, Fit::Exact, 9);
        assert_eq!((p.lo, p.hi), (100.0, 5000.0));
        let want: Vec<String> = (1..=10).map(|k| (500 * k).to_string()).collect();
        assert_eq!(labels(&p), want);
        assert!(p.major.iter().all(|(v, _)| *v >= 100.0 && *v <= 5000.0));
    }

    #[test]
    fn log_axis_of_a_squeal_study_is_labelled_1_2_5() {
        let p = log_plan(100f64.log10(), 5000f64.log10(), 9);
        assert_eq!(labels(&p), ["100", "200", "500", "1000", "2000", "5000"]);
        // Minor grid: 300, 400, 600, 700, 800, 900, 3000, 4000.
        assert_eq!(p.minor.len(), 8);
        let minor_hz: Vec<f64> = p.minor.iter().map(|m| 10f64.powf(*m)).collect();
        for want in [300.0, 900.0, 3000.0, 4000.0] {
            assert!(
                minor_hz.iter().any(|m| (m - want).abs() < 1e-9 * want),
                "{want} missing"
            );
        }
    }

    #[test]
    fn log_axis_over_many_decades_labels_decades_only() {
        let p = log_plan(1.0, 5.0, 9);
        assert_eq!(labels(&p), ["10", "100", "1000", "10000", "100000"]);
        assert_eq!(p.minor.len(), 4 * 8);
        let p = log_plan(-9.0, -5.0, 9);
        assert_eq!(labels(&p), ["1e-9", "1e-8", "1e-7", "1e-6", "1e-5"]);
    }

    #[test]
    fn short_log_axes_still_get_two_labels() {
        // 1000..3000 Hz (less than a decade): every integer multiple.
        let p = log_plan(3.0, 3000f64.log10(), 9);
        assert_eq!(labels(&p), ["1000", "2000", "3000"]);
        // 1200..1800 Hz (less than a factor two): linear nice ticks placed on the log axis.
        let p = log_plan(1200f64.log10(), 1800f64.log10(), 9);
        assert!(p.major.len() >= 3, "{:?}", p.major);
        for (pos, label) in &p.major {
            let v: f64 = label.parse().unwrap();
            assert!((10f64.powf(*pos) - v).abs() < 1e-9 * v);
        }
    }

    #[test]
    fn scales_map_and_reject() {
        assert_eq!(Scale::Log.to_plot(1000.0), Some(3.0));
        assert_eq!(Scale::Log.to_plot(0.0), None);
        assert_eq!(Scale::Log.to_plot(-1.0), None);
        // 1e-3 m/(N s) is -60 dB re 1 m/(N s), whatever its sign.
        let db = Scale::Decibel { reference: 1.0 };
        assert!((db.to_plot(-1e-3).unwrap() + 60.0).abs() < 1e-12);
        assert_eq!(db.to_plot(0.0), None);
        // Re 1e-9 m/s: 1e-6 m/s is 60 dB.
        let db = Scale::Decibel { reference: 1e-9 };
        assert!((db.to_plot(1e-6).unwrap() - 60.0).abs() < 1e-9);
        assert_eq!(Scale::Linear.to_plot(f64::NAN), None);
    }

    #[test]
    fn plans_reject_bad_axes() {
        let e = AxisPlan::new(&Axis::linear(""), "x", 0.0, 1.0, Fit::Nice, 7)
            .unwrap_err()
            .to_string();
        assert!(e.contains("x.label is empty"), "{e}");
        let e = AxisPlan::new(
            &Axis::log("f (Hz)").with_range(0.0, 10.0),
            "x",
            0.0,
            1.0,
            Fit::Nice,
            7,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("x.range = [0, 10]") && e.contains("> 0"), "{e}");
        let e = AxisPlan::new(
            &Axis::linear("v").with_range(2.0, 1.0),
            "y",
            0.0,
            1.0,
            Fit::Nice,
            7,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("y.range = [2, 1]") && e.contains("lo < hi"),
            "{e}"
        );
        let e = AxisPlan::new(&Axis::decibel("L (dB)", -1.0), "y", 0.0, 1.0, Fit::Nice, 7)
            .unwrap_err()
            .to_string();
        assert!(e.contains("reference = -1"), "{e}");
    }

    #[test]
    fn degenerate_data_gets_a_visible_range() {
        let p = AxisPlan::new(&Axis::linear("v (m/s)"), "y", 3.0, 3.0, Fit::Nice, 7).unwrap();
        assert!(p.lo < 3.0 && p.hi > 3.0 && p.major.len() >= 2, "{p:?}");
        let p = AxisPlan::new(&Axis::log("f (Hz)"), "x", 3.0, 3.0, Fit::Exact, 9).unwrap();
        assert!(p.contains(3.0) && p.major.len() >= 2, "{p:?}");
    }
}
