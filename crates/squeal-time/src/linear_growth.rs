//! The growth rate and frequency of each growing tone in the linear phase, fitted from the
//! recorded wheel velocities of the initial window (the first 20 ms,
//! [`crate::stepper::INITIAL_WINDOW_S`], where the perturbation is still small and the
//! contact acts through its linearisation).
//!
//! # Method: the matrix pencil (Hua & Sarkar 1990)
//! Y. Hua, T. K. Sarkar, "Matrix pencil method for estimating parameters of exponentially
//! damped/undamped sinusoids in noise", IEEE Trans. ASSP 38(5), 814–824 (1990); the
//! SVD-truncated form of T. K. Sarkar, O. Pereira, IEEE Antennas Propag. Mag. 37(1), 48–55
//! (1995). Samples `x_k = Σ_i c_i z_i^k` (k = 0 … N−1, `z_i = exp(s_i Δt)`) fill the
//! Hankel matrix `Y[k][j] = x_{k+j}` of L + 1 columns (pencil parameter L = N/3); its right
//! singular vectors of the M singular values above `RANK_TOLERANCE` of the largest, V, span
//! the Vandermonde rows `(1, z_i, …, z_i^L)`, so the eigenvalues of `V₁⁺V₂` (V without its
//! last, first row) are the z_i. The amplitudes c_i follow by least squares (real, over the
//! conjugate pairs); the pole `s_i = ln z_i / Δt` gives the growth rate Re s (1/s) and the frequency Im s / 2π (Hz).
//!
//! # Assumptions
//! The wheel's vibration is the sum of its modal velocities, and in the linear phase each
//! modal velocity is a sum of the closed-loop poles' free responses (exact for the
//! linearised law). Each mode's own record is fitted (a few poles dominate it: its own
//! closed-loop pole and the coupled ones); the strongest pole at the end of the window is
//! that mode's tone. The tones that grow (Re s > 0) in the band are kept, one per
//! frequency (within [`SAME_TONE`], the strongest). The records are decimated to a sampling
//! rate of at least 2.5 times the highest mode frequency (and the band's top), so that the
//! wheel's poles are not aliased.

use crate::simulation::{ModalWindow, Simulation};
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::solvers::SolveLstsq;
use faer::linalg::svd::{self, ComputeSvdVectors};
use faer::{Mat, Par};
use num_complex::Complex64 as C;
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use wheel_modal::Mode;

/// Singular values kept in the pencil, relative to the largest.
pub const RANK_TOLERANCE: f64 = 1e-6;

/// Most poles fitted per record.
pub const MAX_POLES: usize = 24;

/// Relative frequency distance within which two fitted tones are one.
pub const SAME_TONE: f64 = 0.005;

/// One exponential of a matrix-pencil fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FittedPole {
    /// s = σ + iω, 1/s (both members of a conjugate pair are returned).
    pub s: C,
    /// Complex amplitude at the first sample.
    pub amplitude: C,
}

/// The matrix-pencil fit of `x` sampled every `dt` s: at most `max_poles` exponentials
/// (fewer when the singular values fall below [`RANK_TOLERANCE`]); empty for fewer than 6
/// samples or a zero record.
pub fn matrix_pencil(x: &[f64], dt: f64, max_poles: usize) -> Vec<FittedPole> {
    let Some(z) = pencil_roots(x, max_poles) else {
        return Vec::new();
    };
    let c = amplitudes(x, &z);
    z.iter()
        .zip(c)
        .filter(|(z, _)| z.norm() > 0.0)
        .map(|(z, amplitude)| FittedPole {
            s: z.ln() / dt,
            amplitude,
        })
        .collect()
}

/// The z_i of [`matrix_pencil`]: the eigenvalues of `V₁⁺V₂` over the right singular vectors
/// of the Hankel matrix of `x` kept by [`RANK_TOLERANCE`] (at most `max_poles`); none for
/// fewer than 6 samples or a zero record.
fn pencil_roots(x: &[f64], max_poles: usize) -> Option<Vec<C>> {
    let n = x.len();
    let l = n / 3;
    if n < 6 || x.iter().all(|v| *v == 0.0) {
        return None;
    }
    let y = Mat::<f64>::from_fn(n - l, l + 1, |k, j| x[k + j]);
    let (sv, v) = right_singular(&y)?;
    let smax = sv[0];
    let m = (0..sv.len())
        .take_while(|&i| sv[i] > RANK_TOLERANCE * smax)
        .count()
        .min(max_poles)
        .min(l);
    let v1 = Mat::<f64>::from_fn(l, m, |i, j| v[(i, j)]);
    let v2 = Mat::<f64>::from_fn(l, m, |i, j| v[(i + 1, j)]);
    v1.qr().solve_lstsq(&v2).eigenvalues().ok()
}

/// The amplitudes `c_i` of `x_k = Σ c_i z_i^k` by least squares, in real arithmetic: `x` is
/// real and the eigenvalues of the real `V₁⁺V₂` come in exact conjugate pairs, whose
/// amplitudes are then conjugate (the complex least squares is unchanged by conjugating
/// it), so a pair `c z^k + c̄ z̄^k = a Re z^k + b Im z^k` is two real columns with
/// `c = (a − ib)/2`, a real pole one. The same minimiser as the complex Vandermonde's, to
/// round-off, at a quarter of its arithmetic. A complex `z` without its conjugate in `z`
/// (not seen; faer's real Schur form gives the pairs exactly) is fitted the same way.
fn amplitudes(x: &[f64], z: &[C]) -> Vec<C> {
    let n = x.len();
    let partner = |i: usize| (z[i].im < 0.0).then(|| z.iter().position(|w| *w == z[i].conj()))?;
    let kept: Vec<usize> = (0..z.len()).filter(|&i| partner(i).is_none()).collect();
    let width = |i: usize| if z[i].im == 0.0 { 1 } else { 2 };
    let mut columns = Mat::<f64>::zeros(n, kept.iter().map(|&i| width(i)).sum());
    let mut col = 0;
    for &i in &kept {
        // z^k by recurrence: each power one complex product from the last.
        let mut power = C::new(1.0, 0.0);
        for k in 0..n {
            columns[(k, col)] = power.re;
            if width(i) == 2 {
                columns[(k, col + 1)] = power.im;
            }
            power *= z[i];
        }
        col += width(i);
    }
    let rhs = Mat::<f64>::from_fn(n, 1, |k, _| x[k]);
    let solution = columns.qr().solve_lstsq(&rhs);
    let mut c = vec![C::new(0.0, 0.0); z.len()];
    col = 0;
    for &i in &kept {
        c[i] = if width(i) == 1 {
            C::new(solution[(col, 0)], 0.0)
        } else {
            C::new(solution[(col, 0)], -solution[(col + 1, 0)]) / 2.0
        };
        col += width(i);
    }
    for i in 0..z.len() {
        if let Some(j) = partner(i) {
            c[i] = c[j].conj();
        }
    }
    c
}

/// The singular values (falling) and right singular vectors of `y` (rows ≥ columns), without
/// the left vectors the pencil does not use (faer's thin SVD computes them too).
fn right_singular(y: &Mat<f64>) -> Option<(Vec<f64>, Mat<f64>)> {
    let (rows, cols) = y.shape();
    let size = rows.min(cols);
    let mut s = Diag::<f64>::zeros(size);
    let mut v = Mat::<f64>::zeros(cols, size);
    let scratch = svd::svd_scratch::<f64>(
        rows,
        cols,
        ComputeSvdVectors::No,
        ComputeSvdVectors::Thin,
        Par::Seq,
        Default::default(),
    );
    svd::svd(
        y.as_ref(),
        s.as_mut(),
        None,
        Some(v.as_mut()),
        Par::Seq,
        MemStack::new(&mut MemBuffer::new(scratch)),
        Default::default(),
    )
    .ok()?;
    Some(((0..size).map(|i| s[i]).collect(), v))
}

/// A tone growing in the linear phase.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct LinearTone {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Growth rate (Re s of the fitted pole), 1/s.
    pub growth_rate_per_s: f64,
    /// The wheel mode whose record holds it most strongly (index in the wheel model).
    pub mode_index: usize,
    /// Its modal velocity amplitude at the end of the window, √kg m/s.
    pub modal_amplitude: f64,
}

impl Simulation {
    /// The tones growing in the initial window between `f_lo` and `f_hi` Hz, fastest first.
    pub fn linear_tones(&self, f_lo: f64, f_hi: f64) -> Vec<LinearTone> {
        self.initial_modal_window
            .linear_tones(&self.modes, f_lo, f_hi)
    }
}

impl ModalWindow {
    /// [`Simulation::linear_tones`] of this initial window of a simulation of the wheel
    /// `modes` (available once the window is recorded, before the simulation's end:
    /// [`crate::TimeDomain::simulate_observed`]).
    pub fn linear_tones(&self, modes: &[Mode], f_lo: f64, f_hi: f64) -> Vec<LinearTone> {
        let w = self;
        let f_top = modes.iter().map(|m| m.frequency_hz).fold(f_hi, f64::max);
        let stride = ((1.0 / (2.5 * f_top * w.time_step_s)).floor() as usize).max(1);
        let dt = stride as f64 * w.time_step_s;
        // Each mode's fit on any thread, the tones merged in mode order: the same list
        // whatever the number of threads.
        let fits: Vec<Option<(FittedPole, f64)>> = w
            .velocity
            .par_iter()
            .map(|v| {
                let x: Vec<f64> = v.iter().step_by(stride).copied().collect();
                let end = (x.len().max(1) - 1) as f64 * dt;
                matrix_pencil(&x, dt, MAX_POLES)
                    .into_iter()
                    .filter(|p| p.s.im > 0.0)
                    .map(|p| (p, 2.0 * p.amplitude.norm() * (p.s.re * end).exp()))
                    .max_by(|a, b| a.1.total_cmp(&b.1))
            })
            .collect();
        let mut tones: Vec<LinearTone> = Vec::new();
        for (m, strongest) in fits.into_iter().enumerate() {
            let Some((p, amplitude)) = strongest else {
                continue;
            };
            let f = p.s.im / (2.0 * PI);
            if p.s.re <= 0.0 || f < f_lo || f > f_hi {
                continue;
            }
            let tone = LinearTone {
                frequency_hz: f,
                growth_rate_per_s: p.s.re,
                mode_index: m,
                modal_amplitude: amplitude,
            };
            match tones
                .iter_mut()
                .find(|t| (t.frequency_hz / f - 1.0).abs() < SAME_TONE)
            {
                Some(t) if t.modal_amplitude < amplitude => *t = tone,
                Some(_) => {}
                None => tones.push(tone),
            }
        }
        tones.sort_by(|a, b| b.growth_rate_per_s.total_cmp(&a.growth_rate_per_s));
        tones
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damped_and_growing_sinusoids_are_recovered() {
        // Three tones (one growing, two decaying, one of them 100 times weaker) sampled as
        // the decimated records are: 20 ms at 12.5 kHz. Noise-free, the pencil is exact up to
        // rounding: rates within 1e-6 1/s, frequencies within 1e-6 Hz.
        let tones = [
            (1420.0, 55.0, 1.0, 0.3),
            (2480.0, -40.0, 0.5, 1.1),
            (3545.0, -7.0, 0.01, -0.4),
        ];
        let dt = 8e-5;
        let x: Vec<f64> = (0..250)
            .map(|k| {
                let t = k as f64 * dt;
                tones
                    .iter()
                    .map(|(f, s, a, ph)| a * (s * t).exp() * (2.0 * PI * f * t + ph).cos())
                    .sum()
            })
            .collect();
        let mut poles: Vec<FittedPole> = matrix_pencil(&x, dt, MAX_POLES)
            .into_iter()
            .filter(|p| p.s.im > 0.0)
            .collect();
        poles.sort_by(|a, b| a.s.im.total_cmp(&b.s.im));
        assert_eq!(poles.len(), 3, "{poles:?}");
        for (p, (f, s, a, _)) in poles.iter().zip(tones) {
            assert!((p.s.re - s).abs() < 1e-6, "rate {} vs {s}", p.s.re);
            assert!((p.s.im / (2.0 * PI) - f).abs() < 1e-6, "{} vs {f}", p.s.im);
            assert!((2.0 * p.amplitude.norm() / a - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn real_amplitudes_are_those_of_the_complex_least_squares() {
        // Case 0's decimated modal records (as `linear_tones` forms them) and their pencil's
        // poles: the real least squares over conjugate pairs gives the amplitudes of the
        // complex Vandermonde least squares (the pencil's former route, its columns z^k by
        // `powu`), to round-off relative to the record's largest amplitude.
        let sim = crate::test_case0::simulation();
        let w = &sim.initial_modal_window;
        let mut worst = 0f64;
        for v in w.velocity.iter().step_by(3) {
            let x: Vec<f64> = v.iter().step_by(8).copied().collect();
            if x.iter().all(|v| *v == 0.0) {
                continue;
            }
            let n = x.len();
            let z = pencil_roots(&x, MAX_POLES).unwrap();
            let vandermonde = Mat::<C>::from_fn(n, z.len(), |k, i| z[i].powu(k as u32));
            let rhs = Mat::<C>::from_fn(n, 1, |k, _| C::new(x[k], 0.0));
            let reference = vandermonde.qr().solve_lstsq(&rhs);
            let c = amplitudes(&x, &z);
            let scale = (0..z.len())
                .map(|i| reference[(i, 0)].norm())
                .fold(0.0, f64::max);
            for (i, c) in c.iter().enumerate() {
                worst = worst.max((c - reference[(i, 0)]).norm() / scale);
            }
        }
        assert!(
            worst < 1e-9,
            "largest difference {worst:e} of the largest amplitude"
        );
    }

    #[test]
    fn right_vectors_alone_are_those_of_the_thin_svd() {
        // The Hankel matrices of case 0's decimated modal records (473 modes of the 18 m
        // curve, as `linear_tones` forms them): the singular values and right vectors
        // computed without the left ones equal those of faer's thin SVD, to the last bit.
        let sim = crate::test_case0::simulation();
        let w = &sim.initial_modal_window;
        let stride = 8;
        for v in w.velocity.iter().step_by(7) {
            let x: Vec<f64> = v.iter().step_by(stride).copied().collect();
            let (n, l) = (x.len(), x.len() / 3);
            let y = Mat::<f64>::from_fn(n - l, l + 1, |k, j| x[k + j]);
            let (s, v) = right_singular(&y).unwrap();
            let thin = y.thin_svd().unwrap();
            assert_eq!(s.len(), thin.S().dim());
            for (i, s) in s.iter().enumerate() {
                assert_eq!(s.to_bits(), thin.S()[i].to_bits());
            }
            assert_eq!(v, thin.V().to_owned());
        }
    }
}
