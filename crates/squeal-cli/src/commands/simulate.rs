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

use crate::result_set::ResultSet;
use crate::{flags, plots, progress, scenario_source, stdout};
use anyhow::{Context, Result, bail};
use squeal_loop::scenario::ranges;
use squeal_loop::{Study, StudySummary, analyse};
use squeal_time::{
    CaseLabel, CaseReport, CaseSummary, ContactModel, RadiationParams, ReportParams,
    SimulateSummary, Simulation, SimulationParams, SpectrogramParams, TimeDomain, TimeError,
    ToneState, write_spectra_csv,
};
use std::fmt::Write as _;
use std::path::PathBuf;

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

/// The library's parameters set by a flag of `squeal simulate`.
const FLAGS: &[(&str, &str)] = &[
    ("duration_s", "--duration"),
    ("time_step_s", "--time-step"),
    ("perturbation_m_s", "--perturbation"),
    ("radiation.wheel_radius_m", "--wheel-radius"),
    ("radiation.receiver_distance_m", "--receiver-distance"),
    ("radiation.receiver_height_m", "--receiver-height"),
];

/// A range error of the time-domain library named by the flag that set the value. The hub
/// radius has no flag: it must stay below `--wheel-radius`, which is then at fault.
fn named_as_flag(e: TimeError, args: &Args) -> anyhow::Error {
    match e {
        TimeError::Invalid { field, .. } if field == "radiation.hub_radius_m" => {
            TimeError::Invalid {
                field: "--wheel-radius".into(),
                value: args.wheel_radius.to_string(),
                allowed: format!(
                    "above the radiation model's hub radius {} m",
                    RadiationParams::default().hub_radius_m
                ),
            }
            .into()
        }
        TimeError::Invalid {
            field,
            value,
            allowed,
        } => TimeError::Invalid {
            field: FLAGS
                .iter()
                .find(|(f, _)| *f == field)
                .map_or(field, |(_, flag)| (*flag).to_owned()),
            value,
            allowed,
        }
        .into(),
        other => other.into(),
    }
}

/// The `squeal sweep` summary of `--from-sweep`, if given, with its path.
fn sweep_summary(args: &Args) -> Result<Option<(PathBuf, StudySummary)>> {
    let Some(dir) = &args.from_sweep else {
        return Ok(None);
    };
    let path = dir.join("summary.json");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let summary =
        StudySummary::from_json(&text).with_context(|| format!("reading {}", path.display()))?;
    Ok(Some((path, summary)))
}

/// Which cases to run: `None` is the nominal case.
fn selected_cases(
    args: &Args,
    source: &scenario_source::Source,
    sweep: Option<&(PathBuf, StudySummary)>,
) -> Result<Vec<Option<usize>>> {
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
    let Some((path, summary)) = sweep else {
        return Ok(vec![None]);
    };
    let max_cases = flags::whole("--max-cases", args.max_cases, &ranges::CASES)?;
    let hash = source.provenance(StudySummary::SCHEMA).scenario_sha256;
    if summary.provenance.scenario_sha256 != hash {
        bail!(
            "--from-sweep: {} was made from another scenario (scenario_sha256 {} here, {} there)",
            path.display(),
            hash,
            summary.provenance.scenario_sha256
        );
    }
    let mut cases = summary.squealing_cases();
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
fn seed(args: &Args, sweep: Option<&(PathBuf, StudySummary)>) -> Result<Option<u64>> {
    let Some((path, summary)) = sweep else {
        return Ok(args.seed);
    };
    let sweep_seed = summary.provenance.seed;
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
    // The sweep folder is read before the output folder is opened (they may be one).
    let sweep = sweep_summary(args)?;
    let source = scenario_source::load(
        args.input.scenario.as_deref(),
        seed(args, sweep.as_ref())?,
        None,
    )?;
    let scenario = &source.scenario;
    let cases = selected_cases(args, &source, sweep.as_ref())?;
    let mut set = args.input.results(&source)?;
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
        // The seed recorded in the outputs (--seed, the sweep's or the scenario's) draws the
        // perturbation's signs.
        seed: scenario.file.seed,
        ..SimulationParams::default()
    };
    let td = TimeDomain::new(scenario, params).map_err(|e| named_as_flag(e, args))?;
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
    report_params
        .radiation
        .check()
        .map_err(|e| named_as_flag(e, args))?;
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
        write_case(&mut set, &label, &sim, &report_params)?;
        let summary = CaseSummary::new(
            source.provenance(CaseSummary::SCHEMA),
            CaseLabel::from(*case),
            &drawn,
            td.params(),
            report,
        );
        set.write_json(&format!("{label}/summary.json"), &summary)?;
        if !args.no_figures {
            plots::simulation(&mut set, &label, &sim)?;
        }
        rows.push((summary.case, summary.report));
    }
    bar.finish_and_clear();
    let summary = SimulateSummary::new(source.provenance(SimulateSummary::SCHEMA), &td, &rows);
    set.write_json("summary.json", &summary)?;
    set.write_csv("cases.csv", &cases_csv(&rows))?;
    set.finish()?;
    for (c, r) in &rows {
        let label = c
            .index()
            .map_or("nominal".to_owned(), |c| format!("case {c}"));
        match &r.dominant_tone {
            Some(t) => stdout::note!(
                "{label}: {:.0} Hz{}, {:.3} m/s axial, {:.3} m/s radial, {:.1} dB(A) at {} m; {} of {} predicted frequencies grew",
                t.frequency_hz,
                match t.state {
                    ToneState::LimitCycle => " (limit cycle)",
                    ToneState::Growing => " (still growing)",
                    ToneState::Decaying => " (decaying)",
                },
                t.axial_rms_m_s,
                t.radial_rms_m_s,
                r.sound.spl_dba,
                r.sound.receiver_distance_m,
                r.crossings.iter().filter(|x| x.grew).count(),
                r.crossings.len()
            ),
            None => stdout::note!("{label}: no vibration"),
        }
        for l in &r.linear_tones {
            stdout::note!(
                "{label}: linear phase {:.1} Hz growing at {:.1} 1/s (mode {})",
                l.frequency_hz,
                l.growth_rate_per_s,
                l.mode_index
            );
        }
    }
    stdout::note!("results in {}", args.input.out.display());
    Ok(())
}

/// Writes the CSV text that `write` produces to `rel` of the set.
fn write_csv(
    set: &mut ResultSet,
    rel: &str,
    write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>,
) -> Result<()> {
    let mut bytes = Vec::new();
    write(&mut bytes).with_context(|| format!("formatting {rel}"))?;
    let text = String::from_utf8(bytes).with_context(|| format!("{rel}: not UTF-8 text"))?;
    set.write_csv(rel, &text)
}

/// The CSV files of one case, in the folder `label` of the set.
fn write_case(
    set: &mut ResultSet,
    label: &str,
    sim: &Simulation,
    report_params: &ReportParams,
) -> Result<()> {
    let f_max = report_params.band_hz[1];
    write_csv(set, &format!("{label}/time_history.csv"), |w| {
        sim.write_time_history_csv(w)
    })?;
    let (t0, t1) = sim.analysis_window();
    let (axial, radial) = sim.spectra(t0, t1);
    write_csv(set, &format!("{label}/spectrum.csv"), |w| {
        write_spectra_csv(w, &axial, &radial, 1.25 * f_max)
    })?;
    let sg = sim.spectrogram(&SpectrogramParams {
        max_frequency_hz: 1.25 * f_max,
        ..SpectrogramParams::default()
    });
    write_csv(set, &format!("{label}/spectrogram.csv"), |w| {
        sg.write_csv(w)
    })?;
    let sound = sim.sound(&report_params.radiation)?;
    write_csv(set, &format!("{label}/sound.csv"), |w| {
        sound.write_csv(w, 1.25 * f_max)
    })
}

fn cases_csv(rows: &[(CaseLabel, CaseReport)]) -> String {
    let mut s = String::from(
        "case,dominant_hz,axial_rms_m_s,radial_rms_m_s,limit_cycle,spl_db,spl_dba,predicted,grew,grew_hz,state,linear_hz,linear_growth_per_s\n",
    );
    for (c, r) in rows {
        let t = r.dominant_tone;
        let grew: Vec<String> = r
            .crossings
            .iter()
            .filter(|x| x.grew)
            .map(|x| format!("{:.1}", x.frequency_hz))
            .collect();
        let list = |f: fn(&squeal_time::LinearTone) -> f64| {
            let v: Vec<String> = r
                .linear_tones
                .iter()
                .map(|l| format!("{:.2}", f(l)))
                .collect();
            v.join(";")
        };
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.2},{:.2},{},{},{},{},{},{}",
            c.index().map_or("nominal".to_owned(), |c| c.to_string()),
            t.map_or(String::new(), |t| format!("{:.2}", t.frequency_hz)),
            t.map_or(String::new(), |t| format!("{:e}", t.axial_rms_m_s)),
            t.map_or(String::new(), |t| format!("{:e}", t.radial_rms_m_s)),
            t.map_or(String::new(), |t| t.limit_cycle.to_string()),
            r.sound.spl_db,
            r.sound.spl_dba,
            r.crossings.len(),
            grew.len(),
            grew.join(";"),
            t.map_or(String::new(), |t| t.state.to_string()),
            list(|l| l.frequency_hz),
            list(|l| l.growth_rate_per_s)
        );
    }
    s
}
