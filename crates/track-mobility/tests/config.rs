//! Scenario keys: the example of docs/design.md, defaults, overrides and validation errors.
// Numbers given in the scenario must reach the model unchanged: exact comparison is the check.
#![allow(clippy::float_cmp)]

use track_mobility::*;

const DESIGN_EXAMPLE: &str = r#"{ "model": "continuous",
  "rail": { "section": "60R2",
            "young_pa": 2.1e11, "poisson": 0.3, "density_kg_m3": 7850, "loss_factor": 0.02,
            "area_m2": 7.69e-3, "i_vertical_m4": 3.04e-5, "i_lateral_m4": 5.13e-6,
            "shear_coefficient_vertical": 0.4, "shear_coefficient_lateral": 0.5,
            "torsion_constant_m4": 2.2e-6, "warping_constant_m6": 2.2e-8, "polar_moment_m4": 3.55e-5,
            "shear_centre_below_head_m": 0.124, "centroid_below_head_m": 0.091, "foot_below_head_m": 0.172 },
  "sleeper_spacing_m": 0.6,
  "pad": { "vertical_stiffness_n_per_m": 3.5e8, "lateral_stiffness_n_per_m": 5.0e7,
           "longitudinal_stiffness_n_per_m": 4.0e7, "rotational_stiffness_nm_per_rad": 6.0e4,
           "loss_factor": 0.25 },
  "sleeper": { "mass_kg": 150 },
  "ballast": { "vertical_stiffness_n_per_m": 5.0e7, "lateral_stiffness_n_per_m": 3.5e7,
               "longitudinal_stiffness_n_per_m": 3.0e7, "loss_factor": 1.0 } }"#;

#[test]
fn the_design_example_parses_and_its_numbers_override_the_section() {
    let cfg: TrackConfig = serde_json::from_str(DESIGN_EXAMPLE).unwrap();
    let Track::Supported(r) = cfg.build().unwrap() else {
        panic!("not supported")
    };
    assert_eq!(r.section.i_vertical_m4, 3.04e-5);
    assert_eq!(r.section.foot_below_head_m, 0.172);
    // Lateral numbers overridden: the named section's parts no longer describe the rail,
    // so the web model is not used (one-beam fallback).
    assert!(r.section.parts.is_none());
    let Support::DoubleLayer(l) = r.support else {
        panic!("not a double layer")
    };
    assert_eq!(l.sleeper_mass_kg, 150.0);
}

#[test]
fn unknown_keys_are_errors_with_their_path() {
    for bad in [
        r#"{"model": "continuous", "pad": {"vertical_stifness_n_per_m": 1e8}}"#,
        r#"{"model": "continuous", "rail": {"sectoin": "60E1"}}"#,
        r#"{"model": "continuous", "sleeper_spacing": 0.6}"#,
        r#"{"model": "embedded", "layer": {"vertical_stiffness_n_per_m": 1e8}}"#,
        r#"{"model": "floating"}"#,
    ] {
        let r: Result<TrackConfig, _> = serde_json::from_str(bad);
        assert!(r.is_err(), "accepted {bad}");
    }
}

#[test]
fn defaults_are_visible_and_complete() {
    let r = TrackConfig::default().resolved().unwrap();
    let TrackConfig::Continuous(c) = &r else {
        panic!()
    };
    assert_eq!(c.rail.section.as_deref(), Some("60R2"));
    assert_eq!(c.pad.loss_factor, Some(0.25));
    // Every key is filled in: the resolved form re-serialises without nulls.
    let json = serde_json::to_string(&r).unwrap();
    assert!(!json.contains("null"), "{json}");
    // Round trip through decimal text (equal up to the last digit).
    let back: TrackConfig = serde_json::from_str(&json).unwrap();
    // The built-in section's parts survive a round trip of its own numbers.
    let Track::Supported(rail) = back.build().unwrap() else {
        panic!()
    };
    assert!(rail.section.parts.is_some());
}

#[test]
fn out_of_range_numbers_name_field_value_and_range() {
    let cases = [
        (
            r#"{"model": "continuous", "pad": {"loss_factor": -0.1}}"#,
            "pad.loss_factor",
            -0.1,
        ),
        (
            r#"{"model": "continuous", "ballast": {"vertical_stiffness_n_per_m": 0}}"#,
            "ballast.vertical_stiffness_n_per_m",
            0.0,
        ),
        (
            r#"{"model": "continuous", "rail": {"poisson": 0.7}}"#,
            "rail.poisson",
            0.7,
        ),
        (
            r#"{"model": "continuous", "rail": {"centroid_below_head_m": 0.3}}"#,
            "rail.centroid_below_head_m",
            0.3,
        ),
        (
            r#"{"model": "embedded", "layer": {"lateral_stiffness_n_per_m2": -5}}"#,
            "layer.lateral_stiffness_n_per_m2",
            -5.0,
        ),
        (
            r#"{"model": "continuous", "sleeper": {"mass_kg": -1}}"#,
            "sleeper.mass_kg",
            -1.0,
        ),
    ];
    for (json, field, value) in cases {
        let cfg: TrackConfig = serde_json::from_str(json).unwrap();
        match cfg.build() {
            Err(TrackError::OutOfRange {
                field: f,
                value: v,
                allowed,
            }) => {
                assert_eq!(f, field);
                assert_eq!(v, value);
                assert!(!allowed.is_empty());
            }
            other => panic!("{json}: {other:?}"),
        }
    }
    let cfg: TrackConfig =
        serde_json::from_str(r#"{"model": "continuous", "rail": {"section": "S49"}}"#).unwrap();
    assert!(matches!(
        cfg.build(),
        Err(TrackError::UnknownSection { .. })
    ));
}

#[test]
fn rigid_model_is_zero_and_needs_no_keys() {
    let cfg: TrackConfig = serde_json::from_str(r#"{"model": "rigid"}"#).unwrap();
    assert_eq!(cfg.build().unwrap(), Track::Rigid);
}

#[test]
fn bad_frequencies_are_errors_not_nans() {
    let t = TrackConfig::default().build().unwrap();
    for w in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            rail_mobility(&t, w, &MobilityParams::default()),
            Err(TrackError::OutOfRange { .. })
        ));
    }
}
