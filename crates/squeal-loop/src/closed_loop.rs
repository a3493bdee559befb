//! State-space views of a modal wheel on a rigid rail: the closed-loop poles (growth rates)
//! and the poles of the normally constrained wheel (grid seeds for the frequency scan).
//!
//! # Closed loop (rigid rail)
//! Modal coordinates q (mass-normalised, M modes) with the contact-frame shapes Φ split into
//! tangential rows Φ_t (x, y, s per contact) and normal rows Φ_n:
//!
//! ```text
//! q̈ + diag(2ζω) q̇ + diag(ω²) q = Φ_tᵀ F_t + Φ_nᵀ F_n
//! F_n = −K_H Φ_n q                 (Hertz springs; V^s_n = 0 with Y^C = iω/k_H)
//! F_t = K Φ_t q̇ + H F_n            (linearised contact law, sliding velocity = wheel velocity)
//! ⇒ q̈ + (diag(2ζω) − Φ_tᵀKΦ_t) q̇ + (diag(ω²) + Φ_nᵀK_HΦ_n + Φ_tᵀ H K_H Φ_n) q = 0
//! ```
//!
//! the same K, H and k_H as the open loop. Its eigenvalues s = σ + iω_d give the growth rate σ
//! (1/s) of each closed-loop mode: σ > 0 is an instability. This is the independent check of
//! the open-loop criterion (docs/design.md validation rung 4) and, for rigid-track scenarios, an
//! output users want. The wheel's residual flexibility, if any, is not included.
//!
//! # Normally constrained wheel
//! The zeros of det Y_nn are, without damping, the natural frequencies of the wheel held by
//! the Hertz springs alone: eigenvalues of `diag(ω²) + Φ_nᵀ K_H Φ_n`.

use crate::case_model::CaseModel;
use crate::crossings::Pole;
use crate::error::{Result, invalid};
use faer::{Mat, Side};
use std::f64::consts::PI;

/// A closed-loop pole with positive frequency.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ClosedLoopPole {
    /// Damped natural frequency Im s / 2π, Hz.
    pub frequency_hz: f64,
    /// Growth rate Re s, 1/s (positive: unstable).
    pub growth_rate_per_s: f64,
}

struct Modal {
    omega: Vec<f64>,
    zeta: Vec<f64>,
    /// Per mode, the 8 contact-frame components.
    shape: Vec<[f64; 8]>,
}

fn modal(case: &CaseModel) -> Modal {
    let modes = case.wheel().modes();
    Modal {
        omega: modes.iter().map(|m| m.omega_rad_s).collect(),
        zeta: modes.iter().map(|m| m.damping_ratio).collect(),
        shape: modes.iter().map(|m| m.shape).collect(),
    }
}

fn hertz(case: &CaseModel) -> Vec<f64> {
    case.active()
        .iter()
        .map(|a| a.linearisation.state.hertz.stiffness_n_per_m)
        .collect()
}

const T: [usize; 3] = [0, 1, 3];

/// Relative stiffening `k_H ψ_n²/ω_m²` below which a mode counts as not held by the Hertz
/// springs (its frequency moves by less than 0.05 %): it keeps its own pole.
const HELD: f64 = 1e-3;

/// Poles of the wheel held normally by the Hertz springs (undamped frequencies; damping
/// projected on the modes), for seeding the frequency scan. Only modes the springs stiffen
/// by more than [`HELD`] take part; the others keep their natural frequencies, which are
/// seeded anyway.
pub fn constrained_poles(case: &CaseModel) -> Vec<Pole> {
    let m = modal(case);
    let kh = hertz(case);
    let held: Vec<usize> = (0..m.omega.len())
        .filter(|&i| {
            let stiffening: f64 = kh
                .iter()
                .enumerate()
                .map(|(c, k)| k * m.shape[i][4 * c + 2].powi(2))
                .sum();
            stiffening > HELD * m.omega[i] * m.omega[i]
        })
        .collect();
    let n = held.len();
    if n == 0 {
        return Vec::new();
    }
    let a = Mat::<f64>::from_fn(n, n, |i, j| {
        let (i, j) = (held[i], held[j]);
        let spring: f64 = kh
            .iter()
            .enumerate()
            .map(|(c, k)| k * m.shape[i][4 * c + 2] * m.shape[j][4 * c + 2])
            .sum();
        spring + if i == j { m.omega[i] * m.omega[i] } else { 0.0 }
    });
    let Ok(evd) = a.self_adjoint_eigen(Side::Lower) else {
        return Vec::new();
    };
    let (u, s) = (evd.U(), evd.S());
    (0..n)
        .filter(|&p| s[p] > 0.0)
        .map(|p| Pole {
            omega_rad_s: s[p].sqrt(),
            damping_ratio: (0..n)
                .map(|i| u[(i, p)] * u[(i, p)] * m.zeta[held[i]])
                .sum(),
        })
        .collect()
}

/// Closed-loop poles with positive frequency, by rising frequency. Rigid rail only.
pub fn closed_loop_poles(case: &CaseModel) -> Result<Vec<ClosedLoopPole>> {
    if !case.rigid_rail() {
        return Err(invalid(
            "track",
            "the closed-loop analysis needs a rigid track (model \"rigid\")",
        ));
    }
    let m = modal(case);
    let kh = hertz(case);
    let laws = case.linearised_laws();
    let n = m.omega.len();
    let nc = laws.len();
    // Φ_tᵀ K Φ_t, Φ_nᵀ K_H Φ_n and Φ_tᵀ H K_H Φ_n.
    let damping = |i: usize, j: usize| -> f64 {
        let mut v = if i == j {
            2.0 * m.zeta[i] * m.omega[i]
        } else {
            0.0
        };
        for c in 0..nc {
            for r in 0..3 {
                for s in 0..3 {
                    v -= m.shape[i][4 * c + T[r]] * laws[c].k[r][s] * m.shape[j][4 * c + T[s]];
                }
            }
        }
        v
    };
    let stiffness = |i: usize, j: usize| -> f64 {
        let mut v = if i == j { m.omega[i] * m.omega[i] } else { 0.0 };
        for c in 0..nc {
            let nj = m.shape[j][4 * c + 2];
            v += kh[c] * m.shape[i][4 * c + 2] * nj;
            for r in 0..3 {
                v += m.shape[i][4 * c + T[r]] * laws[c].h[r] * kh[c] * nj;
            }
        }
        v
    };
    let a = Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -stiffness(i - n, j),
        (false, false) => -damping(i - n, j - n),
    });
    let s = a.eigenvalues().map_err(|e| {
        invalid(
            "wheel.modal_model",
            format!("closed-loop eigenvalues: {e:?}"),
        )
    })?;
    let mut poles: Vec<ClosedLoopPole> = s
        .into_iter()
        .filter(|v| v.im > 0.0)
        .map(|v| ClosedLoopPole {
            frequency_hz: v.im / (2.0 * PI),
            growth_rate_per_s: v.re,
        })
        .collect();
    poles.sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
    Ok(poles)
}
