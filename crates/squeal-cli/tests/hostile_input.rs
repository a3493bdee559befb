//! Hostile input, in process: every fixture mutated leaf by leaf (NaN as text, ±1e308, 0, −1,
//! 1e-308, wrong types, removed keys, truncated text) through the same checking code the
//! commands run (`squeal creep`, `validate`'s nominal check, `wheel-fe`'s section and mesh).
//! Each input must end in time, without a panic, in either a finite result or a one-line
//! error naming the JSON path of what was changed.
//!
//! JSON has no NaN or infinity (RFC 8259, sect. 6): serde_json reads `±1e400` (the text an
//! infinity would be written as) as an error and `"NaN"` is a string, so both reach the
//! parser's checks; ±1e308 stand for the overflow.

use serde_json::Value;
use squeal_loop::Study;
use squeal_loop::scenario::{CreepInput, Scenario};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::time::{Duration, Instant};

/// Per input: generous against a loaded 2-core machine (the slowest, a scenario's nominal
/// linearisation with its rail table, takes ~50 ms alone).
const TIME_LIMIT: Duration = Duration::from_secs(5);

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn fixture(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap()
}

/// Placeholders replaced in the text by `1e400` and `-1e400`, the JSON spellings of ±inf
/// (serde_json refuses them as out of range).
const POS_INF: &str = "@+inf@";
const NEG_INF: &str = "@-inf@";

/// A mutation: the changed text and the path the error must name (None: any one-line error).
struct Mutation {
    what: String,
    text: String,
    path: Option<String>,
}

/// Every path of `v` in the error messages' notation (`a.b[2].c`), with its value.
fn leaves(v: &Value, path: &str, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(m) => {
            for (k, c) in m {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                out.push((p.clone(), c.clone()));
                leaves(c, &p, out);
            }
        }
        Value::Array(a) => {
            for (i, c) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                out.push((p.clone(), c.clone()));
                leaves(c, &p, out);
            }
        }
        _ => {}
    }
}

/// The value at `path` in `v`, mutable, via the parent and the last step.
fn edit(v: &mut Value, path: &str, f: &mut dyn FnMut(&mut Value, &Step)) {
    let steps = parse(path);
    let (last, parents) = steps.split_last().unwrap();
    let mut cur = v;
    for s in parents {
        cur = match s {
            Step::Key(k) => cur.get_mut(k.as_str()).unwrap(),
            Step::Index(i) => cur.get_mut(*i).unwrap(),
        };
    }
    f(cur, last);
}

enum Step {
    Key(String),
    Index(usize),
}

fn parse(path: &str) -> Vec<Step> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, rest) = part.split_once('[').map_or((part, ""), |(k, r)| (k, r));
        if !key.is_empty() {
            out.push(Step::Key(key.to_owned()));
        }
        for idx in rest.split('[') {
            if let Some(n) = idx.strip_suffix(']') {
                out.push(Step::Index(n.parse().unwrap()));
            }
        }
    }
    out
}

fn mutations(text: &str) -> Vec<Mutation> {
    let original: Value = serde_json::from_str(text).unwrap();
    let mut all = Vec::new();
    leaves(&original, "", &mut all);
    let mut out = Vec::new();
    let mut push = |what: String, v: &Value, path: Option<String>| {
        let text = serde_json::to_string(v).unwrap();
        out.push(Mutation {
            what,
            text: text
                .replace(&format!("\"{POS_INF}\""), "1e400")
                .replace(&format!("\"{NEG_INF}\""), "-1e400"),
            path,
        });
    };
    for (path, value) in &all {
        let replacements: Vec<(String, Value)> = if value.is_number() {
            vec![
                ("\"NaN\"".into(), Value::from("NaN")),
                ("1e400 (+inf)".into(), Value::from(POS_INF)),
                ("-1e400 (-inf)".into(), Value::from(NEG_INF)),
                ("1e308".into(), Value::from(1e308)),
                ("-1e308".into(), Value::from(-1e308)),
                ("0".into(), Value::from(0.0)),
                ("-1".into(), Value::from(-1.0)),
                ("1e-308".into(), Value::from(1e-308)),
            ]
        } else {
            vec![
                ("a number".into(), Value::from(3.5)),
                ("a list".into(), Value::Array(vec![])),
            ]
        };
        for (label, r) in replacements {
            let mut v = original.clone();
            edit(&mut v, path, &mut |parent, step| match step {
                Step::Key(k) => parent[k.as_str()] = r.clone(),
                Step::Index(i) => parent[*i] = r.clone(),
            });
            push(format!("{path} = {label}"), &v, Some(path.clone()));
        }
        if let Some(Step::Key(k)) = parse(path).last() {
            let mut v = original.clone();
            edit(&mut v, path, &mut |parent, _| {
                parent.as_object_mut().unwrap().remove(k.as_str());
            });
            // The error names the object that misses the key.
            let parent = path.strip_suffix(k.as_str()).unwrap_or("");
            let parent = parent.strip_suffix('.').unwrap_or(parent);
            let expect = if parent.is_empty() {
                k.clone()
            } else {
                parent.to_owned()
            };
            push(format!("{path} removed"), &v, Some(expect));
        }
    }
    for cut in (1..10).map(|i| i * text.len() / 10) {
        let cut = (0..=cut).rev().find(|&c| text.is_char_boundary(c)).unwrap();
        out.push(Mutation {
            what: format!("truncated at byte {cut}"),
            text: text[..cut].to_owned(),
            path: None,
        });
    }
    out
}

/// What one mutation gave: accepted, or refused; and what is wrong with the outcome.
fn try_one(
    m: &Mutation,
    tagged: &[&str],
    check: &(dyn Fn(&str) -> Result<(), String> + Sync),
) -> (bool, Vec<String>) {
    let mut failures = Vec::new();
    let start = Instant::now();
    let result = catch_unwind(AssertUnwindSafe(|| check(&m.text)));
    let elapsed = start.elapsed();
    if elapsed > TIME_LIMIT {
        failures.push(format!("{}: took {elapsed:?}", m.what));
    }
    let accepted = match result {
        Err(_) => {
            failures.push(format!("{}: panicked", m.what));
            false
        }
        Ok(Ok(())) => true,
        Ok(Err(e)) => {
            if e.contains('\n') {
                failures.push(format!("{}: message on several lines: {e}", m.what));
            }
            if let Some(p) = &m.path
                && !names(&e, p, tagged)
            {
                failures.push(format!("{}: message does not name `{p}`: {e}", m.what));
            }
            false
        }
    };
    (accepted, failures)
}

/// Runs `check` on every mutation of `text` (on two threads: the machine's cores); returns
/// (accepted, refused).
fn run_suite(
    name: &str,
    text: &str,
    tagged: &[&str],
    check: &(dyn Fn(&str) -> Result<(), String> + Sync),
) -> (usize, usize) {
    let all = mutations(text);
    let results: Vec<(bool, Vec<String>)> = std::thread::scope(|scope| {
        let workers: Vec<_> = all
            .chunks(all.len().div_ceil(2).max(1))
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|m| try_one(m, tagged, check))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap())
            .collect()
    });
    let ok = results.iter().filter(|r| r.0).count();
    let failures: Vec<String> = results.into_iter().flat_map(|r| r.1).collect();
    assert!(
        failures.is_empty(),
        "{name}: {} of {} inputs failed:\n{}",
        failures.len(),
        all.len(),
        failures.join("\n")
    );
    (ok, all.len() - ok)
}

/// Objects whose inner paths serde cannot report: an internally tagged enum buffers its
/// content before choosing the variant, so a wrong type inside is reported at the enum's
/// own path. The scenario's `friction` and `track` and a section's `geometry` are read again
/// as their variant to name the key inside; a wheel section's `damping` (tagged by `"rule"`)
/// is not yet, and its messages must name `damping`.
const TAGGED_SECTION: &[&str] = &["damping"];

/// Whether `message` names `path`: the whole path; for a value the parser refused inside a
/// distribution or an array, the path up to the last key; for a derived quantity (a Hertz
/// curvature), the path's first step and its last key; inside a tagged enum, the enum.
fn names(message: &str, path: &str, tagged: &[&str]) -> bool {
    if message.contains(path) {
        return true;
    }
    let up_to_key = path.trim_end_matches(|c: char| c == ']' || c == '[' || c.is_ascii_digit());
    if !up_to_key.is_empty() && message.contains(up_to_key) {
        return true;
    }
    let first = path.split('.').next().unwrap_or(path);
    let last = up_to_key.rsplit('.').next().unwrap_or(path);
    if message.starts_with(first) && message.contains(last) {
        return true;
    }
    tagged.iter().any(|t| {
        path.find(t)
            .is_some_and(|at| message.contains(&path[..at + t.len()]))
    })
}

fn finite(xs: &[f64], what: &str) -> Result<(), String> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!("accepted, but {what} is not finite: {xs:?}"))
    }
}

/// `squeal creep`'s path: parse, check, Hertz + FASTSIM and the linearisation.
fn creep(text: &str) -> Result<(), String> {
    let spec = CreepInput::from_json(text).map_err(|e| e.to_string())?;
    let p = spec.resolve().map_err(|e| e.to_string())?;
    let lin = p
        .law
        .linearise(&p.creepage, p.normal_force_n, p.speed_m_s)
        .map_err(|e| e.to_string())?;
    let s = lin.state;
    finite(
        &[
            s.hertz.semi_axis_a_m,
            s.hertz.semi_axis_b_m,
            s.hertz.stiffness_n_per_m,
            s.mu,
            s.force.x_n,
            s.force.y_n,
            s.force.spin_moment_nm,
        ],
        "the creep result",
    )?;
    finite(lin.k.as_flattened(), "K")?;
    finite(&lin.h, "H")
}

#[test]
fn creep_inputs() {
    for f in [
        "fixtures/creep/tread.json",
        "fixtures/creep/flange-back.json",
    ] {
        let text = fixture(f);
        assert!(creep(&text).is_ok(), "{f} itself must pass");
        let (ok, refused) = run_suite(f, &text, &[], &creep);
        assert!(refused > ok, "{f}: {ok} accepted, {refused} refused");
    }
}

#[test]
fn scenario_inputs() {
    let base = root().join("fixtures/curve18m");
    let check = |text: &str| -> Result<(), String> {
        let s = Scenario::from_json(text, &base).map_err(|e| e.to_string())?;
        let study = Study::new(&s).map_err(|e| e.to_string())?;
        let (input, _) = s.nominal().map_err(|e| e.to_string())?;
        let model = study.model(&input).map_err(|e| e.to_string())?;
        for a in model.active() {
            let l = &a.linearisation;
            finite(l.k.as_flattened(), "K")?;
            finite(&l.h, "H")?;
        }
        Ok(())
    };
    let text = fixture("fixtures/curve18m/inner.json");
    assert!(check(&text).is_ok());
    let (ok, refused) = run_suite("inner.json", &text, &[], &check);
    assert!(refused > ok, "{ok} accepted, {refused} refused");
}

#[test]
fn wheel_section_inputs() {
    let check = |text: &str| -> Result<(), String> {
        let s = wheel_fe::Section::from_json_str(text).map_err(|e| e.to_string())?;
        wheel_fe::mesh_blocks(&s.blocks, &s.regions, &s.mesh).map_err(|e| e.to_string())?;
        Ok(())
    };
    let text = fixture("fixtures/curve18m/wheel-section.json");
    assert!(check(&text).is_ok());
    run_suite("wheel-section.json", &text, TAGGED_SECTION, &check);
}

#[test]
fn the_issues_reproductions_are_refused_by_name() {
    let tread: Value = serde_json::from_str(&fixture("fixtures/creep/tread.json")).unwrap();
    for (path, value, named) in [
        (
            "geometry.wheel_rolling_radius_m",
            1e6,
            "wheel_rolling_radius_m",
        ),
        (
            "geometry.wheel_rolling_radius_m",
            1e308,
            "wheel_rolling_radius_m",
        ),
        (
            "geometry.rail_transverse_radius_m",
            1e-300,
            "rail_transverse_radius_m",
        ),
        ("normal_force_n", 1e308, "normal_force_n"),
        ("creepage.x", 1e308, "creepage.x"),
        ("creepage.x", 10.0, "creepage.x"),
        ("creepage.spin_per_m", 1e6, "creepage.spin_per_m"),
        ("speed_m_s", 1e308, "speed_m_s"),
        ("friction.mu_static", 1e308, "friction.mu_static"),
        ("material.young_pa", 1e308, "material.young_pa"),
    ] {
        let mut v = tread.clone();
        edit(&mut v, path, &mut |parent, step| {
            if let Step::Key(k) = step {
                parent[k.as_str()] = Value::from(value);
            }
        });
        let e = creep(&serde_json::to_string(&v).unwrap()).unwrap_err();
        assert!(
            e.starts_with(named) || e.contains(&format!(".{named}")),
            "{path}: {e}"
        );
        assert!(e.contains("allowed range"), "{path}: {e}");
    }
}

#[test]
fn a_normal_speed_that_can_draw_negative_speeds_is_refused() {
    let mut v: Value = serde_json::from_str(&fixture("fixtures/curve18m/inner.json")).unwrap();
    v["speed_m_s"] = serde_json::json!({ "N": [2.75, 1.0] });
    let base = root().join("fixtures/curve18m");
    let e = Scenario::from_json(&v.to_string(), &base)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("speed_m_s.N:"), "{e}");
    v["speed_m_s"] = serde_json::json!({ "N": [2.75, 0.1] });
    assert!(Scenario::from_json(&v.to_string(), &base).is_ok());
}

#[test]
fn overlapping_and_duplicated_blocks_are_refused() {
    let blocks = |extra: &str| {
        format!(
            r#"{{ "schema": "squeal-wheel-section/1", "name": "two blocks", "source": "test",
            "materials": {{ "steel": {{ "young_pa": 2.1e11, "poisson": 0.3, "density_kg_m3": 7850, "loss_factor": 0.0002 }} }},
            "geometry": {{ "kind": "blocks", "regions": [ {{ "name": "web", "material": "steel", "blocks_mm": [
                [[100, 0], [300, 0], [300, 20], [100, 20]], {extra} ] }} ] }},
            "hub": {{ "support": "clamped" }},
            "contact_point": {{ "r_mm": 300, "z_mm": 10, "axial_sign": 1 }},
            "mesh": {{ "element_size_mm": 8, "min_divisions": 2 }},
            "solve": {{ "max_hz": 5000, "max_nodal_diameters": 2 }},
            "damping": {{ "rule": "loss_factor", "floor": 0.0005 }} }}"#
        )
    };
    let mesh = |text: &str| {
        let s = wheel_fe::Section::from_json_str(text).map_err(|e| e.to_string())?;
        wheel_fe::mesh_blocks(&s.blocks, &s.regions, &s.mesh).map_err(|e| e.to_string())
    };
    // Sharing an edge is a valid section; the same block twice, or a block half inside
    // the other, is not.
    mesh(&blocks("[[300, 0], [340, 0], [340, 20], [300, 20]]")).unwrap();
    for extra in [
        "[[100, 0], [300, 0], [300, 20], [100, 20]]",
        "[[200, 0], [400, 0], [400, 20], [200, 20]]",
    ] {
        let e = mesh(&blocks(extra)).unwrap_err();
        assert!(e.contains("overlap"), "{e}");
    }
}

#[test]
fn a_mesh_too_fine_to_solve_is_refused_before_it_is_built() {
    let mut v: Value =
        serde_json::from_str(&fixture("fixtures/curve18m/wheel-section.json")).unwrap();
    v["mesh"]["element_size_mm"] = Value::from(1e-3);
    let start = Instant::now();
    let s = wheel_fe::Section::from_json_str(&v.to_string()).unwrap();
    let e = wheel_fe::mesh_blocks(&s.blocks, &s.regions, &s.mesh).unwrap_err();
    assert!(e.to_string().contains("mesh.element_size_mm"), "{e}");
    assert!(start.elapsed() < Duration::from_secs(1));
}
