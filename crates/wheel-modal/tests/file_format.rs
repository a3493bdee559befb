//! The `squeal-wheel-modal/1` format: reading, writing back, and every validation rule.

// Exact float equalities in this file are intended: they compare values that are equal by
// construction (one multiplication, a copy, or the same sum in the same order).
#![allow(clippy::float_cmp)]

use std::path::PathBuf;

use serde_json::{Value, json};
use wheel_modal::{Family, Member, SCHEMA, WheelModalError, WheelModel};

fn example_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/example-wheel.json")
}

fn example() -> Value {
    serde_json::from_str(&std::fs::read_to_string(example_path()).unwrap()).unwrap()
}

#[test]
fn reads_the_hand_written_example() {
    let model = WheelModel::from_path(&example_path()).unwrap();
    assert!(model.name().starts_with("hand-written example"));
    assert!(model.source().contains("by hand"));
    let m = model.modes();
    assert_eq!(m.len(), 3);
    assert_eq!(
        (
            m[0].frequency_hz,
            m[0].damping_ratio,
            m[0].family,
            m[0].nodal_diameters
        ),
        (530.0, 0.01, Family::Axial, 0)
    );
    assert_eq!(m[0].member, None);
    assert_eq!(m[1].member, Some(Member::Cos));
    assert_eq!(m[2].member, Some(Member::Sin));
    assert_eq!(m[2].shape, [0.02, 0.0, 0.0, 0.0, -0.15, 1.24]);
    let c = model.residual_flexibility().unwrap();
    assert_eq!((c[0][0], c[3][3], c[0][1]), (1e-10, 4e-9, 0.0));
}

#[test]
fn round_trips_through_a_file_and_through_a_value() {
    let model = WheelModel::from_json_value(&example()).unwrap();
    let path =
        std::env::temp_dir().join(format!("wheel-modal-roundtrip-{}.json", std::process::id()));
    model.write_to_path(&path).unwrap();
    let back = WheelModel::from_path(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    // serde_json prints the shortest decimal that reads back to the same double.
    assert_eq!(back, model);
    assert_eq!(
        WheelModel::from_json_value(&model.to_json_value()).unwrap(),
        model
    );
    let text = model.to_json_string();
    assert!(
        text.contains("\"schema\": \"squeal-wheel-modal/1\"") && text.ends_with("}\n"),
        "pretty JSON expected"
    );
    // Without a residual the optional key is not written.
    let bare = WheelModel::new(model.name(), model.source(), model.modes().to_vec()).unwrap();
    assert!(
        bare.to_json_value()
            .get("residual_flexibility_m_per_n")
            .is_none()
    );
    assert_eq!(
        WheelModel::from_json_str(&bare.to_json_string()).unwrap(),
        bare
    );
}

#[test]
fn member_may_be_omitted_for_null() {
    let mut v = example();
    v["modes"][0].as_object_mut().unwrap().remove("member");
    assert_eq!(
        WheelModel::from_json_value(&v).unwrap().modes()[0].member,
        None
    );
}

/// Applies `edit` to the example and returns the error's message (panics if it loads).
fn error_of(edit: impl FnOnce(&mut Value)) -> (WheelModalError, String) {
    let mut v = example();
    edit(&mut v);
    let e = WheelModel::from_json_value(&v).expect_err("the edited model must be rejected");
    let msg = e.to_string();
    (e, msg)
}

fn assert_mode_field(edit: impl FnOnce(&mut Value), mode: usize, field: &str, allowed_part: &str) {
    let (e, msg) = error_of(edit);
    match &e {
        WheelModalError::ModeField {
            mode: m, field: f, ..
        } => assert_eq!((*m, f.as_str()), (mode, field), "{msg}"),
        other => panic!("expected a ModeField error, got {other}"),
    }
    assert!(
        msg.contains(&format!("modes[{mode}].{field}")) && msg.contains(allowed_part),
        "{msg}"
    );
}

#[test]
fn numeric_ranges_name_mode_field_value_and_range() {
    assert_mode_field(
        |v| v["modes"][1]["frequency_hz"] = json!(0.0),
        1,
        "frequency_hz",
        "0 < frequency_hz <= 1e8",
    );
    assert_mode_field(
        |v| v["modes"][2]["frequency_hz"] = json!(-5.0),
        2,
        "frequency_hz",
        "(Hz)",
    );
    assert_mode_field(
        |v| v["modes"][0]["frequency_hz"] = json!(2e8),
        0,
        "frequency_hz",
        "1e8",
    );
    assert_mode_field(
        |v| v["modes"][0]["damping_ratio"] = json!(-0.01),
        0,
        "damping_ratio",
        "0 <= damping_ratio < 1",
    );
    assert_mode_field(
        |v| v["modes"][1]["damping_ratio"] = json!(1.0),
        1,
        "damping_ratio",
        "< 1",
    );
    assert_mode_field(
        |v| v["modes"][2]["shape"][5] = json!(3e6),
        2,
        "shape[5] (rz)",
        "|value| <= 1e6",
    );
    let (_, msg) = error_of(|v| v["modes"][0]["damping_ratio"] = json!(1.5));
    assert!(msg.contains("1.5"), "the value is named: {msg}");
    // Zero damping is allowed.
    let mut v = example();
    v["modes"][0]["damping_ratio"] = json!(0.0);
    assert!(WheelModel::from_json_value(&v).is_ok());
}

#[test]
fn degenerate_pairs_must_be_complete() {
    let unpaired = |edit: Box<dyn FnOnce(&mut Value)>, mode: usize, missing: &str| {
        let (e, msg) = error_of(edit);
        match &e {
            WheelModalError::UnpairedMember {
                mode: m,
                missing: mi,
                ..
            } => {
                assert_eq!((*m, mi.as_str()), (mode, missing), "{msg}");
            }
            other => panic!("expected UnpairedMember, got {other}"),
        }
        assert!(
            msg.contains(&format!("modes[{mode}].member")) && msg.contains("1e-6"),
            "{msg}"
        );
    };
    // The sin member removed: the cos member has no partner.
    unpaired(
        Box::new(|v| {
            v["modes"].as_array_mut().unwrap().remove(2);
        }),
        1,
        "sin",
    );
    // The cos member removed.
    unpaired(
        Box::new(|v| {
            v["modes"].as_array_mut().unwrap().remove(1);
        }),
        1,
        "cos",
    );
    // Frequencies 1e-5 apart (relative): not a pair.
    unpaired(
        Box::new(|v| v["modes"][2]["frequency_hz"] = json!(1420.0142)),
        1,
        "sin",
    );
    // Different family or harmonic: not a pair.
    unpaired(
        Box::new(|v| v["modes"][2]["family"] = json!("radial")),
        1,
        "sin",
    );
    unpaired(
        Box::new(|v| v["modes"][1]["nodal_diameters"] = json!(3)),
        1,
        "sin",
    );
    // Two cos members and one sin member.
    unpaired(
        Box::new(|v| v["modes"][2]["member"] = json!("cos")),
        1,
        "sin",
    );
    // Within 1e-6 is a pair.
    let mut v = example();
    v["modes"][2]["frequency_hz"] = json!(1420.0 * (1.0 + 5e-7));
    assert!(WheelModel::from_json_value(&v).is_ok());
    // A member on an n = 0 mode.
    let (e, msg) = error_of(|v| v["modes"][0]["member"] = json!("cos"));
    assert!(
        matches!(e, WheelModalError::MemberWithoutDiameters { mode: 0, .. }),
        "{msg}"
    );
    assert!(
        msg.contains("modes[0].member") && msg.contains("allowed: null"),
        "{msg}"
    );
}

#[test]
fn unknown_keys_wrong_types_and_schema_are_reported_with_their_path() {
    let json_err = |edit: Box<dyn FnOnce(&mut Value)>| match error_of(edit) {
        (WheelModalError::Json { path, message }, _) => (path, message),
        (other, _) => panic!("expected a Json error, got {other}"),
    };
    let (path, msg) = json_err(Box::new(|v| v["modes"][1]["dampng_ratio"] = json!(0.1)));
    assert_eq!(path, "modes[1].dampng_ratio");
    assert!(msg.contains("unknown field `dampng_ratio`"), "{msg}");
    let (path, msg) = json_err(Box::new(|v| v["comment"] = json!("x")));
    assert_eq!(path, "comment");
    assert!(msg.contains("unknown field `comment`"), "{msg}");
    let (path, msg) = json_err(Box::new(|v| v["modes"][0]["family"] = json!("bending")));
    assert_eq!(path, "modes[0].family");
    assert!(
        msg.contains("axial") && msg.contains("torsional"),
        "the allowed values are listed: {msg}"
    );
    let (path, msg) = json_err(Box::new(|v| v["modes"][2]["member"] = json!("tan")));
    assert_eq!(path, "modes[2].member");
    assert!(msg.contains("cos") && msg.contains("sin"), "{msg}");
    let (path, msg) = json_err(Box::new(|v| {
        v["modes"][0]["shape"] = json!([0.0, 1.0, 2.0, 3.0, 4.0])
    }));
    assert_eq!(path, "modes[0].shape");
    assert!(msg.contains("length 6"), "{msg}");
    let (path, _) = json_err(Box::new(|v| v["modes"][0]["nodal_diameters"] = json!(-1)));
    assert_eq!(path, "modes[0].nodal_diameters");
    let (path, _) = json_err(Box::new(|v| v["modes"][0]["frequency_hz"] = Value::Null));
    assert_eq!(path, "modes[0].frequency_hz");
    let (path, msg) = json_err(Box::new(|v| {
        v["modes"][1].as_object_mut().unwrap().remove("shape");
    }));
    assert_eq!(path, "modes[1]");
    assert!(msg.contains("missing field `shape`"), "{msg}");
    let (path, msg) = json_err(Box::new(|v| {
        v.as_object_mut().unwrap().remove("schema");
    }));
    assert_eq!(path, "schema");
    assert!(msg.contains(SCHEMA), "{msg}");

    let (e, msg) = error_of(|v| v["schema"] = json!("squeal-wheel-modal/3"));
    assert!(matches!(e, WheelModalError::Schema { .. }));
    assert!(
        msg.contains("squeal-wheel-modal/3")
            && msg.contains("allowed: \"squeal-wheel-modal/1\" or \"squeal-wheel-modal/2\""),
        "{msg}"
    );
    // Version 2 without its section field.
    let (path, msg) = json_err(Box::new(|v| v["schema"] = json!("squeal-wheel-modal/2")));
    assert_eq!(path, "section_field");
    assert!(msg.contains("missing"), "{msg}");
    let (e, _) = error_of(|v| v["schema"] = json!(1));
    assert!(matches!(e, WheelModalError::Schema { .. }));

    let e = WheelModel::from_json_str("{ \"schema\": ").unwrap_err();
    assert!(matches!(e, WheelModalError::Json { .. }), "{e}");
    let e = WheelModel::from_path(&PathBuf::from("/nonexistent/wheel.json")).unwrap_err();
    assert!(
        matches!(e, WheelModalError::Io { .. })
            && e.to_string().contains("/nonexistent/wheel.json"),
        "{e}"
    );
}

#[test]
fn empty_model_and_bad_residual_are_rejected() {
    let (e, msg) = error_of(|v| v["modes"] = json!([]));
    assert!(matches!(e, WheelModalError::NoModes), "{msg}");
    assert!(msg.contains("at least one mode"));

    let (e, msg) = error_of(|v| v["residual_flexibility_m_per_n"][1][0] = json!(1e-11));
    assert!(
        matches!(e, WheelModalError::ResidualEntry { row: 1, col: 0, .. }),
        "{msg}"
    );
    assert!(
        msg.contains("residual_flexibility_m_per_n[1][0]") && msg.contains("symmetric"),
        "{msg}"
    );
    let (e, msg) = error_of(|v| v["residual_flexibility_m_per_n"][2][2] = json!(-1e-9));
    assert!(
        matches!(e, WheelModalError::ResidualNotPositive { .. }),
        "{msg}"
    );
    assert!(msg.contains("positive semidefinite"), "{msg}");
    let (e, msg) = error_of(|v| v["residual_flexibility_m_per_n"][4][4] = json!(5.0));
    assert!(
        matches!(e, WheelModalError::ResidualEntry { row: 4, col: 4, .. }),
        "{msg}"
    );
    // A symmetric but indefinite matrix with a positive diagonal: [[1, 2], [2, 1]] x 1e-9.
    let (e, msg) = error_of(|v| {
        v["residual_flexibility_m_per_n"][0][0] = json!(1e-9);
        v["residual_flexibility_m_per_n"][1][1] = json!(1e-9);
        v["residual_flexibility_m_per_n"][0][1] = json!(2e-9);
        v["residual_flexibility_m_per_n"][1][0] = json!(2e-9);
    });
    assert!(
        matches!(e, WheelModalError::ResidualNotPositive { min_eigenvalue, .. } if (min_eigenvalue + 1e-9).abs() < 1e-20),
        "{msg}"
    );
}

#[test]
fn constructor_applies_the_same_rules() {
    let model = WheelModel::from_json_value(&example()).unwrap();
    let mut modes = model.modes().to_vec();
    modes[0].shape[2] = f64::NAN;
    let e = WheelModel::new("x", "y", modes).unwrap_err();
    assert!(
        matches!(&e, WheelModalError::ModeField { mode: 0, field, .. } if field == "shape[2] (uz)"),
        "{e}"
    );
    let e = WheelModel::new("x", "y", model.modes()[..2].to_vec()).unwrap_err();
    assert!(
        matches!(e, WheelModalError::UnpairedMember { mode: 1, .. }),
        "{e}"
    );
    let mut c = [[0.0; 6]; 6];
    c[3][3] = f64::INFINITY;
    let e = WheelModel::new("x", "y", model.modes().to_vec())
        .unwrap()
        .with_residual_flexibility(c)
        .unwrap_err();
    assert!(
        matches!(e, WheelModalError::ResidualEntry { row: 3, col: 3, .. }),
        "{e}"
    );
}
