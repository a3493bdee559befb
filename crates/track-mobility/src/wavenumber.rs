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
    /// The constant `c`.
    pub fn constant(c: C) -> Self {
        Poly(vec![c])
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
    fn mul(&self, o: &Poly) -> Poly {
        if self.0.is_empty() || o.0.is_empty() {
            return Poly::zero();
        }
        let mut out = vec![C::new(0.0, 0.0); self.0.len() + o.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        Poly(out)
    }
    fn add_scaled(&mut self, o: &Poly, s: f64) {
        if self.0.len() < o.0.len() {
            self.0.resize(o.0.len(), C::new(0.0, 0.0));
        }
        for (a, b) in self.0.iter_mut().zip(&o.0) {
            *a += b * s;
        }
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
    fn det(&self) -> Poly {
        let n = self.n;
        // minors[S] = det of rows 0..|S|-1 and columns S (S a bit set).
        let mut minors: Vec<Poly> = vec![Poly::zero(); 1 << n];
        minors[0] = Poly::constant(C::new(1.0, 0.0));
        for s in 1usize..(1 << n) {
            let r = s.count_ones() as usize - 1; // row index being expanded
            let mut acc = Poly::zero();
            let mut pos = 0;
            for j in 0..n {
                if s & (1 << j) != 0 {
                    let sign = if (r + pos).is_multiple_of(2) {
                        1.0
                    } else {
                        -1.0
                    };
                    let e = &self.entries[r * n + j];
                    if !e.0.is_empty() {
                        acc.add_scaled(&e.mul(&minors[s & !(1 << j)]), sign);
                    }
                    pos += 1;
                }
            }
            minors[s] = acc;
        }
        minors[(1 << n) - 1].clone()
    }
}

/// Determinant of a small dense complex matrix (Gaussian elimination, partial pivoting).
fn det_dense(mut a: Vec<C>, n: usize) -> C {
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

/// Adjugate of a dense complex matrix by cofactors (works for singular matrices).
fn adjugate(a: &[C], n: usize) -> Vec<C> {
    if n == 1 {
        return vec![C::new(1.0, 0.0)];
    }
    let mut adj = vec![C::new(0.0, 0.0); n * n];
    let mut minor = Vec::with_capacity((n - 1) * (n - 1));
    for i in 0..n {
        for j in 0..n {
            minor.clear();
            for r in (0..n).filter(|&r| r != i) {
                for c in (0..n).filter(|&c| c != j) {
                    minor.push(a[r * n + c]);
                }
            }
            let sign = if (i + j).is_multiple_of(2) { 1.0 } else { -1.0 };
            // adj = cofactor matrix transposed
            adj[j * n + i] = det_dense(minor.clone(), n - 1) * sign;
        }
    }
    adj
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
            if p.norm() == 0.0 {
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
            if dp.norm() > 0.0 {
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
            if dp.norm() == 0.0 || !dp.re.is_finite() {
                return Err(fail("double wavenumber root (undamped cut-on)"));
            }
            let adj = adjugate(&d.eval(k), d.n);
            let f = C::new(0.0, -1.0) / dp;
            terms.push((k, adj.into_iter().map(|a| a * f).collect()));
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

    #[test]
    fn roots_of_a_known_quartic() {
        // (s - 1)(s + 2i)(s - 1e-3)(s + 50)
        let r = [
            C::new(1.0, 0.0),
            C::new(0.0, -2.0),
            C::new(1e-3, 0.0),
            C::new(-50.0, 0.0),
        ];
        let mut p = Poly::constant(C::new(1.0, 0.0));
        for ri in r {
            p = p.mul(&Poly::new(&[-ri, C::new(1.0, 0.0)]));
        }
        let found = poly_roots(&p.0).unwrap();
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
        let a = det_dense(d.eval(k), 3);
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
        let adj = adjugate(&a, 2);
        let det = det_dense(a.clone(), 2);
        for i in 0..2 {
            for j in 0..2 {
                let v: C = (0..2).map(|m| adj[i * 2 + m] * a[m * 2 + j]).sum();
                let e = if i == j { det } else { C::new(0.0, 0.0) };
                assert!((v - e).norm() < 1e-14);
            }
        }
    }
}
