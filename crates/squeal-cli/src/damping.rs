//! The damping study: occurrence of squeal per wheel mode before and after damping
//! multipliers, given or searched for. What `squeal damping` computes and writes
//! (`damping.json`), shared with the Python package's `damping`.

use crate::result_set::ResultSet;
use crate::scenario_source::Source;
use anyhow::{Result, bail};
use squeal_loop::scenario::{DampingMultiplier, ranges};
use squeal_loop::{
    DampingOutcome, DampingReport, DampingSearch, SearchParams, apply_multipliers,
    search_multipliers,
};

/// What to study.
#[derive(Debug, Clone)]
pub struct Request {
    /// Multipliers to apply (`--mode HZ:FACTOR`); empty with `search`.
    pub multipliers: Vec<DampingMultiplier>,
    /// Search for the smallest multipliers that bring every mode below `target`.
    pub search: bool,
    /// Target occurrence per mode (fraction of cases), in (0, 1).
    pub target: f64,
    /// Largest multiplier the search tries, in (1, 1000].
    pub max_factor: f64,
    /// Worker threads (None: all cores).
    pub threads: Option<usize>,
}

impl Request {
    /// Checks the request under the command line's names: multipliers or a search (one of
    /// them), `--target`, `--max-factor`, and each multiplier's frequency and factor.
    pub fn check(&self) -> Result<()> {
        if self.multipliers.is_empty() != self.search {
            bail!("give either --mode HZ:FACTOR (one or more) or --search");
        }
        squeal_loop::TARGET.check("--target", self.target)?;
        squeal_loop::MAX_FACTOR.check("--max-factor", self.max_factor)?;
        for m in &self.multipliers {
            ranges::FREQUENCY_HZ.check("--mode HZ", m.mode_hz)?;
            ranges::DAMPING_FACTOR.check("--mode FACTOR", m.factor)?;
        }
        Ok(())
    }

    /// About how many cases the study runs (for a progress bar): two Monte Carlos for given
    /// multipliers, some twenty for a search.
    pub fn steps(&self, cases: usize) -> usize {
        if self.search { 20 * cases } else { 2 * cases }
    }
}

/// A finished damping study.
pub struct Damping {
    /// Occurrence per mode before and after, and the multipliers.
    pub outcome: DampingOutcome,
    /// The content of `damping.json`.
    pub report: DampingReport,
}

/// Runs the study of `source`, calling `tick` after each case of every Monte Carlo; the study
/// stops (an error) once `tick` has returned `false`.
pub fn run(
    source: &Source,
    request: &Request,
    tick: &(dyn Fn() -> bool + Sync),
) -> Result<Damping> {
    request.check()?;
    let scenario = &source.scenario;
    let cases = scenario.file.cases;
    let outcome = if request.search {
        let params = SearchParams {
            target: request.target,
            max_factor: request.max_factor,
            ..SearchParams::default()
        };
        search_multipliers(scenario, cases, &params, request.threads, tick)?
    } else {
        apply_multipliers(scenario, cases, &request.multipliers, request.threads, tick)?
    };
    let report = DampingReport::new(
        source.provenance(DampingReport::SCHEMA),
        cases,
        if request.search {
            DampingSearch::Search
        } else {
            DampingSearch::Given
        },
        request.target,
        &outcome,
    );
    Ok(Damping { outcome, report })
}

/// Writes `damping.json` into `set` (without finishing it).
pub fn write(set: &mut ResultSet, damping: &Damping) -> Result<()> {
    set.write_json("damping.json", &damping.report)
}
