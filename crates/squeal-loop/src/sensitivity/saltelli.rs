//! Saltelli's sampling design for Sobol indices (Saltelli 2002, "Making best use of model
//! evaluations to compute sensitivity indices", Comput. Phys. Commun. 145; Saltelli et al.
//! 2010, "Variance based sensitivity analysis of model output. Design and estimator for the
//! total sensitivity index", Comput. Phys. Commun. 181, Sect. 3).
//!
//! Two independent N x k matrices A and B of points in the unit hypercube (one row per
//! sample, one column per input, each entry the quantile at which its input is taken), and
//! for each input i the matrix A_B^i: A with its column i taken from B. The model runs at
//! the N (k + 2) rows of A, B, A_B^1 ... A_B^k.
//!
//! Rows are pseudo-random (Saltelli et al. 2010 prefer quasi-random Sobol' sequences, which
//! converge faster; pseudo-random rows keep every estimator unbiased and the bootstrap
//! intervals honest). Row j of A and B is drawn from its own stream seeded from (seed, j)
//! ([`crate::scenario::case_stream`]): a design of N samples is the first N rows of any
//! larger one, whatever the number of threads.

use crate::error::Result;
use crate::scenario::{Range, case_stream};
use rand::RngExt;

/// Most samples N of a design: 1e6 rows (with 20 inputs, 2.2e7 model runs: beyond any
/// run of this program).
pub const MAX_SAMPLES: usize = 1_000_000;

/// A Saltelli design of `samples` rows for `inputs` inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct SaltelliDesign {
    inputs: usize,
    samples: usize,
    /// A and B, row-major, each `samples x inputs`.
    a: Vec<f64>,
    b: Vec<f64>,
}

/// Which matrix a model run belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Block {
    /// A.
    A,
    /// B.
    B,
    /// A_B^i.
    AB(usize),
}

impl SaltelliDesign {
    /// The design: `inputs` in [1, 1000], `samples` in [2, [`MAX_SAMPLES`]].
    pub fn new(inputs: usize, samples: usize, seed: u64) -> Result<Self> {
        Range::between(1.0, true, 1000.0, true, "(whole number)").check("inputs", inputs as f64)?;
        Range::between(2.0, true, MAX_SAMPLES as f64, true, "(whole number)")
            .check("samples", samples as f64)?;
        let mut a = Vec::with_capacity(samples * inputs);
        let mut b = Vec::with_capacity(samples * inputs);
        for j in 0..samples {
            let mut rng = case_stream(seed, j);
            a.extend((0..inputs).map(|_| rng.random::<f64>()));
            b.extend((0..inputs).map(|_| rng.random::<f64>()));
        }
        Ok(Self {
            inputs,
            samples,
            a,
            b,
        })
    }

    /// Number of inputs k.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Number of samples N.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Number of model runs, N (k + 2).
    pub fn runs(&self) -> usize {
        self.samples * (self.inputs + 2)
    }

    /// Block and row of run `r` (runs are A's rows, then B's, then A_B^1's, ...).
    pub fn locate(&self, r: usize) -> (Block, usize) {
        let (block, row) = (r / self.samples, r % self.samples);
        let block = match block {
            0 => Block::A,
            1 => Block::B,
            i => Block::AB(i - 2),
        };
        (block, row)
    }

    /// The point (quantile per input) of run `r`.
    pub fn point(&self, r: usize) -> Vec<f64> {
        let (block, j) = self.locate(r);
        let row = |m: &[f64]| m[j * self.inputs..(j + 1) * self.inputs].to_vec();
        match block {
            Block::A => row(&self.a),
            Block::B => row(&self.b),
            Block::AB(i) => {
                let mut p = row(&self.a);
                p[i] = self.b[j * self.inputs + i];
                p
            }
        }
    }

    /// Splits the model values of the runs (in run order) into f(A), f(B) and f(A_B^i) per
    /// input.
    pub fn split<'v, T>(&self, values: &'v [T]) -> (&'v [T], &'v [T], Vec<&'v [T]>) {
        let n = self.samples;
        let fab = (0..self.inputs)
            .map(|i| &values[(2 + i) * n..(3 + i) * n])
            .collect();
        (&values[..n], &values[n..2 * n], fab)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    // The design copies numbers: exact comparison is the check.
    #[allow(clippy::float_cmp)]
    fn ab_i_takes_column_i_from_b_and_the_rest_from_a() {
        let d = SaltelliDesign::new(3, 5, 7).unwrap();
        assert_eq!(d.runs(), 25);
        for j in 0..5 {
            let (a, b) = (d.point(j), d.point(5 + j));
            for i in 0..3 {
                let ab = d.point((2 + i) * 5 + j);
                for c in 0..3 {
                    assert_eq!(ab[c], if c == i { b[c] } else { a[c] });
                }
            }
            assert!(a.iter().chain(&b).all(|u| (0.0..1.0).contains(u)));
        }
        // A smaller design is the first rows of a larger one.
        let big = SaltelliDesign::new(3, 9, 7).unwrap();
        assert_eq!(d.point(0), big.point(0));
        assert_eq!(d.point(5 + 4), big.point(9 + 4));
        assert!(SaltelliDesign::new(3, 1, 7).is_err());
        assert!(SaltelliDesign::new(0, 5, 7).is_err());
    }
}
