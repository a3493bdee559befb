//! Jansen's estimators of the first-order and total Sobol indices from a Saltelli design
//! (Jansen 1999, "Analysis of variance designs for model output", Comput. Phys. Commun. 117;
//! Saltelli et al. 2010, Table 2, estimators (c) and (f)), with percentile bootstrap
//! confidence intervals (Efron & Tibshirani 1993, ch. 13; Archer, Saltelli & Sobol 1997).
//!
//! With f(A)_j, f(B)_j and f(A_B^i)_j the model at row j of A, B and A_B^i, and V the
//! variance of the output:
//! - first order: `S_i = (V - (1/2N) Σ_j (f(B)_j - f(A_B^i)_j)²) / V` (f(B) and f(A_B^i)
//!   share input i only, so half their mean squared difference is V - V[E(Y|X_i)]);
//! - total: `S_Ti = (1/2N) Σ_j (f(A)_j - f(A_B^i)_j)² / V` (f(A) and f(A_B^i) share every
//!   input but i: E[V(Y|X_~i)]).
//!
//! V is the variance of the 2N values f(A) and f(B). Both estimators are consistent; at
//! finite N they can leave [0, 1] (a first-order index slightly below 0 is a zero index
//! estimated with noise), and are reported as estimated.
//!
//! An output that is not defined in a run (a squeal frequency in a run without squeal) is
//! `None`; the estimators then use the rows j in which f(A)_j, f(B)_j and f(A_B^i)_j are all
//! defined: indices of the output given that it exists in the three runs, which conditions
//! on the inputs too and is so an indication, not the unconditional index.

use crate::scenario::case_stream;
use rand::RngExt;

/// Rows needed for an estimate: with fewer, a bootstrap resample repeats too few distinct
/// rows for its interval to mean anything (and a variance from under 16 values is itself
/// uncertain by more than a third, sqrt(2 / (2 n - 1)) for normal data).
pub const MIN_ROWS: usize = 8;

/// Indices of one input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// First-order index S_i.
    pub first_order: f64,
    /// Total index S_Ti.
    pub total: f64,
    /// Variance V of the output over the rows used.
    pub variance: f64,
    /// Rows used (all N unless some output was undefined).
    pub rows: usize,
}

/// Jansen's estimates for one input from its rows `rows` (indices into the model values,
/// repeated for a bootstrap resample); `None` with fewer than [`MIN_ROWS`] usable rows or a
/// zero variance (an output that does not vary has no indices).
pub fn jansen(
    fa: &[Option<f64>],
    fb: &[Option<f64>],
    fab: &[Option<f64>],
    rows: &[usize],
) -> Option<Estimate> {
    let used: Vec<(f64, f64, f64)> = rows
        .iter()
        .filter_map(|&j| Some((fa[j]?, fb[j]?, fab[j]?)))
        .collect();
    let n = used.len();
    if n < MIN_ROWS {
        return None;
    }
    let m = n as f64;
    let mean = used.iter().map(|&(a, b, _)| a + b).sum::<f64>() / (2.0 * m);
    let variance = used
        .iter()
        .map(|&(a, b, _)| (a - mean).powi(2) + (b - mean).powi(2))
        .sum::<f64>()
        / (2.0 * m - 1.0);
    if variance <= 0.0 {
        return None;
    }
    let half_mean_sq = |d: &dyn Fn(&(f64, f64, f64)) -> f64| {
        used.iter().map(|u| d(u).powi(2)).sum::<f64>() / (2.0 * m)
    };
    let first = variance - half_mean_sq(&|&(_, b, ab)| b - ab);
    let total = half_mean_sq(&|&(a, _, ab)| a - ab);
    Some(Estimate {
        first_order: first / variance,
        total: total / variance,
        variance,
        rows: n,
    })
}

/// A 95 % interval.
pub type Interval = [f64; 2];

/// Percentile bootstrap intervals (2.5 % and 97.5 %) of the first-order and total index:
/// `resamples` resamples of the N rows with replacement, each from its own stream seeded
/// from (seed, resample). Resamples without an estimate are left out; `None` if fewer than
/// half have one.
pub fn bootstrap(
    fa: &[Option<f64>],
    fb: &[Option<f64>],
    fab: &[Option<f64>],
    resamples: usize,
    seed: u64,
) -> Option<(Interval, Interval)> {
    let n = fa.len();
    let mut first = Vec::with_capacity(resamples);
    let mut total = Vec::with_capacity(resamples);
    for r in 0..resamples {
        let mut rng = case_stream(seed, r);
        let rows: Vec<usize> = (0..n).map(|_| rng.random_range(0..n)).collect();
        if let Some(e) = jansen(fa, fb, fab, &rows) {
            first.push(e.first_order);
            total.push(e.total);
        }
    }
    if first.len() * 2 < resamples.max(1) {
        return None;
    }
    Some((percentiles(&mut first), percentiles(&mut total)))
}

/// The 2.5 % and 97.5 % points (nearest rank) of `v` (not empty).
fn percentiles(v: &mut [f64]) -> Interval {
    v.sort_by(f64::total_cmp);
    let at = |p: f64| v[((p * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    [at(0.025), at(0.975)]
}
