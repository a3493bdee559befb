//! Safe results, end to end: a closed or full standard output ends the program quietly, a
//! rerun replaces the earlier result set (by its manifest) and leaves nothing stale, the
//! manifest's sizes and SHA-256 match the files, a foreign folder is refused without
//! --force, and a run killed while writing leaves no manifest.json.

#[allow(dead_code)]
mod common;

use common::{files, squeal, temp};
use serde_json::Value;
use sha2::{Digest, Sha256};
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const SQUEAL: &str = env!("CARGO_BIN_EXE_squeal");

fn fixture(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
        .display()
        .to_string()
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The manifest lists exactly the other files of the folder, with their true sizes and
/// SHA-256 (computed here from the bytes on disk); returns it.
fn complete_manifest(dir: &Path) -> Value {
    let m: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["schema"], "squeal-manifest/1");
    for key in [
        "scenario",
        "scenario_sha256",
        "version",
        "seed",
        "command_line",
    ] {
        assert!(m.get(key).is_some(), "manifest lacks {key}");
    }
    let mut listed: Vec<String> = Vec::new();
    for f in m["files"].as_array().unwrap() {
        let path = f["path"].as_str().unwrap();
        let bytes = std::fs::read(dir.join(path)).unwrap();
        assert_eq!(f["bytes"].as_u64(), Some(bytes.len() as u64), "{path}");
        let hash: String = Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(f["sha256"].as_str(), Some(hash.as_str()), "{path}");
        listed.push(path.to_owned());
    }
    listed.push("manifest.json".to_owned());
    listed.sort();
    assert_eq!(
        listed,
        files(dir),
        "the folder holds exactly the listed files"
    );
    m
}

#[test]
fn a_full_or_closed_standard_output_ends_quietly() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = Command::new(SQUEAL)
        .args(["creep", &fixture("fixtures/creep/tread.json")])
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.starts_with("error: writing to standard output") && err.lines().count() == 1,
        "{err}"
    );

    // The reader goes away before the sweep has anything to print.
    let dir = temp("closed");
    let out = dir.join("out");
    let mut child = Command::new(SQUEAL)
        .args(["sweep", "--cases", "8", "--no-figures", "--out"])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(141), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // The results were written before the table: the set is complete.
    complete_manifest(&out);
}

#[test]
fn a_rerun_replaces_the_earlier_set_and_leaves_nothing_stale() {
    let out = temp("rerun").join("out");
    let o = squeal(&["sweep", "--cases", "6", "--out", out.to_str().unwrap()]);
    ok(&o);
    let m = complete_manifest(&out);
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(m["scenario_sha256"], summary["scenario_sha256"]);
    // The figures carry the same provenance.
    let svg = std::fs::read_to_string(out.join("occurrence.svg")).unwrap();
    let sha = summary["scenario_sha256"].as_str().unwrap();
    assert!(
        svg.contains("<metadata id=\"squeal-provenance\">") && svg.contains(sha),
        "no provenance in the SVG"
    );
    let png = std::fs::read(out.join("occurrence.png")).unwrap();
    let text = b"tEXtsqueal-provenance\0";
    let at = png
        .windows(text.len())
        .position(|w| w == text)
        .expect("no provenance chunk in the PNG");
    assert!(
        String::from_utf8_lossy(&png[at..]).contains(sha),
        "PNG chunk lacks the scenario hash"
    );

    // Another command into the same folder: the sweep's files (figures too) go.
    let sim = |case: &str| {
        squeal(&[
            "simulate",
            "--out",
            out.to_str().unwrap(),
            "--case",
            case,
            "--duration",
            "0.02",
            "--no-figures",
        ])
    };
    ok(&sim("0"));
    complete_manifest(&out);
    assert!(!out.join("occurrence.svg").exists() && !out.join("unstable.csv").exists());
    assert!(out.join("case-0/summary.json").exists());
    // A rerun with another case: the old case folder goes.
    ok(&sim("1"));
    complete_manifest(&out);
    assert!(!out.join("case-0").exists(), "stale case-0/ kept");
    assert!(out.join("case-1/time_history.csv").exists());
}

#[test]
fn a_foreign_folder_is_refused_unless_forced() {
    let out = temp("foreign");
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let args = ["sweep", "--cases", "2", "--no-figures", "--out"];
    let o = Command::new(SQUEAL).args(args).arg(&out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--force") && err.contains("notes.txt"),
        "{err}"
    );
    assert_eq!(files(&out), ["notes.txt"], "nothing written when refused");
    let o = Command::new(SQUEAL)
        .args(args)
        .arg(&out)
        .arg("--force")
        .output()
        .unwrap();
    ok(&o);
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    assert!(out.join("manifest.json").exists());

    // wheel-fe does not overwrite a model file it did not write, and refuses before solving.
    let model = out.join("wheel.json");
    std::fs::write(&model, "{}").unwrap();
    let start = Instant::now();
    let o = squeal(&[
        "wheel-fe",
        &fixture("fixtures/curve18m/wheel-section.json"),
        "--out",
        model.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--force") && err.contains("wheel.json"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&model).unwrap(), "{}");
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "refused only after solving"
    );
}

#[test]
fn a_run_killed_while_writing_leaves_no_manifest() {
    let out = temp("killed").join("out");
    let mut child = Command::new(SQUEAL)
        .args(["sweep", "--cases", "60", "--threads", "1", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // The journal appears when the first result file is begun: kill then.
    let journal = out.join(".squeal-journal");
    let start = Instant::now();
    while !journal.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before it was killed"
        );
        assert!(start.elapsed() < Duration::from_secs(20), "no journal");
        std::thread::sleep(Duration::from_millis(1));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !out.join("manifest.json").exists(),
        "a killed run left a manifest"
    );
    // The next run cleans the broken set without --force and leaves a complete one.
    ok(&squeal(&[
        "sweep",
        "--cases",
        "4",
        "--no-figures",
        "--out",
        out.to_str().unwrap(),
    ]));
    complete_manifest(&out);
}
