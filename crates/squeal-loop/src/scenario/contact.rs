//! The contact part of a scenario (and of `squeal creep`'s input): file types in the units of
//! the file, and their conversion to the SI types of `contact-fastsim`.

use super::param::{Compact, Param, Range};
use super::ranges;
use super::sampler::Sampler;
use crate::error::{LoopError, Result, invalid};
use contact_fastsim::{
    ConstantFriction, ContactGeometry, ContactMaterial, Creepage, ElasticMaterial, FallingFriction,
    FastsimParams, FastsimVariant, FrictionModel, PrincipalRadii, TractionBound,
};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Elastic constants (both bodies; the density is used by models that need mass).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Young's modulus, Pa.
    pub young_pa: Param,
    /// Poisson's ratio, [0, 0.5).
    pub poisson: Param,
    /// Density, kg/m³.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_m3: Option<Param>,
}

/// Creepages (rigid slip velocities over the rolling speed).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CreepageSpec {
    /// Longitudinal creepage, -.
    pub x: Param,
    /// Lateral creepage, -.
    pub y: Param,
    /// Spin creepage, 1/m.
    pub spin_per_m: Param,
}

/// Contact geometry: principal radii (null or absent = flat, negative = concave), or the
/// semi-axes of the contact ellipse at the nominal load.
#[derive(Debug, Clone, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GeometrySpec {
    /// Wheel rolling radius r at the contact, m. The curvature in the rolling direction of
    /// the wheel surface is cos(θ)/r for a contact angle θ (Meusnier's theorem).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_rolling_radius_m: Option<Param>,
    /// Wheel profile radius in the transverse plane, m (null = straight).
    #[serde(default)]
    pub wheel_transverse_radius_m: Option<Param>,
    /// Rail profile radius in the transverse plane, m (null = flat).
    #[serde(default)]
    pub rail_transverse_radius_m: Option<Param>,
    /// Rail radius in the rolling direction, m (null = straight rail).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_rolling_radius_m: Option<Param>,
    /// Semi-axes [a along rolling, b lateral] at the nominal load, mm (instead of radii).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub semi_axes_mm: Option<[Param; 2]>,
}

/// The friction law (`"law": "falling"` or `"constant"`).
// The variants hold structs of their own so that an error inside one can be named by its
// key: serde reports errors inside an internally tagged enum at the enum, and `parse_json`
// reads the content again as the variant's struct. (Not a doc comment: the schema shows
// the doc text.)
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "law", rename_all = "lowercase")]
pub enum FrictionSpec {
    /// The paper's Eq. 3.6: μ = μ_s (1 − λ exp(−κ/γ_tot)).
    Falling(FallingFrictionSpec),
    /// Coulomb friction.
    Constant(ConstantFrictionSpec),
}

/// `"law": "falling"`, the paper's Eq. 3.6: μ = μ_s (1 − λ exp(−κ/γ_tot)).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FallingFrictionSpec {
    /// μ_s, friction coefficient at vanishing slip.
    pub mu_static: Param,
    /// λ in [0, 1).
    pub lambda: Param,
    /// κ > 0, characteristic creepage.
    pub kappa: Param,
}

/// `"law": "constant"`, Coulomb friction.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConstantFrictionSpec {
    /// μ > 0.
    pub mu: Param,
}

/// Traction bound shape in a file.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum BoundSpec {
    /// Kalker's parabolic bound.
    #[default]
    Parabolic,
    /// Hertzian (elliptic) bound.
    Elliptic,
}

/// FASTSIM variant in a file.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum VariantSpec {
    /// Kalker 1982, three constant flexibilities (as the paper).
    Kalker,
    /// CONTACT's blended flexibilities (closest to the exact theory in full slip).
    #[default]
    Blended,
}

/// FASTSIM settings (all optional).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FastsimSpec {
    /// Elements per strip along x, [2, 4096].
    pub nx: usize,
    /// Strips across y, [2, 4096].
    pub ny: usize,
    /// `parabolic` (default) or `elliptic`.
    pub bound: BoundSpec,
    /// `blended` (default) or `kalker`.
    pub variant: VariantSpec,
}

impl Default for FastsimSpec {
    fn default() -> Self {
        let p = FastsimParams::default();
        Self {
            nx: p.nx,
            ny: p.ny,
            bound: BoundSpec::Parabolic,
            variant: VariantSpec::Blended,
        }
    }
}

impl FastsimSpec {
    /// The SI parameters, checked.
    pub fn resolve(&self, path: &str) -> Result<FastsimParams> {
        let p = FastsimParams {
            nx: self.nx,
            ny: self.ny,
            bound: match self.bound {
                BoundSpec::Parabolic => TractionBound::Parabolic,
                BoundSpec::Elliptic => TractionBound::Elliptic,
            },
            variant: match self.variant {
                VariantSpec::Kalker => FastsimVariant::Kalker,
                VariantSpec::Blended => FastsimVariant::Blended,
            },
        };
        let grid = Range::between(
            2.0,
            true,
            FastsimParams::MAX_GRID as f64,
            true,
            "(whole number)",
        );
        grid.check(&format!("{path}.nx"), self.nx as f64)?;
        grid.check(&format!("{path}.ny"), self.ny as f64)?;
        Ok(p)
    }
}

impl MaterialSpec {
    /// Elastic constants for the contact (both bodies of this material).
    pub fn resolve(&self, path: &str, s: &mut impl Sampler) -> Result<ContactMaterial> {
        let young = s.value(
            &format!("{path}.young_pa"),
            &self.young_pa,
            &ranges::YOUNG_PA,
        )?;
        let nu = s.value(&format!("{path}.poisson"), &self.poisson, &ranges::POISSON)?;
        if let Some(rho) = &self.density_kg_m3 {
            s.value(
                &format!("{path}.density_kg_m3"),
                rho,
                &ranges::DENSITY_KG_M3,
            )?;
        }
        ContactMaterial::same(&ElasticMaterial {
            young_pa: young,
            poisson: nu,
        })
        .map_err(|cause| LoopError::Contact {
            path: path.to_owned(),
            cause,
        })
    }
}

impl CreepageSpec {
    /// The creepages.
    pub fn resolve(&self, path: &str, s: &mut impl Sampler) -> Result<Creepage> {
        Ok(Creepage {
            x: s.value(&format!("{path}.x"), &self.x, &ranges::CREEPAGE)?,
            y: s.value(&format!("{path}.y"), &self.y, &ranges::CREEPAGE)?,
            spin_per_m: s.value(
                &format!("{path}.spin_per_m"),
                &self.spin_per_m,
                &ranges::SPIN_PER_M,
            )?,
        })
    }
}

impl GeometrySpec {
    /// The SI geometry for contact angle `angle_rad`.
    pub fn resolve(
        &self,
        path: &str,
        angle_rad: f64,
        s: &mut impl Sampler,
    ) -> Result<ContactGeometry> {
        let any_radius = self.wheel_rolling_radius_m.is_some()
            || self.wheel_transverse_radius_m.is_some()
            || self.rail_transverse_radius_m.is_some()
            || self.rail_rolling_radius_m.is_some();
        match (&self.semi_axes_mm, any_radius) {
            (Some(_), true) => Err(invalid(path, "give either radii or semi_axes_mm, not both")),
            (Some([a, b]), false) => {
                let a = s.value(&format!("{path}.semi_axes_mm[0]"), a, &ranges::SEMI_AXIS_MM)?;
                let b = s.value(&format!("{path}.semi_axes_mm[1]"), b, &ranges::SEMI_AXIS_MM)?;
                Ok(ContactGeometry::SemiAxes {
                    a_m: a * 1e-3,
                    b_m: b * 1e-3,
                })
            }
            (None, _) => {
                let key = "wheel_rolling_radius_m";
                let rolling = self.wheel_rolling_radius_m.as_ref().ok_or_else(|| {
                    invalid(path, format!("{key} is required (or give semi_axes_mm)"))
                })?;
                let r = s.value(&format!("{path}.{key}"), rolling, &ranges::ROLLING_RADIUS_M)?;
                let cos = angle_rad.cos();
                if cos < 1e-3 {
                    return Err(invalid(
                        path,
                        "a contact angle within 0.06 deg of 90 deg leaves no rolling curvature",
                    ));
                }
                Ok(ContactGeometry::Radii(PrincipalRadii {
                    wheel_rolling_m: r / cos,
                    wheel_transverse_m: radius(
                        s,
                        path,
                        "wheel_transverse_radius_m",
                        &self.wheel_transverse_radius_m,
                    )?,
                    rail_transverse_m: radius(
                        s,
                        path,
                        "rail_transverse_radius_m",
                        &self.rail_transverse_radius_m,
                    )?,
                    rail_rolling_m: radius(
                        s,
                        path,
                        "rail_rolling_radius_m",
                        &self.rail_rolling_radius_m,
                    )?,
                }))
            }
        }
    }
}

/// An optional signed radius: null = flat; its magnitude in [`ranges::RADIUS_MAGNITUDE_M`].
fn radius(s: &mut impl Sampler, path: &str, key: &str, p: &Option<Param>) -> Result<Option<f64>> {
    let Some(p) = p else { return Ok(None) };
    let path = format!("{path}.{key}");
    let m = ranges::RADIUS_MAGNITUDE_M;
    let r = s.value(&path, p, &Range::between(-m.hi, true, m.hi, true, m.unit))?;
    if r == 0.0 {
        return Err(invalid(
            path,
            "0 is not a radius: use null for a flat surface",
        ));
    }
    if r.abs() < m.lo {
        return Err(invalid(
            path,
            format!(
                "{} is outside the allowed range: the magnitude must lie in {}",
                Compact(r),
                m.describe()
            ),
        ));
    }
    Ok(Some(r))
}

impl FrictionSpec {
    /// The friction law.
    pub fn resolve(&self, path: &str, s: &mut impl Sampler) -> Result<FrictionModel> {
        Ok(match self {
            Self::Falling(FallingFrictionSpec {
                mu_static,
                lambda,
                kappa,
            }) => FrictionModel::Falling(FallingFriction {
                mu_static: s.value(&format!("{path}.mu_static"), mu_static, &ranges::MU)?,
                lambda: s.value(&format!("{path}.lambda"), lambda, &ranges::LAMBDA)?,
                kappa: s.value(&format!("{path}.kappa"), kappa, &ranges::KAPPA)?,
            }),
            Self::Constant(ConstantFrictionSpec { mu }) => {
                FrictionModel::Constant(ConstantFriction {
                    mu: s.value(&format!("{path}.mu"), mu, &ranges::MU)?,
                })
            }
        })
    }
}
