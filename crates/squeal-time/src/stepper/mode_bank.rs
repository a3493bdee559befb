//! The wheel's modes as a structure of arrays: one contiguous row per quantity over the modes
//! (padded to a whole number of [`W`]-wide blocks with inert modes), so that the per-step
//! pass runs across the modes in vector registers instead of along each mode's short
//! vectors.
//!
//! The pass ([`ModeBank::pass`]) is the former per-mode loop of `Stepper::modal_pass`: the
//! modal force `p = ψ_m · f`, with `commit` the end-of-step state `x = x* + b p`, the record
//! phase's sums over that state, and the next prediction `x* = Φ x + a p` with its `Σ ψ_m x*`.
//! Each mode's own arithmetic is unchanged (the same operations in the same order: p, x and
//! x* are the same bits as before); the sums over the modes are formed in [`W`] interleaved
//! partial sums (mode m in partial m mod W), added at the end in a fixed order, so they
//! differ from the mode-order sums by round-off only (≈ 473 ε relative at most) and are the
//! same on every CPU and thread count. Compiled for AVX2 where the CPU has it (pulp's `V3`
//! token, checked at run time), the row sums in explicit four-lane registers ([`Quad`]); no
//! operation is fused, so the bits do not depend on it (tested against the plain path). The
//! row sums run several rows side by side so that the adder's latency is not the bound:
//! the pass's share of case 0's profile went from 11.1 % to 9.7 % (docs/performance.md,
//! issue 20 fifth pass). The state and the sums run chunk by chunk of [`CHUNK`] blocks, so
//! that the rows are read from the L2 cache once per step, not once per sum (the partial sums
//! carried across the chunks: the same bits); the pass's share 10.2 % → 8.0 % (sixth pass).
//! The committed state's `Σ ψ_m x_m` is not summed over the modes: `x = x* + b p`, so it is
//! the last pass's `Σ ψ_m x*_m` plus `(Σ_m b_m ψ_m ψ_mᵀ) f` (round-off apart; only recorded,
//! never fed back). The rows are whole chunks long, indexed as fixed-size arrays (no bounds
//! checks), with a one-line stagger so that rows of a multiple of 4 KiB do not put the same
//! block of every row into one L1 set; the pass's instructions −31 % (seventh pass).

use super::{ModalSums, ModeState};
use crate::dense::{Mat8, ND, add_mul};

/// Modes per block: one AVX2 register of `f64`.
const W: usize = 4;

/// Blocks per chunk of the pass: the state loop and every row sum run over one chunk before
/// the next (its ≈ 30 rows, 15 KB, stay in the L1 cache), instead of each sum streaming the
/// whole bank (≈ 110 KB for 473 modes) from L2 again.
const CHUNK: usize = 16;

/// Inert blocks after a row's whole chunks (one cache line): rows of whole chunks are
/// multiples of 4 KiB long (16 blocks × 32 B × 8 chunks for 473 modes), so that, allocated one
/// after the other, the same block of every row would fall in the same L1 cache set (8 ways
/// for some 30 rows) and alias in the store-to-load check; the stagger moves each row by a line.
const STAGGER: usize = 2;

/// The W partial sums of a row sum, carried from chunk to chunk.
type Partials = [f64; W];

/// One quantity over all modes, block by block.
type Row = Vec<[f64; W]>;

/// The modes' steps, shapes and states, row by row (see the module docs).
pub(super) struct ModeBank {
    /// Number of real modes (the rest of the last block is inert: zero shapes and state).
    modes: usize,
    /// Contact-frame shapes ψ, one row per contact DOF.
    psi: [Row; ND],
    /// Point-0 shapes φ, one row per DOF of point 0.
    phi0: [Row; 6],
    /// Φ, a and b of each mode's exact step.
    phi: [[Row; 2]; 2],
    a: [Row; 2],
    b: [Row; 2],
    /// 2ζω and ω² (damping power and energy).
    damping: Row,
    omega2: Row,
    /// State (q, q̇), its prediction x* and the modal force p of the last step end.
    x: [Row; 2],
    x_pred: [Row; 2],
    p: Row,
    /// The modal part of the end-of-step response to the end-of-step force,
    /// `Σ_m b_{m,k} ψ_m ψ_mᵀ` (k = 0 displacement, 1 velocity), formed in mode order.
    response: [Mat8; 2],
    /// `Σ ψ_m x*_m` of the last pass (displacement, velocity): with `response`, the
    /// committed `Σ ψ_m x_m` of the next (module docs).
    predicted: [[f64; ND]; 2],
}

/// The W partial sums of one quantity, added in a fixed order.
fn reduce(v: [f64; W]) -> f64 {
    (v[0] + v[1]) + (v[2] + v[3])
}

impl ModeBank {
    /// The bank of `modes` (their order is kept: mode m is lane m mod W of block m / W).
    pub fn new(modes: &[ModeState]) -> Self {
        // Whole chunks of blocks, so that the pass indexes fixed-size arrays (no checks), and
        // a stagger past them (inert, never in a chunk).
        let blocks = modes.len().div_ceil(W).div_ceil(CHUNK) * CHUNK + STAGGER;
        let row = |f: &dyn Fn(&ModeState) -> f64| -> Row {
            let mut r = vec![[0.0; W]; blocks];
            for (m, mode) in modes.iter().enumerate() {
                r[m / W][m % W] = f(mode);
            }
            r
        };
        Self {
            modes: modes.len(),
            psi: std::array::from_fn(|i| row(&|m| m.psi[i])),
            phi0: std::array::from_fn(|d| row(&|m| m.phi0[d])),
            phi: std::array::from_fn(|i| std::array::from_fn(|j| row(&|m| m.step.phi[i][j]))),
            a: std::array::from_fn(|i| row(&|m| m.step.a[i])),
            b: std::array::from_fn(|i| row(&|m| m.step.b[i])),
            damping: row(&|m| 2.0 * m.zeta * m.omega),
            omega2: row(&|m| m.omega * m.omega),
            x: std::array::from_fn(|i| row(&|m| m.x[i])),
            x_pred: [row(&|_| 0.0), row(&|_| 0.0)],
            p: row(&|_| 0.0),
            response: std::array::from_fn(|k| {
                let mut c = [[0.0; ND]; ND];
                for m in modes {
                    for (i, ci) in c.iter_mut().enumerate() {
                        for (j, cij) in ci.iter_mut().enumerate() {
                            *cij += m.step.b[k] * m.psi[i] * m.psi[j];
                        }
                    }
                }
                c
            }),
            predicted: [[0.0; ND]; 2],
        }
    }

    /// `Σ_m b_{m,k} ψ_m ψ_mᵀ` (k = 0 displacement, 1 velocity): the modes' part of the
    /// implicit matrices.
    pub fn response(&self) -> &[Mat8; 2] {
        &self.response
    }

    /// The modal velocities q̇ in mode order.
    pub fn velocities(&self) -> &[f64] {
        &self.x[1].as_flattened()[..self.modes]
    }

    /// `Σ_m ψ_m q̇_m` over the first `nd` contact DOFs (the start's wheel velocity).
    pub fn contact_velocity(&self, nd: usize) -> [f64; ND] {
        let mut v = [0.0; ND];
        for (i, vi) in v.iter_mut().enumerate().take(nd) {
            *vi = row_dot(Quad::Plain, &self.psi[i], &self.x[1]);
        }
        v
    }

    /// The one pass per step over the modes for the end-of-step force f (module docs): the
    /// sums over the committed state and `Σ ψ_m x*_m` (displacement, velocity).
    pub fn pass(&mut self, f: &[f64; ND], nd: usize, commit: bool) -> (ModalSums, [[f64; ND]; 2]) {
        #[cfg(target_arch = "x86_64")]
        let avx2 = pulp::x86::V3::try_new();
        #[cfg(not(target_arch = "x86_64"))]
        let avx2: Option<()> = None;
        let op = Pass {
            bank: self,
            f,
            nd,
            commit,
            quad: avx2.map_or(Quad::Plain, Quad::Avx2),
        };
        match avx2 {
            #[cfg(target_arch = "x86_64")]
            // The trait's entry: `with_simd` inlined into the target-feature function
            // (through a closure, LLVM may keep the body out of it, with the intrinsics as calls).
            Some(simd) => pulp::Simd::vectorize(simd, op),
            _ => pulp::WithSimd::with_simd(op, pulp::Scalar::new()),
        }
    }
}

/// How the four lanes of a block are multiplied and added: in one AVX2 register where the
/// CPU has it (explicitly: written over the blocks, the vectoriser splits each lane into its
/// own reduction across blocks instead), else as plain arrays. The same IEEE product and sum
/// per lane either way, so the same bits.
#[derive(Clone, Copy)]
enum Quad {
    #[cfg(target_arch = "x86_64")]
    Avx2(pulp::x86::V3),
    Plain,
}

/// `Σ_m x_m y_m` over two rows, in W partial sums.
#[inline(always)]
fn row_dot(quad: Quad, x: &[[f64; W]], y: &[[f64; W]]) -> f64 {
    let mut s = [[0.0; W]];
    dots(quad, &mut s, [x], [y]);
    reduce(s[0])
}

/// N row sums `Σ_m x_{r,m} y_{r,m}` side by side, added to their W partial sums `s`: N
/// independent chains of additions, so that the adder's latency is not the bound. Each
/// partial adds its blocks in block order, so a sum over the chunks of a row is the same bits
/// as over the whole row.
#[inline(always)]
fn dots<const N: usize>(
    quad: Quad,
    s: &mut [Partials; N],
    x: [&[[f64; W]]; N],
    y: [&[[f64; W]]; N],
) {
    let blocks = x.iter().chain(&y).map(|r| r.len()).min().unwrap_or(0);
    match quad {
        #[cfg(target_arch = "x86_64")]
        Quad::Avx2(simd) => {
            let quad = |b: &[f64; W]| pulp::f64x4(b[0], b[1], b[2], b[3]);
            let mut v = s.map(|p| quad(&p));
            for k in 0..blocks {
                for r in 0..N {
                    v[r] = simd.add_f64x4(v[r], simd.mul_f64x4(quad(&x[r][k]), quad(&y[r][k])));
                }
            }
            *s = v.map(|v| [v.0, v.1, v.2, v.3]);
        }
        Quad::Plain => {
            for k in 0..blocks {
                for r in 0..N {
                    for l in 0..W {
                        s[r][l] += x[r][k][l] * y[r][k][l];
                    }
                }
            }
        }
    }
}

/// Chunk `i` of a row (rows are whole chunks long).
#[inline(always)]
fn chunk_of(r: &Row, i: usize) -> &[[f64; W]; CHUNK] {
    &r.as_chunks::<CHUNK>().0[i]
}

/// Chunk `i` of a row, to write.
#[inline(always)]
fn chunk_of_mut(r: &mut Row, i: usize) -> &mut [[f64; W]; CHUNK] {
    &mut r.as_chunks_mut::<CHUNK>().0[i]
}

/// [`ModeBank::pass`] as a pulp operation (its body inlined into the target-feature function).
struct Pass<'a> {
    bank: &'a mut ModeBank,
    f: &'a [f64; ND],
    nd: usize,
    commit: bool,
    quad: Quad,
}

impl pulp::WithSimd for Pass<'_> {
    type Output = (ModalSums, [[f64; ND]; 2]);
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> Self::Output {
        // The contact DOFs as a constant for one and two contacts, so that the loops over
        // them are unrolled (the same operations in the same order).
        match self.nd {
            8 => self.run(8),
            4 => self.run(4),
            nd => self.run(nd),
        }
    }
}

impl Pass<'_> {
    #[inline(always)]
    fn run(self, nd: usize) -> (ModalSums, [[f64; ND]; 2]) {
        let Self {
            bank,
            f,
            commit,
            quad,
            ..
        } = self;
        let ModeBank {
            psi,
            phi0,
            phi,
            a,
            b,
            damping,
            omega2,
            x,
            x_pred,
            p,
            response,
            predicted,
            ..
        } = bank;
        let [q_row, qd_row] = x;
        let [qp_row, qdp_row] = x_pred;
        let mut out = ModalSums::default();
        // Σψq and Σψq̇ of the committed state: x = x* + b p, so Σψx = Σψx* + (Σ b ψψᵀ) f
        // from the last pass's sums, without a pass over the modes (the start's state is
        // not of that form: summed).
        if commit {
            [out.uw, out.vw] = *predicted;
            add_mul(&mut out.uw, &response[0], f, nd);
            add_mul(&mut out.vw, &response[1], f, nd);
        } else {
            for i in 0..nd {
                out.uw[i] = row_dot(quad, &psi[i], q_row);
                out.vw[i] = row_dot(quad, &psi[i], qd_row);
            }
        }
        // Per group of four contact DOFs, their Σψx*, Σψẋ* side by side; the point-0 sums;
        // power and energy.
        let mut pred_sums = [[[0.0; W]; 8]; ND / 4];
        let mut point0 = [[0.0; W]; 6];
        let (mut power, mut energy) = ([0.0; W], [0.0; W]);
        for chunk_index in 0..p.len() / CHUNK {
            let chunk = chunk_index * CHUNK..(chunk_index + 1) * CHUNK;
            // The state, block by block: p, x and x* of each mode exactly as in the per-mode
            // form (`dot` in DOF order, `ModalStep::predict`'s sums). Every row taken as the
            // chunk's fixed-size array first, so the indexing below is not checked.
            let c = |r| chunk_of(r, chunk_index);
            let n = CHUNK;
            let psi_c: [&[[f64; W]; CHUNK]; ND] = psi.each_ref().map(c);
            let (b0, b1) = (c(&b[0]), c(&b[1]));
            let ([p00, p01], [p10, p11]) = (phi[0].each_ref().map(c), phi[1].each_ref().map(c));
            let (a0, a1) = (c(&a[0]), c(&a[1]));
            let p_c = chunk_of_mut(p, chunk_index);
            let (q_c, qd_c) = (
                chunk_of_mut(q_row, chunk_index),
                chunk_of_mut(qd_row, chunk_index),
            );
            let (qp_c, qdp_c) = (
                chunk_of_mut(qp_row, chunk_index),
                chunk_of_mut(qdp_row, chunk_index),
            );
            for k in 0..n {
                let mut pk = [0.0; W];
                for (row, fi) in psi_c[..nd].iter().zip(f) {
                    let r = &row[k];
                    for l in 0..W {
                        pk[l] += r[l] * fi;
                    }
                }
                p_c[k] = pk;
                let (mut q, mut qd) = (q_c[k], qd_c[k]);
                if commit {
                    for l in 0..W {
                        q[l] = qp_c[k][l] + b0[k][l] * pk[l];
                        qd[l] = qdp_c[k][l] + b1[k][l] * pk[l];
                    }
                    q_c[k] = q;
                    qd_c[k] = qd;
                }
                let (mut qp, mut qdp) = ([0.0; W], [0.0; W]);
                for l in 0..W {
                    qp[l] = p00[k][l] * q[l] + p01[k][l] * qd[l] + a0[k][l] * pk[l];
                    qdp[l] = p10[k][l] * q[l] + p11[k][l] * qd[l] + a1[k][l] * pk[l];
                }
                qp_c[k] = qp;
                qdp_c[k] = qdp;
            }
            // The chunk's share of the sums, while its rows are in the L1 cache.
            let (qp, qdp) = (&qp_row[chunk.clone()], &qdp_row[chunk.clone()]);
            for (rows, sums) in psi[..nd].chunks_exact(4).zip(&mut pred_sums) {
                let r: [&[[f64; W]]; 4] = std::array::from_fn(|i| &rows[i][chunk.clone()]);
                dots(
                    quad,
                    sums,
                    [r[0], r[0], r[1], r[1], r[2], r[2], r[3], r[3]],
                    [qp, qdp, qp, qdp, qp, qdp, qp, qdp],
                );
            }
            dots(
                quad,
                &mut point0,
                phi0.each_ref().map(|r| &r[chunk.clone()]),
                [&qd_row[chunk.clone()]; 6],
            );
            for k in chunk {
                let (q, qd, c, w2) = (&q_row[k], &qd_row[k], &damping[k], &omega2[k]);
                for l in 0..W {
                    power[l] += c[l] * qd[l] * qd[l];
                    energy[l] += 0.5 * (qd[l] * qd[l] + w2[l] * q[l] * q[l]);
                }
            }
        }
        for i in 0..nd {
            let sums = &pred_sums[i / 4];
            predicted[0][i] = reduce(sums[2 * (i % 4)]);
            predicted[1][i] = reduce(sums[2 * (i % 4) + 1]);
        }
        out.point0 = point0.map(reduce);
        out.damping_power = reduce(power);
        out.wheel_energy = reduce(energy);
        (out, *predicted)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal_step::ModalStep;

    /// Five modes (one full block and one partial) with shapes, steps and states.
    fn modes() -> Vec<ModeState> {
        many_modes(5)
    }

    /// `n` modes with shapes, steps and states.
    fn many_modes(n: usize) -> Vec<ModeState> {
        (0..n)
            .map(|m| {
                let mf = m as f64;
                let omega = 2.0 * std::f64::consts::PI * (300.0 + 410.0 * mf);
                let zeta = 1e-3 * (1.0 + mf);
                ModeState {
                    step: ModalStep::new(omega, zeta, 1e-5),
                    psi: std::array::from_fn(|i| ((3 * m + 5 * i) % 7) as f64 * 0.1 - 0.3),
                    phi0: std::array::from_fn(|d| ((m + 2 * d) % 5) as f64 * 0.2 - 0.4),
                    omega,
                    zeta,
                    x: [1e-7 * (mf - 2.0), 3e-3 * (1.0 - 0.4 * mf)],
                }
            })
            .collect()
    }

    #[test]
    // Bit-for-bit equality is the claim: the same lane arithmetic in both paths.
    #[allow(clippy::float_cmp)]
    fn the_avx2_pass_is_the_plain_pass_bit_for_bit() {
        // The dispatched pass (AVX2 registers where the CPU has them) against the plain
        // arrays on the same modes, over three steps: sums and states identical.
        let modes = modes();
        let (mut fast, mut plain) = (ModeBank::new(&modes), ModeBank::new(&modes));
        let f: [f64; ND] = std::array::from_fn(|i| 100.0 * (i as f64 - 3.5));
        for commit in [false, true, true] {
            let got = fast.pass(&f, ND, commit);
            let want = pulp::WithSimd::with_simd(
                Pass {
                    bank: &mut plain,
                    f: &f,
                    nd: ND,
                    commit,
                    quad: Quad::Plain,
                },
                pulp::Scalar::new(),
            );
            assert_eq!(got.0.uw, want.0.uw);
            assert_eq!(got.0.vw, want.0.vw);
            assert_eq!(got.0.point0, want.0.point0);
            assert_eq!(got.0.damping_power, want.0.damping_power);
            assert_eq!(got.0.wheel_energy, want.0.wheel_energy);
            assert_eq!(got.1, want.1);
            assert_eq!(fast.x_pred, plain.x_pred);
        }
    }

    #[test]
    // The chunked sums are claimed the same bits as whole-row sums: exact equality.
    #[allow(clippy::float_cmp)]
    fn the_sums_over_chunks_are_the_whole_row_sums_bit_for_bit() {
        // Two and a half chunks of blocks: each partial sum must add its blocks in block order
        // across the chunk boundaries, as one pass over the whole row would.
        let modes = many_modes(W * (2 * CHUNK + CHUNK / 2) + 3);
        let mut bank = ModeBank::new(&modes);
        let f: [f64; ND] = std::array::from_fn(|i| 100.0 * (i as f64 - 3.5));
        for commit in [false, true, true] {
            let (got, predicted) = bank.pass(&f, ND, commit);
            let whole = |x: &Row, y: &Row| {
                let mut s = [0.0; W];
                for (xk, yk) in x.iter().zip(y) {
                    for l in 0..W {
                        s[l] += xk[l] * yk[l];
                    }
                }
                reduce(s)
            };
            for i in 0..ND {
                // The committed sums are formed from the last prediction and the response
                // (module docs): the same within round-off of their terms.
                let (uw, vw) = (
                    whole(&bank.psi[i], &bank.x[0]),
                    whole(&bank.psi[i], &bank.x[1]),
                );
                let close = |a: f64, b: f64, s: f64| (a - b).abs() <= 1e3 * f64::EPSILON * s;
                assert!(close(got.uw[i], uw, 1e-6), "uw[{i}] {} vs {uw}", got.uw[i]);
                assert!(close(got.vw[i], vw, 1.0), "vw[{i}] {} vs {vw}", got.vw[i]);
                assert_eq!(predicted[0][i], whole(&bank.psi[i], &bank.x_pred[0]));
                assert_eq!(predicted[1][i], whole(&bank.psi[i], &bank.x_pred[1]));
            }
            for d in 0..6 {
                assert_eq!(got.point0[d], whole(&bank.phi0[d], &bank.x[1]));
            }
        }
    }

    #[test]
    // p, x and x* are claimed bit-identical to the per-mode loop: exact equality.
    #[allow(clippy::float_cmp)]
    fn the_pass_is_the_per_mode_loop_up_to_the_order_of_the_mode_sums() {
        // Reference: the per-mode loop in mode order. p, x and x* must be the same bits; the
        // sums within a few ε of their terms' magnitude.
        let mut reference = modes();
        let mut bank = ModeBank::new(&reference);
        // The per-mode loop's own state: x* and p of each mode.
        let mut x_pred = vec![[0.0; 2]; reference.len()];
        let mut p = vec![0.0; reference.len()];
        let nd = ND;
        let f: [f64; ND] = std::array::from_fn(|i| 100.0 * (i as f64 - 3.5));
        for commit in [false, true, true] {
            let (got, predicted) = bank.pass(&f, nd, commit);
            let (mut uw, mut pred0, mut point0, mut energy) = ([0.0; ND], [0.0; ND], [0.0; 6], 0.0);
            let mut scale = 0.0f64;
            for (k, m) in reference.iter_mut().enumerate() {
                p[k] = crate::dense::dot(&m.psi, &f);
                if commit {
                    m.x = [
                        x_pred[k][0] + m.step.b[0] * p[k],
                        x_pred[k][1] + m.step.b[1] * p[k],
                    ];
                }
                let [q, qd] = m.x;
                x_pred[k] = m.step.predict(m.x, p[k]);
                for i in 0..ND {
                    uw[i] += m.psi[i] * q;
                    pred0[i] += m.psi[i] * x_pred[k][0];
                    scale = scale.max((m.psi[i] * q).abs());
                }
                for d in 0..6 {
                    point0[d] += m.phi0[d] * qd;
                }
                energy += 0.5 * (qd * qd + m.omega * m.omega * q * q);
            }
            let velocities = bank.velocities().to_vec();
            let want: Vec<f64> = reference.iter().map(|m| m.x[1]).collect();
            assert_eq!(velocities, want);
            for m in 0..reference.len() {
                assert_eq!(bank.x_pred[0][m / W][m % W], x_pred[m][0]);
                assert_eq!(bank.x_pred[1][m / W][m % W], x_pred[m][1]);
                assert_eq!(bank.p[m / W][m % W], p[m]);
            }
            let close = |a: f64, b: f64, s: f64| (a - b).abs() <= 8.0 * f64::EPSILON * s;
            for i in 0..ND {
                assert!(close(got.uw[i], uw[i], scale), "uw[{i}]");
                assert!(close(predicted[0][i], pred0[i], 10.0 * scale), "x*[{i}]");
            }
            for d in 0..6 {
                assert!(close(got.point0[d], point0[d], 1e-2), "point0[{d}]");
            }
            assert!(close(got.wheel_energy, energy, energy));
        }
    }
}
