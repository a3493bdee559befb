//! The frequency grid on which mobilities and figures are evaluated against frequency.
//!
//! A logarithmic grid gives every decade the same number of points, which a log frequency
//! axis shows evenly; but a lightly damped wheel mode (zeta ~ 1e-4) is narrower than the
//! spacing of any affordable grid and would be missed or cut. Each mode inside the band
//! therefore adds its natural frequency and its half-power points `f (1 +- zeta)`, where the
//! magnitude of a lightly damped single-degree-of-freedom mobility is about `1/sqrt(2)` of
//! its peak (half-power bandwidth `2 zeta f`; e.g. Ewins, *Modal Testing*, 2nd ed., 2000,
//! ch. 2), so every resonance is drawn with its peak and its width.

use wheel_modal::Mode;

/// `points` (at least 2) frequencies spaced logarithmically from `lo_hz` to `hi_hz`, plus
/// `f (1 - zeta)`, `f` and `f (1 + zeta)` of every mode in `modes` that fall strictly inside
/// the band; sorted, with coincident values (relative 1e-9) kept once. Hz.
pub fn frequency_grid(lo_hz: f64, hi_hz: f64, points: usize, modes: &[Mode]) -> Vec<f64> {
    let (lo, hi, points) = (lo_hz, hi_hz, points.max(2));
    let mut g: Vec<f64> = (0..points)
        .map(|i| lo * (hi / lo).powf(i as f64 / (points - 1) as f64))
        .collect();
    for m in modes {
        for k in [-1.0, 0.0, 1.0] {
            let f = m.frequency_hz * (1.0 + k * m.damping_ratio);
            if f > lo && f < hi {
                g.push(f);
            }
        }
    }
    g.sort_by(f64::total_cmp);
    g.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * *b);
    g
}

#[cfg(test)]
mod tests {
    use super::*;
    use wheel_modal::Family;

    fn mode(frequency_hz: f64, damping_ratio: f64) -> Mode {
        Mode {
            frequency_hz,
            damping_ratio,
            family: Family::Axial,
            nodal_diameters: 2,
            member: None,
            shape: [0.0; 6],
        }
    }

    #[test]
    fn log_spacing_plus_each_modes_half_power_band() {
        // 100 Hz to 10 kHz in 5 points: one every half decade.
        let bare = frequency_grid(100.0, 10_000.0, 5, &[]);
        let decades = [
            100.0,
            316.227_766_016_838,
            1000.0,
            3_162.277_660_168_38,
            10_000.0,
        ];
        assert_eq!(bare.len(), 5);
        for (g, want) in bare.iter().zip(decades) {
            assert!((g / want - 1.0).abs() < 1e-12, "{g} vs {want}");
        }
        // A 1420 Hz mode with zeta = 1e-3 adds 1418.58, 1420 and 1421.42 Hz; a mode above
        // the band adds nothing; a mode at a grid point (1000 Hz, zeta = 0) adds nothing new.
        let g = frequency_grid(
            100.0,
            10_000.0,
            5,
            &[mode(1420.0, 1e-3), mode(20_000.0, 1e-3), mode(1000.0, 0.0)],
        );
        assert_eq!(g.len(), 8, "{g:?}");
        for want in [1418.58, 1420.0, 1421.42] {
            assert!(g.iter().any(|f| (f - want).abs() < 1e-9), "{want} in {g:?}");
        }
        assert!(g.windows(2).all(|w| w[0] < w[1]), "sorted, no repeats");
        // Fewer than two points still spans the band.
        let two = frequency_grid(100.0, 10_000.0, 0, &[]);
        assert_eq!(two.len(), 2);
        assert!((two[1] / 10_000.0 - 1.0).abs() < 1e-12);
    }
}
