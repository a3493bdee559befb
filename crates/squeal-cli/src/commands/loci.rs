//! `squeal loci [SCENARIO] --case N --out DIR`: the eigenvalue loci of one case's open loop,
//! the analyst's view of an instability (a locus crossing the real axis beyond +1).

use crate::{plots, progress, scenario_source, stdout};
use anyhow::Result;
use serde::Serialize;
use squeal_loop::scenario::Range;
use squeal_loop::{Provenance, Study, analyse, loci};
use std::fmt::Write as _;

/// Most grid frequencies: 200 000 samples of six eigenvalues are ~20 MB in memory and
/// ~10 MB of CSV, the eigenvalues at 1 µs each a fraction of a second.
const MAX_POINTS: usize = 200_000;

/// Arguments of `squeal loci`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    /// Case number of the Monte Carlo (draws as in `squeal sweep`); without it the nominal
    /// case (every distribution at its mean).
    #[arg(long)]
    case: Option<i64>,
    /// Lowest frequency, Hz (default: the scenario's; not below it: the model, its rail
    /// table included, is built for the scenario's `frequency_hz`).
    #[arg(long)]
    min_hz: Option<f64>,
    /// Highest frequency, Hz (default: the scenario's; not above it).
    #[arg(long)]
    max_hz: Option<f64>,
    /// Frequencies on the logarithmic grid, 2 to 200 000.
    #[arg(long, default_value_t = 20_000)]
    points: i64,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let (source, mut set) = args.input.open(None, None)?;
    let s = &source.scenario;
    let (lo, hi) = (
        args.min_hz.unwrap_or(s.file.frequency_hz.min),
        args.max_hz.unwrap_or(s.file.frequency_hz.max),
    );
    let f = s.file.frequency_hz;
    Range::between(
        f.min,
        true,
        f.max,
        false,
        "Hz (the scenario's frequency_hz)",
    )
    .check("--min-hz", lo)?;
    Range::between(
        lo,
        false,
        f.max,
        true,
        "Hz (above --min-hz, within the scenario's frequency_hz)",
    )
    .check("--max-hz", hi)?;
    let points = crate::flags::whole(
        "--points",
        args.points,
        &Range::between(2.0, true, MAX_POINTS as f64, true, "(whole number)"),
    )?;
    let case = crate::flags::whole_opt("--case", args.case, &crate::flags::CASE_INDEX)?;
    let study = Study::new(s)?;
    let (input, _) = match case {
        Some(i) => s.case(i)?,
        None => s.nominal()?,
    };
    let model = study.model(&input)?;
    let grid: Vec<f64> = (0..points)
        .map(|i| lo * (hi / lo).powf(i as f64 / (points - 1) as f64))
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
    let meta = LociRecord {
        provenance: source.provenance("squeal-loci/1"),
        case,
        frequency_hz: [lo, hi],
        points: samples.len(),
        crossings: analysis
            .unstable
            .iter()
            .map(|u| Crossing {
                frequency_hz: u.frequency_hz,
                re_lambda: u.re_lambda,
                sense: u.sense,
                mode_hz: u.mode.map(|m| m.frequency_hz),
            })
            .collect(),
    };
    set.write_json("loci.json", &meta)?;
    let title = format!(
        "{}, {}",
        s.file.name,
        case.map_or("nominal case".to_owned(), |c| format!("case {c}"))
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

/// `loci.json` (format `squeal-loci/1`): the run's provenance, case, band and the crossings
/// of the real axis beyond +1.
#[derive(Serialize)]
struct LociRecord {
    #[serde(flatten)]
    provenance: Provenance,
    case: Option<usize>,
    frequency_hz: [f64; 2],
    points: usize,
    crossings: Vec<Crossing>,
}

/// One crossing: frequency, Re λ, sense (+1 destabilising) and the dominant wheel mode.
#[derive(Serialize)]
struct Crossing {
    frequency_hz: f64,
    re_lambda: f64,
    sense: i8,
    mode_hz: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_crossing_with_a_nan_is_refused_naming_the_field() {
        let record = |re_lambda| LociRecord {
            provenance: Provenance::new("squeal-loci/1", "test", "-", b"", "0", 1),
            case: Some(3),
            frequency_hz: [100.0, 5000.0],
            points: 2,
            crossings: vec![Crossing {
                frequency_hz: 2480.0,
                re_lambda,
                sense: 1,
                mode_hz: None,
            }],
        };
        assert_eq!(crate::finite::check_json(&record(1.5)), Ok(()));
        let e = crate::finite::check_json(&record(f64::NAN)).unwrap_err();
        assert!(e.starts_with("crossings[0].re_lambda: NaN"), "{e}");
    }
}
