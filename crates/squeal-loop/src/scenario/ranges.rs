//! The physical range of every numeric leaf of the scenario and creep formats, in the file's
//! units, with the reason for each bound: the one table that both the checks and
//! `squeal schema` read (docs/input-ranges.md lists it for people).
//!
//! A bound is where the model's assumptions end or where no railway (or test rig) goes, not
//! where the numbers overflow: a creepage of 10 or a speed of 1e308 m/s is a typing error, and
//! saying so is more useful than a NaN three models later.

use super::param::Range;
use schemars::Schema;
use serde_json::{Map, Value, json};

/// Rolling speed V0: [0.1, 160] m/s. 574.8 km/h = 159.7 m/s is the rail speed record (TGV,
/// 3 April 2007); below 0.1 m/s (0.36 km/h) the linearised law K = (1/V0) ∂F/∂γ grows
/// without bound (the steady rolling the creep theory assumes has stopped).
pub const SPEED_M_S: Range = Range::between(0.1, true, 160.0, true, "m/s");
/// Longitudinal and lateral creepage: [-1, 1]. |ξ| = 1 is a locked wheel sliding at the
/// rolling speed; beyond it the contact is not rolling (Kalker 1990, sect. 1.2: creepage is
/// the slip velocity over the rolling speed).
pub const CREEPAGE: Range = Range::between(-1.0, true, 1.0, true, "");
/// Spin creepage: [-20, 20] 1/m, the spin sin θ / r of a contact at θ = 90° on the smallest
/// rolling radius allowed (0.05 m).
pub const SPIN_PER_M: Range = Range::between(-20.0, true, 20.0, true, "1/m");
/// Wheel rolling radius: [0.05, 2] m, from scaled roller rigs (wheels of ~0.1 m diameter)
/// to the largest driving wheels built (2.3 m diameter).
pub const ROLLING_RADIUS_M: Range = Range::between(0.05, true, 2.0, true, "m");
/// Magnitude of a profile or rail radius (the sign says convex or concave): [0.001, 1000] m.
/// Below 1 mm the contact patch is no longer small against the radius (Hertz's half-space
/// assumption, Johnson 1985 sect. 4.1); beyond 1 km the surface is flat (give null).
pub const RADIUS_MAGNITUDE_M: Range = Range::between(0.001, true, 1000.0, true, "m");
/// Given semi-axes of the contact ellipse: [0.05, 50] mm. Wheel/rail patches are a few mm
/// (Johnson 1985, sect. 4.2 example); 50 mm exceeds a rail head's half width.
pub const SEMI_AXIS_MM: Range = Range::between(0.05, true, 50.0, true, "mm");
/// Normal load of a scenario contact: [0, 500] kN. A 40 t heavy-haul axle puts 196 kN on a
/// wheel; 500 kN leaves room for dynamic peaks. 0 kN is allowed: the contact drops out.
pub const NORMAL_FORCE_KN: Range = Range::between(0.0, true, 500.0, true, "kN");
/// Normal load of `squeal creep`: (0, 5e5] N, the same bound in N (a Hertz contact needs load).
pub const NORMAL_FORCE_N: Range = Range::between(0.0, false, 5e5, true, "N");
/// Contact angle: [-89.9, 89.9] deg. At 90° the wheel has no rolling-direction curvature
/// (cos θ / r, Meusnier's theorem).
pub const ANGLE_DEG: Range = Range::between(-89.9, true, 89.9, true, "deg");
/// Contact position relative to point 0: [-999, 999] mm, within a wheel's size.
pub const POSITION_MM: Range = Range::between(-999.0, true, 999.0, true, "mm");
/// Friction coefficient μ or μ_s: (0, 1]. Clean dry steel on steel in air reaches about 0.8
/// (Bowden & Tabor 1950, ch. 5; rail/wheel 0.5-0.7 in Arias-Cuevas' review, Wear 2010).
pub const MU: Range = Range::between(0.0, false, 1.0, true, "");
/// λ of the falling law: [0, 1), so that the kinetic coefficient μ_s (1 − λ) stays positive.
pub const LAMBDA: Range = Range::between(0.0, true, 1.0, false, "");
/// κ of the falling law: (0, 1], a characteristic creepage (within the creepage range).
pub const KAPPA: Range = Range::between(0.0, false, 1.0, true, "");
/// Young's modulus: [1e9, 1.2e12] Pa, from stiff polymers of scaled rigs (~3 GPa for PMMA)
/// to diamond (1.2 TPa, the stiffest material).
pub const YOUNG_PA: Range = Range::between(1e9, true, 1.2e12, true, "Pa");
/// Poisson's ratio: [0, 0.5), the range of isotropic solids with a positive bulk modulus
/// that Kalker's tables cover (negative ratios are not tabulated).
pub const POISSON: Range = Range::between(0.0, true, 0.5, false, "");
/// Density: [100, 23000] kg/m3, foams to osmium (22.6 t/m3, the densest element).
pub const DENSITY_KG_M3: Range = Range::between(100.0, true, 23_000.0, true, "kg/m3");
/// Frequencies of the analysis and damping edits: [1, 20000] Hz, the audible range with a
/// margin below (the frequency grids and the rail table grow with the decades covered).
pub const FREQUENCY_HZ: Range = Range::between(1.0, true, 20_000.0, true, "Hz");
/// Factor on a mode's damping ratio: (0, 1000]; 1000 turns the lightest wheel damping
/// (1e-4) into 0.1, beyond any damper.
pub const DAMPING_FACTOR: Range = Range::between(0.0, false, 1000.0, true, "");
/// Monte-Carlo cases: [1, 1e7] (4000 cases take a few minutes; 1e7 is a day's run).
pub const CASES: Range = Range::between(1.0, true, 1e7, true, "(whole number)");

/// The range of the track key `key` (its path inside `track`, e.g. `pad.loss_factor`): the
/// bounds the track model itself checks (track-mobility's `TrackConfig::resolved`), so that a
/// number it took before is still taken and a distribution's support is held to the same
/// bounds: Poisson's ratio in (-1, 0.5) (a positive bulk and shear modulus), loss factors and
/// the warping constant (zero for a section that does not warp) non-negative, every other
/// key positive. The depths of the shear centre and the centroid are also checked against
/// the rail height when a case's track is built.
pub fn track_leaf(key: &str) -> Range {
    const UNITS: &[(&str, &str)] = &[
        ("_n_per_m2", "N/m2"),
        ("_n_per_m", "N/m"),
        ("_nm_per_rad_m", "N m/(rad m)"),
        ("_nm_per_rad", "N m/rad"),
        ("_kg_m3", "kg/m3"),
        ("_kg", "kg"),
        ("_pa", "Pa"),
        ("_m6", "m6"),
        ("_m4", "m4"),
        ("_m2", "m2"),
        ("_m", "m"),
    ];
    let unit = UNITS
        .iter()
        .find(|(suffix, _)| key.ends_with(suffix))
        .map_or("", |u| u.1);
    if key.ends_with("poisson") {
        TRACK_POISSON
    } else if key.ends_with("loss_factor") || key.ends_with("warping_constant_m6") {
        Range::non_negative(unit)
    } else {
        Range::positive(unit)
    }
}

/// Poisson's ratio of the rail steel: (-1, 0.5) ([`track_leaf`]).
pub const TRACK_POISSON: Range = Range::between(-1.0, false, 0.5, false, "");
/// A track key that may be zero ([`track_leaf`]): loss factors, the warping constant.
const TRACK_NON_NEGATIVE: Range = Range::non_negative("");
/// Every other track key ([`track_leaf`]).
const TRACK_POSITIVE: Range = Range::positive("");

/// Where each range shows in the schema: (definition, property, range, note). An empty
/// definition is the schema's root. Properties are found in the definition's variants too.
const IN_SCHEMA: &[(&str, &str, &Range, &str)] = &[
    ("", "speed_m_s", &SPEED_M_S, ""),
    ("", "cases", &CASES, ""),
    ("", "normal_force_n", &NORMAL_FORCE_N, ""),
    ("", "angle_deg", &ANGLE_DEG, ""),
    ("CreepageSpec", "x", &CREEPAGE, ""),
    ("CreepageSpec", "y", &CREEPAGE, ""),
    ("CreepageSpec", "spin_per_m", &SPIN_PER_M, ""),
    (
        "GeometrySpec",
        "wheel_rolling_radius_m",
        &ROLLING_RADIUS_M,
        "",
    ),
    (
        "GeometrySpec",
        "wheel_transverse_radius_m",
        &RADIUS_MAGNITUDE_M,
        "magnitude; negative = concave",
    ),
    (
        "GeometrySpec",
        "rail_transverse_radius_m",
        &RADIUS_MAGNITUDE_M,
        "magnitude; negative = concave",
    ),
    (
        "GeometrySpec",
        "rail_rolling_radius_m",
        &RADIUS_MAGNITUDE_M,
        "magnitude; negative = concave",
    ),
    ("GeometrySpec", "semi_axes_mm", &SEMI_AXIS_MM, "each"),
    ("ContactSpec", "angle_deg", &ANGLE_DEG, ""),
    ("ContactSpec", "normal_force_kn", &NORMAL_FORCE_KN, ""),
    ("ContactSpec", "position_mm", &POSITION_MM, "each"),
    ("FrictionSpec", "mu_static", &MU, ""),
    ("FrictionSpec", "mu", &MU, ""),
    ("FrictionSpec", "lambda", &LAMBDA, ""),
    ("FrictionSpec", "kappa", &KAPPA, ""),
    ("MaterialSpec", "young_pa", &YOUNG_PA, ""),
    ("MaterialSpec", "poisson", &POISSON, ""),
    ("MaterialSpec", "density_kg_m3", &DENSITY_KG_M3, ""),
    ("FrequencyRange", "min", &FREQUENCY_HZ, "below max"),
    ("FrequencyRange", "max", &FREQUENCY_HZ, "above min"),
    ("DampingMultiplier", "mode_hz", &FREQUENCY_HZ, ""),
    ("DampingMultiplier", "factor", &DAMPING_FACTOR, ""),
    ("RailConfig", "poisson", &TRACK_POISSON, ""),
    ("RailConfig", "young_pa", &TRACK_POSITIVE, ""),
    ("RailConfig", "density_kg_m3", &TRACK_POSITIVE, ""),
    ("RailConfig", "area_m2", &TRACK_POSITIVE, ""),
    ("RailConfig", "i_vertical_m4", &TRACK_POSITIVE, ""),
    ("RailConfig", "i_lateral_m4", &TRACK_POSITIVE, ""),
    (
        "RailConfig",
        "shear_coefficient_vertical",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "RailConfig",
        "shear_coefficient_lateral",
        &TRACK_POSITIVE,
        "",
    ),
    ("RailConfig", "torsion_constant_m4", &TRACK_POSITIVE, ""),
    ("RailConfig", "polar_moment_m4", &TRACK_POSITIVE, ""),
    (
        "RailConfig",
        "shear_centre_below_head_m",
        &TRACK_POSITIVE,
        "",
    ),
    ("RailConfig", "centroid_below_head_m", &TRACK_POSITIVE, ""),
    ("RailConfig", "foot_below_head_m", &TRACK_POSITIVE, ""),
    ("RailConfig", "loss_factor", &TRACK_NON_NEGATIVE, ""),
    ("RailConfig", "warping_constant_m6", &TRACK_NON_NEGATIVE, ""),
    ("ContinuousConfig", "sleeper_spacing_m", &TRACK_POSITIVE, ""),
    (
        "PadConfig",
        "vertical_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "PadConfig",
        "lateral_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "PadConfig",
        "longitudinal_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "PadConfig",
        "rotational_stiffness_nm_per_rad",
        &TRACK_POSITIVE,
        "",
    ),
    ("SleeperConfig", "mass_kg", &TRACK_POSITIVE, ""),
    (
        "BallastConfig",
        "vertical_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "BallastConfig",
        "lateral_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "BallastConfig",
        "longitudinal_stiffness_n_per_m",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "LayerConfig",
        "vertical_stiffness_n_per_m2",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "LayerConfig",
        "lateral_stiffness_n_per_m2",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "LayerConfig",
        "longitudinal_stiffness_n_per_m2",
        &TRACK_POSITIVE,
        "",
    ),
    (
        "LayerConfig",
        "rotational_stiffness_nm_per_rad_m",
        &TRACK_POSITIVE,
        "",
    ),
    ("PadConfig", "loss_factor", &TRACK_NON_NEGATIVE, ""),
    ("BallastConfig", "loss_factor", &TRACK_NON_NEGATIVE, ""),
    ("LayerConfig", "loss_factor", &TRACK_NON_NEGATIVE, ""),
];

/// A distribution's draws stay inside its leaf's range when mean ± 6 sd (normal) or
/// exp(mu ± 6 sigma) (log-normal) do: a draw leaves with probability 2e-9, so a Monte Carlo
/// of 1e7 cases almost surely has no case outside (a case that still is fails, and is named).
pub const SUPPORT_SIGMAS: f64 = 6.0;

/// Adds each leaf's range to `schema`: `minimum`/`maximum` (exclusive where open) for the
/// number form, and the range in words in the description. Returns the entries of
/// [`IN_SCHEMA`] found nowhere (empty for the scenario and creep schemas together).
pub fn annotate(schema: &mut Schema) -> Vec<(&'static str, &'static str)> {
    let mut missing = Vec::new();
    for &(def, prop, range, note) in IN_SCHEMA {
        let target = if def.is_empty() {
            schema
                .get_mut("properties")
                .and_then(|p| p.get_mut(prop))
                .into_iter()
                .collect::<Vec<_>>()
        } else {
            match schema.pointer_mut(&format!("/$defs/{def}")) {
                Some(d) => properties_named(d, prop),
                None => Vec::new(),
            }
        };
        if target.is_empty() {
            missing.push((def, prop));
        }
        for p in target {
            add_range(p, range, note);
        }
    }
    missing
}

/// Every property `prop` under `v` (in `properties` maps of `v` and of its variants).
fn properties_named<'v>(v: &'v mut Value, prop: &str) -> Vec<&'v mut Value> {
    let mut out = Vec::new();
    match v {
        Value::Object(map) => {
            for (k, child) in map.iter_mut() {
                if k == "properties" {
                    if let Some(p) = child.get_mut(prop) {
                        out.push(p);
                    }
                } else {
                    out.extend(properties_named(child, prop));
                }
            }
        }
        Value::Array(items) => {
            for child in items {
                out.extend(properties_named(child, prop));
            }
        }
        _ => {}
    }
    out
}

fn add_range(p: &mut Value, range: &Range, note: &str) {
    let Value::Object(map) = p else { return };
    let text = if note.is_empty() {
        format!("Allowed: {}.", range.describe())
    } else {
        format!("Allowed: {} ({note}).", range.describe())
    };
    let description = match map.get("description").and_then(Value::as_str) {
        Some(d) => format!("{d} {text}"),
        None => text,
    };
    map.insert("description".into(), Value::String(description));
    // Bounds apply to the number form only (a distribution is an object); a signed radius
    // or an array has them in words alone.
    if note.is_empty() {
        bound(
            map,
            range.lo,
            range.lo_closed,
            "minimum",
            "exclusiveMinimum",
        );
        bound(
            map,
            range.hi,
            range.hi_closed,
            "maximum",
            "exclusiveMaximum",
        );
    }
}

fn bound(map: &mut Map<String, Value>, v: f64, closed: bool, inclusive: &str, exclusive: &str) {
    if v.is_finite() {
        let key = if closed { inclusive } else { exclusive };
        map.insert(key.into(), json!(v));
    }
}
