//! The start of each step's contact solve: the end-of-step force predicted from the accepted
//! forces of the earlier steps, and the Newton matrix to start with.
//!
//! Three predictions of the force are formed every step:
//! - the quadratic extrapolation of the last three forces `3 f_n − 3 f_{n−1} + f_{n−2}`
//!   (error O(h³) where the force is smooth: about (ωh)³ of the amplitude of a tone at ω);
//! - the periodic one, `f_n + [f(t_{n+1} − T) − f(t_n − T)]`: the force increment of the same
//!   phase one lag T earlier, for a history that repeats (a limit cycle). T is the lag, in
//!   steps and not necessarily whole, at which the recent increments best match those T
//!   earlier: the whole lag L of least exponentially weighted mismatch
//!   `S_L = Σ_j λ^j |d_{n−j} − d_{n−j−L}|²` (d the increments, each DOF relative to its force
//!   scale), then refined to a fraction of a step by a parabola through the mismatch of the
//!   interpolated increments (cubic Lagrange interpolation of the forces, Abramowitz &
//!   Stegun 25.2.13) at three lags around the estimate. A limit cycle of period P steps
//!   matches at every multiple of P; the best match is often a multiple that falls near a
//!   whole number of steps (on case 0 of the built-in 18 m curve, P = 26.32 and 3P = 78.96),
//!   where the interpolation is nearly exact, and that is the lag taken. A stick–slip limit
//!   cycle has a kink in the force (an element of FASTSIM's grid changing between adhesion
//!   and slip) at the same phase every period: the quadratic extrapolation overshoots there
//!   by some 3e-2 of N₀, the periodic prediction repeats the kink;
//! - the extrapolated periodic one, `f_n + 2 D(T) − D(2T)` with `D(τ) = f(t_{n+1} − τ) −
//!   f(t_n − τ)`: the same-phase increment extrapolated linearly from two lags back, i.e. the
//!   periodic prediction corrected by its own error one lag earlier (the cycle's slow drift,
//!   and the kink's position moving by a fraction of a step from lag to lag, change the
//!   increments of one phase smoothly); where the ring holds two lags.
//!
//! The prediction used is the one whose error on the last steps was least (an exponential
//! average of the error of each against the accepted force, in the solve's scaled max norm),
//! the quadratic one until the history holds a lag and a periodic prediction has been
//! scored: in the growth phase of an instability the periodic prediction lags the growth and
//! the quadratic one is kept. The choice is made from accepted forces only, so the same
//! history gives the same prediction (determinism).
//!
//! While a periodic prediction is used, the step also starts from the Newton matrix (and
//! the Jacobian blocks) that the step at the same phase one lag earlier ended with, the
//! nearest whole step to it: a stick–slip cycle changes the slope of the law within a few
//! steps at the same phases every period, and the matrix kept from the previous step fits
//! the other side of a transition, while the one of the same phase fits this side (on case
//! 0, Jacobian refreshes 11 752 → 1 131). Only the start of the Newton iterations changes:
//! the solution and its stated convergence test do not depend on it.

use crate::dense::{Mat8, ND};

/// Forces kept: enough for the mismatch window behind the longest lag.
const CAP: usize = 256;
/// Shortest and longest whole lag searched, steps.
const MIN_LAG: usize = 4;
const MAX_LAG: usize = 128;
/// Weight of the previous sum in the lag mismatch (1/(1 − λ) ≈ 64 steps remembered).
const LAG_MEMORY: f64 = 1.0 - 1.0 / 64.0;
/// Steps over which the fractional lag is refined, and how often.
const REFINE_WINDOW: usize = 64;
const REFINE_EVERY: usize = 16;
/// Half-spacing of the refinement's parabola, steps.
const REFINE_SPACING: f64 = 0.05;
/// Weight of the previous value in each prediction's average error.
const SCORE_MEMORY: f64 = 1.0 - 1.0 / 8.0;

/// The Newton matrix `(I − J_u C_u − J_v C_v)⁻¹` and the Jacobian blocks (J_u, J_v) a step
/// ended with.
#[derive(Clone, Copy, Default)]
pub(super) struct Matrices {
    pub newton: Mat8,
    pub jacobian: (Mat8, Mat8),
}

/// The accepted forces of the last steps and what the predictors learned from them.
pub(super) struct ForceHistory {
    nd: usize,
    inv_scale: [f64; ND],
    /// Accepted end-of-step forces, a ring indexed by step count.
    forces: Box<[[f64; ND]; CAP]>,
    /// Their increments relative to the force scale, one row per DOF, newest first and
    /// mirrored (step s at columns [`Self::column`] and that + CAP): the lags of one DOF
    /// are a contiguous slice, so the mismatch update runs across lags (vectorised).
    increments: Box<[[f64; 2 * CAP]; ND]>,
    /// Forces pushed so far.
    len: usize,
    /// `S_L` of every whole lag.
    mismatch: [f64; MAX_LAG + 2],
    /// The refined lag, steps.
    lag: Option<f64>,
    /// This step's predictions: quadratic, periodic and extrapolated periodic (if a lag is
    /// known, and for the last if the ring holds two lags).
    quadratic: [f64; ND],
    periodic: Option<[f64; ND]>,
    extrapolated: Option<[f64; ND]>,
    /// The Newton matrix and Jacobian blocks each step ended with, same ring.
    matrices: Vec<Matrices>,
    /// Whether this step's prediction is a periodic one.
    periodic_used: bool,
    /// Average error of each prediction (quadratic, periodic, extrapolated); None until
    /// scored.
    score: [Option<f64>; 3],
}

impl ForceHistory {
    /// An empty history of nd DOFs with their force scales; [`Self::start`] fills it.
    pub(super) fn new(nd: usize, scale: &[f64]) -> Self {
        let mut inv_scale = [0.0; ND];
        for i in 0..nd {
            inv_scale[i] = 1.0 / scale[i];
        }
        Self {
            nd,
            inv_scale,
            forces: Box::new([[0.0; ND]; CAP]),
            increments: Box::new([[0.0; 2 * CAP]; ND]),
            len: 3,
            mismatch: [0.0; MAX_LAG + 2],
            lag: None,
            quadratic: [0.0; ND],
            periodic: None,
            extrapolated: None,
            score: [None, None, None],
            matrices: vec![Matrices::default(); CAP],
            periodic_used: false,
        }
    }

    /// The history of a start at rest in the force f (the last three forces all f).
    pub(super) fn start(&mut self, f: [f64; ND]) {
        *self.forces = [f; CAP];
    }

    /// The first column of step s in the increments' rows: step s − L is at column + L.
    fn column(s: usize) -> usize {
        CAP - 1 - s % CAP
    }

    /// The force k steps before the last (k = 0: the last).
    fn back(&self, k: usize) -> &[f64; ND] {
        &self.forces[(self.len - 1 - k) % CAP]
    }

    /// The force x steps before the last, x ≥ 1 fractional: cubic Lagrange interpolation
    /// through the forces ⌊x⌋ − 1 … ⌊x⌋ + 2 steps back.
    fn back_at(&self, x: f64) -> [f64; ND] {
        let k = x.floor();
        let u = x - k;
        let k = k as usize;
        let w = [
            -u * (u - 1.0) * (u - 2.0) / 6.0,
            (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0,
            -(u + 1.0) * u * (u - 2.0) / 2.0,
            (u + 1.0) * u * (u - 1.0) / 6.0,
        ];
        let p = [
            self.back(k - 1),
            self.back(k),
            self.back(k + 1),
            self.back(k + 2),
        ];
        let mut f = [0.0; ND];
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = w[0] * p[0][i] + w[1] * p[1][i] + w[2] * p[2][i] + w[3] * p[3][i];
        }
        f
    }

    /// The matrices the step at the same phase one lag earlier ended with, when this step's
    /// prediction ([`Self::predict`]) is a periodic one.
    pub(super) fn lagged_matrices(&self) -> Option<&Matrices> {
        let lag = self.lag.filter(|_| self.periodic_used)?;
        // The step ending at t_{n+1} − T is T − 1 steps before the last.
        let k = (lag - 1.0).round() as usize;
        Some(&self.matrices[(self.len - 1 - k) % CAP])
    }

    /// Keeps the matrices the last step ([`Self::push`]) ended with.
    pub(super) fn keep_matrices(&mut self, m: Matrices) {
        self.matrices[(self.len - 1) % CAP] = m;
    }

    /// The force to start the next step's iterations from.
    pub(super) fn predict(&mut self) -> [f64; ND] {
        let nd = self.nd;
        let (f, f1, f2) = (*self.back(0), *self.back(1), *self.back(2));
        for i in 0..nd {
            self.quadratic[i] = 3.0 * (f[i] - f1[i]) + f2[i];
        }
        self.periodic = None;
        self.extrapolated = None;
        if let Some(lag) = self.lag {
            // f(t_{n+1} − T) − f(t_n − T): T − 1 and T steps before the last.
            let (a, b) = (self.back_at(lag - 1.0), self.back_at(lag));
            let mut g = [0.0; ND];
            for i in 0..nd {
                g[i] = f[i] + (a[i] - b[i]);
            }
            self.periodic = Some(g);
            // The same increment two lags back, where the ring holds it.
            if 2.0 * lag + 3.0 < CAP as f64 && (self.len as f64) > 2.0 * lag + 4.0 {
                let (a2, b2) = (self.back_at(2.0 * lag - 1.0), self.back_at(2.0 * lag));
                let mut e = [0.0; ND];
                for i in 0..nd {
                    e[i] = f[i] + 2.0 * (a[i] - b[i]) - (a2[i] - b2[i]);
                }
                self.extrapolated = Some(e);
            }
        }
        // The prediction of least average error, the quadratic one on ties.
        let mut best = (self.score[0], None);
        for (k, p) in [(1, self.periodic), (2, self.extrapolated)] {
            if let (Some(p), Some(s)) = (p, self.score[k])
                && best.0.is_some_and(|b| s < b)
            {
                best = (Some(s), Some(p));
            }
        }
        let chosen = best.1;
        self.periodic_used = chosen.is_some();
        chosen.unwrap_or(self.quadratic)
    }

    /// The step's accepted force f: scores the predictions made for it, then learns it.
    pub(super) fn push(&mut self, f: [f64; ND]) {
        let error = |p: &[f64; ND]| {
            (0..self.nd)
                .map(|i| ((f[i] - p[i]) * self.inv_scale[i]).abs())
                .fold(0.0, f64::max)
        };
        let average = |old: Option<f64>, e: f64| match old {
            Some(a) => SCORE_MEMORY * a + (1.0 - SCORE_MEMORY) * e,
            None => e,
        };
        self.score[0] = Some(average(self.score[0], error(&self.quadratic)));
        if let Some(p) = self.periodic {
            self.score[1] = Some(average(self.score[1], error(&p)));
        }
        if let Some(p) = self.extrapolated {
            self.score[2] = Some(average(self.score[2], error(&p)));
        }
        let last = *self.back(0);
        let mut d = [0.0; ND];
        for i in 0..self.nd {
            d[i] = (f[i] - last[i]) * self.inv_scale[i];
        }
        self.forces[self.len % CAP] = f;
        let c = Self::column(self.len);
        for (row, d) in self.increments.iter_mut().zip(d) {
            row[c] = d;
            row[c + CAP] = d;
        }
        self.len += 1;
        self.learn_lag(&d);
    }

    /// Updates the whole lags' mismatch with the newest increment d and, every
    /// `REFINE_EVERY` steps, the fractional lag.
    fn learn_lag(&mut self, d: &[f64; ND]) {
        if self.len < MAX_LAG + 2 {
            return;
        }
        // Per lag the sum over the DOFs in DOF order, as one sequential sum per lag would
        // form it (the same bits), but across lags; the DOFs past nd add zeros.
        let c = Self::column(self.len - 1);
        let mut s = [0.0; MAX_LAG + 2];
        for (row, &di) in self.increments[..self.nd].iter().zip(d) {
            let old = &row[c..c + MAX_LAG + 2];
            for (s, o) in s[MIN_LAG - 1..].iter_mut().zip(&old[MIN_LAG - 1..]) {
                *s += (di - o) * (di - o);
            }
        }
        for (m, s) in self.mismatch[MIN_LAG - 1..]
            .iter_mut()
            .zip(&s[MIN_LAG - 1..])
        {
            *m = LAG_MEMORY * *m + s;
        }
        if self.len < REFINE_WINDOW + MAX_LAG + 8 || !self.len.is_multiple_of(REFINE_EVERY) {
            return;
        }
        // The whole lag of least mismatch (the first of equals); a parabola through its
        // neighbours starts the refinement when the estimate is not near it already.
        let best = (MIN_LAG..=MAX_LAG)
            .min_by(|&a, &b| self.mismatch[a].total_cmp(&self.mismatch[b]))
            .unwrap_or(MIN_LAG);
        let start = match self.lag {
            Some(t) if (t - best as f64).abs() <= 0.5 => t,
            _ => {
                let [a, b, c] = [
                    self.mismatch[best - 1],
                    self.mismatch[best],
                    self.mismatch[best + 1],
                ];
                best as f64 + vertex(a, b, c, 1.0).clamp(-0.5, 0.5)
            }
        };
        let h = REFINE_SPACING;
        let [a, b, c] = [start - h, start, start + h].map(|t| self.lagged_mismatch(t));
        let t = start + vertex(a, b, c, h).clamp(-2.0 * h, 2.0 * h);
        self.lag = Some(t.clamp(MIN_LAG as f64, MAX_LAG as f64));
    }

    /// Σ over the last `REFINE_WINDOW` steps of the squared scaled difference between each
    /// step's increment and the interpolated increment `lag` steps before it.
    fn lagged_mismatch(&self, lag: f64) -> f64 {
        let mut sum = 0.0;
        // The step ending j − 1 steps before the last: its increment against
        // f(t − T) − f(t − h − T), the interpolated forces lag + j − 1 and lag + j back.
        let mut later = self.back_at(lag);
        for j in 1..=REFINE_WINDOW {
            let earlier = self.back_at(lag + j as f64);
            let c = Self::column(self.len - j);
            for i in 0..self.nd {
                let r = self.increments[i][c] - (later[i] - earlier[i]) * self.inv_scale[i];
                sum += r * r;
            }
            later = earlier;
        }
        sum
    }
}

/// The offset from the middle point of the vertex of the parabola through (−h, a), (0, b),
/// (h, c); 0 when it is not a minimum.
fn vertex(a: f64, b: f64, c: f64, h: f64) -> f64 {
    let curvature = a - 2.0 * b + c;
    if curvature > 0.0 {
        0.5 * h * (a - c) / curvature
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Runs `signal(n)` through a history of one DOF (scale 1) for `steps` steps, and returns
    /// the history with, per step, the prediction made for it.
    fn run(signal: impl Fn(f64) -> f64, steps: usize) -> (ForceHistory, Vec<f64>) {
        let mut h = ForceHistory::new(1, &[1.0]);
        h.start([signal(0.0); ND]);
        let mut predictions = Vec::new();
        for n in 1..=steps {
            predictions.push(h.predict()[0]);
            let mut f = [0.0; ND];
            f[0] = signal(n as f64);
            h.push(f);
            let mut m = Matrices::default();
            m.newton[0][0] = n as f64;
            h.keep_matrices(m);
        }
        (h, predictions)
    }

    #[test]
    // The step index marks the matrices: exact equality is the claim.
    #[allow(clippy::float_cmp)]
    fn a_periodic_history_is_predicted_from_a_matching_lag() {
        // A tone and its second harmonic, period 26.32 steps (ωh = 0.24, the limit cycle of
        // case 0 of the built-in 18 m curve): the quadratic extrapolation is off by about
        // (ωh)³ of the amplitude; the lag found is a multiple of the period and the periodic
        // prediction is within the interpolation's error, far below it.
        let period = 26.32;
        let w = 2.0 * PI / period;
        let signal = |n: f64| (w * n).sin() + 0.3 * (2.0 * w * n + 1.0).cos();
        let (mut h, predictions) = run(signal, 1000);
        let lag = h.lag.expect("a lag");
        let multiple = (lag / period).round();
        assert!(multiple >= 1.0, "{lag}");
        assert!(
            (lag - multiple * period).abs() < 2e-3,
            "lag {lag} vs {period}"
        );
        let quadratic = (990..1000)
            .map(|n| {
                (3.0 * (signal(n as f64 - 1.0) - signal(n as f64 - 2.0)) + signal(n as f64 - 3.0)
                    - signal(n as f64))
                .abs()
            })
            .fold(0.0, f64::max);
        let periodic = (990..1000)
            .map(|n| (predictions[n - 1] - signal(n as f64)).abs())
            .fold(0.0, f64::max);
        assert!(quadratic > 5e-3, "{quadratic}");
        assert!(periodic < 1e-2 * quadratic, "{periodic} vs {quadratic}");
        // The matrices handed out are those of the step ending one lag before the next.
        h.predict();
        let m = h.lagged_matrices().expect("periodic start");
        assert_eq!(m.newton[0][0], 1001.0 - lag.round());
    }

    #[test]
    // The across-lag update claims the same bits as the per-lag sums: exact equality.
    #[allow(clippy::float_cmp)]
    fn the_lag_mismatch_is_the_weighted_sum_of_the_squared_increment_differences() {
        // S_L recomputed from the definition, Σ_j λ^j |d_{n−j} − d_{n−j−L}|² over the steps
        // since the update starts, each step's DOF sum in DOF order, from increments formed
        // here (two DOFs of different scales, past the ring's wrap-around).
        let (scale, steps) = ([2.0, 0.5], 700);
        let f = |n: usize| {
            [
                (0.3 * n as f64).sin(),
                (0.11 * n as f64).cos() + 1e-3 * n as f64,
            ]
        };
        let mut h = ForceHistory::new(2, &scale);
        let mut start = [0.0; ND];
        start[..2].copy_from_slice(&f(0));
        h.start(start);
        let mut d = vec![[0.0; 2]];
        for n in 1..=steps {
            let mut g = [0.0; ND];
            g[..2].copy_from_slice(&f(n));
            h.push(g);
            let (a, b) = (f(n), f(n - 1));
            d.push([(a[0] - b[0]) / scale[0], (a[1] - b[1]) / scale[1]]);
        }
        // Step n is the history's n + 3rd force (after its start's three): the update runs
        // from the step that fills MAX_LAG + 2 of them, against zero increments before step 1.
        let first = MAX_LAG + 2 - 3;
        for lag in MIN_LAG - 1..=MAX_LAG + 1 {
            let mut want = 0.0;
            for n in first..=steps {
                let e = |i: usize| {
                    let old = if n >= lag { d[n - lag][i] } else { 0.0 };
                    (d[n][i] - old) * (d[n][i] - old)
                };
                want = LAG_MEMORY * want + (e(0) + e(1));
            }
            assert_eq!(h.mismatch[lag], want, "lag {lag}");
        }
    }

    #[test]
    // The quadratic prediction is returned as formed: exact equality is the claim.
    #[allow(clippy::float_cmp)]
    fn a_growing_oscillation_keeps_the_quadratic_prediction() {
        // Growth by 2 % per step (about 70 % per period): the same phase one lag earlier
        // lags the growth, the quadratic extrapolation follows it.
        let w = 2.0 * PI / 26.32;
        let signal = |n: f64| (0.02 * n).exp() * (w * n).sin();
        let (mut h, _) = run(signal, 400);
        assert!(h.lag.is_some());
        let g = h.predict();
        assert!(h.lagged_matrices().is_none());
        let s = |k: f64| signal(400.0 - k);
        assert_eq!(g[0], 3.0 * (s(0.0) - s(1.0)) + s(2.0));
    }
}
