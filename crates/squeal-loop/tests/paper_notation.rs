//! The open loop against the paper's own formulas: d_n, a_n, b_n, E and H̃ of Eq. 3.2–3.5
//! and 3.9, written out entry by entry in the paper's indices, equal the blocks B, E and G
//! that `assemble` forms by inverting Y_nn (the mapping is in `open_loop.rs`).

use num_complex::Complex64 as C;
use squeal_loop::{ContactMatrix, LinearisedContact, assemble};

/// A reproducible uniform number in [−0.5, 0.5) (64-bit LCG, Knuth's MMIX constants).
fn uniform(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
}

/// Index in the code's `[x y z s]`-per-contact matrix of the paper's DOF `dof` (1, 2, 3, 6)
/// at contact `point` (1, 2).
fn at(dof: usize, point: usize) -> usize {
    let within = match dof {
        1 => 0,
        2 => 1,
        3 => 2,
        6 => 3,
        _ => unreachable!("the loop keeps DOFs 1, 2, 3, 6"),
    };
    4 * (point - 1) + within
}

/// The paper's tangential DOFs and contacts in the order of its vectors (Eq. 3.2).
const TANGENTIAL: [(usize, usize); 6] = [(1, 1), (2, 1), (6, 1), (1, 2), (2, 2), (6, 2)];

#[test]
fn assembled_blocks_equal_the_papers_equations_3_2_to_3_9() {
    let mut state = 7u64;
    for _ in 0..20 {
        // Reciprocal (symmetric) Y, as the paper's Eq. 3.1 and 3.4 assume.
        let mut y: ContactMatrix = [[C::new(0.0, 0.0); 8]; 8];
        for i in 0..8 {
            for j in i..8 {
                let v = C::new(uniform(&mut state), uniform(&mut state));
                y[i][j] = v;
                y[j][i] = v;
            }
        }
        let mut law = || LinearisedContact {
            k: std::array::from_fn(|_| std::array::from_fn(|_| uniform(&mut state))),
            h: std::array::from_fn(|_| uniform(&mut state)),
        };
        let laws = [law(), law()];
        let m = assemble(&y, &laws).expect("a random Y_nn is regular");
        // Y_ij,kl: DOF i at contact k, force DOF j at contact l.
        let yp = |i: usize, j: usize, k: usize, l: usize| y[at(i, k)][at(j, l)];

        // Eq. 3.2: d_n = {Y_13,1n Y_23,1n Y_63,1n Y_13,2n Y_23,2n Y_63,2n}.
        let d = |n: usize| TANGENTIAL.map(|(i, k)| yp(i, 3, k, n));
        // Eq. 3.3: a_n = {Y_31,n1 Y_32,n1 Y_36,n1 Y_31,n2 Y_32,n2 Y_36,n2} / Y_33,nn.
        let a = |n: usize| TANGENTIAL.map(|(j, l)| yp(3, j, n, l) / yp(3, 3, n, n));
        // Eq. 3.4.
        let (y11, y22, y12) = (yp(3, 3, 1, 1), yp(3, 3, 2, 2), yp(3, 3, 1, 2));
        let b = |n: usize| {
            let (an, other) = (a(n), a(3 - n));
            let f = y11 * y22 / (y11 * y22 - y12 * y12);
            let r = y12 / yp(3, 3, n, n);
            std::array::from_fn::<C, 6, _>(|j| f * (-an[j] + r * other[j]))
        };
        let (d1, d2, b1, b2) = (d(1), d(2), b(1), b(2));
        let scale = 1.0 + m.e.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max);
        for r in 0..6 {
            // B's rows are b_1ᵀ and b_2ᵀ.
            assert!((m.b[0][r] - b1[r]).norm() < 1e-10 * scale, "b_1[{r}]");
            assert!((m.b[1][r] - b2[r]).norm() < 1e-10 * scale, "b_2[{r}]");
            for c in 0..6 {
                // Eq. 3.5: E = C + d_1 b_1ᵀ + d_2 b_2ᵀ, C = Y without the normal rows/columns.
                let (i, k) = TANGENTIAL[r];
                let (j, l) = TANGENTIAL[c];
                let e = yp(i, j, k, l) + d1[r] * b1[c] + d2[r] * b2[c];
                assert!((m.e[r][c] - e).norm() < 1e-10 * scale, "E[{r}][{c}]");
            }
        }
        // Eq. 3.9: G = K E + H̃ with H̃ = H {b_1ᵀ; b_2ᵀ}, K and H block diagonal per contact.
        for r in 0..6 {
            let (contact, row) = (r / 3, r % 3);
            let bn = if contact == 0 { &b1 } else { &b2 };
            for c in 0..6 {
                let ke: C = (0..3)
                    .map(|q| laws[contact].k[row][q] * m.e[3 * contact + q][c])
                    .sum();
                let g = ke + laws[contact].h[row] * bn[c];
                assert!((m.g[r][c] - g).norm() < 1e-10 * scale, "G[{r}][{c}]");
            }
        }
    }
}
