//! `squeal curving` end to end: a result set with its manifest, the written scenarios pass
//! the scenario reader and a 4-case sweep runs on each, the files do not depend on the
//! thread count, and bad fields are refused with their name and range before anything is
//! written.

// The shared helpers; their scenario builders are not needed here.
#[allow(dead_code)]
mod common;

use common::{manifest_paths, ok, squeal, temp};
use serde_json::Value;
use std::path::{Path, PathBuf};

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../docs/examples/tram-50m.curve.json"
);

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn run(curve: &Path, out: &Path, extra: &[&str]) {
    let mut args = vec![
        "curving",
        curve.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    ok(&squeal(&args));
}

/// The example on a 300 m curve to the left with two uncertain inputs (five equilibria: a
/// quick run).
fn gentle_variant(dir: &Path) -> PathBuf {
    let mut v = read_json(Path::new(EXAMPLE));
    v["curve"]["radius_m"] = (-300.0).into();
    v["uncertainty"] = serde_json::json!({ "speed_m_s": [1.9, 3.6], "lateral_offset_mm": [-1, 1] });
    let p = dir.join("curve300.json");
    std::fs::write(&p, v.to_string()).unwrap();
    p
}

#[test]
fn a_result_set_whose_scenarios_sweep_and_that_does_not_depend_on_threads() {
    let dir = temp("curving-300");
    let curve = gentle_variant(&dir);
    let one = dir.join("threads-1");
    run(&curve, &one, &["--threads", "1"]);
    let files = manifest_paths(&one);
    for f in [
        "curving.json",
        "scenario-inner.json",
        "scenario-outer.json",
        "wheel-inner.json",
        "wheel-outer.json",
        "contact-points-left.svg",
        "contact-points-right.png",
    ] {
        assert!(
            files.iter().any(|p| p == f),
            "{f} not in the manifest: {files:?}"
        );
    }
    let r = read_json(&one.join("curving.json"));
    assert_eq!(r["schema"], "squeal-curving-result/1");
    assert_eq!(r["inner_wheel"], "left");
    // Two uncertain inputs: the nominal point and 4 corners.
    let points = r["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    let lead = &points[0]["axles"][0];
    assert_eq!(lead["axle"], "leading");
    for key in [
        "kind",
        "y_rail_mm",
        "y_wheel_mm",
        "contact_angle_rad",
        "rolling_radius_mm",
        "lead_mm",
        "normal_force_kn",
        "creep_force_kn",
    ] {
        assert!(
            !lead["wheels"]["left"]["contacts"][0][key].is_null(),
            "contact key {key}"
        );
    }

    // The same file on two threads: the same files, byte for byte (figures left out).
    let two = dir.join("threads-2");
    run(&curve, &two, &["--threads", "2", "--no-figures"]);
    for f in [
        "curving.json",
        "scenario-inner.json",
        "scenario-outer.json",
        "wheel-inner.json",
    ] {
        assert_eq!(
            std::fs::read(one.join(f)).unwrap(),
            std::fs::read(two.join(f)).unwrap(),
            "{f} differs between --threads 1 and 2"
        );
    }

    // Each written scenario passes the scenario reader (named as a bare file in its folder,
    // so that its wheel model is found beside it) and a short sweep runs on it.
    for role in ["inner", "outer"] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_squeal"))
            .args(["validate", &format!("scenario-{role}.json")])
            .current_dir(&one)
            .output()
            .unwrap();
        ok(&o);
        let scenario: PathBuf = one.join(format!("scenario-{role}.json"));
        let s = scenario.to_str().unwrap();
        ok(&squeal(&["validate", s]));
        let out = dir.join(format!("sweep-{role}"));
        ok(&squeal(&[
            "sweep",
            s,
            "--cases",
            "4",
            "--no-figures",
            "--out",
            out.to_str().unwrap(),
        ]));
        let summary = read_json(&out.join("summary.json"));
        assert_eq!(summary["cases"], 4, "{role}");
        assert_eq!(summary["cases_failed"], 0, "{role}: {}", summary["failed"]);
    }
}

#[test]
fn bad_fields_are_refused_with_their_name_and_range_and_nothing_is_written() {
    let dir = temp("curving-bad");
    let example = std::fs::read_to_string(EXAMPLE).unwrap();
    for (from, to, says) in [
        (
            "\"axle_load_kn\": 80",
            "\"axle_load_kn\": 5000",
            "vehicle.axle_load_kn: 5000 is outside the allowed range",
        ),
        (
            "\"friction_coefficient\": [0.25, 0.35]",
            "\"friction_coefficient\": [0.35, 0.45]",
            "uncertainty.friction_coefficient: [0.35, 0.45] does not hold the nominal value 0.3",
        ),
        (
            "\"gauge_widening_mm\": 0",
            "\"gauge_widening_mm\": -3",
            "curve.gauge_widening_mm: -3 is outside the allowed range [0, 50] mm",
        ),
        (
            "\"wheelsets\": \"solid\"",
            "\"wheelsets\": \"bogie\"",
            "vehicle.wheelsets: unknown variant `bogie`",
        ),
        (
            "\"cg_height_m\"",
            "\"cg_heigth_m\"",
            "vehicle.cg_heigth_m: unknown field `cg_heigth_m`",
        ),
        (
            "\"speed_m_s\": 2.75,",
            "\"speed_m_s\": 2.75, \"normal_contact\": \"winkler\",",
            "normal_contact: unknown variant `winkler`",
        ),
    ] {
        let text = example.replacen(from, to, 1);
        assert_ne!(text, example, "{from}");
        let file = dir.join("curve.json");
        std::fs::write(&file, text).unwrap();
        let out = dir.join("out");
        let o = squeal(&[
            "curving",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{to}: {err}");
        assert!(err.contains(says), "{to}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(!out.exists(), "{to}: the output folder was created");
    }
}

#[test]
fn the_documented_example_runs() {
    let dir = temp("curving-doc-example");
    let out = dir.join("out");
    run(Path::new(EXAMPLE), &out, &["--no-figures"]);
    let r = read_json(&out.join("curving.json"));
    // Three uncertain inputs: nine design points, each either converged or listed as failed.
    let points = r["points"].as_array().unwrap();
    let failed = r["failed"].as_array().unwrap();
    assert_eq!(points.len() + failed.len(), 9);
    assert_eq!(points[0]["point"], 0);
    // The inner (left) leading wheel bears on the groove's guard with its flange back, as
    // on the paper's curve, and the written inner scenario has that contact.
    let inner = &points[0]["axles"][0]["wheels"]["left"];
    assert_eq!(inner["role"], "inner");
    let contacts = inner["contacts"].as_array().unwrap();
    assert!(
        contacts.iter().any(|c| c["kind"] == "flange_back"),
        "{contacts:?}"
    );
    let s = read_json(&out.join("scenario-inner.json"));
    assert_eq!(s["contacts"][1]["name"], "flange back");
    // Its two-contact scenario sweeps as written.
    let sweep = dir.join("sweep");
    ok(&squeal(&[
        "sweep",
        out.join("scenario-inner.json").to_str().unwrap(),
        "--cases",
        "4",
        "--no-figures",
        "--out",
        sweep.to_str().unwrap(),
    ]));
    assert_eq!(read_json(&sweep.join("summary.json"))["cases_failed"], 0);
}

/// docs/curving-example.md, section 5: the paper's 18 m curve with the rigid-frame bogie on
/// independently rotating wheels and Kik and Piotrowski's contact converges at every design
/// point, the guard steers the leading axle through the inner wheel's flange back, and the
/// inner scenario carries that contact.
#[test]
fn the_18m_example_converges_at_every_design_point() {
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/examples/tram-18m-irw.curve.json"
    );
    let dir = temp("curving-18m-example");
    let out = dir.join("out");
    run(Path::new(example), &out, &["--no-figures"]);
    let r = read_json(&out.join("curving.json"));
    assert_eq!(r["failed"].as_array().unwrap().len(), 0, "{}", r["failed"]);
    let points = r["points"].as_array().unwrap();
    assert_eq!(points.len(), 9);
    for p in points {
        let lead = &p["axles"][0]["wheels"];
        let kinds = |side: &str| -> Vec<String> {
            lead[side]["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c["kind"].as_str().unwrap().to_owned())
                .collect()
        };
        assert!(kinds("left").contains(&"flange_back".to_owned()), "{p}");
        assert!(!kinds("right").contains(&"flange".to_owned()), "{p}");
    }
    let s = read_json(&out.join("scenario-inner.json"));
    assert_eq!(s["contacts"][1]["name"], "flange back");
}

/// Kik and Piotrowski's contact is the default (issue 19): the default tram bogie's 18 m
/// file without `normal_contact` converges at every design point (Hertz at 3 of the 9:
/// docs/curving.md, Limitations), and `curving.json` echoes the default it used.
#[test]
fn the_18m_file_without_normal_contact_converges_on_the_default() {
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/examples/tram-18m-default.curve.json"
    );
    let mut v = read_json(Path::new(example));
    assert_eq!(
        v.as_object_mut().unwrap().remove("normal_contact"),
        Some("kik-piotrowski".into())
    );
    let dir = temp("curving-18m-default-contact");
    let curve = dir.join("curve18-no-normal-contact.json");
    std::fs::write(&curve, v.to_string()).unwrap();
    let out = dir.join("out");
    run(&curve, &out, &["--no-figures"]);
    let r = read_json(&out.join("curving.json"));
    assert_eq!(r["input"]["normal_contact"], "kik-piotrowski");
    assert_eq!(r["failed"].as_array().unwrap().len(), 0, "{}", r["failed"]);
    assert_eq!(r["points"].as_array().unwrap().len(), 9);
}
