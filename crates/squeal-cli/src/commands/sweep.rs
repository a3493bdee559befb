//! `squeal sweep [SCENARIO] --out DIR`: the Monte Carlo of a scenario (the main job).

use crate::{plots, progress, scenario_source};
use anyhow::{Context, Result};
use serde_json::{Value, json};
use squeal_loop::scenario::{Range, ranges};
use squeal_loop::{CaseRecord, Study, band_occurrence, mode_occurrence, tone_occurrence};
use std::fmt::Write as _;
use std::time::Instant;

/// Arguments of `squeal sweep`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    #[command(flatten)]
    draws: scenario_source::Draws,
    /// Tones to compare with (Hz, comma-separated, each in [1, 20000]), e.g. measured squeal tones; the summary
    /// gains the fraction of cases squealing within `--tone-tolerance` of each.
    #[arg(long, value_delimiter = ',')]
    tones: Vec<f64>,
    /// Relative tolerance for `--tones`, in (0, 1).
    #[arg(long, default_value_t = 0.05)]
    tone_tolerance: f64,
    /// Skip the figures (Fig. 4 analogue and occurrence histogram, SVG and PNG).
    #[arg(long)]
    no_figures: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    for &t in &args.tones {
        ranges::FREQUENCY_HZ.check("--tones", t)?;
    }
    Range::between(0.0, false, 1.0, false, "").check("--tone-tolerance", args.tone_tolerance)?;
    let threads = args.draws.threads()?;
    let source = args.input.open(args.draws.seed, args.draws.cases()?)?;
    let scenario = &source.scenario;
    let cases = scenario.file.cases;
    let start = Instant::now();
    let study = Study::new(scenario)?;
    let bar = progress::bar(cases as u64, "cases");
    let records = study.run(cases, threads, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();

    let mut summary = summary(&source, &records, elapsed);
    if !args.tones.is_empty() {
        let tones = tone_occurrence(&records, &args.tones, args.tone_tolerance);
        summary["tones"] = json!({
            "relative_tolerance": args.tone_tolerance,
            "occurrence": tones.iter().map(|t| json!({ "tone_hz": t.tone_hz, "cases": t.cases, "fraction": t.fraction })).collect::<Vec<_>>(),
        });
    }
    write(
        &args.input.out.join("summary.json"),
        &(serde_json::to_string_pretty(&summary)? + "\n"),
    )?;
    write(
        &args.input.out.join("unstable.csv"),
        &unstable_csv(&records),
    )?;
    write(&args.input.out.join("cases.csv"), &cases_csv(&records))?;
    if !args.no_figures {
        let (input, _) = scenario.nominal()?;
        let model = study.model(&input)?;
        let band = scenario.file.frequency_hz;
        let grid = squeal_loop::frequency_grid(band.min, band.max, 800, scenario.wheel.modes());
        plots::sweep(
            &args.input.out,
            &scenario.file.name,
            &records,
            &model,
            &grid,
            &args.tones,
        )?;
    }
    let with_squeal = summary["cases_with_squeal"].as_u64().unwrap_or(0);
    print!("{}", mode_table(&summary));
    eprintln!(
        "{}: {cases} cases, {with_squeal} with possible squeal ({:.0} %), {} unstable frequencies, {:.2} s; results in {}",
        scenario.file.name,
        100.0 * with_squeal as f64 / cases as f64,
        summary["unstable"].as_array().map_or(0, Vec::len),
        elapsed,
        args.input.out.display()
    );
    Ok(())
}

fn write(path: &std::path::Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// Occurrence per wheel mode (and near given tones), for people.
fn mode_table(summary: &Value) -> String {
    let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let mut t = format!(
        "{:>9}  {:<16} {:>3}  {:>7}  {:>9}  {:>9}  {:>9}  {:>9}\n",
        "mode Hz", "family", "n", "cases %", "mean Hz", "min Hz", "median Hz", "max Hz"
    );
    for m in summary["occurrence_by_mode"]
        .as_array()
        .into_iter()
        .flatten()
    {
        let r = &m["squeal_hz_range"];
        let _ = writeln!(
            t,
            "{:>9.1}  {:<16} {:>3}  {:>7.1}  {:>9.1}  {:>9.1}  {:>9.1}  {:>9.1}",
            num(&m["mode_hz"]),
            m["family"].as_str().unwrap_or("?"),
            m["nodal_diameters"].as_u64().unwrap_or(0),
            100.0 * num(&m["fraction"]),
            num(&m["mean_squeal_hz"]),
            num(&r[0]),
            num(&r[1]),
            num(&r[2]),
        );
    }
    if let Some(tones) = summary["tones"]["occurrence"].as_array() {
        let tol = 100.0 * num(&summary["tones"]["relative_tolerance"]);
        let _ = writeln!(
            t,
            "\n{:>9}  {:>7}   (cases squealing within {tol} % of the tone)",
            "tone Hz", "cases %"
        );
        for tone in tones {
            let _ = writeln!(
                t,
                "{:>9.1}  {:>7.1}",
                num(&tone["tone_hz"]),
                100.0 * num(&tone["fraction"])
            );
        }
    }
    t
}

fn summary(source: &scenario_source::Source, records: &[CaseRecord], elapsed_s: f64) -> Value {
    let s = &source.scenario;
    let f = s.file.frequency_hz;
    let modes = s.wheel.modes();
    let mode_hz: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
    let unstable: Vec<Value> = records
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().map(|a| (r.index, a)))
        .flat_map(|(case, a)| {
            a.unstable.iter().map(move |u| {
                json!({
                    "case": case,
                    "frequency_hz": u.frequency_hz,
                    "re_lambda": u.re_lambda,
                    "sense": u.sense,
                    "mode_index": u.mode.map(|m| m.index),
                    "mode_hz": u.mode.map(|m| m.frequency_hz),
                    "mode_share": u.mode.map(|m| m.share),
                })
            })
        })
        .collect();
    let with_squeal = records
        .iter()
        .filter(|r| r.outcome.as_ref().is_ok_and(|a| !a.unstable.is_empty()))
        .count();
    let failed: Vec<Value> = records
        .iter()
        .filter_map(|r| {
            r.outcome
                .as_ref()
                .err()
                .map(|e| json!({ "case": r.index, "error": e }))
        })
        .collect();
    let occurrence: Vec<Value> = band_occurrence(records, f.min, f.max)
        .iter()
        .map(|b| json!({ "centre_hz": b.centre_hz, "band_hz": b.band_hz, "cases": b.cases, "fraction": b.fraction }))
        .collect();
    let by_mode: Vec<Value> = mode_occurrence(records, &mode_hz)
        .iter()
        .map(|m| {
            let mode = &modes[m.mode_index];
            json!({
                "mode_index": m.mode_index,
                "mode_hz": m.mode_hz,
                "family": mode.family,
                "nodal_diameters": mode.nodal_diameters,
                "member": mode.member,
                "cases": m.cases,
                "fraction": m.fraction,
                "mean_squeal_hz": m.mean_squeal_hz,
                "squeal_hz_range": m.squeal_hz_range,
            })
        })
        .collect();
    let mut dropped = serde_json::Map::new();
    for r in records {
        for name in &r.dropped {
            let n = dropped.get(name).and_then(Value::as_u64).unwrap_or(0);
            dropped.insert(name.clone(), json!(n + 1));
        }
    }
    let closed_loop: Vec<Value> = records
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().and_then(|a| a.closed_loop.as_ref()).map(|p| (r.index, p)))
        .flat_map(|(case, poles)| {
            poles.iter().filter(|p| p.growth_rate_per_s > 0.0).map(move |p| {
                json!({ "case": case, "frequency_hz": p.frequency_hz, "growth_rate_per_s": p.growth_rate_per_s })
            })
        })
        .collect();
    let evaluations: usize = records
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok())
        .map(|a| a.evaluations)
        .sum();
    let truncated = records
        .iter()
        .filter(|r| r.outcome.as_ref().is_ok_and(|a| a.truncated))
        .count();
    let a = &s.analysis;
    let mut out = source.record(
        "squeal-sweep-summary/1",
        json!({
        "cases": records.len(),
        "cases_with_squeal": with_squeal,
        "cases_failed": failed.len(),
        "frequency_hz": { "min": f.min, "max": f.max },
        "unstable": unstable,
        "occurrence": occurrence,
        "occurrence_by_mode": by_mode,
        "dropped_contacts": dropped,
        "failed": failed,
        "analysis": {
            "min_normal_force_n": a.min_normal_force_n,
            "points_per_decade": a.scan.points_per_decade,
            "max_relative_change": a.scan.max_relative_change,
            "frequency_tolerance_hz": a.scan.frequency_tolerance_hz,
            "evaluations": evaluations,
            "cases_truncated": truncated,
        },
        "elapsed_s": elapsed_s,
        }),
    );
    if records
        .iter()
        .any(|r| r.outcome.as_ref().is_ok_and(|a| a.closed_loop.is_some()))
    {
        out["closed_loop_unstable_poles"] = json!(closed_loop);
    }
    out
}

fn unstable_csv(records: &[CaseRecord]) -> String {
    let mut s = String::from("case,frequency_hz,re_lambda,sense,mode_index,mode_hz,mode_share\n");
    for r in records {
        let Ok(a) = &r.outcome else { continue };
        for u in &a.unstable {
            let (mi, mh, ms) = match u.mode {
                Some(m) => (
                    m.index.to_string(),
                    format!("{}", m.frequency_hz),
                    format!("{}", m.share),
                ),
                None => (String::new(), String::new(), String::new()),
            };
            let _ = writeln!(
                s,
                "{},{},{},{},{mi},{mh},{ms}",
                r.index, u.frequency_hz, u.re_lambda, u.sense
            );
        }
    }
    s
}

fn cases_csv(records: &[CaseRecord]) -> String {
    let columns: Vec<&str> = records
        .iter()
        .find(|r| !r.drawn.is_empty())
        .map_or(Vec::new(), |r| {
            r.drawn.iter().map(|d| d.0.as_str()).collect()
        });
    let mut s = String::from("case");
    for c in &columns {
        s.push(',');
        s.push_str(c);
    }
    s.push_str(",dropped_contacts,unstable_frequencies,error\n");
    for r in records {
        let _ = write!(s, "{}", r.index);
        for c in &columns {
            let v = r
                .drawn
                .iter()
                .find(|d| d.0 == *c)
                .map_or(String::new(), |d| format!("{}", d.1));
            let _ = write!(s, ",{v}");
        }
        let (n, err) = match &r.outcome {
            Ok(a) => (a.unstable.len().to_string(), String::new()),
            Err(e) => (String::new(), format!("\"{}\"", e.replace('"', "'"))),
        };
        let _ = writeln!(s, ",{},{n},{err}", r.dropped.join(";"));
    }
    s
}
