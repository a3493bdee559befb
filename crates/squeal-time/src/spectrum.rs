//! Spectra and spectrograms of the simulated wheel vibration (the paper's Fig. 2), the
//! dominant tone and its limit-cycle amplitude.
//!
//! # Definitions
//! A segment of N samples x_n (spacing Δt) is weighted by the Hann window w_n and
//! transformed; its one-sided mean-square spectrum is
//! `ms_k = c_k |X_k|² / (N Σ w²)`, `c_k = 2` (1 for k = 0 and N/2), so that Σ_k ms_k is the
//! window-weighted mean square of x (Parseval) and the mean square of a tone is the sum
//! over its main lobe (±2.5 bins of 1/(NΔt)). Segments are zero-padded to a power of two
//! (denser lines, same bins). Levels are `10 lg(ms / v_ref²)` with v_ref = 1e-9 m/s
//! (ISO 1683:2015, velocity). The dominant tone is the largest line of the summed axial
//! (uy) and radial (uz) point-0 spectra over the analysis window; its frequency is refined
//! by a parabola through ln ms at the three lines around the peak (bias below 0.05 of a line
//! for the Hann window), its RMS amplitude is the square root of the main-lobe sum.

use crate::fft::{RealFft, next_power_of_two};
use crate::simulation::Simulation;
use num_complex::Complex64;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::f64::consts::PI;

/// Reference velocity of velocity levels, m/s (ISO 1683:2015).
pub const VELOCITY_REFERENCE_M_S: f64 = 1e-9;

/// A one-sided mean-square spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// Line frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Mean square per line (unit² of the signal).
    pub mean_square: Vec<f64>,
    /// Width of one analysis bin, 1/(N Δt) with N the number of data samples (the lines
    /// are closer when the segment is zero-padded to a power of two), Hz.
    pub bin_hz: f64,
}

impl Spectrum {
    /// Hann-windowed spectrum of `x` sampled every `dt` s, zero-padded to a power of two.
    /// The window and the FFT's twiddle factors of each data length are computed once per
    /// thread (`Plan`): the many modal spectra of one simulation share them.
    pub fn of(x: &[f64], dt: f64) -> Self {
        Self {
            frequency_hz: line_frequencies(x.len(), dt),
            mean_square: mean_square_lines(x),
            bin_hz: 1.0 / (x.len().max(1) as f64 * dt),
        }
    }

    /// Line spacing, Hz.
    pub fn resolution_hz(&self) -> f64 {
        self.frequency_hz.get(1).copied().unwrap_or(0.0)
    }

    /// Mean square in `[f_lo, f_hi]` Hz.
    pub fn band_mean_square(&self, f_lo: f64, f_hi: f64) -> f64 {
        self.frequency_hz
            .iter()
            .zip(&self.mean_square)
            .filter(|(f, _)| **f >= f_lo && **f <= f_hi)
            .map(|(_, m)| m)
            .sum()
    }

    /// The largest line in `[f_lo, f_hi]`: refined frequency (Hz) and the main-lobe mean
    /// square (lines within 2.5 bins of it).
    pub fn peak(&self, f_lo: f64, f_hi: f64) -> Option<(f64, f64)> {
        let n = self.mean_square.len();
        let k = (1..n.saturating_sub(1))
            .filter(|&k| self.frequency_hz[k] >= f_lo && self.frequency_hz[k] <= f_hi)
            .max_by(|&a, &b| self.mean_square[a].total_cmp(&self.mean_square[b]))?;
        let (a, b, c) = (
            self.mean_square[k - 1].max(1e-300).ln(),
            self.mean_square[k].max(1e-300).ln(),
            self.mean_square[k + 1].max(1e-300).ln(),
        );
        let den = a - 2.0 * b + c;
        let d = if den < 0.0 {
            (0.5 * (a - c) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        let f = self.frequency_hz[k] + d * self.resolution_hz();
        let half = 2.5 * self.bin_hz;
        Some((f, self.band_mean_square(f - half, f + half)))
    }
}

/// The line frequencies of [`Spectrum::of`] for `len` samples every `dt` s, Hz.
pub(crate) fn line_frequencies(len: usize, dt: f64) -> Vec<f64> {
    let n = padded_len(len);
    (0..=n / 2).map(|k| k as f64 / (n as f64 * dt)).collect()
}

/// The mean square per line of [`Spectrum::of`] of `x`: the window applied as the signal
/// is packed for the FFT, each line squared as it is separated, into one vector.
pub(crate) fn mean_square_lines(x: &[f64]) -> Vec<f64> {
    Plan::with(x.len(), |p| {
        let n = p.fft.size();
        let norm = n as f64 * p.sum_w2;
        let mut mean_square = Vec::with_capacity(n / 2 + 1);
        let window = &p.window;
        let sample = |i: usize| if i < x.len() { x[i] * window[i] } else { 0.0 };
        p.fft.lines_of(sample, &mut p.scratch, |k, line| {
            let c = if k == 0 || k == n / 2 { 1.0 } else { 2.0 };
            mean_square.push(c * line.norm_sqr() / norm);
        });
        mean_square
    })
}

/// The FFT length of [`Spectrum::of`] for `len` samples: zero-padded to a power of two, at
/// least 2 (the real transform's least).
fn padded_len(len: usize) -> usize {
    next_power_of_two(len.max(2))
}

fn hann(i: usize, len: usize) -> f64 {
    if len < 2 {
        return 1.0;
    }
    0.5 * (1.0 - (2.0 * PI * i as f64 / (len - 1) as f64).cos())
}

/// The Hann window of one data length, its Σw², the real-input FFT of the padded length
/// and its scratch (half the padded length, reused by every transform on the thread).
struct Plan {
    len: usize,
    window: Vec<f64>,
    sum_w2: f64,
    fft: RealFft,
    scratch: Vec<Complex64>,
}

/// Plans kept per thread (the data lengths of one simulation: the analysis window, the
/// initial window, the spectrogram segment).
const PLANS_KEPT: usize = 4;

thread_local! {
    static PLANS: RefCell<Vec<Plan>> = const { RefCell::new(Vec::new()) };
}

impl Plan {
    fn new(len: usize) -> Self {
        let fft_len = padded_len(len);
        let window: Vec<f64> = (0..len).map(|i| hann(i, len)).collect();
        let sum_w2 = window.iter().fold(0.0, |s, w| s + w * w);
        Self {
            len,
            window,
            sum_w2,
            fft: RealFft::new(fft_len),
            scratch: vec![Complex64::new(0.0, 0.0); fft_len / 2],
        }
    }

    /// `f` on this thread's plan for data length `len` (made on first use; the oldest of
    /// [`PLANS_KEPT`] dropped).
    fn with<R>(len: usize, f: impl FnOnce(&mut Plan) -> R) -> R {
        PLANS.with(|plans| {
            let mut plans = plans.borrow_mut();
            let i = match plans.iter().position(|p| p.len == len) {
                Some(i) => i,
                None => {
                    if plans.len() == PLANS_KEPT {
                        plans.remove(0);
                    }
                    plans.push(Plan::new(len));
                    plans.len() - 1
                }
            };
            f(&mut plans[i])
        })
    }
}

/// Spectrogram knobs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrogramParams {
    /// Segment length, s (rounded to a power of two of samples; default 0.02 s).
    pub segment_s: f64,
    /// Overlap of consecutive segments, fraction (default 0.5).
    pub overlap: f64,
    /// Highest frequency kept, Hz (default 6000).
    pub max_frequency_hz: f64,
}

impl Default for SpectrogramParams {
    fn default() -> Self {
        Self {
            segment_s: 0.02,
            overlap: 0.5,
            max_frequency_hz: 6000.0,
        }
    }
}

/// Axial and radial velocity levels at point 0 over time (the paper's Fig. 2).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrogram {
    /// Segment centres, s.
    pub time_s: Vec<f64>,
    /// Line frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// `axial_db[segment][line]`: axial (uy) velocity level, dB re 1e-9 m/s.
    pub axial_db: Vec<Vec<f64>>,
    /// Radial (uz) velocity level, dB re 1e-9 m/s.
    pub radial_db: Vec<Vec<f64>>,
}

fn level(ms: f64) -> f64 {
    10.0 * (ms.max(1e-300) / (VELOCITY_REFERENCE_M_S * VELOCITY_REFERENCE_M_S)).log10()
}

/// The dominant tone of the analysis window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Tone {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// RMS axial (uy) velocity at point 0 in the tone, m/s.
    pub axial_rms_m_s: f64,
    /// RMS radial (uz) velocity at point 0 in the tone, m/s.
    pub radial_rms_m_s: f64,
    /// Overall RMS of the axial and radial velocity (all frequencies), m/s.
    pub overall_rms_m_s: f64,
    /// Rate of change of the RMS between the two halves of the window, 1/s.
    pub growth_rate_per_s: f64,
    /// Whether the vibration is steady at the end (a limit cycle): its RMS envelope changed
    /// by less than [`STEADY_ENVELOPE`] between the two halves of the window
    /// (`state` = `limit_cycle`).
    pub limit_cycle: bool,
    /// What the envelope does over the window.
    pub state: ToneState,
}

/// Relative change of the RMS envelope between the two halves of the analysis window
/// below which the vibration is steady (a limit cycle); 5 %.
pub const STEADY_ENVELOPE: f64 = 0.05;

/// What the vibration's envelope does over the analysis window: steady, growing or
/// decaying, from the RMS of the window's two halves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ToneState {
    /// Steady to within [`STEADY_ENVELOPE`]: a limit cycle.
    LimitCycle,
    /// The envelope still rises.
    Growing,
    /// The envelope falls.
    Decaying,
}

impl std::fmt::Display for ToneState {
    /// The JSON name: `limit_cycle`, `growing`, `decaying`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ToneState::LimitCycle => "limit_cycle",
            ToneState::Growing => "growing",
            ToneState::Decaying => "decaying",
        })
    }
}

impl ToneState {
    /// The state of an envelope of RMS `first` over the first half of the window and
    /// `second` over the second (a zero envelope is steady, one rising from zero grows).
    pub fn of(first: f64, second: f64) -> Self {
        if first <= 0.0 {
            return if second > 0.0 {
                ToneState::Growing
            } else {
                ToneState::LimitCycle
            };
        }
        let change = second / first - 1.0;
        if change.abs() < STEADY_ENVELOPE {
            ToneState::LimitCycle
        } else if change > 0.0 {
            ToneState::Growing
        } else {
            ToneState::Decaying
        }
    }
}

impl Simulation {
    fn point0_series(&self, dof: usize, t0: f64, t1: f64) -> Vec<f64> {
        self.samples
            .iter()
            .filter(|s| s.time_s >= t0 - 1e-12 && s.time_s <= t1 + 1e-12)
            .map(|s| s.point0_velocity[dof])
            .collect()
    }

    /// End time, s.
    pub fn end_time_s(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.time_s)
    }

    /// The analysis window `[start, end]`, s.
    pub fn analysis_window(&self) -> (f64, f64) {
        (self.modal_window.start_time_s, self.end_time_s())
    }

    /// Spectra of the axial (uy) and radial (uz) velocity at point 0 over `[t0, t1]`.
    pub fn spectra(&self, t0: f64, t1: f64) -> (Spectrum, Spectrum) {
        let dt = self.sample_interval_s();
        (
            Spectrum::of(&self.point0_series(1, t0, t1), dt),
            Spectrum::of(&self.point0_series(2, t0, t1), dt),
        )
    }

    /// The spectrogram of the axial and radial velocity at point 0.
    pub fn spectrogram(&self, params: &SpectrogramParams) -> Spectrogram {
        let dt = self.sample_interval_s();
        let seg = next_power_of_two(((params.segment_s / dt).round() as usize).max(8));
        let hop = ((seg as f64 * (1.0 - params.overlap.clamp(0.0, 0.95))).round() as usize).max(1);
        let ax: Vec<f64> = self.samples.iter().map(|s| s.point0_velocity[1]).collect();
        let ra: Vec<f64> = self.samples.iter().map(|s| s.point0_velocity[2]).collect();
        let mut out = Spectrogram {
            time_s: Vec::new(),
            frequency_hz: Vec::new(),
            axial_db: Vec::new(),
            radial_db: Vec::new(),
        };
        let mut start = 0;
        while start + seg <= ax.len() {
            let a = Spectrum::of(&ax[start..start + seg], dt);
            let r = Spectrum::of(&ra[start..start + seg], dt);
            let keep = a
                .frequency_hz
                .iter()
                .take_while(|f| **f <= params.max_frequency_hz)
                .count();
            if out.frequency_hz.is_empty() {
                out.frequency_hz = a.frequency_hz[..keep].to_vec();
            }
            out.time_s
                .push(self.samples[start].time_s + 0.5 * seg as f64 * dt);
            out.axial_db
                .push(a.mean_square[..keep].iter().map(|m| level(*m)).collect());
            out.radial_db
                .push(r.mean_square[..keep].iter().map(|m| level(*m)).collect());
            start += hop;
        }
        out
    }

    /// The dominant tone of the analysis window between `f_lo` and `f_hi` Hz.
    pub fn dominant_tone(&self, f_lo: f64, f_hi: f64) -> Option<Tone> {
        let (t0, t1) = self.analysis_window();
        let (a, r) = self.spectra(t0, t1);
        let sum = Spectrum {
            frequency_hz: a.frequency_hz.clone(),
            mean_square: a
                .mean_square
                .iter()
                .zip(&r.mean_square)
                .map(|(x, y)| x + y)
                .collect(),
            bin_hz: a.bin_hz,
        };
        let (f, _) = sum.peak(f_lo, f_hi)?;
        let lobe = |s: &Spectrum| {
            let d = 2.5 * s.bin_hz;
            s.band_mean_square(f - d, f + d).sqrt()
        };
        let overall =
            (a.mean_square.iter().sum::<f64>() + r.mean_square.iter().sum::<f64>()).sqrt();
        let mid = 0.5 * (t0 + t1);
        let rms = |x0: f64, x1: f64| {
            let ax = self.point0_series(1, x0, x1);
            let ra = self.point0_series(2, x0, x1);
            let n = ax.len().max(1) as f64;
            ((ax.iter().map(|v| v * v).sum::<f64>() + ra.iter().map(|v| v * v).sum::<f64>()) / n)
                .sqrt()
        };
        let (r1, r2) = (rms(t0, mid), rms(mid, t1));
        let state = ToneState::of(r1, r2);
        let growth = if r1 > 0.0 && r2 > 0.0 {
            (r2 / r1).ln() / (0.5 * (t1 - t0))
        } else {
            0.0
        };
        Some(Tone {
            frequency_hz: f,
            axial_rms_m_s: lobe(&a),
            radial_rms_m_s: lobe(&r),
            overall_rms_m_s: overall,
            growth_rate_per_s: growth,
            limit_cycle: state == ToneState::LimitCycle,
            state,
        })
    }
}

/// Writes a spectrum pair as CSV: `frequency_hz,axial_ms,radial_ms,axial_db,radial_db`
/// (mean squares in (m/s)², levels re 1e-9 m/s).
pub fn write_spectra_csv(
    w: &mut impl std::io::Write,
    axial: &Spectrum,
    radial: &Spectrum,
    max_frequency_hz: f64,
) -> std::io::Result<()> {
    writeln!(
        w,
        "frequency_hz,axial_ms_m2_s2,radial_ms_m2_s2,axial_db,radial_db"
    )?;
    for (k, f) in axial.frequency_hz.iter().enumerate() {
        if *f > max_frequency_hz {
            break;
        }
        let (a, r) = (axial.mean_square[k], radial.mean_square[k]);
        writeln!(w, "{f},{a:e},{r:e},{:.3},{:.3}", level(a), level(r))?;
    }
    Ok(())
}

impl Spectrogram {
    /// Writes the spectrogram in long form: `time_s,frequency_hz,axial_db,radial_db`.
    pub fn write_csv(&self, w: &mut impl std::io::Write) -> std::io::Result<()> {
        writeln!(w, "time_s,frequency_hz,axial_db,radial_db")?;
        for (s, t) in self.time_s.iter().enumerate() {
            for (k, f) in self.frequency_hz.iter().enumerate() {
                writeln!(
                    w,
                    "{t:.6},{f:.3},{:.2},{:.2}",
                    self.axial_db[s][k], self.radial_db[s][k]
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::{ModalWindow, Sample};

    /// A simulation of 0.5 s recording only the axial point-0 velocity `x(t)`, sampled
    /// every 1e-5 s, with the analysis window over the last 0.1 s.
    fn recorded(x: impl Fn(f64) -> f64) -> Simulation {
        let dt = 1e-5;
        let samples = (0..=50_000)
            .map(|k| {
                let t = k as f64 * dt;
                let mut s = Sample {
                    time_s: t,
                    ..Sample::default()
                };
                s.point0_velocity[1] = x(t);
                s
            })
            .collect();
        Simulation {
            time_step_s: dt,
            record_every: 1,
            contacts: Vec::new(),
            samples,
            modes: Vec::new(),
            modal_window: ModalWindow {
                start_time_s: 0.4,
                time_step_s: dt,
                velocity: Vec::new(),
            },
            initial_window_s: 0.02,
            initial_modal_window: ModalWindow::default(),
            solver: Default::default(),
            rail: None,
        }
    }

    #[test]
    fn envelope_steadiness_decides_the_state() {
        // Saturated within 20 ms (from 1e-4 to 0.1 m/s at 500 1/s, then flat): a limit
        // cycle although it is not 20 dB above the first 20 ms.
        let tone = |a: &dyn Fn(f64) -> f64, t: f64| a(t) * (2.0 * PI * 1420.0 * t).sin();
        let saturated = |t: f64| 0.1 * (1e-3 * (500.0 * t).exp()).min(1.0);
        let sim = recorded(|t| tone(&saturated, t));
        let t = sim.dominant_tone(100.0, 5000.0).unwrap();
        assert_eq!(t.state, ToneState::LimitCycle);
        assert!(t.limit_cycle);
        // Decaying at 10 1/s: the halves differ by e^{-0.5}, −39 %.
        let sim = recorded(|t| tone(&|t| 0.1 * (-10.0 * t).exp(), t));
        let t = sim.dominant_tone(100.0, 5000.0).unwrap();
        assert_eq!(t.state, ToneState::Decaying);
        assert!(!t.limit_cycle && (t.growth_rate_per_s + 10.0).abs() < 0.1);
        // Growing at 10 1/s.
        let sim = recorded(|t| tone(&|t| 1e-3 * (10.0 * t).exp(), t));
        assert_eq!(
            sim.dominant_tone(100.0, 5000.0).unwrap().state,
            ToneState::Growing
        );
    }

    #[test]
    fn tone_amplitude_and_frequency_are_recovered() {
        // A tone of RMS 0.01 between lines, plus a small second tone: main-lobe sum within
        // 1 % (Hann sidelobes, −31 dB, leak < 0.1 %; the ±2-line lobe holds > 99.5 %), the
        // parabolic frequency within 0.1 of a line.
        let dt = 1e-5;
        let n = 10_000;
        let f = 1537.3;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                0.01 * 2f64.sqrt() * (2.0 * PI * f * t).sin() + 1e-4 * (2.0 * PI * 3100.0 * t).sin()
            })
            .collect();
        let s = Spectrum::of(&x, dt);
        let (fp, ms) = s.peak(100.0, 5000.0).unwrap();
        assert!((fp - f).abs() < 0.1 * s.resolution_hz(), "{fp} vs {f}");
        assert!((ms.sqrt() / 0.01 - 1.0).abs() < 0.01, "rms {}", ms.sqrt());
        // Parseval: total mean square equals the windowed signal's.
        let total: f64 = s.mean_square.iter().sum();
        let expect = 0.01f64.powi(2) + 0.5e-8;
        assert!((total / expect - 1.0).abs() < 0.01, "{total} vs {expect}");
    }
}
