//! Where the open-loop eigenvalue loci cross the real axis beyond +1 (docs/design.md,
//! "The loop", step 6).
//!
//! A frequency at which an eigenvalue λ_j(ω) of G(ω) is real and greater than one is a
//! possible squeal frequency (generalised Nyquist criterion, positive feedback; paper
//! Sect. 3). The loci are sampled on an adaptive grid:
//!
//! 1. a coarse logarithmic grid (`points_per_decade`), plus seeds at every pole of G: the
//!    wheel's natural frequencies and those of the wheel held by the Hertz springs at the
//!    contacts (the zeros of det Y_nn, where a mode with a normal component at a contact is
//!    stiffened — the paper's shift of squeal above the natural frequency), each at
//!    ω_p (1 + k ζ_p) for a few k so that a half-power band is sampled however light the
//!    damping; these matrices are all known before any is solved, so their eigenvalues are
//!    found [`LANES`] at a time in SIMD lanes ([`eigenvalues_lanes`]; the refinement's and
//!    the narrowing's one by one, [`eigenvalues`]);
//! 2. eigenvalues matched between neighbouring samples by distance (greedy over the n²
//!    pairs); an interval is halved while a matched eigenvalue moves by more than
//!    `max_relative_change · (1 + |λ|)` or its match is ambiguous (loci of no interest, that
//!    stay below 0.5 in modulus, are exempt);
//! 3. every sign change of Im λ_j with Re λ_j possibly above one is narrowed to
//!    `frequency_tolerance_hz` (regula falsi, Illinois variant: [`bisect`]) and kept if
//!    Re λ_j > 1 there.
//!
//! This frequency scan of one case ([`scan`]) is not the Monte Carlo over cases that the
//! `squeal sweep` command runs ([`crate::Study`]).

use crate::eig_lanes::{LANES, eigenvalues_lanes};
use crate::eig_small::{MAX_N, SmallMat, abs, eigenvalues};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

/// Tuning knobs of the frequency scan.
#[derive(Debug, Clone, PartialEq)]
pub struct ScanParams {
    /// Density of the coarse logarithmic grid.
    pub points_per_decade: usize,
    /// Seeds around each pole at ω_p (1 + k ζ_p) for these k.
    pub pole_offsets: Vec<f64>,
    /// Halve an interval while a locus moves more than this times (1 + |λ|).
    pub max_relative_change: f64,
    /// Smallest interval the refinement creates, Hz.
    pub min_interval_hz: f64,
    /// Width to which the bracket of a crossing is narrowed, Hz.
    pub frequency_tolerance_hz: f64,
    /// Upper bound on evaluations of G per case (the scan reports when it is reached).
    pub max_evaluations: usize,
}

impl Default for ScanParams {
    fn default() -> Self {
        Self {
            points_per_decade: 100,
            pole_offsets: vec![-3.0, -1.0, -0.3, 0.0, 0.3, 1.0, 3.0],
            max_relative_change: 0.15,
            min_interval_hz: 1e-3,
            frequency_tolerance_hz: 0.01,
            max_evaluations: 40_000,
        }
    }
}

/// A pole of the open loop, used to seed the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// Natural frequency, rad/s.
    pub omega_rad_s: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
}

/// A crossing of the real axis beyond +1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Re λ at the crossing.
    pub re_lambda: f64,
    /// +1 if Im λ falls through zero as frequency rises (the direction of an isolated lightly
    /// damped resonance: a destabilising encirclement of +1), −1 if it rises. By the
    /// generalised Nyquist criterion the sum of the senses over a scan that covers every
    /// pole of G is the number of unstable closed-loop poles with positive frequency.
    pub sense: i8,
}

/// What a scan found and what it cost.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScanOutcome {
    /// Crossings, by rising frequency.
    pub crossings: Vec<Crossing>,
    /// Evaluations of G.
    pub evaluations: usize,
    /// Frequencies (Hz) where G could not be formed (exactly singular), skipped.
    pub skipped: usize,
    /// True if `max_evaluations` stopped the refinement somewhere.
    pub truncated: bool,
}

/// Eigenvalues of G at one frequency: n values.
#[derive(Debug, Clone, Copy)]
struct Sample {
    f: f64,
    n: usize,
    lam: [C; MAX_N],
}

/// The frequency scan over [f_min, f_max] Hz for an open loop `g(ω) -> Option<(G, n)>`.
pub fn scan<F>(
    mut g: F,
    f_min_hz: f64,
    f_max_hz: f64,
    poles: &[Pole],
    params: &ScanParams,
) -> ScanOutcome
where
    F: FnMut(f64) -> Option<(SmallMat, usize)>,
{
    let mut out = ScanOutcome::default();
    // The coarse grid is known in advance: its matrices are solved [`LANES`] at a time.
    let grid = initial_grid(f_min_hz, f_max_hz, poles, params);
    let mut samples: Vec<Sample> = Vec::with_capacity(grid.len());
    // One group for the whole grid (`solve_into` empties it): not zeroed per chunk.
    let mut group = Group::default();
    for chunk in grid.chunks(LANES) {
        for &f in chunk {
            out.evaluations += 1;
            if let Some((m, n)) = g(2.0 * PI * f) {
                group.push(f, m, n, &mut samples);
            }
        }
        group.solve_into(&mut samples);
    }
    // Not formed (singular) or not finite.
    out.skipped = grid.len() - samples.len();
    let mut eval = |f: f64, out: &mut ScanOutcome| -> Option<Sample> {
        out.evaluations += 1;
        let (m, n) = g(2.0 * PI * f)?;
        let mut work = m;
        let mut lam = [C::new(0.0, 0.0); MAX_N];
        let ok = eigenvalues(&mut work, n, &mut lam);
        finish_sample(f, &m, n, lam, ok)
    };
    for pair in samples.windows(2) {
        let mut stack = vec![(pair[0], pair[1])];
        while let Some((a, b)) = stack.pop() {
            let m = match_eigenvalues(&a, &b);
            if b.f - a.f > params.min_interval_hz && needs_refinement(&a, &b, &m, params) {
                if out.evaluations >= params.max_evaluations {
                    out.truncated = true;
                } else if let Some(mid) = eval(0.5 * (a.f + b.f), &mut out) {
                    stack.push((mid, b));
                    stack.push((a, mid));
                    continue;
                } else {
                    out.skipped += 1;
                }
            }
            for (j, &k) in m.iter().enumerate().take(a.n) {
                let (la, lb) = (a.lam[j], b.lam[k]);
                if (la.im > 0.0) != (lb.im > 0.0)
                    && la.re.max(lb.re) > 0.5
                    && let Some(c) = bisect(&mut eval, &mut out, a.f, la, b.f, lb, params)
                {
                    out.crossings.push(c);
                }
            }
        }
    }
    out.crossings
        .sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
    out
}

/// Up to [`LANES`] matrices of the coarse grid, of one size, waiting for their eigenvalues.
#[derive(Default)]
struct Group {
    f: [f64; LANES],
    m: [SmallMat; LANES],
    n: usize,
    len: usize,
}

impl Group {
    /// Adds G = `m` (n×n) at f; a matrix of another size first flushes the group (not seen:
    /// a case's loop has one size).
    fn push(&mut self, f: f64, m: SmallMat, n: usize, samples: &mut Vec<Sample>) {
        if self.len > 0 && n != self.n {
            self.solve_into(samples);
        }
        (self.f[self.len], self.m[self.len], self.n) = (f, m, n);
        self.len += 1;
    }

    /// Solves the group ([`eigenvalues_lanes`]) and appends its samples with finite
    /// eigenvalues, in order; empties it.
    fn solve_into(&mut self, samples: &mut Vec<Sample>) {
        if self.len == 0 {
            return;
        }
        let mut lam = [[C::new(0.0, 0.0); MAX_N]; LANES];
        let mut ok = [false; LANES];
        eigenvalues_lanes(&self.m[..self.len], self.n, &mut lam, &mut ok);
        for k in 0..self.len {
            samples.extend(finish_sample(self.f[k], &self.m[k], self.n, lam[k], ok[k]));
        }
        self.len = 0;
    }
}

/// The sample at f from the eigenvalues `lam` of G = `m` (n×n), or from faer's when the
/// small solver did not converge (`ok` false); `None` if they are not finite.
fn finish_sample(f: f64, m: &SmallMat, n: usize, mut lam: [C; MAX_N], ok: bool) -> Option<Sample> {
    if !ok {
        let mat = faer::Mat::<C>::from_fn(n, n, |i, j| m[i][j]);
        for (k, v) in mat.eigenvalues().ok()?.into_iter().enumerate() {
            lam[k] = v;
        }
    }
    lam[..n]
        .iter()
        .all(|v| v.is_finite())
        .then_some(Sample { f, n, lam })
}

/// Eigenvalue loci on a grid of frequencies (Hz): for each frequency the n eigenvalues of G,
/// ordered so that column j follows one locus (nearest-neighbour matching from sample to
/// sample, as in the scan). Frequencies where G cannot be formed are left out.
pub fn loci<F>(mut g: F, frequencies_hz: &[f64]) -> Vec<(f64, Vec<C>)>
where
    F: FnMut(f64) -> Option<(SmallMat, usize)>,
{
    let mut out: Vec<(f64, Vec<C>)> = Vec::with_capacity(frequencies_hz.len());
    let mut prev: Option<Sample> = None;
    for &f in frequencies_hz {
        let Some((mut m, n)) = g(2.0 * PI * f) else {
            continue;
        };
        let mut lam = [C::new(0.0, 0.0); MAX_N];
        if !eigenvalues(&mut m, n, &mut lam) {
            continue;
        }
        let mut s = Sample { f, n, lam };
        if let Some(p) = &prev {
            let m = match_eigenvalues(p, &s);
            let mut ordered = s.lam;
            for (i, &j) in m.iter().enumerate().take(n) {
                ordered[i] = s.lam[j];
            }
            s.lam = ordered;
        }
        out.push((f, s.lam[..n].to_vec()));
        prev = Some(s);
    }
    out
}

fn initial_grid(f_min: f64, f_max: f64, poles: &[Pole], params: &ScanParams) -> Vec<f64> {
    let decades = (f_max / f_min).log10();
    let n = ((decades * params.points_per_decade as f64).ceil() as usize).max(2);
    let mut grid: Vec<f64> = (0..=n)
        .map(|i| f_min * (f_max / f_min).powf(i as f64 / n as f64))
        .collect();
    for p in poles {
        let f = p.omega_rad_s / (2.0 * PI);
        for k in &params.pole_offsets {
            let fk = f * (1.0 + k * p.damping_ratio);
            if fk > f_min && fk < f_max {
                grid.push(fk);
            }
        }
    }
    grid.sort_by(f64::total_cmp);
    grid.dedup_by(|a, b| (*a - *b).abs() < 0.25 * params.min_interval_hz);
    grid
}

/// For each eigenvalue of `a`, the index of its partner in `b` (greedy by distance): the
/// closest free pair is taken first, ties to the lower (i, j) in row order — the order a
/// stable sort of the n² distances would give (tested equal to the sort). Each row keeps
/// its closest free column (the first on ties), so a pass compares n row minima and only
/// the rows that lost their column to the pass look again (no allocation, no sort; the
/// n full passes over the n² pairs before cost 7 % of a rigid-rail sweep).
fn match_eigenvalues(a: &Sample, b: &Sample) -> [usize; MAX_N] {
    let n = a.n;
    let mut d = [[0.0f64; MAX_N]; MAX_N];
    for i in 0..n {
        for j in 0..n {
            d[i][j] = (a.lam[i] - b.lam[j]).norm_sqr();
        }
    }
    let mut used = [false; MAX_N];
    // The closest free column of row i, the first on ties.
    let closest = |row: &[f64; MAX_N], used: &[bool; MAX_N]| -> usize {
        let mut best = usize::MAX;
        for j in (0..n).filter(|&j| !used[j]) {
            if best == usize::MAX || row[j].total_cmp(&row[best]).is_lt() {
                best = j;
            }
        }
        best
    };
    let mut best = [usize::MAX; MAX_N];
    for i in 0..n {
        best[i] = closest(&d[i], &used);
    }
    // The usual case between neighbouring samples: the rows' closest columns are distinct.
    // Then the greedy gives every row its own (no row can lose its column to another), so
    // the passes below are skipped.
    if n == b.n && (0..n).all(|i| (0..i).all(|k| best[k] != best[i])) {
        return best;
    }
    let mut m = [usize::MAX; MAX_N];
    for _ in 0..n.min(b.n) {
        // The free row whose closest free column is nearest, the first on ties.
        let mut pick = usize::MAX;
        for i in (0..n).filter(|&i| m[i] == usize::MAX && best[i] != usize::MAX) {
            if pick == usize::MAX || d[i][best[i]].total_cmp(&d[pick][best[pick]]).is_lt() {
                pick = i;
            }
        }
        if pick == usize::MAX {
            break;
        }
        let j = best[pick];
        m[pick] = j;
        used[j] = true;
        for i in 0..n {
            if m[i] == usize::MAX && best[i] == j {
                best[i] = closest(&d[i], &used);
            }
        }
    }
    m
}

fn needs_refinement(a: &Sample, b: &Sample, m: &[usize; MAX_N], params: &ScanParams) -> bool {
    (0..a.n).any(|i| {
        let (la, lb) = (a.lam[i], b.lam[m[i]]);
        let d = abs(lb - la);
        let (na, nb) = (abs(la), abs(lb));
        if na.max(nb) + d < 0.5 {
            return false;
        }
        if d > params.max_relative_change * (1.0 + na.min(nb)) {
            return true;
        }
        // Ambiguous: another eigenvalue of b nearly as close.
        (0..b.n)
            .filter(|&j| j != m[i])
            .any(|j| abs(b.lam[j] - la) < 2.0 * d)
    })
}

/// Narrows a sign change of Im λ on [fa, fb] to `frequency_tolerance_hz` by regula falsi
/// with the Illinois modification (Dowell & Jarratt, BIT 11, 1971): the next sample is where
/// the chord of Im λ between the bracket's ends crosses zero, and the value of an end kept
/// twice in a row is halved, so that both ends close in (superlinearly on a smooth Im λ,
/// where plain bisection gains one bit per evaluation). The sample is kept at least a
/// quarter of the tolerance inside the bracket, so that every step shrinks it and a root
/// next to an end is bracketed to within the tolerance in one more sample. The tracked
/// eigenvalue at each sample is the one nearest the chord between the bracket's values at
/// that point. The crossing is the chord's zero in the final bracket, as before (it was
/// bisected to the same width: crossing frequencies agree to well within the tolerance).
#[allow(clippy::too_many_arguments)]
fn bisect<E>(
    eval: &mut E,
    out: &mut ScanOutcome,
    mut fa: f64,
    mut la: C,
    mut fb: f64,
    mut lb: C,
    params: &ScanParams,
) -> Option<Crossing>
where
    E: FnMut(f64, &mut ScanOutcome) -> Option<Sample>,
{
    let sense = if lb.im < la.im { 1 } else { -1 };
    let tol = params.frequency_tolerance_hz;
    // Im λ at the ends as the chord sees them (halved by the Illinois rule).
    let (mut ya, mut yb) = (la.im, lb.im);
    // Which end the previous step kept: −1 a, +1 b, 0 none yet.
    let mut kept = 0i8;
    for _ in 0..60 {
        if fb - fa <= tol {
            break;
        }
        let t = chord_zero(ya, yb);
        let margin = 0.25 * tol / (fb - fa);
        let t = t.clamp(margin, 1.0 - margin);
        let fm = fa + t * (fb - fa);
        let Some(s) = eval(fm, out) else { break };
        let guess = la + (lb - la) * t;
        let lm = *s.lam[..s.n]
            .iter()
            .min_by(|x, y| abs(**x - guess).total_cmp(&abs(**y - guess)))?;
        if (lm.im > 0.0) == (la.im > 0.0) {
            (fa, la, ya) = (fm, lm, lm.im);
            if kept == 1 {
                yb *= 0.5;
            }
            kept = 1;
        } else {
            (fb, lb, yb) = (fm, lm, lm.im);
            if kept == -1 {
                ya *= 0.5;
            }
            kept = -1;
        }
    }
    let t = chord_zero(la.im, lb.im);
    let re = la.re + t * (lb.re - la.re);
    (re > 1.0).then_some(Crossing {
        frequency_hz: fa + t * (fb - fa),
        re_lambda: re,
        sense,
    })
}

/// Where the chord from (0, ya) to (1, yb) crosses zero, for ya and yb of opposite signs (or
/// one zero); ½ when both are zero.
fn chord_zero(ya: f64, yb: f64) -> f64 {
    if (ya - yb).abs() > 0.0 {
        ya / (ya - yb)
    } else {
        0.5
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 1×1 "loop" g(ω) = D iω ω_n... with a known crossing: the single-DOF loop
    /// g = K φ² iω / (ω_n² − ω² + 2iζω_nω) is real at ω_n with value K φ²/(2ζω_n).
    fn single_dof(
        gain: f64,
        fn_hz: f64,
        zeta: f64,
    ) -> impl FnMut(f64) -> Option<(SmallMat, usize)> {
        move |w| {
            let wn = 2.0 * PI * fn_hz;
            let y = C::new(0.0, w) / C::new(wn * wn - w * w, 2.0 * zeta * wn * w);
            let mut m = [[C::new(0.0, 0.0); MAX_N]; MAX_N];
            m[0][0] = y * gain * 2.0 * zeta * wn;
            Some((m, 1))
        }
    }

    #[test]
    fn finds_the_single_dof_crossing_at_the_natural_frequency() {
        for (fn_hz, zeta) in [(530.0, 1e-3), (1420.0, 1e-4), (3600.0, 2e-2)] {
            let poles = [Pole {
                omega_rad_s: 2.0 * PI * fn_hz,
                damping_ratio: zeta,
            }];
            let out = scan(
                single_dof(1.3, fn_hz, zeta),
                100.0,
                5000.0,
                &poles,
                &ScanParams::default(),
            );
            assert_eq!(out.crossings.len(), 1, "{out:?}");
            let c = out.crossings[0];
            assert!((c.frequency_hz - fn_hz).abs() < 0.01, "{c:?}");
            assert!((c.re_lambda - 1.3).abs() < 1e-3, "{c:?}");
            let below = scan(
                single_dof(0.9, fn_hz, zeta),
                100.0,
                5000.0,
                &poles,
                &ScanParams::default(),
            );
            assert!(below.crossings.is_empty());
        }
    }

    /// The selection passes give the matching of the greedy over the stably sorted n² pairs
    /// (the definition), including ties (repeated eigenvalues).
    #[test]
    fn matching_by_selection_equals_the_greedy_over_sorted_pairs() {
        let mut state = 7u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // Few distinct values, so that ties occur.
            ((state >> 33) % 5) as f64 - 2.0
        };
        for n in 1..=MAX_N {
            for _ in 0..500 {
                let mut sample = || {
                    let mut lam = [C::new(0.0, 0.0); MAX_N];
                    for v in lam.iter_mut().take(n) {
                        *v = C::new(next(), next());
                    }
                    Sample { f: 0.0, n, lam }
                };
                let (a, b) = (sample(), sample());
                let mut pairs: Vec<(f64, usize, usize)> = (0..n)
                    .flat_map(|i| (0..n).map(move |j| (i, j)))
                    .map(|(i, j)| ((a.lam[i] - b.lam[j]).norm_sqr(), i, j))
                    .collect();
                pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
                let mut expect = [usize::MAX; MAX_N];
                let mut used = [false; MAX_N];
                for (_, i, j) in pairs {
                    if expect[i] == usize::MAX && !used[j] {
                        expect[i] = j;
                        used[j] = true;
                    }
                }
                assert_eq!(match_eigenvalues(&a, &b), expect);
            }
        }
    }

    #[test]
    fn finds_a_light_resonance_without_a_seed() {
        // No pole seeds: the coarse grid plus refinement must still find a zeta = 1e-3 peak
        // (its locus passes the grid with a large jump that triggers refinement) as long as
        // a coarse sample falls inside the circle's reach, here within a few bandwidths.
        let out = scan(
            single_dof(50.0, 1234.5, 1e-3),
            100.0,
            5000.0,
            &[],
            &ScanParams::default(),
        );
        assert_eq!(out.crossings.len(), 1, "{out:?}");
        assert!((out.crossings[0].frequency_hz - 1234.5).abs() < 0.01);
    }
}
