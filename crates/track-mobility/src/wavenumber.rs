//! Receptances of infinite, continuously supported beams by residues over the roots of the
//! wavenumber determinant.
//!
//! A uniform infinite waveguide with `n` field variables obeys, for `exp(i w t - i k x)`,
//! `D(k, w) U(k) = F(k)`, `D` a matrix of polynomials in `k`. A point load at `x = 0`
//! (`F = const`) gives `u(x) = 1/(2 pi) int D(k)^-1 exp(-i k x) dk`. `D(-k) = P D(k) P` with
//! `P = diag(parity)` (`+1` for displacements and twists, `-1` for section rotations), so
//! `det D` is a polynomial `Q(k^2)`. For `x > 0` the contour is closed in the lower half plane
//! (Jordan's lemma) and
//!
//! `alpha(x) = -i sum_j adj D(k_j) exp(-i k_j x) / P'(k_j)`,  `P(k) = Q(k^2)`, `P' = 2 k Q'`,
//!
//! over the roots `k_j = sqrt(s_j)`, `Im k_j < 0`, of `Q(s) = 0`; `alpha(-x) = P alpha(x) P`
//! and at `x = 0` the mean of both sides (the principal value: entries odd in `k` vanish).
//! Source: the residue method of Thompson (Railway Noise and Vibration, 2009, Sect. 3.2-3.4)
//! and Grassie et al. (J. Mech. Eng. Sci. 24, 1982) written for any number of fields.
//! Assumption: all roots are simple (true with any damping; a double root only occurs at an
//! exact cut-on of an undamped track and is reported as [`TrackError::Numerical`]).

use num_complex::Complex64 as C;

use crate::error::TrackError;

/// A polynomial in one variable with complex coefficients, ascending powers.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Poly(pub Vec<C>);

impl Poly {
    /// `c0 + c1 k + c2 k^2 + ...`
    pub fn new(c: &[C]) -> Self {
        Poly(c.to_vec())
    }
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly(vec![])
    }
    /// Value at `k` (Horner).
    pub fn eval(&self, k: C) -> C {
        self.0
            .iter()
            .rev()
            .fold(C::new(0.0, 0.0), |acc, c| acc * k + c)
    }
}

/// A square matrix of polynomials in `k`: the dynamic stiffness `D(k)` at one frequency, with
/// the parity of each field variable.
#[derive(Debug, Clone)]
pub(crate) struct PolyMatrix {
    pub n: usize,
    pub entries: Vec<Poly>,
    pub parity: Vec<f64>,
}

impl PolyMatrix {
    /// An `n x n` zero matrix with the given parities.
    pub fn zeros(parity: &[f64]) -> Self {
        let n = parity.len();
        // The dense determinant and adjugate work on the stack up to this size.
        assert!(n <= MAX_FIELDS, "{n} fields: at most {MAX_FIELDS}");
        PolyMatrix {
            n,
            entries: vec![Poly::zero(); n * n],
            parity: parity.to_vec(),
        }
    }
    /// Adds `c k^power` to entry (i, j).
    pub fn add(&mut self, i: usize, j: usize, power: usize, c: C) {
        let e = &mut self.entries[i * self.n + j];
        if e.0.len() <= power {
            e.0.resize(power + 1, C::new(0.0, 0.0));
        }
        e.0[power] += c;
    }
    /// `D(k)` as numbers.
    pub fn eval(&self, k: C) -> Vec<C> {
        self.entries.iter().map(|p| p.eval(k)).collect()
    }
    /// The determinant as a polynomial in `k`, by expansion over column subsets.
    ///
    /// The minors live in one buffer (a slot of the largest possible length per column
    /// subset) and each product in one scratch slot: the arithmetic of the expansion with
    /// `Poly`s (same products, sums and lengths, so the same bits) without an allocation
    /// per product.
    fn det(&self) -> Poly {
        let n = self.n;
        let longest = self.entries.iter().map(|e| e.0.len()).max().unwrap_or(0);
        // Lengths add as degrees: n factors of degree at most `longest - 1`.
        let cap = n * longest.saturating_sub(1) + 1;
        let zero = C::new(0.0, 0.0);
        // minors[S] = det of rows 0..|S|-1 and columns S (S a bit set): coefficients in
        // `buf[S cap..]`, length `len[S]` (0 for the zero polynomial).
        let mut buf = vec![zero; (1 << n) * cap];
        let mut len = vec![0usize; 1 << n];
        let mut prod = vec![zero; cap];
        buf[0] = C::new(1.0, 0.0);
        len[0] = 1;
        for s in 1usize..(1 << n) {
            let r = s.count_ones() as usize - 1; // row index being expanded
            let (done, rest) = buf.split_at_mut(s * cap);
            let acc = &mut rest[..cap];
            let mut acc_len = 0;
            for (j, sign) in expansion(s, n) {
                let e = &self.entries[r * n + j].0;
                let m = s & !(1 << j);
                let minor = &done[m * cap..m * cap + len[m]];
                if !e.is_empty() && !minor.is_empty() {
                    // prod = e * minor, then acc += prod * sign.
                    let pl = e.len() + minor.len() - 1;
                    prod[..pl].fill(zero);
                    for (i, a) in e.iter().enumerate() {
                        for (l, b) in minor.iter().enumerate() {
                            prod[i + l] += a * b;
                        }
                    }
                    acc_len = acc_len.max(pl);
                    for (a, b) in acc.iter_mut().zip(&prod[..pl]) {
                        *a += b * sign;
                    }
                }
            }
            len[s] = acc_len;
        }
        let full = (1 << n) - 1;
        Poly(buf[full * cap..full * cap + len[full]].to_vec())
    }
}

/// The columns `j` of the column set `s` (a bit set of `0..n`) with the signs of their
/// cofactors when row `|s| - 1` is expanded over them (Laplace).
fn expansion(s: usize, n: usize) -> impl Iterator<Item = (usize, f64)> {
    let r = s.count_ones() as usize - 1;
    (0..n)
        .filter(move |j| s & (1 << j) != 0)
        .enumerate()
        .map(move |(pos, j)| {
            (
                j,
                if (r + pos).is_multiple_of(2) {
                    1.0
                } else {
                    -1.0
                },
            )
        })
}

/// The most fields a [`PolyMatrix`] has (the two-beam web model's six).
const MAX_FIELDS: usize = 6;

/// `|a|` against `|b|` as `a.norm().total_cmp(&b.norm())` orders them, from the squared
/// norms where these decide (no `hypot`): each squared norm is within 2 roundings of the
/// exact one, so a ratio beyond `1 + 1e-12` orders the norms the same way; an exact zero
/// (a structural zero of `D`) is below any finite non-zero value; near ties, non-normal or
/// non-finite squares fall back to the norms themselves.
fn cmp_norm(a: C, b: C) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let (x, y) = (a.norm_sqr(), b.norm_sqr());
    let zero = C::new(0.0, 0.0);
    if x.is_normal() && y.is_normal() {
        if x > y * (1.0 + 1e-12) {
            return Ordering::Greater;
        }
        if y > x * (1.0 + 1e-12) {
            return Ordering::Less;
        }
    } else if a == zero && b == zero {
        return Ordering::Equal;
    } else if a == zero && b.is_finite() {
        return Ordering::Less;
    } else if b == zero && a.is_finite() {
        return Ordering::Greater;
    }
    a.norm().total_cmp(&b.norm())
}

/// Determinant of a small dense complex matrix (Gaussian elimination, partial pivoting on
/// the largest modulus), in place; `n x n` row-major in `a`.
fn det_dense(a: &[C], n: usize) -> C {
    match n {
        0 => C::new(1.0, 0.0),
        1 => det_fixed::<1>(a),
        2 => det_fixed::<2>(a),
        3 => det_fixed::<3>(a),
        4 => det_fixed::<4>(a),
        5 => det_fixed::<5>(a),
        // n <= MAX_FIELDS (asserted by `PolyMatrix::zeros`).
        _ => det_fixed::<MAX_FIELDS>(a),
    }
}

/// [`det_dense`] for `N x N` (a compile-time size: the loops unrolled, no bounds checks).
fn det_fixed<const N: usize>(flat: &[C]) -> C {
    let mut a = [[C::new(0.0, 0.0); N]; N];
    for (row, src) in a.iter_mut().zip(flat.chunks_exact(N)) {
        row.copy_from_slice(src);
    }
    let zero = C::new(0.0, 0.0);
    let mut det = C::new(1.0, 0.0);
    for c in 0..N {
        let p = (c..N)
            .max_by(|&i, &j| cmp_norm(a[i][c], a[j][c]))
            .unwrap_or(c);
        // `== 0` is `norm() == 0` (both parts ±0; a NaN is neither).
        if a[p][c] == zero {
            return zero;
        }
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        let piv = a[c][c];
        det *= piv;
        for i in c + 1..N {
            let f = a[i][c] / piv;
            for j in c..N {
                let v = a[c][j];
                a[i][j] -= f * v;
            }
        }
    }
    det
}

/// Adjugate of a dense complex matrix (`n <= MAX_FIELDS`, row-major) by cofactors (works
/// for singular matrices), into `adj`.
fn adjugate(a: &[C], n: usize, adj: &mut [C]) {
    debug_assert!(n <= MAX_FIELDS && a.len() == n * n && adj.len() == n * n);
    if n == 1 {
        adj[0] = C::new(1.0, 0.0);
        return;
    }
    let mut minor = [C::new(0.0, 0.0); (MAX_FIELDS - 1) * (MAX_FIELDS - 1)];
    let m = n - 1;
    for i in 0..n {
        for j in 0..n {
            for r in 0..m {
                let row = &a[(r + usize::from(r >= i)) * n..][..n];
                let out = &mut minor[r * m..(r + 1) * m];
                for (c, o) in out.iter_mut().enumerate() {
                    *o = row[c + usize::from(c >= j)];
                }
            }
            let sign = if (i + j).is_multiple_of(2) { 1.0 } else { -1.0 };
            // adj = cofactor matrix transposed
            adj[j * n + i] = det_dense(&minor[..m * m], m) * sign;
        }
    }
}

/// Roots of `sum c_i s^i` (ascending; the leading coefficient must be non-zero) by the
/// Aberth-Ehrlich iteration on a scaled variable, polished by Newton steps.
pub(crate) fn poly_roots(c: &[C]) -> Option<Vec<C>> {
    let m = c.len() - 1;
    if m == 0 {
        return Some(vec![]);
    }
    // Scale s = sigma t so that |c0| and |cm| sigma^m match: roots of order one.
    let sigma = if c[0].norm() > 0.0 {
        (c[0].norm() / c[m].norm()).powf(1.0 / m as f64)
    } else {
        1.0
    };
    let t: Vec<C> = c
        .iter()
        .enumerate()
        .map(|(i, ci)| ci * sigma.powi(i as i32) / c[m])
        .collect();
    let ev = |z: C| -> (C, C) {
        let mut p = C::new(0.0, 0.0);
        let mut dp = C::new(0.0, 0.0);
        for ci in t.iter().rev() {
            dp = dp * z + p;
            p = p * z + ci;
        }
        (p, dp)
    };
    let mut z: Vec<C> = (0..m)
        .map(|j| {
            C::from_polar(
                1.0,
                2.0 * std::f64::consts::PI * (j as f64 + 0.25) / m as f64 + 0.4,
            )
        })
        .collect();
    for _ in 0..500 {
        let mut moved = 0.0f64;
        for j in 0..m {
            let (p, dp) = ev(z[j]);
            if p == C::new(0.0, 0.0) {
                continue;
            }
            let ratio = p / dp;
            let sum: C = (0..m)
                .filter(|&l| l != j)
                .map(|l| C::new(1.0, 0.0) / (z[j] - z[l]))
                .sum();
            let w = ratio / (C::new(1.0, 0.0) - ratio * sum);
            z[j] -= w;
            moved = moved.max(w.norm() / z[j].norm().max(1e-300));
        }
        if moved < 1e-15 {
            break;
        }
    }
    // Newton polish on the scaled polynomial, then unscale.
    for zj in z.iter_mut() {
        for _ in 0..3 {
            let (p, dp) = ev(*zj);
            if dp != C::new(0.0, 0.0) {
                *zj -= p / dp;
            }
        }
    }
    if z.iter().any(|v| !v.re.is_finite() || !v.im.is_finite()) {
        return None;
    }
    Some(z.into_iter().map(|v| v * sigma).collect())
}

/// Residue form of the receptance matrix of `D`: evaluate at any `x` with [`Residues::at`].
#[derive(Debug, Clone)]
pub(crate) struct Residues {
    n: usize,
    parity: Vec<f64>,
    /// (k_j, -i adj D(k_j) / P'(k_j)) for the roots with Im k_j < 0.
    terms: Vec<(C, Vec<C>)>,
}

impl Residues {
    /// Roots and residues of `D(k)`; `frequency_hz` only labels errors.
    pub fn new(d: &PolyMatrix, frequency_hz: f64) -> Result<Self, TrackError> {
        let fail = |reason: &str| TrackError::Numerical {
            frequency_hz,
            reason: reason.to_string(),
        };
        let det = d.det();
        // det is even in k: keep the even coefficients as Q(s), s = k^2.
        let scale = det.0.iter().map(|c| c.norm()).fold(0.0, f64::max);
        if scale == 0.0 || !scale.is_finite() {
            return Err(fail("the wavenumber determinant vanishes identically"));
        }
        let mut q: Vec<C> = det.0.iter().step_by(2).copied().collect();
        while q.len() > 1 && q.last().is_some_and(|c| c.norm() <= 1e-300 * scale) {
            q.pop();
        }
        let roots = poly_roots(&q).ok_or_else(|| fail("root finding did not converge"))?;
        let dq = Poly::new(
            &q.iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| c * i as f64)
                .collect::<Vec<_>>(),
        );
        let mut terms = Vec::with_capacity(roots.len());
        for s in roots {
            let mut k = s.sqrt();
            if k.im > 0.0 {
                k = -k;
            }
            let dp = dq.eval(s) * 2.0 * k;
            if dp == C::new(0.0, 0.0) || !dp.re.is_finite() {
                return Err(fail("double wavenumber root (undamped cut-on)"));
            }
            let mut adj = vec![C::new(0.0, 0.0); d.n * d.n];
            adjugate(&d.eval(k), d.n, &mut adj);
            let f = C::new(0.0, -1.0) / dp;
            for a in &mut adj {
                *a *= f;
            }
            terms.push((k, adj));
        }
        Ok(Residues {
            n: d.n,
            parity: d.parity.clone(),
            terms,
        })
    }

    /// The residues of `C(k) D(k)^-1 C(-k)^T`: the receptance between derived outputs
    /// `C(k) U(k)` (`C` a matrix of polynomials in `k`, e.g. `-i k` for a derivative along
    /// the rail, since `d/dx <-> -i k` under `exp(-i k x)`) and the loads conjugate to them
    /// (by virtual work a load on `u'(0)` is `-delta'(x)`, transform `+i k`: hence `C(-k)^T`).
    /// `C` adds no poles, so the residues are `C(k_j) r_j C(-k_j)^T` at the same roots.
    /// Conditions: `C` keeps the parities (`C(-k) = P C(k) P`, so the result has the same
    /// parity rules), and for the value at `x = 0` every entry of `C D^-1 C^T` must decay
    /// faster than `1/|k|` (Jordan's lemma with `x = 0`); the caller guarantees both.
    pub fn transformed(&self, c: &PolyMatrix) -> Residues {
        let n = self.n;
        let terms = self
            .terms
            .iter()
            .map(|(k, r)| {
                let (cp, cm) = (c.eval(*k), c.eval(-k));
                // (C(k) r C(-k)^T)_ij = sum_ab C_ia(k) r_ab C_jb(-k)
                let mut out = vec![C::new(0.0, 0.0); n * n];
                for i in 0..n {
                    for j in 0..n {
                        let mut acc = C::new(0.0, 0.0);
                        for a in 0..n {
                            for b in 0..n {
                                acc += cp[i * n + a] * r[a * n + b] * cm[j * n + b];
                            }
                        }
                        out[i * n + j] = acc;
                    }
                }
                (*k, out)
            })
            .collect();
        Residues {
            n,
            parity: self.parity.clone(),
            terms,
        }
    }

    /// `alpha(x)` (row-major `n x n`): response at `x` to a unit load at 0.
    pub fn at(&self, x: f64) -> Vec<C> {
        let n = self.n;
        let mut plus = vec![C::new(0.0, 0.0); n * n];
        for (k, r) in &self.terms {
            let e = (C::new(0.0, -1.0) * k * x.abs()).exp();
            for (p, ri) in plus.iter_mut().zip(r) {
                *p += ri * e;
            }
        }
        let flip = |i: usize, j: usize| self.parity[i] * self.parity[j];
        let mut out = vec![C::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in 0..n {
                let v = plus[i * n + j];
                out[i * n + j] = if x > 0.0 {
                    v
                } else if x < 0.0 {
                    v * flip(i, j)
                } else {
                    v * (1.0 + flip(i, j)) * 0.5
                };
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `a b` for polynomials (ascending coefficients; empty is zero).
    fn mul(a: &[C], b: &[C]) -> Vec<C> {
        if a.is_empty() || b.is_empty() {
            return vec![];
        }
        let mut out = vec![C::new(0.0, 0.0); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                out[i + j] += x * y;
            }
        }
        out
    }

    /// The determinant's expansion over column subsets written with one vector per minor
    /// and per product (the form `PolyMatrix::det` had before its buffer): the reference
    /// its bits are checked against.
    fn det_by_vectors(d: &PolyMatrix) -> Vec<C> {
        let n = d.n;
        let mut minors: Vec<Vec<C>> = vec![vec![]; 1 << n];
        minors[0] = vec![C::new(1.0, 0.0)];
        for s in 1usize..(1 << n) {
            let r = s.count_ones() as usize - 1;
            let mut acc: Vec<C> = vec![];
            for (j, sign) in expansion(s, n) {
                let e = &d.entries[r * n + j].0;
                if !e.is_empty() {
                    let p = mul(e, &minors[s & !(1 << j)]);
                    if acc.len() < p.len() {
                        acc.resize(p.len(), C::new(0.0, 0.0));
                    }
                    for (a, b) in acc.iter_mut().zip(&p) {
                        *a += b * sign;
                    }
                }
            }
            minors[s] = acc;
        }
        minors[(1 << n) - 1].clone()
    }

    /// Gaussian elimination pivoting on `norm()` (`hypot`), on a vector: the reference for
    /// `det_dense`'s bits.
    fn det_by_hypot(mut a: Vec<C>, n: usize) -> C {
        let mut det = C::new(1.0, 0.0);
        for c in 0..n {
            let p = (c..n)
                .max_by(|&i, &j| a[i * n + c].norm().total_cmp(&a[j * n + c].norm()))
                .unwrap_or(c);
            if a[p * n + c].norm() == 0.0 {
                return C::new(0.0, 0.0);
            }
            if p != c {
                for j in 0..n {
                    a.swap(p * n + j, c * n + j);
                }
                det = -det;
            }
            let piv = a[c * n + c];
            det *= piv;
            for i in c + 1..n {
                let f = a[i * n + c] / piv;
                for j in c..n {
                    let v = a[c * n + j];
                    a[i * n + j] -= f * v;
                }
            }
        }
        det
    }

    /// A reproducible stream of numbers in [-1, 1) (a linear congruential generator).
    fn stream(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    /// The web model's `D(k)` at 1.55 kHz (the default track's rail and supports).
    fn web_matrix() -> PolyMatrix {
        let track = crate::TrackConfig::default().build().unwrap();
        let crate::Track::Supported(rail) = &track else {
            panic!("the default track is supported")
        };
        let w = 2.0 * std::f64::consts::PI * 1550.0;
        let sup = &rail.support;
        rail.two_beam().unwrap().dynamic_stiffness(
            sup.stiffness_per_m(crate::Direction::Lateral, w),
            sup.stiffness_per_m(crate::Direction::Roll, w),
            w,
        )
    }

    #[test]
    fn the_buffered_determinant_has_the_bits_of_the_expansion_by_vectors() {
        let mut next = stream(7);
        let mut random = PolyMatrix::zeros(&[1.0, -1.0, 1.0, 1.0]);
        for i in 0..4 {
            for j in 0..4 {
                // Entries of degree 0 to 2 and some structural zeros.
                for power in 0..(i + j) % 3 + 1 {
                    if (i * 4 + j + power) % 5 != 0 {
                        random.add(i, j, power, C::new(next(), next()));
                    }
                }
            }
        }
        for d in [web_matrix(), random] {
            let (a, b) = (d.det().0, det_by_vectors(&d));
            assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(
                    (x.re.to_bits(), x.im.to_bits()),
                    (y.re.to_bits(), y.im.to_bits())
                );
            }
        }
    }

    #[test]
    fn the_norm_order_without_hypot_is_the_order_of_the_norms() {
        let mut next = stream(11);
        let tiny = f64::MIN_POSITIVE;
        let mut values = vec![
            C::new(0.0, 0.0),
            C::new(-0.0, 0.0),
            C::new(3.0, 4.0),
            C::new(4.0, -3.0),
            C::new(5.0, 0.0),
            C::new(tiny, 0.0),
            C::new(tiny * 1e-10, tiny * 1e-12),
            C::new(1e200, 1e200),
            C::new(f64::INFINITY, 0.0),
            C::new(f64::NAN, 1.0),
        ];
        for _ in 0..200 {
            let (re, im) = (next(), next());
            values.push(C::new(re, im));
            // Near ties: the same modulus rotated, and one ulp apart.
            values.push(C::new(im, re));
            values.push(C::new(re, f64::from_bits(im.to_bits() + 1)));
        }
        for a in &values {
            for b in &values {
                assert_eq!(
                    cmp_norm(*a, *b),
                    a.norm().total_cmp(&b.norm()),
                    "{a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn the_dense_determinant_has_the_bits_of_the_hypot_pivoting() {
        // The adjugate's 5x5 minors of the web model at its roots, and random matrices of
        // every size with ties in modulus and zeros.
        let d = web_matrix();
        let q: Vec<C> = d.det().0.iter().step_by(2).copied().collect();
        let mut cases: Vec<(Vec<C>, usize)> = Vec::new();
        for s in poly_roots(&q).unwrap() {
            let a = d.eval(-s.sqrt());
            for skip in 0..6 {
                let minor: Vec<C> = (0..36)
                    .filter(|&i| i / 6 != skip && i % 6 != (skip + 1) % 6)
                    .map(|i| a[i])
                    .collect();
                cases.push((minor, 5));
            }
        }
        let mut next = stream(3);
        for n in 1..=6 {
            for t in 0..20 {
                let mut a: Vec<C> = (0..n * n).map(|_| C::new(next(), next())).collect();
                if t % 3 == 0 {
                    a[0] = C::new(0.0, 0.0);
                    a[n * n - 1] = C::new(a[n - 1].im, a[n - 1].re);
                }
                cases.push((a, n));
            }
        }
        for (a, n) in cases {
            let (x, y) = (det_dense(&a, n), det_by_hypot(a.clone(), n));
            assert_eq!(
                (x.re.to_bits(), x.im.to_bits()),
                (y.re.to_bits(), y.im.to_bits())
            );
        }
    }

    #[test]
    fn roots_of_a_known_quartic() {
        // (s - 1)(s + 2i)(s - 1e-3)(s + 50)
        let r = [
            C::new(1.0, 0.0),
            C::new(0.0, -2.0),
            C::new(1e-3, 0.0),
            C::new(-50.0, 0.0),
        ];
        let mut p = vec![C::new(1.0, 0.0)];
        for ri in r {
            p = mul(&p, &[-ri, C::new(1.0, 0.0)]);
        }
        let found = poly_roots(&p).unwrap();
        for ri in r {
            let best = found
                .iter()
                .map(|f| (f - ri).norm() / ri.norm())
                .fold(f64::MAX, f64::min);
            assert!(best < 1e-12, "root {ri} missing: {found:?}");
        }
    }

    #[test]
    fn polynomial_determinant_matches_dense_determinant() {
        let mut d = PolyMatrix::zeros(&[1.0, -1.0, 1.0]);
        let vals = [[1.0, 2.0, 0.5], [0.3, -1.0, 2.0], [4.0, 0.1, 1.5]];
        for i in 0..3 {
            for j in 0..3 {
                d.add(i, j, 0, C::new(vals[i][j], 0.1 * j as f64));
                d.add(i, j, (i + j) % 3, C::new(0.7, -0.2 * i as f64));
            }
        }
        let k = C::new(0.37, -0.21);
        let a = det_dense(&d.eval(k), 3);
        let b = d.det().eval(k);
        assert!((a - b).norm() < 1e-12 * a.norm());
    }

    #[test]
    fn adjugate_times_matrix_is_det_identity() {
        let a = vec![
            C::new(1.0, 0.2),
            C::new(2.0, 0.0),
            C::new(0.0, 1.0),
            C::new(-1.0, 0.5),
        ];
        let mut adj = vec![C::new(0.0, 0.0); 4];
        adjugate(&a, 2, &mut adj);
        let det = det_dense(&a, 2);
        for i in 0..2 {
            for j in 0..2 {
                let v: C = (0..2).map(|m| adj[i * 2 + m] * a[m * 2 + j]).sum();
                let e = if i == j { det } else { C::new(0.0, 0.0) };
                assert!((v - e).norm() < 1e-14);
            }
        }
    }
}
