//! `squeal sweep`, `mobility`, `validate`, `schema` and `damping` end to end on a small
//! scenario: the file contract of docs/design.md, provenance, and one-line errors.

mod common;

use common::{ok, scenario, squeal, temp, write_scenario};
use serde_json::{Value, json};

#[test]
fn sweep_writes_the_contract_files_with_provenance() {
    let dir = temp("sweep");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    let o = squeal(&[
        "sweep",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--threads",
        "2",
        "--tones",
        "1500,2500",
    ]);
    ok(&o);
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "scenario",
        "scenario_sha256",
        "version",
        "seed",
        "cases",
        "cases_with_squeal",
        "unstable",
        "occurrence",
        "tones",
    ] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(s["cases"], 6);
    assert_eq!(s["seed"], 3);
    let text = std::fs::read_to_string(&sc).unwrap();
    assert_eq!(s["scenario_sha256"].as_str().unwrap().len(), 64);
    assert!(!text.is_empty());
    let unstable = std::fs::read_to_string(out.join("unstable.csv")).unwrap();
    assert!(unstable.starts_with("case,frequency_hz,re_lambda"));
    assert_eq!(
        unstable.lines().count() - 1,
        s["unstable"].as_array().unwrap().len()
    );
    let cases = std::fs::read_to_string(out.join("cases.csv")).unwrap();
    assert_eq!(cases.lines().count(), 7);
    assert!(
        cases
            .lines()
            .next()
            .unwrap()
            .contains("contacts[0].normal_force_kn")
    );
    // --cases and --seed override the file; a different seed draws other cases.
    let out2 = dir.join("out2");
    ok(&squeal(&[
        "sweep",
        &sc,
        "--out",
        out2.to_str().unwrap(),
        "--cases",
        "2",
        "--seed",
        "4",
    ]));
    let s2: Value =
        serde_json::from_str(&std::fs::read_to_string(out2.join("summary.json")).unwrap()).unwrap();
    assert_eq!(
        (s2["cases"].as_u64(), s2["seed"].as_u64()),
        (Some(2), Some(4))
    );
}

#[test]
fn mobility_writes_every_part_in_long_form() {
    let dir = temp("mobility");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    ok(&squeal(&[
        "mobility",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--points",
        "20",
    ]));
    let csv = std::fs::read_to_string(out.join("mobility.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("frequency_hz,part,row,col,re,im"));
    let parts: std::collections::BTreeSet<&str> = lines
        .clone()
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(
        parts.into_iter().collect::<Vec<_>>(),
        ["contact", "rail", "rail_ref", "total", "wheel", "wheel_ref"]
    );
    // Driving-point wheel mobilities are passive.
    for l in lines.filter(|l| l.contains(",wheel,")) {
        let f: Vec<&str> = l.split(',').collect();
        if f[2] == f[3] {
            assert!(f[4].parse::<f64>().unwrap() >= 0.0, "{l}");
        }
    }
    let meta: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("mobility.json")).unwrap()).unwrap();
    assert!(meta["scenario_sha256"].is_string() && meta["version"].is_string());
}

#[test]
fn validate_and_schema() {
    let dir = temp("validate");
    let sc = write_scenario(&dir, &scenario());
    let o = squeal(&["validate", &sc]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stdout).contains("valid"));
    let mut bad = scenario();
    bad["contacts"][1]["friction"]["kappa"] = json!(-0.1);
    let sc = write_scenario(&dir, &bad);
    let o = squeal(&["validate", &sc]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("contacts[1].friction.kappa") && err.trim_end().lines().count() == 1,
        "{err}"
    );
    let o = squeal(&["schema"]);
    ok(&o);
    let schema: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(schema["properties"]["contacts"].is_object());
}

#[test]
fn damping_reports_occurrence_before_and_after() {
    let dir = temp("damping");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    ok(&squeal(&[
        "damping",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--mode",
        "1420:20",
        "--mode",
        "2480:20",
    ]));
    let d: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("damping.json")).unwrap()).unwrap();
    let frac = |list: &Value, f: f64| {
        list.as_array()
            .unwrap()
            .iter()
            .find(|m| (m["mode_hz"].as_f64().unwrap() - f).abs() < 1.0)
            .map_or(0.0, |m| m["fraction"].as_f64().unwrap())
    };
    assert!(
        frac(&d["before"], 1420.0) > 0.0,
        "the test scenario must squeal at the 1420 Hz mode"
    );
    assert!(frac(&d["after"], 1420.0) < frac(&d["before"], 1420.0));
    let o = squeal(&[
        "damping",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--mode",
        "1420",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("HZ:FACTOR"));
}

#[test]
fn simulate_writes_histories_spectra_and_a_summary() {
    let dir = temp("simulate");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    let o = squeal(&[
        "simulate",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--case",
        "1",
        "--duration",
        "0.05",
        "--no-figures",
    ]);
    ok(&o);
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in ["scenario", "scenario_sha256", "version", "seed"] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    for f in [
        "time_history.csv",
        "spectrum.csv",
        "spectrogram.csv",
        "sound.csv",
        "summary.json",
    ] {
        let p = out.join("case-1").join(f);
        assert!(
            std::fs::metadata(&p).is_ok_and(|m| m.len() > 0),
            "{} missing or empty",
            p.display()
        );
    }
    let o = squeal(&[
        "simulate",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--duration=-1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("duration"));
}

#[test]
fn simulate_refuses_a_drawn_track_and_says_what_to_change() {
    // The time domain realises one fixed rail; the model made from the rail's fit alone
    // must not pre-empt the time domain's reason with its own.
    let dir = temp("simulate-drawn-track");
    let mut s = scenario();
    s["track"] = json!({ "model": "continuous",
        "rail": { "section": "60R2", "loss_factor": { "U": [0.01, 0.03] } } });
    let path = write_scenario(&dir, &s);
    let out = dir.join("out").display().to_string();
    let o = squeal(&["simulate", &path, "--out", &out, "--case", "0"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.starts_with("error: track: a track key is a distribution")
            && err.contains("give every track key a number"),
        "{err}"
    );
}

#[test]
fn simulate_seed_draws_the_perturbation() {
    // The nominal case does not depend on the seed; its perturbation does: the first row
    // of the history (the perturbed state at t = 0) changes sign with the seed, and one seed
    // gives the same history twice. (Two modes, four sign patterns: seeds 1 and 2 happen
    // to draw the same one, seeds 1 and 3 two different ones.)
    let dir = temp("simulate-seed");
    let sc = write_scenario(&dir, &scenario());
    let history = |seed: &str, run: &str| {
        let out = dir.join(run);
        ok(&squeal(&[
            "simulate",
            &sc,
            "--out",
            out.to_str().unwrap(),
            "--seed",
            seed,
            "--duration",
            "0.01",
            "--no-figures",
        ]));
        std::fs::read_to_string(out.join("nominal/time_history.csv")).unwrap()
    };
    let (a, b, again) = (history("1", "a"), history("3", "b"), history("1", "c"));
    assert_eq!(a, again);
    let first_row = |h: &str| -> Vec<f64> {
        let row = h.lines().nth(1).unwrap();
        row.split(',').map(|v| v.parse().unwrap()).collect()
    };
    let signs = |h: &str| -> Vec<bool> { first_row(h).iter().map(|v| *v > 0.0).collect() };
    assert_ne!(signs(&a), signs(&b), "{:?}", first_row(&a));
}

#[test]
fn negative_and_oversized_command_line_numbers_get_the_range_error_naming_the_flag() {
    let out = temp("flags");
    let out = out.to_str().unwrap();
    for (args, flag) in [
        (vec!["sweep", "--out", out, "--cases", "-1"], "--cases: -1"),
        (
            vec!["sweep", "--out", out, "--threads", "100000"],
            "--threads: 100000",
        ),
        (
            vec!["sweep", "--out", out, "--tones", "NaN"],
            "--tones: NaN",
        ),
        (
            vec!["mobility", "--out", out, "--points", "1000000000"],
            "--points: 1e9",
        ),
        (
            vec!["damping", "--out", out, "--mode", "-2480:5"],
            "--mode HZ: -2480",
        ),
        (
            vec!["simulate", "--out", out, "--duration", "-1"],
            "--duration: -1",
        ),
        (
            vec!["simulate", "--out", out, "--time-step", "1e-12"],
            "--time-step: 1e-12",
        ),
        (
            vec!["simulate", "--out", out, "--wheel-radius", "0.05"],
            "--wheel-radius: 0.05",
        ),
        (
            vec!["simulate", "--out", out, "--receiver-distance", "0"],
            "--receiver-distance: 0",
        ),
    ] {
        let o = squeal(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.starts_with(&format!("error: {flag}"))
                && err.contains("allowed")
                && err.trim_end().lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}
