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
//! derivative λ'(s) = wᴴ G'(s) v / (wᴴ v) from its left and right eigenvectors
//! ([`crate::eigen_derivative`]) with G'(s) by a central difference of G along the real
//! direction (G is analytic in s away from its poles, so one direction gives the complex
//! derivative; where λ is nearly defective, the central difference of the eigenvalues of
//! those two matrices instead, as before: both are λ' to O(h²)), each step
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
use crate::eig_small::{MAX_N, SmallMat, eigenvalues};
use crate::eigen_derivative::eigenvalue_derivative;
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

/// G(s) (n×n), `None` where it cannot be formed (an exactly singular normal block).
fn loop_matrix(case: &CaseModel, s: C) -> Result<Option<(SmallMat, usize)>> {
    let mut g = [[C::new(0.0, 0.0); MAX_N]; MAX_N];
    Ok(case.open_loop_g_at(s, &mut g)?.map(|n| (g, n)))
}

/// The eigenvalue of `g` (n×n) nearest `previous`.
fn nearest_eigenvalue(g: &SmallMat, n: usize, previous: C) -> Option<C> {
    let mut work = *g;
    let mut lam = [C::new(0.0, 0.0); MAX_N];
    if !eigenvalues(&mut work, n, &mut lam) {
        return None;
    }
    lam[..n]
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .min_by(|a, b| {
            (a - previous)
                .norm_sqr()
                .total_cmp(&(b - previous).norm_sqr())
        })
}

/// A point of the branch: s, G(s) (n×n) and its eigenvalue λ followed.
struct Iterate {
    s: C,
    g: SmallMat,
    n: usize,
    lam: C,
}

/// The iterate at s on the branch through `previous`; `None` where G(s) cannot be formed or
/// has no finite eigenvalue.
fn iterate(case: &CaseModel, s: C, previous: C) -> Result<Option<Iterate>> {
    let Some((g, n)) = loop_matrix(case, s)? else {
        return Ok(None);
    };
    Ok(nearest_eigenvalue(&g, n, previous).map(|lam| Iterate { s, g, n, lam }))
}

/// λ'(s) at the iterate with G'(s) ≈ (G(s + h) − G(s − h)) / 2h; `None` where either matrix
/// cannot be formed.
fn derivative(case: &CaseModel, at: &Iterate) -> Result<Option<C>> {
    let h = DIFFERENCE_STEP * at.s.norm();
    let (Some((up, n)), Some((down, _))) =
        (loop_matrix(case, at.s + h)?, loop_matrix(case, at.s - h)?)
    else {
        return Ok(None);
    };
    let mut dg = [[C::new(0.0, 0.0); MAX_N]; MAX_N];
    for i in 0..n {
        for j in 0..n {
            dg[i][j] = (up[i][j] - down[i][j]) / (2.0 * h);
        }
    }
    if let Some(d) = eigenvalue_derivative(&at.g, &dg, at.n, at.lam) {
        return Ok(Some(d));
    }
    // Nearly defective: the difference of the eigenvalues themselves.
    Ok(nearest_eigenvalue(&up, n, at.lam)
        .zip(nearest_eigenvalue(&down, n, at.lam))
        .map(|(u, d)| (u - d) / (2.0 * h)))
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
    let not_formed = || fail("G(s) could not be formed");
    let at = |s: C, near: C| iterate(case, s, near)?.ok_or_else(not_formed);
    let mut it = at(C::new(0.0, 2.0 * PI * frequency_hz), C::new(re_lambda, 0.0))?;
    for _ in 0..MAX_ITERATIONS {
        let (s, lam) = (it.s, it.lam);
        let derivative = derivative(case, &it)?.ok_or_else(not_formed)?;
        let mut step = -(lam - 1.0) / derivative;
        if !step.is_finite() {
            return Err(fail("the eigenvalue's derivative vanished"));
        }
        let limit = MAX_STEP * s.norm();
        if step.norm() > limit {
            step *= limit / step.norm();
        }
        if step.norm() <= STEP_TOLERANCE * s.norm() {
            return Ok(pole_at(s + step));
        }
        // Backtracking: the step is halved until |λ − 1| falls.
        let mut next = None;
        for _ in 0..MAX_HALVINGS {
            let trial = at(s + step, lam)?;
            if (trial.lam - 1.0).norm() < (lam - 1.0).norm() {
                next = Some(trial);
                break;
            }
            step *= 0.5;
        }
        match next {
            Some(trial) => it = trial,
            // At the root to rounding no step can reduce |λ − 1| any more.
            None if (lam - 1.0).norm() <= RESIDUAL_FLOOR => return Ok(pole_at(s)),
            None => return Err(fail("no step along the Newton direction reduces |λ − 1|")),
        }
    }
    Err(fail(&format!(
        "no convergence in {MAX_ITERATIONS} Newton iterations (last s = {:.6e}, λ = {:.6e})",
        it.s, it.lam
    )))
}

/// The pole at s: growth rate Re s, frequency Im s / 2π.
fn pole_at(s: C) -> ClosedLoopPole {
    ClosedLoopPole {
        frequency_hz: s.im / (2.0 * PI),
        growth_rate_per_s: s.re,
    }
}
