//! Forward-mode differentiation: the number type FASTSIM and the friction law are written in.
//!
//! # Method (Griewank & Walther, *Evaluating Derivatives*, 2nd ed., SIAM 2008, ch. 3)
//! A [`Dual`] carries a value v and its gradient d with respect to `N` inputs (FASTSIM: the
//! three creepages; the friction law: the creepages and the semi-axis a). Every operation
//! applies the chain rule to d alongside v, so a function written once over [`Real`] gives
//! its value with `f64` and its value plus exact gradient with `Dual`, in one pass. The value part of every `Dual` operation is the
//! very `f64` operation, so both give bit-identical values.
//!
//! FASTSIM's march along the strips, where nearly all the work is, does not use `Dual`
//! element by element: its derivative recursion is linear given the tractions, and
//! [`Real::March`] carries it per lane (`crate::fastsim::MarchTangent`; nothing for `f64`).
//!
//! Branches (the saturation test, `min`, `max`) are taken on the value; the gradient is that
//! of the branch taken (one-sided at the switching point). Where √ is evaluated at exactly
//! zero (the blend weight at ξ = η = 0, a |·| kink) the gradient is set to zero, the
//! mean of the two one-sided slopes.

use crate::fastsim::{LaneTangent, MarchTangent, NoTangent};
use std::ops::{Add, AddAssign, Div, Mul, Sub};

/// The arithmetic FASTSIM needs; implemented by `f64` (value only) and [`Dual`].
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
{
    /// A value that depends on no input.
    fn constant(v: f64) -> Self;
    /// The value.
    fn value(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Exponential.
    fn exp(self) -> Self;
    /// How FASTSIM's march carries the derivatives of a group of strips.
    type March: MarchTangent<Self>;
}

impl Real for f64 {
    #[inline(always)]
    fn constant(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    type March = NoTangent;
}

/// A value with its gradient with respect to `N` inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual<const N: usize> {
    pub v: f64,
    pub d: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// Input number `k` (its gradient is the k-th unit vector).
    pub fn input(v: f64, k: usize) -> Self {
        let mut d = [0.0; N];
        d[k] = 1.0;
        Self { v, d }
    }

    #[inline(always)]
    fn map(self, v: f64, f: impl Fn(f64) -> f64) -> Self {
        Self {
            v,
            d: self.d.map(f),
        }
    }
}

impl<const N: usize> Real for Dual<N> {
    #[inline(always)]
    fn constant(v: f64) -> Self {
        Self { v, d: [0.0; N] }
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self.v
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        let slope = if s > 0.0 { 0.5 / s } else { 0.0 };
        self.map(s, |d| d * slope)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        let e = self.v.exp();
        self.map(e, |d| d * e)
    }
    type March = LaneTangent<N>;
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            v: self.v + o.v,
            d: std::array::from_fn(|k| self.d[k] + o.d[k]),
        }
    }
}

impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self {
            v: self.v - o.v,
            d: std::array::from_fn(|k| self.d[k] - o.d[k]),
        }
    }
}

// The product rule needs `+` inside `*`.
#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            d: std::array::from_fn(|k| self.d[k] * o.v + o.d[k] * self.v),
        }
    }
}

// The quotient rule needs `−` and `×` inside `/`.
#[allow(clippy::suspicious_arithmetic_impl)]
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let v = self.v / o.v;
        Self {
            v,
            d: std::array::from_fn(|k| (self.d[k] - v * o.d[k]) / o.v),
        }
    }
}

impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, c: f64) -> Self {
        self.map(self.v * c, |d| d * c)
    }
}

impl<const N: usize> Div<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, c: f64) -> Self {
        self.map(self.v / c, |d| d / c)
    }
}

impl<const N: usize> AddAssign for Dual<N> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A function of two inputs written once over `Real`.
    fn f<T: Real>(x: T, y: T) -> T {
        (x * y / (y + T::constant(2.0))).sqrt() * (T::constant(0.0) - x).exp() - y * 3.0
            + T::constant(0.5) / x
    }

    #[test]
    // Exact zeros: the inputs the function does not depend on.
    #[allow(clippy::float_cmp)]
    fn gradient_matches_the_analytic_derivative() {
        let (x, y) = (0.7, 1.3);
        let got = f(Dual::<4>::input(x, 0), Dual::input(y, 1));
        // Same value bit for bit as the f64 evaluation.
        assert_eq!(got.v.to_bits(), f(x, y).to_bits());
        // d/dx and d/dy of √(xy/(y+2)) e^(−x) − 3y + 1/(2x) by hand.
        let r = (x * y / (y + 2.0)).sqrt();
        let dx = r * (0.5 / x - 1.0) * (-x).exp();
        let dx = dx - 0.5 / (x * x);
        let dy = r * 0.5 * (1.0 / y - 1.0 / (y + 2.0)) * (-x).exp() - 3.0;
        assert!((got.d[0] - dx).abs() < 1e-15, "{} vs {dx}", got.d[0]);
        assert!((got.d[1] - dy).abs() < 1e-15, "{} vs {dy}", got.d[1]);
        assert_eq!(got.d[2..], [0.0, 0.0]);
    }

    #[test]
    // Exactly zero is the convention being tested.
    #[allow(clippy::float_cmp)]
    fn root_of_zero_has_no_slope() {
        let z = Dual::<3>::input(0.0, 0).sqrt();
        assert_eq!(z.d, [0.0; 3]);
    }
}
