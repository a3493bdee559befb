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
//! file records the scenario, its SHA-256, the program version and the seed. With `--shard
//! K/N` one block of the case list, its case folders only, for `squeal merge`.

use crate::commands::merge;
use crate::result_set::ResultSet;
use crate::shard::{self, Merged, Shard, Work};
use crate::{flags, plots, progress, scenario_source, stdout};
use anyhow::{Context, Result, bail};
use squeal_cli::simulate;
use squeal_loop::StudySummary;
use squeal_loop::scenario::ranges;
use squeal_time::{CaseLabel, CaseReport, CaseSummary, ToneState};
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
    #[arg(long, default_value_t = simulate::Options::default().duration_s)]
    duration: f64,
    /// Time step, s (default: 1/(20 f_max) with the scenario's frequency_hz.max); at most
    /// 1/(4 f_max) (and 0.01 s), so that the highest frequency analysed is resolved.
    #[arg(long)]
    time_step: Option<f64>,
    /// Use the loop's linearised contact law (K, H, k_H) instead of Hertz + FASTSIM.
    #[arg(long)]
    linear: bool,
    /// Initial contact velocity of each mode, m/s.
    #[arg(long, default_value_t = simulate::Options::default().perturbation_m_s)]
    perturbation: f64,
    /// Wheel radius for the radiation model, m.
    #[arg(long, default_value_t = simulate::Options::default().wheel_radius_m)]
    wheel_radius: f64,
    /// Receiver distance from the wheel, m.
    #[arg(long, default_value_t = simulate::Options::default().receiver_distance_m)]
    receiver_distance: f64,
    /// Receiver height above the rail head, m.
    #[arg(long, default_value_t = simulate::Options::default().receiver_height_m)]
    receiver_height: f64,
    /// Skip the figures.
    #[arg(long)]
    no_figures: bool,
    /// Run only shard K of N of the cases chosen (K from 0 to N - 1, N at most their
    /// number C): the contiguous block [K*C/N, (K+1)*C/N) of the case list (in the order
    /// given, or case order with --from-sweep), its case folders written as a partial result
    /// set (with shard.json, without the summary over the cases) for `squeal merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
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
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    // The sweep folder is read before the output folder is opened (they may be one).
    let sweep = sweep_summary(args)?;
    let source = scenario_source::load(
        args.input.scenario.as_deref(),
        seed(args, sweep.as_ref())?,
        None,
    )?;
    let cases = selected_cases(args, &source, sweep.as_ref())?;
    let options = simulate::Options {
        duration_s: args.duration,
        time_step_s: args.time_step,
        linear: args.linear,
        perturbation_m_s: args.perturbation,
        wheel_radius_m: args.wheel_radius,
        receiver_distance_m: args.receiver_distance,
        receiver_height_m: args.receiver_height,
    };
    let figures = !args.no_figures;
    let out = &args.input.out;
    let Some(shard) = shard else {
        // The output folder is prepared (with --force, an earlier set removed: some 50 ms of
        // unlinking a case's 40 MB) beside the set-up's rail table and fit; its error first,
        // as when it was prepared before.
        let (set, setup) = simulate::alongside(
            || args.input.results(&source),
            || simulate::setup(&source, &options),
        );
        let mut set = set?;
        let setup = setup?;
        let rows = simulate_cases(&mut set, &source, &setup, &cases, figures)?;
        let summary = simulate::summary(&source, &setup, &rows);
        simulate::write_summary(&mut set, &summary, &rows)?;
        set.finish()?;
        return report(&rows, out);
    };
    let work = Work::Simulate {
        case_list: cases.clone(),
        options: options.clone(),
    };
    let items = cases.len();
    merge::run_shard(&args.input, &source, work, shard, items, |set, block| {
        let setup = simulate::setup(&source, &options)?;
        simulate_cases(set, &source, &setup, &cases[block], figures).map(|_| ())
    })
}

/// Simulates `cases` and writes their folders into `set`; their labels and reports.
fn simulate_cases(
    set: &mut ResultSet,
    source: &scenario_source::Source,
    setup: &simulate::Setup,
    cases: &[Option<usize>],
    figures: bool,
) -> Result<Vec<(CaseLabel, CaseReport)>> {
    let steps = setup.time_domain.steps();
    let bar = progress::bar((steps * cases.len()) as u64, "steps");
    let mut rows = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let base = (k * steps) as u64;
        let summary = simulate::simulate_and_write_case(
            set,
            source,
            setup,
            *case,
            figures,
            &mut |done, _| {
                bar.set_position(base + done as u64);
                true
            },
        )?;
        rows.push((summary.case, summary.report));
    }
    bar.finish_and_clear();
    Ok(rows)
}

/// `squeal merge` of the shards of a simulation of `case_list` with `options`: the case
/// folders copied from the shards (without the figures if `out` says so) and the summary
/// over the cases computed from their `summary.json`, as the single run.
pub fn merge(
    merged: &Merged,
    case_list: &[Option<usize>],
    options: &simulate::Options,
    out: &merge::Out,
) -> Result<()> {
    let source = &merged.source;
    let setup = simulate::setup(source, options)?;
    // Every case's summary is read before the output folder is opened, so that a part that
    // does not hold its cases leaves nothing behind.
    let mut rows = Vec::new();
    for part in &merged.parts {
        for &case in &case_list[part.block()] {
            let file = format!("{}/summary.json", simulate::label(case));
            let summary: CaseSummary = shard::read_exact(&part.text(&file)?)
                .with_context(|| format!("{}/{file}", part.dir.display()))?;
            rows.push((summary.case, summary.report));
        }
    }
    let figure = |path: &str| {
        plots::FORMATS
            .iter()
            .any(|f| path.ends_with(&format!(".{}", f.extension())))
    };
    let mut set = out.open(source)?;
    for part in &merged.parts {
        for entry in &part.files {
            if entry.path != shard::SHARD_FILE && (out.figures || !figure(&entry.path)) {
                set.write(&entry.path, &part.bytes(&entry.path)?)?;
            }
        }
    }
    let summary = simulate::summary(source, &setup, &rows);
    simulate::write_summary(&mut set, &summary, &rows)?;
    set.finish()?;
    report(&rows, &out.dir)
}

/// The account of each case on standard error, results in `out`.
fn report(rows: &[(CaseLabel, CaseReport)], out: &Path) -> Result<()> {
    for (c, r) in rows {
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
    stdout::note!("results in {}", out.display());
    Ok(())
}
