//! A resolved track: rail (section + material) on its support, SI throughout.

use num_complex::Complex64 as C;

use crate::lateral::LateralBeam;
use crate::section::RailSection;
use crate::support::Support;
use crate::vertical::{BeamTheory, BendingBeam};
use crate::web::TwoBeam;

/// Rail steel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailMaterial {
    /// Young's modulus, Pa.
    pub young_pa: f64,
    /// Poisson's ratio (gives `G = E / (2 (1 + nu))`).
    pub poisson: f64,
    /// Density, kg/m^3.
    pub density_kg_m3: f64,
    /// Loss factor applied to both E and G.
    pub loss_factor: f64,
}

impl RailMaterial {
    /// `E (1 + i eta)`, Pa.
    pub fn young(&self) -> C {
        C::new(self.young_pa, self.young_pa * self.loss_factor)
    }
    /// `G (1 + i eta)`, Pa.
    pub fn shear(&self) -> C {
        self.young() / (2.0 * (1.0 + self.poisson))
    }
}

/// A rail on a continuous support.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportedRail {
    /// Cross-section.
    pub section: RailSection,
    /// Material.
    pub material: RailMaterial,
    /// Support.
    pub support: Support,
}

/// The track model of a scenario.
// Built once per scenario: the size difference of the variants costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Track {
    /// Rigid rail: `Y^R = 0`.
    Rigid,
    /// Rail on a continuous support (double layer or embedded).
    Supported(SupportedRail),
}

impl SupportedRail {
    /// Mass per metre, kg/m.
    pub fn mass_per_m(&self) -> f64 {
        self.material.density_kg_m3 * self.section.area_m2
    }

    /// The vertical bending beam.
    pub fn vertical_beam(&self, theory: BeamTheory) -> BendingBeam {
        let s = &self.section;
        let m = &self.material;
        let eb = theory == BeamTheory::EulerBernoulli;
        BendingBeam {
            ei: m.young() * s.i_vertical_m4,
            gak: if eb {
                None
            } else {
                Some(m.shear() * s.shear_coefficient_vertical * s.area_m2)
            },
            mass_per_m: self.mass_per_m(),
            rotary_inertia: if eb {
                0.0
            } else {
                m.density_kg_m3 * s.i_vertical_m4
            },
        }
    }

    /// The one-beam lateral/torsion model.
    pub fn lateral_beam(&self) -> LateralBeam {
        let s = &self.section;
        let m = &self.material;
        LateralBeam {
            ei: m.young() * s.i_lateral_m4,
            gak: m.shear() * s.shear_coefficient_lateral * s.area_m2,
            gj: m.shear() * s.torsion_constant_m4,
            e_gamma: m.young() * s.warping_constant_m6,
            mass_per_m: self.mass_per_m(),
            rotary_inertia: m.density_kg_m3 * s.i_lateral_m4,
            polar_inertia: m.density_kg_m3 * s.polar_moment_m4,
            centroid_above_sc_m: s.shear_centre_below_head_m - s.centroid_below_head_m,
            support_below_sc_m: s.foot_below_head_m - s.shear_centre_below_head_m,
            head_above_sc_m: s.shear_centre_below_head_m,
        }
    }

    /// The two-beam (web flexibility) model, when the section has parts.
    pub fn two_beam(&self) -> Option<TwoBeam> {
        let m = &self.material;
        self.section.parts.map(|parts| TwoBeam {
            parts,
            young: m.young(),
            shear: m.shear(),
            poisson: m.poisson,
            density: m.density_kg_m3,
            foot_below_head_m: self.section.foot_below_head_m,
        })
    }
}
