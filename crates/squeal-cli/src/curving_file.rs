//! The input of `squeal curving` (`squeal-curving/1`): the profiles and track (the keys of
//! `squeal-contact-setup/1`, [`ProfileTrack`]), the curve, the vehicle (a two-axle bogie),
//! the operating point, the uncertainty box and the scenario template. Read once, every
//! number range-checked with its JSON path, converted to the `curving` crate's SI inputs.

use crate::profile_track::{ProfileTrack, check, mm, parse_flat};
use anyhow::{Result, bail};
use curving::{Bogie, Curve, CurvingParams, NormalContact, WheelsetKind};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The input schema name.
pub const CURVE_SCHEMA: &str = "squeal-curving/1";

/// Allowed gauge widening in a curve, mm (added to the gauge).
pub const GAUGE_WIDENING_MM: [f64; 2] = [0.0, 50.0];
/// The cant base (lateral distance of the rails' running points) by default: the gauge plus
/// this, mm (1500 mm for standard gauge, the reference of EN 13848-1 for cant).
pub const CANT_BASE_OVER_GAUGE_MM: f64 = 65.0;
/// The built-in wheel model's nominal contact point 0 lies this far from its flange back
/// along the axle, mm (`fixtures/curve18m/wheel-README.md`).
pub const BUILT_IN_POINT0_FROM_FLANGE_BACK_MM: f64 = 42.0;

/// A `squeal-curving/1` file (file units: mm, kN, MN/m, kN m/rad, m/s).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
pub struct CurveFile {
    /// `squeal-curving/1`.
    pub schema: String,
    /// A name for the curve and vehicle (optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Profiles and track (the `squeal-contact-setup/1` keys).
    #[serde(flatten)]
    pub profiles: ProfileTrack,
    /// The curve.
    pub curve: CurveSpec,
    /// The bogie.
    pub vehicle: VehicleSpec,
    /// Nominal speed, m/s.
    pub speed_m_s: f64,
    /// Nominal friction coefficient of the equilibrium (constant in every contact).
    pub friction_coefficient: f64,
    /// Ranges of the uncertain inputs (each optional).
    #[serde(default)]
    pub uncertainty: UncertaintySpec,
    /// How the scenarios are written.
    #[serde(default)]
    pub scenario: ScenarioSpec,
    /// The normal contact model (default `kik-piotrowski`; docs/curving.md, "Normal
    /// contact"). Echoed in `curving.json`'s `input` with the default filled in.
    #[serde(default)]
    pub normal_contact: NormalContactSpec,
}

/// `normal_contact`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum NormalContactSpec {
    /// Hertz at each contact of the contact search (an option; on the paper's 18 m curve it
    /// converges at fewer design points: docs/curving.md, Limitations).
    Hertz,
    /// Kik and Piotrowski's non-Hertzian method (eps = 0.55) over each overlap region:
    /// smooth through conformal contact (a flange root on a gauge-corner fillet). The
    /// default: the method made for non-Hertzian wheel/rail contact.
    #[default]
    KikPiotrowski,
}

/// `curve`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// Radius, m: positive for a curve to the right, negative to the left.
    pub radius_m: f64,
    /// Cant (rise of the outer rail), mm (default 0).
    #[serde(default)]
    pub cant_mm: f64,
    /// Lateral distance of the two rails' running points the cant is measured over, mm
    /// (default: the widened gauge + 65 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cant_base_mm: Option<f64>,
    /// Gauge widening, mm, added to `gauge_mm` (default 0).
    #[serde(default)]
    pub gauge_widening_mm: f64,
    /// Groove (flangeway) width of a built-in grooved rail, mm (default: the rail's own,
    /// 36 for 60R2, 42 for 59R2). Refused for a rail profile file (its groove is drawn).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flangeway_width_mm: Option<f64>,
}

/// `vehicle.wheelsets`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum WheelsetsSpec {
    /// Solid axles.
    Solid,
    /// Independently rotating wheels.
    Independent,
}

/// `vehicle`: a two-axle bogie with a rigid frame.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// `solid` or `independent`.
    pub wheelsets: WheelsetsSpec,
    /// Axle spacing, m.
    pub axle_spacing_m: f64,
    /// Axle load, kN.
    pub axle_load_kn: f64,
    /// Primary lateral stiffness per wheelset, MN/m.
    pub primary_lateral_stiffness_mn_per_m: f64,
    /// Primary yaw stiffness per wheelset, kN m/rad.
    pub primary_yaw_stiffness_knm_per_rad: f64,
    /// Height of the lateral load's line of action above the axles, m (0: no load transfer).
    #[serde(default)]
    pub cg_height_m: f64,
}

/// `uncertainty`: `[min, max]` of each uncertain input; the nominal value must lie inside.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct UncertaintySpec {
    /// Speed, m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_m_s: Option<[f64; 2]>,
    /// Friction coefficient of the equilibrium.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_coefficient: Option<[f64; 2]>,
    /// Axle load, kN.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axle_load_kn: Option<[f64; 2]>,
    /// Track irregularity: lateral offset of the rails under the leading axle (those under
    /// the trailing axle on the nominal line), mm, to the right; nominal 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_offset_mm: Option<[f64; 2]>,
}

/// `scenario`: the templates and the name of the written scenarios.
#[derive(Debug, Clone, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// A `squeal-scenario/1` file for the inner wheel (relative to CURVE.json); default the
    /// built-in 18 m curve scenario of that wheel's side.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_template: Option<String>,
    /// The same for the outer wheel.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_template: Option<String>,
    /// The scenarios' names begin with this (default: the curve file's `name`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The y on the wheel profile (its coordinates, mm) of the templates' wheel model point
    /// 0; default, with built-in templates only: 42 mm from the flange back towards the
    /// field side, the built-in wheel's point 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point0_y_wheel_mm: Option<f64>,
}

/// One uncertain input of the design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Factor {
    /// `speed_m_s`.
    Speed,
    /// `friction_coefficient`.
    Friction,
    /// `vehicle.axle_load_kn`.
    AxleLoad,
    /// The leading axle's rail offset.
    LateralOffset,
}

/// The operating inputs of one design point (file units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct PointInputs {
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Friction coefficient.
    pub friction_coefficient: f64,
    /// Axle load, kN.
    pub axle_load_kn: f64,
    /// Lateral offset of the rails under the leading axle, mm.
    pub lateral_offset_mm: f64,
}

impl PointInputs {
    /// The value of factor `f`.
    pub fn value(&self, f: Factor) -> f64 {
        match f {
            Factor::Speed => self.speed_m_s,
            Factor::Friction => self.friction_coefficient,
            Factor::AxleLoad => self.axle_load_kn,
            Factor::LateralOffset => self.lateral_offset_mm,
        }
    }

    fn set(&mut self, f: Factor, v: f64) {
        match f {
            Factor::Speed => self.speed_m_s = v,
            Factor::Friction => self.friction_coefficient = v,
            Factor::AxleLoad => self.axle_load_kn = v,
            Factor::LateralOffset => self.lateral_offset_mm = v,
        }
    }
}

impl CurveFile {
    /// The top-level keys besides the [`ProfileTrack`] ones.
    pub const KEYS: [&str; 9] = [
        "schema",
        "name",
        "curve",
        "vehicle",
        "speed_m_s",
        "friction_coefficient",
        "uncertainty",
        "scenario",
        "normal_contact",
    ];

    /// Reads and range-checks a curve file's text (unknown keys are errors, with their path).
    pub fn from_json(text: &str) -> Result<Self> {
        let file: CurveFile = parse_flat(text, &Self::KEYS)?;
        file.check()?;
        Ok(file)
    }

    fn check(&self) -> Result<()> {
        if self.schema != CURVE_SCHEMA {
            bail!("schema: '{}' is not '{CURVE_SCHEMA}'", self.schema);
        }
        self.profiles.check()?;
        let c = &self.curve;
        if !(c.radius_m.is_finite() && c.radius_m.abs() >= curving::MIN_RADIUS_M) {
            bail!(
                "curve.radius_m: {} is outside the allowed range |R| >= {} m (positive: curve \
                 to the right, negative: to the left)",
                c.radius_m,
                curving::MIN_RADIUS_M
            );
        }
        let [lo, hi] = mm(curving::CANT_M);
        check("curve.cant_mm", c.cant_mm, lo, hi, "mm")?;
        if let Some(b) = c.cant_base_mm {
            let [lo, hi] = mm(curving::CANT_BASE_M);
            check("curve.cant_base_mm", b, lo, hi, "mm")?;
        }
        let [lo, hi] = GAUGE_WIDENING_MM;
        check("curve.gauge_widening_mm", c.gauge_widening_mm, lo, hi, "mm")?;
        let [lo, hi] = mm(profile_contact::GAUGE_M);
        check(
            "curve.gauge_widening_mm",
            c.gauge_widening_mm,
            lo - self.profiles.gauge_mm,
            hi - self.profiles.gauge_mm,
            "mm (the widened gauge within the allowed gauge)",
        )?;
        if let Some(w) = c.flangeway_width_mm {
            if track_mobility::groove_width_mm(&self.profiles.rail_profile).is_none() {
                bail!(
                    "curve.flangeway_width_mm: applies to a built-in grooved rail ({}) only; the \
                     rail profile '{}' carries its own groove (omit the key)",
                    profile_contact::BUILTIN_RAILS.join(", "),
                    self.profiles.rail_profile
                );
            }
            let [lo, hi] = profile_contact::GROOVE_WIDTH_MM;
            check("curve.flangeway_width_mm", w, lo, hi, "mm")?;
        }
        let v = &self.vehicle;
        let [lo, hi] = curving::AXLE_SPACING_M;
        check("vehicle.axle_spacing_m", v.axle_spacing_m, lo, hi, "m")?;
        let kn = |r: [f64; 2]| [r[0] * 1e-3, r[1] * 1e-3];
        let [lo, hi] = kn(curving::AXLE_LOAD_N);
        check("vehicle.axle_load_kn", v.axle_load_kn, lo, hi, "kN")?;
        let [lo, hi] = curving::LATERAL_STIFFNESS_N_PER_M;
        check(
            "vehicle.primary_lateral_stiffness_mn_per_m",
            v.primary_lateral_stiffness_mn_per_m,
            lo * 1e-6,
            hi * 1e-6,
            "MN/m",
        )?;
        let [lo, hi] = kn(curving::YAW_STIFFNESS_NM_PER_RAD);
        check(
            "vehicle.primary_yaw_stiffness_knm_per_rad",
            v.primary_yaw_stiffness_knm_per_rad,
            lo,
            hi,
            "kN m/rad",
        )?;
        let [lo, hi] = curving::CG_HEIGHT_M;
        check("vehicle.cg_height_m", v.cg_height_m, lo, hi, "m")?;
        let [lo, hi] = curving::SPEED_M_S;
        check("speed_m_s", self.speed_m_s, lo, hi, "m/s")?;
        let [lo, hi] = curving::FRICTION;
        check(
            "friction_coefficient",
            self.friction_coefficient,
            lo,
            hi,
            "",
        )?;
        let nominal = self.nominal();
        for (f, range) in self.factors() {
            let (key, [lo, hi], unit) = factor_limits(f);
            let field = format!("uncertainty.{key}");
            check(&format!("{field}[0]"), range[0], lo, hi, unit)?;
            check(&format!("{field}[1]"), range[1], range[0], hi, unit)?;
            let at = PointInputs::value(&nominal, f);
            if !(range[0]..=range[1]).contains(&at) {
                bail!(
                    "{field}: [{}, {}] does not hold the nominal value {at} {unit}",
                    range[0],
                    range[1]
                );
            }
        }
        if let Some(y) = self.scenario.point0_y_wheel_mm {
            check("scenario.point0_y_wheel_mm", y, -200.0, 200.0, "mm")?;
        } else if self.scenario.inner_template.is_some() || self.scenario.outer_template.is_some() {
            bail!(
                "scenario.point0_y_wheel_mm: needed with a scenario template (where on the \
                 wheel profile the template's wheel model has its point 0, mm)"
            );
        }
        Ok(())
    }

    /// The nominal operating inputs.
    pub fn nominal(&self) -> PointInputs {
        PointInputs {
            speed_m_s: self.speed_m_s,
            friction_coefficient: self.friction_coefficient,
            axle_load_kn: self.vehicle.axle_load_kn,
            lateral_offset_mm: 0.0,
        }
    }

    /// The uncertain inputs given, in a fixed order, with their ranges.
    pub fn factors(&self) -> Vec<(Factor, [f64; 2])> {
        let u = &self.uncertainty;
        [
            (Factor::Speed, u.speed_m_s),
            (Factor::Friction, u.friction_coefficient),
            (Factor::AxleLoad, u.axle_load_kn),
            (Factor::LateralOffset, u.lateral_offset_mm),
        ]
        .into_iter()
        .filter_map(|(f, r)| r.map(|r| (f, r)))
        .collect()
    }

    /// The design: the nominal point first, then every corner of the uncertainty box
    /// (corner k takes factor j at its maximum when bit j of k is set, its minimum
    /// otherwise). With no uncertainty, the nominal point alone.
    pub fn design(&self) -> Vec<PointInputs> {
        let nominal = self.nominal();
        let factors = self.factors();
        let mut points = vec![nominal];
        if factors.is_empty() {
            return points;
        }
        for k in 0..1usize << factors.len() {
            let mut p = nominal;
            for (j, (f, r)) in factors.iter().enumerate() {
                p.set(*f, r[(k >> j) & 1]);
            }
            points.push(p);
        }
        points
    }

    /// The bogie at `axle_load_kn`.
    pub fn bogie(&self, axle_load_kn: f64) -> Bogie {
        let v = &self.vehicle;
        Bogie {
            wheelsets: match v.wheelsets {
                WheelsetsSpec::Solid => WheelsetKind::SolidAxle,
                WheelsetsSpec::Independent => WheelsetKind::IndependentWheels,
            },
            axle_spacing_m: v.axle_spacing_m,
            axle_load_n: axle_load_kn * 1e3,
            primary_lateral_stiffness_n_per_m: v.primary_lateral_stiffness_mn_per_m * 1e6,
            primary_yaw_stiffness_nm_per_rad: v.primary_yaw_stiffness_knm_per_rad * 1e3,
            cg_height_m: v.cg_height_m,
        }
    }

    /// The solver's settings: the defaults with the file's normal contact model.
    pub fn params(&self) -> CurvingParams {
        CurvingParams {
            normal_contact: match self.normal_contact {
                NormalContactSpec::Hertz => NormalContact::Hertz,
                NormalContactSpec::KikPiotrowski => NormalContact::KIK_PIOTROWSKI,
            },
            ..CurvingParams::default()
        }
    }

    /// The curve in SI.
    pub fn curve(&self) -> Curve {
        let c = &self.curve;
        let gauge = self.profiles.gauge_mm + c.gauge_widening_mm;
        Curve {
            radius_m: c.radius_m,
            cant_m: c.cant_mm * 1e-3,
            cant_base_m: c.cant_base_mm.unwrap_or(gauge + CANT_BASE_OVER_GAUGE_MM) * 1e-3,
        }
    }
}

/// A factor's key under `uncertainty`, its allowed range (file units) and unit.
fn factor_limits(f: Factor) -> (&'static str, [f64; 2], &'static str) {
    match f {
        Factor::Speed => ("speed_m_s", curving::SPEED_M_S, "m/s"),
        Factor::Friction => ("friction_coefficient", curving::FRICTION, ""),
        Factor::AxleLoad => {
            let [lo, hi] = curving::AXLE_LOAD_N;
            ("axle_load_kn", [lo * 1e-3, hi * 1e-3], "kN")
        }
        Factor::LateralOffset => ("lateral_offset_mm", mm(curving::RAIL_OFFSET_M), "mm"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The example of docs/examples (the paper's tram and track on a 50 m curve).
    const EXAMPLE: &str = include_str!("../../../docs/examples/tram-50m.curve.json");

    #[test]
    fn the_example_reads_and_its_design_has_the_nominal_and_every_corner() {
        let f = CurveFile::from_json(EXAMPLE).unwrap();
        let design = f.design();
        assert_eq!(design.len(), 1 + (1 << f.factors().len()));
        assert_eq!(design[0], f.nominal());
        // Every corner differs from every other one.
        for (i, a) in design.iter().enumerate().skip(1) {
            for b in &design[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }

    #[test]
    fn the_normal_contact_is_kik_piotrowski_unless_hertz_is_asked_for() {
        let f = CurveFile::from_json(EXAMPLE).unwrap();
        assert!(!EXAMPLE.contains("normal_contact"));
        assert_eq!(f.normal_contact, NormalContactSpec::KikPiotrowski);
        assert_eq!(f.params().normal_contact, NormalContact::KIK_PIOTROWSKI);
        let text = EXAMPLE.replacen(
            "\"speed_m_s\": 2.75,",
            "\"speed_m_s\": 2.75, \"normal_contact\": \"hertz\",",
            1,
        );
        let f = CurveFile::from_json(&text).unwrap();
        assert_eq!(f.params().normal_contact, NormalContact::Hertz);
    }

    #[test]
    fn bad_fields_are_named_with_their_range() {
        let bad = |from: &str, to: &str| {
            let text = EXAMPLE.replacen(from, to, 1);
            assert_ne!(text, EXAMPLE, "{from} not in the example");
            CurveFile::from_json(&text).unwrap_err().to_string()
        };
        let e = bad("\"axle_spacing_m\": 1.8", "\"axle_spacing_m\": 18");
        assert!(
            e.starts_with("vehicle.axle_spacing_m: 18 is outside the allowed range"),
            "{e}"
        );
        let e = bad("\"radius_m\": -50", "\"radius_m\": -2");
        assert!(e.starts_with("curve.radius_m: -2 is outside"), "{e}");
        let e = bad("\"speed_m_s\": [1.9, 3.6]", "\"speed_m_s\": [3.0, 3.6]");
        assert!(
            e.starts_with("uncertainty.speed_m_s: [3, 3.6] does not hold the nominal"),
            "{e}"
        );
        let e = bad("\"cant_mm\"", "\"cant\"");
        assert!(e.contains("unknown field `cant`"), "{e}");
        let e = bad("\"gauge_mm\"", "\"gage_mm\"");
        assert!(e.starts_with("gage_mm: unknown field `gage_mm`"), "{e}");
        let e = bad("\"flangeway_width_mm\": 36", "\"flangeway_width_mm\": 60");
        assert!(
            e.starts_with("curve.flangeway_width_mm: 60 is outside"),
            "{e}"
        );
    }
}
