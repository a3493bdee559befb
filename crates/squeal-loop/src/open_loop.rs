//! The open-loop matrix of the squeal loop (paper Eq. 3.1–3.9; docs/design.md, "The loop",
//! steps 4–6).
//!
//! With the total contact-frame mobility `Y = Y^W + Y^R + Y^C` over the DOFs
//! `[x y z s]` of each contact, split into tangential (x, y, s) and normal (z) parts:
//!
//! ```text
//! V^s_n = 0  ⇒  F_n = B F_t,   B = −Y_nn⁻¹ Y_nt                     (rows b_k of Eq. 3.4)
//! V^s_t = E F_t,               E = Y_tt + Y_tn B                     (Eq. 3.5)
//! F_t = K V^s_t + H F_n  ⇒  F_t = G F_t,   G = K E + H B             (Eq. 3.7–3.9)
//! ```
//!
//! K = blockdiag(K_k) (3×3 per contact) and H = blockdiag(H_k) (3×1 per contact). One contact
//! gives Huang's single-point loop (3×3 G); nothing divides by an unloaded contact since an
//! unloaded contact is removed before assembly.
//!
//! # The paper's notation in these blocks
//! The paper numbers the contact-frame DOFs 1 (longitudinal), 2 (lateral), 3 (normal) and
//! 6 (spin) — here indices 0, 1, 2, 3 of `[x y z s]` — and writes `Y_ij,kl` for the velocity
//! of DOF i at contact k per unit force of DOF j at contact l. The tangential vectors are
//! ordered `[x1 y1 s1 x2 y2 s2]` in both. Then:
//!
//! * `C` (Eq. 3.5), Y without the normal rows and columns, is `Y_tt`.
//! * `d_n` (Eq. 3.2), the tangential velocities at both contacts per unit normal force at
//!   contact n, is column n of `Y_tn`.
//! * `a_n` (Eq. 3.3, its two-row layout a fraction: every entry over `Y_33,nn`) is row n of
//!   `Y_nt` divided by `(Y_nn)_nn`.
//! * `b_nᵀ` (Eq. 3.4) is row n of `B = −Y_nn⁻¹ Y_nt`: with the 2×2 inverse written out and
//!   `Y_33,21 = Y_33,12` (reciprocity), row 1 is `−(Y_33,22 Y_33,11 a_1 − Y_33,12 Y_33,22 a_2)
//!   / (Y_33,11 Y_33,22 − Y_33,12²)`, the paper's expression for n = 1 (and likewise n = 2).
//!   The code inverts `Y_nn` as it stands, without assuming the symmetry.
//! * `E = C + d_1 b_1ᵀ + d_2 b_2ᵀ` (Eq. 3.5) is `Y_tt + Y_tn B`, the sum over n of
//!   (column n of `Y_tn`)(row n of `B`).
//! * `H̃ = H {b_1ᵀ; b_2ᵀ}` (Eq. 3.9) is `H B`, so the paper's loop `F = K E F + H̃ F` is
//!   `F_t = G F_t`.
//!
//! For one contact the same formulas hold with n = 1 only: `b_1ᵀ = −a_1`.

use crate::eig_small::{MAX_N, SmallMat};
use num_complex::Complex64 as C;

/// Largest number of contacts.
pub const MAX_CONTACTS: usize = 2;
/// Contact DOFs per contact in a mobility matrix (x, y, z, s).
pub const DOFS_PER_CONTACT: usize = 4;
pub use wheel_modal::ContactMatrix;

/// Tangential DOF indices within a contact's 4 (x, y, s).
const TANGENTIAL: [usize; 3] = [0, 1, 3];
/// Normal DOF index within a contact's 4.
const NORMAL: usize = 2;

const ZERO: C = C::new(0.0, 0.0);

/// The linearised contact law of one contact in the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearisedContact {
    /// K = dF_t/dV^s_t, rows and columns (x, y, spin).
    pub k: [[f64; 3]; 3],
    /// H = dF_t/dF_3.
    pub h: [f64; 3],
}

/// B, E and G at one frequency.
#[derive(Debug, Clone, Copy)]
pub struct LoopMatrices {
    /// Number of contacts.
    pub contacts: usize,
    /// B (nc × 3nc): normal forces from tangential forces.
    pub b: [[C; MAX_N]; MAX_CONTACTS],
    /// E (3nc × 3nc).
    pub e: SmallMat,
    /// G (3nc × 3nc), the open-loop matrix.
    pub g: SmallMat,
}

/// Assembles B, E and G from the total mobility `y` and the contact laws. Returns `None` if
/// the normal block is singular (an undamped normal resonance at exactly this frequency).
pub fn assemble(y: &ContactMatrix, laws: &[LinearisedContact]) -> Option<LoopMatrices> {
    let mut m = LoopMatrices {
        contacts: laws.len(),
        b: [[ZERO; MAX_N]; MAX_CONTACTS],
        e: [[ZERO; MAX_N]; MAX_N],
        g: [[ZERO; MAX_N]; MAX_N],
    };
    let formed = form(y, laws, &mut m.b, |i, j, v| m.e[i][j] = v, &mut m.g);
    formed.then_some(m)
}

/// G alone (3nc × 3nc) into the leading block of `g` (the rest untouched), the same bits as
/// [`assemble`]'s; false if the normal block is singular. The frequency scan forms each G in
/// its eigensolver's batch this way, without B and E (their copies per evaluation were 5 %
/// of a rigid-rail sweep).
pub fn assemble_g(y: &ContactMatrix, laws: &[LinearisedContact], g: &mut SmallMat) -> bool {
    let mut b = [[ZERO; MAX_N]; MAX_CONTACTS];
    form(y, laws, &mut b, |_, _, _| {}, g)
}

/// B into `b`, E entry by entry to `e`, G into `g`; false (nothing written to `e` and `g`) if
/// the normal block is singular.
fn form(
    y: &ContactMatrix,
    laws: &[LinearisedContact],
    b: &mut [[C; MAX_N]; MAX_CONTACTS],
    e: impl FnMut(usize, usize, C),
    g: &mut SmallMat,
) -> bool {
    debug_assert!((1..=MAX_CONTACTS).contains(&laws.len()));
    // The contact count as a constant, so that the small loops below unroll.
    if laws.len() == 1 {
        form_for::<1>(y, laws, b, e, g)
    } else {
        form_for::<2>(y, laws, b, e, g)
    }
}

/// Loop-DOF index (in the 8 of a [`ContactMatrix`]) of tangential unknown i (`[x1 y1 s1 x2 y2
/// s2]`).
const T_DOF: [usize; MAX_N] = [
    TANGENTIAL[0],
    TANGENTIAL[1],
    TANGENTIAL[2],
    DOFS_PER_CONTACT + TANGENTIAL[0],
    DOFS_PER_CONTACT + TANGENTIAL[1],
    DOFS_PER_CONTACT + TANGENTIAL[2],
];
/// Loop-DOF index of the normal DOF of contact k.
const N_DOF: [usize; MAX_CONTACTS] = [NORMAL, DOFS_PER_CONTACT + NORMAL];

/// [`form`] for `NC` contacts (`laws.len() == NC`). Plain loops over constant bounds and
/// index tables, so that everything unrolls and inlines (the iterator sums of an earlier
/// version were out-of-line calls, 13 % of a rigid-rail sweep); every sum is accumulated
/// from zero in the same order as before, so G is the same to the bit. E is formed one
/// contact's three rows at a time, just before the rows of G that need it.
#[inline(always)]
fn form_for<const NC: usize>(
    y: &ContactMatrix,
    laws: &[LinearisedContact],
    bm: &mut [[C; MAX_N]; MAX_CONTACTS],
    mut e_out: impl FnMut(usize, usize, C),
    g: &mut SmallMat,
) -> bool {
    let nt = 3 * NC;
    // (Exactly zero is what |·| = 0 meant; a NaN entry fails `is_finite`.)
    let n = N_DOF;
    let t = T_DOF;
    // Y_nn⁻¹ (1×1 or 2×2).
    let mut inv = [[ZERO; MAX_CONTACTS]; MAX_CONTACTS];
    if NC == 1 {
        let d = y[n[0]][n[0]];
        if d == ZERO || !d.is_finite() {
            return false;
        }
        inv[0][0] = d.inv();
    } else {
        let (a, b, c, d) = (y[n[0]][n[0]], y[n[0]][n[1]], y[n[1]][n[0]], y[n[1]][n[1]]);
        let det = a * d - b * c;
        if det == ZERO || !det.is_finite() {
            return false;
        }
        let r = det.inv();
        inv = [[d * r, -b * r], [-c * r, a * r]];
    }
    for k in 0..NC {
        for j in 0..nt {
            let mut sum = ZERO;
            for m in 0..NC {
                sum += inv[k][m] * y[n[m]][t[j]];
            }
            bm[k][j] = -sum;
        }
    }
    for (c, law) in laws.iter().enumerate().take(NC) {
        // E's rows 3c..3c+3.
        let mut e = [[ZERO; MAX_N]; 3];
        for (r, row) in e.iter_mut().enumerate() {
            let i = 3 * c + r;
            for j in 0..nt {
                let mut sum = ZERO;
                for m in 0..NC {
                    sum += y[t[i]][n[m]] * bm[m][j];
                }
                row[j] = y[t[i]][t[j]] + sum;
                e_out(i, j, row[j]);
            }
        }
        for r in 0..3 {
            for j in 0..nt {
                let mut ke = ZERO;
                for m in 0..3 {
                    ke += e[m][j] * law.k[r][m];
                }
                g[3 * c + r][j] = ke + bm[c][j] * law.h[r];
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Numbers in [−½, ½) from a linear congruential sequence started at `seed`.
    fn uniform(mut s: u64) -> impl FnMut() -> f64 {
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        }
    }

    /// G formed alone is [`assemble`]'s G to the bit, for one and two contacts; the rest of
    /// the matrix it is written into is left as it was.
    #[test]
    fn g_alone_is_the_assembled_g() {
        let mut next = uniform(3);
        let mut y = [[ZERO; 8]; 8];
        for row in y.iter_mut() {
            for v in row.iter_mut() {
                *v = C::new(next(), next());
            }
        }
        let mut law = || LinearisedContact {
            k: std::array::from_fn(|_| std::array::from_fn(|_| next())),
            h: std::array::from_fn(|_| next()),
        };
        let laws = [law(), law()];
        for nc in 1..=2 {
            let full = assemble(&y, &laws[..nc]).unwrap();
            let mark = C::new(7.0, -7.0);
            let mut g = [[mark; MAX_N]; MAX_N];
            assert!(assemble_g(&y, &laws[..nc], &mut g));
            for i in 0..MAX_N {
                for j in 0..MAX_N {
                    let want = if i < 3 * nc && j < 3 * nc {
                        full.g[i][j]
                    } else {
                        mark
                    };
                    assert_eq!(g[i][j].re.to_bits(), want.re.to_bits());
                    assert_eq!(g[i][j].im.to_bits(), want.im.to_bits());
                }
            }
        }
    }

    /// G F_t = F_t for F solving the closed loop: checked by forming the forces explicitly.
    #[test]
    fn g_reproduces_the_loop_equations() {
        // A random symmetric Y and arbitrary laws; for any tangential force vector F_t, with
        // F_n = B F_t the normal sliding velocities vanish and G F_t = K V_t + H F_n.
        let mut y = [[ZERO; 8]; 8];
        let mut next = uniform(1);
        for i in 0..8 {
            for j in i..8 {
                let v = C::new(next(), next());
                y[i][j] = v;
                y[j][i] = v;
            }
        }
        let laws = [
            LinearisedContact {
                k: [
                    [next(), next(), next()],
                    [next(), next(), next()],
                    [next(), next(), next()],
                ],
                h: [next(), next(), next()],
            },
            LinearisedContact {
                k: [
                    [next(), next(), next()],
                    [next(), next(), next()],
                    [next(), next(), next()],
                ],
                h: [next(), next(), next()],
            },
        ];
        let m = assemble(&y, &laws).unwrap();
        let ft: Vec<C> = (0..6).map(|_| C::new(next(), next())).collect();
        let fn_: Vec<C> = (0..2)
            .map(|k| (0..6).map(|j| m.b[k][j] * ft[j]).sum())
            .collect();
        let mut f = [ZERO; 8];
        for i in 0..6 {
            f[4 * (i / 3) + TANGENTIAL[i % 3]] = ft[i];
        }
        for k in 0..2 {
            f[4 * k + NORMAL] = fn_[k];
        }
        let v: Vec<C> = (0..8)
            .map(|i| (0..8).map(|j| y[i][j] * f[j]).sum())
            .collect();
        for k in 0..2 {
            assert!(
                v[4 * k + NORMAL].norm() < 1e-12,
                "normal sliding velocity {}",
                v[4 * k + NORMAL]
            );
        }
        for i in 0..6 {
            let (c, r) = (i / 3, i % 3);
            let kv: C = (0..3)
                .map(|m| v[4 * c + TANGENTIAL[m]] * laws[c].k[r][m])
                .sum();
            let expect = kv + fn_[c] * laws[c].h[r];
            let got: C = (0..6).map(|j| m.g[i][j] * ft[j]).sum();
            assert!((got - expect).norm() < 1e-12);
        }
    }
}
