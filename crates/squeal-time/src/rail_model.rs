//! The rail in the time domain: a rational (state-space) model fitted to the track models'
//! mobility, with its fit error, passivity and causality reported.
//!
//! # Model
//! The 6×6 rail mobility at the rail reference point (`track-mobility`, DOFs
//! `ux uy uz rx ry rz`) is sampled on a logarithmic grid over the band
//! `[low_factor f_min, high_factor f_max]` of the scenario, split into the groups of DOFs that
//! couple (a symmetric section: the vertical `ux uz ry` and lateral `uy rx rz` planes) and
//! each group fitted by vector fitting ([`crate::vector_fitting`]) with common poles:
//!
//! ```text
//! Y(s) ≈ Σ_p R_p s/(s − a_p),   α(s) = Y/s = Σ_p R_p/(s − a_p)
//! ```
//!
//! One first-order state per pole and input, `ẋ_p = a_p x_p + r`, realises it exactly:
//! displacement `u = Σ_p R_p x_p`, velocity `v = u̇ = Σ_p R_p a_p x_p + Y_∞ r` with
//! `Y_∞ = Σ_p R_p` (r: force on the rail at the reference point). The model is causal
//! by construction (stable poles, no non-causal hysteretic tail), has zero mobility at
//! s = 0 and a direct feedthrough at high frequency.
//!
//! # Why a fit and not a convolution
//! The track models use frequency-independent (hysteretic) loss factors. Their impulse
//! responses are not causal (the receptance's imaginary part jumps at ω = 0, which gives
//! a 1/|t| tail on both sides of t = 0), the lateral and longitudinal ones ring for more
//! than 0.1 s, and the band-limited feedthrough of a beam (its mobility does not vanish at
//! high frequency) makes a sampled kernel two-sided. Measured on the default tram track at
//! h = 20 µs: displacement kernels still at 2e-3 of their peak after 0.1 s, and the
//! negative-time part of the band-limited kernels as large as the causal part. A causal
//! rational fit avoids all three; its price is the fit error, which is measured and
//! reported (in band), and passivity, which is checked on a grid far beyond the band.
//!
//! # Time stepping
//! With the force linear over a step (first-order hold, as for the wheel modes), each state
//! advances exactly: `x_{n+1} = e^{ah} x_n + w₀ r_n + w₁ r_{n+1}`, `w₁ = γ₂/h`,
//! `w₀ = γ₀ − γ₂/h`, `γ₀ = (e^{ah} − 1)/a`, `γ₂ = (e^{ah} − 1 − ah)/a²` (series for |ah| < 1).
//! The terms in r_{n+1} give the matrices `U₀`, `V₀` of the implicit contact solve.

use crate::error::{Result, TimeError, check_range, invalid};
use crate::vector_fitting::{RationalFit, enforce_passivity, fit};
use num_complex::Complex64 as C;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_frames::POINT_DOF_NAMES;
use std::f64::consts::PI;
use track_mobility::{MobilityParams, Track, rail_mobility};

/// Tuning knobs of the rail's rational model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailFitParams {
    /// Conjugate pole pairs per group of coupled DOFs (default 16).
    pub pole_pairs: usize,
    /// Frequency samples, logarithmic over the band (default 300).
    pub samples: usize,
    /// Pole relocations (default 12).
    pub iterations: usize,
    /// Lower end of the fitted band as a fraction of the scenario's `frequency_hz.min`
    /// (default 0.5).
    pub low_factor: f64,
    /// Upper end of the fitted band as a multiple of the scenario's `frequency_hz.max`
    /// (default 1.25).
    pub high_factor: f64,
    /// Largest fit error accepted (relative, see [`RailFitReport::max_relative_error`];
    /// default 0.15): a worse fit is an error asking for more pole pairs.
    pub max_error: f64,
}

impl Default for RailFitParams {
    fn default() -> Self {
        Self {
            pole_pairs: 16,
            samples: 300,
            iterations: 12,
            low_factor: 0.5,
            high_factor: 1.25,
            max_error: 0.15,
        }
    }
}

/// How the rail model was made and how good it is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct RailFitReport {
    /// Fitted band, Hz.
    pub band_hz: [f64; 2],
    /// Frequency samples.
    pub samples: usize,
    /// The groups of coupled DOFs (names `ux uy uz rx ry rz`).
    pub groups: Vec<Vec<String>>,
    /// Poles (real dimension: a pair counts twice), all groups.
    pub states_per_input: usize,
    /// Largest error over the band and the entries, relative to the geometric mean of the
    /// two matching diagonal magnitudes at that frequency.
    pub max_relative_error: f64,
    /// RMS of the same over samples and entries.
    pub rms_relative_error: f64,
    /// Smallest eigenvalue of Re Y over a grid from a hundredth of the band's lower end to
    /// 10⁴ times its upper end and at ω → ∞, divided by the largest eigenvalue of Re Y of
    /// the track model in band (≥ 0: passive).
    pub passivity_margin: f64,
    /// Slowest decay time of the poles, s (the model's memory).
    pub longest_time_constant_s: f64,
}

#[derive(Debug, Clone)]
struct Group {
    dofs: Vec<usize>,
    /// Entries (i, j), i ≤ j, in group-local indices, in the order of the fit's entries.
    entries: Vec<(usize, usize)>,
    fit: RationalFit,
}

impl Group {
    /// R_p as a full local matrix.
    fn residue(&self, p: usize) -> Vec<Vec<C>> {
        let b = self.dofs.len();
        let mut r = vec![vec![C::new(0.0, 0.0); b]; b];
        for (e, &(i, j)) in self.entries.iter().enumerate() {
            r[i][j] = self.fit.residues[p][e];
            r[j][i] = self.fit.residues[p][e];
        }
        r
    }
}

/// The rail's fitted rational model at the reference point.
#[derive(Debug, Clone)]
pub struct RailModel {
    groups: Vec<Group>,
    report: RailFitReport,
}

type Mat6C = [[C; 6]; 6];

/// A fitted model whose Re Y dips below −1e-6 of the track's largest Re Y is rejected: a
/// non-passive rail could feed energy into the loop and create or mask an instability.
pub const PASSIVITY_TOLERANCE: f64 = 1e-6;

impl RailModel {
    /// The model of `track` over `[low_factor f_min, high_factor f_max]`; `None` for a
    /// rigid track.
    pub fn for_track(
        track: &Track,
        f_min_hz: f64,
        f_max_hz: f64,
        params: &RailFitParams,
    ) -> Result<Option<Self>> {
        if matches!(track, Track::Rigid) {
            return Ok(None);
        }
        Self::fit(
            |omega| Ok(rail_mobility(track, omega, &MobilityParams::default())?),
            f_min_hz,
            f_max_hz,
            params,
        )
        .map(Some)
    }

    /// The model of any symmetric, passive 6×6 mobility `y(ω)` (ω in rad/s).
    pub fn fit(
        y: impl Fn(f64) -> Result<Mat6C>,
        f_min_hz: f64,
        f_max_hz: f64,
        params: &RailFitParams,
    ) -> Result<Self> {
        check_range("rail.low_factor", params.low_factor, 0.0, false, 1.0, "")?;
        check_range("rail.high_factor", params.high_factor, 1.0, true, 10.0, "")?;
        check_range("rail.samples", params.samples as f64, 40.0, true, 1e5, "")?;
        check_range(
            "rail.iterations",
            params.iterations as f64,
            1.0,
            true,
            100.0,
            "",
        )?;
        let lo =
            check_range("frequency_hz.min", f_min_hz, 0.0, false, 1e5, "Hz")? * params.low_factor;
        let hi = check_range("frequency_hz.max", f_max_hz, f_min_hz, false, 1e5, "Hz")?
            * params.high_factor;
        let n = params.samples;
        let freqs: Vec<f64> = (0..n)
            .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
            .collect();
        let data: Vec<Mat6C> = freqs
            .iter()
            .map(|f| {
                let v = y(2.0 * PI * f)?;
                if v.iter().flatten().any(|x| !x.is_finite()) {
                    return Err(invalid(
                        "track",
                        format!("mobility at {f} Hz"),
                        "finite values",
                    ));
                }
                Ok(v)
            })
            .collect::<Result<_>>()?;
        let diag_max: Vec<f64> = (0..6)
            .map(|d| data.iter().map(|m| m[d][d].norm()).fold(0.0, f64::max))
            .collect();
        // Groups of coupled DOFs (union-find over the non-negligible off-diagonals).
        let mut parent: Vec<usize> = (0..6).collect();
        fn root(p: &mut [usize], i: usize) -> usize {
            let mut r = i;
            while p[r] != r {
                r = p[r];
            }
            p[i] = r;
            r
        }
        let coupled = |i: usize, j: usize| {
            let s = (diag_max[i] * diag_max[j]).sqrt();
            s > 0.0 && data.iter().any(|m| m[i][j].norm() > 1e-9 * s)
        };
        for i in 0..6 {
            for j in i + 1..6 {
                if coupled(i, j) {
                    let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                    parent[a] = b;
                }
            }
        }
        let mut group_dofs: Vec<Vec<usize>> = Vec::new();
        for d in 0..6 {
            if diag_max[d] == 0.0 {
                continue;
            }
            let r = root(&mut parent, d);
            match group_dofs.iter_mut().find(|g| root(&mut parent, g[0]) == r) {
                Some(g) => g.push(d),
                None => group_dofs.push(vec![d]),
            }
        }
        let s: Vec<C> = freqs.iter().map(|f| C::new(0.0, 2.0 * PI * f)).collect();
        let mut groups = Vec::new();
        let (mut max_err, mut sum_sq, mut count) = (0.0f64, 0.0f64, 0usize);
        for dofs in group_dofs {
            let b = dofs.len();
            let entries: Vec<(usize, usize)> =
                (0..b).flat_map(|i| (i..b).map(move |j| (i, j))).collect();
            let series: Vec<Vec<C>> = entries
                .iter()
                .map(|&(i, j)| data.iter().map(|m| m[dofs[i]][dofs[j]]).collect())
                .collect();
            let weights: Vec<Vec<f64>> = entries
                .iter()
                .map(|&(i, j)| {
                    data.iter()
                        .map(|m| {
                            let g =
                                (m[dofs[i]][dofs[i]].norm() * m[dofs[j]][dofs[j]].norm()).sqrt();
                            if g > 0.0 { 1.0 / g } else { 0.0 }
                        })
                        .collect()
                })
                .collect();
            let mut f = fit(&s, &series, &weights, params.pole_pairs, params.iterations)?;
            enforce_passivity(&mut f, &s, &weights, &entries, b, &passivity_grid(lo, hi))?;
            for (e, ser) in series.iter().enumerate() {
                for (k, d) in ser.iter().enumerate() {
                    let err = weights[e][k] * (f.eval(e, s[k]) - d).norm();
                    max_err = max_err.max(err);
                    sum_sq += err * err;
                    count += 1;
                }
            }
            groups.push(Group {
                dofs,
                entries,
                fit: f,
            });
        }
        let re_max = data.iter().map(max_eigen_re).fold(0.0f64, f64::max);
        let mut model = Self {
            groups,
            report: RailFitReport {
                band_hz: [lo, hi],
                samples: n,
                groups: Vec::new(),
                states_per_input: 0,
                max_relative_error: max_err,
                rms_relative_error: (sum_sq / count.max(1) as f64).sqrt(),
                passivity_margin: 0.0,
                longest_time_constant_s: 0.0,
            },
        };
        let mut min_eig = f64::INFINITY;
        for omega in passivity_grid(lo, hi) {
            min_eig = min_eig.min(min_eigen_re(&model.mobility(omega)));
        }
        min_eig = min_eig.min(min_eigen_re(
            &model.feedthrough().map(|r| r.map(|v| C::new(v, 0.0))),
        ));
        model.report.groups = model
            .groups
            .iter()
            .map(|g| {
                g.dofs
                    .iter()
                    .map(|&d| POINT_DOF_NAMES[d].to_owned())
                    .collect()
            })
            .collect();
        model.report.states_per_input = model
            .groups
            .iter()
            .map(|g| {
                g.fit
                    .poles
                    .iter()
                    .map(|p| if p.pair { 2 } else { 1 })
                    .sum::<usize>()
            })
            .max()
            .unwrap_or(0);
        model.report.passivity_margin = if re_max > 0.0 { min_eig / re_max } else { 0.0 };
        if model.report.max_relative_error > params.max_error {
            return Err(TimeError::RailFit {
                error: model.report.max_relative_error,
                allowed: params.max_error,
                band_hz: model.report.band_hz,
                pole_pairs: params.pole_pairs,
            });
        }
        if model.report.passivity_margin < -PASSIVITY_TOLERANCE {
            return Err(TimeError::RailNotPassive {
                margin: model.report.passivity_margin,
                band_hz: model.report.band_hz,
                pole_pairs: params.pole_pairs,
            });
        }
        model.report.longest_time_constant_s = model
            .groups
            .iter()
            .flat_map(|g| g.fit.poles.iter())
            .map(|p| -1.0 / p.a.re)
            .fold(0.0, f64::max);
        Ok(model)
    }

    /// How the model was made and how good it is.
    pub fn report(&self) -> &RailFitReport {
        &self.report
    }

    /// The fitted mobility at ω (rad/s).
    pub fn mobility(&self, omega: f64) -> Mat6C {
        self.mobility_at(C::new(0.0, omega))
    }

    /// The fitted mobility at complex frequency s (rad/s): the rational model's analytic
    /// continuation, for closed-loop poles with an elastic rail.
    pub fn mobility_at(&self, s: C) -> Mat6C {
        let mut y = [[C::new(0.0, 0.0); 6]; 6];
        for g in &self.groups {
            for (e, &(i, j)) in g.entries.iter().enumerate() {
                let v = g.fit.eval(e, s);
                y[g.dofs[i]][g.dofs[j]] = v;
                y[g.dofs[j]][g.dofs[i]] = v;
            }
        }
        y
    }

    /// `Y_∞ = Σ R_p` (real, symmetric).
    pub fn feedthrough(&self) -> [[f64; 6]; 6] {
        let mut out = [[0.0; 6]; 6];
        for g in &self.groups {
            for (p, pole) in g.fit.poles.iter().enumerate() {
                let r = g.residue(p);
                for (i, &di) in g.dofs.iter().enumerate() {
                    for (j, &dj) in g.dofs.iter().enumerate() {
                        out[di][dj] += if pole.pair {
                            2.0 * r[i][j].re
                        } else {
                            r[i][j].re
                        };
                    }
                }
            }
        }
        out
    }

    /// The discrete-time rail for time step `h` (s), at rest.
    pub(crate) fn discretise(&self, h: f64) -> RailStepper {
        let mut u0 = [[0.0; 6]; 6];
        let mut v0 = self.feedthrough();
        let mut poles = Vec::new();
        for g in &self.groups {
            for (p, pole) in g.fit.poles.iter().enumerate() {
                let (e, w0, w1) = foh_weights(pole.a, h);
                let r = g.residue(p);
                let f = if pole.pair { 2.0 } else { 1.0 };
                for (i, &di) in g.dofs.iter().enumerate() {
                    for (j, &dj) in g.dofs.iter().enumerate() {
                        u0[di][dj] += f * (r[i][j] * w1).re;
                        v0[di][dj] += f * (r[i][j] * pole.a * w1).re;
                    }
                }
                let b = g.dofs.len();
                poles.push(PoleState {
                    dofs: g.dofs.clone(),
                    factor: f,
                    e,
                    w0,
                    w1,
                    r: r.iter().flatten().copied().collect(),
                    ra: r.iter().flatten().map(|v| v * pole.a).collect(),
                    x: vec![C::new(0.0, 0.0); b],
                    x_pred: vec![C::new(0.0, 0.0); b],
                });
            }
        }
        RailStepper {
            poles,
            u0,
            v0,
            r_prev: [0.0; 6],
        }
    }
}

/// The frequencies (rad/s) at which passivity is checked and enforced: 4000 points,
/// logarithmic from a hundredth of the band's lower end to 10⁴ times its upper end.
fn passivity_grid(lo_hz: f64, hi_hz: f64) -> Vec<f64> {
    let n = 4000;
    (0..=n)
        .map(|i| 2.0 * PI * (lo_hz / 100.0) * (1e6 * hi_hz / lo_hz).powf(i as f64 / n as f64))
        .collect()
}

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

fn sym_eigen(m: &Mat6C) -> Vec<f64> {
    let a = faer::Mat::<f64>::from_fn(6, 6, |i, j| 0.5 * (m[i][j].re + m[j][i].re));
    match a.self_adjoint_eigen(faer::Side::Lower) {
        Ok(e) => (0..6).map(|i| e.S()[i]).collect(),
        Err(_) => vec![f64::NAN],
    }
}

fn min_eigen_re(m: &Mat6C) -> f64 {
    sym_eigen(m).into_iter().fold(f64::INFINITY, f64::min)
}

fn max_eigen_re(m: &Mat6C) -> f64 {
    sym_eigen(m).into_iter().fold(f64::NEG_INFINITY, f64::max)
}

/// One pole of one group, for all inputs of the group.
#[derive(Debug, Clone)]
struct PoleState {
    dofs: Vec<usize>,
    /// 2 for a conjugate pair (the partner's contribution is the conjugate), 1 otherwise.
    factor: f64,
    e: C,
    w0: C,
    w1: C,
    /// R_p (b×b, row-major) and R_p a_p.
    r: Vec<C>,
    ra: Vec<C>,
    x: Vec<C>,
    x_pred: Vec<C>,
}

/// The discrete-time rail: states, and the response to the current step's force.
#[derive(Debug, Clone)]
pub(crate) struct RailStepper {
    poles: Vec<PoleState>,
    /// Displacement and velocity at the end of a step per unit force at the end of the step.
    pub u0: [[f64; 6]; 6],
    pub v0: [[f64; 6]; 6],
    r_prev: [f64; 6],
}

impl RailStepper {
    /// Advances the states without the end-of-step force; returns the displacement and
    /// velocity they give at the end of the step (add `U₀ r`, `V₀ r` for the force).
    pub fn predict(&mut self) -> ([f64; 6], [f64; 6]) {
        let mut u = [0.0; 6];
        let mut v = [0.0; 6];
        for p in &mut self.poles {
            let b = p.dofs.len();
            for j in 0..b {
                p.x_pred[j] = p.e * p.x[j] + p.w0 * self.r_prev[p.dofs[j]];
            }
            for i in 0..b {
                let (mut su, mut sv) = (C::new(0.0, 0.0), C::new(0.0, 0.0));
                for j in 0..b {
                    su += p.r[i * b + j] * p.x_pred[j];
                    sv += p.ra[i * b + j] * p.x_pred[j];
                }
                u[p.dofs[i]] += p.factor * su.re;
                v[p.dofs[i]] += p.factor * sv.re;
            }
        }
        (u, v)
    }

    /// Completes the step with the end-of-step force `r` (on the rail, at the reference
    /// point).
    pub fn commit(&mut self, r: &[f64; 6]) {
        for p in &mut self.poles {
            for j in 0..p.dofs.len() {
                p.x[j] = p.x_pred[j] + p.w1 * r[p.dofs[j]];
            }
        }
        self.r_prev = *r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fft::Fft;

    fn tram_track() -> RailModel {
        let cfg: track_mobility::TrackConfig =
            serde_json::from_str(r#"{ "model": "continuous" }"#).unwrap();
        RailModel::for_track(
            &cfg.build().unwrap(),
            100.0,
            5000.0,
            &RailFitParams::default(),
        )
        .unwrap()
        .unwrap()
    }

    #[test]
    fn fit_matches_the_track_model_in_band_and_is_passive() {
        let cfg: track_mobility::TrackConfig =
            serde_json::from_str(r#"{ "model": "continuous" }"#).unwrap();
        let track = cfg.build().unwrap();
        let model = tram_track();
        let report = model.report();
        // In the scenario band (100–5000 Hz), off the fit's sample grid: every entry within
        // the reported maximum (relative to the diagonal scale). The reported figure for
        // the default tram track is a few per cent: the limit of a causal model of the
        // hysteretic supports (docs/squeal-time.md), not a convergence issue.
        assert!(report.max_relative_error < 0.1, "{report:?}");
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let f = 100.0 * 50f64.powf((i as f64 + 0.37) / 200.0);
            let w = 2.0 * PI * f;
            let y = rail_mobility(&track, w, &MobilityParams::default()).unwrap();
            let z = model.mobility(w);
            for a in 0..6 {
                for b in 0..6 {
                    let g = (y[a][a].norm() * y[b][b].norm()).sqrt();
                    worst = worst.max((y[a][b] - z[a][b]).norm() / g);
                }
            }
        }
        assert!(
            worst <= 1.05 * report.max_relative_error,
            "{worst} vs {report:?}"
        );
        // Passive on an independent grid (not the enforcement grid) from 1 Hz to 1 MHz.
        for i in 0..1000 {
            let f = 10f64.powf(6.0 * (i as f64 + 0.5) / 1000.0);
            assert!(
                min_eigen_re(&model.mobility(2.0 * PI * f)) >= -PASSIVITY_TOLERANCE * 1e-3,
                "{f} Hz"
            );
        }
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
            let mut stepper = model.discretise(h);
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
    fn a_poor_fit_is_an_error_naming_the_remedy() {
        // A lightly damped track (loss factors / 10–20) has sharp resonances that 4 pole
        // pairs cannot follow.
        let cfg: track_mobility::TrackConfig = serde_json::from_str(
            r#"{ "model": "continuous", "rail": { "loss_factor": 0.001 },
                 "pad": { "loss_factor": 0.02 }, "ballast": { "loss_factor": 0.05 } }"#,
        )
        .unwrap();
        let params = RailFitParams {
            pole_pairs: 4,
            ..RailFitParams::default()
        };
        let e = RailModel::for_track(&cfg.build().unwrap(), 100.0, 5000.0, &params).unwrap_err();
        assert!(e.to_string().contains("rail.pole_pairs"), "{e}");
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
