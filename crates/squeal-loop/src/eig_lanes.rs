//! Eigenvalues of [`LANES`] small complex matrices at once, in lock-step SIMD lanes: the
//! frequency scan's coarse grid, whose matrices are all known before any is solved.
//!
//! The algorithm is [`crate::eig_small`]'s (power-of-two scaling, Householder reduction to
//! Hessenberg form, explicitly shifted QR with Givens rotations from squared magnitudes,
//! Wilkinson shifts, deflation on squares; Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! Alg. 7.4.2 and 7.5.1), with every entry a vector of one value per matrix. Why: one 6×6
//! solve is bound by the latency of its chain of rotations (each needs a square root and a
//! division of the previous one's result), so more matrices in the other lanes are nearly
//! free; eight lanes fill two 4-wide registers where the CPU has them (pulp's runtime
//! dispatch, as in contact-fastsim; no fused operations, so the bits are the same on any
//! CPU), two independent chains in flight (eight lanes took 6 % less CPU than four over
//! rigid60's sweep: docs/performance.md).
//!
//! What lock-step changes: each QR step runs on the union of the lanes' active windows, each
//! lane with its own shift on its own window and the identity elsewhere (no shift on the
//! diagonal outside it, rotations c = 1, s = 0), so that a lane's deflated rows below its
//! window and its blocks above it (split off by a subdiagonal set to exactly zero) keep
//! their values (up to the sign of a zero). Every subdiagonal that passes the deflation test
//! is set to zero, not only the lowest. The shifts, deflations and iteration counts of a
//! lane depend on its own matrix only, and so does every value its eigenvalues are read
//! from: a matrix's eigenvalues are the same bits whichever matrices share its group
//! (tested, also on matrices with split-off blocks beside full ones). (Before the mask, the
//! blocks above a lane's window took its lane-mates' steps with its own shift: a unitary
//! similarity that kept their eigenvalues but not always their last bits, so regrouping the
//! grid, four lanes to eight, moved Re λ of rigid60's crossings by up to 2.2e-16.)

use crate::eig_small::{EPS2, MAX_N, SmallMat, givens, safe_range_factor};
use num_complex::Complex64 as C;

/// Matrices solved at once.
pub const LANES: usize = 8;

type V = [f64; LANES];

/// One complex entry per lane.
#[derive(Clone, Copy)]
struct Cv {
    re: V,
    im: V,
}

const ZV: V = [0.0; LANES];
const ZC: Cv = Cv { re: ZV, im: ZV };

#[inline(always)]
fn lanes(f: impl Fn(usize) -> f64) -> V {
    std::array::from_fn(f)
}

#[inline(always)]
fn norm_sqr(z: &Cv) -> V {
    lanes(|l| z.re[l] * z.re[l] + z.im[l] * z.im[l])
}

impl Cv {
    #[inline(always)]
    fn get(&self, l: usize) -> C {
        C::new(self.re[l], self.im[l])
    }

    #[inline(always)]
    fn set(&mut self, l: usize, z: C) {
        self.re[l] = z.re;
        self.im[l] = z.im;
    }
}

type Mat = [[Cv; MAX_N]; MAX_N];

/// The eigenvalues of the leading `n`×`n` blocks of `mats` (at most [`LANES`]; all with the
/// same `n`) into `out[k][..n]`, in the order they deflate; `ok[k]` false where the iteration
/// did not converge (the caller then falls back to faer, as for [`crate::eigenvalues`]).
pub fn eigenvalues_lanes(
    mats: &[SmallMat],
    n: usize,
    out: &mut [[C; MAX_N]; LANES],
    ok: &mut [bool; LANES],
) {
    debug_assert!(!mats.is_empty() && mats.len() <= LANES && n <= MAX_N);
    pulp::Arch::new().dispatch(Solve { mats, n, out, ok })
}

struct Solve<'a> {
    mats: &'a [SmallMat],
    n: usize,
    out: &'a mut [[C; MAX_N]; LANES],
    ok: &'a mut [bool; LANES],
}

impl pulp::WithSimd for Solve<'_> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        solve(self.mats, self.n, self.out, self.ok)
    }
}

/// The body of [`eigenvalues_lanes`] for any instruction set. Unused lanes repeat the last
/// matrix; their results are dropped.
#[inline(always)]
fn solve(mats: &[SmallMat], n: usize, out: &mut [[C; MAX_N]; LANES], ok: &mut [bool; LANES]) {
    let mut a: Mat = [[ZC; MAX_N]; MAX_N];
    let mut unscale = [1.0; LANES];
    for l in 0..LANES {
        let m = &mats[l.min(mats.len() - 1)];
        let (up, down) = safe_range_factor(m, n);
        unscale[l] = down;
        for i in 0..n {
            for j in 0..n {
                a[i][j].set(l, m[i][j] * up);
            }
        }
    }
    hessenberg(&mut a, n);
    // Per lane: rows hi.. are deflated (read out); QR steps taken, and since the last
    // deflation.
    let mut hi = [n; LANES];
    let mut iter = [0usize; LANES];
    let mut since = [0usize; LANES];
    *ok = [true; LANES];
    loop {
        zero_negligible_subdiagonals(&mut a, n);
        let (mut lo_all, mut hi_all) = (usize::MAX, 0usize);
        // Per lane the trailing 2×2 block (zero for a lane without a Wilkinson shift) or
        // the exceptional shift.
        let mut corner = [ZC; 4];
        let mut exceptional = [None; LANES];
        // Each lane's own active window, rows lo..=h; empty for a finished lane.
        let mut window = [(usize::MAX, 0usize); LANES];
        for l in 0..LANES {
            // Read out the 1×1 blocks at the bottom of the lane's active window.
            while hi[l] > 0 && (hi[l] == 1 || a[hi[l] - 1][hi[l] - 2].get(l) == C::new(0.0, 0.0)) {
                hi[l] -= 1;
                out[l][hi[l]] = a[hi[l]][hi[l]].get(l) * unscale[l];
                since[l] = 0;
            }
            if hi[l] == 0 {
                continue;
            }
            iter[l] += 1;
            since[l] += 1;
            if iter[l] > 60 * MAX_N {
                ok[l] = false;
                hi[l] = 0;
                continue;
            }
            let h = hi[l] - 1;
            let mut lo = h - 1;
            while lo > 0 && a[lo][lo - 1].get(l) != C::new(0.0, 0.0) {
                lo -= 1;
            }
            lo_all = lo_all.min(lo);
            hi_all = hi_all.max(h);
            window[l] = (lo, h);
            if since[l] % 11 == 10 {
                // Exceptional shift against cycling.
                let sub = a[h][h - 1].get(l);
                exceptional[l] =
                    Some(a[h][h].get(l) + C::new(0.75 * crate::eig_small::abs(sub), 0.0));
            } else {
                // The trailing 2×2 block of the window, for the Wilkinson shift.
                corner[0].set(l, a[h - 1][h - 1].get(l));
                corner[1].set(l, a[h - 1][h].get(l));
                corner[2].set(l, a[h][h - 1].get(l));
                corner[3].set(l, a[h][h].get(l));
            }
        }
        if hi_all == 0 {
            break;
        }
        let mut shift = wilkinson_lanes(&corner);
        for (l, e) in exceptional.iter().enumerate() {
            if let Some(e) = e {
                shift.set(l, *e);
            }
        }
        qr_step(&mut a, lo_all, hi_all, &shift, &window);
    }
}

/// [`crate::eig_small::wilkinson`]'s shift of the 2×2 blocks [[a, b], [c, d]] = `corner` in every lane, the
/// same operations lane by lane (so the same bits: a square root is correctly rounded in a
/// vector as in a scalar), with [`crate::eig_small::abs`]'s scaled norm in a lane whose
/// square is not a normal number. Vectorised because eight scalar shifts per QR step, two
/// square roots each, were 4 % of a rigid-rail sweep.
#[inline(always)]
fn wilkinson_lanes([a, b, c, d]: &[Cv; 4]) -> Cv {
    // half = (a − d)/2, z = half² + bc.
    let hr = lanes(|l| (a.re[l] - d.re[l]) * 0.5);
    let hi = lanes(|l| (a.im[l] - d.im[l]) * 0.5);
    let zr = lanes(|l| (hr[l] * hr[l] - hi[l] * hi[l]) + (b.re[l] * c.re[l] - b.im[l] * c.im[l]));
    let zi = lanes(|l| (hr[l] * hi[l] + hi[l] * hr[l]) + (b.re[l] * c.im[l] + b.im[l] * c.re[l]));
    // disc = √z (eig_small's algebraic square root).
    let z2 = lanes(|l| zr[l] * zr[l] + zi[l] * zi[l]);
    let mut mag = lanes(|l| z2[l].sqrt());
    for l in 0..LANES {
        if !(f64::MIN_POSITIVE..=f64::MAX).contains(&z2[l]) {
            mag[l] = crate::eig_small::abs(C::new(zr[l], zi[l]));
        }
    }
    let t = lanes(|l| (0.5 * (zr[l].abs() + mag[l])).sqrt());
    let zero = lanes(|l| {
        if zr[l] == 0.0 && zi[l] == 0.0 {
            1.0
        } else {
            0.0
        }
    });
    let dr = lanes(|l| {
        let v = if zr[l] >= 0.0 {
            t[l]
        } else {
            zi[l].abs() / (2.0 * t[l])
        };
        if zero[l] != 0.0 { 0.0 } else { v }
    });
    let di = lanes(|l| {
        let v = if zr[l] >= 0.0 {
            zi[l] / (2.0 * t[l])
        } else {
            t[l].copysign(zi[l])
        };
        if zero[l] != 0.0 { 0.0 } else { v }
    });
    // d + (half ± disc), the sign away from half.
    let away = lanes(|l| {
        if hr[l] * dr[l] + hi[l] * di[l] < 0.0 {
            1.0
        } else {
            -1.0
        }
    });
    Cv {
        re: lanes(|l| d.re[l] + (hr[l] + away[l] * dr[l])),
        im: lanes(|l| d.im[l] + (hi[l] + away[l] * di[l])),
    }
}

/// Sets every subdiagonal entry h with |h|² ≤ ε² (|a|² + |d|²) (its diagonal neighbours a,
/// d) to zero, in every lane.
#[inline(always)]
fn zero_negligible_subdiagonals(a: &mut Mat, n: usize) {
    for p in 1..n {
        let off = norm_sqr(&a[p][p - 1]);
        let (d0, d1) = (norm_sqr(&a[p][p]), norm_sqr(&a[p - 1][p - 1]));
        let sub = &mut a[p][p - 1];
        for l in 0..LANES {
            // As the scalar test: a NaN never deflates.
            let negligible = off[l] <= EPS2 * (d0[l] + d1[l]);
            let keep = !negligible;
            sub.re[l] = if keep { sub.re[l] } else { 0.0 };
            sub.im[l] = if keep { sub.im[l] } else { 0.0 };
        }
    }
}

/// Householder reduction of the leading n×n blocks to upper Hessenberg form; a column
/// already zero below the subdiagonal gets the identity (β = 0).
#[inline(always)]
fn hessenberg(a: &mut Mat, n: usize) {
    for k in 0..n.saturating_sub(2) {
        let mut norm2 = ZV;
        for row in a.iter().take(n).skip(k + 1) {
            let s = norm_sqr(&row[k]);
            norm2 = lanes(|l| norm2[l] + s[l]);
        }
        let x0 = a[k + 1][k];
        // The phase of x0 from x0 scaled to unit largest component, so that its square
        // cannot underflow; 1 for x0 = 0.
        let mut alpha = ZC;
        for l in 0..LANES {
            let norm = norm2[l].sqrt();
            let m = x0.re[l].abs().max(x0.im[l].abs());
            let (pr, pi) = if m > 0.0 {
                let (xr, xi) = (x0.re[l] / m, x0.im[l] / m);
                let r = (xr * xr + xi * xi).sqrt();
                (xr / r, xi / r)
            } else {
                (1.0, 0.0)
            };
            alpha.re[l] = -pr * norm;
            alpha.im[l] = -pi * norm;
        }
        let mut v = [ZC; MAX_N];
        for i in k + 1..n {
            v[i] = a[i][k];
        }
        v[k + 1].re = lanes(|l| v[k + 1].re[l] - alpha.re[l]);
        v[k + 1].im = lanes(|l| v[k + 1].im[l] - alpha.im[l]);
        let mut vnorm2 = ZV;
        for vi in v.iter().take(n).skip(k + 1) {
            let s = norm_sqr(vi);
            vnorm2 = lanes(|l| vnorm2[l] + s[l]);
        }
        let beta = lanes(|l| {
            if vnorm2[l] > 0.0 {
                2.0 / vnorm2[l]
            } else {
                0.0
            }
        });
        // Left: A <- (I - beta v v*) A on rows k+1..n.
        for j in k..n {
            let mut s = ZC;
            for i in k + 1..n {
                let (x, y) = (&v[i], &a[i][j]);
                // conj(v) a
                s.re = lanes(|l| s.re[l] + (x.re[l] * y.re[l] + x.im[l] * y.im[l]));
                s.im = lanes(|l| s.im[l] + (x.re[l] * y.im[l] - x.im[l] * y.re[l]));
            }
            let s = Cv {
                re: lanes(|l| s.re[l] * beta[l]),
                im: lanes(|l| s.im[l] * beta[l]),
            };
            for i in k + 1..n {
                let x = v[i];
                let y = &mut a[i][j];
                y.re = lanes(|l| y.re[l] - (x.re[l] * s.re[l] - x.im[l] * s.im[l]));
                y.im = lanes(|l| y.im[l] - (x.re[l] * s.im[l] + x.im[l] * s.re[l]));
            }
        }
        // Right: A <- A (I - beta v v*) on columns k+1..n.
        for row in a.iter_mut().take(n) {
            let mut s = ZC;
            for j in k + 1..n {
                let (x, y) = (&row[j], &v[j]);
                s.re = lanes(|l| s.re[l] + (x.re[l] * y.re[l] - x.im[l] * y.im[l]));
                s.im = lanes(|l| s.im[l] + (x.re[l] * y.im[l] + x.im[l] * y.re[l]));
            }
            let s = Cv {
                re: lanes(|l| s.re[l] * beta[l]),
                im: lanes(|l| s.im[l] * beta[l]),
            };
            for j in k + 1..n {
                let y = v[j];
                let x = &mut row[j];
                // s conj(v)
                x.re = lanes(|l| x.re[l] - (s.re[l] * y.re[l] + s.im[l] * y.im[l]));
                x.im = lanes(|l| x.im[l] - (s.im[l] * y.re[l] - s.re[l] * y.im[l]));
            }
        }
        a[k + 1][k] = alpha;
        for row in a.iter_mut().take(n).skip(k + 2) {
            row[k] = ZC;
        }
    }
}

/// Rotations that map (x, y) to (r, 0) in every lane ([`givens`]'s fast formula from
/// squares; a lane where a square is not a normal number takes [`givens`] itself).
#[inline(always)]
fn givens_lanes(x: &Cv, y: &Cv) -> (V, Cv) {
    let f = norm_sqr(x);
    let g = norm_sqr(y);
    let fg = lanes(|l| f[l] * (f[l] + g[l]));
    let t = lanes(|l| 1.0 / fg[l].sqrt());
    let c = lanes(|l| f[l] * t[l]);
    // x conj(y) t
    let mut s = Cv {
        re: lanes(|l| (x.re[l] * y.re[l] + x.im[l] * y.im[l]) * t[l]),
        im: lanes(|l| (x.im[l] * y.re[l] - x.re[l] * y.im[l]) * t[l]),
    };
    let mut c = c;
    for l in 0..LANES {
        if g[l] == 0.0 {
            // y = 0 (a split or a deflated row): exactly the identity.
            c[l] = 1.0;
            s.re[l] = 0.0;
            s.im[l] = 0.0;
        } else if !(f[l] >= f64::MIN_POSITIVE && (f64::MIN_POSITIVE..=f64::MAX).contains(&fg[l])) {
            let (cl, sl) = givens(x.get(l), y.get(l));
            c[l] = cl;
            s.set(l, sl);
        }
    }
    (c, s)
}

/// One explicitly shifted QR step on rows and columns lo..=hi, the union of the lanes' own
/// windows `window[l]` (rows lo_l..=h_l): lane l with shift σ_l on its window, H − σI = QR,
/// H ← RQ + σI, and the identity outside it (no shift on its diagonal, rotations c = 1,
/// s = 0), so that its split-off blocks keep their bits and a lane computes what
/// [`crate::eigenvalues`] computes for its matrix alone, whatever its lane-mates' windows.
#[inline(always)]
fn qr_step(a: &mut Mat, lo: usize, hi: usize, shift: &Cv, window: &[(usize, usize); LANES]) {
    let inside = |l: usize, i: usize| window[l].0 <= i && i <= window[l].1;
    for (i, row) in a.iter_mut().enumerate().take(hi + 1).skip(lo) {
        let d = &mut row[i];
        d.re = lanes(|l| {
            if inside(l, i) {
                d.re[l] - shift.re[l]
            } else {
                d.re[l]
            }
        });
        d.im = lanes(|l| {
            if inside(l, i) {
                d.im[l] - shift.im[l]
            } else {
                d.im[l]
            }
        });
    }
    let mut rot = [(ZV, ZC); MAX_N];
    for k in lo..hi {
        let (mut c, mut s) = givens_lanes(&a[k][k], &a[k + 1][k]);
        for l in 0..LANES {
            // Rotation k mixes rows k and k + 1: inside the window only if both are.
            if !(inside(l, k) && k < window[l].1) {
                c[l] = 1.0;
                s.re[l] = 0.0;
                s.im[l] = 0.0;
            }
        }
        rot[k] = (c, s);
        let (top, bottom) = a.split_at_mut(k + 1);
        let (rk, rk1) = (&mut top[k], &mut bottom[0]);
        for j in k..=hi {
            let (x, y) = (rk[j], rk1[j]);
            // x' = c x + s y, y' = c y − conj(s) x
            rk[j] = Cv {
                re: lanes(|l| c[l] * x.re[l] + (s.re[l] * y.re[l] - s.im[l] * y.im[l])),
                im: lanes(|l| c[l] * x.im[l] + (s.re[l] * y.im[l] + s.im[l] * y.re[l])),
            };
            rk1[j] = Cv {
                re: lanes(|l| c[l] * y.re[l] - (s.re[l] * x.re[l] + s.im[l] * x.im[l])),
                im: lanes(|l| c[l] * y.im[l] - (s.re[l] * x.im[l] - s.im[l] * x.re[l])),
            };
        }
    }
    for k in lo..hi {
        let (c, s) = rot[k];
        for row in a.iter_mut().take((k + 2).min(hi + 1)).skip(lo) {
            let (x, y) = (row[k], row[k + 1]);
            // x' = c x + y conj(s), y' = c y − x s
            row[k] = Cv {
                re: lanes(|l| c[l] * x.re[l] + (y.re[l] * s.re[l] + y.im[l] * s.im[l])),
                im: lanes(|l| c[l] * x.im[l] + (y.im[l] * s.re[l] - y.re[l] * s.im[l])),
            };
            row[k + 1] = Cv {
                re: lanes(|l| c[l] * y.re[l] - (x.re[l] * s.re[l] - x.im[l] * s.im[l])),
                im: lanes(|l| c[l] * y.im[l] - (x.re[l] * s.im[l] + x.im[l] * s.re[l])),
            };
        }
    }
    for (i, row) in a.iter_mut().enumerate().take(hi + 1).skip(lo) {
        let d = &mut row[i];
        d.re = lanes(|l| {
            if inside(l, i) {
                d.re[l] + shift.re[l]
            } else {
                d.re[l]
            }
        });
        d.im = lanes(|l| {
            if inside(l, i) {
                d.im[l] + shift.im[l]
            } else {
                d.im[l]
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eig_small::eigenvalues;
    use crate::eig_small::tests::{assert_same_spectrum, faer_eigenvalues};
    use faer::linalg::solvers::DenseSolveCore;
    use rand::{RngExt, SeedableRng};

    const Z: C = C::new(0.0, 0.0);

    fn random(n: usize, rng: &mut rand_pcg::Pcg64Mcg) -> SmallMat {
        let mut a = [[Z; MAX_N]; MAX_N];
        for row in a.iter_mut().take(n) {
            for v in row.iter_mut().take(n) {
                *v = C::new(rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5);
            }
        }
        a
    }

    fn solve(mats: &[SmallMat], n: usize) -> ([[C; MAX_N]; LANES], [bool; LANES]) {
        let mut out = [[Z; MAX_N]; LANES];
        let mut ok = [false; LANES];
        eigenvalues_lanes(mats, n, &mut out, &mut ok);
        (out, ok)
    }

    /// Random matrices of every size, in groups of one to [`LANES`]: the spectra of faer and of
    /// the one-matrix solver.
    #[test]
    fn agrees_with_faer_and_the_one_matrix_solver_on_random_matrices() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(21);
        for n in 1..=MAX_N {
            for count in 1..=LANES {
                for _ in 0..50 {
                    let mats: Vec<SmallMat> = (0..count).map(|_| random(n, &mut rng)).collect();
                    let (out, ok) = solve(&mats, n);
                    for (k, m) in mats.iter().enumerate() {
                        assert!(ok[k]);
                        assert_same_spectrum(&out[k][..n], &faer_eigenvalues(m, n), 1e-10);
                        let mut single = [Z; MAX_N];
                        assert!(eigenvalues(&mut m.clone(), n, &mut single));
                        assert_same_spectrum(&out[k][..n], &single[..n], 1e-10);
                    }
                }
            }
        }
    }

    /// The runtime-dispatched solver (AVX2 where the CPU has it) against the same body
    /// compiled for the baseline: the same bits (on a CPU without AVX2 both are the
    /// baseline).
    #[test]
    fn dispatched_solve_is_the_baseline_solve_bit_for_bit() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(66);
        for n in [3, MAX_N] {
            for _ in 0..100 {
                let mats: Vec<SmallMat> = (0..LANES).map(|_| random(n, &mut rng)).collect();
                let (dispatched, ok) = solve(&mats, n);
                let mut baseline = [[Z; MAX_N]; LANES];
                let mut ok_baseline = [false; LANES];
                super::solve(&mats, n, &mut baseline, &mut ok_baseline);
                assert_eq!((dispatched, ok), (baseline, ok_baseline));
            }
        }
    }

    /// X D X⁻¹ with clustered and repeated eigenvalues in D (X random, so the clusters are
    /// not aligned with the axes), and a defective Jordan block, against D itself.
    #[test]
    fn clustered_repeated_and_defective_eigenvalues() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(33);
        let spectra: [[C; MAX_N]; 4] = [
            // Two clusters 1e-8 apart and a repeated pair.
            [
                C::new(1.0, 0.0),
                C::new(1.0 + 1e-8, 0.0),
                C::new(1.0, 1e-8),
                C::new(-0.5, 0.5),
                C::new(-0.5, 0.5),
                C::new(2.0, -1.0),
            ],
            // All six equal (the matrix is a multiple of the identity in any basis).
            [C::new(0.3, -0.7); MAX_N],
            // Three pairs, each repeated.
            [
                C::new(1.0, 1.0),
                C::new(1.0, 1.0),
                C::new(-1.0, 0.0),
                C::new(-1.0, 0.0),
                C::new(0.0, 2.0),
                C::new(0.0, 2.0),
            ],
            // Moduli spread over six decades (the loop's spread).
            [
                C::new(1e-3, 0.0),
                C::new(0.0, 1e-2),
                C::new(0.1, 0.1),
                C::new(1.0, -0.2),
                C::new(-10.0, 3.0),
                C::new(1e3, 1.0),
            ],
        ];
        for _ in 0..25 {
            let mats: Vec<SmallMat> = spectra
                .iter()
                .map(|d| {
                    let x = random(MAX_N, &mut rng);
                    let xm = faer::Mat::<C>::from_fn(MAX_N, MAX_N, |i, j| x[i][j]);
                    let dm =
                        faer::Mat::<C>::from_fn(MAX_N, MAX_N, |i, j| if i == j { d[i] } else { Z });
                    let inv = xm.partial_piv_lu().inverse();
                    let m = &xm * &dm * &inv;
                    let mut a = [[Z; MAX_N]; MAX_N];
                    for i in 0..MAX_N {
                        for j in 0..MAX_N {
                            a[i][j] = m[(i, j)];
                        }
                    }
                    a
                })
                .collect();
            let (out, ok) = solve(&mats, MAX_N);
            for (k, d) in spectra.iter().enumerate() {
                assert!(ok[k]);
                // Repeated eigenvalues of a non-normal matrix are found to about √ε (a
                // double eigenvalue perturbed by ε‖X‖‖X⁻¹‖ splits by its square root).
                assert_same_spectrum(&out[k], d, 1e-6);
            }
        }
        // A 3×3 Jordan block (one eigenvalue, defective: determined to ε^(1/3)) beside
        // random matrices.
        let mut jordan = [[Z; MAX_N]; MAX_N];
        for i in 0..3 {
            jordan[i][i] = C::new(2.0, 1.0);
            if i < 2 {
                jordan[i][i + 1] = C::new(1.0, 0.0);
            }
        }
        let (out, ok) = solve(&[jordan, jordan], 3);
        assert!(ok[0] && ok[1]);
        assert!(
            out[0][..3]
                .iter()
                .all(|v| (v - C::new(2.0, 1.0)).norm() < 1e-4)
        );
    }

    /// A matrix's eigenvalues are the same bits in any lane, beside any other matrices
    /// (unit scale, 1e±150, 1e±300, one with NaN), and the NaN lane alone fails.
    #[test]
    fn lanes_do_not_interact() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(44);
        let scaled = |a: &SmallMat, s: f64| {
            let mut b = *a;
            for v in b.iter_mut().flatten() {
                *v *= s;
            }
            b
        };
        for _ in 0..40 {
            let base = random(MAX_N, &mut rng);
            let (alone, ok) = solve(&[base], MAX_N);
            assert!(ok[0]);
            let mut nan = random(MAX_N, &mut rng);
            nan[2][3] = C::new(f64::NAN, 0.0);
            // The NaN matrix third, the rest random at unit scale.
            let mut others = vec![
                scaled(&random(MAX_N, &mut rng), 1e-300),
                scaled(&random(MAX_N, &mut rng), 1e150),
                nan,
            ];
            while others.len() < LANES - 1 {
                others.push(random(MAX_N, &mut rng));
            }
            for lane in 0..LANES {
                let mut mats = others.clone();
                mats.insert(lane, base);
                let (out, ok) = solve(&mats, MAX_N);
                assert!(ok[lane]);
                assert_eq!(out[lane], alone[0], "lane {lane}");
                let nan_lane = if lane <= 2 { 3 } else { 2 };
                assert!(!ok[nan_lane]);
            }
        }
    }

    /// A lane's eigenvalues are the bits of its matrix solved alone, also for matrices that
    /// split into blocks (block upper triangular: the Hessenberg form keeps the zero
    /// subdiagonal, and the lower block iterates while the upper one waits) beside full
    /// ones, whose windows span the whole matrix (the unmasked steps failed this).
    #[test]
    fn split_blocks_keep_their_bits_beside_other_lanes() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(77);
        for _ in 0..200 {
            let n = rng.random_range(1..=MAX_N);
            let mats: Vec<SmallMat> = (0..LANES)
                .map(|_| {
                    let mut a = random(n, &mut rng);
                    if n > 1 && rng.random::<bool>() {
                        // Zero below the diagonal blocks split at p.
                        let p = rng.random_range(1..n);
                        for row in a.iter_mut().take(n).skip(p) {
                            for v in row.iter_mut().take(p) {
                                *v = Z;
                            }
                        }
                    }
                    a
                })
                .collect();
            let (out, ok) = solve(&mats, n);
            for (l, m) in mats.iter().enumerate() {
                let (alone, ok_alone) = solve(std::slice::from_ref(m), n);
                assert!(ok[l] && ok_alone[0]);
                assert_eq!(out[l][..n], alone[0][..n], "n {n}, lane {l}");
            }
        }
    }

    /// Entries near 1e±150 and 1e±300 (their squares would under- or overflow unscaled)
    /// against faer on the unit-scale matrix, and a matrix of scale 1e150 with entries of
    /// 1e-150 relative.
    #[test]
    fn extreme_scales_agree_with_faer() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(55);
        for _ in 0..50 {
            let a = random(MAX_N, &mut rng);
            let reference = faer_eigenvalues(&a, MAX_N);
            let factors = [1e-300, 1e-150, 1e150, 1e300];
            let mats: Vec<SmallMat> = factors
                .iter()
                .map(|&s| {
                    let mut b = a;
                    for v in b.iter_mut().flatten() {
                        *v *= s;
                    }
                    b
                })
                .collect();
            let (out, ok) = solve(&mats, MAX_N);
            for (k, s) in factors.iter().enumerate() {
                assert!(ok[k]);
                let back: Vec<C> = out[k].iter().map(|v| v / s).collect();
                assert_same_spectrum(&back, &reference, 1e-10);
            }
            let mut tiny = a;
            tiny[3][1] = C::new(1e-300, -1e-300);
            tiny[5][0] = C::new(0.0, 1e-300);
            tiny[2][2] = C::new(1e-300, 0.0);
            let reference = faer_eigenvalues(&tiny, MAX_N);
            let mut big = tiny;
            for v in big.iter_mut().flatten() {
                *v *= 1e150;
            }
            let (out, ok) = solve(&[big, a], MAX_N);
            assert!(ok[0]);
            let back: Vec<C> = out[0].iter().map(|v| v / 1e150).collect();
            assert_same_spectrum(&back, &reference, 1e-10);
        }
    }
}
