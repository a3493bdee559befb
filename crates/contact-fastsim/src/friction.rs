//! Friction laws: the coefficient that bounds the tangential traction.
//!
//! # Falling friction (paper Eq. 3.6, after Kraft 1967 and Huang 2007)
//! `μ = μ_s (1 − λ exp(−κ / γ_tot))`: μ_s at vanishing slip, falling to `μ_s (1 − λ)` at
//! large slip; κ is the characteristic creepage.
//!
//! The paper leaves open (assumptions made here, as docs/design.md states them):
//! - how the creepages combine: `γ_tot = √(γx² + γy² + (a γsp)²)`, the spin creepage made
//!   dimensionless by the semi-axis a in the rolling direction;
//! - how μ enters FASTSIM: as the coefficient of the traction bound, uniform over the patch
//!   (μ evaluated on the rigid creepages, not on the local slip);
//! - the value of μ_s: an input.

use crate::creepage::Creepage;
use crate::dual::{Dual, Real};
use crate::error::{Result, invalid, positive};

/// A law giving the friction coefficient for the rigid creepages of a contact.
pub trait FrictionLaw: Send + Sync {
    /// The friction coefficient for creepage `creep` on a contact with semi-axis
    /// `semi_axis_a_m` (m) in the rolling direction.
    fn coefficient(&self, creep: &Creepage, semi_axis_a_m: f64) -> f64;
    /// The coefficient and its gradient with respect to `(ξ, η, φ, a)` (the last column per
    /// metre of semi-axis), for the contact law's Jacobian.
    fn coefficient_gradient(&self, creep: &Creepage, semi_axis_a_m: f64) -> (f64, [f64; 4]);
    /// Checks the parameters' ranges.
    fn validate(&self) -> Result<()>;
}

/// Coulomb friction with a constant coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantFriction {
    /// Friction coefficient μ > 0.
    pub mu: f64,
}

impl FrictionLaw for ConstantFriction {
    fn coefficient(&self, _: &Creepage, _: f64) -> f64 {
        self.mu
    }
    fn coefficient_gradient(&self, _: &Creepage, _: f64) -> (f64, [f64; 4]) {
        (self.mu, [0.0; 4])
    }
    fn validate(&self) -> Result<()> {
        positive("friction.mu", self.mu, "(0, inf)").map(|_| ())
    }
}

/// The paper's falling friction, Eq. 3.6.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FallingFriction {
    /// Friction coefficient at vanishing slip μ_s > 0.
    pub mu_static: f64,
    /// Fraction lost at large slip, λ in [0, 1).
    pub lambda: f64,
    /// Characteristic creepage κ > 0.
    pub kappa: f64,
}

impl FallingFriction {
    /// `γ_tot = √(γx² + γy² + (a γsp)²)`.
    pub fn combined_creepage(creep: &Creepage, semi_axis_a_m: f64) -> f64 {
        combined(&creep.to_array(), semi_axis_a_m)
    }

    /// μ over any [`Real`], for `creep = [ξ, η, φ]`.
    fn coefficient_of<T: Real>(&self, creep: &[T; 3], semi_axis_a_m: T) -> T {
        let g = combined(creep, semi_axis_a_m);
        // exp(−κ/γ) → 0 as γ → 0: the law starts at μ_s without a division by zero (and with
        // zero slope: every derivative of exp(−κ/γ) vanishes there).
        let fall = if g.value() > 0.0 {
            (T::constant(-self.kappa) / g).exp()
        } else {
            T::constant(0.0)
        };
        (T::constant(1.0) - fall * self.lambda) * self.mu_static
    }
}

/// `γ_tot` over any [`Real`].
fn combined<T: Real>(creep: &[T; 3], semi_axis_a_m: T) -> T {
    let [x, y, spin] = *creep;
    let s = semi_axis_a_m * spin;
    (x * x + y * y + s * s).sqrt()
}

impl FrictionLaw for FallingFriction {
    fn coefficient(&self, creep: &Creepage, semi_axis_a_m: f64) -> f64 {
        self.coefficient_of(&creep.to_array(), semi_axis_a_m)
    }
    fn coefficient_gradient(&self, creep: &Creepage, semi_axis_a_m: f64) -> (f64, [f64; 4]) {
        let c = creep.to_array();
        let mu = self.coefficient_of(
            &std::array::from_fn(|k| Dual::<4>::input(c[k], k)),
            Dual::input(semi_axis_a_m, 3),
        );
        (mu.v, mu.d)
    }
    fn validate(&self) -> Result<()> {
        positive("friction.mu_static", self.mu_static, "(0, inf)")?;
        if !(self.lambda.is_finite() && (0.0..1.0).contains(&self.lambda)) {
            return Err(invalid("friction.lambda", self.lambda, "[0, 1)"));
        }
        positive("friction.kappa", self.kappa, "(0, inf)")?;
        Ok(())
    }
}

/// The friction laws a scenario can name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionModel {
    /// `"law": "constant"`.
    Constant(ConstantFriction),
    /// `"law": "falling"`.
    Falling(FallingFriction),
}

impl FrictionLaw for FrictionModel {
    fn coefficient(&self, creep: &Creepage, semi_axis_a_m: f64) -> f64 {
        match self {
            Self::Constant(f) => f.coefficient(creep, semi_axis_a_m),
            Self::Falling(f) => f.coefficient(creep, semi_axis_a_m),
        }
    }
    fn coefficient_gradient(&self, creep: &Creepage, semi_axis_a_m: f64) -> (f64, [f64; 4]) {
        match self {
            Self::Constant(f) => f.coefficient_gradient(creep, semi_axis_a_m),
            Self::Falling(f) => f.coefficient_gradient(creep, semi_axis_a_m),
        }
    }
    fn validate(&self) -> Result<()> {
        match self {
            Self::Constant(f) => f.validate(),
            Self::Falling(f) => f.validate(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const LAW: FallingFriction = FallingFriction {
        mu_static: 0.3,
        lambda: 0.8,
        kappa: 0.05,
    };

    #[test]
    fn falling_law_limits() {
        let zero = Creepage::default();
        assert_relative_eq!(LAW.coefficient(&zero, 0.005), 0.3);
        let huge = Creepage {
            x: 0.0,
            y: 1e9,
            spin_per_m: 0.0,
        };
        assert_relative_eq!(
            LAW.coefficient(&huge, 0.005),
            0.3 * 0.2,
            max_relative = 1e-9
        );
        // At γ = κ the exponential is e^-1.
        let at_kappa = Creepage {
            x: 0.03,
            y: 0.04,
            spin_per_m: 0.0,
        };
        assert_relative_eq!(
            LAW.coefficient(&at_kappa, 0.005),
            0.3 * (1.0 - 0.8 / std::f64::consts::E),
            max_relative = 1e-14
        );
    }

    #[test]
    fn spin_enters_through_the_semi_axis() {
        let c = Creepage {
            x: 0.0,
            y: 0.0,
            spin_per_m: 10.0,
        };
        assert_relative_eq!(FallingFriction::combined_creepage(&c, 0.005), 0.05);
    }

    #[test]
    fn ranges_are_checked() {
        let bad = FallingFriction { lambda: 1.0, ..LAW };
        assert!(
            bad.validate()
                .unwrap_err()
                .to_string()
                .contains("friction.lambda")
        );
        let bad = FallingFriction { kappa: 0.0, ..LAW };
        assert!(
            bad.validate()
                .unwrap_err()
                .to_string()
                .contains("friction.kappa")
        );
        assert!(
            ConstantFriction { mu: -0.1 }
                .validate()
                .unwrap_err()
                .to_string()
                .contains("friction.mu")
        );
    }
}
