//! `squeal sensitivity` end to end (small N so that it is fast): the result set and its
//! files, the same indices whatever the thread count, and flags checked.

#[allow(dead_code)]
mod common;

use common::{scratch as temp, squeal};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Output;

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn sensitivity_writes_its_result_set_and_does_not_depend_on_threads() {
    let (one, two) = (temp("one"), temp("two"));
    let run = |dir: &PathBuf, threads: &str| {
        let out = squeal(&[
            "sensitivity",
            "--out",
            dir.to_str().unwrap(),
            "--samples",
            "8",
            "--bootstrap",
            "20",
            "--threads",
            threads,
            "--no-figures",
        ]);
        ok(&out);
        out
    };
    let out = run(&one, "1");
    run(&two, "2");
    let csv = |d: &PathBuf| std::fs::read_to_string(d.join("sensitivity.csv")).unwrap();
    assert_eq!(csv(&one), csv(&two));
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(one.join("sensitivity.json")).unwrap())
            .unwrap();
    assert_eq!(report["schema"], "squeal-sensitivity/1");
    // The built-in 18 m curve draws 14 leaves: N (k + 2) = 8 x 16 runs.
    let k = report["inputs"].as_array().unwrap().len();
    assert_eq!(k, 14);
    assert_eq!(report["runs"], 8 * (k + 2));
    let indices = report["indices"].as_array().unwrap();
    assert!(!indices.is_empty());
    for e in indices {
        let rows = e["rows"].as_u64().unwrap();
        if e["output"] == "squeals" {
            // Defined in every run (none failed).
            assert_eq!(rows, 8, "{e}");
        }
        assert!(e["total"].as_f64().unwrap().is_finite());
        let inputs = report["inputs"].as_array().unwrap();
        assert!(inputs.contains(&e["input"]));
    }
    assert!(one.join("manifest.json").exists());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.starts_with("  mode Hz  output"), "{stdout}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("14 inputs, N = 8, 128 runs"));
}

#[test]
fn sensitivity_flags_and_scenarios_are_checked() {
    let dir = temp("bad");
    let d = dir.to_str().unwrap();
    let out = squeal(&["sensitivity", "--out", d, "--samples", "1"]);
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        e.contains("--samples: 1 is outside the allowed range [2, 1000000]"),
        "{e}"
    );
    let out = squeal(&["sensitivity", "--out", d, "--bootstrap", "5"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("--bootstrap: 5 is outside"));
    // A scenario without distributions has nothing to analyse.
    let fixed = temp("fixed.json");
    let text = include_str!("../../../fixtures/curve18m/inner.json");
    let mut v: Value = serde_json::from_str(text).unwrap();
    // Every distribution at its lower limit.
    fn fix(v: &mut Value) {
        if let Some(lo) = v.get("U").and_then(|u| u[0].as_f64()) {
            *v = Value::from(lo);
            return;
        }
        match v {
            Value::Object(m) => m.values_mut().for_each(fix),
            Value::Array(a) => a.iter_mut().for_each(fix),
            _ => {}
        }
    }
    fix(&mut v);
    let wheel =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m/wheel.json");
    v["wheel"]["modal_model"] = Value::from(wheel.display().to_string());
    std::fs::write(&fixed, v.to_string()).unwrap();
    let out = squeal(&["sensitivity", fixed.to_str().unwrap(), "--out", d]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("the scenario draws nothing"));
}
