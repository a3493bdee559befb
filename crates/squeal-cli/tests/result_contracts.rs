//! The typed result contracts: `summary.json` of `squeal sweep`, `damping.json` of
//! `squeal damping` and `case-N/summary.json` of `squeal simulate`, as written on a small
//! study, read back through their types ([`StudySummary`], [`DampingReport`],
//! [`CaseSummary`]) and written again give the same bytes; and every key of the written
//! file is a property of the JSON Schema that `squeal schema FORMAT` prints.

mod common;

use common::{ok, scenario, squeal, temp, write_scenario};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value, json};
use squeal_loop::{DampingReport, StudySummary};
use squeal_time::CaseSummary;
use std::path::Path;

/// Runs the binary with `args`, which must succeed; its standard output.
fn run(args: &[&str]) -> Vec<u8> {
    let o = squeal(args);
    ok(&o);
    o.stdout
}

/// Reads `path` as a `T` and writes it again as the commands do: the same bytes.
fn round_trips<T: Serialize + DeserializeOwned>(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap();
    let typed: T = serde_json::from_str(&text).unwrap();
    let again = serde_json::to_string_pretty(&typed).unwrap() + "\n";
    assert_eq!(again, text, "{} does not round-trip", path.display());
    serde_json::from_str(&text).unwrap()
}

/// The schema node `node` points to (`$ref` into `#/$defs/...` followed).
fn resolve<'a>(node: &'a Value, root: &'a Value) -> &'a Value {
    match node.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let name = r.strip_prefix("#/$defs/").expect("local reference");
            resolve(&root["$defs"][name], root)
        }
        None => node,
    }
}

/// The JSON paths in `value` of object keys that `node` (of schema `root`) does not declare.
fn undeclared(value: &Value, node: &Value, root: &Value, at: &str, out: &mut Vec<String>) {
    let node = resolve(node, root);
    for alternatives in ["anyOf", "oneOf"] {
        if let Some(branches) = node.get(alternatives).and_then(Value::as_array) {
            // The first branch that declares everything; else report against the first.
            let reports: Vec<Vec<String>> = branches
                .iter()
                .map(|b| {
                    let mut r = Vec::new();
                    undeclared(value, b, root, at, &mut r);
                    r
                })
                .collect();
            match reports.iter().find(|r| r.is_empty()) {
                Some(_) => {}
                None => out.extend(reports.into_iter().next().unwrap_or_default()),
            }
            return;
        }
    }
    match value {
        Value::Object(map) => object_keys(map, node, root, at, out),
        Value::Array(items) => {
            if let Some(item) = node.get("items") {
                for (i, v) in items.iter().enumerate() {
                    undeclared(v, item, root, &format!("{at}[{i}]"), out);
                }
            }
        }
        _ => {}
    }
}

fn object_keys(
    map: &Map<String, Value>,
    node: &Value,
    root: &Value,
    at: &str,
    out: &mut Vec<String>,
) {
    let properties = node.get("properties").and_then(Value::as_object);
    for (key, v) in map {
        let path = format!("{at}.{key}");
        match (
            properties.and_then(|p| p.get(key)),
            node.get("additionalProperties"),
        ) {
            (Some(p), _) => undeclared(v, p, root, &path, out),
            (None, Some(extra)) if extra.is_object() => undeclared(v, extra, root, &path, out),
            _ => out.push(path),
        }
    }
}

/// Every key of `written` is a property of the schema `squeal schema FORMAT` prints.
fn declared_by_schema(format: &str, written: &Value) {
    let schema: Value = serde_json::from_slice(&run(&["schema", format])).unwrap();
    let mut missing = Vec::new();
    undeclared(written, &schema, &schema, "$", &mut missing);
    assert!(
        missing.is_empty(),
        "keys not in `squeal schema {format}`: {missing:?}"
    );
}

#[test]
fn sweep_summary_round_trips_and_matches_its_schema() {
    let dir = temp("sweep");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    run(&[
        "sweep",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--tones",
        "1500,2500",
        "--no-figures",
    ]);
    let written = round_trips::<StudySummary>(&out.join("summary.json"));
    assert!(
        !written["unstable"].as_array().unwrap().is_empty() && written["tones"].is_object(),
        "the test study must squeal and compare tones, so that those keys are checked"
    );
    declared_by_schema("summary", &written);
    // The schema names what it does not declare: the checker can fail.
    let mut extra = written.clone();
    extra["unstable"][0]["no_such_key"] = json!(1);
    let schema: Value = serde_json::from_slice(&run(&["schema", "summary"])).unwrap();
    let mut missing = Vec::new();
    undeclared(&extra, &schema, &schema, "$", &mut missing);
    assert_eq!(missing, ["$.unstable[0].no_such_key"]);
}

#[test]
fn damping_report_round_trips_and_matches_its_schema() {
    let dir = temp("damping");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    run(&[
        "damping",
        &sc,
        "--out",
        out.to_str().unwrap(),
        "--mode",
        "1420:20",
    ]);
    let written = round_trips::<DampingReport>(&out.join("damping.json"));
    declared_by_schema("damping", &written);
}

#[test]
fn case_summary_round_trips_and_matches_its_schema() {
    let dir = temp("simulate");
    let sc = write_scenario(&dir, &scenario());
    let out = dir.join("out");
    run(&[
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
    let written = round_trips::<CaseSummary>(&out.join("case-1").join("summary.json"));
    declared_by_schema("case-summary", &written);
}
