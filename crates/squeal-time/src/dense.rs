//! Small dense linear algebra over the contact DOFs of one case (at most 8: `x y z s` per
//! contact, two contacts): the matrices of the implicit contact solve are this small, so
//! fixed-size arrays on the stack and plain loops beat a general library.
//!
//! Every sum runs in index order, so a result is the same bit for bit wherever it is formed.

use squeal_loop::{DOFS_PER_CONTACT, MAX_CONTACTS};

/// Number of contact DOFs with the largest number of contacts.
pub(crate) const ND: usize = DOFS_PER_CONTACT * MAX_CONTACTS;

/// A matrix over the contact DOFs; with fewer contacts the leading `4 nc` block is used.
pub(crate) type Mat8 = [[f64; ND]; ND];

/// `Σ_i a_i b_i` over the common length, in index order.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `y ← y + A x` over the leading n×n block, each `y_i` accumulated term by term.
pub(crate) fn add_mul(y: &mut [f64; ND], a: &Mat8, x: &[f64; ND], n: usize) {
    for i in 0..n {
        for j in 0..n {
            y[i] += a[i][j] * x[j];
        }
    }
}

/// Inverse of the leading n×n block by Gauss–Jordan elimination with partial pivoting
/// (Golub & Van Loan, Matrix Computations, 4th ed., Sect. 3.4); `None` if a pivot vanishes
/// or is not finite.
pub(crate) fn invert(a: &Mat8, n: usize) -> Option<Mat8> {
    let mut m = *a;
    let mut inv = [[0.0; ND]; ND];
    for (i, row) in inv.iter_mut().enumerate().take(n) {
        row[i] = 1.0;
    }
    for col in 0..n {
        let piv = (col..n).max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))?;
        if m[piv][col].abs() < 1e-300 || !m[piv][col].is_finite() {
            return None;
        }
        m.swap(col, piv);
        inv.swap(col, piv);
        let d = m[col][col];
        for j in 0..n {
            m[col][j] /= d;
            inv[col][j] /= d;
        }
        for r in 0..n {
            if r != col {
                let factor = m[r][col];
                if factor != 0.0 {
                    for j in 0..n {
                        m[r][j] -= factor * m[col][j];
                        inv[r][j] -= factor * inv[col][j];
                    }
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_times_matrix_is_the_identity() {
        // A diagonally dominant 5×5 block with a zero leading pivot (needs the row swap).
        let mut a = [[0.0; ND]; ND];
        for i in 0..5 {
            for j in 0..5 {
                a[i][j] = ((i * 7 + j * 3) % 5) as f64 - 2.0;
            }
            a[i][i] += 10.0;
        }
        a[0][0] = 0.0;
        let inv = invert(&a, 5).unwrap();
        for i in 0..5 {
            for j in 0..5 {
                let p = dot(&inv[i][..5], &a.map(|row| row[j])[..5]);
                assert!(
                    (p - f64::from(u8::from(i == j))).abs() < 1e-14,
                    "({i}, {j}) {p}"
                );
            }
        }
        // Singular: the second row twice the first; the elimination is exact in integers.
        let mut s = [[0.0; ND]; ND];
        s[0][..2].copy_from_slice(&[1.0, 2.0]);
        s[1][..2].copy_from_slice(&[2.0, 4.0]);
        assert!(invert(&s, 2).is_none());
    }

    #[test]
    // Small integers: the products and sums are exact.
    #[allow(clippy::float_cmp)]
    fn add_mul_accumulates_onto_y() {
        let mut a = [[0.0; ND]; ND];
        a[0][1] = 2.0;
        a[1][0] = 3.0;
        let mut y = [1.0; ND];
        add_mul(&mut y, &a, &[5.0, 7.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], 2);
        assert_eq!(&y[..3], &[15.0, 16.0, 1.0]);
    }
}
