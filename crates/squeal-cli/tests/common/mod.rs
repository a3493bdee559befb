//! What the end-to-end tests of the binary share: running it, a scratch directory, and a
//! small scenario (six cases, two modes, rigid track) that squeals at its 1420 Hz mode.

use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the binary with `args`.
pub fn squeal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_squeal"))
        .args(args)
        .output()
        .unwrap()
}

/// An empty scratch directory for test `name` of this test binary, under Cargo's
/// `target/tmp` (not the system's temp directory, where every run used to leave its own
/// folders): one per test, emptied when the test starts and kept after it for inspection.
pub fn temp(name: &str) -> PathBuf {
    let d = scratch(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// [`temp`]'s path, removed but not created (for a result folder the program must create).
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "squeal-cli-test-{}-{name}",
        env!("CARGO_CRATE_NAME")
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The test scenario.
pub fn scenario() -> Value {
    let contact = |name: &str, pos: [f64; 3], angle: f64, n: Value, creep: [f64; 3], kappa: f64| {
        json!({
            "name": name, "position_mm": pos, "angle_deg": angle, "normal_force_kn": n,
            "creepage": { "x": creep[0], "y": creep[1], "spin_per_m": creep[2] },
            "geometry": { "wheel_rolling_radius_m": 0.34, "wheel_transverse_radius_m": null, "rail_transverse_radius_m": 0.3 },
            "friction": { "law": "falling", "mu_static": 0.3, "lambda": 0.8, "kappa": kappa }
        })
    };
    json!({
        "schema": "squeal-scenario/1", "name": "cli test", "seed": 3, "cases": 6,
        "frequency_hz": { "min": 100, "max": 5000 },
        "speed_m_s": { "U": [1.9, 3.6] },
        "material": { "young_pa": 2.1e11, "poisson": 0.28 },
        "wheel": { "modal_model": {
            "schema": "squeal-wheel-modal/1", "name": "two modes", "source": "test",
            "modes": [
                { "frequency_hz": 1420.0, "damping_ratio": 1e-3, "family": "axial", "nodal_diameters": 0, "member": null, "shape": [0.0, 0.15, 0.05, 0.5, 0.0, 0.0] },
                { "frequency_hz": 2480.0, "damping_ratio": 1e-3, "family": "radial", "nodal_diameters": 0, "member": null, "shape": [0.0, 0.05, 0.15, 0.2, 0.0, 0.0] }
            ] } },
        "track": { "model": "rigid" },
        "contacts": [
            contact("tread", [0.0, -4.0, -0.22], 2.9, json!({ "U": [17, 25] }), [0.0048, -0.054, 0.15], 0.05),
            contact("flange back", [50.1, 40.2, 10.4], -68.0, json!({ "U": [0, 6.5] }), [-0.026, -0.13, 2.8], 0.145)
        ]
    })
}

/// Writes scenario `v` to `dir`; its path.
pub fn write_scenario(dir: &Path, v: &Value) -> String {
    let p = dir.join("scenario.json");
    std::fs::write(&p, v.to_string()).unwrap();
    p.display().to_string()
}

/// Asserts that the run succeeded, showing its standard error if not.
pub fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The paths a result folder's `manifest.json` lists.
// Not every test file that includes this module lists a manifest.
#[allow(dead_code)]
pub fn manifest_paths(dir: &Path) -> Vec<String> {
    let m: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    m["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["path"].as_str().unwrap().to_owned())
        .collect()
}

/// Every file under `dir` (relative, `/`-separated, sorted), hidden ones included.
// Not every test file that includes this module walks a result folder.
#[allow(dead_code)]
pub fn files(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().to_string_lossy();
                out.push(rel.replace('\\', "/"));
            }
        }
    }
    out.sort();
    out
}
