//! The rail in the time domain: the state-space realisation of the rail's rational model
//! (`track_mobility::RailFit`, fitted to the track models' mobility with its fit error,
//! passivity and causality reported).
//!
//! # Realisation
//! The fit `Y(s) ≈ Σ_p R_p s/(s − a_p)`, i.e. `α(s) = Y/s = Σ_p R_p/(s − a_p)`, is realised
//! exactly by one first-order state per pole and input, `ẋ_p = a_p x_p + r`: displacement
//! `u = Σ_p R_p x_p`, velocity `v = u̇ = Σ_p R_p a_p x_p + Y_∞ r` with `Y_∞ = Σ_p R_p`
//! (r: force on the rail at the reference point). Why a fit and not a convolution of the
//! track's kernels: `track_mobility::rail_fit` and docs/squeal-time.md (measured on the
//! default tram track at h = 20 µs: displacement kernels still at 2e-3 of their peak after
//! 0.1 s, and the negative-time part of the band-limited kernels as large as the causal
//! part).
//!
//! # Time stepping
//! With the force linear over a step (first-order hold, as for the wheel modes), each state
//! advances exactly: `x_{n+1} = e^{ah} x_n + w₀ r_n + w₁ r_{n+1}`, `w₁ = γ₂/h`,
//! `w₀ = γ₀ − γ₂/h`, `γ₀ = (e^{ah} − 1)/a`, `γ₂ = (e^{ah} − 1 − ah)/a²` (series for |ah| < 1).
//! The terms in r_{n+1} give the matrices `U₀`, `V₀` of the implicit contact solve.

use num_complex::Complex64 as C;
use track_mobility::RailFit;

/// `(e^{ah}, w₀, w₁)` of the first-order-hold step of `ẋ = a x + r`.
fn foh_weights(a: C, h: f64) -> (C, C, C) {
    let z = a * h;
    let e = z.exp();
    // γ₀/h = Σ z^k/(k+1)!, γ₂/h² = Σ z^k/(k+2)!.
    let (g0, g2) = if z.norm() < 1.0 {
        let (mut t0, mut t2) = (C::new(1.0, 0.0), C::new(0.5, 0.0));
        let (mut s0, mut s2) = (t0, t2);
        for k in 1..30 {
            t0 = t0 * z / (k as f64 + 1.0);
            t2 = t2 * z / (k as f64 + 2.0);
            s0 += t0;
            s2 += t2;
        }
        (s0 * h, s2 * h * h)
    } else {
        ((e - 1.0) / a, (e - 1.0 - z) / (a * a))
    };
    (e, g0 - g2 / h, g2 / h)
}

/// The poles of one group of DOFs as a structure of arrays: every quantity is a row over
/// the group's poles (complex ones split into real and imaginary rows), so the per-pole
/// arithmetic runs across poles in contiguous rows (vectorised), with each pole's sums formed
/// in the same order as a per-pole loop would (the same bits).
#[derive(Debug, Clone)]
struct PoleGroup {
    dofs: Vec<usize>,
    /// Per pole: 2 for a conjugate pair (the partner's contribution is the conjugate), 1
    /// otherwise.
    factor: Vec<f64>,
    e: Parts,
    w0: Parts,
    w1: Parts,
    /// R_p and R_p a_p, entry (i, j) of the b×b matrices at rows i b + j.
    r: Vec<Parts>,
    ra: Vec<Parts>,
    /// The states x and x_pred of input j at row j.
    x: Vec<Parts>,
    x_pred: Vec<Parts>,
    /// Scratch rows of `predict`: the pole's displacement and velocity sums.
    su: Vec<f64>,
    sv: Vec<f64>,
}

/// A row of complex numbers over the poles, split into its real and imaginary parts.
#[derive(Debug, Clone)]
struct Parts {
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Parts {
    fn new(values: impl Iterator<Item = C>) -> Self {
        let (re, im) = values.map(|v| (v.re, v.im)).unzip();
        Self { re, im }
    }
}

/// The discrete-time rail: states, and the response to the current step's force.
#[derive(Debug, Clone)]
pub(crate) struct RailStepper {
    groups: Vec<PoleGroup>,
    /// Displacement and velocity at the end of a step per unit force at the end of the step.
    pub u0: [[f64; 6]; 6],
    pub v0: [[f64; 6]; 6],
    r_prev: [f64; 6],
}

impl RailStepper {
    /// The discrete-time rail of `fit` for time step `h` (s), at rest.
    pub(crate) fn new(fit: &RailFit, h: f64) -> Self {
        let mut u0 = [[0.0; 6]; 6];
        let mut v0 = fit.feedthrough();
        let mut groups = Vec::new();
        for g in fit.groups() {
            let b = g.dofs().len();
            let n = g.poles().len();
            let weights: Vec<(C, C, C)> = g.poles().iter().map(|p| foh_weights(p.a, h)).collect();
            let factor: Vec<f64> = g
                .poles()
                .iter()
                .map(|p| if p.pair { 2.0 } else { 1.0 })
                .collect();
            let residues: Vec<Vec<Vec<C>>> = (0..n).map(|p| g.residue(p)).collect();
            for (p, pole) in g.poles().iter().enumerate() {
                let (f, r, w1) = (factor[p], &residues[p], weights[p].2);
                for (i, &di) in g.dofs().iter().enumerate() {
                    for (j, &dj) in g.dofs().iter().enumerate() {
                        u0[di][dj] += f * (r[i][j] * w1).re;
                        v0[di][dj] += f * (r[i][j] * pole.a * w1).re;
                    }
                }
            }
            let entry = |k: usize, times_a: bool| {
                Parts::new(g.poles().iter().zip(&residues).map(move |(pole, r)| {
                    let v = r[k / b][k % b];
                    if times_a { v * pole.a } else { v }
                }))
            };
            let zeros = || Parts::new((0..n).map(|_| C::new(0.0, 0.0)));
            groups.push(PoleGroup {
                dofs: g.dofs().to_vec(),
                factor,
                e: Parts::new(weights.iter().map(|w| w.0)),
                w0: Parts::new(weights.iter().map(|w| w.1)),
                w1: Parts::new(weights.iter().map(|w| w.2)),
                r: (0..b * b).map(|k| entry(k, false)).collect(),
                ra: (0..b * b).map(|k| entry(k, true)).collect(),
                x: (0..b).map(|_| zeros()).collect(),
                x_pred: (0..b).map(|_| zeros()).collect(),
                su: vec![0.0; n],
                sv: vec![0.0; n],
            });
        }
        Self {
            groups,
            u0,
            v0,
            r_prev: [0.0; 6],
        }
    }

    /// Advances the states without the end-of-step force; returns the displacement and
    /// velocity they give at the end of the step (add `U₀ r`, `V₀ r` for the force).
    pub fn predict(&mut self) -> ([f64; 6], [f64; 6]) {
        let mut u = [0.0; 6];
        let mut v = [0.0; 6];
        for g in &mut self.groups {
            let (e, w0) = (&g.e, &g.w0);
            for ((xp, x), &dof) in g.x_pred.iter_mut().zip(&g.x).zip(&g.dofs) {
                // `e x + w0 r`, complex times complex plus complex times real, written out
                // as num_complex forms it.
                let r = self.r_prev[dof];
                let n = xp.re.len();
                let (xpr, xpi, xr, xi) = (&mut xp.re[..n], &mut xp.im[..n], &x.re[..n], &x.im[..n]);
                let (er, ei, w0r, w0i) = (&e.re[..n], &e.im[..n], &w0.re[..n], &w0.im[..n]);
                for k in 0..n {
                    let (xr, xi) = (xr[k], xi[k]);
                    xpr[k] = (er[k] * xr - ei[k] * xi) + w0r[k] * r;
                    xpi[k] = (er[k] * xi + ei[k] * xr) + w0i[k] * r;
                }
            }
            // Only the real parts are used: `(R x).re = Σ R.re x.re − R.im x.im`, the same
            // operations and order as the real part of the complex sum (the same bits), at
            // half its products; the sums over the inputs j per pole, across the poles.
            let b = g.dofs.len();
            let n = g.su.len();
            for (i, &dof) in g.dofs.iter().enumerate() {
                g.su.fill(0.0);
                g.sv.fill(0.0);
                for (j, xp) in g.x_pred.iter().enumerate() {
                    let (r, ra) = (&g.r[i * b + j], &g.ra[i * b + j]);
                    let (su, sv) = (&mut g.su[..n], &mut g.sv[..n]);
                    let (xr, xi) = (&xp.re[..n], &xp.im[..n]);
                    let (rr, ri, rar, rai) = (&r.re[..n], &r.im[..n], &ra.re[..n], &ra.im[..n]);
                    for k in 0..n {
                        su[k] += rr[k] * xr[k] - ri[k] * xi[k];
                        sv[k] += rar[k] * xr[k] - rai[k] * xi[k];
                    }
                }
                // Pole by pole, in pole order, as before.
                for ((f, su), sv) in g.factor.iter().zip(&g.su).zip(&g.sv) {
                    u[dof] += f * su;
                    v[dof] += f * sv;
                }
            }
        }
        (u, v)
    }

    /// Completes the step with the end-of-step force `r` (on the rail, at the reference
    /// point).
    pub fn commit(&mut self, r: &[f64; 6]) {
        for g in &mut self.groups {
            let w1 = &g.w1;
            for ((x, xp), &dof) in g.x.iter_mut().zip(&g.x_pred).zip(&g.dofs) {
                let r = r[dof];
                let n = x.re.len();
                let (xr, xi, xpr, xpi) = (&mut x.re[..n], &mut x.im[..n], &xp.re[..n], &xp.im[..n]);
                let (w1r, w1i) = (&w1.re[..n], &w1.im[..n]);
                for k in 0..n {
                    xr[k] = xpr[k] + w1r[k] * r;
                    xi[k] = xpi[k] + w1i[k] * r;
                }
            }
        }
        self.r_prev = *r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fft::Fft;
    use std::f64::consts::PI;
    use track_mobility::RailFitParams;

    fn tram_track() -> RailFit {
        let cfg: track_mobility::TrackConfig =
            serde_json::from_str(r#"{ "model": "continuous" }"#).unwrap();
        RailFit::for_track(
            &cfg.build().unwrap(),
            100.0,
            5000.0,
            &RailFitParams::default(),
        )
        .unwrap()
        .unwrap()
    }

    #[test]
    fn discrete_rail_is_causal_and_matches_the_fitted_spectrum() {
        // The stepper's response u_k (k ≥ 0: causal by construction) to a unit hat force at
        // t = 0 (first-order hold), transformed, against the model's spectrum
        // α(ω) h sinc²(ωh/2), α = Y_fit/(iω), up to 1.25 × 5 kHz. The sampled response's
        // transform is the continuous one plus its aliases Σ_{j≠0} X(ω + 2πj/h); the hat's
        // sinc² vanishes at the multiples of 2π/h, so the aliases are of order
        // (ωh/2)²/π² ≈ 4e-4 of |X| at 6 kHz with h = 10 µs; the tail after the 0.66 s
        // window is below e^-30. A causal sequence whose transform is the model's spectrum:
        // the discrete rail realises the fitted (causal) model.
        let model = tram_track();
        let h = 1e-5;
        let n = 1 << 16;
        for dof in [1usize, 2] {
            let mut stepper = RailStepper::new(&model, h);
            let mut x = vec![C::new(0.0, 0.0); n];
            let mut e = [0.0; 6];
            e[dof] = 1.0;
            for (k, xk) in x.iter_mut().enumerate() {
                let (up, _) = stepper.predict();
                let r = if k == 0 { e } else { [0.0; 6] };
                stepper.commit(&r);
                let u0: f64 = (0..6).map(|j| stepper.u0[dof][j] * r[j]).sum();
                *xk = C::new((up[dof] + u0) * h, 0.0);
            }
            Fft::new(n, false).transform(&mut x);
            let df = 1.0 / (n as f64 * h);
            let lines: Vec<(C, C)> = (1..=(6250.0 / df) as usize)
                .map(|m| {
                    let w = 2.0 * PI * m as f64 * df;
                    let sinc = (w * h / 2.0).sin() / (w * h / 2.0);
                    let spectrum = model.mobility(w)[dof][dof] / C::new(0.0, w) * h * sinc * sinc;
                    (x[m], spectrum)
                })
                .collect();
            let scale = lines.iter().fold(0.0f64, |a, l| a.max(l.1.norm()));
            for (m, (got, want)) in lines.iter().enumerate() {
                assert!(
                    (got - want).norm() < 1e-3 * scale,
                    "dof {dof}, {} Hz: {got} vs {want}",
                    (m + 1) as f64 * df
                );
            }
        }
    }

    #[test]
    fn foh_weights_match_the_closed_form_and_the_series() {
        // Both branches agree where both are accurate (|ah| ~ 1), and the series is exact
        // for a = 0 (pure integrator: w₀ = w₁ = h/2, the trapezoidal rule).
        for a in [
            C::new(-900.0, 1.0e5),
            C::new(-5.0e4, 0.0),
            C::new(-10.0, 2.0e3),
        ] {
            for h in [0.999 / a.norm(), 1.001 / a.norm()] {
                let (e, w0, w1) = foh_weights(a, h);
                let z = a * h;
                let g0 = (z.exp() - 1.0) / a;
                let g2 = (z.exp() - 1.0 - z) / (a * a);
                assert!((e - z.exp()).norm() < 1e-15);
                assert!((w1 - g2 / h).norm() < 1e-12 * h);
                assert!((w0 - (g0 - g2 / h)).norm() < 1e-12 * h);
            }
        }
        let (e, w0, w1) = foh_weights(C::new(0.0, 0.0), 1e-5);
        assert_eq!(e, C::new(1.0, 0.0));
        assert!((w0 - 0.5e-5).norm() < 1e-20 && (w1 - 0.5e-5).norm() < 1e-20);
    }
}
