//! Which of the frequency-domain model's possible squeal frequencies grow in the time domain.
//!
//! Two measures per open-loop crossing (`squeal_loop::analyse`), both between the start
//! (the first 20 ms, [`crate::stepper::INITIAL_WINDOW_S`]) and the analysis window at the
//! end:
//!
//! - **band**: the mean square of the axial plus radial wheel velocity at point 0 in the
//!   band `f (1 ± relative_band)` (at least ±2 bins of each window);
//! - **mode**: the mean-square modal velocity of the wheel mode the frequency-domain analysis
//!   names behind the crossing (`UnstableFrequency::mode`; both members of a degenerate
//!   pair together) in the band from the lower of its natural and crossing frequencies to
//!   the higher, widened by `relative_band`. This one follows the instability when the
//!   nonlinear limit cycle settles at another frequency than the crossing (a crossing at
//!   1488 Hz of the 1420 Hz mode, squealing at 1422 Hz); the band keeps out the mode's
//!   forced, off-resonance response to another tone.
//!
//! A measure counts when it rose by more than `threshold_db` and ends within `floor_db` of
//! the strongest (band: of the total vibration; mode: of the strongest mode); a crossing
//! "grew" when either counts. The perturbation excites every mode, so the initial window
//! holds each tone's starting level (a short window, so that a fast instability has not
//! grown much yet: at most σ × 20 ms, 17 dB at σ = 100 1/s); a predicted instability that the
//! nonlinear system does not sustain (e.g. suppressed by a stronger tone that saturated the
//! contact) shows as no growth or a decay; a band that only rises with the spectral leakage
//! or the harmonics of another tone stays below the floor. Mean squares are per unit time,
//! so windows of different lengths compare.

use crate::simulation::Simulation;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_loop::UnstableFrequency;

/// Knobs of the growth test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrowthParams {
    /// Half-width of the band around each crossing, relative (default 0.03).
    pub relative_band: f64,
    /// A crossing grew when its band level rose by more than this, dB (default 20)...
    pub threshold_db: f64,
    /// ... and ends above this level relative to the total vibration (band measure) or to
    /// the strongest mode (mode measure), dB (default −30: the skirts of a strong
    /// limit-cycle tone reach −37 dB some 5 % away from it).
    pub floor_db: f64,
}

impl Default for GrowthParams {
    fn default() -> Self {
        Self {
            relative_band: 0.03,
            threshold_db: 20.0,
            floor_db: -30.0,
        }
    }
}

/// What became of one predicted squeal frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CrossingGrowth {
    /// The crossing's frequency, Hz.
    pub frequency_hz: f64,
    /// Its Re λ.
    pub re_lambda: f64,
    /// RMS velocity in the band over the first window, m/s.
    pub initial_rms_m_s: f64,
    /// RMS velocity in the band over the last window, m/s.
    pub final_rms_m_s: f64,
    /// Level change, dB.
    pub growth_db: f64,
    /// Final band level relative to the total final vibration, dB.
    pub relative_db: f64,
    /// The wheel mode behind the crossing (index in the wheel model), if named.
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub mode_index: Option<usize>,
    /// Its natural frequency, Hz.
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub mode_hz: Option<f64>,
    /// Change of its modal velocity level (both members of a pair), dB.
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub mode_growth_db: Option<f64>,
    /// Its final modal velocity level relative to the strongest mode's, dB.
    #[serde(deserialize_with = "squeal_loop::nullable")]
    pub mode_relative_db: Option<f64>,
    /// Whether it grew by more than the threshold.
    pub grew: bool,
}

impl Simulation {
    /// The growth of each crossing between the first and the last window.
    pub fn crossing_growth(
        &self,
        crossings: &[UnstableFrequency],
        params: &GrowthParams,
    ) -> Vec<CrossingGrowth> {
        let (w0, w1) = self.analysis_window();
        let (a0, r0) = self.spectra(0.0, self.initial_window_s.min(w1 - w0));
        let (a1, r1) = self.spectra(w0, w1);
        let total =
            (a1.mean_square.iter().sum::<f64>() + r1.mean_square.iter().sum::<f64>()).sqrt();
        // Mean-square modal velocity of a mode in a band over a window.
        let modal_ms = |w: &crate::ModalWindow, m: usize, lo: f64, hi: f64| {
            crate::Spectrum::of(&w.velocity[m], w.time_step_s).band_mean_square(lo, hi)
        };
        let strongest = self
            .modal_window
            .velocity
            .iter()
            .map(|v| v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64)
            .fold(0.0, f64::max);
        // The members of a mode's degenerate pair (itself included).
        let pair = |m: usize| -> Vec<usize> {
            let f = self.modes[m].frequency_hz;
            (0..self.modes.len())
                .filter(|&o| {
                    (self.modes[o].frequency_hz - f).abs()
                        <= wheel_modal::DEGENERATE_RELATIVE_TOLERANCE * f
                        && self.modes[o].nodal_diameters == self.modes[m].nodal_diameters
                })
                .collect()
        };
        let db = |x: f64, r: f64| 10.0 * (x.max(1e-300) / r.max(1e-300)).log10();
        crossings
            .iter()
            .map(|c| {
                let band = |a: &crate::Spectrum, r: &crate::Spectrum| {
                    let half = (params.relative_band * c.frequency_hz).max(2.0 * a.bin_hz);
                    (a.band_mean_square(c.frequency_hz - half, c.frequency_hz + half)
                        + r.band_mean_square(c.frequency_hz - half, c.frequency_hz + half))
                    .sqrt()
                };
                let (i, f) = (band(&a0, &r0), band(&a1, &r1));
                let growth_db = db(f * f, i * i);
                let relative_db = db(f * f, total * total);
                let band_grew = growth_db > params.threshold_db && relative_db > params.floor_db;
                let mode = c.mode.filter(|m| m.index < self.modes.len()).map(|m| {
                    let members = pair(m.index);
                    let fm = self.modes[m.index].frequency_hz;
                    let lo = fm.min(c.frequency_hz) * (1.0 - params.relative_band);
                    let hi = fm.max(c.frequency_hz) * (1.0 + params.relative_band);
                    let in_band = |w: &crate::ModalWindow| -> f64 {
                        members.iter().map(|&o| modal_ms(w, o, lo, hi)).sum()
                    };
                    let (ini, fin) = (
                        in_band(&self.initial_modal_window),
                        in_band(&self.modal_window),
                    );
                    (m.index, db(fin, ini), db(fin, strongest))
                });
                let mode_grew =
                    mode.is_some_and(|(_, g, r)| g > params.threshold_db && r > params.floor_db);
                CrossingGrowth {
                    frequency_hz: c.frequency_hz,
                    re_lambda: c.re_lambda,
                    initial_rms_m_s: i,
                    final_rms_m_s: f,
                    growth_db,
                    relative_db,
                    mode_index: mode.map(|m| m.0),
                    mode_hz: mode.map(|m| self.modes[m.0].frequency_hz),
                    mode_growth_db: mode.map(|m| m.1),
                    mode_relative_db: mode.map(|m| m.2),
                    grew: band_grew || mode_grew,
                }
            })
            .collect()
    }
}
