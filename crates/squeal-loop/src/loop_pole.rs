//! The closed-loop pole behind an open-loop crossing, by Newton iteration on the eigenvalue
//! of the open loop continued to complex frequency.
//!
//! # Method
//! A closed-loop pole is a complex frequency s at which the loop `F_t = G(s) F_t` has a
//! non-zero solution: an eigenvalue λ(s) of G(s) equals one (det(I − G(s)) = 0). G(s) is the
//! same assembly as on the frequency axis ([`crate::open_loop`]) with every mobility in its
//! Laplace form (wheel `s ψψᵀ/(s² + 2ζω_m s + ω_m²)`, Hertz spring `s/k_H`, an elastic rail
//! through its rational fit `track_mobility::RailFit`); at s = iω it is G(ω) (with an elastic
//! rail, up to the fit's error in band). Starting at s₀ = iω_c, the crossing, where the
//! branch λ is real (its value the crossing's Re λ), Newton's method on `λ(s) − 1` follows
//! that branch: at each iterate the eigenvalue of G(s) nearest the previous one, the
//! derivative λ'(s) by a central difference along the real direction (λ is analytic in s
//! away from the poles of G, so one direction gives the complex derivative), each step
//! limited to [`MAX_STEP`] |s| (a far first guess with λ ≫ 1 cannot jump to another pole)
//! and halved (at most [`MAX_HALVINGS`] times)
//! until |λ − 1| falls, at most [`MAX_ITERATIONS`] iterations. The backtracking matters on
//! a lightly damped wheel: λ has a pole at each wheel mode's own pole, a few ζω to the left
//! of the crossing, and a full Newton step from a strongly unstable crossing (Re λ ≈ 1.6)
//! can land next to it, where the eigenvalue nearest the previous one is another branch
//! (seen on 2 of the 450 cases of the 18 m curve before it was added).
//!
//! The pole found is the one the crossing points at: for a light instability the crossing
//! lies within a few σ of the pole's frequency (docs/squeal-loop.md). Its real part is the
//! growth rate σ (1/s, positive: the vibration grows as e^{σt}), Im s/2π the frequency of the
//! growing tone. On a rigid rail it is one of the poles of the state-space closed loop
//! ([`crate::closed_loop_poles`]), which is how it is tested; on the continuous track it is
//! tested against the growth of the linearised time domain (`squeal-time`'s
//! `linear_consistency` tests).

use crate::case_model::CaseModel;
use crate::closed_loop::ClosedLoopPole;
use crate::eig_small::eigenvalues;
use crate::error::{Result, invalid};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

/// Most Newton iterations per crossing.
pub const MAX_ITERATIONS: usize = 60;
/// Largest Newton step, relative to |s|.
pub const MAX_STEP: f64 = 0.02;
/// Converged when a step is below this relative to |s|.
const STEP_TOLERANCE: f64 = 1e-12;
/// Central-difference step of λ'(s), relative to |s|.
const DIFFERENCE_STEP: f64 = 1e-7;
/// Most halvings of one Newton step.
pub const MAX_HALVINGS: usize = 30;
/// |λ − 1| at which a step that cannot reduce it any more is taken as converged (rounding
/// of the 6×6 eigenvalues, a few ε times the size of G's entries).
const RESIDUAL_FLOOR: f64 = 1e-10;

/// The eigenvalue of G(s) nearest `previous`.
fn branch(case: &CaseModel, s: C, previous: C) -> Result<Option<C>> {
    let Some(m) = case.open_loop_at(s)? else {
        return Ok(None);
    };
    let n = 3 * m.contacts;
    let mut g = m.g;
    let mut lam = [C::new(0.0, 0.0); crate::eig_small::MAX_N];
    if !eigenvalues(&mut g, n, &mut lam) {
        return Ok(None);
    }
    Ok(lam[..n]
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .min_by(|a, b| (a - previous).norm().total_cmp(&(b - previous).norm())))
}

/// The closed-loop pole of the crossing at `frequency_hz` with eigenvalue `re_lambda`.
pub fn pole_of_crossing(
    case: &CaseModel,
    frequency_hz: f64,
    re_lambda: f64,
) -> Result<ClosedLoopPole> {
    let fail = |why: &str| {
        invalid(
            "analysis.closed_loop",
            format!(
                "the closed-loop pole of the crossing at {frequency_hz:.3} Hz (Re λ = {re_lambda:.4}): {why}"
            ),
        )
    };
    let at = |s: C, near: C| branch(case, s, near)?.ok_or_else(|| fail("G(s) could not be formed"));
    let mut s = C::new(0.0, 2.0 * PI * frequency_hz);
    let mut lam = at(s, C::new(re_lambda, 0.0))?;
    for _ in 0..MAX_ITERATIONS {
        let h = DIFFERENCE_STEP * s.norm();
        let derivative = (at(s + h, lam)? - at(s - h, lam)?) / (2.0 * h);
        let mut step = -(lam - 1.0) / derivative;
        if !step.is_finite() {
            return Err(fail("the eigenvalue's derivative vanished"));
        }
        let limit = MAX_STEP * s.norm();
        if step.norm() > limit {
            step *= limit / step.norm();
        }
        if step.norm() <= STEP_TOLERANCE * s.norm() {
            s += step;
            return Ok(ClosedLoopPole {
                frequency_hz: s.im / (2.0 * PI),
                growth_rate_per_s: s.re,
            });
        }
        // Backtracking: the step is halved until |λ − 1| falls.
        let mut next = None;
        for _ in 0..MAX_HALVINGS {
            let trial = at(s + step, lam)?;
            if (trial - 1.0).norm() < (lam - 1.0).norm() {
                next = Some(trial);
                break;
            }
            step *= 0.5;
        }
        match next {
            Some(trial) => {
                s += step;
                lam = trial;
            }
            // At the root to rounding no step can reduce |λ − 1| any more.
            None if (lam - 1.0).norm() <= RESIDUAL_FLOOR => {
                return Ok(ClosedLoopPole {
                    frequency_hz: s.im / (2.0 * PI),
                    growth_rate_per_s: s.re,
                });
            }
            None => return Err(fail("no step along the Newton direction reduces |λ − 1|")),
        }
    }
    Err(fail(&format!(
        "no convergence in {MAX_ITERATIONS} Newton iterations (last s = {s:.6e}, λ = {lam:.6e})"
    )))
}
