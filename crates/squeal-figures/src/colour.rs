//! Colours: a colour-blind-safe palette for curves and regions, and the viridis colour map
//! for levels.
//!
//! - Curves: the eight colours of Okabe & Ito (Color Universal Design, 2008; recommended by
//!   B. Wong, "Points of view: Color blindness", Nature Methods 8, 441, 2011), ordered so
//!   that the first two (blue, vermillion) differ for every kind of colour vision and the
//!   hard-to-see yellow comes last.
//! - Levels: viridis (S. van der Walt and N. Smith, matplotlib 1.5, 2015, public domain),
//!   perceptually uniform with monotonic lightness, so a grey-scale print keeps the order of
//!   levels. Nine samples at t = 0, 1/8, ..., 1 (as R's `viridis(9)` lists them),
//!   interpolated linearly in sRGB.

use plotters::style::RGBColor;

/// Text, axes and frame.
pub(crate) const INK: RGBColor = RGBColor(25, 25, 25);
/// Vertical marker lines and their labels (measured tones).
pub(crate) const MARKER: RGBColor = RGBColor(90, 90, 90);
/// Labelled grid lines.
pub(crate) const GRID_BOLD: RGBColor = RGBColor(205, 205, 205);
/// Light grid lines (log-axis subdivisions).
pub(crate) const GRID_LIGHT: RGBColor = RGBColor(236, 236, 236);

/// Okabe-Ito colours in the order curves take them.
const SERIES: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
    RGBColor(240, 228, 66),  // yellow
];

/// Colour of the `i`-th curve (cycling after eight).
pub(crate) fn series_colour(i: usize) -> RGBColor {
    SERIES[i % SERIES.len()]
}

/// `c` mixed with white: `amount` 0 keeps it, 1 gives white.
pub(crate) fn tint(c: RGBColor, amount: f64) -> RGBColor {
    let mix =
        |v: u8| (f64::from(v) + (255.0 - f64::from(v)) * amount.clamp(0.0, 1.0)).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// viridis at t = k/8, k = 0..8.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (0x44, 0x01, 0x54),
    (0x47, 0x2d, 0x7b),
    (0x3b, 0x52, 0x8b),
    (0x2c, 0x72, 0x8e),
    (0x21, 0x90, 0x8c),
    (0x27, 0xad, 0x81),
    (0x5d, 0xc8, 0x63),
    (0xaa, 0xdc, 0x32),
    (0xfd, 0xe7, 0x25),
];

/// viridis at `t` in [0, 1] (clamped): dark blue-violet at 0, yellow at 1.
pub(crate) fn viridis(t: f64) -> RGBColor {
    let (r, g, b) = viridis_exact(t);
    RGBColor(r.round() as u8, g.round() as u8, b.round() as u8)
}

/// The interpolated viridis channels before rounding to 8 bits (0..255).
fn viridis_exact(t: f64) -> (f64, f64, f64) {
    let s = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let i = (s.floor() as usize).min(VIRIDIS.len() - 2);
    let f = s - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let lerp = |p: u8, q: u8| f64::from(p) + f * (f64::from(q) - f64::from(p));
    (lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative luminance of sRGB channels 0..255 (IEC 61966-2-1 transfer, BT.709 weights).
    fn luminance_of(r: f64, g: f64, b: f64) -> f64 {
        let lin = |v: f64| {
            let s = v / 255.0;
            if s <= 0.04045 {
                s / 12.92
            } else {
                ((s + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
    }

    fn luminance(c: RGBColor) -> f64 {
        luminance_of(f64::from(c.0), f64::from(c.1), f64::from(c.2))
    }

    #[test]
    fn viridis_lightness_increases_monotonically() {
        // The defining property of viridis: lightness rises with the level, so the order of
        // levels survives grey-scale printing. Checked on 1024 steps of the interpolation
        // before the 8-bit rounding (which may merge neighbours, never reorder levels by
        // more than half a step of one channel).
        let mut prev = -1.0;
        for k in 0..=1024 {
            let (r, g, b) = viridis_exact(f64::from(k) / 1024.0);
            let l = luminance_of(r, g, b);
            assert!(l > prev, "luminance falls at step {k}: {l} after {prev}");
            prev = l;
        }
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(7.0), viridis(1.0));
        assert_eq!(viridis(0.5), RGBColor(0x21, 0x90, 0x8c));
    }

    #[test]
    fn tints_go_towards_white() {
        assert_eq!(tint(RGBColor(0, 100, 255), 0.0), RGBColor(0, 100, 255));
        assert_eq!(tint(RGBColor(0, 100, 255), 1.0), RGBColor(255, 255, 255));
        assert_eq!(tint(RGBColor(0, 100, 255), 0.5), RGBColor(128, 178, 255));
    }

    #[test]
    fn first_two_curve_colours_differ_in_lightness() {
        // Blue and vermillion also differ in luminance (0.15 vs 0.24), so they stay apart
        // for achromatic vision; the palette cycles after eight.
        let (a, b) = (luminance(series_colour(0)), luminance(series_colour(1)));
        assert!((a - b).abs() > 0.05, "{a} {b}");
        assert_eq!(series_colour(8), series_colour(0));
    }
}
