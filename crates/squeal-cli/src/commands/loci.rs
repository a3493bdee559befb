//! `squeal loci [SCENARIO] --case N --out DIR`: the eigenvalue loci of one case's open loop,
//! the analyst's view of an instability (a locus crossing the real axis beyond +1).

use crate::{loci, plots, progress, scenario_source, stdout};
use anyhow::Result;
use serde::Serialize;
use squeal_loop::Provenance;
use std::fmt::Write as _;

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
    let bar = progress::bar(1, "case");
    let computed = loci::compute(s, args.case, args.min_hz, args.max_hz, args.points)?;
    bar.finish_and_clear();
    let (case, samples, analysis) = (computed.case, &computed.samples, &computed.analysis);
    let mut csv = String::from("frequency_hz,locus,re,im\n");
    for (f, lam) in samples {
        for (j, l) in lam.iter().enumerate() {
            let _ = writeln!(csv, "{f},{j},{},{}", l.re, l.im);
        }
    }
    set.write_csv("loci.csv", &csv)?;
    let meta = LociRecord {
        provenance: source.provenance("squeal-loci/1"),
        case,
        frequency_hz: computed.frequency_hz,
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
    plots::loci(&mut set, &title, samples, &analysis.unstable)?;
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
