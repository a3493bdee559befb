//! `wheel.contact_shapes`: the default follows the model (field for a version 2 model,
//! rigid for version 1), a wrong or impossible choice is an error naming the key, and on the
//! 18 m curve the two methods agree at the nominal point and differ at the flange back.

mod common;

use common::{load, mode, scenario, tread};
use serde_json::{Value, json};
use squeal_loop::scenario::Scenario;
use squeal_loop::{CaseModel, LoopError};
use std::path::{Path, PathBuf};
use wheel_modal::ContactShapes;

fn v1_scenario() -> Value {
    scenario(
        vec![mode(1000.0, 0.01, [0.0, 0.1, 0.02, 0.3, 0.0, 0.1])],
        vec![tread(20.0)],
        [500.0, 2000.0],
        json!({}),
    )
}

fn error_path(v: &Value) -> (String, String) {
    match Scenario::from_json(&v.to_string(), Path::new(".")) {
        Err(LoopError::Invalid { path, message }) => (path, message),
        Err(other) => panic!("expected an Invalid error, got {other}"),
        Ok(_) => panic!("expected an error"),
    }
}

#[test]
fn a_version_1_model_defaults_to_rigid_and_refuses_field() {
    let v = v1_scenario();
    assert_eq!(load(&v).contact_shapes(), ContactShapes::Rigid);
    let mut rigid = v.clone();
    rigid["wheel"]["contact_shapes"] = json!("rigid");
    assert_eq!(load(&rigid).contact_shapes(), ContactShapes::Rigid);
    let mut field = v.clone();
    field["wheel"]["contact_shapes"] = json!("field");
    let (path, message) = error_path(&field);
    assert_eq!(path, "wheel.contact_shapes");
    assert!(message.contains("squeal-wheel-modal/2"), "{message}");
    let mut bogus = v;
    bogus["wheel"]["contact_shapes"] = json!("exact");
    let (path, message) = error_path(&bogus);
    assert_eq!(path, "wheel.contact_shapes");
    assert!(
        message.contains("rigid") && message.contains("field"),
        "{message}"
    );
}

fn curve18m(name: &str) -> (Value, PathBuf) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m");
    let text = std::fs::read_to_string(dir.join(name)).unwrap();
    (serde_json::from_str(&text).unwrap(), dir)
}

#[test]
fn the_18_m_curve_defaults_to_field_and_differs_from_rigid_only_off_point_0() {
    let (mut v, dir) = curve18m("inner.json");
    let field = Scenario::from_json(&v.to_string(), &dir).unwrap();
    assert_eq!(field.contact_shapes(), ContactShapes::Field);
    v["wheel"]["contact_shapes"] = json!("rigid");
    let rigid = Scenario::from_json(&v.to_string(), &dir).unwrap();
    assert_eq!(rigid.contact_shapes(), ContactShapes::Rigid);

    let (f_input, _) = field.nominal().unwrap();
    let (r_input, _) = rigid.nominal().unwrap();
    assert_eq!(f_input.wheel_shapes, ContactShapes::Field);
    let f_case = CaseModel::new(&f_input, &field.wheel, None, 0.0).unwrap();
    let r_case = CaseModel::new(&r_input, &rigid.wheel, None, 0.0).unwrap();
    let (fm, rm) = (f_case.wheel().modes(), r_case.wheel().modes());
    let scale = rm
        .iter()
        .flat_map(|m| m.shape)
        .fold(0.0f64, |a, x| a.max(x.abs()));
    // The nominal tread lies 4.5 mm beside point 0: close, but not at it.
    let largest_difference = |dofs: std::ops::Range<usize>| {
        fm.iter()
            .zip(rm)
            .flat_map(|(a, b)| dofs.clone().map(move |d| (a.shape[d] - b.shape[d]).abs()))
            .fold(0.0f64, f64::max)
            / scale
    };
    let (tread_diff, flange_diff) = (largest_difference(0..4), largest_difference(4..8));
    assert!(flange_diff > 0.05, "flange back: {flange_diff}");
    assert!(
        tread_diff < flange_diff,
        "tread {tread_diff} flange {flange_diff}"
    );
}
