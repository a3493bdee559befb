//! Scenario builders shared by the loop's integration tests.
#![allow(dead_code)]

use serde_json::{Value, json};
use squeal_loop::scenario::Scenario;
use std::path::Path;

/// A tread-like contact at point 0 with the given angle, load and creepage.
pub fn contact(
    name: &str,
    position_mm: [f64; 3],
    angle_deg: f64,
    n_kn: f64,
    creep: [f64; 3],
    kappa: f64,
) -> Value {
    json!({
        "name": name,
        "position_mm": position_mm,
        "angle_deg": angle_deg,
        "normal_force_kn": n_kn,
        "creepage": { "x": creep[0], "y": creep[1], "spin_per_m": creep[2] },
        "geometry": { "wheel_rolling_radius_m": 0.34, "wheel_transverse_radius_m": null, "rail_transverse_radius_m": 0.3 },
        "friction": { "law": "falling", "mu_static": 0.3, "lambda": 0.8, "kappa": kappa },
    })
}

/// The paper's inner tread contact at Table 1 mid values, N0 in kN.
pub fn tread(n_kn: f64) -> Value {
    contact(
        "tread",
        [0.0, -4.0, -0.22],
        2.9,
        n_kn,
        [0.0048, -0.054, 0.15],
        0.05,
    )
}

/// The paper's inner flange-back contact at Table 1 mid values, N0 in kN.
pub fn flange_back(n_kn: f64) -> Value {
    contact(
        "flange",
        [50.1, 40.2, 10.4],
        -68.0,
        n_kn,
        [-0.026, -0.13, 2.8],
        0.145,
    )
}

/// A mode entry of an inline wheel model.
pub fn mode(f_hz: f64, zeta: f64, shape: [f64; 6]) -> Value {
    json!({ "frequency_hz": f_hz, "damping_ratio": zeta, "family": "other", "nodal_diameters": 0, "member": null, "shape": shape })
}

/// A scenario with an inline wheel, a rigid track and the given contacts.
pub fn scenario(modes: Vec<Value>, contacts: Vec<Value>, f: [f64; 2], analysis: Value) -> Value {
    json!({
        "schema": "squeal-scenario/1",
        "name": "test",
        "seed": 1,
        "cases": 1,
        "frequency_hz": { "min": f[0], "max": f[1] },
        "speed_m_s": 2.5,
        "material": { "young_pa": 2.1e11, "poisson": 0.28 },
        "wheel": { "modal_model": { "schema": "squeal-wheel-modal/1", "name": "test", "source": "test", "modes": modes } },
        "track": { "model": "rigid" },
        "contacts": contacts,
        "analysis": analysis,
    })
}

pub fn load(v: &Value) -> Scenario {
    Scenario::from_json(&v.to_string(), Path::new(".")).unwrap()
}

/// Three modes and two contacts with uncertain loads, creepage and speed, on a rigid track.
pub fn uncertain() -> serde_json::Value {
    let mut tread = tread(21.0);
    tread["normal_force_kn"] = json!({ "U": [17, 25] });
    tread["creepage"]["y"] = json!({ "U": [-0.0651, -0.0434] });
    let mut flange = flange_back(3.0);
    flange["normal_force_kn"] = json!({ "U": [0, 6.5] });
    let modes = vec![
        mode(1270.0, 2e-3, [0.02, 0.25, 0.08, 0.9, 0.1, 0.3]),
        mode(1420.0, 1e-3, [0.0, 0.15, 0.05, 0.5, 0.0, 0.0]),
        mode(2480.0, 1e-3, [0.0, 0.05, 0.15, 0.2, 0.0, 0.0]),
    ];
    let mut s = scenario(modes, vec![tread, flange], [100.0, 5000.0], json!({}));
    s["speed_m_s"] = json!({ "U": [1.9, 3.6] });
    s
}
