//! `squeal sweep [SCENARIO] --out DIR`: the Monte Carlo of a scenario (the main job).

use crate::{plots, progress, scenario_source, stdout};
use anyhow::Result;
use squeal_loop::scenario::{Range, ranges};
use squeal_loop::{CaseRecord, Study, StudySummary};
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
    let (source, mut set) = args.input.open(args.draws.seed, args.draws.cases()?)?;
    let scenario = &source.scenario;
    let cases = scenario.file.cases;
    let start = Instant::now();
    let study = Study::new(scenario)?;
    let bar = progress::bar(cases as u64, "cases");
    let records = study.run(cases, threads, &|| bar.inc(1))?;
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();

    let summary = StudySummary::new(
        source.provenance(StudySummary::SCHEMA),
        scenario,
        study.rail_fit().map(|f| f.report()),
        &records,
        &args.tones,
        args.tone_tolerance,
        elapsed,
    );
    set.write_json("summary.json", &summary)?;
    set.write_csv("unstable.csv", &unstable_csv(&records))?;
    set.write_csv("cases.csv", &cases_csv(&records))?;
    if !args.no_figures {
        let (input, _) = scenario.nominal()?;
        let model = study.model(&input)?;
        let band = scenario.file.frequency_hz;
        let grid = squeal_loop::frequency_grid(band.min, band.max, 800, scenario.wheel.modes());
        plots::sweep(
            &mut set,
            &scenario.file.name,
            &records,
            &model,
            &grid,
            &args.tones,
        )?;
    }
    set.finish()?;
    let with_squeal = summary.cases_with_squeal;
    stdout::emit(&mode_table(&summary))?;
    stdout::note!(
        "{}: {cases} cases, {with_squeal} with possible squeal ({:.0} %), {} unstable frequencies, {:.2} s; results in {}",
        scenario.file.name,
        100.0 * with_squeal as f64 / cases as f64,
        summary.unstable.len(),
        elapsed,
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

fn unstable_csv(records: &[CaseRecord]) -> String {
    let mut s = String::from(
        "case,frequency_hz,re_lambda,sense,mode_index,mode_hz,mode_share,growth_rate_per_s,pole_frequency_hz\n",
    );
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
            let (gr, pf) = u.pole.map_or((String::new(), String::new()), |p| {
                (
                    format!("{}", p.growth_rate_per_s),
                    format!("{}", p.frequency_hz),
                )
            });
            let _ = writeln!(
                s,
                "{},{},{},{},{mi},{mh},{ms},{gr},{pf}",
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
