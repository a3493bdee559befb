//! Scenario keys of the `track` object (docs/design.md, "Scenario file"), defaults and
//! validation.
//!
//! Every key is optional where a built-in section or a default exists. Defaults describe the
//! paper's tram track (18 m curve: grooved rail, ballasted track) and are justified in
//! `docs/track-mobility.md`:
//!
//! | key | default | why |
//! |---|---|---|
//! | `rail.section` | `60R2` | the grooved rail (Ri60N) common on European tramways |
//! | `rail.young_pa`, `poisson`, `density_kg_m3` | 2.1e11, 0.3, 7850 | rail steel |
//! | `rail.loss_factor` | 0.02 | Thompson 2009, Table 3.1 (rail damping) |
//! | `sleeper_spacing_m` | 0.6 | standard ballasted track |
//! | `pad.vertical_stiffness_n_per_m` | 3.5e8 | medium-stiff pad (Thompson 2009, Sect. 3.4: soft ~1e8, stiff ~1e9) |
//! | `pad.lateral_stiffness_n_per_m` | 5.0e7 | about 1/7 of vertical (Wu & Thompson 1999 use ratios of this order) |
//! | `pad.longitudinal_stiffness_n_per_m` | 4.0e7 | pad shear, of the order of the lateral one |
//! | `pad.rotational_stiffness_nm_per_rad` | 6.0e4 | pad roll stiffness of the order k_v b^2 / 12 for b ~ 0.15 m and ~1/10 contact |
//! | `pad.loss_factor` | 0.25 | Thompson 2009 (rubber pads 0.2-0.3) |
//! | `sleeper.mass_kg` | 150 | half of a concrete monoblock sleeper |
//! | `ballast.vertical_stiffness_n_per_m` | 5.0e7 | Thompson 2009, Table 3.1 (ballast per sleeper end) |
//! | `ballast.lateral_stiffness_n_per_m` | 3.5e7 | ballast lateral, ~0.7 of vertical |
//! | `ballast.longitudinal_stiffness_n_per_m` | 3.0e7 | ballast longitudinal |
//! | `ballast.loss_factor` | 1.0 | Thompson 2009, Table 3.1 |
//!
//! Embedded rail (`"model": "embedded"`) uses `rail` and `layer` with per-metre keys
//! (defaults: an elastic compound in a street track): `vertical_stiffness_n_per_m2` 5e7,
//! `lateral_stiffness_n_per_m2` 5e7, `longitudinal_stiffness_n_per_m2` 3e7,
//! `rotational_stiffness_nm_per_rad_m` 5e4, `loss_factor` 0.3.

use serde::{Deserialize, Serialize};

use crate::error::{TrackError, non_negative, out_of_range, positive};
use crate::section::{BUILTIN_SECTIONS, RailSection};
use crate::support::{Ballast, DoubleLayer, EmbeddedLayer, Pad, Support};
use crate::track::{RailMaterial, SupportedRail, Track};

/// The `track` object of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(tag = "model", rename_all = "lowercase")]
#[schemars(rename = "TrackConfig")]
pub enum TrackConfig<T = f64> {
    /// `Y^R = 0`.
    Rigid,
    /// Rail on a continuous pad - sleeper - ballast double layer.
    Continuous(ContinuousConfig<T>),
    /// Rail in a continuous elastic layer on a rigid slab.
    Embedded(EmbeddedConfig<T>),
}

impl Default for TrackConfig {
    /// The paper's tram track: continuous, every key at its default.
    fn default() -> Self {
        TrackConfig::Continuous(ContinuousConfig::default())
    }
}

/// Rail keys: a named section, optionally overridden number by number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "RailConfig")]
pub struct RailConfig<T = f64> {
    /// Built-in section name: `60E1`, `UIC60`, `60R2` (Ri60N), `59R2` (Ri59N).
    pub section: Option<String>,
    /// Young's modulus of the rail steel, Pa.
    pub young_pa: Option<T>,
    /// Poisson's ratio of the rail steel (gives the shear modulus G = E / (2 (1 + ν))).
    pub poisson: Option<T>,
    /// Density of the rail steel, kg/m^3.
    pub density_kg_m3: Option<T>,
    /// Loss factor of the rail, applied to both E and G (E (1 + iη)).
    pub loss_factor: Option<T>,
    /// Cross-section area, m^2 (mass per metre = density × area).
    pub area_m2: Option<T>,
    /// Second moment of area for vertical bending, m^4.
    pub i_vertical_m4: Option<T>,
    /// Second moment of area for lateral bending, m^4.
    pub i_lateral_m4: Option<T>,
    /// Timoshenko shear coefficient of vertical bending.
    pub shear_coefficient_vertical: Option<T>,
    /// Timoshenko shear coefficient of lateral bending.
    pub shear_coefficient_lateral: Option<T>,
    /// St Venant torsion constant, m^4.
    pub torsion_constant_m4: Option<T>,
    /// Warping constant about the shear centre, m^6.
    pub warping_constant_m6: Option<T>,
    /// Polar moment of area about the centroid, m^4.
    pub polar_moment_m4: Option<T>,
    /// Depth of the shear centre below the top of the head, m.
    pub shear_centre_below_head_m: Option<T>,
    /// Depth of the centroid below the top of the head, m.
    pub centroid_below_head_m: Option<T>,
    /// Depth of the foot's underside (where the pad acts) below the top of the head: the
    /// rail height, m.
    pub foot_below_head_m: Option<T>,
}

/// Pad keys (per rail seat).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "PadConfig")]
pub struct PadConfig<T = f64> {
    /// Vertical stiffness of one rail seat, N/m.
    pub vertical_stiffness_n_per_m: Option<T>,
    /// Lateral stiffness of one rail seat, N/m (acting at the foot).
    pub lateral_stiffness_n_per_m: Option<T>,
    /// Longitudinal (shear) stiffness of one rail seat, N/m.
    pub longitudinal_stiffness_n_per_m: Option<T>,
    /// Roll stiffness of one rail seat (rotation about the rail axis), N m/rad.
    pub rotational_stiffness_nm_per_rad: Option<T>,
    /// Loss factor of every pad stiffness.
    pub loss_factor: Option<T>,
}

/// Sleeper keys (the half sleeper under one rail).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "SleeperConfig")]
pub struct SleeperConfig<T = f64> {
    /// Mass of the half sleeper, kg.
    pub mass_kg: Option<T>,
}

/// Ballast keys (per half sleeper).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "BallastConfig")]
pub struct BallastConfig<T = f64> {
    /// Vertical stiffness under one half sleeper, N/m.
    pub vertical_stiffness_n_per_m: Option<T>,
    /// Lateral stiffness under one half sleeper, N/m.
    pub lateral_stiffness_n_per_m: Option<T>,
    /// Longitudinal stiffness under one half sleeper, N/m.
    pub longitudinal_stiffness_n_per_m: Option<T>,
    /// Loss factor of every ballast stiffness.
    pub loss_factor: Option<T>,
}

/// `"model": "continuous"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, bound(deserialize = "T: Deserialize<'de>"))]
#[schemars(rename = "ContinuousConfig")]
pub struct ContinuousConfig<T = f64> {
    /// The rail: a named section, optionally overridden number by number.
    #[serde(default)]
    pub rail: RailConfig<T>,
    /// Distance between sleepers, m (the support is smeared over it: stiffness and mass
    /// per support divided by the spacing).
    pub sleeper_spacing_m: Option<T>,
    /// The rail pad, per rail seat.
    #[serde(default)]
    pub pad: PadConfig<T>,
    /// The half sleeper under one rail.
    #[serde(default)]
    pub sleeper: SleeperConfig<T>,
    /// The ballast under one half sleeper.
    #[serde(default)]
    pub ballast: BallastConfig<T>,
}

/// Embedded-layer keys, per metre of rail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "LayerConfig")]
pub struct LayerConfig<T = f64> {
    /// Vertical stiffness per metre of rail, N/m^2.
    pub vertical_stiffness_n_per_m2: Option<T>,
    /// Lateral stiffness per metre, N/m^2 (acting at the foot).
    pub lateral_stiffness_n_per_m2: Option<T>,
    /// Longitudinal stiffness per metre, N/m^2.
    pub longitudinal_stiffness_n_per_m2: Option<T>,
    /// Roll stiffness per metre, N m / (rad m).
    pub rotational_stiffness_nm_per_rad_m: Option<T>,
    /// Loss factor.
    pub loss_factor: Option<T>,
}

/// `"model": "embedded"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, bound(deserialize = "T: Deserialize<'de>"))]
#[schemars(rename = "EmbeddedConfig")]
pub struct EmbeddedConfig<T = f64> {
    /// The rail: a named section, optionally overridden number by number.
    #[serde(default)]
    pub rail: RailConfig<T>,
    /// The elastic layer the rail is embedded in, per metre of rail.
    #[serde(default)]
    pub layer: LayerConfig<T>,
}

/// Defines `Default` (every key absent) and `try_map` (every given number through a function
/// of its key) for a config struct whose keys are numbers (`leaves`), other things kept as
/// they are (`kept`), and nested configs (`nested`, keys prefixed with the nested name).
macro_rules! leaf_config {
    ($ty:ident { leaves: [$($leaf:ident),*], kept: [$($kept:ident),*], nested: [$($nest:ident),*] }) => {
        impl<T> Default for $ty<T> {
            fn default() -> Self {
                Self { $($leaf: None,)* $($kept: Default::default(),)* $($nest: Default::default(),)* }
            }
        }
        impl<T> $ty<T> {
            /// The same keys with every given number `v` at key path `k` (`prefix` + key)
            /// replaced by `f(k, v)`; the first error stops.
            pub fn try_map<U, E>(
                &self,
                prefix: &str,
                f: &mut impl FnMut(&str, &T) -> Result<U, E>,
            ) -> Result<$ty<U>, E> {
                Ok($ty {
                    $($leaf: match &self.$leaf {
                        Some(v) => Some(f(&format!("{prefix}{}", stringify!($leaf)), v)?),
                        None => None,
                    },)*
                    $($kept: self.$kept.clone(),)*
                    $($nest: self.$nest.try_map(&format!("{prefix}{}.", stringify!($nest)), f)?,)*
                })
            }
        }
    };
}

leaf_config!(RailConfig {
    leaves: [
        young_pa,
        poisson,
        density_kg_m3,
        loss_factor,
        area_m2,
        i_vertical_m4,
        i_lateral_m4,
        shear_coefficient_vertical,
        shear_coefficient_lateral,
        torsion_constant_m4,
        warping_constant_m6,
        polar_moment_m4,
        shear_centre_below_head_m,
        centroid_below_head_m,
        foot_below_head_m
    ],
    kept: [section],
    nested: []
});
leaf_config!(PadConfig {
    leaves: [
        vertical_stiffness_n_per_m,
        lateral_stiffness_n_per_m,
        longitudinal_stiffness_n_per_m,
        rotational_stiffness_nm_per_rad,
        loss_factor
    ],
    kept: [],
    nested: []
});
leaf_config!(SleeperConfig {
    leaves: [mass_kg],
    kept: [],
    nested: []
});
leaf_config!(BallastConfig {
    leaves: [
        vertical_stiffness_n_per_m,
        lateral_stiffness_n_per_m,
        longitudinal_stiffness_n_per_m,
        loss_factor
    ],
    kept: [],
    nested: []
});
leaf_config!(ContinuousConfig {
    leaves: [sleeper_spacing_m],
    kept: [],
    nested: [rail, pad, sleeper, ballast]
});
leaf_config!(LayerConfig {
    leaves: [
        vertical_stiffness_n_per_m2,
        lateral_stiffness_n_per_m2,
        longitudinal_stiffness_n_per_m2,
        rotational_stiffness_nm_per_rad_m,
        loss_factor
    ],
    kept: [],
    nested: []
});
leaf_config!(EmbeddedConfig {
    leaves: [],
    kept: [],
    nested: [rail, layer]
});

impl<T> TrackConfig<T> {
    /// The same track with every given number `v` at key path `k` (e.g. `pad.loss_factor`)
    /// replaced by `f(k, v)`, in the order of the keys above: how a scenario whose keys may
    /// be distributions becomes the numbers of one case. The first error stops.
    pub fn try_map<U, E>(
        &self,
        f: &mut impl FnMut(&str, &T) -> Result<U, E>,
    ) -> Result<TrackConfig<U>, E> {
        Ok(match self {
            TrackConfig::Rigid => TrackConfig::Rigid,
            TrackConfig::Continuous(c) => TrackConfig::Continuous(c.try_map("", f)?),
            TrackConfig::Embedded(e) => TrackConfig::Embedded(e.try_map("", f)?),
        })
    }
}

fn or(v: Option<f64>, d: f64) -> Option<f64> {
    Some(v.unwrap_or(d))
}

/// The number of a resolved key (NaN, rejected by every range check, if absent).
fn val(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

impl RailConfig {
    fn resolved(&self) -> Result<RailConfig, TrackError> {
        let name = self.section.clone().unwrap_or_else(|| "60R2".to_string());
        let s = RailSection::builtin(&name).ok_or_else(|| TrackError::UnknownSection {
            name: name.clone(),
            allowed: BUILTIN_SECTIONS.join(", "),
        })?;
        let r = RailConfig {
            section: Some(s.name.clone()),
            young_pa: or(self.young_pa, 2.1e11),
            poisson: or(self.poisson, 0.3),
            density_kg_m3: or(self.density_kg_m3, 7850.0),
            loss_factor: or(self.loss_factor, 0.02),
            area_m2: or(self.area_m2, s.area_m2),
            i_vertical_m4: or(self.i_vertical_m4, s.i_vertical_m4),
            i_lateral_m4: or(self.i_lateral_m4, s.i_lateral_m4),
            shear_coefficient_vertical: or(
                self.shear_coefficient_vertical,
                s.shear_coefficient_vertical,
            ),
            shear_coefficient_lateral: or(
                self.shear_coefficient_lateral,
                s.shear_coefficient_lateral,
            ),
            torsion_constant_m4: or(self.torsion_constant_m4, s.torsion_constant_m4),
            warping_constant_m6: or(self.warping_constant_m6, s.warping_constant_m6),
            polar_moment_m4: or(self.polar_moment_m4, s.polar_moment_m4),
            shear_centre_below_head_m: or(
                self.shear_centre_below_head_m,
                s.shear_centre_below_head_m,
            ),
            centroid_below_head_m: or(self.centroid_below_head_m, s.centroid_below_head_m),
            foot_below_head_m: or(self.foot_below_head_m, s.foot_below_head_m),
        };
        for (k, v) in [
            ("rail.young_pa", r.young_pa),
            ("rail.density_kg_m3", r.density_kg_m3),
            ("rail.area_m2", r.area_m2),
            ("rail.i_vertical_m4", r.i_vertical_m4),
            ("rail.i_lateral_m4", r.i_lateral_m4),
            (
                "rail.shear_coefficient_vertical",
                r.shear_coefficient_vertical,
            ),
            (
                "rail.shear_coefficient_lateral",
                r.shear_coefficient_lateral,
            ),
            ("rail.torsion_constant_m4", r.torsion_constant_m4),
            ("rail.polar_moment_m4", r.polar_moment_m4),
            ("rail.foot_below_head_m", r.foot_below_head_m),
        ] {
            positive(k, val(v))?;
        }
        non_negative("rail.loss_factor", val(r.loss_factor))?;
        non_negative("rail.warping_constant_m6", val(r.warping_constant_m6))?;
        let nu = val(r.poisson);
        if !(nu > -1.0 && nu < 0.5) {
            return Err(out_of_range("rail.poisson", nu, "-1 < poisson < 0.5"));
        }
        let foot = val(r.foot_below_head_m);
        for (k, v) in [
            (
                "rail.shear_centre_below_head_m",
                r.shear_centre_below_head_m,
            ),
            ("rail.centroid_below_head_m", r.centroid_below_head_m),
        ] {
            let v = val(v);
            if !(v > 0.0 && v < foot) {
                return Err(out_of_range(
                    k,
                    v,
                    &format!("0 < depth < foot_below_head_m = {foot}"),
                ));
            }
        }
        Ok(r)
    }

    fn build(&self) -> (RailSection, RailMaterial) {
        // `self` is resolved: every field is Some.
        let name = self.section.clone().unwrap_or_default();
        let base = RailSection::builtin(&name);
        let mut s = RailSection {
            name: name.clone(),
            area_m2: val(self.area_m2),
            i_vertical_m4: val(self.i_vertical_m4),
            i_lateral_m4: val(self.i_lateral_m4),
            shear_coefficient_vertical: val(self.shear_coefficient_vertical),
            shear_coefficient_lateral: val(self.shear_coefficient_lateral),
            torsion_constant_m4: val(self.torsion_constant_m4),
            warping_constant_m6: val(self.warping_constant_m6),
            polar_moment_m4: val(self.polar_moment_m4),
            shear_centre_below_head_m: val(self.shear_centre_below_head_m),
            centroid_below_head_m: val(self.centroid_below_head_m),
            foot_below_head_m: val(self.foot_below_head_m),
            parts: None,
        };
        // The web model's parts describe the named section: keep them only when no number
        // that the lateral models use was overridden.
        if let Some(b) = base {
            // Equal up to the round-off of a decimal round trip (1e-12 relative).
            let same = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs();
            let lateral_numbers_unchanged = same(s.area_m2, b.area_m2)
                && same(s.i_lateral_m4, b.i_lateral_m4)
                && same(s.shear_coefficient_lateral, b.shear_coefficient_lateral)
                && same(s.torsion_constant_m4, b.torsion_constant_m4)
                && same(s.warping_constant_m6, b.warping_constant_m6)
                && same(s.polar_moment_m4, b.polar_moment_m4)
                && same(s.shear_centre_below_head_m, b.shear_centre_below_head_m)
                && same(s.centroid_below_head_m, b.centroid_below_head_m)
                && same(s.foot_below_head_m, b.foot_below_head_m);
            if lateral_numbers_unchanged {
                s.parts = b.parts;
            }
        }
        let m = RailMaterial {
            young_pa: val(self.young_pa),
            poisson: val(self.poisson),
            density_kg_m3: val(self.density_kg_m3),
            loss_factor: val(self.loss_factor),
        };
        (s, m)
    }
}

impl TrackConfig {
    /// Every key filled in (defaults and the named section's numbers) and validated: what
    /// the model will use, for the CLI to show.
    pub fn resolved(&self) -> Result<TrackConfig, TrackError> {
        match self {
            TrackConfig::Rigid => Ok(TrackConfig::Rigid),
            TrackConfig::Continuous(c) => {
                let r = ContinuousConfig {
                    rail: c.rail.resolved()?,
                    sleeper_spacing_m: or(c.sleeper_spacing_m, 0.6),
                    pad: PadConfig {
                        vertical_stiffness_n_per_m: or(c.pad.vertical_stiffness_n_per_m, 3.5e8),
                        lateral_stiffness_n_per_m: or(c.pad.lateral_stiffness_n_per_m, 5.0e7),
                        longitudinal_stiffness_n_per_m: or(
                            c.pad.longitudinal_stiffness_n_per_m,
                            4.0e7,
                        ),
                        rotational_stiffness_nm_per_rad: or(
                            c.pad.rotational_stiffness_nm_per_rad,
                            6.0e4,
                        ),
                        loss_factor: or(c.pad.loss_factor, 0.25),
                    },
                    sleeper: SleeperConfig {
                        mass_kg: or(c.sleeper.mass_kg, 150.0),
                    },
                    ballast: BallastConfig {
                        vertical_stiffness_n_per_m: or(c.ballast.vertical_stiffness_n_per_m, 5.0e7),
                        lateral_stiffness_n_per_m: or(c.ballast.lateral_stiffness_n_per_m, 3.5e7),
                        longitudinal_stiffness_n_per_m: or(
                            c.ballast.longitudinal_stiffness_n_per_m,
                            3.0e7,
                        ),
                        loss_factor: or(c.ballast.loss_factor, 1.0),
                    },
                };
                for (k, v) in [
                    ("sleeper_spacing_m", r.sleeper_spacing_m),
                    (
                        "pad.vertical_stiffness_n_per_m",
                        r.pad.vertical_stiffness_n_per_m,
                    ),
                    (
                        "pad.lateral_stiffness_n_per_m",
                        r.pad.lateral_stiffness_n_per_m,
                    ),
                    (
                        "pad.longitudinal_stiffness_n_per_m",
                        r.pad.longitudinal_stiffness_n_per_m,
                    ),
                    (
                        "pad.rotational_stiffness_nm_per_rad",
                        r.pad.rotational_stiffness_nm_per_rad,
                    ),
                    ("sleeper.mass_kg", r.sleeper.mass_kg),
                    (
                        "ballast.vertical_stiffness_n_per_m",
                        r.ballast.vertical_stiffness_n_per_m,
                    ),
                    (
                        "ballast.lateral_stiffness_n_per_m",
                        r.ballast.lateral_stiffness_n_per_m,
                    ),
                    (
                        "ballast.longitudinal_stiffness_n_per_m",
                        r.ballast.longitudinal_stiffness_n_per_m,
                    ),
                ] {
                    positive(k, val(v))?;
                }
                non_negative("pad.loss_factor", val(r.pad.loss_factor))?;
                non_negative("ballast.loss_factor", val(r.ballast.loss_factor))?;
                Ok(TrackConfig::Continuous(r))
            }
            TrackConfig::Embedded(e) => {
                let r = EmbeddedConfig {
                    rail: e.rail.resolved()?,
                    layer: LayerConfig {
                        vertical_stiffness_n_per_m2: or(e.layer.vertical_stiffness_n_per_m2, 5.0e7),
                        lateral_stiffness_n_per_m2: or(e.layer.lateral_stiffness_n_per_m2, 5.0e7),
                        longitudinal_stiffness_n_per_m2: or(
                            e.layer.longitudinal_stiffness_n_per_m2,
                            3.0e7,
                        ),
                        rotational_stiffness_nm_per_rad_m: or(
                            e.layer.rotational_stiffness_nm_per_rad_m,
                            5.0e4,
                        ),
                        loss_factor: or(e.layer.loss_factor, 0.3),
                    },
                };
                for (k, v) in [
                    (
                        "layer.vertical_stiffness_n_per_m2",
                        r.layer.vertical_stiffness_n_per_m2,
                    ),
                    (
                        "layer.lateral_stiffness_n_per_m2",
                        r.layer.lateral_stiffness_n_per_m2,
                    ),
                    (
                        "layer.longitudinal_stiffness_n_per_m2",
                        r.layer.longitudinal_stiffness_n_per_m2,
                    ),
                    (
                        "layer.rotational_stiffness_nm_per_rad_m",
                        r.layer.rotational_stiffness_nm_per_rad_m,
                    ),
                ] {
                    positive(k, val(v))?;
                }
                non_negative("layer.loss_factor", val(r.layer.loss_factor))?;
                Ok(TrackConfig::Embedded(r))
            }
        }
    }

    /// The track model (resolves and validates first).
    pub fn build(&self) -> Result<Track, TrackError> {
        match self.resolved()? {
            TrackConfig::Rigid => Ok(Track::Rigid),
            TrackConfig::Continuous(c) => {
                let (section, material) = c.rail.build();
                let support = Support::DoubleLayer(DoubleLayer {
                    sleeper_spacing_m: val(c.sleeper_spacing_m),
                    pad: Pad {
                        vertical_n_per_m: val(c.pad.vertical_stiffness_n_per_m),
                        lateral_n_per_m: val(c.pad.lateral_stiffness_n_per_m),
                        longitudinal_n_per_m: val(c.pad.longitudinal_stiffness_n_per_m),
                        rotational_nm_per_rad: val(c.pad.rotational_stiffness_nm_per_rad),
                        loss_factor: val(c.pad.loss_factor),
                    },
                    sleeper_mass_kg: val(c.sleeper.mass_kg),
                    ballast: Ballast {
                        vertical_n_per_m: val(c.ballast.vertical_stiffness_n_per_m),
                        lateral_n_per_m: val(c.ballast.lateral_stiffness_n_per_m),
                        longitudinal_n_per_m: val(c.ballast.longitudinal_stiffness_n_per_m),
                        loss_factor: val(c.ballast.loss_factor),
                    },
                });
                Ok(Track::Supported(SupportedRail {
                    section,
                    material,
                    support,
                }))
            }
            TrackConfig::Embedded(e) => {
                let (section, material) = e.rail.build();
                let support = Support::Embedded(EmbeddedLayer {
                    vertical_n_per_m2: val(e.layer.vertical_stiffness_n_per_m2),
                    lateral_n_per_m2: val(e.layer.lateral_stiffness_n_per_m2),
                    longitudinal_n_per_m2: val(e.layer.longitudinal_stiffness_n_per_m2),
                    rotational_nm_per_rad_m: val(e.layer.rotational_stiffness_nm_per_rad_m),
                    loss_factor: val(e.layer.loss_factor),
                });
                Ok(Track::Supported(SupportedRail {
                    section,
                    material,
                    support,
                }))
            }
        }
    }
}
