//! A sweep split into shards (`sweep --shard K/N`) and put back together (`squeal merge`)
//! is the single run, file by file: every file byte for byte (figures included) except the
//! timing field `elapsed_s` of summary.json and, in manifest.json, the command line and the
//! size and hash of that summary. Shards that are missing, given twice, of another run,
//! unfinished or changed are refused with an error naming what is wrong.

mod common;

use common::{ok, scenario, squeal, temp, write_scenario};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    n.sort();
    n
}

/// Asserts that the result sets in `a` and `b` are the same run's, timing aside.
fn assert_same_run(a: &Path, b: &Path) {
    assert_eq!(names(a), names(b));
    for name in names(a) {
        let (x, y) = (a.join(&name), b.join(&name));
        match name.as_str() {
            "summary.json" => {
                let (mut x, mut y) = (read_json(&x), read_json(&y));
                for v in [&mut x, &mut y] {
                    assert!(v["elapsed_s"].as_f64().unwrap() > 0.0);
                    v.as_object_mut().unwrap().remove("elapsed_s");
                }
                assert_eq!(x, y, "summary.json of {} and {}", a.display(), b.display());
            }
            "manifest.json" => {
                let (mut x, mut y) = (read_json(&x), read_json(&y));
                for v in [&mut x, &mut y] {
                    let m = v.as_object_mut().unwrap();
                    m.remove("command_line");
                    for f in m["files"].as_array_mut().unwrap() {
                        if f["path"] == "summary.json" {
                            f["bytes"] = Value::Null;
                            f["sha256"] = Value::Null;
                        }
                    }
                }
                assert_eq!(x, y, "manifest.json of {} and {}", a.display(), b.display());
            }
            _ => assert!(
                std::fs::read(&x).unwrap() == std::fs::read(&y).unwrap(),
                "{name} differs between {} and {}",
                a.display(),
                b.display()
            ),
        }
    }
}

/// Runs shards `0..count` of `args` into `dir/shard-K`; their folders.
fn shards(dir: &Path, args: &[&str], count: usize) -> Vec<PathBuf> {
    (0..count)
        .map(|k| {
            let out = dir.join(format!("shard-{k}-of-{count}"));
            let spec = format!("{k}/{count}");
            let mut a = args.to_vec();
            a.extend(["--shard", &spec, "--out", out.to_str().unwrap()]);
            ok(&squeal(&a));
            out
        })
        .collect()
}

/// `squeal merge` of `parts` into `out`.
fn merge(parts: &[PathBuf], out: &Path) -> std::process::Output {
    let mut a = vec!["merge".to_owned()];
    a.extend(parts.iter().map(|p| p.display().to_string()));
    a.extend(["--out".to_owned(), out.display().to_string()]);
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    squeal(&a)
}

fn error(out: &std::process::Output) -> String {
    assert!(!out.status.success(), "expected a failure");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn shards_merged_are_the_single_run_of_the_built_in_scenario() {
    let dir = temp("shards-built-in");
    let args = ["sweep", "--cases", "5", "--tones", "3800,1400"];
    let single = dir.join("single");
    let mut a = args.to_vec();
    a.extend(["--out", single.to_str().unwrap()]);
    ok(&squeal(&a));
    for count in 1..=3 {
        let parts = shards(&dir, &args, count);
        let shard = read_json(&parts[count - 1].join("shard.json"));
        assert_eq!(shard["schema"], "squeal-shard/1");
        assert_eq!(shard["shard"]["count"], count);
        assert_eq!(shard["case_range"][1], 5);
        let manifest = read_json(&parts[0].join("manifest.json"));
        assert_eq!(manifest["shard"]["index"], 0);
        assert_eq!(
            manifest["scenario_sha256"],
            read_json(&single.join("summary.json"))["scenario_sha256"]
        );
        let merged = dir.join(format!("merged-{count}"));
        // Given in reverse order: the merge puts the cases in order.
        let mut reversed = parts.clone();
        reversed.reverse();
        let out = merge(&reversed, &merged);
        ok(&out);
        assert_same_run(&single, &merged);
    }
}

#[test]
fn shards_merged_are_the_single_run_of_a_scenario_file() {
    let dir = temp("shards-file");
    let file = write_scenario(&dir, &scenario());
    let single = dir.join("single");
    ok(&squeal(&[
        "sweep",
        &file,
        "--seed",
        "11",
        "--out",
        single.to_str().unwrap(),
    ]));
    let parts = shards(&dir, &["sweep", &file, "--seed", "11"], 4);
    let merged = dir.join("merged");
    ok(&merge(&parts, &merged));
    assert_same_run(&single, &merged);
}

#[test]
fn missing_duplicated_mismatched_or_unfinished_shards_are_refused() {
    let dir = temp("shards-refused");
    let file = write_scenario(&dir, &scenario());
    let parts = shards(&dir, &["sweep", &file], 3);
    let out = dir.join("merged");

    let e = error(&merge(&parts[..2], &out));
    assert!(e.contains("1 of the 3 shards missing: 2/3"), "{e}");

    let twice = [parts.clone(), vec![parts[1].clone()]].concat();
    let e = error(&merge(&twice, &out));
    assert!(e.contains("shard 1/3 given twice"), "{e}");

    // Another seed, another number of shards, another scenario text.
    let seed = dir.join("other-seed");
    ok(&squeal(&[
        "sweep",
        &file,
        "--seed",
        "4",
        "--shard",
        "2/3",
        "--out",
        seed.to_str().unwrap(),
    ]));
    let e = error(&merge(&[parts[0].clone(), parts[1].clone(), seed], &out));
    assert!(e.contains("the seed is 4, but 3 in"), "{e}");
    let halves = shards(&dir.join("halves"), &["sweep", &file], 2);
    let e = error(&merge(&[parts[0].clone(), halves[1].clone()], &out));
    assert!(e.contains("the number of shards is 2, but 3"), "{e}");
    let mut other = scenario();
    other["name"] = "another test".into();
    let other_dir = dir.join("other");
    std::fs::create_dir_all(&other_dir).unwrap();
    let other_file = write_scenario(&other_dir, &other);
    let foreign = shards(&other_dir, &["sweep", &other_file], 3);
    let e = error(&merge(
        &[parts[0].clone(), parts[1].clone(), foreign[2].clone()],
        &out,
    ));
    assert!(e.contains("the scenario SHA-256 is"), "{e}");

    // A whole run's folder is not a shard; an unfinished shard has no manifest.
    let single = dir.join("single");
    ok(&squeal(&[
        "sweep",
        &file,
        "--no-figures",
        "--out",
        single.to_str().unwrap(),
    ]));
    let e = error(&merge(&[single], &out));
    assert!(e.contains("lists no shard.json"), "{e}");
    let unfinished = dir.join("unfinished");
    std::fs::create_dir_all(&unfinished).unwrap();
    std::fs::copy(parts[2].join("cases.jsonl"), unfinished.join("cases.jsonl")).unwrap();
    let e = error(&merge(
        &[parts[0].clone(), parts[1].clone(), unfinished],
        &out,
    ));
    assert!(e.contains("no manifest.json"), "{e}");

    // A shard changed after it was written.
    let jsonl = parts[2].join("cases.jsonl");
    let text = std::fs::read_to_string(&jsonl).unwrap();
    let first_line_end = text.find('\n').unwrap() + 1;
    std::fs::write(&jsonl, &text[first_line_end..]).unwrap();
    let e = error(&merge(&parts, &out));
    assert!(
        e.contains("cases.jsonl: changed since its shard was written"),
        "{e}"
    );

    // The output folder may not be one of the shards.
    let e = error(&merge(&parts, &parts[0]));
    assert!(e.contains("is the shard folder"), "{e}");
    assert!(!out.exists(), "no refused merge wrote anything");
}

#[test]
fn a_bad_shard_spec_names_the_flag_and_the_range() {
    let dir = temp("shards-spec");
    let file = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    let run = |spec: &str| {
        error(&squeal(&[
            "sweep",
            &file,
            "--shard",
            spec,
            "--out",
            out.to_str().unwrap(),
        ]))
    };
    let e = run("3/3");
    assert!(
        e.contains("--shard K: 3 is outside the allowed range [0, 3)"),
        "{e}"
    );
    let e = run("0/0");
    assert!(
        e.contains("--shard N: 0 is outside the allowed range [1, 1e7]"),
        "{e}"
    );
    let e = run("1-3");
    assert!(e.contains("--shard: \"1-3\" is not K/N"), "{e}");
    // The test scenario has six cases.
    let e = run("0/7");
    assert!(e.contains("use at most 6 shards"), "{e}");
}
