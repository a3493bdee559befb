//! `squeal simulate [SCENARIO] --out DIR [--case N | --cases 0,3,7 | --from-sweep DIR]
//! [--duration S]`: cases of a scenario integrated in time with the nonlinear contact laws
//! (`squeal-time`): which of the possible squeal frequencies really grow, the tone that wins,
//! its limit-cycle amplitude and the radiated sound level.
//!
//! Without a case option the nominal case (every distribution at its mean) runs. Per case,
//! in `DIR/case-N/` (`DIR/nominal/`): `time_history.csv`, `spectrum.csv` and `sound.csv`
//! (analysis window), `spectrogram.csv`, `summary.json`, and figures (time history,
//! spectrograms). `DIR/summary.json` and `DIR/cases.csv` summarise all cases: the winning
//! tone of each, its amplitude and level, and the tones grouped over the cases. Every JSON
//! file records the scenario, its SHA-256, the program version and the seed.

use crate::{flags, plots, progress, scenario_source};
use anyhow::{Context, Result, bail};
use serde_json::{Value, json};
use squeal_loop::scenario::ranges;
use squeal_loop::{Study, analyse};
use squeal_time::{
    CaseReport, ContactModel, RadiationParams, ReportParams, Simulation, SimulationParams,
    SpectrogramParams, TimeDomain, write_spectra_csv,
};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `squeal simulate`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    /// One case of the scenario's Monte Carlo (0-based). Without --case, --cases or
    /// --from-sweep: the nominal case.
    #[arg(long, conflicts_with_all = ["cases", "from_sweep"])]
    case: Option<i64>,
    /// Several cases, comma-separated (e.g. `0,3,7`), each 0 to 9 999 999.
    #[arg(long, value_delimiter = ',', conflicts_with = "from_sweep")]
    cases: Vec<i64>,
    /// The cases with possible squeal of a `squeal sweep` output folder (its summary.json,
    /// made from the same scenario: the hashes must agree; its seed is used).
    #[arg(long)]
    from_sweep: Option<PathBuf>,
    /// At most this many cases from --from-sweep (the first, in case order), 1 to 10 000 000.
    #[arg(long, default_value_t = 20)]
    max_cases: i64,
    /// Seed (overrides the scenario's; the drawn cases depend on it).
    #[arg(long)]
    seed: Option<u64>,
    /// Simulated time per case, s, in (0, 1000] and at most 1e9 time steps.
    #[arg(long, default_value_t = 0.5)]
    duration: f64,
    /// Time step, s (default: 1/(20 f_max) with the scenario's frequency_hz.max); at most
    /// 1/(4 f_max) (and 0.01 s), so that the highest frequency analysed is resolved.
    #[arg(long)]
    time_step: Option<f64>,
    /// Use the loop's linearised contact law (K, H, k_H) instead of Hertz + FASTSIM.
    #[arg(long)]
    linear: bool,
    /// Initial contact velocity of each mode, m/s.
    #[arg(long, default_value_t = 1e-4)]
    perturbation: f64,
    /// Wheel radius for the radiation model, m.
    #[arg(long, default_value_t = 0.34)]
    wheel_radius: f64,
    /// Receiver distance from the wheel, m.
    #[arg(long, default_value_t = 7.5)]
    receiver_distance: f64,
    /// Receiver height above the rail head, m.
    #[arg(long, default_value_t = 1.2)]
    receiver_height: f64,
    /// Skip the figures.
    #[arg(long)]
    no_figures: bool,
}

/// Which cases to run: `None` is the nominal case.
fn selected_cases(args: &Args, source: &scenario_source::Source) -> Result<Vec<Option<usize>>> {
    if let Some(c) = args.case {
        return Ok(vec![Some(flags::whole("--case", c, &flags::CASE_INDEX)?)]);
    }
    if !args.cases.is_empty() {
        return args
            .cases
            .iter()
            .map(|&c| flags::whole("--cases", c, &flags::CASE_INDEX).map(Some))
            .collect();
    }
    let Some(dir) = &args.from_sweep else {
        return Ok(vec![None]);
    };
    let max_cases = flags::whole("--max-cases", args.max_cases, &ranges::CASES)?;
    let path = dir.join("summary.json");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let summary: Value =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
    let hash = crate::provenance::sha256_hex(source.text.as_bytes());
    if summary["scenario_sha256"].as_str() != Some(hash.as_str()) {
        bail!(
            "--from-sweep: {} was made from another scenario (scenario_sha256 {} here, {} there)",
            path.display(),
            hash,
            summary["scenario_sha256"].as_str().unwrap_or("none")
        );
    }
    let mut cases: Vec<usize> = summary["unstable"]
        .as_array()
        .map(|u| {
            u.iter()
                .filter_map(|x| x["case"].as_u64().map(|c| c as usize))
                .collect()
        })
        .unwrap_or_default();
    cases.sort_unstable();
    cases.dedup();
    cases.truncate(max_cases);
    if cases.is_empty() {
        bail!(
            "--from-sweep: {} lists no case with possible squeal",
            path.display()
        );
    }
    Ok(cases.into_iter().map(Some).collect())
}

/// The seed: `--seed`, or the sweep's with --from-sweep (the two must agree if both given).
fn seed(args: &Args) -> Result<Option<u64>> {
    let Some(dir) = &args.from_sweep else {
        return Ok(args.seed);
    };
    flags::whole("--max-cases", args.max_cases, &ranges::CASES)?;
    let path = dir.join("summary.json");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let summary: Value =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
    let sweep_seed = summary["seed"]
        .as_u64()
        .with_context(|| format!("{}: no seed", path.display()))?;
    match args.seed {
        Some(s) if s != sweep_seed => {
            bail!(
                "--seed {s} disagrees with the sweep's seed {sweep_seed} ({})",
                path.display()
            )
        }
        _ => Ok(Some(sweep_seed)),
    }
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let source = args.input.open(seed(args)?, None)?;
    let scenario = &source.scenario;
    let cases = selected_cases(args, &source)?;
    let f = scenario.file.frequency_hz;
    let study = Study::new(scenario)?;
    study.check_nominal()?;
    let params = SimulationParams {
        duration_s: args.duration,
        time_step_s: args.time_step,
        contact: if args.linear {
            ContactModel::Linearised
        } else {
            ContactModel::Nonlinear
        },
        perturbation_m_s: args.perturbation,
        ..SimulationParams::default()
    };
    let td = TimeDomain::new(scenario, params)?;
    let report_params = ReportParams {
        band_hz: [f.min, f.max],
        radiation: RadiationParams {
            wheel_radius_m: args.wheel_radius,
            receiver_distance_m: args.receiver_distance,
            receiver_height_m: args.receiver_height,
            ..RadiationParams::default()
        },
        ..ReportParams::default()
    };
    let bar = progress::bar((td.steps() * cases.len()) as u64, "steps");
    let mut rows = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let (input, drawn) = match case {
            Some(c) => scenario.case(*c)?,
            None => scenario.nominal()?,
        };
        let label = case.map_or("nominal".to_owned(), |c| format!("case-{c}"));
        let model = study
            .model(&input)
            .with_context(|| format!("{label}: preparing the case"))?;
        let analysis = analyse(&model, f.min, f.max, &scenario.analysis)?;
        let base = (k * td.steps()) as u64;
        let sim = td
            .simulate(&model, &mut |done, _| bar.set_position(base + done as u64))
            .with_context(|| format!("{label}: simulating"))?;
        let report = sim.report(&analysis.unstable, &report_params)?;
        let dir = args.input.out.join(&label);
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        write_case(
            &dir,
            &source,
            *case,
            &drawn,
            &sim,
            &report,
            &td,
            &report_params,
        )?;
        if !args.no_figures {
            plots::simulation(&dir, &label, &sim)?;
        }
        rows.push((*case, report));
    }
    bar.finish_and_clear();
    let summary = source.record(
        "squeal-simulate/1",
        json!({
            "contact_law": if args.linear { "linearised" } else { "nonlinear" },
            "duration_s": args.duration,
            "time_step_s": td.time_step_s(),
            "rail": td.rail().map(|r| r.report()),
            "cases": rows.iter().map(|(c, r)| case_row(*c, r)).collect::<Vec<_>>(),
            "tones": tones(&rows),
        }),
    );
    write(
        &args.input.out.join("summary.json"),
        &(serde_json::to_string_pretty(&summary)? + "\n"),
    )?;
    write(&args.input.out.join("cases.csv"), &cases_csv(&rows))?;
    for (c, r) in &rows {
        let label = c.map_or("nominal".to_owned(), |c| format!("case {c}"));
        match &r.dominant_tone {
            Some(t) => eprintln!(
                "{label}: {:.0} Hz{}, {:.3} m/s axial, {:.3} m/s radial, {:.1} dB(A) at {} m; {} of {} predicted frequencies grew",
                t.frequency_hz,
                if t.limit_cycle {
                    " (limit cycle)"
                } else if t.growth_rate_per_s > 0.0 {
                    " (still growing)"
                } else {
                    " (decaying)"
                },
                t.axial_rms_m_s,
                t.radial_rms_m_s,
                r.sound.spl_dba,
                r.sound.receiver_distance_m,
                r.crossings.iter().filter(|x| x.grew).count(),
                r.crossings.len()
            ),
            None => eprintln!("{label}: no vibration"),
        }
    }
    eprintln!("results in {}", args.input.out.display());
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

fn create(path: &Path) -> Result<std::io::BufWriter<std::fs::File>> {
    let f = std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    Ok(std::io::BufWriter::new(f))
}

/// The files of one case.
#[allow(clippy::too_many_arguments)]
fn write_case(
    dir: &Path,
    source: &scenario_source::Source,
    case: Option<usize>,
    drawn: &[(String, f64)],
    sim: &Simulation,
    report: &CaseReport,
    td: &TimeDomain,
    report_params: &ReportParams,
) -> Result<()> {
    let f_max = report_params.band_hz[1];
    let mut w = create(&dir.join("time_history.csv"))?;
    sim.write_time_history_csv(&mut w)?;
    w.flush()?;
    let (t0, t1) = sim.analysis_window();
    let (axial, radial) = sim.spectra(t0, t1);
    let mut w = create(&dir.join("spectrum.csv"))?;
    write_spectra_csv(&mut w, &axial, &radial, 1.25 * f_max)?;
    w.flush()?;
    let sg = sim.spectrogram(&SpectrogramParams {
        max_frequency_hz: 1.25 * f_max,
        ..SpectrogramParams::default()
    });
    let mut w = create(&dir.join("spectrogram.csv"))?;
    sg.write_csv(&mut w)?;
    w.flush()?;
    let sound = sim.sound(&report_params.radiation)?;
    let mut w = create(&dir.join("sound.csv"))?;
    sound.write_csv(&mut w, 1.25 * f_max)?;
    w.flush()?;
    let body = json!({
        "case": case.map_or(json!("nominal"), |c| json!(c)),
        "drawn": drawn.iter().map(|(p, v)| json!({ "path": p, "value": v })).collect::<Vec<_>>(),
        "contact_law": match td.params().contact { ContactModel::Linearised => "linearised", _ => "nonlinear" },
        "perturbation_m_s": td.params().perturbation_m_s,
        "files": {
            "time_history": "time_history.csv",
            "spectrum": "spectrum.csv (analysis window; mean square per line, levels dB re 1e-9 m/s)",
            "spectrogram": "spectrogram.csv (point-0 axial uy and radial uz, dB re 1e-9 m/s)",
            "sound": "sound.csv (analysis window)",
        },
        "report": report,
    });
    write(
        &dir.join("summary.json"),
        &(serde_json::to_string_pretty(&source.record("squeal-simulate-case/1", body))? + "\n"),
    )
}

/// One case in the overall summary.
fn case_row(case: Option<usize>, r: &CaseReport) -> Value {
    json!({
        "case": case.map_or(json!("nominal"), |c| json!(c)),
        "dominant_hz": r.dominant_tone.map(|t| t.frequency_hz),
        "axial_rms_m_s": r.dominant_tone.map(|t| t.axial_rms_m_s),
        "radial_rms_m_s": r.dominant_tone.map(|t| t.radial_rms_m_s),
        "limit_cycle": r.dominant_tone.map(|t| t.limit_cycle),
        "growth_rate_per_s": r.dominant_tone.map(|t| t.growth_rate_per_s),
        "spl_db": r.sound.spl_db,
        "spl_dba": r.sound.spl_dba,
        "sound_power_level_db": r.sound.power_level_db,
        "crossings": r.crossings,
        "energy_relative_residual": r.energy_relative_residual,
    })
}

/// The winning tones grouped over the cases (within 3 % of each other): how often each wins
/// and its mean A-weighted level.
fn tones(rows: &[(Option<usize>, CaseReport)]) -> Vec<Value> {
    let mut groups: Vec<(f64, Vec<f64>)> = Vec::new();
    for (_, r) in rows {
        let Some(t) = r.dominant_tone else { continue };
        match groups
            .iter_mut()
            .find(|(f, _)| (t.frequency_hz / *f - 1.0).abs() < 0.03)
        {
            Some((_, levels)) => levels.push(r.sound.spl_dba),
            None => groups.push((t.frequency_hz, vec![r.sound.spl_dba])),
        }
    }
    groups.sort_by_key(|g| std::cmp::Reverse(g.1.len()));
    groups
        .iter()
        .map(|(f, levels)| {
            // Energy mean of the levels.
            let mean = 10.0
                * (levels.iter().map(|l| 10f64.powf(l / 10.0)).sum::<f64>() / levels.len() as f64)
                    .log10();
            json!({ "frequency_hz": f, "cases_won": levels.len(), "mean_spl_dba": mean })
        })
        .collect()
}

fn cases_csv(rows: &[(Option<usize>, CaseReport)]) -> String {
    let mut s = String::from(
        "case,dominant_hz,axial_rms_m_s,radial_rms_m_s,limit_cycle,spl_db,spl_dba,predicted,grew,grew_hz\n",
    );
    for (c, r) in rows {
        let t = r.dominant_tone;
        let grew: Vec<String> = r
            .crossings
            .iter()
            .filter(|x| x.grew)
            .map(|x| format!("{:.1}", x.frequency_hz))
            .collect();
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.2},{:.2},{},{},{}",
            c.map_or("nominal".to_owned(), |c| c.to_string()),
            t.map_or(String::new(), |t| format!("{:.2}", t.frequency_hz)),
            t.map_or(String::new(), |t| format!("{:e}", t.axial_rms_m_s)),
            t.map_or(String::new(), |t| format!("{:e}", t.radial_rms_m_s)),
            t.map_or(String::new(), |t| t.limit_cycle.to_string()),
            r.sound.spl_db,
            r.sound.spl_dba,
            r.crossings.len(),
            grew.len(),
            grew.join(";")
        );
    }
    s
}
