//! The rail's rational model: a causal, passive fit of the track models' mobility, with its
//! analytic continuation to complex frequency and its fit error, passivity and memory
//! reported. Used by the frequency-domain loop (`squeal-loop`: closed-loop poles on an
//! elastic track, `Y(s)` off the imaginary axis) and by the time domain (`squeal-time`:
//! its state-space realisation).
//!
//! # Model
//! The 6×6 rail mobility at the rail reference point ([`rail_mobility`], DOFs
//! `ux uy uz rx ry rz`) is sampled on a logarithmic grid over the band
//! `[low_factor f_min, high_factor f_max]` of the scenario, split into the groups of DOFs that
//! couple (a symmetric section: the vertical `ux uz ry` and lateral `uy rx rz` planes) and
//! each group fitted by vector fitting ([`crate::vector_fitting`]) with common poles:
//!
//! ```text
//! Y(s) ≈ Σ_p R_p s/(s − a_p),   α(s) = Y/s = Σ_p R_p/(s − a_p)
//! ```
//!
//! The model is causal by construction (stable poles, no non-causal hysteretic tail), has
//! zero mobility at s = 0 and a direct feedthrough `Y_∞ = Σ_p R_p` at high frequency. Being
//! rational, it is defined at every complex s off its poles (all in the left half plane):
//! [`RailFit::mobility_at`] is the continuation of the track to the right half plane, where
//! closed-loop poles of growing vibration lie.
//!
//! # Why a fit
//! The track models use frequency-independent (hysteretic) loss factors. Their impulse
//! responses are not causal (the receptance's imaginary part jumps at ω = 0, which gives
//! a 1/|t| tail on both sides of t = 0), the lateral and longitudinal ones ring for more
//! than 0.1 s, and the band-limited feedthrough of a beam (its mobility does not vanish at
//! high frequency) makes a sampled kernel two-sided; neither are they analytic functions of
//! s that one could continue off the axis. A causal rational fit avoids all of it; its price
//! is the fit error, which is measured and reported (in band, [`RailFitReport`]), and
//! passivity, which is enforced and checked on a grid far beyond the band.

use crate::error::{TrackError, out_of_range};
use crate::mobility::{MobilityParams, rail_mobility};
use crate::track::Track;
use crate::vector_fitting::{FitPole, RationalFit, enforce_passivity, fit};
use num_complex::Complex64 as C;
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use squeal_frames::POINT_DOF_NAMES;
use std::f64::consts::PI;

type Result<T> = std::result::Result<T, TrackError>;

/// `value` finite in `(lo, hi]` (`[lo, hi]` when `inclusive_lo`), else an error naming
/// `field` and the range.
fn check_range(field: &str, value: f64, lo: f64, inclusive_lo: bool, hi: f64) -> Result<f64> {
    let above = if inclusive_lo {
        value >= lo
    } else {
        value > lo
    };
    if value.is_finite() && above && value <= hi {
        Ok(value)
    } else {
        let open = if inclusive_lo { "[" } else { "(" };
        Err(out_of_range(field, value, &format!("{open}{lo}, {hi}]")))
    }
}

/// Tuning knobs of the rail's rational model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailFitParams {
    /// Conjugate pole pairs per group of coupled DOFs to start with (default 16).
    pub pole_pairs: usize,
    /// [`RailFit::for_track`] refits with 4 more pole pairs, up to this many, while the fit
    /// is worse than `max_error` or not passive (default 32): a stiff pad on a soft ballast
    /// has sharper resonances than 16 pairs follow, and the scenario has no key for them.
    pub max_pole_pairs: usize,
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
            max_pole_pairs: 32,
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

/// One group of coupled DOFs and its fit with common poles.
#[derive(Debug, Clone)]
pub struct FitGroup {
    dofs: Vec<usize>,
    /// Entries (i, j), i ≤ j, in group-local indices, in the order of the fit's entries.
    entries: Vec<(usize, usize)>,
    fit: RationalFit,
}

impl FitGroup {
    /// The group's DOFs (indices into `ux uy uz rx ry rz`), rising.
    pub fn dofs(&self) -> &[usize] {
        &self.dofs
    }

    /// The group's poles (real ones and the upper members of conjugate pairs).
    pub fn poles(&self) -> &[FitPole] {
        &self.fit.poles
    }

    /// R_p of pole `p` as a full matrix over the group's DOFs (symmetric).
    pub fn residue(&self, p: usize) -> Vec<Vec<C>> {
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
pub struct RailFit {
    groups: Vec<FitGroup>,
    report: RailFitReport,
}

type Mat6C = [[C; 6]; 6];

/// A group's fit with the series it was fitted to and their weights (for the error report).
type FittedGroup = (FitGroup, Vec<Vec<C>>, Vec<Vec<f64>>);

/// A fitted model whose Re Y dips below −1e-6 of the track's largest Re Y is rejected: a
/// non-passive rail could feed energy into the loop and create or mask an instability.
pub const PASSIVITY_TOLERANCE: f64 = 1e-6;

impl RailFit {
    /// The model of `track` over `[low_factor f_min, high_factor f_max]`; `None` for a
    /// rigid track. A fit worse than `max_error`, not passive, or whose passivity correction
    /// fails is made again with 4 more pole pairs, up to `max_pole_pairs`; the last
    /// attempt's error is returned.
    pub fn for_track(
        track: &Track,
        f_min_hz: f64,
        f_max_hz: f64,
        params: &RailFitParams,
    ) -> Result<Option<Self>> {
        if matches!(track, Track::Rigid) {
            return Ok(None);
        }
        check_range(
            "rail.max_pole_pairs",
            params.max_pole_pairs as f64,
            params.pole_pairs as f64,
            true,
            64.0,
        )?;
        let mut attempt = *params;
        loop {
            let fitted = Self::fit(
                |omega| rail_mobility(track, omega, &MobilityParams::default()),
                f_min_hz,
                f_max_hz,
                &attempt,
            );
            match fitted {
                Err(
                    TrackError::RailFit { .. }
                    | TrackError::RailNotPassive { .. }
                    | TrackError::RailFitFailed { .. },
                ) if attempt.pole_pairs < params.max_pole_pairs => {
                    attempt.pole_pairs = (attempt.pole_pairs + 4).min(params.max_pole_pairs);
                }
                other => return other.map(Some),
            }
        }
    }

    /// The model of any symmetric, passive 6×6 mobility `y(ω)` (ω in rad/s).
    pub fn fit(
        y: impl Fn(f64) -> Result<Mat6C> + Sync,
        f_min_hz: f64,
        f_max_hz: f64,
        params: &RailFitParams,
    ) -> Result<Self> {
        check_range("rail.low_factor", params.low_factor, 0.0, false, 1.0)?;
        check_range("rail.high_factor", params.high_factor, 1.0, true, 10.0)?;
        check_range("rail.samples", params.samples as f64, 40.0, true, 1e5)?;
        check_range(
            "rail.iterations",
            params.iterations as f64,
            1.0,
            true,
            100.0,
        )?;
        let lo = check_range("frequency_hz.min", f_min_hz, 0.0, false, 1e5)? * params.low_factor;
        let hi =
            check_range("frequency_hz.max", f_max_hz, f_min_hz, false, 1e5)? * params.high_factor;
        let n = params.samples;
        let freqs: Vec<f64> = (0..n)
            .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
            .collect();
        // The samples are independent: evaluated in parallel, collected in order.
        let data: Vec<Mat6C> = freqs
            .par_iter()
            .map(|f| {
                let v = y(2.0 * PI * f)?;
                if v.iter().flatten().any(|x| !x.is_finite()) {
                    return Err(TrackError::Numerical {
                        frequency_hz: *f,
                        reason: "a mobility that is not finite".into(),
                    });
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
        // The groups are fitted independently: in parallel (the start-up of a time-domain
        // run waits for the fit), collected in order; the errors are summed in group order
        // after, so the report is the same on any number of threads.
        let fitted: Vec<FittedGroup> = group_dofs
            .into_par_iter()
            .map(|dofs| {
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
                                let g = (m[dofs[i]][dofs[i]].norm() * m[dofs[j]][dofs[j]].norm())
                                    .sqrt();
                                if g > 0.0 { 1.0 / g } else { 0.0 }
                            })
                            .collect()
                    })
                    .collect();
                let mut f = fit(&s, &series, &weights, params.pole_pairs, params.iterations)?;
                enforce_passivity(&mut f, &s, &weights, &entries, b, &passivity_grid(lo, hi))?;
                Ok((
                    FitGroup {
                        dofs,
                        entries,
                        fit: f,
                    },
                    series,
                    weights,
                ))
            })
            .collect::<Result<_>>()?;
        let mut groups = Vec::new();
        let (mut max_err, mut sum_sq, mut count) = (0.0f64, 0.0f64, 0usize);
        for (group, series, weights) in fitted {
            for (e, ser) in series.iter().enumerate() {
                for (k, d) in ser.iter().enumerate() {
                    let err = weights[e][k] * (group.fit.eval(e, s[k]) - d).norm();
                    max_err = max_err.max(err);
                    sum_sq += err * err;
                    count += 1;
                }
            }
            groups.push(group);
        }
        // The eigenvalues at independent points in parallel, each reduced in the points'
        // order (the same bits on any number of threads).
        let re_max = data
            .par_iter()
            .map(max_eigen_re)
            .collect::<Vec<_>>()
            .into_iter()
            .fold(0.0f64, f64::max);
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
        let mut min_eig = passivity_grid(lo, hi)
            .par_iter()
            .map(|&omega| min_eigen_re(&model.mobility(omega)))
            .collect::<Vec<_>>()
            .into_iter()
            .fold(f64::INFINITY, f64::min);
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
            return Err(TrackError::RailFit {
                error: model.report.max_relative_error,
                allowed: params.max_error,
                band_hz: model.report.band_hz,
                pole_pairs: params.pole_pairs,
            });
        }
        if model.report.passivity_margin < -PASSIVITY_TOLERANCE {
            return Err(TrackError::RailNotPassive {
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

    /// The groups of coupled DOFs with their poles and residues (for a realisation).
    pub fn groups(&self) -> &[FitGroup] {
        &self.groups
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

#[cfg(test)]
mod tests {
    use super::*;

    fn tram_track() -> RailFit {
        let cfg: crate::TrackConfig = serde_json::from_str(r#"{ "model": "continuous" }"#).unwrap();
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
    fn the_groups_fitted_in_parallel_give_the_same_fit_on_any_number_of_threads() {
        // The default track (more than one group of coupled DOFs) fitted in pools of 1 and
        // 3 threads: the same report and, bit for bit, the same mobility in and out of band.
        let fits: Vec<RailFit> = [1, 3]
            .into_iter()
            .map(|threads| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                pool.install(tram_track)
            })
            .collect();
        assert!(fits[0].groups.len() > 1, "{:?}", fits[0].report());
        assert_eq!(fits[0].report(), fits[1].report());
        for f in [10.0, 150.0, 1234.5, 4999.0, 2e4] {
            let w = 2.0 * PI * f;
            assert_eq!(fits[0].mobility(w), fits[1].mobility(w), "{f} Hz");
        }
    }

    #[test]
    fn fit_matches_the_track_model_in_band_and_is_passive() {
        let cfg: crate::TrackConfig = serde_json::from_str(r#"{ "model": "continuous" }"#).unwrap();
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
    fn a_poor_fit_is_an_error_naming_the_remedy() {
        // A lightly damped track (loss factors / 10–20) has sharp resonances that 4 pole
        // pairs cannot follow.
        let cfg: crate::TrackConfig = serde_json::from_str(
            r#"{ "model": "continuous", "rail": { "loss_factor": 0.001 },
                 "pad": { "loss_factor": 0.02 }, "ballast": { "loss_factor": 0.05 } }"#,
        )
        .unwrap();
        let params = RailFitParams {
            pole_pairs: 4,
            max_pole_pairs: 4,
            ..RailFitParams::default()
        };
        let e = RailFit::for_track(&cfg.build().unwrap(), 100.0, 5000.0, &params).unwrap_err();
        assert!(e.to_string().contains("loss factors"), "{e}");
    }

    #[test]
    fn a_poor_fit_is_made_again_with_more_pole_pairs() {
        // A stiff pad on a soft ballast (Math. Probl. Eng. 2017, 5872419, Table 1: pad
        // 225 MN/m, ballast 20 MN/m per half sleeper) is off by ~0.24 with 16 pole pairs.
        let cfg: crate::TrackConfig = serde_json::from_str(
            r#"{ "model": "continuous", "sleeper_spacing_m": 0.55,
                 "pad": { "vertical_stiffness_n_per_m": 2.25e8, "loss_factor": 0.25 },
                 "sleeper": { "mass_kg": 170 },
                 "ballast": { "vertical_stiffness_n_per_m": 2e7, "loss_factor": 1.0 } }"#,
        )
        .unwrap();
        let track = cfg.build().unwrap();
        let sixteen = RailFitParams {
            max_pole_pairs: 16,
            ..RailFitParams::default()
        };
        assert!(matches!(
            RailFit::for_track(&track, 100.0, 5000.0, &sixteen),
            Err(TrackError::RailFit { .. })
        ));
        let fit = RailFit::for_track(&track, 100.0, 5000.0, &RailFitParams::default())
            .unwrap()
            .unwrap();
        let report = fit.report();
        assert!(report.max_relative_error <= 0.15, "{report:?}");
        assert!(
            report.passivity_margin >= -PASSIVITY_TOLERANCE,
            "{report:?}"
        );
        // More than 16 pairs were needed (20 do): the states per input say how many were
        // kept.
        assert!(report.states_per_input > 32, "{report:?}");
    }
}
