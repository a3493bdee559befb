//! Elastic constants of the two bodies and their combinations.
//!
//! Hertz uses the contact modulus `1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2` (Johnson, Contact
//! Mechanics, 1985, eq. 4.3). Kalker's creep theory assumes quasi-identical bodies; for
//! dissimilar ones it uses the combined `2/G = 1/G1 + 1/G2` and `ν/G = (ν1/G1 + ν2/G2)/2`
//! (Kalker, Three-dimensional elastic bodies in rolling contact, 1990, sect. 1.5).

use crate::error::{Result, derived, invalid, positive};

/// Young's modulus and Poisson's ratio of one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticMaterial {
    /// Young's modulus E, Pa.
    pub young_pa: f64,
    /// Poisson's ratio ν, in [0, 0.5).
    pub poisson: f64,
}

impl ElasticMaterial {
    /// Wheel and rail steel (E = 210 GPa, ν = 0.28).
    pub const STEEL: Self = Self {
        young_pa: 2.1e11,
        poisson: 0.28,
    };

    /// Checks the ranges: E > 0, 0 <= ν < 0.5.
    pub fn validate(&self) -> Result<()> {
        positive("material.young_pa", self.young_pa, "(0, inf) Pa")?;
        if !(self.poisson.is_finite() && (0.0..0.5).contains(&self.poisson)) {
            return Err(invalid("material.poisson", self.poisson, "[0, 0.5)"));
        }
        Ok(())
    }

    /// Shear modulus G = E / (2 (1 + ν)), Pa.
    pub fn shear_modulus(&self) -> f64 {
        self.young_pa / (2.0 * (1.0 + self.poisson))
    }
}

/// The constants a contact needs, combined from both bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMaterial {
    /// Contact modulus E*, Pa (Hertz).
    pub contact_modulus_pa: f64,
    /// Combined shear modulus G, Pa (creep).
    pub shear_modulus_pa: f64,
    /// Combined Poisson's ratio ν (creep).
    pub poisson: f64,
}

impl ContactMaterial {
    /// Combines wheel and rail materials after validating both.
    pub fn new(wheel: &ElasticMaterial, rail: &ElasticMaterial) -> Result<Self> {
        wheel.validate()?;
        rail.validate()?;
        let compliance = (1.0 - wheel.poisson.powi(2)) / wheel.young_pa
            + (1.0 - rail.poisson.powi(2)) / rail.young_pa;
        let (g1, g2) = (wheel.shear_modulus(), rail.shear_modulus());
        let g = 2.0 / (1.0 / g1 + 1.0 / g2);
        let nu = 0.5 * g * (wheel.poisson / g1 + rail.poisson / g2);
        Ok(Self {
            contact_modulus_pa: derived(
                "material.young_pa",
                "the contact modulus E*",
                1.0 / compliance,
            )?,
            shear_modulus_pa: derived("material.young_pa", "the shear modulus G", g)?,
            poisson: nu,
        })
    }

    /// Both bodies of one material.
    pub fn same(material: &ElasticMaterial) -> Result<Self> {
        Self::new(material, material)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn identical_bodies_keep_their_constants() {
        let m = ElasticMaterial {
            young_pa: 2.0e11,
            poisson: 0.3,
        };
        let c = ContactMaterial::same(&m).unwrap();
        assert_relative_eq!(
            c.contact_modulus_pa,
            2.0e11 / (2.0 * 0.91),
            max_relative = 1e-14
        );
        assert_relative_eq!(c.shear_modulus_pa, m.shear_modulus(), max_relative = 1e-14);
        assert_relative_eq!(c.poisson, 0.3, max_relative = 1e-14);
    }

    #[test]
    fn bad_constants_name_the_field() {
        let err = ContactMaterial::same(&ElasticMaterial {
            young_pa: 2e11,
            poisson: 0.5,
        })
        .unwrap_err();
        assert!(err.to_string().contains("material.poisson"));
        let err = ContactMaterial::same(&ElasticMaterial {
            young_pa: f64::NAN,
            poisson: 0.3,
        })
        .unwrap_err();
        assert!(err.to_string().contains("material.young_pa"));
    }
}
