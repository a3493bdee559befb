//! `squeal damping [SCENARIO] --out DIR`: the damping study — occurrence of squeal per wheel
//! mode before and after damping multipliers, given (`--mode HZ:FACTOR`) or searched for
//! (`--search --target 0.1`).

use crate::{damping, progress, scenario_source, stdout};
use anyhow::{Context, Result};
use squeal_loop::scenario::{DampingMultiplier, ranges};
use squeal_loop::{DampingOutcome, ModeOccurrence};

/// Arguments of `squeal damping`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    input: scenario_source::Input,
    /// A damping multiplier `HZ:FACTOR` on the mode nearest HZ (repeatable), e.g. the
    /// paper's `--mode 2480:15 --mode 1420:5 --mode 1270:6`.
    /// HZ in [1, 20000], FACTOR in (0, 1000] (the scenario's `damping_multipliers` ranges).
    #[arg(long = "mode", allow_hyphen_values = true)]
    modes: Vec<String>,
    /// Search for the smallest multipliers that bring every mode below `--target`.
    #[arg(long)]
    search: bool,
    /// Target occurrence per mode (fraction of cases) for `--search`, in (0, 1).
    #[arg(long, default_value_t = 0.1)]
    target: f64,
    /// Largest multiplier `--search` tries, in (1, 1000].
    #[arg(long, default_value_t = 100.0)]
    max_factor: f64,
    #[command(flatten)]
    draws: scenario_source::Draws,
}

/// Reads `HZ:FACTOR` and checks both against the scenario's `damping_multipliers` ranges.
fn parse_multiplier(text: &str) -> Result<DampingMultiplier> {
    let (hz, factor) = text
        .split_once(':')
        .with_context(|| format!("--mode: `{text}`: expected HZ:FACTOR, e.g. 1420:5"))?;
    let number = |part: &str, what: &str| -> Result<f64> {
        part.trim()
            .parse()
            .with_context(|| format!("--mode: `{part}` in `{text}`: not a {what}"))
    };
    let mode_hz = ranges::FREQUENCY_HZ.check("--mode HZ", number(hz, "frequency in Hz")?)?;
    let factor = ranges::DAMPING_FACTOR.check("--mode FACTOR", number(factor, "factor")?)?;
    Ok(DampingMultiplier { mode_hz, factor })
}

/// Runs the command.
pub fn run(args: &Args) -> Result<()> {
    let mut request = damping::Request {
        multipliers: args
            .modes
            .iter()
            .map(|m| parse_multiplier(m))
            .collect::<Result<Vec<_>>>()?,
        search: args.search,
        target: args.target,
        max_factor: args.max_factor,
        threads: None,
    };
    request.check()?;
    request.threads = args.draws.threads()?;
    let (source, mut set) = args.input.open(args.draws.seed, args.draws.cases()?)?;
    let cases = source.scenario.file.cases;
    let bar = progress::bar(request.steps(cases) as u64, "cases (all runs)");
    let tick = || {
        bar.inc_length(0);
        bar.inc(1);
        true
    };
    let result = damping::run(&source, &request, &tick)?;
    bar.finish_and_clear();
    damping::write(&mut set, &result)?;
    set.finish()?;
    let outcome = &result.outcome;
    stdout::emit(&table(outcome, args.target))?;
    stdout::note!(
        "{} Monte-Carlo runs of {cases} cases; written {}",
        outcome.runs,
        args.input.out.join("damping.json").display()
    );
    Ok(())
}

fn table(o: &DampingOutcome, target: f64) -> String {
    let mut modes: Vec<f64> = o.before.iter().chain(&o.after).map(|m| m.mode_hz).collect();
    modes.sort_by(f64::total_cmp);
    modes.dedup_by(|a, b| (*a - *b).abs() <= 1e-6 * *b);
    let frac = |occ: &[ModeOccurrence], f: f64| {
        occ.iter()
            .find(|m| (m.mode_hz - f).abs() <= 1e-6 * f)
            .map_or(0.0, |m| m.fraction)
    };
    let factor = |f: f64| {
        o.multipliers
            .iter()
            .find(|d| (d.mode_hz - f).abs() <= 0.05 * f)
            .map_or(1.0, |d| d.factor)
    };
    let mut t = format!(
        "{:>10}  {:>10}  {:>10}  {:>10}\n",
        "mode Hz", "factor", "before %", "after %"
    );
    for f in modes {
        let after = frac(&o.after, f);
        let flag = if after >= target {
            "  above target"
        } else {
            ""
        };
        t.push_str(&format!(
            "{f:>10.1}  {:>10.2}  {:>10.1}  {:>10.1}{flag}\n",
            factor(f),
            100.0 * frac(&o.before, f),
            100.0 * after
        ));
    }
    t
}
