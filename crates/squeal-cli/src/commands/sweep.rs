//! `squeal sweep [SCENARIO] --out DIR`: the Monte Carlo of a scenario (the main job).

use crate::{progress, scenario_source, stdout, sweep};
use anyhow::Result;
use squeal_loop::{Study, StudySummary};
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
    let mut options = sweep::Options {
        threads: None,
        tones: args.tones.clone(),
        tone_tolerance: args.tone_tolerance,
    };
    options.check()?;
    options.threads = args.draws.threads()?;
    let (source, mut set) = args.input.open(args.draws.seed, args.draws.cases()?)?;
    let scenario = &source.scenario;
    let cases = scenario.file.cases;
    let start = Instant::now();
    let study = Study::new(scenario)?;
    let bar = progress::bar(cases as u64, "cases");
    let result = sweep::run(&source, &study, &options, start, &|| {
        bar.inc(1);
        true
    })?;
    bar.finish_and_clear();
    let summary = &result.summary;
    sweep::write(&mut set, &source, &study, &result, !args.no_figures)?;
    set.finish()?;
    let with_squeal = summary.cases_with_squeal;
    stdout::emit(&mode_table(summary))?;
    stdout::note!(
        "{}: {cases} cases, {with_squeal} with possible squeal ({:.0} %), {} unstable frequencies, {:.2} s; results in {}",
        scenario.file.name,
        100.0 * with_squeal as f64 / cases as f64,
        summary.unstable.len(),
        summary.elapsed_s,
        args.input.out.display()
    );
    Ok(())
}

/// Occurrence per wheel mode (and near given tones), for people.
fn mode_table(summary: &StudySummary) -> String {
    let mut t = format!(
        "{:>9}  {:<16} {:>3}  {:>7}  {:>9}  {:>9}  {:>9}  {:>9}\n",
        "mode Hz", "family", "n", "cases %", "mean Hz", "min Hz", "median Hz", "max Hz"
    );
    for m in &summary.occurrence_by_mode {
        let r = &m.squeal_hz_range;
        let _ = writeln!(
            t,
            "{:>9.1}  {:<16} {:>3}  {:>7.1}  {:>9.1}  {:>9.1}  {:>9.1}  {:>9.1}",
            m.mode_hz,
            m.family.name(),
            m.nodal_diameters,
            100.0 * m.fraction,
            m.mean_squeal_hz,
            r[0],
            r[1],
            r[2],
        );
    }
    if let Some(tones) = &summary.tones {
        let tol = 100.0 * tones.relative_tolerance;
        let _ = writeln!(
            t,
            "\n{:>9}  {:>7}   (cases squealing within {tol} % of the tone)",
            "tone Hz", "cases %"
        );
        for tone in &tones.occurrence {
            let _ = writeln!(t, "{:>9.1}  {:>7.1}", tone.tone_hz, 100.0 * tone.fraction);
        }
    }
    t
}
