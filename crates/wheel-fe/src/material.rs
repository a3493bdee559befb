//! Linear isotropic elastic materials of the section (steel, rubber).
//!
//! Lamé constants from E and ν: `λ = E ν / ((1 + ν)(1 − 2ν))`, `μ = G = E / (2(1 + ν))`,
//! bulk modulus `κ = λ + 2μ/3` (any text on linear elasticity, e.g. Timoshenko & Goodier,
//! Theory of Elasticity, ch. 1). Rubber is usually characterised by its shear modulus
//! and a loss factor; it is nearly incompressible (ν → 0.5, κ ≫ G), which locks low-order
//! displacement elements. The element integrates the volumetric part of the strain energy
//! with a reduced rule for such materials (see [`crate::axisymmetric`]).

use serde::{Deserialize, Serialize};

use crate::error::{Result, WheelFeError, check_positive, check_range};

/// A material as written in a section file: give **either** `young_pa` **or**
/// `shear_modulus_pa` (rubber), plus Poisson's ratio and density.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Young's modulus E (Pa).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub young_pa: Option<f64>,
    /// Shear modulus G (Pa), the usual datum of a rubber; E = 2 G (1 + ν).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_modulus_pa: Option<f64>,
    /// Poisson's ratio ν, in (−1, 0.5). Rubber: 0.49 ... 0.4999.
    pub poisson: f64,
    /// Density ρ (kg/m³).
    pub density_kg_m3: f64,
    /// Material loss factor η (hysteretic damping, E* = E (1 + iη)); used by the
    /// `rubber_loss_factor` damping rule. Default 0.
    #[serde(default)]
    pub loss_factor: f64,
}

/// A validated material in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E (Pa).
    pub young: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
    /// Loss factor η (−).
    pub loss_factor: f64,
}

impl Material {
    /// A material from E (Pa), ν and ρ (kg/m³), no loss.
    pub fn new(young: f64, poisson: f64, density: f64) -> Result<Self> {
        let m = Self {
            young,
            poisson,
            density,
            loss_factor: 0.0,
        };
        m.validate("material")?;
        Ok(m)
    }

    /// Check the ranges; `field` prefixes the error paths.
    pub fn validate(&self, field: &str) -> Result<()> {
        // ν first: a rubber's E = 2 G (1 + ν) is made from it, so a bad ν is named as such.
        // ν = 0.5 exactly is incompressible (κ infinite): not representable here.
        if !(self.poisson.is_finite() && self.poisson > -1.0 && self.poisson <= 0.4999) {
            return Err(WheelFeError::OutOfRange {
                field: format!("{field}.poisson"),
                value: self.poisson,
                allowed: "(-1, 0.4999]".into(),
            });
        }
        check_positive(&format!("{field}.young_pa"), self.young, 1e13)?;
        check_positive(&format!("{field}.density_kg_m3"), self.density, 1e5)?;
        check_range(&format!("{field}.loss_factor"), self.loss_factor, 0.0, 10.0)?;
        Ok(())
    }

    /// Shear modulus μ = G = E / (2(1 + ν)) (Pa).
    pub fn shear_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }

    /// Lamé's first constant λ = E ν / ((1 + ν)(1 − 2ν)) (Pa).
    pub fn lame_lambda(&self) -> f64 {
        self.young * self.poisson / ((1.0 + self.poisson) * (1.0 - 2.0 * self.poisson))
    }

    /// Bulk modulus κ = λ + 2μ/3 (Pa).
    pub fn bulk_modulus(&self) -> f64 {
        self.lame_lambda() + 2.0 / 3.0 * self.shear_modulus()
    }
}

impl MaterialSpec {
    /// Validate and convert to SI; `field` is the JSON path of this material.
    pub fn to_material(&self, field: &str) -> Result<Material> {
        let young = match (self.young_pa, self.shear_modulus_pa) {
            (Some(e), None) => e,
            (None, Some(g)) => {
                check_positive(&format!("{field}.shear_modulus_pa"), g, 1e13)?;
                2.0 * g * (1.0 + self.poisson)
            }
            _ => {
                return Err(WheelFeError::Invalid {
                    field: field.to_string(),
                    message: "give exactly one of `young_pa` and `shear_modulus_pa`".into(),
                });
            }
        };
        let m = Material {
            young,
            poisson: self.poisson,
            density: self.density_kg_m3,
            loss_factor: self.loss_factor,
        };
        m.validate(field)?;
        Ok(m)
    }
}
