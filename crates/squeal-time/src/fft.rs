//! The discrete Fourier transform (radix-2, in place), for the spectra of the simulated
//! signals (and, in the tests, the rail's Green's functions).
//!
//! `X_m = Σ_k x_k exp(∓2πi mk/N)` (forward: minus sign; inverse: plus sign, no 1/N), by the
//! iterative Cooley–Tukey algorithm with bit-reversed input order (Cooley & Tukey, Math.
//! Comp. 19, 1965; e.g. Press et al., Numerical Recipes, 3rd ed., 2007, sect. 12.2). Twiddle
//! factors are computed directly (`cos`, `sin` of exact multiples), not by recurrence, so the
//! round-off stays at O(ε log N); they are tabulated once per length in an [`Fft`], stage by
//! stage (each stage's factors contiguous, read in order by its butterflies): stage `L`
//! takes `w_{k N/L}` of `w_k = exp(∓2πi k/N)`, whose argument `2π (k N/L)/N` is the stage's
//! own `2π k/L` scaled by a power of two, so every factor is bit-identical to computing it
//! per stage. Lengths must be powers of two; the callers pad.
//!
//! The spectra take [`RealFft::lines_of`]: the signal packed straight into bit-reversed
//! order with the first stage on the way, the lines handed out as they are separated,
//! compiled for AVX2 where the CPU has it (without fused multiply-adds: the same rounding
//! as the plain path, tested bit for bit against packing, `Fft::transform` and separating).
//!
//! A real signal of N samples goes through [`RealFft`]: its even and odd samples packed as
//! one complex signal of N/2, transformed, and separated (Press et al., Numerical Recipes,
//! 3rd ed., 2007, sect. 12.3.2): with `Z = FFT_{N/2}(x_{2j} + i x_{2j+1})`,
//! `X_k = E_k + e^{-2πik/N} O_k`, `E_k = (Z_k + Z*_{N/2-k})/2`,
//! `O_k = -i (Z_k - Z*_{N/2-k})/2`, k = 0 … N/2: half the work of the complex transform.

use num_complex::Complex64 as C;
use std::f64::consts::PI;

/// The smallest power of two not below `n` (at least 1).
pub fn next_power_of_two(n: usize) -> usize {
    n.max(1).next_power_of_two()
}

/// The transform of one length and direction with its twiddle factors tabulated, for
/// transforming many signals of that length.
#[derive(Debug, Clone)]
pub struct Fft {
    /// Every stage's factors one after the other, each stage's contiguous: for L = 2, 4,
    /// … N, `w_{k N/L} = exp(∓2πi kN/L / N)`, k < L/2 (N − 1 in all). The values of the
    /// table `exp(∓2πi k/N)` taken at stride N/L, so that the butterflies read them in order.
    stages: Vec<C>,
}

impl Fft {
    /// The transform of length `n` (a power of two); `inverse` selects the `+` sign.
    pub fn new(n: usize, inverse: bool) -> Self {
        debug_assert!(n.is_power_of_two());
        let sign = if inverse { 1.0 } else { -1.0 };
        let mut stages = Vec::with_capacity(n.saturating_sub(1));
        let mut len = 2;
        while len <= n {
            let stride = n / len;
            stages.extend((0..len / 2).map(|k| {
                let a = sign * 2.0 * PI * (k * stride) as f64 / n as f64;
                C::new(a.cos(), a.sin())
            }));
            len *= 2;
        }
        Self { stages }
    }

    /// In-place transform of `x` (of the planned length); no scaling. The whole complex
    /// transform is the tests' (of this module and of the rail's Green's functions); the
    /// spectra take [`RealFft::lines_of`].
    #[cfg(test)]
    pub fn transform(&self, x: &mut [C]) {
        let n = x.len();
        assert_eq!(n, self.stages.len() + 1, "FFT of the planned length");
        if n < 2 {
            return;
        }
        let bits = n.trailing_zeros();
        for i in 0..n {
            let j = bit_reversed(i, bits);
            if j > i {
                x.swap(i, j);
            }
        }
        self.butterflies(x);
    }

    /// The Cooley–Tukey stages on `x` in bit-reversed order (of the planned length, ≥ 2).
    #[cfg(test)]
    fn butterflies(&self, x: &mut [C]) {
        self.stages_from(x, 2, 0);
    }

    /// [`Self::butterflies`] on `x` after its first stage (of length 2).
    #[inline(always)]
    fn butterflies_after_first(&self, x: &mut [C]) {
        self.stages_from(x, 4, 1);
    }

    /// The stages of length `len`, 2 `len`, … N on `x`, their factors from `offset` on.
    #[inline(always)]
    fn stages_from(&self, x: &mut [C], mut len: usize, mut offset: usize) {
        while len <= x.len() {
            let half = len / 2;
            let w = &self.stages[offset..offset + half];
            for block in x.chunks_exact_mut(len) {
                let (lo, hi) = block.split_at_mut(half);
                for ((u, v), w) in lo.iter_mut().zip(hi.iter_mut()).zip(w) {
                    let (a, b) = (*u, *v * *w);
                    *u = a + b;
                    *v = a - b;
                }
            }
            offset += half;
            len *= 2;
        }
    }
}

/// `i` with its lowest `bits` bits in reverse order (`bits` ≥ 1).
fn bit_reversed(i: usize, bits: u32) -> usize {
    i.reverse_bits() >> (usize::BITS - bits)
}

/// The forward transform of real signals of one length N (a power of two, at least 2):
/// the lines k = 0 … N/2 of `X_k = Σ_n x_n exp(-2πi kn/N)`, from one complex transform of
/// N/2 (see the module documentation).
#[derive(Debug, Clone)]
pub struct RealFft {
    half: Fft,
    /// `exp(-2πi k/N)`, k ≤ N/2, computed directly like the complex twiddles.
    post: Vec<C>,
}

impl RealFft {
    /// The transform of length `n` (a power of two, at least 2).
    pub fn new(n: usize) -> Self {
        debug_assert!(n.is_power_of_two() && n >= 2);
        let post = (0..=n / 2)
            .map(|k| {
                let a = -2.0 * PI * k as f64 / n as f64;
                C::new(a.cos(), a.sin())
            })
            .collect();
        Self {
            half: Fft::new(n / 2, false),
            post,
        }
    }

    /// The planned length N.
    pub fn size(&self) -> usize {
        2 * (self.post.len() - 1)
    }

    /// The lines 0 … N/2 of the transform of `x` (of the planned length N), no scaling
    /// (the tests'; the spectra take [`Self::lines_of`]).
    #[cfg(test)]
    pub fn transform(&self, x: &[f64]) -> Vec<C> {
        assert_eq!(x.len(), self.size(), "real FFT of the planned length");
        let mut z = vec![C::new(0.0, 0.0); self.size() / 2];
        let mut lines = Vec::with_capacity(self.post.len());
        self.lines_of(|i| x[i], &mut z, |_, line| lines.push(line));
        lines
    }

    /// `each(k, X_k)` for the lines k = 0 … N/2, in order, of the signal whose sample `i`
    /// is `sample(i)` (i < N), transformed in `z` (N/2 long, any content): the signal is
    /// packed straight into bit-reversed order and the lines are separated as they are
    /// handed out, so that neither the signal nor its lines are stored. The same
    /// operations as packing, the complex transform and separating, so the same bits.
    pub fn lines_of(&self, sample: impl Fn(usize) -> f64, z: &mut [C], each: impl FnMut(usize, C)) {
        // Compiled for AVX2 where the CPU has it (two complex butterflies per register):
        // the same operations (no fused multiply-add), so the same bits.
        match pulp::x86::V3::try_new() {
            Some(simd) => simd.vectorize(|| self.lines(sample, z, each)),
            None => self.lines(sample, z, each),
        }
    }

    /// [`Self::lines_of`]'s work, inlined into its AVX2 and plain versions.
    #[inline(always)]
    fn lines(&self, sample: impl Fn(usize) -> f64, z: &mut [C], mut each: impl FnMut(usize, C)) {
        let half = self.post.len() - 1;
        assert_eq!(z.len(), half, "real FFT scratch of half the planned length");
        if half == 1 {
            z[0] = C::new(sample(0), sample(1));
        } else {
            // Packed in bit-reversed order with the first stage done on the way: its
            // butterflies pair the samples j and j + N/4 (the factor is 1, so the product
            // is the value itself, to the sign of a zero).
            let bits = half.trailing_zeros();
            let quarter = half / 2;
            for (m, pair) in z.chunks_exact_mut(2).enumerate() {
                let j = bit_reversed(2 * m, bits);
                let a = C::new(sample(2 * j), sample(2 * j + 1));
                let b = C::new(sample(2 * (j + quarter)), sample(2 * (j + quarter) + 1));
                pair[0] = a + b;
                pair[1] = a - b;
            }
            self.half.butterflies_after_first(z);
        }
        // X_k from Z_k and Z*_{N/2−k}, Z_{N/2} being Z_0.
        let line = |zk: C, zc: C, post: &C| {
            let zc = zc.conj();
            let even = (zk + zc) * 0.5;
            let odd = (zk - zc) * C::new(0.0, -0.5);
            even + post * odd
        };
        each(0, line(z[0], z[0], &self.post[0]));
        for k in 1..half {
            each(k, line(z[k], z[half - k], &self.post[k]));
        }
        each(half, line(z[0], z[0], &self.post[half]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(x: &[C], inverse: bool) -> Vec<C> {
        let n = x.len();
        let sign = if inverse { 1.0 } else { -1.0 };
        (0..n)
            .map(|m| {
                x.iter()
                    .enumerate()
                    .map(|(k, v)| {
                        let a = sign * 2.0 * PI * (m * k % n) as f64 / n as f64;
                        v * C::new(a.cos(), a.sin())
                    })
                    .sum()
            })
            .collect()
    }

    #[test]
    fn matches_the_direct_sum_and_inverts() {
        for n in [1usize, 2, 4, 8, 64, 512] {
            let x: Vec<C> = (0..n)
                .map(|k| C::new((0.7 * k as f64).sin() + 0.1, (1.3 * k as f64).cos()))
                .collect();
            for inverse in [false, true] {
                let mut y = x.clone();
                Fft::new(n, inverse).transform(&mut y);
                let d = direct(&x, inverse);
                let scale: f64 = x.iter().map(|v| v.norm()).sum();
                for (a, b) in y.iter().zip(&d) {
                    // Both sums round at O(ε N) of Σ|x|; 1e-13 of the scale is ~50 ε·N for N = 512.
                    assert!((a - b).norm() <= 1e-13 * scale, "n {n}: {a} vs {b}");
                }
            }
            let mut y = x.clone();
            Fft::new(n, false).transform(&mut y);
            Fft::new(n, true).transform(&mut y);
            for (a, b) in y.iter().zip(&x) {
                assert!((a / n as f64 - b).norm() <= 1e-14 * (1.0 + b.norm()));
            }
        }
    }

    #[test]
    fn real_transform_matches_the_complex_one() {
        // The same lines as the complex FFT of the real signal (which the direct sum checks
        // above), to the complex transform's own round-off (O(ε log N) of Σ|x|).
        for n in [2usize, 4, 8, 64, 1024, 16384] {
            let x: Vec<f64> = (0..n)
                .map(|k| (0.37 * k as f64).sin() + 0.2 * (2.9 * k as f64).cos() - 0.05)
                .collect();
            let mut full: Vec<C> = x.iter().map(|v| C::new(*v, 0.0)).collect();
            Fft::new(n, false).transform(&mut full);
            let real = RealFft::new(n).transform(&x);
            assert_eq!(real.len(), n / 2 + 1);
            let scale: f64 = x.iter().map(|v| v.abs()).sum();
            for (k, (a, b)) in real.iter().zip(&full).enumerate() {
                assert!(
                    (a - b).norm() <= 1e-14 * scale,
                    "n {n}, line {k}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn fused_real_transform_is_the_packed_complex_one_bit_for_bit() {
        // `lines_of` packs in bit-reversed order, does the first stage on the way and
        // separates without storing: the same operations as packing, `Fft::transform` and
        // separating (Press et al. 12.3.2), so the same values (== also equates ±0).
        for n in [2usize, 4, 8, 64, 16384] {
            let x: Vec<f64> = (0..n)
                .map(|k| (0.37 * k as f64).sin() + 0.2 * (2.9 * k as f64).cos() - 0.05)
                .collect();
            let half = n / 2;
            let mut z: Vec<C> = x.chunks_exact(2).map(|p| C::new(p[0], p[1])).collect();
            Fft::new(half, false).transform(&mut z);
            let reference: Vec<C> = (0..=half)
                .map(|k| {
                    let zk = z[k % half];
                    let zc = z[(half - k) % half].conj();
                    let a = -2.0 * PI * k as f64 / n as f64;
                    (zk + zc) * 0.5 + C::new(a.cos(), a.sin()) * ((zk - zc) * C::new(0.0, -0.5))
                })
                .collect();
            assert_eq!(RealFft::new(n).transform(&x), reference, "n {n}");
        }
    }

    #[test]
    fn powers_of_two() {
        assert_eq!(next_power_of_two(0), 1);
        assert_eq!(next_power_of_two(5), 8);
        assert_eq!(next_power_of_two(8), 8);
    }
}
