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
//!    found [`LANES`] at a time in SIMD lanes ([`eigenvalues_lanes`]; so are the
//!    refinement's and the narrowing's below, gathered across the case's intervals and
//!    brackets; a batch of fewer than four goes one at a time, [`eigenvalues`]);
//! 2. eigenvalues matched between neighbouring samples by distance (greedy over the n²
//!    pairs); an interval is halved while a matched eigenvalue moves by more than
//!    `max_relative_change · (1 + |λ|)` or its match is ambiguous (loci of no interest, that
//!    stay below 0.5 in modulus, are exempt);
//! 3. every sign change of Im λ_j with Re λ_j possibly above one is narrowed to
//!    `frequency_tolerance_hz` (regula falsi, Illinois variant: [`Bracket`], all of a case's
//!    brackets in lock-step) and kept if Re λ_j > 1 there.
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

/// Eigenvalues of G at one frequency: n values, and their magnitudes (each read by the two
/// intervals the sample bounds).
#[derive(Debug, Clone, Copy)]
struct Sample {
    f: f64,
    n: usize,
    lam: [C; MAX_N],
    mag: [f64; MAX_N],
}

impl Sample {
    fn new(f: f64, n: usize, lam: [C; MAX_N]) -> Self {
        let mag = std::array::from_fn(|k| if k < n { abs(lam[k]) } else { 0.0 });
        Self { f, n, lam, mag }
    }
}

/// The frequency scan over [f_min, f_max] Hz for an open loop `g(ω, G) -> Option<n>` that
/// forms G(ω) (n×n) in the leading block of the matrix it is given (in the eigensolver's
/// batch: no copy), `None` where it cannot be formed.
///
/// Every eigensolve goes through a [`Batch`] of up to [`LANES`] matrices solved in SIMD lanes:
/// the coarse grid in chunks; the refinement as a work list of intervals, whose midpoints
/// are gathered from all pending intervals of the case (each interval's refinement depends on
/// its own two samples only, so the order does not change which frequencies are sampled);
/// the regula falsi of all the case's crossings in lock-step, one trial point of each open
/// bracket per round (each bracket's sequence depends on its own samples only). A lane's
/// eigenvalues depend on its own matrix only ([`eigenvalues_lanes`]), so the scan's result
/// does not depend on which matrices share a batch.
pub fn scan<F>(
    mut g: F,
    f_min_hz: f64,
    f_max_hz: f64,
    poles: &[Pole],
    params: &ScanParams,
) -> ScanOutcome
where
    F: FnMut(f64, &mut SmallMat) -> Option<usize>,
{
    let mut out = ScanOutcome::default();
    let grid = initial_grid(f_min_hz, f_max_hz, poles, params);
    let mut samples: Vec<Sample> = Vec::with_capacity(grid.len());
    // One batch for the whole scan (`solve` empties it): not zeroed per chunk.
    let mut batch = Batch::default();
    for chunk in grid.chunks(LANES) {
        for &f in chunk {
            out.evaluations += 1;
            batch.push(f, 0, |m| g(2.0 * PI * f, m));
        }
        batch.solve(|_, s| samples.extend(s));
    }
    // Not formed (singular) or not finite.
    out.skipped = grid.len() - samples.len();
    let mut brackets = refine(&mut g, &mut batch, samples, params, &mut out);
    narrow(&mut g, &mut batch, &mut brackets, params, &mut out);
    out.crossings = brackets.iter().filter_map(Bracket::crossing).collect();
    out.crossings
        .sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
    out
}

/// The refinement of the grid's intervals (step 2): each interval is halved while
/// [`needs_refinement`] says so (down to `min_interval_hz`, within `max_evaluations`). Returns
/// the brackets of the sign changes of Im λ in the final intervals, by rising frequency.
fn refine<F>(
    g: &mut F,
    batch: &mut Batch,
    mut samples: Vec<Sample>,
    params: &ScanParams,
    out: &mut ScanOutcome,
) -> Vec<Bracket>
where
    F: FnMut(f64, &mut SmallMat) -> Option<usize>,
{
    // Intervals still to be judged, a stack of indices into `samples` (which the midpoints
    // join), and the brackets found in the final ones with their interval's start.
    let mut pending: Vec<(usize, usize)> = (1..samples.len()).rev().map(|k| (k - 1, k)).collect();
    let mut brackets: Vec<(f64, Bracket)> = Vec::new();
    // The intervals whose midpoints are in the batch, by tag.
    let mut halved: Vec<(usize, usize, [usize; MAX_N])> = Vec::with_capacity(LANES);
    loop {
        while batch.len < LANES
            && let Some((ia, ib)) = pending.pop()
        {
            let (a, b) = (&samples[ia], &samples[ib]);
            let d2 = distances(a, b);
            let m = match_by_distances(&d2, a.n, b.n);
            if b.f - a.f > params.min_interval_hz && needs_refinement(a, b, &m, &d2, params) {
                if out.evaluations >= params.max_evaluations {
                    out.truncated = true;
                } else {
                    out.evaluations += 1;
                    let f = 0.5 * (a.f + b.f);
                    if batch.push(f, halved.len(), |m| g(2.0 * PI * f, m)) {
                        halved.push((ia, ib, m));
                        continue;
                    }
                    out.skipped += 1;
                }
            }
            sign_changes(a, b, &m, &mut brackets);
        }
        if batch.len == 0 {
            break;
        }
        batch.solve(|tag, mid| {
            let (ia, ib, m) = halved[tag];
            match mid {
                Some(mid) => {
                    let im = samples.len();
                    samples.push(mid);
                    pending.push((im, ib));
                    pending.push((ia, im));
                }
                None => {
                    out.skipped += 1;
                    sign_changes(&samples[ia], &samples[ib], &m, &mut brackets);
                }
            }
        });
        halved.clear();
    }
    // Stable: the brackets of one interval stay in locus order.
    brackets.sort_by(|x, y| x.0.total_cmp(&y.0));
    brackets.into_iter().map(|(_, b)| b).collect()
}

/// Appends the brackets of the interval [a, b] (matching `m`): every sign change of Im λ
/// with Re λ possibly above one (above ½ at an end), tagged with the interval's start.
fn sign_changes(a: &Sample, b: &Sample, m: &[usize; MAX_N], brackets: &mut Vec<(f64, Bracket)>) {
    for (j, &k) in m.iter().enumerate().take(a.n) {
        let (la, lb) = (a.lam[j], b.lam[k]);
        if (la.im > 0.0) != (lb.im > 0.0) && la.re.max(lb.re) > 0.5 {
            brackets.push((a.f, Bracket::new(a.f, la, b.f, lb)));
        }
    }
}

/// Matrices a batch solves in lanes rather than one at a time: eight lanes cost about as
/// much as three or four single solves (criterion, docs/performance.md), the step being
/// latency-bound whatever the number of lanes in use.
const LANES_WORTH: usize = 4;

/// Up to [`LANES`] matrices G(2πf) waiting for their eigenvalues, each with its caller's tag.
#[derive(Default)]
struct Batch {
    f: [f64; LANES],
    m: [SmallMat; LANES],
    n: [usize; LANES],
    tag: [usize; LANES],
    len: usize,
}

impl Batch {
    /// Adds G at f, formed in place by `form` (which returns its size n, or `None`: then
    /// nothing is added and the result is false); at most [`LANES`] before [`Self::solve`].
    fn push(
        &mut self,
        f: f64,
        tag: usize,
        form: impl FnOnce(&mut SmallMat) -> Option<usize>,
    ) -> bool {
        let k = self.len;
        let Some(n) = form(&mut self.m[k]) else {
            return false;
        };
        (self.f[k], self.n[k], self.tag[k]) = (f, n, tag);
        self.len += 1;
        true
    }

    /// Solves the batch and hands each matrix's sample (`None` where its eigenvalues are not
    /// finite) with its tag to `each`, in order; empties it. Runs of one size of at least
    /// [`LANES_WORTH`] matrices go through [`eigenvalues_lanes`], shorter ones through
    /// [`eigenvalues`] (a case's loop has one size).
    fn solve(&mut self, mut each: impl FnMut(usize, Option<Sample>)) {
        let mut start = 0;
        while start < self.len {
            let n = self.n[start];
            let end = start
                + self.n[start..self.len]
                    .iter()
                    .take_while(|&&k| k == n)
                    .count();
            // Indexed from the run's start.
            let mut lam = [[C::new(0.0, 0.0); MAX_N]; LANES];
            let mut ok = [false; LANES];
            let run = &self.m[start..end];
            if run.len() >= LANES_WORTH {
                eigenvalues_lanes(run, n, &mut lam, &mut ok);
            } else {
                for (k, m) in run.iter().enumerate() {
                    let mut work = *m;
                    ok[k] = eigenvalues(&mut work, n, &mut lam[k]);
                }
            }
            for (k, m) in run.iter().enumerate() {
                let f = self.f[start + k];
                each(self.tag[start + k], finish_sample(f, m, n, lam[k], ok[k]));
            }
            start = end;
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
        .then(|| Sample::new(f, n, lam))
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
        let mut s = Sample::new(f, n, lam);
        if let Some(p) = &prev {
            let m = match_eigenvalues(p, &s);
            let mut ordered = s.lam;
            for (i, &j) in m.iter().enumerate().take(n) {
                ordered[i] = s.lam[j];
            }
            s = Sample::new(f, n, ordered);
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
    match_by_distances(&distances(a, b), a.n, b.n)
}

/// |a_i − b_j|² for the eigenvalues of two samples.
fn distances(a: &Sample, b: &Sample) -> [[f64; MAX_N]; MAX_N] {
    let mut d = [[0.0f64; MAX_N]; MAX_N];
    for i in 0..a.n {
        for j in 0..a.n.max(b.n) {
            d[i][j] = (a.lam[i] - b.lam[j]).norm_sqr();
        }
    }
    d
}

/// [`match_eigenvalues`] from the squared distances `d` of [`distances`] (n rows, nb columns).
fn match_by_distances(d: &[[f64; MAX_N]; MAX_N], n: usize, nb: usize) -> [usize; MAX_N] {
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
    // The first pass, every column free: a plain `<` orders the distances as `total_cmp`
    // does (they are squares of finite numbers: never NaN, never −0).
    let mut best = [usize::MAX; MAX_N];
    for (b, row) in best.iter_mut().zip(d).take(n) {
        *b = (1..n).fold(0, |k, j| if row[j] < row[k] { j } else { k });
    }
    // The usual case between neighbouring samples: the rows' closest columns are distinct.
    // Then the greedy gives every row its own (no row can lose its column to another), so
    // the passes below are skipped.
    if n == nb && (0..n).all(|i| (0..i).all(|k| best[k] != best[i])) {
        return best;
    }
    let mut m = [usize::MAX; MAX_N];
    for _ in 0..n.min(nb) {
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

/// Whether a matched eigenvalue moves too far between `a` and `b`, or its match is
/// ambiguous; `d2` their squared distances ([`distances`]), so that the ambiguity test
/// compares squares (no square root per pair).
fn needs_refinement(
    a: &Sample,
    b: &Sample,
    m: &[usize; MAX_N],
    d2: &[[f64; MAX_N]; MAX_N],
    params: &ScanParams,
) -> bool {
    (0..a.n).any(|i| {
        let (la, lb) = (a.lam[i], b.lam[m[i]]);
        let d = abs(lb - la);
        let (na, nb) = (a.mag[i], b.mag[m[i]]);
        if na.max(nb) + d < 0.5 {
            return false;
        }
        if d > params.max_relative_change * (1.0 + na.min(nb)) {
            return true;
        }
        // Ambiguous: another eigenvalue of b nearly as close (|b_j − a_i| < 2 d).
        let near = 4.0 * d2[i][m[i]];
        (0..b.n).filter(|&j| j != m[i]).any(|j| d2[i][j] < near)
    })
}

/// A sign change of Im λ on [fa, fb] being narrowed to `frequency_tolerance_hz` by regula
/// falsi with the Illinois modification (Dowell & Jarratt, BIT 11, 1971): the next sample is
/// where the chord of Im λ between the bracket's ends crosses zero, and the value of an end
/// kept twice in a row is halved, so that both ends close in (superlinearly on a smooth
/// Im λ, where plain bisection gains one bit per evaluation). The sample is kept at least a
/// quarter of the tolerance inside the bracket, so that every step shrinks it and a root
/// next to an end is bracketed to within the tolerance in one more sample. The tracked
/// eigenvalue at each sample is the one nearest the chord between the bracket's values at
/// that point. The crossing is the chord's zero in the final bracket, as before (it was
/// bisected to the same width: crossing frequencies agree to well within the tolerance).
/// [`narrow`] takes one step of every open bracket of a case per round.
#[derive(Debug, Clone, Copy)]
struct Bracket {
    fa: f64,
    la: C,
    fb: f64,
    lb: C,
    /// Im λ at the ends as the chord sees them (halved by the Illinois rule).
    ya: f64,
    yb: f64,
    /// Which end the previous step kept: −1 a, +1 b, 0 none yet.
    kept: i8,
    sense: i8,
    /// Samples taken (at most [`MAX_NARROWING_STEPS`]).
    steps: usize,
    /// No more steps: narrowed, out of steps, or a sample could not be formed.
    closed: bool,
    /// A sample had no eigenvalues: no crossing.
    lost: bool,
    /// The chord's parameter of the sample in flight.
    t: f64,
}

/// Most regula falsi samples per crossing.
const MAX_NARROWING_STEPS: usize = 60;

impl Bracket {
    fn new(fa: f64, la: C, fb: f64, lb: C) -> Self {
        Self {
            fa,
            la,
            fb,
            lb,
            ya: la.im,
            yb: lb.im,
            kept: 0,
            sense: if lb.im < la.im { 1 } else { -1 },
            steps: 0,
            closed: false,
            lost: false,
            t: 0.5,
        }
    }

    /// The next sample's frequency, or `None` (and closed) when the bracket is narrow enough
    /// or out of steps.
    fn next_sample(&mut self, tol: f64) -> Option<f64> {
        if self.closed || self.steps >= MAX_NARROWING_STEPS || self.fb - self.fa <= tol {
            self.closed = true;
            return None;
        }
        self.steps += 1;
        let margin = 0.25 * tol / (self.fb - self.fa);
        self.t = chord_zero(self.ya, self.yb).clamp(margin, 1.0 - margin);
        Some(self.fa + self.t * (self.fb - self.fa))
    }

    /// Takes the sample at the frequency [`Self::next_sample`] gave (`None`: not formed).
    fn take(&mut self, s: Option<Sample>) {
        let Some(s) = s else {
            self.closed = true;
            return;
        };
        let fm = s.f;
        let guess = self.la + (self.lb - self.la) * self.t;
        let Some(&lm) = s.lam[..s.n]
            .iter()
            .min_by(|x, y| abs(**x - guess).total_cmp(&abs(**y - guess)))
        else {
            (self.closed, self.lost) = (true, true);
            return;
        };
        if (lm.im > 0.0) == (self.la.im > 0.0) {
            (self.fa, self.la, self.ya) = (fm, lm, lm.im);
            if self.kept == 1 {
                self.yb *= 0.5;
            }
            self.kept = 1;
        } else {
            (self.fb, self.lb, self.yb) = (fm, lm, lm.im);
            if self.kept == -1 {
                self.ya *= 0.5;
            }
            self.kept = -1;
        }
    }

    /// The crossing in the final bracket, if Re λ > 1 there.
    fn crossing(&self) -> Option<Crossing> {
        if self.lost {
            return None;
        }
        let t = chord_zero(self.la.im, self.lb.im);
        let re = self.la.re + t * (self.lb.re - self.la.re);
        (re > 1.0).then_some(Crossing {
            frequency_hz: self.fa + t * (self.fb - self.fa),
            re_lambda: re,
            sense: self.sense,
        })
    }
}

/// Narrows every bracket ([`Bracket`], step 3), one sample of each open bracket per round,
/// the round's matrices solved in a batch.
fn narrow<F>(
    g: &mut F,
    batch: &mut Batch,
    brackets: &mut [Bracket],
    params: &ScanParams,
    out: &mut ScanOutcome,
) where
    F: FnMut(f64, &mut SmallMat) -> Option<usize>,
{
    let tol = params.frequency_tolerance_hz;
    let mut open: Vec<usize> = (0..brackets.len()).collect();
    while !open.is_empty() {
        for &i in &open {
            let Some(f) = brackets[i].next_sample(tol) else {
                continue;
            };
            out.evaluations += 1;
            if !batch.push(f, i, |m| g(2.0 * PI * f, m)) {
                brackets[i].take(None);
            } else if batch.len == LANES {
                batch.solve(|i, s| brackets[i].take(s));
            }
        }
        batch.solve(|i, s| brackets[i].take(s));
        open.retain(|&i| !brackets[i].closed);
    }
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
    fn single_dof(gain: f64, fn_hz: f64, zeta: f64) -> impl Fn(f64) -> C {
        move |w| {
            let wn = 2.0 * PI * fn_hz;
            let y = C::new(0.0, w) / C::new(wn * wn - w * w, 2.0 * zeta * wn * w);
            y * gain * 2.0 * zeta * wn
        }
    }

    /// The 1×1 loop of [`single_dof`] in the form [`scan`] takes.
    fn one_by_one(g: impl Fn(f64) -> C) -> impl FnMut(f64, &mut SmallMat) -> Option<usize> {
        move |w, m| {
            m[0][0] = g(w);
            Some(1)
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
                one_by_one(single_dof(1.3, fn_hz, zeta)),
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
                one_by_one(single_dof(0.9, fn_hz, zeta)),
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
                    Sample::new(0.0, n, lam)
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

    /// Six resonances in one 6×6 (diagonal) loop: their brackets are narrowed in lock-step,
    /// a batch of six per round (through the lanes), and each crossing is where its
    /// resonance alone puts it (the single-DOF value K at ω_n).
    #[test]
    fn crossings_narrowed_together_are_each_at_their_own_resonance() {
        let modes = [
            (1.3, 530.0, 1e-3),
            (1.1, 610.0, 2e-3),
            (2.0, 1420.0, 1e-4),
            (1.6, 2210.0, 5e-3),
            (1.2, 3600.0, 2e-2),
            (1.05, 4400.0, 1e-3),
        ];
        let parts: Vec<_> = modes.iter().map(|&(k, f, z)| single_dof(k, f, z)).collect();
        let g = |w: f64, m: &mut SmallMat| {
            *m = [[C::new(0.0, 0.0); MAX_N]; MAX_N];
            for (i, part) in parts.iter().enumerate() {
                m[i][i] = part(w);
            }
            Some(MAX_N)
        };
        let poles: Vec<Pole> = modes
            .iter()
            .map(|&(_, f, z)| Pole {
                omega_rad_s: 2.0 * PI * f,
                damping_ratio: z,
            })
            .collect();
        let out = scan(g, 100.0, 5000.0, &poles, &ScanParams::default());
        assert_eq!(out.crossings.len(), modes.len(), "{out:?}");
        for (c, &(k, f, _)) in out.crossings.iter().zip(&modes) {
            assert!((c.frequency_hz - f).abs() < 0.01, "{c:?}");
            assert!((c.re_lambda - k).abs() < 1e-3, "{c:?}");
            assert_eq!(c.sense, 1);
        }
    }

    #[test]
    fn finds_a_light_resonance_without_a_seed() {
        // No pole seeds: the coarse grid plus refinement must still find a zeta = 1e-3 peak
        // (its locus passes the grid with a large jump that triggers refinement) as long as
        // a coarse sample falls inside the circle's reach, here within a few bandwidths.
        let out = scan(
            one_by_one(single_dof(50.0, 1234.5, 1e-3)),
            100.0,
            5000.0,
            &[],
            &ScanParams::default(),
        );
        assert_eq!(out.crossings.len(), 1, "{out:?}");
        assert!((out.crossings[0].frequency_hz - 1234.5).abs() < 0.01);
    }
}
