//! The analysis of one case: crossings, the wheel mode behind each, and the closed-loop pole
//! each crossing leads to (Newton on λ(s) = 1, [`crate::pole_of_crossing`], on any track).
//! The dense state-space eigensolve of the rigid-rail closed loop
//! ([`crate::closed_loop_poles`]) is not on this path: it is the test of the Newton poles.
//!
//! **Mode behind a crossing.** At a crossing the eigenvector x of G is the pattern of
//! tangential forces that the loop reproduces; with F_n = B x the full contact force f
//! drives wheel mode m with modal velocity `q̇_m = h_m(ω) ψ_mᵀ f`,
//! `h_m = iω / (ω_m² − ω² + 2iζ_m ω_m ω)` (ψ_m the contact-frame shape). The mode with the
//! largest |q̇_m| is reported with its share Σ-normalised |q̇_m|²: it names the wheel mode
//! that squeals, also when the crossing lies above its natural frequency.

use crate::case_model::CaseModel;
use crate::closed_loop::{ClosedLoopPole, constrained_poles};
use crate::crossings::{Pole, ScanParams, scan};
use crate::eig_small::eigenvector;
use crate::error::Result;
use crate::loop_pole::pole_of_crossing;
use num_complex::Complex64 as C;
use std::f64::consts::PI;

/// Tuning knobs of a case analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisParams {
    /// Frequency scan settings.
    pub scan: ScanParams,
    /// A contact loaded below this (N) drops out of the case.
    pub min_normal_force_n: f64,
    /// List the closed-loop poles of the crossings per case ([`CaseAnalysis::closed_loop`])
    /// when the rail is rigid.
    pub closed_loop: bool,
    /// ...but only for wheels with at most this many modes (a limit from when they came from
    /// a dense state-space eigensolve; kept so that the output is the same).
    pub closed_loop_max_modes: usize,
}

impl Default for AnalysisParams {
    fn default() -> Self {
        Self {
            scan: ScanParams::default(),
            min_normal_force_n: 10.0,
            closed_loop: true,
            closed_loop_max_modes: 200,
        }
    }
}

/// The wheel mode that dominates the response at a crossing.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModeParticipation {
    /// Index of the mode in the wheel model.
    pub index: usize,
    /// Its natural frequency, Hz.
    pub frequency_hz: f64,
    /// Its share of Σ |q̇_m|², in (0, 1].
    pub share: f64,
}

/// A possible squeal frequency.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct UnstableFrequency {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Re λ at the crossing (> 1).
    pub re_lambda: f64,
    /// Direction of the crossing: +1 destabilising (Im λ falls through zero), −1 the reverse;
    /// see [`crate::Crossing::sense`].
    pub sense: i8,
    /// The dominant wheel mode, when the eigenvector could be formed.
    pub mode: Option<ModeParticipation>,
    /// The closed-loop pole the crossing leads to ([`crate::pole_of_crossing`]), on any
    /// track (an elastic rail through its rational fit); `None` if the Newton iteration did
    /// not converge (none of the 1422 crossings of the 18 m curve's two scenarios).
    pub pole: Option<ClosedLoopPole>,
}

/// What the analysis of one case found.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CaseAnalysis {
    /// Possible squeal frequencies, rising.
    pub unstable: Vec<UnstableFrequency>,
    /// Evaluations of G.
    pub evaluations: usize,
    /// The frequency scan hit its evaluation limit.
    pub truncated: bool,
    /// The distinct closed-loop poles of the crossings (rigid rail, if asked for): those
    /// with a positive growth rate are, by the generalised Nyquist criterion, the unstable
    /// poles whose crossings lie in the band.
    pub closed_loop: Option<Vec<ClosedLoopPole>>,
}

/// Scans the case over [f_min, f_max] Hz.
pub fn analyse(
    case: &CaseModel,
    f_min_hz: f64,
    f_max_hz: f64,
    params: &AnalysisParams,
) -> Result<CaseAnalysis> {
    let poles = seed_poles(case);
    let g = |omega: f64, m: &mut _| case.open_loop_g(omega, m).ok().flatten();
    let outcome = scan(g, f_min_hz, f_max_hz, &poles, &params.scan);
    let unstable: Vec<UnstableFrequency> = outcome
        .crossings
        .iter()
        .map(|c| UnstableFrequency {
            frequency_hz: c.frequency_hz,
            re_lambda: c.re_lambda,
            sense: c.sense,
            mode: participation(case, 2.0 * PI * c.frequency_hz, c.re_lambda),
            // The crossing is the criterion; a pole Newton cannot reach leaves it standing.
            pole: case
                .continues_off_axis()
                .then(|| pole_of_crossing(case, c.frequency_hz, c.re_lambda).ok())
                .flatten(),
        })
        .collect();
    let closed_loop = (params.closed_loop
        && case.rigid_rail()
        && case.wheel().modes().len() <= params.closed_loop_max_modes)
        .then(|| distinct_poles(&unstable));
    Ok(CaseAnalysis {
        unstable,
        evaluations: outcome.evaluations,
        truncated: outcome.truncated,
        closed_loop,
    })
}

/// The poles of the crossings, once each: the two crossings of one locus loop (senses +1
/// and −1) lead to the same pole, found twice to the Newton tolerance.
fn distinct_poles(unstable: &[UnstableFrequency]) -> Vec<ClosedLoopPole> {
    let mut poles: Vec<ClosedLoopPole> = Vec::new();
    for p in unstable.iter().filter_map(|u| u.pole) {
        let s = |q: &ClosedLoopPole| C::new(q.growth_rate_per_s, 2.0 * PI * q.frequency_hz);
        if !poles
            .iter()
            .any(|q| (s(q) - s(&p)).norm() <= SAME_POLE * s(&p).norm())
        {
            poles.push(p);
        }
    }
    poles
}

/// Poles closer than this relative to |s| are one (the Newton tolerance is 1e-12).
const SAME_POLE: f64 = 1e-9;

/// Relative peak mobility below which a wheel mode gets no grid seeds of its own (it stays
/// in every mobility sum): 60 dB under the strongest mode at the contacts.
const SEED_SIGNIFICANCE: f64 = 1e-3;

/// Grid seeds: wheel modes whose peak contact mobility ψ_i²/(2ζω) is within
/// [`SEED_SIGNIFICANCE`] of the strongest, and the poles of the wheel held by the Hertz
/// springs; degenerate pairs and repeated poles count once.
fn seed_poles(case: &CaseModel) -> Vec<Pole> {
    let modes = case.wheel().modes();
    let peak = |m: &wheel_modal::ContactModeShape| {
        let s2 = m.shape.iter().fold(0.0f64, |a, v| a.max(v * v));
        s2 / (2.0 * m.damping_ratio.max(1e-9) * m.omega_rad_s)
    };
    let strongest = modes.iter().map(peak).fold(0.0f64, f64::max);
    let mut poles: Vec<Pole> = modes
        .iter()
        .filter(|m| peak(m) >= SEED_SIGNIFICANCE * strongest)
        .map(|m| Pole {
            omega_rad_s: m.omega_rad_s,
            damping_ratio: m.damping_ratio,
        })
        .collect();
    poles.extend(constrained_poles(case));
    poles.sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
    poles.dedup_by(|a, b| {
        (a.omega_rad_s - b.omega_rad_s).abs() <= 0.1 * b.damping_ratio * b.omega_rad_s
    });
    poles
}

fn participation(case: &CaseModel, omega: f64, lambda: f64) -> Option<ModeParticipation> {
    let m = case.open_loop(omega).ok()??;
    let n = 3 * m.contacts;
    let x = eigenvector(&m.g, n, C::new(lambda, 0.0))?;
    let mut f = [C::new(0.0, 0.0); 8];
    for c in 0..m.contacts {
        for (r, &d) in [0usize, 1, 3].iter().enumerate() {
            f[4 * c + d] = x[3 * c + r];
        }
        f[4 * c + 2] = (0..n).map(|j| m.b[c][j] * x[j]).sum();
    }
    let modes = case.wheel().modes();
    let q: Vec<f64> = modes
        .iter()
        .map(|md| {
            let h = C::new(0.0, omega)
                / C::new(
                    md.omega_rad_s.powi(2) - omega * omega,
                    2.0 * md.damping_ratio * md.omega_rad_s * omega,
                );
            (h * (0..8).map(|i| f[i] * md.shape[i]).sum::<C>()).norm_sqr()
        })
        .collect();
    let total: f64 = q.iter().sum();
    let (index, best) = q.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
    (total > 0.0).then(|| ModeParticipation {
        index,
        frequency_hz: modes[index].omega_rad_s / (2.0 * PI),
        share: best / total,
    })
}
