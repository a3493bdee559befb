//! Rational approximation of sampled frequency responses by vector fitting.
//!
//! # Model
//! A set of responses `Y_e(s)` (the entries of a symmetric mobility block) is approximated
//! with common stable poles a_p as
//!
//! ```text
//! Y_e(s) ≈ Σ_p R_{p,e} s / (s − a_p)        (complex poles in conjugate pairs)
//! ```
//!
//! i.e. `Y = s α` with a strictly proper receptance `α = Σ R/(s − a)`: the fitted mobility
//! vanishes at s = 0 (a supported rail has no rigid-body motion), tends to the real
//! constant `Σ R` (a direct feedthrough) at high frequency, and its time-domain
//! realisation is exactly causal.
//!
//! # Algorithm
//! Vector fitting (Gustavsen & Semlyen, IEEE Trans. Power Delivery 14(3), 1999,
//! 1052–1061) in its relaxed form (Gustavsen, IEEE Trans. Power Delivery 21(3), 2006,
//! 1587–1592) and with the "fast" elimination of the residues (Deschrijver et al., IEEE
//! Microwave Wireless Comp. Lett. 18(6), 2008, 383–385). Starting from complex pairs spread
//! logarithmically over the band with real parts −Im/100, each iteration solves the
//! linearised problem `σ(s) Y_e(s) ≈ Σ_p c_{p,e} s/(s − a_p)`,
//! `σ(s) = d₀ + Σ_p d_p/(s − a_p)`, `Re Σ_k σ(s_k) = K`, in weighted least squares (real
//! and imaginary parts as separate rows, conjugate pairs in the real basis
//! `1/(s−a) + 1/(s−ā)`, `i/(s−a) − i/(s−ā)`). The residue unknowns of each entry are
//! eliminated by a QR factorisation, the shared σ unknowns solved from the stacked reduced
//! rows; the zeros of σ, the eigenvalues of `Â − b̂ dᵀ/d₀` (Â block diagonal with
//! `[[α, β], [−β, α]]` per pair, b̂ = (2, 0)), become the next poles; unstable ones are
//! reflected into the left half plane. A final least-squares solve with the poles fixed
//! gives the residues. Rows are weighted by the caller (relative accuracy per sample).

use crate::error::{TrackError, out_of_range};
use faer::Mat;
use faer::linalg::solvers::{Solve, SolveLstsq};
use num_complex::Complex64 as C;
use rayon::prelude::*;

type Result<T> = std::result::Result<T, TrackError>;

fn failed(reason: String) -> TrackError {
    TrackError::RailFitFailed { reason }
}

/// A pole: a real pole, or the upper member (Im > 0) of a conjugate pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitPole {
    /// The pole, rad/s (Re < 0).
    pub a: C,
    /// A conjugate pair (the partner ā is implied).
    pub pair: bool,
}

impl FitPole {
    fn dims(&self) -> usize {
        if self.pair { 2 } else { 1 }
    }
}

/// The fitted model: poles and, per pole, one residue per entry.
#[derive(Debug, Clone)]
pub(crate) struct RationalFit {
    pub poles: Vec<FitPole>,
    /// `residues[p][e]`; real for real poles.
    pub residues: Vec<Vec<C>>,
}

impl RationalFit {
    /// The fitted response of entry `e` at complex frequency `s`.
    pub fn eval(&self, e: usize, s: C) -> C {
        self.poles
            .iter()
            .zip(&self.residues)
            .map(|(p, r)| {
                let t = r[e] * s / (s - p.a);
                if p.pair {
                    t + r[e].conj() * s / (s - p.a.conj())
                } else {
                    t
                }
            })
            .sum()
    }
}

/// Basis values at s: numerator (`s/(s−a)`) or σ (`1/(s−a)`) functions, real form.
fn basis(poles: &[FitPole], s: C, numerator: bool) -> Vec<C> {
    let mut out = Vec::new();
    for p in poles {
        let f = |a: C| {
            if numerator {
                s / (s - a)
            } else {
                1.0 / (s - a)
            }
        };
        if p.pair {
            let (g, h) = (f(p.a), f(p.a.conj()));
            out.push(g + h);
            out.push(C::new(0.0, 1.0) * (g - h));
        } else {
            out.push(f(p.a));
        }
    }
    out
}

fn starting_poles(omega_lo: f64, omega_hi: f64, pairs: usize) -> Vec<FitPole> {
    (0..pairs)
        .map(|k| {
            let t = if pairs > 1 {
                k as f64 / (pairs - 1) as f64
            } else {
                0.5
            };
            let beta = omega_lo * (omega_hi / omega_lo).powf(t);
            FitPole {
                a: C::new(-beta / 100.0, beta),
                pair: true,
            }
        })
        .collect()
}

/// One pole relocation of relaxed vector fitting (Gustavsen, IEEE Trans. Power Delivery
/// 21(3), 2006, 1587–1592): `σ(s) = d₀ + Σ d_p φ̃_p(s)` with the normalisation
/// `Re Σ_k σ(s_k) = K` as one extra row, so that d₀ is free.
fn relocate(
    s: &[C],
    data: &[Vec<C>],
    weights: &[Vec<f64>],
    poles: &[FitPole],
) -> Result<Vec<FitPole>> {
    let k = s.len();
    let np: usize = poles.iter().map(FitPole::dims).sum();
    let num: Vec<Vec<C>> = s.iter().map(|&v| basis(poles, v, true)).collect();
    // σ basis with the constant as the last function.
    let sig: Vec<Vec<C>> = s
        .iter()
        .map(|&v| {
            let mut b = basis(poles, v, false);
            b.push(C::new(1.0, 0.0));
            b
        })
        .collect();
    let ns = np + 1;
    let mut sig_scale = vec![0.0f64; ns];
    let mut total = 0.0f64;
    for (e, y) in data.iter().enumerate() {
        for (j, sc) in sig_scale.iter_mut().enumerate() {
            let n: f64 = (0..k)
                .map(|i| (weights[e][i] * y[i] * sig[i][j]).norm_sqr())
                .sum();
            *sc = sc.max(n.sqrt());
        }
        total += (0..k)
            .map(|i| (weights[e][i] * y[i]).norm_sqr())
            .sum::<f64>();
    }
    for sc in &mut sig_scale {
        if *sc == 0.0 {
            *sc = 1.0;
        }
    }
    // Each entry's reduced rows from its own QR factorisation: the entries in parallel (a
    // group's relocation is the fit's critical path), their rows stacked in entry order.
    let per_entry: Vec<Vec<Vec<f64>>> = data
        .par_iter()
        .zip(weights)
        .map(|(y, w)| {
            let mut num_scale = vec![0.0f64; np];
            for (j, sc) in num_scale.iter_mut().enumerate() {
                let n: f64 = (0..k).map(|i| (w[i] * num[i][j]).norm_sqr()).sum();
                *sc = if n > 0.0 { n.sqrt() } else { 1.0 };
            }
            let a = Mat::<f64>::from_fn(2 * k, np + ns, |r, c| {
                let i = r / 2;
                let v = if c < np {
                    w[i] * num[i][c] / num_scale[c]
                } else {
                    -w[i] * y[i] * sig[i][c - np] / sig_scale[c - np]
                };
                if r % 2 == 0 { v.re } else { v.im }
            });
            let rr = a.qr().thin_R().to_owned();
            (np..(np + ns).min(2 * k))
                .map(|r| (np..np + ns).map(|c| rr[(r, c)]).collect())
                .collect()
        })
        .collect();
    let rows: Vec<Vec<f64>> = per_entry.into_iter().flatten().collect();
    // Normalisation: Re Σ_k σ(s_k) = k, weighted like the data.
    let weight = (total / (k as f64 * data.len() as f64)).sqrt() * (data.len() as f64).sqrt();
    let norm_row: Vec<f64> = (0..ns)
        .map(|j| weight / k as f64 * (0..k).map(|i| sig[i][j].re).sum::<f64>() / sig_scale[j])
        .collect();
    let nr = rows.len();
    let a = Mat::<f64>::from_fn(
        nr + 1,
        ns,
        |r, c| if r < nr { rows[r][c] } else { norm_row[c] },
    );
    let b = Mat::<f64>::from_fn(nr + 1, 1, |r, _| if r < nr { 0.0 } else { weight });
    let d = lstsq_min_norm(&a, &b)?;
    let mut d: Vec<f64> = (0..ns).map(|j| d[(j, 0)] / sig_scale[j]).collect();
    let largest = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if d[np].abs() <= 1e-8 * largest || !d[np].is_finite() {
        // Degenerate relaxation (the data are matched with σ ≈ Σ d φ̃ alone, e.g. an exactly
        // rational response): fall back to the classical step with d₀ = 1.
        let a = Mat::<f64>::from_fn(nr, np, |r, c| rows[r][c]);
        let b = Mat::<f64>::from_fn(nr, 1, |r, _| -rows[r][np] / sig_scale[np]);
        let x = lstsq_min_norm(&a, &b)?;
        d = (0..np).map(|j| x[(j, 0)] / sig_scale[j]).collect();
        d.push(1.0);
    }
    let d0 = d[np];
    // Zeros of σ: eigenvalues of Â − b̂ dᵀ/d₀.
    let mut m = Mat::<f64>::zeros(np, np);
    let mut bhat = vec![0.0; np];
    let mut row = 0;
    for p in poles {
        if p.pair {
            m[(row, row)] = p.a.re;
            m[(row, row + 1)] = p.a.im;
            m[(row + 1, row)] = -p.a.im;
            m[(row + 1, row + 1)] = p.a.re;
            bhat[row] = 2.0;
            row += 2;
        } else {
            m[(row, row)] = p.a.re;
            bhat[row] = 1.0;
            row += 1;
        }
    }
    for r in 0..np {
        for c in 0..np {
            m[(r, c)] -= bhat[r] * d[c] / d0;
        }
    }
    let z = m
        .eigenvalues()
        .map_err(|e| failed(format!("pole relocation: {e:?}")))?;
    let mut next = Vec::new();
    for v in &z {
        let v = C::new(v.re, v.im);
        let re = if v.re >= 0.0 {
            -v.re.max(1e-6 * v.norm())
        } else {
            v.re
        };
        if v.im.abs() <= 1e-9 * v.norm() {
            next.push(FitPole {
                a: C::new(re, 0.0),
                pair: false,
            });
        } else if v.im > 0.0 {
            next.push(FitPole {
                a: C::new(re, v.im),
                pair: true,
            });
        }
    }
    let dims: usize = next.iter().map(FitPole::dims).sum();
    if dims != np || next.iter().any(|p| !p.a.is_finite()) {
        return Err(failed(
            "pole relocation: no conjugate pairs from the eigen-solver".into(),
        ));
    }
    next.sort_by(|x, y| x.a.im.total_cmp(&y.a.im));
    Ok(next)
}

fn lstsq(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    a.qr().solve_lstsq(b)
}

/// Minimum-norm least squares through the thin SVD, singular values below 1e-13 of the
/// largest treated as zero: the relocation system is rank deficient when the model has
/// more poles than the data need (pole–zero pairs of σ that cancel).
fn lstsq_min_norm(a: &Mat<f64>, b: &Mat<f64>) -> Result<Mat<f64>> {
    let svd = a
        .thin_svd()
        .map_err(|e| failed(format!("pole relocation: {e:?}")))?;
    let (u, sv, v) = (svd.U(), svd.S(), svd.V());
    let n = sv.dim();
    let smax = (0..n).map(|i| sv[i]).fold(0.0f64, f64::max);
    let mut x = Mat::<f64>::zeros(a.ncols(), 1);
    for i in 0..n {
        if sv[i] > 1e-13 * smax {
            let c: f64 = (0..a.nrows()).map(|r| u[(r, i)] * b[(r, 0)]).sum::<f64>() / sv[i];
            for j in 0..a.ncols() {
                x[(j, 0)] += v[(j, i)] * c;
            }
        }
    }
    Ok(x)
}

/// Fits `data[e][k]` (entry e at sample k, complex frequency `s[k] = iω_k`) with `pairs`
/// conjugate pole pairs, rows weighted by `weights[e][k]`.
pub(crate) fn fit(
    s: &[C],
    data: &[Vec<C>],
    weights: &[Vec<f64>],
    pairs: usize,
    iterations: usize,
) -> Result<RationalFit> {
    let k = s.len();
    let omegas: Vec<f64> = s.iter().map(|v| v.im).collect();
    let (lo, hi) = (
        omegas.iter().copied().fold(f64::INFINITY, f64::min),
        omegas.iter().copied().fold(0.0, f64::max),
    );
    if pairs == 0 || 4 * pairs > k || lo <= 0.0 {
        return Err(out_of_range(
            "rail.pole_pairs",
            pairs as f64,
            &format!("1 to {} (a quarter of the frequency samples)", k / 4),
        ));
    }
    let mut poles = starting_poles(lo, hi, pairs);
    for _ in 0..iterations {
        poles = relocate(s, data, weights, &poles)?;
    }
    // Residues with the poles fixed.
    let np: usize = poles.iter().map(FitPole::dims).sum();
    let num: Vec<Vec<C>> = s.iter().map(|&v| basis(&poles, v, true)).collect();
    // Each entry's residues by its own least squares: in parallel, collected in order.
    let solved: Vec<Mat<f64>> = data
        .par_iter()
        .zip(weights)
        .map(|(y, w)| {
            let a = Mat::<f64>::from_fn(2 * k, np, |r, c| {
                let v = w[r / 2] * num[r / 2][c];
                if r % 2 == 0 { v.re } else { v.im }
            });
            let b = Mat::<f64>::from_fn(2 * k, 1, |r, _| {
                let v = w[r / 2] * y[r / 2];
                if r % 2 == 0 { v.re } else { v.im }
            });
            lstsq(&a, &b)
        })
        .collect();
    let mut residues = vec![vec![C::new(0.0, 0.0); data.len()]; poles.len()];
    for (e, c) in solved.iter().enumerate() {
        let mut col = 0;
        for (p, res) in poles.iter().zip(residues.iter_mut()) {
            if p.pair {
                res[e] = C::new(c[(col, 0)], c[(col + 1, 0)]);
                col += 2;
            } else {
                res[e] = C::new(c[(col, 0)], 0.0);
                col += 1;
            }
        }
    }
    Ok(RationalFit { poles, residues })
}

/// Makes the fit passive (Re Y(iω) ⪰ 0 on `grid` and at ω → ∞) by the smallest change of
/// the residues in the weighted least-squares sense of the fit (Gustavsen & Semlyen, IEEE
/// Trans. Power Systems 16(1), 2001, 97–104: linearised constraints at the local minima of
/// the smallest eigenvalue, solved as an equality-constrained quadratic programme through
/// its KKT system, repeated until no violation is left). The poles do not move.
///
/// `entries` are the (i, j), i ≤ j, of a symmetric b×b block in the order of the fit's
/// entries; `s`, `weights` are the fit's samples and weights.
pub(crate) fn enforce_passivity(
    fit: &mut RationalFit,
    s: &[C],
    weights: &[Vec<f64>],
    entries: &[(usize, usize)],
    b: usize,
    grid: &[f64],
) -> Result<()> {
    let poles = fit.poles.clone();
    let np: usize = poles.iter().map(FitPole::dims).sum();
    let ne = entries.len();
    let n = np * ne;
    // Objective: Σ_e ‖W_e Φ Δc_e‖², Gram matrices per entry.
    let mut gram = Mat::<f64>::zeros(n, n);
    for e in 0..ne {
        for (k, &sk) in s.iter().enumerate() {
            let phi = basis(&poles, sk, true);
            let w2 = weights[e][k] * weights[e][k];
            for i in 0..np {
                for j in 0..np {
                    gram[(e * np + i, e * np + j)] +=
                        w2 * (phi[i].re * phi[j].re + phi[i].im * phi[j].im);
                }
            }
        }
    }
    let trace: f64 = (0..n).map(|i| gram[(i, i)]).sum();
    for i in 0..n {
        gram[(i, i)] += 1e-12 * trace / n as f64;
    }
    // Real coefficients of the residues (the basis' coordinates) and back.
    let coefficients = |f: &RationalFit| -> Vec<f64> {
        let mut c = vec![0.0; n];
        for e in 0..ne {
            let mut col = 0;
            for (p, r) in f.poles.iter().zip(&f.residues) {
                c[e * np + col] = r[e].re;
                if p.pair {
                    c[e * np + col + 1] = r[e].im;
                    col += 2;
                } else {
                    col += 1;
                }
            }
        }
        c
    };
    let set = |f: &mut RationalFit, c: &[f64]| {
        for e in 0..ne {
            let mut col = 0;
            for (p, r) in poles.iter().zip(f.residues.iter_mut()) {
                if p.pair {
                    r[e] = C::new(c[e * np + col], c[e * np + col + 1]);
                    col += 2;
                } else {
                    r[e] = C::new(c[e * np + col], 0.0);
                    col += 1;
                }
            }
        }
    };
    // The real parts of the basis at ω (∞ for None): the poles do not move, so once per
    // point of the grid, not per correction.
    let re_basis = |omega: Option<f64>| -> Vec<f64> {
        match omega {
            Some(w) => basis(&poles, C::new(0.0, w), true)
                .iter()
                .map(|v| v.re)
                .collect(),
            None => poles
                .iter()
                .flat_map(|p| if p.pair { vec![2.0, 0.0] } else { vec![1.0] })
                .collect(),
        }
    };
    let mut points: Vec<Option<f64>> = grid.iter().map(|&w| Some(w)).collect();
    points.push(None);
    let point_basis: Vec<Vec<f64>> = points.iter().map(|&w| re_basis(w)).collect();
    // Re Y from the coefficients `c` and the real parts of the basis `rb` at one point.
    let re_y = |c: &[f64], rb: &[f64]| -> Mat<f64> {
        let mut m = Mat::<f64>::zeros(b, b);
        for (e, &(i, j)) in entries.iter().enumerate() {
            let v: f64 = (0..np).map(|q| rb[q] * c[e * np + q]).sum();
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
        m
    };
    let c0 = coefficients(fit);
    let scale = point_basis[..grid.len()]
        .iter()
        .map(|rb| {
            let m = re_y(&c0, rb);
            (0..b).map(|i| m[(i, i)].abs()).fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    let margin = 1e-7 * scale;
    for _ in 0..30 {
        // λ_min along the grid; violations at its local minima, plus ω → ∞.
        // The points are independent: in parallel (the fit is the time domain's start-up),
        // collected in order.
        let c = coefficients(fit);
        let eig: Vec<(f64, Vec<f64>)> = point_basis
            .par_iter()
            .map(|rb| {
                let m = re_y(&c, rb);
                if b == 1 {
                    // A 1×1 block is its own eigenvalue (what the eigensolver returns too).
                    return (m[(0, 0)], vec![1.0]);
                }
                match m.self_adjoint_eigen(faer::Side::Lower) {
                    Ok(e) => (e.S()[0], (0..b).map(|i| e.U()[(i, 0)]).collect()),
                    Err(_) => (f64::NAN, vec![0.0; b]),
                }
            })
            .collect();
        let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
        for k in 0..points.len() {
            let (l, ref x) = eig[k];
            let is_min = k + 1 == points.len()
                || ((k == 0 || eig[k - 1].0 >= l) && (k + 2 >= points.len() || eig[k + 1].0 > l));
            if l < margin && is_min {
                let rb = &point_basis[k];
                let mut row = vec![0.0; n];
                for (e, &(i, j)) in entries.iter().enumerate() {
                    let f = if i == j {
                        x[i] * x[i]
                    } else {
                        2.0 * x[i] * x[j]
                    };
                    for q in 0..np {
                        row[e * np + q] = f * rb[q];
                    }
                }
                rows.push((row, 2.0 * margin - l));
            }
        }
        if rows.is_empty() {
            return Ok(());
        }
        let nc = rows.len();
        let kkt = Mat::<f64>::from_fn(n + nc, n + nc, |r, c| match (r < n, c < n) {
            (true, true) => gram[(r, c)],
            (true, false) => rows[c - n].0[r],
            (false, true) => rows[r - n].0[c],
            (false, false) => 0.0,
        });
        let rhs = Mat::<f64>::from_fn(n + nc, 1, |r, _| if r < n { 0.0 } else { rows[r - n].1 });
        let sol = kkt.partial_piv_lu().solve(&rhs);
        let mut c = c;
        for (i, ci) in c.iter_mut().enumerate() {
            *ci += sol[(i, 0)];
        }
        if c.iter().any(|v| !v.is_finite()) {
            break;
        }
        set(fit, &c);
    }
    Err(failed(
        "passivity enforcement: not passive after 30 corrections".into(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A known rational response of the same form is recovered to round-off: two entries of
    /// a 2-DOF symmetric mobility with three pole pairs and one real pole.
    #[test]
    fn recovers_a_rational_response() {
        let truth = RationalFit {
            poles: vec![
                FitPole {
                    a: C::new(-30.0, 2.0e3),
                    pair: true,
                },
                FitPole {
                    a: C::new(-400.0, 9.0e3),
                    pair: true,
                },
                FitPole {
                    a: C::new(-2.0e3, 2.5e4),
                    pair: true,
                },
                FitPole {
                    a: C::new(-600.0, 0.0),
                    pair: false,
                },
            ],
            residues: vec![
                vec![C::new(1e-6, 2e-7), C::new(-3e-7, 1e-7)],
                vec![C::new(5e-7, -1e-7), C::new(2e-7, 3e-8)],
                vec![C::new(2e-7, 4e-8), C::new(-1e-7, 0.0)],
                vec![C::new(3e-7, 0.0), C::new(1e-7, 0.0)],
            ],
        };
        let s: Vec<C> = (0..200)
            .map(|i| {
                C::new(
                    0.0,
                    2.0 * std::f64::consts::PI * 50.0 * 200f64.powf(i as f64 / 199.0),
                )
            })
            .collect();
        let data: Vec<Vec<C>> = (0..2)
            .map(|e| s.iter().map(|&v| truth.eval(e, v)).collect())
            .collect();
        // Weights from entry 0's magnitude (entry 1 crosses zero; 1/|Y_1| would blow up).
        let weights: Vec<Vec<f64>> = vec![data[0].iter().map(|v| 1.0 / v.norm()).collect(); 2];
        let f = fit(&s, &data, &weights, 4, 10).unwrap();
        for (e, y) in data.iter().enumerate() {
            for (k, (v, d)) in s.iter().zip(y).enumerate() {
                let err = (f.eval(e, *v) - d).norm() * weights[e][k];
                // Exact model order plus one spare pair: the fit is exact up to the
                // conditioning of the least squares (~1e3 ε relative).
                assert!(err < 1e-8, "entry {e}: relative error {err}");
            }
        }
        assert!(f.poles.iter().all(|p| p.a.re < 0.0));
    }
}
