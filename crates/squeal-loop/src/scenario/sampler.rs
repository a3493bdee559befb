//! How a scenario's numeric leaves become numbers: fixed values only, means, or draws.

use super::param::{Param, Range};
use crate::error::{Result, invalid};
use rand::Rng;

/// Turns a leaf into a number, checking it against its allowed range.
pub trait Sampler {
    /// The number for leaf `param` at JSON path `path`.
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64>;
}

/// Numbers only: a distribution is an error (e.g. `squeal creep`'s input).
pub struct FixedOnly;

impl Sampler for FixedOnly {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        range.check(path, param.fixed(path)?)
    }
}

/// Every distribution at its mean (the nominal case).
pub struct Nominal;

impl Sampler for Nominal {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        param.validate(path, range)?;
        range.check(path, param.mean())
    }
}

/// Checks every leaf's range and distribution support without drawing.
pub struct Validate;

impl Sampler for Validate {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        param.validate(path, range)?;
        Ok(param.mean())
    }
}

/// Draws from a random stream (one stream per Monte-Carlo case).
pub struct Draw<'r, R: Rng + ?Sized>(pub &'r mut R);

impl<R: Rng + ?Sized> Sampler for Draw<'_, R> {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        range.check(path, param.draw(self.0))
    }
}

/// Takes the distributions, in the order their leaves are resolved, at given quantiles
/// (the points of a sampling design); fixed values as they are.
pub struct AtQuantiles<'u> {
    /// One quantile in [0, 1] per distribution leaf.
    pub quantiles: &'u [f64],
    /// How many have been used.
    pub used: usize,
}

impl Sampler for AtQuantiles<'_> {
    fn value(&mut self, path: &str, param: &Param, range: &Range) -> Result<f64> {
        if let Param::Value(v) = param {
            return range.check(path, *v);
        }
        let u = *self.quantiles.get(self.used).ok_or_else(|| {
            invalid(
                path,
                format!("only {} quantiles given", self.quantiles.len()),
            )
        })?;
        Range::between(0.0, true, 1.0, true, "").check(&format!("{path} (quantile)"), u)?;
        self.used += 1;
        range.check(path, param.quantile(u))
    }
}
