//! `squeal loci [SCENARIO] --case N --out DIR`: the eigenvalue loci of one case's open loop,
//! the analyst's view of an instability (a locus crossing the real axis beyond +1).

use crate::{plots, progress, scenario_source, stdout};
use anyhow::{Result, bail};
use serde_json::json;
use squeal_loop::{Study, analyse, loci};
use std::fmt::Write as _;

/// Arguments of `squeal loci`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    /// Case number of the Monte Carlo (draws as in `squeal sweep`); without it the nominal
    /// case (every distribution at its mean).
    #[arg(long)]
    case: Option<usize>,
    /// Lowest frequency, Hz (default: the scenario's).
    #[arg(long)]
    min_hz: Option<f64>,
    /// Highest frequency, Hz (default: the scenario's).
    #[arg(long)]
    max_hz: Option<f64>,
    /// Frequencies on the logarithmic grid.
    #[arg(long, default_value_t = 20_000)]
    points: usize,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let (source, mut set) = args.input.open(None, None)?;
    let s = &source.scenario;
    let (lo, hi) = (
        args.min_hz.unwrap_or(s.file.frequency_hz.min),
        args.max_hz.unwrap_or(s.file.frequency_hz.max),
    );
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        bail!("--min-hz/--max-hz: [{lo}, {hi}] Hz is not a frequency range");
    }
    if args.points < 2 {
        bail!(
            "--points: {} is outside the allowed range [2, inf)",
            args.points
        );
    }
    let study = Study::new(s)?;
    let (input, _) = match args.case {
        Some(i) => s.case(i)?,
        None => s.nominal()?,
    };
    let model = study.model(&input)?;
    let grid: Vec<f64> = (0..args.points)
        .map(|i| lo * (hi / lo).powf(i as f64 / (args.points - 1) as f64))
        .collect();
    let bar = progress::bar(1, "case");
    let g = |w: f64| {
        model
            .open_loop(w)
            .ok()
            .flatten()
            .map(|m| (m.g, 3 * m.contacts))
    };
    let samples = loci(g, &grid);
    let analysis = analyse(&model, lo, hi, &s.analysis)?;
    bar.finish_and_clear();
    let mut csv = String::from("frequency_hz,locus,re,im\n");
    for (f, lam) in &samples {
        for (j, l) in lam.iter().enumerate() {
            let _ = writeln!(csv, "{f},{j},{},{}", l.re, l.im);
        }
    }
    set.write_csv("loci.csv", &csv)?;
    let crossings: Vec<_> = analysis
        .unstable
        .iter()
        .map(|u| json!({ "frequency_hz": u.frequency_hz, "re_lambda": u.re_lambda, "sense": u.sense, "mode_hz": u.mode.map(|m| m.frequency_hz) }))
        .collect();
    let meta = source.record(
        "squeal-loci/1",
        json!({
        "case": args.case,
        "frequency_hz": [lo, hi],
        "points": samples.len(),
        "crossings": crossings,
        }),
    )?;
    set.write_json("loci.json", &meta)?;
    let title = format!(
        "{}, {}",
        s.file.name,
        args.case
            .map_or("nominal case".to_owned(), |c| format!("case {c}"))
    );
    plots::loci(&mut set, &title, &samples, &analysis.unstable)?;
    set.finish()?;
    let mut table = String::new();
    for u in &analysis.unstable {
        let _ = writeln!(
            table,
            "crossing at {:.2} Hz, Re lambda {:.3}, mode {:?} Hz",
            u.frequency_hz,
            u.re_lambda,
            u.mode.map(|m| m.frequency_hz)
        );
    }
    stdout::emit(&table)?;
    stdout::note!(
        "{} frequencies; written {}",
        samples.len(),
        args.input.out.join("loci.csv").display()
    );
    Ok(())
}
