//! `fixtures/rigid60/wheel60.json` (the loop benchmark's wheel) is the first 60 modes of the
//! generated 18 m curve wheel, unchanged, so the benchmark follows the fixture.

use std::path::Path;

fn read(rel: &str) -> serde_json::Value {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    serde_json::from_str(&std::fs::read_to_string(root.join(rel)).unwrap()).unwrap()
}

#[test]
fn wheel60_is_the_first_60_modes_of_the_curve18m_wheel() {
    let full = read("fixtures/curve18m/wheel.json");
    let cut = read("fixtures/rigid60/wheel60.json");
    assert_eq!(cut["schema"], "squeal-wheel-modal/1");
    let modes = cut["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 60);
    assert_eq!(modes[..], full["modes"].as_array().unwrap()[..60]);
    let scenario = read("fixtures/rigid60/scenario.json");
    let inner = read("fixtures/curve18m/inner.json");
    for key in [
        "seed",
        "cases",
        "frequency_hz",
        "speed_m_s",
        "material",
        "contacts",
    ] {
        assert_eq!(scenario[key], inner[key], "{key}");
    }
    assert_eq!(scenario["track"]["model"], "rigid");
}
