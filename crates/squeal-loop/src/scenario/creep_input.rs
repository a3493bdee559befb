//! The input of `squeal creep`: one contact, numbers only, SI load and speed.

use super::contact::{CreepageSpec, FastsimSpec, FrictionSpec, GeometrySpec, MaterialSpec};
use super::param::Param;
use super::ranges;
use super::sampler::{FixedOnly, Sampler};
use crate::error::{LoopError, Result};
use contact_fastsim::{ContactLaw, Creepage, FrictionModel};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `squeal creep` input (docs/design.md): the keys of a scenario contact, with the load in N and
/// the rolling speed. An optional `angle_deg` (default 0) is the contact angle used for the
/// wheel's rolling-direction curvature cos(θ)/r, as in a scenario.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CreepInput {
    /// A label, echoed in the output.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Normal load, N (> 0).
    pub normal_force_n: Param,
    /// Rolling speed, m/s (> 0).
    pub speed_m_s: Param,
    /// Contact angle, degrees (only affects the wheel's rolling curvature).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle_deg: Option<Param>,
    /// Creepages.
    pub creepage: CreepageSpec,
    /// Radii or semi-axes.
    pub geometry: GeometrySpec,
    /// Friction law.
    pub friction: FrictionSpec,
    /// Elastic constants of wheel and rail.
    pub material: MaterialSpec,
    /// FASTSIM settings.
    #[serde(default)]
    pub fastsim: FastsimSpec,
}

/// A resolved creep problem in SI units.
#[derive(Debug, Clone)]
pub struct CreepProblem {
    /// The label.
    pub name: Option<String>,
    /// The contact law.
    pub law: ContactLaw<FrictionModel>,
    /// The creepages.
    pub creepage: Creepage,
    /// Normal load, N.
    pub normal_force_n: f64,
    /// Rolling speed, m/s.
    pub speed_m_s: f64,
}

impl CreepInput {
    /// Parses JSON text; unknown keys and wrong types are reported with their JSON path.
    pub fn from_json(text: &str) -> Result<Self> {
        super::parse_json(text)
    }

    /// Checks every value and builds the contact law.
    pub fn resolve(&self) -> Result<CreepProblem> {
        let s = &mut FixedOnly;
        let normal_force_n = s.value(
            "normal_force_n",
            &self.normal_force_n,
            &ranges::NORMAL_FORCE_N,
        )?;
        let speed_m_s = s.value("speed_m_s", &self.speed_m_s, &ranges::SPEED_M_S)?;
        let angle = match &self.angle_deg {
            Some(p) => s.value("angle_deg", p, &ranges::ANGLE_DEG)?,
            None => 0.0,
        };
        let creepage = self.creepage.resolve("creepage", s)?;
        let geometry = self.geometry.resolve("geometry", angle.to_radians(), s)?;
        let friction = self.friction.resolve("friction", s)?;
        let material = self.material.resolve("material", s)?;
        let params = self.fastsim.resolve("fastsim")?;
        let law = ContactLaw::new(&geometry, material, normal_force_n, friction, params).map_err(
            |cause| LoopError::Contact {
                path: "geometry".into(),
                cause,
            },
        )?;
        Ok(CreepProblem {
            name: self.name.clone(),
            law,
            creepage,
            normal_force_n,
            speed_m_s,
        })
    }
}
